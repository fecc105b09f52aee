/* slopesim_api.c -- the hand-written part of the public C API (slopesim.h):
 * status strings, the parameter check, the SIMD kernel choice, the gravity-only
 * update and the closed-form inverse kinematics.  The per-function entry points
 * are generated (slopesim_functions.c) over ss_core.h; the online gravity
 * identification is slopesim_rls.c. */
#include <float.h>

#include "ss_core.h"

typedef char slopesim_real_matches_casadi_real[(sizeof(slopesim_real) == sizeof(casadi_real)) ? 1 : -1];

#define SS_MAX(a, b) ((a) > (b) ? (a) : (b))

const char *slopesim_status_string(int status) {
  switch (status) {
    case SLOPESIM_OK: return "success";
    case SLOPESIM_E_NULL: return "a pointer argument is NULL";
    case SLOPESIM_E_NONFINITE: return "an input is NaN or infinite";
    case SLOPESIM_E_PARAM:
      return "a parameter is out of range (p: mass and length must be > 0, inertia >= 0; "
             "ps: inertias and the swing-body mass >= 0)";
    case SLOPESIM_E_RESULT: return "the result is not finite (overflow, or a singular inertia matrix or RLS covariance)";
    case SLOPESIM_E_UNREACHABLE: return "inverse kinematics: the target is out of reach";
    case SLOPESIM_E_ARG: return "an invalid argument (IK branch, negative batch size or stride, RLS setting)";
    default: return "unknown slopesim status";
  }
}

int slopesim_real_size(void) {
  /* 0 if slopesim_arm.c was compiled with another casadi_real: a broken build */
  return slopesim_arm__casadi_real_size() == (int)sizeof(slopesim_real) ? (int)sizeof(slopesim_real) : 0;
}

int slopesim_check_params(const slopesim_real p[SLOPESIM_NP]) {
  if (!p) return SLOPESIM_E_NULL;
  return ss_params(p);
}

/* ------------------------------------------------------------------ SIMD choice */
#if SS_HAVE_SIMD
/* -DSLOPESIM_SIMD_MAX=1|2|3 caps the choice at SSE2 / AVX2 / AVX-512 (the C tests build
 * each path this way); 0 keeps the scalar kernels. */
#ifndef SLOPESIM_SIMD_MAX
#define SLOPESIM_SIMD_MAX 3
#endif

/* The best level of this CPU, asked on every call: __builtin_cpu_supports reads the
 * feature word the C runtime filled in at start-up, so there is no state of our own
 * to initialise or to share between threads. */
static int ss_simd_level(void) {
  if (sizeof(slopesim_real) != sizeof(double)) return 0; /* the kernels are double */
  if (SLOPESIM_SIMD_MAX >= 3 && __builtin_cpu_supports("avx512f")) return 3;
  if (SLOPESIM_SIMD_MAX >= 2 && __builtin_cpu_supports("avx2")) return 2;
  return SLOPESIM_SIMD_MAX >= 1 ? 1 : 0; /* every x86-64 CPU has SSE2 */
}

ss_vbatch_fn slopesim__simd_kernels(void) {
  switch (ss_simd_level()) {
    case 3: return slopesim__vbatch_avx512;
    case 2: return slopesim__vbatch_avx2;
    case 1: return slopesim__vbatch_sse2;
    default: return NULL;
  }
}

const char *slopesim_simd_path(void) {
  static const char *const name[] = {"scalar", "sse2", "avx2", "avx512"};
  return name[ss_simd_level()];
}
#else
ss_vbatch_fn slopesim__simd_kernels(void) { return NULL; }
const char *slopesim_simd_path(void) { return "scalar"; }
#endif

