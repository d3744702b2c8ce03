/* Trim by Newton iterations with a line search on the equations of motion. */
#include <math.h>
#include <string.h>
#include "wise/trim.h"
#include "core/internal.h"
#include "core/rotation.h"
#include "core/vec.h"
#include "linalg.h"
#include "core/sized.h"

#define NMAX 8

wise_trim_request wise_trim_request_default(void)
{
    wise_trim_request r;
    memset(&r, 0, sizeof r);
    r.size = sizeof r;
    r.kind = WISE_TRIM_LEVEL;
    r.airspeed = NAN; /* the craft's cruise */
    r.height = NAN;
    r.tolerance = 1e-9;
    r.max_iterations = 60;
    r.alpha_min = -8.0 * WISEI_DEG; /* the WiSE-8's tables (Table D.1) span these */
    r.alpha_max = 16.0 * WISEI_DEG;
    return r;
}

wise_trim_result wise_trim_result_default(void)
{
    WISEI_RETURN_SIZED(wise_trim_result);
}

const char *wise_trim_limit_name(int limit)
{
    static const char *const names[] = {"none", "alpha", "elevator", "aileron", "rudder",
                                        "power", "bank", "sideslip", "pitch", "height"};
    return limit >= 0 && limit < (int)(sizeof names / sizeof names[0]) ? names[limit] : "unknown";
}

/* The wise_trim_limit of each unknown, by kind (the order of build_state's unknowns). */
static const int level_limit[3] = {WISE_TRIM_LIMIT_ALPHA, WISE_TRIM_LIMIT_ELEVATOR, WISE_TRIM_LIMIT_POWER};
static const int turn_limit[8] = {WISE_TRIM_LIMIT_ALPHA,    WISE_TRIM_LIMIT_SIDESLIP, WISE_TRIM_LIMIT_PITCH,
                                  WISE_TRIM_LIMIT_BANK,     WISE_TRIM_LIMIT_ELEVATOR, WISE_TRIM_LIMIT_AILERON,
                                  WISE_TRIM_LIMIT_RUDDER,   WISE_TRIM_LIMIT_POWER};
static const int rest_limit[2] = {WISE_TRIM_LIMIT_HEIGHT, WISE_TRIM_LIMIT_PITCH};

typedef struct problem {
    const wise_craft *craft;
    const wise_trim_request *req;
    double mass;
    int n;
    double lo[NMAX], hi[NMAX];
} problem;

/* Unknowns:  level: alpha, elevator, power
 *            turn:  alpha, beta, theta, phi or turn rate, elevator, aileron, rudder, power
 *            rest:  altitude, theta */
static void build_state(const problem *pb, const double *z, wise_state *s, double *turn, double *bank)
{
    const wise_trim_request *r = pb->req;
    wise_euler e = {0, 0, 0};
    wise_quat q;
    double V = r->airspeed, al, be = 0.0, w = 0.0;
    memset(s, 0, sizeof *s);
    s->y[Y_M] = pb->mass;
    if (r->kind == WISE_TRIM_REST) {
        s->y[Y_X + 2] = -z[0];
        e.theta = z[1];
    } else {
        s->y[Y_X + 2] = -(r->height + pb->craft->def.float_height);
        if (r->kind == WISE_TRIM_LEVEL) {
            al = z[0];
            e.theta = al;
            s->controls.elevator = z[1];
            s->controls.power = z[2];
        } else {
            al = z[0];
            be = z[1];
            e.theta = z[2];
            if (r->turn_rate != 0.0) { e.phi = z[3]; w = r->turn_rate; }
            else { e.phi = r->bank; w = z[3]; }
            s->controls.elevator = z[4];
            s->controls.aileron = z[5];
            s->controls.rudder = z[6];
            s->controls.power = z[7];
        }
        s->y[Y_U] = V * cos(al) * cos(be);
        s->y[Y_U + 1] = V * sin(be);
        s->y[Y_U + 2] = V * sin(al) * cos(be);
        /* a steady turn about the vertical: psi' = w, theta' = phi' = 0 (eq. 2-2 inverted) */
        s->y[Y_P] = -w * sin(e.theta);
        s->y[Y_P + 1] = w * sin(e.phi) * cos(e.theta);
        s->y[Y_P + 2] = w * cos(e.phi) * cos(e.theta);
    }
    wisei_quat_from_euler(&e, &q);
    s->y[Y_Q0] = q.q0; s->y[Y_Q0 + 1] = q.q1; s->y[Y_Q0 + 2] = q.q2; s->y[Y_Q0 + 3] = q.q3;
    if (turn) *turn = w;
    if (bank) *bank = e.phi;
}

