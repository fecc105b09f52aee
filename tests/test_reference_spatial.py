"""Checks of the independent spatial (4-DOF swing, moving chassis) reference.

``tests/reference_spatial.py`` is validated here against the planar
reference ``tests/reference.py`` (at zero swing rate and no base motion),
against quantities computed directly in the tests (gravity moment about the
swing axis, the swing-axis inertia), against its own directly computed
energies (Hessian of ``T``, Euler-Lagrange equations along a trajectory of
a rotating, translating chassis with the energy taken in the world frame),
and by the conservation of the Jacobi integral on a chassis turning at
constant rate.  No project code is imported.

Tolerances sit roughly 10-100x above the errors measured when the tests
were written (noted next to each bound as ``measured x``).  Energy drifts
are relative to the largest world kinetic energy along the run.
"""

import os
import sys

import numpy as np
import pytest
from scipy.integrate import solve_ivp

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import reference as ref  # noqa: E402
import reference_spatial as rs  # noqa: E402

G0 = 9.81
EZ = np.array([0.0, 0.0, 1.0])


def _hat(w):
    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])


def _rot(axis, angle):
    """Rotation matrix about a unit axis (Rodrigues)."""
    K = _hat(np.asarray(axis, dtype=float) / np.linalg.norm(axis))
    return np.eye(3) + np.sin(angle) * K + (1.0 - np.cos(angle)) * K @ K


def _rel(err, ref_values):
    return float(np.max(np.abs(err)) / max(np.max(np.abs(ref_values)), 1e-300))


@pytest.fixture(scope="module")
def batch():
    """1000 random states, planar parameters (with cn), swing parameters, gravity."""
    rng = np.random.default_rng(20260101)
    n = 1000
    P = np.array([ref.random_params(rng, cn=True) for _ in range(n)])
    PS = np.array([rs.random_swing_params(rng, P[i]) for i in range(n)])
    gB = np.array([ref.random_gravity(rng) for _ in range(n)])
    q, qd, qdd = ref.random_states(rng, n)
    psi = rng.uniform(-np.pi, np.pi, n)
    q4 = np.column_stack([psi, q])
    qd4 = np.column_stack([rng.uniform(-1.0, 1.0, n), qd])
    qdd4 = np.column_stack([rng.uniform(-2.0, 2.0, n), qdd])
    base = {"omega_B": rng.uniform(-0.8, 0.8, (n, 3)),
            "alpha_B": rng.uniform(-2.0, 2.0, (n, 3)),
            "a_B": rng.uniform(-3.0, 3.0, (n, 3))}
    return dict(P=P, PS=PS, gB=gB, q4=q4, qd4=qd4, qdd4=qdd4, base=base)


def _no_swing(x4):
    x = np.array(x4, dtype=float)
    x[..., 0] = 0.0
    return x


# ---------------------------------------------------------------------------
# 1. against the planar reference and the gravity moment about the swing axis
# ---------------------------------------------------------------------------
def test_rows_1_3_match_planar_reference(batch):
    b = batch
    qd4, qdd4 = _no_swing(b["qd4"]), _no_swing(b["qdd4"])
    tau = rs.rnea_swing(b["q4"], qd4, qdd4, b["P"], b["PS"], b["gB"])
    R = rs.rot_z(b["q4"][:, 0])
    gS = np.einsum("nji,nj->ni", R, b["gB"])          # R_z(psi)^T g_B
    tau_planar = ref.rnea(b["q4"][:, 1:], qd4[:, 1:], qdd4[:, 1:], b["P"], gS)
    err = np.max(np.abs(tau[:, 1:] - tau_planar), axis=1) / np.max(np.abs(tau_planar), axis=1)
    assert err.max() < 1e-12, err.max()              # measured 2e-14
    # the locked-swing planar call is exactly these rows
    locked = rs.rnea_planar_locked(b["q4"][:, 1:], qd4[:, 1:], qdd4[:, 1:], b["q4"][:, 0],
                                   b["P"], b["PS"], b["gB"])
    assert np.array_equal(locked, tau[:, 1:])


