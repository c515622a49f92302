/* ogive: flight simulation (chapter 4). A design and a motor configuration are compiled once into an
 * og_model; an og_sim flies it one RK4 step at a time (og_sim_step) or to the end (og_sim_run), with
 * no heap. A listener sees every step, event and force evaluation and may act on the flight as a
 * flight computer would: deploy recovery, ignite a motor, change a fin cant, stop.
 *
 * Frames. World: x east, y north, z up, origin at the launch point on the ground. Body: x forward
 * along the rocket's axis (towards the nose), y and z across it. The orientation quaternion turns body
 * vectors into world vectors. Positions along the rocket (CG, CP) are m from the nose tip, aftwards.
 *
 * Lifetimes: the design and the motors must outlive the model; the model and the launch conditions
 * must outlive the sim. */
#ifndef OGIVE_SIM_H
#define OGIVE_SIM_H

#include <stdint.h>
#include "ogive/abi.h"
#include "ogive/aero.h"
#include "ogive/atmosphere.h"
#include "ogive/launch.h"
#include "ogive/mass.h"
#include "ogive/motor.h"
#include "ogive/wind.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ==== warnings ====================================================================================== */

/* What a flight or a design is warned of (docs/warnings.md says where each is raised and why). The
 * first group are OpenRocket's own flight warnings and the causes for which it stops a simulation
 * (ogive flies on and says so); the second the rules flyers check before a launch; the third
 * OpenRocket's design warnings, raised when the model is compiled (og_model.warnings). */
typedef enum og_warning_kind {
    OG_WARN_NO_RECOVERY = 0,      /* no recovery device in the configuration */
    OG_WARN_DEPLOY_HIGH_SPEED,    /* a device opened faster than og_warning_limits.deploy_speed (value m/s) */
    OG_WARN_DEPLOY_UNDER_THRUST,  /* a device opened while a motor of its stages burned (OpenRocket aborts) */
    OG_WARN_DEPLOY_ON_GUIDE,      /* a device opened before the launch guide was cleared */
    OG_WARN_LARGE_AOA,            /* angle of attack over 17.5 degrees, stable (value rad) */
    OG_WARN_TUMBLE_UNDER_THRUST,  /* over 17.5 degrees, unstable, under thrust (OpenRocket aborts) */
    OG_WARN_SUPERSONIC,           /* over Mach 1.1 (value: the Mach number) */
    OG_WARN_EARLY_SEPARATION,     /* a stage separated before the launch guide was cleared */
    OG_WARN_SEPARATION_ORDER,     /* a stage asked to separate with another still attached below it */
    OG_WARN_EVENT_AFTER_LANDING,  /* an ejection, deployment, ignition or separation due after the landing */
    OG_WARN_NO_LIFTOFF,           /* a motor burnt out before the rocket left the pad (OpenRocket aborts) */
    OG_WARN_RAIL_EXIT_SPEED,      /* left the guide slower than og_warning_limits.rail_speed (value m/s) */
    OG_WARN_THRUST_WEIGHT,        /* thrust-to-weight on the guide below og_warning_limits.thrust_weight */
    OG_WARN_LOW_STABILITY,        /* stability margin below og_warning_limits.stability in the powered
                                     ascent (value: its minimum, calibers; time: where) */
    OG_WARN_DELAY,                /* ejection delay more than og_warning_limits.delay from the optimum
                                     (value: configured - optimum, s) */
    /* the design's (og_model.warnings, raised by og_model_compile; time NaN) */
    OG_WARN_DIAMETER_DISCONTINUITY, /* the airframe's diameter changes between two body components */
    OG_WARN_OPEN_AIRFRAME_FORWARD,  /* the first body component is open in front */
    OG_WARN_AIRFRAME_GAP,           /* a gap between two body components */
    OG_WARN_AIRFRAME_OVERLAP,       /* two body components overlap */
    OG_WARN_ZERO_VOLUME_BODY,       /* a body component of zero length, or of zero radius at both ends */
    OG_WARN_THICK_FIN,              /* fins thicker than half the body's radius */
    OG_WARN_JAGGED_FIN,             /* a free-form fin's edge rises again after falling */
    OG_WARN_ZERO_AREA_FIN,          /* fins of no area */
    OG_WARN_PARALLEL_FINS,          /* more than 8 fins side by side on one body */
    OG_WARN_TUBE_ISOLATED,          /* a tube-fin set of one tube */
    OG_WARN_TUBE_SEPARATION,        /* tube fins that do not touch */
    OG_WARN_TUBE_OVERLAP,           /* tube fins that overlap */
    OG_WARN_PODSET_FORWARD,         /* an in-line pod set wholly ahead of the airframe it continues */
    OG_WARN_PODSET_OVERLAP,         /* an in-line pod set partly ahead of, or flush with the front of, the
                                       airframe it continues */
    /* raised by the host layer's flight (og_fly, ogive/flutter.h), after the flight */
    OG_WARN_FLUTTER,                /* faster than a fin set's flutter speed (value: the speed at the least
                                       safety factor, m/s; limit: the flutter speed there; time: where) */
    OG_WARN_KIND_COUNT
} og_warning_kind;

