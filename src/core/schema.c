/* The schema's tables (schema-def.h expanded into og_field rows), defaults and range checks. */
#include "num-priv.h"
#include <math.h>
#include <stddef.h>
#include <string.h>
#include "ogive/schema.h"
#include "pool-priv.h"
#include "schema-def.h"
#include "schema-priv.h"


/* ==== ranges and choices ============================================================================ */

static const og_range_def ranges[OG_RANGE_COUNT] = {
    { 0, 0, 0, OG_SCHEMA_WORDS("") },
    { (og_real)-INFINITY, (og_real)INFINITY, 0, OG_SCHEMA_WORDS("must be finite") },
    { 0, (og_real)INFINITY, 0, OG_SCHEMA_WORDS("must be 0 or more") },
    { 0, (og_real)INFINITY, 1, OG_SCHEMA_WORDS("must be positive") },
    { (og_real)(-OG_PI / 12.0 - 1e-9), (og_real)(OG_PI / 12.0 + 1e-9), 0,
      OG_SCHEMA_WORDS("must be within +-15 deg (rad)") },
    { 1, 8, 0, OG_SCHEMA_WORDS("must be 1 to 8") },
    { 1, 32, 0, OG_SCHEMA_WORDS("must be 1 to 32") },
    { 1, 64, 0, OG_SCHEMA_WORDS("must be 1 to 64") },
    { 0, 64, 0, OG_SCHEMA_WORDS("must be 0 to 64") },
    { 0, 0, 0, OG_SCHEMA_WORDS("is unknown") }, /* max: og_choices_count - 1 */
};

/* What no real rocket has, a dimension at a time (docs/bounds.md): the largest magnitude of a value.
 * Lengths 1 km (the tallest rocket flown, 121 m), distances 1000 km (altitudes), angles ten turns, masses
 * 10,000 t (the heaviest rocket flown, 5,000 t), times a day and more (100,000 s), densities 100 t/m^3
 * (osmium: 22.6), numbers without unit 10,000 (drag coefficients, scales). A value beyond its bound
 * would overflow the physics into inf (a float build holds 3.4e38, and areas and inertias are powers
 * of lengths). */
static const og_real bounds[OG_DIM_DENSITY + 1] = { 1e4f, 1e3f, 1e6f, (og_real)(20.0 * OG_PI), 1e7f, 1e5f, 1e5f };

og_real og_dimension_bound(og_dimension dimension)
{
    return bounds[(unsigned)dimension <= OG_DIM_DENSITY ? dimension : 0];
}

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
        OG_RADIUS_COUNT, OG_ANGLE_COUNT,
    };
    if ((unsigned)choices >= (unsigned)OG_CHOICES_COUNT)
        return 0;
    return counts[choices];
}

/* ==== the tables ===================================================================================== */

