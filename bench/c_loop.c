/* c_loop.c -- time the generated C API in a C loop, beside a hand-written version.
 *
 * Built and run by `make bench` (or `slopesim bench`, which builds it itself);
 * prints one JSON object per line:
 *   {"meta": {...}}                                          compiler, sizes, check results
 *   {"operation": ..., "path": ..., "median_ns": ..., "min_ns": ..., "max_ns": ...,
 *    "n": calls per round, "rounds": ...}                     one per timed row
 *
 * Paths: "c_loop" (public API, slopesim_*), "c_loop_raw" (the CasADi-convention
 * functions slopesim_cg_* it wraps, without the API's input/result checks),
 * "c_handwritten" (bench/handwritten.c), "c_batch" (the public *_batch functions
 * over the NSTATE cache-resident states, ns per sample: the SIMD kernels of
 * slopesim_simd_path()), "c_simd_handwritten" (G batched by hand with AVX2 and
 * glibc's vector sin/cos, bench/handwritten_simd.c: the limit of a batch; only
 * where the CPU has AVX2) and "c_profile" (building blocks: an empty loop, three
 * sin/cos pairs, the parameter check, g^S alone).  The "gravity_rls_update" row
 * (path "c_loop") is one step of the online gravity identification,
 * slopesim_gravity_rls_update, on a static hold (G of the state plus noise).
 *
 * Every call takes the next of NSTATE pre-generated random states (cycling), so
 * nothing can be hoisted or cached across calls, and every result is folded
 * into a volatile sink so no call can be dropped.  Rounds of every row are
 * interleaved, so slow drift of the machine hits all rows alike.  Each round is
 * timed with clock_gettime(CLOCK_MONOTONIC); the row reports the median, min
 * and max over rounds of (round time / calls).
 *
 * At start-up the hand-written code is checked against the generated code on
 * random states and random parameters; a relative difference above 1e-12
 * aborts with exit status 1 (--check: check only).
 *
 * usage: c_loop [--rounds R] [--calls N] [--quick] [--check]
 */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "slopesim.h"
#include "slopesim_arm.h"
#include "handwritten.h"

#ifndef BENCH_CFLAGS
#define BENCH_CFLAGS "unknown"
#endif

#define NSTATE 1024 /* power of two: index = i & (NSTATE - 1) */
#define MASK (NSTATE - 1)
#define TOL 1e-12
#define DEG (3.14159265358979323846 / 180.0)

static double Q[NSTATE][3], QD[NSTATE][3], TAU[NSTATE][3], GS[NSTATE][3];
static double PITCH[NSTATE], ROLL[NSTATE], XT[NSTATE][2], PHI[NSTATE];
static int BRANCH[NSTATE];
static double HOLD_TAU[NSTATE][3]; /* the torques of a static hold at Q[k]: G plus noise */
/* the swing model: (psi, Q[k]), rates, torques, and a moving chassis (omega, alpha, a in B) */
static double Q4[NSTATE][4], QD4[NSTATE][4], TAU4[NSTATE][4], WB[NSTATE][3], AB[NSTATE][3], LB[NSTATE][3];
/* the E20 swing parameters of slopesim/data/e20.toml: link axial 0, transverse = the in-plane
 * inertia (filled in make_inputs), the swing body 950 kg at (-0.25, 0.45) m, 190 kg m^2 */
static double PS[SLOPESIM_NPS] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 950.0, -0.25, 0.45, 190.0};
static struct slopesim_gravity_rls RLS;
static double P[SLOPESIM_NP] = {119.285, 51.290, 15.0, 0.729, 0.476, 0.319, 1.620, 1.190, 0.638,
                                0.0, 0.0, 0.0, 0.746, 0.551};
static const double GRAV = 9.81, SWING = 0.0;
static volatile double sink;

