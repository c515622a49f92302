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
#include "flight-computer/fc-fake.h"
#include "flight-computer/fc-link.h"
#include "hil/hil-proto.h"
#include "hil/hil-run.h"
#include "hil/hil-serial.h"
#include "ogive/flight.h"
#include "ogive/fly.h"
#include "ogive/io.h"
#include "ogive/ork.h"

static const og_model *model;
static og_sim *sim;
static hil_result result;
static og_sensor_config sensors;

static int usage(FILE *out)
{
    fprintf(out,
            "usage: ogive hil FILE.ork [--sim N] (--device PATH [--baud B] | --pty [--exec CMD] | --in-process [--fake-board B])\n"
            "                 [--realtime] [--frame-rate HZ] [--latency S] [--timeout S] [--sensors FILE]\n"
            "                 [--seed S] [--pad-time S] [--max-time S] [--board-deploys] [--add-drogue D] [--main-altitude M]\n"
            "                 [--drogue-device N] [--main-device N] [--allow-device N]...\n"
            "                 [--csv OUT.csv] [--record PREFIX] [--motors DIR]...\n"
            "                 [--check-drogue T] [--check-main ALT:H] [--check-no-fire-under-thrust]\n"
            "                 [--check-min-altitude A]\n"
            "  flies simulation N (from 1; default 1) with its sensors streamed to a board (docs/hil-protocol.md)\n"
            "  --device PATH     a serial device (default 115200 baud)\n"
            "  --pty             a new pseudo-terminal (its path is printed); --exec CMD runs CMD on it, {} in CMD\n"
            "                    replaced by the path (else appended)\n"
            "  --in-process      the reference flight computer (tools/flight-computer) through the same bytes;\n"
            "                    --fake-board B makes it hostile (swapped, late, silent, flood ...: fc-fake.h)\n"
            "  --realtime        paced by the wall clock (default: lock-step, waiting for each frame's ACK)\n"
            "  --frame-rate HZ   frames a second (default 100); --latency S: lock-step command delay (default 0)\n"
            "  --timeout S       the longest wait for an ACK, for a write, or (real time) for any answer (default 5)\n"
            "  --sensors FILE    sensor parameters (docs/hil-protocol.md); default: common parts\n"
            "  --pad-time S      on the pad before ignition (default 2); --seed S: noise seed\n"
            "  --max-time S      ends the flight at S s at the latest\n"
            "  --board-deploys   no recovery device deploys by itself: the board deploys them\n"
            "  --add-drogue D    adds a drogue of D m (implies --board-deploys), as ogive-fc-demo does\n"
            "  roles: a device the design deploys at apogee is the drogue, at an altitude the main; the board\n"
            "  is told them (HELLO); --drogue-device N, --main-device N map them by hand\n"
            "  --main-altitude M the main's altitude told to the board (default: the design's main's, else 150)\n"
            "  --record PREFIX   PREFIX.tx (bytes to the board) and PREFIX.rx (bytes from it)\n"
            "  checks (exit status 1 when one fails): the drogue's device opened within T s of apogee; the\n"
            "  main's at ALT m +- H; no deployment under thrust; none below A m. Refused commands, deployments\n"
            "  before liftoff or rail clearance, link errors fail the run; with a deployment check, so do a\n"
            "  device no check expects (--allow-device N) and a flight the board stopped\n");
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
    pid_t child;                /* the program under test (--exec), or -1 */
    char why[160];
} fd_link;

static long fd_write(void *user, const uint8_t *bytes, size_t n, int timeout_ms)
{
    fd_link *l = user;
    long w = hil_write_some(l->fd, bytes, n, timeout_ms);
    if (w < 0)
        snprintf(l->why, sizeof l->why, "writing: %s", strerror(errno));
    return w;
}

static long fd_read(void *user, uint8_t *buf, size_t size, int timeout_ms)
{
    fd_link *l = user;
    long n;
    errno = 0;
    n = hil_read(l->fd, buf, size, timeout_ms);
    if (n < 0)
        snprintf(l->why, sizeof l->why, "reading: %s", errno ? strerror(errno) : "end of the stream");
    if (n == 0 && l->child > 0) { /* a program under test that has gone is a link that has gone */
        int status;
        if (waitpid(l->child, &status, WNOHANG) == l->child) {
            if (WIFEXITED(status))
                snprintf(l->why, sizeof l->why, "the program under test exited with status %d", WEXITSTATUS(status));
            else
                snprintf(l->why, sizeof l->why, "the program under test was killed by signal %d", WTERMSIG(status));
            l->child = -1;
            return -1;
        }
    }
    return n;
}

static const char *fd_gone(void *user)
{
    return ((fd_link *)user)->why;
}

