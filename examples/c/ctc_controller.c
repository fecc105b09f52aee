/* ctc_controller.c -- a 1 kHz computed-torque controller for the slopesim arm
 * parked on a 10 deg slope, written against the public C API (slopesim.h).
 *
 * WHAT IT DOES
 *   The paper's computed-torque law (Sec. 2.6, eq. 6),
 *
 *       tau = D(q) (qdd_d + Kd (qd_d - qd) + Kp (q_d - q)) + h(q, qd) + G(q; g^S),
 *
 *   run the way a digital controller runs it: every 1 ms cycle it samples the
 *   joint state, evaluates eq. 6 once and holds that torque until the next
 *   cycle (zero-order hold).  The "plant" is the same rigid-body model with
 *   the E20 parameters, parked on a 10 deg nose-up slope and integrated by
 *   classical fixed-step RK4 over each 1 ms step.  The reference is the
 *   paper's minimum-jerk sweep (20, -80, 60) -> (45, -35, -10) deg in
 *   T = 5 s, Kp = 400 I, Kd = 40 I.
 *
 *   Two controllers with different internal gravity models drive the same plant:
 *     flat ground   g_model = (0, 0, -g): the level-ground model, for ever;
 *     slope-aware   g_model = g^S(pitch_hat, roll_hat) from the chassis
 *                   attitude estimate (see attitude_estimator below).
 *   By Lemma 1 (docs/MODEL.md) D and h of a parked chassis do not depend on
 *   the attitude, so when the attitude estimate changes the controller only
 *   recomputes g^S -- the *gravity-only update* (ctc_set_attitude).  D, h and
 *   G are evaluated at the current state every cycle anyway, because q moves.
 *
 *   It prints, for both models, the joint error (over all joints and cycles)
 *   and the tool-point error (distance between the actual and the reference
 *   tool point), and the per-cycle compute time of the gravity-only update
 *   and of the full D, h, G recompute.
 *
 * BUILD AND RUN
 *   make examples && build/examples/ctc_controller [--json] [--quick | --duration S]
 *   by hand:  cc -std=c99 -O2 -I build/lib examples/c/ctc_controller.c build/lib/libslopesim.a -lm
 *
 * REPRODUCTION
 *   slopesim/fixed_step.py runs the same simulation in Python (same RK4, step,
 *   zero-order hold, attitude-estimate stream, reference and metrics) through
 *   slopesim.ArmModel; tests/test_ctc_example.py checks that both agree to 1e-9.
 *
 * COPYING IT INTO A CONTROLLER
 *   The controller is struct ctc_controller with ctc_init, ctc_set_attitude
 *   and ctc_torque; everything else (plant, attitude stream, metrics, timing)
 *   is test harness to replace by your sensors and actuators.  Nothing is
 *   allocated and nothing is static and mutable: all state lives on the stack.
 *   Every slopesim_* status is checked; on an error the program says which
 *   call failed (slopesim_status_string) and exits with status 1.
 */
#define _POSIX_C_SOURCE 199309L /* clock_gettime, CLOCK_MONOTONIC */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "slopesim.h"

/* ------------------------------------------------------------------ settings */
#define PI 3.14159265358979323846
#define DEG (PI / 180.0) /* degrees -> radians */

#define GRAVITY 9.81      /* gravity magnitude [m/s^2] */
#define SWING 0.0         /* swing angle of the arm relative to the chassis [rad] */
#define DT 1e-3           /* control period = plant integration step [s] (1 kHz) */
#define T_SWEEP 5.0       /* duration of the minimum-jerk sweep [s] */
#define QUICK_DURATION 0.5 /* simulated time with --quick [s] */
#define KP 400.0          /* Kp = KP * I [1/s^2] */
#define KD 40.0           /* Kd = KD * I [1/s]: critically damped, omega_n = 20 rad/s */

/* True chassis attitude of the plant: parked on a 10 deg nose-up slope. */
#define PITCH_TRUE_DEG 10.0
#define ROLL_TRUE_DEG 0.0

/* Attitude-estimate stream (see attitude_estimator). */
#define IMU_DECIMATION 10     /* one estimate every 10 control cycles = 100 Hz */
#define IMU_ALPHA 0.05        /* filter gain per estimate (time constant -10 ms / ln 0.95 = 195 ms) */
#define IMU_LSB_DEG 0.01      /* resolution of the reported angles [deg] */
#define PITCH_EST0_DEG 9.0    /* estimate at t = 0: 1 deg low (the paper's IMU error) */
#define ROLL_EST0_DEG 0.5     /* estimate at t = 0: 0.5 deg roll that is not there */

enum { MAX_CYCLES = 5000 }; /* longest run: the 5 s sweep at 1 kHz (sizes the timing buffers) */

