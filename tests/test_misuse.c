/* Every public function misused as a careless host program would: NULL for each pointer, sizes
 * too small and too large, NaN, infinity, huge and denormal values, unknown enums. Each row
 * checks the status against its header's promise, and that nothing crashes. A public function
 * declared in include/wise/ without a row here fails the test. */
#include <ctype.h>
#include "testutil.h"

/* Every mismatch is reported (with its row's line), and the test fails at the end. */
static int mismatches;
#define S(expr, want)                                                                              \
    do {                                                                                           \
        wise_status s_ = (expr), w_ = (want);                                                      \
        if (s_ != w_) {                                                                            \
            print_error("%s:%d: %s returned %s, the header promises %s\n", __FILE__, __LINE__, #expr, \
                        wise_status_name(s_), wise_status_name(w_));                               \
            mismatches++;                                                                          \
        }                                                                                          \
    } while (0)
#define BIG 1e300
#define TINY 5e-324

typedef struct fx {
    wise_craft *craft;
    wise_state *state;
    wise_hull *hull;
    wise_scenario *sc;
    wise_schedule *sched;
    wise_csv *csv;
    wise_table *table;
} fx;

typedef struct row {
    const char *name;
    void (*fn)(fx *f);
} row;

#define R(name) static void m_##name(fx *f)
#define UNUSED (void)f

/* ---- base.h ------------------------------------------------------------------------------ */
R(wise_status_str) { UNUSED; assert_string_equal(wise_status_str(12345), "unknown status"); assert_non_null(wise_status_str(WISE_E_STALLED)); }
R(wise_status_name) { UNUSED; assert_string_equal(wise_status_name(-999), "unknown"); assert_string_equal(wise_status_name(WISE_E_LIMIT), "WISE_E_LIMIT"); }
R(wise_version) { UNUSED; assert_int_equal(wise_version(), WISE_VERSION_NUMBER); }
R(wise_version_string) { UNUSED; assert_string_equal(wise_version_string(), WISE_VERSION_STRING); }
R(wise_error_info_default) { UNUSED; assert_int_equal(wise_error_info_default().size, sizeof(wise_error_info)); }

/* ---- craft.h ----------------------------------------------------------------------------- */
R(wise_craft_def_default) { UNUSED; assert_int_equal(wise_craft_def_default().size, sizeof(wise_craft_def)); }
R(wise_craft_create)
{
    wise_craft_def d = wise_craft_def_default();
    wise_craft *c = (wise_craft *)f;
    S(wise_craft_create(&d, NULL), WISE_E_NULL);
    d.size = sizeof d + 8; S(wise_craft_create(&d, &c), WISE_E_SIZE); assert_null(c);
    d = wise_craft_def_default(); d.mass = NAN; S(wise_craft_create(&d, &c), WISE_E_NONFINITE);
    d = wise_craft_def_default(); d.mass = -1; S(wise_craft_create(&d, &c), WISE_E_MASS);
    d = wise_craft_def_default(); d.inertia.ixx = -1; S(wise_craft_create(&d, &c), WISE_E_INERTIA);
    d = wise_craft_def_default(); d.cruise_speed = NAN; S(wise_craft_create(&d, &c), WISE_E_NONFINITE);
    d = wise_craft_def_default(); d.cruise_speed = -1; S(wise_craft_create(&d, &c), WISE_E_RANGE);
    d = wise_craft_def_default(); d.cruise_height = -0.1; S(wise_craft_create(&d, &c), WISE_E_RANGE);
    d = wise_craft_def_default(); d.g = 0; S(wise_craft_create(&d, &c), WISE_E_RANGE);
    d = wise_craft_def_default(); d.mass = INFINITY; S(wise_craft_create(&d, &c), WISE_E_NONFINITE);
}
R(wise_craft_destroy) { UNUSED; wise_craft_destroy(NULL); }
R(wise_craft_get_def)
{
    wise_craft_def d = wise_craft_def_default();
    S(wise_craft_get_def(NULL, &d), WISE_E_NULL);
    S(wise_craft_get_def(f->craft, NULL), WISE_E_NULL);
    d.size = 3; S(wise_craft_get_def(f->craft, &d), WISE_E_SIZE);
}
R(wise_craft_set_def)
{
    wise_craft_def d = wise_craft_def_default(), keep = wise_craft_def_default();
    S(wise_craft_set_def(NULL, &d), WISE_E_NULL);
    assert_ok(wise_craft_get_def(f->craft, &keep));
    d = keep; d.chord = NAN; S(wise_craft_set_def(f->craft, &d), WISE_E_NONFINITE);
    d = keep; d.mass = TINY * 0; S(wise_craft_set_def(f->craft, &d), WISE_E_MASS);
    assert_ok(wise_craft_get_def(f->craft, &d));
    assert_memory_equal(&d, &keep, sizeof d); /* unchanged */
}
R(wise_craft_set_model)
{
    wise_model m = wise_model_default();
    S(wise_craft_set_model(NULL, WISE_SLOT_AERO, &m), WISE_E_NULL);
    S(wise_craft_set_model(f->craft, (wise_slot)99, &m), WISE_E_RANGE);
    S(wise_craft_set_model(f->craft, (wise_slot)-1, &m), WISE_E_RANGE);
    S(wise_craft_set_model(f->craft, WISE_SLOT_AERO, &m), WISE_E_ARGUMENT); /* no wrench */
    m.size = 1; S(wise_craft_set_model(f->craft, WISE_SLOT_AERO, &m), WISE_E_SIZE);
}
R(wise_craft_get_model)
{
    wise_model m;
    S(wise_craft_get_model(NULL, WISE_SLOT_AERO, &m), WISE_E_NULL);
    S(wise_craft_get_model(f->craft, WISE_SLOT_AERO, NULL), WISE_E_NULL);
    S(wise_craft_get_model(f->craft, (wise_slot)7, &m), WISE_E_RANGE);
}
R(wise_craft_set_atmosphere)
{
    wise_atmosphere a = wise_atmosphere_default();
    S(wise_craft_set_atmosphere(NULL, NULL), WISE_E_NULL);
    S(wise_craft_set_atmosphere(f->craft, &a), WISE_E_ARGUMENT);
    a.size = 2; S(wise_craft_set_atmosphere(f->craft, &a), WISE_E_SIZE);
}
R(wise_craft_mass) { assert_true(isnan(wise_craft_mass(NULL))); assert_close(wise_craft_mass(f->craft), 3200, 1e-9); }
R(wise_slot_name) { UNUSED; assert_string_equal(wise_slot_name((wise_slot)42), "unknown"); assert_string_equal(wise_slot_name(WISE_SLOT_HYDRO), "hydro"); }
R(wise_source_name) { UNUSED; assert_string_equal(wise_source_name(42), "unknown"); assert_string_equal(wise_source_name(-2), "unknown"); assert_string_equal(wise_source_name(WISE_SLOT_HYDRO), "hydro"); assert_string_equal(wise_source_name(WISE_SOURCE_WIND), "wind"); assert_string_equal(wise_source_name(WISE_SOURCE_NONE), "none"); }

/* ---- state.h ----------------------------------------------------------------------------- */
R(wise_state_create) { wise_state *s = (wise_state *)f; S(wise_state_create(NULL, &s), WISE_E_NULL); assert_null(s); S(wise_state_create(f->craft, NULL), WISE_E_NULL); }
R(wise_state_destroy) { UNUSED; wise_state_destroy(NULL); }
R(wise_state_copy) { S(wise_state_copy(NULL, f->state), WISE_E_NULL); S(wise_state_copy(f->state, NULL), WISE_E_NULL); }

/* A setter refuses every bad value and leaves the state as it was. */
static void same_state(fx *f, const double *before)
{
    double now[WISE_STATE_DIM];
    assert_ok(wise_state_get_vector(f->state, now));
    assert_memory_equal(before, now, sizeof now);
}
#define KEEP double y0_[WISE_STATE_DIM]; assert_ok(wise_state_get_vector(f->state, y0_))
R(wise_state_set_time) { KEEP; S(wise_state_set_time(NULL, 1), WISE_E_NULL); S(wise_state_set_time(f->state, NAN), WISE_E_NONFINITE); S(wise_state_set_time(f->state, -INFINITY), WISE_E_NONFINITE); same_state(f, y0_); }
R(wise_state_get_time) { double t; S(wise_state_get_time(NULL, &t), WISE_E_NULL); S(wise_state_get_time(f->state, NULL), WISE_E_NULL); }
R(wise_state_set_pos_ned) { KEEP; S(wise_state_set_pos_ned(NULL, (wise_vec3){0, 0, 0}), WISE_E_NULL); S(wise_state_set_pos_ned(f->state, (wise_vec3){0, NAN, 0}), WISE_E_NONFINITE); S(wise_state_set_pos_ned(f->state, (wise_vec3){INFINITY, 0, 0}), WISE_E_NONFINITE); same_state(f, y0_); }
R(wise_state_get_pos_ned) { wise_vec3 v; S(wise_state_get_pos_ned(NULL, &v), WISE_E_NULL); S(wise_state_get_pos_ned(f->state, NULL), WISE_E_NULL); }
R(wise_state_set_vel_body) { KEEP; S(wise_state_set_vel_body(NULL, (wise_vec3){0, 0, 0}), WISE_E_NULL); S(wise_state_set_vel_body(f->state, (wise_vec3){0, 0, NAN}), WISE_E_NONFINITE); same_state(f, y0_); }
R(wise_state_get_vel_body) { wise_vec3 v; S(wise_state_get_vel_body(NULL, &v), WISE_E_NULL); S(wise_state_get_vel_body(f->state, NULL), WISE_E_NULL); }
R(wise_state_get_vel_ned) { wise_vec3 v; S(wise_state_get_vel_ned(NULL, &v), WISE_E_NULL); S(wise_state_get_vel_ned(f->state, NULL), WISE_E_NULL); }
R(wise_state_set_rates_body) { KEEP; S(wise_state_set_rates_body(NULL, (wise_vec3){0, 0, 0}), WISE_E_NULL); S(wise_state_set_rates_body(f->state, (wise_vec3){-INFINITY, 0, 0}), WISE_E_NONFINITE); same_state(f, y0_); }
R(wise_state_get_rates_body) { wise_vec3 v; S(wise_state_get_rates_body(NULL, &v), WISE_E_NULL); S(wise_state_get_rates_body(f->state, NULL), WISE_E_NULL); }
R(wise_state_set_quat)
{
    KEEP;
    S(wise_state_set_quat(NULL, (wise_quat){1, 0, 0, 0}), WISE_E_NULL);
    S(wise_state_set_quat(f->state, (wise_quat){NAN, 0, 0, 0}), WISE_E_NONFINITE);
    S(wise_state_set_quat(f->state, (wise_quat){0, 0, 0, 0}), WISE_E_RANGE);
    same_state(f, y0_);
    assert_ok(wise_state_set_quat(f->state, (wise_quat){TINY, 0, 0, 0})); /* a denormal is still an attitude */
    assert_ok(wise_state_set_quat(f->state, (wise_quat){1, 0, 0, 0}));
}
R(wise_state_get_quat) { wise_quat q; S(wise_state_get_quat(NULL, &q), WISE_E_NULL); S(wise_state_get_quat(f->state, NULL), WISE_E_NULL); }
R(wise_state_set_euler) { KEEP; S(wise_state_set_euler(NULL, (wise_euler){0, 0, 0}), WISE_E_NULL); S(wise_state_set_euler(f->state, (wise_euler){0, NAN, 0}), WISE_E_NONFINITE); same_state(f, y0_); }
R(wise_state_get_euler) { wise_euler e; S(wise_state_get_euler(NULL, &e), WISE_E_NULL); S(wise_state_get_euler(f->state, NULL), WISE_E_NULL); }
R(wise_state_get_dcm) { wise_mat3 m; S(wise_state_get_dcm(NULL, &m), WISE_E_NULL); S(wise_state_get_dcm(f->state, NULL), WISE_E_NULL); }
R(wise_state_set_mass) { KEEP; S(wise_state_set_mass(NULL, 1), WISE_E_NULL); S(wise_state_set_mass(f->state, NAN), WISE_E_NONFINITE); S(wise_state_set_mass(f->state, 0), WISE_E_MASS); S(wise_state_set_mass(f->state, -TINY), WISE_E_MASS); same_state(f, y0_); }
R(wise_state_get_mass) { double m; S(wise_state_get_mass(NULL, &m), WISE_E_NULL); S(wise_state_get_mass(f->state, NULL), WISE_E_NULL); }
R(wise_state_set_controls)
{
    wise_controls keep, now;
    assert_ok(wise_state_get_controls(f->state, &keep));
    S(wise_state_set_controls(NULL, keep), WISE_E_NULL);
    S(wise_state_set_controls(f->state, (wise_controls){NAN, 0, 0, 0}), WISE_E_NONFINITE);
    S(wise_state_set_controls(f->state, (wise_controls){0, 0, 0, 1.5}), WISE_E_RANGE);
    S(wise_state_set_controls(f->state, (wise_controls){BIG, 0, 0, 0.5}), WISE_E_RANGE);
    assert_ok(wise_state_get_controls(f->state, &now));
    assert_memory_equal(&keep, &now, sizeof now);
}
R(wise_state_get_controls) { wise_controls c; S(wise_state_get_controls(NULL, &c), WISE_E_NULL); S(wise_state_get_controls(f->state, NULL), WISE_E_NULL); }
R(wise_state_get_vector) { double v[WISE_STATE_DIM]; S(wise_state_get_vector(NULL, v), WISE_E_NULL); S(wise_state_get_vector(f->state, NULL), WISE_E_NULL); }
R(wise_state_set_vector)
{
    double v[WISE_STATE_DIM];
    KEEP;
    memcpy(v, y0_, sizeof v);
    S(wise_state_set_vector(NULL, v), WISE_E_NULL);
    S(wise_state_set_vector(f->state, NULL), WISE_E_NULL);
    v[3] = NAN; S(wise_state_set_vector(f->state, v), WISE_E_NONFINITE);
    memcpy(v, y0_, sizeof v); v[13] = -1; S(wise_state_set_vector(f->state, v), WISE_E_MASS);
    memcpy(v, y0_, sizeof v); v[9] = v[10] = v[11] = v[12] = 0; S(wise_state_set_vector(f->state, v), WISE_E_RANGE);
    same_state(f, y0_);
}
R(wise_quat_from_euler) { wise_quat q; UNUSED; S(wise_quat_from_euler((wise_euler){0, 0, 0}, NULL), WISE_E_NULL); S(wise_quat_from_euler((wise_euler){INFINITY, 0, 0}, &q), WISE_E_NONFINITE); }
R(wise_euler_from_quat) { wise_euler e; UNUSED; S(wise_euler_from_quat((wise_quat){1, 0, 0, 0}, NULL), WISE_E_NULL); S(wise_euler_from_quat((wise_quat){0, 0, 0, 0}, &e), WISE_E_RANGE); S(wise_euler_from_quat((wise_quat){NAN, 0, 0, 0}, &e), WISE_E_NONFINITE); assert_ok(wise_euler_from_quat((wise_quat){BIG, 0, 0, BIG}, &e)); }
R(wise_dcm_from_quat) { wise_mat3 m; UNUSED; S(wise_dcm_from_quat((wise_quat){1, 0, 0, 0}, NULL), WISE_E_NULL); S(wise_dcm_from_quat((wise_quat){0, 0, 0, 0}, &m), WISE_E_RANGE); }
R(wise_dcm_from_euler) { wise_mat3 m; UNUSED; S(wise_dcm_from_euler((wise_euler){0, 0, 0}, NULL), WISE_E_NULL); S(wise_dcm_from_euler((wise_euler){0, 0, NAN}, &m), WISE_E_NONFINITE); }

