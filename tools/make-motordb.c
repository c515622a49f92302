/* ogive-make-motordb: writes the motor database that ships with ogive (motors/thrustcurve.ogm) from
 * directories of .eng and .rse files, parsed by ogive's own parsers, and from the motor list OpenRocket
 * ships (a .jsonl file of one motor a line, as ../shared/oracle/openrocket/motors.sh dumps it):
 *
 *     build/tools/ogive-make-motordb -o motors/thrustcurve.ogm \
 *         ../shared/reference/motors/openrocket-2025/thrustcurves.jsonl \
 *         ../shared/reference/motors/thrustcurve-2010 ../shared/reference/motors/thrustcurve-2015
 *
 * The sources are read in the order given, a directory's files in name order, as a motor database reads
 * them. A .jsonl line gives a motor's names, sizes, delays, availability and curve; its digest is the one
 * OpenRocket stored (what .ork files name the motor by), its masses the first and last of its mass column
 * (OpenRocket's mass at each point is the impulse-proportional burn that ogive computes), its CG curve
 * only where the CG is not at half the length. One record per distinct motor: the same curve (digest) under the same manufacturer (through
 * its aliases) and designation is one record, however many files hold it; the same designation with
 * another curve is another record. A record's rank orders name lookups (the highest is found): a motor
 * of OpenRocket's list ranks by its place in the order OpenRocket's database finds motors (its sets in
 * the order of their first lines, each set by designation, then more curve points, then a longer
 * description; place_orlines), the first highest, so that a design naming a motor without its digest
 * flies the motor OpenRocket takes for it; every motor of the list outranks the files' motors it lacks,
 * which rank by the load position of the last file that held them (the last loaded). Numbers are written as the shortest decimal that reads back to the same double, so a
 * motor read from the database is bit for bit the motor read from its file; the tool checks that by
 * reading its output back. The format is in docs/motors.md. Build with -Dreal=double (the default). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <zlib.h>
#include "ogive/io.h"
#include "ogive/motordb.h"
#include "ogive/motorfile.h"

typedef struct record {
    const og_motor *motor; /* the last motor with this key */
    size_t rank;
    og_motor_type type;
    int available;         /* OpenRocket's list: 1 still sold, 0 no longer; -1 not in it */
    char aliases[4 * OG_MAX_NAME]; /* the other names OpenRocket lists it by, comma-separated */
    char origin[64];
    int from_list;         /* the motor is one of a .jsonl's (its delays may be merged) */
    long or_pos;           /* the first place of its curve and name in OpenRocket's order, or -1 */
    int dropped;           /* a list's motor that a file's motor of the same curve and maker took in */
    char key[3 * OG_MAX_NAME];
} record;

/* One motor of the sources, in load order. */
typedef struct item {
    const og_motor *motor;
    char origin[64];
    int available; /* -1: a file's motor */
    char alias[OG_MAX_NAME]; /* a list's: the common name, where it is not the designation */
    long line;     /* a list's: its index in orlines, else -1 */
} item;

/* What OpenRocket's motor database makes of one line of its list: the figures by which it groups the
 * lines into sets and orders each set, which decide the motor it finds for a name (its file loader takes
 * the first match in that order when a design names a motor without its digest). */
typedef struct orline {
    char manufacturer[OG_MAX_NAME], designation[OG_MAX_NAME], common[OG_MAX_NAME];
    char digest[OG_MOTOR_DIGEST_SIZE], caseinfo[OG_MAX_NAME];
    int has_case;   /* the list gives a case (null: none) */
    char type;      /* S, R, H or U (unknown) */
    double diameter, length;
    int samples;    /* the curve's points */
    long text_len;  /* the description's length in UTF-16 units (Java's String.length) */
    char *text;     /* the description with each run of white space one space, trimmed */
    long pos;       /* its place in OpenRocket's order, or -1 (taken in by another line of its set) */
} orline;

static orline *orlines;
static size_t orline_count, orline_cap;

static int same_name(const char *a, const char *b)
{
    for (; *a && *b; a++, b++)
        if ((*a >= 'a' && *a <= 'z' ? *a - 32 : *a) != (*b >= 'a' && *b <= 'z' ? *b - 32 : *b))
            return 0;
    return !*a && !*b;
}

/* Adds a name to a record's aliases unless the record has it already (or it does not fit). */
static void add_alias(record *r, const char *name)
{
    const char *p = r->aliases;
    size_t n = strlen(r->aliases), k = strlen(name);
    if (!*name || strchr(name, ',') || strchr(name, '\t') || same_name(name, r->motor->designation))
        return;
    while (*p) {
        const char *comma = strchr(p, ',');
        size_t len = comma ? (size_t)(comma - p) : strlen(p);
        char piece[OG_MAX_NAME];
        if (len < sizeof piece) {
            memcpy(piece, p, len);
            piece[len] = '\0';
            if (same_name(piece, name))
                return;
        }
        p += len + (comma ? 1 : 0);
    }
    if (k >= OG_MAX_NAME || n + k + 2 > sizeof r->aliases)
        return;
    if (n)
        r->aliases[n++] = ',';
    memcpy(r->aliases + n, name, k + 1);
}

