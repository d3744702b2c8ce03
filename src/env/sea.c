/* The built-in seas: calm, one Airy wave, and irregular seas from the JONSWAP and
 * Pierson-Moskowitz spectra as sums of linear deep-water waves (see wise/env.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "wise/env.h"
#include "core/sized.h"
#include "gauss.h"
#include "random.h"
#include "trig.h"

#define PI 3.14159265358979323846
#define BAND_LO 0.6 /* the summed band, in peak frequencies */
#define BAND_HI 5.0
#define GRID 4096   /* the cumulative spectrum's grid over the band */

typedef struct wave {
    double a;        /* amplitude, m */
    double kx, ky;   /* wavenumber vector, rad/m */
    double omega;    /* rad/s */
    double phase;    /* rad */
    double akx, aky; /* a k: the slope's amplitudes */
    double aux, auy; /* a omega along k: the horizontal velocity's */
    double aw;       /* a omega */
    double aax, aay, aa; /* a omega^2 along k, and a omega^2: the acceleration's */
} wave;

/* The waves as arrays, field by field, padded with waves of no amplitude to whole blocks of
 * WISEI_LANES, for the sums' vectorised loops: the direct sum's, then the patches' wavenumber,
 * frequency and phase in the turns of their sine table (TABLE_N / 2 pi of the above). */
enum { F_KX, F_KY, F_OMEGA, F_PHASE, F_A, F_AKX, F_AKY, F_AUX, F_AUY, F_AW, F_AAX, F_AAY, F_AA,
       F_KXT, F_KYT, F_OMEGAT, F_PHASET, F_COUNT };

/* The patches' sines come from a table of e^{i 2 pi j / TABLE_N} (see table_sincos); their sums
 * take the waves CHUNK at a time. */
#define CHUNK 32
#define TABLE_N 16384
#define TABLE_SCALE 2607.5945876176133 /* TABLE_N / (2 pi) */
#define TABLE_STEP 3.834951969714103e-4 /* 2 pi / TABLE_N */
#define TABLE_STEP_HI 3.834951785393059e-4 /* its leading 23 bits: j TABLE_STEP_HI is exact */
#define TABLE_STEP_LO 1.8432104367110957e-11 /* 2 pi / TABLE_N - TABLE_STEP_HI */

typedef struct sea_ctx {
    int padded;     /* the number of waves rounded up to whole blocks of WISEI_LANES */
    int stride;     /* and to whole chunks of the patches' sums (CHUNK): each array's length */
    double *table;  /* TABLE_N pairs: cos, sin of 2 pi j / TABLE_N, after the arrays */
    double soa[];   /* F_COUNT arrays of stride values, then the table */
} sea_ctx;

wise_sea_def wise_sea_def_default(void)
{
    wise_sea_def d;
    memset(&d, 0, sizeof d);
    d.size = sizeof d;
    d.kind = WISE_SEA_CALM;
    d.height = 1.0;
    d.period = 5.0;
    d.gamma = 3.3;
    d.components = 128;
    d.seed = 1;
    return d;
}

wise_sea wise_sea_calm(void)
{
    wise_sea s;
    memset(&s, 0, sizeof s);
    s.size = sizeof s;
    s.name = "calm";
    return s;
}

static wise_status take_def(const wise_sea_def *user, wise_sea_def *d)
{
    double lambda;
    *d = wise_sea_def_default();
    if (!user) return WISE_E_NULL;
    if (!WISEI_TAKE(wise_sea_def, d, user)) return WISE_E_SIZE; /* any size since its first release */
    if (!isfinite(d->height) || !isfinite(d->period) || !isfinite(d->direction) || !isfinite(d->gamma) ||
        !isfinite(d->spreading) || !isfinite(d->phase))
        return WISE_E_NONFINITE;
    if (d->kind < WISE_SEA_CALM || d->kind > WISE_SEA_PM) return WISE_E_RANGE;
    if (d->kind == WISE_SEA_CALM) return WISE_OK;
    lambda = WISE_G0 * d->period * d->period / (2.0 * PI);
    if (d->height < 0.0 || d->period < 0.5 || d->period > 30.0 || d->height > lambda / 7.0) return WISE_E_RANGE;
    if (d->kind == WISE_SEA_JONSWAP && (d->gamma < 1.0 || d->gamma > 10.0)) return WISE_E_RANGE;
    if (d->spreading < 0.0 || d->spreading > 100.0) return WISE_E_RANGE;
    if (d->kind != WISE_SEA_AIRY && (d->components < 1 || d->components > 4096)) return WISE_E_RANGE;
    return WISE_OK;
}

/* JONSWAP's shape at omega with alpha = 1 (Hasselmann et al. 1973; sigma 0.07 below the peak,
 * 0.09 above): g^2 omega^-5 exp(-5/4 (wp/w)^4) gamma^r. */
static double shape(const wise_sea_def *d, double w)
{
    double wp = 2.0 * PI / d->period, gamma = d->kind == WISE_SEA_PM ? 1.0 : d->gamma, sig, r, x;
    if (!(w > 0.0)) return 0.0;
    x = wp / w;
    sig = w <= wp ? 0.07 : 0.09;
    r = exp(-(w - wp) * (w - wp) / (2.0 * sig * sig * wp * wp));
    return WISE_G0 * WISE_G0 / (w * w * w * w * w) * exp(-1.25 * x * x * x * x) * pow(gamma, r);
}

