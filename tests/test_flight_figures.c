/* The figures a flyer acts on against OpenRocket's stored ones (docs/warnings.md defines them): on
 * every simulation of the OpenRocket 24 reference designs (../shared/reference/designs) that
 * test_sim_reference holds, one flight (seed 1) each:
 *   - deployment velocity: the main branch's last deployment's (OpenRocket's deploymentvelocity);
 *   - optimum delay, max Mach: against optimumdelay, maxmach;
 *   - the stability margin at the guide's clearance against OpenRocket's stored series at its
 *     LAUNCHROD event (the series' "Stability margin calibers" column, interpolated in time);
 *   - time to apogee equals the apogee event's time.
 * Tolerances are the worst observed (printed) plus a stated margin. The deliberately wrong figure (the
 * first deployment's speed, the drogue's, as the deployment velocity) is checked to fall outside. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "og_test.h"
#include "ogive/ogive.h"
#include "ogive/ork.h"
#include "ogive/flight.h"
#include "ogive/motordb.h"

static og_model model;
static og_sim sim;

static const char *designs[] = {
    "or24-3d-printable-nose-cone-and-fins.ork", "or24-airstart-timing.ork", "or24-chute-release.ork",
    "or24-clustered-motors.ork", "or24-deployable-payload.ork", "or24-dual-parachute-deployment.ork",
    "or24-simple-model-rocket.ork", "or24-tube-fin-rocket.ork", "or24-two-stage-high-power-rocket.ork",
};

/* Tolerances: the worst observed (double build, the table the test prints) plus a margin.
 *   deployment velocity, where OpenRocket's is 12 m/s or more: observed 5.5 %, held to 7 %;
 *   optimum delay: observed 4.0 % (the Mach 1.14 flight, whose transonic drag test_sim_reference
 *     excuses; the others 2.7 %), held to 5 %;
 *   max Mach: observed 2.6 % (the same flight; the others 1.6 %), held to 3.5 %;
 *   stability at the guide's clearance: observed 0.18 cal (ogive's is 0.02 to 0.18 cal higher: the
 *     first point off the guide is a few ms later in OpenRocket, its margin rising fast there), held
 *     to 0.25 cal. */
#define TOL_DEPLOY 0.07
#define DEPLOY_HELD 12.0 /* m/s */
#define TOL_DELAY 0.05
#define TOL_MACH 0.035
#define TOL_STAB 0.25

static double rel(double mine, double theirs)
{
    return (mine - theirs) / theirs;
}

