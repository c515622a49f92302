/* Aerodynamics, evaluation: the forces and moments of a compiled stack of stages at one flight
 * condition. Everything here is in og_real and uses only what og_aero_compile prepared (and the constant
 * Mach tables of aero-tables.c). Part values are ratios to the parts' reference; the stack's scale
 * factors (exactly 1 for the stack the parts were compiled for) carry them to its own. */
#include "num-priv.h"
#include <math.h>
#include <string.h>
#include "aero-priv.h"

/* ==== Mach and angle functions ====================================================================== */

og_real og_aero_stagnation_cd(og_real mach)
{
    return (og_real)aero_stagnation_cd(mach);
}

og_real og_aero_base_cd(og_real mach)
{
    return (og_real)aero_base_cd(mach);
}

/* eqs. 3.78-3.84 with the linear blend over Mach 0.9-1.1 (docs/figures.md). The turbulent
 * and the roughness-limited values cross near R_crit of eq. 3.79; the larger of the two is taken, as
 * the text after eq. 3.84 asks, which keeps Cf continuous where the switch of eq. 3.81 would jump. */
og_real og_aero_skin_friction(og_real reynolds, og_real mach, og_real roughness, og_real length)
{
    og_num re = reynolds, m = mach, cf, c1, c2, r1, r2, cturb, crough, rough = 0.0;
    if (m < 0.0)
        m = 0.0;
    cf = re < 1e4 ? 1.48e-2 : 1.0 / ((1.50 * og_log(re) - 5.6) * (1.50 * og_log(re) - 5.6)); /* eqs. 3.81, 3.78 */
    c1 = 1.0 - 0.1 * m * m;                  /* eq. 3.82 */
    c2 = og_pow(1.0 + 0.15 * m * m, -0.58);     /* eq. 3.83 */
    r1 = c1;
    r2 = 1.0 / (1.0 + 0.18 * m * m);         /* eq. 3.84 */
    if (m < 0.9) {
        cturb = c1;
        crough = r1;
    } else if (m > 1.1) {
        cturb = c2;
        crough = r2;
    } else {
        cturb = (c1 * (1.1 - m) + c2 * (m - 0.9)) / 0.2;
        crough = (r1 * (1.1 - m) + r2 * (m - 0.9)) / 0.2;
    }
    if (roughness > 0 && length > 0)
        rough = 0.032 * og_pow(roughness / length, 0.2) * crough; /* eq. 3.80 */
    cf *= cturb;
    return (og_real)(cf > rough ? cf : rough);
}

/* docs/figures.md: 1 + 0.3 (3 t^2 - 2 t^3), t = alpha / 17 deg, then 1.3 (4 u^3 - 3 u^4),
 * u = (90 deg - alpha) / 73 deg: value 1.3 and slope 0 at 17 deg, value, slope and curvature 0 at 90. */
static inline og_real axial_factor(og_real alpha)
{
    const og_real a17 = RC(17.0 * OG_PI / 180.0), half = RC(0.5 * OG_PI);
    og_real a = alpha, sign = 1, v;
    if (a < 0)
        a = 0;
    if (a > RC(OG_PI))
        a = RC(OG_PI);
    if (a > half) {
        a = RC(OG_PI) - a;
        sign = -1;
    }
    if (a < a17) {
        og_real t = a / a17;
        v = 1 + RC(0.3) * t * t * (3 - 2 * t);
    } else {
        og_real u = (half - a) / (half - a17);
        v = RC(1.3) * u * u * u * (4 - 3 * u);
    }
    return sign * v;
}

og_real og_aero_axial_factor(og_real alpha)
{
    return axial_factor(alpha);
}

void og_aero_conditions_init(og_aero_conditions *c, og_real mach, og_real speed_of_sound, og_real kinematic_viscosity)
{
    memset(c, 0, sizeof *c);
    c->mach = mach;
    c->velocity = mach * speed_of_sound;
    c->kinematic_viscosity = kinematic_viscosity;
}

/* ==== what every part shares at one condition ======================================================= */

typedef struct shared {
    og_real mach;
    og_real aoa;          /* rad, 0..pi */
    og_real alpha_fin;    /* min(alpha, pi - alpha, stall): the fin's inclination in eq. 3.49 */
    og_real alpha_cn;     /* min(alpha, stall): fins give no more normal force past the stall */
    int regime;           /* 0: M <= 0.9, 1: transonic, 2: M >= 1.5 */
    og_real beta2;        /* 1 - M^2 (subsonic) */
    og_real k1, k2, k3;   /* eqs. 3.42-3.44 at M (supersonic) */
    og_real tr;           /* transonic: M - 0.9 */
    og_real cp_rb;        /* M >= 2: og_sqrt(M^2 - 1) */
    og_real cna0;         /* eq. 3.38, 2 pi / beta, for the subsonic roll damping */
    const og_real *b15;   /* K1..K3 and slopes at M 1.5 */
} shared;

