/* ogive info: what a design is made of, and its length, diameter, mass, CG and inertias. */
#include <stdio.h>
#include <string.h>
#include "commands.h"
#include "ogive/ogive.h"

static og_rocket rocket;
static og_layout layout;
static og_mass_table table;

static void print_json(void)
{
    const og_mass_props *t = &table.subtree[OG_ROOT];
    uint16_t stages[OG_MAX_STAGES];
    int n = og_rocket_stages(&rocket, stages, OG_MAX_STAGES), i;
    printf("{\"name\": \"%s\", \"length_m\": %.6g, \"diameter_m\": %.6g, \"mass_kg\": %.6g, \"cg_m\": %.6g, "
           "\"inertia_long_kgm2\": %.6g, \"inertia_rot_kgm2\": %.6g, \"stages\": [",
           rocket.name, (double)layout.length, 2.0 * (double)layout.max_radius, (double)t->mass, (double)t->cg,
           (double)t->inertia_long, (double)t->inertia_rot);
    for (i = 0; i < n && i < OG_MAX_STAGES; i++) {
        const og_mass_props *s = &table.subtree[stages[i]];
        printf("%s{\"name\": \"%s\", \"mass_kg\": %.6g, \"cg_m\": %.6g}", i ? ", " : "",
               rocket.components[stages[i]].name, (double)s->mass, (double)s->cg);
    }
    printf("]}\n");
}

static void print_text(void)
{
    const og_mass_props *t = &table.subtree[OG_ROOT];
    uint16_t k;
    int depth = 0;
    printf("%s\n", rocket.name);
    printf("  length      %8.1f mm\n", 1000.0 * (double)layout.length);
    printf("  diameter    %8.1f mm\n", 2000.0 * (double)layout.max_radius);
    printf("  mass        %8.2f g (without motors)\n", 1000.0 * (double)t->mass);
    printf("  CG          %8.1f mm from the nose tip\n", 1000.0 * (double)t->cg);
    printf("  inertia     %8.3g kg m^2 longitudinal, %.3g kg m^2 rotational\n\n", (double)t->inertia_long,
           (double)t->inertia_rot);
    printf("  %-34s %9s %9s %9s\n", "component", "x mm", "mass g", "CG mm");
    for (k = og_rocket_next(&rocket, OG_ROOT, &depth); k != OG_NONE; k = og_rocket_next(&rocket, k, &depth)) {
        char label[80];
        snprintf(label, sizeof label, "%*s%s", 2 * (depth - 1), "", rocket.components[k].name);
        printf("  %-34s %9.1f %9.2f %9.1f\n", label, 1000.0 * (double)layout.at[k].x,
               1000.0 * (double)table.own[k].mass, 1000.0 * (double)table.own[k].cg);
    }
}

int og_cmd_info(int argc, char **argv)
{
    int json = 0, i;
    og_error err;
    for (i = 0; i < argc; i++) {
        if (!strcmp(argv[i], "--json"))
            json = 1;
        else if (!strcmp(argv[i], "--example"))
            ;
        else {
            fprintf(stderr, "ogive info: reading .ork files arrives with the .ork reader; "
                            "use --example for the design built into ogive ('%s' not read)\n", argv[i]);
            return 2;
        }
    }
    if (og_example_simple(&rocket) != OG_OK) {
        fprintf(stderr, "ogive info: the example design failed to build\n");
        return 1;
    }
    if (og_layout_compute(&rocket, &layout, &err) != OG_OK || og_mass_compute(&rocket, &layout, &table, &err) != OG_OK) {
        fprintf(stderr, "ogive info: %s\n", err.message);
        return 1;
    }
    if (json)
        print_json();
    else
        print_text();
    return 0;
}
