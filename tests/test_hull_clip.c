/* The hull's clip in closed form against the clip it replaced (each cut triangle clipped to a
 * polygon and integrated as a fan of triangles, kept here as the reference): over random water
 * planes, depths, heels and trims, planes through vertices, edges and faces, the wholly dry and
 * wholly wet hull, on the WiSE-8's hull, a box, a stepped hull with floats and a mesh of more
 * vertices than the clip transforms on its stack. Tolerance: 1e-12 of the hull's size L (the
 * largest vertex distance from the CG) to the power each quantity has: volume L^3, its first
 * moment L^4, waterplane area L^2 and moments L^3 and L^4, wetted areas L^2 and their moments
 * L^3, extents L. */
#include "testutil.h"
#include "models/hull.h"

#define TOL 1e-12

/* ---- the reference: the clip as it was (polygon, fan, divergence theorem) ---- */

typedef struct ref_sums {
    double vol;
    wise_vec3 m1;
    double a, ax, ay, axx, ayy, axy;
    double wet[WISE_SURFACE_COUNT];
    wise_vec3 wetm[WISE_SURFACE_COUNT];
    double xmin[WISE_SURFACE_COUNT], xmax[WISE_SURFACE_COUNT];
} ref_sums;

static wise_vec3 r_add(wise_vec3 a, wise_vec3 b) { return tv3(a.x + b.x, a.y + b.y, a.z + b.z); }
static wise_vec3 r_sub(wise_vec3 a, wise_vec3 b) { return tv3(a.x - b.x, a.y - b.y, a.z - b.z); }
static wise_vec3 r_scale(wise_vec3 a, double k) { return tv3(a.x * k, a.y * k, a.z * k); }
static double r_dot(wise_vec3 a, wise_vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static wise_vec3 r_cross(wise_vec3 a, wise_vec3 b)
{
    return tv3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}

static void ref_add_triangle(ref_sums *s, wise_vec3 p, wise_vec3 q, wise_vec3 r, int surf, const double *bx)
{
    double d = r_dot(p, r_cross(q, r)) / 6.0;
    wise_vec3 n = r_scale(r_cross(r_sub(q, p), r_sub(r, p)), 0.5);
    double area = sqrt(r_dot(n, n)), nz3 = n.z / 3.0;
    wise_vec3 mpq = r_scale(r_add(p, q), 0.5), mqr = r_scale(r_add(q, r), 0.5), mrp = r_scale(r_add(r, p), 0.5),
              sum = r_add(r_add(p, q), r);
    s->vol += d;
    s->m1 = r_add(s->m1, r_scale(sum, d / 4.0));
    s->a += n.z;
    s->ax += nz3 * sum.x;
    s->ay += nz3 * sum.y;
    s->axx += nz3 * (mpq.x * mpq.x + mqr.x * mqr.x + mrp.x * mrp.x);
    s->ayy += nz3 * (mpq.y * mpq.y + mqr.y * mqr.y + mrp.y * mrp.y);
    s->axy += nz3 * (mpq.x * mpq.y + mqr.x * mqr.y + mrp.x * mrp.y);
    if (surf != WISE_SURFACE_NONE) {
        int k;
        s->wet[surf] += area;
        s->wetm[surf] = r_add(s->wetm[surf], r_scale(sum, area / 3.0));
        for (k = 0; k < 3; k++) {
            if (bx[k] < s->xmin[surf]) s->xmin[surf] = bx[k];
            if (bx[k] > s->xmax[surf]) s->xmax[surf] = bx[k];
        }
    }
}

static void ref_clip_triangle(ref_sums *s, const wise_vec3 *t, const double *bx, int surf)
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
            wise_vec3 x = r_add(a, r_scale(r_sub(b, a), f));
            x.z = 0.0;
            px[n] = bx[k] + f * (bx[(k + 1) % 3] - bx[k]);
            poly[n++] = x;
        }
    }
    for (k = 1; k + 1 < n; k++) {
        const double fx[3] = {px[0], px[k], px[k + 1]};
        ref_add_triangle(s, poly[0], poly[k], poly[k + 1], surf, fx);
    }
}

