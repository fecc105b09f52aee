/* ctc_sim.h -- closed-loop computed-torque simulation in C (paper Sec. 2.6).
 *
 * A C port of what slopesim.tracking.simulate_tracking(engine="scipy") does
 * through scipy.integrate.solve_ivp: the minimum-jerk reference, the eq. 6
 * computed-torque law on an internal model (p_model, g_model) and the plant
 * forward dynamics (p_plant, g_plant), integrated by a line-by-line port of
 * SciPy's RK45 (Dormand-Prince 5(4), scipy/integrate/_ivp/rk.py, common.py,
 * base.py, ivp.py of SciPy 1.17): same tableau, error norm, step-size
 * controller, initial step selection, max_step handling and the quartic dense
 * output used for t_eval.  Model terms come from the public API
 * (slopesim_all_terms, slopesim_forward_dynamics in slopesim/csrc/api/slopesim.h).
 *
 * Conventions: SI units, radians; state y = (q1, q2, q3, qd1, qd2, qd3);
 * gain matrices Kp, Kd are 3x3 ROW-major (Kp[3*i + j] = Kp_ij); e = q_d - q.
 * Allocates nothing, keeps no state: all work arrays are on the stack and
 * every output buffer is provided by the caller.
 */
#ifndef SLOPESIM_CTC_SIM_H
#define SLOPESIM_CTC_SIM_H

#include "slopesim.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Status codes beyond enum slopesim_status (returned by the csrc kernels). */
enum slopesim_sim_status {
  SLOPESIM_SIM_E_TOO_SMALL_STEP = 16, /* RK45: the step size fell below 10 ulp of t (SciPy's failure) */
  SLOPESIM_SIM_E_ZERO_NORM = 17       /* Monte Carlo: ||G_true|| = 0, the relative error is undefined */
};

/* A static description of a status code (slopesim_status or slopesim_sim_status). */
const char *slopesim_sim_status_string(int status);

/* Closed-loop simulation of one minimum-jerk sweep under computed torque.
 *
 *   in  q_start[3], q_end[3], T: reference q_d(t) = q_start + s(t/T) (q_end - q_start),
 *                                s(x) = 10x^3 - 15x^4 + 6x^5, x clipped to [0, 1]; T > 0
 *   in  Kp[9], Kd[9]:            gains, row-major
 *   in  p_model[14], g_model[3]: internal model used by the controller
 *   in  p_plant[14], g_plant[3]: the plant (true arm)
 *   in  t0, t_final, y0[6]:      time span (t_final > t0) and initial state
 *   in  rtol, atol, max_step:    RK45 settings (> 0; rtol below 100 eps is raised to
 *                                100 eps as SciPy does)
 *   in  n_eval, t_eval:          output times, strictly increasing within [t0, t_final] (as SciPy)
 *   out y_eval[6 * n_eval]:      state at t_eval[k] (row k), from the dense output
 *   in  max_record:              capacity of t_steps (>= 0)
 *   out t_steps[max_record]:     end times of the first max_record accepted steps
 *                                (may be NULL if max_record == 0)
 *   out stats[3]:                accepted steps, rejected steps, right-hand-side calls
 * Returns SLOPESIM_OK, SLOPESIM_E_NULL, SLOPESIM_E_NONFINITE or SLOPESIM_E_ARG for bad
 * inputs, the first failing status of a model call (e.g. SLOPESIM_E_RESULT for a
 * singular plant inertia), or SLOPESIM_SIM_E_TOO_SMALL_STEP.  On any error y_eval is
 * NaN; stats (if not NULL) always tell how far the integration got. */
int slopesim_ctc_simulate(const double q_start[3], const double q_end[3], double T,
                          const double Kp[9], const double Kd[9],
                          const double p_model[SLOPESIM_NP], const double g_model[3],
                          const double p_plant[SLOPESIM_NP], const double g_plant[3],
                          double t0, double t_final, const double y0[6],
                          double rtol, double atol, double max_step,
                          long n_eval, const double *t_eval, double *y_eval,
                          long max_record, double *t_steps, long stats[3]);

#ifdef __cplusplus
}
#endif
#endif /* SLOPESIM_CTC_SIM_H */
