/* ogive: aerodynamics (chapter 3 and Appendix B of the technical documentation): normal force,
 * pitching moment, centre of pressure, drag, roll and damping moments of the rocket and of each of
 * its components, for given flight conditions.
 *
 * Two steps. og_aero_compile turns a design and its layout into an og_aero_model that holds every
 * quantity that depends only on the geometry (areas, volumes, fin constants, the fin CP polynomial,
 * the summed per-Mach pressure-drag table of the nose cones and shoulders, reference area and
 * length). og_aero_compute then evaluates the forces at one flight condition; it allocates nothing,
 * loops over no fine grid and calls few transcendental functions (one log, one sin, a few square
 * roots), so the simulator can call it at every Runge-Kutta stage. The Mach functions that are the
 * same for every design (eqs. 3.83, 3.89, the Busemann coefficients at Mach 1.5) are constant tables
 * in the library (src/core/aero-tables.c), not in the model.
 *
 * Conventions. x is measured from the nose tip aftwards along the body axis. The angle of attack
 * alpha (0..pi) is the angle between the body axis and the airflow; the normal force CN and the
 * pitching moment Cm act in the plane of alpha. Cm is taken about the nose tip and is positive in the
 * sense that turns the nose towards the airflow (it reduces alpha) when CN > 0 acts aft of the point of
 * reference: the moment about a point x0 is Cm - CN x0 / d (eq. 3.3). The lateral direction theta is
 * the direction, about the body axis and measured like a fin set's rotation, towards which the airflow
 * crosses the rocket; Cside and Cyaw are the force and the moment about the nose tip in the plane at
 * right angles to that of alpha (theta + 90 degrees). All coefficients use the model's reference area
 * and length (eqs. 3.1, 3.2, 3.9, 3.10).
 */
#ifndef OGIVE_AERO_H
#define OGIVE_AERO_H

#include <stdint.h>
#include "ogive/geometry.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The fixed Mach grid of the pressure-drag tables: 0..0.5 by 0.1, 0.5..1.5 by 0.025, 1.5..5 by 0.1. */
#define OG_AERO_MACH_POINTS 81
#define OG_AERO_MACH_MAX 5.0 /* above it the tables hold their last value and a warning is raised */

/* ---- the drag model ---- */

/* Which methods the evaluation follows (og_aero_conditions.drag_model, og_sim_config.drag_model).
 * OG_DRAG_OPENROCKET reproduces OpenRocket 24's code where it departs from the technical
 * documentation: a nose cone's or shoulder's pressure drag from its joint angle taken at 99 % of its
 * length (none at all for a tangent ogive, in place of B.5's cone of equal length and diameter) with
 * OpenRocket's interpolated curves, the body's friction corrected by 1 + 1/(2 L/r) (eq. 3.85 has
 * L/d), launch lugs as open tubes (the Darcy-Weisbach drop through the bore and 0.7 of the wall's
 * stagnation and base drag) and rail buttons as cylinders in the boundary layer. Without
 * OG_WITH_OPENROCKET_DRAG (config.h) the library has only OG_DRAG_SPEC and takes any other value as it. */
typedef enum og_drag_model {
    OG_DRAG_SPEC = 0,       /* the technical documentation's methods (the default) */
    OG_DRAG_OPENROCKET = 1  /* OpenRocket 24's code where it does otherwise */
} og_drag_model;

/* ---- warnings (section 5.1.4) ---- */

/* One bit each; og_aero_warning_str gives the text. Geometry warnings are found by og_aero_compile
 * (og_aero_stack.warnings), the others by og_aero_compute; og_aero_forces.warnings holds both. */
