/* Craft folders (design.h): the shipped WiSE-8 read from its folder on disk, from memory and from
 * the library give the same craft; every kind of bad folder is refused with its file, line and
 * reason; a mesh hull from an OBJ file; several engines; the option vocabulary; the drawn parts. */
#include "testutil.h"

/* A small craft of one's own: a 2 m box hull, a table of three numbers each way, one engine. */
static const char grid_cl[] = "#! kind: grid\n#! rows: alpha [deg] extrapolate\n#! columns: H [m] clamp\n"
                              "#! value: CL [1]\nalpha,0,3\n-5,0.0,0.0\n0,0.4,0.3\n10,1.2,1.0\n";
static const char grid_cd[] = "#! kind: grid\n#! rows: alpha [deg] extrapolate\n#! columns: H [m] clamp\n"
                              "#! value: CD [1]\nalpha,0,3\n-5,0.05,0.05\n0,0.04,0.05\n10,0.08,0.1\n";
static const char grid_cm[] = "#! kind: grid\n#! rows: alpha [deg] extrapolate\n#! columns: H [m] clamp\n"
                              "#! value: Cm [1]\nalpha,0,3\n-5,0.05,0.05\n0,0.0,0.0\n10,-0.1,-0.1\n";
static const char thrust[] = "#! kind: grid\n#! rows: V [m/s] extrapolate\n#! columns: Pav [kW] clamp\n"
                             "#! value: T [N]\nV \\ Pav,50,100\n0,1500,3000\n30,1000,2000\n";

/* A closed box, 4 m long, 1 m wide and 0.8 m deep, its top at z = -0.2 (body axes). */
static const char box_obj[] = "# a box\ng forebody\nv 2 -0.5 -0.2\nv 2 0.5 -0.2\nv 2 0.5 0.6\nv 2 -0.5 0.6\n"
                              "v -2 -0.5 -0.2\nv -2 0.5 -0.2\nv -2 0.5 0.6\nv -2 -0.5 0.6\n"
                              "f 1 2 3 4\nf 5 8 7 6\nf 1 5 6 2\nf 4 3 7 8\nf 1 4 8 5\nf 2 6 7 3\n";

static const char good_ini[] =
    "[craft]\nname = boxcraft\ntitle = A box with a wing\n"
    "[mass]\nmass = 800 kg\nxcg = 0.25\ninertia = 900 2000 2600 0 50 0 kg m^2\n"
    "[geometry]\nwing_area = 20 m^2\nchord = 2 m\nspan = 10 m\ntip = -0.5 5 0 m\n"
    "[controls]\nelevator = -20 20 deg\naileron = -15 15 deg\nrudder = -20 20 deg\n"
    "[aero]\nmodel = tables\ncl = cl.csv\ncd = cd.csv\ncm = cm.csv\n"
    "[derivatives]\nCmq = -5 1/(rad/s)\nCmde = -0.02 1/deg\nCZde = -0.004 1/deg\nCnbeta = 0.05 1/rad\n"
    "[engine left]\nposition = -1 -1.5 -0.5 m\nthrust = thrust.csv\npower_max = 100 kW\n"
    "[engine right]\nposition = -1 1.5 -0.5 m\nthrust = thrust.csv\npower_max = 100 kW\n"
    "[hull]\nmodel = mesh\nmesh = hull.obj\nbeam = 1 m\nbottom = 0 4 m\n"
    "[hydro]\nmodel = hull\n"
    "[part wing]\nshape = panel\ncorners = 0.5 -5 0  0.5 5 0  -1.5 5 0  -1.5 -5 0 m\nthickness = 0.1 m\nmaterial = wing\n";

/* The folder's files with craft.ini replaced by ini (and hull.obj by obj when given). */
static wise_status parse_with(const char *ini, const char *obj, wise_design **d, wise_error_info *e)
{
    wise_file f[6] = {{"craft.ini", ini, 0}, {"cl.csv", grid_cl, 0}, {"cd.csv", grid_cd, 0}, {"cm.csv", grid_cm, 0},
                      {"thrust.csv", thrust, 0}, {"hull.obj", obj ? obj : box_obj, 0}};
    size_t i;
    for (i = 0; i < 6; i++) f[i].length = strlen(f[i].data);
    *e = wise_error_info_default();
    return wise_design_parse(f, 6, "box", d, e);
}

