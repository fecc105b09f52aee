/* handwritten.c -- see handwritten.h.
 *
 * Derivation (docs/MODEL.md conventions).  Absolute link angles
 * phi1 = q1, phi2 = q1 + q2, phi3 = q1 + q2 + q3; s_k, c_k their sine and
 * cosine; u_k = (c_k, s_k) in the x-z plane.  CoM k = b + sum_{l<k} L_l u_l
 * + c_k u_k.
 *
 * Gravity.  V = -sum_k m_k g^S . p_ck = -sum_k a_k (gx c_k + gz s_k) + const
 * with the first moments a1 = m1 c1 + (m2 + m3) L1, a2 = m2 c2 + m3 L2,
 * a3 = m3 c3.  dV/dphi_k = a_k (gx s_k - gz c_k) =: t_k, and since
 * phi = T q with T lower-triangular ones, G = T^T t: G3 = t3, G2 = t2 + t3,
 * G1 = t1 + t2 + t3.  (g^S_y does no work on the planar chain.)
 *
 * Inertia.  In absolute coordinates T_kin = 1/2 phid^T M phid with
 * M_kk = I_k + m_k c_k^2 + (sum_{j>k} m_j) L_k^2 and, for k < l,
 * M_kl = A_kl cos(phi_l - phi_k), A_kl = a_l L_k (A12 = a2 L1, A13 = a3 L1,
 * A23 = a3 L2).  D = T^T M T, i.e. D_ij = sum_{k>=i, l>=j} M_kl.
 *
 * Coriolis/centrifugal.  Lagrange's equations in phi give
 * h^phi_k = sum_{l != k} A_kl sin(phi_k - phi_l) phid_l^2, and h = T^T h^phi.
 *
 * Relative-angle terms come from the three sin/cos pairs by the
 * angle-difference identities (cos q2 = c2 c1 + s2 s1, sin q2 = s2 c1 - c2 s1,
 * ...), so each function evaluates exactly three sin/cos pairs (six for the
 * gravity update: pitch, roll and swing add three), which GCC fuses into
 * sincos calls.
 */
#include <math.h>

#include "handwritten.h"

enum { M1, M2, M3, C1, C2, C3, L1, L2, L3, I1, I2, I3 };

/* G from the absolute-angle sin/cos and the first moments. */
static void gravity_core(double s1, double c1, double s2, double c2, double s3, double c3,
                         const double p[14], double gx, double gz, double G[3]) {
  const double a1 = p[M1] * p[C1] + (p[M2] + p[M3]) * p[L1];
  const double a2 = p[M2] * p[C2] + p[M3] * p[L2];
  const double a3 = p[M3] * p[C3];
  const double t3 = a3 * (gx * s3 - gz * c3);
  const double t23 = a2 * (gx * s2 - gz * c2) + t3;
  G[0] = a1 * (gx * s1 - gz * c1) + t23;
  G[1] = t23;
  G[2] = t3;
}

void hw_gravity_torque(const double q[3], const double p[14], const double g_s[3], double G[3]) {
  const double phi1 = q[0], phi2 = phi1 + q[1], phi3 = phi2 + q[2];
  gravity_core(sin(phi1), cos(phi1), sin(phi2), cos(phi2), sin(phi3), cos(phi3), p,
               g_s[0], g_s[2], G);
}

void hw_gravity_update(const double q[3], const double p[14], double pitch, double roll,
                       double swing, double g, double G[3]) {
  /* g^S = R_z(swing)^T R_x(-roll) R_y(pitch) (0, 0, -g); only x and z are needed */
  const double sa = sin(pitch), ca = cos(pitch);
  const double gx0 = -g * sa, gy0 = -g * ca * sin(roll);
  const double gx = cos(swing) * gx0 + sin(swing) * gy0;
  const double gz = -g * ca * cos(roll);
  const double phi1 = q[0], phi2 = phi1 + q[1], phi3 = phi2 + q[2];
  gravity_core(sin(phi1), cos(phi1), sin(phi2), cos(phi2), sin(phi3), cos(phi3), p, gx, gz, G);
}

/* D, the joint-space Coriolis/centrifugal torque and G; shared by all_terms and forward dynamics.
 * Every parameter is loaded once and every output stored at the end, so no store can
 * force a reload (D, h, G could alias p as far as the compiler knows). */
