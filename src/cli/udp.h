/* A UDP socket that receives without blocking, for wise fly's --controls. */
#ifndef WISE_CLI_UDP_H
#define WISE_CLI_UDP_H

#include <stddef.h>

typedef struct cli_udp {
    int fd; /* -1: none */
} cli_udp;

/* Binds to "udp:PORT" (every local address) or "udp:HOST:PORT"; prints why not and returns 0. */
int cli_udp_bind(cli_udp *u, const char *spec, const char *option);

/* The next waiting datagram into buf (its length, possibly more than cap: then cut), or -1 when
 * none waits. */
long cli_udp_recv(cli_udp *u, unsigned char *buf, size_t cap);

void cli_udp_close(cli_udp *u);

/* Splits "HOST:PORT" (the host may be [v6]); returns 0 if it is not that. */
int cli_host_port(const char *s, char *host, size_t cap, int *port);

#endif
