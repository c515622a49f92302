/* ogive hil: hardware in the loop. Flies a .ork file's simulation with the rocket's sensors streamed
 * to a board over a serial link (docs/hil-protocol.md), acts on the board's commands, prints the
 * summary, the commands and the checks given, and exits 0 only when every check holds. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <getopt.h>
#include <limits.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#include "args.h"
#include "commands.h"
#include "fc-loop.h"
#include "flight-computer/fc-link.h"
#include "hil/hil-proto.h"
#include "hil/hil-run.h"
#include "hil/hil-serial.h"
#include "ogive/flight.h"
#include "ogive/fly.h"
#include "ogive/io.h"
#include "ogive/ork.h"

static hil_result result;
static og_sensor_config sensors;

static int usage(FILE *out)
{
    fprintf(out,
            "usage: ogive hil FILE.ork [--sim N] (--device PATH [--baud B] | --pty [--exec CMD] | --in-process)\n"
            "                 [--realtime] [--frame-rate HZ] [--latency S] [--timeout S] [--sensors FILE]\n"
            "                 [--seed S] [--pad-time S] [--max-time S] [--board-deploys] [--add-drogue D] [--main-altitude M]\n"
            "                 [--csv OUT.csv] [--record PREFIX] [--motors DIR]...\n"
            "                 [--check-drogue T] [--check-main ALT:H] [--check-no-fire-under-thrust]\n"
            "                 [--check-min-altitude A]\n"
            "  flies simulation N (from 1; default 1) with its sensors streamed to a board (docs/hil-protocol.md)\n"
            "  --device PATH     a serial device (default 115200 baud)\n"
            "  --pty             a new pseudo-terminal (its path is printed); --exec CMD runs CMD on it, {} in CMD\n"
            "                    replaced by the path (else appended)\n"
            "  --in-process      the reference flight computer (tools/flight-computer) through the same bytes\n"
            "  --realtime        paced by the wall clock (default: lock-step, waiting for each frame's ACK)\n"
            "  --frame-rate HZ   frames a second (default 100); --latency S: lock-step command delay (default 0)\n"
            "  --timeout S       lock-step: the longest wait for an ACK (default 5)\n"
            "  --sensors FILE    sensor parameters (docs/hil-protocol.md); default: common parts\n"
            "  --pad-time S      on the pad before ignition (default 2); --seed S: noise seed\n"
            "  --max-time S      ends the flight at S s at the latest\n"
            "  --board-deploys   no recovery device deploys by itself: the board deploys them\n"
            "  --add-drogue D    adds a drogue of D m (implies --board-deploys), as ogive-fc-demo does\n"
            "  --main-altitude M the in-process flight computer's main altitude (default 150)\n"
            "  --record PREFIX   PREFIX.tx (bytes to the board) and PREFIX.rx (bytes from it)\n"
            "  checks (exit status 1 when one fails): the first deployment within T s of apogee; the second at\n"
            "  ALT m +- H; no deployment while a motor thrusts; no deployment below A m\n");
    return out == stdout ? 0 : 2;
}

/* ---- strict numbers: the command line's one reader (args.c) ---- */

/* A value that is a number but not an allowed one (a baud rate that is no standard rate). */
static int bad_value(const char *option, const char *text, const char *range)
{
    og_args_name("hil");
    return og_args_error("%s '%s': must be %s", option, text, range);
}

static int real_arg(const char *option, const char *text, double lo, double hi, const char *range, double *out)
{
    (void)range; /* og_args_real names the range itself */
    og_args_name("hil");
    return og_args_real(option, text, lo, hi, out) ? 0 : 2;
}

static int long_arg(const char *option, const char *text, long lo, long hi, const char *range, long *out)
{
    (void)range;
    og_args_name("hil");
    return og_args_long(option, text, lo, hi, out) ? 0 : 2;
}

/* ---- the sensor file ---- */