/* digest, then the canonical manufacturer, then the designation in upper case */
static void make_key(const og_motor *m, char *key, size_t size)
{
    size_t n;
    char designation[OG_MAX_NAME];
    for (n = 0; m->designation[n] && n + 1 < sizeof designation; n++)
        designation[n] = (char)(m->designation[n] >= 'a' && m->designation[n] <= 'z' ? m->designation[n] - 32
                                                                                     : m->designation[n]);
    designation[n] = '\0';
    snprintf(key, size, "%s\t%s\t%s", m->digest, og_motorfile_manufacturer(m->manufacturer, NULL), designation);
}

static int compare_records(const void *a, const void *b)
{
    return strcmp(((const record *)a)->key, ((const record *)b)->key);
}

/* ---- numbers ---- */

/* The shortest %.*g that strtod reads back to v. */
static void put_number(char **buf, size_t *len, size_t *cap, double v)
{
    char text[40];
    int p;
    for (p = 1; p <= 17; p++) {
        snprintf(text, sizeof text, "%.*g", p, v);
        if (strtod(text, NULL) == v)
            break;
    }
    if (*len + 48 > *cap) {
        *cap = *cap * 2 + 4096;
        *buf = realloc(*buf, *cap);
        if (!*buf) {
            fprintf(stderr, "ogive-make-motordb: out of memory\n");
            exit(1);
        }
    }
    *len += (size_t)snprintf(*buf + *len, *cap - *len, "%s", text);
}

static void put_text(char **buf, size_t *len, size_t *cap, const char *s)
{
    size_t n = strlen(s);
    if (*len + n + 8 > *cap) {
        *cap = *cap * 2 + n + 4096;
        *buf = realloc(*buf, *cap);
        if (!*buf) {
            fprintf(stderr, "ogive-make-motordb: out of memory\n");
            exit(1);
        }
    }
    memcpy(*buf + *len, s, n + 1);
    *len += n;
}

/* A delay as og_io_delays reads it: no exponent. */
static void put_delay(char **buf, size_t *len, size_t *cap, double v)
{
    char text[64];
    int p;
    for (p = 0; p <= 17; p++) {
        snprintf(text, sizeof text, "%.*f", p, v);
        if (strtod(text, NULL) == v)
            break;
    }
    put_text(buf, len, cap, text);
}

/* A curve that starts with two points at time 0 gets a third in front, which og_motor_finish drops
 * again when the database is read (it drops the first of two leading zero times, once). */
static void put_list(char **buf, size_t *len, size_t *cap, const og_real *v, int n, int lead)
{
    int i;
    if (lead) {
        put_number(buf, len, cap, (double)v[0]);
        put_text(buf, len, cap, " ");
    }
    for (i = 0; i < n; i++) {
        if (i)
            put_text(buf, len, cap, " ");
        put_number(buf, len, cap, (double)v[i]);
    }
}

static int plain(const char *s)
{
    return *s && !strchr(s, '\t') && !strchr(s, '\n') && !strchr(s, '\r');
}

/* The last two parts of a path: "thrustcurve-2015/AeroTech_H669N.rse". */
static const char *origin_of(const char *path)
{
    const char *end = path + strlen(path), *p = end;
    int slashes = 0;
    while (p > path) {
        p--;
        if (*p == '/' && ++slashes == 2)
            return p + 1;
    }
    return path;
}

/* ---- OpenRocket's motor list (.jsonl) ---- */

/* A line of the list: one flat JSON object whose values are strings, numbers, booleans or arrays of
 * numbers and strings. The reader takes just that, and says where a line is not. */
typedef struct jvalue {
    const char *key, *start; /* the key (in the line, unescaped in place) and the value's text */
    size_t key_len, len;
} jvalue;

