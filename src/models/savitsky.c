/* Savitsky's planing formulas (1964, "Hydrodynamic Design of Planing Hulls"; thesis Appendix B
 * in the published forms) and the Schoenherr friction line. Angles enter the empirical formulas
 * in degrees; the API takes radians. */
#include <math.h>
#include <string.h>
#include "wise/hydro.h"
#include "core/internal.h"
#include "core/vec.h"
#include "savitsky.h"
#include "core/sized.h"

#define DEG_PER_RAD (180.0 / WISEI_PI)

/* Newton on s = 1/sqrt(Cf) for f(s) = 0.242 s + 2 log10(s) - log10(Re) = 0. f is increasing and
 * concave, so iterates started left of the root (f < 0) rise monotonically to it. */
double wisei_schoenherr(double re)
{
    double s = fmin(1.0, 0.5 * sqrt(re)), lre = log10(re);
    int i;
    for (i = 0; i < 100; i++) {
        double f = 0.242 * s + 2.0 * log10(s) - lre;
        double ds = f / (0.242 + 2.0 / (s * log(10.0)));
        s -= ds;
        if (fabs(ds) <= 1e-15 * s) break;
    }
    return 1.0 / (s * s);
}

/* Schoenherr's line as s = 1/sqrt(Cf) against L = log10(Re): a polynomial of degree 12 in
 * x = (2 L - 13) / 7 on L from 3 to 10 (Re 1e3 to 1e10). It is the Chebyshev series fitted to
 * the Newton solution above at 200 Chebyshev nodes, turned into powers of x (exactly, then
 * rounded) so that Estrin's scheme can evaluate it in four dependent steps, not twelve; the two
 * forms agree to 1.4e-15, and the error is below 2e-9 relative in Cf over the range
 * (tests/test_savitsky.c samples it). */
static const double schoenherr_poly[13] = {
    16.744794795512544, 11.90993991911852, 0.7476276328722005, -0.26064150034020844,
    0.09257194725605444, -0.031488816119212955, 0.009631085968152318, -0.002248776316992008,
    0.00017034666634572183, 0.00014271641830419015, -0.00021446360915433637, 0.00023759771102049832,
    -9.234509489033358e-05};

double wisei_schoenherr_fast(double re)
{
    const double *a = schoenherr_poly;
    double x, x2, x4, q0, q1, q2, s;
    if (!(re >= 1e3 && re <= 1e10)) return wisei_schoenherr(re);
    x = (2.0 * log10(re) - 13.0) / 7.0; /* L in [3, 10] onto [-1, 1] */
    x2 = x * x;
    x4 = x2 * x2;
    q0 = (a[0] + a[1] * x) + (a[2] + a[3] * x) * x2;
    q1 = (a[4] + a[5] * x) + (a[6] + a[7] * x) * x2;
    q2 = (a[8] + a[9] * x) + (a[10] + a[11] * x) * x2;
    s = (q0 + q1 * x4) + (q2 + a[12] * x4) * (x4 * x4);
    return 1.0 / (s * s);
}

wise_status wise_schoenherr_cf(double re, double *cf)
{
    if (!cf) return WISE_E_NULL;
    if (!isfinite(re)) return WISE_E_NONFINITE;
    if (!(re > 0.0)) return WISE_E_RANGE;
    {
        double v = wisei_schoenherr(re);
        if (!isfinite(v) || !(v > 0.0)) return WISE_E_RANGE; /* Re far outside any water flow */
        *cf = v;
    }
    return WISE_OK;
}

double wisei_savitsky_cl0(double tau_deg, double lambda, double cv)
{
    return pow(tau_deg, 1.1) * (0.0120 * sqrt(lambda) + 0.0055 * pow(lambda, 2.5) / (cv * cv));
}

double wisei_savitsky_clbeta(double cl0, double beta_deg)
{
    if (beta_deg == 0.0 && isfinite(cl0)) return cl0; /* a flat bottom: no power to take */
    return cl0 - 0.0065 * beta_deg * pow(cl0, 0.6);
}

