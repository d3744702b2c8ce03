/* Trim of the WiSE-8 against the thesis (Table 4.2), across a grid, in a turn and at rest; the
 * cruise held from the trim; the modes that explain what follows. */
#include "testutil.h"

static wise_craft *wise8(void)
{
    wise_craft *c = NULL;
    assert_ok(wise_wise8_create(NULL, &c));
    return c;
}

/* Table 4.2: V 40 m/s, H 1.7 m: alpha = theta = -1.41 deg, elevator +0.7 deg, power about 30 %
 * (40 % in the table). Tolerances: alpha 0.05 deg, elevator 0.15 deg, power 0.25 to 0.40. */
static void test_cruise_trim_matches_table_4_2(void **state)
{
    wise_craft *c = wise8();
    wise_trim_request r = wise_trim_request_default();
    wise_trim_result o = wise_trim_result_default();
    (void)state;
    assert_ok(wise_trim(c, &r, &o, NULL));
    print_message("cruise trim: alpha %.3f deg, elevator %.3f deg, power %.3f, thrust %.0f N, residual %.1e, %d iterations\n",
                  o.alpha / TEST_DEG, o.controls.elevator / TEST_DEG, o.controls.power, o.thrust, o.residual, o.iterations);
    assert_close(o.alpha / TEST_DEG, -1.41, 0.05);
    assert_close(o.theta, o.alpha, 1e-12);
    assert_close(o.controls.elevator / TEST_DEG, 0.7, 0.15);
    assert_true(o.controls.power >= 0.25 && o.controls.power <= 0.40);
    assert_close(o.height, 1.7, 1e-12);
    assert_true(o.residual < 1e-6);
    wise_craft_destroy(c);
}

/* Started from the trim, the craft holds V within 0.1 m/s and H within 0.02 m over 30 s. The
 * trimmed cruise is symmetric to the last bit (no lateral round-off arises at all), so a yaw
 * rate of 1e-6 rad/s stands in for it: the lateral-directional divergence (Cn_beta < 0) grows
 * from there, and the modes say how fast. */
static void test_cruise_holds_and_lateral_divergence_is_explained(void **state)
{
    wise_craft *c = wise8();
    wise_state *s = make_state(c);
    wise_trim_request r = wise_trim_request_default();
    wise_trim_result o = wise_trim_result_default();
    wise_condition cd = wise_condition_default();
    wise_mode m[WISE_MAX_MODES];
    size_t n, k;
    double dv = 0, dh = 0, lateral_at = -1, divergence = 0;
    int i;
    (void)state;
    assert_ok(wise_trim(c, &r, &o, s));
    assert_ok(wise_state_set_rates_body(s, tv3(0, 0, 1e-6)));
    for (i = 1; i <= 60000; i++) {
        assert_ok(wise_step(c, s, 1e-3));
        assert_ok(wise_craft_condition(c, s, &cd));
        if (i <= 30000) {
            dv = fmax(dv, fabs(cd.airspeed - 40.0));
            dh = fmax(dh, fabs(cd.height - 1.7));
        }
        if (lateral_at < 0 && fabs(cd.euler.phi) > 1 * TEST_DEG) lateral_at = i * 1e-3;
    }
    assert_ok(wise_trim(c, &r, &o, s));
    assert_ok(wise_modes(c, s, m, &n));
    for (k = 0; k < n; k++)
        if (m[k].kind == WISE_MODE_DUTCH_ROLL || m[k].kind == WISE_MODE_LATERAL || m[k].kind == WISE_MODE_SPIRAL)
            divergence = fmax(divergence, m[k].re);
    print_message("cruise from trim: over 30 s |dV| <= %.2g m/s, |dH| <= %.2g m; bank passes 1 deg at %.1f s; "
                  "the fastest lateral root grows at %.3f /s (doubling in %.2f s)\n",
                  dv, dh, lateral_at, divergence, log(2.0) / divergence);
    assert_true(dv < 0.1);
    assert_true(dh < 0.02);
    assert_true(divergence > 0.0); /* Cn_beta < 0: unstable, as the thesis' data has it */
    /* from 1e-6 rad/s to 1 deg of bank: some 14 doublings of 2.7 s */
    assert_true(lateral_at > 25.0 && lateral_at < 60.0);
    wise_state_destroy(s);
    wise_craft_destroy(c);
}

/* The modes at the cruise trim: a well damped short period, a slower height/pitch oscillation,
 * a fast roll subsidence, an unstable lateral oscillation (the thesis' Cn_beta < 0). */
