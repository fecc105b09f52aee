/* fuzz_api.c -- seeded random and extreme inputs to every public function of slopesim.h.
 *
 *   make c-test     (built with -fsanitize=address,undefined -fno-sanitize-recover=all)
 *   ./fuzz_api_san [inputs per function (default 1000000)] [seed]
 *
 * Every call draws fresh inputs from a deterministic PRNG (splitmix64): ordinary
 * values, or ordinary values with elements replaced by extremes (NaN, +-inf,
 * -0.0, subnormals, +-DBL_MAX, +-1e300, +-1e6 rad, random exponents, random bit
 * patterns), whole inputs scaled to huge or tiny magnitudes, invalid parameter
 * vectors (negative, zero, huge, tiny, subnormal entries; the swing parameters ps
 * likewise: valid ones with zero inertias now and then, or a negative, huge or tiny
 * entry), NULL pointers, bad IK
 * branches, and for the batch forms random n (negative, 0, mostly 1..6, one in
 * ten up to 150, i.e. across the library's 64-sample blocks) and strides
 * (natural, 0, padded, negative).  Every call is checked against the contract
 * (api_table.h states the precedence of the codes):
 *   - the status is a valid slopesim_status, and one the contract allows for
 *     these inputs (E_NULL / E_ARG / E_NONFINITE / E_PARAM exactly when due);
 *   - any non-OK status: every non-NULL output is NaN; OK: every output finite;
 *   - ordinary inputs with a valid parameter vector: OK (the IK: OK at a
 *     target produced by the forward kinematics);
 *   - a batch: n == 0 writes nothing; otherwise every sample has the status of
 *     the one-state call on that sample's inputs and equals its result (bitwise,
 *     or both NaN, on the scalar path; on a SIMD path the same NaN pattern, and
 *     for a valid sample of ordinary magnitudes agreement to 1e-9 of the largest
 *     entry -- the SIMD accuracy itself is measured by simd_accuracy.c; bitwise always
 *     for the functions without SIMD kernels, the identification regressors), and the
 *     batch status is the first non-OK status of the samples;
 *   - gravity_update equals gravity_swing_from_pitch_roll + gravity_torque.
 *   - a batch rejected as a whole (E_ARG for a negative stride with n > 0,
 *     E_NULL): every non-NULL output is NaN over all n samples.
 * Exits non-zero on the first 1000 contract violations (the first 20 printed).
 */
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "slopesim.h"
#include "api_table.h"
#include "splitmix64.h"

#define NMAX 150           /* largest batch: more than two of the library's 64-sample blocks */
#define NSMALL 6           /* most batches are small (1..NSMALL) */
#define BUF ((NMAX - 1) * (API_MAX_WIDTH + 3) + API_MAX_WIDTH + 1)  /* elements per input buffer */
#define OUT_SENTINEL ((slopesim_real)7.25)

/* ---------------------------------------------------------------- PRNG */
static uint64_t rng_state;

static uint64_t rnd64(void) { return splitmix64(&rng_state); }
static double u01(void) { return (double)(rnd64() >> 11) * (1.0 / 9007199254740992.0); }
static int rnd_int(int n) { return (int)(rnd64() % (uint64_t)n); }
static double uni(double a, double b) { return a + (b - a) * u01(); }
static int chance(double p) { return u01() < p; }

static double extreme(void) {
  double x;
  uint64_t bits;
  switch (rnd_int(24)) {
    case 0: return NAN;
    case 1: return -NAN;
    case 2: return INFINITY;
    case 3: return -INFINITY;
    case 4: return -0.0;
    case 5: return 0.0;
    case 6: return 4.9406564584124654e-324;   /* smallest subnormal */
    case 7: return -4.9406564584124654e-324;
    case 8: return 1e-310;                    /* subnormal */
    case 9: return DBL_MIN;
    case 10: return DBL_MAX;
    case 11: return -DBL_MAX;
    case 12: return 1e300;
    case 13: return -1e300;
    case 14: return 1e6;
    case 15: return -1e6;
    case 16: return uni(-1e6, 1e6);           /* large angle */
    case 17: return 1e154;                    /* its square is about to overflow */
    case 18: return -1e-300;
    case 19: return ldexp(uni(0.5, 1.0), rnd_int(2098) - 1074) * (chance(0.5) ? 1 : -1);
    case 20: return ldexp(uni(0.5, 1.0), rnd_int(2098) - 1074);
    case 21:
      bits = rnd64();
      memcpy(&x, &bits, sizeof x);            /* any double, NaN payloads included */
      return x;
    case 22: return 1.0e-8;
    default: return uni(-1e3, 1e3);
  }
}

