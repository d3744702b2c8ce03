/* The FMU's variables (see variables.h). */
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <wise/base.h>
#include "variables.h"

#define PAR(n, t, vr, start, unit, decl, d) {n, t, vr, C_PARAMETER, start, unit, decl, d}
#define CALC(n, vr, unit, d) {n, 'R', vr, C_CALCULATED, 0.0, unit, NULL, d}
#define IN(n, vr, unit, d) {n, 'R', vr, C_INPUT, 0.0, unit, NULL, d}
#define OUT(n, vr, unit, d) {n, 'R', vr, C_OUTPUT, 0.0, unit, NULL, d}
#define SLOT(s, k, vr) \
    OUT(s ".Fx", vr + 0, "N", k " force along body x (forward), about the CG"), \
    OUT(s ".Fy", vr + 1, "N", k " force along body y (right)"), \
    OUT(s ".Fz", vr + 2, "N", k " force along body z (down)"), \
    OUT(s ".Mx", vr + 3, "N.m", k " moment about body x (rolling), about the CG"), \
    OUT(s ".My", vr + 4, "N.m", k " moment about body y (pitching)"), \
    OUT(s ".Mz", vr + 5, "N.m", k " moment about body z (yawing)")

static const fmu_var vars[] = {
    PAR("start", 'E', I_START, FMU_START_TRIM, NULL, "wise.Start",
        "Initial condition: rest on the water, or level flight trimmed at speed and height"),
    PAR("speed", 'R', R_SPEED, 0.0, "m/s", NULL, "Trim airspeed (start = trim), m/s, 0 to 150; the craft's cruise"),
    PAR("height", 'R', R_HEIGHT, 0.0, "m", NULL,
        "Trim height H (start = trim): the CG above the water less its height afloat at rest, m; the craft's cruise"),
    PAR("integrator", 'E', I_INTEGRATOR, FMU_RK4, NULL, "wise.Integrator", "Integrator inside each communication step"),
    PAR("dt", 'R', R_DT, 0.0125, "s", NULL,
        "RK4 step (RK45: its first step), s, 1e-5 to 0.1; each communication step ends on its own point"),
    PAR("rtol", 'R', R_RTOL, 1e-8, NULL, NULL, "RK45 relative tolerance, 1e-12 to 1e-2"),
    PAR("atol", 'R', R_ATOL, 1e-9, NULL, NULL, "RK45 absolute tolerance (SI units of each state variable), 1e-14 to 1e-2"),
    PAR("sea", 'E', I_SEA, FMU_SEA_CALM, NULL, "wise.Sea", "The water surface"),
    PAR("sea_height", 'R', R_SEA_HEIGHT, 1.0, "m", NULL,
        "Airy: wave height crest to trough; JONSWAP and PM: significant height Hs, m, 0 to 20"),
    PAR("sea_period", 'R', R_SEA_PERIOD, 5.0, "s", NULL, "Airy: period; JONSWAP and PM: peak period Tp, s, 0.5 to 30"),
    PAR("sea_direction", 'R', R_SEA_DIRECTION, 0.0, "rad", NULL,
        "Direction the waves travel toward, clockwise from north, rad"),
    PAR("sea_seed", 'I', I_SEA_SEED, 1.0, NULL, NULL, "Seed of an irregular sea's random draws, 0 or more"),
    CALC("elevator0", R_ELEVATOR0, "rad", "Elevator of the initial condition (the trim's; 0 at rest), rad"),
    CALC("aileron0", R_AILERON0, "rad", "Aileron of the initial condition, rad"),
    CALC("rudder0", R_RUDDER0, "rad", "Rudder of the initial condition, rad"),
    CALC("power0", R_POWER0, NULL, "Power of the initial condition, fraction of the maximum"),
    IN("elevator", R_ELEVATOR, "rad", "Elevator added to elevator0 (trailing edge down positive), rad"),
    IN("aileron", R_AILERON, "rad", "Aileron added to aileron0, rad"),
    IN("rudder", R_RUDDER, "rad", "Rudder added to rudder0, rad"),
    IN("power", R_POWER, NULL, "Power added to power0; the sum within 0 to 1"),
    IN("wind_n", R_WIND_N, "m/s", "Wind (the air's velocity over the earth) toward north, m/s, the same everywhere"),
    IN("wind_e", R_WIND_E, "m/s", "Wind toward east, m/s"),
    IN("wind_d", R_WIND_D, "m/s", "Wind downward, m/s"),
    OUT("x", R_X, "m", "CG north of the origin, m"),
    OUT("y", R_Y, "m", "CG east of the origin, m"),
    OUT("z", R_Z, "m", "CG below the calm water surface, m"),
    OUT("H", R_H, "m", "Height H: the CG above the water less its height afloat at rest (0 at rest), m"),
    OUT("altitude", R_ALTITUDE, "m", "CG above the water surface, m"),
    OUT("u", R_U, "m/s", "CG velocity along body x, m/s"),
    OUT("v", R_V, "m/s", "CG velocity along body y, m/s"),
    OUT("w", R_W, "m/s", "CG velocity along body z, m/s"),
    OUT("airspeed", R_AIRSPEED, "m/s", "Airspeed V (through the air), m/s"),
    OUT("alpha", R_ALPHA, "rad", "Angle of attack, atan2(w, u) of the air-relative velocity, rad"),
    OUT("beta", R_BETA, "rad", "Sideslip, asin(v / V) of the air-relative velocity, rad"),
    OUT("gamma", R_GAMMA, "rad", "Flight path angle over the earth, rad"),
    OUT("phi", R_PHI, "rad", "Bank (3-2-1 Euler angle), rad"),
    OUT("theta", R_THETA, "rad", "Pitch (3-2-1 Euler angle), rad"),
    OUT("psi", R_PSI, "rad", "Heading (3-2-1 Euler angle), rad"),
    OUT("p", R_P, "rad/s", "Roll rate about body x, rad/s"),
    OUT("q", R_Q, "rad/s", "Pitch rate about body y, rad/s"),
    OUT("r", R_R, "rad/s", "Yaw rate about body z, rad/s"),
    OUT("mass", R_MASS, "kg", "Mass (fuel burns off), kg"),
    OUT("fuel_flow", R_FUEL_FLOW, "kg/s", "Fuel flow, kg/s"),
    SLOT("aero", "Aerodynamic", R_SLOT + 0),
    SLOT("hydro", "Water", R_SLOT + 6),
    SLOT("prop", "Propulsion", R_SLOT + 12),
    SLOT("gravity", "Gravity", R_SLOT + 18),
};

