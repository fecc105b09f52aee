/* online_gravity_id.c -- online identification of the arm's gravity parameters on a slope,
 * by recursive least squares from static holds (slopesim_gravity_rls_*, slopesim.h).
 *
 * WHAT IT DOES
 *   The machine stands on a slope (15 deg nose-up, 5 deg roll).  The arm visits a set of
 *   eight working postures, one after another, at swing angles spread over +-60 deg, and
 *   holds each one still; at every hold the three joint torques are "measured": the true
 *   gravity torque G(q; g^S) of the true arm -- E20 with bent links (CoM offsets normal to
 *   the links) and a 60 kg payload in the tool -- plus Gaussian noise (sd 40, 20, 4 N m,
 *   a deterministic splitmix64 stream).  The controller's model is the nominal one (straight
 *   links, no payload); the RLS starts from its gravity base parameters
 *       beta_G = (MXR1, MZR1, MXR2, MZR2, MXR3, MZR3) [kg m]
 *   with a prior standard deviation of 100 kg m each and a forgetting factor of 0.995, and
 *   updates them at every hold.  It prints the estimate converging to the true beta_G, the
 *   final estimate with its standard deviations, and the error of the gravity torque
 *   predicted at a posture never held, against the nominal model's error there.
 *
 * BUILD AND RUN
 *   make examples && build/examples/online_gravity_id [--quick]
 *   by hand:  cc -std=c99 -O2 -I build/lib examples/c/online_gravity_id.c build/lib/libslopesim.a -lm
 *   --quick: 300 holds instead of 3000 (what `make c-test` runs under valgrind).
 *   Exit status 0 if the estimate converged (error below 1 % of max |beta_G| and the
 *   prediction within 4 standard deviations), 1 if not or if a slopesim_* call fails,
 *   2 on a bad command line.
 *
 * COPYING IT INTO A CONTROLLER
 *   struct slopesim_gravity_rls is the whole state (x86-64: 360 bytes with a double state, 184
 *   with a float one, slopesim_rls_real; yours: no allocation, no globals); call
 *   slopesim_gravity_rls_update once per settled static hold and slopesim_gravity_rls_predict for
 *   the identified G.  The rest is test harness (double: the simulated arm and sensor).
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "slopesim.h"

#define PI 3.14159265358979323846
#define DEG (PI / 180.0)
#define NB SLOPESIM_NBASE_G

static const char *const NAMES[NB] = {"MXR1", "MZR1", "MXR2", "MZR2", "MXR3", "MZR3"};

/* E20 (Table 2): the nominal model, straight links, no payload */
/* an explicit conversion: exact in double, rounded in a float build (-Wfloat-conversion) */
#define R(x) ((slopesim_real)(x))
static const slopesim_real P_NOMINAL[SLOPESIM_NP] = {
  R(119.285), R(51.290), R(15.0),   /* m1..m3 [kg] */
  R(0.729), R(0.476), R(0.319),     /* c1..c3 [m] */
  R(1.620), R(1.190), R(0.638),     /* L1..L3 [m] */
  R(26.087), R(6.053), R(0.509),    /* I1..I3 [kg m^2] */
  R(0.746), R(0.551),            /* bx, bz [m] */
  R(0.0), R(0.0), R(0.0)            /* cn1..cn3 [m] */
};

/* the eight held postures (boom, stick, tool) [deg] */
static const double POSTURES[8][3] = {{10, -90, 20},  {30, -60, -40}, {45, -30, -90}, {0, -20, 40},
                                      {55, -95, -10}, {-10, -70, -60}, {20, 10, -110}, {40, -45, 50}};

static void check(int status, const char *call) {
  if (status != SLOPESIM_OK) {
    fprintf(stderr, "online_gravity_id: %s failed: %s\n", call, slopesim_status_string(status));
    exit(1);
  }
}

/* ------------------------------------------------------------------ test harness */
static uint64_t rng_state = UINT64_C(0x0a11ce);
static double u01(void) { /* splitmix64 */
  uint64_t z = (rng_state += UINT64_C(0x9E3779B97F4A7C15));
  z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
  z = (z ^ (z >> 27)) * UINT64_C(0x94D049BB133111EB);
  return (double)((z ^ (z >> 31)) >> 11) * (1.0 / 9007199254740992.0);
}
static double gauss(void) { /* Box-Muller */
  double u = u01(), v = u01();
  return sqrt(-2.0 * log(u > 1e-300 ? u : 1e-300)) * cos(2.0 * PI * v);
}

