/* Pod sets and parallel stages in the compiled model (pods-and-boosters.md sections 4 and 6). */
#include "pods-priv.h"
#include <math.h>

void og_pods_stage_masses(const og_rocket *rocket, const uint16_t *stages, int n, og_mass_props *mass)
{
    og_mass_props whole[OG_MAX_STAGES];
    int i, j;
    for (i = 0; i < n && i < OG_MAX_STAGES; i++)
        whole[i] = mass[i];
    for (j = 0; j < n && j < OG_MAX_STAGES; j++) {
        const og_component *c = &rocket->components[stages[j]];
        uint16_t outer;
        if (c->kind != OG_KIND_PARALLEL_STAGE)
            continue;
        outer = og_rocket_stage_of(rocket, c->parent);
        for (i = 0; i < n; i++)
            if (stages[i] == outer) {
                /* the sums are linear in mass, first and second moments: take the booster's out */
                og_mass_props *a = &mass[i];
                const og_mass_props *b = &whole[j];
                og_num m = (og_num)a->mass - b->mass, mx = (og_num)a->mass * a->cg - (og_num)b->mass * b->cg;
                og_num jj = (og_num)a->inertia_long + (og_num)a->mass * a->cg * a->cg -
                            ((og_num)b->inertia_long + (og_num)b->mass * b->cg * b->cg);
                og_num cg = m > 0 ? mx / m : a->cg, il = jj - m * cg * cg, rot = (og_num)a->inertia_rot - b->inertia_rot;
                a->mass = (og_real)(m > 0 ? m : 0);
                a->cg = (og_real)cg;
                a->inertia_long = (og_real)(il > 0 ? il : 0);
                a->inertia_rot = (og_real)(rot > 0 ? rot : 0);
            }
    }
}

int og_pods_mount_copies(const og_rocket *rocket, const og_layout *layout, uint16_t mount, og_num *spread2)
{
    int n = og_layout_instance_count(rocket, mount), i;
    og_num s = 0;
    for (i = 0; i < n; i++) {
        og_instance in;
        if (og_layout_instance(rocket, layout, mount, i, &in) == OG_OK)
            s += (og_num)in.y * in.y + (og_num)in.z * in.z;
    }
    *spread2 = s;
    return n;
}

int og_pods_launch_stage(const og_rocket *rocket, const uint16_t *stages, int n, int stage)
{
    int i, last_axial = -1;
    if (rocket->components[stages[stage]].kind == OG_KIND_PARALLEL_STAGE)
        return 1;
    for (i = 0; i < n; i++)
        if (rocket->components[stages[i]].kind == OG_KIND_STAGE)
            last_axial = i;
    return stage == last_axial;
}
