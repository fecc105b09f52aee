/* test_api.c -- unit tests of every public function of slopesim/csrc/api/slopesim.h.
 *
 *   make c-test                      (plain -O2, then under ASan+UBSan, then valgrind)
 *   cc -std=c99 -Islopesim/csrc/api -Igenerated -Itests/c tests/c/test_api.c \
 *      slopesim/csrc/api/[every .c] generated/[every .c] -lm -o test_api && ./test_api [-v] [name-filter]
 *
 * What is tested (double precision build):
 *  - every function (one-state and *_batch, gravity_update, inverse_kinematics)
 *    against reference vectors exported from the Python/CasADi side
 *    (reference_vectors.h, written by export_vectors.py);
 *  - D, h, G (inertia_matrix, coriolis_vector, gravity_torque, all_terms and
 *    the batch forms) and qdd (forward_dynamics, one-state and batch) against
 *    the INDEPENDENT Newton-Euler references of rnea_vectors.h (tests/reference.py,
 *    also written by export_vectors.py), per-output tolerances at test_newton_euler;
 *  - the error contract: NULL -> E_NULL, NaN/inf in any input element ->
 *    E_NONFINITE, bad parameters -> E_PARAM, IK out of reach -> E_UNREACHABLE,
 *    bad branch / negative n or stride -> E_ARG, overflow and a singular D ->
 *    E_RESULT; every output NaN on every error; the precedence of the codes;
 *  - batches: natural, padded and zero (broadcast) strides, n == 0, a failing
 *    sample gets NaN while the others are still correct, the first error is
 *    returned;
 *  - the identification functions (regressor, base_regressor, gravity_regressor,
 *    energy_regressor, inertial_parameters; the table covers them in every test
 *    above) against the INDEPENDENT regressors of rnea_vectors.h (each column a
 *    Newton-Euler pass with a unit parameter), Y(q, qd, qdd_NE) pi = tau, and
 *    their identities: Y pi = Y_b beta = D qdd + h + G, Y_G beta_G = G,
 *    Y_T pi = T, Y_V pi = V, Y_b = Y's (mx, mz, jyy) columns, Y_b(q, 0, 0) =
 *    [Y_G | 0], Y and Y_b independent of p's masses, CoMs and inertias, pi and
 *    beta from their formulas;
 *  - identities: D symmetric positive definite, h(q, 0) = 0, C qd = h,
 *    T = qd'D qd / 2, D qdd + h + G = tau, all_terms == the separate terms,
 *    G = dV/dq and J_tool = dx_tool/dq (central differences), G linear in g^S,
 *    gravity_update == gravity_swing_from_pitch_roll + gravity_torque,
 *    g^S(R(pitch, roll)) == g^S(pitch, roll), |g^S| = g, IK(FK(q)) == q;
 *  - the swing model and the moving chassis (slopesim_swing_*, slopesim_base_terms; in the table,
 *    so in every test above, with the swing parameters ps out of range -> E_PARAM like p, and a
 *    bad ps in a batch sample) against the INDEPENDENT spatial Newton-Euler references of
 *    rnea_vectors.h (tests/reference_spatial.py, moving base; tolerances at
 *    test_swing_newton_euler), incl. the full inverse dynamics D qdd + h + G + tau_base; and their
 *    identities (test_swing_identities): D symmetric positive definite, D and h independent of psi,
 *    h(q, 0) = 0, G linear in g_b, the base terms zero for a parked chassis, their a_b part
 *    G(q; -a_b), base_terms = rows 1..3 of swing_base_terms at psi_dot = 0, the swing model at
 *    psi_dot = psi_ddot = 0 on a parked chassis = the planar model with g_s = R_z(psi)^T g_b, the
 *    swing torque = the moment of gravity about the tilted swing axis, the CoMs and the tool point
 *    = the planar ones turned by R_z(psi), J_c and J_tool their derivatives; E_RESULT.
 *
 * Tolerance against the references: RTOL = 1e-12 relative to the largest
 * magnitude of the output array (norm-wise, per output and sample):
 *     max_i |c_i - r_i| <= RTOL * max_i |r_i|.
 * The C and the CasADi Functions evaluate the same expression graph, so they
 * agree to a few ulp (measured, printed with -v: 0, i.e. bitwise, with gcc 12
 * -O2 on x86-64; <= 3.1e-15 with -O3 -march=native -ffp-contract=fast, the IK
 * aside: 2.8e-12 at its near-singular case 10, see below); 1e-12
 * leaves room for a different libm or FMA contraction without hiding a wrong
 * term.  The IK is ill-conditioned near q2 = 0 or pi (dq ~ dx / |sin q2|), so
 * its tolerance is max(RTOL, 0.1 RTOL / |sin q2|) (q2 of the reference).
 *
 * The framework is the few macros below: CHECK(cond, fmt, ...) counts and
 * reports; XFAIL(cond, ...) marks a known deviation from the documented
 * contract (reported, not a failure; "XPASS" once it is fixed).  The program
 * prints a summary and exits non-zero if any check failed.
 */
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "slopesim.h"
#include "api_table.h"
#include "reference_vectors.h"
#include "reference_lookup.h"
#include "rnea_vectors.h"

typedef char test_api_needs_double[(sizeof(slopesim_real) == sizeof(double)) ? 1 : -1];

#define RTOL 1e-12
#define PI 3.14159265358979323846

/* ================================================================ framework */
static int n_checks, n_failed, n_xfail, n_xpass, verbose;
static int test_failed_checks;
static const char *test_name = "";

#if defined(__GNUC__)
static void check_report(int ok, int expect_fail, const char *file, int line, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));
#endif
static void check_report(int ok, int expect_fail, const char *file, int line, const char *fmt, ...) {
  va_list ap;
  ++n_checks;
  if (expect_fail) {
    if (ok) {
      ++n_xpass;
      printf("  XPASS %s:%d [%s] (a known deviation is fixed: drop the XFAIL) ", file, line, test_name);
    } else {
      ++n_xfail;
      if (!verbose) return;
      printf("  xfail %s:%d [%s] ", file, line, test_name);
    }
  } else {
    if (ok) return;
    ++n_failed;
    if (++test_failed_checks > 25) {
      if (test_failed_checks == 26) printf("  ... further failures of [%s] not shown\n", test_name);
      return;
    }
    printf("  FAIL %s:%d [%s] ", file, line, test_name);
  }
  va_start(ap, fmt);
  vprintf(fmt, ap);
  va_end(ap);
  printf("\n");
}

#define CHECK(cond, ...) check_report(!!(cond), 0, __FILE__, __LINE__, __VA_ARGS__)
#define XFAIL(cond, ...) check_report(!!(cond), 1, __FILE__, __LINE__, __VA_ARGS__)
#define CHECK_STATUS(got, want, ...)                                                              \
  do {                                                                                            \
    int got_ = (got), want_ = (want);                                                             \
    if (got_ != want_) {                                                                          \
      char msg_[256];                                                                             \
      if (snprintf(msg_, sizeof msg_, __VA_ARGS__) < 0) msg_[0] = 0;                              \
      CHECK(0, "%s: status %d (%s), expected %d (%s)", msg_, got_, slopesim_status_string(got_),  \
            want_, slopesim_status_string(want_));                                                \
    } else {                                                                                      \
      CHECK(1, "%s", "status");                                                                   \
    }                                                                                             \
  } while (0)

/* ================================================================ helpers */
static slopesim_real nan_v(void) { return (slopesim_real)NAN; }
static slopesim_real inf_v(void) { return (slopesim_real)INFINITY; }

static void fill(slopesim_real *x, int n, slopesim_real v) {
  int i;
  for (i = 0; i < n; ++i) x[i] = v;
}

static double max_abs(const double *x, int n) {
  double m = 0;
  int i;
  for (i = 0; i < n; ++i)
    if (fabs(x[i]) > m) m = fabs(x[i]);
  return m;
}

/* Norm-wise relative error of got against ref (absolute if ref is all zero); inf if any got is NaN. */
static double rel_err(const slopesim_real *got, const double *ref, int n) {
  double scale = max_abs(ref, n), e = 0;
  int i;
  if (scale == 0) scale = 1;
  for (i = 0; i < n; ++i) {
    double d = fabs((double)got[i] - ref[i]);
    if (!(d <= e)) e = d;  /* NaN propagates as "not <=" */
  }
  e /= scale;
  return e != e ? INFINITY : e;
}

static int same_or_both_nan(const slopesim_real *a, const slopesim_real *b, int n) {
  int i;
  for (i = 0; i < n; ++i)
    if (!(a[i] == b[i] || (isnan(a[i]) && isnan(b[i])))) return 0;
  return 1;
}

/* the largest reference error seen per function (printed with -v) */
static double worst_err[API_N_FN + 1];



/* One call's worth of inputs (copies, so tests may spoil them) and outputs. */
typedef struct {
  slopesim_real in_buf[API_MAX_IN][API_MAX_WIDTH];
  slopesim_real out_buf[API_MAX_OUT][API_MAX_OUT_WIDTH];
  const slopesim_real *in[API_MAX_IN];
  slopesim_real *out[API_MAX_OUT];
} call_args;

#define SENTINEL ((slopesim_real)12345.0)

static void args_from_case(const api_fn *f, int k, call_args *a) {
  int i, e;
  for (i = 0; i < f->n_in; ++i) {
    const double *r = ref_input(f->in_name[i]) + (long)k * f->in_width[i];
    for (e = 0; e < f->in_width[i]; ++e) a->in_buf[i][e] = (slopesim_real)r[e];
    a->in[i] = a->in_buf[i];
  }
  for (i = 0; i < f->n_out; ++i) {
    fill(a->out_buf[i], API_MAX_OUT_WIDTH, SENTINEL);
    a->out[i] = a->out_buf[i];
  }
}

static int outputs_all_nan(const api_fn *f, const call_args *a) {
  int j;
  for (j = 0; j < f->n_out; ++j)
    if (a->out[j] && !api_all_nan(a->out[j], f->out_width[j])) return 0;
  return 1;
}

static int index_of_fn(const api_fn *f) { return (int)(f - api_table); }

/* Call f and check the status against both the explicit expectation and the contract model of
 * api_table.h (the fuzz test's oracle), so the two cannot drift apart. */
static int call_checked(const api_fn *f, call_args *a, int aux) {
  int st = f->call(a->in, a->out, aux);
  unsigned allowed = api_allowed(f, a->in, a->out, aux);
  CHECK(api_valid_status(st), "%s: status %d is not a slopesim_status", f->name, st);
  CHECK(allowed & API_BIT(st), "%s: status %d not allowed by the contract model (mask %#x)", f->name, st, allowed);
  return st;
}

/* Compare every output of a call for case k with the references. */
static void check_outputs(const api_fn *f, const call_args *a, int k, int aux, const char *what) {
  int j;
  for (j = 0; j < f->n_out; ++j) {
    double e;
    if (!a->out[j]) continue;
    const double *r = ref_output(f, j, aux) + (long)k * f->out_width[j];
    double tol = RTOL;
    /* the IK is ill-conditioned near the stretched/folded posture, dq ~ dx / |sin q2|: case 10
     * has q2 = 5e-4 rad, where one ulp of difference in cos q2 (an FMA, another libm) moves q by
     * ~1e-12; the tolerance grows accordingly */
    if (f->kind == API_IK) tol = fmax(RTOL, 0.1 * RTOL / fmax(fabs(sin(r[1])), 1e-4));
    e = rel_err(a->out[j], r, f->out_width[j]);
    if (e > worst_err[index_of_fn(f)]) worst_err[index_of_fn(f)] = e;
    CHECK(e <= tol, "%s %s case %d: %s relative error %.3g > %g", what, f->name, k, f->out_name[j], e, tol);
  }
}

/* ================================================================ tests */
static void test_meta(void) {
  int codes[] = {SLOPESIM_OK, SLOPESIM_E_NULL, SLOPESIM_E_NONFINITE, SLOPESIM_E_PARAM,
                 SLOPESIM_E_RESULT, SLOPESIM_E_UNREACHABLE, SLOPESIM_E_ARG};
  int unknown[] = {-1, 7, 8, 100, INT_MAX, INT_MIN};
  const char *u;
  size_t i, j;
  CHECK(slopesim_real_size() == (int)sizeof(slopesim_real), "slopesim_real_size() = %d", slopesim_real_size());
  CHECK(slopesim_real_size() == 8, "double build: slopesim_real_size() = %d", slopesim_real_size());
  CHECK(SLOPESIM_NQ == 3 && SLOPESIM_NP == 17, "sizes NQ %d NP %d", SLOPESIM_NQ, SLOPESIM_NP);
  CHECK(SLOPESIM_NPI == 12 && SLOPESIM_NBASE == 9 && SLOPESIM_NBASE_G == 6, "sizes NPI %d NBASE %d NBASE_G %d",
        SLOPESIM_NPI, SLOPESIM_NBASE, SLOPESIM_NBASE_G);
  CHECK(SLOPESIM_P_M1 == 0 && SLOPESIM_P_C1 == 3 && SLOPESIM_P_L1 == 6 && SLOPESIM_P_I1 == 9 &&
        SLOPESIM_P_BX == 12 && SLOPESIM_P_BZ == 13 && SLOPESIM_P_CN1 == 14 && SLOPESIM_P_CN2 == 15 &&
        SLOPESIM_P_CN3 == 16, "parameter layout");
  CHECK(SLOPESIM_NQ4 == 4 && SLOPESIM_NPS == 10, "swing sizes NQ4 %d NPS %d", SLOPESIM_NQ4, SLOPESIM_NPS);
  CHECK(SLOPESIM_PS_IA1 == 0 && SLOPESIM_PS_IA3 == 2 && SLOPESIM_PS_IT1 == 3 && SLOPESIM_PS_IT3 == 5 &&
        SLOPESIM_PS_M0 == 6 && SLOPESIM_PS_X0 == 7 && SLOPESIM_PS_Z0 == 8 && SLOPESIM_PS_I0 == 9, "swing parameter layout");
  CHECK(SLOPESIM_OK == 0, "SLOPESIM_OK is 0 (if (status) ... idiom)");
  CHECK(strlen(SLOPESIM_DERIVE_SHA256) == 64, "SLOPESIM_DERIVE_SHA256 is a sha256");
  for (i = 0; i < sizeof codes / sizeof codes[0]; ++i) {
    const char *s = slopesim_status_string(codes[i]);
    CHECK(s != NULL && strlen(s) > 0, "status_string(%d) non-empty", codes[i]);
    CHECK((int)i == codes[i], "status codes are 0..6 in order");
    for (j = 0; j < i; ++j)
      CHECK(strcmp(s, slopesim_status_string(codes[j])) != 0, "status_string(%d) distinct", codes[i]);
  }
  CHECK(!strcmp(slopesim_status_string(SLOPESIM_OK), "success"), "status_string(OK)");
  u = slopesim_status_string(-1);
  CHECK(u != NULL, "status_string(-1) non-NULL");
  for (i = 0; i < sizeof unknown / sizeof unknown[0]; ++i) {
    const char *s = slopesim_status_string(unknown[i]);
    CHECK(s != NULL && u != NULL && !strcmp(s, u), "status_string(%d) is the unknown-code text", unknown[i]);
    for (j = 0; j < sizeof codes / sizeof codes[0]; ++j)
      CHECK(s != NULL && strcmp(s, slopesim_status_string(codes[j])) != 0, "unknown %d differs from code %d",
            unknown[i], codes[j]);
  }
}