/* The shape's integral over (0, inf): Simpson from 0.3 wp (below which it is under 1e-50 of
 * the peak) to 20 wp, and the tail beyond, where gamma^r = 1 and the exponential is 1 to 8e-6,
 * in closed form g^2 w^-4 / 4. */
static double shape_m0(const wise_sea_def *d)
{
    double wp = 2.0 * PI / d->period, lo = 0.3 * wp, hi = 20.0 * wp, h, sum;
    int i, n = 20000;
    h = (hi - lo) / n;
    sum = shape(d, lo) + shape(d, hi);
    for (i = 1; i < n; i++) sum += (i % 2 ? 4.0 : 2.0) * shape(d, lo + i * h);
    return sum * h / 3.0 + WISE_G0 * WISE_G0 / (4.0 * hi * hi * hi * hi);
}

wise_status wise_sea_spectrum(const wise_sea_def *def, double omega, double *out)
{
    wise_sea_def d;
    wise_status st;
    if (!out) return WISE_E_NULL;
    if ((st = take_def(def, &d)) != WISE_OK) return st;
    if (!isfinite(omega)) return WISE_E_NONFINITE;
    if (omega < 0.0) return WISE_E_RANGE;
    if (d.kind == WISE_SEA_CALM || d.kind == WISE_SEA_AIRY || d.height == 0.0) {
        *out = 0.0;
        return WISE_OK;
    }
    *out = d.height * d.height / 16.0 * shape(&d, omega) / shape_m0(&d);
    return WISE_OK;
}

/* A direction offset from cos-2s spreading, by rejection on the seed's stream 2. */
static double spread(const wise_sea_def *d, int j)
{
    int attempt;
    if (d->spreading == 0.0) return 0.0;
    for (attempt = 0; attempt < 4096; attempt++) {
        uint64_t idx = (uint64_t)j * 4096u + (uint64_t)attempt;
        double mu = (2.0 * wisei_uniform(d->seed, 2, idx) - 1.0) * PI;
        if (wisei_uniform(d->seed, 3, idx) <= pow(cos(0.5 * mu), 2.0 * d->spreading)) return mu;
    }
    return 0.0;
}

static void set_wave(wave *w, double a, double omega, double dir, double phase)
{
    double k = omega * omega / WISE_G0;
    w->a = a;
    w->omega = omega;
    w->kx = k * cos(dir);
    w->ky = k * sin(dir);
    w->phase = phase;
    w->akx = a * w->kx;
    w->aky = a * w->ky;
    w->aw = a * omega;
    w->aux = w->aw * cos(dir);
    w->auy = w->aw * sin(dir);
    w->aa = w->aw * omega;
    w->aax = w->aa * cos(dir);
    w->aay = w->aa * sin(dir);
}

/* The irregular sum: equal-energy bands of the spectrum over [BAND_LO, BAND_HI] wp, each wave
 * scaled to carry m0 / n of the whole spectrum, so that the sum's Hs is the one asked for. The
 * band edges invert the cumulative energy, by trapezoids on GRID intervals, linearly. */
static wise_status irregular(const wise_sea_def *d, wave *w)
{
    double wp = 2.0 * PI / d->period, lo = BAND_LO * wp, h = (BAND_HI - BAND_LO) * wp / GRID;
    double a = sqrt(2.0 * d->height * d->height / 16.0 / d->components), edge_lo = lo, *cdf;
    int g, j, i = 0;
    if (!(cdf = (double *)malloc((GRID + 1) * sizeof *cdf))) return WISE_E_NOMEM;
    cdf[0] = 0.0;
    for (g = 1; g <= GRID; g++) cdf[g] = cdf[g - 1] + 0.5 * (shape(d, lo + (g - 1) * h) + shape(d, lo + g * h)) * h;
    for (j = 0; j < d->components; j++) {
        double target = cdf[GRID] * (double)(j + 1) / d->components, edge_hi, f;
        while (i < GRID - 1 && cdf[i + 1] < target) i++;
        f = cdf[i + 1] > cdf[i] ? (target - cdf[i]) / (cdf[i + 1] - cdf[i]) : 1.0;
        edge_hi = j + 1 == d->components ? lo + GRID * h : lo + (i + fmin(1.0, fmax(0.0, f))) * h;
        set_wave(&w[j], a, edge_lo + (edge_hi - edge_lo) * wisei_uniform(d->seed, 0, (uint64_t)j),
                 d->direction + spread(d, j), 2.0 * PI * wisei_uniform(d->seed, 1, (uint64_t)j));
        edge_lo = edge_hi;
    }
    free(cdf);
    return WISE_OK;
}

static void finish(double eta, double ex, double ey, double u, double v, double w, const double *acc,
                   wise_water *out)
{
    double n = sqrt(ex * ex + ey * ey + 1.0);
    out->acceleration.x = acc[0];
    out->acceleration.y = acc[1];
    out->acceleration.z = acc[2];
    out->elevation = eta;
    out->normal.x = -ex / n;
    out->normal.y = -ey / n;
    out->normal.z = -1.0 / n;
    out->velocity.x = u;
    out->velocity.y = v;
    out->velocity.z = -w;
}

