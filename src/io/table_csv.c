/* Tables from CSV files of kind "grid" and "columns" (see table.h), converted to SI. */
#include <stdlib.h>
#include <string.h>
#include "wise/table.h"
#include "csv.h"
#include "errinfo.h"

typedef struct axis_spec {
    char name[64];
    char unit[32];
    double scale;
    wise_edge edge;
} axis_spec;

/* "NAME [UNIT]" -> name and unit; 0 when the brackets are missing. */
static int split_unit(const char *s, char *name, size_t nname, char *unit, size_t nunit, const char **rest)
{
    const char *open = strchr(s, '['), *close = open ? strchr(open, ']') : NULL;
    size_t n;
    if (!open || !close) return 0;
    n = (size_t)(open - s);
    while (n > 0 && (s[n - 1] == ' ' || s[n - 1] == '\t')) n--;
    if (n == 0 || n >= nname || (size_t)(close - open - 1) >= nunit || close == open + 1) return 0;
    memcpy(name, s, n);
    name[n] = '\0';
    memcpy(unit, open + 1, (size_t)(close - open - 1));
    unit[close - open - 1] = '\0';
    if (rest) {
        *rest = close + 1;
        while (**rest == ' ' || **rest == '\t') (*rest)++;
    }
    return 1;
}

static int parse_edge(const char *s, wise_edge *out)
{
    if (strcmp(s, "clamp") == 0) *out = WISE_EDGE_CLAMP;
    else if (strcmp(s, "extrapolate") == 0) *out = WISE_EDGE_EXTRAPOLATE;
    else return 0;
    return 1;
}

/* A "NAME [UNIT] EDGE" directive (need_edge) or "NAME [UNIT]". */
static wise_status directive_axis(const wise_csv *c, const char *key, int need_edge, axis_spec *a,
                                  wise_error_info *err)
{
    const char *d = wise_csv_directive(c, key), *rest = NULL;
    const char *src = wisei_csv_source(c);
    if (!d) return wisei_fail(err, WISE_E_PARSE, src, 0, "the directive '#! %s:' is missing", key);
    if (!split_unit(d, a->name, sizeof a->name, a->unit, sizeof a->unit, &rest))
        return wisei_fail(err, WISE_E_PARSE, src, 0, "'#! %s: %s' must read 'NAME [UNIT]%s'", key, d,
                          need_edge ? " clamp|extrapolate" : "");
    if (wise_unit_scale(a->unit, &a->scale) != WISE_OK)
        return wisei_fail(err, WISE_E_PARSE, src, 0, "'#! %s:' has the unknown unit '%s'", key, a->unit);
    a->edge = WISE_EDGE_CLAMP;
    if (need_edge && !parse_edge(rest, &a->edge))
        return wisei_fail(err, WISE_E_PARSE, src, 0, "'#! %s:' must end with clamp or extrapolate, not '%s'", key, rest);
    if (!need_edge && *rest)
        return wisei_fail(err, WISE_E_PARSE, src, 0, "'#! %s:' has trailing text '%s'", key, rest);
    return WISE_OK;
}

/* Axis values must rise strictly; says which line or column broke the order. */
static wise_status check_axis(const wise_csv *c, const double *a, size_t n, int rows, wise_error_info *err)
{
    size_t i;
    for (i = 1; i < n; i++)
        if (!(a[i] > a[i - 1])) {
            if (rows)
                return wisei_fail(err, WISE_E_TABLE, wisei_csv_source(c), wise_csv_line(c, i),
                                  "the row axis is not strictly increasing (%g after %g)", a[i], a[i - 1]);
            return wisei_fail(err, WISE_E_TABLE, wisei_csv_source(c), 0,
                              "the header's column axis is not strictly increasing (%g after %g, column %zu)",
                              a[i], a[i - 1], i + 2);
        }
    return WISE_OK;
}

