/* api_table.h -- every public function of slopesim/csrc/api/slopesim.h behind one
 * uniform calling convention, and what its contract says a call must return.
 * Shared by test_api.c, fuzz_api.c and float_accuracy.c (header-only, static).
 *
 * A thunk takes its inputs as an array of pointers (a by-value scalar such as
 * pitch is passed as a pointer to it) and its outputs as an array of pointers;
 * a batch thunk also takes one stride per input.  `aux` is the IK branch (the
 * only int argument of the API); other thunks ignore it.
 *
 * Input names are those of slopesim.h, except the swing model's (slopesim_swing_*) q, qd and tau
 * of width 4, named q4, qd4 and tau4 here: the reference vectors and the input draws of the
 * tests look inputs up by name.  The swing parameter vector ps has its own kind (ARG_SWING), so
 * the fuzzer draws valid and invalid ones and the contract model checks its range.
 *
 * Status precedence, read from slopesim/csrc/api/ss_core.h and slopesim_api.c:
 *   generated wrappers (slopesim_<name>):
 *       E_NULL (any pointer) > E_NONFINITE (any input, p and ps included) > E_PARAM
 *       (p: m, L > 0, I >= 0; ps: ia, it, m0, I0 >= 0, ss_swing_ranges_ok) > {OK, E_RESULT}
 *   slopesim_gravity_update: as the generated wrappers (g_s may be NULL)
 *   slopesim_inverse_kinematics:
 *       E_NULL (q: nothing written; x_tool, p: q NaN) > E_ARG (branch)
 *       > E_NONFINITE (x_tool, phi, p) > E_PARAM > {OK, E_UNREACHABLE, E_RESULT}
 *   *_batch:
 *       E_ARG (n < 0 or n * width overflowing a long: nothing written; any stride
 *       < 0 or (n - 1) * stride overflowing) > OK if n == 0 > E_NULL (any pointer)
 *       > the first non-OK status of the samples, each computed as one call;
 *       rejected as a whole (E_ARG with n >= 0, E_NULL): every non-NULL output
 *       is NaN over all n samples
 *   slopesim_check_params: E_NULL > E_NONFINITE > E_PARAM > OK
 */
#ifndef SLOPESIM_TEST_API_TABLE_H
#define SLOPESIM_TEST_API_TABLE_H

#include <limits.h>
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "slopesim.h"

#define API_MAX_IN 8
#define API_MAX_OUT 4
#define API_MAX_WIDTH SLOPESIM_NP                       /* the widest input: p */
#define API_MAX_OUT_WIDTH (3 * 4 * SLOPESIM_NQ4)        /* the widest output: the swing CoM Jacobians J_c, 3x16 */
typedef char api_max_out_width_ok[(API_MAX_OUT_WIDTH >= SLOPESIM_NQ * SLOPESIM_NPI) ? 1 : -1];
typedef char api_max_width_ok[(API_MAX_WIDTH >= SLOPESIM_NPS) ? 1 : -1];

enum api_arg_kind {
  ARG_ARRAY = 0,   /* const slopesim_real x[width] */
  ARG_PARAMS = 1,  /* the parameter vector p[SLOPESIM_NP] */
  ARG_SCALAR = 2,  /* slopesim_real passed by value (a pointer in the batch form) */
  ARG_SWING = 3    /* the swing parameter vector ps[SLOPESIM_NPS] */
};

enum api_kind {
  API_GENERATED = 0,       /* a generated wrapper: slopesim_<name> */
  API_GRAVITY_UPDATE = 1,  /* slopesim_gravity_update */
  API_IK = 2               /* slopesim_inverse_kinematics (aux = branch) */
};

typedef int (*api_call_fn)(const slopesim_real *const *in, slopesim_real *const *out, int aux);
typedef int (*api_batch_fn)(long n, const slopesim_real *const *in, const long *stride,
                            slopesim_real *const *out);

typedef struct {
  const char *name;   /* C name without the slopesim_ prefix */
  int kind;           /* enum api_kind */
  int n_in;
  const char *in_name[API_MAX_IN];
  int in_width[API_MAX_IN];
  int in_kind[API_MAX_IN];
  int n_out;
  const char *out_name[API_MAX_OUT];
  int out_width[API_MAX_OUT];
  int out_optional[API_MAX_OUT];  /* may be NULL without an error */
  api_call_fn call;
  api_batch_fn batch;             /* NULL: no batch form */
  int simd;                       /* 1: the batch has SIMD kernels (ss_fn simd_id >= 0, x86-64 double
                                   * builds); 0: it runs the scalar kernels, bitwise the one-state call */
} api_fn;

