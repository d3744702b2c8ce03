/* Linearisation by central differences, in the Euler-angle state order of linear.h. */
#include <math.h>
#include <string.h>
#include "wise/linear.h"
#include "core/internal.h"
#include "core/rotation.h"
#include "core/vec.h"
#include "analysis.h"

/* The library's state from the 12 linear-model variables, keeping time, mass and the rest. */
static void to_state(const wise_state *base, const double *x, const double *u, wise_state *s)
{
    wise_euler e = {x[WISE_LX_PHI], x[WISE_LX_THETA], x[WISE_LX_PSI]};
    wise_quat q;
    *s = *base;
    wisei_quat_from_euler(&e, &q);
    s->y[Y_X] = x[WISE_LX_X]; s->y[Y_X + 1] = x[WISE_LX_Y]; s->y[Y_X + 2] = x[WISE_LX_Z];
    s->y[Y_U] = x[WISE_LX_U]; s->y[Y_U + 1] = x[WISE_LX_V]; s->y[Y_U + 2] = x[WISE_LX_W];
    s->y[Y_P] = x[WISE_LX_P]; s->y[Y_P + 1] = x[WISE_LX_Q]; s->y[Y_P + 2] = x[WISE_LX_R];
    s->y[Y_Q0] = q.q0; s->y[Y_Q0 + 1] = q.q1; s->y[Y_Q0 + 2] = q.q2; s->y[Y_Q0 + 3] = q.q3;
    s->controls.elevator = u[0];
    s->controls.aileron = u[1];
    s->controls.rudder = u[2];
    s->controls.power = u[3];
}

void wisei_linear_vars(const wise_state *s, double *x, double *u)
{
    wise_euler e;
    wise_mat3 c;
    wise_quat q = {s->y[Y_Q0], s->y[Y_Q0 + 1], s->y[Y_Q0 + 2], s->y[Y_Q0 + 3]};
    wisei_quat_normalize(&q);
    wisei_dcm_from_quat(&q, &c);
    wisei_euler_from_dcm(&c, &e);
    x[WISE_LX_U] = s->y[Y_U]; x[WISE_LX_V] = s->y[Y_U + 1]; x[WISE_LX_W] = s->y[Y_U + 2];
    x[WISE_LX_P] = s->y[Y_P]; x[WISE_LX_Q] = s->y[Y_P + 1]; x[WISE_LX_R] = s->y[Y_P + 2];
    x[WISE_LX_PHI] = e.phi; x[WISE_LX_THETA] = e.theta; x[WISE_LX_PSI] = e.psi;
    x[WISE_LX_X] = s->y[Y_X]; x[WISE_LX_Y] = s->y[Y_X + 1]; x[WISE_LX_Z] = s->y[Y_X + 2];
    u[0] = s->controls.elevator;
    u[1] = s->controls.aileron;
    u[2] = s->controls.rudder;
    u[3] = s->controls.power;
}

wise_status wisei_linear_rates(const wise_craft *craft, const wise_state *base, const double *x,
                               const double *u, double *xdot)
{
    wise_state s;
    double yd[WISE_STATE_DIM];
    double sf = sin(x[WISE_LX_PHI]), cf = cos(x[WISE_LX_PHI]), tt = tan(x[WISE_LX_THETA]);
    double ct = cos(x[WISE_LX_THETA]), p = x[WISE_LX_P], q = x[WISE_LX_Q], r = x[WISE_LX_R];
    wise_status st;
    to_state(base, x, u, &s);
    st = wisei_eval(craft, s.time, s.y, &s.controls, yd, NULL);
    if (st != WISE_OK) return st;
    xdot[WISE_LX_U] = yd[Y_U]; xdot[WISE_LX_V] = yd[Y_U + 1]; xdot[WISE_LX_W] = yd[Y_U + 2];
    xdot[WISE_LX_P] = yd[Y_P]; xdot[WISE_LX_Q] = yd[Y_P + 1]; xdot[WISE_LX_R] = yd[Y_P + 2];
    /* eq. 2-2 */
    xdot[WISE_LX_PHI] = p + (q * sf + r * cf) * tt;
    xdot[WISE_LX_THETA] = q * cf - r * sf;
    xdot[WISE_LX_PSI] = (q * sf + r * cf) / ct;
    xdot[WISE_LX_X] = yd[Y_X]; xdot[WISE_LX_Y] = yd[Y_X + 1]; xdot[WISE_LX_Z] = yd[Y_X + 2];
    return WISE_OK;
}

/* A central difference of the rates in one variable v (of x or u) with step h. */
static wise_status column(const wise_craft *craft, const wise_state *base, double *x, double *u,
                          double *v, double h, double *col, int stride)
{
    double fp[WISE_LINEAR_NX], fm[WISE_LINEAR_NX], v0 = *v;
    wise_status st;
    int i;
    *v = v0 + h;
    st = wisei_linear_rates(craft, base, x, u, fp);
    *v = v0 - h;
    if (st == WISE_OK) st = wisei_linear_rates(craft, base, x, u, fm);
    *v = v0;
    if (st != WISE_OK) return st;
    for (i = 0; i < WISE_LINEAR_NX; i++) col[i * stride] = (fp[i] - fm[i]) / (2.0 * h);
    return WISE_OK;
}

wise_status wise_linearize(const wise_craft *craft, const wise_state *state,
                           double a_out[WISE_LINEAR_NX * WISE_LINEAR_NX], double b_out[WISE_LINEAR_NX * WISE_LINEAR_NU])
{
    double x[WISE_LINEAR_NX], u[WISE_LINEAR_NU], f0[WISE_LINEAR_NX];
    double a[WISE_LINEAR_NX * WISE_LINEAR_NX], b[WISE_LINEAR_NX * WISE_LINEAR_NU];
    wise_status st;
    int j;
    if (!craft || !state || !a_out || !b_out) return WISE_E_NULL;
    wisei_linear_vars(state, x, u);
    if (fabs(fabs(x[WISE_LX_THETA]) - 0.5 * WISEI_PI) < 1e-6) return WISE_E_RANGE;
    if ((st = wisei_linear_rates(craft, state, x, u, f0)) != WISE_OK) return st;
    for (j = 0; j < WISE_LINEAR_NX; j++) {
        double h = 1e-6 * (1.0 + fabs(x[j]));
        if ((st = column(craft, state, x, u, &x[j], h, a + j, WISE_LINEAR_NX)) != WISE_OK) return st;
    }
    for (j = 0; j < WISE_LINEAR_NU; j++) {
        double h = 1e-6 * (1.0 + fabs(u[j]));
        /* power must stay in 0..1: at a limit the central pair moves inward */
        if (j == 3) {
            if (u[3] - h < 0.0) u[3] = h;
            if (u[3] + h > 1.0) u[3] = 1.0 - h;
        }
        st = column(craft, state, x, u, &u[j], h, b + j, WISE_LINEAR_NU);
        if (j == 3) u[3] = state->controls.power;
        if (st != WISE_OK) return st;
    }
    /* A state of 1e100 m/s differences to infinities: no linear model, and nothing written. */
    if (!wisei_all_finite(a, WISE_LINEAR_NX * WISE_LINEAR_NX) || !wisei_all_finite(b, WISE_LINEAR_NX * WISE_LINEAR_NU))
        return WISE_E_RANGE;
    memcpy(a_out, a, sizeof a);
    memcpy(b_out, b, sizeof b);
    return WISE_OK;
}