static void test_check_params(void) {
  slopesim_real p[SLOPESIM_NP];
  int k, e;
  static const slopesim_real bad_pos[] = {0.0, -0.0, -1.0, -1e-300, -DBL_MAX};
  for (k = 0; k < REF_N; ++k) {
    for (e = 0; e < SLOPESIM_NP; ++e) p[e] = ref_in_p[k * SLOPESIM_NP + e];
    CHECK_STATUS(slopesim_check_params(p), SLOPESIM_OK, "case %d", k);
  }
  CHECK_STATUS(slopesim_check_params(NULL), SLOPESIM_E_NULL, "NULL");
  for (e = 0; e < SLOPESIM_NP; ++e) {
    int v;
    slopesim_real bad[3];
    bad[0] = nan_v();
    bad[1] = inf_v();
    bad[2] = -inf_v();
    for (v = 0; v < 3; ++v) {
      memcpy(p, ref_in_p, sizeof p);
      p[e] = bad[v];
      CHECK_STATUS(slopesim_check_params(p), SLOPESIM_E_NONFINITE, "p[%d] = %g", e, (double)bad[v]);
      p[SLOPESIM_P_M1] = -1;  /* non-finite wins over out of range */
      if (e != SLOPESIM_P_M1)
        CHECK_STATUS(slopesim_check_params(p), SLOPESIM_E_NONFINITE, "p[%d] = %g and m1 < 0", e, (double)bad[v]);
    }
  }
  for (k = 0; k < 3; ++k) {
    size_t v;
    for (v = 0; v < sizeof bad_pos / sizeof bad_pos[0]; ++v) {
      memcpy(p, ref_in_p, sizeof p);
      p[SLOPESIM_P_M1 + k] = bad_pos[v];
      CHECK_STATUS(slopesim_check_params(p), SLOPESIM_E_PARAM, "m%d = %g", k + 1, (double)bad_pos[v]);
      memcpy(p, ref_in_p, sizeof p);
      p[SLOPESIM_P_L1 + k] = bad_pos[v];
      CHECK_STATUS(slopesim_check_params(p), SLOPESIM_E_PARAM, "L%d = %g", k + 1, (double)bad_pos[v]);
    }
    memcpy(p, ref_in_p, sizeof p);
    p[SLOPESIM_P_I1 + k] = -1e-300;
    CHECK_STATUS(slopesim_check_params(p), SLOPESIM_E_PARAM, "I%d < 0", k + 1);
    p[SLOPESIM_P_I1 + k] = 0.0;
    CHECK_STATUS(slopesim_check_params(p), SLOPESIM_OK, "I%d = 0 is valid", k + 1);
    p[SLOPESIM_P_I1 + k] = -0.0;
    CHECK_STATUS(slopesim_check_params(p), SLOPESIM_OK, "I%d = -0.0 is valid (>= 0)", k + 1);
    /* positive subnormal mass and length are > 0: valid */
    p[SLOPESIM_P_M1 + k] = 4.9406564584124654e-324;
    p[SLOPESIM_P_L1 + k] = 4.9406564584124654e-324;
    CHECK_STATUS(slopesim_check_params(p), SLOPESIM_OK, "subnormal m%d, L%d", k + 1, k + 1);
  }
  /* CoM distance and boom pivot are not range-checked: any finite value */
  memcpy(p, ref_in_p, sizeof p);
  p[SLOPESIM_P_C1] = -5;
  p[SLOPESIM_P_C3] = 100;
  p[SLOPESIM_P_BX] = -1e300;
  p[SLOPESIM_P_BZ] = 1e300;
  CHECK_STATUS(slopesim_check_params(p), SLOPESIM_OK, "c and b unconstrained");
  /* nor the normal CoM offsets: any finite sign and size (a bent link) */
  p[SLOPESIM_P_CN1] = -3;
  p[SLOPESIM_P_CN2] = 1e300;
  p[SLOPESIM_P_CN3] = -0.0;
  CHECK_STATUS(slopesim_check_params(p), SLOPESIM_OK, "cn unconstrained");
}

/* Every one-state function on every reference case (IK: both branches). */
static void test_reference_single(void) {
  int f_i, k, aux;
  for (f_i = 0; f_i < API_N_FN; ++f_i) {
    const api_fn *f = &api_table[f_i];
    for (aux = 0; aux < (f->kind == API_IK ? 2 : 1); ++aux) {
      for (k = 0; k < REF_N; ++k) {
        call_args a;
        args_from_case(f, k, &a);
        CHECK_STATUS(call_checked(f, &a, aux), SLOPESIM_OK, "%s case %d", f->name, k);
        check_outputs(f, &a, k, aux, "one-state");
      }
    }
  }
}

/* Every *_batch on all cases at once: natural strides, padded strides (the padding is NaN, so
 * reading it would fail the sample), all-zero strides and a broadcast parameter vector. */
#define BMAX (REF_N * (API_MAX_WIDTH + 3))
static slopesim_real b_in[API_MAX_IN][BMAX];
static slopesim_real b_out[API_MAX_OUT][REF_N * API_MAX_OUT_WIDTH];

static void batch_outputs_reset(const api_fn *f) {
  int j;
  for (j = 0; j < f->n_out; ++j) fill(b_out[j], REF_N * API_MAX_OUT_WIDTH, SENTINEL);
}

static void check_batch_sample(const api_fn *f, slopesim_real *const *out, long s, int k, const char *what) {
  call_args a;
  int j;
  for (j = 0; j < f->n_out; ++j) a.out[j] = out[j] + s * f->out_width[j];
  check_outputs(f, &a, k, 0, what);
}

static void test_reference_batch(void) {
  int f_i, i, k, pad;
  for (f_i = 0; f_i < API_N_FN; ++f_i) {
    const api_fn *f = &api_table[f_i];
    const slopesim_real *in[API_MAX_IN];
    slopesim_real *out[API_MAX_OUT];
    long stride[API_MAX_IN];
    int p_arg = -1;
    if (!f->batch) continue;
    for (i = 0; i < f->n_out; ++i) out[i] = b_out[i];
    /* natural strides, and padded strides that differ between the inputs */
    for (pad = 0; pad <= 1; ++pad) {
      for (i = 0; i < f->n_in; ++i) {
        int w = f->in_width[i], extra = pad ? 1 + (i % 3) : 0;
        const double *r = ref_input(f->in_name[i]);
        stride[i] = w + extra;
        fill(b_in[i], BMAX, nan_v());
        for (k = 0; k < REF_N; ++k) memcpy(b_in[i] + k * (w + extra), r + k * w, sizeof(double) * (size_t)w);
        in[i] = b_in[i];
        if (f->in_kind[i] == ARG_PARAMS) p_arg = i;
      }
      batch_outputs_reset(f);
      CHECK_STATUS(f->batch(REF_N, in, stride, out), SLOPESIM_OK, "%s_batch pad %d", f->name, pad);
      for (k = 0; k < REF_N; ++k) check_batch_sample(f, out, k, k, pad ? "batch (padded stride)" : "batch");
    }
    /* all strides 0: n copies of one case */
    for (k = 0; k < REF_N; k += 13) {
      for (i = 0; i < f->n_in; ++i) {
        in[i] = ref_input(f->in_name[i]) + (long)k * f->in_width[i];
        stride[i] = 0;
      }
      batch_outputs_reset(f);
      CHECK_STATUS(f->batch(5, in, stride, out), SLOPESIM_OK, "%s_batch stride 0", f->name);
      for (i = 0; i < 5; ++i) check_batch_sample(f, out, i, k, "batch (all strides 0)");
    }
    /* one parameter vector (E20; and the default swing vector ps) broadcast over the E20 cases, the
     * other inputs per sample */
    if (p_arg >= 0) {
      for (i = 0; i < f->n_in; ++i) {
        in[i] = ref_input(f->in_name[i]);
        stride[i] = i == p_arg || f->in_kind[i] == ARG_SWING ? 0 : f->in_width[i];
      }
      batch_outputs_reset(f);
      CHECK_STATUS(f->batch(REF_N_E20, in, stride, out), SLOPESIM_OK, "%s_batch p stride 0", f->name);
      for (k = 0; k < REF_N_E20; ++k) check_batch_sample(f, out, k, k, "batch (p stride 0)");
    }
  }
}

/* n == 0, n < 0, negative strides, NULL pointers. */
static void test_batch_arguments(void) {
  int f_i, i, j;
  for (f_i = 0; f_i < API_N_FN; ++f_i) {
    const api_fn *f = &api_table[f_i];
    const slopesim_real *in[API_MAX_IN];
    slopesim_real *out[API_MAX_OUT];
    long stride[API_MAX_IN];
    if (!f->batch) continue;
    for (i = 0; i < f->n_in; ++i) {
      in[i] = ref_input(f->in_name[i]);
      stride[i] = f->in_width[i];
    }
    for (j = 0; j < f->n_out; ++j) out[j] = b_out[j];

    batch_outputs_reset(f);
    CHECK(api_batch_precheck(f, 0, in, stride, out) == SLOPESIM_OK, "contract model: n = 0");
    CHECK(api_batch_precheck(f, 2, in, stride, out) == -1, "contract model: n = 2");
    CHECK_STATUS(f->batch(0, in, stride, out), SLOPESIM_OK, "%s_batch n = 0", f->name);
    for (j = 0; j < f->n_out; ++j)
      CHECK(b_out[j][0] == SENTINEL, "%s_batch n = 0 writes nothing", f->name);
    {
      const slopesim_real *nin[API_MAX_IN] = {NULL, NULL, NULL, NULL, NULL, NULL};
      slopesim_real *nout[API_MAX_OUT] = {NULL, NULL, NULL, NULL};
      CHECK_STATUS(f->batch(0, nin, stride, nout), SLOPESIM_OK, "%s_batch n = 0, NULL pointers", f->name);
      CHECK_STATUS(f->batch(-1, nin, stride, nout), SLOPESIM_E_ARG, "%s_batch n = -1, NULL pointers", f->name);
    }
    CHECK_STATUS(f->batch(-1, in, stride, out), SLOPESIM_E_ARG, "%s_batch n = -1", f->name);
    CHECK_STATUS(f->batch(LONG_MIN, in, stride, out), SLOPESIM_E_ARG, "%s_batch n = LONG_MIN", f->name);
    batch_outputs_reset(f);
    CHECK_STATUS(f->batch(LONG_MAX, in, stride, out), SLOPESIM_E_ARG, "%s_batch n = LONG_MAX", f->name);
    for (j = 0; j < f->n_out; ++j)
      CHECK(b_out[j][0] == SENTINEL, "%s_batch n = LONG_MAX writes nothing", f->name);

    for (i = 0; i < f->n_in; ++i) {
      long keep = stride[i];
      stride[i] = -1;
      batch_outputs_reset(f);
      CHECK(api_batch_precheck(f, 2, in, stride, out) == SLOPESIM_E_ARG, "contract model: stride < 0");
      CHECK_STATUS(f->batch(2, in, stride, out), SLOPESIM_E_ARG, "%s_batch %s_stride = -1", f->name, f->in_name[i]);
      for (j = 0; j < f->n_out; ++j)
        CHECK(api_all_nan(b_out[j], 2 * f->out_width[j]),
              "%s_batch negative stride: output %s not set to NaN", f->name, f->out_name[j]);
      CHECK_STATUS(f->batch(0, in, stride, out), SLOPESIM_E_ARG, "%s_batch n = 0, %s_stride = -1", f->name,
                   f->in_name[i]);
      stride[i] = LONG_MIN;
      CHECK_STATUS(f->batch(2, in, stride, out), SLOPESIM_E_ARG, "%s_batch %s_stride = LONG_MIN", f->name,
                   f->in_name[i]);
      stride[i] = LONG_MAX / 2 + 1; /* (n - 1) * stride overflows a long for n = 3 */
      batch_outputs_reset(f);
      CHECK(api_batch_precheck(f, 3, in, stride, out) == SLOPESIM_E_ARG, "contract model: stride overflow");
      CHECK_STATUS(f->batch(3, in, stride, out), SLOPESIM_E_ARG, "%s_batch %s_stride overflowing", f->name,
                   f->in_name[i]);
      for (j = 0; j < f->n_out; ++j)
        CHECK(api_all_nan(b_out[j], 3 * f->out_width[j]),
              "%s_batch overflowing stride: output %s not set to NaN", f->name, f->out_name[j]);
      stride[i] = keep;
    }
    for (i = 0; i < f->n_in; ++i) {
      const slopesim_real *keep = in[i];
      in[i] = NULL;
      batch_outputs_reset(f);
      CHECK(api_batch_precheck(f, 2, in, stride, out) == SLOPESIM_E_NULL, "contract model: NULL");
      CHECK_STATUS(f->batch(2, in, stride, out), SLOPESIM_E_NULL, "%s_batch %s = NULL", f->name, f->in_name[i]);
      for (j = 0; j < f->n_out; ++j)
        CHECK(api_all_nan(b_out[j], 2 * f->out_width[j]),
              "%s_batch %s = NULL: output %s not set to NaN", f->name, f->in_name[i], f->out_name[j]);
      in[i] = keep;
    }
    for (j = 0; j < f->n_out; ++j) {
      slopesim_real *keep = out[j];
      int jj;
      out[j] = NULL;
      batch_outputs_reset(f);
      CHECK_STATUS(f->batch(2, in, stride, out), SLOPESIM_E_NULL, "%s_batch %s = NULL", f->name, f->out_name[j]);
      for (jj = 0; jj < f->n_out; ++jj)
        if (jj != j)
          CHECK(api_all_nan(b_out[jj], 2 * f->out_width[jj]),
                "%s_batch %s = NULL: output %s not set to NaN", f->name, f->out_name[j], f->out_name[jj]);
      out[j] = keep;
    }
  }
}

/* A failing sample gets NaN, the others are still right, and the first error is returned. */
static void test_batch_failing_sample(void) {
  int f_i, i, k, order;
  const int n = 6;
  for (f_i = 0; f_i < API_N_FN; ++f_i) {
    const api_fn *f = &api_table[f_i];
    const slopesim_real *in[API_MAX_IN];
    slopesim_real *out[API_MAX_OUT];
    long stride[API_MAX_IN];
    int p_arg = -1, x_arg = -1, ps_arg = -1;
    if (!f->batch) continue;
    /* order 2, 3: as 0, 1 with the bad parameter in the swing vector ps (m0 < 0) */
    for (order = 0; order < 4; ++order) {
      int bad_first, bad_second, want;
      for (i = 0; i < f->n_in; ++i) {
        int w = f->in_width[i];
        memcpy(b_in[i], ref_input(f->in_name[i]), sizeof(double) * (size_t)(w * n));
        in[i] = b_in[i];
        stride[i] = w;
        if (f->in_kind[i] == ARG_PARAMS) p_arg = i;
        else if (f->in_kind[i] == ARG_SWING) ps_arg = i;
        else if (x_arg < 0) x_arg = i;
      }
      if (order >= 2 && ps_arg < 0) break;
      for (i = 0; i < f->n_out; ++i) out[i] = b_out[i];
      /* sample 1 and sample 4 fail; with a parameter vector one of them by E_PARAM */
      bad_first = 1;
      bad_second = 4;
      if (p_arg >= 0) {
        int o1 = order & 1, s_par = o1 ? bad_first : bad_second, s_nf = o1 ? bad_second : bad_first;
        if (order >= 2)
          b_in[ps_arg][s_par * SLOPESIM_NPS + SLOPESIM_PS_M0] = -1.0;
        else
          b_in[p_arg][s_par * SLOPESIM_NP + SLOPESIM_P_M2] = -1.0;
        if (x_arg >= 0)
          b_in[x_arg][s_nf * f->in_width[x_arg] + f->in_width[x_arg] - 1] = o1 ? -inf_v() : nan_v();
        else /* p is the only input (inertial_parameters): the non-finite value goes into p */
          b_in[p_arg][s_nf * SLOPESIM_NP + SLOPESIM_P_CN3] = o1 ? -inf_v() : nan_v();
        want = o1 ? SLOPESIM_E_PARAM : SLOPESIM_E_NONFINITE;
      } else {
        b_in[x_arg][bad_first * f->in_width[x_arg]] = order ? inf_v() : nan_v();
        b_in[f->n_in - 1][bad_second * f->in_width[f->n_in - 1]] = nan_v();
        want = SLOPESIM_E_NONFINITE;
      }
      batch_outputs_reset(f);
      CHECK_STATUS(f->batch(n, in, stride, out), want, "%s_batch with failing samples (order %d)", f->name, order);
      for (k = 0; k < n; ++k) {
        if (k == bad_first || k == bad_second) {
          int j;
          for (j = 0; j < f->n_out; ++j)
            CHECK(api_all_nan(out[j] + (long)k * f->out_width[j], f->out_width[j]),
                  "%s_batch failing sample %d: %s not NaN", f->name, k, f->out_name[j]);
        } else {
          check_batch_sample(f, out, k, k, "batch (other samples)");
        }
      }
    }
  }
}