static const double Q_START_DEG[SLOPESIM_NQ] = {20.0, -80.0, 60.0};
static const double Q_END_DEG[SLOPESIM_NQ] = {45.0, -35.0, -10.0};

/* E20 nominal parameters: paper Table 2, as in slopesim/data/e20.toml.
 * Table 2 gives no rotational inertias; slopesim's documented default is a
 * slender rod about its CoM, I = m L^2 / 12 (docs/MODEL.md), written out in
 * the same arithmetic as slopesim/params.py so that this vector is identical
 * to slopesim.default_params().vector(). */
static const slopesim_real E20_PARAMS[SLOPESIM_NP] = {
    [SLOPESIM_P_M1] = 119.285, /* boom effective mass incl. cylinder allocation [kg] */
    [SLOPESIM_P_M2] = 51.290,  /* stick mass [kg] */
    [SLOPESIM_P_M3] = 15.0,    /* tool link: sensing payload assembly [kg] */
    [SLOPESIM_P_C1] = 0.729,   /* boom CoM from the boom pivot [m] */
    [SLOPESIM_P_C2] = 0.476,   /* stick CoM from the stick pivot [m] */
    [SLOPESIM_P_C3] = 0.319,   /* tool CoM from the tool pivot [m] */
    [SLOPESIM_P_L1] = 1.620,   /* boom pivot -> stick pivot [m] */
    [SLOPESIM_P_L2] = 1.190,   /* stick pivot -> tool pivot [m] */
    [SLOPESIM_P_L3] = 0.638,   /* tool pivot -> tool / sensor reference point [m] */
    [SLOPESIM_P_I1] = 119.285 * 1.620 * 1.620 / 12.0, /* 26.09 kg m^2 */
    [SLOPESIM_P_I2] = 51.290 * 1.190 * 1.190 / 12.0,  /*  6.05 kg m^2 */
    [SLOPESIM_P_I3] = 15.0 * 0.638 * 0.638 / 12.0,    /*  0.51 kg m^2 */
    [SLOPESIM_P_BX] = 0.746,   /* boom pivot, forward of the swing axis [m] */
    [SLOPESIM_P_BZ] = 0.551,   /* boom pivot, above the swing-frame origin [m] */
};

/* Print which slopesim_* call failed and why; returns the status. */
static int fail(const char *call, int status)
{
    fprintf(stderr, "ctc_controller: %s failed: %s (status %d)\n", call,
            slopesim_status_string(status), status);
    return status;
}

/* ------------------------------------------------------------------ reference */
/* Minimum-jerk joint reference at time t: position, velocity, acceleration. */
struct reference {
    slopesim_real q[SLOPESIM_NQ], qd[SLOPESIM_NQ], qdd[SLOPESIM_NQ];
};

/* q_d(t) = q_start + s(t/T) (q_end - q_start), s(x) = 10 x^3 - 15 x^4 + 6 x^5,
 * held at q_end after T (slopesim.tracking.minimum_jerk). */
static void minimum_jerk(double t, struct reference *ref)
{
    double x = t / T_SWEEP, x2, s, ds, dds;
    int i;
    if (x < 0.0) x = 0.0;
    if (x > 1.0) x = 1.0;
    x2 = x * x;
    s = x2 * x * (10.0 + x * (-15.0 + 6.0 * x));
    ds = x2 * (30.0 + x * (-60.0 + 30.0 * x));
    dds = x * (60.0 + x * (-180.0 + 120.0 * x));
    for (i = 0; i < SLOPESIM_NQ; ++i) {
        double q0 = Q_START_DEG[i] * DEG, dq = Q_END_DEG[i] * DEG - q0;
        ref->q[i] = (slopesim_real)(q0 + s * dq);
        ref->qd[i] = (slopesim_real)((ds / T_SWEEP) * dq);
        ref->qdd[i] = (slopesim_real)((dds / (T_SWEEP * T_SWEEP)) * dq);
    }
}

/* ------------------------------------------------------------------ attitude estimate */
/* A deterministic stand-in for the chassis attitude estimator (an IMU with an
 * attitude filter).  A new estimate arrives every IMU_DECIMATION control
 * cycles (100 Hz), at t = 0, 10 ms, 20 ms, ...  At t = 0 the estimate is
 * PITCH_EST0_DEG / ROLL_EST0_DEG (1 deg low in pitch, 0.5 deg of spurious
 * roll: a filter that has not converged yet).  The filter moves towards the
 * static truth (10 deg, 0 deg) by the fraction IMU_ALPHA per estimate -- a
 * first-order lag with a 195 ms time constant -- and reports its angles
 * rounded to IMU_LSB_DEG.  Because of that rounding the reported values stop
 * changing once the filter has converged (after about 1 s), and so do the
 * controller's gravity-only updates.  No noise: the run is reproducible. */
