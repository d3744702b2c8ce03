/* Schedule internals for the run loop. */
#ifndef WISE_RUN_SCHEDULE_H
#define WISE_RUN_SCHEDULE_H

#include "wise/run.h"

/* The first breakpoint strictly after t (INFINITY if none). */
double wisei_schedule_next_break(const wise_schedule *s, double t);

#endif