/* The one-state error contract, for every function and every argument. */
static void test_error_contract(void) {
  int f_i, i, j, e, v;
  slopesim_real bad[3];
  bad[0] = nan_v();
  bad[1] = inf_v();
  bad[2] = -inf_v();
  for (f_i = 0; f_i < API_N_FN; ++f_i) {
    const api_fn *f = &api_table[f_i];
    int p_arg = -1, ps_arg = -1, aux;
    call_args a;
    for (i = 0; i < f->n_in; ++i) {
      if (f->in_kind[i] == ARG_PARAMS) p_arg = i;
      if (f->in_kind[i] == ARG_SWING) ps_arg = i;
    }
    for (aux = 0; aux < (f->kind == API_IK ? 2 : 1); ++aux) {
      /* NULL inputs (by-value scalars cannot be NULL) */
      for (i = 0; i < f->n_in; ++i) {
        if (f->in_kind[i] == ARG_SCALAR) continue;
        args_from_case(f, 0, &a);
        a.in[i] = NULL;
        CHECK_STATUS(call_checked(f, &a, aux), SLOPESIM_E_NULL, "%s(%s = NULL)", f->name, f->in_name[i]);
        CHECK(outputs_all_nan(f, &a), "%s(%s = NULL): outputs not NaN", f->name, f->in_name[i]);
        /* NULL wins over a non-finite input elsewhere */
        for (j = 0; j < f->n_in; ++j) {
          if (j == i) continue;
          args_from_case(f, 0, &a);
          a.in[i] = NULL;
          a.in_buf[j][0] = nan_v();
          CHECK_STATUS(call_checked(f, &a, aux), SLOPESIM_E_NULL, "%s(%s = NULL, %s NaN)", f->name,
                       f->in_name[i], f->in_name[j]);
          CHECK(outputs_all_nan(f, &a), "%s(%s = NULL, %s NaN): outputs not NaN", f->name, f->in_name[i],
                f->in_name[j]);
        }
      }
      /* NULL outputs */
      for (j = 0; j < f->n_out; ++j) {
        args_from_case(f, 0, &a);
        a.out[j] = NULL;
        if (f->out_optional[j]) {
          CHECK_STATUS(call_checked(f, &a, aux), SLOPESIM_OK, "%s(%s = NULL) (optional)", f->name, f->out_name[j]);
          check_outputs(f, &a, 0, aux, "optional output NULL");
        } else {
          CHECK_STATUS(call_checked(f, &a, aux), SLOPESIM_E_NULL, "%s(%s = NULL)", f->name, f->out_name[j]);
          CHECK(outputs_all_nan(f, &a), "%s(%s = NULL): other outputs not NaN", f->name, f->out_name[j]);
        }
      }
      /* NaN, +inf, -inf in every element of every input, p included */
      for (i = 0; i < f->n_in; ++i) {
        for (e = 0; e < f->in_width[i]; ++e) {
          for (v = 0; v < 3; ++v) {
            args_from_case(f, 1, &a);
            a.in_buf[i][e] = bad[v];
            CHECK_STATUS(call_checked(f, &a, aux), SLOPESIM_E_NONFINITE, "%s(%s[%d] = %g)", f->name,
                         f->in_name[i], e, (double)bad[v]);
            CHECK(outputs_all_nan(f, &a), "%s(%s[%d] = %g): outputs not NaN", f->name, f->in_name[i], e,
                  (double)bad[v]);
            if (p_arg >= 0 && i != p_arg) {  /* non-finite wins over a bad parameter */
              a.in_buf[p_arg][SLOPESIM_P_L2] = -1;
              CHECK_STATUS(call_checked(f, &a, aux), SLOPESIM_E_NONFINITE, "%s(%s[%d] = %g, L2 < 0)", f->name,
                           f->in_name[i], e, (double)bad[v]);
            }
            if (ps_arg >= 0 && i != ps_arg) {  /* ... and over a bad swing parameter */
              a.in_buf[ps_arg][SLOPESIM_PS_I0] = -1;
              CHECK_STATUS(call_checked(f, &a, aux), SLOPESIM_E_NONFINITE, "%s(%s[%d] = %g, I0 < 0)", f->name,
                           f->in_name[i], e, (double)bad[v]);
            }
          }
        }
      }
      /* out-of-range parameters */
      if (p_arg >= 0) {
        static const struct { int idx; double val; } badp[] = {
          {SLOPESIM_P_M1, 0.0}, {SLOPESIM_P_M2, -1.0}, {SLOPESIM_P_M3, -0.0}, {SLOPESIM_P_L1, 0.0},
          {SLOPESIM_P_L2, -1e-300}, {SLOPESIM_P_L3, -2.0}, {SLOPESIM_P_I1, -1.0}, {SLOPESIM_P_I2, -1e-300},
          {SLOPESIM_P_I3, -5e-324},
        };
        size_t b;
        for (b = 0; b < sizeof badp / sizeof badp[0]; ++b) {
          args_from_case(f, 2, &a);
          a.in_buf[p_arg][badp[b].idx] = (slopesim_real)badp[b].val;
          CHECK_STATUS(call_checked(f, &a, aux), SLOPESIM_E_PARAM, "%s(p[%d] = %g)", f->name, badp[b].idx,
                       badp[b].val);
          CHECK(outputs_all_nan(f, &a), "%s(p[%d] = %g): outputs not NaN", f->name, badp[b].idx, badp[b].val);
        }
        /* zero inertias are valid */
        args_from_case(f, 2, &a);
        a.in_buf[p_arg][SLOPESIM_P_I1] = a.in_buf[p_arg][SLOPESIM_P_I2] = a.in_buf[p_arg][SLOPESIM_P_I3] = 0;
        CHECK_STATUS(call_checked(f, &a, aux), SLOPESIM_OK, "%s(I = 0)", f->name);
      }
      /* out-of-range swing parameters: E_PARAM, exactly as a bad p (and with the same precedence) */
      if (ps_arg >= 0) {
        static const struct { int idx; double val; } badps[] = {
          {SLOPESIM_PS_IA1, -1.0}, {SLOPESIM_PS_IA2, -1e-300}, {SLOPESIM_PS_IA3, -5e-324}, {SLOPESIM_PS_IT1, -2.0},
          {SLOPESIM_PS_IT2, -1e-300}, {SLOPESIM_PS_IT3, -5e-324}, {SLOPESIM_PS_M0, -1.0}, {SLOPESIM_PS_M0, -5e-324},
          {SLOPESIM_PS_I0, -1e-300}, {SLOPESIM_PS_I0, -1e300},
        };
        size_t b;
        for (b = 0; b < sizeof badps / sizeof badps[0]; ++b) {
          args_from_case(f, 2, &a);
          a.in_buf[ps_arg][badps[b].idx] = (slopesim_real)badps[b].val;
          CHECK_STATUS(call_checked(f, &a, aux), SLOPESIM_E_PARAM, "%s(ps[%d] = %g)", f->name, badps[b].idx,
                       badps[b].val);
          CHECK(outputs_all_nan(f, &a), "%s(ps[%d] = %g): outputs not NaN", f->name, badps[b].idx, badps[b].val);
          a.in_buf[p_arg][SLOPESIM_P_M1] = 0;  /* and a bad p as well: still E_PARAM */
          CHECK_STATUS(call_checked(f, &a, aux), SLOPESIM_E_PARAM, "%s(ps[%d] = %g, m1 = 0)", f->name, badps[b].idx,
                       badps[b].val);
          a.in_buf[p_arg][SLOPESIM_P_M1] = nan_v();  /* a non-finite p wins over a bad ps */
          CHECK_STATUS(call_checked(f, &a, aux), SLOPESIM_E_NONFINITE, "%s(ps[%d] = %g, m1 NaN)", f->name,
                       badps[b].idx, badps[b].val);
          CHECK(outputs_all_nan(f, &a), "%s(ps[%d] = %g, m1 NaN): outputs not NaN", f->name, badps[b].idx,
                badps[b].val);
          for (i = 0; i < f->n_in; ++i) {  /* a NULL input wins over both */
            if (f->in_kind[i] == ARG_SCALAR) continue;
            args_from_case(f, 2, &a);
            a.in_buf[ps_arg][badps[b].idx] = (slopesim_real)badps[b].val;
            a.in[i] = NULL;
            CHECK_STATUS(call_checked(f, &a, aux), SLOPESIM_E_NULL, "%s(ps[%d] = %g, %s = NULL)", f->name,
                         badps[b].idx, badps[b].val, f->in_name[i]);
          }
        }
        /* a bad p with a valid ps: E_PARAM (above); NaN in ps with a bad p: E_NONFINITE */
        args_from_case(f, 2, &a);
        a.in_buf[ps_arg][SLOPESIM_PS_X0] = inf_v();
        a.in_buf[p_arg][SLOPESIM_P_L1] = -1;
        CHECK_STATUS(call_checked(f, &a, aux), SLOPESIM_E_NONFINITE, "%s(x0 = inf, L1 < 0)", f->name);
        /* the boundary values are valid: zero (and -0.0) inertias and mass; the swing body's CoM anywhere */
        args_from_case(f, 2, &a);
        for (e = 0; e < 6; ++e) a.in_buf[ps_arg][e] = e % 2 ? 0.0 : -0.0;
        a.in_buf[ps_arg][SLOPESIM_PS_M0] = -0.0;
        a.in_buf[ps_arg][SLOPESIM_PS_I0] = 0.0;
        a.in_buf[ps_arg][SLOPESIM_PS_X0] = -40;
        a.in_buf[ps_arg][SLOPESIM_PS_Z0] = 25;
        CHECK_STATUS(call_checked(f, &a, aux), SLOPESIM_OK, "%s(ia = it = m0 = I0 = 0, x0 = -40, z0 = 25)", f->name);
        a.in_buf[ps_arg][SLOPESIM_PS_M0] = 4.9406564584124654e-324;  /* a subnormal mass is >= 0 */
        a.in_buf[ps_arg][SLOPESIM_PS_X0] = -0.0;
        a.in_buf[ps_arg][SLOPESIM_PS_Z0] = -3;
        CHECK_STATUS(call_checked(f, &a, aux), SLOPESIM_OK, "%s(m0 subnormal, x0 = -0, z0 < 0)", f->name);
      }
    }
  }
}

/* E_RESULT: overflow, and a singular inertia matrix in the forward dynamics. */
static void test_result_errors(void) {
  slopesim_real p[SLOPESIM_NP], q[3] = {0.3, -0.6, 0.2}, qd[3] = {0.1, 0.2, -0.3}, tau[3] = {0, 0, 0};
  slopesim_real gs[3] = {-1e300, 0, -1e300}, G[3], D[9], h[3], qdd[3], T, V;
  memcpy(p, ref_in_p, sizeof p);
  p[SLOPESIM_P_M1] = p[SLOPESIM_P_M2] = p[SLOPESIM_P_M3] = 1e300;
  CHECK_STATUS(slopesim_gravity_torque(q, p, gs, G), SLOPESIM_E_RESULT, "G overflow");
  CHECK(api_all_nan(G, 3), "G overflow: NaN");
  CHECK_STATUS(slopesim_potential_energy(q, p, gs, &V), SLOPESIM_E_RESULT, "V overflow");
  CHECK(isnan(V), "V overflow: NaN");
  p[SLOPESIM_P_L1] = p[SLOPESIM_P_L2] = p[SLOPESIM_P_L3] = 1e10;
  p[SLOPESIM_P_C1] = p[SLOPESIM_P_C2] = p[SLOPESIM_P_C3] = 1e10;
  CHECK_STATUS(slopesim_inertia_matrix(q, p, D), SLOPESIM_E_RESULT, "D overflow");
  CHECK(api_all_nan(D, 9), "D overflow: NaN");
  CHECK_STATUS(slopesim_all_terms(q, qd, p, gs, D, h, G), SLOPESIM_E_RESULT, "all_terms overflow");
  CHECK(api_all_nan(D, 9) && api_all_nan(h, 3) && api_all_nan(G, 3), "all_terms overflow: NaN");
  CHECK_STATUS(slopesim_kinetic_energy(q, qd, p, &T), SLOPESIM_E_RESULT, "T overflow");
  /* the identification functions overflow too: a huge qdd times L^2, qd^2, L^2 M, g^S near DBL_MAX */
  {
    slopesim_real Y[36], Yb[27], YG[18], YT[12], YV[12], pi[12], beta[9], qddh[3] = {1e300, -1e300, 1e300};
    slopesim_real qdh[3] = {1e200, 1e200, -1e200}, gsh[3] = {DBL_MAX, 0, DBL_MAX}, ql[3] = {0.7, 0.1, 0.2};
    CHECK_STATUS(slopesim_regressor(q, qd, qddh, p, gs, Y), SLOPESIM_E_RESULT, "Y overflow");
    CHECK(api_all_nan(Y, 36), "Y overflow: NaN");
    CHECK_STATUS(slopesim_base_regressor(q, qd, qddh, p, gs, Yb), SLOPESIM_E_RESULT, "Y_b overflow");
    CHECK(api_all_nan(Yb, 27), "Y_b overflow: NaN");
    CHECK_STATUS(slopesim_gravity_regressor(ql, gsh, YG), SLOPESIM_E_RESULT, "Y_G overflow");
    CHECK(api_all_nan(YG, 18), "Y_G overflow: NaN");
    CHECK_STATUS(slopesim_energy_regressor(q, qdh, p, gs, YT, YV), SLOPESIM_E_RESULT, "Y_T overflow");
    CHECK(api_all_nan(YT, 12) && api_all_nan(YV, 12), "Y_T overflow: Y_T and Y_V NaN");
    CHECK_STATUS(slopesim_inertial_parameters(p, pi, beta), SLOPESIM_E_RESULT, "pi overflow");
    CHECK(api_all_nan(pi, 12) && api_all_nan(beta, 9), "pi overflow: pi and beta NaN");
  }
  /* tool link with its CoM on its joint and no inertia: D row/column 3 vanish, D is singular */
  memcpy(p, ref_in_p, sizeof p);
  p[SLOPESIM_P_C3] = 0;
  p[SLOPESIM_P_I3] = 0;
  gs[0] = 0;
  gs[2] = -9.81;
  CHECK_STATUS(slopesim_inertia_matrix(q, p, D), SLOPESIM_OK, "singular D itself is finite");
  CHECK(D[8] == 0 && D[2] == 0 && D[5] == 0, "c3 = I3 = 0: D[:, 2] = 0 (%g %g %g)", D[2], D[5], D[8]);
  CHECK_STATUS(slopesim_forward_dynamics(q, qd, tau, p, gs, qdd), SLOPESIM_E_RESULT, "singular D");
  CHECK(api_all_nan(qdd, 3), "singular D: qdd NaN");
  /* the gravity-only update passes E_RESULT on, g_s becomes NaN too */
  memcpy(p, ref_in_p, sizeof p);
  p[SLOPESIM_P_M1] = p[SLOPESIM_P_M2] = p[SLOPESIM_P_M3] = 1e300;
  CHECK_STATUS(slopesim_gravity_update(q, p, 0.1, 0.1, 0, 1e300, G, gs), SLOPESIM_E_RESULT, "update overflow");
  CHECK(api_all_nan(G, 3) && api_all_nan(gs, 3), "update overflow: G and g_s NaN");
}

/* ---------------------------------------------------------------- identities */
static void matvec(const slopesim_real *M, const slopesim_real *x, slopesim_real *y) {
  int i;
  for (i = 0; i < 3; ++i) y[i] = M[i] * x[0] + M[3 + i] * x[1] + M[6 + i] * x[2];  /* column-major */
}

static double vmax3(const slopesim_real *a, const slopesim_real *b, const slopesim_real *c) {
  double m = 0;
  int i;
  for (i = 0; i < 3; ++i) {
    if (fabs(a[i]) > m) m = fabs(a[i]);
    if (b && fabs(b[i]) > m) m = fabs(b[i]);
    if (c && fabs(c[i]) > m) m = fabs(c[i]);
  }
  return m;
}

