/* The WiSE-8 data compiled in from data/wise8/ by tools/datagen (internal). All values are in SI
 * (the generator converts by each file's declared units). */
#ifndef WISE_MODELS_DATA_H
#define WISE_MODELS_DATA_H

#include <stddef.h>
#include "wise/table.h"
#include "wise/hydro.h"

typedef struct wisei_table_data {
    const char *name; /* file stem, or "stem:column" for a columns file */
    size_t nx, ny;    /* ny == 1: 1-D */
    int edge_x, edge_y;
    const double *x, *y, *v;
} wisei_table_data;

typedef struct wisei_record_data {
    const char *file; /* file stem */
    const char *name;
    double value;
} wisei_record_data;

extern const wisei_table_data wisei_data_tables[];
extern const size_t wisei_data_table_count;
extern const wisei_record_data wisei_data_records[];
extern const size_t wisei_data_record_count;

/* A compiled-in table by name, as a new wise_table. */
wise_status wisei_data_table(const char *name, wise_table **out);
/* A compiled-in record value (SI). */
wise_status wisei_data_record(const char *file, const char *name, double *out);

/* The same, NaN when missing: for the factory's names, which the build guarantees (the tests
 * read every one), so that a typo shows up as a NaN refused by the constructors. */
double wisei_data_value(const char *file, const char *name);

/* The floating CG height of the WiSE-8 at its design mass (wise8_hydro.c). */
wise_status wisei_wise8_float_height(double *out);

/* The WiSE-8's table hydrodynamics (hydro_tables.c). */
wise_status wisei_wise8_hydro_tables(const wise_hydro_def *def, wise_model *out);

#endif