def test_swing_row_is_minus_gravity_moment_about_axis(batch):
    b = batch
    qd4, qdd4 = _no_swing(b["qd4"]), _no_swing(b["qdd4"])
    tau = rs.rnea_swing(b["q4"], qd4, qdd4, b["P"], b["PS"], b["gB"])
    r = rs.com_positions_swing(b["q4"], b["P"], b["PS"])          # (n, 4, 3)
    masses = np.column_stack([b["PS"][:, 6], b["P"][:, 0:3]])     # m0, m1..m3
    moment = np.sum(np.cross(r, masses[:, :, None] * b["gB"][:, None, :]), axis=1)
    scale = np.sum(masses * np.linalg.norm(r, axis=-1), axis=1) * np.linalg.norm(b["gB"], axis=1)
    err = np.abs(tau[:, 0] + moment[:, 2]) / scale
    assert err.max() < 1e-14, err.max()              # measured 5e-16


def test_geometry_is_planar_geometry_rotated(batch):
    b = batch
    R = rs.rot_z(b["q4"][:, 0])
    tip_s = ref.joint_positions(b["q4"][:, 1:], b["P"])[:, 3, :]
    tip_b = rs.tool_point_swing(b["q4"], b["P"])
    np.testing.assert_allclose(tip_b, np.einsum("nij,nj->ni", R, tip_s), rtol=0, atol=1e-13)
    com_s = ref.com_positions(b["q4"][:, 1:], b["P"])
    com_b = rs.com_positions_swing(b["q4"], b["P"], b["PS"])
    np.testing.assert_allclose(com_b[:, 1:], np.einsum("nij,nkj->nki", R, com_s),
                               rtol=0, atol=1e-13)
    x0z0 = np.column_stack([b["PS"][:, 7], np.zeros(len(R)), b["PS"][:, 8]])
    np.testing.assert_allclose(com_b[:, 0], np.einsum("nij,nj->ni", R, x0z0),
                               rtol=0, atol=1e-13)


# ---------------------------------------------------------------------------
# 2. structure of the manipulator equation
# ---------------------------------------------------------------------------
def test_mass_matrix_spd_and_hessian_of_T(batch):
    b = batch
    M = rs.mass_matrix_swing(b["q4"], b["P"], b["PS"])
    scale = np.max(np.abs(M), axis=(-2, -1))
    asym = np.max(np.abs(M - np.swapaxes(M, -1, -2)), axis=(-2, -1)) / scale
    assert asym.max() < 1e-14, asym.max()            # measured 3e-16
    assert np.all(np.linalg.eigvalsh(0.5 * (M + np.swapaxes(M, -1, -2))) > 0)
    # T is a quadratic form in qd: M_ij = (T(e_i + e_j) - T(e_i - e_j)) / 2, exactly
    eye = np.eye(4)
    T = lambda qd: rs.kinetic_energy_swing(b["q4"], qd, b["P"], b["PS"])  # noqa: E731
    H = np.empty_like(M)
    for i in range(4):
        for j in range(4):
            H[:, i, j] = 0.5 * (T(eye[i] + eye[j]) - T(eye[i] - eye[j]))
    err = np.max(np.abs(H - M), axis=(-2, -1)) / scale
    assert err.max() < 3e-14, err.max()              # measured 8e-16