/* One warning: what, on which component (index into the design, -1: the rocket), when (s; NaN for a
 * design warning), its figure and the limit it broke (NaN where the kind has none). */
typedef struct og_warning {
    og_warning_kind kind;
    int component;
    og_real time;
    og_real value;
    og_real limit;
} og_warning;

/* The flyers' limits (og_sim_config.warn); a zero field takes its default. */
typedef struct og_warning_limits {
    og_real deploy_speed;        /* m/s [20: OpenRocket's test] */
    og_real rail_speed;          /* m/s [15] */
    og_real thrust_weight;       /* [5] */
    og_real stability;           /* calibers [1] */
    og_real delay;               /* s [2] */
} og_warning_limits;

/* The kind's key ("deploy_high_speed", ...), as the command line's JSON writes it, and a sentence. */
OG_EXPORT const char *og_warning_str(og_warning_kind kind);
OG_EXPORT const char *og_warning_text(og_warning_kind kind);

/* ==== the compiled model ============================================================================ */

typedef struct og_model_motor {
    const og_motor *motor;     /* not owned */
    uint16_t mount;            /* component index */
    uint8_t or_rank;           /* og_motor_slot.or_rank: under OG_DRAG_OPENROCKET a motor's mass and CG
                                  follow the burn of the motor of the same curve that OpenRocket lists
                                  first among the branch's, as its mass calculation does */
    int stage;                 /* stage index from the top */
    int copies;                /* tubes of the mount's cluster */
    og_real x;                 /* m, the motor's fore end from the nose tip */
    og_real radial2;           /* m^2, sum over the copies of the squared distance from the axis */
    og_event_kind ignition;    /* LAUNCH, BURNOUT, EJECTION, TIMER (AUTOMATIC resolved) */
    og_real ignition_delay;    /* s */
    og_real ejection_delay;    /* s after burnout; negative: plugged */
    og_real nozzle_area;       /* m^2, all copies: the motor's cross-section (base drag, eq. 3.94) */
} og_model_motor;

typedef struct og_model_recovery {
    uint16_t component;
    int stage;
    og_real drag_area;         /* m^2: CD * reference area (parachute: 0.8 pi d^2/4 by default; streamer:
                                  eq. C.6 times l w) */
    og_deployment deploy;      /* with the configuration's override applied */
} og_model_recovery;

