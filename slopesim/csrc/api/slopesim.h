/* slopesim.h -- public C API of the slopesim arm model.  Reference: docs/EMBEDDING.md.
 *
 * Conventions: SI units, angles in radians, matrices column-major (D is
 * symmetric, so its order does not matter).  q = (boom, stick, tool) relative
 * joint angles; each turns +x toward +z about the swing-frame y axis.  g_s is
 * gravity expressed in the swing frame (x forward, y left, z up); on level
 * ground g_s = (0, 0, -g).  The parameter vector p[SLOPESIM_NP] is laid out
 * as enum slopesim_param_index (slopesim_layout.h).  The swing model
 * (slopesim_swing_*: q = (swing, boom, stick, tool), gravity g_b and the
 * chassis motion omega_b, alpha_b, a_b in the chassis frame B) and the planar
 * base-motion terms (slopesim_base_terms) also take ps[SLOPESIM_NPS], laid out
 * as enum slopesim_swing_param_index; its inertias and mass must be >= 0.
 *
 * Every function:
 *   - returns a status (enum slopesim_status); on any error every output is
 *     set to NaN, so an unchecked status cannot pass a wrong number on;
 *   - checks its inputs: non-finite values -> SLOPESIM_E_NONFINITE, masses or
 *     lengths <= 0 or inertias < 0 -> SLOPESIM_E_PARAM; and its results:
 *     non-finite -> SLOPESIM_E_RESULT;
 *   - allocates nothing and keeps no state (work arrays are on the stack):
 *     reentrant and thread-safe, no init/checkout/release.  (The online
 *     gravity identification at the end keeps its estimate in a struct the
 *     caller owns and passes in: no state of the library's own either.)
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
  SLOPESIM_E_RESULT = 4,       /* the result is not finite (overflow, or a singular inertia matrix or RLS covariance) */
  SLOPESIM_E_UNREACHABLE = 5,  /* inverse kinematics: the target is out of reach */
  SLOPESIM_E_ARG = 6           /* an invalid argument (IK branch, negative batch size or stride, RLS setting) */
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

/* ------------------------------------------------ online gravity identification (RLS)
 * Recursive least squares of the six gravity base parameters
 *     beta_G = (MXR1, MZR1, MXR2, MZR2, MXR3, MZR3)   [kg m]
 * (MXR_k = m_k c_k + L_k sum_{i>k} m_i, MZR_k = m_k cn_k: the first moments of each
 * link with the distal masses regrouped; slopesim_gravity_regressor) from static
 * holds: at rest tau = G(q; g_s) = Y_G(q, g_s) beta_G, one 3-row measurement (the
 * three joint torques) per update.  Implementation: slopesim_rls.c; the choice of
 * lambda, excitation and timing: docs/EMBEDDING.md, "Online gravity identification".
 *
 * The state is a caller-owned struct (no globals, no allocation): functions on
 * different states are reentrant and thread-safe; one state must not be updated
 * from two threads at once.  Read its fields freely; write them only through
 * slopesim_gravity_rls_init (trace_max may be changed between updates).
 *
 * Precision: the state and all the arithmetic are slopesim_rls_real, by default
 * slopesim_real: double, or float in a PRECISION=float build, which then does no double
 * operation (an FPU without double, e.g. Cortex-M4F).  -DSLOPESIM_RLS_REAL=double keeps a
 * double RLS with float kernels (an FPU with double, e.g. Cortex-M7).  Like SLOPESIM_REAL
 * it changes the struct: build the library and every file including this header with the
 * same value.  A float state rounds P to ~FLT_EPSILON cond(P): it does as well as double
 * (its error far below the noise's: 0.09 sd after 1e5 holds at lambda = 1, test_rls.c)
 * while cond(P) stays below ~1e6, that is (1) a prior not diffuse against one hold:
 * P0_i lambda_max(Y_G' W^2 Y_G) <= ~1e5 (P0 = 1e4 with sd 40, 20, 4 N m: 6e4; P0 = 1e6
 * with sd 1 N m: 5e8, most first updates refused), and (2) varied holds: within +-0.1 deg
 * of one posture at the trace cap cond(P) passes 1e8 and ~1 % of the updates are refused
 * (E_RESULT; the state stays valid and recovers with varied holds), a few accepted P are
 * not positive definite in exact arithmetic.  With lambda = 1 its rounding outgrows the
 * statistical error after ~1e6 holds.  Otherwise use a double state.
 *
 * The update (measurement rows whitened by the noise standard deviations sd_i):
 *   lambda_eff = min(1, max(lambda, trace(P) / trace_max))   (the trace cap)
 *   P-  = P / lambda_eff,  H = W Y_G,  e = W (tau - Y_G beta),  W = diag(1/sd)
 *   S = H P- H' + I (3x3, Cholesky),  K = P- H' S^-1
 *   beta += K e,  P = (I - K H) P- (I - K H)' + K K'   (Joseph form, mirrored: exactly symmetric)
 * and an update is accepted only if the new P passes an LDL' positive-definiteness
 * test and beta and P are finite.  Forgetting (lambda < 1) discounts a hold k
 * steps old by lambda^k (memory ~ 1 / (1 - lambda) holds).  Without excitation
 * (the same posture held again and again, which measures only 3 of the 6
 * directions) plain forgetting would let P grow without bound in the unmeasured
 * directions; the cap keeps trace(P) <= trace_max (default trace(P0)): when the
 * trace reaches it, forgetting pauses (lambda_eff -> 1) until new information
 * shrinks P again.  With lambda = 1 and correct sd, P is the covariance of beta. */
