/* RASP .eng motor files: comment lines, a seven-field header per motor, then time / thrust lines.
 * The text is read in place, line by line, within [text, text + size): no NUL is needed, nothing is
 * copied except the fields that end up in the motor. */
#include <string.h>
#include "motorfile-priv.h"

#define MAX_FIELDS 8 /* a header has 7; one more tells "too many" */

typedef struct field {
    const char *s;
    size_t len;
} field;

typedef struct eng_parser {
    const char *name;
    og_motorfile_sink sink;
    void *user;
    og_error *err;
    og_motor motor;         /* the motor being read */
    int in_motor;           /* a header has been read, its points follow */
    int header_line;
    int last_point_line;
    int motors;             /* motors handed to the sink */
    og_motor_type next_type; /* from a "; type: ..." comment, for the next header */
} eng_parser;

static int is_blank(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

/* Splits [p, end) at blanks. Returns the number of fields (counting past MAX_FIELDS). */
static int split(const char *p, const char *end, field *fields)
{
    int n = 0;
    while (p < end) {
        const char *start;
        while (p < end && is_blank(*p))
            p++;
        if (p >= end)
            break;
        start = p;
        while (p < end && !is_blank(*p))
            p++;
        if (n < MAX_FIELDS) {
            fields[n].s = start;
            fields[n].len = (size_t)(p - start);
        }
        n++;
    }
    return n;
}

static og_status fail(eng_parser *ps, int line)
{
    return og_io_locate(ps->err, ps->err->status, ps->name, line);
}

static og_status fail_parse(eng_parser *ps, int line, const char *what, const field *f)
{
    char quoted[40];
    double v;
    og_error_set(ps->err, OG_ERR_PARSE, og_io_number_beyond(f->s, f->len, &v) ? "%s '%s' is beyond any motor's (1e12)"
                                                                                 : "%s '%s' is not a number",
                 what, og_io_quote(f->s, f->len, quoted, sizeof quoted));
    return fail(ps, line);
}

/* "; type: reload" (an ogive extension) sets the type of the next motor. */
static void read_comment(eng_parser *ps, const char *p, const char *end)
{
    field f[MAX_FIELDS];
    int n;
    p++; /* the ';' */
    n = split(p, end, f);
    if (n >= 2 && og_io_word_is(f[0].s, f[0].len, "type:")) {
        if (og_io_word_is(f[1].s, f[1].len, "single-use") || og_io_word_is(f[1].s, f[1].len, "single"))
            ps->next_type = OG_MOTOR_TYPE_SINGLE_USE;
        else if (og_io_word_is(f[1].s, f[1].len, "reload") || og_io_word_is(f[1].s, f[1].len, "reloadable"))
            ps->next_type = OG_MOTOR_TYPE_RELOAD;
        else if (og_io_word_is(f[1].s, f[1].len, "hybrid"))
            ps->next_type = OG_MOTOR_TYPE_HYBRID;
    }
}

/* The motor read so far is complete: check its end, finish it, hand it over. */
static og_status end_motor(eng_parser *ps)
{
    og_motor *m = &ps->motor;
    og_status st;
    ps->in_motor = 0;
    if (m->point_count == 0) {
        og_error_set(ps->err, OG_ERR_PARSE, "motor %s has no data points", m->designation);
        return fail(ps, ps->header_line);
    }
    if (m->thrust[m->point_count - 1] != 0) {
        og_error_set(ps->err, OG_ERR_PARSE, "the last point must have zero thrust (burnout), not %g N",
                     (double)m->thrust[m->point_count - 1]);
        return fail(ps, ps->last_point_line);
    }
    if (og_motor_finish(m, ps->err) != OG_OK)
        return fail(ps, ps->header_line);
    og_motorfile_digest(m, m->digest);
    st = ps->sink ? ps->sink(ps->user, m, ps->header_line, ps->err) : OG_OK;
    if (st != OG_OK)
        return st;
    ps->motors++;
    return OG_OK;
}

static og_status read_header(eng_parser *ps, int line, const field *f, int n)
{
    og_motor *m = &ps->motor;
    char designation[OG_MAX_NAME], manufacturer[OG_MAX_NAME];
    double diameter_mm, length_mm, propellant_kg, total_kg;
    og_motor_type maker_type;

    if (n != 7) {
        og_error_set(ps->err, OG_ERR_PARSE,
                     "a motor header needs 7 fields (name diameter_mm length_mm delays propellant_kg total_kg "
                     "manufacturer), found %d",
                     n);
        return fail(ps, line);
    }
    if (!og_io_number(f[1].s, f[1].len, &diameter_mm))
        return fail_parse(ps, line, "diameter", &f[1]);
    if (!og_io_number(f[2].s, f[2].len, &length_mm))
        return fail_parse(ps, line, "length", &f[2]);
    if (!og_io_number(f[4].s, f[4].len, &propellant_kg))
        return fail_parse(ps, line, "propellant mass", &f[4]);
    if (!og_io_number(f[5].s, f[5].len, &total_kg))
        return fail_parse(ps, line, "total mass", &f[5]);
    if (diameter_mm < 0 || length_mm < 0) {
        og_error_set(ps->err, OG_ERR_PARSE, "negative diameter or length (%g mm, %g mm)", diameter_mm, length_mm);
        return fail(ps, line);
    }
    if (f[0].len >= sizeof designation || f[6].len >= sizeof manufacturer) {
        og_error_set(ps->err, OG_ERR_FULL, "a name is longer than OG_MAX_NAME (%d bytes with the NUL)", OG_MAX_NAME);
        return fail(ps, line);
    }
    memcpy(designation, f[0].s, f[0].len);
    designation[f[0].len] = '\0';
    og_io_strip_delay(designation);
    memcpy(manufacturer, f[6].s, f[6].len);
    manufacturer[f[6].len] = '\0';

    og_motor_init(m);
    if (og_motor_set_names(m, manufacturer, designation, ps->err) != OG_OK ||
        og_motor_set_masses(m, (og_real)propellant_kg, (og_real)total_kg, ps->err) != OG_OK ||
        og_io_delays(m, f[3].s, f[3].len, ps->err) != OG_OK)
        return fail(ps, line);
    m->diameter = (og_real)(diameter_mm / 1000.0);
    m->length = (og_real)(length_mm / 1000.0);
    og_motorfile_manufacturer(manufacturer, &maker_type);
    m->type = ps->next_type != OG_MOTOR_TYPE_UNKNOWN ? ps->next_type : maker_type;
    ps->next_type = OG_MOTOR_TYPE_UNKNOWN;
    ps->in_motor = 1;
    ps->header_line = line;
    return OG_OK;
}

static og_status read_point(eng_parser *ps, int line, const field *f, int n)
{
    double t, thrust;
    if (!ps->in_motor) {
        og_error_set(ps->err, OG_ERR_PARSE, "a data point before any motor header");
        return fail(ps, line);
    }
    if (n != 2) {
        if (n == 1)
            og_error_set(ps->err, OG_ERR_PARSE, "a data point needs a time and a thrust, found one number");
        else
            og_error_set(ps->err, OG_ERR_PARSE, "a data point needs a time and a thrust, found %d fields", n);
        return fail(ps, line);
    }
    if (!og_io_number(f[0].s, f[0].len, &t))
        return fail_parse(ps, line, "time", &f[0]);
    if (!og_io_number(f[1].s, f[1].len, &thrust))
        return fail_parse(ps, line, "thrust", &f[1]);
    if (og_motor_add_point(&ps->motor, (og_real)t, (og_real)thrust, ps->err) != OG_OK)
        return fail(ps, line);
    ps->last_point_line = line;
    return OG_OK;
}

og_status og_eng_parse(const char *text, size_t size, const char *name, og_motorfile_sink sink, void *user,
                       og_error *err)
{
    eng_parser ps;
    og_error local;
    const char *p, *end;
    int line = 0;
    og_status st;

    if (!err)
        err = &local;
    og_error_clear(err);
    if (!text && size)
        return og_error_set(err, OG_ERR_INVALID, "no text given");
    if (!text)
        text = "";
    p = text;
    end = text + size;
    memset(&ps, 0, sizeof ps);
    ps.name = name;
    ps.sink = sink;
    ps.user = user;
    ps.err = err;

    while (p < end) {
        const char *eol = memchr(p, '\n', (size_t)(end - p));
        const char *line_end = eol ? eol : end;
        const char *q = p;
        field f[MAX_FIELDS];
        int n;
        double unused;

        line++;
        p = eol ? eol + 1 : end;
        while (q < line_end && is_blank(*q))
            q++;
        if (q == line_end)
            continue;
        if (*q == ';') {
            read_comment(&ps, q, line_end);
            continue;
        }
        n = split(q, line_end, f);
        /* a data line starts with a number; inside a motor, a line of one or two fields is one too
         * ("0.2x 3" is a bad time, not a header) */
        if (og_io_number(f[0].s, f[0].len, &unused) || (ps.in_motor && n <= 2)) {
            st = read_point(&ps, line, f, n);
        } else {
            st = OG_OK;
            if (ps.in_motor)
                st = end_motor(&ps);
            if (st == OG_OK)
                st = read_header(&ps, line, f, n);
        }
        if (st != OG_OK)
            return st;
    }
    if (ps.in_motor && (st = end_motor(&ps)) != OG_OK)
        return st;
    if (ps.motors == 0) {
        og_error_set(err, OG_ERR_PARSE, size ? "no motor in the file (only comments and blank lines)" : "empty file");
        return og_io_locate(err, OG_ERR_PARSE, name, 0);
    }
    return OG_OK;
}
