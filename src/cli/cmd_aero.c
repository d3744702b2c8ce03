/* wise aero: a craft's CL, CD and Cm tables and derivatives from its lifting surfaces. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include "cli.h"

#define DEG (3.14159265358979323846 / 180.0)

static const char aero_help[] =
    "usage: wise aero CRAFT|FILE [--out DIR] [--force] [--speed V] [--alpha FROM:TO:STEP]\n"
    "                 [--heights H1,H2,...]\n"
    "\n"
    "Computes a craft's ground-effect aerodynamics from its lifting surfaces by a vortex lattice with\n"
    "the ground as a mirror plane parallel to the free stream, and writes aero_cl.csv, aero_cd.csv,\n"
    "aero_cm.csv (by alpha and H) and aero_derivatives.csv in the data files' dialect, and prints\n"
    "the derivatives as craft.ini's [derivatives] lines, in the craft's own reading of the rates\n"
    "([aero] rates). CRAFT is a shipped craft's name or a craft folder whose craft.ini has [surface\n"
    "NAME] sections (the WiSE-8's: data/crafts/wise8/); FILE is a file of a [reference] section\n"
    "(area, chord, span, float_height; airspeed and viscosity for the profile drag) and [surface\n"
    "NAME] sections (docs/aero-from-geometry.md). Prints the free-air and in-ground coefficients at\n"
    "a few angles.\n"
    "\n"
    "  --out DIR             the folder the tables go to (default: the craft's folder, or the\n"
    "                        current one for a FILE; a shipped craft needs one)\n"
    "  --force               replace tables already there\n"
    "  --speed V             a craft's airspeed, m/s, for the profile drag's Reynolds number and\n"
    "                        the rate derivatives (default: its [craft] cruise_speed)\n"
    "  --alpha FROM:TO:STEP  the angles of attack, deg (default -2:16:2)\n"
    "  --heights LIST        the heights H, m, increasing, comma-separated (default\n"
    "                        0,0.25,0.5,0.75,1,1.5,2,2.5,3,4,6,10)\n";

static int alpha_axis(const char *t, double *a, size_t *n)
{
    double lo, hi, st;
    char extra;
    if (sscanf(t, "%lf:%lf:%lf%c", &lo, &hi, &st, &extra) != 3 || !(st > 0) || !(hi > lo) || lo < -30 || hi > 30 ||
        (hi - lo) / st > 200) {
        cli_error("--alpha wants FROM:TO:STEP in degrees within -30..30, at most 200 steps, not '%s'\n", t);
        return 0;
    }
    for (*n = 0; lo + *n * st <= hi + 1e-9; (*n)++) a[*n] = (lo + *n * st) * DEG;
    return *n >= 2;
}

static int height_axis(const char *t, double *h, size_t *n)
{
    char buf[1024], *p, *end;
    snprintf(buf, sizeof buf, "%s", t);
    *n = 0;
    for (p = strtok(buf, ","); p && *n < 200; p = strtok(NULL, ",")) {
        h[*n] = strtod(p, &end);
        if (end == p || *end || !isfinite(h[*n]) || h[*n] < 0 || h[*n] > 1000 || (*n > 0 && !(h[*n] > h[*n - 1]))) {
            cli_error("--heights wants increasing heights >= 0 m, comma-separated, not '%s'\n", t);
            return 0;
        }
        (*n)++;
    }
    if (*n < 2) cli_error("--heights wants at least two heights\n");
    return *n >= 2;
}

/* The lattice of a craft (a shipped name, a folder or its craft.ini) or of a lattice file, at
 * speed (m/s; 0: the craft's cruise); *is_folder says whether it is a folder, *rates the craft's
 * reading of its rate derivatives. Prints why not and returns 0. */