static inline void shared_init(shared *s, og_real mach, og_real aoa, int rolling)
{
    og_real M = mach;
    const og_real stall = RC(AERO_STALL);
    s->mach = M;
    s->aoa = aoa;
    s->alpha_fin = aoa < RC(OG_PI) - aoa ? aoa : RC(OG_PI) - aoa;
    if (s->alpha_fin > stall)
        s->alpha_fin = stall;
    s->alpha_cn = aoa < stall ? aoa : stall;
    s->b15 = og_aero_busemann15;
    s->beta2 = 1 - M * M;
    s->k1 = s->k2 = s->k3 = 0;
    s->tr = 0;
    s->cp_rb = 0;
    if (M <= RC(AERO_CNA_SUBSONIC)) {
        s->regime = 0;
        s->cna0 = rolling ? RC(2.0 * OG_PI) / og_sqrt(s->beta2) : 0; /* only the roll damping needs it */
    } else if (M < RC(AERO_CNA_SUPERSONIC)) {
        s->regime = 1;
        s->tr = M - RC(AERO_CNA_SUBSONIC);
        s->cna0 = RC(2.0 * OG_PI / 0.43588989435406736); /* at M 0.9 */
    } else {
        og_num k1, k2, k3;
        aero_busemann(M, &k1, &k2, &k3);
        s->regime = 2;
        s->k1 = (og_real)k1;
        s->k2 = (og_real)k2;
        s->k3 = (og_real)k3;
        s->cna0 = 0;
    }
    if (M >= 2)
        s->cp_rb = og_sqrt(M * M - 1);
}

/* One fin's CNa (the angle of attack between airflow and fin): eq. 3.40 up to Mach 0.9, eq. 3.49 from
 * Mach 1.5, and between them the quartic with the values and slopes of both at the ends and no
 * curvature at Mach 0.9 (OpenRocket 1.0's transonic interpolation). */
static inline og_real fin_cna1(const og_aero_fin *p, const shared *s)
{
    if (s->regime == 0) /* eq. 3.40 */
        return p->sub_k / (1 + og_sqrt(1 + s->beta2 * p->sub_q2));
    if (s->regime == 2) /* eq. 3.49 */
        return p->fin_area * (s->k1 + s->alpha_fin * (s->k2 + s->k3 * s->alpha_fin));
    {
        const og_real T = RC(AERO_CNA_SUPERSONIC - AERO_CNA_SUBSONIC);
        const og_real *b = s->b15;
        og_real a = s->alpha_fin, t = s->tr;
        og_real v1 = p->fin_area * (b[0] + a * (b[1] + b[2] * a));
        og_real d1 = p->fin_area * (b[3] + a * (b[4] + b[5] * a));
        og_real r1 = v1 - p->sub_v - p->sub_d * T, r2 = d1 - p->sub_d;
        og_real c4 = (r2 - 3 * r1 / T) / (T * T * T);
        og_real c3 = 4 * r1 / (T * T * T) - r2 / (T * T);
        return p->sub_v + p->sub_d * t + t * t * t * (c3 + c4 * t);
    }
}

/* eqs. 3.35-3.36: the CP's position along the MAC as a fraction of its length */
static inline og_real fin_cp_fraction(const og_aero_fin *p, const shared *s)
{
    og_real M = s->mach;
    if (M <= RC(0.5))
        return RC(0.25);
    if (M >= 2) {
        og_real x = p->aspect_ratio * s->cp_rb;
        if (x < 1)
            x = 1; /* see cp_polynomial() in aero.c */
        return (x - RC(0.67)) / (2 * x - 1);
    }
    {
        og_real h = M - 2;
        return p->cp_f2 + p->cp_f2d * h + h * h * h * h * (p->cp_a4 + p->cp_a5 * h);
    }
}

/* Roll damping of one fin set at w = omega / v (1/m): eq. 3.69 subsonic, the strip sums of eq. 3.72
 * with the Busemann pressure (3.41, the quadratic term taken odd in w) supersonic, linear between
 * Mach 0.9 and 1.5. */
static inline og_real fin_roll_damping(const og_aero_fin *p, const shared *s, og_real w)
{
    og_real aw = og_fabs(w);
    if (w == 0)
        return 0;
    if (p->type == OG_AERO_PART_TUBE_FINS)
        return p->roll_s2 * w;
    if (s->regime == 0)
        return s->cna0 * w * p->roll_s2;
    if (s->regime == 2)
        return w * (s->k1 * p->roll_s2 + aw * (s->k2 * p->roll_s3 + s->k3 * aw * p->roll_s4));
    {
        const og_real *b = s->b15;
        og_real sub = s->cna0 * w * p->roll_s2;
        og_real sup = w * (b[0] * p->roll_s2 + aw * (b[1] * p->roll_s3 + b[2] * aw * p->roll_s4));
        og_real f = s->tr / RC(AERO_CNA_SUPERSONIC - AERO_CNA_SUBSONIC);
        return sub + f * (sup - sub);
    }
}

