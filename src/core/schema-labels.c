/* The editor's labels of the schema's rows (schema-def.h expanded once more). Apart from schema.c so
 * that a firmware image that never calls og_schema_label links none of them. */
#include <stddef.h>
#include "ogive/schema.h"
#include "schema-def.h"
#include "schema-priv.h"

#define OG_R(el, label, q, m, range, flags, def) label
#define OG_A(el, label, q, m, flag, range, flags, def) label
#define OG_CD(el, label, m, flag, range, flags, def) label
#define OG_O(el, label, q, m, flag, range, flags) label
#define OG_B(el, label, m, flags, def) label
#define OG_I(el, label, m, range, flags, def) label
#define OG_U(el, label, m, range, flags, def) label
#define OG_E(el, label, choices, m, range, flags, def) label
#define OG_T(el, label, m, flags) label
#define OG_M(el, label, m, range, flags) label

static const char *const head_labels[] = { OG_ROWS_HEAD };
static const char *const tail_labels[] = { OG_ROWS_TAIL };

#define TABLE(kind) static const char *const labels_##kind[] = { OG_ROWS_##kind };
OG_SCHEMA_KINDS(TABLE)
#undef TABLE

#define ENTRY(kind) labels_##kind,
static const char *const *const kind_labels[OG_KIND_COUNT] = { NULL, NULL, OG_SCHEMA_KINDS(ENTRY) };
#undef ENTRY

const char *og_schema_label(og_kind kind, int i)
{
    int own = og_schema_own_count(kind);
    if (i < 0 || i >= og_schema_count(kind))
        return "";
    if (i == 0)
        return head_labels[0];
    if (i <= own)
        return kind_labels[kind][i - 1];
    return tail_labels[i - 1 - own];
}
