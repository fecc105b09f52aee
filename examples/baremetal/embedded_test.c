/* embedded_test.c -- the slopesim C library on a bare-metal Cortex-M (QEMU) and on the host.
 *
 * For the first NCASE reference cases of tests/c/reference_vectors.h (E20 parameters, q within
 * the joint limits) it calls slopesim_gravity_torque, slopesim_all_terms,
 * slopesim_forward_dynamics, slopesim_gravity_update and slopesim_inverse_kinematics, prints
 * every output as its IEEE bit pattern (lines "R <function>.<output> <case> <index> <hex>",
 * 8 hex digits in a float build, 16 in double) for compare.c to diff against the host build,
 * checks each output against the CasADi/Python reference (largest-entry relative error; IK
 * weighted by |sin q2| as in test_api.c / float_accuracy.c), and, built with
 * -DSLOPESIM_BAREMETAL, measures instructions per call with the SysTick timer (lines
 * "B <function> <instructions x 10>") and the stack depth of each call by painting the stack
 * (lines "K <function> <bytes>").
 *
 * The instruction counts are meaningful only under QEMU's -icount shift=0 (virtual time = one
 * nanosecond per executed instruction): SysTick then counts instructions, and the loop
 * calibrate() times, of exactly two instructions per pass, gives instructions per tick.  They
 * are QEMU instruction counts, NOT cycles of a real core (no pipeline, cache, wait states or
 * multi-cycle divides/FP in QEMU's model).
 *
 * Exit status 0 if every call returned SLOPESIM_OK within its tolerance, 1 otherwise.
 * No printf, no malloc, no libc except libm (pulled in by the library). */
#include <stdint.h>
#include <string.h>
#include "slopesim.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-const-variable"
#pragma GCC diagnostic ignored "-Wunused-variable"
#include "reference_vectors.h"
#pragma GCC diagnostic pop

#ifdef SLOPESIM_BAREMETAL
#  include "semihost.h"
static void out(const char *s) { sh_write0(s); }
#else
#  include <stdio.h>
static void out(const char *s) { fputs(s, stdout); }
#endif

#define NCASE 8
#define NQ SLOPESIM_NQ
#define NP SLOPESIM_NP

/* tolerance against the references: as test_api.c in double; float: ~10x the largest error the
 * docs' table (float_accuracy.c, 32 reference cases within the limits) measured */
#define TOL (sizeof(slopesim_real) == 8 ? 1e-12 : 2e-5)

static int failures;
static char line[160];
static size_t pos;

static void put_s(const char *s) { while (*s && pos + 1 < sizeof line) line[pos++] = *s++; }
static void put_c(char c) { if (pos + 1 < sizeof line) line[pos++] = c; }
static void put_u(unsigned long v) {
  char b[24];
  int n = 0;
  do { b[n++] = (char)('0' + v % 10u); v /= 10u; } while (v);
  while (n) put_c(b[--n]);
}
static void put_hex(uint64_t v, int digits) {
  int i;
  for (i = digits - 1; i >= 0; --i) put_c("0123456789abcdef"[(v >> (4 * i)) & 0xfu]);
}
/* x >= 0 as d.dde[+-]xx, without printf */
static void put_e(double x) {
  int e = 0;
  unsigned long m;
  if (!(x == x)) { put_s("nan"); return; }
  if (x > 1e300) { put_s("inf"); return; }
  if (x == 0) { put_s("0"); return; }
  while (x >= 10) { x /= 10; ++e; }
  while (x < 1) { x *= 10; --e; }
  m = (unsigned long)(x * 100 + 0.5);
  if (m >= 1000) { m /= 10; ++e; }
  put_c((char)('0' + m / 100)); put_c('.'); put_c((char)('0' + m / 10 % 10)); put_c((char)('0' + m % 10));
  put_c('e'); put_c(e < 0 ? '-' : '+');
  if (e < 0) e = -e;
  put_c((char)('0' + e / 10)); put_c((char)('0' + e % 10));
}
static void flush(void) { put_c('\n'); line[pos] = 0; out(line); pos = 0; }

static uint64_t bits(slopesim_real x) {
  if (sizeof x == 8) { uint64_t u; memcpy(&u, &x, 8); return u; }
  else { uint32_t u; memcpy(&u, &x, 4); return u; }
}