/* ------------------------------------------------------------ the thunks */
#define API_UNUSED(x) (void)(x)

static int t_gravity_torque(const slopesim_real *const *i, slopesim_real *const *o, int aux) {
  API_UNUSED(aux);
  return slopesim_gravity_torque(i[0], i[1], i[2], o[0]);
}
static int b_gravity_torque(long n, const slopesim_real *const *i, const long *s, slopesim_real *const *o) {
  return slopesim_gravity_torque_batch(n, i[0], s[0], i[1], s[1], i[2], s[2], o[0]);
}
static int t_inertia_matrix(const slopesim_real *const *i, slopesim_real *const *o, int aux) {
  API_UNUSED(aux);
  return slopesim_inertia_matrix(i[0], i[1], o[0]);
}
static int b_inertia_matrix(long n, const slopesim_real *const *i, const long *s, slopesim_real *const *o) {
  return slopesim_inertia_matrix_batch(n, i[0], s[0], i[1], s[1], o[0]);
}
static int t_coriolis_vector(const slopesim_real *const *i, slopesim_real *const *o, int aux) {
  API_UNUSED(aux);
  return slopesim_coriolis_vector(i[0], i[1], i[2], o[0]);
}
static int b_coriolis_vector(long n, const slopesim_real *const *i, const long *s, slopesim_real *const *o) {
  return slopesim_coriolis_vector_batch(n, i[0], s[0], i[1], s[1], i[2], s[2], o[0]);
}
static int t_coriolis_matrix(const slopesim_real *const *i, slopesim_real *const *o, int aux) {
  API_UNUSED(aux);
  return slopesim_coriolis_matrix(i[0], i[1], i[2], o[0]);
}
static int b_coriolis_matrix(long n, const slopesim_real *const *i, const long *s, slopesim_real *const *o) {
  return slopesim_coriolis_matrix_batch(n, i[0], s[0], i[1], s[1], i[2], s[2], o[0]);
}
static int t_all_terms(const slopesim_real *const *i, slopesim_real *const *o, int aux) {
  API_UNUSED(aux);
  return slopesim_all_terms(i[0], i[1], i[2], i[3], o[0], o[1], o[2]);
}
static int b_all_terms(long n, const slopesim_real *const *i, const long *s, slopesim_real *const *o) {
  return slopesim_all_terms_batch(n, i[0], s[0], i[1], s[1], i[2], s[2], i[3], s[3], o[0], o[1], o[2]);
}
static int t_forward_dynamics(const slopesim_real *const *i, slopesim_real *const *o, int aux) {
  API_UNUSED(aux);
  return slopesim_forward_dynamics(i[0], i[1], i[2], i[3], i[4], o[0]);
}
static int b_forward_dynamics(long n, const slopesim_real *const *i, const long *s, slopesim_real *const *o) {
  return slopesim_forward_dynamics_batch(n, i[0], s[0], i[1], s[1], i[2], s[2], i[3], s[3], i[4], s[4], o[0]);
}
static int t_com_kinematics(const slopesim_real *const *i, slopesim_real *const *o, int aux) {
  API_UNUSED(aux);
  return slopesim_com_kinematics(i[0], i[1], o[0], o[1], o[2], o[3]);
}
static int b_com_kinematics(long n, const slopesim_real *const *i, const long *s, slopesim_real *const *o) {
  return slopesim_com_kinematics_batch(n, i[0], s[0], i[1], s[1], o[0], o[1], o[2], o[3]);
}
static int t_tool_kinematics(const slopesim_real *const *i, slopesim_real *const *o, int aux) {
  API_UNUSED(aux);
  return slopesim_tool_kinematics(i[0], i[1], o[0], o[1], o[2]);
}
static int b_tool_kinematics(long n, const slopesim_real *const *i, const long *s, slopesim_real *const *o) {
  return slopesim_tool_kinematics_batch(n, i[0], s[0], i[1], s[1], o[0], o[1], o[2]);
}
static int t_kinetic_energy(const slopesim_real *const *i, slopesim_real *const *o, int aux) {
  API_UNUSED(aux);
  return slopesim_kinetic_energy(i[0], i[1], i[2], o[0]);
}
static int b_kinetic_energy(long n, const slopesim_real *const *i, const long *s, slopesim_real *const *o) {
  return slopesim_kinetic_energy_batch(n, i[0], s[0], i[1], s[1], i[2], s[2], o[0]);
}
static int t_potential_energy(const slopesim_real *const *i, slopesim_real *const *o, int aux) {
  API_UNUSED(aux);
  return slopesim_potential_energy(i[0], i[1], i[2], o[0]);
}
static int b_potential_energy(long n, const slopesim_real *const *i, const long *s, slopesim_real *const *o) {
  return slopesim_potential_energy_batch(n, i[0], s[0], i[1], s[1], i[2], s[2], o[0]);
}
static int t_gravity_swing_from_rotation(const slopesim_real *const *i, slopesim_real *const *o, int aux) {
  API_UNUSED(aux);
  return slopesim_gravity_swing_from_rotation(i[0], *i[1], *i[2], o[0]);
}
static int b_gravity_swing_from_rotation(long n, const slopesim_real *const *i, const long *s,
                                         slopesim_real *const *o) {
  return slopesim_gravity_swing_from_rotation_batch(n, i[0], s[0], i[1], s[1], i[2], s[2], o[0]);
}
static int t_gravity_swing_from_pitch_roll(const slopesim_real *const *i, slopesim_real *const *o, int aux) {
  API_UNUSED(aux);
  return slopesim_gravity_swing_from_pitch_roll(*i[0], *i[1], *i[2], *i[3], o[0]);
}
static int b_gravity_swing_from_pitch_roll(long n, const slopesim_real *const *i, const long *s,
                                           slopesim_real *const *o) {
  return slopesim_gravity_swing_from_pitch_roll_batch(n, i[0], s[0], i[1], s[1], i[2], s[2], i[3], s[3], o[0]);
}
static int t_regressor(const slopesim_real *const *i, slopesim_real *const *o, int aux) {
  API_UNUSED(aux);
  return slopesim_regressor(i[0], i[1], i[2], i[3], i[4], o[0]);
}
static int b_regressor(long n, const slopesim_real *const *i, const long *s, slopesim_real *const *o) {
  return slopesim_regressor_batch(n, i[0], s[0], i[1], s[1], i[2], s[2], i[3], s[3], i[4], s[4], o[0]);
}
static int t_base_regressor(const slopesim_real *const *i, slopesim_real *const *o, int aux) {
  API_UNUSED(aux);
  return slopesim_base_regressor(i[0], i[1], i[2], i[3], i[4], o[0]);
}
static int b_base_regressor(long n, const slopesim_real *const *i, const long *s, slopesim_real *const *o) {
  return slopesim_base_regressor_batch(n, i[0], s[0], i[1], s[1], i[2], s[2], i[3], s[3], i[4], s[4], o[0]);
}
static int t_gravity_regressor(const slopesim_real *const *i, slopesim_real *const *o, int aux) {
  API_UNUSED(aux);
  return slopesim_gravity_regressor(i[0], i[1], o[0]);
}
static int b_gravity_regressor(long n, const slopesim_real *const *i, const long *s, slopesim_real *const *o) {
  return slopesim_gravity_regressor_batch(n, i[0], s[0], i[1], s[1], o[0]);
}
static int t_energy_regressor(const slopesim_real *const *i, slopesim_real *const *o, int aux) {
  API_UNUSED(aux);
  return slopesim_energy_regressor(i[0], i[1], i[2], i[3], o[0], o[1]);
}
static int b_energy_regressor(long n, const slopesim_real *const *i, const long *s, slopesim_real *const *o) {
  return slopesim_energy_regressor_batch(n, i[0], s[0], i[1], s[1], i[2], s[2], i[3], s[3], o[0], o[1]);
}
static int t_inertial_parameters(const slopesim_real *const *i, slopesim_real *const *o, int aux) {
  API_UNUSED(aux);
  return slopesim_inertial_parameters(i[0], o[0], o[1]);
}
static int b_inertial_parameters(long n, const slopesim_real *const *i, const long *s, slopesim_real *const *o) {
  return slopesim_inertial_parameters_batch(n, i[0], s[0], o[0], o[1]);
}
/* the swing model and the moving chassis (issue 13): scalar batches (no SIMD twins) */
static int t_swing_gravity_torque(const slopesim_real *const *i, slopesim_real *const *o, int aux) {
  API_UNUSED(aux);
  return slopesim_swing_gravity_torque(i[0], i[1], i[2], i[3], o[0]);
}
static int b_swing_gravity_torque(long n, const slopesim_real *const *i, const long *s, slopesim_real *const *o) {
  return slopesim_swing_gravity_torque_batch(n, i[0], s[0], i[1], s[1], i[2], s[2], i[3], s[3], o[0]);
}
static int t_swing_inertia_matrix(const slopesim_real *const *i, slopesim_real *const *o, int aux) {
  API_UNUSED(aux);
  return slopesim_swing_inertia_matrix(i[0], i[1], i[2], o[0]);
}
static int b_swing_inertia_matrix(long n, const slopesim_real *const *i, const long *s, slopesim_real *const *o) {
  return slopesim_swing_inertia_matrix_batch(n, i[0], s[0], i[1], s[1], i[2], s[2], o[0]);
}
static int t_swing_coriolis_vector(const slopesim_real *const *i, slopesim_real *const *o, int aux) {
  API_UNUSED(aux);
  return slopesim_swing_coriolis_vector(i[0], i[1], i[2], i[3], o[0]);
}
static int b_swing_coriolis_vector(long n, const slopesim_real *const *i, const long *s, slopesim_real *const *o) {
  return slopesim_swing_coriolis_vector_batch(n, i[0], s[0], i[1], s[1], i[2], s[2], i[3], s[3], o[0]);
}
static int t_swing_all_terms(const slopesim_real *const *i, slopesim_real *const *o, int aux) {
  API_UNUSED(aux);
  return slopesim_swing_all_terms(i[0], i[1], i[2], i[3], i[4], o[0], o[1], o[2]);
}
static int b_swing_all_terms(long n, const slopesim_real *const *i, const long *s, slopesim_real *const *o) {
  return slopesim_swing_all_terms_batch(n, i[0], s[0], i[1], s[1], i[2], s[2], i[3], s[3], i[4], s[4], o[0], o[1],
                                        o[2]);
}
static int t_swing_forward_dynamics(const slopesim_real *const *i, slopesim_real *const *o, int aux) {
  API_UNUSED(aux);
  return slopesim_swing_forward_dynamics(i[0], i[1], i[2], i[3], i[4], i[5], o[0]);
}
static int b_swing_forward_dynamics(long n, const slopesim_real *const *i, const long *s, slopesim_real *const *o) {
  return slopesim_swing_forward_dynamics_batch(n, i[0], s[0], i[1], s[1], i[2], s[2], i[3], s[3], i[4], s[4], i[5],
                                               s[5], o[0]);
}
static int t_swing_base_terms(const slopesim_real *const *i, slopesim_real *const *o, int aux) {
  API_UNUSED(aux);
  return slopesim_swing_base_terms(i[0], i[1], i[2], i[3], i[4], i[5], i[6], o[0]);
}
static int b_swing_base_terms(long n, const slopesim_real *const *i, const long *s, slopesim_real *const *o) {
  return slopesim_swing_base_terms_batch(n, i[0], s[0], i[1], s[1], i[2], s[2], i[3], s[3], i[4], s[4], i[5], s[5],
                                         i[6], s[6], o[0]);
}
static int t_swing_com_kinematics(const slopesim_real *const *i, slopesim_real *const *o, int aux) {
  API_UNUSED(aux);
  return slopesim_swing_com_kinematics(i[0], i[1], i[2], o[0], o[1]);
}
static int b_swing_com_kinematics(long n, const slopesim_real *const *i, const long *s, slopesim_real *const *o) {
  return slopesim_swing_com_kinematics_batch(n, i[0], s[0], i[1], s[1], i[2], s[2], o[0], o[1]);
}
static int t_swing_tool_kinematics(const slopesim_real *const *i, slopesim_real *const *o, int aux) {
  API_UNUSED(aux);
  return slopesim_swing_tool_kinematics(i[0], i[1], o[0], o[1]);
}
static int b_swing_tool_kinematics(long n, const slopesim_real *const *i, const long *s, slopesim_real *const *o) {
  return slopesim_swing_tool_kinematics_batch(n, i[0], s[0], i[1], s[1], o[0], o[1]);
}
static int t_base_terms(const slopesim_real *const *i, slopesim_real *const *o, int aux) {
  API_UNUSED(aux);
  return slopesim_base_terms(i[0], i[1], i[2], i[3], *i[4], i[5], i[6], i[7], o[0]);
}
static int b_base_terms(long n, const slopesim_real *const *i, const long *s, slopesim_real *const *o) {
  return slopesim_base_terms_batch(n, i[0], s[0], i[1], s[1], i[2], s[2], i[3], s[3], i[4], s[4], i[5], s[5], i[6],
                                   s[6], i[7], s[7], o[0]);
}
static int t_gravity_update(const slopesim_real *const *i, slopesim_real *const *o, int aux) {
  API_UNUSED(aux);
  return slopesim_gravity_update(i[0], i[1], *i[2], *i[3], *i[4], *i[5], o[0], o[1]);
}
static int t_inverse_kinematics(const slopesim_real *const *i, slopesim_real *const *o, int aux) {
  return slopesim_inverse_kinematics(i[0], *i[1], i[2], aux, o[0]);
}