/* good_ini with the line starting with `from` replaced by `to` ("" deletes it). */
static char *edited(const char *from, const char *to)
{
    static char buf[4096];
    const char *at = strstr(good_ini, from), *nl;
    assert_non_null(at);
    nl = strchr(at, '\n');
    snprintf(buf, sizeof buf, "%.*s%s%s%s", (int)(at - good_ini), good_ini, to, to[0] ? "\n" : "", nl + 1);
    return buf;
}

static void refused(const char *from, const char *to, wise_status want, long line, const char *reason)
{
    wise_design *d = NULL;
    wise_error_info e;
    wise_status st = parse_with(edited(from, to), NULL, &d, &e);
    if (st != want || !strstr(e.message, reason) || (line >= 0 && e.line != line))
        fail_msg("'%s' -> '%s': %s (%s:%ld: %s), expected %s at line %ld with '%s'", from, to, wise_status_name(st),
                 e.source, e.line, e.message, wise_status_name(want), line, reason);
    assert_null(d);
    print_message("  refused: %s:%ld: %s\n", e.source, e.line, e.message);
}

/* A cruise given is the craft's (its definition's cruise_speed and cruise_height); none given is 0. */
static void test_cruise(void **state)
{
    wise_design *d = NULL;
    wise_craft_def def = wise_craft_def_default();
    wise_error_info e;
    (void)state;
    assert_ok(parse_with(edited("title = A box with a wing", "title = A box\ncruise_speed = 108 km/h\ncruise_height = 0.8 m"),
                         NULL, &d, &e));
    assert_ok(wise_design_craft_def(d, &def));
    assert_close(def.cruise_speed, 30, 1e-12);
    assert_close(def.cruise_height, 0.8, 0);
    wise_design_destroy(d);
    assert_ok(parse_with(edited("title = A box with a wing", "title = A box"), NULL, &d, &e));
    assert_ok(wise_design_craft_def(d, &def));
    assert_true(def.cruise_speed == 0 && def.cruise_height == 0);
    wise_design_destroy(d);
}

static void test_a_folder_of_ones_own(void **state)
{
    wise_design *d;
    wise_craft *c;
    wise_craft_def def = wise_craft_def_default();
    wise_craft_info info = wise_craft_info_default();
    wise_error_info e;
    double vol;
    (void)state;
    assert_ok(parse_with(good_ini, NULL, &d, &e));
    assert_string_equal(wise_design_name(d), "boxcraft");
    assert_ok(wise_design_build(d, NULL, &c, &e));
    assert_ok(wise_craft_get_def(c, &def));
    assert_ok(wise_craft_get_info(c, &info));
    assert_float_equal(def.mass, 800, 0);
    assert_float_equal(def.inertia.jxz, 50, 0);
    assert_float_equal(def.limits.aileron_min, -15 * TEST_DEG, 1e-15);
    /* the wing's patch at the MAC's mid-chord, (0.5 - 0.25) c behind the CG */
    assert_float_equal(def.wing_x, -0.5, 1e-15);
    assert_int_equal(info.engines, 2);
    /* the box floats 800 kg at a draft of 0.2 m: the CG (box top at -0.2, bottom at 0.6) sits
     * 0.4 m above the water */
    vol = 800.0 / 1000.0;
    assert_float_equal(def.float_height, 0.6 - vol / (4.0 * 1.0), 1e-6);
    /* the parts: the hull from the mesh, and the wing panel */
    assert_int_equal(info.parts, 2);
    wise_craft_destroy(c);
    wise_design_destroy(d);
}

/* Two engines side by side thrust straight: no yaw, the sum of both; with one stopped by an
 * asymmetric position the moment is r x F. */
