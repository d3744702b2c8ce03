/* The craft file reader: craft.ini section by section (wise-craft(5)), then the whole-file checks.
 * The hull's, the water's and the parts' sections are in design_hull.c. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "design_read.h"
#include "surface_ini.h"
#include "errinfo.h"
#include "clocale.h"
#include "core/internal.h"
#include "core/vec.h"

#define MAX_BYTES (128 * 1024)
#define MAX_LINES 4000
#define BIG 1e9

const char *const wisei_hydrostatics_keys[WISEI_DESIGN_HYDROSTATICS] = {
    "volume", "xb", "zb", "wp_area", "wp_x", "wp_xx", "wp_yy", "wet_area", "wet_xmin", "wet_xmax",
    "lambda_fore", "lambda_aft"};

wise_status wisei_design_open_file(design_reader *r, const wisei_ini_line *l, const char *name, const char **data,
                                   size_t *len)
{
    wise_error_info e = wise_error_info_default();
    wise_status st = r->open(r->open_ctx, name, data, len, &e);
    if (st == WISE_OK) return wisei_design_note_file(r->d, name);
    /* said on the craft file's line that names it */
    return wisei_fail(l->err, st, l->source, l->line, "'%s': %s", l->key, e.message[0] ? e.message : wise_status_str(st));
}

/* Records that a required key was given. */
void wisei_design_mark(design_reader *r, int key) { r->given |= 1ull << key; }

/* A CSV file of the folder as a table: grid files whole, columns files by their column's name. */
wise_status wisei_design_table(design_reader *r, const wisei_ini_line *l, wise_table **out)
{
    char buf[512], *w[3], name[160], src[480];
    const char *data;
    size_t len, col = 1;
    wise_csv *csv = NULL;
    wise_status st;
    int n;
    wisei_ini_line fl = *l;
    snprintf(buf, sizeof buf, "%s", l->value);
    n = wisei_words(buf, w, 2);
    if (n < 1) return wisei_ini_fail(l, "'%s' must read FILE.csv [COLUMN]", l->key);
    fl.value = w[0];
    if ((st = wisei_ini_file_name(&fl, name, sizeof name)) != WISE_OK) return st;
    if (*out) {
        wise_table_destroy(*out);
        *out = NULL;
    }
    if ((st = wisei_design_open_file(r, l, name, &data, &len)) != WISE_OK) return st;
    snprintf(src, sizeof src, "%s/%s", r->d->folder, name);
    if ((st = wise_csv_parse(data, len, src, &csv, l->err)) != WISE_OK) return st;
    if (n == 2) {
        size_t k, m = strlen(w[1]);
        for (k = 1; k < wise_csv_columns(csv); k++) {
            const char *h = wise_csv_header(csv, k);
            if (strncmp(h, w[1], m) == 0 && (h[m] == '\0' || h[m] == ' ')) break;
        }
        if (k == wise_csv_columns(csv)) {
            wise_csv_destroy(csv);
            return wisei_ini_fail(l, "'%s': %s has no column '%s'", l->key, name, w[1]);
        }
        col = k;
    }
    st = wise_table_from_csv(csv, col, out, l->err);
    wise_csv_destroy(csv);
    return st;
}

static wise_status sec_craft(design_reader *r, const wisei_ini_line *l)
{
    static const char *const air[] = {"isa", "sea-level", NULL};
    wise_design *d = r->d;
    const char *k = l->key;
    char *dst = NULL;
    size_t cap = 0;
    if (strcmp(k, "name") == 0) {
        const char *c;
        for (c = l->value; *c; c++)
            if (!((*c >= 'a' && *c <= 'z') || (*c >= '0' && *c <= '9') || *c == '-' || *c == '_'))
                return wisei_ini_fail(l, "'name' takes lower-case letters, digits, '-' and '_', not '%s'", l->value);
        dst = d->name, cap = sizeof d->name;
        wisei_design_mark(r, K_NAME);
    } else if (strcmp(k, "title") == 0) {
        dst = d->title, cap = sizeof d->title;
    } else if (strcmp(k, "source") == 0) {
        dst = d->source, cap = sizeof d->source;
    } else if (strcmp(k, "air") == 0) {
        return wisei_ini_choice(l, air, &d->sea_level);
    } else if (strcmp(k, "cruise_speed") == 0) {
        wisei_design_mark(r, K_CRUISE_SPEED);
        return wisei_ini_quantity(l, 1, wisei_unit_speed, 0.1, 400, &d->def.cruise_speed);
    } else if (strcmp(k, "cruise_height") == 0) {
        wisei_design_mark(r, K_CRUISE_HEIGHT);
        return wisei_ini_quantity(l, 1, wisei_unit_length, 0, 1000, &d->def.cruise_height);
    } else {
        return wisei_ini_fail(l, "unknown key '%s' in [craft] (name, title, source, air, cruise_speed, cruise_height)", k);
    }
    if (strlen(l->value) >= cap) return wisei_ini_fail(l, "'%s' is longer than %zu characters", k, cap - 1);
    strcpy(dst, l->value);
    return WISE_OK;
}

