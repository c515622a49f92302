/* Aerodynamics, compile step: everything that depends only on the geometry (chapter 3), computed once
 * into the parts (og_aero_parts) and one or more stacks of stages (og_aero_stack). The evaluation is in
 * aero-forces.c, the nose-cone drag models in aero-drag.c. */
#include "num-priv.h"
#include <math.h>
#include <string.h>
#include "aero-priv.h"
#include "geometry-priv.h"

#define STEP_EPS 1e-6   /* m: radii closer than this join smoothly */
#define GAP_EPS 1e-4    /* m: an axial gap between body components larger than this is a discontinuity */
#define SHORT_LEN 1e-3  /* m: a transition shorter than this is a step (base or stagnation drag) */
#define KINK (30.0 * OG_PI / 180.0) /* joint angle beyond which the body is "not smooth" */

/* ==== warnings ====================================================================================== */

const char *og_aero_warning_str(uint32_t bit)
{
    switch (bit) {
    case OG_AERO_WARN_LARGE_AOA:
        return "large angle of attack: the normal force and drag estimates hold for small angles";
    case OG_AERO_WARN_DISCONTINUITY: return "discontinuity in the body diameter or a gap along the body";
    case OG_AERO_WARN_NOT_SMOOTH: return "the body profile is not smooth (a joint turns by more than 30 degrees)";
    case OG_AERO_WARN_TRANSITION_SPEED:
        return "shoulder or boattail pressure drag is estimated from subsonic data above its range";
    case OG_AERO_WARN_SUPERSONIC_BODY:
        return "body normal force and CP are taken as subsonic at supersonic speed";
    case OG_AERO_WARN_JAGGED_FIN: return "jagged-edged fin: its CP and normal force may be inaccurate";
    case OG_AERO_WARN_FINS_ON_TRANSITION: return "fins on a nose cone or transition may not be modeled accurately";
    case OG_AERO_WARN_THICK_FIN: return "thick fins may not be modeled accurately";
    case OG_AERO_WARN_MANY_FINS: return "more than 8 parallel fins: fin-fin interference is a guess";
    case OG_AERO_WARN_BLUNT_NOSE: return "extremely blunt nose cone (shorter than half its diameter)";
    case OG_AERO_WARN_MACH_RANGE: return "Mach number above the valid range of the drag tables (5)";
    case OG_AERO_WARN_TUBE_FINS: return "tube fins are an approximation beyond the documented methods";
    default: break;
    }
    return "";
}

/* ==== helpers ======================================================================================= */

static og_status full(og_error *err, const char *what, const char *limit, int n, uint16_t component)
{
    og_error_set(err, OG_ERR_FULL, "the design has more %s than %s (%d)", what, limit, n);
    if (err)
        err->component = component;
    return OG_ERR_FULL;
}

static og_aero_body *new_body(og_aero_parts *P, uint16_t component, og_error *err)
{
    og_aero_body *p;
    if (P->body_count >= OG_MAX_AERO_BODIES) {
        (void)full(err, "body components", "OG_MAX_AERO_BODIES", OG_MAX_AERO_BODIES, component);
        return NULL;
    }
    p = &P->bodies[P->body_count++];
    memset(p, 0, sizeof *p);
    p->component = component;
    p->table = -1;
    return p;
}

static og_aero_fin *new_fin(og_aero_parts *P, og_aero_part_type type, uint16_t component, og_error *err)
{
    og_aero_fin *p;
    if (P->fin_count >= OG_MAX_AERO_FINS) {
        (void)full(err, "fin and tube-fin sets", "OG_MAX_AERO_FINS", OG_MAX_AERO_FINS, component);
        return NULL;
    }
    p = &P->fins[P->fin_count++];
    memset(p, 0, sizeof *p);
    p->type = (uint8_t)type;
    p->component = component;
    p->or_lead = 1;
    return p;
}

/* eq. 3.54: fin-fin interference of N_tot parallel fins */
static og_num interference_factor(int n)
{
    switch (n) {
    case 5: return 0.948;
    case 6: return 0.913;
    case 7: return 0.854;
    case 8: return 0.810;
    default: break;
    }
    return n > 8 ? 0.75 : 1.0;
}

/* eqs. 3.35-3.36: the CP along the MAC, f(M) above Mach 2 and the fifth-order polynomial from Mach 0.5
 * (p = 0.25, p' = 0) to Mach 2 (p = f, p' = f', p'' = p''' = 0). Written in h = M - 2 the last two
 * conditions leave p = f(2) + f'(2) h + a4 h^4 + a5 h^5, and the two at h = -1.5 fix a4 and a5.
 * Eq. 3.35 has a pole at R beta = 1/2 and falls below the quarter chord for R beta < 0.67; it is an
 * empirical fit for ordinary aspect ratios, so R beta is not taken below 1 (f = 0.33 there). */
static void cp_polynomial(og_aero_fin *p, og_num ar)
{
    og_num beta = og_sqrt(3.0), x = ar * beta, f2, f2d, h = -1.5, e1, e2, a4, a5;
    if (x > 1.0) {
        f2 = (x - 0.67) / (2.0 * x - 1.0);
        f2d = 0.34 / ((2.0 * x - 1.0) * (2.0 * x - 1.0)) * ar * 2.0 / beta; /* df/dx dx/dM, dbeta/dM = M/beta */
    } else {
        f2 = 0.33;
        f2d = 0.0;
    }
    e1 = 0.25 - f2 - f2d * h;                   /* a4 h^4 + a5 h^5 */
    e2 = -f2d;                                  /* 4 a4 h^3 + 5 a5 h^4 */
    a5 = (e2 - 4.0 * e1 / h) / (h * h * h * h);
    a4 = (e1 - a5 * h * h * h * h * h) / (h * h * h * h);
    p->aspect_ratio = (og_real)ar;
    p->cp_f2 = (og_real)f2;
    p->cp_f2d = (og_real)f2d;
    p->cp_a4 = (og_real)a4;
    p->cp_a5 = (og_real)a5;
}

/* ==== body components =============================================================================== */

typedef struct body_info {
    uint16_t index;
    og_num x, len, r0, r1;     /* fore end, length, fore and aft radius */
    og_num slope0, slope1;     /* dr/dx at the fore and aft ends */
} body_info;

/* A body component's shape: volume, planform area and centroid (from its fore end) and wetted area, and
 * whether it has a profile (nose cone, transition of some length). Fills b's position and slopes. */
typedef struct body_shape {
    og_num vol, plan_area, plan_cx, wet_area;
    og_num r99;                /* radius at 99 % of the length (OG_DRAG_OPENROCKET's joint angle) */
    int profiled;
} body_shape;

static og_status body_geometry(const og_rocket *r, const og_layout *lay, body_info *b, body_shape *sh, og_error *err)
{
    const og_component *c = &r->components[b->index];
    const og_placement *pl = &lay->at[b->index];
    og_num L = pl->length, r0 = pl->fore_radius, r1 = pl->aft_radius;
    og_num a1 = OG_PI * r1 * r1;
    og_profile prof;

    b->x = pl->x;
    b->len = L;
    b->r0 = r0;
    b->r1 = r1;
    b->slope0 = b->slope1 = 0.0;
    sh->profiled = 0;
    if (c->kind != OG_KIND_BODY_TUBE && L > 0.0) {
        og_body_props bp;
        og_status st = og_layout_profile(r, lay, b->index, &prof);
        if (st != OG_OK) {
            og_error_set(err, st, "component '%s': its profile cannot be built", og_rocket_text(r, c->name));
            if (err)
                err->component = b->index;
            return st;
        }
        sh->profiled = 1;
        og_profile_integrate(&prof, 0, 1, &bp);
        sh->vol = bp.full_volume;
        sh->plan_area = bp.planform_area;
        sh->plan_cx = bp.planform_cx;
        sh->wet_area = bp.wetted_area;
        b->slope0 = og_profile_slope(&prof, 0);
        b->slope1 = og_profile_slope(&prof, pl->length);
#if OG_WITH_OPENROCKET_DRAG
        sh->r99 = og_profile_radius(&prof, (og_real)(0.99 * L));
#endif
    } else {
        sh->vol = a1 * L;
        sh->plan_area = 2.0 * r1 * L;
        sh->plan_cx = 0.5 * L;
        sh->wet_area = 2.0 * OG_PI * r1 * L;
    }
    return OG_OK;
}