struct attitude_estimator {
    double pitch_deg, roll_deg;             /* filter state [deg] */
    double pitch_out_deg, roll_out_deg;     /* latest reported estimate [deg] */
};

static double quantize(double x, double lsb)
{
    return floor(x / lsb + 0.5) * lsb;
}

static void attitude_estimator_init(struct attitude_estimator *est)
{
    est->pitch_deg = PITCH_EST0_DEG;
    est->roll_deg = ROLL_EST0_DEG;
    est->pitch_out_deg = quantize(est->pitch_deg, IMU_LSB_DEG);
    est->roll_out_deg = quantize(est->roll_deg, IMU_LSB_DEG);
}

/* Called once per control cycle; returns 1 if a new estimate arrived in cycle k. */
static int attitude_estimator_poll(struct attitude_estimator *est, long k)
{
    if (k % IMU_DECIMATION != 0) return 0;
    if (k > 0) { /* the estimate at t = 0 is the initial one */
        est->pitch_deg += IMU_ALPHA * (PITCH_TRUE_DEG - est->pitch_deg);
        est->roll_deg += IMU_ALPHA * (ROLL_TRUE_DEG - est->roll_deg);
    }
    est->pitch_out_deg = quantize(est->pitch_deg, IMU_LSB_DEG);
    est->roll_out_deg = quantize(est->roll_deg, IMU_LSB_DEG);
    return 1;
}

/* ------------------------------------------------------------------ the controller */
/* Computed-torque controller (eq. 6) with its internal model: parameters p
 * and the gravity vector g_s it believes in, in the swing frame. */
struct ctc_controller {
    slopesim_real p[SLOPESIM_NP];  /* internal-model parameters */
    slopesim_real kp, kd;          /* diagonal gains: Kp = kp I, Kd = kd I */
    slopesim_real g, swing;        /* gravity magnitude [m/s^2], swing angle [rad] */
    slopesim_real pitch, roll;     /* attitude g_s was computed for [rad] */
    slopesim_real g_s[3];          /* model gravity in the swing frame [m/s^2] */
    long gravity_updates;          /* number of gravity-only updates done */
};

/* A controller whose model starts on level ground (pitch = roll = 0). */
static int ctc_init(struct ctc_controller *c, const slopesim_real p[SLOPESIM_NP],
                    slopesim_real kp, slopesim_real kd, slopesim_real g, slopesim_real swing)
{
    int st = slopesim_check_params(p);
    if (st != SLOPESIM_OK) return fail("slopesim_check_params", st);
    memcpy(c->p, p, sizeof c->p);
    c->kp = kp;
    c->kd = kd;
    c->g = g;
    c->swing = swing;
    c->pitch = 0;
    c->roll = 0;
    c->gravity_updates = 0;
    st = slopesim_gravity_swing_from_pitch_roll(c->pitch, c->roll, c->swing, c->g, c->g_s);
    if (st != SLOPESIM_OK) return fail("slopesim_gravity_swing_from_pitch_roll", st);
    return SLOPESIM_OK;
}

/* The gravity-only update: a new chassis attitude estimate [rad] changes
 * g^S and nothing else in the model (Lemma 1: D and h do not depend on the
 * attitude).  Does nothing if the attitude is the one g_s was computed for. */
static int ctc_set_attitude(struct ctc_controller *c, slopesim_real pitch, slopesim_real roll)
{
    int st;
    if (pitch == c->pitch && roll == c->roll) return SLOPESIM_OK;
    st = slopesim_gravity_swing_from_pitch_roll(pitch, roll, c->swing, c->g, c->g_s);
    if (st != SLOPESIM_OK) return fail("slopesim_gravity_swing_from_pitch_roll", st);
    c->pitch = pitch;
    c->roll = roll;
    ++c->gravity_updates;
    return SLOPESIM_OK;
}

/* One control cycle: the eq. 6 torque for the measured state (q, qd) and the
 * reference.  D, h and G come from one slopesim_all_terms call at the
 * current state (the full recompute; q changes every cycle). */
