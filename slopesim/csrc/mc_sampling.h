/* mc_sampling.h -- the prior samples of slopesim.montecarlo drawn in C (paper Sec. 2.5).
 *
 * slopesim_mc_draw draws the next m samples of the two random streams of a Monte Carlo
 * run and scales them into parameter rows and attitude errors, operation for operation
 * as the NumPy reference (slopesim/montecarlo.py, _draw_priors), so the arrays are the
 * same bit for bit:
 *
 *   - the uniforms are those of numpy.random.Generator.uniform(-1, 1): NumPy's own
 *     random_uniform(bitgen, low, high - low) = low + (high - low) * next_double;
 *   - the normals those of Generator.standard_normal: NumPy's random_standard_normal
 *     (the ziggurat);
 *
 * both from NumPy's static distributions library (libnpyrandom, numpy/random/lib) over
 * the generators' own bit generators (BitGenerator.capsule), in the order NumPy fills
 * an (m, 5) resp. (m, 3) array: row after row.  Successive calls continue the streams,
 * so chunks concatenate to the one-shot draw.
 *
 * The caller holds each bit generator's lock (BitGenerator.lock in Python) for the call.
 * Nothing is allocated; the outputs are the caller's.
 */
#ifndef SLOPESIM_MC_SAMPLING_H
#define SLOPESIM_MC_SAMPLING_H

#include "numpy/random/bitgen.h"
#include "slopesim.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The priors, as slopesim.montecarlo checks them (widths >= 0, payload_mean > 0). */
struct slopesim_mc_priors {
  double mass_rel;     /* m1, m2: nominal * (1 + mass_rel * u), u ~ U(-1, 1) */
  double com_rel;      /* c1, c2, c3: nominal * (1 + com_rel * u) */
  double payload_mean; /* m3 = payload_mean + payload_sd * z, z ~ N(0, 1) [kg] */
  double payload_sd;
  double pitch_sd;     /* d_pitch = pitch_sd * z [rad] */
  double roll_sd;      /* d_roll = roll_sd * z [rad] */
};

/* What the prior checks need to know about a draw (the caller decides and reports). */
struct slopesim_mc_draw_check {
  long payload_nonpositive; /* samples with m3 <= 0 */
  double com_max[3];        /* the largest sampled c1, c2, c3 (-inf for m = 0) */
};

/*   in  mech, att:  the bit generators of the mechanical stream (5 uniforms per sample:
 *                   m1 m2 c1 c2 c3) and of the attitude stream (3 normals: m3 d_pitch
 *                   d_roll); two different generators
 *   in  m >= 0:     samples to draw
 *   in  p_model[14]: nominal parameters (every entry not sampled is copied from it)
 *   out p[14 m]:    parameter rows, sample after sample
 *   out d_pitch[m], d_roll[m]: attitude errors [rad]
 *   out check:      payload masses <= 0 and the largest CoM distances
 * Returns SLOPESIM_OK, SLOPESIM_E_NULL, or SLOPESIM_E_ARG (m < 0, or mech == att). */
int slopesim_mc_draw(bitgen_t *mech, bitgen_t *att, long m, const double p_model[SLOPESIM_NP],
                     const struct slopesim_mc_priors *priors, double *p, double *d_pitch,
                     double *d_roll, struct slopesim_mc_draw_check *check);

#ifdef __cplusplus
}
#endif
#endif /* SLOPESIM_MC_SAMPLING_H */