static og_status add_body(og_aero_parts *P, const og_rocket *r, const og_layout *lay, body_info *b, og_num aref,
                          og_num *wet, og_error *err)
{
    const og_component *c = &r->components[b->index];
    og_aero_body *p = new_body(P, b->index, err);
    og_num L, r0, r1, a0, a1;
    body_shape sh;
    og_status st;

    if (!p)
        return OG_ERR_FULL;
    if ((st = body_geometry(r, lay, b, &sh, err)) != OG_OK)
        return st;
    L = b->len;
    r0 = b->r0;
    r1 = b->r1;
    a0 = OG_PI * r0 * r0;
    a1 = OG_PI * r1 * r1;
    p->finish = (uint8_t)c->finish;
    *wet = sh.wet_area;

    /* eqs. 3.19, 3.25, 3.28: CNa = 2 (A(l) - A(0)) / A_ref og_sin(a)/a at X = (l A(l) - V) / (A(l) - A(0));
     * a nose cone or transition of no length is a disc, a tube of its larger radius (OpenRocket's
     * SymmetricComponentCalc): no normal force */
    if (L > 0 && og_fabs(a1 - a0) > 1e-12 * (a0 + a1)) {
        p->cna0 = (og_real)(2.0 * (a1 - a0) / aref);
        p->cp0 = (og_real)(b->x + (L * a1 - sh.vol) / (a1 - a0));
    } else {
        p->cna0 = 0;
        p->cp0 = (og_real)(b->x + 0.5 * L);
    }
    /* eqs. 3.26-3.27: body lift K A_plan / A_ref sin^2(a), at the planform centroid */
    p->lift = (og_real)(AERO_BODY_LIFT_K * sh.plan_area / aref);
    p->lift_x = (og_real)(b->x + sh.plan_cx);

    /* pressure drag of the component's own shape (3.4.3); steps between components come later */
    if (sh.profiled && L >= SHORT_LEN && r1 > r0 + STEP_EPS) {
        /* nose cone or shoulder: eqs. 3.86-3.87 and Appendix B on the frontal area, a curve per Mach
         * (tabulated, summed, in each stack) */
        og_num fineness = L / (2.0 * (r1 - r0));
        og_num sin_phi = b->slope1 / og_sqrt(1.0 + b->slope1 * b->slope1); /* joint angle at the aft end */
        og_aero_table *t;
        if (sin_phi < 0.0)
            sin_phi = 0.0;
        if (P->table_count >= OG_MAX_AERO_TABLES)
            return full(err, "nose cones and shoulders", "OG_MAX_AERO_TABLES", OG_MAX_AERO_TABLES, b->index);
        t = &P->tables[P->table_count];
        t->fineness = (og_real)fineness;
        t->sin_phi = (og_real)sin_phi;
        t->parameter = c->u.transition.shape_parameter;
        t->shape = (uint8_t)c->u.transition.shape;
#if OG_WITH_OPENROCKET_DRAG
        /* OpenRocket's joint angle: the chord over the last 1 % of the length, none for a tangent ogive */
        if (t->shape != OG_SHAPE_OGIVE || t->parameter != 1)
            t->or_sin_phi = (og_real)((r1 - sh.r99) / og_sqrt((r1 - sh.r99) * (r1 - sh.r99) + 1e-4 * L * L));
#endif
        p->table = (int8_t)P->table_count++;
        p->table_area = (og_real)((a1 - a0) / aref);
        p->shape = c->kind == OG_KIND_TRANSITION ? 1 : 0;
        if (c->kind == OG_KIND_NOSE_CONE && L < r1)
            p->warnings |= OG_AERO_WARN_BLUNT_NOSE;
    } else if (sh.profiled && L >= SHORT_LEN && r0 > r1 + STEP_EPS) {
        /* boattail, eq. 3.88: base drag of the annulus it replaces, fading out as l / (d1 - d2) goes
         * from 1 to 3 */
        og_num gamma = L / (2.0 * (r0 - r1)), f;
        f = gamma <= 1.0 ? 1.0 : gamma >= 3.0 ? 0.0 : (3.0 - gamma) / 2.0;
        p->base_area = (og_real)(f * (a0 - a1) / aref);
        p->shape = 2;
    } else if (c->kind != OG_KIND_BODY_TUBE && L < SHORT_LEN) {
        /* a transition too short to have a shape: a step (as OpenRocket 1.0 treats it) */
        if (r1 > r0)
            p->stag_area = (og_real)((a1 - a0) / aref);
        else
            p->base_drag_area = (og_real)((a0 - a1) / aref);
    }
    return OG_OK;
}

/* ==== fins ========================================================================================== */

/* Parallel fins that interfere with a fin set (eq. 3.54): fin sets on the same body component whose
 * roots overlap it by more than 5 mm (OpenRocket 1.0's rule); a root shorter than 7 mm counts alone. */
static int parallel_fins(const og_rocket *r, const og_layout *lay, uint16_t k)
{
    const og_component *c = &r->components[k];
    og_num lead = lay->at[k].x, trail = lead + lay->at[k].length;
    uint16_t q;
    int n = 0;
    if (trail - lead < 0.007)
        return c->u.fins.count;
    for (q = r->components[c->parent].first_child; q != OG_NONE; q = r->components[q].next_sibling) {
        const og_component *o = &r->components[q];
        og_num a, b;
        if (!OG_KIND_IS_PLANAR_FINS(o->kind))
            continue;
        a = lay->at[q].x;
        b = a + lay->at[q].length;
        if (a < trail - 0.005 && b > lead + 0.005)
            n += o->u.fins.count;
    }
    return n < c->u.fins.count ? c->u.fins.count : n;
}

