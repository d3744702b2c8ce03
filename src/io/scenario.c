/* The scenario reader: an INI-style file (see scenario.h), every line checked. */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "scenario.h"
#include "errinfo.h"
#include "csv.h"
#include "core/vec.h"
#include "clocale.h"
#include "design_int.h"

#define MAX_BYTES (64 * 1024)
#define MAX_LINES 1000
#define MAX_LINE 512
#define MAX_KEYS 128 /* distinct keys in a file: a valid one has at most about 60 */

typedef struct seen_key {
    char name[96]; /* section.key */
    long line;
} seen_key;

typedef struct reader {
    wise_scenario *s;
    const char *source;
    long line;
    wise_error_info *err;
    char section[32];
    seen_key seen[MAX_KEYS];
    int nseen;
} reader;

#define FAIL(...) wisei_fail(rd->err, WISE_E_PARSE, rd->source, rd->line, __VA_ARGS__)



static wise_status number(reader *rd, const char *key, const char *text, double lo, double hi, double *out)
{
    if (!wisei_parse_number(text, out)) return FAIL("'%s' needs a number, not '%s'", key, text);
    if (*out < lo || *out > hi) return FAIL("'%s' = %s is outside %g to %g", key, text, lo, hi);
    return WISE_OK;
}

static wise_status one_number(reader *rd, const char *key, char *val, double lo, double hi, double *out)
{
    char *w[2];
    int n = wisei_words(val, w, 1);
    if (n != 1) return FAIL("'%s' takes one number", key);
    return number(rd, key, w[0], lo, hi, out);
}

static wise_status choice(reader *rd, const char *key, const char *val, const char *const *names, int *out)
{
    int i;
    for (i = 0; names[i]; i++)
        if (strcmp(val, names[i]) == 0) {
            *out = i;
            return WISE_OK;
        }
    return FAIL("'%s' cannot be '%s'", key, val);
}

static wise_status key_run(reader *rd, const char *k, char *v)
{
    static const char *const integ[] = {"rk4", "rk45", NULL};
    wise_scenario *s = rd->s;
    if (strcmp(k, "end") == 0) return one_number(rd, k, v, 0.01, 3600, &s->t_end);
    if (strcmp(k, "dt") == 0) return one_number(rd, k, v, 1e-5, 0.1, &s->dt);
    if (strcmp(k, "rtol") == 0) return one_number(rd, k, v, 1e-12, 1e-2, &s->rtol);
    if (strcmp(k, "atol") == 0) return one_number(rd, k, v, 1e-14, 1e-2, &s->atol);
    if (strcmp(k, "max_step") == 0) return one_number(rd, k, v, 1e-5, 10, &s->max_step);
    if (strcmp(k, "output_rate") == 0) return one_number(rd, k, v, 0, 1000, &s->output_rate);
    if (strcmp(k, "integrator") == 0) return choice(rd, k, wisei_trim(v), integ, &s->integrator);
    if (strcmp(k, "name") == 0) {
        if (strlen(v) >= sizeof s->name || !*v) return FAIL("'name' must be 1 to %zu characters", sizeof s->name - 1);
        strcpy(s->name, v);
        return WISE_OK;
    }
    if (strcmp(k, "title") == 0) {
        if (strlen(v) >= sizeof s->title) return FAIL("'title' is longer than %zu characters", sizeof s->title - 1);
        strcpy(s->title, v);
        return WISE_OK;
    }
    return FAIL("unknown key '%s' in [run]", k);
}

static wise_status yes(reader *rd, const char *k, char *v, int *out)
{
    v = wisei_trim(v);
    if (strcmp(v, "yes") == 0) *out = 1;
    else if (strcmp(v, "no") == 0) *out = 0;
    else return FAIL("'%s' must be yes or no", k);
    return WISE_OK;
}

