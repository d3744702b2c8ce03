/* The sea's patches: the built-in sea's moments over a patch (wise_sea_patch_fn, from one phase
 * per wave and the rule's offsets) against the same sums over the rule's points from the direct
 * sum (wise_sea_fn), and the core's condition from the moments against the one from the points.
 *
 * The bound. Both sums round each wave's phase k.x - w t + phase, so they differ by a few ulp of
 * its size, |k| |x| + w t + 2 pi, times the wave's amplitude: the difference grows with time and
 * distance from the origin. Over n waves of amplitude a_j, k_j <= k and w_j <= w, for a patch
 * within R of the origin and D of its centre, it is at most
 *     |d eta| <= sum a_j (1.5e-11 + 8 eps (k (R + D) + w t + 2 pi)),  eps = 2^-53,
 * the 1.5e-11 the table sines' error and the sums' rounding (the sines were within 3.8e-12
 * each, three factors a wave; since the 16,384-entry table within 1.3e-12, the bound kept); the velocity's times w, the acceleration's times w^2, the offset moments' times D.
 * Within 1 km and 1e4 s that is below 1e-9 m and 1e-9 m/s, the tolerances held below (the
 * issue's), for the seas tried. */
#include "testutil.h"

#define EPS 1.1102230246251565e-16 /* 2^-53 */

static double rnd(uint64_t *s)
{
    *s = *s * 6364136223846793005ull + 1442695040888963407ull;
    return (double)(*s >> 11) / 9007199254740992.0;
}

/* The largest wavenumber and frequency of a built-in sea: its band ends at 5 peak frequencies
 * (env.h), an Airy wave is its own. */
static void extremes(const wise_sea_def *d, double *k, double *w)
{
    *w = (d->kind == WISE_SEA_AIRY ? 1.0 : 5.0) * 2.0 * TEST_PI / d->period;
    *k = *w * *w / WISE_G0;
}

/* A patch at a random place, size and attitude: headings all round, pitch and roll to 60 deg (the
 * axes foreshortened by them), every rule of 1 to 4 points each way. */
static wise_sea_patch random_patch(uint64_t *seed, double reach)
{
    wise_sea_patch p = wise_sea_patch_default();
    wise_euler e;
    wise_mat3 c;
    e.psi = 2.0 * TEST_PI * rnd(seed);
    e.theta = (rnd(seed) - 0.5) * 120.0 * TEST_DEG;
    e.phi = (rnd(seed) - 0.5) * 120.0 * TEST_DEG;
    assert_ok(wise_dcm_from_euler(e, &c));
    p.ax = c.m[0][0];
    p.ay = c.m[0][1];
    p.bx = c.m[1][0];
    p.by = c.m[1][1];
    p.x = (2.0 * rnd(seed) - 1.0) * reach;
    p.y = (2.0 * rnd(seed) - 1.0) * reach;
    p.length = 0.5 + 12.0 * rnd(seed);
    p.width = 0.5 + 12.0 * rnd(seed);
    p.along = 1 + (int)(4.0 * rnd(seed));
    p.across = 1 + (int)(4.0 * rnd(seed));
    p.elevation_only = rnd(seed) < 0.25;
    return p;
}

static double vmax(wise_vec3 a, wise_vec3 b)
{
    return fmax(fabs(a.x - b.x), fmax(fabs(a.y - b.y), fabs(a.z - b.z)));
}

typedef struct worst {
    double eta, eta_moment, vel, vel_moment, acc; /* the largest differences */
    double ratio;                                 /* the largest difference over its bound */
} worst;

static void note(worst *w, double *field, double diff, double bound)
{
    if (diff > *field) *field = diff;
    if (diff / bound > w->ratio) w->ratio = diff / bound;
    if (!(diff <= bound)) fail_msg("difference %.3g over its bound %.3g", diff, bound);
}

/* n random patches of one sea at times from t0 to t0 + 100 s, within reach of the origin:
 * the moments from eval_patch against those from the points, within the bound. */