#ifndef SLOPESIM_RLS_REAL
#  define SLOPESIM_RLS_REAL SLOPESIM_REAL
#endif
typedef SLOPESIM_RLS_REAL slopesim_rls_real;

struct slopesim_gravity_rls {
  slopesim_rls_real beta[SLOPESIM_NBASE_G];                 /* estimate beta_G, order above [kg m] */
  slopesim_rls_real P[SLOPESIM_NBASE_G * SLOPESIM_NBASE_G]; /* its covariance: 6x6, column-major, SPD [(kg m)^2] */
  slopesim_rls_real lambda;                                 /* forgetting factor, 0 < lambda <= 1 */
  slopesim_rls_real trace_max;                              /* cap on trace(P) (> 0); init: trace(P0) */
  long n_updates;                                           /* accepted updates since init (saturates at LONG_MAX) */
};

/* Start an estimate: beta = beta0 (NULL: zeros), P = diag(P0_diag), forgetting factor
 * lambda, trace_max = trace(P0).
 *   in  beta0[6]: prior estimate [kg m] (may be NULL)
 *   in  P0_diag[6]: prior variances, each > 0 [(kg m)^2], e.g. (the prior's error)^2
 *   in  lambda: forgetting factor in (0, 1]; 1: no forgetting; 0.99: ~100 holds of memory
 * Returns SLOPESIM_OK; SLOPESIM_E_NULL (rls or P0_diag NULL; nothing written if rls
 * is NULL), SLOPESIM_E_NONFINITE (a NaN or inf in beta0, P0_diag, lambda), SLOPESIM_E_ARG
 * (a P0_diag entry <= 0, lambda outside (0, 1]).  On any error the state is made
 * invalid (NaN: every later update and predict returns SLOPESIM_E_NONFINITE). */
/* sizeof(slopesim_rls_real) the library was built with: 8 (double state) or 4 (float); check
 * it against sizeof(slopesim_rls_real) at start-up: the struct's layout depends on it. */
int slopesim_rls_real_size(void);
int slopesim_gravity_rls_init(struct slopesim_gravity_rls *rls, const slopesim_real beta0[SLOPESIM_NBASE_G],
                              const slopesim_real P0_diag[SLOPESIM_NBASE_G], slopesim_real lambda);

/* One RLS step with a static hold: the arm at rest at q under gravity g_s, measured
 * joint torques tau.
 *   in  q[3]: joint angles [rad];  g_s[3]: swing-frame gravity [m/s^2]
 *   in  tau[3]: measured joint torques at rest [N m]
 *   in  noise_sd[3]: standard deviation of each torque's noise, > 0 [N m] (may be
 *       NULL: 1 N m each); only the ratios matter for beta, the scale for P
 * Returns SLOPESIM_OK (state updated, n_updates + 1), or with the state UNCHANGED:
 * SLOPESIM_E_NULL (rls, q, g_s or tau NULL), SLOPESIM_E_NONFINITE (a NaN or inf in an
 * input or in the state), SLOPESIM_E_ARG (noise_sd <= 0, or the state's lambda
 * outside (0, 1] or trace_max <= 0), SLOPESIM_E_RESULT (the regressor or the update is
 * not finite, or the new P fails the positive-definiteness test).  Checks in that order. */
int slopesim_gravity_rls_update(struct slopesim_gravity_rls *rls, const slopesim_real q[SLOPESIM_NQ],
                                const slopesim_real g_s[3], const slopesim_real tau[SLOPESIM_NQ],
                                const slopesim_real noise_sd[SLOPESIM_NQ]);

/* The gravity torque of the current estimate, G = Y_G(q, g_s) beta, and its standard
 * deviation from the estimate's uncertainty, G_sd_i = sqrt((Y_G P Y_G')_ii).
 *   in  q[3], g_s[3] as above
 *   out G[3]: predicted gravity torque [N m]
 *   out G_sd[3]: its standard deviation [N m] (may be NULL)
 * Returns SLOPESIM_OK, SLOPESIM_E_NULL, SLOPESIM_E_NONFINITE (inputs or state),
 * SLOPESIM_E_ARG (state's lambda or trace_max out of range) or SLOPESIM_E_RESULT, with
 * every output NaN on error.  Reads the state only. */
int slopesim_gravity_rls_predict(const struct slopesim_gravity_rls *rls, const slopesim_real q[SLOPESIM_NQ],
                                 const slopesim_real g_s[3], slopesim_real G[SLOPESIM_NQ],
                                 slopesim_real G_sd[SLOPESIM_NQ]);

#ifdef __cplusplus
}
#endif
#endif /* SLOPESIM_H */
