/* The hull hydrodynamics model: the mesh's immersion at every evaluation, full 3-D, or from a
 * table of it over depth, pitch and roll where one is given (hulltable.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "core/sized.h"
#include "hydro.h"
#include "hull.h"
#include "hulltable.h"
#include "wavemaking.h"
#include "core/internal.h"
#include "core/vec.h"

typedef struct hull_ctx {
    const wise_hull *hull;
    int own;
    wise_hydro_def def;
    const wisei_hulltable *table; /* NULL: the exact clip always */
    wisei_hulltable *own_table;   /* the table, when the model owns it */
    wisei_wavetable *waves;       /* the wave-making integral, when def.wave_making */
} hull_ctx;

/* Wetted keel length from the trailing edge forward, and lambda = lk/b - tan(beta)/(2 pi
 * tan(tau)) (eq. B-7 with Savitsky's eq. 3 for the keel-chine difference). */
static void planing_state(const wisei_planing_surface *p, const wise_condition *c, wisei_planing_state *s)
{
    double lk = 0.0, prev, st;
    int i;
    s->present = p->present;
    s->lambda = 0.0;
    if (!p->present) return;
    s->te = p->keel[0];
    s->tangent = p->tangent;
    s->beam = p->beam;
    s->deadrise = p->deadrise;
    s->cos_deadrise = p->cos_deadrise;
    s->sin_trim = st = wisei_planing_sin_trim(s, &c->dcm); /* sin tau */
    prev = m3_tmul(&c->dcm, p->keel[0]).z + c->pos_ned.z;
    if (!(prev > 0.0)) return; /* the trailing edge is dry */
    for (i = 1; i < p->nkeel; i++) {
        double d = m3_tmul(&c->dcm, p->keel[i]).z + c->pos_ned.z;
        if (d > 0.0) {
            lk += p->seg[i];
            prev = d;
            continue;
        }
        lk += p->seg[i] * prev / (prev - d);
        break;
    }
    if (p->deadrise == 0.0) s->lambda = lk / p->beam;
    else if (st > 0.0) /* tau > 0; tan(tau) from sin(tau), tau being below 90 deg */
        s->lambda = fmax(0.0, lk / p->beam - p->tan_deadrise * sqrt(1.0 - st * st) / (2.0 * WISEI_PI * st));
}

static void finish_geometry(const wise_hull *h, const wise_condition *c, wisei_hydro_geom *g);

wise_status wisei_hull_geometry(const wise_hull *h, const wise_condition *c, wisei_hydro_geom *g)
{
    wisei_hull_wet w;
    wise_status st = wisei_hull_wet_sums(h, c->pos_ned, &c->dcm, &w); /* wise_hull_immersion's figures */
    if (st != WISE_OK) return st;
    g->volume = w.volume;
    g->cb = w.cb;
    g->wp_a = w.wp_a;
    g->wp_x = w.wp_x;
    g->wp_y = w.wp_y;
    g->wp_xx = w.wp_xx;
    g->wp_yy = w.wp_yy;
    g->wp_xy = w.wp_xy;
    g->wet_area = w.wet_area;
    g->x_min = w.x_min;
    g->x_max = w.x_max;
    g->wet_length = w.x_max - w.x_min;
    finish_geometry(h, c, g);
    return WISE_OK;
}

/* What the clip (or the table) leaves out: the hull's vertical extent and its planing surfaces. */
static void finish_geometry(const wise_hull *h, const wise_condition *c, wisei_hydro_geom *g)
{
    int k;
    /* The hull's vertical extent in this attitude: its box seen along the local vertical (the
     * third column of C_bh is "down" in body axes). */
    g->depth_max = 2.0 * (fabs(c->dcm.m[0][2]) * h->box_half.x + fabs(c->dcm.m[1][2]) * h->box_half.y +
                          fabs(c->dcm.m[2][2]) * h->box_half.z);
    for (k = 0; k < 2; k++) {
        if (g->volume > 0.0) planing_state(&h->planing[k], c, &g->planing[k]);
        else memset(&g->planing[k], 0, sizeof g->planing[k]); /* dry: no forces at all, lambda 0 */
    }
}

