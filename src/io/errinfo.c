/* Error reports for the file readers, and the file writers' shared rules. */
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "errinfo.h"
#include "core/sized.h"

wise_error_info wise_error_info_default(void)
{
    WISEI_RETURN_SIZED(wise_error_info);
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

char *wisei_trim(char *s)
{
    char *e;
    while (*s == ' ' || *s == '\t') s++;
    e = s + strlen(s);
    while (e > s && (e[-1] == ' ' || e[-1] == '\t' || e[-1] == '\r')) *--e = '\0';
    return s;
}

wise_status wisei_part_open(const char *path, int overwrite, char **tmp, FILE **f)
{
    FILE *probe;
    size_t n = strlen(path);
    *tmp = NULL;
    *f = NULL;
    if (!overwrite && (probe = fopen(path, "r")) != NULL) {
        fclose(probe);
        return WISE_E_EXISTS;
    }
    if (!(*tmp = (char *)malloc(n + 6))) return WISE_E_NOMEM;
    memcpy(*tmp, path, n);
    memcpy(*tmp + n, ".part", 6);
    /* C11's "x": fails if the file exists, so two writers never share a .part */
    if (!(*f = fopen(*tmp, "wx"))) {
        wise_status st = (probe = fopen(*tmp, "r")) != NULL ? WISE_E_EXISTS : WISE_E_IO;
        if (probe) fclose(probe);
        free(*tmp);
        *tmp = NULL;
        return st;
    }
    return WISE_OK;
}

int wisei_part_finish(FILE *f, const char *tmp, const char *path, int ok)
{
    if (fclose(f) != 0) ok = 0;
    if (ok && rename(tmp, path) == 0) return 1;
    remove(tmp);
    return 0;
}
