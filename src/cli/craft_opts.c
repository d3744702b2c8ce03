/* The craft options shared by the commands: --craft NAME|DIR and the option words, which come
 * from the library's one vocabulary (design.h). */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "cli.h"

/* The CLI's option name for a vocabulary key: --sea-level is a flag for air = sea-level. */
static const char *const flags[][2] = {{"thrust", "thrust"}, {"hydro", "hydro"}, {"rates", "rates"}};

void cli_print_craft_help(FILE *f)
{
    size_t i, k;
    char names[200] = "";
    for (k = 0; wise_design_builtin_name(k); k++) {
        size_t n = strlen(names);
        snprintf(names + n, sizeof names - n, "%s%s", k ? ", " : "", wise_design_builtin_name(k));
    }
    fprintf(f, "  --craft NAME|DIR      the craft: a shipped one (%s; default %s) or a craft\n"
               "                        folder ('wise crafts' lists them, wise-craft(5) describes a folder)\n",
            names, wise_design_builtin_name(0));
    for (i = 0; i < sizeof flags / sizeof flags[0]; i++) {
        char words[120] = "";
        const char *w;
        for (k = 0; (w = wise_craft_option_word(flags[i][0], k)) != NULL; k++) {
            size_t n = strlen(words);
            snprintf(words + n, sizeof words - n, "%s%s", k ? "|" : "", w);
        }
        fprintf(f, "  --%s %s\n                        %s (default: the craft's own)\n", flags[i][1], words,
                wise_craft_option_help(flags[i][0]));
    }
    fprintf(f, "  --sea-level           the constant sea-level air instead of the ISA troposphere\n");
    fprintf(f, "  --aero DIR            the aerodynamics from DIR/aero_cl.csv, aero_cd.csv, aero_cm.csv and\n"
               "                        aero_derivatives.csv (as 'wise aero' writes them) instead of the craft's\n");
}

/* The words a key takes, "a, b or c", into buf. */
static void words_of(const char *key, char *buf, size_t cap)
{
    const char *w;
    size_t k, n = 0;
    while (wise_craft_option_word(key, n)) n++;
    buf[0] = '\0';
    for (k = 0; (w = wise_craft_option_word(key, k)) != NULL; k++) {
        size_t m = strlen(buf);
        snprintf(buf + m, cap - m, "%s%s", k == 0 ? "" : k + 1 == n ? " or " : ", ", w);
    }
}

int cli_craft_options(const cli_option *opts, int nopts, wise_craft_options *out)
{
    wise_craft_options o = wise_craft_options_default();
    size_t i;
    for (i = 0; i < sizeof flags / sizeof flags[0]; i++) {
        const char *v = cli_get(opts, nopts, flags[i][1]);
        if (v && wise_craft_option_set(&o, flags[i][0], v) != WISE_OK) {
            char words[160];
            words_of(flags[i][0], words, sizeof words);
            cli_error("--%s must be %s, not '%s'\n", flags[i][1], words, v);
            return 0;
        }
    }
    if (cli_get(opts, nopts, "sea-level")) wise_craft_option_set(&o, "air", "sea-level");
    *out = o;
    return 1;
}

/* The table aerodynamics of a folder of CSV tables put into the craft's aero slot, with the
 * craft's own S, c and b. */
