/* hosted_main.c -- runs a host C test program (tests/c/test_api.c, fuzz_api.c, float_accuracy.c,
 * test_rls.c) bare-metal: the test's main is compiled as test_main (-Dmain=test_main) and called
 * from here with the command-line argument TEST_ARG (a string macro, optional), after newlib's
 * semihosting C library (librdimon: printf and exit through the debugger) is initialised.
 * startup.c calls this main() and reports its return value as the exit status. */
int test_main(int argc, char **argv);
extern void initialise_monitor_handles(void);
int main(void);

int main(void) {
  static char name[] = "slopesim-test";
#ifdef TEST_ARG
  static char arg[] = TEST_ARG;
  static char *argv[] = {name, arg, 0};
#else
  static char *argv[] = {name, 0};
#endif
  initialise_monitor_handles();
  return test_main((int)(sizeof argv / sizeof argv[0]) - 1, argv);
}
