/* The equations of motion against closed-form rigid-body solutions. */
#include "testutil.h"

static wise_status const_force(void *ctx, const wise_condition *c, wise_wrench *out)
{
    const wise_vec3 *f = (const wise_vec3 *)ctx;
    (void)c;
    out->force = *f;
    out->moment = tv3(0, 0, 0);
    return WISE_OK;
}

static void run(wise_craft *c, wise_state *s, double dt, int n)
{
    int i;
    for (i = 0; i < n; i++) assert_ok(wise_step(c, s, dt));
}

/* Free fall from rest: z = g t^2 / 2, w = g t; RK4 integrates the quadratic exactly. */
static void test_free_fall(void **state)
{
    wise_craft *c = make_craft(3200, 9242, 31513, 37088);
    wise_state *s = make_state(c);
    wise_model g = wise_model_gravity();
    wise_vec3 p, v;
    (void)state;
    assert_ok(wise_craft_set_model(c, WISE_SLOT_GRAVITY, &g));
    run(c, s, 0.01, 300);
    assert_ok(wise_state_get_pos_ned(s, &p));
    assert_ok(wise_state_get_vel_body(s, &v));
    assert_close(p.z, 0.5 * WISE_G0 * 9.0, 1e-10);
    assert_close(v.z, WISE_G0 * 3.0, 1e-11);
    assert_close(p.x, 0.0, 0.0);
    wise_state_destroy(s);
    wise_craft_destroy(c);
}

/* A constant body force on a pitched, rolled craft without rotation: the body acceleration is
 * F/m and the path in the local horizon frame is C_bh^T F t^2 / (2 m). */
static void test_constant_body_force(void **state)
{
    wise_craft *c = make_craft(500, 100, 200, 300);
    wise_state *s = make_state(c);
    wise_vec3 f = {1000, -250, 400}, p, v;
    wise_model m = wise_model_default();
    wise_euler e = {0.3, -0.2, 1.1};
    wise_mat3 dcm;
    double t = 4.0, k = 0.5 * t * t / 500;
    (void)state;
    m.ctx = &f;
    m.wrench = const_force;
    assert_ok(wise_craft_set_model(c, WISE_SLOT_AERO, &m));
    assert_ok(wise_state_set_euler(s, e));
    run(c, s, 0.02, 200);
    assert_ok(wise_state_get_vel_body(s, &v));
    assert_ok(wise_state_get_pos_ned(s, &p));
    assert_ok(wise_dcm_from_euler(e, &dcm));
    assert_close(v.x, 1000.0 / 500 * t, 1e-12);
    assert_close(v.y, -250.0 / 500 * t, 1e-12);
    assert_close(v.z, 400.0 / 500 * t, 1e-12);
    assert_close(p.x, k * (dcm.m[0][0] * f.x + dcm.m[1][0] * f.y + dcm.m[2][0] * f.z), 1e-11);
    assert_close(p.y, k * (dcm.m[0][1] * f.x + dcm.m[1][1] * f.y + dcm.m[2][1] * f.z), 1e-11);
    assert_close(p.z, k * (dcm.m[0][2] * f.x + dcm.m[1][2] * f.y + dcm.m[2][2] * f.z), 1e-11);
    wise_state_destroy(s);
    wise_craft_destroy(c);
}

static wise_status no_force(void *ctx, const wise_condition *c, wise_wrench *out)
{
    (void)ctx; (void)c;
    memset(out, 0, sizeof *out);
    return WISE_OK;
}

static wise_status burn(void *ctx, const wise_condition *c, double *out)
{
    (void)c;
    *out = *(const double *)ctx;
    return WISE_OK;
}

/* The mass-rate term of eq. 2-20 with no force: d(m u)/dt = 0, so u = u0 m0 / m(t), and the
 * mass falls linearly with the reported fuel flow. */
static void test_mass_rate_term(void **state)
{
    wise_craft *c = make_craft(1000, 10, 10, 10);
    wise_state *s = make_state(c);
    wise_model m = wise_model_default();
    double flow = 2.0, mass;
    wise_vec3 v;
    (void)state;
    m.ctx = &flow;
    m.wrench = no_force;
    m.fuel_flow = burn;
    assert_ok(wise_craft_set_model(c, WISE_SLOT_PROP, &m));
    assert_ok(wise_state_set_vel_body(s, tv3(10, 0, 0)));
    run(c, s, 0.01, 10000);
    assert_ok(wise_state_get_mass(s, &mass));
    assert_ok(wise_state_get_vel_body(s, &v));
    assert_close(mass, 1000 - 2.0 * 100, 1e-9);
    assert_close(v.x, 10.0 * 1000 / 800, 1e-10);
    wise_state_destroy(s);
    wise_craft_destroy(c);
}

