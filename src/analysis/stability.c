/* Irodov's static height stability from any craft's aerodynamics slot, over a grid and at a trim
 * (wise/stability.h). */
#include <math.h>
#include <string.h>
#include "core/sized.h"
#include "core/vec.h"
#include "wise/stability.h"
#include "wise/state.h"

const char *wise_height_verdict_name(int v)
{
    switch (v) {
    case WISE_HEIGHT_STABLE: return "stable";
    case WISE_HEIGHT_UNSTABLE: return "unstable";
    case WISE_HEIGHT_NO_GROUND: return "no ground effect";
    default: return "unknown";
    }
}

wise_stability_trim wise_stability_trim_default(void) { WISEI_RETURN_SIZED(wise_stability_trim); }

typedef struct probe {
    wise_model aero;
    wise_craft_def def;
    double V, elevator;
} probe;

/* CL and Cm of the aerodynamics in level flight at (alpha, H): pitch = alpha, wings level, the
 * CG at H plus the floating height over calm water; lift normal to the airspeed (eq. 2-8). */
static wise_status coeffs(const probe *p, double alpha, double H, double *cl, double *cm)
{
    wise_condition c = wise_condition_default();
    wise_euler e = {0, alpha, 0};
    wise_wrench w;
    double qs;
    wise_status st;
    if ((st = wise_condition_set_attitude(&c, e)) != WISE_OK || (st = wise_condition_set_air(&c, p->V, alpha, 0)) != WISE_OK)
        return st;
    c.mass = p->def.mass;
    c.height = H;
    c.altitude = H + p->def.float_height;
    c.pos_ned.z = -c.altitude;
    c.controls.elevator = p->elevator;
    if ((st = wise_model_eval(&p->aero, &c, &w, NULL)) != WISE_OK) return st;
    qs = 0.5 * c.air.density * p->V * p->V * p->def.wing_area;
    *cl = (w.force.x * sin(alpha) - w.force.z * cos(alpha)) / qs;
    *cm = w.moment.y / (qs * p->def.chord);
    return WISE_OK;
}

static wise_status probe_of(const wise_craft *craft, double V, probe *p)
{
    wise_status st;
    memset(p, 0, sizeof *p);
    p->def = wise_craft_def_default();
    if ((st = wise_craft_get_def(craft, &p->def)) != WISE_OK) return st;
    if ((st = wise_craft_get_model(craft, WISE_SLOT_AERO, &p->aero)) != WISE_OK) return st;
    if (!p->aero.wrench) return WISE_E_ARGUMENT;
    p->V = V;
    return WISE_OK;
}

static wise_status point(const probe *p, double alpha, double H, wise_height_stability *out)
{
    const double da = 0.5 * WISEI_DEG, dh = 0.05 * p->def.chord;
    double c0, m0, cap, cam, map, mam, chp, chm, mhp, mhm, hlo, hhi;
    wise_height_stability r;
    wise_status st;
    if (!isfinite(alpha) || !isfinite(H)) return WISE_E_NONFINITE;
    if (fabs(alpha) > 45 * WISEI_DEG || H < 0) return WISE_E_RANGE;
    hlo = H - dh < 0 ? H : H - dh;
    hhi = H + dh;
    if ((st = coeffs(p, alpha, H, &c0, &m0)) != WISE_OK || (st = coeffs(p, alpha + da, H, &cap, &map)) != WISE_OK ||
        (st = coeffs(p, alpha - da, H, &cam, &mam)) != WISE_OK || (st = coeffs(p, alpha, hhi, &chp, &mhp)) != WISE_OK ||
        (st = coeffs(p, alpha, hlo, &chm, &mhm)) != WISE_OK)
        return st;
    memset(&r, 0, sizeof r);
    r.alpha = alpha;
    r.height = H;
    r.cl = c0;
    r.cm = m0;
    r.cl_alpha = (cap - cam) / (2 * da);
    r.cm_alpha = (map - mam) / (2 * da);
    /* per unit h = H / c */
    r.cl_h = (chp - chm) / ((hhi - hlo) / p->def.chord);
    r.cm_h = (mhp - mhm) / ((hhi - hlo) / p->def.chord);
    if (!(fabs(r.cl_alpha) > 1e-9)) return WISE_E_NOSOLUTION;
    r.x_alpha = -r.cm_alpha / r.cl_alpha;
    if (fabs(r.cl_h) < 1e-6) {
        r.x_h = r.margin = NAN;
        r.verdict = WISE_HEIGHT_NO_GROUND;
    } else {
        /* Irodov's criterion: the centre in height ahead of the centre in pitch */
        r.x_h = -r.cm_h / r.cl_h;
        r.margin = r.x_alpha - r.x_h;
        r.verdict = r.margin > 0 ? WISE_HEIGHT_STABLE : WISE_HEIGHT_UNSTABLE;
    }
    *out = r;
    return WISE_OK;
}

