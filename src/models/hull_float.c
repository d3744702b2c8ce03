/* The floating equilibrium of a hull at rest: buoyancy equals weight, its centre on the CG's
 * vertical. */
#include <math.h>
#include "hull.h"
#include "core/internal.h"
#include "core/rotation.h"
#include "core/vec.h"

/* Displaced mass (kg) and the horizontal offset of the centre of buoyancy ahead of the CG (m)
 * at CG altitude h and pitch theta. */
static void residual(const wise_hull *hull, double rho, double h, double theta, double *mass, double *xb)
{
    wise_euler e = {0.0, theta, 0.0};
    wise_mat3 C;
    wise_immersion im = wise_immersion_default();
    wisei_dcm_from_euler(&e, &C);
    wise_hull_immersion(hull, v3(0, 0, -h), &C, &im);
    *mass = rho * im.volume;
    *xb = m3_tmul(&C, im.buoyancy_centre).x;
}

wise_status wise_hull_float(const wise_hull *hull, double mass, double rho, double *altitude, double *theta)
{
    double lo, hi, h, th = 0.0, m, x;
    wise_vec3 c;
    int i;
    if (!hull || !altitude || !theta) return WISE_E_NULL;
    if (!isfinite(mass) || !isfinite(rho)) return WISE_E_NONFINITE;
    if (!(mass > 0.0) || !(rho > 0.0) || mass >= rho * hull->volume) return WISE_E_RANGE;
    /* level first: the altitude at which the displaced mass is right, by bisection between a
     * height where the hull is dry and one where it is under */
    {
        double r = 0.0;
        size_t k;
        for (k = 0; k < hull->nvert; k++) {
            c = v3(hull->v[3 * k], hull->v[3 * k + 1], hull->v[3 * k + 2]);
            r = fmax(r, v3_norm(c));
        }
        lo = -r - 1.0;
        hi = r + 1.0;
    }
    for (i = 0; i < 200; i++) {
        h = 0.5 * (lo + hi);
        residual(hull, rho, h, 0.0, &m, &x);
        if (m > mass) lo = h; else hi = h;
    }
    h = 0.5 * (lo + hi);
    /* then Newton on (altitude, pitch) with a finite-difference Jacobian */
    for (i = 0; i < 50; i++) {
        double m1, x1, m2, x2, e = 1e-6, j11, j12, j21, j22, det, dh, dt, r1, r2;
        residual(hull, rho, h, th, &m, &x);
        r1 = m / mass - 1.0;
        r2 = x;
        if (fabs(r1) < 1e-12 && fabs(r2) < 1e-10) break;
        residual(hull, rho, h + e, th, &m1, &x1);
        residual(hull, rho, h, th + e, &m2, &x2);
        j11 = (m1 - m) / (mass * e); j12 = (m2 - m) / (mass * e);
        j21 = (x1 - x) / e;          j22 = (x2 - x) / e;
        det = j11 * j22 - j12 * j21;
        if (!(fabs(det) > 0.0) || !isfinite(det)) return WISE_E_NOCONVERGE;
        dh = (-r1 * j22 + r2 * j12) / det;
        dt = (-r2 * j11 + r1 * j21) / det;
        if (fabs(dt) > 0.1) { dh *= 0.1 / fabs(dt); dt = dt > 0 ? 0.1 : -0.1; } /* at most ~6 deg a step */
        h += dh;
        th += dt;
    }
    if (i == 50 || !isfinite(h) || !isfinite(th)) return WISE_E_NOCONVERGE;
    *altitude = h;
    *theta = th;
    return WISE_OK;
}
