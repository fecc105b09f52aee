/* ss_core.h -- the checks and calling contract shared by every public function (internal).
 *
 * Each generated function is described by a table (struct ss_fn, emitted by
 * `make derive` into slopesim_functions.c); the public one-state and batch
 * entry points are one-line calls of ss_eval and ss_batch with it.  Both are
 * static inline and forced inline, so each entry point is compiled with its
 * own constant table: the loops over inputs unroll and the checks cost a few
 * integer operations per value.
 *
 * Contract (slopesim.h): finite inputs and parameter ranges are checked, the
 * kernel runs, its outputs are checked, and on any error every output is NaN.
 */
#ifndef SS_CORE_H
#define SS_CORE_H

#include <limits.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "slopesim.h"
#ifndef casadi_real
#define casadi_real SLOPESIM_REAL
#endif
#include "slopesim_arm.h"

#if defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__
#error "slopesim: the NaN/inf checks need IEEE semantics; do not build with -ffast-math or -ffinite-math-only"
#endif

/* libm in the build's precision, for the hand-written arithmetic (inverse kinematics):
 * sinf/cosf/atan2f/sqrtf/fabsf when slopesim_real is float, so a float build calls no double
 * function (an FPU without double, e.g. Cortex-M4F, would emulate it in software). */
#define SS_PRECISION_float 1
#define SS_PRECISION_double 2
#define SS_CAT_(a, b) a##b
#define SS_CAT(a, b) SS_CAT_(a, b)
#if SS_CAT(SS_PRECISION_, SLOPESIM_REAL) == 1
#define ss_sin sinf
#define ss_cos cosf
#define ss_atan2 atan2f
#define ss_sqrt sqrtf
#define ss_fabs fabsf
#define SS_REAL_IS_FLOAT 1
#elif SS_CAT(SS_PRECISION_, SLOPESIM_REAL) == 2
#define ss_sin sin
#define ss_cos cos
#define ss_atan2 atan2
#define ss_sqrt sqrt
#define ss_fabs fabs
#define SS_REAL_IS_FLOAT 0
#else
#error "slopesim: SLOPESIM_REAL must be float or double"
#endif

#if defined(__GNUC__) || defined(__clang__)
#define SS_INLINE static inline __attribute__((always_inline))
#else
#define SS_INLINE static inline
#endif

/* SIMD batch kernels: x86-64 with gcc or clang (vector extensions, target attributes);
 * -DSLOPESIM_NO_SIMD leaves them out.  They compute in double: a float build has none (its
 * objects then reference no double function). */
/* (Not on Windows: MinGW's gcc misaligns 32- and 64-byte stack vectors, and clang-cl lacks
 * the run-time CPU test without compiler-rt; untested there, so left out.) */
#if !defined(SLOPESIM_NO_SIMD) && defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__)) && \
    !defined(_WIN32) && !SS_REAL_IS_FLOAT
#define SS_HAVE_SIMD 1
#else
#define SS_HAVE_SIMD 0
#endif

/* Full unrolling of the loops over a function's inputs and outputs: with the table a
 * constant, every size and pointer is then known and the checks compile to straight code.
 * gcc needs the hint; clang unrolls such loops by itself (and, asked to, warns where it
 * cannot: -Wpass-failed). */
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 8
#define SS_UNROLL _Pragma("GCC unroll 16")
#else
#define SS_UNROLL
#endif

#define SS_MAX_IN 8    /* inputs of the widest generated function (base_terms) */
#define SS_MAX_OUT 4   /* outputs */
#define SS_BLOCK 64    /* samples per block of a batch call: its inputs stay in cache */

/* A generated function: its kernel (CasADi convention) and its shapes. */
struct ss_fn {
  int (*kernel)(const casadi_real **arg, casadi_real **res, casadi_int *iw, casadi_real *w, int mem);
  int simd_id;                  /* index among the SIMD kernels (slopesim_vkernels.h), -1: none */
  int n_in, n_out;
  int in_size[SS_MAX_IN];       /* values per input; 1 = a scalar passed by value */
  int out_size[SS_MAX_OUT];
  int p_index;                  /* which input is the parameter vector p, -1: none */
  int ps_index;                 /* which input is the swing parameter vector ps, -1: none */
  int max_width;                /* the largest in/out size: bounds n in a batch */
};

