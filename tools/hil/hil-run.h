/* Hardware in the loop: flies a compiled model with its sensors streamed to a board over the protocol
 * of hil-proto.h, and acts on what the board answers (host code). Two pacings:
 *   - lock-step: after each frame the simulator waits for the board's ACK; the flight stops at every
 *     frame's time (og_sim.step_until), so a command the board sends in answer to a frame acts at the
 *     frame's time plus the configured latency, whatever the board's speed. Deterministic, and equal to
 *     the same flight with the controller in-process (the same bytes through a function call).
 *   - real time: frame k goes out when the wall clock reaches its time; a command acts at the flight
 *     time it arrived at. The board's reply latency (frame sent to ACK received) is measured, and a
 *     frame whose ACK has not come when the next one goes out is counted missed. */
#ifndef OGIVE_HIL_RUN_H
#define OGIVE_HIL_RUN_H

#include <stdio.h>
#include "ogive/ogive.h"
#include "ogive/flight.h"
#include "ogive/fly.h"

/* Moves bytes to and from the board. read: waits up to timeout_ms (-1 for ever, 0 not at all) and
 * returns the bytes read, 0 on a timeout, -1 when the link is gone. write: 0, or -1. */
typedef struct hil_transport {
    void *user;
    int (*write)(void *user, const uint8_t *bytes, size_t n);
    long (*read)(void *user, uint8_t *buf, size_t size, int timeout_ms);
} hil_transport;

typedef struct hil_options {
    int realtime;               /* 0: lock-step */
    double frame_rate;          /* Hz, frames a second */
    double latency;             /* s, lock-step: a command acts this long after its frame's time */
    double timeout;             /* s, lock-step: the longest wait for an ACK */
    double pad_time;            /* s on the pad before ignition (og_sim_config.pad_time) */
    double max_time;            /* s, the flight ends there at the latest (0: the launch conditions') */
    uint32_t seed;              /* the flight's and the sensors' noise (0: the launch conditions') */
    FILE *record_tx, *record_rx; /* may be NULL: every byte sent to and received from the board */
    og_recorder *recorder;      /* may be NULL: the flight data after every step */
    FILE *log;                  /* may be NULL: the board's LOG lines as they come */
} hil_options;

#define HIL_MAX_COMMANDS 256

typedef struct hil_command {
    uint8_t type;               /* HIL_MSG_DEPLOY, _IGNITE, _CANT, _LOG, _STOP */
    int index;                  /* device, motor or fin set */
    double value;               /* rad for a cant */
    double frame_time;          /* s, the time of the last frame sent before it */
    double time;                /* s, the flight time it acts at */
    double altitude;            /* m, of the rocket then (filled after the flight) */
    double thrust;              /* N, then */
    og_status status;           /* of the action */
    char text[80];              /* a LOG line (cut) */
} hil_command;

typedef struct hil_result {
    long frames, samples, missed;
    hil_command commands[HIL_MAX_COMMANDS];
    int command_count;
    long commands_dropped;      /* beyond HIL_MAX_COMMANDS */
    double latency_min, latency_median, latency_p99; /* s, real time only */
    long latency_count;
    unsigned long crc_errors;
    int stopped_by_board;
} hil_result;

/* The model's fin sets, in the order the protocol numbers them; returns their count. */
int hil_fin_sets(const og_model *model, uint16_t *components, int max);

/* Flies `flight` (made with og_ork_fly_new: its seed, pad time and time limit are its options', its
 * extensions fly with it) with the sensors of `sensors` and the board behind `link`. og_fly_sim(flight)
 * holds the flight afterwards. Returns OG_OK, or an error in err (the board did not answer in time, the
 * link went away, the flight failed). */
og_status hil_fly(og_fly *flight, const og_sensor_config *sensors, const hil_options *options,
                  const hil_transport *link, hil_result *result, og_error *err);

#endif
