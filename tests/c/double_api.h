/* double_api.h -- the generated library compiled a second time, in double precision, inside the
 * translation unit that includes this header (float_accuracy.c), so that one program can call the
 * float library (linked: build/lib-float/libslopesim.a) and the double build of the very same
 * sources side by side, with no second library and no change to the build command.
 *
 * Include it at the END of the translation unit, after everything that uses the float API: from
 * here on every public name of slopesim.h is renamed by a macro (slopesim_X ->
 * dbl_slopesim_X, SLOPESIM_OK -> DBL_SLOPESIM_OK, ...), so the code that follows it (the double
 * dispatch of float_accuracy.c) is written with the ordinary names and calls the double build.
 *
 *  - generated/slopesim_arm.c is included with CASADI_SYMBOL_EXPORT defined as `static`, so the
 *    CasADi kernels (slopesim_cg_*) and their metadata have internal linkage here (the later
 *    plain declarations in slopesim_arm.h keep that linkage, C99 6.2.2p4-5), and with a codegen
 *    prefix for its few non-exported helpers (casadi_sq);
 *  - slopesim/csrc/api/slopesim_api.c, slopesim_rls.c, generated/slopesim_functions.c and slopesim.h (re-read:
 *    its include guards are dropped) see the renames below, with the SIMD kernels left out;
 *    slopesim_layout.h (precision-independent) is shared with the float part.
 *
 * If the public API gains a function, the double copy defines it under its real name and the link
 * with the float archive fails with "multiple definition of slopesim_<new>": add it below.
 */
#ifndef SLOPESIM_TEST_DOUBLE_API_H
#define SLOPESIM_TEST_DOUBLE_API_H

#if defined(__GNUC__)
/* most of the kernels' CasADi metadata (n_in, sparsity, ...) is static and unused here, and
 * slopesim_arm.h, read after the static definitions, declares them again (which keeps their
 * internal linkage, C99 6.2.2p4) */
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wredundant-decls"
#endif

#undef SLOPESIM_REAL
#undef casadi_real
#define SLOPESIM_REAL double
#define casadi_real double
#define CASADI_SYMBOL_EXPORT static
#define CASADI_CODEGEN_PREFIX
#define CODEGEN_PREFIX dbl_slopesim_arm__