static og_real *sensor_field(og_sensor_config *c, const char *key)
{
    static const char *const fields[] = { "rate_hz", "lsb", "range_min", "range_max", "noise_density", "bias",
                                          "latency_s" };
    int k, f;
    for (k = 0; k < OG_SENSOR_COUNT; k++) {
        const char *name = og_sensor_name((og_sensor_id)k);
        size_t n = strlen(name);
        if (strncmp(key, name, n) || key[n] != '.')
            continue;
        for (f = 0; f < 7; f++)
            if (!strcmp(key + n + 1, fields[f])) {
                og_sensor_model *m = &c->sensor[k];
                og_real *p[7] = { &m->rate_hz, &m->lsb, &m->range_min, &m->range_max, &m->noise_density, &m->bias,
                                  &m->latency_s };
                return p[f];
            }
    }
    if (!strcmp(key, "gps.velocity_sigma")) return &c->gps_velocity_sigma;
    if (!strcmp(key, "gps.fix_altitude")) return &c->gps_fix_altitude;
    if (!strcmp(key, "field.east")) return &c->field[0];
    if (!strcmp(key, "field.north")) return &c->field[1];
    if (!strcmp(key, "field.up")) return &c->field[2];
    if (!strcmp(key, "swing.length")) return &c->swing_length;
    if (!strcmp(key, "swing.amplitude")) return &c->swing_amplitude;
    if (!strcmp(key, "swing.decay")) return &c->swing_decay;
    if (!strcmp(key, "swing.spin")) return &c->swing_spin;
    return NULL;
}

/* Lines "KEY = VALUE", '#' comments, blank lines. Returns 0, or 2 after printing FILE:LINE: what. */
static int read_sensors(const char *path, og_sensor_config *c)
{
    FILE *f = fopen(path, "r");
    char line[256];
    int no = 0, k;
    if (!f) {
        fprintf(stderr, "ogive hil: %s: %s\n", path, strerror(errno));
        return 2;
    }
    while (fgets(line, sizeof line, f)) {
        char key[128], *eq, *p, *end, *hash = strchr(line, '#');
        og_real *field;
        double v;
        size_t n;
        no++;
        if (hash)
            *hash = '\0';
        for (p = line; *p == ' ' || *p == '\t'; p++)
            ;
        if (!*p || *p == '\n' || *p == '\r')
            continue;
        eq = strchr(p, '=');
        if (!eq) {
            fprintf(stderr, "ogive hil: %s:%d: expected KEY = VALUE\n", path, no);
            fclose(f);
            return 2;
        }
        n = (size_t)(eq - p);
        while (n > 0 && (p[n - 1] == ' ' || p[n - 1] == '\t'))
            n--;
        if (n >= sizeof key)
            n = sizeof key - 1;
        memcpy(key, p, n);
        key[n] = '\0';
        if (!(field = sensor_field(c, key))) {
            fprintf(stderr, "ogive hil: %s:%d: unknown key '%s' (sensors: baro.pressure, baro.temperature, accel.low, "
                            "accel.high, gyro, mag, gps, each .rate_hz .lsb .range_min .range_max .noise_density .bias "
                            ".latency_s; gps.velocity_sigma, gps.fix_altitude, field.east/north/up, swing.length/"
                            "amplitude/decay/spin)\n", path, no, key);
            fclose(f);
            return 2;
        }
        errno = 0;
        v = strtod(eq + 1, &end);
        while (*end == ' ' || *end == '\t' || *end == '\n' || *end == '\r')
            end++;
        if (end == eq + 1 || *end || errno == ERANGE || !isfinite(v)) {
            fprintf(stderr, "ogive hil: %s:%d: '%s' needs a number\n", path, no, key);
            fclose(f);
            return 2;
        }
        if ((strstr(key, ".rate_hz") && (v < 0 || v > 10000)) || (strstr(key, ".lsb") && v < 0) ||
            (strstr(key, ".noise_density") && v < 0) || (strstr(key, ".latency_s") && (v < 0 || v > 1))) {
            fprintf(stderr, "ogive hil: %s:%d: '%s' = %g is out of range (rates 0..10000 Hz, LSB and noise not "
                            "negative, latency 0..1 s)\n", path, no, key, v);
            fclose(f);
            return 2;
        }
        *field = (og_real)v;
    }
    fclose(f);
    for (k = 0; k < OG_SENSOR_COUNT; k++)
        if (!(c->sensor[k].range_min < c->sensor[k].range_max)) {
            fprintf(stderr, "ogive hil: %s: %s's range_min is not below its range_max\n", path,
                    og_sensor_name((og_sensor_id)k));
            return 2;
        }
    return 0;
}

/* ---- transports ---- */

typedef struct fd_link {
    int fd;
} fd_link;

static int fd_write(void *user, const uint8_t *bytes, size_t n)
{
    return hil_write_all(((fd_link *)user)->fd, bytes, n);
}