static double fabs_d(double x) { return x < 0 ? -x : x; }

/* print n outputs and check them against the reference r (largest-entry relative error,
 * times weight); keeps the worst error per output in worst[] */
#define NOUT 11
static const char *const out_names[NOUT] = {"G.G", "all_terms.D", "all_terms.h", "all_terms.G",
  "forward_dynamics.qdd", "gravity_update.G", "gravity_update.g_s", "inverse_kinematics.q",
  "status", "", ""};
static double worst[NOUT];

static void result(int which, int k, const slopesim_real *c, const double *r, int n, double weight) {
  int i;
  double e = 0, m = 0;
  for (i = 0; i < n; ++i) {
    double d = fabs_d((double)c[i] - r[i]);
    if (!(d <= e)) e = d;  /* NaN-propagating max */
    if (fabs_d(r[i]) > m) m = fabs_d(r[i]);
    put_s("R "); put_s(out_names[which]); put_c(' '); put_u((unsigned long)k); put_c(' ');
    put_u((unsigned long)i); put_c(' '); put_hex(bits(c[i]), 2 * (int)sizeof(slopesim_real)); flush();
  }
  e = e / m * weight;
  if (!(e <= worst[which])) worst[which] = e;
  if (!(e <= TOL)) {
    ++failures;
    put_s("FAIL: "); put_s(out_names[which]); put_s(" case "); put_u((unsigned long)k);
    put_s(" relative error "); put_e(e); flush();
  }
}

static void status(const char *what, int k, int st) {
  if (st == SLOPESIM_OK) return;
  ++failures;
  put_s("FAIL: "); put_s(what); put_s(" case "); put_u((unsigned long)k); put_s(": ");
  put_s(slopesim_status_string(st)); flush();
}

static void load(slopesim_real *dst, const double *src, int n) {
  int i;
  for (i = 0; i < n; ++i) dst[i] = (slopesim_real)src[i];
}

/* |sin q2| for the IK weight, without libm in the test: q2 within the joint limits (|q2| < 3) */
static double abs_sin(double x) {
  double x2, s;
  x = fabs_d(x);
  if (x > 1.5707963267948966) x = 3.141592653589793 - x;
  x2 = x * x;
  s = x * (1 - x2 / 6 * (1 - x2 / 20 * (1 - x2 / 42 * (1 - x2 / 72 * (1 - x2 / 110)))));
  return s;
}

static void run_case(int k) {
  slopesim_real q[NQ], qd[NQ], tau[NQ], p[NP], gs[3], G[NQ], D[9], h[NQ], qdd[NQ], gs_u[3], xt[2], qi[NQ];
  slopesim_real pitch, roll, swing, g, phi;
  int branch;
  load(q, ref_in_q + 3 * k, 3);
  load(qd, ref_in_qd + 3 * k, 3);
  load(tau, ref_in_tau + 3 * k, 3);
  load(p, ref_in_p + NP * k, NP);
  load(gs, ref_in_g_s + 3 * k, 3);
  pitch = (slopesim_real)ref_in_pitch[k];
  roll = (slopesim_real)ref_in_roll[k];
  swing = (slopesim_real)ref_in_swing[k];
  g = (slopesim_real)ref_in_g[k];

  status("gravity_torque", k, slopesim_gravity_torque(q, p, gs, G));
  result(0, k, G, ref_gravity_torque_G + 3 * k, 3, 1);
  status("all_terms", k, slopesim_all_terms(q, qd, p, gs, D, h, G));
  result(1, k, D, ref_all_terms_D + 9 * k, 9, 1);
  result(2, k, h, ref_all_terms_h + 3 * k, 3, 1);
  result(3, k, G, ref_all_terms_G + 3 * k, 3, 1);
  status("forward_dynamics", k, slopesim_forward_dynamics(q, qd, tau, p, gs, qdd));
  result(4, k, qdd, ref_forward_dynamics_qdd + 3 * k, 3, 1);
  status("gravity_update", k, slopesim_gravity_update(q, p, pitch, roll, swing, g, G, gs_u));
  result(5, k, G, ref_gravity_update_G + 3 * k, 3, 1);
  result(6, k, gs_u, ref_gravity_update_g_s + 3 * k, 3, 1);
  /* IK of the reference tool pose, on the branch of the reference q2 */
  load(xt, ref_tool_kinematics_x_tool + 2 * k, 2);
  phi = (slopesim_real)ref_tool_kinematics_phi_tool[k];
  branch = ref_in_q[3 * k + 1] <= 0 ? SLOPESIM_BRANCH_UP : SLOPESIM_BRANCH_DOWN;
  status("inverse_kinematics", k, slopesim_inverse_kinematics(xt, phi, p, branch, qi));
  {
    /* the error weighted as in test_api.c (double: tolerance max(TOL, 0.1 TOL / |sin q2|)) and
     * in float_accuracy.c (float: error times |sin q2|): the IK is ill-conditioned as q2 -> 0 */
    double s = abs_sin(ref_in_q[3 * k + 1]);
    double w = sizeof(slopesim_real) == 8 ? (s > 0.1 ? 1 : s / 0.1) : s;
    result(7, k, qi, (branch == SLOPESIM_BRANCH_UP ? ref_inverse_kinematics_up_q : ref_inverse_kinematics_down_q) + 3 * k,
           3, w);
  }
}

