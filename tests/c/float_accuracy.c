/* float_accuracy.c -- accuracy of the single-precision library against double precision.
 *
 *   make lib PRECISION=float
 *   cc -std=c99 -DSLOPESIM_REAL=float -Dcasadi_real=float -Ibuild/lib-float -Itests/c \
 *      tests/c/float_accuracy.c build/lib-float/libslopesim.a -lm -o float_accuracy
 *   ./float_accuracy [n]       (n states per sweep; default SWEEP_N = 100000, what `make c-test` runs)
 *
 * This program is compiled with slopesim_real = float and linked against the float library
 * (build/lib-float).  Every public function is measured (the IK on both branches):
 *
 *  1. Two SWEEPS of SWEEP_N random states within the joint limits each, drawn here with a seeded
 *     splitmix64 generator (deterministic, the same stream on every platform): "E20" with the E20
 *     parameters, "random p" with random valid parameters (masses and lengths 0.5x-2x E20, CoM
 *     anywhere on the link, inertia 0-2x the slender-rod value, zero inertias for one state in
 *     64, boom pivot in [-1, 1]^2 m).  Per state: q uniform within the joint limits (Table 2),
 *     qd in [-2, 2] rad/s, tau in [-3000, 3000] N m, pitch and roll in [-35, 35] deg, swing in
 *     [-pi, pi], g in [9.7, 9.9] m/s^2, a random rotation R_B^W (uniform unit quaternion); g^S
 *     from the double gravity_swing_from_pitch_roll, the IK targets from the double tool
 *     kinematics.  The double reference is the SAME generated C built in double precision:
 *     double_api.h compiles the library's scalar sources (slopesim_arm.c, slopesim_api.c,
 *     slopesim_functions.c) a second time
 *     inside this translation unit with every public name renamed (dbl_slopesim_*), so no second
 *     library and no change to the build command is needed.
 *  2. The 40 VECTOR cases of reference_vectors.h, against their CasADi/Python references (plain
 *     double arrays, independent of the double build): the 32 within the limits ("limits") are
 *     held to the random-p bounds, the 8 "wide" ones (q anywhere in [-pi, pi], two at
 *     |q| ~ 50-100 rad, whose float representation alone is off by up to 4e-6 rad) to their own.
 *
 * Error measure, per output array and state, norm-wise, scaled by the output's largest double
 * magnitude (an entry that is zero in exact arithmetic then gives no infinite relative error):
 *     err = max_i |float_i - double_i| / max_i |double_i|.
 * Two scalars cross zero while their terms do not, and are scaled by their terms instead:
 * phi_tool = q1 + q2 + q3 by |q1| + |q2| + |q3|, V = -sum_k m_k g_s.p_ck by sum_k m_k |g_s| |p_ck|.
 * The float call gets the inputs rounded to float and the double call the unrounded ones, so err
 * includes the rounding of the inputs: the error a float user sees.  The IK near the stretched/
 * folded posture is ill-conditioned (dq ~ dx / |sin q2|: a float error of 3e-4 at q2 = 5e-4 rad
 * that no implementation could avoid), so its error is judged after multiplying by |sin q2| of
 * the double result (raw printed too); and there the float IK may find the target, rounded to
 * float, just out of reach (E_UNREACHABLE: the reach test's tolerance is 1e-12 in double and
 * 64 FLT_EPSILON in float), which is accepted and counted for 1 - |cos q2| <= 1e-5 only.
 *
 * Bounds (table `bounds`): per output and column, about 2.5x (2.5-3x) the maximum measured with
 * gcc 12 on x86-64 at -O2 (all still hold with -O3 -march=native -ffp-contract=fast).  The swing
 * model's (issue 13; inputs q4 = (swing, q), the swing vector ps, g^B of (pitch, roll), the chassis
 * motion, drawn from a stream branched off each state's, so the planar states are unchanged): about
 * 3x the larger maximum of two sweep streams (their tails are heavy: the base terms cancel between
 * the a_B, alpha_B and omega_B parts, qdd has the conditioning of the 4x4 D).
 * forward_dynamics amplifies the float rounding by the condition number of D: with a zero-inertia
 * link whose CoM is near its joint D is nearly singular, which is where the random-p maximum of
 * qdd (1.2e-3) comes from; embedded users with very light tool links should expect that much.
 */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "slopesim.h"
#include "api_table.h"
#include "splitmix64.h"
#include "reference_vectors.h"
#include "reference_lookup.h"

typedef char float_accuracy_needs_float[(sizeof(slopesim_real) == sizeof(float)) ? 1 : -1];

#define SWEEP_N 100000L
#define SWEEP_SEED 20260711u
#define PI 3.14159265358979323846

/* The double build of the same sources (defined at the end of this file, after double_api.h). */
static int dbl_call(const api_fn *f, const double *const *in, double *const *out, int aux);
static int dbl_real_size(void);
static int dbl_gravity_torque(const double *q, const double *p, const double *g_s, double *G);
static int dbl_rls(long n, const double *q, const double *g_s, const double *tau, const double *sd, double lambda,
                   double beta[SLOPESIM_NBASE_G]);

/* ------------------------------------------------------------------ bounds */
/* Per output: e20 holds the E20 sweep, rand the random-parameter sweep and the 32 "limits" vector
 * cases, wide the 8 wide vector cases.  Each is about 2-3x the maximum measured (gcc 12, x86-64,
 * -O2; the figures are printed by the program and listed in docs/EMBEDDING.md). */
