/* Aerodynamics against OpenRocket's stored results: along every stored time series of the reference
 * designs (../shared/reference/designs), at the recorded Mach number, angle of attack and Reynolds
 * number, the CP and the drag coefficient and its parts. Prints the worst point of each design. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "og_test.h"
#include "ogive/aero.h"
#include "ogive/ork.h"
#include "../src/core/aero-priv.h"

/* Tolerances, per design, in percent: the CP's distance from OpenRocket's in percent of the rocket's
 * length, the CD and its friction, pressure and base parts relative to OpenRocket's. Each is the worst
 * this test prints (the same in the double and the float build to 0.01 %) plus a margin: 0.1 % of
 * the length for the CP, 0.5 % for the CD and the parts, room for another compiler's or libm's
 * rounding and no more, so that the CP moved by 1.5 % (about 1 % of the length) or the drag by 1 %
 * fails. v1-* (OpenRocket 0.9.7, the documented methods) hold the parts too; or24-* (OpenRocket 24.12,
 * later methods, whose pressure part differs by up to 133 % where it is small) only CP and CD: their
 * parts are printed (part < 0). With OG_DRAG_OPENROCKET the or24 CD is held to the same margin over its own
 * observed worst (0.09 % to 1.02 %), so that a 1 % error in any of OpenRocket's choices that ogive
 * reproduces fails. */
typedef struct tolerance {
    double cp, cd, friction, pressure, base; /* percent; friction < 0: the parts are not checked */
    double cd_openrocket; /* percent, the CD with OG_DRAG_OPENROCKET at every point; < 0: not checked */
    int until_separation; /* compared only until the first separation (the pod and booster designs: what their
                             pods and boosters change is the flight before the boosters leave) */
} tolerance;

#define OBSERVED_CP(x) ((x) + 0.1)
#define OBSERVED(x) ((x) + 0.5)
#define V1(cp, cd, fr, pr, ba) { OBSERVED_CP(cp), OBSERVED(cd), OBSERVED(fr), OBSERVED(pr), OBSERVED(ba), -1, 0 }
/* or24: also the CD with OG_DRAG_OPENROCKET (OpenRocket 24's own choices), at every point, every Mach */
#define OR24(cp, cd, cd_or) { OBSERVED_CP(cp), OBSERVED(cd), -1, -1, -1, OBSERVED(cd_or), 0 }

/* Where OpenRocket departs from the documented method and ogive follows the document, the difference
 * is printed but checked only below `mach`. Each one is traced to its cause in the comment. */
typedef enum quantity { Q_NONE = 0, Q_CD, Q_PRESSURE } quantity;

typedef struct exemption {
    quantity what;
    double mach;      /* checked below this Mach number */
    const char *why;
} exemption;

static const exemption NONE = { Q_NONE, 0, NULL };

/* OpenRocket 0.9.7 samples eq. 3.87 for the measured-curve nose shapes at M = 0, 0.05, ... while M is
 * below the drag coefficient at the curve's start (a loop bound that compares a Mach number with a
 * drag coefficient), then interpolates linearly up to the curve's start (M 1.2 for an ellipsoid): its
 * subsonic nose pressure drag rises as a straight line from M 0.15 (0.019 at M 0.27 for this nose,
 * where eq. 3.87 fitted at M 1.2 as B.5 asks gives 0.001). OpenRocket 15+ fits as ogive does. */
static const exemption ELLIPSOID_V1 = { Q_PRESSURE, 0.15,
                                        "OpenRocket 0.9.7's subsonic nose drag of data-curve shapes is a straight line "
                                        "from M 0.15 (a loop-bound slip); ogive fits eq. 3.87 as B.5 says" };

/* OpenRocket (1.0 and 24.12) uses the nose's joint angle as the cone's half angle in B.4-B.6, and for a
 * tangent ogive (joint angle 0) gets no wave drag at all; B.5 takes the cone of the same length and
 * diameter times eq. B.8. From Mach 0.9 that cone's wave drag is most of the difference. */
static const exemption TANGENT_OGIVE_OR24 = { Q_CD, 0.9,
                                              "OpenRocket gives a tangent ogive no wave drag; B.5 gives it the "
                                              "wave drag of the cone of equal length and diameter" };

typedef struct worst {
    double value, time, mach, aoa;
    int sim;
} worst;

