/* CSV text and the tables made from it: every number read is finite, every table evaluates to
 * finite values or refuses. */
#include "fuzz.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    wise_csv *csv = NULL;
    wise_error_info err = wise_error_info_default();
    size_t r, c, nr, nc;
    if (wise_csv_parse((const char *)data, size, "fuzz.csv", &csv, &err) != WISE_OK) {
        FUZZ_REQUIRE(csv == NULL);
        return 0;
    }
    nr = wise_csv_rows(csv);
    nc = wise_csv_columns(csv);
    for (r = 0; r < nr && r < 64; r++)
        for (c = 0; c < nc && c < 64; c++) {
            double v = 12345.0;
            if (wise_csv_number(csv, r, c, &v, &err) == WISE_OK) FUZZ_REQUIRE(isfinite(v));
            else FUZZ_REQUIRE(v == 12345.0);
        }
    for (c = 0; c < nc && c < 8; c++) {
        wise_table *t = NULL;
        if (wise_table_from_csv(csv, c, &t, &err) == WISE_OK) {
            static const double probes[] = {-1e300, -1.0, 0.0, 0.5, 1.0, 10.0, 1e300};
            size_t i, j;
            for (i = 0; i < 7; i++)
                for (j = 0; j < 7; j++) {
                    double v = 12345.0;
                    if (wise_table_eval(t, probes[i], probes[j], &v) == WISE_OK) FUZZ_REQUIRE(isfinite(v));
                    else FUZZ_REQUIRE(v == 12345.0);
                }
            wise_table_destroy(t);
        }
    }
    {
        double v = 12345.0;
        if (wise_csv_record(csv, "m", &v, &err) == WISE_OK) FUZZ_REQUIRE(isfinite(v));
    }
    wise_csv_destroy(csv);
    return 0;
}