static const struct { const char *fn, *out; double e20, rand, wide; } bounds[] = {
  /* function                        output      e20      rand     wide        measured: e20 / rand / wide */
  {"gravity_torque",                 "G",        2e-5,    4e-5,    7.4e-6},    /* 6.2e-6 / 6.4e-6 / 3.0e-6 */
  {"inertia_matrix",                 "D",        5e-7,    8e-7,    1.3e-6},    /* 1.9e-7 / 3.2e-7 / 5.1e-7 */
  {"coriolis_vector",                "h",        7.3e-5,  0.00014, 1.4e-5},    /* 2.9e-5 / 3.6e-5 / 9.8e-7 */
  {"coriolis_matrix",                "C",        3.3e-5,  0.00013, 1.1e-5},    /* 1.3e-5 / 1.8e-5 / 1.1e-6 */
  {"all_terms",                      "D",        5e-7,    8e-7,    1.3e-6},    /* 1.8e-7 / 3.2e-7 / 5.1e-7 */
  {"all_terms",                      "h",        7.2e-5,  0.00014, 1.4e-5},    /* 2.9e-5 / 2.9e-5 / 9.9e-7 */
  {"all_terms",                      "G",        2e-5,    4e-5,    7.4e-6},    /* 6.2e-6 / 6.4e-6 / 3.0e-6 */
  {"forward_dynamics",               "qdd",      2.1e-5,  0.0031,  2.2e-5},    /* 8.3e-6 / 1.8e-5 / 4.0e-7 */
  {"com_kinematics",                 "p_c",      5e-7,    2.3e-6,  8e-6},      /* 1.8e-7 / 8.9e-7 / 3.2e-6 */
  {"com_kinematics",                 "J_c1",     4.1e-7,  4.7e-7,  7.1e-6},    /* 1.6e-7 / 1.9e-7 / 2.8e-6 */
  {"com_kinematics",                 "J_c2",     4.2e-7,  6.6e-7,  7e-6},      /* 1.7e-7 / 2.6e-7 / 2.5e-6 */
  {"com_kinematics",                 "J_c3",     6e-7,    7.6e-7,  9e-6},      /* 2.2e-7 / 3.0e-7 / 3.6e-6 */
  {"tool_kinematics",                "x_tool",   9e-7,    1e-5,    1.1e-5},    /* 2.7e-7 / 3.4e-6 / 4.0e-6 */
  {"tool_kinematics",                "J_tool",   8e-7,    9e-7,    1.1e-5},    /* 2.9e-7 / 3.2e-7 / 4.4e-6 */
  {"tool_kinematics",                "phi_tool", 3.5e-7,  3.3e-7,  1.4e-7},    /* 1.4e-7 / 1.3e-7 / 5.2e-8 */
  {"kinetic_energy",                 "T",        3.3e-6,  1.2e-5,  1.2e-6},    /* 1.3e-6 / 4.6e-6 / 2.2e-7 */
  {"potential_energy",               "V",        6e-7,    1.7e-6,  7e-6},      /* 1.8e-7 / 6.7e-7 / 1.4e-6 */
  {"gravity_swing_from_rotation",    "g_s",      7.2e-7,  8e-7,    4.1e-7},    /* 2.9e-7 / 2.6e-7 / 1.6e-7 */
  {"gravity_swing_from_pitch_roll",  "g_s",      6e-7,    7e-7,    4e-7},      /* 2.2e-7 / 2.3e-7 / 1.0e-7 */
  {"gravity_update",                 "G",        2.7e-5,  4e-5,    7.4e-6},    /* 1.0e-5 / 1.0e-5 / 3.0e-6 */
  {"gravity_update",                 "g_s",      6e-7,    7e-7,    4e-7},      /* 2.2e-7 / 2.3e-7 / 1.0e-7 */
  {"regressor",                      "Y",        2e-6,    3e-6,    1.4e-5},    /* 7.6e-7 / 1.2e-6 / 5.2e-6 */
  {"base_regressor",                 "Y_b",      1.4e-6,  1.5e-6,  1.4e-5},    /* 5.4e-7 / 5.7e-7 / 5.2e-6 */
  {"gravity_regressor",              "Y_G",      7.8e-7,  9.4e-7,  1.6e-5},    /* 3.1e-7 / 3.7e-7 / 6.3e-6 */
  {"energy_regressor",               "Y_T",      1.6e-6,  1.5e-6,  1.3e-5},    /* 6.2e-7 / 6.0e-7 / 5.1e-6 */
  {"energy_regressor",               "Y_V",      1.1e-6,  1.4e-6,  6.2e-6},    /* 4.0e-7 / 5.3e-7 / 2.5e-6 */
  {"inertial_parameters",            "pi",       7.7e-8,  6.6e-7,  2.5e-7},    /* 3.1e-8 / 2.6e-7 / 9.6e-8 */
  {"inertial_parameters",            "beta",     1.8e-7,  6.1e-7,  3.1e-7},    /* 7.1e-8 / 2.4e-7 / 1.2e-7 */
  {"swing_gravity_torque",           "G",        1.7e-5,  1.8e-5,  8.6e-6},    /* 5.6e-6 / 6.0e-6 / 2.9e-6 */
  {"swing_inertia_matrix",           "D",        1.2e-6,  1.4e-6,  1.3e-6},    /* 3.7e-7 / 4.4e-7 / 4.3e-7 */
  {"swing_coriolis_vector",          "h",        5.5e-5,  0.00014, 1.5e-5},    /* 1.5e-5 / 4.4e-5 / 4.9e-6 */
  {"swing_all_terms",                "D",        1.2e-6,  1.2e-6,  1.8e-6},    /* 4.1e-7 / 3.6e-7 / 6.1e-7 */
  {"swing_all_terms",                "h",        3.7e-5,  8.3e-5,  1.5e-5},    /* 1.2e-5 / 2.8e-5 / 4.9e-6 */
  {"swing_all_terms",                "G",        2e-5,    1.8e-5,  8.6e-6},    /* 6.5e-6 / 6.1e-6 / 2.9e-6 */
  {"swing_forward_dynamics",         "qdd",      1.3e-5,  0.00013, 1e-6},      /* 3.6e-6 / 4.2e-5 / 3.3e-7 */
  {"swing_base_terms",               "tau_base", 4.6e-5,  0.0001,  1.2e-5},    /* 7.5e-6 / 3.4e-5 / 3.8e-6 */
  {"swing_com_kinematics",           "p_c",      8.1e-7,  1.5e-6,  9.6e-6},    /* 2.7e-7 / 5.1e-7 / 3.2e-6 */
  {"swing_com_kinematics",           "J_c",      8e-7,    1.1e-6,  9.5e-6},    /* 2.7e-7 / 3.7e-7 / 3.2e-6 */
  {"swing_tool_kinematics",          "x_tool",   1.1e-6,  1.1e-5,  1.2e-5},    /* 3.3e-7 / 2.9e-6 / 4.1e-6 */
  {"swing_tool_kinematics",          "J_tool",   1e-6,    1.1e-6,  1.2e-5},    /* 3.3e-7 / 3.3e-7 / 4.0e-6 */
  {"base_terms",                     "tau_base", 0.0001,  0.00021, 6.3e-6},    /* 2.8e-5 / 6.5e-5 / 2.1e-6 */
  {"inverse_kinematics (up)",        "q",        7e-5,    2.5e-5,  1.1e-5},    /* 2.9e-5 / 9.7e-6 / 1.8e-6, x |sin q2| */
  {"inverse_kinematics (down)",      "q",        6e-5,    2.5e-5,  1.3e-5},    /* 2.4e-5 / 9.7e-6 / 5.2e-6, x |sin q2| */
};
#define N_BOUNDS ((int)(sizeof bounds / sizeof bounds[0]))

