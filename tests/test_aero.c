/* Aerodynamics (chapter 3, Appendix B) against values worked out by hand from the equations for simple
 * shapes, the fin CP polynomial against its six constraints, and continuity across the transonic
 * joints. Each expected value is computed in the test from the equation it checks, written out. */
#include <math.h>
#include <string.h>
#include "og_test.h"
#include "ogive/aero.h"
#include "ogive/example.h"
#include "../src/core/aero-priv.h"

#define DEG (OG_PI / 180.0)

/* Relative tolerance for values the library computes exactly (closed forms, exact quadratures): its
 * arithmetic rounding, in float a few ulps of a chain of a dozen operations. */
#if OG_REAL_IS_FLOAT
#define TOL 5e-5
#else
#define TOL 1e-9
#endif

static og_rocket rk;
static og_layout lay;
static og_aero_model am;
static og_aero_breakdown bd;
static uint16_t stage_ix, nose_ix, tube_ix;

static uint16_t add(uint16_t parent, const og_component *c)
{
    uint16_t ix = OG_NONE;
    assert_int_equal(og_rocket_add(&rk, parent, OG_NONE, c, &ix, NULL), OG_OK);
    return ix;
}

/* A nose cone (shape, parameter, length ln, base radius r) and a body tube (length lt, radius r),
 * finish `finish` on both. */
static void build_body(og_shape shape, double k, double ln, double r, double lt, og_finish finish)
{
    og_component c;
    og_rocket_init(&rk, "test", NULL);
    assert_int_equal(og_component_defaults(&c, OG_KIND_STAGE), OG_OK);
    stage_ix = add(OG_ROOT, &c);
    assert_int_equal(og_component_defaults(&c, OG_KIND_NOSE_CONE), OG_OK);
    c.u.transition.shape = shape;
    c.u.transition.shape_parameter = (og_real)k;
    c.u.transition.length = (og_real)ln;
    c.u.transition.aft_radius = (og_real)r;
    c.u.transition.aft_radius_auto = 0;
    c.finish = finish;
    nose_ix = add(stage_ix, &c);
    assert_int_equal(og_component_defaults(&c, OG_KIND_BODY_TUBE), OG_OK);
    c.u.body_tube.length = (og_real)lt;
    c.u.body_tube.outer_radius = (og_real)r;
    c.u.body_tube.radius_auto = 0;
    c.finish = finish;
    tube_ix = add(stage_ix, &c);
}

/* A trapezoidal fin set at the aft end of the body tube. */
static uint16_t add_trapezoid(int n, double cr, double ct, double s, double xt, double t, og_cross_section cs)
{
    og_component c;
    assert_int_equal(og_component_defaults(&c, OG_KIND_TRAPEZOID_FINS), OG_OK);
    c.u.fins.count = n;
    c.u.fins.root_chord = (og_real)cr;
    c.u.fins.tip_chord = (og_real)ct;
    c.u.fins.height = (og_real)s;
    c.u.fins.sweep_length = (og_real)xt;
    c.u.fins.thickness = (og_real)t;
    c.u.fins.cross_section = cs;
    return add(tube_ix, &c);
}

static void compile(void)
{
    og_error err;
    assert_int_equal(og_layout_compute(&rk, &lay, &err), OG_OK);
    assert_int_equal(og_aero_compile(&am, &rk, &lay, &err), OG_OK);
}

static og_aero_conditions cond(double mach, double aoa)
{
    og_aero_conditions c;
    og_aero_conditions_init(&c, (og_real)mach, (og_real)340.0, (og_real)1.5e-5);
    c.aoa = (og_real)aoa;
    return c;
}

static og_aero_forces eval(const og_aero_conditions *c)
{
    og_aero_forces f;
    og_aero_compute(&am, c, &f, &bd);
    return f;
}

/* eq. 3.40 by hand: one fin's CNa at Mach m, with the reference area aref */
static double cna1_sub(double s, double area, double gamma_c, double m, double aref)
{
    double q = 1.0 - m * m, x = s * s / (area * cos(gamma_c));
    return 2.0 * OG_PI * s * s / aref / (1.0 + sqrt(1.0 + q * x * x));
}

/* integral over 0..s of (a + b y) (r + y)^n dy, with u = r + y */
static double chord_moment(double a, double b, double r, double s, int n)
{
    double a0 = a - b * r, u1 = r + s, u0 = r;
    double p1 = pow(u1, n + 1) / (n + 1) - pow(u0, n + 1) / (n + 1);
    double p2 = pow(u1, n + 2) / (n + 2) - pow(u0, n + 2) / (n + 2);
    return a0 * p1 + b * p2;
}

/* ==== body components ================================================================================ */

/* GIVEN a conical nose (L 0.1, R 0.0125) on a tube of the same radius, reference the base diameter
 * WHEN alpha -> 0 THEN the nose's CNa = 2 (A(l) - A(0)) / A_ref = 2 (eq. 3.19) at X = (l A - V)/A =
 * l - l/3 = 2l/3 (3.28), the tube adds nothing, and the rocket's CP is the nose's. */
static void test_conical_nose_cna(void **state)
{
    og_aero_conditions c = cond(0.3, 0.0);
    og_aero_forces f;
    (void)state;
    build_body(OG_SHAPE_CONICAL, 0, 0.1, 0.0125, 0.3, OG_FINISH_NORMAL);
    compile();
    f = eval(&c);
    assert_near(am.stack.reference_length, 0.025, TOL, 0);
    assert_near(am.stack.reference_area, OG_PI * 0.0125 * 0.0125, TOL, 0);
    assert_near(bd.at[nose_ix].cn_alpha, 2.0, TOL, 0);
    assert_near(bd.at[nose_ix].cp, 2.0 * 0.1 / 3.0, TOL, 0);
    assert_near(bd.at[tube_ix].cn_alpha, 0.0, 0, 1e-12);
    assert_near(f.cn_alpha, 2.0, TOL, 0);
    assert_near(f.cp, 2.0 * 0.1 / 3.0, TOL, 0);
    assert_near(f.cn, 0.0, 0, 1e-12);
}

/* GIVEN the conical nose with no length (a RockSim file's Len 0) THEN it is a disc, a tube of its base
 * radius, as OpenRocket's SymmetricComponentCalc makes it: no normal force (eq. 3.19's 2 (A(l) - A(0))
 * / A_ref = 2 does not hold for what has no length), and the rocket has none at alpha -> 0. */
static void test_nose_of_no_length(void **state)
{
    og_aero_conditions c = cond(0.3, 0.0);
    og_aero_forces f;
    (void)state;
    build_body(OG_SHAPE_CONICAL, 0, 0.0, 0.0125, 0.3, OG_FINISH_NORMAL);
    compile();
    f = eval(&c);
    assert_near(bd.at[nose_ix].cn_alpha, 0.0, 0, 1e-12);
    assert_near(f.cn_alpha, 0.0, 0, 1e-12);
}

/* GIVEN the same rocket WHEN alpha = 10 deg THEN the nose has 2 sin(a)/a (3.19) plus body lift
 * K A_plan/A_ref sin^2(a)/a with A_plan = R L (3.26), both at 2L/3 (the cone's planform centroid,
 * 3.27); the tube only lift, 1.1 (2 R l_t)/A_ref sin^2(a)/a at its middle; CN = CNa a; Cm = sum CN x/d;
 * CP by eq. 3.29. */
static void test_body_lift(void **state)
{
    double a = 10.0 * DEG, R = 0.0125, ln = 0.1, lt = 0.3, aref = OG_PI * R * R, d = 2 * R;
    double s2a = sin(a) * sin(a) / a;
    double nose = 2.0 * sin(a) / a + 1.1 * R * ln / aref * s2a, nose_x = 2.0 * ln / 3.0;
    double tube = 1.1 * 2.0 * R * lt / aref * s2a, tube_x = ln + lt / 2.0;
    og_aero_conditions c = cond(0.3, a);
    og_aero_forces f;
    (void)state;
    build_body(OG_SHAPE_CONICAL, 0, ln, R, lt, OG_FINISH_NORMAL);
    compile();
    f = eval(&c);
    assert_near(bd.at[nose_ix].cn_alpha, nose, TOL, 0);
    assert_near(bd.at[nose_ix].cp, nose_x, TOL, 0);
    assert_near(bd.at[tube_ix].cn_alpha, tube, TOL, 0);
    assert_near(bd.at[tube_ix].cp, tube_x, TOL, 0);
    assert_near(f.cn_alpha, nose + tube, TOL, 0);
    assert_near(f.cn, (nose + tube) * a, TOL, 0);
    assert_near(f.cm, (nose * nose_x + tube * tube_x) * a / d, TOL, 0);
    assert_near(f.cp, (nose * nose_x + tube * tube_x) / (nose + tube), TOL, 0);
    assert_true(f.warnings == 0);
}

/* GIVEN a conical boattail from R1 0.02 to R2 0.015 over 0.04 aft of a tube THEN CNa = 2 (A2 - A1)/A_ref
 * < 0 (3.19), its CP (l A2 - V)/(A2 - A1) (3.28) with the frustum volume V = pi l (R1^2 + R1 R2 + R2^2)/3,
 * and the pressure drag of eq. 3.88: l/(d1 - d2) = 4 > 3, none; a steeper one (l 0.008, ratio 0.8 < 1)
 * the base drag of the annulus; one in between (l 0.02, ratio 2) half of it. */
static void test_boattail(void **state)
{
    double R1 = 0.02, R2 = 0.015, lens[3] = { 0.04, 0.008, 0.02 }, factor[3] = { 0.0, 1.0, 0.5 };
    int i;
    (void)state;
    for (i = 0; i < 3; i++) {
        double l = lens[i], aref = OG_PI * R1 * R1, A1 = OG_PI * R1 * R1, A2 = OG_PI * R2 * R2;
        double V = OG_PI * l * (R1 * R1 + R1 * R2 + R2 * R2) / 3.0, x0 = 0.1 + 0.3;
        og_component c;
        og_aero_conditions cc = cond(0.5, 0.0);
        uint16_t bt;
        build_body(OG_SHAPE_OGIVE, 1, 0.1, R1, 0.3, OG_FINISH_NORMAL);
        assert_int_equal(og_component_defaults(&c, OG_KIND_TRANSITION), OG_OK);
        c.u.transition.fore_radius = (og_real)R1;
        c.u.transition.aft_radius = (og_real)R2;
        c.u.transition.fore_radius_auto = 0;
        c.u.transition.aft_radius_auto = 0;
        c.u.transition.length = (og_real)l;
        bt = add(stage_ix, &c);
        compile();
        eval(&cc);
        assert_near(bd.at[bt].cn_alpha, 2.0 * (A2 - A1) / aref, TOL, 0);
        assert_near(bd.at[bt].cp, x0 + (l * A2 - V) / (A2 - A1), 1e-6, 0);
        /* base drag at M 0.5 (3.94): 0.12 + 0.13 M^2 */
        assert_near(bd.at[bt].cd_pressure, factor[i] * (0.12 + 0.13 * 0.25) * (A1 - A2) / aref, TOL, 1e-12);
        assert_near(bd.at[bt].cd_base, (0.12 + 0.13 * 0.25) * A2 / aref, TOL, 0);
    }
}

/* ==== fins ============================================================================================ */

/* GIVEN 3 and 4 trapezoidal fins (Cr 0.05, Ct 0.03, s 0.04, sweep 0.02) on a 25 mm body WHEN M = 0
 * THEN CNa and CP are Barrowman's closed forms: (CNa)_F = [1 + R/(s+R)] 4N (s/d)^2 /
 * (1 + sqrt(1 + (2 L_F/(Cr+Ct))^2)), L_F the midchord line's length, and
 * X_F = X_B + X_t (Cr+2Ct)/(3(Cr+Ct)) + ((Cr+Ct) - Cr Ct/(Cr+Ct))/6 (3.33-3.34). */
