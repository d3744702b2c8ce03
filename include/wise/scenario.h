/* libwise: scenario files, the thesis' four flights, and their summaries.
 *
 * A scenario is a small INI-style text file (wise-scenario(5) documents every key):
 *   [run]      end (s), integrator (rk4|rk45), dt (s), rtol, atol, max_step (s), output_rate (Hz)
 *   [craft]    craft (a shipped craft's name: wise_design_builtin_name; default the first) or
 *              file (a craft folder, relative to the scenario file); mass (kg; default the
 *              craft's design mass); the options of design.h's vocabulary: thrust (table|esdu|vp),
 *              hydro (hull|tables|hull-table|none), rates, air (isa|sea-level), planing,
 *              added_mass, manoeuvring, wave_making (yes|no; planing = no is the thesis' on-water
 *              model, hydrostatics and friction)
 *   [initial]  kind = rest | trim | explicit; speed (m/s), height (H, m), turn_rate (deg/s) or
 *              bank (deg) for a trimmed turn; alpha, theta, phi, psi (deg), rates p q r (deg/s),
 *              elevator aileron rudder (deg) and power for an explicit start
 *   [schedule] CHANNEL = step|linear T:V T:V ...  (elevator, aileron, rudder in deg; power 0..1)
 *   [pilot]    HOLD = TARGET [from T0] [to T1]    (bank, sideslip, heading deg; height m;
 *              airspeed m/s)
 *   [events]   NAME = height VALUE|water FORCE up|down|either [stop]  (water: the hydro force,
 *              N: 'water 100 up' is the first touch of the water)
 *   [report]   at = T ...; drift = yes; turn = yes [from T]; tip = X Y Z (a wing tip in body
 *              axes, m); rest = yes
 * Angles are in degrees in the file; the library converts them. The reader refuses a malformed
 * file with its name, the line and the reason, and never reads past its stated limits: 64 KiB,
 * 1000 lines of at most 512 bytes, 64 breakpoints a channel, 8 events, 8 report times. */
#ifndef WISE_SCENARIO_H
#define WISE_SCENARIO_H

#include <stddef.h>
#include "base.h"
#include "run.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct wise_scenario wise_scenario;

/* Reads a scenario file. Errors: WISE_E_NULL, WISE_E_IO, WISE_E_LIMIT, WISE_E_PARSE, WISE_E_NOMEM;
 * err (may be NULL) says where and why. */
WISE_API wise_status wise_scenario_load(const char *path, wise_scenario **out, wise_error_info *err);

/* Parses scenario text; source names it in messages. Errors as wise_scenario_load. */
WISE_API wise_status wise_scenario_parse(const char *text, size_t length, const char *source,
                                         wise_scenario **out, wise_error_info *err);

/* Parses scenario text with nset overrides "SECTION.KEY=VALUE" applied first: a key the text
 * gives is replaced, one it does not is added. A fault in an override is reported with line 0
 * and the override in the message. Errors as wise_scenario_parse (a NUL byte in the text is
 * refused as it refuses one); WISE_E_PARSE also for an
 * override that is not SECTION.KEY=VALUE or a key set twice, WISE_E_LIMIT for more than 64 of
 * them. */
WISE_API wise_status wise_scenario_parse_set(const char *text, size_t length, const char *source,
                                             const char *const *set, size_t nset, wise_scenario **out,
                                             wise_error_info *err);

/* One of the shipped thesis scenarios, compiled in from data/scenarios/: "takeoff", "cruise",
 * "turn", "turn-open-loop", "landing", "landing-planing". Errors: WISE_E_NULL, WISE_E_ARGUMENT (no such name),
 * WISE_E_NOMEM. */
WISE_API wise_status wise_scenario_builtin(const char *name, wise_scenario **out);

/* The names of the shipped scenarios, NULL after the last: wise_scenario_builtin_name(0), ... */
WISE_API const char *wise_scenario_builtin_name(size_t index);

/* The text of a shipped scenario, as data/scenarios/NAME.scn holds it (static, NUL-terminated),
 * to read or to start a scenario of one's own from; NULL for no such name (or NULL). */
WISE_API const char *wise_scenario_builtin_text(const char *name);

/* Flies the scenario with another craft: a shipped craft's name or a craft folder (a path from
 * the current directory), as if its [craft] section named it, its options kept. Errors:
 * WISE_E_NULL, wise_design_open's, WISE_E_PARSE (the scenario's schedule exceeds that craft's
 * control limits: err names the schedule's line); the scenario is unchanged on error. */
WISE_API wise_status wise_scenario_set_craft(wise_scenario *scenario, const char *name_or_path, wise_error_info *err);

/* Destroys a scenario. NULL is a no-op. */
WISE_API void wise_scenario_destroy(wise_scenario *scenario);

/* The scenario's name and one-line title (static until the scenario is destroyed); "" for a
 * NULL scenario, never NULL. */
WISE_API const char *wise_scenario_name(const wise_scenario *scenario);
WISE_API const char *wise_scenario_title(const wise_scenario *scenario);

/* The craft the scenario flies, as wise_craft_load takes it: a shipped craft's name or its
 * folder's path (static until the scenario is destroyed or its craft set); "" for NULL. */
WISE_API const char *wise_scenario_craft(const wise_scenario *scenario);

/* How a scenario is flown: its [run] section, and whether it schedules controls or holds any
 * pilot loop. Append-only; size from wise_scenario_info_default(). */