static const char *fn_label(const api_fn *f, int aux) {
  if (f->kind != API_IK) return f->name;
  return aux == SLOPESIM_BRANCH_UP ? "inverse_kinematics (up)" : "inverse_kinematics (down)";
}

static int bound_index(const char *label, const char *out) {
  int b;
  for (b = 0; b < N_BOUNDS; ++b)
    if (!strcmp(bounds[b].fn, label) && !strcmp(bounds[b].out, out)) return b;
  printf("FAIL: no accuracy bound for %s.%s (add it to the table)\n", label, out);
  exit(1);
}

/* ------------------------------------------------------------------ helpers */
static const api_fn *fn_by_name(const char *name) {
  int f_i;
  for (f_i = 0; f_i < API_N_FN; ++f_i)
    if (!strcmp(api_table[f_i].name, name)) return &api_table[f_i];
  printf("FAIL: no function %s\n", name);
  exit(1);
}

/* max_i |got_i - ref_i| / scale; scale <= 0: the largest |ref_i| (1 if all are zero) */
static double rel_err(const slopesim_real *got, const double *ref, int n, double scale) {
  double e = 0;
  int i;
  if (scale <= 0) {
    scale = 0;
    for (i = 0; i < n; ++i)
      if (fabs(ref[i]) > scale) scale = fabs(ref[i]);
  }
  if (scale == 0) scale = 1;
  for (i = 0; i < n; ++i) {
    double d = fabs((double)got[i] - ref[i]);
    if (!(d <= e)) e = d;
  }
  e /= scale;
  return e != e ? INFINITY : e;
}

/* The scale of an output whose largest entry can vanish while its terms do not (a scalar that
 * crosses zero): phi_tool = q1 + q2 + q3 against |q1| + |q2| + |q3|, and V = -sum_k m_k g_s.p_ck
 * against sum_k m_k |g_s| |p_ck| (p_c from the double build).  0: the output's largest entry. */
static double natural_scale(const api_fn *f, int j, const double *const *in) {
  if (!strcmp(f->name, "tool_kinematics") && !strcmp(f->out_name[j], "phi_tool"))
    return fabs(in[0][0]) + fabs(in[0][1]) + fabs(in[0][2]);
  if (!strcmp(f->name, "potential_energy")) {
    const api_fn *com = fn_by_name("com_kinematics");
    const double *cin[2];
    double pc[9], J[3][9], *cout[4], gn = sqrt(in[2][0] * in[2][0] + in[2][1] * in[2][1] + in[2][2] * in[2][2]);
    double sc = 0;
    int k;
    cin[0] = in[0], cin[1] = in[1];
    cout[0] = pc, cout[1] = J[0], cout[2] = J[1], cout[3] = J[2];
    if (dbl_call(com, cin, cout, 0) != SLOPESIM_OK) return 0;
    for (k = 0; k < 3; ++k)
      sc += in[1][SLOPESIM_P_M1 + k] * gn * sqrt(pc[3 * k] * pc[3 * k] + pc[3 * k + 1] * pc[3 * k + 1] +
                                                   pc[3 * k + 2] * pc[3 * k + 2]);
    return sc;
  }
  return 0;
}

static double uniform(uint64_t *s, double lo, double hi) {
  return lo + (hi - lo) * ((double)(splitmix64(s) >> 11) * (1.0 / 9007199254740992.0));
}

/* One state: every input any function takes, by name (as in reference_lookup.h), in double. */
typedef struct {
  double q[3], qd[3], qdd[3], tau[3], p[SLOPESIM_NP], g_s[3], pitch, roll, swing, g, R_bw[9], x_tool[2], phi_tool;
  double q4[4], qd4[4], qdd4[4], tau4[4], ps[SLOPESIM_NPS], g_b[3], omega_b[3], alpha_b[3], a_b[3];  /* swing model */
} state;

