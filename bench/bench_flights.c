/* The thesis' flights: wall time of each shipped scenario and its real-time factor (flight
 * seconds per wall second). Prints figures; asserts nothing. */
#include <stdio.h>
#include <wise/wise.h>
#include "bench.h"

int main(void)
{
    size_t i;
    const char *name;
    printf("== bench_flights (each shipped scenario, no CSV; one core)\n");
    for (i = 0; (name = wise_scenario_builtin_name(i)) != NULL; i++) {
        wise_scenario *s = NULL;
        wise_summary sum = wise_summary_default();
        double t0, t1;
        if (wise_scenario_builtin(name, &s) != WISE_OK) return 1;
        t0 = bench_now();
        wise_scenario_run(s, NULL, 0, NULL, &sum);
        t1 = bench_now();
        printf("%-16s %7.1f s of flight in %7.3f s wall: real time x %6.0f\n", name, sum.t_end, t1 - t0,
               sum.t_end / (t1 - t0));
        wise_scenario_destroy(s);
    }
    return 0;
}
