/* test_rls.c -- unit tests of the online gravity identification (slopesim_gravity_rls_*,
 * slopesim/csrc/api/slopesim_rls.c), in the three precisions of the library:
 *
 *   double      (default)                                  double kernels, double RLS state
 *   float       -DSLOPESIM_REAL=float -Dcasadi_real=float  float kernels, float state (no double)
 *   float + double state   ... -DSLOPESIM_RLS_REAL=double   float kernels, double state
 *
 *   make c-test   (double: plain -O2, ASan+UBSan, valgrind, clang; both float builds)
 *   cc -std=c99 -Islopesim/csrc/api -Igenerated -Itests/c tests/c/test_rls.c [library .c files] -lm
 *   test_rls [N]: N holds in the long run against batch least squares (default 100000; >= 10)
 *
 * Simulated static holds: postures uniform within the joint limits, on a slope (pitch 12 deg,
 * roll -7 deg, swings spread), the "measured" torques tau = slopesim_gravity_torque(q, p, g_s)
 * (the model's own G, not the regressor the filter uses) plus seeded Gaussian noise (splitmix64,
 * Box-Muller).  The truth: beta_G of slopesim_inertial_parameters(p) at MXR_k, MZR_k, for a
 * parameter set with bent links (cn != 0).  Errors are norm-wise: max_i |b_i - t_i| / max_i |t_i|.
 * The references (truth, batch least squares) are computed here in double in every build, from
 * the same rounded inputs the library gets.
 *
 * Tolerances depend on the build (TOL(double, float + double state, float)), each a few times
 * the value measured with gcc 12 and clang 14 on x86-64 (-O2, and -O1 with ASan+UBSan; the same
 * bits) and arm-none-eabi-gcc 12 on Cortex-M4F and M7 (QEMU); the double build keeps the old ones.
 * A float state's P is right to about FLT_EPSILON cond(P): it needs a prior that is not diffuse
 * against one hold, kappa1 = P0 lambda_max(Y_G' W^2 Y_G) <= ~1e5, and cond(P) <= ~1e6
 * (slopesim.h).  So its runs of the tests that start from a diffuse prior use a P0 within that
 * (P0_FOR below); diffuse_prior, poor_excitation and no_excitation measure what happens beyond.
 *
 *  - convergence without noise: lambda = 1 (prior P0 = 1e6 (kg m)^2, float state 1e2: its pull
 *    is ~1e-12 / 1e-8) and lambda = 0.98 (the prior is forgotten) to REL_NOISEFREE (1e-9; float
 *    kernels 1e-6; float state 1e-5: it stops improving at ~3e-6);
 *  - the same estimate as weighted batch least squares with the exponentially discounted prior
 *    (normal equations solved here), lambda = 1 and 0.95 (trace cap lifted), 300 holds, to 1e-9
 *    (float state 1e-6), and lambda = 1 over 10 ... 1e5 noisy holds (P0 1e4, sd 40, 20, 4 N m):
 *    beta against the LS solution, relative and in units of its standard deviation (float state
 *    at 1e5: 0.09), P against (information)^-1;
 *  - with noise (sd 40, 20, 4 N m): every parameter within 4 sqrt(P_ii) of the truth (P is the
 *    covariance for lambda = 1), and G predicted at new postures within 4 G_sd + 1e-6 |G|;
 *  - the noise scale: sd and P0 scaled by 2^+-30 give bitwise the same beta and P scaled by
 *    exactly 2^+-60 (the update is scale-invariant), by 1e+-3 the same to rounding;
 *  - forgetting tracks a step in the payload (m3 + 150 kg at update 3000): lambda = 0.99 settles
 *    to REL_NOISEFREE within 2500 holds, lambda = 1 stays off by more than 10 %;
 *  - a diffuse prior (P0 = 1e2 ... 1e6, unit sd: kappa1 = 4.6e4 ... 4.6e8), 20 x the first 30
 *    holds: refused updates, accepted P that are not positive definite, P against
 *    (information)^-1 (float state: 4e-4, 1.5e-2, 8e-2; 0, 0-1, 78-134 refused);
 *  - poor excitation (5000 holds within +-3, 0.1, 0.01 deg of one posture, lambda 0.99, noise):
 *    trace(P) reaches the cap, cond(P) grows to 1e9; G at the held posture within 4 G_sd; then
 *    2000 varied holds converge again;
 *  - no excitation (one posture held 20000 times, lambda = 0.9): trace(P) stays <= trace_max,
 *    P stays PD, beta finite, the held posture's torque is identified, and new postures then
 *    converge again; without the cap P grows as 0.9^-n until an update breaks down numerically
 *    (trace(P) ~ 1e13 after ~200 holds in double: refused with E_RESULT, the stored P still PD);
 *    a float state refuses the held posture's updates from the ~5th on (cond(P) > 1e7), and
 *    without the cap breaks down within a few holds;
 *  - after EVERY accepted update (outside diffuse_prior and poor_excitation's float runs): P
 *    exactly symmetric, positive definite (a Cholesky here, in double), trace(P) <= trace_max
 *    (1 + 1e-12; float state 1 + 8 FLT_EPSILON), n_updates counted; every refused update
 *    returns E_RESULT and leaves the state bitwise unchanged;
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
#define RLS_DOUBLE (sizeof(slopesim_rls_real) == sizeof(double))
/* the build, the index into the tolerance tables: 0 double, 1 float + double state, 2 float state */
#define BUILD (RLS_DOUBLE ? (IS_DOUBLE ? 0 : 1) : 2)
#define TOL(d, fd, f) (BUILD == 0 ? (d) : BUILD == 1 ? (fd) : (f))
/* a prior variance for a test that wants a diffuse one: a float state needs kappa1 <= ~1e5 */
#define P0_FOR(p_double, p_float) (RLS_DOUBLE ? (p_double) : (p_float))
/* noise-free convergence: the double build to 1e-9; the float kernels limit the others (rounding of
 * ~1e-7 of each torque; measured 4e-9 with a double state); a float state stops improving once
 * K e falls below half an ulp of beta (measured 2.8e-6, lambda 1) */
