/* ctc_sim.c -- closed-loop computed-torque simulation with a port of SciPy's RK45.
 * See ctc_sim.h.  Every arithmetic expression below mirrors the Python/NumPy
 * expression it ports (same operand order), so the two engines differ only
 * by the summation order inside NumPy's BLAS calls (np.dot), i.e. by a few
 * ulp per step. */
#include <float.h>
#include <math.h>
#include <stddef.h>

#include "ctc_sim.h"

typedef char ctc_sim_needs_double[(sizeof(slopesim_real) == sizeof(double)) ? 1 : -1];

#define NQ SLOPESIM_NQ
#define NY 6                 /* state: q, qd */
#define NSTAGES 6            /* Dormand-Prince stages (scipy RK45.n_stages) */

/* scipy/integrate/_ivp/rk.py */
#define SAFETY 0.9
#define MIN_FACTOR 0.2
#define MAX_FACTOR 10.0
#define ERROR_ESTIMATOR_ORDER 4

/* RK45 tableau: RK45.C, .A, .B, .E, .P (the same rational numbers, rounded once). */
static const double RK_C[NSTAGES] = {0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0};
static const double RK_A[NSTAGES][NSTAGES - 1] = {
  {0.0, 0.0, 0.0, 0.0, 0.0},
  {1.0 / 5.0, 0.0, 0.0, 0.0, 0.0},
  {3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0},
  {44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0},
  {19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0, 0.0},
  {9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0}};
static const double RK_B[NSTAGES] = {35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0,
                                     -2187.0 / 6784.0, 11.0 / 84.0};
static const double RK_E[NSTAGES + 1] = {-71.0 / 57600.0, 0.0, 71.0 / 16695.0, -71.0 / 1920.0,
                                         17253.0 / 339200.0, -22.0 / 525.0, 1.0 / 40.0};
static const double RK_P[NSTAGES + 1][4] = {
  {1.0, -8048581381.0 / 2820520608.0, 8663915743.0 / 2820520608.0,
   -12715105075.0 / 11282082432.0},
  {0.0, 0.0, 0.0, 0.0},
  {0.0, 131558114200.0 / 32700410799.0, -68118460800.0 / 10900136933.0,
   87487479700.0 / 32700410799.0},
  {0.0, -1754552775.0 / 470086768.0, 14199869525.0 / 1410260304.0,
   -10690763975.0 / 1880347072.0},
  {0.0, 127303824393.0 / 49829197408.0, -318862633887.0 / 49829197408.0,
   701980252875.0 / 199316789632.0},
  {0.0, -282668133.0 / 205662961.0, 2019193451.0 / 616988883.0, -1453857185.0 / 822651844.0},
  {0.0, 40617522.0 / 29380423.0, -110615467.0 / 29380423.0, 69997945.0 / 29380423.0}};

const char *slopesim_sim_status_string(int status) {
  switch (status) {
    case SLOPESIM_SIM_E_TOO_SMALL_STEP:
      return "required step size is less than spacing between numbers";
    case SLOPESIM_SIM_E_ZERO_NORM:
      return "||G_true|| = 0 for a sample: the relative torque error is undefined";
    default:
      return slopesim_status_string(status);
  }
}

static int all_finite(const double *x, long n) {
  long i;
  int ok = 1;
  for (i = 0; i < n; ++i) ok &= (x[i] - x[i] == 0);
  return ok;
}

static void fill_nan(double *x, long n) {
  long i;
  if (!x) return;
  for (i = 0; i < n; ++i) x[i] = NAN;
}

/* ------------------------------------------------------------------ right-hand side */
struct ctc_problem {
  const double *q_start, *Kp, *Kd, *p_model, *g_model, *p_plant, *g_plant;
  double dq[NQ];
  double inv_T, inv_T2;
  long nfev;
};

