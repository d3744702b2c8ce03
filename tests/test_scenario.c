/* Scenario files: the reader's refusals, and the thesis' four flights against its figures. */
#include "testutil.h"
#include <stdlib.h>

static void refused(const char *text, long line, const char *reason)
{
    wise_scenario *s = NULL;
    wise_error_info e = wise_error_info_default();
    wise_status st = wise_scenario_parse(text, strlen(text), "bad.scn", &s, &e);
    if (st == WISE_OK) fail_msg("accepted: %s", text);
    assert_null(s);
    assert_string_equal(e.source, "bad.scn");
    if (e.line != line) fail_msg("line %ld, expected %ld (%s)", e.line, line, e.message);
    if (!strstr(e.message, reason)) fail_msg("'%s' lacks '%s'", e.message, reason);
}

static void test_reader_refusals(void **state)
{
    char big[70000], longline[700];
    (void)state;
    refused("[run]\nend = 10\n[nowhere]\n", 3, "unknown section [nowhere]");
    refused("[run]\nspeed = 10\n", 2, "unknown key 'speed' in [run]");
    refused("[run]\nend = ten\n", 2, "needs a number");
    refused("[run]\nend = -1\n", 2, "outside");
    refused("[run]\nintegrator = euler\n", 2, "cannot be 'euler'");
    refused("[run]\nmax_step = 0\n", 2, "outside");
    refused("[run]\nmax_step = 11\n", 2, "outside");
    refused("[run]\nmax_step = long\n", 2, "needs a number");
    refused("end = 10\n", 1, "before any [section]");
    refused("[run]\nend\n", 2, "key = value");
    refused("[schedule]\nelevator = step 0:0 5:1 3:2\n", 2, "must increase");
    refused("[schedule]\npower = step 0:1.5\n", 2, "outside 0 to 1");
    refused("[schedule]\nelevator = jump 0:0\n", 2, "cannot be 'jump'");
    refused("[events]\nlift-off = height 0.72 up\nliftoff = height 1 up\n", 3, "one key 'liftoff'");
    refused("[events]\nend = height 1 up\n", 2, "taken by the run's end time");
    refused("[events]\n--- = height 1 up\n", 2, "needs a letter or a digit");
    refused("[schedule]\nflaps = step 0:0\n", 2, "cannot be 'flaps'");
    refused("[schedule]\nelevator = step 0\n", 2, "TIME:VALUE");
    refused("[pilot]\nbank = 10 from 5 to 2\n", 2, "ends before it starts");
    refused("[pilot]\nbank = 10 until 5\n", 2, "expected 'from' or 'to'");
    refused("[pilot]\nheading = 90\n", 0, "add a bank hold");
    refused("[events]\nsplash = depth 0 down\n", 2, "must read");
    refused("[events]\nsplash = height 0 sideways\n", 2, "cannot be 'sideways'");
    refused("[initial]\nkind = trim\nturn_rate = 0\nspeed = 40\n[report]\nat = 1\n", 0, "needs turn_rate or bank");
    refused("[report]\ntip = 1 2\n", 2, "X Y Z");
    refused("[sea]\nkind = tsunami\n", 2, "cannot be 'tsunami' (calm, airy, jonswap or pm)");
    refused("[sea]\nkind = jonswap\nheight = 3\nperiod = 2\n", 0, "steeper than 1/7 of the 6.2 m wavelength");
    refused("[sea]\ncomponents = 2.5\n", 2, "must be a whole number");
    refused("[sea]\ngamma = 20\n", 2, "outside 1 to 10");
    refused("[sea]\nfetch = 10\n", 2, "unknown key 'fetch' in [sea]");
    refused("[wind]\nturbulence = hurricane\n", 2, "must be none, light, moderate, severe or W20");
    refused("[wind]\ngust = 1 2\n", 2, "NORTH EAST DOWN");
    refused("[wind]\nroughness = rough\n", 2, "must be sea, charnock or a length");
    refused("[wind]\nspeed = 100\n", 2, "outside 0 to 60");
    refused("[craft]\nadded_mass = maybe\n", 2, "'added_mass' cannot be 'maybe' (yes, no)");
    refused("[craft]\nthrust = vp\n[run]\nend = 5\n[craft]\nthrust = esdu\n", 6, "'thrust' in [craft] is already given on line 2");
    refused("[schedule]\nelevator = step 0:0\nelevator = step 0:1\n", 3, "already given on line 2");
    memset(longline, 'x', sizeof longline);
    longline[sizeof longline - 1] = '\0';
    refused(longline, 1, "longer than 512");
    memset(big, '#', sizeof big);
    big[sizeof big - 1] = '\0';
    refused(big, 0, "larger than");
    {
        wise_scenario *s = NULL;
        wise_error_info e = wise_error_info_default();
        assert_status(wise_scenario_load("/nonexistent/x.scn", &s, &e), WISE_E_IO);
        assert_non_null(strstr(e.message, "cannot open"));
        assert_status(wise_scenario_builtin("nosuch", &s), WISE_E_ARGUMENT);
    }
    {
        /* a relative craft folder of a scenario whose folder's path is too long for the reader
         * is refused, not looked for in the current folder (data/crafts/wise8 is there) */
        static const char text[] = "[craft]\nfile = data/crafts/wise8\n";
        char source[400];
        wise_scenario *s = NULL;
        wise_error_info e = wise_error_info_default();
        memset(source, 'a', sizeof source);
        source[0] = '/';
        memcpy(source + sizeof source - 7, "/x.scn", 7);
        assert_status(wise_scenario_parse(text, strlen(text), source, &s, &e), WISE_E_PARSE);
        assert_null(s);
        assert_non_null(strstr(e.message, "relative to the scenario's folder, whose path is longer than 255"));
        assert_int_equal(e.line, 2);
        assert_ok(wise_scenario_parse(text, strlen(text), "x.scn", &s, &e)); /* from here it is found */
        wise_scenario_destroy(s);
    }
}