static void test_fins_barrowman(void **state)
{
    double cr = 0.05, ct = 0.03, s = 0.04, xt = 0.02, R = 0.0125, d = 0.025;
    double lf = sqrt(s * s + (xt + ct / 2 - cr / 2) * (xt + ct / 2 - cr / 2));
    int n;
    (void)state;
    for (n = 3; n <= 4; n++) {
        double cna = (1.0 + R / (s + R)) * 4.0 * n * (s / d) * (s / d) / (1.0 + sqrt(1.0 + pow(2.0 * lf / (cr + ct), 2)));
        double xb = 0.1 + 0.3 - cr;
        double xf = xb + xt / 3.0 * (cr + 2 * ct) / (cr + ct) + ((cr + ct) - cr * ct / (cr + ct)) / 6.0;
        og_aero_conditions c = cond(0.0, 0.0);
        og_aero_forces f;
        uint16_t fins;
        build_body(OG_SHAPE_CONICAL, 0, 0.1, R, 0.3, OG_FINISH_NORMAL);
        fins = add_trapezoid(n, cr, ct, s, xt, 0.003, OG_SECTION_SQUARE);
        compile();
        f = eval(&c);
        assert_near(bd.at[fins].cn_alpha, cna, TOL, 0);
        assert_near(bd.at[fins].cp, xf, TOL, 0);
        /* the whole rocket by eq. 3.29: nose CNa 2 at 2L/3 */
        assert_near(f.cn_alpha, 2.0 + cna, TOL, 0);
        assert_near(f.cp, (2.0 * 0.2 / 3.0 + cna * xf) / (2.0 + cna), TOL, 0);
    }
}

/* GIVEN the fins above WHEN M = 0.6 THEN eq. 3.40 with beta^2 = 1 - M^2 and the midchord sweep
 * atan((X_t + Ct/2 - Cr/2)/s); N/2 of it (3.53) times K_T(B) = 1 + R/(s+R) (3.56); and the CP moves
 * with the polynomial of eq. 3.36. */
static void test_fins_subsonic_mach(void **state)
{
    double cr = 0.05, ct = 0.03, s = 0.04, xt = 0.02, R = 0.0125, aref = OG_PI * R * R;
    double area = (cr + ct) / 2 * s, gc = atan((xt + ct / 2 - cr / 2) / s);
    og_aero_conditions c = cond(0.6, 0.0);
    uint16_t fins;
    (void)state;
    build_body(OG_SHAPE_CONICAL, 0, 0.1, R, 0.3, OG_FINISH_NORMAL);
    fins = add_trapezoid(3, cr, ct, s, xt, 0.003, OG_SECTION_SQUARE);
    compile();
    eval(&c);
    assert_near(bd.at[fins].cn_alpha, 1.5 * (1.0 + R / (s + R)) * cna1_sub(s, area, gc, 0.6, aref), TOL, 0);
}

/* eq. 3.35 and its Mach derivative for aspect ratio ar */
static double cp_f(double ar, double m)
{
    double b = sqrt(m * m - 1.0);
    return (ar * b - 0.67) / (2.0 * ar * b - 1.0);
}

static double cp_fd(double ar, double m)
{
    double b = sqrt(m * m - 1.0), q = 2.0 * ar * b - 1.0;
    return 0.34 * ar / (q * q) * m / b; /* d/dbeta [(Rb - 0.67)/(2Rb - 1)] = 0.34 R/(2Rb-1)^2, dbeta/dM = M/beta */
}

/* GIVEN a fin of aspect ratio 2 s^2 / A = 1.2 (Cr = Ct = 0.05, s = 0.03) THEN the CP polynomial of
 * eq. 3.36 meets its six constraints: p(0.5) = 0.25, p'(0.5) = 0, p(2) = f(2), p'(2) = f'(2), p''(2) =
 * p'''(2) = 0 with f of eq. 3.35; and the model's fin CP at Mach 0.4, 1.2 and 2.5 is the MAC leading
 * edge plus 0.25, p(1.2) and f(2.5) MAC lengths. */
static void test_fin_cp_polynomial(void **state)
{
    const og_aero_fin *p = NULL;
    double ar = 1.2, h, pv, pd, pdd, pddd, mach[3] = { 0.4, 1.2, 2.5 };
    uint16_t fins;
    int i;
    (void)state;
    build_body(OG_SHAPE_CONICAL, 0, 0.1, 0.0125, 0.3, OG_FINISH_NORMAL);
    fins = add_trapezoid(3, 0.05, 0.05, 0.03, 0.02, 0.003, OG_SECTION_SQUARE);
    compile();
    for (i = 0; i < am.parts.fin_count; i++)
        if (am.parts.fins[i].component == fins)
            p = &am.parts.fins[i];
    assert_non_null(p);
    assert_near(p->aspect_ratio, ar, TOL, 0);
    /* p(M) = f2 + f2' h + a4 h^4 + a5 h^5, h = M - 2 */
#define P(h) ((double)p->cp_f2 + (double)p->cp_f2d * (h) + (double)p->cp_a4 * pow(h, 4) + (double)p->cp_a5 * pow(h, 5))
#define PD(h) ((double)p->cp_f2d + 4.0 * (double)p->cp_a4 * pow(h, 3) + 5.0 * (double)p->cp_a5 * pow(h, 4))
    h = 0.0;
    pv = P(h);
    pd = PD(h);
    pdd = 12.0 * (double)p->cp_a4 * h * h + 20.0 * (double)p->cp_a5 * h * h * h;
    pddd = 24.0 * (double)p->cp_a4 * h + 60.0 * (double)p->cp_a5 * h * h;
    assert_near(pv, cp_f(ar, 2.0), TOL, 0);
    assert_near(pd, cp_fd(ar, 2.0), TOL, 0);
    assert_near(pdd, 0.0, 0, 1e-12);
    assert_near(pddd, 0.0, 0, 1e-12);
    h = -1.5;
    assert_near(P(h), 0.25, 0, 10 * TOL);
    assert_near(PD(h), 0.0, 0, 10 * TOL);
    for (i = 0; i < 3; i++) {
        og_aero_conditions c = cond(mach[i], 0.0);
        double m = mach[i], frac = m <= 0.5 ? 0.25 : m >= 2.0 ? cp_f(ar, m) : P(m - 2.0);
        eval(&c);
        assert_near(bd.at[fins].cp, (double)p->mac_x + frac * (double)p->mac_length, TOL, 0);
    }
#undef P
#undef PD
}

/* GIVEN the fins of test_fins_barrowman WHEN M = 2 and alpha = 3 deg THEN one fin's CNa is
 * A_fin/A_ref (K1 + K2 a + K3 a^2) (3.49) with K1..K3 of eqs. 3.42-3.44, times N/2 and K_T(B). */
static void test_fins_supersonic(void **state)
{
    double cr = 0.05, ct = 0.03, s = 0.04, xt = 0.02, R = 0.0125, aref = OG_PI * R * R, m = 2.0, a = 3.0 * DEG;
    double g = 1.4, b = sqrt(m * m - 1.0), area = (cr + ct) / 2 * s;
    double k1 = 2.0 / b, k2 = ((g + 1) * pow(m, 4) - 4 * b * b) / (4 * pow(b, 4));
    double k3 = ((g + 1) * pow(m, 8) + (2 * g * g - 7 * g - 5) * pow(m, 6) + 10 * (g + 1) * pow(m, 4) + 8) / (6 * pow(b, 7));
    og_aero_conditions c = cond(m, a);
    uint16_t fins;
    (void)state;
    build_body(OG_SHAPE_CONICAL, 0, 0.1, R, 0.3, OG_FINISH_NORMAL);
    fins = add_trapezoid(4, cr, ct, s, xt, 0.003, OG_SECTION_SQUARE);
    compile();
    eval(&c);
    assert_near(bd.at[fins].cn_alpha, 2.0 * (1.0 + R / (s + R)) * area / aref * (k1 + k2 * a + k3 * a * a), TOL, 0);
    /* the normal force: CNa times alpha */
    assert_near(bd.at[fins].cn, (double)bd.at[fins].cn_alpha * a, TOL, 0);
}

/* GIVEN one and two fins at rotation 0 THEN CNa follows sum sin^2(theta - phi_k) (3.52): none with
 * the airflow in the fins' plane (theta 0), N at right angles (theta 90 deg), 2 sin^2 30 = 0.5 of one
 * fin's for a pair at theta 30 deg; the side force sum sin cos (1 fin at 45 deg: 1/2). Three and four
 * fins do not depend on theta (3.53); 5..9 parallel fins scale by 0.948, 0.913, 0.854, 0.810, 0.75 (3.54). */
static void test_fin_count_and_roll(void **state)
{
    double cr = 0.05, ct = 0.03, s = 0.04, xt = 0.02, R = 0.0125, aref = OG_PI * R * R, K = 1.0 + R / (s + R);
    double area = (cr + ct) / 2 * s, gc = atan((xt + ct / 2 - cr / 2) / s);
    double one = K * cna1_sub(s, area, gc, 0.3, aref), a = 2.0 * DEG;
    double factors[5] = { 0.948, 0.913, 0.854, 0.810, 0.75 };
    int n;
    uint16_t fins;
    og_aero_conditions c = cond(0.3, a);
    (void)state;

    build_body(OG_SHAPE_CONICAL, 0, 0.1, R, 0.3, OG_FINISH_NORMAL);
    fins = add_trapezoid(1, cr, ct, s, xt, 0.003, OG_SECTION_SQUARE);
    compile();
    c.theta = 0;
    eval(&c);
    assert_near(bd.at[fins].cn_alpha, 0.0, 0, 1e-12);
    c.theta = (og_real)(90 * DEG);
    eval(&c);
    assert_near(bd.at[fins].cn_alpha, one, TOL, 0);
    c.theta = (og_real)(45 * DEG);
    eval(&c);
    assert_near(bd.at[fins].cn_alpha, 0.5 * one, TOL, 1e-12);
    assert_near(bd.at[fins].cside, 0.5 * one * a, TOL, 1e-12);

    build_body(OG_SHAPE_CONICAL, 0, 0.1, R, 0.3, OG_FINISH_NORMAL);
    fins = add_trapezoid(2, cr, ct, s, xt, 0.003, OG_SECTION_SQUARE);
    compile();
    c.theta = (og_real)(30 * DEG);
    eval(&c);
    assert_near(bd.at[fins].cn_alpha, 2.0 * 0.25 * one, 2 * TOL, 1e-12);

    for (n = 3; n <= 9; n++) {
        double expect = 0.5 * n * one * (n >= 5 ? factors[n - 5] : 1.0);
        build_body(OG_SHAPE_CONICAL, 0, 0.1, R, 0.3, OG_FINISH_NORMAL);
        fins = add_trapezoid(n, cr, ct, s, xt, 0.003, OG_SECTION_SQUARE);
        compile();
        c.theta = 0;
        eval(&c);
        assert_near(bd.at[fins].cn_alpha, expect, TOL, 0);
        assert_near(bd.at[fins].cside, 0.0, 0, 1e-12);
        c.theta = (og_real)0.7;
        eval(&c);
        assert_near(bd.at[fins].cn_alpha, expect, TOL, 0);
        assert_true(((am.stack.warnings & OG_AERO_WARN_MANY_FINS) != 0) == (n > 8));
    }
}

/* GIVEN three elliptical fins (Cr 0.06, s 0.05) THEN CNa from eq. 3.40 with A = pi Cr s / 4 and no
 * sweep, the CP at the MAC quarter chord (MAC 8 Cr/(3 pi), its leading edge (Cr - MAC)/2), and the roll
 * damping sum of eq. 3.71, Cr (pi/4 r^2 s + 2/3 r s^2 + pi/16 s^3). */
static void test_elliptical_fins(void **state)
{
    double cr = 0.06, s = 0.05, R = 0.0125, aref = OG_PI * R * R, d = 2 * R, area = OG_PI * cr * s / 4;
    double mac = 8.0 * cr / (3.0 * OG_PI), le = (cr - mac) / 2.0, xf = 0.4 - cr;
    double sum = cr * (OG_PI / 4 * R * R * s + 2.0 / 3.0 * R * s * s + OG_PI / 16 * s * s * s);
    double w = 20.0, m = 0.3, v = m * 340.0, beta = sqrt(1 - m * m);
    og_component c;
    og_aero_conditions cc = cond(m, 0.0);
    uint16_t fins;
    (void)state;
    build_body(OG_SHAPE_CONICAL, 0, 0.1, R, 0.3, OG_FINISH_NORMAL);
    assert_int_equal(og_component_defaults(&c, OG_KIND_ELLIPTICAL_FINS), OG_OK);
    c.u.fins.count = 3;
    c.u.fins.root_chord = (og_real)cr;
    c.u.fins.height = (og_real)s;
    fins = add(tube_ix, &c);
    compile();
    cc.roll_rate = (og_real)w;
    eval(&cc);
    assert_near(bd.at[fins].cn_alpha, 1.5 * (1.0 + R / (s + R)) * cna1_sub(s, area, 0.0, m, aref), TOL, 0);
    assert_near(bd.at[fins].cp, xf + le + 0.25 * mac, TOL, 0);
    /* eq. 3.69: N CNa0 omega / (A_ref d v) sum, CNa0 = 2 pi / beta */
    assert_near(bd.at[fins].cl_damping, 3.0 * 2.0 * OG_PI / beta * w / (aref * d * v) * sum, TOL, 0);
}