#define OFF(m) ((uint8_t)offsetof(og_component, m))
#if OG_WITH_FIELD_NAMES
#define ELEMENT(el) el,
#else
#define ELEMENT(el)
#endif
#define ROW(el, type, q, m, aux, range, flags, def)                                                      \
    { (og_real)(def), ELEMENT(el) OFF(m), aux, (uint8_t)((type) | OG_RANGE_##range << 4),                \
      (uint8_t)(OG_DIM_##q | (flags)) }
#define OG_R(el, label, q, m, range, flags, def) ROW(el, OG_FIELD_REAL, q, m, OFF(m), range, flags, def)
#define OG_A(el, label, q, m, flag, range, flags, def) ROW(el, OG_FIELD_AUTO, q, m, OFF(flag), range, flags, def)
#define OG_CD(el, label, m, flag, range, flags, def) ROW(el, OG_FIELD_CD, NONE, m, OFF(flag), range, flags, def)
#define OG_O(el, label, q, m, flag, range, flags) ROW(el, OG_FIELD_OPT, q, m, OFF(flag), range, flags, 0)
#define OG_B(el, label, m, flags, def) ROW(el, OG_FIELD_BOOL, NONE, m, OFF(m), NONE, flags, def)
#define OG_I(el, label, m, range, flags, def) ROW(el, OG_FIELD_INT, NONE, m, OFF(m), range, flags, def)
#define OG_U(el, label, m, range, flags, def) ROW(el, OG_FIELD_U8, NONE, m, OFF(m), range, flags, def)
#define OG_E(el, label, choices, m, range, flags, def)                                                    \
    ROW(el, OG_FIELD_ENUM, NONE, m, (uint8_t)OG_CHOICES_##choices, range, flags, def)
#define OG_T(el, label, m, flags) ROW(el, OG_FIELD_TEXT, NONE, m, OFF(m), NONE, flags, 0)
#define OG_M(el, label, m, range, flags) ROW(el, OG_FIELD_MATERIAL, DENSITY, m, OFF(m), range, flags, 0)

#define N(a) ((uint8_t)(sizeof a / sizeof a[0]))

static const og_field head_rows[] = { OG_ROWS_HEAD };
static const og_field tail_rows[] = { OG_ROWS_TAIL };

/* og_field packs its small members: the component under 256 bytes (offsets are bytes), types and ranges
 * in 4 bits, dimensions in 3 (C99 static asserts) */
typedef char og_component_fits_a_byte_offset[sizeof(og_component) <= 255 ? 1 : -1];
typedef char og_field_types_fit_4_bits[OG_FIELD_MATERIAL < 16 && OG_RANGE_COUNT <= 16 ? 1 : -1];
typedef char og_dimensions_fit_3_bits[OG_DIM_DENSITY < 8 && OG_CHOICES_COUNT <= 256 ? 1 : -1];

#define TABLE(kind, shared) static const og_field rows_##kind[] = { OG_ROWS_##kind };
OG_SCHEMA_KINDS(TABLE)
#undef TABLE
#define SHARED(name) static const og_field shared_##name[] = { OG_ROWS_##name };
OG_SCHEMA_SHARED(SHARED)
#undef SHARED

/* What components are made of by default. */
typedef struct material_default {
    og_real density;         /* kg/m^3, kg/m^2 or kg/m as type says */
    og_text_ref name;
    uint8_t type;            /* og_material_type */
} material_default;

enum { CARDBOARD, POLYSTYRENE, DELRIN, ELASTIC, RIPSTOP, POLYETHYLENE };
static const material_default materials[] = {
    { (og_real)680.0, OG_BUILTIN_CARDBOARD, OG_MATERIAL_BULK },
    { (og_real)1050.0, OG_BUILTIN_POLYSTYRENE, OG_MATERIAL_BULK },
    { (og_real)1420.0, OG_BUILTIN_DELRIN, OG_MATERIAL_BULK },
    { (og_real)0.0018, OG_BUILTIN_ELASTIC, OG_MATERIAL_LINE },
    { (og_real)0.067, OG_BUILTIN_RIPSTOP, OG_MATERIAL_SURFACE },
    { (og_real)0.025, OG_BUILTIN_POLYETHYLENE, OG_MATERIAL_SURFACE },
};

/* The tables some kinds share after their own rows. */
enum { NONE, FIN_SET, RING_HIDDEN };
static const struct {
    const og_field *rows;
    uint8_t count;
} shared[] = { { NULL, 0 }, { shared_FIN_SET, N(shared_FIN_SET) }, { shared_RING_HIDDEN, N(shared_RING_HIDDEN) } };

/* A kind: its own rows, the table it shares, which rows of the tail the editor shows, where it sits
 * and what it is made of. */
typedef struct kind_schema {
    const og_field *rows;
    uint8_t count;
    uint8_t shared;          /* index into shared[] */
    uint8_t axial_method;    /* og_axial_method */
    uint8_t material;        /* index into materials[] */
    uint16_t editor_tail;    /* bit i: the editor shows tail row i */
} kind_schema;

#define KIND(kind, shares, method, editor, material)                                                     \
    { rows_##kind, N(rows_##kind), shares, OG_AXIAL_##method, material, editor }
#define BODY (OG_TAIL_DRAG | OG_TAIL_COMMON)
#define OUTSIDE (OG_TAIL_POSITION | OG_TAIL_DRAG | OG_TAIL_COMMON)
#define INSIDE (OG_TAIL_POSITION | OG_TAIL_COMMON)
#define ASSEMBLY (OG_TAIL_POSITION | OG_TAIL_CD | (OG_TAIL_COMMON & ~OG_TAIL_MATERIAL)) /* no finish, no material */

static const kind_schema kinds[OG_KIND_COUNT] = {
    { NULL, 0, NONE, 0, CARDBOARD, 0 },            /* none */
    { NULL, 0, NONE, OG_AXIAL_TOP, CARDBOARD, 0 }, /* rocket */
    KIND(STAGE, NONE, AFTER, OG_TAIL_MASS | OG_TAIL_CG, CARDBOARD),
    KIND(NOSE_CONE, NONE, AFTER, BODY, POLYSTYRENE),
    KIND(TRANSITION, NONE, AFTER, BODY, POLYSTYRENE),
    KIND(BODY_TUBE, NONE, AFTER, BODY, CARDBOARD),
    KIND(TRAPEZOID_FINS, FIN_SET, BOTTOM, OUTSIDE, CARDBOARD),
    KIND(ELLIPTICAL_FINS, FIN_SET, BOTTOM, OUTSIDE, CARDBOARD),
    KIND(FREEFORM_FINS, FIN_SET, BOTTOM, OUTSIDE, CARDBOARD),
    KIND(TUBE_FINS, NONE, BOTTOM, OUTSIDE, CARDBOARD),
    KIND(LAUNCH_LUG, NONE, MIDDLE, OUTSIDE, CARDBOARD),
    KIND(RAIL_BUTTON, NONE, MIDDLE, OUTSIDE, DELRIN),
    KIND(INNER_TUBE, NONE, BOTTOM, INSIDE, CARDBOARD),
    KIND(TUBE_COUPLER, RING_HIDDEN, TOP, INSIDE, CARDBOARD),
    KIND(CENTERING_RING, RING_HIDDEN, TOP, INSIDE, CARDBOARD),
    KIND(BULKHEAD, RING_HIDDEN, TOP, INSIDE, CARDBOARD),
    KIND(ENGINE_BLOCK, RING_HIDDEN, TOP, INSIDE, CARDBOARD),
    KIND(MASS, NONE, TOP, OG_TAIL_POSITION | OG_TAIL_CG, CARDBOARD),
    KIND(SHOCK_CORD, NONE, TOP, INSIDE, ELASTIC),
    KIND(PARACHUTE, NONE, TOP, INSIDE, RIPSTOP),
    KIND(STREAMER, NONE, TOP, INSIDE, POLYETHYLENE),
    KIND(POD_SET, NONE, BOTTOM, ASSEMBLY, CARDBOARD),
    KIND(PARALLEL_STAGE, NONE, BOTTOM, ASSEMBLY, CARDBOARD),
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
    return k ? k->count + shared[k->shared].count : 0;
}

int og_schema_tail_count(void)
{
    return (int)N(tail_rows);
}

int og_schema_count(og_kind kind)
{
    const kind_schema *k = kind_of(kind);
    return k ? 1 + k->count + shared[k->shared].count + (int)N(tail_rows) : 0;
}

const og_field *og_schema_field(og_kind kind, int i)
{
    const kind_schema *k = kind_of(kind);
    if (!k || i < 0)
        return NULL;
    if (i == 0)
        return &head_rows[0];
    if (i <= k->count)
        return &k->rows[i - 1];
    i -= 1 + k->count;
    if (i < shared[k->shared].count)
        return &shared[k->shared].rows[i];
    i -= shared[k->shared].count;
    return i < (int)N(tail_rows) ? &tail_rows[i] : NULL;
}

const og_field *og_schema_find(og_kind kind, const char *element)
{
#if OG_WITH_FIELD_NAMES
    int i, n = og_schema_count(kind);
    for (i = 0; i < n; i++) {
        const og_field *f = og_schema_field(kind, i);
        if (!strcmp(f->element, element))
            return f;
    }
#else
    (void)kind;
    (void)element;
#endif
    return NULL;
}

int og_schema_editable(og_kind kind, int i)
{
    const kind_schema *k = kind_of(kind);
    const og_field *f = og_schema_field(kind, i);
    if (!f || (f->info & OG_FIELD_NO_EDIT))
        return 0;
    if (i <= k->count + shared[k->shared].count)
        return 1;
    return (k->editor_tail >> (i - 1 - k->count - shared[k->shared].count)) & 1u;
}

/* ==== values ========================================================================================= */

og_real og_field_real(const og_field *f, const og_component *c)
{
    og_real v;
    size_t at = f->offset;
    if (OG_FIELD_TYPE(f) == OG_FIELD_MATERIAL)
        at += offsetof(og_material, density);
    memcpy(&v, (const unsigned char *)c + at, sizeof v);
    return v;
}

long og_field_int(const og_field *f, const og_component *c)
{
    const unsigned char *p = (const unsigned char *)c + f->offset;
    if (OG_FIELD_TYPE(f) == OG_FIELD_INT) {
        int v;
        memcpy(&v, p, sizeof v);
        return v;
    }
    return *p;
}

int og_field_flag(const og_field *f, const og_component *c)
{
    if (OG_FIELD_TYPE(f) != OG_FIELD_AUTO && OG_FIELD_TYPE(f) != OG_FIELD_CD && OG_FIELD_TYPE(f) != OG_FIELD_OPT)
        return 0;
    return ((const unsigned char *)c)[f->aux] != 0;
}

int og_field_in_range(const og_field *f, const og_component *c)
{
    const og_range_def *r = og_range_get(OG_FIELD_RANGE(f));
    switch (OG_FIELD_TYPE(f)) {
    case OG_FIELD_CD:
    case OG_FIELD_OPT:
        if ((OG_FIELD_TYPE(f) == OG_FIELD_CD) == og_field_flag(f, c))
            return 1; /* on auto, or not enabled: the value is not used */
        /* fall through */
    case OG_FIELD_REAL:
    case OG_FIELD_AUTO:
    case OG_FIELD_MATERIAL: {
        og_real v = og_field_real(f, c);
        /* the physical bound holds for every real row, one of no range too (NaN is the range's to refuse) */
        if (og_fabs(v) > og_dimension_bound(OG_FIELD_DIMENSION(f)))
            return 0;
        return !r || (isfinite(v) && (r->min_open ? v > r->min : v >= r->min) && v <= r->max);
    }
    case OG_FIELD_INT:
    case OG_FIELD_U8:
    case OG_FIELD_BOOL: {
        long v = og_field_int(f, c);
        return !r || ((og_num)v >= r->min && (og_num)v <= r->max);
    }
    case OG_FIELD_ENUM:
        return !r || og_field_int(f, c) < (long)og_choices_count(OG_FIELD_CHOICES(f));
    case OG_FIELD_TEXT:
        break;
    }
    return 1;
}

/* ==== defaults ======================================================================================= */

static void put_default(const og_field *f, og_component *c)
{
    unsigned char *base = (unsigned char *)c;
    switch (OG_FIELD_TYPE(f)) {
    case OG_FIELD_AUTO:
    case OG_FIELD_CD:
        base[f->aux] = (uint8_t)((f->info & OG_FIELD_AUTO_ON) != 0);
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
    c->material.type = materials[k->material].type;
    c->material.density = materials[k->material].density;
    c->material.name = materials[k->material].name;
}
