/* Whole-file reads with a size limit, and atomic writes. */
#ifndef _XOPEN_SOURCE
#define _XOPEN_SOURCE 700 /* realpath (X/Open, with POSIX 2008) */
#endif
#include <errno.h>
#include <stdarg.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>
#include "ogive/io.h"

static void set_where(og_error *err, const char *path)
{
    if (err)
        og_copy_str(err->where, sizeof err->where, path);
}

void og_copy_str(char *dst, size_t dst_size, const char *src)
{
    size_t n = 0;
    if (!dst || dst_size == 0)
        return;
    if (src)
        while (src[n] && n + 1 < dst_size) {
            dst[n] = src[n];
            n++;
        }
    dst[n] = '\0';
}

og_status og_error_printf(og_error *err, og_status status, const char *fmt, ...)
{
    va_list ap;
    if (!err)
        return status;
    err->status = status;
    va_start(ap, fmt);
    vsnprintf(err->message, sizeof err->message, fmt, ap);
    va_end(ap);
    return status;
}

og_status og_file_read(const char *path, size_t max_bytes, char **data, size_t *size, og_error *err)
{
    FILE *f;
    char *buf = NULL;
    size_t cap = 0, len = 0;

    og_error_clear(err);
    if (!path || !data)
        return og_error_set(err, OG_ERR_INVALID, "no file name given");
    *data = NULL;
    if (size)
        *size = 0;
    if (max_bytes == 0)
        max_bytes = (size_t)256 << 20;
    f = fopen(path, "rb");
    if (!f) {
        og_status st = errno == ENOENT ? OG_ERR_NOT_FOUND : OG_ERR_IO;
        og_error_set(err, st, "%s: cannot open: %s", path, strerror(errno));
        set_where(err, path);
        return st;
    }
    {
        /* a regular file over the limit is refused before a byte is read (a pipe or a device is
         * read up to the limit, below) */
        struct stat sb;
        if (fstat(fileno(f), &sb) == 0 && S_ISREG(sb.st_mode) && (unsigned long long)sb.st_size > max_bytes) {
            fclose(f);
            og_error_set(err, OG_ERR_RANGE, "%s: larger than the limit of %d MiB", path,
                         (int)(max_bytes >> 20) ? (int)(max_bytes >> 20) : 1);
            set_where(err, path);
            return OG_ERR_RANGE;
        }
    }
    for (;;) {
        size_t got;
        if (len + 4096 + 1 > cap) {
            size_t ncap = cap ? cap * 2 : 65536;
            char *nbuf;
            if (ncap > max_bytes + 4096 + 1)
                ncap = max_bytes + 4096 + 1;
            nbuf = realloc(buf, ncap);
            if (!nbuf) {
                free(buf);
                fclose(f);
                og_error_set(err, OG_ERR_NOMEM, "%s: out of memory", path);
                set_where(err, path);
                return OG_ERR_NOMEM;
            }
            buf = nbuf;
            cap = ncap;
        }
        got = fread(buf + len, 1, cap - len - 1, f);
        len += got;
        if (len > max_bytes) {
            free(buf);
            fclose(f);
            og_error_set(err, OG_ERR_RANGE, "%s: larger than the limit of %d MiB", path,
                         (int)(max_bytes >> 20) ? (int)(max_bytes >> 20) : 1);
            set_where(err, path);
            return OG_ERR_RANGE;
        }
        if (got == 0)
            break;
    }
    if (ferror(f)) {
        free(buf);
        fclose(f);
        og_error_set(err, OG_ERR_IO, "%s: read error", path);
        set_where(err, path);
        return OG_ERR_IO;
    }
    fclose(f);
    buf[len] = '\0';
    *data = buf;
    if (size)
        *size = len;
    return OG_OK;
}

/* Creates a new temporary file beside `dest` (its name in *tmp, to free): "<dest>.tmp-<pid>-<n>",
 * created exclusively, so two saves at once never share one. Mode 0666 less the umask, as any new
 * file; the caller gives it the old file's mode. Returns the descriptor, or -1 with errno. */
