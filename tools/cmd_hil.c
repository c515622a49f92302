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

/* ==== options ======================================================================================== */

enum {
    OPT_SIM = 256, OPT_DEVICE, OPT_BAUD, OPT_PTY, OPT_EXEC, OPT_IN_PROCESS, OPT_REALTIME, OPT_FRAME_RATE,
    OPT_LATENCY, OPT_TIMEOUT, OPT_SENSORS, OPT_SEED, OPT_PAD_TIME, OPT_BOARD_DEPLOYS, OPT_ADD_DROGUE,
    OPT_MAIN_ALTITUDE, OPT_CSV, OPT_RECORD, OPT_MOTORS, OPT_CHECK_DROGUE, OPT_CHECK_MAIN, OPT_CHECK_THRUST,
    OPT_CHECK_MIN_ALT, OPT_MAX_TIME
};

static const og_option options[] = {
    { "sim", 0, "N", "fly simulation N (from 1; default 1)", OPT_SIM },
    { "device", 0, "PATH", "the board on a serial device", OPT_DEVICE },
    { "baud", 0, "B", "the serial device's rate (a standard one; default 115200)", OPT_BAUD },
    { "pty", 0, NULL, "the board on a new pseudo-terminal (its path is printed)", OPT_PTY },
    { "exec", 0, "CMD", "with --pty: runs CMD on it, {} in CMD replaced by its path (else appended)", OPT_EXEC },
    { "in-process", 0, NULL, "the reference flight computer (tools/flight-computer) through the same bytes",
      OPT_IN_PROCESS },
    { "realtime", 0, NULL, "paced by the wall clock (default: lock-step, waiting for each frame's ACK)",
      OPT_REALTIME },
    { "frame-rate", 0, "HZ", "frames a second (0.1 to 10000; default 100)", OPT_FRAME_RATE },
    { "latency", 0, "S", "lock-step: a command acts this long after its frame (0 to 1 s; default 0)", OPT_LATENCY },
    { "timeout", 0, "S", "lock-step: the longest wait for an ACK (0.01 to 3600 s; default 5)", OPT_TIMEOUT },
    { "sensors", 0, "FILE", "sensor parameters (docs/hil-protocol.md); default: common parts", OPT_SENSORS },
    { "seed", 0, "S", "the noise seed (0 to 4294967295; default 0, the launch conditions')", OPT_SEED },
    { "pad-time", 0, "S", "on the pad before ignition (0 to 600 s; default 2)", OPT_PAD_TIME },
    { "max-time", 0, "S", "ends the flight at S s at the latest (0.01 to 100000)", OPT_MAX_TIME },
    { "board-deploys", 0, NULL, "no recovery device deploys by itself: the board deploys them", OPT_BOARD_DEPLOYS },
    { "add-drogue", 0, "D", "adds a drogue of D m (implies --board-deploys), as ogive-fc-demo does",
      OPT_ADD_DROGUE },
    { "main-altitude", 0, "M", "the in-process flight computer's main altitude (default 150 m)",
      OPT_MAIN_ALTITUDE },
    { "csv", 0, "OUT.csv", "write the flight's time series", OPT_CSV },
    { "record", 0, "PREFIX", "write PREFIX.tx (the bytes to the board) and PREFIX.rx (from it)", OPT_RECORD },
    { "motors", 0, "DIR", "add a directory of motor files to the database (at most 16)", OPT_MOTORS },
    { "check-drogue", 0, "T", "check: the first deployment within T s of apogee", OPT_CHECK_DROGUE },
    { "check-main", 0, "ALT:H", "check: the second deployment at ALT m +- H", OPT_CHECK_MAIN },
    { "check-no-fire-under-thrust", 0, NULL, "check: no deployment while a motor thrusts", OPT_CHECK_THRUST },
    { "check-min-altitude", 0, "A", "check: no deployment below A m", OPT_CHECK_MIN_ALT },
    { NULL, 0, NULL, NULL, 0 },
};

const og_command og_command_hil = {
    "hil", "FILE.ork (--device PATH | --pty [--exec CMD] | --in-process)", "hardware in the loop",
    "flies a simulation with its sensors streamed to a board (docs/hil-protocol.md) and acts on what "
    "it answers; the checks make the exit status 1 when one fails",
    options, og_cmd_hil,
};

/* What the command line asks. */
typedef struct hil_args {
    const char *file, *device, *exec_cmd, *sensors_file, *csv, *record;
    char *dirs[16];
    int ndirs, pty, in_process, realtime, board, check_thrust;
    long sim_number, baud, seed;
    double max_time, frame_rate, latency, timeout, pad_time, drogue, main_altitude;
    double check_drogue, check_main_alt, check_main_h, check_min_alt;
} hil_args;