static void test_two_engines(void **state)
{
    wise_design *d;
    wise_craft *c;
    wise_model prop;
    wise_condition cond = wise_condition_default();
    wise_wrench w;
    wise_error_info e;
    (void)state;
    assert_ok(parse_with(good_ini, NULL, &d, &e));
    assert_ok(wise_design_build(d, NULL, &c, &e));
    assert_ok(wise_craft_get_model(c, WISE_SLOT_PROP, &prop));
    assert_ok(wise_condition_set_air(&cond, 30.0, 0.0, 0.0));
    cond.controls.power = 1.0;
    assert_ok(wise_model_eval(&prop, &cond, &w, NULL));
    /* 2000 N each at 30 m/s and 100 kW */
    assert_float_equal(w.force.x, 4000.0, 1e-9);
    assert_float_equal(w.moment.z, 0.0, 1e-9);
    /* each 0.5 m above the CG: a nose-down pitching moment of -T z */
    assert_float_equal(w.moment.y, -4000.0 * 0.5, 1e-9);
    wise_craft_destroy(c);
    wise_design_destroy(d);
    {
        /* the right engine alone off the centre line yaws the craft left: M = r x F */
        wise_propeller_def p = wise_propeller_def_default();
        wise_model m;
        p.power_max = 1000.0;
        p.v_static = 1.0;
        p.eta_p = 0.5;
        p.position = (wise_vec3){-1, 2, 0};
        p.direction = (wise_vec3){1, 0, 0};
        assert_ok(wise_model_propeller(&p, &m));
        assert_ok(wise_condition_set_air(&cond, 10.0, 0.0, 0.0));
        assert_ok(wise_model_eval(&m, &cond, &w, NULL));
        assert_float_equal(w.force.x, 50.0, 1e-12);
        assert_float_equal(w.moment.z, -2.0 * 50.0, 1e-12);
        wise_model_release(&m);
    }
}

/* Every kind of fault: refused with the file, the line and the reason; nothing is guessed. */
static void test_refusals(void **state)
{
    (void)state;
    /* line numbers of good_ini: name 2, mass 5, inertia 7, wing_area 9, elevator 14, cl 19, [derivatives] 22 */
    refused("name = boxcraft", "", WISE_E_PARSE, 0, "[craft] name is missing");
    refused("mass = 800 kg", "mass = -800 kg", WISE_E_PARSE, 5, "the mass must be positive");
    refused("mass = 800 kg", "mass = 800", WISE_E_PARSE, 5, "'mass' needs a unit");
    refused("mass = 800 kg", "mass = 800 m", WISE_E_PARSE, 5, "cannot be in 'm'");
    refused("inertia = ", "inertia = 900 2000 2600 0 5000 0 kg m^2", WISE_E_INERTIA, 7, "not positive definite");
    refused("inertia = ", "inertia = 900 2000 kg m^2", WISE_E_PARSE, 7, "needs 6 numbers");
    refused("elevator = ", "elevator = 20 -20 deg", WISE_E_PARSE, 14, "MIN below MAX");
    refused("wing_area", "wing_area = 20 m^2\nwing_area = 21 m^2", WISE_E_PARSE, 10, "already given on line 9");
    refused("[derivatives]", "[derivatives]\nCmalpha = -1 1/rad", WISE_E_PARSE, 23, "unknown derivative 'Cmalpha'");
    refused("[hydro]", "[water]", WISE_E_PARSE, -1, "unknown section [water]");
    refused("cl = cl.csv", "cl = nonesuch.csv", WISE_E_IO, 19, "no file 'nonesuch.csv'");
    refused("cl = cl.csv", "cl = ../cl.csv", WISE_E_PARSE, 19, "without '..'");
    refused("cl = cl.csv", "", WISE_E_PARSE, 0, "needs the cl, cd and cm tables");
    refused("thrust = thrust.csv", "", WISE_E_PARSE, -1, "law = table needs a thrust table");
    refused("position = -1 -1.5", "", WISE_E_PARSE, -1, "[engine left] needs position");
    refused("mesh = hull.obj", "", WISE_E_PARSE, -1, "needs mesh = FILE.obj");
    refused("[part wing]", "[part hull]", WISE_E_PARSE, -1, "the hull's parts come from [hull]");
    refused("thickness = 0.1 m", "", WISE_E_PARSE, -1, "needs corners and thickness");
    refused("title = A box with a wing", "title = A box\ncruise_speed = 30 m/s", WISE_E_PARSE, 0,
            "cruise_speed without cruise_height");
    refused("title = A box with a wing", "title = A box\ncruise_height = 1 m", WISE_E_PARSE, 0,
            "cruise_height without cruise_speed");
    refused("title = A box with a wing", "title = A box\ncruise_speed = 0 m/s\ncruise_height = 1 m", WISE_E_PARSE, 4,
            "cruise_speed");
    refused("title = A box with a wing", "title = A box\ncruise_speed = 30 kg\ncruise_height = 1 m", WISE_E_PARSE, 4,
            "cannot be in 'kg'");
    {
        /* a table whose axis does not increase */
        wise_design *d = NULL;
        wise_error_info e;
        wise_file f[6];
        const char bad_cl[] = "#! kind: grid\n#! rows: alpha [deg] extrapolate\n#! columns: H [m] clamp\n"
                              "#! value: CL [1]\nalpha,0,3\n-5,0.0,0.0\n5,0.4,0.3\n0,1.2,1.0\n";
        assert_int_equal(parse_with(good_ini, NULL, &d, &e), WISE_OK);
        wise_design_destroy(d);
        f[0] = (wise_file){"craft.ini", good_ini, strlen(good_ini)};
        f[1] = (wise_file){"cl.csv", bad_cl, strlen(bad_cl)};
        f[2] = (wise_file){"cd.csv", grid_cd, strlen(grid_cd)};
        f[3] = (wise_file){"cm.csv", grid_cm, strlen(grid_cm)};
        f[4] = (wise_file){"thrust.csv", thrust, strlen(thrust)};
        f[5] = (wise_file){"hull.obj", box_obj, strlen(box_obj)};
        e = wise_error_info_default();
        assert_int_equal(wise_design_parse(f, 6, "box", &d, &e), WISE_E_TABLE);
        print_message("  refused: %s:%ld: %s\n", e.source, e.line, e.message);
        assert_non_null(strstr(e.source, "cl.csv"));
        assert_non_null(strstr(e.message, "not strictly increasing"));
    }
}

