/* Hull meshes: validation (closed, outward) and the total volume. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include "hull.h"
#include "core/vec.h"
#include "core/sized.h"

static wise_vec3 vert(const double *v, int i) { return v3(v[3 * i], v[3 * i + 1], v[3 * i + 2]); }

/* What the clip needs (hull.h), from the mesh: the vertices by coordinate, each triangle's
 * corners, surface, corners' body x and area, and the hull's radius. Errors: WISE_E_NOMEM. */
static wise_status fill_clip_data(wise_hull *h)
{
    size_t nv = h->nvert, nt = h->ntri, i;
    h->tris = (wisei_hull_tri *)malloc(nt * sizeof *h->tris);
    h->vsoa = (double *)malloc(3 * nv * sizeof *h->vsoa);
    if (!h->tris || !h->vsoa) return WISE_E_NOMEM;
    h->radius = 0.0;
    for (i = 0; i < nv; i++) {
        wise_vec3 p = vert(h->v, (int)i);
        h->vsoa[i] = p.x;
        h->vsoa[nv + i] = p.y;
        h->vsoa[2 * nv + i] = p.z;
        h->radius = fmax(h->radius, v3_norm(p));
    }
    for (i = 0; i < nt; i++) {
        wisei_hull_tri *t = &h->tris[i];
        int k;
        for (k = 0; k < 3; k++) {
            t->v[k] = h->tri[3 * i + k];
            t->bx[k] = h->v[3 * t->v[k]];
        }
        t->surf = h->surf[i];
        t->area = 0.5 * v3_norm(v3_cross(v3_sub(vert(h->v, t->v[1]), vert(h->v, t->v[0])),
                                         v3_sub(vert(h->v, t->v[2]), vert(h->v, t->v[0]))));
    }
    return WISE_OK;
}

static int cmp_u64(const void *a, const void *b)
{
    uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
    return x < y ? -1 : x > y;
}

/* Every directed edge i->j must meet exactly one j->i, and no directed edge may repeat. */
static wise_status check_closed(const int *t, size_t nt, size_t nv)
{
    size_t n = 3 * nt, i;
    uint64_t *e = (uint64_t *)malloc(n * sizeof *e), *r;
    wise_status st = WISE_OK;
    if (!e) return WISE_E_NOMEM;
    for (i = 0; i < nt; i++) {
        int k;
        for (k = 0; k < 3; k++) {
            uint64_t a = (uint64_t)t[3 * i + k], b = (uint64_t)t[3 * i + (k + 1) % 3];
            e[3 * i + k] = a * nv + b;
        }
    }
    qsort(e, n, sizeof *e, cmp_u64);
    for (i = 1; i < n && st == WISE_OK; i++)
        if (e[i] == e[i - 1]) st = WISE_E_ARGUMENT;
    for (i = 0; i < n && st == WISE_OK; i++) {
        uint64_t rev = (e[i] % nv) * nv + e[i] / nv;
        r = (uint64_t *)bsearch(&rev, e, n, sizeof *e, cmp_u64);
        if (!r) st = WISE_E_ARGUMENT;
    }
    free(e);
    return st;
}


static size_t find_root(size_t *parent, size_t i)
{
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
}

/* Each connected body must enclose a positive volume: an inside-out float would otherwise hide
 * behind a larger hull's volume. */
static wise_status check_bodies(const double *v, size_t nv, const int *t, size_t nt)
{
    size_t *parent = (size_t *)malloc(nv * sizeof *parent), i;
    double *vol = (double *)calloc(nv, sizeof *vol);
    wise_status st = WISE_OK;
    if (!parent || !vol) {
        free(parent);
        free(vol);
        return WISE_E_NOMEM;
    }
    for (i = 0; i < nv; i++) parent[i] = i;
    for (i = 0; i < nt; i++) {
        size_t a = find_root(parent, (size_t)t[3 * i]), b = find_root(parent, (size_t)t[3 * i + 1]),
               c = find_root(parent, (size_t)t[3 * i + 2]);
        parent[b] = a;
        parent[find_root(parent, c)] = a;
    }
    for (i = 0; i < nt; i++) {
        size_t r = find_root(parent, (size_t)t[3 * i]);
        wise_vec3 o = vert(v, (int)r), a = v3_sub(vert(v, t[3 * i]), o), b = v3_sub(vert(v, t[3 * i + 1]), o),
                  c = v3_sub(vert(v, t[3 * i + 2]), o);
        vol[r] += v3_dot(a, v3_cross(b, c)) / 6.0;
    }
    /* a root with triangles has a nonzero sum unless degenerate; unused vertices stay at 0 */
    for (i = 0; i < nt && st == WISE_OK; i++)
        if (!(vol[find_root(parent, (size_t)t[3 * i])] > 0.0)) st = WISE_E_ARGUMENT;
    free(parent);
    free(vol);
    return st;
}