static int create_temporary(const char *dest, char **tmp)
{
    size_t len = strlen(dest) + 48;
    unsigned attempt, stamp;
    struct timespec now;
    *tmp = malloc(len);
    if (!*tmp) {
        errno = ENOMEM;
        return -1;
    }
    /* no counter kept between calls (the io layer is used from several threads): the clock's
     * nanoseconds tell two saves apart, and O_EXCL decides when they do not */
    clock_gettime(CLOCK_REALTIME, &now);
    stamp = (unsigned)now.tv_nsec;
    for (attempt = 0; attempt < 100; attempt++) {
        int fd;
        snprintf(*tmp, len, "%s.tmp-%ld-%u", dest, (long)getpid(), stamp + attempt * 7919u);
        fd = open(*tmp, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0 || errno != EEXIST)
            return fd;
    }
    return -1;
}

/* The directory part of a path ("." for none), in a new string. */
static char *directory_of(const char *path)
{
    const char *slash = strrchr(path, '/');
    size_t n = slash ? (size_t)(slash - path) : 1;
    char *d = malloc(n + 2);
    if (!d)
        return NULL;
    if (!slash)
        strcpy(d, ".");
    else if (slash == path)
        strcpy(d, "/");
    else {
        memcpy(d, path, n);
        d[n] = 0;
    }
    return d;
}

og_status og_file_write_atomic(const char *path, const void *data, size_t size, og_error *err)
{
    char *tmp = NULL, *target = NULL;
    const char *dest = path;
    struct stat old;
    int fd, have_old;
    const char *p = data;
    size_t left = size;

    og_error_clear(err);
    if (!path || (!data && size))
        return og_error_set(err, OG_ERR_INVALID, "no file name given");
    /* through a symbolic link the file it points to is replaced, and the link stays a link */
    if (lstat(path, &old) == 0 && S_ISLNK(old.st_mode) && (target = realpath(path, NULL)) != NULL)
        dest = target;
    have_old = stat(dest, &old) == 0;
    fd = create_temporary(dest, &tmp);
    if (fd < 0) {
        og_error_set(err, errno == ENOMEM ? OG_ERR_NOMEM : OG_ERR_IO,
                     "%s: cannot create a temporary file beside it: %s (the old file is untouched)", path,
                     strerror(errno));
        set_where(err, path);
        free(tmp);
        free(target);
        return err ? err->status : OG_ERR_IO;
    }
    if (have_old && S_ISREG(old.st_mode)) {
        /* the new file keeps the old one's owner (when we may) and permissions */
        if (fchown(fd, old.st_uid, old.st_gid) != 0) {
            /* not the owner: the file becomes ours, as with any editor */
        }
        (void)fchmod(fd, old.st_mode & 07777);
    }
    while (left) {
        ssize_t w = write(fd, p, left);
        if (w < 0 && errno == EINTR)
            continue;
        if (w <= 0) {
            /* 0 for a nonzero count is no progress: without this the loop would never end */
            og_error_set(err, OG_ERR_IO, "%s: write failed: %s (the old file is untouched)", path,
                         w < 0 ? strerror(errno) : "nothing written");
            goto fail;
        }
        p += w;
        left -= (size_t)w;
    }
    if (fsync(fd) != 0) {
        og_error_set(err, OG_ERR_IO, "%s: fsync failed: %s (the old file is untouched)", path, strerror(errno));
        goto fail;
    }
    if (close(fd) != 0) {
        fd = -1;
        og_error_set(err, OG_ERR_IO, "%s: close failed: %s (the old file is untouched)", path, strerror(errno));
        goto fail;
    }
    fd = -1;
    if (rename(tmp, dest) != 0) {
        og_error_set(err, OG_ERR_IO, "%s: rename failed: %s (the old file is untouched)", path, strerror(errno));
        goto fail;
    }
    {
        /* the rename itself lasts once the directory is on disk; a file system that cannot sync a
         * directory has done what it can */
        char *dir = directory_of(dest);
        int dfd = dir ? open(dir, O_RDONLY) : -1;
        if (dfd >= 0) {
            (void)fsync(dfd);
            close(dfd);
        }
        free(dir);
    }
    free(tmp);
    free(target);
    return OG_OK;
fail:
    if (fd >= 0)
        close(fd);
    unlink(tmp);
    free(tmp);
    free(target);
    set_where(err, path);
    return err ? err->status : OG_ERR_IO;
}