static wise_status key_craft(reader *rd, const char *k, char *v)
{
    wise_scenario *s = rd->s;
    wise_status st;
    v = wisei_trim(v);
    if (strcmp(k, "mass") == 0) return one_number(rd, k, v, 100, 100000, &s->mass);
    if (strcmp(k, "craft") == 0 || strcmp(k, "file") == 0) {
        if (s->craft_line) return FAIL("[craft] takes craft or file, not both");
        if (strlen(v) >= sizeof s->craft) return FAIL("'%s' is longer than %zu characters", k, sizeof s->craft - 1);
        strcpy(s->craft, v);
        s->craft_file = k[0] == 'f';
        s->craft_line = rd->line;
        return WISE_OK;
    }
    /* the options: design.h's one vocabulary */
    if ((st = wise_craft_option_set(&s->opt, k, v)) == WISE_OK) return WISE_OK;
    if (st == WISE_E_RANGE) {
        char words[160] = "";
        size_t i, n;
        const char *w;
        for (i = 0; (w = wise_craft_option_word(k, i)) != NULL; i++) {
            n = strlen(words);
            snprintf(words + n, sizeof words - n, "%s%s", i ? ", " : "", w);
        }
        return FAIL("'%s' cannot be '%s' (%s)", k, v, words);
    }
    return FAIL("unknown key '%s' in [craft] (craft, file, mass, thrust, hydro, rates, air, planing, added_mass, "
                "manoeuvring, wave_making)", k);
}

static wise_status key_initial(reader *rd, const char *k, char *v)
{
    static const char *const kinds[] = {"rest", "trim", "explicit", NULL};
    wise_scenario *s = rd->s;
    wise_status st;
    double d;
    if (strcmp(k, "kind") == 0) return choice(rd, k, wisei_trim(v), kinds, &s->init);
    if (strcmp(k, "speed") == 0) return one_number(rd, k, v, 0, 150, &s->speed);
    if (strcmp(k, "height") == 0) return one_number(rd, k, v, -2, 1000, &s->height);
    if (strcmp(k, "power") == 0) return one_number(rd, k, v, 0, 1, &s->controls.power);
    if (strcmp(k, "turn_rate") == 0) {
        if ((st = one_number(rd, k, v, -60, 60, &d)) != WISE_OK) return st;
        s->turn_rate = d * WISEI_DEG;
        s->turn = 1;
        return WISE_OK;
    }
    {
        static const char *const angles[] = {"bank", "alpha", "theta", "phi", "psi", "p", "q", "r",
                                             "elevator", "aileron", "rudder", NULL};
        double *dst[11];
        int i;
        dst[0] = &s->bank; dst[1] = &s->alpha; dst[2] = &s->theta; dst[3] = &s->phi; dst[4] = &s->psi;
        dst[5] = &s->rates_body.x; dst[6] = &s->rates_body.y; dst[7] = &s->rates_body.z;
        dst[8] = &s->controls.elevator; dst[9] = &s->controls.aileron; dst[10] = &s->controls.rudder;
        for (i = 0; angles[i]; i++)
            if (strcmp(k, angles[i]) == 0) {
                if ((st = one_number(rd, k, v, -180, 180, &d)) != WISE_OK) return st;
                *dst[i] = d * WISEI_DEG;
                if (i == 0) s->turn = 1;
                return WISE_OK;
            }
    }
    return FAIL("unknown key '%s' in [initial]", k);
}

static wise_status key_schedule(reader *rd, const char *k, char *v)
{
    static const char *const ch[] = {"elevator", "aileron", "rudder", "power", NULL}, *const modes[] = {"step", "linear", NULL};
    char *w[SC_POINTS + 2];
    int c, mode, n, i;
    wise_status st;
    struct sc_channel *sc;
    if ((st = choice(rd, "schedule channel", k, ch, &c)) != WISE_OK) return st;
    n = wisei_words(v, w, SC_POINTS + 1);
    if (n < 0) return FAIL("'%s' has more than %d breakpoints", k, SC_POINTS);
    if (n < 2) return FAIL("'%s' needs 'step' or 'linear' and at least one T:V breakpoint", k);
    if ((st = choice(rd, k, w[0], modes, &mode)) != WISE_OK) return st;
    sc = &rd->s->ch[c];
    rd->s->sched_line[c] = rd->line;
    sc->interp = mode;
    sc->n = (size_t)(n - 1);
    for (i = 1; i < n; i++) {
        char *colon = strchr(w[i], ':');
        double t, val;
        if (!colon) return FAIL("breakpoint '%s' of '%s' must read TIME:VALUE", w[i], k);
        *colon = '\0';
        if ((st = number(rd, k, w[i], -1e6, 1e6, &t)) != WISE_OK) return st;
        if (c == WISE_CHANNEL_POWER) {
            if ((st = number(rd, k, colon + 1, 0, 1, &val)) != WISE_OK) return st;
        } else {
            /* within the craft's limits: checked with this line once the craft is known */
            if ((st = number(rd, k, colon + 1, -90, 90, &val)) != WISE_OK) return st;
            val *= WISEI_DEG;
        }
        if (i > 1 && !(t > sc->t[i - 2])) return FAIL("the times of '%s' must increase (%s after %g)", k, w[i], sc->t[i - 2]);
        sc->t[i - 1] = t;
        sc->v[i - 1] = val;
    }
    return WISE_OK;
}