static void test_identities(void) {
  int k, i, j;
  for (k = 0; k < REF_N; ++k) {
    const slopesim_real *q = ref_in_q + 3 * k, *qd = ref_in_qd + 3 * k, *tau = ref_in_tau + 3 * k;
    const slopesim_real *p = ref_in_p + SLOPESIM_NP * k, *gs = ref_in_g_s + 3 * k;
    slopesim_real zero[3] = {0, 0, 0}, D[9], h[3], h0[3], C[9], Cqd[3], G[3], qdd[3], Dq[3], T, V;
    slopesim_real D2[9], h2[3], G2[3], gs2[3], G_2g[3], res[3], xt[2], Jt[6], phi, pc[9], J1[9], J2[9], J3[9];
    double scale, dT;
    CHECK_STATUS(slopesim_inertia_matrix(q, p, D), SLOPESIM_OK, "D case %d", k);
    CHECK_STATUS(slopesim_coriolis_vector(q, qd, p, h), SLOPESIM_OK, "h case %d", k);
    CHECK_STATUS(slopesim_coriolis_vector(q, zero, p, h0), SLOPESIM_OK, "h(q, 0) case %d", k);
    CHECK_STATUS(slopesim_coriolis_matrix(q, qd, p, C), SLOPESIM_OK, "C case %d", k);
    CHECK_STATUS(slopesim_gravity_torque(q, p, gs, G), SLOPESIM_OK, "G case %d", k);
    CHECK_STATUS(slopesim_forward_dynamics(q, qd, tau, p, gs, qdd), SLOPESIM_OK, "qdd case %d", k);
    CHECK_STATUS(slopesim_kinetic_energy(q, qd, p, &T), SLOPESIM_OK, "T case %d", k);
    CHECK_STATUS(slopesim_all_terms(q, qd, p, gs, D2, h2, G2), SLOPESIM_OK, "all_terms case %d", k);
    /* D symmetric positive definite (leading minors) */
    for (i = 0; i < 3; ++i)
      for (j = 0; j < i; ++j)
        CHECK(fabs(D[3 * j + i] - D[3 * i + j]) <= 1e-14 * fabs(D[0]), "D symmetric case %d (%d,%d)", k, i, j);
    {
      double m1 = D[0], m2 = D[0] * D[4] - D[1] * D[3];
      double m3 = D[0] * (D[4] * D[8] - D[7] * D[5]) - D[3] * (D[1] * D[8] - D[7] * D[2]) +
                  D[6] * (D[1] * D[5] - D[4] * D[2]);
      CHECK(m1 > 0 && m2 > 0 && m3 > 0, "D positive definite case %d (minors %g %g %g)", k, m1, m2, m3);
    }
    /* h(q, 0) = 0 exactly: every term is quadratic in qd */
    CHECK(h0[0] == 0 && h0[1] == 0 && h0[2] == 0, "h(q, 0) = 0 case %d: %g %g %g", k, h0[0], h0[1], h0[2]);
    /* C qd = h */
    matvec(C, qd, Cqd);
    scale = vmax3(h, NULL, NULL) + 1e-300;
    for (i = 0; i < 3; ++i) CHECK(fabs(Cqd[i] - h[i]) <= 1e-12 * scale, "C qd = h case %d [%d]", k, i);
    /* T = qd' D qd / 2 */
    matvec(D, qd, Dq);
    dT = 0.5 * (qd[0] * Dq[0] + qd[1] * Dq[1] + qd[2] * Dq[2]);
    CHECK(fabs(dT - T) <= 1e-12 * fabs(T), "T = qd'D qd/2 case %d: %.17g vs %.17g", k, T, dT);
    /* D qdd + h + G = tau */
    matvec(D, qdd, res);
    scale = vmax3(tau, h, G) + vmax3(res, NULL, NULL);
    for (i = 0; i < 3; ++i)
      CHECK(fabs(res[i] + h[i] + G[i] - tau[i]) <= 1e-11 * scale, "D qdd + h + G = tau case %d [%d]", k, i);
    /* all_terms is the three separate terms (shared subexpressions: not bitwise) */
    {
      double eD = 0, eh = 0, eG = 0, sD = 0, sh = 0, sG = 0;
      for (i = 0; i < 9; ++i) {
        eD = fmax(eD, fabs(D[i] - D2[i]));
        sD = fmax(sD, fabs(D[i]));
      }
      for (i = 0; i < 3; ++i) {
        eh = fmax(eh, fabs(h[i] - h2[i]));
        sh = fmax(sh, fabs(h[i]));
        eG = fmax(eG, fabs(G[i] - G2[i]));
        sG = fmax(sG, fabs(G[i]));
      }
      CHECK(eD <= 1e-13 * sD && eh <= 1e-13 * sh && eG <= 1e-13 * sG,
            "all_terms == (D, h, G) case %d: %.3g %.3g %.3g", k, eD / sD, eh / sh, eG / sG);
    }
    /* G linear in g^S */
    for (i = 0; i < 3; ++i) gs2[i] = 2 * gs[i];
    CHECK_STATUS(slopesim_gravity_torque(q, p, gs2, G_2g), SLOPESIM_OK, "G(2 g_s) case %d", k);
    for (i = 0; i < 3; ++i) CHECK(fabs(G_2g[i] - 2 * G[i]) <= 1e-13 * vmax3(G, NULL, NULL), "G linear case %d", k);
    /* G = dV/dq, J_tool = dx_tool/dq, phi_tool = q1 + q2 + q3: central differences */
    CHECK_STATUS(slopesim_tool_kinematics(q, p, xt, Jt, &phi), SLOPESIM_OK, "tool case %d", k);
    CHECK(fabs(phi - (q[0] + q[1] + q[2])) <= 1e-14 * (fabs(q[0]) + fabs(q[1]) + fabs(q[2])),
          "phi_tool = q1 + q2 + q3 case %d", k);
    CHECK_STATUS(slopesim_com_kinematics(q, p, pc, J1, J2, J3), SLOPESIM_OK, "com case %d", k);
    CHECK(J1[3] == 0 && J1[6] == 0 && J2[6] == 0, "CoM Jacobians: link k does not move with joints > k (%d)", k);
    for (j = 0; j < 3; ++j) {
      const double hstep = 1e-6;
      slopesim_real qp[3], qm[3], Vp, Vm, xp[2], xm[2], Jd[6], ph;
      memcpy(qp, q, sizeof qp);
      memcpy(qm, q, sizeof qm);
      qp[j] += hstep;
      qm[j] -= hstep;
      CHECK_STATUS(slopesim_potential_energy(qp, p, gs, &Vp), SLOPESIM_OK, "V+ case %d", k);
      CHECK_STATUS(slopesim_potential_energy(qm, p, gs, &Vm), SLOPESIM_OK, "V- case %d", k);
      CHECK(fabs((Vp - Vm) / (2 * hstep) - G[j]) <= 1e-6 * (vmax3(G, NULL, NULL) + 1),
            "G = dV/dq case %d joint %d: %.9g vs %.9g", k, j, (Vp - Vm) / (2 * hstep), G[j]);
      CHECK_STATUS(slopesim_tool_kinematics(qp, p, xp, Jd, &ph), SLOPESIM_OK, "x+ case %d", k);
      CHECK_STATUS(slopesim_tool_kinematics(qm, p, xm, Jd, &ph), SLOPESIM_OK, "x- case %d", k);
      for (i = 0; i < 2; ++i)
        CHECK(fabs((xp[i] - xm[i]) / (2 * hstep) - Jt[2 * j + i]) <= 1e-7, "J_tool case %d (%d,%d)", k, i, j);
    }
    /* T and V are scalars consistent with the energy functions of the batch form: V(0 gravity) = 0 */
    CHECK_STATUS(slopesim_potential_energy(q, p, zero, &V), SLOPESIM_OK, "V(g = 0) case %d", k);
    CHECK(V == 0, "V(g_s = 0) = 0 case %d", k);
  }
}

static void test_gravity(void) {
  int k, i;
  for (k = 0; k < REF_N; ++k) {
    const slopesim_real *q = ref_in_q + 3 * k, *p = ref_in_p + SLOPESIM_NP * k;
    slopesim_real pitch = ref_in_pitch[k], roll = ref_in_roll[k], swing = ref_in_swing[k], g = ref_in_g[k];
    slopesim_real gs[3], gs_u[3], G[3], G_u[3], G_u2[3], R[9], gs_r[3];
    double ca = cos(pitch), sa = sin(pitch), cr = cos(roll), sr = sin(roll), n2;
    /* gravity_update == gravity_swing_from_pitch_roll, then gravity_torque (bitwise) */
    CHECK_STATUS(slopesim_gravity_swing_from_pitch_roll(pitch, roll, swing, g, gs), SLOPESIM_OK, "g_s case %d", k);
    CHECK_STATUS(slopesim_gravity_torque(q, p, gs, G), SLOPESIM_OK, "G case %d", k);
    CHECK_STATUS(slopesim_gravity_update(q, p, pitch, roll, swing, g, G_u, gs_u), SLOPESIM_OK, "update case %d", k);
    CHECK(same_or_both_nan(G, G_u, 3) && same_or_both_nan(gs, gs_u, 3), "update == swing + torque case %d", k);
    CHECK_STATUS(slopesim_gravity_update(q, p, pitch, roll, swing, g, G_u2, NULL), SLOPESIM_OK, "update g_s NULL");
    CHECK(same_or_both_nan(G, G_u2, 3), "update with g_s = NULL case %d", k);
    /* |g_s| = g; R_B^W = R_y(-pitch) R_x(roll) gives the same g_s through the rotation form */
    n2 = gs[0] * gs[0] + gs[1] * gs[1] + gs[2] * gs[2];
    CHECK(fabs(sqrt(n2) - g) <= 1e-14 * g, "|g_s| = g case %d", k);
    /* R_y(-a) = [[ca, 0, -sa], [0, 1, 0], [sa, 0, ca]], R_x(r) = [[1, 0, 0], [0, cr, -sr], [0, sr, cr]] */
    R[0] = ca; R[3] = -sa * sr; R[6] = -sa * cr;
    R[1] = 0;  R[4] = cr;       R[7] = -sr;
    R[2] = sa; R[5] = ca * sr;  R[8] = ca * cr;
    CHECK_STATUS(slopesim_gravity_swing_from_rotation(R, swing, g, gs_r), SLOPESIM_OK, "g_s(R) case %d", k);
    for (i = 0; i < 3; ++i) CHECK(fabs(gs_r[i] - gs[i]) <= 1e-13 * g, "g_s(R(pitch, roll)) == g_s(pitch, roll) %d", k);
  }
  /* level ground: g_s = (0, 0, -g); nose up by pi/2 at swing 0: g_s = (-g, 0, 0) */
  {
    slopesim_real gs[3];
    CHECK_STATUS(slopesim_gravity_swing_from_pitch_roll(0, 0, 0, 9.81, gs), SLOPESIM_OK, "level");
    CHECK(gs[0] == 0 && gs[1] == 0 && gs[2] == -9.81, "level: g_s = (0, 0, -g)");
    CHECK_STATUS(slopesim_gravity_swing_from_pitch_roll(PI / 2, 0, 0, 9.81, gs), SLOPESIM_OK, "pitch 90");
    CHECK(fabs(gs[0] + 9.81) < 1e-14 && fabs(gs[1]) < 1e-14 && fabs(gs[2]) < 1e-14, "pitch 90 deg");
  }
  /* errors of gravity_update: g_s NaN too; precedence: NULL pointers before non-finite attitude */
  {
    const slopesim_real *q = ref_in_q, *p = ref_in_p;
    slopesim_real G[3], gs[3], pb[SLOPESIM_NP];
    fill(gs, 3, SENTINEL);
    CHECK_STATUS(slopesim_gravity_update(q, p, nan_v(), 0, 0, 9.81, G, gs), SLOPESIM_E_NONFINITE, "pitch NaN");
    CHECK(api_all_nan(G, 3) && api_all_nan(gs, 3), "pitch NaN: G, g_s NaN");
    CHECK_STATUS(slopesim_gravity_update(NULL, p, 0, nan_v(), 0, 9.81, G, gs), SLOPESIM_E_NULL,
                 "roll NaN, q NULL (pointers are checked first)");
    CHECK(api_all_nan(G, 3) && api_all_nan(gs, 3), "q NULL: G, g_s NaN");
    CHECK_STATUS(slopesim_gravity_update(q, p, 0, 0, 0, 9.81, NULL, gs), SLOPESIM_E_NULL, "G NULL");
    CHECK(api_all_nan(gs, 3), "G NULL: g_s NaN");
    CHECK_STATUS(slopesim_gravity_update(q, NULL, 0, 0, 0, 9.81, NULL, NULL), SLOPESIM_E_NULL, "all NULL");
    memcpy(pb, p, sizeof pb);
    pb[SLOPESIM_P_M3] = 0;
    fill(gs, 3, SENTINEL);
    CHECK_STATUS(slopesim_gravity_update(q, pb, 0, 0, 0, 9.81, G, gs), SLOPESIM_E_PARAM, "m3 = 0");
    CHECK(api_all_nan(G, 3) && api_all_nan(gs, 3), "m3 = 0: G, g_s NaN");
  }
}

static double wrap(double a) { return atan2(sin(a), cos(a)); }

static void test_inverse_kinematics(void) {
  int k, i;
  for (k = 0; k < REF_N; ++k) {
    const slopesim_real *q = ref_in_q + 3 * k, *p = ref_in_p + SLOPESIM_NP * k;
    slopesim_real xt[2], Jt[6], phi, qi[3], xt2[2], phi2;
    int branch;
    CHECK_STATUS(slopesim_tool_kinematics(q, p, xt, Jt, &phi), SLOPESIM_OK, "FK case %d", k);
    branch = sin(q[1]) <= 0 ? SLOPESIM_BRANCH_UP : SLOPESIM_BRANCH_DOWN;
    CHECK_STATUS(slopesim_inverse_kinematics(xt, phi, p, branch, qi), SLOPESIM_OK, "IK(FK(q)) case %d", k);
    /* IK(FK(q)) == q modulo 2 pi (the angles come back wrapped into (-pi, pi]) */
    for (i = 0; i < 3; ++i)
      CHECK(fabs(wrap(qi[i] - q[i])) <= 1e-7, "IK(FK(q)) == q case %d joint %d: %.17g vs %.17g", k, i, qi[i], q[i]);
    for (i = 0; i < 3; ++i) CHECK(fabs(qi[i]) <= PI, "IK angles in [-pi, pi] case %d", k);
    /* and FK(IK(x)) == x to working precision, even near the stretched singularity */
    CHECK_STATUS(slopesim_tool_kinematics(qi, p, xt2, Jt, &phi2), SLOPESIM_OK, "FK(IK) case %d", k);
    CHECK(fabs(xt2[0] - xt[0]) <= 1e-12 * (fabs(xt[0]) + fabs(xt[1])) &&
          fabs(xt2[1] - xt[1]) <= 1e-12 * (fabs(xt[0]) + fabs(xt[1])), "FK(IK(x)) == x case %d", k);
    CHECK(fabs(wrap(phi2 - phi)) <= 1e-13, "FK(IK(x)) tool angle case %d", k);
    /* the two branches: q2 <= 0 and q2 >= 0 */
    CHECK_STATUS(slopesim_inverse_kinematics(xt, phi, p, SLOPESIM_BRANCH_UP, qi), SLOPESIM_OK, "up %d", k);
    CHECK(qi[1] <= 0, "branch UP: q2 <= 0 case %d", k);
    CHECK_STATUS(slopesim_inverse_kinematics(xt, phi, p, SLOPESIM_BRANCH_DOWN, qi), SLOPESIM_OK, "down %d", k);
    CHECK(qi[1] >= 0, "branch DOWN: q2 >= 0 case %d", k);
  }
  {
    const slopesim_real *p = ref_in_p;  /* E20 */
    slopesim_real L1 = p[SLOPESIM_P_L1], L2 = p[SLOPESIM_P_L2], L3 = p[SLOPESIM_P_L3];
    slopesim_real bx = p[SLOPESIM_P_BX], bz = p[SLOPESIM_P_BZ], x[2], q[3], pb[SLOPESIM_NP];
    static const int bad_branch[] = {-1, 2, 42, INT_MIN, INT_MAX};
    size_t b;
    /* out of reach: too far, and too near (wrist on the boom pivot, |L1 - L2| > 0) */
    x[0] = 100;
    x[1] = 0;
    fill(q, 3, SENTINEL);
    CHECK_STATUS(slopesim_inverse_kinematics(x, 0, p, SLOPESIM_BRANCH_UP, q), SLOPESIM_E_UNREACHABLE, "far");
    CHECK(api_all_nan(q, 3), "unreachable: q NaN");
    x[0] = bx + L3;
    x[1] = bz;
    fill(q, 3, SENTINEL);
    CHECK_STATUS(slopesim_inverse_kinematics(x, 0, p, SLOPESIM_BRANCH_DOWN, q), SLOPESIM_E_UNREACHABLE, "near");
    CHECK(api_all_nan(q, 3), "unreachable (near): q NaN");
    x[0] = 1e300;
    CHECK_STATUS(slopesim_inverse_kinematics(x, 0, p, SLOPESIM_BRANCH_UP, q), SLOPESIM_E_UNREACHABLE, "1e300 m");
    /* just beyond the reach (1e-9 relative, far outside the 1e-12 tolerance on cos q2) */
    x[0] = bx + (L1 + L2) * (1 + 1e-9) + L3;
    x[1] = bz;
    CHECK_STATUS(slopesim_inverse_kinematics(x, 0, p, SLOPESIM_BRANCH_UP, q), SLOPESIM_E_UNREACHABLE, "beyond");
    x[0] = bx + (L1 - L2) * (1 - 1e-9) + L3;
    CHECK_STATUS(slopesim_inverse_kinematics(x, 0, p, SLOPESIM_BRANCH_UP, q), SLOPESIM_E_UNREACHABLE, "inside");
    x[0] = bx + (L1 + L2) * (1 + 1e-14) + L3;  /* within the tolerance: stretched */
    CHECK_STATUS(slopesim_inverse_kinematics(x, 0, p, SLOPESIM_BRANCH_UP, q), SLOPESIM_OK, "stretched + 1e-14");
    /* the reach boundary itself: fully stretched and fully folded are reachable */
    x[0] = bx + L1 + L2 + L3;
    x[1] = bz;
    CHECK_STATUS(slopesim_inverse_kinematics(x, 0, p, SLOPESIM_BRANCH_UP, q), SLOPESIM_OK, "stretched");
    CHECK(fabs(q[0]) < 1e-7 && fabs(q[1]) < 1e-7 && fabs(q[2]) < 1e-7, "stretched: q = 0 (%g %g %g)", q[0], q[1],
          q[2]);
    x[0] = bx + (L1 - L2) + L3;
    CHECK_STATUS(slopesim_inverse_kinematics(x, 0, p, SLOPESIM_BRANCH_DOWN, q), SLOPESIM_OK, "folded");
    CHECK(fabs(fabs(q[1]) - PI) < 1e-7, "folded: |q2| = pi (%g)", q[1]);
    /* a bad branch: E_ARG, also when an input is NaN (the branch is checked first) */
    x[0] = bx + 1.5;
    x[1] = bz - 0.5;
    for (b = 0; b < sizeof bad_branch / sizeof bad_branch[0]; ++b) {
      fill(q, 3, SENTINEL);
      CHECK_STATUS(slopesim_inverse_kinematics(x, 0, p, bad_branch[b], q), SLOPESIM_E_ARG, "branch %d", bad_branch[b]);
      CHECK(api_all_nan(q, 3), "branch %d: q NaN", bad_branch[b]);
      CHECK_STATUS(slopesim_inverse_kinematics(x, nan_v(), p, bad_branch[b], q), SLOPESIM_E_ARG, "branch, NaN");
    }
    CHECK_STATUS(slopesim_inverse_kinematics(x, 0, p, SLOPESIM_BRANCH_UP, NULL), SLOPESIM_E_NULL, "q NULL");
    CHECK_STATUS(slopesim_inverse_kinematics(NULL, 0, p, 7, q), SLOPESIM_E_NULL, "x NULL, bad branch");
    CHECK(api_all_nan(q, 3), "x NULL: q NaN");
    /* parameters: E_PARAM, and non-finite target before a bad parameter */
    memcpy(pb, p, sizeof pb);
    pb[SLOPESIM_P_L2] = 0;
    CHECK_STATUS(slopesim_inverse_kinematics(x, 0, pb, SLOPESIM_BRANCH_UP, q), SLOPESIM_E_PARAM, "L2 = 0");
    CHECK(api_all_nan(q, 3), "L2 = 0: q NaN");
    CHECK_STATUS(slopesim_inverse_kinematics(x, inf_v(), pb, SLOPESIM_BRANCH_UP, q), SLOPESIM_E_NONFINITE,
                 "phi inf, L2 = 0");
    /* the IK checks masses and inertias too, although it does not use them */
    memcpy(pb, p, sizeof pb);
    pb[SLOPESIM_P_M1] = -1;
    CHECK_STATUS(slopesim_inverse_kinematics(x, 0, pb, SLOPESIM_BRANCH_UP, q), SLOPESIM_E_PARAM, "m1 < 0");
  }
}

