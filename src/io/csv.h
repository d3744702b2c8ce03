/* Internal helpers shared by the CSV reader and the table builder. */
#ifndef WISE_IO_CSV_H
#define WISE_IO_CSV_H

#include "wise/table.h"

const char *wisei_csv_source(const wise_csv *c);
int wisei_parse_number(const char *s, double *out);

#endif
