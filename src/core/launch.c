/* Launch conditions: defaults and range checks. */
#include "num-priv.h"
#include <math.h>
#include <string.h>
#include "ogive/launch.h"

#define DEG (OG_PI / 180.0)

void og_launch_defaults(og_launch *l)
{
    memset(l, 0, sizeof *l);
    l->rod_length = (og_real)1.0;
    l->into_wind = 1;
    l->wind_model = OG_WIND_AVERAGE;
    l->wind_speed = (og_real)2.0;
    l->wind_direction = (og_real)(90.0 * DEG);
    l->wind_turbulence = (og_real)0.1;
    l->latitude = (og_real)(28.61 * DEG);
    l->isa = 1;
    l->base_temperature = (og_real)288.15;
    l->base_pressure = (og_real)101325.0;
    l->time_step = (og_real)0.05;
    l->max_angle_step = (og_real)(3.0 * DEG);
    l->max_time = (og_real)1200.0;
}

static og_status bad(og_error *err, const char *field, const char *what, og_num value)
{
    if (err) {
        size_t n = 0;
        og_error_set(err, OG_ERR_RANGE, "launch conditions: %s %s (is %g)", field, what, (double)value);
        while (field[n] && n + 1 < sizeof err->where) {
            err->where[n] = field[n];
            n++;
        }
        err->where[n] = '\0';
    }
    return OG_ERR_RANGE;
}

#define WIND_BOUND 1000 /* m/s: nine times the strongest gust measured (113 m/s) */

og_status og_launch_validate(const og_launch *l, og_error *err)
{
    int i;
    og_error_clear(err);
    if (!l)
        return og_error_set(err, OG_ERR_INVALID, "no launch conditions given");
    /* the physical bounds (docs/bounds.md): what no launch site has */
    if (!(l->rod_length >= 0 && l->rod_length <= 1000))
        return bad(err, "launchrodlength", "must be 0 to 1000 m", l->rod_length);
    if (!(l->rod_angle >= 0) || !(l->rod_angle <= (og_real)(90.0 * DEG)))
        return bad(err, "launchrodangle", "must be 0 to 90 deg (rad)", l->rod_angle);
    if (!isfinite(l->rod_direction))
        return bad(err, "launchroddirection", "must be finite", l->rod_direction);
    if (!(l->wind_speed >= 0 && l->wind_speed <= WIND_BOUND))
        return bad(err, "windaverage", "must be 0 to 1000 m/s", l->wind_speed);
    if (!(l->wind_turbulence >= 0 && l->wind_turbulence <= 10))
        return bad(err, "windturbulence", "must be 0 to 10", l->wind_turbulence);
    if (!isfinite(l->wind_direction))
        return bad(err, "winddirection", "must be finite", l->wind_direction);
    if (l->wind_level_count < 0 || l->wind_level_count > OG_MAX_WIND_LEVELS)
        return bad(err, "windlevel", "count must be 0 to OG_MAX_WIND_LEVELS", (og_num)l->wind_level_count);
    for (i = 0; i < l->wind_level_count; i++) {
        const og_wind_level *w = &l->wind_levels[i];
        if (!isfinite(w->altitude) || (i > 0 && !(w->altitude > l->wind_levels[i - 1].altitude)))
            return bad(err, "windlevel", "altitudes must increase (level index)", (og_num)i);
        if (!(w->speed >= 0 && w->speed <= WIND_BOUND) || !(w->standard_deviation >= 0 && w->standard_deviation <= WIND_BOUND) ||
            !isfinite(w->direction))
            return bad(err, "windlevel", "speed and deviation must be 0 or more (level index)", (og_num)i);
    }
    if (l->wind_model == OG_WIND_MULTILEVEL && l->wind_level_count < 1)
        return bad(err, "windlevel", "a multi-level wind needs at least one level; count", 0.0);
    if (!isfinite(l->altitude) || l->altitude < -500 || l->altitude > 80000)
        return bad(err, "launchaltitude", "must be -500 to 80000 m", l->altitude);
    if (!(og_fabs(l->latitude) <= 90.0 * DEG + 1e-9))
        return bad(err, "launchlatitude", "must be -90 to 90 deg (rad)", l->latitude);
    if (!(og_fabs(l->longitude) <= 180.0 * DEG + 1e-9))
        return bad(err, "launchlongitude", "must be -180 to 180 deg (rad)", l->longitude);
    if (!l->isa) {
        if (!(l->base_temperature > 0 && l->base_temperature <= 1000))
            return bad(err, "basetemperature", "must be 0 to 1000 K", l->base_temperature);
        if (!(l->base_pressure > 0 && l->base_pressure <= 1e7f))
            return bad(err, "basepressure", "must be 0 to 1e7 Pa", l->base_pressure);
    }
    if (!(l->time_step > 0) || !isfinite(l->time_step) || l->time_step > 10)
        return bad(err, "timestep", "must be above 0 and at most 10 s", l->time_step);
    if (!(l->max_angle_step > 0) || !isfinite(l->max_angle_step))
        return bad(err, "maxanglestep", "must be above 0", l->max_angle_step);
    if (!(l->max_time >= 0) || !isfinite(l->max_time))
        return bad(err, "maxtime", "must be 0 s or more", l->max_time);
    return OG_OK;
}