static wise_status key_pilot(reader *rd, const char *k, char *v)
{
    static const char *const holds[] = {"bank", "sideslip", "height", "airspeed", "heading", NULL};
    char *w[6];
    int h, n, i;
    wise_status st;
    wise_hold *hold;
    if ((st = choice(rd, "pilot hold", k, holds, &h)) != WISE_OK) return st;
    n = wisei_words(v, w, 5);
    if (n != 1 && n != 3 && n != 5) return FAIL("'%s' must read TARGET [from T0] [to T1]", k);
    hold = &rd->s->hold[h];
    hold->enabled = 1;
    hold->t_start = -1e9;
    hold->t_end = 1e9;
    if ((st = number(rd, k, w[0], -1e4, 1e4, &hold->target)) != WISE_OK) return st;
    if (h == SC_HOLD_BANK || h == SC_HOLD_SIDESLIP || h == SC_HOLD_HEADING) hold->target *= WISEI_DEG;
    for (i = 1; i < n; i += 2) {
        double t;
        if ((st = number(rd, k, w[i + 1], -1e6, 1e6, &t)) != WISE_OK) return st;
        if (strcmp(w[i], "from") == 0) hold->t_start = t;
        else if (strcmp(w[i], "to") == 0) hold->t_end = t;
        else return FAIL("'%s': expected 'from' or 'to', not '%s'", k, w[i]);
    }
    if (!(hold->t_end > hold->t_start)) return FAIL("'%s' ends before it starts", k);
    return WISE_OK;
}

/* An event's figures are keyed by its name (wisei_summary_key): two names with one key, or the
 * key of the run's own end time, would make two figures with one key. */
static wise_status event_key_free(reader *rd, const char *name)
{
    char key[64], other[64];
    size_t i;
    wisei_summary_key(name, key, sizeof key);
    if (!*key) return FAIL("event name '%s' needs a letter or a digit", name);
    if (strcmp(key, "end") == 0) return FAIL("event name '%s' is taken by the run's end time", name);
    for (i = 0; i < rd->s->nevents; i++) {
        wisei_summary_key(rd->s->event_name[i], other, sizeof other);
        if (strcmp(key, other) == 0)
            return FAIL("events '%s' and '%s' would have one key '%s'", rd->s->event_name[i], name, key);
    }
    return WISE_OK;
}

static wise_status key_events(reader *rd, const char *k, char *v)
{
    static const char *const dirs[] = {"down", "either", "up", NULL};
    wise_scenario *s = rd->s;
    char *w[5];
    int n = wisei_words(v, w, 4), d;
    wise_event *e;
    wise_status st;
    if (s->nevents == SC_EVENTS) return FAIL("more than %d events", SC_EVENTS);
    if (strlen(k) >= sizeof s->event_name[0]) return FAIL("event name '%s' is too long", k);
    if ((st = event_key_free(rd, k)) != WISE_OK) return st;
    if (n < 3 || (strcmp(w[0], "height") != 0 && strcmp(w[0], "water") != 0) || (n == 4 && strcmp(w[3], "stop") != 0))
        return FAIL("event '%s' must read 'height VALUE|water FORCE up|down|either [stop]'", k);
    e = &s->events[s->nevents];
    memset(e, 0, sizeof *e);
    e->kind = strcmp(w[0], "height") == 0 ? WISE_EVENT_HEIGHT : WISE_EVENT_HYDRO_FORCE;
    if ((st = number(rd, k, w[1], e->kind == WISE_EVENT_HEIGHT ? -10 : 0, e->kind == WISE_EVENT_HEIGHT ? 1000 : 1e7,
                     &e->value)) != WISE_OK)
        return st;
    if ((st = choice(rd, k, w[2], dirs, &d)) != WISE_OK) return st;
    e->direction = d - 1;
    e->stop = n == 4;
    strcpy(s->event_name[s->nevents], k);
    e->name = s->event_name[s->nevents];
    s->nevents++;
    return WISE_OK;
}

