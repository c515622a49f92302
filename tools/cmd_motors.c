/* ogive motors: list the motor database; ogive motor: one motor's figures and thrust curve.
 * Both take --json (the keys are documented in docs/motors.md). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <unistd.h>
#include "commands.h"
#include "ogive/io.h"
#include "ogive/motordb.h"
#include "ogive/motorfile.h"

/* ---- where the shipped motors are ---- */

/* ---- output helpers ---- */

static int has_plugged(const og_motor *m)
{
    int i;
    for (i = 0; i < m->delay_count; i++)
        if (m->delays[i] == OG_MOTOR_PLUGGED)
            return 1;
    return 0;
}

/* "3-5-7", "6-10-14-P", "P" or "-" */
static const char *delay_text(const og_motor *m, char *buf, size_t size)
{
    size_t len = 0;
    int i;
    buf[0] = '\0';
    for (i = 0; i < m->delay_count && len + 8 < size; i++) {
        if (m->delays[i] == OG_MOTOR_PLUGGED)
            len += (size_t)snprintf(buf + len, size - len, "%sP", len ? "-" : "");
        else
            len += (size_t)snprintf(buf + len, size - len, "%s%g", len ? "-" : "", (double)m->delays[i]);
    }
    if (!len)
        snprintf(buf, size, "-");
    return buf;
}

static void print_json_motor(const og_motor *m, const char *source, int with_curve)
{
    char name[OG_MAX_NAME + 8];
    int i, first = 1;
    printf("    {\"manufacturer\": ");
    og_tool_json_str(og_motor_manufacturer(m->manufacturer, NULL));
    printf(", \"manufacturer_in_file\": ");
    og_tool_json_str(m->manufacturer);
    printf(", \"designation\": ");
    og_tool_json_str(m->designation);
    printf(", \"common_name\": ");
    og_tool_json_str(og_motor_common_name(m, OG_MOTOR_NO_DELAY, name, sizeof name));
    printf(", \"type\": \"%s\", \"class\": \"%s\", \"diameter_m\": %.6g, \"length_m\": %.6g, "
           "\"total_impulse_ns\": %.6g, \"average_thrust_n\": %.6g, \"peak_thrust_n\": %.6g, \"burn_time_s\": %.6g, "
           "\"propellant_mass_kg\": %.6g, \"total_mass_kg\": %.6g, \"delays_s\": [",
           og_motor_type_str(m->type), og_motor_class(m), (double)m->diameter, (double)m->length,
           (double)og_motor_total_impulse(m), (double)og_motor_average_thrust(m), (double)og_motor_peak_thrust(m),
           (double)og_motor_burn_time(m), (double)m->propellant_mass, (double)m->total_mass);
    for (i = 0; i < m->delay_count; i++)
        if (m->delays[i] != OG_MOTOR_PLUGGED) {
            printf("%s%.6g", first ? "" : ", ", (double)m->delays[i]);
            first = 0;
        }
    printf("], \"plugged\": %s, \"points\": %d, \"digest\": \"%s\", \"source\": ", has_plugged(m) ? "true" : "false",
           m->point_count, m->digest);
    og_tool_json_str(source ? source : "");
    if (with_curve) {
        printf(", \"thrust_curve\": [");
        for (i = 0; i < m->point_count; i++)
            printf("%s[%.6g, %.6g]", i ? ", " : "", (double)m->time[i], (double)m->thrust[i]);
        printf("]");
    }
    printf("}");
}

static const char *base_name(const char *path)
{
    const char *slash = path ? strrchr(path, '/') : NULL;
    return slash ? slash + 1 : path ? path : "";
}

/* ---- ogive motors ---- */

static const og_motordb *sort_db;

/* manufacturer, then impulse, then designation */
static int compare_motors(const void *a, const void *b)
{
    const og_motor *x = og_motordb_get(sort_db, *(const size_t *)a);
    const og_motor *y = og_motordb_get(sort_db, *(const size_t *)b);
    int c = strcmp(og_motor_manufacturer(x->manufacturer, NULL), og_motor_manufacturer(y->manufacturer, NULL));
    if (c)
        return c;
    if (x->total_impulse != y->total_impulse)
        return x->total_impulse < y->total_impulse ? -1 : 1;
    c = strcmp(x->designation, y->designation);
    if (c)
        return c;
    return *(const size_t *)a < *(const size_t *)b ? -1 : 1;
}

static int motors_usage(FILE *out)
{
    fprintf(out, "usage: ogive motors [--class C] [--manufacturer M] [--diameter MM] [--json]\n"
                 "Lists the motor database: the motors installed with ogive, the directories of OGIVE_MOTORS\n"
                 "(colon-separated) and ~/.local/share/ogive/motors.\n");
    return out == stderr ? 2 : 0;
}

