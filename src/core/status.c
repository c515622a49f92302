/* Status names and the error record. The core has no stdio, so messages are formatted here by a
 * small formatter that knows %s, %d and %g. */
#include <stdarg.h>
#include <float.h>
#include <math.h>
#include <stddef.h>
#include "ogive/types.h"
#include "abi-priv.h"
#include "num-priv.h"
#include "text-priv.h"

const char *og_status_str(og_status status)
{
    switch (status) {
    case OG_OK: return "ok";
    case OG_ERR_INVALID: return "invalid";
    case OG_ERR_RANGE: return "out of range";
    case OG_ERR_FULL: return "full";
    case OG_ERR_NOT_FOUND: return "not found";
    case OG_ERR_PARSE: return "parse error";
    case OG_ERR_IO: return "input/output error";
    case OG_ERR_NOMEM: return "out of memory";
    case OG_ERR_UNSUPPORTED: return "unsupported";
    case OG_ERR_STATE: return "wrong state";
    case OG_ERR_ABI: return "built with other limits";
    }
    return "unknown status";
}

void og_error_clear(og_error *err)
{
    if (!err)
        return;
    err->status = OG_OK;
    err->line = 0;
    err->column = 0;
    err->component = -1;
    err->where[0] = '\0';
    err->message[0] = '\0';
}

/* ---- a tiny formatter (text-priv.h) ---- */

typedef og_text sink;

void og_text_char(og_text *s, char c)
{
    if (s->len + 1 < s->size)
        s->buf[s->len++] = c;
}

static void put_str(sink *s, const char *str)
{
    if (!str)
        str = "(null)";
    while (*str)
        og_text_char(s, *str++);
}

void og_text_uint(og_text *s, unsigned long v)
{
    char digits[24];
    int n = 0;
    do {
        digits[n++] = (char)('0' + (int)(v % 10u));
        v /= 10u;
    } while (v && n < (int)sizeof digits);
    while (n)
        og_text_char(s, digits[--n]);
}

static void put_int(sink *s, long v)
{
    if (v < 0) {
        og_text_char(s, '-');
        og_text_uint(s, (unsigned long)(-(v + 1)) + 1u);
    } else {
        og_text_uint(s, (unsigned long)v);
    }
}

/* %g with six significant digits, trailing zeros removed; exponent form outside 1e-4..1e6. A float
 * build formats in float (its numbers are floats, and a Cortex-M4F has no double FPU): a double beyond
 * float's range shows as inf or 0 there. */
#if OG_REAL_IS_FLOAT
#define FMT_MAX FLT_MAX
#define FMT_SPLIT (-30) /* below it 10^(exponent - 5) is not a normal float */
#else
#define FMT_MAX DBL_MAX
#define FMT_SPLIT (-290)
#endif

#if !OG_WITH_NUMBER_TEXT
/* fixed point with three decimals (config.h's OG_WITH_NUMBER_TEXT 0): no libm */
static void put_real(sink *s, double value)
{
    og_num v = (og_num)value;
    unsigned long whole, frac;
    if (value != value) {
        put_str(s, "nan");
        return;
    }
    if (v < 0.0) {
        og_text_char(s, '-');
        v = -v;
    }
    if (!(v < 2e9)) {
        put_str(s, "big");
        return;
    }
    whole = (unsigned long)v;
    frac = (unsigned long)((v - (og_num)whole) * 1000.0 + 0.5);
    if (frac >= 1000u) {
        whole++;
        frac -= 1000u;
    }
    og_text_uint(s, whole);
    og_text_char(s, '.');
    og_text_char(s, (char)('0' + (int)(frac / 100u)));
    og_text_char(s, (char)('0' + (int)(frac / 10u % 10u)));
    og_text_char(s, (char)('0' + (int)(frac % 10u)));
}
#else
static void put_real(sink *s, double value)
{
    int exponent = 0;
    int i;
    og_num v = (og_num)value, scaled;
    unsigned long mantissa;
    char digits[8];

    if (value != value) {
        put_str(s, "nan");
        return;
    }
    if (v < 0.0) {
        og_text_char(s, '-');
        v = -v;
    }
    if (v > FMT_MAX) {
        put_str(s, "inf");
        return;
    }
    if (v == 0.0) {
        og_text_char(s, '0');
        return;
    }
    exponent = (int)og_floor(og_log10(v));
    /* the six digits: v / 10^(exponent - 5), with the power split in two near the ends of the range,
     * where 10^(exponent - 5) alone would underflow to 0 (denormals) and the quotient be infinite */
    if (exponent < FMT_SPLIT)
        scaled = (v * 1e20) / og_pow(10.0, (og_num)(exponent - 5 + 20));
    else
        scaled = v / og_pow(10.0, (og_num)(exponent - 5));
    /* log10 may land one off near a power of ten */
    if (scaled >= 999999.5) {
        scaled /= 10.0;
        exponent++;
    } else if (scaled < 99999.5) {
        scaled *= 10.0;
        exponent--;
    }
    mantissa = (unsigned long)(scaled + 0.5);
    if (mantissa >= 1000000ul) { /* rounding carried into a new digit */
        mantissa /= 10u;
        exponent++;
    }
    for (i = 5; i >= 0; i--) {
        digits[i] = (char)('0' + (int)(mantissa % 10u));
        mantissa /= 10u;
    }
    {
        int last = 5;
        while (last > 0 && digits[last] == '0')
            last--;
        if (exponent < -4 || exponent >= 6) {
            og_text_char(s, digits[0]);
            if (last > 0) {
                og_text_char(s, '.');
                for (i = 1; i <= last; i++)
                    og_text_char(s, digits[i]);
            }
            og_text_char(s, 'e');
            put_int(s, exponent);
        } else if (exponent < 0) {
            put_str(s, "0.");
            for (i = 0; i < -exponent - 1; i++)
                og_text_char(s, '0');
            for (i = 0; i <= last; i++)
                og_text_char(s, digits[i]);
        } else {
            for (i = 0; i <= exponent; i++)
                og_text_char(s, digits[i]);
            if (last > exponent) {
                og_text_char(s, '.');
                for (i = exponent + 1; i <= last; i++)
                    og_text_char(s, digits[i]);
            }
        }
    }
}
#endif

