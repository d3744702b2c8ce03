/* Shared by the fuzz targets: the property every target checks (a call returns OK only with
 * finite outputs, and a failed call leaves its outputs and the state untouched), as a trap that
 * libFuzzer and the corpus replay both catch. */
#ifndef WISE_FUZZ_H
#define WISE_FUZZ_H

#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <wise/wise.h>

#define FUZZ_REQUIRE(cond)                                                                        \
    do {                                                                                          \
        if (!(cond)) {                                                                            \
            fprintf(stderr, "fuzz property broken at %s:%d: %s\n", __FILE__, __LINE__, #cond);  \
            abort();                                                                              \
        }                                                                                         \
    } while (0)

static inline int fuzz_finite(const double *v, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++)
        if (!isfinite(v[i])) return 0;
    return 1;
}

/* Reads the next value from the input, zero past its end. */
typedef struct fuzz_bytes {
    const uint8_t *d;
    size_t n, at;
} fuzz_bytes;

static inline double fuzz_double(fuzz_bytes *b)
{
    double v = 0.0;
    if (b->at + sizeof v <= b->n) memcpy(&v, b->d + b->at, sizeof v);
    b->at += sizeof v;
    return v;
}

static inline unsigned fuzz_byte(fuzz_bytes *b)
{
    return b->at < b->n ? b->d[b->at++] : 0u;
}

/* A value of every scale: from a byte's choice of special values, or a raw double. */
static inline double fuzz_value(fuzz_bytes *b)
{
    static const double special[] = {0.0, -0.0, 1.0, -1.0, 0.5, 40.0, 1.7, 3200.0, 1e-300, 5e-324, 1e100, -1e100,
                                     1e300, 1.7976931348623157e308, INFINITY, -INFINITY, NAN, 0.01, 0.3, 3.2};
    unsigned k = fuzz_byte(b);
    if (k < 2 * sizeof special / sizeof special[0]) return special[k % (sizeof special / sizeof special[0])];
    return fuzz_double(b);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#endif
