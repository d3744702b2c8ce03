/* wise trim / wise modes: steady flight or rest, and the linear modes about it. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "cli.h"

#define DEG (3.14159265358979323846 / 180.0)

static const char trim_help[] =
    "usage: wise trim [--speed V] [--height H] [--mass M] [--turn-rate DEG_S | --bank DEG | --rest]\n"
    "       wise modes [the same options]\n"
    "\n"
    "Trims the craft (--craft; the default one otherwise): straight level flight at airspeed V (m/s)\n"
    "and height H (m above the floating height), by default the craft's cruise ([craft]\n"
    "cruise_speed and cruise_height), a steady coordinated level turn at a turn rate (deg/s,\n"
    "positive right) or bank (deg), or floating at rest (--rest). Prints one 'label: value unit'\n"
    "line per result; 'wise modes' then prints the craft's modes about that trim.\n"
    "\n"
    "  --speed V             airspeed, m/s (1 to 100)\n"
    "  --height H            height H, m (0 to 50)\n"
    "  --mass M              mass, kg (default: the craft's design mass)\n"
    "  --turn-rate DEG_S     trim a turn at this rate\n"
    "  --bank DEG            trim a turn at this bank\n"
    "  --rest                trim floating at rest (no --speed or --height)\n"
    "  --pilot               (modes) also the roots with the built-in pilot's loops closed\n";

static void print_trim(const wise_trim_request *r, const wise_trim_result *o)
{
    if (r->kind == WISE_TRIM_REST) {
        printf("height: %.4f m\n", cli_z(o->height, 4));
        printf("theta: %.3f deg\n", cli_z(o->theta / DEG, 3));
    } else {
        printf("airspeed: %.3f m/s\n", cli_z(r->airspeed, 3));
        printf("height: %.4f m\n", cli_z(r->height, 4));
        printf("alpha: %.3f deg\n", cli_z(o->alpha / DEG, 3));
        printf("theta: %.3f deg\n", cli_z(o->theta / DEG, 3));
        if (r->kind == WISE_TRIM_TURN) {
            printf("bank: %.3f deg\n", cli_z(o->phi / DEG, 3));
            printf("sideslip: %.3f deg\n", cli_z(o->beta / DEG, 3));
            printf("turn rate: %.4f deg/s\n", cli_z(o->turn_rate / DEG, 4));
            printf("turn radius: %.1f m\n", cli_z(r->airspeed / fabs(o->turn_rate), 1));
        }
        printf("elevator: %.3f deg\n", cli_z(o->controls.elevator / DEG, 3));
        printf("aileron: %.3f deg\n", cli_z(o->controls.aileron / DEG, 3));
        printf("rudder: %.3f deg\n", cli_z(o->controls.rudder / DEG, 3));
        printf("power: %.4f\n", cli_z(o->controls.power, 4));
        printf("thrust: %.1f N\n", cli_z(o->thrust, 1));
    }
    printf("residual: %.2e m/s^2\n", o->residual);
    printf("iterations: %d\n", o->iterations);
}

/* A root's period and halving (or doubling) time columns: a real root has no period, and a
 * neutral one (a heading, a position) no halving time. */
static void root_columns(double re, double period, double t_half, double t_double, char p[32], char half[32])
{
    if (t_half > 0) snprintf(half, 32, "%.2f", t_half);
    else if (t_double > 0) snprintf(half, 32, "x2 %.2f", t_double);
    else snprintf(half, 32, "-");
    if (period > 0) snprintf(p, 32, "%.2f", period);
    else snprintf(p, 32, "-");
    if (fabs(re) < 1e-6 && period <= 0) snprintf(half, 32, "neutral");
}

static void print_modes(const wise_mode *m, size_t n)
{
    size_t k;
    printf("%-26s %10s %10s %9s %8s %9s %9s\n", "mode", "real 1/s", "imag 1/s", "wn rad/s", "zeta",
           "period s", "t_half s");
    for (k = 0; k < n; k++) {
        char half[32], period[32];
        root_columns(m[k].re, m[k].period, m[k].time_to_half, m[k].time_to_double, period, half);
        printf("%-26s %10.4f %10.4f %9.4f %8.3f %9s %9s\n", wise_mode_name(m[k].kind), cli_z(m[k].re, 4),
               cli_z(m[k].im, 4), cli_z(m[k].omega_n, 4), m[k].zeta, period, half);
    }
    printf("(t_half: time to half amplitude; 'x2': an unstable root, time to double)\n");
}

