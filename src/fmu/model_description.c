/* modelDescription.xml from the variable table (see model_description.h). */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <wise/base.h>
#include "model_description.h"
#include "variables.h"

typedef struct buf {
    char *s;
    size_t len, cap;
    int failed;
} buf;

static void put(buf *b, const char *fmt, ...)
{
    va_list ap;
    int n;
    if (b->failed) return;
    for (;;) {
        va_start(ap, fmt);
        n = vsnprintf(b->s + b->len, b->cap - b->len, fmt, ap);
        va_end(ap);
        if (n < 0) {
            b->failed = 1;
            return;
        }
        if ((size_t)n < b->cap - b->len) break;
        {
            size_t cap = 2 * b->cap + (size_t)n;
            char *s = (char *)realloc(b->s, cap);
            if (!s) {
                b->failed = 1;
                return;
            }
            b->s = s;
            b->cap = cap;
        }
    }
    b->len += (size_t)n;
}

/* Text as an XML attribute value. */
static void attr(buf *b, const char *name, const char *text)
{
    put(b, " %s=\"", name);
    for (; *text; text++) {
        switch (*text) {
        case '&': put(b, "&amp;"); break;
        case '<': put(b, "&lt;"); break;
        case '>': put(b, "&gt;"); break;
        case '"': put(b, "&quot;"); break;
        default: put(b, "%c", *text);
        }
    }
    put(b, "\"");
}

static void units(buf *b)
{
    static const struct { const char *name, *base, *display; double factor; } u[] = {
        {"m", "m=\"1\"", NULL, 0}, {"m/s", "m=\"1\" s=\"-1\"", NULL, 0}, {"s", "s=\"1\"", NULL, 0},
        {"rad", "rad=\"1\"", "deg", 57.295779513082323}, {"rad/s", "s=\"-1\" rad=\"1\"", "deg/s", 57.295779513082323},
        {"N", "kg=\"1\" m=\"1\" s=\"-2\"", NULL, 0}, {"N.m", "kg=\"1\" m=\"2\" s=\"-2\"", NULL, 0},
        {"kg", "kg=\"1\"", NULL, 0}, {"kg/s", "kg=\"1\" s=\"-1\"", NULL, 0}};
    size_t i;
    put(b, "  <UnitDefinitions>\n");
    for (i = 0; i < sizeof u / sizeof u[0]; i++) {
        put(b, "    <Unit name=\"%s\">\n      <BaseUnit %s/>\n", u[i].name, u[i].base);
        if (u[i].display) put(b, "      <DisplayUnit name=\"%s\" factor=\"%.17g\"/>\n", u[i].display, u[i].factor);
        put(b, "    </Unit>\n");
    }
    put(b, "  </UnitDefinitions>\n");
}

static void types(buf *b)
{
    size_t n, i, j;
    const fmu_enum *e = fmu_enums(&n);
    put(b, "  <TypeDefinitions>\n");
    for (i = 0; i < n; i++) {
        put(b, "    <SimpleType");
        attr(b, "name", e[i].name);
        attr(b, "description", e[i].description);
        put(b, ">\n      <Enumeration>\n");
        for (j = 0; e[i].items[j]; j++) put(b, "        <Item name=\"%s\" value=\"%zu\"/>\n", e[i].items[j], j + 1);
        put(b, "      </Enumeration>\n    </SimpleType>\n");
    }
    put(b, "  </TypeDefinitions>\n");
}