/* the reference flight computer (or a hostile one, --fake-board) in this process: the bytes go
 * through fc_fake_feed */
typedef struct local_link {
    fc_fake fc;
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

static long local_write(void *user, const uint8_t *bytes, size_t n, int timeout_ms)
{
    local_link *l = user;
    if (l->fc.gone)
        return -1;
    if (!l->fc.reading) { /* a board that stops reading takes nothing, however long we wait */
        struct timespec ts;
        ts.tv_sec = 0;
        ts.tv_nsec = (long)timeout_ms * 1000000L;
        nanosleep(&ts, NULL);
        return 0;
    }
    fc_fake_feed(&l->fc, bytes, n);
    return (long)n;
}

static long local_read(void *user, uint8_t *buf, size_t size, int timeout_ms)
{
    local_link *l = user;
    size_t n;
    if (l->fc.gone)
        return -1;
    if (l->fc.flooding) { /* a flooding board: its flood comes before anything else it has to say */
        size_t k = 0;
        while (k + HIL_MAX_FRAME <= size)
            k += fc_fake_flood_frame(buf + k);
        return (long)k;
    }
    n = l->have - l->taken;
    if (n == 0 && timeout_ms > 0) { /* nothing will come: wait as a link would (the deadline counts) */
        struct timespec ts;
        ts.tv_sec = 0;
        ts.tv_nsec = (long)(timeout_ms < 10 ? timeout_ms : 10) * 1000000L;
        nanosleep(&ts, NULL);
    }
    if (n > size)
        n = size;
    memcpy(buf, l->reply + l->taken, n);
    l->taken += n;
    return (long)n;
}

static const char *local_gone(void *user)
{
    (void)user;
    return "the in-process board went away";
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
        setpgid(0, 0); /* its own group: the program and its shell are ended together */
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

static const char *event_name(int event)
{
    switch (event) {
    case OG_EVENT_NEVER: return "never";
    case OG_EVENT_LAUNCH: return "launch";
    case OG_EVENT_IGNITION: return "ignition";
    case OG_EVENT_UPPER_IGNITION: return "the upper stage's ignition";
    case OG_EVENT_BURNOUT: return "burnout";
    case OG_EVENT_EJECTION: return "the ejection charge";
    case OG_EVENT_APOGEE: return "apogee";
    case OG_EVENT_ALTITUDE: return "an altitude";
    case OG_EVENT_TIMER: return "a timer";
    case OG_EVENT_SEPARATION: return "separation";
    case OG_EVENT_LOWER_SEPARATION: return "the lower stage's separation";
    }
    return "another event";
}

/* ---- the options (one table of them), the run, the printout ---- */

enum {
    OPT_SIM = 256, OPT_DEVICE, OPT_BAUD, OPT_PTY, OPT_EXEC, OPT_IN_PROCESS, OPT_REALTIME, OPT_FRAME_RATE,
    OPT_LATENCY, OPT_TIMEOUT, OPT_SENSORS, OPT_SEED, OPT_PAD_TIME, OPT_BOARD_DEPLOYS, OPT_ADD_DROGUE,
    OPT_MAIN_ALTITUDE, OPT_CSV, OPT_RECORD, OPT_MOTORS, OPT_CHECK_DROGUE, OPT_CHECK_MAIN, OPT_CHECK_THRUST,
    OPT_CHECK_MIN_ALT, OPT_MAX_TIME, OPT_DROGUE_DEVICE, OPT_MAIN_DEVICE, OPT_ALLOW_DEVICE, OPT_FAKE_BOARD, OPT_HELP
};

typedef struct hil_cli {
    const char *file, *device, *exec_cmd, *sensors_file, *csv, *record;
    char *dirs[16];
    int ndirs, pty, in_process, realtime, board, check_thrust, fake, main_altitude_set;
    long sim_number, baud, seed, drogue_device, main_device; /* -1: by role */
    double max_time, frame_rate, latency, timeout, pad_time, drogue, main_altitude;
    double check_drogue, check_main_alt, check_main_h, check_min_alt;
    int allowed[OG_MAX_RECOVERY + 1];
} hil_cli;

/* The device roles: how the design deploys each one. */
enum { ROLE_OTHER, ROLE_DROGUE, ROLE_MAIN };
typedef struct hil_roles {
    int count;
    int role[OG_MAX_RECOVERY];
    int event[OG_MAX_RECOVERY];          /* og_event_kind, as the design has it */
    double altitude[OG_MAX_RECOVERY];
    char name[OG_MAX_RECOVERY][64];
    int drogue, main;                    /* the devices mapped (-1: none) */
    int drogue_explicit, main_explicit;
} hil_roles;

/* Returns 0, or 2 after a usage message. */
static int parse_options(int argc, char **argv, hil_cli *o)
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
        { "drogue-device", required_argument, NULL, OPT_DROGUE_DEVICE },
        { "main-device", required_argument, NULL, OPT_MAIN_DEVICE },
        { "allow-device", required_argument, NULL, OPT_ALLOW_DEVICE },
        { "fake-board", required_argument, NULL, OPT_FAKE_BOARD },
        { "help", no_argument, NULL, OPT_HELP },
        { NULL, 0, NULL, 0 },
    };
    char **av = argv - 1; /* getopt wants a program name first: the command's */
    int ac = argc + 1, c, links;
    long v;
    memset(o, 0, sizeof *o);
    o->sim_number = 1;
    o->baud = 115200;
    o->drogue_device = o->main_device = -1;
    o->frame_rate = 100;
    o->timeout = 5;
    o->pad_time = 2;
    o->main_altitude = 150;
    o->check_drogue = o->check_main_alt = o->check_main_h = o->check_min_alt = NAN;
    optind = 1;
    opterr = 0;
    while ((c = getopt_long(ac, av, "-:", opts, NULL)) != -1) {
        switch (c) {
        case OPT_SIM: if (long_arg("--sim", optarg, 1, 1000, "", &o->sim_number)) return 2; break;
        case OPT_DEVICE: o->device = optarg; break;
        case OPT_BAUD:
            if (long_arg("--baud", optarg, 1, 4000000, "", &o->baud) || !hil_baud_ok(o->baud))
                return bad_value("--baud", optarg, "a standard rate: 9600, 19200, 38400, 57600, 115200, 230400, "
                                                   "460800, 500000, 921600, 1000000, 2000000, 3000000 or 4000000");
            break;
        case OPT_PTY: o->pty = 1; break;
        case OPT_EXEC: o->exec_cmd = optarg; break;
        case OPT_IN_PROCESS: o->in_process = 1; break;
        case OPT_REALTIME: o->realtime = 1; break;
        case OPT_FRAME_RATE: if (real_arg("--frame-rate", optarg, 0.1, 10000, "", &o->frame_rate)) return 2; break;
        case OPT_LATENCY: if (real_arg("--latency", optarg, 0, 1, "", &o->latency)) return 2; break;
        case OPT_TIMEOUT: if (real_arg("--timeout", optarg, 0.01, 3600, "", &o->timeout)) return 2; break;
        case OPT_SENSORS: o->sensors_file = optarg; break;
        case OPT_SEED: if (long_arg("--seed", optarg, 0, 4294967295L, "", &o->seed)) return 2; break;
        case OPT_PAD_TIME: if (real_arg("--pad-time", optarg, 0, 600, "", &o->pad_time)) return 2; break;
        case OPT_BOARD_DEPLOYS: o->board = 1; break;
        case OPT_ADD_DROGUE:
            if (real_arg("--add-drogue", optarg, 0.01, 10, "", &o->drogue)) return 2;
            o->board = 1;
            break;
        case OPT_MAIN_ALTITUDE:
            if (real_arg("--main-altitude", optarg, 1, 100000, "", &o->main_altitude)) return 2;
            o->main_altitude_set = 1;
            break;
        case OPT_CSV: o->csv = optarg; break;
        case OPT_RECORD: o->record = optarg; break;
        case OPT_MOTORS:
            if (o->ndirs >= 16) {
                fprintf(stderr, "ogive hil: --motors: at most 16 directories\n");
                return 2;
            }
            o->dirs[o->ndirs++] = optarg;
            break;
        case OPT_CHECK_DROGUE: if (real_arg("--check-drogue", optarg, 0, 1000, "", &o->check_drogue)) return 2; break;
        case OPT_CHECK_MAIN: {
            char *colon = strchr(optarg, ':'), a[64];
            if (!colon || (size_t)(colon - optarg) >= sizeof a)
                return bad_value("--check-main", optarg, "ALT:H, an altitude and a tolerance in m");
            memcpy(a, optarg, (size_t)(colon - optarg));
            a[colon - optarg] = '\0';
            if (real_arg("--check-main", a, 0, 100000, "", &o->check_main_alt) ||
                real_arg("--check-main", colon + 1, 0, 100000, "", &o->check_main_h))
                return 2;
            break;
        }
        case OPT_CHECK_THRUST: o->check_thrust = 1; break;
        case OPT_CHECK_MIN_ALT:
            if (real_arg("--check-min-altitude", optarg, -1000, 100000, "", &o->check_min_alt)) return 2;
            break;
        case OPT_MAX_TIME: if (real_arg("--max-time", optarg, 0.01, 100000, "", &o->max_time)) return 2; break;
        case OPT_DROGUE_DEVICE: if (long_arg("--drogue-device", optarg, 0, OG_MAX_RECOVERY - 1, "", &o->drogue_device)) return 2; break;
        case OPT_MAIN_DEVICE: if (long_arg("--main-device", optarg, 0, OG_MAX_RECOVERY - 1, "", &o->main_device)) return 2; break;
        case OPT_ALLOW_DEVICE:
            if (long_arg("--allow-device", optarg, 0, OG_MAX_RECOVERY - 1, "", &v)) return 2;
            o->allowed[v] = 1;
            break;
        case OPT_FAKE_BOARD:
            if ((o->fake = fc_fake_kind(optarg)) < 0)
                return bad_value("--fake-board", optarg, "one of swapped, main-at-apogee, no-drogue, double, late, pad, "
                                 "rail, chatty, deaf, silent, flood, garbage, gone, text, ghost, noise, spam, none");
            break;
        case OPT_HELP: return usage(stdout) + 3;
        case ':':
            fprintf(stderr, "ogive hil: %s needs a value\n", av[optind - 1]);
            return usage(stderr);
        case 1:
            if (o->file) {
                fprintf(stderr, "ogive hil: one design at a time ('%s' and '%s')\n", o->file, optarg);
                return usage(stderr);
            }
            o->file = optarg;
            break;
        default:
            fprintf(stderr, "ogive hil: unknown option '%s'\n", av[optind - 1]);
            return usage(stderr);
        }
    }
    links = (o->device != NULL) + o->pty + o->in_process;
    if (!o->file || links != 1) {
        if (o->file)
            fprintf(stderr, "ogive hil: give one of --device, --pty and --in-process\n");
        return usage(stderr);
    }
    if (o->exec_cmd && !o->pty) {
        fprintf(stderr, "ogive hil: --exec needs --pty\n");
        return 2;
    }
    if (o->fake && !o->in_process) {
        fprintf(stderr, "ogive hil: --fake-board needs --in-process (ogive-fc-hil --fake-board is the same board on a link)\n");
        return 2;
    }
    if (o->sensors_file && read_sensors(o->sensors_file, &sensors) != 0)
        return 2;
    return 0;
}