static wise_status residual(const problem *pb, const double *z, double *r)
{
    wise_state s;
    wisei_eval_out ev;
    double yd[WISE_STATE_DIM];
    wise_status st;
    build_state(pb, z, &s, NULL, NULL);
    st = wisei_eval(pb->craft, 0.0, s.y, &s.controls, yd, &ev);
    if (st != WISE_OK) return st;
    if (pb->req->kind == WISE_TRIM_REST) {
        r[0] = yd[Y_U + 2];
        r[1] = yd[Y_P + 1] * pb->craft->def.chord;
    } else if (pb->req->kind == WISE_TRIM_LEVEL) {
        r[0] = yd[Y_U];
        r[1] = yd[Y_U + 2];
        r[2] = yd[Y_P + 1] * pb->craft->def.chord;
    } else {
        const wise_wrench *fa = &ev.forces.slot[WISE_SLOT_AERO], *fp = &ev.forces.slot[WISE_SLOT_PROP];
        int i;
        for (i = 0; i < 3; i++) r[i] = yd[Y_U + i];
        r[3] = yd[Y_P] * pb->craft->def.span;
        r[4] = yd[Y_P + 1] * pb->craft->def.chord;
        r[5] = yd[Y_P + 2] * pb->craft->def.span;
        r[6] = yd[Y_X + 2];                             /* no climb */
        r[7] = (fa->force.y + fp->force.y) / pb->mass;  /* the ball centred */
    }
    return WISE_OK;
}

static double norm(const double *r, int n)
{
    double s = 0.0;
    int i;
    for (i = 0; i < n; i++) s += r[i] * r[i];
    return sqrt(s);
}

static void clamp(const problem *pb, double *z)
{
    int i;
    for (i = 0; i < pb->n; i++) z[i] = fmin(pb->hi[i], fmax(pb->lo[i], z[i]));
}

static void setup(problem *pb, double *z)
{
    const wise_control_limits *l = &pb->craft->def.limits;
    const wise_trim_request *r = pb->req;
    int i;
    for (i = 0; i < NMAX; i++) { pb->lo[i] = -1e9; pb->hi[i] = 1e9; z[i] = 0.0; }
    if (r->kind == WISE_TRIM_REST) {
        pb->n = 2;
        z[0] = pb->craft->def.float_height;
        pb->lo[1] = -0.5; pb->hi[1] = 0.5;
        return;
    }
    if (r->kind == WISE_TRIM_LEVEL) {
        pb->n = 3;
        pb->lo[0] = r->alpha_min; pb->hi[0] = r->alpha_max;
        pb->lo[1] = l->elevator_min; pb->hi[1] = l->elevator_max;
        pb->lo[2] = 0.0; pb->hi[2] = 1.0;
        z[2] = 0.3;
        return;
    }
    pb->n = 8;
    pb->lo[0] = r->alpha_min; pb->hi[0] = r->alpha_max;
    pb->lo[1] = -0.5; pb->hi[1] = 0.5;
    pb->lo[2] = -0.5; pb->hi[2] = 0.5;
    if (r->turn_rate != 0.0) {
        pb->lo[3] = -1.4; pb->hi[3] = 1.4; /* bank within 80 deg */
        z[3] = atan(r->turn_rate * r->airspeed / pb->craft->def.g);
    } else {
        z[3] = pb->craft->def.g * tan(r->bank) / r->airspeed;
    }
    pb->lo[4] = l->elevator_min; pb->hi[4] = l->elevator_max;
    pb->lo[5] = l->aileron_min; pb->hi[5] = l->aileron_max;
    pb->lo[6] = l->rudder_min; pb->hi[6] = l->rudder_max;
    pb->lo[7] = 0.0; pb->hi[7] = 1.0;
    z[7] = 0.3;
}