static int open_lattice(const char *what, double speed, wise_lattice **out, int *is_folder, int *rates)
{
    wise_error_info err = wise_error_info_default();
    wise_design *d = NULL;
    wise_status st;
    struct stat sb;
    size_t n = strlen(what);
    int lattice_file = n > 4 && strcmp(what + n - 4, ".ini") == 0 && (n < 9 || strcmp(what + n - 9, "craft.ini") != 0);
    *is_folder = !lattice_file && stat(what, &sb) == 0 && S_ISDIR(sb.st_mode);
    *rates = WISE_RATES_PER_RAD_S;
    if (lattice_file && speed > 0) {
        cli_error("%s: a surfaces file gives its airspeed in [reference]; --speed is for a craft\n", what);
        return 0;
    }
    if (lattice_file) st = wise_lattice_load(what, out, &err);
    else if ((st = wise_design_open(what, &d, &err)) == WISE_OK) {
        /* the derivatives are printed in the craft's own reading of its rates, and the profile
         * drag's Reynolds number is the cruise's unless told */
        wise_craft_options opt = wise_craft_options_default();
        wise_craft *c = NULL;
        wise_craft_info info = wise_craft_info_default();
        wise_craft_def def = wise_craft_def_default();
        opt.hydro = WISE_HYDRO_NONE;
        if ((st = wise_design_build(d, &opt, &c, &err)) == WISE_OK && (st = wise_craft_get_info(c, &info)) == WISE_OK &&
            (st = wise_craft_get_def(c, &def)) == WISE_OK)
            *rates = info.rates;
        wise_craft_destroy(c);
        if (st == WISE_OK && !(speed > 0)) speed = def.cruise_speed;
        if (st == WISE_OK && !(speed > 0)) {
            cli_error("%s gives no cruise ([craft] cruise_speed): say the airspeed with --speed V\n", what);
            wise_design_destroy(d);
            return 0;
        }
        if (st == WISE_OK) st = wise_design_lattice(d, speed, out, &err);
    }
    wise_design_destroy(d);
    if (st == WISE_OK) return 1;
    if (err.line > 0) cli_error("%s:%ld: %s\n", err.source, err.line, err.message);
    else cli_error("%s: %s\n", what, err.message[0] ? err.message : wise_status_str(st));
    return 0;
}