/* eta = sum a cos(th), th = k.x - w t + phase, at n points: the slope and the surface velocity
 * of linear deep-water waves (the orbital velocity at z = 0: a w cos th along k, a w sin th up)
 * and its rate of change at the point (a w^2 sin th along k, -a w^2 cos th up). WISEI_LANES
 * waves at a time, each lane summing its own share, the lanes added in order at the end. */
static wise_status sea_many(void *ctx, double t, int n, const double *x, const double *y, wise_water *out)
{
    const sea_ctx *s = (const sea_ctx *)ctx;
    const int m = s->padded, st = s->stride;
    const double *f = s->soa;
    const double *kx = f + F_KX * st, *ky = f + F_KY * st, *om = f + F_OMEGA * st, *ph = f + F_PHASE * st,
                 *a = f + F_A * st, *akx = f + F_AKX * st, *aky = f + F_AKY * st, *aux = f + F_AUX * st,
                 *auy = f + F_AUY * st, *aw = f + F_AW * st, *aax = f + F_AAX * st, *aay = f + F_AAY * st,
                 *aa = f + F_AA * st;
    int p, i, l, k;
    for (p = 0; p < n; p++) {
        double acc[9][WISEI_LANES], sum[9];
        const double xp = x[p], yp = y[p];
        memset(acc, 0, sizeof acc);
        for (i = 0; i < m; i += WISEI_LANES) {
            double th[WISEI_LANES], sn[WISEI_LANES], cs[WISEI_LANES];
            for (l = 0; l < WISEI_LANES; l++) th[l] = (kx[i + l] * xp + ky[i + l] * yp) + (ph[i + l] - om[i + l] * t);
            wisei_sincos_lanes(th, sn, cs);
            for (l = 0; l < WISEI_LANES; l++) {
                acc[0][l] += a[i + l] * cs[l];
                acc[1][l] -= akx[i + l] * sn[l];
                acc[2][l] -= aky[i + l] * sn[l];
                acc[3][l] += aux[i + l] * cs[l];
                acc[4][l] += auy[i + l] * cs[l];
                acc[5][l] += aw[i + l] * sn[l];
                acc[6][l] += aax[i + l] * sn[l];
                acc[7][l] += aay[i + l] * sn[l];
                acc[8][l] += aa[i + l] * cs[l];
            }
        }
        for (k = 0; k < 9; k++) {
            sum[k] = acc[k][0];
            for (l = 1; l < WISEI_LANES; l++) sum[k] += acc[k][l];
        }
        finish(sum[0], sum[1], sum[2], sum[3], sum[4], sum[5], sum + 6, &out[p]);
    }
    return WISE_OK;
}

/* ---- the patches' moments ------------------------------------------------------------------
 * The phase of wave j at a patch's point (i, k) is th_j + s_i A_j + r_k B_j, with th_j its phase
 * at the patch's centre and A_j = k_j . (ax, ay), B_j = k_j . (bx, by). The rule's sums over the
 * points then factor (the rules are symmetric, so the sums along and across are real or
 * imaginary): sum w e^{i th} = e^{i th_j} F_j H_j, sum w s e^{i th} = e^{i th_j} i G_j H_j and
 * sum w r e^{i th} = e^{i th_j} F_j i K_j, with F = sum_i w_i cos(s_i A), G = sum_i w_i s_i
 * sin(s_i A), H and K the same across in B. A wave then needs the sine and cosine of one phase
 * and of the rule's positive offsets (1 + 2 + 1 for the hull's 4 by 2 points, 1 + 1 + 1
 * cosines for the wing's mean elevation) instead of one pair per point (8 and 4). */

#define ANGLES 5 /* a wave's phases at most: the centre's, two along, two across */
#define SUM_LANES 2 /* the sums' lanes (fewer than WISEI_LANES: the fifteen sums stay in registers) */

/* The Taylor terms of sin and cos of r = 2 pi f / TABLE_N in z = f^2 (|f| <= 1/2, |r| <= 1.92e-4):
 * left out, the next terms are below 1.2e-12 (sine, r^3/6) and 5.7e-17 (cosine, r^4/24), 800
 * times below the 1e-9 m that the patches' moments are held to over 128 waves of the
 * benchmarks' sea. The table is 16 times the 1,024 entries that would need the sine's r^3
 * term for the same accuracy: 256 KB, which the look-ups reach in the second-level cache, for
 * a shorter chain of operations from the argument to its sine (one multiplication and one
 * addition fewer in each of a wave's seven sines: 20 % of the sums' time, 5 % of their
 * instructions). */
#define TS1 TABLE_STEP
#define TC2 (-TABLE_STEP * TABLE_STEP / 2.0)

/* The cosine c and sine s of 2 pi u / TABLE_N (u in the table's turns, |u| < 2^50): u = m + f
 * with m the nearest integer (by adding and taking away 1.5 2^52, exact) and |f| <= 1/2, the
 * table's e^{i 2 pi m/N} (m modulo N from the low bits of the shifted sum) times
 * e^{i 2 pi f/N}. Within 1.3e-12 of the exact values (the sine's Taylor term left out); the
 * argument's own rounding (2^-53 of the phase) is the larger error once the phase exceeds about
 * 1e4 rad.
 * Macros, so that the loops they stand in vectorise at -O2 (the look-up by the compiler's
 * emulated gather). */