typedef struct og_model {
    const og_rocket *rocket;   /* not owned */
    int config;                /* index into rocket->configs, -1 for none */
    int stage_count;
    uint16_t stages[OG_MAX_STAGES];
    og_mass_props stage_mass[OG_MAX_STAGES];  /* each stage without motors (og_mass_subtrees) */
    og_real stage_top[OG_MAX_STAGES];          /* m, fore end of each stage from the nose tip */
    og_real stage_length[OG_MAX_STAGES];
    og_event_kind separation_event[OG_MAX_STAGES]; /* what separates stage k from the one above */
    og_real separation_delay[OG_MAX_STAGES];
    og_aero_parts aero_parts;                  /* every stage's aerodynamic parts, once */
    og_aero_stack aero[OG_MAX_STAGES];         /* aero[k]: stages 0..k attached, its parts the first of
                                                  aero_parts' (og_aero_compute_stack) */
    /* the stages first..last together without motors, summed once: mass (kg), first moment (kg m),
     * transverse second moment about the nose tip (kg m^2), roll inertia (kg m^2) */
    struct { og_real mass, moment, j, rot; } stack[OG_MAX_STAGES][OG_MAX_STAGES];
    og_real tumble_drag_area[OG_MAX_STAGES];   /* m^2, CD A of stage k alone tumbling */
    uint8_t needs_theta[OG_MAX_STAGES];        /* the stack has a 1- or 2-fin set: the flow's lateral
                                                  direction matters */
    int motor_count;
    og_model_motor motors[OG_MAX_MOUNTS];
    int recovery_count;
    og_model_recovery recovery[OG_MAX_RECOVERY];
    int warning_count;         /* the design's warnings (time NaN), each kind once a component */
    og_warning warnings[OG_MAX_DESIGN_WARNINGS];
} og_model;

/* Compiles `rocket` with configuration `config` (-1: none). motors[i] is the motor for
 * rocket->configs[config].slots[i] (NULL: none in that mount). Everything geometric is computed here:
 * stage masses, the aerodynamic model of each stack of stages, motor positions, recovery drag areas.
 * The design's layout is computed on the stack (sizeof(og_layout): 2.7 KB in the float build with the
 * default limits) and not kept; neither is the component mass table (og_layout_compute, then
 * og_mass_compute, give both to a caller that wants them).
 * A design og_rocket_validate refuses is refused with its error; so is a stage with no mass once its
 * motors burn out (OG_ERR_RANGE, err.component the stage). A caller compiled with other limits than
 * the library is refused before anything is touched (OG_ERR_ABI, naming both stamps: ogive/abi.h).
 * An inline wrapper of og_model_compile_stamped, which it gives the caller's OG_ABI_STAMP. */
static inline OG_CHECK_RESULT og_status og_model_compile(og_model *model, const og_rocket *rocket, int config,
                                                         const og_motor *const *motors, og_error *err);

/* The same from the caller's `layout` (og_layout_compute on the same design), for a caller that has
 * one already or keeps its stack small (a flight computer: the layout's memory is free again once
 * this returns). An inline wrapper of og_model_compile_with_layout_stamped. */
static inline OG_CHECK_RESULT og_status og_model_compile_with_layout(og_model *model, const og_rocket *rocket,
                                                                     const og_layout *layout, int config,
                                                                     const og_motor *const *motors,
                                                                     og_error *err);

/* ==== events ======================================================================================== */

typedef enum og_sim_event_type {
    OG_SIM_LAUNCH = 0,
    OG_SIM_IGNITION,
    OG_SIM_LIFTOFF,
    OG_SIM_ROD_CLEARED,
    OG_SIM_BURNOUT,
    OG_SIM_EJECTION,
    OG_SIM_SEPARATION,
    OG_SIM_APOGEE,
    OG_SIM_DEPLOYMENT,
    OG_SIM_GROUND_HIT,
    OG_SIM_TUMBLE,
    OG_SIM_UNSTABLE,     /* the flight went wild (angle of attack over 90 degrees under thrust) */
    OG_SIM_END,
    OG_SIM_EVENT_COUNT
} og_sim_event_type;

OG_EXPORT const char *og_sim_event_str(og_sim_event_type type);

typedef struct og_sim_event {
    og_sim_event_type type;
    og_real time;        /* s */
    int branch;          /* 0: the main flight (the top stage); k: stage k after it separated */
    int index;           /* motor index, recovery index or stage index; -1 if none */
    og_real altitude;    /* m above the launch site */
} og_sim_event;

/* ==== results ======================================================================================= */

/* A recovery device's deployment in a flight. */
typedef struct og_sim_deployment {
    int recovery;                /* index into og_model.recovery */
    int branch;                  /* the branch it opened on (0: the main flight) */
    og_real time;                /* s */
    og_real altitude;            /* m above the launch site */
    og_real speed;               /* m/s, the branch's total velocity (over the ground) then */
} og_sim_deployment;

