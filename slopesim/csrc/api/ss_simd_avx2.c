/* ss_simd_avx2.c -- the SIMD batch kernels for AVX2, 4 samples per vector.
 * Compiled for those instructions whatever the build flags; slopesim_api.c calls them
 * only on a CPU that has them.  No fused multiply-add, here or in the kernels: every
 * instruction set computes the same operations, so the batch results are bitwise the
 * same on every x86-64 CPU. */
#include "ss_core.h"

#if SS_HAVE_SIMD
#include <immintrin.h>
#if defined(__clang__)
#pragma clang attribute push(__attribute__((target("avx2"))), apply_to = function)
#else
#pragma GCC target("avx2")
#endif
#define SS_VW 4
#define SS_VBATCH_NAME slopesim__vbatch_avx2
#include "ss_simd.h"
#if defined(__clang__)
#pragma clang attribute pop
#endif
#else
typedef int ss_simd_avx2_unused; /* ISO C: a translation unit is not empty */
#endif
