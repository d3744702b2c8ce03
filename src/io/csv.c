/* The CSV reader: comments, "#!" directives, a header, rectangular rows (see table.h). */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "wise/table.h"
#include "errinfo.h"
#include "csv.h"
#include "clocale.h"

#define MAX_BYTES (4u << 20)
#define MAX_LINE 4096
#define MAX_COLS 256
#define MAX_ROWS 65536

struct wise_csv {
    char *source;
    char *buf;      /* the text, cut into cells in place */
    size_t ncols, nrows, cap_rows;
    char **header;  /* ncols */
    char **cells;   /* nrows * ncols */
    long *lines;    /* nrows */
    size_t ndir, cap_dir;
    char **dkey, **dval; /* both cap_dir long */
};


static char *dup_str(const char *s)
{
    size_t n = strlen(s) + 1;
    char *d = (char *)malloc(n);
    if (d) memcpy(d, s, n);
    return d;
}

void wise_csv_destroy(wise_csv *c)
{
    if (!c) return;
    free(c->source);
    free(c->buf);
    free(c->header);
    free(c->cells);
    free(c->lines);
    free(c->dkey);
    free(c->dval);
    free(c);
}

static wise_status add_directive(wise_csv *c, char *body, long line, wise_error_info *err)
{
    char *colon = strchr(body, ':');
    if (!colon) return wisei_fail(err, WISE_E_PARSE, c->source, line, "a '#!' directive needs 'key: value'");
    *colon = '\0';
    if (c->ndir == c->cap_dir) {
        size_t cap = c->cap_dir ? 2 * c->cap_dir : 8;
        char **k = (char **)realloc(c->dkey, cap * sizeof(char *)), **v;
        if (!k) return WISE_E_NOMEM;
        c->dkey = k;
        v = (char **)realloc(c->dval, cap * sizeof(char *));
        if (!v) return WISE_E_NOMEM;
        c->dval = v;
        c->cap_dir = cap;
    }
    c->dkey[c->ndir] = wisei_trim(body);
    c->dval[c->ndir] = wisei_trim(colon + 1);
    if (!*c->dkey[c->ndir]) return wisei_fail(err, WISE_E_PARSE, c->source, line, "a '#!' directive has an empty key");
    if (wise_csv_directive(c, c->dkey[c->ndir]))
        return wisei_fail(err, WISE_E_PARSE, c->source, line, "the directive '%s' appears twice", c->dkey[c->ndir]);
    c->ndir++;
    return WISE_OK;
}

/* Splits a line into cells at commas; returns the count (up to max + 1 to signal overflow). */
static size_t split(char *line, char **out, size_t max)
{
    size_t n = 0;
    char *p = line;
    for (;;) {
        char *comma = strchr(p, ',');
        if (comma) *comma = '\0';
        if (n < max) out[n] = wisei_trim(p);
        n++;
        if (!comma || n > max) break;
        p = comma + 1;
    }
    return n;
}

/* Makes room for one more data row in both the line and the cell arrays. */
static int reserve_row(wise_csv *c)
{
    size_t cap = c->cap_rows ? 2 * c->cap_rows : 16;
    long *lines;
    char **cells;
    if (c->nrows < c->cap_rows) return 1;
    lines = (long *)realloc(c->lines, cap * sizeof(long));
    if (!lines) return 0;
    c->lines = lines;
    cells = (char **)realloc(c->cells, cap * c->ncols * sizeof(char *));
    if (!cells) return 0;
    c->cells = cells;
    c->cap_rows = cap;
    return 1;
}

static wise_status add_row(wise_csv *c, char *text, long line, wise_error_info *err)
{
    char *tmp[MAX_COLS + 1];
    size_t n = split(text, tmp, MAX_COLS);
    if (n > MAX_COLS)
        return wisei_fail(err, WISE_E_LIMIT, c->source, line, "more than %d columns", MAX_COLS);
    if (!c->header) {
        c->ncols = n;
        c->header = (char **)malloc(n * sizeof(char *));
        if (!c->header) return WISE_E_NOMEM;
        memcpy(c->header, tmp, n * sizeof(char *));
        return WISE_OK;
    }
    if (n != c->ncols)
        return wisei_fail(err, WISE_E_PARSE, c->source, line,
                          "the row has %zu cells but the header has %zu: the table is not rectangular",
                          n, c->ncols);
    if (c->nrows >= MAX_ROWS)
        return wisei_fail(err, WISE_E_LIMIT, c->source, line, "more than %d rows", MAX_ROWS);
    if (!reserve_row(c)) return WISE_E_NOMEM;
    memcpy(c->cells + c->nrows * c->ncols, tmp, c->ncols * sizeof(char *));
    c->lines[c->nrows] = line;
    c->nrows++;
    return WISE_OK;
}

static wise_status parse_lines(wise_csv *c, size_t length, wise_error_info *err)
{
    char *p = c->buf, *end = c->buf + length;
    long line = 0;
    while (p < end) {
        char *nl = (char *)memchr(p, '\n', (size_t)(end - p));
        char *e = nl ? nl : end;
        char *s;
        wise_status st = WISE_OK;
        line++;
        if (e - p > MAX_LINE)
            return wisei_fail(err, WISE_E_LIMIT, c->source, line, "the line is longer than %d bytes", MAX_LINE);
        *e = '\0';
        s = wisei_trim(p);
        if (s[0] == '#' && s[1] == '!') st = add_directive(c, s + 2, line, err);
        else if (s[0] != '#' && s[0] != '\0') st = add_row(c, s, line, err);
        if (st != WISE_OK) return st;
        p = e + 1;
    }
    if (!c->header) return wisei_fail(err, WISE_E_PARSE, c->source, 0, "no header line");
    return WISE_OK;
}

