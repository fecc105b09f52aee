/* semihost.c -- ARM semihosting: SYS_WRITE0 (0x04) and SYS_EXIT_EXTENDED (0x20),
 * no libc needed.  See semihost.h. */
#include <stdint.h>
#include "semihost.h"

static uintptr_t sh_call(uintptr_t op, const void *arg) {
  register uintptr_t r0 __asm("r0") = op;
  register const void *r1 __asm("r1") = arg;
  __asm volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

void sh_write0(const char *s) { (void)sh_call(0x04u, s); }

void sh_exit(int status) {
  /* ADS_Stopped_ApplicationExit with the status as subcode (QEMU: the exit code) */
  uintptr_t block[2];
  block[0] = 0x20026u;
  block[1] = (uintptr_t)status;
  (void)sh_call(0x20u, block);
  /* a host without SYS_EXIT_EXTENDED: plain SYS_EXIT (status 0 / 1) */
  (void)sh_call(0x18u, (const void *)(status == 0 ? 0x20026u : 0x20023u));
  for (;;) {}
}
