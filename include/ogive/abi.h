/* ogive: the ABI stamp, so that a program built with other limits than its library is refused, not
 * run on structs of the wrong size.
 *
 * The limits of ogive/config.h and the real type decide the size and the layout of every struct a
 * program and the library hand each other (og_rocket, og_model, og_sim ...): a library built with
 * -DOG_MAX_COMPONENTS=96 and a program compiled with the host's 272 disagree on where
 * og_rocket.configs begins. OG_ABI_STAMP condenses what the translation unit that expands it sees:
 * the limits, the real type and the sizes of the structs og_model_compile, og_model_compile_with_layout
 * and og_sim_init take. Those three are inline wrappers (ogive/sim.h) that pass the caller's stamp to
 * the library (og_model_compile_stamped ...), which compares it with its own before it touches any
 * struct and refuses a caller built otherwise: OG_ERR_ABI, with a message naming what differs (the
 * real type, each limit with both values; that the structs do when nothing else does). A
 * program built with the library's own headers and options (the same OG_CONFIG or Meson -Dconfig,
 * the same -Dreal) always agrees.
 *
 * The stamp is 64 bits: a 32-bit FNV-1a hash of the figures above, then OG_MAX_NAME and
 * OG_MAX_MESSAGE as they are (16 bits each), so that the library can write its refusal in the
 * caller's og_error whatever layout that has. It is computed by the compiler where it is expanded
 * (a constant expression, nothing at run time) and costs the library a comparison per call and its
 * message. Other functions do not check: the first model compile of a design does. */
#ifndef OGIVE_ABI_H
#define OGIVE_ABI_H

#include <stdint.h>
#include "ogive/config.h"

/* One FNV-1a step: the hash h (32 bits) with the value v folded in. */
#define OG_ABI_MIX_(h, v) ((uint32_t)(((uint32_t)(h) ^ (uint32_t)(v)) * 16777619u))

#define OG_ABI_H0_ 2166136261u
#define OG_ABI_H1_ OG_ABI_MIX_(OG_ABI_H0_, OG_REAL_IS_FLOAT)
#define OG_ABI_H2_ OG_ABI_MIX_(OG_ABI_H1_, sizeof(og_real))
#define OG_ABI_H3_ OG_ABI_MIX_(OG_ABI_H2_, OG_MAX_COMPONENTS)
#define OG_ABI_H4_ OG_ABI_MIX_(OG_ABI_H3_, OG_MAX_FIN_POINTS)
#define OG_ABI_H5_ OG_ABI_MIX_(OG_ABI_H4_, OG_MAX_FIN_POINTS_TOTAL)
#define OG_ABI_H6_ OG_ABI_MIX_(OG_ABI_H5_, OG_MAX_TEXT)
#define OG_ABI_H7_ OG_ABI_MIX_(OG_ABI_H6_, OG_MAX_STAGES)
#define OG_ABI_H8_ OG_ABI_MIX_(OG_ABI_H7_, OG_MAX_NAME)
#define OG_ABI_H9_ OG_ABI_MIX_(OG_ABI_H8_, OG_MAX_CONFIGS)
#define OG_ABI_H10_ OG_ABI_MIX_(OG_ABI_H9_, OG_MAX_MOUNTS)
#define OG_ABI_H11_ OG_ABI_MIX_(OG_ABI_H10_, OG_MAX_CURVE_POINTS)
#define OG_ABI_H12_ OG_ABI_MIX_(OG_ABI_H11_, OG_MAX_WIND_LEVELS)
#define OG_ABI_H13_ OG_ABI_MIX_(OG_ABI_H12_, OG_MAX_CONFIG_EVENTS)
#define OG_ABI_H14_ OG_ABI_MIX_(OG_ABI_H13_, OG_MAX_MOTOR_DELAYS)
#define OG_ABI_H15_ OG_ABI_MIX_(OG_ABI_H14_, OG_MAX_RECOVERY)
#define OG_ABI_H16_ OG_ABI_MIX_(OG_ABI_H15_, OG_MAX_SIM_EVENTS)
#define OG_ABI_H17_ OG_ABI_MIX_(OG_ABI_H16_, OG_MAX_PENDING)
#define OG_ABI_H18_ OG_ABI_MIX_(OG_ABI_H17_, OG_MAX_MESSAGE)
#define OG_ABI_H19_ OG_ABI_MIX_(OG_ABI_H18_, OG_MAX_AERO_BODIES)
#define OG_ABI_H20_ OG_ABI_MIX_(OG_ABI_H19_, OG_MAX_AERO_FINS)
#define OG_ABI_H21_ OG_ABI_MIX_(OG_ABI_H20_, OG_MAX_AERO_PROTRUSIONS)
#define OG_ABI_H22_ OG_ABI_MIX_(OG_ABI_H21_, OG_MAX_AERO_TABLES)
/* the structs themselves: what the limits make of them with this compiler, and any field added */
#define OG_ABI_H23_ OG_ABI_MIX_(OG_ABI_H22_, sizeof(og_error))
#define OG_ABI_H24_ OG_ABI_MIX_(OG_ABI_H23_, sizeof(og_rocket))
#define OG_ABI_H25_ OG_ABI_MIX_(OG_ABI_H24_, sizeof(og_layout))
#define OG_ABI_H26_ OG_ABI_MIX_(OG_ABI_H25_, sizeof(og_motor))
#define OG_ABI_H27_ OG_ABI_MIX_(OG_ABI_H26_, sizeof(og_model))
#define OG_ABI_H28_ OG_ABI_MIX_(OG_ABI_H27_, sizeof(og_launch))
#define OG_ABI_H29_ OG_ABI_MIX_(OG_ABI_H28_, sizeof(og_sim_config))
#define OG_ABI_H30_ OG_ABI_MIX_(OG_ABI_H29_, sizeof(og_sim))

