/* The error-controlled integrators (docs/integrator.md). Without the reference data: the rocket
 * equation in vacuum (the apogee found on the dense output, a trace's samples at their own times on
 * the analytic coast), the tolerance's range. With ../shared/reference: four reference flights
 * against their converged figures as ogive-integrator-check printed them (RK4 refined to 0.5 ms steps
 * and extrapolated), the adaptive integrator within 0.1 % of each (the landing point within 0.5 % of
 * the drift), on a stated share of the default's evaluations. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "og_test.h"
#include "ogive/flight.h"
#include "ogive/fly.h"
#include "ogive/motordb.h"
#include "ogive/ogive.h"
#include "ogive/ork.h"

static og_rocket rocket;
static og_model model;
static og_sim sim;
static og_motor motor;
static og_launch launch;

/* the example rocket on a motor of 1 N for 2 s, 0.01 kg of propellant of its 0.02 kg, plugged */
static void compile_vacuum_rocket(void)
{
    og_error err;
    const og_motor *motors[1] = { &motor };
    og_motor_slot slot;
    int config;
    og_motor_init(&motor);
    assert_int_equal(og_motor_set_names(&motor, "Test", "K1", &err), OG_OK);
    motor.diameter = (og_real)0.018;
    motor.length = (og_real)0.07;
    assert_int_equal(og_motor_set_masses(&motor, (og_real)0.01, (og_real)0.02, &err), OG_OK);
    assert_int_equal(og_motor_add_point(&motor, 0, (og_real)1.0, &err), OG_OK);
    assert_int_equal(og_motor_add_point(&motor, (og_real)2.0, (og_real)1.0, &err), OG_OK);
    assert_int_equal(og_motor_finish(&motor, &err), OG_OK);
    assert_int_equal(og_example_simple(&rocket, NULL), OG_OK);
    assert_int_equal(og_rocket_add_config(&rocket, "test", &config, NULL), OG_OK);
    memset(&slot, 0, sizeof slot);
    slot.delay = (og_real)-1;
    slot.ignition_event = OG_EVENT_AUTOMATIC;
    assert_int_equal(og_rocket_set_motor(&rocket, config, og_rocket_find(&rocket, "Motor mount"), &slot, NULL), OG_OK);
    assert_int_equal(og_rocket_set_motor_names(&rocket, config, og_rocket_find(&rocket, "Motor mount"), "Test", "K1",
                                               NULL, NULL), OG_OK);
    assert_int_equal(og_model_compile(&model, &rocket, config, motors, &err), OG_OK);
    og_launch_defaults(&launch);
    launch.wind_speed = 0;
    launch.wind_turbulence = 0;
    launch.rod_length = 0;
    launch.latitude = 0;
}

/* GIVEN the rocket in vacuum, by each integrator THEN at burnout v = (F/k) ln(m0/m1) - g T and
 * h = (F/k)[T ln m0 - (m0 ln m0 - m0 - m1 ln m1 + m1)/k] - g T^2/2 (k = mp/T), the apogee h + v^2/2g
 * at T + v/g (g at the equator; it changes by 3e-6 over the climb): found on the dense output to 2e-5
 * (float: 1e-4); the trace's samples every 0.25 s at their times, the coast's on h + v (t - T) -
 * g (t - T)^2 / 2 to 1e-5 m + 2e-5 (float 1e-4); fewer evaluations than RK4 takes */
