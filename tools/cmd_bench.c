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

enum { OPT_JSON = 256, OPT_SIM, OPT_SECONDS, OPT_MOTORS, OPT_DRAG };

static const og_option options[] = {
    { "flights", 'n', "FLIGHTS", "fly each simulation FLIGHTS times (1 to 100000000)", 'n' },
    { "seconds", 0, "S", "fly each simulation for S seconds (0.001 to 3600; default 0.5)", OPT_SECONDS },
    { "sim", 0, "K", "time simulation K only (counting from 1)", OPT_SIM },
    { "drag", 0, "spec|openrocket", "the drag model flown (default spec)", OPT_DRAG },
    { "json", 0, NULL, "print JSON (docs/cli.md) instead of text", OPT_JSON },
    { "motors", 0, "DIR", "add a directory of motor files to the database (may be repeated)", OPT_MOTORS },
    { NULL, 0, NULL, NULL, 0 },
};

const og_command og_command_bench = {
    "bench", "FILE.ork", "flights per second",
    "flies each simulation of the file again and again (its extensions too) and prints the flights a "
    "second, the time per flight and per RK4 step; for repeatable figures run it under valgrind "
    "--tool=callgrind --toggle-collect=og_sim_run",
    options, og_cmd_bench,
};

typedef struct bench_opts {
    const char *file;
    char **dirs;
    int ndirs, json, drag;
    long flights, only;
    double seconds;
} bench_opts;

/* What timing one simulation gave. */
typedef struct bench_row {
    const char *name;
    int n;             /* flights flown; 0: it failed (reason in err) */
    int skipped;
    long steps;
    double seconds;
    og_error err;
} bench_row;

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Reads the command line into o: -1 to go on, else the exit status. */
static int parse(bench_opts *o, int argc, char **argv)
{
    int c;
    og_args_start(&og_command_bench, argc, argv);
    while ((c = og_args_option()) != -1) {
        const char *v = og_args_value();
        if (c == OPT_JSON)
            o->json = 1;
        else if (c == 'n') {
            if (!og_args_long(og_args_option_name(), v, 1, 100000000, &o->flights))
                return og_args_help(&og_command_bench, stderr);
        } else if (c == OPT_SIM) {
            if (!og_args_long("--sim", v, 1, INT_MAX, &o->only))
                return og_args_help(&og_command_bench, stderr);
        } else if (c == OPT_SECONDS) {
            if (!og_args_real("--seconds", v, 0.001, 3600, &o->seconds))
                return og_args_help(&og_command_bench, stderr);
        } else if (c == OPT_DRAG) {
            if (!og_args_drag(v, &o->drag))
                return og_args_help(&og_command_bench, stderr);
        } else if (c == OPT_MOTORS)
            o->dirs[o->ndirs++] = (char *)v;
        else if (c == OG_ARGS_HELP)
            return og_args_help(&og_command_bench, stdout);
        else
            return og_args_help(&og_command_bench, stderr);
    }
    if (!og_args_design(-1, &o->file))
        return og_args_help(&og_command_bench, stderr);
    return -1;
}

/* Flies simulation i again and again: the flight made once (og_ork_fly_new), flown by og_fly_run. */
static void time_one(const bench_opts *o, og_ork *ork, const og_motordb *db, int i, bench_row *row)
{
    og_fly_options fo;
    og_fly *f = NULL;
    og_fly_result fr;
    double t0, t1;
    memset(row, 0, sizeof *row);
    row->name = og_ork_sim_get(ork, i)->name;
    memset(&fo, 0, sizeof fo);
    fo.seed = 1;
    fo.drag_model = o->drag;
    if (og_ork_fly_new(ork, i, db, &fo, &f, &row->err) != OG_OK || og_fly_compile(f, &row->err) != OG_OK) {
        row->skipped = 1;
        og_fly_free(f);
        return;
    }
    t0 = t1 = now();
    do {
        if (og_fly_run(f, &fr, &row->err) != OG_OK)
            break;
        row->steps += fr.summary.steps;
        og_fly_result_free(&fr);
        row->n++;
        t1 = now();
    } while (o->flights > 0 ? row->n < o->flights : t1 - t0 < o->seconds);
    og_fly_result_free(&fr);
    og_fly_free(f);
    row->seconds = now() - t0;
}

