/* Swap one force model: a propeller of your own, tested alone, then flown in the WiSE-8.
 *
 * The model is the simplest one a propeller designer starts from, momentum theory's ideal
 * actuator disc with a figure of merit: it gives a finite static thrust where eq. 2-41 needs
 * its Vs floor. It is compared at the test bench with the built-in ESDU propeller (Table 2.4),
 * then swapped into the WiSE-8's propulsion slot to trim the thesis' cruise and fly it.
 * Build: cc swap_model.c $(pkg-config --cflags --libs wise) -lm -o swap_model */
#include <math.h>
#include <stdio.h>
#include <wise/wise.h>

typedef struct disc {
    double power_max;   /* shaft power at full setting, W */
    double disc_area;   /* A, m^2 */
    double efficiency;  /* figure of merit: ideal power over shaft power */
    double thrust_line; /* height of the thrust line above the CG, m (nose-down moment) */
    double sfc;         /* fuel per unit of shaft energy, kg/J */
} disc;

/* Ideal actuator disc: T = 2 rho A v_i (V + v_i) and eta P = T (V + v_i), solved for T by Newton
 * from the static thrust T0^3 = 2 rho A (eta P)^2, the exact answer at V = 0 and an upper bound
 * above it (f below is increasing and convex in T). */
static double disc_thrust(const disc *d, double power, double rho, double V)
{
    double p = d->efficiency * power, rhoA = rho * d->disc_area, T;
    int i;
    if (p <= 0.0) return 0.0;
    T = cbrt(2.0 * rhoA * p * p);
    for (i = 0; i < 50; i++) {
        double root = sqrt(V * V + 2.0 * T / rhoA), vi = 0.5 * (root - V);
        double f = T * (V + vi) - p, df = V + vi + T / (2.0 * rhoA * root);
        T -= f / df;
        if (fabs(f) < 1e-10 * p) break;
    }
    return T;
}

static wise_status disc_wrench(void *ctx, const wise_condition *c, wise_wrench *out)
{
    const disc *d = (const disc *)ctx;
    double T = disc_thrust(d, c->controls.power * d->power_max, c->air.density, c->vel_body.x > 0 ? c->vel_body.x : 0);
    wise_wrench w = {{T, 0.0, 0.0}, {0.0, -T * d->thrust_line, 0.0}};
    if (!isfinite(T)) return WISE_E_MODEL;
    *out = w;
    return WISE_OK;
}

static wise_status disc_fuel(void *ctx, const wise_condition *c, double *out)
{
    const disc *d = (const disc *)ctx;
    *out = d->sfc * c->controls.power * d->power_max;
    return WISE_OK;
}

static int fail(const char *what, wise_status st)
{
    fprintf(stderr, "%s: %s\n", what, wise_status_str(st));
    return 1;
}

int main(void)
{
    /* 300 HP (thesis Table 2.1), a 2.2 m propeller, the WiSE-8's thrust line, 0.26 kg/kWh */
    disc d = {300 * 745.7, 3.14159265 * 1.1 * 1.1, 0.75, 1.5, 0.26 / 3.6e6};
    wise_model mine = wise_model_default(), esdu = wise_model_default();
    wise_condition c = wise_condition_default();
    wise_craft *craft = NULL;
    wise_state *state = NULL;
    wise_trim_request req = wise_trim_request_default();
    wise_trim_result tr = wise_trim_result_default();
    wise_run_def run = wise_run_def_default();
    wise_run_result res = wise_run_result_default();
    wise_vec3 pos, vel;
    wise_status st;
    double V, H0, fuel;
    int i;

    mine.name = "actuator disc";
    mine.ctx = &d;
    mine.wrench = disc_wrench;
    mine.fuel_flow = disc_fuel;

    /* 1. The test bench: both models alone, full power, over the take-off's speeds. */
    if ((st = wise_wise8_propulsion(0, &esdu)) != WISE_OK) return fail("ESDU propeller", st);
    c.controls.power = 1.0;
    printf("  V [m/s]   disc T [N]   ESDU T [N]\n");
    for (i = 0; i <= 4; i++) {
        wise_wrench a, b;
        if ((st = wise_condition_set_air(&c, 10.0 * i, 0.0, 0.0)) != WISE_OK) return fail("condition", st);
        if ((st = wise_model_eval(&mine, &c, &a, &fuel)) != WISE_OK) return fail("disc", st);
        if ((st = wise_model_eval(&esdu, &c, &b, NULL)) != WISE_OK) return fail("ESDU", st);
        printf("  %7.1f   %10.0f   %10.0f\n", 10.0 * i, a.force.x, b.force.x);
    }
    printf("fuel flow at full power: %.4f kg/s\n", fuel);
    wise_model_release(&esdu);

    /* 2. In the WiSE-8: the craft takes the model; trim the thesis' cruise on it. */
    if ((st = wise_wise8_create(NULL, &craft)) != WISE_OK) return fail("WiSE-8", st);
    if ((st = wise_craft_set_model(craft, WISE_SLOT_PROP, &mine)) != WISE_OK) return fail("swap", st);
    if ((st = wise_state_create(craft, &state)) != WISE_OK) return fail("state", st);
    if ((st = wise_trim(craft, &req, &tr, state)) != WISE_OK) return fail("trim", st);
    printf("cruise trim on the disc (V 40 m/s, H 1.7 m): alpha %.3f deg, elevator %.3f deg, power %.1f %%\n",
           tr.alpha * 57.29578, tr.controls.elevator * 57.29578, 100.0 * tr.controls.power);

    /* 3. Fly it for 20 s with the trimmed controls held. */
    wise_state_get_pos_ned(state, &pos);
    H0 = -pos.z;
    run.t_end = 20.0;
    if ((st = wise_run(craft, state, &run, &res)) != WISE_OK) return fail("run", st);
    wise_state_get_pos_ned(state, &pos);
    wise_state_get_vel_body(state, &vel);
    V = sqrt(vel.x * vel.x + vel.y * vel.y + vel.z * vel.z);
    printf("after 20 s: V %.4f m/s, height change %.4f m, %ld steps\n", V, -pos.z - H0, res.steps);
    wise_state_destroy(state);
    wise_craft_destroy(craft);
    return 0;
}