/* A batch longer than the library's 64-sample blocks, with per-sample parameters and failing
 * samples in later blocks: every sample equals its one-state call (bitwise on the scalar path,
 * to 64 eps of its largest entry on a SIMD one: api_batch_agrees); the failing ones are NaN
 * with the others untouched, and the first error (in sample order) is returned. */
#define MB_N 150
static void test_batch_multiple_blocks(void) {
  static slopesim_real q[MB_N * 3], qd[MB_N * 3], tau[MB_N * 3], p[MB_N * SLOPESIM_NP], gs[MB_N * 3];
  static slopesim_real G[MB_N * 3], qdd[MB_N * 3];
  slopesim_real G1[3], qdd1[3];
  long k;
  int j, st, st1, order;
  for (order = 0; order < 2; ++order) {
    for (k = 0; k < MB_N; ++k) {
      int c = (int)(k % REF_N);
      memcpy(q + 3 * k, ref_in_q + 3 * c, 3 * sizeof q[0]);
      memcpy(qd + 3 * k, ref_in_qd + 3 * c, 3 * sizeof q[0]);
      memcpy(tau + 3 * k, ref_in_tau + 3 * c, 3 * sizeof q[0]);
      memcpy(p + SLOPESIM_NP * k, ref_in_p + SLOPESIM_NP * c, SLOPESIM_NP * sizeof p[0]);
      memcpy(gs + 3 * k, ref_in_g_s + 3 * c, 3 * sizeof q[0]);
    }
    /* block 2: a bad mass; block 3: a NaN joint angle (order 1: the other way round) */
    p[SLOPESIM_NP * (order ? 130 : 70) + SLOPESIM_P_M2] = -1.0;
    q[3 * (order ? 70 : 130) + 1] = nan_v();
    st = slopesim_gravity_torque_batch(MB_N, q, 3, p, SLOPESIM_NP, gs, 3, G);
    CHECK_STATUS(st, order ? SLOPESIM_E_NONFINITE : SLOPESIM_E_PARAM, "gravity_torque_batch, 150 samples");
    st = slopesim_forward_dynamics_batch(MB_N, q, 3, qd, 3, tau, 3, p, SLOPESIM_NP, gs, 3, qdd);
    CHECK_STATUS(st, order ? SLOPESIM_E_NONFINITE : SLOPESIM_E_PARAM, "forward_dynamics_batch, 150 samples");
    for (k = 0; k < MB_N; ++k) {
      int fail = k == 70 || k == 130;
      st1 = slopesim_gravity_torque(q + 3 * k, p + SLOPESIM_NP * k, gs + 3 * k, G1);
      CHECK((st1 != SLOPESIM_OK) == fail, "sample %ld: one-state status %d", k, st1);
      CHECK(fail ? (isnan(G[3 * k]) && isnan(G1[0])) : api_batch_agrees(G + 3 * k, G1, 3, 64 * DBL_EPSILON),
            "gravity_torque_batch sample %ld differs from the one-state call", k);
      slopesim_forward_dynamics(q + 3 * k, qd + 3 * k, tau + 3 * k, p + SLOPESIM_NP * k, gs + 3 * k, qdd1);
      CHECK(fail ? (isnan(qdd[3 * k]) && isnan(qdd1[0])) : api_batch_agrees(qdd + 3 * k, qdd1, 3, 64 * DBL_EPSILON),
            "forward_dynamics_batch sample %ld differs from the one-state call", k);
      for (j = 0; j < 3; ++j)
        CHECK(!fail || (isnan(G[3 * k + j]) && isnan(qdd[3 * k + j])), "failing sample %ld not NaN", k);
    }
  }
}

/* Nearly singular D (point masses, I = 0, and one CoM 2^-k from its pivot): the forward
 * dynamics' pivots cancel, and a last-bit difference of sin/cos decides between a huge qdd and
 * SLOPESIM_E_RESULT.  A batch (SIMD kernels on x86-64) must give every sample the one-state
 * status and NaN pattern (the SIMD kernels hand such lanes to the scalar ones). */
#define NS_N 64
static void test_batch_near_singular(void) {
  static const slopesim_real p0[SLOPESIM_NP] = {119.285, 51.290, 15.0, 0.729, 0.476, 0.319, 1.620, 1.190,
                                                0.638, 0, 0, 0, 0.746, 0.551, 0, 0, 0};
  static slopesim_real q[NS_N * 3], qd[NS_N * 3], tau[NS_N * 3], p[NS_N * SLOPESIM_NP], gs[NS_N * 3], qdd[NS_N * 3];
  slopesim_real one[3];
  unsigned long long r = 20261216ULL;
  long k;
  int trial, j, st, st1, n_err = 0;
  for (trial = 0; trial < 200; ++trial) {
    for (k = 0; k < NS_N; ++k) {
      for (j = 0; j < 3; ++j) {
        r = r * 6364136223846793005ULL + 1442695040888963407ULL;
        q[3 * k + j] = ((double)(r >> 11) * 0x1.0p-53 - 0.5) * 6.4;
        qd[3 * k + j] = ((double)(r >> 13) * 0x1.0p-51 - 1.0) * 3;
        tau[3 * k + j] = ((double)(r >> 12) * 0x1.0p-52 - 0.5) * 1e4;
        gs[3 * k + j] = j == 2 ? -9.81 : ((double)(r >> 14) * 0x1.0p-50 - 0.5) * 4;
      }
      memcpy(p + SLOPESIM_NP * k, p0, sizeof p0);
      p[SLOPESIM_NP * k + SLOPESIM_P_C1 + (int)(r % 3)] = ldexp(1.0, -(int)((r >> 20) % 60));
      if ((r >> 30) & 1) q[3 * k + 2] = 0;
    }
    st = slopesim_forward_dynamics_batch(NS_N, q, 3, qd, 3, tau, 3, p, SLOPESIM_NP, gs, 3, qdd);
    for (k = 0; k < NS_N; ++k) {
      st1 = slopesim_forward_dynamics(q + 3 * k, qd + 3 * k, tau + 3 * k, p + SLOPESIM_NP * k, gs + 3 * k, one);
      n_err += st1 != SLOPESIM_OK;
      CHECK(isnan(qdd[3 * k]) == (st1 != SLOPESIM_OK), "near-singular sample %ld: one-state status %d, "
            "batch qdd[0] = %g", k, st1, (double)qdd[3 * k]);
      if (st1 == SLOPESIM_OK && st == SLOPESIM_OK)
        CHECK(api_batch_agrees(qdd + 3 * k, one, 3, 1e-6), "near-singular sample %ld differs", k);
    }
  }
  CHECK(n_err > 0, "the near-singular family produced no singular sample (%d)", n_err);
}

/* D, h, G and qdd against the INDEPENDENT Newton-Euler references of rnea_vectors.h
 * (tests/reference.py: no code shared with the derivation behind reference_vectors.h), for every
 * case: the separate functions, all_terms, forward_dynamics and their batch forms. */
static const char *const rnea_names[4] = {"D", "h", "G", "qdd"};
/* Tolerances relative to the largest entry of the reference, per output (norm-wise, as RTOL).
 * Measured (gcc 12 x86-64, -O2 and -O3 -march=native -ffp-contract=fast alike): D 3.2e-16,
 * h 2.0e-14 (case 10: q2 = 5e-4 rad, where the centrifugal terms nearly cancel), G 6.5e-16,
 * qdd 1.2e-15 -- the rounding of the two formulations, not a modelling difference. */
static const double rnea_rtol[4] = {1e-14, 1e-12, 1e-14, 1e-13};
static double worst_rnea[4];

static void check_rnea(int which, const slopesim_real *got, int k, const char *what) {
  static const int width[4] = {9, 3, 3, 3};
  static const double *const ref[4] = {rnea_D, rnea_h, rnea_G, rnea_qdd};
  double e = rel_err(got, ref[which] + (long)k * width[which], width[which]);
  if (e > worst_rnea[which]) worst_rnea[which] = e;
  CHECK(e <= rnea_rtol[which], "%s case %d: %s differs from the Newton-Euler reference by %.3g (relative) > %g",
        what, k, rnea_names[which], e, rnea_rtol[which]);
}

static void test_newton_euler(void) {
  static slopesim_real D[REF_N * 9], h[REF_N * 3], G[REF_N * 3], qdd[REF_N * 3];
  int k;
  for (k = 0; k < REF_N; ++k) {
    const slopesim_real *q = ref_in_q + 3 * k, *qd = ref_in_qd + 3 * k, *tau = ref_in_tau + 3 * k;
    const slopesim_real *p = ref_in_p + SLOPESIM_NP * k, *gs = ref_in_g_s + 3 * k;
    slopesim_real D1[9], h1[3], G1[3], qdd1[3];
    CHECK_STATUS(slopesim_inertia_matrix(q, p, D1), SLOPESIM_OK, "D case %d", k);
    CHECK_STATUS(slopesim_coriolis_vector(q, qd, p, h1), SLOPESIM_OK, "h case %d", k);
    CHECK_STATUS(slopesim_gravity_torque(q, p, gs, G1), SLOPESIM_OK, "G case %d", k);
    CHECK_STATUS(slopesim_forward_dynamics(q, qd, tau, p, gs, qdd1), SLOPESIM_OK, "qdd case %d", k);
    check_rnea(0, D1, k, "inertia_matrix");
    check_rnea(1, h1, k, "coriolis_vector");
    check_rnea(2, G1, k, "gravity_torque");
    check_rnea(3, qdd1, k, "forward_dynamics");
    CHECK_STATUS(slopesim_all_terms(q, qd, p, gs, D1, h1, G1), SLOPESIM_OK, "all_terms case %d", k);
    check_rnea(0, D1, k, "all_terms");
    check_rnea(1, h1, k, "all_terms");
    check_rnea(2, G1, k, "all_terms");
  }
  CHECK_STATUS(slopesim_all_terms_batch(REF_N, ref_in_q, 3, ref_in_qd, 3, ref_in_p, SLOPESIM_NP, ref_in_g_s, 3, D, h, G),
               SLOPESIM_OK, "all_terms_batch");
  CHECK_STATUS(slopesim_forward_dynamics_batch(REF_N, ref_in_q, 3, ref_in_qd, 3, ref_in_tau, 3, ref_in_p, SLOPESIM_NP,
                                               ref_in_g_s, 3, qdd), SLOPESIM_OK, "forward_dynamics_batch");
  for (k = 0; k < REF_N; ++k) {
    check_rnea(0, D + 9 * k, k, "all_terms_batch");
    check_rnea(1, h + 3 * k, k, "all_terms_batch");
    check_rnea(2, G + 3 * k, k, "all_terms_batch");
    check_rnea(3, qdd + 3 * k, k, "forward_dynamics_batch");
  }
}

/* ---------------------------------------------------------------- identification */
/* y = M x for a 3 x ncol column-major M */
static void matvec_n(const slopesim_real *M, int ncol, const slopesim_real *x, double y[3]) {
  int i, j;
  for (i = 0; i < 3; ++i) {
    y[i] = 0;
    for (j = 0; j < ncol; ++j) y[i] += (double)M[3 * j + i] * (double)x[j];
  }
}

static double dot_n(const slopesim_real *a, const slopesim_real *b, int n) {
  double s = 0;
  int i;
  for (i = 0; i < n; ++i) s += (double)a[i] * (double)b[i];
  return s;
}

/* beta_G: the entries MXR_k, MZR_k of beta (slopesim_regressor.h orders; GRAVITY_BASE_INDEX in Python) */
static const int grav_base_index[SLOPESIM_NBASE_G] = {0, 1, 3, 4, 6, 7};
/* the columns (mx_k, mz_k, jyy_k) of the standard regressor that the base regressor keeps */
static const int base_cols[SLOPESIM_NBASE] = {1, 2, 3, 5, 6, 7, 9, 10, 11};

/* The regressors against the model they linearise, on every reference case:
 *   Y pi = Y_b beta = D qdd + h + G  (pi, beta from inertial_parameters; D, h, G from all_terms),
 *   Y_G beta_G = G,  Y(q, 0, 0) pi = G,  Y_T pi = T,  Y_V pi = V;
 * the structure: Y_b = the columns (mx, mz, jyy) of Y, Y_b(q, 0, 0) = [Y_G | 0] (no inertia in a
 * static torque), Y and Y_b use only the geometry of p (bitwise the same with other masses, CoMs,
 * inertias), Y_G linear in g^S, Y_T(q, 0) = 0, Y_V(g^S = 0) = 0. */
