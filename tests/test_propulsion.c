/* The WiSE-8 propeller alone: Tables 2.3 to 2.5, eqs. 2-41 and 2-42. */
#include "testutil.h"

#define HP 745.699872
#define KT (1852.0 / 3600.0)

/* Table 2.4 (ESDU 83001, 2500 rpm) and Table 2.5 (velocity-proportional), thesis Ch. 2. */
static const double speeds[7] = {0.00, 10.29, 20.58, 30.86, 41.15, 51.44, 61.73};
static const double powers_hp[4] = {180, 195, 225, 300};
static const double esdu[7][4] = {{5204, 5378, 6005, 8073}, {4580, 4733, 5224, 6943},
                                  {3955, 4087, 4504, 5894}, {3383, 3496, 3843, 4844},
                                  {2810, 2904, 3183, 4037}, {2290, 2366, 2582, 3229},
                                  {1874, 1936, 2102, 2584}};
static const double vp[7][4] = {{5214, 5648, 6517, 8690}, {5214, 5648, 6517, 8690},
                                {5214, 5648, 6517, 8690}, {3476, 3766, 4345, 5793},
                                {2607, 2824, 3259, 4345}, {2086, 2259, 2607, 3476},
                                {1738, 1883, 2172, 2897}};

static wise_wrench thrust_at(const wise_model *m, double V, double power, double *fuel)
{
    wise_condition c = wise_condition_default();
    wise_wrench w;
    assert_ok(wise_condition_set_air(&c, V, 0, 0));
    c.controls.power = power;
    assert_ok(wise_model_eval(m, &c, &w, fuel));
    return w;
}

static void test_esdu_table_2_4(void **state)
{
    wise_model m;
    int i, j;
    (void)state;
    assert_ok(wise_wise8_propulsion(WISE_THRUST_TABLE, &m));
    for (i = 0; i < 7; i++)
        for (j = 0; j < 4; j++) {
            wise_wrench w = thrust_at(&m, speeds[i], powers_hp[j] / 300.0, NULL);
            assert_close(w.force.x, esdu[i][j], 1.0);
            /* eq. 2-42 with the thrust line lT = 1.5 m above the CG */
            assert_close(w.moment.y, -1.5 * w.force.x, 1e-9);
            assert_close(w.force.z, 0.0, 0.0);
        }
    /* between nodes: V 15 m/s, 210 HP (power 0.7), bilinear by hand */
    {
        double fv = (15 - 10.29) / (20.58 - 10.29), fp = (210 - 195.0) / (225 - 195.0);
        double lo = esdu[1][1] + fp * (esdu[1][2] - esdu[1][1]);
        double hi = esdu[2][1] + fp * (esdu[2][2] - esdu[2][1]);
        assert_close(thrust_at(&m, 15, 0.7, NULL).force.x, lo + fv * (hi - lo), 1e-6);
    }
    /* below the table's 180 HP: proportional to power, zero at idle */
    assert_close(thrust_at(&m, 30.86, 0.3, NULL).force.x, 0.5 * 3383, 1e-6);
    assert_close(thrust_at(&m, 0, 0.0, NULL).force.x, 0.0, 0.0);
    assert_close(thrust_at(&m, 25, 0.0, NULL).moment.y, 0.0, 0.0);
    wise_model_release(&m);
}

/* Eq. 2-41 with the WiSE-8's eta_p 0.8, Vs 20.58 m/s, Pav_max 300 HP. The thesis' Table 2.5 is
 * 0.08 % below this everywhere (7 N at most): it was evidently computed with 745.07 W per HP and
 * speeds in whole knots. The formula with those reproduces every entry within 1 N; the library
 * keeps the mechanical horsepower, 745.70 W, and the table's rounded speeds, and so lies within
 * 0.15 % of the table (the largest gap is printed). */
static void test_velocity_proportional_table_2_5(void **state)
{
    wise_model m, thesis;
    wise_propeller_def d = wise_propeller_def_default();
    int i, j;
    double worst = 0.0;
    (void)state;
    assert_ok(wise_wise8_propulsion(WISE_THRUST_VELOCITY_PROPORTIONAL, &m));
    d.power_max = 300 * 745.07;
    d.v_static = 40 * KT;
    d.eta_p = 0.8;
    d.thrust_arm = 1.5;
    assert_ok(wise_model_propeller(&d, &thesis));
    for (i = 0; i < 7; i++)
        for (j = 0; j < 4; j++) {
            double p = powers_hp[j] / 300.0;
            double V = speeds[i], Vk = 20.0 * i * KT;
            double exact = 0.8 * powers_hp[j] * HP / (V > 20.58 ? V : 20.58);
            assert_close(thrust_at(&m, V, p, NULL).force.x, exact, 1e-9);
            worst = fmax(worst, fabs(thrust_at(&m, V, p, NULL).force.x / vp[i][j] - 1.0));
            assert_close(thrust_at(&m, V, p, NULL).force.x, vp[i][j], 1.5e-3 * vp[i][j]);
            assert_close(thrust_at(&thesis, Vk, p, NULL).force.x, vp[i][j], 1.0);
        }
    print_message("velocity-proportional thrust vs Table 2.5: at most %.3f %% off\n", 100 * worst);
    wise_model_release(&m);
    wise_model_release(&thesis);
}

/* Table 2.3: fuel flow at the four power settings; proportional to power below 60 %. */
static void test_fuel_flow(void **state)
{
    wise_model m;
    const double setting[4] = {1.0, 0.75, 0.65, 0.60}, flow[4] = {0.0284, 0.0185, 0.0143, 0.0126};
    double f;
    int i;
    (void)state;
    assert_ok(wise_wise8_propulsion(WISE_THRUST_TABLE, &m));
    for (i = 0; i < 4; i++) {
        thrust_at(&m, 20, setting[i], &f);
        assert_close(f, flow[i], 1e-12);
    }
    thrust_at(&m, 20, 0.3, &f);
    assert_close(f, 0.0063, 1e-12);
    thrust_at(&m, 20, 0.0, &f);
    assert_close(f, 0.0, 0.0);
    wise_model_release(&m);
}

static void test_bad_power_and_definitions(void **state)
{
    wise_model m;
    wise_condition c = wise_condition_default();
    wise_wrench w;
    wise_propeller_def d = wise_propeller_def_default();
    (void)state;
    assert_ok(wise_wise8_propulsion(WISE_THRUST_TABLE, &m));
    c.controls.power = 1.2;
    assert_status(wise_model_eval(&m, &c, &w, NULL), WISE_E_RANGE);
    c.controls.power = NAN;
    assert_status(wise_model_eval(&m, &c, &w, NULL), WISE_E_NONFINITE);
    c.controls.power = 0.5;
    c.airspeed = NAN;
    assert_status(wise_model_eval(&m, &c, &w, NULL), WISE_E_NONFINITE);
    wise_model_release(&m);
    d.law = WISE_THRUST_TABLE; /* no table */
    assert_status(wise_model_propeller(&d, &m), WISE_E_ARGUMENT);
    d = wise_propeller_def_default();
    d.eta_p = 1.5;
    assert_status(wise_model_propeller(&d, &m), WISE_E_RANGE);
    d = wise_propeller_def_default();
    d.power_max = INFINITY;
    assert_status(wise_model_propeller(&d, &m), WISE_E_NONFINITE);
    assert_status(wise_wise8_propulsion(9, &m), WISE_E_ARGUMENT);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_esdu_table_2_4),
        cmocka_unit_test(test_velocity_proportional_table_2_5),
        cmocka_unit_test(test_fuel_flow),
        cmocka_unit_test(test_bad_power_and_definitions),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
