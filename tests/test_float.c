/* The WiSE-8 at rest on the water: its floating equilibrium, and a drop that settles back to it. */
#include "testutil.h"

static wise_craft *wise8(void)
{
    wise_craft *c = NULL;
    assert_ok(wise_wise8_create(NULL, &c));
    return c;
}

/* The library finds the float equilibrium of the hull at 3200 kg: H = 0 +- 0.02 m (H is defined
 * from the floating height the craft stores) and theta = 0 +- 0.5 deg. */
static void test_float_equilibrium(void **state)
{
    wise_hull *h = NULL;
    wise_craft *c = wise8();
    wise_craft_def d = wise_craft_def_default();
    double alt, th;
    (void)state;
    assert_ok(wise_craft_get_def(c, &d));
    assert_ok(wise_wise8_hull(&h));
    assert_ok(wise_hull_float(h, 3200, 1000, &alt, &th));
    print_message("floating at 3200 kg: CG %.4f m above the water, theta %.3f deg\n", alt, th / TEST_DEG);
    assert_close(alt - d.float_height, 0.0, 0.02);
    assert_close(th, 0.0, 0.5 * TEST_DEG);
    /* heavier sits deeper */
    assert_ok(wise_hull_float(h, 3600, 1000, &alt, &th));
    assert_true(alt < d.float_height - 0.01);
    assert_status(wise_hull_float(h, 1e6, 1000, &alt, &th), WISE_E_RANGE);
    assert_status(wise_hull_float(h, -1, 1000, &alt, &th), WISE_E_RANGE);
    wise_hull_destroy(h);
    wise_craft_destroy(c);
}

/* Released 0.3 m above its floating height, level and still, engine at idle: the craft falls in,
 * bounces and settles back to the float equilibrium within 40 s. */
static void test_drop_settles(void **state)
{
    wise_craft *c = wise8();
    wise_craft_def d = wise_craft_def_default();
    wise_state *s;
    wise_condition cd = wise_condition_default();
    wise_vec3 v;
    double hmin = 1.0;
    int i;
    (void)state;
    assert_ok(wise_craft_get_def(c, &d));
    s = make_state(c);
    assert_ok(wise_state_set_pos_ned(s, tv3(0, 0, -(d.float_height + 0.3))));
    for (i = 0; i < 20000; i++) {
        assert_ok(wise_step(c, s, 0.002));
        assert_ok(wise_craft_condition(c, s, &cd));
        hmin = fmin(hmin, cd.height);
    }
    assert_ok(wise_state_get_vel_body(s, &v));
    print_message("drop from H = 0.3 m: lowest H %.3f m; after 40 s H %.4f m, theta %.3f deg, w %.2g m/s\n",
                  hmin, cd.height, cd.euler.theta / TEST_DEG, v.z);
    assert_true(hmin < -0.05);          /* it did plunge below the equilibrium */
    assert_close(cd.height, 0.0, 0.02);
    assert_close(cd.euler.theta, 0.0, 0.5 * TEST_DEG);
    assert_close(cd.euler.phi, 0.0, 0.1 * TEST_DEG);
    assert_true(fabs(v.z) < 1e-3);
    wise_state_destroy(s);
    wise_craft_destroy(c);
}

/* Disturbed in heave, pitch and roll at rest, each motion decays. */
static void test_rest_disturbance_decays(void **state)
{
    wise_craft *c = wise8();
    wise_craft_def d = wise_craft_def_default();
    wise_state *s;
    wise_condition cd = wise_condition_default();
    int i;
    (void)state;
    assert_ok(wise_craft_get_def(c, &d));
    s = make_state(c);
    assert_ok(wise_state_set_pos_ned(s, tv3(0, 0, -d.float_height)));
    assert_ok(wise_state_set_rates_body(s, tv3(0.2, 0.1, 0)));
    assert_ok(wise_state_set_vel_body(s, tv3(0, 0, 0.5)));
    for (i = 0; i < 15000; i++) assert_ok(wise_step(c, s, 0.002));
    assert_ok(wise_craft_condition(c, s, &cd));
    assert_close(cd.height, 0.0, 0.02);
    assert_close(cd.euler.theta, 0.0, 0.5 * TEST_DEG);
    assert_close(cd.euler.phi, 0.0, 0.5 * TEST_DEG);
    assert_close(cd.rates_body.x, 0.0, 1e-3);
    assert_close(cd.rates_body.y, 0.0, 1e-3);
    wise_state_destroy(s);
    wise_craft_destroy(c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_float_equilibrium),
        cmocka_unit_test(test_drop_settles),
        cmocka_unit_test(test_rest_disturbance_decays),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
