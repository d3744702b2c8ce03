/* An FMI 2.0 co-simulation FMU of a craft (FMI 2.0.5, chapters 2 and 4): the fmi2 functions over
 * libwise. Each instance owns its craft and its state; nothing is global, so instances are
 * independent and many may live in one process. The craft and its initial state are built by the
 * library's scenario reader from the craft's section in resources/craft.scn and the parameters,
 * exactly as `wise run` builds them from a scenario file; each fmi2DoStep is one wise_run from the
 * FMU's time to the end of the communication step with the controls (initial + inputs) held, so
 * the steps land where a scenario's schedule breakpoints at the same communication points land. */
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <wise/base.h>
#include <wise/craft.h>
#include <wise/design.h>
#include <wise/env.h>
#include <wise/run.h>
#include <wise/scenario.h>
#include <wise/sim.h>
#include <wise/state.h>
#include "fmi2.h"
#include "craft_source.h"
#include "variables.h"

#define DEG (3.14159265358979323846 / 180.0)
#define WIND_MAX 100.0 /* m/s: a wind input beyond this is refused */

typedef enum mode { M_INSTANTIATED, M_INIT, M_STEP, M_FAILED, M_TERMINATED, M_ERROR } mode;
static const char *const mode_name[] = {"the instantiated state", "initialization mode", "step mode",
                                        "the step-failed state", "the terminated state", "the error state"};
#define IN_(m) (1u << (m))
#define ANY_LIVE (IN_(M_INSTANTIATED) | IN_(M_INIT) | IN_(M_STEP) | IN_(M_FAILED) | IN_(M_TERMINATED) | IN_(M_ERROR))

/* Everything that the FMU state copies: plain data, so a snapshot is a memcpy and its bytes are
 * its serialization. */
typedef struct core {
    int mode;
    int setup_done, stop_defined, have_state, terminated;
    double t_start, t_stop, last_ok;
    double real[R_COUNT];
    int integer[I_COUNT];
    double y[WISE_STATE_DIM]; /* the state (have_state) */
    double time;
    wise_controls controls;   /* the controls of the last step (the outputs' forces are under them) */
} core;

typedef struct fmu {
    char name[128];
    fmi2CallbackLogger logger;
    fmi2ComponentEnvironment env;
    int logging;
    char guid[48];           /* this FMU's: the variables, the library and the craft in resources/ */
    char source[4200];       /* resources/craft.scn: a craft folder's path (file = craft) starts there */
    char *craft_text;        /* the [craft] section from resources/ */
    double cruise[2];        /* the craft's cruise speed (0: none) and height: the trim's defaults */
    char *built_text;        /* the scenario text the craft and state were built from */
    wise_craft *craft;
    wise_state *state;
    wise_control_limits limits;
    double wind[3];          /* the wind input, read by the craft's wind callback */
    int dirty;               /* the parameters changed since the build */
    core k;
} fmu;

/* The snapshot handed out as an fmi2FMUstate, and its serialized form. */
#define SNAP_MAGIC "wisefmu1"
typedef struct snapshot {
    char magic[8];
    char guid[40];
    core k;
} snapshot;

/* ---- messages ---------------------------------------------------------------------------- */

static void say(fmu *f, fmi2Status st, const char *fmt, ...)
{
    static const char *const category[] = {"logAll", "logStatusWarning", "logStatusDiscard", "logStatusError",
                                           "logStatusFatal", "logAll"};
    char msg[1024];
    va_list ap;
    if (!f || !f->logger || (st == fmi2OK && !f->logging)) return;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    /* '#' is the logger's escape character (FMI 2.0, 2.1.5) */
    {
        char esc[2048];
        size_t i, j = 0;
        for (i = 0; msg[i] && j + 2 < sizeof esc; i++) {
            if (msg[i] == '#') esc[j++] = '#';
            esc[j++] = msg[i];
        }
        esc[j] = '\0';
        f->logger(f->env, f->name, st, category[st], "%s", esc);
    }
}

