/* Tables, the CSV reader and units: interpolation, edges, and every refusal with its reason. */
#include "testutil.h"
#include <stdlib.h>

static void test_1d_interpolation_and_edges(void **state)
{
    const double x[] = {0, 1, 3}, v[] = {10, 20, 0};
    wise_table *c = NULL, *e = NULL;
    double out;
    size_t nx, ny;
    (void)state;
    assert_ok(wise_table_create_1d(x, 3, v, WISE_EDGE_CLAMP, &c));
    assert_ok(wise_table_create_1d(x, 3, v, WISE_EDGE_EXTRAPOLATE, &e));
    assert_ok(wise_table_eval(c, 1.0, 0, &out)); assert_close(out, 20, 0);
    assert_ok(wise_table_eval(c, 0.25, 0, &out)); assert_close(out, 12.5, 1e-14);
    assert_ok(wise_table_eval(c, 2.0, 0, &out)); assert_close(out, 10, 1e-14);
    assert_ok(wise_table_eval(c, -5.0, 0, &out)); assert_close(out, 10, 0);
    assert_ok(wise_table_eval(c, 9.0, 0, &out)); assert_close(out, 0, 0);
    assert_ok(wise_table_eval(e, -1.0, 0, &out)); assert_close(out, 0, 1e-14);
    assert_ok(wise_table_eval(e, 4.0, 0, &out)); assert_close(out, -10, 1e-14);
    assert_ok(wise_table_shape(e, &nx, &ny));
    assert_int_equal(nx, 3);
    assert_int_equal(ny, 1);
    assert_status(wise_table_eval(e, NAN, 0, &out), WISE_E_NONFINITE);
    wise_table_destroy(c);
    wise_table_destroy(e);
}

static void test_2d_bilinear_and_per_axis_edges(void **state)
{
    const double x[] = {0, 2}, y[] = {0, 1, 3};
    const double v[] = {0, 1, 3, 2, 5, 9}; /* v(x=0,.) = 0 1 3; v(x=2,.) = 2 5 9 */
    wise_table *t = NULL;
    double out;
    (void)state;
    assert_ok(wise_table_create_2d(x, 2, y, 3, v, WISE_EDGE_EXTRAPOLATE, WISE_EDGE_CLAMP, &t));
    assert_ok(wise_table_eval(t, 1.0, 0.5, &out));
    assert_close(out, 0.5 * (0.5 + 3.5), 1e-14);
    assert_ok(wise_table_eval(t, 2.0, 3.0, &out)); assert_close(out, 9, 0);
    assert_ok(wise_table_eval(t, 1.0, 7.0, &out)); assert_close(out, 6, 1e-14);   /* y clamped */
    assert_ok(wise_table_eval(t, 4.0, 1.0, &out)); assert_close(out, 9, 1e-14);   /* x extrapolated */
    assert_ok(wise_table_eval(t, -2.0, -1.0, &out)); assert_close(out, -2, 1e-14);
    assert_status(wise_table_eval(t, 0, NAN, &out), WISE_E_NONFINITE);
    assert_status(wise_table_eval(NULL, 0, 0, &out), WISE_E_NULL);
    wise_table_destroy(t);
}

static void test_table_refusals(void **state)
{
    const double up[] = {0, 1, 2}, flat[] = {0, 1, 1}, v[] = {1, 2, 3, 4, 5, 6, 7, 8, 9};
    const double bad[] = {0, NAN, 2};
    wise_table *t = (wise_table *)&t;
    (void)state;
    assert_status(wise_table_create_1d(flat, 3, v, WISE_EDGE_CLAMP, &t), WISE_E_TABLE);
    assert_null(t);
    assert_status(wise_table_create_1d(up, 1, v, WISE_EDGE_CLAMP, &t), WISE_E_RANGE);
    assert_status(wise_table_create_1d(up, 3, bad, WISE_EDGE_CLAMP, &t), WISE_E_NONFINITE);
    assert_status(wise_table_create_1d(up, 3, v, (wise_edge)5, &t), WISE_E_RANGE);
    assert_status(wise_table_create_1d(NULL, 3, v, WISE_EDGE_CLAMP, &t), WISE_E_NULL);
    assert_status(wise_table_create_2d(up, 3, flat, 3, v, 0, 0, &t), WISE_E_TABLE);
    assert_status(wise_table_create_2d(up, 3, NULL, 3, v, 0, 0, &t), WISE_E_NULL);
    assert_status(wise_table_create_1d(up, 3, v, WISE_EDGE_CLAMP, NULL), WISE_E_NULL);
}