typedef enum og_aero_warning {
    OG_AERO_WARN_LARGE_AOA = 1u << 0,          /* alpha above 17.5 degrees */
    OG_AERO_WARN_DISCONTINUITY = 1u << 1,      /* body radius jumps, or a gap between body components */
    OG_AERO_WARN_NOT_SMOOTH = 1u << 2,         /* body profile kinks by more than 30 degrees at a joint */
    OG_AERO_WARN_TRANSITION_SPEED = 1u << 3,   /* shoulder above Mach 1 or boattail above Mach 0.8 (3.4.3) */
    OG_AERO_WARN_SUPERSONIC_BODY = 1u << 4,    /* body CN and CP taken as subsonic above Mach 1.1 (3.2.1) */
    OG_AERO_WARN_JAGGED_FIN = 1u << 5,         /* a free-form fin with a jagged edge (Fig. 3.3) */
    OG_AERO_WARN_FINS_ON_TRANSITION = 1u << 6, /* fins on a nose cone or transition */
    OG_AERO_WARN_THICK_FIN = 1u << 7,          /* fins thicker than a quarter of the body diameter */
    OG_AERO_WARN_MANY_FINS = 1u << 8,          /* more than 8 parallel fins (eq. 3.54) */
    OG_AERO_WARN_BLUNT_NOSE = 1u << 9,         /* nose cone shorter than half its diameter (3.4.3) */
    OG_AERO_WARN_MACH_RANGE = 1u << 10,        /* Mach above OG_AERO_MACH_MAX */
    OG_AERO_WARN_TUBE_FINS = 1u << 11          /* tube fins: an approximation beyond chapter 3 */
} og_aero_warning;

#define OG_AERO_WARN_COUNT 12

/* The text of one warning bit ("large angle of attack ..."), "" for a value that is not one bit. */
OG_EXPORT const char *og_aero_warning_str(uint32_t bit);

/* ---- the compiled model ---- */

/* A compiled model is in two pieces: the parts (og_aero_parts: what each component contributes, in
 * lists by kind) and a stack (og_aero_stack: what one set of stages flying together adds up to:
 * reference area and length, the aft end, the sums the evaluation uses). og_aero_model holds one of
 * each. og_model holds the parts of the whole rocket once and one stack per set of stages 0..k: the
 * parts of stages 0..k are the first entries of each list (bodies nose to tail, fin sets, tube fins
 * and protrusions in the design's depth-first order), so a stack names only how many of each are
 * its own. Part values that depend on the reference are ratios to og_aero_parts' reference (that of
 * the stack the parts were compiled for); a stack with another reference scales them. */

typedef enum og_aero_part_type {
    OG_AERO_PART_BODY = 0,   /* nose cone, transition, body tube */
    OG_AERO_PART_FINS,       /* trapezoidal, elliptical, free-form fin set */
    OG_AERO_PART_TUBE_FINS,
    OG_AERO_PART_PROTRUSION  /* launch lug, rail button (eqs. 3.95-3.96) */
} og_aero_part_type;

/* Internal: a body component. Areas are ratios to the parts' reference area: drag terms multiply the
 * per-call Mach functions, normal-force terms are the geometric constants of chapter 3. */
typedef struct og_aero_body {
    uint16_t component;     /* index in og_rocket.components */
    uint16_t warnings;      /* geometry warnings of the body and of its joint with the body before it */
    uint8_t finish;         /* og_finish, for the roughness-limited skin friction */
    int8_t table;           /* index into og_aero_parts.tables (nose cone, shoulder), -1 if none */
    uint8_t shape;          /* 1 shoulder, 2 boattail (for the speed warning), else 0 */
    uint8_t cd_overridden;  /* the design overrides this component's drag (og_override.cd) */
    og_real friction_area;  /* x Cf: wetted area with the body correction of eq. 3.85 */
    og_real table_area;     /* x table value: frontal area of a nose cone or shoulder */
    og_real stag_area;      /* x stagnation CD (B.2): forward-facing step onto this body, short shoulder */
    og_real base_area;      /* x base CD (3.94) counted as pressure drag: a boattail */
    og_real base_drag_area; /* x base CD counted as base drag: a transition too short to have a shape */
    og_real step_area;      /* the same for the aft-facing step down to the next body (counted when
                               that body flies too; at a stack's aft end its whole base counts instead) */
    og_real cd_override;    /* drag coefficient replacing all of the above when cd_overridden */
    og_real cna0;           /* 2 (A_aft - A_fore) / A_ref, eq. 3.19 without sin(a)/a */
    og_real cp0;            /* m, CP of eq. 3.28 from the nose tip */
    og_real lift;           /* K A_plan / A_ref, eq. 3.26 */
    og_real lift_x;         /* m, planform centroid from the nose tip, eq. 3.27 */
} og_aero_body;