/* GIVEN three trapezoidal fins canted 2 deg THEN the roll forcing of eq. 3.66, N (y_MAC + r) CNa1 delta / d
 * with y_MAC = s (Cr + 2Ct) / (3 (Cr + Ct)) (3.33); at a roll rate of 10 rad/s the damping of eq. 3.69
 * with the trapezoid's sum of eq. 3.70 at Mach 0.3, and of eq. 3.72 at Mach 2 with the strip pressure
 * K1 eta + K2 eta^2 + K3 eta^3, eta = omega xi / v (the sums of c xi^n integrated exactly); the
 * equilibrium roll of eq. 3.73 (with the arm y_MAC + r of eq. 3.66 it is derived from). */
static void test_roll(void **state)
{
    double cr = 0.05, ct = 0.03, s = 0.04, xt = 0.02, R = 0.0125, aref = OG_PI * R * R, d = 2 * R, N = 3;
    double area = (cr + ct) / 2 * s, gc = atan((xt + ct / 2 - cr / 2) / s), delta = 2.0 * DEG, w = 10.0;
    double ymac = s / 3.0 * (cr + 2 * ct) / (cr + ct);
    double s2 = (cr + ct) / 2 * R * R * s + (cr + 2 * ct) / 3 * R * s * s + (cr + 3 * ct) / 12 * s * s * s; /* 3.70 */
    double bslope = (ct - cr) / s;
    og_aero_conditions c = cond(0.3, 0.0);
    og_real freq = 0;
    uint16_t fins;
    (void)state;
    build_body(OG_SHAPE_CONICAL, 0, 0.1, R, 0.3, OG_FINISH_NORMAL);
    fins = add_trapezoid(3, cr, ct, s, xt, 0.003, OG_SECTION_SQUARE);
    rk.components[fins].u.fins.cant = (og_real)delta;
    compile();
    assert_near(chord_moment(cr, bslope, R, s, 2), s2, 1e-12, 0); /* the exact integral agrees with 3.70 */
    {
        double m = 0.3, v = m * 340.0, beta = sqrt(1 - m * m), cna1 = cna1_sub(s, area, gc, m, aref);
        double fexp;
        c.roll_rate = (og_real)w;
        eval(&c);
        assert_near(bd.at[fins].cl_forcing, N * (ymac + R) * cna1 * delta / d, TOL, 0);
        assert_near(bd.at[fins].cl_damping, N * 2 * OG_PI / beta * w / (aref * d * v) * s2, TOL, 0);
        /* eq. 3.73 with the arm y_MAC + r: A_ref beta v (y_MAC + r) CNa1 delta / (4 pi^2 sum) */
        fexp = aref * beta * v * (ymac + R) * cna1 * delta / (4 * OG_PI * OG_PI * s2);
        assert_int_equal(og_aero_equilibrium_roll(&am, &c, &freq), OG_OK);
        assert_near(freq, fexp, 1e-6, 0);
    }
    {
        double m = 2.0, v = m * 340.0, g = 1.4, b = sqrt(m * m - 1.0), q = w / v;
        double k1 = 2.0 / b, k2 = ((g + 1) * pow(m, 4) - 4 * b * b) / (4 * pow(b, 4));
        double k3 = ((g + 1) * pow(m, 8) + (2 * g * g - 7 * g - 5) * pow(m, 6) + 10 * (g + 1) * pow(m, 4) + 8) / (6 * pow(b, 7));
        double sum = k1 * q * chord_moment(cr, bslope, R, s, 2) + k2 * q * q * chord_moment(cr, bslope, R, s, 3) +
                     k3 * q * q * q * chord_moment(cr, bslope, R, s, 4);
        c = cond(m, 0.0);
        c.roll_rate = (og_real)w;
        eval(&c);
        assert_near(bd.at[fins].cl_damping, N / (aref * d) * sum, TOL, 0);
        /* supersonic: the forcing uses eq. 3.49's CNa1 at alpha 0, A_fin/A_ref K1 */
        assert_near(bd.at[fins].cl_forcing, N * (ymac + R) * area / aref * k1 * delta / d, TOL, 0);
        assert_int_equal(og_aero_equilibrium_roll(&am, &c, &freq), OG_OK);
        assert_true(freq > 0);
    }
    /* no cant: nothing to balance */
    rk.components[fins].u.fins.cant = 0;
    compile();
    assert_int_equal(og_aero_equilibrium_roll(&am, &c, &freq), OG_ERR_RANGE);
}

/* GIVEN the fin set of test_roll, CG at 0.25 m, pitch rate 2 rad/s and yaw rate -1 rad/s at 34 m/s THEN
 * the damping of eqs. 3.59-3.60: 0.55 r_avg (l_fore^4 + l_aft^4)/(A_ref d) + 0.6 min(N,4) A_fin xi^3 /
 * (A_ref d), times (omega/v)^2 with the rate's sign, xi from the CG to the fin's MAC midchord, r_avg the
 * planform area over twice the length; subtracted from Cm and Cyaw. */
static void test_pitch_damping(void **state)
{
    double cr = 0.05, ct = 0.03, s = 0.04, xt = 0.02, R = 0.0125, aref = OG_PI * R * R, d = 2 * R;
    double area = (cr + ct) / 2 * s, cg = 0.25, L = 0.4, v = 0.1 * 340.0;
    double rav = (R * 0.1 + 2 * R * 0.3) / (2 * L);
    double mac = 2.0 / 3.0 * (cr * cr + cr * ct + ct * ct) / (cr + ct), le = xt / 3.0 * (cr + 2 * ct) / (cr + ct);
    double xi = (0.4 - cr) + le + mac / 2 - cg;
    double mul = 0.55 * rav * (pow(cg, 4) + pow(L - cg, 4)) / (aref * d) + 0.6 * 3 * area * pow(xi, 3) / (aref * d);
    og_aero_conditions c = cond(0.1, 1.0 * DEG);
    og_aero_forces f0, f;
    (void)state;
    build_body(OG_SHAPE_CONICAL, 0, 0.1, R, 0.3, OG_FINISH_NORMAL);
    add_trapezoid(3, cr, ct, s, xt, 0.003, OG_SECTION_SQUARE);
    compile();
    c.cg = (og_real)cg;
    f0 = eval(&c);
    c.pitch_rate = 2.0;
    c.yaw_rate = -1.0;
    f = eval(&c);
    assert_near(f.pitch_damping, mul * pow(2.0 / v, 2), 1e-6, 0);
    assert_near(f.yaw_damping, -mul * pow(1.0 / v, 2), 1e-6, 0);
    assert_near(f.cm, (double)f0.cm - (double)f.pitch_damping, TOL, 1e-15);
    assert_near(f.cyaw, (double)f0.cyaw - (double)f.yaw_damping, TOL, 1e-15);
}

#if OG_WITH_OPENROCKET_DRAG
/* GIVEN test_pitch_damping's rocket under OG_DRAG_OPENROCKET THEN OpenRocket 24's damping
 * (BarrowmanCalculator.calculateDampingMoments): about its pitch centre, which its simulation never
 * sets, so the nose tip whatever the CG: 3 (0.55 r_avg (0^4 + L^4)/(A_ref d) + 0.6 min(N,4) A_fin
 * xi^3 / (A_ref d)) (omega/v)^2, xi from the nose tip to the MAC midchord; clamped to the moment about
 * the nose tip before the damping (its sign the rate's), the yaw to the fins' yaw moment (none from
 * 3 fins). */
static void test_openrocket_pitch_damping(void **state)
{
    double cr = 0.05, ct = 0.03, s = 0.04, xt = 0.02, R = 0.0125, aref = OG_PI * R * R, d = 2 * R;
    double area = (cr + ct) / 2 * s, L = 0.4, v = 0.1 * 340.0;
    double rav = (R * 0.1 + 2 * R * 0.3) / (2 * L);
    double mac = 2.0 / 3.0 * (cr * cr + cr * ct + ct * ct) / (cr + ct), le = xt / 3.0 * (cr + 2 * ct) / (cr + ct);
    double xi = (0.4 - cr) + le + mac / 2;
    double mul = 3 * (0.55 * rav * pow(L, 4) / (aref * d) + 0.6 * 3 * area * pow(xi, 3) / (aref * d));
    og_aero_conditions c = cond(0.1, 1.0 * DEG);
    og_aero_forces f0, f;
    (void)state;
    build_body(OG_SHAPE_CONICAL, 0, 0.1, R, 0.3, OG_FINISH_NORMAL);
    add_trapezoid(3, cr, ct, s, xt, 0.003, OG_SECTION_SQUARE);
    compile();
    c.drag_model = OG_DRAG_OPENROCKET;
    c.cg = (og_real)0.25;
    f0 = eval(&c);
    /* no rate: the moment about the tip of the incidence alone, the clamp's bound */
    assert_near(f0.cm, (double)f0.cn * (double)f0.cp / d, 10 * TOL, 0);
    c.pitch_rate = 2.0;
    c.yaw_rate = -1.0;
    f = eval(&c);
    /* below the clamp here: mul (2/v)^2 = 0.25 against a moment of about 2 */
    assert_true(mul * pow(2.0 / v, 2) < 0.5 * (double)f0.cm);
    assert_near(f.pitch_damping, mul * pow(2.0 / v, 2), 1e-6, 0);
    assert_near(f.yaw_damping, 0, 1e-12, 0);
    assert_near(f.cm, (double)f0.cm - (double)f.pitch_damping, TOL, 1e-15);
    /* the CG does not move it */
    c.cg = (og_real)0.30;
    f = eval(&c);
    assert_near(f.pitch_damping, mul * pow(2.0 / v, 2), 1e-6, 0);
    /* at 0.1 deg and -8 rad/s, mul (8/v)^2 = 4 is beyond the moment: the moment, with the rate's sign */
    c = cond(0.1, 0.1 * DEG);
    c.drag_model = OG_DRAG_OPENROCKET;
    c.cg = (og_real)0.25;
    f0 = eval(&c);
    c.pitch_rate = -8.0;
    f = eval(&c);
    assert_true(mul * pow(8.0 / v, 2) > 2 * (double)f0.cm && f0.cm > 0);
    assert_near(f.pitch_damping, -(double)f0.cm, TOL, 1e-15);
    assert_near(f.cm, 2 * (double)f0.cm, TOL, 1e-15);
}
#endif

/* GIVEN the fin set of test_fins_barrowman given as a free-form outline THEN the same CNa, CP and drag. */
static void test_freeform_equals_trapezoid(void **state)
{
    double cr = 0.05, ct = 0.03, s = 0.04, xt = 0.02;
    og_aero_conditions c = cond(0.7, 3 * DEG);
    og_aero_component a, b;
    og_component fc;
    og_fin_point p[4];
    uint16_t fins;
    (void)state;
    build_body(OG_SHAPE_CONICAL, 0, 0.1, 0.0125, 0.3, OG_FINISH_NORMAL);
    fins = add_trapezoid(3, cr, ct, s, xt, 0.003, OG_SECTION_ROUNDED);
    compile();
    eval(&c);
    a = bd.at[fins];
    build_body(OG_SHAPE_CONICAL, 0, 0.1, 0.0125, 0.3, OG_FINISH_NORMAL);
    assert_int_equal(og_component_defaults(&fc, OG_KIND_FREEFORM_FINS), OG_OK);
    fc.u.fins.count = 3;
    fc.u.fins.thickness = (og_real)0.003;
    fc.u.fins.cross_section = OG_SECTION_ROUNDED;
    p[0].x = 0;
    p[0].y = 0;
    p[1].x = (og_real)xt;
    p[1].y = (og_real)s;
    p[2].x = (og_real)(xt + ct);
    p[2].y = (og_real)s;
    p[3].x = (og_real)cr;
    p[3].y = 0;
    fins = add(tube_ix, &fc);
    assert_int_equal(og_rocket_set_fin_points(&rk, fins, p, 4, NULL), OG_OK);
    compile();
    eval(&c);
    b = bd.at[fins];
    assert_near(b.cn_alpha, a.cn_alpha, TOL, 0);
    assert_near(b.cp, a.cp, TOL, 0);
    assert_near(b.cd_friction, a.cd_friction, TOL, 0);
    assert_near(b.cd_pressure, a.cd_pressure, TOL, 0);
}

/* GIVEN six tube fins (length 0.08, outer radius 12.5 mm, wall 0.3 mm) on a 25 mm body THEN each is a
 * ring wing: CNa = 2 pi^2 r c AR'/(1 + AR') / A_ref, AR = 2 r / c, AR' = 2 AR / pi, r the mean radius,
 * at the quarter chord (the documented approximation of aero.c), and the warning says so. */
