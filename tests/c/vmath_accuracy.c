/* vmath_accuracy.c -- accuracy of ss_vsin / ss_vcos / ss_vsincos (slopesim/csrc/api/ss_vmath.h).
 *
 * One lane width per binary, chosen at compile time (CC = gcc or clang; from the repository root):
 *   CF="-std=c99 -O2 -Wall -Wextra -Wpedantic -Wmissing-prototypes -Wredundant-decls -Wshadow
 *       -Wstrict-prototypes -Werror -ffp-contract=off -Islopesim/csrc/api"
 *   $CC $CF -DSS_VW=2              tests/c/vmath_accuracy.c -lm -o vmath_w2 && ./vmath_w2
 *   $CC $CF -DSS_VW=4 -mavx2 -mfma tests/c/vmath_accuracy.c -lm -o vmath_w4 && ./vmath_w4
 *   $CC $CF -DSS_VW=8 -mavx512f    tests/c/vmath_accuracy.c -lm -o vmath_w8 && ./vmath_w8
 *   ./vmath_wN [n]    n arguments per random range (default 10000000: 10-15 s per run)
 * SS_VFMA is mapped to _mm_/_mm256_/_mm512_fmadd_pd when the flags give FMA (AVX-512F has it);
 * -DSS_TEST_NO_FMA leaves it undefined, testing the header's plain a * b + c (the library's).
 *
 * Reference: sinl / cosl (x86-64 long double, 64-bit mantissa, accurate to ~2^-63 relative, also
 * at the hardest reductions): the error |y - f(x)| / ulp(f(x)) is that against the exact value
 * (<= 0.5 means correctly rounded; "CR" counts y == (double)sinl(x)).  Also reported: the ulp
 * distance from glibc's sin / cos.  Per range and function: max and mean |error| (ulp), the
 * argument of the max, the share correctly rounded, the max distance from glibc; and apart, the
 * results near a zero of sin or cos (|f(x)| < 1e-9, x within 1e-9 of a multiple of pi/2, where
 * a reduction not accurate to far below 2^-53 absolute shows): how many, their max error in ulp
 * and absolute (as a power of 2).
 *
 * Ranges (seeded splitmix64, the same stream on every platform): uniform |x| <= pi/4, 2 pi, 100,
 * SS_VMATH_MEDIUM_MAX, SS_VMATH_FAST_MAX; log-uniform 2^-40 <= |x| <= 2^20; near multiples of
 * pi/2 (the double nearest k pi/2 moved by -64..64 ulp, for random k <= 651 = the medium path,
 * and k <= 667544); k pi/2 + r for |r| log-uniform in 2^-40 .. 2^-6 (k <= 651 and <= 667544:
 * results from 1e-12 to 1e-2); mixed lanes (each lane at random |x| <= 100, 2^10 <= |x| < 2^20
 * or 2^20 <= |x| < 2^1024, so vectors mix the medium, the accurate and the libm path).  Then
 * special values, each in every lane position next to ordinary lanes: +-0, denormals, tiny,
 * +-inf, NaNs, DBL_MAX, the boundaries of the medium and the fast range and their neighbours,
 * multiples k pi/2 (k up to 667544, and 1e5 pi/2) and +-1..3 ulp around them, odd multiples of
 * pi/4 (quadrant edges), and the doubles closest to a multiple of pi/2 in every binade below
 * 2^20 (a scan of every k).
 *
 * Fails (exit 1) if: a result within the fast range (also near a zero) is more than
 * SS_VMATH_MAX_ULP from sinl/cosl; a lane beyond the fast range (or not finite) differs from
 * libm sin/cos (NaN where libm gives NaN, otherwise the same bits); sin(+-0) is not +-0, or
 * sin(x) != x, cos(x) != 1 for |x| < 2^-27; ss_vsin / ss_vcos differ from ss_vsincos; a special
 * lane changes its neighbours' results.
 */