/* Torque-free axisymmetric body (Ixx = Iyy = I1, Izz = I3): the transverse rate turns in body
 * axes at Omega = (I3 - I1)/I1 * r; the body z axis keeps a fixed nutation angle to the
 * angular momentum, acos(I3 r / |H|), and cones around it at |H| / I1. */
static void test_torque_free_axisymmetric(void **state)
{
    const double I1 = 100, I3 = 160, w0 = 0.4, r = 1.5, dt = 1e-3;
    const double Omega = (I3 - I1) / I1 * r;
    wise_craft *c = make_craft(10, I1, I1, I3);
    wise_state *s = make_state(c);
    double Hn[3], Hmag = sqrt(I1 * I1 * w0 * w0 + I3 * I3 * r * r);
    double nut = acos(I3 * r / Hmag), swept = 0.0, prev = 0.0;
    double e1[3], e2[3], t = 0.0;
    int i;
    (void)state;
    assert_ok(wise_state_set_rates_body(s, tv3(w0, 0, r)));
    /* At t = 0 the body and NED frames coincide, so H in NED is I*omega. */
    Hn[0] = I1 * w0 / Hmag; Hn[1] = 0; Hn[2] = I3 * r / Hmag;
    /* An orthonormal pair perpendicular to H, to measure the coning angle. */
    e1[0] = Hn[2]; e1[1] = 0; e1[2] = -Hn[0];
    e2[0] = 0; e2[1] = 1; e2[2] = 0;
    prev = atan2(0.0, -Hn[0]); /* body z = (0, 0, 1) at t = 0, projected on (e1, e2) */
    for (i = 1; i <= 20000; i++) {
        wise_mat3 C;
        wise_vec3 w;
        double z[3], cz, ang, d;
        assert_ok(wise_step(c, s, dt));
        t = i * dt;
        assert_ok(wise_state_get_dcm(s, &C));
        /* body z in NED is the third row of C_bh */
        z[0] = C.m[2][0]; z[1] = C.m[2][1]; z[2] = C.m[2][2];
        cz = z[0] * Hn[0] + z[1] * Hn[1] + z[2] * Hn[2];
        assert_close(acos(cz), nut, 1e-10);
        ang = atan2(z[0] * e2[0] + z[1] * e2[1] + z[2] * e2[2], z[0] * e1[0] + z[1] * e1[1] + z[2] * e1[2]);
        d = remainder(ang - prev, 2 * TEST_PI);
        swept += d;
        prev = ang;
        if (i % 1000 == 0) {
            assert_ok(wise_state_get_rates_body(s, &w));
            assert_close(w.x, w0 * cos(Omega * t), 1e-10);
            assert_close(w.y, w0 * sin(Omega * t), 1e-10);
            assert_close(w.z, r, 1e-12);
        }
    }
    /* coning at |H| / I1 about H */
    assert_close(swept / t, Hmag / I1, 1e-9);
    wise_state_destroy(s);
    wise_craft_destroy(c);
}

/* Torque-free body with the WiSE-8's full tensor (products of inertia included): kinetic
 * energy and |H| stay constant to 1e-9 relative over 100 s at dt = 1e-3, and |q| stays 1. */
static void test_torque_free_asymmetric_invariants(void **state)
{
    wise_craft_def d = wise_craft_def_default();
    wise_craft *c = NULL;
    wise_state *s;
    wise_vec3 w0 = {0.6, -0.4, 0.3}, w;
    double h0, e0, h, e, qmax = 0.0;
    int i;
    (void)state;
    d.mass = 3200;
    d.inertia.ixx = 9242; d.inertia.iyy = 31513; d.inertia.izz = 37088;
    d.inertia.jxy = -8; d.inertia.jxz = 2638; d.inertia.jyz = 3;
    assert_ok(wise_craft_create(&d, &c));
    s = make_state(c);
    assert_ok(wise_state_set_rates_body(s, w0));
    rigid_invariants(&d.inertia, w0, &h0, &e0);
    for (i = 0; i < 100000; i++) {
        wise_quat q;
        assert_ok(wise_step(c, s, 1e-3));
        assert_ok(wise_state_get_quat(s, &q));
        qmax = fmax(qmax, fabs(sqrt(q.q0 * q.q0 + q.q1 * q.q1 + q.q2 * q.q2 + q.q3 * q.q3) - 1.0));
    }
    assert_ok(wise_state_get_rates_body(s, &w));
    rigid_invariants(&d.inertia, w, &h, &e);
    assert_close(e / e0, 1.0, 1e-9);
    assert_close(h / h0, 1.0, 1e-9);
    assert_true(qmax <= 1e-12);
    wise_state_destroy(s);
    wise_craft_destroy(c);
}

