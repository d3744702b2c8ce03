/* Rotations: Euler <-> quaternion <-> DCM (thesis eqs. 2-1, 2-15 to 2-17). */
#include "testutil.h"

static void dcm_equal(const wise_mat3 *a, const wise_mat3 *b, double tol)
{
    int i, j;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) assert_close(a->m[i][j], b->m[i][j], tol);
}

/* Over a grid of attitudes including pitch at and near +-90 deg: Euler -> quaternion -> Euler
 * returns the angles away from gimbal lock, and the same rotation (same DCM) at it. */
static void test_round_trip_grid(void **state)
{
    static const double pitch[] = {-90, -89.999, -89.9, -60, -30, -1, 0, 1, 30, 60, 89.9, 89.999, 90};
    int i, j, k, n = 0;
    (void)state;
    for (i = -180; i < 180; i += 15)
        for (j = 0; j < (int)(sizeof pitch / sizeof pitch[0]); j++)
            for (k = -165; k <= 180; k += 15) {
                wise_euler e = {i * TEST_DEG, pitch[j] * TEST_DEG, k * TEST_DEG}, back;
                wise_quat q;
                wise_mat3 c1, c2;
                assert_ok(wise_quat_from_euler(e, &q));
                assert_close(q.q0 * q.q0 + q.q1 * q.q1 + q.q2 * q.q2 + q.q3 * q.q3, 1.0, 1e-15);
                assert_true(q.q0 >= 0.0);
                assert_ok(wise_euler_from_quat(q, &back));
                assert_ok(wise_dcm_from_euler(e, &c1));
                assert_ok(wise_dcm_from_euler(back, &c2));
                /* The split of phi and psi carries round-off divided by cos(theta): the DCM
                 * survives the round trip to about 1e-16/cos(theta). */
                dcm_equal(&c1, &c2, 1e-13 + 4e-16 / fmax(cos(e.theta), 1e-7));
                if (fabs(pitch[j]) < 89.95) {
                    /* compared modulo 2 pi: +-180 deg are the same angle */
                    assert_close(remainder(back.phi - e.phi, 2 * TEST_PI), 0.0, 1e-12);
                    assert_close(back.theta, e.theta, 1e-12);
                    assert_close(remainder(back.psi - e.psi, 2 * TEST_PI), 0.0, 1e-12);
                } else if (fabs(pitch[j]) < 90) {
                    /* within 0.001 deg of the pole the split of phi and psi is ill-conditioned,
                     * but theta still comes back to full precision through atan2 */
                    assert_close(back.theta, e.theta, 1e-12);
                }
                n++;
            }
    assert_true(n > 5000);
}

/* The DCM of eq. 2-15 (from the quaternion) equals that of eq. 2-1 (from the angles), and it
 * is orthonormal with determinant +1. */
static void test_dcm_forms_agree_and_orthonormal(void **state)
{
    int i;
    (void)state;
    for (i = 0; i < 500; i++) {
        wise_euler e = {sin(i * 1.3) * 3.1, sin(i * 0.7) * 1.5, cos(i * 0.37) * 3.1};
        wise_quat q;
        wise_mat3 a, b;
        int r, c, k;
        double det;
        assert_ok(wise_quat_from_euler(e, &q));
        assert_ok(wise_dcm_from_quat(q, &a));
        assert_ok(wise_dcm_from_euler(e, &b));
        dcm_equal(&a, &b, 1e-14);
        for (r = 0; r < 3; r++)
            for (c = 0; c < 3; c++) {
                double s = 0.0;
                for (k = 0; k < 3; k++) s += a.m[r][k] * a.m[c][k];
                assert_close(s, r == c ? 1.0 : 0.0, 1e-14);
            }
        det = a.m[0][0] * (a.m[1][1] * a.m[2][2] - a.m[1][2] * a.m[2][1]) -
              a.m[0][1] * (a.m[1][0] * a.m[2][2] - a.m[1][2] * a.m[2][0]) +
              a.m[0][2] * (a.m[1][0] * a.m[2][1] - a.m[1][1] * a.m[2][0]);
        assert_close(det, 1.0, 1e-14);
    }
}

/* Known rotations: a 30 deg pitch-up sends body x to north-and-up; a 90 deg yaw points the
 * nose east. */
static void test_known_rotations(void **state)
{
    wise_euler pitch = {0, 30 * TEST_DEG, 0}, yaw = {0, 0, 90 * TEST_DEG};
    wise_mat3 c;
    (void)state;
    assert_ok(wise_dcm_from_euler(pitch, &c));
    /* body x in NED = first row of C_bh */
    assert_close(c.m[0][0], cos(30 * TEST_DEG), 1e-15);
    assert_close(c.m[0][2], -sin(30 * TEST_DEG), 1e-15);
    assert_ok(wise_dcm_from_euler(yaw, &c));
    assert_close(c.m[0][1], 1.0, 1e-15);
}

static void test_bad_input(void **state)
{
    wise_quat zero = {0, 0, 0, 0}, nan = {NAN, 0, 0, 0};
    wise_euler e = {0, NAN, 0}, out;
    wise_mat3 m;
    wise_quat q;
    (void)state;
    assert_status(wise_euler_from_quat(zero, &out), WISE_E_RANGE);
    assert_status(wise_euler_from_quat(nan, &out), WISE_E_NONFINITE);
    assert_status(wise_dcm_from_quat(zero, NULL), WISE_E_NULL);
    assert_status(wise_quat_from_euler(e, &q), WISE_E_NONFINITE);
    assert_status(wise_dcm_from_euler(e, &m), WISE_E_NONFINITE);
    assert_status(wise_quat_from_euler(out, NULL), WISE_E_NULL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_round_trip_grid),
        cmocka_unit_test(test_dcm_forms_agree_and_orthonormal),
        cmocka_unit_test(test_known_rotations),
        cmocka_unit_test(test_bad_input),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