def test_mass_matrix_blocks(batch):
    """Arm block = planar inertia matrix; swing entry from a direct sum; no coupling.

    The arm plane contains the swing axis and y_S is principal for every
    body, so a swing acceleration produces no in-plane joint torque and vice
    versa (M_0k = 0); the swing entry is sum m rho^2 + I_zz with rho the
    distance of each CoM from the axis and ``I_zz = ia sin^2 phi + it cos^2
    phi`` (links), ``I0`` (swing body).
    """
    b = batch
    M = rs.mass_matrix_swing(b["q4"], b["P"], b["PS"])
    D = ref.inertia_matrix(b["q4"][:, 1:], b["P"])
    np.testing.assert_allclose(M[:, 1:, 1:], D, rtol=1e-12, atol=1e-12 * np.max(np.abs(D)))
    assert np.max(np.abs(M[:, 0, 1:]) / M[:, 0, 0, None]) < 1e-14      # measured 3e-16
    r = rs.com_positions_swing(b["q4"], b["P"], b["PS"])
    masses = np.column_stack([b["PS"][:, 6], b["P"][:, 0:3]])
    phi = np.cumsum(b["q4"][:, 1:], axis=1)
    Izz = (b["PS"][:, 9] + np.sum(b["PS"][:, 0:3] * np.sin(phi) ** 2
                                  + b["PS"][:, 3:6] * np.cos(phi) ** 2, axis=1))
    M00 = np.sum(masses * (r[..., 0] ** 2 + r[..., 1] ** 2), axis=1) + Izz
    err = np.abs(M[:, 0, 0] - M00) / M00
    assert err.max() < 1e-14, err.max()              # measured 5e-16
    np.testing.assert_array_equal(rs.mass_matrix_planar_locked(b["q4"][:, 1:], b["q4"][:, 0],
                                                               b["P"], b["PS"]), M[:, 1:, 1:])


def test_coriolis_zero_at_rest_and_quadratic(batch):
    b = batch
    assert np.all(rs.coriolis_swing(b["q4"], np.zeros((len(b["q4"]), 4)), b["P"], b["PS"]) == 0.0)
    h1 = rs.coriolis_swing(b["q4"], b["qd4"], b["P"], b["PS"])
    h2 = rs.coriolis_swing(b["q4"], -3.0 * b["qd4"], b["P"], b["PS"])
    assert _rel(h2 - 9.0 * h1, h1) < 1e-13           # measured 3e-15


def test_coriolis_power_identity(batch):
    """qd . h = 1/2 qd^T Mdot qd (Mdot by central differences along qd)."""
    b = batch
    h = rs.coriolis_swing(b["q4"], b["qd4"], b["P"], b["PS"])
    eps = 1e-4
    Mdot = (rs.mass_matrix_swing(b["q4"] + eps * b["qd4"], b["P"], b["PS"])
            - rs.mass_matrix_swing(b["q4"] - eps * b["qd4"], b["P"], b["PS"])) / (2 * eps)
    lhs = np.sum(b["qd4"] * h, axis=1)
    rhs = 0.5 * np.einsum("ni,nij,nj->n", b["qd4"], Mdot, b["qd4"])
    assert _rel(lhs - rhs, lhs) < 5e-7, _rel(lhs - rhs, lhs)   # measured 2e-8


def test_gravity_linear_in_g_and_gradient_of_V(batch):
    b = batch
    g2 = np.roll(b["gB"], 1, axis=0) * np.array([0.3, -2.0, 1.7])
    G1 = rs.gravity_swing(b["q4"], b["P"], b["PS"], b["gB"])
    G2 = rs.gravity_swing(b["q4"], b["P"], b["PS"], g2)
    G12 = rs.gravity_swing(b["q4"], b["P"], b["PS"], 0.7 * b["gB"] - 1.3 * g2)
    assert _rel(G12 - (0.7 * G1 - 1.3 * G2), G12) < 1e-14       # measured 6e-16
    # G = dV/dq (4th-order central differences)
    h = 1e-3
    dV = np.empty_like(G1)
    for i in range(4):
        e = np.zeros(4)
        e[i] = h
        def V(s, e=e):
            return rs.potential_energy_swing(b["q4"] + s * e, b["P"], b["PS"], b["gB"])
        dV[:, i] = (-V(2) + 8 * V(1) - 8 * V(-1) + V(-2)) / (12 * h)
    assert _rel(dV - G1, G1) < 1e-11, _rel(dV - G1, G1)      # measured 4e-13