#ifdef SLOPESIM_BAREMETAL
/* ---------------------------------------------------------------- instruction counts (QEMU -icount) */
#define SYST_CSR (*(volatile uint32_t *)0xE000E010u)
#define SYST_RVR (*(volatile uint32_t *)0xE000E014u)
#define SYST_CVR (*(volatile uint32_t *)0xE000E018u)
#define NREP 64u
#define NCAL 200000u

static uint32_t elapsed(uint32_t t0, uint32_t t1) { return (t0 - t1) & 0xFFFFFFu; }  /* counts down */

static volatile slopesim_real sink;
static slopesim_real bq[NQ], bqd[NQ], btau[NQ], bp[NP], bgs[3], bG[NQ], bD[9], bh[NQ], bqdd[NQ], bxt[2], bqi[NQ];
static slopesim_real bphi;
/* batches of NB samples (the reference state repeated) and one RLS state */
#define NBATCH 8
static slopesim_real Bq[NQ * NBATCH], Bqd[NQ * NBATCH], Btau[NQ * NBATCH], Bp[NP * NBATCH], Bgs[3 * NBATCH];
static slopesim_real BG[NQ * NBATCH], BD[9 * NBATCH], Bh[NQ * NBATCH], Bqdd[NQ * NBATCH];
static struct slopesim_gravity_rls rls;
static slopesim_real rls_beta0[SLOPESIM_NBASE_G], rls_P0[SLOPESIM_NBASE_G], rls_sd[NQ], rls_G[NQ], rls_Gsd[NQ];

static __attribute__((noinline)) void nop_call(void) { __asm volatile("" ::: "memory"); }
static __attribute__((noinline)) void G_call(void) { (void)slopesim_gravity_torque(bq, bp, bgs, bG); }
static __attribute__((noinline)) void all_terms_call(void) { (void)slopesim_all_terms(bq, bqd, bp, bgs, bD, bh, bG); }
static __attribute__((noinline)) void fd_call(void) { (void)slopesim_forward_dynamics(bq, bqd, btau, bp, bgs, bqdd); }
static __attribute__((noinline)) void update_call(void) {
  (void)slopesim_gravity_update(bq, bp, (slopesim_real)0.1, (slopesim_real)0.05, (slopesim_real)0.3,
                                (slopesim_real)9.81, bG, bgs);
}
static __attribute__((noinline)) void ik_call(void) {
  (void)slopesim_inverse_kinematics(bxt, bphi, bp, SLOPESIM_BRANCH_UP, bqi);
}
static __attribute__((noinline)) void G_batch_call(void) {
  (void)slopesim_gravity_torque_batch(NBATCH, Bq, NQ, Bp, NP, Bgs, 3, BG);
}
static __attribute__((noinline)) void all_terms_batch_call(void) {
  (void)slopesim_all_terms_batch(NBATCH, Bq, NQ, Bqd, NQ, Bp, NP, Bgs, 3, BD, Bh, BG);
}
static __attribute__((noinline)) void fd_batch_call(void) {
  (void)slopesim_forward_dynamics_batch(NBATCH, Bq, NQ, Bqd, NQ, Btau, NQ, Bp, NP, Bgs, 3, Bqdd);
}
static __attribute__((noinline)) void rls_update_call(void) { (void)slopesim_gravity_rls_update(&rls, bq, bgs, btau, rls_sd); }
static __attribute__((noinline)) void rls_predict_call(void) {
  (void)slopesim_gravity_rls_predict(&rls, bq, bgs, rls_G, rls_Gsd);
}

