/* libwise: the state of a craft, and attitude conversions.
 *
 * A wise_state is opaque: time, CG position (local horizon frame), body velocity, body rates,
 * attitude quaternion, mass (fuel burns off) and the controls in force. It does not point to a
 * craft: the same state can be stepped on any craft. Setters validate their input and change
 * nothing when they fail. */
#ifndef WISE_STATE_H
#define WISE_STATE_H

#include "base.h"
#include "craft.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct wise_state wise_state;

/* The number of integrated state variables: position 3, velocity 3, rates 3, quaternion 4,
 * mass 1, in that order (wise_state_get_vector). */
#define WISE_STATE_DIM 14

/* Creates a state at rest for a craft: t = 0, at the origin, level, at the craft's design mass,
 * controls zero. Errors: WISE_E_NULL, WISE_E_NOMEM. *out is NULL on failure. */
WISE_API wise_status wise_state_create(const wise_craft *craft, wise_state **out);

/* Destroys a state. NULL is a no-op. */
WISE_API void wise_state_destroy(wise_state *state);

/* Copies src into dst (both created by the library). Errors: WISE_E_NULL. */
WISE_API wise_status wise_state_copy(wise_state *dst, const wise_state *src);

/* Simulation time, s. Errors: WISE_E_NULL, WISE_E_NONFINITE. */
WISE_API wise_status wise_state_set_time(wise_state *state, double time);
WISE_API wise_status wise_state_get_time(const wise_state *state, double *out);

/* CG position in the local horizon frame (x north, y east, z down; water at z = 0), m.
 * Errors: WISE_E_NULL, WISE_E_NONFINITE (set). */
WISE_API wise_status wise_state_set_pos_ned(wise_state *state, wise_vec3 pos);
WISE_API wise_status wise_state_get_pos_ned(const wise_state *state, wise_vec3 *out);

/* CG velocity in body axes (u, v, w), m/s. Errors: WISE_E_NULL, WISE_E_NONFINITE (set). */
WISE_API wise_status wise_state_set_vel_body(wise_state *state, wise_vec3 vel);
WISE_API wise_status wise_state_get_vel_body(const wise_state *state, wise_vec3 *out);

/* CG velocity in the local horizon frame, m/s (read only: it follows from attitude and u, v, w).
 * Errors: WISE_E_NULL. */
WISE_API wise_status wise_state_get_vel_ned(const wise_state *state, wise_vec3 *out);

/* Angular velocity in body axes (p, q, r), rad/s. Errors: WISE_E_NULL, WISE_E_NONFINITE (set). */
WISE_API wise_status wise_state_set_rates_body(wise_state *state, wise_vec3 rates);
WISE_API wise_status wise_state_get_rates_body(const wise_state *state, wise_vec3 *out);

/* Attitude as a quaternion; set normalises it. Errors: WISE_E_NULL, WISE_E_NONFINITE and
 * WISE_E_RANGE (a zero quaternion) on set. */
WISE_API wise_status wise_state_set_quat(wise_state *state, wise_quat q);
WISE_API wise_status wise_state_get_quat(const wise_state *state, wise_quat *out);

/* Attitude as 3-2-1 Euler angles, rad (set: eq. 2-17; get: eq. 2-16). Errors: WISE_E_NULL,
 * WISE_E_NONFINITE (set). */
WISE_API wise_status wise_state_set_euler(wise_state *state, wise_euler e);
WISE_API wise_status wise_state_get_euler(const wise_state *state, wise_euler *out);

/* Attitude as the DCM C_bh, local horizon -> body (eq. 2-15); read only. Errors: WISE_E_NULL. */
WISE_API wise_status wise_state_get_dcm(const wise_state *state, wise_mat3 *out);

/* Mass, kg. Errors: WISE_E_NULL, WISE_E_NONFINITE and WISE_E_MASS (<= 0) on set. */
WISE_API wise_status wise_state_set_mass(wise_state *state, double mass);
WISE_API wise_status wise_state_get_mass(const wise_state *state, double *out);

/* Controls in force: deflections in rad within +-pi/2, power 0..1. Errors: WISE_E_NULL,
 * WISE_E_NONFINITE and WISE_E_RANGE on set. */
WISE_API wise_status wise_state_set_controls(wise_state *state, wise_controls controls);
WISE_API wise_status wise_state_get_controls(const wise_state *state, wise_controls *out);

/* The integrated variables as a vector of WISE_STATE_DIM doubles (order: see WISE_STATE_DIM).
 * Errors: WISE_E_NULL. */
WISE_API wise_status wise_state_get_vector(const wise_state *state, double out[WISE_STATE_DIM]);

/* Sets the integrated variables from a vector; checks all of it (finite, mass > 0, quaternion
 * not zero) before writing any of it. The quaternion is stored as given (not normalised).
 * Errors: WISE_E_NULL, WISE_E_NONFINITE, WISE_E_MASS, WISE_E_RANGE (a zero quaternion). */
WISE_API wise_status wise_state_set_vector(wise_state *state, const double in[WISE_STATE_DIM]);

/* Quaternion of Euler angles (eq. 2-17), with q0 >= 0. Errors: WISE_E_NULL, WISE_E_NONFINITE. */
WISE_API wise_status wise_quat_from_euler(wise_euler e, wise_quat *out);

/* Euler angles of a quaternion (eq. 2-16; normalised first; theta from atan2 so it stays
 * accurate near +-90 deg). Errors: WISE_E_NULL, WISE_E_NONFINITE, WISE_E_RANGE (zero). */
WISE_API wise_status wise_euler_from_quat(wise_quat q, wise_euler *out);

/* DCM C_bh of a quaternion (eq. 2-15; normalised first). Errors as wise_euler_from_quat. */
WISE_API wise_status wise_dcm_from_quat(wise_quat q, wise_mat3 *out);

/* DCM C_bh of Euler angles (eq. 2-1). Errors: WISE_E_NULL, WISE_E_NONFINITE. */
WISE_API wise_status wise_dcm_from_euler(wise_euler e, wise_mat3 *out);

#ifdef __cplusplus
}
#endif
#endif /* WISE_STATE_H */