/* E20-like magnitudes (Table 2) */
static const double e20[SLOPESIM_NP] = {119.285, 51.29, 15.0, 0.729, 0.476, 0.319, 1.62, 1.19, 0.638,
                                        26.09, 6.05, 0.51, 0.746, 0.551, 0.0, 0.0, 0.0};

static void valid_params(slopesim_real *p) {
  int k;
  for (k = 0; k < 3; ++k) {
    double L = e20[6 + k] * uni(0.2, 5.0), m = e20[k] * uni(0.2, 5.0);
    p[SLOPESIM_P_M1 + k] = (slopesim_real)m;
    p[SLOPESIM_P_L1 + k] = (slopesim_real)L;
    p[SLOPESIM_P_C1 + k] = (slopesim_real)(L * u01());
    p[SLOPESIM_P_I1 + k] = (slopesim_real)(chance(0.05) ? 0.0 : m * L * L / 12.0 * uni(0.01, 3.0));
    p[SLOPESIM_P_CN1 + k] = (slopesim_real)(chance(0.2) ? 0.0 : L * uni(-0.3, 0.3));  /* a bent link */
  }
  p[SLOPESIM_P_BX] = (slopesim_real)uni(-2, 2);
  p[SLOPESIM_P_BZ] = (slopesim_real)uni(-2, 2);
}

/* a valid swing parameter vector (the links' axial and transverse inertias from the in-plane ones of
 * E20-like magnitudes, a house of 200..3000 kg) */
static void valid_swing_params(slopesim_real *ps) {
  int k;
  for (k = 0; k < 3; ++k) {
    double I = e20[SLOPESIM_P_I1 + k] * uni(0.1, 5.0), ia = chance(0.1) ? 0.0 : I * uni(0.01, 1.0);
    ps[SLOPESIM_PS_IA1 + k] = (slopesim_real)ia;
    ps[SLOPESIM_PS_IT1 + k] = (slopesim_real)(chance(0.05) ? 0.0 : I + ia * uni(-1, 1));
  }
  ps[SLOPESIM_PS_M0] = (slopesim_real)(chance(0.05) ? 0.0 : uni(200, 3000));
  ps[SLOPESIM_PS_X0] = (slopesim_real)uni(-1.5, 0.5);
  ps[SLOPESIM_PS_Z0] = (slopesim_real)uni(-0.5, 1.5);
  ps[SLOPESIM_PS_I0] = (slopesim_real)(chance(0.05) ? 0.0 : uni(10, 3000));
}

/* an ordinary value for element e of input `name` */
static slopesim_real ordinary(const char *name, int e) {
  if (!strcmp(name, "q") || !strcmp(name, "q4") || !strcmp(name, "phi_tool")) return (slopesim_real)uni(-4, 4);
  if (!strcmp(name, "qd4")) return (slopesim_real)uni(-10, 10);
  if (!strcmp(name, "tau4")) return (slopesim_real)uni(-2e4, 2e4);
  if (!strcmp(name, "g_b")) return (slopesim_real)uni(-15, 15);
  if (!strcmp(name, "omega_b")) return (slopesim_real)uni(-3, 3);
  if (!strcmp(name, "alpha_b") || !strcmp(name, "a_b")) return (slopesim_real)uni(-15, 15);
  if (!strcmp(name, "pitch") || !strcmp(name, "roll") || !strcmp(name, "swing")) return (slopesim_real)uni(-4, 4);
  if (!strcmp(name, "qd")) return (slopesim_real)uni(-10, 10);
  if (!strcmp(name, "qdd")) return (slopesim_real)uni(-20, 20);
  if (!strcmp(name, "tau")) return (slopesim_real)uni(-5000, 5000);
  if (!strcmp(name, "g_s")) return (slopesim_real)uni(-15, 15);
  if (!strcmp(name, "g")) return (slopesim_real)uni(0, 20);
  if (!strcmp(name, "R_bw")) return (slopesim_real)uni(-1, 1);
  if (!strcmp(name, "x_tool")) return (slopesim_real)(e == 0 ? uni(-1, 5) : uni(-3, 3));
  return (slopesim_real)uni(-1, 1);
}

