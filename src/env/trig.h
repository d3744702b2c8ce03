/* A sine and cosine together for the wave sums, where they are most of the cost: one range
 * reduction for both, and the same IEEE operations on every platform (libm's sin and cos may
 * differ in the last bit between systems, and a sea must be reproducible from its seed). */
#ifndef WISE_ENV_TRIG_H
#define WISE_ENV_TRIG_H

#include <math.h>

/* sin and cos of x for |x| < 1e6 rad, within 2 ulp: x = n pi/2 + r by Cody and Waite's
 * reduction with pi/2 in three parts, then the minimax polynomials on |r| <= pi/4 of Sun's
 * fdlibm kernels. n is rounded by adding and taking away 1.5 * 2^52 (exact in IEEE double
 * arithmetic, which the build keeps: no contraction, no fast-math), not by floor, which the
 * baseline x86-64 has no instruction for; the quadrant selects without branches. */
static inline void wisei_sincos(double x, double *s, double *c)
{
    static const double pio2_1 = 1.57079632673412561417e+00, pio2_2 = 6.07710050630396597660e-11,
                        pio2_3 = 2.02226624871116645580e-21, invpio2 = 6.36619772367581382433e-01;
    const double shifter = 6755399441055744.0; /* 1.5 * 2^52 */
    double t = x * invpio2 + shifter;
    double n = t - shifter;
    double r = ((x - n * pio2_1) - n * pio2_2) - n * pio2_3, z = r * r;
    double sr = r + r * z * (-1.66666666666666324348e-01 +
                             z * (8.33333333332248946124e-03 +
                                  z * (-1.98412698298579493134e-04 +
                                       z * (2.75573137070700676789e-06 +
                                            z * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10)))));
    double cr = 1.0 - 0.5 * z + z * z * (4.16666666666666019037e-02 +
                                         z * (-1.38888888888741095749e-03 +
                                              z * (2.48015872894767294178e-05 +
                                                   z * (-2.75573143513906633035e-07 +
                                                        z * (2.08757232129817482790e-09 +
                                                             z * -1.13596475577881948265e-11)))));
    {
        long q = (long)n & 3;
        double ss = (q & 1) ? cr : sr, cc = (q & 1) ? sr : cr;
        *s = (q & 2) ? -ss : ss;
        *c = ((q + 1) & 2) ? -cc : cc;
    }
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
    static const double pio2_1 = 1.57079632673412561417e+00, pio2_2 = 6.07710050630396597660e-11,
                        pio2_3 = 2.02226624871116645580e-21, invpio2 = 6.36619772367581382433e-01;
    const double shifter = 6755399441055744.0; /* 1.5 * 2^52 */
    double n[WISEI_LANES], r[WISEI_LANES], z[WISEI_LANES], sr[WISEI_LANES], cr[WISEI_LANES];
    int l;
    for (l = 0; l < WISEI_LANES; l++) n[l] = (x[l] * invpio2 + shifter) - shifter;
    for (l = 0; l < WISEI_LANES; l++) {
        r[l] = ((x[l] - n[l] * pio2_1) - n[l] * pio2_2) - n[l] * pio2_3;
        z[l] = r[l] * r[l];
    }
    for (l = 0; l < WISEI_LANES; l++) {
        sr[l] = r[l] + r[l] * z[l] * (-1.66666666666666324348e-01 +
                                      z[l] * (8.33333333332248946124e-03 +
                                              z[l] * (-1.98412698298579493134e-04 +
                                                      z[l] * (2.75573137070700676789e-06 +
                                                              z[l] * (-2.50507602534068634195e-08 +
                                                                      z[l] * 1.58969099521155010221e-10)))));
        cr[l] = 1.0 - 0.5 * z[l] + z[l] * z[l] * (4.16666666666666019037e-02 +
                                                  z[l] * (-1.38888888888741095749e-03 +
                                                          z[l] * (2.48015872894767294178e-05 +
                                                                  z[l] * (-2.75573143513906633035e-07 +
                                                                          z[l] * (2.08757232129817482790e-09 +
                                                                                  z[l] * -1.13596475577881948265e-11)))));
    }
    for (l = 0; l < WISEI_LANES; l++) {
        double m4 = (n[l] * 0.25 + shifter) - shifter, q = n[l] - 4.0 * m4, A = 1.0 - fabs(q), B = q * (2.0 - fabs(q));
        s[l] = A * sr[l] + B * cr[l];
        c[l] = A * cr[l] - B * sr[l];
    }
}

#endif
