/* A program compiled with other limits than the library it is linked to (test_abi.c): the variant
 * OG_ABI_VARIANT chooses which. Only the three checked calls are made, with structs of this
 * translation unit's sizes: anything else of the library would work on them with its own. */
#undef OG_CONFIG /* whatever limits the library was built with: the host defaults, then the variant's */
#if OG_ABI_VARIANT == 1
#define OG_MAX_COMPONENTS 50
#elif OG_ABI_VARIANT == 2
#define OG_MAX_NAME 16
#define OG_MAX_MESSAGE 96
#elif OG_ABI_VARIANT == 3
#ifdef OG_REAL_FLOAT
#undef OG_REAL_FLOAT
#else
#define OG_REAL_FLOAT
#endif
#else
#error "OG_ABI_VARIANT must be 1, 2 or 3"
#endif
#include <string.h>
#include "ogive/ogive.h"
#include "abi-test.h"

#define CALLER_(v) abi_caller_##v
#define CALLER(v) CALLER_(v)

static og_rocket rocket;
static og_layout layout;
static og_model model;
static og_sim sim;
static og_launch launch;
static struct {
    og_error err;
    unsigned char guard[256];
} e;

static int all(const void *p, size_t n, unsigned char c)
{
    const unsigned char *b = p;
    size_t i;
    for (i = 0; i < n; i++)
        if (b[i] != c)
            return 0;
    return 1;
}

void CALLER(OG_ABI_VARIANT)(abi_seen *seen)
{
    size_t n;
    memset(seen, 0, sizeof *seen);
    memset(&model, 0x77, sizeof model);
    memset(&sim, 0x77, sizeof sim);
    memset(&e, 0xa5, sizeof e);
    seen->stamp = OG_ABI_STAMP;
    seen->error_size = (unsigned long)sizeof(og_error);
    seen->compile_status = og_model_compile(&model, &rocket, -1, NULL, &e.err);
    seen->layout_status = og_model_compile_with_layout(&model, &rocket, &layout, -1, NULL, &e.err);
    seen->init_status = og_sim_init(&sim, &model, &launch, NULL, &e.err);
    seen->line = e.err.line;
    seen->column = e.err.column;
    seen->component = e.err.component;
    n = strlen(e.err.where);
    memcpy(seen->where, e.err.where, n < sizeof seen->where ? n + 1 : sizeof seen->where - 1);
    seen->message_terminated = memchr(e.err.message, 0, sizeof e.err.message) != NULL;
    if (seen->message_terminated) {
        n = strlen(e.err.message);
        memcpy(seen->message, e.err.message, n < sizeof seen->message ? n + 1 : sizeof seen->message - 1);
    }
    seen->guard_intact = all(e.guard, sizeof e.guard, 0xa5);
    seen->untouched = all(&model, sizeof model, 0x77) && all(&sim, sizeof sim, 0x77);
}
