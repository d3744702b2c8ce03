/* Hull internals: the mesh and the planing surfaces the stepped-hull builder records. */
#ifndef WISE_MODELS_HULL_H
#define WISE_MODELS_HULL_H

#include "wise/hull.h"

/* A planing surface: its keel as a polyline in body axes from the trailing edge (the step, or
 * the transom) forward, its chine beam and deadrise. */
typedef struct wisei_planing_surface {
    int present;
    int nkeel;
    wise_vec3 keel[4];
    double beam;     /* m */
    double deadrise; /* rad */
    /* fixed by wisei_planing_surface_finish, so that an evaluation does not recompute them */
    wise_vec3 tangent;   /* unit keel direction of the first segment */
    double seg[4];       /* keel segment lengths, seg[i] from keel[i - 1] to keel[i] */
    double tan_deadrise, cos_deadrise;
} wisei_planing_surface;

/* Fills a planing surface's fixed derived values from its keel and deadrise. */
void wisei_planing_surface_finish(wisei_planing_surface *p);

/* What the clip needs of a triangle that does not depend on the water plane, fixed when the
 * hull is made: its corners, surface, corners' body x and area (rotation keeps it). */
typedef struct wisei_hull_tri {
    int v[3];
    int surf;
    double bx[3]; /* m */
    double area;  /* m^2 */
} wisei_hull_tri;

struct wise_hull {
    size_t nvert, ntri;
    double *v;             /* 3 * nvert, body axes */
    int *tri;              /* 3 * ntri */
    unsigned char *surf;   /* ntri */
    wisei_hull_tri *tris;  /* ntri: the clip's per-triangle data */
    double *vsoa;          /* 3 * nvert: the vertices' x, then their y, then z (the clip's) */
    double radius;         /* m: the largest distance of a vertex from the CG */
    double volume;
    wise_vec3 centroid;
    wise_vec3 box_centre, box_half; /* body-axis bounding box: a quick dry test */
    wisei_planing_surface planing[2]; /* forebody, afterbody */
};

/* Nonzero when the hull's bounding box, with the CG at pos (NED) and attitude C (C_bh), lies
 * wholly above the water: the common case in flight, decided in a dozen multiplications. */
int wisei_hull_dry(const wise_hull *h, wise_vec3 pos, const wise_mat3 *C);

/* What the hull model needs of an immersion (wise_immersion without the per-surface centroids
 * and lengths), the same arithmetic: volume m^3, buoyancy centre m (body axes), waterplane
 * moments about the CG's vertical (m^2, m^3, m^4), the wetted area of the surfaces but
 * WISE_SURFACE_NONE (m^2) and the wetted extent along body x (m). */
typedef struct wisei_hull_wet {
    double volume;
    wise_vec3 cb;
    double wp_a, wp_x, wp_y, wp_xx, wp_yy, wp_xy;
    double wet_area;
    double x_min, x_max;
} wisei_hull_wet;

/* The immersion's figures the hull model uses, as wise_hull_immersion computes them (equal to its
 * output's fields bit for bit), without building a wise_immersion: the model's per-evaluation
 * path. Errors as wise_hull_immersion's; out is written only on WISE_OK. */
wise_status wisei_hull_wet_sums(const wise_hull *h, wise_vec3 pos, const wise_mat3 *C, wisei_hull_wet *out);

/* Creates the hull struct from a validated-to-be mesh (copies the arrays). */
wise_status wisei_hull_from_mesh(const double *v, size_t nv, const int *t, const int *s, size_t nt,
                                 wise_hull **out);

/* A copy of a hull, its planing surfaces too (no checks: src is a hull already). */
wise_status wisei_hull_clone(const wise_hull *src, wise_hull **out);

/* The tip floats of a stepped hull definition alone (WISE_E_ARGUMENT if it has none). */
wise_status wisei_hull_create_floats(const wise_stepped_hull_def *d, wise_hull **out);

#endif
