/* A host program on libogive (ogive.pc): loads an OpenRocket design, finds its simulation's motors in
 * the installed motor database, flies that simulation and prints each event as a listener sees it.
 *
 *   cc -std=c99 host-fly.c $(pkg-config --cflags --libs ogive) -o host-fly
 *   ./host-fly [DESIGN.ork [SIMULATION]]
 *
 * With no design it flies the one installed with ogive (og_data_dir()/designs/simple.ork);
 * SIMULATION counts from 1 (default 1). The motors come from og_motordb_add_defaults(db, NULL, ...):
 * the database installed with the library, then OGIVE_MOTORS, then ~/.local/share/ogive/motors. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <ogive/ogive.h>
#include <ogive/flight.h>
#include <ogive/io.h>

static og_model model;
static og_sim sim;

/* The listener's event callback: one line per event. */
static int on_event(void *user, const og_sim *s, const og_sim_event *ev)
{
    (void)user;
    (void)s;
    printf("event %-12s t %7.3f s  altitude %8.2f m  branch %d\n", og_sim_event_str(ev->type), (double)ev->time,
           (double)ev->altitude, ev->branch);
    return 0;
}

int main(int argc, char **argv)
{
    char installed[4096], note[256];
    const char *path = argc > 1 ? argv[1] : installed;
    int number = argc > 2 ? atoi(argv[2]) : 1;
    og_ork *ork = NULL;
    og_motordb *db = NULL;
    og_ork_sim *s;
    og_sim_config cfg;
    og_error err;
    int status = 1;

    snprintf(installed, sizeof installed, "%s/designs/simple.ork", og_data_dir());
    if (og_ork_load(path, &ork, &err) != OG_OK) {
        fprintf(stderr, "host-fly: %s: %s\n", path, err.message);
        return 1;
    }
    if (number < 1 || number > og_ork_sim_count(ork)) {
        fprintf(stderr, "host-fly: %s has %d simulations, not %d\n", path, og_ork_sim_count(ork), number);
        goto out;
    }
    db = og_motordb_new();
    if (!db || og_motordb_add_defaults(db, NULL, &err) != OG_OK) {
        fprintf(stderr, "host-fly: %s\n", db ? err.message : "out of memory");
        goto out;
    }
    printf("data %s\n", og_data_dir());
    printf("motors %zu\n", og_motordb_count(db));
    s = og_ork_sim_get(ork, number - 1);
    printf("simulation %s\n", s->name);
    note[0] = '\0';
    if (og_ork_sim_model(ork, number - 1, db, &model, note, sizeof note, &err) != OG_OK) {
        fprintf(stderr, "host-fly: %s\n", err.message);
        goto out;
    }
    if (note[0])
        printf("note %s\n", note);
    memset(&cfg, 0, sizeof cfg);
    cfg.listener.event = on_event;
    if (og_sim_init(&sim, &model, &s->launch, &cfg, &err) != OG_OK || og_sim_run(&sim) != OG_OK) {
        fprintf(stderr, "host-fly: the flight failed: %s\n", err.message);
        goto out;
    }
    printf("apogee %.2f m at %.3f s\n", (double)sim.summary.apogee, (double)sim.summary.apogee_time);
    printf("max_velocity %.2f m/s\n", (double)sim.summary.max_velocity);
    printf("ground_hit_velocity %.2f m/s\n", (double)sim.summary.ground_hit_velocity);
    if (s->has_stored && !s->stored_exception)
        printf("openrocket_apogee %.2f m\n", (double)s->stored.max_altitude);
    status = 0;
out:
    og_motordb_free(db);
    og_ork_free(ork);
    return status;
}