static og_status add_fins(og_aero_parts *P, const og_rocket *r, const og_layout *lay, uint16_t k, og_num aref,
                          og_num dref, og_error *err)
{
    const og_component *c = &r->components[k];
    const og_fins *f = &c->u.fins;
    const og_placement *pl = &lay->at[k];
    og_fin_geometry g;
    og_aero_fin *p;
    og_real interference, body_factor;
    og_num s, A, rt, N, cosg, q2, sub_k, gsub, t, front, cosl2, M0, M1, M2, M3, M4, S2, S3, S4;
    int ntot, inst;

    /* the validator has taken the outline: one that fails here has no area or no span, and such
     * fins have no forces and no drag, as in OpenRocket (docs/acceptance.md) */
    if (og_fin_geometry_placed(r, lay, k, &g) != OG_OK)
        return OG_OK;
    p = new_fin(P, OG_AERO_PART_FINS, k, err);
    if (!p)
        return OG_ERR_FULL;
    s = g.span;
    A = g.area;
    rt = pl->body_radius;
    /* on pods and boosters every fin of every copy counts (spec 5.1): the set's fins times the copies,
     * the first copy's turn added to its rotation; roll about the pod's own axis (rt its tube's) */
    inst = og_layout_instance_count(r, k);
    N = (og_num)f->count * (og_num)inst;
    t = f->thickness;
    p->finish = (uint8_t)c->finish;
    p->count = (uint8_t)(N < 255 ? N : 255);
    p->rotation = f->rotation;
    if (inst > 1 || OG_KIND_IS_PODS(r->components[r->components[c->parent].parent].kind)) {
        og_instance in;
        if (og_layout_instance(r, lay, k, 0, &in) == OG_OK)
            p->rotation = (og_real)(p->rotation + in.angle);
    }
    p->cant = f->cant;
    p->fin_area = (og_real)(A / aref);

    /* eq. 3.40 with the averaged midchord sweep; its value and Mach slope at Mach 0.9 start the
     * transonic quartic */
    cosg = og_cos(g.midchord_sweep);
    q2 = (s * s / (A * cosg)) * (s * s / (A * cosg));
    sub_k = 2.0 * OG_PI * s * s / aref;
    gsub = og_sqrt(1.0 + (1.0 - AERO_CNA_SUBSONIC * AERO_CNA_SUBSONIC) * q2);
    p->sub_k = (og_real)sub_k;
    p->sub_q2 = (og_real)q2;
    p->sub_v = (og_real)(sub_k / (1.0 + gsub));
    p->sub_d = (og_real)(sub_k * AERO_CNA_SUBSONIC * q2 / (gsub * (1.0 + gsub) * (1.0 + gsub)));

    body_factor = (og_real)(1.0 + rt / (s + rt)); /* eq. 3.56 */
    ntot = parallel_fins(r, lay, k);
    interference = (og_real)interference_factor(ntot);
    p->interference = interference * body_factor; /* in og_real, as the evaluation used to multiply them */
    if (ntot > 8)
        p->warnings |= OG_AERO_WARN_MANY_FINS;
    cp_polynomial(p, g.aspect_ratio);
    p->mac_x = (og_real)(pl->x + g.mac_le);
    p->mac_length = g.mac_length;
    p->mid_x = (og_real)(p->mac_x + 0.5 * g.mac_length);

    /* roll: eq. 3.66 arm, and the strip sums of eqs. 3.69-3.72, sum c(xi) xi^n dxi with xi = r_t + y,
     * expanded into the planform's spanwise moments (real area, gaps excluded) */
    p->roll_arm = (og_real)(N * (g.mac_span + rt) / dref);
    M0 = A;
    M1 = g.cy * A;
    M2 = g.iyy;
    M3 = g.iy3;
    M4 = g.iy4;
    S2 = rt * rt * M0 + 2.0 * rt * M1 + M2;
    S3 = rt * rt * rt * M0 + 3.0 * rt * rt * M1 + 3.0 * rt * M2 + M3;
    S4 = rt * rt * rt * rt * M0 + 4.0 * rt * rt * rt * M1 + 6.0 * rt * rt * M2 + 4.0 * rt * M3 + M4;
    p->roll_s2 = (og_real)(N * S2 / (aref * dref));
    p->roll_s3 = (og_real)(N * S3 / (aref * dref));
    p->roll_s4 = (og_real)(N * S4 / (aref * dref));
    p->tip_radius = (og_real)(rt + s);

    /* eq. 3.60: pitch damping, effective fin count at most 4 (a set on pods counted once, as
     * OpenRocket counts it) */
    p->damp = (og_real)(0.6 * (f->count < 4 ? (og_num)f->count : 4.0) * A / (aref * dref));

    /* drag: friction on both sides with the thickness correction (3.85); leading edge (3.89-3.91)
     * and trailing edge (3.92) on the frontal area N t s (3.93) */
    p->friction_area = (og_real)((1.0 + 2.0 * t / g.mac_length) * 2.0 * N * A / aref);
    front = N * t * s / aref;
    cosl2 = og_cos(g.le_sweep) * og_cos(g.le_sweep);
#if OG_WITH_OPENROCKET_DRAG
    if (c->kind == OG_KIND_ELLIPTICAL_FINS && cosl2 > 0.0) {
        /* OpenRocket averages the cosine of the edge strip by strip (48 stations), where its slope
         * runs to infinity at the tip; x_LE = c_r/2 (1 - sqrt(1 - y^2/s^2)) */
        og_num sum = 0.0, prev = 0.0, dy = s / 47.0, cr = f->root_chord;
        int j;
        for (j = 1; j < 48; j++) {
            og_num y = s * (og_num)j / 47.0, u = 1.0 - (y / s) * (y / s);
            og_num x = 0.5 * cr * (1.0 - og_sqrt(u > 0.0 ? u : 0.0));
            sum += dy / og_sqrt((x - prev) * (x - prev) + dy * dy);
            prev = x;
        }
        sum /= 47.0;
        p->or_lead = (og_real)(sum * sum / cosl2);
    } else if (c->kind == OG_KIND_FREEFORM_FINS && cosl2 > 0.0) {
        /* so for an outline: its fore-most crossing at each of the 48 stations (edges that rise less than
         * 0.1 % skipped, as OpenRocket's equals does), the cosine averaged over the 47 strips */
        int n, i, j;
        const og_fin_point *fp = og_rocket_fin_points(r, k, &n);
        og_num lead[48], sum = 0.0, dy = s / 47.0;
        for (j = 0; j < 48; j++)
            lead[j] = 1e30;
        for (i = 1; i < n; i++) {
            og_num x1 = fp[i - 1].x, y1 = fp[i - 1].y, x2 = fp[i].x, y2 = fp[i].y, ab = og_fabs(y2);
            int j1 = (int)(y1 * 1.0001 / s * 47.0), j2 = (int)(y2 * 1.0001 / s * 47.0);
            if (ab < 0.0005 ? og_fabs(y1) < 0.0005 : og_fabs(y1 - y2) < 0.001 * ab)
                continue;
            j1 = j1 < 0 ? 0 : (j1 > 47 ? 47 : j1);
            j2 = j2 < 0 ? 0 : (j2 > 47 ? 47 : j2);
            if (j1 > j2) {
                j = j1;
                j1 = j2;
                j2 = j;
            }
            for (j = j1; j <= j2; j++) {
                og_num y = (og_num)j * dy, x = (y - y2) / (y1 - y2) * x1 + (y1 - y) / (y1 - y2) * x2;
                og_num lo = x1 < x2 ? x1 : x2, hi = x1 < x2 ? x2 : x1;
                x = x < lo ? lo : (x > hi ? hi : x);
                if (x < lead[j])
                    lead[j] = x;
            }
        }
        for (j = 0; j < 48; j++)
            if (lead[j] > 1e29)
                lead[j] = 0.0;
        for (j = 1; j < 48; j++)
            sum += dy / og_sqrt((lead[j] - lead[j - 1]) * (lead[j] - lead[j - 1]) + dy * dy);
        sum /= 47.0;
        p->or_lead = (og_real)(sum * sum / cosl2);
    }
#endif
    if (f->cross_section == OG_SECTION_SQUARE) {
        p->stag_area = (og_real)(front * cosl2);
        p->base_area = (og_real)front;
    } else if (f->cross_section == OG_SECTION_ROUNDED) {
        p->round_area = (og_real)(front * cosl2);
        p->base_area = (og_real)(0.5 * front);
    } else {
        p->round_area = (og_real)(front * cosl2);
    }

    if (g.jagged)
        p->warnings |= OG_AERO_WARN_JAGGED_FIN;
    if (r->components[c->parent].kind != OG_KIND_BODY_TUBE)
        p->warnings |= OG_AERO_WARN_FINS_ON_TRANSITION;
    if (t > 0.5 * rt)
        p->warnings |= OG_AERO_WARN_THICK_FIN;
    return OG_OK;
}