static const double *state_input(const state *st, const char *name) {
  static const struct { const char *name; size_t off; } t[] = {
    {"q", offsetof(state, q)}, {"qd", offsetof(state, qd)}, {"qdd", offsetof(state, qdd)}, {"tau", offsetof(state, tau)},
    {"p", offsetof(state, p)}, {"g_s", offsetof(state, g_s)}, {"pitch", offsetof(state, pitch)},
    {"roll", offsetof(state, roll)}, {"swing", offsetof(state, swing)}, {"g", offsetof(state, g)},
    {"R_bw", offsetof(state, R_bw)}, {"x_tool", offsetof(state, x_tool)}, {"phi_tool", offsetof(state, phi_tool)},
    {"q4", offsetof(state, q4)}, {"qd4", offsetof(state, qd4)}, {"qdd4", offsetof(state, qdd4)},
    {"tau4", offsetof(state, tau4)}, {"ps", offsetof(state, ps)}, {"g_b", offsetof(state, g_b)},
    {"omega_b", offsetof(state, omega_b)}, {"alpha_b", offsetof(state, alpha_b)}, {"a_b", offsetof(state, a_b)},
  };
  size_t i;
  for (i = 0; i < sizeof t / sizeof t[0]; ++i)
    if (!strcmp(t[i].name, name)) return (const double *)((const char *)st + t[i].off);
  printf("FAIL: no sweep input %s\n", name);
  exit(1);
}

/* A random state within the joint limits (see the header comment); e20: the E20 parameters,
 * else random valid ones. */
static int draw_state(uint64_t *s, long k, int e20_only, state *st) {
  static const double lim_deg[3][2] = {{-20.0, 60.0}, {-100.0, 50.0}, {-120.0, 60.0}};
  const double *e20 = ref_in_p;  /* case 0 of reference_vectors.h: the E20 parameter vector */
  double qw[4], n2, w, x, y, z, R[9];
  const double *in[API_MAX_IN];
  double *out[API_MAX_OUT];
  double J[6];
  int i;
  for (i = 0; i < 3; ++i) {
    st->q[i] = uniform(s, lim_deg[i][0], lim_deg[i][1]) * (PI / 180.0);
    st->qd[i] = uniform(s, -2.0, 2.0);
    st->tau[i] = uniform(s, -3000.0, 3000.0);
  }
  memcpy(st->p, e20, sizeof st->p);
  if (!e20_only) {
    for (i = 0; i < 3; ++i) {
      double m = e20[SLOPESIM_P_M1 + i] * uniform(s, 0.5, 2.0), L = e20[SLOPESIM_P_L1 + i] * uniform(s, 0.5, 2.0);
      st->p[SLOPESIM_P_M1 + i] = m;
      st->p[SLOPESIM_P_L1 + i] = L;
      st->p[SLOPESIM_P_C1 + i] = L * uniform(s, 0.0, 1.0);
      st->p[SLOPESIM_P_I1 + i] = k % 64 == 1 ? 0.0 : m * L * L / 12.0 * uniform(s, 0.0, 2.0);
    }
    st->p[SLOPESIM_P_BX] = uniform(s, -1.0, 1.0);
    st->p[SLOPESIM_P_BZ] = uniform(s, -1.0, 1.0);
  }
  st->pitch = uniform(s, -35.0, 35.0) * (PI / 180.0);
  st->roll = uniform(s, -35.0, 35.0) * (PI / 180.0);
  st->swing = uniform(s, -PI, PI);
  st->g = uniform(s, 9.7, 9.9);
  do {  /* a uniformly random unit quaternion (w, x, y, z) by rejection, then R_B^W column-major */
    for (i = 0; i < 4; ++i) qw[i] = uniform(s, -1.0, 1.0);
    n2 = qw[0] * qw[0] + qw[1] * qw[1] + qw[2] * qw[2] + qw[3] * qw[3];
  } while (n2 > 1.0 || n2 < 1e-2);
  n2 = sqrt(n2);
  w = qw[0] / n2, x = qw[1] / n2, y = qw[2] / n2, z = qw[3] / n2;
  R[0] = 1 - 2 * (y * y + z * z); R[3] = 2 * (x * y - w * z);     R[6] = 2 * (x * z + w * y);
  R[1] = 2 * (x * y + w * z);     R[4] = 1 - 2 * (x * x + z * z); R[7] = 2 * (y * z - w * x);
  R[2] = 2 * (x * z - w * y);     R[5] = 2 * (y * z + w * x);     R[8] = 1 - 2 * (x * x + y * y);
  memcpy(st->R_bw, R, sizeof R);
  /* drawn last, so the states above are those of the 14-parameter sweeps */
  for (i = 0; i < 3; ++i) st->qdd[i] = uniform(s, -5.0, 5.0);
  if (!e20_only)
    for (i = 0; i < 3; ++i) st->p[SLOPESIM_P_CN1 + i] = st->p[SLOPESIM_P_L1 + i] * uniform(s, -0.3, 0.3);
  /* the swing model (drawn after everything above, which stays as it was): q4 = (swing, q), the
   * default swing vector (case 0 of reference_vectors.h) or a random valid one (as
   * tests/reference_spatial.py random_swing_params), chassis motion as in export_vectors.py; from a
   * stream of its own, branched off the state's, so the planar states are those of the sweeps before */
  uint64_t sw = *s ^ UINT64_C(0x9E3779B97F4A7C15);
  st->q4[0] = st->swing;
  st->qd4[0] = uniform(&sw, -1.0, 1.0);
  st->qdd4[0] = uniform(&sw, -2.0, 2.0);
  st->tau4[0] = uniform(&sw, -2e4, 2e4);
  for (i = 0; i < 3; ++i) {
    st->q4[i + 1] = st->q[i], st->qd4[i + 1] = st->qd[i], st->qdd4[i + 1] = st->qdd[i], st->tau4[i + 1] = st->tau[i];
    st->omega_b[i] = uniform(&sw, -0.5, 0.5);
    st->alpha_b[i] = uniform(&sw, -3.0, 3.0);
    st->a_b[i] = uniform(&sw, -3.0, 3.0);
  }
  memcpy(st->ps, ref_in_ps, sizeof st->ps);
  if (!e20_only) {
    for (i = 0; i < 3; ++i) {
      double I = st->p[SLOPESIM_P_I1 + i], ia = I * uniform(&sw, 0.01, 1.0);
      st->ps[SLOPESIM_PS_IA1 + i] = ia;
      st->ps[SLOPESIM_PS_IT1 + i] = I + ia * uniform(&sw, -1.0, 1.0);
    }
    st->ps[SLOPESIM_PS_M0] = uniform(&sw, 200.0, 3000.0);
    st->ps[SLOPESIM_PS_X0] = uniform(&sw, -1.5, 0.5);
    st->ps[SLOPESIM_PS_Z0] = uniform(&sw, 0.0, 1.5);
    st->ps[SLOPESIM_PS_I0] = pow(10.0, uniform(&sw, 1.0, log10(3000.0)));
  }
  /* g^S, g^B and the IK targets from the double build */
  {
    double zero = 0.0;
    in[0] = &st->pitch, in[1] = &st->roll, in[2] = &zero, in[3] = &st->g;
    out[0] = st->g_b;
    if (dbl_call(fn_by_name("gravity_swing_from_pitch_roll"), in, out, 0) != SLOPESIM_OK) return 0;
  }
  in[0] = &st->pitch, in[1] = &st->roll, in[2] = &st->swing, in[3] = &st->g;
  out[0] = st->g_s;
  if (dbl_call(fn_by_name("gravity_swing_from_pitch_roll"), in, out, 0) != SLOPESIM_OK) return 0;
  in[0] = st->q, in[1] = st->p;
  out[0] = st->x_tool, out[1] = J, out[2] = &st->phi_tool;
  return dbl_call(fn_by_name("tool_kinematics"), in, out, 0) == SLOPESIM_OK;
}