/* How a flight ended (og_sim_summary.outcome). Only OG_FLIGHT_FLEW is a flight whose figures are a
 * flight's; the others say why not (og_flight_outcome_str and og_flight_outcome_explain, in the host
 * layer's ogive/flight.h, put it in words). */
typedef enum og_flight_outcome {
    OG_FLIGHT_UNDERWAY = 0,      /* not ended yet */
    OG_FLIGHT_FLEW,              /* cleared the launch guide and the main branch landed */
    OG_FLIGHT_NO_MOTOR,          /* no motor ever ignited (none in the configuration, or none at launch) */
    OG_FLIGHT_NO_LIFTOFF,        /* motors burnt, but the thrust never exceeded the weight */
    OG_FLIGHT_ROD_NOT_CLEARED,   /* lifted off but never left the launch guide */
    OG_FLIGHT_NOT_LANDED,        /* left the guide, but the time or step limit (or a stop) came first */
    OG_FLIGHT_FAILED,            /* the state stopped being finite (og_sim.status OG_ERR_STATE) */
    OG_FLIGHT_OUTCOME_COUNT
} og_flight_outcome;

typedef struct og_sim_summary {
    og_real apogee;              /* m above the launch site */
    og_real apogee_time;         /* s */
    og_real max_velocity;        /* m/s */
    og_real max_acceleration;    /* m/s^2 */
    og_real max_mach;
    og_real rod_velocity;        /* m/s at rod clearance */
    og_real deployment_velocity; /* m/s at the main branch's last deployment, as OpenRocket defines it
                                  * (the main parachute's, not the drogue's); NaN: none */
    og_real ground_hit_velocity; /* m/s through the air at impact (the v1 reference files are held to it) */
    og_real ground_hit_speed;    /* m/s relative to the ground at impact, the drift with the wind included
                                  * (OpenRocket 24's ground-hit velocity, its total velocity there) */
    og_real flight_time;         /* s to ground hit (or the end) */
    og_real landing_east;        /* m */
    og_real landing_north;       /* m */
    og_real optimum_delay;       /* s from the last burnout of the top stage to apogee */
    og_real ejection_delay;      /* s, the configured delay of that motor (negative: plugged; NaN: none) */
    og_real rod_stability;       /* calibers at the guide's clearance; NaN: undefined or not cleared */
    og_real min_stability;       /* calibers, the least in the powered ascent after the guide; NaN: none */
    og_real min_stability_time;  /* s */
    og_real thrust_weight;       /* mean thrust over weight from ignition to the guide's clearance; NaN */
    int deployment_count;
    og_sim_deployment deployments[OG_MAX_RECOVERY]; /* in the order they opened */
    int warning_count;           /* each kind once per component, the first time it is raised */
    og_warning warnings[OG_MAX_FLIGHT_WARNINGS];
    int steps;
    int evaluations;             /* of the derivatives (the aerodynamics' and the masses' calls), every
                                    branch's: what a flight costs, whatever the integrator */
    og_flight_outcome outcome;   /* set with OG_SIM_END */
    int event_count;
    og_sim_event events[OG_MAX_SIM_EVENTS]; /* the first OG_MAX_SIM_EVENTS events */
} og_sim_summary;

/* One sample of the flight: the quantities OpenRocket records, for traces and recorders. */
typedef struct og_flight_data {
    og_real time, altitude, vertical_velocity, total_velocity, vertical_acceleration, total_acceleration;
    og_real east, north, lateral_distance;
    og_real aoa, roll_rate, pitch_rate, yaw_rate;
    og_real mass, motor_mass, cg, cp, stability;  /* stability in calibers; NaN when undefined */
    og_real inertia_long, inertia_rot;
    og_real thrust, drag, cd, cd_friction, cd_pressure, cd_base, cn;
    og_real mach, reynolds, air_density, air_pressure, air_temperature, speed_of_sound;
    og_real wind_speed, time_step, gravity;
} og_flight_data;

/* A caller-provided trace buffer, filled every `interval` s (0: every step) up to `capacity`. */
typedef struct og_trace {
    og_flight_data *samples;
    int capacity;
    int count;
    og_real interval;
    /* internal */
    og_real next;
} og_trace;