static wise_status sec_mass(design_reader *r, const wisei_ini_line *l)
{
    wise_craft_def *c = &r->d->def;
    const char *k = l->key;
    double v[6];
    wise_status st;
    if (strcmp(k, "mass") == 0) {
        wisei_design_mark(r, K_MASS);
        if ((st = wisei_ini_quantity(l, 1, wisei_unit_mass, -BIG, BIG, v)) != WISE_OK) return st;
        if (!(v[0] > 0)) return wisei_ini_fail(l, "the mass must be positive, not %s", l->value);
        c->mass = v[0];
        return WISE_OK;
    }
    if (strcmp(k, "xcg") == 0) {
        wisei_design_mark(r, K_XCG);
        return wisei_ini_quantity(l, 1, wisei_unit_none, -2, 3, &r->d->xcg);
    }
    if (strcmp(k, "inertia") == 0 || strcmp(k, "inertia_rate") == 0) {
        int rate = k[7] == '_';
        wise_inertia *in = rate ? &c->inertia_rate : &c->inertia;
        if (!rate) wisei_design_mark(r, K_INERTIA);
        if ((st = wisei_ini_quantity(l, 6, rate ? wisei_unit_inertia_rate : wisei_unit_inertia, -BIG, BIG, v)) != WISE_OK)
            return st;
        in->ixx = v[0]; in->iyy = v[1]; in->izz = v[2]; in->jxy = v[3]; in->jxz = v[4]; in->jyz = v[5];
        if (!rate) r->inertia_line = l->line;
        return WISE_OK;
    }
    return wisei_ini_fail(l, "unknown key '%s' in [mass] (mass, xcg, inertia, inertia_rate)", k);
}

static wise_status sec_geometry(design_reader *r, const wisei_ini_line *l)
{
    static const char *const names[] = {"wing_area", "chord", "span", NULL};
    wise_design *d = r->d;
    const char *k = l->key;
    double *dst[3];
    int i;
    dst[0] = &d->def.wing_area; dst[1] = &d->def.chord; dst[2] = &d->def.span;
    for (i = 0; names[i]; i++)
        if (strcmp(k, names[i]) == 0) {
            wisei_design_mark(r, K_AREA + i);
            return wisei_ini_quantity(l, 1, i ? wisei_unit_length : wisei_unit_area, 1e-6, 1e5, dst[i]);
        }
    if (strcmp(k, "tip") == 0) {
        double v[3];
        wise_status st = wisei_ini_quantity(l, 3, wisei_unit_length, -1e4, 1e4, v);
        d->tip = (wise_vec3){v[0], v[1], v[2]};
        return st;
    }
    if (strcmp(k, "cockpit") == 0) {
        double v[3];
        wisei_design_mark(r, K_COCKPIT);
        wise_status st = wisei_ini_quantity(l, 3, wisei_unit_length, -1e4, 1e4, v);
        d->cockpit = (wise_vec3){v[0], v[1], v[2]};
        return st;
    }
    if (strcmp(k, "liftoff_height") == 0) return wisei_ini_quantity(l, 1, wisei_unit_length, -100, 1000, &d->liftoff_height);
    return wisei_ini_fail(l, "unknown key '%s' in [geometry] (wing_area, chord, span, tip, cockpit, liftoff_height)", k);
}

