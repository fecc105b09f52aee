"""Self-checks of the independent RNEA reference in ``tests/reference.py``.

These tests validate the reference *on its own* (no project code is
imported): the RNEA torques are compared with the Euler-Lagrange equations
evaluated by finite differences of the reference's directly computed
kinetic and potential energies, structural properties of the manipulator
equation are verified, and a few configurations are checked against values
worked out by hand or published.
"""

import os
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import reference as ref  # noqa: E402

G0 = 9.81
LEVEL = np.array([0.0, 0.0, -G0])


# ---------------------------------------------------------------------------
# finite-difference helpers
# ---------------------------------------------------------------------------
def _d4(f, x, direction, h):
    """4th-order central difference of f along ``direction`` at ``x``."""
    return (-f(x + 2 * h * direction) + 8 * f(x + h * direction)
            - 8 * f(x - h * direction) + f(x - 2 * h * direction)) / (12 * h)


def _grad4(f, x, h):
    """4th-order central-difference gradient of scalar f at x (shape (3,))."""
    eye = np.eye(3)
    return np.array([_d4(f, x, eye[i], h) for i in range(3)])


def _dT_dqd(q, qd, p):
    """dT/dqd by central differences in qd.

    T is exactly quadratic in qd, so the 2-point central difference has zero
    truncation error for any step; a large step keeps round-off tiny.
    """
    h = 0.5
    out = np.empty(3)
    for i in range(3):
        e = np.zeros(3)
        e[i] = h
        out[i] = (ref.kinetic_energy(q, qd + e, p)
                  - ref.kinetic_energy(q, qd - e, p)) / (2 * h)
    return out


def _euler_lagrange_fd(q, qd, qdd, p, g_s):
    """d/dt(dT/dqd) - dT/dq + dV/dq from finite differences of the energies.

    The total time derivative of dT/dqd along the trajectory
    (q + s qd, qd + s qdd) is a directional derivative in (q, qd) space:
    (d/dq dT/dqd) qd + (d/dqd dT/dqd) qdd.
    """
    x0 = np.concatenate([q, qd])
    direction = np.concatenate([qd, qdd])

    def momentum(x):
        return _dT_dqd(x[:3], x[3:], p)

    ddt = _d4(momentum, x0, direction, 1e-3)
    dTdq = _grad4(lambda qq: ref.kinetic_energy(qq, qd, p), q, 1e-3)
    dVdq = _grad4(lambda qq: ref.potential_energy(qq, p, g_s), q, 1e-3)
    return ddt - dTdq + dVdq, max(np.max(np.abs(ddt)), np.max(np.abs(dTdq)),
                                  np.max(np.abs(dVdq)))


# ---------------------------------------------------------------------------
# Euler-Lagrange consistency (RNEA vs energies)
# ---------------------------------------------------------------------------
def test_rnea_matches_euler_lagrange_of_energies():
    rng = np.random.default_rng(20240611)
    worst = 0.0
    for _ in range(50):
        p = ref.random_params(rng)
        g_s = ref.random_gravity(rng)
        q, qd, qdd = (a[0] for a in ref.random_states(rng, 1))
        el, scale = _euler_lagrange_fd(q, qd, qdd, p, g_s)
        tau = ref.rnea(q, qd, qdd, p, g_s)
        err = np.max(np.abs(el - tau)) / max(scale, np.max(np.abs(tau)), 1e-12)
        worst = max(worst, err)
    assert worst < 1e-6, worst


def test_euler_lagrange_e20_nominal():
    rng = np.random.default_rng(7)
    q, qd, qdd = ref.random_states(rng, 5)
    for i in range(5):
        el, scale = _euler_lagrange_fd(q[i], qd[i], qdd[i], ref.E20_PARAMS, LEVEL)
        tau = ref.rnea(q[i], qd[i], qdd[i], ref.E20_PARAMS, LEVEL)
        np.testing.assert_allclose(tau, el, rtol=0, atol=1e-6 * scale)


def test_kinetic_energy_equals_half_qd_D_qd():
    rng = np.random.default_rng(3)
    for _ in range(20):
        p = ref.random_params(rng)
        q, qd, _ = (a[0] for a in ref.random_states(rng, 1))
        D = ref.inertia_matrix(q, p)
        np.testing.assert_allclose(ref.kinetic_energy(q, qd, p),
                                   0.5 * qd @ D @ qd, rtol=1e-12)