/* The SIMD kernels of one instruction set (ss_simd.h): evaluate function simd_id on
 * m <= SS_BLOCK samples, writing contiguous outputs; 1 if every input is an ordinary
 * number (finite, 0 or 2^-64 <= |x| <= 2^64), a strided p in range and every output
 * finite, else 0. */
typedef int (*ss_vbatch_fn)(int simd_id, long m, const double *const *x, const long *stride,
                            double *const *y);
/* The best SIMD kernel set of this CPU, or NULL (scalar): slopesim_api.c. */
ss_vbatch_fn slopesim__simd_kernels(void);
/* The kernel sets (ss_simd_{sse2,avx2,avx512}.c). */
int slopesim__vbatch_sse2(int simd_id, long m, const double *const *x, const long *stride, double *const *y);
int slopesim__vbatch_avx2(int simd_id, long m, const double *const *x, const long *stride, double *const *y);
int slopesim__vbatch_avx512(int simd_id, long m, const double *const *x, const long *stride, double *const *y);

/* The bit pattern of every value OR-ed: an all-ones exponent (NaN, inf) plus one
 * exponent step carries into the sign bit.  Integer ORs have no rounding and are
 * associative, so there is no floating-point dependency chain and long runs vectorise. */
#define SS_FINITE_ACC(acc, x, n)                                           \
  do {                                                                     \
    long ss_i_;                                                            \
    for (ss_i_ = 0; ss_i_ < (long)(n); ++ss_i_) {                          \
      if (sizeof(slopesim_real) == sizeof(uint64_t)) {                     \
        uint64_t ss_b_;                                                    \
        memcpy(&ss_b_, (x) + ss_i_, sizeof ss_b_);                         \
        (acc) |= (ss_b_ & UINT64_C(0x7ff0000000000000)) + UINT64_C(0x0010000000000000); \
      } else {                                                             \
        uint32_t ss_b_;                                                    \
        memcpy(&ss_b_, (x) + ss_i_, sizeof ss_b_);                         \
        (acc) |= (uint64_t)((ss_b_ & UINT32_C(0x7f800000)) + UINT32_C(0x00800000)) << 32; \
      }                                                                    \
    }                                                                      \
  } while (0)
#define SS_ACC_FINITE(acc) (!((acc) >> 63))

/* 1 if all n values are finite. */
SS_INLINE int ss_finite(const slopesim_real *x, long n) {
  uint64_t acc = 0;
  SS_FINITE_ACC(acc, x, n);
  return SS_ACC_FINITE(acc);
}

static inline void ss_nan(slopesim_real *x, long n) {
  long i;
  if (!x) return;
  for (i = 0; i < n; ++i) x[i] = (slopesim_real)NAN;
}

/* Physical ranges of a finite parameter vector; & instead of && avoids branches. */
SS_INLINE int ss_ranges_ok(const slopesim_real *p) {
  return (p[SLOPESIM_P_M1] > 0) & (p[SLOPESIM_P_M2] > 0) & (p[SLOPESIM_P_M3] > 0) &
         (p[SLOPESIM_P_L1] > 0) & (p[SLOPESIM_P_L2] > 0) & (p[SLOPESIM_P_L3] > 0) &
         (p[SLOPESIM_P_I1] >= 0) & (p[SLOPESIM_P_I2] >= 0) & (p[SLOPESIM_P_I3] >= 0);
}

/* Physical ranges of a finite swing parameter vector ps (slopesim_layout.h): the link
 * inertias about their axes and in-plane normals, the swing body's mass and inertia >= 0. */
SS_INLINE int ss_swing_ranges_ok(const slopesim_real *ps) {
  return (ps[SLOPESIM_PS_IA1] >= 0) & (ps[SLOPESIM_PS_IA2] >= 0) & (ps[SLOPESIM_PS_IA3] >= 0) &
         (ps[SLOPESIM_PS_IT1] >= 0) & (ps[SLOPESIM_PS_IT2] >= 0) & (ps[SLOPESIM_PS_IT3] >= 0) &
         (ps[SLOPESIM_PS_M0] >= 0) & (ps[SLOPESIM_PS_I0] >= 0);
}

/* The parameter ranges of a function's inputs: p and ps where it has them. */
SS_INLINE int ss_fn_ranges_ok(const struct ss_fn *f, const slopesim_real *const *in) {
  return (f->p_index < 0 || ss_ranges_ok(in[f->p_index])) && (f->ps_index < 0 || ss_swing_ranges_ok(in[f->ps_index]));
}

