/* ogive host layer: the motor database. Every motor of every .eng and .rse file and of every motor
 * database file (.ogm) in a list of directories, looked up by digest, or by manufacturer and designation.
 * Not part of the core.
 *
 * ogive ships one .ogm: motors/thrustcurve.ogm, every measured curve of thrustcurve.org's files in
 * ../shared/reference/motors (made by tools/make-motordb.c; docs/motors.md gives its format). A database's
 * header, checksum and each record's names and figures are checked when it is added (a bad one refuses
 * the file, naming its line); its records are kept as text, each made into a motor and checked as a
 * motor file's motors are on first use (og_motordb_get): a record that is no motor is then left out, its
 * error (the file, the line, the field) kept with og_motordb_error's and given by og_motordb_get_checked.
 *
 * The usual directories, in load order (og_motordb_add_defaults):
 *   1. the motors installed with ogive: og_data_dir()/motors (ogive/io.h: $OGIVE_DATADIR/motors, else
 *      <prefix>/<datadir>/ogive/motors), or the directory the caller names (the command line names
 *      the source tree's motors/ when it runs from its build directory),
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

/* The database format this ogive reads (the "# format:" line of an .ogm file). */
#define OG_MOTORDB_FORMAT 2

/* Adds a motor database (.ogm): its header, checksum and every record's names, digest and figures are
 * checked now (OG_ERR_PARSE with the line; OG_ERR_UNSUPPORTED for another format), the curves on first
 * use. Within the database, a name lookup prefers the record of the highest rank (the curve that was
 * loaded last when the database was made); every motor added after the database wins over it. */
OG_EXPORT OG_CHECK_RESULT og_status og_motordb_add_database(og_motordb *db, const char *path, og_error *err);

/* Adds every *.eng, *.rse and *.ogm file (any letter case) of a directory. Fails only when the directory
 * cannot be read (OG_ERR_NOT_FOUND, OG_ERR_IO) or memory runs out; bad files are counted in the
 * errors. *files (if not NULL) gets the number of motor files read. */
OG_EXPORT OG_CHECK_RESULT og_status og_motordb_add_dir(og_motordb *db, const char *dir, int *files,
                                                       og_error *err);

/* Adds the usual directories (above). installed_dir is the first; NULL means og_data_dir()/motors, the
 * motors installed with the library (a program installed with it needs nothing else); a missing installed or
 * user directory is skipped; a directory named in OGIVE_MOTORS that cannot be read is kept as an error.
 * Fails only when memory runs out. */
OG_EXPORT OG_CHECK_RESULT og_status og_motordb_add_defaults(og_motordb *db, const char *installed_dir,
                                                            og_error *err);

/* The directories added so far, in order (NULL past the end). */
OG_EXPORT const char *og_motordb_dir(const og_motordb *db, size_t index);

OG_EXPORT size_t og_motordb_count(const og_motordb *db);
OG_EXPORT size_t og_motordb_file_count(const og_motordb *db);
/* Motor index (0 .. count-1), in load order; NULL past the end (or out of memory: callers check). A database
 * record is parsed on its first get; gets may come from several threads at once. */
OG_EXPORT const og_motor *og_motordb_get(const og_motordb *db, size_t index);
/* As og_motordb_get; when it gives NULL, err says why (a database record that is no motor: the file, its
 * line and what is wrong; out of memory; no such index). */
OG_EXPORT const og_motor *og_motordb_get_checked(const og_motordb *db, size_t index, og_error *err);
/* The file motor index came from (for a database's motors, the .ogm). */
OG_EXPORT const char *og_motordb_source(const og_motordb *db, size_t index);
/* Where the motor's curve came from: for a database's motors the file it was made from
 * ("thrustcurve-2015/AeroTech_H669N.rse"), else og_motordb_source. */
OG_EXPORT const char *og_motordb_origin(const og_motordb *db, size_t index);
/* The manufacturer of motor index as its file writes it (NULL past the end), without parsing its curve;
 * designation, digest and diameter (m) too, where not NULL. */
OG_EXPORT const char *og_motordb_name(const og_motordb *db, size_t index, const char **designation,
                                      const char **digest, og_real *diameter);

