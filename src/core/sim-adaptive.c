/* The error-controlled integrators (docs/integrator.md): embedded explicit Runge-Kutta pairs with
 * dense output, Dormand-Prince 5(4) and Bogacki-Shampine 3(2) (and a Rosenbrock pair for the 3-DOF
 * descent), the lead branch over one step whose length its error estimate chooses, every other branch
 * over steps of its own, its state at the lead's step end from its dense output. sim.c's og_sim_step calls advance in place of its
 * RK4 step and then handles the step's events as it always does: advance makes the step end where
 * the dense output crosses an event (liftoff, rod clearance, apogee, an altitude deployment, the
 * ground), so that those events are at the step's end. Its own object: a program that never names
 * og_integrator_adaptive or og_integrator_dp54 does not link it. */
#include "num-priv.h"
#include <math.h>
#include <string.h>
#include "ogive/sim.h"
#include "sim-priv.h"

#define MAX_STAGES 7
#define DENSE_TERMS 4
/* The rates' and the orientation's tolerance against the position's and the velocity's: the pitch and
 * yaw oscillation of a stable rocket is fast and small, and followed 30 times more loosely it moves
 * no figure of the flight by more than the tolerance does (docs/integrator.md), in 10 % fewer steps */
#define RW 30
#define VW 10
/* rad/s: a rocket rolling faster has its rates and orientation held at the tolerance, RW not: the
 * coning of a spinning rocket's pitch and yaw moves its landing point (docs/integrator.md) */
#define SPIN 10



typedef struct tableau {
    int stages;                        /* the last one at (t + h, y_new): first same as last */
    int order;                         /* of the lower member: the error estimate's */
    og_num c[MAX_STAGES];
    og_num a[MAX_STAGES][MAX_STAGES];  /* a[i][j], j < i; the last row is the weights b */
    og_num e[MAX_STAGES];              /* b - b*, the error estimate's weights */
    int dense_terms;
    og_num p[MAX_STAGES][DENSE_TERMS]; /* y(t + th h) = y0 + h sum_i k_i sum_m p[i][m] th^(m+1) */
} tableau;

/* Dormand and Prince (1980), with Shampine's (1986) continuous extension of 4th order (its
 * coefficients, ratios of integers beyond a float's 24 bits, written as their double values). */
static const tableau DP54 = {
    7, 4,
    { 0, 1.0 / 5, 3.0 / 10, 4.0 / 5, 8.0 / 9, 1, 1 },
    {
        { 0 },
        { 1.0 / 5 },
        { 3.0 / 40, 9.0 / 40 },
        { 44.0 / 45, -56.0 / 15, 32.0 / 9 },
        { 19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729 },
        { 9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656 },
        { 35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84 },
    },
    { 71.0 / 57600, 0, -71.0 / 16695, 71.0 / 1920, -17253.0 / 339200, 22.0 / 525, -1.0 / 40 },
    4,
    {
        { 1, -2.8535800653862835, 3.0717434641059005, -1.1270175653862835 },
        { 0, 0, 0, 0 },
        { 0, 4.023133379230305, -6.249321565289, 2.675424484351598 },
        { 0, -3.7324019615885042, 10.068970589843675, -5.685526961588504 },
        { 0, 2.5548038301849423, -6.399112377351017, 3.5219323679207912 },
        { 0, -1.3744241142186024, 3.272657752246729, -1.7672812570757455 },
        { 0, 1.3824689317781436, -3.764937863556287, 2.382468931778144 },
    },
};

/* Bogacki and Shampine (1989), with the cubic Hermite interpolant as its dense output. */
static const tableau BS32 = {
    4, 2,
    { 0, 1.0 / 2, 3.0 / 4, 1 },
    {
        { 0 },
        { 1.0 / 2 },
        { 0, 3.0 / 4 },
        { 2.0 / 9, 1.0 / 3, 4.0 / 9 },
    },
    { -5.0 / 72, 1.0 / 12, 1.0 / 9, -1.0 / 8 },
    3,
    {
        { 1, -4.0 / 3, 5.0 / 9 },
        { 0, 1, -2.0 / 3 },
        { 0, 4.0 / 3, -8.0 / 9 },
        { 0, -1, 1 },
    },
};

/* The linearly implicit (Rosenbrock) pair of Shampine and Reichelt (1997), order 2 with an error
 * estimate of order 3, flown where every branch descends in 3 DOF (docs/integrator.md): its stages
 * are the k of the formula (the derivatives through W^-1), its dense output theirs; only c, p and the
 * order are read from this table. D is 1 / (2 + sqrt 2). */
#define ROS_D 0.29289321881345248
#define ROS_E32 7.4142135623730950
#define ROS_TURB_STEP 0.5
static const tableau ROS2 = {
    3, 2,
    { 0, 0.5, 1 },
    { { 0 } },
    { 0 },
    2,
    {
        { 1.0 / (1 - 2 * ROS_D), -1.0 / (1 - 2 * ROS_D) },
        { -2 * ROS_D / (1 - 2 * ROS_D), 1.0 / (1 - 2 * ROS_D) },
        { 0, 0 },
    },
};

/* ---- derivatives and states as sums ---- */

static vec vlin(vec acc, vec x, og_num k)
{
    acc.x += k * x.x;
    acc.y += k * x.y;
    acc.z += k * x.z;
    return acc;
}

/* sum_j w[j] k[j] over n derivatives */
static deriv combine(const deriv *k, const og_num *w, int n)
{
    deriv r;
    int j;
    memset(&r, 0, sizeof r);
    for (j = 0; j < n; j++) {
        if (w[j] == 0)
            continue;
        r.v = vlin(r.v, k[j].v, w[j]);
        r.a = vlin(r.a, k[j].a, w[j]);
        r.w = vlin(r.w, k[j].w, w[j]);
        r.dw = vlin(r.dw, k[j].dw, w[j]);
    }
    return r;
}