static wise_status sec_controls(design_reader *r, const wisei_ini_line *l)
{
    static const char *const names[] = {"elevator", "aileron", "rudder", NULL};
    wise_control_limits *c = &r->d->def.limits;
    double *lo[3], *hi[3], v[2];
    int i;
    wise_status st;
    lo[0] = &c->elevator_min; hi[0] = &c->elevator_max;
    lo[1] = &c->aileron_min; hi[1] = &c->aileron_max;
    lo[2] = &c->rudder_min; hi[2] = &c->rudder_max;
    for (i = 0; names[i]; i++)
        if (strcmp(l->key, names[i]) == 0) {
            wisei_design_mark(r, K_ELEVATOR + i);
            if ((st = wisei_ini_quantity(l, 2, wisei_unit_angle, -0.5 * WISEI_PI, 0.5 * WISEI_PI, v)) != WISE_OK)
                return st;
            if (!(v[0] < v[1]))
                return wisei_ini_fail(l, "'%s' limits must read MIN MAX with MIN below MAX, not '%s'", l->key, l->value);
            *lo[i] = v[0];
            *hi[i] = v[1];
            return WISE_OK;
        }
    return wisei_ini_fail(l, "unknown key '%s' in [controls] (elevator, aileron, rudder)", l->key);
}

static wise_status sec_aero(design_reader *r, const wisei_ini_line *l)
{
    static const char *const models[] = {"none", "tables", NULL}, *const rates[] = {"per-rad-s", "nondimensional", NULL};
    wise_design *d = r->d;
    const char *k = l->key;
    if (strcmp(k, "model") == 0) {
        wisei_design_mark(r, K_AERO);
        return wisei_ini_choice(l, models, &d->aero);
    }
    if (strcmp(k, "rates") == 0) return wisei_ini_choice(l, rates, &d->rates);
    if (strcmp(k, "cl") == 0) return wisei_design_table(r, l, &d->cl);
    if (strcmp(k, "cd") == 0) return wisei_design_table(r, l, &d->cd);
    if (strcmp(k, "cm") == 0) return wisei_design_table(r, l, &d->cm);
    return wisei_ini_fail(l, "unknown key '%s' in [aero] (model, cl, cd, cm, rates)", k);
}

static wise_status sec_derivatives(design_reader *r, const wisei_ini_line *l)
{
    static const char *const names[] = {"CXq", "CZq", "Cmq", "CYp", "Clp", "Cnp", "CYr", "Clr", "Cnr",
                                        "CYbeta", "Clbeta", "Cnbeta", "CXde", "CZde", "Cmde", "CYda", "Clda",
                                        "Cnda", "CYdr", "Cldr", "Cndr", NULL};
    double *v = &r->d->derivatives.cxq; /* the struct is 21 doubles in this order (aero.h) */
    int i;
    for (i = 0; names[i]; i++)
        if (strcmp(l->key, names[i]) == 0) {
            if (i < 9) { /* the unit of a rate derivative must agree with [aero] rates: checked at the end */
                char unit[64] = "";
                const char *u = strpbrk(l->value, " \t");
                int kind = -1;
                if (u) snprintf(unit, sizeof unit, "%s", u);
                if (strstr(unit, "rad/s")) kind = 0;
                else if (strcmp(wisei_trim(unit), "1") == 0) kind = 1;
                if (kind >= 0 && !r->rate_unit_line[kind]) {
                    r->rate_unit_line[kind] = l->line;
                    r->rate_unit_key[kind] = i;
                }
            }
            return wisei_ini_quantity(l, 1, i < 9 ? wisei_unit_per_rate_any : wisei_unit_per_angle, -1e3, 1e3, &v[i]);
        }
    return wisei_ini_fail(l, "unknown derivative '%s' in [derivatives] (CXq ... Cndr, as Table D.4 names them)",
                          l->key);
}