static wise_status load_aero(wise_craft *craft, const char *dir)
{
    static const char *const file[3] = {"aero_cl.csv", "aero_cd.csv", "aero_cm.csv"};
    static const char *const names[21] = {"CXq", "CZq", "Cmq", "CYp", "Clp", "Cnp", "CYr", "Clr", "Cnr", "CYbeta",
                                          "Clbeta", "Cnbeta", "CXde", "CZde", "Cmde", "CYda", "Clda", "Cnda",
                                          "CYdr", "Cldr", "Cndr"};
    wise_table *t[3] = {NULL, NULL, NULL};
    wise_aero_tables_def d = wise_aero_tables_def_default();
    wise_craft_def cd = wise_craft_def_default();
    wise_error_info err = wise_error_info_default();
    wise_csv *csv = NULL;
    wise_model m;
    char path[1024];
    double *dv = &d.derivatives.cxq;
    wise_status st = WISE_OK;
    int i;
    for (i = 0; i < 3 && st == WISE_OK; i++) {
        snprintf(path, sizeof path, "%s/%s", dir, file[i]);
        st = wise_table_load_csv(path, 0, &t[i], &err);
    }
    snprintf(path, sizeof path, "%s/aero_derivatives.csv", dir);
    if (st == WISE_OK) st = wise_csv_load(path, &csv, &err);
    for (i = 0; i < 21 && st == WISE_OK; i++) st = wise_csv_record(csv, names[i], &dv[i], &err);
    if (st == WISE_OK) {
        wise_craft_get_def(craft, &cd);
        d.cl = t[0], d.cd = t[1], d.cm = t[2];
        d.wing_area = cd.wing_area, d.chord = cd.chord, d.span = cd.span;
        if ((st = wise_model_aero_tables(&d, &m)) == WISE_OK && (st = wise_craft_set_model(craft, WISE_SLOT_AERO, &m)) != WISE_OK)
            wise_model_release(&m);
    } else if (err.line > 0)
        cli_error("%s:%ld: %s\n", err.source, err.line, err.message);
    else
        cli_error("%s: %s\n", err.source, err.message);
    wise_csv_destroy(csv);
    for (i = 0; i < 3; i++) wise_table_destroy(t[i]);
    return st;
}

/* Prints why a craft could not be read or built. */
static void craft_error(const char *what, const wise_error_info *e, wise_status st)
{
    if (e->message[0] && e->line > 0) cli_error("%s:%ld: %s\n", e->source, e->line, e->message);
    else if (e->message[0]) cli_error("the craft %s: %s\n", what, e->message);
    else cli_error("the craft %s: %s\n", what, wise_status_str(st));
}

int cli_craft(const cli_option *opts, int nopts, wise_craft **out)
{
    wise_craft_options o;
    wise_error_info e = wise_error_info_default();
    const char *what = cli_get(opts, nopts, "craft");
    wise_status st;
    if (!cli_craft_options(opts, nopts, &o)) return 0;
    if (!what) what = wise_design_builtin_name(0);
    if ((st = wise_craft_load(what, &o, out, &e)) != WISE_OK) {
        craft_error(what, &e, st);
        return 0;
    }
    if (cli_get(opts, nopts, "aero") && load_aero(*out, cli_get(opts, nopts, "aero")) != WISE_OK) {
        cli_error("cannot use the tables in %s\n", cli_get(opts, nopts, "aero"));
        wise_craft_destroy(*out);
        *out = NULL;
        return 0;
    }
    return 1;
}

int cli_scenario_craft(const cli_option *opts, int nopts, wise_scenario *sc)
{
    wise_error_info e = wise_error_info_default();
    const char *what = cli_get(opts, nopts, "craft");
    wise_status st;
    if (!what) return 1;
    if ((st = wise_scenario_set_craft(sc, what, &e)) != WISE_OK) {
        craft_error(what, &e, st);
        return 0;
    }
    return 1;
}

int cli_cruise(const wise_craft *craft, double *speed, double *height)
{
    wise_craft_def d = wise_craft_def_default();
    if (!isnan(*speed) && !isnan(*height)) return 1;
    if (wise_craft_get_def(craft, &d) != WISE_OK || !(d.cruise_speed > 0)) {
        cli_error("the craft gives no cruise ([craft] cruise_speed and cruise_height): give --speed and --height\n");
        return 0;
    }
    if (isnan(*speed)) *speed = d.cruise_speed;
    if (isnan(*height)) *height = d.cruise_height;
    return 1;
}