/* eq. 3.66, faded out over 10 degrees past the stall as OpenRocket 1.0 does */
static inline og_real fin_roll_forcing(const og_aero_fin *p, const shared *s, og_real cna1, og_real cant)
{
    og_real f = p->roll_arm * cna1 * cant;
    const og_real stall = RC(AERO_STALL);
    if (s->aoa > stall) {
        og_real k = 1 - (s->aoa - stall) / (RC(0.5) * stall);
        f *= k > 0 ? k : 0;
    }
    return f;
}

/* ==== evaluation ==================================================================================== */

/* What one condition gives every part: the angle functions and the Mach functions of the drag. */
typedef struct percall {
    og_real mach, aoa, vr;  /* vr: airspeed, at least 1 m/s (the rate terms) */
    og_real sinc;           /* og_sin(a)/a of eq. 3.19 */
    og_real lift_k;         /* sin^2(a)/a of eq. 3.26 */
    og_real stag, base, round_le; /* eqs. B.2, 3.94, 3.89 */
    og_real cf_t, rcomp;    /* turbulent Cf with compressibility; roughness-limit correction */
    og_real re, lnre;       /* the rocket's Reynolds number and its logarithm (0 if below 1) */
#if OG_WITH_OPENROCKET_DRAG
    og_real rf;             /* the friction's: re, or on OG_DRAG_OPENROCKET's length (og_aero_forces') */
#endif
    og_real wroll;          /* roll rate / airspeed */
    og_real theta, cg, d;
    og_real t;              /* fraction across Mach-grid interval gi */
    int gi;
    const og_real *fin_cant; /* the conditions' (NULL: the parts' own) */
} percall;

/* One part's share of every output. */
typedef struct part_out {
    og_real cna, cnax, cn, cm, side, clf, cld, damp;
    og_real fr, pr, ba, pa;
} part_out;

static inline void percall_init(percall *q, const og_aero_stack *m, const og_aero_conditions *c)
{
    og_real M = c->mach > 0 ? c->mach : 0, a = c->aoa > 0 ? c->aoa : 0, v = og_fabs(c->velocity), m2, sa, re, comp, lnf;
#if OG_WITH_OPENROCKET_DRAG
    og_real rf;
#endif
    if (a > RC(OG_PI))
        a = RC(OG_PI);
    q->mach = M;
    q->aoa = a;
    q->vr = v > 1 ? v : 1;
    q->fin_cant = c->fin_cant;
    if (a < RC(0.5)) {
        /* the usual case in flight: og_sin(a)/a by its series (relative error below a^10/11! = 2.5e-11) */
        og_real a2 = a * a;
        q->sinc = 1 + a2 * (RC(-1.0 / 6) + a2 * (RC(1.0 / 120) + a2 * (RC(-1.0 / 5040) + a2 * RC(1.0 / 362880))));
        sa = a * q->sinc;
    } else {
        sa = og_sin(a);
        q->sinc = sa / a;
    }
    /* near zero airspeed at large angles the body lift fades as (M/0.05)^2: OpenRocket 1.0's remedy for
     * the rocket swinging about at apogee */
    q->lift_k = sa * q->sinc;
    if (M < RC(0.05) && a > RC(0.25 * OG_PI))
        q->lift_k *= (M / RC(0.05)) * (M / RC(0.05));
    q->gi = aero_grid_index(M, &q->t);
    m2 = M * M;
    if (M <= 1) /* eqs. B.1, B.2 */
        q->stag = RC(0.85) + m2 * (RC(0.85 * 0.25) + m2 * RC(0.85 * 0.025));
    else {
        og_real i2 = 1 / m2;
        q->stag = RC(0.85 * 1.84) - i2 * (RC(0.85 * 0.76) - i2 * (RC(0.85 * 0.166) + i2 * RC(0.85 * 0.035)));
    }
    q->base = M <= 1 ? RC(0.12) + RC(0.13) * m2 : RC(0.25) / M; /* eq. 3.94 */
    q->round_le = aero_lerp(og_aero_round_le, q->gi, q->t);
    comp = 1 - RC(0.1) * m2; /* eq. 3.82 */
    q->rcomp = comp;
    if (M > RC(0.9)) {
        og_real c2 = aero_lerp(og_aero_friction_pow, q->gi, q->t), r2 = 1 / (1 + RC(0.18) * m2); /* eqs. 3.83, 3.84 */
        if (M >= RC(1.1)) {
            comp = c2;
            q->rcomp = r2;
        } else {
            og_real w = (M - RC(0.9)) / RC(0.2);
            comp += w * (c2 - comp);
            q->rcomp += w * (r2 - q->rcomp);
        }
    }
    re = c->reynolds > 0 ? c->reynolds : (c->kinematic_viscosity > 0 ? v * m->length / c->kinematic_viscosity : 0);
#if OG_WITH_OPENROCKET_DRAG
    rf = re;
    if (c->drag_model == OG_DRAG_OPENROCKET && m->or_re_scale > 1) {
        /* OpenRocket's friction takes the Reynolds number and the roughness limit on the length of all
         * the aerodynamic parts' bounds (aero.c, or_bounds), a Reynolds number given is that one; the
         * bores' and buttons' local ones stay v x / nu */
        if (c->reynolds > 0)
            re /= m->or_re_scale;
        else
            rf *= m->or_re_scale;
        q->rcomp *= og_pow(m->or_re_scale, RC(-0.2)); /* eq. 3.80 on that length */
    }
    q->rf = rf;
#endif
    q->re = re;
    q->lnre = lnf = re > 1 ? og_log(re) : 0;
#if OG_WITH_OPENROCKET_DRAG
    if (rf != re) {
        lnf = rf > 1 ? og_log(rf) : 0;
        re = rf;
    }
#endif
    if (re < RC(1e4))
        q->cf_t = RC(1.48e-2); /* eq. 3.81 */
    else {
        og_real k = RC(1.50) * lnf - RC(5.6);
        q->cf_t = 1 / (k * k); /* eq. 3.78 */
    }
    q->cf_t *= comp;
    q->wroll = c->roll_rate / q->vr;
    q->theta = c->theta;
#if OG_WITH_OPENROCKET_DRAG
    /* OpenRocket damps about its flight conditions' pitch centre, which its simulation never sets
     * (FlightConditions' default, the origin): the nose tip, not the CG */
    q->cg = c->drag_model ? 0 : c->cg;
#else
    q->cg = c->cg;
#endif
    q->d = m->reference_length;
}