wise_status wise_csv_parse(const char *text, size_t length, const char *source, wise_csv **out,
                           wise_error_info *err)
{
    wise_csv *c;
    wise_status st;
    const char *name = source ? source : "<text>";
    if (!out) return WISE_E_NULL;
    *out = NULL;
    if (!text) return WISE_E_NULL;
    if (length > MAX_BYTES)
        return wisei_fail(err, WISE_E_LIMIT, name, 0, "the text is larger than %u bytes", MAX_BYTES);
    if (memchr(text, '\0', length))
        return wisei_fail(err, WISE_E_PARSE, name, 0, "the text holds a NUL byte");
    c = (wise_csv *)calloc(1, sizeof *c);
    if (!c) return WISE_E_NOMEM;
    c->source = dup_str(name);
    c->buf = (char *)malloc(length + 1);
    if (!c->source || !c->buf) {
        wise_csv_destroy(c);
        return WISE_E_NOMEM;
    }
    memcpy(c->buf, text, length);
    c->buf[length] = '\0';
    st = parse_lines(c, length, err);
    if (st != WISE_OK) {
        wise_csv_destroy(c);
        return st;
    }
    *out = c;
    return WISE_OK;
}

wise_status wise_csv_load(const char *path, wise_csv **out, wise_error_info *err)
{
    char *text;
    size_t n;
    wise_status st;
    if (!out) return WISE_E_NULL;
    *out = NULL;
    if (!path) return WISE_E_NULL;
    if ((st = wisei_read_file(path, MAX_BYTES, &text, &n, err)) != WISE_OK) return st;
    st = wise_csv_parse(text, n, path, out, err);
    free(text);
    return st;
}

size_t wise_csv_rows(const wise_csv *c) { return c ? c->nrows : 0; }
size_t wise_csv_columns(const wise_csv *c) { return c ? c->ncols : 0; }

const char *wise_csv_header(const wise_csv *c, size_t col)
{
    return c && col < c->ncols ? c->header[col] : NULL;
}

const char *wise_csv_cell(const wise_csv *c, size_t row, size_t col)
{
    return c && row < c->nrows && col < c->ncols ? c->cells[row * c->ncols + col] : NULL;
}

long wise_csv_line(const wise_csv *c, size_t row) { return c && row < c->nrows ? c->lines[row] : 0; }

const char *wise_csv_directive(const wise_csv *c, const char *key)
{
    size_t i;
    if (!c || !key) return NULL;
    for (i = 0; i < c->ndir; i++)
        if (strcmp(c->dkey[i], key) == 0) return c->dval[i];
    return NULL;
}

const char *wisei_csv_source(const wise_csv *c) { return c->source; }

/* A whole cell as a finite number. */
int wisei_parse_number(const char *s, double *out)
{
    char *end;
    double v;
    wisei_c_numbers cn;
    if (!s || !*s) return 0;
    errno = 0;
    wisei_c_numbers_begin(&cn); /* "0.5" is a half whatever the host's locale */
    v = strtod(s, &end);
    wisei_c_numbers_end(&cn);
    while (*end == ' ' || *end == '\t') end++;
    if (*end != '\0' || !isfinite(v)) return 0;
    *out = v;
    return 1;
}

wise_status wise_csv_number(const wise_csv *c, size_t row, size_t col, double *out, wise_error_info *err)
{
    const char *s;
    if (!c || !out) return WISE_E_NULL;
    s = wise_csv_cell(c, row, col);
    if (!s) return WISE_E_RANGE;
    if (!wisei_parse_number(s, out))
        return wisei_fail(err, WISE_E_PARSE, c->source, c->lines[row],
                          "column %zu ('%s'): '%s' is not a finite number", col + 1, c->header[col], s);
    return WISE_OK;
}

wise_status wise_csv_record(const wise_csv *c, const char *name, double *out, wise_error_info *err)
{
    const char *kind;
    size_t r;
    if (!c || !name || !out) return WISE_E_NULL;
    kind = wise_csv_directive(c, "kind");
    if (!kind || strcmp(kind, "records") != 0 || c->ncols != 3 || strcmp(c->header[0], "name") != 0 ||
        strcmp(c->header[1], "value") != 0 || strcmp(c->header[2], "unit") != 0)
        return wisei_fail(err, WISE_E_PARSE, c->source, 0,
                          "not a records file ('#! kind: records' and the header 'name,value,unit')");
    for (r = 0; r < c->nrows; r++) {
        double v, scale;
        wise_status st;
        if (strcmp(c->cells[r * 3], name) != 0) continue;
        st = wise_csv_number(c, r, 1, &v, err);
        if (st != WISE_OK) return st;
        if (wise_unit_scale(c->cells[r * 3 + 2], &scale) != WISE_OK)
            return wisei_fail(err, WISE_E_PARSE, c->source, c->lines[r], "unknown unit '%s'", c->cells[r * 3 + 2]);
        *out = v * scale;
        return WISE_OK;
    }
    return wisei_fail(err, WISE_E_PARSE, c->source, 0, "no record named '%s'", name);
}
