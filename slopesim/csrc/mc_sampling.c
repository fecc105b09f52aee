/* mc_sampling.c -- see mc_sampling.h. */
/* first: it includes Python.h, which must come before the standard headers */
#include "numpy/random/distributions.h"

#include <math.h>
#include <string.h>

#include "mc_sampling.h"

typedef char mc_sampling_needs_double[(sizeof(slopesim_real) == sizeof(double)) ? 1 : -1];

/* Generator.uniform(low, high) with scalar bounds: random_uniform(state, low, high - low). */
#define U_LOW (-1.0)
#define U_HIGH 1.0

int slopesim_mc_draw(bitgen_t *mech, bitgen_t *att, long m, const double p_model[SLOPESIM_NP],
                     const struct slopesim_mc_priors *priors, double *p, double *d_pitch,
                     double *d_roll, struct slopesim_mc_draw_check *check) {
  static const int scaled[5] = {SLOPESIM_P_M1, SLOPESIM_P_M2, SLOPESIM_P_C1, SLOPESIM_P_C2,
                                SLOPESIM_P_C3};
  const double u_range = U_HIGH - U_LOW;
  double rel[5], c_max[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  long i, bad = 0;
  int k;
  if (m < 0 || mech == att) return SLOPESIM_E_ARG;
  if (!mech || !att || !p_model || !priors || !p || !d_pitch || !d_roll || !check)
    return SLOPESIM_E_NULL;
  rel[0] = rel[1] = priors->mass_rel;
  rel[2] = rel[3] = rel[4] = priors->com_rel;
  for (i = 0; i < m; ++i) {
    double *pi = p + SLOPESIM_NP * i, z;
    memcpy(pi, p_model, SLOPESIM_NP * sizeof(double));
    /* p[:, idx] *= 1.0 + rel * u, column by column of the row's five uniforms */
    for (k = 0; k < 5; ++k) {
      const double u = random_uniform(mech, U_LOW, u_range);
      pi[scaled[k]] = p_model[scaled[k]] * (1.0 + rel[k] * u);
    }
    z = random_standard_normal(att);
    pi[SLOPESIM_P_M3] = priors->payload_mean + priors->payload_sd * z;
    d_pitch[i] = priors->pitch_sd * random_standard_normal(att);
    d_roll[i] = priors->roll_sd * random_standard_normal(att);

    bad += pi[SLOPESIM_P_M3] <= 0.0;
    for (k = 0; k < 3; ++k)
      if (pi[SLOPESIM_P_C1 + k] > c_max[k]) c_max[k] = pi[SLOPESIM_P_C1 + k];
  }
  check->payload_nonpositive = bad;
  for (k = 0; k < 3; ++k) check->com_max[k] = c_max[k];
  return SLOPESIM_OK;
}
