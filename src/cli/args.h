/* Command-line option parsing for the wise program. */
#ifndef WISE_CLI_ARGS_H
#define WISE_CLI_ARGS_H

#include <stdio.h>

/* An option: "--name VALUE" (takes_value) or a flag "--name". */
typedef struct cli_option {
    const char *name;
    int takes_value;
    const char *value; /* set by the parser (flags: "1") */
} cli_option;

/* Parses argv[first..argc): options from the table, and up to max_pos positional arguments into
 * pos. Prints a clear message to stderr and returns 0 on an unknown option, a missing value or
 * too many positional arguments. */
int cli_parse(int argc, char **argv, int first, cli_option *opts, int nopts, const char **pos, int max_pos,
              int *npos, const char *command);

/* The option's value or NULL. */
const char *cli_get(const cli_option *opts, int nopts, const char *name);

/* A finite number within [lo, hi] from an option's text; prints why not and returns 0. */
int cli_number(const char *text, const char *option, double lo, double hi, double *out);

#endif