/* ---- sim.h ------------------------------------------------------------------------------- */
R(wise_forces_default) { UNUSED; assert_int_equal(wise_forces_default().size, sizeof(wise_forces)); }
R(wise_craft_condition)
{
    wise_condition c = wise_condition_default();
    S(wise_craft_condition(NULL, f->state, &c), WISE_E_NULL);
    S(wise_craft_condition(f->craft, NULL, &c), WISE_E_NULL);
    S(wise_craft_condition(f->craft, f->state, NULL), WISE_E_NULL);
    c.size = sizeof c + 1; S(wise_craft_condition(f->craft, f->state, &c), WISE_E_SIZE);
}
R(wise_craft_forces)
{
    wise_forces o = wise_forces_default();
    S(wise_craft_forces(NULL, f->state, &o), WISE_E_NULL);
    S(wise_craft_forces(f->craft, f->state, NULL), WISE_E_NULL);
    o.size = 0; S(wise_craft_forces(f->craft, f->state, &o), WISE_E_SIZE);
}
R(wise_craft_slot_wrench)
{
    wise_wrench w;
    S(wise_craft_slot_wrench(NULL, f->state, WISE_SLOT_AERO, &w), WISE_E_NULL);
    S(wise_craft_slot_wrench(f->craft, f->state, WISE_SLOT_AERO, NULL), WISE_E_NULL);
    S(wise_craft_slot_wrench(f->craft, f->state, (wise_slot)4, &w), WISE_E_RANGE);
}
R(wise_craft_diagnose) { int s; wise_status st; S(wise_craft_diagnose(NULL, f->state, &s, &st), WISE_E_NULL); S(wise_craft_diagnose(f->craft, f->state, NULL, &st), WISE_E_NULL); S(wise_craft_diagnose(f->craft, f->state, &s, NULL), WISE_E_NULL); }
R(wise_derivatives) { wise_derivative d; S(wise_derivatives(NULL, f->state, &d), WISE_E_NULL); S(wise_derivatives(f->craft, NULL, &d), WISE_E_NULL); S(wise_derivatives(f->craft, f->state, NULL), WISE_E_NULL); }
R(wise_step)
{
    KEEP;
    S(wise_step(NULL, f->state, 0.01), WISE_E_NULL);
    S(wise_step(f->craft, NULL, 0.01), WISE_E_NULL);
    S(wise_step(f->craft, f->state, 0), WISE_E_TIMESTEP);
    S(wise_step(f->craft, f->state, -1), WISE_E_TIMESTEP);
    S(wise_step(f->craft, f->state, NAN), WISE_E_NONFINITE);
    S(wise_step(f->craft, f->state, INFINITY), WISE_E_NONFINITE);
    same_state(f, y0_);
}

/* ---- model.h ----------------------------------------------------------------------------- */
R(wise_model_default) { UNUSED; assert_int_equal(wise_model_default().size, sizeof(wise_model)); }
R(wise_atmosphere_default) { UNUSED; assert_int_equal(wise_atmosphere_default().size, sizeof(wise_atmosphere)); }
R(wise_model_eval)
{
    wise_model m = wise_model_gravity();
    wise_condition c = wise_condition_default();
    wise_wrench w;
    UNUSED;
    S(wise_model_eval(NULL, &c, &w, NULL), WISE_E_NULL);
    S(wise_model_eval(&m, NULL, &w, NULL), WISE_E_NULL);
    S(wise_model_eval(&m, &c, NULL, NULL), WISE_E_NULL);
    c.size = 1; S(wise_model_eval(&m, &c, &w, NULL), WISE_E_SIZE);
}
R(wise_model_added_mass)
{
    wise_model m = wise_model_gravity();
    wise_condition c = wise_condition_default();
    double a[36];
    UNUSED;
    S(wise_model_added_mass(NULL, &c, a), WISE_E_NULL);
    S(wise_model_added_mass(&m, NULL, a), WISE_E_NULL);
    S(wise_model_added_mass(&m, &c, NULL), WISE_E_NULL);
    c.size = 1; S(wise_model_added_mass(&m, &c, a), WISE_E_SIZE); c.size = sizeof c;
    m.size = 1; S(wise_model_added_mass(&m, &c, a), WISE_E_SIZE); m = wise_model_default();
    S(wise_model_added_mass(&m, &c, a), WISE_E_ARGUMENT);
}
R(wise_model_release) { wise_model m = wise_model_default(); UNUSED; wise_model_release(NULL); wise_model_release(&m); }
R(wise_model_gravity) { UNUSED; assert_non_null(wise_model_gravity().wrench); }
R(wise_isa) { wise_air a; UNUSED; S(wise_isa(0, NULL), WISE_E_NULL); S(wise_isa(NAN, &a), WISE_E_NONFINITE); S(wise_isa(20000, &a), WISE_E_RANGE); S(wise_isa(-BIG, &a), WISE_E_RANGE); }
R(wise_atmosphere_isa) { UNUSED; assert_non_null(wise_atmosphere_isa().eval); }
R(wise_atmosphere_sea_level) { UNUSED; assert_non_null(wise_atmosphere_sea_level().eval); }
R(wise_condition_default) { UNUSED; assert_int_equal(wise_condition_default().size, sizeof(wise_condition)); }
R(wise_condition_set_air)
{
    wise_condition c = wise_condition_default();
    UNUSED;
    S(wise_condition_set_air(NULL, 1, 0, 0), WISE_E_NULL);
    S(wise_condition_set_air(&c, NAN, 0, 0), WISE_E_NONFINITE);
    S(wise_condition_set_air(&c, -1, 0, 0), WISE_E_RANGE);
    S(wise_condition_set_air(&c, 10, 4, 0), WISE_E_RANGE);
    c.size = 8; S(wise_condition_set_air(&c, 10, 0, 0), WISE_E_SIZE);
}
R(wise_condition_set_attitude) { wise_condition c = wise_condition_default(); UNUSED; S(wise_condition_set_attitude(NULL, (wise_euler){0, 0, 0}), WISE_E_NULL); S(wise_condition_set_attitude(&c, (wise_euler){NAN, 0, 0}), WISE_E_NONFINITE); }

/* ---- table.h ----------------------------------------------------------------------------- */
R(wise_table_create_1d)
{
    double x[3] = {0, 1, 2}, v[3] = {0, 1, 4}, bad[3] = {0, 0, 1}, nan[3] = {0, NAN, 1};
    wise_table *t = (wise_table *)f;
    S(wise_table_create_1d(NULL, 3, v, WISE_EDGE_CLAMP, &t), WISE_E_NULL);
    S(wise_table_create_1d(x, 3, v, WISE_EDGE_CLAMP, NULL), WISE_E_NULL);
    S(wise_table_create_1d(bad, 3, v, WISE_EDGE_CLAMP, &t), WISE_E_TABLE);
    S(wise_table_create_1d(x, 3, nan, WISE_EDGE_CLAMP, &t), WISE_E_NONFINITE);
    S(wise_table_create_1d(x, 3, v, (wise_edge)9, &t), WISE_E_RANGE);
    S(wise_table_create_1d(x, 1, v, WISE_EDGE_CLAMP, &t), WISE_E_RANGE);
}
R(wise_table_create_2d)
{
    double x[2] = {0, 1}, y[2] = {0, 1}, v[4] = {0, 1, 2, 3};
    wise_table *t;
    UNUSED;
    S(wise_table_create_2d(x, 2, NULL, 2, v, WISE_EDGE_CLAMP, WISE_EDGE_CLAMP, &t), WISE_E_NULL);
    S(wise_table_create_2d(x, 2, y, 2, v, WISE_EDGE_CLAMP, (wise_edge)-3, &t), WISE_E_RANGE);
    v[2] = INFINITY; S(wise_table_create_2d(x, 2, y, 2, v, WISE_EDGE_CLAMP, WISE_EDGE_CLAMP, &t), WISE_E_NONFINITE);
}
R(wise_table_destroy) { UNUSED; wise_table_destroy(NULL); }
R(wise_table_eval) { double v = 7; S(wise_table_eval(NULL, 0, 0, &v), WISE_E_NULL); S(wise_table_eval(f->table, 0, 0, NULL), WISE_E_NULL); S(wise_table_eval(f->table, NAN, 0, &v), WISE_E_NONFINITE); assert_close(v, 7, 0); }
R(wise_table_shape) { size_t a, b; S(wise_table_shape(NULL, &a, &b), WISE_E_NULL); assert_ok(wise_table_shape(f->table, NULL, NULL)); }
R(wise_csv_load) { wise_csv *c = (wise_csv *)f; S(wise_csv_load(NULL, &c, NULL), WISE_E_NULL); S(wise_csv_load("/nonexistent/x.csv", &c, NULL), WISE_E_IO); assert_null(c); S(wise_csv_load("x", NULL, NULL), WISE_E_NULL); }
R(wise_csv_parse)
{
    wise_csv *c = (wise_csv *)f;
    wise_error_info e = wise_error_info_default();
    S(wise_csv_parse(NULL, 0, "x", &c, &e), WISE_E_NULL);
    S(wise_csv_parse("a\n1\n", 4, "x", NULL, &e), WISE_E_NULL);
    S(wise_csv_parse("a,b\n1\n", 6, "x", &c, &e), WISE_E_PARSE); /* ragged */
    assert_null(c);
    assert_int_equal(e.line, 2);
}
R(wise_csv_destroy) { UNUSED; wise_csv_destroy(NULL); }
R(wise_csv_rows) { assert_int_equal(wise_csv_rows(NULL), 0); assert_int_equal(wise_csv_rows(f->csv), 2); }
R(wise_csv_columns) { assert_int_equal(wise_csv_columns(NULL), 0); assert_int_equal(wise_csv_columns(f->csv), 2); }
R(wise_csv_header) { assert_null(wise_csv_header(NULL, 0)); assert_null(wise_csv_header(f->csv, 99)); }
R(wise_csv_cell) { assert_null(wise_csv_cell(NULL, 0, 0)); assert_null(wise_csv_cell(f->csv, 5, 0)); assert_null(wise_csv_cell(f->csv, 0, (size_t)-1)); }
R(wise_csv_line) { assert_int_equal(wise_csv_line(NULL, 0), 0); assert_int_equal(wise_csv_line(f->csv, 99), 0); }
R(wise_csv_directive) { assert_null(wise_csv_directive(NULL, "kind")); assert_null(wise_csv_directive(f->csv, NULL)); assert_null(wise_csv_directive(f->csv, "none")); }
R(wise_csv_number)
{
    double v = 7;
    S(wise_csv_number(NULL, 0, 0, &v, NULL), WISE_E_NULL);
    S(wise_csv_number(f->csv, 0, 0, NULL, NULL), WISE_E_NULL);
    S(wise_csv_number(f->csv, 9, 0, &v, NULL), WISE_E_RANGE);
    assert_close(v, 7, 0);
}
R(wise_csv_record) { double v = 7; S(wise_csv_record(NULL, "m", &v, NULL), WISE_E_NULL); S(wise_csv_record(f->csv, NULL, &v, NULL), WISE_E_NULL); S(wise_csv_record(f->csv, "m", &v, NULL), WISE_E_PARSE); assert_close(v, 7, 0); }
R(wise_table_from_csv) { wise_table *t = (wise_table *)f; S(wise_table_from_csv(NULL, 1, &t, NULL), WISE_E_NULL); S(wise_table_from_csv(f->csv, 1, NULL, NULL), WISE_E_NULL); S(wise_table_from_csv(f->csv, 99, &t, NULL), WISE_E_PARSE); /* no "#! kind" directive */ }
R(wise_table_load_csv) { wise_table *t; UNUSED; S(wise_table_load_csv(NULL, 1, &t, NULL), WISE_E_NULL); S(wise_table_load_csv("/nonexistent.csv", 1, &t, NULL), WISE_E_IO); }
R(wise_unit_scale) { double v; UNUSED; S(wise_unit_scale(NULL, &v), WISE_E_NULL); S(wise_unit_scale("deg", NULL), WISE_E_NULL); S(wise_unit_scale("furlong", &v), WISE_E_ARGUMENT); }

/* ---- aero.h, propulsion.h ---------------------------------------------------------------- */
R(wise_aero_tables_def_default) { UNUSED; assert_int_equal(wise_aero_tables_def_default().size, sizeof(wise_aero_tables_def)); }
R(wise_model_aero_tables) { wise_aero_tables_def d = wise_aero_tables_def_default(); wise_model m; UNUSED; S(wise_model_aero_tables(NULL, &m), WISE_E_NULL); S(wise_model_aero_tables(&d, NULL), WISE_E_NULL); d.size = 1; S(wise_model_aero_tables(&d, &m), WISE_E_SIZE); }
R(wise_propeller_def_default) { UNUSED; assert_int_equal(wise_propeller_def_default().size, sizeof(wise_propeller_def)); }
R(wise_model_propeller) { wise_propeller_def d = wise_propeller_def_default(); wise_model m; UNUSED; S(wise_model_propeller(NULL, &m), WISE_E_NULL); S(wise_model_propeller(&d, NULL), WISE_E_NULL); d.size = 1; S(wise_model_propeller(&d, &m), WISE_E_SIZE); }

