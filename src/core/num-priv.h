/* The core's working precision: og_num is og_real's type, and the math functions follow it, so that a
 * float build (OG_REAL_FLOAT) computes in single precision throughout: on a Cortex-M4F the FPU does
 * float only, and double arithmetic would be emulated in software (slow, and about 30 KB of flash).
 * The float build also compiles the core with -fsingle-precision-constant (gcc), so that a literal such
 * as 0.5 does not promote a float expression to double. Text formatting (status.c) and the motor
 * digest's decimal rendering (motor.c) keep double on purpose. */
#ifndef OGIVE_NUM_PRIV_H
#define OGIVE_NUM_PRIV_H

#include <math.h>
#include "ogive/config.h"

typedef og_real og_num;

#if OG_REAL_IS_FLOAT
#define og_sqrt sqrtf
#define og_sin sinf
#define og_cos cosf
#define og_tan tanf
#define og_atan atanf
#define og_atan2 atan2f
#define og_asin asinf
#define og_acos acosf
#define og_exp expf
#define og_log logf
#define og_log10 log10f
#define og_pow powf
#define og_fabs fabsf
#define og_floor floorf
#define og_ceil ceilf
#define og_fmod fmodf
#define og_round roundf
#define og_atanh atanhf
#define OG_NUM_TINY 1e-30f /* a positive length standing in for zero where a division needs one */
#define OG_NUM_HUGE 1e30f /* far beyond any flight, and well inside float's range */
#else
#define og_sqrt sqrt
#define og_sin sin
#define og_cos cos
#define og_tan tan
#define og_atan atan
#define og_atan2 atan2
#define og_asin asin
#define og_acos acos
#define og_exp exp
#define og_log log
#define og_log10 log10
#define og_pow pow
#define og_fabs fabs
#define og_floor floor
#define og_ceil ceil
#define og_fmod fmod
#define og_round round
#define og_atanh atanh
#define OG_NUM_TINY 1e-300
#define OG_NUM_HUGE 1e30
#endif

/* A double constant in code that must stay double, also under -fsingle-precision-constant. */
#define OG_D(x) ((double)x##L)

#endif
