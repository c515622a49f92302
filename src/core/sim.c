/* Flight simulation (chapter 4): 6-DOF RK4 with the quaternion update of eq. 4.24, the launch guide,
 * events (Table 4.2), staging, recovery in 3 DOF (4.2.5), the adaptive step, sensors, summary. */
#include "num-priv.h"
#include <math.h>
#include <string.h>
#include "ogive/sim.h"
#include "abi-priv.h"
#include "atmosphere-priv.h"
#include "sim-priv.h"
#include "watch-priv.h"

#define DEG (OG_PI / 180.0)

/* ==== small vector algebra (og_num inside) ========================================================== */

static vec v3(og_num x, og_num y, og_num z)
{
    vec r;
    r.x = x;
    r.y = y;
    r.z = z;
    return r;
}
static vec vadd(vec a, vec b) { return v3(a.x + b.x, a.y + b.y, a.z + b.z); }
static vec vsub(vec a, vec b) { return v3(a.x - b.x, a.y - b.y, a.z - b.z); }
static vec vmul(vec a, og_num k) { return v3(a.x * k, a.y * k, a.z * k); }
static og_num vdot(vec a, vec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static vec vcross(vec a, vec b) { return v3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x); }
static og_num vlen(vec a) { return og_sqrt(vdot(a, a)); }

static quat qmul(quat a, quat b)
{
    quat r;
    r.w = a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z;
    r.x = a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y;
    r.y = a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x;
    r.z = a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w;
    return r;
}

static quat qnorm(quat q)
{
    og_num n = og_sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    if (n > 0.0) {
        q.w /= n;
        q.x /= n;
        q.y /= n;
        q.z /= n;
    } else {
        q.w = 1.0;
        q.x = q.y = q.z = 0.0;
    }
    return q;
}

/* The unit quaternion of a rotation by the vector r (angle |r| about r), eq. 4.13. */
static quat qrot(vec r)
{
    og_num a2 = vdot(r, r), a;
    quat q;
    if (a2 < 1e-6) {
        /* |r| < 1e-3 (most steps): the series of cos(a/2) and sin(a/2)/a, exact to 1e-19 */
        og_num k = 0.5 - a2 / 48.0;
        q.w = 1.0 - a2 / 8.0 + a2 * a2 / 384.0;
        q.x = k * r.x;
        q.y = k * r.y;
        q.z = k * r.z;
        return q;
    }
    if (a2 < 0.04) {
        /* |r| < 0.2: the same series in x = a^2/4 to x^5, the first terms left out below 2e-21 */
        og_num x = 0.25 * a2;
        og_num k = 0.5 + x * (-1.0 / 12 + x * (1.0 / 240 + x * (-1.0 / 10080 + x * (1.0 / 725760 + x * (-1.0 / 79833600)))));
        q.w = 1.0 + x * (-0.5 + x * (1.0 / 24 + x * (-1.0 / 720 + x * (1.0 / 40320 + x * (-1.0 / 3628800)))));
        q.x = k * r.x;
        q.y = k * r.y;
        q.z = k * r.z;
        return q;
    }
    a = og_sqrt(a2);
    q.w = og_cos(0.5 * a);
    q.x = og_sin(0.5 * a) * r.x / a;
    q.y = og_sin(0.5 * a) * r.y / a;
    q.z = og_sin(0.5 * a) * r.z / a;
    return q;
}

/* body -> world */
static vec qapply(quat q, vec v)
{
    vec u = v3(q.x, q.y, q.z);
    vec t = vmul(vcross(u, v), 2.0);
    return vadd(vadd(v, vmul(t, q.w)), vcross(u, t));
}

/* world -> body */
static vec qinv_apply(quat q, vec v)
{
    quat c = q;
    c.x = -c.x;
    c.y = -c.y;
    c.z = -c.z;
    return qapply(c, v);
}

/* ==== state ========================================================================================= */

static state load_state(const og_branch *b)
{
    state s;
    s.p = v3(b->pos[0], b->pos[1], b->pos[2]);
    s.v = v3(b->vel[0], b->vel[1], b->vel[2]);
    s.w = v3(b->omega[0], b->omega[1], b->omega[2]);
    s.q.w = b->quat[0];
    s.q.x = b->quat[1];
    s.q.y = b->quat[2];
    s.q.z = b->quat[3];
    return s;
}

static void store_state(og_branch *b, const state *s)
{
    b->pos[0] = (og_real)s->p.x;
    b->pos[1] = (og_real)s->p.y;
    b->pos[2] = (og_real)s->p.z;
    b->vel[0] = (og_real)s->v.x;
    b->vel[1] = (og_real)s->v.y;
    b->vel[2] = (og_real)s->v.z;
    b->omega[0] = (og_real)s->w.x;
    b->omega[1] = (og_real)s->w.y;
    b->omega[2] = (og_real)s->w.z;
    b->quat[0] = (og_real)s->q.w;
    b->quat[1] = (og_real)s->q.x;
    b->quat[2] = (og_real)s->q.y;
    b->quat[3] = (og_real)s->q.z;
}

/* ==== names ========================================================================================= */

const char *og_sim_event_str(og_sim_event_type t)
{
    static const char *const n[OG_SIM_EVENT_COUNT] = {
        "launch", "ignition", "liftoff", "launch_rod_cleared", "burnout", "ejection", "stage_separation",
        "apogee", "recovery_deployment", "ground_hit", "tumble", "unstable", "end",
    };
    return (unsigned)t < OG_SIM_EVENT_COUNT ? n[t] : "unknown";
}

/* ==== pending actions =============================================================================== */

enum { ACT_IGNITE = 1, ACT_EJECT, ACT_SEPARATE, ACT_DEPLOY };

static void schedule(og_sim *s, og_num time, int action, int index)
{
    if (s->internal.pending_count < OG_MAX_PENDING) {
        s->internal.pending[s->internal.pending_count].time = (og_real)time;
        s->internal.pending[s->internal.pending_count].action = action;
        s->internal.pending[s->internal.pending_count].index = index;
        s->internal.pending_count++;
    }
}

/* ==== mass, thrust and forces ======================================================================= */

typedef struct inertia {
    og_num m, cg, il, ir, thrust, nozzle, motor_mass;
} inertia;

/* The branch's stages without motors, plus its motors at time t. *settled: 1 when no motor's state
 * changes after t (every motor unlit, or past its curve's end: og_motor_state_at's constant branches)
 * until an event. */
static inertia branch_inertia(const og_sim *s, const og_branch *b, og_num t, int *settled)
{
    const og_model *m = s->model;
    og_num mm = m->stack[b->first_stage][b->last_stage].mass;
    og_num mx = m->stack[b->first_stage][b->last_stage].moment;
    og_num j = m->stack[b->first_stage][b->last_stage].j;
    og_num rot = m->stack[b->first_stage][b->last_stage].rot;
    og_num thrust = 0, nozzle = 0, motor_mass = 0;
    int i;
    inertia r;
    for (i = 0; i < m->motor_count; i++) {
        const og_model_motor *mo = &m->motors[i];
        og_motor_state ms;
        og_num tr, n = (og_num)mo->copies, mass, cg;
        if (mo->stage < b->first_stage || mo->stage > b->last_stage)
            continue;
        tr = s->motor_ignited[i] ? t - s->motor_ignition_time[i] : -1.0;
        og_motor_state_at(mo->motor, (og_real)tr, &ms);
        if (s->motor_ignited[i] && mo->motor->point_count >= 2 &&
            !((og_real)tr > mo->motor->time[mo->motor->point_count - 1]))
            *settled = 0;
#if OG_WITH_OPENROCKET_DRAG
        if (s->config.drag_model == OG_DRAG_OPENROCKET) {
            /* OpenRocket 24 weighs a motor at the burn time of the first motor of the same curve in its
             * list of the branch's motors, its own or another mount's (docs/acceptance.md) */
            int k, first = i;
            for (k = 0; k < m->motor_count; k++)
                if (m->motors[k].motor == mo->motor && m->motors[k].stage >= b->first_stage &&
                    m->motors[k].stage <= b->last_stage && m->motors[k].or_rank < m->motors[first].or_rank)
                    first = k;
            if (first != i) {
                og_motor_state other;
                og_motor_state_at(mo->motor,
                                  (og_real)(s->motor_ignited[first] ? t - s->motor_ignition_time[first] : -1.0),
                                  &other);
                other.thrust = ms.thrust;
                ms = other;
            }
        }
#endif
        mass = ms.mass * n;
        cg = mo->x + ms.cg;
        mm += mass;
        mx += mass * cg;
        j += n * ms.inertia_transverse + mass * cg * cg + 0.5 * ms.mass * mo->radial2;
        rot += n * ms.inertia_axial + ms.mass * mo->radial2;
        motor_mass += mass;
        /* after the burnout event the motor gives nothing, even at the curve's last point */
        if (s->motor_ignited[i] && !s->motor_burnt[i] && tr >= 0.0 && ms.thrust > 0) {
            thrust += ms.thrust * n;
            nozzle += mo->nozzle_area;
        }
    }
    r.m = mm;
    r.cg = mm > 0 ? mx / mm : 0;
    r.il = mm > 0 ? j - mm * r.cg * r.cg : 0;
    if (r.il < 1e-9)
        r.il = 1e-9;
    r.ir = rot > 1e-10 ? rot : 1e-10;
    r.thrust = thrust;
    r.nozzle = nozzle;
    r.motor_mass = motor_mass;
    return r;
}

/* ==== one evaluation of the derivatives ============================================================= */

/* What one evaluation finds on its way, phase by phase. */
typedef struct flow {
    inertia in;              /* the branch's masses and thrust at t */
    og_air air;              /* at the state's altitude */
    og_num g;                /* m/s^2 */
    og_real we, wn;          /* m/s, the wind towards east and north */
    vec gvec;                /* m/s^2, world */
    vec vair;                /* m/s, world: the velocity through the air */
    og_num speed, mach, q;   /* m/s; -; Pa, the dynamic pressure (0 in vacuum) */
    int aero_done;           /* af and aoa were computed */
    og_num aoa;              /* rad */
    og_aero_forces af;
} flow;

