/* handwritten_simd.c -- G batched by hand with AVX2 intrinsics and glibc's vector sin/cos
 * (libmvec), as the yardstick of the library's SIMD batch (bench/c_loop.c, path
 * "c_simd_handwritten").  Same interface as slopesim_gravity_torque_batch with q and g_s
 * contiguous (stride 3) and one parameter vector: 4 samples per iteration, gathered with
 * plain loads, the arithmetic of bench/handwritten.c, no checks at all.  libmvec's
 * _ZGVdN4v_sin/_ZGVdN4v_cos are accurate to 4 ulp (glibc manual); x86-64 glibc only.
 * Not part of the library.
 */
#include "handwritten.h"

#if defined(__x86_64__) && defined(__linux__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>

#if defined(__clang__)
#pragma clang attribute push(__attribute__((target("avx2,fma"))), apply_to = function)
#else
#pragma GCC target("avx2,fma")
#endif

__m256d _ZGVdN4v_sin(__m256d x);
__m256d _ZGVdN4v_cos(__m256d x);

enum { M1, M2, M3, C1, C2, C3, L1, L2, L3 };

static __m256d load_col(const double *x, int j) { /* element j of 4 rows of 3 */
  return _mm256_set_pd(x[9 + j], x[6 + j], x[3 + j], x[j]);
}

static void store_col(double *y, int j, __m256d v) {
  double t[4];
  _mm256_storeu_pd(t, v);
  y[j] = t[0];
  y[3 + j] = t[1];
  y[6 + j] = t[2];
  y[9 + j] = t[3];
}

int hw_simd_available(void) { return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"); }

void hw_gravity_torque_batch_avx2(long n, const double *q, const double p[14], const double *g_s, double *G) {
  const __m256d a1 = _mm256_set1_pd(p[M1] * p[C1] + (p[M2] + p[M3]) * p[L1]);
  const __m256d a2 = _mm256_set1_pd(p[M2] * p[C2] + p[M3] * p[L2]);
  const __m256d a3 = _mm256_set1_pd(p[M3] * p[C3]);
  long k;
  for (k = 0; k + 4 <= n; k += 4) {
    const double *qk = q + 3 * k, *gk = g_s + 3 * k;
    const __m256d phi1 = load_col(qk, 0);
    const __m256d phi2 = _mm256_add_pd(phi1, load_col(qk, 1));
    const __m256d phi3 = _mm256_add_pd(phi2, load_col(qk, 2));
    const __m256d gx = load_col(gk, 0), gz = load_col(gk, 2);
    const __m256d t3 = _mm256_mul_pd(a3, _mm256_fmsub_pd(gx, _ZGVdN4v_sin(phi3), _mm256_mul_pd(gz, _ZGVdN4v_cos(phi3))));
    const __m256d t23 = _mm256_fmadd_pd(a2, _mm256_fmsub_pd(gx, _ZGVdN4v_sin(phi2), _mm256_mul_pd(gz, _ZGVdN4v_cos(phi2))), t3);
    const __m256d t1 = _mm256_fmadd_pd(a1, _mm256_fmsub_pd(gx, _ZGVdN4v_sin(phi1), _mm256_mul_pd(gz, _ZGVdN4v_cos(phi1))), t23);
    store_col(G + 3 * k, 0, t1);
    store_col(G + 3 * k, 1, t23);
    store_col(G + 3 * k, 2, t3);
  }
  for (; k < n; ++k) hw_gravity_torque(q + 3 * k, p, g_s + 3 * k, G + 3 * k);
}

#if defined(__clang__)
#pragma clang attribute pop
#endif
#else
int hw_simd_available(void) { return 0; }
void hw_gravity_torque_batch_avx2(long n, const double *q, const double p[14], const double *g_s, double *G) {
  long k;
  for (k = 0; k < n; ++k) hw_gravity_torque(q + 3 * k, p, g_s + 3 * k, G + 3 * k);
}
#endif