/* Skin friction coefficient of a finish: the larger of turbulent and roughness-limited (see
 * og_aero_skin_friction). */
static inline og_real finish_cf(const og_aero_stack *m, const percall *q, int finish)
{
    og_real r = m->rough[finish] * q->rcomp;
    return q->cf_t > r ? q->cf_t : r;
}

/* eqs. 3.19, 3.25-3.27 */
static void body_normal(const og_aero_stack *m, const og_aero_body *p, const percall *q, part_out *o)
{
    og_real n0 = p->cna0 * m->scale_area * q->sinc, nl = p->lift * m->scale_area * q->lift_k;
    o->cna = n0 + nl;
    o->cnax = n0 * p->cp0 + nl * p->lift_x;
    o->cn = o->cna * q->aoa;
    o->cm = o->cnax * q->aoa / q->d;
}

/* Fins (eqs. 3.40-3.56, 3.66-3.72) and tube fins (the ring wing of add_tube_fins in aero.c). */
static inline void fin_normal(const og_aero_fin *p, int index, const shared *s, const percall *q, part_out *o)
{
    og_real x, w = q->wroll, tipw, arm;
    if (p->type == OG_AERO_PART_FINS) {
        og_real cna1 = fin_cna1(p, s), geo, side = 0, k = p->interference; /* eqs. 3.54, 3.56 */
        if (p->count >= 3) {
            geo = RC(0.5) * (og_real)p->count; /* eq. 3.53 */
        } else {
            og_real sl = og_sin(q->theta - p->rotation), cl = og_cos(q->theta - p->rotation);
            geo = (og_real)p->count * sl * sl; /* eq. 3.52: both fins of a pair have the same sin^2 */
            side = (og_real)p->count * sl * cl;
        }
        o->cna = cna1 * geo * k;
        o->side = cna1 * side * k * s->alpha_cn;
        o->clf = fin_roll_forcing(p, s, cna1, q->fin_cant ? q->fin_cant[index] : p->cant);
    } else {
        o->cna = p->fin_area * (og_real)p->count;
        o->side = 0;
        o->clf = 0;
    }
    x = p->mac_x + fin_cp_fraction(p, s) * p->mac_length;
    o->cnax = o->cna * x;
    o->cn = o->cna * s->alpha_cn;
    o->cm = o->cn * x / q->d;
    tipw = og_fabs(w) * p->tip_radius;
    if (tipw > RC(AERO_STALL)) /* past the stall the tips give no more damping */
        w *= RC(AERO_STALL) / tipw;
    o->cld = fin_roll_damping(p, s, w);
    arm = og_fabs(p->mid_x - q->cg);
    o->damp = p->damp * arm * arm * arm; /* eq. 3.60 */
}

/* fin_normal's outputs on the reference of a stack that is not its parts' (m->scaled) */
static void fin_scale(const og_aero_stack *m, part_out *o)
{
    og_real sa = m->scale_area, sad = m->scale_moment;
    o->cna *= sa;
    o->cnax *= sa;
    o->cn *= sa;
    o->cm *= sa;
    o->side *= sa;
    o->clf *= sad;
    o->cld *= sad;
    o->damp *= sad;
}

/* Tube fins: Darcy-Weisbach pressure drop through the bores with the Swamee-Jain friction factor at
 * the bore's Reynolds number (see add_tube_fins in aero.c). */
/* shift: the stack's bore_log_shift (ln of the parts' length over the stack's, 0 for the stack the
 * parts were compiled for). */
static inline og_real bore_cd(og_real area, og_real ld, og_real log_re, og_real rough, const percall *q,
                              og_real shift)
{
    og_real re_d, lg;
    if (!(area > 0) || !(q->lnre > 0))
        return 0;
    re_d = og_exp(RC(0.9) * (q->lnre + log_re + shift)); /* Re_D^0.9 */
    lg = og_log(rough + RC(5.74) / re_d) * RC(0.43429448190325176);
    return RC(0.25) / (lg * lg) * ld * area;
}

