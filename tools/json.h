/* The one JSON writer of the command line: every command's --json goes through it, so that strings
 * are escaped alike, a number that is not finite is null (never nan or inf), and keys follow one
 * scheme (docs/cli.md): lower case with underscores, and a quantity's SI unit as the last part
 * (_m, _mm, _m2, _s, _us, _ns, _kg, _kgm2, _mps, _mps2, _n, _n_s, _deg, _cal; none for a pure number). */
#ifndef OGIVE_TOOLS_JSON_H
#define OGIVE_TOOLS_JSON_H

#include <stdio.h>

#define OG_JSON_DEPTH 16

typedef struct og_json {
    FILE *out;
    int depth;
    int count[OG_JSON_DEPTH]; /* members written so far at each level */
    char close[OG_JSON_DEPTH]; /* '}' or ']' for each open level */
} og_json;

/* Starts a document on `out` (stdout when NULL). */
void og_json_start(og_json *j, FILE *out);
/* Ends it (a newline); returns 0, or -1 when the stream had an error (a full disk, a closed pipe). */
int og_json_finish(og_json *j);

/* Each takes the member's key inside an object, or NULL for an element of an array or the top level. */
void og_json_object(og_json *j, const char *key);
void og_json_array(og_json *j, const char *key);
void og_json_end(og_json *j); /* of the innermost object or array */
void og_json_string(og_json *j, const char *key, const char *value); /* NULL: null */
void og_json_number(og_json *j, const char *key, double value);      /* %.6g; not finite: null */
void og_json_number_fmt(og_json *j, const char *key, const char *fmt, double value); /* fmt: a printf double format */
void og_json_int(og_json *j, const char *key, long value);
void og_json_bool(og_json *j, const char *key, int value);
void og_json_null(og_json *j, const char *key);

#endif
