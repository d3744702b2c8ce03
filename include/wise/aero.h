/* libwise: table aerodynamics with ground effect and stability derivatives (thesis section 2.5,
 * eqs. 2-8 and 2-33 to 2-35, Appendix D).
 *
 * Longitudinal: CL, CD and Cm from 2-D tables by (alpha, H), CL and CD carried to body axes by
 * eq. 2-8, plus the pitch-rate and elevator terms of eq. 2-34. Lateral-directional: CY, Cl and Cn
 * from sideslip, roll and yaw rates, aileron and rudder (eq. 2-35; CY also takes the -CD sin(beta)
 * of eq. 2-8). Forces are C * 0.5 rho V^2 S, moments C * 0.5 rho V^2 S b (roll, yaw) or c
 * (pitch), in body axes about the CG. At zero airspeed every term vanishes smoothly. */
#ifndef WISE_AERO_H
#define WISE_AERO_H

#include <stddef.h>
#include "base.h"
#include "model.h"
#include "table.h"

#ifdef __cplusplus
extern "C" {
#endif

/* How the rate derivatives are read. */
typedef enum wise_rate_reading {
    /* The term is value * rate, rate in rad/s: the derivative already holds c/(2V) or b/(2V)
     * (thesis Table D.4 and its unit column; the WiSE-8 default). */
    WISE_RATES_PER_RAD_S = 0,
    /* The term is value * rate * c/(2V) (pitch) or * b/(2V) (roll, yaw): derivatives on the
     * non-dimensional rates, as most data sheets give them. */
    WISE_RATES_NONDIMENSIONAL = 1
} wise_rate_reading;

/* Stability and control derivatives, body axes. Frozen. */
typedef struct wise_aero_derivatives {
    double cxq, czq, cmq;       /* pitch rate, per the rate reading */
    double cyp, clp, cnp;       /* roll rate, per the rate reading */
    double cyr, clr, cnr;       /* yaw rate, per the rate reading */
    double cybeta, clbeta, cnbeta; /* sideslip, 1/rad */
    double cxde, czde, cmde;    /* elevator, 1/rad */
    double cyda, clda, cnda;    /* aileron, 1/rad */
    double cydr, cldr, cndr;    /* rudder, 1/rad */
} wise_aero_derivatives;

/* Definition of a table aerodynamics model. Append-only; start from the default. */
typedef struct wise_aero_tables_def {
    size_t size;               /* sizeof(wise_aero_tables_def) */
    const wise_table *cl;      /* CL by (alpha rad, H m); the model keeps its own copy */
    const wise_table *cd;      /* CD by (alpha rad, H m) */
    const wise_table *cm;      /* Cm about the CG by (alpha rad, H m) */
    wise_aero_derivatives derivatives;
    double wing_area;          /* S, m^2, > 0 */
    double chord;              /* c, m, > 0 */
    double span;               /* b, m, > 0 */
    int rates;                 /* a wise_rate_reading */
} wise_aero_tables_def;

/* A definition with no tables, zero derivatives, S = c = b = 1 m, rates per rad/s. */
WISE_API wise_aero_tables_def wise_aero_tables_def_default(void);

/* Builds a table aerodynamics model (release it, or give it to a craft). The tables must be
 * 2-D. Errors: WISE_E_NULL, WISE_E_SIZE, WISE_E_ARGUMENT (a table missing or not 2-D),
 * WISE_E_NONFINITE, WISE_E_RANGE (S, c, b <= 0, rate reading unknown), WISE_E_NOMEM. */
WISE_API wise_status wise_model_aero_tables(const wise_aero_tables_def *def, wise_model *out);

#ifdef __cplusplus
}
#endif
#endif /* WISE_AERO_H */
