/* reference_lookup.h -- the reference vectors (reference_vectors.h) by function and
 * argument name, for the C tests (test_api.c, float_accuracy.c).  Header-only, static. */
#ifndef SLOPESIM_TEST_REFERENCE_LOOKUP_H
#define SLOPESIM_TEST_REFERENCE_LOOKUP_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "api_table.h"
#include "reference_vectors.h"

/* Reference input arrays by name ("x_tool"/"phi_tool": the IK targets). */
static const double *ref_input(const char *name) {
  static const struct { const char *name; const double *v; } t[] = {
    {"q", ref_in_q}, {"qd", ref_in_qd}, {"qdd", ref_in_qdd}, {"tau", ref_in_tau}, {"p", ref_in_p}, {"g_s", ref_in_g_s},
    {"pitch", ref_in_pitch}, {"roll", ref_in_roll}, {"swing", ref_in_swing}, {"g", ref_in_g},
    {"R_bw", ref_in_R_bw}, {"x_tool", ref_tool_kinematics_x_tool}, {"phi_tool", ref_tool_kinematics_phi_tool},
    {"q4", ref_in_q4}, {"qd4", ref_in_qd4}, {"qdd4", ref_in_qdd4}, {"tau4", ref_in_tau4}, {"ps", ref_in_ps},
    {"g_b", ref_in_g_b}, {"omega_b", ref_in_omega_b}, {"alpha_b", ref_in_alpha_b}, {"a_b", ref_in_a_b},
  };
  size_t i;
  for (i = 0; i < sizeof t / sizeof t[0]; ++i)
    if (!strcmp(t[i].name, name)) return t[i].v;
  fprintf(stderr, "reference_lookup: no reference input %s\n", name);
  abort();
}

/* Reference output j of f (aux: the IK branch). */
static const double *ref_output(const api_fn *f, int j, int aux) {
  static const struct { const char *fn, *out; const double *v; } t[] = {
    {"gravity_torque", "G", ref_gravity_torque_G},
    {"inertia_matrix", "D", ref_inertia_matrix_D},
    {"coriolis_vector", "h", ref_coriolis_vector_h},
    {"coriolis_matrix", "C", ref_coriolis_matrix_C},
    {"all_terms", "D", ref_all_terms_D},
    {"all_terms", "h", ref_all_terms_h},
    {"all_terms", "G", ref_all_terms_G},
    {"forward_dynamics", "qdd", ref_forward_dynamics_qdd},
    {"com_kinematics", "p_c", ref_com_kinematics_p_c},
    {"com_kinematics", "J_c1", ref_com_kinematics_J_c1},
    {"com_kinematics", "J_c2", ref_com_kinematics_J_c2},
    {"com_kinematics", "J_c3", ref_com_kinematics_J_c3},
    {"tool_kinematics", "x_tool", ref_tool_kinematics_x_tool},
    {"tool_kinematics", "J_tool", ref_tool_kinematics_J_tool},
    {"tool_kinematics", "phi_tool", ref_tool_kinematics_phi_tool},
    {"kinetic_energy", "T", ref_kinetic_energy_T},
    {"potential_energy", "V", ref_potential_energy_V},
    {"gravity_swing_from_rotation", "g_s", ref_gravity_swing_from_rotation_g_s},
    {"gravity_swing_from_pitch_roll", "g_s", ref_gravity_swing_from_pitch_roll_g_s},
    {"regressor", "Y", ref_regressor_Y},
    {"base_regressor", "Y_b", ref_base_regressor_Y_b},
    {"gravity_regressor", "Y_G", ref_gravity_regressor_Y_G},
    {"energy_regressor", "Y_T", ref_energy_regressor_Y_T},
    {"energy_regressor", "Y_V", ref_energy_regressor_Y_V},
    {"inertial_parameters", "pi", ref_inertial_parameters_pi},
    {"inertial_parameters", "beta", ref_inertial_parameters_beta},
    {"swing_gravity_torque", "G", ref_swing_gravity_torque_G},
    {"swing_inertia_matrix", "D", ref_swing_inertia_matrix_D},
    {"swing_coriolis_vector", "h", ref_swing_coriolis_vector_h},
    {"swing_all_terms", "D", ref_swing_all_terms_D},
    {"swing_all_terms", "h", ref_swing_all_terms_h},
    {"swing_all_terms", "G", ref_swing_all_terms_G},
    {"swing_forward_dynamics", "qdd", ref_swing_forward_dynamics_qdd},
    {"swing_base_terms", "tau_base", ref_swing_base_terms_tau_base},
    {"swing_com_kinematics", "p_c", ref_swing_com_kinematics_p_c},
    {"swing_com_kinematics", "J_c", ref_swing_com_kinematics_J_c},
    {"swing_tool_kinematics", "x_tool", ref_swing_tool_kinematics_x_tool},
    {"swing_tool_kinematics", "J_tool", ref_swing_tool_kinematics_J_tool},
    {"base_terms", "tau_base", ref_base_terms_tau_base},
    {"gravity_update", "G", ref_gravity_update_G},
    {"gravity_update", "g_s", ref_gravity_update_g_s},
  };
  size_t i;
  if (f->kind == API_IK) return aux == SLOPESIM_BRANCH_UP ? ref_inverse_kinematics_up_q : ref_inverse_kinematics_down_q;
  for (i = 0; i < sizeof t / sizeof t[0]; ++i)
    if (!strcmp(t[i].fn, f->name) && !strcmp(t[i].out, f->out_name[j])) return t[i].v;
  fprintf(stderr, "test_api: no reference output %s.%s\n", f->name, f->out_name[j]);
  abort();
}

#endif /* SLOPESIM_TEST_REFERENCE_LOOKUP_H */