static void test_regressor_identities(void) {
  int k, i, j;
  for (k = 0; k < REF_N; ++k) {
    const slopesim_real *q = ref_in_q + 3 * k, *qd = ref_in_qd + 3 * k, *qdd = ref_in_qdd + 3 * k;
    const slopesim_real *p = ref_in_p + SLOPESIM_NP * k, *gs = ref_in_g_s + 3 * k;
    slopesim_real pi[SLOPESIM_NPI], beta[SLOPESIM_NBASE], beta_G[SLOPESIM_NBASE_G], D[9], h[3], G[3], T, V;
    slopesim_real Y[3 * SLOPESIM_NPI], Yb[3 * SLOPESIM_NBASE], YG[3 * SLOPESIM_NBASE_G], YT[SLOPESIM_NPI],
        YV[SLOPESIM_NPI], Y0[3 * SLOPESIM_NPI], Yb0[3 * SLOPESIM_NBASE], Y2[3 * SLOPESIM_NPI],
        Yb2[3 * SLOPESIM_NBASE], YG2[3 * SLOPESIM_NBASE_G], YT0[SLOPESIM_NPI], YV0[SLOPESIM_NPI];
    slopesim_real zero[3] = {0, 0, 0}, gs2[3], p2[SLOPESIM_NP];
    double tau[3], t1[3], t2[3], t3[3], t4[3], scale, sY;
    CHECK_STATUS(slopesim_inertial_parameters(p, pi, beta), SLOPESIM_OK, "inertial_parameters case %d", k);
    for (i = 0; i < SLOPESIM_NBASE_G; ++i) beta_G[i] = beta[grav_base_index[i]];
    CHECK_STATUS(slopesim_all_terms(q, qd, p, gs, D, h, G), SLOPESIM_OK, "all_terms case %d", k);
    CHECK_STATUS(slopesim_kinetic_energy(q, qd, p, &T), SLOPESIM_OK, "T case %d", k);
    CHECK_STATUS(slopesim_potential_energy(q, p, gs, &V), SLOPESIM_OK, "V case %d", k);
    CHECK_STATUS(slopesim_regressor(q, qd, qdd, p, gs, Y), SLOPESIM_OK, "Y case %d", k);
    CHECK_STATUS(slopesim_base_regressor(q, qd, qdd, p, gs, Yb), SLOPESIM_OK, "Y_b case %d", k);
    CHECK_STATUS(slopesim_gravity_regressor(q, gs, YG), SLOPESIM_OK, "Y_G case %d", k);
    CHECK_STATUS(slopesim_energy_regressor(q, qd, p, gs, YT, YV), SLOPESIM_OK, "Y_T, Y_V case %d", k);
    CHECK_STATUS(slopesim_regressor(q, zero, zero, p, gs, Y0), SLOPESIM_OK, "Y(q, 0, 0) case %d", k);
    CHECK_STATUS(slopesim_base_regressor(q, zero, zero, p, gs, Yb0), SLOPESIM_OK, "Y_b(q, 0, 0) case %d", k);
    /* tau = D qdd + h + G */
    matvec(D, qdd, gs2);
    for (i = 0; i < 3; ++i) tau[i] = (double)gs2[i] + h[i] + G[i];
    scale = fmax(vmax3(gs2, h, G), 1e-300);
    matvec_n(Y, SLOPESIM_NPI, pi, t1);
    matvec_n(Yb, SLOPESIM_NBASE, beta, t2);
    matvec_n(YG, SLOPESIM_NBASE_G, beta_G, t3);
    matvec_n(Y0, SLOPESIM_NPI, pi, t4);
    for (i = 0; i < 3; ++i) {
      CHECK(fabs(t1[i] - tau[i]) <= 1e-12 * scale, "Y pi = D qdd + h + G case %d [%d]: %.17g vs %.17g", k, i, t1[i],
            tau[i]);
      CHECK(fabs(t2[i] - tau[i]) <= 1e-12 * scale, "Y_b beta = D qdd + h + G case %d [%d]: %.17g vs %.17g", k, i,
            t2[i], tau[i]);
      CHECK(fabs(t3[i] - G[i]) <= 1e-13 * (vmax3(G, NULL, NULL) + 1e-300), "Y_G beta_G = G case %d [%d]", k, i);
      CHECK(fabs(t4[i] - G[i]) <= 1e-13 * (vmax3(G, NULL, NULL) + 1e-300), "Y(q, 0, 0) pi = G case %d [%d]", k, i);
    }
    CHECK(fabs(dot_n(YT, pi, SLOPESIM_NPI) - T) <= 1e-12 * fabs(T), "Y_T pi = T case %d: %.17g vs %.17g", k,
          dot_n(YT, pi, SLOPESIM_NPI), T);
    {
      double sV = 0;
      for (i = 0; i < SLOPESIM_NPI; ++i) sV = fmax(sV, fabs((double)YV[i] * pi[i]));
      CHECK(fabs(dot_n(YV, pi, SLOPESIM_NPI) - V) <= 1e-13 * sV, "Y_V pi = V case %d: %.17g vs %.17g", k,
            dot_n(YV, pi, SLOPESIM_NPI), V);
    }
    /* Y_b is Y's (mx, mz, jyy) columns; at rest it is [Y_G | 0] */
    sY = 0;
    for (i = 0; i < 3 * SLOPESIM_NPI; ++i) sY = fmax(sY, fabs(Y[i]));
    for (j = 0; j < SLOPESIM_NBASE; ++j)
      for (i = 0; i < 3; ++i) {
        CHECK(fabs(Yb[3 * j + i] - Y[3 * base_cols[j] + i]) <= 1e-13 * sY, "Y_b column %d = Y column %d case %d", j,
              base_cols[j], k);
        if (j % 3 == 2)
          CHECK(Yb0[3 * j + i] == 0, "Y_b(q, 0, 0): YYR column %d is 0 case %d (%g)", j, k, Yb0[3 * j + i]);
      }
    for (j = 0; j < SLOPESIM_NBASE_G; ++j)
      for (i = 0; i < 3; ++i)
        CHECK(fabs(Yb0[3 * grav_base_index[j] + i] - YG[3 * j + i]) <= 1e-13 * (max_abs(YG, 18) + 1e-300),
              "Y_b(q, 0, 0) column %d = Y_G column %d case %d", grav_base_index[j], j, k);
    /* only the geometry (L, b) of p enters Y and Y_b */
    memcpy(p2, p, sizeof p2);
    for (i = 0; i < 3; ++i) {
      p2[SLOPESIM_P_M1 + i] *= 3.0;
      p2[SLOPESIM_P_C1 + i] = 0.1 * (i + 1);
      p2[SLOPESIM_P_I1 + i] = 0.0;
      p2[SLOPESIM_P_CN1 + i] = -0.05 * (i + 1);
    }
    CHECK_STATUS(slopesim_regressor(q, qd, qdd, p2, gs, Y2), SLOPESIM_OK, "Y(p2) case %d", k);
    CHECK_STATUS(slopesim_base_regressor(q, qd, qdd, p2, gs, Yb2), SLOPESIM_OK, "Y_b(p2) case %d", k);
    CHECK(!memcmp(Y, Y2, sizeof Y) && !memcmp(Yb, Yb2, sizeof Yb),
          "Y, Y_b depend on p's masses, CoMs or inertias case %d", k);
    /* Y_G linear in g^S (scaling by 2 is exact) */
    for (i = 0; i < 3; ++i) gs2[i] = 2 * gs[i];
    CHECK_STATUS(slopesim_gravity_regressor(q, gs2, YG2), SLOPESIM_OK, "Y_G(2 g_s) case %d", k);
    for (i = 0; i < 3 * SLOPESIM_NBASE_G; ++i) CHECK(YG2[i] == 2 * YG[i], "Y_G linear in g_s case %d [%d]", k, i);
    /* at rest no kinetic energy; without gravity no potential energy */
    CHECK_STATUS(slopesim_energy_regressor(q, zero, p, zero, YT0, YV0), SLOPESIM_OK, "Y_T(q, 0) case %d", k);
    for (i = 0; i < SLOPESIM_NPI; ++i)
      CHECK(YT0[i] == 0 && YV0[i] == 0, "Y_T(q, 0) = 0 and Y_V(g = 0) = 0 case %d [%d]", k, i);
    /* the inertial parameters: pi = (m, m c, m cn, I + m (c^2 + cn^2)) per link, beta regroups the masses */
    for (i = 0; i < 3; ++i) {
      double m = p[SLOPESIM_P_M1 + i], c = p[SLOPESIM_P_C1 + i], cn = p[SLOPESIM_P_CN1 + i];
      double L = p[SLOPESIM_P_L1 + i], I = p[SLOPESIM_P_I1 + i], M = 0;
      for (j = i + 1; j < 3; ++j) M += p[SLOPESIM_P_M1 + j];
      CHECK(pi[4 * i] == m, "pi m%d case %d", i + 1, k);
      CHECK(fabs(pi[4 * i + 1] - m * c) <= 1e-15 * fabs(m * c) && fabs(pi[4 * i + 2] - m * cn) <= 1e-15 * fabs(m * cn) &&
            fabs(pi[4 * i + 3] - (I + m * (c * c + cn * cn))) <= 1e-14 * (I + m * (c * c + cn * cn)),
            "pi of link %d case %d", i + 1, k);
      CHECK(fabs(beta[3 * i] - (m * c + L * M)) <= 1e-14 * fabs(m * c + L * M) &&
            fabs(beta[3 * i + 1] - m * cn) <= 1e-15 * fabs(m * cn) &&
            fabs(beta[3 * i + 2] - (I + m * (c * c + cn * cn) + L * L * M)) <=
                1e-14 * (I + m * (c * c + cn * cn) + L * L * M),
            "beta of link %d case %d", i + 1, k);
    }
  }
}

/* The regressors and inertial parameters against the INDEPENDENT references of rnea_vectors.h
 * (tests/reference.py: each column of Y a Newton-Euler pass with a unit parameter), and the
 * closed loop through the Newton-Euler forward dynamics: Y(q, qd, rnea_qdd) pi = tau. */