/* Internal: a fin set or a tube-fin set (the ring wing of aero.c: fin_area is one tube's CNa, no
 * sub_* or roll_s3/s4 terms, interference OG_DRAG_OPENROCKET's factor on fin_area; the bore_* terms
 * are the tubes' only). */
typedef struct og_aero_fin {
    uint16_t component;
    uint16_t warnings;
    uint8_t type;           /* OG_AERO_PART_FINS or OG_AERO_PART_TUBE_FINS */
    uint8_t finish;
    uint8_t count;          /* fins (tubes) in the set, 1..32 */
    uint8_t cd_overridden;
    og_real rotation;       /* rad, first fin about the body axis */
    og_real cant;           /* rad, as designed (a flight sets its own: og_sim_set_cant) */
    og_real fin_area;       /* A_fin / A_ref, one fin (real area); tube fins: CNa of one tube */
    og_real sub_k;          /* 2 pi s^2 / A_ref (eq. 3.40 numerator) */
    og_real sub_q2;         /* (s^2 / (A_fin cos Gamma_c))^2 (eq. 3.40) */
    og_real sub_v, sub_d;   /* eq. 3.40 and its Mach derivative at Mach 0.9 */
    og_real interference;   /* eq. 3.54 factor for the parallel fins times K_T(B) of eq. 3.56; tube
                               fins: OG_DRAG_OPENROCKET's CNa over fin_area's (its ring on the bore) */
    og_real aspect_ratio;   /* 2 s^2 / A_fin */
    og_real cp_f2, cp_f2d, cp_a4, cp_a5; /* CP polynomial (3.36) in (M - 2) */
    og_real mac_x;          /* m, MAC leading edge from the nose tip */
    og_real mac_length;     /* m */
    og_real roll_arm;       /* N (y_MAC + r_t) / d, eq. 3.66 */
    og_real roll_s2, roll_s3, roll_s4; /* N sum(c xi^n dxi) / (A_ref d), n = 2, 3, 4 (3.69-3.72) */
    og_real tip_radius;     /* m, r_t + s: where the fin tip turns */
    og_real damp;           /* 0.6 min(N, 4) A_fin / (A_ref d), eq. 3.60 */
    og_real mid_x;          /* m, MAC midchord from the nose tip (the fin's pitch-damping arm) */
    og_real friction_area;  /* x Cf: both sides with the fin-thickness correction (3.85) */
    og_real stag_area;      /* x stagnation CD: square leading edges, tube walls */
    og_real round_area;     /* x rounded leading-edge CD (3.89) */
    og_real base_area;      /* x base CD counted as pressure drag: trailing edges */
    og_real cd_override;
    og_real or_lead;        /* OG_DRAG_OPENROCKET: its leading-edge factor over stag_area's and
                               round_area's: the mean over 47 spanwise strips of the edge's cosine,
                               squared, over the cosine of the mean angle squared (1 for straight edges) */
    og_real bore_area;      /* tube fins: N pi r_i^2 / A_ref, the bores' pressure drop (Darcy) */
    og_real bore_ld;        /* tube fins: length / bore diameter */
    og_real bore_log_re;    /* tube fins: ln(D / L): the bore's Reynolds number from the rocket's */
    og_real bore_rough;     /* tube fins: R_s / (3.7 D) of the Swamee-Jain friction factor */
} og_aero_fin;

/* Internal: a launch lug or rail button: parasitic drag only (eqs. 3.95-3.96). */
typedef struct og_aero_protrusion {
    uint16_t component;
    uint8_t cd_overridden;
    uint8_t button;         /* a rail button (OG_DRAG_OPENROCKET's cylinder), else a launch lug (a tube) */
    uint8_t count;          /* instances */
    og_real parasitic_area; /* x stagnation CD */
    og_real cd_override;
    /* OG_DRAG_OPENROCKET only. Lug: the walls' N annulus / A_ref; button: N frontal area / A_ref */
    og_real or_area;
    /* lug: the bores' N pi r_i^2 / A_ref, length / bore diameter, ln(bore diameter / rocket length),
     * R_s / (3.7 D), as og_aero_fin's bore_*; button: first instance's x from the nose tip (m), the
     * instances' separation (m), the height (m), unused */
    og_real or_p[4];
} og_aero_protrusion;