static wise_status key_report(reader *rd, const char *k, char *v)
{
    wise_scenario *s = rd->s;
    char *w[SC_TIMES + 1];
    int n, i;
    wise_status st;
    if (strcmp(k, "at") == 0) {
        n = wisei_words(v, w, SC_TIMES);
        if (n < 1) return FAIL("'at' needs 1 to %d times", SC_TIMES);
        for (i = 0; i < n; i++)
            if ((st = number(rd, k, w[i], 0, 1e6, &s->at[i])) != WISE_OK) return st;
        s->nat = (size_t)n;
        return WISE_OK;
    }
    if (strcmp(k, "drift") == 0) return yes(rd, k, v, &s->drift);
    if (strcmp(k, "rest") == 0) return yes(rd, k, v, &s->rest);
    if (strcmp(k, "turn") == 0) {
        n = wisei_words(v, w, 3);
        if (n < 1 || strcmp(w[0], "yes") != 0 || (n != 1 && (n != 3 || strcmp(w[1], "from") != 0)))
            return FAIL("'turn' must read 'yes [from T]'");
        s->turn_report = 1;
        if (n == 3) return number(rd, k, w[2], 0, 1e6, &s->turn_from);
        return WISE_OK;
    }
    if (strcmp(k, "tip") == 0) {
        n = wisei_words(v, w, 3);
        if (n != 3) return FAIL("'tip' must read X Y Z (body axes, m)");
        if ((st = number(rd, k, w[0], -50, 50, &s->tip.x)) != WISE_OK ||
            (st = number(rd, k, w[1], -50, 50, &s->tip.y)) != WISE_OK ||
            (st = number(rd, k, w[2], -50, 50, &s->tip.z)) != WISE_OK)
            return st;
        s->has_tip = 1;
        return WISE_OK;
    }
    return FAIL("unknown key '%s' in [report]", k);
}

static wise_status parse_line(reader *rd, char *line)
{
    char *eq, *k, *v, *hash = strchr(line, '#');
    if (hash) *hash = '\0';
    line = wisei_trim(line);
    if (!*line) return WISE_OK;
    if (*line == '[') {
        char *close = strchr(line, ']');
        static const char *const sections[] = {"run", "craft", "initial", "schedule", "pilot", "events", "report",
                                                 "sea", "wind", NULL};
        int i;
        if (!close || close[1] != '\0') return FAIL("a section header must read [NAME]");
        *close = '\0';
        for (i = 0; sections[i]; i++)
            if (strcmp(line + 1, sections[i]) == 0) break;
        if (!sections[i]) return FAIL("unknown section [%s]", line + 1);
        strcpy(rd->section, line + 1);
        return WISE_OK;
    }
    eq = strchr(line, '=');
    if (!eq) return FAIL("expected 'key = value' or a [section]");
    *eq = '\0';
    k = wisei_trim(line);
    v = wisei_trim(eq + 1);
    if (!*k) return FAIL("a key is missing before '='");
    if (!*v) return FAIL("'%s' has no value", k);
    if (!rd->section[0]) return FAIL("'%s' comes before any [section]", k);
    {
        /* a key given twice is a mistake: which of the two was meant cannot be known */
        char name[96];
        int i;
        snprintf(name, sizeof name, "%s.%.60s", rd->section, k);
        for (i = 0; i < rd->nseen; i++)
            if (strcmp(rd->seen[i].name, name) == 0)
                return FAIL("'%s' in [%s] is already given on line %ld", k, rd->section, rd->seen[i].line);
        if (rd->nseen == MAX_KEYS)
            return wisei_fail(rd->err, WISE_E_LIMIT, rd->source, rd->line, "more than %d keys", MAX_KEYS);
        strcpy(rd->seen[rd->nseen].name, name);
        rd->seen[rd->nseen++].line = rd->line;
    }
    if (strcmp(rd->section, "run") == 0) return key_run(rd, k, v);
    if (strcmp(rd->section, "craft") == 0) return key_craft(rd, k, v);
    if (strcmp(rd->section, "initial") == 0) return key_initial(rd, k, v);
    if (strcmp(rd->section, "schedule") == 0) return key_schedule(rd, k, v);
    if (strcmp(rd->section, "pilot") == 0) return key_pilot(rd, k, v);
    if (strcmp(rd->section, "events") == 0) return key_events(rd, k, v);
    if (strcmp(rd->section, "sea") == 0 || strcmp(rd->section, "wind") == 0) {
        char msg[256];
        if (wisei_scenario_env_key(rd->s, rd->section, k, v, msg, sizeof msg) != WISE_OK) return FAIL("%s", msg);
        return WISE_OK;
    }
    return key_report(rd, k, v);
}