/* What the stamp is made of, for the message of a refusal: the real type, then each limit by name.
 * og_abi_caller_ (ogive/sim.h) passes them with the stamp, so that the library says which of them
 * differ ("og_real float (library: double)", "OG_MAX_COMPONENTS 50 (library: 272)"); the
 * names travel with the caller's figures, so the core's flash holds only its own values. */
#define OG_ABI_LIMITS_(X) X(COMPONENTS) X(FIN_POINTS) X(FIN_POINTS_TOTAL) X(TEXT) X(STAGES) X(NAME) \
    X(CONFIGS) X(MOUNTS) X(CURVE_POINTS) X(WIND_LEVELS) X(CONFIG_EVENTS) X(MOTOR_DELAYS) X(RECOVERY) \
    X(SIM_EVENTS) X(PENDING) X(MESSAGE) X(AERO_BODIES) X(AERO_FINS) X(AERO_PROTRUSIONS) X(AERO_TABLES)
#define OG_ABI_VALUE_(n) (uint32_t)(OG_MAX_##n),
#define OG_ABI_NAME_(n) #n,
/* the figures' values: OG_REAL_IS_FLOAT, then each limit of OG_ABI_LIMITS_ */
#define OG_ABI_VALUES { (uint32_t)OG_REAL_IS_FLOAT, OG_ABI_LIMITS_(OG_ABI_VALUE_) }

/* A caller's stamp and figures, as the inline wrappers of ogive/sim.h hand them to the library. */
typedef struct og_abi {
    uint64_t stamp;            /* OG_ABI_STAMP */
    uint32_t limits;           /* the names in limit_name; value has one more (the real type first) */
    const char *const *limit_name; /* "COMPONENTS" for OG_MAX_COMPONENTS ... */
    const uint32_t *value;     /* OG_ABI_VALUES */
} og_abi;

/* The stamp of this translation unit (uint64_t). Expand it where og_rocket, og_layout, og_motor,
 * og_model, og_launch and og_sim are complete (after ogive/sim.h). */
#define OG_ABI_STAMP ((uint64_t)OG_ABI_H30_ << 32 | (uint64_t)OG_MAX_NAME << 16 | (uint64_t)OG_MAX_MESSAGE)

#endif
