/* wise fmu: an FMI 2.0 co-simulation FMU of the craft, as one .fmu archive: modelDescription.xml,
 * the binary (built with the program and carried inside it, so an installed wise needs nothing
 * else) and the craft in resources/: a shipped craft by name, a craft folder with its files. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "zip.h"
#include "fmu/craft_source.h"
#include "fmu/model_description.h"

/* The FMU's binary, generated at build time from build/fmu/wise_fmu.so. */
extern const unsigned char wisei_fmu_binary[];
extern const size_t wisei_fmu_binary_size;

static const char fmu_help[] =
    "usage: wise fmu --out FILE.fmu [--force] [--craft NAME|DIR] [craft options]\n"
    "\n"
    "Writes an FMI 2.0 co-simulation FMU of a craft (binaries for linux64): a shipped one (the\n"
    "first of 'wise crafts' by default), or a craft folder, whose files go into the FMU's\n"
    "resources/craft/ so that it needs no copy of the folder where it runs. Inputs elevator,\n"
    "aileron, rudder and power (added to the initial condition's controls) and the wind; outputs\n"
    "the position, H, the velocities, airspeed, alpha, beta, the Euler angles, the rates and each\n"
    "force model's force and moment; parameters the initial condition (rest on the water, or a trim\n"
    "at a speed and height), the sea, the integrator and its step. Each fmi2DoStep flies as\n"
    "'wise run' flies a scenario whose schedule changes the controls at the same times.\n"
    "\n"
    "  --out FILE.fmu        the archive to write (refused if it exists, unless --force)\n"
    "  --force               replace FILE.fmu (and a FILE.fmu.part left by a killed run)\n";

/* The craft of the FMU: a shipped one by name, or a folder's files (read once, checked, and
 * carried in resources/craft/). */
typedef struct fmu_craft {
    char scn[1024];          /* resources/craft.scn */
    char name[64], title[160];
    int folder;              /* files holds the folder's files */
    fmu_craft_files files;
    double speed, height;    /* its cruise (0: none), the trim's start values */
} fmu_craft;

/* The modelIdentifier from the craft's name: letters, digits and underscores, not a digit first. */
static void identifier_of(const char *name, char *out, size_t cap)
{
    size_t i, n = 0;
    if (cap < 2) return;
    if (!((name[0] >= 'a' && name[0] <= 'z') || (name[0] >= 'A' && name[0] <= 'Z'))) out[n++] = 'c';
    for (i = 0; name[i] && n + 1 < cap; i++) {
        char c = name[i];
        out[n++] = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ? c : '_';
    }
    out[n] = '\0';
}

/* The craft and the [craft] section of the options given, in the scenario file's words (an option
 * not given is the craft's own). */
static int craft_section(const cli_option *o, int n, fmu_craft *out)
{
    static const char *const keys[][2] = {{"thrust", "thrust"}, {"hydro", "hydro"}, {"rates", "rates"}};
    const char *c = cli_get(o, n, "craft");
    wise_craft *craft = NULL;
    wise_craft_info info = wise_craft_info_default();
    char why[1200];
    size_t len, i;
    memset(out, 0, sizeof *out);
    if (!cli_craft(o, n, &craft)) return 0; /* the same refusals as every command's */
    wise_craft_get_info(craft, &info);
    {
        wise_craft_def d = wise_craft_def_default();
        wise_craft_get_def(craft, &d);
        out->speed = d.cruise_speed;
        out->height = d.cruise_height;
    }
    wise_craft_destroy(craft);
    snprintf(out->name, sizeof out->name, "%s", info.name);
    snprintf(out->title, sizeof out->title, "%s", info.title);
    if (!c) c = wise_design_builtin_name(0);
    len = (size_t)snprintf(out->scn, sizeof out->scn,
                           "# The craft of this FMU, read by its binary at fmi2Instantiate: the [craft] section of a\n"
                           "# libwise scenario file. %s\n[craft]\n",
                           strchr(c, '/') || !wise_design_builtin_file(c, 0)
                               ? "Its folder is resources/craft/, as 'wise fmu --craft' found it."
                               : "A shipped craft: its files are compiled into the binary.");
    if (strchr(c, '/') || !wise_design_builtin_file(c, 0)) {
        /* a folder, as wise_design_open tells them apart: its files travel in resources/craft/ */
        if (!fmu_craft_files_read(c, &out->files, why, sizeof why)) {
            cli_error("--craft %s: %s\n", c, why);
            fmu_craft_files_free(&out->files);
            return 0;
        }
        out->folder = 1;
        len += (size_t)snprintf(out->scn + len, sizeof out->scn - len, "file = " FMU_CRAFT_DIR "\n");
    } else
        len += (size_t)snprintf(out->scn + len, sizeof out->scn - len, "craft = %s\n", c);
    for (i = 0; i < sizeof keys / sizeof keys[0]; i++) {
        const char *v = cli_get(o, n, keys[i][1]);
        if (v) len += (size_t)snprintf(out->scn + len, sizeof out->scn - len, "%s = %s\n", keys[i][0], v);
    }
    if (cli_get(o, n, "sea-level")) snprintf(out->scn + len, sizeof out->scn - len, "air = sea-level\n");
    return 1;
}