static void test_regressor_newton_euler(void) {
  static slopesim_real Y[REF_N * 36], Yb[REF_N * 27], YG[REF_N * 18], YT[REF_N * 12], YV[REF_N * 12];
  static slopesim_real pib[REF_N * 12], betab[REF_N * 9];
  int k, i;
  double worst[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  for (k = 0; k < REF_N; ++k) {
    const slopesim_real *q = ref_in_q + 3 * k, *qd = ref_in_qd + 3 * k, *qdd = ref_in_qdd + 3 * k;
    const slopesim_real *p = ref_in_p + SLOPESIM_NP * k, *gs = ref_in_g_s + 3 * k, *tau = ref_in_tau + 3 * k;
    slopesim_real Y1[36], Yb1[27], YG1[18], YT1[12], YV1[12], pi[12], beta[9], YN[36];
    double t[3], scale, e;
    CHECK_STATUS(slopesim_regressor(q, qd, qdd, p, gs, Y1), SLOPESIM_OK, "Y case %d", k);
    CHECK_STATUS(slopesim_base_regressor(q, qd, qdd, p, gs, Yb1), SLOPESIM_OK, "Y_b case %d", k);
    CHECK_STATUS(slopesim_gravity_regressor(q, gs, YG1), SLOPESIM_OK, "Y_G case %d", k);
    CHECK_STATUS(slopesim_energy_regressor(q, qd, p, gs, YT1, YV1), SLOPESIM_OK, "Y_T case %d", k);
    CHECK_STATUS(slopesim_inertial_parameters(p, pi, beta), SLOPESIM_OK, "pi case %d", k);
    /* tolerances: the rounding of two formulations (measured <= 6e-16, printed with -v) */
    e = rel_err(Y1, rnea_Y + 36 * k, 36);
    worst[0] = fmax(worst[0], e);
    CHECK(e <= 1e-14, "regressor case %d: Y differs from the Newton-Euler reference by %.3g", k, e);
    e = rel_err(Yb1, rnea_Y_b + 27 * k, 27);
    worst[1] = fmax(worst[1], e);
    CHECK(e <= 1e-14, "base_regressor case %d: Y_b differs from the Newton-Euler reference by %.3g", k, e);
    e = rel_err(YG1, rnea_Y_G + 18 * k, 18);
    worst[2] = fmax(worst[2], e);
    CHECK(e <= 1e-14, "gravity_regressor case %d: Y_G differs from the Newton-Euler reference by %.3g", k, e);
    e = fmax(rel_err(YT1, rnea_Y_T + 12 * k, 12), rel_err(YV1, rnea_Y_V + 12 * k, 12));
    worst[3] = fmax(worst[3], e);
    CHECK(e <= 1e-14, "energy_regressor case %d: Y_T, Y_V differ from the references by %.3g", k, e);
    e = fmax(rel_err(pi, rnea_pi + 12 * k, 12), rel_err(beta, rnea_beta + 9 * k, 9));
    worst[4] = fmax(worst[4], e);
    CHECK(e <= 1e-15, "inertial_parameters case %d: pi, beta differ from the references by %.3g", k, e);
    for (i = 0; i < SLOPESIM_NBASE_G; ++i)
      CHECK(beta[grav_base_index[i]] == rnea_beta_G[6 * k + i] ||
                fabs(beta[grav_base_index[i]] - rnea_beta_G[6 * k + i]) <= 1e-15 * fabs(rnea_beta_G[6 * k + i]),
            "beta_G[%d] case %d", i, k);
    /* closed loop: the Newton-Euler qdd of (q, qd, tau) through the generated regressor gives tau back */
    CHECK_STATUS(slopesim_regressor(q, qd, rnea_qdd + 3 * k, p, gs, YN), SLOPESIM_OK, "Y(rnea qdd) case %d", k);
    matvec_n(YN, SLOPESIM_NPI, pi, t);
    scale = fmax(fmax(max_abs(tau, 3), max_abs(rnea_h + 3 * k, 3)), max_abs(rnea_G + 3 * k, 3));
    e = 0;
    for (i = 0; i < 3; ++i) e = fmax(e, fabs(t[i] - tau[i]) / scale);
    worst[5] = fmax(worst[5], e);
    CHECK(e <= 1e-12, "Y(q, qd, qdd_NE) pi = tau case %d: relative residual %.3g", k, e);
  }
  /* the batch forms: every case at once, one-state results bitwise (scalar batches) */
  CHECK_STATUS(slopesim_regressor_batch(REF_N, ref_in_q, 3, ref_in_qd, 3, ref_in_qdd, 3, ref_in_p, SLOPESIM_NP,
                                        ref_in_g_s, 3, Y), SLOPESIM_OK, "regressor_batch");
  CHECK_STATUS(slopesim_base_regressor_batch(REF_N, ref_in_q, 3, ref_in_qd, 3, ref_in_qdd, 3, ref_in_p,
                                             SLOPESIM_NP, ref_in_g_s, 3, Yb), SLOPESIM_OK, "base_regressor_batch");
  CHECK_STATUS(slopesim_gravity_regressor_batch(REF_N, ref_in_q, 3, ref_in_g_s, 3, YG), SLOPESIM_OK,
               "gravity_regressor_batch");
  CHECK_STATUS(slopesim_energy_regressor_batch(REF_N, ref_in_q, 3, ref_in_qd, 3, ref_in_p, SLOPESIM_NP, ref_in_g_s, 3,
                                               YT, YV), SLOPESIM_OK, "energy_regressor_batch");
  CHECK_STATUS(slopesim_inertial_parameters_batch(REF_N, ref_in_p, SLOPESIM_NP, pib, betab), SLOPESIM_OK,
               "inertial_parameters_batch");
  for (k = 0; k < REF_N; ++k) {
    CHECK(rel_err(Y + 36 * k, rnea_Y + 36 * k, 36) <= 1e-14, "regressor_batch case %d vs Newton-Euler", k);
    CHECK(rel_err(Yb + 27 * k, rnea_Y_b + 27 * k, 27) <= 1e-14, "base_regressor_batch case %d vs Newton-Euler", k);
    CHECK(rel_err(YG + 18 * k, rnea_Y_G + 18 * k, 18) <= 1e-14, "gravity_regressor_batch case %d", k);
    CHECK(rel_err(YT + 12 * k, rnea_Y_T + 12 * k, 12) <= 1e-14 && rel_err(YV + 12 * k, rnea_Y_V + 12 * k, 12) <= 1e-14,
          "energy_regressor_batch case %d", k);
    CHECK(rel_err(pib + 12 * k, rnea_pi + 12 * k, 12) <= 1e-15 && rel_err(betab + 9 * k, rnea_beta + 9 * k, 9) <= 1e-15,
          "inertial_parameters_batch case %d", k);
  }
  if (verbose)
    printf("  regressors vs Newton-Euler: Y %.3g, Y_b %.3g, Y_G %.3g, Y_T/Y_V %.3g, pi/beta %.3g, "
           "Y(qdd_NE) pi - tau %.3g\n", worst[0], worst[1], worst[2], worst[3], worst[4], worst[5]);
}

/* ---------------------------------------------------------------- the swing model (issue 13) */
/* y = M x for a column-major n x n M */
static void matvec_sq(const slopesim_real *M, int n, const slopesim_real *x, double *y) {
  int i, j;
  for (i = 0; i < n; ++i) {
    y[i] = 0;
    for (j = 0; j < n; ++j) y[i] += (double)M[n * j + i] * (double)x[j];
  }
}

/* v_out = R_z(psi) v (transpose: R_z(psi)^T v) */
static void rot_z(double psi, const slopesim_real *v, int transpose, slopesim_real *out) {
  double c = cos(psi), s = transpose ? -sin(psi) : sin(psi);
  out[0] = c * v[0] - s * v[1];
  out[1] = s * v[0] + c * v[1];
  out[2] = v[2];
}

/* The swing model against the INDEPENDENT references of rnea_vectors.h (tests/reference_spatial.py:
 * a spatial recursive Newton-Euler formulation with a moving base), every case, the one-state
 * functions and the batch forms; and the full inverse dynamics D qdd + h + G + tau_base against
 * rnea_swing(q4, qd4, qdd4; g_b, omega_b, alpha_b, a_b). */
enum { SW_D, SW_H, SW_G, SW_QDD, SW_TB, SW_BT, SW_PC, SW_XT, SW_TAU, SW_NREF };
static const char *const sw_names[SW_NREF] = {"D", "h", "G", "qdd", "tau_base (4-DOF)", "tau_base (planar)",
                                              "p_c", "x_tool", "D qdd + h + G + tau_base"};
/* Tolerances relative to the largest entry of the reference: about 10x the maximum measured (gcc 12
 * x86-64 -O2, printed with -v): D 3.9e-16, h 4.8e-15, G 2.1e-15, qdd 4.3e-15, tau_base 8.2e-16 and
 * 1.4e-15 (planar), p_c 3.4e-16, x_tool 3.5e-16, the full inverse dynamics 1.9e-15: the rounding of two
 * formulations. */
static const double sw_rtol[SW_NREF] = {5e-15, 5e-14, 2e-14, 5e-14, 1e-14, 2e-14, 5e-15, 5e-15, 2e-14};
static double sw_worst[SW_NREF];

static void check_sw(int which, const slopesim_real *got, int k, const char *what) {
  static const int width[SW_NREF] = {16, 4, 4, 4, 4, 3, 12, 3, 4};
  static const double *const ref[SW_NREF] = {rnea_swing_D, rnea_swing_h, rnea_swing_G, rnea_swing_qdd,
                                              rnea_swing_tau_base, rnea_base_terms, rnea_swing_p_c,
                                              rnea_swing_x_tool, rnea_swing_tau};
  double e = rel_err(got, ref[which] + (long)k * width[which], width[which]);
  if (e > sw_worst[which]) sw_worst[which] = e;
  CHECK(e <= sw_rtol[which], "%s case %d: %s differs from the spatial Newton-Euler reference by %.3g > %g", what, k,
        sw_names[which], e, sw_rtol[which]);
}

static void test_swing_newton_euler(void) {
  static slopesim_real D[REF_N * 16], h[REF_N * 4], G[REF_N * 4], qdd[REF_N * 4], tb[REF_N * 4], bt[REF_N * 3];
  static slopesim_real pc[REF_N * 12], Jc[REF_N * 48], xt[REF_N * 3], Jt[REF_N * 12];
  int k, i;
  for (k = 0; k < REF_N; ++k) {
    const slopesim_real *q4 = ref_in_q4 + 4 * k, *qd4 = ref_in_qd4 + 4 * k, *qdd4 = ref_in_qdd4 + 4 * k;
    const slopesim_real *tau4 = ref_in_tau4 + 4 * k, *p = ref_in_p + SLOPESIM_NP * k, *ps = ref_in_ps + 10 * k;
    const slopesim_real *gb = ref_in_g_b + 3 * k, *w = ref_in_omega_b + 3 * k, *al = ref_in_alpha_b + 3 * k;
    const slopesim_real *a = ref_in_a_b + 3 * k;
    slopesim_real D1[16], h1[4], G1[4], qdd1[4], tb1[4], bt1[3], pc1[12], Jc1[48], xt1[3], Jt1[12], tau[4];
    double Dq[4], scale = 0;
    CHECK_STATUS(slopesim_swing_inertia_matrix(q4, p, ps, D1), SLOPESIM_OK, "swing D case %d", k);
    check_sw(SW_D, D1, k, "swing_inertia_matrix");
    CHECK_STATUS(slopesim_swing_coriolis_vector(q4, qd4, p, ps, h1), SLOPESIM_OK, "swing h case %d", k);
    check_sw(SW_H, h1, k, "swing_coriolis_vector");
    CHECK_STATUS(slopesim_swing_gravity_torque(q4, p, ps, gb, G1), SLOPESIM_OK, "swing G case %d", k);
    check_sw(SW_G, G1, k, "swing_gravity_torque");
    CHECK_STATUS(slopesim_swing_forward_dynamics(q4, qd4, tau4, p, ps, gb, qdd1), SLOPESIM_OK, "swing qdd case %d", k);
    check_sw(SW_QDD, qdd1, k, "swing_forward_dynamics");
    CHECK_STATUS(slopesim_swing_base_terms(q4, qd4, p, ps, w, al, a, tb1), SLOPESIM_OK, "swing tau_base case %d", k);
    check_sw(SW_TB, tb1, k, "swing_base_terms");
    CHECK_STATUS(slopesim_base_terms(ref_in_q + 3 * k, ref_in_qd + 3 * k, p, ps, ref_in_swing[k], w, al, a, bt1),
                 SLOPESIM_OK, "base_terms case %d", k);
    check_sw(SW_BT, bt1, k, "base_terms");
    CHECK_STATUS(slopesim_swing_com_kinematics(q4, p, ps, pc1, Jc1), SLOPESIM_OK, "swing com case %d", k);
    check_sw(SW_PC, pc1, k, "swing_com_kinematics");
    CHECK_STATUS(slopesim_swing_tool_kinematics(q4, p, xt1, Jt1), SLOPESIM_OK, "swing tool case %d", k);
    check_sw(SW_XT, xt1, k, "swing_tool_kinematics");
    CHECK_STATUS(slopesim_swing_all_terms(q4, qd4, p, ps, gb, D1, h1, G1), SLOPESIM_OK, "swing all_terms case %d", k);
    check_sw(SW_D, D1, k, "swing_all_terms");
    check_sw(SW_H, h1, k, "swing_all_terms");
    check_sw(SW_G, G1, k, "swing_all_terms");
    /* the full inverse dynamics on a moving chassis: tau = D qdd + h + G + tau_base */
    matvec_sq(D1, 4, qdd4, Dq);
    for (i = 0; i < 4; ++i) tau[i] = (slopesim_real)(Dq[i] + h1[i] + G1[i] + tb1[i]);
    check_sw(SW_TAU, tau, k, "swing_all_terms + swing_base_terms");
    for (i = 0; i < 4; ++i) scale = fmax(scale, fmax(fabs(Dq[i]), fmax(fabs(h1[i]), fmax(fabs(G1[i]), fabs(tb1[i])))));
    CHECK(scale <= 50 * max_abs(rnea_swing_tau + 4 * k, 4) + 1e-300,
          "case %d: the terms (%.3g) dwarf their sum (%.3g): the check above would be too weak", k, scale,
          max_abs(rnea_swing_tau + 4 * k, 4));
  }
  CHECK_STATUS(slopesim_swing_all_terms_batch(REF_N, ref_in_q4, 4, ref_in_qd4, 4, ref_in_p, SLOPESIM_NP, ref_in_ps, 10,
                                              ref_in_g_b, 3, D, h, G), SLOPESIM_OK, "swing_all_terms_batch");
  CHECK_STATUS(slopesim_swing_forward_dynamics_batch(REF_N, ref_in_q4, 4, ref_in_qd4, 4, ref_in_tau4, 4, ref_in_p,
                                                     SLOPESIM_NP, ref_in_ps, 10, ref_in_g_b, 3, qdd), SLOPESIM_OK,
               "swing_forward_dynamics_batch");
  CHECK_STATUS(slopesim_swing_base_terms_batch(REF_N, ref_in_q4, 4, ref_in_qd4, 4, ref_in_p, SLOPESIM_NP, ref_in_ps, 10,
                                               ref_in_omega_b, 3, ref_in_alpha_b, 3, ref_in_a_b, 3, tb), SLOPESIM_OK,
               "swing_base_terms_batch");
  CHECK_STATUS(slopesim_base_terms_batch(REF_N, ref_in_q, 3, ref_in_qd, 3, ref_in_p, SLOPESIM_NP, ref_in_ps, 10,
                                         ref_in_swing, 1, ref_in_omega_b, 3, ref_in_alpha_b, 3, ref_in_a_b, 3, bt),
               SLOPESIM_OK, "base_terms_batch");
  CHECK_STATUS(slopesim_swing_com_kinematics_batch(REF_N, ref_in_q4, 4, ref_in_p, SLOPESIM_NP, ref_in_ps, 10, pc, Jc),
               SLOPESIM_OK, "swing_com_kinematics_batch");
  CHECK_STATUS(slopesim_swing_tool_kinematics_batch(REF_N, ref_in_q4, 4, ref_in_p, SLOPESIM_NP, xt, Jt), SLOPESIM_OK,
               "swing_tool_kinematics_batch");
  for (k = 0; k < REF_N; ++k) {
    check_sw(SW_D, D + 16 * k, k, "swing_all_terms_batch");
    check_sw(SW_H, h + 4 * k, k, "swing_all_terms_batch");
    check_sw(SW_G, G + 4 * k, k, "swing_all_terms_batch");
    check_sw(SW_QDD, qdd + 4 * k, k, "swing_forward_dynamics_batch");
    check_sw(SW_TB, tb + 4 * k, k, "swing_base_terms_batch");
    check_sw(SW_BT, bt + 3 * k, k, "base_terms_batch");
    check_sw(SW_PC, pc + 12 * k, k, "swing_com_kinematics_batch");
    check_sw(SW_XT, xt + 3 * k, k, "swing_tool_kinematics_batch");
  }
}

/* max_i |a_i - b_i| (b may be NULL: 0) and max_i max(|a_i|, |b_i|) */
static double diff_n(const slopesim_real *a, const slopesim_real *b, int n, double *scale) {
  double d = 0, s = 0;
  int i;
  for (i = 0; i < n; ++i) {
    double bi = b ? (double)b[i] : 0.0;
    d = fmax(d, fabs((double)a[i] - bi));
    s = fmax(s, fmax(fabs((double)a[i]), fabs(bi)));
  }
  if (scale) *scale = s;
  return d;
}

/* The swing model's identities on every reference case: D symmetric positive definite and
 * independent of psi (as h), h(q, 0) = 0, all_terms == the separate terms, G linear in g_b,
 * D qdd + h + G = tau; the base terms: zero for a parked chassis, the a_b part = G(q; -a_b), the
 * planar base_terms = rows 1..3 of swing_base_terms at psi_dot = 0 (and its a_b part = the planar
 * G(q; R_z(swing)^T (-a_b))); at psi_dot = psi_ddot = 0 with the chassis parked the swing model gives
 * exactly the planar torques on boom, stick and tool (D's lower block, h, G with g_s = R_z(psi)^T g_b),
 * and the swing torque G[0] = the moment of gravity about the (tilted) swing axis,
 * -z_B . sum_k m_k p_ck x g_b; the kinematics: p_c and x_tool are the planar ones turned by R_z(psi)
 * (the swing body at R_z(psi) (x0, 0, z0)), J_c and J_tool are their derivatives (central
 * differences) and vanish for the joints a body does not move with. */
static void test_swing_identities(void) {
  int k, i, j;
  for (k = 0; k < REF_N; ++k) {
    const slopesim_real *q4 = ref_in_q4 + 4 * k, *qd4 = ref_in_qd4 + 4 * k, *tau4 = ref_in_tau4 + 4 * k;
    const slopesim_real *p = ref_in_p + SLOPESIM_NP * k, *ps = ref_in_ps + 10 * k, *gb = ref_in_g_b + 3 * k;
    const slopesim_real *w = ref_in_omega_b + 3 * k, *al = ref_in_alpha_b + 3 * k, *a = ref_in_a_b + 3 * k;
    const slopesim_real *q = ref_in_q + 3 * k, *qd = ref_in_qd + 3 * k, *qdd = ref_in_qdd + 3 * k;
    const double psi = q4[0];
    slopesim_real zero[4] = {0, 0, 0, 0}, D[16], h[4], G[4], D2[16], h2[4], G2[4], h0[4], qdd4[4], Gx[4], gb2[3];
    slopesim_real tb[4], tb0[4], tba[4], Gma[4], ma[3], bt[3], bt0[3], bta[3], Gp[3], gs[3], msa[3];
    slopesim_real ql[4], qdl[4], Dl[16], hl[4], Gl[4], Dp[9], hp[3], Gp2[3], Dpsi[16], hpsi[4], qpsi[4];
    slopesim_real pc[12], Jc[48], xt[3], Jt[12], xp[2], Jp[6], phi, pcp[9], J1[9], J2[9], J3[9], v[3], r[3];
    double y[4], sc, d, m[4], mom, msum;
    CHECK_STATUS(slopesim_swing_inertia_matrix(q4, p, ps, D), SLOPESIM_OK, "D case %d", k);
    CHECK_STATUS(slopesim_swing_coriolis_vector(q4, qd4, p, ps, h), SLOPESIM_OK, "h case %d", k);
    CHECK_STATUS(slopesim_swing_coriolis_vector(q4, zero, p, ps, h0), SLOPESIM_OK, "h(q, 0) case %d", k);
    CHECK_STATUS(slopesim_swing_gravity_torque(q4, p, ps, gb, G), SLOPESIM_OK, "G case %d", k);
    CHECK_STATUS(slopesim_swing_all_terms(q4, qd4, p, ps, gb, D2, h2, G2), SLOPESIM_OK, "all_terms case %d", k);
    CHECK_STATUS(slopesim_swing_forward_dynamics(q4, qd4, tau4, p, ps, gb, qdd4), SLOPESIM_OK, "qdd case %d", k);
    /* D symmetric positive definite (Cholesky) */
    for (i = 0; i < 4; ++i)
      for (j = 0; j < i; ++j)
        CHECK(fabs(D[4 * j + i] - D[4 * i + j]) <= 1e-15 * max_abs(D, 16), "swing D symmetric case %d (%d,%d)", k, i, j);
    {
      double L[16], piv = 1;
      int c, rr, t;
      for (c = 0; c < 4 && piv > 0; ++c)
        for (rr = c; rr < 4; ++rr) {
          double s = D[4 * c + rr];
          for (t = 0; t < c; ++t) s -= L[4 * t + rr] * L[4 * t + c];
          if (rr == c) {
            piv = s;
            if (!(s > 0)) break;
            L[4 * c + c] = sqrt(s);
          } else {
            L[4 * c + rr] = s / L[4 * c + c];
          }
        }
      CHECK(piv > 0, "swing D positive definite case %d (pivot %g)", k, piv);
    }
    /* h(q, 0) = 0 exactly; all_terms == the separate terms */
    CHECK(h0[0] == 0 && h0[1] == 0 && h0[2] == 0 && h0[3] == 0, "swing h(q, 0) = 0 case %d", k);
    d = diff_n(D, D2, 16, &sc);
    CHECK(d <= 1e-13 * sc, "swing_all_terms D == swing_inertia_matrix case %d: %.3g", k, d / sc);
    d = diff_n(h, h2, 4, &sc);
    CHECK(d <= 1e-13 * sc, "swing_all_terms h == swing_coriolis_vector case %d: %.3g", k, d / sc);
    d = diff_n(G, G2, 4, &sc);
    CHECK(d <= 1e-13 * sc, "swing_all_terms G == swing_gravity_torque case %d: %.3g", k, d / sc);
    /* G linear in g_b (scaling by 2 is exact in the inputs); G(0) = 0 */
    for (i = 0; i < 3; ++i) gb2[i] = 2 * gb[i];
    CHECK_STATUS(slopesim_swing_gravity_torque(q4, p, ps, gb2, Gx), SLOPESIM_OK, "G(2 g_b) case %d", k);
    for (i = 0; i < 4; ++i) CHECK(fabs(Gx[i] - 2 * G[i]) <= 1e-13 * max_abs(G, 4), "swing G linear in g_b case %d", k);
    CHECK_STATUS(slopesim_swing_gravity_torque(q4, p, ps, zero, Gx), SLOPESIM_OK, "G(0) case %d", k);
    CHECK(diff_n(Gx, NULL, 4, NULL) == 0, "swing G(g_b = 0) = 0 case %d", k);
    /* D qdd + h + G = tau */
    matvec_sq(D, 4, qdd4, y);
    sc = max_abs(y, 4) + vmax3(h, G, tau4) + fmax(fabs(h[3]), fmax(fabs(G[3]), fabs(tau4[3])));
    for (i = 0; i < 4; ++i)
      CHECK(fabs(y[i] + h[i] + G[i] - tau4[i]) <= 1e-12 * sc, "swing D qdd + h + G = tau case %d [%d]", k, i);
    /* D and h do not depend on psi (a cyclic coordinate): psi + 1.25 */
    memcpy(qpsi, q4, sizeof qpsi);
    qpsi[0] += 1.25;
    CHECK_STATUS(slopesim_swing_inertia_matrix(qpsi, p, ps, Dpsi), SLOPESIM_OK, "D(psi + 1.25) case %d", k);
    CHECK_STATUS(slopesim_swing_coriolis_vector(qpsi, qd4, p, ps, hpsi), SLOPESIM_OK, "h(psi + 1.25) case %d", k);
    d = diff_n(D, Dpsi, 16, &sc);
    CHECK(d <= 1e-14 * sc, "swing D independent of psi case %d: %.3g", k, d / sc);
    d = diff_n(h, hpsi, 4, &sc);
    /* (measured: 1.3e-14 at case 0, below 1e-15 elsewhere: sin/cos psi cancel in rounding) */
    CHECK(d <= 1e-13 * sc, "swing h independent of psi case %d: %.3g", k, d / sc);
    /* base terms: zero when parked; the a_b part is G(q; -a_b) */
    for (i = 0; i < 3; ++i) ma[i] = -a[i];
    CHECK_STATUS(slopesim_swing_base_terms(q4, qd4, p, ps, w, al, a, tb), SLOPESIM_OK, "tau_base case %d", k);
    CHECK_STATUS(slopesim_swing_base_terms(q4, qd4, p, ps, zero, zero, zero, tb0), SLOPESIM_OK, "parked case %d", k);
    CHECK(diff_n(tb0, NULL, 4, NULL) == 0, "swing_base_terms of a parked chassis = 0 case %d: %g %g %g %g", k, tb0[0],
          tb0[1], tb0[2], tb0[3]);
    CHECK_STATUS(slopesim_swing_base_terms(q4, qd4, p, ps, zero, zero, a, tba), SLOPESIM_OK, "a_b part case %d", k);
    CHECK_STATUS(slopesim_swing_gravity_torque(q4, p, ps, ma, Gma), SLOPESIM_OK, "G(-a_b) case %d", k);
    d = diff_n(tba, Gma, 4, &sc);
    CHECK(d <= 1e-13 * sc, "swing_base_terms(0, 0, a_b) = G(q; -a_b) case %d: %.3g", k, d / sc);
    /* the planar base terms: rows 1..3 of the swing model's at psi = swing, psi_dot = 0 */
    ql[0] = ref_in_swing[k];
    qdl[0] = 0;
    for (i = 0; i < 3; ++i) ql[i + 1] = q[i], qdl[i + 1] = qd[i];
    CHECK_STATUS(slopesim_base_terms(q, qd, p, ps, ref_in_swing[k], w, al, a, bt), SLOPESIM_OK, "base_terms case %d", k);
    CHECK_STATUS(slopesim_swing_base_terms(ql, qdl, p, ps, w, al, a, tb), SLOPESIM_OK, "swing tau_base locked %d", k);
    d = diff_n(bt, tb + 1, 3, &sc);
    CHECK(d <= 1e-13 * sc, "base_terms = rows 1..3 of swing_base_terms at psi_dot = 0 case %d: %.3g", k, d / sc);
    CHECK_STATUS(slopesim_base_terms(q, qd, p, ps, ref_in_swing[k], zero, zero, zero, bt0), SLOPESIM_OK, "parked %d", k);
    CHECK(diff_n(bt0, NULL, 3, NULL) == 0, "base_terms of a parked chassis = 0 case %d", k);
    CHECK_STATUS(slopesim_base_terms(q, qd, p, ps, ref_in_swing[k], zero, zero, a, bta), SLOPESIM_OK, "a_b %d", k);
    rot_z(ref_in_swing[k], ma, 1, msa);
    CHECK_STATUS(slopesim_gravity_torque(q, p, msa, Gp), SLOPESIM_OK, "planar G(-a_s) case %d", k);
    d = diff_n(bta, Gp, 3, &sc);
    CHECK(d <= 1e-13 * sc, "base_terms(0, 0, a_b) = planar G(q; R_z(swing)^T (-a_b)) case %d: %.3g", k, d / sc);
    /* psi_dot = psi_ddot = 0, parked: the planar torques on boom, stick and tool, g_s = R_z(psi)^T g_b */
    ql[0] = psi;
    rot_z(psi, gb, 1, gs);
    CHECK_STATUS(slopesim_swing_all_terms(ql, qdl, p, ps, gb, Dl, hl, Gl), SLOPESIM_OK, "swing locked case %d", k);
    CHECK_STATUS(slopesim_all_terms(q, qd, p, gs, Dp, hp, Gp2), SLOPESIM_OK, "planar case %d", k);
    {
      double dD = 0, sD = 0, t4[3], t3[3], st = 0, dt = 0;
      for (i = 0; i < 3; ++i)
        for (j = 0; j < 3; ++j) {
          dD = fmax(dD, fabs(Dl[4 * (j + 1) + i + 1] - Dp[3 * j + i]));
          sD = fmax(sD, fabs(Dp[3 * j + i]));
        }
      CHECK(dD <= 1e-14 * sD, "swing D[1..3, 1..3] = planar D case %d: %.3g", k, dD / sD);
      d = diff_n(hl + 1, hp, 3, &sc);
      CHECK(d <= 1e-13 * sc, "swing h[1..3] at psi_dot = 0 = planar h case %d: %.3g", k, d / sc);
      d = diff_n(Gl + 1, Gp2, 3, &sc);
      CHECK(d <= 1e-13 * sc, "swing G[1..3] = planar G(g_s = R_z(psi)^T g_b) case %d: %.3g", k, d / sc);
      for (i = 0; i < 3; ++i) {
        t4[i] = hl[i + 1] + Gl[i + 1];
        t3[i] = hp[i] + Gp2[i];
        for (j = 0; j < 3; ++j) {
          t4[i] += Dl[4 * (j + 1) + i + 1] * qdd[j];
          t3[i] += Dp[3 * j + i] * qdd[j];
        }
        st = fmax(st, fabs(t3[i]));
        dt = fmax(dt, fabs(t4[i] - t3[i]));
      }
      CHECK(dt <= 1e-13 * st, "swing torques on boom, stick, tool = planar torques case %d: %.3g", k, dt / st);
    }
    /* the kinematics */
    CHECK_STATUS(slopesim_swing_com_kinematics(q4, p, ps, pc, Jc), SLOPESIM_OK, "swing com case %d", k);
    CHECK_STATUS(slopesim_swing_tool_kinematics(q4, p, xt, Jt), SLOPESIM_OK, "swing tool case %d", k);
    CHECK_STATUS(slopesim_com_kinematics(q, p, pcp, J1, J2, J3), SLOPESIM_OK, "planar com case %d", k);
    CHECK_STATUS(slopesim_tool_kinematics(q, p, xp, Jp, &phi), SLOPESIM_OK, "planar tool case %d", k);
    v[0] = xp[0], v[1] = 0, v[2] = xp[1];
    rot_z(psi, v, 0, r);
    d = diff_n(xt, r, 3, &sc);
    CHECK(d <= 1e-14 * sc, "swing x_tool = R_z(psi) (x, 0, z) of the planar tool point case %d: %.3g", k, d / sc);
    v[0] = ps[SLOPESIM_PS_X0], v[1] = 0, v[2] = ps[SLOPESIM_PS_Z0];
    rot_z(psi, v, 0, r);
    d = diff_n(pc, r, 3, &sc);
    CHECK(d <= 1e-14 * sc + 1e-300, "swing body CoM = R_z(psi) (x0, 0, z0) case %d: %.3g", k, d / sc);
    for (j = 0; j < 3; ++j) {
      rot_z(psi, pcp + 3 * j, 0, r);
      d = diff_n(pc + 3 * (j + 1), r, 3, &sc);
      CHECK(d <= 1e-14 * sc, "swing CoM of link %d = R_z(psi) planar CoM case %d: %.3g", j + 1, k, d / sc);
    }
    /* body b moves with psi and joints 1..b only: J_c columns 4b + j, j > b, are zero */
    for (j = 0; j < 4; ++j)
      for (i = j + 1; i < 4; ++i)
        CHECK(Jc[3 * (4 * j + i)] == 0 && Jc[3 * (4 * j + i) + 1] == 0 && Jc[3 * (4 * j + i) + 2] == 0,
              "J_c: body %d does not move with joint %d case %d", j, i, k);
    /* the swing torque: minus the moment of gravity about the swing axis, -z_B . sum_k m_k p_ck x g_b */
    m[0] = ps[SLOPESIM_PS_M0];
    for (j = 0; j < 3; ++j) m[j + 1] = p[SLOPESIM_P_M1 + j];
    mom = 0, msum = 0;
    for (j = 0; j < 4; ++j) {
      const slopesim_real *rr = pc + 3 * j;
      mom += m[j] * (rr[0] * gb[1] - rr[1] * gb[0]);
      msum += m[j] * sqrt(rr[0] * rr[0] + rr[1] * rr[1] + rr[2] * rr[2]) * sqrt(gb[0] * gb[0] + gb[1] * gb[1] + gb[2] * gb[2]);
    }
    CHECK(fabs(G[0] + mom) <= 1e-13 * msum, "swing G[0] = -z_B . sum m_k p_ck x g_b case %d: %.17g vs %.17g", k, G[0],
          -mom);
    /* J_c = dp_c/dq and J_tool = dx_tool/dq: central differences */
    for (j = 0; j < 4; ++j) {
      const double hs = 1e-6;
      slopesim_real qp[4], qm[4], pcp_[12], pcm[12], Jd[48], xtp[3], xtm[3], Jtd[12];
      memcpy(qp, q4, sizeof qp);
      memcpy(qm, q4, sizeof qm);
      qp[j] += hs;
      qm[j] -= hs;
      CHECK_STATUS(slopesim_swing_com_kinematics(qp, p, ps, pcp_, Jd), SLOPESIM_OK, "com+ case %d", k);
      CHECK_STATUS(slopesim_swing_com_kinematics(qm, p, ps, pcm, Jd), SLOPESIM_OK, "com- case %d", k);
      CHECK_STATUS(slopesim_swing_tool_kinematics(qp, p, xtp, Jtd), SLOPESIM_OK, "tool+ case %d", k);
      CHECK_STATUS(slopesim_swing_tool_kinematics(qm, p, xtm, Jtd), SLOPESIM_OK, "tool- case %d", k);
      for (i = 0; i < 3; ++i) {
        int b;
        for (b = 0; b < 4; ++b)
          CHECK(fabs((pcp_[3 * b + i] - pcm[3 * b + i]) / (2 * hs) - Jc[3 * (4 * b + j) + i]) <= 1e-7,
                "J_c body %d = dp_c/dq case %d (%d,%d)", b, k, i, j);
        CHECK(fabs((xtp[i] - xtm[i]) / (2 * hs) - Jt[3 * j + i]) <= 1e-7, "J_tool = dx_tool/dq case %d (%d,%d)", k, i, j);
      }
    }
  }
}

/* E_RESULT of the swing functions: an overflowing gravity torque, inertia matrix and base terms, and a
 * singular D in the forward dynamics. */
static void test_swing_result_errors(void) {
  slopesim_real p[SLOPESIM_NP], ps[SLOPESIM_NPS], q4[4] = {0.4, 0.3, -0.6, 0.2}, qd4[4] = {0.2, 0.1, 0.2, -0.3};
  slopesim_real tau4[4] = {0, 0, 0, 0}, gb[3] = {1e300, -1e300, -1e300}, G[4], D[16], h[4], qdd[4], w[3] = {0, 0, 0};
  memcpy(p, ref_in_p, sizeof p);
  memcpy(ps, ref_in_ps, sizeof ps);
  ps[SLOPESIM_PS_M0] = 1e300;
  CHECK_STATUS(slopesim_swing_gravity_torque(q4, p, ps, gb, G), SLOPESIM_E_RESULT, "swing G overflow");
  CHECK(api_all_nan(G, 4), "swing G overflow: NaN");
  CHECK_STATUS(slopesim_swing_all_terms(q4, qd4, p, ps, gb, D, h, G), SLOPESIM_E_RESULT, "swing all_terms overflow");
  CHECK(api_all_nan(D, 16) && api_all_nan(h, 4) && api_all_nan(G, 4), "swing all_terms overflow: NaN");
  CHECK_STATUS(slopesim_swing_base_terms(q4, qd4, p, ps, w, w, gb, h), SLOPESIM_E_RESULT, "swing tau_base overflow");
  CHECK(api_all_nan(h, 4), "swing tau_base overflow: NaN");
  ps[SLOPESIM_PS_M0] = ref_in_ps[SLOPESIM_PS_M0];
  ps[SLOPESIM_PS_I0] = 1e300;
  ps[SLOPESIM_PS_X0] = 1e300;
  CHECK_STATUS(slopesim_swing_inertia_matrix(q4, p, ps, D), SLOPESIM_E_RESULT, "swing D overflow");
  CHECK(api_all_nan(D, 16), "swing D overflow: NaN");
  /* the tool link with its CoM on its joint and no inertia about its joint axis (as in the planar
   * test): D row/column 3 vanish in exact arithmetic (here: to rounding, 1e-19 against 1e3), so a
   * tool torque of 1e300 N m gives an overflowing qdd */
  memcpy(p, ref_in_p, sizeof p);
  memcpy(ps, ref_in_ps, sizeof ps);
  p[SLOPESIM_P_C3] = 0;
  p[SLOPESIM_P_CN3] = 0;
  p[SLOPESIM_P_I3] = 0;
  gb[0] = 0, gb[1] = 0, gb[2] = -9.81;
  CHECK_STATUS(slopesim_swing_inertia_matrix(q4, p, ps, D), SLOPESIM_OK, "singular swing D itself is finite");
  CHECK(diff_n(D + 12, NULL, 4, NULL) <= 1e-15 * max_abs(D, 16), "c3 = cn3 = I3 = 0: swing D[:, 3] = 0 (%g %g %g %g)",
        D[12], D[13], D[14], D[15]);
  tau4[3] = 1e300;
  CHECK_STATUS(slopesim_swing_forward_dynamics(q4, qd4, tau4, p, ps, gb, qdd), SLOPESIM_E_RESULT, "singular swing D");
  CHECK(api_all_nan(qdd, 4), "singular swing D: qdd NaN");
}

/* No hidden state: interleaved calls give bitwise the same results. */
static void test_stateless(void) {
  slopesim_real a1[3], a2[3], b[3];
  const slopesim_real *q0 = ref_in_q, *q1 = ref_in_q + 3, *qd = ref_in_qd, *tau = ref_in_tau, *gs = ref_in_g_s;
  CHECK_STATUS(slopesim_forward_dynamics(q0, qd, tau, ref_in_p, gs, a1), SLOPESIM_OK, "fd 1");
  CHECK_STATUS(slopesim_forward_dynamics(q1, qd + 3, tau + 3, ref_in_p + SLOPESIM_NP, gs + 3, b), SLOPESIM_OK, "fd 2");
  CHECK_STATUS(slopesim_forward_dynamics(q0, qd, tau, ref_in_p, gs, a2), SLOPESIM_OK, "fd 3");
  CHECK(same_or_both_nan(a1, a2, 3), "forward_dynamics is stateless");
}

/* ================================================================ main */
static const struct { const char *name; void (*fn)(void); } tests[] = {
  {"meta", test_meta},
  {"check_params", test_check_params},
  {"reference_single", test_reference_single},
  {"reference_batch", test_reference_batch},
  {"batch_arguments", test_batch_arguments},
  {"batch_failing_sample", test_batch_failing_sample},
  {"error_contract", test_error_contract},
  {"result_errors", test_result_errors},
  {"identities", test_identities},
  {"gravity", test_gravity},
  {"inverse_kinematics", test_inverse_kinematics},
  {"newton_euler", test_newton_euler},
  {"regressor_identities", test_regressor_identities},
  {"regressor_newton_euler", test_regressor_newton_euler},
  {"batch_multiple_blocks", test_batch_multiple_blocks},
  {"batch_near_singular", test_batch_near_singular},
  {"swing_newton_euler", test_swing_newton_euler},
  {"swing_identities", test_swing_identities},
  {"swing_result_errors", test_swing_result_errors},
  {"stateless", test_stateless},
};

int main(int argc, char **argv) {
  const char *filter = NULL;
  size_t t;
  int a, n_run = 0, n_tests_failed = 0;
  for (a = 1; a < argc; ++a) {
    if (!strcmp(argv[a], "-v")) verbose = 1;
    else filter = argv[a];
  }
  for (t = 0; t < sizeof tests / sizeof tests[0]; ++t) {
    int before = n_failed, checks = n_checks;
    if (filter && !strstr(tests[t].name, filter)) continue;
    test_name = tests[t].name;
    test_failed_checks = 0;
    tests[t].fn();
    ++n_run;
    if (n_failed > before) ++n_tests_failed;
    printf("%-4s %-22s %6d checks\n", n_failed > before ? "FAIL" : "ok", tests[t].name, n_checks - checks);
  }
  if (verbose) {
    int f_i;
    printf("largest relative error against the references (tolerance %g):\n", RTOL);
    for (f_i = 0; f_i < API_N_FN; ++f_i) printf("  %-30s %.3g\n", api_table[f_i].name, worst_err[f_i]);
    printf("largest relative error against the Newton-Euler references:\n");
    for (f_i = 0; f_i < 4; ++f_i)
      printf("  %-30s %.3g (tolerance %g)\n", rnea_names[f_i], worst_rnea[f_i], rnea_rtol[f_i]);
    printf("swing model: largest relative error against the spatial Newton-Euler references:\n");
    for (f_i = 0; f_i < SW_NREF; ++f_i)
      printf("  %-30s %.3g (tolerance %g)\n", sw_names[f_i], sw_worst[f_i], sw_rtol[f_i]);
  }
  printf("test_api: %d tests, %d checks, %d failed (%d tests), %d xfail (known deviations%s), %d xpass\n", n_run,
         n_checks, n_failed, n_tests_failed, n_xfail, verbose ? "" : "; -v lists them", n_xpass);
  return n_failed ? 1 : 0;
}