#define TABLE_ONE(table, u, c, s)                                                                      \
    do {                                                                                               \
        const double shifted_ = (u) + WISEI_TRIG_SHIFTER, f_ = (u) - (shifted_ - WISEI_TRIG_SHIFTER);   \
        const double sr_ = f_ * TS1, cr_ = 1.0 + (f_ * f_) * TC2;                                     \
        int64_t m_;                                                                                    \
        memcpy(&m_, &shifted_, sizeof m_);                                                             \
        m_ = 2 * (m_ & (TABLE_N - 1));                                                                 \
        (c) = (table)[m_] * cr_ - (table)[m_ + 1] * sr_;                                               \
        (s) = (table)[m_ + 1] * cr_ + (table)[m_] * sr_;                                               \
    } while (0)
#define TABLE_COS(table, u, c)                                                                         \
    do {                                                                                               \
        const double shifted_ = (u) + WISEI_TRIG_SHIFTER, f_ = (u) - (shifted_ - WISEI_TRIG_SHIFTER);   \
        const double sr_ = f_ * TS1, cr_ = 1.0 + (f_ * f_) * TC2;                                     \
        int64_t m_;                                                                                    \
        memcpy(&m_, &shifted_, sizeof m_);                                                             \
        m_ = 2 * (m_ & (TABLE_N - 1));                                                                 \
        (c) = (table)[m_] * cr_ - (table)[m_ + 1] * sr_;                                               \
    } while (0)

/* The cosines and (if s is not NULL) sines of a row of CHUNK arguments (TABLE_ONE's). */
static void table_sincos(const double *restrict table, const double *restrict u, double *restrict s,
                         double *restrict c)
{
    int i;
    if (!s) { /* the cosines alone: a loop of its own, so that each of the two vectorises without a branch */
        for (i = 0; i < CHUNK; i++) TABLE_COS(table, u[i], c[i]);
        return;
    }
    for (i = 0; i < CHUNK; i++) TABLE_ONE(table, u[i], c[i], s[i]);
}

/* One patch's rule along one axis, halved: its positive offsets (m), twice their weights and
 * twice their weights times the offsets, and the centre's weight (odd rules; 0 for even). */
typedef struct half_rule {
    int pairs;
    double offset[2], weight2[2], moment2[2], centre;
} half_rule;

static half_rule halve(int n, double size)
{
    half_rule h;
    int i;
    memset(&h, 0, sizeof h);
    h.pairs = n / 2;
    h.centre = n % 2 ? wisei_gauss_weight[n - 1][n / 2] : 0.0;
    for (i = 0; i < h.pairs; i++) {
        const double g = wisei_gauss_node[n - 1][n - 1 - i], w = wisei_gauss_weight[n - 1][n - 1 - i];
        h.offset[i] = size * g;
        h.weight2[i] = 2.0 * w;
        h.moment2[i] = 2.0 * w * size * g;
    }
    return h;
}

/* The lanes' sums added into the moments. */
static void lane_totals(double acc[15][SUM_LANES], wise_sea_moments *m)
{
    double sum[15];
    int k, l;
    for (k = 0; k < 15; k++) {
        sum[k] = acc[k][0];
        for (l = 1; l < SUM_LANES; l++) sum[k] += acc[k][l];
    }
    m->elevation = sum[0];
    m->elevation_along = sum[1];
    m->elevation_across = sum[2];
    m->velocity = (wise_vec3){sum[3], sum[4], sum[5]};
    m->velocity_along = (wise_vec3){sum[6], sum[7], sum[8]};
    m->velocity_across = (wise_vec3){sum[9], sum[10], sum[11]};
    m->acceleration = (wise_vec3){sum[12], sum[13], sum[14]};
}

/* The moments of one patch (wise_sea_patch_fn's contract), CHUNK waves at a time: their phases
 * at the centre and at the rule's offsets in the table's turns, their sines, the rule's factors
 * and the sums, each of SUM_LANES lanes summing its own share, the lanes added in order at the
 * end (as sea_many does). Waves past the last are of no amplitude. */