/* An error: the instance can go on only after fmi2Reset or fmi2SetFMUstate (FMI 2.0, 2.1.3). */
static fmi2Status fail(fmu *f, const char *fmt, ...)
{
    char msg[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    say(f, fmi2Error, "%s", msg);
    f->k.mode = M_ERROR;
    return fmi2Error;
}

static int allowed(fmu *f, unsigned modes, const char *fn)
{
    if (modes & IN_(f->k.mode)) return 1;
    fail(f, "%s is not allowed in %s", fn, mode_name[f->k.mode]);
    return 0;
}

/* ---- the variables' values ------------------------------------------------------------------ */

static void defaults(fmu *f)
{
    size_t n, i;
    const fmu_var *v = fmu_variables(&n);
    memset(&f->k, 0, sizeof f->k);
    for (i = 0; i < n; i++) {
        double start = fmu_start_value(&v[i], f->cruise[0], f->cruise[1]);
        if (v[i].type == 'R') f->k.real[v[i].vr] = start;
        else f->k.integer[v[i].vr] = (int)start;
    }
    f->k.mode = M_INSTANTIATED;
    f->dirty = 1;
}

static void put_record(fmu *f, const wise_record *r, double fuel_flow)
{
    double *o = f->k.real;
    int s;
    o[R_X] = r->pos_ned.x; o[R_Y] = r->pos_ned.y; o[R_Z] = r->pos_ned.z;
    o[R_H] = r->height; o[R_ALTITUDE] = r->altitude;
    o[R_U] = r->vel_body.x; o[R_V] = r->vel_body.y; o[R_W] = r->vel_body.z;
    o[R_AIRSPEED] = r->airspeed; o[R_ALPHA] = r->alpha; o[R_BETA] = r->beta; o[R_GAMMA] = r->gamma;
    o[R_PHI] = r->euler.phi; o[R_THETA] = r->euler.theta; o[R_PSI] = r->euler.psi;
    o[R_P] = r->rates_body.x; o[R_Q] = r->rates_body.y; o[R_R] = r->rates_body.z;
    o[R_MASS] = r->mass; o[R_FUEL_FLOW] = fuel_flow;
    for (s = 0; s < 4; s++) {
        double *d = &o[R_SLOT + 6 * s];
        d[0] = r->slot[s].force.x; d[1] = r->slot[s].force.y; d[2] = r->slot[s].force.z;
        d[3] = r->slot[s].moment.x; d[4] = r->slot[s].moment.y; d[5] = r->slot[s].moment.z;
    }
}

/* The outputs of the state as it is (its controls those of the last step). */
static wise_status outputs(fmu *f)
{
    wise_record r;
    wise_status st;
    memset(&r, 0, sizeof r);
    r.size = sizeof r;
    if ((st = wise_record_state(f->craft, f->state, &r)) != WISE_OK) return st;
    put_record(f, &r, r.fuel_flow);
    return WISE_OK;
}

/* The controls in force: the initial condition's plus the inputs, within the craft's limits. */
static int controls(fmu *f, wise_controls *u, char *why, size_t len)
{
    const double *x = f->k.real;
    const wise_control_limits *l = &f->limits;
    u->elevator = x[R_ELEVATOR0] + x[R_ELEVATOR];
    u->aileron = x[R_AILERON0] + x[R_AILERON];
    u->rudder = x[R_RUDDER0] + x[R_RUDDER];
    u->power = x[R_POWER0] + x[R_POWER];
    if (!(u->elevator >= l->elevator_min && u->elevator <= l->elevator_max)) {
        snprintf(why, len, "the elevator in force, %.6g rad (elevator0 %.6g + elevator %.6g), is outside the craft's "
                 "%.6g to %.6g rad", u->elevator, x[R_ELEVATOR0], x[R_ELEVATOR], l->elevator_min, l->elevator_max);
        return 0;
    }
    if (!(u->aileron >= l->aileron_min && u->aileron <= l->aileron_max)) {
        snprintf(why, len, "the aileron in force, %.6g rad (aileron0 %.6g + aileron %.6g), is outside the craft's "
                 "%.6g to %.6g rad", u->aileron, x[R_AILERON0], x[R_AILERON], l->aileron_min, l->aileron_max);
        return 0;
    }
    if (!(u->rudder >= l->rudder_min && u->rudder <= l->rudder_max)) {
        snprintf(why, len, "the rudder in force, %.6g rad (rudder0 %.6g + rudder %.6g), is outside the craft's "
                 "%.6g to %.6g rad", u->rudder, x[R_RUDDER0], x[R_RUDDER], l->rudder_min, l->rudder_max);
        return 0;
    }
    if (!(u->power >= 0.0 && u->power <= 1.0)) {
        snprintf(why, len, "the power in force, %.6g (power0 %.6g + power %.6g), is outside 0 to 1", u->power,
                 x[R_POWER0], x[R_POWER]);
        return 0;
    }
    return 1;
}

/* ---- the craft and its initial state ------------------------------------------------------- */

/* The wind input, the same at every point and time. */
static wise_status wind_input(void *ctx, double time, wise_vec3 pos, wise_vec3 *out)
{
    const double *w = (const double *)ctx;
    (void)time;
    (void)pos;
    out->x = w[0];
    out->y = w[1];
    out->z = w[2];
    return WISE_OK;
}

/* The scenario text of the parameters: the craft's section, then the initial condition and the
 * sea, in the file format `wise run` reads (angles in degrees there). */
static char *scenario_text(const fmu *f)
{
    static const char *const seas[] = {"calm", "calm", "airy", "jonswap", "pm"};
    const double *x = f->k.real;
    const int *n = f->k.integer;
    size_t cap = strlen(f->craft_text) + 1024;
    char *t = (char *)malloc(cap);
    size_t len;
    if (!t) return NULL;
    len = (size_t)snprintf(t, cap, "%s\n[initial]\n", f->craft_text);
    if (n[I_START] == FMU_START_TRIM)
        len += (size_t)snprintf(t + len, cap - len, "kind = trim\nspeed = %.17g\nheight = %.17g\n", x[R_SPEED],
                                x[R_HEIGHT]);
    else
        len += (size_t)snprintf(t + len, cap - len, "kind = rest\n");
    if (n[I_SEA] > FMU_SEA_CALM && n[I_SEA] <= FMU_SEA_PM)
        snprintf(t + len, cap - len, "[sea]\nkind = %s\nheight = %.17g\nperiod = %.17g\ndirection = %.17g\nseed = %d\n",
                 seas[n[I_SEA]], x[R_SEA_HEIGHT], x[R_SEA_PERIOD], x[R_SEA_DIRECTION] / DEG, n[I_SEA_SEED]);
    return t;
}

static fmi2Status check_parameters(fmu *f)
{
    const int *n = f->k.integer;
    const double *x = f->k.real;
    if (n[I_START] != FMU_START_REST && n[I_START] != FMU_START_TRIM)
        return fail(f, "start must be 1 (rest) or 2 (trim), not %d", n[I_START]);
    if (n[I_INTEGRATOR] != FMU_RK4 && n[I_INTEGRATOR] != FMU_RK45)
        return fail(f, "integrator must be 1 (rk4) or 2 (rk45), not %d", n[I_INTEGRATOR]);
    if (n[I_SEA] < FMU_SEA_CALM || n[I_SEA] > FMU_SEA_PM)
        return fail(f, "sea must be 1 (calm), 2 (airy), 3 (jonswap) or 4 (pm), not %d", n[I_SEA]);
    if (n[I_SEA_SEED] < 0) return fail(f, "sea_seed must be 0 or more, not %d", n[I_SEA_SEED]);
    if (!(x[R_DT] >= 1e-5 && x[R_DT] <= 0.1)) return fail(f, "dt must be 1e-5 to 0.1 s, not %g s", x[R_DT]);
    if (!(x[R_RTOL] >= 1e-12 && x[R_RTOL] <= 1e-2)) return fail(f, "rtol must be 1e-12 to 1e-2, not %g", x[R_RTOL]);
    if (!(x[R_ATOL] >= 1e-14 && x[R_ATOL] <= 1e-2)) return fail(f, "atol must be 1e-14 to 1e-2, not %g", x[R_ATOL]);
    return fmi2OK;
}

/* Builds the craft and its initial state from the parameters (trimming it when start = trim),
 * if they changed since the last build; then the initial controls and the outputs. */
static fmi2Status build(fmu *f)
{
    wise_scenario *sc = NULL;
    wise_craft *craft = NULL;
    wise_state *state = NULL;
    wise_error_info err = wise_error_info_default();
    wise_craft_def def = wise_craft_def_default();
    wise_wind wind = wise_wind_still();
    wise_controls u;
    char *text, why[512];
    wise_status st;
    if (!f->dirty && f->state) return fmi2OK;
    if (check_parameters(f) != fmi2OK) return fmi2Error;
    if (!(text = scenario_text(f))) return fail(f, "out of memory");
    if ((st = wise_scenario_parse(text, strlen(text), f->source, &sc, &err)) != WISE_OK) {
        free(text);
        return fail(f, "the parameters do not make a flight: %s (line %ld)", err.message, err.line);
    }
    st = wise_scenario_setup(sc, &craft, &state);
    wise_scenario_destroy(sc);
    if (st != WISE_OK) {
        free(text);
        if (f->k.integer[I_START] == FMU_START_TRIM)
            return fail(f, "cannot trim level flight at %g m/s and H = %g m: %s", f->k.real[R_SPEED],
                        f->k.real[R_HEIGHT], wise_status_str(st));
        return fail(f, "cannot set the craft at rest on the water: %s", wise_status_str(st));
    }
    wind.eval = wind_input;
    wind.ctx = f->wind;
    wind.name = "the FMU's wind input";
    if ((st = wise_craft_set_wind(craft, &wind)) != WISE_OK || (st = wise_craft_get_def(craft, &def)) != WISE_OK ||
        (st = wise_state_set_time(state, f->k.t_start)) != WISE_OK || (st = wise_state_get_controls(state, &u)) != WISE_OK) {
        wise_state_destroy(state);
        wise_craft_destroy(craft);
        free(text);
        return fail(f, "cannot set up the craft: %s", wise_status_str(st));
    }
    wise_state_destroy(f->state);
    wise_craft_destroy(f->craft);
    free(f->built_text);
    f->craft = craft;
    f->state = state;
    f->built_text = text;
    f->limits = def.limits;
    f->k.real[R_ELEVATOR0] = u.elevator;
    f->k.real[R_AILERON0] = u.aileron;
    f->k.real[R_RUDDER0] = u.rudder;
    f->k.real[R_POWER0] = u.power;
    f->dirty = 0;
    if (!controls(f, &u, why, sizeof why)) return fail(f, "%s", why);
    if ((st = wise_state_set_controls(f->state, u)) != WISE_OK) return fail(f, "the controls: %s", wise_status_str(st));
    f->k.controls = u;
    if ((st = outputs(f)) != WISE_OK) return fail(f, "the initial state's forces: %s", wise_status_str(st));
    return fmi2OK;
}

/* The outputs after the inputs changed in initialization mode (the forces are under the
 * controls in force). */
static fmi2Status refresh(fmu *f)
{
    wise_controls u;
    char why[512];
    wise_status st;
    if (f->dirty || !f->state) return build(f);
    if (!controls(f, &u, why, sizeof why)) return fail(f, "%s", why);
    if ((st = wise_state_set_controls(f->state, u)) != WISE_OK) return fail(f, "the controls: %s", wise_status_str(st));
    f->k.controls = u;
    if ((st = outputs(f)) != WISE_OK) return fail(f, "the initial state's forces: %s", wise_status_str(st));
    return fmi2OK;
}

/* ---- the resources folder --------------------------------------------------------------------- */

static int hexval(int c)
{
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

/* The path of a file: URI (RFC 3986: file:///path, file://localhost/path, file:/path), with its
 * percent escapes decoded. */
static int uri_path(const char *uri, char *out, size_t cap)
{
    const char *p;
    size_t n = 0;
    if (strncmp(uri, "file:", 5) != 0) return 0;
    p = uri + 5;
    if (strncmp(p, "//", 2) == 0) {
        p += 2;
        if (strncmp(p, "localhost", 9) == 0) p += 9;
        if (*p != '/') return 0; /* another host */
    }
    for (; *p; p++) {
        int c = (unsigned char)*p;
        if (c == '%') {
            int a = hexval(p[1]), b = a < 0 ? -1 : hexval(p[2]);
            if (a < 0 || b < 0) return 0;
            c = a * 16 + b;
            p += 2;
        }
        if (n + 1 >= cap || c == 0) return 0;
        out[n++] = (char)c;
    }
    while (n > 1 && out[n - 1] == '/') n--;
    out[n] = '\0';
    return n > 0;
}

/* ---- creation ------------------------------------------------------------------------------ */

const char *fmi2GetTypesPlatform(void) { return WISE_FMI2_TYPES_PLATFORM; }
const char *fmi2GetVersion(void) { return WISE_FMI2_VERSION; }

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation, const fmi2CallbackFunctions *functions,
                              fmi2Boolean visible, fmi2Boolean loggingOn)
{
    fmu tmp, *f;
    char dir[4096], why[1024], folder[4200];
    fmu_craft_files files;
    struct stat sb;
    int has_folder;
    memset(&tmp, 0, sizeof tmp);
    (void)visible;
    if (functions) {
        tmp.logger = functions->logger;
        tmp.env = functions->componentEnvironment;
    }
    snprintf(tmp.name, sizeof tmp.name, "%s", instanceName && *instanceName ? instanceName : "wise");
    if (!instanceName || !*instanceName) {
        say(&tmp, fmi2Error, "fmi2Instantiate: the instance name must not be empty");
        return NULL;
    }
    if (fmuType != fmi2CoSimulation) {
        say(&tmp, fmi2Error, "fmi2Instantiate: this FMU is for co-simulation only (fmuType %d)", (int)fmuType);
        return NULL;
    }
    if (!fmuResourceLocation || !uri_path(fmuResourceLocation, dir, sizeof dir)) {
        say(&tmp, fmi2Error, "fmi2Instantiate: the resources location '%s' is not a file: URI of a local folder",
            fmuResourceLocation ? fmuResourceLocation : "(null)");
        return NULL;
    }
    if (!(f = (fmu *)calloc(1, sizeof *f))) {
        say(&tmp, fmi2Error, "fmi2Instantiate: out of memory");
        return NULL;
    }
    *f = tmp;
    f->logging = loggingOn != fmi2False;
    snprintf(f->source, sizeof f->source, "%s/%s", dir, FMU_CRAFT_FILE);
    if (!(f->craft_text = fmu_craft_source(dir, why, sizeof why))) {
        say(f, fmi2Error, "fmi2Instantiate: %s", why);
        free(f);
        return NULL;
    }
    /* a craft folder in resources/craft (craft.scn says file = craft): read and fingerprinted */
    snprintf(folder, sizeof folder, "%s/%s", dir, FMU_CRAFT_DIR);
    has_folder = stat(folder, &sb) == 0 && S_ISDIR(sb.st_mode);
    if (has_folder && !fmu_craft_files_read(folder, &files, why, sizeof why)) {
        say(f, fmi2Error, "fmi2Instantiate: the craft in resources/: %s", why);
        fmu_craft_files_free(&files);
        free(f->craft_text);
        free(f);
        return NULL;
    }
    fmu_guid(f->guid, sizeof f->guid, fmu_craft_fingerprint(f->craft_text, has_folder ? &files : NULL));
    if (has_folder) fmu_craft_files_free(&files);
    if (!fmuGUID || strcmp(fmuGUID, f->guid) != 0) {
        say(f, fmi2Error, "fmi2Instantiate: guid %s is not this FMU's %s: modelDescription.xml, the binary and the "
            "craft in resources/ do not belong together", fmuGUID ? fmuGUID : "(null)", f->guid);
        free(f->craft_text);
        free(f);
        return NULL;
    }
    {
        /* the craft's cruise, the trim's defaults as modelDescription.xml gives them: from the
         * folder in resources/, or the shipped craft craft.scn names */
        wise_design *d = NULL;
        wise_craft_def def = wise_craft_def_default();
        char name[64] = "";
        const char *line = strstr(f->craft_text, "\ncraft = ");
        if (has_folder) wise_design_open(folder, &d, NULL);
        else if (line && sscanf(line, "\ncraft = %63s", name) == 1) wise_design_builtin(name, &d);
        if (d && wise_design_craft_def(d, &def) == WISE_OK) {
            f->cruise[0] = def.cruise_speed;
            f->cruise[1] = def.cruise_height;
        }
        wise_design_destroy(d);
    }
    defaults(f);
    say(f, fmi2OK, "instantiated from %s", dir);
    return f;
}

void fmi2FreeInstance(fmi2Component c)
{
    fmu *f = (fmu *)c;
    if (!f) return;
    wise_state_destroy(f->state);
    wise_craft_destroy(f->craft);
    free(f->built_text);
    free(f->craft_text);
    free(f);
}

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories, const fmi2String categories[])
{
    fmu *f = (fmu *)c;
    (void)nCategories;
    (void)categories;
    if (!f) return fmi2Error;
    f->logging = loggingOn != fmi2False;
    return fmi2OK;
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance, fmi2Real startTime,
                               fmi2Boolean stopTimeDefined, fmi2Real stopTime)
{
    fmu *f = (fmu *)c;
    (void)toleranceDefined;
    (void)tolerance;
    if (!f) return fmi2Error;
    if (!allowed(f, IN_(M_INSTANTIATED), "fmi2SetupExperiment")) return fmi2Error;
    if (!isfinite(startTime)) return fail(f, "fmi2SetupExperiment: the start time is not finite");
    if (stopTimeDefined && !(isfinite(stopTime) && stopTime > startTime))
        return fail(f, "fmi2SetupExperiment: the stop time %g s is not after the start time %g s", stopTime, startTime);
    f->k.t_start = startTime;
    f->k.stop_defined = stopTimeDefined != fmi2False;
    f->k.t_stop = stopTime;
    f->k.setup_done = 1;
    f->dirty = 1;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c)
{
    fmu *f = (fmu *)c;
    if (!f) return fmi2Error;
    if (!allowed(f, IN_(M_INSTANTIATED), "fmi2EnterInitializationMode")) return fmi2Error;
    if (!f->k.setup_done) return fail(f, "fmi2EnterInitializationMode: call fmi2SetupExperiment first");
    f->k.mode = M_INIT;
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c)
{
    fmu *f = (fmu *)c;
    if (!f) return fmi2Error;
    if (!allowed(f, IN_(M_INIT), "fmi2ExitInitializationMode")) return fmi2Error;
    if (refresh(f) != fmi2OK) return fmi2Error;
    f->k.mode = M_STEP;
    f->k.last_ok = f->k.t_start;
    say(f, fmi2OK, "initialized at t = %g s: %s", f->k.t_start,
        f->k.integer[I_START] == FMU_START_TRIM ? "trimmed" : "at rest on the water");
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component c)
{
    fmu *f = (fmu *)c;
    if (!f) return fmi2Error;
    if (!allowed(f, IN_(M_STEP) | IN_(M_FAILED), "fmi2Terminate")) return fmi2Error;
    f->k.mode = M_TERMINATED;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c)
{
    fmu *f = (fmu *)c;
    if (!f) return fmi2Error;
    wise_state_destroy(f->state);
    wise_craft_destroy(f->craft);
    free(f->built_text);
    f->state = NULL;
    f->craft = NULL;
    f->built_text = NULL;
    defaults(f);
    return fmi2OK;
}