wise_status wise_savitsky_cl0(double trim, double lambda, double cv, double *cl0)
{
    if (!cl0) return WISE_E_NULL;
    if (!isfinite(trim) || !isfinite(lambda) || !isfinite(cv)) return WISE_E_NONFINITE;
    if (trim < 0.0 || lambda < 0.0 || !(cv > 0.0)) return WISE_E_RANGE;
    {
        double v = wisei_savitsky_cl0(trim * DEG_PER_RAD, lambda, cv);
        if (!isfinite(v)) return WISE_E_RANGE;
        *cl0 = v;
    }
    return WISE_OK;
}

wise_status wise_savitsky_clbeta(double cl0, double deadrise, double *clbeta)
{
    if (!clbeta) return WISE_E_NULL;
    if (!isfinite(cl0) || !isfinite(deadrise)) return WISE_E_NONFINITE;
    if (cl0 < 0.0 || deadrise < 0.0) return WISE_E_RANGE;
    {
        double v = wisei_savitsky_clbeta(cl0, deadrise * DEG_PER_RAD);
        if (!isfinite(v)) return WISE_E_RANGE;
        *clbeta = v;
    }
    return WISE_OK;
}

/* Bisection on an increasing function g(x) - target over [lo, hi]. */
static double bisect(double (*g)(double, const double *), const double *p, double target, double lo, double hi)
{
    int i;
    for (i = 0; i < 200 && hi - lo > 1e-15 * fmax(1.0, hi); i++) {
        double mid = 0.5 * (lo + hi);
        if (g(mid, p) < target) lo = mid; else hi = mid;
    }
    return 0.5 * (lo + hi);
}

static double clbeta_of(double cl0, const double *p) { return wisei_savitsky_clbeta(cl0, p[0]); }

wise_status wise_savitsky_cl0_from_clbeta(double clbeta, double deadrise, double *cl0)
{
    double beta = deadrise * DEG_PER_RAD, hi = fmax(1.0, 2.0 * clbeta + 1.0);
    /* CLbeta(CL0) increases once CL0^0.4 > 0.6 * 0.0065 beta; search above that point */
    double lo = pow(0.6 * 0.0065 * beta, 2.5);
    if (!cl0) return WISE_E_NULL;
    if (!isfinite(clbeta) || !isfinite(deadrise)) return WISE_E_NONFINITE;
    if (clbeta < 0.0 || deadrise < 0.0 || clbeta < wisei_savitsky_clbeta(lo, beta)) return WISE_E_RANGE;
    while (wisei_savitsky_clbeta(hi, beta) < clbeta && isfinite(hi)) hi *= 2.0;
    if (!isfinite(hi) || !isfinite(lo)) return WISE_E_RANGE;
    *cl0 = bisect(clbeta_of, &beta, clbeta, lo, hi);
    return WISE_OK;
}

static double cl0_of(double lambda, const double *p) { return wisei_savitsky_cl0(p[0], lambda, p[1]); }

wise_status wise_savitsky_lambda(double cl0, double trim, double cv, double *lambda)
{
    double p[2], hi = 1.0;
    if (!lambda) return WISE_E_NULL;
    if (!isfinite(cl0) || !isfinite(trim) || !isfinite(cv)) return WISE_E_NONFINITE;
    if (!(trim > 0.0) || cl0 < 0.0 || !(cv > 0.0)) return WISE_E_RANGE;
    p[0] = trim * DEG_PER_RAD;
    p[1] = cv;
    while (wisei_savitsky_cl0(p[0], hi, cv) < cl0 && isfinite(hi)) hi *= 2.0;
    if (!isfinite(hi)) return WISE_E_RANGE;
    {
        double v = bisect(cl0_of, p, cl0, 0.0, hi);
        if (!isfinite(v)) return WISE_E_RANGE;
        *lambda = v;
    }
    return WISE_OK;
}

double wisei_savitsky_centre(double lambda, double cv)
{
    return lambda * (0.75 - 1.0 / (5.21 * cv * cv / (lambda * lambda) + 2.39));
}

