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

/* The length of the well-formed UTF-8 character at s (RFC 3629: no overlong form, no surrogate, nothing
 * past U+10FFFF), or 0 when the byte at s starts none. */
static int utf8_length(const unsigned char *s)
{
    int n, i;
    unsigned long cp;
    if (s[0] < 0x80)
        return 1;
    if (s[0] >= 0xc2 && s[0] <= 0xdf)
        n = 2, cp = s[0] & 0x1fu;
    else if (s[0] >= 0xe0 && s[0] <= 0xef)
        n = 3, cp = s[0] & 0x0fu;
    else if (s[0] >= 0xf0 && s[0] <= 0xf4)
        n = 4, cp = s[0] & 0x07u;
    else
        return 0;
    for (i = 1; i < n; i++) {
        if ((s[i] & 0xc0) != 0x80) /* also the NUL at the end */
            return 0;
        cp = cp << 6 | (s[i] & 0x3fu);
    }
    if ((n == 3 && cp < 0x800) || (n == 4 && (cp < 0x10000 || cp > 0x10ffff)) || (cp >= 0xd800 && cp <= 0xdfff))
        return 0;
    return n;
}

/* A JSON string: valid UTF-8 whatever the bytes (a file name, or a motor file's field, may be Latin-1 or
 * anything): each byte that starts no well-formed character becomes U+FFFD, so that the document parses. */
static void put_string(FILE *out, const char *s)
{
    fputc('"', out);
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        int n = utf8_length((const unsigned char *)s);
        if (n == 0) {
            fputs("\\ufffd", out);
            continue;
        }
        if (n > 1) {
            fwrite(s, 1, (size_t)n, out);
            s += n - 1;
            continue;
        }
        if (c == '"' || c == '\\')
            fprintf(out, "\\%c", c);
        else if (c == '\n')
            fputs("\\n", out);
        else if (c == '\t')
            fputs("\\t", out);
        else if (c < 0x20 || c == 0x7f)
            fprintf(out, "\\u%04x", c);
        else
            fputc(c, out);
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