/* ---- hull.h, hydro.h --------------------------------------------------------------------- */
R(wise_immersion_default) { UNUSED; assert_int_equal(wise_immersion_default().size, sizeof(wise_immersion)); }
R(wise_hull_create_mesh)
{
    double v[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
    int t[12] = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3}, bad[12] = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 9};
    wise_hull *h = (wise_hull *)f;
    S(wise_hull_create_mesh(NULL, 4, t, NULL, 4, &h), WISE_E_NULL);
    S(wise_hull_create_mesh(v, 4, t, NULL, 4, NULL), WISE_E_NULL);
    S(wise_hull_create_mesh(v, 4, bad, NULL, 4, &h), WISE_E_RANGE);
    S(wise_hull_create_mesh(v, 4, t, NULL, 3, &h), WISE_E_RANGE);
    v[4] = NAN; S(wise_hull_create_mesh(v, 4, t, NULL, 4, &h), WISE_E_NONFINITE);
    assert_null(h);
}
R(wise_hull_destroy) { UNUSED; wise_hull_destroy(NULL); }
R(wise_hull_volume) { UNUSED; S(wise_hull_volume(NULL, NULL, NULL), WISE_E_NULL); assert_ok(wise_hull_volume(f->hull, NULL, NULL)); }
R(wise_hull_mesh_size) { size_t a, b; S(wise_hull_mesh_size(NULL, &a, &b), WISE_E_NULL); S(wise_hull_mesh_size(f->hull, NULL, &b), WISE_E_NULL); }
R(wise_hull_get_mesh) { double v[3]; int t[3]; S(wise_hull_get_mesh(NULL, v, 1, t, NULL, 1), WISE_E_NULL); S(wise_hull_get_mesh(f->hull, v, 1, t, NULL, 1), WISE_E_RANGE); S(wise_hull_get_mesh(f->hull, NULL, 1, t, NULL, 1), WISE_E_NULL); }
R(wise_hull_immersion)
{
    wise_immersion im = wise_immersion_default();
    wise_mat3 I = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}, N = I;
    N.m[1][1] = NAN;
    S(wise_hull_immersion(NULL, (wise_vec3){0, 0, 0}, &I, &im), WISE_E_NULL);
    S(wise_hull_immersion(f->hull, (wise_vec3){0, 0, 0}, NULL, &im), WISE_E_NULL);
    S(wise_hull_immersion(f->hull, (wise_vec3){0, 0, 0}, &I, NULL), WISE_E_NULL);
    S(wise_hull_immersion(f->hull, (wise_vec3){0, 0, NAN}, &I, &im), WISE_E_NONFINITE);
    S(wise_hull_immersion(f->hull, (wise_vec3){0, 0, 0}, &N, &im), WISE_E_NONFINITE);
    S(wise_hull_immersion(f->hull, (wise_vec3){0, 0, -BIG}, &I, &im), WISE_E_RANGE);
    im.size = sizeof im + 8; S(wise_hull_immersion(f->hull, (wise_vec3){0, 0, 0}, &I, &im), WISE_E_SIZE);
}
R(wise_hull_float)
{
    double a, t;
    S(wise_hull_float(NULL, 3200, 1000, &a, &t), WISE_E_NULL);
    S(wise_hull_float(f->hull, 3200, 1000, NULL, &t), WISE_E_NULL);
    S(wise_hull_float(f->hull, NAN, 1000, &a, &t), WISE_E_NONFINITE);
    S(wise_hull_float(f->hull, -1, 1000, &a, &t), WISE_E_RANGE);
    S(wise_hull_float(f->hull, BIG, 1000, &a, &t), WISE_E_RANGE); /* more than the whole volume carries */
}
R(wise_stepped_hull_def_default) { UNUSED; assert_int_equal(wise_stepped_hull_def_default().size, sizeof(wise_stepped_hull_def)); }
R(wise_hull_create_stepped)
{
    wise_stepped_hull_def d = wise_stepped_hull_def_default();
    wise_hull *h = (wise_hull *)f;
    S(wise_hull_create_stepped(NULL, &h), WISE_E_NULL);
    assert_null(h);
    S(wise_hull_create_stepped(&d, NULL), WISE_E_NULL);
    d.beam = NAN; S(wise_hull_create_stepped(&d, &h), WISE_E_NONFINITE);
    d = wise_stepped_hull_def_default(); d.beam = -1; S(wise_hull_create_stepped(&d, &h), WISE_E_RANGE);
    d = wise_stepped_hull_def_default(); d.size = 2; S(wise_hull_create_stepped(&d, &h), WISE_E_SIZE);
}
R(wise_schoenherr_cf) { double v; UNUSED; S(wise_schoenherr_cf(1e6, NULL), WISE_E_NULL); S(wise_schoenherr_cf(NAN, &v), WISE_E_NONFINITE); S(wise_schoenherr_cf(-1, &v), WISE_E_RANGE); S(wise_schoenherr_cf(TINY, &v), WISE_E_RANGE); }
R(wise_savitsky_cl0) { double v; UNUSED; S(wise_savitsky_cl0(0.1, 1, 1, NULL), WISE_E_NULL); S(wise_savitsky_cl0(INFINITY, 1, 1, &v), WISE_E_NONFINITE); S(wise_savitsky_cl0(0.1, 1, 0, &v), WISE_E_RANGE); }
R(wise_savitsky_clbeta) { double v; UNUSED; S(wise_savitsky_clbeta(0.1, 0.3, NULL), WISE_E_NULL); S(wise_savitsky_clbeta(NAN, 0.3, &v), WISE_E_NONFINITE); S(wise_savitsky_clbeta(-1, 0.3, &v), WISE_E_RANGE); }
R(wise_savitsky_cl0_from_clbeta) { double v; UNUSED; S(wise_savitsky_cl0_from_clbeta(0.1, 0.3, NULL), WISE_E_NULL); S(wise_savitsky_cl0_from_clbeta(0.1, NAN, &v), WISE_E_NONFINITE); S(wise_savitsky_cl0_from_clbeta(-1, 0.3, &v), WISE_E_RANGE); }
R(wise_savitsky_lambda) { double v; UNUSED; S(wise_savitsky_lambda(0.1, 0.05, 2, NULL), WISE_E_NULL); S(wise_savitsky_lambda(0.1, NAN, 2, &v), WISE_E_NONFINITE); S(wise_savitsky_lambda(0.1, 0, 2, &v), WISE_E_RANGE); }
R(wise_savitsky_centre) { double v; UNUSED; S(wise_savitsky_centre(1, 2, NULL), WISE_E_NULL); S(wise_savitsky_centre(NAN, 2, &v), WISE_E_NONFINITE); S(wise_savitsky_centre(0, 2, &v), WISE_E_RANGE); }
R(wise_planing_case_default) { UNUSED; assert_int_equal(wise_planing_case_default().size, sizeof(wise_planing_case)); }
R(wise_planing_result_default) { UNUSED; assert_int_equal(wise_planing_result_default().size, sizeof(wise_planing_result)); }
R(wise_planing_equilibrium)
{
    wise_planing_case c = wise_planing_case_default();
    wise_planing_result r = wise_planing_result_default();
    UNUSED;
    S(wise_planing_equilibrium(NULL, &r), WISE_E_NULL);
    S(wise_planing_equilibrium(&c, NULL), WISE_E_NULL);
    c.size = 3; S(wise_planing_equilibrium(&c, &r), WISE_E_SIZE);
}
R(wise_hull_immersion_on)
{
    wise_immersion im = wise_immersion_default();
    wise_mat3 C = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    wise_water w;
    wise_vec3 p = {0, 0, 0};
    UNUSED;
    memset(&w, 0, sizeof w);
    w.normal.z = -1;
    S(wise_hull_immersion_on(NULL, p, &C, &w, &im), WISE_E_NULL);
    S(wise_hull_immersion_on(f->hull, p, NULL, &w, &im), WISE_E_NULL);
    S(wise_hull_immersion_on(f->hull, p, &C, NULL, &im), WISE_E_NULL);
    S(wise_hull_immersion_on(f->hull, p, &C, &w, NULL), WISE_E_NULL);
    p.z = NAN; S(wise_hull_immersion_on(f->hull, p, &C, &w, &im), WISE_E_NONFINITE); p.z = 0;
    w.elevation = INFINITY; S(wise_hull_immersion_on(f->hull, p, &C, &w, &im), WISE_E_NONFINITE); w.elevation = 0;
    w.normal.x = 1; S(wise_hull_immersion_on(f->hull, p, &C, &w, &im), WISE_E_RANGE); w.normal.x = 0;
    p.z = BIG; S(wise_hull_immersion_on(f->hull, p, &C, &w, &im), WISE_E_RANGE); p.z = 0;
    im.size = 1; S(wise_hull_immersion_on(f->hull, p, &C, &w, &im), WISE_E_SIZE);
}
R(wise_wave_resistance)
{
    double r;
    UNUSED;
    S(wise_wave_resistance(5, 8, 2, 1000, 1000, 9.8, NULL), WISE_E_NULL);
    S(wise_wave_resistance(NAN, 8, 2, 1000, 1000, 9.8, &r), WISE_E_NONFINITE);
    S(wise_wave_resistance(-1, 8, 2, 1000, 1000, 9.8, &r), WISE_E_RANGE);
    S(wise_wave_resistance(5, 0, 2, 1000, 1000, 9.8, &r), WISE_E_RANGE);
    S(wise_wave_resistance(5, 8, BIG, 1000, 1000, 9.8, &r), WISE_E_RANGE);
    S(wise_wave_resistance(5, 8, 2, BIG, 1000, 9.8, &r), WISE_E_RANGE);
    S(wise_wave_resistance(TINY, 8, 2, 1000, 1000, 9.8, &r), WISE_E_RANGE);
    S(wise_wave_resistance(0, 8, 2, 1000, 1000, 9.8, &r), WISE_OK);
}
R(wise_planing_general)
{
    wise_planing_case c = wise_planing_case_default();
    wise_planing_result r = wise_planing_result_default();
    UNUSED;
    S(wise_planing_general(NULL, &r), WISE_E_NULL);
    S(wise_planing_general(&c, NULL), WISE_E_NULL);
    c.size = 3; S(wise_planing_general(&c, &r), WISE_E_SIZE); c.size = sizeof c;
    r.size = 1; S(wise_planing_general(&c, &r), WISE_E_SIZE); r.size = sizeof r;
    c.vcg = NAN; S(wise_planing_general(&c, &r), WISE_E_NONFINITE); c.vcg = 0;
    S(wise_planing_general(&c, &r), WISE_E_RANGE); /* all zero: nothing positive */
    c.displacement = BIG; c.lcg = c.beam = c.speed = c.g = c.nu = c.rho_lift = c.rho_drag = 1;
    c.epsilon = 2.0; S(wise_planing_general(&c, &r), WISE_E_RANGE);
}
R(wise_planing_limit_name) { UNUSED; assert_string_equal(wise_planing_limit_name(-5), "unknown"); assert_string_equal(wise_planing_limit_name(0), "none"); }
R(wise_hydro_def_default) { UNUSED; assert_int_equal(wise_hydro_def_default().size, sizeof(wise_hydro_def)); }
R(wise_model_hydro_hull)
{
    wise_hydro_def d = wise_hydro_def_default();
    wise_model m;
    S(wise_model_hydro_hull(NULL, 0, &d, &m), WISE_E_NULL);
    S(wise_model_hydro_hull(f->hull, 0, &d, NULL), WISE_E_NULL);
    d.water_density = NAN; S(wise_model_hydro_hull(f->hull, 0, &d, &m), WISE_E_NONFINITE);
    d = wise_hydro_def_default(); d.size = 5; S(wise_model_hydro_hull(f->hull, 0, &d, &m), WISE_E_SIZE);
}

/* ---- linear.h, trim.h -------------------------------------------------------------------- */
R(wise_linearize) { static double a[144], b[48]; S(wise_linearize(NULL, f->state, a, b), WISE_E_NULL); S(wise_linearize(f->craft, f->state, NULL, b), WISE_E_NULL); S(wise_linearize(f->craft, f->state, a, NULL), WISE_E_NULL); }
R(wise_eigenvalues) { double a[4] = {1, 0, 0, NAN}, re[2], im[2]; UNUSED; S(wise_eigenvalues(NULL, 2, re, im), WISE_E_NULL); S(wise_eigenvalues(a, 2, NULL, im), WISE_E_NULL); S(wise_eigenvalues(a, 2, re, im), WISE_E_NONFINITE); S(wise_eigenvalues(a, 0, re, im), WISE_E_RANGE); }
R(wise_modes) { wise_mode m[WISE_MAX_MODES]; size_t n; S(wise_modes(NULL, f->state, m, &n), WISE_E_NULL); S(wise_modes(f->craft, f->state, NULL, &n), WISE_E_NULL); S(wise_modes(f->craft, f->state, m, NULL), WISE_E_NULL); }
R(wise_mode_name) { UNUSED; assert_non_null(wise_mode_name(-5)); assert_non_null(wise_mode_name(1000)); }
R(wise_trim_limit_name) { UNUSED; assert_string_equal(wise_trim_limit_name(-1), "unknown"); assert_string_equal(wise_trim_limit_name(99), "unknown"); assert_string_equal(wise_trim_limit_name(WISE_TRIM_LIMIT_POWER), "power"); assert_string_equal(wise_trim_limit_name(WISE_TRIM_LIMIT_NONE), "none"); }
R(wise_trim_request_default) { UNUSED; assert_int_equal(wise_trim_request_default().size, sizeof(wise_trim_request)); }
R(wise_trim_result_default) { UNUSED; assert_int_equal(wise_trim_result_default().size, sizeof(wise_trim_result)); }
R(wise_trim)
{
    wise_trim_request q = wise_trim_request_default();
    wise_trim_result r = wise_trim_result_default();
    KEEP;
    S(wise_trim(NULL, &q, &r, NULL), WISE_E_NULL);
    S(wise_trim(f->craft, NULL, &r, NULL), WISE_E_NULL);
    S(wise_trim(f->craft, &q, NULL, NULL), WISE_E_NULL);
    q.airspeed = INFINITY; S(wise_trim(f->craft, &q, &r, f->state), WISE_E_NONFINITE);
    q = wise_trim_request_default(); q.height = -INFINITY; S(wise_trim(f->craft, &q, &r, f->state), WISE_E_NONFINITE);
    {   /* a craft with no cruise cannot take the request's default (NaN: the craft's cruise) */
        wise_craft *bare = NULL;
        assert_ok(wise_craft_create(NULL, &bare));
        q = wise_trim_request_default(); S(wise_trim(bare, &q, &r, NULL), WISE_E_ARGUMENT);
        q.airspeed = 30; S(wise_trim(bare, &q, &r, NULL), WISE_E_ARGUMENT); /* H still the cruise's */
        wise_craft_destroy(bare);
    }
    q = wise_trim_request_default(); q.kind = 7; S(wise_trim(f->craft, &q, &r, f->state), WISE_E_RANGE);
    q = wise_trim_request_default(); q.airspeed = -40; S(wise_trim(f->craft, &q, &r, f->state), WISE_E_RANGE);
    q = wise_trim_request_default(); q.size = sizeof q + 4; S(wise_trim(f->craft, &q, &r, f->state), WISE_E_SIZE);
    same_state(f, y0_);
}