static void test_vacuum_apogee(void **state)
{
    const og_integrator *integ[2] = { &og_integrator_adaptive, &og_integrator_dp54 };
    double F = 1.0, T = 2.0, mp = 0.01, g = 9.7803253359, m0, m1, k, vb, hb;
    og_flight_data samples[256];
    int i, j, rk4_evals;
    (void)state;
    compile_vacuum_rocket();
    m0 = (double)model.stage_mass[0].mass + 0.02;
    k = mp / T;
    m1 = m0 - mp;
    vb = F / k * log(m0 / m1) - g * T;
    hb = F / k * (T * log(m0) - (m0 * log(m0) - m0 - m1 * log(m1) + m1) / k) - g * T * T / 2;
    {
        og_sim_config cfg;
        og_error err;
        memset(&cfg, 0, sizeof cfg);
        cfg.vacuum = 1;
        assert_int_equal(og_sim_init(&sim, &model, &launch, &cfg, &err), OG_OK);
        assert_int_equal(og_sim_run(&sim), OG_OK);
        rk4_evals = sim.summary.evaluations;
    }
    for (i = 0; i < 2; i++) {
        og_sim_config cfg;
        og_trace trace;
        og_error err;
        memset(&cfg, 0, sizeof cfg);
        memset(&trace, 0, sizeof trace);
        trace.samples = samples;
        trace.capacity = 256;
        trace.interval = (og_real)0.25;
        cfg.vacuum = 1;
        cfg.integrator = integ[i];
        cfg.trace = &trace;
        assert_int_equal(og_sim_init(&sim, &model, &launch, &cfg, &err), OG_OK);
        assert_int_equal(og_sim_run(&sim), OG_OK);
        print_message("%s: apogee %.6f m at %.6f s (analytic %.6f at %.6f), %d evaluations (RK4 %d), %d samples\n",
                      og_integrator_name(integ[i]), (double)sim.summary.apogee, (double)sim.summary.apogee_time,
                      hb + vb * vb / (2 * g), T + vb / g, sim.summary.evaluations, rk4_evals, trace.count);
        assert_near(sim.summary.apogee, hb + vb * vb / (2 * g), OG_TOL(2e-5), OG_TOL(1e-4));
        assert_near(sim.summary.apogee_time, T + vb / g, OG_TOL(2e-5), OG_TOL(1e-4));
        assert_true(sim.summary.evaluations < rk4_evals);
        assert_true(trace.count > 20);
        for (j = 0; j < trace.count; j++) {
            double t = (double)samples[j].time, h;
            assert_near(t, 0.25 * j, 1e-6, 0);
            if (t <= T + 1e-9 || t >= T + 2 * vb / g)
                continue; /* the coast's samples, above the pad */
            h = hb + vb * (t - T) - g * (t - T) * (t - T) / 2;
            assert_near(samples[j].altitude, h, 1e-5 + OG_TOL(2e-5) * h, 1e-5 + 1e-4 * h);
        }
    }
}

/* GIVEN a tolerance out of [0, 1) THEN og_sim_init refuses it, naming the field */
static void test_tolerance_range(void **state)
{
    og_sim_config cfg;
    og_error err;
    (void)state;
    compile_vacuum_rocket();
    memset(&cfg, 0, sizeof cfg);
    cfg.integrator = &og_integrator_adaptive;
    cfg.tolerance = (og_real)-1e-3;
    assert_int_equal(og_sim_init(&sim, &model, &launch, &cfg, &err), OG_ERR_RANGE);
    assert_non_null(strstr(err.message, "tolerance"));
    cfg.tolerance = (og_real)NAN;
    assert_int_equal(og_sim_init(&sim, &model, &launch, &cfg, &err), OG_ERR_RANGE);
    cfg.tolerance = 0;
    assert_int_equal(og_sim_init(&sim, &model, &launch, &cfg, &err), OG_OK);
    assert_near(sim.config.tolerance, 1e-3, 1e-9, 1e-9);
    assert_string_equal(og_integrator_name(NULL), "rk4");
    assert_string_equal(og_integrator_name(&og_integrator_adaptive), "adaptive");
}

/* ---- against the converged flights ---- */

typedef struct converged {
    const char *design;
    int sim;          /* from 1 */
    int turbulence;   /* 0: the file's launch conditions without turbulence; 1: as the file has them */
    double apogee, t_apogee, max_v, max_a, t_deploy, t_flight, east, north;
    double fewer;     /* at least so many times fewer evaluations than RK4's (observed, less a margin) */
} converged;

/* ogive-integrator-check's "converged:" lines (docs/integrator.md); the evaluations' ratio observed
 * 3.84, 2.42, 4.75, 4.15 (a spent stage's steps reaching past the sustainer's; 2.94 with each of its
 * steps ending at the sustainer's step's end, 1.98 over one step for all) and 7.34
 * (docs/integrator.md's table), required with a margin of about a sixth; v1-roll-stabilized-rocket's
 * landing point (0.23 % of the drift) is that of a spinning rocket's rates held at the tolerance (2.1 %
 * held as loosely as a stable rocket's) */
static const converged flights[] = {
    { "or24-simple-model-rocket.ork", 4, 0, 308.826, 7.28589, 94.2694, 191.106, 6.86, 81.6531, -117.421, 0, 3.2 },
    { "or24-simple-model-rocket.ork", 4, 1, 308.913, 7.2871, 94.2726, 191.127, 6.86, 81.6909, -118.675, 0, 2.0 },
    { "or24-dual-parachute-deployment.ork", 1, 0, 578.786, 10.1645, 135.286, 721.904, 10.165, 65.5704, -101.959, 0, 4.0 },
    { "v1-three-stage-rocket.ork", 1, 0, 211.413, 5.95838, 71.5119, 127.996, 5.45, 56.8157, -50.3771, 0, 3.5 },
    { "v1-roll-stabilized-rocket.ork", 1, 0, 287.668, 7.08709, 91.3012, 204.252, 6.65, 72.4134, -132.511, 0.337959, 6.1 },
};