static worst compare(const wise_sea_def *d, int n, double t0, double reach, uint64_t seed)
{
    wise_sea fast, slow;
    worst w;
    double k, om, sum_a;
    int i;
    memset(&w, 0, sizeof w);
    extremes(d, &k, &om);
    assert_ok(wise_sea_create(d, &fast));
    assert_non_null(fast.eval_patch);
    slow = fast;
    slow.eval_patch = NULL; /* the same waves through the points */
    sum_a = fast.crest;
    for (i = 0; i < n; i++) {
        wise_sea_patch p = random_patch(&seed, reach);
        wise_sea_moments a = wise_sea_moments_default(), b = wise_sea_moments_default();
        double t = t0 + 100.0 * rnd(&seed), D = 0.5 * hypot(p.length, p.width), R = hypot(p.x, p.y) + D;
        double e = sum_a * (1.5e-11 + 8.0 * EPS * (k * R + om * t + 2.0 * TEST_PI));
        assert_ok(wise_sea_eval_patch(&fast, t, &p, &a));
        assert_ok(wise_sea_eval_patch(&slow, t, &p, &b));
        note(&w, &w.eta, fabs(a.elevation - b.elevation), e);
        if (p.elevation_only) {
            assert_true(a.elevation_along == 0.0 && a.velocity.x == 0.0 && a.acceleration.z == 0.0);
            continue;
        }
        note(&w, &w.eta_moment, fmax(fabs(a.elevation_along - b.elevation_along),
                                     fabs(a.elevation_across - b.elevation_across)), e * D);
        note(&w, &w.vel, vmax(a.velocity, b.velocity), e * om);
        note(&w, &w.vel_moment, fmax(vmax(a.velocity_along, b.velocity_along),
                                     vmax(a.velocity_across, b.velocity_across)), e * om * D);
        note(&w, &w.acc, vmax(a.acceleration, b.acceleration), e * om * om);
    }
    wise_sea_release(&fast);
    return w;
}

/* The moments equal the points' sums within the bound, for short and long crests, short and
 * long waves, one wave and 512, near the origin and 10 km out, from t = 0 to 1e5 s; within
 * 1 km and 1e4 s also within 1e-9 m, 1e-9 m/s and 1e-8 m/s^2. */
static void test_patch_equals_points(void **unused)
{
    static const struct { int kind, n; double hs, tp, spread; } seas[] = {
        {WISE_SEA_JONSWAP, 128, 1.5, 5.5, 10.0}, /* the benchmarks' */
        {WISE_SEA_JONSWAP, 128, 0.5, 3.5, 0.0},  /* the 200-sea study's */
        {WISE_SEA_PM, 512, 1.25, 5.0, 0.0},
        {WISE_SEA_JONSWAP, 32, 0.02, 0.5, 30.0}, /* waves of 1.6 cm to 0.39 m, k to 402 rad/m */
        {WISE_SEA_AIRY, 1, 2.0, 8.0, 0.0}};
    static const double t0[] = {0.0, 1e3, 1e4, 1e5}, reach[] = {1e2, 1e3, 1e3, 1e4};
    size_t i, j;
    (void)unused;
    for (i = 0; i < sizeof seas / sizeof seas[0]; i++) {
        wise_sea_def d = wise_sea_def_default();
        d.kind = seas[i].kind;
        d.components = seas[i].n;
        d.height = seas[i].hs;
        d.period = seas[i].tp;
        d.spreading = seas[i].spread;
        d.direction = 0.3 * (double)i;
        d.seed = 11 + i;
        for (j = 0; j < sizeof t0 / sizeof t0[0]; j++) {
            worst w = compare(&d, 300, t0[j], reach[j], 1 + 100 * i + j);
            print_message("sea %zu, t %6.0e s, within %5.0e m: eta %.1e m, its moments %.1e m2, velocity %.1e m/s, "
                          "%.1e m2/s, acceleration %.1e m/s2 (at most %.2g of the bound)\n",
                          i, t0[j], reach[j], w.eta, w.eta_moment, w.vel, w.vel_moment, w.acc, w.ratio);
            if (t0[j] <= 1e4 && reach[j] <= 1e3) {
                assert_true(w.eta <= 1e-9 && w.vel <= 1e-9 && w.acc <= 1e-8);
                assert_true(w.eta_moment <= 1e-8 && w.vel_moment <= 1e-8);
            }
        }
    }
}

