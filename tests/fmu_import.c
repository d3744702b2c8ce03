/* An FMI 2.0 co-simulation importer of our own, written from the standard's text, that tests the
 * FMU `wise fmu` writes: it unpacks the archive with its own ZIP reader, reads the value
 * references from modelDescription.xml, loads the binary with dlopen and drives it through the
 * fmi2 functions as a master does. It compares the FMU with `wise run` (the program, and the
 * library's scenario run), flies two instances side by side, saves and restores the FMU state (also
 * through its serialization), and makes every kind of bad call. Usage:
 *   fmu_import FILE.fmu WORKDIR WISE_PROGRAM
 *   fmu_import FILE.fmu WORKDIR WISE_PROGRAM CRAFT_DIR OTHER.fmu
 * The second form tests an FMU that `wise fmu --craft CRAFT_DIR` wrote of a craft folder, against
 * `wise run --craft CRAFT_DIR` (the folder may have moved since: the FMU carries its own copy),
 * and refuses its states in an instance of OTHER.fmu, another craft's FMU.
 * Prints one line per check and "fmu-check: ..." at the end; exits 1 if a check failed. */
#define _POSIX_C_SOURCE 200809L
#include <dlfcn.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <wise/wise.h>
#include "fmu/fmi2.h"
#include "cli/zip.h"

static int failures, checks;

static void check(int ok, const char *fmt, ...)
{
    va_list ap;
    checks++;
    if (!ok) failures++;
    printf("%s ", ok ? "ok:  " : "FAIL:");
    va_start(ap, fmt);
    vprintf(fmt, ap);
    va_end(ap);
    putchar('\n');
    fflush(stdout);
}

/* ---- the archive ------------------------------------------------------------------------------ */

static unsigned char *read_all(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    unsigned char *d;
    long n;
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    n = ftell(f);
    fseek(f, 0, SEEK_SET);
    d = (unsigned char *)malloc((size_t)n + 1);
    if (d && fread(d, 1, (size_t)n, f) != (size_t)n) {
        free(d);
        d = NULL;
    }
    fclose(f);
    if (d) d[n] = 0;
    *len = (size_t)n;
    return d;
}

static unsigned rd16(const unsigned char *p) { return (unsigned)p[0] | (unsigned)p[1] << 8; }
static unsigned long rd32(const unsigned char *p) { return rd16(p) | (unsigned long)rd16(p + 2) << 16; }

static void mkdirs(const char *path)
{
    char tmp[4096];
    size_t i;
    snprintf(tmp, sizeof tmp, "%s", path);
    for (i = 1; tmp[i]; i++)
        if (tmp[i] == '/') {
            tmp[i] = 0;
            mkdir(tmp, 0755);
            tmp[i] = '/';
        }
    mkdir(tmp, 0755);
}

/* Unpacks a store-only archive into dir, checking each CRC; the number of files, or -1. */
static int unzip(const char *path, const char *dir)
{
    size_t len, i;
    unsigned char *z = read_all(path, &len);
    unsigned long cd, n, k;
    int files = 0;
    if (!z || len < 22) return -1;
    for (i = len - 22;; i--) {
        if (rd32(z + i) == 0x06054b50UL) break;
        if (i == 0) return -1;
    }
    n = rd16(z + i + 10);
    cd = rd32(z + i + 16);
    for (k = 0; k < n; k++) {
        const unsigned char *h = z + cd;
        unsigned long crc, size, off;
        unsigned nl, xl, cl, method;
        char name[512], out[4800];
        const unsigned char *lh, *data;
        if (cd + 46 > len || rd32(h) != 0x02014b50UL) return -1;
        method = rd16(h + 10);
        crc = rd32(h + 16);
        size = rd32(h + 20);
        nl = rd16(h + 28);
        xl = rd16(h + 30);
        cl = rd16(h + 32);
        off = rd32(h + 42);
        if (nl >= sizeof name || method != 0 || rd16(h + 6) > 20) return -1;
        memcpy(name, h + 46, nl);
        name[nl] = 0;
        lh = z + off;
        if (off + 30 > len || rd32(lh) != 0x04034b50UL) return -1;
        data = lh + 30 + rd16(lh + 26) + rd16(lh + 28);
        if ((size_t)(data - z) + size > len || zip_crc32(data, size) != crc) return -1;
        if (strstr(name, "..") || name[0] == '/' || strchr(name, '\\')) return -1;
        snprintf(out, sizeof out, "%s/%s", dir, name);
        if (nl && name[nl - 1] == '/') mkdirs(out);
        else {
            FILE *f;
            char *slash = strrchr(out, '/');
            *slash = 0;
            mkdirs(out);
            *slash = '/';
            if (!(f = fopen(out, "wb")) || fwrite(data, 1, size, f) != size) return -1;
            fclose(f);
            files++;
        }
        cd += 46 + nl + xl + cl;
    }
    free(z);
    return files;
}

/* ---- modelDescription.xml ------------------------------------------------------------------------ */

#define MAX_VARS 256
static struct {
    char name[64];
    unsigned vr;
    char type; /* R I E */
    int has_start;
    double start;
} var[MAX_VARS];
static int nvar;
static char guid[64], identifier[64];

static int attribute(const char *tag, const char *name, char *out, size_t cap)
{
    char key[64];
    const char *p, *q, *end = strchr(tag, '>');
    snprintf(key, sizeof key, " %s=\"", name);
    p = strstr(tag, key);
    if (!p || (end && p > end)) return 0;
    p += strlen(key);
    q = strchr(p, '"');
    if (!q || (size_t)(q - p) >= cap) return 0;
    memcpy(out, p, (size_t)(q - p));
    out[q - p] = 0;
    return 1;
}

static int read_description(const char *path)
{
    size_t len;
    char *x = (char *)read_all(path, &len), *p, buf[64];
    if (!x) return 0;
    if (!(p = strstr(x, "<fmiModelDescription")) || !attribute(p, "guid", guid, sizeof guid)) return 0;
    if (!(p = strstr(x, "<CoSimulation")) || !attribute(p, "modelIdentifier", identifier, sizeof identifier)) return 0;
    for (p = strstr(x, "<ScalarVariable "); p && nvar < MAX_VARS; p = strstr(p + 1, "<ScalarVariable ")) {
        char *t = strstr(p, ">") + 1;
        while (*t == ' ' || *t == '\n') t++;
        if (!attribute(p, "name", var[nvar].name, sizeof var[nvar].name) || !attribute(p, "valueReference", buf, sizeof buf))
            return 0;
        var[nvar].vr = (unsigned)strtoul(buf, NULL, 10);
        var[nvar].type = strncmp(t, "<Real", 5) == 0 ? 'R' : strncmp(t, "<Integer", 8) == 0 ? 'I' : 'E';
        var[nvar].has_start = attribute(t, "start", buf, sizeof buf);
        var[nvar].start = var[nvar].has_start ? strtod(buf, NULL) : 0.0;
        nvar++;
    }
    free(x);
    return nvar > 0;
}

