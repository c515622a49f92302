/* The built-in controllers: air start, roll control, stop. Each is written on the public listener API
 * of ogive/sim.h alone (the og_listener callbacks, og_sim_set_cant, og_sim_stop, a branch's state set
 * by hand before the first step and og_sim_refresh), with no heap, no stdio and nothing of the
 * simulator's internals: the way a flight computer's code is written against ogive. The roll
 * controller is the worked example of docs/roll-control.md. */
#include <math.h>
#include <string.h>
#include "ogive/control.h"

#define DEG (OG_PI / 180.0)

/* ==== air start ===================================================================================== */

og_status og_air_start_apply(const og_air_start *air, og_sim *sim)
{
    og_branch *b;
    double axis[3], w, x, y, z;
    if (!air || !sim || !isfinite((double)air->altitude) || !isfinite((double)air->velocity))
        return OG_ERR_INVALID;
    if (sim->summary.steps > 0)
        return OG_ERR_STATE; /* OpenRocket's startSimulation: before the first step only */
    b = &sim->branch[0];
    /* the rocket's axis (body x) in the world, from the launch orientation: the guide's direction */
    w = (double)b->quat[0];
    x = (double)b->quat[1];
    y = (double)b->quat[2];
    z = (double)b->quat[3];
    axis[0] = 1 - 2 * (y * y + z * z);
    axis[1] = 2 * (x * y + w * z);
    axis[2] = 2 * (x * z - w * y);
    if (air->add) {
        b->pos[2] = (og_real)((double)b->pos[2] + (double)air->altitude);
    } else {
        b->pos[0] = 0;
        b->pos[1] = 0;
        b->pos[2] = air->altitude;
    }
    if (!air->add || air->velocity != 0) {
        int k;
        for (k = 0; k < 3; k++)
            b->vel[k] = (og_real)((double)air->velocity * axis[k]);
    }
    /* the guide starts where the rocket now is: it still rides a rod length of it, as in OpenRocket,
     * whose launch origin is taken after the start hook */
    sim->guide_start = (og_real)((double)b->pos[0] * axis[0] + (double)b->pos[1] * axis[1] +
                                 (double)b->pos[2] * axis[2]);
    og_sim_refresh(sim);
    return OG_OK;
}

/* ==== roll control ================================================================================== */

void og_roll_control_defaults(og_roll_control_config *cfg)
{
    memset(cfg, 0, sizeof *cfg);
    cfg->fin_component = 0xFFFF;
    cfg->start_time = (og_real)0.5;
    cfg->set_point = 0;
    cfg->fin_rate = (og_real)(10 * DEG);
    cfg->max_fin_angle = (og_real)(15 * DEG);
    cfg->kp = (og_real)0.007;
    cfg->ki = (og_real)0.2;
    cfg->clamp_first = 0;
}

void og_roll_control_init(og_roll_control *rc, const og_roll_control_config *cfg, og_sim *sim)
{
    memset(rc, 0, sizeof *rc);
    rc->cfg = *cfg;
    rc->sim = sim;
}

static double clamp(double v, double limit)
{
    return v > limit ? limit : v < -limit ? -limit : v;
}

/* moves `from` toward `to` by at most `step` */
static double rate_limit(double from, double to, double step)
{
    if (from < to)
        return from + step < to ? from + step : to;
    return from - step > to ? from - step : to;
}

int og_roll_control_step(void *user, const og_sim *view)
{
    og_roll_control *rc = user;
    const og_roll_control_config *c = &rc->cfg;
    double t = (double)view->time, dt, error, command, fin;
    if (t < (double)c->start_time) {
        rc->prev_time = view->time; /* before the start the fins keep their design cant */
        return 0;
    }
    dt = t - (double)rc->prev_time;
    rc->prev_time = view->time;
    /* the roll rate about the rocket's axis at the step's end, as the gyro reads it (0 under a
     * parachute, where ogive no longer follows the rotation) */
    error = (double)c->set_point - (double)view->branch[0].omega[0];
    rc->integral = (og_real)((double)rc->integral + error * dt); /* rectangles, with the new error */
    command = (double)c->kp * error + (double)c->ki * (double)rc->integral;
    fin = (double)rc->fin_position;
    if (c->clamp_first) {
        /* RollControlListener (12.x): the command clamped, then the turn rate-limited */
        fin = rate_limit(fin, clamp(command, (double)c->max_fin_angle), (double)c->fin_rate * dt);
    } else {
        /* RollControl (24.x): the turn rate-limited, then the position clamped */
        fin = clamp(rate_limit(fin, command, (double)c->fin_rate * dt), (double)c->max_fin_angle);
    }
    rc->fin_position = (og_real)fin;
    rc->acting = 1;
    /* the fin set itself stops at 15 degrees, whatever the controller asks */
    rc->status = og_sim_set_cant(rc->sim, c->fin_component, (og_real)clamp(fin, 15 * DEG));
    return 0;
}

/* ==== stop ========================================================================================== */

int og_stop_at_step(void *user, const og_sim *view)
{
    og_stop_at *st = user;
    st->steps++;
    if ((double)view->time >= (double)st->stop_time || st->steps >= st->stop_step)
        og_sim_stop(st->sim);
    return 0;
}
