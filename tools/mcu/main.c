/* A bare-metal test image: the core on a Cortex-M4F with no OS. It builds the bundled design, gives
 * it a motor written in C, compiles the model and flies it; the apogee lands in a global that a
 * debugger (or a test harness) reads. No heap, no stdio: the link map is checked for both. */
#include <stdint.h>
#include <string.h>
#include "ogive/ogive.h"

static og_rocket rocket;
static og_model model;
/* The layout is needed only while the model compiles, the flight state only after: they share their
 * memory (og_model_compile would put the layout on the stack) */
static union {
    og_layout layout;
    og_sim sim;
} work;
static og_motor motor;
volatile float og_mcu_apogee;       /* m, read by the harness */
volatile int og_mcu_status = 1;     /* 0 when the flight finished */

int main(void);
void reset_handler(void);
extern uint32_t _data_load, _data_start, _data_end, _bss_start, _bss_end, _stack_top;

__attribute__((section(".isr_vector"), used)) static const void *const vectors[2] = { &_stack_top, (const void *)reset_handler };

void reset_handler(void)
{
    uint32_t *src = &_data_load, *dst = &_data_start;
    while (dst < &_data_end)
        *dst++ = *src++;
    for (dst = &_bss_start; dst < &_bss_end;)
        *dst++ = 0;
    /* the FPU: CP10 and CP11 full access */
    *(volatile uint32_t *)0xE000ED88u |= 0xFu << 20;
    (void)main();
    for (;;)
        ;
}

int main(void)
{
    og_error err;
    og_motor_slot slot;
    og_launch launch;
    const og_motor *motors[1] = { &motor };
    int config;
    static const float curve[][2] = { { 0.0f, 0.0f }, { 0.2f, 14.0f }, { 0.4f, 5.0f }, { 1.8f, 4.0f }, { 1.9f, 0.0f } };
    unsigned i;

    og_motor_init(&motor);
    if (og_motor_set_names(&motor, "Estes", "C6", &err) || og_motor_set_masses(&motor, 0.0125f, 0.024f, &err))
        return 1;
    motor.diameter = (og_real)0.018;
    motor.length = (og_real)0.07;
    for (i = 0; i < sizeof curve / sizeof curve[0]; i++)
        if (og_motor_add_point(&motor, (og_real)curve[i][0], (og_real)curve[i][1], &err))
            return 1;
    if (og_motor_finish(&motor, &err) || og_example_simple(&rocket) ||
        og_rocket_add_config(&rocket, "c6-5", &config, &err))
        return 1;
    memset(&slot, 0, sizeof slot);
    slot.delay = 5;
    slot.ignition_event = OG_EVENT_AUTOMATIC;
    if (og_rocket_set_motor(&rocket, config, og_rocket_find(&rocket, "Motor mount"), &slot) ||
        og_rocket_set_motor_names(&rocket, config, og_rocket_find(&rocket, "Motor mount"), "Estes", "C6", NULL, &err) ||
        og_layout_compute(&rocket, &work.layout, &err) ||
        og_model_compile_with_layout(&model, &rocket, &work.layout, config, motors, &err))
        return 1;
    og_launch_defaults(&launch);
    if (og_sim_init(&work.sim, &model, &launch, NULL, &err) || og_sim_run(&work.sim))
        return 1;
    og_mcu_apogee = (float)work.sim.summary.apogee;
    og_mcu_status = 0;
    return 0;
}