/* ---- getting and setting ---------------------------------------------------------------------- */

/* Whether a variable may be set now (FMI 2.0, 2.2.7 and the co-simulation state table, 4.2.4). */
static int settable(fmu *f, const fmu_var *v, const char *fn)
{
    if (!v) return 0;
    if (v->causality == C_CALCULATED || v->causality == C_OUTPUT) {
        fail(f, "%s: '%s' is computed by the FMU and cannot be set", fn, v->name);
        return 0;
    }
    if (v->causality == C_PARAMETER && f->k.mode != M_INSTANTIATED && f->k.mode != M_INIT) {
        fail(f, "%s: the parameter '%s' is fixed after initialization", fn, v->name);
        return 0;
    }
    return 1;
}

static fmi2Status get_ready(fmu *f, const char *fn)
{
    if (!allowed(f, IN_(M_INIT) | IN_(M_STEP) | IN_(M_FAILED) | IN_(M_TERMINATED) | IN_(M_ERROR), fn))
        return fmi2Error;
    if (f->k.mode == M_INIT) return refresh(f);
    return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[])
{
    fmu *f = (fmu *)c;
    size_t i;
    if (!f) return fmi2Error;
    if (nvr && (!vr || !value)) return fail(f, "fmi2GetReal: a null array");
    for (i = 0; i < nvr; i++)
        if (vr[i] >= R_COUNT) return fail(f, "fmi2GetReal: no Real variable has value reference %u", vr[i]);
    if (get_ready(f, "fmi2GetReal") != fmi2OK) return fmi2Error;
    for (i = 0; i < nvr; i++) value[i] = f->k.real[vr[i]];
    return fmi2OK;
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[])
{
    fmu *f = (fmu *)c;
    size_t i;
    if (!f) return fmi2Error;
    if (nvr && (!vr || !value)) return fail(f, "fmi2GetInteger: a null array");
    for (i = 0; i < nvr; i++)
        if (vr[i] >= I_COUNT) return fail(f, "fmi2GetInteger: no Integer variable has value reference %u", vr[i]);
    if (!allowed(f, IN_(M_INIT) | IN_(M_STEP) | IN_(M_FAILED) | IN_(M_TERMINATED) | IN_(M_ERROR), "fmi2GetInteger"))
        return fmi2Error;
    for (i = 0; i < nvr; i++) value[i] = f->k.integer[vr[i]];
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[])
{
    fmu *f = (fmu *)c;
    fmi2Status result = fmi2OK;
    size_t i;
    if (!f) return fmi2Error;
    if (!allowed(f, IN_(M_INSTANTIATED) | IN_(M_INIT) | IN_(M_STEP), "fmi2SetReal")) return fmi2Error;
    if (nvr && (!vr || !value)) return fail(f, "fmi2SetReal: a null array");
    for (i = 0; i < nvr; i++) {
        const fmu_var *v = vr[i] < R_COUNT ? fmu_real_var(vr[i]) : NULL;
        double old;
        if (!v) return fail(f, "fmi2SetReal: no Real variable has value reference %u", vr[i]);
        if (!settable(f, v, "fmi2SetReal")) return fmi2Error;
        if (!isfinite(value[i])) {
            /* a value outside its validity range: not taken (fmi2Discard, FMI 2.0, 2.1.3) */
            say(f, fmi2Discard, "fmi2SetReal: '%s' = %g is not finite; it keeps %g", v->name, value[i], f->k.real[v->vr]);
            result = fmi2Discard;
            continue;
        }
        if ((v->vr == R_WIND_N || v->vr == R_WIND_E || v->vr == R_WIND_D) && fabs(value[i]) > WIND_MAX) {
            say(f, fmi2Discard, "fmi2SetReal: '%s' = %g m/s is beyond +-%g m/s; it keeps %g", v->name, value[i],
                WIND_MAX, f->k.real[v->vr]);
            result = fmi2Discard;
            continue;
        }
        old = f->k.real[v->vr];
        f->k.real[v->vr] = value[i];
        if (v->causality == C_PARAMETER) f->dirty = 1;
        if (v->causality == C_INPUT && f->state && !f->dirty && v->vr <= R_POWER) {
            wise_controls u;
            char why[512];
            if (!controls(f, &u, why, sizeof why)) {
                f->k.real[v->vr] = old;
                say(f, fmi2Discard, "fmi2SetReal: %s; '%s' keeps %g", why, v->name, old);
                result = fmi2Discard;
            }
        }
    }
    f->wind[0] = f->k.real[R_WIND_N];
    f->wind[1] = f->k.real[R_WIND_E];
    f->wind[2] = f->k.real[R_WIND_D];
    return result;
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer value[])
{
    fmu *f = (fmu *)c;
    size_t i;
    if (!f) return fmi2Error;
    if (!allowed(f, IN_(M_INSTANTIATED) | IN_(M_INIT) | IN_(M_STEP), "fmi2SetInteger")) return fmi2Error;
    if (nvr && (!vr || !value)) return fail(f, "fmi2SetInteger: a null array");
    for (i = 0; i < nvr; i++) {
        const fmu_var *v = vr[i] < I_COUNT ? fmu_integer_var(vr[i]) : NULL;
        if (!v) return fail(f, "fmi2SetInteger: no Integer variable has value reference %u", vr[i]);
        if (!settable(f, v, "fmi2SetInteger")) return fmi2Error;
        f->k.integer[v->vr] = value[i];
        f->dirty = 1;
    }
    return fmi2OK;
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[])
{
    (void)value;
    if (!c) return fmi2Error;
    if (nvr) return fail((fmu *)c, "fmi2GetBoolean: this FMU has no Boolean variable (value reference %u)", vr ? vr[0] : 0u);
    return fmi2OK;
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2String value[])
{
    (void)value;
    if (!c) return fmi2Error;
    if (nvr) return fail((fmu *)c, "fmi2GetString: this FMU has no String variable (value reference %u)", vr ? vr[0] : 0u);
    return fmi2OK;
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Boolean value[])
{
    (void)value;
    if (!c) return fmi2Error;
    if (nvr) return fail((fmu *)c, "fmi2SetBoolean: this FMU has no Boolean variable (value reference %u)", vr ? vr[0] : 0u);
    return fmi2OK;
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[])
{
    (void)value;
    if (!c) return fmi2Error;
    if (nvr) return fail((fmu *)c, "fmi2SetString: this FMU has no String variable (value reference %u)", vr ? vr[0] : 0u);
    return fmi2OK;
}

