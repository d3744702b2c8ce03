/* The immersion of a hull: clip at the water plane, integrate by the divergence theorem. */
#include <math.h>
#include <string.h>
#include "hull.h"
#include "core/internal.h"
#include "core/vec.h"
#include "core/sized.h"

/* The deepest a hull is immersed, m: WISE_HULL_MAX_DEPTH of hull.h. */
#define WISEI_IMMERSION_MAX_DEPTH WISE_HULL_MAX_DEPTH
#define VERT_CACHE 256 /* vertices transformed once per call, on the stack */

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

/* The two triangles (a, x, y) and (a, y, z) of a mesh triangle's part below the water when one
 * corner is dry, fractions w0 and w1 of it, in one pass: add_wet twice, the shared corners'
 * sums once. */
static inline void add_wet2(sums *s, wise_vec3 a, wise_vec3 x, wise_vec3 y, wise_vec3 z, wise_vec3 N, double w0,
                            double w1, double area, int surf, double ba, double bx, double by, double bz)
{
    double ay_x = a.x + y.x, ay_y = a.y + y.y, ay_z = a.z + y.z;
    double s0x = ay_x + x.x, s0y = ay_y + x.y, s0z = ay_z + x.z, s1x = ay_x + z.x, s1y = ay_y + z.y,
           s1z = ay_z + z.z;
    double d0 = w0 * (s0x * N.x + s0y * N.y + s0z * N.z), d1 = w1 * (s1x * N.x + s1y * N.y + s1z * N.z);
    double w = w0 + w1, z0 = w0 * N.z, z1 = w1 * N.z;
    /* twice the edge midpoints: (a, x), (x, y) of the first, (y, z), (z, a) of the second,
     * (a, y) of both */
    double max = a.x + x.x, mxy = x.x + y.x, myz = y.x + z.x, mza = z.x + a.x;
    double may = a.y + x.y, mxy_y = x.y + y.y, myz_y = y.y + z.y, mza_y = z.y + a.y;
    s->vol += d0 + d1;
    s->m1.x += s0x * d0 + s1x * d1;
    s->m1.y += s0y * d0 + s1y * d1;
    s->m1.z += s0z * d0 + s1z * d1;
    s->a += w * N.z;
    s->ax += z0 * s0x + z1 * s1x;
    s->ay += z0 * s0y + z1 * s1y;
    s->axx += z0 * (max * max + mxy * mxy) + w * N.z * (ay_x * ay_x) + z1 * (myz * myz + mza * mza);
    s->ayy += z0 * (may * may + mxy_y * mxy_y) + w * N.z * (ay_y * ay_y) + z1 * (myz_y * myz_y + mza_y * mza_y);
    s->axy += z0 * (max * may + mxy * mxy_y) + w * N.z * (ay_x * ay_y) + z1 * (myz * myz_y + mza * mza_y);
    if (surf != WISE_SURFACE_NONE) {
        double lo = ba < bx ? ba : bx, hi = ba > bx ? ba : bx;
        lo = by < lo ? by : lo;
        hi = by > hi ? by : hi;
        lo = bz < lo ? bz : lo;
        hi = bz > hi ? bz : hi;
        s->wet[surf] += w * area;
        s->wetm[surf].x += area * (w0 * s0x + w1 * s1x);
        s->wetm[surf].y += area * (w0 * s0y + w1 * s1y);
        s->wetm[surf].z += area * (w0 * s0z + w1 * s1z);
        if (lo < s->xmin[surf]) s->xmin[surf] = lo;
        if (hi > s->xmax[surf]) s->xmax[surf] = hi;
    }
}