/* The craft with the built-in pilot's proportional and rate terms closed around it (its
 * integrators left out: they only trim the steady state), at the trim: A + B K, where K holds
 * the bank, sideslip, pitch-through-height and airspeed loops of the craft's own pilot
 * ([pilot]), the surfaces' loops scaled by q_ref / q at the trim as the pilot scales them. */
static int print_pilot_roots(const wise_craft *craft, const wise_state *s)
{
    enum { NX = WISE_LINEAR_NX, NU = WISE_LINEAR_NU };
    double a[NX * NX], b[NX * NU], k[NU * NX], acl[NX * NX], re[NX], im[NX], V, u0, w0, q, scale;
    wise_pilot_def d = wise_pilot_def_default();
    wise_condition c = wise_condition_default();
    wise_vec3 v;
    int i, j, n;
    if (wise_linearize(craft, s, a, b) != WISE_OK || wise_state_get_vel_body(s, &v) != WISE_OK ||
        wise_craft_pilot_def(craft, &d) != WISE_OK || wise_craft_condition(craft, s, &c) != WISE_OK)
        return 0;
    u0 = v.x;
    w0 = v.z;
    V = sqrt(u0 * u0 + v.y * v.y + w0 * w0);
    q = 0.5 * c.air.density * c.airspeed * c.airspeed;
    scale = fmin(fmax(d.q_ref / q, 1.0 / d.max_gain_scale), d.max_gain_scale);
    memset(k, 0, sizeof k);
    /* elevator (positive nose down): kp (theta - theta_cmd) + kq q, theta_cmd = height_kp dz +
     * height_kd dz' (H = -z), with dz' the linear model's own z row */
    k[0 * NX + WISE_LX_THETA] = d.pitch_kp;
    k[0 * NX + WISE_LX_Q] = d.pitch_kq;
    k[0 * NX + WISE_LX_Z] -= d.pitch_kp * d.height_kp;
    for (j = 0; j < NX; j++) k[0 * NX + j] -= d.pitch_kp * d.height_kd * a[WISE_LX_Z * NX + j];
    /* aileron: -kp phi - kd p; rudder: -kp beta + kr r, beta = v / V */
    k[1 * NX + WISE_LX_PHI] = -d.bank_kp;
    k[1 * NX + WISE_LX_P] = -d.bank_kd;
    k[2 * NX + WISE_LX_V] = -d.beta_kp / V;
    k[2 * NX + WISE_LX_R] = d.beta_kr;
    /* power: -kp dV, dV = (u du + w dw) / V */
    k[3 * NX + WISE_LX_U] = -d.speed_kp * u0 / V;
    k[3 * NX + WISE_LX_W] = -d.speed_kp * w0 / V;
    for (i = 0; i < NX; i++)
        for (j = 0; j < NX; j++) {
            double sum = a[i * NX + j];
            for (n = 0; n < NU; n++) sum += b[i * NU + n] * (n < 3 ? scale : 1.0) * k[n * NX + j]; /* power: unscaled */
            acl[i * NX + j] = sum;
        }
    if (wise_eigenvalues(acl, NX, re, im) != WISE_OK) return 0;
    printf("\nclosed loop with the pilot (its proportional and rate terms; integrators left out):\n");
    printf("%10s %10s %9s %8s %9s %9s\n", "real 1/s", "imag 1/s", "wn rad/s", "zeta", "period s", "t_half s");
    for (i = 0; i < NX; i++) {
        double wn = hypot(re[i], im[i]), zeta = wn > 1e-6 ? -re[i] / wn : 1.0;
        char period[32], half[32];
        if (im[i] < 0) continue; /* each pair once */
        root_columns(re[i], im[i] > 1e-6 ? 2.0 * 3.14159265358979323846 / im[i] : 0.0,
                     re[i] < 0 ? log(2.0) / -re[i] : 0.0, re[i] > 0 ? log(2.0) / re[i] : 0.0, period, half);
        printf("%10.4f %10.4f %9.4f %8.3f %9s %9s\n", cli_z(re[i], 4), cli_z(im[i], 4), cli_z(wn, 4), zeta, period, half);
    }
    return 1;
}