/* Phase 1, the masses: k2 and k3 are at the same time, so are their masses; and once the motors have
 * settled (unlit or burnt out: most of a flight) the main branch's masses stay as they are until an
 * event. */
static inertia eval_inertia(og_sim *s, int bi, og_num t)
{
    struct og_sim_internal *c = &s->internal;
    inertia in;
    int settled = 1;
    if (bi == 0 && c->inertia_valid &&
        (c->inertia_time == t || (c->inertia_valid == 2 && t >= c->inertia_time))) {
        in.m = c->inertia_cache[0];
        in.cg = c->inertia_cache[1];
        in.il = c->inertia_cache[2];
        in.ir = c->inertia_cache[3];
        in.thrust = c->inertia_cache[4];
        in.nozzle = c->inertia_cache[5];
        in.motor_mass = c->inertia_cache[6];
        return in;
    }
    in = branch_inertia(s, &s->branch[bi], t, &settled);
    if (bi == 0) {
        c->inertia_cache[0] = (og_real)in.m;
        c->inertia_cache[1] = (og_real)in.cg;
        c->inertia_cache[2] = (og_real)in.il;
        c->inertia_cache[3] = (og_real)in.ir;
        c->inertia_cache[4] = (og_real)in.thrust;
        c->inertia_cache[5] = (og_real)in.nozzle;
        c->inertia_cache[6] = (og_real)in.motor_mass;
        c->inertia_time = (og_real)t;
        c->inertia_valid = settled ? 2 : 1;
    }
    return in;
}

/* Phase 2, the surroundings: air, gravity and wind at the state, the flow they make. */
#if OG_WITH_FAST_STEPS
static void eval_air(og_sim *s, og_num t, const state *st, flow *f, int record)
#else
static void eval_air(og_sim *s, og_num t, const state *st, flow *f)
#endif
{
    og_num alt = st->p.z, h = alt + s->launch->altitude;
#if OG_WITH_FAST_STEPS
    {
        /* og_atmosphere_local_at written out, with only what the evaluation reads: the density, the
         * speed of sound and the kinematic viscosity, and for the record the temperature and pressure
         * too (the dynamic viscosity is left unset: nothing reads it) */
        const og_air_local *l = &s->internal.air;
        og_num ha = (og_real)h, dh = ha - l->altitude;
        if (ha >= l->lo && ha <= l->hi) {
            og_num half = 0.5 * dh;
#define TERM(q) (og_real)((og_num)l->at.q + dh * ((og_num)l->slope.q + half * (og_num)l->curvature.q))
            f->air.density = TERM(density);
            f->air.speed_of_sound = TERM(speed_of_sound);
            f->air.kinematic_viscosity = TERM(kinematic_viscosity);
            if (record) {
                f->air.temperature = (og_real)(l->at.temperature + dh * l->slope.temperature);
                f->air.pressure = TERM(pressure);
            }
#undef TERM
        } else {
            og_atmosphere_local_at(&s->internal.atmosphere, l, (og_real)h, &f->air);
        }
    }
#else
    og_atmosphere_local_at(&s->internal.atmosphere, &s->internal.air, (og_real)h, &f->air);
#endif
#if OG_WITH_FAST_STEPS
    {
        /* og_gravity_reduce written out (four times a step) */
        og_real hr = (og_real)h;
        og_num rq = OG_EARTH_RADIUS / (OG_EARTH_RADIUS + hr);
        f->g = (og_real)(s->internal.gravity_surface * rq * rq);
    }
#else
    f->g = og_gravity_reduce(s->internal.gravity_surface, (og_real)h);
#endif
    f->gvec = v3(0, 0, -f->g);
    f->we = f->wn = 0;
#if OG_WITH_FAST_STEPS
    {
        /* og_wind_at's own answer to the same call again (k3 at k2's time, the record at k4's: half
         * the evaluations), without the call */
        const og_wind *w = &s->internal.wind;
        const og_launch *l = w->launch;
        if (l && w->last_valid && (og_real)t == w->last_time &&
            (!(l->wind_model == OG_WIND_MULTILEVEL && l->wind_level_count > 0) ||
             (og_real)(alt > 0 ? alt : 0) == w->last_altitude)) {
            f->we = w->last_east;
            f->wn = w->last_north;
        } else {
            og_wind_at(&s->internal.wind, (og_real)t, (og_real)(alt > 0 ? alt : 0), &f->we, &f->wn);
        }
    }
#else
    og_wind_at(&s->internal.wind, (og_real)t, (og_real)(alt > 0 ? alt : 0), &f->we, &f->wn);
#endif
    f->vair = vsub(st->v, v3(f->we, f->wn, 0));
    f->speed = vlen(f->vair);
    f->mach = f->speed / f->air.speed_of_sound;
    f->q = s->config.vacuum ? 0.0 : 0.5 * f->air.density * f->speed * f->speed;
    f->aero_done = 0;
    f->aoa = 0;
}

#if OG_WITH_DRAG_CURVE
static og_real curve_at(const og_real *x, const og_real *y, int n, og_real mach)
{
    int i = 0;
    if (mach <= x[0] || n == 1)
        return y[0];
    if (mach >= x[n - 1])
        return y[n - 1];
    while (i + 2 < n && mach > x[i + 1])
        i++;
    return (og_real)(y[i] + (og_num)(mach - x[i]) / (og_num)(x[i + 1] - x[i]) * (y[i + 1] - y[i]));
}

og_real og_drag_curve_at(const og_drag_curve *c, og_real mach, int power_on)
{
    if (power_on && c->count_on > 0 && c->count_on <= OG_MAX_DRAG_POINTS)
        return curve_at(c->mach_on, c->cd_on, c->count_on, mach);
    if (c->count_off > 0 && c->count_off <= OG_MAX_DRAG_POINTS)
        return curve_at(c->mach_off, c->cd_off, c->count_off, mach);
    return (og_real)NAN;
}
#endif

/* Phase 3 in 3 DOF (under a parachute, tumbling): gravity and the drag of what is deployed. */
static void eval_3dof(og_branch *b, const flow *f, deriv *d)
{
    vec drag = f->speed > 1e-9 ? vmul(f->vair, -f->q * b->drag_area / (f->speed * f->in.m)) : v3(0, 0, 0);
    /* the rate at which drag relaxes the airspeed, d|a|/d|v|: bounds the step */
    b->stiffness = (og_real)(f->air.density * b->drag_area * f->speed / f->in.m);
    d->a = vadd(f->gvec, drag);
    d->w = v3(0, 0, 0);
}

/* Phase 3 in 6 DOF, the aerodynamics: the forces and moments about the CG (body axes) into *force
 * and *torque; with `limits`, also the step limits of choose_step (pitch_omega2, roll_lambda,
 * pitch_lambda), which it reads from the evaluation that gives the next step's k1: the one at the
 * start of a step or the record. */
static void eval_aero(og_sim *s, const og_branch *b, const state *st, flow *f, int limits, vec *force, vec *torque)
{
    const og_model *m = s->model;
    const og_aero_stack *am = &m->aero[b->last_stage];
    og_num aref = am->reference_area, dref = am->reference_length, q = f->q;
    const inertia *in = &f->in;
    og_aero_forces *af = &f->af;
    vec a_body = qinv_apply(st->q, f->vair);
    og_aero_conditions c;
    og_num lat = og_sqrt(a_body.y * a_body.y + a_body.z * a_body.z);
    vec alat = lat > 1e-12 ? v3(0, a_body.y / lat, a_body.z / lat) : v3(0, 1, 0);
    vec ep = v3(0, -alat.z, alat.y), ey = v3(0, -alat.y, -alat.z); /* x_b x alat and -alat, written out */
    og_aero_conditions_init(&c, (og_real)f->mach, f->air.speed_of_sound, f->air.kinematic_viscosity);
    /* atan2(lat, x) for lat >= 0, through one atan (libm's atan2 costs a fifth more, and the angle of
     * attack is taken in every evaluation) */
    c.aoa = (og_real)(a_body.x > lat ? og_atan(lat / a_body.x)
                      : -a_body.x > lat ? OG_PI - og_atan(lat / -a_body.x)
                      : lat > 0 ? 0.5 * OG_PI - og_atan(a_body.x / lat) : 0);
    f->aoa = c.aoa;
    c.theta = m->needs_theta[b->last_stage] ? (og_real)og_atan2(-alat.y, alat.z) : 0;
    c.roll_rate = (og_real)st->w.x;
    c.pitch_rate = (og_real)vdot(st->w, ep);
    c.yaw_rate = (og_real)vdot(st->w, ey);
    c.cg = (og_real)in->cg;
    /* eq. 3.94 takes the thrusting motors' area off the base; OpenRocket, whose results ogive must
     * match, never does (its stored data show the full 0.12 + 0.13 M^2 under thrust, in 0.9.7 and
     * 24.12 alike), so that is the default and the spec's reduction is an option */
    c.thrust_area = s->config.base_drag_exhaust ? (og_real)in->nozzle : 0;
    c.fin_cant = s->fin_cant;
    c.drag_model = s->config.drag_model;
    og_aero_compute_stack(am, &m->aero_parts, &c, af, NULL);
#if OG_WITH_DRAG_CURVE
    if (s->config.drag_curve || s->config.drag_scale > 0) {
        /* the team's C_D0 in place of the prediction's, the axial coefficient rescaled with it (the
         * angle-of-attack factor kept), then the scale */
        og_num cd = af->cd, ca = af->ca;
        if (s->config.drag_curve) {
            og_real cv = og_drag_curve_at(s->config.drag_curve, (og_real)f->mach, in->thrust > 0);
            if (cv == cv) {
                ca = cd > 0 ? ca * (og_num)cv / cd : (og_num)cv;
                cd = cv;
            }
        }
        if (s->config.drag_scale > 0) {
            cd *= s->config.drag_scale;
            ca *= s->config.drag_scale;
        }
        af->cd = (og_real)cd;
        af->ca = (og_real)ca;
    }
#endif
    f->aero_done = 1;
    if (limits) {
        og_num wl, damp;
        /* the square of the pitch oscillation's natural frequency, for the step limit */
        s->internal.pitch_omega2 = (og_real)(q * aref * og_fabs(af->cn_alpha * (af->cp - in->cg)) / in->il);
        /* and how fast roll damping alone would stop the roll (1/s), from its ratio to the rate */
        s->internal.roll_lambda = og_fabs(st->w.x) > 1e-6
                                      ? (og_real)(q * aref * dref * og_fabs(af->cl_damping / st->w.x) / in->ir)
                                      : 0;
        /* and the pitch and yaw damping's (eqs. 3.59-3.60, quadratic in the rate: its derivative is
         * twice the ratio) */
        wl = og_sqrt(c.pitch_rate * c.pitch_rate + c.yaw_rate * c.yaw_rate);
        damp = og_fabs(af->pitch_damping) + og_fabs(af->yaw_damping);
        s->internal.pitch_lambda = wl > 1e-6 ? (og_real)(2.0 * q * aref * dref * damp / (wl * in->il)) : 0;
    }
    /* eq. 3.1-3.3: forces and moments about the CG (written out: x_b = (1, 0, 0), alat = (0, y, z),
     * ep = x_b x alat = (0, -z, y), ey = -alat). The side force and yaw moment of 1- and 2-fin sets
     * (af->cside, af->cyaw) are not flown: OpenRocket, whose flights ogive matches, has none
     * (docs/pods-and-boosters.md 5.1), and with them a design of uneven fin sets (the powered-pods example's
     * strakes) yaws off in a flight OpenRocket flies straight */
    {
        og_num fa = -q * aref * af->ca, fn = -q * aref * af->cn, fs = 0;
        og_num tp = q * aref * dref * (af->cm - af->cn * in->cg / dref);
        og_num ty = 0;
        *force = v3(fa, alat.y * fn + ep.y * fs, alat.z * fn + ep.z * fs);
        *torque = v3(q * aref * dref * af->cl, ep.y * tp + ey.y * ty, ep.z * tp + ey.z * ty);
    }
    if (s->config.listener.forces)
        s->config.listener.forces(s->config.listener.user, s, af);
}