static void copy_name(char *out, size_t size, const og_rocket *rocket, uint16_t component)
{
    const og_component *comp = og_rocket_get_const(rocket, component);
    const char *name = comp ? og_rocket_text(rocket, comp->name) : NULL;
    snprintf(out, size, "%s", name && name[0] ? name : "(unnamed)");
}

/* Each device's role from how the design (model compiled before --board-deploys) deploys it; the
 * added drogue is the drogue; with --add-drogue a design with no main has its one other device as the
 * main. Then the mapping: the explicit devices, else the one device of each role. Returns 0, or 2
 * after a usage message naming the devices. */
static int find_roles(const hil_cli *o, const og_model *design, const og_model *flown, uint16_t added,
                      const og_rocket *rocket, hil_roles *r)
{
    int k, j, drogues = 0, mains = 0, others = 0, other = -1;
    /* the board deploys: it needs both roles, unless the user maps some by hand (a single-deploy board) */
    int by_hand = o->drogue_device >= 0 || o->main_device >= 0;
    int need_drogue = (o->board && !by_hand) || !isnan(o->check_drogue);
    int need_main = (o->board && !by_hand) || !isnan(o->check_main_alt);
    memset(r, 0, sizeof *r);
    r->count = flown->recovery_count;
    for (k = 0; k < flown->recovery_count; k++) {
        r->event[k] = OG_EVENT_NEVER;
        r->altitude[k] = NAN;
        for (j = 0; j < design->recovery_count; j++)
            if (design->recovery[j].component == flown->recovery[k].component) {
                r->event[k] = design->recovery[j].deploy.event;
                r->altitude[k] = (double)design->recovery[j].deploy.altitude;
            }
        if (flown->recovery[k].component == added)
            r->event[k] = OG_EVENT_APOGEE;
        r->role[k] = r->event[k] == OG_EVENT_APOGEE ? ROLE_DROGUE : r->event[k] == OG_EVENT_ALTITUDE ? ROLE_MAIN : ROLE_OTHER;
        copy_name(r->name[k], sizeof r->name[k], rocket, flown->recovery[k].component);
        drogues += r->role[k] == ROLE_DROGUE;
        mains += r->role[k] == ROLE_MAIN;
        if (r->role[k] == ROLE_OTHER) {
            others++;
            other = k;
        }
    }
    if (o->drogue > 0 && mains == 0 && others == 1) {
        r->role[other] = ROLE_MAIN;
        mains = 1;
    }
    r->drogue = r->main = -1;
    for (k = 0; k < r->count; k++) {
        if (r->role[k] == ROLE_DROGUE && r->drogue < 0)
            r->drogue = k;
        if (r->role[k] == ROLE_MAIN && r->main < 0)
            r->main = k;
    }
    if (o->drogue_device >= 0 || o->main_device >= 0) {
        if ((o->drogue_device >= r->count) || (o->main_device >= r->count)) {
            fprintf(stderr, "ogive hil: --%s-device %ld: the design has %d recovery devices (0 to %d)\n",
                    o->drogue_device >= r->count ? "drogue" : "main",
                    o->drogue_device >= r->count ? o->drogue_device : o->main_device, r->count, r->count - 1);
            return 2;
        }
        if (o->drogue_device >= 0 && o->drogue_device == o->main_device) {
            fprintf(stderr, "ogive hil: --drogue-device and --main-device are both device %ld\n", o->drogue_device);
            return 2;
        }
    }
    if (o->drogue_device >= 0) {
        r->drogue = (int)o->drogue_device;
        r->drogue_explicit = 1;
    }
    if (o->main_device >= 0) {
        r->main = (int)o->main_device;
        r->main_explicit = 1;
    }
    if ((drogues > 1 && !r->drogue_explicit) || (mains > 1 && !r->main_explicit) ||
        (need_drogue && r->drogue < 0) || (need_main && r->main < 0)) {
        const char *what = drogues > 1 && !r->drogue_explicit ? "more than one device deploys at apogee"
                         : mains > 1 && !r->main_explicit     ? "more than one device deploys at an altitude"
                         : r->drogue < 0                      ? "no device deploys at apogee (a drogue)"
                                                              : "no device deploys at an altitude (a main)";
        fprintf(stderr, "ogive hil: %s: the roles are ambiguous: %s:\n", o->file, what);
        for (k = 0; k < r->count; k++)
            fprintf(stderr, "  recovery device %d: %s, deploys at %s\n", k, r->name[k], event_name(r->event[k]));
        fprintf(stderr, "  map them with --drogue-device N and --main-device N\n");
        return 2;
    }
    return 0;
}