static unsigned vr_of(const char *name)
{
    int i;
    for (i = 0; i < nvar; i++)
        if (strcmp(var[i].name, name) == 0) return var[i].vr;
    fprintf(stderr, "fmu_import: no variable '%s' in modelDescription.xml\n", name);
    exit(1);
}

/* ---- the binary ------------------------------------------------------------------------------- */

static struct {
    const char *(*GetTypesPlatform)(void);
    const char *(*GetVersion)(void);
    fmi2Component (*Instantiate)(fmi2String, fmi2Type, fmi2String, fmi2String, const fmi2CallbackFunctions *,
                                 fmi2Boolean, fmi2Boolean);
    void (*FreeInstance)(fmi2Component);
    fmi2Status (*SetupExperiment)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real);
    fmi2Status (*EnterInitializationMode)(fmi2Component);
    fmi2Status (*ExitInitializationMode)(fmi2Component);
    fmi2Status (*Terminate)(fmi2Component);
    fmi2Status (*Reset)(fmi2Component);
    fmi2Status (*GetReal)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Real *);
    fmi2Status (*GetInteger)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Integer *);
    fmi2Status (*SetReal)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2Real *);
    fmi2Status (*SetInteger)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2Integer *);
    fmi2Status (*GetFMUstate)(fmi2Component, fmi2FMUstate *);
    fmi2Status (*SetFMUstate)(fmi2Component, fmi2FMUstate);
    fmi2Status (*FreeFMUstate)(fmi2Component, fmi2FMUstate *);
    fmi2Status (*SerializedFMUstateSize)(fmi2Component, fmi2FMUstate, size_t *);
    fmi2Status (*SerializeFMUstate)(fmi2Component, fmi2FMUstate, fmi2Byte *, size_t);
    fmi2Status (*DeSerializeFMUstate)(fmi2Component, const fmi2Byte *, size_t, fmi2FMUstate *);
    fmi2Status (*DoStep)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
    fmi2Status (*GetRealStatus)(fmi2Component, const fmi2StatusKind, fmi2Real *);
    fmi2Status (*GetBooleanStatus)(fmi2Component, const fmi2StatusKind, fmi2Boolean *);
} fmi;

static void *sym(void *lib, const char *name)
{
    void *p = dlsym(lib, name);
    if (!p) {
        fprintf(stderr, "fmu_import: the binary does not export %s\n", name);
        exit(1);
    }
    return p;
}

#define LOAD(lib, f) memcpy(&fmi.f, &(void *){sym(lib, "fmi2" #f)}, sizeof fmi.f)

/* The logger: every message is kept (the last one) and counted. */
static char last_message[2048];
static int messages;
static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String category,
                   fmi2String message, ...)
{
    va_list ap;
    (void)env;
    (void)category;
    va_start(ap, message);
    vsnprintf(last_message, sizeof last_message, message, ap);
    va_end(ap);
    messages++;
    if (getenv("FMU_IMPORT_VERBOSE")) printf("  [%s, status %d] %s\n", name, (int)status, last_message);
}
static const fmi2CallbackFunctions callbacks = {logger, NULL, NULL, NULL, NULL};
static char resources_uri[4400];
static const char *craft_dir; /* the folder mode's CRAFT_DIR, else NULL */

/* ---- one flight ------------------------------------------------------------------------------------ */

#define OUT_N 13
static const char *const out_names[OUT_N] = {"x", "y", "z", "H", "u", "v", "w", "airspeed", "phi", "theta", "psi",
                                              "q", "aero.Fz"};
static const char *const input_names[4] = {"elevator", "aileron", "rudder", "power"};

typedef struct flight {
    const char *name;
    int trim, rk45, sea;      /* start = trim; integrator rk45; a JONSWAP sea */
    double dt;
    int n;                    /* communication steps */
    double t[1100];           /* the communication points, t[0] = 0 */
    double u[1100][4];        /* the absolute controls from t[k] to t[k + 1] (rad, fraction) */
    double deg[1100][3];      /* the deflections in degrees, as the scenario file gives them */
    double wind_n;
} flight;

typedef struct result {
    double out[1100][OUT_N];
    double x0[4];
    fmi2Status last;
} result;

static fmi2Component instantiate(const char *name)
{
    return fmi.Instantiate(name, fmi2CoSimulation, guid, resources_uri, &callbacks, fmi2False, fmi2False);
}

static void get_outputs(fmi2Component c, double *o)
{
    fmi2ValueReference vr[OUT_N];
    int i;
    for (i = 0; i < OUT_N; i++) vr[i] = vr_of(out_names[i]);
    fmi.GetReal(c, vr, OUT_N, o);
}

/* Sets the parameters and initializes; the initial controls into x0. */
static int start(fmi2Component c, const flight *fl, double *x0)
{
    fmi2ValueReference ivr[3] = {vr_of("start"), vr_of("integrator"), vr_of("sea")};
    fmi2Integer iv[3];
    fmi2ValueReference rvr[5] = {vr_of("dt"), vr_of("speed"), vr_of("height"), vr_of("sea_height"), vr_of("sea_period")};
    fmi2Real rv[5];
    fmi2ValueReference x0vr[4] = {vr_of("elevator0"), vr_of("aileron0"), vr_of("rudder0"), vr_of("power0")};
    iv[0] = fl->trim ? 2 : 1;
    iv[1] = fl->rk45 ? 2 : 1;
    iv[2] = fl->sea ? 3 : 1;
    rv[0] = fl->dt;
    rv[1] = 40.0;
    rv[2] = 1.7;
    rv[3] = 0.6;
    rv[4] = 4.0;
    if (fmi.SetInteger(c, ivr, 3, iv) != fmi2OK || fmi.SetReal(c, rvr, 5, rv) != fmi2OK) return 0;
    if (fmi.SetupExperiment(c, fmi2False, 0.0, fl->t[0], fmi2True, fl->t[fl->n]) != fmi2OK) return 0;
    if (fmi.EnterInitializationMode(c) != fmi2OK) return 0;
    if (fmi.GetReal(c, x0vr, 4, x0) != fmi2OK) return 0;
    return 1;
}

/* Every variable with a start value in modelDescription.xml reads it back from a new instance
 * left at its defaults, in initialization mode (FMI 2.0, 2.2.7; no fmi2Get before it, 4.2.4):
 * the binary's defaults and the XML are one. speed, if not NaN, is the trim's start the XML must
 * give (the craft's cruise). */
