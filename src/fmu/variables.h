/* The FMU's variables: one table that the modelDescription.xml writer (the wise program) and the
 * FMU's binary both read, so that the two cannot disagree. Real variables take value references
 * 0..R_COUNT-1 in the order of enum fmu_real; Integer and Enumeration variables share the Integer
 * base type and take 0..I_COUNT-1 (FMI 2.0, 2.2.7: a value reference is unique per base type). */
#ifndef WISE_FMU_VARIABLES_H
#define WISE_FMU_VARIABLES_H

#include <stddef.h>
#include <stdint.h>

enum fmu_real {
    /* parameters (fixed) */
    R_SPEED, R_HEIGHT, R_DT, R_RTOL, R_ATOL, R_SEA_HEIGHT, R_SEA_PERIOD, R_SEA_DIRECTION,
    /* calculated parameters: the initial condition's controls */
    R_ELEVATOR0, R_AILERON0, R_RUDDER0, R_POWER0,
    /* inputs */
    R_ELEVATOR, R_AILERON, R_RUDDER, R_POWER, R_WIND_N, R_WIND_E, R_WIND_D,
    /* outputs */
    R_X, R_Y, R_Z, R_H, R_ALTITUDE, R_U, R_V, R_W, R_AIRSPEED, R_ALPHA, R_BETA, R_GAMMA,
    R_PHI, R_THETA, R_PSI, R_P, R_Q, R_R, R_MASS, R_FUEL_FLOW,
    R_SLOT, /* four slots (aero, hydro, prop, gravity), each Fx Fy Fz Mx My Mz */
    R_COUNT = R_SLOT + 24
};

enum fmu_integer { I_START, I_INTEGRATOR, I_SEA, I_SEA_SEED, I_COUNT };

/* The enumerations' values (FMI enumerations are Integers; these start at 1). */
enum { FMU_START_REST = 1, FMU_START_TRIM = 2 };
enum { FMU_RK4 = 1, FMU_RK45 = 2 };
enum { FMU_SEA_CALM = 1, FMU_SEA_AIRY, FMU_SEA_JONSWAP, FMU_SEA_PM };

enum fmu_causality { C_PARAMETER, C_CALCULATED, C_INPUT, C_OUTPUT };

typedef struct fmu_var {
    const char *name;
    char type;        /* 'R' Real, 'I' Integer, 'E' Enumeration (an Integer) */
    int vr;           /* value reference within its base type */
    int causality;    /* enum fmu_causality */
    double start;     /* parameters and inputs */
    const char *unit; /* Real: a unit of the UnitDefinitions, or NULL */
    const char *declared; /* Enumeration: its type */
    const char *description;
} fmu_var;

/* The variables in the order of ModelVariables (index i + 1 in the XML). */
const fmu_var *fmu_variables(size_t *count);

/* A variable's start value for a craft whose cruise is speed (m/s; 0: it gives none) at H m: the
 * trim's speed and height are the cruise's, and a craft with none starts at rest. */
double fmu_start_value(const fmu_var *v, double speed, double height);

/* One enumeration type: its name and items (values 1, 2, ...). */
typedef struct fmu_enum {
    const char *name;
    const char *const *items;
    const char *description;
} fmu_enum;
const fmu_enum *fmu_enums(size_t *count);

/* The variable of a value reference, or NULL. */
const fmu_var *fmu_real_var(unsigned vr);
const fmu_var *fmu_integer_var(unsigned vr);

/* The guid of the variable table, the library version and the craft's fingerprint
 * (fmu_craft_fingerprint), "{8-4-4-4-12 hex}" into buf (>= 39). */
void fmu_guid(char *buf, size_t cap, uint64_t craft);

#endif
