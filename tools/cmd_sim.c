/* ogive sim: fly a .ork file's simulations with their own conditions and set the results beside
 * OpenRocket's stored ones. */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "args.h"
#include "commands.h"
#include "json.h"
#include "ogive/ext.h"
#include "ogive/flight.h"
#include "ogive/fly.h"
#include "ogive/io.h"
#include "ogive/motorfile.h"
#include "ogive/ogive.h"
#include "ogive/ork.h"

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

static void json_figures(og_json *j, const char *key, const figures *f)
{
    double v[7];
    int i;
    figures_array(f, v);
    og_json_object(j, key);
    for (i = 0; i < 7; i++)
        og_json_number(j, keys[i], v[i]);
    og_json_end(j);
}

static int usage(FILE *out)
{
    fprintf(out, "usage: ogive sim FILE.ork|FILE.rkt [--sim N | --all | --motor NAME] [--csv OUT.csv] [--seed S]\n"
                 "                [--json] [--motors DIR]... [--motor-fallback none|nearest] [--drag spec|openrocket]\n"
                 "                [--no-extensions]\n"
                 "  flies the file's simulations (all by default; N counts from 1) with their conditions and\n"
                 "  prints ogive's summary beside OpenRocket's stored one, with the difference in percent;\n"
                 "  --motor-fallback nearest flies a motor the database lacks with the nearest of its class and\n"
                 "  diameter, and says so in the result (default none: the simulation is skipped);\n"
                 "  --drag openrocket flies OpenRocket's own drag choices where its code departs from the\n"
                 "  technical documentation (default spec);\n"
                 "  each simulation flies with its OpenRocket extensions (air start, roll control, stop ...),\n"
                 "  which are listed with what became of them; --no-extensions flies without any;\n"
                 "  --motor NAME (Estes_C6-5) flies that motor in every motor mount of the design under the\n"
                 "  default launch conditions instead of the file's simulations (a RockSim design has none)\n");
    return out == stdout ? 0 : 2;
}

/* --motor NAME: a configuration with that motor in every motor mount of the design, and a simulation
 * of it under the default launch conditions, for a design that brings none (a RockSim .rkt) or to fly
 * another motor. NAME is "Estes_C6-5", "Estes C6-5", "Estes/C6-5" or a designation alone; a delay
 * suffix ("-5", "-P" for plugged) sets the ejection delay, else the motor's first listed delay is
 * taken once the database is read (fill_motor_delay). Returns the simulation's index, or -1 after
 * printing why. */
