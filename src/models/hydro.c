/* Hydrodynamic forces: buoyancy, friction, planing lift, damping (see hydro.h for the model). */
#include <math.h>
#include <string.h>
#include "core/sized.h"
#include "hydro.h"
#include "savitsky.h"
#include "core/internal.h"
#include "core/vec.h"

#define DEG_PER_RAD (180.0 / WISEI_PI)
#define STRIPS 4
#define MAX_TRIM (15.0 * WISEI_DEG) /* the upper end of Savitsky's data */

wise_hydro_def wise_hydro_def_default(void)
{
    wise_hydro_def d;
    memset(&d, 0, sizeof d);
    d.size = sizeof d;
    d.water_density = 1000.0;
    d.viscosity = 9.9313e-7;
    d.roughness_cf = 0.0004;
    d.heave_damping_ratio = 0.25;
    d.crossflow_cd = 1.0;
    d.planing_cv_start = 1.0;
    d.planing_cv_full = 3.0;
    d.planing = 1;
    d.manoeuvring = 0;
    return d;
}

wise_status wisei_hydro_def_take(const wise_hydro_def *user, wise_hydro_def *d)
{
    *d = wise_hydro_def_default();
    if (!WISEI_TAKE(wise_hydro_def, d, user)) return WISE_E_SIZE;
    if (!isfinite(d->water_density) || !isfinite(d->viscosity) || !isfinite(d->roughness_cf) ||
        !isfinite(d->heave_damping_ratio) || !isfinite(d->crossflow_cd) ||
        !isfinite(d->planing_cv_start) || !isfinite(d->planing_cv_full))
        return WISE_E_NONFINITE;
    if (!(d->water_density > 0) || !(d->viscosity > 0) || d->roughness_cf < 0 ||
        d->heave_damping_ratio < 0 || d->crossflow_cd < 0 || d->planing_cv_start < 0 ||
        !(d->planing_cv_full > d->planing_cv_start))
        return WISE_E_RANGE;
    return WISE_OK;
}

/* eq. B-10, held at the ends of Sottorf's table (0 to 12 deg) */
double wisei_sottorf(double trim)
{
    double t = fmin(12.0, fmax(0.0, trim * DEG_PER_RAD));
    return ((-0.0002 * t + 0.0021) * t - 0.01) * t + 1.0;
}

double wisei_planing_sin_trim(const wisei_planing_state *s, const wise_mat3 *dcm)
{
    wise_vec3 tn = m3_tmul(dcm, s->tangent);
    return fmax(-1.0, fmin(1.0, -tn.z));
}

static void add_at(wise_wrench *w, wise_vec3 r, wise_vec3 f)
{
    w->force = v3_add(w->force, f);
    w->moment = v3_add(w->moment, v3_cross(r, f));
}

/* add_at for a force along body x alone, or y alone: the cross product's nonzero terms only
 * (the same sums: the terms left out are zeros) */
static void add_x_at(wise_wrench *w, wise_vec3 r, double fx)
{
    w->force.x += fx;
    w->moment.y += r.z * fx;
    w->moment.z -= r.y * fx;
}

static void add_y_at(wise_wrench *w, wise_vec3 r, double fy)
{
    w->force.y += fy;
    w->moment.x -= r.z * fy;
    w->moment.z += r.x * fy;
}

/* eqs. 2-36 to 2-38: rho_w g V up through the centre of buoyancy */
static void buoyancy(const wise_hydro_def *d, const wise_condition *c, const wisei_hydro_geom *g, wise_wrench *w)
{
    wise_vec3 up = v3(c->dcm.m[0][2], c->dcm.m[1][2], c->dcm.m[2][2]); /* NED down in body axes */
    add_at(w, g->cb, v3_scale(up, -d->water_density * c->g * g->volume));
}

/* A damping pressure -k v_z on the waterplane, k sized so that heave alone has the damping
 * ratio asked for: k A = 2 zeta sqrt(rho g A m). The local vertical velocity of the waterplane
 * point (X, Y) below the CG is vz + wx Y - wy X (NED); its integrals need only the waterplane
 * moments. */