/* ------------------------------------------------------------------ measurement */
typedef struct {
  double worst, worst_scaled;  /* raw and (IK) times |sin q2|; equal for the other functions */
  long at;                     /* sample / case of worst_scaled */
} stat;

static void record(stat *s, double err, double scaled, long k) {
  if (err > s->worst) s->worst = err;
  if (scaled > s->worst_scaled) {
    s->worst_scaled = scaled;
    s->at = k;
  }
}

/* float IK calls that found the target (rounded to float) just out of reach */
static long ik_unreachable;
static double ik_unreachable_max_q2;

/* The float IK's reach test is |cos q2| <= 1 + 64 FLT_EPSILON (computed in float), so near the
 * stretched (q2 = 0) or folded posture a target rounded to float could land just outside
 * the annulus: E_UNREACHABLE is accepted there, 1 - |cos q2| <= 1e-5 (|q2| < 4.5e-3 rad). */
#define IK_NEAR_SINGULAR(q2) (1.0 - fabs(cos(q2)) <= 1e-5)

/* Call f in float (inputs rounded) and in double on one state and record every output's error;
 * dbl_in: the double inputs.  Returns 0 on a failing status. */
static int measure(const api_fn *f, int aux, const double *const *dbl_in, stat *stats, long k) {
  slopesim_real in_buf[API_MAX_IN][API_MAX_WIDTH], out_buf[API_MAX_OUT][API_MAX_OUT_WIDTH];
  double dout_buf[API_MAX_OUT][API_MAX_OUT_WIDTH];
  const slopesim_real *in[API_MAX_IN];
  slopesim_real *out[API_MAX_OUT];
  double *dout[API_MAX_OUT];
  int i, e, j, st, dst;
  for (i = 0; i < f->n_in; ++i) {
    for (e = 0; e < f->in_width[i]; ++e) in_buf[i][e] = (slopesim_real)dbl_in[i][e];
    in[i] = in_buf[i];
  }
  for (j = 0; j < f->n_out; ++j) out[j] = out_buf[j], dout[j] = dout_buf[j];
  st = f->call(in, out, aux);
  dst = dbl_call(f, dbl_in, dout, aux);
  if (f->kind == API_IK && st == SLOPESIM_E_UNREACHABLE && dst == SLOPESIM_OK && IK_NEAR_SINGULAR(dout[0][1])) {
    double q2 = fmin(fabs(dout[0][1]), PI - fabs(dout[0][1]));
    ++ik_unreachable;
    if (q2 > ik_unreachable_max_q2) ik_unreachable_max_q2 = q2;
    return 1;
  }
  if (st != SLOPESIM_OK || dst != SLOPESIM_OK) {
    printf("FAIL %s sample %ld: status %d (float), %d (double)\n", fn_label(f, aux), k, st, dst);
    return 0;
  }
  for (j = 0; j < f->n_out; ++j) {
    double err = rel_err(out[j], dout[j], f->out_width[j], natural_scale(f, j, dbl_in));
    record(&stats[j], err, f->kind == API_IK ? err * fabs(sin(dout[j][1])) : err, k);
  }
  return 1;
}

