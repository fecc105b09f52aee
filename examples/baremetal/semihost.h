/* semihost.h -- the three ARM semihosting calls the bare-metal test needs
 * (bkpt 0xab; QEMU: -semihosting-config enable=on,target=native).
 * A real board without a debugger attached would stop at the bkpt: replace
 * these by a UART driver there. */
#ifndef SLOPESIM_SEMIHOST_H
#define SLOPESIM_SEMIHOST_H
void sh_write0(const char *s);          /* SYS_WRITE0: a NUL-terminated string to the host console */
void sh_exit(int status) __attribute__((noreturn));  /* SYS_EXIT_EXTENDED: QEMU exits with status */
#endif