static void test_builtins_parse(void **state)
{
    size_t i, n = 0;
    const char *name;
    (void)state;
    for (i = 0; (name = wise_scenario_builtin_name(i)) != NULL; i++) {
        wise_scenario *s = NULL;
        assert_ok(wise_scenario_builtin(name, &s));
        assert_string_equal(wise_scenario_name(s), name);
        assert_true(strlen(wise_scenario_title(s)) > 10);
        wise_scenario_destroy(s);
        n++;
    }
    /* the thesis' six flights among them (the other crafts ship theirs too) */
    assert_true(n >= 6);
    {
        static const char *const thesis[] = {"takeoff", "cruise", "turn", "turn-open-loop", "landing", "landing-planing"};
        for (i = 0; i < 6; i++) assert_non_null(wise_scenario_builtin_text(thesis[i]));
    }
}

static wise_summary fly(const char *name)
{
    wise_scenario *s = NULL;
    wise_summary sum = wise_summary_default();
    size_t i;
    assert_ok(wise_scenario_builtin(name, &s));
    assert_ok(wise_scenario_run(s, NULL, 0, NULL, &sum));
    print_message("%s:\n", name);
    for (i = 0; i < sum.count; i++) print_message("  %s: %.4g %s\n", sum.line[i].label, sum.line[i].value, sum.line[i].unit);
    wise_scenario_destroy(s);
    return sum;
}

static double get(const wise_summary *s, const char *label)
{
    double v;
    if (wise_summary_get(s, label, &v) != WISE_OK) fail_msg("no summary line '%s'", label);
    return v;
}

/* Every figure has a key of its own, made of [a-z0-9_], and a lookup by key finds what the
 * lookup by label finds; a summary from an older header, without room for the keys, is filled
 * as far as it goes and has none to look up. */
