/* The built-in WiSE-8: its definition, its compiled-in data, and the cruise force balance. */
#include "testutil.h"

static void test_definition_from_table_d5(void **state)
{
    wise_craft_def d = wise_craft_def_default();
    (void)state;
    assert_ok(wise_wise8_craft_def(&d));
    assert_close(d.mass, 3200, 0);
    assert_close(d.inertia.ixx, 9242, 0);
    assert_close(d.inertia.iyy, 31513, 0);
    assert_close(d.inertia.izz, 37088, 0);
    assert_close(d.inertia.jxy, -8, 0);
    assert_close(d.inertia.jxz, 2638, 0);
    assert_close(d.inertia.jyz, 3, 0);
    assert_close(d.inertia_rate.jxz, 0, 0);
    assert_close(d.wing_area, 64, 0);
    assert_close(d.chord, 6.35, 0);
    assert_close(d.span, 11.3, 0);
    assert_close(d.limits.elevator_max, 25 * TEST_DEG, 1e-15);
    d.size = 1;
    assert_status(wise_wise8_craft_def(&d), WISE_E_SIZE);
}

static void test_compiled_in_data(void **state)
{
    wise_table *t = NULL;
    double v;
    size_t nx, ny;
    wise_aero_derivatives dd;
    (void)state;
    assert_ok(wise_wise8_table("aero_cl", &t));
    assert_ok(wise_table_shape(t, &nx, &ny));
    assert_int_equal(nx, 10);
    assert_int_equal(ny, 4);
    assert_ok(wise_table_eval(t, 16 * TEST_DEG, 1.0, &v));
    assert_close(v, 1.986, 1e-12);
    wise_table_destroy(t);
    assert_ok(wise_wise8_table("power_fuel:Pav", &t));
    assert_ok(wise_table_eval(t, 0.75, 0, &v));
    assert_close(v, 225 * 745.699872, 1e-6);
    wise_table_destroy(t);
    assert_status(wise_wise8_table("no_such_table", &t), WISE_E_ARGUMENT);
    assert_null(t);
    assert_ok(wise_wise8_value("propulsion", "lT", &v));
    assert_close(v, 1.5, 0);
    assert_ok(wise_wise8_value("aero_derivatives", "Cmde", &v));
    assert_close(v, -0.021141 * 180 / TEST_PI, 1e-15); /* per degree in the file, per rad here */
    assert_status(wise_wise8_value("propulsion", "nothing", &v), WISE_E_ARGUMENT);
    assert_status(wise_wise8_value(NULL, "lT", &v), WISE_E_NULL);
    assert_ok(wise_wise8_derivatives(&dd));
    assert_close(dd.cnbeta, -0.022, 0);
    assert_close(dd.cmq, -0.42786, 0);
}

static void test_factory_slots(void **state)
{
    wise_craft *c = NULL;
    wise_model m;
    wise_wise8_options o = wise_wise8_options_default();
    (void)state;
    assert_ok(wise_wise8_create(NULL, &c));
    assert_ok(wise_craft_get_model(c, WISE_SLOT_AERO, &m));
    assert_non_null(m.wrench);
    assert_ok(wise_craft_get_model(c, WISE_SLOT_PROP, &m));
    assert_non_null(m.fuel_flow);
    assert_ok(wise_craft_get_model(c, WISE_SLOT_GRAVITY, &m));
    assert_non_null(m.wrench);
    assert_close(wise_craft_mass(c), 3200, 0);
    wise_craft_destroy(c);
    o.thrust = 5;
    assert_status(wise_wise8_create(&o, &c), WISE_E_ARGUMENT);
    assert_null(c);
    o = wise_wise8_options_default();
    o.size = sizeof o + 8;
    assert_status(wise_wise8_create(&o, &c), WISE_E_SIZE);
}

/* The cruise of Table 4.2: V 40 m/s, H 1.7 m, alpha = theta = -1.41 deg, elevator +0.7 deg,
 * velocity-proportional thrust at 31.7 % power, thesis sea-level air. The total body force and
 * pitching moment are within 1 % of the weight (and 0.01 m g c) of zero. */
static void test_cruise_force_balance(void **state)
{
    wise_wise8_options o = wise_wise8_options_default();
    wise_craft *c = NULL;
    wise_state *s;
    wise_forces f = wise_forces_default();
    const double a = -1.41 * TEST_DEG, W = 3200 * WISE_G0;
    wise_controls u = {0.7 * TEST_DEG, 0, 0, 0.317};
    (void)state;
    o.thrust = WISE_THRUST_VELOCITY_PROPORTIONAL;
    o.sea_level_air = 1;
    wise_craft_def d = wise_craft_def_default();
    assert_ok(wise_wise8_create(&o, &c));
    assert_ok(wise_craft_get_def(c, &d));
    s = make_state(c);
    /* H = 1.7 m: the CG 1.7 m above its floating height */
    assert_ok(wise_state_set_pos_ned(s, tv3(0, 0, -(1.7 + d.float_height))));
    assert_ok(wise_state_set_vel_body(s, tv3(40 * cos(a), 0, 40 * sin(a))));
    assert_ok(wise_state_set_euler(s, (wise_euler){0, a, 0}));
    assert_ok(wise_state_set_controls(s, u));
    assert_ok(wise_craft_forces(c, s, &f));
    print_message("cruise residuals: Fx %.1f N, Fz %.1f N (W = %.0f N), My %.1f N m (m g c = %.0f N m)\n",
                  f.total.force.x, f.total.force.z, W, f.total.moment.y, W * 6.35);
    assert_true(fabs(f.total.force.x) < 0.01 * W);
    assert_true(fabs(f.total.force.z) < 0.01 * W);
    assert_true(fabs(f.total.moment.y) < 0.01 * W * 6.35);
    assert_close(f.slot[WISE_SLOT_HYDRO].force.z, 0, 0); /* clear of the water */
    assert_close(f.total.force.y, 0, 1e-9);
    assert_close(f.total.moment.x, 0, 1e-9);
    assert_close(f.total.moment.z, 0, 1e-9);
    wise_state_destroy(s);
    wise_craft_destroy(c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_definition_from_table_d5),
        cmocka_unit_test(test_compiled_in_data),
        cmocka_unit_test(test_factory_slots),
        cmocka_unit_test(test_cruise_force_balance),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