static wise_status sec_engine(design_reader *r, const wisei_ini_line *l)
{
    static const char *const laws[] = {"table", "vp", NULL};
    wisei_design_engine *e = &r->d->engine[r->d->nengines - 1];
    const char *k = l->key;
    double v[3];
    wise_status st;
    if (strcmp(k, "position") == 0 || strcmp(k, "direction") == 0) {
        int pos = k[0] == 'p';
        if ((st = wisei_ini_quantity(l, 3, pos ? wisei_unit_length : wisei_unit_none, -1e4, 1e4, v)) != WISE_OK) return st;
        if (pos) {
            e->position = (wise_vec3){v[0], v[1], v[2]};
            r->engine_given |= 1;
        } else {
            double n = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
            if (!(n > 0)) return wisei_ini_fail(l, "'direction' must not be the zero vector");
            /* a unit vector as given stays bit for bit what the file says */
            e->direction = fabs(n - 1.0) < 1e-15 ? (wise_vec3){v[0], v[1], v[2]} : (wise_vec3){v[0] / n, v[1] / n, v[2] / n};
        }
        return WISE_OK;
    }
    if (strcmp(k, "law") == 0) return wisei_ini_choice(l, laws, &e->law);
    if (strcmp(k, "thrust") == 0) return wisei_design_table(r, l, &e->thrust);
    if (strcmp(k, "fuel_flow") == 0) return wisei_design_table(r, l, &e->fuel);
    if (strcmp(k, "power_max") == 0) {
        r->engine_given |= 2;
        return wisei_ini_quantity(l, 1, wisei_unit_power, 1e-3, 1e10, &e->power_max);
    }
    if (strcmp(k, "eta_p") == 0) {
        e->has_vp |= 1;
        return wisei_ini_quantity(l, 1, wisei_unit_none, 0, 1, &e->eta_p);
    }
    if (strcmp(k, "v_static") == 0) {
        e->has_vp |= 2;
        return wisei_ini_quantity(l, 1, wisei_unit_speed, 1e-3, 1e4, &e->v_static);
    }
    if (strcmp(k, "rpm") == 0) return wisei_ini_quantity(l, 1, wisei_unit_turn_rate, 0, 1e5, &e->rpm);
    if (strcmp(k, "diameter") == 0) return wisei_ini_quantity(l, 1, wisei_unit_length, 0, 1e3, &e->diameter);
    return wisei_ini_fail(l, "unknown key '%s' in [engine %s] (position, direction, law, thrust, fuel_flow, power_max, "
                          "eta_p, v_static, rpm, diameter)", k, e->name);
}

static wise_status sec_pilot(design_reader *r, const wisei_ini_line *l)
{
    /* gains in the units wise_pilot_def documents; angles in deg or rad */
    static const struct { const char *name; size_t off; int angle; } keys[] = {
#define G(f, a) {#f, offsetof(wise_pilot_def, f), a}
        G(rate, 2), G(bank_kp, 0), G(bank_kd, 0), G(bank_ki, 0), G(beta_kp, 0), G(beta_kr, 0), G(beta_ki, 0),
        G(pitch_kp, 0), G(pitch_kq, 0), G(height_kp, 0), G(height_kd, 0), G(height_ki, 0), G(speed_kp, 0),
        G(speed_ki, 0), G(heading_kp, 0), G(max_bank, 1), G(max_pitch, 1), G(q_ref, 3), G(max_gain_scale, 0),
        G(bank_window, 1), G(beta_window, 1), G(speed_window, 4), G(max_bank_rate, 1), G(turn_elevator, 1)
#undef G
    };
    const char *const *units[] = {wisei_unit_none, wisei_unit_angle, wisei_unit_frequency, wisei_unit_pressure,
                                  wisei_unit_speed};
    size_t i;
    for (i = 0; i < sizeof keys / sizeof keys[0]; i++)
        if (strcmp(l->key, keys[i].name) == 0) {
            double *dst = (double *)((char *)&r->d->pilot + keys[i].off);
            wise_status st = wisei_ini_quantity(l, 1, units[keys[i].angle], 0, 1e6, dst);
            if (st == WISE_OK && keys[i].angle == 2 && !(*dst > 0)) return wisei_ini_fail(l, "'rate' must be positive");
            return st;
        }
    return wisei_ini_fail(l, "unknown key '%s' in [pilot] (the gains of wise_pilot_def: bank_kp, ..., turn_elevator)",
                          l->key);
}