static void gravity_base_parameters(const slopesim_real p[SLOPESIM_NP], double beta_G[NB]) {
  static const int idx[NB] = {0, 1, 3, 4, 6, 7}; /* MXR_k, MZR_k within the 9 base parameters */
  slopesim_real pi[SLOPESIM_NPI], beta[SLOPESIM_NBASE];
  int i;
  check(slopesim_inertial_parameters(p, pi, beta), "slopesim_inertial_parameters");
  for (i = 0; i < NB; ++i) beta_G[i] = (double)beta[idx[i]];
}

/* the estimate (slopesim_rls_real: the state's precision) against the truth (double, the harness's) */
static double rel_err(const slopesim_rls_real *b, const double *t) {
  double e = 0, s = 0;
  int i;
  for (i = 0; i < NB; ++i) {
    e = fmax(e, fabs((double)b[i] - t[i]));
    s = fmax(s, fabs(t[i]));
  }
  return e / s;
}

int main(int argc, char **argv) {
  const double sd[3] = {40.0, 20.0, 4.0};
  slopesim_real p_true[SLOPESIM_NP], beta0[NB], P0[NB], noise_sd[3];
  double b_nom[NB], b_true[NB];
  struct slopesim_gravity_rls rls;
  long n_holds = 3000, k, next_report = 1;
  int i, quick = 0, ok;
  for (i = 1; i < argc; ++i) {
    if (!strcmp(argv[i], "--quick")) quick = 1;
    else {
      fprintf(stderr, "usage: %s [--quick]\n", argv[0]);
      return 2;
    }
  }
  if (quick) n_holds = 300;
  /* the true arm: bent links, a 60 kg payload in the tool 0.35 m from its pivot */
  memcpy(p_true, P_NOMINAL, sizeof p_true);
  p_true[SLOPESIM_P_CN1] = (slopesim_real)0.12;
  p_true[SLOPESIM_P_CN2] = (slopesim_real)-0.04;
  p_true[SLOPESIM_P_C3] = (slopesim_real)((15.0 * 0.319 + 60.0 * 0.35) / 75.0);
  p_true[SLOPESIM_P_M3] = (slopesim_real)75.0;
  gravity_base_parameters(P_NOMINAL, b_nom);
  gravity_base_parameters(p_true, b_true);

  for (i = 0; i < NB; ++i) {
    beta0[i] = (slopesim_real)b_nom[i];
    P0[i] = (slopesim_real)(100.0 * 100.0);
  }
  for (i = 0; i < 3; ++i) noise_sd[i] = (slopesim_real)sd[i];
  check(slopesim_gravity_rls_init(&rls, beta0, P0, (slopesim_real)0.995), "slopesim_gravity_rls_init");

  printf("online gravity identification (RLS) on a 15 deg / 5 deg slope: %ld static holds at %d postures,\n"
         "torque noise sd %.0f, %.0f, %.0f N m, lambda %.3f; prior: the nominal model (straight links, no payload)\n\n",
         n_holds, 8, sd[0], sd[1], sd[2], (double)rls.lambda);
  printf("%7s %12s", "holds", "rel. error");
  for (i = 0; i < NB; ++i) printf(" %9s", NAMES[i]);
  printf("\n%7s %12.3g", "prior", rel_err(rls.beta, b_true));
  for (i = 0; i < NB; ++i) printf(" %9.3f", (double)rls.beta[i]);
  printf("\n");
  for (k = 1; k <= n_holds; ++k) {
    const double *post = POSTURES[(k - 1) % 8];
    slopesim_real q[3], g_s[3], G[3], tau[3];
    const double swing = (u01() - 0.5) * 120.0 * DEG;
    for (i = 0; i < 3; ++i) q[i] = (slopesim_real)((post[i] + 2.0 * (u01() - 0.5)) * DEG); /* +-1 deg */
    check(slopesim_gravity_swing_from_pitch_roll((slopesim_real)(15 * DEG), (slopesim_real)(5 * DEG),
                                                 (slopesim_real)swing, (slopesim_real)9.81, g_s),
          "slopesim_gravity_swing_from_pitch_roll");
    check(slopesim_gravity_torque(q, p_true, g_s, G), "slopesim_gravity_torque"); /* the "sensor" */
    for (i = 0; i < 3; ++i) tau[i] = (slopesim_real)((double)G[i] + sd[i] * gauss());
    check(slopesim_gravity_rls_update(&rls, q, g_s, tau, noise_sd), "slopesim_gravity_rls_update");
    if (k == next_report || k == n_holds) {
      long lead;
      printf("%7ld %12.3g", k, rel_err(rls.beta, b_true));
      for (i = 0; i < NB; ++i) printf(" %9.3f", (double)rls.beta[i]);
      printf("\n");
      lead = next_report; /* 1, 2, 5, 10, 20, 50, ... */
      while (lead >= 10) lead /= 10;
      next_report = lead == 2 ? next_report / 2 * 5 : next_report * 2;
    }
  }
  printf("%7s %12s", "true", "");
  for (i = 0; i < NB; ++i) printf(" %9.3f", b_true[i]);
  printf("\n%7s %12s", "sd", "");
  for (i = 0; i < NB; ++i) printf(" %9.3f", sqrt((double)rls.P[i * NB + i]));
  printf("\n");

  /* the gravity torque at a posture never held, at another swing angle */
  {
    const slopesim_real q_new[3] = {(slopesim_real)(35 * DEG), (slopesim_real)(-75 * DEG), (slopesim_real)(-20 * DEG)};
    slopesim_real g_s[3], G_true[3], G_nom[3], G_hat[3], G_sd[3];
    double err = 0, err_nom = 0, z = 0;
    check(slopesim_gravity_swing_from_pitch_roll((slopesim_real)(15 * DEG), (slopesim_real)(5 * DEG),
                                                 (slopesim_real)(25 * DEG), (slopesim_real)9.81, g_s),
          "slopesim_gravity_swing_from_pitch_roll");
    check(slopesim_gravity_torque(q_new, p_true, g_s, G_true), "slopesim_gravity_torque");
    check(slopesim_gravity_torque(q_new, P_NOMINAL, g_s, G_nom), "slopesim_gravity_torque");
    check(slopesim_gravity_rls_predict(&rls, q_new, g_s, G_hat, G_sd), "slopesim_gravity_rls_predict");
    printf("\nG at a new posture (35, -75, -20) deg, swing 25 deg [N m]:\n");
    printf("  %-14s %10s %10s %10s\n", "", "boom", "stick", "tool");
    printf("  %-14s %10.2f %10.2f %10.2f\n", "true", (double)G_true[0], (double)G_true[1], (double)G_true[2]);
    printf("  %-14s %10.2f %10.2f %10.2f\n", "identified", (double)G_hat[0], (double)G_hat[1], (double)G_hat[2]);
    printf("  %-14s %10.2f %10.2f %10.2f\n", "  its sd", (double)G_sd[0], (double)G_sd[1], (double)G_sd[2]);
    printf("  %-14s %10.2f %10.2f %10.2f\n", "nominal model", (double)G_nom[0], (double)G_nom[1], (double)G_nom[2]);
    for (i = 0; i < 3; ++i) {
      err = fmax(err, fabs((double)G_hat[i] - (double)G_true[i]));
      err_nom = fmax(err_nom, fabs((double)G_nom[i] - (double)G_true[i]));
      z = fmax(z, fabs((double)G_hat[i] - (double)G_true[i]) / (double)G_sd[i]);
    }
    printf("  max error: identified %.2f N m (%.2f sd), nominal %.2f N m\n", err, z, err_nom);
    ok = rel_err(rls.beta, b_true) < 0.01 && z < 4.0 && err < err_nom;
  }
  printf("\nonline_gravity_id: %s (relative error of beta_G %.3g after %ld holds)\n",
         ok ? "converged" : "NOT converged", rel_err(rls.beta, b_true), rls.n_updates);
  return ok ? 0 : 1;
}
