/* ogive core, private: what other core modules redo of the model's compilation (model.c). */
#ifndef OGIVE_MODEL_PRIV_H
#define OGIVE_MODEL_PRIV_H

#include "num-priv.h"
#include "ogive/sim.h"

/* m->stack[i][last], every range of stages that can fly together, summed from m->stage_mass (without
 * motors: the simulator adds them); og_model_compile calls it, and so does a dispersion sample after
 * changing the stages' masses. Inline: the board's flash is what it was with the sums written in
 * og_model_compile. */
static inline void og_model_sum_stacks(og_model *m)
{
    int i, last, q;
    for (i = 0; i < m->stage_count; i++)
        for (last = i; last < m->stage_count; last++) {
            og_num mm = 0, mx = 0, j = 0, rot = 0;
            for (q = i; q <= last; q++) {
                const og_mass_props *p = &m->stage_mass[q];
                og_num pm = p->mass, pc = p->cg;
                mm += pm;
                mx += pm * pc;
                j += p->inertia_long + pm * pc * pc;
                rot += p->inertia_rot;
            }
            m->stack[i][last].mass = (og_real)mm;
            m->stack[i][last].moment = (og_real)mx;
            m->stack[i][last].j = (og_real)j;
            m->stack[i][last].rot = (og_real)rot;
        }
}

#endif