/* Phase 4 in 6 DOF, the motion: thrust added, along the rod while on it, else Newton's and Euler's
 * equations. */
static void eval_6dof(const og_sim *s, const og_branch *b, const state *st, const flow *f, vec force, vec torque,
                      deriv *d)
{
    const inertia *in = &f->in;
    vec f_world = qapply(st->q, vadd(force, vmul(v3(1, 0, 0), in->thrust)));
    vec acc = vadd(vmul(f_world, 1.0 / in->m), f->gvec);
    if (b->on_rod) {
        /* along the rod only, never backwards into the pad; no rotation */
        vec rod = v3(s->internal.rod_dir[0], s->internal.rod_dir[1], s->internal.rod_dir[2]);
        og_num along = vdot(acc, rod), vel = vdot(st->v, rod);
        if (!b->lifted && along <= 0.0 && vel <= 0.0)
            along = 0.0;
        d->a = vmul(rod, along);
        d->v = vmul(rod, vel);
#if OG_WITH_OPENROCKET_DRAG
        if (s->config.drag_model == OG_DRAG_OPENROCKET) {
            /* OpenRocket 24 holds the rocket to the rod only once it has lifted off: before, the whole
             * acceleration (none while it points down), so that a leaning rocket's thrust pushes it
             * sideways off the rod's line; the velocity is never projected (docs/acceptance.md) */
            if (!b->lifted)
                d->a = acc.z < 0.0 ? v3(0, 0, 0) : acc;
            d->v = st->v;
        }
#endif
        d->w = v3(0, 0, 0);
    } else {
        /* Euler's equations with I = diag(I_rot, I_long, I_long) */
        vec iw = v3(in->ir * st->w.x, in->il * st->w.y, in->il * st->w.z);
        vec gyro = vcross(st->w, iw);
        d->a = acc;
        d->dw = v3((torque.x - gyro.x) / in->ir, (torque.y - gyro.y) / in->il, (torque.z - gyro.z) / in->il);
    }
}

/* Phase 5, the record: what a step's data and the sensors show. */
static void eval_record(og_sim *s, const og_branch *b, const state *st, const flow *f, const deriv *d,
                        og_flight_data *data)
{
    const og_aero_stack *am = &s->model->aero[b->last_stage];
    const inertia *in = &f->in;
    vec acc = d->a;
    data->altitude = (og_real)st->p.z;
    data->vertical_velocity = (og_real)st->v.z;
    data->total_velocity = (og_real)vlen(st->v);
    data->vertical_acceleration = (og_real)acc.z;
    data->total_acceleration = (og_real)vlen(acc);
    data->east = (og_real)st->p.x;
    data->north = (og_real)st->p.y;
    data->lateral_distance = (og_real)og_sqrt(st->p.x * st->p.x + st->p.y * st->p.y);
    data->roll_rate = (og_real)st->w.x;
    data->pitch_rate = (og_real)st->w.y;
    data->yaw_rate = (og_real)st->w.z;
    data->mass = (og_real)in->m;
    data->motor_mass = (og_real)in->motor_mass;
    data->cg = (og_real)in->cg;
    data->inertia_long = (og_real)in->il;
    data->inertia_rot = (og_real)in->ir;
    data->thrust = (og_real)in->thrust;
    data->mach = (og_real)f->mach;
    data->air_density = f->air.density;
    data->air_pressure = f->air.pressure;
    data->air_temperature = f->air.temperature;
    data->speed_of_sound = f->air.speed_of_sound;
    data->wind_speed = (og_real)og_sqrt(f->we * f->we + f->wn * f->wn);
    data->gravity = (og_real)f->g;
    if (f->aero_done) {
        const og_aero_forces *af = &f->af;
        data->aoa = (og_real)f->aoa;
        data->cp = af->cp;
        data->cn = af->cn;
        data->cd = af->cd;
        data->cd_friction = af->cd_friction;
        data->cd_pressure = af->cd_pressure;
        data->cd_base = af->cd_base;
        data->drag = (og_real)(f->q * am->reference_area * af->cd);
        data->reynolds = af->reynolds;
        data->stability = af->cn_alpha > 0 ? (og_real)((af->cp - in->cg) / am->reference_length)
                                           : (og_real)NAN;
    } else {
        data->aoa = 0;
        data->cp = (og_real)NAN;
        data->cn = 0;
        data->cd = 0;
        data->cd_friction = data->cd_pressure = data->cd_base = 0;
        data->drag = (og_real)(f->q * b->drag_area);
        data->reynolds = 0;
        data->stability = (og_real)NAN;
    }
    {
        /* the accelerometer: (total acceleration - gravity) in the body frame */
        vec sf = qinv_apply(st->q, vsub(d->a, f->gvec));
        s->internal.specific_force[0] = (og_real)sf.x;
        s->internal.specific_force[1] = (og_real)sf.y;
        s->internal.specific_force[2] = (og_real)sf.z;
    }
}

/* The derivatives of branch bi's state st at time t into *d; the record into *data when not NULL;
 * with `limits` the step limits too (eval_aero). */
static void evaluate(og_sim *s, int bi, og_num t, const state *st, deriv *d, og_flight_data *data, int limits)
{
    og_branch *b = &s->branch[bi];
    flow f;
    s->summary.evaluations++;
    f.in = eval_inertia(s, bi, t);
#if OG_WITH_FAST_STEPS
    eval_air(s, t, st, &f, data != NULL);
#else
    eval_air(s, t, st, &f);
#endif
    d->v = st->v;
    d->w = st->w;
    d->dw = v3(0, 0, 0);
    if (!b->six_dof) {
        eval_3dof(b, &f, d);
    } else {
        vec force = v3(0, 0, 0), torque = v3(0, 0, 0);
        if (f.speed > 1e-6 && !s->config.vacuum)
            eval_aero(s, b, st, &f, limits, &force, &torque);
        eval_6dof(s, b, st, &f, force, torque, d);
    }
    if (data)
        eval_record(s, b, st, &f, d, data);
}

/* The air for the RK4 stages of a step, to second order (og_atmosphere_local) within AIR_REACH of
 * where it was last computed: its third-order terms stay below 5e-8 there (about (40 m / H)^3 / 6, H
 * the scale height; 1e-8 in the troposphere). A step starting more than AIR_REUSE away computes it
 * again (og_atmosphere_at, with its pow, about once per 15 m of climb). */
#define AIR_REACH 40.0
#define AIR_REUSE 15.0
static void air_prepare(og_sim *s, og_num h)
{
    og_atmosphere_local(&s->internal.atmosphere, (og_real)h, (og_real)AIR_REACH, &s->internal.air);
}

/* k1 kept from the record to the next step's start */
static void store_deriv(og_sim *s, const deriv *d)
{
    const vec *v[4] = { &d->v, &d->a, &d->w, &d->dw };
    int i;
    for (i = 0; i < 4; i++) {
        s->internal.k1_cache[3 * i] = (og_real)v[i]->x;
        s->internal.k1_cache[3 * i + 1] = (og_real)v[i]->y;
        s->internal.k1_cache[3 * i + 2] = (og_real)v[i]->z;
    }
}

static void load_deriv(const og_sim *s, deriv *d)
{
    vec *v[4] = { &d->v, &d->a, &d->w, &d->dw };
    int i;
    for (i = 0; i < 4; i++)
        *v[i] = v3(s->internal.k1_cache[3 * i], s->internal.k1_cache[3 * i + 1], s->internal.k1_cache[3 * i + 2]);
}

/* ==== events ======================================================================================== */

/* How the flight ended, when it has (OG_SIM_END), but for a failure (OG_FLIGHT_FAILED, set where it
 * happens). */
static og_flight_outcome outcome_of(const og_sim *s)
{
    const og_branch *b = &s->branch[0];
    int i;
    if (b->lifted)
        return b->on_rod ? OG_FLIGHT_ROD_NOT_CLEARED : b->active ? OG_FLIGHT_NOT_LANDED : OG_FLIGHT_FLEW;
    for (i = 0; i < s->model->motor_count; i++)
        if (s->motor_ignited[i])
            return OG_FLIGHT_NO_LIFTOFF;
    return OG_FLIGHT_NO_MOTOR;
}

