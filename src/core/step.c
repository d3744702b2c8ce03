/* The classic fixed-step fourth-order Runge-Kutta step. */
#include <math.h>
#include "internal.h"

/* An intermediate stage that is not finite means the step blew up, not that the input was bad. */
static wise_status stage_status(wise_status st)
{
    return st == WISE_E_NONFINITE ? WISE_E_DIVERGED : st;
}

wise_status wise_step(const wise_craft *craft, wise_state *state, double dt)
{
    enum { N = WISE_STATE_DIM };
    double k1[N], k2[N], k3[N], k4[N], tmp[N], ynew[N];
    const double *y;
    double t, h2;
    wise_status st;
    int i;
    if (!craft || !state) return WISE_E_NULL;
    if (!isfinite(dt)) return WISE_E_NONFINITE;
    if (!(dt > 0.0)) return WISE_E_TIMESTEP;
    y = state->y;
    t = state->time;
    h2 = 0.5 * dt;
    st = wisei_eval(craft, t, y, &state->controls, k1, NULL);
    if (st != WISE_OK) return st;
    for (i = 0; i < N; i++) tmp[i] = y[i] + h2 * k1[i];
    st = wisei_eval(craft, t + h2, tmp, &state->controls, k2, NULL);
    if (st != WISE_OK) return stage_status(st);
    for (i = 0; i < N; i++) tmp[i] = y[i] + h2 * k2[i];
    st = wisei_eval(craft, t + h2, tmp, &state->controls, k3, NULL);
    if (st != WISE_OK) return stage_status(st);
    for (i = 0; i < N; i++) tmp[i] = y[i] + dt * k3[i];
    st = wisei_eval(craft, t + dt, tmp, &state->controls, k4, NULL);
    if (st != WISE_OK) return stage_status(st);
    for (i = 0; i < N; i++) ynew[i] = y[i] + dt / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
    if (!wisei_all_finite(ynew, N) || !isfinite(t + dt)) return WISE_E_DIVERGED;
    if (!(ynew[Y_M] > 0.0)) return WISE_E_MASS;
    for (i = 0; i < N; i++) state->y[i] = ynew[i];
    state->time = t + dt;
    return WISE_OK;
}