static wise_status from_grid(const wise_csv *c, wise_table **out, wise_error_info *err)
{
    axis_spec rows, cols, val;
    size_t nx = wise_csv_rows(c), ny, i, j;
    double *x = NULL, *y = NULL, *v = NULL;
    wise_status st;
    const char *src = wisei_csv_source(c);
    if ((st = directive_axis(c, "rows", 1, &rows, err)) != WISE_OK) return st;
    if ((st = directive_axis(c, "columns", 1, &cols, err)) != WISE_OK) return st;
    if ((st = directive_axis(c, "value", 0, &val, err)) != WISE_OK) return st;
    if (wise_csv_columns(c) < 3 || nx < 2)
        return wisei_fail(err, WISE_E_TABLE, src, 0, "a grid needs at least 2 rows and 2 value columns");
    ny = wise_csv_columns(c) - 1;
    x = (double *)malloc(nx * sizeof *x);
    y = (double *)malloc(ny * sizeof *y);
    v = (double *)malloc(nx * ny * sizeof *v);
    if (!x || !y || !v) { st = WISE_E_NOMEM; goto done; }
    for (j = 0; j < ny; j++) {
        const char *h = wise_csv_header(c, j + 1);
        if (!wisei_parse_number(h, &y[j])) {
            st = wisei_fail(err, WISE_E_PARSE, src, 0,
                            "header cell %zu ('%s') must be a value of %s", j + 2, h, cols.name);
            goto done;
        }
        y[j] *= cols.scale;
    }
    for (i = 0; i < nx; i++) {
        if ((st = wise_csv_number(c, i, 0, &x[i], err)) != WISE_OK) goto done;
        x[i] *= rows.scale;
        for (j = 0; j < ny; j++) {
            if ((st = wise_csv_number(c, i, j + 1, &v[i * ny + j], err)) != WISE_OK) goto done;
            v[i * ny + j] *= val.scale;
        }
    }
    if ((st = check_axis(c, x, nx, 1, err)) != WISE_OK) goto done;
    if ((st = check_axis(c, y, ny, 0, err)) != WISE_OK) goto done;
    st = wise_table_create_2d(x, nx, y, ny, v, rows.edge, cols.edge, out);
done:
    free(x);
    free(y);
    free(v);
    return st;
}

static wise_status header_unit(const wise_csv *c, size_t col, double *scale, wise_error_info *err)
{
    char name[64], unit[32];
    const char *h = wise_csv_header(c, col), *src = wisei_csv_source(c);
    if (!split_unit(h, name, sizeof name, unit, sizeof unit, NULL))
        return wisei_fail(err, WISE_E_PARSE, src, 0, "header cell %zu ('%s') must read 'NAME [UNIT]'", col + 1, h);
    if (wise_unit_scale(unit, scale) != WISE_OK)
        return wisei_fail(err, WISE_E_PARSE, src, 0, "header cell %zu ('%s') has the unknown unit '%s'", col + 1, h, unit);
    return WISE_OK;
}

static wise_status from_columns(const wise_csv *c, size_t col, wise_table **out, wise_error_info *err)
{
    size_t n = wise_csv_rows(c), i;
    const char *edge_s = wise_csv_directive(c, "edge"), *src = wisei_csv_source(c);
    wise_edge edge;
    double sx, sv, *x = NULL, *v = NULL;
    wise_status st;
    if (!edge_s || !parse_edge(edge_s, &edge))
        return wisei_fail(err, WISE_E_PARSE, src, 0, "a columns file needs '#! edge: clamp|extrapolate'");
    if (col < 1 || col >= wise_csv_columns(c))
        return wisei_fail(err, WISE_E_PARSE, src, 0, "there is no value column %zu", col + 1);
    if (n < 2) return wisei_fail(err, WISE_E_TABLE, src, 0, "a table needs at least 2 rows");
    if ((st = header_unit(c, 0, &sx, err)) != WISE_OK) return st;
    if ((st = header_unit(c, col, &sv, err)) != WISE_OK) return st;
    x = (double *)malloc(n * sizeof *x);
    v = (double *)malloc(n * sizeof *v);
    if (!x || !v) { st = WISE_E_NOMEM; goto done; }
    for (i = 0; i < n; i++) {
        if ((st = wise_csv_number(c, i, 0, &x[i], err)) != WISE_OK) goto done;
        if ((st = wise_csv_number(c, i, col, &v[i], err)) != WISE_OK) goto done;
        x[i] *= sx;
        v[i] *= sv;
    }
    if ((st = check_axis(c, x, n, 1, err)) != WISE_OK) goto done;
    st = wise_table_create_1d(x, n, v, edge, out);
done:
    free(x);
    free(v);
    return st;
}

wise_status wise_table_from_csv(const wise_csv *c, size_t column, wise_table **out, wise_error_info *err)
{
    const char *kind;
    if (!out) return WISE_E_NULL;
    *out = NULL;
    if (!c) return WISE_E_NULL;
    kind = wise_csv_directive(c, "kind");
    if (kind && strcmp(kind, "grid") == 0) return from_grid(c, out, err);
    if (kind && strcmp(kind, "columns") == 0) return from_columns(c, column, out, err);
    return wisei_fail(err, WISE_E_PARSE, wisei_csv_source(c), 0,
                      "a table file needs '#! kind: grid' or '#! kind: columns'");
}

wise_status wise_table_load_csv(const char *path, size_t column, wise_table **out, wise_error_info *err)
{
    wise_csv *c = NULL;
    wise_status st;
    if (!out) return WISE_E_NULL;
    *out = NULL;
    st = wise_csv_load(path, &c, err);
    if (st != WISE_OK) return st;
    st = wise_table_from_csv(c, column, out, err);
    wise_csv_destroy(c);
    return st;
}