/* --check-main ALT:H: 0, or 2 after saying what is wrong. */
static int check_main_arg(hil_args *a, const char *v)
{
    char *colon = strchr(v, ':'), alt[64];
    if (!colon || (size_t)(colon - v) >= sizeof alt)
        return bad_value("--check-main", v, "ALT:H, an altitude and a tolerance in m");
    memcpy(alt, v, (size_t)(colon - v));
    alt[colon - v] = '\0';
    if (real_arg("--check-main", alt, 0, 100000, "ALT:H with ALT within 0 and 100000 m", &a->check_main_alt) ||
        real_arg("--check-main", colon + 1, 0, 100000, "ALT:H with H within 0 and 100000 m", &a->check_main_h))
        return 2;
    return 0;
}

/* One option's value into a: 0, or 2 after saying what is wrong. */
static int take_option(hil_args *a, int c, const char *v)
{
    switch (c) {
    case OPT_SIM: return long_arg("--sim", v, 1, 1000, "a simulation number from 1", &a->sim_number);
    case OPT_DEVICE: a->device = v; return 0;
    case OPT_BAUD:
        if (long_arg("--baud", v, 1, 4000000, "a standard rate (9600 ... 4000000)", &a->baud) || !hil_baud_ok(a->baud))
            return bad_value("--baud", v, "a standard rate: 9600, 19200, 38400, 57600, 115200, 230400, "
                                          "460800, 500000, 921600, 1000000, 2000000, 3000000 or 4000000");
        return 0;
    case OPT_PTY: a->pty = 1; return 0;
    case OPT_EXEC: a->exec_cmd = v; return 0;
    case OPT_IN_PROCESS: a->in_process = 1; return 0;
    case OPT_REALTIME: a->realtime = 1; return 0;
    case OPT_FRAME_RATE: return real_arg("--frame-rate", v, 0.1, 10000, "a rate within 0.1 and 10000 Hz", &a->frame_rate);
    case OPT_LATENCY: return real_arg("--latency", v, 0, 1, "within 0 and 1 s", &a->latency);
    case OPT_TIMEOUT: return real_arg("--timeout", v, 0.01, 3600, "within 0.01 and 3600 s", &a->timeout);
    case OPT_SENSORS: a->sensors_file = v; return 0;
    case OPT_SEED: return long_arg("--seed", v, 0, 4294967295L, "an integer within 0 and 4294967295", &a->seed);
    case OPT_PAD_TIME: return real_arg("--pad-time", v, 0, 600, "within 0 and 600 s", &a->pad_time);
    case OPT_BOARD_DEPLOYS: a->board = 1; return 0;
    case OPT_ADD_DROGUE:
        a->board = 1;
        return real_arg("--add-drogue", v, 0.01, 10, "a diameter within 0.01 and 10 m", &a->drogue);
    case OPT_MAIN_ALTITUDE: return real_arg("--main-altitude", v, 1, 100000, "within 1 and 100000 m", &a->main_altitude);
    case OPT_CSV: a->csv = v; return 0;
    case OPT_RECORD: a->record = v; return 0;
    case OPT_MOTORS:
        if (a->ndirs >= 16) {
            fprintf(stderr, "ogive hil: --motors: at most 16 directories\n");
            return 2;
        }
        a->dirs[a->ndirs++] = (char *)v;
        return 0;
    case OPT_CHECK_DROGUE: return real_arg("--check-drogue", v, 0, 1000, "a time within 0 and 1000 s", &a->check_drogue);
    case OPT_CHECK_MAIN: return check_main_arg(a, v);
    case OPT_CHECK_THRUST: a->check_thrust = 1; return 0;
    case OPT_CHECK_MIN_ALT:
        return real_arg("--check-min-altitude", v, -1000, 100000, "within -1000 and 100000 m", &a->check_min_alt);
    case OPT_MAX_TIME: return real_arg("--max-time", v, 0.01, 100000, "within 0.01 and 100000 s", &a->max_time);
    default: return og_args_help(&og_command_hil, stderr);
    }
}