/* relative error, against the 6 significant figures the check printed (5e-6 relative at worst) */
static double rel(double x, double ref) { return fabs(x - ref) / fabs(ref); }

static void fly(og_ork *ork, const og_motordb *db, const converged *c, const og_integrator *integ, og_sim_summary *out)
{
    og_launch l = og_ork_sim_get(ork, c->sim - 1)->launch;
    og_sim_config cfg;
    og_error err;
    assert_int_equal(og_ork_sim_model(ork, c->sim - 1, db, &model, NULL, 0, &err), OG_OK);
    if (!c->turbulence)
        l.wind_turbulence = 0;
    memset(&cfg, 0, sizeof cfg);
    cfg.seed = 1;
    cfg.integrator = integ;
    assert_int_equal(og_sim_init(&sim, &model, &l, &cfg, &err), OG_OK);
    assert_int_equal(og_sim_run(&sim), OG_OK);
    assert_int_equal(sim.summary.outcome, OG_FLIGHT_FLEW);
    *out = sim.summary;
}

/* GIVEN each flight of `flights` WHEN flown by the adaptive integrator (default tolerance) THEN its
 * apogee, time to apogee, maximum velocity and acceleration, first deployment and flight time are
 * within 0.1 % of the converged figures (observed at most 0.02 %), its landing point within 0.5 % of
 * the drift (observed at most 0.23 %), and it took `fewer` times fewer evaluations than RK4 or more
 * (observed 2.42x to 7.34x fewer; the descents under a parachute flown by the Rosenbrock pair) */
static void test_converged(void **state)
{
    const char *shared = og_test_shared_dir();
    char path[512];
    og_motordb *db;
    og_error err;
    int count;
    size_t i;
    (void)state;
#ifdef OG_REAL_FLOAT
    print_message("skipped: the converged figures are the double build's\n");
    skip();
#endif
    if (!shared) {
        print_message("skipped: ../shared/reference is absent\n");
        skip();
    }
    db = og_motordb_new();
    assert_non_null(db);
    snprintf(path, sizeof path, "%s/reference/motors/thrustcurve-2015", shared);
    assert_int_equal(og_motordb_add_dir(db, path, &count, &err), OG_OK);
    for (i = 0; i < sizeof flights / sizeof flights[0]; i++) {
        const converged *c = &flights[i];
        og_ork *ork;
        og_sim_summary def, ad;
        double deploy = NAN, worst = 0, e[6], land, drift;
        int k;
        snprintf(path, sizeof path, "%s/reference/designs/%s", shared, c->design);
        assert_int_equal(og_ork_load_summary(path, &ork, &err), OG_OK);
        fly(ork, db, c, NULL, &def);
        fly(ork, db, c, &og_integrator_adaptive, &ad);
        og_ork_free(ork);
        for (k = 0; k < ad.event_count; k++)
            if (ad.events[k].type == OG_SIM_DEPLOYMENT && ad.events[k].branch == 0) {
                deploy = ad.events[k].time;
                break;
            }
        e[0] = rel(ad.apogee, c->apogee);
        e[1] = rel(ad.apogee_time, c->t_apogee);
        e[2] = rel(ad.max_velocity, c->max_v);
        e[3] = rel(ad.max_acceleration, c->max_a);
        e[4] = rel(deploy, c->t_deploy);
        e[5] = rel(ad.flight_time, c->t_flight);
        for (k = 0; k < 6; k++)
            if (e[k] > worst)
                worst = e[k];
        drift = hypot(c->east, c->north);
        land = hypot(ad.landing_east - c->east, ad.landing_north - c->north) / drift;
        print_message("%s %d turbulence %s: worst error %.4f %%, landing %.3f %% of the drift, %d evaluations "
                      "(RK4 %d, %.2fx)\n",
                      c->design, c->sim, c->turbulence ? "on" : "off", 100 * worst, 100 * land, ad.evaluations,
                      def.evaluations, (double)def.evaluations / ad.evaluations);
        assert_true(worst <= 1e-3);
        assert_true(land <= 5e-3);
        assert_true(c->fewer * ad.evaluations <= def.evaluations);
#if OG_WITH_DENSE_PEAK
        /* RK4's own maximum velocity, found between its steps (docs/integrator.md): within 0.1 % of
         * the converged one on or24-simple-model-rocket 4 (observed 0.062 %; its best step end's is
         * 0.26 % low) */
        if (i == 0) {
            print_message("RK4 maximum velocity %.4f m/s, converged %.4f (%.4f %%)\n", (double)def.max_velocity,
                          c->max_v, 100 * rel(def.max_velocity, c->max_v));
            assert_true(rel(def.max_velocity, c->max_v) <= 1e-3);
        }
#endif
    }
    og_motordb_free(db);
}