static void raise(og_sim *s, og_sim_event_type type, int branch, int index, og_sim_event *out, int max, int *n)
{
    og_sim_event e;
    s->internal.inertia_valid = 0; /* an event may change what burns or what is attached */
    s->internal.fsal = 0;          /* nor is the step end's record what it was */
    memset(&e, 0, sizeof e);
    e.type = type;
    e.time = s->time;
    e.branch = branch;
    e.index = index;
    e.altitude = s->branch[branch].pos[2];
    if (s->summary.event_count < OG_MAX_SIM_EVENTS)
        s->summary.events[s->summary.event_count++] = e;
    og_watch_event(s, &e);
    if (out && *n < max)
        out[*n] = e;
    (*n)++;
    if (s->config.listener.event && s->config.listener.event(s->config.listener.user, s, &e))
        s->done = 1;
}

static int branch_of_stage(const og_sim *s, int stage)
{
    int i;
    for (i = 0; i < OG_MAX_STAGES; i++)
        if (s->branch[i].active && stage >= s->branch[i].first_stage && stage <= s->branch[i].last_stage)
            return i;
    return -1;
}

#if OG_WITH_WARNINGS
/* A device opening on the main branch on its way up: the optimum delay is that of the flight without
 * it, as OpenRocket finds it (docs/warnings.md), by flying a copy on which no device opens to its
 * apogee. Host builds only (OG_WITH_WARNINGS): the copy is an og_sim on the stack. */
static void coast_optimum(og_sim *s)
{
    og_sim coast;
    int k;
    if (s->branch[0].descending || s->internal.coasting || !s->branch[0].lifted)
        return;
    coast = *s;
    coast.internal.coasting = 1;
    coast.config.trace = NULL;
    memset(&coast.config.listener, 0, sizeof coast.config.listener);
    for (k = 0; k < s->model->recovery_count; k++)
        coast.deployed[k] = 1;
    while (!coast.done && !coast.branch[0].descending && coast.branch[0].active)
        if (og_sim_step(&coast, NULL, 0) < 0)
            return;
    if (coast.branch[0].descending && coast.internal.last_burnout >= 0)
        s->summary.optimum_delay = (og_real)(coast.summary.apogee_time - coast.internal.last_burnout);
}
#endif

static void deploy(og_sim *s, int r, og_sim_event *out, int max, int *n)
{
    const og_model_recovery *rv = &s->model->recovery[r];
    int bi = branch_of_stage(s, rv->stage);
    og_branch *b;
    if (s->deployed[r] || bi < 0)
        return;
#if OG_WITH_WARNINGS
    if (bi == 0)
        coast_optimum(s);
#endif
    b = &s->branch[bi];
    s->deployed[r] = 1;
    if (b->tumbling) {
        b->tumbling = 0;
        b->drag_area = 0;
    }
    b->drag_area = (og_real)(b->drag_area + rv->drag_area);
    if (!s->config.no_recovery_3dof) {
        /* hanging under the canopy the orientation is no longer followed: nor are the rates */
        b->six_dof = 0;
        b->omega[0] = b->omega[1] = b->omega[2] = 0;
    }
    raise(s, OG_SIM_DEPLOYMENT, bi, r, out, max, n);
}

/* Recovery devices of the stages in branch bi triggered by `event`. */
static void deploy_on(og_sim *s, og_event_kind event, int stage, og_sim_event *out, int max, int *n)
{
    int r;
    for (r = 0; r < s->model->recovery_count; r++) {
        const og_model_recovery *rv = &s->model->recovery[r];
        if (s->deployed[r] || rv->deploy.event != event)
            continue;
        if (stage >= 0 && rv->stage != stage)
            continue;
        if (rv->deploy.delay > 0)
            schedule(s, s->time + rv->deploy.delay, ACT_DEPLOY, r);
        else
            deploy(s, r, out, max, n);
    }
}

static void ignite(og_sim *s, int i, og_sim_event *out, int max, int *n);

/* Motors ignited by `event` of stage `stage` (the stage below them). */
static void ignite_on(og_sim *s, og_event_kind event, int stage, og_sim_event *out, int max, int *n)
{
    int i;
    for (i = 0; i < s->model->motor_count; i++) {
        const og_model_motor *mo = &s->model->motors[i];
        /* a timer counts from the launch, like a launch ignition with its delay */
        int at_launch = event == OG_EVENT_LAUNCH && (mo->ignition == OG_EVENT_LAUNCH || mo->ignition == OG_EVENT_TIMER);
        og_num delay = mo->ignition_delay;
        if (s->motor_ignited[i] || (mo->ignition != event && !at_launch))
            continue;
        if (!at_launch && mo->stage != stage - 1)
            continue;
        if (at_launch)
            delay += s->config.pad_time;
        if (delay > 0)
            schedule(s, s->time + delay, ACT_IGNITE, i);
        else
            ignite(s, i, out, max, n);
    }
}

static void separate(og_sim *s, int stage, og_sim_event *out, int max, int *n);

static void separate_on(og_sim *s, og_event_kind event, int stage, og_sim_event *out, int max, int *n)
{
    const og_model *m = s->model;
    if (stage < 1 || stage >= m->stage_count || m->separation_event[stage] != event)
        return;
    if (m->separation_delay[stage] > 0)
        schedule(s, s->time + m->separation_delay[stage], ACT_SEPARATE, stage);
    else
        separate(s, stage, out, max, n);
}

static void ignite(og_sim *s, int i, og_sim_event *out, int max, int *n)
{
    const og_model_motor *mo = &s->model->motors[i];
    if (s->motor_ignited[i] || branch_of_stage(s, mo->stage) < 0)
        return;
    s->motor_ignited[i] = 1;
    s->motor_ignition_time[i] = s->time;
    raise(s, OG_SIM_IGNITION, branch_of_stage(s, mo->stage), i, out, max, n);
    separate_on(s, OG_EVENT_IGNITION, mo->stage, out, max, n);
    separate_on(s, OG_EVENT_UPPER_IGNITION, mo->stage + 1, out, max, n);
}

static void eject(og_sim *s, int i, og_sim_event *out, int max, int *n)
{
    const og_model_motor *mo = &s->model->motors[i];
    int bi = branch_of_stage(s, mo->stage);
    if (bi < 0)
        return;
    raise(s, OG_SIM_EJECTION, bi, i, out, max, n);
    ignite_on(s, OG_EVENT_EJECTION, mo->stage, out, max, n);
    separate_on(s, OG_EVENT_EJECTION, mo->stage, out, max, n);
    /* after the separation the charge causes: a device of the stage that leaves opens on that stage, as
     * OpenRocket's deployments come 1 ms after their event (docs/acceptance.md) */
    deploy_on(s, OG_EVENT_EJECTION, mo->stage, out, max, n);
}

/* A stack in 3-DOF tumbles, with its own stages' tumbling drag, unless it hangs under a recovery
 * device (a drag area left and not tumbling already). */
static void tumble_unless_hanging(og_sim *s, og_branch *b)
{
    int k;
    if (b->drag_area > 0 && !b->tumbling)
        return;
    b->tumbling = 1;
    for (k = b->first_stage, b->drag_area = 0; k <= b->last_stage; k++)
        b->drag_area = (og_real)(b->drag_area + s->model->tumble_drag_area[k]);
}

static void separate(og_sim *s, int stage, og_sim_event *out, int max, int *n)
{
    og_branch *main = &s->branch[0], *nb = &s->branch[stage];
    int r;
    /* a stage with another still attached below it does not leave; OpenRocket warns then (a stage
     * that has left already is asked again by its cluster's other motors: nothing to say) */
    if (stage >= 1 && stage < s->attached_lowest)
        og_watch_separation_order(s, stage);
    if (stage != s->attached_lowest || stage < 1)
        return;
    *nb = *main;
    nb->first_stage = stage;
    nb->last_stage = main->last_stage;
    nb->six_dof = 0;
    nb->drag_area = 0;
    /* the recovery devices deployed on the stages that leave go with them: the stack hangs under
     * them, and only without one does it tumble */
    for (r = 0; r < s->model->recovery_count; r++)
        if (s->deployed[r] && s->model->recovery[r].stage >= stage) {
            nb->drag_area = (og_real)(nb->drag_area + s->model->recovery[r].drag_area);
            main->drag_area = (og_real)(main->drag_area - s->model->recovery[r].drag_area);
        }
    main->last_stage = stage - 1;
    {
        /* a stack with no mass (a stage of massless parts whose motors have burnt out) is not flown:
         * OpenRocket ends such a branch at once (docs/acceptance.md) */
        int settled = 1;
        if (!(branch_inertia(s, nb, s->time, &settled).m > 0))
            nb->active = 0;
    }
    tumble_unless_hanging(s, nb);
    if (!main->six_dof)
        tumble_unless_hanging(s, main); /* tumbling, or its devices all left with the stage */
    s->attached_lowest = stage - 1;
    raise(s, OG_SIM_SEPARATION, 0, stage, out, max, n);
    raise(s, OG_SIM_TUMBLE, stage, stage, out, max, n);
    for (r = 0; r < s->model->recovery_count; r++) {
        const og_model_recovery *rv = &s->model->recovery[r];
        if (rv->deploy.event == OG_EVENT_SEPARATION && rv->stage == stage && !s->deployed[r])
            deploy(s, r, out, max, n);
        if (rv->deploy.event == OG_EVENT_LOWER_SEPARATION && rv->stage == stage - 1 && !s->deployed[r])
            deploy(s, r, out, max, n);
    }
}


/* ==== init ========================================================================================== */

