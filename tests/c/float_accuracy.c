/* float_accuracy.c -- accuracy of the single-precision library against the double reference.
 *
 *   make lib PRECISION=float
 *   cc -std=c99 -DSLOPESIM_REAL=float -Dcasadi_real=float -Ibuild/lib-float -Itests/c \
 *      tests/c/float_accuracy.c build/lib-float/libslopesim.a -lm -o float_accuracy
 *
 * Approach: this program is compiled with slopesim_real = float and linked
 * against the float library (build/lib-float, `make lib PRECISION=float`); the
 * double references are the CasADi/Python vectors of reference_vectors.h (plain
 * double arrays), so no double build of the library is linked in and no symbol
 * is renamed.  Every public function is called on every reference case with
 * its inputs rounded to float.
 *
 * Error measure, per output array and case, norm-wise (scaled by the output's
 * largest reference magnitude, so that an entry that is zero in exact
 * arithmetic does not give an infinite relative error):
 *     err = max_i |float_i - double_i| / max_i |double_i|
 * It includes the rounding of the inputs to float, which is the error a float
 * user sees.  Reported separately:
 *   "limits": cases 0 .. REF_N_LIMITS-1 (E20 and random parameters, q within
 *             the joint limits, |qd| <= 2 rad/s): the bound below applies;
 *   "wide":   q in [-pi, pi] and two cases with |q| ~ 50-100 rad, whose float
 *             representation alone is off by up to 4e-6 rad: printed, and
 *             held to the looser WIDE_BOUND.
 * Bounds, set from the measured maxima (gcc 12, x86-64, this reference set)
 * with a margin of about 4x:
 *   BOUND      = 1e-5 for the "limits" cases of every function (measured
 *                max 2.2e-6: h and C, 2.0e-6: V, 8e-7: T, 5e-7: qdd,
 *                <= 3.5e-7 for the rest);
 *   WIDE_BOUND = 1e-4 for the wide cases (measured max 8.5e-6, qdd at
 *                |q| ~ 100 rad);
 *   the IK near the stretched/folded singularity is ill-conditioned
 *   (dq ~ dx / |sin q2|: case 10 has q2 = 5e-4 rad and a float error of
 *   3e-4 that no implementation could avoid), so its error is held to BOUND
 *   after multiplying by |sin q2| of the reference (printed: raw and scaled).
 * forward_dynamics amplifies the float rounding by the condition number of D;
 * its measured error here is small, but embedded users with very light tool
 * links should expect more.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "slopesim.h"
#include "api_table.h"
#include "reference_vectors.h"
#include "reference_lookup.h"

typedef char float_accuracy_needs_float[(sizeof(slopesim_real) == sizeof(float)) ? 1 : -1];

#define BOUND 1e-5
#define WIDE_BOUND 1e-4


static double rel_err(const slopesim_real *got, const double *ref, int n) {
  double scale = 0, e = 0;
  int i;
  for (i = 0; i < n; ++i)
    if (fabs(ref[i]) > scale) scale = fabs(ref[i]);
  if (scale == 0) scale = 1;
  for (i = 0; i < n; ++i) {
    double d = fabs((double)got[i] - ref[i]);
    if (!(d <= e)) e = d;
  }
  e /= scale;
  return e != e ? INFINITY : e;
}

int main(void) {
  int f_i, j, k, aux, failed = 0;
  printf("float_accuracy: single-precision library (slopesim_real_size() = %d) vs double references\n",
         slopesim_real_size());
  if (slopesim_real_size() != 4) {
    printf("FAIL: the library is not the float build\n");
    return 1;
  }
  printf("  %-30s %-9s %12s %12s %10s\n", "function", "output", "max (limits)", "max (wide)", "bound");
  for (f_i = 0; f_i < API_N_FN; ++f_i) {
    const api_fn *f = &api_table[f_i];
    for (aux = 0; aux < (f->kind == API_IK ? 2 : 1); ++aux) {
      double worst[API_MAX_OUT][2], worst_scaled[2] = {0, 0};
      int worst_case[API_MAX_OUT][2];
      memset(worst, 0, sizeof worst);
      memset(worst_case, 0, sizeof worst_case);
      for (k = 0; k < REF_N; ++k) {
        slopesim_real in_buf[API_MAX_IN][API_MAX_WIDTH], out_buf[API_MAX_OUT][9];
        const slopesim_real *in[API_MAX_IN];
        slopesim_real *out[API_MAX_OUT];
        int i, e, st, wide = k >= REF_N_LIMITS;
        for (i = 0; i < f->n_in; ++i) {
          const double *r = ref_input(f->in_name[i]) + (long)k * f->in_width[i];
          for (e = 0; e < f->in_width[i]; ++e) in_buf[i][e] = (slopesim_real)r[e];
          in[i] = in_buf[i];
        }
        for (j = 0; j < f->n_out; ++j) out[j] = out_buf[j];
        st = f->call(in, out, aux);
        if (st != SLOPESIM_OK) {
          printf("FAIL %s case %d: status %d (%s)\n", f->name, k, st, slopesim_status_string(st));
          failed = 1;
          continue;
        }
        for (j = 0; j < f->n_out; ++j) {
          double err = rel_err(out[j], ref_output(f, j, aux) + (long)k * f->out_width[j], f->out_width[j]);
          if (err > worst[j][wide]) {
            worst[j][wide] = err;
            worst_case[j][wide] = k;
          }
          if (f->kind == API_IK) {  /* conditioning-scaled: times |sin q2| of the reference */
            double scaled = err * fabs(sin(ref_output(f, j, aux)[3 * k + 1]));
            if (scaled > worst_scaled[wide]) worst_scaled[wide] = scaled;
          }
        }
      }
      for (j = 0; j < f->n_out; ++j) {
        int bad;
        const char *label = f->kind == API_IK ? (aux ? "inverse_kinematics (down)" : "inverse_kinematics (up)")
                                              : f->name;
        if (f->kind == API_IK) {
          bad = worst_scaled[0] > BOUND || worst_scaled[1] > WIDE_BOUND;
          printf("  %-30s %-9s %12.3g %12.3g %10s  (times |sin q2|: %.3g, %.3g) %s (cases %d, %d)\n", label,
                 f->out_name[j], worst[j][0], worst[j][1], "scaled", worst_scaled[0], worst_scaled[1],
                 bad ? "FAIL" : "ok", worst_case[j][0], worst_case[j][1]);
        } else {
          bad = worst[j][0] > BOUND || worst[j][1] > WIDE_BOUND;
          printf("  %-30s %-9s %12.3g %12.3g %10.0e  %s (cases %d, %d)\n", label, f->out_name[j], worst[j][0],
                 worst[j][1], BOUND, bad ? "FAIL" : "ok", worst_case[j][0], worst_case[j][1]);
        }
        failed |= bad;
      }
    }
  }
  printf("float_accuracy: %s (bounds: %g, wide cases %g; norm-wise relative; IK scaled by |sin q2|)\n",
         failed ? "FAILED" : "ok", BOUND, WIDE_BOUND);
  return failed;
}
