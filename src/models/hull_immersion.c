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

/* The point at fraction f from a to b, on the water (z = 0). */
static inline wise_vec3 cut_point(wise_vec3 a, wise_vec3 b, double f)
{
    return v3(a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), 0.0);
}

/* One wet triangle (p, q, r), a whole mesh triangle or a part of one: a fraction w of the mesh
 * triangle whose cross product (twice its outward vector area) is N, its area `area`. The sums
 * take each term without its constant factor, which clip_hull applies once at the end. The
 * cone from the origin to the triangle (divergence theorem) holds centroid . n / 3 (the triple
 * product p . (q x r) / 6), its centroid three quarters of the way to the triangle's. */
static inline void add_wet(sums *s, wise_vec3 p, wise_vec3 q, wise_vec3 r, wise_vec3 N, double w, double area,
                           int surf, double b0, double b1, double b2)
{
    double sx = p.x + q.x + r.x, sy = p.y + q.y + r.y, sz = p.z + q.z + r.z;
    double d = w * (sx * N.x + sy * N.y + sz * N.z), wz = w * N.z;
    double mx0 = p.x + q.x, mx1 = q.x + r.x, mx2 = r.x + p.x; /* twice the edge midpoints */
    double my0 = p.y + q.y, my1 = q.y + r.y, my2 = r.y + p.y;
    s->vol += d;
    s->m1.x += sx * d;
    s->m1.y += sy * d;
    s->m1.z += sz * d;
    /* The lid (outward normal up) carries minus the wetted surface's net vector area; for any
     * f independent of z, the integral of f over the lid is the sum of f n_z dA over the wetted
     * triangles (edge-midpoint rule: exact for quadratics). */
    s->a += wz;
    s->ax += wz * sx;
    s->ay += wz * sy;
    s->axx += wz * (mx0 * mx0 + mx1 * mx1 + mx2 * mx2);
    s->ayy += wz * (my0 * my0 + my1 * my1 + my2 * my2);
    s->axy += wz * (mx0 * my0 + mx1 * my1 + mx2 * my2);
    if (surf != WISE_SURFACE_NONE) {
        /* the centroid's moment in the horizon frame, turned into body axes once at the end;
         * the corners' x are finite (no NaN to keep from fmin) */
        double lo = b0 < b1 ? b0 : b1, hi = b0 > b1 ? b0 : b1;
        lo = b2 < lo ? b2 : lo;
        hi = b2 > hi ? b2 : hi;
        s->wet[surf] += area;
        s->wetm[surf].x += sx * area;
        s->wetm[surf].y += sy * area;
        s->wetm[surf].z += sz * area;
        if (lo < s->xmin[surf]) s->xmin[surf] = lo;
        if (hi > s->xmax[surf]) s->xmax[surf] = hi;
    }
}

/* Every triangle of the hull: its corners from the vertices transformed once (hv, when the hull
 * has up to VERT_CACHE of them) or each transformed here; the dry ones rejected on their depths,
 * the others cut in closed form. What is below the water is the whole triangle, the corner
 * triangle at a lone wet corner (its area the product of the two edge fractions), or the whole
 * less the corner triangle at a lone dry corner, as two triangles of the fan from a wet corner.
 * A part lies in the mesh triangle's plane, so its vector area is its fraction of the whole's:
 * one cross product a triangle, no square root (the area is the hull's, fixed). */
