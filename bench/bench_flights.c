/* The thesis' flights: the time each shipped scenario takes, at the step its file gives, and its
 * real-time factor (flight seconds per second of the thread's CPU time), best of three; then the
 * flights on the water again with the hull's hydrostatics from its table (hydro = hull-table).
 * Prints figures; asserts nothing. */
#include <stdio.h>
#include <string.h>
#include <wise/wise.h>
#include "bench.h"

/* A shipped scenario with keys changed (NULL if it does not parse). */
static wise_scenario *with_keys(const char *name, const char **set, size_t n)
{
    const char *text = wise_scenario_builtin_text(name);
    wise_scenario *s = NULL;
    return wise_scenario_parse_set(text, strlen(text), name, set, n, &s, NULL) == WISE_OK ? s : NULL;
}

/* The shipped scenario on the hull's table, if it flies the hull at all (NULL if not). */
static wise_scenario *on_table(const char *name)
{
    const char *text = wise_scenario_builtin_text(name), *set[1] = {"craft.hydro=hull-table"};
    if (!text || !strstr(text, "hydro = hull\n")) return NULL;
    return with_keys(name, set, 1);
}

static void fly(const char *label, const wise_scenario *s)
{
    wise_scenario_info info = wise_scenario_info_default();
    double best = 1e300, t_end = 0.0;
    int k;
    wise_scenario_get_info(s, &info);
    for (k = 0; k < 3; k++) {
        wise_summary sum = wise_summary_default();
        double t0 = bench_cpu_now(), t1;
        wise_scenario_run(s, NULL, 0, NULL, &sum);
        t1 = bench_cpu_now();
        if (t1 - t0 < best) best = t1 - t0;
        t_end = sum.t_end;
    }
    if (info.integrator == WISE_INTEGRATOR_RK4)
        printf("%-32s rk4  dt %-7g %7.1f s of flight in %7.4f s CPU: real time x %7.0f\n", label, info.dt, t_end,
               best, t_end / best);
    else
        printf("%-32s rk45 rtol %-5g %7.1f s of flight in %7.4f s CPU: real time x %7.0f\n", label, info.rtol,
               t_end, best, t_end / best);
}

int main(void)
{
    size_t i;
    const char *name;
    printf("== bench_flights (each shipped scenario at its own step, no CSV; one core, best of 3)\n");
    for (i = 0; (name = wise_scenario_builtin_name(i)) != NULL; i++) {
        wise_scenario *s = NULL;
        if (wise_scenario_builtin(name, &s) != WISE_OK) return 1;
        fly(name, s);
        wise_scenario_destroy(s);
    }
    for (i = 0; (name = wise_scenario_builtin_name(i)) != NULL; i++) {
        wise_scenario *s = on_table(name);
        char label[64];
        if (!s) continue;
        snprintf(label, sizeof label, "%s, hull-table", name);
        fly(label, s);
        wise_scenario_destroy(s);
    }
    {
        /* RK45 at a tolerance whose summary stays within tools/step_study.py's tolerances of
         * the take-off at dt 1e-4 (checked there: 1e-5 passes on either hull model, 1e-4 does
         * not), and on the exact clip at the loosest that passes (3e-5: H at 31 s within 0.35
         * of its 1 cm; 5e-5 is 1.26 off); then with its largest step raised from the default
         * 0.05 s, which bounds 680 of the 721 steps at 1e-5 (flown by make steps-check too) */
        const char *exact[2] = {"run.integrator=rk45", "run.rtol=1e-5"},
                   *table[3] = {"run.integrator=rk45", "run.rtol=1e-5", "craft.hydro=hull-table"},
                   *loose[2] = {"run.integrator=rk45", "run.rtol=3e-5"},
                   *longer[3] = {"run.integrator=rk45", "run.rtol=1e-5", "run.max_step=0.2"},
                   *tight[3] = {"run.integrator=rk45", "run.rtol=5e-6", "run.max_step=0.4"};
        wise_scenario *a = with_keys("takeoff", exact, 2), *b = with_keys("takeoff", table, 3),
                      *c = with_keys("takeoff", loose, 2), *d = with_keys("takeoff", longer, 3),
                      *e = with_keys("takeoff", tight, 3);
        if (!a || !b || !c || !d || !e) return 1;
        fly("takeoff", a);
        fly("takeoff, hull-table", b);
        fly("takeoff", c);
        fly("takeoff, max_step 0.2", d);
        fly("takeoff, max_step 0.4", e);
        wise_scenario_destroy(a);
        wise_scenario_destroy(b);
        wise_scenario_destroy(c);
        wise_scenario_destroy(d);
        wise_scenario_destroy(e);
    }
    return 0;
}