static void terms(const double q[3], const double qd[3], const double p[14], const double g_s[3],
                  double D[9], double h[3], double G[3]) {
  const double phi1 = q[0], phi2 = phi1 + q[1], phi3 = phi2 + q[2];
  const double s1 = sin(phi1), c1 = cos(phi1);
  const double s2 = sin(phi2), c2 = cos(phi2);
  const double s3 = sin(phi3), c3 = cos(phi3);
  /* relative angles by identities: 21 = q2, 32 = q3, 31 = q2 + q3 */
  const double cos21 = c2 * c1 + s2 * s1, sin21 = s2 * c1 - c2 * s1;
  const double cos32 = c3 * c2 + s3 * s2, sin32 = s3 * c2 - c3 * s2;
  const double cos31 = c3 * c1 + s3 * s1, sin31 = s3 * c1 - c3 * s1;
  const double m1 = p[M1], m2 = p[M2], m3 = p[M3], r1 = p[C1], r2 = p[C2], r3 = p[C3];
  const double l1 = p[L1], l2 = p[L2], gx = g_s[0], gz = g_s[2];
  const double m23 = m2 + m3;
  const double a1 = m1 * r1 + m23 * l1, a2 = m2 * r2 + m3 * l2, a3 = m3 * r3;
  const double A12 = a2 * l1, A13 = a3 * l1, A23 = a3 * l2;
  const double M11 = p[I1] + m1 * r1 * r1 + m23 * l1 * l1;
  const double M22 = p[I2] + m2 * r2 * r2 + m3 * l2 * l2;
  const double M33 = p[I3] + a3 * r3;
  const double M12 = A12 * cos21, M13 = A13 * cos31, M23 = A23 * cos32;
  const double D23 = M23 + M33;
  const double D22 = M22 + M23 + D23;
  const double D13 = M13 + D23;
  const double D12 = M12 + M13 + D22;
  const double D11 = M11 + M12 + M13 + D12;
  /* absolute rates and the centrifugal torques in phi coordinates */
  const double w1 = qd[0], w2 = w1 + qd[1], w3 = w2 + qd[2];
  const double w1s = w1 * w1, w2s = w2 * w2, w3s = w3 * w3;
  const double k12 = A12 * sin21, k13 = A13 * sin31, k23 = A23 * sin32;
  const double h3 = k13 * w1s + k23 * w2s;
  const double h23 = k12 * w1s - k23 * w3s + h3;
  const double h1 = h23 - k12 * w2s - k13 * w3s;
  /* gravity, as in gravity_core */
  const double t3 = a3 * (gx * s3 - gz * c3);
  const double t23 = a2 * (gx * s2 - gz * c2) + t3;
  const double t123 = a1 * (gx * s1 - gz * c1) + t23;
  D[0] = D11; D[1] = D12; D[2] = D13;
  D[3] = D12; D[4] = D22; D[5] = D23;
  D[6] = D13; D[7] = D23; D[8] = M33;
  h[0] = h1; h[1] = h23; h[2] = h3;
  G[0] = t123; G[1] = t23; G[2] = t3;
}

void hw_all_terms(const double q[3], const double qd[3], const double p[14], const double g_s[3],
                  double D[9], double h[3], double G[3]) {
  terms(q, qd, p, g_s, D, h, G);
}

void hw_forward_dynamics(const double q[3], const double qd[3], const double tau[3],
                         const double p[14], const double g_s[3], double qdd[3]) {
  double D[9], h[3], G[3];
  double r1, d2, r2, r3, l21, l31, l32, b1, b2, b3;
  terms(q, qd, p, g_s, D, h, G);
  /* D = L diag(d) L^T; three divisions */
  r1 = 1.0 / D[0];
  l21 = D[1] * r1;
  l31 = D[2] * r1;
  d2 = D[4] - l21 * D[1];
  r2 = 1.0 / d2;
  l32 = (D[5] - l31 * D[1]) * r2;
  r3 = 1.0 / (D[8] - l31 * D[2] - l32 * l32 * d2);
  /* L y = b, then L^T x = y / d */
  b1 = tau[0] - h[0] - G[0];
  b2 = tau[1] - h[1] - G[1] - l21 * b1;
  b3 = (tau[2] - h[2] - G[2] - l31 * b1 - l32 * b2) * r3;
  b2 = b2 * r2 - l32 * b3;
  qdd[2] = b3;
  qdd[1] = b2;
  qdd[0] = b1 * r1 - l21 * b2 - l31 * b3;
}