/* Internal: what a nose cone's or shoulder's pressure-drag curve is computed from (og_aero_body.table).
 * Kept in double in the float build too, so that a breakdown recomputes the very values the stacks'
 * summed tables were made of. */
typedef struct og_aero_table {
    og_real fineness;       /* length / (2 |r_aft - r_fore|) */
    og_real sin_phi;        /* joint angle at the aft end */
    og_real parameter;      /* the shape parameter */
    og_real or_sin_phi;     /* OG_DRAG_OPENROCKET's joint angle: the chord from 99 % of the length to
                               the aft end (0 for a tangent ogive) */
    uint8_t shape;          /* og_shape */
} og_aero_table;

/* The parts of a compiled model. Owned by the caller; it does not point into the design, which may
 * change or go away afterwards (compile again to see the changes). */
typedef struct og_aero_parts {
    og_real reference_area;   /* m^2, the reference the part values are ratios to */
    og_real reference_length; /* m */
    og_real length;           /* m, of the body they were compiled for (the bores' Reynolds number) */
    og_real body_correction;  /* 1 + 1 / (2 f_B) of eq. 3.85 in the bodies' friction areas */
    int body_count, fin_count, protrusion_count, table_count;
    og_aero_body bodies[OG_MAX_AERO_BODIES];             /* nose to tail */
    og_aero_fin fins[OG_MAX_AERO_FINS];                  /* fin and tube-fin sets, depth-first */
    og_aero_protrusion protrusions[OG_MAX_AERO_PROTRUSIONS]; /* depth-first */
    og_aero_table tables[OG_MAX_AERO_TABLES];
} og_aero_parts;

/* One set of stages flying together: the first body_count bodies, fin_count fins and
 * protrusion_count protrusions of its og_aero_parts, with its own reference and aft end. */
typedef struct og_aero_stack {
    og_real reference_area;   /* m^2, pi d^2 / 4 */
    og_real reference_length; /* m, d: maximum body diameter, the nose cone's base or custom (.ork) */
    og_real length;           /* m, nose tip to the aft end of the compiled body */
    og_real body_radius;      /* m, average body radius (planform area / 2 length), for eq. 3.59 */
    og_real base_radius;      /* m, radius of the aft end */
    uint32_t warnings;        /* geometry warnings (og_aero_warning bits) */
    uint16_t body_count, fin_count, protrusion_count, table_count;
    uint16_t pod_first, pod_count; /* the body components of its pod sets and parallel stages: pod_count
                                      of og_aero_parts.bodies from pod_first (after every chain body) */
    /* internal */
    uint8_t finish_count;
    uint8_t finishes[OG_FINISH_COUNT];        /* the finishes with friction area */
    uint8_t has_bores, has_shoulder, has_boattail;
    uint8_t scaled;                           /* the scale factors below are not all 1 */
    og_real x0;                               /* m, fore end of the compiled body */
    og_real scale_area;                       /* the parts' reference area / this one */
    og_real scale_moment;                     /* the same for area times length */
    og_real scale_friction;                   /* bodies' friction: scale_area times the ratio of the
                                                 body corrections of eq. 3.85 (this length / the parts') */
    og_real bore_log_shift;                   /* ln(parts' length / this length), for the bores */
    og_real rough[OG_FINISH_COUNT];           /* eq. 3.80 per finish, before compressibility */
    /* sums over the parts for og_aero_compute without a breakdown, on this reference area (drag of
     * overridden parts left out) */
    og_real sum_cna0, sum_cna0_x;             /* bodies: sum cna0, sum cna0 cp0 */
    og_real sum_lift, sum_lift_x;             /* bodies: sum lift, sum lift lift_x */
    og_real sum_friction[OG_FINISH_COUNT];    /* friction areas by finish */
    og_real sum_stag, sum_round, sum_base, sum_base_drag, sum_parasitic, sum_override;
    og_real aft_base;                         /* base-drag area of the aft end (thrust comes off it) */
    og_real aft_area;                         /* pi r^2 / A_ref of the aft end (the breakdown's share) */
    og_real or_body_friction;                 /* OG_DRAG_OPENROCKET: its body-friction correction over
                                                 eq. 3.85's, (1 + r / 2 (L + 0.1 mm)) / (1 + r / L), L
                                                 over every body component (pods' and boosters') */
    og_real or_re_scale;                      /* OG_DRAG_OPENROCKET: the length of all the aerodynamic
                                                 parts' bounds (its friction's Reynolds length) over
                                                 `length`, >= 1 (0 without OG_WITH_OPENROCKET_DRAG);
                                                 its rough[] are these over or_re_scale^0.2 */
    og_real drag_table[OG_AERO_MACH_POINTS];  /* sum of table_area x pressure CD of the nose cones and
                                                 shoulders, per Mach */
} og_aero_stack;