#define _GNU_SOURCE /* sincosl */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#if defined(SS_VW) && !defined(SS_TEST_NO_FMA)
#if SS_VW == 8 && defined(__AVX512F__)
#include <immintrin.h>
#define SS_VFMA(a, b, c) _mm512_fmadd_pd((a), (b), (c))
#elif SS_VW == 4 && defined(__FMA__)
#include <immintrin.h>
#define SS_VFMA(a, b, c) _mm256_fmadd_pd((a), (b), (c))
#elif SS_VW == 2 && defined(__FMA__)
#include <immintrin.h>
#define SS_VFMA(a, b, c) _mm_fmadd_pd((a), (b), (c))
#endif
#endif
#include "ss_vmath.h"

#ifdef SS_VFMA
#define FMA_NAME "fma"
#else
#define FMA_NAME "nofma"
#endif

#define PIO2L 1.570796326794896619231321691639751442L
#define KMAX 667544 /* largest k with k pi/2 <= 2^20 */
#define KMED 651    /* largest k with k pi/2 <= 2^10 = SS_VMATH_MEDIUM_MAX */
#define BLOCK 4096  /* arguments per batch (a multiple of every SS_VW) */
#define NEAR_ZERO 1e-9 /* results below it are also reported apart */

static int failures;

static uint64_t splitmix64(uint64_t *s) {
  uint64_t z = (*s += 0x9e3779b97f4a7c15u);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
  return z ^ (z >> 31);
}

static double unif(uint64_t *s) { return (double)(splitmix64(s) >> 11) * 0x1p-53; } /* [0, 1) */

static uint64_t bits_of(double d) {
  uint64_t u;
  memcpy(&u, &d, sizeof u);
  return u;
}

static double from_bits(uint64_t u) {
  double d;
  memcpy(&d, &u, sizeof d);
  return d;
}

/* |y - ref| in units of the last place of ref in ref's binade (2^-1074 below 2^-1022). */
static double ulp_err(double y, long double ref) {
  double r = (double)ref;
  uint64_t ex = (bits_of(r) >> 52) & 0x7ff;
  long double ulp = ex > 52 ? (long double)from_bits((ex - 52) << 52) /* 2^(ex - 1075) */
                   : ldexpl(1.0L, ex ? (int)ex - 1075 : -1074);
  if (ref == 0) return y == 0 ? 0.0 : HUGE_VAL;
  if (ex > 1 && (bits_of(r) & 0xfffffffffffffu) == 0 && fabsl(ref) < fabs(r))
    ulp *= 0.5L; /* ref rounded up to a power of 2: its own binade has half the ulp */
  return (double)(fabsl((long double)y - ref) / ulp);
}

/* Distance in representable doubles (+0 and -0 coincide); the values compared are in [-1, 1]. */
static int64_t ulp_dist(double a, double b) {
  int64_t ia = (int64_t)bits_of(a), ib = (int64_t)bits_of(b);
  ia = ia < 0 ? INT64_MIN - ia : ia;
  ib = ib < 0 ? INT64_MIN - ib : ib;
  return ia > ib ? ia - ib : ib - ia;
}

static int same(double a, double b) { return (isnan(a) && isnan(b)) || bits_of(a) == bits_of(b); }

struct stats {
  long n, not_cr, glibc_differ, n_zero;
  double max_err, max_x, sum_err;
  int64_t max_glibc;
  double glibc_x;
  double zero_ulp, zero_x, zero_abs; /* the results below NEAR_ZERO */
};

static void record(struct stats *st, double x, double y, long double ref, double libm) {
  double e = ulp_err(y, ref);
  int64_t g = ulp_dist(y, libm);
  st->n++;
  st->sum_err += e;
  if (e > st->max_err || st->n == 1) st->max_err = e, st->max_x = x;
  if (y != (double)ref) st->not_cr++;
  if (g) st->glibc_differ++;
  if (g > st->max_glibc) st->max_glibc = g, st->glibc_x = x;
  if (fabsl(ref) < NEAR_ZERO) {
    double a = (double)fabsl((long double)y - ref);
    if (e > st->zero_ulp || st->n_zero == 0) st->zero_ulp = e, st->zero_x = x;
    if (a > st->zero_abs) st->zero_abs = a;
    st->n_zero++;
  }
  if (!(e <= SS_VMATH_MAX_ULP)) {
    if (failures++ < 20)
      printf("FAIL x=%a: %a is %.3f ulp from %.21Lg (bound %.2f)\n", x, y, e, ref, SS_VMATH_MAX_ULP);
  }
}

