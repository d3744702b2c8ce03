/* The inertia tensor and its inverse (thesis eqs. 2-23, 2-25 to 2-27). */
#include <math.h>
#include "internal.h"

/* eq. 2-23: the products of inertia enter with a minus sign. */
void wisei_inertia_matrix(const wise_inertia *in, wise_mat3 *out)
{
    out->m[0][0] = in->ixx;  out->m[0][1] = -in->jxy; out->m[0][2] = -in->jxz;
    out->m[1][0] = -in->jxy; out->m[1][1] = in->iyy;  out->m[1][2] = -in->jyz;
    out->m[2][0] = -in->jxz; out->m[2][1] = -in->jyz; out->m[2][2] = in->izz;
}

static double det3(const wise_mat3 *a)
{
    const double(*m)[3] = a->m;
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
         - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
         + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

/* Sylvester's criterion on the leading minors, each relative to the scale of the diagonal so
 * that a tensor singular to round-off is refused too. */
int wisei_mat3_posdef(const wise_mat3 *a)
{
    const double(*m)[3] = a->m;
    double s = fabs(m[0][0]) + fabs(m[1][1]) + fabs(m[2][2]);
    double d2 = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    if (!(s > 0.0) || !isfinite(s)) return 0;
    return m[0][0] > 1e-12 * s && d2 > 1e-12 * s * s && det3(a) > 1e-12 * s * s * s;
}

/* eqs. 2-25 to 2-27, the cofactors of a symmetric tensor (written for any symmetric matrix). */
int wisei_mat3_inverse_sym(const wise_mat3 *a, wise_mat3 *out)
{
    const double(*m)[3] = a->m;
    double d = det3(a);
    double k11, k22, k33, k12, k13, k23;
    if (!(fabs(d) > 0.0) || !isfinite(d)) return 0;
    k11 = m[1][1] * m[2][2] - m[1][2] * m[1][2];
    k22 = m[2][2] * m[0][0] - m[0][2] * m[0][2];
    k33 = m[0][0] * m[1][1] - m[0][1] * m[0][1];
    k12 = m[0][2] * m[1][2] - m[0][1] * m[2][2];
    k13 = m[0][1] * m[1][2] - m[0][2] * m[1][1];
    k23 = m[0][1] * m[0][2] - m[1][2] * m[0][0];
    out->m[0][0] = k11 / d; out->m[0][1] = k12 / d; out->m[0][2] = k13 / d;
    out->m[1][0] = k12 / d; out->m[1][1] = k22 / d; out->m[1][2] = k23 / d;
    out->m[2][0] = k13 / d; out->m[2][1] = k23 / d; out->m[2][2] = k33 / d;
    return 1;
}