/* Every triangle of the hull: its corners from the vertices transformed once (hx, hy, hz and
 * wet, when the hull has up to VERT_CACHE of them) or each transformed here. The dry triangles
 * are rejected on their corners' flags, the rest cut in closed form. What is below the water is
 * the whole triangle, the corner triangle at a lone wet corner (its area the product of the two
 * edge fractions), or the whole less the corner triangle at a lone dry corner, as two triangles
 * of the fan from a wet corner. A part lies in the mesh triangle's plane, so its vector area is
 * its fraction of the whole's: one cross product a triangle, no square root (the area is fixed
 * with the hull). */
static void clip_hull(sums *s, const wise_hull *h, const double *hx, const double *hy, const double *hz,
                      const unsigned char *wet, const wise_mat3 *C, double pz)
{
    size_t i;
    int cached = h->nvert <= VERT_CACHE, k;
    for (i = 0; i < h->ntri; i++) {
        const wisei_hull_tri *t = &h->tris[i];
        wise_vec3 p0, p1, p2, a, b_, c, n;
        double ba, bb, bc, f, g;
        int mask;
        if (cached) {
            int i0 = t->v[0], i1 = t->v[1], i2 = t->v[2];
            if (!(wet[i0] | wet[i1] | wet[i2])) continue; /* dry: the common case */
            mask = wet[i0] | wet[i1] << 1 | wet[i2] << 2;
            p0 = v3(hx[i0], hy[i0], hz[i0]), p1 = v3(hx[i1], hy[i1], hz[i1]), p2 = v3(hx[i2], hy[i2], hz[i2]);
        } else {
            const double *v0 = h->v + 3 * t->v[0], *v1 = h->v + 3 * t->v[1], *v2 = h->v + 3 * t->v[2];
            p0 = m3_tmul(C, v3(v0[0], v0[1], v0[2]));
            p1 = m3_tmul(C, v3(v1[0], v1[1], v1[2]));
            p2 = m3_tmul(C, v3(v2[0], v2[1], v2[2]));
            p0.z += pz, p1.z += pz, p2.z += pz;
            mask = (p0.z > 0.0) | (p1.z > 0.0) << 1 | (p2.z > 0.0) << 2;
            if (mask == 0) continue;
        }
        /* turned (keeping the winding) so that a is the lone wet corner, or c the lone dry one */
        if (mask == 1 || mask == 3 || mask == 7) {
            a = p0, b_ = p1, c = p2, ba = t->bx[0], bb = t->bx[1], bc = t->bx[2];
        } else if (mask == 2 || mask == 6) {
            a = p1, b_ = p2, c = p0, ba = t->bx[1], bb = t->bx[2], bc = t->bx[0];
        } else {
            a = p2, b_ = p0, c = p1, ba = t->bx[2], bb = t->bx[0], bc = t->bx[1];
        }
        n = v3_cross(v3_sub(b_, a), v3_sub(c, a)); /* twice the vector area */
        if (mask == 3 || mask == 5 || mask == 6) {
            /* c dry alone: (a, b, q) with q = b + f (c - b), fraction f, and (a, q, r) with
             * r = a + g (c - a), fraction g (1 - f) */
            f = b_.z / (b_.z - c.z);
            g = a.z / (a.z - c.z);
            add_wet2(s, a, b_, cut_point(b_, c, f), cut_point(a, c, g), n, f,
                     g * (c.z / (c.z - b_.z)), /* 1 - f without the cancellation */
                     t->area, t->surf, ba, bb, bb + f * (bc - bb), ba + g * (bc - ba));
            continue;
        }
        if (mask == 7) {
            f = g = 1.0;
        } else {
            /* a wet alone: (a, a + f (b - a), a + g (c - a)), fraction f g */
            f = a.z / (a.z - b_.z);
            g = a.z / (a.z - c.z);
            b_ = cut_point(a, b_, f), c = cut_point(a, c, g);
            bb = ba + f * (bb - ba), bc = ba + g * (bc - ba);
        }
        add_wet(s, a, b_, c, n, f * g, f * g * t->area, t->surf, ba, bb, bc);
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

/* The checks and the sums of an immersion, shared by wise_hull_immersion and the hull model's
 * wisei_hull_wet_sums: WISE_OK with *dry set when the bounding box is above the water (s then
 * untouched), or the sums of the clip. */
static wise_status immerse(const wise_hull *h, wise_vec3 pos, const wise_mat3 *C, sums *out, int *dry)
{
    sums sl, *s = &sl; /* summed in a local, copied out once: the compiler keeps the sums closer */
    double hx[VERT_CACHE], hy[VERT_CACHE], hz[VERT_CACHE];
    unsigned char wet[VERT_CACHE];
    size_t i;
    int k;
    if (!v3_finite(pos) || !wisei_all_finite(&C->m[0][0], 9)) return WISE_E_NONFINITE;
    /* Deeper than any water, the moments about the surface overflow: refused, not infinite. */
    if (fabs(pos.z) > WISEI_IMMERSION_MAX_DEPTH) return WISE_E_RANGE;
    *dry = wisei_hull_dry(h, pos, C);
    if (*dry) return WISE_OK;
    memset(s, 0, sizeof *s);
    for (k = 0; k < WISE_SURFACE_COUNT; k++) {
        s->xmin[k] = INFINITY;
        s->xmax[k] = -INFINITY;
    }
    /* each vertex into the horizon frame once (a hull of up to VERT_CACHE vertices, 6 KiB on
     * the stack; a larger one per triangle corner), from and into arrays of each coordinate, and
     * whether it is below the water */
    if (h->nvert <= VERT_CACHE) {
        const double *vx = h->vsoa, *vy = vx + h->nvert, *vz = vy + h->nvert;
        const double c00 = C->m[0][0], c10 = C->m[1][0], c20 = C->m[2][0], c01 = C->m[0][1], c11 = C->m[1][1],
                     c21 = C->m[2][1], c02 = C->m[0][2], c12 = C->m[1][2], c22 = C->m[2][2], pz = pos.z;
        /* two at a time, which the compiler can pair in vector registers */
        for (i = 0; i + 1 < h->nvert; i += 2) {
            hx[i] = c00 * vx[i] + c10 * vy[i] + c20 * vz[i];
            hx[i + 1] = c00 * vx[i + 1] + c10 * vy[i + 1] + c20 * vz[i + 1];
            hy[i] = c01 * vx[i] + c11 * vy[i] + c21 * vz[i];
            hy[i + 1] = c01 * vx[i + 1] + c11 * vy[i + 1] + c21 * vz[i + 1];
            /* horizontal offsets from the CG, depth below the water */
            hz[i] = c02 * vx[i] + c12 * vy[i] + c22 * vz[i] + pz;
            hz[i + 1] = c02 * vx[i + 1] + c12 * vy[i + 1] + c22 * vz[i + 1] + pz;
        }
        for (; i < h->nvert; i++) {
            hx[i] = c00 * vx[i] + c10 * vy[i] + c20 * vz[i];
            hy[i] = c01 * vx[i] + c11 * vy[i] + c21 * vz[i];
            hz[i] = c02 * vx[i] + c12 * vy[i] + c22 * vz[i] + pz;
        }
        for (i = 0; i < h->nvert; i++) wet[i] = hz[i] > 0.0;
    }
    clip_hull(s, h, hx, hy, hz, wet, C, pos.z);
    *out = sl;
    return WISE_OK;
}

/* The volume and its centre from the sums (0 and the origin when nothing is below the water). */
static void sums_volume(const sums *s, wise_vec3 pos, const wise_mat3 *C, double *volume, wise_vec3 *cb)
{
    *volume = s->vol > 0.0 ? s->vol : 0.0;
    *cb = v3(0, 0, 0);
    if (s->vol > 0.0) *cb = m3_mul(C, v3_sub(v3_scale(s->m1, 1.0 / s->vol), v3(0, 0, pos.z)));
}

/* The wetted extent along body x over the surfaces that have a wetted area (0, 0 if none). */
static void sums_extent(const sums *s, double *x_min, double *x_max)
{
    int k;
    *x_min = *x_max = 0.0;
    for (k = 0; k < WISE_SURFACE_COUNT; k++) {
        if (s->wet[k] > 0.0) {
            if (*x_min == *x_max) {
                *x_min = s->xmin[k];
                *x_max = s->xmax[k];
            } else {
                *x_min = fmin(*x_min, s->xmin[k]);
                *x_max = fmax(*x_max, s->xmax[k]);
            }
        }
    }
}

/* The immersion's refusal of what overflowed (the same test for both entries). */
static int sums_finite(double volume, wise_vec3 cb, const sums *s)
{
    return isfinite(volume) && v3_finite(cb) && isfinite(s->axx) && isfinite(s->ayy) && isfinite(s->axy);
}

wise_status wise_hull_immersion(const wise_hull *h, wise_vec3 pos, const wise_mat3 *C, wise_immersion *out)
{
    sums s;
    int k, dry;
    size_t n;
    wise_status st;
    if (!h || !C || !out) return WISE_E_NULL;
    n = out->size;
    if (!WISEI_SIZE_OK(wise_immersion, n)) return WISE_E_SIZE;
    if ((st = immerse(h, pos, C, &s, &dry)) != WISE_OK) return st;
    if (dry) {
        memset(out, 0, n);
        out->size = n;
        return WISE_OK;
    }
    {
        wise_immersion im;
        memset(&im, 0, sizeof im); /* wise_immersion_default, without the call */
        im.size = sizeof im;
        sums_volume(&s, pos, C, &im.volume, &im.buoyancy_centre);
        im.waterplane_area = s.a;
        im.waterplane_x = s.ax;
        im.waterplane_y = s.ay;
        im.waterplane_xx = s.axx;
        im.waterplane_yy = s.ayy;
        im.waterplane_xy = s.axy;
        sums_extent(&s, &im.wetted_x_min, &im.wetted_x_max);
        for (k = 0; k < WISE_SURFACE_COUNT; k++) {
            im.wetted_area[k] = s.wet[k];
            if (s.wet[k] > 0.0) {
                im.wetted_centre[k] = m3_mul(C, v3_sub(v3_scale(s.wetm[k], 1.0 / s.wet[k]), v3(0, 0, pos.z)));
                im.wetted_length[k] = s.xmax[k] - s.xmin[k];
            }
        }
        if (!sums_finite(im.volume, im.buoyancy_centre, &s)) return WISE_E_RANGE;
        memcpy(out, &im, n);
        out->size = n;
    }
    return WISE_OK;
}

wise_status wisei_hull_wet_sums(const wise_hull *h, wise_vec3 pos, const wise_mat3 *C, wisei_hull_wet *out)
{
    sums s;
    double volume;
    wise_vec3 cb;
    int k, dry;
    wise_status st;
    if (!h || !C || !out) return WISE_E_NULL;
    if ((st = immerse(h, pos, C, &s, &dry)) != WISE_OK) return st;
    if (dry) {
        memset(out, 0, sizeof *out);
        return WISE_OK;
    }
    sums_volume(&s, pos, C, &volume, &cb);
    if (!sums_finite(volume, cb, &s)) return WISE_E_RANGE;
    out->volume = volume;
    out->cb = cb;
    out->wp_a = s.a;
    out->wp_x = s.ax;
    out->wp_y = s.ay;
    out->wp_xx = s.axx;
    out->wp_yy = s.ayy;
    out->wp_xy = s.axy;
    /* summed in wise_immersion's order of the surfaces, from 0.0, as the model summed them */
    out->wet_area = 0.0;
    for (k = 1; k < WISE_SURFACE_COUNT; k++) out->wet_area += s.wet[k];
    sums_extent(&s, &out->x_min, &out->x_max);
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
