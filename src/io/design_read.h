/* The craft file reader's state, shared by its sections' files (internal). */
#ifndef WISE_IO_DESIGN_READ_H
#define WISE_IO_DESIGN_READ_H

#include "design_int.h"
#include "ini.h"

/* The keys every craft file gives. */
enum { K_NAME, K_MASS, K_XCG, K_INERTIA, K_AREA, K_CHORD, K_SPAN, K_ELEVATOR, K_AILERON, K_RUDDER, K_AERO, K_COUNT, K_COCKPIT = 40, K_CRUISE_SPEED = 41, K_CRUISE_HEIGHT = 42 };

typedef struct design_reader {
    wise_design *d;
    const char *source;
    wise_error_info *err;
    wisei_design_open_fn open;
    void *open_ctx;
    unsigned long long given, sections;
    long inertia_line;
    long rate_unit_line[2]; /* the first rate derivative given in 1/(rad/s) [0], or marked '1' [1] */
    int rate_unit_key[2];   /* which (its index in [derivatives]) */
    int engine_open, engine_given;
    long engine_line;
    /* [hull] and [part] state (design_hull.c) */
    long hull_line, mesh_line;
    unsigned stepped_given;
    int part_open;
    wisei_part_shape shape;
    unsigned part_given;
    long part_line;
    wise_hull *part_meshes[8];
    int nmeshes;
} design_reader;

void wisei_design_mark(design_reader *r, int key);
wise_status wisei_design_table(design_reader *r, const wisei_ini_line *l, wise_table **out);
wise_status wisei_design_engine_missing(design_reader *r);
/* A file of the folder that line l names; a failure is said on l's line. */
wise_status wisei_design_open_file(design_reader *r, const wisei_ini_line *l, const char *name, const char **data,
                                   size_t *len);
/* design_hull.c: [hull], [hydro], [hydrostatics], [part NAME] */
wise_status wisei_design_hull_key(design_reader *r, const wisei_ini_line *l);
wise_status wisei_design_new_part(design_reader *r, const wisei_ini_line *l);
wise_status wisei_design_hull_check(design_reader *r);

#endif