/* ---- run.h ------------------------------------------------------------------------------- */
R(wise_schedule_create) { UNUSED; S(wise_schedule_create(NULL), WISE_E_NULL); }
R(wise_schedule_destroy) { UNUSED; wise_schedule_destroy(NULL); }
R(wise_schedule_set)
{
    double t[2] = {0, 1}, v[2] = {0, 0.1}, back[2] = {1, 0}, p[2] = {0, 2}, n[2] = {0, NAN};
    S(wise_schedule_set(NULL, 0, t, v, 2, 0), WISE_E_NULL);
    S(wise_schedule_set(f->sched, 0, NULL, v, 2, 0), WISE_E_NULL);
    S(wise_schedule_set(f->sched, 9, t, v, 2, 0), WISE_E_RANGE);
    S(wise_schedule_set(f->sched, 0, t, v, 2, 5), WISE_E_RANGE);
    S(wise_schedule_set(f->sched, 0, back, v, 2, 0), WISE_E_ARGUMENT);
    S(wise_schedule_set(f->sched, WISE_CHANNEL_POWER, t, p, 2, 0), WISE_E_RANGE);
    S(wise_schedule_set(f->sched, 0, t, n, 2, 0), WISE_E_NONFINITE);
    S(wise_schedule_set(f->sched, 0, t, v, 100000, 0), WISE_E_RANGE);
}
R(wise_schedule_eval) { wise_controls b = {0, 0, 0, 0}, o; S(wise_schedule_eval(NULL, 0, &b, &o), WISE_E_NULL); S(wise_schedule_eval(f->sched, 0, NULL, &o), WISE_E_NULL); S(wise_schedule_eval(f->sched, NAN, &b, &o), WISE_E_NONFINITE); }
R(wise_schedule_check) { S(wise_schedule_check(NULL, f->craft, NULL, NULL), WISE_E_NULL); S(wise_schedule_check(f->sched, NULL, NULL, NULL), WISE_E_NULL); }
R(wise_control_law_default) { UNUSED; assert_int_equal(wise_control_law_default().size, sizeof(wise_control_law)); }
R(wise_control_law_release) { UNUSED; wise_control_law_release(NULL); }
R(wise_control_law_update)
{
    wise_control_law l = wise_control_law_default();
    wise_condition c = wise_condition_default();
    wise_controls u = {0, 0, 0, 0}, o;
    UNUSED;
    S(wise_control_law_update(NULL, &c, 0.01, &u, &o), WISE_E_NULL);
    S(wise_control_law_update(&l, NULL, 0.01, &u, &o), WISE_E_NULL);
    S(wise_control_law_update(&l, &c, 0.01, &u, &o), WISE_E_ARGUMENT);
    l.size = 1; S(wise_control_law_update(&l, &c, 0.01, &u, &o), WISE_E_SIZE);
}
R(wise_control_law_reset) { UNUSED; wise_control_law_reset(NULL); }
R(wise_pilot_def_default) { UNUSED; assert_int_equal(wise_pilot_def_default().size, sizeof(wise_pilot_def)); }
R(wise_pilot_create)
{
    wise_pilot_def d = wise_pilot_def_default();
    wise_control_law l;
    UNUSED;
    S(wise_pilot_create(NULL, NULL, &l), WISE_E_NULL);
    S(wise_pilot_create(&d, NULL, NULL), WISE_E_NULL);
    d.rate = 0; S(wise_pilot_create(&d, NULL, &l), WISE_E_RANGE);
    d = wise_pilot_def_default(); d.bank_kp = NAN; S(wise_pilot_create(&d, NULL, &l), WISE_E_NONFINITE);
    d = wise_pilot_def_default(); d.size = 7; S(wise_pilot_create(&d, NULL, &l), WISE_E_SIZE);
}
R(wise_sink_default) { UNUSED; assert_int_equal(wise_sink_default().size, sizeof(wise_sink)); }
R(wise_sink_finish) { wise_sink s = wise_sink_default(); UNUSED; assert_ok(wise_sink_finish(NULL)); assert_ok(wise_sink_finish(&s)); }
R(wise_record_state)
{
    wise_record r;
    memset(&r, 0, sizeof r);
    r.size = sizeof r;
    S(wise_record_state(NULL, f->state, &r), WISE_E_NULL);
    S(wise_record_state(f->craft, f->state, NULL), WISE_E_NULL);
    r.size = 4; S(wise_record_state(f->craft, f->state, &r), WISE_E_SIZE);
}
R(wise_sink_csv) { wise_sink s; UNUSED; S(wise_sink_csv(NULL, 0, &s), WISE_E_NULL); S(wise_sink_csv("x.csv", 0, NULL), WISE_E_NULL); S(wise_sink_csv("", 0, &s), WISE_E_ARGUMENT); S(wise_sink_csv("/nonexistent-dir/x.csv", 1, &s), WISE_E_IO); }
R(wise_sink_close) { UNUSED; wise_sink_close(NULL); }
R(wise_run_def_default) { UNUSED; assert_int_equal(wise_run_def_default().size, sizeof(wise_run_def)); }
R(wise_run_result_default) { UNUSED; assert_int_equal(wise_run_result_default().size, sizeof(wise_run_result)); assert_int_equal(wise_run_result_default().source, WISE_SOURCE_NONE); }
R(wise_run_describe)
{
    wise_run_result r = wise_run_result_default();
    char b[64];
    UNUSED;
    S(wise_run_describe(WISE_OK, NULL, b, sizeof b), WISE_E_NULL);
    S(wise_run_describe(WISE_OK, &r, NULL, sizeof b), WISE_E_NULL);
    S(wise_run_describe(WISE_OK, &r, b, 0), WISE_E_ARGUMENT);
    r.size = sizeof r + 8; S(wise_run_describe(WISE_OK, &r, b, sizeof b), WISE_E_SIZE);
    r.size = 8; S(wise_run_describe(WISE_OK, &r, b, sizeof b), WISE_E_SIZE);
    r = wise_run_result_default(); r.source = 12345; r.source_status = -999;
    S(wise_run_describe(-12345, &r, b, sizeof b), WISE_OK); assert_true(strlen(b) < sizeof b);
    r.steps = -5; r.t_end = NAN; r.fail_time = INFINITY;
    S(wise_run_describe(WISE_E_MODEL, &r, b, 1), WISE_OK); assert_string_equal(b, "");
}
R(wise_run)
{
    wise_run_def d = wise_run_def_default();
    wise_run_result r = wise_run_result_default();
    KEEP;
    d.t_end = 1;
    S(wise_run(NULL, f->state, &d, &r), WISE_E_NULL);
    S(wise_run(f->craft, f->state, NULL, &r), WISE_E_NULL);
    S(wise_run(f->craft, f->state, &d, NULL), WISE_E_NULL);
    d.dt = NAN; S(wise_run(f->craft, f->state, &d, &r), WISE_E_NONFINITE);
    d = wise_run_def_default(); d.t_end = -1; S(wise_run(f->craft, f->state, &d, &r), WISE_E_RANGE);
    d = wise_run_def_default(); d.t_end = 1; d.integrator = 5; S(wise_run(f->craft, f->state, &d, &r), WISE_E_RANGE);
    d = wise_run_def_default(); d.t_end = 1; d.nevents = 99; S(wise_run(f->craft, f->state, &d, &r), WISE_E_RANGE);
    d = wise_run_def_default(); d.t_end = 1; d.size = sizeof d + 8; S(wise_run(f->craft, f->state, &d, &r), WISE_E_SIZE);
    same_state(f, y0_);
}

/* ---- scenario.h, scene.h ----------------------------------------------------------------- */
R(wise_scenario_load) { wise_scenario *s = (wise_scenario *)f; S(wise_scenario_load(NULL, &s, NULL), WISE_E_NULL); S(wise_scenario_load("/nonexistent.scn", &s, NULL), WISE_E_IO); assert_null(s); }
R(wise_scenario_parse) { wise_scenario *s; UNUSED; S(wise_scenario_parse(NULL, 0, "x", &s, NULL), WISE_E_NULL); S(wise_scenario_parse("[nope]\n", 7, "x", &s, NULL), WISE_E_PARSE); S(wise_scenario_parse("a", 1, "x", NULL, NULL), WISE_E_NULL); }
static const char study_text[] = "[study]\nscenario = cruise\nruns = 3\nseed = 1\n[set]\nrun.end = 1\n"
                                 "craft.mass = ${m}\n[parameters]\nm = uniform 3000 3400\n";
R(wise_study_load)
{
    wise_study *s = (wise_study *)f;
    wise_error_info e = wise_error_info_default();
    UNUSED;
    S(wise_study_load(NULL, &s, NULL), WISE_E_NULL);
    S(wise_study_load("x", NULL, NULL), WISE_E_NULL);
    S(wise_study_load("/nonexistent/x.study", &s, &e), WISE_E_IO);
    assert_null(s);
}
R(wise_study_parse)
{
    wise_study *s = NULL;
    wise_error_info e = wise_error_info_default();
    UNUSED;
    S(wise_study_parse(NULL, 0, "x", &s, NULL), WISE_E_NULL);
    S(wise_study_parse(study_text, strlen(study_text), NULL, &s, NULL), WISE_E_NULL);
    S(wise_study_parse("[nope]\n", 7, "x", &s, &e), WISE_E_PARSE);
    assert_int_equal(e.line, 1);
    S(wise_study_parse(study_text, strlen(study_text), "x", &s, NULL), WISE_OK);
    wise_study_destroy(s);
}
R(wise_study_destroy) { UNUSED; wise_study_destroy(NULL); }
R(wise_study_runs) { UNUSED; assert_int_equal(wise_study_runs(NULL), 0); }
R(wise_study_param_count) { UNUSED; assert_int_equal(wise_study_param_count(NULL), 0); }
R(wise_study_param_name)
{
    wise_study *s = NULL;
    UNUSED;
    assert_null(wise_study_param_name(NULL, 0));
    S(wise_study_parse(study_text, strlen(study_text), "x", &s, NULL), WISE_OK);
    assert_string_equal(wise_study_param_name(s, 0), "m");
    assert_null(wise_study_param_name(s, 1));
    wise_study_destroy(s);
}
R(wise_study_point)
{
    wise_study *s = NULL;
    double v[1];
    UNUSED;
    S(wise_study_point(NULL, 0, v), WISE_E_NULL);
    S(wise_study_parse(study_text, strlen(study_text), "x", &s, NULL), WISE_OK);
    S(wise_study_point(s, 0, NULL), WISE_E_NULL);
    S(wise_study_point(s, 3, v), WISE_E_RANGE);
    S(wise_study_point(s, 2, v), WISE_OK);
    assert_true(v[0] >= 3000 && v[0] <= 3400);
    wise_study_destroy(s);
}
R(wise_study_figures)
{
    wise_study *s = NULL;
    wise_summary sum = wise_summary_default();
    UNUSED;
    S(wise_study_figures(NULL, &sum), WISE_E_NULL);
    S(wise_study_parse(study_text, strlen(study_text), "x", &s, NULL), WISE_OK);
    S(wise_study_figures(s, NULL), WISE_E_NULL);
    sum.size = 3;
    S(wise_study_figures(s, &sum), WISE_E_SIZE);
    sum = wise_summary_default();
    S(wise_study_figures(s, &sum), WISE_OK);
    assert_true(sum.count > 0 && strcmp(sum.line[0].label, "end time") == 0 && isnan(sum.line[0].value));
    wise_study_destroy(s);
}
R(wise_study_run)
{
    wise_study *s = NULL;
    wise_summary sum = wise_summary_default();
    UNUSED;
    S(wise_study_run(NULL, 0, NULL, &sum), WISE_E_NULL);
    S(wise_study_parse(study_text, strlen(study_text), "x", &s, NULL), WISE_OK);
    S(wise_study_run(s, 0, NULL, NULL), WISE_E_NULL);
    S(wise_study_run(s, 99, NULL, &sum), WISE_E_RANGE);
    sum.size = 3;
    S(wise_study_run(s, 0, NULL, &sum), WISE_E_SIZE);
    wise_study_destroy(s);
}
R(wise_study_batch)
{
    wise_study *s = NULL;
    wise_summary sum[3];
    UNUSED;
    S(wise_study_batch(NULL, 0, 1, NULL, sum), WISE_E_NULL);
    S(wise_study_parse(study_text, strlen(study_text), "x", &s, NULL), WISE_OK);
    S(wise_study_batch(s, 0, 1, NULL, NULL), WISE_E_NULL);
    S(wise_study_batch(s, 2, 2, NULL, sum), WISE_E_RANGE);
    S(wise_study_batch(s, (size_t)-1, 2, NULL, sum), WISE_E_RANGE);
    sum[0] = wise_summary_default();
    sum[1].size = 0;
    S(wise_study_batch(s, 0, 2, NULL, sum), WISE_E_SIZE);
    S(wise_study_batch(s, 0, 0, NULL, NULL), WISE_OK);
    wise_study_destroy(s);
}
R(wise_scenario_parse_set)
{
    wise_scenario *s = NULL;
    wise_error_info e = wise_error_info_default();
    const char *ok[1] = {"run.end=2"}, *bad[1] = {"end=2"}, *twice[2] = {"run.end=2", "run.end=3"},
               *range[1] = {"run.end=-1"}, *none[1] = {NULL};
    const char *t = "[run]\nend = 5\n";
    UNUSED;
    S(wise_scenario_parse_set(NULL, 0, "x", ok, 1, &s, NULL), WISE_E_NULL);
    S(wise_scenario_parse_set(t, strlen(t), "x", NULL, 1, &s, NULL), WISE_E_NULL);
    S(wise_scenario_parse_set(t, strlen(t), "x", none, 1, &s, NULL), WISE_E_PARSE);
    S(wise_scenario_parse_set(t, strlen(t), "x", bad, 1, &s, &e), WISE_E_PARSE);
    assert_null(s);
    S(wise_scenario_parse_set(t, strlen(t), "x", twice, 2, &s, &e), WISE_E_PARSE);
    S(wise_scenario_parse_set(t, strlen(t), "x", range, 1, &s, &e), WISE_E_PARSE);
    assert_int_equal(e.line, 0);
    assert_non_null(strstr(e.message, "run.end=-1: "));
    S(wise_scenario_parse_set(t, strlen(t), "x", ok, 1, &s, &e), WISE_OK);
    wise_scenario_destroy(s);
}
R(wise_scenario_builtin) { wise_scenario *s; UNUSED; S(wise_scenario_builtin(NULL, &s), WISE_E_NULL); S(wise_scenario_builtin("nonesuch", &s), WISE_E_ARGUMENT); S(wise_scenario_builtin("cruise", NULL), WISE_E_NULL); }
R(wise_scenario_builtin_name) { UNUSED; assert_null(wise_scenario_builtin_name(1000)); assert_null(wise_scenario_builtin_name((size_t)-1)); }
R(wise_scenario_builtin_text) { UNUSED; assert_null(wise_scenario_builtin_text(NULL)); assert_null(wise_scenario_builtin_text("nonesuch")); assert_non_null(strstr(wise_scenario_builtin_text("cruise"), "[initial]")); }
R(wise_scenario_destroy) { UNUSED; wise_scenario_destroy(NULL); }
R(wise_scenario_name) { assert_non_null(wise_scenario_name(NULL)); assert_string_equal(wise_scenario_name(f->sc), "cruise"); }
R(wise_scenario_title) { assert_non_null(wise_scenario_title(NULL)); assert_non_null(wise_scenario_title(f->sc)); }
R(wise_scenario_info_default) { UNUSED; assert_int_equal(wise_scenario_info_default().size, sizeof(wise_scenario_info)); }
R(wise_scenario_get_info) { wise_scenario_info i = wise_scenario_info_default(); S(wise_scenario_get_info(NULL, &i), WISE_E_NULL); S(wise_scenario_get_info(f->sc, NULL), WISE_E_NULL); i.size = 0; S(wise_scenario_get_info(f->sc, &i), WISE_E_SIZE); }
R(wise_scenario_setup) { wise_craft *c; wise_state *s; S(wise_scenario_setup(NULL, &c, &s), WISE_E_NULL); S(wise_scenario_setup(f->sc, &c, NULL), WISE_E_NULL); }
R(wise_scenario_schedule) { S(wise_scenario_schedule(NULL, NULL), WISE_E_NULL); S(wise_scenario_schedule(f->sc, NULL), WISE_E_NULL); }
R(wise_scenario_pilot) { wise_pilot_def p = wise_pilot_def_default(); S(wise_scenario_pilot(NULL, &p), WISE_E_NULL); p.size = sizeof p * 2; S(wise_scenario_pilot(f->sc, &p), WISE_E_SIZE); }
R(wise_summary_default) { UNUSED; assert_int_equal(wise_summary_default().size, sizeof(wise_summary)); }
R(wise_summary_get) { wise_summary s = wise_summary_default(); double v; UNUSED; S(wise_summary_get(NULL, "x", &v), WISE_E_NULL); S(wise_summary_get(&s, NULL, &v), WISE_E_NULL); S(wise_summary_get(&s, "nothing", &v), WISE_E_ARGUMENT); }
R(wise_summary_find)
{
    wise_summary s = wise_summary_default();
    size_t i;
    UNUSED;
    S(wise_summary_find(NULL, "x", &i), WISE_E_NULL);
    S(wise_summary_find(&s, NULL, &i), WISE_E_NULL);
    S(wise_summary_find(&s, "x", NULL), WISE_E_NULL);
    S(wise_summary_find(&s, "nothing", &i), WISE_E_ARGUMENT);
    s.size = offsetof(wise_summary, key);
    S(wise_summary_find(&s, "nothing", &i), WISE_E_SIZE);
}
R(wise_summary_value)
{
    wise_summary s = wise_summary_default();
    double v = 7.0;
    UNUSED;
    S(wise_summary_value(NULL, "x", &v), WISE_E_NULL);
    S(wise_summary_value(&s, NULL, &v), WISE_E_NULL);
    S(wise_summary_value(&s, "x", NULL), WISE_E_NULL);
    S(wise_summary_value(&s, "nothing", &v), WISE_E_ARGUMENT);
    assert_true(v == 7.0);
}
R(wise_scenario_run)
{
    wise_summary s = wise_summary_default();
    S(wise_scenario_run(NULL, NULL, 0, NULL, &s), WISE_E_NULL);
    S(wise_scenario_run(f->sc, NULL, 0, NULL, NULL), WISE_E_NULL);
    s.size = 1; S(wise_scenario_run(f->sc, NULL, 0, NULL, &s), WISE_E_SIZE);
}
R(wise_sink_x3d) { wise_sink s; UNUSED; S(wise_sink_x3d(NULL, 0, &s), WISE_E_NULL); S(wise_sink_x3d("x.x3d", 0, NULL), WISE_E_NULL); S(wise_sink_x3d("", 1, &s), WISE_E_ARGUMENT); }