enum mode { M_ORDINARY, M_EXTREME, M_SCALED, M_NULL };

/* Fill one sample of input i of f.  Returns 1 if the values are "ordinary" (no extreme entry). */
static int fill_sample(const api_fn *f, int i, slopesim_real *x, int mode) {
  int e, w = f->in_width[i], clean = 1;
  if (f->in_kind[i] == ARG_PARAMS) valid_params(x);
  else if (f->in_kind[i] == ARG_SWING) valid_swing_params(x);
  else
    for (e = 0; e < w; ++e) x[e] = ordinary(f->in_name[i], e);
  if (mode == M_EXTREME) {
    for (e = 0; e < w; ++e)
      if (chance(0.12)) {
        x[e] = (slopesim_real)extreme();
        clean = 0;
      }
    if (f->in_kind[i] == ARG_PARAMS && chance(0.3)) {
      static const double badv[] = {0.0, -0.0, -1.0, -1e-300, -4.9406564584124654e-324, -1e300, 1e300, 1e-300};
      x[rnd_int(SLOPESIM_NP)] = (slopesim_real)badv[rnd_int((int)(sizeof badv / sizeof badv[0]))];
      clean = 0;
    }
    if (f->in_kind[i] == ARG_SWING && chance(0.3)) {   /* out of range (< 0) or extreme but valid */
      static const double badv[] = {-1.0, -1e-300, -4.9406564584124654e-324, -1e300, -0.0, 0.0, 1e300, 1e-300};
      x[rnd_int(SLOPESIM_NPS)] = (slopesim_real)badv[rnd_int((int)(sizeof badv / sizeof badv[0]))];
      clean = 0;
    }
  } else if (mode == M_SCALED) {
    double s = chance(0.5) ? ldexp(1.0, rnd_int(1000)) : ldexp(1.0, -rnd_int(1070));
    if (chance(0.5) || f->in_kind[i] == ARG_PARAMS || f->in_kind[i] == ARG_SWING)
      for (e = 0; e < w; ++e) x[e] = (slopesim_real)(x[e] * s);
    clean = 0;
  }
  return clean;
}

/* ---------------------------------------------------------------- bookkeeping */
static long n_calls, n_replays, n_violations, n_status[API_N_STATUS];
static long fn_inputs[API_N_FN + 2];   /* inputs fed to each function: calls + batch samples */
static long fn_calls[API_N_FN + 2][2];   /* [function][batch?] */

static void violation(const api_fn *f, const char *what, int st, const slopesim_real *const *in, int n_in_w) {
  ++n_violations;
  if (n_violations <= 20) {
    int i, e;
    printf("VIOLATION %s: %s (status %d %s)\n", f ? f->name : "?", what, st, slopesim_status_string(st));
    if (f && in)
      for (i = 0; i < f->n_in && n_in_w; ++i) {
        printf("    %s =", f->in_name[i]);
        if (!in[i]) printf(" NULL");
        else
          for (e = 0; e < f->in_width[i]; ++e) printf(" %.17g", (double)in[i][e]);
        printf("\n");
      }
  }
  if (n_violations >= 1000) {
    printf("fuzz_api: too many violations, stopping\n");
    exit(1);
  }
}

static void count_status(int st) {
  if (st >= 0 && st < API_N_STATUS) ++n_status[st];
}

static int same_or_both_nan(const slopesim_real *a, const slopesim_real *b, int n) {
  int i;
  for (i = 0; i < n; ++i)
    if (!(a[i] == b[i] || (isnan(a[i]) && isnan(b[i])))) return 0;
  return 1;
}

