/* ogive sim: fly a .ork file's simulations with their own conditions and set the results beside
 * OpenRocket's stored ones. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "commands.h"
#include "ogive/flight.h"
#include "ogive/ogive.h"
#include "ogive/ork.h"

static og_model model;
static og_sim sim;

typedef struct figures {
    double apogee, max_velocity, max_acceleration, time_to_apogee, flight_time, ground_hit_velocity, rod_velocity;
} figures;

static const char *const keys[7] = { "apogee_m", "max_velocity_mps", "max_acceleration_mps2", "time_to_apogee_s",
                                     "flight_time_s", "ground_hit_velocity_mps", "rod_exit_velocity_mps" };

static void figures_array(const figures *f, double out[7])
{
    out[0] = f->apogee;
    out[1] = f->max_velocity;
    out[2] = f->max_acceleration;
    out[3] = f->time_to_apogee;
    out[4] = f->flight_time;
    out[5] = f->ground_hit_velocity;
    out[6] = f->rod_velocity;
}

static void json_figures(const figures *f)
{
    double v[7];
    int i;
    figures_array(f, v);
    printf("{");
    for (i = 0; i < 7; i++) {
        printf("%s\"%s\": ", i ? ", " : "", keys[i]);
        if (isfinite(v[i]))
            printf("%.6g", v[i]);
        else
            printf("null");
    }
    printf("}");
}

static int usage(FILE *out)
{
    fprintf(out, "usage: ogive sim FILE.ork [--sim N | --all] [--csv OUT.csv] [--seed S] [--json] [--motors DIR]...\n"
                 "                [--motor-fallback none|nearest]\n"
                 "  flies the file's simulations (all by default; N counts from 1) with their conditions and\n"
                 "  prints ogive's summary beside OpenRocket's stored one, with the difference in percent;\n"
                 "  --motor-fallback nearest flies a motor the database lacks with the nearest of its class and\n"
                 "  diameter, and says so in the result (default none: the simulation is skipped)\n");
    return out == stdout ? 0 : 2;
}

int og_cmd_sim(int argc, char **argv)
{
    const char *file = NULL, *csv = NULL;
    char *dirs[16];
    int ndirs = 0, only = -1, json = 0, i, failed = 0, first = 1;
    long seed = 0;
    og_ork *ork;
    og_error err;
    og_motordb *db;
    og_motordb_fallback fallback = OG_MOTORDB_FALLBACK_NONE;

    for (i = 0; i < argc; i++) {
        if (!strcmp(argv[i], "--json"))
            json = 1;
        else if (!strcmp(argv[i], "--all"))
            only = -1;
        else if (!strcmp(argv[i], "--sim") && i + 1 < argc)
            only = atoi(argv[++i]) - 1;
        else if (!strcmp(argv[i], "--csv") && i + 1 < argc)
            csv = argv[++i];
        else if (!strcmp(argv[i], "--seed") && i + 1 < argc)
            seed = atol(argv[++i]);
        else if (!strcmp(argv[i], "--motors") && i + 1 < argc && ndirs < 16)
            dirs[ndirs++] = argv[++i];
        else if (!strcmp(argv[i], "--motor-fallback") && i + 1 < argc) {
            i++;
            if (!strcmp(argv[i], "nearest"))
                fallback = OG_MOTORDB_FALLBACK_NEAREST;
            else if (strcmp(argv[i], "none")) {
                fprintf(stderr, "ogive sim: --motor-fallback takes none or nearest, not '%s'\n", argv[i]);
                return usage(stderr);
            }
        } else if (!strcmp(argv[i], "--help"))
            return usage(stdout);
        else if (argv[i][0] == '-') {
            fprintf(stderr, "ogive sim: unknown option '%s'\n", argv[i]);
            return usage(stderr);
        } else
            file = argv[i];
    }
    if (!file)
        return usage(stderr);
    if (og_ork_load_summary(file, &ork, &err) != OG_OK) {
        fprintf(stderr, "ogive sim: %s\n", err.message);
        return 1;
    }
    db = og_tool_motordb_for(dirs, ndirs, og_ork_rocket(ork));
    if (!db) {
        og_ork_free(ork);
        return 1;
    }
    og_motordb_set_fallback(db, fallback);
    if (only >= og_ork_sim_count(ork)) {
        fprintf(stderr, "ogive sim: %s has %d simulations\n", file, og_ork_sim_count(ork));
        og_ork_free(ork);
        og_motordb_free(db);
        return 2;
    }
    if (json) {
        printf("{\"file\": ");
        og_tool_json_str(file);
        printf(", \"simulations\": [");
    } else {
        printf("%s\n", file);
        printf("  %-30s %-9s %12s %12s %8s\n", "simulation", "", "ogive", "OpenRocket", "diff");
    }
    for (i = 0; i < og_ork_sim_count(ork); i++) {
        const og_ork_sim *s = og_ork_sim_get(ork, i);
        og_status mst;
        char note[512] = "", reason[512] = "";
        const char *status = "ok";
        figures mine, theirs;
        og_recorder rec = { NULL, 0, 0, 0 };
        og_sim_config cfg;
        int k;
        if (only >= 0 && i != only)
            continue;
        memset(&mine, 0, sizeof mine);
        theirs.apogee = (double)s->stored.max_altitude;
        theirs.max_velocity = (double)s->stored.max_velocity;
        theirs.max_acceleration = (double)s->stored.max_acceleration;
        theirs.time_to_apogee = (double)s->stored.time_to_apogee;
        theirs.flight_time = (double)s->stored.flight_time;
        theirs.ground_hit_velocity = (double)s->stored.ground_hit_velocity;
        theirs.rod_velocity = (double)s->stored.launch_rod_velocity;
        if ((mst = og_ork_sim_model(ork, i, db, &model, note, sizeof note, &err)) != OG_OK) {
            status = mst == OG_ERR_NOT_FOUND ? "skipped" : "failed";
            snprintf(reason, sizeof reason, "%s", err.message);
        } else {
            memset(&cfg, 0, sizeof cfg);
            cfg.seed = (uint32_t)(seed ? seed : 1);
            if (csv) {
                cfg.listener.user = &rec;
                cfg.listener.step = og_recorder_step;
            }
            if (og_sim_init(&sim, &model, &s->launch, &cfg, &err) != OG_OK || og_sim_run(&sim) != OG_OK) {
                status = "failed";
                snprintf(reason, sizeof reason, "%s", err.message[0] ? err.message : "the flight failed to simulate");
            } else {
                mine.apogee = (double)sim.summary.apogee;
                mine.max_velocity = (double)sim.summary.max_velocity;
                mine.max_acceleration = (double)sim.summary.max_acceleration;
                mine.time_to_apogee = (double)sim.summary.apogee_time;
                mine.flight_time = (double)sim.summary.flight_time;
                mine.ground_hit_velocity = (double)sim.summary.ground_hit_velocity;
                mine.rod_velocity = (double)sim.summary.rod_velocity;
                if (csv) {
                    char path[1024];
                    int many = og_ork_sim_count(ork) > 1 && only < 0;
                    if (many) {
                        const char *dot = strrchr(csv, '.');
                        int stem = dot ? (int)(dot - csv) : (int)strlen(csv);
                        snprintf(path, sizeof path, "%.*s-%d%s", stem, csv, i + 1, dot ? dot : "");
                    } else
                        snprintf(path, sizeof path, "%s", csv);
                    if (og_recorder_write_csv(&rec, path, &err) != OG_OK)
                        fprintf(stderr, "ogive sim: %s\n", err.message);
                }
            }
        }
        og_recorder_free(&rec);
        if (strcmp(status, "ok"))
            failed |= !strcmp(status, "failed");
        if (json) {
            printf("%s{\"name\": ", first ? "" : ", ");
            og_tool_json_str(s->name);
            printf(", \"status\": \"%s\"", status);
            if (reason[0]) {
                printf(", \"reason\": ");
                og_tool_json_str(reason);
            }
            if (note[0]) {
                printf(", \"note\": ");
                og_tool_json_str(note);
            }
            if (!strcmp(status, "ok")) {
                printf(", \"ogive\": ");
                json_figures(&mine);
                printf(", \"steps\": %d", sim.summary.steps);
            }
            if (s->has_stored) {
                printf(", \"openrocket\": ");
                json_figures(&theirs);
            }
            printf(", \"events\": [");
            for (k = 0; !strcmp(status, "ok") && k < sim.summary.event_count; k++) {
                printf("%s{\"type\": \"%s\", \"time_s\": %.6g, \"branch\": %d}", k ? ", " : "",
                       og_sim_event_str(sim.summary.events[k].type), (double)sim.summary.events[k].time,
                       sim.summary.events[k].branch);
            }
            printf("]}");
        } else {
            static const char *const labels[7] = { "apogee m", "v max m/s", "a max m/s2", "t apogee s", "flight s",
                                                   "landing m/s", "rod m/s" };
            double a[7], b[7];
            printf("  %s\n", s->name);
            if (strcmp(status, "ok")) {
                printf("    %s: %s\n", status, reason);
            } else {
                figures_array(&mine, a);
                figures_array(&theirs, b);
                for (k = 0; k < 7; k++) {
                    printf("    %-30s %12.3f", labels[k], a[k]);
                    if (s->has_stored && isfinite(b[k]) && b[k] != 0)
                        printf(" %12.3f %+7.2f%%\n", b[k], 100.0 * (a[k] - b[k]) / b[k]);
                    else
                        printf(" %12s\n", "-");
                }
                if (note[0])
                    printf("    note: %s\n", note);
            }
        }
        first = 0;
    }
    if (json)
        printf("]}\n");
    og_ork_free(ork);
    og_motordb_free(db);
    return failed ? 1 : 0;
}