og_status og_sim_init_stamped(og_sim *s, const og_model *model, const og_launch *launch, const og_sim_config *cfg,
                              og_error *err, const og_abi *abi)
{
    og_branch *b;
    og_num dir, ang;
    og_status st;
    if ((st = og_abi_check(err, abi)) != OG_OK)
        return st; /* first: a caller built otherwise has structs of other sizes (err emptied if not) */
    if (!s || !model || !launch)
        return og_error_set(err, OG_ERR_INVALID, "no sim, model or launch conditions given");
    if ((st = og_launch_validate(launch, err)) != OG_OK)
        return st;
    if (model->stage_count < 1)
        return og_error_set(err, OG_ERR_INVALID, "the model has no stage");
    if (cfg && (cfg->drag_model < OG_DRAG_SPEC || cfg->drag_model > OG_DRAG_OPENROCKET))
        return og_error_set(err, OG_ERR_RANGE, "og_sim_config.drag_model %d is not 0 (spec) or 1 (OpenRocket)",
                            cfg->drag_model);
    memset(s, 0, sizeof *s);
    s->model = model;
    s->launch = launch;
    {
        int p;
        for (p = 0; p < model->aero_parts.fin_count && p < OG_MAX_AERO_FINS; p++)
            s->fin_cant[p] = model->aero_parts.fins[p].cant;
    }
    if (cfg)
        s->config = *cfg;
    if (!s->config.seed)
        s->config.seed = launch->seed ? launch->seed : 1;
    if (!(s->config.max_time > 0))
        s->config.max_time = launch->max_time > 0 ? launch->max_time : (og_real)1200.0;
    if (s->config.max_steps <= 0)
        s->config.max_steps = 200000;
    if (s->config.integrator && (st = s->config.integrator->init(s, err)) != OG_OK)
        return st;
    if (s->config.trace) {
        s->config.trace->count = 0;
        s->config.trace->next = 0;
    }
    og_atmosphere_init(&s->internal.atmosphere, launch);
    og_wind_init(&s->internal.wind, launch, s->config.seed);
    og_rng_seed(&s->internal.noise, s->config.noise_seed ? s->config.noise_seed : s->config.seed ^ 0x5EED5EEDu);
    s->summary.deployment_velocity = (og_real)NAN;
    s->summary.optimum_delay = (og_real)NAN;
    s->summary.rod_velocity = (og_real)NAN;
    s->attached_lowest = model->stage_count - 1;
    s->internal.last_burnout = (og_real)-1;
    og_watch_init(s);

    /* the launch rod: leaning rod_angle from vertical towards rod_direction (clockwise from north), or
     * into the wind, that is towards where it comes from */
    dir = (launch->into_wind ? launch->wind_direction : launch->rod_direction);
    ang = launch->rod_angle;
    s->internal.rod_dir[0] = (og_real)(og_sin(ang) * og_sin(dir));
    s->internal.rod_dir[1] = (og_real)(og_sin(ang) * og_cos(dir));
    s->internal.rod_dir[2] = (og_real)og_cos(ang);
    b = &s->branch[0];
    b->active = 1;
    b->first_stage = 0;
    b->last_stage = model->stage_count - 1;
    b->on_rod = 1; /* a rod of zero length still holds the rocket on the pad until it lifts off */
    b->six_dof = 1;
    {
        /* body x along the rod: the rotation taking (1,0,0) onto rod_dir */
        vec from = v3(1, 0, 0), to = v3(s->internal.rod_dir[0], s->internal.rod_dir[1], s->internal.rod_dir[2]);
        vec axis = vcross(from, to);
        og_num c = vdot(from, to), sn = vlen(axis);
        quat q = qrot(sn > 1e-12 ? vmul(axis, og_atan2(sn, c) / sn) : v3(0, 0, 0));
        b->quat[0] = (og_real)q.w;
        b->quat[1] = (og_real)q.x;
        b->quat[2] = (og_real)q.y;
        b->quat[3] = (og_real)q.z;
    }
    s->dt = launch->time_step;
    s->internal.gravity_surface = og_gravity(launch->latitude, 0);
    air_prepare(s, launch->altitude);
    og_sim_refresh(s);
    return OG_OK;
}

void og_sim_refresh(og_sim *s)
{
    state st;
    deriv d;
    if (!s || !s->branch[0].active)
        return;
    s->internal.k1_valid = 0;
    s->internal.inertia_valid = 0; /* the state or the time may have been changed by hand: no cache holds */
    s->internal.wind.last_valid = 0;
    st = load_state(&s->branch[0]);
    air_prepare(s, st.p.z + s->launch->altitude); /* the air about the new altitude */
    evaluate(s, 0, s->time, &st, &d, &s->data, 1);
    s->data.time = s->time;
}

/* ==== stepping ====================================================================================== */

static og_num next_scheduled(const og_sim *s)
{
    og_num t = OG_NUM_HUGE;
    int i;
    for (i = 0; i < s->internal.pending_count; i++)
        if (s->internal.pending[i].time < t)
            t = s->internal.pending[i].time;
    for (i = 0; i < s->model->motor_count; i++) {
        const og_motor *mo = s->model->motors[i].motor;
        if (s->motor_ignited[i] && !s->motor_burnt[i]) {
            og_num tb = s->motor_ignition_time[i] + mo->time[mo->point_count - 1];
            if (tb < t)
                t = tb;
        }
#if OG_WITH_OPENROCKET_DRAG
        /* OpenRocket 24 steps onto each point of an ignited motor's thrust curve: it queues an event at
         * each, at the curve's own time (not after the ignition: a later motor's past points do
         * nothing); on a leaning rod the step that lifts off decides how long the whole acceleration
         * pushes the rocket off the rod's line */
        if (s->motor_ignited[i] && s->config.drag_model == OG_DRAG_OPENROCKET) {
            int k = 0;
            while (k < mo->point_count && mo->time[k] <= s->time + 1e-6)
                k++;
            if (k < mo->point_count && mo->time[k] < t)
                t = mo->time[k];
        }
#endif
    }
    return t;
}

/* The user's time step, at least MIN_USER_STEP: OpenRocket flies a shorter one at 1 ms (its
 * MIN_TIME_STEP), and a design saved with 1e-5 s would otherwise spend the step limit (200,000) in its
 * first second. */
#define MIN_USER_STEP 0.001

/* How many of the branches a step looks at: a separated stack flies as the branch of its lowest stage
 * (separate), so every active branch is below the model's stage count. */
#if OG_WITH_FAST_STEPS
#define STEP_BRANCHES(s) ((s)->model->stage_count)
#else
#define STEP_BRANCHES(s) OG_MAX_STAGES
#endif

/* The step of docs/figures.md, section 4.2.4. */
static og_num choose_step(og_sim *s, const state *st, const deriv *d)
{
    og_num user = s->launch->time_step > MIN_USER_STEP ? (og_num)s->launch->time_step : MIN_USER_STEP, dt = user;
    const og_branch *b = &s->branch[0];
    if (s->config.fixed_step)
        return user;
    if (b->six_dof && !b->on_rod) {
        og_num lat = og_sqrt(st->w.y * st->w.y + st->w.z * st->w.z);
        og_num roll = og_fabs(st->w.x), lat_acc = og_sqrt(d->dw.y * d->dw.y + d->dw.z * d->dw.z), roll_acc = og_fabs(d->dw.x);
        if (lat > 1e-9 && s->launch->max_angle_step / lat < dt)
            dt = s->launch->max_angle_step / lat;
        if (roll > 1e-9 && 2.0 * 28.32 * DEG / roll < dt)
            dt = 2.0 * 28.32 * DEG / roll;
        /* the rates may change by at most 2 deg/s (roll) and 4 deg/s (pitch, yaw) in one step */
        if (roll_acc > 1e-9 && 2.0 * DEG / roll_acc < dt)
            dt = 2.0 * DEG / roll_acc;
        if (lat_acc > 1e-9 && 4.0 * DEG / lat_acc < dt)
            dt = 4.0 * DEG / lat_acc;
    }
    /* under a parachute or tumbling (3 DOF) nothing turns: five user steps at a time, but never
     * longer than the time drag takes to relax the airspeed (1 / stiffness), for RK4 to stay accurate
     * and stable on that stiff decay; the same for every separated stage flying alongside */
    if (!b->six_dof)
        dt = 5.0 * user;
    {
        int k;
        for (k = 0; k < STEP_BRANCHES(s); k++) {
            const og_branch *bk = &s->branch[k];
            if (bk->active && !bk->six_dof && bk->stiffness > 0 && 1.0 / bk->stiffness < dt)
                dt = 1.0 / bk->stiffness;
        }
    }
    if (b->on_rod && dt > user / 5.0)
        dt = user / 5.0;
    if (dt > 1.5 * s->dt && s->summary.steps > 0)
        dt = 1.5 * s->dt;
    if (dt < user / 10.0)
        dt = user / 10.0;
#if OG_WITH_OPENROCKET_DRAG
    /* OpenRocket 24 moves at most a tenth of the rod in a step while on it, down to a twentieth of the
     * user's step (its floor) */
    if (b->on_rod && s->config.drag_model == OG_DRAG_OPENROCKET && s->launch->rod_length < dt * 10.0 * vlen(st->v)) {
        dt = s->launch->rod_length / (10.0 * vlen(st->v));
        if (dt < user / 20.0)
            dt = user / 20.0;
    }
#endif
    if (s->config.max_step > 0 && dt > s->config.max_step)
        dt = s->config.max_step;
    /* beyond the figures, and above their floor: no step longer than 2 / omega_n of the pitch
     * oscillation nor 2 / lambda of the roll damping or of the pitch and yaw damping, inside RK4's
     * stability limit (2.8). Without them a light upper stage flown with OpenRocket's 0.2 s steps
     * (or24-two-stage) oscillates, or spins, itself to pieces, and a rocket of very little inertia
     * tumbling (an unstable design whose only mass is its motor) has its pitch rate explode in one
     * step. */
    if (b->six_dof && !b->on_rod) {
        if (s->internal.pitch_omega2 > 0 && 2.0 / og_sqrt(s->internal.pitch_omega2) < dt)
            dt = 2.0 / og_sqrt(s->internal.pitch_omega2);
        if (s->internal.roll_lambda > 0 && 2.0 / s->internal.roll_lambda < dt)
            dt = 2.0 / s->internal.roll_lambda;
        if (s->internal.pitch_lambda > 0 && 2.0 / s->internal.pitch_lambda < dt)
            dt = 2.0 / s->internal.pitch_lambda;
    }
    return dt;
}

static state advance(const state *s0, const deriv *k, og_num h)
{
    state r;
    r.p = vadd(s0->p, vmul(k->v, h));
    r.v = vadd(s0->v, vmul(k->a, h));
    r.w = vadd(s0->w, vmul(k->dw, h));
    /* not turning (3 DOF: under a parachute, tumbling): the orientation as it is */
    r.q = k->w.x == 0 && k->w.y == 0 && k->w.z == 0 ? s0->q : qnorm(qmul(s0->q, qrot(vmul(k->w, h))));
    return r;
}