double fmu_start_value(const fmu_var *v, double speed, double height)
{
    if (v->type == 'R' && v->vr == R_SPEED) return speed;
    if (v->type == 'R' && v->vr == R_HEIGHT) return height;
    if (v->type == 'E' && v->vr == I_START) return speed > 0 ? FMU_START_TRIM : FMU_START_REST;
    return v->start;
}

const fmu_var *fmu_variables(size_t *count)
{
    *count = sizeof vars / sizeof vars[0];
    return vars;
}

static const char *const start_items[] = {"rest", "trim", NULL};
static const char *const integrator_items[] = {"rk4", "rk45", NULL};
static const char *const sea_items[] = {"calm", "airy", "jonswap", "pm", NULL};
static const fmu_enum enums[] = {
    {"wise.Start", start_items, "rest: at rest on the water, controls 0; trim: level flight trimmed at speed and height"},
    {"wise.Integrator", integrator_items, "rk4: fixed step dt; rk45: Dormand-Prince 5(4), tolerances rtol and atol"},
    {"wise.Sea", sea_items, "calm water, one Airy wave, or an irregular JONSWAP or Pierson-Moskowitz sea"},
};

const fmu_enum *fmu_enums(size_t *count)
{
    *count = sizeof enums / sizeof enums[0];
    return enums;
}

const fmu_var *fmu_real_var(unsigned vr)
{
    size_t i;
    for (i = 0; i < sizeof vars / sizeof vars[0]; i++)
        if (vars[i].type == 'R' && (unsigned)vars[i].vr == vr) return &vars[i];
    return NULL;
}

const fmu_var *fmu_integer_var(unsigned vr)
{
    size_t i;
    for (i = 0; i < sizeof vars / sizeof vars[0]; i++)
        if (vars[i].type != 'R' && (unsigned)vars[i].vr == vr) return &vars[i];
    return NULL;
}

/* FNV-1a, 64 bits (Fowler, Noll and Vo), from a given basis. */
static uint64_t fnv(uint64_t h, const char *s)
{
    for (; *s; s++) {
        h ^= (unsigned char)*s;
        h *= 1099511628211ULL;
    }
    return h;
}

void fmu_guid(char *buf, size_t cap, uint64_t craft)
{
    uint64_t a = 14695981039346656037ULL, b = a ^ 0x5bd1e995ULL;
    char line[512];
    size_t i;
    for (i = 0; i < sizeof vars / sizeof vars[0]; i++) {
        snprintf(line, sizeof line, "%s|%c|%d|%d|%.17g|%s;", vars[i].name, vars[i].type, vars[i].vr,
                 vars[i].causality, vars[i].start, vars[i].unit ? vars[i].unit : "");
        a = fnv(a, line);
        b = fnv(b, line);
    }
    a = fnv(a, WISE_VERSION_STRING);
    b = fnv(b, WISE_VERSION_STRING);
    snprintf(line, sizeof line, "craft %016llx", (unsigned long long)craft);
    a = fnv(a, line);
    b = fnv(b, line);
    snprintf(buf, cap, "{%08x-%04x-%04x-%04x-%012llx}", (unsigned)(a >> 32), (unsigned)((a >> 16) & 0xffff),
             (unsigned)(a & 0xffff), (unsigned)(b >> 48), (unsigned long long)(b & 0xffffffffffffULL));
}
