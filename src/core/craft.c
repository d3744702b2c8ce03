/* The craft handle: definition checks, model slots, atmosphere. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "internal.h"
#include "vec.h"
#include "sized.h"

#define DEG WISEI_DEG

wise_craft_def wise_craft_def_default(void)
{
    wise_craft_def d;
    memset(&d, 0, sizeof d);
    d.size = sizeof d;
    d.mass = 1.0;
    d.inertia.ixx = d.inertia.iyy = d.inertia.izz = 1.0;
    d.wing_area = d.chord = d.span = 1.0;
    d.quat_gain = 1.0;
    d.g = WISE_G0;
    d.limits.elevator_min = d.limits.aileron_min = d.limits.rudder_min = -30.0 * DEG;
    d.limits.elevator_max = d.limits.aileron_max = d.limits.rudder_max = 30.0 * DEG;
    return d;
}

static int inertia_finite(const wise_inertia *i)
{
    return isfinite(i->ixx) && isfinite(i->iyy) && isfinite(i->izz) && isfinite(i->jxy) &&
           isfinite(i->jxz) && isfinite(i->jyz);
}

static int limits_finite(const wise_control_limits *l)
{
    return isfinite(l->elevator_min) && isfinite(l->elevator_max) && isfinite(l->aileron_min) &&
           isfinite(l->aileron_max) && isfinite(l->rudder_min) && isfinite(l->rudder_max);
}

static int limits_ordered(const wise_control_limits *l)
{
    return l->elevator_min <= l->elevator_max && l->aileron_min <= l->aileron_max &&
           l->rudder_min <= l->rudder_max;
}

static int inertia_zero(const wise_inertia *i)
{
    return i->ixx == 0.0 && i->iyy == 0.0 && i->izz == 0.0 && i->jxy == 0.0 && i->jxz == 0.0 &&
           i->jyz == 0.0;
}

/* Validates def and fills the derived inertia fields of a scratch craft. */
static wise_status load_def(wise_craft *c, const wise_craft_def *user)
{
    wise_craft_def dd = wise_craft_def_default();
    const wise_craft_def *def = &dd;
    if (!WISEI_TAKE(wise_craft_def, &dd, user)) return WISE_E_SIZE;
    if (!isfinite(def->mass) || !inertia_finite(&def->inertia) ||
        !inertia_finite(&def->inertia_rate) || !isfinite(def->wing_area) ||
        !isfinite(def->chord) || !isfinite(def->span) || !isfinite(def->float_height) ||
        !isfinite(def->quat_gain) || !isfinite(def->g) || !limits_finite(&def->limits) ||
        !isfinite(def->hull_beam) || !isfinite(def->wing_x) || !isfinite(def->hull_x) ||
        !isfinite(def->hull_length) || !isfinite(def->cruise_speed) || !isfinite(def->cruise_height))
        return WISE_E_NONFINITE;
    if (!(def->mass > 0.0)) return WISE_E_MASS;
    if (def->wing_area < 0.0 || def->chord < 0.0 || def->span < 0.0 || def->quat_gain < 0.0 || def->hull_beam < 0.0 || def->hull_length < 0.0 ||
        def->cruise_speed < 0.0 || def->cruise_height < 0.0 || !(def->g > 0.0) || !limits_ordered(&def->limits))
        return WISE_E_RANGE;
    c->def = *def;
    wisei_inertia_matrix(&def->inertia, &c->inertia);
    wisei_inertia_matrix(&def->inertia_rate, &c->inertia_rate);
    if (!wisei_mat3_posdef(&c->inertia) || !wisei_mat3_inverse_sym(&c->inertia, &c->inertia_inv))
        return WISE_E_INERTIA;
    c->inertia_varies = !inertia_zero(&def->inertia_rate);
    return WISE_OK;
}

wise_status wise_craft_create(const wise_craft_def *def, wise_craft **out)
{
    wise_craft_def d = wise_craft_def_default();
    wise_craft *c;
    wise_status st;
    int i;
    if (!out) return WISE_E_NULL;
    *out = NULL;
    c = (wise_craft *)calloc(1, sizeof *c);
    if (!c) return WISE_E_NOMEM;
    st = load_def(c, def ? def : &d);
    if (st != WISE_OK) {
        free(c);
        return st;
    }
    for (i = 0; i < WISE_SLOT_COUNT; i++) c->slot[i] = wise_model_default();
    c->atmosphere = wise_atmosphere_isa();
    c->sea = wise_sea_calm();
    c->wind = wise_wind_still();
    *out = c;
    return WISE_OK;
}

void wise_craft_destroy(wise_craft *craft)
{
    int i;
    if (!craft) return;
    for (i = 0; i < WISE_SLOT_COUNT; i++) wise_model_release(&craft->slot[i]);
    if (craft->atmosphere.release) craft->atmosphere.release(craft->atmosphere.ctx);
    if (craft->sea.release) craft->sea.release(craft->sea.ctx);
    if (craft->wind.release) craft->wind.release(craft->wind.ctx);
    if (craft->info_release) craft->info_release(craft->info);
    free(craft);
}

void wisei_craft_attach_info(wise_craft *craft, void *info, void (*release)(void *info))
{
    if (craft->info_release) craft->info_release(craft->info);
    craft->info = info;
    craft->info_release = release;
}

wise_status wise_craft_get_def(const wise_craft *craft, wise_craft_def *out)
{
    size_t n;
    if (!craft || !out) return WISE_E_NULL;
    n = out->size;
    if (!WISEI_SIZE_OK(wise_craft_def, n)) return WISE_E_SIZE;
    memcpy(out, &craft->def, n);
    out->size = n;
    return WISE_OK;
}