static void patch_moments(const sea_ctx *s, double t, const wise_sea_patch *p, wise_sea_moments *out)
{
    static const double zero[CHUNK]; /* the cosines and sines of a pair the rule does not have */
    const int st = s->stride, full = !p->elevation_only;
    const double *f = s->soa;
    const double *kx = f + F_KXT * st, *ky = f + F_KYT * st, *om = f + F_OMEGAT * st, *ph = f + F_PHASET * st,
                 *a = f + F_A * st, *aux = f + F_AUX * st, *auy = f + F_AUY * st, *aw = f + F_AW * st,
                 *aax = f + F_AAX * st, *aay = f + F_AAY * st, *aa = f + F_AA * st;
    const half_rule hs = halve(p->along, p->length), hr = halve(p->across, p->width);
    const double ax = p->ax, ay = p->ay, bx = p->bx, by = p->by, x = p->x, y = p->y;
    /* rows: 0 the centre's phase, 1 and 2 the pairs along, 3 and 4 the pairs across */
    double u[ANGLES][CHUNK], sn[ANGLES][CHUNK], cs[ANGLES][CHUNK], acc[15][SUM_LANES];
    const double *ca0 = hs.pairs > 0 ? cs[1] : zero, *ca1 = hs.pairs > 1 ? cs[2] : zero,
                 *sa0 = hs.pairs > 0 ? sn[1] : zero, *sa1 = hs.pairs > 1 ? sn[2] : zero,
                 *cb0 = hr.pairs > 0 ? cs[3] : zero, *cb1 = hr.pairs > 1 ? cs[4] : zero,
                 *sb0 = hr.pairs > 0 ? sn[3] : zero, *sb1 = hr.pairs > 1 ? sn[4] : zero;
    wise_sea_moments m = wise_sea_moments_default();
    int q, i, l, r;
    memset(acc, 0, sizeof acc);
    for (q = 0; q < st; q += CHUNK) {
        for (i = 0; i < CHUNK; i++) {
            const double A = kx[q + i] * ax + ky[q + i] * ay, B = kx[q + i] * bx + ky[q + i] * by;
            u[0][i] = (kx[q + i] * x + ky[q + i] * y) + (ph[q + i] - om[q + i] * t);
            u[1][i] = hs.offset[0] * A;
            u[2][i] = hs.offset[1] * A;
            u[3][i] = hr.offset[0] * B;
            u[4][i] = hr.offset[1] * B;
        }
        table_sincos(s->table, u[0], full ? sn[0] : NULL, cs[0]);
        for (r = 0; r < hs.pairs; r++) table_sincos(s->table, u[1 + r], full ? sn[1 + r] : NULL, cs[1 + r]);
        for (r = 0; r < hr.pairs; r++) table_sincos(s->table, u[3 + r], full ? sn[3 + r] : NULL, cs[3 + r]);
        if (!full) {
            for (i = 0; i < CHUNK; i += SUM_LANES)
                for (l = 0; l < SUM_LANES; l++) {
                    const int e = i + l;
                    const double F = (hs.centre + hs.weight2[0] * ca0[e]) + hs.weight2[1] * ca1[e],
                                 H = (hr.centre + hr.weight2[0] * cb0[e]) + hr.weight2[1] * cb1[e];
                    acc[0][l] += a[q + e] * (cs[0][e] * (F * H));
                }
            continue;
        }
        for (i = 0; i < CHUNK; i += SUM_LANES)
            for (l = 0; l < SUM_LANES; l++) {
                const int j = q + i + l, e = i + l;
                /* the rule's factors along (F, G) and across (H, K) */
                const double F = (hs.centre + hs.weight2[0] * ca0[e]) + hs.weight2[1] * ca1[e],
                             G = hs.moment2[0] * sa0[e] + hs.moment2[1] * sa1[e],
                             H = (hr.centre + hr.weight2[0] * cb0[e]) + hr.weight2[1] * cb1[e],
                             K = hr.moment2[0] * sb0[e] + hr.moment2[1] * sb1[e];
                const double FH = F * H, GH = G * H, FK = F * K, ct = cs[0][e], sT = sn[0][e];
                /* the real and imaginary parts of e^{i th} F H, e^{i th} i G H and e^{i th} F i K */
                const double rP = ct * FH, iP = sT * FH, rS = -(sT * GH), iS = ct * GH, rR = -(sT * FK), iR = ct * FK;
                acc[0][l] += a[j] * rP;
                acc[1][l] += a[j] * rS;
                acc[2][l] += a[j] * rR;
                acc[3][l] += aux[j] * rP;
                acc[4][l] += auy[j] * rP;
                acc[5][l] -= aw[j] * iP;
                acc[6][l] += aux[j] * rS;
                acc[7][l] += auy[j] * rS;
                acc[8][l] -= aw[j] * iS;
                acc[9][l] += aux[j] * rR;
                acc[10][l] += auy[j] * rR;
                acc[11][l] -= aw[j] * iR;
                acc[12][l] += aax[j] * iP;
                acc[13][l] += aay[j] * iP;
                acc[14][l] += aa[j] * rP;
            }
    }
    lane_totals(acc, &m);
    memcpy(out, &m, out->size < sizeof m ? out->size : sizeof m); /* the caller's size kept */
}

/* Whether two patches are the core's pair (a craft's, surface.c): the wing's 2 by 2 for its
 * elevation alone and the hull's 4 by 2 in full, on the same axes. */
static int craft_pair(const wise_sea_patch *p)
{
    return p[0].along == 2 && p[0].across == 2 && p[0].elevation_only && p[1].along == 4 && p[1].across == 2 &&
           !p[1].elevation_only && p[0].ax == p[1].ax && p[0].ay == p[1].ay && p[0].bx == p[1].bx &&
           p[0].by == p[1].by;
}

/* Whether a patch is the core's wing alone (2 by 2, its elevation alone). */
static int craft_wing(const wise_sea_patch *p)
{
    return p[0].along == 2 && p[0].across == 2 && p[0].elevation_only;
}

