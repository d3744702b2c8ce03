/* Flying a scenario: its craft and start, its schedule, pilot and events, and the summary
 * figures computed on the fly from the recorded samples. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "io/scenario.h"
#include "design_int.h"
#include "wise/hydro.h"
#include "wise/trim.h"
#include "io/clocale.h"
#include "run/recorder.h"
#include "core/internal.h"
#include "core/rotation.h"
#include "core/vec.h"
#include "core/sized.h"

typedef struct embedded_file { const char *name, *text; } embedded_file;
extern const embedded_file wisei_builtin_scenarios[];

wise_status wise_scenario_builtin(const char *name, wise_scenario **out)
{
    size_t i;
    if (!name || !out) return WISE_E_NULL;
    *out = NULL;
    for (i = 0; wisei_builtin_scenarios[i].name; i++)
        if (strcmp(wisei_builtin_scenarios[i].name, name) == 0)
            return wise_scenario_parse(wisei_builtin_scenarios[i].text, strlen(wisei_builtin_scenarios[i].text),
                                       name, out, NULL);
    return WISE_E_ARGUMENT;
}

const char *wise_scenario_builtin_text(const char *name)
{
    size_t i;
    if (!name) return NULL;
    for (i = 0; wisei_builtin_scenarios[i].name; i++)
        if (strcmp(wisei_builtin_scenarios[i].name, name) == 0) return wisei_builtin_scenarios[i].text;
    return NULL;
}

const char *wise_scenario_builtin_name(size_t index)
{
    size_t i;
    for (i = 0; wisei_builtin_scenarios[i].name; i++)
        if (i == index) return wisei_builtin_scenarios[i].name;
    return NULL;
}

wise_summary wise_summary_default(void)
{
    wise_summary s;
    memset(&s, 0, sizeof s);
    s.size = sizeof s;
    s.source = WISE_SOURCE_NONE;
    return s;
}

wise_status wise_summary_get(const wise_summary *s, const char *label, double *out)
{
    size_t i;
    if (!s || !label || !out) return WISE_E_NULL;
    for (i = 0; i < s->count && i < WISE_SUMMARY_MAX; i++)
        if (strcmp(s->line[i].label, label) == 0) {
            *out = s->line[i].value;
            return WISE_OK;
        }
    return WISE_E_ARGUMENT;
}

wise_status wise_summary_find(const wise_summary *s, const char *key, size_t *index)
{
    size_t i;
    if (!s || !key || !index) return WISE_E_NULL;
    if (s->size < offsetof(wise_summary, key) + sizeof s->key) return WISE_E_SIZE;
    for (i = 0; i < s->count && i < WISE_SUMMARY_MAX; i++)
        if (strcmp(s->key[i], key) == 0) {
            *index = i;
            return WISE_OK;
        }
    return WISE_E_ARGUMENT;
}

wise_status wise_summary_value(const wise_summary *s, const char *key, double *out)
{
    size_t i;
    wise_status st;
    if (!out) return WISE_E_NULL;
    if ((st = wise_summary_find(s, key, &i)) != WISE_OK) return st;
    *out = s->line[i].value;
    return WISE_OK;
}

void wisei_summary_key(const char *name, char *key, size_t size)
{
    size_t n = 0;
    int gap = 0;
    for (; *name && n + 1 < size; name++) {
        char c = *name;
        if (c >= 'A' && c <= 'Z') c = (char)(c - 'A' + 'a');
        if ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9')) {
            if (gap && n > 0 && n + 2 < size) key[n++] = '_';
            key[n++] = c;
            gap = 0;
        } else if (c != '-') {
            gap = 1;
        }
    }
    key[n] = '\0';
}

/* A figure: its key (printf-style, see wise_summary.key), label and unit. */
static void add(wise_summary *s, const char *key, const char *label, double value, const char *unit)
{
    wise_summary_line *l;
    if (s->count >= WISE_SUMMARY_MAX) return;
    snprintf(s->key[s->count], sizeof s->key[0], "%s", key);
    l = &s->line[s->count++];
    snprintf(l->label, sizeof l->label, "%s", label);
    l->value = value;
    snprintf(l->unit, sizeof l->unit, "%s", unit);
}