/* slopesim.tracking.simulate_tracking's rhs(t, y). */
static int ctc_rhs(struct ctc_problem *pb, double t, const double y[NY], double f[NY]) {
  const double *q = y, *qd = y + NQ;
  double x, t2, s, ds, dds, a, e[NQ], ed[NQ], v[NQ], D[9], h[NQ], G[NQ], tau[NQ];
  int i, j, st;
  pb->nfev++;
  /* tau_ = min(max(t * inv_T, 0.0), 1.0) (Python's min/max keep the first argument on ties) */
  x = t * pb->inv_T;
  if (0.0 > x) x = 0.0;
  if (1.0 < x) x = 1.0;
  /* _min_jerk_shape */
  t2 = x * x;
  s = t2 * x * (10.0 + x * (-15.0 + 6.0 * x));
  ds = t2 * (30.0 + x * (-60.0 + 30.0 * x));
  dds = x * (60.0 + x * (-180.0 + 120.0 * x));
  /* v = (dds * inv_T2) * dq + (ds * inv_T * dq - qd) @ Kd.T + (q_start + s * dq - q) @ Kp.T */
  a = dds * pb->inv_T2;
  for (j = 0; j < NQ; ++j) {
    ed[j] = ds * pb->inv_T * pb->dq[j] - qd[j];
    e[j] = pb->q_start[j] + s * pb->dq[j] - q[j];
  }
  for (i = 0; i < NQ; ++i) {
    double kd = 0.0, kp = 0.0;
    for (j = 0; j < NQ; ++j) {
      kd += ed[j] * pb->Kd[NQ * i + j];
      kp += e[j] * pb->Kp[NQ * i + j];
    }
    v[i] = a * pb->dq[i] + kd + kp;
  }
  /* tau = D_m v + h_m + G_m  (paper eq. 6) */
  st = slopesim_all_terms(q, qd, pb->p_model, pb->g_model, D, h, G);
  if (st) return st;
  for (i = 0; i < NQ; ++i) {
    double dv = 0.0;
    for (j = 0; j < NQ; ++j) dv += D[NQ * j + i] * v[j];   /* D is column-major */
    tau[i] = dv + h[i] + G[i];
  }
  /* qdd = D_p^-1 (tau - h_p - G_p) */
  st = slopesim_forward_dynamics(q, qd, tau, pb->p_plant, pb->g_plant, f + NQ);
  if (st) return st;
  for (i = 0; i < NQ; ++i) f[i] = qd[i];
  return SLOPESIM_OK;
}

/* ------------------------------------------------------------------ RK45 helpers */
/* scipy.integrate._ivp.common.norm: RMS norm, np.linalg.norm(x) / x.size ** 0.5 */
static double rms_norm(const double x[NY]) {
  double ss = 0.0;
  int i;
  for (i = 0; i < NY; ++i) ss += x[i] * x[i];
  return sqrt(ss) / pow((double)NY, 0.5);
}

/* common.select_initial_step for order = error_estimator_order = 4, direction +1. */
static int select_initial_step(struct ctc_problem *pb, double t0, const double y0[NY],
                               double t_bound, double max_step, const double f0[NY],
                               double rtol, double atol, double *h_out) {
  double interval_length = fabs(t_bound - t0), scale[NY], tmp[NY], y1[NY], f1[NY];
  double d0, d1, d2, h0, h1, m;
  int i, st;
  if (interval_length == 0.0) {
    *h_out = 0.0;
    return SLOPESIM_OK;
  }
  for (i = 0; i < NY; ++i) scale[i] = atol + fabs(y0[i]) * rtol;
  for (i = 0; i < NY; ++i) tmp[i] = y0[i] / scale[i];
  d0 = rms_norm(tmp);
  for (i = 0; i < NY; ++i) tmp[i] = f0[i] / scale[i];
  d1 = rms_norm(tmp);
  if (d0 < 1e-5 || d1 < 1e-5) h0 = 1e-6;
  else h0 = 0.01 * d0 / d1;
  if (interval_length < h0) h0 = interval_length;            /* min(h0, interval_length) */
  for (i = 0; i < NY; ++i) y1[i] = y0[i] + h0 * 1.0 * f0[i];  /* y0 + h0 * direction * f0 */
  st = ctc_rhs(pb, t0 + h0 * 1.0, y1, f1);
  if (st) return st;
  for (i = 0; i < NY; ++i) tmp[i] = (f1[i] - f0[i]) / scale[i];
  d2 = rms_norm(tmp) / h0;
  if (d1 <= 1e-15 && d2 <= 1e-15) {
    h1 = h0 * 1e-3;
    if (!(h1 > 1e-6)) h1 = 1e-6;                              /* max(1e-6, h0 * 1e-3) */
  } else {
    m = d1;
    if (d2 > m) m = d2;                                       /* max(d1, d2) */
    h1 = pow(0.01 / m, 1.0 / (ERROR_ESTIMATOR_ORDER + 1));
  }
  m = 100 * h0;                                               /* min(100 h0, h1, interval, max_step) */
  if (h1 < m) m = h1;
  if (interval_length < m) m = interval_length;
  if (max_step < m) m = max_step;
  *h_out = m;
  return SLOPESIM_OK;
}