/* ---- net.h ------------------------------------------------------------------------------- */
R(wise_geo_origin_default) { UNUSED; assert_int_equal(wise_geo_origin_default().size, sizeof(wise_geo_origin)); }
R(wise_geo_from_ned)
{
    wise_geo_origin o = wise_geo_origin_default();
    double a, b, c;
    UNUSED;
    S(wise_geo_from_ned(NULL, (wise_vec3){0, 0, 0}, &a, &b, &c), WISE_E_NULL);
    S(wise_geo_from_ned(&o, (wise_vec3){0, 0, 0}, NULL, &b, &c), WISE_E_NULL);
    S(wise_geo_from_ned(&o, (wise_vec3){NAN, 0, 0}, &a, &b, &c), WISE_E_NONFINITE);
    o.latitude = INFINITY; S(wise_geo_from_ned(&o, (wise_vec3){0, 0, 0}, &a, &b, &c), WISE_E_NONFINITE);
    o = wise_geo_origin_default(); o.size = 1; S(wise_geo_from_ned(&o, (wise_vec3){0, 0, 0}, &a, &b, &c), WISE_E_SIZE);
}
R(wise_fg_fdm_encode)
{
    wise_record r;
    wise_geo_origin o = wise_geo_origin_default();
    unsigned char b[WISE_FG_FDM_SIZE];
    memset(&r, 0, sizeof r);
    r.size = sizeof r;
    assert_ok(wise_record_state(f->craft, f->state, &r));
    S(wise_fg_fdm_encode(NULL, &o, NULL, 0, b), WISE_E_NULL);
    S(wise_fg_fdm_encode(&r, NULL, NULL, 0, b), WISE_E_NULL);
    S(wise_fg_fdm_encode(&r, &o, NULL, 0, NULL), WISE_E_NULL);
    S(wise_fg_fdm_encode(&r, &o, NULL, NAN, b), WISE_E_NONFINITE);
    r.mass = 0; S(wise_fg_fdm_encode(&r, &o, NULL, 0, b), WISE_E_RANGE);
}
R(wise_fg_controls_default) { UNUSED; assert_int_equal(wise_fg_controls_default().size, sizeof(wise_fg_controls)); }
R(wise_fg_ctrls_decode) { unsigned char b[WISE_FG_CTRLS_SIZE] = {0}; wise_fg_controls c = wise_fg_controls_default(); UNUSED; S(wise_fg_ctrls_decode(NULL, 744, &c), WISE_E_NULL); S(wise_fg_ctrls_decode(b, 744, NULL), WISE_E_NULL); S(wise_fg_ctrls_decode(b, 744, &c), WISE_E_PARSE); S(wise_fg_ctrls_decode(b, 0, &c), WISE_E_PARSE); }
R(wise_fg_controls_map) { wise_fg_controls c = wise_fg_controls_default(); wise_control_limits l = {0}; wise_controls u; UNUSED; S(wise_fg_controls_map(NULL, &l, &u), WISE_E_NULL); S(wise_fg_controls_map(&c, NULL, &u), WISE_E_NULL); S(wise_fg_controls_map(&c, &l, NULL), WISE_E_NULL); c.size = 0; S(wise_fg_controls_map(&c, &l, &u), WISE_E_SIZE); }
R(wise_sink_fgfs) { wise_sink s; UNUSED; S(wise_sink_fgfs(NULL, 1, 1, NULL, NULL, &s), WISE_E_NULL); S(wise_sink_fgfs("127.0.0.1", 70000, 1, NULL, NULL, &s), WISE_E_RANGE); S(wise_sink_fgfs("127.0.0.1", 5500, NAN, NULL, NULL, &s), WISE_E_RANGE); S(wise_sink_fgfs("127.0.0.1", 5500, 1, NULL, NULL, NULL), WISE_E_NULL); }
R(wise_sink_fgfs_craft)
{
    wise_sink s;
    S(wise_sink_fgfs_craft("127.0.0.1", 5500, 1, NULL, NULL, &s), WISE_E_NULL);
    S(wise_sink_fgfs_craft(NULL, 5500, 1, NULL, f->craft, &s), WISE_E_NULL);
    S(wise_sink_fgfs_craft("127.0.0.1", 0, 1, NULL, f->craft, &s), WISE_E_RANGE);
}
R(wise_fg_fdm_encode_engine)
{
    wise_record r;
    wise_geo_origin o = wise_geo_origin_default();
    unsigned char b[WISE_FG_FDM_SIZE];
    UNUSED;
    memset(&r, 0, sizeof r);
    r.size = sizeof r;
    r.mass = 1;
    S(wise_fg_fdm_encode_engine(NULL, &o, NULL, 100, 0, b), WISE_E_NULL);
    S(wise_fg_fdm_encode_engine(&r, &o, NULL, NAN, 0, b), WISE_E_NONFINITE);
    S(wise_fg_fdm_encode_engine(&r, &o, NULL, -1, 0, b), WISE_E_RANGE);
}
R(wise_scenario_craft) { assert_string_equal(wise_scenario_craft(NULL), ""); assert_string_equal(wise_scenario_craft(f->sc), "wise8"); }
R(wise_sink_x3d_craft) { wise_sink s; UNUSED; S(wise_sink_x3d_craft(NULL, 0, NULL, &s), WISE_E_NULL); S(wise_sink_x3d_craft("x.x3d", 0, NULL, NULL), WISE_E_NULL); }

/* ---- wise8.h ----------------------------------------------------------------------------- */
R(wise_wise8_options_default) { UNUSED; assert_int_equal(wise_wise8_options_default().size, sizeof(wise_wise8_options)); }
R(wise_wise8_create)
{
    wise_wise8_options o = wise_wise8_options_default();
    wise_craft *c = (wise_craft *)f;
    S(wise_wise8_create(NULL, NULL), WISE_E_NULL);
    o.thrust = 9; S(wise_wise8_create(&o, &c), WISE_E_ARGUMENT); assert_null(c);
    o = wise_wise8_options_default(); o.hydro = -1; S(wise_wise8_create(&o, &c), WISE_E_ARGUMENT);
    o = wise_wise8_options_default(); o.size = 1; S(wise_wise8_create(&o, &c), WISE_E_SIZE);
}
R(wise_wise8_craft_def) { wise_craft_def d = wise_craft_def_default(); UNUSED; S(wise_wise8_craft_def(NULL), WISE_E_NULL); d.size = 0; S(wise_wise8_craft_def(&d), WISE_E_SIZE); }
R(wise_wise8_aero) { wise_model m; UNUSED; S(wise_wise8_aero(0, NULL), WISE_E_NULL); S(wise_wise8_aero(77, &m), WISE_E_ARGUMENT); }
R(wise_wise8_derivatives) { UNUSED; S(wise_wise8_derivatives(NULL), WISE_E_NULL); }
R(wise_wise8_propulsion) { wise_model m; UNUSED; S(wise_wise8_propulsion(0, NULL), WISE_E_NULL); S(wise_wise8_propulsion(-4, &m), WISE_E_ARGUMENT); }
R(wise_wise8_propeller_def) { wise_propeller_def d = wise_propeller_def_default(); wise_table *a, *b; UNUSED; S(wise_wise8_propeller_def(0, NULL, &a, &b), WISE_E_NULL); S(wise_wise8_propeller_def(9, &d, &a, &b), WISE_E_ARGUMENT); }
R(wise_wise8_hull_def) { wise_stepped_hull_def d = wise_stepped_hull_def_default(); UNUSED; S(wise_wise8_hull_def(NULL), WISE_E_NULL); d.size = 1; S(wise_wise8_hull_def(&d), WISE_E_SIZE); }
R(wise_wise8_hull) { UNUSED; S(wise_wise8_hull(NULL), WISE_E_NULL); }
R(wise_wise8_hydro_def) { wise_hydro_def d = wise_hydro_def_default(); UNUSED; S(wise_wise8_hydro_def(NULL), WISE_E_NULL); d.size = 1; S(wise_wise8_hydro_def(&d), WISE_E_SIZE); }
R(wise_wise8_hydro) { wise_model m; UNUSED; S(wise_wise8_hydro(0, NULL, NULL), WISE_E_NULL); S(wise_wise8_hydro(WISE_WISE8_HYDRO_NONE, NULL, &m), WISE_E_ARGUMENT); S(wise_wise8_hydro(42, NULL, &m), WISE_E_ARGUMENT); }
R(wise_wise8_table) { wise_table *t; UNUSED; S(wise_wise8_table(NULL, &t), WISE_E_NULL); S(wise_wise8_table("aero_cl", NULL), WISE_E_NULL); S(wise_wise8_table("aero_nonesuch", &t), WISE_E_ARGUMENT); }
R(wise_wise8_value) { double v; UNUSED; S(wise_wise8_value(NULL, "Ixx", &v), WISE_E_NULL); S(wise_wise8_value("mass_geometry", "Ixx", NULL), WISE_E_NULL); S(wise_wise8_value("mass_geometry", "nonesuch", &v), WISE_E_ARGUMENT); }