static wise_status newton(const problem *pb, double *z, double *best, int *iters)
{
    double r[NMAX], J[NMAX * NMAX], dz[NMAX], zt[NMAX], rt[NMAX];
    int n = pb->n, it, i, j;
    wise_status st;
    if ((st = residual(pb, z, r)) != WISE_OK) return st;
    *best = norm(r, n);
    for (it = 0; it < pb->req->max_iterations && *best > pb->req->tolerance; it++) {
        double lam = 1.0, f0 = *best;
        for (j = 0; j < n; j++) {
            double h = 1e-7 * (1.0 + fabs(z[j])), rp[NMAX], rm[NMAX];
            /* at a limit the central pair moves inside it (power may not leave 0..1) */
            double zc = fmin(pb->hi[j] - h, fmax(pb->lo[j] + h, z[j]));
            memcpy(zt, z, sizeof zt);
            zt[j] = zc + h;
            if ((st = residual(pb, zt, rp)) != WISE_OK) return st;
            zt[j] = zc - h;
            if ((st = residual(pb, zt, rm)) != WISE_OK) return st;
            for (i = 0; i < n; i++) J[i * n + j] = (rp[i] - rm[i]) / (2.0 * h);
        }
        for (i = 0; i < n; i++) dz[i] = -r[i];
        if (!wisei_lu_solve(J, n, dz)) break;
        /* backtracking: halve the step until the residual falls (Armijo, 1e-4) */
        for (;;) {
            for (i = 0; i < n; i++) zt[i] = z[i] + lam * dz[i];
            clamp(pb, zt);
            st = residual(pb, zt, rt);
            if (st == WISE_OK && norm(rt, n) < (1.0 - 1e-4 * lam) * f0) break;
            lam *= 0.5;
            if (lam < 1e-6) break;
        }
        if (lam < 1e-6) break; /* no descent: stuck at a limit or a local minimum */
        memcpy(z, zt, n * sizeof(double));
        memcpy(r, rt, n * sizeof(double));
        *best = norm(r, n);
    }
    *iters = it;
    return WISE_OK;
}

/* A speed or height not given (NaN) is the craft's cruise; at rest neither applies. Only NaN
 * stands for "not given": an infinity stays an error for check(). */
static wise_status cruise(const wise_craft *c, wise_trim_request *q)
{
    int speed = isnan(q->airspeed), height = isnan(q->height);
    if (q->kind == WISE_TRIM_REST) {
        if (speed) q->airspeed = 0.0;
        if (height) q->height = 0.0;
        return WISE_OK;
    }
    if ((speed || height) && !(c->def.cruise_speed > 0.0)) return WISE_E_ARGUMENT;
    if (speed) q->airspeed = c->def.cruise_speed;
    if (height) q->height = c->def.cruise_height;
    return WISE_OK;
}

