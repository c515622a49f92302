/* ogive-tui: the quantities a flight records (og_flight_data), with their units and OpenRocket's name
 * of the same column in a stored time series, for the plots and the CSV export. No curses here. */
#ifndef OGIVE_TUI_QUANTITIES_H
#define OGIVE_TUI_QUANTITIES_H

#include <stddef.h>
#include "ogive/sim.h"
#include "units.h"

typedef struct og_quantity {
    const char *name;        /* "Altitude" */
    og_unit unit;
    size_t offset;           /* in og_flight_data */
    const char *openrocket;  /* the stored series' column, NULL if OpenRocket has none */
} og_quantity;

int og_quantity_count(void);
const og_quantity *og_quantity_get(int index);
/* Index of the quantity called name, -1 if none. */
int og_quantity_find(const char *name);
/* The SI value of quantity q in one sample. */
double og_quantity_value(const og_quantity *q, const og_flight_data *d);

#endif