/* 1. a sweep of n random states; e20_only: the E20 parameters, else random ones */
static int sweep(long n, uint64_t seed, int e20_only, stat res[API_N_FN][2][API_MAX_OUT]) {
  long k;
  int f_i, aux, ok = 1;
  for (k = 0; k < n; ++k) {
    state st;
    if (!draw_state(&seed, k, e20_only, &st)) {
      printf("FAIL: sweep sample %ld: the double build failed on its own inputs\n", k);
      return 0;
    }
    for (f_i = 0; f_i < API_N_FN; ++f_i) {
      const api_fn *f = &api_table[f_i];
      const double *in[API_MAX_IN];
      int i;
      for (i = 0; i < f->n_in; ++i) in[i] = state_input(&st, f->in_name[i]);
      for (aux = 0; aux < (f->kind == API_IK ? 2 : 1); ++aux) ok &= measure(f, aux, in, res[f_i][aux], k);
    }
  }
  return ok;
}

/* 2. the reference cases of reference_vectors.h, against their CasADi/Python references */
static int vectors(stat lim[API_N_FN][2][API_MAX_OUT], stat wide[API_N_FN][2][API_MAX_OUT]) {
  int f_i, j, aux, k, ok = 1;
  for (k = 0; k < REF_N; ++k) {
    for (f_i = 0; f_i < API_N_FN; ++f_i) {
      const api_fn *f = &api_table[f_i];
      for (aux = 0; aux < (f->kind == API_IK ? 2 : 1); ++aux) {
        slopesim_real in_buf[API_MAX_IN][API_MAX_WIDTH], out_buf[API_MAX_OUT][API_MAX_OUT_WIDTH];
        const slopesim_real *in[API_MAX_IN];
        const double *din[API_MAX_IN];
        slopesim_real *out[API_MAX_OUT];
        stat *s = k < REF_N_LIMITS ? lim[f_i][aux] : wide[f_i][aux];
        int i, e, st;
        for (i = 0; i < f->n_in; ++i) {
          din[i] = ref_input(f->in_name[i]) + (long)k * f->in_width[i];
          for (e = 0; e < f->in_width[i]; ++e) in_buf[i][e] = (slopesim_real)din[i][e];
          in[i] = in_buf[i];
        }
        for (j = 0; j < f->n_out; ++j) out[j] = out_buf[j];
        st = f->call(in, out, aux);
        if (st != SLOPESIM_OK) {
          printf("FAIL %s case %d: status %d (%s)\n", fn_label(f, aux), k, st, slopesim_status_string(st));
          ok = 0;
          continue;
        }
        for (j = 0; j < f->n_out; ++j) {
          const double *r = ref_output(f, j, aux) + (long)k * f->out_width[j];
          double err = rel_err(out[j], r, f->out_width[j], natural_scale(f, j, din));
          record(&s[j], err, f->kind == API_IK ? err * fabs(sin(r[1])) : err, k);
        }
      }
    }
  }
  return ok;
}

/* 3. the online gravity identification (slopesim_rls.c: its state is slopesim_rls_real, float here
 * unless -DSLOPESIM_RLS_REAL=double; its inputs and the regressor are float): RLS_N noisy holds on a
 * slope, the float estimate against the double build's on the unrounded inputs, relative to the
 * largest |beta|. */
#define RLS_N 3000
/* measured (gcc 12, x86-64, -O2): float state 4.3e-7 (lambda 1), 2.5e-7 (lambda 0.99); double state
 * 4.5e-8, 4.4e-8 */
#define RLS_BOUND (sizeof(slopesim_rls_real) == sizeof(double) ? 2e-7 : 1.2e-6)
static int rls_accuracy(double worst[2]) {
  static double q[RLS_N * 3], gs[RLS_N * 3], tau[RLS_N * 3];
  static const double sd[3] = {40.0, 20.0, 4.0}, lambdas[2] = {1.0, 0.99};
  double p[SLOPESIM_NP], G[3], bd[SLOPESIM_NBASE_G];
  uint64_t seed = SWEEP_SEED + 2;
  long k;
  int i, l;
  memcpy(p, ref_in_p, sizeof p); /* E20, with bent links */
  p[SLOPESIM_P_CN1] = 0.12, p[SLOPESIM_P_CN2] = -0.04, p[SLOPESIM_P_CN3] = 0.05;
  for (k = 0; k < RLS_N; ++k) {
    static const double lim_deg[3][2] = {{-20.0, 60.0}, {-100.0, 50.0}, {-120.0, 60.0}};
    const double a = 12 * PI / 180, r = -7 * PI / 180, sw = uniform(&seed, -PI / 2, PI / 2);
    /* g^S = R_z(sw)' R_B^W' (0, 0, -g), R_B^W = R_y(-a) R_x(r): the double formula */
    const double gb[3] = {9.81 * sin(a), -9.81 * cos(a) * sin(r), -9.81 * cos(a) * cos(r)};
    gs[3 * k] = cos(sw) * gb[0] + sin(sw) * gb[1];
    gs[3 * k + 1] = -sin(sw) * gb[0] + cos(sw) * gb[1];
    gs[3 * k + 2] = gb[2];
    for (i = 0; i < 3; ++i) q[3 * k + i] = uniform(&seed, lim_deg[i][0], lim_deg[i][1]) * (PI / 180.0);
    if (dbl_gravity_torque(q + 3 * k, p, gs + 3 * k, G) != SLOPESIM_OK) return 0;
    for (i = 0; i < 3; ++i) { /* Box-Muller noise */
      double u = uniform(&seed, 1e-300, 1.0), v = uniform(&seed, 0.0, 1.0);
      tau[3 * k + i] = G[i] + sd[i] * sqrt(-2.0 * log(u)) * cos(2.0 * PI * v);
    }
  }
  for (l = 0; l < 2; ++l) {
    struct slopesim_gravity_rls st;
    slopesim_real P0[SLOPESIM_NBASE_G], sdf[3];
    double scale = 0, e = 0;
    for (i = 0; i < SLOPESIM_NBASE_G; ++i) P0[i] = (slopesim_real)1e6;
    for (i = 0; i < 3; ++i) sdf[i] = (slopesim_real)sd[i];
    if (slopesim_gravity_rls_init(&st, NULL, P0, (slopesim_real)lambdas[l]) != SLOPESIM_OK) return 0;
    for (k = 0; k < RLS_N; ++k) {
      slopesim_real qf[3], gf[3], tf[3];
      for (i = 0; i < 3; ++i) {
        qf[i] = (slopesim_real)q[3 * k + i];
        gf[i] = (slopesim_real)gs[3 * k + i];
        tf[i] = (slopesim_real)tau[3 * k + i];
      }
      if (slopesim_gravity_rls_update(&st, qf, gf, tf, sdf) != SLOPESIM_OK) return 0;
    }
    /* the double build: lambda rounded to float as the float state holds it */
    if (dbl_rls(RLS_N, q, gs, tau, sd, st.lambda, bd) != SLOPESIM_OK) return 0;
    for (i = 0; i < SLOPESIM_NBASE_G; ++i) {
      scale = fmax(scale, fabs(bd[i]));
      e = fmax(e, fabs(st.beta[i] - bd[i]));
    }
    worst[l] = e / scale;
  }
  return 1;
}