static int ctc_torque(const struct ctc_controller *c, const slopesim_real q[SLOPESIM_NQ],
                      const slopesim_real qd[SLOPESIM_NQ], const struct reference *ref,
                      slopesim_real tau[SLOPESIM_NQ])
{
    slopesim_real D[9], h[SLOPESIM_NQ], G[SLOPESIM_NQ], v[SLOPESIM_NQ];
    int i, st = slopesim_all_terms(q, qd, c->p, c->g_s, D, h, G);
    if (st != SLOPESIM_OK) return fail("slopesim_all_terms", st);
    for (i = 0; i < SLOPESIM_NQ; ++i)  /* commanded acceleration */
        v[i] = ref->qdd[i] + c->kd * (ref->qd[i] - qd[i]) + c->kp * (ref->q[i] - q[i]);
    for (i = 0; i < SLOPESIM_NQ; ++i)  /* D is column-major: D(i, j) = D[i + 3 j] */
        tau[i] = D[i] * v[0] + D[i + 3] * v[1] + D[i + 6] * v[2] + h[i] + G[i];
    return SLOPESIM_OK;
}

/* ------------------------------------------------------------------ the plant */
/* The true arm: parameters p on the true gravity g_s, state (q, qd). */
struct plant {
    slopesim_real p[SLOPESIM_NP];
    slopesim_real g_s[3];
    slopesim_real q[SLOPESIM_NQ], qd[SLOPESIM_NQ];
};

/* Advance the plant by dt under the constant torque tau (zero-order hold)
 * with classical RK4: x' = f(x) = (qd, D^-1 (tau - h - G)), stages at
 * 0, dt/2, dt/2, dt, weights 1, 2, 2, 1 over 6. */
static int plant_rk4_step(struct plant *pl, const slopesim_real tau[SLOPESIM_NQ], slopesim_real dt)
{
    const slopesim_real a[4] = {0, (slopesim_real)0.5 * dt, (slopesim_real)0.5 * dt, dt};
    slopesim_real kq[4][SLOPESIM_NQ], kqd[4][SLOPESIM_NQ], qs[SLOPESIM_NQ], qds[SLOPESIM_NQ];
    slopesim_real w = dt / 6;
    int s, i, st;
    for (s = 0; s < 4; ++s) {
        for (i = 0; i < SLOPESIM_NQ; ++i) {
            qs[i] = s == 0 ? pl->q[i] : pl->q[i] + a[s] * kq[s - 1][i];
            qds[i] = s == 0 ? pl->qd[i] : pl->qd[i] + a[s] * kqd[s - 1][i];
            kq[s][i] = qds[i];
        }
        st = slopesim_forward_dynamics(qs, qds, tau, pl->p, pl->g_s, kqd[s]);
        if (st != SLOPESIM_OK) return fail("slopesim_forward_dynamics", st);
    }
    for (i = 0; i < SLOPESIM_NQ; ++i) {
        pl->q[i] = pl->q[i] + w * (kq[0][i] + 2 * kq[1][i] + 2 * kq[2][i] + kq[3][i]);
        pl->qd[i] = pl->qd[i] + w * (kqd[0][i] + 2 * kqd[1][i] + 2 * kqd[2][i] + kqd[3][i]);
    }
    return SLOPESIM_OK;
}

/* ------------------------------------------------------------------ error metrics */
/* As slopesim.tracking.tracking_metrics, over the samples t = 0, dt, ..., t_end:
 * joint error e = q_d - q elementwise over all joints and samples (max |e|,
 * RMS = sqrt(mean e^2)); tip error = |x_tool(q) - x_tool(q_d)|. */
struct metrics {
    double joint_max, joint_sumsq; /* [rad], [rad^2] */
    double tip_max, tip_sumsq, tip_last; /* [m], [m^2], [m] */
    long n;                        /* samples */
};

static int metrics_add(struct metrics *m, const slopesim_real q[SLOPESIM_NQ],
                       const slopesim_real q_d[SLOPESIM_NQ], const slopesim_real p[SLOPESIM_NP])
{
    slopesim_real x[2], x_d[2], J[6], phi;
    double dx, dz;
    int i, st;
    for (i = 0; i < SLOPESIM_NQ; ++i) {
        double e = (double)q_d[i] - (double)q[i];
        if (fabs(e) > m->joint_max) m->joint_max = fabs(e);
        m->joint_sumsq += e * e;
    }
    if ((st = slopesim_tool_kinematics(q, p, x, J, &phi)) != SLOPESIM_OK ||
        (st = slopesim_tool_kinematics(q_d, p, x_d, J, &phi)) != SLOPESIM_OK)
        return fail("slopesim_tool_kinematics", st);
    dx = (double)x[0] - (double)x_d[0];
    dz = (double)x[1] - (double)x_d[1];
    m->tip_last = sqrt(dx * dx + dz * dz);
    if (m->tip_last > m->tip_max) m->tip_max = m->tip_last;
    m->tip_sumsq += m->tip_last * m->tip_last;
    ++m->n;
    return SLOPESIM_OK;
}

/* ------------------------------------------------------------------ timing */
/* Per-cycle compute times [ns], measured with CLOCK_MONOTONIC on the live
 * state of every cycle of the slope-aware run (see timed_ctc_torque). */