static int moments_equal(const wise_sea_moments *a, const wise_sea_moments *b)
{
    return a->elevation == b->elevation && a->elevation_along == b->elevation_along &&
           a->elevation_across == b->elevation_across && vmax(a->velocity, b->velocity) == 0.0 &&
           vmax(a->velocity_along, b->velocity_along) == 0.0 && vmax(a->velocity_across, b->velocity_across) == 0.0 &&
           vmax(a->acceleration, b->acceleration) == 0.0;
}

/* The core's pair of patches in one call (the wing's 2 by 2 for its elevation, the hull's 4 by 2
 * in full, on the same axes: the built-in sea sums both in one pass over the waves) gives the
 * same values as each patch alone, which test_patch_equals_points holds to the points; a pair
 * on other axes or rules too; the wing's alone (a pass of its own) the elevation of the same
 * patch's full sums. For each of the five seas, 300 random pairs from 0 to 1e4 s
 * within 1 km. */
static void test_pair_equals_single(void **unused)
{
    static const struct { int kind, n; double hs, tp, spread; } seas[] = {
        {WISE_SEA_JONSWAP, 128, 1.5, 5.5, 10.0}, {WISE_SEA_JONSWAP, 128, 0.5, 3.5, 0.0},
        {WISE_SEA_PM, 512, 1.25, 5.0, 0.0},      {WISE_SEA_JONSWAP, 32, 0.02, 0.5, 30.0},
        {WISE_SEA_AIRY, 1, 2.0, 8.0, 0.0}};
    uint64_t seed = 77;
    size_t i;
    int j;
    (void)unused;
    for (i = 0; i < sizeof seas / sizeof seas[0]; i++) {
        wise_sea_def d = wise_sea_def_default();
        wise_sea sea;
        d.kind = seas[i].kind;
        d.components = seas[i].n;
        d.height = seas[i].hs;
        d.period = seas[i].tp;
        d.spreading = seas[i].spread;
        d.direction = 0.7 * (double)i;
        assert_ok(wise_sea_create(&d, &sea));
        for (j = 0; j < 300; j++) {
            wise_sea_patch p[2], wing;
            wise_sea_moments two[2], one[2], alone;
            const double t = 1e4 * rnd(&seed), off = 10.0 * (rnd(&seed) - 0.5);
            int k;
            p[1] = random_patch(&seed, 1e3);
            p[1].along = 4;
            p[1].across = 2;
            p[1].elevation_only = 0;
            p[0] = p[1];
            p[0].x = p[1].x + off * p[1].ax; /* the wing ahead of or behind the hull's centre */
            p[0].y = p[1].y + off * p[1].ay;
            p[0].length = 0.3 + 3.0 * rnd(&seed);
            p[0].width = 1.0 + 20.0 * rnd(&seed);
            p[0].along = 2;
            p[0].elevation_only = 1;
            if (j % 10 == 9) p[0].ax += 1e-3; /* not the core's pair: summed one by one */
            if (j % 10 == 8) p[0].along = 3;
            for (k = 0; k < 2; k++) two[k] = one[k] = wise_sea_moments_default();
            wing = p[0];
            wing.elevation_only = 0; /* the general sums' elevation: the same operations */
            alone = wise_sea_moments_default();
            assert_ok(sea.eval_patch(sea.ctx, t, 2, p, two));
            assert_ok(sea.eval_patch(sea.ctx, t, 1, &p[0], &one[0]));
            assert_ok(sea.eval_patch(sea.ctx, t, 1, &p[1], &one[1]));
            assert_ok(sea.eval_patch(sea.ctx, t, 1, &wing, &alone));
            assert_true(moments_equal(&two[0], &one[0]));
            assert_true(moments_equal(&two[1], &one[1]));
            assert_true(one[0].elevation == alone.elevation);
            assert_true(two[0].elevation != 0.0 && two[1].velocity_along.z != 0.0);
        }
        wise_sea_release(&sea);
    }
}

/* The moments' sums themselves, for one Airy wave along the along axis: the rule's sums in
 * closed form, sum_i w_i cos(th + k s_i) for the two-point rule being cos(th) cos(k s), s the
 * node, and sum_i w_i s_i cos(...) = -s sin(th) sin(k s). */