static void check_starts(double speed)
{
    fmi2Component c = instantiate("starts");
    int i, n = 0, bad = -1;
    double got = 0, xml_speed = NAN;
    if (c && (fmi.SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, 1.0) != fmi2OK ||
              fmi.EnterInitializationMode(c) != fmi2OK)) {
        check(0, "a new instance at its defaults enters initialization mode");
        fmi.FreeInstance(c);
        return;
    }
    for (i = 0; c && i < nvar; i++) {
        fmi2ValueReference vr = var[i].vr;
        if (!var[i].has_start) continue;
        if (var[i].type == 'R') {
            fmi2Real v;
            if (fmi.GetReal(c, &vr, 1, &v) != fmi2OK) v = NAN;
            got = v;
        } else {
            fmi2Integer v;
            if (fmi.GetInteger(c, &vr, 1, &v) != fmi2OK) v = -99;
            got = v;
        }
        if (strcmp(var[i].name, "speed") == 0) xml_speed = var[i].start;
        if (got != var[i].start && bad < 0) bad = i;
        n++;
    }
    check(c && bad < 0 && n > 10, "a new instance's %d parameters and inputs read their modelDescription.xml start values%s%s",
          n, bad >= 0 ? ": not " : "", bad >= 0 ? var[bad].name : "");
    if (!isnan(speed)) check(xml_speed == speed, "the trim's speed starts at the craft's cruise, %g m/s (%g)", speed, xml_speed);
    if (c) fmi.FreeInstance(c);
}

/* The input that, added to x0, gives the control u exactly (the FMU adds them in double). */
static double increment(double x0, double u)
{
    double d = u - x0;
    int k;
    for (k = 0; k < 8 && x0 + d != u; k++) d = nextafter(d, x0 + d < u ? INFINITY : -INFINITY);
    return d;
}

/* Inputs whose sum with the initial controls missed the control aimed at (none should). */
static int inexact;

/* Not every double is x0 + d for some double d (the sum rounds to a finer grid than d's when
 * |x0 + d| < |d|): a number of degrees near deg whose control the FMU can reach from x0. */
static double reachable(double deg, double x0)
{
    double d = deg;
    int k;
    for (k = 0; k < 1000; k++) {
        double u = d * (3.14159265358979323846 / 180.0);
        if (x0 + increment(x0, u) == u) return d;
        d = nextafter(d, INFINITY);
    }
    return deg;
}

static fmi2Status set_inputs(fmi2Component c, const flight *fl, const double *x0, int k)
{
    fmi2ValueReference vr[5];
    double v[5];
    int i;
    for (i = 0; i < 4; i++) {
        vr[i] = vr_of(input_names[i]);
        v[i] = increment(x0[i], fl->u[k][i]);
        if (x0[i] + v[i] != fl->u[k][i]) inexact++;
    }
    vr[4] = vr_of("wind_n");
    v[4] = fl->wind_n;
    return fmi.SetReal(c, vr, 5, v);
}

/* Flies a flight through the FMU, alone or (other != NULL) stepping another instance between its
 * steps; the outputs at every communication point. */
static int fly(const flight *fl, result *r, const flight *other, result *ro)
{
    fmi2Component c = instantiate(fl->name), d = other ? instantiate(other->name) : NULL;
    double x0d[4];
    int k;
    if (!c || (other && !d)) return 0;
    if (!start(c, fl, r->x0) || (d && !start(d, other, x0d))) return 0;
    if (set_inputs(c, fl, r->x0, 0) != fmi2OK || (d && set_inputs(d, other, x0d, 0) != fmi2OK)) return 0;
    if (fmi.ExitInitializationMode(c) != fmi2OK || (d && fmi.ExitInitializationMode(d) != fmi2OK)) return 0;
    get_outputs(c, r->out[0]);
    if (d) get_outputs(d, ro->out[0]);
    for (k = 0; k < fl->n; k++) {
        if (k > 0 && set_inputs(c, fl, r->x0, k) != fmi2OK) return 0;
        if ((r->last = fmi.DoStep(c, fl->t[k], fl->t[k + 1] - fl->t[k], fmi2True)) != fmi2OK) return 0;
        get_outputs(c, r->out[k + 1]);
        if (d) {
            if (k > 0 && set_inputs(d, other, x0d, k) != fmi2OK) return 0;
            if (fmi.DoStep(d, other->t[k], other->t[k + 1] - other->t[k], fmi2True) != fmi2OK) return 0;
            get_outputs(d, ro->out[k + 1]);
        }
    }
    fmi.Terminate(c);
    fmi.FreeInstance(c);
    if (d) {
        fmi.Terminate(d);
        fmi.FreeInstance(d);
    }
    return 1;
}

/* ---- the same flight by `wise run` ------------------------------------------------------------------- */

/* The shortest text that reads back as the same double. */
static const char *num(double v, char *buf)
{
    int p;
    for (p = 1; p <= 17; p++) {
        snprintf(buf, 32, "%.*g", p, v);
        if (strtod(buf, NULL) == v) break;
    }
    return buf;
}

/* The flight as a scenario file: the controls as step schedules, every communication point a
 * breakpoint of some channel (a channel's value changes only at its own breakpoints: see
 * make_flight), so that the run lands a step on each, as the FMU ends a step on each. */
static char *scenario(const flight *fl)
{
    static char text[60000];
    size_t len = 0;
    int ch, k;
    len += (size_t)snprintf(text + len, sizeof text - len,
                            "[run]\nend = %.17g\nintegrator = %s\ndt = %.17g\noutput_rate = 16\n[craft]\nthrust = esdu\n"
                            "hydro = hull\nrates = per-rad-s\nair = isa\n[initial]\n",
                            fl->t[fl->n], fl->rk45 ? "rk45" : "rk4", fl->dt);
    if (fl->trim) len += (size_t)snprintf(text + len, sizeof text - len, "kind = trim\nspeed = 40\nheight = 1.7\n");
    else len += (size_t)snprintf(text + len, sizeof text - len, "kind = rest\n");
    if (fl->sea)
        len += (size_t)snprintf(text + len, sizeof text - len,
                                "[sea]\nkind = jonswap\nheight = 0.6\nperiod = 4\ndirection = 0\nseed = 1\n");
    len += (size_t)snprintf(text + len, sizeof text - len, "[schedule]\n");
    for (ch = 0; ch < 4; ch++) {
        len += (size_t)snprintf(text + len, sizeof text - len, "%s = step", input_names[ch]);
        for (k = 0; k < fl->n; k++)
            if (k % 4 == ch || k == 0) {
                char a[32], b[32];
                len += (size_t)snprintf(text + len, sizeof text - len, " %s:%s", num(fl->t[k], a),
                                        num(ch < 3 ? fl->deg[k][ch] : fl->u[k][ch], b));
            }
        len += (size_t)snprintf(text + len, sizeof text - len, "\n");
    }
    return text;
}

/* A control in rad exactly as the scenario reader gives it for a value in degrees. */
static double as_read(double deg) { return deg * (3.14159265358979323846 / 180.0); }