/* the dense output's weights at th in [0, 1] (without the factor h) */
static void dense_weights(const tableau *tb, og_num th, og_num *w)
{
    int i, m;
    for (i = 0; i < tb->stages; i++) {
        og_num acc = 0, pw = th;
        for (m = 0; m < tb->dense_terms; m++, pw *= th)
            acc += tb->p[i][m] * pw;
        w[i] = acc;
    }
}

/* position and velocity only, at th (what the events and the maximum velocity look at), with the
 * very arithmetic of dense_state, so that an event found here is where the step's end state has it */
static void dense_pv(const tableau *tb, const state *y0, const deriv *k, og_num h, og_num th, vec *p, vec *v)
{
    og_num w[MAX_STAGES];
    vec dv = { 0, 0, 0 }, da = { 0, 0, 0 };
    int i;
    dense_weights(tb, th, w);
    for (i = 0; i < tb->stages; i++) {
        if (w[i] == 0)
            continue;
        dv = vlin(dv, k[i].v, w[i]);
        da = vlin(da, k[i].a, w[i]);
    }
    p->x = y0->p.x + dv.x * h;
    p->y = y0->p.y + dv.y * h;
    p->z = y0->p.z + dv.z * h;
    v->x = y0->v.x + da.x * h;
    v->y = y0->v.y + da.y * h;
    v->z = y0->v.z + da.z * h;
}

static state dense_state(const tableau *tb, const state *y0, const deriv *k, og_num h, og_num th)
{
    og_num w[MAX_STAGES];
    deriv d;
    dense_weights(tb, th, w);
    d = combine(k, w, tb->stages);
    return og_sim_priv_advance(y0, &d, h);
}


