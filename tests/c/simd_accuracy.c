/* simd_accuracy.c -- the SIMD batch kernels against the one-state (scalar, libm) functions.
 *
 *   make c-test   (builds it once per instruction set: -DSLOPESIM_SIMD_MAX=1, 2, 3)
 *   ./simd_accuracy [states per function (default 1000000)] [seed]
 *
 * For every generated function with a batch form: random states (joint angles mostly in
 * (-pi, pi], one in ten up to +-100 rad; rates, torques, gravity vectors, attitudes and
 * parameter vectors spread around the E20 values), evaluated by the batch (the SIMD
 * kernels of slopesim_simd_path()) and by the one-state function of each sample.  Two
 * errors per sample and output, in units of DBL_EPSILON, of d = max_j |batch_j - one_j|:
 *   - "own": d relative to the sample's own largest entry max_j |one_j|.  The outputs are
 *     sums with cancellation (G, h, V pass through zero), so near a zero the difference of
 *     two evaluations that each round well is large relative to the value;
 *   - "typ": d relative to the output's typical magnitude (its RMS over the first 4096
 *     samples).  Ill-conditioned samples (a nearly singular D in the forward dynamics)
 *     amplify the difference far beyond the typical magnitude;
 *   - "err": d relative to the larger of the two, the measure the bound SIMD_REL_BOUND
 *     applies to: the difference is small against the value or against its typical size.
 * It prints the maxima (and the 99.99th percentile of "own"), the share of bit-identical
 * samples, and a digest of every batch result bit, which must be the same for every
 * instruction set (no FMA anywhere: the same operations in the same order).  Exits 1 if
 * an "err" exceeds its bound (SIMD_REL_BOUND, SIMD_REL_BOUND_FD) or a status is not OK.
 * The functions without SIMD kernels (api_fn.simd == 0: the identification regressors) run
 * their batches through the scalar kernels: every sample must be bitwise the one-state call
 * (they are left out of the digest).
 */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "slopesim.h"
#include "api_table.h"
#include "splitmix64.h"

/* The bounds this test holds the SIMD path to, in units of DBL_EPSILON (docs/EMBEDDING.md):
 * measured maxima over 1e6 states are <= 12 eps, and 48 eps for the forward dynamics,
 * whose solve with D amplifies the sin/cos differences on ill-conditioned samples. */
#define SIMD_REL_BOUND 32.0
#define SIMD_REL_BOUND_FD 512.0
#define CHUNK 4096

static uint64_t rng_state;
static uint64_t rnd64(void) { return splitmix64(&rng_state); }
static double uni(double lo, double hi) { return lo + (hi - lo) * (double)(rnd64() >> 11) * 0x1.0p-53; }

static const double P0[SLOPESIM_NP] = {119.285, 51.290, 15.0, 0.729, 0.476, 0.319, 1.620, 1.190, 0.638,
                                       2.5, 0.9, 0.4, 0.746, 0.551, 0.1, -0.05, 0.03};