static const char *role_name(const hil_roles *r, int k)
{
    if (k == r->drogue)
        return "drogue";
    if (k == r->main)
        return "main";
    return "no role";
}

/* The verdict: per device, then the checks. Returns 1 when any fails. */
static int verdict(const hil_cli *o, const hil_roles *roles, const hil_result *res, og_status st, const og_error *err)
{
    int k, failed = 0, checks = 0, dev_checks = !isnan(o->check_drogue) || !isnan(o->check_main_alt);
    const hil_command *first[OG_MAX_RECOVERY] = { NULL };
    double apogee_time = (double)sim->summary.apogee_time;
    printf("  deployments (device, role: commanded, opened, altitude, speed):\n");
    for (k = 0; k < res->command_count; k++) {
        const hil_command *cm = &res->commands[k];
        if (cm->type != HIL_MSG_DEPLOY || cm->index < 0 || cm->index >= roles->count)
            continue;
        if (cm->status == OG_OK && !first[cm->index])
            first[cm->index] = cm;
    }
    for (k = 0; k < roles->count; k++) {
        const hil_command *cm = first[k];
        printf("    %d %-7s", k, role_name(roles, k));
        if (cm && isfinite(cm->open_time))
            printf(" commanded %9.3f s, opened %9.3f s, %9.2f m, %7.2f m/s", cm->frame_time, cm->open_time,
                   cm->altitude, cm->speed);
        else
            printf(" not opened");
        printf("  (%s)\n", roles->name[k]);
    }
    if (st != OG_OK) {
        printf("  FAIL: the run: %s\n", err->message);
        failed = 1;
    }
    if (res->stopped_by_board) {
        printf("  %s: the board stopped the flight at %.3f s\n", dev_checks ? "FAIL" : "note", res->stop_time);
        failed |= dev_checks;
    }
    for (k = 0; k < res->command_count; k++) {
        const hil_command *cm = &res->commands[k];
        if (cm->status != OG_OK) {
            if (cm->type == HIL_MSG_DEPLOY && cm->index >= 0 && cm->index < roles->count && cm->status == OG_ERR_STATE)
                printf("  FAIL: device %d (%s) commanded again at %.3f s: refused, deployed already\n", cm->index,
                       role_name(roles, cm->index), cm->frame_time);
            else if (cm->type == HIL_MSG_DEPLOY && cm->status == OG_ERR_RANGE)
                printf("  FAIL: deploy %d at %.3f s: the design has %d recovery devices\n", cm->index, cm->frame_time,
                       roles->count);
            else
                printf("  FAIL: %s %d at %.3f s refused: %s\n", command_name(cm->type), cm->index, cm->frame_time,
                       og_status_str(cm->status));
            failed = 1;
            continue;
        }
        if (cm->type != HIL_MSG_DEPLOY)
            continue;
        if (!(cm->time >= res->liftoff_time)) {
            printf("  FAIL: device %d (%s) deployed on the pad, at %.3f s, before liftoff%s\n", cm->index,
                   role_name(roles, cm->index), cm->time, isnan(res->liftoff_time) ? " (none)" : "");
            failed = 1;
        } else if (!(cm->time >= res->rod_time)) {
            printf("  FAIL: device %d (%s) deployed at %.3f s, before the launch guide was cleared%s\n", cm->index,
                   role_name(roles, cm->index), cm->time, isnan(res->rod_time) ? " (it never was)" : "");
            failed = 1;
        }
        if (o->check_thrust && cm->thrust > 0) {
            printf("  FAIL: deployment of device %d at %.3f s under %.1f N of thrust\n", cm->index, cm->time, cm->thrust);
            failed = 1;
        }
        if (!isnan(o->check_min_alt) && cm->altitude < o->check_min_alt) {
            printf("  FAIL: deployment of device %d at %.3f s at %.2f m, below %.2f m\n", cm->index, cm->time,
                   cm->altitude, o->check_min_alt);
            failed = 1;
        }
    }
    if (o->check_thrust || !isnan(o->check_min_alt))
        checks++;
    for (k = 0; k < roles->count && dev_checks; k++) {
        int expected = (k == roles->drogue && !isnan(o->check_drogue)) || (k == roles->main && !isnan(o->check_main_alt));
        if (first[k] && !expected && !o->allowed[k]) {
            printf("  FAIL: device %d (%s, %s) opened at %.3f s, which no check expects (--allow-device %d allows it)\n",
                   k, role_name(roles, k), roles->name[k], first[k]->time, k);
            failed = 1;
        }
    }
    if (!isnan(o->check_drogue)) {
        const hil_command *cm = roles->drogue >= 0 ? first[roles->drogue] : NULL;
        checks++;
        if (!cm || !isfinite(cm->open_time)) {
            printf("  FAIL: drogue: device %d (%s) never opened\n", roles->drogue, roles->name[roles->drogue]);
            failed = 1;
        } else {
            double dt = cm->open_time - apogee_time;
            int ok = fabs(dt) <= o->check_drogue && !res->stopped_by_board;
            printf("  %s: drogue (device %d) opened at %.3f s, %+.3f s from apogee (%.3f s), allowed %g s\n",
                   ok ? "ok" : "FAIL", roles->drogue, cm->open_time, dt, apogee_time, o->check_drogue);
            failed |= !ok;
        }
    }
    if (!isnan(o->check_main_alt)) {
        const hil_command *cm = roles->main >= 0 ? first[roles->main] : NULL;
        checks++;
        if (!cm || !isfinite(cm->open_time)) {
            printf("  FAIL: main: device %d (%s) never opened\n", roles->main, roles->name[roles->main]);
            failed = 1;
        } else {
            double dh = cm->altitude - o->check_main_alt;
            int ok = fabs(dh) <= o->check_main_h && !res->stopped_by_board && cm->open_time > apogee_time;
            printf("  %s: main (device %d) opened at %.3f s, %.2f m, %+.2f m from %.2f m, allowed %g m%s\n",
                   ok ? "ok" : "FAIL", roles->main, cm->open_time, cm->altitude, dh, o->check_main_alt,
                   o->check_main_h, cm->open_time > apogee_time ? "" : " (before apogee)");
            failed |= !ok;
        }
    }
    if (checks || failed)
        printf("  checks: %s\n", failed ? "FAILED" : "all hold");
    return failed;
}

