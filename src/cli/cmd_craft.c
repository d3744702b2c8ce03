/* wise crafts, wise craft check DIR, wise craft new DIR [--from NAME]: craft folders. */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include "cli.h"

#define DEG_PER_RAD (180.0 / 3.14159265358979323846)

static const char craft_help[] =
    "usage: wise craft check DIR|NAME\n"
    "       wise craft new DIR [--from NAME]\n"
    "\n"
    "A craft is a folder: craft.ini (every key and its unit: wise-craft(5)) beside the CSV\n"
    "tables and the OBJ hull it names.\n"
    "\n"
    "  check DIR|NAME  read the folder (or a shipped craft), build the craft with its own\n"
    "                  options, and print what it is; a fault is named with its file and line\n"
    "  new DIR         write a starting folder, a copy of a shipped craft (--from, default the\n"
    "                  first of 'wise crafts') renamed after DIR; DIR must not exist yet\n";

int cmd_crafts(int argc, char **argv)
{
    size_t i;
    (void)argv;
    if (argc > 2) {
        cli_error("takes no arguments\n");
        return 2;
    }
    for (i = 0; wise_design_builtin_name(i); i++) {
        wise_design *d;
        if (wise_design_builtin(wise_design_builtin_name(i), &d) != WISE_OK) continue;
        printf("%-12s %s%s\n", wise_design_name(d), wise_design_title(d), i == 0 ? " (the default)" : "");
        wise_design_destroy(d);
    }
    return 0;
}

static void print_error(const char *what, const wise_error_info *e, wise_status st)
{
    if (e->message[0] && e->line > 0) cli_error("%s:%ld: %s\n", e->source, e->line, e->message);
    else if (e->message[0]) cli_error("%s: %s\n", e->source[0] ? e->source : what, e->message);
    else cli_error("%s: %s\n", what, wise_status_str(st));
}

static int check(const char *what)
{
    wise_error_info e = wise_error_info_default();
    wise_design *d = NULL;
    wise_craft *c = NULL;
    wise_craft_def def = wise_craft_def_default();
    wise_craft_info info = wise_craft_info_default();
    wise_status st;
    size_t i;
    if ((st = wise_design_open(what, &d, &e)) == WISE_OK) st = wise_design_build(d, NULL, &c, &e);
    if (st != WISE_OK) {
        print_error(what, &e, st);
        wise_design_destroy(d);
        return 1;
    }
    wise_craft_get_def(c, &def);
    wise_craft_get_info(c, &info);
    printf("%s: %s\n", info.name, info.title);
    printf("  mass %.1f kg, inertia Ixx %.0f Iyy %.0f Izz %.0f kg m^2\n", def.mass, def.inertia.ixx, def.inertia.iyy,
           def.inertia.izz);
    printf("  wing area %.2f m^2, chord %.3f m, span %.2f m\n", def.wing_area, def.chord, def.span);
    if (def.cruise_speed > 0) printf("  cruise %.1f m/s at H %.2f m\n", def.cruise_speed, def.cruise_height);
    else printf("  no cruise given: trims and starts need a speed and a height\n");
    printf("  controls: elevator %.0f to %.0f deg, aileron %.0f to %.0f deg, rudder %.0f to %.0f deg\n",
           def.limits.elevator_min * DEG_PER_RAD, def.limits.elevator_max * DEG_PER_RAD,
           def.limits.aileron_min * DEG_PER_RAD, def.limits.aileron_max * DEG_PER_RAD,
           def.limits.rudder_min * DEG_PER_RAD, def.limits.rudder_max * DEG_PER_RAD);
    for (i = 0; i < info.engines; i++) {
        wise_engine_info en = wise_engine_info_default();
        wise_craft_get_engine(c, i, &en);
        printf("  engine %s: %.0f kW at (%.2f, %.2f, %.2f) m\n", en.name, en.power_max / 1000, en.position.x,
               en.position.y, en.position.z);
    }
    printf("  hull: %s; floating CG height %.4f m; options thrust %s, hydro %s, rates %s\n",
           def.hull_beam > 0 ? "yes" : "none", def.float_height,
           info.thrust == WISE_THRUST_TABLE ? "table" : "vp",
           info.hydro == WISE_HYDRO_HULL ? "hull" : info.hydro == WISE_HYDRO_TABLES ? "tables"
           : info.hydro == WISE_HYDRO_HULL_TABLE ? "hull-table" : "none",
           info.rates == WISE_RATES_PER_RAD_S ? "per-rad-s" : "nondimensional");
    printf("  %zu parts to draw\n", info.parts);
    printf("ok\n");
    wise_craft_destroy(c);
    wise_design_destroy(d);
    return 0;
}