/* GIVEN or24-simple-model-rocket 4 recorded (og_fly_options.record, as `ogive sim --csv` does) WHEN
 * flown by the adaptive integrator, whose steps under the parachute last seconds THEN its rows come
 * at their own times from the dense output: in order, no two more than the file's time step (0.05 s)
 * apart, at least one per time step of the flight; and each row's altitude is that of RK4's flight
 * with every step bounded by 1 ms at that time (interpolated linearly between its rows, 10 ms apart)
 * within 0.1 m (observed 0.015 m; float build 0.25 m, observed 0.110 m) */
static void test_dense_rows(void **state)
{
    const char *shared = og_test_shared_dir();
    char path[512];
    og_motordb *db;
    og_error err;
    og_ork *ork;
    og_fly_options o;
    og_fly_result ra;
    og_sim_config cfg;
    og_trace tr;
    int count;
    size_t i, j = 0;
    double gap = 0, worst = 0;
    (void)state;
    if (!shared) {
        print_message("skipped: ../shared/reference is absent\n");
        skip();
    }
    db = og_motordb_new();
    assert_non_null(db);
    snprintf(path, sizeof path, "%s/reference/motors/thrustcurve-2015", shared);
    assert_int_equal(og_motordb_add_dir(db, path, &count, &err), OG_OK);
    snprintf(path, sizeof path, "%s/reference/designs/or24-simple-model-rocket.ork", shared);
    assert_int_equal(og_ork_load_summary(path, &ork, &err), OG_OK);
    og_ork_sim_get(ork, 3)->launch.wind_turbulence = 0;
    memset(&o, 0, sizeof o);
    o.record = 1;
    o.integrator = &og_integrator_adaptive;
    assert_int_equal(og_ork_fly(ork, 3, db, &o, &ra, &err), OG_OK);
    /* the reference: RK4, every step bounded by 1 ms, a row every 10 ms */
    memset(&tr, 0, sizeof tr);
    tr.capacity = 10000;
    tr.interval = (og_real)0.01;
    tr.samples = calloc((size_t)tr.capacity, sizeof *tr.samples);
    assert_non_null(tr.samples);
    assert_int_equal(og_ork_sim_model(ork, 3, db, &model, NULL, 0, &err), OG_OK);
    memset(&cfg, 0, sizeof cfg);
    cfg.seed = 1;
    cfg.max_step = (og_real)1e-3;
    cfg.max_steps = 1000000;
    cfg.trace = &tr;
    assert_int_equal(og_sim_init(&sim, &model, &og_ork_sim_get(ork, 3)->launch, &cfg, &err), OG_OK);
    assert_int_equal(og_sim_run(&sim), OG_OK);
    for (i = 1; i < ra.record.count; i++) {
        const og_flight_data *r = &ra.record.rows[i];
        double dt = r->time - ra.record.rows[i - 1].time;
        assert_true(dt > 0);
        if (dt > gap)
            gap = dt;
        while (j + 1 < (size_t)tr.count && tr.samples[j + 1].time < r->time)
            j++;
        if (j + 1 < (size_t)tr.count) {
            const og_flight_data *a = &tr.samples[j], *b = &tr.samples[j + 1];
            double f = (r->time - a->time) / (b->time - a->time), z = a->altitude + f * (b->altitude - a->altitude);
            if (fabs(z - r->altitude) > worst)
                worst = fabs(z - r->altitude);
        }
    }
    print_message("adaptive: %zu rows over %.3f s (largest gap %.4f s, %d steps); altitude within %.3f m of the "
                  "1 ms flight's\n",
                  ra.record.count, (double)ra.summary.flight_time, gap, ra.summary.steps, worst);
    assert_true(gap <= 0.05 * (1 + 1e-3)); /* a float's time near 80 s is good to 8e-6 s */
    assert_true((double)ra.record.count >= ra.summary.flight_time / 0.05);
#ifdef OG_REAL_FLOAT
    assert_true(worst <= 0.25); /* observed 0.110 m: the 1 ms flight's 80,000 float steps */
#else
    assert_true(worst <= 0.1);
#endif
    og_fly_result_free(&ra);
    free(tr.samples);
    og_ork_free(ork);
    og_motordb_free(db);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_vacuum_apogee),
        cmocka_unit_test(test_tolerance_range),
        cmocka_unit_test(test_converged),
        cmocka_unit_test(test_dense_rows),
    };
    int failed = cmocka_run_group_tests(tests, NULL, NULL);
    /* the cases that need no reference data run; with it absent the whole reports skipped */
    return failed || og_test_shared_dir() ? failed : og_test_skip_reference("test_integrator");
}
