/* The X3D replay sink: the craft's path and attitude land in the scene in X3D axes (eq. 3-1),
 * and the sink keeps the file rules of every writer in the library. */
#include "testutil.h"
#include <unistd.h>

/* Reads count numbers of the keyValue attribute of the node named def. */
static void key_values(const char *doc, const char *def, double *out, int count)
{
    const char *p = strstr(doc, def);
    char *end;
    int i;
    assert_non_null(p);
    p = strstr(p, "keyValue='");
    assert_non_null(p);
    p += strlen("keyValue='");
    for (i = 0; i < count; i++) {
        while (*p == ' ' || *p == ',') p++;
        out[i] = strtod(p, &end);
        assert_true(end != p);
        p = end;
    }
    assert_int_equal(*p, '\'');
}

/* Rodrigues: v turned by angle about the unit axis. */
static void turn(const double a[4], const double v[3], double out[3])
{
    double c = cos(a[3]), s = sin(a[3]), d = a[0] * v[0] + a[1] * v[1] + a[2] * v[2];
    double x[3] = {a[1] * v[2] - a[2] * v[1], a[2] * v[0] - a[0] * v[2], a[0] * v[1] - a[1] * v[0]};
    int i;
    for (i = 0; i < 3; i++) out[i] = v[i] * c + x[i] * s + a[i] * d * (1 - c);
}

static void temp_path(char *buf, size_t n, const char *tag)
{
    snprintf(buf, n, "/tmp/wise-scene-%ld-%s.x3d", (long)getpid(), tag);
    remove(buf);
}

static void test_axes(void **state)
{
    /* attitudes that exercise each angle alone, all together, and the half-turn branch */
    static const double att[][3] = {{0, 0, 0}, {0, 0, 90}, {0, 20, 0}, {30, 0, 0}, {15, -10, 135}, {-40, 5, 180}, {0, 0, -90}};
    const int n = (int)(sizeof att / sizeof att[0]);
    char path[128], *doc;
    double pos[3 * 7], rot[4 * 7];
    wise_sink sink;
    wise_record r;
    int i, j;
    (void)state;
    temp_path(path, sizeof path, "axes");
    assert_ok(wise_sink_x3d(path, 0, &sink));
    memset(&r, 0, sizeof r);
    r.size = sizeof r;
    for (i = 0; i < n; i++) {
        r.time = 0.5 * i;
        r.pos_ned = tv3(10.0 * i, -3.0 * i, -1.5 - i);
        r.euler = (wise_euler){att[i][0] * TEST_DEG, att[i][1] * TEST_DEG, att[i][2] * TEST_DEG};
        assert_ok(sink.write(sink.ctx, &r));
    }
    wise_sink_close(&sink);
    doc = test_read_file(path, NULL);
    assert_non_null(doc);
    assert_non_null(strstr(doc, "<X3D profile='Interchange' version='3.3'>"));
    assert_non_null(strstr(doc, "</X3D>"));
    assert_non_null(strstr(doc, "cycleInterval='3.000'"));
    key_values(doc, "DEF='path'", pos, 3 * n);
    key_values(doc, "DEF='attitude'", rot, 4 * n);
    for (i = 0; i < n; i++) {
        double ph = att[i][0] * TEST_DEG, th = att[i][1] * TEST_DEG, ps = att[i][2] * TEST_DEG;
        /* the body axes in NED, then in X3D (north, up, east) */
        double nose_ned[3] = {cos(th) * cos(ps), cos(th) * sin(ps), -sin(th)};
        double wing_ned[3] = {cos(ps) * sin(th) * sin(ph) - sin(ps) * cos(ph),
                              sin(ps) * sin(th) * sin(ph) + cos(ps) * cos(ph), cos(th) * sin(ph)};
        double nose_x3d[3] = {nose_ned[0], -nose_ned[2], nose_ned[1]};
        double wing_x3d[3] = {wing_ned[0], -wing_ned[2], wing_ned[1]};
        static const double fwd[3] = {1, 0, 0}, right[3] = {0, 0, 1};
        double got[3];
        assert_close(pos[3 * i + 0], 10.0 * i, 1e-3);
        assert_close(pos[3 * i + 1], 1.5 + i, 1e-3);
        assert_close(pos[3 * i + 2], -3.0 * i, 1e-3);
        assert_close(rot[4 * i + 0] * rot[4 * i + 0] + rot[4 * i + 1] * rot[4 * i + 1] + rot[4 * i + 2] * rot[4 * i + 2],
                     1.0, 1e-4);
        turn(&rot[4 * i], fwd, got);
        for (j = 0; j < 3; j++) assert_close(got[j], nose_x3d[j], 1e-4);
        turn(&rot[4 * i], right, got);
        for (j = 0; j < 3; j++) assert_close(got[j], wing_x3d[j], 1e-4);
    }
    free(doc);
    remove(path);
}

