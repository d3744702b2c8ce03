/* A host in a comma-decimal locale (de_DE) reads and writes the same files as anyone: run by
 * make locale-check with the locale generated into build/locale (LOCPATH). */
#include <locale.h>
#include "testutil.h"

static void test_in_german(void **unused)
{
    char buf[64];
    wise_csv *csv;
    wise_scenario *sc;
    wise_error_info err = wise_error_info_default();
    wise_summary sum = wise_summary_default();
    wise_sink k = wise_sink_default();
    wise_record rec = {0};
    double v;
    const char *path = "build/locale/history.csv";
    FILE *f;
    int fields = 1;
    (void)unused;
    assert_non_null(setlocale(LC_ALL, "de_DE.UTF-8"));
    snprintf(buf, sizeof buf, "%.1f", 0.5);
    assert_string_equal(buf, "0,5"); /* the host's locale is in force */

    assert_ok(wise_csv_parse("x [m],y [m]\n0.5,1.25\n", strlen("x [m],y [m]\n0.5,1.25\n"), "t.csv", &csv, &err));
    assert_ok(wise_csv_number(csv, 0, 1, &v, &err));
    assert_close(v, 1.25, 0);
    wise_csv_destroy(csv);

    {
        const char *text = "[run]\nname = de\nend = 0.5\n[initial]\nkind = trim\nspeed = 40.5\nheight = 1.7\n"
                           "[report]\nat = 0.5\n";
        if (wise_scenario_parse(text, strlen(text), "de.scn", &sc, &err) != WISE_OK) fail_msg("%s:%ld: %s", err.source, err.line, err.message);
    }
    assert_ok(wise_scenario_run(sc, NULL, 0, NULL, &sum));
    assert_ok(wise_summary_get(&sum, "V at 0.5 s", &v));
    assert_close(v, 40.5, 1e-3);
    wise_scenario_destroy(sc);
    assert_status(wise_scenario_parse("[run]\nend = 99999\n", strlen("[run]\nend = 99999\n"), "de.scn", &sc, &err), WISE_E_PARSE);
    assert_non_null(strstr(err.message, "outside 0.01 to 3600"));

    rec.size = sizeof rec;
    rec.time = 0.5;
    rec.mass = 3200.25;
    remove(path);
    assert_ok(wise_sink_csv(path, 1, &k));
    assert_ok(k.write(k.ctx, &rec));
    assert_ok(wise_sink_finish(&k));
    f = fopen(path, "r");
    assert_non_null(f);
    {
        char line[4096];
        int c, n;
        assert_non_null(fgets(line, sizeof line, f));
        for (n = 0; line[n]; n++) fields += line[n] == ',';
        n = 1;
        while ((c = fgetc(f)) != EOF && c != '\n') n += c == ',';
        assert_int_equal(n, fields); /* no decimal commas among the field separators */
    }
    fclose(f);
    assert_ok(wise_csv_load(path, &csv, &err));
    assert_ok(wise_csv_number(csv, 0, 20, &v, &err)); /* the mass column */
    assert_close(v, 3200.25, 0);
    wise_csv_destroy(csv);
    remove(path);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_in_german)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
