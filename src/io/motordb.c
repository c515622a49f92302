/* The motor database: motors of the files of a list of directories, in one growable array. */
#ifndef _XOPEN_SOURCE
#define _XOPEN_SOURCE 700 /* realpath (X/Open, with POSIX 2008) */
#endif
#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include "ogive/io.h"
#include "ogive/motordb.h"
#include "motorfile-priv.h"

typedef struct entry {
    og_motor motor;
    size_t source; /* index in sources */
} entry;

struct og_motordb {
    entry *entries;
    size_t count, capacity;
    char **sources; /* file paths */
    size_t source_count, source_capacity;
    og_error *errors;
    size_t error_count, error_capacity;
    char **dirs;
    size_t dir_count, dir_capacity;
    /* og_motordb_set_wanted: the wants, and the index of what each file holds */
    struct want *wants;
    size_t want_count;
    char *index_path;
    struct index_file *files; /* [0, sorted) by path, then the ones added since (by path while tail_sorted) */
    size_t file_count, file_capacity, sorted;
    int tail_sorted;
    struct index_motor *motors;
    size_t motor_count, motor_capacity;
    int index_dirty;
};

typedef struct want {
    char manufacturer[OG_MAX_NAME], designation[OG_MAX_NAME], digest[OG_MOTOR_DIGEST_SIZE];
} want;

typedef struct index_motor {
    char digest[OG_MOTOR_DIGEST_SIZE], manufacturer[OG_MAX_NAME], designation[OG_MAX_NAME];
} index_motor;

typedef struct index_file {
    char *path;
    long long size, sec;
    long nsec;
    int loads;           /* 0: the file does not load */
    size_t first, count; /* its motors in db->motors */
    int seen;            /* met by this process's scans */
    int dropped;         /* not (or no longer) known: left out of the index */
} index_file;

/* Grows an array of item bytes to hold one more; returns 0 when out of memory. */
static int grow(void **array, size_t *capacity, size_t count, size_t item)
{
    void *bigger;
    size_t cap;
    if (count < *capacity)
        return 1;
    cap = *capacity ? *capacity * 2 : 16;
    bigger = realloc(*array, cap * item);
    if (!bigger)
        return 0;
    *array = bigger;
    *capacity = cap;
    return 1;
}

static char *copy_string(const char *s)
{
    size_t n = strlen(s) + 1;
    char *c = malloc(n);
    if (c)
        memcpy(c, s, n);
    return c;
}

og_motordb *og_motordb_new(void)
{
    return calloc(1, sizeof(og_motordb));
}

void og_motordb_free(og_motordb *db)
{
    size_t i;
    if (!db)
        return;
    for (i = 0; i < db->source_count; i++)
        free(db->sources[i]);
    for (i = 0; i < db->dir_count; i++)
        free(db->dirs[i]);
    for (i = 0; i < db->file_count; i++)
        free(db->files[i].path);
    free(db->sources);
    free(db->dirs);
    free(db->entries);
    free(db->errors);
    free(db->wants);
    free(db->index_path);
    free(db->files);
    free(db->motors);
    free(db);
}

static og_status keep_error(og_motordb *db, const og_error *e)
{
    if (!grow((void **)&db->errors, &db->error_capacity, db->error_count, sizeof *db->errors))
        return OG_ERR_NOMEM;
    db->errors[db->error_count++] = *e;
    return OG_OK;
}

static og_status add_to_db(void *user, const og_motor *motor, int line, og_error *err)
{
    og_motordb *db = user;
    (void)line;
    if (!grow((void **)&db->entries, &db->capacity, db->count, sizeof *db->entries))
        return og_error_set(err, OG_ERR_NOMEM, "out of memory");
    db->entries[db->count].motor = *motor;
    db->entries[db->count].source = db->source_count - 1;
    db->count++;
    return OG_OK;
}

