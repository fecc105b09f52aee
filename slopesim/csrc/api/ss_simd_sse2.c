/* ss_simd_sse2.c -- the SIMD batch kernels for SSE2, 2 samples per vector (every x86-64). */
#include "ss_core.h"

#if SS_HAVE_SIMD
#define SS_VW 2
#define SS_VBATCH_NAME slopesim__vbatch_sse2
#include "ss_simd.h"
#else
typedef int ss_simd_sse2_unused; /* ISO C: a translation unit is not empty */
#endif