/* Everything og_aero_compute needs for one set of stages, built once. */
typedef struct og_aero_model {
    og_aero_stack stack;
    og_aero_parts parts;
} og_aero_model;

/* Compiles the whole design: every stage. The layout must come from og_layout_compute on the same
 * design. Fills err and returns OG_ERR_FULL when the design needs more than OG_MAX_AERO_BODIES body
 * components, OG_MAX_AERO_FINS fin and tube-fin sets, OG_MAX_AERO_PROTRUSIONS lugs and buttons or
 * OG_MAX_AERO_TABLES nose cones and shoulders, OG_ERR_RANGE when it has no body or a zero reference
 * length. */
OG_EXPORT OG_CHECK_RESULT og_status og_aero_compile(og_aero_model *model, const og_rocket *rocket,
                                                    const og_layout *layout, og_error *err);

/* ---- one evaluation ---- */

typedef struct og_aero_conditions {
    og_real mach;                /* free-stream Mach number */
    og_real velocity;            /* m/s, airspeed (Reynolds number, rate terms) */
    og_real kinematic_viscosity; /* m^2/s */
    og_real reynolds;            /* 0: v L / nu from the above; else used as given (eq. 3.12). L the body's
                                    length, under OG_DRAG_OPENROCKET all the aerodynamic parts' (as
                                    OpenRocket's: fins past the aft end, pods and boosters, og_aero_stack's
                                    or_re_scale) */
    og_real aoa;                 /* rad, angle of attack, 0..pi */
    og_real theta;               /* rad, lateral direction of the airflow (matters for 1- and 2-fin sets) */
    og_real roll_rate;           /* rad/s, positive in the sense of a positive Cl */
    og_real pitch_rate;          /* rad/s, positive in the sense of a positive Cm */
    og_real yaw_rate;            /* rad/s, positive in the sense of a positive Cyaw */
    og_real cg;                  /* m from the nose tip: the pivot of the pitch and yaw damping (not
                                  * OG_DRAG_OPENROCKET's: the nose tip, docs/acceptance.md) */
    og_real thrust_area;         /* m^2, nozzle area of the motors thrusting at the base (eq. 3.94);
                                    0 when coasting */
    int drag_model;              /* og_drag_model; 0: OG_DRAG_SPEC (before fin_cant: in the float build it
                                    takes the padding there, and the struct keeps its size) */
    const og_real *fin_cant;     /* rad, the cant of each of the parts' fins (indexed like
                                    og_aero_parts.fins), for a flight that sets its own; NULL: theirs */
} og_aero_conditions;

/* Zeroes *c and sets Mach, velocity (mach * speed_of_sound) and kinematic viscosity. */
OG_EXPORT void og_aero_conditions_init(og_aero_conditions *c, og_real mach, og_real speed_of_sound,
                                       og_real kinematic_viscosity);

/* A drag curve: the rocket's zero-lift drag coefficient against Mach, as a team measured or computed
 * it (RASAero, RocketPy, OpenRocket exports), power off (coasting) and power on (a motor burning);
 * linear between points, held beyond the ends. With og_sim_config.drag_curve it replaces the
 * predicted C_D0 (og_aero_forces.cd; the axial coefficient keeps the prediction's angle-of-attack
 * factor). Mach values increase; a curve of count 0 is absent (power on: the power-off curve flies
 * under thrust too). docs/atmosphere-profile.md. */