/* The controls of the flight: each channel changes only at its own communication points (k % 4 ==
 * its index), so that the scenario's breakpoints carry every change; deflections are what the
 * scenario reader makes of a number of degrees, so both sides hold the same doubles. */
static double trim_x0[4]; /* the trim's controls (the FMU's elevator0 ...) */

static void make_flight(flight *fl, const char *name, int trim, int rk45, int sea, double dt, int n, const double *steps,
                        int nsteps)
{
    int k, ch;
    memset(fl, 0, sizeof *fl);
    fl->name = name;
    fl->trim = trim;
    fl->rk45 = rk45;
    fl->sea = sea;
    fl->dt = dt;
    fl->n = n;
    for (k = 0; k < n; k++) fl->t[k + 1] = fl->t[k] + steps[k % nsteps];
    for (k = 0; k < n; k++)
        for (ch = 0; ch < 4; ch++) {
            double deg = 0.0, power = trim ? 0.3 : 0.0;
            int kk = k - ((k - ch) % 4 + 4) % 4; /* the channel's last own point at or before k */
            double t = kk >= 0 ? fl->t[kk] : 0.0;
            if (ch == 0) deg = trim ? 0.7 + (t >= 2.0 && t < 3.0 ? -2.0 : 0.0) : (t >= 5.0 ? -3.0 : 0.0);
            if (ch == 1) deg = t >= 4.0 && t < 4.5 ? 1.5 : 0.0;
            if (ch == 2) deg = t >= 6.0 ? -1.0 : 0.0;
            if (ch == 3) power = trim ? (t >= 1.0 ? 0.45 : 0.3) : (t >= 0.5 ? 1.0 : 0.0);
            if (ch < 3 && trim) deg = reachable(deg, trim_x0[ch]);
            fl->u[k][ch] = ch < 3 ? as_read(deg) : power;
            if (ch < 3) fl->deg[k][ch] = deg;
        }
}

/* Records every sink call. */
typedef struct recording {
    int n;
    double t[2000];
    wise_record r[2000];
} recording;

static wise_status keep(void *ctx, const wise_record *rec)
{
    recording *g = (recording *)ctx;
    if (g->n < 2000) {
        g->t[g->n] = rec->time;
        g->r[g->n++] = *rec;
    }
    return WISE_OK;
}

static void from_record(const wise_record *r, double *o)
{
    double v[OUT_N];
    v[0] = r->pos_ned.x; v[1] = r->pos_ned.y; v[2] = r->pos_ned.z; v[3] = r->height;
    v[4] = r->vel_body.x; v[5] = r->vel_body.y; v[6] = r->vel_body.z; v[7] = r->airspeed;
    v[8] = r->euler.phi; v[9] = r->euler.theta; v[10] = r->euler.psi; v[11] = r->rates_body.y;
    v[12] = r->slot[WISE_SLOT_AERO].force.z;
    memcpy(o, v, sizeof v);
}

/* The scenario flown as wise_scenario_run flies it (setup, schedule, wise_run), recording at
 * 16 Hz; *end gets the record of the state the run ends on. */
static int library_run(const char *text, recording *g, double *end)
{
    wise_scenario *sc = NULL;
    wise_craft *craft = NULL;
    wise_state *state = NULL;
    wise_schedule *sched = NULL;
    wise_error_info err = wise_error_info_default();
    wise_scenario_info info = wise_scenario_info_default();
    wise_run_def rd = wise_run_def_default();
    wise_run_result res = wise_run_result_default();
    wise_sink sink = wise_sink_default();
    wise_record rec;
    int ok;
    if (wise_scenario_parse(text, strlen(text), "fmu_import", &sc, &err) != WISE_OK ||
        (craft_dir && wise_scenario_set_craft(sc, craft_dir, &err) != WISE_OK)) {
        fprintf(stderr, "fmu_import: %s:%ld: %s\n", err.source, err.line, err.message);
        wise_scenario_destroy(sc);
        return 0;
    }
    wise_scenario_get_info(sc, &info);
    ok = wise_scenario_setup(sc, &craft, &state) == WISE_OK && wise_scenario_schedule(sc, &sched) == WISE_OK;
    sink.ctx = g;
    sink.write = keep;
    g->n = 0;
    rd.t_end = info.t_end;
    rd.integrator = info.integrator;
    rd.dt = info.dt;
    rd.rtol = info.rtol;
    rd.atol = info.atol;
    rd.schedule = sched;
    rd.sink = &sink;
    rd.output_rate = 16.0;
    ok = ok && wise_run(craft, state, &rd, &res) == WISE_OK;
    /* the state's controls stay the run's base; the FMU's are those of its last step */
    ok = ok && wise_state_set_controls(state, res.controls) == WISE_OK;
    memset(&rec, 0, sizeof rec);
    rec.size = sizeof rec;
    ok = ok && wise_record_state(craft, state, &rec) == WISE_OK;
    if (ok) from_record(&rec, end);
    wise_schedule_destroy(sched);
    wise_state_destroy(state);
    wise_craft_destroy(craft);
    wise_scenario_destroy(sc);
    return ok;
}

static double max_rel(const double *a, const double *b, int n)
{
    double m = 0.0;
    int i;
    for (i = 0; i < n; i++) {
        double d = fabs(a[i] - b[i]) / fmax(1.0, fabs(b[i]));
        if (d > m || d != d) m = d != d ? INFINITY : d;
    }
    return m;
}