/* A heading, 0 to 360 deg: its line is marked circular. A heading a rounding short of 360 deg
 * (359.99999999999983 from a heading of -2e-13 deg) is 0, so that no build reports 360. */
static void add_circular(wise_summary *s, const char *key, const char *label, double value, const char *unit)
{
    if (s->count < WISE_SUMMARY_MAX) s->circular[s->count] = 1;
    if (value > 360.0 - 1e-9) value = 0.0;
    add(s, key, label, value, unit);
}

/* The running figures: fed every record. */
typedef struct tracker {
    const wise_scenario *sc;
    const wise_sink *next[2];
    double t_prev, at_dist[8];
    wise_record at_rec[8];
    int have_first;
    double v0, h0, dv, dh;
    double hmin, hmax, bmin, bmax, tip_min;
    double fit[10]; /* sums for the circle fit */
    double psi_prev, turned; /* heading change, unwrapped */
    double path;             /* distance flown along the path, m */
    long nrec;
    wise_record last;
} tracker;

static wise_status track(void *ctx, const wise_record *r)
{
    tracker *k = (tracker *)ctx;
    const wise_scenario *sc = k->sc;
    size_t i;
    wise_status st;
    for (i = 0; i < 2; i++)
        if (k->next[i] && (st = k->next[i]->write(k->next[i]->ctx, r)) != WISE_OK) return st;
    if (!k->have_first) {
        k->have_first = 1;
        k->v0 = r->airspeed;
        k->h0 = r->height;
        k->hmin = k->bmin = k->tip_min = INFINITY;
        k->hmax = k->bmax = -INFINITY;
        for (i = 0; i < 8; i++) k->at_dist[i] = INFINITY;
        k->psi_prev = r->euler.psi;
    }
    k->turned += remainder(r->euler.psi - k->psi_prev, 2.0 * WISEI_PI);
    k->psi_prev = r->euler.psi;
    k->dv = fmax(k->dv, fabs(r->airspeed - k->v0));
    k->dh = fmax(k->dh, fabs(r->height - k->h0));
    for (i = 0; i < sc->nat; i++)
        if (fabs(r->time - sc->at[i]) < k->at_dist[i]) {
            k->at_dist[i] = fabs(r->time - sc->at[i]);
            k->at_rec[i] = *r;
        }
    if (sc->turn_report && r->time >= sc->turn_from) {
        double x = r->pos_ned.x, y = r->pos_ned.y, z = x * x + y * y;
        double *f = k->fit;
        f[0] += 1; f[1] += x; f[2] += y; f[3] += x * x; f[4] += y * y; f[5] += x * y;
        f[6] += z; f[7] += x * z; f[8] += y * z;
        k->hmin = fmin(k->hmin, r->height);
        k->hmax = fmax(k->hmax, r->height);
        k->bmin = fmin(k->bmin, r->euler.phi);
        k->bmax = fmax(k->bmax, r->euler.phi);
    }
    if (sc->has_tip) {
        wise_mat3 C;
        int side;
        wisei_dcm_from_euler(&r->euler, &C);
        for (side = -1; side <= 1; side += 2) {
            wise_vec3 tip = v3(sc->tip.x, side * fabs(sc->tip.y), sc->tip.z);
            double z = r->pos_ned.z + m3_tmul(&C, tip).z;
            k->tip_min = fmin(k->tip_min, -z);
        }
    }
    if (k->nrec++) k->path += v3_norm(v3_sub(r->pos_ned, k->last.pos_ned));
    k->last = *r;
    return WISE_OK;
}