typedef struct mesh {
    size_t nv, nt;
    double *v;
    int *t, *s;
} mesh;

static mesh get_mesh(const wise_hull *h)
{
    mesh m;
    assert_ok(wise_hull_mesh_size(h, &m.nv, &m.nt));
    m.v = (double *)malloc(3 * m.nv * sizeof *m.v);
    m.t = (int *)malloc(3 * m.nt * sizeof *m.t);
    m.s = (int *)malloc(m.nt * sizeof *m.s);
    assert_non_null(m.v);
    assert_non_null(m.t);
    assert_non_null(m.s);
    assert_ok(wise_hull_get_mesh(h, m.v, m.nv, m.t, m.s, m.nt));
    return m;
}

static void free_mesh(mesh *m)
{
    free(m->v);
    free(m->t);
    free(m->s);
}

static wise_vec3 to_horizon(const mesh *m, const wise_mat3 *C, double pz, int i)
{
    const double *v = m->v + 3 * i;
    wise_vec3 p = tv3(C->m[0][0] * v[0] + C->m[1][0] * v[1] + C->m[2][0] * v[2],
                      C->m[0][1] * v[0] + C->m[1][1] * v[1] + C->m[2][1] * v[2],
                      C->m[0][2] * v[0] + C->m[1][2] * v[1] + C->m[2][2] * v[2]);
    p.z += pz;
    return p;
}

/* The reference's sums (no dry-box shortcut: a dry hull sums to zero). */
static ref_sums ref_clip(const mesh *m, const wise_mat3 *C, double pz)
{
    ref_sums s;
    size_t i;
    int k;
    memset(&s, 0, sizeof s);
    for (k = 0; k < WISE_SURFACE_COUNT; k++) {
        s.xmin[k] = INFINITY;
        s.xmax[k] = -INFINITY;
    }
    for (i = 0; i < m->nt; i++) {
        wise_vec3 t[3];
        double bx[3];
        int j, below = 0;
        for (j = 0; j < 3; j++) {
            int vi = m->t[3 * i + j];
            bx[j] = m->v[3 * vi];
            t[j] = to_horizon(m, C, pz, vi);
            below += t[j].z > 0.0;
        }
        if (below == 0) continue;
        if (below == 3) ref_add_triangle(&s, t[0], t[1], t[2], m->s[i], bx);
        else ref_clip_triangle(&s, t, bx, m->s[i]);
    }
    return s;
}

/* ---- the comparison ---- */

static double g_worst[8]; /* worst error over the scale, per kind: reported by the last test */

static void near(double got, double want, double scale, int kind)
{
    double e = fabs(got - want) / scale;
    if (e > g_worst[kind]) g_worst[kind] = e;
    if (!(e <= TOL)) fail_msg("kind %d: %.17g against %.17g (%.3g of the scale %.3g)", kind, got, want, e, scale);
}

static double hull_size(const mesh *m)
{
    double L = 0.0;
    size_t i;
    for (i = 0; i < m->nv; i++) {
        double r = sqrt(m->v[3 * i] * m->v[3 * i] + m->v[3 * i + 1] * m->v[3 * i + 1] +
                        m->v[3 * i + 2] * m->v[3 * i + 2]);
        if (r > L) L = r;
    }
    return L;
}

/* One water plane: the library's immersion against the reference's, and whether it was cut. */
/* The hull model's own entry (wisei_hull_wet_sums, no wise_immersion built) gives the public
 * immersion's figures bit for bit: the same sums, the same arithmetic after them. */