static void defaults(wise_scenario *s)
{
    memset(s, 0, sizeof *s);
    strcpy(s->name, "scenario");
    s->t_end = 10.0;
    s->dt = 1e-3;
    s->rtol = 1e-8;
    s->atol = 1e-9;
    s->max_step = wise_run_def_default().max_step; /* 0.05 s */
    s->output_rate = 20.0;
    s->integrator = WISE_INTEGRATOR_RK4;
    s->mass = 0.0;
    s->opt = wise_craft_options_default();
    s->init = SC_INIT_REST;
    s->speed = NAN; /* the craft's cruise */
    s->height = NAN;
    wisei_scenario_env_defaults(s);
}

/* Whole-file checks: what each start needs. */
static wise_status check(reader *rd)
{
    wise_scenario *s = rd->s;
    rd->line = 0;
    if (s->init == SC_INIT_TRIM && !isnan(s->speed) && !(s->speed > 0.0)) return FAIL("a trimmed start needs speed > 0");
    if (s->init == SC_INIT_TRIM && s->turn && s->turn_rate == 0.0 && s->bank == 0.0)
        return FAIL("a trimmed turn needs turn_rate or bank");
    if (s->hold[SC_HOLD_HEADING].enabled && !s->hold[SC_HOLD_BANK].enabled)
        return FAIL("the heading hold steers through the bank: add a bank hold");
    {
        char msg[256];
        if (wisei_scenario_env_check(s, msg, sizeof msg) != WISE_OK) return FAIL("%s", msg);
    }
    return WISE_OK;
}

/* The same craft as the shared scenario's: its design may be borrowed. */
static int same_craft(const wise_scenario *a, const wise_scenario *b)
{
    return a->craft_file == b->craft_file && strcmp(a->craft, b->craft) == 0 && (!a->craft_file || strcmp(a->dir, b->dir) == 0);
}

/* The schedule's deflections within the craft's limits, each refusal on its schedule's line. */
static wise_status check_limits(reader *rd, const wise_craft_def *d)
{
    static const char *const names[] = {"elevator", "aileron", "rudder"};
    const double lo[3] = {d->limits.elevator_min, d->limits.aileron_min, d->limits.rudder_min};
    const double hi[3] = {d->limits.elevator_max, d->limits.aileron_max, d->limits.rudder_max};
    const wise_scenario *s = rd->s;
    size_t c, i;
    if (s->init != SC_INIT_REST && (isnan(s->speed) || isnan(s->height)) && !(d->cruise_speed > 0.0)) {
        rd->line = 0;
        return FAIL("[initial] kind = %s needs speed and height: the craft gives no cruise ([craft] cruise_speed)",
                    s->init == SC_INIT_TRIM ? "trim" : "explicit");
    }
    for (c = 0; c < 3; c++)
        for (i = 0; i < s->ch[c].n; i++)
            if (s->ch[c].v[i] < lo[c] - 1e-11 || s->ch[c].v[i] > hi[c] + 1e-11) {
                rd->line = s->sched_line[c];
                return FAIL("'%s' = %g deg at %g s is beyond the craft's %s limits (%g to %g deg)", names[c],
                            s->ch[c].v[i] / WISEI_DEG, s->ch[c].t[i], names[c], lo[c] / WISEI_DEG, hi[c] / WISEI_DEG);
            }
    return WISE_OK;
}