/* Kasa's algebraic circle fit: x^2 + y^2 + D x + E y + F = 0 in the least-squares sense. */
static double circle_radius(const double *f)
{
    double A[9] = {f[3], f[5], f[1], f[5], f[4], f[2], f[1], f[2], f[0]}, b[3] = {-f[7], -f[8], -f[6]};
    double det, x[3];
    int i;
    det = A[0] * (A[4] * A[8] - A[5] * A[7]) - A[1] * (A[3] * A[8] - A[5] * A[6]) + A[2] * (A[3] * A[7] - A[4] * A[6]);
    if (!(fabs(det) > 0)) return NAN;
    for (i = 0; i < 3; i++) {
        double M[9];
        int j;
        memcpy(M, A, sizeof M);
        for (j = 0; j < 3; j++) M[j * 3 + i] = b[j];
        x[i] = (M[0] * (M[4] * M[8] - M[5] * M[7]) - M[1] * (M[3] * M[8] - M[5] * M[6]) +
                M[2] * (M[3] * M[7] - M[4] * M[6])) / det;
    }
    return sqrt(fmax(0.0, 0.25 * (x[0] * x[0] + x[1] * x[1]) - x[2]));
}

/* The scenario's craft and initial state into *craft and *state (both set, possibly partly
 * built, on failure: the caller destroys them). */
static wise_status build(const wise_scenario *sc, wise_craft **craft, wise_state **state)
{
    wise_craft_def d = wise_craft_def_default();
    wise_trim_request q = wise_trim_request_default();
    wise_trim_result res = wise_trim_result_default();
    wise_status st;
    if ((st = wise_design_build(sc->design, &sc->opt, craft, NULL)) != WISE_OK) return st;
    wise_craft_get_def(*craft, &d);
    if ((st = wise_state_create(*craft, state)) != WISE_OK) return st;
    q.mass = sc->mass;
    /* the start is trimmed on calm water in still air; the sea and the wind act from t = 0 */
    if (sc->init == SC_INIT_REST) {
        q.kind = WISE_TRIM_REST;
        if ((st = wise_trim(*craft, &q, &res, *state)) != WISE_OK) return st;
        return wisei_scenario_environment(sc, *craft);
    }
    if (sc->init == SC_INIT_TRIM) {
        q.kind = sc->turn ? WISE_TRIM_TURN : WISE_TRIM_LEVEL;
        q.airspeed = sc->speed; /* NaN: the craft's cruise, which the reader checked it has */
        q.height = sc->height;
        q.turn_rate = sc->turn_rate;
        q.bank = sc->bank;
        if ((st = wise_trim(*craft, &q, &res, *state)) != WISE_OK) return st;
        return wisei_scenario_environment(sc, *craft);
    }
    {
        wise_euler e = {sc->phi, sc->theta, sc->psi};
        double V = isnan(sc->speed) ? d.cruise_speed : sc->speed, H = isnan(sc->height) ? d.cruise_height : sc->height;
        wise_vec3 v = {V * cos(sc->alpha), 0.0, V * sin(sc->alpha)};
        if ((st = wise_state_set_mass(*state, sc->mass > 0 ? sc->mass : d.mass)) != WISE_OK ||
            (st = wise_state_set_pos_ned(*state, v3(0, 0, -(H + d.float_height)))) != WISE_OK ||
            (st = wise_state_set_euler(*state, e)) != WISE_OK || (st = wise_state_set_vel_body(*state, v)) != WISE_OK ||
            (st = wise_state_set_rates_body(*state, sc->rates_body)) != WISE_OK ||
            (st = wise_state_set_controls(*state, sc->controls)) != WISE_OK)
            return st;
    }
    return wisei_scenario_environment(sc, *craft);
}

/* A figure whose key is made from text (an event's name, a report time): wisei_summary_key(). */
static void add_named(wise_summary *s, const char *key_text, const char *label, double value, const char *unit)
{
    char key[WISE_SUMMARY_KEY_MAX];
    wisei_summary_key(key_text, key, sizeof key);
    add(s, key, label, value, unit);
}