/* ------------------------------------------------------------- gravity update */
int slopesim_gravity_update(const slopesim_real q[SLOPESIM_NQ], const slopesim_real p[SLOPESIM_NP],
                            slopesim_real pitch, slopesim_real roll, slopesim_real swing,
                            slopesim_real g, slopesim_real G[SLOPESIM_NQ], slopesim_real g_s[3]) {
  const casadi_real *arg[SS_MAX(slopesim_cg_gravity_swing_from_pitch_roll_SZ_ARG, slopesim_cg_gravity_torque_SZ_ARG)];
  casadi_real *res[SS_MAX(slopesim_cg_gravity_swing_from_pitch_roll_SZ_RES, slopesim_cg_gravity_torque_SZ_RES)];
  slopesim_real gs_local[3];
  slopesim_real *gs = g_s ? g_s : gs_local;
  uint64_t acc = 0;
  int st = SLOPESIM_OK;
  if (!q || !p || !G) {
    ss_nan(G, SLOPESIM_NQ);
    ss_nan(g_s, 3);
    return SLOPESIM_E_NULL;
  }
  SS_FINITE_ACC(acc, q, SLOPESIM_NQ);
  SS_FINITE_ACC(acc, p, SLOPESIM_NP);
  SS_FINITE_ACC(acc, &pitch, 1);
  SS_FINITE_ACC(acc, &roll, 1);
  SS_FINITE_ACC(acc, &swing, 1);
  SS_FINITE_ACC(acc, &g, 1);
  if (!SS_ACC_FINITE(acc)) st = SLOPESIM_E_NONFINITE;
  else if (!ss_ranges_ok(p)) st = SLOPESIM_E_PARAM;
  else {
    /* the kernels need no work arrays (slopesim_layout.h) */
    arg[0] = &pitch;
    arg[1] = &roll;
    arg[2] = &swing;
    arg[3] = &g;
    res[0] = gs;
    if (slopesim_cg_gravity_swing_from_pitch_roll(arg, res, 0, 0, 0)) st = SLOPESIM_E_RESULT;
    else {
      arg[0] = q;
      arg[1] = p;
      arg[2] = gs;
      res[0] = G;
      if (slopesim_cg_gravity_torque(arg, res, 0, 0, 0)) st = SLOPESIM_E_RESULT;
      else if (!(ss_finite(gs, 3) & ss_finite(G, 3))) st = SLOPESIM_E_RESULT;
    }
  }
  if (st) {
    ss_nan(G, SLOPESIM_NQ);
    ss_nan(g_s, 3);
  }
  return st;
}

/* --------------------------------------------------------- inverse kinematics */
/* Wrap an angle into (-pi, pi], as slopesim/ik.py does (atan2 of its sin and cos). */
static slopesim_real ss_wrap(slopesim_real a) {
  return ss_atan2(ss_sin(a), ss_cos(a));
}

/* How far beyond reach (in cos q2) a target is still taken as on the boundary: 1e-12 in
 * double (as slopesim/ik.py), 64 units of roundoff in float (the rounding of c2 itself). */
#if SS_REAL_IS_FLOAT
#define SS_IK_REACH_TOL (64 * FLT_EPSILON)
#else
#define SS_IK_REACH_TOL 1e-12
#endif

int slopesim_inverse_kinematics(const slopesim_real x_tool[2], slopesim_real phi_tool,
                                const slopesim_real p[SLOPESIM_NP], int branch,
                                slopesim_real q[SLOPESIM_NQ]) {
  const slopesim_real one = 1, two = 2;
  slopesim_real L1, L2, L3, wx, wz, r2, c2, s2, q1, q2, q3;
  int st;
  if (!q) return SLOPESIM_E_NULL;
  if (!x_tool || !p) {
    ss_nan(q, SLOPESIM_NQ);
    return SLOPESIM_E_NULL;
  }
  st = (branch == SLOPESIM_BRANCH_UP || branch == SLOPESIM_BRANCH_DOWN) ? SLOPESIM_OK : SLOPESIM_E_ARG;
  if (!st && (!ss_finite(x_tool, 2) || !ss_finite(&phi_tool, 1))) st = SLOPESIM_E_NONFINITE;
  if (!st) st = ss_params(p);
  if (st) {
    ss_nan(q, SLOPESIM_NQ);
    return st;
  }
  /* in slopesim_real throughout: a float build makes no double operation or call */
  L1 = p[SLOPESIM_P_L1];
  L2 = p[SLOPESIM_P_L2];
  L3 = p[SLOPESIM_P_L3];
  /* tool pivot (wrist) relative to the boom pivot */
  wx = x_tool[0] - L3 * ss_cos(phi_tool) - p[SLOPESIM_P_BX];
  wz = x_tool[1] - L3 * ss_sin(phi_tool) - p[SLOPESIM_P_BZ];
  r2 = wx * wx + wz * wz;
  c2 = (r2 - L1 * L1 - L2 * L2) / (two * L1 * L2);
  if (!(ss_fabs(c2) <= one + SS_IK_REACH_TOL)) { /* also catches NaN from overflow */
    ss_nan(q, SLOPESIM_NQ);
    return SLOPESIM_E_UNREACHABLE;
  }
  if (c2 > one) c2 = one;
  if (c2 < -one) c2 = -one;
  s2 = ss_sqrt(one - c2 * c2);
  if (branch == SLOPESIM_BRANCH_UP) s2 = -s2;
  q2 = ss_atan2(s2, c2);
  q1 = ss_wrap(ss_atan2(wz, wx) - ss_atan2(L2 * s2, L1 + L2 * c2));
  q3 = ss_wrap(phi_tool - q1 - q2);
  q[0] = q1;
  q[1] = q2;
  q[2] = q3;
  if (!ss_finite(q, SLOPESIM_NQ)) {
    ss_nan(q, SLOPESIM_NQ);
    return SLOPESIM_E_RESULT;
  }
  return SLOPESIM_OK;
}