static void bench_line(const char *name, uint32_t ticks, uint32_t empty, uint32_t cal) {
  /* instructions x 10 per call = (ticks - empty) * (2 NCAL / cal) / NREP * 10 */
  uint64_t t = ticks > empty ? ticks - empty : 0;
  uint64_t x10 = (t * 2u * NCAL * 10u + (uint64_t)cal * NREP / 2u) / ((uint64_t)cal * NREP);
  put_s("B "); put_s(name); put_c(' '); put_u((unsigned long)x10); flush();
}

/* stack by painting: measure() fills the free stack below its own stack pointer with a pattern,
 * calls f (a one-line wrapper of one library call), and finds the lowest word changed: the stack
 * the call really touched, libm included, plus the wrapper's own push (8 bytes; nop_call, a
 * wrapper that touches nothing, is the baseline).  It can be less than the sum of the
 * -fstack-usage frames along the call chain: space a frame reserves but never writes. */
#define PAINT_WORDS 4096u
#define PATTERN 0xC5A5C5A5u
static __attribute__((noinline)) uint32_t measure(void (*f)(void)) {
  uint32_t *sp, i, depth = 0;
  volatile uint32_t *b;
  __asm volatile("mov %0, sp" : "=r"(sp));
  b = sp;
  for (i = 1; i <= PAINT_WORDS; ++i) b[-(int32_t)i] = PATTERN;
  f();
  for (i = PAINT_WORDS; i >= 1; --i)
    if (b[-(int32_t)i] != PATTERN) { depth = 4u * i; break; }
  return depth;
}
static void stack_line(const char *name, uint32_t depth, uint32_t base) {
  put_s("K "); put_s(name); put_c(' '); put_u((unsigned long)(depth - base));
  if (depth >= 4u * PAINT_WORDS) put_s(" (at least: the painted area is exhausted)");
  flush();
}

