/* slopesim.h -- public C API of the slopesim arm model.  Reference: docs/EMBEDDING.md.
 *
 * Conventions: SI units, angles in radians, matrices column-major (D is
 * symmetric, so its order does not matter).  q = (boom, stick, tool) relative
 * joint angles; each turns +x toward +z about the swing-frame y axis.  g_s is
 * gravity expressed in the swing frame (x forward, y left, z up); on level
 * ground g_s = (0, 0, -g).  The parameter vector p[SLOPESIM_NP] is laid out
 * as enum slopesim_param_index (slopesim_layout.h).
 *
 * Every function:
 *   - returns a status (enum slopesim_status); on any error every output is
 *     set to NaN, so an unchecked status cannot pass a wrong number on;
 *   - checks its inputs: non-finite values -> SLOPESIM_E_NONFINITE, masses or
 *     lengths <= 0 or inertias < 0 -> SLOPESIM_E_PARAM; and its results:
 *     non-finite -> SLOPESIM_E_RESULT;
 *   - allocates nothing and keeps no state (work arrays are on the stack):
 *     reentrant and thread-safe, no init/checkout/release.
 * *_batch(n, x, x_stride, ..., out...) loops over n samples; input x of
 * sample k is x + k * x_stride (stride 0 broadcasts one value); outputs are
 * contiguous, sample after sample.  Every sample is computed; failing samples
 * get NaN outputs and the first error code is returned.  A batch rejected as
 * a whole returns SLOPESIM_E_ARG (negative stride, or a size or stride whose
 * offsets would overflow a long) or SLOPESIM_E_NULL, with every output NaN;
 * for n < 0 (or n beyond LONG_MAX / width) nothing is written.
 * On x86-64 (gcc/clang, not Windows) the double-precision batches run SIMD
 * kernels, 2, 4 or 8 samples at a time, chosen at run time from the CPU
 * (SSE2, AVX2, AVX-512F; slopesim_simd_path() names it), with the same
 * statuses.  Their values differ from the one-state functions' in the last
 * bits: the same arithmetic, but a vector sin/cos within 1 ulp of the C
 * library's (docs/EMBEDDING.md: the measured bound).  Blocks with extreme
 * magnitudes or a nearly singular D run the scalar kernels.
 *
 * Precision: slopesim_real is double unless the library and every file
 * including this header are built with -DSLOPESIM_REAL=float
 * -Dcasadi_real=float (`make lib PRECISION=float`); slopesim_real_size()
 * tells which one a library was built with.  Needs IEEE NaN semantics: do
 * not build with -ffast-math or -ffinite-math-only.
 *
 * The per-function prototypes and their documentation are generated from the
 * derivation (slopesim_functions.h, `make derive`); this file is hand-written.
 */
#ifndef SLOPESIM_H
#define SLOPESIM_H

#include "slopesim_layout.h"

#ifdef __cplusplus
extern "C" {
#endif

#ifndef SLOPESIM_REAL
#  ifdef casadi_real
#    define SLOPESIM_REAL casadi_real
#  else
#    define SLOPESIM_REAL double
#  endif
#endif
typedef SLOPESIM_REAL slopesim_real;

/* Return codes of every slopesim_* function. */
enum slopesim_status {
  SLOPESIM_OK = 0,             /* success */
  SLOPESIM_E_NULL = 1,         /* a pointer argument is NULL */
  SLOPESIM_E_NONFINITE = 2,    /* an input is NaN or infinite */
  SLOPESIM_E_PARAM = 3,        /* a parameter is out of range (mass and length must be > 0, inertia >= 0) */
  SLOPESIM_E_RESULT = 4,       /* the result is not finite (overflow, or a singular inertia matrix) */
  SLOPESIM_E_UNREACHABLE = 5,  /* inverse kinematics: the target is out of reach */
  SLOPESIM_E_ARG = 6           /* an invalid argument (IK branch, negative batch size or stride) */
};

/* Branches of the closed-form inverse kinematics. */
enum slopesim_ik_branch {
  SLOPESIM_BRANCH_UP = 0,   /* stick angle q2 <= 0: the working posture */
  SLOPESIM_BRANCH_DOWN = 1  /* q2 >= 0 */
};

/* A static, human-readable description of a status code. */
const char *slopesim_status_string(int status);

/* sizeof(slopesim_real) the library was built with: 8 (double) or 4 (float);
 * 0 if its files were built with different precisions (a broken build).
 * Check it against sizeof(slopesim_real) at start-up. */
int slopesim_real_size(void);

/* The batch kernels this CPU runs: "avx512", "avx2", "sse2" (SIMD, x86-64
 * gcc/clang double builds) or "scalar".  Building the library with
 * -DSLOPESIM_SIMD_MAX=0|1|2 caps the choice at scalar / SSE2 / AVX2. */
const char *slopesim_simd_path(void);

/* SLOPESIM_OK if p is a valid parameter vector, else SLOPESIM_E_NULL,
 * SLOPESIM_E_NONFINITE or SLOPESIM_E_PARAM. */
int slopesim_check_params(const slopesim_real p[SLOPESIM_NP]);

#include "slopesim_functions.h"

/* The gravity-only update (paper, Sec. 3): g_s from the chassis attitude,
 * then G(q; g_s).  Equivalent to slopesim_gravity_swing_from_pitch_roll
 * followed by slopesim_gravity_torque; D and h do not depend on attitude.
 *   in  pitch, roll: chassis attitude, R_B^W = R_y(-pitch) R_x(roll) [rad]
 *   in  swing: swing angle [rad];  g: gravity magnitude [m/s^2]
 *   out G[3]: generalised gravity torque [N m]
 *   out g_s[3]: the swing-frame gravity used (may be NULL) */
int slopesim_gravity_update(const slopesim_real q[SLOPESIM_NQ], const slopesim_real p[SLOPESIM_NP],
                            slopesim_real pitch, slopesim_real roll, slopesim_real swing,
                            slopesim_real g, slopesim_real G[SLOPESIM_NQ], slopesim_real g_s[3]);

/* Closed-form inverse kinematics: joint angles q reaching the tool point
 * x_tool = (x, z) [m] in the swing frame with absolute tool angle
 * phi_tool = q1 + q2 + q3 [rad].  q1 and q3 are wrapped into (-pi, pi].
 * Joint limits are not checked (they are not part of p).
 * Returns SLOPESIM_E_UNREACHABLE if the tool pivot is farther than L1 + L2
 * or nearer than |L1 - L2| from the boom pivot, SLOPESIM_E_ARG for an
 * unknown branch; q is NaN on any error. */
int slopesim_inverse_kinematics(const slopesim_real x_tool[2], slopesim_real phi_tool,
                                const slopesim_real p[SLOPESIM_NP], int branch,
                                slopesim_real q[SLOPESIM_NQ]);

#ifdef __cplusplus
}
#endif
#endif /* SLOPESIM_H */