/* The FMU against the library's run of the same scenario and against `wise run` FILE --out CSV. */
static void compare(const flight *fl, const result *r, const char *work, const char *wise)
{
    static recording g;
    double end[OUT_N], worst = 0.0;
    char path[4300], csv[4300], cmd[9000];
    const char *text = scenario(fl);
    FILE *f;
    int k, matched = 0;
    snprintf(path, sizeof path, "%s/%s.scn", work, fl->name);
    snprintf(csv, sizeof csv, "%s/%s.csv", work, fl->name);
    f = fopen(path, "w");
    fputs(text, f);
    fclose(f);
    if (!library_run(text, &g, end)) {
        check(0, "%s: the library flies the same scenario", fl->name);
        return;
    }
    check(memcmp(end, r->out[fl->n], sizeof end) == 0,
          "%s: the FMU's state at %.4g s is the state wise_run ends on, bit for bit (%.3g)", fl->name, fl->t[fl->n], max_rel(end, r->out[fl->n], OUT_N));
    for (k = 0; k < OUT_N; k++) if (end[k] != r->out[fl->n][k]) printf("  %s %.17g %.17g\n", out_names[k], end[k], r->out[fl->n][k]);
    /* wise run records by its dense output at the communication points (1/16 s): the state
     * there to its last bits, as y0 + (y1 - y0) */
    for (k = 0; k <= fl->n && k < g.n; k++)
        if (g.t[k] == fl->t[k]) {
            double o[OUT_N], d;
            from_record(&g.r[k], o);
            d = max_rel(o, r->out[k], OUT_N);
            if (d > worst) worst = d;
            matched++;
        }
    if (fl->t[1] == 0.0625) {
        check(matched == fl->n + 1 && worst < 1e-12,
              "%s: at all %d communication points the outputs are within %.2g (relative, or absolute below 1) of "
              "wise run's records", fl->name, matched, worst);
    }
    snprintf(cmd, sizeof cmd, "%s run %s%s%s --out %s --force > %s/%s.summary", wise, path, craft_dir ? " --craft " : "",
             craft_dir ? craft_dir : "", csv, work, fl->name);
    check(system(cmd) == 0, "%s: wise run %s.scn%s%s", fl->name, fl->name, craft_dir ? " --craft " : "",
          craft_dir ? craft_dir : "");
    if (fl->t[1] == 0.0625) {
        /* every row of wise run's CSV against the FMU's values printed the same way */
        FILE *in = fopen(csv, "r");
        char line[8192];
        int row = 0, same = 0, cells = 0, last_digit = 0;
        if (in && fgets(line, sizeof line, in)) {
            while (fgets(line, sizeof line, in) && row <= fl->n) {
                double c[40];
                char *p = line;
                int i;
                for (i = 0; i < 40; i++) {
                    c[i] = strtod(p, &p);
                    if (*p == ',') p++;
                }
                /* x y z H: columns 1-4 (%.4f %.4f %.4f %.5f); u v w V: 6-9 (%.5f); phi theta psi: 13-15
                 * (%.5f deg) */
                {
                    static const int col[11] = {1, 2, 3, 4, 6, 7, 8, 9, 13, 14, 15};
                    static const int out[11] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
                    for (i = 0; i < 11; i++) {
                        double v = r->out[row][out[i]] * (i >= 8 ? 180.0 / 3.14159265358979323846 : 1.0);
                        char a[64], b[64];
                        snprintf(a, sizeof a, i < 3 ? "%.4f" : "%.5f", v);
                        snprintf(b, sizeof b, i < 3 ? "%.4f" : "%.5f", c[col[i]]);
                        if (strcmp(a, b) == 0) same++;
                        else if (fabs(atof(a) - atof(b)) < (i < 3 ? 1.01e-4 : 1.01e-5)) last_digit++;
                        cells++;
                    }
                }
                row++;
            }
        }
        if (in) fclose(in);
        check(row == fl->n + 1 && same + last_digit == cells,
              "%s: wise run's CSV, %d rows: %d of %d values as the FMU's printed the same way, %d one unit of the last "
              "digit apart", fl->name, row, same, cells, last_digit);
    }
}

/* ---- the checks ------------------------------------------------------------------------------------ */

static void misuse(void)
{
    fmi2Component c;
    fmi2ValueReference vr = vr_of("speed"), in = vr_of("power"), out = vr_of("airspeed"), bad = 9999;
    fmi2Real v = 0, nan = NAN;
    fmi2Status st;
    int before;
    /* instantiation refused: a NULL instance and a message */
    before = messages;
    check(!fmi.Instantiate("a", fmi2CoSimulation, "{not-this-guid}", resources_uri, &callbacks, 0, 0) && messages > before,
          "a wrong guid is refused, with a message: %s", last_message);
    before = messages;
    check(!fmi.Instantiate("a", fmi2ModelExchange, guid, resources_uri, &callbacks, 0, 0) && messages > before,
          "model exchange is refused, with a message: %s", last_message);
    before = messages;
    check(!fmi.Instantiate("a", fmi2CoSimulation, guid, "file:///no/such/folder", &callbacks, 0, 0) && messages > before,
          "a resources folder without the craft is refused: %s", last_message);
    check(!fmi.Instantiate("", fmi2CoSimulation, guid, resources_uri, &callbacks, 0, 0), "an empty instance name is refused");
    /* wrong call order */
    c = instantiate("misuse");
    before = messages;
    st = fmi.DoStep(c, 0.0, 0.1, fmi2True);
    check(st == fmi2Error && messages > before, "fmi2DoStep before initialization: fmi2Error: %s", last_message);
    st = fmi.SetupExperiment(c, 0, 0, 0, 0, 0);
    check(st == fmi2Error, "after an error only fmi2Reset (or a saved state) goes on: %s", last_message);
    fmi.Reset(c);
    before = messages;
    check(fmi.EnterInitializationMode(c) == fmi2Error && messages > before,
          "initialization before fmi2SetupExperiment: fmi2Error: %s", last_message);
    fmi.Reset(c);
    before = messages;
    check(fmi.GetReal(c, &out, 1, &v) == fmi2Error && messages > before, "outputs before initialization: %s", last_message);
    fmi.Reset(c);
    before = messages;
    check(fmi.GetReal(c, &bad, 1, &v) == fmi2Error && messages > before, "an unknown value reference: %s", last_message);
    fmi.Reset(c);
    before = messages;
    check(fmi.SetReal(c, &out, 1, &v) == fmi2Error && messages > before, "setting an output: %s", last_message);
    fmi.Reset(c);
    v = 400.0;
    fmi.SetReal(c, &vr, 1, &v);
    fmi.SetupExperiment(c, 0, 0, 0, 0, 0);
    fmi.EnterInitializationMode(c);
    before = messages;
    check(fmi.ExitInitializationMode(c) == fmi2Error && messages > before,
          "a trim speed of 400 m/s: fmi2Error: %s", last_message);
    fmi.Reset(c);
    fmi.SetupExperiment(c, 0, 0, 0, 1, 1.0);
    fmi.EnterInitializationMode(c);
    fmi.ExitInitializationMode(c);
    v = 40.0;
    before = messages;
    check(fmi.SetReal(c, &vr, 1, &v) == fmi2Error && messages > before, "a parameter after initialization: %s",
          last_message);
    fmi.Reset(c);
    fmi.SetupExperiment(c, 0, 0, 0, 1, 1.0);
    fmi.EnterInitializationMode(c);
    fmi.ExitInitializationMode(c);
    before = messages;
    st = fmi.SetReal(c, &in, 1, &nan);
    fmi.GetReal(c, &in, 1, &v);
    check(st == fmi2Discard && v == 0.0 && messages > before, "a NaN input: fmi2Discard, the input kept: %s", last_message);
    v = 0.9;
    before = messages;
    st = fmi.SetReal(c, &in, 1, &v);
    fmi.GetReal(c, &in, 1, &v);
    check(st == fmi2Discard && v == 0.0 && messages > before, "power beyond 1 in force: fmi2Discard: %s", last_message);
    check(fmi.DoStep(c, 0.0, 0.5, fmi2True) == fmi2OK, "the step after refused inputs flies");
    before = messages;
    check(fmi.DoStep(c, 0.4, 0.1, fmi2True) == fmi2Error && messages > before, "a communication point not the FMU's time: %s",
          last_message);
    fmi.Reset(c);
    fmi.SetupExperiment(c, 0, 0, 0, 1, 1.0);
    fmi.EnterInitializationMode(c);
    fmi.ExitInitializationMode(c);
    before = messages;
    check(fmi.DoStep(c, 0.0, 2.0, fmi2True) == fmi2Error && messages > before, "a step past the stop time: %s", last_message);
    fmi.FreeInstance(c);
    fmi.FreeInstance(NULL);
}