typedef struct wise_scenario_info {
    size_t size;        /* sizeof(wise_scenario_info) */
    double t_end;       /* s */
    int integrator;     /* a wise_integrator */
    double dt;          /* RK4 step, RK45 first step, s */
    double rtol, atol;  /* RK45 tolerances */
    double output_rate; /* records per second */
    int scheduled;      /* nonzero: a [schedule] drives some control */
    int pilot;          /* nonzero: a [pilot] hold is enabled */
} wise_scenario_info;

/* A zeroed wise_scenario_info with size set. */
WISE_API wise_scenario_info wise_scenario_info_default(void);

/* The scenario's run settings. Errors: WISE_E_NULL, WISE_E_SIZE. */
WISE_API wise_status wise_scenario_get_info(const wise_scenario *scenario, wise_scenario_info *out);

/* Builds the scenario's craft and its initial state (at rest, trimmed, or as given), as
 * wise_scenario_run flies them: for a host that flies the scenario itself. The caller destroys
 * both. Errors: WISE_E_NULL, the trim's errors, WISE_E_NOMEM; both are NULL on failure. */
WISE_API wise_status wise_scenario_setup(const wise_scenario *scenario, wise_craft **craft, wise_state **state);

/* The scenario's [schedule] as a new schedule (empty if it has none; the caller destroys it).
 * Errors: WISE_E_NULL, WISE_E_NOMEM; *out is NULL on failure. */
WISE_API wise_status wise_scenario_schedule(const wise_scenario *scenario, wise_schedule **out);

/* The scenario's [pilot] holds on the default gains (wise_pilot_def_default()), into *out
 * (out->size must be set). Errors: WISE_E_NULL, WISE_E_SIZE. */
WISE_API wise_status wise_scenario_pilot(const wise_scenario *scenario, wise_pilot_def *out);

#define WISE_SUMMARY_MAX 40
#define WISE_SUMMARY_KEY_MAX 64 /* a key's bytes with its NUL */

/* One summary figure: "label: value unit". Frozen. */
typedef struct wise_summary_line {
    char label[64];
    double value;
    char unit[16];
} wise_summary_line;

/* What a scenario run reports. Append-only; size from wise_summary_default(). */
typedef struct wise_summary {
    size_t size;       /* sizeof(wise_summary) */
    wise_status run_status; /* how the run itself ended (WISE_OK, or the step's error) */
    double t_end;      /* s */
    size_t count;      /* lines used */
    wise_summary_line line[WISE_SUMMARY_MAX];
    /* --- since 0.3.0: how a run that failed in flight failed; a summary from before these fields
     * is not told (run_status WISE_OK: nothing failed) --- */
    int source;                /* what failed, as wise_run_result.source */
    wise_status source_status; /* its own status, as wise_run_result.source_status */
    double fail_time;          /* s, as wise_run_result.fail_time */
    long steps;                /* the integration steps completed */
    int diverged;              /* nonzero: the integration diverged (wise_run_result.diverged) */
    char failure[256];         /* wise_run_describe's sentence for a failed run; "" when run_status is WISE_OK */
    unsigned char circular[WISE_SUMMARY_MAX]; /* nonzero: line i is an angle on a circle (a heading, 0 to
                                                 360 deg), whose mean and spread over many runs are circular */
    /* --- since 0.3.0: a summary from before this field has no keys --- */
    /* line[i]'s stable key: lower case, digits and '_' ("liftoff_time", "speed_at_25", "end_speed").
     * A label may be reworded from one release to the next; a key is not. An event's key is its
     * name with '-' dropped and other characters turned into '_' ("lift-off" gives
     * "liftoff_time" and "liftoff_distance"); a report time's has '_' for a decimal point
     * ("speed_at_25_5"). */
    char key[WISE_SUMMARY_MAX][WISE_SUMMARY_KEY_MAX];
} wise_summary;

/* A cleared summary with size set (source WISE_SOURCE_NONE). */
WISE_API wise_summary wise_summary_default(void);

/* The value of the line whose label is label. Errors: WISE_E_NULL, WISE_E_ARGUMENT (no such line). */
WISE_API wise_status wise_summary_get(const wise_summary *summary, const char *label, double *out);

/* The index of the line whose key is key (see wise_summary.key), into *index. Errors: WISE_E_NULL,
 * WISE_E_SIZE (a summary too small to hold the keys: one from an older header), WISE_E_ARGUMENT (no such
 * key). */
WISE_API wise_status wise_summary_find(const wise_summary *summary, const char *key, size_t *index);

/* The value of the line whose key is key, into *out (NaN: a figure not reached). Errors as
 * wise_summary_find. */
WISE_API wise_status wise_summary_value(const wise_summary *summary, const char *key, double *out);

/* Builds the scenario's craft and initial state, flies it, and fills the summary; the time
 * history goes to csv (NULL: none) at the scenario's output rate, refusing to replace an
 * existing file unless overwrite is nonzero; sink (may be NULL) receives it too. A run that
 * fails in flight (the craft diverges) still returns WISE_OK here with summary->run_status set
 * and the summary up to that point. Errors: WISE_E_NULL, WISE_E_SIZE, WISE_E_EXISTS, WISE_E_IO,
 * the trim's errors (a trimmed start that cannot be trimmed), WISE_E_NOMEM. */
WISE_API wise_status wise_scenario_run(const wise_scenario *scenario, const char *csv, int overwrite,
                                       const wise_sink *sink, wise_summary *summary);

#ifdef __cplusplus
}
#endif
#endif /* WISE_SCENARIO_H */