/* ------------------------------------------------------------ the table */
#define A ARG_ARRAY
#define P ARG_PARAMS
#define S ARG_SCALAR
#define W ARG_SWING
#define NQ SLOPESIM_NQ
#define NQ4 SLOPESIM_NQ4
#define NPS SLOPESIM_NPS
#define NP SLOPESIM_NP
#define NPI SLOPESIM_NPI
#define NBASE SLOPESIM_NBASE
#define NBASE_G SLOPESIM_NBASE_G
static const api_fn api_table[] = {
  {"gravity_torque", API_GENERATED, 3, {"q", "p", "g_s"}, {3, NP, 3}, {A, P, A},
   1, {"G"}, {3}, {0}, t_gravity_torque, b_gravity_torque, 1},
  {"inertia_matrix", API_GENERATED, 2, {"q", "p"}, {3, NP}, {A, P},
   1, {"D"}, {9}, {0}, t_inertia_matrix, b_inertia_matrix, 1},
  {"coriolis_vector", API_GENERATED, 3, {"q", "qd", "p"}, {3, 3, NP}, {A, A, P},
   1, {"h"}, {3}, {0}, t_coriolis_vector, b_coriolis_vector, 1},
  {"coriolis_matrix", API_GENERATED, 3, {"q", "qd", "p"}, {3, 3, NP}, {A, A, P},
   1, {"C"}, {9}, {0}, t_coriolis_matrix, b_coriolis_matrix, 1},
  {"all_terms", API_GENERATED, 4, {"q", "qd", "p", "g_s"}, {3, 3, NP, 3}, {A, A, P, A},
   3, {"D", "h", "G"}, {9, 3, 3}, {0, 0, 0}, t_all_terms, b_all_terms, 1},
  {"forward_dynamics", API_GENERATED, 5, {"q", "qd", "tau", "p", "g_s"}, {3, 3, 3, NP, 3}, {A, A, A, P, A},
   1, {"qdd"}, {3}, {0}, t_forward_dynamics, b_forward_dynamics, 1},
  {"com_kinematics", API_GENERATED, 2, {"q", "p"}, {3, NP}, {A, P},
   4, {"p_c", "J_c1", "J_c2", "J_c3"}, {9, 9, 9, 9}, {0, 0, 0, 0}, t_com_kinematics, b_com_kinematics, 1},
  {"tool_kinematics", API_GENERATED, 2, {"q", "p"}, {3, NP}, {A, P},
   3, {"x_tool", "J_tool", "phi_tool"}, {2, 6, 1}, {0, 0, 0}, t_tool_kinematics, b_tool_kinematics, 1},
  {"kinetic_energy", API_GENERATED, 3, {"q", "qd", "p"}, {3, 3, NP}, {A, A, P},
   1, {"T"}, {1}, {0}, t_kinetic_energy, b_kinetic_energy, 1},
  {"potential_energy", API_GENERATED, 3, {"q", "p", "g_s"}, {3, NP, 3}, {A, P, A},
   1, {"V"}, {1}, {0}, t_potential_energy, b_potential_energy, 1},
  {"gravity_swing_from_rotation", API_GENERATED, 3, {"R_bw", "swing", "g"}, {9, 1, 1}, {A, S, S},
   1, {"g_s"}, {3}, {0}, t_gravity_swing_from_rotation, b_gravity_swing_from_rotation, 1},
  {"gravity_swing_from_pitch_roll", API_GENERATED, 4, {"pitch", "roll", "swing", "g"}, {1, 1, 1, 1},
   {S, S, S, S}, 1, {"g_s"}, {3}, {0}, t_gravity_swing_from_pitch_roll, b_gravity_swing_from_pitch_roll, 1},
  /* the identification functions: scalar batches (no SIMD twins) */
  {"regressor", API_GENERATED, 5, {"q", "qd", "qdd", "p", "g_s"}, {3, 3, 3, NP, 3}, {A, A, A, P, A},
   1, {"Y"}, {NQ * NPI}, {0}, t_regressor, b_regressor, 0},
  {"base_regressor", API_GENERATED, 5, {"q", "qd", "qdd", "p", "g_s"}, {3, 3, 3, NP, 3}, {A, A, A, P, A},
   1, {"Y_b"}, {NQ * NBASE}, {0}, t_base_regressor, b_base_regressor, 0},
  {"gravity_regressor", API_GENERATED, 2, {"q", "g_s"}, {3, 3}, {A, A},
   1, {"Y_G"}, {NQ * NBASE_G}, {0}, t_gravity_regressor, b_gravity_regressor, 0},
  {"energy_regressor", API_GENERATED, 4, {"q", "qd", "p", "g_s"}, {3, 3, NP, 3}, {A, A, P, A},
   2, {"Y_T", "Y_V"}, {NPI, NPI}, {0, 0}, t_energy_regressor, b_energy_regressor, 0},
  {"inertial_parameters", API_GENERATED, 1, {"p"}, {NP}, {P},
   2, {"pi", "beta"}, {NPI, NBASE}, {0, 0}, t_inertial_parameters, b_inertial_parameters, 0},
  /* the swing model and the moving chassis: scalar batches (no SIMD twins) */
  {"swing_gravity_torque", API_GENERATED, 4, {"q4", "p", "ps", "g_b"}, {NQ4, NP, NPS, 3}, {A, P, W, A},
   1, {"G"}, {NQ4}, {0}, t_swing_gravity_torque, b_swing_gravity_torque, 0},
  {"swing_inertia_matrix", API_GENERATED, 3, {"q4", "p", "ps"}, {NQ4, NP, NPS}, {A, P, W},
   1, {"D"}, {NQ4 * NQ4}, {0}, t_swing_inertia_matrix, b_swing_inertia_matrix, 0},
  {"swing_coriolis_vector", API_GENERATED, 4, {"q4", "qd4", "p", "ps"}, {NQ4, NQ4, NP, NPS}, {A, A, P, W},
   1, {"h"}, {NQ4}, {0}, t_swing_coriolis_vector, b_swing_coriolis_vector, 0},
  {"swing_all_terms", API_GENERATED, 5, {"q4", "qd4", "p", "ps", "g_b"}, {NQ4, NQ4, NP, NPS, 3}, {A, A, P, W, A},
   3, {"D", "h", "G"}, {NQ4 * NQ4, NQ4, NQ4}, {0, 0, 0}, t_swing_all_terms, b_swing_all_terms, 0},
  {"swing_forward_dynamics", API_GENERATED, 6, {"q4", "qd4", "tau4", "p", "ps", "g_b"}, {NQ4, NQ4, NQ4, NP, NPS, 3},
   {A, A, A, P, W, A}, 1, {"qdd"}, {NQ4}, {0}, t_swing_forward_dynamics, b_swing_forward_dynamics, 0},
  {"swing_base_terms", API_GENERATED, 7, {"q4", "qd4", "p", "ps", "omega_b", "alpha_b", "a_b"},
   {NQ4, NQ4, NP, NPS, 3, 3, 3}, {A, A, P, W, A, A, A},
   1, {"tau_base"}, {NQ4}, {0}, t_swing_base_terms, b_swing_base_terms, 0},
  {"swing_com_kinematics", API_GENERATED, 3, {"q4", "p", "ps"}, {NQ4, NP, NPS}, {A, P, W},
   2, {"p_c", "J_c"}, {3 * NQ4, 3 * 4 * NQ4}, {0, 0}, t_swing_com_kinematics, b_swing_com_kinematics, 0},
  {"swing_tool_kinematics", API_GENERATED, 2, {"q4", "p"}, {NQ4, NP}, {A, P},
   2, {"x_tool", "J_tool"}, {3, 3 * NQ4}, {0, 0}, t_swing_tool_kinematics, b_swing_tool_kinematics, 0},
  {"base_terms", API_GENERATED, 8, {"q", "qd", "p", "ps", "swing", "omega_b", "alpha_b", "a_b"},
   {NQ, NQ, NP, NPS, 1, 3, 3, 3}, {A, A, P, W, S, A, A, A},
   1, {"tau_base"}, {NQ}, {0}, t_base_terms, b_base_terms, 0},
  {"gravity_update", API_GRAVITY_UPDATE, 6, {"q", "p", "pitch", "roll", "swing", "g"}, {3, NP, 1, 1, 1, 1},
   {A, P, S, S, S, S}, 2, {"G", "g_s"}, {3, 3}, {0, 1}, t_gravity_update, NULL, 0},
  {"inverse_kinematics", API_IK, 3, {"x_tool", "phi_tool", "p"}, {2, 1, NP}, {A, S, P},
   1, {"q"}, {3}, {0}, t_inverse_kinematics, NULL, 0},
};
#undef A
#undef P
#undef S
#undef W
#undef NQ
#undef NQ4
#undef NPS
#undef NP
#undef NPI
#undef NBASE
#undef NBASE_G
#define API_N_FN ((int)(sizeof api_table / sizeof api_table[0]))