wise_status wise_craft_set_def(wise_craft *craft, const wise_craft_def *def)
{
    wise_craft scratch;
    wise_status st;
    if (!craft || !def) return WISE_E_NULL;
    scratch = *craft;
    st = load_def(&scratch, def);
    if (st != WISE_OK) return st;
    craft->def = scratch.def;
    craft->inertia = scratch.inertia;
    craft->inertia_rate = scratch.inertia_rate;
    craft->inertia_inv = scratch.inertia_inv;
    craft->inertia_varies = scratch.inertia_varies;
    return WISE_OK;
}

wise_status wise_craft_set_model(wise_craft *craft, wise_slot slot, const wise_model *model)
{
    wise_model m = wise_model_default();
    if (!craft) return WISE_E_NULL;
    if ((int)slot < 0 || (int)slot >= WISE_SLOT_COUNT) return WISE_E_RANGE;
    if (model) {
        if (!WISEI_TAKE(wise_model, &m, model)) return WISE_E_SIZE;
        if (!m.wrench) return WISE_E_ARGUMENT;
    }
    wise_model_release(&craft->slot[slot]);
    craft->slot[slot] = m;
    craft->need_euler = 0;
    for (slot = 0; (int)slot < WISE_SLOT_COUNT; slot++)
        if (craft->slot[slot].wrench && !(craft->slot[slot].flags & WISE_MODEL_NO_EULER)) craft->need_euler = 1;
    return WISE_OK;
}

wise_status wisei_craft_take_model(wise_craft *craft, wise_slot slot, wise_model *out)
{
    if ((int)slot < 0 || (int)slot >= WISE_SLOT_COUNT) return WISE_E_RANGE;
    *out = craft->slot[slot];
    craft->slot[slot] = wise_model_default();
    return wise_craft_set_model(craft, slot, NULL);
}

wise_status wise_craft_get_model(const wise_craft *craft, wise_slot slot, wise_model *out)
{
    if (!craft || !out) return WISE_E_NULL;
    if ((int)slot < 0 || (int)slot >= WISE_SLOT_COUNT) return WISE_E_RANGE;
    *out = craft->slot[slot];
    out->release = NULL; /* a copy that owns nothing: the craft releases the model, once */
    return WISE_OK;
}

wise_status wise_craft_set_atmosphere(wise_craft *craft, const wise_atmosphere *atmosphere)
{
    wise_atmosphere a = wise_atmosphere_isa();
    if (!craft) return WISE_E_NULL;
    if (atmosphere) {
        wise_atmosphere u = wise_atmosphere_default();
        if (!WISEI_TAKE(wise_atmosphere, &u, atmosphere)) return WISE_E_SIZE;
        if (!u.eval) return WISE_E_ARGUMENT;
        a = u;
    }
    if (craft->atmosphere.release) craft->atmosphere.release(craft->atmosphere.ctx);
    craft->atmosphere = a;
    return WISE_OK;
}

wise_status wise_craft_set_sea(wise_craft *craft, const wise_sea *sea)
{
    wise_sea s = wise_sea_calm();
    if (!craft) return WISE_E_NULL;
    if (sea) {
        /* any size since its first release, the fields it lacks at calm water's */
        if (!WISEI_TAKE(wise_sea, &s, sea)) return WISE_E_SIZE;
        if (!(s.crest >= 0.0)) return WISE_E_RANGE;
    }
    if (craft->sea.release) craft->sea.release(craft->sea.ctx);
    craft->sea = s;
    return WISE_OK;
}

wise_status wise_craft_get_sea(const wise_craft *craft, wise_sea *out)
{
    if (!craft || !out) return WISE_E_NULL;
    *out = craft->sea;
    out->release = NULL; /* a copy that owns nothing: the craft releases the sea, once */
    return WISE_OK;
}

wise_status wise_craft_set_wind(wise_craft *craft, const wise_wind *wind)
{
    wise_wind w = wise_wind_still();
    if (!craft) return WISE_E_NULL;
    if (wind) {
        if (!WISEI_TAKE(wise_wind, &w, wind)) return WISE_E_SIZE; /* any size since its first release */
    }
    if (craft->wind.release) craft->wind.release(craft->wind.ctx);
    craft->wind = w;
    return WISE_OK;
}

double wise_craft_mass(const wise_craft *craft)
{
    return craft ? craft->def.mass : NAN;
}

const char *wise_slot_name(wise_slot slot)
{
    switch (slot) {
    case WISE_SLOT_AERO: return "aero";
    case WISE_SLOT_HYDRO: return "hydro";
    case WISE_SLOT_PROP: return "prop";
    case WISE_SLOT_GRAVITY: return "gravity";
    default: return "unknown";
    }
}

const char *wise_source_name(int source)
{
    if (source >= 0 && source < WISE_SLOT_COUNT) return wise_slot_name((wise_slot)source);
    switch (source) {
    case WISE_SOURCE_NONE: return "none";
    case WISE_SOURCE_ATMOSPHERE: return "atmosphere";
    case WISE_SOURCE_SEA: return "sea";
    case WISE_SOURCE_WIND: return "wind";
    case WISE_SOURCE_LAW: return "control law";
    case WISE_SOURCE_SINK: return "sink";
    case WISE_SOURCE_EVENT: return "event";
    case WISE_SOURCE_PROGRESS: return "progress";
    default: return "unknown";
    }
}
