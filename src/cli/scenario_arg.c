/* The scenario a command flies: a shipped one by name, or a file. */
#include <stdio.h>
#include <string.h>
#include "cli.h"

static int is_builtin(const char *name)
{
    size_t i;
    const char *b;
    for (i = 0; (b = wise_scenario_builtin_name(i)) != NULL; i++)
        if (strcmp(b, name) == 0) return 1;
    return 0;
}

int cli_load_scenario(const char *command, const char *name, wise_scenario **out)
{
    wise_error_info err = wise_error_info_default();
    wise_status st;
    if (is_builtin(name)) {
        st = wise_scenario_builtin(name, out);
    } else {
        st = wise_scenario_load(name, out, &err);
        if (st == WISE_E_IO && !strchr(name, '/') && !strchr(name, '.')) {
            fprintf(stderr, "wise %s: '%s' is neither a shipped case (takeoff, cruise, turn, turn-open-loop, landing) nor a file\n",
                    command, name);
            return 0;
        }
    }
    if (st == WISE_OK) return 1;
    if (err.message[0] && err.line > 0) fprintf(stderr, "wise %s: %s:%ld: %s\n", command, err.source, err.line, err.message);
    else if (err.message[0]) fprintf(stderr, "wise %s: %s: %s\n", command, err.source, err.message);
    else fprintf(stderr, "wise %s: %s: %s\n", command, name, wise_status_str(st));
    return 0;
}