/* Reads the command line into a (and the sensor file): -1 to go on, else the exit status. */
static int parse(hil_args *a, int argc, char **argv)
{
    int c, st;
    og_args_start(&og_command_hil, argc, argv);
    while ((c = og_args_option()) != -1) {
        if (c == OG_ARGS_HELP)
            return og_args_help(&og_command_hil, stdout);
        if ((st = take_option(a, c, og_args_value())) != 0)
            return st;
    }
    if (!og_args_design(-1, &a->file))
        return og_args_help(&og_command_hil, stderr);
    if ((a->device != NULL) + a->pty + a->in_process != 1) {
        fprintf(stderr, "ogive hil: give one of --device, --pty and --in-process\n");
        return og_args_help(&og_command_hil, stderr);
    }
    if (a->exec_cmd && !a->pty) {
        fprintf(stderr, "ogive hil: --exec needs --pty\n");
        return 2;
    }
    if (a->sensors_file && read_sensors(a->sensors_file, &sensors) != 0)
        return 2;
    return -1;
}

/* ==== run ============================================================================================ */

/* What the run holds. */
typedef struct hil_job {
    og_ork *ork;
    og_ork_sim *s;
    og_motordb *db;
    og_fly *fly;
    const og_model *model;
    og_sim *sim;
    hil_options o;
    hil_transport link;
    fd_link fdl;
    int fd, slave;
    pid_t child;
    og_recorder rec;
    int drogue_index, main_index;
} hil_job;

/* The design, the board's part in it, the motors, the flight made: -1 to go on, else the exit status. */
static int prepare(const hil_args *a, hil_job *h)
{
    og_fly_options fo;
    og_error err;
    og_rocket *rocket;
    uint16_t drogue_component = OG_NONE;
    int k;
    if (og_ork_load_summary(a->file, &h->ork, &err) != OG_OK) {
        fprintf(stderr, "ogive hil: %s\n", err.message);
        return 1;
    }
    if (a->sim_number > og_ork_sim_count(h->ork)) {
        fprintf(stderr, "ogive hil: --sim %ld: %s has %d simulations\n", a->sim_number, a->file,
                og_ork_sim_count(h->ork));
        return 2;
    }
    h->s = og_ork_sim_get(h->ork, (int)a->sim_number - 1);
    rocket = og_ork_rocket(h->ork);
    if (a->drogue > 0 && fc_loop_prepare(rocket, a->drogue, &drogue_component, &err) != OG_OK) {
        fprintf(stderr, "ogive hil: %s\n", err.message);
        return 1;
    }
    if (a->board)
        fc_loop_board_deploys(rocket);
    if (!(h->db = og_tool_motordb_for((char **)a->dirs, a->ndirs, rocket)))
        return 1;
    memset(&fo, 0, sizeof fo);
    fo.seed = (uint32_t)a->seed;
    fo.pad_time = (og_real)a->pad_time;
    fo.max_time = (og_real)a->max_time;
    if (og_ork_fly_new(h->ork, (int)a->sim_number - 1, h->db, &fo, &h->fly, &err) != OG_OK ||
        og_fly_compile(h->fly, &err) != OG_OK) {
        fprintf(stderr, "ogive hil: %s\n", err.message);
        return 1;
    }
    h->model = og_fly_model(h->fly);
    printf("%s\n  %s\n", a->file, h->s->name);
    for (k = 0; k < h->model->recovery_count; k++) {
        const og_component *comp = og_rocket_get_const(rocket, h->model->recovery[k].component);
        const char *name = comp ? og_rocket_text(rocket, comp->name) : NULL;
        printf("    recovery device %d: %s%s\n", k, name && name[0] ? name : "(unnamed)",
               h->model->recovery[k].deploy.event == OG_EVENT_NEVER ? " (the board deploys it)" : "");
        if (h->model->recovery[k].component == drogue_component)
            h->drogue_index = k;
        else if (h->main_index < 0)
            h->main_index = k;
    }
    for (k = 0; k < h->model->motor_count; k++)
        printf("    motor %d: %s %s\n", k, h->model->motors[k].motor->manufacturer,
               h->model->motors[k].motor->designation);
    return -1;
}

/* The pacing and the records: 1, or 0 after saying why. */
static int set_options(const hil_args *a, hil_job *h)
{
    memset(&h->o, 0, sizeof h->o);
    h->o.realtime = a->realtime;
    h->o.frame_rate = a->frame_rate;
    h->o.latency = a->latency;
    h->o.timeout = a->timeout;
    h->o.pad_time = a->pad_time;
    h->o.max_time = a->max_time;
    h->o.seed = (uint32_t)a->seed;
    h->o.recorder = a->csv ? &h->rec : NULL;
    h->o.log = stdout;
    if (a->record) {
        char path[1024];
        snprintf(path, sizeof path, "%s.tx", a->record);
        h->o.record_tx = fopen(path, "wb");
        snprintf(path, sizeof path, "%s.rx", a->record);
        h->o.record_rx = fopen(path, "wb");
        if (!h->o.record_tx || !h->o.record_rx) {
            fprintf(stderr, "ogive hil: --record %s: %s\n", a->record, strerror(errno));
            return 0;
        }
    }
    return 1;
}

