/* ogive: the design model. A rocket is a tree of components held in a fixed array the caller owns.
 *
 * The tree is linked by uint16_t indices (parent, first child, next sibling), never by pointers, so a
 * design can be copied with `=` or memcpy. Index 0 is always the rocket itself (OG_KIND_ROCKET); its
 * children are stages, and the stages hold the body components in order from the nose down.
 * Parameters follow OpenRocket's .ork elements (named after them where sensible) and are SI:
 * lengths in m, angles in rad, masses in kg, densities in kg/m^3 (bulk), kg/m^2 (surface) or kg/m (line).
 */
#ifndef OGIVE_COMPONENT_H
#define OGIVE_COMPONENT_H

#include <stdint.h>
#include "ogive/types.h"

#ifdef __cplusplus
extern "C" {
#endif

#define OG_NONE ((uint16_t)0xFFFF) /* "no component" in a link field */
#define OG_ROOT ((uint16_t)0)      /* the rocket itself */

typedef enum og_kind {
    OG_KIND_NONE = 0,     /* an unused slot */
    OG_KIND_ROCKET,
    OG_KIND_STAGE,
    OG_KIND_NOSE_CONE,
    OG_KIND_TRANSITION,
    OG_KIND_BODY_TUBE,
    OG_KIND_TRAPEZOID_FINS,
    OG_KIND_ELLIPTICAL_FINS,
    OG_KIND_FREEFORM_FINS,
    OG_KIND_TUBE_FINS,
    OG_KIND_LAUNCH_LUG,
    OG_KIND_RAIL_BUTTON,
    OG_KIND_INNER_TUBE,
    OG_KIND_TUBE_COUPLER,
    OG_KIND_CENTERING_RING,
    OG_KIND_BULKHEAD,
    OG_KIND_ENGINE_BLOCK,
    OG_KIND_MASS,
    OG_KIND_SHOCK_CORD,
    OG_KIND_PARACHUTE,
    OG_KIND_STREAMER,
    OG_KIND_COUNT
} og_kind;

/* ---- shared parameter types ---- */

/* Where a component sits along its parent, as OpenRocket's <axialoffset method="..."> says. */
typedef enum og_axial_method {
    OG_AXIAL_AFTER = 0,  /* body components: after the previous sibling (offset added) */
    OG_AXIAL_TOP,        /* fore ends aligned, plus offset (positive aftwards) */
    OG_AXIAL_MIDDLE,     /* middles aligned, plus offset */
    OG_AXIAL_BOTTOM,     /* aft ends aligned, plus offset */
    OG_AXIAL_ABSOLUTE    /* fore end at offset from the rocket's nose tip */
} og_axial_method;

typedef struct og_position {
    og_axial_method method;
    og_real offset;      /* m, positive aftwards */
} og_position;

typedef enum og_material_type {
    OG_MATERIAL_BULK = 0,    /* density in kg/m^3 */
    OG_MATERIAL_SURFACE,     /* density in kg/m^2 (parachute and streamer fabric) */
    OG_MATERIAL_LINE         /* density in kg/m (shock cords, shroud lines) */
} og_material_type;

typedef struct og_material {
    og_material_type type;
    og_real density;             /* kg/m^3, kg/m^2 or kg/m as type says */
    char name[OG_MAX_NAME];      /* "Cardboard"; informative only */
} og_material;

/* Surface finish (figures-beyond-the-text.md gives the roughness of each). */
typedef enum og_finish {
    OG_FINISH_NORMAL = 0,  /* regular paint, 60 um */
    OG_FINISH_ROUGH,       /* 500 um */
    OG_FINISH_UNFINISHED,  /* 150 um */
    OG_FINISH_SMOOTH,      /* 20 um */
    OG_FINISH_POLISHED,    /* 2 um */
    OG_FINISH_COUNT
} og_finish;

/* Roughness height R_s of a finish, m. */
OG_EXPORT og_real og_finish_roughness(og_finish finish);

/* Measured values that replace computed ones (section 4.2.3). With a `*_subcomponents` flag set the
 * override stands for this component and everything below it (OpenRocket's overridesubcomponents). */
typedef struct og_override {
    uint8_t mass_enabled;
    uint8_t cg_enabled;
    uint8_t cd_enabled;
    uint8_t mass_subcomponents;
    uint8_t cg_subcomponents;
    uint8_t cd_subcomponents;
    og_real mass;            /* kg */
    og_real cg;              /* m from the component's fore end */
    og_real cd;              /* drag coefficient, reference area of the rocket */
} og_override;

/* Events that can separate a stage, deploy recovery or ignite a motor. */
typedef enum og_event_kind {
    OG_EVENT_NEVER = 0,
    OG_EVENT_LAUNCH,
    OG_EVENT_IGNITION,         /* this stage's motor ignites */
    OG_EVENT_UPPER_IGNITION,   /* the next stage up ignites */
    OG_EVENT_BURNOUT,
    OG_EVENT_EJECTION,         /* the motor's ejection charge */
    OG_EVENT_APOGEE,
    OG_EVENT_ALTITUDE,         /* descending past an altitude */
    OG_EVENT_AUTOMATIC,        /* motor ignition: launch for the lowest stage, else lower stage burnout */
    OG_EVENT_TIMER,            /* a time after launch */
    OG_EVENT_SEPARATION,       /* recovery: this stage separates */
    OG_EVENT_LOWER_SEPARATION  /* recovery: the stage below separates */
} og_event_kind;

/* ---- per-kind parameters ---- */

typedef enum og_shape {
    OG_SHAPE_CONICAL = 0,
    OG_SHAPE_OGIVE,        /* parameter: 0 (cone) .. 1 (tangent ogive), eq. A.3 */
    OG_SHAPE_ELLIPSOID,
    OG_SHAPE_POWER,        /* parameter: exponent 0 .. 1, eq. A.8 */
    OG_SHAPE_PARABOLIC,    /* parameter: K 0 .. 1, eq. A.7 */
    OG_SHAPE_HAACK,        /* parameter: 0 (Von Karman) .. 1/3 (LV-Haack), eq. A.9 */
    OG_SHAPE_COUNT
} og_shape;

typedef struct og_shoulder {
    og_real radius;      /* m, outer radius of the shoulder */
    og_real length;      /* m; 0 means no shoulder */
    og_real thickness;   /* m */
    uint8_t capped;      /* closed by a disc of the shoulder's thickness at its end */
} og_shoulder;

/* Nose cones and transitions share one description: a nose cone is a transition whose fore radius
 * is zero (or whose aft radius is zero when flipped). */
typedef struct og_transition {
    og_shape shape;
    og_real shape_parameter;
    uint8_t clipped;         /* transitions: a cropped nose cone (1) or a scaled one (0), A.7 */
    uint8_t filled;          /* solid; thickness ignored */
    uint8_t fore_radius_auto;  /* take the radius of the body before */
    uint8_t aft_radius_auto;   /* take the radius of the body after */
    uint8_t flipped;           /* nose cones only: pointing aft (a tail cone) */
    og_real length;            /* m */
    og_real fore_radius;       /* m; nose cones: 0 */
    og_real aft_radius;        /* m */
    og_real thickness;         /* m, wall thickness, measured normal to the surface */
    og_shoulder fore_shoulder;
    og_shoulder aft_shoulder;
} og_transition;

/* Ignition and the motor position of a motor mount; which motor is in it is set per
 * configuration in og_rocket. */
typedef struct og_motor_mount {
    uint8_t is_mount;
    og_event_kind ignition_event;  /* OG_EVENT_AUTOMATIC, LAUNCH, BURNOUT, EJECTION, TIMER ... */
    og_real ignition_delay;        /* s */
    og_real overhang;              /* m the motor extends past the mount's aft end */
} og_motor_mount;

typedef struct og_body_tube {
    og_real length;        /* m */
    og_real outer_radius;  /* m */
    uint8_t radius_auto;   /* follow the neighbouring body components */
    uint8_t filled;
    og_real thickness;     /* m */
    og_motor_mount mount;
} og_body_tube;

typedef enum og_cross_section {
    OG_SECTION_SQUARE = 0,
    OG_SECTION_ROUNDED,
    OG_SECTION_AIRFOIL
} og_cross_section;

typedef struct og_fin_point {
    og_real x;   /* m aft of the fin's root leading edge */
    og_real y;   /* m out from the root (span direction) */
} og_fin_point;

/* Trapezoidal, elliptical and free-form fin sets. Shape fields that a kind does not use are ignored. */
typedef struct og_fins {
    int count;                    /* fins in the set, 1..8 */
    og_real root_chord;           /* m (trapezoid, elliptical) */
    og_real tip_chord;            /* m (trapezoid) */
    og_real height;               /* m, span (trapezoid, elliptical) */
    og_real sweep_length;         /* m, root leading edge to tip leading edge (trapezoid) */
    og_real thickness;            /* m */
    og_cross_section cross_section;
    og_real cant;                 /* rad */
    og_real rotation;             /* rad, angle of the first fin about the body axis */
    og_real fillet_radius;        /* m */
    og_real fillet_density;       /* kg/m^3 of the fillet material */
    og_real tab_height;           /* m, tab into the body (mass only) */
    og_real tab_length;           /* m */
    og_real tab_position;         /* m, tab's fore end aft of the root leading edge */
    int point_count;              /* free-form: points of the outline */
    og_fin_point points[OG_MAX_FIN_POINTS]; /* free-form: from (0,0) along the leading edge, round
                                               the tip, back to (root chord, 0) */
} og_fins;

typedef struct og_tube_fins {
    int count;             /* tubes around the body */
    og_real length;        /* m */
    og_real outer_radius;  /* m */
    uint8_t radius_auto;   /* touch their neighbours and the body */
    og_real thickness;     /* m */
    og_real rotation;      /* rad */
} og_tube_fins;

typedef struct og_launch_lug {
    og_real outer_radius;  /* m */
    og_real thickness;     /* m */
    og_real length;        /* m */
    int instances;
    og_real separation;    /* m between instances */
    og_real angle;         /* rad about the body axis */
} og_launch_lug;

typedef struct og_rail_button {
    og_real outer_diameter;  /* m */
    og_real inner_diameter;  /* m (the neck) */
    og_real height;          /* m, total from the body surface */
    og_real base_height;     /* m */
    og_real flange_height;   /* m */
    og_real screw_height;    /* m */
    int instances;
    og_real separation;      /* m */
    og_real angle;           /* rad */
} og_rail_button;

typedef enum og_cluster {
    OG_CLUSTER_SINGLE = 0,
    OG_CLUSTER_DOUBLE,
    OG_CLUSTER_3_ROW,
    OG_CLUSTER_3_RING,
    OG_CLUSTER_4_ROW,
    OG_CLUSTER_4_RING,
    OG_CLUSTER_5_RING,
    OG_CLUSTER_6_ROW,
    OG_CLUSTER_6_RING,
    OG_CLUSTER_7_RING,   /* a ring of six round one in the middle */
    OG_CLUSTER_8_RING,
    OG_CLUSTER_9_SQUARE,
    OG_CLUSTER_COUNT
} og_cluster;

/* Number of tubes in a cluster configuration. */
OG_EXPORT int og_cluster_count(og_cluster cluster);
/* Position of tube i of a cluster, in units of the tube's outer diameter times the cluster scale:
 * y, z across the body axis. Returns OG_ERR_RANGE for i outside 0..count-1. */
OG_EXPORT og_status og_cluster_position(og_cluster cluster, int i, og_real *y, og_real *z);

/* Inner tubes, tube couplers, centering rings, bulkheads and engine blocks: a ring between two
 * radii. Inner tubes and couplers give a thickness; rings give an inner radius. */
typedef struct og_ring {
    og_real length;           /* m */
    og_real outer_radius;     /* m */
    og_real inner_radius;     /* m (centering rings; bulkheads: 0) */
    og_real thickness;        /* m (inner tubes, couplers, engine blocks) */
    uint8_t outer_auto;       /* the parent's inner radius */
    uint8_t inner_auto;       /* the outer radius of the inner tube inside (or 0) */
    uint8_t uses_thickness;   /* inner = outer - thickness */
    og_real radial_position;  /* m off the axis */
    og_real radial_direction; /* rad */
    int instances;            /* rings in a row (centering rings, bulkheads) */
    og_real separation;       /* m between instances */
    /* inner tubes */
    og_cluster cluster;
    og_real cluster_scale;
    og_real cluster_rotation; /* rad */
    og_motor_mount mount;
} og_ring;

typedef enum og_mass_type {
    OG_MASS_GENERIC = 0, OG_MASS_ALTIMETER, OG_MASS_FLIGHT_COMPUTER, OG_MASS_DEPLOYMENT_CHARGE,
    OG_MASS_TRACKER, OG_MASS_PAYLOAD, OG_MASS_RECOVERY_HARDWARE, OG_MASS_BATTERY
} og_mass_type;

/* Mass components, shock cords and recovery devices are packed into a cylinder. */
typedef struct og_packed {
    og_real length;           /* m */
    og_real radius;           /* m */
    og_real radial_position;  /* m */
    og_real radial_direction; /* rad */
} og_packed;

typedef struct og_mass_part {
    og_packed packed;
    og_real mass;             /* kg */
    og_mass_type type;
} og_mass_part;

typedef struct og_shock_cord {
    og_packed packed;
    og_real cord_length;      /* m; mass = cord_length * material.density (line) */
} og_shock_cord;

typedef struct og_deployment {
    og_event_kind event;      /* EJECTION, APOGEE, ALTITUDE, TIMER, NEVER, ... */
    og_real altitude;         /* m, for OG_EVENT_ALTITUDE */
    og_real delay;            /* s after the event */
} og_deployment;

typedef struct og_parachute {
    og_packed packed;
    og_real diameter;         /* m, canopy */
    og_real cd;               /* drag coefficient; used when cd_auto is 0 */
    uint8_t cd_auto;          /* 0.8 (figures-beyond-the-text.md) */
    int line_count;
    og_real line_length;      /* m */
    og_material line_material; /* line density, kg/m */
    og_real spill_hole_diameter; /* m */
    og_deployment deploy;
} og_parachute;

typedef struct og_streamer {
    og_packed packed;
    og_real strip_length;     /* m */
    og_real strip_width;      /* m */
    og_real cd;
    uint8_t cd_auto;          /* eq. C.6 */
    og_deployment deploy;
} og_streamer;

typedef struct og_stage {
    og_event_kind separation_event;   /* UPPER_IGNITION (default), IGNITION, BURNOUT, EJECTION,
                                         LAUNCH, NEVER */
    og_real separation_delay;         /* s */
} og_stage;

/* One node of the tree. */
typedef struct og_component {
    og_kind kind;
    char name[OG_MAX_NAME];
    uint16_t parent, first_child, next_sibling;
    og_position position;
    og_material material;
    og_finish finish;
    og_override override;
    union {
        og_stage stage;
        og_transition transition;   /* nose cones and transitions */
        og_body_tube body_tube;
        og_fins fins;               /* trapezoid, elliptical and free-form */
        og_tube_fins tube_fins;
        og_launch_lug launch_lug;
        og_rail_button rail_button;
        og_ring ring;               /* inner tube, coupler, centering ring, bulkhead, engine block */
        og_mass_part mass;
        og_shock_cord shock_cord;
        og_parachute parachute;
        og_streamer streamer;
    } u;
} og_component;

/* ---- motor configurations ---- */

/* Which motor a mount holds in one configuration; the motor itself is looked up by the host layer
 * (or given by the firmware) from manufacturer, designation and digest. */
typedef struct og_motor_slot {
    uint16_t mount;                  /* component index of the mount, OG_NONE if unused */
    char manufacturer[OG_MAX_NAME];
    char designation[OG_MAX_NAME];
    char digest[33];                 /* lowercase hex MD5, "" if unknown */
    og_real delay;                   /* s, ejection delay; negative: plugged */
    og_event_kind ignition_event;    /* per configuration; OG_EVENT_AUTOMATIC: the mount's */
    og_real ignition_delay;          /* s */
} og_motor_slot;

/* A stage's separation or a recovery device's deployment, set differently in one configuration. */
typedef struct og_config_event {
    uint16_t component;              /* the stage or the recovery device */
    og_event_kind event;
    og_real altitude;                /* m, for OG_EVENT_ALTITUDE */
    og_real delay;                   /* s */
} og_config_event;

typedef struct og_config {
    char id[40];                     /* OpenRocket's configid (a UUID), or "" */
    char name[OG_MAX_NAME];
    int slot_count;
    og_motor_slot slots[OG_MAX_MOUNTS];
    int event_count;
    og_config_event events[OG_MAX_CONFIG_EVENTS];
} og_config;

typedef enum og_reference_type {
    OG_REFERENCE_MAXIMUM = 0,   /* maximum body diameter */
    OG_REFERENCE_NOSECONE,      /* base of the nose cone */
    OG_REFERENCE_CUSTOM
} og_reference_type;

/* The design: owned by the caller. A zeroed og_rocket is not valid: call og_rocket_init. */
typedef struct og_rocket {
    char name[OG_MAX_NAME];
    og_reference_type reference_type;
    og_real custom_reference_length;   /* m, used with OG_REFERENCE_CUSTOM */
    int config_count;
    int default_config;                /* index into configs, -1 if none */
    og_config configs[OG_MAX_CONFIGS];
    /* internal */
    uint16_t count;                    /* slots in use */
    og_component components[OG_MAX_COMPONENTS];
} og_rocket;

/* ---- the tree ---- */

/* Makes an empty design: the rocket root (index 0) named `name` (NULL for "Rocket"), no stages. */
OG_EXPORT void og_rocket_init(og_rocket *rocket, const char *name);

/* Fills *component with the defaults of its kind (OpenRocket's defaults: a 10 cm ogive nose cone of
 * 12.5 mm radius, a 30 cm body tube, three fins, cardboard ...), named after the kind. */
OG_EXPORT og_status og_component_defaults(og_component *component, og_kind kind);

/* Whether a component of kind `child` may sit under one of kind `parent`. */
OG_EXPORT int og_kind_allowed(og_kind parent, og_kind child);

/* The .ork element name of a kind ("nosecone"), or "" for OG_KIND_NONE. */
OG_EXPORT const char *og_kind_name(og_kind kind);

/* Copies *component into the design as the last child of `parent` (or, with `before` not OG_NONE,
 * just before that child). The link fields of *component are ignored. Writes the new index to *index
 * (may be NULL). Returns OG_ERR_FULL when OG_MAX_COMPONENTS slots are used, OG_ERR_INVALID when the
 * parent cannot hold that kind, OG_ERR_NOT_FOUND when parent or before is not in the tree. */
OG_EXPORT OG_CHECK_RESULT og_status og_rocket_add(og_rocket *rocket, uint16_t parent, uint16_t before,
                                                  const og_component *component, uint16_t *index,
                                                  og_error *err);

/* Removes a component and everything under it. The root cannot be removed. Indices of other
 * components stay as they were. */
OG_EXPORT OG_CHECK_RESULT og_status og_rocket_remove(og_rocket *rocket, uint16_t index);

/* Moves a component (with its subtree) under `parent`, before `before` (OG_NONE: last). Refuses to
 * move a component into its own subtree or under a parent that cannot hold it. */
OG_EXPORT OG_CHECK_RESULT og_status og_rocket_move(og_rocket *rocket, uint16_t index, uint16_t parent,
                                                   uint16_t before);

/* The component at index, or NULL when the index is out of range or the slot is unused. */
OG_EXPORT og_component *og_rocket_get(og_rocket *rocket, uint16_t index);
OG_EXPORT const og_component *og_rocket_cget(const og_rocket *rocket, uint16_t index);

/* The first component (depth-first order) whose name is `name`; OG_NONE if none. */
OG_EXPORT uint16_t og_rocket_find(const og_rocket *rocket, const char *name);

/* Depth-first order: the component after `index` (start with OG_ROOT), OG_NONE at the end.
 * *depth (may be NULL) is kept up to date: 0 for the root. */
OG_EXPORT uint16_t og_rocket_next(const og_rocket *rocket, uint16_t index, int *depth);

/* The stage a component belongs to (its ancestor of kind stage), OG_NONE for the root. */
OG_EXPORT uint16_t og_rocket_stage_of(const og_rocket *rocket, uint16_t index);
/* Stages from the top (0, the sustainer) down; writes up to max indices, returns how many there are. */
OG_EXPORT int og_rocket_stages(const og_rocket *rocket, uint16_t *stages, int max);

/* Checks every parameter of every component: ranges (no negative length, thickness within the
 * radius, fins with no point behind their own root, at least one stage ...), and the tree's links.
 * On the first problem fills err with the component's index, its name and the field in `where`
 * and returns OG_ERR_RANGE or OG_ERR_INVALID. */
OG_EXPORT OG_CHECK_RESULT og_status og_rocket_validate(const og_rocket *rocket, og_error *err);

/* Checks one component's own parameters (no tree context). */
OG_EXPORT OG_CHECK_RESULT og_status og_component_validate(const og_component *component, og_error *err);

/* Adds a motor configuration and returns its index in *config (may be NULL); OG_ERR_FULL past
 * OG_MAX_CONFIGS. */
OG_EXPORT OG_CHECK_RESULT og_status og_rocket_add_config(og_rocket *rocket, const char *id, int *config);

/* Puts a motor into `mount` in configuration `config` (replacing what was there). */
OG_EXPORT OG_CHECK_RESULT og_status og_rocket_set_motor(og_rocket *rocket, int config, uint16_t mount,
                                                        const og_motor_slot *slot);

#ifdef __cplusplus
}
#endif

#endif