/* The checks common to every one-state call (also the batch replays). */
static void check_single(const api_fn *f, const slopesim_real *const *in, slopesim_real *const *out, int aux,
                         int st, int ordinary_inputs) {
  unsigned allowed;
  int j;
  if (!api_valid_status(st)) {
    violation(f, "invalid status code", st, in, 1);
    return;
  }
  allowed = api_allowed(f, in, out, aux);
  if (!(allowed & API_BIT(st))) violation(f, "status not allowed by the contract", st, in, 1);
  for (j = 0; j < f->n_out; ++j) {
    if (!out[j]) continue;
    if (st && !api_all_nan(out[j], f->out_width[j])) violation(f, "error but an output is not NaN", st, in, 1);
    if (!st && !api_all_finite(out[j], f->out_width[j])) violation(f, "OK but an output is not finite", st, in, 1);
  }
  if (ordinary_inputs && st != SLOPESIM_OK &&
      !(f->kind == API_IK && st == SLOPESIM_E_UNREACHABLE && ordinary_inputs == 1))
    violation(f, "ordinary inputs, valid parameters: expected OK", st, in, 1);
}

/* ---------------------------------------------------------------- one-state calls */
static slopesim_real in_buf[API_MAX_IN][BUF];
static slopesim_real out_buf[API_MAX_OUT][NMAX * API_MAX_OUT_WIDTH];
static slopesim_real rep_buf[API_MAX_OUT][API_MAX_OUT_WIDTH];

static void fuzz_single(const api_fn *f) {
  const slopesim_real *in[API_MAX_IN];
  slopesim_real *out[API_MAX_OUT];
  int i, j, st, aux = 0, mode, ordinary_inputs = 1;
  int r = rnd_int(100);
  mode = r < 40 ? M_ORDINARY : r < 85 ? M_EXTREME : r < 95 ? M_SCALED : M_NULL;
  for (i = 0; i < f->n_in; ++i) {
    if (!fill_sample(f, i, in_buf[i], mode == M_NULL ? (chance(0.5) ? M_EXTREME : M_ORDINARY) : mode))
      ordinary_inputs = 0;
    in[i] = in_buf[i];
    if (mode == M_NULL && f->in_kind[i] != ARG_SCALAR && chance(0.3)) {
      in[i] = NULL;
      ordinary_inputs = 0;
    }
  }
  for (j = 0; j < f->n_out; ++j) {
    for (i = 0; i < API_MAX_OUT_WIDTH; ++i) out_buf[j][i] = OUT_SENTINEL;
    out[j] = out_buf[j];
    if ((mode == M_NULL && chance(0.3)) || (f->out_optional[j] && chance(0.3))) {
      out[j] = NULL;
      if (!f->out_optional[j]) ordinary_inputs = 0;
    }
  }
  if (f->kind == API_IK) {
    int b = rnd_int(20);
    aux = b < 9 ? SLOPESIM_BRANCH_UP : b < 18 ? SLOPESIM_BRANCH_DOWN : b == 18 ? (int)rnd64() : (chance(0.5) ? INT_MIN : 2);
    if (aux != SLOPESIM_BRANCH_UP && aux != SLOPESIM_BRANCH_DOWN) ordinary_inputs = 0;
    /* ordinary IK: half the time a target the forward kinematics produced, so it must be OK */
    if (ordinary_inputs && chance(0.5) && in[2]) {
      slopesim_real q[3], J[6];
      q[0] = (slopesim_real)uni(-3, 3);
      q[1] = (slopesim_real)((aux == SLOPESIM_BRANCH_UP ? -1 : 1) * uni(0.05, 3.0));
      q[2] = (slopesim_real)uni(-3, 3);
      if (slopesim_tool_kinematics(q, in[2], in_buf[0], J, in_buf[1]) != SLOPESIM_OK)
        violation(f, "tool_kinematics failed on ordinary inputs", -1, NULL, 0);
      ordinary_inputs = 2;  /* reachable: must be OK */
    }
  }
  st = f->call(in, out, aux);
  ++n_calls;
  ++fn_calls[f - api_table][0];
  ++fn_inputs[f - api_table];
  count_status(st);
  check_single(f, in, out, aux, st, ordinary_inputs);
  if (f->kind == API_GRAVITY_UPDATE && st == SLOPESIM_OK) {
    /* == slopesim_gravity_swing_from_pitch_roll, then slopesim_gravity_torque */
    slopesim_real gs[3], G[3];
    int s1 = slopesim_gravity_swing_from_pitch_roll(*in[2], *in[3], *in[4], *in[5], gs);
    int s2 = s1 ? s1 : slopesim_gravity_torque(in[0], in[1], gs, G);
    n_replays += 2;
    if (s1 || s2 || !same_or_both_nan(G, out[0], 3) || (out[1] && !same_or_both_nan(gs, out[1], 3)))
      violation(f, "differs from gravity_swing_from_pitch_roll + gravity_torque", st, in, 1);
  }
}

