/* Command-line option parsing. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "args.h"

int cli_parse(int argc, char **argv, int first, cli_option *opts, int nopts, const char **pos, int max_pos,
              int *npos, const char *command)
{
    int i, k;
    *npos = 0;
    for (i = first; i < argc; i++) {
        const char *a = argv[i];
        if (strncmp(a, "--", 2) == 0) {
            const char *eq = strchr(a, '=');
            size_t len = eq ? (size_t)(eq - a - 2) : strlen(a + 2);
            for (k = 0; k < nopts; k++)
                if (strlen(opts[k].name) == len && strncmp(opts[k].name, a + 2, len) == 0) break;
            if (k == nopts) {
                fprintf(stderr, "wise %s: unknown option '%s' (see 'wise %s --help')\n", command, a, command);
                return 0;
            }
            if (opts[k].takes_value) {
                if (eq) opts[k].value = eq + 1;
                else if (i + 1 < argc) opts[k].value = argv[++i];
                else {
                    fprintf(stderr, "wise %s: option '--%s' needs a value\n", command, opts[k].name);
                    return 0;
                }
            } else {
                if (eq) {
                    fprintf(stderr, "wise %s: option '--%s' takes no value\n", command, opts[k].name);
                    return 0;
                }
                opts[k].value = "1";
            }
        } else if (a[0] == '-' && a[1] != '\0' && strcmp(a, "-") != 0) {
            fprintf(stderr, "wise %s: unknown option '%s' (options start with '--')\n", command, a);
            return 0;
        } else {
            if (*npos >= max_pos) {
                fprintf(stderr, "wise %s: unexpected argument '%s'\n", command, a);
                return 0;
            }
            pos[(*npos)++] = a;
        }
    }
    return 1;
}

const char *cli_get(const cli_option *opts, int nopts, const char *name)
{
    int k;
    for (k = 0; k < nopts; k++)
        if (strcmp(opts[k].name, name) == 0) return opts[k].value;
    return NULL;
}

int cli_number(const char *text, const char *option, double lo, double hi, double *out)
{
    char *end;
    double v;
    errno = 0;
    v = strtod(text, &end);
    if (end == text || *end != '\0' || !isfinite(v)) {
        fprintf(stderr, "wise: --%s needs a number, not '%s'\n", option, text);
        return 0;
    }
    if (v < lo || v > hi) {
        fprintf(stderr, "wise: --%s %s is outside %g to %g\n", option, text, lo, hi);
        return 0;
    }
    *out = v;
    return 1;
}
