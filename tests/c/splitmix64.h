/* splitmix64.h -- the C tests' random numbers: a tiny, well-mixed, fully specified generator
 * (the same stream on every platform).  Header-only, static. */
#ifndef SLOPESIM_TEST_SPLITMIX64_H
#define SLOPESIM_TEST_SPLITMIX64_H

#include <stdint.h>

static uint64_t splitmix64(uint64_t *state) {
  uint64_t z = (*state += UINT64_C(0x9E3779B97F4A7C15));
  z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
  z = (z ^ (z >> 27)) * UINT64_C(0x94D049BB133111EB);
  return z ^ (z >> 31);
}

#endif /* SLOPESIM_TEST_SPLITMIX64_H */
