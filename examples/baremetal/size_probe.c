/* size_probe.c -- links one public function (PROBE = 1..5) or none (PROBE = 0) with
 * --gc-sections, so that `size` minus the PROBE = 0 image is the code a firmware pays for
 * that function alone (the library part, libm and the compiler's helpers).  make embedded-test. */
#include "slopesim.h"
#include "semihost.h"

static volatile slopesim_real in[32];
static slopesim_real o[32];

int main(void) {
  slopesim_real x[32];
  int i, st = 0;
  for (i = 0; i < 32; ++i) x[i] = in[i];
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
#endif
  in[0] = x[0] + o[0];
  return st;
}