static inline og_real bore_drag(const og_aero_fin *p, const percall *q, og_real shift)
{
    return bore_cd(p->bore_area, p->bore_ld, p->bore_log_re, p->bore_rough, q, shift);
}

#if OG_WITH_OPENROCKET_DRAG
/* OG_DRAG_OPENROCKET's launch lug (an open tube: the bore's pressure drop as a tube fin's, 0.7 of the
 * stagnation and base drag on the walls' annulus) and rail button (Gowen and Perkins' cylinder drag
 * at the mean Mach number across the button, the boundary layer 0.37 x / Re_x^0.2 thick at each
 * instance growing linearly to the free stream, counted on the free stream's dynamic pressure), on
 * the parts' reference area. */
static og_real or_protrusion(const og_aero_stack *m, const og_aero_protrusion *p, const percall *q)
{
    static const og_real mach_pts[12] = { 0, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 1.0, 1.6, 2.0, 2.8, 100 };
    static const og_real cd_pts[12] = { 1.2, 1.22, 1.25, 1.3, 1.4, 1.5, 1.6, 2.1, 1.5, 1.45, 1.33, 1.33 };
    og_real M = q->mach, h = p->or_p[2], mul = 0;
    int i, j;
    if (!p->button)
        return bore_cd(p->or_p[0], p->or_p[1], p->or_p[2], p->or_p[3], q, m->bore_log_shift) +
               RC(0.7) * (q->stag + q->base) * p->or_area;
    if (!(M > RC(1e-8)) || !(h > 0))
        return RC(8.786395e-4) * q->stag * p->or_area; /* OpenRocket's value at a standstill */
    for (i = 0; i < p->count; i++) {
        og_real x = p->or_p[0] + (og_real)i * p->or_p[1], rex = q->re * x / m->length, del = 0, me, cd;
        if (x > 0 && rex > 0)
            del = RC(0.37) * x / og_pow(rex, RC(0.2));
        me = h > del ? (h - RC(0.5) * del) * M / h : RC(0.5) * h / del * M;
        for (j = 1; j < 11 && me > mach_pts[j]; j++)
            ;
        cd = cd_pts[j - 1] + (cd_pts[j] - cd_pts[j - 1]) * (me - mach_pts[j - 1]) / (mach_pts[j] - mach_pts[j - 1]);
        if (me > mach_pts[11])
            cd = cd_pts[11];
        mul += cd * (me / M) * (me / M);
    }
    return mul / (og_real)(p->count > 0 ? p->count : 1) * q->stag * p->or_area;
}
#endif

/* Zero-angle drag of one part on the stack's reference area (eqs. 3.75, 3.85-3.97): a body (`aft`: the
 * stack's last, whose base is the rocket's), a fin set. */
static void body_drag(const og_aero_stack *m, const og_aero_parts *P, const og_aero_body *p, const percall *q,
                      og_real thrust, int aft, int drag_model, part_out *o)
{
    og_real ab;
    if (p->cd_overridden) {
        o->pr = p->cd_override;
        return;
    }
    o->fr = p->friction_area * finish_cf(m, q, p->finish < OG_FINISH_COUNT ? p->finish : 0) * m->scale_friction;
    o->pr = (p->stag_area * q->stag + p->base_area * q->base) * m->scale_area;
#if OG_WITH_OPENROCKET_DRAG
    if (drag_model == OG_DRAG_OPENROCKET) {
        o->fr *= m->or_body_friction;
        if (p->table >= 0)
            o->pr += p->table_area * (og_real)og_aero_or_nose_cd(&P->tables[p->table], q->mach) * m->scale_area;
    } else
#else
    (void)drag_model;
#endif
    if (p->table >= 0) {
        /* the nose cone's or shoulder's own curve at the grid points around M, the values the stack's
         * summed table was made of */
        const og_aero_table *t = &P->tables[p->table];
        og_real v[2];
        int j;
        for (j = 0; j < 2; j++)
            v[j] = (og_real)og_aero_nose_cd((og_shape)t->shape, t->parameter, t->fineness, t->sin_phi,
                                            aero_grid_mach(q->gi + j));
        o->pr += p->table_area * aero_lerp(v, 0, q->t) * m->scale_area;
    }
    if (aft) {
        ab = p->base_drag_area * m->scale_area + m->aft_area;
        ab -= thrust; /* eq. 3.94: the motors' exhaust fills the base */
        ab = ab > 0 ? ab : 0;
    } else
        ab = (p->base_drag_area + p->step_area) * m->scale_area;
    o->ba = ab * q->base;
}

