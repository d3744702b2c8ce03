/* The stepped planing hull: stations lofted into a closed mesh, plus tip floats. */
#include <math.h>
#include <string.h>
#include "core/sized.h"
#include "hull.h"
#include "core/internal.h"
#include "core/vec.h"

wise_stepped_hull_def wise_stepped_hull_def_default(void)
{
    wise_stepped_hull_def d;
    memset(&d, 0, sizeof d);
    d.size = sizeof d;
    d.beam = 1.0;
    d.deadrise = 10.0 * WISEI_DEG;
    d.step_x = 0.0;
    d.keel_z = 0.5;
    d.step_height = 0.05;
    d.forebody_angle = 4.0 * WISEI_DEG;
    d.run_length = 2.0;
    d.bow_angle = 20.0 * WISEI_DEG;
    d.bow_length = 0.5;
    d.bow_beam = 0.5;
    d.afterbody_angle = -2.0 * WISEI_DEG;
    d.afterbody_length = 1.5;
    d.deck_z = -0.5;
    return d;
}

enum { RING = 5, MAXV = 64, MAXT = 128 };

typedef struct mesh {
    double v[3 * MAXV];
    int t[3 * MAXT], s[MAXT];
    int nv, nt;
} mesh;

static int add_v(mesh *m, double x, double y, double z)
{
    m->v[3 * m->nv] = x;
    m->v[3 * m->nv + 1] = y;
    m->v[3 * m->nv + 2] = z;
    return m->nv++;
}

static void add_t(mesh *m, int a, int b, int c, int surf)
{
    m->t[3 * m->nt] = a;
    m->t[3 * m->nt + 1] = b;
    m->t[3 * m->nt + 2] = c;
    m->s[m->nt++] = surf;
}

/* A section: keel, starboard chine, starboard deck edge, port deck edge, port chine. */
void wisei_planing_surface_finish(wisei_planing_surface *p)
{
    int i;
    p->tangent = v3_scale(v3_sub(p->keel[1], p->keel[0]), 1.0 / v3_norm(v3_sub(p->keel[1], p->keel[0])));
    p->seg[0] = 0.0;
    for (i = 1; i < p->nkeel; i++) p->seg[i] = v3_norm(v3_sub(p->keel[i], p->keel[i - 1]));
    p->tan_deadrise = tan(p->deadrise);
    p->cos_deadrise = cos(p->deadrise);
}

static int add_section(mesh *m, double x, double zk, double half_beam, double deadrise, double zd)
{
    double zc = zk - half_beam * tan(deadrise);
    int first = add_v(m, x, 0.0, zk);
    add_v(m, x, half_beam, zc);
    add_v(m, x, half_beam, zd);
    add_v(m, x, -half_beam, zd);
    add_v(m, x, -half_beam, zc);
    return first;
}

/* The skin between two sections, aft (a) to fore (b); outward for the ring order above. */
static void loft(mesh *m, int a, int b, int surf)
{
    int j;
    for (j = 0; j < RING; j++) {
        int k = (j + 1) % RING;
        add_t(m, a + j, b + j, b + k, surf);
        add_t(m, a + j, b + k, a + k, surf);
    }
}

/* A section's flat end: facing aft (outward -x) or forward. */
static void cap(mesh *m, int s, int facing_forward, int surf)
{
    int j;
    for (j = 1; j + 1 < RING; j++) {
        if (facing_forward) add_t(m, s, s + j + 1, s + j, surf);
        else add_t(m, s, s + j, s + j + 1, surf);
    }
}

static void box(mesh *m, double xc, double yc, double zb, double L, double W, double H, int surf)
{
    static const int f[12][3] = {{0, 1, 2}, {0, 2, 3}, {4, 6, 5}, {4, 7, 6}, {0, 5, 1}, {0, 4, 5},
                                 {1, 6, 2}, {1, 5, 6}, {2, 7, 3}, {2, 6, 7}, {3, 4, 0}, {3, 7, 4}};
    int base = m->nv, i;
    /* bottom (z = zb, the lowest) 0..3, top 4..7; faces counter-clockwise seen from outside */
    double xs[4] = {xc - L / 2, xc + L / 2, xc + L / 2, xc - L / 2};
    double ys[4] = {yc - W / 2, yc - W / 2, yc + W / 2, yc + W / 2};
    for (i = 0; i < 4; i++) add_v(m, xs[i], ys[i], zb);
    for (i = 0; i < 4; i++) add_v(m, xs[i], ys[i], zb - H);
    for (i = 0; i < 12; i++) add_t(m, base + f[i][0], base + f[i][1], base + f[i][2], surf);
}