int main(int argc, char **argv) {
  static stat sw_e20[API_N_FN][2][API_MAX_OUT], sw_rand[API_N_FN][2][API_MAX_OUT];
  static stat lim[API_N_FN][2][API_MAX_OUT], wide[API_N_FN][2][API_MAX_OUT];
  long n = argc > 1 ? atol(argv[1]) : SWEEP_N;
  int f_i, j, aux, failed = 0;
  printf("float_accuracy: single-precision library (slopesim_real_size() = %d) vs the double build (%d)\n",
         slopesim_real_size(), dbl_real_size());
  if (slopesim_real_size() != 4 || dbl_real_size() != 8) {
    printf("FAIL: the libraries are not the float and the double build\n");
    return 1;
  }
  if (n < 1) n = SWEEP_N;
  failed |= !sweep(n, SWEEP_SEED, 1, sw_e20);
  failed |= !sweep(n, SWEEP_SEED + 1, 0, sw_rand);
  failed |= !vectors(lim, wide);
  printf("  max norm-wise relative error of the float build (phi_tool against |q1| + |q2| + |q3|,\n"
         "  V against sum m_k |g_s| |p_ck|; IK times |sin q2|):\n"
         "    E20, random p: %ld random states within the joint limits each, vs the double build\n"
         "    limits, wide:  the %d + %d cases of reference_vectors.h, vs their CasADi/Python references\n",
         n, REF_N_LIMITS, REF_N - REF_N_LIMITS);
  printf("  %-29s %-8s %9s %8s %9s %9s %8s %9s %8s\n", "function", "output", "E20", "bound", "random p", "limits",
         "bound", "wide", "bound");
  for (f_i = 0; f_i < API_N_FN; ++f_i) {
    const api_fn *f = &api_table[f_i];
    for (aux = 0; aux < (f->kind == API_IK ? 2 : 1); ++aux) {
      for (j = 0; j < f->n_out; ++j) {
        const stat *se = &sw_e20[f_i][aux][j], *sr = &sw_rand[f_i][aux][j];
        const stat *li = &lim[f_i][aux][j], *wi = &wide[f_i][aux][j];
        int b = bound_index(fn_label(f, aux), f->out_name[j]);
        int bad = se->worst_scaled > bounds[b].e20 || sr->worst_scaled > bounds[b].rand ||
                  li->worst_scaled > bounds[b].rand || wi->worst_scaled > bounds[b].wide;
        printf("  %-29s %-8s %9.3g %8.2g %9.3g %9.3g %8.2g %9.3g %8.2g  %s", fn_label(f, aux), f->out_name[j],
               se->worst_scaled, bounds[b].e20, sr->worst_scaled, li->worst_scaled, bounds[b].rand, wi->worst_scaled,
               bounds[b].wide, bad ? "FAIL" : "ok");
        if (bad) printf(" (worst: samples %ld, %ld; cases %ld, %ld)", se->at, sr->at, li->at, wi->at);
        if (f->kind == API_IK) printf("  [raw %.3g, %.3g, %.3g, %.3g]", se->worst, sr->worst, li->worst, wi->worst);
        printf("\n");
        failed |= bad;
      }
    }
  }
  printf("  float IK: %ld of %ld calls near the stretched/folded posture (max |q2| or |pi - q2| %.2g rad)\n"
         "  found the target rounded to float just out of reach (E_UNREACHABLE; accepted there)\n",
         ik_unreachable, 4 * n, ik_unreachable_max_q2);
  {
    double rls_err[2] = {INFINITY, INFINITY};
    int ok = rls_accuracy(rls_err);
    int bad = !ok || !(rls_err[0] <= RLS_BOUND) || !(rls_err[1] <= RLS_BOUND);
    printf("  gravity RLS, %d noisy holds, float vs double estimate: %.3g (lambda 1), %.3g (lambda 0.99), "
           "bound %.2g  %s\n", RLS_N, rls_err[0], rls_err[1], RLS_BOUND, bad ? "FAIL" : "ok");
    failed |= bad;
  }
  printf("float_accuracy: %s (2 x %ld + %d states; per-output bounds)\n", failed ? "FAILED" : "ok", n, REF_N);
  return failed;
}

