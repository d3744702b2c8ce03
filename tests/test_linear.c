/* Eigenvalues of known matrices, and the linearisation of a craft whose equations are linear. */
#include "testutil.h"

static int cmp_complex(const void *a, const void *b)
{
    const double *x = (const double *)a, *y = (const double *)b;
    if (fabs(x[0] - y[0]) > 1e-9) return x[0] < y[0] ? -1 : 1;
    return x[1] < y[1] ? -1 : x[1] > y[1];
}

/* Eigenvalues of a, sorted, against the expected list (re, im pairs), to tol. */
static void expect_eigen(const double *a, size_t n, const double *want, double tol)
{
    double re[32], im[32], got[64];
    size_t i;
    assert_ok(wise_eigenvalues(a, n, re, im));
    for (i = 0; i < n; i++) { got[2 * i] = re[i]; got[2 * i + 1] = im[i]; }
    qsort(got, n, 2 * sizeof(double), cmp_complex);
    for (i = 0; i < n; i++) {
        assert_close(got[2 * i], want[2 * i], tol);
        assert_close(got[2 * i + 1], want[2 * i + 1], tol);
    }
}

static void test_companion_matrices(void **state)
{
    /* (x-1)(x-2)(x-3)(x-4) */
    const double c4[16] = {10, -35, 50, -24, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0};
    const double w4[8] = {1, 0, 2, 0, 3, 0, 4, 0};
    /* (x - 0.5)(x^2 + 2x + 5) = x^3 + 1.5x^2 + 4x - 2.5: roots 0.5, -1 +- 2i */
    const double c3[9] = {-1.5, -4, 2.5, 1, 0, 0, 0, 1, 0};
    const double w3[6] = {-1, -2, -1, 2, 0.5, 0};
    (void)state;
    expect_eigen(c4, 4, w4, 1e-10);
    expect_eigen(c3, 3, w3, 1e-10);
}

/* S D S^-1 for a fixed well-conditioned S = I + 0.1 sin(...): a full matrix similar to D. */
static void similar(const double *D, double *A)
{
    double S[25], Si[25], T[25];
    int i, j, k;
    for (i = 0; i < 5; i++)
        for (j = 0; j < 5; j++) S[i * 5 + j] = (i == j) + 0.1 * sin(1.0 + i * 5 + j);
    memcpy(T, S, sizeof T);
    for (i = 0; i < 25; i++) Si[i] = (i % 6 == 0);
    for (k = 0; k < 5; k++) { /* Gauss-Jordan */
        double p = T[k * 5 + k];
        for (j = 0; j < 5; j++) { T[k * 5 + j] /= p; Si[k * 5 + j] /= p; }
        for (i = 0; i < 5; i++)
            if (i != k) {
                double f = T[i * 5 + k];
                for (j = 0; j < 5; j++) { T[i * 5 + j] -= f * T[k * 5 + j]; Si[i * 5 + j] -= f * Si[k * 5 + j]; }
            }
    }
    for (i = 0; i < 25; i++) T[i] = A[i] = 0;
    for (i = 0; i < 5; i++)
        for (j = 0; j < 5; j++)
            for (k = 0; k < 5; k++) T[i * 5 + j] += S[i * 5 + k] * D[k * 5 + j];
    for (i = 0; i < 5; i++)
        for (j = 0; j < 5; j++)
            for (k = 0; k < 5; k++) A[i * 5 + j] += T[i * 5 + k] * Si[k * 5 + j];
}

static void test_complex_pairs_and_repeated_roots(void **state)
{
    /* rotation-scaling blocks: -0.3 +- 1.7i and 2 +- 0.5i, then 5 */
    double D[25] = {0}, A[25];
    const double w[10] = {-0.3, -1.7, -0.3, 1.7, 2, -0.5, 2, 0.5, 5, 0};
    /* a triple and a double root, diagonalisable (a Jordan block would only give sqrt(eps)) */
    double R[25] = {0};
    const double wr[10] = {-1, 0, -1, 0, 2, 0, 2, 0, 2, 0};
    (void)state;
    D[0] = -0.3; D[1] = 1.7; D[5] = -1.7; D[6] = -0.3;
    D[12] = 2; D[13] = 0.5; D[17] = -0.5; D[18] = 2; D[24] = 5;
    similar(D, A);
    expect_eigen(A, 5, w, 1e-10);
    R[0] = R[6] = R[12] = 2; R[18] = R[24] = -1;
    similar(R, A);
    expect_eigen(A, 5, wr, 1e-10);
}

