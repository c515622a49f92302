/* ogive-bench-motors: how long the motor database takes to load directories.
 * usage: ogive-bench-motors [--repeat N] DIR...
 * Prints files, motors, files that did not load and the time of the fastest of N loads (default 5). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "ogive/motordb.h"

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec / 1e6;
}

int main(int argc, char **argv)
{
    int repeat = 5, first = 1, r, i;
    double best = -1;
    size_t motors = 0, files = 0, errors = 0;

    if (argc > 2 && !strcmp(argv[1], "--repeat")) {
        repeat = atoi(argv[2]);
        first = 3;
    }
    if (first >= argc || repeat < 1) {
        fprintf(stderr, "usage: ogive-bench-motors [--repeat N] DIR...\n");
        return 2;
    }
    for (r = 0; r < repeat; r++) {
        og_motordb *db = og_motordb_new();
        double start, ms;
        og_error err;
        if (!db) {
            fprintf(stderr, "ogive-bench-motors: out of memory\n");
            return 1;
        }
        start = now_ms();
        for (i = first; i < argc; i++)
            if (og_motordb_add_dir(db, argv[i], NULL, &err) != OG_OK) {
                fprintf(stderr, "ogive-bench-motors: %s\n", err.message);
                og_motordb_free(db);
                return 1;
            }
        ms = now_ms() - start;
        if (best < 0 || ms < best)
            best = ms;
        motors = og_motordb_count(db);
        files = og_motordb_file_count(db);
        errors = og_motordb_error_count(db);
        if (r == 0)
            for (i = 0; i < (int)errors; i++)
                fprintf(stderr, "%s: %s\n", og_motordb_error(db, (size_t)i)->where, og_motordb_error(db, (size_t)i)->message);
        og_motordb_free(db);
    }
    printf("files %zu, motors %zu, failed files %zu, %.1f ms (fastest of %d)\n", files + errors, motors, errors,
           best, repeat);
    return errors ? 1 : 0;
}