int cmd_trim(int argc, char **argv, int modes)
{
    cli_option o[] = {{"speed", 1, NULL}, {"height", 1, NULL}, {"mass", 1, NULL}, {"turn-rate", 1, NULL},
                      {"bank", 1, NULL}, {"rest", 0, NULL}, {"help", 0, NULL}, {"pilot", 0, NULL},
                      CLI_CRAFT_OPTIONS};
    const int n = (int)(sizeof o / sizeof o[0]);
    const char *cmd = modes ? "modes" : "trim", *pos[1];
    int npos;
    wise_trim_request r = wise_trim_request_default();
    wise_trim_result res = wise_trim_result_default();
    wise_craft *craft = NULL;
    wise_state *s = NULL;
    wise_status st;
    double v;
    if (!cli_parse(argc, argv, 2, o, n, pos, 0, &npos, cmd)) return 2;
    if (cli_get(o, n, "help")) {
        fputs(trim_help, stdout);
        cli_print_craft_help(stdout);
        return 0;
    }
    if (cli_get(o, n, "speed")) {
        if (!cli_number(cli_get(o, n, "speed"), "speed", 1, 100, &r.airspeed)) return 2;
    }
    if (cli_get(o, n, "height")) {
        if (!cli_number(cli_get(o, n, "height"), "height", 0, 50, &r.height)) return 2;
    }
    if (cli_get(o, n, "mass")) {
        if (!cli_number(cli_get(o, n, "mass"), "mass", 100, 100000, &r.mass)) return 2;
    }
    if ((cli_get(o, n, "turn-rate") != NULL) + (cli_get(o, n, "bank") != NULL) + (cli_get(o, n, "rest") != NULL) > 1) {
        cli_error("--turn-rate, --bank and --rest exclude each other\n");
        return 2;
    }
    if (cli_get(o, n, "turn-rate")) {
        if (!cli_number(cli_get(o, n, "turn-rate"), "turn-rate", -60, 60, &v)) return 2;
        if (v == 0) {
            cli_error("--turn-rate must not be 0 (that is level flight)\n");
            return 2;
        }
        r.kind = WISE_TRIM_TURN;
        r.turn_rate = v * DEG;
    }
    if (cli_get(o, n, "bank")) {
        if (!cli_number(cli_get(o, n, "bank"), "bank", -75, 75, &v)) return 2;
        r.kind = WISE_TRIM_TURN;
        r.bank = v * DEG;
        if (v == 0) r.kind = WISE_TRIM_LEVEL;
    }
    if (cli_get(o, n, "rest")) {
        /* at rest there is no airspeed and the height is the result, so neither can be asked for */
        if (cli_get(o, n, "speed") || cli_get(o, n, "height")) {
            cli_error("--rest floats the craft at rest: --%s does not apply\n", cli_get(o, n, "speed") ? "speed" : "height");
            return 2;
        }
        r.kind = WISE_TRIM_REST;
    }
    if (!cli_craft(o, n, &craft)) return 2;
    if (r.kind != WISE_TRIM_REST && !cli_cruise(craft, &r.airspeed, &r.height)) {
        wise_craft_destroy(craft);
        return 2;
    }
    wise_state_create(craft, &s);
    st = wise_trim(craft, &r, &res, s);
    if (st != WISE_OK) {
        if (res.limit != WISE_TRIM_LIMIT_NONE)
            cli_error("no trim: %s: %s is at its %s limit (best residual %.2e m/s^2 after %d iterations); "
                      "the best attempt:\n", wise_status_str(st), wise_trim_limit_name(res.limit),
                      res.limit_side < 0 ? "lower" : "upper", res.residual, res.iterations);
        else
            cli_error("no trim: %s (best residual %.2e m/s^2 after %d iterations); the best attempt:\n",
                      wise_status_str(st), res.residual, res.iterations);
        if (res.iterations > 0 || res.residual > 0) print_trim(&r, &res);
        wise_state_destroy(s);
        wise_craft_destroy(craft);
        return 1;
    }
    print_trim(&r, &res);
    if (modes) {
        wise_mode m[WISE_MAX_MODES];
        size_t count;
        st = wise_modes(craft, s, m, &count);
        if (st != WISE_OK) {
            cli_error("%s\n", wise_status_str(st));
            wise_state_destroy(s);
            wise_craft_destroy(craft);
            return 1;
        }
        printf("\n");
        print_modes(m, count);
        if (cli_get(o, n, "pilot") && !print_pilot_roots(craft, s)) {
            cli_error("the closed loop could not be formed at this trim\n");
            wise_state_destroy(s);
            wise_craft_destroy(craft);
            return 1;
        }
    }
    wise_state_destroy(s);
    wise_craft_destroy(craft);
    return 0;
}