/* ---- the public names of slopesim/csrc/api/slopesim.h ---- */
#define slopesim_real dbl_slopesim_real
#define slopesim_rls_real dbl_slopesim_rls_real
#undef SLOPESIM_RLS_REAL
#define slopesim_status dbl_slopesim_status
#define slopesim_ik_branch dbl_slopesim_ik_branch
#define SLOPESIM_OK DBL_SLOPESIM_OK
#define SLOPESIM_E_NULL DBL_SLOPESIM_E_NULL
#define SLOPESIM_E_NONFINITE DBL_SLOPESIM_E_NONFINITE
#define SLOPESIM_E_PARAM DBL_SLOPESIM_E_PARAM
#define SLOPESIM_E_RESULT DBL_SLOPESIM_E_RESULT
#define SLOPESIM_E_UNREACHABLE DBL_SLOPESIM_E_UNREACHABLE
#define SLOPESIM_E_ARG DBL_SLOPESIM_E_ARG
#define SLOPESIM_BRANCH_UP DBL_SLOPESIM_BRANCH_UP
#define SLOPESIM_BRANCH_DOWN DBL_SLOPESIM_BRANCH_DOWN
#define slopesim_status_string dbl_slopesim_status_string
#define slopesim_real_size dbl_slopesim_real_size
#define slopesim_check_params dbl_slopesim_check_params
#define slopesim_gravity_torque dbl_slopesim_gravity_torque
#define slopesim_gravity_torque_batch dbl_slopesim_gravity_torque_batch
#define slopesim_inertia_matrix dbl_slopesim_inertia_matrix
#define slopesim_inertia_matrix_batch dbl_slopesim_inertia_matrix_batch
#define slopesim_coriolis_vector dbl_slopesim_coriolis_vector
#define slopesim_coriolis_vector_batch dbl_slopesim_coriolis_vector_batch
#define slopesim_coriolis_matrix dbl_slopesim_coriolis_matrix
#define slopesim_coriolis_matrix_batch dbl_slopesim_coriolis_matrix_batch
#define slopesim_all_terms dbl_slopesim_all_terms
#define slopesim_all_terms_batch dbl_slopesim_all_terms_batch
#define slopesim_forward_dynamics dbl_slopesim_forward_dynamics
#define slopesim_forward_dynamics_batch dbl_slopesim_forward_dynamics_batch
#define slopesim_com_kinematics dbl_slopesim_com_kinematics
#define slopesim_com_kinematics_batch dbl_slopesim_com_kinematics_batch
#define slopesim_tool_kinematics dbl_slopesim_tool_kinematics
#define slopesim_tool_kinematics_batch dbl_slopesim_tool_kinematics_batch
#define slopesim_kinetic_energy dbl_slopesim_kinetic_energy
#define slopesim_kinetic_energy_batch dbl_slopesim_kinetic_energy_batch
#define slopesim_potential_energy dbl_slopesim_potential_energy
#define slopesim_potential_energy_batch dbl_slopesim_potential_energy_batch
#define slopesim_gravity_swing_from_rotation dbl_slopesim_gravity_swing_from_rotation
#define slopesim_gravity_swing_from_rotation_batch dbl_slopesim_gravity_swing_from_rotation_batch
#define slopesim_gravity_swing_from_pitch_roll dbl_slopesim_gravity_swing_from_pitch_roll
#define slopesim_gravity_swing_from_pitch_roll_batch dbl_slopesim_gravity_swing_from_pitch_roll_batch
#define slopesim_gravity_update dbl_slopesim_gravity_update
#define slopesim_regressor dbl_slopesim_regressor
#define slopesim_regressor_batch dbl_slopesim_regressor_batch
#define slopesim_base_regressor dbl_slopesim_base_regressor
#define slopesim_base_regressor_batch dbl_slopesim_base_regressor_batch
#define slopesim_gravity_regressor dbl_slopesim_gravity_regressor
#define slopesim_gravity_regressor_batch dbl_slopesim_gravity_regressor_batch
#define slopesim_energy_regressor dbl_slopesim_energy_regressor
#define slopesim_energy_regressor_batch dbl_slopesim_energy_regressor_batch
#define slopesim_inertial_parameters dbl_slopesim_inertial_parameters
#define slopesim_inertial_parameters_batch dbl_slopesim_inertial_parameters_batch
#define slopesim_swing_gravity_torque dbl_slopesim_swing_gravity_torque
#define slopesim_swing_gravity_torque_batch dbl_slopesim_swing_gravity_torque_batch
#define slopesim_swing_inertia_matrix dbl_slopesim_swing_inertia_matrix
#define slopesim_swing_inertia_matrix_batch dbl_slopesim_swing_inertia_matrix_batch
#define slopesim_swing_coriolis_vector dbl_slopesim_swing_coriolis_vector
#define slopesim_swing_coriolis_vector_batch dbl_slopesim_swing_coriolis_vector_batch
#define slopesim_swing_all_terms dbl_slopesim_swing_all_terms
#define slopesim_swing_all_terms_batch dbl_slopesim_swing_all_terms_batch
#define slopesim_swing_forward_dynamics dbl_slopesim_swing_forward_dynamics
#define slopesim_swing_forward_dynamics_batch dbl_slopesim_swing_forward_dynamics_batch
#define slopesim_swing_base_terms dbl_slopesim_swing_base_terms
#define slopesim_swing_base_terms_batch dbl_slopesim_swing_base_terms_batch
#define slopesim_swing_com_kinematics dbl_slopesim_swing_com_kinematics
#define slopesim_swing_com_kinematics_batch dbl_slopesim_swing_com_kinematics_batch
#define slopesim_swing_tool_kinematics dbl_slopesim_swing_tool_kinematics
#define slopesim_swing_tool_kinematics_batch dbl_slopesim_swing_tool_kinematics_batch
#define slopesim_base_terms dbl_slopesim_base_terms
#define slopesim_base_terms_batch dbl_slopesim_base_terms_batch
#define slopesim_gravity_rls dbl_slopesim_gravity_rls
#define slopesim_gravity_rls_init dbl_slopesim_gravity_rls_init
#define slopesim_rls_real_size dbl_slopesim_rls_real_size
#define slopesim_gravity_rls_update dbl_slopesim_gravity_rls_update
#define slopesim_gravity_rls_predict dbl_slopesim_gravity_rls_predict
#define slopesim_inverse_kinematics dbl_slopesim_inverse_kinematics
#define slopesim_simd_path dbl_slopesim_simd_path
#define slopesim__simd_kernels dbl_slopesim__simd_kernels

#undef SLOPESIM_H
#undef SLOPESIM_FUNCTIONS_H
/* the scalar kernels only: the SIMD ones are separate translation units (and the float
 * library, which this is compared with, has none) */
#define SLOPESIM_NO_SIMD
#define SLOPESIM_ARM_STATIC_COPY
#include "../../generated/slopesim_arm.c"
#include "../../slopesim/csrc/api/slopesim_api.c"
#include "../../slopesim/csrc/api/slopesim_rls.c"
#include "../../generated/slopesim_functions.c"

typedef char double_api_is_double[(sizeof(slopesim_real) == sizeof(double)) ? 1 : -1];

#endif /* SLOPESIM_TEST_DOUBLE_API_H */