typedef struct edge_of {
    uint64_t key; /* from * nv + to */
    size_t tri;
} edge_of;

static int cmp_edge(const void *a, const void *b)
{
    uint64_t x = ((const edge_of *)a)->key, y = ((const edge_of *)b)->key;
    return x < y ? -1 : x > y;
}

/* The shells: the triangles joined through their edges (a directed edge i->j meets the one
 * j->i, which check_closed has found). Each must enclose a positive volume on its own. A shell
 * turned inside out and joined to another at a corner passed the body check, whose bodies are
 * joined through vertices: its region counted -1, and a box so joined to a smaller inside-out
 * one immersed to 3.7 times the hull's volume. */
static wise_status check_shells(const double *v, size_t nv, const int *t, size_t nt)
{
    size_t n = 3 * nt, i;
    edge_of *e = (edge_of *)malloc(n * sizeof *e);
    size_t *parent = (size_t *)malloc(nt * sizeof *parent);
    double *vol = (double *)calloc(nt, sizeof *vol);
    wise_status st = WISE_OK;
    if (!e || !parent || !vol) {
        free(e);
        free(parent);
        free(vol);
        return WISE_E_NOMEM;
    }
    for (i = 0; i < nt; i++) {
        int k;
        parent[i] = i;
        for (k = 0; k < 3; k++) {
            e[3 * i + k].key = (uint64_t)t[3 * i + k] * nv + (uint64_t)t[3 * i + (k + 1) % 3];
            e[3 * i + k].tri = i;
        }
    }
    qsort(e, n, sizeof *e, cmp_edge);
    for (i = 0; i < n; i++) {
        edge_of rev, *r;
        rev.key = (e[i].key % nv) * nv + e[i].key / nv;
        if ((r = (edge_of *)bsearch(&rev, e, n, sizeof *e, cmp_edge)) != NULL) {
            size_t ra = find_root(parent, e[i].tri), rb = find_root(parent, r->tri);
            if (ra != rb) parent[rb] = ra;
        }
    }
    for (i = 0; i < nt; i++) {
        size_t r = find_root(parent, i);
        wise_vec3 o = vert(v, t[3 * r]), a = v3_sub(vert(v, t[3 * i]), o), b = v3_sub(vert(v, t[3 * i + 1]), o),
                  c = v3_sub(vert(v, t[3 * i + 2]), o);
        vol[r] += v3_dot(a, v3_cross(b, c)) / 6.0;
    }
    for (i = 0; i < nt && st == WISE_OK; i++)
        if (find_root(parent, i) == i && !(vol[i] > 0.0)) st = WISE_E_ARGUMENT; /* inside out, or flat */
    free(e);
    free(parent);
    free(vol);
    return st;
}

/* The mesh's winding number about p, over 4 pi: the sum of its triangles' solid angles (Van
 * Oosterom and Strackee 1983, IEEE Trans. Biomed. Eng. 30, 125: tan(omega / 2) of one). */
static double winding(const double *v, const int *t, size_t nt, wise_vec3 p)
{
    double sum = 0.0;
    size_t i;
    for (i = 0; i < nt; i++) {
        const int *tr = t + 3 * i;
        wise_vec3 a = v3_sub(vert(v, tr[0]), p), b = v3_sub(vert(v, tr[1]), p), c = v3_sub(vert(v, tr[2]), p);
        double la = v3_norm(a), lb = v3_norm(b), lc = v3_norm(c);
        double den = la * lb * lc + v3_dot(a, b) * lc + v3_dot(a, c) * lb + v3_dot(b, c) * la;
        sum += 2.0 * atan2(v3_dot(a, v3_cross(b, c)), den);
    }
    return sum / (4.0 * 3.14159265358979323846);
}

