/* size_probe.c -- links one public function (PROBE = 1..8) or none (PROBE = 0) with
 * --gc-sections, so that `size` minus the PROBE = 0 image is the code a firmware pays for
 * that function alone (the library part, libm and the compiler's helpers).  make embedded-test. */
#include "slopesim.h"
#include "semihost.h"

static volatile slopesim_real in[64];
static slopesim_real o[64];

int main(void) {
  slopesim_real x[64];
  int i, st = 0;
  for (i = 0; i < 64; ++i) x[i] = in[i];
#if PROBE == 1
  st = slopesim_gravity_torque(x, x + 3, x + 20, o);
#elif PROBE == 2
  st = slopesim_all_terms(x, x + 3, x + 6, x + 23, o, o + 9, o + 12);
#elif PROBE == 3
  st = slopesim_forward_dynamics(x, x + 3, x + 6, x + 9, x + 26, o);
#elif PROBE == 4
  st = slopesim_gravity_update(x, x + 3, x[20], x[21], x[22], x[23], o, o + 3);
#elif PROBE == 5
  st = slopesim_inverse_kinematics(x, x[2], x + 3, SLOPESIM_BRANCH_UP, o);
#elif PROBE == 6
  st = slopesim_all_terms_batch(4, x, 3, x + 3, 3, x + 6, 0, x + 23, 3, o, o + 9, o + 12);
#elif PROBE == 7
  {
    static struct slopesim_gravity_rls r;
    st = slopesim_gravity_rls_init(&r, 0, x + 6, x[0]);
    st |= slopesim_gravity_rls_update(&r, x, x + 3, x + 12, x + 15);
    st |= slopesim_gravity_rls_predict(&r, x, x + 3, o, o + 3);
  }
#elif PROBE == 8
  st = slopesim_regressor(x, x + 3, x + 6, x + 9, x + 26, o);
#endif
  in[0] = x[0] + o[0];
  return st;
}