/* Tube fins. Chapter 3 has no method for them; this is OpenRocket 23+'s approximation, the only one
 * the reference designs hold. Each tube is a ring wing (Ribner, "The ring airfoil in nonaxial
 * flow", 1947): CNa = 2 pi^2 r c AR'/(1 + AR') / A_ref with AR = 2 r / c, AR' = 2 AR / pi, r the
 * tube's mean radius and c its length, at the quarter chord with the Mach shift of eq. 3.35 for that
 * aspect ratio; no fin-body interference. Drag: skin friction on the outer surface not hidden between
 * tube and body; pressure drag of the flow through the bore (Darcy-Weisbach with the Swamee-Jain
 * friction factor at the bore's Reynolds number), stagnation and base drag on 0.7 of the wall's
 * frontal annulus and on the interstices between each tube and the body. Roll damping: the ring's
 * lift at the radius of the tube's centre (with the moment arm OpenRocket leaves out). */
static og_status add_tube_fins(og_aero_parts *P, const og_rocket *r, const og_layout *lay, uint16_t k,
                               og_num aref, og_num dref, og_num lref, og_error *err)
{
    const og_component *c = &r->components[k];
    const og_placement *pl = &lay->at[k];
    og_aero_fin *p = new_fin(P, OG_AERO_PART_TUBE_FINS, k, err);
    og_num N = (og_num)c->u.tube_fins.count * (og_num)og_layout_instance_count(r, k), len = pl->length,
           ro = pl->outer_radius;
    og_num ri = pl->inner_radius, rb = pl->body_radius, rm = 0.5 * (ro + ri);
    og_num ar, arp, cna, th1, th2, dd, inter, outer, masked, annulus, arm;

    if (!p)
        return OG_ERR_FULL;
    p->finish = (uint8_t)c->finish;
    p->count = (uint8_t)(N < 255 ? N : 255);
    p->rotation = c->u.tube_fins.rotation;
    p->warnings |= OG_AERO_WARN_TUBE_FINS;
    if (!(ro > 0.0))
        return OG_OK;
    if (len > 0.0) { /* tubes of no length have no normal force, but still their frontal drag (OpenRocket's) */
        ar = 2.0 * rm / len;
        arp = 2.0 * ar / OG_PI;
        cna = 2.0 * OG_PI * OG_PI * rm * len * arp / (1.0 + arp) / aref;
        p->fin_area = (og_real)cna; /* CNa of one tube */
#if OG_WITH_OPENROCKET_DRAG
        /* OG_DRAG_OPENROCKET: OpenRocket's ring is the bore (the inner radius for r and in AR), and a tube
         * under 1 mm of outer radius gives no normal force; kept as the ratio to the mean radius's CNa in
         * the field fins use for their interference (docs/rocksim.md, 8) */
        if (ro >= 0.001 && ri > 0.0) {
            og_num ari = 2.0 * ri / len, arpi = 2.0 * ari / OG_PI;
            p->interference = (og_real)(2.0 * OG_PI * OG_PI * ri * len * arpi / (1.0 + arpi) / aref / cna);
        }
#endif
        cp_polynomial(p, ar);
        p->mac_x = pl->x;
        p->mac_length = pl->length;
        p->mid_x = (og_real)(pl->x + 0.5 * len);
        arm = rb + ro;
        p->roll_s2 = (og_real)(N * cna * arm * arm / dref); /* x (omega / v) */
        p->tip_radius = (og_real)(rb + 2.0 * ro);
        p->damp = (og_real)(0.6 * (N < 4.0 ? N : 4.0) * 2.0 * ro * len / (aref * dref));
    }

    /* the tube, the body and the two tangent lines between them enclose the interstice */
    dd = og_sqrt((rb + ro) * (rb + ro) - ro * ro);
    th1 = og_acos(ro / (ro + rb));
    th2 = 0.5 * OG_PI - th1;
    inter = dd * ro - ro * ro * th1 - rb * rb * th2;
    if (inter < 0.0)
        inter = 0.0;
    outer = len * 2.0 * (OG_PI - th1) * ro;
    masked = len * 2.0 * th2 * rb;
    p->friction_area = (og_real)(N * (outer - masked) / aref);
    if (ri > 0.0) {
        p->bore_area = (og_real)(N * OG_PI * ri * ri / aref);
        p->bore_ld = (og_real)(len / (2.0 * ri));
        p->bore_log_re = (og_real)og_log(2.0 * ri / lref);
        p->bore_rough = (og_real)(og_finish_roughness(c->finish) / (3.7 * 2.0 * ri));
    }
    annulus = OG_PI * (ro * ro - ri * ri);
    p->stag_area = (og_real)(N * (0.7 * annulus + inter) / aref);
    p->base_area = p->stag_area;
    return OG_OK;
}

/* ==== launch guides ================================================================================= */

/* eqs. 3.95-3.96: a tube beside the body, l/d long; a wire loop at l = 0 */
static og_num lug_drag_area(og_num r_ext, og_num r_int, og_num len)
{
    og_num ld = r_ext > 0.0 ? len / (2.0 * r_ext) : 0.0;
    og_num mul = 1.3 - 0.3 * ld;
    og_num area = OG_PI * r_ext * r_ext - OG_PI * r_int * r_int * (1.0 - ld > 0.0 ? 1.0 - ld : 0.0);
    return (mul > 1.0 ? mul : 1.0) * area;
}

static og_status add_protrusion(og_aero_parts *P, const og_rocket *r, const og_layout *lay, uint16_t k, og_num aref,
                                og_num lref, og_error *err)
{
    const og_component *c = &r->components[k];
    og_aero_protrusion *p;
    og_num a, n;
    if (P->protrusion_count >= OG_MAX_AERO_PROTRUSIONS)
        return full(err, "launch lugs and rail buttons", "OG_MAX_AERO_PROTRUSIONS", OG_MAX_AERO_PROTRUSIONS, k);
    p = &P->protrusions[P->protrusion_count++];
    memset(p, 0, sizeof *p);
    p->component = k;
    if (c->kind == OG_KIND_LAUNCH_LUG) {
        const og_launch_lug *l = &c->u.launch_lug;
        og_num ri = l->outer_radius - l->thickness;
        n = (og_num)(l->instances > 0 ? l->instances : 1) * (og_num)og_layout_instance_count(r, k);
        a = lug_drag_area(l->outer_radius, ri > 0.0 ? ri : 0.0, l->length) * n;
#if OG_WITH_OPENROCKET_DRAG
        /* OG_DRAG_OPENROCKET: an open tube, its bore like a tube fin's (add_tube_fins) */
        p->count = (uint8_t)(n < 255 ? n : 255);
        if (ri > 0.0) {
            p->or_p[0] = (og_real)(n * OG_PI * ri * ri / aref);
            p->or_p[1] = (og_real)(l->length / (2.0 * ri));
            p->or_p[2] = (og_real)og_log(2.0 * ri / lref);
            p->or_p[3] = (og_real)(og_finish_roughness(c->finish) / (3.7 * 2.0 * ri));
        } else
            ri = 0.0;
        p->or_area = (og_real)(n * OG_PI * (l->outer_radius * l->outer_radius - ri * ri) / aref);
#else
        (void)lref;
#endif
    } else {
        /* a rail button as a lug of its frontal area and a length equal to its diameter (3.4.6):
         * base and flange at the outer diameter, the neck between them at the inner one */
        const og_rail_button *b = &c->u.rail_button;
        og_num neck = b->height - b->base_height - b->flange_height;
        og_num front = b->outer_diameter * (b->base_height + b->flange_height) +
                       b->inner_diameter * (neck > 0.0 ? neck : 0.0);
        n = (og_num)(b->instances > 0 ? b->instances : 1) * (og_num)og_layout_instance_count(r, k);
        a = front * n; /* l/d = 1: multiplier 1, no bore */
#if OG_WITH_OPENROCKET_DRAG
        /* OG_DRAG_OPENROCKET: the same frontal area, a cylinder's drag in the boundary layer at each */
        p->button = 1;
        p->count = (uint8_t)(n < 255 ? n : 255);
        p->or_area = (og_real)(a / aref);
        p->or_p[0] = lay->at[k].x;
        p->or_p[1] = b->separation;
        p->or_p[2] = b->height;
#else
        (void)lay;
#endif
    }
    p->parasitic_area = (og_real)(a / aref);
    return OG_OK;
}