/* ---- stepping ------------------------------------------------------------------------------- */

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint, fmi2Real communicationStepSize,
                      fmi2Boolean noSetFMUStatePriorToCurrentPoint)
{
    fmu *f = (fmu *)c;
    wise_run_def rd = wise_run_def_default();
    wise_run_result res = wise_run_result_default();
    wise_controls u;
    double t0, t_end, t_after;
    char why[512];
    wise_status st;
    (void)noSetFMUStatePriorToCurrentPoint;
    if (!f) return fmi2Error;
    if (!allowed(f, IN_(M_STEP), "fmi2DoStep")) return fmi2Error;
    wise_state_get_time(f->state, &t0);
    if (!isfinite(currentCommunicationPoint) || !isfinite(communicationStepSize) || !(communicationStepSize > 0.0))
        return fail(f, "fmi2DoStep: the communication point %g s and step %g s must be finite, the step positive",
                    currentCommunicationPoint, communicationStepSize);
    if (fabs(currentCommunicationPoint - t0) > 1e-9 * fmax(1.0, fabs(t0)))
        return fail(f, "fmi2DoStep: the communication point %.17g s is not the FMU's time %.17g s",
                    currentCommunicationPoint, t0);
    t_end = currentCommunicationPoint + communicationStepSize;
    if (!(t_end > t0))
        return fail(f, "fmi2DoStep: a step of %g s does not move the time from %.17g s", communicationStepSize, t0);
    if (f->k.stop_defined && t_end > f->k.t_stop + 1e-9 * fmax(1.0, fabs(f->k.t_stop)))
        return fail(f, "fmi2DoStep: %.17g s is past the stop time %.17g s", t_end, f->k.t_stop);
    if (!controls(f, &u, why, sizeof why)) return fail(f, "fmi2DoStep: %s", why);
    if ((st = wise_state_set_controls(f->state, u)) != WISE_OK)
        return fail(f, "fmi2DoStep: the controls: %s", wise_status_str(st));
    f->k.controls = u;
    rd.t_end = t_end;
    rd.integrator = f->k.integer[I_INTEGRATOR] == FMU_RK45 ? WISE_INTEGRATOR_RK45 : WISE_INTEGRATOR_RK4;
    rd.dt = f->k.real[R_DT];
    rd.rtol = f->k.real[R_RTOL];
    rd.atol = f->k.real[R_ATOL];
    st = wise_run(f->craft, f->state, &rd, &res);
    wise_state_get_time(f->state, &t_after);
    if (st == WISE_OK) {
        f->k.last_ok = t_after;
        if ((st = outputs(f)) != WISE_OK) {
            /* the state is good, its forces are not: nothing further can be computed */
            f->k.mode = M_FAILED;
            f->k.terminated = 1;
            say(f, fmi2Discard, "fmi2DoStep: the forces at %.17g s: %s", t_after, wise_status_str(st));
            return fmi2Discard;
        }
        return fmi2OK;
    }
    if (t_after > t0) {
        /* a part of the step was flown: the state is the last good one (FMI 2.0, 4.2.2: fmi2Discard) */
        f->k.last_ok = t_after;
        f->k.mode = M_FAILED;
        f->k.terminated = 1;
        outputs(f);
        say(f, fmi2Discard, "fmi2DoStep: the flight stopped at %.17g s of %.17g s: %s", t_after, t_end,
            wise_status_str(st));
        return fmi2Discard;
    }
    return fail(f, "fmi2DoStep: no step from %.17g s could be taken: %s", t0, wise_status_str(st));
}