int cmd_aero(int argc, char **argv)
{
    cli_option o[] = {{"out", 1, NULL}, {"force", 0, NULL}, {"alpha", 1, NULL}, {"heights", 1, NULL}, {"help", 0, NULL},
                      {"speed", 1, NULL}};
    const int n = (int)(sizeof o / sizeof o[0]);
    const char *pos[1], *dir;
    double alpha[256], height[256] = {0, 0.25, 0.5, 0.75, 1, 1.5, 2, 2.5, 3, 4, 6, 10};
    size_t na = 0, nh = 12, panels = 0, i, raised = 0;
    double speed = 0;
    int npos;
    wise_lattice *lat = NULL;
    wise_aero_derivatives der;
    int folder = 0, rates = WISE_RATES_PER_RAD_S;
    wise_error_info err = wise_error_info_default();
    wise_lattice_def def = wise_lattice_def_default();
    wise_status st;
    if (!cli_parse(argc, argv, 2, o, n, pos, 1, &npos, "aero")) return 2;
    if (cli_get(o, n, "help")) {
        fputs(aero_help, stdout);
        return 0;
    }
    if (npos != 1) {
        cli_error("which craft or surfaces file? (see 'wise aero --help')\n");
        return 2;
    }
    if (cli_get(o, n, "alpha")) {
        if (!alpha_axis(cli_get(o, n, "alpha"), alpha, &na)) return 2;
    } else
        for (na = 0; na < 10; na++) alpha[na] = (-2.0 + 2.0 * (double)na) * DEG;
    if (cli_get(o, n, "heights") && !height_axis(cli_get(o, n, "heights"), height, &nh)) return 2;
    if (cli_get(o, n, "speed") && !cli_number(cli_get(o, n, "speed"), "speed", 1, 400, &speed)) return 2;
    if (!open_lattice(pos[0], speed, &lat, &folder, &rates)) return 1;
    dir = cli_get(o, n, "out");
    if (!dir && folder) dir = pos[0];
    else if (!dir && strlen(pos[0]) > 4 && strcmp(pos[0] + strlen(pos[0]) - 4, ".ini") == 0) dir = ".";
    if (!dir) {
        cli_error("'%s' is a shipped craft, compiled in: say where the tables go with --out DIR\n", pos[0]);
        wise_lattice_destroy(lat);
        return 2;
    }
    {
        /* a folder of one level made for the tables; "tables/" names the files without a double slash */
        static char out[4096];
        struct stat sb;
        size_t len = strlen(dir);
        while (len > 1 && dir[len - 1] == '/') len--;
        if (len >= sizeof out) {
            cli_error("--out: the folder's name is longer than %zu characters\n", sizeof out - 1);
            wise_lattice_destroy(lat);
            return 2;
        }
        memcpy(out, dir, len);
        out[len] = '\0';
        dir = out;
        if (stat(dir, &sb) != 0 && mkdir(dir, 0777) != 0) {
            cli_error("--out %s: cannot make the folder: %s\n", dir, strerror(errno));
            wise_lattice_destroy(lat);
            return 1;
        }
    }
    wise_lattice_panels(lat, &panels);
    wise_lattice_get_def(lat, &def);
    printf("surfaces: %s, %zu panels; S %.3f m^2, c %.3f m, b %.3f m\n", pos[0], panels, def.wing_area, def.chord,
           def.span);
    printf("%9s %8s %8s %8s %8s %8s %8s\n", "alpha deg", "CL free", "CD free", "Cm free", "CL H=0", "CD H=0", "Cm H=0");
    for (i = 0; i < na; i += (na > 6 ? 2 : 1)) {
        wise_lattice_condition c = wise_lattice_condition_default();
        wise_lattice_result rf = wise_lattice_result_default(), rg = wise_lattice_result_default();
        c.alpha = alpha[i];
        if ((st = wise_lattice_solve(lat, &c, &rf, &err)) != WISE_OK) break;
        c.free_air = 0;
        c.height = height[0];
        if (wise_lattice_solve(lat, &c, &rg, NULL) != WISE_OK) {
            printf("%9.2f %8.4f %8.4f %8.4f %8s %8s %8s\n", alpha[i] / DEG, rf.cl, rf.cd, cli_z(rf.cm, 4), "touches",
                   "", "");
            continue;
        }
        printf("%9.2f %8.4f %8.4f %8.4f %8.4f %8.4f %8.4f\n", alpha[i] / DEG, rf.cl, rf.cd, cli_z(rf.cm, 4), rg.cl,
               rg.cd, cli_z(rg.cm, 4));
    }
    if (st == WISE_OK)
        st = wise_lattice_write_csv(lat, dir, alpha, na, height, nh, cli_get(o, n, "force") != NULL, &raised, &err);
    if (st == WISE_OK) st = wise_lattice_derivatives(lat, 2 * DEG, height[nh / 2], 0, rates, &der, &err);
    wise_lattice_destroy(lat);
    if (st != WISE_OK) {
        if (st == WISE_E_EXISTS) cli_error("%s exists: not replaced (--force replaces it)\n", err.source);
        else cli_error("%s\n", err.message[0] ? err.message : wise_status_str(st));
        return 1;
    }
    printf("wrote: %s/aero_cl.csv, aero_cd.csv, aero_cm.csv (%zu alphas by %zu heights), aero_derivatives.csv\n", dir,
           na, nh);
    {
        static const char *const names[21] = {"CXq", "CZq", "Cmq", "CYp", "Clp", "Cnp", "CYr", "Clr", "Cnr", "CYbeta",
                                              "Clbeta", "Cnbeta", "CXde", "CZde", "Cmde", "CYda", "Clda", "Cnda",
                                              "CYdr", "Cldr", "Cndr"};
        const double *v = &der.cxq;
        int nd = rates == WISE_RATES_NONDIMENSIONAL;
        printf("the derivatives for craft.ini (its [derivatives] are not changed; [aero] rates = %s):\n"
               "[derivatives]\n", nd ? "nondimensional" : "per-rad-s");
        for (i = 0; i < 21; i++) printf("%s = %.6g %s\n", names[i], v[i], i < 9 ? (nd ? "1" : "1/(rad/s)") : "1/rad");
    }
    if (raised)
        printf("note: at %zu of the %zu points a surface would touch the water; they hold the values at the least "
               "height clear of it\n", raised, na * nh);
    return 0;
}