static void report(const char *fn, const char *range, const struct stats *st) {
  if (!st->n) return;
  printf("W=%d %-5s %s  %-26s n=%-9ld max %.3f ulp (x=%-24a) mean %.4f  CR %6.2f%%  "
         "glibc: max %lld ulp, %.3f%% differ\n",
         SS_VW, FMA_NAME, fn, range, st->n, st->max_err, st->max_x, st->sum_err / (double)st->n,
         100.0 * (double)(st->n - st->not_cr) / (double)st->n, (long long)st->max_glibc,
         100.0 * (double)st->glibc_differ / (double)st->n);
  if (st->n_zero)
    printf("W=%d %-5s %s  %-26s near zeros (|f| < %g): n=%ld, max %.3f ulp (x=%a), "
           "max |error| 2^%.1f\n",
           SS_VW, FMA_NAME, fn, range, NEAR_ZERO, st->n_zero, st->zero_ulp, st->zero_x,
           st->zero_abs > 0 ? log2(st->zero_abs) : -INFINITY);
}

/* Runs the three entry points on x[0..n), n a multiple of SS_VW; checks they agree. */
static void run_vec(const double *x, double *s, double *c, int n) {
  int i, j;
  for (i = 0; i < n; i += SS_VW) {
    ss_vd xv, sv, cv, s1, c1;
    memcpy(&xv, x + i, sizeof xv);
    ss_vsincos(xv, &sv, &cv);
    s1 = ss_vsin(xv);
    c1 = ss_vcos(xv);
    for (j = 0; j < SS_VW; ++j)
      if (!same(sv[j], s1[j]) || !same(cv[j], c1[j])) {
        if (failures++ < 20)
          printf("FAIL x=%a: ss_vsin/ss_vcos %a %a differ from ss_vsincos %a %a\n", x[i + j], s1[j],
                 c1[j], sv[j], cv[j]);
      }
    memcpy(s + i, &sv, sizeof sv);
    memcpy(c + i, &cv, sizeof cv);
  }
}

/* Checks a lane: against sinl/cosl in the fast range, bitwise against libm beyond it. */
static void check_lane(double x, double s, double c, struct stats *ss, struct stats *cs,
                       long *n_libm) {
  double ls = sin(x), lc = cos(x);
  long double rs, rc;
  if (!(fabs(x) <= SS_VMATH_FAST_MAX)) {
    ++*n_libm;
    if (!same(s, ls) || !same(c, lc)) {
      if (failures++ < 20)
        printf("FAIL x=%a beyond the fast range: %a %a, libm %a %a\n", x, s, c, ls, lc);
    }
    return;
  }
  sincosl(x, &rs, &rc); /* GNU: one reduction for both, sinl + cosl would take 1.5x as long */
  record(ss, x, s, rs, ls);
  record(cs, x, c, rc, lc);
  if (fabs(x) < 0x1p-27 && (bits_of(s) != bits_of(x) || c != 1.0)) {
    if (failures++ < 20) printf("FAIL tiny x=%a: sin %a (want x), cos %a (want 1)\n", x, s, c);
  }
}

typedef double (*gen_fn)(uint64_t *s, double r);

static double gen_unif(uint64_t *s, double r) { return (2.0 * unif(s) - 1.0) * r; }

static double gen_log(uint64_t *s, double r) { /* |x| = 2^u, u in [-40, 20] */
  double x = exp2(-40.0 + 60.0 * unif(s));
  (void)r;
  return splitmix64(s) & 1 ? -x : x;
}

/* The double nearest k pi/2 for a random 1 <= k <= r, moved by -64..64 ulp. */
static double gen_nearpio2(uint64_t *s, double r) {
  long k = 1 + (long)(splitmix64(s) % (uint64_t)r);
  double x = (double)((long double)k * PIO2L);
  int j = (int)(splitmix64(s) % 129) - 64;
  x = from_bits(bits_of(x) + (uint64_t)(int64_t)j);
  return splitmix64(s) & 1 ? -x : x;
}