int og_cmd_hil(int argc, char **argv)
{
    hil_cli cli;
    hil_roles roles;
    og_ork *ork;
    og_ork_sim *s;
    og_error err;
    og_motordb *db;
    og_rocket *rocket;
    hil_options o;
    hil_transport link;
    fd_link fdl;
    int fd = -1, slave = -1, failed = 0, k, r;
    pid_t child = -1;
    char pty_path[256], note[512] = "", msg[256];
    og_recorder rec = { NULL, 0, 0, 0 };
    og_status st = OG_OK;
    uint16_t drogue_component = OG_NONE;
    static og_model design;
    og_fly_options fo;
    og_fly *fly = NULL, *first_fly = NULL;

    og_sensor_config_defaults(&sensors);
    if ((r = parse_options(argc, argv, &cli)) != 0)
        return r == 3 ? 0 : r;

    if (og_ork_load_summary(cli.file, &ork, &err) != OG_OK) {
        fprintf(stderr, "ogive hil: %s\n", err.message);
        return 1;
    }
    if (cli.sim_number > og_ork_sim_count(ork)) {
        fprintf(stderr, "ogive hil: --sim %ld: %s has %d simulations\n", cli.sim_number, cli.file, og_ork_sim_count(ork));
        og_ork_free(ork);
        return 2;
    }
    s = og_ork_sim_get(ork, (int)cli.sim_number - 1);
    rocket = og_ork_rocket(ork);
    db = og_tool_motordb_for(cli.dirs, cli.ndirs, rocket);
    if (!db) {
        og_ork_free(ork);
        return 1;
    }
    /* the design as it deploys its devices (their roles), then as flown */
    memset(&fo, 0, sizeof fo);
    fo.seed = (uint32_t)cli.seed;
    fo.pad_time = (og_real)cli.pad_time;
    fo.max_time = (og_real)cli.max_time;
    if ((st = og_ork_fly_new(ork, (int)cli.sim_number - 1, db, &fo, &first_fly, &err)) != OG_OK ||
        (st = og_fly_compile(first_fly, &err)) != OG_OK ||
        (memcpy(&design, og_fly_model(first_fly), sizeof design), 0) ||
        (cli.drogue > 0 && (st = fc_loop_prepare(rocket, cli.drogue, &drogue_component, &err)) != OG_OK) ||
        (cli.board && (fc_loop_board_deploys(rocket), 0)) ||
        (st = og_ork_fly_new(ork, (int)cli.sim_number - 1, db, &fo, &fly, &err)) != OG_OK ||
        (st = og_fly_compile(fly, &err)) != OG_OK) {
        fprintf(stderr, "ogive hil: %s\n", err.message);
        og_fly_free(first_fly);
        og_fly_free(fly);
        og_ork_free(ork);
        og_motordb_free(db);
        return 1;
    }
    og_fly_free(first_fly);
    model = og_fly_model(fly);
    og_copy_str(note, sizeof note, og_fly_warnings(fly));
    if ((r = find_roles(&cli, &design, model, drogue_component, rocket, &roles)) != 0) {
        og_fly_free(fly);
        og_ork_free(ork);
        og_motordb_free(db);
        return r;
    }
    printf("%s\n  %s\n", cli.file, s->name);
    for (k = 0; k < model->recovery_count; k++) {
        printf("    recovery device %d: %s, %s: ", k, roles.name[k], role_name(&roles, k));
        if (model->recovery[k].component == drogue_component)
            printf("added by --add-drogue");
        else if (roles.event[k] == OG_EVENT_ALTITUDE)
            printf("the design deploys it at %.1f m", roles.altitude[k]);
        else
            printf("the design deploys it at %s", event_name(roles.event[k]));
        if ((k == roles.drogue && roles.drogue_explicit) || (k == roles.main && roles.main_explicit))
            printf(", mapped by --%s-device", k == roles.drogue ? "drogue" : "main");
        printf("%s\n", model->recovery[k].deploy.event == OG_EVENT_NEVER ? "; the board deploys it" : "");
    }
    for (k = 0; k < model->motor_count; k++)
        printf("    motor %d: %s %s\n", k, model->motors[k].motor->manufacturer, model->motors[k].motor->designation);

    memset(&o, 0, sizeof o);
    o.realtime = cli.realtime;
    o.frame_rate = cli.frame_rate;
    o.latency = cli.latency;
    o.timeout = cli.timeout;
    o.drogue = roles.drogue >= 0 ? (uint8_t)roles.drogue : HIL_NO_DEVICE;
    o.main = roles.main >= 0 ? (uint8_t)roles.main : HIL_NO_DEVICE;
    /* the main's altitude: --main-altitude, else the design's for its main, else 150 m */
    o.main_altitude = cli.main_altitude;
    if (!cli.main_altitude_set && roles.main >= 0 && roles.event[roles.main] == OG_EVENT_ALTITUDE &&
        roles.altitude[roles.main] > 0)
        o.main_altitude = roles.altitude[roles.main];
    o.recorder = cli.csv ? &rec : NULL;
    o.log = stdout;
    if (cli.record) {
        char path[1024];
        snprintf(path, sizeof path, "%s.tx", cli.record);
        o.record_tx = fopen(path, "wb");
        snprintf(path, sizeof path, "%s.rx", cli.record);
        o.record_rx = fopen(path, "wb");
        if (!o.record_tx || !o.record_rx) {
            fprintf(stderr, "ogive hil: --record %s: %s\n", cli.record, strerror(errno));
            failed = 1;
            goto done;
        }
    }
    memset(&fdl, 0, sizeof fdl);
    fdl.child = -1;
    if (cli.in_process) {
        fc_link_config fcc;
        memset(&fcc, 0, sizeof fcc);
        fcc.main_altitude_m = 0; /* HELLO's */
        fcc.drogue_device = FC_LINK_BY_ROLE; /* the devices HELLO names */
        fcc.main_device = FC_LINK_BY_ROLE;
        if (cli.pad_time > 0 && cli.pad_time < 2)
            fcc.calibration_time_s = (float)(cli.pad_time / 2);
        fc_fake_init(&local.fc, cli.fake, &fcc, local_reply, &local);
        local.have = local.taken = 0;
        link.user = &local;
        link.write = local_write;
        link.read = local_read;
        link.gone = local_gone;
        printf("    board: the reference flight computer, in process%s%s\n", cli.fake ? ", made hostile: " : "",
               cli.fake ? fc_fake_name(cli.fake) : "");
    } else {
        if (cli.pty) {
            fd = hil_pty_open(pty_path, sizeof pty_path, &slave, msg, sizeof msg);
            if (fd >= 0) {
                printf("    pty: %s\n", pty_path);
                fflush(stdout);
                if (cli.exec_cmd && (child = spawn(cli.exec_cmd, pty_path)) < 0)
                    snprintf(msg, sizeof msg, "cannot run '%s': %s", cli.exec_cmd, strerror(errno));
            }
        } else {
            fd = hil_serial_open(cli.device, cli.baud, msg, sizeof msg);
        }
        if (fd < 0 || (cli.exec_cmd && child < 0)) {
            fprintf(stderr, "ogive hil: %s\n", msg);
            failed = 1;
            goto done;
        }
        fdl.fd = fd;
        fdl.child = child;
        link.user = &fdl;
        link.write = fd_write;
        link.read = fd_read;
        link.gone = fd_gone;
    }
    printf("    roles sent to the board: drogue device %d, main device %d (-1: none), main altitude %.1f m\n",
           roles.drogue, roles.main, o.main_altitude);
    printf("    pacing: %s, %g frames a second, timeout %g s\n", cli.realtime ? "real time" : "lock-step", cli.frame_rate,
           cli.timeout);
    fflush(stdout);

    st = hil_fly(fly, &sensors, &o, &link, &result, &err);
    sim = og_fly_sim(fly);
    if (st != OG_OK)
        fprintf(stderr, "ogive hil: %s\n", err.message);
    if (o.record_tx && (fclose(o.record_tx) != 0) && st == OG_OK)
        st = og_error_set(&err, OG_ERR_IO, "--record: writing the bytes sent failed (%s)", strerror(errno));
    if (o.record_rx && (fclose(o.record_rx) != 0) && st == OG_OK)
        st = og_error_set(&err, OG_ERR_IO, "--record: writing the bytes received failed (%s)", strerror(errno));
    o.record_tx = o.record_rx = NULL;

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
    printf("  link: %ld frames, %ld samples, %d commands, %ld LOG lines, %lu bad CRCs, %lu false starts", result.frames,
           result.samples, result.command_count, result.logs, result.crc_errors, result.false_starts);
    if (cli.realtime)
        printf(", %ld frames missed; reply latency min %.3f ms, median %.3f ms, 99th percentile %.3f ms (%ld replies)",
               result.missed, 1e3 * result.latency_min, 1e3 * result.latency_median, 1e3 * result.latency_p99,
               result.latency_count);
    printf("\n  commands:\n");
    for (k = 0; k < result.command_count; k++) {
        const hil_command *cm = &result.commands[k];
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
    failed |= verdict(&cli, &roles, &result, st, &err);
    if (cli.csv && st == OG_OK && og_recorder_write_csv(&rec, cli.csv, &err) != OG_OK) {
        fprintf(stderr, "ogive hil: %s\n", err.message);
        failed = 1;
    }

done:
    if (fd >= 0) { /* a board still writing or waiting sees its link go */
        close(fd);
        fd = -1;
    }
    if (child > 0 && fdl.child > 0) {
        int status, waited = 0;
        while (waitpid(child, &status, WNOHANG) == 0 && waited < 20) {
            struct timespec ts = { 0, 50000000L };
            nanosleep(&ts, NULL);
            waited++;
        }
        if (waited >= 20) {
            kill(-child, SIGTERM);
            waitpid(child, &status, 0);
        }
    } else if (child > 0)
        kill(-child, SIGTERM); /* the shell has gone: what it ran may not have */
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
    return failed ? 1 : 0;
}