static wise_status check_speed(double V)
{
    if (!isfinite(V)) return WISE_E_NONFINITE;
    return V >= 0.1 && V <= 1000 ? WISE_OK : WISE_E_RANGE;
}

wise_status wise_height_stability_at(const wise_craft *craft, double V, double alpha, double H, wise_height_stability *out)
{
    probe p;
    wise_status st;
    if (!craft || !out) return WISE_E_NULL;
    if ((st = check_speed(V)) != WISE_OK || (st = probe_of(craft, V, &p)) != WISE_OK) return st;
    return point(&p, alpha, H, out);
}

wise_status wise_height_stability_map(const wise_craft *craft, double V, const double *alpha, size_t na,
                                      const double *height, size_t nh, wise_height_stability *out)
{
    probe p;
    size_t i, j;
    wise_status st;
    wise_height_stability r;
    if (!craft || !alpha || !height || !out) return WISE_E_NULL;
    if (na == 0 || nh == 0 || na > 10000 || nh > 10000) return WISE_E_RANGE;
    if ((st = check_speed(V)) != WISE_OK || (st = probe_of(craft, V, &p)) != WISE_OK) return st;
    /* every point first, so that out is untouched on an error */
    for (i = 0; i < na; i++)
        for (j = 0; j < nh; j++)
            if ((st = point(&p, alpha[i], height[j], &r)) != WISE_OK) return st;
    for (i = 0; i < na; i++)
        for (j = 0; j < nh; j++) point(&p, alpha[i], height[j], &out[i * nh + j]);
    return WISE_OK;
}

wise_status wise_height_stability_trim(const wise_craft *craft, const wise_trim_request *req, wise_stability_trim *out)
{
    enum { NX = WISE_LINEAR_NX, NU = WISE_LINEAR_NU };
    static const int idx[5] = {WISE_LX_U, WISE_LX_W, WISE_LX_Q, WISE_LX_THETA, WISE_LX_Z};
    wise_stability_trim t = wise_stability_trim_default();
    wise_trim_result res = wise_trim_result_default();
    wise_state *s = NULL;
    double a[NX * NX], b[NX * NU], al[25];
    probe p;
    int i, j;
    wise_status st;
    if (!craft || !req || !out) return WISE_E_NULL;
    if (!WISEI_SIZE_OK(wise_stability_trim, out->size)) return WISE_E_SIZE;
    if (req->size >= offsetof(wise_trim_request, kind) + sizeof(int) && req->kind != WISE_TRIM_LEVEL)
        return WISE_E_ARGUMENT;
    if ((st = wise_state_create(craft, &s)) != WISE_OK) return st;
    if ((st = wise_trim(craft, req, &res, s)) == WISE_OK && (st = probe_of(craft, res.airspeed, &p)) == WISE_OK) {
        p.elevator = res.controls.elevator;
        st = point(&p, res.alpha, res.height, &t.point);
    }
    if (st == WISE_OK) st = wise_linearize(craft, s, a, b);
    if (st == WISE_OK) {
        for (i = 0; i < 5; i++)
            for (j = 0; j < 5; j++) al[i * 5 + j] = a[idx[i] * NX + idx[j]];
        st = wise_eigenvalues(al, 5, t.re, t.im);
        for (i = 0; i < 5; i++) al[i * 5 + 4] = 0;
        if (st == WISE_OK) st = wise_eigenvalues(al, 5, t.re_fixed, t.im_fixed);
    }
    if (st == WISE_OK) st = wise_modes(craft, s, t.modes, &t.nmodes);
    wise_state_destroy(s);
    if (st != WISE_OK) return st;
    t.alpha = res.alpha;
    t.elevator = res.controls.elevator;
    t.power = res.controls.power;
    WISEI_PUT(wise_stability_trim, out, &t);
    return WISE_OK;
}
