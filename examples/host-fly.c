/* A host program on libogive (ogive.pc): loads an OpenRocket design, finds its simulation's motors in
 * the installed motor database, flies that simulation with og_ork_fly (ogive/fly.h: the one call every
 * front end flies with) and prints each event as a listener sees it.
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
#include <ogive/fly.h>
#include <ogive/io.h>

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
    char installed[4096];
    const char *path = argc > 1 ? argv[1] : installed;
    int number = argc > 2 ? atoi(argv[2]) : 1;
    og_ork *ork = NULL;
    og_motordb *db = NULL;
    og_ork_sim *s;
    og_fly_options options;
    og_fly_result result;
    og_error err;
    int status = 1;

    snprintf(installed, sizeof installed, "%s/designs/simple.ork", og_data_dir());
    if (og_ork_load(path, &ork, &err) != OG_OK) {
        fprintf(stderr, "host-fly: %s: %s\n", path, err.message);
        return 1;
    }
    if (number < 1 || number > og_ork_sim_count(ork)) {
        fprintf(stderr, "host-fly: %s has %d simulations, not %d\n", path, og_ork_sim_count(ork), number);
        og_ork_free(ork);
        return 1;
    }
    db = og_motordb_new();
    if (!db || og_motordb_add_defaults(db, NULL, &err) != OG_OK) {
        fprintf(stderr, "host-fly: %s\n", db ? err.message : "out of memory");
        og_motordb_free(db);
        og_ork_free(ork);
        return 1;
    }
    printf("data %s\n", og_data_dir());
    printf("motors %lu\n", (unsigned long)og_motordb_count(db));
    s = og_ork_sim_get(ork, number - 1);
    printf("simulation %s\n", s->name);

    /* one call flies it: the motors found, the launch conditions and extensions of the file, and our
     * listener after them */
    memset(&options, 0, sizeof options);
    options.listener.event = on_event;
    if (og_ork_fly(ork, number - 1, db, &options, &result, &err) != OG_OK) {
        fprintf(stderr, "host-fly: %s\n", err.message);
    } else {
        if (result.warnings[0])
            printf("note %s\n", result.warnings);
        if (result.explanation[0])
            printf("outcome %s\n", result.explanation);
        printf("apogee %.2f m at %.3f s\n", (double)result.summary.apogee, (double)result.summary.apogee_time);
        printf("max_velocity %.2f m/s\n", (double)result.summary.max_velocity);
        printf("ground_hit_velocity %.2f m/s\n", (double)result.summary.ground_hit_velocity);
        if (s->has_stored && !s->stored_exception)
            printf("openrocket_apogee %.2f m\n", (double)s->stored.max_altitude);
        status = 0;
    }
    og_fly_result_free(&result);
    og_motordb_free(db);
    og_ork_free(ork);
    return status;
}
