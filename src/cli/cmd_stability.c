/* wise stability: Irodov's height stability of a craft's aerodynamics over its envelope and at a
 * trim, with the longitudinal roots with and without the height's coupling. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "cli.h"

#define DEG (3.14159265358979323846 / 180.0)

static const char stab_help[] =
    "usage: wise stability [--speed V] [--height H] [--mass M] [craft options]\n"
    "\n"
    "Static height stability after Irodov: the aerodynamic centre in pitch x_alpha = -Cm_alpha/CL_alpha\n"
    "and in height x_h = -Cm_h/CL_h (h = H/c), in chords aft of the CG; the craft is stable in height\n"
    "where x_alpha - x_h > 0. Prints the margin over an alpha by H map, the same at a level trim at V\n"
    "and H, the longitudinal roots there with and without the height's coupling, and a verdict naming\n"
    "where the margin is negative.\n"
    "\n"
    "  --speed V             airspeed of the map and the trim, m/s (default the craft's cruise)\n"
    "  --height H            the trim's height H, m (default the craft's cruise height)\n"
    "  --mass M              the trim's mass, kg (default the craft's)\n";

static void print_roots(const char *title, const double *re, const double *im)
{
    int i;
    printf("%s:", title);
    for (i = 0; i < 5; i++) {
        if (im[i] < 0) continue;
        if (im[i] > 0) printf("  %.4f +-%.4fi", cli_z(re[i], 4), im[i]);
        else printf("  %.4f", cli_z(re[i], 4));
    }
    printf("  (1/s)\n");
}

int cmd_stability(int argc, char **argv)
{
    cli_option o[] = {{"speed", 1, NULL}, {"height", 1, NULL}, {"mass", 1, NULL}, {"help", 0, NULL},
                      CLI_CRAFT_OPTIONS};
    const int n = (int)(sizeof o / sizeof o[0]);
    const char *pos[1];
    static const double hs[] = {0, 0.25, 0.5, 1, 1.5, 2, 2.5, 3};
    enum { NA = 9, NH = sizeof hs / sizeof hs[0] };
    double al[NA], V = NAN, amin = 1e9, amax = -1e9, hmin = 1e9, hmax = -1e9, worst = 1e9, wa = 0, wh = 0;
    wise_height_stability map[NA * NH];
    wise_trim_request r = wise_trim_request_default();
    wise_stability_trim t = wise_stability_trim_default();
    wise_craft *craft = NULL;
    wise_status st;
    int npos, i, j, bad = 0, ground = 0;
    if (!cli_parse(argc, argv, 2, o, n, pos, 0, &npos, "stability")) return 2;
    if (cli_get(o, n, "help")) {
        fputs(stab_help, stdout);
        cli_print_craft_help(stdout);
        return 0;
    }
    if (cli_get(o, n, "speed") && !cli_number(cli_get(o, n, "speed"), "speed", 1, 100, &V)) return 2;
    if (cli_get(o, n, "height") && !cli_number(cli_get(o, n, "height"), "height", 0, 50, &r.height)) return 2;
    if (cli_get(o, n, "mass") && !cli_number(cli_get(o, n, "mass"), "mass", 100, 100000, &r.mass)) return 2;
    if (!cli_craft(o, n, &craft)) return 2;
    if (!cli_cruise(craft, &V, &r.height)) {
        wise_craft_destroy(craft);
        return 2;
    }
    r.airspeed = V;
    for (i = 0; i < NA; i++) al[i] = (-2.0 + 2.0 * i) * DEG;
    if ((st = wise_height_stability_map(craft, V, al, NA, hs, NH, map)) != WISE_OK) {
        cli_error("the map failed: %s\n", wise_status_str(st));
        wise_craft_destroy(craft);
        return 1;
    }
    printf("height stability margin x_alpha - x_h, chords (> 0 stable; '*' unstable, '-' CL does not change with H: a table's clamped edge), V = %g m/s\n", V);
    printf("%9s", "alpha\\H m");
    for (j = 0; j < NH; j++) printf(" %8.2f", hs[j]);
    printf("\n");
    for (i = 0; i < NA; i++) {
        printf("%9.1f", al[i] / DEG);
        for (j = 0; j < NH; j++) {
            const wise_height_stability *p = &map[i * NH + j];
            if (p->verdict == WISE_HEIGHT_NO_GROUND) {
                printf(" %8s", "-");
                continue;
            }
            ground++;
            printf(" %7.3f%c", cli_z(p->margin, 3), p->verdict == WISE_HEIGHT_UNSTABLE ? '*' : ' ');
            if (p->margin < worst) worst = p->margin, wa = p->alpha, wh = p->height;
            if (p->verdict == WISE_HEIGHT_UNSTABLE) {
                bad++;
                amin = fmin(amin, p->alpha), amax = fmax(amax, p->alpha);
                hmin = fmin(hmin, p->height), hmax = fmax(hmax, p->height);
            }
        }
        printf("\n");
    }
    st = wise_height_stability_trim(craft, &r, &t);
    if (st == WISE_OK) {
        const wise_height_stability *p = &t.point;
        printf("\nat the level trim, V = %g m/s, H = %g m: alpha %.3f deg, elevator %.3f deg\n", V, r.height,
               t.alpha / DEG, cli_z(t.elevator / DEG, 3));
        printf("CL %.4f  CL_alpha %.4f /rad  CL_h %.4f  Cm_alpha %.4f /rad  Cm_h %.4f\n", p->cl, p->cl_alpha, p->cl_h,
               p->cm_alpha, p->cm_h);
        printf("x_alpha %.4f c  x_h %.4f c  margin %.4f c: %s\n", p->x_alpha, p->x_h, p->margin,
               wise_height_verdict_name(p->verdict));
        print_roots("longitudinal roots (u, w, q, theta, z)", t.re, t.im);
        print_roots("the same without the height's coupling", t.re_fixed, t.im_fixed);
    } else
        printf("\nno level trim at V = %g m/s, H = %g m: %s\n", V, r.height, wise_status_str(st));
    if (bad == 0)
        printf("verdict: stable in height at all %d points of the map in ground effect (least margin %.3f c at alpha "
               "%.0f deg, H %.2f m)\n", ground, worst, wa / DEG, wh);
    else
        printf("verdict: NOT stable in height at %d of %d points: alpha %.0f to %.0f deg, H %.2f to %.2f m (least "
               "margin %.3f c at alpha %.0f deg, H %.2f m)\n", bad, ground, amin / DEG, amax / DEG, hmin, hmax, worst,
               wa / DEG, wh);
    wise_craft_destroy(craft);
    return 0;
}