static wise_status check(const wise_craft *c, const wise_trim_request *q)
{
    if (!isfinite(q->airspeed) || !isfinite(q->height) || !isfinite(q->turn_rate) || !isfinite(q->bank) ||
        !isfinite(q->mass) || !isfinite(q->tolerance) || !isfinite(q->alpha_min) || !isfinite(q->alpha_max))
        return WISE_E_NONFINITE;
    (void)c;
    if (q->kind != WISE_TRIM_LEVEL && q->kind != WISE_TRIM_TURN && q->kind != WISE_TRIM_REST) return WISE_E_RANGE;
    if (q->kind != WISE_TRIM_REST && (!(q->airspeed > 0.0) || q->height < 0.0)) return WISE_E_RANGE;
    if (q->kind == WISE_TRIM_TURN && q->turn_rate == 0.0 && fabs(q->bank) >= 1.4) return WISE_E_RANGE;
    if (q->mass < 0.0 || !(q->tolerance > 0.0) || q->max_iterations < 1) return WISE_E_RANGE;
    if (!(q->alpha_min < q->alpha_max)) return WISE_E_RANGE;
    return WISE_OK;
}

wise_status wise_trim(const wise_craft *craft, const wise_trim_request *user, wise_trim_result *result,
                      wise_state *state)
{
    problem pb;
    double z[NMAX], best, turn, bank;
    int iters = 0, i;
    wise_state s;
    wisei_eval_out ev;
    wise_trim_request rq = wise_trim_request_default();
    const wise_trim_request *req = &rq;
    wise_trim_result out = wise_trim_result_default();
    const int *limit_of;
    wise_status st;
    if (!craft || !user || !result) return WISE_E_NULL;
    if (!WISEI_TAKE(wise_trim_request, &rq, user) || !WISEI_SIZE_OK(wise_trim_result, result->size))
        return WISE_E_SIZE;
    if ((st = cruise(craft, &rq)) != WISE_OK || (st = check(craft, req)) != WISE_OK) return st;
    pb.craft = craft;
    pb.req = req;
    pb.mass = req->mass > 0.0 ? req->mass : craft->def.mass;
    setup(&pb, z);
    clamp(&pb, z); /* the first guess inside the request's ranges (alpha 0 may lie outside) */
    if ((st = newton(&pb, z, &best, &iters)) != WISE_OK) return st;
    build_state(&pb, z, &s, &turn, &bank);
    if ((st = wisei_eval(craft, 0.0, s.y, &s.controls, NULL, &ev)) != WISE_OK) return st;
    out.alpha = ev.cond.alpha;
    out.beta = ev.cond.beta;
    out.theta = ev.cond.euler.theta;
    out.phi = ev.cond.euler.phi;
    out.turn_rate = turn;
    out.height = ev.cond.height;
    out.airspeed = req->kind == WISE_TRIM_REST ? 0.0 : req->airspeed;
    out.controls = s.controls;
    out.thrust = ev.forces.slot[WISE_SLOT_PROP].force.x;
    out.residual = best;
    out.iterations = iters;
    /* no trim is told in numbers that are not numbers */
    if (!wisei_all_finite(&out.alpha, 6) || !wisei_all_finite(&out.controls.elevator, 4) || !isfinite(out.thrust) ||
        !isfinite(out.residual))
        return WISE_E_RANGE;
    limit_of = req->kind == WISE_TRIM_LEVEL ? level_limit : req->kind == WISE_TRIM_TURN ? turn_limit : rest_limit;
    if (!(best <= req->tolerance * 10.0 || best <= 1e-6)) {
        /* the first unknown pinned at a limit names it; alpha first, for "too slow to fly" */
        for (i = 0; i < pb.n && !out.limit; i++) {
            if (z[i] <= pb.lo[i] + 1e-12) out.limit_side = -1;
            else if (z[i] >= pb.hi[i] - 1e-12) out.limit_side = 1;
            else continue;
            out.limit = limit_of[i];
        }
    }
    WISEI_PUT(wise_trim_result, result, &out);
    if (best <= req->tolerance * 10.0 || best <= 1e-6) {
        if (state) *state = s;
        return WISE_OK;
    }
    if (req->kind != WISE_TRIM_REST && out.limit == WISE_TRIM_LIMIT_ALPHA && out.limit_side > 0) return WISE_E_NOSOLUTION;
    return out.limit ? WISE_E_SATURATED : WISE_E_NOCONVERGE;
}