static void test_summary_keys(void **state)
{
    static const char text[] = "[run]\nend = 2\n[initial]\nkind = trim\nspeed = 40\nheight = 1.7\n"
                               "[events]\nlift-off = height 5 up\nFirst touch = water 100 up\n"
                               "[report]\nat = 1.5\ndrift = yes\nturn = yes\ntip = -1 5.65 0.4\nrest = yes\n";
    static const char *const expected[] = {"end_time", "liftoff_time", "liftoff_distance", "first_touch_time",
                                           "first_touch_distance", "speed_at_1_5", "height_at_1_5",
                                           "distance_at_1_5", "speed_drift", "height_drift", "turn_radius",
                                           "tip_clearance", "end_speed", "end_north", "path_flown", "end_pitch",
                                           "rest_speed", "rest_height", "rest_pitch"};
    wise_scenario *sc = NULL;
    wise_summary sum = wise_summary_default(), old;
    const size_t nold = offsetof(wise_summary, key);
    size_t i, j;
    double a, b;
    (void)state;
    assert_ok(wise_scenario_parse(text, sizeof text - 1, "keys.scn", &sc, NULL));
    assert_ok(wise_scenario_run(sc, NULL, 0, NULL, &sum));
    for (i = 0; i < sum.count; i++) {
        const char *k = sum.key[i];
        if (!*k || strspn(k, "abcdefghijklmnopqrstuvwxyz0123456789_") != strlen(k)) fail_msg("key '%s'", k);
        for (j = 0; j < i; j++)
            if (strcmp(sum.key[j], k) == 0) fail_msg("key '%s' twice", k);
        assert_ok(wise_summary_find(&sum, k, &j));
        assert_int_equal(j, i);
        assert_ok(wise_summary_value(&sum, k, &a));
        assert_ok(wise_summary_get(&sum, sum.line[i].label, &b));
        assert_true(a == b || (isnan(a) && isnan(b)));
    }
    for (i = 0; i < sizeof expected / sizeof expected[0]; i++)
        if (wise_summary_find(&sum, expected[i], &j) != WISE_OK) fail_msg("no key '%s'", expected[i]);
    assert_ok(wise_summary_value(&sum, "liftoff_time", &a));
    assert_true(isnan(a)); /* not reached: the trimmed cruise stays at 1.7 m */
    assert_status(wise_summary_value(&sum, "lift-off (H = 5 m)", &a), WISE_E_ARGUMENT);
    assert_status(wise_summary_find(&sum, NULL, &j), WISE_E_NULL);
    assert_status(wise_summary_value(&sum, "end_time", NULL), WISE_E_NULL);
    /* a caller built before the keys: filled as far as its struct goes, nothing past it */
    memset(&old, 0x5a, sizeof old);
    old.size = nold;
    assert_ok(wise_scenario_run(sc, NULL, 0, NULL, &old));
    assert_int_equal(old.size, nold);
    assert_int_equal(old.count, sum.count);
    assert_true(old.line[0].value == sum.line[0].value);
    for (i = nold; i < sizeof old; i++) assert_int_equal(((unsigned char *)&old)[i], 0x5a);
    assert_status(wise_summary_find(&old, "end_time", &j), WISE_E_SIZE);
    assert_ok(wise_summary_get(&old, "end time", &a));
    wise_scenario_destroy(sc);
}

/* Table 4.1: full power, elevator -12 deg at 25 s: on the water until the step, lift-off
 * (H = 0.72 m) at 26 +- 1.5 s, take-off distance (to H = 1 m) 500 +- 150 m, climbing out
 * (H > 3 m at 31 s). */
static void test_takeoff(void **state)
{
    wise_summary s = fly("takeoff");
    (void)state;
    assert_ok(s.run_status);
    assert_true(get(&s, "H at 25 s") < 0.72);
    assert_true(get(&s, "lift-off (H = 0.72 m)") > 25.0);
    assert_close(get(&s, "lift-off (H = 0.72 m)"), 26.0, 1.5);
    assert_close(get(&s, "take-off distance"), 500.0, 150.0);
    assert_true(get(&s, "H at 31 s") > 3.0);
}