static int add_motor_sim(og_ork *ork, const char *name, char *maker, size_t maker_size, char *designation,
                         size_t designation_size, double *delay)
{
    og_rocket *r = og_ork_rocket(ork);
    const char *sep = strpbrk(name, " /:_"), *dash;
    og_launch launch;
    og_error err;
    int config, index, mounts = 0;
    uint16_t k;
    char id[64], simname[160];

    if (sep) {
        size_t n = (size_t)(sep - name);
        og_copy_str(maker, n + 1 < maker_size ? n + 1 : maker_size, name);
        og_copy_str(designation, designation_size, sep + 1);
    } else {
        maker[0] = 0;
        og_copy_str(designation, designation_size, name);
    }
    *delay = NAN;
    dash = strrchr(designation, '-');
    if (dash && (dash[1] == 'P' || dash[1] == 'p') && !dash[2])
        *delay = (double)OG_MOTOR_PLUGGED;
    else if (dash && dash[1] >= '0' && dash[1] <= '9') {
        char *end;
        double d = strtod(dash + 1, &end);
        if (!*end)
            *delay = d;
    }
    snprintf(id, sizeof id, "ogive-motor-%s", name);
    if (og_rocket_add_config(r, id, &config, &err) != OG_OK) {
        fprintf(stderr, "ogive sim: --motor %s: %s\n", name, err.message);
        return -1;
    }
    if (og_rocket_set_config_name(r, config, name, &err) != OG_OK) {
        fprintf(stderr, "ogive sim: --motor %s: %s\n", name, err.message);
        return -1;
    }
    for (k = og_rocket_next(r, OG_ROOT, NULL); k != OG_NONE; k = og_rocket_next(r, k, NULL)) {
        const og_component *c = og_rocket_get_const(r, k);
        og_motor_slot slot;
        int is_mount = (c->kind == OG_KIND_BODY_TUBE && c->u.body_tube.mount.is_mount) ||
                       (c->kind == OG_KIND_INNER_TUBE && c->u.ring.mount.is_mount);
        if (!is_mount)
            continue;
        memset(&slot, 0, sizeof slot);
        slot.mount = k;
        slot.ignition_event = OG_EVENT_AUTOMATIC;
        slot.delay = (og_real)(isnan(*delay) ? 0 : *delay);
        if (og_rocket_set_motor(r, config, k, &slot) != OG_OK ||
            og_rocket_set_motor_names(r, config, k, maker, designation, "", &err) != OG_OK) {
            fprintf(stderr, "ogive sim: --motor %s: cannot put it in '%s'\n", name, og_rocket_text(r, c->name));
            return -1;
        }
        mounts++;
    }
    if (!mounts) {
        fprintf(stderr, "ogive sim: --motor %s: the design has no motor mount (make a body tube or inner tube one)\n",
                name);
        return -1;
    }
    og_launch_defaults(&launch);
    snprintf(simname, sizeof simname, "%s in %d mount%s", name, mounts, mounts == 1 ? "" : "s");
    if (og_ork_sim_add(ork, simname, config, &launch, &index, &err) != OG_OK) {
        fprintf(stderr, "ogive sim: --motor %s: %s\n", name, err.message);
        return -1;
    }
    return index;
}

/* The ejection delay of --motor's slots when its name gives none: the motor's first listed delay. */
static int fill_motor_delay(og_ork *ork, int sim, const og_motordb *db, const char *maker, const char *designation,
                            double delay)
{
    og_rocket *r = og_ork_rocket(ork);
    const og_ork_sim *s = og_ork_sim_get(ork, sim);
    size_t k = og_motordb_find(db, maker, designation);
    const og_motor *m = k == OG_MOTORDB_NONE ? NULL : og_motordb_get(db, k);
    int i;
    if (!m) {
        og_tool_no_motor("ogive sim: --motor", db, maker, designation, 3);
        return -1;
    }
    if (!isnan(delay) || !s || s->config < 0)
        return 0;
    for (i = 0; i < r->configs[s->config].slot_count; i++)
        r->configs[s->config].slots[i].delay = m->delay_count > 0 ? m->delays[0] : OG_MOTOR_PLUGGED;
    return 0;
}

/* The flight's series as CSV: to --csv's file (FILE-N.csv for each of several simulations), or where
 * a CSVSave extension puts it, simulation-NNN.csv in the working directory, the first free NNN, as
 * OpenRocket's. Returns 1 when it could not be written (the flight is flown, but what was asked for is
 * not written: a failure). */
static int write_csv(og_ork *ork, const char *csv, int only, int i, const og_fly_result *fr)
{
    char path[1024];
    og_error err;
    int many = og_ork_sim_count(ork) > 1 && only < 0;
    if (!csv) {
        int nnn;
        FILE *probe;
        for (nnn = 1; nnn < 1000; nnn++) {
            snprintf(path, sizeof path, "simulation-%03d.csv", nnn);
            if (!(probe = fopen(path, "r")))
                break;
            fclose(probe);
        }
    } else if (many) {
        const char *dot = strrchr(csv, '.');
        int stem = dot ? (int)(dot - csv) : (int)strlen(csv);
        snprintf(path, sizeof path, "%.*s-%d%s", stem, csv, i + 1, dot ? dot : "");
    } else
        snprintf(path, sizeof path, "%s", csv);
    if (og_ext_flight_write_csv(fr->ext, &fr->record, path, &err) != OG_OK) {
        fprintf(stderr, "ogive sim: %s\n", err.message);
        return 1;
    }
    return 0;
}

