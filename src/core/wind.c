/* Wind: average or multi-level, with pink-noise turbulence (section 4.1.2). */
#include "num-priv.h"
#include <math.h>
#include "ogive/wind.h"


/* ==== random numbers ================================================================================ */

static uint32_t rotl(uint32_t x, int k)
{
    return (x << k) | (x >> (32 - k));
}

/* splitmix32 spreads the seed over the state */
static uint32_t splitmix(uint32_t *z)
{
    uint32_t r = (*z += 0x9E3779B9u);
    r = (r ^ (r >> 16)) * 0x85EBCA6Bu;
    r = (r ^ (r >> 13)) * 0xC2B2AE35u;
    return r ^ (r >> 16);
}

void og_rng_seed(og_rng *g, uint32_t seed)
{
    uint32_t z = seed;
    int i;
    for (i = 0; i < 4; i++)
        g->s[i] = splitmix(&z);
    if (!(g->s[0] | g->s[1] | g->s[2] | g->s[3]))
        g->s[0] = 1;
    g->spare = 0;
    g->has_spare = 0;
}

uint32_t og_rng_next(og_rng *g)
{
    uint32_t *s = g->s;
    uint32_t result = rotl(s[1] * 5u, 7) * 9u;
    uint32_t t = s[1] << 9;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl(s[3], 11);
    return result;
}

og_real og_rng_uniform(og_rng *g)
{
    return (og_real)((og_num)(og_rng_next(g) >> 8) * (1.0 / 16777216.0));
}

og_real og_rng_gaussian(og_rng *g)
{
    og_num u, v, r2, k;
    if (g->has_spare) {
        g->has_spare = 0;
        return g->spare;
    }
    do { /* a point uniform in the unit disc, centre excluded: 4 in pi of the square's are */
        u = ((og_num)(og_rng_next(g) >> 8) + 0.5) * (2.0 / 16777216.0) - 1.0;
        v = ((og_num)(og_rng_next(g) >> 8) + 0.5) * (2.0 / 16777216.0) - 1.0;
        r2 = u * u + v * v;
    } while (r2 >= 1.0);
    k = og_sqrt(-2.0 * og_log(r2) / r2);
    g->spare = (og_real)(v * k);
    g->has_spare = 1;
    return (og_real)(u * k);
}

/* ==== turbulence ==================================================================================== */

/* eq. 4.6 with alpha = 5/3: a1 = -5/6, a2 = (1 - 5/6) a1 / 2 = -5/72 */
#define A1 (-5.0 / 6.0)
#define A2 (-5.0 / 72.0)

/* Next normalised pink-noise sample (eq. 4.5, two poles, divided by its standard deviation). */
static og_real next_sample(og_wind *w)
{
    og_num x = og_rng_gaussian(&w->rng) - A1 * w->x1 - A2 * w->x2;
    w->x2 = w->x1;
    w->x1 = (og_real)x;
    return (og_real)(x / OG_WIND_NOISE_STD);
}

void og_wind_init(og_wind *w, const og_launch *launch, uint32_t seed)
{
    int i;
    w->launch = launch;
    og_rng_seed(&w->rng, seed);
    w->x1 = w->x2 = 0;
    /* run the filter in so that the first samples have the stationary spread */
    for (i = 0; i < 50; i++)
        (void)next_sample(w);
    w->index = 0;
    w->sample_a = next_sample(w);
    w->sample_b = next_sample(w);
    w->ground_altitude = launch ? launch->altitude : 0;
    w->dir_sin = launch ? (og_real)og_sin(launch->wind_direction) : 0;
    w->dir_cos = launch ? (og_real)og_cos(launch->wind_direction) : 1;
    w->last_valid = 0;
    w->last_time = w->last_altitude = w->last_east = w->last_north = 0;
}