static wise_status hull_eval(void *ctx, const wise_condition *cond, wise_wrench *out, double *am)
{
    const hull_ctx *h = (const hull_ctx *)ctx;
    wisei_hydro_geom g;
    wise_condition buf;
    const wise_condition *c;
    wise_status st = wisei_on_water(cond, &buf, &c); /* waves: the calm model on the local plane */
    if (st != WISE_OK) return st;
    /* & rather than ||: every test is cheap, and without branches between them they run together */
    if (!(wisei_all_finite(&c->pos_ned.x, 3) & wisei_all_finite(&c->vel_body.x, 3) &
          wisei_all_finite(&c->rates_body.x, 3) & wisei_all_finite(&c->dcm.m[0][0], 9) & (isfinite(c->mass) != 0) &
          (isfinite(c->g) != 0)))
        return WISE_E_NONFINITE;
    if (am) memset(am, 0, 36 * sizeof *am);
    if (wisei_hull_dry(h->hull, c->pos_ned, &c->dcm)) { /* in flight: nothing to immerse */
        memset(out, 0, sizeof *out);
        return WISE_OK;
    }
    if (h->table && wisei_hulltable_geometry(h->table, h->hull, c->pos_ned.z, &c->dcm, &g)) {
        finish_geometry(h->hull, c, &g);
    } else if ((st = wisei_hull_geometry(h->hull, c, &g)) != WISE_OK) {
        return st;
    }
    wisei_hydro_forces(&h->def, c, &g, out);
    wisei_hydro_wave_making(h->waves, &h->def, c, &g, out);
    if (am) wisei_hydro_added_mass(&h->def, c, &g, am, out);
    return WISE_OK;
}

static wise_status hull_wrench(void *ctx, const wise_condition *cond, wise_wrench *out)
{
    return hull_eval(ctx, cond, out, NULL);
}

static void hull_release(void *ctx)
{
    hull_ctx *h = (hull_ctx *)ctx;
    if (!h) return;
    if (h->own) wise_hull_destroy((wise_hull *)h->hull);
    wisei_hulltable_destroy(h->own_table);
    wisei_wavetable_destroy(h->waves);
    free(h);
}

wise_status wise_model_hydro_hull(const wise_hull *hull, int take_hull, const wise_hydro_def *def,
                                  wise_model *out)
{
    return wisei_model_hydro_hull_table(hull, take_hull, def, NULL, 0, out);
}

wise_status wisei_model_hydro_hull_table(const wise_hull *hull, int take_hull, const wise_hydro_def *def,
                                         wisei_hulltable *table, int take_table, wise_model *out)
{
    wise_hydro_def d = wise_hydro_def_default();
    hull_ctx *h;
    wise_status st = WISE_OK;
    if (!hull || !out) st = WISE_E_NULL;
    else if (def) st = wisei_hydro_def_take(def, &d);
    if (st == WISE_OK && table) { /* the table's touch candidates must be this hull's vertices */
        int i;
        for (i = 0; i < table->touch.n; i++)
            if (table->touch.vertex[i] < 0 || (size_t)table->touch.vertex[i] >= hull->nvert) st = WISE_E_ARGUMENT;
    }
    if (st == WISE_OK && !(h = (hull_ctx *)malloc(sizeof *h))) st = WISE_E_NOMEM;
    if (st != WISE_OK) {
        if (take_hull) wise_hull_destroy((wise_hull *)hull);
        if (take_table) wisei_hulltable_destroy(table);
        return st;
    }
    h->hull = hull;
    h->own_table = take_table ? table : NULL;
    h->own = take_hull != 0;
    h->def = d;
    h->table = table;
    h->waves = NULL;
    if (d.wave_making && !(h->waves = wisei_wavetable_create())) {
        if (take_hull) wise_hull_destroy((wise_hull *)hull);
        if (take_table) wisei_hulltable_destroy(table);
        free(h);
        return WISE_E_NOMEM;
    }
    *out = wise_model_default();
    out->name = table ? "hydro-hull-table" : "hydro-hull";
    out->flags = WISE_MODEL_NO_EULER; /* the attitude comes from the DCM */
    out->ctx = h;
    out->wrench = hull_wrench;
    if (d.added_mass) out->wrench_mass = hull_eval;
    out->release = hull_release;
    return WISE_OK;
}