/* What a flight computer's sensors see. */
typedef struct og_sensors {
    og_real time;
    og_real pressure;        /* Pa, static, at the rocket */
    og_real temperature;     /* K */
    og_real accel[3];        /* m/s^2, specific force along the body axes (an accelerometer) */
    og_real gyro[3];         /* rad/s, body rates */
} og_sensors;

/* ==== the flight ==================================================================================== */

struct og_sim;

/* Callbacks; any may be NULL. Each sees the flight read-only (a const view: time, branch, data,
 * summary, ...); to act on it (og_sim_deploy, og_sim_ignite, og_sim_stop ...) a listener calls the
 * actions on the og_sim it allocated, reached through `user`. Returning non-zero from step or event
 * stops the flight. step runs after each step is complete; a listener that holds the og_sim may also
 * change a branch's state by hand there (og_sim_refresh is then not needed: the next step starts from
 * what it finds). */
typedef struct og_listener {
    void *user;
    int (*step)(void *user, const struct og_sim *sim);
    int (*event)(void *user, const struct og_sim *sim, const og_sim_event *event);
    void (*forces)(void *user, const struct og_sim *sim, const og_aero_forces *forces);
} og_listener;

/* The integrator of a flight (og_sim_config.integrator). NULL is the default: RK4 with OpenRocket's
 * step rules (docs/figures.md 4.2.4), whose flights compare step for step with
 * OpenRocket's. The others are error-controlled embedded Runge-Kutta pairs with dense output
 * (docs/integrator.md): the step follows og_sim_config.tolerance; events (liftoff, rod clearance,
 * apogee, altitude deployments, ground hit) end a step where the dense output crosses them; breaks in
 * the thrust curves, burnouts and timed actions end a step too; the maximum velocity (and the Mach
 * number and acceleration there) is found on the dense output, and a trace's samples are taken at
 * their own times from it. A program that never names one does not link it (its own object). */
typedef struct og_integrator og_integrator;
/* Bogacki-Shampine 3(2): the one to choose (docs/integrator.md says why, on measured cost). */
OG_EXPORT extern const og_integrator og_integrator_adaptive;
/* Dormand-Prince 5(4), measured beside it. */
OG_EXPORT extern const og_integrator og_integrator_dp54;
/* "rk4" for NULL, else the integrator's name ("adaptive", "dp54"). */
OG_EXPORT const char *og_integrator_name(const og_integrator *integrator);

typedef struct og_sim_config {
    uint32_t seed;               /* wind turbulence and sensor noise; 0: the launch conditions' seed */
    og_real max_time;            /* s; 0: the launch conditions' max_time, else 1200 s */
    int max_steps;               /* 0: 200000 */
    og_real pressure_noise;      /* Pa, standard deviation of the simulated barometer */
    og_real accel_noise;         /* m/s^2 */
    og_real gyro_noise;          /* rad/s */
    int fixed_step;              /* 1: always launch->time_step (for convergence tests) */
    int no_recovery_3dof;        /* keep 6-DOF after deployment (tests) */
    int vacuum;                  /* no aerodynamic forces at all (analytic tests) */
    int base_drag_exhaust;       /* take the thrusting motors' area off the base drag (eq. 3.94);
                                    off by default, as in OpenRocket */
    int drag_model;              /* og_drag_model (aero.h): 0, OG_DRAG_SPEC, the technical documentation's
                                    methods; OG_DRAG_OPENROCKET, OpenRocket 24's code where it does
                                    otherwise (slower: the aerodynamics part by part) */
    og_real pad_time;            /* s the rocket sits on the pad before the launch ignitions (a flight
                                    computer calibrating); events keep their times from t = 0 */
    og_real max_step;            /* s, an upper bound on every step (0: none beyond the usual ones) */
    uint32_t noise_seed;         /* sensor noise; 0: derived from seed */
    og_warning_limits warn;      /* the flyers' limits of the flight's warnings; zeros: the defaults */
    og_trace *trace;             /* may be NULL */
    og_listener listener;
    const og_integrator *integrator; /* NULL: RK4 with OpenRocket's step rules (see og_integrator) */
    og_real tolerance;           /* the error-controlled integrators' relative tolerance per step; 0: 1e-3
                                    (docs/integrator.md) */
#if OG_WITH_DRAG_CURVE /* (a board build without them keeps og_sim's layout, and its flash, as it was) */
    const og_drag_curve *drag_curve; /* NULL: the predicted drag; else its C_D0 (og_drag_curve), not owned:
                                    must outlive the sim */
    og_real drag_scale;          /* the axial drag coefficient multiplied by it; 0: 1 */
#endif
} og_sim_config;

