/* libwise: the craft (mass properties, reference geometry, force models, atmosphere).
 *
 * A wise_craft is opaque. Build it from a wise_craft_def (start from wise_craft_def_default())
 * or get the WiSE-8 from wise_wise8_create(). Once states step on it, treat it as read-only:
 * the step functions only read the craft, so many states on many threads may share one craft,
 * but wise_craft_set_* must not run while another thread steps with it.
 *
 * Ownership, the one rule for everything a craft or a model is given:
 * - a callback table (wise_model, wise_atmosphere) passed to a setter is taken: on WISE_OK the
 *   craft owns its ctx and calls its release once, when the slot is replaced or the craft
 *   destroyed; on any error nothing is taken and the caller still owns it;
 * - data passed to a constructor (tables, definitions, hull vertices) is copied: the caller
 *   keeps, and frees, its own; the one exception is a wise_hull given to a hydrodynamics model,
 *   which is borrowed (the hull must outlive the model) unless the call is told to take it;
 * - what a getter hands out is a copy that owns nothing: wise_craft_get_model's table has its
 *   release cleared, so it cannot be released twice. */
#ifndef WISE_CRAFT_H
#define WISE_CRAFT_H

#include <stddef.h>
#include "base.h"
#include "model.h"
#include "env.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct wise_craft wise_craft;

/* The inertia tensor by its six independent entries (thesis eq. 2-23: the off-diagonal entries
 * of the tensor are -Jxy, -Jxz, -Jyz). */
typedef struct wise_inertia {
    double ixx; /* kg m^2 */
    double iyy; /* kg m^2 */
    double izz; /* kg m^2 */
    double jxy; /* product of inertia, integral of x*y dm, kg m^2 */
    double jxz; /* product of inertia, integral of x*z dm, kg m^2 */
    double jyz; /* product of inertia, integral of y*z dm, kg m^2 */
} wise_inertia;

/* Limits of the controls; a trim, a pilot or a schedule keeps within them. */
typedef struct wise_control_limits {
    double elevator_min, elevator_max; /* rad */
    double aileron_min, aileron_max;   /* rad */
    double rudder_min, rudder_max;     /* rad */
} wise_control_limits;

/* A craft definition. Append-only; set size with wise_craft_def_default(). */
typedef struct wise_craft_def {
    size_t size;                  /* sizeof(wise_craft_def) */
    double mass;                  /* design (take-off) mass, kg, > 0; a new state starts with it */
    wise_inertia inertia;         /* inertia tensor about the CG in body axes at t = 0, kg m^2 */
    wise_inertia inertia_rate;    /* its rate, kg m^2/s: I(t) = I + t*Idot (eq. 2-22 term) */
    double wing_area;             /* S, m^2 */
    double chord;                 /* mean aerodynamic chord c, m */
    double span;                  /* b, m */
    double float_height;          /* CG height above the water floating at rest at design mass, m;
                                     H = altitude - float_height (DESIGN: frames) */
    double quat_gain;             /* K of eq. 2-13, 1/s, >= 0: drives |q| back to 1 */
    double g;                     /* gravitational acceleration given to the models, m/s^2 */
    wise_control_limits limits;   /* control deflection limits */
    double hull_beam;             /* chine beam for the velocity coefficient Cv = V/sqrt(g b), m;
                                     0: no hull (Cv is recorded as 0) */
    /* --- since 0.2.0: where the water surface is sampled (env.h); a definition built before
     * these fields samples the wing's patch around the CG and the hull's at the CG alone --- */
    double wing_x;                /* body x of the wing's mid-chord, m: the centre of its patch of
                                     chord by span */
    double hull_x;                /* body x of the centre of the hull's planing bottom, m */
    double hull_length;           /* the length of that bottom, m; with hull_beam its patch
                                     (0: the surface at the CG's point alone) */
    /* --- since 0.3.0: the craft's design cruise, which a trim, a scenario's start and the
     * tools take when not told a speed or height (0 speed: the craft gives none) --- */
    double cruise_speed;          /* airspeed, m/s, >= 0 */
    double cruise_height;         /* H, m, >= 0 */
} wise_craft_def;

/* A definition with safe defaults: 1 kg, unit inertia, zero inertia rate, S = c = b = 1 m,
 * float_height 0, quat_gain 1 /s, g = g0, controls within +-30 deg, no cruise. */
WISE_API wise_craft_def wise_craft_def_default(void);

/* Creates a craft from def (NULL: the defaults) with empty model slots and the ISA atmosphere.
 * Errors: WISE_E_NULL (out), WISE_E_SIZE, WISE_E_NONFINITE, WISE_E_MASS, WISE_E_INERTIA (not
 * positive definite), WISE_E_RANGE (negative lengths, gain or cruise, g <= 0, min > max), WISE_E_NOMEM.
 * *out is set to NULL on failure. */
