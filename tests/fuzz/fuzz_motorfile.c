/* libFuzzer target: any bytes through the motor file parsers (.eng and .rse by content, and each
 * parser directly). Build with -Dfuzz=enabled under clang; run build/tests/fuzz-motorfile [CORPUS]. */
#include <stddef.h>
#include <stdint.h>
#include "ogive/motorfile.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static og_status drop(void *user, const og_motor *motor, int line, og_error *err)
{
    (void)user;
    (void)line;
    (void)err;
    /* touch the figures so that a bad curve shows up under the sanitizers */
    return og_motor_thrust(motor, og_motor_burn_time(motor) / 2) >= 0 ? OG_OK : OG_ERR_STATE;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    og_error err;
    const char *text = (const char *)data;
    (void)og_motor_parse(text, size, "fuzz", drop, NULL, &err);
    (void)og_eng_parse(text, size, "fuzz.eng", drop, NULL, &err);
    (void)og_rse_parse(text, size, "fuzz.rse", drop, NULL, &err);
    return 0;
}