static void test_cruise_modes(void **state)
{
    wise_craft *c = wise8();
    wise_state *s = make_state(c);
    wise_trim_request r = wise_trim_request_default();
    wise_trim_result o = wise_trim_result_default();
    wise_mode m[WISE_MAX_MODES];
    size_t n, k;
    int sp = 0, ph = 0, roll = 0, dutch = 0;
    (void)state;
    assert_ok(wise_trim(c, &r, &o, s));
    assert_ok(wise_modes(c, s, m, &n));
    assert_int_equal(n, 6); /* 5 longitudinal and 4 lateral roots, a pair listed once */
    for (k = 0; k < n; k++) {
        print_message("  %-26s %8.4f %+8.4fi  zeta %6.3f  period %6.2f s  half %6.2f s  double %6.2f s\n",
                      wise_mode_name(m[k].kind), m[k].re, m[k].im, m[k].zeta, m[k].period, m[k].time_to_half,
                      m[k].time_to_double);
        if (m[k].kind == WISE_MODE_SHORT_PERIOD) { sp = 1; assert_true(m[k].zeta > 0.5); }
        if (m[k].kind == WISE_MODE_PHUGOID) { ph = 1; assert_true(m[k].re < 0); assert_true(m[k].period > 3); }
        if (m[k].kind == WISE_MODE_ROLL) { roll = 1; assert_true(m[k].re < -1); }
        if (m[k].kind == WISE_MODE_DUTCH_ROLL) { dutch = 1; assert_true(m[k].re > 0); }
    }
    assert_true(sp && ph && roll && dutch);
    wise_state_destroy(s);
    wise_craft_destroy(c);
}

/* V 25 to 60 m/s, H 0.5 to 3 m: every point where the craft can fly trims to a residual below
 * 1e-6 m/s^2 within the limits; at 20 m/s above 1 m the craft is too slow and the status says so;
 * at 55 and 60 m/s in deep ground effect full power is not enough and the status says that. */
static void test_trim_grid(void **state)
{
    wise_craft *c = wise8();
    wise_craft_def d = wise_craft_def_default();
    wise_trim_request r = wise_trim_request_default();
    int vi, hi, ok = 0;
    (void)state;
    assert_ok(wise_craft_get_def(c, &d));
    for (vi = 20; vi <= 60; vi += 5)
        for (hi = 1; hi <= 6; hi++) {
            wise_trim_result o = wise_trim_result_default();
            wise_status st;
            r.airspeed = vi;
            r.height = 0.5 * hi;
            st = wise_trim(c, &r, &o, NULL);
            if (vi == 20 && hi >= 4) { assert_status(st, WISE_E_NOSOLUTION); continue; }
            if (vi == 20 && hi >= 2) { assert_true(st == WISE_E_SATURATED || st == WISE_E_NOSOLUTION); continue; }
            if (vi >= 55 && hi == 1) { assert_status(st, WISE_E_SATURATED); continue; }
            if (st != WISE_OK) fail_msg("V %d H %.1f: %s", vi, 0.5 * hi, wise_status_name(st));
            assert_true(o.residual < 1e-6);
            assert_true(o.controls.power >= 0 && o.controls.power <= 1);
            assert_true(o.controls.elevator >= d.limits.elevator_min && o.controls.elevator <= d.limits.elevator_max);
            ok++;
        }
    assert_int_equal(ok, 9 * 6 - 5 - 2);
    wise_craft_destroy(c);
}

/* A 600 m turn at 40 m/s and 2 m: the bank of a coordinated turn is atan(V omega / g) to within
 * the small sideslip and pitch the trim finds. */
static void test_turn_trim(void **state)
{
    wise_craft *c = wise8();
    wise_trim_request r = wise_trim_request_default();
    wise_trim_result o = wise_trim_result_default(), ob = wise_trim_result_default();
    (void)state;
    r.kind = WISE_TRIM_TURN;
    r.height = 2.0;
    r.turn_rate = 40.0 / 600.0;
    assert_ok(wise_trim(c, &r, &o, NULL));
    print_message("600 m turn: bank %.2f deg, alpha %.2f, sideslip %.2f, aileron %.2f, rudder %.2f deg, power %.3f\n",
                  o.phi / TEST_DEG, o.alpha / TEST_DEG, o.beta / TEST_DEG, o.controls.aileron / TEST_DEG,
                  o.controls.rudder / TEST_DEG, o.controls.power);
    assert_close(o.phi, atan(40.0 * 40.0 / (600.0 * WISE_G0)), 0.5 * TEST_DEG);
    assert_true(o.residual < 1e-6);
    /* the same turn asked by its bank gives the same turn rate */
    r.turn_rate = 0.0;
    r.bank = o.phi;
    assert_ok(wise_trim(c, &r, &ob, NULL));
    assert_close(ob.turn_rate, 40.0 / 600.0, 1e-6);
    wise_craft_destroy(c);
}