fmi2Status fmi2CancelStep(fmi2Component c)
{
    if (!c) return fmi2Error;
    return fail((fmu *)c, "fmi2CancelStep: fmi2DoStep never runs asynchronously here");
}

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[])
{
    (void)vr;
    (void)nvr;
    (void)order;
    (void)value;
    if (!c) return fmi2Error;
    return fail((fmu *)c, "fmi2SetRealInputDerivatives: this FMU holds its inputs over a step "
                "(canInterpolateInputs is false)");
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                        const fmi2Integer order[], fmi2Real value[])
{
    (void)vr;
    (void)nvr;
    (void)order;
    (void)value;
    if (!c) return fmi2Error;
    return fail((fmu *)c, "fmi2GetRealOutputDerivatives: this FMU gives no output derivatives "
                "(maxOutputDerivativeOrder is 0)");
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vUnknown_ref[], size_t nUnknown,
                                        const fmi2ValueReference vKnown_ref[], size_t nKnown, const fmi2Real dvKnown[],
                                        fmi2Real dvUnknown[])
{
    (void)vUnknown_ref;
    (void)nUnknown;
    (void)vKnown_ref;
    (void)nKnown;
    (void)dvKnown;
    (void)dvUnknown;
    if (!c) return fmi2Error;
    return fail((fmu *)c, "fmi2GetDirectionalDerivative: not provided (providesDirectionalDerivative is false)");
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *value)
{
    fmu *f = (fmu *)c;
    if (!f) return fmi2Error;
    (void)value;
    say(f, fmi2Discard, "fmi2GetStatus: no status of kind %d (fmi2DoStep never runs asynchronously)", (int)s);
    return fmi2Discard;
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *value)
{
    fmu *f = (fmu *)c;
    if (!f) return fmi2Error;
    if (s == fmi2LastSuccessfulTime && value &&
        (IN_(f->k.mode) & (IN_(M_STEP) | IN_(M_FAILED) | IN_(M_TERMINATED)))) {
        *value = f->k.last_ok;
        return fmi2OK;
    }
    say(f, fmi2Discard, "fmi2GetRealStatus: no Real status of kind %d here", (int)s);
    return fmi2Discard;
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *value)
{
    fmu *f = (fmu *)c;
    (void)value;
    if (!f) return fmi2Error;
    say(f, fmi2Discard, "fmi2GetIntegerStatus: no Integer status of kind %d", (int)s);
    return fmi2Discard;
}

fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *value)
{
    fmu *f = (fmu *)c;
    if (!f) return fmi2Error;
    if (s == fmi2Terminated && value && (IN_(f->k.mode) & (IN_(M_STEP) | IN_(M_FAILED) | IN_(M_TERMINATED)))) {
        *value = f->k.terminated ? fmi2True : fmi2False;
        return fmi2OK;
    }
    say(f, fmi2Discard, "fmi2GetBooleanStatus: no Boolean status of kind %d here", (int)s);
    return fmi2Discard;
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *value)
{
    fmu *f = (fmu *)c;
    (void)value;
    if (!f) return fmi2Error;
    say(f, fmi2Discard, "fmi2GetStringStatus: no String status of kind %d", (int)s);
    return fmi2Discard;
}

/* ---- the FMU state ----------------------------------------------------------------------------- */

static void take(fmu *f, snapshot *s)
{
    memset(s, 0, sizeof *s);
    memcpy(s->magic, SNAP_MAGIC, sizeof s->magic);
    memcpy(s->guid, f->guid, sizeof s->guid); /* 38 characters and the NUL */
    s->k = f->k;
    s->k.have_state = f->state != NULL && !f->dirty;
    if (s->k.have_state) {
        wise_state_get_vector(f->state, s->k.y);
        wise_state_get_time(f->state, &s->k.time);
    }
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *FMUstate)
{
    fmu *f = (fmu *)c;
    snapshot *s;
    if (!f) return fmi2Error;
    if (!allowed(f, ANY_LIVE, "fmi2GetFMUstate")) return fmi2Error;
    if (!FMUstate) return fail(f, "fmi2GetFMUstate: a null pointer");
    s = *FMUstate ? (snapshot *)*FMUstate : (snapshot *)malloc(sizeof *s);
    if (!s) return fail(f, "fmi2GetFMUstate: out of memory");
    take(f, s);
    *FMUstate = s;
    return fmi2OK;
}

