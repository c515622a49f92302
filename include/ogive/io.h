/* ogive host layer: reading and writing whole files safely. Not part of the core (uses the heap and
 * stdio); the parsers build on it. */
#ifndef OGIVE_IO_H
#define OGIVE_IO_H

#include <stddef.h>
#include "ogive/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Reads the whole file `path` into a new buffer (NUL-terminated, *size bytes before the NUL).
 * Refuses files larger than max_bytes (0: 256 MiB) with OG_ERR_RANGE. The caller frees *data with
 * free(). On failure fills err with the file name and the reason. */
OG_EXPORT OG_CHECK_RESULT og_status og_file_read(const char *path, size_t max_bytes, char **data, size_t *size,
                                                 og_error *err);

/* Writes `size` bytes to `path` atomically: a temporary file in the same directory, fsync, rename,
 * fsync of the directory. The new file keeps the old one's permissions (and owner, where the process
 * may set it); a new file gets 0666 less the umask. Through a symbolic link the file it points to is
 * replaced and the link stays. On failure the old file is untouched, no temporary file is left and
 * err says why (OG_ERR_IO with the system's reason). */
OG_EXPORT OG_CHECK_RESULT og_status og_file_write_atomic(const char *path, const void *data, size_t size,
                                                         og_error *err);

/* Fills err (if not NULL) with status and a printf-formatted message (truncated to fit); returns
 * status. The host layer's counterpart of og_error_set, with the whole of printf. */
#if defined(__GNUC__)
__attribute__((format(printf, 3, 4)))
#endif
OG_EXPORT og_status og_error_printf(og_error *err, og_status status, const char *fmt, ...);

/* Copies a string into a fixed field, always NUL-terminated, truncating. */
OG_EXPORT void og_copy_str(char *dst, size_t dst_size, const char *src);

#ifdef __cplusplus
}
#endif

#endif