static void test_tube_fins(void **state)
{
    double R = 0.0125, c0 = 0.08, ro = 0.0125, ri = ro - 0.0003, rm = (ro + ri) / 2, aref = OG_PI * R * R;
    double ar = 2 * rm / c0, arp = 2 * ar / OG_PI, cna = 2 * OG_PI * OG_PI * rm * c0 * arp / (1 + arp) / aref;
    og_component c;
    og_aero_conditions cc = cond(0.3, 0);
    uint16_t tf;
    (void)state;
    build_body(OG_SHAPE_OGIVE, 1, 0.1, R, 0.3, OG_FINISH_NORMAL);
    assert_int_equal(og_component_defaults(&c, OG_KIND_TUBE_FINS), OG_OK);
    c.u.tube_fins.radius_auto = 0;
    c.u.tube_fins.outer_radius = (og_real)ro;
    tf = add(tube_ix, &c);
    compile();
    eval(&cc);
    assert_near(bd.at[tf].cn_alpha, 6 * cna, TOL, 0);
    assert_near(bd.at[tf].cp, 0.4 - c0 + 0.25 * c0, TOL, 0);
    assert_true(am.stack.warnings & OG_AERO_WARN_TUBE_FINS);
    assert_true(bd.at[tf].cd_friction > 0 && bd.at[tf].cd_pressure > 0);
}

/* ==== drag ============================================================================================ */

/* GIVEN chosen Reynolds numbers THEN eq. 3.81: 1.48e-2 below 1e4 (continuous with 3.78 there to 0.2 %),
 * 1/(1.50 ln R - 5.6)^2 above; with 60 um roughness on 1 m the roughness limit 0.032 (R_s/L)^0.2 =
 * 0.004579 (3.80) takes over where it is the larger: at R 5e5 the turbulent 0.004948 holds, at 1e6 and
 * 1e8 the limit. (The two cross at R 7.9e5; eq. 3.79 puts the switch at R_crit = 51 (R_s/L)^-1.039 =
 * 1.25e6, where 3.78 has fallen to 0.004184, a 9 % jump; the larger-of-the-two rule the text gives
 * after eq. 3.84 is used instead and is continuous.) Compressibility: 1 - 0.1 M^2 (3.82) at M 0.5,
 * (1 + 0.15 M^2)^-0.58 (3.83) and 1/(1 + 0.18 M^2) (3.84) at M 2, and the mean of 3.82 and 3.83 at M 1
 * (the 0.9-1.1 blend). */
static void test_skin_friction(void **state)
{
    double t1e6 = 1.0 / pow(1.5 * log(1e6) - 5.6, 2), t1e8 = 1.0 / pow(1.5 * log(1e8) - 5.6, 2);
    double rough = 0.032 * pow(60e-6 / 1.0, 0.2);
    (void)state;
    assert_near(og_aero_skin_friction((og_real)5e3, 0, 0, 1), 1.48e-2, TOL, 0);
    assert_near(og_aero_skin_friction((og_real)1e4, 0, 0, 1), 1.48e-2, 2e-3, 0);
    assert_near(og_aero_skin_friction((og_real)1e6, 0, 0, 1), t1e6, TOL, 0);
    assert_near(t1e6, 0.0043723, 1e-4, 0); /* by hand: 1/(20.7233 - 5.6)^2 */
    assert_near(rough, 0.004579, 1e-3, 0);
    assert_near(og_aero_skin_friction((og_real)5e5, 0, (og_real)60e-6, 1), 1.0 / pow(1.5 * log(5e5) - 5.6, 2), TOL, 0);
    assert_true(1.0 / pow(1.5 * log(5e5) - 5.6, 2) > rough);
    assert_near(og_aero_skin_friction((og_real)1e6, 0, (og_real)60e-6, 1), rough, TOL, 0);
    assert_true(rough > t1e6);
    assert_near(og_aero_skin_friction((og_real)1e8, 0, (og_real)60e-6, 1), rough, TOL, 0);
    assert_true(rough > t1e8);
    assert_near(og_aero_skin_friction((og_real)1e6, (og_real)0.5, 0, 1), t1e6 * (1 - 0.1 * 0.25), TOL, 0);
    assert_near(og_aero_skin_friction((og_real)1e6, (og_real)2.0, 0, 1), t1e6 * pow(1 + 0.15 * 4, -0.58), TOL, 0);
    assert_near(og_aero_skin_friction((og_real)1e8, (og_real)2.0, (og_real)60e-6, 1),
                rough / (1 + 0.18 * 4) > t1e8 * pow(1.6, -0.58) ? rough / (1 + 0.18 * 4) : t1e8 * pow(1.6, -0.58), TOL, 0);
    assert_near(og_aero_skin_friction((og_real)1e6, (og_real)1.0, 0, 1), t1e6 * 0.5 * (0.9 + pow(1.15, -0.58)), TOL, 0);
}

/* GIVEN a conical nose (L 0.1) on a 0.3 m tube, R 12.5 mm, polished (2 um) THEN the friction drag of
 * eq. 3.85: Cf (1 + 1/(2 f_B)) A_wet / A_ref, f_B = 0.4 / 0.025 = 16, A_wet = pi R sqrt(R^2 + L^2) +
 * 2 pi R l_t, with Cf turbulent at R 1e6 and roughness-limited at R 1e8, both at Mach 0.3. */
static void test_friction_drag(void **state)
{
    double R = 0.0125, L = 0.1, lt = 0.3, aref = OG_PI * R * R, m = 0.3;
    double wet = OG_PI * R * sqrt(R * R + L * L) + 2 * OG_PI * R * lt, corr = 1 + 1 / (2.0 * 16.0);
    double cf6 = 1.0 / pow(1.5 * log(1e6) - 5.6, 2) * (1 - 0.1 * m * m);
    double cf8 = 0.032 * pow(2e-6 / 0.4, 0.2) * (1 - 0.1 * m * m);
    og_aero_conditions c = cond(m, 0);
    og_aero_forces f;
    (void)state;
    build_body(OG_SHAPE_CONICAL, 0, L, R, lt, OG_FINISH_POLISHED);
    compile();
    c.reynolds = (og_real)1e6;
    f = eval(&c);
    assert_near(f.reynolds, 1e6, TOL, 0);
    assert_near(f.cd_friction, cf6 * corr * wet / aref, 10 * TOL, 0);
    c.reynolds = (og_real)1e8;
    f = eval(&c);
    assert_near(f.cd_friction, cf8 * corr * wet / aref, 10 * TOL, 0);
    /* the Reynolds number from v L / nu when none is given */
    c.reynolds = 0;
    f = eval(&c);
    assert_near(f.reynolds, m * 340.0 * 0.4 / 1.5e-5, TOL, 0);
}

/* eqs. 3.78-3.81 by hand below Mach 0.9: the larger of the turbulent Cf at Reynolds number re and the
 * roughness limit of height k on length len, both with 1 - 0.1 M^2 (eqs. 3.82, 3.84) */
static double cf_by_hand(double re, double m, double k, double len)
{
    double turb = 1.0 / pow(1.5 * log(re) - 5.6, 2), rough = 0.032 * pow(k / len, 0.2);
    return (turb > rough ? turb : rough) * (1 - 0.1 * m * m);
}

/* GIVEN the nose (L 0.1) and tube (0.3 m, R 12.5 mm) of test_friction_drag with three trapezoidal fins
 * at its aft end whose tips reach 20 mm past it (root 50 mm from 0.35 m, sweep 40 mm, tip 30 mm: the
 * tips' trailing edges at 0.42 m), every part of one finish, at Mach 0.3 (v 102 m/s, nu 1.5e-5 m^2/s,
 * v L / nu computed) WHEN the drag is OpenRocket's THEN the friction's Reynolds number and roughness
 * limit (eqs. 3.78-3.81) take the length of all the parts' bounds, 0.42 m (OpenRocket's
 * getLengthAerodynamic), and the body's correction is its 1 + 1 / (2 fB), fB = (0.4 m + 0.1 mm) / R;
 * under the specification both take the body's 0.4 m and fB = L / d, as before. The friction (eq. 3.85)
 * is Cf times that correction times the body's wetted area, plus Cf times the fins' (1 + 2 t / c_MAC)
 * 2 N A, over A_ref. Polished (2 um) the turbulent Cf rules, rough (500 um) the roughness limit. A
 * Reynolds number given is the friction's. Tolerance: rounding (the same closed forms). */
static void test_openrocket_friction_length(void **state)
{
    const double R = 0.0125, L = 0.1, lt = 0.3, cr = 0.05, ct = 0.03, s = 0.03, xt = 0.04, t = 0.002, m = 0.3;
    const double v = m * 340.0, nu = 1.5e-5, lb = 0.4, lor = 0.35 + xt + ct;
    const double aref = OG_PI * R * R, wet = OG_PI * R * sqrt(R * R + L * L) + 2 * OG_PI * R * lt;
    const double mac = 2.0 / 3.0 * (cr + ct - cr * ct / (cr + ct)), fins = (1 + 2 * t / mac) * 2 * 3 * 0.5 * (cr + ct) * s;
    const og_finish finish[2] = { OG_FINISH_POLISHED, OG_FINISH_ROUGH };
    const double k[2] = { 2e-6, 500e-6 };
    int i;
    (void)state;
    (void)nu;
    assert_near(lor, 0.42, 1e-12, 0);
    for (i = 0; i < 2; i++) {
        og_aero_conditions c = cond(m, 0);
        og_aero_forces f;
        double cf;
        uint16_t fx;
        build_body(OG_SHAPE_CONICAL, 0, L, R, lt, finish[i]);
        fx = add_trapezoid(3, cr, ct, s, xt, t, OG_SECTION_SQUARE);
        og_rocket_get(&rk, fx)->finish = (uint8_t)finish[i];
        compile();
        assert_near(lay.at[fx].x, 0.35, TOL, 0);
#if OG_WITH_OPENROCKET_DRAG
        c.drag_model = OG_DRAG_OPENROCKET;
        f = eval(&c);
        cf = cf_by_hand(v * lor / nu, m, k[i], lor);
        assert_near(f.reynolds, v * lor / nu, TOL, 0);
        assert_near(f.cd_friction, cf * ((1 + R / (2 * (lb + 1e-4))) * wet + fins) / aref, 10 * TOL, 0);
        /* the roughness limit rules the rough finish only */
        assert_true((i == 1) == (0.032 * pow(k[i] / lor, 0.2) > 1.0 / pow(1.5 * log(v * lor / nu) - 5.6, 2)));
        /* given, the Reynolds number is the friction's (OpenRocket's stored one is on its length) */
        c.reynolds = (og_real)3e6;
        f = eval(&c);
        assert_near(f.reynolds, 3e6, TOL, 0);
        assert_near(f.cd_friction, cf_by_hand(3e6, m, k[i], lor) * ((1 + R / (2 * (lb + 1e-4))) * wet + fins) / aref,
                    10 * TOL, 0);
        c.reynolds = 0;
#endif
        /* the specification's drag keeps the body's length */
        c.drag_model = OG_DRAG_SPEC;
        f = eval(&c);
        cf = cf_by_hand(v * lb / nu, m, k[i], lb);
        assert_near(f.reynolds, v * lb / nu, TOL, 0);
        assert_near(f.cd_friction, cf * ((1 + 1 / (2.0 * lb / (2 * R))) * wet + fins) / aref, 10 * TOL, 0);
    }
}

/* GIVEN Mach 0.5 and 2 THEN B.1-B.2: 0.85 (1 + M^2/4 + M^4/40) = 0.85 * 1.0640625 and
 * 0.85 (1.84 - 0.76/M^2 + 0.166/M^4 + 0.035/M^6) = 0.85 * 1.660921875; base drag (3.94)
 * 0.12 + 0.13 M^2 = 0.1525 and 0.25/M = 0.125; on a tube of 12.5 mm with an 18 mm motor thrusting the
 * base area is pi (R^2 - 9 mm^2) (3.4.5). */
static void test_stagnation_and_base(void **state)
{
    double R = 0.0125, rm = 0.009, ms[2] = { 0.5, 2.0 }, base[2] = { 0.1525, 0.125 };
    int i;
    (void)state;
    assert_near(og_aero_stagnation_cd((og_real)0.5), 0.85 * 1.0640625, TOL, 0);
    assert_near(og_aero_stagnation_cd((og_real)2.0), 0.85 * 1.660921875, TOL, 0);
    assert_near(og_aero_base_cd((og_real)0.5), 0.1525, TOL, 0);
    assert_near(og_aero_base_cd((og_real)2.0), 0.125, TOL, 0);
    build_body(OG_SHAPE_OGIVE, 1, 0.1, R, 0.3, OG_FINISH_NORMAL);
    compile();
    for (i = 0; i < 2; i++) {
        og_aero_conditions c = cond(ms[i], 0);
        og_aero_forces f = eval(&c);
        assert_near(f.cd_base, base[i], TOL, 0);
        c.thrust_area = (og_real)(OG_PI * rm * rm);
        f = eval(&c);
        assert_near(f.cd_base, base[i] * (R * R - rm * rm) / (R * R), TOL, 0);
        c.thrust_area = (og_real)1.0; /* a motor larger than the base leaves no base drag */
        f = eval(&c);
        assert_near(f.cd_base, 0, 0, 1e-15);
    }
}