static void test_file_rules(void **state)
{
    char path[128], part[160], *doc;
    wise_sink sink;
    wise_record r;
    FILE *f;
    (void)state;
    assert_status(wise_sink_x3d(NULL, 0, &sink), WISE_E_NULL);
    temp_path(path, sizeof path, "rules");
    assert_status(wise_sink_x3d(path, 0, NULL), WISE_E_NULL);
    /* an existing file is kept */
    f = fopen(path, "w");
    fputs("precious\n", f);
    fclose(f);
    assert_status(wise_sink_x3d(path, 0, &sink), WISE_E_EXISTS);
    doc = test_read_file(path, NULL);
    assert_string_equal(doc, "precious\n");
    free(doc);
    /* a sink closed without records leaves the file as it was, even when allowed to replace it */
    assert_ok(wise_sink_x3d(path, 1, &sink));
    wise_sink_close(&sink);
    doc = test_read_file(path, NULL);
    assert_string_equal(doc, "precious\n");
    free(doc);
    remove(path);
    /* FILE.part (a killed run's leftover) is kept unless replacing was asked for */
    snprintf(part, sizeof part, "%s.part", path);
    f = fopen(part, "w");
    fputs("mine\n", f);
    fclose(f);
    assert_status(wise_sink_x3d(path, 0, &sink), WISE_E_EXISTS);
    assert_status(wise_sink_csv(path, 0, &sink), WISE_E_EXISTS);
    doc = test_read_file(part, NULL);
    assert_string_equal(doc, "mine\n");
    free(doc);
    assert_ok(wise_sink_x3d(path, 1, &sink));
    wise_sink_close(&sink);
    assert_null(fopen(part, "r")); /* replaced, and a sink without records leaves nothing */
    remove(part);
    /* no directory: an I/O error, and nothing left behind */
    assert_status(wise_sink_x3d("/nonexistent-dir/x.x3d", 1, &sink), WISE_E_IO);
    /* the record limit */
    assert_ok(wise_sink_x3d(path, 0, &sink));
    memset(&r, 0, sizeof r);
    r.size = sizeof r;
    {
        long i;
        wise_status st = WISE_OK;
        for (i = 0; i < 200001 && st == WISE_OK; i++) {
            r.time = 0.01 * (double)i;
            st = sink.write(sink.ctx, &r);
        }
        assert_int_equal(i, 200001);
        assert_status(st, WISE_E_LIMIT);
    }
    wise_sink_close(&sink);
    remove(path);
}

/* A whole flight through wise_run: one key per record. */
static void test_flight(void **state)
{
    wise_craft *c = NULL;
    wise_state *s = NULL;
    wise_run_def d = wise_run_def_default();
    wise_run_result res = wise_run_result_default();
    wise_sink sink;
    wise_trim_result tr = wise_trim_result_default();
    wise_trim_request req = wise_trim_request_default();
    char path[128], *doc, *p;
    int keys = 0;
    (void)state;
    assert_ok(wise_wise8_create(NULL, &c));
    assert_ok(wise_state_create(c, &s));
    assert_ok(wise_trim(c, &req, &tr, s));
    temp_path(path, sizeof path, "flight");
    assert_ok(wise_sink_x3d(path, 0, &sink));
    d.t_end = 2.0;
    d.output_rate = 10.0;
    d.sink = &sink;
    assert_ok(wise_run(c, s, &d, &res));
    wise_sink_close(&sink);
    doc = test_read_file(path, NULL);
    assert_non_null(doc);
    p = strstr(doc, "DEF='path' key='");
    assert_non_null(p);
    for (p += strlen("DEF='path' key='"); *p != '\''; p++)
        if (*p != ' ' && (p[-1] == ' ' || p[-1] == '\'')) keys++;
    assert_int_equal(keys, (int)res.records);
    assert_non_null(strstr(doc, "description='cockpit'"));
    free(doc);
    remove(path);
    wise_state_destroy(s);
    wise_craft_destroy(c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_axes),
        cmocka_unit_test(test_file_rules),
        cmocka_unit_test(test_flight),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
