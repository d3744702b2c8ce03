/* Small 3-vector and 3x3-matrix helpers shared by the core and the models (internal). */
#ifndef WISE_CORE_VEC_H
#define WISE_CORE_VEC_H

#include <math.h>
#include "wise/base.h"

#define WISEI_PI 3.14159265358979323846
#define WISEI_DEG (WISEI_PI / 180.0)

static inline wise_vec3 v3(double x, double y, double z) { wise_vec3 v = {x, y, z}; return v; }
static inline wise_vec3 v3_add(wise_vec3 a, wise_vec3 b) { return v3(a.x + b.x, a.y + b.y, a.z + b.z); }
static inline wise_vec3 v3_sub(wise_vec3 a, wise_vec3 b) { return v3(a.x - b.x, a.y - b.y, a.z - b.z); }
static inline wise_vec3 v3_scale(wise_vec3 a, double s) { return v3(a.x * s, a.y * s, a.z * s); }
static inline double v3_dot(wise_vec3 a, wise_vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static inline double v3_norm(wise_vec3 a) { return sqrt(v3_dot(a, a)); }
static inline wise_vec3 v3_cross(wise_vec3 a, wise_vec3 b)
{
    return v3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
static inline int v3_finite(wise_vec3 a) { return isfinite(a.x) && isfinite(a.y) && isfinite(a.z); }

/* m * v */
static inline wise_vec3 m3_mul(const wise_mat3 *m, wise_vec3 v)
{
    return v3(m->m[0][0] * v.x + m->m[0][1] * v.y + m->m[0][2] * v.z,
              m->m[1][0] * v.x + m->m[1][1] * v.y + m->m[1][2] * v.z,
              m->m[2][0] * v.x + m->m[2][1] * v.y + m->m[2][2] * v.z);
}
/* m^T * v */
static inline wise_vec3 m3_tmul(const wise_mat3 *m, wise_vec3 v)
{
    return v3(m->m[0][0] * v.x + m->m[1][0] * v.y + m->m[2][0] * v.z,
              m->m[0][1] * v.x + m->m[1][1] * v.y + m->m[2][1] * v.z,
              m->m[0][2] * v.x + m->m[1][2] * v.y + m->m[2][2] * v.z);
}

static inline wise_wrench wrench_add(wise_wrench a, wise_wrench b)
{
    wise_wrench w = {v3_add(a.force, b.force), v3_add(a.moment, b.moment)};
    return w;
}
static inline int wrench_finite(const wise_wrench *w) { return v3_finite(w->force) && v3_finite(w->moment); }

#endif
