/* ogive info: a design's tree and figures, and its stored simulations; ogive convert: load and save. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "commands.h"
#include "ogive/ogive.h"
#include "ogive/ork.h"
#include "ogive/flight.h"

#define DEG (OG_PI / 180.0)

static og_layout layout;
static og_mass_table table;
static og_model model;
static og_sim sim;

/* Mass and CG at ignition with the default configuration's motors: 0 when there are none or a motor
 * is not in the database (*why says which). */
static int with_motors(og_rocket *r, char **dirs, int ndirs, double *mass, double *cg, char *why, size_t size)
{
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
    if (!db)
        return 0;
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

static double motor_mass = NAN, motor_cg = NAN;
static char motor_why[400];

static void json_real(double v)
{
    if (isfinite(v))
        printf("%.9g", v);
    else
        printf("null");
}

/* Key figures of a component, for the tree. */
static void describe(const og_rocket *r, uint16_t k, char *buf, size_t size)
{
    const og_component *c = &r->components[k];
    const og_placement *pl = &layout.at[k];
    buf[0] = 0;
    switch (c->kind) {
    case OG_KIND_NOSE_CONE:
    case OG_KIND_TRANSITION: {
        static const char *const shapes[] = { "conical", "ogive", "ellipsoid", "power", "parabolic", "haack" };
        snprintf(buf, size, "%s, L %.1f mm, D %.1f-%.1f mm", shapes[c->u.transition.shape % OG_SHAPE_COUNT],
                 1000.0 * (double)c->u.transition.length, 2000.0 * (double)pl->fore_radius,
                 2000.0 * (double)pl->aft_radius);
        break;
    }
    case OG_KIND_BODY_TUBE:
        snprintf(buf, size, "L %.1f mm, D %.1f mm%s", 1000.0 * (double)pl->length, 2000.0 * (double)pl->outer_radius,
                 c->u.body_tube.mount.is_mount ? ", motor mount" : "");
        break;
    case OG_KIND_TRAPEZOID_FINS:
    case OG_KIND_ELLIPTICAL_FINS:
    case OG_KIND_FREEFORM_FINS: {
        og_fin_geometry g;
        if (og_fin_geometry_compute((og_kind)c->kind, &c->u.fins, og_rocket_fin_points(r, k, NULL), &g) == OG_OK)
            snprintf(buf, size, "%d fins, root %.1f mm, span %.1f mm, area %.1f cm^2", c->u.fins.count,
                     1000.0 * (double)g.root_chord, 1000.0 * (double)g.span, 1e4 * (double)g.area);
        break;
    }
    case OG_KIND_TUBE_FINS:
        snprintf(buf, size, "%d tubes, L %.1f mm, D %.1f mm", c->u.tube_fins.count, 1000.0 * (double)pl->length,
                 2000.0 * (double)pl->outer_radius);
        break;
    case OG_KIND_INNER_TUBE:
        snprintf(buf, size, "L %.1f mm, D %.1f mm%s%s", 1000.0 * (double)pl->length, 2000.0 * (double)pl->outer_radius,
                 og_cluster_count(c->u.ring.cluster) > 1 ? ", cluster" : "", c->u.ring.mount.is_mount ? ", motor mount" : "");
        break;
    case OG_KIND_PARACHUTE:
        snprintf(buf, size, "D %.0f mm, Cd %.2f", 1000.0 * (double)c->u.parachute.diameter,
                 c->u.parachute.cd_auto ? 0.8 : (double)c->u.parachute.cd);
        break;
    case OG_KIND_STREAMER:
        snprintf(buf, size, "%.0f x %.0f mm", 1000.0 * (double)c->u.streamer.strip_length,
                 1000.0 * (double)c->u.streamer.strip_width);
        break;
    default:
        break;
    }
    if (c->override.mass_enabled) {
        size_t n = strlen(buf);
        snprintf(buf + n, size - n, "%smass override %.1f g%s", n ? ", " : "", 1000.0 * (double)c->override.mass,
                 c->override.mass_subcomponents ? " (with contents)" : "");
    }
}

static const char *config_label(const og_rocket *r, int ci, char *buf, size_t size)
{
    const og_config *c = &r->configs[ci];
    int s;
    size_t n = 0;
    buf[0] = 0;
    for (s = 0; s < c->slot_count; s++) {
        const og_motor_slot *m = &c->slots[s];
        if (m->mount == OG_NONE)
            continue;
        if (m->delay < 0)
            n += (size_t)snprintf(buf + n, n < size ? size - n : 0, "%s%s %s-P", n ? " + " : "",
                                  og_rocket_text(r, m->manufacturer), og_rocket_text(r, m->designation));
        else
            n += (size_t)snprintf(buf + n, n < size ? size - n : 0, "%s%s %s-%g", n ? " + " : "",
                                  og_rocket_text(r, m->manufacturer), og_rocket_text(r, m->designation),
                                  (double)m->delay);
    }
    if (!n)
        snprintf(buf, size, "%s", c->name != OG_TEXT_EMPTY ? og_rocket_text(r, c->name) : "(no motors)");
    return buf;
}

static void print_text(og_rocket *r, og_ork *ork)
{
    const og_mass_props *t = &table.subtree[OG_ROOT];
    uint16_t k;
    int depth = 0, i;
    char buf[160];
    printf("%s\n", og_rocket_text(r, r->name));
    if (ork)
        printf("  file format %s, %s\n", og_ork_version(ork),
               og_ork_container(ork) == OG_CONTAINER_ZIP ? "ZIP" : og_ork_container(ork) == OG_CONTAINER_GZIP ? "gzip" : "plain XML");
    printf("  length      %8.1f mm\n", 1000.0 * (double)layout.length);
    printf("  diameter    %8.1f mm\n", 2000.0 * (double)layout.max_radius);
    printf("  mass        %8.2f g (without motors)\n", 1000.0 * (double)t->mass);
    printf("  CG          %8.1f mm from the nose tip (without motors)\n", 1000.0 * (double)t->cg);
    printf("  inertia     %8.3g kg m^2 longitudinal, %.3g kg m^2 rotational\n", (double)t->inertia_long,
           (double)t->inertia_rot);
    if (isfinite(motor_mass))
        printf("  with motors %8.2f g, CG %.1f mm (default configuration, at ignition)\n\n", 1000.0 * motor_mass,
               1000.0 * motor_cg);
    else
        printf("  with motors (unknown: %s)\n\n", motor_why);
    printf("  %-36s %8s %9s %8s  %s\n", "component", "x mm", "mass g", "CG mm", "");
    for (k = og_rocket_next(r, OG_ROOT, &depth); k != OG_NONE; k = og_rocket_next(r, k, &depth)) {
        char label[96];
        const og_mass_props *m = r->components[k].kind == OG_KIND_STAGE ? &table.subtree[k] : &table.own[k];
        snprintf(label, sizeof label, "%*s%s", 2 * (depth - 1), "", og_rocket_text(r, r->components[k].name));
        describe(r, k, buf, sizeof buf);
        printf("  %-36.36s %8.1f %9.2f %8.1f  %s\n", label, 1000.0 * (double)layout.at[k].x, 1000.0 * (double)m->mass,
               1000.0 * (double)m->cg, buf);
    }
    if (r->config_count) {
        printf("\n  motor configurations:\n");
        for (i = 0; i < r->config_count; i++)
            printf("   %c %s\n", i == r->default_config ? '*' : ' ', config_label(r, i, buf, sizeof buf));
    }
    if (ork && og_ork_sim_count(ork)) {
        printf("\n  simulations (OpenRocket's stored results):\n");
        printf("  %-30s %-24s %6s %5s %9s %8s %8s %9s\n", "name", "motors", "rod m", "wind", "apogee m", "v max",
               "t apo s", "flight s");
        for (i = 0; i < og_ork_sim_count(ork); i++) {
            const og_ork_sim *s = og_ork_sim_get(ork, i);
            char motors[160] = "?";
            if (s->config >= 0)
                config_label(r, s->config, motors, sizeof motors);
            printf("  %-30.30s %-24.24s %6.2f %5.1f", s->name, motors, (double)s->launch.rod_length,
                   (double)s->launch.wind_speed);
            if (s->has_stored)
                printf(" %9.1f %8.1f %8.2f %9.1f\n", (double)s->stored.max_altitude, (double)s->stored.max_velocity,
                       (double)s->stored.time_to_apogee, (double)s->stored.flight_time);
            else
                printf("  (not run)\n");
        }
    }
    for (i = 0; ork && i < og_ork_warning_count(ork); i++)
        printf("  warning: %s\n", og_ork_warning(ork, i));
}

static void print_json(og_rocket *r, og_ork *ork)
{
    const og_mass_props *t = &table.subtree[OG_ROOT];
    uint16_t k;
    int depth = 0, i, first = 1;
    char buf[160];
    printf("{\"name\": ");
    og_tool_json_str(og_rocket_text(r, r->name));
    if (ork) {
        printf(", \"format\": ");
        og_tool_json_str(og_ork_version(ork));
    }
    printf(", \"length_m\": ");
    json_real((double)layout.length);
    printf(", \"diameter_m\": ");
    json_real(2.0 * (double)layout.max_radius);
    printf(", \"mass_kg\": ");
    json_real((double)t->mass);
    printf(", \"cg_m\": ");
    json_real((double)t->cg);
    printf(", \"inertia_long_kgm2\": ");
    json_real((double)t->inertia_long);
    printf(", \"inertia_rot_kgm2\": ");
    json_real((double)t->inertia_rot);
    printf(", \"mass_with_motors_kg\": ");
    json_real(motor_mass);
    printf(", \"cg_with_motors_m\": ");
    json_real(motor_cg);
    printf(", \"components\": [");
    for (k = og_rocket_next(r, OG_ROOT, &depth); k != OG_NONE; k = og_rocket_next(r, k, &depth)) {
        const og_mass_props *m = r->components[k].kind == OG_KIND_STAGE ? &table.subtree[k] : &table.own[k];
        printf("%s{\"name\": ", first ? "" : ", ");
        first = 0;
        og_tool_json_str(og_rocket_text(r, r->components[k].name));
        printf(", \"kind\": \"%s\", \"depth\": %d, \"x_m\": ", og_kind_str((og_kind)r->components[k].kind), depth);
        json_real((double)layout.at[k].x);
        printf(", \"length_m\": ");
        json_real((double)layout.at[k].length);
        printf(", \"mass_kg\": ");
        json_real((double)m->mass);
        printf(", \"cg_m\": ");
        json_real((double)m->cg);
        printf("}");
    }
    printf("], \"configurations\": [");
    for (i = 0; i < r->config_count; i++) {
        printf("%s{\"id\": ", i ? ", " : "");
        og_tool_json_str(og_rocket_text(r, r->configs[i].id));
        printf(", \"motors\": ");
        og_tool_json_str(config_label(r, i, buf, sizeof buf));
        printf(", \"default\": %s}", i == r->default_config ? "true" : "false");
    }
    printf("], \"simulations\": [");
    for (i = 0; ork && i < og_ork_sim_count(ork); i++) {
        const og_ork_sim *s = og_ork_sim_get(ork, i);
        const og_launch *l = &s->launch;
        printf("%s{\"name\": ", i ? ", " : "");
        og_tool_json_str(s->name);
        printf(", \"configuration\": %d, \"rod_length_m\": ", s->config);
        json_real((double)l->rod_length);
        printf(", \"rod_angle_deg\": ");
        json_real((double)l->rod_angle / DEG);
        printf(", \"wind_speed_ms\": ");
        json_real((double)l->wind_speed);
        printf(", \"wind_turbulence\": ");
        json_real((double)l->wind_turbulence);
        printf(", \"launch_altitude_m\": ");
        json_real((double)l->altitude);
        printf(", \"time_step_s\": ");
        json_real((double)l->time_step);
        if (s->has_stored) {
            printf(", \"stored\": {\"apogee_m\": ");
            json_real((double)s->stored.max_altitude);
            printf(", \"max_velocity_ms\": ");
            json_real((double)s->stored.max_velocity);
            printf(", \"max_acceleration_ms2\": ");
            json_real((double)s->stored.max_acceleration);
            printf(", \"time_to_apogee_s\": ");
            json_real((double)s->stored.time_to_apogee);
            printf(", \"flight_time_s\": ");
            json_real((double)s->stored.flight_time);
            printf(", \"ground_hit_velocity_ms\": ");
            json_real((double)s->stored.ground_hit_velocity);
            printf(", \"rod_exit_velocity_ms\": ");
            json_real((double)s->stored.launch_rod_velocity);
            printf("}");
        }
        printf("}");
    }
    printf("], \"warnings\": [");
    for (i = 0; ork && i < og_ork_warning_count(ork); i++) {
        printf("%s", i ? ", " : "");
        og_tool_json_str(og_ork_warning(ork, i));
    }
    printf("]}\n");
}

int og_cmd_info(int argc, char **argv)
{
    int json = 0, i, example = 0, ndirs = 0;
    char *dirs[16];
    const char *file = NULL;
    og_error err;
    og_ork *ork = NULL;
    static og_rocket builtin;
    og_rocket *r;
    for (i = 0; i < argc; i++) {
        if (!strcmp(argv[i], "--json"))
            json = 1;
        else if (!strcmp(argv[i], "--example"))
            example = 1;
        else if (!strcmp(argv[i], "--motors") && i + 1 < argc && ndirs < 16)
            dirs[ndirs++] = argv[++i];
        else if (argv[i][0] == '-') {
            fprintf(stderr, "ogive info: unknown option '%s'\nusage: ogive info FILE.ork|--example [--json] [--motors DIR]\n", argv[i]);
            return 2;
        } else
            file = argv[i];
    }
    if (!file && !example) {
        fprintf(stderr, "usage: ogive info FILE.ork|--example [--json]\n");
        return 2;
    }
    if (file) {
        if (og_ork_load_summary(file, &ork, &err) != OG_OK) {
            fprintf(stderr, "ogive info: %s\n", err.message);
            return 1;
        }
        r = og_ork_rocket(ork);
    } else {
        if (og_example_simple(&builtin) != OG_OK) {
            fprintf(stderr, "ogive info: the example design failed to build\n");
            return 1;
        }
        r = &builtin;
    }
    if (og_layout_compute(r, &layout, &err) != OG_OK || og_mass_compute(r, &layout, &table, &err) != OG_OK) {
        fprintf(stderr, "ogive info: %s\n", err.message);
        og_ork_free(ork);
        return 1;
    }
    if (!with_motors(r, dirs, ndirs, &motor_mass, &motor_cg, motor_why, sizeof motor_why)) {
        motor_mass = NAN;
        motor_cg = NAN;
    }
    if (json)
        print_json(r, ork);
    else
        print_text(r, ork);
    og_ork_free(ork);
    return 0;
}

/* ---- ogive convert ---- */

static int ends_with(const char *s, const char *tail)
{
    size_t a = strlen(s), b = strlen(tail);
    return a >= b && !strcmp(s + a - b, tail);
}

int og_cmd_convert(int argc, char **argv)
{
    const char *in = NULL, *out = NULL, *container = NULL;
    int i;
    og_ork *ork;
    og_error err;
    og_container c;
    for (i = 0; i < argc; i++) {
        if (!strcmp(argv[i], "--container") && i + 1 < argc)
            container = argv[++i];
        else if (argv[i][0] == '-') {
            fprintf(stderr, "ogive convert: unknown option '%s'\n", argv[i]);
            return 2;
        } else if (!in)
            in = argv[i];
        else if (!out)
            out = argv[i];
        else {
            fprintf(stderr, "ogive convert: too many arguments\n");
            return 2;
        }
    }
    if (!in || !out) {
        fprintf(stderr, "usage: ogive convert IN.ork OUT.ork [--container plain|gzip|zip]\n");
        return 2;
    }
    if (og_ork_load(in, &ork, &err) != OG_OK) {
        fprintf(stderr, "ogive convert: %s\n", err.message);
        return 1;
    }
    c = og_ork_container(ork);
    if (container) {
        if (!strcmp(container, "plain"))
            c = OG_CONTAINER_PLAIN;
        else if (!strcmp(container, "gzip"))
            c = OG_CONTAINER_GZIP;
        else if (!strcmp(container, "zip"))
            c = OG_CONTAINER_ZIP;
        else {
            fprintf(stderr, "ogive convert: --container must be plain, gzip or zip\n");
            og_ork_free(ork);
            return 2;
        }
    } else if (ends_with(out, ".xml"))
        c = OG_CONTAINER_PLAIN;
    else if (ends_with(out, ".gz"))
        c = OG_CONTAINER_GZIP;
    else if (ends_with(out, ".zip"))
        c = OG_CONTAINER_ZIP;
    if (og_ork_save_as(ork, out, c, &err) != OG_OK) {
        fprintf(stderr, "ogive convert: %s\n", err.message);
        og_ork_free(ork);
        return 1;
    }
    og_ork_free(ork);
    return 0;
}