/* A hull is the region its surface winds about once: every point's winding number is 0 or 1.
 * A fold makes a region of -1 or 2 (its volume counted negatively or twice: the immersion then
 * exceeds the hull's volume), and every such region is bordered by some face; so, just inside
 * each face the number must be 1 and just outside 0 or 1 (1 where two parts are glued face to
 * face, as the WiSE-8's forebody and afterbody are at the step). It costs two solid angles per
 * pair of faces: meshes of up to WISEI_WINDING_MAX triangles are checked (a 972-triangle one in
 * 0.07 s, measured; the WiSE-8's 66 in 0.3 ms), larger ones rest on the shell, closure and
 * crossing checks. */
#define WISEI_WINDING_MAX 1024
static wise_status check_winding(const double *v, const int *t, size_t nt)
{
    size_t i;
    if (nt > WISEI_WINDING_MAX) return WISE_OK;
    for (i = 0; i < nt; i++) {
        wise_vec3 a = vert(v, t[3 * i]), b = vert(v, t[3 * i + 1]), c = vert(v, t[3 * i + 2]);
        wise_vec3 n = v3_cross(v3_sub(b, a), v3_sub(c, a)), ctr = v3_scale(v3_add(v3_add(a, b), c), 1.0 / 3.0);
        double area2 = v3_norm(n), win, wout;
        /* a step off the face's centroid, small against the face (n has length twice its area) */
        wise_vec3 off = v3_scale(n, 1e-4 / sqrt(area2));
        win = winding(v, t, nt, v3_sub(ctr, off));
        wout = winding(v, t, nt, v3_add(ctr, off));
        if (!(fabs(win - 1.0) < 0.25) || !(fabs(wout) < 0.25 || fabs(wout - 1.0) < 0.25)) return WISE_E_ARGUMENT;
    }
    return WISE_OK;
}

/* Does the open segment p..q pierce the interior of triangle abc? (Moller-Trumbore, with the
 * ends and the triangle's rim excluded by eps: meeting at an edge or a corner is not crossing.) */
static int segment_pierces(wise_vec3 p, wise_vec3 q, wise_vec3 a, wise_vec3 b, wise_vec3 c, double eps)
{
    wise_vec3 d = v3_sub(q, p), e1 = v3_sub(b, a), e2 = v3_sub(c, a), h = v3_cross(d, e2), s, k;
    double det = v3_dot(e1, h), u, w, r;
    if (fabs(det) < 1e-300) return 0; /* parallel (coplanar overlaps are not looked for) */
    s = v3_sub(p, a);
    u = v3_dot(s, h) / det;
    k = v3_cross(s, e1);
    w = v3_dot(d, k) / det;
    r = v3_dot(e2, k) / det;
    return u > eps && w > eps && u + w < 1.0 - eps && r > eps && r < 1.0 - eps;
}

typedef struct tri_box {
    double lo[3], hi[3];
    size_t i;
} tri_box;

static int cmp_box(const void *a, const void *b)
{
    double x = ((const tri_box *)a)->lo[0], y = ((const tri_box *)b)->lo[0];
    return x < y ? -1 : x > y;
}

/* No two triangles that are not neighbours may cross, and none may be degenerate (no area): a
 * folded or self-intersecting mesh is
 * closed and outward by its edges yet encloses no well-defined volume (one tried reported five
 * times its own). A sweep along x over the triangles' boxes keeps it near n log n. */