typedef struct og_branch {
    int active;                  /* still flying */
    int first_stage, last_stage; /* the stages flying together */
    og_real pos[3], vel[3];      /* world */
    og_real quat[4];             /* w, x, y, z: body to world */
    og_real omega[3];            /* rad/s, body frame */
    int on_rod, lifted, six_dof, tumbling, descending;
    og_real drag_area;           /* m^2, deployed recovery (3-DOF) */
    og_real stiffness;           /* 1/s, how fast drag relaxes the airspeed (3-DOF) */
} og_branch;

/* The flight state. The caller allocates it (static, stack, inside its own struct) and og_sim_init
 * fills it. The fields before `internal` are what a caller reads: the flight's time, its branches,
 * the motors' and recovery devices' state, the last step's data and the summary. They change only
 * through og_sim_step and the actions below (and a branch's state by hand, see og_listener). */
typedef struct og_sim {
    const og_model *model;
    const og_launch *launch;
    og_sim_config config;        /* as given to og_sim_init, its zeros replaced by the defaults */
    og_real time;                /* s since the launch */
    og_real dt;                  /* s, the last step */
    int done;
    og_status status;            /* OG_OK, or why the flight failed */
    og_branch branch[OG_MAX_STAGES];
    int attached_lowest;         /* lowest stage still on the main branch */
    uint8_t motor_ignited[OG_MAX_MOUNTS];
    uint8_t motor_burnt[OG_MAX_MOUNTS];
    og_real motor_ignition_time[OG_MAX_MOUNTS]; /* s */
    uint8_t deployed[OG_MAX_RECOVERY];
    og_flight_data data;         /* the last completed step */
    og_sim_summary summary;

    /* ---- what the actions set: the flight's own, never the shared model's ---- */
    og_real fin_cant[OG_MAX_AERO_FINS]; /* rad, the cant of each of model->aero_parts.fins in this
                                           flight (og_sim_init copies the model's; og_sim_set_cant) */
    og_real step_until;          /* s: when later than sim->time, the next step ends there at the
                                    latest (a caller that must see the flight at given times, such
                                    as a lock-step link's frames); 0: no such bound */
    og_real guide_start;         /* m: the launch guide's start, as a distance along the guide's direction
                                    from the launch point (og_sim_init: 0): the rocket leaves the guide
                                    a rod length beyond it (an air start moves it with the rocket) */

    /* internal: the simulator's own state and caches; no caller reads or writes them */
    struct og_sim_internal {
        og_atmosphere atmosphere;
        og_wind wind;
        og_rng noise;                /* the sensors' */
        int pending_count;
        struct og_sim_pending {
            og_real time;            /* s */
            int action;              /* sim.c's action code */
            int index;               /* motor, recovery or stage index */
        } pending[OG_MAX_PENDING];   /* actions scheduled after a delay */
        og_real rod_dir[3];          /* world, unit */
        og_real last_burnout;        /* s, of a top-stage motor; negative: none yet */
        og_real max_altitude_seen;   /* m above the launch site */
        og_real specific_force[3];   /* m/s^2, body frame, the last step */
        og_real pitch_omega2;        /* (rad/s)^2, the pitch oscillation's natural frequency squared */
        og_real roll_lambda;         /* 1/s, the roll damping's decay rate */
        og_real pitch_lambda;        /* 1/s, the pitch and yaw damping's decay rate */
        int unstable;                /* OG_SIM_UNSTABLE was raised */
        og_real gravity_surface;     /* m/s^2 at sea level at the launch latitude */
        og_air_local air;            /* the air to second order about the last step start that needed it */
        int k1_valid;                /* k1 of the next step is the last record's derivative */
        int inertia_valid;           /* inertia_cache holds the main branch's masses at inertia_time (1),
                                        or from then on until an event (2: the motors have settled) */
        og_real inertia_time;        /* s */
        og_real inertia_cache[7];    /* mass, cg, inertias, thrust, nozzle area, motor mass (sim.c) */
        og_real k1_cache[12];        /* velocity, acceleration, rate, angular acceleration */
        /* the error-controlled integrators' (sim-adaptive.c) */
        og_real h_next[OG_MAX_STAGES];   /* s, the step each branch's error control proposes next; 0:
                                            none yet (each branch flies over steps of its own) */
        og_real err_prev[OG_MAX_STAGES]; /* each branch's last accepted step's scaled error; 0: none yet */
        int fsal;                    /* data and k1_cache hold the step end's record already */
        og_real ends[OG_MAX_STAGES][13]; /* each branch's state at the step's end: pos, vel, omega, quat */
        og_real k_ends[OG_MAX_STAGES][13]; /* each branch but the main one's derivative at its end state
                                              (velocity, acceleration, rate, angular acceleration), its
                                              drag area then; negative there: none */
        int k_ends_events;           /* summary.event_count when k_ends was written */
        og_real guide_impulse;       /* N s of thrust, and N s of weight, from ignition to the guide's */
        og_real guide_weight;        /* clearance (summary.thrust_weight) */
        int rod_record;              /* the guide was cleared in this step: its record gives the figures */
        og_real warn_from;           /* s: the angle-of-attack warning's start, 0.25 s past the guide */
        og_real max_vz;              /* m/s, the main branch's highest vertical velocity yet */
        int coasting;                /* a copy flown to find the apogee without its recovery devices */
        /* each branch but the lead's last step of its own (sim-adaptive.c), which may reach past the
           lead's step end (the branch's state there is that step's dense output): its start and length
           (0: none), the share of it reached (1, or its first event's place), its start state and its
           first three stages (velocity, acceleration, rate, angular acceleration; its end derivative
           is in k_ends). Last in the struct, so that sim.c's offsets stay as they were. */
        og_real seg_t0[OG_MAX_STAGES];
        og_real seg_h[OG_MAX_STAGES];
        og_real seg_th[OG_MAX_STAGES];
        og_real seg_y0[OG_MAX_STAGES][13];
        og_real seg_k[OG_MAX_STAGES][3][12];
    } internal;
} og_sim;