/* The core's pair of patches (n 2), or the wing's alone (n 1), in one pass over the waves: patch_moments's operations for each,
 * in the same order (the same values, to the sign of a zero), without the terms of the pairs
 * that these rules do not have, and with what the two share (the wavenumber along and across
 * the axes, the phase's time term) formed once. Each wave's phases and their seven table sines
 * (the hull's centre, two along and one across with their sines; the wing's centre, one along
 * and one across, cosines alone) in rows: the phases from one loop, each row's sines from a
 * loop of its own (table_sincos: short loops that the compiler vectorises without spilling
 * registers, 16 % faster than the phases and sines in one loop for 7 % more instructions), the
 * sums from a last. */
static void craft_moments(const sea_ctx *s, double t, int n, const wise_sea_patch *p, wise_sea_moments *out)
{
    const wise_sea_patch *hp = &p[n - 1]; /* the hull's patch; the wing's when it is alone */
    const int st = s->stride;
    const double *f = s->soa, *table = s->table;
    const double *kx = f + F_KXT * st, *ky = f + F_KYT * st, *om = f + F_OMEGAT * st, *ph = f + F_PHASET * st,
                 *a = f + F_A * st, *aux = f + F_AUX * st, *auy = f + F_AUY * st, *aw = f + F_AW * st,
                 *aax = f + F_AAX * st, *aay = f + F_AAY * st, *aa = f + F_AA * st;
    const half_rule ws = halve(2, p[0].length), wr = halve(2, p[0].width), hs = halve(4, hp->length),
                    hr = halve(2, hp->width);
    const double ax = p[0].ax, ay = p[0].ay, bx = p[0].bx, by = p[0].by, xw = p[0].x, yw = p[0].y, xh = hp->x,
                 yh = hp->y;
    const double ow = ws.offset[0], rw = wr.offset[0], oh0 = hs.offset[0], oh1 = hs.offset[1], rh = hr.offset[0];
    /* the seven phases (U), the hull's cosines and sines at its centre (c0, s0), along (ca0, sa0,
     * ca1, sa1) and across (cb, sb); the wing's cosines at its centre, along and across */
    double c0[CHUNK], s0[CHUNK], ca0[CHUNK], sa0[CHUNK], ca1[CHUNK], sa1[CHUNK], cb[CHUNK], sb[CHUNK], wc[CHUNK],
        wa[CHUNK], wb[CHUNK], U[7][CHUNK], acc[15][SUM_LANES], accw[SUM_LANES];
    wise_sea_moments mw = wise_sea_moments_default(), m = wise_sea_moments_default();
    int q, i, l;
    memset(acc, 0, sizeof acc);
    memset(accw, 0, sizeof accw);
    for (q = 0; q < st; q += CHUNK) {
        for (i = 0; i < CHUNK; i++) {
            const double A = kx[q + i] * ax + ky[q + i] * ay, B = kx[q + i] * bx + ky[q + i] * by,
                         time = ph[q + i] - om[q + i] * t;
            U[0][i] = (kx[q + i] * xh + ky[q + i] * yh) + time; /* the hull's centre */
            U[1][i] = oh0 * A;
            U[2][i] = oh1 * A;
            U[3][i] = rh * B;
            U[4][i] = (kx[q + i] * xw + ky[q + i] * yw) + time; /* the wing's */
            U[5][i] = ow * A;
            U[6][i] = rw * B;
        }
        table_sincos(table, U[4], NULL, wc);
        table_sincos(table, U[5], NULL, wa);
        table_sincos(table, U[6], NULL, wb);
        if (n == 1) { /* the wing's alone (a run's height events) */
            for (i = 0; i < CHUNK; i += SUM_LANES)
                for (l = 0; l < SUM_LANES; l++) {
                    const int e = i + l;
                    const double Fw = ws.weight2[0] * wa[e], Hw = wr.weight2[0] * wb[e];
                    accw[l] += a[q + e] * (wc[e] * (Fw * Hw));
                }
            continue;
        }
        table_sincos(table, U[0], s0, c0);
        table_sincos(table, U[1], sa0, ca0);
        table_sincos(table, U[2], sa1, ca1);
        table_sincos(table, U[3], sb, cb);
        for (i = 0; i < CHUNK; i += SUM_LANES)
            for (l = 0; l < SUM_LANES; l++) {
                const int j = q + i + l, e = i + l;
                const double F = hs.weight2[0] * ca0[e] + hs.weight2[1] * ca1[e],
                             G = hs.moment2[0] * sa0[e] + hs.moment2[1] * sa1[e], H = hr.weight2[0] * cb[e],
                             K = hr.moment2[0] * sb[e], Fw = ws.weight2[0] * wa[e], Hw = wr.weight2[0] * wb[e];
                const double FH = F * H, GH = G * H, FK = F * K, ct = c0[e], sT = s0[e];
                const double rP = ct * FH, iP = sT * FH, rS = -(sT * GH), iS = ct * GH, rR = -(sT * FK), iR = ct * FK;
                /* patch_moments' fifteen terms, written out again: one static inline function for
                 * both made this loop about 30 % slower (bench_sea, gcc 12 -O2) */
                accw[l] += a[j] * (wc[e] * (Fw * Hw));
                acc[0][l] += a[j] * rP;
                acc[1][l] += a[j] * rS;
                acc[2][l] += a[j] * rR;
                acc[3][l] += aux[j] * rP;
                acc[4][l] += auy[j] * rP;
                acc[5][l] -= aw[j] * iP;
                acc[6][l] += aux[j] * rS;
                acc[7][l] += auy[j] * rS;
                acc[8][l] -= aw[j] * iS;
                acc[9][l] += aux[j] * rR;
                acc[10][l] += auy[j] * rR;
                acc[11][l] -= aw[j] * iR;
                acc[12][l] += aax[j] * iP;
                acc[13][l] += aay[j] * iP;
                acc[14][l] += aa[j] * rP;
            }
    }
    mw.elevation = accw[0];
    for (l = 1; l < SUM_LANES; l++) mw.elevation += accw[l];
    lane_totals(acc, &m);
    memcpy(&out[0], &mw, out[0].size < sizeof mw ? out[0].size : sizeof mw); /* the callers' sizes kept */
    if (n > 1) memcpy(&out[1], &m, out[1].size < sizeof m ? out[1].size : sizeof m);
}

