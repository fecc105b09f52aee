/* ss_simd_avx512.c -- the SIMD batch kernels for AVX-512F, 8 samples per vector.
 * Compiled for those instructions whatever the build flags; slopesim_api.c calls them
 * only on a CPU that has them.  No fused multiply-add, here or in the kernels: every
 * instruction set computes the same operations, so the batch results are bitwise the
 * same on every x86-64 CPU. */
#include "ss_core.h"

#if SS_HAVE_SIMD
#include <immintrin.h>
#if defined(__clang__)
#pragma clang attribute push(__attribute__((target("avx512f"))), apply_to = function)
#else
#pragma GCC target("avx512f")
#endif
#define SS_VW 8
#define SS_VBATCH_NAME slopesim__vbatch_avx512
#include "ss_simd.h"
#if defined(__clang__)
#pragma clang attribute pop
#endif
#else
typedef int ss_simd_avx512_unused; /* ISO C: a translation unit is not empty */
#endif