/* ---- design.h ---------------------------------------------------------------------------- */
R(wise_model_propellers)
{
    wise_propeller_def d[2];
    wise_model m;
    UNUSED;
    d[0] = d[1] = wise_propeller_def_default();
    S(wise_model_propellers(NULL, 1, &m), WISE_E_NULL);
    S(wise_model_propellers(d, 2, NULL), WISE_E_NULL);
    S(wise_model_propellers(d, 0, &m), WISE_E_RANGE);
    S(wise_model_propellers(d, 17, &m), WISE_E_RANGE);
    d[1].power_max = -1; S(wise_model_propellers(d, 2, &m), WISE_E_RANGE);
    d[1] = wise_propeller_def_default(); d[1].direction.x = NAN; S(wise_model_propellers(d, 2, &m), WISE_E_NONFINITE);
}
R(wise_scenario_set_craft)
{
    wise_error_info e = wise_error_info_default();
    S(wise_scenario_set_craft(NULL, "wise8", &e), WISE_E_NULL);
    S(wise_scenario_set_craft(f->sc, NULL, &e), WISE_E_NULL);
    S(wise_scenario_set_craft(f->sc, "nonesuch", &e), WISE_E_ARGUMENT);
}
R(wise_study_set_craft)
{
    wise_error_info e = wise_error_info_default();
    UNUSED;
    S(wise_study_set_craft(NULL, "wise8", &e), WISE_E_NULL);
}
R(wise_craft_options_default) { UNUSED; assert_int_equal(wise_craft_options_default().size, sizeof(wise_craft_options)); assert_int_equal(wise_craft_options_default().hydro, WISE_OPTION_OWN); }
R(wise_craft_option_set)
{
    wise_craft_options o = wise_craft_options_default();
    UNUSED;
    S(wise_craft_option_set(NULL, "hydro", "hull"), WISE_E_NULL);
    S(wise_craft_option_set(&o, NULL, "hull"), WISE_E_NULL);
    S(wise_craft_option_set(&o, "hydro", NULL), WISE_E_NULL);
    S(wise_craft_option_set(&o, "nonesuch", "hull"), WISE_E_ARGUMENT);
    S(wise_craft_option_set(&o, "hydro", "__proto__"), WISE_E_RANGE);
    assert_int_equal(o.hydro, WISE_OPTION_OWN);
    o.size = 3; S(wise_craft_option_set(&o, "hydro", "hull"), WISE_E_SIZE);
}
R(wise_craft_option_key) { UNUSED; assert_string_equal(wise_craft_option_key(0), "thrust"); assert_null(wise_craft_option_key(1000)); }
R(wise_craft_option_word) { UNUSED; assert_string_equal(wise_craft_option_word("hydro", 0), "hull"); assert_null(wise_craft_option_word("hydro", 99)); assert_null(wise_craft_option_word(NULL, 0)); assert_null(wise_craft_option_word("nonesuch", 0)); }
R(wise_craft_option_help) { UNUSED; assert_non_null(wise_craft_option_help("hydro")); assert_null(wise_craft_option_help(NULL)); assert_null(wise_craft_option_help("x")); }
R(wise_craft_option_get)
{
    wise_craft_options o = wise_craft_options_default();
    UNUSED;
    assert_string_equal(wise_craft_option_get(&o, "hydro"), "own");
    assert_null(wise_craft_option_get(NULL, "hydro"));
    assert_null(wise_craft_option_get(&o, "nonesuch"));
    o.hydro = 77; assert_null(wise_craft_option_get(&o, "hydro"));
}
R(wise_design_load)
{
    wise_design *d = (wise_design *)f;
    wise_error_info e = wise_error_info_default();
    UNUSED;
    S(wise_design_load(NULL, &d, &e), WISE_E_NULL); assert_null(d);
    S(wise_design_load("data/crafts/wise8", NULL, &e), WISE_E_NULL);
    S(wise_design_load("/nonexistent/folder", &d, &e), WISE_E_IO); assert_null(d);
}
R(wise_design_parse)
{
    wise_design *d = (wise_design *)f;
    wise_file files[1] = {{"craft.ini", "[craft]\nname = x\n", 17}};
    wise_file none[1] = {{"other.csv", "", 0}};
    UNUSED;
    S(wise_design_parse(NULL, 1, "x", &d, NULL), WISE_E_NULL); assert_null(d);
    S(wise_design_parse(files, 1, "x", NULL, NULL), WISE_E_NULL);
    S(wise_design_parse(none, 1, "x", &d, NULL), WISE_E_IO);
    S(wise_design_parse(files, 1, "x", &d, NULL), WISE_E_PARSE); assert_null(d);
}
R(wise_design_builtin)
{
    wise_design *d = (wise_design *)f;
    UNUSED;
    S(wise_design_builtin(NULL, &d), WISE_E_NULL);
    S(wise_design_builtin("wise8", NULL), WISE_E_NULL);
    S(wise_design_builtin("nonesuch", &d), WISE_E_ARGUMENT); assert_null(d);
}
R(wise_design_builtin_name) { UNUSED; assert_string_equal(wise_design_builtin_name(0), "wise8"); assert_null(wise_design_builtin_name(1000)); }
R(wise_design_builtin_file) { UNUSED; assert_null(wise_design_builtin_file(NULL, 0)); assert_null(wise_design_builtin_file("wise8", 100000)); assert_non_null(wise_design_builtin_file("wise8", 0)); }
R(wise_design_open)
{
    wise_design *d = (wise_design *)f;
    wise_error_info e = wise_error_info_default();
    UNUSED;
    S(wise_design_open(NULL, &d, &e), WISE_E_NULL);
    S(wise_design_open("wise8", NULL, &e), WISE_E_NULL);
    S(wise_design_open("nonesuch", &d, &e), WISE_E_ARGUMENT); assert_null(d);
}
R(wise_design_destroy) { UNUSED; wise_design_destroy(NULL); }
R(wise_design_name) { UNUSED; assert_string_equal(wise_design_name(NULL), ""); }
R(wise_design_title) { UNUSED; assert_string_equal(wise_design_title(NULL), ""); }
R(wise_design_file) { UNUSED; assert_null(wise_design_file(NULL, 0)); }
R(wise_design_build)
{
    wise_design *d;
    wise_craft *c = (wise_craft *)f;
    wise_craft_options o = wise_craft_options_default();
    UNUSED;
    assert_ok(wise_design_builtin("wise8", &d));
    S(wise_design_build(NULL, NULL, &c, NULL), WISE_E_NULL); assert_null(c);
    S(wise_design_build(d, NULL, NULL, NULL), WISE_E_NULL);
    o.size = 2; S(wise_design_build(d, &o, &c, NULL), WISE_E_SIZE); assert_null(c);
    o = wise_craft_options_default(); o.hydro = 9; S(wise_design_build(d, &o, &c, NULL), WISE_E_ARGUMENT);
    o = wise_craft_options_default(); o.thrust = -7; S(wise_design_build(d, &o, &c, NULL), WISE_E_ARGUMENT);
    wise_design_destroy(d);
}
R(wise_design_craft_def)
{
    wise_design *d;
    wise_craft_def c = wise_craft_def_default();
    UNUSED;
    assert_ok(wise_design_builtin("wise8", &d));
    S(wise_design_craft_def(NULL, &c), WISE_E_NULL);
    S(wise_design_craft_def(d, NULL), WISE_E_NULL);
    c.size = 1; S(wise_design_craft_def(d, &c), WISE_E_SIZE);
    wise_design_destroy(d);
}
R(wise_design_stepped_hull)
{
    wise_design *d;
    wise_stepped_hull_def h = wise_stepped_hull_def_default();
    UNUSED;
    assert_ok(wise_design_builtin("wise8", &d));
    S(wise_design_stepped_hull(NULL, &h), WISE_E_NULL);
    S(wise_design_stepped_hull(d, NULL), WISE_E_NULL);
    h.size = 1; S(wise_design_stepped_hull(d, &h), WISE_E_SIZE);
    wise_design_destroy(d);
}
R(wise_craft_load)
{
    wise_craft *c = (wise_craft *)f;
    UNUSED;
    S(wise_craft_load(NULL, NULL, &c, NULL), WISE_E_NULL); assert_null(c);
    S(wise_craft_load("wise8", NULL, NULL, NULL), WISE_E_NULL);
    S(wise_craft_load("nonesuch", NULL, &c, NULL), WISE_E_ARGUMENT); assert_null(c);
}
R(wise_craft_info_default) { UNUSED; assert_int_equal(wise_craft_info_default().size, sizeof(wise_craft_info)); }
R(wise_craft_get_info)
{
    wise_craft_info i = wise_craft_info_default();
    S(wise_craft_get_info(NULL, &i), WISE_E_NULL);
    S(wise_craft_get_info(f->craft, NULL), WISE_E_NULL);
    i.size = 1; S(wise_craft_get_info(f->craft, &i), WISE_E_SIZE);
}
R(wise_engine_info_default) { UNUSED; assert_int_equal(wise_engine_info_default().size, sizeof(wise_engine_info)); }
R(wise_craft_get_engine)
{
    wise_engine_info i = wise_engine_info_default();
    S(wise_craft_get_engine(NULL, 0, &i), WISE_E_NULL);
    S(wise_craft_get_engine(f->craft, 0, NULL), WISE_E_NULL);
    S(wise_craft_get_engine(f->craft, 99, &i), WISE_E_RANGE);
    i.size = 1; S(wise_craft_get_engine(f->craft, 0, &i), WISE_E_SIZE);
}
R(wise_part_default) { UNUSED; assert_int_equal(wise_part_default().size, sizeof(wise_part)); assert_int_equal(wise_part_default().control, -1); }
R(wise_craft_get_part)
{
    wise_part p = wise_part_default();
    S(wise_craft_get_part(NULL, 0, &p), WISE_E_NULL);
    S(wise_craft_get_part(f->craft, 0, NULL), WISE_E_NULL);
    S(wise_craft_get_part(f->craft, 999, &p), WISE_E_RANGE);
    p.size = 1; S(wise_craft_get_part(f->craft, 0, &p), WISE_E_SIZE);
}
R(wise_craft_get_part_mesh)
{
    double v[3];
    int t[3];
    S(wise_craft_get_part_mesh(NULL, 0, v, 1, t, 1), WISE_E_NULL);
    S(wise_craft_get_part_mesh(f->craft, 0, NULL, 1, t, 1), WISE_E_NULL);
    S(wise_craft_get_part_mesh(f->craft, 999, v, 1, t, 1), WISE_E_RANGE);
}
R(wise_craft_pilot_def)
{
    wise_pilot_def p = wise_pilot_def_default();
    S(wise_craft_pilot_def(NULL, &p), WISE_E_NULL);
    S(wise_craft_pilot_def(f->craft, NULL), WISE_E_NULL);
    p.size = 1; S(wise_craft_pilot_def(f->craft, &p), WISE_E_SIZE);
}

/* ---- env.h ------------------------------------------------------------------------------- */
R(wise_sea_def_default) { UNUSED; assert_int_equal(wise_sea_def_default().size, sizeof(wise_sea_def)); }
R(wise_sea_create)
{
    wise_sea_def d = wise_sea_def_default();
    wise_sea s;
    UNUSED;
    S(wise_sea_create(NULL, &s), WISE_E_NULL);
    S(wise_sea_create(&d, NULL), WISE_E_NULL);
    d.size = 3; S(wise_sea_create(&d, &s), WISE_E_SIZE); d.size = sizeof d;
    d.kind = WISE_SEA_JONSWAP;
    d.height = NAN; S(wise_sea_create(&d, &s), WISE_E_NONFINITE);
    d.height = BIG; S(wise_sea_create(&d, &s), WISE_E_RANGE);
    d.height = 6.0; S(wise_sea_create(&d, &s), WISE_E_RANGE); /* 6 m at 5 s: steeper than 1/7 */
    d.height = 1.0; d.period = TINY; S(wise_sea_create(&d, &s), WISE_E_RANGE);
    d.period = 5.0; d.components = 0; S(wise_sea_create(&d, &s), WISE_E_RANGE);
    d.components = 1 << 30; S(wise_sea_create(&d, &s), WISE_E_RANGE);
    d.components = 8; d.gamma = 0.5; S(wise_sea_create(&d, &s), WISE_E_RANGE);
    d.gamma = 3.3; d.spreading = -1; S(wise_sea_create(&d, &s), WISE_E_RANGE);
    d.spreading = 0; d.kind = 99; S(wise_sea_create(&d, &s), WISE_E_RANGE);
    d.kind = WISE_SEA_PM; S(wise_sea_create(&d, &s), WISE_OK); wise_sea_release(&s);
}
R(wise_sea_calm) { UNUSED; assert_null(wise_sea_calm().eval); }
R(wise_sea_eval)
{
    wise_sea s = wise_sea_calm();
    wise_water w;
    UNUSED;
    S(wise_sea_eval(NULL, 0, 0, 0, &w), WISE_E_NULL);
    S(wise_sea_eval(&s, 0, 0, 0, NULL), WISE_E_NULL);
    S(wise_sea_eval(&s, NAN, 0, 0, &w), WISE_E_NONFINITE);
    S(wise_sea_eval(&s, 0, INFINITY, 0, &w), WISE_E_NONFINITE);
    s.size = 1; S(wise_sea_eval(&s, 0, 0, 0, &w), WISE_E_SIZE);
}
R(wise_sea_release) { wise_sea s = wise_sea_calm(); UNUSED; wise_sea_release(NULL); wise_sea_release(&s); }
R(wise_sea_patch_default) { UNUSED; assert_int_equal(wise_sea_patch_default().size, sizeof(wise_sea_patch)); }
R(wise_sea_moments_default) { UNUSED; assert_int_equal(wise_sea_moments_default().size, sizeof(wise_sea_moments)); }
R(wise_sea_eval_patch)
{
    wise_sea s = wise_sea_calm();
    wise_sea_patch p = wise_sea_patch_default();
    wise_sea_moments m = wise_sea_moments_default();
    UNUSED;
    p.ax = p.by = p.length = p.width = 1.0;
    S(wise_sea_eval_patch(NULL, 0, &p, &m), WISE_E_NULL);
    S(wise_sea_eval_patch(&s, 0, NULL, &m), WISE_E_NULL);
    S(wise_sea_eval_patch(&s, 0, &p, NULL), WISE_E_NULL);
    S(wise_sea_eval_patch(&s, NAN, &p, &m), WISE_E_NONFINITE);
    p.x = INFINITY; S(wise_sea_eval_patch(&s, 0, &p, &m), WISE_E_NONFINITE); p.x = 0;
    p.along = 5; S(wise_sea_eval_patch(&s, 0, &p, &m), WISE_E_RANGE); p.along = 2;
    p.across = 0; S(wise_sea_eval_patch(&s, 0, &p, &m), WISE_E_RANGE); p.across = 2;
    p.width = 0; S(wise_sea_eval_patch(&s, 0, &p, &m), WISE_E_RANGE); p.width = 1;
    p.length = -BIG; S(wise_sea_eval_patch(&s, 0, &p, &m), WISE_E_RANGE); p.length = 1;
    p.size = 1; S(wise_sea_eval_patch(&s, 0, &p, &m), WISE_E_SIZE); p.size = sizeof p;
    m.size = sizeof m + 8; S(wise_sea_eval_patch(&s, 0, &p, &m), WISE_E_SIZE); m.size = sizeof m;
    s.size = 1; S(wise_sea_eval_patch(&s, 0, &p, &m), WISE_E_SIZE); s.size = sizeof s;
    S(wise_sea_eval_patch(&s, BIG, &p, &m), WISE_OK);
    assert_true(m.elevation == 0.0 && m.velocity.z == 0.0);
}
R(wise_sea_spectrum)
{
    wise_sea_def d = wise_sea_def_default();
    double v;
    UNUSED;
    d.kind = WISE_SEA_JONSWAP;
    S(wise_sea_spectrum(NULL, 1, &v), WISE_E_NULL);
    S(wise_sea_spectrum(&d, 1, NULL), WISE_E_NULL);
    S(wise_sea_spectrum(&d, NAN, &v), WISE_E_NONFINITE);
    S(wise_sea_spectrum(&d, -1, &v), WISE_E_RANGE);
    d.size = 0; S(wise_sea_spectrum(&d, 1, &v), WISE_E_SIZE);
}
R(wise_wind_def_default) { UNUSED; assert_int_equal(wise_wind_def_default().size, sizeof(wise_wind_def)); }
R(wise_wind_create)
{
    wise_wind_def d = wise_wind_def_default();
    wise_wind w;
    UNUSED;
    S(wise_wind_create(NULL, &w), WISE_E_NULL);
    S(wise_wind_create(&d, NULL), WISE_E_NULL);
    d.size = 3; S(wise_wind_create(&d, &w), WISE_E_SIZE); d.size = sizeof d;
    d.speed = NAN; S(wise_wind_create(&d, &w), WISE_E_NONFINITE);
    d.speed = -1; S(wise_wind_create(&d, &w), WISE_E_RANGE);
    d.speed = BIG; S(wise_wind_create(&d, &w), WISE_E_RANGE);
    d.speed = 5; d.turbulence = 1e9; S(wise_wind_create(&d, &w), WISE_E_RANGE);
    d.turbulence = 5; d.turbulence_speed = 0; S(wise_wind_create(&d, &w), WISE_E_RANGE);
    d.turbulence_speed = 30; d.gust_length = 0; S(wise_wind_create(&d, &w), WISE_E_RANGE);
    d.gust_length = 1; d.gust.x = INFINITY; S(wise_wind_create(&d, &w), WISE_E_NONFINITE);
    d.gust.x = 3; S(wise_wind_create(&d, &w), WISE_OK); wise_wind_release(&w);
}
R(wise_wind_still) { UNUSED; assert_null(wise_wind_still().eval); }
R(wise_wind_eval)
{
    wise_wind w = wise_wind_still();
    wise_vec3 v, p = {0, 0, -2};
    UNUSED;
    S(wise_wind_eval(NULL, 0, p, &v), WISE_E_NULL);
    S(wise_wind_eval(&w, 0, p, NULL), WISE_E_NULL);
    S(wise_wind_eval(&w, NAN, p, &v), WISE_E_NONFINITE);
    p.x = INFINITY; S(wise_wind_eval(&w, 0, p, &v), WISE_E_NONFINITE); p.x = 0;
    w.size = 2; S(wise_wind_eval(&w, 0, p, &v), WISE_E_SIZE);
}
R(wise_wind_release) { wise_wind w = wise_wind_still(); UNUSED; wise_wind_release(NULL); wise_wind_release(&w); }
R(wise_wind_roughness)
{
    wise_wind_def d = wise_wind_def_default();
    double z0;
    UNUSED;
    S(wise_wind_roughness(NULL, &z0), WISE_E_NULL);
    S(wise_wind_roughness(&d, NULL), WISE_E_NULL);
    d.roughness = -1; S(wise_wind_roughness(&d, &z0), WISE_E_RANGE);
    d.roughness = NAN; S(wise_wind_roughness(&d, &z0), WISE_E_NONFINITE);
}
R(wise_wind_spectrum)
{
    wise_wind_def d = wise_wind_def_default();
    double v;
    UNUSED;
    S(wise_wind_spectrum(NULL, 0, 1, &v, NULL), WISE_E_NULL);
    S(wise_wind_spectrum(&d, 0, 1, NULL, NULL), WISE_E_NULL);
    S(wise_wind_spectrum(&d, 3, 1, &v, NULL), WISE_E_RANGE);
    S(wise_wind_spectrum(&d, -1, 1, &v, NULL), WISE_E_RANGE);
    S(wise_wind_spectrum(&d, 0, -1, &v, NULL), WISE_E_RANGE);
    S(wise_wind_spectrum(&d, 0, NAN, &v, NULL), WISE_E_NONFINITE);
}
R(wise_craft_set_sea)
{
    wise_sea s = wise_sea_calm();
    UNUSED;
    S(wise_craft_set_sea(NULL, &s), WISE_E_NULL);
    s.size = 1; S(wise_craft_set_sea(f->craft, &s), WISE_E_SIZE); s.size = sizeof s;
    s.crest = -1; S(wise_craft_set_sea(f->craft, &s), WISE_E_RANGE);
    s.crest = NAN; S(wise_craft_set_sea(f->craft, &s), WISE_E_RANGE);
    S(wise_craft_set_sea(f->craft, NULL), WISE_OK);
}
R(wise_craft_get_sea)
{
    wise_sea s;
    S(wise_craft_get_sea(NULL, &s), WISE_E_NULL);
    S(wise_craft_get_sea(f->craft, NULL), WISE_E_NULL);
    S(wise_craft_get_sea(f->craft, &s), WISE_OK);
    assert_null(s.release);
}
R(wise_craft_set_wind)
{
    wise_wind w = wise_wind_still();
    UNUSED;
    S(wise_craft_set_wind(NULL, &w), WISE_E_NULL);
    w.size = 0; S(wise_craft_set_wind(f->craft, &w), WISE_E_SIZE);
    S(wise_craft_set_wind(f->craft, NULL), WISE_OK);
}
R(wise_condition_on_water)
{
    wise_condition c = wise_condition_default(), o;
    UNUSED;
    S(wise_condition_on_water(NULL, &o), WISE_E_NULL);
    S(wise_condition_on_water(&c, NULL), WISE_E_NULL);
    c.water.elevation = NAN; S(wise_condition_on_water(&c, &o), WISE_E_NONFINITE);
    c.water.elevation = 0; c.water.normal.z = 1; S(wise_condition_on_water(&c, &o), WISE_E_RANGE);
    c.water.normal.z = -2; S(wise_condition_on_water(&c, &o), WISE_E_RANGE);
    c.size = 5; S(wise_condition_on_water(&c, &o), WISE_E_SIZE);
}

