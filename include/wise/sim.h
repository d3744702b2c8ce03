/* libwise: derivatives, stepping, and force queries.
 *
 * The equations of motion are the thesis' eqs. 2-18 to 2-32 (Appendix A): translational
 * motion with the mass-rate term of eq. 2-20, rotational motion with the full inertia tensor,
 * its general inverse and its rate (eqs. 2-22 to 2-27), the quaternion kinematics of eq. 2-13
 * with its normalising gain, and the position rate from the transposed DCM. None of these
 * functions allocates, and none changes its state argument when it fails. */
#ifndef WISE_SIM_H
#define WISE_SIM_H

#include <stddef.h>
#include "base.h"
#include "craft.h"
#include "model.h"
#include "state.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The time derivative of a state. Frozen. */
typedef struct wise_derivative {
    wise_vec3 pos_ned_dot;    /* m/s, local horizon frame */
    wise_vec3 vel_body_dot;   /* m/s^2, body axes (d/dt of u, v, w) */
    wise_vec3 rates_body_dot; /* rad/s^2, body axes */
    wise_quat quat_dot;       /* 1/s */
    double mass_dot;          /* kg/s (minus the fuel flow) */
} wise_derivative;

/* The force query: the total wrench and each slot's share. Append-only; set size with
 * wise_forces_default(). */
typedef struct wise_forces {
    size_t size;                         /* sizeof(wise_forces) */
    wise_wrench total;                   /* sum of the slots: N, N m, body axes about the CG */
    wise_wrench slot[WISE_SLOT_COUNT];   /* each slot's share; zero for an empty slot */
    double fuel_flow;                    /* kg/s, from the propulsion slot */
} wise_forces;

/* A zeroed wise_forces with size set. */
WISE_API wise_forces wise_forces_default(void);

/* The flight condition of a state on a craft (what the models receive). out->size must be set
 * (wise_condition_default()). Errors: WISE_E_NULL, WISE_E_SIZE, WISE_E_NONFINITE (state),
 * WISE_E_RANGE (attitude quaternion zero), the atmosphere's status, WISE_E_MODEL (an
 * atmosphere that gives air that is not finite or not positive). */
WISE_API wise_status wise_craft_condition(const wise_craft *craft, const wise_state *state,
                                          wise_condition *out);

/* Every slot's wrench and the total for a state (out->size must be set). Errors: as
 * wise_craft_condition, WISE_E_MODEL (a model failed). *out is written only on success. */
WISE_API wise_status wise_craft_forces(const wise_craft *craft, const wise_state *state,
                                       wise_forces *out);

/* One slot's wrench for a state. An empty slot gives zero. Errors: as wise_craft_forces,
 * WISE_E_RANGE (slot). */
WISE_API wise_status wise_craft_slot_wrench(const wise_craft *craft, const wise_state *state,
                                            wise_slot slot, wise_wrench *out);

/* Which force model fails for a state, when wise_craft_forces or wise_step says WISE_E_MODEL:
 * *slot gets its wise_slot and *status the model's own status (WISE_E_NONFINITE when it
 * returned OK with a value that is not finite); *slot is -1 and *status WISE_OK when every model
 * answers. Errors: WISE_E_NULL, the condition's errors (as wise_craft_condition). */
WISE_API wise_status wise_craft_diagnose(const wise_craft *craft, const wise_state *state, int *slot,
                                         wise_status *status);

/* The full state derivative. Errors: as wise_craft_forces, WISE_E_MASS, WISE_E_INERTIA (the
 * tensor at the state's time is not positive definite), WISE_E_RANGE (a state so large that its
 * rates overflow); *out is written only on success. */
WISE_API wise_status wise_derivatives(const wise_craft *craft, const wise_state *state,
                                      wise_derivative *out);

/* Advances a state by one classic fixed-step RK4 step of dt seconds, controls held. Errors:
 * WISE_E_NULL, WISE_E_TIMESTEP (dt <= 0), WISE_E_NONFINITE (dt), the derivative's errors,
 * WISE_E_DIVERGED (the new state would not be finite). On error the state is unchanged. */
WISE_API wise_status wise_step(const wise_craft *craft, wise_state *state, double dt);

#ifdef __cplusplus
}
#endif
#endif /* WISE_SIM_H */