/* A step that fails part way, for a reason the FMU cannot see coming: the time itself. From
 * 2^43 - 0.5 s a step of 0.7 ms moves the time by one spacing of the doubles there (0.98 ms); past
 * 2^43 s the spacing is 1.95 ms and the step no longer moves it (WISE_E_STALLED). */
static void failing_step(void)
{
    fmi2Component c = instantiate("stalls");
    fmi2ValueReference dt = vr_of("dt"), x = vr_of("x");
    fmi2Real v = 0.0007, last = -1, xx = 0;
    fmi2Boolean term = 0;
    fmi2Status st;
    double t0 = ldexp(1.0, 43) - 0.5;
    int before;
    fmi.SetReal(c, &dt, 1, &v);
    fmi.SetupExperiment(c, 0, 0, t0, 0, 0);
    fmi.EnterInitializationMode(c);
    fmi.ExitInitializationMode(c);
    before = messages;
    st = fmi.DoStep(c, t0, 1.0, fmi2True);
    fmi.GetRealStatus(c, fmi2LastSuccessfulTime, &last);
    fmi.GetBooleanStatus(c, fmi2Terminated, &term);
    fmi.GetReal(c, &x, 1, &xx);
    check(st == fmi2Discard && last >= ldexp(1.0, 43) && last < t0 + 1.0 && term && xx > 10.0 && messages > before,
          "a step that fails part way: fmi2Discard, last successful time 2^43 + %.4g s, terminated, x = %.2f m there: %s",
          last - ldexp(1.0, 43), xx, last_message);
    before = messages;
    check(fmi.DoStep(c, last, 0.1, fmi2True) == fmi2Error && messages > before, "no step after a failed one: %s",
          last_message);
    fmi.Reset(c);
    fmi.SetReal(c, &dt, 1, &v);
    fmi.SetupExperiment(c, 0, 0, ldexp(1.0, 44), 0, 0);
    fmi.EnterInitializationMode(c);
    fmi.ExitInitializationMode(c);
    before = messages;
    check(fmi.DoStep(c, ldexp(1.0, 44), 1.0, fmi2True) == fmi2Error && messages > before,
          "a step that cannot start: fmi2Error: %s", last_message);
    fmi.FreeInstance(c);
}

/* Saves the state at 5 s, flies on to 10 s; restores and flies again; and the same through the
 * serialization, into another instance. */
static void fmu_state(const flight *fl, const result *alone)
{
    fmi2Component c = instantiate("saved"), d = instantiate("restored");
    fmi2FMUstate s = NULL, s2 = NULL;
    double x0[4], o[OUT_N];
    size_t size = 0;
    fmi2Byte *bytes;
    int k, half = fl->n / 2, same = 1, same2 = 1;
    start(c, fl, x0);
    set_inputs(c, fl, x0, 0);
    fmi.ExitInitializationMode(c);
    for (k = 0; k < half; k++) {
        if (k) set_inputs(c, fl, x0, k);
        fmi.DoStep(c, fl->t[k], fl->t[k + 1] - fl->t[k], fmi2False);
    }
    check(fmi.GetFMUstate(c, &s) == fmi2OK && s, "fmi2GetFMUstate at %.4g s", fl->t[half]);
    for (; k < fl->n; k++) {
        set_inputs(c, fl, x0, k);
        fmi.DoStep(c, fl->t[k], fl->t[k + 1] - fl->t[k], fmi2False);
    }
    fmi.SetFMUstate(c, s);
    for (k = half; k < fl->n; k++) {
        set_inputs(c, fl, x0, k);
        fmi.DoStep(c, fl->t[k], fl->t[k + 1] - fl->t[k], fmi2False);
        get_outputs(c, o);
        same = same && memcmp(o, alone->out[k + 1], sizeof o) == 0;
    }
    check(same, "restored at %.4g s, the flight to %.4g s is the one flown straight through, bit for bit", fl->t[half],
          fl->t[fl->n]);
    fmi.SerializedFMUstateSize(c, s, &size);
    bytes = (fmi2Byte *)malloc(size);
    check(fmi.SerializeFMUstate(c, s, bytes, size) == fmi2OK, "serialized: %zu bytes", size);
    check(fmi.DeSerializeFMUstate(d, bytes, size, &s2) == fmi2OK && fmi.SetFMUstate(d, s2) == fmi2OK,
          "deserialized into a new instance, only instantiated");
    for (k = half; k < fl->n; k++) {
        set_inputs(d, fl, x0, k);
        fmi.DoStep(d, fl->t[k], fl->t[k + 1] - fl->t[k], fmi2False);
        get_outputs(d, o);
        same2 = same2 && memcmp(o, alone->out[k + 1], sizeof o) == 0;
    }
    check(same2, "the new instance flies on from the bytes as the first did, bit for bit");
    bytes[size / 2] ^= 0x55;
    bytes[0] ^= 1;
    fmi.FreeFMUstate(d, &s2);
    check(fmi.DeSerializeFMUstate(d, bytes, size, &s2) == fmi2Error && !s2, "damaged bytes are refused: %s", last_message);
    check(fmi.DeSerializeFMUstate(d, bytes, size - 1, &s2) == fmi2Error, "so are bytes of the wrong length");
    fmi.FreeFMUstate(c, &s);
    check(s == NULL, "fmi2FreeFMUstate clears the pointer");
    free(bytes);
    fmi.FreeInstance(c);
    fmi.FreeInstance(d);
}

/* A uniform wind through the input against the library with the same wind. */
static wise_status uniform(void *ctx, double time, wise_vec3 pos, wise_vec3 *out)
{
    (void)time;
    (void)pos;
    *out = *(const wise_vec3 *)ctx;
    return WISE_OK;
}

