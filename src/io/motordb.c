/* The motor database: motors of the files of a list of directories, in one growable array. */
#include <dirent.h>
#include <errno.h>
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
};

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
    free(db->sources);
    free(db->dirs);
    free(db->entries);
    free(db->errors);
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
    size_t dlen = strlen(dir);
    og_status st = OG_OK;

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
    for (i = 0; i < count && st == OG_OK; i++) {
        size_t nlen = strlen(names[i]);
        char *path = malloc(dlen + nlen + 2);
        og_error file_err;
        if (!path) {
            st = og_error_set(err, OG_ERR_NOMEM, "out of memory");
            break;
        }
        memcpy(path, dir, dlen);
        path[dlen] = '/';
        memcpy(path + dlen + 1, names[i], nlen + 1);
        if (og_motordb_add_file(db, path, &file_err) == OG_ERR_NOMEM)
            st = og_error_set(err, OG_ERR_NOMEM, "out of memory");
        else if (files)
            (*files)++;
        free(path);
    }
    for (i = 0; i < count; i++)
        free(names[i]);
    free(names);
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

int og_motordb_matches(const og_motor *motor, const char *manufacturer, const char *designation)
{
    char wanted[OG_MAX_NAME];
    if (manufacturer && *manufacturer &&
        !same_letters(og_motor_manufacturer(manufacturer, NULL), og_motor_manufacturer(motor->manufacturer, NULL)))
        return 0;
    if (!designation || !*designation)
        return 1;
    og_copy_str(wanted, sizeof wanted, designation);
    if (og_io_word_is(motor->designation, strlen(motor->designation), wanted))
        return 1;
    og_io_strip_delay(wanted);
    return og_io_word_is(motor->designation, strlen(motor->designation), wanted);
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