/* Meshes that are not closed, or that cross themselves, are refused with the file. */
static void test_bad_meshes(void **state)
{
    const char open_box[] = "v 2 -0.5 -0.2\nv 2 0.5 -0.2\nv 2 0.5 0.6\nv 2 -0.5 0.6\n"
                            "v -2 -0.5 -0.2\nv -2 0.5 -0.2\nv -2 0.5 0.6\nv -2 -0.5 0.6\n"
                            "f 1 2 3 4\nf 5 8 7 6\nf 1 5 6 2\nf 4 3 7 8\nf 1 4 8 5\n";
    /* two boxes through each other: each closed, together crossing */
    char crossing[2048];
    wise_design *d = NULL;
    wise_error_info e;
    (void)state;
    assert_int_equal(parse_with(good_ini, open_box, &d, &e), WISE_E_ARGUMENT);
    assert_null(d);
    assert_non_null(strstr(e.source, "hull.obj"));
    assert_non_null(strstr(e.message, "not a closed"));
    print_message("  refused: %s: %s\n", e.source, e.message);
    snprintf(crossing, sizeof crossing, "%s"
             "v 1 -0.3 -0.5\nv 1 0.3 -0.5\nv 1 0.3 0.3\nv 1 -0.3 0.3\n"
             "v -1 -0.3 -0.5\nv -1 0.3 -0.5\nv -1 0.3 0.3\nv -1 -0.3 0.3\n"
             "f 9 10 11 12\nf 13 16 15 14\nf 9 13 14 10\nf 12 11 15 16\nf 9 12 16 13\nf 10 14 15 11\n", box_obj);
    assert_int_equal(parse_with(good_ini, crossing, &d, &e), WISE_E_ARGUMENT);
    assert_null(d);
    print_message("  refused: %s: %s\n", e.source, e.message);
    assert_int_equal(parse_with(good_ini, "v 0 0 0\nf 1 2 3\n", &d, &e), WISE_E_PARSE);
    assert_non_null(strstr(e.message, "vertex 2 does not exist"));
    assert_int_equal(e.line, 2);
}

