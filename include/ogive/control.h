/* ogive's built-in controllers: air start, roll control, stop, usable on any flight. Each is written on
 * the public listener API of ogive/sim.h alone (og_listener, og_sim_set_cant, og_sim_stop, a branch's
 * state set by hand then og_sim_refresh), with no heap and no stdio, as a flight computer's code would
 * be; they are a library of their own beside the core (src/ext, libogive-ext.a, the `ogive-ext`
 * dependency), which a firmware links without the host layer. docs/roll-control.md walks through the
 * roll controller as the example of writing one. The host layer's ogive/ext.h flies them for the
 * extensions of a .ork simulation. */
#ifndef OGIVE_CONTROL_H
#define OGIVE_CONTROL_H

#include <stdint.h>
#include "ogive/sim.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ==== the built-in controllers, usable on any flight ================================================= */

/* Air start: at the start, the rocket at `altitude` m above the launch site (x, y = 0) moving at
 * `velocity` m/s along its launch orientation (the guide's direction), the launch guide starting
 * there. OpenRocket's AirStart extension (defaults 100 m, 50 m/s from 23.09; 0, 0 in 15.03-22.02) and
 * its 12.x AirStart listener (+1000 m to the launch position's height, no velocity: add). */
typedef struct og_air_start {
    og_real altitude;      /* m above the launch site */
    og_real velocity;      /* m/s along the launch guide */
    int add;               /* 1: altitude is added to the launch position's (the 12.x listener) */
} og_air_start;

/* Applies the air start to a flight readied by og_sim_init (before its first step): position,
 * velocity, sim->guide_start, then og_sim_refresh. OG_ERR_STATE once the flight has stepped. */
OG_EXPORT OG_CHECK_RESULT og_status og_air_start_apply(const og_air_start *air, og_sim *sim);

/* Roll control: a PI controller on the roll rate turning one fin set, as OpenRocket's RollControl
 * extension (24.x; rate limit, then clamp) or its 12.x RollControlListener (clamp, then rate limit). */
typedef struct og_roll_control_config {
    uint16_t fin_component;  /* the fin set turned (og_sim_set_cant) */
    og_real start_time;      /* s: acts at every step end at or after it */
    og_real set_point;       /* rad/s, the roll rate wanted */
    og_real fin_rate;        /* rad/s, the fastest the fins turn */
    og_real max_fin_angle;   /* rad, the cant limit (the fins themselves stop at 15 degrees) */
    og_real kp;              /* rad per rad/s */
    og_real ki;              /* rad per rad */
    int clamp_first;         /* 1: clamp the command, then rate-limit (12.x); 0: rate-limit, then clamp */
} og_roll_control_config;

/* Fills cfg with OpenRocket's defaults (start 0.5 s, set point 0, 10 deg/s, 15 deg, KP 0.007, KI 0.2). */
OG_EXPORT void og_roll_control_defaults(og_roll_control_config *cfg);

typedef struct og_roll_control {
    og_roll_control_config cfg;
    og_sim *sim;             /* the flight it turns the fins of (set before og_sim_run) */
    og_real prev_time;       /* s, the last step end seen */
    og_real integral;        /* rad s/s: the integral of the error */
    og_real fin_position;    /* rad, the cant commanded (0 before the start: OpenRocket starts from 0) */
    int acting;              /* the controller has acted at least once */
    og_status status;        /* OG_OK, or what og_sim_set_cant said */
} og_roll_control;

/* Readies a controller for `sim` (its listener's user is the og_roll_control). */
OG_EXPORT void og_roll_control_init(og_roll_control *rc, const og_roll_control_config *cfg, og_sim *sim);
/* The controller's step: an og_listener step callback (user: the og_roll_control). Reads the roll rate
 * at the step's end, as a rate gyro would, and sets the fins' cant for the next step. Returns 0. */
OG_EXPORT int og_roll_control_step(void *user, const og_sim *sim);

/* Stop: ends the flight at the first step end at or after stop_time s, or after stop_step steps
 * (OpenRocket's StopSimulation: 10 s and 5000 steps by default). */
typedef struct og_stop_at {
    og_sim *sim;
    og_real stop_time;     /* s */
    long stop_step;        /* steps */
    long steps;            /* counted so far */
} og_stop_at;
OG_EXPORT int og_stop_at_step(void *user, const og_sim *sim);

#ifdef __cplusplus
}
#endif

#endif
