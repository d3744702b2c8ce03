/* Error reports for the file readers. */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include "errinfo.h"

wise_error_info wise_error_info_default(void)
{
    wise_error_info e;
    memset(&e, 0, sizeof e);
    e.size = sizeof e;
    return e;
}

wise_status wisei_fail(wise_error_info *err, wise_status st, const char *source, long line,
                       const char *fmt, ...)
{
    va_list ap;
    if (!err || err->size < sizeof(wise_error_info)) return st;
    snprintf(err->source, sizeof err->source, "%s", source ? source : "<text>");
    err->line = line;
    va_start(ap, fmt);
    vsnprintf(err->message, sizeof err->message, fmt, ap);
    va_end(ap);
    return st;
}
