/* ogive: the whole public API. */
#ifndef OGIVE_OGIVE_H
#define OGIVE_OGIVE_H

#include "ogive/config.h"
#include "ogive/types.h"
#include "ogive/component.h"

#endif