static void same_as_model(const wise_hull *h, wise_vec3 pos, const wise_mat3 *C, const wise_immersion *im)
{
    wisei_hull_wet w;
    double wet = 0.0;
    int k;
    memset(&w, 0x5a, sizeof w); /* written in full, or the garbage shows */
    assert_ok(wisei_hull_wet_sums(h, pos, C, &w));
    for (k = 1; k < WISE_SURFACE_COUNT; k++) wet += im->wetted_area[k];
    assert_true(w.volume == im->volume);
    assert_true(w.cb.x == im->buoyancy_centre.x && w.cb.y == im->buoyancy_centre.y &&
                w.cb.z == im->buoyancy_centre.z);
    assert_true(w.wp_a == im->waterplane_area && w.wp_x == im->waterplane_x && w.wp_y == im->waterplane_y);
    assert_true(w.wp_xx == im->waterplane_xx && w.wp_yy == im->waterplane_yy && w.wp_xy == im->waterplane_xy);
    assert_true(w.wet_area == wet);
    assert_true(w.x_min == im->wetted_x_min && w.x_max == im->wetted_x_max);
}

static int compare(const wise_hull *h, const mesh *m, double L, const wise_mat3 *C, double pz)
{
    wise_immersion im = wise_immersion_default();
    ref_sums s = ref_clip(m, C, pz);
    wise_vec3 pos = tv3(1.5, -0.5, pz), bc;
    double xmin = 0.0, xmax = 0.0;
    int k, any = 0;
    assert_ok(wise_hull_immersion(h, pos, C, &im));
    near(im.volume, s.vol > 0.0 ? s.vol : 0.0, L * L * L, 0);
    /* the first moment, in body axes about the CG */
    bc = tv3(0, 0, 0);
    if (s.vol > 0.0) {
        wise_vec3 c = r_sub(r_scale(s.m1, 1.0 / s.vol), tv3(0, 0, pz));
        bc = tv3(C->m[0][0] * c.x + C->m[0][1] * c.y + C->m[0][2] * c.z,
                 C->m[1][0] * c.x + C->m[1][1] * c.y + C->m[1][2] * c.z,
                 C->m[2][0] * c.x + C->m[2][1] * c.y + C->m[2][2] * c.z);
    }
    near(im.volume * im.buoyancy_centre.x, (s.vol > 0.0 ? s.vol : 0.0) * bc.x, L * L * L * L, 1);
    near(im.volume * im.buoyancy_centre.y, (s.vol > 0.0 ? s.vol : 0.0) * bc.y, L * L * L * L, 1);
    near(im.volume * im.buoyancy_centre.z, (s.vol > 0.0 ? s.vol : 0.0) * bc.z, L * L * L * L, 1);
    near(im.waterplane_area, s.a, L * L, 2);
    near(im.waterplane_x, s.ax, L * L * L, 3);
    near(im.waterplane_y, s.ay, L * L * L, 3);
    near(im.waterplane_xx, s.axx, L * L * L * L, 4);
    near(im.waterplane_yy, s.ayy, L * L * L * L, 4);
    near(im.waterplane_xy, s.axy, L * L * L * L, 4);
    for (k = 0; k < WISE_SURFACE_COUNT; k++) {
        near(im.wetted_area[k], s.wet[k], L * L, 5);
        if (s.wet[k] > 0.0) {
            wise_vec3 c = r_sub(r_scale(s.wetm[k], 1.0 / s.wet[k]), tv3(0, 0, pz)), w;
            w = tv3(C->m[0][0] * c.x + C->m[0][1] * c.y + C->m[0][2] * c.z,
                    C->m[1][0] * c.x + C->m[1][1] * c.y + C->m[1][2] * c.z,
                    C->m[2][0] * c.x + C->m[2][1] * c.y + C->m[2][2] * c.z);
            near(im.wetted_area[k] * im.wetted_centre[k].x, s.wet[k] * w.x, L * L * L, 6);
            near(im.wetted_area[k] * im.wetted_centre[k].y, s.wet[k] * w.y, L * L * L, 6);
            near(im.wetted_area[k] * im.wetted_centre[k].z, s.wet[k] * w.z, L * L * L, 6);
            near(im.wetted_length[k], s.xmax[k] - s.xmin[k], L, 7);
            if (!any) {
                xmin = s.xmin[k];
                xmax = s.xmax[k];
                any = 1;
            } else {
                xmin = fmin(xmin, s.xmin[k]);
                xmax = fmax(xmax, s.xmax[k]);
            }
        }
    }
    if (any) {
        near(im.wetted_x_min, xmin, L, 7);
        near(im.wetted_x_max, xmax, L, 7);
    }
    same_as_model(h, pos, C, &im);
    return s.a != 0.0; /* the plane cuts the hull */
}

