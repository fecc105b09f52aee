/* ss_vmath.h -- branch-free vector sine and cosine on GCC/Clang vector extensions.
 *
 * The including translation unit defines, before #include "ss_vmath.h":
 *   SS_VW            lanes per vector: 2, 4 or 8 doubles;
 *   SS_VFMA(a,b,c)   optionally, a fused a*b + c on ss_vd, for the polynomials.  E.g.
 *                      #pragma GCC target("avx2,fma")          (clang: #pragma clang attribute
 *                      #include <immintrin.h>                   push(__attribute__((target(
 *                      #define SS_VW 4                          "avx2,fma"))), apply_to = function))
 *                      #define SS_VFMA(a, b, c) _mm256_fmadd_pd((a), (b), (c))
 *                    (AVX-512F: SS_VW 8 and _mm512_fmadd_pd).  Without it: (a) * (b) + (c).
 * It gets ss_vd (SS_VW doubles), ss_vi (SS_VW int64_t) and, all static inline, reentrant,
 * without globals:
 *   ss_vd ss_vsin(ss_vd x);  ss_vd ss_vcos(ss_vd x);
 *   void  ss_vsincos(ss_vd x, ss_vd *s, ss_vd *c);   one shared range reduction
 *   ss_vd ss_vset1(double a);  ss_vi ss_vset1i(int64_t a);   broadcasts
 * ss_vsin(x) and ss_vcos(x) are bitwise the lanes of ss_vsincos(x).
 *
 * ALGORITHM (per lane, no per-lane branch on the fast path)
 *  1. k = nearest integer to |x| * 2/pi: adding 1.5 * 2^52 to the product leaves k in the low
 *     mantissa bits of the sum (so k mod 4, the quadrant, is an integer AND); subtracting it
 *     again gives k as a double.  Needs round-to-nearest: -ffast-math is refused below.
 *  2. Cody-Waite: r = |x| - k * pi/2 as a double-double rh + rl, with pi/2 = P1 + P2 + P3 + P4:
 *     P1..P3 carry 31, 32 and 28 significant bits, so k * Pi is exact for k < 2^21; P4 is the
 *     next 53 bits; the split holds pi/2 to 2^-160.  Each subtraction is a Fast2Sum, exact
 *     because either the minuend is the larger or the difference is representable (the
 *     classic Cody-Waite argument), and the three rounding errors go into rl.  Four parts, not
 *     three: doubles below 2^20 come within 2^-60.5 of a multiple of pi/2 (x = 0x1.6c6cbc45dc8dep+5
 *     = 29 pi/2 + 2^-60.5), so k pi/2 must be right to ~2^-120; a 33 + 33 + 53-bit split (pi/2
 *     to 2^-123) leaves r itself 1.06 ulp off at x = 0x1.93c05c9ed3cbcp+18 (k = 263205).
 *     Replaying this reduction exactly on the double nearest to k pi/2 for every k <= 667544
 *     (the smallest |r| for each k): |rh + rl - r| <= 5e-11 ulp(r).
 *  3. Both kernels on [-pi/4, pi/4] (r slightly beyond it from rounding the product is fine):
 *       sin(rh + rl) = rh + rh^3 (S1 + z S2 + ... + z^5 S6) + (1 - z/2) rl,  z = rh^2,
 *       cos(rh + rl) = 1 - z/2 + z^2 (C1 + z C2 + ... + z^5 C6) - rh rl,
 *     evaluated as in fdlibm's __kernel_sin / __kernel_cos (the branch-free FreeBSD form:
 *     1 - z/2 is split into w + ((1 - w) - z/2) so it adds without losing its low bits).
 *  4. Quadrant by lane masks: odd k swaps the two kernels (bit select), bit 1 of k (and of
 *     k + 1 for cos) flips the sign, and sin gets the sign of x (sin is odd; +-0 keep their
 *     sign, denormals and |x| < 2^-27 come out as x exactly).
 *  5. One branch per call, predicted not taken: if any lane has !(|x| <= SS_VMATH_FAST_MAX)
 *     (large, +-inf or NaN), those lanes (only) are recomputed with libm sin/cos, so every
 *     double input gives a correct result and non-finite ones give libm's NaN.
 *
 * CONSTANTS
 *  S1..S6, C1..C6: the Remez (minimax) coefficients of fdlibm k_sin.c / k_cos.c (Sun
 *  Microsystems 1993, "freely granted, provided that this notice is preserved"; the same
 *  in FreeBSD msun, musl, bionic), relative error <= 2^-58 on [-pi/4, pi/4] (fdlibm's figure).
 *  P1..P4: pi/2 cut into 31-, 32-, 28- and 53-bit pieces (truncations of pi/2 to 33-bit
 *  boundaries; they are fdlibm's pio2_1, pio2_2, pio2_3, pio2_3t).  2/pi is rounded to
 *  nearest.  All as exact hexadecimal literals.
 *
 * FAST RANGE: |x| <= SS_VMATH_FAST_MAX = 2^20 (k <= 667544; k * P1..P3 stay exact up to
 *  k < 2^21, i.e. |x| < 3.29e6, so the limit has a factor 3 margin).
 *
 * MEASURED ERROR (tests/c/vmath_accuracy.c; gcc 12.2 and clang 14, SS_VW 2 / 4 / 8, with and
 *  without SS_VFMA; 1e7 uniform arguments in each of |x| <= pi/4, 2 pi, 100, 2^20, 1e7
 *  log-uniform in 2^-40 .. 2^20, 1e6 near multiples of pi/2, special values and the hardest
 *  reductions of every binade):
 *    vs the exact value (sinl/cosl; mpmath at 160 bits agrees on 1e5 of them):
 *      max 0.783 ulp (sin), 0.779 ulp (cos); mean |error| 0.25 ulp; 97 % correctly rounded;
 *    vs glibc 2.36 sin/cos: at most 1 ulp apart (3 % of the results differ by 1 ulp).
 *  The results do not depend on the width; SS_VFMA changes a few last bits, not the maxima.
 *  The test holds every result to SS_VMATH_MAX_ULP = 1.0 ulp.
 */