static int exists(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) return 0;
    fclose(f);
    return 1;
}

int cmd_fmu(int argc, char **argv)
{
    cli_option o[] = {{"help", 0, NULL}, {"out", 1, NULL}, {"force", 0, NULL}, CLI_CRAFT_OPTIONS};
    const int n = (int)(sizeof o / sizeof o[0]);
    const char *pos[1], *out;
    char part[4200], binary[128], identifier[64], entry[600];
    static fmu_craft craft;
    static char dirs[FMU_CRAFT_FILES][600];
    size_t ndirs = 0;
    char *xml;
    int npos, ok;
    size_t i;
    FILE *f;
    zip_writer z;
    if (!cli_parse(argc, argv, 2, o, n, pos, 0, &npos, "fmu")) return 2;
    if (cli_get(o, n, "help")) {
        fputs(fmu_help, stdout);
        cli_print_craft_help(stdout);
        return 0;
    }
    out = cli_get(o, n, "out");
    if (!out || !*out) {
        cli_error("which file? (--out FILE.fmu)\n");
        return 2;
    }
    if (strlen(out) < 4 || strcmp(out + strlen(out) - 4, ".fmu") != 0) {
        cli_error("an FMU's file name ends in .fmu, not '%s'\n", out);
        return 2;
    }
    if (!craft_section(o, n, &craft)) return 2;
    snprintf(part, sizeof part, "%s.part", out);
    if (!cli_get(o, n, "force") && (exists(out) || exists(part))) {
        cli_error("%s exists; it is not replaced without --force\n", exists(out) ? out : part);
        fmu_craft_files_free(&craft.files);
        return 1;
    }
    identifier_of(craft.name, identifier, sizeof identifier);
    if (!(xml = fmu_model_description(craft.name, identifier, craft.title,
                                      fmu_craft_fingerprint(craft.scn, craft.folder ? &craft.files : NULL), craft.speed,
                                      craft.height))) {
        cli_error("out of memory\n");
        fmu_craft_files_free(&craft.files);
        return 1;
    }
    if (!(f = fopen(part, "wb"))) {
        cli_error("cannot write %s\n", part);
        free(xml);
        fmu_craft_files_free(&craft.files);
        return 1;
    }
    snprintf(binary, sizeof binary, "binaries/linux64/%s.so", identifier);
    zip_begin(&z, f);
    zip_add(&z, "modelDescription.xml", xml, strlen(xml), 0644);
    zip_add(&z, "binaries/", NULL, 0, 0755);
    zip_add(&z, "binaries/linux64/", NULL, 0, 0755);
    zip_add(&z, binary, wisei_fmu_binary, wisei_fmu_binary_size, 0755);
    zip_add(&z, "resources/", NULL, 0, 0755);
    zip_add(&z, "resources/" FMU_CRAFT_FILE, craft.scn, strlen(craft.scn), 0644);
    if (craft.folder) {
        zip_add(&z, "resources/" FMU_CRAFT_DIR "/", NULL, 0, 0755);
        for (i = 0; i < craft.files.n; i++) {
            /* the folders on the way to a file in a subfolder of the craft's, each once */
            const char *name = craft.files.name[i], *slash;
            for (slash = strchr(name, '/'); slash; slash = strchr(slash + 1, '/')) {
                size_t k;
                snprintf(entry, sizeof entry, "resources/" FMU_CRAFT_DIR "/%.*s", (int)(slash - name) + 1, name);
                for (k = 0; k < ndirs && strcmp(dirs[k], entry) != 0; k++) continue;
                if (k < ndirs) continue;
                if (ndirs < sizeof dirs / sizeof dirs[0]) snprintf(dirs[ndirs++], sizeof dirs[0], "%s", entry);
                zip_add(&z, entry, NULL, 0, 0755);
            }
            snprintf(entry, sizeof entry, "resources/" FMU_CRAFT_DIR "/%s", name);
            zip_add(&z, entry, craft.files.data[i], craft.files.length[i], 0644);
        }
    }
    ok = zip_end(&z);
    free(xml);
    if (fclose(f) != 0) ok = 0;
    if (!ok || rename(part, out) != 0) {
        remove(part);
        cli_error("cannot write %s\n", out);
        fmu_craft_files_free(&craft.files);
        return 1;
    }
    printf("wrote %s: FMI 2.0 co-simulation, modelIdentifier %s, binaries/linux64 (%zu bytes)", out, identifier,
           wisei_fmu_binary_size);
    if (craft.folder) printf(", the craft's %zu files in resources/" FMU_CRAFT_DIR "/", craft.files.n);
    printf("\n");
    fmu_craft_files_free(&craft.files);
    return 0;
}