/* ==== drag overrides ================================================================================ */

static int in_subtree(const og_rocket *r, uint16_t k, uint16_t root)
{
    while (k != OG_NONE && k != OG_ROOT) {
        if (k == root)
            return 1;
        k = r->components[k].parent;
    }
    return root == OG_ROOT;
}

/* A component's drag override replaces what its part (and with `cd_subcomponents`, its subtree's parts)
 * would compute; the value is carried by its own part, or by the first part below it: the first in the
 * order bodies nose to tail, then fins, tube fins and protrusions depth-first (the parts' order before
 * they were kept in lists by kind). */
typedef struct part_ref {
    uint16_t component;
    uint8_t *overridden;
    og_real *cd_override;
} part_ref;

static int part_order(og_aero_parts *P, const og_rocket *r, part_ref *out)
{
    uint16_t q;
    int n = 0, i;
    for (i = 0; i < P->body_count; i++, n++) {
        out[n].component = P->bodies[i].component;
        out[n].overridden = &P->bodies[i].cd_overridden;
        out[n].cd_override = &P->bodies[i].cd_override;
    }
    for (q = og_rocket_next(r, OG_ROOT, NULL); q != OG_NONE; q = og_rocket_next(r, q, NULL)) {
        for (i = 0; i < P->fin_count; i++)
            if (P->fins[i].component == q) {
                out[n].component = q;
                out[n].overridden = &P->fins[i].cd_overridden;
                out[n++].cd_override = &P->fins[i].cd_override;
            }
        for (i = 0; i < P->protrusion_count; i++)
            if (P->protrusions[i].component == q) {
                out[n].component = q;
                out[n].overridden = &P->protrusions[i].cd_overridden;
                out[n++].cd_override = &P->protrusions[i].cd_override;
            }
    }
    return n;
}

static void apply_overrides(og_aero_parts *P, const og_rocket *r)
{
    part_ref parts[OG_MAX_AERO_BODIES + OG_MAX_AERO_FINS + OG_MAX_AERO_PROTRUSIONS];
    uint16_t k;
    int depth = 0, i, n = -1;
    for (k = og_rocket_next(r, OG_ROOT, &depth); k != OG_NONE; k = og_rocket_next(r, k, &depth)) {
        const og_override *o = &r->components[k].override;
        part_ref *carrier = NULL;
        if (!o->cd_enabled)
            continue;
        if (n < 0)
            n = part_order(P, r, parts);
        for (i = 0; i < n; i++) {
            part_ref *p = &parts[i];
            int mine = p->component == k;
            if (mine || (o->cd_subcomponents && in_subtree(r, p->component, k))) {
                *p->overridden = 1;
                if (mine || !carrier)
                    carrier = p;
            }
        }
        if (carrier)
            *carrier->cd_override = (og_real)(*carrier->cd_override + o->cd);
    }
}

/* ==== the stages' bodies and reference ============================================================== */

/* The body components of the stages first..last nose to tail (the first OG_MAX_AERO_BODIES of them in
 * `bodies`, all of them counted in *count), the body's extent and the reference length. */
static int stage_in(const og_rocket *r, uint16_t k, int first, int last);

typedef struct stack_geometry {
    int count;                 /* body components, also those beyond OG_MAX_AERO_BODIES */
    og_num x0, x1, rmax, dref, aref;
} stack_geometry;

static og_status stack_bodies(const og_rocket *r, const og_layout *lay, int first, int last, body_info *bodies,
                              stack_geometry *g, og_error *err)
{
    uint16_t stages[OG_MAX_STAGES], k;
    int nstages, i, nb = 0;
    og_num rmax = 0, dref, x0 = 0, x1 = 0;

    nstages = og_rocket_stages(r, stages, OG_MAX_STAGES);
    if (nstages < 1)
        return og_error_set(err, OG_ERR_RANGE, "the design has no stage");
    if (first < 0 || last >= nstages || first > last)
        return og_error_set(err, OG_ERR_RANGE, "stages %d..%d do not exist (the design has %d)", first, last, nstages);
    for (i = first; i <= last; i++)
        for (k = r->components[stages[i]].kind == OG_KIND_STAGE ? r->components[stages[i]].first_child : OG_NONE;
             k != OG_NONE; k = r->components[k].next_sibling) /* a parallel stage's are pods (add_pod_bodies) */
            if (OG_KIND_IS_BODY(r->components[k].kind) && nb < OG_MAX_COMPONENTS) {
                const og_placement *pl = &lay->at[k];
                og_num e = pl->x + pl->length;
                if (nb < OG_MAX_AERO_BODIES)
                    bodies[nb].index = k;
                if (nb == 0) {
                    x0 = pl->x;
                    x1 = x0;
                }
                nb++;
                if (pl->fore_radius > rmax)
                    rmax = pl->fore_radius;
                if (pl->aft_radius > rmax)
                    rmax = pl->aft_radius;
                if (e > x1)
                    x1 = e;
            }
    if (nb == 0)
        return og_error_set(err, OG_ERR_RANGE, "the design has no body component");
    /* the pods' and boosters' bodies count too, by their own radius (docs/pods-and-boosters.md 5.3) */
    for (k = og_rocket_next(r, OG_ROOT, NULL); k != OG_NONE; k = og_rocket_next(r, k, NULL))
        if (OG_KIND_IS_BODY(r->components[k].kind) && stage_in(r, k, first, last)) {
            const og_placement *pl = &lay->at[k];
            if (pl->fore_radius > rmax)
                rmax = pl->fore_radius;
            if (pl->aft_radius > rmax)
                rmax = pl->aft_radius;
        }

    /* reference length (og_rocket.reference_type) */
    dref = 2.0 * rmax;
    if (dref < 0.001) /* a body of no diameter: OpenRocket's default reference, 10 mm (docs/acceptance.md) */
        dref = 0.01;
    if (r->reference_type == OG_REFERENCE_CUSTOM && r->custom_reference_length > 0)
        dref = r->custom_reference_length;
    else if (r->reference_type == OG_REFERENCE_NOSECONE) {
        int n = 0;
        for (i = first; i <= last && n >= 0; i++)
            for (k = r->components[stages[i]].first_child; k != OG_NONE; k = r->components[k].next_sibling)
                if (OG_KIND_IS_BODY(r->components[k].kind) && n++ < OG_MAX_COMPONENTS &&
                    r->components[k].kind == OG_KIND_NOSE_CONE) {
                    const og_placement *pl = &lay->at[k];
                    og_num rr = (pl->aft_radius > pl->fore_radius ? pl->aft_radius : pl->fore_radius);
                    if (rr > 0.0)
                        dref = 2.0 * rr;
                    n = -1;
                    break;
                }
    }
    if (!(dref > 0.0) || !(x1 > x0))
        return og_error_set(err, OG_ERR_RANGE, "the body has no length or no diameter");
    g->count = nb;
    g->x0 = x0;
    g->x1 = x1;
    g->rmax = rmax;
    g->dref = dref;
    g->aref = 0.25 * OG_PI * dref * dref;
    return OG_OK;
}