static void note(worst *w, double value, int sim, double time, double mach, double aoa)
{
    if (value > w->value) {
        w->value = value;
        w->sim = sim;
        w->time = time;
        w->mach = mach;
        w->aoa = aoa;
    }
}

static void print_worst(const char *what, const worst *w)
{
    print_message("    %-9s %7.2f %%  (simulation %d, t %.3f s, Mach %.3f, alpha %.1f deg)\n", what, 100.0 * w->value,
                  w->sim + 1, w->time, w->mach, w->aoa * 180.0 / OG_PI);
}

typedef struct columns {
    int time, mach, aoa, re, cp, cd, fr, pr, ba, mass, reflen;
} columns;

static int find_columns(const og_ork_series *s, columns *c)
{
    c->time = og_ork_series_column(s, "Time");
    c->mach = og_ork_series_column(s, "Mach number");
    c->aoa = og_ork_series_column(s, "Angle of attack");
    c->re = og_ork_series_column(s, "Reynolds number");
    c->cp = og_ork_series_column(s, "CP location");
    c->cd = og_ork_series_column(s, "Drag coefficient");
    c->fr = og_ork_series_column(s, "Friction drag coefficient");
    c->pr = og_ork_series_column(s, "Pressure drag coefficient");
    c->ba = og_ork_series_column(s, "Base drag coefficient");
    c->mass = og_ork_series_column(s, "Mass");
    c->reflen = og_ork_series_column(s, "Reference length");
    return c->time >= 0 && c->mach >= 0 && c->aoa >= 0 && c->re >= 0 && c->cp >= 0 && c->cd >= 0 && c->fr >= 0 &&
           c->pr >= 0 && c->ba >= 0 && c->mass >= 0;
}

static double rel(double ours, double theirs)
{
    return fabs(ours - theirs) / fabs(theirs);
}

static og_layout layout;
static og_aero_model models[OG_MAX_STAGES];

