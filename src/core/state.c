/* The state handle: accessors that validate before they write. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "internal.h"
#include "rotation.h"
#include "vec.h"

wise_status wise_state_create(const wise_craft *craft, wise_state **out)
{
    wise_state *s;
    if (!out) return WISE_E_NULL;
    *out = NULL;
    if (!craft) return WISE_E_NULL;
    s = (wise_state *)calloc(1, sizeof *s);
    if (!s) return WISE_E_NOMEM;
    s->y[Y_Q0] = 1.0;
    s->y[Y_M] = craft->def.mass;
    *out = s;
    return WISE_OK;
}

void wise_state_destroy(wise_state *state) { free(state); }

wise_status wise_state_copy(wise_state *dst, const wise_state *src)
{
    if (!dst || !src) return WISE_E_NULL;
    *dst = *src;
    return WISE_OK;
}

wise_status wise_state_set_time(wise_state *s, double time)
{
    if (!s) return WISE_E_NULL;
    if (!isfinite(time)) return WISE_E_NONFINITE;
    s->time = time;
    return WISE_OK;
}

wise_status wise_state_get_time(const wise_state *s, double *out)
{
    if (!s || !out) return WISE_E_NULL;
    *out = s->time;
    return WISE_OK;
}

static wise_status set_vec(wise_state *s, int at, wise_vec3 v)
{
    if (!s) return WISE_E_NULL;
    if (!v3_finite(v)) return WISE_E_NONFINITE;
    s->y[at] = v.x; s->y[at + 1] = v.y; s->y[at + 2] = v.z;
    return WISE_OK;
}

static wise_status get_vec(const wise_state *s, int at, wise_vec3 *out)
{
    if (!s || !out) return WISE_E_NULL;
    *out = v3(s->y[at], s->y[at + 1], s->y[at + 2]);
    return WISE_OK;
}

wise_status wise_state_set_pos_ned(wise_state *s, wise_vec3 v) { return set_vec(s, Y_X, v); }
wise_status wise_state_get_pos_ned(const wise_state *s, wise_vec3 *o) { return get_vec(s, Y_X, o); }
wise_status wise_state_set_vel_body(wise_state *s, wise_vec3 v) { return set_vec(s, Y_U, v); }
wise_status wise_state_get_vel_body(const wise_state *s, wise_vec3 *o) { return get_vec(s, Y_U, o); }
wise_status wise_state_set_rates_body(wise_state *s, wise_vec3 v) { return set_vec(s, Y_P, v); }
wise_status wise_state_get_rates_body(const wise_state *s, wise_vec3 *o) { return get_vec(s, Y_P, o); }

static wise_quat state_quat(const wise_state *s)
{
    wise_quat q = {s->y[Y_Q0], s->y[Y_Q0 + 1], s->y[Y_Q0 + 2], s->y[Y_Q0 + 3]};
    wisei_quat_normalize(&q);
    return q;
}

wise_status wise_state_get_vel_ned(const wise_state *s, wise_vec3 *out)
{
    wise_mat3 c;
    wise_quat q;
    if (!s || !out) return WISE_E_NULL;
    q = state_quat(s);
    wisei_dcm_from_quat(&q, &c);
    *out = m3_tmul(&c, v3(s->y[Y_U], s->y[Y_U + 1], s->y[Y_U + 2]));
    return WISE_OK;
}

wise_status wise_state_set_quat(wise_state *s, wise_quat q)
{
    if (!s) return WISE_E_NULL;
    if (!isfinite(q.q0) || !isfinite(q.q1) || !isfinite(q.q2) || !isfinite(q.q3))
        return WISE_E_NONFINITE;
    if (wisei_quat_normalize(&q) == 0.0) return WISE_E_RANGE;
    s->y[Y_Q0] = q.q0; s->y[Y_Q0 + 1] = q.q1; s->y[Y_Q0 + 2] = q.q2; s->y[Y_Q0 + 3] = q.q3;
    return WISE_OK;
}

wise_status wise_state_get_quat(const wise_state *s, wise_quat *out)
{
    if (!s || !out) return WISE_E_NULL;
    out->q0 = s->y[Y_Q0]; out->q1 = s->y[Y_Q0 + 1];
    out->q2 = s->y[Y_Q0 + 2]; out->q3 = s->y[Y_Q0 + 3];
    return WISE_OK;
}

wise_status wise_state_set_euler(wise_state *s, wise_euler e)
{
    wise_quat q;
    wise_status st = wise_quat_from_euler(e, &q);
    if (!s) return WISE_E_NULL;
    if (st != WISE_OK) return st;
    return wise_state_set_quat(s, q);
}

wise_status wise_state_get_euler(const wise_state *s, wise_euler *out)
{
    wise_mat3 c;
    wise_quat q;
    if (!s || !out) return WISE_E_NULL;
    q = state_quat(s);
    wisei_dcm_from_quat(&q, &c);
    wisei_euler_from_dcm(&c, out);
    return WISE_OK;
}

wise_status wise_state_get_dcm(const wise_state *s, wise_mat3 *out)
{
    wise_quat q;
    if (!s || !out) return WISE_E_NULL;
    q = state_quat(s);
    wisei_dcm_from_quat(&q, out);
    return WISE_OK;
}

wise_status wise_state_set_mass(wise_state *s, double mass)
{
    if (!s) return WISE_E_NULL;
    if (!isfinite(mass)) return WISE_E_NONFINITE;
    if (!(mass > 0.0)) return WISE_E_MASS;
    s->y[Y_M] = mass;
    return WISE_OK;
}

wise_status wise_state_get_mass(const wise_state *s, double *out)
{
    if (!s || !out) return WISE_E_NULL;
    *out = s->y[Y_M];
    return WISE_OK;
}

int wisei_controls_valid(const wise_controls *c)
{
    const double lim = 0.5 * WISEI_PI;
    return fabs(c->elevator) <= lim && fabs(c->aileron) <= lim && fabs(c->rudder) <= lim &&
           c->power >= 0.0 && c->power <= 1.0;
}

wise_status wise_state_set_controls(wise_state *s, wise_controls c)
{
    if (!s) return WISE_E_NULL;
    if (!isfinite(c.elevator) || !isfinite(c.aileron) || !isfinite(c.rudder) || !isfinite(c.power))
        return WISE_E_NONFINITE;
    if (!wisei_controls_valid(&c)) return WISE_E_RANGE;
    s->controls = c;
    return WISE_OK;
}

wise_status wise_state_get_controls(const wise_state *s, wise_controls *out)
{
    if (!s || !out) return WISE_E_NULL;
    *out = s->controls;
    return WISE_OK;
}

wise_status wise_state_get_vector(const wise_state *s, double out[WISE_STATE_DIM])
{
    if (!s || !out) return WISE_E_NULL;
    memcpy(out, s->y, sizeof s->y);
    return WISE_OK;
}

wise_status wise_state_set_vector(wise_state *s, const double in[WISE_STATE_DIM])
{
    const double *q;
    if (!s || !in) return WISE_E_NULL;
    if (!wisei_all_finite(in, WISE_STATE_DIM)) return WISE_E_NONFINITE;
    if (!(in[Y_M] > 0.0)) return WISE_E_MASS;
    q = in + Y_Q0;
    if (q[0] == 0.0 && q[1] == 0.0 && q[2] == 0.0 && q[3] == 0.0) return WISE_E_RANGE;
    memcpy(s->y, in, sizeof s->y);
    return WISE_OK;
}
