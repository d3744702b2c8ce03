/* Access to the compiled-in data. */
#include <math.h>
#include <string.h>
#include "data.h"

wise_status wisei_data_table(const char *name, wise_table **out)
{
    size_t i;
    for (i = 0; i < wisei_data_table_count; i++) {
        const wisei_table_data *d = &wisei_data_tables[i];
        if (strcmp(d->name, name) != 0) continue;
        if (d->ny == 1) return wise_table_create_1d(d->x, d->nx, d->v, (wise_edge)d->edge_x, out);
        return wise_table_create_2d(d->x, d->nx, d->y, d->ny, d->v, (wise_edge)d->edge_x,
                                    (wise_edge)d->edge_y, out);
    }
    *out = NULL;
    return WISE_E_ARGUMENT;
}

wise_status wisei_data_record(const char *file, const char *name, double *out)
{
    size_t i;
    for (i = 0; i < wisei_data_record_count; i++)
        if (strcmp(wisei_data_records[i].file, file) == 0 && strcmp(wisei_data_records[i].name, name) == 0) {
            *out = wisei_data_records[i].value;
            return WISE_OK;
        }
    return WISE_E_ARGUMENT;
}

double wisei_data_value(const char *file, const char *name)
{
    double v = NAN;
    wisei_data_record(file, name, &v);
    return v;
}
