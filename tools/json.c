/* The command line's JSON writer (json.h). */
#include <math.h>
#include <string.h>
#include "json.h"

void og_json_start(og_json *j, FILE *out)
{
    memset(j, 0, sizeof *j);
    j->out = out ? out : stdout;
}

int og_json_finish(og_json *j)
{
    fputc('\n', j->out);
    return fflush(j->out) == 0 && !ferror(j->out) ? 0 : -1;
}

static void put_string(FILE *out, const char *s)
{
    fputc('"', out);
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\')
            fprintf(out, "\\%c", c);
        else if (c == '\n')
            fputs("\\n", out);
        else if (c == '\t')
            fputs("\\t", out);
        else if (c < 0x20 || c == 0x7f)
            fprintf(out, "\\u%04x", c);
        else
            fputc(c, out); /* UTF-8 passes through (the io layer stores valid UTF-8 only) */
    }
    fputc('"', out);
}

/* The separator and the key of the next member. */
static void member(og_json *j, const char *key)
{
    if (j->count[j->depth]++)
        fputs(", ", j->out);
    if (key) {
        put_string(j->out, key);
        fputs(": ", j->out);
    }
}

static void open_level(og_json *j, const char *key, char open, char close)
{
    member(j, key);
    fputc(open, j->out);
    if (j->depth + 1 < OG_JSON_DEPTH) {
        j->depth++;
        j->count[j->depth] = 0;
        j->close[j->depth] = close;
    }
}

void og_json_object(og_json *j, const char *key)
{
    open_level(j, key, '{', '}');
}

void og_json_array(og_json *j, const char *key)
{
    open_level(j, key, '[', ']');
}

void og_json_end(og_json *j)
{
    if (j->depth > 0)
        fputc(j->close[j->depth--], j->out);
}

void og_json_string(og_json *j, const char *key, const char *value)
{
    member(j, key);
    if (value)
        put_string(j->out, value);
    else
        fputs("null", j->out);
}

void og_json_number_fmt(og_json *j, const char *key, const char *fmt, double value)
{
    member(j, key);
    if (isfinite(value))
        fprintf(j->out, fmt, value);
    else
        fputs("null", j->out);
}

void og_json_number(og_json *j, const char *key, double value)
{
    og_json_number_fmt(j, key, "%.6g", value);
}

void og_json_int(og_json *j, const char *key, long value)
{
    member(j, key);
    fprintf(j->out, "%ld", value);
}

void og_json_bool(og_json *j, const char *key, int value)
{
    member(j, key);
    fputs(value ? "true" : "false", j->out);
}

void og_json_null(og_json *j, const char *key)
{
    member(j, key);
    fputs("null", j->out);
}