static void test_rest_trim(void **state)
{
    wise_craft *c = wise8();
    wise_trim_request r = wise_trim_request_default();
    wise_trim_result o = wise_trim_result_default();
    (void)state;
    r.kind = WISE_TRIM_REST;
    assert_ok(wise_trim(c, &r, &o, NULL));
    assert_close(o.height, 0.0, 0.02);
    assert_close(o.theta, 0.0, 0.5 * TEST_DEG);
    r.mass = 3600;
    assert_ok(wise_trim(c, &r, &o, NULL));
    assert_true(o.height < -0.01); /* heavier floats deeper */
    wise_craft_destroy(c);
}

static void test_trim_refusals(void **state)
{
    wise_craft *c = wise8();
    wise_trim_request r = wise_trim_request_default();
    wise_trim_result o = wise_trim_result_default();
    (void)state;
    r.airspeed = INFINITY;
    assert_status(wise_trim(c, &r, &o, NULL), WISE_E_NONFINITE);
    r.airspeed = -3;
    assert_status(wise_trim(c, &r, &o, NULL), WISE_E_RANGE);
    r.airspeed = 12;
    assert_status(wise_trim(c, &r, &o, NULL), WISE_E_NOSOLUTION);
    assert_true(o.residual > 1e-3); /* the best residual is reported */
    r = wise_trim_request_default();
    r.kind = 9;
    assert_status(wise_trim(c, &r, &o, NULL), WISE_E_RANGE);
    r = wise_trim_request_default();
    r.size = 4;
    assert_status(wise_trim(c, &r, &o, NULL), WISE_E_SIZE);
    assert_status(wise_trim(NULL, &r, &o, NULL), WISE_E_NULL);
    wise_craft_destroy(c);
}

/* The request's default is the craft's own cruise ([craft] cruise_speed and cruise_height):
 * the WiSE-8's 40 m/s at H 1.7 m (the thesis' Table 4.2), the Petrel's 35 m/s at 0.6 m, the same
 * trim as asked for in numbers, to the bit; a speed or a height given keeps the other's default. */
static void test_trim_at_the_crafts_cruise(void **state)
{
    static const char *const names[] = {"wise8", "petrel"};
    static const double speed[] = {40, 35}, height[] = {1.7, 0.6};
    int i;
    (void)state;
    for (i = 0; i < 2; i++) {
        wise_craft *c = NULL;
        wise_craft_def d = wise_craft_def_default();
        wise_trim_request r = wise_trim_request_default();
        wise_trim_result a = wise_trim_result_default(), b = wise_trim_result_default();
        assert_ok(wise_craft_load(names[i], NULL, &c, NULL));
        assert_ok(wise_craft_get_def(c, &d));
        assert_close(d.cruise_speed, speed[i], 0);
        assert_close(d.cruise_height, height[i], 0);
        assert_true(isnan(r.airspeed) && isnan(r.height));
        assert_ok(wise_trim(c, &r, &a, NULL));
        assert_close(a.airspeed, speed[i], 0);
        assert_close(a.height, height[i], 1e-12);
        r.airspeed = speed[i];
        r.height = height[i];
        assert_ok(wise_trim(c, &r, &b, NULL));
        assert_memory_equal(&a, &b, sizeof a);
        r.height = NAN; /* the speed given, the height the cruise's */
        assert_ok(wise_trim(c, &r, &b, NULL));
        assert_memory_equal(&a, &b, sizeof a);
        r = wise_trim_request_default();
        r.kind = WISE_TRIM_REST; /* at rest neither applies */
        assert_ok(wise_trim(c, &r, &b, NULL));
        assert_close(b.airspeed, 0, 0);
        wise_craft_destroy(c);
    }
    {
        wise_craft *bare = NULL;
        wise_trim_request r = wise_trim_request_default();
        wise_trim_result o = wise_trim_result_default();
        assert_ok(wise_craft_create(NULL, &bare));
        assert_status(wise_trim(bare, &r, &o, NULL), WISE_E_ARGUMENT);
        wise_craft_destroy(bare);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_cruise_trim_matches_table_4_2),
        cmocka_unit_test(test_cruise_holds_and_lateral_divergence_is_explained),
        cmocka_unit_test(test_cruise_modes),
        cmocka_unit_test(test_trim_grid),
        cmocka_unit_test(test_turn_trim),
        cmocka_unit_test(test_rest_trim),
        cmocka_unit_test(test_trim_refusals),
        cmocka_unit_test(test_trim_at_the_crafts_cruise),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
