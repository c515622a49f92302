/* The fuzz targets' shared failure report. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include "fuzz.h"

static og_fuzz_hook hook;

void og_fuzz_set_hook(og_fuzz_hook h)
{
    hook = h;
}

void og_fuzz_finding(const char *fmt, ...)
{
    char msg[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (hook) {
        hook(msg);
        return;
    }
    fprintf(stderr, "fuzz finding: %s\n", msg);
    abort();
}