og_status og_error_set(og_error *err, og_status status, const char *fmt, ...)
{
    va_list ap;
    sink s;

    if (!err)
        return status;
    err->status = status;
    s.buf = err->message;
    s.size = sizeof err->message;
    s.len = 0;
    va_start(ap, fmt);
    while (fmt && *fmt) {
        char c = *fmt++;
        if (c != '%') {
            og_text_char(&s, c);
            continue;
        }
        c = *fmt++;
        switch (c) {
        case 's': put_str(&s, va_arg(ap, const char *)); break;
        case 'd': put_int(&s, (long)va_arg(ap, int)); break;
        case 'g': put_real(&s, va_arg(ap, double)); break;
        case '%': og_text_char(&s, '%'); break;
        case '\0': fmt--; break;
        default: og_text_char(&s, '%'); og_text_char(&s, c); break;
        }
    }
    va_end(ap);
    s.buf[s.len] = '\0';
    return status;
}

/* ---- the ABI stamp (abi-priv.h) ---- */

#if OG_WITH_ABI_DETAIL
static void put_real_type(sink *s, uint32_t is_float)
{
    put_str(s, is_float ? "float" : "double");
}
#endif

og_status og_abi_check(og_error *err, const og_abi *abi)
{
#if OG_WITH_ABI_DETAIL
    static const uint32_t own[] = OG_ABI_VALUES;
    uint32_t i;
    int differ = 0;
#endif
    uint64_t stamp = abi ? abi->stamp : 0;
    size_t name = (size_t)((uint32_t)stamp >> 16), size = (size_t)(stamp & 0xffffu);
    sink s;
    if (stamp == OG_ABI_STAMP) {
        og_error_clear(err);
        return OG_OK;
    }
    if (!err)
        return OG_ERR_ABI;
    /* The caller's og_error: the four ints as here, then where[2 * its OG_MAX_NAME], then
     * message[its OG_MAX_MESSAGE]. For a stamp below config.h's bounds, which no og_error has, only
     * the ints are written. */
    err->status = OG_ERR_ABI;
    err->line = 0;
    err->column = 0;
    err->component = -1;
    if (name < 8 || size < 32)
        return OG_ERR_ABI;
    s.buf = (char *)err + offsetof(og_error, where);
    s.buf[0] = '\0';
    s.buf += 2 * name;
    s.size = size;
    s.len = 0;
    put_str(&s, "compiled unlike the library: ");
#if OG_WITH_ABI_DETAIL
    /* what differs, when the caller's headers list the same figures (the same ogive): the real type
     * first, then the limits */
    for (i = 0; abi->limits + 1u == sizeof own / sizeof own[0] && i <= abi->limits; i++)
        if (abi->value[i] != own[i]) {
            if (differ++)
                put_str(&s, ", ");
            if (i == 0) {
                put_str(&s, "og_real ");
                put_real_type(&s, abi->value[0]);
            } else {
                put_str(&s, "OG_MAX_");
                put_str(&s, abi->limit_name[i - 1]);
                og_text_char(&s, ' ');
                og_text_uint(&s, abi->value[i]);
            }
            put_str(&s, " (library: ");
            if (i == 0)
                put_real_type(&s, own[0]);
            else
                og_text_uint(&s, own[i]);
            og_text_char(&s, ')');
        }
    if (!differ)
        put_str(&s, "its structs differ (other ogive headers)");
#else
    put_str(&s, "other limits, real type or headers");
#endif
    s.buf[s.len] = '\0';
    return OG_ERR_ABI;
}