static const char grid_text[] =
    "# a comment\n"
    "#! kind: grid\n"
    "#! rows: alpha [deg] extrapolate\n"
    "#! columns: H [m] clamp\n"
    "#! value: CL [1]\n"
    "alpha \\ H, 0, 1\n"
    "\n"
    "0, 1.0, 0.5\r\n"
    "10, 2.0, 1.5\n";

static void test_csv_grid_to_table(void **state)
{
    wise_csv *c = NULL;
    wise_table *t = NULL;
    wise_error_info e = wise_error_info_default();
    double out;
    (void)state;
    assert_ok(wise_csv_parse(grid_text, sizeof grid_text - 1, "g.csv", &c, &e));
    assert_int_equal(wise_csv_rows(c), 2);
    assert_int_equal(wise_csv_columns(c), 3);
    assert_string_equal(wise_csv_header(c, 0), "alpha \\ H");
    assert_string_equal(wise_csv_cell(c, 1, 2), "1.5");
    assert_int_equal(wise_csv_line(c, 0), 8);
    assert_string_equal(wise_csv_directive(c, "value"), "CL [1]");
    assert_null(wise_csv_directive(c, "nothing"));
    assert_null(wise_csv_cell(c, 2, 0));
    assert_ok(wise_table_from_csv(c, 0, &t, &e));
    /* alpha in deg became rad */
    assert_ok(wise_table_eval(t, 5 * TEST_DEG, 0.5, &out));
    assert_close(out, 0.5 * (0.75 + 1.75), 1e-14);
    assert_ok(wise_table_eval(t, 20 * TEST_DEG, 9.0, &out));
    assert_close(out, 2.5, 1e-13); /* alpha extrapolated, H clamped */
    wise_table_destroy(t);
    wise_csv_destroy(c);
}

/* Parses text that must fail; checks the status, the line and a word of the reason. */
static void refused(const char *text, wise_status want, long line, const char *reason)
{
    wise_csv *c = NULL;
    wise_table *t = NULL;
    wise_error_info e = wise_error_info_default();
    wise_status st = wise_csv_parse(text, strlen(text), "bad.csv", &c, &e);
    if (st == WISE_OK) {
        st = wise_table_from_csv(c, 1, &t, &e);
        wise_csv_destroy(c);
        assert_null(t);
    } else {
        assert_null(c);
    }
    if (st != want) fail_msg("status %s, expected %s (%s)", wise_status_name(st), wise_status_name(want), e.message);
    assert_int_equal(e.line, line);
    assert_string_equal(e.source, "bad.csv");
    if (!strstr(e.message, reason)) fail_msg("message '%s' lacks '%s'", e.message, reason);
}

#define GRID_HEAD "#! kind: grid\n#! rows: a [deg] clamp\n#! columns: H [m] clamp\n#! value: CL [1]\n"

