/* Scenario text: the reader refuses or accepts, and what it accepts describes a flight. */
#include "fuzz.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    wise_scenario *sc = (wise_scenario *)&sc;
    wise_error_info err = wise_error_info_default();
    wise_status st = wise_scenario_parse((const char *)data, size, "fuzz.scn", &sc, &err);
    if (st != WISE_OK) {
        FUZZ_REQUIRE(sc == NULL);
        FUZZ_REQUIRE(memchr(err.message, '\0', sizeof err.message) != NULL);
        return 0;
    }
    {
        wise_scenario_info info = wise_scenario_info_default();
        wise_pilot_def pd = wise_pilot_def_default();
        wise_schedule *sched = NULL;
        FUZZ_REQUIRE(wise_scenario_get_info(sc, &info) == WISE_OK);
        FUZZ_REQUIRE(isfinite(info.t_end) && info.t_end > 0 && isfinite(info.dt) && info.dt > 0);
        FUZZ_REQUIRE(wise_scenario_pilot(sc, &pd) == WISE_OK);
        if (wise_scenario_schedule(sc, &sched) == WISE_OK) {
            wise_controls base = {0, 0, 0, 0}, u;
            FUZZ_REQUIRE(wise_schedule_eval(sched, 0.5 * info.t_end, &base, &u) == WISE_OK);
            FUZZ_REQUIRE(fuzz_finite(&u.elevator, 4));
            wise_schedule_destroy(sched);
        }
        FUZZ_REQUIRE(wise_scenario_name(sc) != NULL && wise_scenario_title(sc) != NULL);
    }
    wise_scenario_destroy(sc);
    return 0;
}