/* One RK4 step of branch bi over dt (eqs. 4.20-4.24). */
static state rk4(og_sim *s, int bi, og_num t, const state *s0, const deriv *k1, og_num dt)
{
    deriv k2, k3, k4;
    state y, out;
#if OG_WITH_FAST_STEPS
    if (!s->branch[bi].six_dof && s0->w.x == 0 && s0->w.y == 0 && s0->w.z == 0) {
        /* 3 DOF, not turning: the rates and the orientation stay as they are (advance's and the
         * weighted sum's arithmetic on them adds zeros), only the position and velocity move */
        y = *s0;
        y.p = vadd(s0->p, vmul(k1->v, dt / 2));
        y.v = vadd(s0->v, vmul(k1->a, dt / 2));
        evaluate(s, bi, t + dt / 2, &y, &k2, NULL, 0);
        y.p = vadd(s0->p, vmul(k2.v, dt / 2));
        y.v = vadd(s0->v, vmul(k2.a, dt / 2));
        evaluate(s, bi, t + dt / 2, &y, &k3, NULL, 0);
        y.p = vadd(s0->p, vmul(k3.v, dt));
        y.v = vadd(s0->v, vmul(k3.a, dt));
        evaluate(s, bi, t + dt, &y, &k4, NULL, 0);
        out = *s0;
        out.p = vadd(s0->p, vmul(vadd(vadd(k1->v, vmul(vadd(k2.v, k3.v), 2.0)), k4.v), dt / 6));
        out.v = vadd(s0->v, vmul(vadd(vadd(k1->a, vmul(vadd(k2.a, k3.a), 2.0)), k4.a), dt / 6));
        return out;
    }
#endif
    y = advance(s0, k1, dt / 2);
    evaluate(s, bi, t + dt / 2, &y, &k2, NULL, 0);
    y = advance(s0, &k2, dt / 2);
    evaluate(s, bi, t + dt / 2, &y, &k3, NULL, 0);
    y = advance(s0, &k3, dt);
    evaluate(s, bi, t + dt, &y, &k4, NULL, 0);
    out.p = vadd(s0->p, vmul(vadd(vadd(k1->v, vmul(vadd(k2.v, k3.v), 2.0)), k4.v), dt / 6));
    out.v = vadd(s0->v, vmul(vadd(vadd(k1->a, vmul(vadd(k2.a, k3.a), 2.0)), k4.a), dt / 6));
    out.w = vadd(s0->w, vmul(vadd(vadd(k1->dw, vmul(vadd(k2.dw, k3.dw), 2.0)), k4.dw), dt / 6));
    /* eq. 4.24: the orientation turned by the weighted angular velocity, then normalised */
    {
        vec turn = vmul(vadd(vadd(k1->w, vmul(vadd(k2.w, k3.w), 2.0)), k4.w), dt / 6);
        out.q = turn.x == 0 && turn.y == 0 && turn.z == 0 ? s0->q : qnorm(qmul(s0->q, qrot(turn)));
    }
    return out;
}

/* A state the flight can go on from: finite, and small enough that its squares (speeds, distances)
 * are finite too. 1e30 is far beyond any flight; a state past it has blown up (a degenerate design,
 * such as a nose cone of 1e-300 m, can push a rocket there in one step) and would put infinities in
 * the summary. */
static int sane(og_num v)
{
    return og_fabs(v) < OG_NUM_HUGE; /* false for NaN */
}

static int finite_state(const state *st)
{
    return sane(st->p.x) && sane(st->p.y) && sane(st->p.z) && sane(st->v.x) && sane(st->v.y) && sane(st->v.z) &&
           sane(st->w.x) && sane(st->w.y) && sane(st->w.z) && isfinite(st->q.w) && isfinite(st->q.x) &&
           isfinite(st->q.y) && isfinite(st->q.z);
}

/* The figures of a step that go into the summary, finite in og_real (a float overflows long before a
 * og_num does). */
static int finite_data(const og_flight_data *d)
{
    return isfinite(d->altitude) && isfinite(d->total_velocity) && isfinite(d->total_acceleration) &&
           isfinite(d->mach) && isfinite(d->east) && isfinite(d->north) && isfinite(d->mass);
}

static void record(og_sim *s)
{
    og_trace *tr = s->config.trace;
    if (!tr || !tr->samples || tr->count >= tr->capacity)
        return;
    if (tr->interval > 0 && s->time + (og_real)1e-9 < tr->next)
        return;
    tr->samples[tr->count++] = s->data;
    if (tr->interval > 0)
        tr->next = (og_real)(tr->next + tr->interval);
}

/* ---- the phases of a step ---- */

/* Phase 0, before the first step: the launch, what it ignites, deploys and separates, and the
 * record of the state on the pad. */
static void launch_events(og_sim *s, og_sim_event *out, int max, int *n)
{
    state st0;
    deriv k1;
    int k;
    raise(s, OG_SIM_LAUNCH, 0, -1, out, max, n);
    ignite_on(s, OG_EVENT_LAUNCH, 0, out, max, n);
    deploy_on(s, OG_EVENT_LAUNCH, -1, out, max, n);
    deploy_on(s, OG_EVENT_TIMER, -1, out, max, n); /* a timer counts from the launch */
    for (k = s->model->stage_count - 1; k >= 1; k--) /* from the lowest stage up */
        separate_on(s, OG_EVENT_LAUNCH, k, out, max, n);
    st0 = load_state(&s->branch[0]);
    evaluate(s, 0, s->time, &st0, &k1, &s->data, 1);
    s->data.time = s->time;
    record(s);
}

/* Phase 1, the step's length: the main branch's k1 (the last record's when nothing changed since),
 * choose_step, then no step past the next scheduled action or burnout, nor past the end. */
static og_num begin_step(og_sim *s, deriv *k1)
{
    og_num t = s->time, dt, tnext;
    state st0 = load_state(&s->branch[0]);
    og_num h = st0.p.z + s->launch->altitude;
    const og_air_local *air = &s->internal.air;
    if (!(og_fabs(h - air->altitude) <= AIR_REUSE && h >= air->lo && h <= air->hi))
        air_prepare(s, h);
    if (s->internal.k1_valid && s->summary.steps > 0)
        load_deriv(s, k1);
    else
        evaluate(s, 0, t, &st0, k1, NULL, 1);
    s->internal.k1_valid = 0;
    /* another integrator chooses its own step within the bounds below (og_sim_step) */
    dt = s->config.integrator ? OG_NUM_HUGE : choose_step(s, &st0, k1);
    tnext = next_scheduled(s);
#if OG_WITH_OPENROCKET_DRAG
    /* OpenRocket 24 steps onto the next event when its step would end less than a twentieth of the
     * user's step from it, before or after */
    if (s->config.drag_model == OG_DRAG_OPENROCKET && og_fabs(tnext - t - dt) < s->launch->time_step / 20.0)
        dt = tnext - t;
#endif
    if (tnext > t + 1e-9 && tnext < t + dt)
        dt = tnext - t;
    if (s->step_until > t + 1e-9 && s->step_until < t + dt)
        dt = s->step_until - t;
    if (t + dt > s->config.max_time)
        dt = s->config.max_time - t;
    if (dt < 1e-6)
        dt = 1e-6;
    return dt;
}

/* Lift-off is 2 cm above the pad, as OpenRocket detects it: a thrust curve that starts with a spike
 * above the weight and dips below it again leaves the rocket on the pad (fly_branch puts it back
 * there) until the thrust rises for good. */
#define LIFTOFF_RISE 0.02

/* Phase 2a: leaving the launch guide (liftoff, rod cleared), or lifting off without one. */
static void guide_events(og_sim *s, int bi, const state *s1, og_sim_event *out, int max, int *n)
{
    og_branch *b = &s->branch[bi];
    if (b->on_rod) {
        vec rod = v3(s->internal.rod_dir[0], s->internal.rod_dir[1], s->internal.rod_dir[2]);
        if (s1->p.z > LIFTOFF_RISE && !b->lifted) {
            b->lifted = 1;
            raise(s, OG_SIM_LIFTOFF, bi, -1, out, max, n);
        }
        if (vdot(s1->p, rod) - s->guide_start >= s->launch->rod_length) {
            b->on_rod = 0;
            s->summary.rod_velocity = (og_real)vlen(s1->v);
            raise(s, OG_SIM_ROD_CLEARED, bi, -1, out, max, n);
        }
    } else if (bi == 0 && !b->lifted && s1->p.z > LIFTOFF_RISE) {
        b->lifted = 1;
        raise(s, OG_SIM_LIFTOFF, bi, -1, out, max, n);
    }
}

/* Phase 2b: the main flight's apogee, by the parabola through the last two velocities; what deploys
 * at apogee. *s1 is the branch's state again afterwards (a deployment changes it). */
static void apogee_event(og_sim *s, og_num t, og_num dt, const state *s0, state *s1, og_sim_event *out, int max,
                         int *n)
{
    og_branch *b = &s->branch[0];
    og_num f = s0->v.z / (s0->v.z - s1->v.z);
    og_num t_ap = t + f * dt;
    /* with the velocity linear over the step, the height gained to the crossing is v0 f dt / 2 */
    og_num z_ap = s0->p.z + 0.5 * s0->v.z * f * dt;
    if (s->config.integrator) {
        /* the step ends at the crossing, found on the dense output */
        t_ap = t + dt;
        z_ap = s1->p.z;
    }
    if (z_ap < s1->p.z)
        z_ap = s1->p.z;
    b->descending = 1;
    s->summary.apogee = (og_real)(z_ap > s->internal.max_altitude_seen ? z_ap
                                                                                : s->internal.max_altitude_seen);
    s->summary.apogee_time = (og_real)t_ap;
    store_state(b, s1);
    /* unless a device opened before the apogee, whose coast flight gave it (og_watch_deploying) */
    if (s->internal.last_burnout >= 0 && s->summary.optimum_delay != s->summary.optimum_delay)
        s->summary.optimum_delay = (og_real)(t_ap - s->internal.last_burnout);
    /* the event at the apogee's own time (the summary's time to apogee); what it deploys at the
     * step's end, whose state the branch holds */
    s->time = (og_real)t_ap;
    raise(s, OG_SIM_APOGEE, 0, -1, out, max, n);
    s->time = (og_real)(t + dt);
    deploy_on(s, OG_EVENT_APOGEE, -1, out, max, n);
    *s1 = load_state(b);
}

