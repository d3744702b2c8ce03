/* libwise: trim (steady flight and rest on the water).
 *
 * Newton iterations with a backtracking line search on the equations of motion, a Jacobian by
 * central differences and the library's own dense solver. Three kinds:
 *   WISE_TRIM_LEVEL  straight level flight at an airspeed and height H: solves alpha (= theta),
 *                    elevator and power so that u', w' and q' vanish;
 *   WISE_TRIM_TURN   a steady level coordinated turn (no lateral specific force from the air and
 *                    thrust) at an airspeed, H and turn rate, or bank: solves alpha, sideslip,
 *                    theta, bank (or turn rate), elevator, aileron, rudder and power so that all
 *                    six body accelerations and the climb rate vanish;
 *   WISE_TRIM_REST   floating at rest: solves the CG altitude and pitch so that w' and q' vanish,
 *                    engine at idle.
 * Controls stay within the craft's limits and power within 0..1; alpha within -8..16 deg, where
 * the WiSE-8's tables have data (past 16 deg lies the stall they do not describe). */
#ifndef WISE_TRIM_H
#define WISE_TRIM_H

#include <stddef.h>
#include "base.h"
#include "craft.h"
#include "state.h"

#ifdef __cplusplus
extern "C" {
#endif

/* What to trim. */
typedef enum wise_trim_kind {
    WISE_TRIM_LEVEL = 0,
    WISE_TRIM_TURN = 1,
    WISE_TRIM_REST = 2
} wise_trim_kind;

/* A trim request. Append-only; start from wise_trim_request_default(). */
typedef struct wise_trim_request {
    size_t size;        /* sizeof(wise_trim_request) */
    int kind;           /* a wise_trim_kind */
    double airspeed;    /* m/s (level, turn); NaN: the craft's cruise (wise_craft_def) */
    double height;      /* H, m (level, turn); NaN: the craft's cruise height */
    double turn_rate;   /* rad/s, positive to the right (turn; 0: use bank) */
    double bank;        /* rad, positive right wing down (turn, when turn_rate is 0) */
    double mass;        /* kg; 0: the craft's design mass */
    double tolerance;   /* stop when the residual norm is below this, m/s^2 */
    int max_iterations; /* Newton iterations at most */
    /* --- since 0.2.0: a caller built before these fields gets their defaults --- */
    double alpha_min, alpha_max; /* rad: the range searched for alpha, where the craft's aero
                                    data holds (default -8 to 16 deg, the WiSE-8's tables) */
} wise_trim_request;

/* Which unknown stopped a trim at its limit (wise_trim_result.limit). */
typedef enum wise_trim_limit {
    WISE_TRIM_LIMIT_NONE = 0,
    WISE_TRIM_LIMIT_ALPHA = 1,    /* alpha at alpha_min or alpha_max */
    WISE_TRIM_LIMIT_ELEVATOR = 2,
    WISE_TRIM_LIMIT_AILERON = 3,
    WISE_TRIM_LIMIT_RUDDER = 4,
    WISE_TRIM_LIMIT_POWER = 5,    /* power at 0 or 1 */
    WISE_TRIM_LIMIT_BANK = 6,     /* bank at +-80 deg */
    WISE_TRIM_LIMIT_SIDESLIP = 7, /* beta at +-0.5 rad */
    WISE_TRIM_LIMIT_PITCH = 8,    /* theta at +-0.5 rad */
    WISE_TRIM_LIMIT_HEIGHT = 9    /* rest: the floating height's search range */
} wise_trim_limit;

/* What came out. Append-only. */
typedef struct wise_trim_result {
    size_t size;            /* sizeof(wise_trim_result) */
    double alpha;           /* rad */
    double beta;            /* rad */
    double theta;           /* rad */
    double phi;             /* rad */
    double turn_rate;       /* rad/s */
    double height;          /* H, m */
    wise_controls controls; /* rad, rad, rad, fraction */
    double thrust;          /* N, the propulsion slot's x force */
    double residual;        /* norm of the residual accelerations at the end, m/s^2 */
    int iterations;         /* Newton iterations taken */
    /* --- since 0.2.0 --- */
    int limit;              /* a wise_trim_limit: what held the best attempt at its limit */
    int limit_side;         /* -1 at its lower limit, +1 at its upper, 0 none */
    /* --- since 0.3.0 --- */
    double airspeed;        /* m/s: the request's or the craft's cruise (0 at rest) */
} wise_trim_result;

/* The static name of a wise_trim_limit ("elevator", "power", ...); "none"; "unknown" otherwise. */
WISE_API const char *wise_trim_limit_name(int limit);

/* Defaults: level, at the craft's cruise speed and height (NaN), design mass, tolerance 1e-9 m/s^2, 60 iterations, alpha
 * from -8 to 16 deg. */
WISE_API wise_trim_request wise_trim_request_default(void);

/* A zeroed result with size set. */
WISE_API wise_trim_result wise_trim_result_default(void);

/* Trims the craft. The result is written in every case once the request is valid: the best
 * attempt, its residual, and (on WISE_E_SATURATED or WISE_E_NOSOLUTION) which unknown held it at
 * which limit; state (may be NULL) receives the trimmed state on success only. Errors:
 * WISE_E_NULL, WISE_E_SIZE, WISE_E_ARGUMENT (speed or height NaN for a craft with no cruise),
 * WISE_E_NONFINITE, WISE_E_RANGE (airspeed <= 0 for flight, H < 0,
 * mass < 0, unknown kind, alpha_min >= alpha_max, |bank| >= 1.4 rad for a turn given by its
 * bank), WISE_E_SATURATED (a control or power at its
 * limit without balance),
 * WISE_E_NOSOLUTION (alpha at its upper limit without lift enough: too slow to fly),
 * WISE_E_NOCONVERGE, and the equations' own errors. */
WISE_API wise_status wise_trim(const wise_craft *craft, const wise_trim_request *req,
                               wise_trim_result *result, wise_state *state);

#ifdef __cplusplus
}
#endif
#endif /* WISE_TRIM_H */
