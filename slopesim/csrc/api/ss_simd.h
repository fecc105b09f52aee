/* ss_simd.h -- the SIMD batch kernels of one instruction set (internal).
 *
 * Included by ss_simd_{sse2,avx2,avx512}.c after they select the instruction set
 * (#pragma GCC target / clang attribute) and define
 *   SS_VW           lanes (doubles per vector): 2, 4 or 8;
 *   SS_VBATCH_NAME  the name of the kernel set's entry point.
 * The derived kernels (slopesim_vkernels.h) run on lanes of ss_vd; this file moves the
 * samples in and out of lanes: a broadcast input (stride 0) is splat once per call, a
 * strided one gathered per group of SS_VW samples, the outputs scattered back.  The
 * driver is instantiated per function (ss_vrun is forced inline with a constant table),
 * so every size is a constant, the kernel is inlined and the gathers build the vectors
 * in registers.  A last, partial group is padded with copies of its last sample, whose
 * results are dropped.
 * The checks of the contract run here too, on the values while they are in vector
 * registers: every input an ordinary number (SS_VORDINARY_ACC: finite, and no magnitude
 * at which the kernels could overflow), a strided parameter vector in range, every
 * output finite.  The entry point returns 1 if all of them hold, 0 if any does not: the
 * caller then runs that block through the scalar path, which finds and reports it.
 */
/* No contraction into FMAs, whatever the build's flags (gcc in its GNU modes contracts
 * freely, clang within an expression by default; -ffp-contract=fast on the command line
 * still wins over clang's pragma): the same results on every instruction set. */
#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#elif defined(__GNUC__)
#pragma GCC optimize("fp-contract=off")
#endif
#include "ss_vmath.h"

typedef uint64_t ss_vu __attribute__((vector_size(8 * SS_VW)));

SS_INLINE ss_vd ss_vabs(ss_vd x) { return (ss_vd)((ss_vu)x & (ss_vu)ss_vset1i(INT64_MAX)); }

/* A divisor d = p +- q that lost more than 30 bits to cancellation (|d| < 2^-30 (|p| + |q|)):
 * its lane is flagged (top bit set). */
#define SS_VCANCEL(flag, d, mag) ((flag) |= (ss_vu)(ss_vabs(d) < (mag) * ss_vset1(0x1p-30)))

struct ss_vk {
  void (*kernel)(const ss_vd *const *in, ss_vd *const *out, ss_vu *flag);
  int n_in, n_out;
  int in_size[SS_MAX_IN], out_size[SS_MAX_OUT];
  int p_index; /* which input is the parameter vector, -1: none */
};

#include "slopesim_vkernels.h"

/* Element j of SS_VW consecutive samples, the first at p, s values apart. */
#if SS_VW == 2
#define SS_GATHER(p, s, j) ((ss_vd){(p)[j], (p)[(s) + (j)]})
#elif SS_VW == 4
#define SS_GATHER(p, s, j) ((ss_vd){(p)[j], (p)[(s) + (j)], (p)[2 * (s) + (j)], (p)[3 * (s) + (j)]})
#else
#define SS_GATHER(p, s, j)                                                                  \
  ((ss_vd){(p)[j], (p)[(s) + (j)], (p)[2 * (s) + (j)], (p)[3 * (s) + (j)], (p)[4 * (s) + (j)], \
           (p)[5 * (s) + (j)], (p)[6 * (s) + (j)], (p)[7 * (s) + (j)]})
#endif

/* The finiteness test of ss_core.h on lanes, in unsigned arithmetic: an all-ones exponent
 * plus one exponent step carries into the top bit, so *bad has a lane with its top bit set
 * iff some value is NaN or inf (or, from the range test, a parameter out of range). */
#define SS_VFINITE_ACC(bad, v) \
  ((bad) |= ((ss_vu)(v) & (ss_vu)ss_vset1i(0x7ff0000000000000)) + (ss_vu)ss_vset1i(0x0010000000000000))

/* Inputs: only ordinary magnitudes, 0 or 2^-64 <= |x| <= 2^64 (NaN and inf are not), take
 * the vector path.  Beyond, the products and quotients of a kernel can overflow or underflow,
 * and there a last-bit difference of sin/cos decides between a huge finite result and inf:
 * such blocks go through the scalar path, so their statuses are the one-state ones. */
#define SS_ORD_LO UINT64_C(0x3bf0000000000000) /* 2^-64 */
#define SS_ORD_HI UINT64_C(0x43f0000000000000) /* 2^64 */
#define SS_VORDINARY_ACC(bad, v)                                                               \
  do {                                                                                         \
    const ss_vu a_ = (ss_vu)(v) & (ss_vu)ss_vset1i(INT64_MAX);                                 \
    (bad) |= (ss_vu)((a_ - (ss_vu)ss_vset1i((int64_t)SS_ORD_LO) >                              \
                      (ss_vu)ss_vset1i((int64_t)(SS_ORD_HI - SS_ORD_LO))) &                    \
                     (a_ != (ss_vu)ss_vset1i(0)));                                             \
  } while (0)

