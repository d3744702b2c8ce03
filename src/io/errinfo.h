/* Filling a wise_error_info (internal). */
#ifndef WISE_IO_ERRINFO_H
#define WISE_IO_ERRINFO_H

#include "wise/base.h"

/* Writes source, line and a printf-style message into err (if not NULL and its size is
 * known); returns st so that callers can `return wisei_fail(...)`. */
wise_status wisei_fail(wise_error_info *err, wise_status st, const char *source, long line,
                       const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 5, 6)))
#endif
    ;

#endif