static void wind(const flight *fl, const result *r)
{
    wise_scenario *sc = NULL;
    wise_craft *craft = NULL;
    wise_state *state = NULL;
    wise_schedule *sched = NULL;
    wise_wind w = wise_wind_still();
    wise_vec3 wv = {fl->wind_n, 0.0, 0.0};
    wise_run_def rd = wise_run_def_default();
    wise_run_result res = wise_run_result_default();
    wise_record rec;
    const char *text = scenario(fl);
    double end[OUT_N];
    int ok;
    ok = wise_scenario_parse(text, strlen(text), "wind", &sc, NULL) == WISE_OK &&
         wise_scenario_setup(sc, &craft, &state) == WISE_OK && wise_scenario_schedule(sc, &sched) == WISE_OK;
    w.eval = uniform;
    w.ctx = &wv;
    ok = ok && wise_craft_set_wind(craft, &w) == WISE_OK;
    rd.t_end = fl->t[fl->n];
    rd.dt = fl->dt;
    rd.schedule = sched;
    ok = ok && wise_run(craft, state, &rd, &res) == WISE_OK;
    /* the state's controls stay the run's base; the FMU's are those of its last step */
    ok = ok && wise_state_set_controls(state, res.controls) == WISE_OK;
    memset(&rec, 0, sizeof rec);
    rec.size = sizeof rec;
    ok = ok && wise_record_state(craft, state, &rec) == WISE_OK;
    if (ok) from_record(&rec, end);
    check(fabs(r->out[0][7] - (40.0 - fl->wind_n)) < 1e-9,
          "wind: %.1f m/s toward north on the trimmed cruise heading north: airspeed %.6f m/s at the start",
          fl->wind_n, r->out[0][7]);
    check(ok && memcmp(end, r->out[fl->n], sizeof end) == 0,
          "wind: at %.4g s the FMU is the library's run with the same uniform wind, bit for bit", fl->t[fl->n]);
    wise_schedule_destroy(sched);
    wise_state_destroy(state);
    wise_craft_destroy(craft);
    wise_scenario_destroy(sc);
}

/* An attribute of the root element of an unpacked FMU's modelDescription.xml into out. */
static int root_attribute(const char *dir, const char *name, char *out, size_t cap)
{
    char path[4500], *x, *p;
    size_t len;
    int ok;
    snprintf(path, sizeof path, "%s/modelDescription.xml", dir);
    if (!(x = (char *)read_all(path, &len))) return 0;
    ok = (p = strstr(x, "<fmiModelDescription")) && attribute(p, name, out, cap);
    free(x);
    return ok;
}

/* The FMU of a craft folder: the craft it flies is the folder's (its mass), the same flights as
 * `wise run --craft DIR`; resources/ changed after writing are refused; its states are refused
 * by another craft's FMU. */
static void folder_mode(const char *work, const char *wise, const char *unzipped, const char *other)
{
    static flight cruise, sea;
    static result rc, rs;
    static const double sixteenth[1] = {0.0625};
    wise_design *d = NULL;
    wise_error_info e = wise_error_info_default();
    wise_craft_def def = wise_craft_def_default();
    char dir[4400], cmd[20000], other_guid[64], other_uri[4500];
    double mass = 0.0;
    fmi2ValueReference mvr = vr_of("mass");
    fmi2Component c;
    int ok = wise_design_load(craft_dir, &d, &e) == WISE_OK && wise_design_craft_def(d, &def) == WISE_OK;
    check(ok && def.mass > 0, "the craft folder %s reads: %s, %.1f kg", craft_dir, wise_design_name(d), def.mass);
    check_starts(def.cruise_speed);
    {
        flight probe;
        memset(&probe, 0, sizeof probe);
        probe.trim = 1;
        probe.dt = 0.01;
        probe.n = 1;
        probe.t[1] = 1.0;
        c = instantiate("probe");
        ok = c && start(c, &probe, trim_x0) && fmi.GetReal(c, &mvr, 1, &mass) == fmi2OK;
        check(ok && mass == def.mass,
              "the FMU flies the folder's craft: mass %.1f kg; its trim at 40 m/s and H = 1.7 m: elevator0 %.4f deg, "
              "power0 %.4f", mass, trim_x0[0] * 180.0 / 3.14159265358979323846, trim_x0[3]);
        fmi.FreeInstance(c);
    }
    wise_design_destroy(d);
    make_flight(&cruise, "folder-cruise", 1, 0, 0, 0.01, 128, sixteenth, 1);
    check(fly(&cruise, &rc, NULL, NULL), "folder-cruise: 128 steps of 1/16 s through the FMU of the folder");
    compare(&cruise, &rc, work, wise);
    make_flight(&sea, "folder-sea", 0, 0, 1, 0.0125, 128, sixteenth, 1);
    check(fly(&sea, &rs, NULL, NULL), "folder-sea: at rest in a 0.6 m JONSWAP sea, full power from 0.5 s");
    compare(&sea, &rs, work, wise);
    /* the FMU's craft changed after it was written: its guid no longer holds */
    snprintf(dir, sizeof dir, "%s/tampered", work);
    snprintf(cmd, sizeof cmd, "rm -rf %s && cp -r %s/resources %s && printf '# changed\\n' >> %s/craft/craft.ini", dir,
             unzipped, dir, dir);
    if (system(cmd) == 0) {
        char uri[4500];
        int before = messages;
        snprintf(uri, sizeof uri, "file://%s", dir);
        check(!fmi.Instantiate("t", fmi2CoSimulation, guid, uri, &callbacks, 0, 0) && messages > before &&
                  strstr(last_message, "do not belong together"),
              "a craft in resources/ changed after writing is refused: %s", last_message);
    } else check(0, "copy the resources folder");
    /* another craft's FMU (the same binary) refuses this one's states */
    snprintf(dir, sizeof dir, "%s/other", work);
    mkdirs(dir);
    if (unzip(other, dir) < 3 || !root_attribute(dir, "guid", other_guid, sizeof other_guid)) {
        check(0, "%s unpacks and gives its guid", other);
        return;
    }
    snprintf(other_uri, sizeof other_uri, "file://%s/resources", dir);
    {
        fmi2Component o = fmi.Instantiate("other", fmi2CoSimulation, other_guid, other_uri, &callbacks, 0, 0);
        fmi2FMUstate st = NULL, st2 = NULL;
        fmi2Byte bytes[4096];
        size_t size = 0;
        double x0[4];
        c = instantiate("mine");
        check(o && strcmp(other_guid, guid) != 0, "%s's guid %s is not this FMU's %s", other, other_guid, guid);
        if (c && o && start(c, &cruise, x0) && fmi.GetFMUstate(c, &st) == fmi2OK &&
            fmi.SerializedFMUstateSize(c, st, &size) == fmi2OK && size <= sizeof bytes &&
            fmi.SerializeFMUstate(c, st, bytes, size) == fmi2OK) {
            int before = messages;
            check(fmi.SetFMUstate(o, st) == fmi2Error && fmi.DeSerializeFMUstate(o, bytes, size, &st2) == fmi2Error &&
                      !st2 && messages > before,
                  "another craft's FMU refuses this one's state, as it is and serialized: %s", last_message);
        } else check(0, "a state of the folder's FMU");
        fmi.FreeFMUstate(c, &st);
        fmi.FreeInstance(c);
        fmi.FreeInstance(o);
    }
}

