/* mc_kernels.h -- Monte Carlo kernels behind slopesim.montecarlo (paper Sec. 2.5, Table 5).
 *
 * slopesim_mc_evaluate fuses the per-sample work of monte_carlo(): each
 * sample's attitude (pitch, roll, g^S and the rotation's sin/cos), three
 * gravity torques through the public batch API (one
 * slopesim_gravity_torque_batch call each per block of samples), the tool
 * point (slopesim_tool_kinematics; a sample with the model's geometry --
 * lengths and boom-pivot offset, which with q are all the tool point reads --
 * has the model's, computed once), the world-frame sensing points and the
 * seven metrics, in one pass without temporaries beyond a block's.  It takes
 * the samples as slopesim_mc_draw (mc_sampling.h) draws them.  Each
 * arithmetic expression mirrors the NumPy code of the reference path
 * (slopesim/montecarlo.py, _evaluate_samples and _evaluate_numpy, and
 * slopesim.attitude) operation for operation, so the results are
 * bit-identical to it wherever NumPy's float64 sin/cos are the C library's
 * (which the kernel calls).
 *
 * slopesim_order_stats_i32 returns two order statistics of each row of an
 * integer matrix by counting (two passes over the row, a coarse and a fine
 * histogram) instead of a selection algorithm: the bootstrap of
 * bootstrap_percentile().  The k-th smallest integer is unique, so the
 * result equals numpy.partition's exactly.  slopesim_order_stats_f64 does
 * the same for one float64 array (the p95 of monte_carlo() without an
 * interval): from a histogram of the values' top bits (slopesim_mc_evaluate
 * makes the metrics' as it computes them), a selection among the values of
 * the bin holding the rank.
 *
 * None allocates: outputs and work arrays are the caller's.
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
 *   in  alpha0, roll0:         nominal pitch and roll [rad]: the model's attitude is
 *                              (alpha0, roll0)
 *   in  d_pitch[n], d_roll[n]: attitude errors [rad]: sample i's attitude is
 *                              (alpha0 + d_pitch[i], roll0 + d_roll[i]), each sum formed as
 *                              the reference forms it (with roll0 = 0 the roll is
 *                              0.0 + d_roll[i], which is d_roll[i] up to the sign of a zero)
 *   in  g:                     gravity magnitude [m/s^2] (swing 0)
 *   out G_model[3], world_model[3]:    model gravity torque [N m], sensing point in W [m]
 *   out G_true[3 n], world_true[3 n]:  the same per sample
 *   out X[7 n]:                the metrics, one row of n per metric: X[j n + i] is metric j
 *                              of sample i
 *   out hist:                  NULL, or 7 SLOPESIM_F64_BINS int32 counts: row j the histogram
 *                              of metric j as slopesim_f64_histogram makes it (n < 2^31)
 * Returns SLOPESIM_OK, the first failing status of a model call (in call order: per block
 * of samples the three torque batches, then the tool points), SLOPESIM_E_NULL /
 * SLOPESIM_E_ARG for bad arguments, or SLOPESIM_SIM_E_ZERO_NORM if ||G_true|| = 0 for
 * some sample (all samples are still computed). */
int slopesim_mc_evaluate(long n, const double q[SLOPESIM_NQ], const double p_model[SLOPESIM_NP],
                         const double *p, long p_stride, double alpha0, double roll0,
                         const double *d_pitch, const double *d_roll, double g, double G_model[3],
                         double world_model[3], double *G_true, double *world_true, double *X,
                         int32_t *hist);

/* For each of the b rows of pos (row r at pos + r * n, values in [0, n)):
 * out0[r] = the k0-th and out1[r] = the k1-th smallest value (0-based ranks,
 * 0 <= k0, k1 < n), as numpy.partition(row, (k0, k1))[[k0, k1]].
 * work: caller's int32 array of at least slopesim_order_stats_work(n) entries.
 * Returns SLOPESIM_OK, SLOPESIM_E_NULL, or SLOPESIM_E_ARG (bad sizes, too small a
 * work array, or a value outside [0, n)). */
long slopesim_order_stats_work(long n);
int slopesim_order_stats_i32(long b, long n, const int32_t *pos, long k0, long k1,
                             int32_t *out0, int32_t *out1, int32_t *work, long work_len);

/* Order statistics of one float64 array by counting.  The histogram (hist: SLOPESIM_F64_BINS
 * int32 counts) has one bin per value of the top 16 bits of a value's order-preserving key
 * (a bin spans 1/16 of an octave); slopesim_f64_histogram fills it for x[0..n) (n <= 2^31 - 1;
 * SLOPESIM_E_NONFINITE if x holds a NaN, which has no rank), slopesim_mc_evaluate for each
 * metric as it computes them.
 * slopesim_order_stats_f64: out[0] = the k0-th and out[1] = the k1-th smallest value of x
 * (0-based ranks, 0 <= k0, k1 < n), as numpy.partition(x, (k0, k1))[[k0, k1]] (equal as
 * numbers: a zero may come back as -0.0 or +0.0 where x holds both, as numpy's may), from
 * the histogram of x.  work: caller's float64 array of n entries (the values of the bins
 * holding the ranks are gathered there: a few thousand for samples of a continuous
 * distribution).  x is not modified.  Returns SLOPESIM_OK, SLOPESIM_E_NULL or SLOPESIM_E_ARG
 * (bad sizes or ranks, or hist not the histogram of x). */
#define SLOPESIM_F64_BINS (1L << 16)
int slopesim_f64_histogram(long n, const double *x, int32_t *hist);
int slopesim_order_stats_f64(long n, const double *x, long k0, long k1, const int32_t *hist,
                             double *work, double out[2]);

#ifdef __cplusplus
}
#endif
#endif /* SLOPESIM_MC_KERNELS_H */
