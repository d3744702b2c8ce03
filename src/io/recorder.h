/* Recorder internals shared with the run loop. */
#ifndef WISE_IO_RECORDER_H
#define WISE_IO_RECORDER_H

#include "wise/run.h"
#include "core/internal.h"

/* Fills a record (all fields after size) from one evaluation. */
void wisei_record_fill(const wise_craft *craft, const wisei_eval_out *ev, wise_record *r);

#endif
