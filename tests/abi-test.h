/* What tests/abi_caller.c, compiled with other limits than the library, saw of the library's
 * refusal: in a layout of no ogive type, so that test_abi.c (the library's limits) reads it. */
#ifndef OGIVE_ABI_TEST_H
#define OGIVE_ABI_TEST_H

#include <stdint.h>

typedef struct abi_seen {
    uint64_t stamp;          /* the caller's OG_ABI_STAMP */
    int compile_status;      /* og_model_compile's */
    int layout_status;       /* og_model_compile_with_layout's */
    int init_status;         /* og_sim_init's */
    int line, column, component;
    char where[64];          /* the caller's og_error after og_sim_init, copied */
    char message[400];
    int message_terminated;  /* a NUL within the caller's OG_MAX_MESSAGE bytes */
    int guard_intact;        /* the bytes after the caller's og_error are as they were set */
    int untouched;           /* the caller's og_model and og_sim are as they were set */
    unsigned long error_size; /* sizeof(og_error) in the caller */
} abi_seen;

/* One caller per variant (abi_caller.c): 1 with 50 components, 2 with OG_MAX_NAME 16 and
 * OG_MAX_MESSAGE 96 (a smaller og_error, its message elsewhere), 3 with the other real type. */
void abi_caller_1(abi_seen *seen);
void abi_caller_2(abi_seen *seen);
void abi_caller_3(abi_seen *seen);

#endif