static void fin_drag(const og_aero_stack *m, const og_aero_fin *p, const percall *q, int drag_model, part_out *o)
{
    og_real lead = 1;
    if (p->cd_overridden) {
        o->pr = p->cd_override;
        return;
    }
#if OG_WITH_OPENROCKET_DRAG
    if (drag_model == OG_DRAG_OPENROCKET)
        lead = p->or_lead;
#else
    (void)drag_model;
#endif
    o->fr = p->friction_area * finish_cf(m, q, p->finish < OG_FINISH_COUNT ? p->finish : 0) * m->scale_area;
    o->pr = ((p->stag_area * q->stag + p->round_area * q->round_le) * lead + p->base_area * q->base +
             bore_drag(p, q, m->bore_log_shift)) * m->scale_area;
}

static void add_out(part_out *sum, const part_out *o)
{
    sum->cna += o->cna;
    sum->cnax += o->cnax;
    sum->cn += o->cn;
    sum->cm += o->cm;
    sum->side += o->side;
    sum->clf += o->clf;
    sum->cld += o->cld;
    sum->damp += o->damp;
    sum->fr += o->fr;
    sum->pr += o->pr;
    sum->ba += o->ba;
    sum->pa += o->pa;
}

/* One component's row of the breakdown. */
static void put_row(og_aero_breakdown *bd, uint16_t component, const part_out *o, og_real d)
{
    og_aero_component *e;
    if (!bd || component >= OG_MAX_COMPONENTS)
        return;
    e = &bd->at[component];
    e->used = 1;
    e->cn_alpha = o->cna;
    e->cp = o->cna != 0 ? o->cnax / o->cna : 0;
    e->cn = o->cn;
    e->cm = o->cm;
    e->cside = o->side;
    e->cyaw = o->side * e->cp / d;
    e->cd_friction = o->fr;
    e->cd_pressure = o->pr;
    e->cd_base = o->ba;
    e->cd_parasitic = o->pa;
    e->cl_forcing = o->clf;
    e->cl_damping = o->cld;
}

void og_aero_compute(const og_aero_model *m, const og_aero_conditions *c, og_aero_forces *f, og_aero_breakdown *bd)
{
    og_aero_compute_stack(&m->stack, &m->parts, c, f, bd);
}

#if OG_WITH_OPENROCKET_DRAG
/* OpenRocket's damping of a rate r (over the airspeed): 3 mul r^2, at most the moment before it (the
 * bound, signed), with r's sign, 0 counting as positive. */
static inline og_real or_damping(og_real mul, og_real r, og_real bound)
{
    og_real m = RC(3.0) * mul * r * r;
    m = m < bound ? m : bound;
    return r < 0 ? -m : m;
}
#endif

/* The forces from the sums over the parts (*sum, cyaw: the fins' side forces' yaw moment) and the
 * pitch and yaw damping about the CG; what both paths of og_aero_compute_stack end with. */
static inline void forces_put(const og_aero_stack *m, const og_aero_conditions *c, const percall *q,
                              const part_out *sum, og_real cyaw, og_aero_forces *f)
{
    og_real d = m->reference_length;
    uint32_t warn = m->warnings;
    if (m->has_shoulder && q->mach > 1)
        warn |= OG_AERO_WARN_TRANSITION_SPEED;
    if (m->has_boattail && q->mach > RC(0.8))
        warn |= OG_AERO_WARN_TRANSITION_SPEED;

    /* eqs. 3.59-3.60: pitch and yaw damping about the CG (q->cg, the pivot), the body split there
     * into two parts */
    {
        og_real lf = q->cg - m->x0, la = m->x0 + m->length - q->cg, mul, r;
        lf = lf > 0 ? lf : 0;
        la = la > 0 ? la : 0;
        lf *= lf;
        la *= la;
        mul = RC(0.55) * m->body_radius * (lf * lf + la * la) / (m->reference_area * d) + sum->damp;
        r = c->pitch_rate / q->vr;
        f->pitch_damping = mul * r * og_fabs(r);
        r = c->yaw_rate / q->vr;
        f->yaw_damping = mul * r * og_fabs(r);
#if OG_WITH_OPENROCKET_DRAG
        /* OpenRocket triples the damping and holds it to the moment about the nose tip before it
         * (min(3 mul (w/v)^2, Cm), the rate's sign, 0 counting as positive): near zero incidence, or
         * for a CG far behind (its mul grows with the arm's fourth power), the moment bounds it
         * (docs/acceptance.md) */
        if (c->drag_model == OG_DRAG_OPENROCKET) {
            f->pitch_damping = or_damping(mul, c->pitch_rate / q->vr, sum->cm);
            f->yaw_damping = or_damping(mul, c->yaw_rate / q->vr, cyaw);
        }
#endif
    }

    f->cn = sum->cn;
    f->cn_alpha = sum->cna;
    f->cp = sum->cna != 0 ? sum->cnax / sum->cna : 0; /* eq. 3.29 */
    f->cm = sum->cm - f->pitch_damping;
    f->cside = sum->side;
    f->cyaw = cyaw - f->yaw_damping;
    f->cd_friction = sum->fr;
    f->cd_pressure = sum->pr;
    f->cd_base = sum->ba;
    f->cd_parasitic = sum->pa;
    f->cd = sum->fr + sum->pr + sum->ba + sum->pa;
    f->ca = axial_factor(q->aoa) * f->cd;
    f->cl_forcing = sum->clf;
    f->cl_damping = sum->cld;
    f->cl = sum->clf - sum->cld;
#if OG_WITH_OPENROCKET_DRAG
    f->reynolds = q->rf;
#else
    f->reynolds = q->re;
#endif
    if (q->aoa > RC(17.5 * OG_PI / 180.0))
        warn |= OG_AERO_WARN_LARGE_AOA;
    if (q->mach > RC(1.1))
        warn |= OG_AERO_WARN_SUPERSONIC_BODY;
    if (q->mach > RC(OG_AERO_MACH_MAX))
        warn |= OG_AERO_WARN_MACH_RANGE;
    f->warnings = warn;
}