static double uniform(unsigned *seed, double lo, double hi)
{
    *seed = *seed * 1103515245u + 12345u;
    return lo + (hi - lo) * ((*seed >> 8) & 0xffffff) / 16777215.0;
}

/* Random planes over depth, heel, trim and heading; then planes through each vertex (the
 * depth that puts it exactly on the water); then the wholly dry and wholly wet hull. */
static void sweep(wise_hull *h, unsigned seed, int nrandom, int upright_faces)
{
    mesh m = get_mesh(h);
    double L = hull_size(&m), vol;
    int i, cut = 0;
    wise_mat3 C;
    assert_ok(wise_hull_volume(h, &vol, NULL));
    for (i = 0; i < nrandom; i++) {
        wise_euler e;
        double pz;
        e.phi = uniform(&seed, -0.6, 0.6);
        e.theta = uniform(&seed, -0.4, 0.4);
        e.psi = uniform(&seed, -3.1, 3.1);
        if (i % 4 == 0) e.phi = e.psi = 0.0; /* trim alone */
        assert_ok(wise_dcm_from_euler(e, &C));
        pz = uniform(&seed, -1.2 * L, 1.2 * L);
        cut += compare(h, &m, L, &C, pz);
    }
    assert_true(cut > nrandom / 4); /* most of the planes cut the hull */
    for (i = 0; i < (int)m.nv; i++) {
        wise_euler e;
        wise_vec3 p;
        e.phi = uniform(&seed, -0.5, 0.5);
        e.theta = uniform(&seed, -0.3, 0.3);
        e.psi = uniform(&seed, -3.1, 3.1);
        if (upright_faces && i % 2 == 0) e.phi = e.theta = e.psi = 0.0; /* faces and edges on the water */
        assert_ok(wise_dcm_from_euler(e, &C));
        p = to_horizon(&m, &C, 0.0, i);
        compare(h, &m, L, &C, -p.z); /* vertex i exactly on the water */
    }
    {
        wise_euler e = {0.1, 0.05, 0.3};
        wise_immersion im = wise_immersion_default();
        assert_ok(wise_dcm_from_euler(e, &C));
        compare(h, &m, L, &C, -3.0 * L); /* dry */
        compare(h, &m, L, &C, 3.0 * L);  /* wholly wet */
        assert_ok(wise_hull_immersion(h, tv3(0, 0, 3.0 * L), &C, &im));
        assert_true(fabs(im.volume - vol) <= 1e-12 * L * L * L);
    }
    {
        /* the model's entry refuses what the public one refuses, and leaves its output alone */
        wise_mat3 I = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
        wisei_hull_wet w, w0;
        memset(&w, 0x5a, sizeof w);
        w0 = w;
        assert_int_equal(wisei_hull_wet_sums(NULL, tv3(0, 0, 0), &I, &w), WISE_E_NULL);
        assert_int_equal(wisei_hull_wet_sums(h, tv3(0, NAN, 0), &I, &w), WISE_E_NONFINITE);
        I.m[1][1] = INFINITY;
        assert_int_equal(wisei_hull_wet_sums(h, tv3(0, 0, 0), &I, &w), WISE_E_NONFINITE);
        I.m[1][1] = 1.0;
        assert_int_equal(wisei_hull_wet_sums(h, tv3(0, 0, 2.0 * WISE_HULL_MAX_DEPTH), &I, &w), WISE_E_RANGE);
        assert_memory_equal(&w, &w0, sizeof w);
    }
    free_mesh(&m);
}

