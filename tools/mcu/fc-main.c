/* The reference flight computer (tools/flight-computer) as a Cortex-M4F image on an STM32F4: its
 * serial front end (fc-link.c) on USART2 (board.c), speaking the hardware-in-the-loop protocol
 * (docs/hil-protocol.md). Under QEMU (netduinoplus2, -serial null -serial pty) or on a board's UART,
 * `ogive hil --device` flies it. The drogue is recovery device 1 and the main device 0 (the order of
 * `ogive hil --add-drogue` on a design with one parachute), the main at 150 m. No heap, no stdio. */
#include <stdint.h>
#include "board.h"
#include "../flight-computer/fc-link.h"

static fc_link link_state;

static void on_write(void *user, const uint8_t *bytes, size_t n)
{
    (void)user;
    board_write((const char *)bytes, (unsigned)n);
}

int main(void)
{
    fc_link_config cfg;
    cfg.main_altitude_m = 150.0f;
    cfg.drogue_device = 1;
    cfg.main_device = 0;
    cfg.calibration_time_s = 0.0f;
    board_init();
    fc_link_init(&link_state, &cfg, on_write, 0);
    for (;;) {
        int c = board_getc();
        if (c >= 0) {
            uint8_t b = (uint8_t)c;
            fc_link_feed(&link_state, &b, 1);
        }
    }
}
