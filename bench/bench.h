/* Benchmark helpers: a monotonic clock and a count of the bytes the library allocates (the
 * benchmarks link libwise.a with malloc, calloc and realloc wrapped). */
#ifndef WISE_BENCH_H
#define WISE_BENCH_H

#include <stddef.h>
#include <stdio.h>
#include <time.h>

void *__real_malloc(size_t n);
void *__real_calloc(size_t n, size_t m);
void *__real_realloc(void *p, size_t n);
void *__wrap_malloc(size_t n);
void *__wrap_calloc(size_t n, size_t m);
void *__wrap_realloc(void *p, size_t n);

static size_t bench_allocated; /* bytes requested by the library since the last reset */

void *__wrap_malloc(size_t n) { bench_allocated += n; return __real_malloc(n); }
void *__wrap_calloc(size_t n, size_t m) { bench_allocated += n * m; return __real_calloc(n, m); }
void *__wrap_realloc(void *p, size_t n) { bench_allocated += n; return __real_realloc(p, n); }

static double bench_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* Repeats body until at least min_seconds have passed; returns calls per second. */
#define BENCH_RATE(min_seconds, iters_per_round, body, out_rate)                                  \
    do {                                                                                          \
        double t0_ = bench_now(), t1_;                                                            \
        long n_ = 0;                                                                              \
        do {                                                                                      \
            long i_;                                                                              \
            for (i_ = 0; i_ < (iters_per_round); i_++) { body; }                                  \
            n_ += (iters_per_round);                                                              \
            t1_ = bench_now();                                                                    \
        } while (t1_ - t0_ < (min_seconds));                                                      \
        (out_rate) = n_ / (t1_ - t0_);                                                            \
    } while (0)

#endif