/* k pi/2 + d for a random 1 <= k <= r, |d| = 2^u, u uniform in [-40, -6]. */
static double gen_offpio2(uint64_t *s, double r) {
  long k = 1 + (long)(splitmix64(s) % (uint64_t)r);
  long double d = (long double)exp2(-40.0 + 34.0 * unif(s));
  double x = (double)((long double)k * PIO2L + (splitmix64(s) & 1 ? -d : d));
  return splitmix64(s) & 1 ? -x : x;
}

/* Each lane at random in one of the three paths. */
static double gen_beyond(uint64_t *s, double r) {
  double x;
  (void)r;
  switch (splitmix64(s) % 3) {
  case 0:
    x = gen_unif(s, 100.0);
    break;
  case 1:
    x = ldexp(1.0 + unif(s), 10 + (int)(splitmix64(s) % 10)) * (splitmix64(s) & 1 ? -1 : 1);
    break;
  default:
    x = ldexp(1.0 + unif(s), 20 + (int)(splitmix64(s) % 1004)) * (splitmix64(s) & 1 ? -1 : 1);
  }
  return x;
}

static void run_range(const char *name, gen_fn gen, double r, long n, uint64_t seed) {
  static double x[BLOCK], s[BLOCK], c[BLOCK];
  struct stats ss, cs;
  uint64_t st = seed;
  long done, n_libm = 0;
  int i;
  memset(&ss, 0, sizeof ss);
  memset(&cs, 0, sizeof cs);
  for (done = 0; done < n; done += BLOCK) {
    for (i = 0; i < BLOCK; ++i) x[i] = gen(&st, r);
    run_vec(x, s, c, BLOCK);
    for (i = 0; i < BLOCK; ++i) check_lane(x[i], s[i], c[i], &ss, &cs, &n_libm);
  }
  report("sin", name, &ss);
  report("cos", name, &cs);
  if (n_libm) printf("W=%d %-5s     %-24s %ld lanes beyond the fast range: libm's bits checked\n",
                     SS_VW, FMA_NAME, name, n_libm);
}

/* The double nearest a multiple of pi/2, per binade below 2^20 and overall (worst |x - k pi/2|;
 * from an exact scan of every k <= 667544 in Python, mpmath at 500 bits). */
static const double hard[] = {
    0x1.921fb54442d18p+0,  /* k = 1, |r| = 2^-53.9 */
    0x1.921fb54442d18p+1,  /* k = 2, |r| = 2^-52.9 */
    0x1.2d97c7f3321d2p+2,  /* k = 3, |r| = 2^-52.3 */
    0x1.2d97c7f3321d2p+3,  /* k = 6, |r| = 2^-51.3 */
    0x1.dd85a7410f58dp+4,  /* k = 19, |r| = 2^-50.5 */
    0x1.6c6cbc45dc8dep+5,  /* k = 29, |r| = 2^-60.5: the closest of all */
    0x1.6c6cbc45dc8dep+6,  /* k = 58, |r| = 2^-59.5 */
    0x1.6c6cbc45dc8dep+7,  /* k = 116, |r| = 2^-58.5 */
    0x1.6c6cbc45dc8dep+8,  /* k = 232, |r| = 2^-57.5 */
    0x1.6c6cbc45dc8dep+9,  /* k = 464, |r| = 2^-56.5 */
    0x1.6c6cbc45dc8dep+10, /* k = 928, |r| = 2^-55.5 */
    0x1.6c6cbc45dc8dep+11, /* k = 1856, |r| = 2^-54.5 */
    0x1.6c6cbc45dc8dep+12, /* k = 3712, |r| = 2^-53.5 */
    0x1.6c6cbc45dc8dep+13, /* k = 7424, |r| = 2^-52.5 */
    0x1.635e3d74befcap+14, /* k = 14479, |r| = 2^-52.3 */
    0x1.67e57cdd4dc54p+15, /* k = 29327, |r| = 2^-52.7 */
    0x1.65a1dd290660fp+16, /* k = 58285, |r| = 2^-52.0 */
    0x1.bf9b3c6059d24p+17, /* k = 145897, |r| = 2^-51.5 */
    0x1.39c6fd67805a7p+18, /* k = 204551, |r| = 2^-54.3: the worst |r| / k */
    0x1.93c05c9ed3cbcp+18, /* k = 263205, |r| = 2^-52.0 */
    0x1.edb9bbd6273d1p+18, /* k = 321859, |r| = 2^-50.8 */
    0x1.23d98d86bd573p+19, /* k = 380513, |r| = 2^-50.2 */
    0x1.39c6fd67805a7p+19, /* k = 409102, |r| = 2^-53.3 */
    0x1.93c05c9ed3cbcp+19, /* k = 526410, |r| = 2^-51.0 */
    0x1.a9adcc7f96cf0p+19, /* k = 554999, |r| = 2^-51.1 */
    0x1.edb9bbd6273d1p+19, /* k = 643718, |r| = 2^-49.8 */
};