def test_base_acceleration_acts_as_minus_gravity(batch):
    b = batch
    args = (b["q4"], b["qd4"], b["qdd4"], b["P"], b["PS"])
    w, al, a = b["base"]["omega_B"], b["base"]["alpha_B"], b["base"]["a_B"]
    t1 = rs.rnea_swing(*args, b["gB"], w, al, a)
    t2 = rs.rnea_swing(*args, b["gB"] - a, w, al, 0.0)
    assert _rel(t1 - t2, t1) < 1e-14, _rel(t1 - t2, t1)      # measured 0 (bitwise)
    # and the a_B part of the base terms is the gravity torque with g = -a_B
    bt = rs.base_terms_swing(b["q4"], b["qd4"], b["P"], b["PS"], 0.0, 0.0, a)
    G = rs.gravity_swing(b["q4"], b["P"], b["PS"], -a)
    assert _rel(bt - G, G) < 2e-14, _rel(bt - G, G)          # measured 7e-16


def test_base_terms_vanish_without_base_motion_and_decompose(batch):
    b = batch
    q4, qd4, P, PS = b["q4"], b["qd4"], b["P"], b["PS"]
    w, al, a = b["base"]["omega_B"], b["base"]["alpha_B"], b["base"]["a_B"]
    assert np.all(rs.base_terms_swing(q4, qd4, P, PS, 0.0, 0.0, 0.0) == 0.0)
    # full decomposition tau = M qdd + h + G + b
    tau = rs.rnea_swing(q4, qd4, b["qdd4"], P, PS, b["gB"], w, al, a)
    M = rs.mass_matrix_swing(q4, P, PS)
    parts = (np.einsum("nij,nj->ni", M, b["qdd4"]) + rs.coriolis_swing(q4, qd4, P, PS)
             + rs.gravity_swing(q4, P, PS, b["gB"]) + rs.base_terms_swing(q4, qd4, P, PS, w, al, a))
    assert _rel(parts - tau, tau) < 1e-14, _rel(parts - tau, tau)    # measured 2e-16
    # structure: linear in (alpha, a), quadratic in omega (at qd = 0), bilinear omega-qd
    z = np.zeros_like(qd4)
    bw = rs.base_terms_swing(q4, z, P, PS, w, 0.0, 0.0)
    bw3 = rs.base_terms_swing(q4, z, P, PS, -3.0 * w, 0.0, 0.0)
    assert _rel(bw3 - 9.0 * bw, bw) < 1e-13                  # measured 3e-15
    ba = rs.base_terms_swing(q4, z, P, PS, 0.0, al, 0.0)
    ba2 = rs.base_terms_swing(q4, z, P, PS, 0.0, -2.5 * al, 0.0)
    assert _rel(ba2 + 2.5 * ba, ba) < 3e-14                  # measured 9e-16
    cross = rs.base_terms_swing(q4, qd4, P, PS, w, 0.0, 0.0) - bw
    cross2 = rs.base_terms_swing(q4, -2.0 * qd4, P, PS, w, 0.0, 0.0) - bw
    assert _rel(cross2 + 2.0 * cross, cross) < 1e-13, _rel(cross2 + 2.0 * cross, cross)  # 1e-15


def test_base_rotation_about_swing_axis_is_extra_swing_rate(batch):
    """omega_B = w z_B, alpha_B = a z_B is the same world motion as psid + w, psidd + a."""
    b = batch
    n = len(b["q4"])
    wz = b["base"]["omega_B"][:, 2]
    az = b["base"]["alpha_B"][:, 2]
    t1 = rs.rnea_swing(b["q4"], b["qd4"], b["qdd4"], b["P"], b["PS"], b["gB"],
                       wz[:, None] * EZ, az[:, None] * EZ)
    sw = np.zeros((n, 4))
    t2 = rs.rnea_swing(b["q4"], b["qd4"] + (sw + wz[:, None]) * np.eye(4)[0],
                       b["qdd4"] + (sw + az[:, None]) * np.eye(4)[0], b["P"], b["PS"], b["gB"])
    assert _rel(t1 - t2, t1) < 1e-14, _rel(t1 - t2, t1)      # measured 0 (bitwise)
    # and the world kinetic energy agrees likewise
    T1 = rs.kinetic_energy_swing(b["q4"], b["qd4"], b["P"], b["PS"], wz[:, None] * EZ)
    T2 = rs.kinetic_energy_swing(b["q4"], b["qd4"] + wz[:, None] * np.eye(4)[0], b["P"], b["PS"])
    assert _rel(T1 - T2, T1) < 1e-14                         # measured 8e-17


