/* The WiSE-8 table aerodynamics alone, against hand computations from Tables D.1 to D.4 and
 * eqs. 2-8, 2-34, 2-35. */
#include "testutil.h"

#define S 64.0
#define CH 6.35
#define SPAN 11.3

static wise_model aero(int rates)
{
    wise_model m;
    assert_ok(wise_wise8_aero(rates, &m));
    return m;
}

static wise_condition cond_at(double V, double alpha_deg, double beta_deg, double H)
{
    wise_condition c = wise_condition_default();
    assert_ok(wise_condition_set_air(&c, V, alpha_deg * TEST_DEG, beta_deg * TEST_DEG));
    c.height = H;
    c.air.density = 1.225;
    return c;
}

static void expect_longitudinal(const wise_wrench *w, double V, double a_deg, double CL, double CD, double Cm)
{
    double qs = 0.5 * 1.225 * V * V * S, a = a_deg * TEST_DEG;
    assert_close(w->force.x, qs * (-CD * cos(a) + CL * sin(a)), 1e-9 * qs);
    assert_close(w->force.z, qs * (-CD * sin(a) - CL * cos(a)), 1e-9 * qs);
    assert_close(w->moment.y, qs * CH * Cm, 1e-9 * qs);
    assert_close(w->force.y, 0.0, 1e-12);
    assert_close(w->moment.x, 0.0, 1e-12);
    assert_close(w->moment.z, 0.0, 1e-12);
}

/* At a node of the tables: alpha 4 deg, H 1 m: CL 1.364, CD 0.061, Cm -0.1124. */
static void test_table_node(void **state)
{
    wise_model m = aero(WISE_RATES_PER_RAD_S);
    wise_condition c = cond_at(40, 4, 0, 1.0);
    wise_wrench w;
    (void)state;
    assert_ok(wise_model_eval(&m, &c, &w, NULL));
    expect_longitudinal(&w, 40, 4, 1.364, 0.061, -0.1124);
    wise_model_release(&m);
}

/* Between nodes, bilinear: alpha 5 deg, H 1.5 m. */
static void test_between_nodes(void **state)
{
    wise_model m = aero(WISE_RATES_PER_RAD_S);
    wise_condition c = cond_at(30, 5, 0, 1.5);
    wise_wrench w;
    double CL = 0.5 * (0.5 * (1.364 + 1.11) + 0.5 * (1.546 + 1.317));
    double CD = 0.5 * (0.5 * (0.061 + 0.069) + 0.5 * (0.084 + 0.096));
    double Cm = 0.5 * (0.5 * (-0.1124 - 0.0913) + 0.5 * (-0.1775 - 0.1521));
    (void)state;
    assert_ok(wise_model_eval(&m, &c, &w, NULL));
    expect_longitudinal(&w, 30, 5, CL, CD, Cm);
    wise_model_release(&m);
}

/* H is clamped to [0, 3] m (3 m is free air); alpha is extrapolated linearly. */
static void test_edges(void **state)
{
    wise_model m = aero(WISE_RATES_PER_RAD_S);
    wise_condition c;
    wise_wrench w;
    (void)state;
    c = cond_at(40, 8, 0, 5.0);
    assert_ok(wise_model_eval(&m, &c, &w, NULL));
    expect_longitudinal(&w, 40, 8, 1.353, 0.139, -0.206);
    c = cond_at(40, 0, 0, -0.3);
    assert_ok(wise_model_eval(&m, &c, &w, NULL));
    expect_longitudinal(&w, 40, 0, 1.3, 0.024, -0.043);
    c = cond_at(40, 18, 0, 3.0);
    assert_ok(wise_model_eval(&m, &c, &w, NULL));
    expect_longitudinal(&w, 40, 18, 1.89 + (1.89 - 1.787), 0.286 + (0.286 - 0.25), -0.4664 + (-0.4664 + 0.3832));
    c = cond_at(40, -4, 0, 2.0);
    assert_ok(wise_model_eval(&m, &c, &w, NULL));
    expect_longitudinal(&w, 40, -4, 0.364 - (0.619 - 0.364), 0.02 - (0.031 - 0.02), 0.0335 + (0.0335 + 0.0005));
    wise_model_release(&m);
}

/* Sideslip, rates and controls: eq. 2-8 at nonzero alpha and beta, then eqs. 2-34 and 2-35 with
 * the derivatives per rad/s and the control derivatives per degree. */
