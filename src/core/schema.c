/* The schema's tables (schema-def.h expanded into og_field rows), defaults and range checks. */
#include "num-priv.h"
#include <math.h>
#include <stddef.h>
#include <string.h>
#include "ogive/schema.h"
#include "pool-priv.h"
#include "schema-def.h"
#include "schema-priv.h"

#define PI 3.14159265358979323846

/* ==== ranges and choices ============================================================================ */

static const og_range_def ranges[OG_RANGE_COUNT] = {
    { 0, 0, 0, "" },
    { (og_real)-INFINITY, (og_real)INFINITY, 0, "must be finite" },
    { 0, (og_real)INFINITY, 0, "must be 0 or more" },
    { 0, (og_real)INFINITY, 1, "must be positive" },
    { (og_real)(-PI / 12.0 - 1e-9), (og_real)(PI / 12.0 + 1e-9), 0, "must be within +-15 deg (rad)" },
    { 1, 8, 0, "must be 1 to 8" },
    { 1, 32, 0, "must be 1 to 32" },
    { 1, 64, 0, "must be 1 to 64" },
    { 0, 64, 0, "must be 0 to 64" },
    { 0, 0, 0, "is unknown" }, /* max: og_choices_count - 1 */
};

const og_range_def *og_range_get(og_range range)
{
    if (range == OG_RANGE_NONE || (unsigned)range >= (unsigned)OG_RANGE_COUNT)
        return NULL;
    return &ranges[range];
}

int og_choices_count(og_choices choices)
{
    static const uint8_t counts[OG_CHOICES_COUNT] = {
        0, OG_SHAPE_COUNT, 3, OG_CLUSTER_COUNT, OG_FINISH_COUNT, OG_MASS_BATTERY + 1, OG_AXIAL_ABSOLUTE + 1,
        OG_EVENT_LOWER_SEPARATION + 1, OG_EVENT_LOWER_SEPARATION + 1, OG_EVENT_LOWER_SEPARATION + 1,
    };
    if ((unsigned)choices >= (unsigned)OG_CHOICES_COUNT)
        return 0;
    return counts[choices];
}

/* ==== the tables ===================================================================================== */