static og_num vdot(vec a, vec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

/* the error of one component, scaled: |e| / (atol + rtol max(|y0|, |y1|)) */
static og_num scaled(og_num e, og_num y0, og_num y1, og_num atol, og_num rtol)
{
    og_num m = og_fabs(y0) > og_fabs(y1) ? og_fabs(y0) : og_fabs(y1);
    return og_fabs(e) / (atol + rtol * m);
}

static og_num vscaled(vec e, vec y0, vec y1, og_num atol, og_num rtol)
{
    og_num a = scaled(e.x, y0.x, y1.x, atol, rtol), b = scaled(e.y, y0.y, y1.y, atol, rtol),
           c = scaled(e.z, y0.z, y1.z, atol, rtol);
    og_num m = a > b ? a : b;
    return m > c ? m : c;
}

/* the error of a vector against its own size: a component near zero (the horizontal velocity of a
 * vertical flight) is held as the vector is, not 1e-3 m/s */
static og_num nscaled(vec e, vec y0, vec y1, og_num atol, og_num rtol)
{
    og_num n0 = og_sqrt(vdot(y0, y0)), n1 = og_sqrt(vdot(y1, y1));
    return og_sqrt(vdot(e, e)) / (atol + rtol * (n0 > n1 ? n0 : n1));
}

/* The error of a step: the position's component by component against the tolerance relative to its
 * size and an absolute floor of the tolerance times 1 m; the velocity's as a vector against the
 * tolerance times (1 m/s + the speed); the rates' and the orientation's (that of its rotation vector)
 * component by component against RW times the tolerance (the tolerance itself while the roll is faster
 * than SPIN), relative and in rad/s and rad. */
static og_num step_error(const deriv *e, const state *y0, const state *y1, og_num h, og_num tol, int six_dof)
{
    vec zero = { 0, 0, 0 };
    og_num vw = !six_dof && y0->v.z < 0 ? VW : 1, rw = og_fabs(y0->w.x) > SPIN ? 1 : RW;
    og_num r = vscaled(e->v, y0->p, y1->p, tol / h, tol / h), x;
    if ((x = nscaled(e->a, y0->v, y1->v, vw * tol / h, vw * tol / h)) > r)
        r = x;
    if ((x = vscaled(e->dw, y0->w, y1->w, rw * tol / h, rw * tol / h)) > r)
        r = x;
    if ((x = vscaled(e->w, zero, zero, rw * tol / h, 0)) > r)
        r = x;
    return r;
}

/* ---- events on the dense output ---- */

/* The first th in (0, 1] where one of the branch's events (sim.c's fly_branch conditions) becomes
 * true, found by bisection to 1e-9 of the step; 1 when none. */
enum { EV_NONE, EV_ROD, EV_APOGEE, EV_ALTITUDE, EV_GROUND };

static int event_true(const og_sim *s, int ev, og_num alt, vec p, vec v)
{
    vec rod;
    rod.x = s->internal.rod_dir[0];
    rod.y = s->internal.rod_dir[1];
    rod.z = s->internal.rod_dir[2];
    switch (ev) {
    case EV_ROD: return vdot(p, rod) - s->guide_start >= s->launch->rod_length;
    case EV_APOGEE: return v.z <= 0.0;
    case EV_ALTITUDE: return p.z <= alt;
    case EV_GROUND: return p.z <= 0.0 && v.z < 0.0;
    default: return 0;
    }
}

static og_num locate(const og_sim *s, int ev, og_num alt, const tableau *tb, const state *y0, const state *y1,
                     const deriv *k, og_num h, og_num th_max)
{
    og_num lo = 0, hi = th_max;
    vec p, v;
    int i;
    /* an event is looked for where the step's end has it (a crossing and back within one step is not
     * seen, as sim.c's RK4 does not see it either) */
    if (!event_true(s, ev, alt, y1->p, y1->v))
        return th_max;
    dense_pv(tb, y0, k, h, th_max, &p, &v);
    if (!event_true(s, ev, alt, p, v))
        return th_max;
    for (i = 0; i < 60 && (hi - lo) * h > 1e-9; i++) {
        og_num mid = 0.5 * (lo + hi);
        dense_pv(tb, y0, k, h, mid, &p, &v);
        if (event_true(s, ev, alt, p, v))
            hi = mid;
        else
            lo = mid;
    }
    return hi;
}

/* The earliest event of branch bi over the step, as a fraction of it (th_max when none). */
static og_num first_event(const og_sim *s, int bi, const tableau *tb, const state *y0, const state *y1,
                          const deriv *k, og_num h, og_num th_max)
{
    const og_branch *b = &s->branch[bi];
    const og_model *m = s->model;
    og_num th = th_max;
    int r;
    /* liftoff stays at a step's end, as sim.c finds it: the rocket held on the pad (its acceleration
     * cut to zero until the thrust exceeds the weight) bends the dense output, which then shows a
     * liftoff that the flight does not have */
    if (b->on_rod)
        th = locate(s, EV_ROD, 0, tb, y0, y1, k, h, th);
    if (bi == 0 && b->lifted && !b->descending && y0->v.z > 0.0)
        th = locate(s, EV_APOGEE, 0, tb, y0, y1, k, h, th);
    if (b->descending || bi > 0) {
        for (r = 0; r < m->recovery_count; r++) {
            const og_model_recovery *rv = &m->recovery[r];
            if (s->deployed[r] || rv->deploy.event != OG_EVENT_ALTITUDE || rv->stage < b->first_stage ||
                rv->stage > b->last_stage || !(y0->p.z > rv->deploy.altitude))
                continue;
            th = locate(s, EV_ALTITUDE, rv->deploy.altitude, tb, y0, y1, k, h, th);
        }
    }
    if (b->lifted && y0->p.z > 0.0)
        th = locate(s, EV_GROUND, 0, tb, y0, y1, k, h, th);
    return th;
}

/* ---- breaks: the next point of a burning motor's thrust curve ---- */

/* of the motors of stages lo to hi */
static og_num next_break(const og_sim *s, og_num t, int lo, int hi)
{
    const og_model *m = s->model;
    og_num next = OG_NUM_HUGE;
    int i, j;
    for (i = 0; i < m->motor_count; i++) {
        const og_motor *mo = m->motors[i].motor;
        if (!s->motor_ignited[i] || s->motor_burnt[i] || m->motors[i].stage < lo || m->motors[i].stage > hi)
            continue;
        for (j = 0; j < mo->point_count; j++) {
            og_num tb = s->motor_ignition_time[i] + mo->time[j];
            if (tb > t + 1e-9) {
                if (tb < next)
                    next = tb;
                break;
            }
        }
    }
    return next;
}

/* ---- the descent's linearly implicit step ---- */

/* a x + b y */
static deriv dlin(const deriv *x, og_num a, const deriv *y, og_num b)
{
    deriv r;
    memset(&r, 0, sizeof r);
    r.v = vlin(vlin(r.v, x->v, a), y->v, b);
    r.a = vlin(vlin(r.a, x->a, a), y->a, b);
    r.w = vlin(vlin(r.w, x->w, a), y->w, b);
    r.dw = vlin(vlin(r.dw, x->dw, a), y->dw, b);
    return r;
}

/* W^-1 x, W = I - h D J, with J the Jacobian of the 3-DOF descent: the position's derivative is the
 * velocity, the drag's (-k |u| u of the airspeed u) is -(lambda / 2) (I + u u^T / |u|^2) with lambda
 * the branch's stiffness (the rate along u, half of it across), u the direction of the drag (the
 * acceleration less the gravity at the pad); the rates and the orientation do not move in 3 DOF. */
static deriv w_solve(const deriv *x, vec u, og_num hd, og_num lambda)
{
    deriv r = *x;
    og_num along = vdot(x->a, u), f_across = 1 / (1 + hd * lambda / 2), f_along = 1 / (1 + hd * lambda);
    r.a.x = (x->a.x - along * u.x) * f_across + along * u.x * f_along;
    r.a.y = (x->a.y - along * u.y) * f_across + along * u.y * f_along;
    r.a.z = (x->a.z - along * u.z) * f_across + along * u.z * f_along;
    r.v = vlin(x->v, r.a, hd);
    return r;
}


/* One try of the Rosenbrock pair on branch bi over h from y0, F[0] its derivative there: the stages
 * into k (k1, k2, k3 of the formula), the derivatives into F, the end state into *y1; the return the
 * error estimate's derivative (k1 - 2 k2 + k3) / 6. */
static deriv ros_try(og_sim *s, int bi, og_num t, og_num h, const state *y0, deriv *k, deriv *F, state *y1)
{
    const og_branch *b = &s->branch[bi];
    og_num hd = h * ROS_D, lambda = b->stiffness > 0 ? b->stiffness : 0, n;
    vec u = F[0].a;
    deriv x;
    state y;
    u.z += s->internal.gravity_surface;
    n = og_sqrt(vdot(u, u));
    if (n > 1e-12) {
        u.x /= n;
        u.y /= n;
        u.z /= n;
    } else {
        u.x = u.y = 0;
        u.z = 1;
    }
    k[0] = w_solve(&F[0], u, hd, lambda);
    y = og_sim_priv_advance(y0, &k[0], h / 2);
    og_sim_priv_evaluate(s, bi, t + h / 2, &y, &F[1], NULL);
    x = dlin(&F[1], 1, &k[0], -1);
    x = w_solve(&x, u, hd, lambda);
    k[1] = dlin(&x, 1, &k[0], 1);
    *y1 = og_sim_priv_advance(y0, &k[1], h);
    og_sim_priv_evaluate(s, bi, t + h, y1, &F[2], bi == 0 ? &s->data : NULL);
    x = dlin(&F[2], 1, &k[1], -ROS_E32);
    x = dlin(&x, 1, &F[1], ROS_E32);
    x = dlin(&x, 1, &k[0], -2);
    x = dlin(&x, 1, &F[0], 2);
    k[2] = w_solve(&x, u, hd, lambda);
    x = dlin(&k[0], (og_num)1 / 6, &k[1], (og_num)-2 / 6);
    return dlin(&x, 1, &k[2], (og_num)1 / 6);
}

/* ---- the step ---- */

/* a state into 13 og_real (position, velocity, rate, orientation), and back */
static void put_state(og_real *e, const state *y)
{
    e[0] = (og_real)y->p.x;
    e[1] = (og_real)y->p.y;
    e[2] = (og_real)y->p.z;
    e[3] = (og_real)y->v.x;
    e[4] = (og_real)y->v.y;
    e[5] = (og_real)y->v.z;
    e[6] = (og_real)y->w.x;
    e[7] = (og_real)y->w.y;
    e[8] = (og_real)y->w.z;
    e[9] = (og_real)y->q.w;
    e[10] = (og_real)y->q.x;
    e[11] = (og_real)y->q.y;
    e[12] = (og_real)y->q.z;
}

static state get_state(const og_real *e)
{
    state y;
    y.p.x = e[0];
    y.p.y = e[1];
    y.p.z = e[2];
    y.v.x = e[3];
    y.v.y = e[4];
    y.v.z = e[5];
    y.w.x = e[6];
    y.w.y = e[7];
    y.w.z = e[8];
    y.q.w = e[9];
    y.q.x = e[10];
    y.q.y = e[11];
    y.q.z = e[12];
    return y;
}

/* a derivative into 12 og_real (velocity, acceleration, rate, angular acceleration), and back */
static void put_deriv(og_real *e, const deriv *d)
{
    const vec *v[4];
    int i;
    v[0] = &d->v;
    v[1] = &d->a;
    v[2] = &d->w;
    v[3] = &d->dw;
    for (i = 0; i < 4; i++) {
        e[3 * i] = (og_real)v[i]->x;
        e[3 * i + 1] = (og_real)v[i]->y;
        e[3 * i + 2] = (og_real)v[i]->z;
    }
}

static deriv get_deriv(const og_real *e)
{
    deriv d;
    d.v.x = e[0];
    d.v.y = e[1];
    d.v.z = e[2];
    d.a.x = e[3];
    d.a.y = e[4];
    d.a.z = e[5];
    d.w.x = e[6];
    d.w.y = e[7];
    d.w.z = e[8];
    d.dw.x = e[9];
    d.dw.y = e[10];
    d.dw.z = e[11];
    return d;
}

/* A record of the main branch at (t, y), taken out of the step's order: the wind's samples go back to
 * the step's start first (og_wind_at never goes back in time by itself), and what the record leaves
 * for the sensors is put back. */
static void record_at(og_sim *s, const og_wind *w0, og_num t, const state *y, og_flight_data *data)
{
    og_real sf[3];
    deriv d;
    memcpy(sf, s->internal.specific_force, sizeof sf);
    s->internal.wind = *w0;
    og_sim_priv_evaluate(s, 0, t, y, &d, data);
    data->time = (og_real)t;
    memcpy(s->internal.specific_force, sf, sizeof sf);
}

/* Branch bi flies the descent's linearly implicit pair: it descends in 3 DOF (under a parachute or
 * tumbling), off the guide, and none of its own motors burns. */
static int descends_3dof(const og_sim *s, int bi)
{
    const og_branch *b = &s->branch[bi];
    const og_model *m = s->model;
    int i;
    if (b->six_dof || !b->lifted || b->on_rod)
        return 0;
    for (i = 0; i < m->motor_count; i++)
        if (s->motor_ignited[i] && !s->motor_burnt[i] && m->motors[i].stage >= b->first_stage &&
            m->motors[i].stage <= b->last_stage)
            return 0;
    return 1;
}

/* One accepted step of branch bi from (t, *y0), its derivative there in k[0] (k[3] for the Rosenbrock
 * pair): tried from *hp, shortened until its error is within the tolerance; every try sees the wind
 * *ws (the wind at t). The step taken in *hp, its end in *y1, its stages in k; the branch's next
 * proposal and last error (its own error control) updated; clipped: *hp was cut short by a bound. */
static void branch_step(og_sim *s, int bi, const tableau *tb, int ros, og_num t, og_num *hp, int clipped,
                        const og_wind *ws, const state *y0, deriv *k, state *y1)
{
    struct og_sim_internal *c = &s->internal;
    og_num tol = s->config.tolerance, h = *hp, err, grow;
    const og_num expo = (og_num)-1.0 / (og_num)(tb->order + 1);
    int i, j, rejected = 0, first = 1;
    for (;;) {
        /* the first try of the step sees the wind as it is (at t already) */
        if (!first)
            c->wind = *ws;
        first = 0;
        if (ros) {
            deriv ed = ros_try(s, bi, t, h, y0, k, &k[3], y1);
            err = step_error(&ed, y0, y1, h, tol, 0);
        } else {
            deriv ed;
            for (i = 1; i < tb->stages; i++) {
                og_num w[MAX_STAGES];
                deriv d;
                state y;
                for (j = 0; j < i; j++)
                    w[j] = tb->a[i][j];
                d = combine(k, w, i);
                y = og_sim_priv_advance(y0, &d, h);
                if (i == tb->stages - 1)
                    *y1 = y;
                /* the last stage of the main branch is its record at the step's end */
                og_sim_priv_evaluate(s, bi, t + tb->c[i] * h, &y, &k[i],
                                     bi == 0 && i == tb->stages - 1 ? &s->data : NULL);
            }
            ed = combine(k, tb->e, tb->stages);
            err = step_error(&ed, y0, y1, h, tol, s->branch[bi].six_dof);
        }
        /* a NaN: the step is taken as it is, and sim.c fails it */
        if (err <= 1 || h <= 1e-6 || err != err)
            break;
        rejected = 1;
        {
            og_num f = 0.9 * og_pow(err, expo);
            h *= f < 0.2 ? 0.2 : f;
            if (h < 1e-6)
                h = 1e-6;
        }
    }
    /* a PI controller on the accepted steps (Gustafsson's: the last accepted error's share damps the
     * step's swing where stability, not accuracy, bounds it, as under a parachute) */
    {
        og_num e = err > 1e-10 ? err : (og_num)1e-10;
        og_num ep = c->err_prev[bi] > 1e-10 ? c->err_prev[bi] : (og_num)1e-10;
        grow = rejected || !(c->err_prev[bi] > 0)
                   ? 0.9 * og_pow(e, expo)
                   : 0.9 * og_pow(e, (og_num)0.6 * expo) * og_pow(ep, (og_num)-0.3 * expo);
        c->err_prev[bi] = (og_real)e;
    }
    if (grow > 5)
        grow = 5;
    if (grow < 0.2)
        grow = 0.2;
    /* a step cut short by a bound keeps the longer proposal it had */
    if (!clipped || rejected || h * grow > c->h_next[bi])
        c->h_next[bi] = (og_real)(h * grow);
    *hp = h;
}

/* The last step of a branch other than the lead: from (t0, y0) over h by tb, its stages in the caller's
 * k; th the share of it the branch's flight has reached (1, or where its first event is: the branch
 * flies no further before that event has been handled), reach that time. h 0: none (the branch goes on
 * from its state at the lead's step start). */
typedef struct sub_step {
    const tableau *tb;
    og_num t0, h, th, reach;
    state y0;
} sub_step;

/* the stage that is a step's end derivative (its last; the Rosenbrock pair's F(y1)) */
static int end_stage(const tableau *tb)
{
    return tb == &ROS2 ? 5 : tb->stages - 1;
}

/* A branch's derivative at its last step's end, kept for its next step's start (with its drag area
 * then): valid while the branch's state and drag area are what they were and no event came between. */
static void keep_end(og_sim *s, int bi, const deriv *d)
{
    put_deriv(s->internal.k_ends[bi], d);
    s->internal.k_ends[bi][12] = s->branch[bi].drag_area;
}

/* What was kept of branch bi at the last step's end holds still: no event since, its drag area as it
 * was, the branch where that step left it (not moved since, by a listener or by hand). */
static int kept_valid(const og_sim *s, int bi)
{
    const og_real *e = s->internal.k_ends[bi], *end = s->internal.ends[bi];
    const og_branch *b = &s->branch[bi];
    int i;
    if (!(e[12] >= 0) || e[12] != b->drag_area || s->summary.event_count != s->internal.k_ends_events ||
        s->summary.event_count >= OG_MAX_SIM_EVENTS)
        return 0;
    for (i = 0; i < 3; i++)
        if (b->pos[i] != end[i] || b->vel[i] != end[3 + i] || b->omega[i] != end[6 + i])
            return 0;
    for (i = 0; i < 4; i++)
        if (b->quat[i] != end[9 + i])
            return 0;
    return 1;
}

static int cached_start(const og_sim *s, int bi, deriv *d)
{
    if (!kept_valid(s, bi))
        return 0;
    *d = get_deriv(s->internal.k_ends[bi]);
    return 1;
}

/* the end state of a branch's last step, by the very arithmetic of its step (branch_step, ros_try) */
static state step_end(const sub_step *st, const deriv *k)
{
    const tableau *tb = st->tb;
    og_num w[MAX_STAGES];
    deriv d;
    int j;
    if (tb == &ROS2)
        return og_sim_priv_advance(&st->y0, &k[1], st->h);
    for (j = 0; j < tb->stages - 1; j++)
        w[j] = tb->a[tb->stages - 1][j];
    d = combine(k, w, tb->stages - 1);
    return og_sim_priv_advance(&st->y0, &d, st->h);
}

/* a branch's state at time tt of its last step: at the time reached its end or its event's state,
 * else the step's dense output */
static state sub_state(const sub_step *st, const deriv *k, og_num tt)
{
    if (tt == st->reach)
        return st->th < 1 ? dense_state(st->tb, &st->y0, k, st->h, st->th) : step_end(st, k);
    return dense_state(st->tb, &st->y0, k, st->h, (tt - st->t0) / st->h);
}

/* A pair whose step (its start, its first three stages and its end derivative) is kept from one of the
 * lead's steps to the next: Bogacki-Shampine's and the Rosenbrock pair's, not Dormand-Prince's. */
#define KEPT_STAGES 3
static int keeps(const tableau *tb)
{
    return tb->stages <= KEPT_STAGES + 1;
}

/* branch bi's last step, kept at the end of the lead's step, and taken up again at the next one's
 * start (0: none, or no longer valid) */
static void sub_save(og_sim *s, int bi, const sub_step *st, const deriv *k)
{
    struct og_sim_internal *c = &s->internal;
    int i;
    c->seg_t0[bi] = (og_real)st->t0;
    c->seg_h[bi] = (og_real)st->h;
    c->seg_th[bi] = (og_real)st->th;
    put_state(c->seg_y0[bi], &st->y0);
    for (i = 0; i < KEPT_STAGES; i++)
        put_deriv(c->seg_k[bi][i], &k[i]);
    keep_end(s, bi, &k[end_stage(st->tb)]);
}

static int sub_load(const og_sim *s, int bi, const tableau *tbx, og_num t, sub_step *st, deriv *k)
{
    const struct og_sim_internal *c = &s->internal;
    int i;
    if (!(c->seg_h[bi] > 0) || !(t >= c->seg_t0[bi]) || !kept_valid(s, bi))
        return 0;
    /* no event since: the branch flies the pair it flew */
    st->tb = descends_3dof(s, bi) ? &ROS2 : tbx;
    if (!keeps(st->tb))
        return 0;
    st->t0 = c->seg_t0[bi];
    st->h = c->seg_h[bi];
    st->th = c->seg_th[bi];
    st->reach = st->t0 + st->th * st->h;
    st->y0 = get_state(c->seg_y0[bi]);
    for (i = 0; i < KEPT_STAGES; i++)
        k[i] = get_deriv(c->seg_k[bi][i]);
    k[end_stage(st->tb)] = get_deriv(c->k_ends[bi]);
    return 1;
}

/* How far a branch other than the lead may fly ahead of the lead from t: to the next scheduled action
 * or burnout (the events they start end every branch's step, and each branch flies on from its state
 * there) and the next point of the thrust curve of its own motors. */
static og_num ahead_bound(const og_sim *s, int bi, og_num t)
{
    const struct og_sim_internal *c = &s->internal;
    const og_model *m = s->model;
    og_num bound = next_break(s, t, s->branch[bi].first_stage, s->branch[bi].last_stage);
    int i;
    for (i = 0; i < c->pending_count; i++)
        if (c->pending[i].time > t + 1e-9 && c->pending[i].time < bound)
            bound = c->pending[i].time;
    for (i = 0; i < m->motor_count; i++) {
        const og_motor *mo = m->motors[i].motor;
        og_num tb;
        if (!s->motor_ignited[i] || s->motor_burnt[i])
            continue;
        tb = s->motor_ignition_time[i] + mo->time[mo->point_count - 1];
        if (tb > t + 1e-9 && tb < bound)
            bound = tb;
    }
    return bound;
}

/* Branch bi, not the lead, until its flight reaches te (the lead's step's end): on from its last step
 * (*last, its stages in k) when it has one, else from its state at t (the lead's step's start); over
 * steps of its own (its own pair, step size and error control), each starting from the last one's last
 * stage. Its steps do not stop at te (its state there is then its last step's dense output), only at
 * ahead_bound, and Dormand-Prince's (whose step is not kept) at te. The first step proposed h0 when the
 * branch has no proposal yet. It stops at its first event (on the dense output of the step that has
 * it). Returns the time reached (last->reach). */
static og_num sub_fly(og_sim *s, int bi, const tableau *tbx, og_num t, og_num te, og_num h0, const og_wind *w0,
                      deriv *k, sub_step *last)
{
    struct og_sim_internal *c = &s->internal;
    const int ros = descends_3dof(s, bi);
    const tableau *tb = ros ? &ROS2 : tbx;
    const int d0 = ros ? 3 : 0, dl = end_stage(tb), ahead = keeps(tb);
    const og_num stop = ahead ? ahead_bound(s, bi, t) : te;
    og_num tc;
    state y, y1;
    og_wind ws = *w0;
    c->wind = *w0; /* its steps start at t or later: the wind at t goes on to them */
    if (last->h > 0) {
        y = step_end(last, k);
        tc = last->reach;
        k[d0] = k[end_stage(last->tb)];
    } else {
        y = og_sim_priv_load(&s->branch[bi]);
        tc = t;
        if (!cached_start(s, bi, &k[d0]))
            og_sim_priv_evaluate(s, bi, t, &y, &k[d0], NULL);
    }
    c->k_ends[bi][12] = -1;
    for (;;) {
        og_num h = c->h_next[bi] > 0 ? c->h_next[bi] : h0, rem = stop - tc, th;
        int end = 0, clipped = 0;
        /* with turbulence, no step of the Rosenbrock pair over more than ROS_TURB_STEP s (advance) */
        if (ros && s->launch->wind_turbulence > 0 && h > ROS_TURB_STEP) {
            h = ROS_TURB_STEP;
            clipped = 1;
        }
        /* the last step to its stop, and no sliver of a step left before it: a proposal of more than
         * half the way tries the whole (a rejected try costs less than the second step would) */
        if ((!ahead || rem > 1e-6) && (h >= rem * (1 - 1e-9) || h > 0.5 * rem)) {
            clipped |= h > rem;
            h = rem;
            end = 1;
        }
        branch_step(s, bi, tb, ros, tc, &h, clipped, &ws, &y, k, &y1);
        if (h < rem)
            end = 0; /* shortened by its error */
        th = first_event(s, bi, tb, &y, &y1, k, h, 1);
        last->tb = tb;
        last->t0 = tc;
        last->h = h;
        last->th = th;
        last->y0 = y;
        if (th < 1)
            return last->reach = tc + th * h;
        last->reach = end && !ahead ? te : tc + h;
        if (last->reach >= te)
            return last->reach;
        tc = last->reach;
        y = y1;
        k[d0] = k[dl];
        ws = c->wind; /* at tc: the last stage was there */
    }
}

/* Whether the speed on a step's dense output may pass vmax: |v(th)| <= |v0| + h sum_i |w_i(th)| |k_i.a|,
 * and sum_i |w_i(th)| is at most 1.07 (Bogacki-Shampine), 1.66 (Dormand-Prince), 1 (the Rosenbrock
 * pair) on [0, 1]: a step whose bound is below vmax cannot hold a new maximum (under a parachute, with
 * turbulence, the speed peaks within many steps, each searched for nothing before) */
static int may_exceed(const tableau *tb, const state *y0, const deriv *k, og_num h, og_num vmax)
{
    og_num a2 = 0, x;
    int i;
    for (i = 0; i < tb->stages; i++)
        if ((x = vdot(k[i].a, k[i].a)) > a2)
            a2 = x;
    return og_sqrt(vdot(y0->v, y0->v)) + 2 * h * og_sqrt(a2) > vmax;
}

static og_num advance(og_sim *s, const tableau *tb, const deriv *k1, og_num t, og_num dt_max)
{
    struct og_sim_internal *c = &s->internal;
    const og_wind w0 = c->wind;
    const og_flight_data data0 = s->data;
    const tableau *tbx = tb;
    og_num hmax = dt_max, h, th_end = 1, brk, t_end;
    const int nb = s->model->stage_count < OG_MAX_STAGES ? s->model->stage_count : OG_MAX_STAGES;
    deriv k[OG_MAX_STAGES][MAX_STAGES];
    state y0[OG_MAX_STAGES], y1[OG_MAX_STAGES];
    sub_step last[OG_MAX_STAGES];
    og_real h_keep[OG_MAX_STAGES], e_keep[OG_MAX_STAGES];
    int bi, i, lead = -1, clipped = 0, rewound = 0, ros, again, flown = 0;
    const deriv *kstart, *kend;

    for (bi = 0; bi < nb && lead < 0; bi++)
        if (s->branch[bi].active)
            lead = bi;
    if (lead < 0)
        return dt_max;
    if (s->config.max_step > 0 && hmax > s->config.max_step)
        hmax = s->config.max_step;
    brk = next_break(s, t, 0, OG_MAX_STAGES);
    if (brk - t < hmax && brk - t > 1e-6)
        hmax = brk - t;
    /* the lead (the main flight, or the first branch still flying once it has landed) chooses the step;
     * descending in 3 DOF, no motor burning, it flies the Rosenbrock pair, whose step the drag's
     * relaxation does not bound (its stages in k[bi][0..2], the derivatives in k[bi][3..5]) */
    ros = descends_3dof(s, lead) && !(brk < OG_NUM_HUGE);
    if (ros) {
        tb = &ROS2;
        /* with turbulence, no step over more than ROS_TURB_STEP s of the wind: its three samples
         * would alias the gusts between them, which the error estimate, made of the same samples,
         * does not see */
        if (s->launch->wind_turbulence > 0 && hmax > ROS_TURB_STEP)
            hmax = ROS_TURB_STEP;
    }
    h = c->h_next[lead] > 0 ? c->h_next[lead] : (og_num)1e-3;
    if (h > hmax) {
        h = hmax;
        clipped = 1;
    }
    y0[lead] = og_sim_priv_load(&s->branch[lead]);
    if (lead == 0) {
        k[0][ros ? 3 : 0] = *k1;
    } else {
        /* a lead other than the main flight starts from its last step's end derivative, as the others */
        if (!cached_start(s, lead, &k[lead][ros ? 3 : 0]))
            og_sim_priv_evaluate(s, lead, t, &y0[lead], &k[lead][ros ? 3 : 0], NULL);
        c->k_ends[lead][12] = -1;
        c->seg_h[lead] = 0;
    }
    branch_step(s, lead, tb, ros, t, &h, clipped, &w0, &y0[lead], k[lead], &y1[lead]);
    th_end = first_event(s, lead, tb, &y0[lead], &y1[lead], k[lead], h, 1);
    t_end = t + th_end * h;

    /* every other branch flies on over steps of its own until it reaches the lead's step's end (a spent
     * booster's tumble does not shorten the sustainer's step, nor does the sustainer's pitch
     * oscillation the booster's), its last step reaching past that end as far as its own error
     * control takes it (its state at the end then that step's dense output, and the step kept for the
     * lead's next steps: no step of its own until the lead has passed it); the first event of any of
     * them ends every branch's step there, and a branch whose last step began after it is flown again
     * from the start, its error control as it was then */
    for (bi = 0; bi < nb; bi++) {
        h_keep[bi] = c->h_next[bi];
        e_keep[bi] = c->err_prev[bi];
        last[bi].h = 0;
        last[bi].reach = t;
        if (bi > lead && s->branch[bi].active)
            (void)sub_load(s, bi, tbx, t, &last[bi], k[bi]);
    }
    do {
        again = 0;
        for (bi = lead + 1; bi < nb; bi++) {
            sub_step *st = &last[bi];
            og_num te;
            if (!s->branch[bi].active)
                continue;
            if (st->h > 0 && st->t0 > t_end) {
                st->h = 0;
                st->reach = t;
                c->h_next[bi] = h_keep[bi];
                c->err_prev[bi] = e_keep[bi];
            }
            if (st->h > 0 && st->reach >= t_end)
                continue; /* its last step spans the end */
            if (st->h > 0 && st->th < 1) {
                t_end = st->reach; /* its event, found before, comes first */
                again = 1;
                continue;
            }
            te = sub_fly(s, bi, tbx, t, t_end, h, &w0, k[bi], st);
            flown = 1;
            if (te < t_end) {
                t_end = te;
                again = 1;
            }
        }
    } while (again);
    if (t_end < t + th_end * h)
        th_end = (t_end - t) / h; /* a branch's event before the lead's end */
    if (th_end < 1)
        y1[lead] = dense_state(tb, &y0[lead], k[lead], h, th_end);
    for (bi = lead + 1; bi < nb; bi++) {
        const sub_step *st = &last[bi];
        if (!s->branch[bi].active)
            continue;
        y1[bi] = sub_state(st, k[bi], t_end);
        if (st->th < 1 && st->reach == t_end) {
            /* its event, at the step's end (sim.c handles it): the branch flies on from there afresh */
            c->seg_h[bi] = 0;
            c->k_ends[bi][12] = -1;
        } else if (keeps(st->tb)) {
            sub_save(s, bi, st, k[bi]);
        } else {
            /* Dormand-Prince's: its end derivative kept when its step ended at the lead's end */
            c->seg_h[bi] = 0;
            if (st->reach == t_end)
                keep_end(s, bi, &k[bi][end_stage(st->tb)]);
            else
                c->k_ends[bi][12] = -1;
        }
    }
    if (lead > 0 && th_end == 1)
        keep_end(s, lead, &k[lead][end_stage(tb)]);
    for (bi = 0; bi < nb; bi++)
        if (s->branch[bi].active)
            put_state(c->ends[bi], &y1[bi]);
    c->k_ends_events = s->summary.event_count;

    /* the main branch's maximum velocity within the step, on the dense output: the Mach number and
     * the acceleration taken with it */
    kstart = &k[lead][ros ? 3 : 0];
    kend = &k[lead][ros ? 5 : tb->stages - 1];
    if (s->branch[0].active && s->branch[0].lifted && vdot(y0[0].v, kstart->a) > 0 && vdot(y1[0].v, kend->a) < 0 &&
        may_exceed(tb, &y0[0], k[0], h, s->summary.max_velocity)) {
        /* the speed rises at the step's start and falls at its end (the last stage's derivative is
         * the end state's, or the event's state's near enough to say so) */
        enum { N = 8 };
        og_num best = -1, v2[N + 1];
        int bth = 0;
        vec p, v;
        for (i = 0; i <= N; i++) {
            dense_pv(tb, &y0[0], k[0], h, th_end * (og_num)i / N, &p, &v);
            v2[i] = vdot(v, v);
            if (v2[i] > best) {
                best = v2[i];
                bth = i;
            }
        }
        if (bth > 0 && bth < N && best > (og_num)s->summary.max_velocity * s->summary.max_velocity) {
            /* golden section on the samples either side */
            og_num a = th_end * (og_num)(bth - 1) / N, b = th_end * (og_num)(bth + 1) / N, g = 0.6180339887498949;
            og_num x1 = b - g * (b - a), x2 = a + g * (b - a), f1, f2;
            og_flight_data data;
            dense_pv(tb, &y0[0], k[0], h, x1, &p, &v);
            f1 = vdot(v, v);
            dense_pv(tb, &y0[0], k[0], h, x2, &p, &v);
            f2 = vdot(v, v);
            for (i = 0; i < 40 && (b - a) * h > 1e-7; i++) {
                if (f1 > f2) {
                    b = x2;
                    x2 = x1;
                    f2 = f1;
                    x1 = b - g * (b - a);
                    dense_pv(tb, &y0[0], k[0], h, x1, &p, &v);
                    f1 = vdot(v, v);
                } else {
                    a = x1;
                    x1 = x2;
                    f1 = f2;
                    x2 = a + g * (b - a);
                    dense_pv(tb, &y0[0], k[0], h, x2, &p, &v);
                    f2 = vdot(v, v);
                }
            }
            {
                og_num tm = 0.5 * (a + b);
                state ym = dense_state(tb, &y0[0], k[0], h, tm);
                og_flight_data keep = s->data;
                record_at(s, &w0, t + tm * h, &ym, &data);
                rewound = 1;
                s->data = keep;
                if (data.total_velocity > s->summary.max_velocity)
                    s->summary.max_velocity = data.total_velocity;
                if (data.mach > s->summary.max_mach)
                    s->summary.max_mach = data.mach;
                if (data.total_acceleration > s->summary.max_acceleration && s->branch[0].six_dof)
                    s->summary.max_acceleration = data.total_acceleration;
            }
        }
    }

    /* a trace's samples inside the step, at their own times (the one at the step's end is sim.c's) */
    if (s->config.trace && s->config.trace->interval > 0 && s->branch[0].active) {
        og_trace *tr = s->config.trace;
        og_flight_data keep = s->data;
        while (tr->samples && tr->count < tr->capacity && tr->next < t + th_end * h - 1e-9) {
            og_num tn = tr->next > t ? tr->next : t;
            state ys = dense_state(tb, &y0[0], k[0], h, (tn - t) / h);
            record_at(s, &w0, tn, &ys, &tr->samples[tr->count]);
            rewound = 1;
            tr->samples[tr->count].time_step = (og_real)(th_end * h);
            tr->count++;
            tr->next = (og_real)(tr->next + tr->interval);
        }
        s->data = keep;
    }

    if (th_end < 1 || rewound || flown) {
        /* the wind's samples from the step's start to its end, no further (the evaluations past an
         * event's end, or of a branch flying ahead, went beyond it, a record inside the step took them
         * back): what comes next starts there */
        og_real we, wn;
        c->wind = w0;
        og_wind_at(&c->wind, (og_real)(t + th_end * h), c->ends[0][2] > 0 ? c->ends[0][2] : 0, &we, &wn);
    }
    if (th_end < 1) {
        /* the last stage's record was past the event: the record stays the last step's (sim.c takes
         * the new one at the event's state, unless the flight ends there, as RK4's does) */
        s->data = data0;
        c->fsal = 0;
    } else {
        /* the last stage was the main branch's record at its end state: its derivative is the next
         * step's first */
        put_deriv(c->k1_cache, kend);
        c->fsal = lead == 0;
    }
    return th_end * h;
}

static og_status init(og_sim *s, og_error *err)
{
    if (!(s->config.tolerance >= 0 && s->config.tolerance < 1)) {
        return og_error_set(err, OG_ERR_RANGE, "og_sim_config.tolerance %g is not in [0, 1)",
                            (double)s->config.tolerance);
    }
    if (!(s->config.tolerance > 0))
        s->config.tolerance = (og_real)1e-3;
    return OG_OK;
}

static state end_state(const og_sim *s, int bi)
{
    return get_state(s->internal.ends[bi]);
}

static og_num advance_dp54(og_sim *s, const deriv *k1, og_num t, og_num dt_max)
{
    return advance(s, &DP54, k1, t, dt_max);
}

static og_num advance_bs32(og_sim *s, const deriv *k1, og_num t, og_num dt_max)
{
    return advance(s, &BS32, k1, t, dt_max);
}

const og_integrator og_integrator_adaptive = { "adaptive", init, advance_bs32, end_state };
const og_integrator og_integrator_dp54 = { "dp54", init, advance_dp54, end_state };

const char *og_integrator_name(const og_integrator *integrator)
{
    return integrator ? integrator->name : "rk4";
}