/* ---------------------------------------------------------------- batch calls */
static void fuzz_batch(const api_fn *f) {
  const slopesim_real *in[API_MAX_IN];
  slopesim_real *out[API_MAX_OUT];
  long stride[API_MAX_IN], n, k;
  int i, j, st, pre, r = rnd_int(100), mode, null_mode = 0, first = SLOPESIM_OK, ordinary_inputs = 1;
  mode = r < 40 ? M_ORDINARY : r < 85 ? M_EXTREME : r < 95 ? M_SCALED : M_NULL;
  if (mode == M_NULL) {
    null_mode = 1;
    mode = chance(0.5) ? M_EXTREME : M_ORDINARY;
  }
  r = rnd_int(100);
  if (r < 3) n = -(long)(1 + rnd_int(3));
  else if (r < 4) n = LONG_MIN;
  else if (r < 9) n = 0;
  else if (r < 90) n = 1 + rnd_int(NSMALL);
  else n = 1 + rnd_int(NMAX);   /* several blocks, with and without failing samples */
  for (i = 0; i < f->n_in; ++i) {
    int w = f->in_width[i];
    r = rnd_int(100);
    stride[i] = r < 70 ? w : r < 90 ? 0 : r < 97 ? w + 1 + rnd_int(3) : (r < 99 ? -(long)(1 + rnd_int(w)) : LONG_MIN);
    for (k = 0; k < BUF; ++k) in_buf[i][k] = (slopesim_real)NAN;   /* padding: NaN */
    for (k = 0; k < (n > 0 ? n : 1); ++k) {
      long s = stride[i] >= 0 ? stride[i] : w;
      if (!fill_sample(f, i, in_buf[i] + k * s, mode)) ordinary_inputs = 0;
    }
    in[i] = in_buf[i];
    if (null_mode && chance(0.3)) in[i] = NULL;
  }
  for (j = 0; j < f->n_out; ++j) {
    for (k = 0; k < NMAX * API_MAX_OUT_WIDTH; ++k) out_buf[j][k] = OUT_SENTINEL;
    out[j] = out_buf[j];
    if (null_mode && chance(0.3)) out[j] = NULL;
  }
  st = f->batch(n, in, stride, out);
  ++n_calls;
  ++fn_calls[f - api_table][1];
  fn_inputs[f - api_table] += n > 0 ? n : 1;
  count_status(st);
  if (!api_valid_status(st)) {
    violation(f, "batch: invalid status code", st, NULL, 0);
    return;
  }
  pre = api_batch_precheck(f, n, in, stride, out);
  if (pre >= 0) {
    if (st != pre) violation(f, "batch: wrong status for n/stride/NULL", st, NULL, 0);
    if (pre != SLOPESIM_OK) {
      for (j = 0; j < f->n_out; ++j)
        if (out[j] && n > 0 && !api_all_nan(out[j], n * f->out_width[j]))
          violation(f, "batch rejected as a whole: an output is not NaN", st, NULL, 0);
    } else {
      for (j = 0; j < f->n_out; ++j)
        if (out[j] && out[j][0] != OUT_SENTINEL) violation(f, "batch n == 0 wrote an output", st, NULL, 0);
    }
    return;
  }
  /* replay every sample as a one-state call */
  for (k = 0; k < n; ++k) {
    const slopesim_real *sin_[API_MAX_IN];
    slopesim_real *sout[API_MAX_OUT];
    int sst;
    for (i = 0; i < f->n_in; ++i) sin_[i] = in[i] + k * stride[i];
    for (j = 0; j < f->n_out; ++j) sout[j] = rep_buf[j];
    sst = f->call(sin_, sout, 0);
    ++n_replays;
    check_single(f, sin_, sout, 0, sst, 0);
    for (j = 0; j < f->n_out; ++j) {
      const slopesim_real *bo = out[j] + k * f->out_width[j];
      if (!api_batch_agrees(bo, rep_buf[j], f->out_width[j],
                            sst == SLOPESIM_OK && api_sample_ordinary(f, in, k, stride) ? 1e-9 : INFINITY))
        violation(f, "batch sample differs from the one-state call", st, sin_, 1);
      /* a batch without SIMD kernels runs the scalar kernels: bitwise the one-state call */
      if (!f->simd && !same_or_both_nan(bo, rep_buf[j], f->out_width[j]))
        violation(f, "scalar batch sample not bitwise the one-state call", st, sin_, 1);
      if (sst && !api_all_nan(bo, f->out_width[j])) violation(f, "batch: failing sample not NaN", sst, sin_, 1);
      if (!sst && !api_all_finite(bo, f->out_width[j])) violation(f, "batch: OK sample not finite", sst, sin_, 1);
    }
    if (sst && !first) first = sst;
    if (ordinary_inputs && sst) violation(f, "batch: ordinary inputs, expected OK", sst, sin_, 1);
  }
  if (st != first) violation(f, "batch: status is not the first failing sample's", st, NULL, 0);
}