static wise_status sea_patch(void *ctx, double t, int n, const wise_sea_patch *patches, wise_sea_moments *out)
{
    int i;
    if ((n == 2 && craft_pair(patches)) || (n == 1 && craft_wing(patches))) {
        craft_moments((const sea_ctx *)ctx, t, n, patches, out);
        return WISE_OK;
    }
    for (i = 0; i < n; i++) patch_moments((const sea_ctx *)ctx, t, &patches[i], &out[i]);
    return WISE_OK;
}

/* The context of n built waves: their arrays and the patches' sine table (NULL when out of
 * memory). */
static sea_ctx *pack(const wave *w, int n)
{
    const int padded = (n + WISEI_LANES - 1) / WISEI_LANES * WISEI_LANES, stride = (n + CHUNK - 1) / CHUNK * CHUNK;
    const size_t arrays = (size_t)F_COUNT * (size_t)stride;
    sea_ctx *s = (sea_ctx *)calloc(1, sizeof *s + (arrays + 2 * TABLE_N) * sizeof s->soa[0]);
    int i, k;
    if (!s) return NULL;
    s->padded = padded;
    s->stride = stride;
    s->table = s->soa + arrays;
    for (i = 0; i < n; i++) {
        const double v[F_COUNT] = {w[i].kx, w[i].ky, w[i].omega, w[i].phase, w[i].a, w[i].akx, w[i].aky,
                                   w[i].aux, w[i].auy, w[i].aw, w[i].aax, w[i].aay, w[i].aa,
                                   w[i].kx * TABLE_SCALE, w[i].ky * TABLE_SCALE, w[i].omega * TABLE_SCALE,
                                   w[i].phase * TABLE_SCALE};
        for (k = 0; k < F_COUNT; k++) s->soa[(size_t)k * (size_t)stride + (size_t)i] = v[k];
    }
    for (i = 0; i < TABLE_N; i++)
        wisei_sincos(i * TABLE_STEP_HI + i * TABLE_STEP_LO, &s->table[2 * i + 1], &s->table[2 * i]);
    return s;
}

static wise_status sea_eval(void *ctx, double t, double x, double y, wise_water *out)
{
    return sea_many(ctx, t, 1, &x, &y, out);
}

static void sea_release(void *ctx) { free(ctx); }

wise_status wise_sea_create(const wise_sea_def *def, wise_sea *out)
{
    wise_sea_def d;
    wise_status st;
    sea_ctx *s;
    wave *w;
    double crest = 0.0;
    int n, i;
    if (!def || !out) return WISE_E_NULL;
    if ((st = take_def(def, &d)) != WISE_OK) return st;
    if (d.kind == WISE_SEA_CALM || d.height == 0.0) {
        *out = wise_sea_calm();
        return WISE_OK;
    }
    n = d.kind == WISE_SEA_AIRY ? 1 : d.components;
    if (!(w = (wave *)malloc((size_t)n * sizeof *w))) return WISE_E_NOMEM;
    if (d.kind == WISE_SEA_AIRY) set_wave(&w[0], 0.5 * d.height, 2.0 * PI / d.period, d.direction, d.phase);
    else if ((st = irregular(&d, w)) != WISE_OK) {
        free(w);
        return st;
    }
    s = pack(w, n);
    for (i = 0; i < n; i++) crest += w[i].a;
    free(w);
    if (!s) return WISE_E_NOMEM;
    memset(out, 0, sizeof *out);
    out->size = sizeof *out;
    out->name = d.kind == WISE_SEA_AIRY ? "airy" : d.kind == WISE_SEA_PM ? "pierson-moskowitz" : "jonswap";
    out->ctx = s;
    out->eval = sea_eval;
    out->eval_many = sea_many;
    out->release = sea_release;
    out->crest = crest;
    out->eval_patch = sea_patch;
    return WISE_OK;
}

