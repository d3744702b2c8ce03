/* The hydrodynamics models alone: planing force by hand, friction, continuity across every
 * regime boundary, finiteness everywhere, and the table model against the hull model. */
#include "testutil.h"
#include "models/hydro.h"

static double smooth(double x, double a, double b)
{
    double t = (x - a) / (b - a);
    t = t < 0 ? 0 : t > 1 ? 1 : t;
    return t * t * (3 - 2 * t);
}

/* Savitsky's dynamic lift of one surface at a given bottom trim, lambda and Cv, by hand:
 * L = 0.5 rho V^2 b^2 CLbeta * (dynamic part of CL0) / CL0 * fade(Cv), normal to the bottom,
 * so that its vertical part is L and its drag L tan(tau), at 0.75 lambda b from the trailing
 * edge. The geometry is built by hand: no buoyancy, friction or damping to mix in. */
static void check_planing(double theta_deg, double lambda, double cv)
{
    const double b = 2.0, beta = 20 * TEST_DEG, a = 4 * TEST_DEG, rho = 1000;
    wise_hydro_def d = wise_hydro_def_default();
    wisei_hydro_geom g;
    wise_condition c = wise_condition_default();
    wise_wrench w;
    wise_mat3 C;
    double V = cv * sqrt(WISE_G0 * b), tau = theta_deg * TEST_DEG + a, td = tau / TEST_DEG;
    double cl0d, cl0, clb, L, fz, fx;
    wise_vec3 te = {-0.5, 0, 1.2}, t = {cos(a), 0, -sin(a)}, r;
    memset(&g, 0, sizeof g);
    g.volume = 1e-30;
    g.planing[0].present = 1;
    g.planing[0].te = te;
    g.planing[0].tangent = t;
    g.planing[0].beam = b;
    g.planing[0].deadrise = beta;
    g.planing[0].lambda = lambda;
    assert_ok(wise_condition_set_attitude(&c, (wise_euler){0, theta_deg * TEST_DEG, 0}));
    C = c.dcm;
    /* horizontal motion at V: the body velocity is C times the local horizon velocity */
    c.vel_body = tv3(C.m[0][0] * V, C.m[1][0] * V, C.m[2][0] * V);
    c.vel_ned = tv3(V, 0, 0);
    wisei_hydro_forces(&d, &c, &g, &w);
    cl0d = pow(td, 1.1) * 0.012 * sqrt(lambda);
    cl0 = pow(td, 1.1) * (0.012 * sqrt(lambda) + 0.0055 * pow(lambda, 2.5) / (cv * cv));
    clb = cl0 - 0.0065 * 20 * pow(cl0, 0.6);
    L = 0.5 * rho * V * V * b * b * clb * cl0d / cl0 * smooth(cv, 1.0, 3.0);
    /* back to the local horizon frame: up is -z */
    fx = C.m[0][0] * w.force.x + C.m[1][0] * w.force.y + C.m[2][0] * w.force.z;
    fz = C.m[0][2] * w.force.x + C.m[1][2] * w.force.y + C.m[2][2] * w.force.z;
    assert_close(-fz, L, 1e-9 * (L + 1));
    assert_close(-fx, L * tan(tau), 1e-9 * (L + 1));
    r = tv3(te.x + 0.75 * lambda * b * t.x, 0, te.z + 0.75 * lambda * b * t.z);
    assert_close(w.moment.y, r.z * w.force.x - r.x * w.force.z, 1e-9 * (L + 1));
}

static void test_planing_force_by_hand(void **state)
{
    (void)state;
    check_planing(0.0, 2.0, 5.0);  /* full planing */
    check_planing(3.0, 1.2, 2.0);  /* fading in */
    check_planing(-2.0, 3.0, 8.0); /* low trim */
    check_planing(0.0, 2.0, 0.8);  /* below Cv 1: no dynamic lift */
}

static wise_model hull_model(void)
{
    wise_model m;
    assert_ok(wise_wise8_hydro(WISE_WISE8_HYDRO_HULL, NULL, &m));
    return m;
}

static double float_height(void)
{
    wise_craft_def d = wise_craft_def_default();
    assert_ok(wise_wise8_craft_def(&d));
    return d.float_height;
}

