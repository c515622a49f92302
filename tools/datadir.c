/* The shipped data directories (see datadir.h). OG_DATA_DIR, OG_SOURCE_ROOT and OG_BUILD_ROOT come from
 * Meson (the root meson.build's datadir_args). */
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "datadir.h"

static int is_directory(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISDIR(st.st_mode);
}

static int found(const char *base, const char *what, char *buf, size_t size)
{
    int n = snprintf(buf, size, "%s/%s", base, what);
    return n > 0 && (size_t)n < size && is_directory(buf);
}

int og_shipped_dir(const char *what, char *buf, size_t size)
{
#if defined(OG_BUILD_ROOT) && defined(OG_SOURCE_ROOT)
    {
        char exe[4096];
        ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
        size_t root = strlen(OG_BUILD_ROOT);
        if (n > 0) {
            exe[n] = '\0';
            if (strncmp(exe, OG_BUILD_ROOT, root) == 0 && exe[root] == '/' && found(OG_SOURCE_ROOT, what, buf, size))
                return 1;
        }
    }
#endif
#ifdef OG_DATA_DIR
    if (found(OG_DATA_DIR, what, buf, size))
        return 1;
#endif
#ifdef OG_SOURCE_ROOT
    if (found(OG_SOURCE_ROOT, what, buf, size))
        return 1;
#endif
    if (size)
        buf[0] = '\0';
    return 0;
}
