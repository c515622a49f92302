/* The figures a flyer acts on and the flight's warnings, as `ogive sim` prints and writes them
 * (docs/warnings.md defines each). */
#include <math.h>
#include <stdio.h>
#include "commands.h"
#include "ogive/flight.h"
#include "ogive/ogive.h"

static const char *device_name(const og_sim *sim, int recovery)
{
    const og_model *m = sim->model;
    if (recovery < 0 || recovery >= m->recovery_count)
        return "?";
    return og_rocket_text(m->rocket, m->rocket->components[m->recovery[recovery].component].name);
}

static void delay_text(double d, char *buf, size_t size)
{
    if (isnan(d))
        snprintf(buf, size, "-");
    else if (d < 0)
        snprintf(buf, size, "plugged");
    else
        snprintf(buf, size, "%.1f s", d);
}

void og_tool_print_figures(const og_sim *sim)
{
    const og_sim_summary *s = &sim->summary;
    char conf[32];
    int k;
    delay_text((double)s->ejection_delay, conf, sizeof conf);
    printf("    max Mach %.3f; rail exit %.2f m/s; max acceleration %.1f m/s2\n", (double)s->max_mach,
           (double)s->rod_velocity, (double)s->max_acceleration);
    printf("    stability %.2f cal at rail exit, %.2f cal least in the powered ascent (at %.2f s); "
           "thrust-to-weight %.1f:1\n",
           (double)s->rod_stability, (double)s->min_stability, (double)s->min_stability_time,
           (double)s->thrust_weight);
    printf("    ejection delay: optimum %.1f s, configured %s; ground hit %.2f m/s\n", (double)s->optimum_delay,
           conf, (double)s->ground_hit_speed);
    for (k = 0; k < s->deployment_count; k++) {
        const og_sim_deployment *d = &s->deployments[k];
        printf("    deployment '%s'%s: %.2f s, %.1f m, %.2f m/s\n", device_name(sim, d->recovery),
               d->branch ? " (a separated stage)" : "", (double)d->time, (double)d->altitude, (double)d->speed);
    }
    for (k = 0; k < s->warning_count; k++) {
        char text[256];
        og_warning_describe(&s->warnings[k], sim->model->rocket, text, sizeof text);
        if (isfinite((double)s->warnings[k].time))
            printf("    WARNING at %.2f s: %s\n", (double)s->warnings[k].time, text);
        else
            printf("    WARNING: %s\n", text);
    }
}

void og_tool_json_warnings(og_json *j, const char *key, const og_warning *w, int count, const og_rocket *rocket)
{
    int k;
    og_json_array(j, key);
    for (k = 0; k < count; k++) {
        char text[256];
        og_json_object(j, NULL);
        og_json_string(j, "kind", og_warning_str(w[k].kind));
        og_json_string(j, "text", og_warning_describe(&w[k], rocket, text, sizeof text));
        if (w[k].component >= 0 && rocket && w[k].component < rocket->count)
            og_json_string(j, "component", og_rocket_text(rocket, rocket->components[w[k].component].name));
        else
            og_json_null(j, "component");
        og_json_number(j, "time_s", (double)w[k].time);
        og_json_number(j, "value", (double)w[k].value);
        og_json_number(j, "limit", (double)w[k].limit);
        og_json_end(j);
    }
    og_json_end(j);
}

void og_tool_json_figures(og_json *j, const og_sim *sim)
{
    const og_sim_summary *s = &sim->summary;
    int k;
    og_json_number(j, "max_mach", (double)s->max_mach);
    og_json_number(j, "deployment_velocity_mps", (double)s->deployment_velocity);
    og_json_number(j, "ground_hit_speed_mps", (double)s->ground_hit_speed);
    og_json_number(j, "rod_stability_cal", (double)s->rod_stability);
    og_json_number(j, "min_stability_cal", (double)s->min_stability);
    og_json_number(j, "min_stability_time_s", (double)s->min_stability_time);
    og_json_number(j, "thrust_weight", (double)s->thrust_weight);
    og_json_number(j, "optimum_delay_s", (double)s->optimum_delay);
    if (isnan((double)s->ejection_delay))
        og_json_null(j, "ejection_delay_s");
    else if (s->ejection_delay < 0)
        og_json_string(j, "ejection_delay_s", "plugged");
    else
        og_json_number(j, "ejection_delay_s", (double)s->ejection_delay);
    og_json_array(j, "deployments");
    for (k = 0; k < s->deployment_count; k++) {
        const og_sim_deployment *d = &s->deployments[k];
        og_json_object(j, NULL);
        og_json_string(j, "device", device_name(sim, d->recovery));
        og_json_int(j, "branch", d->branch);
        og_json_number(j, "time_s", (double)d->time);
        og_json_number(j, "altitude_m", (double)d->altitude);
        og_json_number(j, "speed_mps", (double)d->speed);
        og_json_end(j);
    }
    og_json_end(j);
    og_tool_json_warnings(j, "warnings", s->warnings, s->warning_count, sim->model->rocket);
}

int og_tool_with_motors(og_rocket *r, char **dirs, int ndirs, double *mass, double *cg, char *why, size_t size)
{
    static og_model model;
    static og_sim sim;
    og_motordb *db;
    const og_motor *motors[OG_MAX_MOUNTS];
    og_error err;
    og_launch launch;
    int ok = 0;
    why[0] = 0;
    if (r->default_config < 0 || r->configs[r->default_config].slot_count == 0) {
        snprintf(why, size, "no motor configuration");
        return 0;
    }
    db = og_tool_motordb_for(dirs, ndirs, r);
    if (!db) {
        snprintf(why, size, "no motor database");
        return 0;
    }
    og_launch_defaults(&launch);
    if (og_motordb_resolve(db, r, r->default_config, motors, NULL, 0, &err) != OG_OK)
        snprintf(why, size, "%s", err.message);
    else if (og_model_compile(&model, r, r->default_config, motors, &err) != OG_OK ||
             og_sim_init(&sim, &model, &launch, NULL, &err) != OG_OK)
        snprintf(why, size, "%s", err.message);
    else {
        *mass = (double)sim.data.mass;
        *cg = (double)sim.data.cg;
        ok = 1;
    }
    og_motordb_free(db);
    return ok;
}