/* Three-element rows (q, qd, tau, g_s, G, h, ...), contiguous: SS_VW rows are 3 vectors,
 * transposed with two-source shuffles instead of lane-by-lane inserts.  Lane l of
 * column j is element e = 3 l + j; SS_T1 picks it from the first two vectors when
 * e < 2 SS_VW, SS_T2 then takes the rest from the third. */
#if defined(__clang__)
#define SS_SHUFFLE(a, b, ...) __builtin_shufflevector((a), (b), __VA_ARGS__)
#else
#define SS_SHUFFLE(a, b, ...) __builtin_shuffle((a), (b), (ss_vi){__VA_ARGS__})
#endif
#define SS_E(l, j) (3 * (l) + (j))
#define SS_T1(l, j) (SS_E(l, j) < 2 * SS_VW ? SS_E(l, j) : 0)
#define SS_T2(l, j) (SS_E(l, j) < 2 * SS_VW ? (l) : SS_E(l, j) - SS_VW)
/* inverse: lane l of output vector v holds column j = e % 3 of row e / 3, e = v SS_VW + l */
#define SS_U(v, l) ((v) * SS_VW + (l))
#define SS_S1(v, l) (SS_U(v, l) % 3 < 2 ? (SS_U(v, l) % 3) * SS_VW + SS_U(v, l) / 3 : 0)
#define SS_S2(v, l) (SS_U(v, l) % 3 < 2 ? (l) : SS_VW + SS_U(v, l) / 3)
#if SS_VW == 2
#define SS_LANES(M, a) M(0, a), M(1, a)
#elif SS_VW == 4
#define SS_LANES(M, a) M(0, a), M(1, a), M(2, a), M(3, a)
#else
#define SS_LANES(M, a) M(0, a), M(1, a), M(2, a), M(3, a), M(4, a), M(5, a), M(6, a), M(7, a)
#endif
#define SS_T1_(l, j) SS_T1(l, j)
#define SS_T2_(l, j) SS_T2(l, j)
#define SS_S1_(l, v) SS_S1(v, l)
#define SS_S2_(l, v) SS_S2(v, l)
#define SS_COLUMN(v, j) SS_SHUFFLE(SS_SHUFFLE((v)[0], (v)[1], SS_LANES(SS_T1_, j)), (v)[2], SS_LANES(SS_T2_, j))
#define SS_ROWS(c, v) SS_SHUFFLE(SS_SHUFFLE((c)[0], (c)[1], SS_LANES(SS_S1_, v)), (c)[2], SS_LANES(SS_S2_, v))

/* SS_VW rows of 3 at p (contiguous) into the columns c[0..2]. */
SS_INLINE void ss_vload3(const double *p, ss_vd *c) {
  ss_vd v[3];
  memcpy(v, p, sizeof v);
  c[0] = SS_COLUMN(v, 0);
  c[1] = SS_COLUMN(v, 1);
  c[2] = SS_COLUMN(v, 2);
}

/* The columns c[0..2] back to SS_VW contiguous rows of 3 at p. */
SS_INLINE void ss_vstore3(double *p, const ss_vd *c) {
  ss_vd v[3];
  v[0] = SS_ROWS(c, 0);
  v[1] = SS_ROWS(c, 1);
  v[2] = SS_ROWS(c, 2);
  memcpy(p, v, sizeof v);
}

/* One group of SS_VW samples: input i of lane l at x[i] + l * stride[i].  Accumulates
 * the checks into *bad (a negative lane: a finding). */
SS_INLINE void ss_vgroup(const struct ss_vk *f, const double *const *x, const long *stride,
                         ss_vd *const *xb, ss_vd *const *yb, ss_vu *bad) {
  const ss_vd *in[SS_MAX_IN];
  ss_vd *out[SS_MAX_OUT];
  ss_vu acc = *bad;
  int i, j;
  SS_UNROLL
  for (i = 0; i < f->n_in; ++i) {
    in[i] = xb[i];
    if (f->in_size[i] == 3 && stride[i] == 3) {
      ss_vload3(x[i], xb[i]);
      SS_VORDINARY_ACC(acc, xb[i][0]);
      SS_VORDINARY_ACC(acc, xb[i][1]);
      SS_VORDINARY_ACC(acc, xb[i][2]);
    } else if (f->in_size[i] == 1 && stride[i] == 1) { /* a contiguous scalar: one load */
      memcpy(&xb[i][0], x[i], sizeof(ss_vd));
      SS_VORDINARY_ACC(acc, xb[i][0]);
    } else if (stride[i]) {
      SS_UNROLL
      for (j = 0; j < f->in_size[i]; ++j) {
        xb[i][j] = SS_GATHER(x[i], stride[i], j);
        SS_VORDINARY_ACC(acc, xb[i][j]);
      }
    }
  }
  if (f->p_index >= 0 && stride[f->p_index]) { /* the ranges of ss_ranges_ok, per lane */
    const ss_vd *p = xb[f->p_index], zero = ss_vset1(0.0);
    acc |= (ss_vu) ~((ss_vi)(p[SLOPESIM_P_M1] > zero) & (ss_vi)(p[SLOPESIM_P_M2] > zero) & (ss_vi)(p[SLOPESIM_P_M3] > zero) &
             (ss_vi)(p[SLOPESIM_P_L1] > zero) & (ss_vi)(p[SLOPESIM_P_L2] > zero) & (ss_vi)(p[SLOPESIM_P_L3] > zero) &
             (ss_vi)(p[SLOPESIM_P_I1] >= zero) & (ss_vi)(p[SLOPESIM_P_I2] >= zero) &
             (ss_vi)(p[SLOPESIM_P_I3] >= zero));
  }
  SS_UNROLL
  for (i = 0; i < f->n_out; ++i) out[i] = yb[i];
  f->kernel(in, out, &acc);
  SS_UNROLL
  for (i = 0; i < f->n_out; ++i) {
    SS_UNROLL
    for (j = 0; j < f->out_size[i]; ++j) SS_VFINITE_ACC(acc, yb[i][j]);
  }
  *bad = acc;
}