static void summarise(const wise_scenario *sc, const tracker *k, const wise_run_result *r, wise_summary *s)
{
    char label[64], key[WISE_SUMMARY_KEY_MAX];
    size_t i, j;
    add(s, "end_time", "end time", r->t_end, "s");
    for (i = 0; i < sc->nevents; i++) {
        double t = NAN, x = NAN;
        for (j = 0; j < r->nhits && j < WISE_MAX_EVENT_HITS; j++)
            if (r->hits[j].index == (int)i) {
                t = r->hits[j].time;
                x = r->hits[j].y[0];
                break;
            }
        if (sc->events[i].kind == WISE_EVENT_HEIGHT)
            snprintf(label, sizeof label, "%s (H = %g m)", sc->event_name[i], sc->events[i].value);
        else
            snprintf(label, sizeof label, "%s (water force %g N)", sc->event_name[i], sc->events[i].value);
        snprintf(key, sizeof key, "%s time", sc->event_name[i]);
        add_named(s, key, label, t, "s");
        snprintf(label, sizeof label, "%s distance", sc->event_name[i]);
        add_named(s, label, label, x, "m");
    }
    for (i = 0; i < sc->nat; i++) {
        int seen = k->at_dist[i] < 0.5 / (sc->output_rate > 0 ? sc->output_rate : 50.0) + 1e-9;
        snprintf(label, sizeof label, "V at %g s", sc->at[i]);
        snprintf(key, sizeof key, "speed at %g", sc->at[i]);
        add_named(s, key, label, seen ? k->at_rec[i].airspeed : NAN, "m/s");
        snprintf(label, sizeof label, "H at %g s", sc->at[i]);
        snprintf(key, sizeof key, "height at %g", sc->at[i]);
        add_named(s, key, label, seen ? k->at_rec[i].height : NAN, "m");
        snprintf(label, sizeof label, "distance at %g s", sc->at[i]);
        snprintf(key, sizeof key, "distance at %g", sc->at[i]);
        add_named(s, key, label, seen ? k->at_rec[i].pos_ned.x : NAN, "m");
    }
    if (sc->drift) {
        add(s, "speed_drift", "V drift (largest |V - V0|)", k->dv, "m/s");
        add(s, "height_drift", "H drift (largest |H - H0|)", k->dh, "m");
    }
    if (sc->turn_report) {
        add(s, "turn_radius", "turn radius", k->fit[0] >= 3 ? circle_radius(k->fit) : NAN, "m");
        add(s, "bank_min", "bank min", k->bmin * 180.0 / WISEI_PI, "deg");
        add(s, "bank_max", "bank max", k->bmax * 180.0 / WISEI_PI, "deg");
        add(s, "height_min", "H min", k->hmin, "m");
        add(s, "height_max", "H max", k->hmax, "m");
        add(s, "heading_change", "heading change", k->turned * 180.0 / WISEI_PI, "deg");
    }
    if (sc->has_tip) add(s, "tip_clearance", "wing tip clearance (least)", k->tip_min, "m");
    /* Where every flight ends, whatever its [report] asks: the CLI warns from these. */
    add(s, "end_speed", "end V", k->last.airspeed, "m/s");
    add(s, "end_height", "end H", k->last.height, "m");
    add(s, "end_north", "end x (north)", k->last.pos_ned.x, "m");
    add(s, "end_east", "end y (east)", k->last.pos_ned.y, "m");
    add(s, "path_flown", "path flown", k->path, "m");
    add_circular(s, "end_heading", "end heading", k->last.heading_deg, "deg");
    if (!sc->turn_report) add(s, "heading_change", "heading change", k->turned * 180.0 / WISEI_PI, "deg");
    add(s, "end_bank", "end bank", k->last.bank_deg, "deg");
    add(s, "end_sideslip", "end sideslip", k->last.sideslip_deg, "deg");
    add(s, "end_pitch", "end pitch", k->last.euler.theta * 180.0 / WISEI_PI, "deg");
    if (sc->rest) {
        add(s, "rest_speed", "V at end", k->last.airspeed, "m/s");
        add(s, "rest_height", "H at end", k->last.height, "m");
        add(s, "rest_pitch", "theta at end", k->last.euler.theta * 180.0 / WISEI_PI, "deg");
    }
}

