/* ogive bench: how fast the file's simulations fly. Wall-clock figures on a shared machine are noisy:
 * for repeatable figures run it under `valgrind --tool=callgrind --toggle-collect=og_sim_run`
 * (tools/bench.sh --callgrind does). --sim K flies only the file's K-th simulation (from 1). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "commands.h"
#include "ogive/flight.h"
#include "ogive/ogive.h"
#include "ogive/ork.h"

#define USAGE "usage: ogive bench FILE.ork [-n FLIGHTS | --seconds S] [--sim K] [--json] [--motors DIR]...\n"

static og_model model;
static og_sim sim;

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int og_cmd_bench(int argc, char **argv)
{
    const char *file = NULL;
    char *dirs[16];
    int ndirs = 0, json = 0, flights = 0, only = 0, i, first = 1;
    double seconds = 0.5;
    og_ork *ork;
    og_error err;
    og_motordb *db;
    for (i = 0; i < argc; i++) {
        if (!strcmp(argv[i], "--json"))
            json = 1;
        else if (!strcmp(argv[i], "-n") && i + 1 < argc)
            flights = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--sim") && i + 1 < argc)
            only = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--seconds") && i + 1 < argc)
            seconds = atof(argv[++i]);
        else if (!strcmp(argv[i], "--motors") && i + 1 < argc && ndirs < 16)
            dirs[ndirs++] = argv[++i];
        else if (argv[i][0] == '-') {
            fputs(USAGE, stderr);
            return 2;
        } else
            file = argv[i];
    }
    if (!file) {
        fputs(USAGE, stderr);
        return 2;
    }
    if (og_ork_load_summary(file, &ork, &err) != OG_OK) {
        fprintf(stderr, "ogive bench: %s\n", err.message);
        return 1;
    }
    if (!(db = og_tool_motordb_for(dirs, ndirs, og_ork_rocket(ork)))) {
        og_ork_free(ork);
        return 1;
    }
    if (json)
        printf("{\"file\": \"%s\", \"real\": \"%s\", \"simulations\": [", file, OG_REAL_IS_FLOAT ? "float" : "double");
    else
        printf("%s (%s)\n  %-32s %8s %10s %12s %10s %10s\n", file, OG_REAL_IS_FLOAT ? "float" : "double",
               "simulation", "flights", "flights/s", "us/flight", "steps", "ns/step");
    for (i = 0; i < og_ork_sim_count(ork); i++) {
        const og_ork_sim *s = og_ork_sim_get(ork, i);
        og_sim_config cfg;
        double t0, t1;
        long steps = 0;
        int n = 0;
        if (only > 0 && i + 1 != only)
            continue;
        if (og_ork_sim_model(ork, i, db, &model, NULL, 0, &err) != OG_OK) {
            if (!json)
                printf("  %-32.32s skipped: %s\n", s->name, err.message);
            continue;
        }
        memset(&cfg, 0, sizeof cfg);
        cfg.seed = 1;
        t0 = now();
        do {
            if (og_sim_init(&sim, &model, &s->launch, &cfg, &err) != OG_OK || og_sim_run(&sim) != OG_OK)
                break;
            steps += sim.summary.steps;
            n++;
            t1 = now();
        } while (flights > 0 ? n < flights : t1 - t0 < seconds);
        if (!n)
            continue;
        t1 = now();
        if (json) {
            printf("%s{\"name\": ", first ? "" : ", ");
            og_tool_json_str(s->name);
            printf(", \"flights\": %d, \"flights_per_second\": %.1f, \"us_per_flight\": %.3f, \"steps_per_flight\": %.1f, "
                   "\"ns_per_step\": %.1f}",
                   n, n / (t1 - t0), 1e6 * (t1 - t0) / n, (double)steps / n, 1e9 * (t1 - t0) / (double)steps);
        } else {
            printf("  %-32.32s %8d %10.0f %12.1f %10.1f %10.1f\n", s->name, n, n / (t1 - t0), 1e6 * (t1 - t0) / n,
                   (double)steps / n, 1e9 * (t1 - t0) / (double)steps);
        }
        first = 0;
    }
    if (json)
        printf("]}\n");
    og_ork_free(ork);
    og_motordb_free(db);
    return 0;
}