/* The WiSE-8 from its folder on disk, from its files in memory and from the library: the same
 * definition bit for bit, and the same state after a second of the take-off's run on the water. */
static void test_wise8_three_ways(void **state)
{
    wise_design *a, *b, *c3;
    wise_craft *ca, *cb, *cc;
    wise_file files[32];
    wise_craft_def da = wise_craft_def_default(), db = wise_craft_def_default(), dc = wise_craft_def_default();
    wise_error_info e = wise_error_info_default();
    size_t n;
    (void)state;
    assert_ok(wise_design_builtin("wise8", &a));
    assert_ok(wise_design_load("data/crafts/wise8", &b, &e));
    for (n = 0; wise_design_builtin_file("wise8", n); n++) files[n] = *wise_design_builtin_file("wise8", n);
    assert_ok(wise_design_parse(files, n, "mem", &c3, &e));
    assert_ok(wise_design_build(a, NULL, &ca, NULL));
    assert_ok(wise_design_build(b, NULL, &cb, NULL));
    assert_ok(wise_design_build(c3, NULL, &cc, NULL));
    wise_craft_get_def(ca, &da);
    wise_craft_get_def(cb, &db);
    wise_craft_get_def(cc, &dc);
    assert_memory_equal(&da, &db, sizeof da);
    assert_memory_equal(&da, &dc, sizeof da);
    {
        wise_state *sa, *sb;
        wise_trim_request q = wise_trim_request_default();
        wise_trim_result r = wise_trim_result_default();
        wise_controls u = {0, 0, 0, 1};
        double ya[WISE_STATE_DIM], yb[WISE_STATE_DIM];
        int i;
        q.kind = WISE_TRIM_REST;
        assert_ok(wise_state_create(ca, &sa));
        assert_ok(wise_state_create(cb, &sb));
        assert_ok(wise_trim(ca, &q, &r, sa));
        assert_ok(wise_trim(cb, &q, &r, sb));
        assert_ok(wise_state_set_controls(sa, u));
        assert_ok(wise_state_set_controls(sb, u));
        for (i = 0; i < 80; i++) {
            assert_ok(wise_step(ca, sa, 0.0125));
            assert_ok(wise_step(cb, sb, 0.0125));
        }
        assert_ok(wise_state_get_vector(sa, ya));
        assert_ok(wise_state_get_vector(sb, yb));
        assert_memory_equal(ya, yb, sizeof ya);
        wise_state_destroy(sa);
        wise_state_destroy(sb);
    }
    wise_craft_destroy(ca);
    wise_craft_destroy(cb);
    wise_craft_destroy(cc);
    wise_design_destroy(a);
    wise_design_destroy(b);
    wise_design_destroy(c3);
}

/* The files a design was read from: the box craft names its tables once each (thrust.csv twice)
 * and its mesh; the WiSE-8 from disk names every file of its folder, craft.ini first. */
static void test_files_read(void **state)
{
    static const char *const box[] = {"craft.ini", "cl.csv", "cd.csv", "cm.csv", "thrust.csv", "hull.obj", NULL};
    wise_design *d;
    wise_error_info e = wise_error_info_default();
    size_t i, n, k;
    (void)state;
    assert_ok(parse_with(good_ini, NULL, &d, &e));
    for (i = 0; box[i]; i++) assert_string_equal(wise_design_file(d, i), box[i]);
    assert_null(wise_design_file(d, i));
    wise_design_destroy(d);
    assert_ok(wise_design_load("data/crafts/wise8", &d, &e));
    assert_string_equal(wise_design_file(d, 0), "craft.ini");
    for (n = 0; wise_design_file(d, n); n++) {
        for (k = 0; wise_design_builtin_file("wise8", k); k++)
            if (strcmp(wise_design_builtin_file("wise8", k)->name, wise_design_file(d, n)) == 0) break;
        assert_non_null(wise_design_builtin_file("wise8", k)); /* a file of the shipped folder */
    }
    for (k = 0; wise_design_builtin_file("wise8", k); k++) continue;
    assert_int_equal(n, k); /* and every one of them */
    wise_design_destroy(d);
    assert_null(wise_design_file(NULL, 0));
}

