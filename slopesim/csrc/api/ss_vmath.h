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
 *                    The library defines none, so that every instruction set gives the same
 *                    bits; the path without SS_VFMA is the one tuned and measured below.
 * It gets ss_vd (SS_VW doubles), ss_vi (SS_VW int64_t) and, all static inline, reentrant,
 * without globals:
 *   ss_vd ss_vsin(ss_vd x);  ss_vd ss_vcos(ss_vd x);
 *   void  ss_vsincos(ss_vd x, ss_vd *s, ss_vd *c);   one shared range reduction
 *   ss_vd ss_vset1(double a);  ss_vi ss_vset1i(int64_t a);   broadcasts
 * ss_vsin(x) and ss_vcos(x) are bitwise the lanes of ss_vsincos(x); written as two calls on the
 * same x they compile to one evaluation.  Without SS_VFMA the results do not depend on SS_VW,
 * the instruction set or the compiler (the libm lanes are libm's).
 *
 * THREE PATHS, ONE BRANCH PER CALL
 *   every lane |x| <= SS_VMATH_MEDIUM_MAX = 2^10: the medium path, inline and branch-free
 *     but for one range test, taken only if a lane is beyond (predicted not taken);
 *   a lane beyond: that call recomputes the vector out of line with the accurate path (the
 *     previous version of this file, to SS_VMATH_FAST_MAX = 2^20), keeping its values in the
 *     lanes beyond 2^10 (the others keep the medium path's, bit for bit);
 *   |x| > 2^20, +-inf, NaN: those lanes from libm sin / cos (libm's NaN for inf and NaN).
 * So every double input gets a correct result, within the bounds under MEASURED ERROR.
 *
 * MEDIUM PATH (per lane; about 58 vector instructions with the range test, 55 with AVX-512;
 *  the accurate path below takes about 90, and the range test was a loop through memory)
 *  1. k = nearest integer to x * 2/pi, signed: t = x * 2/pi + 1.5 * 2^52 leaves k in the low
 *     mantissa bits of t, two's complement for k < 0 (so k mod 4 is an AND of t's bits);
 *     k = t - 1.5 * 2^52 as a double.  Needs round-to-nearest: -ffast-math is refused below.
 *  2. Cody-Waite in three parts, r = x - k pi/2 with pi/2 = P1 + P2 + P3 (+ less than 2^-141):
 *       b = x - k P1 EXACTLY: P1 has 43 significant bits, so k P1 is exact for |k| <= 1303
 *         (|x| < 2047), and x (|x| > pi/4 where k != 0) and k P1 are multiples of 2^-53 with
 *         |b| < 1, so their difference is a double;
 *       d2 = k P2 EXACTLY (P2: the next 43 bits; |k| <= 1870);
 *       s1 = b - d2 rounded and e1 = (b - s1) - d2 its exact rounding error (Fast2Sum: where
 *         |b| < |d2|, b - d2 is itself a double, both being multiples of 2^-86 below 2^-33);
 *       d3 = k P3 rounded (|d3| < 2^-78.5 for |x| <= 2^10, error < 2^-132).
 *     So r = s1 + e1 - d3 to 2^-131 absolute, and relative even at the doubles nearest to a
 *     multiple of pi/2 (|r| >= 2^-60.5 below 2^10): cos(fl(pi/2)) = 6.123233995736766e-17 as
 *     libm's.  (Two parts, dropping e1 and d3, would be 4 operations cheaper and leave such
 *     results ~2^-88 off: up to 10^6 of their ulps.)
 *  3. Kernels on [-pi/4, pi/4] (a little beyond from rounding k is fine), z = s1^2:
 *       sin r = s1 - ((d3 - e1) - v F(z)),  v = z s1,
 *               F = S1 + z ((S2 + z S3) + z^2 ((S4 + z S5) + z^2 S6));
 *       cos r = 3/4 + ((1/4 - b^2/2) + (z^2 Q(z) + b d2)),
 *               Q = (C1 + z C2) + z^2 ((C3 + z C4) + z^2 (C5 + z C6)).
 *     The leading terms use r = s1 + (e1 - d3) and r^2 = b^2 - 2 b d + d^2 (d = d2 + d3;
 *     b d3 < 2^-78, d^2 < 2^-69, dropped), the polynomial terms s1 alone: what fdlibm's
 *     double-double rh + rl with its rl corrections buys, less the rl z/2 of sin(s1 + rl) =
 *     sin s1 + rl cos s1 (<= 0.15 ulp; two more operations).  cos: 1 - z/2 rounds to 2^-54,
 *     which fdlibm adds back; here 1/4 - b^2/2 is exact for b^2 >= 1/4 (Sterbenz), the sum in
 *     parentheses stays below 1/4 (rounding <= 2^-56) and 3/4 + it rounds once.  Same max
 *     error, two operations fewer (3-6 % of the time), but 89 % instead of 96 % of the cos
 *     kernel's results correctly rounded (fdlibm's form: w = 1 - b^2/2, w + (((1 - w) - b^2/2)
 *     + ...)).  Estrin's scheme where it costs no accuracy: a long Horner chain stalls the
 *     pipeline.  sin(+-0) = +-0 (the subtractions keep the sign); sin x = x and cos x = 1 for
 *     |x| < 2^-27.
 *  4. Quadrant k mod 4 = 0..3: (sin x, cos x) = (S, C), (C, -S), (-S, -C), (-C, S) with
 *     S = sin r, C = cos r: bit 0 of k swaps them (an XOR under a lane mask), bit 1 negates
 *     both, bit 0 the new cos again -- integer operations on t's bits.
 *  5. The range test, !(|x| <= 2^10) in any lane (NaN fails it too): an x86 movemask or
 *     AVX-512 mask compare (intrinsics where the compiler says the instruction set is there,
 *     GCC also under #pragma GCC target; clang's __builtin_reduce_or, also under its attribute
 *     pragma), else an OR of halves.
 *
 * ACCURATE PATH (out of line, only in calls with a lane |x| > 2^10; as before this version)
 *  k = round(|x| 2/pi); r = |x| - k pi/2 as a double-double rh + rl with pi/2 = P1 + P2 + P3 +
 *  P4 (31, 32, 28 and 53 bits; k * P1..P3 exact for k < 2^21; pi/2 to 2^-160), each
 *  subtraction a Fast2Sum, the errors summed into rl and renormalised: |rh + rl - r| <= 5e-11
 *  ulp(r) for every k <= 667544 (replayed on the double nearest each k pi/2); fdlibm's
 *  __kernel_sin / __kernel_cos with the rl terms (the branch-free FreeBSD form, compensated
 *  1 - z/2); the quadrant by masks on |x| and the sign of x restored.  Four parts: doubles
 *  below 2^20 come within 2^-60.5 of a multiple of pi/2 (x = 0x1.6c6cbc45dc8dep+5 = 29 pi/2 +
 *  2^-60.5), and this path keeps the error relative there too.
 *
 * CONSTANTS
 *  S1..S6, C1..C6: the Remez (minimax) coefficients of fdlibm k_sin.c / k_cos.c (Sun
 *  Microsystems 1993, "freely granted, provided that this notice is preserved"; the same
 *  in FreeBSD msun, musl, bionic), relative error <= 2^-58 on [-pi/4, pi/4] (fdlibm's figure;
 *  five terms each would leave about 2^-45 and 2^-50).  Medium path: P1 and P2 = the first
 *  43 and the next 43 bits of pi/2, P3 = the rest rounded to nearest.  Accurate path: P1..P4 =
 *  fdlibm's pio2_1, pio2_2, pio2_3, pio2_3t.  2/pi rounded to nearest.  All as exact hexadecimal
 *  literals (checked at 400 bits with mpmath).
 *
 * MEASURED ERROR (tests/c/vmath_accuracy.c, 10^7 arguments per range: uniform |x| <= pi/4, 2 pi,
 *  100, 2^10, 2^20, log-uniform 2^-40 .. 2^20, 10^6 near and at 2^-40 .. 2^-6 from multiples of
 *  pi/2, lanes mixing the three paths, special values, the hardest reductions of every binade;
 *  gcc 12.2 and clang 14, SS_VW 2 / 4 / 8, without and with SS_VFMA; vs sinl/cosl (~2^-63)):
 *    max 0.894 ulp (medium path 0.875 sin, 0.894 cos; accurate path 0.80); mean 0.26 ulp;
 *    92 % correctly rounded in the medium range (the sin kernel 97 %, the cos kernel 89 %; the
 *    accurate path 97 %); 1 ulp at most from glibc (about 8 % differ by 1 ulp, 3 % before);
 *    results below 1e-9 (x within 1e-9 of a multiple of pi/2): max 0.50 ulp, both paths.
 *  SS_VFMA changes a few last bits, not the maxima.  The test holds every result to
 *  SS_VMATH_MAX_ULP = 1 ulp.
 *
 * MEASURED SPEED (ns per element of ss_vsincos, 1024 arguments in L1 in a loop, no FMA, -O2; a
 *  2-vCPU Xeon of the Sapphire Rapids kind, shared; medians of 9 (clang: 7) runs, each the best
 *  of 15 rounds interleaved with the previous version; ss_vsin + ss_vcos of the same x cost the
 *  same; within the medium range the range of x does not matter):
 *                 gcc 12.2                         clang 14
 *                 |x| <= pi  |x| <= 100  before     |x| <= pi  |x| <= 100  before
 *    SS_VW 2      3.42       3.40        5.89       3.43       3.42        5.75
 *    SS_VW 4      1.74       1.74        3.01       1.68       1.69        2.79
 *    SS_VW 8      1.12       1.13        2.14       1.16       1.19        1.95
 *  The two-part reduction of the note under 2. measured 3.24 / 1.63 / 1.10 (gcc); fdlibm's
 *  compensated cos in 3. 3.60 / 1.81 / 1.20.  Calls with a lane beyond 2^10 pay for both paths:
 *  |x| <= 2000 or 1e5, gcc: 9.6-11.2 / 5.3 / 3.8 ns at SS_VW 2 / 4 / 8 (before: 5.9 / 3.0 / 2.2).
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
#if defined(__SSE2__) && (SS_VW == 2 || (SS_VW == 4 && defined(__AVX__)) || \
                          (SS_VW == 8 && defined(__AVX512F__)))
