/* ogive host layer: the motor database. Every motor of every .eng and .rse file in a list of
 * directories, looked up by manufacturer and designation or by digest. Not part of the core.
 *
 * The usual directories, in load order (og_motordb_add_defaults):
 *   1. the motors installed with ogive (<datadir>/ogive/motors; the source tree's motors/ when the
 *      program runs from its build directory),
 *   2. each directory of the environment variable OGIVE_MOTORS (colon-separated),
 *   3. ~/.local/share/ogive/motors, where users drop the measured curves of thrustcurve.org.
 * A name lookup prefers the motor loaded last, so a user's curve wins over a shipped one of the same
 * name. Within a directory files are read in name order (byte-wise); subdirectories are not read.
 *
 * A file that does not parse does not stop the load: its error is kept (og_motordb_error) and its
 * motors are left out. Pointers returned by the lookups stay valid until the next add or the free.
 */
#ifndef OGIVE_MOTORDB_H
#define OGIVE_MOTORDB_H

#include <stddef.h>
#include "ogive/motor.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct og_motordb og_motordb;

/* A new empty database, or NULL when out of memory. */
OG_EXPORT og_motordb *og_motordb_new(void);
OG_EXPORT void og_motordb_free(og_motordb *db);

/* Adds the motors of one file. A malformed file is returned as its error (and also kept in the list
 * of errors); its motors are not added. */
OG_EXPORT OG_CHECK_RESULT og_status og_motordb_add_file(og_motordb *db, const char *path, og_error *err);

/* Adds every *.eng and *.rse file (any letter case) of a directory. Fails only when the directory
 * cannot be read (OG_ERR_NOT_FOUND, OG_ERR_IO) or memory runs out; bad files are counted in the
 * errors. *files (if not NULL) gets the number of motor files read. */
OG_EXPORT OG_CHECK_RESULT og_status og_motordb_add_dir(og_motordb *db, const char *dir, int *files,
                                                       og_error *err);

/* Adds the usual directories (above). installed_dir is the first, or NULL; a missing installed or
 * user directory is skipped; a directory named in OGIVE_MOTORS that cannot be read is kept as an error.
 * Fails only when memory runs out. */
OG_EXPORT OG_CHECK_RESULT og_status og_motordb_add_defaults(og_motordb *db, const char *installed_dir,
                                                            og_error *err);

/* The directories added so far, in order (NULL past the end). */
OG_EXPORT const char *og_motordb_dir(const og_motordb *db, size_t index);

OG_EXPORT size_t og_motordb_count(const og_motordb *db);
OG_EXPORT size_t og_motordb_file_count(const og_motordb *db);
/* Motor index (0 .. count-1), in load order; NULL past the end. */
OG_EXPORT const og_motor *og_motordb_get(const og_motordb *db, size_t index);
/* The file motor index came from. */
OG_EXPORT const char *og_motordb_source(const og_motordb *db, size_t index);

/* Files that did not load, and why (where = the file, line, message). */
OG_EXPORT size_t og_motordb_error_count(const og_motordb *db);
OG_EXPORT const og_error *og_motordb_error(const og_motordb *db, size_t index);

/* Does the motor match this manufacturer and designation? The manufacturer is compared through
 * og_motor_manufacturer ("Estes" = "ES", "AeroTech" = "AT" = "Aerotech") and may be NULL or "" for any;
 * the designation ignores letter case and a delay suffix ("C6-5" matches C6). */
OG_EXPORT int og_motordb_matches(const og_motor *motor, const char *manufacturer, const char *designation);

/* The index of the preferred motor (the last loaded) matching manufacturer and designation, or
 * (size_t)-1. */
OG_EXPORT size_t og_motordb_find(const og_motordb *db, const char *manufacturer, const char *designation);

/* The index of the motor with this digest (32 hex digits, any case), or (size_t)-1. Several files can
 * hold the same curve (an .eng and an .rse of one measurement): the last loaded is returned. */
OG_EXPORT size_t og_motordb_find_digest(const og_motordb *db, const char *digest);

#define OG_MOTORDB_NONE ((size_t)-1)

/* ---- reading only the files a design needs ---- */

/* A motor a design asks for, as og_motordb_resolve looks it up: by digest ("" or NULL: none), then by
 * manufacturer and designation. */
typedef struct og_motordb_want {
    const char *manufacturer;
    const char *designation;
    const char *digest;
} og_motordb_want;

/* Limits the og_motordb_add_dir and og_motordb_add_defaults calls that follow (not og_motordb_add_file)
 * to the files holding a motor that one of `wants` finds by digest or by name: og_motordb_resolve then
 * finds, for those wants, the very motors it would find with every file loaded (the same files, in the
 * same order), reading far fewer. What each file holds (its motors' digests and names, or that it does
 * not load) is learnt by parsing it once and kept in the index file index_path (NULL: no index, every
 * file is parsed), with the file's size and time of last change: a file whose size or time differ is
 * parsed again, and the index is rewritten (og_file_write_atomic; a failure to write it is ignored: it
 * is a cache) when anything changed. The index also records this build's og_real and limits, and an
 * index of another build is not used. Files that do not load keep their errors as without the limit;
 * `files` still counts every motor file of the directory; og_motordb_count, og_motordb_file_count and
 * the indexed lookups see only the files kept. wants are copied; count 0 removes the limit. */
OG_EXPORT OG_CHECK_RESULT og_status og_motordb_set_wanted(og_motordb *db, const og_motordb_want *wants, size_t count,
                                                          const char *index_path, og_error *err);

#ifdef __cplusplus
}
#endif

#endif