static wise_status check_crossings(const double *v, const int *t, size_t nt)
{
    tri_box *b = (tri_box *)malloc(nt * sizeof *b);
    double size = 0.0, eps;
    size_t i, j;
    int k, m;
    if (!b) return WISE_E_NOMEM;
    for (i = 0; i < nt; i++) {
        for (k = 0; k < 3; k++) {
            b[i].lo[k] = b[i].hi[k] = v[3 * t[3 * i] + k];
            for (m = 1; m < 3; m++) {
                double x = v[3 * t[3 * i + m] + k];
                b[i].lo[k] = fmin(b[i].lo[k], x);
                b[i].hi[k] = fmax(b[i].hi[k], x);
            }
            size = fmax(size, b[i].hi[k] - b[i].lo[k]);
        }
        b[i].i = i;
    }
    eps = 1e-9;
    for (i = 0; i < nt; i++) {
        wise_vec3 a = vert(v, t[3 * i]), e1 = v3_sub(vert(v, t[3 * i + 1]), a), e2 = v3_sub(vert(v, t[3 * i + 2]), a);
        if (!(v3_norm(v3_cross(e1, e2)) > 1e-12 * size * size)) {
            free(b);
            return WISE_E_ARGUMENT;
        }
    }
    qsort(b, nt, sizeof *b, cmp_box);
    for (i = 0; i < nt; i++) {
        for (j = i + 1; j < nt && b[j].lo[0] <= b[i].hi[0] + eps * size; j++) {
            const int *ta = t + 3 * b[i].i, *tb = t + 3 * b[j].i;
            wise_vec3 A[3], B[3];
            int shared = 0, hit = 0;
            if (b[j].lo[1] > b[i].hi[1] || b[j].hi[1] < b[i].lo[1] || b[j].lo[2] > b[i].hi[2] || b[j].hi[2] < b[i].lo[2])
                continue;
            for (k = 0; k < 3; k++)
                for (m = 0; m < 3; m++) shared += ta[k] == tb[m];
            /* Neighbours across an edge meet along it, unless folded flat onto each other (a
             * sheet of no thickness: their normals opposite); a common corner alone still lets
             * two triangles cross elsewhere, and the strict test below ignores the corner. */
            if (shared >= 2) {
                wise_vec3 a0 = vert(v, ta[0]), b0 = vert(v, tb[0]);
                wise_vec3 na = v3_cross(v3_sub(vert(v, ta[1]), a0), v3_sub(vert(v, ta[2]), a0));
                wise_vec3 nb = v3_cross(v3_sub(vert(v, tb[1]), b0), v3_sub(vert(v, tb[2]), b0));
                if (v3_dot(na, nb) < -(1.0 - 1e-9) * v3_norm(na) * v3_norm(nb)) {
                    free(b);
                    return WISE_E_ARGUMENT;
                }
                continue;
            }
            for (k = 0; k < 3; k++) {
                A[k] = vert(v, ta[k]);
                B[k] = vert(v, tb[k]);
            }
            for (k = 0; k < 3 && !hit; k++) {
                hit = segment_pierces(A[k], A[(k + 1) % 3], B[0], B[1], B[2], eps) ||
                      segment_pierces(B[k], B[(k + 1) % 3], A[0], A[1], A[2], eps);
            }
            if (hit) {
                free(b);
                return WISE_E_ARGUMENT;
            }
        }
    }
    free(b);
    return WISE_OK;
}

wise_status wisei_hull_from_mesh(const double *v, size_t nv, const int *t, const int *s, size_t nt,
                                 wise_hull **out)
{
    wise_hull *h = (wise_hull *)calloc(1, sizeof *h);
    size_t i;
    double vol = 0.0;
    wise_vec3 m = v3(0, 0, 0);
    if (!h) return WISE_E_NOMEM;
    h->v = (double *)malloc(3 * nv * sizeof(double));
    h->tri = (int *)malloc(3 * nt * sizeof(int));
    h->surf = (unsigned char *)malloc(nt);
    if (!h->v || !h->tri || !h->surf) {
        wise_hull_destroy(h);
        return WISE_E_NOMEM;
    }
    memcpy(h->v, v, 3 * nv * sizeof(double));
    memcpy(h->tri, t, 3 * nt * sizeof(int));
    for (i = 0; i < nt; i++) h->surf[i] = (unsigned char)(s ? s[i] : WISE_SURFACE_OTHER);
    h->nvert = nv;
    h->ntri = nt;
    if (fill_clip_data(h) != WISE_OK) {
        wise_hull_destroy(h);
        return WISE_E_NOMEM;
    }
    /* Relative to the first vertex, to keep the sums well conditioned. */
    for (i = 0; i < nt; i++) {
        wise_vec3 o = vert(v, 0), a = v3_sub(vert(v, t[3 * i]), o), b = v3_sub(vert(v, t[3 * i + 1]), o),
                  c = v3_sub(vert(v, t[3 * i + 2]), o);
        double d = v3_dot(a, v3_cross(b, c)) / 6.0;
        vol += d;
        m = v3_add(m, v3_scale(v3_add(v3_add(a, b), c), d / 4.0));
    }
    if (!(vol > 0.0)) {
        wise_hull_destroy(h);
        return WISE_E_ARGUMENT;
    }
    h->volume = vol;
    {
        wise_vec3 lo = vert(v, 0), hi = lo;
        for (i = 1; i < nv; i++) {
            wise_vec3 p = vert(v, (int)i);
            lo = v3(fmin(lo.x, p.x), fmin(lo.y, p.y), fmin(lo.z, p.z));
            hi = v3(fmax(hi.x, p.x), fmax(hi.y, p.y), fmax(hi.z, p.z));
        }
        h->box_centre = v3_scale(v3_add(lo, hi), 0.5);
        h->box_half = v3_scale(v3_sub(hi, lo), 0.5);
    }
    h->centroid = v3_add(vert(v, 0), v3_scale(m, 1.0 / vol));
    *out = h;
    return WISE_OK;
}