#define ROW(name) {#name, m_##name}
/* ---- lattice.h, stability.h ---------------------------------------------------------------- */
static wise_lattice *small_lattice(void)
{
    wise_lattice_def d = wise_lattice_def_default();
    wise_surface_def s = wise_surface_def_default();
    wise_lattice *l = NULL;
    s.nsections = 2;
    s.sections[1].y = 1;
    s.sections[0].chord = s.sections[1].chord = 1;
    s.mirror = 1;
    s.nchord = 2;
    s.nspan = 2;
    d.float_height = 0.5;
    assert_ok(wise_lattice_create(&d, &s, 1, &l, NULL));
    return l;
}
R(wise_surface_def_default) { UNUSED; assert_int_equal(wise_surface_def_default().size, sizeof(wise_surface_def)); }
R(wise_lattice_def_default) { UNUSED; assert_int_equal(wise_lattice_def_default().size, sizeof(wise_lattice_def)); }
R(wise_lattice_condition_default) { UNUSED; assert_int_equal(wise_lattice_condition_default().size, sizeof(wise_lattice_condition)); }
R(wise_lattice_result_default) { UNUSED; assert_int_equal(wise_lattice_result_default().size, sizeof(wise_lattice_result)); }
R(wise_lattice_create)
{
    wise_lattice_def d = wise_lattice_def_default();
    wise_surface_def s = wise_surface_def_default();
    wise_lattice *l = (wise_lattice *)f;
    s.nsections = 2; s.sections[1].y = 1; s.sections[0].chord = s.sections[1].chord = 1;
    S(wise_lattice_create(&d, &s, 1, NULL, NULL), WISE_E_NULL);
    S(wise_lattice_create(NULL, &s, 1, &l, NULL), WISE_E_NULL); assert_null(l);
    S(wise_lattice_create(&d, NULL, 1, &l, NULL), WISE_E_NULL);
    S(wise_lattice_create(&d, &s, 0, &l, NULL), WISE_E_RANGE);
    d.size = sizeof d + 8; S(wise_lattice_create(&d, &s, 1, &l, NULL), WISE_E_SIZE); d = wise_lattice_def_default();
    d.size = 3; S(wise_lattice_create(&d, &s, 1, &l, NULL), WISE_E_SIZE); d = wise_lattice_def_default();
    s.size = sizeof s + 8; S(wise_lattice_create(&d, &s, 1, &l, NULL), WISE_E_SIZE); s.size = sizeof s;
    d.chord = NAN; S(wise_lattice_create(&d, &s, 1, &l, NULL), WISE_E_NONFINITE); d.chord = INFINITY; S(wise_lattice_create(&d, &s, 1, &l, NULL), WISE_E_NONFINITE);
    d.chord = -1; S(wise_lattice_create(&d, &s, 1, &l, NULL), WISE_E_RANGE); d.chord = TINY; S(wise_lattice_create(&d, &s, 1, &l, NULL), WISE_OK); wise_lattice_destroy(l); d.chord = 1;
    s.sections[1].y = BIG; S(wise_lattice_create(&d, &s, 1, &l, NULL), WISE_E_ARGUMENT); s.sections[1].y = 1;
    s.sections[1].twist = NAN; S(wise_lattice_create(&d, &s, 1, &l, NULL), WISE_E_NONFINITE); s.sections[1].twist = 0;
    s.nsections = 1000; S(wise_lattice_create(&d, &s, 1, &l, NULL), WISE_E_RANGE); s.nsections = 2;
    s.nspan = -1; S(wise_lattice_create(&d, &s, 1, &l, NULL), WISE_E_RANGE); s.nspan = 12;
    s.ncontrols = 99; S(wise_lattice_create(&d, &s, 1, &l, NULL), WISE_E_RANGE); s.ncontrols = 1;
    s.controls[0].kind = 77; S(wise_lattice_create(&d, &s, 1, &l, NULL), WISE_E_ARGUMENT); s.ncontrols = 0;
    s.naca = 12345; S(wise_lattice_create(&d, &s, 1, &l, NULL), WISE_E_ARGUMENT); s.naca = 0;
    s.ncamber = 2; s.camber_x[1] = NAN; S(wise_lattice_create(&d, &s, 1, &l, NULL), WISE_E_ARGUMENT); assert_null(l);
}
R(wise_lattice_destroy) { UNUSED; wise_lattice_destroy(NULL); }
R(wise_lattice_panels) { size_t n; wise_lattice *l = small_lattice(); UNUSED; S(wise_lattice_panels(NULL, &n), WISE_E_NULL); S(wise_lattice_panels(l, NULL), WISE_E_NULL); S(wise_lattice_panels(l, &n), WISE_OK); assert_int_equal(n, 8); wise_lattice_destroy(l); }
R(wise_lattice_get_def) { wise_lattice_def d = wise_lattice_def_default(); wise_lattice *l = small_lattice(); UNUSED; S(wise_lattice_get_def(NULL, &d), WISE_E_NULL); S(wise_lattice_get_def(l, NULL), WISE_E_NULL); d.size = 1; S(wise_lattice_get_def(l, &d), WISE_E_SIZE); d.size = sizeof d + 8; S(wise_lattice_get_def(l, &d), WISE_E_SIZE); wise_lattice_destroy(l); }
R(wise_lattice_solve)
{
    wise_lattice *l = small_lattice();
    wise_lattice_condition c = wise_lattice_condition_default();
    wise_lattice_result r = wise_lattice_result_default();
    UNUSED;
    S(wise_lattice_solve(NULL, &c, &r, NULL), WISE_E_NULL); S(wise_lattice_solve(l, NULL, &r, NULL), WISE_E_NULL); S(wise_lattice_solve(l, &c, NULL, NULL), WISE_E_NULL);
    c.size = sizeof c + 8; S(wise_lattice_solve(l, &c, &r, NULL), WISE_E_SIZE); c.size = 1; S(wise_lattice_solve(l, &c, &r, NULL), WISE_E_SIZE); c.size = sizeof c;
    r.size = sizeof r + 8; S(wise_lattice_solve(l, &c, &r, NULL), WISE_E_SIZE); r.size = sizeof r;
    c.alpha = NAN; S(wise_lattice_solve(l, &c, &r, NULL), WISE_E_NONFINITE); c.alpha = INFINITY; S(wise_lattice_solve(l, &c, &r, NULL), WISE_E_NONFINITE);
    c.alpha = BIG; S(wise_lattice_solve(l, &c, &r, NULL), WISE_E_RANGE); c.alpha = TINY; S(wise_lattice_solve(l, &c, &r, NULL), WISE_OK); c.alpha = 0;
    c.free_air = 0; c.height = NAN; S(wise_lattice_solve(l, &c, &r, NULL), WISE_E_NONFINITE); c.height = -BIG; S(wise_lattice_solve(l, &c, &r, NULL), WISE_E_RANGE);
    c.height = BIG; S(wise_lattice_solve(l, &c, &r, NULL), WISE_OK); c.height = 1;
    c.q = 9; S(wise_lattice_solve(l, &c, &r, NULL), WISE_E_RANGE); c.q = 0; c.rudder = -BIG; S(wise_lattice_solve(l, &c, &r, NULL), WISE_E_RANGE);
    wise_lattice_destroy(l);
}
R(wise_lattice_derivatives)
{
    wise_lattice *l = small_lattice();
    wise_aero_derivatives d;
    UNUSED;
    S(wise_lattice_derivatives(NULL, 0, 1, 0, 0, &d, NULL), WISE_E_NULL); S(wise_lattice_derivatives(l, 0, 1, 0, 0, NULL, NULL), WISE_E_NULL);
    S(wise_lattice_derivatives(l, NAN, 1, 0, 0, &d, NULL), WISE_E_NONFINITE); S(wise_lattice_derivatives(l, 0, 1, 0, -3, &d, NULL), WISE_E_RANGE);
    S(wise_lattice_derivatives(l, BIG, 1, 0, 0, &d, NULL), WISE_E_RANGE); S(wise_lattice_derivatives(l, 0, -BIG, 0, 0, &d, NULL), WISE_E_RANGE);
    wise_lattice_destroy(l);
}
R(wise_lattice_tables)
{
    wise_lattice *l = small_lattice();
    wise_table *a = (wise_table *)f, *b = a, *c = a;
    double x[2] = {0, 0.1}, h[2] = {0, 1}, bad[2] = {0, NAN};
    UNUSED;
    S(wise_lattice_tables(NULL, x, 2, h, 2, &a, &b, &c, NULL, NULL, NULL), WISE_E_NULL);
    S(wise_lattice_tables(l, NULL, 2, h, 2, &a, &b, &c, NULL, NULL, NULL), WISE_E_NULL);
    S(wise_lattice_tables(l, x, 2, h, 2, NULL, &b, &c, NULL, NULL, NULL), WISE_E_NULL);
    S(wise_lattice_tables(l, x, 1, h, 2, &a, &b, &c, NULL, NULL, NULL), WISE_E_TABLE); assert_null(a);
    S(wise_lattice_tables(l, bad, 2, h, 2, &a, &b, &c, NULL, NULL, NULL), WISE_E_TABLE);
    S(wise_lattice_tables(l, x, 2, bad, 2, &a, &b, &c, NULL, NULL, NULL), WISE_E_TABLE);
    S(wise_lattice_tables(l, x, (size_t)-1, h, 2, &a, &b, &c, NULL, NULL, NULL), WISE_E_TABLE);
    wise_lattice_destroy(l);
}
R(wise_lattice_load)
{
    wise_lattice *l = (wise_lattice *)f;
    UNUSED;
    S(wise_lattice_load(NULL, &l, NULL), WISE_E_NULL); assert_null(l);
    S(wise_lattice_load("data/crafts/wise8/craft.ini", NULL, NULL), WISE_E_NULL);
    S(wise_lattice_load("", &l, NULL), WISE_E_IO);
    S(wise_lattice_load("data/crafts/wise8/aero_cl.csv", &l, NULL), WISE_E_PARSE); assert_null(l);
}
R(wise_lattice_write_csv)
{
    wise_lattice *l = small_lattice();
    double x[2] = {0, 0.1}, h[2] = {0, 1};
    UNUSED;
    S(wise_lattice_write_csv(NULL, "build", x, 2, h, 2, 0, NULL, NULL), WISE_E_NULL);
    S(wise_lattice_write_csv(l, NULL, x, 2, h, 2, 0, NULL, NULL), WISE_E_NULL);
    S(wise_lattice_write_csv(l, "build/no/such/folder", x, 2, h, 2, 0, NULL, NULL), WISE_E_IO);
    S(wise_lattice_write_csv(l, "build", x, 1, h, 2, 0, NULL, NULL), WISE_E_TABLE);
    wise_lattice_destroy(l);
}
R(wise_design_lattice)
{
    wise_design *d = NULL;
    wise_lattice *l = (wise_lattice *)f;
    UNUSED;
    assert_ok(wise_design_builtin("wise8", &d));
    S(wise_design_lattice(NULL, 40, &l, NULL), WISE_E_NULL); assert_null(l);
    S(wise_design_lattice(d, 40, NULL, NULL), WISE_E_NULL);
    S(wise_design_lattice(d, NAN, &l, NULL), WISE_E_NONFINITE); S(wise_design_lattice(d, -BIG, &l, NULL), WISE_E_RANGE);
    S(wise_design_lattice(d, TINY, &l, NULL), WISE_OK); wise_lattice_destroy(l);
    wise_design_destroy(d);
}
R(wise_height_verdict_name) { UNUSED; assert_string_equal(wise_height_verdict_name(-1), "unknown"); assert_string_equal(wise_height_verdict_name(WISE_HEIGHT_STABLE), "stable"); assert_string_equal(wise_height_verdict_name(99), "unknown"); }
R(wise_height_stability_at)
{
    wise_height_stability p;
    S(wise_height_stability_at(NULL, 40, 0, 1, &p), WISE_E_NULL); S(wise_height_stability_at(f->craft, 40, 0, 1, NULL), WISE_E_NULL);
    S(wise_height_stability_at(f->craft, NAN, 0, 1, &p), WISE_E_NONFINITE); S(wise_height_stability_at(f->craft, -1, 0, 1, &p), WISE_E_RANGE);
    S(wise_height_stability_at(f->craft, BIG, 0, 1, &p), WISE_E_RANGE); S(wise_height_stability_at(f->craft, 40, INFINITY, 1, &p), WISE_E_NONFINITE);
    S(wise_height_stability_at(f->craft, 40, 0, -TINY, &p), WISE_E_RANGE); S(wise_height_stability_at(f->craft, 40, 0, BIG, &p), WISE_OK);
    S(wise_height_stability_at(f->craft, TINY, 0, 1, &p), WISE_E_RANGE);
}
R(wise_height_stability_map)
{
    wise_height_stability p[2];
    double a[1] = {0}, h[2] = {0, 1};
    S(wise_height_stability_map(NULL, 40, a, 1, h, 2, p), WISE_E_NULL); S(wise_height_stability_map(f->craft, 40, NULL, 1, h, 2, p), WISE_E_NULL);
    S(wise_height_stability_map(f->craft, 40, a, 1, h, 2, NULL), WISE_E_NULL); S(wise_height_stability_map(f->craft, 40, a, 0, h, 2, p), WISE_E_RANGE);
    S(wise_height_stability_map(f->craft, 40, a, (size_t)-1, h, 2, p), WISE_E_RANGE); S(wise_height_stability_map(f->craft, NAN, a, 1, h, 2, p), WISE_E_NONFINITE);
}
R(wise_stability_trim_default) { UNUSED; assert_int_equal(wise_stability_trim_default().size, sizeof(wise_stability_trim)); }
R(wise_height_stability_trim)
{
    wise_trim_request q = wise_trim_request_default();
    wise_stability_trim t = wise_stability_trim_default();
    S(wise_height_stability_trim(NULL, &q, &t), WISE_E_NULL); S(wise_height_stability_trim(f->craft, NULL, &t), WISE_E_NULL);
    S(wise_height_stability_trim(f->craft, &q, NULL), WISE_E_NULL);
    t.size = sizeof t + 8; S(wise_height_stability_trim(f->craft, &q, &t), WISE_E_SIZE); t.size = 1; S(wise_height_stability_trim(f->craft, &q, &t), WISE_E_SIZE); t.size = sizeof t;
    q.airspeed = NAN; S(wise_height_stability_trim(f->craft, &q, &t), WISE_E_NONFINITE); q.airspeed = 40;
    q.kind = WISE_TRIM_TURN; S(wise_height_stability_trim(f->craft, &q, &t), WISE_E_ARGUMENT);
}

