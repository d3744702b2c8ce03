/* A sine and cosine together for the wave sums, where they are most of the cost: one range
 * reduction for both, and the same IEEE operations on every platform (libm's sin and cos may
 * differ in the last bit between systems, and a sea must be reproducible from its seed). */
#ifndef WISE_ENV_TRIG_H
#define WISE_ENV_TRIG_H

#include <math.h>

/* The shared pieces: Cody and Waite's reduction x = n pi/2 + r with pi/2 in three parts (n
 * rounded by adding and taking away 1.5 * 2^52, exact in IEEE double arithmetic, which the build
 * keeps: no contraction, no fast-math; not by floor, which the baseline x86-64 has no
 * instruction for), and the minimax polynomials on |r| <= pi/4 of Sun's fdlibm kernels. */
#define WISEI_TRIG_SHIFTER 6755399441055744.0 /* 1.5 * 2^52 */

static inline double wisei_trig_quadrant(double x)
{
    return (x * 6.36619772367581382433e-01 + WISEI_TRIG_SHIFTER) - WISEI_TRIG_SHIFTER;
}

static inline double wisei_trig_reduce(double x, double n)
{
    return ((x - n * 1.57079632673412561417e+00) - n * 6.07710050630396597660e-11) - n * 2.02226624871116645580e-21;
}

static inline double wisei_trig_sin(double r, double z)
{
    return r + r * z * (-1.66666666666666324348e-01 +
                        z * (8.33333333332248946124e-03 +
                             z * (-1.98412698298579493134e-04 +
                                  z * (2.75573137070700676789e-06 +
                                       z * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10)))));
}

static inline double wisei_trig_cos(double z)
{
    return 1.0 - 0.5 * z + z * z * (4.16666666666666019037e-02 +
                                    z * (-1.38888888888741095749e-03 +
                                         z * (2.48015872894767294178e-05 +
                                              z * (-2.75573143513906633035e-07 +
                                                   z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11)))));
}

/* sin and cos of x for |x| < 1e6 rad, within 2 ulp; the quadrant selects without branches. */
static inline void wisei_sincos(double x, double *s, double *c)
{
    double n = wisei_trig_quadrant(x), r = wisei_trig_reduce(x, n), z = r * r;
    double sr = wisei_trig_sin(r, z), cr = wisei_trig_cos(z);
    long q = (long)n & 3;
    double ss = (q & 1) ? cr : sr, cc = (q & 1) ? sr : cr;
    *s = (q & 2) ? -ss : ss;
    *c = ((q + 1) & 2) ? -cc : cc;
}

/* wisei_sincos over WISEI_LANES arguments at once, for the wave sums: the same reduction and
 * polynomials, with the quadrant applied by arithmetic instead of selects, so that the compiler
 * can turn each loop into vector operations at -O2. With n = 4 m + q, q in -2..2 (exact: n is
 * an integer far below 2^52), sin x = A sin r + B cos r and cos x = A cos r - B sin r, where
 * A = cos(q pi/2) = 1 - |q| and B = sin(q pi/2) = q (2 - |q|) are 1, 0 or -1, exactly: each
 * result is then exactly +-sin r or +-cos r, the values wisei_sincos gives. */
#define WISEI_LANES 4
static inline void wisei_sincos_lanes(const double *x, double *s, double *c)
{
    double n[WISEI_LANES], r[WISEI_LANES], z[WISEI_LANES], sr[WISEI_LANES], cr[WISEI_LANES];
    int l;
    for (l = 0; l < WISEI_LANES; l++) n[l] = wisei_trig_quadrant(x[l]);
    for (l = 0; l < WISEI_LANES; l++) {
        r[l] = wisei_trig_reduce(x[l], n[l]);
        z[l] = r[l] * r[l];
    }
    for (l = 0; l < WISEI_LANES; l++) {
        sr[l] = wisei_trig_sin(r[l], z[l]);
        cr[l] = wisei_trig_cos(z[l]);
    }
    for (l = 0; l < WISEI_LANES; l++) {
        double m4 = (n[l] * 0.25 + WISEI_TRIG_SHIFTER) - WISEI_TRIG_SHIFTER, q = n[l] - 4.0 * m4;
        double A = 1.0 - fabs(q), B = q * (2.0 - fabs(q));
        s[l] = A * sr[l] + B * cr[l];
        c[l] = A * cr[l] - B * sr[l];
    }
}

#endif
