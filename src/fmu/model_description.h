/* The FMU's modelDescription.xml (FMI 2.0, 2.2 and 4.3), written from the variable table. */
#ifndef WISE_FMU_MODEL_DESCRIPTION_H
#define WISE_FMU_MODEL_DESCRIPTION_H

#include <stddef.h>
#include <stdint.h>

/* The XML as a new NUL-terminated string (the caller frees it), or NULL when out of memory.
 * model_name and description are the craft's; identifier is the modelIdentifier (the binary's
 * name: letters, digits and underscores); craft is the craft's fingerprint (the guid's part);
 * speed and height its cruise, the trim's start values (fmu_start_value). */
char *fmu_model_description(const char *model_name, const char *identifier, const char *description,
                            uint64_t craft, double speed, double height);

#endif