/* Pressure drag of a nose cone alone on a tube of its base radius, reference its base: the table
 * value itself. */
static double nose_cd(og_shape shape, double k, double ln, double R, double m)
{
    og_aero_conditions c = cond(m, 0);
    build_body(shape, k, ln, R, 0.3, OG_FINISH_NORMAL);
    compile();
    return (double)eval(&c).cd_pressure;
}

/* GIVEN nose cones at grid Mach numbers THEN Appendix B: a cone (L/d = 3, sin eps = 1/sqrt(37), B.3)
 * has B.4 at M 2, sin eps at M 1 (B.6) with the slope of B.5 just above, and 0.8 sin^2 eps at M 0
 * (3.86) rising as a M^b to meet it (3.87); an ogive of parameter 0.5 has 0.82 of the cone's (B.8); an
 * ellipsoid of L/d = 3 has the measured curve itself at M 1.4 and 2 (B.9 with exponent 1), and of
 * L/d = 2 the curve carried by B.9; a Haack of K = 1/6 the mean of the Von Karman and LV curves; a
 * blunt power-0 nose the stagnation drag of B.2. */
static void test_nose_pressure_drag(void **state)
{
    double R = 0.02, se = 1.0 / sqrt(37.0), c0, c2, slope, stag2;
    (void)state;
    c2 = 2.1 * se * se + 0.5 * se / sqrt(3.0);
    assert_near(nose_cd(OG_SHAPE_CONICAL, 0, 0.12, R, 2.0), c2, TOL, 0);
    assert_near(nose_cd(OG_SHAPE_CONICAL, 0, 0.12, R, 1.0), se, TOL, 0);
    /* one-sided second-order difference over the grid (0.025): within 2 % of the cubic's exact slope */
    slope = (-3.0 * se + 4.0 * nose_cd(OG_SHAPE_CONICAL, 0, 0.12, R, 1.025) - nose_cd(OG_SHAPE_CONICAL, 0, 0.12, R, 1.05)) / 0.05;
    assert_near(slope, 4.0 / 2.4 * (1 - 0.5 * se), 0.02, 0);
    /* B.4 and its slope at M 1.3 are the cubic's other end */
    assert_near(nose_cd(OG_SHAPE_CONICAL, 0, 0.12, R, 1.3), 2.1 * se * se + 0.5 * se / sqrt(0.69), TOL, 0);
    c0 = nose_cd(OG_SHAPE_CONICAL, 0, 0.12, R, 0.0);
    assert_near(c0, 0.8 * se * se, TOL, 0);
    {
        /* 3.87 at M 0.8 with a = sin eps - c0 and b = (B.5 slope) / a (value and slope at M 1) */
        double a = se - c0, b = 4.0 / 2.4 * (1 - 0.5 * se) / a;
        assert_near(nose_cd(OG_SHAPE_CONICAL, 0, 0.12, R, 0.8), a * pow(0.8, b) + c0, 1e-4, 0);
    }
    assert_near(nose_cd(OG_SHAPE_OGIVE, 0.5, 0.12, R, 2.0), 0.82 * c2, TOL, 0);
    assert_near(nose_cd(OG_SHAPE_ELLIPSOID, 0, 0.12, R, 1.4), 0.148, TOL, 0);
    assert_near(nose_cd(OG_SHAPE_ELLIPSOID, 0, 0.12, R, 2.0), 0.159, TOL, 0);
    stag2 = 0.85 * 1.660921875;
    assert_near(nose_cd(OG_SHAPE_ELLIPSOID, 0, 0.08, R, 2.0), stag2 * pow(0.159 / stag2, log(3.0) / log(4.0)), TOL, 0);
    assert_near(nose_cd(OG_SHAPE_HAACK, 1.0 / 6.0, 0.12, R, 1.1), 0.5 * (0.070 + 0.084), 1e-6, 0);
    assert_near(nose_cd(OG_SHAPE_POWER, 0, 0.12, R, 0.5), 0.85 * 1.0640625, TOL, 0);
    /* a tangent ogive joins the body smoothly: no pressure drag at M 0 (3.86), and below M 1 only the
     * rise of eq. 3.87 towards the cone's sin eps (shape factor 1 at parameter 1): a M^b with a = sin eps,
     * b = (B.5 slope) / a, about 2e-6 at M 0.3 */
    assert_near(nose_cd(OG_SHAPE_OGIVE, 1.0, 0.12, R, 0.0), 0.0, 0, 1e-12);
    /* (float: the slope comes from a difference in single precision, about 1e-4 off, and M^b with b near
     * 9 multiplies that by b |ln M| = 11; 2e-3 of 2e-6 is 4e-9 in CD) */
    assert_near(nose_cd(OG_SHAPE_OGIVE, 1.0, 0.12, R, 0.3), se * pow(0.3, 4.0 / 2.4 * (1 - 0.5 * se) / se),
                OG_REAL_IS_FLOAT ? 2e-3 : 1e-4, 0);
}

/* GIVEN a shoulder (a conical transition from R 0.0125 to 0.02 over 0.03) THEN its pressure drag is that
 * of a cone of fineness 0.03/(2 * 0.0075) = 2 on the annulus pi (R2^2 - R1^2) (3.4.3): B.4 at M 2; and
 * above Mach 1 the warning of 3.4.3. */
static void test_shoulder(void **state)
{
    double R1 = 0.0125, R2 = 0.02, l = 0.03, aref = OG_PI * R2 * R2, se = 1.0 / sqrt(1 + 4 * 4.0);
    og_component c;
    og_aero_conditions cc = cond(2.0, 0);
    og_aero_forces f;
    uint16_t sh;
    (void)state;
    build_body(OG_SHAPE_OGIVE, 1, 0.1, R1, 0.2, OG_FINISH_NORMAL);
    assert_int_equal(og_component_defaults(&c, OG_KIND_TRANSITION), OG_OK);
    c.u.transition.fore_radius = (og_real)R1;
    c.u.transition.aft_radius = (og_real)R2;
    c.u.transition.fore_radius_auto = 0;
    c.u.transition.aft_radius_auto = 0;
    c.u.transition.length = (og_real)l;
    sh = add(stage_ix, &c);
    assert_int_equal(og_component_defaults(&c, OG_KIND_BODY_TUBE), OG_OK);
    c.u.body_tube.outer_radius = (og_real)R2;
    c.u.body_tube.radius_auto = 0;
    add(stage_ix, &c);
    compile();
    f = eval(&cc);
    assert_near(bd.at[sh].cd_pressure, (2.1 * se * se + 0.5 * se / sqrt(3.0)) * OG_PI * (R2 * R2 - R1 * R1) / aref, TOL, 0);
    assert_true(f.warnings & OG_AERO_WARN_TRANSITION_SPEED);
    cc = cond(0.5, 0);
    f = eval(&cc);
    assert_false(f.warnings & OG_AERO_WARN_TRANSITION_SPEED);
}

/* GIVEN square, rounded and airfoil fins (Cr = Ct = 0.05, s 0.03, sweep 0.025, t 3 mm, 3 fins) at M 0.5
 * THEN eqs. 3.89-3.93 on the frontal area N t s: the leading edge's stagnation (square) or
 * (1 - M^2)^-0.417 - 1 (rounded, airfoil) times cos^2 of the leading-edge angle atan(0.025/0.03), the
 * trailing edge's base drag, half of it, none; friction on both sides with (1 + 2t/c) (3.85). */
static void test_fin_pressure_drag(void **state)
{
    double cr = 0.05, s = 0.03, xt = 0.025, t = 0.003, R = 0.0125, aref = OG_PI * R * R, m = 0.5;
    double front = 3 * t * s / aref, cl2 = pow(cos(atan(xt / s)), 2);
    double stag = 0.85 * (1 + m * m / 4 + pow(m, 4) / 40), base = 0.12 + 0.13 * m * m;
    double round = pow(1 - m * m, -0.417) - 1;
    double expect[3];
    og_cross_section cs[3] = { OG_SECTION_SQUARE, OG_SECTION_ROUNDED, OG_SECTION_AIRFOIL };
    int i;
    (void)state;
    expect[0] = front * (stag * cl2 + base);
    expect[1] = front * (round * cl2 + 0.5 * base);
    expect[2] = front * (round * cl2);
    for (i = 0; i < 3; i++) {
        og_aero_conditions c = cond(m, 0);
        uint16_t fins;
        build_body(OG_SHAPE_OGIVE, 1, 0.1, R, 0.3, OG_FINISH_NORMAL);
        fins = add_trapezoid(3, cr, cr, s, xt, t, cs[i]);
        compile();
        c.reynolds = (og_real)1e6;
        eval(&c);
        /* the rounded leading edge comes from the Mach table: linear between grid points 0.025 apart,
         * M 0.5 is one of them */
        assert_near(bd.at[fins].cd_pressure, expect[i], 1e-6, 0);
        {
            /* regular paint (60 um) on the 0.4 m rocket: the roughness limit is the larger at R 1e6 */
            double turb = 1.0 / pow(1.5 * log(1e6) - 5.6, 2), lim = 0.032 * pow(60e-6 / 0.4, 0.2);
            double cf = (turb > lim ? turb : lim) * (1 - 0.1 * m * m);
            assert_near(bd.at[fins].cd_friction, cf * (1 + 2 * t / cr) * 2 * 3 * cr * s / aref, 10 * TOL, 0);
        }
    }
}

/* GIVEN three square-edged free-form fins (t 2 mm) on the 12.5 mm tube whose leading edge runs at 45 deg
 * from the root to 20 mm up and then straight out to the tip at 47 mm (outline (0,0), (20,20), (20,47),
 * (50,47), (60,0) mm), at Mach 0.3 WHEN the drag is OpenRocket's THEN its leading edge is the mean of
 * the edge's cosine over the 47 strips between its 48 stations, 1 mm apart (FinSetCalc: 20 strips of
 * 45 deg, 27 of 0 deg), squared: the stagnation drag (B.1-B.2) on the frontal area N t s (3.93) times
 * ((20 / sqrt 2 + 27) / 47)^2, where the specification takes cos^2 of the mean angle, 45 deg 20 / 47
 * (3.91); the base drag (3.94) on the same area in both. Tolerance: rounding. */
static void test_openrocket_freeform_leading_edge(void **state)
{
    const double R = 0.0125, t = 0.002, sp = 0.047, m = 0.3, aref = OG_PI * R * R, front = 3 * t * sp / aref;
    const double stag = 0.85 * (1 + m * m / 4 + pow(m, 4) / 40), base = 0.12 + 0.13 * m * m;
    const double mean = (20 / sqrt(2.0) + 27) / 47, spec = pow(cos(OG_PI / 4 * 20 / 47), 2);
    const double xy[5][2] = { { 0, 0 }, { 0.020, 0.020 }, { 0.020, sp }, { 0.050, sp }, { 0.060, 0 } };
    og_fin_point p[5];
    og_component fc;
    og_aero_conditions c = cond(m, 0);
    uint16_t fins;
    int i;
    (void)state;
    build_body(OG_SHAPE_CONICAL, 0, 0.1, R, 0.3, OG_FINISH_NORMAL);
    assert_int_equal(og_component_defaults(&fc, OG_KIND_FREEFORM_FINS), OG_OK);
    fc.u.fins.count = 3;
    fc.u.fins.thickness = (og_real)t;
    fc.u.fins.cross_section = OG_SECTION_SQUARE;
    for (i = 0; i < 5; i++) {
        p[i].x = (og_real)xy[i][0];
        p[i].y = (og_real)xy[i][1];
    }
    fins = add(tube_ix, &fc);
    assert_int_equal(og_rocket_set_fin_points(&rk, fins, p, 5, NULL), OG_OK);
    compile();
    c.reynolds = (og_real)1e6;
    eval(&c);
    assert_near(bd.at[fins].cd_pressure, front * (stag * spec + base), 10 * TOL, 0);
#if OG_WITH_OPENROCKET_DRAG
    c.drag_model = OG_DRAG_OPENROCKET;
    eval(&c);
    assert_near(bd.at[fins].cd_pressure, front * (stag * mean * mean + base), 10 * TOL, 0);
    assert_true(mean * mean < spec - 0.02); /* the two rules differ on this edge by more than the tolerance */
#endif
}