/* ------------------------------------------------------------ the contract */
#if defined(__GNUC__)
#define API_MAYBE_UNUSED __attribute__((unused))
#else
#define API_MAYBE_UNUSED
#endif
#define API_BIT(status) (1u << (unsigned)(status))
#define API_N_STATUS 7   /* SLOPESIM_OK .. SLOPESIM_E_ARG */

API_MAYBE_UNUSED static int api_all_finite(const slopesim_real *x, int n) {
  int i;
  for (i = 0; i < n; ++i)
    if (!isfinite(x[i])) return 0;
  return 1;
}

API_MAYBE_UNUSED static int api_all_nan(const slopesim_real *x, int n) {
  int i;
  for (i = 0; i < n; ++i)
    if (!isnan(x[i])) return 0;
  return 1;
}

/* What slopesim_check_params must return for p (NULL allowed). */
API_MAYBE_UNUSED static int api_param_status(const slopesim_real *p) {
  int k;
  if (!p) return SLOPESIM_E_NULL;
  if (!api_all_finite(p, SLOPESIM_NP)) return SLOPESIM_E_NONFINITE;
  for (k = 0; k < 3; ++k) {
    if (!(p[SLOPESIM_P_M1 + k] > 0) || !(p[SLOPESIM_P_L1 + k] > 0) || !(p[SLOPESIM_P_I1 + k] >= 0))
      return SLOPESIM_E_PARAM;
  }
  return SLOPESIM_OK;
}