def test_potential_energy_gradient_is_gravity_torque():
    rng = np.random.default_rng(4)
    for _ in range(20):
        p = ref.random_params(rng)
        g_s = ref.random_gravity(rng)
        q = ref.random_states(rng, 1)[0][0]
        dVdq = _grad4(lambda qq: ref.potential_energy(qq, p, g_s), q, 1e-3)
        G = ref.gravity_torque(q, p, g_s)
        np.testing.assert_allclose(G, dVdq, rtol=0,
                                   atol=1e-8 * max(1.0, np.max(np.abs(G))))


# ---------------------------------------------------------------------------
# structural properties
# ---------------------------------------------------------------------------
@pytest.fixture(scope="module")
def batch():
    rng = np.random.default_rng(12345)
    n = 200
    P = np.array([ref.random_params(rng) for _ in range(n)])
    gs = np.array([ref.random_gravity(rng) for _ in range(n)])
    q, qd, qdd = ref.random_states(rng, n)
    return q, qd, qdd, P, gs


def test_batched_matches_scalar(batch):
    q, qd, qdd, P, gs = batch
    tau = ref.rnea(q, qd, qdd, P, gs)
    assert tau.shape == (len(q), 3)
    for i in range(0, len(q), 17):
        np.testing.assert_allclose(tau[i], ref.rnea(q[i], qd[i], qdd[i], P[i], gs[i]),
                                   rtol=1e-13, atol=1e-12)


def test_inertia_symmetric_positive_definite(batch):
    q, _, _, P, _ = batch
    D = ref.inertia_matrix(q, P)
    assert D.shape == (len(q), 3, 3)
    scale = np.max(np.abs(D), axis=(-2, -1))[:, None, None]
    assert np.all(np.abs(D - np.swapaxes(D, -1, -2)) <= 1e-12 * scale)
    eig = np.linalg.eigvalsh(0.5 * (D + np.swapaxes(D, -1, -2)))
    assert np.all(eig > 0)


def test_coriolis_zero_at_rest(batch):
    q, _, _, P, _ = batch
    h = ref.coriolis_vector(q, np.zeros_like(q), P)
    assert np.all(h == 0.0)