#define REL_NOISEFREE TOL(1e-9, 1e-6, 1e-5)
/* trace(P) <= trace_max (1 + this): the trace is summed in the state's precision */
#define TRACE_TOL TOL(1e-12, 1e-12, 8 * (double)FLT_EPSILON)
/* the largest finite input, the smallest subnormal one */
#define REAL_MAX ((slopesim_real)(IS_DOUBLE ? DBL_MAX : (double)FLT_MAX))
#define REAL_TRUE_MIN ((slopesim_real)(IS_DOUBLE ? 4.9406564584124654e-324 : 1.40129846e-45))

static int n_checks, n_failed;
static const char *test_name = "";
static long n_long = 100000; /* holds of test_batch_long (argv[1]) */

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

/* E20 with bent links: cn = (0.12, -0.04, 0.05) m (rounded to float in a float build) */
#define R(x) ((slopesim_real)(x))
static const slopesim_real P_TRUE[SLOPESIM_NP] = {R(119.285), R(51.29), R(15.0),  R(0.729), R(0.476), R(0.319),
                                                  R(1.62),    R(1.19),  R(0.638), R(26.09), R(6.05),  R(0.51),
                                                  R(0.746),   R(0.551), R(0.12),  R(-0.04), R(0.05)};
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

/* a posture within the joint limits and the gravity of a slope (swing spread over +-90 deg);
 * spread >= 0: within +-spread deg of HELD_Q instead, at a swing within +-spread deg of 0 */
static const double HELD_Q[3] = {20 * DEG, -40 * DEG, -30 * DEG};
static void draw_hold_near(slopesim_real q[3], slopesim_real g_s[3], double spread) {
  static const double lo[3] = {-20, -100, -120}, hi[3] = {60, 50, 60};
  double swing;
  int j;
  for (j = 0; j < 3; ++j)
    q[j] = (slopesim_real)(spread < 0 ? uni(lo[j], hi[j]) * DEG : HELD_Q[j] + uni(-spread, spread) * DEG);
  swing = spread < 0 ? uni(-PI / 2, PI / 2) : uni(-spread, spread) * DEG;
  if (slopesim_gravity_swing_from_pitch_roll((slopesim_real)(12 * DEG), (slopesim_real)(-7 * DEG),
                                             (slopesim_real)swing, (slopesim_real)9.81, g_s)) {
    printf("FATAL: g_s failed\n");
    exit(1);
  }
}
static void draw_hold(slopesim_real q[3], slopesim_real g_s[3]) { draw_hold_near(q, g_s, -1); }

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

/* ------------------------------------------------------------------ the state, read in double */
static void to_double(const slopesim_rls_real *x, double *y, int n) {
  int i;
  for (i = 0; i < n; ++i) y[i] = (double)x[i];
}

static double rel_err(const double *b, const double *t, int n) {
  double e = 0, s = 0;
  int i;
  for (i = 0; i < n; ++i) {
    s = fmax(s, fabs(t[i]));
    if (!(fabs(b[i] - t[i]) <= e)) e = fabs(b[i] - t[i]);
  }
  return e != e ? HUGE_VAL : e / s;
}

/* the estimate's error against t[NB] */
static double beta_err(const struct slopesim_gravity_rls *r, const double *t) {
  double b[NB];
  to_double(r->beta, b, NB);
  return rel_err(b, t, NB);
}

/* 1 if A (n x n, column-major) is symmetric positive definite: bitwise symmetric, Cholesky (in
 * double: exact for a float P up to the last bits of its smallest eigenvalues) */