/* Writes one file, never over one that exists. */
static int write_new(const char *dir, const char *name, const char *data, size_t n)
{
    char path[1024];
    FILE *f;
    snprintf(path, sizeof path, "%s/%s", dir, name);
    if (!(f = fopen(path, "wbx"))) {
        cli_error("%s: cannot be written (%s)\n", path, strerror(errno));
        return 0;
    }
    if (fwrite(data, 1, n, f) != n || fclose(f) != 0) {
        cli_error("%s: cannot be written\n", path);
        return 0;
    }
    return 1;
}

/* The shipped craft.ini with its [craft] name and title made the new folder's. */
static char *renamed(const wise_file *ini, const char *name, const char *from, size_t *len)
{
    char *out = malloc(ini->length + 512), *o = out;
    const char *p = ini->data, *end = ini->data + ini->length;
    int in_craft = 0;
    if (!out) return NULL;
    while (p < end) {
        const char *nl = memchr(p, '\n', (size_t)(end - p));
        size_t n = nl ? (size_t)(nl - p) + 1 : (size_t)(end - p);
        if (*p == '[') in_craft = strncmp(p, "[craft]", 7) == 0;
        if (in_craft && strncmp(p, "name = ", 7) == 0)
            o += sprintf(o, "name = %s\n", name);
        else if (in_craft && strncmp(p, "title = ", 8) == 0)
            o += sprintf(o, "title = A new craft, started from the %s\n", from);
        else {
            memcpy(o, p, n);
            o += n;
        }
        p += n;
    }
    *len = (size_t)(o - out);
    return out;
}

static int new_folder(const char *dir, const char *from)
{
    char name[64];
    const char *base = strrchr(dir, '/');
    const wise_file *f;
    size_t i, k = 0;
    if (!wise_design_builtin_file(from, 0)) {
        cli_error("--from: no shipped craft '%s' (see 'wise crafts')\n", from);
        return 2;
    }
    base = base && base[1] ? base + 1 : dir;
    for (i = 0; base[i] && k + 1 < sizeof name; i++) {
        char c = (char)tolower((unsigned char)base[i]);
        if ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_') name[k++] = c;
    }
    name[k] = '\0';
    if (!k) strcpy(name, "craft");
    if (mkdir(dir, 0777) != 0) {
        cli_error("%s: %s (the new folder must not exist yet)\n", dir, errno == EEXIST ? "exists" : strerror(errno));
        return 1;
    }
    for (i = 0; (f = wise_design_builtin_file(from, i)) != NULL; i++) {
        int ok;
        if (strcmp(f->name, "craft.ini") == 0) {
            size_t n;
            char *text = renamed(f, name, from, &n);
            ok = text && write_new(dir, f->name, text, n);
            free(text);
        } else {
            ok = write_new(dir, f->name, f->data, f->length);
        }
        if (!ok) return 1;
    }
    printf("%s: %zu files, a copy of the %s named %s; edit craft.ini (wise-craft(5)), then 'wise craft check %s'\n",
           dir, i, from, name, dir);
    return 0;
}

int cmd_craft(int argc, char **argv)
{
    cli_option o[] = {{"from", 1, NULL}, {"help", 0, NULL}};
    const int n = (int)(sizeof o / sizeof o[0]);
    const char *pos[2];
    int npos;
    if (!cli_parse(argc, argv, 2, o, n, pos, 2, &npos, "craft")) return 2;
    if (cli_get(o, n, "help")) {
        fputs(craft_help, stdout);
        return 0;
    }
    if (npos == 2 && strcmp(pos[0], "check") == 0) {
        if (cli_get(o, n, "from")) {
            cli_error("--from goes with 'new'\n");
            return 2;
        }
        return check(pos[1]);
    }
    if (npos == 2 && strcmp(pos[0], "new") == 0)
        return new_folder(pos[1], cli_get(o, n, "from") ? cli_get(o, n, "from") : wise_design_builtin_name(0));
    cli_error("expected 'check DIR' or 'new DIR' (see 'wise craft --help')\n");
    return 2;
}
