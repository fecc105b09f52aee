/* mc_kernels.h -- Monte Carlo kernels behind slopesim.montecarlo (paper Sec. 2.5, Table 5).
 *
 * slopesim_mc_evaluate fuses the per-sample work of monte_carlo(): three
 * gravity torques and one tool point per sample through the public API
 * (slopesim_gravity_torque, slopesim_tool_kinematics), the world-frame
 * sensing points and the seven metrics, in one pass without temporaries.
 * Each arithmetic expression mirrors the NumPy code of the reference path
 * (slopesim/montecarlo.py, _evaluate_numpy) operation for operation, so the
 * results are bit-identical to it.  The trigonometric values come from the
 * caller (NumPy's sin/cos), for the same reason.
 *
 * slopesim_order_stats_i32 returns two order statistics of each row of an
 * integer matrix by counting (two passes over the row, a coarse and a fine
 * histogram) instead of a selection algorithm: the bootstrap of
 * bootstrap_percentile().  The k-th smallest integer is unique, so the
 * result equals numpy.partition's exactly.
 *
 * Both allocate nothing: outputs and work arrays are the caller's.
 */
#ifndef SLOPESIM_MC_KERNELS_H
#define SLOPESIM_MC_KERNELS_H

#include <stdint.h>

#include "slopesim.h"
#include "ctc_sim.h" /* enum slopesim_sim_status, slopesim_sim_status_string */

#ifdef __cplusplus
extern "C" {
#endif

/* Number of metrics per sample written by slopesim_mc_evaluate, in this order:
 * torque_pct, torque_mech_only_pct, torque_att_only_pct, tip_cm, tip_inplane_cm,
 * tip_pivot_cm, tip_pivot_inplane_cm (slopesim.montecarlo.METRICS). */
#define SLOPESIM_MC_NMETRICS 7

/* Row 0 is the model, rows 1..n the samples:
 *   in  n >= 1, q[3]:          samples, commanded posture [rad]
 *   in  p_model[14]:           nominal parameters
 *   in  p, p_stride:           sample i's parameters at p + i * p_stride (i = 0..n-1)
 *   in  g_s[3 * (n + 1)]:      gravity in the swing frame, row 0 the model's
 *   in  cos_a, sin_a[n + 1]:   cos(-pitch), sin(-pitch) per row
 *   in  cos_b, sin_b[n + 1]:   cos(roll), sin(roll) per row
 *   out G_model[3], world_model[3]:    model gravity torque [N m], sensing point in W [m]
 *   out G_true[3 n], world_true[3 n]:  the same per sample
 *   out X[7 n]:                the metrics, sample after sample
 * Returns SLOPESIM_OK, the first failing status of a model call, SLOPESIM_E_NULL /
 * SLOPESIM_E_ARG for bad arguments, or SLOPESIM_SIM_E_ZERO_NORM if ||G_true|| = 0
 * for some sample (all samples are still computed). */
int slopesim_mc_evaluate(long n, const double q[SLOPESIM_NQ], const double p_model[SLOPESIM_NP],
                         const double *p, long p_stride, const double *g_s,
                         const double *cos_a, const double *sin_a,
                         const double *cos_b, const double *sin_b,
                         double G_model[3], double world_model[3],
                         double *G_true, double *world_true, double *X);

/* For each of the b rows of pos (row r at pos + r * n, values in [0, n)):
 * out0[r] = the k0-th and out1[r] = the k1-th smallest value (0-based ranks,
 * 0 <= k0, k1 < n), as numpy.partition(row, (k0, k1))[[k0, k1]].
 * work: caller's int32 array of at least slopesim_order_stats_work(n) entries.
 * Returns SLOPESIM_OK, SLOPESIM_E_NULL, or SLOPESIM_E_ARG (bad sizes, too small a
 * work array, or a value outside [0, n)). */
long slopesim_order_stats_work(long n);
int slopesim_order_stats_i32(long b, long n, const int32_t *pos, long k0, long k1,
                             int32_t *out0, int32_t *out1, int32_t *work, long work_len);

#ifdef __cplusplus
}
#endif
#endif /* SLOPESIM_MC_KERNELS_H */