WISE_API wise_status wise_craft_create(const wise_craft_def *def, wise_craft **out);

/* Destroys a craft and releases the models and atmosphere it owns. NULL is a no-op. */
WISE_API void wise_craft_destroy(wise_craft *craft);

/* Copies the craft's definition into *out (out->size must be set by the caller, as with
 * wise_craft_def_default(); fields past it are not written). Errors: WISE_E_NULL, WISE_E_SIZE. */
WISE_API wise_status wise_craft_get_def(const wise_craft *craft, wise_craft_def *out);

/* Replaces the craft's definition (mass properties, geometry, limits) and keeps its models.
 * Errors as wise_craft_create; on error the craft is unchanged. */
WISE_API wise_status wise_craft_set_def(wise_craft *craft, const wise_craft_def *def);

/* Puts a model into a slot; the craft takes ownership (releases it when replaced or destroyed).
 * model NULL empties the slot (an empty slot contributes nothing). Errors: WISE_E_NULL (craft),
 * WISE_E_RANGE (slot), WISE_E_SIZE, WISE_E_ARGUMENT (no wrench callback). On error the craft
 * and the model are unchanged and the caller still owns the model. */
WISE_API wise_status wise_craft_set_model(wise_craft *craft, wise_slot slot, const wise_model *model);

/* Copies the table of the model in a slot into *out, with release NULL: the craft keeps the
 * model (its callbacks may be called directly, with its ctx, while the craft lives). An empty
 * slot gives a table with wrench == NULL. Errors: WISE_E_NULL, WISE_E_RANGE. */
WISE_API wise_status wise_craft_get_model(const wise_craft *craft, wise_slot slot, wise_model *out);

/* Replaces the atmosphere (the craft takes ownership; NULL restores the ISA). Errors:
 * WISE_E_NULL (craft), WISE_E_SIZE, WISE_E_ARGUMENT (no eval callback). */
WISE_API wise_status wise_craft_set_atmosphere(wise_craft *craft, const wise_atmosphere *atmosphere);

/* Sets the craft's water surface (env.h): the craft takes the table and releases the one it
 * had; NULL, or a table with eval NULL, is calm water (the default). Errors: WISE_E_NULL
 * (craft), WISE_E_SIZE, WISE_E_RANGE (crest negative or NaN). On error the craft keeps its sea
 * and the caller still owns the table. */
WISE_API wise_status wise_craft_set_sea(wise_craft *craft, const wise_sea *sea);

/* Copies the craft's water surface table into *out with release NULL, as wise_craft_get_model
 * copies a model: the craft keeps the sea, and the copy may be sampled (wise_sea_eval) while the
 * craft lives and its sea is not replaced. It is the surface the craft's forces work against, for
 * a host that draws it. Errors: WISE_E_NULL. */
WISE_API wise_status wise_craft_get_sea(const wise_craft *craft, wise_sea *out);

/* Sets the craft's wind (env.h), taken as wise_craft_set_sea takes a sea; NULL, or a table with
 * eval NULL, is still air (the default). Errors: WISE_E_NULL (craft), WISE_E_SIZE. */
WISE_API wise_status wise_craft_set_wind(wise_craft *craft, const wise_wind *wind);

/* The craft's design mass, kg; NaN if craft is NULL. */
WISE_API double wise_craft_mass(const wise_craft *craft);

/* The static name of a slot ("aero", "hydro", "prop", "gravity"); "unknown" otherwise. */
WISE_API const char *wise_slot_name(wise_slot slot);

/* What a failure came from (wise_run_result.source): a force model by its wise_slot (0 to
 * WISE_SLOT_COUNT - 1), or one of these. */
typedef enum wise_source {
    WISE_SOURCE_NONE = -1,       /* nothing but the run itself (its definition, its budget, the integration) */
    WISE_SOURCE_ATMOSPHERE = 16, /* the craft's atmosphere */
    WISE_SOURCE_SEA = 17,        /* the craft's sea */
    WISE_SOURCE_WIND = 18,       /* the craft's wind */
    WISE_SOURCE_LAW = 19,        /* a run's control law */
    WISE_SOURCE_SINK = 20,       /* a run's sink */
    WISE_SOURCE_EVENT = 21,      /* a run's event function */
    WISE_SOURCE_PROGRESS = 22    /* a run's progress callback, which asked to stop */
} wise_source;

/* The static name of a source: the slot's name for a slot, "atmosphere", "sea", "wind", "control
 * law", "sink", "event", "progress", "none" for WISE_SOURCE_NONE; "unknown" otherwise. */
WISE_API const char *wise_source_name(int source);

#ifdef __cplusplus
}
#endif
#endif /* WISE_CRAFT_H */
