/* handwritten.h -- the arm's G and D, h, G written by hand, as a speed yardstick.
 *
 * Same conventions, parameter layout and outputs as the generated public API
 * (slopesim/csrc/api/slopesim.h, docs/MODEL.md): q relative joint angles [rad],
 * p[14] = (m1, m2, m3, c1, c2, c3, L1, L2, L3, I1, I2, I3, bx, bz), g_s the
 * gravity vector in the swing frame, D column-major.  Unlike the public API
 * these functions check nothing and return nothing: they are the arithmetic a
 * careful person would write by hand (three sin/cos pairs of the absolute link
 * angles, angle-difference identities for everything relative), used by
 * bench/c_loop.c to judge the generated code.  Not part of the library.
 */
#ifndef SLOPESIM_BENCH_HANDWRITTEN_H
#define SLOPESIM_BENCH_HANDWRITTEN_H

/* G(q; g^S) = dV/dq. */
void hw_gravity_torque(const double q[3], const double p[14], const double g_s[3], double G[3]);

/* Gravity-only update: g^S from R_B^W = R_y(-pitch) R_x(roll) and the swing angle, then G. */
void hw_gravity_update(const double q[3], const double p[14], double pitch, double roll,
                       double swing, double g, double G[3]);

/* D (column-major), h (Coriolis/centrifugal, no gravity) and G. */
void hw_all_terms(const double q[3], const double qd[3], const double p[14], const double g_s[3],
                  double D[9], double h[3], double G[3]);

/* qdd = D^-1 (tau - h - G) by an LDL^T factorisation of the 3x3 D. */
void hw_forward_dynamics(const double q[3], const double qd[3], const double tau[3],
                         const double p[14], const double g_s[3], double qdd[3]);

/* G over n samples (q, g_s, G contiguous rows of 3; one p), by hand with AVX2 and glibc's
 * vector sin/cos (bench/handwritten_simd.c): the limit of a batch.  hw_simd_available() tells
 * whether this CPU and build run it (else it is the scalar loop). */
int hw_simd_available(void);
void hw_gravity_torque_batch_avx2(long n, const double *q, const double p[14], const double *g_s, double *G);

#endif