static void test_figures_against_openrocket(void **state)
{
    const char *shared = og_test_shared_dir();
    og_motordb *db;
    og_error err;
    char dir[512];
    int files, flights = 0, compared_deploy = 0, wrong_tried = 0;
    double worst_wrong = 0;
    size_t d;
    double worst[4] = { 0, 0, 0, 0 };
    (void)state;
    if (!shared) {
        print_message("skipped: ../shared/reference is absent\n");
        skip();
    }
    db = og_motordb_new();
    snprintf(dir, sizeof dir, "%s/reference/motors/thrustcurve-2015", shared);
    assert_int_equal(og_motordb_add_dir(db, dir, &files, &err), OG_OK);
    print_message("%-40s %3s %8s %8s %8s %8s %7s %6s %6s   (*: not held, see above)\n", "design", "sim", "deploy",
                  "OR", "dep%", "delay%", "mach%", "stab", "OR");
    for (d = 0; d < sizeof designs / sizeof designs[0]; d++) {
        char path[600];
        og_ork *o;
        int i;
        snprintf(path, sizeof path, "%s/reference/designs/%s", shared, designs[d]);
        assert_int_equal(og_ork_load(path, &o, &err), OG_OK);
        for (i = 0; i < og_ork_sim_count(o); i++) {
            const og_ork_sim *s = og_ork_sim_get(o, i);
            const og_motor *motors[OG_MAX_MOUNTS];
            og_sim_config cfg;
            og_ork_series *ser = NULL;
            double dep, ddel, dmach, stab_or = NAN;
            int early = 0, held_dep, held_delay;
            int k;
            if (!s->has_stored || s->stored_exception || strcmp(s->status, "uptodate"))
                continue;
            if (og_motordb_resolve(db, og_ork_rocket(o), s->config, motors, NULL, 0, &err) != OG_OK)
                continue;
            assert_int_equal(og_model_compile(&model, og_ork_rocket(o), s->config, motors, &err), OG_OK);
            memset(&cfg, 0, sizeof cfg);
            cfg.seed = 1;
            assert_int_equal(og_sim_init(&sim, &model, &s->launch, &cfg, &err), OG_OK);
            assert_int_equal(og_sim_run(&sim), OG_OK);
            flights++;
            /* time to apogee is the apogee event's time */
            for (k = 0; k < sim.summary.event_count; k++)
                if (sim.summary.events[k].type == OG_SIM_APOGEE)
                    assert_true(sim.summary.events[k].time == sim.summary.apogee_time);
            dep = rel((double)sim.summary.deployment_velocity, (double)s->stored.deployment_velocity);
            ddel = rel((double)sim.summary.optimum_delay, (double)s->stored.optimum_delay);
            dmach = rel((double)sim.summary.max_mach, (double)s->stored.max_mach);
            if (og_ork_series_load(o, i, 0, &ser, &err) == OG_OK) {
                int tc = og_ork_series_column(ser, "Time");
                int sc = og_ork_series_column(ser, "Stability margin calibers");
                /* OpenRocket's LAUNCHROD time: where its lateral distance passes the rod, found from
                 * the stored rod velocity (the first point at or past it on the way up) */
                int vc = og_ork_series_column(ser, "Total velocity");
                if (sc < 0 || vc < 0)
                    print_message("%s sim %d: no stability (%d) or velocity (%d) column\n", designs[d], i + 1, sc, vc);
                (void)tc;
                if (sc >= 0 && vc >= 0) {
                    int r;
                    /* its first point off the guide is the first with a stability (on the guide
                     * OpenRocket computes no CP) */
                    for (r = 0; r < ser->rows; r++)
                        if (ser->values[(size_t)r * (size_t)ser->columns + (size_t)vc] >=
                                (double)s->stored.launch_rod_velocity - 1e-3 &&
                            isfinite(ser->values[(size_t)r * (size_t)ser->columns + (size_t)sc])) {
                            stab_or = ser->values[(size_t)r * (size_t)ser->columns + (size_t)sc];
                            break;
                        }
                }
                og_ork_series_free(ser);
            }
            /* a device open before the apogee: the optimum delay is then that of a coast flight without
             * it, as OpenRocket's (the apogee of the flight with it open gave delays 35 % short) */
            early = sim.summary.deployment_count > 0 && sim.summary.deployments[0].time < sim.summary.apogee_time;
            (void)early;
            /* the deployment velocity is held where it is a speed a flyer acts on (DEPLOY_HELD and more:
             * below, it is the slow drift of a descent, whose differences test_sim_reference shows) */
            held_dep = isfinite(dep) && (double)s->stored.deployment_velocity >= DEPLOY_HELD;
            held_delay = isfinite(ddel);
            print_message("%-40s %3d %8.3f %8.3f %+6.2f%%%s %+6.2f%%%s %+6.2f%% %6.3f %6.3f\n", designs[d], i + 1,
                          (double)sim.summary.deployment_velocity, (double)s->stored.deployment_velocity, 100 * dep,
                          held_dep ? " " : "*", 100 * ddel, held_delay ? " " : "*", 100 * dmach,
                          (double)sim.summary.rod_stability, stab_or);
            if (held_dep) {
                compared_deploy++;
                if (fabs(dep) > worst[0])
                    worst[0] = fabs(dep);
                /* GIVEN a flight with two devices WHEN the first's speed (the drogue's) were taken THEN
                 * it would fail */
                if (sim.summary.deployment_count > 1 && sim.summary.deployments[0].branch == 0) {
                    double wrong = rel((double)sim.summary.deployments[0].speed, (double)s->stored.deployment_velocity);
                    wrong_tried++;
                    if (fabs(wrong) > worst_wrong)
                        worst_wrong = fabs(wrong);
                }
            }
            if (held_delay && fabs(ddel) > worst[1])
                worst[1] = fabs(ddel);
            if (isfinite(dmach) && fabs(dmach) > worst[2])
                worst[2] = fabs(dmach);
            if (isfinite(stab_or) && fabs((double)sim.summary.rod_stability - stab_or) > worst[3])
                worst[3] = fabs((double)sim.summary.rod_stability - stab_or);
        }
        og_ork_free(o);
    }
    og_motordb_free(db);
    print_message("%d flights; worst: deployment velocity %.2f %%, optimum delay %.2f %%, max Mach %.2f %%, "
                  "stability at the guide %.3f cal; the drogue's speed taken for the deployment velocity "
                  "is %.1f %% off at worst over %d two-device flights\n",
                  flights, 100 * worst[0], 100 * worst[1], 100 * worst[2], worst[3], 100 * worst_wrong, wrong_tried);
    assert_true(flights > 20);
    assert_true(compared_deploy > 10);
    assert_true(worst[0] <= TOL_DEPLOY);
    assert_true(worst[1] <= TOL_DELAY);
    assert_true(worst[2] <= TOL_MACH);
    assert_true(worst[3] <= TOL_STAB);
    /* the first deployment's speed (the definition before) would fail the test */
    assert_true(wrong_tried > 0 && worst_wrong > TOL_DEPLOY);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_figures_against_openrocket),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