/* The magnitudes the SIMD kernels take (ss_simd.h SS_VORDINARY_ACC): 0 or 2^-64 <= |x| <= 2^64. */
static inline int ss_ordinary(const slopesim_real *x, long n) {
  long i;
  for (i = 0; i < n; ++i) {
    const double a = fabs((double)x[i]);
    if (!(a == 0 || (a >= 0x1p-64 && a <= 0x1p64))) return 0;
  }
  return 1;
}

static inline int ss_params(const slopesim_real *p) {
  if (!ss_finite(p, SLOPESIM_NP)) return SLOPESIM_E_NONFINITE;
  return ss_ranges_ok(p) ? SLOPESIM_OK : SLOPESIM_E_PARAM;
}

SS_INLINE void ss_nan_outputs(const struct ss_fn *f, slopesim_real *const *out, long n) {
  int i;
  SS_UNROLL
  for (i = 0; i < f->n_out; ++i) ss_nan(out[i], n * f->out_size[i]);
}

/* One state: in[i] points at input i (a scalar input at its by-value copy). */
SS_INLINE int ss_eval(const struct ss_fn *f, const slopesim_real *const *in, slopesim_real *const *out) {
  const casadi_real *arg[SS_MAX_IN];
  casadi_real *res[SS_MAX_OUT];
  uint64_t acc = 0;
  int i, st = SLOPESIM_OK;
  SS_UNROLL
  for (i = 0; i < f->n_out; ++i) st |= !out[i];
  SS_UNROLL
  for (i = 0; i < f->n_in; ++i) st |= !in[i];
  if (st) {
    ss_nan_outputs(f, out, 1);
    return SLOPESIM_E_NULL;
  }
  /* one test over every input, then the parameter ranges */
  SS_UNROLL
  for (i = 0; i < f->n_in; ++i) SS_FINITE_ACC(acc, in[i], f->in_size[i]);
  if (!SS_ACC_FINITE(acc)) st = SLOPESIM_E_NONFINITE;
  else if (!ss_fn_ranges_ok(f, in)) st = SLOPESIM_E_PARAM;
  else {
    SS_UNROLL
    for (i = 0; i < f->n_in; ++i) arg[i] = in[i];
    SS_UNROLL
    for (i = 0; i < f->n_out; ++i) res[i] = out[i];
    if (f->kernel(arg, res, 0, 0, 0)) st = SLOPESIM_E_RESULT;
    SS_UNROLL
    for (i = 0; i < f->n_out; ++i) SS_FINITE_ACC(acc, out[i], f->out_size[i]);
    if (!SS_ACC_FINITE(acc)) st = SLOPESIM_E_RESULT;
  }
  if (st) ss_nan_outputs(f, out, 1);
  return st;
}

/* Sample k of a batch, through the one-state path: same checks, same status. */
SS_INLINE int ss_eval_sample(const struct ss_fn *f, long k, const slopesim_real *const *in,
                             const long *stride, slopesim_real *const *out) {
  const slopesim_real *ik[SS_MAX_IN];
  slopesim_real *ok[SS_MAX_OUT];
  int i;
  SS_UNROLL
  for (i = 0; i < f->n_in; ++i) ik[i] = in[i] + k * stride[i];
  SS_UNROLL
  for (i = 0; i < f->n_out; ++i) ok[i] = out[i] + k * f->out_size[i];
  return ss_eval(f, ik, ok);
}

/* n samples; input i of sample k at in[i] + k * stride[i]; outputs contiguous.
 * Blocks of SS_BLOCK samples.  With SIMD kernels, they run on the block and check its
 * values as they go (ss_simd.h); else a block of contiguous or broadcast inputs is checked
 * by vectorisable passes while it is in cache, then only the kernel runs per sample.  Any
 * finding (rare) sends the block through the per-sample path, which recomputes and
 * reports exactly as the one-state function.  Inputs broadcast to every sample (stride 0)
 * are checked once. */