static void check_design(const char *file, tolerance tol, exemption ex)
{
    const char *shared = og_test_shared_dir();
    char path[1024];
    og_ork *ork = NULL;
    og_error err;
    og_rocket *rocket;
    uint16_t stages[OG_MAX_STAGES];
    int nstages, sim, i, points = 0;
    worst wcp = { 0 }, wcd = { 0 }, wfr = { 0 }, wpr = { 0 }, wba = { 0 }, wex = { 0 }, wor = { 0 };
    double refdiff = 0;

    if (!shared) {
        print_message("skipped: ../shared/reference is absent\n");
        skip();
    }
    snprintf(path, sizeof path, "%s/reference/designs/%s", shared, file);
    if (og_ork_load(path, &ork, &err) != OG_OK) {
        print_error("%s: %s\n", file, err.message);
        fail();
    }
    rocket = og_ork_rocket(ork);
    assert_int_equal(og_layout_compute(rocket, &layout, &err), OG_OK);
    nstages = og_rocket_stages(rocket, stages, OG_MAX_STAGES);
    assert_true(nstages >= 1);
    /* models[k]: the stages 0..nstages-1-k, what flies after k separations */
    for (i = 0; i < nstages; i++) {
        if (og_aero_compile_stages(&models[i], rocket, &layout, 0, nstages - 1 - i, &err) != OG_OK) {
            print_error("%s: %s\n", file, err.message);
            fail();
        }
    }

    for (sim = 0; sim < og_ork_sim_count(ork); sim++) {
        og_ork_series *s = NULL;
        columns col;
        int row, separated = 0;
        double prev_mass = NAN;
        if (og_ork_series_load(ork, sim, 0, &s, &err) != OG_OK)
            continue;
        assert_true(find_columns(s, &col));
        for (row = 0; row < s->rows; row++) {
            const double *v = &s->values[(size_t)row * (size_t)s->columns];
            const og_aero_model *m;
            og_aero_conditions c;
            og_aero_forces f;
            double len;
            /* the series does not name its stage separations: a stage leaves as a sudden drop of the
             * mass (more than 3 % in one step; burning propellant takes far less) */
            if (!isnan(prev_mass) && prev_mass - v[col.mass] > 0.03 * prev_mass && separated < nstages - 1)
                separated++;
            if (separated && tol.until_separation)
                break;
            prev_mass = v[col.mass];
            if (isnan(v[col.cp]) || isnan(v[col.cd]) || isnan(v[col.mach]) || isnan(v[col.aoa]))
                continue;
            m = &models[separated];
            memset(&c, 0, sizeof c);
            c.mach = (og_real)v[col.mach];
            c.aoa = (og_real)v[col.aoa];
            c.reynolds = (og_real)v[col.re];
            c.velocity = (og_real)(v[col.mach] * 340.0);
            /* OpenRocket does not take the thrusting motors' area off the base (its base drag is the
             * same burning and coasting), so neither does this comparison */
            c.thrust_area = 0;
            if (tol.cd_openrocket >= 0) {
                /* the same point with OpenRocket's own choices: its CD, and its pressure part (launch
                 * guides included) and friction part to print */
                og_aero_forces fo;
                c.drag_model = OG_DRAG_OPENROCKET;
                og_aero_compute(m, &c, &fo, NULL);
                c.drag_model = OG_DRAG_SPEC;
                note(&wor, rel((double)fo.cd, v[col.cd]), sim, v[col.time], v[col.mach], v[col.aoa]);
            }
            og_aero_compute(m, &c, &f, NULL);
            len = (double)m->stack.length;
            note(&wcp, fabs((double)f.cp - v[col.cp]) / len, sim, v[col.time], v[col.mach], v[col.aoa]);
            {
                /* OpenRocket counts launch guides in its pressure drag */
                double dcd = rel((double)f.cd, v[col.cd]);
                double dpr = rel((double)f.cd_pressure + (double)f.cd_parasitic, v[col.pr]);
                int exempt = ex.what != Q_NONE && v[col.mach] >= ex.mach;
                note(ex.what == Q_CD && exempt ? &wex : &wcd, dcd, sim, v[col.time], v[col.mach], v[col.aoa]);
                note(ex.what == Q_PRESSURE && exempt ? &wex : &wpr, dpr, sim, v[col.time], v[col.mach], v[col.aoa]);
            }
            note(&wfr, rel((double)f.cd_friction, v[col.fr]), sim, v[col.time], v[col.mach], v[col.aoa]);
            note(&wba, rel((double)f.cd_base, v[col.ba]), sim, v[col.time], v[col.mach], v[col.aoa]);
            if (col.reflen >= 0 && !isnan(v[col.reflen]) && fabs((double)m->stack.reference_length - v[col.reflen]) > refdiff)
                refdiff = fabs((double)m->stack.reference_length - v[col.reflen]);
            points++;
        }
        og_ork_series_free(s);
    }
    og_ork_free(ork);

    print_message("  %s: %d points, reference length differs by at most %.2g m\n", file, points, refdiff);
    print_worst("CP", &wcp);
    print_worst("CD", &wcd);
    print_worst("friction", &wfr);
    print_worst("pressure", &wpr);
    print_worst("base", &wba);
    if (tol.cd_openrocket >= 0)
        print_worst("CD openrk", &wor);
    if (ex.what != Q_NONE) {
        print_message("    above Mach %.2f the %s is not checked: %s\n", ex.mach,
                      ex.what == Q_CD ? "CD" : "pressure part", ex.why);
        print_worst(ex.what == Q_CD ? "CD there" : "pr. there", &wex);
    }
    assert_true(points > 0);
    if (100 * wcp.value > tol.cp)
        fail_msg("%s: CP %.2f %% of the length from OpenRocket's, tolerance %.2f %%", file, 100 * wcp.value, tol.cp);
    if (100 * wcd.value > tol.cd)
        fail_msg("%s: CD %.2f %% from OpenRocket's, tolerance %.2f %%", file, 100 * wcd.value, tol.cd);
    if (tol.cd_openrocket >= 0 && 100 * wor.value > tol.cd_openrocket)
        fail_msg("%s: CD with OG_DRAG_OPENROCKET %.2f %% from OpenRocket's, tolerance %.2f %%", file, 100 * wor.value,
                 tol.cd_openrocket);
    if (tol.friction >= 0) {
        if (100 * wfr.value > tol.friction)
            fail_msg("%s: friction CD %.2f %% off, tolerance %.2f %%", file, 100 * wfr.value, tol.friction);
        if (100 * wpr.value > tol.pressure)
            fail_msg("%s: pressure CD %.2f %% off, tolerance %.2f %%", file, 100 * wpr.value, tol.pressure);
        if (100 * wba.value > tol.base)
            fail_msg("%s: base CD %.2f %% off, tolerance %.2f %%", file, 100 * wba.value, tol.base);
    }
}