static void test_patch_of_one_wave(void **unused)
{
    wise_sea_def d = wise_sea_def_default();
    wise_sea s;
    wise_sea_patch p = wise_sea_patch_default();
    wise_sea_moments m = wise_sea_moments_default();
    double a = 0.5, T = 4.0, w = 2.0 * TEST_PI / T, k = w * w / WISE_G0, t = 3.7, th, g;
    (void)unused;
    d.kind = WISE_SEA_AIRY;
    d.height = 2.0 * a;
    d.period = T;
    assert_ok(wise_sea_create(&d, &s));
    p.x = 2.0;
    p.ax = 1.0;
    p.by = 1.0;
    p.length = 6.0;
    p.width = 3.0;
    p.along = 2;
    p.across = 2;
    assert_ok(wise_sea_eval_patch(&s, t, &p, &m));
    th = k * p.x - w * t;
    g = p.length / (2.0 * sqrt(3.0));
    /* within the table sines' 1.3e-12 a factor (sea.c), the bound kept from its 3.8e-12 */
    assert_close(m.elevation, a * cos(th) * cos(k * g), 1e-11 * a);
    assert_close(m.elevation_along, -a * g * sin(th) * sin(k * g), 1e-11 * a * g);
    assert_close(m.elevation_across, 0.0, 1e-15); /* crests across the patch */
    assert_close(m.velocity.x, a * w * cos(th) * cos(k * g), 1e-11 * a * w);
    assert_close(m.velocity.z, -a * w * sin(th) * cos(k * g), 1e-11 * a * w); /* up is -z */
    assert_close(m.acceleration.z, a * w * w * cos(th) * cos(k * g), 1e-11 * a * w * w);
    wise_sea_release(&s);
}

/* The WiSE-8's condition from the patches (its sea's eval_patch) equals the one from the twelve
 * points (the same sea without it): the local water plane, its velocity and the acceleration
 * the hull meets, the wing's mean surface and H, at states all over, to 60 deg of pitch and
 * roll, to 1e4 s and 1 km. */
static void test_condition_from_patches(void **unused)
{
    wise_craft *a, *b;
    wise_state *s;
    wise_sea_def d = wise_sea_def_default();
    wise_sea fast, slow;
    uint64_t seed = 5;
    double worst_eta = 0.0, worst_n = 0.0, worst_v = 0.0, worst_acc = 0.0;
    int i;
    (void)unused;
    d.kind = WISE_SEA_JONSWAP;
    d.height = 1.5;
    d.period = 5.5;
    d.spreading = 10.0;
    assert_ok(wise_wise8_create(NULL, &a));
    assert_ok(wise_wise8_create(NULL, &b));
    assert_ok(wise_sea_create(&d, &fast));
    slow = fast;
    slow.eval_patch = NULL;
    slow.release = NULL; /* a owns the waves */
    assert_ok(wise_craft_set_sea(a, &fast));
    assert_ok(wise_craft_set_sea(b, &slow));
    assert_ok(wise_state_create(a, &s));
    for (i = 0; i < 2000; i++) {
        wise_condition ca = wise_condition_default(), cb = wise_condition_default();
        wise_euler e;
        wise_quat q;
        e.psi = 2.0 * TEST_PI * rnd(&seed);
        e.theta = (rnd(&seed) - 0.5) * 120.0 * TEST_DEG;
        e.phi = (rnd(&seed) - 0.5) * 120.0 * TEST_DEG;
        assert_ok(wise_quat_from_euler(e, &q));
        assert_ok(wise_state_set_quat(s, q));
        assert_ok(wise_state_set_pos_ned(s, tv3((2.0 * rnd(&seed) - 1.0) * 1e3, (2.0 * rnd(&seed) - 1.0) * 1e3,
                                                -3.0 * rnd(&seed))));
        assert_ok(wise_state_set_vel_body(s, tv3(40.0 * rnd(&seed), 2.0 * rnd(&seed) - 1.0, rnd(&seed) - 0.5)));
        assert_ok(wise_state_set_time(s, 1e4 * rnd(&seed)));
        assert_ok(wise_craft_condition(a, s, &ca));
        assert_ok(wise_craft_condition(b, s, &cb));
        worst_eta = fmax(worst_eta, fmax(fabs(ca.water.elevation - cb.water.elevation),
                                         fmax(fabs(ca.wing_elevation - cb.wing_elevation), fabs(ca.height - cb.height))));
        worst_n = fmax(worst_n, vmax(ca.water.normal, cb.water.normal));
        worst_v = fmax(worst_v, vmax(ca.water.velocity, cb.water.velocity));
        worst_acc = fmax(worst_acc, vmax(ca.water.acceleration, cb.water.acceleration));
    }
    print_message("condition from the patches against the points: elevations and H %.1e m, normal %.1e, "
                  "velocity %.1e m/s, acceleration met %.1e m/s2\n", worst_eta, worst_n, worst_v, worst_acc);
    assert_true(worst_eta <= 1e-9 && worst_n <= 1e-9 && worst_v <= 1e-9 && worst_acc <= 1e-8);
    wise_state_destroy(s);
    wise_craft_destroy(b);
    wise_craft_destroy(a);
}