/* RK45's largest step from the file: the shipped cruise (5 s of it) by RK45 takes at least one
 * step per 0.05 s by default, the same steps when the file says 0.05, and fewer when it allows
 * 0.5 s (the cruise is calm: the error allows long steps). */
static long rk45_steps(const char *max_step)
{
    const char *text = wise_scenario_builtin_text("cruise");
    const char *set[4] = {"run.end=5", "run.integrator=rk45", "run.rtol=1e-6", max_step};
    wise_scenario *sc = NULL;
    wise_summary s = wise_summary_default();
    assert_ok(wise_scenario_parse_set(text, strlen(text), "cruise", set, max_step ? 4 : 3, &sc, NULL));
    assert_ok(wise_scenario_run(sc, NULL, 0, NULL, &s));
    assert_ok(s.run_status);
    assert_close(s.t_end, 5.0, 1e-9);
    wise_scenario_destroy(sc);
    return s.steps;
}

static void test_max_step(void **state)
{
    long dflt = rk45_steps(NULL), same = rk45_steps("run.max_step=0.05"), longer = rk45_steps("run.max_step=0.5");
    (void)state;
    assert_true(dflt >= 100);
    assert_int_equal(same, dflt);
    assert_true(longer < dflt / 2);
}

/* Table 4.2: V and H hold (the trim issue: 0.1 m/s and 0.02 m). */
static void test_cruise(void **state)
{
    wise_summary s = fly("cruise");
    (void)state;
    assert_ok(s.run_status);
    assert_true(get(&s, "V drift (largest |V - V0|)") < 0.1);
    assert_true(get(&s, "H drift (largest |H - H0|)") < 0.02);
}

/* The 600 m turn with the bank, sideslip, height and speed held: radius 600 +- 150 m for 35 s,
 * H between 1 and 4 m, the lower wing tip clear of the water. */
static void test_turn(void **state)
{
    wise_summary s = fly("turn");
    (void)state;
    assert_ok(s.run_status);
    assert_close(s.t_end, 35.0, 1e-9);
    assert_close(get(&s, "turn radius"), 600.0, 150.0);
    assert_true(get(&s, "H min") > 1.0 && get(&s, "H max") < 4.0);
    assert_true(get(&s, "wing tip clearance (least)") > 0.0);
    assert_true(isnan(get(&s, "into the water (H = -0.5 m)")));
    /* the pilot rolls in at 8 deg/s and feeds 1/cos(phi) forward to the elevator: the height
     * sags by less than 0.1 m (0.22 m with a stepped bank and no feed-forward) and the bank
     * overshoots by less than 1 deg (1.8 deg before) */
    assert_true(get(&s, "H min") > 1.9);
    assert_true(get(&s, "bank max") < 15.2 + 1.0);
}

/* The thesis' open-loop turn controls with nobody holding the bank: the lateral divergence puts
 * the craft into the water within about 10 to 17 s (results.md). */
static void test_turn_open_loop(void **state)
{
    wise_summary s = fly("turn-open-loop");
    double t = get(&s, "into the water (H = -0.5 m)");
    (void)state;
    assert_ok(s.run_status);
    assert_true(t > 8.0 && t < 17.0);
    assert_true(get(&s, "wing tip clearance (least)") < 0.0);
}

/* Landing from H = 2 m, 30 m/s at idle: touchdown within 1 to 4 s; V at 19.5 s between 5 and
 * 16 m/s (the thesis: 10.3); at the end the craft floats at rest. */
static void test_landing(void **state)
{
    wise_summary s = fly("landing");
    (void)state;
    assert_ok(s.run_status);
    assert_true(get(&s, "touchdown (water force 100 N)") > 1.0 && get(&s, "touchdown (water force 100 N)") < 4.0);
    assert_true(get(&s, "V at 19.5 s") > 5.0 && get(&s, "V at 19.5 s") < 16.0);
    assert_close(get(&s, "H at end"), 0.0, 0.02);
    assert_close(get(&s, "theta at end"), 0.0, 0.5);
    assert_true(get(&s, "V at end") < 1.5);
}