static wise_status new_engine(design_reader *r, const wisei_ini_line *l)
{
    wise_design *d = r->d;
    wisei_design_engine *e;
    size_t i;
    if (!l->name[0]) return wisei_ini_fail(l, "an engine section must read [engine NAME]");
    for (i = 0; i < d->nengines; i++)
        if (strcmp(d->engine[i].name, l->name) == 0) return wisei_ini_fail(l, "[engine %s] is given twice", l->name);
    if (d->nengines == WISEI_DESIGN_ENGINES) return wisei_ini_fail(l, "more than %d engines", WISEI_DESIGN_ENGINES);
    if (r->engine_open && (r->engine_given & 3) != 3) return wisei_design_engine_missing(r);
    e = &d->engine[d->nengines++];
    memset(e, 0, sizeof *e);
    snprintf(e->name, sizeof e->name, "%s", l->name);
    e->direction = (wise_vec3){1, 0, 0};
    e->law = WISE_THRUST_TABLE;
    r->engine_given = 0;
    r->engine_open = 1;
    r->engine_line = e->line = l->line;
    return WISE_OK;
}

wise_status wisei_design_engine_missing(design_reader *r)
{
    const wisei_design_engine *e = &r->d->engine[r->d->nengines - 1];
    return wisei_fail(r->err, WISE_E_PARSE, r->source, r->engine_line, "[engine %s] needs %s", e->name,
                      (r->engine_given & 1) ? "power_max" : "position");
}

/* [surface NAME]: a lifting surface, its keys read by surface_ini.c */
static wise_status new_surface(design_reader *r, const wisei_ini_line *l)
{
    wise_design *d = r->d;
    size_t i;
    if (!l->name[0]) return wisei_ini_fail(l, "a surface section must read [surface NAME]");
    for (i = 0; i < d->nsurfaces; i++)
        if (strcmp(d->surface[i].name, l->name) == 0) return wisei_ini_fail(l, "[surface %s] is given twice", l->name);
    if (d->nsurfaces == WISEI_DESIGN_SURFACES) return wisei_ini_fail(l, "more than %d surfaces", WISEI_DESIGN_SURFACES);
    d->surface[d->nsurfaces] = wise_surface_def_default();
    snprintf(d->surface[d->nsurfaces].name, sizeof d->surface[0].name, "%s", l->name);
    d->surface_line[d->nsurfaces++] = l->line;
    return WISE_OK;
}

static wise_status sec_surface(design_reader *r, const wisei_ini_line *l)
{
    char msg[256];
    wise_status st = wisei_surface_key(&r->d->surface[r->d->nsurfaces - 1], l->key, l->value, msg, sizeof msg);
    return st == WISE_OK ? st : wisei_ini_fail(l, "%s", msg);
}

static wise_status on_line(void *ctx, const wisei_ini_line *l)
{
    static const char *const sections[] = {"craft", "mass", "geometry", "controls", "aero", "derivatives", "engine",
                                           "hull", "hydro", "hydrostatics", "pilot", "part", "surface", NULL};
    design_reader *r = (design_reader *)ctx;
    const char *s = l->section;
    if (!l->key) {
        int i;
        for (i = 0; sections[i]; i++)
            if (strcmp(s, sections[i]) == 0) break;
        if (!sections[i])
            return wisei_ini_fail(l, "unknown section [%s] (craft, mass, geometry, controls, aero, derivatives, engine, "
                                  "hull, hydro, hydrostatics, pilot, part, surface)", s);
        if (strcmp(s, "engine") != 0 && strcmp(s, "part") != 0 && strcmp(s, "surface") != 0 && l->name[0])
            return wisei_ini_fail(l, "[%s] takes no name", s);
        if (i < 64 && (r->sections & (1ull << i)) && strcmp(s, "engine") != 0 && strcmp(s, "part") != 0 &&
            strcmp(s, "surface") != 0)
            return wisei_ini_fail(l, "[%s] is given twice", s);
        r->sections |= 1ull << i;
        if (strcmp(s, "surface") == 0) return new_surface(r, l);
        if (strcmp(s, "engine") == 0) return new_engine(r, l);
        if (strcmp(s, "part") == 0) return wisei_design_new_part(r, l);
        return WISE_OK;
    }
    if (strcmp(s, "craft") == 0) return sec_craft(r, l);
    if (strcmp(s, "mass") == 0) return sec_mass(r, l);
    if (strcmp(s, "geometry") == 0) return sec_geometry(r, l);
    if (strcmp(s, "controls") == 0) return sec_controls(r, l);
    if (strcmp(s, "aero") == 0) return sec_aero(r, l);
    if (strcmp(s, "derivatives") == 0) return sec_derivatives(r, l);
    if (strcmp(s, "engine") == 0) return sec_engine(r, l);
    if (strcmp(s, "pilot") == 0) return sec_pilot(r, l);
    if (strcmp(s, "surface") == 0) return sec_surface(r, l);
    return wisei_design_hull_key(r, l);
}

