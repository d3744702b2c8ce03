/* Error reports for the file readers. */
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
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

wise_status wisei_read_file(const char *path, size_t max, char **text, size_t *length, wise_error_info *err)
{
    FILE *f = fopen(path, "rb");
    char *buf;
    size_t n;
    *text = NULL;
    if (!f) return wisei_fail(err, WISE_E_IO, path, 0, "cannot open the file: %s", strerror(errno));
    buf = (char *)malloc(max + 2);
    if (!buf) {
        fclose(f);
        return WISE_E_NOMEM;
    }
    n = fread(buf, 1, max + 1, f); /* one byte more than allowed tells a file that is too large */
    if (ferror(f)) {
        free(buf);
        fclose(f);
        return wisei_fail(err, WISE_E_IO, path, 0, "cannot read the file");
    }
    fclose(f);
    if (n > max) {
        free(buf);
        return wisei_fail(err, WISE_E_LIMIT, path, 0, "the file is larger than %zu bytes", max);
    }
    buf[n] = '\0';
    *text = buf;
    *length = n;
    return WISE_OK;
}
