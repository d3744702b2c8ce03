/* Determinism: the same run gives bit-identical states, whatever else runs beside it. */
#include "testutil.h"

static wise_status wobble(void *ctx, const wise_condition *c, wise_wrench *out)
{
    (void)ctx;
    out->force = tv3(100 * sin(c->time), -30 * c->vel_body.y, -c->mass * c->g * 0.9);
    out->moment = tv3(-50 * c->rates_body.x + 20 * sin(3 * c->time), 40 * cos(c->alpha),
                      -80 * c->rates_body.z + 10 * c->beta);
    return WISE_OK;
}

/* FNV-1a over the bytes of every state along the trajectory. */
static uint64_t trajectory_hash(wise_state *other)
{
    wise_craft_def d = wise_craft_def_default();
    wise_craft *c = NULL;
    wise_state *s;
    wise_model m = wise_model_default(), g = wise_model_gravity();
    uint64_t h = 1469598103934665603ULL;
    int i;
    size_t k;
    d.mass = 3200;
    d.inertia.ixx = 9242; d.inertia.iyy = 31513; d.inertia.izz = 37088;
    d.inertia.jxy = -8; d.inertia.jxz = 2638; d.inertia.jyz = 3;
    assert_ok(wise_craft_create(&d, &c));
    m.wrench = wobble;
    assert_ok(wise_craft_set_model(c, WISE_SLOT_AERO, &m));
    assert_ok(wise_craft_set_model(c, WISE_SLOT_GRAVITY, &g));
    s = make_state(c);
    assert_ok(wise_state_set_vel_body(s, tv3(40, 1, 0.5)));
    assert_ok(wise_state_set_rates_body(s, tv3(0.05, -0.02, 0.01)));
    for (i = 0; i < 5000; i++) {
        double y[WISE_STATE_DIM];
        const unsigned char *b = (const unsigned char *)y;
        assert_ok(wise_step(c, s, 0.005));
        if (other) assert_ok(wise_step(c, other, 0.01)); /* interleaved: no shared state */
        assert_ok(wise_state_get_vector(s, y));
        for (k = 0; k < sizeof y; k++) {
            h ^= b[k];
            h *= 1099511628211ULL;
        }
    }
    wise_state_destroy(s);
    wise_craft_destroy(c);
    return h;
}

static void test_bit_identical_runs(void **state)
{
    wise_craft *c = make_craft(5, 1, 2, 3);
    wise_state *other = make_state(c);
    uint64_t a, b, d;
    (void)state;
    assert_ok(wise_state_set_rates_body(other, tv3(1, 2, 3)));
    a = trajectory_hash(NULL);
    b = trajectory_hash(NULL);
    d = trajectory_hash(other);
    print_message("trajectory hash %016llx\n", (unsigned long long)a);
    assert_true(a == b);
    assert_true(a == d);
    wise_state_destroy(other);
    wise_craft_destroy(c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bit_identical_runs),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
