/* ogive dispersion: fly a simulation many times with its uncertain inputs perturbed (Monte Carlo) and
 * print the spread of the figures, the landing ellipses and the failed checks; write the flights as
 * CSV and the map as KML. The perturbation is the library's (ogive/dispersion.h), the threads and the
 * files are ogive/disprun.h's. */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include "args.h"
#include "commands.h"
#include "json.h"
#include "ogive/disprun.h"
#include "ogive/flight.h"
#include "ogive/fly.h"
#include "ogive/io.h"
#include "ogive/ogive.h"
#include "ogive/ork.h"

#define DEG (3.14159265358979323846 / 180.0)


static const char *const labels[OG_DISP_Q_COUNT] = { "apogee m", "max velocity m/s", "max Mach", "time to apogee s",
                                                     "landing distance m", "descent speed m/s" };

static int usage(FILE *out)
{
    fprintf(out,
            "usage: ogive dispersion FILE.ork [--sim N] [-n FLIGHTS] [--seed S] [--threads T] [--json] [--csv OUT]\n"
            "                       [--kml OUT] [--vary NAME=VALUE]... [--file PATH | --no-file] [--site LAT,LON[,ALT]]\n"
            "                       [--min-rod-speed MPS] [--max-deploy-speed MPS] [--max-distance M]\n"
            "                       [--drag spec|openrocket] [--motors DIR]...\n"
            "  flies simulation N (default 1) FLIGHTS times (default 1000) with its inputs perturbed: the\n"
            "  defaults of docs/dispersion.md, then FILE.ork.dispersion (or --file), then each --vary\n"
            "  (VALUE: off, SIZE, normal SIZE, uniform HALF-WIDTH; --vary all=off perturbs nothing);\n"
            "  prints mean, sigma and percentiles, the landing ellipses and the fraction failing each check\n");
    return out == stdout ? 0 : 2;
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* the progress bar on a terminal's stderr (workers call this under the run's lock) */
static void progress(void *user, long done, long count)
{
    static int last = -1;
    int width = 40, filled = count > 0 ? (int)((double)done / (double)count * width) : width;
    (void)user;
    if (filled == last && done < count)
        return;
    last = filled;
    fprintf(stderr, "\r[%.*s%*s] %ld/%ld", filled, "########################################", width - filled, "",
            done, count);
    if (done >= count)
        fputs("\r\033[K", stderr);
    fflush(stderr);
}

static int write_csv(const char *path, const og_disp_result *r, long n, const double site[3], og_error *err)
{
    char *buf = NULL;
    size_t size = 0;
    FILE *f = open_memstream(&buf, &size);
    long i;
    og_status st;
    if (!f)
        return og_error_printf(err, OG_ERR_NOMEM, "%s: out of memory", path);
    fputs("sample,outcome,apogee_m,time_to_apogee_s,max_velocity_mps,max_mach,rod_velocity_mps,"
          "deployment_velocity_mps,descent_speed_mps,flight_time_s,landing_east_m,landing_north_m,"
          "landing_distance_m,landing_latitude_deg,landing_longitude_deg,steps\n", f);
    for (i = 0; i < n; i++) {
        double lat, lon;
        og_disp_latlon(site[0], site[1], (double)r[i].landing_east, (double)r[i].landing_north, &lat, &lon);
        fprintf(f, "%ld,%s,%.4f,%.4f,%.4f,%.5f,%.4f,%.4f,%.4f,%.4f,%.3f,%.3f,%.3f,%.8f,%.8f,%d\n", i,
                og_flight_outcome_str((og_flight_outcome)r[i].outcome), (double)r[i].apogee, (double)r[i].apogee_time,
                (double)r[i].max_velocity, (double)r[i].max_mach, (double)r[i].rod_velocity,
                (double)r[i].deployment_velocity, (double)r[i].descent_speed, (double)r[i].flight_time,
                (double)r[i].landing_east, (double)r[i].landing_north, (double)r[i].landing_distance, lat, lon,
                r[i].steps);
    }
    if (fclose(f) != 0 || !buf) {
        free(buf);
        return og_error_printf(err, OG_ERR_NOMEM, "%s: out of memory", path);
    }
    st = og_file_write_atomic(path, buf, size, err);
    free(buf);
    return st;
}