static void test_wind_to_body_rates_and_controls(void **state)
{
    wise_model m = aero(WISE_RATES_PER_RAD_S), mn = aero(WISE_RATES_NONDIMENSIONAL);
    wise_condition c = cond_at(35, 2, 3, 1.0);
    wise_wrench w, wn;
    const double p = 0.1, q = 0.05, r = -0.05, de = 2, da = 2, dr = -1; /* rad/s, deg */
    const double V = 35, a = 2 * TEST_DEG, b = 3 * TEST_DEG, qs = 0.5 * 1.225 * V * V * S;
    const double CL = 1.139, CD = 0.042, Cm0 = -0.0587;
    double CX, CY, CZ, Cl, Cm, Cn;
    (void)state;
    c.rates_body = tv3(p, q, r);
    c.controls.elevator = de * TEST_DEG;
    c.controls.aileron = da * TEST_DEG;
    c.controls.rudder = dr * TEST_DEG;
    assert_ok(wise_model_eval(&m, &c, &w, NULL));
    CX = -CD * cos(a) * cos(b) + CL * sin(a);
    CY = -CD * sin(b) - 0.2292 * b - 0.0069923 * p + 0.0026178 * dr;
    CZ = -CD * sin(a) * cos(b) - CL * cos(a) - 0.0034101 * de;
    Cl = -0.023 * b - 0.0404 * p + 0.017092 * r + 0.0011885 * da + 3.5836e-6 * dr;
    Cm = Cm0 - 0.42786 * q - 0.021141 * de;
    Cn = -0.022 * b - 0.0093231 * r - 0.00020942 * da - 0.00069808 * dr;
    assert_close(w.force.x, qs * CX, 1e-9 * qs);
    assert_close(w.force.y, qs * CY, 1e-9 * qs);
    assert_close(w.force.z, qs * CZ, 1e-9 * qs);
    assert_close(w.moment.x, qs * SPAN * Cl, 1e-9 * qs);
    assert_close(w.moment.y, qs * CH * Cm, 1e-9 * qs);
    assert_close(w.moment.z, qs * SPAN * Cn, 1e-9 * qs);
    /* the other reading scales each rate term by c/(2V) or b/(2V) */
    assert_ok(wise_model_eval(&mn, &c, &wn, NULL));
    assert_close(wn.moment.y, qs * CH * (Cm0 - 0.42786 * q * CH / (2 * V) - 0.021141 * de), 1e-9 * qs);
    assert_close(wn.moment.x, qs * SPAN * (Cl + (0.0404 * p - 0.017092 * r) * (1 - SPAN / (2 * V))), 1e-9 * qs);
    wise_model_release(&m);
    wise_model_release(&mn);
}

/* At and near zero airspeed the wrench is finite and vanishes, with rates present. */
static void test_zero_airspeed(void **state)
{
    wise_model m = aero(WISE_RATES_NONDIMENSIONAL);
    wise_condition c = cond_at(0, 0, 0, 0.0);
    wise_wrench w;
    double V;
    (void)state;
    c.rates_body = tv3(0.5, 0.5, 0.5);
    c.controls.elevator = -0.2;
    assert_ok(wise_model_eval(&m, &c, &w, NULL));
    assert_close(w.force.x, 0, 0);
    assert_close(w.moment.y, 0, 0);
    for (V = 1e-9; V < 1.0; V *= 10) {
        c = cond_at(V, 0, 0, 0.0);
        c.rates_body = tv3(0.5, 0.5, 0.5);
        assert_ok(wise_model_eval(&m, &c, &w, NULL));
        /* rate terms fall in proportion to V: 0.25 rho V c S Cmq q c is about 170 V N m */
        assert_true(fabs(w.moment.y) < 200 * V);
        assert_true(fabs(w.moment.x) < 200 * V);
    }
    wise_model_release(&m);
}

static void test_bad_conditions(void **state)
{
    wise_model m = aero(WISE_RATES_PER_RAD_S);
    wise_condition c = cond_at(40, 0, 0, 1.0);
    wise_wrench w;
    wise_aero_tables_def d = wise_aero_tables_def_default();
    (void)state;
    c.airspeed = NAN;
    assert_status(wise_model_eval(&m, &c, &w, NULL), WISE_E_NONFINITE);
    c = cond_at(40, 0, 0, NAN);
    assert_status(wise_model_eval(&m, &c, &w, NULL), WISE_E_NONFINITE);
    assert_status(wise_model_aero_tables(&d, &m), WISE_E_ARGUMENT); /* no tables */
    assert_status(wise_wise8_aero(7, &m), WISE_E_ARGUMENT);
    wise_model_release(&m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_table_node),
        cmocka_unit_test(test_between_nodes),
        cmocka_unit_test(test_edges),
        cmocka_unit_test(test_wind_to_body_rates_and_controls),
        cmocka_unit_test(test_zero_airspeed),
        cmocka_unit_test(test_bad_conditions),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
