/* Filling a wise_error_info, and reading a bounded file (internal). */
#ifndef WISE_IO_ERRINFO_H
#define WISE_IO_ERRINFO_H

#include "wise/base.h"

#if defined(__GNUC__)
#define WISEI_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#define WISEI_PRINTF(a, b)
#endif

/* Writes source, line and a printf-style message into err (if not NULL and its size is
 * known); returns st so that callers can `return wisei_fail(...)`. */
wise_status wisei_fail(wise_error_info *err, wise_status st, const char *source, long line,
                       const char *fmt, ...) WISEI_PRINTF(5, 6);

/* Reads a whole file of at most max bytes into a new NUL-terminated buffer (*text, *length).
 * Errors: WISE_E_IO (cannot open or read: err says why), WISE_E_LIMIT (larger than max),
 * WISE_E_NOMEM. */
wise_status wisei_read_file(const char *path, size_t max, char **text, size_t *length, wise_error_info *err);

#endif