wise_status wise_sea_eval(const wise_sea *sea, double time, double x, double y, wise_water *out)
{
    wise_water w;
    wise_status st;
    double nn;
    if (!sea || !out) return WISE_E_NULL;
    if (!WISEI_SIZE_OK(wise_sea, sea->size)) return WISE_E_SIZE;
    if (!isfinite(time) || !isfinite(x) || !isfinite(y)) return WISE_E_NONFINITE;
    if (!sea->eval) {
        memset(out, 0, sizeof *out);
        out->normal.z = -1.0;
        return WISE_OK;
    }
    if ((st = sea->eval(sea->ctx, time, x, y, &w)) != WISE_OK) return st;
    nn = w.normal.x * w.normal.x + w.normal.y * w.normal.y + w.normal.z * w.normal.z;
    if (!isfinite(w.elevation) || !isfinite(nn) || !isfinite(w.velocity.x) || !isfinite(w.velocity.y) ||
        !isfinite(w.velocity.z) || fabs(nn - 1.0) > 1e-9 || !(w.normal.z < 0.0))
        return WISE_E_MODEL;
    *out = w;
    return WISE_OK;
}

wise_sea_patch wise_sea_patch_default(void)
{
    wise_sea_patch p;
    memset(&p, 0, sizeof p);
    p.size = sizeof p;
    p.along = p.across = 2;
    return p;
}

wise_sea_moments wise_sea_moments_default(void)
{
    wise_sea_moments m;
    memset(&m, 0, sizeof m);
    m.size = sizeof m;
    return m;
}

static int moments_finite(const wise_sea_moments *m)
{
    const double v[15] = {m->elevation, m->elevation_along, m->elevation_across, m->velocity.x, m->velocity.y,
                          m->velocity.z, m->velocity_along.x, m->velocity_along.y, m->velocity_along.z,
                          m->velocity_across.x, m->velocity_across.y, m->velocity_across.z,
                          m->acceleration.x, m->acceleration.y, m->acceleration.z};
    int i, ok = 1;
    for (i = 0; i < 15; i++) ok &= isfinite(v[i]) != 0;
    return ok;
}

/* The moments from the table's eval at the rule's points, one by one: what eval_patch promises
 * to equal. */
static wise_status patch_by_points(const wise_sea *sea, double t, const wise_sea_patch *p, wise_sea_moments *m)
{
    int i, k;
    for (i = 0; i < p->along; i++)
        for (k = 0; k < p->across; k++) {
            const double s = p->length * wisei_gauss_node[p->along - 1][i], r = p->width * wisei_gauss_node[p->across - 1][k];
            const double w = wisei_gauss_weight[p->along - 1][i] * wisei_gauss_weight[p->across - 1][k];
            wise_water q;
            wise_status st = wise_sea_eval(sea, t, p->x + s * p->ax + r * p->bx, p->y + s * p->ay + r * p->by, &q);
            if (st != WISE_OK) return st;
            m->elevation += w * q.elevation;
            m->elevation_along += w * s * q.elevation;
            m->elevation_across += w * r * q.elevation;
            m->velocity.x += w * q.velocity.x;
            m->velocity.y += w * q.velocity.y;
            m->velocity.z += w * q.velocity.z;
            m->velocity_along.x += w * s * q.velocity.x;
            m->velocity_along.y += w * s * q.velocity.y;
            m->velocity_along.z += w * s * q.velocity.z;
            m->velocity_across.x += w * r * q.velocity.x;
            m->velocity_across.y += w * r * q.velocity.y;
            m->velocity_across.z += w * r * q.velocity.z;
            m->acceleration.x += w * q.acceleration.x;
            m->acceleration.y += w * q.acceleration.y;
            m->acceleration.z += w * q.acceleration.z;
        }
    return WISE_OK;
}

wise_status wise_sea_eval_patch(const wise_sea *sea, double time, const wise_sea_patch *patch, wise_sea_moments *out)
{
    wise_sea table = wise_sea_calm(); /* a table from before eval_patch has none */
    wise_sea_patch p = wise_sea_patch_default();
    wise_sea_moments m = wise_sea_moments_default();
    wise_status st;
    if (!sea || !patch || !out) return WISE_E_NULL;
    /* any size since their first release (core/sized.h's rules) */
    if (!WISEI_TAKE(wise_sea, &table, sea) || !WISEI_TAKE(wise_sea_patch, &p, patch) ||
        !WISEI_SIZE_OK(wise_sea_moments, out->size))
        return WISE_E_SIZE;
    if (!isfinite(time) || !isfinite(p.x) || !isfinite(p.y) || !isfinite(p.ax) || !isfinite(p.ay) ||
        !isfinite(p.bx) || !isfinite(p.by) || !isfinite(p.length) || !isfinite(p.width))
        return WISE_E_NONFINITE;
    if (p.along < 1 || p.along > 4 || p.across < 1 || p.across > 4 || !(p.length > 0.0) || !(p.width > 0.0))
        return WISE_E_RANGE;
    if (table.eval_patch) {
        if ((st = table.eval_patch(table.ctx, time, 1, &p, &m)) != WISE_OK) return st;
        m.size = sizeof m;
    } else if (table.eval && (st = patch_by_points(sea, time, &p, &m)) != WISE_OK) {
        return st;
    }
    if (!moments_finite(&m)) return WISE_E_MODEL;
    WISEI_PUT(wise_sea_moments, out, &m);
    return WISE_OK;
}

void wise_sea_release(wise_sea *sea)
{
    if (!sea) return;
    if (sea->release) sea->release(sea->ctx);
    memset(sea, 0, sizeof *sea);
}