/* The link to the board: in process, a pseudo-terminal (and its program) or a serial device. 1, or 0
 * after saying why. */
static int open_link(const hil_args *a, hil_job *h)
{
    char pty_path[256], msg[256] = "";
    if (a->in_process) {
        fc_link_config fcc;
        memset(&fcc, 0, sizeof fcc);
        fcc.main_altitude_m = (float)a->main_altitude;
        fcc.drogue_device = (uint8_t)(h->drogue_index >= 0 ? h->drogue_index : 0);
        fcc.main_device = (uint8_t)(h->main_index >= 0 ? h->main_index : 0);
        if (a->pad_time > 0 && a->pad_time < 2)
            fcc.calibration_time_s = (float)(a->pad_time / 2);
        fc_link_init(&local.fc, &fcc, local_reply, &local);
        local.have = local.taken = 0;
        h->link.user = &local;
        h->link.write = local_write;
        h->link.read = local_read;
        printf("    board: the reference flight computer, in process (drogue device %d, main device %d)\n",
               fcc.drogue_device, fcc.main_device);
        return 1;
    }
    if (a->pty) {
        h->fd = hil_pty_open(pty_path, sizeof pty_path, &h->slave, msg, sizeof msg);
        if (h->fd >= 0) {
            printf("    pty: %s\n", pty_path);
            fflush(stdout);
            if (a->exec_cmd && (h->child = spawn(a->exec_cmd, pty_path)) < 0)
                snprintf(msg, sizeof msg, "cannot run '%s': %s", a->exec_cmd, strerror(errno));
        }
    } else
        h->fd = hil_serial_open(a->device, a->baud, msg, sizeof msg);
    if (h->fd < 0 || (a->exec_cmd && h->child < 0)) {
        fprintf(stderr, "ogive hil: %s\n", msg);
        return 0;
    }
    h->fdl.fd = h->fd;
    h->link.user = &h->fdl;
    h->link.write = fd_write;
    h->link.read = fd_read;
    return 1;
}

/* ==== print =========================================================================================== */

/* The summary, as ogive sim prints it, and the link's figures. */
static void print_flight(const hil_args *a, const hil_job *h)
{
    static const char *const labels[7] = { "apogee m", "v max m/s", "a max m/s2", "t apogee s", "flight s",
                                           "landing m/s", "rod m/s" };
    const og_sim_summary *sum = &h->sim->summary;
    const char *note = og_fly_warnings(h->fly);
    double v[7];
    int k;
    v[0] = (double)sum->apogee;
    v[1] = (double)sum->max_velocity;
    v[2] = (double)sum->max_acceleration;
    v[3] = (double)sum->apogee_time;
    v[4] = (double)sum->flight_time;
    v[5] = (double)sum->ground_hit_velocity;
    v[6] = (double)sum->rod_velocity;
    for (k = 0; k < 7; k++)
        printf("    %-30s %12.3f\n", labels[k], v[k]);
    if (note[0])
        printf("    note: %s\n", note);
    printf("  link: %ld frames, %ld samples, %d commands, %lu bad CRCs", result.frames, result.samples,
           result.command_count, result.crc_errors);
    if (a->realtime)
        printf(", %ld frames missed; reply latency min %.3f ms, median %.3f ms, 99th percentile %.3f ms (%ld replies)",
               result.missed, 1e3 * result.latency_min, 1e3 * result.latency_median, 1e3 * result.latency_p99,
               result.latency_count);
    printf("\n");
}

static void print_commands(void)
{
    int k;
    printf("  commands:\n");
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
}

/* The drogue and main checks on the first two deployments: 1 when one fails. */
static int check_deployments(const hil_args *a, const hil_job *h, const hil_command *const dep[2], int nd)
{
    double apogee = (double)h->sim->summary.apogee_time;
    int failed = 0;
    if (!isnan(a->check_drogue)) {
        if (!dep[0]) {
            printf("  FAIL: drogue: the board deployed nothing\n");
            failed = 1;
        } else {
            double dt = dep[0]->time - apogee;
            printf("  %s: drogue at %.3f s, %+.3f s from apogee (%.3f s), allowed %g s\n",
                   fabs(dt) <= a->check_drogue ? "ok" : "FAIL", dep[0]->time, dt, apogee, a->check_drogue);
            failed |= !(fabs(dt) <= a->check_drogue);
        }
    }
    if (!isnan(a->check_main_alt)) {
        if (!dep[1]) {
            printf("  FAIL: main: the board deployed %d device(s), not two\n", nd);
            failed = 1;
        } else {
            double dh = dep[1]->altitude - a->check_main_alt;
            printf("  %s: main at %.3f s, %.2f m, %+.2f m from %.2f m, allowed %g m\n",
                   fabs(dh) <= a->check_main_h ? "ok" : "FAIL", dep[1]->time, dep[1]->altitude, dh, a->check_main_alt,
                   a->check_main_h);
            failed |= !(fabs(dh) <= a->check_main_h);
        }
    }
    return failed;
}