/* The range check of a finite swing parameter vector ps (ss_core.h ss_swing_ranges_ok):
 * SLOPESIM_OK or SLOPESIM_E_PARAM; x0 and z0 (the swing body's CoM) are any finite value. */
API_MAYBE_UNUSED static int api_swing_param_status(const slopesim_real *ps) {
  static const int nonneg[] = {SLOPESIM_PS_IA1, SLOPESIM_PS_IA2, SLOPESIM_PS_IA3, SLOPESIM_PS_IT1,
                               SLOPESIM_PS_IT2, SLOPESIM_PS_IT3, SLOPESIM_PS_M0, SLOPESIM_PS_I0};
  size_t k;
  for (k = 0; k < sizeof nonneg / sizeof nonneg[0]; ++k)
    if (!(ps[nonneg[k]] >= 0)) return SLOPESIM_E_PARAM;
  return SLOPESIM_OK;
}

/* Bit mask of the statuses the contract allows for one call of f. */
API_MAYBE_UNUSED static unsigned api_allowed(const api_fn *f, const slopesim_real *const *in, slopesim_real *const *out, int aux) {
  int i, null_ptr = 0, nonfinite = 0, pst = SLOPESIM_OK;
  const slopesim_real *p = NULL, *ps = NULL;
  for (i = 0; i < f->n_out; ++i)
    if (!out[i] && !f->out_optional[i]) null_ptr = 1;
  for (i = 0; i < f->n_in; ++i) {
    if (f->in_kind[i] == ARG_PARAMS) p = in[i];
    if (f->in_kind[i] == ARG_SWING) ps = in[i];
    if (!in[i]) {
      null_ptr = 1;
      continue;
    }
    if (f->in_kind[i] != ARG_PARAMS && !api_all_finite(in[i], f->in_width[i])) nonfinite = 1;
  }
  if (f->kind == API_IK && !out[0]) return API_BIT(SLOPESIM_E_NULL);
  if (null_ptr) return API_BIT(SLOPESIM_E_NULL);
  if (f->kind == API_IK && aux != SLOPESIM_BRANCH_UP && aux != SLOPESIM_BRANCH_DOWN)
    return API_BIT(SLOPESIM_E_ARG);
  if (nonfinite) return API_BIT(SLOPESIM_E_NONFINITE);
  if (p) {
    pst = api_param_status(p);
    if (pst) return API_BIT(pst);
  }
  if (ps && api_swing_param_status(ps)) return API_BIT(SLOPESIM_E_PARAM);   /* (finite: checked above) */
  if (f->kind == API_IK)
    return API_BIT(SLOPESIM_OK) | API_BIT(SLOPESIM_E_UNREACHABLE) | API_BIT(SLOPESIM_E_RESULT);
  return API_BIT(SLOPESIM_OK) | API_BIT(SLOPESIM_E_RESULT);
}

