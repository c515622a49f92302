/* The atmosphere, internal: the simulator's second-order air and gravity from its sea-level value. */
#ifndef OGIVE_ATMOSPHERE_PRIV_H
#define OGIVE_ATMOSPHERE_PRIV_H

#include "ogive/atmosphere.h"

/* Fills `local` at `altitude` m above sea level, reaching `reach` m up and down within the layer. */
void og_atmosphere_local(const og_atmosphere *atm, og_real altitude, og_real reach, og_air_local *local);

/* The air at `altitude` from `local` within its reach (the third-order terms left out are below 4e-9
 * of each quantity at 40 m), og_atmosphere_at's outside it. */
void og_atmosphere_local_at(const og_atmosphere *atm, const og_air_local *local, og_real altitude, og_air *air);

/* Gravity, m/s^2, at `altitude` m above sea level from its value there: surface (R / (R + altitude))^2. */
og_real og_gravity_reduce(og_real surface, og_real altitude);

#endif