typedef struct og_drag_curve {
    int count_off, count_on;
    og_real mach_off[OG_MAX_DRAG_POINTS], cd_off[OG_MAX_DRAG_POINTS];
    og_real mach_on[OG_MAX_DRAG_POINTS], cd_on[OG_MAX_DRAG_POINTS];
} og_drag_curve;

/* The curve's C_D at `mach`, power on when `power_on` and the curve has one; NaN when it has no
 * points. */
OG_EXPORT og_real og_drag_curve_at(const og_drag_curve *curve, og_real mach, int power_on);

typedef struct og_aero_forces {
    og_real cn;             /* normal force coefficient */
    og_real cm;             /* pitching moment about the nose tip, pitch damping included */
    og_real cn_alpha;       /* 1/rad, eq. 3.8 */
    og_real cp;             /* m, centre of pressure from the nose tip (eq. 3.29); 0 if cn_alpha is 0 */
    og_real cside;          /* side force coefficient (1- and 2-fin sets only) */
    og_real cyaw;           /* yaw moment about the nose tip, yaw damping included */
    og_real cd;             /* C_D0 = friction + pressure + base + parasitic (eq. 3.97) */
    og_real cd_friction;    /* eq. 3.85 */
    og_real cd_pressure;    /* nose, shoulder, boattail, fin and step pressure drag (3.86-3.93) */
    og_real cd_base;        /* eq. 3.94 */
    og_real cd_parasitic;   /* launch lugs and rail buttons (3.95-3.96) */
    og_real ca;             /* axial drag coefficient at the angle of attack (3.4.7) */
    og_real cl;             /* roll moment: forcing - damping */
    og_real cl_forcing;     /* eq. 3.66 */
    og_real cl_damping;     /* eqs. 3.69, 3.72, with the sign of the roll rate */
    og_real pitch_damping;  /* eqs. 3.59-3.60, with the sign of the pitch rate (subtracted in cm) */
    og_real yaw_damping;    /* the same about the yaw axis (subtracted in cyaw) */
    og_real reynolds;       /* the Reynolds number used (the friction's, og_aero_conditions') */
    uint32_t warnings;      /* og_aero_warning bits: the model's and this condition's */
} og_aero_forces;

/* One component's share, for a component-analysis view. Drag parts use the rocket's reference area,
 * so the rows add up to the totals. */
typedef struct og_aero_component {
    uint8_t used;           /* the component has an aerodynamic effect in this model */
    og_real cn_alpha;       /* 1/rad */
    og_real cp;             /* m from the nose tip (0 when cn_alpha is 0) */
    og_real cn, cm;         /* cm about the nose tip, without damping */
    og_real cside, cyaw;
    og_real cd_friction, cd_pressure, cd_base, cd_parasitic;
    og_real cl_forcing, cl_damping;
} og_aero_component;

typedef struct og_aero_breakdown {
    og_aero_component at[OG_MAX_COMPONENTS]; /* indexed like og_rocket.components */
} og_aero_breakdown;

/* Evaluates the model at *c and fills *f; with `breakdown` not NULL also each component's share
 * (slower: the whole array is cleared, and the nose cones' and shoulders' pressure drag is computed
 * from their drag models rather than read from the summed table). With c->drag_model OG_DRAG_OPENROCKET the
 * parts are evaluated one by one with OpenRocket's choices (og_drag_model), also without a breakdown: slower,
 * the normal force, CP and moments the same. Mach below 0 counts as 0, alpha is clamped to 0..pi, and
 * velocities below 1 m/s count as 1 m/s in the rate terms. Allocates nothing. */
OG_EXPORT void og_aero_compute(const og_aero_model *model, const og_aero_conditions *c, og_aero_forces *f,
                               og_aero_breakdown *breakdown);

/* The same for a stack and the parts it was compiled with (og_model.aero: og_model_compile builds them). */
OG_EXPORT void og_aero_compute_stack(const og_aero_stack *stack, const og_aero_parts *parts,
                                     const og_aero_conditions *c, og_aero_forces *f, og_aero_breakdown *breakdown);

#ifdef __cplusplus
}
#endif

#endif
