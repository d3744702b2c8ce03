/* WiSE-8 benchmark: force queries and RK4 steps per second of the built-in craft in the air at
 * 40 m/s, H 1.7 m. Prints figures; asserts nothing. */
#include <math.h>
#include <stdlib.h>
#include <wise/wise.h>
#include "bench.h"

int main(void)
{
    wise_craft *c = NULL;
    wise_state *s = NULL, *start = NULL;
    wise_forces f = wise_forces_default();
    wise_vec3 v = {40 * cos(-0.0246), 0, 40 * sin(-0.0246)}, p = {0, 0, -1.7};
    wise_controls u = {0.0122, 0, 0, 0.317};
    double q_rate, step_rate;
    size_t before;
    long steps = 0;
    if (wise_wise8_create(NULL, &c) != WISE_OK) return 1;
    wise_state_create(c, &s);
    wise_state_set_vel_body(s, v);
    wise_state_set_pos_ned(s, p);
    wise_state_set_controls(s, u);
    wise_state_create(c, &start);
    wise_state_copy(start, s);
    BENCH_RATE(0.5, 10000, wise_craft_forces(c, s, &f), q_rate);
    before = bench_allocated;
    /* restart from the cruise point every 1000 steps (1 s) so the craft stays in the air */
    BENCH_RATE(1.0, 1000, (wise_step(c, s, 1e-3), steps++, (steps % 1000 == 0 ? wise_state_copy(s, start) : 0)),
               step_rate);
    printf("== bench_wise8 (aerodynamics + propulsion + gravity; one core)\n");
    printf("%-34s %12.0f force queries/s\n", "WiSE-8 in the air", q_rate);
    printf("%-34s %12.0f RK4 steps/s  %.1f bytes allocated/step\n", "WiSE-8 in the air", step_rate,
           (double)(bench_allocated - before) / (double)steps);
    wise_state_destroy(s);
    wise_state_destroy(start);
    wise_craft_destroy(c);
    return 0;
}