int main(int argc, char **argv)
{
    static flight cruise, sea, uneven, rk45, windy;
    static result rc, rs, ru, r45, rw, rc2, rs2;
    static const double sixteenth[1] = {0.0625};
    static const double irregular[5] = {0.05, 0.013, 0.2, 0.0371, 0.1};
    char dir[4200], lib[4300], md[4300];
    void *so;
    int n, k;
    const char *const names[] = {WISE_FMI2_FUNCTION_NAMES};
    if (argc != 4 && argc != 6) {
        fprintf(stderr, "usage: fmu_import FILE.fmu WORKDIR WISE_PROGRAM [CRAFT_DIR OTHER.fmu]\n");
        return 2;
    }
    if (argc == 6) craft_dir = argv[4];
    snprintf(dir, sizeof dir, "%s/unzipped", argv[2]);
    mkdirs(dir);
    n = unzip(argv[1], dir);
    check(n >= 3, "%s unpacks (store only, every CRC right): %d files", argv[1], n);
    snprintf(md, sizeof md, "%s/modelDescription.xml", dir);
    if (!read_description(md)) {
        check(0, "modelDescription.xml gives a guid, a modelIdentifier and the variables");
        return 1;
    }
    snprintf(lib, sizeof lib, "%s/binaries/linux64/%s.so", dir, identifier);
    snprintf(resources_uri, sizeof resources_uri, "file://%s/resources", dir);
    if (!(so = dlopen(lib, RTLD_NOW | RTLD_LOCAL))) {
        check(0, "dlopen %s: %s", lib, dlerror());
        return 1;
    }
    for (k = 0; names[k]; k++)
        if (!dlsym(so, names[k])) break;
    check(!names[k], "the binary exports all %d fmi2 functions of co-simulation", k);
    LOAD(so, GetTypesPlatform); LOAD(so, GetVersion); LOAD(so, Instantiate); LOAD(so, FreeInstance);
    LOAD(so, SetupExperiment); LOAD(so, EnterInitializationMode); LOAD(so, ExitInitializationMode);
    LOAD(so, Terminate); LOAD(so, Reset); LOAD(so, GetReal); LOAD(so, GetInteger); LOAD(so, SetReal);
    LOAD(so, SetInteger); LOAD(so, GetFMUstate); LOAD(so, SetFMUstate); LOAD(so, FreeFMUstate);
    LOAD(so, SerializedFMUstateSize); LOAD(so, SerializeFMUstate); LOAD(so, DeSerializeFMUstate);
    LOAD(so, DoStep); LOAD(so, GetRealStatus); LOAD(so, GetBooleanStatus);
    check(strcmp(fmi.GetTypesPlatform(), "default") == 0 && strcmp(fmi.GetVersion(), "2.0") == 0,
          "fmi2GetTypesPlatform \"%s\", fmi2GetVersion \"%s\"", fmi.GetTypesPlatform(), fmi.GetVersion());
    if (craft_dir) {
        folder_mode(argv[2], argv[3], dir, argv[5]);
        dlclose(so);
        printf("fmu-check: %s: %d of %d checks passed\n", argv[1], checks - failures, checks);
        return failures ? 1 : 0;
    }

    check_starts(40.0); /* the WiSE-8's cruise */
    {
        flight probe;
        fmi2Component c = instantiate("probe");
        int ok;
        memset(&probe, 0, sizeof probe);
        probe.trim = 1;
        probe.dt = 0.01;
        probe.n = 1;
        probe.t[1] = 1.0;
        ok = c && start(c, &probe, trim_x0);
        check(ok, "the trim at 40 m/s and H = 1.7 m: elevator0 %.4f deg, power0 %.4f",
              trim_x0[0] * 180.0 / 3.14159265358979323846, trim_x0[3]);
        fmi.FreeInstance(c);
    }
    /* the cruise trimmed at 40 m/s and H = 1.7 m, the controls moved, 1/16 s steps, RK4 at 0.01 s */
    make_flight(&cruise, "cruise", 1, 0, 0, 0.01, 128, sixteenth, 1);
    check(fly(&cruise, &rc, NULL, NULL), "cruise: 128 steps of 1/16 s through the FMU");
    compare(&cruise, &rc, argv[2], argv[3]);
    /* at rest on the water in a JONSWAP sea, full power from 0.5 s: the take-off run */
    make_flight(&sea, "sea", 0, 0, 1, 0.0125, 128, sixteenth, 1);
    check(fly(&sea, &rs, NULL, NULL), "sea: at rest in a 0.6 m JONSWAP sea, full power from 0.5 s, 128 steps through the FMU");
    compare(&sea, &rs, argv[2], argv[3]);
    /* steps of five lengths, none a multiple of dt */
    make_flight(&uneven, "uneven", 1, 0, 0, 0.01, 60, irregular, 5);
    check(fly(&uneven, &ru, NULL, NULL), "uneven: 60 steps of 0.05, 0.013, 0.2, 0.0371 and 0.1 s");
    compare(&uneven, &ru, argv[2], argv[3]);
    /* RK45: the step size starts again at each communication point, so within its tolerance */
    make_flight(&rk45, "rk45", 1, 1, 0, 0.01, 128, sixteenth, 1);
    check(fly(&rk45, &r45, NULL, NULL), "rk45: the cruise on RK45 (rtol 1e-8, atol 1e-9)");
    {
        static recording g;
        double end[OUT_N], worst = 0.0;
        if (library_run(scenario(&rk45), &g, end)) {
            for (k = 0; k <= rk45.n && k < g.n; k++) {
                double o[OUT_N], d;
                from_record(&g.r[k], o);
                d = max_rel(o, r45.out[k], OUT_N);
                if (d > worst) worst = d;
            }
            check(worst < 1e-6, "rk45: within %.2g (relative, or absolute below 1) of wise run's records", worst);
        } else check(0, "rk45: the library flies the scenario");
    }
    /* two instances side by side, each step of one between two of the other */
    check(fly(&cruise, &rc2, &sea, &rs2) && memcmp(&rc2.out, &rc.out, sizeof rc.out) == 0 &&
              memcmp(&rs2.out, &rs.out, sizeof rs.out) == 0,
          "two instances stepped in turn fly exactly as each alone");
    /* the wind */
    make_flight(&windy, "windy", 1, 0, 0, 0.01, 80, sixteenth, 1);
    windy.wind_n = -5.0;
    check(fly(&windy, &rw, NULL, NULL), "windy: the cruise into 5 m/s of wind");
    wind(&windy, &rw);
    check(inexact == 0, "every control the flights aim at is initial + input exactly (%d missed)", inexact);
    fmu_state(&cruise, &rc);
    misuse();
    failing_step();
    dlclose(so);
    printf("fmu-check: %d of %d checks passed\n", checks - failures, checks);
    return failures ? 1 : 0;
}