static wise_status check_def(const wise_stepped_hull_def *d)
{
    /* the fields from beam to float_bottom_z are all doubles, checked together for finiteness */
    const double *p = &d->beam;
    size_t n = (size_t)((const double *)(&d->float_bottom_z + 1) - p);
    double zk_bow = d->keel_z - d->run_length * tan(d->forebody_angle) - d->bow_length * tan(d->bow_angle);
    double za = d->keel_z - d->step_height, za_end = za + d->afterbody_length * tan(d->afterbody_angle);
    double zc_bow = zk_bow - 0.5 * d->bow_beam * tan(d->deadrise);
    if (!wisei_all_finite(p, n)) return WISE_E_NONFINITE;
    if (!(d->beam > 0) || !(d->run_length > 0) || !(d->bow_length > 0) || !(d->bow_beam > 0) ||
        d->bow_beam > d->beam || !(d->afterbody_length > 0) || d->step_height < 0 ||
        d->deadrise < 0 || d->deadrise >= 0.5 * WISEI_PI || fabs(d->forebody_angle) >= 0.5 * WISEI_PI ||
        fabs(d->bow_angle) >= 0.5 * WISEI_PI || fabs(d->afterbody_angle) >= 0.5 * WISEI_PI)
        return WISE_E_RANGE;
    /* every chine must lie below the deck (z down) */
    if (!(d->keel_z - 0.5 * d->beam * tan(d->deadrise) > d->deck_z) || !(zc_bow > d->deck_z) ||
        !(za > d->deck_z) || !(za_end > d->deck_z) ||
        !(d->keel_z - d->run_length * tan(d->forebody_angle) - 0.5 * d->beam * tan(d->deadrise) > d->deck_z))
        return WISE_E_RANGE;
    if (d->float_y != 0.0 &&
        (!(d->float_y > 0) || !(d->float_length > 0) || !(d->float_width > 0) || !(d->float_height > 0) ||
         d->float_y - 0.5 * d->float_width < 0.5 * d->beam))
        return WISE_E_RANGE;
    return WISE_OK;
}

wise_status wisei_hull_create_floats(const wise_stepped_hull_def *d, wise_hull **out)
{
    mesh m;
    wise_status st;
    *out = NULL;
    if ((st = check_def(d)) != WISE_OK) return st;
    if (d->float_y == 0.0) return WISE_E_ARGUMENT;
    memset(&m, 0, sizeof m);
    box(&m, d->float_x, d->float_y, d->float_bottom_z, d->float_length, d->float_width, d->float_height,
        WISE_SURFACE_FLOAT);
    box(&m, d->float_x, -d->float_y, d->float_bottom_z, d->float_length, d->float_width, d->float_height,
        WISE_SURFACE_FLOAT);
    return wise_hull_create_mesh(m.v, (size_t)m.nv, m.t, m.s, (size_t)m.nt, out);
}

wise_status wise_hull_create_stepped(const wise_stepped_hull_def *user, wise_hull **out)
{
    wise_stepped_hull_def dd = wise_stepped_hull_def_default();
    const wise_stepped_hull_def *d = &dd;
    mesh m;
    int s0, s1, s2, a0, a1;
    double hb, x1, z1, x2, z2, za, xa, zae;
    wise_status st;
    wise_hull *h = NULL;
    if (!out) return WISE_E_NULL;
    *out = NULL;
    if (!user) return WISE_E_NULL;
    if (!WISEI_TAKE(wise_stepped_hull_def, &dd, user)) return WISE_E_SIZE;
    hb = 0.5 * d->beam;
    if ((st = check_def(d)) != WISE_OK) return st;
    memset(&m, 0, sizeof m);
    /* forebody: step, end of the straight run, bow */
    x1 = d->step_x + d->run_length;
    z1 = d->keel_z - d->run_length * tan(d->forebody_angle);
    x2 = x1 + d->bow_length;
    z2 = z1 - d->bow_length * tan(d->bow_angle);
    s0 = add_section(&m, d->step_x, d->keel_z, hb, d->deadrise, d->deck_z);
    s1 = add_section(&m, x1, z1, hb, d->deadrise, d->deck_z);
    s2 = add_section(&m, x2, z2, 0.5 * d->bow_beam, d->deadrise, d->deck_z);
    loft(&m, s0, s1, WISE_SURFACE_FOREBODY);
    loft(&m, s1, s2, WISE_SURFACE_FOREBODY);
    cap(&m, s0, 0, WISE_SURFACE_NONE);
    cap(&m, s2, 1, WISE_SURFACE_FOREBODY);
    /* afterbody: transom, step */
    za = d->keel_z - d->step_height;
    xa = d->step_x - d->afterbody_length;
    zae = za + d->afterbody_length * tan(d->afterbody_angle);
    a1 = add_section(&m, xa, zae, hb, 0.0, d->deck_z);
    a0 = add_section(&m, d->step_x, za, hb, 0.0, d->deck_z);
    loft(&m, a1, a0, WISE_SURFACE_AFTERBODY);
    cap(&m, a1, 0, WISE_SURFACE_AFTERBODY);
    cap(&m, a0, 1, WISE_SURFACE_NONE);
    if (d->float_y != 0.0) {
        box(&m, d->float_x, d->float_y, d->float_bottom_z, d->float_length, d->float_width,
            d->float_height, WISE_SURFACE_FLOAT);
        box(&m, d->float_x, -d->float_y, d->float_bottom_z, d->float_length, d->float_width,
            d->float_height, WISE_SURFACE_FLOAT);
    }
    st = wise_hull_create_mesh(m.v, (size_t)m.nv, m.t, m.s, (size_t)m.nt, &h);
    if (st != WISE_OK) return st;
    h->planing[0].present = 1;
    h->planing[0].nkeel = 3;
    h->planing[0].keel[0] = v3(d->step_x, 0, d->keel_z);
    h->planing[0].keel[1] = v3(x1, 0, z1);
    h->planing[0].keel[2] = v3(x2, 0, z2);
    h->planing[0].beam = d->beam;
    h->planing[0].deadrise = d->deadrise;
    h->planing[1].present = 1;
    h->planing[1].nkeel = 2;
    h->planing[1].keel[0] = v3(xa, 0, zae);
    h->planing[1].keel[1] = v3(d->step_x, 0, za);
    h->planing[1].beam = d->beam;
    h->planing[1].deadrise = 0.0;
    wisei_planing_surface_finish(&h->planing[0]);
    wisei_planing_surface_finish(&h->planing[1]);
    *out = h;
    return WISE_OK;
}