static void test_options_vocabulary(void **state)
{
    wise_craft_options o = wise_craft_options_default();
    wise_design *d;
    wise_craft *c = NULL;
    wise_error_info e = wise_error_info_default();
    size_t k, w;
    (void)state;
    for (k = 0; wise_craft_option_key(k); k++) {
        const char *key = wise_craft_option_key(k);
        assert_non_null(wise_craft_option_help(key));
        for (w = 0; wise_craft_option_word(key, w); w++) {
            assert_ok(wise_craft_option_set(&o, key, wise_craft_option_word(key, w)));
            assert_non_null(wise_craft_option_get(&o, key));
        }
        assert_true(w >= 2);
    }
    assert_int_equal(k, 8);
    assert_int_equal(wise_craft_option_set(&o, "hydro", "constructor"), WISE_E_RANGE);
    /* an option the craft cannot take is refused, saying why */
    assert_ok(parse_with(good_ini, NULL, &d, &e));
    o = wise_craft_options_default();
    assert_ok(wise_craft_option_set(&o, "hydro", "tables"));
    assert_int_equal(wise_design_build(d, &o, &c, &e), WISE_E_ARGUMENT);
    assert_null(c);
    assert_non_null(strstr(e.message, "no [hydrostatics]"));
    o = wise_craft_options_default();
    assert_ok(wise_craft_option_set(&o, "thrust", "vp"));
    assert_int_equal(wise_design_build(d, &o, &c, &e), WISE_E_ARGUMENT);
    assert_non_null(strstr(e.message, "thrust = vp is not possible"));
    /* the hull table for a hull of one's own, built with the model */
    o = wise_craft_options_default();
    assert_ok(wise_craft_option_set(&o, "hydro", "hull-table"));
    assert_ok(wise_design_build(d, &o, &c, &e));
    wise_craft_destroy(c);
    wise_design_destroy(d);
}

/* Every part's triangles index its own vertices; the WiSE-8's ailerons are a mirrored pair that
 * turn opposite ways, its elevator halves the same way. */
static void test_parts(void **state)
{
    wise_craft *c;
    wise_craft_info info = wise_craft_info_default();
    size_t i, k;
    int ailerons = 0, hull = 0;
    (void)state;
    assert_ok(wise_craft_load("wise8", NULL, &c, NULL));
    assert_ok(wise_craft_get_info(c, &info));
    assert_true(info.parts >= 10);
    for (i = 0; i < info.parts; i++) {
        wise_part p = wise_part_default();
        double *v;
        int *t;
        assert_ok(wise_craft_get_part(c, i, &p));
        assert_true(p.ntri > 0);
        v = malloc(3 * p.nvert * sizeof *v);
        t = malloc(3 * p.ntri * sizeof *t);
        assert_ok(wise_craft_get_part_mesh(c, i, v, p.nvert, t, p.ntri));
        for (k = 0; k < 3 * p.ntri; k++) assert_true(t[k] >= 0 && (size_t)t[k] < p.nvert);
        if (strncmp(p.name, "aileron-", 8) == 0) {
            ailerons++;
            assert_int_equal(p.control, WISE_CHANNEL_AILERON);
            assert_float_equal(p.gain, -1.0, 0); /* a mirror turns the other way: the same gain */
        }
        hull += strcmp(p.name, "hull") == 0 || strcmp(p.name, "floats") == 0;
        free(v);
        free(t);
    }
    assert_int_equal(ailerons, 2);
    assert_int_equal(hull, 2);
    wise_craft_destroy(c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_a_folder_of_ones_own), cmocka_unit_test(test_two_engines),
        cmocka_unit_test(test_refusals),
        cmocka_unit_test(test_cruise),             cmocka_unit_test(test_bad_meshes),
        cmocka_unit_test(test_wise8_three_ways),     cmocka_unit_test(test_options_vocabulary),
        cmocka_unit_test(test_parts),                cmocka_unit_test(test_files_read),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