/* ------------------------------------------------------------------ random inputs */
static unsigned long long rng_state = 0x5105e51aULL;
static double uniform(double lo, double hi) {
  /* splitmix64 */
  unsigned long long z = (rng_state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  return lo + (hi - lo) * ((double)(z >> 11) * (1.0 / 9007199254740992.0));
}

static void fail(const char *what) {
  fprintf(stderr, "c_loop: FATAL: %s\n", what);
  exit(1);
}

static void make_inputs(void) {
  static const double lo[3] = {-20 * DEG, -100 * DEG, -120 * DEG}, hi[3] = {60 * DEG, 50 * DEG, 60 * DEG};
  double J[6];
  int k, j;
  for (j = 0; j < 3; ++j) P[SLOPESIM_P_I1 + j] = P[j] * P[SLOPESIM_P_L1 + j] * P[SLOPESIM_P_L1 + j] / 12.0;
  for (j = 0; j < 3; ++j) PS[SLOPESIM_PS_IT1 + j] = P[SLOPESIM_P_I1 + j];
  for (k = 0; k < NSTATE; ++k) {
    for (j = 0; j < 3; ++j) {
      Q[k][j] = uniform(lo[j], hi[j]);
      QD[k][j] = uniform(-1.0, 1.0);
      TAU[k][j] = uniform(-2000.0, 2000.0);
    }
    PITCH[k] = uniform(-0.3, 0.3);
    ROLL[k] = uniform(-0.3, 0.3);
    if (slopesim_gravity_swing_from_pitch_roll(PITCH[k], ROLL[k], SWING, GRAV, GS[k])) fail("g_s setup");
    if (slopesim_tool_kinematics(Q[k], P, XT[k], J, &PHI[k])) fail("IK target setup");
    BRANCH[k] = Q[k][1] <= 0 ? SLOPESIM_BRANCH_UP : SLOPESIM_BRANCH_DOWN;
    if (slopesim_gravity_torque(Q[k], P, GS[k], HOLD_TAU[k])) fail("hold torque setup");
    for (j = 0; j < 3; ++j) HOLD_TAU[k][j] += uniform(-5.0, 5.0);
    Q4[k][0] = uniform(-3.14159, 3.14159);
    QD4[k][0] = uniform(-0.5, 0.5);
    TAU4[k][0] = uniform(-2000.0, 2000.0);
    for (j = 0; j < 3; ++j) {
      Q4[k][j + 1] = Q[k][j];
      QD4[k][j + 1] = QD[k][j];
      TAU4[k][j + 1] = TAU[k][j];
      WB[k][j] = uniform(-0.3, 0.3);
      AB[k][j] = uniform(-1.0, 1.0);
      LB[k][j] = uniform(-2.0, 2.0);
    }
  }
  {
    const double P0[SLOPESIM_NBASE_G] = {1e4, 1e4, 1e4, 1e4, 1e4, 1e4};
    if (slopesim_gravity_rls_init(&RLS, NULL, P0, 0.995)) fail("RLS setup");
  }
}

/* ------------------------------------------------------------------ hand-written vs generated */
static double rel(const double *a, const double *b, int n) {
  double scale = 0, err = 0;
  int i;
  for (i = 0; i < n; ++i) {
    if (fabs(b[i]) > scale) scale = fabs(b[i]);
    if (fabs(a[i] - b[i]) > err) err = fabs(a[i] - b[i]);
  }
  if (!(err == err)) return INFINITY;
  return scale > 0 ? err / scale : err;
}

static double BG[NSTATE][3], BGS[NSTATE][3], BD[NSTATE][9], BH[NSTATE][3], BQDD[NSTATE][3];
static double max_err[6];
static const char *check_names[6] = {"gravity_torque", "gravity_update", "full_terms", "forward_dynamics",
                                     "gravity_torque_batch", "gravity_torque_simd_handwritten"};

static void check_handwritten(void) {
  double p[SLOPESIM_NP], D[9], h[3], G[3], Dr[9], hr[3], Gr[3], a[3], b[3];
  int k, j, trial;
  char msg[200];
  for (trial = 0; trial < 2 * NSTATE; ++trial) {
    k = trial & MASK;
    memcpy(p, P, sizeof p);
    if (trial >= NSTATE) { /* random parameters */
      for (j = 0; j < 3; ++j) {
        p[SLOPESIM_P_M1 + j] = uniform(1.0, 200.0);
        p[SLOPESIM_P_L1 + j] = uniform(0.2, 2.0);
        p[SLOPESIM_P_C1 + j] = uniform(0.0, p[SLOPESIM_P_L1 + j]);
        p[SLOPESIM_P_I1 + j] = uniform(0.0, p[j] * p[SLOPESIM_P_L1 + j] * p[SLOPESIM_P_L1 + j] / 6.0);
      }
      p[SLOPESIM_P_BX] = uniform(-1.0, 1.0);
      p[SLOPESIM_P_BZ] = uniform(-1.0, 1.0);
    }
    if (slopesim_gravity_torque(Q[k], p, GS[k], Gr)) fail("slopesim_gravity_torque failed");
    hw_gravity_torque(Q[k], p, GS[k], G);
    if ((max_err[0] = fmax(max_err[0], rel(G, Gr, 3))) > TOL) break;
    if (slopesim_gravity_update(Q[k], p, PITCH[k], ROLL[k], 0.3 * PITCH[k], GRAV, Gr, NULL))
      fail("slopesim_gravity_update failed");
    hw_gravity_update(Q[k], p, PITCH[k], ROLL[k], 0.3 * PITCH[k], GRAV, G);
    if ((max_err[1] = fmax(max_err[1], rel(G, Gr, 3))) > TOL) break;
    if (slopesim_all_terms(Q[k], QD[k], p, GS[k], Dr, hr, Gr)) fail("slopesim_all_terms failed");
    hw_all_terms(Q[k], QD[k], p, GS[k], D, h, G);
    max_err[2] = fmax(max_err[2], fmax(rel(D, Dr, 9), fmax(rel(h, hr, 3), rel(G, Gr, 3))));
    if (max_err[2] > TOL) break;
    if (slopesim_forward_dynamics(Q[k], QD[k], TAU[k], p, GS[k], b)) fail("slopesim_forward_dynamics failed");
    hw_forward_dynamics(Q[k], QD[k], TAU[k], p, GS[k], a);
    if ((max_err[3] = fmax(max_err[3], rel(a, b, 3))) > TOL) break;
  }
  /* the batches against the one-state calls, and the hand-written SIMD G */
  if (slopesim_gravity_torque_batch(NSTATE, Q[0], 3, P, 0, GS[0], 3, BG[0])) fail("gravity_torque_batch failed");
  if (hw_simd_available()) hw_gravity_torque_batch_avx2(NSTATE, Q[0], P, GS[0], BD[0]);
  for (k = 0; k < NSTATE; ++k) {
    if (slopesim_gravity_torque(Q[k], P, GS[k], Gr)) fail("slopesim_gravity_torque failed");
    max_err[4] = fmax(max_err[4], rel(BG[k], Gr, 3));
    if (hw_simd_available()) max_err[5] = fmax(max_err[5], rel(BD[0] + 3 * k, Gr, 3));
  }
  for (j = 0; j < 6; ++j) {
    if (!(max_err[j] <= TOL)) {
      sprintf(msg, "hand-written %s differs from the generated C: relative error %.3g > %.0e",
              check_names[j], max_err[j], TOL);
      fail(msg);
    }
  }
}

/* ------------------------------------------------------------------ timed loops */
typedef void (*loop_fn)(long);

static void t_empty(long m) {
  double acc = 0;
  long i;
  for (i = 0; i < m; ++i) acc += Q[i & MASK][0] + PITCH[i & MASK];
  sink = acc;
}

static void t_sincos3(long m) {
  double acc = 0;
  long i;
  for (i = 0; i < m; ++i) {
    const double *q = Q[i & MASK];
    const double f1 = q[0], f2 = f1 + q[1], f3 = f2 + q[2];
    acc += sin(f1) * cos(f2) + sin(f2) * cos(f3) + sin(f3) * cos(f1);
  }
  sink = acc;
}

static void t_check_params(long m) {
  long i, acc = 0;
  for (i = 0; i < m; ++i) {
    P[SLOPESIM_P_BX] = Q[i & MASK][0]; /* vary the input */
    acc += slopesim_check_params(P);
  }
  P[SLOPESIM_P_BX] = 0.746;
  sink = (double)acc;
}

static void t_gs_api(long m) {
  double gs[3], acc = 0;
  long i;
  for (i = 0; i < m; ++i) {
    acc += slopesim_gravity_swing_from_pitch_roll(PITCH[i & MASK], ROLL[i & MASK], SWING, GRAV, gs);
    acc += gs[0] + gs[2];
  }
  sink = acc;
}

static void t_gu_api(long m) {
  double G[3], acc = 0;
  long i;
  for (i = 0; i < m; ++i) {
    long k = i & MASK;
    acc += slopesim_gravity_update(Q[k], P, PITCH[k], ROLL[k], SWING, GRAV, G, NULL);
    acc += G[0] + G[1] + G[2];
  }
  sink = acc;
}

static void t_gu_raw(long m) {
  double G[3], gs[3], pitch, roll, swing = SWING, g = GRAV, acc = 0;
  double w1[slopesim_cg_gravity_swing_from_pitch_roll_SZ_W + 1], w2[slopesim_cg_gravity_torque_SZ_W + 1];
  casadi_int iw1[slopesim_cg_gravity_swing_from_pitch_roll_SZ_IW + 1], iw2[slopesim_cg_gravity_torque_SZ_IW + 1];
  const double *arg_gs[4] = {&pitch, &roll, &swing, &g};
  const double *arg_G[3] = {NULL, P, gs};
  double *res_gs[1] = {gs}, *res_G[1] = {G};
  long i;
  for (i = 0; i < m; ++i) {
    long k = i & MASK;
    pitch = PITCH[k];
    roll = ROLL[k];
    arg_G[0] = Q[k];
    acc += slopesim_cg_gravity_swing_from_pitch_roll(arg_gs, res_gs, iw1, w1, 0);
    acc += slopesim_cg_gravity_torque(arg_G, res_G, iw2, w2, 0);
    acc += G[0] + G[1] + G[2];
  }
  sink = acc;
}

static void t_gu_hw(long m) {
  double G[3], acc = 0;
  long i;
  for (i = 0; i < m; ++i) {
    long k = i & MASK;
    hw_gravity_update(Q[k], P, PITCH[k], ROLL[k], SWING, GRAV, G);
    acc += G[0] + G[1] + G[2];
  }
  sink = acc;
}

static void t_gt_api(long m) {
  double G[3], acc = 0;
  long i;
  for (i = 0; i < m; ++i) {
    long k = i & MASK;
    acc += slopesim_gravity_torque(Q[k], P, GS[k], G);
    acc += G[0] + G[1] + G[2];
  }
  sink = acc;
}

/* slopesim_gravity_torque_batch over the NSTATE states (cache-resident): ns per sample */
static void t_gt_batch(long m) {
  double acc = 0;
  long i;
  for (i = 0; i < m; i += NSTATE) {
    acc += slopesim_gravity_torque_batch(NSTATE, Q[0], 3, P, 0, GS[0], 3, BG[0]);
    acc += BG[i & MASK][0];
  }
  sink = acc;
}

static void t_gt_hwsimd(long m) {
  double acc = 0;
  long i;
  for (i = 0; i < m; i += NSTATE) {
    hw_gravity_torque_batch_avx2(NSTATE, Q[0], P, GS[0], BG[0]);
    acc += BG[i & MASK][0];
  }
  sink = acc;
}

static void t_gu_batch(long m) { /* the gravity-only update: g^S from the attitudes, then G */
  double acc = 0;
  long i;
  for (i = 0; i < m; i += NSTATE) {
    acc += slopesim_gravity_swing_from_pitch_roll_batch(NSTATE, PITCH, 1, ROLL, 1, &SWING, 0, &GRAV, 0, BGS[0]);
    acc += slopesim_gravity_torque_batch(NSTATE, Q[0], 3, P, 0, BGS[0], 3, BG[0]);
    acc += BG[i & MASK][0];
  }
  sink = acc;
}

static void t_at_batch(long m) {
  double acc = 0;
  long i;
  for (i = 0; i < m; i += NSTATE) {
    acc += slopesim_all_terms_batch(NSTATE, Q[0], 3, QD[0], 3, P, 0, GS[0], 3, BD[0], BH[0], BG[0]);
    acc += BD[i & MASK][0] + BH[i & MASK][0] + BG[i & MASK][0];
  }
  sink = acc;
}

static void t_fd_batch(long m) {
  double acc = 0;
  long i;
  for (i = 0; i < m; i += NSTATE) {
    acc += slopesim_forward_dynamics_batch(NSTATE, Q[0], 3, QD[0], 3, TAU[0], 3, P, 0, GS[0], 3, BQDD[0]);
    acc += BQDD[i & MASK][0];
  }
  sink = acc;
}

static void t_gt_raw(long m) {
  double G[3], w[slopesim_cg_gravity_torque_SZ_W + 1], acc = 0;
  const double *arg[3] = {NULL, P, NULL};
  double *res[1] = {G};
  casadi_int iw[slopesim_cg_gravity_torque_SZ_IW + 1];
  long i;
  for (i = 0; i < m; ++i) {
    long k = i & MASK;
    arg[0] = Q[k];
    arg[2] = GS[k];
    acc += slopesim_cg_gravity_torque(arg, res, iw, w, 0);
    acc += G[0] + G[1] + G[2];
  }
  sink = acc;
}

static void t_gt_hw(long m) {
  double G[3], acc = 0;
  long i;
  for (i = 0; i < m; ++i) {
    long k = i & MASK;
    hw_gravity_torque(Q[k], P, GS[k], G);
    acc += G[0] + G[1] + G[2];
  }
  sink = acc;
}

static void t_at_api(long m) {
  double D[9], h[3], G[3], acc = 0;
  long i;
  for (i = 0; i < m; ++i) {
    long k = i & MASK;
    acc += slopesim_all_terms(Q[k], QD[k], P, GS[k], D, h, G);
    acc += D[0] + D[4] + D[8] + D[3] + h[0] + h[2] + G[0] + G[2];
  }
  sink = acc;
}

static void t_at_raw(long m) {
  double D[9], h[3], G[3], w[slopesim_cg_all_terms_SZ_W + 1], acc = 0;
  const double *arg[4] = {NULL, NULL, P, NULL};
  double *res[3] = {D, h, G};
  casadi_int iw[slopesim_cg_all_terms_SZ_IW + 1];
  long i;
  for (i = 0; i < m; ++i) {
    long k = i & MASK;
    arg[0] = Q[k];
    arg[1] = QD[k];
    arg[3] = GS[k];
    acc += slopesim_cg_all_terms(arg, res, iw, w, 0);
    acc += D[0] + D[4] + D[8] + D[3] + h[0] + h[2] + G[0] + G[2];
  }
  sink = acc;
}

static void t_at_hw(long m) {
  double D[9], h[3], G[3], acc = 0;
  long i;
  for (i = 0; i < m; ++i) {
    long k = i & MASK;
    hw_all_terms(Q[k], QD[k], P, GS[k], D, h, G);
    acc += D[0] + D[4] + D[8] + D[3] + h[0] + h[2] + G[0] + G[2];
  }
  sink = acc;
}

static void t_fd_api(long m) {
  double a[3], acc = 0;
  long i;
  for (i = 0; i < m; ++i) {
    long k = i & MASK;
    acc += slopesim_forward_dynamics(Q[k], QD[k], TAU[k], P, GS[k], a);
    acc += a[0] + a[1] + a[2];
  }
  sink = acc;
}

static void t_fd_raw(long m) {
  double a[3], w[slopesim_cg_forward_dynamics_SZ_W + 1], acc = 0;
  const double *arg[5] = {NULL, NULL, NULL, P, NULL};
  double *res[1] = {a};
  casadi_int iw[slopesim_cg_forward_dynamics_SZ_IW + 1];
  long i;
  for (i = 0; i < m; ++i) {
    long k = i & MASK;
    arg[0] = Q[k];
    arg[1] = QD[k];
    arg[2] = TAU[k];
    arg[4] = GS[k];
    acc += slopesim_cg_forward_dynamics(arg, res, iw, w, 0);
    acc += a[0] + a[1] + a[2];
  }
  sink = acc;
}

static void t_fd_hw(long m) {
  double a[3], acc = 0;
  long i;
  for (i = 0; i < m; ++i) {
    long k = i & MASK;
    hw_forward_dynamics(Q[k], QD[k], TAU[k], P, GS[k], a);
    acc += a[0] + a[1] + a[2];
  }
  sink = acc;
}

static void t_ik_api(long m) {
  double q[3], acc = 0;
  long i;
  for (i = 0; i < m; ++i) {
    long k = i & MASK;
    acc += slopesim_inverse_kinematics(XT[k], PHI[k], P, BRANCH[k], q);
    acc += q[0] + q[1] + q[2];
  }
  sink = acc;
}

/* the swing model (4-DOF) and the moving-chassis terms; GS[k] is also g^B (SWING = 0) */
static void t_sw_gt_api(long m) {
  double G[4], acc = 0;
  long i;
  for (i = 0; i < m; ++i) {
    long k = i & MASK;
    acc += slopesim_swing_gravity_torque(Q4[k], P, PS, GS[k], G);
    acc += G[0] + G[1] + G[2] + G[3];
  }
  sink = acc;
}

static void t_sw_at_api(long m) {
  double D[16], h[4], G[4], acc = 0;
  long i;
  for (i = 0; i < m; ++i) {
    long k = i & MASK;
    acc += slopesim_swing_all_terms(Q4[k], QD4[k], P, PS, GS[k], D, h, G);
    acc += D[0] + D[5] + D[10] + D[15] + D[4] + h[0] + h[3] + G[0] + G[3];
  }
  sink = acc;
}

static void t_sw_fd_api(long m) {
  double a[4], acc = 0;
  long i;
  for (i = 0; i < m; ++i) {
    long k = i & MASK;
    acc += slopesim_swing_forward_dynamics(Q4[k], QD4[k], TAU4[k], P, PS, GS[k], a);
    acc += a[0] + a[1] + a[2] + a[3];
  }
  sink = acc;
}

static void t_sw_bt_api(long m) {
  double b[4], acc = 0;
  long i;
  for (i = 0; i < m; ++i) {
    long k = i & MASK;
    acc += slopesim_swing_base_terms(Q4[k], QD4[k], P, PS, WB[k], AB[k], LB[k], b);
    acc += b[0] + b[1] + b[2] + b[3];
  }
  sink = acc;
}

static void t_bt_api(long m) {
  double b[3], acc = 0;
  long i;
  for (i = 0; i < m; ++i) {
    long k = i & MASK;
    acc += slopesim_base_terms(Q[k], QD[k], P, PS, Q4[k][0], WB[k], AB[k], LB[k], b);
    acc += b[0] + b[1] + b[2];
  }
  sink = acc;
}

/* one RLS step per call: the state carries over from call to call, as in a controller */
static void t_rls_update(long m) {
  static const double sd[3] = {5.0, 5.0, 5.0};
  double acc = 0;
  long i;
  for (i = 0; i < m; ++i) {
    long k = i & MASK;
    acc += slopesim_gravity_rls_update(&RLS, Q[k], GS[k], HOLD_TAU[k], sd);
  }
  if (acc != 0) fail("slopesim_gravity_rls_update failed");
  sink = acc + RLS.beta[0];
}

struct row {
  const char *operation, *path;
  loop_fn fn;
  double *t; /* ns per call, one per round */
};

static struct row rows[] = {
    {"gravity_update", "c_loop", t_gu_api, NULL},
    {"gravity_update", "c_loop_raw", t_gu_raw, NULL},
    {"gravity_update", "c_handwritten", t_gu_hw, NULL},
    {"gravity_torque", "c_loop", t_gt_api, NULL},
    {"gravity_torque", "c_loop_raw", t_gt_raw, NULL},
    {"gravity_torque", "c_handwritten", t_gt_hw, NULL},
    {"full_terms", "c_loop", t_at_api, NULL},
    {"full_terms", "c_loop_raw", t_at_raw, NULL},
    {"full_terms", "c_handwritten", t_at_hw, NULL},
    {"forward_dynamics", "c_loop", t_fd_api, NULL},
    {"forward_dynamics", "c_loop_raw", t_fd_raw, NULL},
    {"forward_dynamics", "c_handwritten", t_fd_hw, NULL},
    {"ik", "c_loop", t_ik_api, NULL},
    {"gravity_rls_update", "c_loop", t_rls_update, NULL},
    {"swing_gravity_torque", "c_loop", t_sw_gt_api, NULL},
    {"swing_full_terms", "c_loop", t_sw_at_api, NULL},
    {"swing_forward_dynamics", "c_loop", t_sw_fd_api, NULL},
    {"swing_base_terms", "c_loop", t_sw_bt_api, NULL},
    {"base_terms", "c_loop", t_bt_api, NULL},
    {"empty_loop", "c_profile", t_empty, NULL},
    {"sincos_x3", "c_profile", t_sincos3, NULL},
    {"check_params", "c_profile", t_check_params, NULL},
    {"gravity_swing_from_pitch_roll", "c_profile", t_gs_api, NULL},
    {"gravity_update", "c_batch", t_gu_batch, NULL},
    {"gravity_torque", "c_batch", t_gt_batch, NULL},
    {"full_terms", "c_batch", t_at_batch, NULL},
    {"forward_dynamics", "c_batch", t_fd_batch, NULL},
    {"gravity_torque", "c_simd_handwritten", t_gt_hwsimd, NULL}, /* last: dropped without AVX2 */
};
#define NROWS_ALL ((int)(sizeof rows / sizeof rows[0]))
static int NROWS = NROWS_ALL;

static double now_ns(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

static int cmp(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static long parse_long(const char *s, const char *name) {
  char *end;
  long v = strtol(s, &end, 10);
  if (*end || v <= 0) {
    fprintf(stderr, "c_loop: %s: expected a positive integer, got '%s'\n", name, s);
    exit(2);
  }
  return v;
}

int main(int argc, char **argv) {
  long rounds = 21, calls = 200000;
  int check_only = 0, a, r, j;
  for (a = 1; a < argc; ++a) {
    if (!strcmp(argv[a], "--rounds") && a + 1 < argc) rounds = parse_long(argv[++a], "--rounds");
    else if (!strcmp(argv[a], "--calls") && a + 1 < argc) calls = parse_long(argv[++a], "--calls");
    else if (!strcmp(argv[a], "--quick")) { rounds = 5; calls = 20000; }
    else if (!strcmp(argv[a], "--check")) check_only = 1;
    else {
      fprintf(stderr, "usage: %s [--rounds R] [--calls N] [--quick] [--check]\n", argv[0]);
      return 2;
    }
  }
  calls = (calls + MASK) / NSTATE * NSTATE; /* whole cycles over the states (the batch row needs it) */
  if (slopesim_real_size() != (int)sizeof(double)) fail("the library is not built with double precision");
  make_inputs();
  if (!hw_simd_available()) NROWS = NROWS_ALL - 1; /* no AVX2: no hand-written SIMD row */
  check_handwritten();
  printf("{\"meta\": {\"compiler\": \"%s\", \"cflags\": \"%s\", \"states\": %d, \"rounds\": %ld, "
         "\"calls\": %ld, \"handwritten_max_rel_err\": {",
#ifdef __VERSION__
         __VERSION__,
#else
         "unknown",
#endif
         BENCH_CFLAGS, NSTATE, rounds, calls);
  for (j = 0; j < 6; ++j) printf("%s\"%s\": %.3g", j ? ", " : "", check_names[j], max_err[j]);
  printf("}, \"simd_path\": \"%s\", \"simd_handwritten\": %s}}\n", slopesim_simd_path(),
         hw_simd_available() ? "true" : "false");
  fflush(stdout);
  if (check_only) return 0;

  for (j = 0; j < NROWS; ++j) {
    rows[j].t = malloc(sizeof(double) * (size_t)rounds);
    if (!rows[j].t) fail("out of memory");
    rows[j].fn(calls / 4 + 1); /* warm up */
  }
  for (r = 0; r < rounds; ++r) {
    for (j = 0; j < NROWS; ++j) {
      double t0 = now_ns();
      rows[j].fn(calls);
      rows[j].t[r] = (now_ns() - t0) / (double)calls;
    }
  }
  for (j = 0; j < NROWS; ++j) {
    double *t = rows[j].t;
    qsort(t, (size_t)rounds, sizeof(double), cmp);
    printf("{\"operation\": \"%s\", \"path\": \"%s\", \"median_ns\": %.3f, \"min_ns\": %.3f, "
           "\"max_ns\": %.3f, \"n\": %ld, \"rounds\": %ld}\n",
           rows[j].operation, rows[j].path,
           rounds % 2 ? t[rounds / 2] : 0.5 * (t[rounds / 2 - 1] + t[rounds / 2]), t[0],
           t[rounds - 1], calls, rounds);
    free(t);
  }
  return 0;
}