static void test_existing_output_kept(void **state)
{
    char path[] = "/tmp/wise-scn-XXXXXX";
    int fd = mkstemp(path);
    FILE *f;
    char line[64];
    wise_scenario *s = NULL;
    wise_summary sum = wise_summary_default();
    (void)state;
    f = fdopen(fd, "w");
    fputs("mine\n", f);
    fclose(f);
    assert_ok(wise_scenario_builtin("cruise", &s));
    assert_status(wise_scenario_run(s, path, 0, NULL, &sum), WISE_E_EXISTS);
    f = fopen(path, "r");
    assert_non_null(fgets(line, sizeof line, f));
    assert_string_equal(line, "mine\n");
    fclose(f);
    remove(path);
    wise_scenario_destroy(s);
}

/* A NUL byte in the text: refused by the overriding reader as by the plain one (it dropped
 * everything after the NUL, here a run that ends before it starts). */
static void test_set_refuses_a_nul(void **state)
{
    static const char text[] = "[run]\nend = 5\n\0[run]\ndt = -1\n";
    const char *set[1] = {"run.end=2"};
    wise_scenario *sc = (wise_scenario *)&sc;
    wise_error_info e = wise_error_info_default();
    size_t k;
    (void)state;
    assert_status(wise_scenario_parse(text, sizeof text - 1, "nul.scn", &sc, &e), WISE_E_PARSE);
    for (k = 0; k < 2; k++) {
        sc = (wise_scenario *)&sc;
        e = wise_error_info_default();
        assert_status(wise_scenario_parse_set(text, sizeof text - 1, "nul.scn", set, k, &sc, &e), WISE_E_PARSE);
        assert_null(sc);
        assert_string_equal(e.message, "the text holds a NUL byte");
    }
    /* the same text without its NUL's tail reads */
    assert_ok(wise_scenario_parse_set(text, strlen(text), "nul.scn", set, 1, &sc, NULL));
    wise_scenario_destroy(sc);
}

/* [craft] craft and file are one choice: an override of either replaces the other, so that the
 * Petrel's shipped cruise flies a folder given by --set (the station's "folder..." does this). */
static void test_set_craft_replaces_the_craft(void **state)
{
    const char *text = wise_scenario_builtin_text("petrel-cruise");
    const char *to_file[1] = {"craft.file=data/crafts/petrel"}, *to_name[1] = {"craft.craft=wise8"};
    const char *both[2] = {"craft.craft=wise8", "craft.file=data/crafts/petrel"};
    wise_scenario *sc = NULL;
    wise_error_info e = wise_error_info_default();
    (void)state;
    assert_non_null(text);
    assert_string_equal(wise_scenario_craft(NULL), "");
    assert_ok(wise_scenario_parse_set(text, strlen(text), "petrel-cruise", NULL, 0, &sc, NULL));
    assert_string_equal(wise_scenario_craft(sc), "petrel");
    wise_scenario_destroy(sc);
    assert_ok(wise_scenario_parse_set(text, strlen(text), "petrel-cruise", to_file, 1, &sc, &e));
    assert_non_null(strstr(wise_scenario_craft(sc), "data/crafts/petrel"));
    wise_scenario_destroy(sc);
    assert_ok(wise_scenario_parse_set(text, strlen(text), "petrel-cruise", to_name, 1, &sc, &e));
    assert_string_equal(wise_scenario_craft(sc), "wise8");
    wise_scenario_destroy(sc);
    /* both at once is still one too many, and said so */
    sc = (wise_scenario *)&sc;
    assert_status(wise_scenario_parse_set(text, strlen(text), "petrel-cruise", both, 2, &sc, &e), WISE_E_PARSE);
    assert_null(sc);
    assert_non_null(strstr(e.message, "takes craft or file, not both"));
}

