/* test_rls.c -- unit tests of the online gravity identification (slopesim_gravity_rls_*,
 * slopesim/csrc/api/slopesim_rls.c).
 *
 *   make c-test   (double: plain -O2, ASan+UBSan, valgrind, clang; float: against build/lib-float)
 *   cc -std=c99 -Islopesim/csrc/api -Igenerated -Itests/c tests/c/test_rls.c [library .c files] -lm
 *
 * Simulated static holds: postures uniform within the joint limits, on a slope (pitch 12 deg,
 * roll -7 deg, swings spread), the "measured" torques tau = slopesim_gravity_torque(q, p, g_s)
 * (the model's own G, not the regressor the filter uses) plus seeded Gaussian noise (splitmix64,
 * Box-Muller).  The truth: beta_G of slopesim_inertial_parameters(p) at MXR_k, MZR_k, for a
 * parameter set with bent links (cn != 0).  Errors are norm-wise: max_i |b_i - t_i| / max_i |t_i|.
 *
 *  - convergence without noise: lambda = 1 (prior P0 = 1e6 (kg m)^2: its pull is ~1e-12) and
 *    lambda = 0.98 (the prior is forgotten) to REL_NOISEFREE (1e-9; float: 1e-6);
 *  - the same estimate as weighted batch least squares with the exponentially discounted prior
 *    (normal equations solved here), lambda = 1 and 0.95 (trace cap lifted), to 1e-9;
 *  - with noise (sd 40, 20, 4 N m): every parameter within 4 sqrt(P_ii) of the truth (P is the
 *    covariance for lambda = 1), and G predicted at new postures within 4 G_sd + 1e-6 |G|;
 *  - forgetting tracks a step in the payload (m3 + 150 kg at update 3000): lambda = 0.99 settles
 *    to 1e-9 within 2500 holds, lambda = 1 stays off by more than 10 %;
 *  - no excitation (one posture held 20000 times, lambda = 0.9): trace(P) stays <= trace_max,
 *    P stays PD, beta finite, the held posture's torque is identified, and new postures then
 *    converge again; without the cap P grows as 0.9^-n until an update breaks down numerically
 *    (trace(P) ~ 1e13 after ~200 holds: refused with E_RESULT, the stored P still PD);
 *  - after EVERY accepted update: P exactly symmetric, positive definite (a Cholesky here),
 *    trace(P) <= trace_max (1 + 1e-12), n_updates counted;
 *  - the error contract of init, update and predict: E_NULL, E_NONFINITE (every element of every
 *    input, and a corrupt state), E_ARG (lambda, P0, noise_sd, trace_max), E_RESULT (overflow);
 *    update and predict leave the state unchanged (bitwise) on every error, init invalidates it,
 *    predict's outputs are NaN;
 *  - reentrancy: two interleaved states give bitwise the results of separate runs.
 */
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "slopesim.h"
#include "splitmix64.h"

#define NB SLOPESIM_NBASE_G
#define PI 3.14159265358979323846
#define DEG (PI / 180.0)
#define IS_DOUBLE (sizeof(slopesim_real) == sizeof(double))
/* noise-free convergence: the double build to 1e-9; the float build is limited by its G and Y_G
 * (rounding of ~1e-7 of each torque; measured 4e-9) */
#define REL_NOISEFREE (IS_DOUBLE ? 1e-9 : 1e-6)

static int n_checks, n_failed;
static const char *test_name = "";