#include <immintrin.h>
#define SS_VM_X86_TEST_ 1 /* the range test as one movemask or mask compare */
#endif

#define SS_VMATH_MEDIUM_MAX 1024.0  /* 2^10: beyond it the accurate path (out of line) */
#define SS_VMATH_FAST_MAX 1048576.0 /* 2^20: beyond it (and for inf, NaN) libm is called */
#define SS_VMATH_MAX_ULP 1.0        /* error bound the accuracy test enforces (measured 0.894) */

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

/* Nonzero if any lane of the mask is set, without a loop over the lanes (through memory):
 * clang's __builtin_reduce_or becomes a movemask / mask test; else an OR of halves. */
#if defined(__has_builtin)
#if __has_builtin(__builtin_reduce_or)
#define SS_VM_REDUCE_OR_ 1
#endif
#endif
#if !defined(SS_VM_REDUCE_OR_) && SS_VW > 2
typedef int64_t ss_vm_v2_ __attribute__((vector_size(16)));
#endif
SS_VM_INLINE int ss_vm_any_(ss_vi m) {
#if defined(SS_VM_REDUCE_OR_)
  return __builtin_reduce_or(m) != 0;
#elif SS_VW == 2
  return (m[0] | m[1]) != 0;
#else
  union {
    ss_vi v;
    ss_vm_v2_ q[SS_VW / 2];
  } u;
  ss_vm_v2_ q;
  u.v = m;
#if SS_VW == 4
  q = u.q[0] | u.q[1];
#else
  q = (u.q[0] | u.q[1]) | (u.q[2] | u.q[3]);
#endif
  return (q[0] | q[1]) != 0;
#endif
}