void wisei_scenario_figures(const wise_scenario *sc, wise_summary *s)
{
    tracker k;
    wise_run_result r = wise_run_result_default();
    wisei_c_numbers cn;
    size_t i;
    memset(&k, 0, sizeof k);
    *s = wise_summary_default();
    wisei_c_numbers_begin(&cn);
    summarise(sc, &k, &r, s);
    wisei_c_numbers_end(&cn);
    for (i = 0; i < s->count; i++) s->line[i].value = NAN;
    s->t_end = NAN;
}

wise_scenario_info wise_scenario_info_default(void)
{
    WISEI_RETURN_SIZED(wise_scenario_info);
}

wise_status wise_scenario_get_info(const wise_scenario *sc, wise_scenario_info *out)
{
    wise_scenario_info v = wise_scenario_info_default();
    int i;
    if (!sc || !out) return WISE_E_NULL;
    if (!WISEI_SIZE_OK(wise_scenario_info, out->size)) return WISE_E_SIZE;
    v.t_end = sc->t_end;
    v.integrator = sc->integrator;
    v.dt = sc->dt;
    v.rtol = sc->rtol;
    v.atol = sc->atol;
    v.output_rate = sc->output_rate > 0 ? sc->output_rate : 50.0;
    for (i = 0; i < SC_HOLDS; i++) v.pilot |= sc->hold[i].enabled;
    for (i = 0; i < WISE_CHANNEL_COUNT; i++) v.scheduled |= sc->ch[i].n > 0;
    WISEI_PUT(wise_scenario_info, out, &v);
    return WISE_OK;
}

wise_status wise_scenario_setup(const wise_scenario *sc, wise_craft **craft, wise_state **state)
{
    wise_craft *c = NULL;
    wise_state *s = NULL;
    wise_status st;
    if (craft) *craft = NULL;
    if (state) *state = NULL;
    if (!sc || !craft || !state) return WISE_E_NULL;
    if ((st = build(sc, &c, &s)) != WISE_OK) {
        wise_state_destroy(s);
        wise_craft_destroy(c);
        return st;
    }
    *craft = c;
    *state = s;
    return WISE_OK;
}

wise_status wise_scenario_schedule(const wise_scenario *sc, wise_schedule **out)
{
    wise_schedule *sched = NULL;
    wise_status st;
    int c;
    if (out) *out = NULL;
    if (!sc || !out) return WISE_E_NULL;
    if ((st = wise_schedule_create(&sched)) != WISE_OK) return st;
    for (c = 0; c < WISE_CHANNEL_COUNT; c++)
        if (sc->ch[c].n && (st = wise_schedule_set(sched, c, sc->ch[c].t, sc->ch[c].v, sc->ch[c].n, sc->ch[c].interp)) != WISE_OK) {
            wise_schedule_destroy(sched);
            return st;
        }
    *out = sched;
    return WISE_OK;
}

wise_status wise_scenario_pilot(const wise_scenario *sc, wise_pilot_def *out)
{
    wise_pilot_def p = wise_pilot_def_default();
    if (!sc || !out) return WISE_E_NULL;
    if (!WISEI_SIZE_OK(wise_pilot_def, out->size)) return WISE_E_SIZE;
    /* the craft's own gains (its [pilot] section) */
    memcpy((char *)&p + offsetof(wise_pilot_def, rate), (const char *)&sc->design->pilot + offsetof(wise_pilot_def, rate),
           sizeof p - offsetof(wise_pilot_def, rate));
    p.bank = sc->hold[SC_HOLD_BANK];
    p.sideslip = sc->hold[SC_HOLD_SIDESLIP];
    p.height = sc->hold[SC_HOLD_HEIGHT];
    p.airspeed = sc->hold[SC_HOLD_AIRSPEED];
    p.heading = sc->hold[SC_HOLD_HEADING];
    WISEI_PUT(wise_pilot_def, out, &p);
    return WISE_OK;
}