/* Every part on its own, for the component-analysis view (bd) and for OG_DRAG_OPENROCKET (bd may be
 * NULL). */
static void compute_breakdown(const og_aero_stack *m, const og_aero_parts *P, const og_aero_conditions *c,
                              og_aero_forces *f, og_aero_breakdown *bd)
{
    shared s;
    percall q;
    part_out sum;
    og_real thrust = c->thrust_area > 0 ? c->thrust_area / m->reference_area : 0, d = m->reference_length;
    og_real cyaw = 0;
    int i;

    percall_init(&q, m, c);
    shared_init(&s, q.mach, q.aoa, c->roll_rate != 0);
    memset(&sum, 0, sizeof sum);
    if (bd)
        memset(bd, 0, sizeof *bd);
    for (i = 0; i < m->body_count + m->pod_count; i++) { /* the chain, then the pods' and boosters' bodies */
        const og_aero_body *p = &P->bodies[i < m->body_count ? i : m->pod_first + i - m->body_count];
        part_out o;
        memset(&o, 0, sizeof o);
        body_normal(m, p, &q, &o);
        body_drag(m, P, p, &q, thrust, i == m->body_count - 1, c->drag_model, &o);
        add_out(&sum, &o);
        put_row(bd, p->component, &o, d);
    }
    for (i = 0; i < m->fin_count; i++) {
        const og_aero_fin *p = &P->fins[i];
        part_out o;
        memset(&o, 0, sizeof o);
        fin_normal(p, i, &s, &q, &o);
#if OG_WITH_OPENROCKET_DRAG
        if (c->drag_model == OG_DRAG_OPENROCKET && p->type == OG_AERO_PART_TUBE_FINS) {
            og_real k = p->interference; /* OpenRocket's ring on the bore (add_tube_fins in aero.c) */
            o.cna *= k;
            o.cnax *= k;
            o.cn *= k;
            o.cm *= k;
        }
#endif
        if (m->scaled)
            fin_scale(m, &o);
        fin_drag(m, p, &q, c->drag_model, &o);
        add_out(&sum, &o);
        put_row(bd, p->component, &o, d);
        if (o.side != 0) /* side force only from 1- and 2-fin sets, at their CP */
            cyaw += o.side * o.cnax / o.cna / d;
    }
    for (i = 0; i < m->protrusion_count; i++) {
        const og_aero_protrusion *p = &P->protrusions[i];
        part_out o;
        memset(&o, 0, sizeof o);
        if (p->cd_overridden)
            o.pr = p->cd_override;
#if OG_WITH_OPENROCKET_DRAG
        else if (c->drag_model == OG_DRAG_OPENROCKET)
            o.pa = or_protrusion(m, p, &q) * m->scale_area;
#endif
        else
            o.pa = p->parasitic_area * q.stag * m->scale_area;
        add_out(&sum, &o);
        put_row(bd, p->component, &o, d);
    }
    forces_put(m, c, &q, &sum, cyaw, f);
}

