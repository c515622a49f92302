/* The reference flight computer (tools/flight-computer) as a Cortex-M4F image on an STM32F4: its
 * serial front end (fc-link.c) on USART2 (board.c), speaking the hardware-in-the-loop protocol
 * (docs/hil-protocol.md). Under QEMU (netduinoplus2, -serial null -serial pty) or on a board's UART,
 * `ogive hil --device` flies it. The channels fire the devices the simulator's HELLO names for the
 * drogue and the main, the main at HELLO's altitude. No heap, no stdio. Built with -DFC_FAKE=K, it is
 * the hostile board K of fc-fake.h instead (tools/hil-qemu.sh tests a few of them). */
#include <stdint.h>
#include "board.h"
#include "../flight-computer/fc-fake.h"

#ifndef FC_FAKE
#define FC_FAKE FC_FAKE_NONE
#endif

static fc_fake link_state;

static void on_write(void *user, const uint8_t *bytes, size_t n)
{
    (void)user;
    board_write((const char *)bytes, (unsigned)n);
}

int main(void)
{
    fc_link_config cfg;
    cfg.main_altitude_m = 0.0f; /* HELLO's */
    cfg.drogue_device = FC_LINK_BY_ROLE;
    cfg.main_device = FC_LINK_BY_ROLE;
    cfg.calibration_time_s = 0.0f;
    board_init();
    fc_fake_init(&link_state, FC_FAKE, &cfg, on_write, 0);
    for (;;) {
        int c;
        if (link_state.gone || !link_state.reading)
            continue; /* gone quiet: neither reads nor answers */
        if (link_state.flooding) {
            uint8_t frame[HIL_MAX_FRAME];
            size_t len = fc_fake_flood_frame(frame);
            board_write((const char *)frame, (unsigned)len);
            continue;
        }
        c = board_getc();
        if (c >= 0) {
            uint8_t b = (uint8_t)c;
            fc_fake_feed(&link_state, &b, 1);
        }
    }
}
