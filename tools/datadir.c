/* The shipped data directories (see datadir.h for the lookup order). The install location is the
 * library's (og_data_dir, ogive/io.h); no path of the source or the build tree is compiled in, so an
 * installed program holds none and two builds give the same bytes. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "ogive/io.h"
#include "datadir.h"

/* the file beside a program in a build directory that names the source tree's data (see datadir.h) */
#define UNINSTALLED_FILE "ogive-datadir"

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

/* Reads the directory named by the first line of UNINSTALLED_FILE beside the running program into dir
 * (size bytes). Returns 1, or 0 when there is no such file (an installed program) or it cannot be read. */
static int uninstalled_dir(char *dir, size_t size)
{
    char exe[4096], *slash;
    FILE *f;
    size_t len;
    ssize_t n = readlink("/proc/self/exe", exe, sizeof exe);
    if (n <= 0 || (size_t)n >= sizeof exe - sizeof UNINSTALLED_FILE)
        return 0;
    exe[n] = '\0';
    slash = strrchr(exe, '/');
    if (!slash)
        return 0;
    memcpy(slash + 1, UNINSTALLED_FILE, sizeof UNINSTALLED_FILE);
    f = fopen(exe, "r");
    if (!f)
        return 0;
    if (!fgets(dir, (int)size, f)) {
        fclose(f);
        return 0;
    }
    fclose(f);
    len = strcspn(dir, "\r\n");
    dir[len] = '\0';
    return len > 0;
}

int og_shipped_dir(const char *what, char *buf, size_t size)
{
    char dir[4096];
    const char *env = getenv("OGIVE_DATADIR");
    int ok;
    if (!(env && env[0]) && uninstalled_dir(dir, sizeof dir))
        ok = found(dir, what, buf, size);
    else
        ok = found(og_data_dir(), what, buf, size); /* OGIVE_DATADIR, else the library's install location */
    if (!ok && size)
        buf[0] = '\0';
    return ok;
}