/* The checks asked for: 1 when one fails (each printed). `failed`: what failed before them. */
static int print_checks(const hil_args *a, const hil_job *h, int failed)
{
    const hil_command *dep[2] = { NULL, NULL };
    int nd = 0, k, checks = 0;
    for (k = 0; k < result.command_count; k++) {
        const hil_command *cm = &result.commands[k];
        if (cm->type != HIL_MSG_DEPLOY || cm->status != OG_OK)
            continue;
        if (nd < 2)
            dep[nd] = cm;
        nd++;
        if (a->check_thrust && cm->thrust > 0) {
            printf("  FAIL: deployment of device %d at %.3f s under %.1f N of thrust\n", cm->index, cm->time,
                   cm->thrust);
            failed = 1;
        }
        if (!isnan(a->check_min_alt) && cm->altitude < a->check_min_alt) {
            printf("  FAIL: deployment of device %d at %.3f s at %.2f m, below %.2f m\n", cm->index, cm->time,
                   cm->altitude, a->check_min_alt);
            failed = 1;
        }
    }
    checks = (a->check_thrust || !isnan(a->check_min_alt)) + !isnan(a->check_drogue) + !isnan(a->check_main_alt);
    failed |= check_deployments(a, h, dep, nd);
    if (checks)
        printf("  checks: %s\n", failed ? "FAILED" : "all hold");
    return failed;
}

/* ==== the command ===================================================================================== */

static void job_free(hil_job *h)
{
    if (h->child > 0) {
        int status, waited = 0;
        while (waitpid(h->child, &status, WNOHANG) == 0 && waited < 40) {
            struct timespec ts = { 0, 50000000L };
            nanosleep(&ts, NULL);
            waited++;
        }
        if (waited >= 40) {
            kill(h->child, SIGTERM);
            waitpid(h->child, &status, 0);
        }
    }
    if (h->fd >= 0)
        close(h->fd);
    if (h->slave >= 0)
        close(h->slave);
    if (h->o.record_tx)
        fclose(h->o.record_tx);
    if (h->o.record_rx)
        fclose(h->o.record_rx);
    og_recorder_free(&h->rec);
    og_fly_free(h->fly);
    if (h->ork)
        og_ork_free(h->ork);
    if (h->db)
        og_motordb_free(h->db);
}

/* Flies it with the board and prints what came of it: the exit status. */
static int fly(const hil_args *a, hil_job *h)
{
    og_error err;
    og_status st;
    int failed = 0;
    printf("    pacing: %s, %g frames a second\n", a->realtime ? "real time" : "lock-step", a->frame_rate);
    fflush(stdout);
    st = hil_fly(h->fly, &sensors, &h->o, &h->link, &result, &err);
    h->sim = og_fly_sim(h->fly);
    if (st != OG_OK) {
        fprintf(stderr, "ogive hil: %s\n", err.message);
        failed = 1;
    }
    print_flight(a, h);
    print_commands();
    failed = print_checks(a, h, failed);
    if (a->csv && st == OG_OK && og_recorder_write_csv(&h->rec, a->csv, &err) != OG_OK) {
        fprintf(stderr, "ogive hil: %s\n", err.message);
        failed = 1;
    }
    return failed;
}

int og_cmd_hil(int argc, char **argv)
{
    static hil_args a;
    static hil_job h;
    int status;
    memset(&a, 0, sizeof a);
    a.sim_number = 1;
    a.baud = 115200;
    a.frame_rate = 100;
    a.timeout = 5;
    a.pad_time = 2;
    a.main_altitude = 150;
    a.check_drogue = a.check_main_alt = a.check_main_h = a.check_min_alt = NAN;
    memset(&h, 0, sizeof h);
    h.fd = h.slave = -1;
    h.child = -1;
    h.drogue_index = h.main_index = -1;
    og_sensor_config_defaults(&sensors);
    if ((status = parse(&a, argc, argv)) >= 0)
        return status;
    if ((status = prepare(&a, &h)) < 0)
        status = set_options(&a, &h) && open_link(&a, &h) ? fly(&a, &h) : 1;
    job_free(&h);
    return status;
}