#define OFF(m) ((uint16_t)offsetof(og_component, m))
#define ROW(el, type, q, choices, m, aux, range, flags, def)                                            \
    { el, (og_real)(def), OFF(m), OFF(aux), (uint8_t)(type), (uint8_t)OG_DIM_##q, (uint8_t)OG_CHOICES_##choices, \
      (uint8_t)OG_RANGE_##range, (uint8_t)(flags) }
#define OG_R(el, label, q, m, range, flags, def) ROW(el, OG_FIELD_REAL, q, NONE, m, m, range, flags, def)
#define OG_A(el, label, q, m, flag, range, flags, def) ROW(el, OG_FIELD_AUTO, q, NONE, m, flag, range, flags, def)
#define OG_CD(el, label, m, flag, range, flags, def) ROW(el, OG_FIELD_CD, NONE, NONE, m, flag, range, flags, def)
#define OG_O(el, label, q, m, flag, range, flags) ROW(el, OG_FIELD_OPT, q, NONE, m, flag, range, flags, 0)
#define OG_B(el, label, m, flags, def) ROW(el, OG_FIELD_BOOL, NONE, NONE, m, m, NONE, flags, def)
#define OG_I(el, label, m, range, flags, def) ROW(el, OG_FIELD_INT, NONE, NONE, m, m, range, flags, def)
#define OG_U(el, label, m, range, flags, def) ROW(el, OG_FIELD_U8, NONE, NONE, m, m, range, flags, def)
#define OG_E(el, label, choices, m, range, flags, def) ROW(el, OG_FIELD_ENUM, NONE, choices, m, m, range, flags, def)
#define OG_T(el, label, m, flags) ROW(el, OG_FIELD_TEXT, NONE, NONE, m, m, NONE, flags, 0)
#define OG_M(el, label, m, range, flags) ROW(el, OG_FIELD_MATERIAL, DENSITY, NONE, m, m, range, flags, 0)

static const og_field head_rows[] = { OG_ROWS_HEAD };
static const og_field tail_rows[] = { OG_ROWS_TAIL };

#define TABLE(kind) static const og_field rows_##kind[] = { OG_ROWS_##kind };
OG_SCHEMA_KINDS(TABLE)
#undef TABLE

/* A kind: its own rows, which rows of the tail the editor shows, where it sits and what it is made of. */
typedef struct kind_schema {
    const og_field *rows;
    uint8_t count;
    uint8_t axial_method;    /* og_axial_method */
    uint8_t material_type;   /* og_material_type */
    uint16_t editor_tail;    /* bit i: the editor shows tail row i */
    og_text_ref material_name;
    og_real density;         /* kg/m^3, kg/m^2 or kg/m as material_type says */
} kind_schema;

#define N(a) ((uint8_t)(sizeof a / sizeof a[0]))
#define KIND(kind, method, editor, type, name, density)                                                  \
    { rows_##kind, N(rows_##kind), OG_AXIAL_##method, OG_MATERIAL_##type, editor, OG_BUILTIN_##name, (og_real)(density) }
#define BODY (OG_TAIL_DRAG | OG_TAIL_COMMON)
#define OUTSIDE (OG_TAIL_POSITION | OG_TAIL_DRAG | OG_TAIL_COMMON)
#define INSIDE (OG_TAIL_POSITION | OG_TAIL_COMMON)

static const kind_schema kinds[OG_KIND_COUNT] = {
    { NULL, 0, 0, 0, 0, 0, 0 },                                           /* none */
    { NULL, 0, OG_AXIAL_TOP, OG_MATERIAL_BULK, 0, OG_BUILTIN_CARDBOARD, (og_real)680.0 }, /* rocket */
    KIND(STAGE, AFTER, OG_TAIL_MASS | OG_TAIL_CG, BULK, CARDBOARD, 680.0),
    KIND(NOSE_CONE, AFTER, BODY, BULK, POLYSTYRENE, 1050.0),
    KIND(TRANSITION, AFTER, BODY, BULK, POLYSTYRENE, 1050.0),
    KIND(BODY_TUBE, AFTER, BODY, BULK, CARDBOARD, 680.0),
    KIND(TRAPEZOID_FINS, BOTTOM, OUTSIDE, BULK, CARDBOARD, 680.0),
    KIND(ELLIPTICAL_FINS, BOTTOM, OUTSIDE, BULK, CARDBOARD, 680.0),
    KIND(FREEFORM_FINS, BOTTOM, OUTSIDE, BULK, CARDBOARD, 680.0),
    KIND(TUBE_FINS, BOTTOM, OUTSIDE, BULK, CARDBOARD, 680.0),
    KIND(LAUNCH_LUG, MIDDLE, OUTSIDE, BULK, CARDBOARD, 680.0),
    KIND(RAIL_BUTTON, MIDDLE, OUTSIDE, BULK, DELRIN, 1420.0),
    KIND(INNER_TUBE, BOTTOM, INSIDE, BULK, CARDBOARD, 680.0),
    KIND(TUBE_COUPLER, TOP, INSIDE, BULK, CARDBOARD, 680.0),
    KIND(CENTERING_RING, TOP, INSIDE, BULK, CARDBOARD, 680.0),
    KIND(BULKHEAD, TOP, INSIDE, BULK, CARDBOARD, 680.0),
    KIND(ENGINE_BLOCK, TOP, INSIDE, BULK, CARDBOARD, 680.0),
    KIND(MASS, TOP, OG_TAIL_POSITION | OG_TAIL_CG, BULK, CARDBOARD, 680.0),
    KIND(SHOCK_CORD, TOP, INSIDE, LINE, ELASTIC, 0.0018),
    KIND(PARACHUTE, TOP, INSIDE, SURFACE, RIPSTOP, 0.067),
    KIND(STREAMER, TOP, INSIDE, SURFACE, POLYETHYLENE, 0.025),
};

static const kind_schema *kind_of(og_kind kind)
{
    if ((unsigned)kind - 1u >= (unsigned)OG_KIND_COUNT - 1u)
        return NULL;
    return &kinds[kind];
}

int og_schema_own_count(og_kind kind)
{
    const kind_schema *k = kind_of(kind);
    return k ? k->count : 0;
}

int og_schema_tail_count(void)
{
    return (int)N(tail_rows);
}

int og_schema_count(og_kind kind)
{
    const kind_schema *k = kind_of(kind);
    return k && k->rows ? 1 + k->count + (int)N(tail_rows) : 0;
}

const og_field *og_schema_field(og_kind kind, int i)
{
    const kind_schema *k = kind_of(kind);
    if (!k || !k->rows || i < 0)
        return NULL;
    if (i == 0)
        return &head_rows[0];
    if (i <= k->count)
        return &k->rows[i - 1];
    i -= 1 + k->count;
    return i < (int)N(tail_rows) ? &tail_rows[i] : NULL;
}

const og_field *og_schema_find(og_kind kind, const char *element)
{
    int i, n = og_schema_count(kind);
    for (i = 0; i < n; i++) {
        const og_field *f = og_schema_field(kind, i);
        if (!strcmp(f->element, element))
            return f;
    }
    return NULL;
}

int og_schema_editable(og_kind kind, int i)
{
    const kind_schema *k = kind_of(kind);
    const og_field *f = og_schema_field(kind, i);
    if (!f || (f->flags & OG_FIELD_NO_EDIT))
        return 0;
    if (i <= k->count)
        return 1;
    return (k->editor_tail >> (i - 1 - k->count)) & 1u;
}

/* ==== values ========================================================================================= */

og_real og_field_real(const og_field *f, const og_component *c)
{
    og_real v;
    size_t at = f->offset;
    if (f->type == OG_FIELD_MATERIAL)
        at += offsetof(og_material, density);
    memcpy(&v, (const unsigned char *)c + at, sizeof v);
    return v;
}

long og_field_int(const og_field *f, const og_component *c)
{
    const unsigned char *p = (const unsigned char *)c + f->offset;
    if (f->type == OG_FIELD_INT) {
        int v;
        memcpy(&v, p, sizeof v);
        return v;
    }
    return *p;
}

int og_field_flag(const og_field *f, const og_component *c)
{
    if (f->type != OG_FIELD_AUTO && f->type != OG_FIELD_CD && f->type != OG_FIELD_OPT)
        return 0;
    return ((const unsigned char *)c)[f->aux] != 0;
}

int og_field_in_range(const og_field *f, const og_component *c)
{
    const og_range_def *r = og_range_get((og_range)f->range);
    if (!r)
        return 1;
    switch ((og_field_type)f->type) {
    case OG_FIELD_CD:
    case OG_FIELD_OPT:
        if ((f->type == OG_FIELD_CD) == og_field_flag(f, c))
            return 1; /* on auto, or not enabled: the value is not used */
        /* fall through */
    case OG_FIELD_REAL:
    case OG_FIELD_AUTO:
    case OG_FIELD_MATERIAL: {
        og_real v = og_field_real(f, c);
        return isfinite(v) && (r->min_open ? v > r->min : v >= r->min) && v <= r->max;
    }
    case OG_FIELD_INT:
    case OG_FIELD_U8:
    case OG_FIELD_BOOL: {
        long v = og_field_int(f, c);
        return (og_num)v >= (og_num)r->min && (og_num)v <= (og_num)r->max;
    }
    case OG_FIELD_ENUM:
        return og_field_int(f, c) < (long)og_choices_count((og_choices)f->choices);
    case OG_FIELD_TEXT:
        break;
    }
    return 1;
}

/* ==== defaults ======================================================================================= */

static void put_default(const og_field *f, og_component *c)
{
    unsigned char *base = (unsigned char *)c;
    switch ((og_field_type)f->type) {
    case OG_FIELD_AUTO:
    case OG_FIELD_CD:
        base[f->aux] = (uint8_t)((f->flags & OG_FIELD_AUTO_ON) != 0);
        /* fall through */
    case OG_FIELD_REAL:
    case OG_FIELD_OPT:
        memcpy(base + f->offset, &f->def, sizeof f->def);
        break;
    case OG_FIELD_INT: {
        int v = (int)f->def;
        memcpy(base + f->offset, &v, sizeof v);
        break;
    }
    case OG_FIELD_BOOL:
    case OG_FIELD_U8:
    case OG_FIELD_ENUM:
        base[f->offset] = (uint8_t)f->def;
        break;
    case OG_FIELD_TEXT:
    case OG_FIELD_MATERIAL:
        break; /* the kind's (og_schema_defaults) */
    }
}

void og_schema_defaults(og_component *c, og_kind kind)
{
    const kind_schema *k = kind_of(kind);
    int i, n = og_schema_count(kind);
    if (!k)
        return;
    for (i = 0; i < n; i++)
        put_default(og_schema_field(kind, i), c);
    c->name = OG_BUILTIN_KIND(kind);
    c->axial_method = k->axial_method;
    c->material.type = k->material_type;
    c->material.density = k->density;
    c->material.name = k->material_name;
}