struct timing {
    long n;
    long long gravity_only_ns[MAX_CYCLES];   /* slopesim_gravity_update: g^S, then G(q; g^S) */
    long long full_recompute_ns[MAX_CYCLES]; /* ctc_torque: D, h, G and eq. 6 */
    long long g_s_only_ns[MAX_CYCLES];       /* slopesim_gravity_swing_from_pitch_roll alone */
    long long clock_ns[MAX_CYCLES];          /* two back-to-back clock reads */
};

static long long now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts); /* checked once in main */
    return (long long)ts.tv_sec * 1000000000LL + ts.tv_nsec;
}

/* In-place heapsort (qsort may allocate a work buffer; nothing here does). */
static void sift_down(long long *x, long root, long n)
{
    for (;;) {
        long child = 2 * root + 1;
        long long tmp;
        if (child >= n) return;
        if (child + 1 < n && x[child + 1] > x[child]) ++child;
        if (x[root] >= x[child]) return;
        tmp = x[root];
        x[root] = x[child];
        x[child] = tmp;
        root = child;
    }
}

static void sort_ll(long long *x, long n)
{
    long i;
    for (i = n / 2 - 1; i >= 0; --i) sift_down(x, i, n);
    for (i = n - 1; i > 0; --i) {
        long long tmp = x[0];
        x[0] = x[i];
        x[i] = tmp;
        sift_down(x, 0, i);
    }
}

/* Nearest-rank percentile (pct in 1..100) of x[0..n-1], n >= 1; sorts x in place. */
static long long percentile(long long *x, long n, long pct)
{
    sort_ll(x, n);
    return x[(n * pct + 99) / 100 - 1];
}

/* ctc_torque, timed, plus two timed side measurements at the same state:
 *   gravity-only update  slopesim_gravity_update(q, p, attitude): g^S and
 *                        G(q; g^S), what an attitude change costs when D and
 *                        h are kept;
 *   g^S alone            slopesim_gravity_swing_from_pitch_roll, what
 *                        ctc_set_attitude costs in this controller.
 * The side results are discarded: the controller's g_s is not touched. */
static int timed_ctc_torque(const struct ctc_controller *c, const struct plant *pl,
                            const struct reference *ref, slopesim_real tau[SLOPESIM_NQ],
                            struct timing *tm)
{
    slopesim_real G[SLOPESIM_NQ], g_s[3];
    long long t0, t1, t2;
    int st;

    t0 = now_ns();
    t1 = now_ns();
    tm->clock_ns[tm->n] = t1 - t0;

    t0 = now_ns();
    st = slopesim_gravity_update(pl->q, c->p, c->pitch, c->roll, c->swing, c->g, G, g_s);
    t1 = now_ns();
    if (st != SLOPESIM_OK) return fail("slopesim_gravity_update", st);
    st = slopesim_gravity_swing_from_pitch_roll(c->pitch, c->roll, c->swing, c->g, g_s);
    t2 = now_ns();
    if (st != SLOPESIM_OK) return fail("slopesim_gravity_swing_from_pitch_roll", st);
    tm->gravity_only_ns[tm->n] = t1 - t0;
    tm->g_s_only_ns[tm->n] = t2 - t1;

    t0 = now_ns();
    st = ctc_torque(c, pl->q, pl->qd, ref, tau);
    t1 = now_ns();
    if (st != SLOPESIM_OK) return st;
    tm->full_recompute_ns[tm->n] = t1 - t0;
    ++tm->n;
    return SLOPESIM_OK;
}

/* ------------------------------------------------------------------ one closed-loop run */
enum gravity_model { FLAT_GROUND, SLOPE_AWARE };

struct run_result {
    struct metrics m;
    long gravity_updates;
    double model_pitch_deg, model_roll_deg; /* attitude of the model's g_s at the end */
};

/* Simulate n_cycles control cycles of the chosen controller on the sloped
 * plant, collecting the error metrics at t = 0, DT, ..., n_cycles DT.  With
 * timing != NULL every cycle is also timed (timed_ctc_torque); the
 * simulated numbers are the same either way. */
static int simulate(enum gravity_model model, long n_cycles, struct run_result *out,
                    struct timing *timing)
{
    struct plant plant;
    struct ctc_controller ctl;
    struct attitude_estimator est;
    struct reference ref;
    slopesim_real tau[SLOPESIM_NQ];
    long k;
    int i, st;