static void variable(buf *b, const fmu_var *v, double speed, double height)
{
    double start = fmu_start_value(v, speed, height);
    static const char *const causality[] = {"parameter", "calculatedParameter", "input", "output"};
    static const char *const variability[] = {"fixed", "fixed", "continuous", "continuous"};
    static const char *const initial[] = {"exact", "calculated", NULL, "calculated"};
    int has_start = v->causality == C_PARAMETER || v->causality == C_INPUT;
    put(b, "    <ScalarVariable");
    attr(b, "name", v->name);
    put(b, " valueReference=\"%d\"", v->vr);
    attr(b, "description", v->description);
    put(b, " causality=\"%s\" variability=\"%s\"", causality[v->causality], variability[v->causality]);
    if (initial[v->causality]) put(b, " initial=\"%s\"", initial[v->causality]);
    put(b, ">\n      ");
    if (v->type == 'R') {
        put(b, "<Real");
        if (v->unit) put(b, " unit=\"%s\"", v->unit);
        if (v->unit && (strcmp(v->unit, "rad") == 0 || strcmp(v->unit, "rad/s") == 0))
            put(b, " displayUnit=\"%s\"", strcmp(v->unit, "rad") == 0 ? "deg" : "deg/s");
        if (has_start) put(b, " start=\"%.17g\"", start);
        put(b, "/>\n");
    } else if (v->type == 'E') {
        put(b, "<Enumeration declaredType=\"%s\" start=\"%d\"/>\n", v->declared, (int)start);
    } else {
        put(b, "<Integer start=\"%d\"/>\n", (int)start);
    }
    put(b, "    </ScalarVariable>\n");
}

char *fmu_model_description(const char *model_name, const char *identifier, const char *description,
                            uint64_t craft, double speed, double height)
{
    buf b = {NULL, 0, 0, 0};
    char guid[48];
    size_t n, i;
    const fmu_var *v = fmu_variables(&n);
    if (!(b.s = (char *)malloc(b.cap = 65536))) return NULL;
    b.s[0] = '\0';
    fmu_guid(guid, sizeof guid, craft);
    put(&b, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiModelDescription fmiVersion=\"2.0\"");
    attr(&b, "modelName", model_name);
    put(&b, " guid=\"%s\"", guid);
    attr(&b, "description", description);
    put(&b, " version=\"%s\" generationTool=\"libwise %s\" variableNamingConvention=\"flat\" "
        "numberOfEventIndicators=\"0\">\n", WISE_VERSION_STRING, WISE_VERSION_STRING);
    put(&b, "  <CoSimulation modelIdentifier=\"%s\" needsExecutionTool=\"false\" "
        "canHandleVariableCommunicationStepSize=\"true\" canInterpolateInputs=\"false\" maxOutputDerivativeOrder=\"0\" "
        "canRunAsynchronuously=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\" "
        "canNotUseMemoryManagementFunctions=\"true\" canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\" "
        "providesDirectionalDerivative=\"false\"/>\n", identifier);
    units(&b);
    types(&b);
    put(&b, "  <LogCategories>\n"
            "    <Category name=\"logStatusWarning\" description=\"Warnings (always given to the logger)\"/>\n"
            "    <Category name=\"logStatusDiscard\" description=\"Values refused and steps cut short (always)\"/>\n"
            "    <Category name=\"logStatusError\" description=\"Errors: wrong calls, bad parameters (always)\"/>\n"
            "    <Category name=\"logAll\" description=\"Information, with logging on\"/>\n"
            "  </LogCategories>\n");
    put(&b, "  <DefaultExperiment startTime=\"0\" stopTime=\"40\" stepSize=\"0.05\"/>\n");
    put(&b, "  <ModelVariables>\n");
    for (i = 0; i < n; i++) {
        put(&b, "    <!-- index %zu -->\n", i + 1);
        variable(&b, &v[i], speed, height);
    }
    put(&b, "  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n");
    /* no output depends directly on an input: the forces are those of the step just flown */
    for (i = 0; i < n; i++)
        if (v[i].causality == C_OUTPUT) put(&b, "      <Unknown index=\"%zu\" dependencies=\"\"/>\n", i + 1);
    put(&b, "    </Outputs>\n    <InitialUnknowns>\n");
    for (i = 0; i < n; i++)
        if (v[i].causality == C_OUTPUT || v[i].causality == C_CALCULATED)
            put(&b, "      <Unknown index=\"%zu\"/>\n", i + 1);
    put(&b, "    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n");
    if (b.failed) {
        free(b.s);
        return NULL;
    }
    return b.s;
}