static void test_eigen_refusals(void **state)
{
    double a[4] = {1, 2, 3, NAN}, re[2], im[2];
    (void)state;
    assert_status(wise_eigenvalues(a, 2, re, im), WISE_E_NONFINITE);
    assert_status(wise_eigenvalues(a, 0, re, im), WISE_E_RANGE);
    assert_status(wise_eigenvalues(a, 33, re, im), WISE_E_RANGE);
    assert_status(wise_eigenvalues(NULL, 2, re, im), WISE_E_NULL);
    a[3] = 4;
    assert_ok(wise_eigenvalues(a, 1, re, im));
    assert_close(re[0], 1, 0);
}

/* A craft whose forces are linear in velocity, rates and controls, without gravity: about rest
 * the rigid-body terms (omega x V, omega x I omega) are quadratic and drop out, so the exact
 * A and B are the model's gains over mass and inertia, and central differences give them
 * exactly (to round-off). */
static wise_status linear_model(void *ctx, const wise_condition *c, wise_wrench *out)
{
    (void)ctx;
    out->force = tv3(-3 * c->vel_body.x + 1 * c->vel_body.z + 50 * c->controls.power,
                     -5 * c->vel_body.y + 2 * c->rates_body.z,
                     -4 * c->vel_body.z - 7 * c->controls.elevator);
    out->moment = tv3(-6 * c->rates_body.x + 3 * c->controls.aileron,
                      -8 * c->rates_body.y + 1.5 * c->vel_body.z - 9 * c->controls.elevator,
                      -2 * c->rates_body.z + 4 * c->controls.rudder);
    return WISE_OK;
}

static void test_linearisation_of_a_linear_craft(void **state)
{
    wise_craft *c = make_craft(10.0, 2.0, 4.0, 5.0);
    wise_state *s = make_state(c);
    wise_model m = wise_model_default();
    double A[144], B[48];
    wise_controls u = {0, 0, 0, 0.5};
    (void)state;
    m.wrench = linear_model;
    assert_ok(wise_craft_set_model(c, WISE_SLOT_AERO, &m));
    assert_ok(wise_state_set_controls(s, u));
    assert_ok(wise_linearize(c, s, A, B));
#define AT(i, j) A[(i) * 12 + (j)]
#define BT(i, j) B[(i) * 4 + (j)]
    assert_close(AT(WISE_LX_U, WISE_LX_U), -0.3, 1e-8);
    assert_close(AT(WISE_LX_U, WISE_LX_W), 0.1, 1e-8);
    assert_close(AT(WISE_LX_V, WISE_LX_V), -0.5, 1e-8);
    assert_close(AT(WISE_LX_V, WISE_LX_R), 0.2, 1e-8);
    assert_close(AT(WISE_LX_W, WISE_LX_W), -0.4, 1e-8);
    assert_close(AT(WISE_LX_P, WISE_LX_P), -3.0, 1e-8);
    assert_close(AT(WISE_LX_Q, WISE_LX_Q), -2.0, 1e-8);
    assert_close(AT(WISE_LX_Q, WISE_LX_W), 1.5 / 4.0, 1e-8);
    assert_close(AT(WISE_LX_R, WISE_LX_R), -0.4, 1e-8);
    /* kinematics: Euler rates are the body rates at level attitude, position rates the velocity */
    assert_close(AT(WISE_LX_PHI, WISE_LX_P), 1.0, 1e-8);
    assert_close(AT(WISE_LX_THETA, WISE_LX_Q), 1.0, 1e-8);
    assert_close(AT(WISE_LX_PSI, WISE_LX_R), 1.0, 1e-8);
    assert_close(AT(WISE_LX_X, WISE_LX_U), 1.0, 1e-8);
    assert_close(AT(WISE_LX_Z, WISE_LX_W), 1.0, 1e-8);
    assert_close(AT(WISE_LX_U, WISE_LX_THETA), 0.0, 1e-8); /* no gravity */
    assert_close(BT(WISE_LX_U, 3), 5.0, 1e-7);
    assert_close(BT(WISE_LX_W, 0), -0.7, 1e-8);
    assert_close(BT(WISE_LX_P, 1), 1.5, 1e-8);
    assert_close(BT(WISE_LX_Q, 0), -9.0 / 4.0, 1e-8);
    assert_close(BT(WISE_LX_R, 2), 0.8, 1e-8);
    assert_close(BT(WISE_LX_V, 0), 0.0, 1e-8);
    wise_state_destroy(s);
    wise_craft_destroy(c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_companion_matrices),
        cmocka_unit_test(test_complex_pairs_and_repeated_roots),
        cmocka_unit_test(test_eigen_refusals),
        cmocka_unit_test(test_linearisation_of_a_linear_craft),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