/* Nonzero if a lane has !(|x| <= bound): beyond it, infinite or NaN. */
SS_VM_INLINE int ss_vm_outside_(ss_vd x, double bound) {
  ss_vd ax = (ss_vd)((ss_vi)x & ss_vset1i(INT64_MAX));
#if defined(SS_VM_X86_TEST_) && SS_VW == 8
  return _mm512_cmp_pd_mask((__m512d)ax, _mm512_set1_pd(bound), _CMP_NLE_UQ) != 0;
#elif defined(SS_VM_X86_TEST_) && SS_VW == 4
  return _mm256_movemask_pd(_mm256_cmp_pd((__m256d)ax, _mm256_set1_pd(bound), _CMP_NLE_UQ)) != 0;
#elif defined(SS_VM_X86_TEST_)
  return _mm_movemask_pd(_mm_cmpnle_pd((__m128d)ax, _mm_set1_pd(bound))) != 0;
#else
  return ss_vm_any_(~(ss_vi)(ax <= ss_vset1(bound)));
#endif
}

/* The medium path for all lanes: *s = sin(x), *c = cos(x) for |x| <= SS_VMATH_MEDIUM_MAX (the
 * reduction holds to |x| < 2047); the lanes beyond get some finite or NaN value. */
SS_VM_INLINE void ss_vm_sincos_medium_(ss_vd x, ss_vd *s, ss_vd *c) {
  const ss_vd toint = ss_vset1(0x1.8p52); /* 1.5 * 2^52 */
  const ss_vd S1 = ss_vset1(-0x1.5555555555549p-3), S2 = ss_vset1(0x1.111111110f8a6p-7),
              S3 = ss_vset1(-0x1.a01a019c161d5p-13), S4 = ss_vset1(0x1.71de357b1fe7dp-19),
              S5 = ss_vset1(-0x1.ae5e68a2b9cebp-26), S6 = ss_vset1(0x1.5d93a5acfd57cp-33);
  const ss_vd C1 = ss_vset1(0x1.555555555554cp-5), C2 = ss_vset1(-0x1.6c16c16c15177p-10),
              C3 = ss_vset1(0x1.a01a019cb1590p-16), C4 = ss_vset1(-0x1.27e4f809c52adp-22),
              C5 = ss_vset1(0x1.1ee9ebdb4b1c4p-29), C6 = ss_vset1(-0x1.8fae9be8838d4p-37);
  ss_vi ti, odd, b1, m;
  ss_vd t, k, b, d2, s1, e1, d3, z, z2, v, fs, pc, sk, ck;

  /* 1. k = round(x * 2/pi); k mod 4 is in the low bits of t. */
  t = SS_VM_FMA(x, ss_vset1(0x1.45f306dc9c883p-1), toint);
  k = t - toint;

  /* 2. r = x - k pi/2 = s1 + e1 - d3: b and d2 exact, s1 + e1 = b - d2 exactly (Fast2Sum),
   *    d3 = k P3 rounded. */
  b = x - k * ss_vset1(0x1.921fb54442c00p+0);
  d2 = k * ss_vset1(0x1.18469898cc400p-44);
  s1 = b - d2;
  e1 = (b - s1) - d2;
  d3 = k * ss_vset1(0x1.1701b839a2520p-88);

  /* 3. Kernels: the polynomial terms at s1, the leading terms r = s1 + (e1 - d3) and
   *    r^2 = b^2 - 2 b d2 (- 2 b d3 + d^2, negligible) from the exact parts. */
  z = s1 * s1;
  z2 = z * z;
  v = z * s1;
  fs = SS_VM_FMA(z, SS_VM_FMA(z, S3, S2) + z2 * SS_VM_FMA(z2, S6, SS_VM_FMA(z, S5, S4)), S1);
  pc = SS_VM_FMA(z, C2, C1) + z2 * SS_VM_FMA(z2, SS_VM_FMA(z, C6, C5), SS_VM_FMA(z, C4, C3));
  sk = s1 - ((d3 - e1) - v * fs);
  ck = ss_vset1(0.75) + ((ss_vset1(0.25) - ss_vset1(0.5) * (b * b)) + SS_VM_FMA(z2, pc, b * d2));

  /* 4. Quadrant: bit 0 of k swaps sin and cos, bit 1 negates both, bit 0 the cos again. */
  ti = (ss_vi)t;
  odd = -(ti & ss_vset1i(1));
  b1 = (ti << 62) & ss_vset1i(INT64_MIN);
  m = (((ss_vi)sk ^ (ss_vi)ck) & odd) ^ b1;
  *s = (ss_vd)((ss_vi)sk ^ m);
  *c = (ss_vd)(((ss_vi)ck ^ m) ^ (ti << 63));
}

