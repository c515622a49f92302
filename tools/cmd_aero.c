/* ogive aero: CP, CG, stability margin, CNa and drag of a design, for the whole rocket and per
 * component, at one flight condition or along a sweep of Mach numbers. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "commands.h"
#include "ogive/ogive.h"
#include "ogive/ork.h"

#define DEG (OG_PI / 180.0)
#define USAGE                                                                                                 \
    "usage: ogive aero FILE.ork|--example [--mach M] [--aoa DEG] [--altitude M] [--cg M]\n"                   \
    "                  [--sweep mach FROM:TO:STEP] [--json]\n"

static og_layout layout;
static og_mass_table table;
static og_aero_model model;
static og_aero_breakdown breakdown;

typedef struct options {
    double mach, aoa, altitude, cg;
    int have_cg, json, sweep;
    double from, to, step;
} options;

static void json_str(const char *s)
{
    putchar('"');
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\')
            printf("\\%c", c);
        else if (c < 0x20)
            printf("\\u%04x", c);
        else
            putchar(c);
    }
    putchar('"');
}

static void json_real(double v)
{
    if (isfinite(v))
        printf("%.9g", v);
    else
        printf("null");
}

static og_aero_forces evaluate(double mach, const options *o, const og_air *air, double cg)
{
    og_aero_conditions c;
    og_aero_forces f;
    og_aero_conditions_init(&c, (og_real)mach, air->speed_of_sound, air->kinematic_viscosity);
    c.aoa = (og_real)(o->aoa * DEG);
    c.cg = (og_real)cg;
    og_aero_compute(&model, &c, &f, &breakdown);
    return f;
}

static double stability(const og_aero_forces *f, double cg)
{
    return ((double)f->cp - cg) / (double)model.stack.reference_length;
}

static void json_warnings(uint32_t w)
{
    uint32_t bit;
    int first = 1;
    printf("[");
    for (bit = 1; bit < (1u << OG_AERO_WARN_COUNT); bit <<= 1)
        if (w & bit) {
            printf("%s", first ? "" : ", ");
            json_str(og_aero_warning_str(bit));
            first = 0;
        }
    printf("]");
}

/* The members (no braces) of one condition's result: whole rocket, then "components". */
static void json_point(const og_rocket *r, double mach, double aoa_deg, const og_aero_forces *f, double cg)
{
    uint16_t k;
    int depth = 0, first = 1;
    printf("\"mach\": ");
    json_real(mach);
    printf(", \"aoa_deg\": ");
    json_real(aoa_deg);
    printf(", \"reynolds\": ");
    json_real((double)f->reynolds);
    printf(", \"cp_m\": ");
    json_real((double)f->cp);
    printf(", \"cg_m\": ");
    json_real(cg);
    printf(", \"stability_cal\": ");
    json_real(stability(f, cg));
    printf(", \"cn_alpha\": ");
    json_real((double)f->cn_alpha);
    printf(", \"cd\": ");
    json_real((double)f->cd);
    printf(", \"cd_friction\": ");
    json_real((double)f->cd_friction);
    printf(", \"cd_pressure\": ");
    json_real((double)f->cd_pressure);
    printf(", \"cd_base\": ");
    json_real((double)f->cd_base);
    printf(", \"cd_parasitic\": ");
    json_real((double)f->cd_parasitic);
    printf(", \"ca\": ");
    json_real((double)f->ca);
    printf(", \"warnings\": ");
    json_warnings(f->warnings);
    printf(", \"components\": [");
    for (k = og_rocket_next(r, OG_ROOT, &depth); k != OG_NONE; k = og_rocket_next(r, k, &depth)) {
        const og_aero_component *e = &breakdown.at[k];
        if (!e->used)
            continue;
        printf("%s{\"name\": ", first ? "" : ", ");
        json_str(og_rocket_text(r, r->components[k].name));
        printf(", \"kind\": ");
        json_str(og_kind_str((og_kind)r->components[k].kind));
        printf(", \"cn_alpha\": ");
        json_real((double)e->cn_alpha);
        printf(", \"cp_m\": ");
        if (e->cn_alpha != 0)
            json_real((double)e->cp);
        else
            printf("null");
        printf(", \"cd\": ");
        json_real((double)e->cd_friction + (double)e->cd_pressure + (double)e->cd_base + (double)e->cd_parasitic);
        printf(", \"cd_friction\": ");
        json_real((double)e->cd_friction);
        printf(", \"cd_pressure\": ");
        json_real((double)e->cd_pressure);
        printf(", \"cd_base\": ");
        json_real((double)e->cd_base);
        printf(", \"cd_parasitic\": ");
        json_real((double)e->cd_parasitic);
        printf("}");
        first = 0;
    }
    printf("]");
}

