/* The wise program's commands. */
#ifndef WISE_CLI_CLI_H
#define WISE_CLI_CLI_H

#include <stdio.h>
#include <wise/wise.h>
#include "args.h"

int cmd_trim(int argc, char **argv, int modes);
int cmd_run(int argc, char **argv);
int cmd_fly(int argc, char **argv);
int cmd_sweep(int argc, char **argv);
int cmd_planing(int argc, char **argv);
int cmd_aero(int argc, char **argv);
int cmd_stability(int argc, char **argv);
int cmd_fmu(int argc, char **argv);
int cmd_fgfs_aircraft(int argc, char **argv);

/* The shipped scenarios, a line each: name and title (from the library, so never stale). */
void cli_print_builtins(FILE *f);

/* The shipped scenarios' names, comma-separated, into buf. */
void cli_builtin_names(char *buf, size_t cap);

/* A shipped scenario by name, or a scenario file; prints why not (with cli_error) and
 * returns 0. */
int cli_load_scenario(const char *name, wise_scenario **out);

/* The same, with each of the nset "SECTION.KEY=VALUE" overrides applied before it is read (a key
 * the scenario gives is replaced, one it does not is added); a bad --set is named in the message. */
int cli_load_scenario_set(const char *name, const char *const *set, int nset, wise_scenario **out);

/* A sink that shows a run's progress on a terminal and passes every record on to next (may be
 * NULL); start it, give the run its .sink, end it when the run returns. */
typedef struct cli_progress {
    wise_sink sink;
    const wise_sink *next;
    const char *what;
    double t_end, wall0, shown;
    int tty, printed;
} cli_progress;
void cli_progress_start(cli_progress *p, const char *what, double t_end, const wise_sink *next);
void cli_progress_end(cli_progress *p);

/* The craft options of the commands that build a craft (--craft, --thrust, --hydro, --rates,
 * --sea-level, --aero DIR): the table entries, their help (from the library's vocabulary), their reading into
 * options, and the craft (prints why not and returns 0). */
#define CLI_CRAFT_OPTIONS {"craft", 1, NULL}, {"thrust", 1, NULL}, {"hydro", 1, NULL}, {"sea-level", 0, NULL}, {"rates", 1, NULL}, \
        {"aero", 1, NULL}
void cli_print_craft_help(FILE *f);
int cli_craft_options(const cli_option *opts, int nopts, wise_craft_options *out);
int cli_craft(const cli_option *opts, int nopts, wise_craft **out);
/* A speed or height not given (NaN) becomes the craft's cruise (m/s, m); prints why not (the craft
 * gives none) and returns 0. */
int cli_cruise(const wise_craft *craft, double *speed, double *height);

/* --craft NAME|DIR on a command that flies a scenario: the scenario flies that craft (prints
 * why not and returns 0). */
#define CLI_CRAFT_HELP "  --craft NAME|DIR  fly another craft: a shipped one ('wise crafts') or a craft folder\n"
int cli_scenario_craft(const cli_option *opts, int nopts, wise_scenario *sc);

/* wise crafts, wise craft check DIR, wise craft new DIR [--from NAME] (cmd_craft.c). */
int cmd_crafts(int argc, char **argv);
int cmd_craft(int argc, char **argv);

#endif
