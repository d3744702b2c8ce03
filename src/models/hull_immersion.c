/* The immersion of a hull: clip at the water plane, integrate by the divergence theorem. */
#include <math.h>
#include <string.h>
#include "hull.h"
#include "core/internal.h"
#include "core/vec.h"
#include "core/sized.h"

/* The deepest a hull is immersed, m: WISE_HULL_MAX_DEPTH of hull.h. */
#define WISEI_IMMERSION_MAX_DEPTH WISE_HULL_MAX_DEPTH
#define VERT_CACHE 256 /* vertices transformed once per call, on the stack (6 KiB) */

typedef struct sums {
    double vol;
    wise_vec3 m1;                   /* first moment of volume */
    double a, ax, ay, axx, ayy, axy; /* waterplane integrals */
    double wet[WISE_SURFACE_COUNT];
    wise_vec3 wetm[WISE_SURFACE_COUNT];
    double xmin[WISE_SURFACE_COUNT], xmax[WISE_SURFACE_COUNT];
} sums;

/* One immersed triangle (p, q, r) relative to the point on the water plane below the CG.
 * bx holds the corners' body-axis x coordinates, for the wetted length. */
static void add_triangle(sums *s, wise_vec3 p, wise_vec3 q, wise_vec3 r, int surf, const double *bx)
{
    double d = v3_dot(p, v3_cross(q, r)) / 6.0;
    wise_vec3 n = v3_scale(v3_cross(v3_sub(q, p), v3_sub(r, p)), 0.5); /* vector area */
    double area = v3_norm(n), nz3 = n.z / 3.0;
    wise_vec3 mpq = v3_scale(v3_add(p, q), 0.5), mqr = v3_scale(v3_add(q, r), 0.5),
              mrp = v3_scale(v3_add(r, p), 0.5), sum = v3_add(v3_add(p, q), r);
    s->vol += d;
    s->m1 = v3_add(s->m1, v3_scale(sum, d / 4.0));
    /* The lid (outward normal up) carries minus the wetted surface's net vector area; for any
     * f independent of z, the integral of f over the lid is the sum of f n_z dA over the wetted
     * triangles (edge-midpoint rule: exact for quadratics). */
    s->a += n.z;
    s->ax += nz3 * sum.x;
    s->ay += nz3 * sum.y;
    s->axx += nz3 * (mpq.x * mpq.x + mqr.x * mqr.x + mrp.x * mrp.x);
    s->ayy += nz3 * (mpq.y * mpq.y + mqr.y * mqr.y + mrp.y * mrp.y);
    s->axy += nz3 * (mpq.x * mpq.y + mqr.x * mqr.y + mrp.x * mrp.y);
    if (surf != WISE_SURFACE_NONE) {
        /* the centroid's moment in the horizon frame, turned into body axes once at the end */
        int k;
        s->wet[surf] += area;
        s->wetm[surf] = v3_add(s->wetm[surf], v3_scale(sum, area / 3.0));
        for (k = 0; k < 3; k++) {
            if (bx[k] < s->xmin[surf]) s->xmin[surf] = bx[k];
            if (bx[k] > s->xmax[surf]) s->xmax[surf] = bx[k];
        }
    }
}

/* The part of a triangle below the water (z >= 0), as a fan of one or two triangles; bx the
 * corners' body x, interpolated along a cut edge as the point is. */
static void clip_triangle(sums *s, const wise_vec3 *t, const double *bx, int surf)
{
    wise_vec3 poly[4];
    double px[4];
    int n = 0, k;
    for (k = 0; k < 3; k++) {
        wise_vec3 a = t[k], b = t[(k + 1) % 3];
        int ina = a.z >= 0.0, inb = b.z >= 0.0;
        if (ina) {
            px[n] = bx[k];
            poly[n++] = a;
        }
        if (ina != inb) {
            double f = a.z / (a.z - b.z);
            wise_vec3 x = v3_add(a, v3_scale(v3_sub(b, a), f));
            x.z = 0.0;
            px[n] = bx[k] + f * (bx[(k + 1) % 3] - bx[k]);
            poly[n++] = x;
        }
    }
    for (k = 1; k + 1 < n; k++) {
        const double fx[3] = {px[0], px[k], px[k + 1]};
        add_triangle(s, poly[0], poly[k], poly[k + 1], surf, fx);
    }
}

int wisei_hull_dry(const wise_hull *h, wise_vec3 pos, const wise_mat3 *C)
{
    const wise_vec3 *c = &h->box_centre, *e = &h->box_half;
    double zmax = pos.z + C->m[0][2] * c->x + C->m[1][2] * c->y + C->m[2][2] * c->z + fabs(C->m[0][2]) * e->x +
                  fabs(C->m[1][2]) * e->y + fabs(C->m[2][2]) * e->z;
    return zmax < 0.0;
}