static void clip_hull(sums *s, const wise_hull *h, const wise_vec3 *hv, const wise_mat3 *C, double pz)
{
    size_t i;
    int cached = h->nvert <= VERT_CACHE, k;
    for (i = 0; i < h->ntri; i++) {
        const wisei_hull_tri *t = &h->tris[i];
        wise_vec3 p0, p1, p2, a, b, c, x, y, z = {0, 0, 0}, n;
        double ba, bb, bc, bx, by, bz = 0.0, w0, w1 = 0.0, f, g;
        int mask, parts = 1;
        if (cached) {
            p0 = hv[t->v[0]], p1 = hv[t->v[1]], p2 = hv[t->v[2]];
        } else {
            const double *v0 = h->v + 3 * t->v[0], *v1 = h->v + 3 * t->v[1], *v2 = h->v + 3 * t->v[2];
            p0 = m3_tmul(C, v3(v0[0], v0[1], v0[2]));
            p1 = m3_tmul(C, v3(v1[0], v1[1], v1[2]));
            p2 = m3_tmul(C, v3(v2[0], v2[1], v2[2]));
            p0.z += pz, p1.z += pz, p2.z += pz;
        }
        mask = (p0.z > 0.0) | (p1.z > 0.0) << 1 | (p2.z > 0.0) << 2;
        if (mask == 0) continue;
        /* turned (keeping the winding) so that a is the lone wet corner, or c the lone dry one */
        if (mask == 1 || mask == 3 || mask == 7) {
            a = p0, b = p1, c = p2, ba = t->bx[0], bb = t->bx[1], bc = t->bx[2];
        } else if (mask == 2 || mask == 6) {
            a = p1, b = p2, c = p0, ba = t->bx[1], bb = t->bx[2], bc = t->bx[0];
        } else {
            a = p2, b = p0, c = p1, ba = t->bx[2], bb = t->bx[0], bc = t->bx[1];
        }
        n = v3_cross(v3_sub(b, a), v3_sub(c, a)); /* twice the vector area */
        /* the fan (a, x, y) and, for two parts, (a, y, z) */
        if (mask == 7) {
            x = b, y = c, bx = bb, by = bc, w0 = 1.0;
        } else if (mask == 1 || mask == 2 || mask == 4) {
            /* a wet alone: (a, a + f (b - a), a + g (c - a)), fraction f g */
            f = a.z / (a.z - b.z);
            g = a.z / (a.z - c.z);
            x = cut_point(a, b, f), y = cut_point(a, c, g);
            bx = ba + f * (bb - ba), by = ba + g * (bc - ba);
            w0 = f * g;
        } else {
            /* c dry alone: (a, b, q) with q = b + f (c - b), fraction f, and (a, q, r) with
             * r = a + g (c - a), fraction g (1 - f) */
            f = b.z / (b.z - c.z);
            g = a.z / (a.z - c.z);
            x = b, y = cut_point(b, c, f), z = cut_point(a, c, g);
            bx = bb, by = bb + f * (bc - bb), bz = ba + g * (bc - ba);
            w0 = f;
            w1 = g * (c.z / (c.z - b.z)); /* 1 - f without the cancellation */
            parts = 2;
        }
        for (k = 0; k < parts; k++) {
            double w = k ? w1 : w0;
            add_wet(s, a, k ? y : x, k ? z : y, n, w, w * t->area, t->surf, ba, k ? by : bx, k ? bz : by);
        }
    }
    /* the constant factors: the cone's volume N . S / 18 (S the sum of the corners) and its
     * moment S (N . S) / 72; the lid's n_z = N_z / 2, its first moments N_z S / 6 and its second
     * N_z (sum of twice the midpoints squared) / 24; the wetted centroid's moment S area / 3 */
    s->vol /= 18.0;
    s->m1 = v3_scale(s->m1, 1.0 / 72.0);
    s->a *= 0.5;
    s->ax /= 6.0;
    s->ay /= 6.0;
    s->axx /= 24.0;
    s->ayy /= 24.0;
    s->axy /= 24.0;
    for (k = 0; k < WISE_SURFACE_COUNT; k++) s->wetm[k] = v3_scale(s->wetm[k], 1.0 / 3.0);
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
     * one per triangle corner) */
    if (h->nvert <= VERT_CACHE)
        for (i = 0; i < h->nvert; i++) {
            const double *v = h->v + 3 * i;
            hv[i] = m3_tmul(C, v3(v[0], v[1], v[2]));
            hv[i].z += pos.z; /* horizontal offsets from the CG, depth below the water */
        }
    clip_hull(&s, h, hv, C, pos.z);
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
