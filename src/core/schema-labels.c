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

#define TABLE(kind, shared) static const char *const labels_##kind[] = { OG_ROWS_##kind };
OG_SCHEMA_KINDS(TABLE)
#undef TABLE
#define SHARED(name) static const char *const shared_##name[] = { OG_ROWS_##name };
OG_SCHEMA_SHARED(SHARED)
#undef SHARED
static const char *const shared_NONE[] = { "" };

typedef struct kind_labels {
    const char *const *own, *const *shared;
    int count;
} kind_labels;
#define ENTRY(kind, shared) { labels_##kind, shared_##shared, (int)(sizeof labels_##kind / sizeof labels_##kind[0]) },
static const kind_labels labels[OG_KIND_COUNT] = { { NULL, NULL, 0 }, { NULL, NULL, 0 }, OG_SCHEMA_KINDS(ENTRY) };
#undef ENTRY

const char *og_schema_label(og_kind kind, int i)
{
    int own = og_schema_own_count(kind);
    if (i < 0 || i >= og_schema_count(kind))
        return "";
    if (i == 0)
        return head_labels[0];
    if (i <= labels[kind].count)
        return labels[kind].own[i - 1];
    if (i <= own)
        return labels[kind].shared[i - 1 - labels[kind].count];
    return tail_labels[i - 1 - own];
}