#if OG_WITH_OPENROCKET_DRAG
/* OG_DRAG_OPENROCKET: the fore and aft ends of every aerodynamic part of stages first..last, the pods'
 * and boosters' too (OpenRocket's FlightConfiguration.getLengthAerodynamic, the length its friction's
 * Reynolds number and roughness limit take), widening [*lo, *hi]; and of their body components alone
 * (the fineness of its body-friction correction), widening [*blo, *bhi]. A body or tube fin spans its
 * length; a fin set its outline from the root's fore end (a sweep forward of it or a tip aft of the
 * root), moved aft by its cant (each fin turned about its root's mid-chord: c_r (1 - cos d) / 2); lugs
 * and buttons all their instances. Mass objects and the other inner parts do not count. */
static void or_bounds(const og_rocket *r, const og_layout *lay, int first, int last, og_num *lo, og_num *hi,
                      og_num *blo, og_num *bhi)
{
    uint16_t k;
    for (k = og_rocket_next(r, OG_ROOT, NULL); k != OG_NONE; k = og_rocket_next(r, k, NULL)) {
        const og_component *c = &r->components[k];
        const og_placement *pl = &lay->at[k];
        og_num a = 0.0, b = pl->length;
        if (!stage_in(r, k, first, last))
            continue;
        if (OG_KIND_IS_BODY(c->kind)) {
            if (pl->x < *blo)
                *blo = pl->x;
            if (pl->x + b > *bhi)
                *bhi = pl->x + b;
        } else if (OG_KIND_IS_PLANAR_FINS(c->kind)) {
            const og_fins *f = &c->u.fins;
            og_num sh = 0.5 * b * (1.0 - og_cos(f->cant));
            if (c->kind == OG_KIND_TRAPEZOID_FINS) {
                if (f->sweep_length < a)
                    a = f->sweep_length;
                if (f->sweep_length + f->tip_chord > b)
                    b = f->sweep_length + f->tip_chord;
            } else if (c->kind == OG_KIND_FREEFORM_FINS) {
                int n, i;
                const og_fin_point *fp = og_rocket_fin_points(r, k, &n);
                for (i = 0; i < n; i++) {
                    if (fp[i].x < a)
                        a = fp[i].x;
                    if (fp[i].x > b)
                        b = fp[i].x;
                }
            }
            a += sh;
            b += sh;
        } else if (c->kind == OG_KIND_LAUNCH_LUG || c->kind == OG_KIND_RAIL_BUTTON) {
            int n = c->kind == OG_KIND_LAUNCH_LUG ? c->u.launch_lug.instances : c->u.rail_button.instances;
            og_num sep = c->kind == OG_KIND_LAUNCH_LUG ? c->u.launch_lug.separation : c->u.rail_button.separation;
            if (n > 1)
                b += (og_num)(n - 1) * sep;
        } else if (c->kind != OG_KIND_TUBE_FINS) {
            continue;
        }
        if (pl->x + a < *lo)
            *lo = pl->x + a;
        if (pl->x + b > *hi)
            *hi = pl->x + b;
    }
}
#endif

static int stage_in(const og_rocket *r, uint16_t k, int first, int last)
{
    uint16_t stages[OG_MAX_STAGES], s = og_rocket_stage_of(r, k);
    int n = og_rocket_stages(r, stages, OG_MAX_STAGES), j;
    for (j = first; j <= last && j < n; j++)
        if (stages[j] == s)
            return 1;
    return 0;
}

/* ==== pod sets and parallel stages =================================================================== */

/* The body components of the pod sets and parallel stages of stages first..last, after the chain's,
 * stage by stage (docs/pods-and-boosters.md 5.1, 5.2): each a copy per instance, its normal force, lift,
 * friction and pressure drag times the instances; its own set's chain gives the steps between them,
 * and an off-axis set has nothing before or after it: stagnation on the first one's open front, base
 * drag on the last one's whole aft end. */
static og_status add_pod_bodies(og_aero_parts *P, const og_rocket *r, const og_layout *lay, int first, int last,
                                og_num aref, og_num corr, og_error *err)
{
    uint16_t stages[OG_MAX_STAGES], k;
    int s, n = og_rocket_stages(r, stages, OG_MAX_STAGES);
    for (s = first; s <= last && s < n; s++)
        for (k = og_rocket_next(r, OG_ROOT, NULL); k != OG_NONE; k = og_rocket_next(r, k, NULL)) {
            const og_component *c = &r->components[k];
            uint16_t q, prev = OG_NONE;
            body_info b;
            og_aero_body *p;
            og_num wet, m, pr;
            og_status st;
            int j, last_one = 1;
            if (!OG_KIND_IS_BODY(c->kind) || !OG_KIND_IS_PODS(r->components[c->parent].kind) ||
                og_rocket_stage_of(r, k) != stages[s])
                continue;
            for (q = r->components[c->parent].first_child; q != k; q = r->components[q].next_sibling)
                if (OG_KIND_IS_BODY(r->components[q].kind))
                    prev = q;
            for (q = c->next_sibling; q != OG_NONE; q = r->components[q].next_sibling)
                if (OG_KIND_IS_BODY(r->components[q].kind))
                    last_one = 0;
            b.index = k;
            if ((st = add_body(P, r, lay, &b, aref, &wet, err)) != OG_OK)
                return st;
            p = &P->bodies[P->body_count - 1];
            m = (og_num)og_layout_instance_count(r, k);
            pr = prev != OG_NONE ? lay->at[prev].aft_radius : 0;
            if (b.r0 > pr + STEP_EPS)
                p->stag_area = (og_real)(p->stag_area + OG_PI * (b.r0 * b.r0 - pr * pr) / aref);
            else if (b.r0 < pr - STEP_EPS)
                for (j = 0; j < P->body_count - 1; j++)
                    if (P->bodies[j].component == prev)
                        P->bodies[j].step_area = (og_real)(m * OG_PI * (pr * pr - b.r0 * b.r0) / aref);
            if (last_one)
                p->base_drag_area = (og_real)(p->base_drag_area + OG_PI * b.r1 * b.r1 / aref);
            p->cna0 = (og_real)(p->cna0 * m);
            p->lift = (og_real)(p->lift * m);
            p->friction_area = (og_real)(corr * wet / aref * m);
            p->table_area = (og_real)(p->table_area * m);
            p->stag_area = (og_real)(p->stag_area * m);
            p->base_area = (og_real)(p->base_area * m);
            p->base_drag_area = (og_real)(p->base_drag_area * m);
        }
    return OG_OK;
}

/* ==== the parts ===================================================================================== */

