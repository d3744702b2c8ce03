/* The wise program's commands. */
#ifndef WISE_CLI_CLI_H
#define WISE_CLI_CLI_H

#include <stdio.h>
#include <wise/wise.h>
#include "args.h"

int cmd_trim(int argc, char **argv, int modes);
int cmd_run(int argc, char **argv);
int cmd_fly(int argc, char **argv);

/* The shipped scenarios, a line each: name and title (from the library, so never stale). */
void cli_print_builtins(FILE *f);

/* The shipped scenarios' names, comma-separated, into buf. */
void cli_builtin_names(char *buf, size_t cap);

/* A shipped scenario by name, or a scenario file; prints why not (as 'wise COMMAND: ...') and
 * returns 0. */
int cli_load_scenario(const char *command, const char *name, wise_scenario **out);

/* The craft options every command shares (--thrust, --hydro, --sea-level): the table entries
 * and their reading into WiSE-8 options. */
#define CLI_CRAFT_OPTIONS {"thrust", 1, NULL}, {"hydro", 1, NULL}, {"sea-level", 0, NULL}, {"rates", 1, NULL}
int cli_craft(const cli_option *opts, int nopts, wise_craft **out);
extern const char cli_craft_help[];

#endif