static void bench(void) {
  uint32_t t0, cal, empty, tk;
  uint32_t n = NCAL, i;
  SYST_RVR = 0xFFFFFFu;
  SYST_CVR = 0;
  SYST_CSR = 5u;  /* enable, processor clock, no interrupt */
  /* calibration: NCAL passes of exactly two instructions */
  t0 = SYST_CVR;
  __asm volatile("1: subs %0, %0, #1\n\tbne 1b" : "+r"(n) :: "cc");
  cal = elapsed(t0, SYST_CVR);
  put_s("B calibration_instructions_per_tick_x1000 ");
  put_u((unsigned long)((2000ull * NCAL + cal / 2u) / (cal ? cal : 1u))); flush();
  if (cal == 0) { put_s("FAIL: SysTick does not count"); flush(); ++failures; return; }

  load(bq, ref_in_q, 3); load(bqd, ref_in_qd, 3); load(btau, ref_in_tau, 3); load(bp, ref_in_p, NP);
  load(bgs, ref_in_g_s, 3); load(bxt, ref_tool_kinematics_x_tool, 2);
  bphi = (slopesim_real)ref_tool_kinematics_phi_tool[0];
  for (i = 0; i < NBATCH; ++i) {
    load(Bq + NQ * i, ref_in_q, 3); load(Bqd + NQ * i, ref_in_qd, 3); load(Btau + NQ * i, ref_in_tau, 3);
    load(Bp + NP * i, ref_in_p, NP); load(Bgs + 3 * i, ref_in_g_s, 3);
  }
  for (i = 0; i < SLOPESIM_NBASE_G; ++i) rls_beta0[i] = 0, rls_P0[i] = (slopesim_real)1e4;
  for (i = 0; i < NQ; ++i) rls_sd[i] = 50;
  if (slopesim_gravity_rls_init(&rls, rls_beta0, rls_P0, (slopesim_real)0.999) != SLOPESIM_OK) {
    put_s("FAIL: slopesim_gravity_rls_init"); flush(); ++failures; return;
  }

  t0 = SYST_CVR;
  for (i = 0; i < NREP; ++i) __asm volatile("" ::: "memory");
  empty = elapsed(t0, SYST_CVR);
#define BENCH(name, call) \
  t0 = SYST_CVR; \
  for (i = 0; i < NREP; ++i) { (void)(call); __asm volatile("" ::: "memory"); } \
  tk = elapsed(t0, SYST_CVR); \
  bench_line(name, tk, empty, cal)
  BENCH("gravity_torque", slopesim_gravity_torque(bq, bp, bgs, bG));
  BENCH("all_terms", slopesim_all_terms(bq, bqd, bp, bgs, bD, bh, bG));
  BENCH("forward_dynamics", slopesim_forward_dynamics(bq, bqd, btau, bp, bgs, bqdd));
  BENCH("gravity_update", slopesim_gravity_update(bq, bp, (slopesim_real)0.1, (slopesim_real)0.05, (slopesim_real)0.3, (slopesim_real)9.81, bG, bgs));
  BENCH("inverse_kinematics", slopesim_inverse_kinematics(bxt, bphi, bp, SLOPESIM_BRANCH_UP, bqi));
  /* batches: instructions per call of NBATCH samples (the per-sample cost is a tenth of the line /
   * NBATCH); the RLS: one 3-torque hold per update (the state evolves over the repetitions) */
  BENCH("gravity_torque_batch_8", slopesim_gravity_torque_batch(NBATCH, Bq, NQ, Bp, NP, Bgs, 3, BG));
  BENCH("all_terms_batch_8", slopesim_all_terms_batch(NBATCH, Bq, NQ, Bqd, NQ, Bp, NP, Bgs, 3, BD, Bh, BG));
  BENCH("forward_dynamics_batch_8",
        slopesim_forward_dynamics_batch(NBATCH, Bq, NQ, Bqd, NQ, Btau, NQ, Bp, NP, Bgs, 3, Bqdd));
  BENCH("gravity_rls_update", slopesim_gravity_rls_update(&rls, bq, bgs, btau, rls_sd));
  BENCH("gravity_rls_predict", slopesim_gravity_rls_predict(&rls, bq, bgs, rls_G, rls_Gsd));
  sink = bG[0] + bqdd[0] + bqi[0] + bh[0] + bD[0];
  SYST_CSR = 0;

  /* stack depth of each call */
  {
    uint32_t base = measure(nop_call);
    stack_line("gravity_torque", measure(G_call), base);
    stack_line("all_terms", measure(all_terms_call), base);
    stack_line("forward_dynamics", measure(fd_call), base);
    stack_line("gravity_update", measure(update_call), base);
    stack_line("inverse_kinematics", measure(ik_call), base);
    stack_line("gravity_torque_batch", measure(G_batch_call), base);
    stack_line("all_terms_batch", measure(all_terms_batch_call), base);
    stack_line("forward_dynamics_batch", measure(fd_batch_call), base);
    stack_line("gravity_rls_update", measure(rls_update_call), base);
    stack_line("gravity_rls_predict", measure(rls_predict_call), base);
  }
}
#endif

int main(void) {
  int k, j;
  put_s(sizeof(slopesim_real) == 8 ? "slopesim embedded test: double" : "slopesim embedded test: float");
  flush();
  if (slopesim_real_size() != (int)sizeof(slopesim_real)) {
    put_s("FAIL: slopesim_real_size() does not match this build"); flush();
    return 1;
  }
  for (k = 0; k < NCASE; ++k) run_case(k);
  for (j = 0; j < 8; ++j) {
    put_s("E "); put_s(out_names[j]); put_s(" worst relative error vs reference "); put_e(worst[j]);
    flush();
  }
#ifdef SLOPESIM_BAREMETAL
  bench();
#endif
  put_s(failures ? "FAIL: " : "PASS: "); put_u((unsigned long)failures);
  put_s(" failures, "); put_u(NCASE); put_s(" cases, 5 functions"); flush();
  return failures ? 1 : 0;
}