/* Lanes 0..w-1 of the outputs to sample after sample. */
SS_INLINE void ss_vscatter(const struct ss_vk *f, long w, ss_vd *const *yb, double *const *y, long k) {
  int i, j;
  long l;
  SS_UNROLL
  for (i = 0; i < f->n_out; ++i) {
    double *dst = y[i] + k * f->out_size[i];
    if (f->out_size[i] == 3 && w == SS_VW) {
      ss_vstore3(dst, yb[i]);
      continue;
    }
    for (l = 0; l < w; ++l) {
      SS_UNROLL
      for (j = 0; j < f->out_size[i]; ++j) dst[l * f->out_size[i] + j] = yb[i][j][l];
    }
  }
}

SS_INLINE int ss_vrun(const struct ss_vk *f, long m, const double *const *x, const long *stride,
                      double *const *y) {
  /* lane buffers: the values of every input, of every output, one after the other */
  ss_vd xv[SS_VK_MAX_IN_VALUES], yv[SS_VK_MAX_OUT_VALUES];
  ss_vd *xb[SS_MAX_IN], *yb[SS_MAX_OUT];
  const double *xk[SS_MAX_IN];
  ss_vu bad = (ss_vu)ss_vset1i(0);
  long k, l;
  int i, j, off;
  SS_UNROLL
  for (i = 0, off = 0; i < f->n_in; off += f->in_size[i], ++i) xb[i] = xv + off;
  SS_UNROLL
  for (i = 0, off = 0; i < f->n_out; off += f->out_size[i], ++i) yb[i] = yv + off;
  SS_UNROLL
  for (i = 0; i < f->n_in; ++i)
    if (!stride[i]) {
      SS_UNROLL
      for (j = 0; j < f->in_size[i]; ++j) {
        xb[i][j] = ss_vset1(x[i][j]);
        SS_VORDINARY_ACC(bad, xb[i][j]);
      }
    }
  for (k = 0; k + SS_VW <= m; k += SS_VW) {
    SS_UNROLL
    for (i = 0; i < f->n_in; ++i) xk[i] = x[i] + k * stride[i];
    ss_vgroup(f, xk, stride, xb, yb, &bad);
    ss_vscatter(f, SS_VW, yb, y, k);
  }
  if (k < m) { /* the partial group: its samples, then copies of the last one */
    double pad[SS_VW * SS_VK_MAX_IN_VALUES];
    long pad_stride[SS_MAX_IN];
    SS_UNROLL
    for (i = 0, off = 0; i < f->n_in; off += f->in_size[i], ++i) {
      double *dst = pad + SS_VW * off;
      xk[i] = stride[i] ? dst : x[i];
      pad_stride[i] = stride[i] ? f->in_size[i] : 0;
      if (!stride[i]) continue;
      for (l = 0; l < SS_VW; ++l) {
        const double *src = x[i] + (k + (k + l < m ? l : m - 1 - k)) * stride[i];
        SS_UNROLL
        for (j = 0; j < f->in_size[i]; ++j) dst[l * f->in_size[i] + j] = src[j];
      }
    }
    ss_vgroup(f, xk, pad_stride, xb, yb, &bad);
    ss_vscatter(f, m - k, yb, y, k);
  }
  return !ss_vm_any_((ss_vi)(bad >> 63));
}

/* One instantiation of the driver per function (SS_VK_CASES: slopesim_vkernels.h). */
int SS_VBATCH_NAME(int simd_id, long m, const double *const *x, const long *stride, double *const *y) {
#define SS_VK_CASE(id) \
  case id: return ss_vrun(&ss_vk_table[id], m, x, stride, y);
  switch (simd_id) {
    SS_VK_CASES
    default: return 0;
  }
#undef SS_VK_CASE
}
