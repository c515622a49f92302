/* Aerodynamics, compile step: everything that depends only on the geometry (chapter 3), computed once
 * into an og_aero_model. The evaluation is in aero-forces.c, the nose-cone drag tables in aero-drag.c. */
#include "num-priv.h"
#include <math.h>
#include <string.h>
#include "aero-priv.h"

#define STEP_EPS 1e-6   /* m: radii closer than this join smoothly */
#define GAP_EPS 1e-4    /* m: an axial gap between body components larger than this is a discontinuity */
#define SHORT_LEN 1e-3  /* m: a transition shorter than this is a step (base or stagnation drag) */
#define KINK (30.0 * AERO_PI / 180.0) /* joint angle beyond which the body is "not smooth" */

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

static int is_body(og_kind k)
{
    return k == OG_KIND_NOSE_CONE || k == OG_KIND_TRANSITION || k == OG_KIND_BODY_TUBE;
}

static int is_planar_fins(og_kind k)
{
    return k == OG_KIND_TRAPEZOID_FINS || k == OG_KIND_ELLIPTICAL_FINS || k == OG_KIND_FREEFORM_FINS;
}

static og_aero_part *new_part(og_aero_model *m, og_aero_part_type type, uint16_t component, og_error *err)
{
    og_aero_part *p;
    if (m->part_count >= OG_MAX_AERO_PARTS) {
        og_error_set(err, OG_ERR_FULL, "the design needs more aerodynamic parts than OG_MAX_AERO_PARTS (%d)",
                     OG_MAX_AERO_PARTS);
        if (err)
            err->component = component;
        return NULL;
    }
    p = &m->parts[m->part_count++];
    memset(p, 0, sizeof *p);
    p->type = (uint8_t)type;
    p->component = component;
    p->table = -1;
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
static void cp_polynomial(og_aero_part *p, og_num ar)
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
    og_aero_part *part;
} body_info;