wise_status wise_hull_immersion(const wise_hull *h, wise_vec3 pos, const wise_mat3 *C, wise_immersion *out)
{
    wise_vec3 hv[VERT_CACHE];
    sums s;
    size_t i;
    int k;
    size_t n;
    if (!h || !C || !out) return WISE_E_NULL;
    n = out->size;
    if (!WISEI_SIZE_OK(wise_immersion, n)) return WISE_E_SIZE;
    if (!v3_finite(pos) || !wisei_all_finite(&C->m[0][0], 9)) return WISE_E_NONFINITE;
    /* Deeper than any water, the moments about the surface overflow: refused, not infinite. */
    if (fabs(pos.z) > WISEI_IMMERSION_MAX_DEPTH) return WISE_E_RANGE;
    if (wisei_hull_dry(h, pos, C)) {
        memset(out, 0, n);
        out->size = n;
        return WISE_OK;
    }
    memset(&s, 0, sizeof s);
    for (k = 0; k < WISE_SURFACE_COUNT; k++) {
        s.xmin[k] = INFINITY;
        s.xmax[k] = -INFINITY;
    }
    /* each vertex into the horizon frame once (a hull of up to VERT_CACHE vertices; a larger
     * one per triangle corner, as before) */
    if (h->nvert <= VERT_CACHE)
        for (i = 0; i < h->nvert; i++) {
            const double *v = h->v + 3 * i;
            hv[i] = m3_tmul(C, v3(v[0], v[1], v[2]));
            hv[i].z += pos.z; /* horizontal offsets from the CG, depth below the water */
        }
    for (i = 0; i < h->ntri; i++) {
        wise_vec3 t[3];
        double bx[3];
        int j, below = 0;
        for (j = 0; j < 3; j++) {
            int vi = h->tri[3 * i + j];
            bx[j] = h->v[3 * vi];
            if (h->nvert <= VERT_CACHE) {
                t[j] = hv[vi];
            } else {
                const double *v = h->v + 3 * vi;
                t[j] = m3_tmul(C, v3(v[0], v[1], v[2]));
                t[j].z += pos.z;
            }
            below += t[j].z > 0.0;
        }
        if (below == 0) continue;
        if (below == 3) add_triangle(&s, t[0], t[1], t[2], h->surf[i], bx);
        else clip_triangle(&s, t, bx, h->surf[i]);
    }
    {
        wise_immersion im = wise_immersion_default();
        im.volume = s.vol > 0.0 ? s.vol : 0.0;
        im.buoyancy_centre = v3(0, 0, 0);
        if (s.vol > 0.0) im.buoyancy_centre = m3_mul(C, v3_sub(v3_scale(s.m1, 1.0 / s.vol), v3(0, 0, pos.z)));
        im.waterplane_area = s.a;
        im.waterplane_x = s.ax;
        im.waterplane_y = s.ay;
        im.waterplane_xx = s.axx;
        im.waterplane_yy = s.ayy;
        im.waterplane_xy = s.axy;
        im.wetted_x_min = im.wetted_x_max = 0.0;
        for (k = 0; k < WISE_SURFACE_COUNT; k++) {
            if (s.wet[k] > 0.0) {
                if (im.wetted_x_min == im.wetted_x_max) {
                    im.wetted_x_min = s.xmin[k];
                    im.wetted_x_max = s.xmax[k];
                } else {
                    im.wetted_x_min = fmin(im.wetted_x_min, s.xmin[k]);
                    im.wetted_x_max = fmax(im.wetted_x_max, s.xmax[k]);
                }
            }
            im.wetted_area[k] = s.wet[k];
            if (s.wet[k] > 0.0) {
                im.wetted_centre[k] = m3_mul(C, v3_sub(v3_scale(s.wetm[k], 1.0 / s.wet[k]), v3(0, 0, pos.z)));
                im.wetted_length[k] = s.xmax[k] - s.xmin[k];
            }
        }
        if (!isfinite(im.volume) || !v3_finite(im.buoyancy_centre) || !isfinite(im.waterplane_xx) ||
            !isfinite(im.waterplane_yy) || !isfinite(im.waterplane_xy))
            return WISE_E_RANGE;
        memcpy(out, &im, n);
        out->size = n;
    }
    return WISE_OK;
}

wise_status wise_hull_immersion_on(const wise_hull *h, wise_vec3 pos, const wise_mat3 *C, const wise_water *surface,
                                   wise_immersion *out)
{
    wise_condition c = wise_condition_default(), on;
    wise_status st;
    if (!h || !C || !surface || !out) return WISE_E_NULL;
    if (!wisei_all_finite(&pos.x, 3) || !wisei_all_finite(&C->m[0][0], 9)) return WISE_E_NONFINITE;
    /* the condition's geometry alone: what the plane's frame is built from */
    c.pos_ned = pos;
    c.dcm = *C;
    c.altitude = -pos.z;
    c.height = c.altitude;
    c.water = *surface;
    if ((st = wise_condition_on_water(&c, &on)) != WISE_OK) return st;
    return wise_hull_immersion(h, on.pos_ned, &on.dcm, out);
}
