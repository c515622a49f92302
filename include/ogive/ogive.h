/* ogive: the whole public API. */
#ifndef OGIVE_OGIVE_H
#define OGIVE_OGIVE_H

#include "ogive/config.h"
#include "ogive/abi.h"
#include "ogive/types.h"
#include "ogive/component.h"
#include "ogive/schema.h"
#include "ogive/geometry.h"
#include "ogive/mass.h"
#include "ogive/aero.h"
#include "ogive/example.h"
#include "ogive/launch.h"
#include "ogive/atmosphere.h"
#include "ogive/wind.h"
#include "ogive/motor.h"
#include "ogive/sim.h"
#include "ogive/sensors.h"
#include "ogive/dispersion.h"

#endif
