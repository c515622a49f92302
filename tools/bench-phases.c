/* ogive-bench-phases: where a flight's steps go, phase by phase.
 * usage: ogive-bench-phases FILE.ork [--sim K] [--motors DIR]... [--db FILE.ogm]
 * Flies each simulation of the file once (seed 1, as ogive bench) with og_sim_step and puts each step
 * into the phase the main branch is in at its start: thrust (on the pad or the rod, or a motor
 * thrusting), coast (6 DOF, no thrust), descent (3 DOF: under a recovery device or tumbling), each
 * "+branches" while a separated stage flies alongside, and "branches" once the main branch is down
 * and only separated stages fly. Prints the steps and simulated seconds of each phase.
 * Each phase's steps are taken through a function of its own (phase_thrust, ...), and each flight
 * starts in flight_begin: under valgrind --tool=callgrind --toggle-collect='phase_*'
 * --dump-before=flight_begin the inclusive cost of those functions in dump k+1 is the instructions
 * of each phase of flight k (tools/bench.sh --phases does that). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "ogive/flight.h"
#include "ogive/motordb.h"
#include "ogive/ogive.h"
#include "ogive/ork.h"

enum { P_THRUST, P_COAST, P_DESCENT, P_COUNT };
static const char *const phase_name[P_COUNT] = { "thrust", "coast", "descent" };

static og_model model;
static og_sim sim;

#define NOINLINE __attribute__((noinline))

/* one step per phase, each in its own function for callgrind (the asm keeps them apart) */
NOINLINE int phase_thrust(og_sim *s) { __asm__ volatile(""); return og_sim_step(s, NULL, 0); }
NOINLINE int phase_coast(og_sim *s) { __asm__ volatile(""); return og_sim_step(s, NULL, 0); }
NOINLINE int phase_descent(og_sim *s) { __asm__ volatile(""); return og_sim_step(s, NULL, 0); }
NOINLINE int phase_thrust_branches(og_sim *s) { __asm__ volatile(""); return og_sim_step(s, NULL, 0); }
NOINLINE int phase_coast_branches(og_sim *s) { __asm__ volatile(""); return og_sim_step(s, NULL, 0); }
NOINLINE int phase_descent_branches(og_sim *s) { __asm__ volatile(""); return og_sim_step(s, NULL, 0); }
NOINLINE int phase_branches(og_sim *s) { __asm__ volatile(""); return og_sim_step(s, NULL, 0); }
NOINLINE void flight_begin(int k) { __asm__ volatile("" : : "r"(k)); }

typedef int (*step_fn)(og_sim *);
/* [phase][with branches], and the branches alone */
static const step_fn fn[P_COUNT][2] = {
    { phase_thrust, phase_thrust_branches },
    { phase_coast, phase_coast_branches },
    { phase_descent, phase_descent_branches },
};

int main(int argc, char **argv)
{
    const char *file = NULL, *dbfile = NULL;
    og_motordb *db = og_motordb_new();
    og_ork *ork;
    og_error err;
    int i, only = 0, count, flight = 0;
    if (!db)
        return 1;
    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--sim") && i + 1 < argc)
            only = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--motors") && i + 1 < argc) {
            if (og_motordb_add_dir(db, argv[++i], &count, &err) != OG_OK) {
                fprintf(stderr, "ogive-bench-phases: %s\n", err.message);
                return 1;
            }
        } else if (!strcmp(argv[i], "--db") && i + 1 < argc)
            dbfile = argv[++i];
        else if (argv[i][0] != '-' && !file)
            file = argv[i];
        else {
            fprintf(stderr, "usage: ogive-bench-phases FILE.ork [--sim K] [--motors DIR]... [--db FILE.ogm]\n");
            return 2;
        }
    }
    if (!file) {
        fprintf(stderr, "usage: ogive-bench-phases FILE.ork [--sim K] [--motors DIR]... [--db FILE.ogm]\n");
        return 2;
    }
    if (dbfile && og_motordb_add_database(db, dbfile, &err) != OG_OK) {
        fprintf(stderr, "ogive-bench-phases: %s\n", err.message);
        return 1;
    }
    if (og_ork_load_summary(file, &ork, &err) != OG_OK) {
        fprintf(stderr, "ogive-bench-phases: %s\n", err.message);
        return 1;
    }
    for (i = 0; i < og_ork_sim_count(ork); i++) {
        const og_ork_sim *os = og_ork_sim_get(ork, i);
        og_sim_config cfg;
        long steps[P_COUNT + 1][2];
        double secs[P_COUNT + 1][2];
        int p, w;
        if (only > 0 && i + 1 != only)
            continue;
        if (og_ork_sim_model(ork, i, db, &model, NULL, 0, &err) != OG_OK) {
            printf("sim %d %s: skipped: %s\n", i + 1, os->name, err.message);
            continue;
        }
        memset(&cfg, 0, sizeof cfg);
        cfg.seed = 1;
        memset(steps, 0, sizeof steps);
        memset(secs, 0, sizeof secs);
        if (og_sim_init(&sim, &model, &os->launch, &cfg, &err) != OG_OK) {
            printf("sim %d %s: failed: %s\n", i + 1, os->name, err.message);
            continue;
        }
        flight_begin(++flight);
        while (!sim.done) {
            const og_branch *b = &sim.branch[0];
            double t0 = sim.time;
            int k, others = 0;
            for (k = 1; k < OG_MAX_STAGES; k++)
                others |= sim.branch[k].active;
            if (!b->active)
                p = P_COUNT, w = 0;
            else {
                p = !b->six_dof ? P_DESCENT
                    : (b->on_rod || !b->lifted || sim.data.thrust > 0) ? P_THRUST : P_COAST;
                w = others;
            }
            if ((p == P_COUNT ? phase_branches(&sim) : fn[p][w](&sim)) < 0)
                break;
            steps[p][w]++;
            secs[p][w] += sim.time - t0;
        }
        printf("sim %d %s: %d steps\n", i + 1, os->name, sim.summary.steps);
        for (p = 0; p <= P_COUNT; p++)
            for (w = 0; w < 2; w++)
                if (steps[p][w])
                    printf("  phase %s%s %ld steps %.3f s\n", p == P_COUNT ? "branches" : phase_name[p],
                           w ? "+branches" : "", steps[p][w], secs[p][w]);
    }
    og_ork_free(ork);
    og_motordb_free(db);
    return 0;
}
