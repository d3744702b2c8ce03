/* Core benchmark: derivative evaluations and RK4 steps per second, gravity-only and with four
 * trivial callback models, and the bytes a step allocates. Prints figures; asserts nothing. */
#include <stdlib.h>
#include <wise/wise.h>
#include "bench.h"

static wise_status trivial(void *ctx, const wise_condition *c, wise_wrench *out)
{
    (void)ctx;
    out->force.x = 1.0; out->force.y = 0.0; out->force.z = -0.5 * c->mass;
    out->moment.x = 0.0; out->moment.y = 0.1; out->moment.z = 0.0;
    return WISE_OK;
}

static wise_craft *craft_with(int trivial_models)
{
    wise_craft_def d = wise_craft_def_default();
    wise_craft *c = NULL;
    wise_model g = wise_model_gravity(), m = wise_model_default();
    int i;
    d.mass = 3200;
    d.inertia.ixx = 9242; d.inertia.iyy = 31513; d.inertia.izz = 37088;
    d.inertia.jxy = -8; d.inertia.jxz = 2638; d.inertia.jyz = 3;
    if (wise_craft_create(&d, &c) != WISE_OK) exit(1);
    m.wrench = trivial;
    if (trivial_models)
        for (i = 0; i < WISE_SLOT_COUNT; i++) wise_craft_set_model(c, (wise_slot)i, &m);
    else
        wise_craft_set_model(c, WISE_SLOT_GRAVITY, &g);
    return c;
}

static void measure(const char *label, int trivial_models)
{
    wise_craft *c = craft_with(trivial_models);
    wise_state *s = NULL;
    wise_derivative d;
    wise_vec3 v = {40, 0, 0};
    double deriv_rate, step_rate;
    size_t before;
    long steps = 0;
    wise_state_create(c, &s);
    wise_state_set_vel_body(s, v);
    BENCH_RATE(0.5, 10000, wise_derivatives(c, s, &d), deriv_rate);
    before = bench_allocated;
    BENCH_RATE(0.5, 10000, (wise_step(c, s, 1e-4), steps++), step_rate);
    printf("%-34s %12.0f derivatives/s %12.0f RK4 steps/s  %.1f bytes allocated/step\n", label,
           deriv_rate, step_rate, (double)(bench_allocated - before) / (double)steps);
    wise_state_destroy(s);
    wise_craft_destroy(c);
}

int main(void)
{
    printf("== bench_core (one core; figures vary with the machine)\n");
    measure("gravity only", 0);
    measure("four trivial callback models", 1);
    return 0;
}