static long fd_read(void *user, uint8_t *buf, size_t size, int timeout_ms)
{
    return hil_read(((fd_link *)user)->fd, buf, size, timeout_ms);
}

/* the reference flight computer in this process: the bytes go through fc_link_feed */
typedef struct local_link {
    fc_link fc;
    uint8_t reply[1 << 16];
    size_t have, taken;
} local_link;

static local_link local;

static void local_reply(void *user, const uint8_t *bytes, size_t n)
{
    local_link *l = user;
    if (l->taken == l->have)
        l->taken = l->have = 0;
    if (l->have + n <= sizeof l->reply) {
        memcpy(l->reply + l->have, bytes, n);
        l->have += n;
    }
}

static int local_write(void *user, const uint8_t *bytes, size_t n)
{
    fc_link_feed(&((local_link *)user)->fc, bytes, n);
    return 0;
}

static long local_read(void *user, uint8_t *buf, size_t size, int timeout_ms)
{
    local_link *l = user;
    size_t n = l->have - l->taken;
    (void)timeout_ms;
    if (n > size)
        n = size;
    memcpy(buf, l->reply + l->taken, n);
    l->taken += n;
    return (long)n;
}

static pid_t spawn(const char *cmd, const char *pty)
{
    char line[2048];
    const char *mark = strstr(cmd, "{}");
    pid_t pid;
    if (mark)
        snprintf(line, sizeof line, "%.*s%s%s", (int)(mark - cmd), cmd, pty, mark + 2);
    else
        snprintf(line, sizeof line, "%s %s", cmd, pty);
    pid = fork();
    if (pid == 0) {
        execl("/bin/sh", "sh", "-c", line, (char *)NULL);
        _exit(127);
    }
    return pid;
}

/* ---- the design ---- */

static const char *command_name(uint8_t type)
{
    switch (type) {
    case HIL_MSG_DEPLOY: return "deploy";
    case HIL_MSG_IGNITE: return "ignite";
    case HIL_MSG_CANT: return "cant";
    case HIL_MSG_LOG: return "log";
    case HIL_MSG_STOP: return "stop";
    }
    return "?";
}

enum {
    OPT_SIM = 256, OPT_DEVICE, OPT_BAUD, OPT_PTY, OPT_EXEC, OPT_IN_PROCESS, OPT_REALTIME, OPT_FRAME_RATE,
    OPT_LATENCY, OPT_TIMEOUT, OPT_SENSORS, OPT_SEED, OPT_PAD_TIME, OPT_BOARD_DEPLOYS, OPT_ADD_DROGUE,
    OPT_MAIN_ALTITUDE, OPT_CSV, OPT_RECORD, OPT_MOTORS, OPT_CHECK_DROGUE, OPT_CHECK_MAIN, OPT_CHECK_THRUST,
    OPT_CHECK_MIN_ALT, OPT_MAX_TIME, OPT_HELP
};