/* Readies a flight of `model` under `launch`; cfg may be NULL for defaults. A caller compiled with
 * other limits than the library is refused (OG_ERR_ABI: ogive/abi.h). An inline wrapper of
 * og_sim_init_stamped, which it gives the caller's OG_ABI_STAMP. */
static inline OG_CHECK_RESULT og_status og_sim_init(og_sim *sim, const og_model *model, const og_launch *launch,
                                                    const og_sim_config *cfg, og_error *err);

/* ---- what the inline wrappers call: `abi` is the caller's stamp and figures (ogive/abi.h) ---- */
OG_EXPORT OG_CHECK_RESULT og_status og_model_compile_stamped(og_model *model, const og_rocket *rocket, int config,
                                                             const og_motor *const *motors, og_error *err,
                                                             const og_abi *abi);
OG_EXPORT OG_CHECK_RESULT og_status og_model_compile_with_layout_stamped(og_model *model, const og_rocket *rocket,
                                                                         const og_layout *layout, int config,
                                                                         const og_motor *const *motors,
                                                                         og_error *err, const og_abi *abi);
OG_EXPORT OG_CHECK_RESULT og_status og_sim_init_stamped(og_sim *sim, const og_model *model, const og_launch *launch,
                                                        const og_sim_config *cfg, og_error *err, const og_abi *abi);

/* This translation unit's stamp and figures (one copy per unit that calls the wrappers). */
static inline const og_abi *og_abi_caller_(void)
{
#if OG_WITH_ABI_DETAIL
    static const char *const names[] = { OG_ABI_LIMITS_(OG_ABI_NAME_) };
    static const uint32_t values[] = OG_ABI_VALUES;
    static const og_abi abi = { OG_ABI_STAMP, (uint32_t)(sizeof names / sizeof names[0]), names, values };
#else
    static const og_abi abi = { OG_ABI_STAMP, 0, 0, 0 }; /* a board's library names no figure */
#endif
    return &abi;
}