/* A start that names no speed or height takes the craft's cruise: the Petrel's 35 m/s at H 0.6 m,
 * trimmed or explicit; a craft that gives no cruise is refused with the reason. */
static void test_start_at_the_crafts_cruise(void **state)
{
    static const char *const kinds[] = {"trim", "explicit"};
    char text[256], dir[] = "/tmp/wise-nocruise-XXXXXX";
    const wise_file *f;
    wise_scenario *sc = NULL;
    wise_error_info e = wise_error_info_default();
    size_t i;
    (void)state;
    for (i = 0; i < 2; i++) {
        wise_craft *c = NULL;
        wise_state *st = NULL;
        wise_vec3 v, p;
        wise_craft_def d = wise_craft_def_default();
        snprintf(text, sizeof text, "[craft]\ncraft = petrel\n[initial]\nkind = %s\n", kinds[i]);
        assert_ok(wise_scenario_parse(text, strlen(text), "cruise.scn", &sc, &e));
        assert_ok(wise_scenario_setup(sc, &c, &st));
        assert_ok(wise_craft_get_def(c, &d));
        assert_ok(wise_state_get_vel_body(st, &v));
        assert_ok(wise_state_get_pos_ned(st, &p));
        assert_close(sqrt(v.x * v.x + v.y * v.y + v.z * v.z), 35, 1e-9);
        assert_close(-p.z - d.float_height, 0.6, 1e-9);
        wise_state_destroy(st);
        wise_craft_destroy(c);
        wise_scenario_destroy(sc);
    }
    /* the Petrel's folder without its cruise */
    assert_non_null(mkdtemp(dir));
    for (i = 0; (f = wise_design_builtin_file("petrel", i)) != NULL; i++) {
        char path[512], *copy = malloc(f->length + 1), *line;
        FILE *out;
        snprintf(path, sizeof path, "%s/%s", dir, f->name);
        assert_non_null(out = fopen(path, "wb"));
        memcpy(copy, f->data, f->length);
        copy[f->length] = 0;
        for (line = strtok(copy, "\n"); line; line = strtok(NULL, "\n"))
            if (strncmp(line, "cruise_", 7) != 0) fprintf(out, "%s\n", line);
        fclose(out);
        free(copy);
    }
    snprintf(text, sizeof text, "[craft]\nfile = %s\n[initial]\nkind = trim\n", dir);
    sc = (wise_scenario *)&sc;
    assert_status(wise_scenario_parse(text, strlen(text), "nocruise.scn", &sc, &e), WISE_E_PARSE);
    assert_null(sc);
    print_message("  refused: %s\n", e.message);
    assert_non_null(strstr(e.message, "the craft gives no cruise"));
    snprintf(text, sizeof text, "[craft]\nfile = %s\n[initial]\nkind = trim\nspeed = 30\nheight = 0.5\n", dir);
    assert_ok(wise_scenario_parse(text, strlen(text), "nocruise.scn", &sc, &e));
    wise_scenario_destroy(sc);
    for (i = 0; (f = wise_design_builtin_file("petrel", i)) != NULL; i++) {
        char path[512];
        snprintf(path, sizeof path, "%s/%s", dir, f->name);
        remove(path);
    }
    remove(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_reader_refusals),
        cmocka_unit_test(test_start_at_the_crafts_cruise),
        cmocka_unit_test(test_builtins_parse),
        cmocka_unit_test(test_takeoff),
        cmocka_unit_test(test_max_step),
        cmocka_unit_test(test_summary_keys),
        cmocka_unit_test(test_cruise),
        cmocka_unit_test(test_turn),
        cmocka_unit_test(test_turn_open_loop),
        cmocka_unit_test(test_landing),
        cmocka_unit_test(test_existing_output_kept),
        cmocka_unit_test(test_set_refuses_a_nul),
        cmocka_unit_test(test_set_craft_replaces_the_craft),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