/* Every part of the stages first..last, their values ratios to these stages' reference. */
static og_status compile_parts(og_aero_parts *P, const og_rocket *r, const og_layout *lay, int first, int last,
                               og_error *err)
{
    body_info bodies[OG_MAX_AERO_BODIES];
    og_num wet[OG_MAX_AERO_BODIES];
    stack_geometry g;
    og_num dref, aref, fb, corr, prev_r, prev_end, prev_slope;
    uint16_t k;
    int nb, i, s, depth = 0;
    og_status st;

    memset(P, 0, sizeof *P);
    if ((st = stack_bodies(r, lay, first, last, bodies, &g, err)) != OG_OK)
        return st;
    dref = g.dref;
    aref = g.aref;
    P->reference_length = (og_real)dref;
    P->reference_area = (og_real)aref;
    P->length = (og_real)(g.x1 - g.x0);

    /* body components, then the steps and kinks between them */
    nb = g.count < OG_MAX_AERO_BODIES ? g.count : OG_MAX_AERO_BODIES;
    for (i = 0; i < nb; i++)
        if ((st = add_body(P, r, lay, &bodies[i], aref, &wet[i], err)) != OG_OK)
            return st;
    if (g.count > OG_MAX_AERO_BODIES) {
        /* name the first body that does not fit, as adding it would */
        uint16_t stages[OG_MAX_STAGES], over = OG_NONE;
        int n = 0;
        (void)og_rocket_stages(r, stages, OG_MAX_STAGES);
        for (i = first; i <= last && over == OG_NONE; i++)
            for (k = r->components[stages[i]].first_child; k != OG_NONE; k = r->components[k].next_sibling)
                if (OG_KIND_IS_BODY(r->components[k].kind) && n++ == OG_MAX_AERO_BODIES) {
                    over = k;
                    break;
                }
        return full(err, "body components", "OG_MAX_AERO_BODIES", OG_MAX_AERO_BODIES, over);
    }
    prev_r = 0.0;
    prev_end = g.x0;
    prev_slope = 0.0;
    for (i = 0; i < nb; i++) {
        body_info *b = &bodies[i];
        og_aero_body *p = &P->bodies[i];
        if (i > 0 && b->x > prev_end + GAP_EPS && prev_r > STEP_EPS)
            p->warnings |= OG_AERO_WARN_DISCONTINUITY;
        if (b->r0 > prev_r + STEP_EPS) { /* forward-facing step: stagnation pressure on the annulus */
            p->stag_area = (og_real)(p->stag_area + OG_PI * (b->r0 * b->r0 - prev_r * prev_r) / aref);
            if (i > 0)
                p->warnings |= OG_AERO_WARN_DISCONTINUITY;
        } else if (b->r0 < prev_r - STEP_EPS) { /* aft-facing step: base drag (3.4.5) */
            og_aero_body *pp = &P->bodies[i - 1];
            pp->step_area = (og_real)(OG_PI * (prev_r * prev_r - b->r0 * b->r0) / aref);
            p->warnings |= OG_AERO_WARN_DISCONTINUITY;
        }
        if (i > 0 && og_fabs(og_atan(b->slope0) - og_atan(prev_slope)) > KINK)
            p->warnings |= OG_AERO_WARN_NOT_SMOOTH;
        prev_r = b->r1;
        prev_end = b->x + b->len;
        prev_slope = b->slope1;
    }

    /* eq. 3.85: body wetted area corrected by 1 + 1/(2 f_B), f_B = L / d_max */
    fb = (g.x1 - g.x0) / (2.0 * g.rmax);
    corr = 1.0 + 1.0 / (2.0 * fb);
    P->body_correction = (og_real)corr;
    for (i = 0; i < nb; i++)
        P->bodies[i].friction_area = (og_real)(corr * wet[i] / aref);

    if ((st = add_pod_bodies(P, r, lay, first, last, aref, corr, err)) != OG_OK)
        return st;

    /* fins and protrusions on the included body components, stage by stage (a booster set's come after
     * those of the stage it sits on, which precede it depth-first: a stack takes the first ones) */
    for (s = first; s <= last; s++)
    for (k = og_rocket_next(r, OG_ROOT, &depth); k != OG_NONE; k = og_rocket_next(r, k, &depth)) {
        const og_component *c = &r->components[k];
        if (OG_KIND_IS_BODY(c->kind) || c->kind == OG_KIND_STAGE || c->kind == OG_KIND_ROCKET)
            continue;
        if (!OG_KIND_IS_BODY(r->components[c->parent].kind))
            continue;
        if (!stage_in(r, k, s, s))
            continue;
        if (OG_KIND_IS_PLANAR_FINS(c->kind))
            st = add_fins(P, r, lay, k, aref, dref, err);
        else if (c->kind == OG_KIND_TUBE_FINS)
            st = add_tube_fins(P, r, lay, k, aref, dref, g.x1 - g.x0, err);
        else if (c->kind == OG_KIND_LAUNCH_LUG || c->kind == OG_KIND_RAIL_BUTTON)
            st = add_protrusion(P, r, lay, k, aref, g.x1 - g.x0, err);
        else
            st = OG_OK;
        if (st != OG_OK)
            return st;
    }
    apply_overrides(P, r);
    return OG_OK;
}

/* ==== a stack ======================================================================================= */

/* The stack of the stages first..last from parts compiled for the stages first..L, L >= last: its
 * reference and aft end, its share of the parts and the sums og_aero_compute uses without a breakdown. */