int og_cmd_motors(int argc, char **argv)
{
    const char *want_class = NULL, *want_maker = NULL;
    double want_diameter = -1;
    int json = 0, i, shown = 0;
    og_motordb *db;
    size_t *order, n, k;

    for (i = 0; i < argc; i++) {
        if (!strcmp(argv[i], "--json"))
            json = 1;
        else if (!strcmp(argv[i], "--class") && i + 1 < argc)
            want_class = argv[++i];
        else if (!strcmp(argv[i], "--manufacturer") && i + 1 < argc)
            want_maker = argv[++i];
        else if (!strcmp(argv[i], "--diameter") && i + 1 < argc)
            want_diameter = atof(argv[++i]);
        else if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h"))
            return motors_usage(stdout);
        else
            return motors_usage(stderr);
    }
    db = og_tool_motordb(NULL, 0);
    if (!db)
        return 1;
    n = og_motordb_count(db);
    order = malloc((n ? n : 1) * sizeof *order);
    if (!order) {
        og_motordb_free(db);
        fprintf(stderr, "ogive: out of memory\n");
        return 1;
    }
    for (k = 0; k < n; k++)
        order[k] = k;
    sort_db = db;
    qsort(order, n, sizeof *order, compare_motors);

    if (json)
        printf("{\"motors\": [\n");
    else
        printf("%-20s %-12s %-5s %6s %6s %9s %8s %8s %7s  %-12s %s\n", "manufacturer", "designation", "class", "dia",
               "length", "impulse", "average", "peak", "burn", "delays", "file");
    if (!json)
        printf("%-20s %-12s %-5s %6s %6s %9s %8s %8s %7s\n", "", "", "", "mm", "mm", "N s", "N", "N", "s");
    for (k = 0; k < n; k++) {
        const og_motor *m = og_motordb_get(db, order[k]);
        char delays[96];
        if (want_class && strcasecmp(og_motor_class(m), want_class) != 0) /* "c" is C, "1/2a" is 1/2A */
            continue;
        if (want_maker && !og_motordb_matches(m, want_maker, NULL))
            continue;
        if (want_diameter >= 0 && fabs((double)m->diameter * 1000.0 - want_diameter) > 0.5)
            continue;
        if (json) {
            if (shown)
                printf(",\n");
            print_json_motor(m, og_motordb_source(db, order[k]), 0);
        } else {
            printf("%-20s %-12s %-5s %6.1f %6.1f %9.2f %8.2f %8.2f %7.2f  %-12s %s\n",
                   og_motor_manufacturer(m->manufacturer, NULL), m->designation, og_motor_class(m),
                   1000.0 * (double)m->diameter, 1000.0 * (double)m->length, (double)og_motor_total_impulse(m),
                   (double)og_motor_average_thrust(m), (double)og_motor_peak_thrust(m), (double)og_motor_burn_time(m),
                   delay_text(m, delays, sizeof delays), base_name(og_motordb_source(db, order[k])));
        }
        shown++;
    }
    if (json) {
        printf("\n]}\n");
    } else {
        size_t d;
        printf("%d of %zu motors, from", shown, n);
        for (d = 0; og_motordb_dir(db, d); d++)
            printf("%s %s", d ? "," : "", og_motordb_dir(db, d));
        printf("%s\n", d ? "" : " no directory (none found)");
    }
    free(order);
    og_motordb_free(db);
    return 0;
}

/* ---- ogive motor ---- */

/* The thrust curve in rows of text: time across, thrust up. */
static void plot(const og_motor *m)
{
    enum { WIDTH = 64, HEIGHT = 14 };
    double burn = (double)og_motor_burn_time(m), peak = (double)og_motor_peak_thrust(m);
    double level[WIDTH];
    int c, r;
    if (burn <= 0 || peak <= 0)
        return;
    for (c = 0; c < WIDTH; c++) {
        /* the largest thrust within the column, so that a short spike shows */
        double best = 0;
        int s;
        for (s = 0; s <= 8; s++) {
            double t = burn * ((double)c + (double)s / 8.0) / WIDTH;
            double f = (double)og_motor_thrust(m, (og_real)t);
            if (f > best)
                best = f;
        }
        level[c] = best / peak * HEIGHT;
    }
    printf("\n  thrust N\n");
    for (r = HEIGHT; r >= 1; r--) {
        if (r == HEIGHT)
            printf("%8.1f |", peak);
        else if (r == (HEIGHT + 1) / 2)
            printf("%8.1f |", peak * r / HEIGHT);
        else
            printf("         |");
        for (c = 0; c < WIDTH; c++)
            putchar(level[c] >= r - 0.5 ? (level[c] >= r ? '#' : '.') : ' ');
        putchar('\n');
    }
    printf("%8d +", 0);
    for (c = 0; c < WIDTH; c++)
        putchar('-');
    printf("\n          0%*s%.2f s\n", WIDTH - 4, "", burn);
}

