/* WiSE-8 benchmark: force queries and RK4 steps per second of the built-in craft in the air at
 * 40 m/s, H 1.7 m, with its default four slots (the hull's hydro slot, dry, still immerses the
 * hull to find it dry) and with the hydro slot empty. Prints figures; asserts nothing. */
#include <math.h>
#include <stdlib.h>
#include <wise/wise.h>
#include "bench.h"

typedef struct rates {
    double queries, steps, bytes_per_step;
} rates;

static int measure(int hydro, rates *out)
{
    wise_wise8_options o = wise_wise8_options_default();
    wise_craft *c = NULL;
    wise_state *s = NULL, *start = NULL;
    wise_forces f = wise_forces_default();
    wise_vec3 v = {40 * cos(-0.0248), 0, 40 * sin(-0.0248)}, p = {0, 0, -1.7};
    wise_controls u = {0.0124, 0, 0, 0.297};
    size_t before;
    long steps = 0;
    o.hydro = hydro;
    if (wise_wise8_create(&o, &c) != WISE_OK) return 1;
    wise_state_create(c, &s);
    wise_state_set_vel_body(s, v);
    wise_state_set_pos_ned(s, p);
    wise_state_set_controls(s, u);
    wise_state_create(c, &start);
    wise_state_copy(start, s);
    BENCH_RATE(0.5, 10000, wise_craft_forces(c, s, &f), out->queries);
    before = bench_allocated;
    /* restart from the cruise point every 1000 steps (1 s) so the craft stays in the air */
    BENCH_RATE(1.0, 1000, (wise_step(c, s, 1e-3), steps++, (steps % 1000 == 0 ? wise_state_copy(s, start) : 0)),
               out->steps);
    out->bytes_per_step = (double)(bench_allocated - before) / (double)steps;
    wise_state_destroy(s);
    wise_state_destroy(start);
    wise_craft_destroy(c);
    return 0;
}

int main(void)
{
    rates all, dry;
    if (measure(WISE_WISE8_HYDRO_HULL, &all) != 0 || measure(WISE_WISE8_HYDRO_NONE, &dry) != 0) return 1;
    printf("== bench_wise8 (the WiSE-8 in the air at 40 m/s, H 1.7 m; one core)\n");
    printf("%-40s %10.0f force queries/s %10.0f RK4 steps/s  %.1f bytes allocated/step\n",
           "all four slots (hull hydro, dry)", all.queries, all.steps, all.bytes_per_step);
    printf("%-40s %10.0f force queries/s %10.0f RK4 steps/s  %.1f bytes allocated/step\n",
           "aero + propulsion + gravity", dry.queries, dry.steps, dry.bytes_per_step);
    printf("the dry hull's share of a step: %.0f %%\n", 100.0 * (1.0 - all.steps / dry.steps));
    return 0;
}