/* x in lane `lane`, ordinary values elsewhere: checks x's lane and that the others keep the
 * results they have without x (a libm lane must not disturb the vector ones). */
static void check_special(double xv, struct stats *ss, struct stats *cs, long *n_libm) {
  int lane, j;
  for (lane = 0; lane < SS_VW; ++lane) {
    double x[SS_VW], s[SS_VW], c[SS_VW], s0[SS_VW], c0[SS_VW];
    for (j = 0; j < SS_VW; ++j) x[j] = 0.3 + 0.7 * j;
    run_vec(x, s0, c0, SS_VW);
    x[lane] = xv;
    run_vec(x, s, c, SS_VW);
    for (j = 0; j < SS_VW; ++j)
      if (j != lane && (!same(s[j], s0[j]) || !same(c[j], c0[j]))) {
        if (failures++ < 20) printf("FAIL x=%a in lane %d changed lane %d\n", xv, lane, j);
      }
    check_lane(xv, s[lane], c[lane], ss, cs, n_libm);
    if (xv == 0 && bits_of(s[lane]) != bits_of(xv)) {
      if (failures++ < 20) printf("FAIL sin(%a) = %a: sign of zero lost\n", xv, s[lane]);
    }
    if (isnan(sin(xv)) != isnan(s[lane]) || isnan(cos(xv)) != isnan(c[lane])) {
      if (failures++ < 20) printf("FAIL x=%a: NaN mismatch with libm\n", xv);
    }
  }
}