static void json_param(og_json *j, int input, const og_disp_param *p)
{
    const char *unit;
    og_json_object(j, og_disp_input_name((og_disp_input)input));
    og_json_string(j, "distribution", p->dist == OG_DISP_NORMAL ? "normal" : p->dist == OG_DISP_UNIFORM ? "uniform" : "off");
    og_json_number(j, "size", og_disp_input_user((og_disp_input)input, p->size, &unit));
    og_json_string(j, "unit", unit);
    og_json_end(j);
}

int og_cmd_dispersion(int argc, char **argv)
{
    static const struct option longopts[] = {
        { "json", no_argument, NULL, 'j' },           { "sim", required_argument, NULL, 'k' },
        { "csv", required_argument, NULL, 'c' },      { "kml", required_argument, NULL, 'K' },
        { "seed", required_argument, NULL, 's' },     { "threads", required_argument, NULL, 't' },
        { "vary", required_argument, NULL, 'v' },     { "file", required_argument, NULL, 'f' },
        { "no-file", no_argument, NULL, 'F' },        { "site", required_argument, NULL, 'S' },
        { "min-rod-speed", required_argument, NULL, 'r' }, { "max-deploy-speed", required_argument, NULL, 'D' },
        { "max-distance", required_argument, NULL, 'R' }, { "motors", required_argument, NULL, 'm' },
        { "drag", required_argument, NULL, 'd' },     { "help", no_argument, NULL, 'h' },
        { NULL, 0, NULL, 0 },
    };
    const char *file = NULL, *csv = NULL, *kml = NULL, *disp_file = NULL;
    char **dirs = calloc((size_t)argc + 1, sizeof *dirs), **vary = calloc((size_t)argc + 1, sizeof *vary);
    char *site_arg = NULL, default_file[4096];
    int ndirs = 0, nvary = 0, json = 0, c, no_file = 0, drag = OG_DRAG_SPEC, status = 0, site_given = 0, k, q;
    long sim_pick = 1, flights = 1000, threads = 0, seed = 1, i;
    double min_rod = 0, max_deploy = 0, max_dist = 0, site[3], t0, t1;
    const char *file_used = NULL;
    og_ork *ork = NULL;
    og_ork_sim *s;
    og_error err;
    og_motordb *db = NULL;
    og_disp_config cfg;
    og_disp_run run;
    og_disp_result *results = NULL;
    og_disp_summary sum;
    og_recorder rec = { NULL, 0, 0, 0 };
    og_fly_options fo;
    og_fly *fly = NULL;
    og_fly_result nominal;
    og_sim_config simcfg;
    og_json j;
    char nominal_reason[512] = "";

    if (!dirs || !vary) {
        free(dirs);
        free(vary);
        return 1;
    }
    memset(&nominal, 0, sizeof nominal);
    og_disp_defaults(&cfg);
    og_args_begin("dispersion", argc, argv);
    while ((c = og_args_next("n:", longopts)) != -1) {
        const char *v = og_args_value();
        switch (c) {
        case 'j': json = 1; break;
        case 'k':
            if (!og_args_long("--sim", v, 1, INT_MAX, &sim_pick))
                goto usage;
            break;
        case 'n':
            if (!og_args_long("-n", v, 1, 10000000, &flights))
                goto usage;
            break;
        case 's':
            if (!og_args_long("--seed", v, 1, 4294967295L, &seed))
                goto usage;
            break;
        case 't':
            if (!og_args_long("--threads", v, 1, 256, &threads))
                goto usage;
            break;
        case 'c':
        case 'K':
            if (!*v) {
                og_args_error("%s needs a file name", c == 'c' ? "--csv" : "--kml");
                goto usage;
            }
            if (c == 'c')
                csv = v;
            else
                kml = v;
            break;
        case 'v': vary[nvary++] = (char *)v; break;
        case 'f': disp_file = v; break;
        case 'F': no_file = 1; break;
        case 'S': site_arg = (char *)v; break;
        case 'r':
            if (!og_args_real("--min-rod-speed", v, 0, 1e4, &min_rod))
                goto usage;
            break;
        case 'D':
            if (!og_args_real("--max-deploy-speed", v, 0, 1e4, &max_deploy))
                goto usage;
            break;
        case 'R':
            if (!og_args_real("--max-distance", v, 0, 1e8, &max_dist))
                goto usage;
            break;
        case 'm': dirs[ndirs++] = (char *)v; break;
        case 'd':
            if (!og_args_drag(v, &drag))
                goto usage;
            break;
        case 'h':
            free(dirs);
            free(vary);
            return usage(stdout);
        default: goto usage;
        }
    }
    if (!og_args_design(-1, &file))
        goto usage;
    if (disp_file && no_file) {
        og_args_error("--file or --no-file, not both");
        goto usage;
    }
    /* the settings on the command line are checked before anything is read */
    {
        og_disp_config probe = cfg;
        double psite[3] = { 0, 0, 0 };
        int pg = 0;
        for (k = 0; k < nvary; k++)
            if (og_disp_config_set(&probe, vary[k], NULL, NULL, &err) != OG_OK) {
                og_args_error("--vary '%s': %s", vary[k], err.message);
                goto usage;
            }
        if (site_arg) {
            char setting[600];
            snprintf(setting, sizeof setting, "site = %s", site_arg);
            if (og_disp_config_set(&probe, setting, psite, &pg, &err) != OG_OK) {
                og_args_error("--site '%s': %s", site_arg, err.message);
                goto usage;
            }
        }
    }
    if (og_ork_load_summary(file, &ork, &err) != OG_OK) {
        fprintf(stderr, "ogive dispersion: %s\n", err.message);
        goto fail;
    }
    if (sim_pick > og_ork_sim_count(ork)) {
        og_args_error("--sim %ld: %s has %d simulation%s", sim_pick, file, og_ork_sim_count(ork),
                      og_ork_sim_count(ork) == 1 ? "" : "s");
        og_ork_free(ork);
        free(dirs);
        free(vary);
        return OG_USAGE;
    }
    s = og_ork_sim_get(ork, (int)sim_pick - 1);
    site[0] = (double)s->launch.latitude / DEG;
    site[1] = (double)s->launch.longitude / DEG;
    site[2] = (double)s->launch.altitude;
    /* the settings: the dispersion file beside the design, then the command line's */
    if (!no_file) {
        og_status st;
        if (!disp_file) {
            snprintf(default_file, sizeof default_file, "%s.dispersion", file);
            disp_file = default_file;
        }
        st = og_disp_config_load(&cfg, disp_file, site, &site_given, &err);
        if (st == OG_OK)
            file_used = disp_file;
        else if (st != OG_ERR_NOT_FOUND || disp_file != default_file) {
            fprintf(stderr, "ogive dispersion: %s\n", err.message);
            goto fail;
        }
    }
    for (k = 0; k < nvary; k++)
        if (og_disp_config_set(&cfg, vary[k], NULL, NULL, &err) != OG_OK) /* checked above */
            goto fail;
    if (site_arg) {
        char setting[600];
        snprintf(setting, sizeof setting, "site = %s", site_arg);
        if (og_disp_config_set(&cfg, setting, site, &site_given, &err) != OG_OK)
            goto fail;
    }
    if (!(db = og_tool_motordb_for(dirs, ndirs, og_ork_rocket(ork))))
        goto fail;
    /* the site's latitude and altitude are the flights' too */
    s->launch.latitude = (og_real)(site[0] * DEG);
    s->launch.longitude = (og_real)(site[1] * DEG);
    s->launch.altitude = (og_real)site[2];

    memset(&simcfg, 0, sizeof simcfg);
    simcfg.seed = 1; /* ogive sim's default: the nominal flight is ogive sim's */
    simcfg.drag_model = drag;
    memset(&fo, 0, sizeof fo);
    fo.seed = simcfg.seed;
    fo.drag_model = drag;
    fo.listener.user = &rec;
    fo.listener.step = og_recorder_step; /* the nominal track of the map, from the first step */
    if (og_ork_fly_new(ork, (int)sim_pick - 1, db, &fo, &fly, &err) != OG_OK || og_fly_compile(fly, &err) != OG_OK) {
        fprintf(stderr, "ogive dispersion: simulation %ld '%s': %s\n", sim_pick, s->name, err.message);
        goto fail;
    }
    if (og_fly_run(fly, &nominal, &err) != OG_OK) {
        fprintf(stderr, "ogive dispersion: simulation %ld '%s': the nominal flight failed: %s\n", sim_pick, s->name,
                err.message[0] ? err.message : "it did not simulate");
        goto fail;
    }
    snprintf(nominal_reason, sizeof nominal_reason, "%s", nominal.explanation);
    if (threads == 0) {
        long cpus = sysconf(_SC_NPROCESSORS_ONLN);
        threads = cpus > 0 ? cpus : 1;
    }
    results = calloc((size_t)flights, sizeof *results);
    if (!results) {
        fprintf(stderr, "ogive dispersion: out of memory for %ld results\n", flights);
        goto fail;
    }
    memset(&run, 0, sizeof run);
    run.nominal = og_fly_model(fly);
    run.launch = &s->launch;
    run.sim = simcfg;
    run.disp = &cfg;
    run.seed = (uint32_t)seed;
    run.count = flights;
    run.threads = (int)threads;
    run.results = results;
    if (isatty(STDERR_FILENO))
        run.progress = progress;
    t0 = now();
    if (og_disp_run_all(&run, &err) != OG_OK) {
        fprintf(stderr, "ogive dispersion: %s\n", err.message);
        goto fail;
    }
    t1 = now();
    if (og_disp_summarise(results, flights, min_rod, max_deploy, max_dist, &sum) != OG_OK) {
        fprintf(stderr, "ogive dispersion: out of memory\n");
        goto fail;
    }
    if (csv && write_csv(csv, results, flights, site, &err) != OG_OK) {
        fprintf(stderr, "ogive dispersion: %s\n", err.message);
        status = 1;
    }
    if (kml && og_disp_write_kml(kml, s->name, site, results, flights, &sum, &rec, &err) != OG_OK) {
        fprintf(stderr, "ogive dispersion: %s\n", err.message);
        status = 1;
    }

    if (json) {
        double lat, lon;
        og_json_start(&j, stdout);
        og_json_object(&j, NULL);
        og_json_string(&j, "file", file);
        og_json_int(&j, "simulation", sim_pick);
        og_json_string(&j, "name", s->name);
        og_json_string(&j, "dispersion_file", file_used);
        og_json_int(&j, "flights", flights);
        og_json_int(&j, "flew", sum.flew);
        og_json_int(&j, "seed", seed);
        og_json_int(&j, "threads", threads);
        og_json_number_fmt(&j, "seconds", "%.3f", t1 - t0);
        og_json_number_fmt(&j, "flights_per_second", "%.1f", (double)flights / (t1 - t0));
        og_json_object(&j, "site");
        og_json_number_fmt(&j, "latitude_deg", "%.8f", site[0]);
        og_json_number_fmt(&j, "longitude_deg", "%.8f", site[1]);
        og_json_number(&j, "altitude_m", site[2]);
        og_json_end(&j);
        og_json_object(&j, "inputs");
        for (k = 0; k < OG_DISP_INPUT_COUNT; k++)
            json_param(&j, k, &cfg.input[k]);
        og_json_bool(&j, "turbulence_seed", cfg.vary_turbulence);
        og_json_end(&j);
        og_json_object(&j, "nominal");
        og_json_string(&j, "outcome", og_flight_outcome_str(nominal.summary.outcome));
        if (nominal_reason[0])
            og_json_string(&j, "reason", nominal_reason);
        og_json_number(&j, "apogee_m", (double)nominal.summary.apogee);
        og_json_number(&j, "landing_east_m", (double)nominal.summary.landing_east);
        og_json_number(&j, "landing_north_m", (double)nominal.summary.landing_north);
        og_json_end(&j);
        og_json_object(&j, "statistics"); /* empty when no flight flew */
        for (q = 0; sum.flew > 0 && q < OG_DISP_Q_COUNT; q++) {
            og_json_object(&j, og_disp_quantity_key((og_disp_quantity)q));
            og_json_number(&j, "mean", sum.q[q].mean);
            og_json_number(&j, "sigma", sum.q[q].sigma);
            og_json_number(&j, "min", sum.q[q].min);
            og_json_number(&j, "max", sum.q[q].max);
            og_json_number(&j, "p1", sum.q[q].percentile[0]);
            og_json_number(&j, "p5", sum.q[q].percentile[1]);
            og_json_number(&j, "p50", sum.q[q].percentile[2]);
            og_json_number(&j, "p95", sum.q[q].percentile[3]);
            og_json_number(&j, "p99", sum.q[q].percentile[4]);
            og_json_end(&j);
        }
        og_json_end(&j);
        og_json_array(&j, "ellipses");
        for (k = 0; sum.flew > 0 && k < 3; k++) {
            const og_disp_ellipse *e = &sum.ellipse[k];
            og_disp_latlon(site[0], site[1], (double)e->center_east, (double)e->center_north, &lat, &lon);
            og_json_object(&j, NULL);
            og_json_int(&j, "sigma", k + 1);
            og_json_number(&j, "center_east_m", (double)e->center_east);
            og_json_number(&j, "center_north_m", (double)e->center_north);
            og_json_number_fmt(&j, "center_latitude_deg", "%.8f", lat);
            og_json_number_fmt(&j, "center_longitude_deg", "%.8f", lon);
            og_json_number(&j, "semi_major_m", (double)e->major);
            og_json_number(&j, "semi_minor_m", (double)e->minor);
            og_json_number(&j, "bearing_deg", (double)e->bearing / DEG);
            og_json_number(&j, "inside_fraction", sum.inside[k]);
            og_json_end(&j);
        }
        og_json_end(&j);
        og_json_object(&j, "checks");
        if (min_rod > 0)
            og_json_number(&j, "rod_speed_below_fraction", sum.rod_fail);
        if (max_deploy > 0)
            og_json_number(&j, "deploy_speed_above_fraction", sum.deploy_fail);
        if (max_dist > 0)
            og_json_number(&j, "distance_beyond_fraction", sum.distance_fail);
        og_json_number(&j, "not_flown_fraction", sum.not_flown);
        og_json_end(&j);
        og_json_array(&j, "landings");
        for (i = 0; i < flights; i++) {
            og_disp_latlon(site[0], site[1], (double)results[i].landing_east, (double)results[i].landing_north, &lat,
                           &lon);
            og_json_object(&j, NULL);
            og_json_string(&j, "outcome", og_flight_outcome_str((og_flight_outcome)results[i].outcome));
            og_json_number_fmt(&j, "east_m", "%.3f", (double)results[i].landing_east);
            og_json_number_fmt(&j, "north_m", "%.3f", (double)results[i].landing_north);
            og_json_number_fmt(&j, "latitude_deg", "%.8f", lat);
            og_json_number_fmt(&j, "longitude_deg", "%.8f", lon);
            og_json_end(&j);
        }
        og_json_end(&j);
        og_json_end(&j);
        og_json_finish(&j);
    } else {
        double lat, lon;
        printf("%s, simulation %ld '%s'\n", file, sim_pick, s->name);
        printf("  %ld flights (seed %ld, %ld thread%s, %.3f s, %.0f flights/s), %ld flew; inputs: %s%s\n", flights, seed,
               threads, threads == 1 ? "" : "s", t1 - t0, (double)flights / (t1 - t0), sum.flew,
               file_used ? file_used : "the defaults", nvary ? " and --vary" : "");
        if (nominal_reason[0])
            printf("  nominal: %s: %s\n", og_flight_outcome_str(nominal.summary.outcome), nominal_reason);
        else
            printf("  nominal: apogee %.2f m, landing %.1f m east %.1f m north\n", (double)nominal.summary.apogee,
                   (double)nominal.summary.landing_east, (double)nominal.summary.landing_north);
        if (sum.flew == 0) {
            printf("\n  no flight flew to a landing: no statistics\n\n");
            goto text_checks;
        }
        printf("\n  %-20s %10s %10s %10s %10s %10s %10s %10s\n", "", "mean", "sigma", "1%", "5%", "50%", "95%", "99%");
        for (q = 0; q < OG_DISP_Q_COUNT; q++) {
            const char *fmt = q == OG_DISP_Q_MAX_MACH ? " %10.4f" : " %10.2f";
            printf("  %-20s", labels[q]);
            printf(fmt, sum.q[q].mean);
            printf(fmt, sum.q[q].sigma);
            for (k = 0; k < OG_DISP_PERCENTILES; k++)
                printf(fmt, sum.q[q].percentile[k]);
            printf("\n");
        }
        og_disp_latlon(site[0], site[1], (double)sum.ellipse[0].center_east, (double)sum.ellipse[0].center_north,
                       &lat, &lon);
        printf("\n  site %.6f, %.6f deg, %.0f m; mean landing %.1f m east %.1f m north (%.6f, %.6f deg)\n", site[0],
               site[1], site[2], (double)sum.ellipse[0].center_east, (double)sum.ellipse[0].center_north, lat, lon);
        for (k = 0; k < 3; k++)
            printf("  %d-sigma ellipse: semi-axes %8.1f m x %8.1f m, major axis bearing %5.1f deg, holds %5.1f %%\n",
                   k + 1, (double)sum.ellipse[k].major, (double)sum.ellipse[k].minor,
                   (double)sum.ellipse[k].bearing / DEG, 100.0 * sum.inside[k]);
        if (min_rod > 0 || max_deploy > 0 || max_dist > 0 || sum.not_flown > 0)
            printf("\n");
    text_checks:
        if (min_rod > 0)
            printf("  rod exit speed below %g m/s: %.2f %% of the flights\n", min_rod, 100.0 * sum.rod_fail);
        if (max_deploy > 0)
            printf("  deployment above %g m/s: %.2f %% of the flights\n", max_deploy, 100.0 * sum.deploy_fail);
        if (max_dist > 0)
            printf("  landing beyond %g m: %.2f %% of the flights\n", max_dist, 100.0 * sum.distance_fail);
        if (sum.not_flown > 0)
            printf("  did not fly to a landing: %.2f %% of the flights\n", 100.0 * sum.not_flown);
    }
    goto done;
fail:
    status = 1;
done:
    og_recorder_free(&rec);
    og_fly_result_free(&nominal);
    og_fly_free(fly);
    free(results);
    if (db)
        og_motordb_free(db);
    if (ork)
        og_ork_free(ork);
    free(dirs);
    free(vary);
    return status;
usage:
    free(dirs);
    free(vary);
    return usage(stderr);
}