static void print_text(const og_rocket *r, const options *o, const og_air *air, const og_aero_forces *f, double cg)
{
    uint16_t k;
    int depth = 0;
    uint32_t bit;
    printf("%s: aerodynamics at Mach %.3f, angle of attack %.2f deg\n", og_rocket_text(r, r->name), o->mach, o->aoa);
    printf("  air           ISA at %.0f m: speed of sound %.1f m/s, kinematic viscosity %.3g m^2/s, Re %.3g\n",
           o->altitude, (double)air->speed_of_sound, (double)air->kinematic_viscosity, (double)f->reynolds);
    printf("  reference     %.1f mm diameter, %.3g m^2\n", 1000.0 * (double)model.stack.reference_length,
           (double)model.stack.reference_area);
    printf("  CP            %8.1f mm from the nose tip\n", 1000.0 * (double)f->cp);
    printf("  CG            %8.1f mm %s\n", 1000.0 * cg, o->have_cg ? "(given)" : "(without motors; --cg to give one)");
    printf("  stability     %8.2f cal\n", stability(f, cg));
    printf("  CNa           %8.3f /rad\n", (double)f->cn_alpha);
    printf("  CD            %8.4f   friction %.4f, pressure %.4f, base %.4f, parasitic %.4f; axial %.4f\n",
           (double)f->cd, (double)f->cd_friction, (double)f->cd_pressure, (double)f->cd_base, (double)f->cd_parasitic,
           (double)f->ca);
    for (bit = 1; bit < (1u << OG_AERO_WARN_COUNT); bit <<= 1)
        if (f->warnings & bit)
            printf("  warning: %s\n", og_aero_warning_str(bit));
    printf("\n  %-30s %8s %9s %9s %9s %9s %9s\n", "component", "CNa", "CP mm", "CD fric", "CD pres", "CD base",
           "CD paras");
    for (k = og_rocket_next(r, OG_ROOT, &depth); k != OG_NONE; k = og_rocket_next(r, k, &depth)) {
        const og_aero_component *e = &breakdown.at[k];
        char label[80], cp[16];
        if (!e->used)
            continue;
        snprintf(label, sizeof label, "%*s%s", 2 * (depth - 2 > 0 ? depth - 2 : 0), "",
                 og_rocket_text(r, r->components[k].name));
        if (e->cn_alpha != 0)
            snprintf(cp, sizeof cp, "%9.1f", 1000.0 * (double)e->cp);
        else
            snprintf(cp, sizeof cp, "%9s", "-");
        printf("  %-30s %8.3f %s %9.4f %9.4f %9.4f %9.4f\n", label, (double)e->cn_alpha, cp, (double)e->cd_friction,
               (double)e->cd_pressure, (double)e->cd_base, (double)e->cd_parasitic);
    }
}

static int parse_number(const char *s, double *v)
{
    char *end;
    *v = strtod(s, &end);
    return end != s && *end == '\0' && isfinite(*v);
}

static int parse_range(const char *s, options *o)
{
    char buf[128], *a, *b;
    if (strlen(s) >= sizeof buf)
        return 0;
    strcpy(buf, s);
    a = strchr(buf, ':');
    if (!a)
        return 0;
    *a++ = '\0';
    b = strchr(a, ':');
    if (!b)
        return 0;
    *b++ = '\0';
    return parse_number(buf, &o->from) && parse_number(a, &o->to) && parse_number(b, &o->step) && o->step > 0 &&
           o->to >= o->from && o->from >= 0 && (o->to - o->from) / o->step <= 100000.0;
}