/* A condition moving horizontally at V (NED), at height H, attitude (phi, theta, psi) in deg. */
static wise_condition cond(double H, double phi, double theta, double psi, double V, double h0)
{
    wise_condition c = wise_condition_default();
    wise_mat3 C;
    assert_ok(wise_condition_set_attitude(&c, (wise_euler){phi * TEST_DEG, theta * TEST_DEG, psi * TEST_DEG}));
    C = c.dcm;
    c.mass = 3200;
    c.altitude = h0 + H;
    c.height = H;
    c.pos_ned = tv3(0, 0, -c.altitude);
    c.vel_ned = tv3(V * cos(psi * TEST_DEG), V * sin(psi * TEST_DEG), 0);
    c.vel_body = tv3(C.m[0][0] * c.vel_ned.x + C.m[0][1] * c.vel_ned.y, C.m[1][0] * c.vel_ned.x + C.m[1][1] * c.vel_ned.y,
                     C.m[2][0] * c.vel_ned.x + C.m[2][1] * c.vel_ned.y);
    c.airspeed = V;
    return c;
}

typedef wise_condition (*sweep_fn)(double x, double h0);

/* The largest change of any force or moment component between neighbouring samples of a
 * sweep, against the median change: a jump shows up as an outlier. */
static void sweep(const wise_model *m, sweep_fn f, double x0, double x1, int n, const char *what)
{
    static double jump[20001];
    double h0 = float_height(), worst = 0, prev[6] = {0}, med;
    int i, k, nj = 0;
    for (i = 0; i <= n; i++) {
        wise_condition c = f(x0 + (x1 - x0) * i / n, h0);
        wise_wrench w;
        double v[6];
        assert_ok(wise_model_eval(m, &c, &w, NULL));
        v[0] = w.force.x; v[1] = w.force.y; v[2] = w.force.z;
        v[3] = w.moment.x; v[4] = w.moment.y; v[5] = w.moment.z;
        if (i > 0) {
            double j = 0;
            for (k = 0; k < 6; k++) j = fmax(j, fabs(v[k] - prev[k]) / (k < 3 ? 1.0 : 3.0));
            jump[nj++] = j;
            worst = fmax(worst, j);
        }
        memcpy(prev, v, sizeof v);
    }
    /* median by partial selection */
    for (i = 0; i < nj / 2 + 1; i++)
        for (k = i + 1; k < nj; k++)
            if (jump[k] < jump[i]) { double s = jump[i]; jump[i] = jump[k]; jump[k] = s; }
    med = jump[nj / 2];
    print_message("%s: largest step %.1f N (median %.2f N) over %d samples\n", what, worst, med, n);
    assert_true(worst < 20.0 * med + 50.0); /* 50 N: 0.16 % of the weight */
}

static wise_condition across_forebody_trim_zero(double theta, double h0) { return cond(0.05, 0, theta, 0, 15, h0); }
static wise_condition across_afterbody_trim_zero(double theta, double h0) { return cond(-0.05, 0, theta, 0, 12, h0); }
static wise_condition across_planing_threshold(double v, double h0) { return cond(0.15, 0, 1.0, 0, v, h0); }
static wise_condition leaving_the_water(double H, double h0) { return cond(H, 0, 2.0, 0, 20, h0); }
static wise_condition rolling(double phi, double h0) { return cond(0.1, phi, 0.5, 10, 18, h0); }

static void test_continuity(void **state)
{
    wise_model m = hull_model();
    (void)state;
    sweep(&m, across_forebody_trim_zero, -6.0, -2.0, 4000, "theta across the forebody's zero trim (-4 deg)");
    sweep(&m, across_afterbody_trim_zero, 0.4, 4.4, 4000, "theta across the afterbody's zero trim (+2.4 deg)");
    sweep(&m, across_planing_threshold, 0.0, 16.0, 16000, "speed from rest through Cv 1 and 3");
    sweep(&m, leaving_the_water, -0.3, 1.0, 13000, "height as the hull leaves the water");
    sweep(&m, rolling, -30.0, 30.0, 12000, "roll onto each float");
    wise_model_release(&m);
}