static og_status add_body(og_aero_model *m, const og_rocket *r, const og_layout *lay, body_info *b, og_num aref,
                          og_num *wet, og_num *plan, og_error *err)
{
    const og_component *c = &r->components[b->index];
    const og_placement *pl = &lay->at[b->index];
    og_aero_part *p = new_part(m, OG_AERO_PART_BODY, b->index, err);
    og_num L = (og_num)pl->length, r0 = (og_num)pl->fore_radius, r1 = (og_num)pl->aft_radius;
    og_num a0 = AERO_PI * r0 * r0, a1 = AERO_PI * r1 * r1, vol, plan_area, plan_cx, wet_area;
    og_profile prof;
    int profiled = 0;

    if (!p)
        return OG_ERR_FULL;
    b->part = p;
    b->x = (og_num)pl->x;
    b->len = L;
    b->r0 = r0;
    b->r1 = r1;
    b->slope0 = b->slope1 = 0.0;
    p->x = pl->x;
    p->length = pl->length;
    p->finish = (uint8_t)c->finish;

    if (c->kind != OG_KIND_BODY_TUBE && L > 0.0) {
        og_body_props bp;
        og_status st = og_layout_profile(r, lay, b->index, &prof);
        if (st != OG_OK) {
            og_error_set(err, st, "component '%s': its profile cannot be built", c->name);
            if (err)
                err->component = b->index;
            return st;
        }
        profiled = 1;
        og_profile_integrate(&prof, 0, 1, &bp);
        vol = (og_num)bp.full_volume;
        plan_area = (og_num)bp.planform_area;
        plan_cx = (og_num)bp.planform_cx;
        wet_area = (og_num)bp.wetted_area;
        b->slope0 = (og_num)og_profile_slope(&prof, 0);
        b->slope1 = (og_num)og_profile_slope(&prof, pl->length);
    } else {
        vol = a1 * L;
        plan_area = 2.0 * r1 * L;
        plan_cx = 0.5 * L;
        wet_area = 2.0 * AERO_PI * r1 * L;
    }
    *wet = wet_area;
    *plan = plan_area;

    /* eqs. 3.19, 3.25, 3.28: CNa = 2 (A(l) - A(0)) / A_ref og_sin(a)/a at X = (l A(l) - V) / (A(l) - A(0)) */
    if (og_fabs(a1 - a0) > 1e-12 * (a0 + a1)) {
        p->cna0 = (og_real)(2.0 * (a1 - a0) / aref);
        p->cp0 = (og_real)(b->x + (L * a1 - vol) / (a1 - a0));
    } else {
        p->cna0 = 0;
        p->cp0 = (og_real)(b->x + 0.5 * L);
    }
    /* eqs. 3.26-3.27: body lift K A_plan / A_ref sin^2(a), at the planform centroid */
    p->lift = (og_real)(AERO_BODY_LIFT_K * plan_area / aref);
    p->lift_x = (og_real)(b->x + plan_cx);

    /* pressure drag of the component's own shape (3.4.3); steps between components come later */
    if (profiled && L >= SHORT_LEN && r1 > r0 + STEP_EPS) {
        /* nose cone or shoulder: eqs. 3.86-3.87 and Appendix B on the frontal area, a table per Mach */
        og_num fineness = L / (2.0 * (r1 - r0));
        og_num sin_phi = b->slope1 / og_sqrt(1.0 + b->slope1 * b->slope1); /* joint angle at the aft end */
        int t = m->table_count;
        if (sin_phi < 0.0)
            sin_phi = 0.0;
        if (t >= OG_MAX_AERO_TABLES) {
            og_error_set(err, OG_ERR_FULL, "the design has more nose cones and shoulders than OG_MAX_AERO_TABLES (%d)",
                         OG_MAX_AERO_TABLES);
            if (err)
                err->component = b->index;
            return OG_ERR_FULL;
        }
        og_aero_nose_table(m->drag_table[t], c->u.transition.shape, (og_num)c->u.transition.shape_parameter,
                           fineness, sin_phi);
        m->table_count++;
        p->table = (int8_t)t;
        p->table_area = (og_real)((a1 - a0) / aref);
        p->shape = c->kind == OG_KIND_TRANSITION ? 1 : 0;
        if (c->kind == OG_KIND_NOSE_CONE && L < r1)
            m->warnings |= OG_AERO_WARN_BLUNT_NOSE;
    } else if (profiled && L >= SHORT_LEN && r0 > r1 + STEP_EPS) {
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
    og_num lead = (og_num)lay->at[k].x, trail = lead + (og_num)lay->at[k].length;
    uint16_t q;
    int n = 0;
    if (trail - lead < 0.007)
        return c->u.fins.count;
    for (q = r->components[c->parent].first_child; q != OG_NONE; q = r->components[q].next_sibling) {
        const og_component *o = &r->components[q];
        og_num a, b;
        if (!is_planar_fins(o->kind))
            continue;
        a = (og_num)lay->at[q].x;
        b = a + (og_num)lay->at[q].length;
        if (a < trail - 0.005 && b > lead + 0.005)
            n += o->u.fins.count;
    }
    return n < c->u.fins.count ? c->u.fins.count : n;
}

static og_status add_fins(og_aero_model *m, const og_rocket *r, const og_layout *lay, uint16_t k, og_num aref,
                          og_num dref, og_error *err)
{
    const og_component *c = &r->components[k];
    const og_fins *f = &c->u.fins;
    const og_placement *pl = &lay->at[k];
    og_fin_geometry g;
    og_aero_part *p;
    og_num s, A, rt, N, cosg, q2, sub_k, gsub, t, front, cosl2, M0, M1, M2, M3, M4, S2, S3, S4;
    int ntot;
    og_status st = og_fin_geometry_compute(c->kind, f, &g);

    if (st != OG_OK) {
        og_error_set(err, st, "fin set '%s': its outline is not valid", c->name);
        if (err)
            err->component = k;
        return st;
    }
    p = new_part(m, OG_AERO_PART_FINS, k, err);
    if (!p)
        return OG_ERR_FULL;
    s = (og_num)g.span;
    A = (og_num)g.area;
    rt = (og_num)pl->body_radius;
    N = (og_num)f->count;
    t = (og_num)f->thickness;
    p->x = pl->x;
    p->length = pl->length;
    p->finish = (uint8_t)c->finish;
    p->count = f->count;
    p->rotation = f->rotation;
    p->cant = f->cant;
    p->fin_area = (og_real)(A / aref);

    /* eq. 3.40 with the averaged midchord sweep; its value and Mach slope at Mach 0.9 start the
     * transonic quartic */
    cosg = og_cos((og_num)g.midchord_sweep);
    q2 = (s * s / (A * cosg)) * (s * s / (A * cosg));
    sub_k = 2.0 * AERO_PI * s * s / aref;
    gsub = og_sqrt(1.0 + (1.0 - AERO_CNA_SUBSONIC * AERO_CNA_SUBSONIC) * q2);
    p->sub_k = (og_real)sub_k;
    p->sub_q2 = (og_real)q2;
    p->sub_v = (og_real)(sub_k / (1.0 + gsub));
    p->sub_d = (og_real)(sub_k * AERO_CNA_SUBSONIC * q2 / (gsub * (1.0 + gsub) * (1.0 + gsub)));

    p->body_factor = (og_real)(1.0 + rt / (s + rt)); /* eq. 3.56 */
    ntot = parallel_fins(r, lay, k);
    p->interference = (og_real)interference_factor(ntot);
    if (ntot > 8)
        m->warnings |= OG_AERO_WARN_MANY_FINS;
    cp_polynomial(p, (og_num)g.aspect_ratio);
    p->mac_x = (og_real)((og_num)pl->x + (og_num)g.mac_le);
    p->mac_length = g.mac_length;
    p->mid_x = (og_real)((og_num)p->mac_x + 0.5 * (og_num)g.mac_length);

    /* roll: eq. 3.66 arm, and the strip sums of eqs. 3.69-3.72, sum c(xi) xi^n dxi with xi = r_t + y,
     * expanded into the planform's spanwise moments (real area, gaps excluded) */
    p->roll_arm = (og_real)(N * ((og_num)g.mac_span + rt) / dref);
    M0 = A;
    M1 = (og_num)g.cy * A;
    M2 = (og_num)g.iyy;
    M3 = (og_num)g.iy3;
    M4 = (og_num)g.iy4;
    S2 = rt * rt * M0 + 2.0 * rt * M1 + M2;
    S3 = rt * rt * rt * M0 + 3.0 * rt * rt * M1 + 3.0 * rt * M2 + M3;
    S4 = rt * rt * rt * rt * M0 + 4.0 * rt * rt * rt * M1 + 6.0 * rt * rt * M2 + 4.0 * rt * M3 + M4;
    p->roll_s2 = (og_real)(N * S2 / (aref * dref));
    p->roll_s3 = (og_real)(N * S3 / (aref * dref));
    p->roll_s4 = (og_real)(N * S4 / (aref * dref));
    p->tip_radius = (og_real)(rt + s);

    /* eq. 3.60: pitch damping, effective fin count at most 4 */
    p->damp = (og_real)(0.6 * (N < 4.0 ? N : 4.0) * A / (aref * dref));

    /* drag: friction on both sides with the thickness correction (3.85); leading edge (3.89-3.91)
     * and trailing edge (3.92) on the frontal area N t s (3.93) */
    p->friction_area = (og_real)((1.0 + 2.0 * t / (og_num)g.mac_length) * 2.0 * N * A / aref);
    front = N * t * s / aref;
    cosl2 = og_cos((og_num)g.le_sweep) * og_cos((og_num)g.le_sweep);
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
        m->warnings |= OG_AERO_WARN_JAGGED_FIN;
    if (r->components[c->parent].kind != OG_KIND_BODY_TUBE)
        m->warnings |= OG_AERO_WARN_FINS_ON_TRANSITION;
    if (t > 0.5 * rt)
        m->warnings |= OG_AERO_WARN_THICK_FIN;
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
static og_status add_tube_fins(og_aero_model *m, const og_rocket *r, const og_layout *lay, uint16_t k,
                               og_num aref, og_num dref, og_error *err)
{
    const og_component *c = &r->components[k];
    const og_placement *pl = &lay->at[k];
    og_aero_part *p = new_part(m, OG_AERO_PART_TUBE_FINS, k, err);
    og_num N = (og_num)c->u.tube_fins.count, len = (og_num)pl->length, ro = (og_num)pl->outer_radius;
    og_num ri = (og_num)pl->inner_radius, rb = (og_num)pl->body_radius, rm = 0.5 * (ro + ri);
    og_num ar, arp, cna, th1, th2, dd, inter, outer, masked, annulus, arm;

    if (!p)
        return OG_ERR_FULL;
    p->x = pl->x;
    p->length = pl->length;
    p->finish = (uint8_t)c->finish;
    p->count = c->u.tube_fins.count;
    p->rotation = c->u.tube_fins.rotation;
    m->warnings |= OG_AERO_WARN_TUBE_FINS;
    if (!(len > 0.0) || !(ro > 0.0))
        return OG_OK;
    ar = 2.0 * rm / len;
    arp = 2.0 * ar / AERO_PI;
    cna = 2.0 * AERO_PI * AERO_PI * rm * len * arp / (1.0 + arp) / aref;
    p->fin_area = (og_real)cna; /* CNa of one tube */
    cp_polynomial(p, ar);
    p->mac_x = pl->x;
    p->mac_length = pl->length;
    p->mid_x = (og_real)((og_num)pl->x + 0.5 * len);
    arm = rb + ro;
    p->roll_s2 = (og_real)(N * cna * arm * arm / dref); /* x (omega / v) */
    p->tip_radius = (og_real)(rb + 2.0 * ro);
    p->damp = (og_real)(0.6 * (N < 4.0 ? N : 4.0) * 2.0 * ro * len / (aref * dref));

    /* the tube, the body and the two tangent lines between them enclose the interstice */
    dd = og_sqrt((rb + ro) * (rb + ro) - ro * ro);
    th1 = og_acos(ro / (ro + rb));
    th2 = 0.5 * AERO_PI - th1;
    inter = dd * ro - ro * ro * th1 - rb * rb * th2;
    if (inter < 0.0)
        inter = 0.0;
    outer = len * 2.0 * (AERO_PI - th1) * ro;
    masked = len * 2.0 * th2 * rb;
    p->friction_area = (og_real)(N * (outer - masked) / aref);
    if (ri > 0.0) {
        og_num lref = (og_num)m->length;
        p->bore_area = (og_real)(N * AERO_PI * ri * ri / aref);
        p->bore_ld = (og_real)(len / (2.0 * ri));
        p->bore_log_re = (og_real)og_log(2.0 * ri / lref);
        p->bore_rough = (og_real)((og_num)og_finish_roughness(c->finish) / (3.7 * 2.0 * ri));
    }
    annulus = AERO_PI * (ro * ro - ri * ri);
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
    og_num area = AERO_PI * r_ext * r_ext - AERO_PI * r_int * r_int * (1.0 - ld > 0.0 ? 1.0 - ld : 0.0);
    return (mul > 1.0 ? mul : 1.0) * area;
}

static og_status add_protrusion(og_aero_model *m, const og_rocket *r, const og_layout *lay, uint16_t k,
                                og_num aref, og_error *err)
{
    const og_component *c = &r->components[k];
    og_aero_part *p = new_part(m, OG_AERO_PART_PROTRUSION, k, err);
    og_num a;
    if (!p)
        return OG_ERR_FULL;
    p->x = lay->at[k].x;
    p->length = lay->at[k].length;
    p->finish = (uint8_t)c->finish;
    if (c->kind == OG_KIND_LAUNCH_LUG) {
        const og_launch_lug *l = &c->u.launch_lug;
        og_num ri = (og_num)l->outer_radius - (og_num)l->thickness;
        a = lug_drag_area((og_num)l->outer_radius, ri > 0.0 ? ri : 0.0, (og_num)l->length) *
            (og_num)(l->instances > 0 ? l->instances : 1);
    } else {
        /* a rail button as a lug of its frontal area and a length equal to its diameter (3.4.6):
         * base and flange at the outer diameter, the neck between them at the inner one */
        const og_rail_button *b = &c->u.rail_button;
        og_num neck = (og_num)b->height - (og_num)b->base_height - (og_num)b->flange_height;
        og_num front = (og_num)b->outer_diameter * ((og_num)b->base_height + (og_num)b->flange_height) +
                       (og_num)b->inner_diameter * (neck > 0.0 ? neck : 0.0);
        a = front * (og_num)(b->instances > 0 ? b->instances : 1); /* l/d = 1: multiplier 1, no bore */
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
 * would compute; the value is carried by its own part, or by the first part below it. */
static void apply_overrides(og_aero_model *m, const og_rocket *r)
{
    uint16_t k;
    int depth = 0, i;
    for (k = og_rocket_next(r, OG_ROOT, &depth); k != OG_NONE; k = og_rocket_next(r, k, &depth)) {
        const og_override *o = &r->components[k].override;
        og_aero_part *carrier = NULL;
        if (!o->cd_enabled)
            continue;
        for (i = 0; i < m->part_count; i++) {
            og_aero_part *p = &m->parts[i];
            int mine = p->component == k;
            if (mine || (o->cd_subcomponents && in_subtree(r, p->component, k))) {
                p->cd_overridden = 1;
                if (mine || !carrier)
                    carrier = p;
            }
        }
        if (carrier)
            carrier->cd_override = (og_real)((og_num)carrier->cd_override + (og_num)o->cd);
    }
}

/* ==== the model ===================================================================================== */

/* The sums og_aero_compute uses when it is not asked for a breakdown. */
static void aggregate(og_aero_model *m)
{
    og_num cna0 = 0, cna0x = 0, lift = 0, liftx = 0, fr[OG_FINISH_COUNT] = { 0 };
    og_num stag = 0, round = 0, base = 0, based = 0, par = 0, ovr = 0, aft = 0, tab[OG_MAX_AERO_TABLES] = { 0 };
    int i;
    m->fin_count = 0;
    for (i = 0; i < m->part_count; i++) {
        const og_aero_part *p = &m->parts[i];
        if (p->type == OG_AERO_PART_BODY) {
            cna0 += (og_num)p->cna0;
            cna0x += (og_num)p->cna0 * (og_num)p->cp0;
            lift += (og_num)p->lift;
            liftx += (og_num)p->lift * (og_num)p->lift_x;
            if (p->shape == 1)
                m->has_shoulder = 1;
            if (p->shape == 2)
                m->has_boattail = 1;
        } else if (p->type == OG_AERO_PART_FINS || p->type == OG_AERO_PART_TUBE_FINS) {
            m->fin_parts[m->fin_count++] = (uint16_t)i;
        }
        if (p->cd_overridden) {
            ovr += (og_num)p->cd_override;
            continue;
        }
        fr[p->finish < OG_FINISH_COUNT ? p->finish : 0] += (og_num)p->friction_area;
        stag += (og_num)p->stag_area;
        round += (og_num)p->round_area;
        base += (og_num)p->base_area;
        if (p->aft_end)
            aft += (og_num)p->base_drag_area;
        else
            based += (og_num)p->base_drag_area;
        par += (og_num)p->parasitic_area;
        if (p->table >= 0)
            tab[p->table] += (og_num)p->table_area;
        if (p->bore_area > 0)
            m->has_bores = 1;
    }
    m->sum_cna0 = (og_real)cna0;
    m->sum_cna0_x = (og_real)cna0x;
    m->sum_lift = (og_real)lift;
    m->sum_lift_x = (og_real)liftx;
    m->finish_count = 0;
    for (i = 0; i < OG_FINISH_COUNT; i++) {
        m->sum_friction[i] = (og_real)fr[i];
        if (fr[i] > 0)
            m->finishes[m->finish_count++] = (uint8_t)i;
    }
    m->sum_stag = (og_real)stag;
    m->sum_round = (og_real)round;
    m->sum_base = (og_real)base;
    m->sum_base_drag = (og_real)based;
    m->sum_parasitic = (og_real)par;
    m->sum_override = (og_real)ovr;
    m->aft_base = (og_real)aft;
    for (i = 0; i < OG_MAX_AERO_TABLES; i++)
        m->table_area[i] = (og_real)tab[i];
}

static void mach_tables(og_aero_model *m)
{
    og_num k[3], lo[3], hi[3], h = 1e-5;
    int i;
    aero_busemann(AERO_CNA_SUPERSONIC, &k[0], &k[1], &k[2]);
    aero_busemann(AERO_CNA_SUPERSONIC - h, &lo[0], &lo[1], &lo[2]);
    aero_busemann(AERO_CNA_SUPERSONIC + h, &hi[0], &hi[1], &hi[2]);
    for (i = 0; i < 3; i++) {
        m->busemann15[i] = (og_real)k[i];
        m->busemann15[3 + i] = (og_real)((hi[i] - lo[i]) / (2.0 * h));
    }
    for (i = 0; i < OG_AERO_MACH_POINTS; i++) {
        og_num M = aero_grid_mach(i);
        m->friction_pow[i] = (og_real)og_pow(1.0 + 0.15 * M * M, -0.58); /* eq. 3.83 */
        m->round_le[i] = (og_real)aero_round_le_cd(M);                 /* eq. 3.89 */
    }
}

og_status og_aero_compile_stages(og_aero_model *m, const og_rocket *r, const og_layout *lay, int first, int last,
                                 og_error *err)
{
    uint16_t stages[OG_MAX_STAGES], k;
    body_info bodies[OG_MAX_COMPONENTS];
    og_num wet[OG_MAX_COMPONENTS];
    int nstages, nb = 0, i, depth = 0;
    og_num rmax = 0, dref, aref, x0, x1, plan_total = 0, fb, corr, prev_r, prev_end, prev_slope;
    og_status st;

    og_error_clear(err);
    if (!m || !r || !lay)
        return og_error_set(err, OG_ERR_INVALID, "no model, design or layout given");
    memset(m, 0, sizeof *m);
    nstages = og_rocket_stages(r, stages, OG_MAX_STAGES);
    if (nstages < 1)
        return og_error_set(err, OG_ERR_RANGE, "the design has no stage");
    if (first < 0 || last >= nstages || first > last)
        return og_error_set(err, OG_ERR_RANGE, "stages %d..%d do not exist (the design has %d)", first, last, nstages);

    /* body components nose to tail */
    for (i = first; i <= last; i++)
        for (k = r->components[stages[i]].first_child; k != OG_NONE; k = r->components[k].next_sibling)
            if (is_body(r->components[k].kind) && nb < OG_MAX_COMPONENTS) {
                const og_placement *pl = &lay->at[k];
                bodies[nb].index = k;
                bodies[nb].part = NULL;
                nb++;
                if ((og_num)pl->fore_radius > rmax)
                    rmax = (og_num)pl->fore_radius;
                if ((og_num)pl->aft_radius > rmax)
                    rmax = (og_num)pl->aft_radius;
            }
    if (nb == 0)
        return og_error_set(err, OG_ERR_RANGE, "the design has no body component");
    x0 = (og_num)lay->at[bodies[0].index].x;
    x1 = x0;
    for (i = 0; i < nb; i++) {
        og_num e = (og_num)lay->at[bodies[i].index].x + (og_num)lay->at[bodies[i].index].length;
        if (e > x1)
            x1 = e;
    }

    /* reference length (og_rocket.reference_type) */
    dref = 2.0 * rmax;
    if (r->reference_type == OG_REFERENCE_CUSTOM && r->custom_reference_length > 0)
        dref = (og_num)r->custom_reference_length;
    else if (r->reference_type == OG_REFERENCE_NOSECONE) {
        for (i = 0; i < nb; i++)
            if (r->components[bodies[i].index].kind == OG_KIND_NOSE_CONE) {
                const og_placement *pl = &lay->at[bodies[i].index];
                og_num rr = (og_num)(pl->aft_radius > pl->fore_radius ? pl->aft_radius : pl->fore_radius);
                if (rr > 0.0)
                    dref = 2.0 * rr;
                break;
            }
    }
    if (!(dref > 0.0) || !(x1 > x0))
        return og_error_set(err, OG_ERR_RANGE, "the body has no length or no diameter");
    aref = 0.25 * AERO_PI * dref * dref;
    m->reference_length = (og_real)dref;
    m->reference_area = (og_real)aref;
    m->x0 = (og_real)x0;
    m->length = (og_real)(x1 - x0);
    mach_tables(m);
    for (i = 0; i < OG_FINISH_COUNT; i++) /* eq. 3.80 with the rocket's length */
        m->rough[i] = (og_real)(0.032 * og_pow((og_num)og_finish_roughness((og_finish)i) / (x1 - x0), 0.2));

    /* body components, then the steps and kinks between them */
    for (i = 0; i < nb; i++) {
        og_num plan;
        if ((st = add_body(m, r, lay, &bodies[i], aref, &wet[i], &plan, err)) != OG_OK)
            return st;
        plan_total += plan;
    }
    prev_r = 0.0;
    prev_end = x0;
    prev_slope = 0.0;
    for (i = 0; i < nb; i++) {
        body_info *b = &bodies[i];
        if (i > 0 && b->x > prev_end + GAP_EPS && prev_r > STEP_EPS)
            m->warnings |= OG_AERO_WARN_DISCONTINUITY;
        if (b->r0 > prev_r + STEP_EPS) { /* forward-facing step: stagnation pressure on the annulus */
            b->part->stag_area = (og_real)((og_num)b->part->stag_area + AERO_PI * (b->r0 * b->r0 - prev_r * prev_r) / aref);
            if (i > 0)
                m->warnings |= OG_AERO_WARN_DISCONTINUITY;
        } else if (b->r0 < prev_r - STEP_EPS) { /* aft-facing step: base drag (3.4.5) */
            og_aero_part *pp = bodies[i - 1].part;
            pp->base_drag_area = (og_real)((og_num)pp->base_drag_area + AERO_PI * (prev_r * prev_r - b->r0 * b->r0) / aref);
            m->warnings |= OG_AERO_WARN_DISCONTINUITY;
        }
        if (i > 0 && og_fabs(og_atan(b->slope0) - og_atan(prev_slope)) > KINK)
            m->warnings |= OG_AERO_WARN_NOT_SMOOTH;
        prev_r = b->r1;
        prev_end = b->x + b->len;
        prev_slope = b->slope1;
    }
    bodies[nb - 1].part->base_drag_area =
        (og_real)((og_num)bodies[nb - 1].part->base_drag_area + AERO_PI * prev_r * prev_r / aref);
    bodies[nb - 1].part->aft_end = 1;
    m->base_radius = (og_real)prev_r;
    m->body_radius = (og_real)(plan_total / (2.0 * (x1 - x0)));

    /* eq. 3.85: body wetted area corrected by 1 + 1/(2 f_B), f_B = L / d_max */
    fb = (x1 - x0) / (2.0 * rmax);
    corr = 1.0 + 1.0 / (2.0 * fb);
    for (i = 0; i < nb; i++)
        bodies[i].part->friction_area = (og_real)(corr * wet[i] / aref);

    /* fins and protrusions on the included body components */
    for (k = og_rocket_next(r, OG_ROOT, &depth); k != OG_NONE; k = og_rocket_next(r, k, &depth)) {
        const og_component *c = &r->components[k];
        uint16_t st_of;
        int j, in = 0;
        if (is_body(c->kind) || c->kind == OG_KIND_STAGE || c->kind == OG_KIND_ROCKET)
            continue;
        if (!is_body(r->components[c->parent].kind))
            continue;
        st_of = og_rocket_stage_of(r, k);
        for (j = first; j <= last; j++)
            if (stages[j] == st_of)
                in = 1;
        if (!in)
            continue;
        if (is_planar_fins(c->kind))
            st = add_fins(m, r, lay, k, aref, dref, err);
        else if (c->kind == OG_KIND_TUBE_FINS)
            st = add_tube_fins(m, r, lay, k, aref, dref, err);
        else if (c->kind == OG_KIND_LAUNCH_LUG || c->kind == OG_KIND_RAIL_BUTTON)
            st = add_protrusion(m, r, lay, k, aref, err);
        else
            st = OG_OK;
        if (st != OG_OK)
            return st;
    }
    apply_overrides(m, r);
    aggregate(m);
    {
        /* finite sizes can still give infinite areas and moments (a radius of 1e200 m squared) */
        int f, ok = isfinite(m->reference_area) && isfinite(m->reference_length) && isfinite(m->length) &&
                    isfinite(m->body_radius) && isfinite(m->sum_cna0) && isfinite(m->sum_cna0_x) &&
                    isfinite(m->sum_lift) && isfinite(m->sum_lift_x) && isfinite(m->sum_stag) &&
                    isfinite(m->sum_round) && isfinite(m->sum_base) && isfinite(m->sum_base_drag) &&
                    isfinite(m->sum_parasitic) && isfinite(m->sum_override) && isfinite(m->aft_base);
        for (f = 0; f < OG_FINISH_COUNT; f++)
            ok = ok && isfinite(m->sum_friction[f]);
        if (!ok)
            return og_error_set(err, OG_ERR_RANGE, "stages %d to %d: the aerodynamic model is not finite (sizes "
                                                   "too large for og_real)", first + 1, last + 1);
    }
    return OG_OK;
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
