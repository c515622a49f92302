/* Helpers shared by the subcommands: the motor database, JSON strings. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "commands.h"
#include "datadir.h"

og_motordb *og_tool_motordb(char **extra_dirs, int extra_count)
{
    og_error err;
    og_motordb *db = og_motordb_new();
    size_t i, bad;
    char shipped[4096];
    int have_shipped = og_shipped_dir("motors", shipped, sizeof shipped);
    if (!db || og_motordb_add_defaults(db, have_shipped ? shipped : NULL, &err) != OG_OK) {
        fprintf(stderr, "ogive: %s\n", db ? err.message : "out of memory");
        og_motordb_free(db);
        return NULL;
    }
    {
        int i2;
        for (i2 = 0; i2 < extra_count; i2++) {
            int files = 0;
            if (og_motordb_add_dir(db, extra_dirs[i2], &files, &err) != OG_OK) {
                fprintf(stderr, "ogive: %s\n", err.message);
                og_motordb_free(db);
                return NULL;
            }
        }
    }
    bad = og_motordb_error_count(db);
    for (i = 0; i < bad && i < 5; i++) {
        const og_error *e = og_motordb_error(db, i);
        fprintf(stderr, "ogive: skipped %s: %s\n", e->where, e->message);
    }
    if (bad > 5)
        fprintf(stderr, "ogive: skipped %zu more files that did not load\n", bad - 5);
    return db;
}

void og_tool_json_str(const char *s)
{
    putchar('"');
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\')
            printf("\\%c", c);
        else if (c < 0x20 || c >= 0x7f)
            printf("\\u%04x", c);
        else
            putchar(c);
    }
    putchar('"');
}