#ifndef SS_VMATH_H
#define SS_VMATH_H

#if !defined(SS_VW) || (SS_VW != 2 && SS_VW != 4 && SS_VW != 8)
#error "ss_vmath.h: define SS_VW as 2, 4 or 8 before including it"
#endif
#if defined(__FAST_MATH__)
#error "ss_vmath.h: the range reduction needs IEEE round-to-nearest; do not use -ffast-math"
#endif

#include <math.h>
#include <stdint.h>

#define SS_VMATH_FAST_MAX 1048576.0 /* 2^20: beyond it (and for inf, NaN) libm is called */
#define SS_VMATH_MAX_ULP 1.0        /* error bound the accuracy test enforces (measured 0.783) */

/* One definition of the lane types per translation unit (and one width per unit). */
#ifndef SS_VTYPES_DEFINED
#define SS_VTYPES_DEFINED SS_VW
typedef double ss_vd __attribute__((vector_size(8 * SS_VW)));
typedef int64_t ss_vi __attribute__((vector_size(8 * SS_VW)));
#elif SS_VTYPES_DEFINED != SS_VW
#error "ss_vmath.h: ss_vd was already defined for another SS_VW"
#endif

/* Forced: the compiler would otherwise keep one out-of-line copy (vectors through memory) and
 * could not share the work of sin(a) and cos(a) written as two calls. */
#define SS_VM_INLINE static inline __attribute__((always_inline))

#ifdef SS_VFMA
#define SS_VM_FMA(a, b, c) SS_VFMA(a, b, c)
#else
#define SS_VM_FMA(a, b, c) ((a) * (b) + (c))
#endif

SS_VM_INLINE ss_vd ss_vset1(double a) {
#if SS_VW == 2
  ss_vd v = {a, a};
#elif SS_VW == 4
  ss_vd v = {a, a, a, a};
#else
  ss_vd v = {a, a, a, a, a, a, a, a};
#endif
  return v;
}

SS_VM_INLINE ss_vi ss_vset1i(int64_t a) {
#if SS_VW == 2
  ss_vi v = {a, a};
#elif SS_VW == 4
  ss_vi v = {a, a, a, a};
#else
  ss_vi v = {a, a, a, a, a, a, a, a};
#endif
  return v;
}

/* Nonzero if any lane of the mask is set (an OR over lanes, no branch). */
SS_VM_INLINE int ss_vm_any_(ss_vi m) {
  int64_t acc = m[0];
  int i;
  for (i = 1; i < SS_VW; ++i) acc |= m[i];
  return acc != 0;
}

/* The fast path for all lanes: *s = sin(x), *c = cos(x) for |x| <= SS_VMATH_FAST_MAX; the
 * lanes beyond get some finite or NaN value.  Returns the mask of those lanes. */