/* Whether motor index is still sold, as the list OpenRocket ships says: 1 yes, 0 no longer, -1 not
 * known (a motor file's, or a database record that is not in the list). */
OG_EXPORT int og_motordb_available(const og_motordb *db, size_t index);
/* The other names motor index is found by, comma-separated, or NULL: OpenRocket's designation and
 * common name where they are not the record's designation ("1635K445-17A,K445" of a file's "K445"). */
OG_EXPORT const char *og_motordb_aliases(const og_motordb *db, size_t index);

/* Files that did not load, and database records that made no motor when first used, and why (where = the
 * file, line, message). */
OG_EXPORT size_t og_motordb_error_count(const og_motordb *db);
OG_EXPORT const og_error *og_motordb_error(const og_motordb *db, size_t index);

/* How a motor's names fit the ones asked for, best first. */
typedef enum og_motordb_match {
    OG_MOTORDB_MATCH_NONE = 0,
    OG_MOTORDB_MATCH_NAME = 1, /* the designation, ignoring letter case and a delay: "C6-5" is C6 */
    OG_MOTORDB_MATCH_KEY = 2,  /* the same designation once the total impulse before the class, the delay
                                * ("-17A", "-M") and punctuation are dropped: "1635K445-17A" is K445,
                                * "H128W-M" is H128W */
    OG_MOTORDB_MATCH_CORE = 3  /* the same class letter and average thrust: "M6000" is M6000ST, "K445" is
                                * 1635K445; only for one manufacturer */
} og_motordb_match;

/* Does the motor match this manufacturer and designation, and how? The manufacturer is compared through
 * og_motorfile_manufacturer ("Estes" = "ES", "AeroTech" = "AT" = "Aerotech", "Cesaroni Technology" = "CTI",
 * "Loki Research" = "Loki") and may be NULL or "" for any; a NULL or "" designation matches any. */
OG_EXPORT og_motordb_match og_motordb_matches(const og_motor *motor, const char *manufacturer,
                                              const char *designation);

/* The index of the best motor matching manufacturer and designation (the best og_motordb_match, then
 * the preferred: the last loaded, where a database's ranks order its own records, the first of
 * OpenRocket's order highest: docs/motors.md), or OG_MOTORDB_NONE; *how (if not NULL) says how it
 * matched. */
OG_EXPORT size_t og_motordb_lookup(const og_motordb *db, const char *manufacturer, const char *designation,
                                   og_motordb_match *how);

/* og_motordb_lookup without the how. */
OG_EXPORT size_t og_motordb_find(const og_motordb *db, const char *manufacturer, const char *designation);

/* The index of the motor with this digest (32 hex digits, any case), or (size_t)-1. Several files can
 * hold the same curve (an .eng and an .rse of one measurement): the last loaded is returned. */
OG_EXPORT size_t og_motordb_find_digest(const og_motordb *db, const char *digest);

#define OG_MOTORDB_NONE ((size_t)-1)

/* The motors nearest to one the database lacks: of the class letter its designation gives ("H" of
 * H669N) and, when diameter (m) is > 0, of a diameter from 3 mm under it to 0.5 mm over it (the inner
 * diameter of a mount takes its motor), ranked by how far their average thrust is from the designation's
 * number (|ln(ratio)|; another manufacturer counts 0.1 more), one per name; if no motor of the class has
 * that diameter, the narrower ones of the class (they fit with an adapter). Fills out with up to max
 * indices, best first; returns how many. 0 when the designation gives no class. */
OG_EXPORT size_t og_motordb_nearest(const og_motordb *db, const char *manufacturer, const char *designation,
                                    og_real diameter, size_t *out, size_t max);

/* What og_motordb_resolve does with a motor it does not find. */
typedef enum og_motordb_fallback {
    OG_MOTORDB_FALLBACK_NONE = 0, /* OG_ERR_NOT_FOUND, naming the nearest motors (the default) */
    OG_MOTORDB_FALLBACK_NEAREST   /* flies the first of og_motordb_nearest, saying so in the note */
} og_motordb_fallback;

OG_EXPORT void og_motordb_set_fallback(og_motordb *db, og_motordb_fallback fallback);
OG_EXPORT og_motordb_fallback og_motordb_get_fallback(const og_motordb *db);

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