/* Spin about each principal axis with a 1e-6 rad/s disturbance: about the intermediate axis it
 * departs (the tennis-racket instability), about the major and minor axes it stays. */
static double spin_departure(int axis)
{
    wise_craft *c = make_craft(10, 100, 200, 300);
    wise_state *s = make_state(c);
    double w[3] = {1e-6, 1e-6, 1e-6}, worst = 0.0;
    wise_vec3 r;
    int i;
    w[axis] = 1.0;
    assert_ok(wise_state_set_rates_body(s, tv3(w[0], w[1], w[2])));
    for (i = 0; i < 4000; i++) {
        assert_ok(wise_step(c, s, 0.01));
        assert_ok(wise_state_get_rates_body(s, &r));
        worst = fmax(worst, 1.0 - (axis == 0 ? r.x : axis == 1 ? r.y : r.z));
    }
    wise_state_destroy(s);
    wise_craft_destroy(c);
    return worst;
}

static void test_intermediate_axis(void **state)
{
    (void)state;
    assert_true(spin_departure(0) < 1e-9);
    assert_true(spin_departure(2) < 1e-9);
    assert_true(spin_departure(1) > 1.0); /* the spin about y reverses */
}

static wise_status spring(void *ctx, const wise_condition *c, wise_wrench *out)
{
    double k = *(const double *)ctx;
    memset(out, 0, sizeof *out);
    out->force.x = -k * c->pos_ned.x;
    return WISE_OK;
}

static double spring_error(double dt)
{
    wise_craft *c = make_craft(2.0, 1, 1, 1);
    wise_state *s = make_state(c);
    wise_model m = wise_model_default();
    double k = 8.0, T = 5.0, om = sqrt(k / 2.0);
    wise_vec3 p;
    int n = (int)lround(T / dt);
    m.ctx = &k;
    m.wrench = spring;
    assert_ok(wise_craft_set_model(c, WISE_SLOT_AERO, &m));
    assert_ok(wise_state_set_pos_ned(s, tv3(1, 0, 0)));
    run(c, s, dt, n);
    assert_ok(wise_state_get_pos_ned(s, &p));
    wise_state_destroy(s);
    wise_craft_destroy(c);
    return fabs(p.x - cos(om * T));
}

/* Fourth order: the error falls about 16 times when dt halves. */
static void test_rk4_order(void **state)
{
    double e1 = spring_error(0.04), e2 = spring_error(0.02), e3 = spring_error(0.01);
    (void)state;
    print_message("spring errors %.3g %.3g %.3g ratios %.2f %.2f\n", e1, e2, e3, e1 / e2, e2 / e3);
    assert_true(e1 / e2 > 15.0 && e1 / e2 < 17.0);
    assert_true(e2 / e3 > 15.0 && e2 / e3 < 17.0);
}

/* The inertia-rate term of eq. 2-22: spinning about z with Izz growing at a constant rate and
 * no torque, Izz(t) r(t) stays constant. */
static void test_inertia_rate_term(void **state)
{
    wise_craft_def d = wise_craft_def_default();
    wise_craft *c = NULL;
    wise_state *s;
    wise_vec3 w;
    (void)state;
    d.inertia.ixx = 50; d.inertia.iyy = 60; d.inertia.izz = 100;
    d.inertia_rate.izz = 2.0;
    assert_ok(wise_craft_create(&d, &c));
    s = make_state(c);
    assert_ok(wise_state_set_rates_body(s, tv3(0, 0, 3.0)));
    run(c, s, 0.01, 1000);
    assert_ok(wise_state_get_rates_body(s, &w));
    assert_close(w.z, 3.0 * 100 / (100 + 2.0 * 10), 1e-10);
    wise_state_destroy(s);
    wise_craft_destroy(c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_free_fall),
        cmocka_unit_test(test_constant_body_force),
        cmocka_unit_test(test_mass_rate_term),
        cmocka_unit_test(test_torque_free_axisymmetric),
        cmocka_unit_test(test_torque_free_asymmetric_invariants),
        cmocka_unit_test(test_intermediate_axis),
        cmocka_unit_test(test_rk4_order),
        cmocka_unit_test(test_inertia_rate_term),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