/* rk.rk_step: one Dormand-Prince step; K[0] must hold f(t, y). */
static int rk_step(struct ctc_problem *pb, double t, const double y[NY], double h,
                   double K[NSTAGES + 1][NY], double y_new[NY]) {
  double ys[NY];
  int s, i, j, st;
  for (s = 1; s < NSTAGES; ++s) {
    for (i = 0; i < NY; ++i) {
      double dy = 0.0;
      for (j = 0; j < s; ++j) dy += K[j][i] * RK_A[s][j];     /* np.dot(K[:s].T, a[:s]) * h */
      ys[i] = y[i] + dy * h;
    }
    st = ctc_rhs(pb, t + RK_C[s] * h, ys, K[s]);
    if (st) return st;
  }
  for (i = 0; i < NY; ++i) {
    double b = 0.0;
    for (j = 0; j < NSTAGES; ++j) b += K[j][i] * RK_B[j];     /* y + h * np.dot(K[:-1].T, B) */
    y_new[i] = y[i] + h * b;
  }
  return ctc_rhs(pb, t + h, y_new, K[NSTAGES]);              /* f_new, stored as K[-1] */
}

/* ------------------------------------------------------------------ driver */
int slopesim_ctc_simulate(const double q_start[3], const double q_end[3], double T,
                          const double Kp[9], const double Kd[9],
                          const double p_model[SLOPESIM_NP], const double g_model[3],
                          const double p_plant[SLOPESIM_NP], const double g_plant[3],
                          double t0, double t_final, const double y0[6],
                          double rtol, double atol, double max_step,
                          long n_eval, const double *t_eval, double *y_eval,
                          long max_record, double *t_steps, long stats[3]) {
  struct ctc_problem pb;
  double K[NSTAGES + 1][NY], y[NY], y_new[NY], f[NY], scale[NY], err[NY];
  double scalars[6], t, t_new, t_old, h, h_abs, h_abs_state, min_step, error_norm, factor;
  const double error_exponent = -1.0 / (ERROR_ESTIMATOR_ORDER + 1);
  long k, n_acc = 0, n_rej = 0, ie = 0;
  int i, j, st = SLOPESIM_OK, accepted, rejected;

  if (stats) stats[0] = stats[1] = stats[2] = 0;
  if (n_eval < 0 || max_record < 0) return SLOPESIM_E_ARG;
  if (!q_start || !q_end || !Kp || !Kd || !p_model || !g_model || !p_plant || !g_plant || !y0 ||
      !stats || (n_eval > 0 && (!t_eval || !y_eval)) || (max_record > 0 && !t_steps)) {
    fill_nan(y_eval, NY * n_eval);
    return SLOPESIM_E_NULL;
  }
  scalars[0] = T; scalars[1] = t0; scalars[2] = t_final;
  scalars[3] = rtol; scalars[4] = atol; scalars[5] = max_step;
  if (!all_finite(q_start, NQ) || !all_finite(q_end, NQ) || !all_finite(Kp, 9) ||
      !all_finite(Kd, 9) || !all_finite(g_model, 3) || !all_finite(g_plant, 3) ||
      !all_finite(y0, NY) || !all_finite(scalars, 6) || !all_finite(t_eval, n_eval)) {
    st = SLOPESIM_E_NONFINITE;
  } else if (!(T > 0) || !(t_final > t0) || !(rtol > 0) || !(atol >= 0) || !(max_step > 0)) {
    st = SLOPESIM_E_ARG;
  } else {
    for (k = 0; k < n_eval; ++k)
      if (t_eval[k] < t0 || t_eval[k] > t_final || (k > 0 && !(t_eval[k] > t_eval[k - 1])))
        st = SLOPESIM_E_ARG;                                  /* solve_ivp's t_eval checks */
  }
  if (!st) st = slopesim_check_params(p_model);
  if (!st) st = slopesim_check_params(p_plant);
  if (st) {
    fill_nan(y_eval, NY * n_eval);
    return st;
  }

  pb.q_start = q_start; pb.Kp = Kp; pb.Kd = Kd;
  pb.p_model = p_model; pb.g_model = g_model; pb.p_plant = p_plant; pb.g_plant = g_plant;
  for (i = 0; i < NQ; ++i) pb.dq[i] = q_end[i] - q_start[i];
  pb.inv_T = 1.0 / T;
  pb.inv_T2 = 1.0 / (T * T);
  pb.nfev = 0;
  if (rtol < 100 * DBL_EPSILON) rtol = 100 * DBL_EPSILON;    /* common.validate_tol */

  /* RungeKutta.__init__ */
  t = t0;
  for (i = 0; i < NY; ++i) y[i] = y0[i];
  st = ctc_rhs(&pb, t, y, f);
  if (!st) st = select_initial_step(&pb, t0, y, t_final, max_step, f, rtol, atol, &h_abs_state);

  /* solve_ivp's loop: step, then the dense output at the t_eval points <= t */
  while (!st) {
    /* RungeKutta._step_impl */
    min_step = 10 * fabs(nextafter(t, INFINITY) - t);
    if (h_abs_state > max_step) h_abs = max_step;
    else if (h_abs_state < min_step) h_abs = min_step;
    else h_abs = h_abs_state;
    accepted = rejected = 0;
    while (!accepted) {
      if (h_abs < min_step) {
        st = SLOPESIM_SIM_E_TOO_SMALL_STEP;
        break;
      }
      h = h_abs * 1.0;
      t_new = t + h;
      if (1.0 * (t_new - t_final) > 0) t_new = t_final;
      h = t_new - t;
      h_abs = fabs(h);
      for (i = 0; i < NY; ++i) K[0][i] = f[i];
      st = rk_step(&pb, t, y, h, K, y_new);
      if (st) break;
      for (i = 0; i < NY; ++i) {
        double ay = fabs(y[i]), an = fabs(y_new[i]), e = 0.0;
        scale[i] = atol + (ay > an ? ay : an) * rtol;        /* np.maximum */
        for (j = 0; j < NSTAGES + 1; ++j) e += K[j][i] * RK_E[j];
        err[i] = e * h / scale[i];                            /* np.dot(K.T, E) * h / scale */
      }
      error_norm = rms_norm(err);
      if (error_norm < 1) {
        if (error_norm == 0) {
          factor = MAX_FACTOR;
        } else {
          factor = SAFETY * pow(error_norm, error_exponent);
          if (!(factor < MAX_FACTOR)) factor = MAX_FACTOR;    /* min(MAX_FACTOR, ...) */
        }
        if (rejected && !(factor < 1)) factor = 1;            /* min(1, factor) */
        h_abs *= factor;
        accepted = 1;
      } else {
        factor = SAFETY * pow(error_norm, error_exponent);
        if (!(factor > MIN_FACTOR)) factor = MIN_FACTOR;      /* max(MIN_FACTOR, ...) */
        h_abs *= factor;
        rejected = 1;
        ++n_rej;
      }
    }
    if (st) break;
    t_old = t;
    t = t_new;
    h_abs_state = h_abs;
    if (n_acc < max_record) t_steps[n_acc] = t;
    ++n_acc;

    /* RkDenseOutput: Q = K.T @ P; y(t) = y_old + h Q (x, x^2, x^3, x^4), x = (t - t_old) / h */
    if (ie < n_eval && t_eval[ie] <= t) {
      double Q[NY][4], hd = t - t_old;
      for (i = 0; i < NY; ++i)
        for (j = 0; j < 4; ++j) {
          double qij = 0.0;
          int m;
          for (m = 0; m < NSTAGES + 1; ++m) qij += K[m][i] * RK_P[m][j];
          Q[i][j] = qij;
        }
      for (; ie < n_eval && t_eval[ie] <= t; ++ie) {
        double x = (t_eval[ie] - t_old) / hd, p[4];
        p[0] = x;
        p[1] = p[0] * x;
        p[2] = p[1] * x;
        p[3] = p[2] * x;
        for (i = 0; i < NY; ++i) {
          double acc = 0.0;
          for (j = 0; j < 4; ++j) acc += Q[i][j] * p[j];
          y_eval[NY * ie + i] = hd * acc + y[i];             /* y[] is still y_old here */
        }
      }
    }
    for (i = 0; i < NY; ++i) {
      y[i] = y_new[i];
      f[i] = K[NSTAGES][i];
    }
    if (1.0 * (t - t_final) >= 0) break;                      /* status 'finished' */
  }

  stats[0] = n_acc;
  stats[1] = n_rej;
  stats[2] = pb.nfev;
  if (st) fill_nan(y_eval, NY * n_eval);
  return st;
}