/* The accurate path for all lanes: *s = sin(x), *c = cos(x) for |x| <= SS_VMATH_FAST_MAX; the
 * lanes beyond get some finite or NaN value.  Returns the mask of those lanes. */
SS_VM_INLINE ss_vi ss_vm_sincos_accurate_(ss_vd x, ss_vd *s, ss_vd *c) {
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

/* The calls with a lane beyond SS_VMATH_MEDIUM_MAX, out of line so that the vector code stays
 * small: v[0] = x; v[1] = sin x and v[2] = cos x from the medium path, replaced in the lanes
 * beyond it by the accurate path's values and beyond SS_VMATH_FAST_MAX (and for inf, NaN) by
 * libm's; want: 1 sin, 2 cos, 3 both (the libm calls skipped). */
static __attribute__((noinline, cold, unused)) void ss_vm_beyond_medium_(ss_vd *v, int want) {
  ss_vd x = v[0], sa, ca;
  ss_vi far = ~(ss_vi)((ss_vd)((ss_vi)x & ss_vset1i(INT64_MAX)) <= ss_vset1(SS_VMATH_MEDIUM_MAX));
  ss_vi slow = ss_vm_sincos_accurate_(x, &sa, &ca);
  int i;
  v[1] = (ss_vd)(((ss_vi)sa & far) | ((ss_vi)v[1] & ~far));
  v[2] = (ss_vd)(((ss_vi)ca & far) | ((ss_vi)v[2] & ~far));
  if (ss_vm_any_(slow))
    for (i = 0; i < SS_VW; ++i)
      if (slow[i]) {
        if (want & 1) v[1][i] = sin(x[i]);
        if (want & 2) v[2][i] = cos(x[i]);
      }
}

/* The medium path, and the one branch (predicted not taken) to the rest.  The locals go through
 * memory only inside the branch. */
SS_VM_INLINE void ss_vm_sincos_(ss_vd x, ss_vd *s, ss_vd *c, int want) {
  ss_vd sv, cv;
  ss_vm_sincos_medium_(x, &sv, &cv);
  if (__builtin_expect(ss_vm_outside_(x, SS_VMATH_MEDIUM_MAX), 0)) {
    ss_vd v[3];
    v[0] = x;
    v[1] = sv;
    v[2] = cv;
    ss_vm_beyond_medium_(v, want);
    sv = v[1];
    cv = v[2];
  }
  *s = sv;
  *c = cv;
}

SS_VM_INLINE void ss_vsincos(ss_vd x, ss_vd *s, ss_vd *c) { ss_vm_sincos_(x, s, c, 3); }

SS_VM_INLINE ss_vd ss_vsin(ss_vd x) {
  ss_vd sv, cv;
  ss_vm_sincos_(x, &sv, &cv, 1);
  return sv;
}

SS_VM_INLINE ss_vd ss_vcos(ss_vd x) {
  ss_vd sv, cv;
  ss_vm_sincos_(x, &sv, &cv, 2);
  return cv;
}

#endif /* SS_VMATH_H */