    /* Plant: the nominal arm on the slope, at rest on the start of the reference. */
    memcpy(plant.p, E20_PARAMS, sizeof plant.p);
    st = slopesim_gravity_swing_from_pitch_roll(PITCH_TRUE_DEG * DEG, ROLL_TRUE_DEG * DEG, SWING,
                                                GRAVITY, plant.g_s);
    if (st != SLOPESIM_OK) return fail("slopesim_gravity_swing_from_pitch_roll", st);
    minimum_jerk(0.0, &ref);
    for (i = 0; i < SLOPESIM_NQ; ++i) {
        plant.q[i] = ref.q[i];
        plant.qd[i] = 0;
    }

    if ((st = ctc_init(&ctl, E20_PARAMS, KP, KD, GRAVITY, SWING)) != SLOPESIM_OK) return st;
    attitude_estimator_init(&est);
    memset(&out->m, 0, sizeof out->m);
    if (timing) timing->n = 0;

    for (k = 0;; ++k) {
        minimum_jerk((double)k * DT, &ref);
        if ((st = metrics_add(&out->m, plant.q, ref.q, E20_PARAMS)) != SLOPESIM_OK) return st;
        if (k == n_cycles) break;

        /* 1. A new attitude estimate: the slope-aware model updates g^S. */
        if (attitude_estimator_poll(&est, k) && model == SLOPE_AWARE) {
            st = ctc_set_attitude(&ctl, (slopesim_real)(est.pitch_out_deg * DEG),
                                  (slopesim_real)(est.roll_out_deg * DEG));
            if (st != SLOPESIM_OK) return st;
        }

        /* 2. The control law (measured state: the plant state), held over the next DT. */
        st = timing ? timed_ctc_torque(&ctl, &plant, &ref, tau, timing)
                    : ctc_torque(&ctl, plant.q, plant.qd, &ref, tau);
        if (st != SLOPESIM_OK) return st;

        /* 3. The plant moves for one step under the held torque. */
        if ((st = plant_rk4_step(&plant, tau, DT)) != SLOPESIM_OK) return st;
    }
    out->gravity_updates = ctl.gravity_updates;
    out->model_pitch_deg = ctl.pitch / DEG;
    out->model_roll_deg = ctl.roll / DEG;
    return SLOPESIM_OK;
}

/* ------------------------------------------------------------------ output */
struct summary { /* the numbers of one run, in output units */
    double joint_max_deg, joint_rms_deg, tip_max_cm, tip_rms_cm, tip_final_cm;
};

static struct summary summarize(const struct metrics *m)
{
    struct summary s;
    s.joint_max_deg = m->joint_max / DEG;
    s.joint_rms_deg = sqrt(m->joint_sumsq / (double)(m->n * SLOPESIM_NQ)) / DEG;
    s.tip_max_cm = 100.0 * m->tip_max;
    s.tip_rms_cm = 100.0 * sqrt(m->tip_sumsq / (double)m->n);
    s.tip_final_cm = 100.0 * m->tip_last;
    return s;
}

struct stats {
    long long median, p99;
};

struct timing_summary {
    long n;
    struct stats gravity_only, full_recompute, g_s_only, clock;
};

static struct stats stats_of(long long *x, long n)
{
    struct stats s;
    s.median = percentile(x, n, 50);
    s.p99 = percentile(x, n, 99);
    return s;
}

/* Sorts the samples in tm. */
static struct timing_summary summarize_timing(struct timing *tm)
{
    struct timing_summary s;
    s.n = tm->n;
    s.gravity_only = stats_of(tm->gravity_only_ns, tm->n);
    s.full_recompute = stats_of(tm->full_recompute_ns, tm->n);
    s.g_s_only = stats_of(tm->g_s_only_ns, tm->n);
    s.clock = stats_of(tm->clock_ns, tm->n);
    return s;
}

static void print_json_stats(const char *name, struct stats s, const char *sep)
{
    printf("    \"%s\": {\"median\": %lld, \"p99\": %lld}%s\n", name, s.median, s.p99, sep);
}

static void print_json_model(const char *name, const struct run_result *r, const char *sep)
{
    struct summary s = summarize(&r->m);
    printf("    \"%s\": {\"joint_err_elementwise_max_deg\": %.17g, "
           "\"joint_err_elementwise_rms_deg\": %.17g, \"tip_err_max_cm\": %.17g, "
           "\"tip_err_rms_cm\": %.17g, \"tip_err_final_cm\": %.17g, \"samples\": %ld, "
           "\"gravity_updates\": %ld, \"model_pitch_deg\": %.17g, \"model_roll_deg\": %.17g}%s\n",
           name, s.joint_max_deg, s.joint_rms_deg, s.tip_max_cm, s.tip_rms_cm, s.tip_final_cm,
           r->m.n, r->gravity_updates, r->model_pitch_deg, r->model_roll_deg, sep);
}