/* A take-off run 6 s into a sea gives the same flight through the patches as through the points:
 * its state within 1e-9 (m, m/s, rad). */
static void test_flight_from_patches(void **unused)
{
    wise_craft *c[2];
    wise_state *s[2];
    wise_sea_def d = wise_sea_def_default();
    wise_sea fast, slow;
    double y[2][WISE_STATE_DIM];
    int k, i;
    (void)unused;
    d.kind = WISE_SEA_JONSWAP;
    d.height = 0.5;
    d.period = 3.5;
    d.direction = TEST_PI;
    assert_ok(wise_sea_create(&d, &fast));
    slow = fast;
    slow.eval_patch = NULL;
    slow.release = NULL;
    for (k = 0; k < 2; k++) {
        wise_trim_request q = wise_trim_request_default();
        wise_trim_result r = wise_trim_result_default();
        wise_controls u = {0, 0, 0, 1};
        assert_ok(wise_wise8_create(NULL, &c[k]));
        assert_ok(wise_craft_set_sea(c[k], k ? &slow : &fast));
        assert_ok(wise_state_create(c[k], &s[k]));
        q.kind = WISE_TRIM_REST;
        assert_ok(wise_trim(c[k], &q, &r, s[k]));
        assert_ok(wise_state_set_controls(s[k], u));
        for (i = 0; i < 480; i++) assert_ok(wise_step(c[k], s[k], 0.0125));
        assert_ok(wise_state_get_vector(s[k], y[k]));
    }
    for (i = 0; i < WISE_STATE_DIM; i++) assert_close(y[0][i], y[1][i], 1e-9);
    assert_true(y[0][0] > 20.0); /* it did run: 20 m down the course */
    for (k = 0; k < 2; k++) {
        wise_state_destroy(s[k]);
        wise_craft_destroy(c[k]);
    }
}

/* ---- what the core asks: a recording sea ------------------------------------------------- */

typedef struct record {
    int points, calls;      /* eval's points, eval_patch's calls */
    wise_sea_patch last[2]; /* the last call's patches */
} record;

static wise_status rec_eval(void *ctx, double t, double x, double y, wise_water *out)
{
    (void)t;
    (void)x;
    (void)y;
    ((record *)ctx)->points++;
    memset(out, 0, sizeof *out);
    out->normal.z = -1.0;
    return WISE_OK;
}

static wise_status rec_patch(void *ctx, double t, int n, const wise_sea_patch *p, wise_sea_moments *out)
{
    record *r = (record *)ctx;
    int i;
    (void)t;
    r->calls++;
    assert_int_equal(n, 2);
    for (i = 0; i < n; i++) {
        r->last[i] = p[i];
        assert_int_equal(out[i].size, sizeof out[i]);
        out[i].elevation = 0.25; /* a level surface 0.25 m up */
    }
    return WISE_OK;
}

/* The core asks the patches once per condition, the wing's 2 by 2 for its mean elevation and the
 * hull's 4 by 2 in full, centred under each and turned with the craft; a hull without a patch
 * (no length or beam) has its points sampled instead, through eval. A patch table's answer is
 * what the condition holds. */