static void run_special(void) {
  static const double fixed[] = {
      0.0, 0x1p-1074, 0x1p-1060, 0x1.fffffffffffffp-1023, DBL_MIN, 0x1p-1000, 1e-300, 1e-100,
      1e-20, 1e-10, 0x1p-27, 0x1.fffffffffffffp-28, 0x1.0000000000001p-27, 0x1p-26, 1e-8, 1e-5,
      0.1, 0.5, 0.7853981633974483, 0.7853981633974484, 0.7853981633974482, 1.0, 2.0, 3.0,
      3.141592653589793, 4.0, 6.283185307179586, 10.0, 22.0, 355.0, 100.0, 1e3, 1e4, 1e5, 1e6,
      SS_VMATH_MEDIUM_MAX, 0x1.0000000000001p10, 0x1.fffffffffffffp9, 1100.0, 2047.0, 2048.0,
      SS_VMATH_FAST_MAX, 0x1.0000000000001p20, 0x1.fffffffffffffp19, 0x1p21, 3e6, 1e7, 1e15,
      1e22, 0x1p52, 0x1p53, 0x1p63, 0x1p64, 1e300, DBL_MAX,
  };
  static const long ks[] = {100,   128,   512,    KMED - 1, KMED,   KMED + 1, KMED + 2, 1000,
                            1024,  4096,  10000,  65536,    99999,  100000,   100001,   131072,
                            262144, 524288, 600000, KMAX - 1, KMAX};
  struct stats ss, cs;
  long n_libm = 0, k;
  size_t i;
  int j, sgn;
  memset(&ss, 0, sizeof ss);
  memset(&cs, 0, sizeof cs);
  for (sgn = 1; sgn >= -1; sgn -= 2) {
    for (i = 0; i < sizeof fixed / sizeof fixed[0]; ++i) check_special(sgn * fixed[i], &ss, &cs, &n_libm);
    for (i = 0; i < sizeof hard / sizeof hard[0]; ++i)
      for (j = -2; j <= 2; ++j) check_special(sgn * from_bits(bits_of(hard[i]) + (uint64_t)(int64_t)j), &ss, &cs, &n_libm);
    check_special(sgn * INFINITY, &ss, &cs, &n_libm);
    /* k pi/2 and (2k - 1) pi/4 (the quadrant edges), each +-3 ulp */
    for (i = 0; i < sizeof ks / sizeof ks[0] + 64; ++i) {
      k = i < 64 ? (long)i + 1 : ks[i - 64];
      {
        double m = (double)((long double)k * PIO2L), h = (double)((long double)(2 * k - 1) * PIO2L / 2);
        for (j = -3; j <= 3; ++j) {
          check_special(sgn * from_bits(bits_of(m) + (uint64_t)(int64_t)j), &ss, &cs, &n_libm);
          check_special(sgn * from_bits(bits_of(h) + (uint64_t)(int64_t)j), &ss, &cs, &n_libm);
        }
      }
    }
  }
  /* NaNs: quiet, negative, with a payload, signalling */
  check_special(NAN, &ss, &cs, &n_libm);
  check_special(-NAN, &ss, &cs, &n_libm);
  check_special(from_bits(0x7ff8000000012345u), &ss, &cs, &n_libm);
  check_special(from_bits(0xfff0000000000001u), &ss, &cs, &n_libm);
  check_special(from_bits(0x7fffffffffffffffu), &ss, &cs, &n_libm);
  report("sin", "special values", &ss);
  report("cos", "special values", &cs);
  printf("W=%d %-5s     %-24s %ld lanes beyond the fast range or not finite: libm's bits checked\n",
         SS_VW, FMA_NAME, "special values", n_libm);
}

int main(int argc, char **argv) {
  long n = argc > 1 ? atol(argv[1]) : 10000000L;
  clock_t t0 = clock();
  if (n < BLOCK) n = BLOCK;
  printf("ss_vmath accuracy: SS_VW=%d, SS_VFMA %s, bound %.2f ulp vs sinl/cosl, %ld per range\n",
         SS_VW, FMA_NAME, SS_VMATH_MAX_ULP, n);
  run_range("|x| <= pi/4", gen_unif, 0.78539816339744830962, n, 1);
  run_range("|x| <= 2 pi", gen_unif, 6.283185307179586, n, 2);
  run_range("|x| <= 100", gen_unif, 100.0, n, 3);
  run_range("|x| <= 2^10 (medium max)", gen_unif, SS_VMATH_MEDIUM_MAX, n, 8);
  run_range("|x| <= 2^20 (fast max)", gen_unif, SS_VMATH_FAST_MAX, n, 4);
  run_range("2^-40 <= |x| <= 2^20 log", gen_log, 0.0, n, 5);
  run_range("near k pi/2, k <= 651", gen_nearpio2, KMED, n / 10, 9);
  run_range("near k pi/2, k <= 667544", gen_nearpio2, KMAX, n / 10, 6);
  run_range("k pi/2 + 2^-40..-6, k<=651", gen_offpio2, KMED, n / 10, 10);
  run_range("k pi/2 + 2^-40..-6, all k", gen_offpio2, KMAX, n / 10, 11);
  run_range("mixed lanes, 3 paths", gen_beyond, 0.0, n / 10, 7);
  run_special();
  printf("W=%d %s: %s (%d failures), %.1f s\n", SS_VW, FMA_NAME, failures ? "FAIL" : "OK", failures,
         (double)(clock() - t0) / CLOCKS_PER_SEC);
  return failures ? 1 : 0;
}