static void defaults(wise_design *d)
{
    size_t i;
    memset(d, 0, sizeof *d);
    d->def = wise_craft_def_default();
    d->def.float_height = 0.0;
    d->liftoff_height = NAN;
    d->aero = WISEI_AERO_NONE;
    d->rates = WISE_RATES_PER_RAD_S;
    d->hull = WISEI_HULL_NONE;
    d->stepped = wise_stepped_hull_def_default();
    d->hydro = wise_hydro_def_default();
    d->hydro_model = WISE_HYDRO_NONE;
    d->table_pitch[0] = -5.0 * WISEI_DEG;
    d->table_pitch[1] = 8.0 * WISEI_DEG;
    d->table_roll[0] = -3.0 * WISEI_DEG;
    d->table_roll[1] = 3.0 * WISEI_DEG;
    d->table_nodes[0] = 33;
    d->table_nodes[1] = 53;
    d->table_nodes[2] = 7;
    d->pilot = wise_pilot_def_default();
    for (i = 0; i < WISEI_DESIGN_ENGINES; i++) d->engine[i].direction = (wise_vec3){1, 0, 0};
}

static wise_status missing(design_reader *r)
{
    static const char *const what[K_COUNT] = {
        "[craft] name", "[mass] mass", "[mass] xcg", "[mass] inertia", "[geometry] wing_area", "[geometry] chord",
        "[geometry] span", "[controls] elevator", "[controls] aileron", "[controls] rudder", "[aero] model"};
    int k;
    for (k = 0; k < K_COUNT; k++)
        if (!(r->given & (1ull << k))) return wisei_fail(r->err, WISE_E_PARSE, r->source, 0, "%s is missing", what[k]);
    return WISE_OK;
}