#if defined(__GNUC__)
static void check_report(int ok, int line, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
#endif
static void check_report(int ok, int line, const char *fmt, ...) {
  va_list ap;
  ++n_checks;
  if (ok) return;
  if (++n_failed > 40) return;
  printf("  FAIL test_rls.c:%d [%s] ", line, test_name);
  va_start(ap, fmt);
  vprintf(fmt, ap);
  va_end(ap);
  printf("\n");
}
#define CHECK(cond, ...) check_report(!!(cond), __LINE__, __VA_ARGS__)

/* ------------------------------------------------------------------ the simulated arm */
static uint64_t rng = UINT64_C(20261217);
static double u01(void) { return (double)(splitmix64(&rng) >> 11) * 0x1.0p-53; }
static double uni(double a, double b) { return a + (b - a) * u01(); }
static double gauss(void) {
  double u = u01(), v = u01();
  if (u < 1e-300) u = 1e-300;
  return sqrt(-2.0 * log(u)) * cos(2.0 * PI * v);
}

/* E20 with bent links: cn = (0.12, -0.04, 0.05) m */
static const slopesim_real P_TRUE[SLOPESIM_NP] = {119.285, 51.29, 15.0, 0.729, 0.476, 0.319, 1.62, 1.19,
                                                  0.638, 26.09, 6.05, 0.51, 0.746, 0.551, 0.12, -0.04,
                                                  0.05};
static const double SD[3] = {40.0, 20.0, 4.0}; /* torque noise [N m] */

static void true_beta(const slopesim_real *p, double beta_G[NB]) {
  static const int idx[NB] = {0, 1, 3, 4, 6, 7};
  slopesim_real pi[SLOPESIM_NPI], beta[SLOPESIM_NBASE];
  int i;
  if (slopesim_inertial_parameters(p, pi, beta)) {
    printf("FATAL: inertial_parameters failed\n");
    exit(1);
  }
  for (i = 0; i < NB; ++i) beta_G[i] = (double)beta[idx[i]];
}

/* a posture within the joint limits and the gravity of a slope (swing spread over +-90 deg) */
static void draw_hold(slopesim_real q[3], slopesim_real g_s[3]) {
  static const double lo[3] = {-20, -100, -120}, hi[3] = {60, 50, 60};
  int j;
  for (j = 0; j < 3; ++j) q[j] = (slopesim_real)(uni(lo[j], hi[j]) * DEG);
  if (slopesim_gravity_swing_from_pitch_roll((slopesim_real)(12 * DEG), (slopesim_real)(-7 * DEG),
                                             (slopesim_real)uni(-PI / 2, PI / 2), (slopesim_real)9.81, g_s)) {
    printf("FATAL: g_s failed\n");
    exit(1);
  }
}

/* the measured torques of a hold: the model's G plus noise of sd * noise */
static void measure(const slopesim_real *p, const slopesim_real q[3], const slopesim_real g_s[3], double noise,
                    slopesim_real tau[3]) {
  slopesim_real G[3];
  int j;
  if (slopesim_gravity_torque(q, p, g_s, G)) {
    printf("FATAL: gravity_torque failed\n");
    exit(1);
  }
  for (j = 0; j < 3; ++j) tau[j] = (slopesim_real)((double)G[j] + noise * SD[j] * gauss());
}

static double rel_err(const double *b, const double *t, int n) {
  double e = 0, s = 0;
  int i;
  for (i = 0; i < n; ++i) {
    s = fmax(s, fabs(t[i]));
    if (!(fabs(b[i] - t[i]) <= e)) e = fabs(b[i] - t[i]);
  }
  return e != e ? INFINITY : e / s;
}

/* 1 if A (n x n, column-major) is symmetric positive definite: bitwise symmetric, Cholesky */
static int spd(const double *A, int n) {
  double L[NB * NB];
  int i, j, k;
  for (i = 0; i < n; ++i)
    for (j = 0; j < i; ++j)
      if (A[j * n + i] != A[i * n + j]) return 0;
  for (j = 0; j < n; ++j) {
    double s = A[j * n + j];
    for (k = 0; k < j; ++k) s -= L[k * n + j] * L[k * n + j];
    if (!(s > 0) || !isfinite(s)) return 0;
    L[j * n + j] = sqrt(s);
    for (i = j + 1; i < n; ++i) {
      double t = A[j * n + i];
      for (k = 0; k < j; ++k) t -= L[k * n + i] * L[k * n + j];
      L[j * n + i] = t / L[j * n + j];
    }
  }
  return 1;
}

static double trace(const double *P) {
  double t = 0;
  int i;
  for (i = 0; i < NB; ++i) t += P[i * NB + i];
  return t;
}

static long n_bad_state;
/* an update that must succeed, then the invariants of the state */
static void update_ok(struct slopesim_gravity_rls *r, const slopesim_real *q, const slopesim_real *gs,
                      const slopesim_real *tau, const slopesim_real *sd) {
  long n0 = r->n_updates;
  int st = slopesim_gravity_rls_update(r, q, gs, tau, sd);
  int ok = st == SLOPESIM_OK && r->n_updates == n0 + 1 && spd(r->P, NB) && trace(r->P) <= r->trace_max * (1 + 1e-12);
  if (!ok && ++n_bad_state <= 5)
    CHECK(0, "update %ld: status %d (%s), P SPD %d, trace %.6g of %.6g", n0, st, slopesim_status_string(st),
          spd(r->P, NB), trace(r->P), r->trace_max);
  ++n_checks;
}

static void init_ok(struct slopesim_gravity_rls *r, double p0, double lambda) {
  slopesim_real P0[NB];
  int i;
  for (i = 0; i < NB; ++i) P0[i] = (slopesim_real)p0;
  CHECK(slopesim_gravity_rls_init(r, NULL, P0, (slopesim_real)lambda) == SLOPESIM_OK, "init");
}

static slopesim_real SDR[3];

/* n holds at random postures with parameters p, noise scale `noise` (0: exact torques) */
static void run_holds(struct slopesim_gravity_rls *r, const slopesim_real *p, long n, double noise) {
  long k;
  for (k = 0; k < n; ++k) {
    slopesim_real q[3], gs[3], tau[3];
    draw_hold(q, gs);
    measure(p, q, gs, noise, tau);
    update_ok(r, q, gs, tau, SDR);
  }
}

/* ------------------------------------------------------------------ tests */
static void test_init(void) {
  struct slopesim_gravity_rls r;
  slopesim_real b0[NB] = {1, 2, 3, 4, 5, 6}, P0[NB] = {1, 2, 3, 4, 5, 6};
  int i, j;
  CHECK(slopesim_gravity_rls_init(&r, b0, P0, (slopesim_real)0.99) == SLOPESIM_OK, "init");
  for (i = 0; i < NB; ++i) {
    CHECK(r.beta[i] == (double)b0[i], "beta0[%d]", i);
    for (j = 0; j < NB; ++j) CHECK(r.P[j * NB + i] == (i == j ? (double)P0[i] : 0.0), "P0 (%d, %d)", i, j);
  }
  CHECK(r.lambda == (double)(slopesim_real)0.99 && r.trace_max == 21.0 && r.n_updates == 0, "lambda, trace_max, n");
  CHECK(slopesim_gravity_rls_init(&r, NULL, P0, 1) == SLOPESIM_OK, "init, beta0 NULL");
  for (i = 0; i < NB; ++i) CHECK(r.beta[i] == 0.0, "beta0 NULL: zeros");
}

static void test_noise_free(void) {
  static const double lambdas[2] = {1.0, 0.98};
  double bt[NB];
  int l;
  true_beta(P_TRUE, bt);
  SDR[0] = SDR[1] = SDR[2] = 1;
  for (l = 0; l < 2; ++l) {
    struct slopesim_gravity_rls r;
    double e;
    init_ok(&r, 1e6, lambdas[l]);
    run_holds(&r, P_TRUE, 2000, 0.0);
    e = rel_err(r.beta, bt, NB);
    printf("  noise-free, lambda %.2f: relative error after 2000 holds %.3g (bound %g)\n", lambdas[l], e,
           REL_NOISEFREE);
    CHECK(e <= REL_NOISEFREE, "lambda %g: error %.3g", lambdas[l], e);
    /* and the prediction at new postures */
    {
      int k;
      double ep = 0;
      for (k = 0; k < 100; ++k) {
        slopesim_real q[3], gs[3], G[3], Gp[3], Gsd[3];
        int j;
        double s = 0, d = 0;
        draw_hold(q, gs);
        measure(P_TRUE, q, gs, 0.0, G);
        CHECK(slopesim_gravity_rls_predict(&r, q, gs, Gp, Gsd) == SLOPESIM_OK, "predict");
        for (j = 0; j < 3; ++j) {
          s = fmax(s, fabs((double)G[j]));
          d = fmax(d, fabs((double)Gp[j] - (double)G[j]));
          CHECK(Gsd[j] >= 0, "G_sd >= 0");
        }
        ep = fmax(ep, d / s);
      }
      CHECK(ep <= 10 * REL_NOISEFREE, "prediction error %.3g", ep);
    }
  }
}

/* x with A x = b, A symmetric positive definite (n = NB), by Cholesky */
static void solve_spd(const double *A, const double *b, double *x) {
  double L[NB * NB], y[NB];
  int i, j, k;
  for (j = 0; j < NB; ++j) {
    double s = A[j * NB + j];
    for (k = 0; k < j; ++k) s -= L[k * NB + j] * L[k * NB + j];
    L[j * NB + j] = sqrt(s);
    for (i = j + 1; i < NB; ++i) {
      double t = A[j * NB + i];
      for (k = 0; k < j; ++k) t -= L[k * NB + i] * L[k * NB + j];
      L[j * NB + i] = t / L[j * NB + j];
    }
  }
  for (i = 0; i < NB; ++i) {
    double t = b[i];
    for (k = 0; k < i; ++k) t -= L[k * NB + i] * y[k];
    y[i] = t / L[i * NB + i];
  }
  for (i = NB - 1; i >= 0; --i) {
    double t = y[i];
    for (k = i + 1; k < NB; ++k) t -= L[i * NB + k] * x[k];
    x[i] = t / L[i * NB + i];
  }
}

/* RLS == the weighted least-squares solution with the discounted prior:
 * beta_n = (lam^n P0^-1 + sum_k lam^(n-k) Y_k' W Y_k)^-1 (lam^n P0^-1 beta0 + sum_k lam^(n-k) Y_k' W tau_k) */
static void test_batch_equivalence(void) {
  static const double lambdas[2] = {1.0, 0.95};
  int l;
  if (!IS_DOUBLE) return; /* a property of the algorithm: checked in double */
  for (l = 0; l < 2; ++l) {
    struct slopesim_gravity_rls r;
    slopesim_real b0[NB] = {50, -3, 20, 1, 4, 0.5}, P0[NB] = {1e3, 1e2, 1e3, 1e2, 1e2, 10};
    double A[NB * NB], rhs[NB], x[NB], lam = lambdas[l];
    int k, i, j, m;
    CHECK(slopesim_gravity_rls_init(&r, b0, P0, (slopesim_real)lam) == SLOPESIM_OK, "init");
    r.trace_max = 1e300; /* plain exponential forgetting */
    memset(A, 0, sizeof A);
    for (i = 0; i < NB; ++i) {
      A[i * NB + i] = 1.0 / (double)P0[i];
      rhs[i] = (double)b0[i] / (double)P0[i];
    }
    for (i = 0; i < 3; ++i) SDR[i] = (slopesim_real)SD[i];
    for (k = 0; k < 300; ++k) {
      slopesim_real q[3], gs[3], tau[3], Y[3 * NB];
      draw_hold(q, gs);
      measure(P_TRUE, q, gs, 1.0, tau);
      update_ok(&r, q, gs, tau, SDR);
      CHECK(slopesim_gravity_regressor(q, gs, Y) == SLOPESIM_OK, "Y_G");
      for (i = 0; i < NB * NB; ++i) A[i] *= lam;
      for (i = 0; i < NB; ++i) rhs[i] *= lam;
      for (m = 0; m < 3; ++m) {
        const double w = 1.0 / (SD[m] * SD[m]);
        for (i = 0; i < NB; ++i) {
          rhs[i] += w * Y[i * 3 + m] * tau[m];
          for (j = 0; j < NB; ++j) A[j * NB + i] += w * Y[i * 3 + m] * Y[j * 3 + m];
        }
      }
    }
    solve_spd(A, rhs, x);
    printf("  batch least squares, lambda %.2f: RLS - LS %.3g relative\n", lam, rel_err(r.beta, x, NB));
    CHECK(rel_err(r.beta, x, NB) <= 1e-9, "lambda %g: RLS differs from batch LS by %.3g", lam, rel_err(r.beta, x, NB));
    if (lam == 1.0) { /* and P is the inverse of the information matrix */
      double e = 0, s = 0;
      for (j = 0; j < NB; ++j) {
        double col[NB], ej[NB] = {0, 0, 0, 0, 0, 0};
        ej[j] = 1;
        solve_spd(A, ej, col);
        for (i = 0; i < NB; ++i) {
          e = fmax(e, fabs(col[i] - r.P[j * NB + i]));
          s = fmax(s, fabs(col[i]));
        }
      }
      CHECK(e <= 1e-8 * s, "P = (information)^-1: %.3g relative", e / s);
    }
  }
}

static void test_noise(void) {
  struct slopesim_gravity_rls r;
  double bt[NB], z = 0, ep = 0;
  int i, k;
  true_beta(P_TRUE, bt);
  for (i = 0; i < 3; ++i) SDR[i] = (slopesim_real)SD[i];
  init_ok(&r, 1e6, 1.0);
  run_holds(&r, P_TRUE, 3000, 1.0);
  for (i = 0; i < NB; ++i) {
    double zi = fabs(r.beta[i] - bt[i]) / sqrt(r.P[i * NB + i]);
    z = fmax(z, zi);
    CHECK(zi <= 4.0, "beta[%d] = %.6g, truth %.6g: %.2f sigma", i, r.beta[i], bt[i], zi);
  }
  for (k = 0; k < 200; ++k) { /* prediction at new postures, within its own uncertainty */
    slopesim_real q[3], gs[3], G[3], Gp[3], Gsd[3];
    int j;
    draw_hold(q, gs);
    measure(P_TRUE, q, gs, 0.0, G);
    CHECK(slopesim_gravity_rls_predict(&r, q, gs, Gp, Gsd) == SLOPESIM_OK, "predict");
    for (j = 0; j < 3; ++j) {
      double d = fabs((double)Gp[j] - (double)G[j]);
      ep = fmax(ep, d / (double)Gsd[j]);
      CHECK(d <= 4 * (double)Gsd[j] + 1e-6 * fabs((double)G[j]), "G prediction off by %.3g, sd %.3g", d,
            (double)Gsd[j]);
    }
  }
  printf("  noise sd (%g, %g, %g) N m, 3000 holds: relative error %.3g, max |error| / sd %.2f (beta), %.2f (G)\n",
         SD[0], SD[1], SD[2], rel_err(r.beta, bt, NB), z, ep);
  CHECK(rel_err(r.beta, bt, NB) <= 0.01, "relative error %.3g > 1 %%", rel_err(r.beta, bt, NB));
}

static void test_payload_step(void) {
  slopesim_real p2[SLOPESIM_NP];
  double b1[NB], b2[NB], e_forget, e_no, e_300;
  struct slopesim_gravity_rls rf, rn;
  memcpy(p2, P_TRUE, sizeof p2);
  p2[SLOPESIM_P_M3] = (slopesim_real)(P_TRUE[SLOPESIM_P_M3] + 150.0);
  true_beta(P_TRUE, b1);
  true_beta(p2, b2);
  SDR[0] = SDR[1] = SDR[2] = 1;
  init_ok(&rf, 1e6, 0.99);
  init_ok(&rn, 1e6, 1.0);
  rng = UINT64_C(777);
  run_holds(&rf, P_TRUE, 3000, 0.0);
  rng = UINT64_C(777);
  run_holds(&rn, P_TRUE, 3000, 0.0);
  CHECK(rel_err(rf.beta, b1, NB) <= REL_NOISEFREE && rel_err(rn.beta, b1, NB) <= REL_NOISEFREE, "before the step");
  rng = UINT64_C(778);
  run_holds(&rf, p2, 300, 0.0);
  e_300 = rel_err(rf.beta, b2, NB);
  run_holds(&rf, p2, 2200, 0.0);
  rng = UINT64_C(778);
  run_holds(&rn, p2, 2500, 0.0);
  e_forget = rel_err(rf.beta, b2, NB);
  e_no = rel_err(rn.beta, b2, NB);
  printf("  payload +150 kg: lambda 0.99 error %.3g after 300 holds, %.3g after 2500; lambda 1: %.3g\n", e_300,
         e_forget, e_no);
  CHECK(e_300 <= 0.05, "lambda 0.99, 300 holds after the step: error %.3g", e_300);
  CHECK(e_forget <= REL_NOISEFREE, "lambda 0.99 tracks the step: error %.3g", e_forget);
  CHECK(e_no >= 0.1, "lambda 1 cannot track the step (error %.3g)", e_no);
}

static void test_no_excitation(void) {
  struct slopesim_gravity_rls r;
  slopesim_real q[3], gs[3], tau[3], G[3], Gp[3];
  double bt[NB], tmax = 0;
  long k;
  int j, st = SLOPESIM_OK;
  true_beta(P_TRUE, bt);
  SDR[0] = SDR[1] = SDR[2] = 1;
  init_ok(&r, 1e4, 0.9);
  draw_hold(q, gs);
  measure(P_TRUE, q, gs, 0.0, tau);
  for (k = 0; k < 20000; ++k) {
    update_ok(&r, q, gs, tau, SDR);
    tmax = fmax(tmax, trace(r.P));
  }
  printf("  one posture held 20000 times, lambda 0.9: max trace(P) %.6g (cap %.6g)\n", tmax, r.trace_max);
  CHECK(tmax <= r.trace_max * (1 + 1e-12), "trace(P) %.6g above the cap %.6g", tmax, r.trace_max);
  CHECK(slopesim_gravity_rls_predict(&r, q, gs, Gp, NULL) == SLOPESIM_OK, "predict");
  measure(P_TRUE, q, gs, 0.0, G);
  for (j = 0; j < 3; ++j)
    CHECK(fabs((double)Gp[j] - (double)G[j]) <= 1e3 * REL_NOISEFREE * (fabs((double)G[0]) + fabs((double)G[1])),
          "the held posture's torque is identified [%d]: %.9g vs %.9g", j, (double)Gp[j], (double)G[j]);
  run_holds(&r, P_TRUE, 2000, 0.0); /* excitation again */
  CHECK(rel_err(r.beta, bt, NB) <= REL_NOISEFREE, "after re-excitation: error %.3g", rel_err(r.beta, bt, NB));
  /* without the cap: P grows as lambda^-n in the unmeasured directions */
  init_ok(&r, 1e4, 0.9);
  r.trace_max = 1e300;
  for (k = 0; k < 1000; ++k)
    if ((st = slopesim_gravity_rls_update(&r, q, gs, tau, NULL)) != SLOPESIM_OK) break;
  printf("  the same without the cap: trace(P) %.3g after %ld holds, then status %d (%s)\n", trace(r.P), k, st,
         slopesim_status_string(st));
  /* P grows as 0.9^-n until the update breaks down numerically: refused, P never stored non-PD */
  CHECK(trace(r.P) > 1e10 && st == SLOPESIM_E_RESULT && spd(r.P, NB), "uncapped forgetting: trace(P) %.3g, status %d",
        trace(r.P), st);
}

/* ------------------------------------------------------------------ error contract */
static int same_state(const struct slopesim_gravity_rls *a, const struct slopesim_gravity_rls *b) {
  return !memcmp(a->beta, b->beta, sizeof a->beta) && !memcmp(a->P, b->P, sizeof a->P) &&
         !memcmp(&a->lambda, &b->lambda, sizeof a->lambda) && !memcmp(&a->trace_max, &b->trace_max, sizeof a->trace_max) &&
         a->n_updates == b->n_updates;
}

static void expect_update(struct slopesim_gravity_rls *r, const slopesim_real *q, const slopesim_real *gs,
                          const slopesim_real *tau, const slopesim_real *sd, int want, const char *what) {
  struct slopesim_gravity_rls copy = *r;
  int st = slopesim_gravity_rls_update(r, q, gs, tau, sd);
  CHECK(st == want, "update %s: status %d (%s), expected %d", what, st, slopesim_status_string(st), want);
  CHECK(same_state(r, &copy), "update %s: the state changed", what);
}

static void expect_predict(const struct slopesim_gravity_rls *r, const slopesim_real *q, const slopesim_real *gs,
                           int want, const char *what) {
  struct slopesim_gravity_rls copy = *r;
  slopesim_real G[3] = {7, 7, 7}, sd[3] = {7, 7, 7};
  int st = slopesim_gravity_rls_predict(r, q, gs, G, sd), j;
  CHECK(st == want, "predict %s: status %d (%s), expected %d", what, st, slopesim_status_string(st), want);
  CHECK(same_state(r, &copy), "predict %s: the state changed", what);
  for (j = 0; j < 3; ++j)
    CHECK(want ? (isnan(G[j]) && isnan(sd[j])) : (isfinite(G[j]) && isfinite(sd[j])), "predict %s: outputs", what);
}

static void test_error_contract(void) {
  struct slopesim_gravity_rls r, bad;
  slopesim_real q[3], gs[3], tau[3], sd[3] = {1, 2, 3}, P0[NB] = {1, 1, 1, 1, 1, 1}, b0[NB] = {0, 0, 0, 0, 0, 0};
  slopesim_real vals[3], G[3];
  const slopesim_real zero_sd[] = {0, -1, (slopesim_real)-0.0, (slopesim_real)-1e-30};
  int i, e, v;
  vals[0] = (slopesim_real)NAN;
  vals[1] = (slopesim_real)INFINITY;
  vals[2] = (slopesim_real)-INFINITY;
  draw_hold(q, gs);
  measure(P_TRUE, q, gs, 0.0, tau);
  init_ok(&r, 1e4, 0.99);
  for (i = 0; i < 5; ++i) update_ok(&r, q, gs, tau, sd);
  /* NULL: update */
  expect_update(&r, NULL, gs, tau, sd, SLOPESIM_E_NULL, "q NULL");
  expect_update(&r, q, NULL, tau, sd, SLOPESIM_E_NULL, "g_s NULL");
  expect_update(&r, q, gs, NULL, sd, SLOPESIM_E_NULL, "tau NULL");
  CHECK(slopesim_gravity_rls_update(NULL, q, gs, tau, sd) == SLOPESIM_E_NULL, "update rls NULL");
  {
    slopesim_real qn[3];
    memcpy(qn, q, sizeof qn);
    qn[1] = (slopesim_real)NAN;
    expect_update(&r, qn, gs, NULL, sd, SLOPESIM_E_NULL, "tau NULL, q NaN (NULL first)");
  }
  /* sd NULL: unit weights, valid */
  update_ok(&r, q, gs, tau, NULL);
  /* non-finite: every element of every input */
  for (v = 0; v < 3; ++v)
    for (e = 0; e < 3; ++e) {
      slopesim_real x[3];
      memcpy(x, q, sizeof x);
      x[e] = vals[v];
      expect_update(&r, x, gs, tau, sd, SLOPESIM_E_NONFINITE, "q non-finite");
      expect_predict(&r, x, gs, SLOPESIM_E_NONFINITE, "q non-finite");
      memcpy(x, gs, sizeof x);
      x[e] = vals[v];
      expect_update(&r, q, x, tau, sd, SLOPESIM_E_NONFINITE, "g_s non-finite");
      expect_predict(&r, q, x, SLOPESIM_E_NONFINITE, "g_s non-finite");
      memcpy(x, tau, sizeof x);
      x[e] = vals[v];
      expect_update(&r, q, gs, x, sd, SLOPESIM_E_NONFINITE, "tau non-finite");
      memcpy(x, sd, sizeof x);
      x[e] = vals[v];
      expect_update(&r, q, gs, tau, x, SLOPESIM_E_NONFINITE, "sd non-finite");
      x[(e + 1) % 3] = 0; /* non-finite before out of range */
      expect_update(&r, q, gs, tau, x, SLOPESIM_E_NONFINITE, "sd non-finite and 0");
    }
  /* non-positive sd */
  for (i = 0; i < (int)(sizeof zero_sd / sizeof zero_sd[0]); ++i)
    for (e = 0; e < 3; ++e) {
      slopesim_real x[3];
      memcpy(x, sd, sizeof x);
      x[e] = zero_sd[i];
      expect_update(&r, q, gs, tau, x, SLOPESIM_E_ARG, "sd <= 0");
    }
  /* a corrupt state: non-finite entries, lambda and trace_max out of range */
  for (i = 0; i < NB + NB * NB + 2; ++i) {
    bad = r;
    if (i < NB) bad.beta[i] = (double)NAN;
    else if (i < NB + NB * NB) bad.P[i - NB] = (double)INFINITY;
    else if (i == NB + NB * NB) bad.lambda = (double)NAN;
    else bad.trace_max = (double)INFINITY;
    expect_update(&bad, q, gs, tau, sd, SLOPESIM_E_NONFINITE, "state non-finite");
    expect_predict(&bad, q, gs, SLOPESIM_E_NONFINITE, "state non-finite");
  }
  {
    static const double bad_lambda[] = {0.0, -0.5, 1.0000001, 2.0, -0.0};
    for (i = 0; i < (int)(sizeof bad_lambda / sizeof bad_lambda[0]); ++i) {
      bad = r;
      bad.lambda = bad_lambda[i];
      expect_update(&bad, q, gs, tau, sd, SLOPESIM_E_ARG, "lambda out of range");
      expect_predict(&bad, q, gs, SLOPESIM_E_ARG, "lambda out of range");
    }
    bad = r;
    bad.trace_max = 0;
    expect_update(&bad, q, gs, tau, sd, SLOPESIM_E_ARG, "trace_max = 0");
    bad.trace_max = -1;
    expect_update(&bad, q, gs, tau, sd, SLOPESIM_E_ARG, "trace_max < 0");
    bad = r;
    bad.n_updates = -1;
    expect_update(&bad, q, gs, tau, sd, SLOPESIM_E_ARG, "n_updates < 0");
    bad = r; /* a P that is not positive definite: refused (E_RESULT), never stored */
    memset(bad.P, 0, sizeof bad.P);
    bad.P[0] = 1;
    bad.P[1] = bad.P[NB] = 2; /* [[1, 2], [2, 0]]: indefinite */
    expect_update(&bad, q, gs, tau, sd, SLOPESIM_E_RESULT, "indefinite P");
  }
  /* E_RESULT: overflow of the regressor (g_s near DBL_MAX), of the whitening (a tiny sd) */
  if (IS_DOUBLE) {
    slopesim_real gh[3] = {(slopesim_real)DBL_MAX, 0, (slopesim_real)DBL_MAX}, sh[3] = {1e-300, 1, 1};
    slopesim_real th[3] = {(slopesim_real)DBL_MAX, 0, 0}, qq[3] = {0.7, 0.1, 0.2};
    expect_update(&r, qq, gh, tau, sd, SLOPESIM_E_RESULT, "g_s overflow");
    expect_predict(&r, qq, gh, SLOPESIM_E_RESULT, "g_s overflow");
    expect_update(&r, q, gs, th, sh, SLOPESIM_E_RESULT, "tiny sd, huge tau");
    sh[0] = (slopesim_real)4.9406564584124654e-324;
    expect_update(&r, q, gs, tau, sh, SLOPESIM_E_RESULT, "subnormal sd");
  }
  /* predict: NULL pointers (G_sd is optional) */
  expect_predict(&r, q, gs, SLOPESIM_OK, "valid");
  CHECK(slopesim_gravity_rls_predict(&r, q, gs, G, NULL) == SLOPESIM_OK, "predict G_sd NULL");
  CHECK(slopesim_gravity_rls_predict(&r, q, gs, NULL, NULL) == SLOPESIM_E_NULL, "predict G NULL");
  {
    slopesim_real Gsd[3] = {7, 7, 7};
    CHECK(slopesim_gravity_rls_predict(NULL, q, gs, G, Gsd) == SLOPESIM_E_NULL && isnan(G[0]) && isnan(Gsd[2]),
          "predict rls NULL: outputs NaN");
    CHECK(slopesim_gravity_rls_predict(&r, NULL, gs, G, Gsd) == SLOPESIM_E_NULL && isnan(G[1]), "predict q NULL");
    CHECK(slopesim_gravity_rls_predict(&r, q, NULL, G, Gsd) == SLOPESIM_E_NULL && isnan(G[2]), "predict g_s NULL");
    CHECK(slopesim_gravity_rls_predict(&r, q, gs, NULL, Gsd) == SLOPESIM_E_NULL && isnan(Gsd[0]), "predict G NULL");
  }
  /* init: NULL, non-finite, out of range; the state becomes invalid */
  CHECK(slopesim_gravity_rls_init(NULL, b0, P0, 1) == SLOPESIM_E_NULL, "init rls NULL");
  bad = r;
  CHECK(slopesim_gravity_rls_init(&bad, b0, NULL, 1) == SLOPESIM_E_NULL, "init P0 NULL");
  CHECK(isnan(bad.beta[0]) && isnan(bad.P[7]) && isnan(bad.lambda), "init error: state NaN");
  expect_update(&bad, q, gs, tau, sd, SLOPESIM_E_NONFINITE, "after a failed init");
  expect_predict(&bad, q, gs, SLOPESIM_E_NONFINITE, "after a failed init");
  for (v = 0; v < 3; ++v)
    for (e = 0; e < NB; ++e) {
      slopesim_real x[NB];
      memcpy(x, b0, sizeof x);
      x[e] = vals[v];
      CHECK(slopesim_gravity_rls_init(&bad, x, P0, 1) == SLOPESIM_E_NONFINITE, "init beta0 non-finite");
      memcpy(x, P0, sizeof x);
      x[e] = vals[v];
      CHECK(slopesim_gravity_rls_init(&bad, b0, x, 1) == SLOPESIM_E_NONFINITE, "init P0 non-finite");
      x[(e + 1) % NB] = -1;
      CHECK(slopesim_gravity_rls_init(&bad, b0, x, 1) == SLOPESIM_E_NONFINITE, "init P0 non-finite and < 0");
      memcpy(x, P0, sizeof x);
      x[e] = zero_sd[e % 4];
      CHECK(slopesim_gravity_rls_init(&bad, b0, x, 1) == SLOPESIM_E_ARG, "init P0 <= 0");
      CHECK(isnan(bad.P[0]), "init error: P NaN");
    }
  CHECK(slopesim_gravity_rls_init(&bad, b0, P0, vals[0]) == SLOPESIM_E_NONFINITE, "init lambda NaN");
  CHECK(slopesim_gravity_rls_init(&bad, b0, P0, 0) == SLOPESIM_E_ARG, "init lambda 0");
  CHECK(slopesim_gravity_rls_init(&bad, b0, P0, (slopesim_real)1.5) == SLOPESIM_E_ARG, "init lambda 1.5");
  CHECK(slopesim_gravity_rls_init(&bad, b0, P0, -1) == SLOPESIM_E_ARG, "init lambda -1");
  CHECK(slopesim_gravity_rls_init(&bad, b0, P0, 1) == SLOPESIM_OK, "init lambda 1");
  if (IS_DOUBLE) {
    slopesim_real big[NB];
    for (e = 0; e < NB; ++e) big[e] = (slopesim_real)DBL_MAX;
    CHECK(slopesim_gravity_rls_init(&bad, b0, big, 1) == SLOPESIM_E_ARG, "init trace(P0) overflows");
  }
  /* n_updates saturates */
  bad = r;
  bad.n_updates = LONG_MAX;
  CHECK(slopesim_gravity_rls_update(&bad, q, gs, tau, sd) == SLOPESIM_OK && bad.n_updates == LONG_MAX,
        "n_updates saturates at LONG_MAX");
}

/* Two states interleaved == each alone (bitwise): no hidden state. */
static void test_reentrant(void) {
  struct slopesim_gravity_rls a, b, a1, b1;
  slopesim_real q[40][3], gs[40][3], ta[40][3], tb[40][3], p2[SLOPESIM_NP];
  int k;
  memcpy(p2, P_TRUE, sizeof p2);
  p2[SLOPESIM_P_M3] = 90;
  for (k = 0; k < 40; ++k) {
    draw_hold(q[k], gs[k]);
    measure(P_TRUE, q[k], gs[k], 1.0, ta[k]);
    measure(p2, q[k], gs[k], 1.0, tb[k]);
  }
  init_ok(&a, 1e4, 0.97);
  init_ok(&b, 1e5, 1.0);
  a1 = a;
  b1 = b;
  for (k = 0; k < 40; ++k) {
    update_ok(&a, q[k], gs[k], ta[k], NULL);
    update_ok(&b, q[k], gs[k], tb[k], NULL);
  }
  for (k = 0; k < 40; ++k) update_ok(&a1, q[k], gs[k], ta[k], NULL);
  for (k = 0; k < 40; ++k) update_ok(&b1, q[k], gs[k], tb[k], NULL);
  CHECK(same_state(&a, &a1) && same_state(&b, &b1), "interleaved states differ from separate runs");
}

static const struct { const char *name; void (*fn)(void); } tests[] = {
  {"init", test_init},
  {"noise_free", test_noise_free},
  {"batch_equivalence", test_batch_equivalence},
  {"noise", test_noise},
  {"payload_step", test_payload_step},
  {"no_excitation", test_no_excitation},
  {"error_contract", test_error_contract},
  {"reentrant", test_reentrant},
};

int main(void) {
  size_t t;
  int n_tests_failed = 0;
  printf("test_rls: %s build\n", IS_DOUBLE ? "double" : "float");
  if (slopesim_real_size() != (int)sizeof(slopesim_real)) {
    printf("FAIL: slopesim_real_size() %d, sizeof(slopesim_real) %d\n", slopesim_real_size(), (int)sizeof(slopesim_real));
    return 1;
  }
  for (t = 0; t < sizeof tests / sizeof tests[0]; ++t) {
    int before = n_failed, checks = n_checks;
    test_name = tests[t].name;
    tests[t].fn();
    if (n_failed > before) ++n_tests_failed;
    printf("%-4s %-22s %6d checks\n", n_failed > before ? "FAIL" : "ok", tests[t].name, n_checks - checks);
  }
  printf("test_rls: %d tests, %d checks, %d failed (%d tests)\n", (int)(sizeof tests / sizeof tests[0]), n_checks,
         n_failed, n_tests_failed);
  return n_failed ? 1 : 0;
}
