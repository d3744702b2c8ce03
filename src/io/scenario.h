/* The parsed scenario (internal), shared by the reader and the runner. */
#ifndef WISE_IO_SCENARIO_H
#define WISE_IO_SCENARIO_H

#include "wise/scenario.h"
#include "wise/run.h"
#include "wise/env.h"
#include "wise/design.h"

#define SC_POINTS 64
#define SC_EVENTS 8
#define SC_TIMES 8

enum { SC_INIT_REST = 0, SC_INIT_TRIM = 1, SC_INIT_EXPLICIT = 2 };
enum { SC_HOLD_BANK, SC_HOLD_SIDESLIP, SC_HOLD_HEIGHT, SC_HOLD_AIRSPEED, SC_HOLD_HEADING, SC_HOLDS };

struct wise_scenario {
    char name[64], title[160];
    /* [run] */
    double t_end, dt, rtol, atol, output_rate;
    double max_step; /* RK45's largest step, s (wise_run_def.max_step) */
    int integrator;
    /* [craft] */
    double mass;               /* kg; 0: the craft's design mass */
    char craft[256];           /* a shipped craft's name, or (craft_file) a folder or craft.ini path */
    int craft_file;
    long craft_line;
    char dir[256];             /* the scenario file's folder: a relative craft path starts there */
    int dir_long;              /* that folder's path did not fit in dir: a relative craft path is refused */
    wise_craft_options opt;    /* the [craft] options (design.h's vocabulary) */
    const wise_design *design; /* the craft's design, resolved when the file is read */
    wise_design *own_design;   /* the same when this scenario read it; NULL when it is shared */
    int craft_set;             /* the craft was set after reading (wise_scenario_set_craft) */
    long sched_line[WISE_CHANNEL_COUNT];
    /* [initial] (SI after reading) */
    int init;
    double speed, height, turn_rate, bank, alpha, theta, phi, psi;
    wise_vec3 rates_body;
    wise_controls controls;
    int turn; /* a trimmed turn */
    /* [schedule] */
    struct sc_channel { size_t n; int interp; double t[SC_POINTS], v[SC_POINTS]; } ch[WISE_CHANNEL_COUNT];
    /* [pilot] */
    wise_hold hold[SC_HOLDS];
    /* [events] */
    size_t nevents;
    char event_name[SC_EVENTS][40];
    wise_event events[SC_EVENTS];
    /* [report] */
    size_t nat;
    double at[SC_TIMES];
    int drift, turn_report, rest, has_tip;
    double turn_from;
    wise_vec3 tip;
    /* [sea], [wind] */
    wise_sea_def sea;
    wise_wind_def wind;
    int roughness_from_sea; /* the wind's z0 from the sea state (the default) */
};

/* Parses as wise_scenario_parse, reusing shared's design (see wisei_scenario_parse_shared). */
wise_status wisei_scenario_parse_with(const char *text, size_t length, const char *source, const wise_scenario *shared,
                                      wise_scenario **out, wise_error_info *err);

/* Parses as wise_scenario_parse_set, reusing shared (may be NULL) as the craft's design when the
 * scenario names the same craft (a study's runs share one). The scenario must not outlive it. */
wise_status wisei_scenario_parse_shared(const char *text, size_t length, const char *source, const char *const *set,
                                        size_t nset, const wise_scenario *shared, wise_scenario **out,
                                        wise_error_info *err);

/* The scenario flies the craft of shared (borrowed) or own (taken, also on error) instead of
 * its own, ref naming it; refused, the scenario unchanged, when its schedule exceeds the new
 * craft's limits. */
wise_status wisei_scenario_use_design(wise_scenario *s, const char *ref, const wise_design *shared, wise_design *own,
                                      wise_error_info *err);

/* A key of [sea] or [wind] into s; WISE_E_PARSE with the reason in msg (scenario_env.c). */
wise_status wisei_scenario_env_key(wise_scenario *s, const char *section, const char *k, char *v, char *msg,
                                   size_t len);
/* The sections' defaults: calm water, still air. */
void wisei_scenario_env_defaults(wise_scenario *s);
/* Whole-file checks of the sections: a wave steeper than breaking. */
wise_status wisei_scenario_env_check(const wise_scenario *s, char *msg, size_t len);
/* Gives the craft the scenario's sea and wind. */
wise_status wisei_scenario_environment(const wise_scenario *s, wise_craft *craft);
/* A summary key from text (an event's name): letters lower-cased and digits kept, '-' dropped, any
 * other run of characters one '_' ("lift-off time" -> "liftoff_time"); scenario_run.c. */
void wisei_summary_key(const char *name, char *key, size_t size);

/* The figures a run of the scenario reports, labels, units and circular marks, every value NaN:
 * they follow from the scenario alone, not from its flight. */
void wisei_scenario_figures(const wise_scenario *sc, wise_summary *s);

#endif