/* What a batch call must return before looking at the samples:
 * E_ARG, OK (n == 0), E_NULL, or -1 (the samples decide). */
API_MAYBE_UNUSED static int api_batch_precheck(const api_fn *f, long n, const slopesim_real *const *in, const long *stride,
                              slopesim_real *const *out) {
  int i, maxw = 1;
  for (i = 0; i < f->n_in; ++i)
    if (f->in_width[i] > maxw) maxw = f->in_width[i];
  for (i = 0; i < f->n_out; ++i)
    if (f->out_width[i] > maxw) maxw = f->out_width[i];
  if (n < 0 || n > LONG_MAX / maxw) return SLOPESIM_E_ARG;
  for (i = 0; i < f->n_in; ++i)
    if (stride[i] < 0 || (stride[i] > 0 && n - 1 > LONG_MAX / stride[i])) return SLOPESIM_E_ARG;
  if (n == 0) return SLOPESIM_OK;
  for (i = 0; i < f->n_in; ++i)
    if (!in[i]) return SLOPESIM_E_NULL;
  for (i = 0; i < f->n_out; ++i)
    if (!out[i]) return SLOPESIM_E_NULL;
  return -1;
}

API_MAYBE_UNUSED static int api_valid_status(int st) { return st >= SLOPESIM_OK && st <= SLOPESIM_E_ARG; }