static og_status compile_stack(og_aero_stack *S, const og_aero_parts *P, const og_rocket *r, const og_layout *lay,
                               int first, int last, og_error *err)
{
    body_info bodies[OG_MAX_AERO_BODIES];
    stack_geometry g;
    og_num aref, dref, x0, x1, plan_total = 0, corr, sa, sf;
    og_num cna0 = 0, cna0x = 0, lift = 0, liftx = 0, fr[OG_FINISH_COUNT] = { 0 };
    og_num stag = 0, round = 0, base = 0, based = 0, par = 0, ovr = 0, aft = 0, prev_r;
    uint32_t warn = 0;
    int nb, i, n;
    og_status st;

    memset(S, 0, sizeof *S);
    if ((st = stack_bodies(r, lay, first, last, bodies, &g, err)) != OG_OK)
        return st;
    nb = g.count;
    if (nb > P->body_count)
        return og_error_set(err, OG_ERR_INVALID, "stages %d to %d: the parts were compiled for other stages",
                            first + 1, last + 1);
    for (i = 0; i < nb; i++)
        if (P->bodies[i].component != bodies[i].index)
            return og_error_set(err, OG_ERR_INVALID, "stages %d to %d: the parts were compiled for other stages",
                                first + 1, last + 1);
    dref = g.dref;
    aref = g.aref;
    x0 = g.x0;
    x1 = g.x1;
    S->reference_length = (og_real)dref;
    S->reference_area = (og_real)aref;
    S->x0 = (og_real)x0;
    S->length = (og_real)(x1 - x0);
    for (i = 0; i < OG_FINISH_COUNT; i++) /* eq. 3.80 with the rocket's length */
        S->rough[i] = (og_real)(0.032 * og_pow(og_finish_roughness((og_finish)i) / (x1 - x0), 0.2));

    /* this stack's parts: the bodies above, and the fin sets and protrusions of its stages (which come
     * first in their lists) */
    S->body_count = (uint16_t)nb;
    while (S->fin_count < P->fin_count && stage_in(r, P->fins[S->fin_count].component, first, last))
        S->fin_count++;
    while (S->protrusion_count < P->protrusion_count &&
           stage_in(r, P->protrusions[S->protrusion_count].component, first, last))
        S->protrusion_count++;

    /* the parts' values are ratios to their own reference: scale them to this one */
    sa = P->reference_area / S->reference_area;
    S->scale_area = (og_real)sa;
    S->scale_moment = (og_real)(P->reference_area * P->reference_length /
                                (S->reference_area * S->reference_length));
    corr = 1.0 + 1.0 / (2.0 * ((x1 - x0) / (2.0 * g.rmax))); /* eq. 3.85, as compile_parts has it */
    S->scale_friction = (og_real)(sa * (og_real)corr / P->body_correction);
    sf = S->scale_friction;
#if OG_WITH_OPENROCKET_DRAG
    {
        og_num lo = x0, hi = x1, blo = x0, bhi = x1;
        or_bounds(r, lay, first, last, &lo, &hi, &blo, &bhi);
        S->or_body_friction = (og_real)((1.0 + g.rmax / (2.0 * (bhi - blo + 1e-4))) / corr);
        S->or_re_scale = (og_real)((hi - lo) / (x1 - x0));
    }
#endif
    S->bore_log_shift = (og_real)og_log(P->length / S->length);
    S->scaled = S->scale_area != 1 || S->scale_moment != 1;

    /* the bodies: normal force, drag, the summed pressure-drag table, the aft end; then those of its pod
     * sets and parallel stages, after the chain's in the parts (n counts both) */
    for (i = nb; i < P->body_count; i++)
        if (OG_KIND_IS_PODS(r->components[r->components[P->bodies[i].component].parent].kind))
            break;
    S->pod_first = (uint16_t)i;
    while (i + S->pod_count < P->body_count && stage_in(r, P->bodies[i + S->pod_count].component, first, last))
        S->pod_count++;
    prev_r = 0.0;
    for (n = 0; n < nb + S->pod_count; n++) {
        const og_aero_body *p;
        i = n < nb ? n : S->pod_first + n - nb;
        p = &P->bodies[i];
        if (n < nb) {
            body_shape sh;
            if ((st = body_geometry(r, lay, &bodies[i], &sh, err)) != OG_OK)
                return st;
            plan_total += sh.plan_area;
            prev_r = bodies[i].r1;
        }
        warn |= p->warnings;
        cna0 += p->cna0 * sa;
        cna0x += p->cna0 * sa * p->cp0;
        lift += p->lift * sa;
        liftx += p->lift * sa * p->lift_x;
        if (p->shape == 1)
            S->has_shoulder = 1;
        if (p->shape == 2)
            S->has_boattail = 1;
        if (p->table >= 0)
            S->table_count++;
        if (p->cd_overridden) {
            ovr += p->cd_override;
            continue;
        }
        fr[p->finish < OG_FINISH_COUNT ? p->finish : 0] += p->friction_area * sf;
        stag += p->stag_area * sa;
        base += p->base_area * sa;
        if (n == nb - 1)
            aft += p->base_drag_area * sa + OG_PI * prev_r * prev_r / aref;
        else
            based += (p->base_drag_area + p->step_area) * sa;
        if (p->table >= 0) {
            const og_aero_table *t = &P->tables[p->table];
            og_aero_nose_table_add(S->drag_table, p->table_area * sa, (og_shape)t->shape,
                                   t->parameter, t->fineness, t->sin_phi);
        }
    }
    S->aft_area = (og_real)(OG_PI * prev_r * prev_r / aref);
    S->base_radius = (og_real)prev_r;
    S->body_radius = (og_real)(plan_total / (2.0 * (x1 - x0)));

    /* fins and tube fins: normal force and damping are evaluated per set at each call */
    for (i = 0; i < S->fin_count; i++) {
        const og_aero_fin *p = &P->fins[i];
        warn |= p->warnings;
        if (p->cd_overridden) {
            ovr += p->cd_override;
            continue;
        }
        fr[p->finish < OG_FINISH_COUNT ? p->finish : 0] += p->friction_area * sa;
        stag += p->stag_area * sa;
        round += p->round_area * sa;
        base += p->base_area * sa;
        if (p->bore_area > 0)
            S->has_bores = 1;
    }
    for (i = 0; i < S->protrusion_count; i++) {
        const og_aero_protrusion *p = &P->protrusions[i];
        if (p->cd_overridden)
            ovr += p->cd_override;
        else
            par += p->parasitic_area * sa;
    }
    S->warnings = warn;
    S->sum_cna0 = (og_real)cna0;
    S->sum_cna0_x = (og_real)cna0x;
    S->sum_lift = (og_real)lift;
    S->sum_lift_x = (og_real)liftx;
    for (i = 0; i < OG_FINISH_COUNT; i++) {
        S->sum_friction[i] = (og_real)fr[i];
        if (fr[i] > 0)
            S->finishes[S->finish_count++] = (uint8_t)i;
    }
    S->sum_stag = (og_real)stag;
    S->sum_round = (og_real)round;
    S->sum_base = (og_real)base;
    S->sum_base_drag = (og_real)based;
    S->sum_parasitic = (og_real)par;
    S->sum_override = (og_real)ovr;
    S->aft_base = (og_real)aft;

    /* finite sizes can still give infinite areas and moments (a radius of 1e200 m squared) */
    {
        int f, ok = isfinite(S->reference_area) && isfinite(S->reference_length) && isfinite(S->length) &&
                    isfinite(S->body_radius) && isfinite(S->sum_cna0) && isfinite(S->sum_cna0_x) &&
                    isfinite(S->sum_lift) && isfinite(S->sum_lift_x) && isfinite(S->sum_stag) &&
                    isfinite(S->sum_round) && isfinite(S->sum_base) && isfinite(S->sum_base_drag) &&
                    isfinite(S->sum_parasitic) && isfinite(S->sum_override) && isfinite(S->aft_base);
        for (f = 0; f < OG_FINISH_COUNT; f++)
            ok = ok && isfinite(S->sum_friction[f]);
        if (!ok)
            return og_error_set(err, OG_ERR_RANGE, "stages %d to %d: the aerodynamic model is not finite (sizes "
                                                   "too large for og_real)", first + 1, last + 1);
    }
    return OG_OK;
}

/* ==== entry points ================================================================================== */

og_status og_aero_compile_stages(og_aero_model *m, const og_rocket *r, const og_layout *lay, int first, int last,
                                 og_error *err)
{
    og_status st;
    og_error_clear(err);
    if (!m || !r || !lay)
        return og_error_set(err, OG_ERR_INVALID, "no model, design or layout given");
    memset(m, 0, sizeof *m);
    if ((st = compile_parts(&m->parts, r, lay, first, last, err)) != OG_OK)
        return st;
    return compile_stack(&m->stack, &m->parts, r, lay, first, last, err);
}

og_status og_aero_compile(og_aero_model *m, const og_rocket *r, const og_layout *lay, og_error *err)
{
    uint16_t stages[OG_MAX_STAGES];
    int n;
    if (!r)
        return og_error_set(err, OG_ERR_INVALID, "no design given");
    n = og_rocket_stages(r, stages, OG_MAX_STAGES);
    return og_aero_compile_stages(m, r, lay, 0, n > 0 ? n - 1 : 0, err);
}

og_status og_aero_compile_stacks(og_aero_stack *stacks, og_aero_parts *parts, const og_rocket *r,
                                 const og_layout *lay, og_error *err)
{
    uint16_t stages[OG_MAX_STAGES];
    int n, k;
    og_status st;
    og_error_clear(err);
    if (!stacks || !parts || !r || !lay)
        return og_error_set(err, OG_ERR_INVALID, "no model, design or layout given");
    n = og_rocket_stages(r, stages, OG_MAX_STAGES);
    if (n < 1)
        return og_error_set(err, OG_ERR_RANGE, "the design has no stage");
    if ((st = compile_parts(parts, r, lay, 0, n - 1, err)) != OG_OK)
        return st;
    for (k = 0; k < n; k++)
        if ((st = compile_stack(&stacks[k], parts, r, lay, 0, k, err)) != OG_OK)
            return st;
    return OG_OK;
}