void og_aero_compute_stack(const og_aero_stack *m, const og_aero_parts *P, const og_aero_conditions *c,
                           og_aero_forces *f, og_aero_breakdown *bd)
{
    shared s;
    percall q;
    part_out sum;
    og_real d = m->reference_length, ab, cyaw = 0, fcna = 0, fcnax = 0;
    int i;

    if (bd || c->drag_model) { /* OG_DRAG_OPENROCKET: part by part, OpenRocket's choices in each */
        compute_breakdown(m, P, c, f, bd);
        return;
    }
    /* the sums compiled into the stack: bodies in four numbers, fins one by one, drag by kind */
    percall_init(&q, m, c);
    shared_init(&s, q.mach, q.aoa, c->roll_rate != 0);
    sum.side = sum.clf = sum.cld = sum.damp = 0;
    for (i = 0; i < m->fin_count; i++) {
        part_out o;
        fin_normal(&P->fins[i], i, &s, &q, &o);
        fcna += o.cna;
        fcnax += o.cnax;
        sum.clf += o.clf;
        sum.cld += o.cld;
        sum.damp += o.damp;
        if (o.side != 0) { /* side force only from 1- and 2-fin sets, at their CP */
            sum.side += o.side;
            cyaw += o.side * o.cnax / o.cna;
        }
    }
    if (m->scaled) { /* a stack of fewer stages than its parts were compiled for: fin_scale on the sums */
        og_real sa = m->scale_area, sad = m->scale_moment;
        fcna *= sa;
        fcnax *= sa;
        sum.side *= sa;
        cyaw *= sa;
        sum.clf *= sad;
        sum.cld *= sad;
        sum.damp *= sad;
    }
    /* the fins' cn and cm (fin_normal's per fin) from their sums */
    {
        og_real bcna = q.sinc * m->sum_cna0 + q.lift_k * m->sum_lift;
        og_real bcnax = q.sinc * m->sum_cna0_x + q.lift_k * m->sum_lift_x;
        sum.cna = bcna + fcna;
        sum.cnax = bcnax + fcnax;
        sum.cn = bcna * q.aoa + fcna * s.alpha_cn;
        sum.cm = (bcnax * q.aoa + fcnax * s.alpha_cn) / d;
    }
    sum.fr = 0;
    for (i = 0; i < m->finish_count; i++)
        sum.fr += m->sum_friction[m->finishes[i]] * finish_cf(m, &q, m->finishes[i]);
    sum.pr = m->sum_stag * q.stag + m->sum_round * q.round_le + m->sum_base * q.base + m->sum_override;
    sum.pr += aero_lerp(m->drag_table, q.gi, q.t);
    if (m->has_bores) {
        og_real bores = 0;
        for (i = 0; i < m->fin_count; i++) {
            const og_aero_fin *p = &P->fins[i];
            if (!p->cd_overridden)
                bores += bore_drag(p, &q, m->bore_log_shift);
        }
        if (m->scaled)
            bores *= m->scale_area;
        sum.pr += bores;
    }
    ab = m->aft_base - (c->thrust_area > 0 ? c->thrust_area / m->reference_area : 0);
    sum.ba = (m->sum_base_drag + (ab > 0 ? ab : 0)) * q.base;
    sum.pa = m->sum_parasitic * q.stag;
    forces_put(m, c, &q, &sum, cyaw / d, f);
}

/* ==== equilibrium roll (3.3.3) ====================================================================== */

og_status og_aero_equilibrium_roll(const og_aero_model *m, const og_aero_conditions *c, og_real *frequency)
{
    return og_aero_equilibrium_roll_stack(&m->stack, &m->parts, c, frequency);
}

og_status og_aero_equilibrium_roll_stack(const og_aero_stack *m, const og_aero_parts *P, const og_aero_conditions *c,
                                         og_real *frequency)
{
    shared s;
    og_real M = c->mach > 0 ? c->mach : 0, a = c->aoa > 0 ? c->aoa : 0, v = og_fabs(c->velocity);
    og_num forcing = 0, lo = 0, hi, flo, fhi;
    int i, iter;

    if (!frequency)
        return OG_ERR_INVALID;
    *frequency = 0;
    if (a > RC(OG_PI))
        a = RC(OG_PI);
    if (!(v > 0))
        return OG_ERR_RANGE;
    shared_init(&s, M, a, 1);
    for (i = 0; i < m->fin_count; i++)
        if (P->fins[i].type == OG_AERO_PART_FINS)
            forcing += (fin_roll_forcing(&P->fins[i], &s, fin_cna1(&P->fins[i], &s),
                                                 c->fin_cant ? c->fin_cant[i] : P->fins[i].cant) * m->scale_moment);
    if (forcing == 0.0)
        return OG_ERR_RANGE;

    /* damping(w) - forcing, w = omega / v, rises monotonically with w (eqs. 3.69, 3.72 without the
     * stall limit, as eqs. 3.73-3.74 have none): bracket its root, then bisect */
#define DAMPING(w, out)                                                                                     \
    do {                                                                                                    \
        og_num sum_ = 0;                                                                                    \
        int j_;                                                                                             \
        for (j_ = 0; j_ < m->fin_count; j_++)                                                               \
            sum_ += (og_num)(fin_roll_damping(&P->fins[j_], &s, (og_real)(w)) * m->scale_moment);            \
        (out) = sum_ - forcing;                                                                             \
    } while (0)
    hi = forcing > 0 ? 1e-3 : -1e-3;
    flo = -forcing;
    DAMPING(hi, fhi);
    for (iter = 0; iter < 200 && (fhi > 0) == (flo > 0); iter++) {
        lo = hi;
        flo = fhi;
        hi *= 2.0;
        DAMPING(hi, fhi);
    }
    if ((fhi > 0) == (flo > 0))
        return OG_ERR_RANGE;
    for (iter = 0; iter < 200; iter++) {
        og_num mid = 0.5 * (lo + hi), fm;
        DAMPING(mid, fm);
        if ((fm > 0) == (flo > 0)) {
            lo = mid;
            flo = fm;
        } else {
            hi = mid;
        }
        if (og_fabs(hi - lo) <= 1e-12 * og_fabs(hi))
            break;
    }
#undef DAMPING
    *frequency = (og_real)(0.5 * (lo + hi) * v / (2.0 * OG_PI));
    return OG_OK;
}