int og_cmd_sim(int argc, char **argv)
{
    static const struct option longopts[] = {
        { "json", no_argument, NULL, 'j' },          { "all", no_argument, NULL, 'a' },
        { "sim", required_argument, NULL, 'k' },     { "csv", required_argument, NULL, 'c' },
        { "seed", required_argument, NULL, 's' },    { "motors", required_argument, NULL, 'm' },
        { "motor-fallback", required_argument, NULL, 'f' }, { "help", no_argument, NULL, 'h' },
        { "drag", required_argument, NULL, 'd' },    { "no-extensions", no_argument, NULL, 'x' },
        { "motor", required_argument, NULL, 'M' },
        { NULL, 0, NULL, 0 },
    };
    const char *file = NULL, *csv = NULL, *motor = NULL;
    char motor_maker[OG_MAX_NAME * 2] = "", motor_designation[OG_MAX_NAME * 2] = "";
    double motor_delay = NAN;
    char **dirs = calloc((size_t)argc + 1, sizeof *dirs);
    int ndirs = 0, only = -1, json = 0, i, failed = 0, c, csv_failed = 0, drag = OG_DRAG_SPEC, no_ext = 0;
    unsigned long seed = 1;
    long pick, seed_arg;
    og_ork *ork;
    og_error err;
    og_motordb *db;
    og_motordb_fallback fallback = OG_MOTORDB_FALLBACK_NONE;
    og_json j;

    if (!dirs)
        return 1;
    og_args_begin("sim", argc, argv);
    while ((c = og_args_next("", longopts)) != -1) {
        const char *v = og_args_value();
        switch (c) {
        case 'j': json = 1; break;
        case 'x': no_ext = 1; break;
        case 'a': only = -1; break;
        case 'k':
            if (!og_args_long("--sim", v, 1, INT_MAX, &pick))
                goto usage;
            only = (int)pick - 1;
            break;
        case 'c':
            if (!*v) {
                og_args_error("--csv needs a file name");
                goto usage;
            }
            csv = v;
            break;
        case 's':
            if (!og_args_long("--seed", v, 1, 4294967295L, &seed_arg))
                goto usage;
            seed = (unsigned long)seed_arg;
            break;
        case 'm': dirs[ndirs++] = (char *)v; break;
        case 'M':
            if (!*v) {
                og_args_error("--motor needs a motor's name (Estes_C6-5)");
                goto usage;
            }
            motor = v;
            break;
        case 'd':
            if (!og_args_drag(v, &drag))
                goto usage;
            break;
        case 'f':
            if (!strcmp(v, "nearest"))
                fallback = OG_MOTORDB_FALLBACK_NEAREST;
            else if (strcmp(v, "none")) {
                og_args_error("--motor-fallback takes none or nearest, not '%s'", v);
                goto usage;
            }
            break;
        case 'h':
            free(dirs);
            return usage(stdout);
        default:
            goto usage;
        }
    }
    if (!og_args_design(-1, &file))
        goto usage;
    if (og_ork_load_summary(file, &ork, &err) != OG_OK) {
        fprintf(stderr, "ogive sim: %s\n", err.message);
        free(dirs);
        return 1;
    }
    if (motor) {
        if (only >= 0) {
            og_args_error("--motor flies a simulation of its own: no --sim with it");
            og_ork_free(ork);
            free(dirs);
            return OG_USAGE;
        }
        if ((only = add_motor_sim(ork, motor, motor_maker, sizeof motor_maker, motor_designation,
                                  sizeof motor_designation, &motor_delay)) < 0) {
            og_ork_free(ork);
            free(dirs);
            return 1;
        }
    }
    if (only >= og_ork_sim_count(ork)) {
        og_args_error("--sim %d: %s has %d simulation%s", only + 1, file, og_ork_sim_count(ork),
                      og_ork_sim_count(ork) == 1 ? "" : "s");
        og_ork_free(ork);
        free(dirs);
        return OG_USAGE;
    }
    db = og_tool_motordb_for(dirs, ndirs, og_ork_rocket(ork));
    if (!db) {
        og_ork_free(ork);
        free(dirs);
        return 1;
    }
    og_motordb_set_fallback(db, fallback);
    if (motor && fill_motor_delay(ork, only, db, motor_maker, motor_designation, motor_delay) != 0) {
        og_ork_free(ork);
        og_motordb_free(db);
        free(dirs);
        return 1;
    }
    if (json) {
        og_json_start(&j, stdout);
        og_json_object(&j, NULL);
        og_json_string(&j, "file", file);
        og_json_string(&j, "drag_model", og_args_drag_name(drag));
        og_tool_json_load_warnings(&j, "load_warnings", ork);
        og_json_array(&j, "simulations");
    } else {
        og_tool_load_warnings(ork);
        if (drag != OG_DRAG_SPEC)
            printf("%s (--drag %s)\n", file, og_args_drag_name(drag));
        else
            printf("%s\n", file);
        printf("  %-30s %-9s %12s %12s %8s\n", "simulation", "", "ogive", "OpenRocket", "diff");
    }
    for (i = 0; i < og_ork_sim_count(ork); i++) {
        const og_ork_sim *s = og_ork_sim_get(ork, i);
        const char *status = "ok";
        char note[512] = "", reason[512] = "";
        int ran = 0, has_figures = 0; /* flown to its end; its figures are a flight's (it left the pad) */
        figures mine, theirs;
        og_fly_options fo;
        og_fly_result fr;
        const og_sim_summary *sum = &fr.summary;
        const og_ext_flight *xf;
        const og_model *model;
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
        memset(&fo, 0, sizeof fo);
        fo.seed = (uint32_t)seed;
        fo.drag_model = drag;
        fo.no_extensions = no_ext;
        fo.record = csv != NULL; /* or a CSVSave extension asks for it */
        if (og_ork_fly(ork, i, db, &fo, &fr, &err) != OG_OK) {
            /* a flight that cannot start fails, as OpenRocket's simulation fails when an extension cannot
             * start; one whose motor or configuration is missing is skipped */
            status = fr.skipped ? "skipped" : "failed";
            snprintf(reason, sizeof reason, "%s", err.message[0] ? err.message : "the flight failed to simulate");
        } else {
            int flown = sum->outcome == OG_FLIGHT_FLEW;
            ran = 1;
            if (!flown) {
                /* a flight that never left the pad, or did not come down, is not "ok" */
                status = og_flight_outcome_str(sum->outcome);
                snprintf(reason, sizeof reason, "%s", fr.explanation);
            }
            has_figures = flown || sum->outcome == OG_FLIGHT_ROD_NOT_CLEARED || sum->outcome == OG_FLIGHT_NOT_LANDED;
            mine.apogee = (double)sum->apogee;
            mine.max_velocity = (double)sum->max_velocity;
            mine.max_acceleration = (double)sum->max_acceleration;
            mine.time_to_apogee = (double)sum->apogee_time;
            mine.flight_time = (double)sum->flight_time;
            mine.ground_hit_velocity = (double)sum->ground_hit_velocity;
            mine.rod_velocity = (double)sum->rod_velocity;
            if (fr.differs) {
                status = "differs";
                snprintf(reason, sizeof reason,
                         "an extension OpenRocket would run was not run: the result will differ from OpenRocket's");
            }
            if (csv || og_ext_flight_wants_csv(fr.ext))
                csv_failed |= write_csv(ork, csv, only, i, &fr);
        }
        snprintf(note, sizeof note, "%s", fr.warnings);
        xf = fr.ext;
        model = fr.model;
        if (strcmp(status, "ok"))
            failed |= !strcmp(status, "failed");
        if (json) {
            og_json_object(&j, NULL);
            og_json_string(&j, "name", s->name);
            og_json_int(&j, "simulation", i + 1);
            og_json_string(&j, "status", status);
            if (reason[0])
                og_json_string(&j, "reason", reason);
            if (note[0])
                og_json_string(&j, "note", note);
            og_json_array(&j, "extensions");
            for (k = 0; k < og_ext_flight_report_count(xf); k++) {
                const og_ext_report *r = og_ext_flight_report(xf, k);
                og_json_object(&j, NULL);
                og_json_string(&j, "kind", og_ext_kind_str(r->kind));
                og_json_string(&j, "id", r->id);
                og_json_string(&j, "outcome", og_ext_outcome_str(r->outcome));
                og_json_string(&j, "text", r->text);
                og_json_end(&j);
            }
            og_json_end(&j);
            if (has_figures) {
                json_figures(&j, "ogive", &mine);
                og_json_int(&j, "steps", sum->steps);
            }
            if (s->has_stored)
                json_figures(&j, "openrocket", &theirs);
            og_json_array(&j, "events");
            for (k = 0; ran && k < sum->event_count; k++) {
                og_json_object(&j, NULL);
                og_json_string(&j, "type", og_sim_event_str(sum->events[k].type));
                og_json_number(&j, "time_s", (double)sum->events[k].time);
                og_json_int(&j, "branch", sum->events[k].branch);
                if (sum->events[k].branch > 0 && sum->events[k].branch < model->stage_count)
                    og_json_string(&j, "branch_stage",
                                   og_rocket_text(model->rocket, model->rocket->components[model->stages[sum->events[k].branch]].name));
                og_json_end(&j);
            }
            og_json_end(&j);
            og_json_end(&j);
        } else {
            static const char *const labels[7] = { "apogee m", "v max m/s", "a max m/s2", "t apogee s", "flight s",
                                                   "landing m/s", "rod m/s" };
            double a[7], b[7];
            printf("  %s\n", s->name);
            if (strcmp(status, "ok"))
                printf("    %s: %s\n", status, reason);
            for (k = 0; k < og_ext_flight_report_count(xf); k++) {
                const og_ext_report *r = og_ext_flight_report(xf, k);
                printf("    extension %s: %s\n", og_ext_outcome_str(r->outcome), r->text);
            }
            if (has_figures) {
                figures_array(&mine, a);
                figures_array(&theirs, b);
                for (k = 0; k < 7; k++) {
                    if (isfinite(a[k]))
                        printf("    %-30s %12.3f", labels[k], a[k]);
                    else
                        printf("    %-30s %12s", labels[k], "-");
                    if (s->has_stored && isfinite(a[k]) && isfinite(b[k]) && b[k] != 0)
                        printf(" %12.3f %+7.2f%%\n", b[k], 100.0 * (a[k] - b[k]) / b[k]);
                    else
                        printf(" %12s\n", "-");
                }
                if (note[0])
                    printf("    note: %s\n", note);
                /* the stages that flew on on their own (a booster set: pods-and-boosters.md 6.4) */
                for (k = 0; ran && k < sum->event_count; k++)
                    if (sum->events[k].type == OG_SIM_GROUND_HIT && sum->events[k].branch > 0 &&
                        sum->events[k].branch < model->stage_count)
                        printf("    branch '%s' (stage %d) lands at %.3f s\n",
                               og_rocket_text(model->rocket,
                                              model->rocket->components[model->stages[sum->events[k].branch]].name),
                               sum->events[k].branch + 1, (double)sum->events[k].time);
            }
        }
        og_fly_result_free(&fr);
    }
    if (json) {
        og_json_end(&j);
        og_json_end(&j);
        og_json_finish(&j);
    }
    og_ork_free(ork);
    og_motordb_free(db);
    free(dirs);
    return failed || csv_failed ? 1 : 0;
usage:
    free(dirs);
    return usage(stderr);
}