void og_wind_profile(const og_launch *l, og_real altitude, og_real *speed, og_real *direction, og_real *std_dev)
{
    if (l->wind_model == OG_WIND_MULTILEVEL && l->wind_level_count > 0) {
        int i = 0, n = l->wind_level_count;
        const og_wind_level *a, *b;
        og_num f;
        if (altitude <= l->wind_levels[0].altitude || n == 1) {
            a = &l->wind_levels[0];
            *speed = a->speed;
            *direction = a->direction;
            *std_dev = a->standard_deviation;
            return;
        }
        if (altitude >= l->wind_levels[n - 1].altitude) {
            a = &l->wind_levels[n - 1];
            *speed = a->speed;
            *direction = a->direction;
            *std_dev = a->standard_deviation;
            return;
        }
        while (i + 2 < n && altitude > l->wind_levels[i + 1].altitude)
            i++;
        a = &l->wind_levels[i];
        b = &l->wind_levels[i + 1];
        f = (altitude - a->altitude) / (b->altitude - a->altitude);
        *speed = (og_real)(a->speed + f * (b->speed - a->speed));
        {
            /* direction along the shorter way round; fmod, not a loop of 2 pi steps, which would never
             * end for a direction so large that subtracting 2 pi leaves it as it was */
            og_num d = og_fmod(b->direction - a->direction, 2 * OG_PI);
            if (d > OG_PI)
                d -= 2 * OG_PI;
            else if (d < -OG_PI)
                d += 2 * OG_PI;
            *direction = (og_real)(a->direction + f * d);
        }
        *std_dev = (og_real)(a->standard_deviation +
                             f * (b->standard_deviation - a->standard_deviation));
        return;
    }
    *speed = l->wind_speed;
    *direction = l->wind_direction;
    *std_dev = (og_real)(l->wind_speed * l->wind_turbulence); /* eq. 4.7 */
}

void og_wind_at(og_wind *w, og_real t, og_real altitude, og_real *east, og_real *north)
{
    const og_launch *l = w->launch;
    og_real speed, dir, sd;
    og_num pos, frac, turb, u;
    long n;
    int multilevel;
    if (!l) {
        *east = *north = 0;
        return;
    }
    multilevel = l->wind_model == OG_WIND_MULTILEVEL && l->wind_level_count > 0;
    /* the same call again: nothing has moved (the samples only move with t), so the same answer */
    if (w->last_valid && t == w->last_time && (!multilevel || altitude == w->last_altitude)) {
        *east = w->last_east;
        *north = w->last_north;
        return;
    }
    if (multilevel) {
        og_wind_profile(l, altitude, &speed, &dir, &sd);
    } else {
        /* og_wind_profile's average wind, without the call (four times a step) */
        speed = l->wind_speed;
        dir = l->wind_direction;
        sd = (og_real)(l->wind_speed * l->wind_turbulence); /* eq. 4.7 */
    }
    pos = t * OG_WIND_RATE;
    if (pos < 0.0)
        pos = 0.0;
    n = (long)pos; /* pos >= 0: its floor */
    while (w->index < n) {
        w->sample_a = w->sample_b;
        w->sample_b = next_sample(w);
        w->index++;
    }
    frac = pos - (og_num)w->index;
    if (frac > 1.0)
        frac = 1.0; /* a call back in time within the window is clamped, never re-generated */
    if (frac < 0.0)
        frac = 0.0;
    turb = w->sample_a + frac * (w->sample_b - w->sample_a);
    u = speed + sd * turb;
    /* blowing from `dir`: towards dir + 180 deg */
    if (l->wind_model == OG_WIND_AVERAGE || l->wind_level_count == 0) {
        *east = (og_real)(-u * w->dir_sin);
        *north = (og_real)(-u * w->dir_cos);
    } else {
        *east = (og_real)(-u * og_sin(dir));
        *north = (og_real)(-u * og_cos(dir));
    }
    w->last_valid = 1;
    w->last_time = t;
    w->last_altitude = altitude;
    w->last_east = *east;
    w->last_north = *north;
}