static void draw(const char *name, int kind, int width, double *x) {
  int j;
  if (kind == ARG_PARAMS) {
    for (j = 0; j < width; ++j) x[j] = P0[j] * uni(0.5, 1.5);
    x[SLOPESIM_P_BX] = uni(-1, 1);
    x[SLOPESIM_P_BZ] = uni(-1, 1);
    for (j = 0; j < 3; ++j) x[SLOPESIM_P_CN1 + j] = uni(-0.3, 0.3) * x[SLOPESIM_P_L1 + j];
  } else if (kind == ARG_SWING) { /* a valid swing parameter vector (the swing functions: scalar batches) */
    for (j = 0; j < 6; ++j) x[j] = uni(0, 30);
    x[SLOPESIM_PS_M0] = uni(200, 3000);
    x[SLOPESIM_PS_X0] = uni(-1.5, 0.5);
    x[SLOPESIM_PS_Z0] = uni(0, 1.5);
    x[SLOPESIM_PS_I0] = uni(10, 3000);
  } else if (!strcmp(name, "q") || !strcmp(name, "q4") || !strcmp(name, "pitch") || !strcmp(name, "roll") || !strcmp(name, "swing")) {
    const double r = (rnd64() % 10 == 0) ? 100.0 : 3.141592653589793;
    for (j = 0; j < width; ++j) x[j] = uni(-r, r);
  } else if (!strcmp(name, "qd") || !strcmp(name, "qd4")) {
    for (j = 0; j < width; ++j) x[j] = uni(-3, 3);
  } else if (!strcmp(name, "qdd")) {
    for (j = 0; j < width; ++j) x[j] = uni(-10, 10);
  } else if (!strcmp(name, "tau") || !strcmp(name, "tau4")) {
    for (j = 0; j < width; ++j) x[j] = uni(-5e3, 5e3);
  } else if (!strcmp(name, "g")) {
    x[0] = uni(1, 20);
  } else { /* g_s, R_bw, g_b, omega_b, alpha_b, a_b */
    for (j = 0; j < width; ++j) x[j] = uni(-10, 10);
  }
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

int main(int argc, char **argv) {
  long n = argc > 1 ? atol(argv[1]) : 1000000, done, k;
  uint64_t digest = UINT64_C(1469598103934665603); /* FNV-1a over the batch results */
  int f, failed = 0;
  static double in[API_MAX_IN][CHUNK * API_MAX_WIDTH], outb[API_MAX_OUT][CHUNK * API_MAX_OUT_WIDTH],
      out1[API_MAX_OUT][API_MAX_OUT_WIDTH];
  double *errs = malloc(sizeof(double) * (size_t)n);
  if (n < 1 || !errs) return 2;
  rng_state = argc > 2 ? strtoull(argv[2], NULL, 0) : UINT64_C(20261216);
  printf("simd_accuracy: %ld states per function, SIMD path %s, bound %.0f eps (forward dynamics %.0f)\n", n,
         slopesim_simd_path(), SIMD_REL_BOUND, SIMD_REL_BOUND_FD);
  for (f = 0; f < (int)(sizeof api_table / sizeof api_table[0]); ++f) {
    const api_fn *fn = &api_table[f];
    double worst = 0, worst_scale = 0, worst_err = 0, scale[API_MAX_OUT], bound;
    long same = 0, status_diff = 0;
    if (!fn->batch) continue;
    /* no SIMD kernels (the identification functions): the batch runs the scalar kernels, so its
     * every sample must be bitwise the one-state call (bound 0); not in the digest, which is the
     * SIMD paths' */
    bound = !fn->simd ? 0.0 : strcmp(fn->name, "forward_dynamics") ? SIMD_REL_BOUND : SIMD_REL_BOUND_FD;
    for (done = 0; done < n; done += CHUNK) {
      const long m = n - done < CHUNK ? n - done : CHUNK;
      const slopesim_real *ip[API_MAX_IN];
      slopesim_real *op[API_MAX_OUT];
      long stride[API_MAX_IN];
      int i, st;
      for (i = 0; i < fn->n_in; ++i) {
        for (k = 0; k < m; ++k) draw(fn->in_name[i], fn->in_kind[i], fn->in_width[i], in[i] + k * fn->in_width[i]);
        ip[i] = in[i];
        stride[i] = fn->in_width[i];
      }
      for (i = 0; i < fn->n_out; ++i) op[i] = outb[i];
      st = fn->batch(m, ip, stride, op);
      if (done == 0) /* each output's typical magnitude: its RMS over this first chunk */
        for (i = 0; i < fn->n_out; ++i) {
          double ss = 0;
          long c = 0;
          for (k = 0; k < m; ++k) {
            const slopesim_real *ik[API_MAX_IN];
            slopesim_real *ok[API_MAX_OUT];
            int ii, j;
            for (ii = 0; ii < fn->n_in; ++ii) ik[ii] = in[ii] + k * fn->in_width[ii];
            for (ii = 0; ii < fn->n_out; ++ii) ok[ii] = out1[ii];
            fn->call(ik, ok, 0);
            for (j = 0; j < fn->out_width[i]; ++j, ++c) ss += out1[i][j] * out1[i][j];
          }
          scale[i] = ss > 0 ? sqrt(ss / (double)c) : 1.0;
        }
      for (k = 0; k < m; ++k) {
        const slopesim_real *ik[API_MAX_IN];
        slopesim_real *ok[API_MAX_OUT];
        double e = 0;
        int bitwise = 1, st1, j;
        for (i = 0; i < fn->n_in; ++i) ik[i] = in[i] + k * fn->in_width[i];
        for (i = 0; i < fn->n_out; ++i) ok[i] = out1[i];
        st1 = fn->call(ik, ok, 0);
        if (st1 != SLOPESIM_OK) ++status_diff; /* ordinary inputs: always OK */
        for (i = 0; i < fn->n_out; ++i) {
          const double *b = outb[i] + k * fn->out_width[i];
          double big = 0, d = 0;
          for (j = 0; j < fn->out_width[i]; ++j) {
            uint64_t bits;
            big = fmax(big, fabs(out1[i][j]));
            d = fmax(d, fabs(b[j] - out1[i][j]));
            bitwise &= memcmp(&b[j], &out1[i][j], sizeof(double)) == 0;
            memcpy(&bits, &b[j], sizeof bits);
            if (fn->simd) digest = (digest ^ bits) * UINT64_C(1099511628211);
          }
          e = fmax(e, big > 0 ? d / big / DBL_EPSILON : (d > 0 ? INFINITY : 0));
        }
        errs[done + k] = e;
        worst = fmax(worst, e);
        for (i = 0; i < fn->n_out; ++i) {
          double d = 0, big = 0;
          for (j = 0; j < fn->out_width[i]; ++j) {
            d = fmax(d, fabs(outb[i][k * fn->out_width[i] + j] - out1[i][j]));
            big = fmax(big, fabs(out1[i][j]));
          }
          worst_scale = fmax(worst_scale, d / scale[i] / DBL_EPSILON);
          worst_err = fmax(worst_err, d / fmax(big, scale[i]) / DBL_EPSILON);
        }
        same += bitwise;
      }
      if (st != SLOPESIM_OK) ++status_diff;
    }
    qsort(errs, (size_t)n, sizeof(double), cmp_double);
    printf("  %-30s err %6.2f | own %8.2f (p99.99 %6.2f) | typ %6.2f eps | bit-identical %5.1f %%%s%s\n",
           fn->name, worst_err, worst, errs[(long)(0.9999 * (double)(n - 1))], worst_scale,
           100.0 * (double)same / (double)n, fn->simd ? "" : " (scalar batch: must be 100 %)",
           worst_err > bound || status_diff || (!fn->simd && same != n) ? "  FAIL" : "");
    failed |= worst_err > bound || status_diff || (!fn->simd && same != n);
  }
  printf("simd_accuracy: digest %016llx (%s)\n", (unsigned long long)digest, slopesim_simd_path());
  free(errs);
  return failed;
}