#define DESIGN(fn, file, ex, ...)                                                                             \
    static void fn(void **state)                                                                              \
    {                                                                                                         \
        static const tolerance tol = __VA_ARGS__;                                                             \
        (void)state;                                                                                          \
        check_design(file, tol, ex);                                                                          \
    }

/* the observed worst: CP, CD, and for v1 friction, pressure, base, for or24 the CD with OG_DRAG_OPENROCKET
 * (percent; it is held at every Mach, the transonic points of the tangent ogive included) */
DESIGN(test_v1_simple, "v1-simple-model-rocket.ork", NONE, V1(0.04, 0.52, 1.30, 0.42, 0.00))
DESIGN(test_v1_clustered, "v1-clustered-rocket-design.ork", NONE, V1(0.01, 1.81, 0.25, 5.00, 0.00))
DESIGN(test_v1_roll, "v1-roll-stabilized-rocket.ork", ELLIPSOID_V1, V1(0.04, 3.60, 0.31, 0.79, 0.00))
DESIGN(test_v1_three_stage, "v1-three-stage-rocket.ork", NONE, V1(0.08, 1.75, 1.30, 3.05, 0.00))
DESIGN(test_or24_simple, "or24-simple-model-rocket.ork", NONE, OR24(0.14, 6.22, 0.28))
DESIGN(test_or24_printable, "or24-3d-printable-nose-cone-and-fins.ork", NONE, OR24(0.17, 3.57, 0.23))
DESIGN(test_or24_airstart, "or24-airstart-timing.ork", NONE, OR24(0.12, 0.89, 0.65))
DESIGN(test_or24_chute, "or24-chute-release.ork", NONE, OR24(0.07, 7.95, 0.32))
DESIGN(test_or24_clustered, "or24-clustered-motors.ork", NONE, OR24(0.22, 5.22, 0.11))
DESIGN(test_or24_payload, "or24-deployable-payload.ork", NONE, OR24(0.27, 5.06, 0.52))
DESIGN(test_or24_dual, "or24-dual-parachute-deployment.ork", TANGENT_OGIVE_OR24, OR24(0.14, 8.80, 0.19))
DESIGN(test_or24_tube_fin, "or24-tube-fin-rocket.ork", NONE, OR24(0.33, 0.55, 0.09))
DESIGN(test_or24_two_stage, "or24-two-stage-high-power-rocket.ork", NONE, OR24(0.05, 4.17, 0.35))
/* pods and boosters: each booster and pod an instance of its set (docs/pods-and-boosters.md 5) */
#define PODS(cp, cd, cd_or) { OBSERVED_CP(cp), OBSERVED(cd), -1, -1, -1, OBSERVED(cd_or), 1 }
DESIGN(test_or24_boosters, "or24-parallel-booster-staging.ork", NONE, PODS(0.21, 3.56, 0.09))
DESIGN(test_or24_pods, "or24-pods--powered-with-recovery-deployment.ork", NONE, PODS(0.17, 2.32, 0.14))

int main(void)
{
    int failed;
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_v1_simple),      cmocka_unit_test(test_v1_clustered),
        cmocka_unit_test(test_v1_roll),        cmocka_unit_test(test_v1_three_stage),
        cmocka_unit_test(test_or24_simple),    cmocka_unit_test(test_or24_printable),
        cmocka_unit_test(test_or24_airstart),  cmocka_unit_test(test_or24_chute),
        cmocka_unit_test(test_or24_clustered), cmocka_unit_test(test_or24_payload),
        cmocka_unit_test(test_or24_dual),      cmocka_unit_test(test_or24_tube_fin),
        cmocka_unit_test(test_or24_two_stage), cmocka_unit_test(test_or24_boosters),
        cmocka_unit_test(test_or24_pods),
    };
    /* the cases that need no reference data run; with it absent the whole reports skipped */
    failed = cmocka_run_group_tests(tests, NULL, NULL);
    return failed || og_test_shared_dir() ? failed : og_test_skip_reference("test_aero_reference");
}
