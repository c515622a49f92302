/* ogive-make-motordb: writes the motor database that ships with ogive (motors/thrustcurve.ogm) from
 * directories of .eng and .rse files, parsed by ogive's own parsers:
 *
 *     build/tools/ogive-make-motordb -o motors/thrustcurve.ogm \
 *         ../shared/reference/motors/thrustcurve-2010 ../shared/reference/motors/thrustcurve-2015
 *
 * The directories are read in the order given, their files in name order, as a motor database reads
 * them. One record per distinct motor: the same curve (digest) under the same manufacturer (through
 * its aliases) and designation is one record, however many files hold it; the same designation with
 * another curve is another record. Each record's rank is the load position of the last file that held
 * it, so that a name lookup in the database finds the motor that loading every file would find (the
 * last loaded). Numbers are written as the shortest decimal that reads back to the same double, so a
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
    size_t index; /* in the full database: the last motor with this key */
    size_t rank;
    og_motor_type type;
    char key[3 * OG_MAX_NAME];
} record;

static const og_motordb *full;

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

static void put_record(char **buf, size_t *len, size_t *cap, const record *r)
{
    const og_motor *m = og_motordb_get(full, r->index);
    char origin[64];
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
    snprintf(origin, sizeof origin, "%s", origin_of(og_motordb_source(full, r->index)));
    put_text(buf, len, cap, origin);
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
    fprintf(stderr, "usage: ogive-make-motordb [--date YYYY-MM-DD] -o OUT.ogm DIR...\n"
                    "Writes the motor database of every .eng and .rse file of the directories (docs/motors.md).\n");
    return 2;
}

int main(int argc, char **argv)
{
    const char *out = NULL, *date = NULL;
    const char *dirs[16];
    int files[16], ndirs = 0, i, bad = 0;
    og_motordb *db;
    og_error err;
    record *recs;
    size_t n, k, count = 0, len = 0, cap = 0, body, hlen = 0, hcap = 0;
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

    db = og_motordb_new();
    if (!db)
        return 1;
    for (i = 0; i < ndirs; i++) {
        size_t before = og_motordb_file_count(db);
        if (og_motordb_add_dir(db, dirs[i], &files[i], &err) != OG_OK) {
            fprintf(stderr, "ogive-make-motordb: %s\n", err.message);
            return 1;
        }
        (void)before;
    }
    for (k = 0; k < og_motordb_error_count(db); k++) {
        const og_error *e = og_motordb_error(db, k);
        fprintf(stderr, "ogive-make-motordb: left out %s: %s\n", e->where, e->message);
        bad++;
    }
    full = db;
    n = og_motordb_count(db);
    recs = calloc(n ? n : 1, sizeof *recs);
    if (!recs)
        return 1;
    /* one record per key, the last motor with it (and a type, if any of them knows it) */
    for (k = 0; k < n; k++) {
        const og_motor *m = og_motordb_get(db, k);
        record key, *found;
        if (!plain(m->manufacturer) || !plain(m->designation)) {
            fprintf(stderr, "ogive-make-motordb: left out %s: a name with a tab or a line break\n",
                    og_motordb_source(db, k));
            continue;
        }
        make_key(m, key.key, sizeof key.key);
        found = NULL;
        {
            size_t j;
            for (j = 0; j < count && !found; j++) /* 2600 motors: a plain scan is quick enough */
                if (!strcmp(recs[j].key, key.key))
                    found = &recs[j];
        }
        if (!found) {
            found = &recs[count++];
            memcpy(found->key, key.key, sizeof key.key);
            found->type = OG_MOTOR_TYPE_UNKNOWN;
        }
        found->index = k;
        found->rank = k;
        if (m->type != OG_MOTOR_TYPE_UNKNOWN)
            found->type = m->type;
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
        snprintf(line, sizeof line, "%s %s (%d files)", i ? "," : "", base && base[1] ? base + 1 : dirs[i], files[i]);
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
             "total_kg impulse_ns burn_time_s times_s thrusts_n masses_kg cgs_m origin\n");
    snprintf(line, sizeof line, "# checksum: %08lx\n", adler32(adler32(0L, Z_NULL, 0), (const Bytef *)buf, (uInt)len));
    put_text(&head, &hlen, &hcap, line);
    body = hlen;
    put_text(&head, &hlen, &hcap, buf);
    (void)body;
    if (og_file_write_atomic(out, head, hlen, &err) != OG_OK) {
        fprintf(stderr, "ogive-make-motordb: %s\n", err.message);
        return 1;
    }

    /* read it back: every record must give the motor of its file, bit for bit */
    {
        og_motordb *back = og_motordb_new();
        size_t wrong = 0;
        if (!back || og_motordb_add_database(back, out, &err) != OG_OK) {
            fprintf(stderr, "ogive-make-motordb: %s does not read back: %s\n", out, err.message);
            return 1;
        }
        for (k = 0; k < count; k++) {
            const og_motor *m = og_motordb_get(back, k), *orig = og_motordb_get(db, recs[k].index);
            if (!m || !same_motor(orig, m)) {
                fprintf(stderr, "ogive-make-motordb: record %lu (%s %s) does not read back as its file's motor\n",
                        (unsigned long)k, orig->manufacturer, orig->designation);
                wrong++;
            }
        }
        og_motordb_free(back);
        if (wrong)
            return 1;
    }
    printf("%s: %lu motors (of %lu in %lu files), %lu bytes\n", out, (unsigned long)count, (unsigned long)n,
           (unsigned long)og_motordb_file_count(db), (unsigned long)hlen);
    free(recs);
    free(buf);
    free(head);
    og_motordb_free(db);
    return 0;
}
