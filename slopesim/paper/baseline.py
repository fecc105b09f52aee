"""A plain NumPy/Python implementation of the same equations, one state per call.

This is the kind of code the paper timed (Table 7: "the current Python
implementation"): straightforward per-sample NumPy, no code generation.  It
serves as the ``python_baseline`` of the runtime comparison and is checked
against the independent reference like every other path.

- ``gravity_update(q, pitch, roll, params)``: g^S from the attitude, then
  G = -sum_k m_k J_ck^T g^S (eq. 4);
- ``full_terms(q, qd, pitch, roll, params)``: D = sum_k (m_k J_ck^T J_ck + I_k a_k a_k^T),
  h = sum_k m_k J_ck^T (J_ck_dot qd), and G; ``all_terms(q, qd, g_s, params)`` is the
  same for a given swing-frame gravity vector;
- ``forward_dynamics(q, qd, tau, g_s, params)``: qdd = D^-1 (tau - h - G) by
  ``numpy.linalg.solve``;
- ``closed_form_ik``: the two-link solution plus the tool angle.
"""

import math

import numpy as np

__all__ = ["gravity_update", "full_terms", "all_terms", "forward_dynamics", "closed_form_ik"]


def _chain(q, params):
    """Absolute angles, link directions u, their normals n, and the CoM Jacobians (3 x 2 x 3)."""
    phi = np.cumsum(q)
    u = np.stack([np.cos(phi), np.sin(phi)], axis=1)   # along each link (x, z)
    n = np.stack([-np.sin(phi), np.cos(phi)], axis=1)  # d u / d phi
    L, c = params.length, params.com
    J = np.zeros((3, 2, 3))
    for k in range(3):
        for i in range(k + 1):  # joint i moves CoM k through every link l >= i up to k
            col = np.zeros(2)
            for l in range(i, k + 1):
                col += (c[l] if l == k else L[l]) * n[l]
            J[k, :, i] = col
    return phi, u, n, J


def _gravity(J, g_s, params):
    g_plane = np.array([g_s[0], g_s[2]])
    return -sum(params.mass[k] * J[k].T @ g_plane for k in range(3))


def _g_swing(pitch, roll, g):
    # R_B^W = R_y(-pitch) R_x(roll), swing 0 (docs/MODEL.md)
    return np.array([-g * math.sin(pitch), -g * math.cos(pitch) * math.sin(roll),
                     -g * math.cos(pitch) * math.cos(roll)])


def gravity_update(q, pitch, roll, params):
    """Gravity-only update: g^S from (pitch, roll) [rad], then G(q; g^S) [N m]."""
    _, _, _, J = _chain(np.asarray(q, dtype=float), params)
    return _gravity(J, _g_swing(pitch, roll, params.g), params)


def full_terms(q, qd, pitch, roll, params):
    """Full recompute: (D, h, G) for one state, g^S from (pitch, roll) [rad]."""
    return all_terms(q, qd, _g_swing(pitch, roll, params.g), params)


def all_terms(q, qd, g_s, params):
    """(D, h, G) for one state and a swing-frame gravity vector g_s (3,) [m/s^2]."""
    q = np.asarray(q, dtype=float)
    qd = np.asarray(qd, dtype=float)
    phi, u, _, J = _chain(q, params)
    phid = np.cumsum(qd)
    L, c, m, inertia = params.length, params.com, params.mass, params.inertia
    D = np.zeros((3, 3))
    h = np.zeros(3)
    for k in range(3):
        a = np.array([1.0 if i <= k else 0.0 for i in range(3)])
        D += m[k] * J[k].T @ J[k] + inertia[k] * np.outer(a, a)
        # J_dot qd: centripetal acceleration of CoM k, -sum_l r_kl u_l phid_l^2
        acc = -sum((c[l] if l == k else L[l]) * u[l] * phid[l] ** 2 for l in range(k + 1))
        h += m[k] * J[k].T @ acc
    G = _gravity(J, np.asarray(g_s, dtype=float), params)
    return D, h, G


def forward_dynamics(q, qd, tau, g_s, params):
    """qdd = D^-1 (tau - h - G) [rad/s^2] for one state (``numpy.linalg.solve``)."""
    D, h, G = all_terms(q, qd, g_s, params)
    return np.linalg.solve(D, np.asarray(tau, dtype=float) - h - G)


def closed_form_ik(x, z, phi, params, elbow_up=True):
    """q reaching tool point (x, z) with tool angle phi (no limit checks; see slopesim.ik)."""
    L1, L2, L3 = params.length
    wx = x - L3 * math.cos(phi) - params.base[0]
    wz = z - L3 * math.sin(phi) - params.base[1]
    c2 = (wx * wx + wz * wz - L1 * L1 - L2 * L2) / (2.0 * L1 * L2)
    if abs(c2) > 1.0:
        raise ValueError("target unreachable")
    s2 = -math.sqrt(1.0 - c2 * c2) if elbow_up else math.sqrt(1.0 - c2 * c2)
    q2 = math.atan2(s2, c2)
    q1 = math.atan2(wz, wx) - math.atan2(L2 * s2, L1 + L2 * c2)
    return np.array([q1, q2, phi - q1 - q2])