SS_INLINE int ss_batch(const struct ss_fn *f, long n, const slopesim_real *const *in,
                       const long *stride, slopesim_real *const *out) {
  const casadi_real *arg[SS_MAX_IN];
  casadi_real *res[SS_MAX_OUT];
  long k, k0, m;
  int i, st = SLOPESIM_OK, first = SLOPESIM_OK, plain = 1, shared_ok = 1, p_ranges_ok = 1, fast;
#if SS_HAVE_SIMD
  ss_vbatch_fn simd = (sizeof(slopesim_real) == sizeof(double) && f->simd_id >= 0) ? slopesim__simd_kernels() : NULL;
#endif
  /* n < 0, or so large that n * width overflows a long: nothing can be written */
  if (n < 0 || n > LONG_MAX / f->max_width) return SLOPESIM_E_ARG;
  SS_UNROLL
  for (i = 0; i < f->n_in; ++i)
    if (stride[i] < 0 || (stride[i] > 0 && n - 1 > LONG_MAX / stride[i])) st = SLOPESIM_E_ARG;
  if (!st) {
    if (n == 0) return SLOPESIM_OK;
    SS_UNROLL
    for (i = 0; i < f->n_in; ++i) st |= !in[i];
    SS_UNROLL
    for (i = 0; i < f->n_out; ++i) st |= !out[i];
    if (st) st = SLOPESIM_E_NULL;
  }
  if (st) { /* rejected as a whole: every output NaN */
    ss_nan_outputs(f, out, n);
    return st;
  }
  SS_UNROLL
  for (i = 0; i < f->n_in; ++i) {
    plain &= stride[i] == 0 || stride[i] == f->in_size[i];
    if (stride[i] == 0) shared_ok &= ss_finite(in[i], f->in_size[i]);
  }
  if (f->p_index >= 0 && stride[f->p_index] == 0 && shared_ok) p_ranges_ok = ss_ranges_ok(in[f->p_index]);
  if (f->ps_index >= 0 && stride[f->ps_index] == 0 && shared_ok)
    p_ranges_ok &= ss_swing_ranges_ok(in[f->ps_index]);
#if SS_HAVE_SIMD
  /* a broadcast input the SIMD kernels would refuse in every block: the scalar path at once */
  for (i = 0; simd && i < f->n_in; ++i)
    if (!stride[i] && !ss_ordinary(in[i], f->in_size[i])) simd = NULL;
#endif
  for (k0 = 0; k0 < n; k0 += SS_BLOCK) {
    m = n - k0 < SS_BLOCK ? n - k0 : SS_BLOCK;
    fast = shared_ok && p_ranges_ok;
#if SS_HAVE_SIMD
    if (fast && simd) { /* the SIMD kernels check what they read and write */
      const double *xs[SS_MAX_IN];
      double *ys[SS_MAX_OUT];
      SS_UNROLL
      for (i = 0; i < f->n_in; ++i) xs[i] = (const double *)(in[i] + k0 * stride[i]);
      SS_UNROLL
      for (i = 0; i < f->n_out; ++i) ys[i] = (double *)(out[i] + k0 * f->out_size[i]);
      if (simd(f->simd_id, m, xs, stride, ys)) continue;
      /* a finding: the scalar block path below checks again and recomputes */
    }
#endif
    fast = fast && plain;
    for (i = 0; fast && i < f->n_in; ++i)
      if (stride[i]) fast = ss_finite(in[i] + k0 * stride[i], m * stride[i]);
    if (fast && f->p_index >= 0 && stride[f->p_index])
      for (k = k0; fast && k < k0 + m; ++k) fast = ss_ranges_ok(in[f->p_index] + k * stride[f->p_index]);
    if (fast && f->ps_index >= 0 && stride[f->ps_index])
      for (k = k0; fast && k < k0 + m; ++k) fast = ss_swing_ranges_ok(in[f->ps_index] + k * stride[f->ps_index]);
    if (fast) {
      uint64_t acc = 0;
      for (k = k0; k < k0 + m; ++k) {
        SS_UNROLL
        for (i = 0; i < f->n_in; ++i) arg[i] = in[i] + k * stride[i];
        SS_UNROLL
        for (i = 0; i < f->n_out; ++i) res[i] = out[i] + k * f->out_size[i];
        if (f->kernel(arg, res, 0, 0, 0)) fast = 0;
      }
      SS_UNROLL
      for (i = 0; i < f->n_out; ++i) SS_FINITE_ACC(acc, out[i] + k0 * f->out_size[i], m * f->out_size[i]);
      if (fast && SS_ACC_FINITE(acc)) continue;
    }
    /* a block with a finding: sample by sample through the one-state path */
    for (k = k0; k < k0 + m; ++k) {
      st = ss_eval_sample(f, k, in, stride, out);
      if (st && !first) first = st;
    }
  }
  return first;
}

#endif /* SS_CORE_H */
