/* The .ork elements of each component kind: one table serves the reader and the writer. */
#include <locale.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "ork-priv.h"

#define OFF(member) offsetof(og_component, member)
#define F(el, type, member) { el, type, OFF(member), 0 }
#define FX(el, type, member, flag) { el, type, OFF(member), OFF(flag) }
#define END { NULL, OG_F_REAL, 0, 0 }

static const og_field common_fields[] = {
    F("finish", OG_F_FINISH, finish),
    FX("overridemass", OG_F_OPT, override.mass, override.mass_enabled),
    FX("overridecg", OG_F_OPT, override.cg, override.cg_enabled),
    FX("overridecd", OG_F_OPT, override.cd, override.cd_enabled),
    F("overridesubcomponentsmass", OG_F_BOOL, override.mass_subcomponents),
    F("overridesubcomponentscg", OG_F_BOOL, override.cg_subcomponents),
    F("overridesubcomponentscd", OG_F_BOOL, override.cd_subcomponents),
    END,
};

static const og_field stage_fields[] = {
    F("separationevent", OG_F_EVENT, u.stage.separation_event),
    F("separationdelay", OG_F_REAL, u.stage.separation_delay),
    END,
};

#define SHOULDER(which, member)                                                          \
    F(which "shoulderradius", OG_F_REAL, u.transition.member.radius),                   \
    F(which "shoulderlength", OG_F_REAL, u.transition.member.length),                   \
    F(which "shoulderthickness", OG_F_REAL, u.transition.member.thickness),             \
    F(which "shouldercapped", OG_F_BOOL, u.transition.member##_capped)

static const og_field nose_fields[] = {
    F("length", OG_F_REAL, u.transition.length),
    F("thickness", OG_F_REAL, u.transition.thickness),
    F("shape", OG_F_SHAPE, u.transition.shape),
    F("shapeclipped", OG_F_BOOL, u.transition.clipped),
    F("shapeparameter", OG_F_REAL, u.transition.shape_parameter),
    F("filled", OG_F_BOOL, u.transition.filled),
    FX("aftradius", OG_F_AUTO, u.transition.aft_radius, u.transition.aft_radius_auto),
    SHOULDER("aft", aft_shoulder),
    F("isflipped", OG_F_BOOL, u.transition.flipped),
    END,
};

static const og_field transition_fields[] = {
    F("length", OG_F_REAL, u.transition.length),
    F("thickness", OG_F_REAL, u.transition.thickness),
    F("shape", OG_F_SHAPE, u.transition.shape),
    F("shapeclipped", OG_F_BOOL, u.transition.clipped),
    F("shapeparameter", OG_F_REAL, u.transition.shape_parameter),
    F("filled", OG_F_BOOL, u.transition.filled),
    FX("foreradius", OG_F_AUTO, u.transition.fore_radius, u.transition.fore_radius_auto),
    FX("aftradius", OG_F_AUTO, u.transition.aft_radius, u.transition.aft_radius_auto),
    SHOULDER("fore", fore_shoulder),
    SHOULDER("aft", aft_shoulder),
    END,
};

static const og_field tube_fields[] = {
    F("length", OG_F_REAL, u.body_tube.length),
    F("thickness", OG_F_REAL, u.body_tube.thickness),
    FX("radius", OG_F_AUTO, u.body_tube.outer_radius, u.body_tube.radius_auto),
    F("filled", OG_F_BOOL, u.body_tube.filled),
    END,
};

#define FIN_COMMON                                                                       \
    F("fincount", OG_F_U8, u.fins.count),                                               \
    F("instancecount", OG_F_U8, u.fins.count),                                          \
    F("rotation", OG_F_DEG, u.fins.rotation),                                           \
    F("thickness", OG_F_REAL, u.fins.thickness),                                        \
    F("crosssection", OG_F_SECTION, u.fins.cross_section),                              \
    F("cant", OG_F_DEG, u.fins.cant),                                                   \
    F("filletradius", OG_F_REAL, u.fins.fillet_radius),                                 \
    F("tabheight", OG_F_REAL, u.fins.tab_height),                                       \
    F("tablength", OG_F_REAL, u.fins.tab_length)

static const og_field trapezoid_fields[] = {
    FIN_COMMON,
    F("rootchord", OG_F_REAL, u.fins.root_chord),
    F("tipchord", OG_F_REAL, u.fins.tip_chord),
    F("sweeplength", OG_F_REAL, u.fins.sweep_length),
    F("height", OG_F_REAL, u.fins.height),
    END,
};

static const og_field elliptical_fields[] = {
    FIN_COMMON,
    F("rootchord", OG_F_REAL, u.fins.root_chord),
    F("height", OG_F_REAL, u.fins.height),
    END,
};

static const og_field freeform_fields[] = {
    FIN_COMMON,
    END,
};

static const og_field tubefin_fields[] = {
    F("fincount", OG_F_INT, u.tube_fins.count),
    F("instancecount", OG_F_INT, u.tube_fins.count),
    F("rotation", OG_F_DEG, u.tube_fins.rotation),
    FX("radius", OG_F_AUTO, u.tube_fins.outer_radius, u.tube_fins.radius_auto),
    F("length", OG_F_REAL, u.tube_fins.length),
    F("thickness", OG_F_REAL, u.tube_fins.thickness),
    END,
};

static const og_field lug_fields[] = {
    F("radius", OG_F_REAL, u.launch_lug.outer_radius),
    F("length", OG_F_REAL, u.launch_lug.length),
    F("thickness", OG_F_REAL, u.launch_lug.thickness),
    F("instancecount", OG_F_INT, u.launch_lug.instances),
    F("instanceseparation", OG_F_REAL, u.launch_lug.separation),
    F("radialdirection", OG_F_DEG, u.launch_lug.angle),
    END,
};

static const og_field button_fields[] = {
    F("outerdiameter", OG_F_REAL, u.rail_button.outer_diameter),
    F("innerdiameter", OG_F_REAL, u.rail_button.inner_diameter),
    F("height", OG_F_REAL, u.rail_button.height),
    F("baseheight", OG_F_REAL, u.rail_button.base_height),
    F("flangeheight", OG_F_REAL, u.rail_button.flange_height),
    F("screwheight", OG_F_REAL, u.rail_button.screw_height),
    F("instancecount", OG_F_INT, u.rail_button.instances),
    F("instanceseparation", OG_F_REAL, u.rail_button.separation),
    F("angleoffset", OG_F_DEG, u.rail_button.angle),
    END,
};

static const og_field innertube_fields[] = {
    F("length", OG_F_REAL, u.ring.length),
    F("outerradius", OG_F_REAL, u.ring.outer_radius),
    F("thickness", OG_F_REAL, u.ring.thickness),
    F("radialposition", OG_F_REAL, u.ring.radial_position),
    F("radialdirection", OG_F_DEG, u.ring.radial_direction),
    F("clusterconfiguration", OG_F_CLUSTER, u.ring.cluster),
    F("clusterscale", OG_F_REAL, u.ring.cluster_scale),
    F("clusterrotation", OG_F_DEG, u.ring.cluster_rotation),
    END,
};

static const og_field coupler_fields[] = {
    F("length", OG_F_REAL, u.ring.length),
    FX("outerradius", OG_F_AUTO, u.ring.outer_radius, u.ring.outer_auto),
    F("thickness", OG_F_REAL, u.ring.thickness),
    F("radialposition", OG_F_REAL, u.ring.radial_position),
    F("radialdirection", OG_F_DEG, u.ring.radial_direction),
    END,
};

static const og_field ring_fields[] = {
    F("length", OG_F_REAL, u.ring.length),
    FX("outerradius", OG_F_AUTO, u.ring.outer_radius, u.ring.outer_auto),
    FX("innerradius", OG_F_AUTO, u.ring.inner_radius, u.ring.inner_auto),
    F("instancecount", OG_F_INT, u.ring.instances),
    F("instanceseparation", OG_F_REAL, u.ring.separation),
    F("radialposition", OG_F_REAL, u.ring.radial_position),
    F("radialdirection", OG_F_DEG, u.ring.radial_direction),
    END,
};

static const og_field bulkhead_fields[] = {
    F("length", OG_F_REAL, u.ring.length),
    FX("outerradius", OG_F_AUTO, u.ring.outer_radius, u.ring.outer_auto),
    F("instancecount", OG_F_INT, u.ring.instances),
    F("instanceseparation", OG_F_REAL, u.ring.separation),
    F("radialposition", OG_F_REAL, u.ring.radial_position),
    F("radialdirection", OG_F_DEG, u.ring.radial_direction),
    END,
};

static const og_field block_fields[] = {
    F("length", OG_F_REAL, u.ring.length),
    FX("outerradius", OG_F_AUTO, u.ring.outer_radius, u.ring.outer_auto),
    F("thickness", OG_F_REAL, u.ring.thickness),
    F("radialposition", OG_F_REAL, u.ring.radial_position),
    F("radialdirection", OG_F_DEG, u.ring.radial_direction),
    END,
};

#define PACKED(member)                                                                   \
    F("packedlength", OG_F_REAL, u.member.packed.length),                               \
    F("packedradius", OG_F_REAL, u.member.packed.radius),                               \
    F("radialposition", OG_F_REAL, u.member.packed.radial_position),                    \
    F("radialdirection", OG_F_DEG, u.member.packed.radial_direction)

static const og_field mass_fields[] = {
    PACKED(mass),
    F("mass", OG_F_REAL, u.mass.mass),
    F("masscomponenttype", OG_F_MASSTYPE, u.mass.type),
    END,
};

static const og_field cord_fields[] = {
    PACKED(shock_cord),
    F("cordlength", OG_F_REAL, u.shock_cord.cord_length),
    END,
};

static const og_field chute_fields[] = {
    PACKED(parachute),
    FX("cd", OG_F_CD, u.parachute.cd, u.parachute.cd_auto),
    F("deployevent", OG_F_EVENT, u.parachute.deploy.event),
    F("deployaltitude", OG_F_REAL, u.parachute.deploy.altitude),
    F("deploydelay", OG_F_REAL, u.parachute.deploy.delay),
    F("diameter", OG_F_REAL, u.parachute.diameter),
    F("spillholediameter", OG_F_REAL, u.parachute.spill_hole_diameter),
    F("linecount", OG_F_U8, u.parachute.line_count),
    F("linelength", OG_F_REAL, u.parachute.line_length),
    END,
};

static const og_field streamer_fields[] = {
    PACKED(streamer),
    FX("cd", OG_F_CD, u.streamer.cd, u.streamer.cd_auto),
    F("deployevent", OG_F_EVENT, u.streamer.deploy.event),
    F("deployaltitude", OG_F_REAL, u.streamer.deploy.altitude),
    F("deploydelay", OG_F_REAL, u.streamer.deploy.delay),
    F("striplength", OG_F_REAL, u.streamer.strip_length),
    F("stripwidth", OG_F_REAL, u.streamer.strip_width),
    END,
};

static const og_field no_fields[] = { END };

const og_field *og_ork_fields(og_kind kind, int common)
{
    if (common)
        return common_fields;
    switch (kind) {
    case OG_KIND_STAGE: return stage_fields;
    case OG_KIND_NOSE_CONE: return nose_fields;
    case OG_KIND_TRANSITION: return transition_fields;
    case OG_KIND_BODY_TUBE: return tube_fields;
    case OG_KIND_TRAPEZOID_FINS: return trapezoid_fields;
    case OG_KIND_ELLIPTICAL_FINS: return elliptical_fields;
    case OG_KIND_FREEFORM_FINS: return freeform_fields;
    case OG_KIND_TUBE_FINS: return tubefin_fields;
    case OG_KIND_LAUNCH_LUG: return lug_fields;
    case OG_KIND_RAIL_BUTTON: return button_fields;
    case OG_KIND_INNER_TUBE: return innertube_fields;
    case OG_KIND_TUBE_COUPLER: return coupler_fields;
    case OG_KIND_CENTERING_RING: return ring_fields;
    case OG_KIND_BULKHEAD: return bulkhead_fields;
    case OG_KIND_ENGINE_BLOCK: return block_fields;
    case OG_KIND_MASS: return mass_fields;
    case OG_KIND_SHOCK_CORD: return cord_fields;
    case OG_KIND_PARACHUTE: return chute_fields;
    case OG_KIND_STREAMER: return streamer_fields;
    default: return no_fields;
    }
}

void og_ork_format_real(char *buf, size_t size, double v)
{
    int prec;
    if (!isfinite(v)) {
        snprintf(buf, size, "%s", v != v ? "NaN" : v > 0 ? "Infinity" : "-Infinity");
        return;
    }
    /* the fewest decimals that read back as the same double, in plain notation where that is short */
    if (v != 0 && fabs(v) >= 1e-4 && fabs(v) < 1e15) {
        for (prec = 0; prec <= 20; prec++) {
            snprintf(buf, size, "%.*f", prec, v);
            if (strtod(buf, NULL) == v)
                break;
        }
        if (prec <= 20 && strlen(buf) <= 24) {
            if (!strchr(buf, '.') && strlen(buf) + 2 < size)
                strcat(buf, ".0");
            return;
        }
    }
    for (prec = 1; prec <= 17; prec++) {
        snprintf(buf, size, "%.*g", prec, v);
        if (strtod(buf, NULL) == v)
            break;
    }
    /* OpenRocket writes reals with a decimal point */
    if (!strpbrk(buf, ".eEn") && strlen(buf) + 2 < size)
        strcat(buf, ".0");
}

const char *og_ork_shape_name(og_shape s)
{
    static const char *const n[] = { "conical", "ogive", "ellipsoid", "power", "parabolic", "haack" };
    return (unsigned)s < OG_SHAPE_COUNT ? n[s] : "conical";
}

const char *og_ork_event_name(og_event_kind e)
{
    switch (e) {
    case OG_EVENT_NEVER: return "never";
    case OG_EVENT_LAUNCH: return "launch";
    case OG_EVENT_IGNITION: return "ignition";
    case OG_EVENT_UPPER_IGNITION: return "upperignition";
    case OG_EVENT_BURNOUT: return "burnout";
    case OG_EVENT_EJECTION: return "ejection";
    case OG_EVENT_APOGEE: return "apogee";
    case OG_EVENT_ALTITUDE: return "altitude";
    case OG_EVENT_AUTOMATIC: return "automatic";
    case OG_EVENT_TIMER: return "timer";
    case OG_EVENT_SEPARATION: return "stageseparation";
    case OG_EVENT_LOWER_SEPARATION: return "lowerstageseparation";
    }
    return "never";
}

const char *og_ork_section_name(og_cross_section s)
{
    return s == OG_SECTION_ROUNDED ? "rounded" : s == OG_SECTION_AIRFOIL ? "airfoil" : "square";
}

const char *og_ork_cluster_name(og_cluster c)
{
    static const char *const n[] = { "single", "double", "3-row", "3-ring", "4-row", "4-ring",
                                     "5-ring", "6-row", "6-ring", "7-ring", "8-ring", "9-square" };
    return (unsigned)c < OG_CLUSTER_COUNT ? n[c] : "single";
}

const char *og_ork_finish_name(og_finish f)
{
    static const char *const n[] = { "normal", "rough", "unfinished", "smooth", "polished" };
    return (unsigned)f < OG_FINISH_COUNT ? n[f] : "normal";
}

const char *og_ork_masstype_name(og_mass_type t)
{
    static const char *const n[] = { "masscomponent", "altimeter", "flightcomputer", "deploymentcharge",
                                     "tracker", "payload", "recoveryhardware", "battery" };
    return (unsigned)t <= OG_MASS_BATTERY ? n[t] : "masscomponent";
}

const char *og_ork_axial_name(og_axial_method m)
{
    switch (m) {
    case OG_AXIAL_TOP: return "top";
    case OG_AXIAL_MIDDLE: return "middle";
    case OG_AXIAL_BOTTOM: return "bottom";
    case OG_AXIAL_ABSOLUTE: return "absolute";
    case OG_AXIAL_AFTER: break;
    }
    return "after";
}

void *og_ork_c_locale_begin(void)
{
    static locale_t c_locale;
    if (!c_locale)
        c_locale = newlocale(LC_ALL_MASK, "C", (locale_t)0);
    return c_locale ? (void *)uselocale(c_locale) : NULL;
}

void og_ork_c_locale_end(void *previous)
{
    if (previous)
        uselocale((locale_t)previous);
}

int og_ork_is_el(xmlNodePtr n, const char *name)
{
    return n && n->type == XML_ELEMENT_NODE && !strcmp((const char *)n->name, name);
}

xmlNodePtr og_ork_child(xmlNodePtr n, const char *name)
{
    xmlNodePtr c;
    for (c = n ? n->children : NULL; c; c = c->next)
        if (og_ork_is_el(c, name))
            return c;
    return NULL;
}

/* ==== text: UTF-8 and the characters XML allows ==================================================== */

/* Bytes of the XML character (UTF-8: no overlong form, no surrogate, nothing past U+10FFFF; XML 1.0:
 * no C0 control but tab, line feed and return, no U+FFFE or U+FFFF) at s, or 0 if there is none. */
static size_t xml_char(const unsigned char *s)
{
    unsigned long cp;
    size_t n, i;
    if (s[0] < 0x80)
        return s[0] >= 0x20 || s[0] == '\t' || s[0] == '\n' || s[0] == '\r' ? 1 : 0;
    if (s[0] >= 0xC2 && s[0] <= 0xDF) {
        n = 2;
        cp = s[0] & 0x1Fu;
    } else if (s[0] >= 0xE0 && s[0] <= 0xEF) {
        n = 3;
        cp = s[0] & 0x0Fu;
    } else if (s[0] >= 0xF0 && s[0] <= 0xF4) {
        n = 4;
        cp = s[0] & 0x07u;
    } else {
        return 0;
    }
    for (i = 1; i < n; i++) {
        if ((s[i] & 0xC0) != 0x80) /* also stops at the NUL */
            return 0;
        cp = cp << 6 | (s[i] & 0x3Fu);
    }
    if ((n == 3 && cp < 0x800) || (n == 4 && (cp < 0x10000 || cp > 0x10FFFF)) || (cp >= 0xD800 && cp <= 0xDFFF) ||
        cp == 0xFFFE || cp == 0xFFFF)
        return 0;
    return n;
}

const char *og_ork_xml_text(const char *in, char *buf, size_t size)
{
    const unsigned char *p = (const unsigned char *)in;
    size_t len = 0;
    while (*p) {
        size_t n = xml_char(p);
        if (!n)
            break;
        p += n;
    }
    if (!*p)
        return in; /* the usual case: nothing to change */
    for (p = (const unsigned char *)in; *p;) {
        size_t n = xml_char(p);
        const unsigned char *from = p;
        static const unsigned char replacement[3] = { 0xEF, 0xBF, 0xBD }; /* U+FFFD */
        if (!n) {
            from = replacement;
            n = 3;
            p++;
        } else {
            p += n;
        }
        if (len + n + 1 > size)
            break;
        memcpy(buf + len, from, n);
        len += n;
    }
    buf[len] = 0;
    return buf;
}

char *og_ork_clean_text(const char *src)
{
    size_t n = src ? strlen(src) + 1 : 1;
    char *s = malloc(n);
    if (s)
        og_ork_copy_text(s, n, src);
    return s;
}

void og_ork_copy_text(char *dst, size_t size, const char *src)
{
    const unsigned char *p = (const unsigned char *)src;
    size_t len = 0;
    if (!size)
        return;
    while (p && *p) {
        size_t n = xml_char(p);
        if (!n) {
            p++; /* the tail of a character cut short, or a byte that is none: dropped */
            continue;
        }
        if (len + n + 1 > size)
            break; /* never half a character */
        memcpy(dst + len, p, n);
        len += n;
        p += n;
    }
    dst[len] = 0;
}