def test_forward_dynamics_inverts_rnea(batch):
    b = batch
    w, al, a = b["base"]["omega_B"], b["base"]["alpha_B"], b["base"]["a_B"]
    tau = rs.rnea_swing(b["q4"], b["qd4"], b["qdd4"], b["P"], b["PS"], b["gB"], w, al, a)
    qdd = rs.forward_dynamics_swing(b["q4"], b["qd4"], tau, b["P"], b["PS"], b["gB"], w, al, a)
    assert _rel(qdd - b["qdd4"], b["qdd4"]) < 1e-11, _rel(qdd - b["qdd4"], b["qdd4"])  # 4e-13
    qdd3 = rs.forward_dynamics_planar_locked(b["q4"][:, 1:], b["qd4"][:, 1:], tau[:, 1:],
                                             b["q4"][:, 0], b["P"], b["PS"], b["gB"], w, al, a)
    tau_l = rs.rnea_planar_locked(b["q4"][:, 1:], b["qd4"][:, 1:], qdd3, b["q4"][:, 0],
                                  b["P"], b["PS"], b["gB"], w, al, a)
    assert _rel(tau_l - tau[:, 1:], tau[:, 1:]) < 1e-14                # measured 2e-16


def test_batched_matches_scalar(batch):
    b = batch
    w, al, a = b["base"]["omega_B"], b["base"]["alpha_B"], b["base"]["a_B"]
    tau = rs.rnea_swing(b["q4"], b["qd4"], b["qdd4"], b["P"], b["PS"], b["gB"], w, al, a)
    for i in range(0, 1000, 97):
        ti = rs.rnea_swing(b["q4"][i], b["qd4"][i], b["qdd4"][i], b["P"][i], b["PS"][i],
                           b["gB"][i], w[i], al[i], a[i])
        np.testing.assert_allclose(ti, tau[i], rtol=1e-13, atol=1e-10)


# ---------------------------------------------------------------------------
# 3. Euler-Lagrange along a trajectory of a rotating, translating chassis
# ---------------------------------------------------------------------------
def _omega(t):
    return np.array([0.3 * np.sin(1.1 * t) + 0.1, 0.25 * np.cos(0.7 * t),
                     0.6 + 0.2 * np.sin(1.3 * t)])


def _alpha(t):
    return np.array([0.33 * np.cos(1.1 * t), -0.175 * np.sin(0.7 * t), 0.26 * np.cos(1.3 * t)])


def _base_pos(t):
    """World position of B's origin and its first two derivatives."""
    pos = np.array([0.5 * np.sin(t), 0.3 * np.cos(2 * t), 0.1 * np.sin(3 * t)])
    vel = np.array([0.5 * np.cos(t), -0.6 * np.sin(2 * t), 0.3 * np.cos(3 * t)])
    acc = np.array([-0.5 * np.sin(t), -1.2 * np.cos(2 * t), -0.9 * np.sin(3 * t)])
    return pos, vel, acc


_Q0 = np.array([0.4, 0.3, -0.8, -0.4])
_QA = np.array([0.9, 0.3, 0.5, 0.6])
_QW = np.array([0.8, 1.3, 1.7, 2.1])
_QP = np.array([0.1, 0.5, -0.3, 1.0])


def _joint_traj(t):
    s, c = np.sin(_QW * t + _QP), np.cos(_QW * t + _QP)
    return _Q0 + _QA * s, _QA * _QW * c, -_QA * _QW**2 * s


