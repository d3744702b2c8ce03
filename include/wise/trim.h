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
    double airspeed;    /* m/s (level, turn) */
    double height;      /* H, m (level, turn) */
    double turn_rate;   /* rad/s, positive to the right (turn; 0: use bank) */
    double bank;        /* rad, positive right wing down (turn, when turn_rate is 0) */
    double mass;        /* kg; 0: the craft's design mass */
    double tolerance;   /* stop when the residual norm is below this, m/s^2 */
    int max_iterations; /* Newton iterations at most */
} wise_trim_request;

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
} wise_trim_result;

/* Defaults: level, 40 m/s, H 1.7 m, design mass, tolerance 1e-9 m/s^2, 60 iterations. */
WISE_API wise_trim_request wise_trim_request_default(void);

/* A zeroed result with size set. */
WISE_API wise_trim_result wise_trim_result_default(void);

/* Trims the craft. The result is written in every case once the request is valid, with the best
 * residual reached; state (may be NULL) receives the trimmed state on success only. Errors:
 * WISE_E_NULL, WISE_E_SIZE, WISE_E_NONFINITE, WISE_E_RANGE (airspeed <= 0 for flight, H < 0,
 * mass < 0, unknown kind), WISE_E_SATURATED (a control or power at its limit without balance),
 * WISE_E_NOSOLUTION (alpha at its upper limit without lift enough: too slow to fly),
 * WISE_E_NOCONVERGE, and the equations' own errors. */
WISE_API wise_status wise_trim(const wise_craft *craft, const wise_trim_request *req,
                               wise_trim_result *result, wise_state *state);

#ifdef __cplusplus
}
#endif
#endif /* WISE_TRIM_H */