static inline og_status og_model_compile(og_model *model, const og_rocket *rocket, int config,
                                         const og_motor *const *motors, og_error *err)
{
    return og_model_compile_stamped(model, rocket, config, motors, err, og_abi_caller_());
}

static inline og_status og_model_compile_with_layout(og_model *model, const og_rocket *rocket,
                                                     const og_layout *layout, int config,
                                                     const og_motor *const *motors, og_error *err)
{
    return og_model_compile_with_layout_stamped(model, rocket, layout, config, motors, err, og_abi_caller_());
}

static inline og_status og_sim_init(og_sim *sim, const og_model *model, const og_launch *launch,
                                    const og_sim_config *cfg, og_error *err)
{
    return og_sim_init_stamped(sim, model, launch, cfg, err, og_abi_caller_());
}

/* Advances one step. Returns the number of events the step raised (written to events, up to max,
 * may be NULL), or a negative og_status when the flight failed; 0 also when the flight is over
 * (see sim->done). OG_ERR_STATE (also in sim->status, with an end event) when the state stops being
 * finite, which only a degenerate design does; the summary keeps the figures of the last good step. */
OG_EXPORT int og_sim_step(og_sim *sim, og_sim_event *events, int max);

/* Flies to the end (ground hit of the main branch and every separated stage, max time or a stop). */
OG_EXPORT OG_CHECK_RESULT og_status og_sim_run(og_sim *sim);

/* Actions for listeners and flight computers. Each acts on this flight only (the model stays as it
 * is, so flights sharing a model on several threads stay independent) and takes effect from the next
 * step; each drops the derivative the next step would otherwise reuse from the last record, which a
 * listener that only reads leaves in place.
 *
 * og_sim_deploy: deploys model->recovery[recovery_index] now (OG_SIM_DEPLOYMENT is raised before it
 *   returns). OG_ERR_RANGE for no such device, OG_ERR_STATE when deployed already or its stage has
 *   stopped flying.
 * og_sim_ignite: lights model->motors[motor_index] now (OG_SIM_IGNITION). OG_ERR_RANGE, or
 *   OG_ERR_STATE when lit already.
 * og_sim_stop: ends the flight after the present step (the listener's step callback returning
 *   non-zero does the same). */
OG_EXPORT OG_CHECK_RESULT og_status og_sim_deploy(og_sim *sim, int recovery_index);
OG_EXPORT OG_CHECK_RESULT og_status og_sim_ignite(og_sim *sim, int motor_index);
OG_EXPORT void og_sim_stop(og_sim *sim);
/* The same as og_sim_deploy and og_sim_ignite at a later time (s): the flight's step ends there, so
 * the action takes effect at that very time (a command that a flight computer sent after a sample,
 * acting at the sample's time plus the board's latency). A time not after sim->time acts now.
 * OG_ERR_FULL when OG_MAX_PENDING actions are waiting already. */
OG_EXPORT OG_CHECK_RESULT og_status og_sim_deploy_at(og_sim *sim, int recovery_index, og_real time);
OG_EXPORT OG_CHECK_RESULT og_status og_sim_ignite_at(og_sim *sim, int motor_index, og_real time);
/* Sets the cant (rad, within +-15 degrees) of fin set `component` for this flight: sim->fin_cant of
 * every fin part of that component. OG_ERR_RANGE for a cant out of range, OG_ERR_NOT_FOUND when the
 * model has no fin set of that component. */
OG_EXPORT OG_CHECK_RESULT og_status og_sim_set_cant(og_sim *sim, uint16_t component, og_real cant);

/* Recomputes sim->data (and what the sensors read) for the present state; og_sim_init and every
 * step do it already, call it after changing the state by hand (it drops the cached derivative too). */
OG_EXPORT void og_sim_refresh(og_sim *sim);

/* The sensors at the end of the last step, with the configured noise. */
OG_EXPORT void og_sim_sensors(og_sim *sim, og_sensors *out);

#ifdef __cplusplus
}
#endif

#endif