def test_coriolis_quadratic_in_qd(batch):
    q, qd, _, P, _ = batch
    h1 = ref.coriolis_vector(q, qd, P)
    h2 = ref.coriolis_vector(q, 2.0 * qd, P)
    hm = ref.coriolis_vector(q, -qd, P)
    np.testing.assert_allclose(h2, 4.0 * h1, rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(hm, h1, rtol=1e-12, atol=1e-9)


def test_coriolis_power_identity(batch):
    """qd . h = 1/2 qd^T Ddot qd (skew-symmetry of Ddot - 2C)."""
    q, qd, _, P, _ = batch
    h = ref.coriolis_vector(q, qd, P)
    eps = 1e-4
    Ddot = (ref.inertia_matrix(q + eps * qd, P)
            - ref.inertia_matrix(q - eps * qd, P)) / (2 * eps)
    lhs = np.sum(qd * h, axis=-1)
    rhs = 0.5 * np.einsum("ni,nij,nj->n", qd, Ddot, qd)
    np.testing.assert_allclose(lhs, rhs, rtol=1e-6,
                               atol=1e-6 * np.max(np.abs(lhs)))


def test_gravity_linear_in_g_and_independent_of_gy(batch):
    q, _, _, P, gs = batch
    g2 = np.roll(gs, 1, axis=0) * np.array([0.3, -2.0, 1.7])
    a, b = 0.7, -1.3
    G1 = ref.gravity_torque(q, P, gs)
    G2 = ref.gravity_torque(q, P, g2)
    G12 = ref.gravity_torque(q, P, a * gs + b * g2)
    np.testing.assert_allclose(G12, a * G1 + b * G2, rtol=1e-12, atol=1e-9)
    assert np.all(gs[:, 1] != 0.0)
    no_gy = gs * np.array([1.0, 0.0, 1.0])
    np.testing.assert_allclose(ref.gravity_torque(q, P, no_gy), G1,
                               rtol=1e-12, atol=1e-9)
    big_gy = gs + np.array([0.0, 1e3, 0.0])
    np.testing.assert_allclose(ref.gravity_torque(q, P, big_gy), G1,
                               rtol=1e-12, atol=1e-9)
    assert np.all(ref.gravity_torque(q, P, np.zeros(3)) == 0.0)


def test_decomposition_and_affine_in_qdd(batch):
    q, qd, qdd, P, gs = batch
    tau = ref.rnea(q, qd, qdd, P, gs)
    D = ref.inertia_matrix(q, P)
    h = ref.coriolis_vector(q, qd, P)
    G = ref.gravity_torque(q, P, gs)
    recon = np.einsum("nij,nj->ni", D, qdd) + h + G
    scale = np.max(np.abs(tau)) + 1.0
    np.testing.assert_allclose(tau, recon, rtol=0, atol=1e-11 * scale)
    # affine in qdd: tau(qdd1 + qdd2) - tau(qdd2) = D qdd1
    qdd2 = np.roll(qdd, 3, axis=0)
    lhs = ref.rnea(q, qd, qdd + qdd2, P, gs) - ref.rnea(q, qd, qdd2, P, gs)
    np.testing.assert_allclose(lhs, np.einsum("nij,nj->ni", D, qdd),
                               rtol=0, atol=1e-11 * scale)


def test_base_offset_does_not_affect_dynamics(batch):
    q, qd, qdd, P, gs = batch
    P2 = P.copy()
    P2[:, 12:14] += np.array([0.37, -0.81])
    np.testing.assert_allclose(ref.rnea(q, qd, qdd, P2, gs),
                               ref.rnea(q, qd, qdd, P, gs), rtol=1e-12, atol=1e-9)


# ---------------------------------------------------------------------------
# hand-checkable cases
# ---------------------------------------------------------------------------
def _params_named(p):
    m, c, L, inertia = p[0:3], p[3:6], p[6:9], p[9:12]
    return m, c, L, inertia, p[12], p[13]


def test_geometry_straight_arm():
    p = ref.E20_PARAMS
    m, c, L, _, bx, bz = _params_named(p)
    q = np.zeros(3)
    np.testing.assert_allclose(ref.tool_point(q, p), [bx + L.sum(), bz], rtol=1e-14)
    expected = np.array([[bx + c[0], 0, bz],
                         [bx + L[0] + c[1], 0, bz],
                         [bx + L[0] + L[1] + c[2], 0, bz]])
    np.testing.assert_allclose(ref.com_positions(q, p), expected, rtol=1e-14)
    # boom straight up, stick + tool horizontal forward
    q = np.deg2rad([90.0, -90.0, 0.0])
    np.testing.assert_allclose(ref.tool_point(q, p), [bx + L[1] + L[2], bz + L[0]],
                               atol=1e-12)


def test_gravity_straight_arm_level_ground():
    p = ref.E20_PARAMS
    m, c, L, _, _, _ = _params_named(p)
    G = ref.gravity_torque(np.zeros(3), p, LEVEL)
    # horizontal lever arms of each CoM about each joint, worked by hand
    G1 = G0 * (m[0] * c[0] + m[1] * (L[0] + c[1]) + m[2] * (L[0] + L[1] + c[2]))
    G2 = G0 * (m[1] * c[1] + m[2] * (L[1] + c[2]))
    G3 = G0 * m[2] * c[2]
    np.testing.assert_allclose(G, [G1, G2, G3], rtol=1e-13)
    assert G1 > 0  # actuator must hold the arm up
    # same in the brief's expanded form
    np.testing.assert_allclose(
        G[0], G0 * (m[0] * c[0] + (m[1] + m[2]) * L[0] + m[1] * c[1]
                    + m[2] * L[1] + m[2] * c[2]), rtol=1e-13)


def test_gravity_vertical_links_carry_no_torque():
    p = ref.E20_PARAMS
    m, c, L, _, _, _ = _params_named(p)
    np.testing.assert_allclose(
        ref.gravity_torque(np.deg2rad([90.0, 0.0, 0.0]), p, LEVEL), 0.0, atol=1e-10)
    G = ref.gravity_torque(np.deg2rad([0.0, 90.0, 0.0]), p, LEVEL)
    np.testing.assert_allclose(G, [G0 * (m[0] * c[0] + (m[1] + m[2]) * L[0]), 0, 0],
                               atol=1e-10)


def test_pitched_gravity_equals_rotated_boom():
    """Pitch a: g_s = -g (sin a, 0, cos a)  <=>  level ground with q1 + a."""
    rng = np.random.default_rng(11)
    for _ in range(10):
        p = ref.random_params(rng)
        q = ref.random_states(rng, 1)[0][0]
        a = np.deg2rad(rng.uniform(-30, 30))
        g_pitch = -G0 * np.array([np.sin(a), 0.0, np.cos(a)])
        np.testing.assert_allclose(
            ref.gravity_torque(q, p, g_pitch),
            ref.gravity_torque(q + np.array([a, 0, 0]), p, LEVEL),
            rtol=1e-12, atol=1e-9)


def test_inertia_straight_arm_by_hand():
    p = ref.E20_PARAMS
    m, c, L, inertia, _, _ = _params_named(p)
    D = ref.inertia_matrix(np.zeros(3), p)
    D11 = (inertia.sum() + m[0] * c[0] ** 2 + m[1] * (L[0] + c[1]) ** 2
           + m[2] * (L[0] + L[1] + c[2]) ** 2)
    D22 = inertia[1] + inertia[2] + m[1] * c[1] ** 2 + m[2] * (L[1] + c[2]) ** 2
    D33 = inertia[2] + m[2] * c[2] ** 2
    D12 = (inertia[1] + inertia[2] + m[1] * c[1] * (L[0] + c[1])
           + m[2] * (L[1] + c[2]) * (L[0] + L[1] + c[2]))
    D13 = inertia[2] + m[2] * c[2] * (L[0] + L[1] + c[2])
    D23 = inertia[2] + m[2] * c[2] * (L[1] + c[2])
    expected = np.array([[D11, D12, D13], [D12, D22, D23], [D13, D23, D33]])
    np.testing.assert_allclose(D, expected, rtol=1e-13)


def test_centrifugal_by_hand():
    """Boom horizontal, stick+tool vertical, boom spinning at w (no gravity).

    The required (centripetal) forces point at joint 1, so tau1 = 0; about
    joints 2 and 3 they have lever arm L1 (horizontal offset of joint 1).
    """
    p = ref.E20_PARAMS
    m, c, L, _, _, _ = _params_named(p)
    w = 1.7
    q = np.deg2rad([0.0, 90.0, 0.0])
    h = ref.coriolis_vector(q, np.array([w, 0.0, 0.0]), p)
    expected = w**2 * L[0] * np.array([0.0, m[1] * c[1] + m[2] * (L[1] + c[2]),
                                       m[2] * c[2]])
    np.testing.assert_allclose(h, expected, rtol=1e-12, atol=1e-10)
    # straight arm spinning: all forces radial through every joint -> zero
    h0 = ref.coriolis_vector(np.zeros(3), np.array([w, 0.0, 0.0]), p)
    np.testing.assert_allclose(h0, 0.0, atol=1e-10)


def test_e20_boom_gravity_torque_published_value():
    q = np.deg2rad([35.0, -50.0, 10.0])
    G = ref.gravity_torque(q, ref.E20_PARAMS, LEVEL)
    assert abs(G[0] - 2009.0) < 0.05, G[0]


def test_e20_params_and_limits():
    p = ref.E20_PARAMS
    assert p.shape == (14,)
    m, c, L, inertia, bx, bz = _params_named(p)
    np.testing.assert_allclose(inertia, m * L**2 / 12.0)
    np.testing.assert_allclose([bx, bz], [0.746, 0.551])
    np.testing.assert_allclose(np.rad2deg(ref.JOINT_LIMITS_RAD),
                               [[-20, 60], [-100, 50], [-120, 60]])


def test_random_generators_ranges():
    rng = np.random.default_rng(99)
    for _ in range(200):
        p = ref.random_params(rng)
        m, c, L, inertia, bx, bz = _params_named(p)
        assert np.all((m >= 1) & (m <= 300))
        assert np.all((L >= 0.2) & (L <= 3))
        assert np.all((c >= 0) & (c <= L))
        assert np.all((inertia >= 0.01) & (inertia <= 100))
        assert abs(bx) <= 1 and abs(bz) <= 1
        g = ref.random_gravity(rng)
        assert 9.7 <= np.linalg.norm(g) <= 9.9
        assert g[2] < 0 and g[1] != 0
    q, qd, qdd = ref.random_states(rng, 500)
    assert q.shape == qd.shape == qdd.shape == (500, 3)
    assert np.all(q >= ref.JOINT_LIMITS_RAD[:, 0]) and np.all(q <= ref.JOINT_LIMITS_RAD[:, 1])
    assert np.all(np.abs(qd) <= 2) and np.all(np.abs(qdd) <= 5)