/* A batch sample b against the one-state call s of the same inputs: bitwise (or both NaN)
 * where the batch runs the scalar kernels; on a SIMD path (slopesim_simd_path(), double
 * builds on x86-64), whose sin/cos differ from libm's by up to 1 ulp, the same NaN pattern
 * and |b - s| <= rel_tol * max |s| over the output.  tests/c/simd_accuracy.c measures the
 * SIMD error over 1e6 states per function; the callers use loose tolerances that catch a
 * wrong lane, sample or output, not a rounding difference. */
/* 1 if every input of sample k is a number the SIMD kernels take (0 or 2^-64 <= |x| <= 2^64,
 * ss_core.h ss_ordinary): the samples whose batch values must agree with the one-state call. */
API_MAYBE_UNUSED static int api_sample_ordinary(const api_fn *f, const slopesim_real *const *in, long k,
                                                const long *stride) {
  int i, e;
  for (i = 0; i < f->n_in; ++i) {
    if (!in[i]) return 0;
    for (e = 0; e < f->in_width[i]; ++e) {
      const double a = fabs((double)in[i][k * stride[i] + e]);
      if (!(a == 0 || (a >= 0x1p-64 && a <= 0x1p64))) return 0;
    }
  }
  return 1;
}

API_MAYBE_UNUSED static int api_batch_agrees(const slopesim_real *b, const slopesim_real *s, int n, double rel_tol) {
  double scale = 0, d = 0;
  int i, simd = strcmp(slopesim_simd_path(), "scalar") != 0;
  for (i = 0; i < n; ++i) {
    if (isnan(b[i]) || isnan(s[i])) {
      if (!(isnan(b[i]) && isnan(s[i]))) return 0;
      continue;
    }
    if (!simd && b[i] != s[i]) return 0;
    if (fabs((double)s[i]) > scale) scale = fabs((double)s[i]);
    if (fabs((double)b[i] - (double)s[i]) > d) d = fabs((double)b[i] - (double)s[i]);
  }
  return d == 0 || rel_tol == INFINITY || d <= rel_tol * scale;
}

#endif /* SLOPESIM_TEST_API_TABLE_H */
