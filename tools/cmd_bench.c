/* ogive bench: how fast the file's simulations fly. Wall-clock figures on a shared machine are noisy:
 * for repeatable figures run it under `valgrind --tool=callgrind --toggle-collect=og_sim_run`
 * (tools/bench.sh --callgrind does). --sim K flies only the file's K-th simulation (from 1). */
#include <math.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "args.h"
#include "commands.h"
#include "json.h"
#include "ogive/flight.h"
#include "ogive/fly.h"
#include "ogive/ogive.h"
#include "ogive/ork.h"

#define USAGE                                                                                                 \
    "usage: ogive bench FILE.ork [-n FLIGHTS | --seconds S] [--sim K] [--drag spec|openrocket] [--json]\n"      \
    "                  [--motors DIR]...\n"


static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int og_cmd_bench(int argc, char **argv)
{
    static const struct option longopts[] = {
        { "json", no_argument, NULL, 'j' },       { "sim", required_argument, NULL, 'k' },
        { "seconds", required_argument, NULL, 's' }, { "motors", required_argument, NULL, 'm' },
        { "help", no_argument, NULL, 'h' },       { "drag", required_argument, NULL, 'd' },
        { NULL, 0, NULL, 0 },
    };
    const char *file = NULL;
    char **dirs = calloc((size_t)argc + 1, sizeof *dirs);
    int ndirs = 0, json = 0, i, c, failed = 0, drag = OG_DRAG_SPEC;
    long flights = 0, only = 0;
    double seconds = 0.5;
    og_ork *ork;
    og_error err;
    og_motordb *db;
    og_json j;
    if (!dirs)
        return 1;
    og_args_begin("bench", argc, argv);
    while ((c = og_args_next("n:", longopts)) != -1) {
        const char *v = og_args_value();
        if (c == 'j')
            json = 1;
        else if (c == 'n') {
            if (!og_args_long("-n", v, 1, 100000000, &flights))
                goto usage;
        } else if (c == 'k') {
            if (!og_args_long("--sim", v, 1, INT_MAX, &only))
                goto usage;
        } else if (c == 's') {
            if (!og_args_real("--seconds", v, 0.001, 3600, &seconds))
                goto usage;
        } else if (c == 'd') {
            if (!og_args_drag(v, &drag))
                goto usage;
        } else if (c == 'm')
            dirs[ndirs++] = (char *)v;
        else if (c == 'h') {
            fputs(USAGE, stdout);
            free(dirs);
            return 0;
        } else
            goto usage;
    }
    if (!og_args_design(-1, &file))
        goto usage;
    if (og_ork_load_summary(file, &ork, &err) != OG_OK) {
        fprintf(stderr, "ogive bench: %s\n", err.message);
        return 1;
    }
    if (only > og_ork_sim_count(ork)) {
        og_args_error("--sim %ld: %s has %d simulation%s", only, file, og_ork_sim_count(ork),
                      og_ork_sim_count(ork) == 1 ? "" : "s");
        og_ork_free(ork);
        free(dirs);
        return OG_USAGE;
    }
    if (!(db = og_tool_motordb_for(dirs, ndirs, og_ork_rocket(ork)))) {
        og_ork_free(ork);
        free(dirs);
        return 1;
    }
    if (json) {
        og_json_start(&j, stdout);
        og_json_object(&j, NULL);
        og_json_string(&j, "file", file);
        og_json_string(&j, "real", OG_REAL_IS_FLOAT ? "float" : "double");
        og_json_string(&j, "drag_model", og_args_drag_name(drag));
        og_json_array(&j, "simulations");
    } else
        printf("%s (%s, --drag %s)\n  %-32s %8s %10s %12s %10s %10s\n", file, OG_REAL_IS_FLOAT ? "float" : "double",
               og_args_drag_name(drag), "simulation", "flights", "flights/s", "us/flight", "steps", "ns/step");
    for (i = 0; i < og_ork_sim_count(ork); i++) {
        const og_ork_sim *s = og_ork_sim_get(ork, i);
        og_fly_options fo;
        og_fly *f = NULL;
        og_fly_result fr;
        double t0, t1;
        long steps = 0;
        int n = 0;
        if (only > 0 && i + 1 != only)
            continue;
        memset(&fo, 0, sizeof fo);
        fo.seed = 1;
        fo.drag_model = drag;
        if (og_ork_fly_new(ork, i, db, &fo, &f, &err) != OG_OK || og_fly_compile(f, &err) != OG_OK) {
            if (!json)
                printf("  %-32.32s skipped: %s\n", s->name, err.message);
            og_fly_free(f);
            continue;
        }
        t0 = now();
        do {
            if (og_fly_run(f, &fr, &err) != OG_OK)
                break;
            steps += fr.summary.steps;
            og_fly_result_free(&fr);
            n++;
            t1 = now();
        } while (flights > 0 ? n < flights : t1 - t0 < seconds);
        og_fly_result_free(&fr);
        og_fly_free(f);
        if (!n) {
            /* a flight that cannot start (launch conditions out of their bounds) fails, as in ogive sim */
            if (json) {
                og_json_object(&j, NULL);
                og_json_string(&j, "name", s->name);
                og_json_string(&j, "status", "failed");
                og_json_string(&j, "reason", err.message);
                og_json_end(&j);
            } else
                printf("  %-32.32s failed: %s\n", s->name, err.message);
            failed = 1;
            continue;
        }
        t1 = now();
        if (json) {
            og_json_object(&j, NULL);
            og_json_string(&j, "name", s->name);
            og_json_int(&j, "flights", n);
            og_json_number_fmt(&j, "flights_per_second", "%.1f", n / (t1 - t0));
            og_json_number_fmt(&j, "time_per_flight_us", "%.3f", 1e6 * (t1 - t0) / n);
            og_json_number_fmt(&j, "steps_per_flight", "%.1f", (double)steps / n);
            og_json_number_fmt(&j, "time_per_step_ns", "%.1f", 1e9 * (t1 - t0) / (double)steps);
            og_json_end(&j);
        } else {
            printf("  %-32.32s %8d %10.0f %12.1f %10.1f %10.1f\n", s->name, n, n / (t1 - t0), 1e6 * (t1 - t0) / n,
                   (double)steps / n, 1e9 * (t1 - t0) / (double)steps);
        }
    }
    if (json) {
        og_json_end(&j);
        og_json_end(&j);
        og_json_finish(&j);
    }
    og_ork_free(ork);
    og_motordb_free(db);
    free(dirs);
    return failed;
usage:
    free(dirs);
    fputs(USAGE, stderr);
    return OG_USAGE;
}