static void waterplane_damping(const wise_hydro_def *d, const wise_condition *c, const wisei_hydro_geom *g,
                               wise_wrench *w)
{
    double k, vz, fz, mx, my, m = c->mass;
    wise_vec3 wn;
    if (!(g->wp_a > 1e-9) || d->heave_damping_ratio == 0.0) return;
    /* with the added mass the heaving mass is m + A33 (wisei_hydro_added_mass's), and the ratio
     * asked for is of that mass's critical damping */
    if (d->added_mass && g->wet_length > 0.0)
        m += d->water_density * WISEI_PI * g->wp_a * g->wp_a / (8.0 * g->wet_length);
    k = 2.0 * d->heave_damping_ratio * sqrt(d->water_density * c->g * m / g->wp_a);
    wn = m3_tmul(&c->dcm, c->rates_body);
    vz = c->vel_ned.z;
    fz = -k * (g->wp_a * vz + wn.x * g->wp_y - wn.y * g->wp_x);
    mx = -k * (vz * g->wp_y + wn.x * g->wp_yy - wn.y * g->wp_xy);
    my = k * (vz * g->wp_x + wn.x * g->wp_xy - wn.y * g->wp_xx);
    w->force = v3_add(w->force, m3_mul(&c->dcm, v3(0, 0, fz)));
    w->moment = v3_add(w->moment, m3_mul(&c->dcm, v3(mx, my, 0)));
}

/* eq. B-9 along body x through the centre of buoyancy. The area is the larger of the mesh's
 * wetted area and eq. B-9's own bottom area, lambda b^2 / cos(beta) summed over the planing
 * surfaces: Savitsky's lambda counts the spray-root pile-up that wets the bottom beyond the
 * static waterline at speed. */
static void friction(const wise_hydro_def *d, const wise_condition *c, const wisei_hydro_geom *g, wise_wrench *w)
{
    wise_vec3 vb = v3_add(c->vel_body, v3_cross(c->rates_body, g->cb));
    double ratio, u, re, cf, area = 0.0;
    const wisei_planing_state *fore = &g->planing[0];
    double trim = 0.0;
    int i;
    if (!(g->wet_area > 0.0) || !(g->wet_length > 0.0)) return;
    for (i = 0; i < 2; i++) {
        const wisei_planing_state *p = &g->planing[i];
        if (p->present) area += p->lambda * p->beam * p->beam / p->cos_deadrise;
    }
    area = fmax(area, g->wet_area);
    if (fore->present) trim = asin(fore->sin_trim);
    ratio = wisei_sottorf(trim);
    u = ratio * vb.x;
    re = fabs(u) * g->wet_length / d->viscosity;
    if (!(re > 0.0)) return;
    cf = wisei_schoenherr_fast(re) + d->roughness_cf;
    add_x_at(w, g->cb, -0.5 * d->water_density * cf * area * fabs(u) * u);
}

/* Cross-flow drag on the immersed lateral area (the mean draft, volume over waterplane area,
 * times the wetted length), in strips along the wetted length so that yawing is resisted too.
 * The draft is at most the hull's vertical extent: as the hull goes under, its waterplane vanishes and
 * volume / area would grow without bound. */
static void crossflow(const wise_hydro_def *d, const wise_condition *c, const wisei_hydro_geom *g, wise_wrench *w)
{
    double area, len = g->x_max - g->x_min, q, draft;
    int i;
    if (!(len > 0.0) || d->crossflow_cd == 0.0 || !(g->volume > 0.0)) return;
    draft = g->wp_a > 1e-9 ? g->volume / g->wp_a : INFINITY;
    if (g->depth_max > 0.0) draft = fmin(draft, g->depth_max);
    if (!isfinite(draft)) return;
    area = draft * len;
    q = 0.5 * d->water_density * d->crossflow_cd * area / STRIPS;
    for (i = 0; i < STRIPS; i++) {
        wise_vec3 r = v3(g->x_min + (i + 0.5) * len / STRIPS, 0.0, g->cb.z);
        double vy = v3_add(c->vel_body, v3_cross(c->rates_body, r)).y;
        add_y_at(w, r, -q * fabs(vy) * vy);
    }
}