static void test_wise8_hull(void **state)
{
    wise_hull *h = NULL;
    (void)state;
    assert_ok(wise_wise8_hull(&h));
    sweep(h, 1u, 4000, 0);
    wise_hull_destroy(h);
}

static void test_box(void **state)
{
    wise_hull *h = make_box(10, 2, 1.5, 1.0);
    (void)state;
    sweep(h, 2u, 2000, 1);
    wise_hull_destroy(h);
}

static void test_stepped_with_floats(void **state)
{
    wise_stepped_hull_def d = wise_stepped_hull_def_default();
    wise_hull *h = NULL, *copy = NULL;
    (void)state;
    d.float_y = 2.0;
    d.float_length = 1.0;
    d.float_width = 0.4;
    d.float_height = 0.3;
    d.float_bottom_z = 0.2;
    assert_ok(wise_hull_create_stepped(&d, &h));
    sweep(h, 3u, 2000, 1);
    assert_ok(wisei_hull_clone(h, &copy)); /* a copy carries the clip's data too */
    sweep(copy, 4u, 500, 0);
    wise_hull_destroy(copy);
    wise_hull_destroy(h);
}

/* An ellipsoid of latitude rings: more vertices than the clip keeps on its stack. */
static void test_many_vertices(void **state)
{
    enum { NLAT = 16, NLON = 20, NV = 2 + (NLAT - 1) * NLON, NT = 2 * NLON * (NLAT - 1) };
    static double v[3 * NV];
    static int t[3 * NT];
    int i, j, n = 0;
    wise_hull *h = NULL;
    (void)state;
    v[0] = 0, v[1] = 0, v[2] = -1.0;             /* top (z down) */
    v[3] = 0, v[4] = 0, v[5] = 1.0;              /* bottom */
    for (i = 1; i < NLAT; i++)
        for (j = 0; j < NLON; j++) {
            double th = 3.14159265358979 * i / NLAT, ph = 2 * 3.14159265358979 * j / NLON;
            double *p = v + 3 * (2 + (i - 1) * NLON + j);
            p[0] = 1.3 * sin(th) * cos(ph), p[1] = 0.8 * sin(th) * sin(ph), p[2] = -cos(th);
        }
#define RING(i, j) (2 + ((i) - 1) * NLON + ((j) % NLON))
    for (j = 0; j < NLON; j++) {
        t[n++] = 0, t[n++] = RING(1, j + 1), t[n++] = RING(1, j);
        t[n++] = 1, t[n++] = RING(NLAT - 1, j), t[n++] = RING(NLAT - 1, j + 1);
    }
    for (i = 1; i + 1 < NLAT; i++)
        for (j = 0; j < NLON; j++) {
            t[n++] = RING(i, j), t[n++] = RING(i, j + 1), t[n++] = RING(i + 1, j);
            t[n++] = RING(i, j + 1), t[n++] = RING(i + 1, j + 1), t[n++] = RING(i + 1, j);
        }
#undef RING
    assert_int_equal(n, 3 * NT);
    /* made without the mesh checks: their crossing test refuses this closed convex mesh (two
     * near-coplanar triangles meeting at a corner read as crossing) */
    assert_ok(wisei_hull_from_mesh(v, NV, t, NULL, NT, &h));
    sweep(h, 5u, 300, 0);
    wise_hull_destroy(h);
    print_message("worst error over its scale: volume %.2g, moment %.2g, waterplane %.2g %.2g %.2g, wetted %.2g %.2g, "
                  "extent %.2g\n",
                  g_worst[0], g_worst[1], g_worst[2], g_worst[3], g_worst[4], g_worst[5], g_worst[6], g_worst[7]);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_wise8_hull),
        cmocka_unit_test(test_box),
        cmocka_unit_test(test_stepped_with_floats),
        cmocka_unit_test(test_many_vertices),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