/* Whole-file checks: what the sections need of each other. */
static wise_status check(design_reader *r)
{
    wise_design *d = r->d;
    wise_status st;
    wise_mat3 I;
    size_t i;
    if ((st = missing(r)) != WISE_OK) return st;
    if (r->engine_open && (r->engine_given & 3) != 3) return wisei_design_engine_missing(r);
    wisei_inertia_matrix(&d->def.inertia, &I);
    if (!wisei_mat3_posdef(&I))
        return wisei_fail(r->err, WISE_E_INERTIA, r->source, r->inertia_line,
                          "the inertia tensor is not positive definite (Sylvester's criterion on eq. 2-23's matrix)");
    {
        /* a rate derivative in 1/(rad/s) read on the non-dimensional rates is off by 2V/c or 2V/b (31 times
         * for the Cmq of a 2.6 m chord at 40 m/s): refused, as the other way round */
        static const char *const rate_names[9] = {"CXq", "CZq", "Cmq", "CYp", "Clp", "Cnp", "CYr", "Clr", "Cnr"};
        int nd = d->rates == WISE_RATES_NONDIMENSIONAL, k = nd ? 0 : 1;
        if (r->rate_unit_line[k])
            return wisei_fail(r->err, WISE_E_PARSE, r->source, r->rate_unit_line[k],
                              "'%s' is given %s, but [aero] rates = %s reads the rate derivatives %s",
                              rate_names[r->rate_unit_key[k]], nd ? "in 1/(rad/s)" : "non-dimensional ('1')",
                              nd ? "nondimensional" : "per-rad-s",
                              nd ? "on q c/2V, p b/2V and r b/2V (give those values, unit 1)" : "in 1/(rad/s)");
    }
    if (d->aero == WISEI_AERO_TABLES && (!d->cl || !d->cd || !d->cm))
        return wisei_fail(r->err, WISE_E_PARSE, r->source, 0, "[aero] model = tables needs the cl, cd and cm tables");
    for (i = 0; i < d->nengines; i++) {
        const wisei_design_engine *e = &d->engine[i];
        if (e->law == WISE_THRUST_TABLE && !e->thrust)
            return wisei_fail(r->err, WISE_E_PARSE, r->source, e->line, "[engine %s] law = table needs a thrust table",
                              e->name);
        if (e->law == 1 && e->has_vp != 3)
            return wisei_fail(r->err, WISE_E_PARSE, r->source, e->line, "[engine %s] law = vp needs eta_p and v_static",
                              e->name);
    }
    for (i = 0; i < d->nsurfaces; i++) {
        char msg[256];
        if ((st = wisei_surface_finish(&d->surface[i], msg, sizeof msg)) != WISE_OK)
            return wisei_fail(r->err, st, r->source, d->surface_line[i], "%s", msg);
    }
    if (!(r->given & (1ull << K_CRUISE_SPEED)) != !(r->given & (1ull << K_CRUISE_HEIGHT)))
        return wisei_fail(r->err, WISE_E_PARSE, r->source, 0, "[craft] gives %s without %s: a cruise is both",
                          r->given & (1ull << K_CRUISE_SPEED) ? "cruise_speed" : "cruise_height",
                          r->given & (1ull << K_CRUISE_SPEED) ? "cruise_height" : "cruise_speed");
    if (!(r->given & (1ull << K_COCKPIT))) d->cockpit = (wise_vec3){0.25 * d->def.chord, 0, -0.1 * d->def.span};
    /* the wing's patch of the surface is centred at the MAC's mid-chord, (0.5 - xcg) c behind the CG */
    d->def.wing_x = -(0.5 - d->xcg) * d->def.chord;
    if ((st = wisei_design_hull_check(r)) != WISE_OK) return st;
    if (d->nsurfaces > 0) {
        /* the surfaces as a lattice once: crossings, zero areas and a surface in the water at rest
         * are the file's faults */
        wise_lattice *lat = NULL;
        wise_error_info e = wise_error_info_default();
        st = wise_design_lattice(d, 40.0, &lat, &e); /* any airspeed: the check reads the geometry */
        wise_lattice_destroy(lat);
        if (st != WISE_OK) return wisei_fail(r->err, st, r->source, 0, "%s", e.message);
    }
    return WISE_OK;
}

wise_status wisei_design_read(const char *text, size_t len, const char *source, wisei_design_open_fn open, void *ctx,
                              wise_design **out, wise_error_info *err)
{
    design_reader r;
    wise_status st;
    wisei_c_numbers cn;
    *out = NULL;
    memset(&r, 0, sizeof r);
    r.d = (wise_design *)malloc(sizeof *r.d);
    if (!r.d) return WISE_E_NOMEM;
    defaults(r.d);
    r.source = source;
    r.err = err;
    r.open = open;
    r.open_ctx = ctx;
    {
        /* the folder, for the tables' names in messages */
        const char *slash = strrchr(source, '/');
        size_t n = slash ? (size_t)(slash - source) : 0;
        if (n >= sizeof r.d->folder) n = sizeof r.d->folder - 1;
        memcpy(r.d->folder, source, n);
        r.d->folder[n] = '\0';
        if (!n) strcpy(r.d->folder, ".");
    }
    {
        /* the craft file itself is the first of the files it was read from */
        const char *slash = strrchr(source, '/');
        if ((st = wisei_design_note_file(r.d, slash ? slash + 1 : source)) != WISE_OK) {
            wise_design_destroy(r.d);
            return st;
        }
    }
    wisei_c_numbers_begin(&cn);
    st = wisei_ini_parse(text, len, source, MAX_BYTES, MAX_LINES, on_line, &r, err);
    if (st == WISE_OK) st = check(&r);
    wisei_c_numbers_end(&cn);
    while (r.nmeshes > 0) wise_hull_destroy(r.part_meshes[--r.nmeshes]);
    if (st != WISE_OK) {
        wise_design_destroy(r.d);
        return st;
    }
    *out = r.d;
    return WISE_OK;
}