static void print_text_motor(const og_motor *m, const char *source)
{
    char name[OG_MAX_NAME + 8], delays[96];
    printf("%s %s (%s, class %s, %s)\n", og_motor_manufacturer(m->manufacturer, NULL), m->designation,
           og_motor_common_name(m, OG_MOTOR_NO_DELAY, name, sizeof name), og_motor_class(m),
           og_motor_type_str(m->type));
    printf("  diameter         %8.1f mm\n", 1000.0 * (double)m->diameter);
    printf("  length           %8.1f mm\n", 1000.0 * (double)m->length);
    printf("  total impulse    %8.2f N s\n", (double)og_motor_total_impulse(m));
    printf("  average thrust   %8.2f N   (impulse / burn time)\n", (double)og_motor_average_thrust(m));
    printf("  peak thrust      %8.2f N\n", (double)og_motor_peak_thrust(m));
    printf("  burn time        %8.3f s   (to the last point)\n", (double)og_motor_burn_time(m));
    printf("  propellant mass  %8.2f g\n", 1000.0 * (double)m->propellant_mass);
    printf("  total mass       %8.2f g\n", 1000.0 * (double)m->total_mass);
    printf("  delays           %s s\n", delay_text(m, delays, sizeof delays));
    printf("  points           %d%s%s\n", m->point_count, m->has_mass_curve ? ", mass curve" : "",
           m->has_cg_curve ? ", CG curve" : "");
    printf("  digest           %s\n", m->digest);
    printf("  file             %s\n", source ? source : "");
    plot(m);
}

static int motor_usage(FILE *out)
{
    fprintf(out, "usage: ogive motor [--json] FILE | [MANUFACTURER] DESIGNATION | DIGEST\n"
                 "Prints a motor's figures and its thrust curve: every motor of an .eng or .rse file, or the\n"
                 "database's motors of that name (the preferred first), e.g. ogive motor Estes C6-5.\n");
    return out == stderr ? 2 : 0;
}

static int is_digest(const char *s)
{
    return strlen(s) == OG_MOTOR_DIGEST_SIZE - 1 && strspn(s, "0123456789abcdefABCDEF") == OG_MOTOR_DIGEST_SIZE - 1;
}

static void show(const og_motor *m, const char *source, int json, int *shown)
{
    if (json) {
        printf("%s", *shown ? ",\n" : "");
        print_json_motor(m, source, 1);
    } else {
        printf("%s", *shown ? "\n" : "");
        print_text_motor(m, source);
    }
    (*shown)++;
}

int og_cmd_motor(int argc, char **argv)
{
    const char *args[2] = {NULL, NULL};
    int nargs = 0, json = 0, shown = 0, i, status = 0;
    struct stat st;

    for (i = 0; i < argc; i++) {
        if (!strcmp(argv[i], "--json"))
            json = 1;
        else if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h"))
            return motor_usage(stdout);
        else if (argv[i][0] == '-' && argv[i][1] == '-')
            return motor_usage(stderr);
        else if (nargs < 2)
            args[nargs++] = argv[i];
        else
            return motor_usage(stderr);
    }
    if (nargs == 0)
        return motor_usage(stderr);
    if (json)
        printf("{\"motors\": [\n");

    if (nargs == 1 && stat(args[0], &st) == 0 && S_ISREG(st.st_mode)) {
        og_motor *motors = NULL;
        size_t count = 0, k;
        og_error err;
        if (og_motor_read_file(args[0], &motors, &count, &err) != OG_OK) {
            fprintf(stderr, "ogive: %s: %s\n", err.where[0] ? err.where : args[0], err.message);
            status = 1;
        }
        for (k = 0; k < count; k++)
            show(&motors[k], args[0], json, &shown);
        free(motors);
    } else {
        og_motordb *db = og_tool_motordb(NULL, 0);
        char maker[OG_MAX_NAME * 2] = "", designation[OG_MAX_NAME * 2] = "";
        size_t k;
        if (!db)
            return 1;
        if (nargs == 2) {
            og_copy_str(maker, sizeof maker, args[0]);
            og_copy_str(designation, sizeof designation, args[1]);
        } else {
            /* "Estes C6-5" or "Estes/C6" in one argument, or a designation alone */
            const char *sep = strpbrk(args[0], " /:");
            if (sep && !is_digest(args[0])) {
                size_t n = (size_t)(sep - args[0]);
                og_copy_str(maker, n + 1 < sizeof maker ? n + 1 : sizeof maker, args[0]);
                og_copy_str(designation, sizeof designation, sep + 1);
            } else {
                og_copy_str(designation, sizeof designation, args[0]);
            }
        }
        if (nargs == 1 && is_digest(args[0])) {
            k = og_motordb_find_digest(db, args[0]);
            if (k != OG_MOTORDB_NONE)
                show(og_motordb_get(db, k), og_motordb_source(db, k), json, &shown);
        } else {
            /* the preferred (last loaded) first, then the others */
            for (k = og_motordb_count(db); k-- > 0;)
                if (og_motordb_matches(og_motordb_get(db, k), maker, designation))
                    show(og_motordb_get(db, k), og_motordb_source(db, k), json, &shown);
        }
        if (!shown) {
            fprintf(stderr, "ogive: no motor %s%s%s in the database (ogive motors lists them)\n", maker,
                    maker[0] ? " " : "", designation);
            status = 1;
        }
        og_motordb_free(db);
    }
    if (json)
        printf("\n]}\n");
    return status;
}