int og_cmd_aero(int argc, char **argv)
{
    options o;
    const char *file = NULL;
    int i, example = 0, status = 0;
    og_error err;
    og_ork *ork = NULL;
    static og_rocket builtin;
    og_rocket *r;
    og_atmosphere atm;
    og_air air;
    double cg;

    memset(&o, 0, sizeof o);
    o.mach = 0.3;
    for (i = 0; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "--json"))
            o.json = 1;
        else if (!strcmp(a, "--example"))
            example = 1;
        else if (!strcmp(a, "--mach") && i + 1 < argc && parse_number(argv[i + 1], &o.mach) && o.mach >= 0)
            i++;
        else if (!strcmp(a, "--aoa") && i + 1 < argc && parse_number(argv[i + 1], &o.aoa) && o.aoa >= 0 && o.aoa <= 180)
            i++;
        else if (!strcmp(a, "--altitude") && i + 1 < argc && parse_number(argv[i + 1], &o.altitude))
            i++;
        else if (!strcmp(a, "--cg") && i + 1 < argc && parse_number(argv[i + 1], &o.cg)) {
            o.have_cg = 1;
            i++;
        } else if (!strcmp(a, "--sweep") && i + 2 < argc && !strcmp(argv[i + 1], "mach") && parse_range(argv[i + 2], &o)) {
            o.sweep = 1;
            i += 2;
        } else if (a[0] == '-') {
            fprintf(stderr, "ogive aero: bad option or value '%s'\n" USAGE, a);
            return 2;
        } else if (!file)
            file = a;
        else {
            fprintf(stderr, "ogive aero: one design at a time ('%s')\n" USAGE, a);
            return 2;
        }
    }
    if (!file && !example) {
        fprintf(stderr, USAGE);
        return 2;
    }
    if (file) {
        if (og_ork_load_summary(file, &ork, &err) != OG_OK) {
            fprintf(stderr, "ogive aero: %s\n", err.message);
            return 1;
        }
        r = og_ork_rocket(ork);
    } else {
        if (og_example_simple(&builtin) != OG_OK) {
            fprintf(stderr, "ogive aero: the example design failed to build\n");
            return 1;
        }
        r = &builtin;
    }
    if (og_layout_compute(r, &layout, &err) != OG_OK || og_mass_compute(r, &layout, &table, &err) != OG_OK ||
        og_aero_compile(&model, r, &layout, &err) != OG_OK) {
        fprintf(stderr, "ogive aero: %s\n", err.message);
        og_ork_free(ork);
        return 1;
    }
    og_atmosphere_init(&atm, NULL);
    og_atmosphere_at(&atm, (og_real)o.altitude, &air);
    cg = o.have_cg ? o.cg : (double)table.subtree[OG_ROOT].cg;

    if (!o.sweep) {
        og_aero_forces f = evaluate(o.mach, &o, &air, cg);
        if (o.json) {
            printf("{\"name\": ");
            json_str(og_rocket_text(r, r->name));
            printf(", \"reference_length_m\": ");
            json_real((double)model.stack.reference_length);
            printf(", \"reference_area_m2\": ");
            json_real((double)model.stack.reference_area);
            printf(", \"cg_includes_motors\": %s, ", o.have_cg ? "null" : "false");
            json_point(r, o.mach, o.aoa, &f, cg);
            printf("}\n");
        } else
            print_text(r, &o, &air, &f, cg);
    } else {
        long n = (long)floor((o.to - o.from) / o.step + 1e-9), j;
        if (o.json) {
            printf("{\"name\": ");
            json_str(og_rocket_text(r, r->name));
            printf(", \"sweep\": \"mach\", \"aoa_deg\": ");
            json_real(o.aoa);
            printf(", \"cg_m\": ");
            json_real(cg);
            printf(", \"cg_includes_motors\": %s, \"points\": [", o.have_cg ? "null" : "false");
        } else {
            printf("%s: CD and CP against Mach, angle of attack %.2f deg, ISA at %.0f m, CG %.1f mm %s\n",
                   og_rocket_text(r, r->name), o.aoa,
                   o.altitude, 1000.0 * cg, o.have_cg ? "(given)" : "(without motors)");
            printf("%7s %8s %8s %8s %8s %8s %8s %9s %8s %7s\n", "Mach", "CD", "friction", "pressure", "base",
                   "parasit.", "CNa", "CP mm", "stab cal", "warn");
        }
        for (j = 0; j <= n; j++) {
            double m = o.from + (double)j * o.step;
            og_aero_forces f = evaluate(m, &o, &air, cg);
            if (o.json) {
                printf("%s{", j ? ", " : "");
                json_point(r, m, o.aoa, &f, cg);
                printf("}");
            } else
                printf("%7.3f %8.4f %8.4f %8.4f %8.4f %8.4f %8.3f %9.1f %8.2f %7x\n", m, (double)f.cd,
                       (double)f.cd_friction, (double)f.cd_pressure, (double)f.cd_base, (double)f.cd_parasitic,
                       (double)f.cn_alpha, 1000.0 * (double)f.cp, stability(&f, cg), (unsigned)f.warnings);
        }
        if (o.json)
            printf("]}\n");
    }
    og_ork_free(ork);
    return status;
}
