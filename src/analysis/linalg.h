/* Small dense linear algebra for trim and modes (internal): no external library. */
#ifndef WISE_ANALYSIS_LINALG_H
#define WISE_ANALYSIS_LINALG_H

#define WISEI_MAXN 32

/* Solves A x = b for an n x n row-major A (destroyed) by LU with partial pivoting; b becomes x.
 * Returns 0 when A is singular to working precision. */
int wisei_lu_solve(double *a, int n, double *b);

/* Eigenvalues of a general real n x n row-major matrix (destroyed), n <= WISEI_MAXN: reduction to
 * upper Hessenberg form by Householder reflections, then Francis double-shift QR. Returns 0 when
 * the QR iterations do not converge. */
int wisei_eigenvalues(double *a, int n, double *re, double *im);

#endif