/* The hull's linear sway and yaw damping of manoeuvring theory (wise_hydro_def.manoeuvring):
 * Clarke, Gedling and Hine's (1983) regression of captive-model tests on displacement hulls,
 * as Fossen (2011, Handbook of Marine Craft Hydrodynamics and Motion Control, 6.4.3) gives it:
 *   Y'v = -pi (T/L)^2 (1 + 0.40 CB B/T),    Y'r = -pi (T/L)^2 (-1/2 + 2.2 B/L - 0.080 B/T),
 *   N'v = -pi (T/L)^2 (1/2 + 2.4 T/L),      N'r = -pi (T/L)^2 (1/4 + 0.039 B/T - 0.56 B/L),
 * with the prime system's 1/2 rho U^2 L^2 for forces and L^3 for moments, v' = v/U, r' = r L/U,
 * about the wetted length's middle. The hull's own particulars at each evaluation: L the wetted
 * length, B the waterplane's mean breadth (its area over L), T twice its mean depth (volume over
 * waterplane area: the sections taken as vees, so that CB = 1/2), at most its vertical extent.
 * The cross-flow drag stays: the linear terms are the hull's lift as a wing of very low aspect
 * ratio at small drift, the cross-flow its nonlinear part at large drift. */
static void manoeuvring(const wise_hydro_def *d, const wise_condition *c, const wisei_hydro_geom *g, wise_wrench *w)
{
    double L = g->x_max - g->x_min, B, T, cb, U, k, yv, yr, nv, nr, xm, vm, r, Y, N;
    if (!d->manoeuvring || !(L > 0.0) || !(g->wp_a > 1e-9) || !(g->volume > 0.0)) return;
    B = g->wp_a / L;
    T = 2.0 * g->volume / g->wp_a;
    if (g->depth_max > 0.0) T = fmin(T, g->depth_max);
    cb = g->volume / (L * B * T);
    U = hypot(c->vel_body.x, c->vel_body.y);
    if (!(U > 0.0)) return;
    k = WISEI_PI * (T / L) * (T / L);
    yv = -k * (1.0 + 0.40 * cb * B / T);
    yr = -k * (-0.5 + 2.2 * B / L - 0.080 * B / T);
    nv = -k * (0.5 + 2.4 * T / L);
    nr = -k * (0.25 + 0.039 * B / T - 0.56 * B / L);
    xm = 0.5 * (g->x_min + g->x_max);
    vm = c->vel_body.y + c->rates_body.z * xm; /* the sway velocity at the wetted middle */
    r = c->rates_body.z;
    k = 0.5 * d->water_density * U * L * L;
    Y = k * (yv * vm + yr * r * L);
    N = k * L * (nv * vm + nr * r * L);
    w->force.y += Y;
    w->moment.z += N + xm * Y;
}

static double smoothstep(double x, double a, double b)
{
    double t = (x - a) / (b - a);
    t = t < 0.0 ? 0.0 : t > 1.0 ? 1.0 : t;
    return t * t * (3.0 - 2.0 * t);
}

/* Savitsky's dynamic lift on one surface, normal to its bottom, at 0.75 lambda b forward of the
 * trailing edge, from the bottom's angle to the local flow there. */