static void text_row(const bench_row *row)
{
    double t = row->seconds;
    if (row->skipped)
        printf("  %-32.32s skipped: %s\n", row->name, row->err.message);
    else if (!row->n) /* a flight that cannot start (launch conditions out of their bounds) fails, as in ogive sim */
        printf("  %-32.32s failed: %s\n", row->name, row->err.message);
    else
        printf("  %-32.32s %8d %10.0f %12.1f %10.1f %10.1f\n", row->name, row->n, row->n / t, 1e6 * t / row->n,
               (double)row->steps / row->n, 1e9 * t / (double)row->steps);
}

static void json_row(og_json *j, const bench_row *row)
{
    double t = row->seconds;
    if (row->skipped)
        return;
    og_json_object(j, NULL);
    og_json_string(j, "name", row->name);
    if (!row->n) {
        og_json_string(j, "status", "failed");
        og_json_string(j, "reason", row->err.message);
    } else {
        og_json_int(j, "flights", row->n);
        og_json_number_fmt(j, "flights_per_second", "%.1f", row->n / t);
        og_json_number_fmt(j, "time_per_flight_us", "%.3f", 1e6 * t / row->n);
        og_json_number_fmt(j, "steps_per_flight", "%.1f", (double)row->steps / row->n);
        og_json_number_fmt(j, "time_per_step_ns", "%.1f", 1e9 * t / (double)row->steps);
    }
    og_json_end(j);
}

static void head(const bench_opts *o, og_json *j)
{
    if (o->json) {
        og_json_start(j, stdout);
        og_json_object(j, NULL);
        og_json_string(j, "file", o->file);
        og_json_string(j, "real", OG_REAL_IS_FLOAT ? "float" : "double");
        og_json_string(j, "drag_model", og_args_drag_name(o->drag));
        og_json_array(j, "simulations");
    } else
        printf("%s (%s, --drag %s)\n  %-32s %8s %10s %12s %10s %10s\n", o->file, OG_REAL_IS_FLOAT ? "float" : "double",
               og_args_drag_name(o->drag), "simulation", "flights", "flights/s", "us/flight", "steps", "ns/step");
}

int og_cmd_bench(int argc, char **argv)
{
    bench_opts o;
    bench_row row;
    og_ork *ork;
    og_error err;
    og_motordb *db;
    og_json j;
    int i, status, failed = 0;
    memset(&o, 0, sizeof o);
    o.drag = OG_DRAG_SPEC;
    o.seconds = 0.5;
    if (!(o.dirs = calloc((size_t)argc + 1, sizeof *o.dirs)))
        return 1;
    if ((status = parse(&o, argc, argv)) >= 0) {
        free(o.dirs);
        return status;
    }
    if (og_ork_load_summary(o.file, &ork, &err) != OG_OK) {
        fprintf(stderr, "ogive bench: %s\n", err.message);
        free(o.dirs);
        return 1;
    }
    if (o.only > og_ork_sim_count(ork)) {
        og_args_error("--sim %ld: %s has %d simulation%s", o.only, o.file, og_ork_sim_count(ork),
                      og_ork_sim_count(ork) == 1 ? "" : "s");
        og_ork_free(ork);
        free(o.dirs);
        return OG_USAGE;
    }
    if (!(db = og_tool_motordb_for(o.dirs, o.ndirs, og_ork_rocket(ork)))) {
        og_ork_free(ork);
        free(o.dirs);
        return 1;
    }
    head(&o, &j);
    for (i = 0; i < og_ork_sim_count(ork); i++) {
        if (o.only > 0 && i + 1 != o.only)
            continue;
        time_one(&o, ork, db, i, &row);
        failed |= !row.skipped && !row.n;
        if (o.json)
            json_row(&j, &row);
        else
            text_row(&row);
    }
    if (o.json) {
        og_json_end(&j);
        og_json_end(&j);
        og_json_finish(&j);
    }
    og_ork_free(ork);
    og_motordb_free(db);
    free(o.dirs);
    return failed;
}
