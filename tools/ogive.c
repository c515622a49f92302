/* ogive: the command line. */
#include <stdio.h>
#include <string.h>
#include "ogive/ogive.h"

static int usage(FILE *out)
{
    fprintf(out, "usage: ogive COMMAND [ARGS]\n");
    return out == stderr ? 2 : 0;
}

int main(int argc, char **argv)
{
    if (argc < 2)
        return usage(stderr);
    if (!strcmp(argv[1], "--help") || !strcmp(argv[1], "help"))
        return usage(stdout);
    fprintf(stderr, "ogive: unknown command '%s'\n", argv[1]);
    return usage(stderr);
}