/* ---------------------------------------------------------------- the small functions */
static void fuzz_misc(void) {
  slopesim_real p[SLOPESIM_NP];
  int st, i, code;
  const char *s;
  switch (rnd_int(3)) {
    case 0:
      valid_params(p);
      if (chance(0.6))
        for (i = 0; i < SLOPESIM_NP; ++i)
          if (chance(0.15)) p[i] = (slopesim_real)extreme();
      st = slopesim_check_params(chance(0.05) ? NULL : p);
      ++n_calls;
      count_status(st);
      /* (the NULL case is covered: api_param_status(NULL) == E_NULL) */
      if (st != SLOPESIM_E_NULL && st != api_param_status(p))
        violation(NULL, "check_params: wrong status", st, NULL, 0);
      break;
    case 1:
      code = chance(0.5) ? rnd_int(9) - 1 : (int)rnd64();
      s = slopesim_status_string(code);
      ++n_calls;
      if (!s || !*s) violation(NULL, "status_string: NULL or empty", code, NULL, 0);
      break;
    default:
      ++n_calls;
      if (slopesim_real_size() != (int)sizeof(slopesim_real)) violation(NULL, "real_size", 0, NULL, 0);
  }
}

int main(int argc, char **argv) {
  long quota = argc > 1 ? atol(argv[1]) : 1000000L;   /* random inputs per function */
  uint64_t seed = argc > 2 ? (uint64_t)strtoull(argv[2], NULL, 0) : UINT64_C(20260505);
  int f_i, s, open;
  const api_fn *todo[API_N_FN];
  clock_t t0 = clock();
  double secs;
  rng_state = seed;
  /* until every function has had `quota` inputs (one-state calls plus batch samples) */
  for (;;) {
    open = 0;
    for (f_i = 0; f_i < API_N_FN; ++f_i)
      if (fn_inputs[f_i] < quota) todo[open++] = &api_table[f_i];
    if (!open) break;
    {
      const api_fn *f = todo[rnd_int(open)];
      int r = rnd_int(100);
      if (r < 3) fuzz_misc();
      else if (f->batch && r < 50) fuzz_batch(f);
      else fuzz_single(f);
    }
  }
  secs = (double)(clock() - t0) / CLOCKS_PER_SEC;
  printf("fuzz_api: %ld calls (+ %ld one-state replays) in %.1f s, seed %llu\n", n_calls, n_replays, secs,
         (unsigned long long)seed);
  printf("  statuses:");
  for (s = 0; s < API_N_STATUS; ++s) printf(" %d:%ld", s, n_status[s]);
  printf("\n  per function: one-state calls / batch calls / inputs (calls + batch samples):\n");
  for (f_i = 0; f_i < API_N_FN; ++f_i)
    printf("    %-30s %8ld / %8ld / %9ld\n", api_table[f_i].name, fn_calls[f_i][0], fn_calls[f_i][1],
           fn_inputs[f_i]);
  printf("fuzz_api: %ld contract violations\n", n_violations);
  return n_violations ? 1 : 0;
}