/* No NaN or Inf for any attitude, height or speed, even upside down or backwards. */
static void test_finite_everywhere(void **state)
{
    wise_model hm = hull_model(), tm;
    double h0 = float_height();
    int n = 0;
    double phi, th, H, V;
    (void)state;
    assert_ok(wise_wise8_hydro(WISE_WISE8_HYDRO_TABLES, NULL, &tm));
    for (phi = -180; phi <= 180; phi += 45)
        for (th = -90; th <= 90; th += 15)
            for (H = -3; H <= 3; H += 0.5)
                for (V = -30; V <= 60; V += 15) {
                    wise_condition c = cond(H, phi, th, 30, V, h0);
                    wise_wrench w;
                    c.rates_body = tv3(0.3 * sin(phi), -0.2, 0.5);
                    c.vel_body.z += 0.5 * cos(th);
                    assert_ok(wise_model_eval(&hm, &c, &w, NULL));
                    assert_ok(wise_model_eval(&tm, &c, &w, NULL));
                    n++;
                }
    assert_true(n > 4000);
    wise_model_release(&hm);
    wise_model_release(&tm);
}

/* Friction alone: the hull moving at V at rest height; with the planing lift and damping off
 * the x force is buoyancy's (zero when level) plus eq. B-9's drag. */
static void test_friction_drag(void **state)
{
    wise_hydro_def d = wise_hydro_def_default();
    wise_hull *hull = NULL;
    wise_model m;
    wise_immersion im = wise_immersion_default();
    double h0 = float_height(), V = 5.0, cf, re, L, S = 0;
    wise_condition c = cond(0.0, 0, 0, 0, V, h0);
    wise_wrench w;
    int k;
    (void)state;
    assert_ok(wise_wise8_hull(&hull));
    assert_ok(wise_hull_immersion(hull, c.pos_ned, &c.dcm, &im));
    for (k = 1; k < WISE_SURFACE_COUNT; k++) S += im.wetted_area[k];
    L = im.wetted_x_max - im.wetted_x_min;
    d.planing = 0;
    d.heave_damping_ratio = 0;
    assert_ok(wise_model_hydro_hull(hull, 1, &d, &m));
    assert_ok(wise_model_eval(&m, &c, &w, NULL));
    /* eq. B-10 at the forebody's 4 deg: Vw/V = 1 - 0.04 + 0.0336 - 0.0128 */
    re = V * 0.9808 * L / 9.9313e-7;
    assert_ok(wise_schoenherr_cf(re, &cf));
    assert_close(w.force.x, -0.5 * 1000 * pow(0.9808 * V, 2) * (cf + 0.0004) * S, 1e-6 * S);
    wise_model_release(&m);
}

/* The compiled-in tables (main hull, level in roll) plus the directly immersed floats agree
 * with the hull model at the table nodes. */
static void test_tables_agree_with_hull_at_nodes(void **state)
{
    wise_model hm = hull_model(), tm;
    double h0 = float_height(), worst = 0;
    int i, j;
    (void)state;
    assert_ok(wise_wise8_hydro(WISE_WISE8_HYDRO_TABLES, NULL, &tm));
    for (i = 0; i < 31; i++)
        for (j = 0; j < 25; j++) {
            wise_condition c = cond(-0.5 + 0.05 * i, 0, -8 + j, 0, 0, h0);
            wise_wrench a, b;
            assert_ok(wise_model_eval(&hm, &c, &a, NULL));
            assert_ok(wise_model_eval(&tm, &c, &b, NULL));
            worst = fmax(worst, fabs(a.force.z - b.force.z));
            worst = fmax(worst, fabs(a.force.x - b.force.x));
            worst = fmax(worst, fabs(a.moment.y - b.moment.y) / 5.0);
        }
    print_message("table vs hull model at 775 nodes, at rest: largest difference %.3g N\n", worst);
    assert_true(worst < 1e-3); /* the tables hold 9 digits */
    wise_model_release(&hm);
    wise_model_release(&tm);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_planing_force_by_hand),
        cmocka_unit_test(test_friction_drag),
        cmocka_unit_test(test_continuity),
        cmocka_unit_test(test_finite_everywhere),
        cmocka_unit_test(test_tables_agree_with_hull_at_nodes),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