/* GIVEN launch lugs (outer 3.5 mm, wall 1 mm) of length 35 mm (l/d = 5) and 3.5 mm (l/d = 0.5) and a
 * rail button THEN eqs. 3.95-3.96: max(1.3 - 0.3 l/d, 1) times the stagnation drag on
 * pi r_ext^2 - pi r_int^2 max(1 - l/d, 0); the button as a lug of its frontal area, l = d. */
static void test_parasitic(void **state)
{
    double R = 0.0125, aref = OG_PI * R * R, m = 0.3, stag = 0.85 * (1 + m * m / 4 + pow(m, 4) / 40);
    double re = 0.0035, ri = 0.0025, lens[2] = { 0.035, 0.0035 };
    int i;
    (void)state;
    for (i = 0; i < 2; i++) {
        double ld = lens[i] / (2 * re), mul = 1.3 - 0.3 * ld > 1 ? 1.3 - 0.3 * ld : 1;
        double area = OG_PI * re * re - OG_PI * ri * ri * (1 - ld > 0 ? 1 - ld : 0);
        og_component c;
        og_aero_conditions cc = cond(m, 0);
        uint16_t lug;
        build_body(OG_SHAPE_OGIVE, 1, 0.1, R, 0.3, OG_FINISH_NORMAL);
        assert_int_equal(og_component_defaults(&c, OG_KIND_LAUNCH_LUG), OG_OK);
        c.u.launch_lug.length = (og_real)lens[i];
        lug = add(tube_ix, &c);
        compile();
        eval(&cc);
        assert_near(bd.at[lug].cd_parasitic, mul * stag * area / aref, TOL, 0);
        assert_near(bd.at[lug].cd_friction, 0, 0, 1e-15);
    }
    {
        og_component c;
        og_aero_conditions cc = cond(m, 0);
        uint16_t b;
        /* frontal area: outer diameter over base and flange, inner over the neck between them */
        double area = 0.0097 * (0.002 + 0.002) + 0.008 * (0.0097 - 0.004);
        build_body(OG_SHAPE_OGIVE, 1, 0.1, R, 0.3, OG_FINISH_NORMAL);
        assert_int_equal(og_component_defaults(&c, OG_KIND_RAIL_BUTTON), OG_OK);
        c.u.rail_button.instances = 2;
        b = add(tube_ix, &c);
        compile();
        eval(&cc);
        assert_near(bd.at[b].cd_parasitic, 2 * stag * area / aref, TOL, 0);
    }
}

/* GIVEN angles of attack THEN the axial drag multiplier of 3.4.7 (docs/figures.md): 1 at 0,
 * 1 + 0.3 (3/4 - 2/8) = 1.15 at 8.5 deg, 1.3 at 17 deg with zero slope, 0 at 90 deg, mirrored with
 * the sign reversed beyond; CA = multiplier x CD0. */
static void test_axial_drag(void **state)
{
    double h;
    og_aero_conditions c = cond(0.3, 8.5 * DEG);
    og_aero_forces f;
    (void)state;
    assert_near(og_aero_axial_factor(0), 1.0, TOL, 0);
    assert_near(og_aero_axial_factor((og_real)(8.5 * DEG)), 1.15, TOL, 0);
    assert_near(og_aero_axial_factor((og_real)(17 * DEG)), 1.3, TOL, 0);
    assert_near(og_aero_axial_factor((og_real)(90 * DEG)), 0.0, 0, 1e-6);
    assert_near(og_aero_axial_factor((og_real)(171.5 * DEG)), -1.15, 10 * TOL, 0);
    assert_near(og_aero_axial_factor((og_real)(45 * DEG)),
                1.3 * pow(45.0 / 73.0, 3) * (4 - 3 * 45.0 / 73.0), 10 * TOL, 0);
    /* zero slope on both sides of 17 deg: one-sided differences are h/2 times the curvature there
     * (20.4 and 9.6 per rad^2) */
    h = OG_REAL_IS_FLOAT ? 1e-3 : 1e-5;
    assert_near(((double)og_aero_axial_factor((og_real)(17 * DEG)) - (double)og_aero_axial_factor((og_real)(17 * DEG - h))) / h,
                0.0, 0, 11 * h + (OG_REAL_IS_FLOAT ? 1e-3 : 1e-9));
    assert_near(((double)og_aero_axial_factor((og_real)(17 * DEG + h)) - (double)og_aero_axial_factor((og_real)(17 * DEG))) / h,
                0.0, 0, 5 * h + (OG_REAL_IS_FLOAT ? 1e-3 : 1e-9));
    assert_int_equal(og_example_simple(&rk, NULL), OG_OK);
    compile();
    f = eval(&c);
    assert_near(f.ca, 1.15 * (double)f.cd, 10 * TOL, 0);
    assert_true(f.cd > 0);
}

/* ==== the whole rocket ================================================================================ */

/* GIVEN the example design at a few conditions THEN the per-component rows add up to the totals. */
static void test_breakdown_sums(void **state)
{
    double ms[4] = { 0.1, 0.95, 1.3, 2.5 };
    int i, k;
    (void)state;
    assert_int_equal(og_example_simple(&rk, NULL), OG_OK);
    compile();
    for (i = 0; i < 4; i++) {
        og_aero_conditions c = cond(ms[i], 4 * DEG);
        og_aero_forces f;
        double cna = 0, cn = 0, cm = 0, fr = 0, pr = 0, ba = 0, pa = 0, cnax = 0;
        c.roll_rate = 5;
        c.pitch_rate = 0.3;
        c.cg = (og_real)0.25;
        f = eval(&c);
        for (k = 0; k < OG_MAX_COMPONENTS; k++) {
            const og_aero_component *e = &bd.at[k];
            if (!e->used)
                continue;
            cna += e->cn_alpha;
            cnax += (double)e->cn_alpha * (double)e->cp;
            cn += e->cn;
            cm += e->cm;
            fr += e->cd_friction;
            pr += e->cd_pressure;
            ba += e->cd_base;
            pa += e->cd_parasitic;
        }
        assert_near(cna, f.cn_alpha, 10 * TOL, 0);
        assert_near(cnax / cna, f.cp, 10 * TOL, 0);
        assert_near(cn, f.cn, 10 * TOL, 0);
        assert_near(cm, (double)f.cm + (double)f.pitch_damping, 10 * TOL, 1e-12);
        assert_near(fr, f.cd_friction, 10 * TOL, 0);
        assert_near(pr, f.cd_pressure, 10 * TOL, 0);
        assert_near(ba, f.cd_base, 10 * TOL, 0);
        assert_near(pa, f.cd_parasitic, 10 * TOL, 0);
        assert_near(fr + pr + ba + pa, f.cd, 10 * TOL, 0);
    }
}

/* Both paths of og_aero_compute give every total alike. */
static void check_paths(double mach, double aoa)
{
    og_aero_conditions c = cond(mach, aoa);
    og_aero_forces a, b;
    c.theta = (og_real)0.4;
    c.roll_rate = 7;
    c.pitch_rate = (og_real)0.5;
    c.yaw_rate = (og_real)-0.2;
    c.cg = (og_real)0.25;
    c.thrust_area = (og_real)1e-4;
    og_aero_compute(&am, &c, &a, NULL);
    og_aero_compute(&am, &c, &b, &bd);
    assert_near(a.cn, b.cn, 10 * TOL, 1e-15);
    assert_near(a.cm, b.cm, 10 * TOL, 1e-15);
    assert_near(a.cn_alpha, b.cn_alpha, 10 * TOL, 1e-15);
    assert_near(a.cp, b.cp, 10 * TOL, 1e-15);
    assert_near(a.cside, b.cside, 10 * TOL, 1e-15);
    assert_near(a.cyaw, b.cyaw, 10 * TOL, 1e-15);
    assert_near(a.cd_friction, b.cd_friction, 10 * TOL, 1e-15);
    assert_near(a.cd_pressure, b.cd_pressure, 10 * TOL, 1e-15);
    assert_near(a.cd_base, b.cd_base, 10 * TOL, 1e-15);
    assert_near(a.cd_parasitic, b.cd_parasitic, 10 * TOL, 1e-15);
    assert_near(a.cl, b.cl, 10 * TOL, 1e-15);
    assert_near(a.pitch_damping, b.pitch_damping, 10 * TOL, 1e-15);
    assert_int_equal(a.warnings, b.warnings);
}

/* GIVEN designs with every kind of part (nose, shoulder, boattail, fins of 2 and 3, tube fins, lug,
 * button, a drag override) THEN the fast path (sums compiled into the model, no breakdown) and the
 * per-component path agree, subsonic, transonic and supersonic. */
static void test_fast_path_equals_breakdown(void **state)
{
    og_component c;
    uint16_t fins;
    double ms[5] = { 0.04, 0.5, 0.95, 1.3, 2.2 };
    int i;
    (void)state;
    assert_int_equal(og_example_simple(&rk, NULL), OG_OK);
    compile();
    for (i = 0; i < 5; i++)
        check_paths(ms[i], 3 * DEG);

    build_body(OG_SHAPE_HAACK, 0, 0.1, 0.0125, 0.2, OG_FINISH_SMOOTH);
    add_trapezoid(2, 0.05, 0.03, 0.04, 0.02, 0.003, OG_SECTION_AIRFOIL);
    assert_int_equal(og_component_defaults(&c, OG_KIND_RAIL_BUTTON), OG_OK);
    add(tube_ix, &c);
    assert_int_equal(og_component_defaults(&c, OG_KIND_TRANSITION), OG_OK); /* shoulder */
    c.u.transition.fore_radius_auto = 0;
    c.u.transition.aft_radius_auto = 0;
    c.u.transition.fore_radius = (og_real)0.0125;
    c.u.transition.aft_radius = (og_real)0.02;
    add(stage_ix, &c);
    assert_int_equal(og_component_defaults(&c, OG_KIND_BODY_TUBE), OG_OK);
    c.u.body_tube.radius_auto = 0;
    c.u.body_tube.outer_radius = (og_real)0.02;
    c.finish = OG_FINISH_ROUGH;
    tube_ix = add(stage_ix, &c);
    fins = add_trapezoid(3, 0.06, 0.03, 0.04, 0.03, 0.003, OG_SECTION_SQUARE);
    rk.components[fins].override.cd_enabled = 1;
    rk.components[fins].override.cd = (og_real)0.05;
    assert_int_equal(og_component_defaults(&c, OG_KIND_TUBE_FINS), OG_OK);
    add(tube_ix, &c);
    assert_int_equal(og_component_defaults(&c, OG_KIND_TRANSITION), OG_OK); /* boattail */
    c.u.transition.fore_radius_auto = 0;
    c.u.transition.aft_radius_auto = 0;
    c.u.transition.fore_radius = (og_real)0.02;
    c.u.transition.aft_radius = (og_real)0.015;
    c.u.transition.length = (og_real)0.03;
    add(stage_ix, &c);
    compile();
    for (i = 0; i < 5; i++)
        check_paths(ms[i], 5 * DEG);
    /* the override replaces the fin set's drag */
    {
        og_aero_conditions cc = cond(0.5, 0);
        eval(&cc);
        assert_near(bd.at[fins].cd_pressure, 0.05, TOL, 0);
        assert_near(bd.at[fins].cd_friction, 0, 0, 1e-15);
    }
}

/* A design for the transonic tests: conical nose, tube, square fins, lug; everything that changes form
 * across Mach 0.8-1.5 is in it (fin CNa and CP, nose wave drag, stagnation, base, friction blend). */
static void build_transonic(void)
{
    og_component c;
    build_body(OG_SHAPE_CONICAL, 0, 0.12, 0.02, 0.6, OG_FINISH_NORMAL);
    add_trapezoid(4, 0.08, 0.04, 0.05, 0.04, 0.003, OG_SECTION_SQUARE);
    assert_int_equal(og_component_defaults(&c, OG_KIND_LAUNCH_LUG), OG_OK);
    add(tube_ix, &c);
    compile();
}

/* GIVEN that design WHEN M approaches 0.8, 0.9, 1, 1.1, 1.2 and 1.5 from both sides THEN no output jumps
 * by more than 1e-4 relative, except where an equation of the text itself steps: B.1's stagnation
 * pressure is 1.275 below Mach 1 and 1.281 above (0.47 %), which moves the square fins' and the lug's
 * drag; eq. 3.89's rounded edge steps 0.13 % at Mach 0.9 (not in this design). The bound there is
 * 0.47 % of the stagnation-drag share of CD. */