/* Phase 2c: recovery deploying at an altitude on the way down. */
static void altitude_deployments(og_sim *s, int bi, og_num t, og_num dt, const state *s0, const state *s1,
                                 og_sim_event *out, int max, int *n)
{
    const og_model *m = s->model;
    og_branch *b = &s->branch[bi];
    int r;
    for (r = 0; r < m->recovery_count; r++) {
        const og_model_recovery *rv = &m->recovery[r];
        if (s->deployed[r] || rv->deploy.event != OG_EVENT_ALTITUDE || branch_of_stage(s, rv->stage) != bi)
            continue;
        if (s1->p.z <= rv->deploy.altitude && s0->p.z > rv->deploy.altitude) {
            store_state(b, s1);
            if (rv->deploy.delay > 0)
                schedule(s, t + dt + rv->deploy.delay, ACT_DEPLOY, r);
            else {
                s->time = (og_real)(t + dt);
                deploy(s, r, out, max, n);
            }
        }
    }
}

/* Phase 2d: the ground hit, the state taken back to the moment of contact, linearly; the branch
 * stops flying. */
static void ground_hit(og_sim *s, int bi, og_num t, og_num dt, const state *s0, state *s1, og_sim_event *out,
                       int max, int *n)
{
    og_branch *b = &s->branch[bi];
    og_num f = s0->p.z / (s0->p.z - s1->p.z);
    og_num th = t + f * dt;
    vec vh = vadd(s0->v, vmul(vsub(s1->v, s0->v), f));
    s1->p = vadd(s0->p, vmul(vsub(s1->p, s0->p), f));
    s1->v = vh;
    b->active = 0;
    store_state(b, s1);
    if (bi == 0) {
        /* the speed through the air at impact, as OpenRocket 0.9.7 reports it (under a parachute,
         * drifting with the wind, that is the descent rate), and over the ground, as OpenRocket 24
         * does */
        og_real we = 0, wn = 0;
        og_wind_at(&s->internal.wind, (og_real)th, 0, &we, &wn);
        s->summary.ground_hit_velocity = (og_real)vlen(vsub(vh, v3(we, wn, 0)));
        s->summary.ground_hit_speed = (og_real)vlen(vh);
        s->summary.flight_time = (og_real)th;
        s->summary.landing_east = (og_real)s1->p.x;
        s->summary.landing_north = (og_real)s1->p.y;
    }
    s->time = (og_real)th;
    raise(s, OG_SIM_GROUND_HIT, bi, -1, out, max, n);
    s->time = (og_real)t;
}

/* Phase 2: one branch over the step (k1 given for the main branch, NULL for the others) and the
 * events of its flight. OG_ERR_STATE when its state stops being finite. */
static og_status fly_branch(og_sim *s, int bi, og_num t, og_num dt, const deriv *k1, og_sim_event *out, int max,
                            int *n)
{
    og_branch *b = &s->branch[bi];
    state s0 = load_state(b), s1;
    deriv kb;
    if (s->config.integrator) {
        s1 = s->config.integrator->end(s, bi); /* flown already, by its advance (og_sim_step) */
    } else {
        if (k1)
            kb = *k1;
        else
            evaluate(s, bi, t, &s0, &kb, NULL, 0);
        s1 = rk4(s, bi, t, &s0, &kb, dt);
    }
    if (!finite_state(&s1)) {
        s->status = OG_ERR_STATE;
        s->done = 1;
        s->summary.outcome = OG_FLIGHT_FAILED;
        raise(s, OG_SIM_END, bi, -1, out, max, n);
        return OG_ERR_STATE;
    }
    if (!b->lifted && s1.p.z < 0.0) {
        s1.p = v3(0, 0, 0);
        s1.v = s1.p;
    }
    guide_events(s, bi, &s1, out, max, n);
    if (bi == 0 && b->lifted && !b->descending && s1.v.z <= 0.0 && s0.v.z > 0.0)
        apogee_event(s, t, dt, &s0, &s1, out, max, n);
    if (bi == 0 && s1.p.z > s->internal.max_altitude_seen)
        s->internal.max_altitude_seen = (og_real)s1.p.z;
    if (b->descending || (bi > 0 && s1.v.z < 0))
        altitude_deployments(s, bi, t, dt, &s0, &s1, out, max, n);
    if (b->lifted && s1.p.z <= 0.0 && s1.v.z < 0.0)
        ground_hit(s, bi, t, dt, &s0, &s1, out, max, n);
    else
        store_state(b, &s1);
    return OG_OK;
}

/* Phase 3: motors burning out (and what their burnout starts), then the scheduled actions now due. */
static void timed_events(og_sim *s, og_sim_event *out, int max, int *n)
{
    const og_model *m = s->model;
    struct og_sim_internal *c = &s->internal;
    int i;
    for (i = 0; i < m->motor_count; i++) {
        const og_motor *mo = m->motors[i].motor;
        if (s->motor_ignited[i] && !s->motor_burnt[i] &&
            s->time >= s->motor_ignition_time[i] + mo->time[mo->point_count - 1] - 1e-9) {
            int stage = m->motors[i].stage;
            s->motor_burnt[i] = 1;
            raise(s, OG_SIM_BURNOUT, branch_of_stage(s, stage) < 0 ? 0 : branch_of_stage(s, stage), i, out, max, n);
#if OG_WITH_OPENROCKET_DRAG
            /* OpenRocket 24 ends a flight in which a motor burns out before lift-off (NO_LIFTOFF): a
             * booster too heavy to rise never starts the stage above it */
            if (s->config.drag_model == OG_DRAG_OPENROCKET && !s->branch[0].lifted) {
                s->done = 1;
                return;
            }
#endif
            if (stage == 0)
                c->last_burnout = s->time;
            if (m->motors[i].ejection_delay >= 0)
                schedule(s, s->time + m->motors[i].ejection_delay, ACT_EJECT, i);
            ignite_on(s, OG_EVENT_BURNOUT, stage, out, max, n);
            separate_on(s, OG_EVENT_BURNOUT, stage, out, max, n);
        }
    }
    for (i = 0; i < c->pending_count;) {
        struct og_sim_pending p = c->pending[i];
        if (p.time > s->time + 1e-9) {
            i++;
            continue;
        }
        c->pending[i] = c->pending[--c->pending_count];
        switch (p.action) {
        case ACT_IGNITE: ignite(s, p.index, out, max, n); break;
        case ACT_EJECT: eject(s, p.index, out, max, n); break;
        case ACT_SEPARATE: separate(s, p.index, out, max, n); break;
        case ACT_DEPLOY: deploy(s, p.index, out, max, n); break;
        default: break;
        }
    }
}

/* Phase 4: the record of the main branch's new state (its derivative kept as the next step's k1),
 * the summary's maxima, the trace. OG_ERR_STATE when the record is not finite. */
static og_status record_step(og_sim *s, og_num dt, og_sim_event *out, int max, int *n)
{
    state sn = load_state(&s->branch[0]);
    deriv kn;
    if (s->internal.fsal) {
        /* the integrator's last stage was this very state, its record taken then (sim-adaptive.c) */
        load_deriv(s, &kn);
        s->internal.fsal = 0;
    } else {
        evaluate(s, 0, s->time, &sn, &kn, &s->data, 1);
    }
    s->data.time = s->time;
    s->data.time_step = (og_real)dt;
    if (!finite_data(&s->data)) {
        s->status = OG_ERR_STATE;
        s->done = 1;
        s->summary.outcome = OG_FLIGHT_FAILED;
        raise(s, OG_SIM_END, 0, -1, out, max, n);
        return OG_ERR_STATE;
    }
    /* nothing changes the state before the next step starts (but a listener might): its k1 */
    store_deriv(s, &kn);
    s->internal.k1_valid = 1;
    og_watch_step(s, dt);
    if (s->data.total_velocity > s->summary.max_velocity)
        s->summary.max_velocity = s->data.total_velocity;
    /* OpenRocket's maximum is that of the free flight: the opening shock of a deployment is not in it;
     * it counts from the first motion (before the 2 cm of lift-off) */
    if (s->data.total_acceleration > s->summary.max_acceleration && s->data.total_velocity > 0 &&
        s->branch[0].six_dof)
        s->summary.max_acceleration = s->data.total_acceleration;
    if (s->data.mach > s->summary.max_mach)
        s->summary.max_mach = s->data.mach;
    record(s);
    return OG_OK;
}

/* Phase 5: the end of the flight (every branch down, the time or step limit, a stop, or on the pad
 * with nothing left to happen), and its event. */
static void end_check(og_sim *s, og_sim_event *out, int max, int *n)
{
    const og_model *m = s->model;
    int any = 0, bi, i;
    /* still on the pad with nothing burning and nothing to come: nothing will ever happen */
    if (!s->branch[0].lifted && !s->internal.pending_count) {
        int burning = 0;
        for (i = 0; i < m->motor_count; i++)
            burning |= s->motor_ignited[i] && !s->motor_burnt[i];
        if (!burning)
            s->done = 1;
    }
    for (bi = 0; bi < STEP_BRANCHES(s); bi++)
        any |= s->branch[bi].active;
    if (!any || s->time >= s->config.max_time - 1e-9 || s->summary.steps >= s->config.max_steps ||
        s->done) {
        if (s->branch[0].active && !s->done && s->summary.flight_time == 0)
            s->summary.flight_time = s->time;
        s->done = 1;
        s->summary.outcome = outcome_of(s);
        raise(s, OG_SIM_END, 0, -1, out, max, n);
    }
}

#if OG_WITH_DENSE_PEAK
/* The main branch's speed at th in [0, 1] of an RK4 step, squared, on the cubic Hermite through the
 * velocities v0, v1 and accelerations a0, a1 of its ends. */