wise_status wise_savitsky_centre(double lambda, double cv, double *lp_over_b)
{
    if (!lp_over_b) return WISE_E_NULL;
    if (!isfinite(lambda) || !isfinite(cv)) return WISE_E_NONFINITE;
    if (!(lambda > 0.0) || !(cv > 0.0)) return WISE_E_RANGE;
    {
        double v = wisei_savitsky_centre(lambda, cv);
        if (!isfinite(v)) return WISE_E_RANGE;
        *lp_over_b = v;
    }
    return WISE_OK;
}

wise_planing_case wise_planing_case_default(void)
{
    WISEI_RETURN_SIZED(wise_planing_case);
}

wise_planing_result wise_planing_result_default(void)
{
    WISEI_RETURN_SIZED(wise_planing_result);
}

/* For a trim: lambda from the lift needed, and how far the centre of pressure falls short of
 * the CG (positive: ahead of it). */
static int balance(const wise_planing_case *c, double clbeta, double cv, double tau, double *lambda, double *gap)
{
    double cl0;
    if (wise_savitsky_cl0_from_clbeta(clbeta, c->deadrise, &cl0) != WISE_OK) return 0;
    if (wise_savitsky_lambda(cl0, tau, cv, lambda) != WISE_OK) return 0;
    *gap = wisei_savitsky_centre(*lambda, cv) * c->beam - c->lcg;
    return 1;
}

wise_status wise_planing_equilibrium(const wise_planing_case *user, wise_planing_result *out)
{
    wise_planing_case cc = wise_planing_case_default();
    const wise_planing_case *c = &cc;
    wise_planing_result r = wise_planing_result_default();
    double lo = 0.5 * WISEI_DEG, hi = 20.0 * WISEI_DEG, lam, gap_lo, gap_hi, gap, cl0, tau_d, cfb;
    int i;
    if (!user || !out) return WISE_E_NULL;
    if (!WISEI_TAKE(wise_planing_case, &cc, user) || !WISEI_SIZE_OK(wise_planing_result, out->size))
        return WISE_E_SIZE;
    if (!wisei_all_finite(&c->displacement, 10)) return WISE_E_NONFINITE;
    if (!(c->displacement > 0) || !(c->lcg > 0) || !(c->beam > 0) || c->deadrise < 0 || !(c->speed > 0) ||
        !(c->g > 0) || !(c->nu > 0) || !(c->rho_lift > 0) || !(c->rho_drag > 0) || c->dcf < 0)
        return WISE_E_RANGE;
    r.cv = c->speed / sqrt(c->g * c->beam);
    r.clbeta = c->displacement / (0.5 * c->rho_lift * c->speed * c->speed * c->beam * c->beam);
    /* a lower trim needs a longer wetted length, which puts the centre of pressure further
     * forward of the transom: the gap falls as the trim rises */
    if (!balance(c, r.clbeta, r.cv, lo, &lam, &gap_lo) || !balance(c, r.clbeta, r.cv, hi, &lam, &gap_hi) ||
        gap_lo < 0.0 || gap_hi > 0.0)
        return WISE_E_NOSOLUTION;
    for (i = 0; i < 200 && hi - lo > 1e-13; i++) {
        double mid = 0.5 * (lo + hi);
        if (!balance(c, r.clbeta, r.cv, mid, &lam, &gap)) return WISE_E_NOSOLUTION;
        if (gap > 0.0) lo = mid; else hi = mid;
    }
    r.trim = 0.5 * (lo + hi);
    balance(c, r.clbeta, r.cv, r.trim, &r.lambda, &gap);
    wise_savitsky_cl0_from_clbeta(r.clbeta, c->deadrise, &cl0);
    r.cl0 = cl0;
    tau_d = r.trim * DEG_PER_RAD;
    r.vm = c->speed * sqrt(1.0 - 0.0120 * pow(tau_d, 1.1) / (sqrt(r.lambda) * cos(r.trim)));
    r.re = r.vm * r.lambda * c->beam / c->nu;
    r.cf = wisei_schoenherr(r.re);
    cfb = r.cf + c->dcf;
    r.df = 0.5 * c->rho_drag * r.vm * r.vm * r.lambda * c->beam * c->beam * cfb / cos(c->deadrise);
    r.drag = c->displacement * tan(r.trim) + r.df / cos(r.trim);
    WISEI_PUT(wise_planing_result, out, &r);
    return WISE_OK;
}