def test_euler_lagrange_on_rotating_translating_base():
    rng = np.random.default_rng(99)
    g_W = np.array([0.0, 0.0, -G0])
    R0 = _rot([1.0, -0.5, 0.2], 0.35)          # initial chassis attitude (tilted)
    h = 2e-3
    t_mid = np.array([0.4, 1.1, 1.9, 2.6])
    offs = np.array([-2, -1, 0, 1, 2]) * h
    t_eval = np.sort((t_mid[:, None] + offs).ravel())

    def rhs(t, y):                              # dR/dt = R [omega_B]x
        return (y.reshape(3, 3) @ _hat(_omega(t))).ravel()

    sol = solve_ivp(rhs, (0.0, t_eval[-1]), R0.ravel(), method="DOP853", t_eval=t_eval,
                    rtol=1e-13, atol=1e-13)
    assert sol.success
    Rs = {round(t, 12): sol.y[:, i].reshape(3, 3) for i, t in enumerate(sol.t)}
    assert max(np.max(np.abs(R.T @ R - np.eye(3))) for R in Rs.values()) < 1e-12   # 5e-14

    worst = 0.0
    for _ in range(3):
        p = ref.random_params(rng, cn=True)
        ps = rs.random_swing_params(rng, p)
        masses = np.concatenate([[ps[6]], p[0:3]])

        def lagrangian(q, qd, t):
            R = Rs[round(t, 12)]
            pos, vel, _ = _base_pos(t)
            T = rs.kinetic_energy_swing(q, qd, p, ps, omega_B=_omega(t), v_B=R.T @ vel)
            r_world = pos + rs.com_positions_swing(q, p, ps) @ R.T
            V = -np.sum(masses * (r_world @ g_W))
            return T - V

        def dL_dqd(q, qd, t):                   # exact: L is quadratic in qd
            s = 0.5
            return np.array([(lagrangian(q, qd + s * e, t) - lagrangian(q, qd - s * e, t)) / (2 * s)
                             for e in np.eye(4)])

        for tm in t_mid:
            ts = [round(tm + o, 12) for o in offs]
            mom = [dL_dqd(*_joint_traj(t)[:2], t) for t in ts]
            ddt = (mom[0] - 8 * mom[1] + 8 * mom[3] - mom[4]) / (12 * h)
            q, qd, qdd = _joint_traj(ts[2])
            hq = 1e-3
            Lq = [[lagrangian(q + k * hq * e, qd, ts[2]) for k in (-2, -1, 1, 2)]
                  for e in np.eye(4)]
            dLdq = np.array([(L[0] - 8 * L[1] + 8 * L[2] - L[3]) / (12 * hq) for L in Lq])
            el = ddt - dLdq
            R = Rs[ts[2]]
            _, _, acc = _base_pos(ts[2])
            tau = rs.rnea_swing(q, qd, qdd, p, ps, R.T @ g_W, _omega(ts[2]), _alpha(ts[2]),
                                R.T @ acc)
            scale = max(np.max(np.abs(ddt)), np.max(np.abs(dLdq)), np.max(np.abs(tau)))
            worst = max(worst, np.max(np.abs(el - tau)) / scale)
    assert worst < 1e-9, worst                  # measured 4e-11


# ---------------------------------------------------------------------------
# 4. Jacobi integral on a chassis turning at constant rate about the vertical
# ---------------------------------------------------------------------------
#: illustrative swing parameters (not measured E20 data) for the E20 arm
_PS_TEST = np.array([0.1 * ref.E20_PARAMS[9], 0.1 * ref.E20_PARAMS[10], 0.1 * ref.E20_PARAMS[11],
                     ref.E20_PARAMS[9], ref.E20_PARAMS[10], ref.E20_PARAMS[11],
                     1200.0, -0.6, 0.7, 450.0])
_OMEGA = 0.8