static void print_json_vector(const char *name, const double *x, int n, const char *sep)
{
    int i;
    printf("    \"%s\": [", name);
    for (i = 0; i < n; ++i) printf("%s%.17g", i ? ", " : "", x[i]);
    printf("]%s\n", sep);
}

static void print_json(long n_cycles, const struct run_result *flat, const struct run_result *slope,
                       const struct timing_summary *tm)
{
    double p[SLOPESIM_NP];
    int i;
    for (i = 0; i < SLOPESIM_NP; ++i) p[i] = E20_PARAMS[i];
    printf("{\n  \"example\": \"ctc_controller\",\n  \"slopesim_real_size\": %d,\n",
           slopesim_real_size());
    printf("  \"settings\": {\n");
    printf("    \"dt_s\": %.17g,\n    \"cycles\": %ld,\n    \"duration_s\": %.17g,\n", DT, n_cycles,
           (double)n_cycles * DT);
    printf("    \"T_s\": %.17g,\n    \"Kp\": %.17g,\n    \"Kd\": %.17g,\n    \"g\": %.17g,\n", T_SWEEP,
           KP, KD, GRAVITY);
    print_json_vector("q_start_deg", Q_START_DEG, SLOPESIM_NQ, ",");
    print_json_vector("q_end_deg", Q_END_DEG, SLOPESIM_NQ, ",");
    printf("    \"pitch_true_deg\": %.17g,\n    \"roll_true_deg\": %.17g,\n", PITCH_TRUE_DEG,
           ROLL_TRUE_DEG);
    printf("    \"imu_decimation\": %d,\n    \"imu_alpha\": %.17g,\n    \"imu_lsb_deg\": %.17g,\n",
           IMU_DECIMATION, IMU_ALPHA, IMU_LSB_DEG);
    printf("    \"pitch_est0_deg\": %.17g,\n    \"roll_est0_deg\": %.17g,\n", PITCH_EST0_DEG,
           ROLL_EST0_DEG);
    print_json_vector("params", p, SLOPESIM_NP, "");
    printf("  },\n  \"models\": {\n");
    print_json_model("flat_ground", flat, ",");
    print_json_model("slope_aware", slope, "");
    printf("  },\n  \"timing_ns\": {\n    \"cycles\": %ld,\n", tm->n);
    print_json_stats("gravity_only_update", tm->gravity_only, ",");
    print_json_stats("full_recompute", tm->full_recompute, ",");
    print_json_stats("g_s_only", tm->g_s_only, ",");
    print_json_stats("clock_overhead", tm->clock, "");
    printf("  }\n}\n");
}

static void print_table_row(const char *name, const struct run_result *r)
{
    struct summary s = summarize(&r->m);
    printf("  %-26s %9.4f %9.4f   %9.4f %9.4f   %9.4f   %7ld\n", name, s.joint_max_deg,
           s.joint_rms_deg, s.tip_max_cm, s.tip_rms_cm, s.tip_final_cm, r->gravity_updates);
}

static void print_timing_row(const char *name, struct stats s)
{
    printf("  %-48s %9lld %9lld\n", name, s.median, s.p99);
}

static void print_table(long n_cycles, const struct run_result *flat, const struct run_result *slope,
                        const struct timing_summary *tm)
{
    printf("slopesim ctc_controller: 1 kHz computed-torque control on a %g deg pitch slope\n",
           PITCH_TRUE_DEG);
    printf("  plant      E20 arm, RK4 with a %g ms step, torque held over each step (ZOH)\n",
           DT * 1e3);
    printf("  reference  minimum jerk (%g, %g, %g) -> (%g, %g, %g) deg in T = %g s; "
           "Kp = %g I, Kd = %g I\n", Q_START_DEG[0], Q_START_DEG[1], Q_START_DEG[2],
           Q_END_DEG[0], Q_END_DEG[1], Q_END_DEG[2], T_SWEEP, KP, KD);
    printf("  attitude   estimate at %g Hz, from (%g, %g) deg settling to (%g, %g) deg, "
           "%g deg resolution\n", 1.0 / (IMU_DECIMATION * DT), PITCH_EST0_DEG, ROLL_EST0_DEG,
           PITCH_TRUE_DEG, ROLL_TRUE_DEG, IMU_LSB_DEG);
    printf("  simulated  %ld cycles = %.3f s\n\n", n_cycles, (double)n_cycles * DT);
    printf("  %-26s %19s   %19s   %9s   %7s\n", "internal gravity model", "joint error [deg]",
           "tip error [cm]", "tip [cm]", "g^S");
    printf("  %-26s %9s %9s   %9s %9s   %9s   %7s\n", "", "max", "RMS", "max", "RMS", "final",
           "updates");
    print_table_row("flat ground (pitch 0)", flat);
    print_table_row("slope-aware (estimate)", slope);
    printf("\n  %-48s %9s %9s\n", "compute time per cycle [ns], CLOCK_MONOTONIC", "median", "p99");
    print_timing_row("gravity-only update: g^S and G", tm->gravity_only);
    print_timing_row("full recompute: D, h, G and eq. 6", tm->full_recompute);
    print_timing_row("g^S alone (ctc_set_attitude)", tm->g_s_only);
    print_timing_row("clock_gettime overhead (included above)", tm->clock);
    printf("  (%ld cycles of the slope-aware run; this machine, this build)\n", tm->n);
}