/* The craft the [craft] section names, read once when the scenario is (or borrowed). */
static wise_status resolve_craft(reader *rd, const wise_scenario *shared)
{
    wise_scenario *s = rd->s;
    wise_error_info e = wise_error_info_default();
    wise_craft_options o;
    wise_status st;
    rd->line = s->craft_line;
    if (!s->craft[0]) strcpy(s->craft, wise_design_builtin_name(0));
    if (shared && shared->design && (shared->craft_set || same_craft(s, shared))) {
        /* a craft set on the shared scenario replaces every run's own */
        s->design = shared->design;
        if (shared->craft_set) {
            strcpy(s->craft, shared->craft);
            s->craft_file = 0;
            s->craft_set = 1;
        }
    } else {
        if (s->craft_file) {
            char path[520];
            if (s->craft[0] != '/' && s->dir_long)
                return FAIL("the craft folder '%s' is relative to the scenario's folder, whose path is longer than %zu "
                            "characters", s->craft, sizeof s->dir - 1);
            if (s->craft[0] == '/' || !s->dir[0]) snprintf(path, sizeof path, "%s", s->craft);
            else snprintf(path, sizeof path, "%s/%s", s->dir, s->craft);
            st = wise_design_load(path, &s->own_design, &e);
            if (st == WISE_OK && strlen(path) < sizeof s->craft) strcpy(s->craft, path); /* as the runs will find it */
        } else {
            st = wise_design_builtin(s->craft, &s->own_design);
            if (st == WISE_E_ARGUMENT) {
                char names[200] = "";
                size_t i, n;
                for (i = 0; wise_design_builtin_name(i); i++) {
                    n = strlen(names);
                    snprintf(names + n, sizeof names - n, "%s%s", i ? ", " : "", wise_design_builtin_name(i));
                }
                return FAIL("no shipped craft '%s' (%s; a folder: file = PATH)", s->craft, names);
            }
        }
        if (st == WISE_E_NOMEM) return st;
        if (st != WISE_OK) {
            if (e.line > 0) return FAIL("the craft %s: %s:%ld: %s", s->craft, e.source, e.line, e.message);
            return FAIL("the craft %s: %s", s->craft, e.message[0] ? e.message : wise_status_str(st));
        }
        s->design = s->own_design;
    }
    if ((st = check_limits(rd, &s->design->def)) != WISE_OK) return st;
    /* a table of the hull built once here serves every craft made from this design */
    o = s->opt;
    if (o.hydro == WISE_OPTION_OWN) o.hydro = s->design->hydro_model;
    if (o.hydro == WISE_HYDRO_HULL_TABLE && s->own_design) return wisei_design_prepare(s->own_design);
    return WISE_OK;
}

wise_status wise_scenario_parse(const char *text, size_t len, const char *source, wise_scenario **out,
                                wise_error_info *err)
{
    return wisei_scenario_parse_with(text, len, source, NULL, out, err);
}

wise_status wisei_scenario_use_design(wise_scenario *s, const char *ref, const wise_design *shared, wise_design *own,
                                      wise_error_info *err)
{
    reader rd;
    wise_status st;
    wise_scenario keep = *s;
    memset(&rd, 0, sizeof rd);
    rd.s = s;
    rd.source = s->name;
    rd.err = err;
    s->design = shared ? shared : own;
    if ((st = check_limits(&rd, &s->design->def)) != WISE_OK) {
        *s = keep; /* unchanged on error */
        wise_design_destroy(own);
        return st;
    }
    if (!shared && s->opt.hydro == WISE_HYDRO_HULL_TABLE && (st = wisei_design_prepare(own)) != WISE_OK) {
        *s = keep;
        wise_design_destroy(own);
        return st;
    }
    wise_design_destroy(keep.own_design);
    s->own_design = own;
    snprintf(s->craft, sizeof s->craft, "%s", ref);
    s->craft_file = 0; /* resolved already: no folder of the scenario's to start from */
    s->craft_set = 1;
    return WISE_OK;
}