def _jacobi_run(tilt, locked, t_end=2.0):
    """Integrate tau = 0 (free joints; with ``locked`` the swing held at psi0).

    The chassis turns at ``_OMEGA`` about the world vertical with its origin
    on that axis; B is tilted by ``tilt`` (rad) about x_B, so in B the
    rotation rate and gravity are constant: omega_B = R0^T Omega e_z,
    g_B = R0^T (0, 0, -g).  Returns (J, E_world, scale) along the solution.
    """
    p = ref.E20_PARAMS
    ps = _PS_TEST
    R0 = _rot([1.0, 0.0, 0.0], tilt)
    wB = R0.T @ (_OMEGA * EZ)
    gB = R0.T @ (-G0 * EZ)
    psi0 = 0.3
    q0 = np.array([psi0, 0.5, -1.0, -0.6])
    qd0 = np.array([0.4, 0.6, -0.8, 1.2])
    if locked:
        def f(t, y):
            return np.concatenate([y[3:], rs.forward_dynamics_planar_locked(
                y[:3], y[3:], np.zeros(3), psi0, p, ps, gB, wB)])
        y0 = np.concatenate([q0[1:], qd0[1:]])
    else:
        def f(t, y):
            return np.concatenate([y[4:], rs.forward_dynamics_swing(
                y[:4], y[4:], np.zeros(4), p, ps, gB, wB)])
        y0 = np.concatenate([q0, qd0])
    sol = solve_ivp(f, (0.0, t_end), y0, method="DOP853", rtol=1e-10, atol=1e-10,
                    dense_output=True)
    assert sol.success
    Y = sol.sol(np.linspace(0.0, t_end, 301)).T
    if locked:
        q = np.column_stack([np.full(len(Y), psi0), Y[:, :3]])
        qd = np.column_stack([np.zeros(len(Y)), Y[:, 3:]])
    else:
        q, qd = Y[:, :4], Y[:, 4:]
    T2 = rs.kinetic_energy_swing(q, qd, p, ps)                       # relative motion
    T0 = rs.kinetic_energy_swing(q, np.zeros_like(qd), p, ps, omega_B=wB)
    T = rs.kinetic_energy_swing(q, qd, p, ps, omega_B=wB)            # world
    V = rs.potential_energy_swing(q, p, ps, gB)
    J = T2 - T0 + V
    E = T + V
    return J, E, np.max(T), (q, qd, p, ps, wB, gB)


def _drift(x, scale):
    return float(np.max(np.abs(x - x[0])) / scale)


def test_jacobi_integral_free_swing_level():
    """B level (z_B vertical), all four joints free.

    J = T2 - T0 + V is conserved.  Here the world energy is conserved too:
    the only moment that could do work on the arm at omega_B || z_B is the
    z moment through the swing bearing, which is the (zero) swing torque;
    E - J = Omega p_psi with the conserved swing momentum p_psi.
    """
    J, E, scale, (q, qd, p, ps, wB, gB) = _jacobi_run(tilt=0.0, locked=False)
    assert _drift(J, scale) < 3e-9, _drift(J, scale)           # measured 1e-10
    p_psi = np.array([0.5 * (rs.kinetic_energy_swing(q[i], qd[i] + np.eye(4)[0], p, ps, wB)
                             - rs.kinetic_energy_swing(q[i], qd[i] - np.eye(4)[0], p, ps, wB))
                      for i in range(0, len(q), 30)])
    err = _drift(p_psi, np.max(np.abs(p_psi)))
    assert err < 3e-11, err                                    # measured 1e-12
    err = _rel((E - J)[::30] - _OMEGA * p_psi, E - J)
    assert err < 3e-14, err                                    # measured 1e-15
    assert _drift(E, scale) < 3e-9, _drift(E, scale)           # measured 1e-10


def test_jacobi_integral_locked_swing_level_world_energy_drifts():
    """B level, swing locked: J conserved, world energy not (bearing torque does work)."""
    J, E, scale, _ = _jacobi_run(tilt=0.0, locked=True)
    assert _drift(J, scale) < 3e-9, _drift(J, scale)           # measured 1e-10
    assert _drift(E, scale) > 1e-2, _drift(E, scale)           # measured 0.15


def test_jacobi_integral_free_swing_tilted_world_energy_drifts():
    """B tilted 12 deg about x_B, all joints free: J conserved, world energy not.

    omega_B is no longer along the swing axis, so the bearing's x/y moments
    do work; omega_B and g_B are still constant in B (rotation about the
    gravity direction), so the Lagrangian in B is time independent.
    """
    J, E, scale, _ = _jacobi_run(tilt=np.deg2rad(12.0), locked=False)
    assert _drift(J, scale) < 3e-9, _drift(J, scale)           # measured 6e-11
    assert _drift(E, scale) > 1e-2, _drift(E, scale)           # measured 0.14