static int snapshot_ok(const fmu *f, const snapshot *s)
{
    size_t i;
    if (memcmp(s->magic, SNAP_MAGIC, sizeof s->magic) != 0 || strncmp(s->guid, f->guid, sizeof s->guid) != 0) return 0;
    if (s->k.mode < M_INSTANTIATED || s->k.mode > M_ERROR) return 0;
    for (i = 0; i < R_COUNT; i++)
        if (!isfinite(s->k.real[i])) return 0;
    for (i = 0; i < WISE_STATE_DIM; i++)
        if (!isfinite(s->k.y[i])) return 0;
    return isfinite(s->k.time) && isfinite(s->k.t_start) && isfinite(s->k.last_ok);
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate FMUstate)
{
    fmu *f = (fmu *)c;
    const snapshot *s = (const snapshot *)FMUstate;
    core keep;
    char *text;
    wise_status st;
    if (!f) return fmi2Error;
    if (!allowed(f, ANY_LIVE, "fmi2SetFMUstate")) return fmi2Error;
    if (!s || !snapshot_ok(f, s)) return fail(f, "fmi2SetFMUstate: not a state of this FMU");
    keep = f->k;
    f->k = s->k;
    f->wind[0] = f->k.real[R_WIND_N];
    f->wind[1] = f->k.real[R_WIND_E];
    f->wind[2] = f->k.real[R_WIND_D];
    if (!s->k.have_state) {
        f->dirty = 1;
        return fmi2OK;
    }
    /* the craft of the snapshot's parameters: rebuilt only when they differ from the one in hand */
    text = scenario_text(f);
    if (!text) {
        f->k = keep;
        return fail(f, "fmi2SetFMUstate: out of memory");
    }
    f->dirty = !f->built_text || strcmp(text, f->built_text) != 0;
    free(text);
    if (f->dirty && build(f) != fmi2OK) {
        fail(f, "fmi2SetFMUstate: cannot build the state's craft");
        return fmi2Error;
    }
    f->k = s->k; /* build() set the initial controls and outputs: the snapshot's values stand */
    if ((st = wise_state_set_vector(f->state, s->k.y)) != WISE_OK || (st = wise_state_set_time(f->state, s->k.time)) != WISE_OK ||
        (st = wise_state_set_controls(f->state, s->k.controls)) != WISE_OK)
        return fail(f, "fmi2SetFMUstate: %s", wise_status_str(st));
    return fmi2OK;
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *FMUstate)
{
    if (!c) return fmi2Error;
    if (FMUstate) {
        free(*FMUstate);
        *FMUstate = NULL;
    }
    return fmi2OK;
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate FMUstate, size_t *size)
{
    if (!c) return fmi2Error;
    if (!FMUstate || !size) return fail((fmu *)c, "fmi2SerializedFMUstateSize: a null pointer");
    *size = sizeof(snapshot);
    return fmi2OK;
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate FMUstate, fmi2Byte serializedState[], size_t size)
{
    if (!c) return fmi2Error;
    if (!FMUstate || !serializedState) return fail((fmu *)c, "fmi2SerializeFMUstate: a null pointer");
    if (size != sizeof(snapshot))
        return fail((fmu *)c, "fmi2SerializeFMUstate: %zu bytes given, %zu needed", size, sizeof(snapshot));
    memcpy(serializedState, FMUstate, sizeof(snapshot));
    return fmi2OK;
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[], size_t size,
                                   fmi2FMUstate *FMUstate)
{
    fmu *f = (fmu *)c;
    snapshot *s;
    if (!f) return fmi2Error;
    if (!serializedState || !FMUstate) return fail(f, "fmi2DeSerializeFMUstate: a null pointer");
    if (size != sizeof(snapshot))
        return fail(f, "fmi2DeSerializeFMUstate: %zu bytes are not a state of this FMU (%zu bytes)", size,
                    sizeof(snapshot));
    if (!(s = (snapshot *)malloc(sizeof *s))) return fail(f, "fmi2DeSerializeFMUstate: out of memory");
    memcpy(s, serializedState, sizeof *s);
    if (!snapshot_ok(f, s)) {
        free(s);
        return fail(f, "fmi2DeSerializeFMUstate: the bytes are not a state of this FMU (another build or damaged)");
    }
    *FMUstate = s;
    return fmi2OK;
}