/* ================================================================ the double build
 * Everything below sees the renames of double_api.h: slopesim_* is the double build. */
#include "double_api.h"

static int dbl_real_size(void) { return slopesim_real_size(); }

static int dbl_gravity_torque(const double *q, const double *p, const double *g_s, double *G) {
  return slopesim_gravity_torque(q, p, g_s, G);
}

static int dbl_rls(long n, const double *q, const double *g_s, const double *tau, const double *sd, double lambda,
                   double beta[SLOPESIM_NBASE_G]) {
  struct slopesim_gravity_rls st;
  double P0[SLOPESIM_NBASE_G];
  long k;
  int i, r;
  for (i = 0; i < SLOPESIM_NBASE_G; ++i) P0[i] = 1e6;
  if ((r = slopesim_gravity_rls_init(&st, NULL, P0, lambda)) != SLOPESIM_OK) return r;
  for (k = 0; k < n; ++k)
    if ((r = slopesim_gravity_rls_update(&st, q + 3 * k, g_s + 3 * k, tau + 3 * k, sd)) != SLOPESIM_OK) return r;
  memcpy(beta, st.beta, sizeof st.beta);
  return SLOPESIM_OK;
}

static int dbl_call(const api_fn *f, const double *const *i, double *const *o, int aux) {
  const char *n = f->name;
  if (!strcmp(n, "gravity_torque")) return slopesim_gravity_torque(i[0], i[1], i[2], o[0]);
  if (!strcmp(n, "inertia_matrix")) return slopesim_inertia_matrix(i[0], i[1], o[0]);
  if (!strcmp(n, "coriolis_vector")) return slopesim_coriolis_vector(i[0], i[1], i[2], o[0]);
  if (!strcmp(n, "coriolis_matrix")) return slopesim_coriolis_matrix(i[0], i[1], i[2], o[0]);
  if (!strcmp(n, "all_terms")) return slopesim_all_terms(i[0], i[1], i[2], i[3], o[0], o[1], o[2]);
  if (!strcmp(n, "forward_dynamics")) return slopesim_forward_dynamics(i[0], i[1], i[2], i[3], i[4], o[0]);
  if (!strcmp(n, "com_kinematics")) return slopesim_com_kinematics(i[0], i[1], o[0], o[1], o[2], o[3]);
  if (!strcmp(n, "tool_kinematics")) return slopesim_tool_kinematics(i[0], i[1], o[0], o[1], o[2]);
  if (!strcmp(n, "kinetic_energy")) return slopesim_kinetic_energy(i[0], i[1], i[2], o[0]);
  if (!strcmp(n, "potential_energy")) return slopesim_potential_energy(i[0], i[1], i[2], o[0]);
  if (!strcmp(n, "gravity_swing_from_rotation")) return slopesim_gravity_swing_from_rotation(i[0], *i[1], *i[2], o[0]);
  if (!strcmp(n, "gravity_swing_from_pitch_roll"))
    return slopesim_gravity_swing_from_pitch_roll(*i[0], *i[1], *i[2], *i[3], o[0]);
  if (!strcmp(n, "regressor")) return slopesim_regressor(i[0], i[1], i[2], i[3], i[4], o[0]);
  if (!strcmp(n, "base_regressor")) return slopesim_base_regressor(i[0], i[1], i[2], i[3], i[4], o[0]);
  if (!strcmp(n, "gravity_regressor")) return slopesim_gravity_regressor(i[0], i[1], o[0]);
  if (!strcmp(n, "energy_regressor")) return slopesim_energy_regressor(i[0], i[1], i[2], i[3], o[0], o[1]);
  if (!strcmp(n, "inertial_parameters")) return slopesim_inertial_parameters(i[0], o[0], o[1]);
  if (!strcmp(n, "gravity_update")) return slopesim_gravity_update(i[0], i[1], *i[2], *i[3], *i[4], *i[5], o[0], o[1]);
  if (!strcmp(n, "inverse_kinematics")) return slopesim_inverse_kinematics(i[0], *i[1], i[2], aux, o[0]);
  if (!strcmp(n, "swing_gravity_torque")) return slopesim_swing_gravity_torque(i[0], i[1], i[2], i[3], o[0]);
  if (!strcmp(n, "swing_inertia_matrix")) return slopesim_swing_inertia_matrix(i[0], i[1], i[2], o[0]);
  if (!strcmp(n, "swing_coriolis_vector")) return slopesim_swing_coriolis_vector(i[0], i[1], i[2], i[3], o[0]);
  if (!strcmp(n, "swing_all_terms")) return slopesim_swing_all_terms(i[0], i[1], i[2], i[3], i[4], o[0], o[1], o[2]);
  if (!strcmp(n, "swing_forward_dynamics"))
    return slopesim_swing_forward_dynamics(i[0], i[1], i[2], i[3], i[4], i[5], o[0]);
  if (!strcmp(n, "swing_base_terms"))
    return slopesim_swing_base_terms(i[0], i[1], i[2], i[3], i[4], i[5], i[6], o[0]);
  if (!strcmp(n, "swing_com_kinematics")) return slopesim_swing_com_kinematics(i[0], i[1], i[2], o[0], o[1]);
  if (!strcmp(n, "swing_tool_kinematics")) return slopesim_swing_tool_kinematics(i[0], i[1], o[0], o[1]);
  if (!strcmp(n, "base_terms")) return slopesim_base_terms(i[0], i[1], i[2], i[3], *i[4], i[5], i[6], i[7], o[0]);
  printf("FAIL: no double dispatch for %s (add it to dbl_call)\n", n);
  exit(1);
}