static void test_transonic_continuity(void **state)
{
    double joints[6] = { 0.8, 0.9, 1.0, 1.1, 1.2, 1.5 }, eps = 1e-6;
    double bound = OG_REAL_IS_FLOAT ? 1e-3 : 1e-4;
    int i;
    (void)state;
    build_transonic();
    for (i = 0; i < 6; i++) {
        og_aero_conditions lo = cond(joints[i] - eps, 2 * DEG), hi = cond(joints[i] + eps, 2 * DEG);
        og_aero_forces a, b;
        double cd_bound = bound;
        lo.reynolds = hi.reynolds = (og_real)5e6;
        lo.roll_rate = hi.roll_rate = 10;
        a = eval(&lo);
        b = eval(&hi);
        if (joints[i] == 1.0) {
            /* the share of CD that is stagnation drag, times B.1's own step */
            og_aero_conditions s = cond(1.0, 0);
            og_aero_forces st;
            double stag_share;
            s.reynolds = (og_real)5e6;
            st = eval(&s);
            stag_share = ((double)st.cd_parasitic + 0.85 * 1.275 * 4 * 0.003 * 0.05 / (OG_PI * 0.02 * 0.02) *
                                                        pow(cos(atan(0.04 / 0.05)), 2)) / (double)st.cd;
            cd_bound = bound + stag_share * (1.281 - 1.275) / 1.275 * 1.01;
        }
        assert_near(b.cn_alpha, a.cn_alpha, bound, 0);
        assert_near(b.cp, a.cp, bound, 0);
        assert_near(b.cd_friction, a.cd_friction, bound, 0);
        assert_near(b.cd_base, a.cd_base, bound, 0);
        assert_near(b.cd, a.cd, cd_bound, 0);
        assert_near(b.cl_damping, a.cl_damping, bound, 0);
    }
}

/* GIVEN that design swept from Mach 0.05 to 3 in steps of 0.001 THEN CD, CNa and CP never change by
 * more than 1.5 % of their value between neighbouring steps (no spikes at any joint of the method). */
static void test_mach_sweep_smooth(void **state)
{
    og_aero_forces prev;
    int i;
    (void)state;
    build_transonic();
    for (i = 50; i <= 3000; i++) {
        og_aero_conditions c = cond(i * 0.001, 1 * DEG);
        og_aero_forces f;
        c.reynolds = (og_real)5e6;
        f = eval(&c);
        if (i > 50) {
            assert_near(f.cd, prev.cd, 0.015, 0);
            assert_near(f.cn_alpha, prev.cn_alpha, 0.015, 0);
            assert_near(f.cp, prev.cp, 0.015, 0);
        }
        prev = f;
    }
}

/* GIVEN designs that break the method's assumptions THEN the warning bits of 5.1.4, each with a text. */
static void test_warnings(void **state)
{
    og_component c;
    og_aero_conditions cc = cond(0.3, 0);
    og_aero_forces f;
    uint32_t bit;
    (void)state;
    for (bit = 1; bit < (1u << OG_AERO_WARN_COUNT); bit <<= 1)
        assert_true(og_aero_warning_str(bit)[0] != '\0');
    assert_string_equal(og_aero_warning_str(0), "");
    assert_string_equal(og_aero_warning_str(3), "");
    assert_string_equal(og_aero_warning_str(1u << OG_AERO_WARN_COUNT), "");

    build_body(OG_SHAPE_OGIVE, 1, 0.1, 0.0125, 0.3, OG_FINISH_NORMAL);
    compile();
    assert_int_equal(am.stack.warnings, 0);
    cc.aoa = (og_real)(20 * DEG);
    assert_true(eval(&cc).warnings & OG_AERO_WARN_LARGE_AOA);
    cc = cond(6.0, 0);
    f = eval(&cc);
    assert_true(f.warnings & OG_AERO_WARN_MACH_RANGE);
    assert_true(f.warnings & OG_AERO_WARN_SUPERSONIC_BODY);

    build_body(OG_SHAPE_OGIVE, 1, 0.01, 0.0125, 0.3, OG_FINISH_NORMAL); /* 10 mm long, 25 mm across */
    compile();
    assert_true(am.stack.warnings & OG_AERO_WARN_BLUNT_NOSE);

    build_body(OG_SHAPE_OGIVE, 1, 0.1, 0.0125, 0.3, OG_FINISH_NORMAL);
    rk.components[tube_ix].u.body_tube.outer_radius = (og_real)0.015; /* a step at the joint */
    compile();
    assert_true(am.stack.warnings & OG_AERO_WARN_DISCONTINUITY);

    build_body(OG_SHAPE_CONICAL, 0, 0.02, 0.0125, 0.3, OG_FINISH_NORMAL); /* a 32 deg cone */
    compile();
    assert_true(am.stack.warnings & OG_AERO_WARN_NOT_SMOOTH);

    build_body(OG_SHAPE_OGIVE, 1, 0.1, 0.0125, 0.3, OG_FINISH_NORMAL);
    assert_int_equal(og_component_defaults(&c, OG_KIND_TRAPEZOID_FINS), OG_OK);
    c.u.fins.thickness = (og_real)0.008; /* more than a quarter of the 25 mm body */
    add(nose_ix, &c);
    compile();
    assert_true(am.stack.warnings & OG_AERO_WARN_FINS_ON_TRANSITION);
    assert_true(am.stack.warnings & OG_AERO_WARN_THICK_FIN);

    build_body(OG_SHAPE_OGIVE, 1, 0.1, 0.0125, 0.3, OG_FINISH_NORMAL);
    assert_int_equal(og_component_defaults(&c, OG_KIND_FREEFORM_FINS), OG_OK);
    {
        /* a notch in the trailing edge: two tips */
        static const og_fin_point notch[7] = { { 0, 0 }, { (og_real)0.02, (og_real)0.04 },
                                               { (og_real)0.03, (og_real)0.04 }, { (og_real)0.03, (og_real)0.01 },
                                               { (og_real)0.05, (og_real)0.03 }, { (og_real)0.06, (og_real)0.03 },
                                               { (og_real)0.06, 0 } };
        assert_int_equal(og_rocket_set_fin_points(&rk, add(tube_ix, &c), notch, 7, NULL), OG_OK);
    }
    compile();
    assert_true(am.stack.warnings & OG_AERO_WARN_JAGGED_FIN);
}

/* GIVEN reference types THEN the reference length is the maximum body diameter, the nose cone's base or
 * the custom length (og_rocket.reference_type). */
static void test_reference(void **state)
{
    og_component c;
    (void)state;
    build_body(OG_SHAPE_OGIVE, 1, 0.1, 0.0125, 0.3, OG_FINISH_NORMAL);
    assert_int_equal(og_component_defaults(&c, OG_KIND_TRANSITION), OG_OK);
    c.u.transition.fore_radius = (og_real)0.0125;
    c.u.transition.aft_radius = (og_real)0.02;
    c.u.transition.fore_radius_auto = 0;
    c.u.transition.aft_radius_auto = 0;
    add(stage_ix, &c);
    compile();
    assert_near(am.stack.reference_length, 0.04, TOL, 0);
    assert_near(am.stack.reference_area, OG_PI * 0.02 * 0.02, TOL, 0);
    rk.reference_type = OG_REFERENCE_NOSECONE;
    compile();
    assert_near(am.stack.reference_length, 0.025, TOL, 0);
    rk.reference_type = OG_REFERENCE_CUSTOM;
    rk.custom_reference_length = (og_real)0.1;
    compile();
    assert_near(am.stack.reference_length, 0.1, TOL, 0);
    assert_near(am.stack.length, 0.45, TOL, 0);
}

/* GIVEN a two-stage design THEN the sustainer alone (stages 0..0) has its base at its own aft end and
 * no booster fins; the stack (0..1) has the booster's; a booster alone (1..1) starts with a flat face
 * (stagnation drag on its whole front). A stage range that does not exist is refused. */
static void test_stages(void **state)
{
    og_component c;
    og_aero_model sus, stack, boost;
    og_aero_conditions cc = cond(0.3, 0);
    og_aero_forces fs, ft, fb;
    og_error err;
    uint16_t s2, bt2;
    double aref = OG_PI * 0.0125 * 0.0125;
    (void)state;
    build_body(OG_SHAPE_OGIVE, 1, 0.1, 0.0125, 0.3, OG_FINISH_NORMAL);
    add_trapezoid(3, 0.05, 0.03, 0.03, 0.02, 0.002, OG_SECTION_ROUNDED);
    assert_int_equal(og_component_defaults(&c, OG_KIND_STAGE), OG_OK);
    s2 = add(OG_ROOT, &c);
    assert_int_equal(og_component_defaults(&c, OG_KIND_BODY_TUBE), OG_OK);
    c.u.body_tube.length = (og_real)0.2;
    c.u.body_tube.outer_radius = (og_real)0.0125;
    c.u.body_tube.radius_auto = 0;
    bt2 = add(s2, &c);
    tube_ix = bt2;
    add_trapezoid(4, 0.06, 0.03, 0.04, 0.03, 0.002, OG_SECTION_ROUNDED);
    assert_int_equal(og_layout_compute(&rk, &lay, &err), OG_OK);
    assert_int_equal(og_aero_compile_stages(&sus, &rk, &lay, 0, 0, &err), OG_OK);
    assert_int_equal(og_aero_compile_stages(&stack, &rk, &lay, 0, 1, &err), OG_OK);
    assert_int_equal(og_aero_compile_stages(&boost, &rk, &lay, 1, 1, &err), OG_OK);
    assert_int_equal(og_aero_compile_stages(&boost, &rk, &lay, 1, 2, &err), OG_ERR_RANGE);
    assert_int_equal(og_aero_compile_stages(&boost, &rk, &lay, 1, 1, &err), OG_OK);
    assert_near(sus.stack.length, 0.4, TOL, 0);
    assert_near(stack.stack.length, 0.6, TOL, 0);
    assert_near(boost.stack.length, 0.2, TOL, 0);
    og_aero_compute(&sus, &cc, &fs, NULL);
    og_aero_compute(&stack, &cc, &ft, NULL);
    og_aero_compute(&boost, &cc, &fb, NULL);
    assert_true(ft.cp > fs.cp);
    assert_near(fs.cd_base, ft.cd_base, TOL, 0);
    /* the booster's flat front: stagnation pressure on the full section, B.2 at M 0.3 */
    assert_true((double)fb.cd_pressure >= 0.85 * (1 + 0.09 / 4 + 0.0081 / 40) * OG_PI * 0.0125 * 0.0125 / aref - 1e-9);
    assert_true(fb.cp > 0.4);
}

/* A transition of length l from radius r0 to r1 on stage `parent`. */
static uint16_t add_transition(uint16_t parent, double l, double r0, double r1)
{
    og_component c;
    assert_int_equal(og_component_defaults(&c, OG_KIND_TRANSITION), OG_OK);
    c.u.transition.shape = OG_SHAPE_CONICAL;
    c.u.transition.length = (og_real)l;
    c.u.transition.fore_radius = (og_real)r0;
    c.u.transition.aft_radius = (og_real)r1;
    c.u.transition.fore_radius_auto = 0;
    c.u.transition.aft_radius_auto = 0;
    return add(parent, &c);
}

static uint16_t add_tube(uint16_t parent, double l, double r)
{
    og_component c;
    assert_int_equal(og_component_defaults(&c, OG_KIND_BODY_TUBE), OG_OK);
    c.u.body_tube.length = (og_real)l;
    c.u.body_tube.outer_radius = (og_real)r;
    c.u.body_tube.radius_auto = 0;
    return add(parent, &c);
}

#define near_rel(a, b, tol) assert_near(a, b, tol, (tol) * 1e-6)

/* GIVEN a three-stage design whose stacks differ in reference diameter (the sustainer 25 mm, the
 * boosters 40 mm), with tube fins with bores, fins of 3, 4 and 2, a shoulder, a boattail, a lug and a
 * drag override WHEN it is compiled once (og_aero_compile_stacks: the parts once, a stack per set of
 * stages 0..k) THEN each stack gives what og_aero_compile_stages(0, k) gives on its own, every total
 * and every component's share, subsonic, transonic and supersonic (to rounding: the shared parts are
 * ratios to the whole rocket's reference and the lower stacks scale them). */