SS_VM_INLINE ss_vi ss_vm_sincos_fast_(ss_vd x, ss_vd *s, ss_vd *c) {
  const ss_vi sign = ss_vset1i(INT64_MIN);
  const ss_vd toint = ss_vset1(0x1.8p52); /* 1.5 * 2^52 */
  const ss_vd half = ss_vset1(0.5), one = ss_vset1(1.0);
  const ss_vd S1 = ss_vset1(-0x1.5555555555549p-3), S2 = ss_vset1(0x1.111111110f8a6p-7),
              S3 = ss_vset1(-0x1.a01a019c161d5p-13), S4 = ss_vset1(0x1.71de357b1fe7dp-19),
              S5 = ss_vset1(-0x1.ae5e68a2b9cebp-26), S6 = ss_vset1(0x1.5d93a5acfd57cp-33);
  const ss_vd C1 = ss_vset1(0x1.555555555554cp-5), C2 = ss_vset1(-0x1.6c16c16c15177p-10),
              C3 = ss_vset1(0x1.a01a019cb1590p-16), C4 = ss_vset1(-0x1.27e4f809c52adp-22),
              C5 = ss_vset1(0x1.1ee9ebdb4b1c4p-29), C6 = ss_vset1(-0x1.8fae9be8838d4p-37);
  ss_vi xs, q, odd, ssign, csign, sb, cb;
  ss_vd ax, t, k, a, b, c3, d, rh, rl, lo, e2, e3, e4, z, w, v, ps, pc, hz, wc, sk, ck;

  xs = (ss_vi)x & sign;
  ax = (ss_vd)((ss_vi)x ^ xs);

  /* 1. k = round(|x| * 2/pi); its low bits are those of t's mantissa. */
  t = SS_VM_FMA(ax, ss_vset1(0x1.45f306dc9c883p-1), toint);
  k = t - toint;
  q = (ss_vi)t & ss_vset1i(3);

  /* 2. r = |x| - k pi/2 = rh + rl.  k*P1, k*P2, k*P3 are exact; the first difference too. */
  a = ax - k * ss_vset1(0x1.921fb54400000p+0);
  d = k * ss_vset1(0x1.0b4611a600000p-34);
  b = a - d;
  e2 = (a - b) - d;
  d = k * ss_vset1(0x1.3198a2e000000p-69);
  c3 = b - d;
  e3 = (b - c3) - d;
  d = k * ss_vset1(0x1.b839a252049c1p-104);
  rh = c3 - d;
  e4 = (c3 - rh) - d;
  lo = (e2 + e3) + e4; /* |lo| <~ 2 ulp(rh): renormalise so the kernels see |rl| <= ulp/2 */
  a = rh + lo;
  rl = lo - (a - rh);
  rh = a;

  /* 3. Kernels (fdlibm). */
  z = rh * rh;
  w = z * z;
  v = z * rh;
  ps = SS_VM_FMA(z * w, SS_VM_FMA(z, S6, S5), SS_VM_FMA(z, SS_VM_FMA(z, S4, S3), S2));
  sk = rh - ((z * (half * rl - v * ps) - rl) - v * S1);
  pc = SS_VM_FMA(w * w, SS_VM_FMA(z, SS_VM_FMA(z, C6, C5), C4),
                 z * SS_VM_FMA(z, SS_VM_FMA(z, C3, C2), C1));
  hz = half * z;
  wc = one - hz;
  ck = wc + (((one - wc) - hz) + (z * pc - rh * rl));

  /* 4. Quadrant: odd k swaps sin and cos; k & 2 negates sin, (k + 1) & 2 negates cos. */
  odd = -(q & ss_vset1i(1));
  sb = ((ss_vi)sk & ~odd) | ((ss_vi)ck & odd);
  cb = ((ss_vi)ck & ~odd) | ((ss_vi)sk & odd);
  ssign = (-(q & ss_vset1i(2)) & sign) ^ xs;
  csign = -((q + ss_vset1i(1)) & ss_vset1i(2)) & sign;
  *s = (ss_vd)(sb ^ ssign);
  *c = (ss_vd)(cb ^ csign);

  /* 5. Lanes for libm: NaN fails the comparison, so it is caught too. */
  return ~(ss_vi)(ax <= ss_vset1(SS_VMATH_FAST_MAX));
}

/* The rare lanes for libm, out of line so that the vector code stays small. */
static __attribute__((noinline, cold, unused)) void ss_vm_libm_(const ss_vd *x, const ss_vi *slow,
                                                                ss_vd *s, ss_vd *c) {
  int i;
  for (i = 0; i < SS_VW; ++i)
    if ((*slow)[i]) {
      if (s) (*s)[i] = sin((*x)[i]);
      if (c) (*c)[i] = cos((*x)[i]);
    }
}

SS_VM_INLINE void ss_vsincos(ss_vd x, ss_vd *s, ss_vd *c) {
  ss_vd sv, cv;
  ss_vi slow = ss_vm_sincos_fast_(x, &sv, &cv);
  if (__builtin_expect(ss_vm_any_(slow), 0)) ss_vm_libm_(&x, &slow, &sv, &cv);
  *s = sv;
  *c = cv;
}

SS_VM_INLINE ss_vd ss_vsin(ss_vd x) {
  ss_vd sv, cv;
  ss_vi slow = ss_vm_sincos_fast_(x, &sv, &cv);
  if (__builtin_expect(ss_vm_any_(slow), 0)) ss_vm_libm_(&x, &slow, &sv, 0);
  return sv;
}

SS_VM_INLINE ss_vd ss_vcos(ss_vd x) {
  ss_vd sv, cv;
  ss_vi slow = ss_vm_sincos_fast_(x, &sv, &cv);
  if (__builtin_expect(ss_vm_any_(slow), 0)) ss_vm_libm_(&x, &slow, 0, &cv);
  return cv;
}

#endif /* SS_VMATH_H */