wise_status wise_hull_create_mesh(const double *v, size_t nv, const int *t, const int *s, size_t nt,
                                  wise_hull **out)
{
    size_t i;
    wise_status st;
    if (!out) return WISE_E_NULL;
    *out = NULL;
    if (!v || !t) return WISE_E_NULL;
    if (nt < 4 || nv < 4 || nv > (1u << 24) || nt > (1u << 24)) return WISE_E_RANGE;
    for (i = 0; i < 3 * nv; i++)
        if (!isfinite(v[i])) return WISE_E_NONFINITE;
    for (i = 0; i < 3 * nt; i++)
        if (t[i] < 0 || (size_t)t[i] >= nv) return WISE_E_RANGE;
    if (s)
        for (i = 0; i < nt; i++)
            if (s[i] < 0 || s[i] >= WISE_SURFACE_COUNT) return WISE_E_RANGE;
    st = check_closed(t, nt, nv);
    if (st == WISE_OK) st = check_bodies(v, nv, t, nt);
    if (st == WISE_OK) st = check_shells(v, nv, t, nt);
    if (st == WISE_OK) st = check_crossings(v, t, nt);
    if (st == WISE_OK) st = check_winding(v, t, nt);
    if (st != WISE_OK) return st;
    return wisei_hull_from_mesh(v, nv, t, s, nt, out);
}

wise_status wisei_hull_clone(const wise_hull *src, wise_hull **out)
{
    wise_hull *h = (wise_hull *)malloc(sizeof *h);
    *out = NULL;
    if (!h) return WISE_E_NOMEM;
    *h = *src;
    h->v = (double *)malloc(3 * src->nvert * sizeof(double));
    h->tri = (int *)malloc(3 * src->ntri * sizeof(int));
    h->surf = (unsigned char *)malloc(src->ntri);
    h->tris = (wisei_hull_tri *)malloc(src->ntri * sizeof *h->tris);
    h->vsoa = (double *)malloc(3 * src->nvert * sizeof(double));
    if (!h->v || !h->tri || !h->surf || !h->tris || !h->vsoa) {
        wise_hull_destroy(h);
        return WISE_E_NOMEM;
    }
    memcpy(h->v, src->v, 3 * src->nvert * sizeof(double));
    memcpy(h->tri, src->tri, 3 * src->ntri * sizeof(int));
    memcpy(h->surf, src->surf, src->ntri);
    memcpy(h->tris, src->tris, src->ntri * sizeof *h->tris);
    memcpy(h->vsoa, src->vsoa, 3 * src->nvert * sizeof(double));
    *out = h;
    return WISE_OK;
}

void wise_hull_destroy(wise_hull *h)
{
    if (!h) return;
    free(h->v);
    free(h->tri);
    free(h->surf);
    free(h->tris);
    free(h->vsoa);
    free(h);
}

wise_status wise_hull_volume(const wise_hull *h, double *volume, wise_vec3 *centroid)
{
    if (!h) return WISE_E_NULL;
    if (volume) *volume = h->volume;
    if (centroid) *centroid = h->centroid;
    return WISE_OK;
}

wise_status wise_hull_mesh_size(const wise_hull *h, size_t *nvert, size_t *ntri)
{
    if (!h || !nvert || !ntri) return WISE_E_NULL;
    *nvert = h->nvert;
    *ntri = h->ntri;
    return WISE_OK;
}

wise_status wise_hull_get_mesh(const wise_hull *h, double *vertices, size_t nvert, int *triangles, int *surfaces,
                               size_t ntri)
{
    size_t i;
    if (!h || !vertices || !triangles) return WISE_E_NULL;
    if (nvert < h->nvert || ntri < h->ntri) return WISE_E_RANGE;
    memcpy(vertices, h->v, 3 * h->nvert * sizeof *vertices);
    memcpy(triangles, h->tri, 3 * h->ntri * sizeof *triangles);
    if (surfaces)
        for (i = 0; i < h->ntri; i++) surfaces[i] = h->surf[i];
    return WISE_OK;
}

wise_immersion wise_immersion_default(void)
{
    WISEI_RETURN_SIZED(wise_immersion);
}