wise_status wise_scenario_set_craft(wise_scenario *s, const char *what, wise_error_info *err)
{
    wise_design *d = NULL;
    wise_status st;
    if (!s || !what) return WISE_E_NULL;
    if ((st = wise_design_open(what, &d, err)) != WISE_OK) return st;
    return wisei_scenario_use_design(s, what, NULL, d, err);
}

wise_status wisei_scenario_parse_with(const char *text, size_t len, const char *source, const wise_scenario *shared,
                                      wise_scenario **out, wise_error_info *err)
{
    reader rd;
    char line[MAX_LINE + 2];
    size_t i = 0;
    wise_status st = WISE_OK;
    wisei_c_numbers cn;
    if (!out) return WISE_E_NULL;
    *out = NULL;
    if (!text) return WISE_E_NULL;
    memset(&rd, 0, sizeof rd);
    rd.source = source ? source : "<text>";
    rd.err = err;
    if (len > MAX_BYTES) return wisei_fail(err, WISE_E_LIMIT, rd.source, 0, "larger than %d bytes", MAX_BYTES);
    if (memchr(text, '\0', len)) return wisei_fail(err, WISE_E_PARSE, rd.source, 0, "the text holds a NUL byte");
    rd.s = (wise_scenario *)malloc(sizeof *rd.s);
    if (!rd.s) return WISE_E_NOMEM;
    defaults(rd.s);
    {
        /* a relative craft path starts at the scenario file's folder */
        const char *slash = source ? strrchr(source, '/') : NULL;
        if (slash && (size_t)(slash - source) < sizeof rd.s->dir)
            snprintf(rd.s->dir, sizeof rd.s->dir, "%.*s", (int)(slash - source), source);
        else if (slash) rd.s->dir_long = 1; /* never the current folder instead */
        if (slash == source) strcpy(rd.s->dir, "/");
    }
    wisei_c_numbers_begin(&cn); /* the messages' numbers too: "outside 0.01 to 3600" */
    while (i < len && st == WISE_OK) {
        size_t n = 0;
        rd.line++;
        if (rd.line > MAX_LINES) { st = wisei_fail(err, WISE_E_LIMIT, rd.source, rd.line, "more than %d lines", MAX_LINES); break; }
        while (i < len && text[i] != '\n') {
            if (n > MAX_LINE) { st = wisei_fail(err, WISE_E_LIMIT, rd.source, rd.line, "the line is longer than %d bytes", MAX_LINE); break; }
            line[n++] = text[i++];
        }
        if (st != WISE_OK) break;
        i++;
        line[n] = '\0';
        st = parse_line(&rd, line);
    }
    if (st == WISE_OK) st = check(&rd);
    if (st == WISE_OK) st = resolve_craft(&rd, shared);
    wisei_c_numbers_end(&cn);
    if (st != WISE_OK) {
        wise_scenario_destroy(rd.s);
        return st;
    }
    *out = rd.s;
    return WISE_OK;
}

wise_status wise_scenario_load(const char *path, wise_scenario **out, wise_error_info *err)
{
    char *buf;
    size_t n, k;
    wise_status st;
    const char *base;
    if (!out) return WISE_E_NULL;
    *out = NULL;
    if (!path) return WISE_E_NULL;
    if ((st = wisei_read_file(path, MAX_BYTES, &buf, &n, err)) != WISE_OK) return st;
    st = wise_scenario_parse(buf, n, path, out, err);
    free(buf);
    if (st == WISE_OK && strcmp((*out)->name, "scenario") == 0) {
        /* unnamed: the file's stem */
        base = strrchr(path, '/');
        base = base ? base + 1 : path;
        for (k = 0; base[k] && base[k] != '.' && k + 1 < sizeof (*out)->name; k++) (*out)->name[k] = base[k];
        (*out)->name[k] = '\0';
    }
    return st;
}

void wise_scenario_destroy(wise_scenario *s)
{
    if (!s) return;
    wise_design_destroy(s->own_design);
    free(s);
}

/* Never NULL: a host that prints the name of a scenario it failed to load prints nothing. */
const char *wise_scenario_name(const wise_scenario *s) { return s ? s->name : ""; }
const char *wise_scenario_title(const wise_scenario *s) { return s ? s->title : ""; }
const char *wise_scenario_craft(const wise_scenario *s) { return s ? s->craft : ""; }