og_status og_motordb_add_file(og_motordb *db, const char *path, og_error *err)
{
    og_error local;
    size_t before = db->count;
    char *source;
    og_status st;

    if (!err)
        err = &local;
    og_error_clear(err);
    if (!grow((void **)&db->sources, &db->source_capacity, db->source_count, sizeof *db->sources) ||
        !(source = copy_string(path)))
        return og_error_set(err, OG_ERR_NOMEM, "out of memory");
    db->sources[db->source_count++] = source;
    st = og_motor_parse_file(path, add_to_db, db, err);
    if (st != OG_OK) {
        db->count = before; /* a bad file adds nothing */
        free(db->sources[--db->source_count]);
        if (st == OG_ERR_NOMEM || keep_error(db, err) != OG_OK)
            return og_error_set(err, OG_ERR_NOMEM, "out of memory");
    }
    return st;
}

static og_status add_wanted_file(og_motordb *db, const char *path, const char *key);
static void write_index(og_motordb *db, const char *dir);

static int has_motor_extension(const char *name)
{
    size_t n = strlen(name);
    return n > 4 && name[n - 4] == '.' &&
           (og_io_word_is(name + n - 3, 3, "eng") || og_io_word_is(name + n - 3, 3, "rse"));
}

static int compare_names(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

og_status og_motordb_add_dir(og_motordb *db, const char *dir, int *files, og_error *err)
{
    og_error local;
    DIR *d;
    struct dirent *de;
    char **names = NULL;
    size_t count = 0, capacity = 0, i;
    size_t dlen = strlen(dir), rlen;
    og_status st = OG_OK;
    char *real = NULL;

    if (!err)
        err = &local;
    og_error_clear(err);
    if (files)
        *files = 0;
    d = opendir(dir);
    if (!d) {
        st = errno == ENOENT || errno == ENOTDIR ? OG_ERR_NOT_FOUND : OG_ERR_IO;
        og_error_set(err, st, "%s: cannot read the directory: %s", dir, strerror(errno));
        og_copy_str(err->where, sizeof err->where, dir);
        return st;
    }
    while ((de = readdir(d)) != NULL) {
        char *name;
        if (de->d_name[0] == '.' || !has_motor_extension(de->d_name))
            continue;
        if (!grow((void **)&names, &capacity, count, sizeof *names) || !(name = copy_string(de->d_name))) {
            st = og_error_set(err, OG_ERR_NOMEM, "out of memory");
            break;
        }
        names[count++] = name;
    }
    closedir(d);
    if (st == OG_OK) {
        char *dir_copy = NULL;
        if (!grow((void **)&db->dirs, &db->dir_capacity, db->dir_count, sizeof *db->dirs) ||
            !(dir_copy = copy_string(dir)))
            st = og_error_set(err, OG_ERR_NOMEM, "out of memory");
        else
            db->dirs[db->dir_count++] = dir_copy;
    }
    if (count)
        qsort(names, count, sizeof *names, compare_names);
    /* the index knows a file by its absolute path: the directory's, once */
    if (st == OG_OK && db->want_count && !(real = realpath(dir, NULL)) && errno == ENOMEM)
        st = og_error_set(err, OG_ERR_NOMEM, "out of memory");
    rlen = real ? strlen(real) : 0;
    for (i = 0; i < count && st == OG_OK; i++) {
        size_t nlen = strlen(names[i]);
        char *path = malloc(dlen + nlen + 2), *key = real ? malloc(rlen + nlen + 2) : NULL;
        og_error file_err;
        if (!path || (real && !key)) {
            free(path);
            st = og_error_set(err, OG_ERR_NOMEM, "out of memory");
            break;
        }
        memcpy(path, dir, dlen);
        path[dlen] = '/';
        memcpy(path + dlen + 1, names[i], nlen + 1);
        if (key) {
            memcpy(key, real, rlen);
            key[rlen] = '/';
            memcpy(key + rlen + 1, names[i], nlen + 1);
        }
        if ((key ? add_wanted_file(db, path, key) : og_motordb_add_file(db, path, &file_err)) == OG_ERR_NOMEM)
            st = og_error_set(err, OG_ERR_NOMEM, "out of memory");
        else if (files)
            (*files)++;
        free(path);
        free(key);
    }
    for (i = 0; i < count; i++)
        free(names[i]);
    free(names);
    if (st == OG_OK && real)
        write_index(db, real);
    free(real);
    return st;
}

static int is_directory(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISDIR(st.st_mode);
}

og_status og_motordb_add_defaults(og_motordb *db, const char *installed_dir, og_error *err)
{
    og_error local;
    const char *env, *home;
    og_status st;

    if (!err)
        err = &local;
    og_error_clear(err);
    if (installed_dir && is_directory(installed_dir) &&
        (st = og_motordb_add_dir(db, installed_dir, NULL, err)) == OG_ERR_NOMEM)
        return st;

    env = getenv("OGIVE_MOTORS");
    while (env && *env) {
        const char *colon = strchr(env, ':');
        size_t n = colon ? (size_t)(colon - env) : strlen(env);
        if (n) {
            char *dir = malloc(n + 1);
            og_error dir_err;
            if (!dir)
                return og_error_set(err, OG_ERR_NOMEM, "out of memory");
            memcpy(dir, env, n);
            dir[n] = '\0';
            st = og_motordb_add_dir(db, dir, NULL, &dir_err);
            free(dir);
            if (st == OG_ERR_NOMEM)
                return og_error_set(err, OG_ERR_NOMEM, "out of memory");
            if (st != OG_OK) {
                char message[sizeof dir_err.message];
                og_copy_str(message, sizeof message, dir_err.message);
                og_error_set(&dir_err, st, "OGIVE_MOTORS: %s", message);
                if (keep_error(db, &dir_err) != OG_OK)
                    return og_error_set(err, OG_ERR_NOMEM, "out of memory");
            }
        }
        env = colon ? colon + 1 : NULL;
    }

    home = getenv("HOME");
    if (home && *home) {
        static const char tail[] = "/.local/share/ogive/motors";
        size_t n = strlen(home);
        char *dir = malloc(n + sizeof tail);
        if (!dir)
            return og_error_set(err, OG_ERR_NOMEM, "out of memory");
        memcpy(dir, home, n);
        memcpy(dir + n, tail, sizeof tail);
        st = is_directory(dir) ? og_motordb_add_dir(db, dir, NULL, err) : OG_OK;
        free(dir);
        if (st == OG_ERR_NOMEM)
            return st;
    }
    og_error_clear(err);
    return OG_OK;
}

const char *og_motordb_dir(const og_motordb *db, size_t index)
{
    return index < db->dir_count ? db->dirs[index] : NULL;
}

size_t og_motordb_count(const og_motordb *db)
{
    return db->count;
}

size_t og_motordb_file_count(const og_motordb *db)
{
    return db->source_count;
}

const og_motor *og_motordb_get(const og_motordb *db, size_t index)
{
    return index < db->count ? &db->entries[index].motor : NULL;
}

const char *og_motordb_source(const og_motordb *db, size_t index)
{
    return index < db->count ? db->sources[db->entries[index].source] : NULL;
}

size_t og_motordb_error_count(const og_motordb *db)
{
    return db->error_count;
}

const og_error *og_motordb_error(const og_motordb *db, size_t index)
{
    return index < db->error_count ? &db->errors[index] : NULL;
}

/* ---- lookups ---- */

/* Compares two names by their letters and digits only, ignoring case: "Cesaroni_Technology_Inc." is
 * "Cesaroni Technology Inc". */
static int same_letters(const char *a, const char *b)
{
    for (;;) {
        while (*a && !((*a >= 'a' && *a <= 'z') || (*a >= 'A' && *a <= 'Z') || (*a >= '0' && *a <= '9')))
            a++;
        while (*b && !((*b >= 'a' && *b <= 'z') || (*b >= 'A' && *b <= 'Z') || (*b >= '0' && *b <= '9')))
            b++;
        if (!*a || !*b)
            return !*a && !*b;
        if ((*a | 0x20) != (*b | 0x20))
            return 0;
        a++;
        b++;
    }
}

/* og_motordb_matches on the motor's names */
static int names_match(const char *motor_manufacturer, const char *motor_designation, const char *manufacturer,
                       const char *designation)
{
    char wanted[OG_MAX_NAME];
    if (designation && *designation) { /* the designation first: it tells most motors apart, and fast */
        og_copy_str(wanted, sizeof wanted, designation);
        if (!og_io_word_is(motor_designation, strlen(motor_designation), wanted)) {
            og_io_strip_delay(wanted);
            if (!og_io_word_is(motor_designation, strlen(motor_designation), wanted))
                return 0;
        }
    }
    return !manufacturer || !*manufacturer ||
           same_letters(og_motor_manufacturer(manufacturer, NULL), og_motor_manufacturer(motor_manufacturer, NULL));
}

int og_motordb_matches(const og_motor *motor, const char *manufacturer, const char *designation)
{
    return names_match(motor->manufacturer, motor->designation, manufacturer, designation);
}

size_t og_motordb_find(const og_motordb *db, const char *manufacturer, const char *designation)
{
    size_t i = db->count;
    while (i-- > 0)
        if (og_motordb_matches(&db->entries[i].motor, manufacturer, designation))
            return i;
    return OG_MOTORDB_NONE;
}

size_t og_motordb_find_digest(const og_motordb *db, const char *digest)
{
    size_t i = db->count;
    if (!digest || strlen(digest) != OG_MOTOR_DIGEST_SIZE - 1)
        return OG_MOTORDB_NONE;
    while (i-- > 0)
        if (og_io_word_is(db->entries[i].motor.digest, OG_MOTOR_DIGEST_SIZE - 1, digest))
            return i;
    return OG_MOTORDB_NONE;
}

/* ---- reading only the files wanted ---- */

/* The first line of an index: its format, and what the parse depends on in this build (a file too
 * long for OG_MAX_CURVE_POINTS or a name too long for OG_MAX_NAME does not load; the float build's
 * digests are of float figures). Bump the format when eng.c, rse.c or motorfile.c change what they
 * read of a file. */
#define INDEX_FORMAT 1

static void index_header(char *out, size_t size)
{
    snprintf(out, size, "ogive motor index %d, %s, names %d, points %d, delays %d", INDEX_FORMAT,
             OG_REAL_IS_FLOAT ? "float" : "double", OG_MAX_NAME, OG_MAX_CURVE_POINTS, OG_MAX_MOTOR_DELAYS);
}

static int compare_files(const void *a, const void *b)
{
    return strcmp(((const index_file *)a)->path, ((const index_file *)b)->path);
}

static index_file *find_file(og_motordb *db, const char *path)
{
    index_file key, *f;
    size_t i, tail = db->file_count - db->sorted;
    key.path = (char *)path;
    f = db->sorted ? bsearch(&key, db->files, db->sorted, sizeof *db->files, compare_files) : NULL;
    if (f || !tail)
        return f;
    if (db->tail_sorted)
        return bsearch(&key, db->files + db->sorted, tail, sizeof *db->files, compare_files);
    for (i = db->sorted; i < db->file_count; i++)
        if (!strcmp(db->files[i].path, path))
            return &db->files[i];
    return NULL;
}

static index_file *new_file(og_motordb *db, const char *path)
{
    index_file *f;
    if (!grow((void **)&db->files, &db->file_capacity, db->file_count, sizeof *db->files))
        return NULL;
    f = &db->files[db->file_count];
    memset(f, 0, sizeof *f);
    if (!(f->path = copy_string(path)))
        return NULL;
    if (db->file_count == db->sorted)
        db->tail_sorted = 1;
    else if (strcmp(db->files[db->file_count - 1].path, path) >= 0)
        db->tail_sorted = 0; /* a directory's files come in name order: only a second directory breaks it */
    db->file_count++;
    return f;
}

static int add_index_motor(og_motordb *db, const char *digest, const char *manufacturer, const char *designation)
{
    index_motor *m;
    if (!grow((void **)&db->motors, &db->motor_capacity, db->motor_count, sizeof *db->motors))
        return 0;
    m = &db->motors[db->motor_count++];
    og_copy_str(m->digest, sizeof m->digest, digest);
    og_copy_str(m->manufacturer, sizeof m->manufacturer, manufacturer);
    og_copy_str(m->designation, sizeof m->designation, designation);
    return 1;
}

/* Reads the index; anything unexpected ends it there (what came before is kept). */
static void read_index(og_motordb *db)
{
    char *data = NULL, *line, *next, header[160];
    size_t size = 0;
    og_error e;
    index_file *f = NULL;
    size_t left = 0;
    if (!db->index_path || og_file_read(db->index_path, 0, &data, &size, &e) != OG_OK)
        return;
    index_header(header, sizeof header);
    for (line = data; line && *line; line = next) {
        char *eol = strchr(line, '\n');
        if (!eol)
            break;
        *eol = '\0';
        next = eol + 1;
        if (line == data) {
            if (strcmp(line, header))
                break;
        } else if (line[0] == 'F' && line[1] == ' ' && !left) {
            long long v[5];
            char *p = line + 2, *end;
            int k;
            for (k = 0; k < 5; k++) {
                v[k] = strtoll(p, &end, 10);
                if (end == p || *end != ' ' || v[k] < 0)
                    break;
                p = end + 1;
            }
            if (k < 5 || !*p || find_file(db, p) || !(f = new_file(db, p)))
                break;
            f->size = v[0];
            f->sec = v[1];
            f->nsec = (long)v[2];
            f->loads = v[3] != 0;
            f->first = db->motor_count;
            f->count = left = (size_t)v[4];
        } else if (line[0] == 'M' && line[1] == ' ' && left) {
            char *tab1 = strchr(line + 2, '\t'), *tab2 = tab1 ? strchr(tab1 + 1, '\t') : NULL;
            if (!tab2 || tab1 - (line + 2) != OG_MOTOR_DIGEST_SIZE - 1)
                break;
            *tab1 = *tab2 = '\0';
            if (!add_index_motor(db, line + 2, tab1 + 1, tab2 + 1))
                break;
            left--;
        } else {
            break;
        }
    }
    if (left && f) /* a file whose motors were cut short: not known */
        f->dropped = 1;
    free(data);
    if (!db->tail_sorted) /* written in order: sorted already, unless edited */
        qsort(db->files, db->file_count, sizeof *db->files, compare_files);
    db->sorted = db->file_count;
    db->tail_sorted = 1;
}

og_status og_motordb_set_wanted(og_motordb *db, const og_motordb_want *wants, size_t count, const char *index_path,
                                og_error *err)
{
    size_t i;
    og_error_clear(err);
    free(db->wants);
    db->wants = NULL;
    db->want_count = 0;
    free(db->index_path);
    db->index_path = NULL;
    for (i = 0; i < db->file_count; i++)
        free(db->files[i].path);
    db->file_count = db->sorted = db->motor_count = 0;
    db->tail_sorted = 1;
    db->index_dirty = 0;
    if (!count)
        return OG_OK;
    if (!(db->wants = calloc(count, sizeof *db->wants)) || (index_path && !(db->index_path = copy_string(index_path))))
        return og_error_set(err, OG_ERR_NOMEM, "out of memory");
    for (i = 0; i < count; i++) {
        og_copy_str(db->wants[i].manufacturer, sizeof db->wants[i].manufacturer,
                    wants[i].manufacturer ? wants[i].manufacturer : "");
        og_copy_str(db->wants[i].designation, sizeof db->wants[i].designation,
                    wants[i].designation ? wants[i].designation : "");
        og_copy_str(db->wants[i].digest, sizeof db->wants[i].digest, wants[i].digest ? wants[i].digest : "");
    }
    db->want_count = count;
    read_index(db);
    return OG_OK;
}

/* Would og_motordb_resolve, for one of the wants, find this motor? (by digest, or by name: a file with
 * either is kept, so that both lookups see every motor they would see among all the files) */
static int wanted(const og_motordb *db, const char *digest, const char *manufacturer, const char *designation)
{
    size_t i;
    for (i = 0; i < db->want_count; i++) {
        const want *w = &db->wants[i];
        if (strlen(w->digest) == OG_MOTOR_DIGEST_SIZE - 1 && og_io_word_is(digest, strlen(digest), w->digest))
            return 1;
        if (names_match(manufacturer, designation, w->manufacturer, w->designation))
            return 1;
    }
    return 0;
}

/* A name the index can hold on its line */
static int plain(const char *s)
{
    return !strchr(s, '\t') && !strchr(s, '\n') && !strchr(s, '\r');
}

/* Adds the file at path (known to the index as key) if it holds a motor wanted. */
static og_status add_wanted_file(og_motordb *db, const char *path, const char *key)
{
    struct stat st;
    index_file *f;
    og_error e;
    size_t i, before = db->count;
    og_status r;
    int keep = 0;
    if (stat(path, &st) != 0 || !plain(key))
        return og_motordb_add_file(db, path, &e); /* its error, as without the index */
    f = find_file(db, key);
    if (f && !f->dropped && f->size == (long long)st.st_size && f->sec == (long long)st.st_mtim.tv_sec &&
        f->nsec == (long)st.st_mtim.tv_nsec) {
        f->seen = 1;
        if (!f->loads)
            return og_motordb_add_file(db, path, &e); /* parsed again for its error */
        for (i = f->first; i < f->first + f->count && !keep; i++)
            keep = wanted(db, db->motors[i].digest, db->motors[i].manufacturer, db->motors[i].designation);
        return keep ? og_motordb_add_file(db, path, &e) : OG_OK;
    }
    /* new or changed: parse it, note what it holds, keep its motors only if wanted */
    r = og_motordb_add_file(db, path, &e);
    if (r == OG_ERR_NOMEM)
        return r;
    if (!f && !(f = new_file(db, key)))
        return OG_ERR_NOMEM;
    f->size = (long long)st.st_size;
    f->sec = (long long)st.st_mtim.tv_sec;
    f->nsec = (long)st.st_mtim.tv_nsec;
    f->loads = r == OG_OK;
    f->first = db->motor_count;
    f->count = 0;
    f->seen = 1;
    f->dropped = 0;
    db->index_dirty = 1;
    for (i = before; i < db->count; i++) {
        const og_motor *m = &db->entries[i].motor;
        if (!plain(m->manufacturer) || !plain(m->designation)) {
            f->dropped = 1; /* not indexed: parsed every time */
            keep = 1;
            break;
        }
        if (!add_index_motor(db, m->digest, m->manufacturer, m->designation))
            return OG_ERR_NOMEM;
        f->count++;
        keep |= wanted(db, m->digest, m->manufacturer, m->designation);
    }
    if (r == OG_OK && !keep) {
        db->count = before; /* not wanted: as if never added */
        free(db->sources[--db->source_count]);
    }
    return OG_OK;
}

/* Rewrites the index when it changed, leaving out the files of dir that are gone. */
static void write_index(og_motordb *db, const char *dir)
{
    size_t i, j, len = 0, cap = 4096, dlen = strlen(dir);
    char *buf, header[160];
    og_error e;
    for (i = 0; i < db->file_count; i++) {
        const char *p = db->files[i].path;
        if (!db->files[i].dropped && !db->files[i].seen && !strncmp(p, dir, dlen) && p[dlen] == '/' &&
            !strchr(p + dlen + 1, '/')) {
            db->files[i].dropped = 1; /* gone */
            db->index_dirty = 1;
        }
    }
    if (!db->index_dirty || !db->index_path)
        return;
    qsort(db->files, db->file_count, sizeof *db->files, compare_files);
    db->sorted = db->file_count;
    db->tail_sorted = 1;
    if (!(buf = malloc(cap)))
        return;
    index_header(header, sizeof header);
    len = (size_t)snprintf(buf, cap, "%s\n", header);
    for (i = 0; i < db->file_count; i++) {
        const index_file *f = &db->files[i];
        if (f->dropped)
            continue;
        for (j = f->first; j <= f->first + f->count; j++) {
            size_t need = strlen(f->path) + 3 * OG_MAX_NAME + 128;
            int n;
            if (len + need > cap) {
                char *bigger = realloc(buf, cap * 2 + need);
                if (!bigger) {
                    free(buf);
                    return;
                }
                buf = bigger;
                cap = cap * 2 + need;
            }
            if (j == f->first)
                n = snprintf(buf + len, cap - len, "F %lld %lld %ld %d %lu %s\n", f->size, f->sec, f->nsec, f->loads,
                             (unsigned long)f->count, f->path);
            else
                n = snprintf(buf + len, cap - len, "M %s\t%s\t%s\n", db->motors[j - 1].digest,
                             db->motors[j - 1].manufacturer, db->motors[j - 1].designation);
            len += (size_t)n;
        }
    }
    if (og_file_write_atomic(db->index_path, buf, len, &e) == OG_OK)
        db->index_dirty = 0;
    free(buf);
}