wise_status wise_scenario_run(const wise_scenario *sc, const char *csv, int overwrite, const wise_sink *sink,
                              wise_summary *out)
{
    wise_summary whole = wise_summary_default(), *summary = &whole; /* the caller's may be older, smaller */
    wise_craft *craft = NULL;
    wise_state *state = NULL;
    wise_schedule *sched = NULL;
    wise_control_law law = wise_control_law_default();
    wise_sink file = wise_sink_default(), tsink = wise_sink_default();
    wise_run_def rd = wise_run_def_default();
    wise_run_result res = wise_run_result_default();
    tracker k;
    wise_status st;
    int i, pilot = 0;
    if (!sc || !out) return WISE_E_NULL;
    if (sink && !wisei_sink_ok(sink))
        return WISE_E_RANGE;
    if (!WISEI_SIZE_OK(wise_summary, out->size)) return WISE_E_SIZE;
    memset(&k, 0, sizeof k);
    k.sc = sc;
    if ((st = wise_scenario_setup(sc, &craft, &state)) != WISE_OK) goto done;
    if ((st = wise_scenario_schedule(sc, &sched)) != WISE_OK) goto done;
    for (i = 0; i < SC_HOLDS; i++) pilot |= sc->hold[i].enabled;
    if (pilot) {
        wise_pilot_def p = wise_pilot_def_default();
        wise_craft_def d = wise_craft_def_default();
        wise_craft_get_def(craft, &d);
        wise_scenario_pilot(sc, &p);
        if ((st = wise_pilot_create(&p, &d.limits, &law)) != WISE_OK) goto done;
        rd.law = &law;
    }
    if (csv && (st = wise_sink_csv(csv, overwrite, &file)) != WISE_OK) goto done;
    k.next[0] = csv ? &file : NULL;
    k.next[1] = sink;
    tsink.ctx = &k;
    tsink.write = track;
    rd.t_end = sc->t_end;
    rd.integrator = sc->integrator;
    rd.dt = sc->dt;
    rd.rtol = sc->rtol;
    rd.atol = sc->atol;
    rd.max_step = sc->max_step;
    rd.schedule = sched;
    rd.events = sc->events;
    rd.nevents = sc->nevents;
    rd.sink = &tsink;
    rd.output_rate = sc->output_rate > 0 ? sc->output_rate : 50.0;
    summary->run_status = wise_run(craft, state, &rd, &res);
    summary->t_end = res.t_end;
    summary->source = res.source;
    summary->source_status = res.source_status;
    summary->fail_time = res.fail_time;
    summary->steps = res.steps;
    summary->diverged = res.diverged;
    if (summary->run_status != WISE_OK)
        wise_run_describe(summary->run_status, &res, summary->failure, sizeof summary->failure);
    {
        wisei_c_numbers cn; /* labels as "V at 31 s", "H = 0.72 m" in every locale */
        wisei_c_numbers_begin(&cn);
        summarise(sc, &k, &res, summary);
        wisei_c_numbers_end(&cn);
    }
    st = WISE_OK;
done:
    /* The time history is the run's output: a file that could not be completed is an error. */
    if (wise_sink_finish(&file) != WISE_OK && st == WISE_OK) st = WISE_E_IO;
    wise_control_law_release(&law);
    wise_schedule_destroy(sched);
    wise_state_destroy(state);
    wise_craft_destroy(craft);
    WISEI_PUT(wise_summary, out, summary);
    return st;
}