static const char *skip_space(const char *p)
{
    while (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n')
        p++;
    return p;
}

/* The end of the JSON string that starts at p (at its opening quote), or NULL. */
static const char *string_end(const char *p)
{
    for (p++; *p && *p != '"'; p++)
        if (*p == '\\' && !*++p)
            return NULL;
    return *p == '"' ? p + 1 : NULL;
}

/* The end of the value that starts at p (a string, a number or word, or an array of those), or NULL. */
static const char *value_end(const char *p)
{
    if (*p == '"')
        return string_end(p);
    if (*p == '[') {
        p = skip_space(p + 1);
        if (*p == ']')
            return p + 1;
        for (;;) {
            if (*p == '[' || !(p = value_end(p)))
                return NULL;
            p = skip_space(p);
            if (*p == ']')
                return p + 1;
            if (*p != ',')
                return NULL;
            p = skip_space(p + 1);
        }
    }
    while (*p && *p != ',' && *p != '}' && *p != ']' && *p != ' ')
        p++;
    return p;
}

/* Splits a line into its key-value pairs; the count, or -1 if it is not such an object. */
static int split_object(const char *line, jvalue *v, int max)
{
    const char *p = skip_space(line), *end;
    int n = 0;
    if (*p++ != '{')
        return -1;
    p = skip_space(p);
    if (*p == '}')
        return 0;
    for (;;) {
        if (*p != '"' || !(end = string_end(p)) || n == max)
            return -1;
        v[n].key = p + 1;
        v[n].key_len = (size_t)(end - p - 2);
        p = skip_space(end);
        if (*p++ != ':')
            return -1;
        p = skip_space(p);
        if (!(end = value_end(p)) || end == p)
            return -1;
        v[n].start = p;
        v[n].len = (size_t)(end - p);
        n++;
        p = skip_space(end);
        if (*p == '}')
            return n;
        if (*p++ != ',')
            return -1;
        p = skip_space(p);
    }
}

static const jvalue *field(const jvalue *v, int n, const char *key)
{
    int i;
    for (i = 0; i < n; i++)
        if (v[i].key_len == strlen(key) && !memcmp(v[i].key, key, v[i].key_len))
            return &v[i];
    return NULL;
}

/* A string value, its escapes read (a \u escape of a control character or beyond ASCII, which no name
 * here has, makes a '?'); 0 if it is not a string or does not fit. */
static int jstring(const jvalue *v, char *out, size_t size)
{
    const char *p, *end;
    size_t n = 0;
    if (!v || v->start[0] != '"')
        return 0;
    end = v->start + v->len - 1;
    for (p = v->start + 1; p < end; p++) {
        char c = *p;
        if (c == '\\') {
            c = *++p;
            if (c == 'u') {
                unsigned long code = strtoul((char[5]){p[1], p[2], p[3], p[4], 0}, NULL, 16);
                c = code >= 32 && code < 127 ? (char)code : '?';
                p += 4;
            } else if (c == 'n' || c == 't' || c == 'r' || c == 'b' || c == 'f')
                c = ' ';
        }
        if (n + 1 >= size)
            return 0;
        out[n++] = c;
    }
    out[n] = '\0';
    return 1;
}

static int jnumber(const jvalue *v, double *out)
{
    char text[64], *end;
    if (!v || v->len == 0 || v->len >= sizeof text)
        return 0;
    memcpy(text, v->start, v->len);
    text[v->len] = '\0';
    *out = strtod(text, &end);
    return *end == '\0' && isfinite(*out);
}

/* An array of numbers (a string item, as "P" in the delays, gives NAN); its length, or -1. */
static int jarray(const jvalue *v, double *out, int max)
{
    const char *p, *end;
    int n = 0;
    if (!v || v->start[0] != '[')
        return -1;
    end = v->start + v->len - 1;
    p = skip_space(v->start + 1);
    while (p < end) {
        const char *stop = value_end(p);
        jvalue item;
        if (!stop || n == max)
            return -1;
        item.start = p;
        item.len = (size_t)(stop - p);
        if (*p == '"')
            out[n] = NAN;
        else if (!jnumber(&item, &out[n]))
            return -1;
        n++;
        p = skip_space(stop);
        if (*p == ',')
            p = skip_space(p + 1);
    }
    return n;
}

/* A JSON string as OpenRocket's motor set compares descriptions: each run of white space one space,
 * the ends trimmed (an escape other than of white space is kept as written, which compares alike);
 * *units is its length in UTF-16 units, as Java counts it. NULL when out of memory or not a string. */
static char *jtext(const jvalue *v, long *units)
{
    const char *p, *end;
    char *out, *o;
    int space = 0;
    *units = 0;
    if (!v || v->start[0] != '"' || !(out = malloc(v->len + 1)))
        return NULL;
    o = out;
    end = v->start + v->len - 1;
    for (p = v->start + 1; p < end; p++) {
        unsigned char c = (unsigned char)*p;
        const char *from = p;
        int white = 0;
        if (c == '\\') {
            char e = *++p;
            if (e == 'u' && p + 4 < end) {
                unsigned long code = strtoul((char[5]){p[1], p[2], p[3], p[4], 0}, NULL, 16);
                white = code == ' ' || (code >= 9 && code <= 13);
                p += 4;
            } else
                white = e == 'n' || e == 't' || e == 'r' || e == 'f';
            (*units)++;
        } else {
            white = c == ' ' || (c >= 9 && c <= 13);
            if (c < 0x80 || (c >= 0xC0 && c < 0xF0))
                (*units)++;
            else if (c >= 0xF0)
                *units += 2; /* outside the basic plane: a surrogate pair */
        }
        if (white) {
            space = 1;
            continue;
        }
        if (space && o > out)
            *o++ = ' ';
        space = 0;
        memcpy(o, from, (size_t)(p - from + 1));
        o += p - from + 1;
    }
    *o = '\0';
    return out;
}

/* Keeps what OpenRocket's database takes from one line of the list (its fields v[0..n), its curve's
 * points); 0 when the line lacks it. */
static int keep_orline(const jvalue *v, int n, int points)
{
    char type[16];
    const jvalue *c;
    orline *o;
    if (orline_count == orline_cap) {
        orline_cap = orline_cap * 2 + 1024;
        if (!(orlines = realloc(orlines, orline_cap * sizeof *orlines))) {
            fprintf(stderr, "ogive-make-motordb: out of memory\n");
            exit(1);
        }
    }
    o = &orlines[orline_count];
    memset(o, 0, sizeof *o);
    c = field(v, n, "case");
    if (n < 0 || !jstring(field(v, n, "manufacturer"), o->manufacturer, sizeof o->manufacturer) ||
        !jstring(field(v, n, "designation"), o->designation, sizeof o->designation) ||
        !jstring(field(v, n, "common_name"), o->common, sizeof o->common) ||
        !jstring(field(v, n, "digest"), o->digest, sizeof o->digest) ||
        !jstring(field(v, n, "type"), type, sizeof type) || !jnumber(field(v, n, "diameter_m"), &o->diameter) ||
        !jnumber(field(v, n, "length_m"), &o->length) || !c ||
        !(o->text = jtext(field(v, n, "description"), &o->text_len)))
        return 0;
    o->samples = points;
    o->has_case = c->start[0] == '"';
    if (o->has_case && !jstring(c, o->caseinfo, sizeof o->caseinfo))
        return 0;
    o->type = type[0] == 'S' || type[0] == 'R' || type[0] == 'H' ? type[0] : 'U';
    o->pos = -1;
    orline_count++;
    return 1;
}

/* Java's MathUtil.equals as OpenRocket's motor sets compare sizes: within a relative 1e-8. */
static int same_size(double a, double b)
{
    return fabs(b) < 0.5e-8 ? fabs(a) < 0.5e-8 : fabs(a - b) < 1e-8 * fabs(b);
}

/* Does the line belong to the set whose first line is f, of type *type (as OpenRocket's
 * ThrustCurveMotorSet.matches decides)? */
static int set_takes(const orline *f, char type, const orline *o)
{
    return !strcmp(f->manufacturer, o->manufacturer) && same_size(f->diameter, o->diameter) &&
           same_size(f->length, o->length) && (type == 'U' || o->type == 'U' || type == o->type) &&
           same_name(f->designation, o->designation) && same_name(f->common, o->common) &&
           (!f->has_case || (o->has_case && same_name(f->caseinfo, o->caseinfo)));
}

/* A set's order: the designation (as Java compares strings), then more points, then a longer
 * description; lines alike so keep their order. */
static int set_before(const orline *a, const orline *b)
{
    int d = strcmp(a->designation, b->designation);
    if (d)
        return d < 0;
    if (a->samples != b->samples)
        return a->samples > b->samples;
    return a->text_len > b->text_len;
}

/* Places every line of the list in the order OpenRocket's database finds them: its sets in the order
 * their first lines come, each set's lines by set_before; a line of the same digest and designation
 * as one of its set already there is taken in by it, unless both have descriptions and they differ
 * (then both stay), and replaces it where that one has none. Returns the number placed. */
static long place_orlines(void)
{
    typedef struct orset {
        size_t *lines;
        size_t count, cap;
        char type;
    } orset;
    orset *sets = NULL;
    size_t set_count = 0, set_cap = 0, i, k;
    long pos = 0;
    for (i = 0; i < orline_count; i++) {
        orline *o = &orlines[i];
        orset *set = NULL;
        int dropped = 0;
        for (k = set_count; k-- > 0 && !set;) /* from the last, as OpenRocket looks */
            if (set_takes(&orlines[sets[k].lines[0]], sets[k].type, o))
                set = &sets[k];
        if (!set) {
            if (set_count == set_cap) {
                set_cap = set_cap * 2 + 256;
                if (!(sets = realloc(sets, set_cap * sizeof *sets))) {
                    fprintf(stderr, "ogive-make-motordb: out of memory\n");
                    exit(1);
                }
            }
            set = &sets[set_count++];
            memset(set, 0, sizeof *set);
            set->type = 'U';
        }
        if (set->type == 'U')
            set->type = o->type;
        for (k = 0; k < set->count && !dropped; k++) {
            orline *old = &orlines[set->lines[k]];
            if (strcmp(old->digest, o->digest) || strcmp(old->designation, o->designation))
                continue;
            if (!o->text[0] || !strcmp(o->text, old->text))
                dropped = 1;
            else if (!old->text[0]) {
                set->lines[k] = i;
                dropped = 1;
            }
        }
        if (dropped)
            continue;
        if (set->count == set->cap) {
            set->cap = set->cap * 2 + 4;
            if (!(set->lines = realloc(set->lines, set->cap * sizeof *set->lines))) {
                fprintf(stderr, "ogive-make-motordb: out of memory\n");
                exit(1);
            }
        }
        k = set->count++;
        while (k > 0 && set_before(o, &orlines[set->lines[k - 1]])) { /* a stable insertion */
            set->lines[k] = set->lines[k - 1];
            k--;
        }
        set->lines[k] = i;
    }
    for (k = 0; k < set_count; k++) {
        for (i = 0; i < sets[k].count; i++)
            orlines[sets[k].lines[i]].pos = pos++;
        free(sets[k].lines);
    }
    free(sets);
    return pos;
}

/* Builds the motor of one line of OpenRocket's list (its fields v[0..n), n < 0 when it is not an
 * object). */
static int list_motor(const jvalue *v, int n, og_motor *m, int *available, char *alias, og_error *err)
{
    int points, i, delays;
    char manufacturer[OG_MAX_NAME], designation[OG_MAX_NAME], common[OG_MAX_NAME], type[16], digest[64];
    static double t[OG_MAX_CURVE_POINTS + 1], f[OG_MAX_CURVE_POINTS + 1], mass[OG_MAX_CURVE_POINTS + 1],
        cg[OG_MAX_CURVE_POINTS + 1];
    double d[OG_MAX_MOTOR_DELAYS + 8], diameter, length;
    const jvalue *av;
    og_motor_init(m);
    if (n < 0)
        return og_error_set(err, OG_ERR_PARSE, "not a JSON object of strings, numbers and arrays") != OG_OK;
    if (!jstring(field(v, n, "digest"), digest, sizeof digest) || strlen(digest) != OG_MOTOR_DIGEST_SIZE - 1 ||
        !jstring(field(v, n, "manufacturer"), manufacturer, sizeof manufacturer) ||
        !jstring(field(v, n, "designation"), designation, sizeof designation) ||
        !jstring(field(v, n, "common_name"), common, sizeof common) ||
        !jstring(field(v, n, "type"), type, sizeof type) || !jnumber(field(v, n, "diameter_m"), &diameter) ||
        !jnumber(field(v, n, "length_m"), &length) || !(av = field(v, n, "available")))
        return og_error_set(err, OG_ERR_PARSE, "a digest, name, type, size or availability is missing") != OG_OK;
    points = jarray(field(v, n, "time_s"), t, OG_MAX_CURVE_POINTS + 1);
    if (points < 2 || points > OG_MAX_CURVE_POINTS || jarray(field(v, n, "thrust_n"), f, points + 1) != points ||
        jarray(field(v, n, "mass_kg"), mass, points + 1) != points ||
        jarray(field(v, n, "cg_m"), cg, points + 1) != points)
        return og_error_set(err, OG_ERR_PARSE, "the curve's columns are not of one length (2 to %d points)",
                            OG_MAX_CURVE_POINTS) != OG_OK;
    delays = jarray(field(v, n, "delays"), d, OG_MAX_MOTOR_DELAYS + 8);
    if (delays < 0)
        return og_error_set(err, OG_ERR_PARSE, "the delays are not a list") != OG_OK;
    *available = av->len == 4 && !memcmp(av->start, "true", 4);
    alias[0] = '\0';
    if (common[0] && !same_name(designation, common))
        snprintf(alias, OG_MAX_NAME, "%s", common);
    if (og_motor_set_names(m, manufacturer, designation, err) != OG_OK)
        return 1;
    m->type = !strcmp(type, "SINGLE") ? OG_MOTOR_TYPE_SINGLE_USE
              : !strcmp(type, "RELOAD") ? OG_MOTOR_TYPE_RELOAD
              : !strcmp(type, "HYBRID") ? OG_MOTOR_TYPE_HYBRID
                                        : OG_MOTOR_TYPE_UNKNOWN;
    m->diameter = (og_real)diameter;
    m->length = (og_real)length;
    for (i = 0; i < delays; i++) {
        og_real delay = isnan(d[i]) ? OG_MOTOR_PLUGGED : (og_real)d[i];
        int k, seen = 0;
        for (k = 0; k < m->delay_count; k++)
            seen |= m->delays[k] == delay;
        if (!seen && og_motor_add_delay(m, delay, err) != OG_OK)
            return 1;
    }
    if (og_motor_set_masses(m, (og_real)(mass[0] - mass[points - 1]), (og_real)mass[0], err) != OG_OK)
        return 1;
    for (i = 0; i < points; i++) {
        if (og_motor_add_point(m, (og_real)t[i], (og_real)f[i], err) != OG_OK)
            return 1;
        m->cg[i] = (og_real)cg[i];
        if (fabs(cg[i] - length / 2) > 1e-12)
            m->has_cg_curve = 1;
    }
    if (og_motor_finish(m, err) != OG_OK)
        return 1;
    if (m->point_count != points)
        return og_error_set(err, OG_ERR_PARSE, "the curve needs a clean-up (%d points of %d kept)", m->point_count,
                            points) != OG_OK;
    snprintf(m->digest, sizeof m->digest, "%s", digest);
    return 0;
}

/* Reads OpenRocket's list into items; the number of lines, or -1 (with the reason printed). */
static long add_list(const char *path, item **items, size_t *count, size_t *capacity, long *computed_same)
{
    FILE *in = fopen(path, "r");
    static char line[1 << 16];
    long n = 0;
    if (!in) {
        fprintf(stderr, "ogive-make-motordb: %s: cannot read it\n", path);
        return -1;
    }
    while (fgets(line, sizeof line, in)) {
        og_motor *m;
        og_error err;
        item *it;
        jvalue v[40];
        int nv;
        char digest[OG_MOTOR_DIGEST_SIZE];
        n++;
        if (!strchr(line, '\n') && !feof(in)) {
            fprintf(stderr, "ogive-make-motordb: %s:%ld: a line over %lu bytes\n", path, n, (unsigned long)sizeof line);
            fclose(in);
            return -1;
        }
        if (*count == *capacity) {
            *capacity = *capacity * 2 + 1024;
            if (!(*items = realloc(*items, *capacity * sizeof **items))) {
                fprintf(stderr, "ogive-make-motordb: out of memory\n");
                exit(1);
            }
        }
        it = &(*items)[*count];
        if (!(m = malloc(sizeof *m))) {
            fprintf(stderr, "ogive-make-motordb: out of memory\n");
            exit(1);
        }
        og_error_clear(&err);
        nv = split_object(line, v, 40);
        if (list_motor(v, nv, m, &it->available, it->alias, &err)) {
            fprintf(stderr, "ogive-make-motordb: %s:%ld: %s\n", path, n, err.message);
            free(m);
            fclose(in);
            return -1;
        }
        /* the digest ogive computes from the figures agrees with OpenRocket's where the list holds all
         * that went into it (counted for the summary) */
        og_motorfile_digest(m, digest);
        *computed_same += !strcmp(digest, m->digest);
        if (!keep_orline(v, nv, m->point_count)) {
            fprintf(stderr, "ogive-make-motordb: %s:%ld: no description or case to order it by\n", path, n);
            fclose(in);
            return -1;
        }
        it->line = (long)orline_count - 1;
        it->motor = m;
        snprintf(it->origin, sizeof it->origin, "%s:%ld", origin_of(path), n);
        (*count)++;
    }
    fclose(in);
    return n;
}

static int is_list(const char *path)
{
    size_t n = strlen(path);
    return n > 6 && !strcmp(path + n - 6, ".jsonl");
}

static void put_record(char **buf, size_t *len, size_t *cap, const record *r)
{
    const og_motor *m = r->motor;
    int i, lead = m->point_count >= 2 && m->time[0] == 0 && m->time[1] == 0;
    put_text(buf, len, cap, m->digest);
    put_text(buf, len, cap, "\t");
    put_number(buf, len, cap, (double)r->rank);
    put_text(buf, len, cap, "\t");
    put_text(buf, len, cap, m->manufacturer);
    put_text(buf, len, cap, "\t");
    put_text(buf, len, cap, m->designation);
    put_text(buf, len, cap, "\t");
    put_text(buf, len, cap, og_motorfile_type_str(r->type));
    put_text(buf, len, cap, "\t");
    put_number(buf, len, cap, (double)m->diameter);
    put_text(buf, len, cap, "\t");
    put_number(buf, len, cap, (double)m->length);
    put_text(buf, len, cap, "\t");
    if (!m->delay_count)
        put_text(buf, len, cap, "-");
    for (i = 0; i < m->delay_count; i++) {
        if (i)
            put_text(buf, len, cap, ",");
        if (m->delays[i] == OG_MOTOR_PLUGGED)
            put_text(buf, len, cap, "P");
        else
            put_delay(buf, len, cap, (double)m->delays[i]);
    }
    put_text(buf, len, cap, "\t");
    put_number(buf, len, cap, (double)m->propellant_mass);
    put_text(buf, len, cap, "\t");
    put_number(buf, len, cap, (double)m->total_mass);
    put_text(buf, len, cap, "\t");
    put_number(buf, len, cap, (double)og_motor_total_impulse(m));
    put_text(buf, len, cap, "\t");
    put_number(buf, len, cap, (double)og_motor_burn_time(m));
    put_text(buf, len, cap, "\t");
    put_list(buf, len, cap, m->time, m->point_count, lead);
    put_text(buf, len, cap, "\t");
    put_list(buf, len, cap, m->thrust, m->point_count, lead);
    put_text(buf, len, cap, "\t");
    if (m->has_mass_curve)
        put_list(buf, len, cap, m->mass, m->point_count, lead);
    else
        put_text(buf, len, cap, "-");
    put_text(buf, len, cap, "\t");
    if (m->has_cg_curve)
        put_list(buf, len, cap, m->cg, m->point_count, lead);
    else
        put_text(buf, len, cap, "-");
    put_text(buf, len, cap, "\t");
    put_text(buf, len, cap, r->origin);
    put_text(buf, len, cap, "\t");
    put_text(buf, len, cap, r->available < 0 ? "-" : r->available ? "yes" : "no");
    put_text(buf, len, cap, "\t");
    put_text(buf, len, cap, r->aliases[0] ? r->aliases : "-");
    put_text(buf, len, cap, "\n");
}

/* Is b (read from the database) bit for bit the motor a (read from its file)? */
static int same_motor(const og_motor *a, const og_motor *b)
{
    int i;
    if (strcmp(a->manufacturer, b->manufacturer) || strcmp(a->designation, b->designation) ||
        strcmp(a->digest, b->digest) || a->diameter != b->diameter || a->length != b->length ||
        a->propellant_mass != b->propellant_mass || a->total_mass != b->total_mass ||
        a->point_count != b->point_count || a->delay_count != b->delay_count ||
        a->has_mass_curve != b->has_mass_curve || a->has_cg_curve != b->has_cg_curve ||
        a->total_impulse != b->total_impulse)
        return 0;
    for (i = 0; i < a->delay_count; i++)
        if (a->delays[i] != b->delays[i])
            return 0;
    for (i = 0; i < a->point_count; i++)
        if (a->time[i] != b->time[i] || a->thrust[i] != b->thrust[i] || a->mass[i] != b->mass[i] ||
            (a->has_cg_curve && a->cg[i] != b->cg[i]))
            return 0;
    return 1;
}

static int usage(void)
{
    fprintf(stderr, "usage: ogive-make-motordb [--date YYYY-MM-DD] [--openrocket-order OUT.tsv] -o OUT.ogm SOURCE...\n"
                    "Writes the motor database of every .eng and .rse file of the directories and every motor of\n"
                    "the .jsonl lists (OpenRocket's, as motors.sh dumps it) given (docs/motors.md); with\n"
                    "--openrocket-order, also the lists' motors in the order OpenRocket's database finds them\n"
                    "(digest, manufacturer, designation; a line each).\n");
    return 2;
}

static void grow_items(item **items, size_t count, size_t *capacity)
{
    if (count < *capacity)
        return;
    *capacity = *capacity * 2 + 1024;
    if (!(*items = realloc(*items, *capacity * sizeof **items))) {
        fprintf(stderr, "ogive-make-motordb: out of memory\n");
        exit(1);
    }
}

int main(int argc, char **argv)
{
    const char *out = NULL, *date = NULL, *order_out = NULL;
    long placed;
    const char *dirs[16];
    long files[16], computed_same = 0;
    int ndirs = 0, i, bad = 0;
    og_motordb *db;
    og_error err;
    record *recs;
    item *items = NULL;
    size_t n, k, count = 0, len = 0, cap = 0, hlen = 0, hcap = 0, item_count = 0, item_cap = 0, listed = 0;
    char *buf = NULL, *head = NULL, line[1024], today[16];

    if (OG_REAL_IS_FLOAT) {
        fprintf(stderr, "ogive-make-motordb: build with -Dreal=double: the database holds double figures\n");
        return 1;
    }
    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "-o") && i + 1 < argc)
            out = argv[++i];
        else if (!strcmp(argv[i], "--date") && i + 1 < argc)
            date = argv[++i];
        else if (!strcmp(argv[i], "--openrocket-order") && i + 1 < argc)
            order_out = argv[++i];
        else if (argv[i][0] == '-' || ndirs == 16)
            return usage();
        else
            dirs[ndirs++] = argv[i];
    }
    if (!out || !ndirs)
        return usage();
    if (!date) {
        time_t now = time(NULL);
        strftime(today, sizeof today, "%Y-%m-%d", gmtime(&now));
        date = today;
    }

    /* every motor of the sources, in load order */
    db = og_motordb_new();
    if (!db)
        return 1;
    for (i = 0; i < ndirs; i++) {
        size_t before = og_motordb_count(db);
        if (is_list(dirs[i])) {
            size_t first = item_count;
            files[i] = add_list(dirs[i], &items, &item_count, &item_cap, &computed_same);
            if (files[i] < 0)
                return 1;
            listed += item_count - first;
            continue;
        }
        {
            int nfiles = 0;
            if (og_motordb_add_dir(db, dirs[i], &nfiles, &err) != OG_OK) {
                fprintf(stderr, "ogive-make-motordb: %s\n", err.message);
                return 1;
            }
            files[i] = nfiles;
        }
        for (k = before; k < og_motordb_count(db); k++) {
            grow_items(&items, item_count, &item_cap);
            items[item_count].motor = og_motordb_get(db, k);
            snprintf(items[item_count].origin, sizeof items[item_count].origin, "%s",
                     origin_of(og_motordb_source(db, k)));
            items[item_count].available = -1;
            items[item_count].alias[0] = '\0';
            items[item_count].line = -1;
            item_count++;
        }
    }
    for (k = 0; k < og_motordb_error_count(db); k++) {
        const og_error *e = og_motordb_error(db, k);
        fprintf(stderr, "ogive-make-motordb: left out %s: %s\n", e->where, e->message);
        bad++;
    }
    n = item_count;
    placed = place_orlines();
    recs = calloc(n ? n : 1, sizeof *recs);
    if (!recs)
        return 1;
    /* one record per key, the last motor with it (and a type, if any of them knows it); a list's motors
     * of one key give one motor with all their delays; a list's availability and common name stay with
     * the key whatever motor comes later */
    for (k = 0; k < n; k++) {
        const item *it = &items[k];
        const og_motor *m = it->motor;
        record key, *found;
        if (!m || !plain(m->manufacturer) || !plain(m->designation)) {
            fprintf(stderr, "ogive-make-motordb: left out %s: a name with a tab or a line break\n", it->origin);
            continue;
        }
        make_key(m, key.key, sizeof key.key);
        found = NULL;
        {
            size_t j;
            for (j = 0; j < count && !found; j++) /* 4500 motors: a plain scan is quick enough */
                if (!strcmp(recs[j].key, key.key))
                    found = &recs[j];
        }
        if (!found) {
            found = &recs[count++];
            memcpy(found->key, key.key, sizeof key.key);
            found->type = OG_MOTOR_TYPE_UNKNOWN;
            found->available = -1;
            found->or_pos = -1;
        }
        if (it->line >= 0 && orlines[it->line].pos >= 0 &&
            (found->or_pos < 0 || orlines[it->line].pos < found->or_pos))
            found->or_pos = orlines[it->line].pos;
        if (it->available >= 0 && found->from_list) { /* another line of the list: its delays join */
            og_motor *merged = (og_motor *)found->motor;
            int d, e;
            for (d = 0; d < m->delay_count; d++) {
                int seen = 0;
                for (e = 0; e < merged->delay_count; e++)
                    seen |= merged->delays[e] == m->delays[d];
                if (!seen && merged->delay_count < OG_MAX_MOTOR_DELAYS)
                    merged->delays[merged->delay_count++] = m->delays[d];
            }
        } else {
            found->motor = m;
            found->from_list = it->available >= 0;
            memcpy(found->origin, it->origin, sizeof found->origin);
        }
        if (it->available >= 0) {
            found->available = found->available == 1 || it->available;
            add_alias(found, it->alias);
        }
        found->rank = k;
        if (m->type != OG_MOTOR_TYPE_UNKNOWN)
            found->type = m->type;
    }
    /* a list's curve that a file gives under another name (OpenRocket's "1635K445-17A" is the file's
     * "K445") is that file's record, found by OpenRocket's names as aliases; its availability joins */
    for (k = 0; k < count; k++) {
        size_t j;
        record *r = &recs[k];
        if (!r->from_list)
            continue;
        for (j = 0; j < count; j++) {
            record *o = &recs[j];
            if (o->from_list || strcmp(o->motor->digest, r->motor->digest) ||
                !same_name(og_motorfile_manufacturer(o->motor->manufacturer, NULL),
                           og_motorfile_manufacturer(r->motor->manufacturer, NULL)))
                continue;
            add_alias(o, r->motor->designation);
            if (r->aliases[0]) {
                char copy[sizeof r->aliases], *piece = copy, *comma;
                memcpy(copy, r->aliases, sizeof copy);
                for (; piece; piece = comma ? comma + 1 : NULL) {
                    if ((comma = strchr(piece, ',')) != NULL)
                        *comma = '\0';
                    add_alias(o, piece);
                }
            }
            o->available = o->available == 1 || r->available;
            if (r->or_pos >= 0 && (o->or_pos < 0 || r->or_pos < o->or_pos))
                o->or_pos = r->or_pos;
            r->dropped = 1;
        }
    }
    {
        size_t kept = 0;
        for (k = 0; k < count; k++)
            if (!recs[k].dropped)
                recs[kept++] = recs[k];
        count = kept;
    }

    /* a name lookup prefers the highest rank: OpenRocket's first of a name (the motor its file loader
     * takes for a design that names a motor without its digest) outranks its later ones, and every motor
     * of its list outranks a file's that the list lacks, which keep their load positions */
    for (k = 0; k < count; k++)
        if (recs[k].or_pos >= 0)
            recs[k].rank = n + (size_t)(placed - recs[k].or_pos);
    if (order_out) {
        FILE *f = fopen(order_out, "w");
        if (!f) {
            fprintf(stderr, "ogive-make-motordb: %s: cannot write it\n", order_out);
            return 1;
        }
        {
            long *at = malloc((size_t)(placed ? placed : 1) * sizeof *at);
            if (!at)
                return 1;
            for (k = 0; k < orline_count; k++)
                if (orlines[k].pos >= 0)
                    at[orlines[k].pos] = (long)k;
            for (k = 0; k < (size_t)placed; k++)
                fprintf(f, "%s\t%s\t%s\n", orlines[at[k]].digest, orlines[at[k]].manufacturer,
                        orlines[at[k]].designation);
            free(at);
        }
        fclose(f);
    }

    qsort(recs, count, sizeof *recs, compare_records);
    for (k = 0; k < count; k++)
        put_record(&buf, &len, &cap, &recs[k]);

    put_text(&head, &hlen, &hcap, "# ogive motor database\n");
    snprintf(line, sizeof line, "# format: %d\n", OG_MOTORDB_FORMAT);
    put_text(&head, &hlen, &hcap, line);
    put_text(&head, &hlen, &hcap, "# source: measured thrust curves of thrustcurve.org, as distributed in");
    for (i = 0; i < ndirs; i++) {
        const char *base = strrchr(dirs[i], '/');
        if (is_list(dirs[i])) {
            const char *b = base && base > dirs[i] ? base - 1 : NULL;
            while (b && b > dirs[i] && b[-1] != '/')
                b--;
            snprintf(line, sizeof line, "%s %s (OpenRocket's list, %ld motors)", i ? "," : "", b ? b : dirs[i],
                     files[i]);
        } else
            snprintf(line, sizeof line, "%s %s (%ld files)", i ? "," : "", base && base[1] ? base + 1 : dirs[i],
                     files[i]);
        put_text(&head, &hlen, &hcap, line);
    }
    put_text(&head, &hlen, &hcap, "\n");
    snprintf(line, sizeof line,
             "# made: %s by tools/make-motordb.c from %lu motors (%d files left out); the same curve under the "
             "same name is one record\n",
             date, (unsigned long)n, bad);
    put_text(&head, &hlen, &hcap, line);
    snprintf(line, sizeof line, "# motors: %lu\n", (unsigned long)count);
    put_text(&head, &hlen, &hcap, line);
    put_text(&head, &hlen, &hcap,
             "# fields: digest rank manufacturer designation type diameter_m length_m delays_s propellant_kg "
             "total_kg impulse_ns burn_time_s times_s thrusts_n masses_kg cgs_m origin available aliases\n");
    snprintf(line, sizeof line, "# checksum: %08lx\n", adler32(adler32(0L, Z_NULL, 0), (const Bytef *)buf, (uInt)len));
    put_text(&head, &hlen, &hcap, line);
    put_text(&head, &hlen, &hcap, buf);
    if (og_file_write_atomic(out, head, hlen, &err) != OG_OK) {
        fprintf(stderr, "ogive-make-motordb: %s\n", err.message);
        return 1;
    }

    /* read it back: every record must give the motor of its source, bit for bit, and its names */
    {
        og_motordb *back = og_motordb_new();
        size_t wrong = 0;
        if (!back || og_motordb_add_database(back, out, &err) != OG_OK) {
            fprintf(stderr, "ogive-make-motordb: %s does not read back: %s\n", out, err.message);
            return 1;
        }
        for (k = 0; k < count; k++) {
            const og_motor *m = og_motordb_get(back, k), *orig = recs[k].motor;
            const char *alias = og_motordb_aliases(back, k);
            if (!m || !same_motor(orig, m) || og_motordb_available(back, k) != recs[k].available ||
                strcmp(alias ? alias : "", recs[k].aliases)) {
                fprintf(stderr, "ogive-make-motordb: record %lu (%s %s) does not read back as its source's motor\n",
                        (unsigned long)k, orig->manufacturer, orig->designation);
                wrong++;
            }
        }
        og_motordb_free(back);
        if (wrong)
            return 1;
    }
    printf("%s: %lu motors (of %lu in %lu files and %lu list lines; %ld of the list's digests computed again), "
           "%lu bytes\n",
           out, (unsigned long)count, (unsigned long)n, (unsigned long)og_motordb_file_count(db),
           (unsigned long)listed, computed_same, (unsigned long)hlen);
    free(recs);
    free(buf);
    free(head);
    for (k = 0; k < item_count; k++)
        if (items[k].available >= 0)
            free((og_motor *)items[k].motor);
    free(items);
    og_motordb_free(db);
    return 0;
}