int og_cmd_hil(int argc, char **argv)
{
    static const struct option opts[] = {
        { "sim", required_argument, NULL, OPT_SIM },
        { "device", required_argument, NULL, OPT_DEVICE },
        { "baud", required_argument, NULL, OPT_BAUD },
        { "pty", no_argument, NULL, OPT_PTY },
        { "exec", required_argument, NULL, OPT_EXEC },
        { "in-process", no_argument, NULL, OPT_IN_PROCESS },
        { "realtime", no_argument, NULL, OPT_REALTIME },
        { "frame-rate", required_argument, NULL, OPT_FRAME_RATE },
        { "latency", required_argument, NULL, OPT_LATENCY },
        { "timeout", required_argument, NULL, OPT_TIMEOUT },
        { "sensors", required_argument, NULL, OPT_SENSORS },
        { "seed", required_argument, NULL, OPT_SEED },
        { "pad-time", required_argument, NULL, OPT_PAD_TIME },
        { "board-deploys", no_argument, NULL, OPT_BOARD_DEPLOYS },
        { "add-drogue", required_argument, NULL, OPT_ADD_DROGUE },
        { "main-altitude", required_argument, NULL, OPT_MAIN_ALTITUDE },
        { "csv", required_argument, NULL, OPT_CSV },
        { "record", required_argument, NULL, OPT_RECORD },
        { "motors", required_argument, NULL, OPT_MOTORS },
        { "check-drogue", required_argument, NULL, OPT_CHECK_DROGUE },
        { "check-main", required_argument, NULL, OPT_CHECK_MAIN },
        { "check-no-fire-under-thrust", no_argument, NULL, OPT_CHECK_THRUST },
        { "check-min-altitude", required_argument, NULL, OPT_CHECK_MIN_ALT },
        { "max-time", required_argument, NULL, OPT_MAX_TIME },
        { "help", no_argument, NULL, OPT_HELP },
        { NULL, 0, NULL, 0 },
    };
    const char *file = NULL, *device = NULL, *exec_cmd = NULL, *sensors_file = NULL, *csv = NULL, *record = NULL;
    char *dirs[16];
    int ndirs = 0, pty = 0, in_process = 0, realtime = 0, board = 0, check_thrust = 0, c, r, failed = 0, links = 0;
    long sim_number = 1, baud = 115200, seed = 0;
    double max_time = 0, frame_rate = 100, latency = 0, timeout = 5, pad_time = 2, drogue = 0, main_altitude = 150;
    double check_drogue = NAN, check_main_alt = NAN, check_main_h = NAN, check_min_alt = NAN;
    og_ork *ork;
    og_ork_sim *s;
    og_error err;
    og_motordb *db;
    og_rocket *rocket;
    og_fly_options fo;
    og_fly *fly = NULL;
    const og_model *model;
    og_sim *sim;
    hil_options o;
    hil_transport link;
    fd_link fdl;
    int fd = -1, slave = -1;
    pid_t child = -1;
    char pty_path[256], note[512] = "", msg[256];
    og_recorder rec = { NULL, 0, 0, 0 };
    og_status st = OG_OK;
    uint16_t drogue_component = OG_NONE;
    int drogue_index = -1, main_index = -1, k;

    char **av = argv - 1; /* getopt wants a program name first: the command's */
    int ac = argc + 1;
    og_sensor_config_defaults(&sensors);
    optind = 1;
    opterr = 0;
    while ((c = getopt_long(ac, av, "-:", opts, NULL)) != -1) {
        switch (c) {
        case OPT_SIM: if (long_arg("--sim", optarg, 1, 1000, "a simulation number from 1", &sim_number)) return 2; break;
        case OPT_DEVICE: device = optarg; break;
        case OPT_BAUD:
            if (long_arg("--baud", optarg, 1, 4000000, "a standard rate (9600 ... 4000000)", &baud) || !hil_baud_ok(baud))
                return bad_value("--baud", optarg, "a standard rate: 9600, 19200, 38400, 57600, 115200, 230400, "
                                                   "460800, 500000, 921600, 1000000, 2000000, 3000000 or 4000000");
            break;
        case OPT_PTY: pty = 1; break;
        case OPT_EXEC: exec_cmd = optarg; break;
        case OPT_IN_PROCESS: in_process = 1; break;
        case OPT_REALTIME: realtime = 1; break;
        case OPT_FRAME_RATE:
            if (real_arg("--frame-rate", optarg, 0.1, 10000, "a rate within 0.1 and 10000 Hz", &frame_rate)) return 2;
            break;
        case OPT_LATENCY: if (real_arg("--latency", optarg, 0, 1, "within 0 and 1 s", &latency)) return 2; break;
        case OPT_TIMEOUT: if (real_arg("--timeout", optarg, 0.01, 3600, "within 0.01 and 3600 s", &timeout)) return 2; break;
        case OPT_SENSORS: sensors_file = optarg; break;
        case OPT_SEED: if (long_arg("--seed", optarg, 0, 4294967295L, "an integer within 0 and 4294967295", &seed)) return 2; break;
        case OPT_PAD_TIME: if (real_arg("--pad-time", optarg, 0, 600, "within 0 and 600 s", &pad_time)) return 2; break;
        case OPT_BOARD_DEPLOYS: board = 1; break;
        case OPT_ADD_DROGUE:
            if (real_arg("--add-drogue", optarg, 0.01, 10, "a diameter within 0.01 and 10 m", &drogue)) return 2;
            board = 1;
            break;
        case OPT_MAIN_ALTITUDE:
            if (real_arg("--main-altitude", optarg, 1, 100000, "within 1 and 100000 m", &main_altitude)) return 2;
            break;
        case OPT_CSV: csv = optarg; break;
        case OPT_RECORD: record = optarg; break;
        case OPT_MOTORS:
            if (ndirs >= 16) {
                fprintf(stderr, "ogive hil: --motors: at most 16 directories\n");
                return 2;
            }
            dirs[ndirs++] = optarg;
            break;
        case OPT_CHECK_DROGUE:
            if (real_arg("--check-drogue", optarg, 0, 1000, "a time within 0 and 1000 s", &check_drogue)) return 2;
            break;
        case OPT_CHECK_MAIN: {
            char *colon = strchr(optarg, ':'), a[64];
            if (!colon || (size_t)(colon - optarg) >= sizeof a)
                return bad_value("--check-main", optarg, "ALT:H, an altitude and a tolerance in m");
            memcpy(a, optarg, (size_t)(colon - optarg));
            a[colon - optarg] = '\0';
            if (real_arg("--check-main", a, 0, 100000, "ALT:H with ALT within 0 and 100000 m", &check_main_alt) ||
                real_arg("--check-main", colon + 1, 0, 100000, "ALT:H with H within 0 and 100000 m", &check_main_h))
                return 2;
            break;
        }
        case OPT_CHECK_THRUST: check_thrust = 1; break;
        case OPT_CHECK_MIN_ALT:
            if (real_arg("--check-min-altitude", optarg, -1000, 100000, "within -1000 and 100000 m", &check_min_alt))
                return 2;
            break;
        case OPT_MAX_TIME: if (real_arg("--max-time", optarg, 0.01, 100000, "within 0.01 and 100000 s", &max_time)) return 2; break;
        case OPT_HELP: return usage(stdout);
        case ':':
            fprintf(stderr, "ogive hil: %s needs a value\n", av[optind - 1]);
            return usage(stderr);
        case 1:
            if (file) {
                fprintf(stderr, "ogive hil: one design at a time ('%s' and '%s')\n", file, optarg);
                return usage(stderr);
            }
            file = optarg;
            break;
        default:
            fprintf(stderr, "ogive hil: unknown option '%s'\n", av[optind - 1]);
            return usage(stderr);
        }
    }
    links = (device != NULL) + pty + in_process;
    if (!file || links != 1) {
        if (file)
            fprintf(stderr, "ogive hil: give one of --device, --pty and --in-process\n");
        return usage(stderr);
    }
    if (exec_cmd && !pty) {
        fprintf(stderr, "ogive hil: --exec needs --pty\n");
        return 2;
    }
    if (sensors_file && read_sensors(sensors_file, &sensors) != 0)
        return 2;

    if (og_ork_load_summary(file, &ork, &err) != OG_OK) {
        fprintf(stderr, "ogive hil: %s\n", err.message);
        return 1;
    }
    if (sim_number > og_ork_sim_count(ork)) {
        fprintf(stderr, "ogive hil: --sim %ld: %s has %d simulations\n", sim_number, file, og_ork_sim_count(ork));
        og_ork_free(ork);
        return 2;
    }
    s = og_ork_sim_get(ork, (int)sim_number - 1);
    rocket = og_ork_rocket(ork);
    if (drogue > 0 && fc_loop_prepare(rocket, drogue, &drogue_component, &err) != OG_OK) {
        fprintf(stderr, "ogive hil: %s\n", err.message);
        og_ork_free(ork);
        return 1;
    }
    if (board)
        fc_loop_board_deploys(rocket);
    db = og_tool_motordb_for(dirs, ndirs, rocket);
    if (!db) {
        og_ork_free(ork);
        return 1;
    }
    memset(&fo, 0, sizeof fo);
    fo.seed = (uint32_t)seed;
    fo.pad_time = (og_real)pad_time;
    fo.max_time = (og_real)max_time;
    if ((st = og_ork_fly_new(ork, (int)sim_number - 1, db, &fo, &fly, &err)) != OG_OK ||
        (st = og_fly_compile(fly, &err)) != OG_OK) {
        og_fly_free(fly);
        fprintf(stderr, "ogive hil: %s\n", err.message);
        og_ork_free(ork);
        og_motordb_free(db);
        return 1;
    }
    model = og_fly_model(fly);
    og_copy_str(note, sizeof note, og_fly_warnings(fly));
    printf("%s\n  %s\n", file, s->name);
    for (k = 0; k < model->recovery_count; k++) {
        const og_component *comp = og_rocket_get_const(rocket, model->recovery[k].component);
        const char *name = comp ? og_rocket_text(rocket, comp->name) : NULL;
        printf("    recovery device %d: %s%s\n", k, name && name[0] ? name : "(unnamed)",
               model->recovery[k].deploy.event == OG_EVENT_NEVER ? " (the board deploys it)" : "");
        if (model->recovery[k].component == drogue_component)
            drogue_index = k;
        else if (main_index < 0)
            main_index = k;
    }
    for (k = 0; k < model->motor_count; k++)
        printf("    motor %d: %s %s\n", k, model->motors[k].motor->manufacturer, model->motors[k].motor->designation);

    memset(&o, 0, sizeof o);
    o.realtime = realtime;
    o.frame_rate = frame_rate;
    o.latency = latency;
    o.timeout = timeout;
    o.pad_time = pad_time;
    o.max_time = max_time;
    o.seed = (uint32_t)seed;
    o.recorder = csv ? &rec : NULL;
    o.log = stdout;
    if (record) {
        char path[1024];
        snprintf(path, sizeof path, "%s.tx", record);
        o.record_tx = fopen(path, "wb");
        snprintf(path, sizeof path, "%s.rx", record);
        o.record_rx = fopen(path, "wb");
        if (!o.record_tx || !o.record_rx) {
            fprintf(stderr, "ogive hil: --record %s: %s\n", record, strerror(errno));
            failed = 1;
            goto done;
        }
    }
    if (in_process) {
        fc_link_config fcc;
        memset(&fcc, 0, sizeof fcc);
        fcc.main_altitude_m = (float)main_altitude;
        fcc.drogue_device = (uint8_t)(drogue_index >= 0 ? drogue_index : 0);
        fcc.main_device = (uint8_t)(main_index >= 0 ? main_index : 0);
        if (pad_time > 0 && pad_time < 2)
            fcc.calibration_time_s = (float)(pad_time / 2);
        fc_link_init(&local.fc, &fcc, local_reply, &local);
        local.have = local.taken = 0;
        link.user = &local;
        link.write = local_write;
        link.read = local_read;
        printf("    board: the reference flight computer, in process (drogue device %d, main device %d)\n",
               fcc.drogue_device, fcc.main_device);
    } else {
        if (pty) {
            fd = hil_pty_open(pty_path, sizeof pty_path, &slave, msg, sizeof msg);
            if (fd >= 0) {
                printf("    pty: %s\n", pty_path);
                fflush(stdout);
                if (exec_cmd && (child = spawn(exec_cmd, pty_path)) < 0)
                    snprintf(msg, sizeof msg, "cannot run '%s': %s", exec_cmd, strerror(errno));
            }
        } else {
            fd = hil_serial_open(device, baud, msg, sizeof msg);
        }
        if (fd < 0 || (exec_cmd && child < 0)) {
            fprintf(stderr, "ogive hil: %s\n", msg);
            failed = 1;
            goto done;
        }
        fdl.fd = fd;
        link.user = &fdl;
        link.write = fd_write;
        link.read = fd_read;
    }
    printf("    pacing: %s, %g frames a second\n", realtime ? "real time" : "lock-step", frame_rate);
    fflush(stdout);

    st = hil_fly(fly, &sensors, &o, &link, &result, &err);
    sim = og_fly_sim(fly);
    if (st != OG_OK) {
        fprintf(stderr, "ogive hil: %s\n", err.message);
        failed = 1;
    }

    /* the summary, as ogive sim prints it */
    {
        static const char *const labels[7] = { "apogee m", "v max m/s", "a max m/s2", "t apogee s", "flight s",
                                               "landing m/s", "rod m/s" };
        double v[7];
        v[0] = (double)sim->summary.apogee;
        v[1] = (double)sim->summary.max_velocity;
        v[2] = (double)sim->summary.max_acceleration;
        v[3] = (double)sim->summary.apogee_time;
        v[4] = (double)sim->summary.flight_time;
        v[5] = (double)sim->summary.ground_hit_velocity;
        v[6] = (double)sim->summary.rod_velocity;
        for (k = 0; k < 7; k++)
            printf("    %-30s %12.3f\n", labels[k], v[k]);
        if (note[0])
            printf("    note: %s\n", note);
    }
    printf("  link: %ld frames, %ld samples, %d commands, %lu bad CRCs", result.frames, result.samples,
           result.command_count, result.crc_errors);
    if (realtime)
        printf(", %ld frames missed; reply latency min %.3f ms, median %.3f ms, 99th percentile %.3f ms (%ld replies)",
               result.missed, 1e3 * result.latency_min, 1e3 * result.latency_median, 1e3 * result.latency_p99,
               result.latency_count);
    printf("\n  commands:\n");
    for (k = 0; k < result.command_count; k++) {
        const hil_command *cm = &result.commands[k];
        if (cm->type == HIL_MSG_LOG)
            continue;
        printf("    %9.3f s  %-6s", cm->time, command_name(cm->type));
        if (cm->index >= 0)
            printf(" %d", cm->index);
        if (cm->type == HIL_MSG_CANT)
            printf(" %.4f rad", cm->value);
        printf("  (frame %.3f s)", cm->frame_time);
        if (isfinite(cm->altitude))
            printf("  %.2f m", cm->altitude);
        if (cm->status != OG_OK)
            printf("  refused: %s", og_status_str(cm->status));
        printf("\n");
    }

    /* the checks */
    {
        const hil_command *dep[2] = { NULL, NULL };
        int nd = 0, checks = 0;
        for (k = 0; k < result.command_count; k++) {
            const hil_command *cm = &result.commands[k];
            if (cm->type != HIL_MSG_DEPLOY || cm->status != OG_OK)
                continue;
            if (nd < 2)
                dep[nd] = cm;
            nd++;
            if (check_thrust && cm->thrust > 0) {
                printf("  FAIL: deployment of device %d at %.3f s under %.1f N of thrust\n", cm->index, cm->time,
                       cm->thrust);
                failed = 1;
            }
            if (!isnan(check_min_alt) && cm->altitude < check_min_alt) {
                printf("  FAIL: deployment of device %d at %.3f s at %.2f m, below %.2f m\n", cm->index, cm->time,
                       cm->altitude, check_min_alt);
                failed = 1;
            }
        }
        if (check_thrust || !isnan(check_min_alt))
            checks++;
        if (!isnan(check_drogue)) {
            checks++;
            if (!dep[0]) {
                printf("  FAIL: drogue: the board deployed nothing\n");
                failed = 1;
            } else {
                double dt = dep[0]->time - (double)sim->summary.apogee_time;
                printf("  %s: drogue at %.3f s, %+.3f s from apogee (%.3f s), allowed %g s\n",
                       fabs(dt) <= check_drogue ? "ok" : "FAIL", dep[0]->time, dt, (double)sim->summary.apogee_time,
                       check_drogue);
                failed |= !(fabs(dt) <= check_drogue);
            }
        }
        if (!isnan(check_main_alt)) {
            checks++;
            if (!dep[1]) {
                printf("  FAIL: main: the board deployed %d device(s), not two\n", nd);
                failed = 1;
            } else {
                double dh = dep[1]->altitude - check_main_alt;
                printf("  %s: main at %.3f s, %.2f m, %+.2f m from %.2f m, allowed %g m\n",
                       fabs(dh) <= check_main_h ? "ok" : "FAIL", dep[1]->time, dep[1]->altitude, dh, check_main_alt,
                       check_main_h);
                failed |= !(fabs(dh) <= check_main_h);
            }
        }
        if (checks)
            printf("  checks: %s\n", failed ? "FAILED" : "all hold");
    }
    if (csv && st == OG_OK && og_recorder_write_csv(&rec, csv, &err) != OG_OK) {
        fprintf(stderr, "ogive hil: %s\n", err.message);
        failed = 1;
    }

done:
    if (child > 0) {
        int status, waited = 0;
        while (waitpid(child, &status, WNOHANG) == 0 && waited < 40) {
            struct timespec ts = { 0, 50000000L };
            nanosleep(&ts, NULL);
            waited++;
        }
        if (waited >= 40) {
            kill(child, SIGTERM);
            waitpid(child, &status, 0);
        }
    }
    if (fd >= 0)
        close(fd);
    if (slave >= 0)
        close(slave);
    if (o.record_tx)
        fclose(o.record_tx);
    if (o.record_rx)
        fclose(o.record_rx);
    og_recorder_free(&rec);
    og_fly_free(fly);
    og_ork_free(ork);
    og_motordb_free(db);
    r = failed ? 1 : 0;
    return r;
}