static void planing(const wise_hydro_def *d, const wise_condition *c, const wisei_planing_state *s, wise_wrench *w)
{
    wise_vec3 n_out, r, v;
    double vt, vn, V, tau, cos_tau, cv, fade, tdeg, cl0d, cl0, clb, lift;
    if (!s->present || !(s->lambda > 0.0)) return;
    n_out = v3_cross(s->tangent, v3(0, 1, 0));
    r = v3_add(s->te, v3_scale(s->tangent, 0.75 * s->lambda * s->beam));
    v = v3_add(c->vel_body, v3_cross(c->rates_body, r));
    vt = v3_dot(v, s->tangent);
    vn = v3_dot(v, n_out);
    if (!(vt > 0.0) || !(vn > 0.0)) return; /* no forward flow, or flow leaving the bottom */
    V = sqrt(vt * vt + vn * vn); /* speeds of water flows: no overflow for hypot to guard */
    tau = atan2(vn, vt);
    if (tau < MAX_TRIM) {
        cos_tau = vt / V;
    } else {
        tau = MAX_TRIM;
        cos_tau = cos(MAX_TRIM);
    }
    cv = V / sqrt(c->g * s->beam);
    fade = smoothstep(cv, d->planing_cv_start, d->planing_cv_full);
    if (fade == 0.0) return;
    tdeg = tau * DEG_PER_RAD;
    {
        /* eq. B-5 (wisei_savitsky_cl0) with its powers shared: tau^1.1 once, lambda^2.5 as
         * lambda^2 sqrt(lambda); cl0d its dynamic part alone */
        double t11 = pow(tdeg, 1.1), sl = sqrt(s->lambda);
        cl0d = t11 * 0.0120 * sl;
        cl0 = t11 * (0.0120 * sl + 0.0055 * s->lambda * s->lambda * sl / (cv * cv));
    }
    if (!(cl0 > 0.0)) return; /* trim or lambda too small to count (underflow) */
    clb = fmax(0.0, wisei_savitsky_clbeta(cl0, s->deadrise * DEG_PER_RAD));
    lift = 0.5 * d->water_density * V * V * s->beam * s->beam * clb * (cl0d / cl0) * fade;
    add_at(w, r, v3_scale(n_out, -lift / cos_tau));
}

void wisei_hydro_forces(const wise_hydro_def *d, const wise_condition *c, const wisei_hydro_geom *g,
                        wise_wrench *out)
{
    wise_wrench w;
    int i;
    memset(&w, 0, sizeof w);
    if (g->volume > 0.0) {
        buoyancy(d, c, g, &w);
        waterplane_damping(d, c, g, &w);
        friction(d, c, g, &w);
        crossflow(d, c, g, &w);
        manoeuvring(d, c, g, &w);
        if (d->planing)
            for (i = 0; i < 2; i++) planing(d, c, &g->planing[i], &w);
    }
    *out = w;
}

/* Strip theory's heave and pitch added mass (hydro.h): per unit length a(x) = rho pi c^2 / 2,
 * with c^2 taken as cbar c, cbar the waterplane's mean half-beam (its area over twice the wetted
 * length), so that the integrals of a, a x and a x^2 are the waterplane's own area moments,
 * turned from the horizon frame to the heading (body x). A strip at x moves down at w - x q.
 * The force A a_w of the water's acceleration (as the hull meets it) is added to *out. */
void wisei_hydro_added_mass(const wise_hydro_def *d, const wise_condition *c, const wisei_hydro_geom *g, double *am,
                            wise_wrench *out)
{
    double hx = c->dcm.m[0][0], hy = c->dcm.m[0][1], n = hypot(hx, hy), k, ax, axx;
    memset(am, 0, 36 * sizeof *am);
    if (!d->added_mass || !(g->volume > 0.0) || !(g->wp_a > 1e-9) || !(g->wet_length > 0.0) || !(n > 0.0)) return;
    hx /= n;
    hy /= n;
    k = d->water_density * WISEI_PI * (g->wp_a / (2.0 * g->wet_length)) / 4.0;
    ax = hx * g->wp_x + hy * g->wp_y;
    axx = hx * hx * g->wp_xx + 2.0 * hx * hy * g->wp_xy + hy * hy * g->wp_yy;
    am[6 * 2 + 2] = k * g->wp_a;
    am[6 * 2 + 4] = am[6 * 4 + 2] = -k * ax;
    am[6 * 4 + 4] = k * axx;
    {
        /* the water's own acceleration drives the added mass as the body's resists it: A a_w,
         * a_w in body axes (its rotation is left out) */
        wise_vec3 aw = m3_mul(&c->dcm, c->water.acceleration);
        double a6[3] = {aw.x, aw.y, aw.z};
        int i, j;
        for (i = 0; i < 6; i++) {
            double f = 0.0;
            for (j = 0; j < 3; j++) f += am[6 * i + j] * a6[j];
            if (i < 3) (&out->force.x)[i] += f;
            else (&out->moment.x)[i - 3] += f;
        }
    }
}