static int spd_d(const double *A, int n) {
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
static int spd(const slopesim_rls_real *P) {
  double A[NB * NB];
  to_double(P, A, NB * NB);
  return spd_d(A, NB);
}

static double trace(const slopesim_rls_real *P) {
  double t = 0;
  int i;
  for (i = 0; i < NB; ++i) t += (double)P[i * NB + i];
  return t;
}

static int same_state(const struct slopesim_gravity_rls *a, const struct slopesim_gravity_rls *b) {
  return !memcmp(a->beta, b->beta, sizeof a->beta) && !memcmp(a->P, b->P, sizeof a->P) &&
         !memcmp(&a->lambda, &b->lambda, sizeof a->lambda) && !memcmp(&a->trace_max, &b->trace_max, sizeof a->trace_max) &&
         a->n_updates == b->n_updates;
}

static long n_bad_state;
/* an update that must succeed, then the invariants of the state */
static void update_ok(struct slopesim_gravity_rls *r, const slopesim_real *q, const slopesim_real *gs,
                      const slopesim_real *tau, const slopesim_real *sd) {
  long n0 = r->n_updates;
  int st = slopesim_gravity_rls_update(r, q, gs, tau, sd);
  int ok = st == SLOPESIM_OK && r->n_updates == n0 + 1 && spd(r->P) &&
           trace(r->P) <= (double)r->trace_max * (1 + TRACE_TOL);
  if (!ok && ++n_bad_state <= 5)
    CHECK(0, "update %ld: status %d (%s), P SPD %d, trace %.6g of %.6g", n0, st, slopesim_status_string(st),
          spd(r->P), trace(r->P), (double)r->trace_max);
  ++n_checks;
}

/* an update that may be refused (beyond a float state's range): the contract either way;
 * counts the refusals and the accepted P that are not positive definite */
struct tally { long refused, not_pd; };
static void update_any(struct slopesim_gravity_rls *r, const slopesim_real *q, const slopesim_real *gs,
                       const slopesim_real *tau, const slopesim_real *sd, struct tally *t) {
  struct slopesim_gravity_rls copy = *r;
  int st = slopesim_gravity_rls_update(r, q, gs, tau, sd), ok;
  if (st == SLOPESIM_OK) {
    double A[NB * NB];
    int i, j, sym = 1;
    to_double(r->P, A, NB * NB);
    for (i = 0; i < NB; ++i)
      for (j = 0; j < i; ++j) sym &= A[j * NB + i] == A[i * NB + j];
    if (!spd_d(A, NB)) ++t->not_pd;
    ok = sym && r->n_updates == copy.n_updates + 1 && trace(r->P) <= (double)r->trace_max * (1 + TRACE_TOL);
  } else {
    ++t->refused;
    ok = st == SLOPESIM_E_RESULT && same_state(r, &copy);
  }
  if (!ok && ++n_bad_state <= 5)
    CHECK(0, "update %ld: status %d (%s), trace %.6g of %.6g, state %s", copy.n_updates, st,
          slopesim_status_string(st), trace(r->P), (double)r->trace_max,
          same_state(r, &copy) ? "unchanged" : "changed");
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

/* ------------------------------------------------------------------ batch least squares, in double */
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

/* the normal equations of weighted least squares with the exponentially discounted prior:
 * A = lam^n P0^-1 + sum_k lam^(n-k) Y_k' W Y_k, rhs = lam^n P0^-1 beta0 + sum_k lam^(n-k) Y_k' W tau_k */
struct batch { double A[NB * NB], rhs[NB]; };
static void batch_init(struct batch *l, const slopesim_real *b0, const slopesim_real *P0) {
  int i;
  memset(l, 0, sizeof *l);
  for (i = 0; i < NB; ++i) {
    l->A[i * NB + i] = 1.0 / (double)P0[i];
    l->rhs[i] = (b0 ? (double)b0[i] : 0.0) / (double)P0[i];
  }
}
/* one hold, weights 1 / sd^2 (sd NULL: 1), discount lam (the state's lambda) */
static void batch_add(struct batch *l, const slopesim_real *q, const slopesim_real *gs, const slopesim_real *tau,
                      const double *sd, double lam) {
  slopesim_real Y[3 * NB];
  int i, j, m;
  CHECK(slopesim_gravity_regressor(q, gs, Y) == SLOPESIM_OK, "Y_G");
  for (i = 0; i < NB * NB; ++i) l->A[i] *= lam;
  for (i = 0; i < NB; ++i) l->rhs[i] *= lam;
  for (m = 0; m < 3; ++m) {
    const double w = sd ? 1.0 / (sd[m] * sd[m]) : 1.0;
    for (i = 0; i < NB; ++i) {
      l->rhs[i] += w * (double)Y[i * 3 + m] * (double)tau[m];
      for (j = 0; j < NB; ++j) l->A[j * NB + i] += w * (double)Y[i * 3 + m] * (double)Y[j * 3 + m];
    }
  }
}
/* the state against the batch solution: beta relative (out[0]) and in units of the solution's
 * standard deviation (out[1]), P against A^-1 relative to its largest entry (out[2]) */
static void batch_compare(const struct slopesim_gravity_rls *r, const struct batch *l, double x[NB], double out[3]) {
  double Pinv[NB * NB], b[NB], e = 0, s = 0, z = 0;
  int i, j;
  solve_spd(l->A, l->rhs, x);
  for (j = 0; j < NB; ++j) {
    double ej[NB] = {0, 0, 0, 0, 0, 0};
    ej[j] = 1;
    solve_spd(l->A, ej, Pinv + j * NB);
  }
  to_double(r->beta, b, NB);
  for (i = 0; i < NB; ++i) z = fmax(z, fabs(b[i] - x[i]) / sqrt(Pinv[i * NB + i]));
  for (i = 0; i < NB * NB; ++i) {
    e = fmax(e, fabs((double)r->P[i] - Pinv[i]));
    s = fmax(s, fabs(Pinv[i]));
  }
  out[0] = rel_err(b, x, NB);
  out[1] = z;
  out[2] = e / s;
}

/* ------------------------------------------------------------------ tests */
static void test_init(void) {
  struct slopesim_gravity_rls r;
  slopesim_real b0[NB] = {1, 2, 3, 4, 5, 6}, P0[NB] = {1, 2, 3, 4, 5, 6};
  int i, j;
  CHECK(slopesim_rls_real_size() == (int)sizeof(slopesim_rls_real) &&
            slopesim_rls_real_size() == (sizeof(r.P[0]) == 8 ? 8 : 4),
        "slopesim_rls_real_size() = %d, this file's slopesim_rls_real: %d", slopesim_rls_real_size(),
        (int)sizeof(slopesim_rls_real));
  CHECK(slopesim_gravity_rls_init(&r, b0, P0, (slopesim_real)0.99) == SLOPESIM_OK, "init");
  for (i = 0; i < NB; ++i) {
    CHECK(r.beta[i] == (slopesim_rls_real)b0[i], "beta0[%d]", i);
    for (j = 0; j < NB; ++j)
      CHECK(r.P[j * NB + i] == (i == j ? (slopesim_rls_real)P0[i] : (slopesim_rls_real)0), "P0 (%d, %d)", i, j);
  }
  CHECK(r.lambda == (slopesim_rls_real)(slopesim_real)0.99 && (double)r.trace_max == 21.0 && r.n_updates == 0,
        "lambda, trace_max, n");
  CHECK(slopesim_gravity_rls_init(&r, NULL, P0, 1) == SLOPESIM_OK, "init, beta0 NULL");
  for (i = 0; i < NB; ++i) CHECK(r.beta[i] == (slopesim_rls_real)0, "beta0 NULL: zeros");
  CHECK(sizeof r.beta[0] == sizeof(slopesim_rls_real) && sizeof r.lambda == sizeof(slopesim_rls_real), "field types");
}

static void test_noise_free(void) {
  static const double lambdas[2] = {1.0, 0.98};
  const double p0 = P0_FOR(1e6, 1e2);
  double bt[NB];
  int l;
  true_beta(P_TRUE, bt);
  SDR[0] = SDR[1] = SDR[2] = 1;
  for (l = 0; l < 2; ++l) {
    struct slopesim_gravity_rls r;
    double e;
    init_ok(&r, p0, lambdas[l]);
    run_holds(&r, P_TRUE, 2000, 0.0);
    e = beta_err(&r, bt);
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
      printf("  ... prediction at 100 new postures: relative error %.3g (bound %g)\n", ep, 10 * REL_NOISEFREE);
      CHECK(ep <= 10 * REL_NOISEFREE, "prediction error %.3g", ep);
    }
  }
}

/* RLS == the weighted least-squares solution with the discounted prior:
 * beta_n = (lam^n P0^-1 + sum_k lam^(n-k) Y_k' W Y_k)^-1 (lam^n P0^-1 beta0 + sum_k lam^(n-k) Y_k' W tau_k)
 * (kappa1 ~ 6e3: within a float state's range) */
static void test_batch_equivalence(void) {
  static const double lambdas[2] = {1.0, 0.95};
  /* float state measured: 2.9e-7, 9.7e-8 (beta), 2.9e-6 (P) */
  const double tol_beta = TOL(1e-9, 1e-9, 1e-6), tol_P = TOL(1e-8, 1e-8, 1e-5);
  int l;
  for (l = 0; l < 2; ++l) {
    struct slopesim_gravity_rls r;
    struct batch ls;
    slopesim_real b0[NB] = {50, -3, 20, 1, 4, 0.5}, P0[NB] = {1e3, 1e2, 1e3, 1e2, 1e2, 10};
    double x[NB], cmp[3];
    int k, i;
    CHECK(slopesim_gravity_rls_init(&r, b0, P0, (slopesim_real)lambdas[l]) == SLOPESIM_OK, "init");
    r.trace_max = (slopesim_rls_real)(RLS_DOUBLE ? 1e300 : 1e38); /* plain exponential forgetting */
    batch_init(&ls, b0, P0);
    for (i = 0; i < 3; ++i) SDR[i] = (slopesim_real)SD[i];
    for (k = 0; k < 300; ++k) {
      slopesim_real q[3], gs[3], tau[3];
      draw_hold(q, gs);
      measure(P_TRUE, q, gs, 1.0, tau);
      update_ok(&r, q, gs, tau, SDR);
      batch_add(&ls, q, gs, tau, SD, (double)r.lambda); /* lambda as the state holds it (float: rounded) */
    }
    batch_compare(&r, &ls, x, cmp);
    printf("  batch least squares, lambda %.2f: RLS - LS %.3g relative (%.3g sd), P %.3g relative\n", lambdas[l],
           cmp[0], cmp[1], cmp[2]);
    CHECK(cmp[0] <= tol_beta, "lambda %g: RLS differs from batch LS by %.3g", lambdas[l], cmp[0]);
    if (lambdas[l] == 1.0) /* and P is the inverse of the information matrix */
      CHECK(cmp[2] <= tol_P, "P = (information)^-1: %.3g relative", cmp[2]);
  }
}

/* lambda = 1 over many noisy holds (P0 1e4, sd 40, 20, 4 N m: kappa1 ~ 6e4): does the estimate keep
 * improving as P shrinks ~1/N?  lambda = 1 never forgets the rounding either: in a float state it
 * accumulates, while the statistical error falls as 1/sqrt(N).  Measured (float state): RLS - LS
 * 0.0002, 0.003, 0.09, 0.35, 0.40 sd_LS at 1e3, 1e4, 1e5, 1e6, 3e6 holds, P off by 1.6e-4, 3.5e-3,
 * 2.9e-2 from 1e5 on: beyond ~1e6 holds the estimate stops improving (error 2.2e-5 at 1e6, where
 * LS has 1.2e-5).  `test_rls 3000000` runs the last two checkpoints too. */
static void test_batch_long(void) {
  const uint64_t rng_saved = rng; /* the other tests see the same stream as without this one */
  static const long at[7] = {10, 100, 1000, 10000, 100000, 1000000, 3000000};
  /* bounds per checkpoint: beta relative, beta in sd_LS, P relative (measured x ~3) */
  static const double tol[3][3][7] = {
    {{2e-14, 1e-14, 2e-14, 5e-14, 2e-13, 3e-13, 3e-13},
     {2e-12, 2e-12, 5e-12, 1e-10, 1e-9, 1e-8, 2e-8},
     {1e-12, 2e-13, 3e-14, 1e-13, 3e-13, 1e-12, 1.5e-11}},
    {{2e-14, 1e-14, 2e-14, 2e-13, 3e-13, 3e-12, 5e-12},
     {2e-12, 2e-12, 2e-11, 3e-10, 2e-9, 1e-7, 3e-7},
     {1e-12, 2e-13, 3e-14, 2e-13, 5e-13, 2e-12, 1e-11}},
    {{1.5e-6, 1e-6, 1e-6, 4e-6, 1.5e-5, 3e-5, 2e-5},
     {1e-3, 3e-4, 1e-3, 1e-2, 0.3, 1.0, 1.2},
     {1e-4, 1.5e-5, 1.5e-5, 1.5e-5, 5e-4, 1e-2, 0.1}}};
  struct slopesim_gravity_rls r;
  struct batch ls;
  slopesim_real P0[NB];
  double bt[NB], x[NB], cmp[3];
  long k = 0;
  int c, i;
  true_beta(P_TRUE, bt);
  for (i = 0; i < NB; ++i) P0[i] = (slopesim_real)1e4;
  for (i = 0; i < 3; ++i) SDR[i] = (slopesim_real)SD[i];
  CHECK(slopesim_gravity_rls_init(&r, NULL, P0, 1) == SLOPESIM_OK, "init");
  batch_init(&ls, NULL, P0);
  rng = UINT64_C(4242);
  for (c = 0; c < 7 && at[c] <= n_long; ++c) {
    for (; k < at[c]; ++k) {
      slopesim_real q[3], gs[3], tau[3];
      draw_hold(q, gs);
      measure(P_TRUE, q, gs, 1.0, tau);
      update_ok(&r, q, gs, tau, SDR);
      batch_add(&ls, q, gs, tau, SD, 1.0);
    }
    batch_compare(&r, &ls, x, cmp);
    printf("  lambda 1, %6ld noisy holds: RLS - LS %.3g relative (%.3g sd_LS), P %.3g; error %.3g (LS %.3g)\n",
           at[c], cmp[0], cmp[1], cmp[2], beta_err(&r, bt), rel_err(x, bt, NB));
    CHECK(cmp[0] <= tol[BUILD][0][c], "%ld holds: RLS - LS %.3g relative", at[c], cmp[0]);
    CHECK(cmp[1] <= tol[BUILD][1][c], "%ld holds: RLS - LS %.3g sd_LS", at[c], cmp[1]);
    CHECK(cmp[2] <= tol[BUILD][2][c], "%ld holds: P against (information)^-1 %.3g relative", at[c], cmp[2]);
  }
  rng = rng_saved;
}

static void test_noise(void) {
  struct slopesim_gravity_rls r;
  double bt[NB], z = 0, ep = 0;
  int i, k;
  true_beta(P_TRUE, bt);
  for (i = 0; i < 3; ++i) SDR[i] = (slopesim_real)SD[i];
  init_ok(&r, P0_FOR(1e6, 1e4), 1.0);
  run_holds(&r, P_TRUE, 3000, 1.0);
  for (i = 0; i < NB; ++i) {
    double zi = fabs((double)r.beta[i] - bt[i]) / sqrt((double)r.P[i * NB + i]);
    z = fmax(z, zi);
    CHECK(zi <= 4.0, "beta[%d] = %.6g, truth %.6g: %.2f sigma", i, (double)r.beta[i], bt[i], zi);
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
         SD[0], SD[1], SD[2], beta_err(&r, bt), z, ep);
  CHECK(beta_err(&r, bt) <= 0.01, "relative error %.3g > 1 %%", beta_err(&r, bt));
}

/* noise_sd and P0 scaled by s: H and e scale by 1/s, P by s^2, S, K e and beta not at all.  By a
 * power of two every operation is exact, so the result is bitwise the same; else the same to
 * rounding (measured: beta 9e-18 (FMA 3e-16), 2e-12, 2e-8 and P 2e-15, 4e-8, 8e-7 in the three
 * builds; with float inputs sd and P0 are not scaled exactly).  A float state has range to spare: P ~ 1e-22
 * ... 1e27 here.  (What does matter is P0 against the information of a hold: diffuse_prior.) */
static void test_noise_scale(void) {
  const uint64_t rng_saved = rng; /* the other tests see the same stream as without this one */
  static const double scale[5] = {1.0, 0x1p-30, 0x1p30, 1e-3, 1e3};
  struct slopesim_gravity_rls r[5];
  double worst_b = 0, worst_P = 0;
  int c, i, k;
  for (c = 0; c < 5; ++c) {
    slopesim_real P0[NB], sd[3];
    for (i = 0; i < NB; ++i) P0[i] = (slopesim_real)(1e4 * scale[c] * scale[c]);
    for (i = 0; i < 3; ++i) sd[i] = (slopesim_real)(SD[i] * scale[c]);
    CHECK(slopesim_gravity_rls_init(&r[c], NULL, P0, (slopesim_real)0.99) == SLOPESIM_OK, "init");
    rng = UINT64_C(31337);
    for (k = 0; k < 1000; ++k) {
      slopesim_real q[3], gs[3], tau[3];
      draw_hold(q, gs);
      measure(P_TRUE, q, gs, 1.0, tau);
      update_ok(&r[c], q, gs, tau, sd);
    }
  }
  for (c = 1; c < 5; ++c) {
    double b0[NB], b[NB], P1[NB * NB], P[NB * NB], s2 = scale[c] * scale[c];
    to_double(r[0].beta, b0, NB);
    to_double(r[c].beta, b, NB);
    to_double(r[0].P, P1, NB * NB);
    to_double(r[c].P, P, NB * NB);
    for (i = 0; i < NB * NB; ++i) P[i] /= s2; /* exact for a power of two */
    if (c <= 2) {
      CHECK(!memcmp(b, b0, sizeof b) && !memcmp(P, P1, sizeof P), "sd x %g: not bitwise the same", scale[c]);
    } else {
      double eb = rel_err(b, b0, NB), eP = rel_err(P, P1, NB * NB);
      worst_b = fmax(worst_b, eb);
      worst_P = fmax(worst_P, eP);
      CHECK(eb <= TOL(1e-15, 1e-11, 1e-7) && eP <= TOL(1e-14, 2e-7, 3e-6),
            "sd x %g: beta %.3g, P / s^2 %.3g relative", scale[c], eb, eP);
    }
  }
  printf("  noise sd and P0 x 2^-30, 2^30: bitwise the same; x 1e-3, 1e3: beta %.3g, P / s^2 %.3g relative\n", worst_b,
         worst_P);
  rng = rng_saved;
}

static void test_payload_step(void) {
  slopesim_real p2[SLOPESIM_NP];
  double b1[NB], b2[NB], e_forget, e_no, e_300;
  struct slopesim_gravity_rls rf, rn;
  memcpy(p2, P_TRUE, sizeof p2);
  p2[SLOPESIM_P_M3] = (slopesim_real)((double)P_TRUE[SLOPESIM_P_M3] + 150.0);
  true_beta(P_TRUE, b1);
  true_beta(p2, b2);
  SDR[0] = SDR[1] = SDR[2] = 1;
  init_ok(&rf, P0_FOR(1e6, 1e2), 0.99);
  init_ok(&rn, P0_FOR(1e6, 1e2), 1.0);
  rng = UINT64_C(777);
  run_holds(&rf, P_TRUE, 3000, 0.0);
  rng = UINT64_C(777);
  run_holds(&rn, P_TRUE, 3000, 0.0);
  CHECK(beta_err(&rf, b1) <= REL_NOISEFREE && beta_err(&rn, b1) <= REL_NOISEFREE, "before the step");
  rng = UINT64_C(778);
  run_holds(&rf, p2, 300, 0.0);
  e_300 = beta_err(&rf, b2);
  run_holds(&rf, p2, 2200, 0.0);
  rng = UINT64_C(778);
  run_holds(&rn, p2, 2500, 0.0);
  e_forget = beta_err(&rf, b2);
  e_no = beta_err(&rn, b2);
  printf("  payload +150 kg: lambda 0.99 error %.3g after 300 holds, %.3g after 2500; lambda 1: %.3g\n", e_300,
         e_forget, e_no);
  CHECK(e_300 <= 0.05, "lambda 0.99, 300 holds after the step: error %.3g", e_300);
  CHECK(e_forget <= REL_NOISEFREE, "lambda 0.99 tracks the step: error %.3g", e_forget);
  CHECK(e_no >= 0.1, "lambda 1 cannot track the step (error %.3g)", e_no);
}

/* a diffuse prior: kappa1 = P0 lambda_max(Y_G' Y_G) ~ 460 P0 for unit sd.  P's rounding error
 * after the first holds is ~eps kappa1; a float state measured: 4e-4, 1.5e-2, 8e-2 at kappa1 4.6e4,
 * 4.6e6, 4.6e8, and at 4.6e8 13-22 % of the first 30 updates refused, 2-4 accepted P not PD.
 * (The estimate itself stays within 4e-7 of LS: noise-free holds.) */
static void test_diffuse_prior(void) {
  const uint64_t rng_saved = rng; /* the other tests see the same stream as without this one */
  static const double p0s[3] = {1e2, 1e4, 1e6};
  /* bounds on P against (information)^-1 after 30 holds, per build and P0 (measured x ~3) */
  static const double tol_P[3][3] = {{5e-12, 1e-8, 3e-6}, {5e-12, 5e-9, 5e-8}, {3e-3, HUGE_VAL, HUGE_VAL}};
  int c, trial;
  SDR[0] = SDR[1] = SDR[2] = 1;
  for (c = 0; c < 3; ++c) {
    struct tally t = {0, 0};
    double worst_P = 0, worst_b = 0;
    rng = UINT64_C(1001);
    for (trial = 0; trial < 20; ++trial) {
      struct slopesim_gravity_rls r;
      struct batch ls;
      slopesim_real P0[NB];
      double x[NB], cmp[3];
      int k, i;
      for (i = 0; i < NB; ++i) P0[i] = (slopesim_real)p0s[c];
      CHECK(slopesim_gravity_rls_init(&r, NULL, P0, 1) == SLOPESIM_OK, "init");
      batch_init(&ls, NULL, P0);
      for (k = 0; k < 30; ++k) {
        slopesim_real q[3], gs[3], tau[3];
        long n0 = r.n_updates;
        draw_hold(q, gs);
        measure(P_TRUE, q, gs, 0.0, tau);
        update_any(&r, q, gs, tau, SDR, &t);
        if (r.n_updates > n0) batch_add(&ls, q, gs, tau, NULL, 1.0);
      }
      batch_compare(&r, &ls, x, cmp);
      worst_b = fmax(worst_b, cmp[0]);
      worst_P = fmax(worst_P, cmp[2]);
    }
    printf("  diffuse prior P0 %.0e (kappa1 ~%.1e), 20 x 30 holds: refused %ld, P not PD %ld; RLS - LS %.3g, P %.3g\n",
           p0s[c], 460 * p0s[c], t.refused, t.not_pd, worst_b, worst_P);
    if (BUILD < 2 || c == 0)
      CHECK(t.refused == 0 && t.not_pd == 0, "P0 %g: %ld refused, %ld not PD", p0s[c], t.refused, t.not_pd);
    CHECK(worst_P <= tol_P[BUILD][c], "P0 %g: P %.3g relative", p0s[c], worst_P);
  }
  rng = rng_saved;
}

/* the 2-norm condition number of a symmetric positive definite A (power iterations on A, A^-1) */
static double cond_spd(const double *A) {
  double v[NB], w[NB], l[2] = {0, 0};
  int pass, it, i, j;
  for (pass = 0; pass < 2; ++pass) {
    for (i = 0; i < NB; ++i) v[i] = 1.0 / (i + 1);
    for (it = 0; it < 200; ++it) {
      double n = 0;
      if (pass == 0)
        for (i = 0; i < NB; ++i)
          for (w[i] = 0, j = 0; j < NB; ++j) w[i] += A[j * NB + i] * v[j];
      else
        solve_spd(A, v, w);
      for (i = 0; i < NB; ++i) n += w[i] * w[i];
      l[pass] = n = sqrt(n);
      for (i = 0; i < NB; ++i) v[i] = w[i] / n;
    }
  }
  return l[0] * l[1];
}

/* holds within +-spread deg of one posture (and swing): the measured directions shrink, the others
 * grow by forgetting until the trace cap stops them, so cond(P) grows with the holds.  Measured:
 * +-3 deg: cond(P) 1.2e5, every build fine (+-1 deg: 1.1e6, a float state refuses 0-2 of 5000);
 * +-0.1 deg: 1.1e8, a float state refuses 0.8-1.4 % of the updates and stores 2-5 P that are not
 * PD; +-0.01 deg: 1e9 (double), 11 % refused, ~45 not PD.  The double states refuse nothing;
 * every state converges again on varied holds. */
static void test_poor_excitation(void) {
  const uint64_t rng_saved = rng;
  static const double spreads[3] = {3.0, 0.1, 0.01};
  double bt[NB];
  int c, i;
  true_beta(P_TRUE, bt);
  for (i = 0; i < 3; ++i) SDR[i] = (slopesim_real)SD[i];
  for (c = 0; c < 3; ++c) {
    struct slopesim_gravity_rls r;
    struct tally t = {0, 0};
    slopesim_real q[3], gs[3], tau[3], G[3], Gp[3], Gsd[3];
    double P[NB * NB], tmax = 0, cond, eg = 0;
    long k;
    int j;
    init_ok(&r, 1e4, 0.99);
    rng = UINT64_C(99);
    for (k = 0; k < 5000; ++k) {
      draw_hold_near(q, gs, spreads[c]);
      measure(P_TRUE, q, gs, 1.0, tau);
      update_any(&r, q, gs, tau, SDR, &t);
      tmax = fmax(tmax, trace(r.P));
    }
    to_double(r.P, P, NB * NB);
    cond = spd_d(P, NB) ? cond_spd(P) : HUGE_VAL;
    draw_hold_near(q, gs, 0.0); /* the held posture itself */
    measure(P_TRUE, q, gs, 0.0, G);
    CHECK(slopesim_gravity_rls_predict(&r, q, gs, Gp, Gsd) == SLOPESIM_OK, "predict");
    for (j = 0; j < 3; ++j) {
      const double d = fabs((double)Gp[j] - (double)G[j]);
      eg = fmax(eg, d / (double)Gsd[j]);
      CHECK(d <= 4 * (double)Gsd[j] + 1e-6 * fabs((double)G[j]), "+-%g deg: G at the held posture off by %.3g, sd %.3g",
            spreads[c], d, (double)Gsd[j]);
    }
    printf("  +-%-4g deg, 5000 holds, lambda 0.99: max trace(P) %.4g (cap %.4g), cond(P) %.2g, G error %.2f sd; "
           "refused %ld, P not PD %ld",
           spreads[c], tmax, (double)r.trace_max, cond, eg, t.refused, t.not_pd);
    if (BUILD < 2 || c == 0)
      CHECK(t.refused == 0 && t.not_pd == 0, "+-%g deg: %ld refused, %ld not PD", spreads[c], t.refused, t.not_pd);
    rng = UINT64_C(100);
    t.refused = t.not_pd = 0;
    for (k = 0; k < 2000; ++k) { /* excitation again */
      draw_hold(q, gs);
      measure(P_TRUE, q, gs, 1.0, tau);
      update_any(&r, q, gs, tau, SDR, &t);
    }
    printf("; then 2000 varied holds: error %.3g (refused %ld, not PD %ld)\n", beta_err(&r, bt), t.refused, t.not_pd);
    CHECK(beta_err(&r, bt) <= 0.01 && spd(r.P), "+-%g deg, after re-excitation: error %.3g", spreads[c],
          beta_err(&r, bt));
  }
  rng = rng_saved;
}

static void test_no_excitation(void) {
  struct slopesim_gravity_rls r;
  struct tally t = {0, 0};
  slopesim_real q[3], gs[3], tau[3], G[3], Gp[3];
  double bt[NB], tmax = 0, eg = 0;
  long k;
  int j, st = SLOPESIM_OK;
  true_beta(P_TRUE, bt);
  SDR[0] = SDR[1] = SDR[2] = 1;
  init_ok(&r, 1e4, 0.9);
  draw_hold(q, gs);
  measure(P_TRUE, q, gs, 0.0, tau);
  for (k = 0; k < 20000; ++k) {
    if (RLS_DOUBLE) update_ok(&r, q, gs, tau, SDR);
    else update_any(&r, q, gs, tau, SDR, &t); /* beyond a float state's range (cond(P) > 1e7) */
    tmax = fmax(tmax, trace(r.P));
  }
  printf("  one posture held 20000 times, lambda 0.9: max trace(P) %.6g (cap %.6g)", tmax, (double)r.trace_max);
  if (!RLS_DOUBLE) printf(", refused %ld, P not PD %ld", t.refused, t.not_pd);
  printf("\n");
  CHECK(tmax <= (double)r.trace_max * (1 + TRACE_TOL), "trace(P) %.6g above the cap %.6g", tmax, (double)r.trace_max);
  CHECK(slopesim_gravity_rls_predict(&r, q, gs, Gp, NULL) == SLOPESIM_OK, "predict");
  measure(P_TRUE, q, gs, 0.0, G);
  for (j = 0; j < 3; ++j)
    CHECK(fabs((double)Gp[j] - (double)G[j]) <= 1e3 * REL_NOISEFREE * (fabs((double)G[0]) + fabs((double)G[1])),
          "the held posture's torque is identified [%d]: %.9g vs %.9g", j, (double)Gp[j], (double)G[j]);
  for (j = 0; j < 3; ++j) eg = fmax(eg, fabs((double)Gp[j] - (double)G[j]) / (fabs((double)G[0]) + fabs((double)G[1])));
  run_holds(&r, P_TRUE, 2000, 0.0); /* excitation again */
  printf("  ... the held posture's G within %.3g relative, then 2000 varied holds: error %.3g\n", eg, beta_err(&r, bt));
  CHECK(beta_err(&r, bt) <= REL_NOISEFREE, "after re-excitation: error %.3g", beta_err(&r, bt));
  /* without the cap: P grows as lambda^-n in the unmeasured directions */
  init_ok(&r, 1e4, 0.9);
  r.trace_max = (slopesim_rls_real)(RLS_DOUBLE ? 1e300 : 1e38);
  for (k = 0; k < 1000; ++k)
    if ((st = slopesim_gravity_rls_update(&r, q, gs, tau, NULL)) != SLOPESIM_OK) break;
  printf("  the same without the cap: trace(P) %.3g after %ld holds, then status %d (%s)\n", trace(r.P), k, st,
         slopesim_status_string(st));
  /* P grows as 0.9^-n until the update breaks down numerically: refused, P never stored non-PD (a
   * float state breaks down within a few holds: measured 4) */
  CHECK((RLS_DOUBLE ? trace(r.P) > 1e10 : k < 100) && st == SLOPESIM_E_RESULT && spd(r.P),
        "uncapped forgetting: trace(P) %.3g after %ld holds, status %d", trace(r.P), k, st);
}

/* ------------------------------------------------------------------ error contract */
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
  init_ok(&r, P0_FOR(1e4, 1e2), 0.99);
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
    if (i < NB) bad.beta[i] = (slopesim_rls_real)NAN;
    else if (i < NB + NB * NB) bad.P[i - NB] = (slopesim_rls_real)INFINITY;
    else if (i == NB + NB * NB) bad.lambda = (slopesim_rls_real)NAN;
    else bad.trace_max = (slopesim_rls_real)INFINITY;
    expect_update(&bad, q, gs, tau, sd, SLOPESIM_E_NONFINITE, "state non-finite");
    expect_predict(&bad, q, gs, SLOPESIM_E_NONFINITE, "state non-finite");
  }
  {
    /* (1.0000001 is 1 + 1 ulp in float: still out of range) */
    static const double bad_lambda[] = {0.0, -0.5, 1.0000001, 2.0, -0.0};
    for (i = 0; i < (int)(sizeof bad_lambda / sizeof bad_lambda[0]); ++i) {
      bad = r;
      bad.lambda = (slopesim_rls_real)bad_lambda[i];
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
  /* E_RESULT: overflow of the regressor (g_s near the largest number), of the whitening (a tiny sd):
   * the latter only in a state no wider than the inputs (a double state takes any float sd) */
  {
    slopesim_real gh[3], sh[3] = {(slopesim_real)(IS_DOUBLE ? 1e-300 : 1e-30), 1, 1}, th[3] = {0, 0, 0};
    slopesim_real qq[3] = {(slopesim_real)0.7, (slopesim_real)0.1, (slopesim_real)0.2};
    gh[0] = gh[2] = th[0] = REAL_MAX;
    gh[1] = 0;
    expect_update(&r, qq, gh, tau, sd, SLOPESIM_E_RESULT, "g_s overflow");
    expect_predict(&r, qq, gh, SLOPESIM_E_RESULT, "g_s overflow");
    if (sizeof(slopesim_rls_real) <= sizeof(slopesim_real)) {
      expect_update(&r, q, gs, th, sh, SLOPESIM_E_RESULT, "tiny sd, huge tau");
      sh[0] = REAL_TRUE_MIN;
      expect_update(&r, q, gs, tau, sh, SLOPESIM_E_RESULT, "subnormal sd");
    }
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
  {
    /* six of the largest variances: their sum overflows a state as wide as the inputs */
    slopesim_real big[NB];
    for (e = 0; e < NB; ++e) big[e] = REAL_MAX;
    if (sizeof(slopesim_rls_real) <= sizeof(slopesim_real))
      CHECK(slopesim_gravity_rls_init(&bad, b0, big, 1) == SLOPESIM_E_ARG, "init trace(P0) overflows");
    else
      CHECK(slopesim_gravity_rls_init(&bad, b0, big, 1) == SLOPESIM_OK && isfinite(bad.trace_max),
            "init trace(P0) of float variances in a double state");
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
  init_ok(&a, P0_FOR(1e4, 1e2), 0.97);
  init_ok(&b, P0_FOR(1e5, 1e3), 1.0);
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
  {"batch_long", test_batch_long},
  {"noise", test_noise},
  {"noise_scale", test_noise_scale},
  {"payload_step", test_payload_step},
  {"diffuse_prior", test_diffuse_prior},
  {"poor_excitation", test_poor_excitation},
  {"no_excitation", test_no_excitation},
  {"error_contract", test_error_contract},
  {"reentrant", test_reentrant},
};

int main(int argc, char **argv) {
  const char *name = BUILD == 0 ? "double" : BUILD == 1 ? "float, double RLS state"
                    : IS_DOUBLE   ? "double, float RLS state" : "float";
  size_t t;
  int n_tests_failed = 0;
  if (argc > 1) n_long = atol(argv[1]);
  if (argc > 2 || n_long < 10) {
    printf("usage: test_rls [holds of the long run, >= 10; default 100000]\n");
    return 2;
  }
  printf("test_rls: %s build\n", name);
  if (slopesim_real_size() != (int)sizeof(slopesim_real)) {
    printf("FAIL: slopesim_real_size() %d, sizeof(slopesim_real) %d\n", slopesim_real_size(), (int)sizeof(slopesim_real));
    return 1;
  }
  for (t = 0; t < sizeof tests / sizeof tests[0]; ++t) {
    int before = n_failed, checks = n_checks;
    test_name = tests[t].name;
    n_bad_state = 0;
    tests[t].fn();
    if (n_failed > before) ++n_tests_failed;
    printf("%-4s %-22s %6d checks\n", n_failed > before ? "FAIL" : "ok", tests[t].name, n_checks - checks);
  }
  printf("test_rls: %d tests, %d checks, %d failed (%d tests)\n", (int)(sizeof tests / sizeof tests[0]), n_checks,
         n_failed, n_tests_failed);
  return n_failed ? 1 : 0;
}