static og_num hermite_speed2(vec v0, vec a0, vec v1, vec a1, og_num h, og_num th)
{
    og_num t2 = th * th, t3 = t2 * th;
    og_num h00 = 2 * t3 - 3 * t2 + 1, h10 = (t3 - 2 * t2 + th) * h, h01 = -2 * t3 + 3 * t2, h11 = (t3 - t2) * h;
    vec v = vadd(vadd(vmul(v0, h00), vmul(a0, h10)), vadd(vmul(v1, h01), vmul(a1, h11)));
    return vdot(v, v);
}

/* The maximum velocity between the ends of an RK4 step with no event in it, where the speed rises at
 * its start and falls at its end: a golden section on the cubic (to 1e-6 of the step). The state,
 * the record and the step stay as they are. */
static void dense_peak(og_sim *s, vec v0, vec a0, og_num h)
{
    const og_num g = 0.6180339887498949;
    state sn = load_state(&s->branch[0]);
    deriv kn;
    og_num a = 0, b = 1, x1, x2, f1, f2, best;
    int i;
    load_deriv(s, &kn);
    if (!(vdot(v0, a0) > 0 && vdot(sn.v, kn.a) < 0))
        return;
    x1 = b - g * (b - a);
    x2 = a + g * (b - a);
    f1 = hermite_speed2(v0, a0, sn.v, kn.a, h, x1);
    f2 = hermite_speed2(v0, a0, sn.v, kn.a, h, x2);
    for (i = 0; i < 30; i++) {
        if (f1 > f2) {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - g * (b - a);
            f1 = hermite_speed2(v0, a0, sn.v, kn.a, h, x1);
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + g * (b - a);
            f2 = hermite_speed2(v0, a0, sn.v, kn.a, h, x2);
        }
    }
    best = og_sqrt(f1 > f2 ? f1 : f2);
    if (best > s->summary.max_velocity)
        s->summary.max_velocity = (og_real)best;
}
#endif

int og_sim_step(og_sim *s, og_sim_event *out, int max)
{
    int n = 0, bi;
    og_num t, dt;
    deriv k1;
#if OG_WITH_DENSE_PEAK
    vec v0;
#endif

    if (!s || s->done)
        return 0;
    t = s->time;
    if (s->summary.steps == 0)
        launch_events(s, out, max, &n);
    dt = begin_step(s, &k1);
#if OG_WITH_DENSE_PEAK
    v0 = load_state(&s->branch[0]).v;
#endif
    if (s->config.integrator) {
        /* an error-controlled integrator: every branch's end state, over a step it may shorten; the
         * events of fly_branch are then at the step's end (sim-adaptive.c) */
        dt = s->config.integrator->advance(s, &k1, t, dt);
        s->time = (og_real)(t + dt);
    }
    /* every active branch over the same step */
    for (bi = 0; bi < STEP_BRANCHES(s); bi++)
        if (s->branch[bi].active && fly_branch(s, bi, t, dt, bi == 0 ? &k1 : NULL, out, max, &n) != OG_OK)
            return OG_ERR_STATE;
    s->time = (og_real)(t + dt);
    s->dt = (og_real)dt;
    s->summary.steps++;
    timed_events(s, out, max, &n);
    if (s->branch[0].active && record_step(s, dt, out, max, &n) != OG_OK)
        return OG_ERR_STATE;
#if OG_WITH_DENSE_PEAK
    if (!s->config.integrator && n == 0 && s->branch[0].active && s->branch[0].lifted && !s->branch[0].on_rod)
        dense_peak(s, v0, k1.a, dt);
#endif
    /* a rocket flying backwards under thrust, off the rod: say so once (the flight goes on) */
    if (!s->internal.unstable && s->branch[0].active && s->branch[0].six_dof && !s->branch[0].on_rod &&
        s->data.thrust > 0 && s->data.aoa > (og_real)(OG_PI / 2)) {
        s->internal.unstable = 1;
        raise(s, OG_SIM_UNSTABLE, 0, -1, out, max, &n);
    }
#if OG_WITH_OPENROCKET_DRAG
    /* OpenRocket 24 ends the flight (TUMBLE_UNDER_THRUST) once the rocket, off the guide and under no
     * recovery device, turns past its fins' stall (17.5 deg) with its CG behind its CP while a motor
     * still pushes (docs/acceptance.md) */
    if (s->config.drag_model == OG_DRAG_OPENROCKET && s->branch[0].active && s->branch[0].six_dof &&
        !s->branch[0].on_rod && s->data.aoa > (og_real)(17.5 * OG_PI / 180) && s->data.cg > s->data.cp) {
        if (s->data.thrust > (og_real)0.01)
            s->done = 1;
        else { /* with no motor pushing it tumbles on, in 3 DOF with its tumbling drag, as a spent stage */
            s->branch[0].six_dof = 0;
            tumble_unless_hanging(s, &s->branch[0]);
            raise(s, OG_SIM_TUMBLE, 0, 0, out, max, &n);
        }
    }
#endif
    if (s->config.listener.step) {
        /* k1 stays valid: a listener changes the state only through the actions (or by hand followed
         * by og_sim_refresh), and each of them drops it */
        if (s->config.listener.step(s->config.listener.user, s))
            s->done = 1;
    }
    end_check(s, out, max, &n);
    return n;
}

og_status og_sim_run(og_sim *s)
{
    if (!s)
        return OG_ERR_INVALID;
    while (!s->done) {
        int r = og_sim_step(s, NULL, 0);
        if (r < 0)
            return (og_status)r;
    }
    return s->status;
}

/* ==== actions ======================================================================================= */

og_status og_sim_deploy(og_sim *s, int r)
{
    int n = 0;
    if (!s || r < 0 || r >= s->model->recovery_count)
        return OG_ERR_RANGE;
    if (s->deployed[r] || branch_of_stage(s, s->model->recovery[r].stage) < 0)
        return OG_ERR_STATE; /* deployed already, or its stage no longer flies */
    s->internal.k1_valid = 0;
    deploy(s, r, NULL, 0, &n);
    return OG_OK;
}

og_status og_sim_ignite(og_sim *s, int i)
{
    int n = 0;
    if (!s || i < 0 || i >= s->model->motor_count)
        return OG_ERR_RANGE;
    if (s->motor_ignited[i])
        return OG_ERR_STATE;
    s->internal.k1_valid = 0;
    ignite(s, i, NULL, 0, &n);
    return OG_OK;
}

static og_status act_at(og_sim *s, int action, int index, og_real time)
{
    if (s->internal.pending_count >= OG_MAX_PENDING)
        return OG_ERR_FULL;
    s->internal.k1_valid = 0;
    schedule(s, time, action, index);
    return OG_OK;
}

og_status og_sim_deploy_at(og_sim *s, int r, og_real time)
{
    if (!s || r < 0 || r >= s->model->recovery_count)
        return OG_ERR_RANGE;
    if (time <= s->time + 1e-9)
        return og_sim_deploy(s, r);
    if (s->deployed[r] || branch_of_stage(s, s->model->recovery[r].stage) < 0)
        return OG_ERR_STATE;
    return act_at(s, ACT_DEPLOY, r, time);
}

og_status og_sim_ignite_at(og_sim *s, int i, og_real time)
{
    if (!s || i < 0 || i >= s->model->motor_count)
        return OG_ERR_RANGE;
    if (time <= s->time + 1e-9)
        return og_sim_ignite(s, i);
    if (s->motor_ignited[i])
        return OG_ERR_STATE;
    return act_at(s, ACT_IGNITE, i, time);
}

void og_sim_stop(og_sim *s)
{
    if (s)
        s->done = 1;
}

og_status og_sim_set_cant(og_sim *s, uint16_t component, og_real cant)
{
    const og_model *m;
    int p, found = 0;
    if (!s || !(og_fabs(cant) <= 15.0 * DEG + 1e-9))
        return OG_ERR_RANGE;
    m = s->model;
    /* the parts are kept once, for every stack of stages: so is the flight's cant of each */
    for (p = 0; p < m->aero_parts.fin_count; p++)
        if (m->aero_parts.fins[p].component == component && m->aero_parts.fins[p].type == OG_AERO_PART_FINS) {
            s->fin_cant[p] = cant;
            found = 1;
        }
    if (found)
        s->internal.k1_valid = 0;
    return found ? OG_OK : OG_ERR_NOT_FOUND;
}

void og_sim_sensors(og_sim *s, og_sensors *o)
{
    const og_branch *b = &s->branch[0];
    og_air air;
    og_atmosphere_at(&s->internal.atmosphere, (og_real)(b->pos[2] + s->launch->altitude), &air);
    o->time = s->time;
    o->pressure = (og_real)(air.pressure + s->config.pressure_noise * og_rng_gaussian(&s->internal.noise));
    o->temperature = air.temperature;
    o->accel[0] = (og_real)(s->internal.specific_force[0] + s->config.accel_noise * og_rng_gaussian(&s->internal.noise));
    o->accel[1] = (og_real)(s->internal.specific_force[1] + s->config.accel_noise * og_rng_gaussian(&s->internal.noise));
    o->accel[2] = (og_real)(s->internal.specific_force[2] + s->config.accel_noise * og_rng_gaussian(&s->internal.noise));
    o->gyro[0] = (og_real)(b->omega[0] + s->config.gyro_noise * og_rng_gaussian(&s->internal.noise));
    o->gyro[1] = (og_real)(b->omega[1] + s->config.gyro_noise * og_rng_gaussian(&s->internal.noise));
    o->gyro[2] = (og_real)(b->omega[2] + s->config.gyro_noise * og_rng_gaussian(&s->internal.noise));
}

/* ==== what the error-controlled integrators borrow (sim-priv.h) ===================================== */

void og_sim_priv_evaluate(og_sim *s, int bi, og_num t, const state *st, deriv *d, og_flight_data *data)
{
    evaluate(s, bi, t, st, d, data, 0);
}

state og_sim_priv_advance(const state *s0, const deriv *k, og_num h)
{
    return advance(s0, k, h);
}

state og_sim_priv_load(const og_branch *b)
{
    return load_state(b);
}
