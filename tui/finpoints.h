/* ogive-tui: the table of a free-form fin set's outline on the Design screen (finpoints.c). Its rows
 * follow the component's parameters: t->design.field counts the parameters first, then the points. */
#ifndef OGIVE_TUI_FINPOINTS_H
#define OGIVE_TUI_FINPOINTS_H

#include "tui.h"

/* Points of the outline of component k (0 unless it is a free-form fin set). */
int og_finpoints_count(og_tui *t, uint16_t k);
/* The point the selected row of the parameters is (0 = the first), -1 when it is a parameter or the
 * component has no outline. */
int og_finpoints_selected(og_tui *t);
/* Runs a key of the table (Enter, a, d, K, J ...) when a point row is selected; 0 when it is not one. */
int og_finpoints_key(og_tui *t, int key);
/* Those keys, for the help screen. */
extern const og_tui_key finpoints_keys[];

#endif
