/* Control laws as tables: the default table, and calling one outside a run (a host program that
 * steps with wise_step and samples its own control computer). */
#include <math.h>
#include <string.h>
#include "wise/run.h"
#include "core/internal.h"

wise_control_law wise_control_law_default(void)
{
    wise_control_law l;
    memset(&l, 0, sizeof l);
    l.size = sizeof l;
    l.rate = 100.0;
    return l;
}

void wise_control_law_release(wise_control_law *law)
{
    if (!law) return;
    if (law->release) law->release(law->ctx);
    *law = wise_control_law_default();
}

wise_status wise_control_law_update(const wise_control_law *law, const wise_condition *cond, double dt,
                                    const wise_controls *scheduled, wise_controls *out)
{
    wise_controls u;
    wise_status st;
    if (!law || !cond || !scheduled || !out) return WISE_E_NULL;
    if (!wisei_size_ok(law->size, sizeof *law, sizeof *law) || !wisei_size_ok(cond->size, sizeof *cond, sizeof *cond))
        return WISE_E_SIZE;
    if (!law->update) return WISE_E_ARGUMENT;
    if (!isfinite(dt) || !wisei_all_finite(&scheduled->elevator, 4)) return WISE_E_NONFINITE;
    if (!(dt > 0.0)) return WISE_E_TIMESTEP;
    if (!wisei_controls_valid(scheduled)) return WISE_E_RANGE;
    /* The same checks a run applies to what a law returns: nothing out of range reaches a state. */
    if ((st = law->update(law->ctx, cond, dt, scheduled, &u)) != WISE_OK) return st;
    if (!wisei_all_finite(&u.elevator, 4)) return WISE_E_NONFINITE;
    if (!wisei_controls_valid(&u)) return WISE_E_RANGE;
    *out = u;
    return WISE_OK;
}

void wise_control_law_reset(const wise_control_law *law)
{
    if (law && law->reset) law->reset(law->ctx);
}