static const row rows[] = {
    ROW(wise_status_str), ROW(wise_status_name), ROW(wise_version), ROW(wise_version_string), ROW(wise_error_info_default),
    ROW(wise_craft_def_default), ROW(wise_craft_create), ROW(wise_craft_destroy), ROW(wise_craft_get_def),
    ROW(wise_craft_set_def), ROW(wise_craft_set_model), ROW(wise_craft_get_model), ROW(wise_craft_set_atmosphere),
    ROW(wise_craft_mass), ROW(wise_slot_name), ROW(wise_source_name), ROW(wise_state_create), ROW(wise_state_destroy), ROW(wise_state_copy),
    ROW(wise_state_set_time), ROW(wise_state_get_time), ROW(wise_state_set_pos_ned), ROW(wise_state_get_pos_ned),
    ROW(wise_state_set_vel_body), ROW(wise_state_get_vel_body), ROW(wise_state_get_vel_ned), ROW(wise_state_set_rates_body),
    ROW(wise_state_get_rates_body), ROW(wise_state_set_quat), ROW(wise_state_get_quat), ROW(wise_state_set_euler),
    ROW(wise_state_get_euler), ROW(wise_state_get_dcm), ROW(wise_state_set_mass), ROW(wise_state_get_mass),
    ROW(wise_state_set_controls), ROW(wise_state_get_controls), ROW(wise_state_get_vector), ROW(wise_state_set_vector),
    ROW(wise_quat_from_euler), ROW(wise_euler_from_quat), ROW(wise_dcm_from_quat), ROW(wise_dcm_from_euler),
    ROW(wise_forces_default), ROW(wise_craft_condition), ROW(wise_craft_forces), ROW(wise_craft_slot_wrench), ROW(wise_craft_diagnose),
    ROW(wise_derivatives), ROW(wise_step), ROW(wise_model_default), ROW(wise_atmosphere_default), ROW(wise_model_eval),
    ROW(wise_model_release), ROW(wise_model_gravity), ROW(wise_isa), ROW(wise_atmosphere_isa), ROW(wise_atmosphere_sea_level),
    ROW(wise_condition_default), ROW(wise_condition_set_air), ROW(wise_condition_set_attitude), ROW(wise_table_create_1d),
    ROW(wise_table_create_2d), ROW(wise_table_destroy), ROW(wise_table_eval), ROW(wise_table_shape), ROW(wise_csv_load),
    ROW(wise_csv_parse), ROW(wise_csv_destroy), ROW(wise_csv_rows), ROW(wise_csv_columns), ROW(wise_csv_header),
    ROW(wise_csv_cell), ROW(wise_csv_line), ROW(wise_csv_directive), ROW(wise_csv_number), ROW(wise_csv_record),
    ROW(wise_table_from_csv), ROW(wise_table_load_csv), ROW(wise_unit_scale), ROW(wise_aero_tables_def_default),
    ROW(wise_model_aero_tables), ROW(wise_propeller_def_default), ROW(wise_model_propeller), ROW(wise_immersion_default),
    ROW(wise_hull_create_mesh), ROW(wise_hull_destroy), ROW(wise_hull_volume), ROW(wise_hull_mesh_size),
    ROW(wise_hull_get_mesh), ROW(wise_hull_immersion), ROW(wise_hull_float), ROW(wise_stepped_hull_def_default),
    ROW(wise_hull_create_stepped), ROW(wise_schoenherr_cf), ROW(wise_savitsky_cl0), ROW(wise_savitsky_clbeta),
    ROW(wise_savitsky_cl0_from_clbeta), ROW(wise_savitsky_lambda), ROW(wise_savitsky_centre), ROW(wise_planing_case_default),
    ROW(wise_planing_result_default), ROW(wise_planing_equilibrium), ROW(wise_hydro_def_default), ROW(wise_model_hydro_hull),
    ROW(wise_linearize), ROW(wise_eigenvalues), ROW(wise_modes), ROW(wise_mode_name), ROW(wise_trim_limit_name), ROW(wise_trim_request_default),
    ROW(wise_trim_result_default), ROW(wise_trim), ROW(wise_schedule_create), ROW(wise_schedule_destroy),
    ROW(wise_schedule_set), ROW(wise_schedule_eval), ROW(wise_schedule_check), ROW(wise_control_law_default),
    ROW(wise_control_law_release), ROW(wise_control_law_update), ROW(wise_control_law_reset), ROW(wise_pilot_def_default),
    ROW(wise_pilot_create), ROW(wise_sink_default), ROW(wise_sink_finish), ROW(wise_record_state), ROW(wise_sink_csv),
    ROW(wise_sink_close), ROW(wise_run_def_default), ROW(wise_run_result_default), ROW(wise_run_describe), ROW(wise_run), ROW(wise_scenario_load),
    ROW(wise_study_load), ROW(wise_study_parse), ROW(wise_study_destroy), ROW(wise_study_runs),
    ROW(wise_study_param_count), ROW(wise_study_param_name), ROW(wise_study_point), ROW(wise_study_figures), ROW(wise_study_run),
    ROW(wise_study_batch),
    ROW(wise_scenario_parse), ROW(wise_scenario_parse_set), ROW(wise_scenario_builtin), ROW(wise_scenario_builtin_name), ROW(wise_scenario_builtin_text), ROW(wise_scenario_destroy),
    ROW(wise_scenario_name), ROW(wise_scenario_title), ROW(wise_scenario_info_default), ROW(wise_scenario_get_info),
    ROW(wise_scenario_setup), ROW(wise_scenario_schedule), ROW(wise_scenario_pilot), ROW(wise_summary_default),
    ROW(wise_summary_get), ROW(wise_summary_find), ROW(wise_summary_value), ROW(wise_scenario_run), ROW(wise_sink_x3d), ROW(wise_geo_origin_default), ROW(wise_geo_from_ned),
    ROW(wise_fg_fdm_encode), ROW(wise_fg_controls_default), ROW(wise_fg_ctrls_decode), ROW(wise_fg_controls_map),
    ROW(wise_sink_fgfs), ROW(wise_wise8_options_default), ROW(wise_wise8_create), ROW(wise_wise8_craft_def),
    ROW(wise_wise8_aero), ROW(wise_wise8_derivatives), ROW(wise_wise8_propulsion), ROW(wise_wise8_propeller_def),
    ROW(wise_wise8_hull_def), ROW(wise_wise8_hull), ROW(wise_wise8_hydro_def), ROW(wise_wise8_hydro), ROW(wise_wise8_table),
    ROW(wise_wise8_value), ROW(wise_sea_def_default), ROW(wise_sea_create), ROW(wise_sea_calm), ROW(wise_sea_eval),
    ROW(wise_sea_patch_default), ROW(wise_sea_moments_default), ROW(wise_sea_eval_patch),
    ROW(wise_sea_release), ROW(wise_sea_spectrum), ROW(wise_wind_def_default), ROW(wise_wind_create), ROW(wise_wind_still),
    ROW(wise_wind_eval), ROW(wise_wind_release), ROW(wise_wind_roughness), ROW(wise_wind_spectrum), ROW(wise_craft_set_sea), ROW(wise_craft_get_sea),
    ROW(wise_craft_set_wind), ROW(wise_condition_on_water), ROW(wise_model_added_mass), ROW(wise_planing_general), ROW(wise_hull_immersion_on), ROW(wise_wave_resistance),
    ROW(wise_planing_limit_name), ROW(wise_model_propellers), ROW(wise_scenario_set_craft), ROW(wise_study_set_craft), ROW(wise_craft_options_default),
    ROW(wise_craft_option_set), ROW(wise_craft_option_key), ROW(wise_craft_option_word), ROW(wise_craft_option_help),
    ROW(wise_craft_option_get), ROW(wise_design_load), ROW(wise_design_parse), ROW(wise_design_builtin),
    ROW(wise_design_builtin_name), ROW(wise_design_builtin_file), ROW(wise_design_open), ROW(wise_design_destroy),
    ROW(wise_design_name), ROW(wise_design_title), ROW(wise_design_file), ROW(wise_design_build), ROW(wise_craft_load), ROW(wise_design_craft_def), ROW(wise_design_stepped_hull), ROW(wise_sink_fgfs_craft), ROW(wise_fg_fdm_encode_engine), ROW(wise_sink_x3d_craft), ROW(wise_scenario_craft),
    ROW(wise_craft_info_default), ROW(wise_craft_get_info), ROW(wise_engine_info_default), ROW(wise_craft_get_engine),
    ROW(wise_part_default), ROW(wise_craft_get_part), ROW(wise_craft_get_part_mesh), ROW(wise_craft_pilot_def),
    ROW(wise_surface_def_default), ROW(wise_lattice_def_default),
    ROW(wise_lattice_condition_default), ROW(wise_lattice_result_default), ROW(wise_lattice_create), ROW(wise_lattice_destroy),
    ROW(wise_lattice_panels), ROW(wise_lattice_get_def), ROW(wise_lattice_solve), ROW(wise_lattice_derivatives),
    ROW(wise_lattice_tables), ROW(wise_lattice_load), ROW(wise_lattice_write_csv), ROW(wise_design_lattice), ROW(wise_height_verdict_name),
    ROW(wise_height_stability_at), ROW(wise_height_stability_map), ROW(wise_stability_trim_default),
    ROW(wise_height_stability_trim),
};
#define NROWS (sizeof rows / sizeof rows[0])

static void test_every_row(void **unused)
{
    fx f;
    size_t i;
    double x[2] = {0, 1}, v[2] = {0, 2};
    wise_error_info e = wise_error_info_default();
    (void)unused;
    assert_ok(wise_wise8_create(NULL, &f.craft));
    assert_ok(wise_state_create(f.craft, &f.state));
    assert_ok(wise_wise8_hull(&f.hull));
    assert_ok(wise_scenario_builtin("cruise", &f.sc));
    assert_ok(wise_schedule_create(&f.sched));
    assert_ok(wise_csv_parse("x [m],y [m]\n0,1\n1,3\n", 20, "t.csv", &f.csv, &e));
    assert_ok(wise_table_create_1d(x, 2, v, WISE_EDGE_CLAMP, &f.table));
    for (i = 0; i < NROWS; i++) rows[i].fn(&f);
    assert_int_equal(mismatches, 0);
    wise_table_destroy(f.table);
    wise_csv_destroy(f.csv);
    wise_schedule_destroy(f.sched);
    wise_scenario_destroy(f.sc);
    wise_hull_destroy(f.hull);
    wise_state_destroy(f.state);
    wise_craft_destroy(f.craft);
}

/* Every function the headers declare WISE_API has its row, and every row names one. */
static void test_rows_cover_the_headers(void **unused)
{
    static const char *const headers[] = {"aero", "base", "craft", "design", "env", "hull", "hydro", "lattice", "linear",
                                          "model", "net", "propulsion", "run", "scenario", "scene", "sim", "stability",
                                          "state", "study", "table", "trim", "wise", "wise8"};
    char *declared[512];
    size_t nd = 0, i, j, h;
    (void)unused;
    for (h = 0; h < sizeof headers / sizeof headers[0]; h++) {
        char path[128], *text, *p;
        FILE *fp;
        long n;
        snprintf(path, sizeof path, "include/wise/%s.h", headers[h]);
        fp = fopen(path, "rb");
        assert_non_null(fp);
        fseek(fp, 0, SEEK_END);
        n = ftell(fp);
        fseek(fp, 0, SEEK_SET);
        text = malloc((size_t)n + 1);
        assert_int_equal(fread(text, 1, (size_t)n, fp), (size_t)n);
        text[n] = '\0';
        fclose(fp);
        /* A declaration: "WISE_API <type> name(" up to the first '(' after WISE_API. */
        for (p = strstr(text, "\nWISE_API "); p; p = strstr(p + 1, "\nWISE_API ")) {
            char *paren = strchr(p, '('), *q = paren;
            while (q > p && (q[-1] == ' ')) q--;
            {
                char *end = q;
                while (q > p && (isalnum((unsigned char)q[-1]) || q[-1] == '_')) q--;
                assert_true(nd < 512);
                declared[nd] = calloc(1, (size_t)(end - q) + 1);
                memcpy(declared[nd++], q, (size_t)(end - q));
            }
        }
        free(text);
    }
    for (i = 0; i < nd; i++) {
        int found = 0;
        for (j = 0; j < NROWS && !found; j++) found = strcmp(declared[i], rows[j].name) == 0;
        if (!found) fail_msg("%s is declared WISE_API but has no misuse row in tests/test_misuse.c", declared[i]);
    }
    for (j = 0; j < NROWS; j++) {
        int found = 0;
        for (i = 0; i < nd && !found; i++) found = strcmp(declared[i], rows[j].name) == 0;
        if (!found) fail_msg("the row %s names no public function", rows[j].name);
    }
    print_message("  %zu public functions, each with its row\n", nd);
    for (i = 0; i < nd; i++) free(declared[i]);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rows_cover_the_headers),
        cmocka_unit_test(test_every_row),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