/* ------------------------------------------------------------------ command line */
static void usage(FILE *f)
{
    fprintf(f,
            "usage: ctc_controller [--json] [--quick | --duration SECONDS] [--help]\n"
            "\n"
            "1 kHz computed-torque control of the slopesim E20 arm parked on a 10 deg pitch\n"
            "slope: a flat-ground vs a slope-aware internal gravity model; tracking errors\n"
            "and per-cycle compute time.\n"
            "\n"
            "  --json              print every number as one JSON object\n"
            "  --quick             simulate %g s instead of the %g s sweep\n"
            "  --duration SECONDS  simulate SECONDS in (0, %g], rounded to whole %g ms cycles\n"
            "  --help              print this help and exit\n"
            "\n"
            "Exit status: 0 success, 1 a slopesim call failed, 2 bad command line.\n",
            QUICK_DURATION, T_SWEEP, T_SWEEP, DT * 1e3);
}

struct options {
    int json;
    double duration; /* [s] */
};

/* 0: run, 1: --help, 2: bad command line (message on stderr). */
static int parse_options(int argc, char **argv, struct options *opt)
{
    int i, have_duration = 0;
    opt->json = 0;
    opt->duration = T_SWEEP;
    for (i = 1; i < argc; ++i) {
        const char *arg = argv[i];
        if (strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0) {
            return 1;
        } else if (strcmp(arg, "--json") == 0) {
            opt->json = 1;
        } else if (strcmp(arg, "--quick") == 0 || strcmp(arg, "--duration") == 0) {
            if (have_duration) {
                fprintf(stderr, "ctc_controller: give --quick or --duration once\n");
                return 2;
            }
            have_duration = 1;
            if (strcmp(arg, "--quick") == 0) {
                opt->duration = QUICK_DURATION;
            } else {
                char *end;
                double d;
                if (i + 1 == argc) {
                    fprintf(stderr, "ctc_controller: --duration needs a value\n");
                    return 2;
                }
                d = strtod(argv[++i], &end);
                if (end == argv[i] || *end != '\0' || !(d > 0.0 && d <= T_SWEEP) ||
                    floor(d / DT + 0.5) < 1.0) {
                    fprintf(stderr, "ctc_controller: --duration: expected seconds in (0, %g] "
                            "(at least one cycle), got '%s'\n", T_SWEEP, argv[i]);
                    return 2;
                }
                opt->duration = d;
            }
        } else {
            fprintf(stderr, "ctc_controller: unknown argument '%s'\n", arg);
            return 2;
        }
    }
    return 0;
}

int main(int argc, char **argv)
{
    struct options opt;
    struct run_result flat, slope;
    struct timing timing; /* 160 kB on the stack */
    struct timespec ts;
    struct timing_summary tm;
    long n_cycles;
    int st;

    switch (parse_options(argc, argv, &opt)) {
    case 0: break;
    case 1: usage(stdout); return 0;
    default: usage(stderr); return 2;
    }
    if (slopesim_real_size() != (int)sizeof(slopesim_real)) {
        fprintf(stderr, "ctc_controller: library built for %d-byte reals, this file for %d\n",
                slopesim_real_size(), (int)sizeof(slopesim_real));
        return 1;
    }
    if (clock_gettime(CLOCK_MONOTONIC, &ts) != 0) {
        fprintf(stderr, "ctc_controller: clock_gettime(CLOCK_MONOTONIC) is not available\n");
        return 1;
    }

    n_cycles = (long)floor(opt.duration / DT + 0.5);
    if (n_cycles > MAX_CYCLES) n_cycles = MAX_CYCLES;
    if ((st = simulate(FLAT_GROUND, n_cycles, &flat, NULL)) != SLOPESIM_OK) return 1;
    if ((st = simulate(SLOPE_AWARE, n_cycles, &slope, &timing)) != SLOPESIM_OK) return 1;

    tm = summarize_timing(&timing);
    if (opt.json)
        print_json(n_cycles, &flat, &slope, &tm);
    else
        print_table(n_cycles, &flat, &slope, &tm);
    return 0;
}