static void test_core_asks_patches(void **unused)
{
    record r;
    wise_sea sea = wise_sea_calm();
    wise_craft_def d = wise_craft_def_default();
    wise_craft *c;
    wise_state *s;
    wise_condition cond = wise_condition_default();
    wise_euler e = {0.0, 0.0, 30.0 * TEST_DEG};
    wise_quat q;
    (void)unused;
    memset(&r, 0, sizeof r);
    sea.ctx = &r;
    sea.eval = rec_eval;
    sea.eval_patch = rec_patch;
    sea.crest = 1.0;
    d.wing_x = -2.0;
    d.chord = 6.0;
    d.span = 11.0;
    d.hull_x = 0.5;
    d.hull_length = 8.0;
    d.hull_beam = 2.0;
    assert_ok(wise_craft_create(&d, &c));
    assert_ok(wise_craft_set_sea(c, &sea));
    assert_ok(wise_state_create(c, &s));
    assert_ok(wise_quat_from_euler(e, &q));
    assert_ok(wise_state_set_quat(s, q));
    assert_ok(wise_state_set_pos_ned(s, tv3(10.0, 20.0, -1.0)));
    assert_ok(wise_craft_condition(c, s, &cond));
    assert_int_equal(r.calls, 1);
    assert_int_equal(r.points, 0);
    assert_true(r.last[0].elevation_only && !r.last[1].elevation_only);
    assert_int_equal(r.last[0].along, 2);
    assert_int_equal(r.last[1].along, 4);
    assert_int_equal(r.last[1].across, 2);
    assert_close(r.last[0].x, 10.0 - 2.0 * cos(e.psi), 1e-12);
    assert_close(r.last[1].y, 20.0 + 0.5 * sin(e.psi), 1e-12);
    assert_close(r.last[1].bx, -sin(e.psi), 1e-15);
    assert_close(r.last[1].length, 8.0, 0.0);
    assert_close(r.last[0].width, 11.0, 0.0);
    assert_close(cond.wing_elevation, 0.25, 0.0);
    assert_close(cond.water.elevation, 0.25, 1e-15);
    assert_close(cond.water.normal.z, -1.0, 0.0);
    wise_state_destroy(s);
    wise_craft_destroy(c);
    /* no hull patch: the points */
    d.hull_beam = 0.0;
    memset(&r, 0, sizeof r);
    assert_ok(wise_craft_create(&d, &c));
    assert_ok(wise_craft_set_sea(c, &sea));
    assert_ok(wise_state_create(c, &s));
    assert_ok(wise_craft_condition(c, s, &cond));
    assert_int_equal(r.calls, 0);
    assert_int_equal(r.points, 5); /* the wing's 4 and the hull's centre */
    wise_state_destroy(s);
    wise_craft_destroy(c);
}

/* A table from before eval_patch (its size ends at crest; canaries past it) is taken without
 * its missing entry: the craft samples its points, and wise_sea_eval_patch sums them. */
static void test_older_table(void **unused)
{
    record r;
    union { wise_sea s; unsigned char b[sizeof(wise_sea)]; } old;
    wise_craft_def d = wise_craft_def_default();
    wise_craft *c;
    wise_state *s;
    wise_condition cond = wise_condition_default();
    wise_sea_patch p = wise_sea_patch_default();
    wise_sea_moments m = wise_sea_moments_default();
    const size_t first = offsetof(wise_sea, eval_patch);
    (void)unused;
    memset(&r, 0, sizeof r);
    memset(old.b, 0xA5, sizeof old.b); /* canaries: a pointer read from them would crash */
    old.s = wise_sea_calm();
    memset(old.b + first, 0xA5, sizeof old.b - first);
    old.s.size = first;
    old.s.ctx = &r;
    old.s.eval = rec_eval;
    old.s.crest = 1.0;
    d.hull_length = 8.0;
    d.hull_beam = 2.0;
    assert_ok(wise_craft_create(&d, &c));
    assert_ok(wise_craft_set_sea(c, &old.s));
    assert_ok(wise_state_create(c, &s));
    assert_ok(wise_craft_condition(c, s, &cond));
    assert_int_equal(r.points, 12);
    p.length = p.width = 1.0;
    p.ax = p.by = 1.0;
    r.points = 0;
    assert_ok(wise_sea_eval_patch(&old.s, 0.0, &p, &m));
    assert_int_equal(r.points, 4);
    wise_state_destroy(s);
    wise_craft_destroy(c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_patch_equals_points),
        cmocka_unit_test(test_patch_of_one_wave),
        cmocka_unit_test(test_pair_equals_single),
        cmocka_unit_test(test_condition_from_patches),
        cmocka_unit_test(test_flight_from_patches),
        cmocka_unit_test(test_core_asks_patches),
        cmocka_unit_test(test_older_table),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
