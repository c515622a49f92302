/* The command line's argument reading (args.h). */
#include <ctype.h>
#include <errno.h>
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "args.h"
#include "ogive/aero.h"

static const char *cmd = "ogive";
static int arg_count;
static char **arg_vector; /* argv[-1] .. argv[argc - 1]: getopt's view, with the name first */

void og_args_begin(const char *command, int argc, char **argv)
{
    cmd = command;
    arg_count = argc + 1;
    arg_vector = argv - 1;
    optind = 0; /* GNU getopt: a fresh start (state of an earlier command's parse dropped) */
    opterr = 0;
}

const char *og_args_command(void)
{
    return cmd;
}

void og_args_name(const char *command)
{
    cmd = command;
}

int og_args_next(const char *shortopts, const struct option *longopts)
{
    char opts[128];
    int c;
    /* ':' first: a missing value is told from an unknown option */
    snprintf(opts, sizeof opts, ":%s", shortopts);
    c = getopt_long(arg_count, arg_vector, opts, longopts, NULL);
    if (c == '?') {
        if (optopt)
            fprintf(stderr, "ogive %s: unknown option '-%c'\n", cmd, optopt);
        else
            fprintf(stderr, "ogive %s: unknown option '%s'\n", cmd, arg_vector[optind - 1]);
        return '?';
    }
    if (c == ':') {
        fprintf(stderr, "ogive %s: option '%s' needs a value\n", cmd, arg_vector[optind - 1]);
        return '?';
    }
    return c;
}

const char *og_args_value(void)
{
    return optarg;
}

char **og_args_rest(int *count)
{
    *count = arg_count - optind;
    return arg_vector + optind;
}

int og_args_design(int example, const char **file)
{
    int n;
    char **rest = og_args_rest(&n);
    *file = NULL;
    if (n > 1) {
        og_args_error("one design at a time ('%s' and '%s')", rest[0], rest[1]);
        return 0;
    }
    if (n == 1 && example > 0) {
        og_args_error("--example or a file, not both");
        return 0;
    }
    if (n == 0)
        return example > 0;
    *file = rest[0];
    return 1;
}

int og_args_error(const char *fmt, ...)
{
    va_list ap;
    fprintf(stderr, "ogive %s: ", cmd);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
    return OG_USAGE;
}

/* The text of a number as strtol and strtod would read it, refused when it has anything they skip
 * or leave: leading blanks, trailing characters, an empty string. */
static int plain(const char *text)
{
    return text && *text && !isspace((unsigned char)text[0]);
}

int og_args_long(const char *option, const char *text, long min, long max, long *out)
{
    char *end;
    long v;
    if (plain(text)) {
        errno = 0;
        v = strtol(text, &end, 10);
        if (!*end && errno == 0 && v >= min && v <= max) {
            *out = v;
            return 1;
        }
    }
    og_args_error("%s '%s' is not a whole number from %ld to %ld", option, text ? text : "", min, max);
    return 0;
}

int og_args_real(const char *option, const char *text, double min, double max, double *out)
{
    char *end;
    double v;
    const char *p;
    if (plain(text)) {
        /* decimal or exponent form only: strtod would also take "nan", "inf" and hexadecimal */
        for (p = text; *p; p++)
            if (!isdigit((unsigned char)*p) && !strchr("+-.eE", *p))
                break;
        if (!*p) {
            errno = 0;
            v = strtod(text, &end);
            if (!*end && errno == 0 && isfinite(v) && v >= min && v <= max) {
                *out = v;
                return 1;
            }
        }
    }
    og_args_error("%s '%s' is not a number from %g to %g", option, text ? text : "", min, max);
    return 0;
}

int og_args_drag(const char *text, int *out)
{
    if (!strcmp(text, "spec"))
        *out = OG_DRAG_SPEC;
    else if (!strcmp(text, "openrocket"))
        *out = OG_DRAG_OPENROCKET;
    else {
        og_args_error("--drag takes spec or openrocket, not '%s'", text);
        return 0;
    }
    return 1;
}

int og_args_integrator(const char *text, const og_integrator **out)
{
    if (!strcmp(text, "rk4"))
        *out = NULL;
    else if (!strcmp(text, "adaptive"))
        *out = &og_integrator_adaptive;
    else {
        og_args_error("--integrator takes adaptive or rk4, not '%s'", text);
        return 0;
    }
    return 1;
}

const char *og_args_drag_name(int drag_model)
{
    return drag_model == OG_DRAG_OPENROCKET ? "openrocket" : "spec";
}