static void test_stacks_as_stages(void **state)
{
    static og_aero_stack stacks[OG_MAX_STAGES];
    static og_aero_parts parts;
    static og_aero_model alone;
    static og_aero_breakdown ba, bb;
    og_component c;
    og_error err;
    uint16_t s2, s3, k;
    double ms[4] = { 0.3, 0.95, 1.3, 2.2 };
    int st, i;
    (void)state;
#if OG_MAX_STAGES < 3 || OG_MAX_AERO_FINS < 4 || OG_MAX_AERO_BODIES < 6
    skip();
#endif
    build_body(OG_SHAPE_OGIVE, 1, 0.1, 0.0125, 0.3, OG_FINISH_NORMAL);
    add_trapezoid(3, 0.05, 0.03, 0.03, 0.02, 0.002, OG_SECTION_SQUARE);
    assert_int_equal(og_component_defaults(&c, OG_KIND_TUBE_FINS), OG_OK);
    c.u.tube_fins.count = 4;
    c.u.tube_fins.length = (og_real)0.06;
    c.u.tube_fins.outer_radius = (og_real)0.006;
    c.u.tube_fins.radius_auto = 0;
    c.u.tube_fins.thickness = (og_real)0.0005;
    add(tube_ix, &c);
    assert_int_equal(og_component_defaults(&c, OG_KIND_LAUNCH_LUG), OG_OK);
    add(tube_ix, &c);
    assert_int_equal(og_component_defaults(&c, OG_KIND_STAGE), OG_OK);
    s2 = add(OG_ROOT, &c);
    add_transition(s2, 0.05, 0.0125, 0.02); /* a shoulder */
    tube_ix = add_tube(s2, 0.25, 0.02);
    add_trapezoid(4, 0.06, 0.03, 0.04, 0.03, 0.002, OG_SECTION_ROUNDED);
    rk.components[tube_ix].override.cd_enabled = 1;
    rk.components[tube_ix].override.cd = (og_real)0.05;
    assert_int_equal(og_component_defaults(&c, OG_KIND_STAGE), OG_OK);
    s3 = add(OG_ROOT, &c);
    tube_ix = add_tube(s3, 0.2, 0.02);
    add_trapezoid(2, 0.07, 0.03, 0.05, 0.03, 0.003, OG_SECTION_AIRFOIL);
    add_transition(s3, 0.04, 0.02, 0.015); /* a boattail */
    assert_int_equal(og_layout_compute(&rk, &lay, &err), OG_OK);
    assert_int_equal(og_aero_compile_stacks(stacks, &parts, &rk, &lay, &err), OG_OK);
    /* the sustainer's stack has another reference; the two lower ones the whole rocket's, the middle
     * one another length (its bodies' friction correction) */
    assert_true(stacks[0].scaled && !stacks[1].scaled && !stacks[2].scaled);
    assert_true(stacks[1].scale_friction != 1 && stacks[2].scale_friction == 1);
    for (st = 0; st < 3; st++) {
        assert_int_equal(og_aero_compile_stages(&alone, &rk, &lay, 0, st, &err), OG_OK);
        assert_near(stacks[st].reference_length, alone.stack.reference_length, TOL, 0);
        assert_near(stacks[st].length, alone.stack.length, TOL, 0);
        assert_near(stacks[st].body_radius, alone.stack.body_radius, TOL, 0);
        assert_int_equal(stacks[st].warnings, alone.stack.warnings);
        for (i = 0; i < 4; i++) {
            og_aero_conditions cc = cond(ms[i], 0.1);
            og_aero_forces fa, fb, fc;
            cc.theta = (og_real)0.4;
            cc.roll_rate = 7;
            cc.pitch_rate = (og_real)0.5;
            cc.yaw_rate = (og_real)-0.2;
            cc.cg = (og_real)0.35;
            cc.thrust_area = (og_real)1e-4;
            og_aero_compute_stack(&stacks[st], &parts, &cc, &fa, NULL);
            og_aero_compute_stack(&stacks[st], &parts, &cc, &fb, &ba);
            og_aero_compute(&alone, &cc, &fc, &bb);
            near_rel(fa.cn, fc.cn, TOL);
            near_rel(fa.cm, fc.cm, TOL);
            near_rel(fa.cp, fc.cp, TOL);
            near_rel(fa.cside, fc.cside, TOL);
            near_rel(fa.cyaw, fc.cyaw, TOL);
            near_rel(fa.cd_friction, fc.cd_friction, TOL);
            near_rel(fa.cd_pressure, fc.cd_pressure, TOL);
            near_rel(fa.cd_base, fc.cd_base, TOL);
            near_rel(fa.cd_parasitic, fc.cd_parasitic, TOL);
            near_rel(fa.cl_forcing, fc.cl_forcing, TOL);
            near_rel(fa.cl_damping, fc.cl_damping, TOL);
            near_rel(fa.pitch_damping, fc.pitch_damping, TOL);
            near_rel(fb.cd, fc.cd, TOL);
            assert_int_equal(fa.warnings, fc.warnings);
            for (k = 0; k < rk.count; k++) {
                assert_int_equal(ba.at[k].used, bb.at[k].used);
                near_rel(ba.at[k].cn_alpha, bb.at[k].cn_alpha, TOL);
                near_rel(ba.at[k].cm, bb.at[k].cm, TOL);
                near_rel(ba.at[k].cd_friction, bb.at[k].cd_friction, TOL);
                near_rel(ba.at[k].cd_pressure, bb.at[k].cd_pressure, TOL);
                near_rel(ba.at[k].cd_base, bb.at[k].cd_base, TOL);
                near_rel(ba.at[k].cd_parasitic, bb.at[k].cd_parasitic, TOL);
                near_rel(ba.at[k].cl_damping, bb.at[k].cl_damping, TOL);
            }
        }
        {
            og_aero_conditions cc = cond(0.5, 0.02);
            og_real fa = 0, fc = 0;
            og_status sa = og_aero_equilibrium_roll_stack(&stacks[st], &parts, &cc, &fa);
            assert_int_equal(sa, og_aero_equilibrium_roll(&alone, &cc, &fc));
            near_rel(fa, fc, TOL);
        }
    }
}

/* The Mach grid of the tables: 0..0.5 by 0.1, 0.5..1.5 by 0.025, 1.5..5 by 0.1 (aero.h). */
static double grid_mach(int i)
{
    return i <= 5 ? 0.1 * i : i <= 45 ? 0.5 + 0.025 * (i - 5) : 1.5 + 0.1 * (i - 45);
}

/* K1, K2, K3 of eqs. 3.42-3.44 */
static void busemann(double m, double *k)
{
    double g = 1.4, b2 = m * m - 1, b = sqrt(b2), m4 = m * m * m * m;
    k[0] = 2 / b;
    k[1] = ((g + 1) * m4 - 4 * b2) / (4 * b2 * b2);
    k[2] = ((g + 1) * m4 * m4 + (2 * g * g - 7 * g - 5) * m4 * m * m + 10 * (g + 1) * m4 + 8) / (6 * b2 * b2 * b2 * b);
}

/* the constant tables of the library (src/core/aero-tables.c, internal) */
extern const og_real og_aero_friction_pow[OG_AERO_MACH_POINTS];
extern const og_real og_aero_round_le[OG_AERO_MACH_POINTS];
extern const og_real og_aero_busemann15[6];

/* GIVEN the Mach tables built into the library THEN each point is its equation at the grid's Mach:
 * (1 + 0.15 M^2)^-0.58 (eq. 3.83), the rounded leading edge's CD (eq. 3.89: (1 - M^2)^-0.417 - 1
 * below 0.9, 1 - 1.785 (M - 0.9) to 1, 1.214 - 0.502/M^2 + 0.1095/M^4 above), and the Busemann
 * coefficients at Mach 1.5 with their Mach slopes (here a five-point difference, 1e-3 apart). */
static void test_mach_tables(void **state)
{
#if OG_REAL_IS_FLOAT
    const double tol = 1.2e-7; /* the table's rounding to float */
#else
    const double tol = 1e-15;
#endif
    double k[3], kp1[3], kp2[3], km1[3], km2[3], h = 1e-3;
    int i;
    (void)state;
    assert_near(grid_mach(OG_AERO_MACH_POINTS - 1), OG_AERO_MACH_MAX, 0, 1e-12);
    for (i = 0; i < OG_AERO_MACH_POINTS; i++) {
        double m = grid_mach(i), le;
        assert_near(og_aero_friction_pow[i], pow(1 + 0.15 * m * m, -0.58), tol, 0);
        le = m < 0.9 ? pow(1 - m * m, -0.417) - 1 : m < 1 ? 1 - 1.785 * (m - 0.9) : 1.214 - 0.502 / (m * m) + 0.1095 / (m * m * m * m);
        assert_near(og_aero_round_le[i], le, tol, 1e-300);
    }
    busemann(1.5, k);
    busemann(1.5 + h, kp1);
    busemann(1.5 + 2 * h, kp2);
    busemann(1.5 - h, km1);
    busemann(1.5 - 2 * h, km2);
    for (i = 0; i < 3; i++) {
        double d = (km2[i] - 8 * km1[i] + 8 * kp1[i] - kp2[i]) / (12 * h);
        assert_near(og_aero_busemann15[i], k[i], tol, 0);
        assert_near(og_aero_busemann15[3 + i], d, tol + 1e-8, 0); /* the table's central difference, step 1e-5 */
    }
}

/* GIVEN more launch lugs than OG_MAX_AERO_PROTRUSIONS allows THEN compiling fails with OG_ERR_FULL naming the
 * limit (never a silent truncation). */
static void test_full(void **state)
{
    og_component c;
    og_error err;
    int i;
    (void)state;
    build_body(OG_SHAPE_OGIVE, 1, 0.1, 0.0125, 0.3, OG_FINISH_NORMAL);
    assert_int_equal(og_component_defaults(&c, OG_KIND_LAUNCH_LUG), OG_OK);
    for (i = 0; i < OG_MAX_AERO_PROTRUSIONS + 1 && rk.count < OG_MAX_COMPONENTS; i++)
        add(tube_ix, &c);
    assert_int_equal(og_layout_compute(&rk, &lay, &err), OG_OK);
    assert_int_equal(og_aero_compile(&am, &rk, &lay, &err), OG_ERR_FULL);
    assert_non_null(strstr(err.message, "OG_MAX_AERO_PROTRUSIONS"));
}

/* The check of a failure really fails: a wrong expectation must trip assert_near. */
static void test_should_fail(void **state)
{
    (void)state;
    build_body(OG_SHAPE_CONICAL, 0, 0.1, 0.0125, 0.3, OG_FINISH_NORMAL);
    compile();
    {
        og_aero_conditions c = cond(0.3, 0);
        og_aero_forces f = eval(&c);
        assert_near(f.cn_alpha, 2.01, TOL, 0);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_conical_nose_cna),
        cmocka_unit_test(test_nose_of_no_length),
        cmocka_unit_test(test_body_lift),
        cmocka_unit_test(test_boattail),
        cmocka_unit_test(test_fins_barrowman),
        cmocka_unit_test(test_fins_subsonic_mach),
        cmocka_unit_test(test_fin_cp_polynomial),
        cmocka_unit_test(test_fins_supersonic),
        cmocka_unit_test(test_fin_count_and_roll),
        cmocka_unit_test(test_elliptical_fins),
        cmocka_unit_test(test_roll),
        cmocka_unit_test(test_pitch_damping),
#if OG_WITH_OPENROCKET_DRAG
        cmocka_unit_test(test_openrocket_pitch_damping),
#endif
        cmocka_unit_test(test_freeform_equals_trapezoid),
        cmocka_unit_test(test_tube_fins),
        cmocka_unit_test(test_skin_friction),
        cmocka_unit_test(test_friction_drag),
        cmocka_unit_test(test_openrocket_friction_length),
        cmocka_unit_test(test_stagnation_and_base),
        cmocka_unit_test(test_nose_pressure_drag),
        cmocka_unit_test(test_shoulder),
        cmocka_unit_test(test_fin_pressure_drag),
        cmocka_unit_test(test_openrocket_freeform_leading_edge),
        cmocka_unit_test(test_parasitic),
        cmocka_unit_test(test_axial_drag),
        cmocka_unit_test(test_breakdown_sums),
        cmocka_unit_test(test_fast_path_equals_breakdown),
        cmocka_unit_test(test_transonic_continuity),
        cmocka_unit_test(test_mach_sweep_smooth),
        cmocka_unit_test(test_warnings),
        cmocka_unit_test(test_reference),
        cmocka_unit_test(test_stages),
        cmocka_unit_test(test_stacks_as_stages),
        cmocka_unit_test(test_mach_tables),
        cmocka_unit_test(test_full),
    };
    const struct CMUnitTest failing[] = {
        cmocka_unit_test(test_should_fail),
    };
    int failed = cmocka_run_group_tests(tests, NULL, NULL);
    /* the deliberately wrong expectation must fail, and only that one */
    if (cmocka_run_group_tests_name("must fail", failing, NULL, NULL) != 1)
        failed++;
    return failed;
}
