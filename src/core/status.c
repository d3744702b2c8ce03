/* Status messages and the run-time version. */
#include "wise/base.h"

const char *wise_status_str(wise_status status)
{
    switch (status) {
#define WISE_STATUS_MSG_(name, value, msg) case value: return msg;
        WISE_STATUS_LIST(WISE_STATUS_MSG_)
#undef WISE_STATUS_MSG_
    default: return "unknown status";
    }
}

const char *wise_status_name(wise_status status)
{
    switch (status) {
#define WISE_STATUS_NAME_(name, value, msg) case value: return #name;
        WISE_STATUS_LIST(WISE_STATUS_NAME_)
#undef WISE_STATUS_NAME_
    default: return "unknown";
    }
}

int wise_version(void) { return WISE_VERSION_NUMBER; }

const char *wise_version_string(void) { return WISE_VERSION_STRING; }