static void test_csv_refusals_say_where_and_why(void **state)
{
    char longline[5000];
    (void)state;
    refused(GRID_HEAD "a,0,1\n0,1,2\n1,2\n", WISE_E_PARSE, 7, "not rectangular");
    refused(GRID_HEAD "a,0,1\n0,1,2\n1,x,2\n", WISE_E_PARSE, 7, "'x' is not a finite number");
    refused(GRID_HEAD "a,0,1\n0,1,2\n1,nan,2\n", WISE_E_PARSE, 7, "not a finite number");
    refused(GRID_HEAD "a,0,1\n0,1,2\n1,inf,2\n", WISE_E_PARSE, 7, "not a finite number");
    refused(GRID_HEAD "a,0,1\n0,1,2\n0,2,2\n", WISE_E_TABLE, 7, "not strictly increasing");
    refused(GRID_HEAD "a,1,0\n0,1,2\n1,2,2\n", WISE_E_TABLE, 0, "column axis is not strictly increasing");
    refused(GRID_HEAD "a,0,z\n0,1,2\n1,2,2\n", WISE_E_PARSE, 0, "must be a value of H");
    refused("#! kind: grid\n#! rows: a [furlong] clamp\n#! columns: H [m] clamp\n#! value: CL [1]\na,0,1\n0,1,2\n1,2,2\n",
            WISE_E_PARSE, 0, "unknown unit 'furlong'");
    refused("#! kind: grid\n#! rows: a [deg] sideways\n#! columns: H [m] clamp\n#! value: CL [1]\na,0,1\n0,1,2\n1,2,2\n",
            WISE_E_PARSE, 0, "clamp or extrapolate");
    refused("#! kind: grid\n#! columns: H [m] clamp\n#! value: CL [1]\na,0,1\n0,1,2\n1,2,2\n", WISE_E_PARSE, 0,
            "'#! rows:' is missing");
    refused("#! kind: grid\n#! kind: grid\n", WISE_E_PARSE, 2, "appears twice");
    refused("#! nonsense\n", WISE_E_PARSE, 1, "key: value");
    refused("# only comments\n", WISE_E_PARSE, 0, "no header");
    refused("a,b\n1,2\n3,4\n", WISE_E_PARSE, 0, "kind: grid");
    refused("#! kind: columns\n#! edge: clamp\nx [m],y\n0,1\n1,2\n", WISE_E_PARSE, 0, "must read 'NAME [UNIT]'");
    refused("#! kind: columns\nx [m],y [m]\n0,1\n1,2\n", WISE_E_PARSE, 0, "edge: clamp|extrapolate");
    memset(longline, 'x', sizeof longline);
    longline[sizeof longline - 1] = '\0';
    refused(longline, WISE_E_LIMIT, 1, "longer than 4096");
    {
        const char nul[] = "a,b\n1\0,2\n";
        wise_csv *c = NULL;
        wise_error_info e = wise_error_info_default();
        assert_status(wise_csv_parse(nul, sizeof nul - 1, "n.csv", &c, &e), WISE_E_PARSE);
        assert_non_null(strstr(e.message, "NUL"));
    }
}

static void test_records_and_units(void **state)
{
    static const char text[] = "#! kind: records\nname,value,unit\nCmde,-0.021141,1/deg\nlT,1.5,m\nP,300,HP\nbad,1,parsec\n";
    wise_csv *c = NULL;
    wise_error_info e = wise_error_info_default();
    double v;
    (void)state;
    assert_ok(wise_csv_parse(text, sizeof text - 1, "r.csv", &c, NULL));
    assert_ok(wise_csv_record(c, "Cmde", &v, &e));
    assert_close(v, -0.021141 * 180 / TEST_PI, 1e-15);
    assert_ok(wise_csv_record(c, "P", &v, &e));
    assert_close(v, 300 * 745.699872, 1e-9);
    assert_status(wise_csv_record(c, "bad", &v, &e), WISE_E_PARSE);
    assert_int_equal(e.line, 6);
    assert_status(wise_csv_record(c, "missing", &v, &e), WISE_E_PARSE);
    assert_non_null(strstr(e.message, "no record named 'missing'"));
    assert_ok(wise_unit_scale("deg", &v));
    assert_close(v, TEST_PI / 180, 1e-17);
    assert_status(wise_unit_scale("cubit", &v), WISE_E_ARGUMENT);
    wise_csv_destroy(c);
}

static void test_load_from_file(void **state)
{
    char path[] = "/tmp/wise-table-XXXXXX";
    int fd = mkstemp(path);
    FILE *f;
    wise_table *t = NULL;
    wise_error_info e = wise_error_info_default();
    double out;
    (void)state;
    assert_true(fd >= 0);
    f = fdopen(fd, "w");
    fputs("#! kind: columns\n#! edge: clamp\npower [fraction], fuel [kg/s], Pav [HP]\n0,0,0\n1,0.03,300\n", f);
    fclose(f);
    assert_ok(wise_table_load_csv(path, 2, &t, &e));
    assert_ok(wise_table_eval(t, 0.5, 0, &out));
    assert_close(out, 150 * 745.699872, 1e-8);
    wise_table_destroy(t);
    remove(path);
    assert_status(wise_table_load_csv(path, 1, &t, &e), WISE_E_IO);
    assert_null(t);
    assert_non_null(strstr(e.message, "cannot open"));
    assert_string_equal(e.source, path);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_1d_interpolation_and_edges),
        cmocka_unit_test(test_2d_bilinear_and_per_axis_edges),
        cmocka_unit_test(test_table_refusals),
        cmocka_unit_test(test_csv_grid_to_table),
        cmocka_unit_test(test_csv_refusals_say_where_and_why),
        cmocka_unit_test(test_records_and_units),
        cmocka_unit_test(test_load_from_file),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
