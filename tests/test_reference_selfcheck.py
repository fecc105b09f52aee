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


def _dT_dqd(q, qd, p, T=None):
    """dT/dqd by central differences in qd.

    T is exactly quadratic in qd, so the 2-point central difference has zero
    truncation error for any step; a large step keeps round-off tiny.
    ``T(q, qd)`` defaults to ``ref.kinetic_energy(q, qd, p)``.
    """
    if T is None:
        def T(qq, vv):
            return ref.kinetic_energy(qq, vv, p)
    h = 0.5
    out = np.empty(3)
    for i in range(3):
        e = np.zeros(3)
        e[i] = h
        out[i] = (T(q, qd + e) - T(q, qd - e)) / (2 * h)
    return out


def _euler_lagrange_fd(q, qd, qdd, p, g_s, T=None, V=None):
    """d/dt(dT/dqd) - dT/dq + dV/dq from finite differences of the energies.

    The total time derivative of dT/dqd along the trajectory
    (q + s qd, qd + s qdd) is a directional derivative in (q, qd) space:
    (d/dq dT/dqd) qd + (d/dqd dT/dqd) qdd.  ``T(q, qd)`` and ``V(q)``
    default to the reference energies with ``p`` and ``g_s``.
    """
    if T is None:
        def T(qq, vv):
            return ref.kinetic_energy(qq, vv, p)
    if V is None:
        def V(qq):
            return ref.potential_energy(qq, p, g_s)
    x0 = np.concatenate([q, qd])
    direction = np.concatenate([qd, qdd])

    def momentum(x):
        return _dT_dqd(x[:3], x[3:], p, T)

    ddt = _d4(momentum, x0, direction, 1e-3)
    dTdq = _grad4(lambda qq: T(qq, qd), q, 1e-3)
    dVdq = _grad4(V, q, 1e-3)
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
    assert p.shape == (17,) and len(ref.PARAM_NAMES) == 17
    assert ref.PARAM_NAMES[14:] == ("cn1", "cn2", "cn3")
    assert np.all(p[14:] == 0.0)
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
        p17 = ref.random_params(rng, cn=True)
        assert p17.shape == (17,)
        assert np.all(np.abs(p17[14:]) <= 0.3 * p17[6:9])
    q, qd, qdd = ref.random_states(rng, 500)
    assert q.shape == qd.shape == qdd.shape == (500, 3)
    assert np.all(q >= ref.JOINT_LIMITS_RAD[:, 0]) and np.all(q <= ref.JOINT_LIMITS_RAD[:, 1])
    assert np.all(np.abs(qd) <= 2) and np.all(np.abs(qdd) <= 5)
    # cn=True draws the same first 14 entries, then cn
    a = ref.random_params(np.random.default_rng(5))
    b = ref.random_params(np.random.default_rng(5), cn=True)
    assert a.shape == (14,) and np.array_equal(a, b[:14]) and np.all(b[14:] != 0)


# ---------------------------------------------------------------------------
# normal CoM offset cn (p of length 17)
# ---------------------------------------------------------------------------
def _rel(a, b):
    """Max |a - b| relative to max |b| per sample (last axis / last two axes)."""
    a, b = np.asarray(a), np.asarray(b)
    scale = np.max(np.abs(b.reshape(b.shape[0], -1)), axis=1) if b.ndim > 1 \
        else np.max(np.abs(b))
    diff = np.max(np.abs((a - b).reshape(b.shape[0], -1)), axis=1) if b.ndim > 1 \
        else np.max(np.abs(a - b))
    return float(np.max(diff / np.maximum(scale, 1e-300)))


@pytest.fixture(scope="module")
def batch_cn():
    rng = np.random.default_rng(4242)
    n = 200
    P = np.array([ref.random_params(rng, cn=True) for _ in range(n)])
    gs = np.array([ref.random_gravity(rng) for _ in range(n)])
    q, qd, qdd = ref.random_states(rng, n)
    return q, qd, qdd, P, gs


def test_rnea_with_cn_matches_euler_lagrange_of_energies():
    rng = np.random.default_rng(20260101)
    worst = 0.0
    for _ in range(50):
        p = ref.random_params(rng, cn=True)
        g_s = ref.random_gravity(rng)
        q, qd, qdd = (a[0] for a in ref.random_states(rng, 1))
        el, scale = _euler_lagrange_fd(q, qd, qdd, p, g_s)
        tau = ref.rnea(q, qd, qdd, p, g_s)
        worst = max(worst, np.max(np.abs(el - tau)) / max(scale, np.max(np.abs(tau))))
    assert worst < 1e-6, worst


def test_potential_gradient_is_gravity_torque_with_cn():
    rng = np.random.default_rng(41)
    for _ in range(30):
        p = ref.random_params(rng, cn=True)
        g_s = ref.random_gravity(rng)
        q = ref.random_states(rng, 1)[0][0]
        dVdq = _grad4(lambda qq: ref.potential_energy(qq, p, g_s), q, 1e-3)
        G = ref.gravity_torque(q, p, g_s)
        np.testing.assert_allclose(G, dVdq, rtol=0, atol=1e-8 * max(1.0, np.max(np.abs(G))))


def test_cn_changes_the_dynamics(batch_cn):
    q, qd, qdd, P, gs = batch_cn
    P0 = P.copy()
    P0[:, 14:] = 0.0
    d = ref.rnea(q, qd, qdd, P, gs) - ref.rnea(q, qd, qdd, P0, gs)
    assert np.all(np.max(np.abs(d), axis=1) > 1e-6)


def test_length_14_equals_length_17_with_zero_cn(batch):
    q, qd, qdd, P, gs = batch
    P17 = np.concatenate([P, np.zeros((len(P), 3))], axis=1)
    X = object()   # placeholder for the parameter argument
    checks = [
        (ref.rnea, (q, qd, qdd, X, gs)),
        (ref.inertia_matrix, (q, X)),
        (ref.coriolis_vector, (q, qd, X)),
        (ref.gravity_torque, (q, X, gs)),
        (ref.kinetic_energy, (q, qd, X)),
        (ref.potential_energy, (q, X, gs)),
        (ref.com_positions, (q, X)),
        (ref.com_jacobians, (q, X)),
        (ref.joint_positions, (q, X)),
        (ref.tool_point, (q, X)),
        (ref.standard_parameters, (X,)),
        (ref.base_parameters, (X,)),
        (ref.gravity_base_parameters, (X,)),
        (ref.regressor, (q, qd, qdd, X, gs)),
        (ref.base_regressor, (q, qd, qdd, X, gs)),
        (ref.gravity_regressor_standard, (q, X, gs)),
        (ref.gravity_base_regressor, (q, X, gs)),
        (ref.energy_regressors, (q, qd, X, gs)),
    ]
    for f, args in checks:
        a = f(*(P if x is X else x for x in args))
        b = f(*(P17 if x is X else x for x in args))
        np.testing.assert_array_equal(a, b, err_msg=f.__name__)
    # single parameter vector broadcast over a batch of states
    np.testing.assert_array_equal(ref.rnea(q, qd, qdd, ref.E20_PARAMS[:14], LEVEL),
                                  ref.rnea(q, qd, qdd, ref.E20_PARAMS, LEVEL))
    with pytest.raises(ValueError):
        ref.rnea(q, qd, qdd, np.zeros(15), LEVEL)


def test_com_positions_with_cn_by_definition(batch_cn):
    q, _, _, P, _ = batch_cn
    phi = np.cumsum(q, axis=1)
    u = np.stack([np.cos(phi), np.zeros_like(phi), np.sin(phi)], axis=-1)
    n = np.stack([-np.sin(phi), np.zeros_like(phi), np.cos(phi)], axis=-1)
    joints = ref.joint_positions(q, P)[:, :3]
    expected = joints + P[:, 3:6, None] * u + P[:, 14:17, None] * n
    np.testing.assert_allclose(ref.com_positions(q, P), expected, rtol=0, atol=1e-13)
    # the tool point and joints do not depend on cn
    P0 = P.copy()
    P0[:, 14:] = 0.0
    np.testing.assert_array_equal(ref.tool_point(q, P), ref.tool_point(q, P0))


def test_com_jacobians_match_finite_differences(batch_cn):
    q, _, _, P, _ = batch_cn
    J = ref.com_jacobians(q, P)
    assert J.shape == (len(q), 3, 3, 3)
    eye = np.eye(3)
    for i in range(3):
        d = _d4(lambda qq: ref.com_positions(qq, P), q, eye[i], 1e-3)
        np.testing.assert_allclose(J[..., i], d, rtol=0, atol=1e-10)
    # G = -sum_k m_k J_ck^T g_s
    _, _, _, _, gs = batch_cn
    G = -np.einsum("nk,nkji,nj->ni", P[:, 0:3], J, gs)
    assert _rel(ref.gravity_torque(q, P, gs), G) < 1e-12


def test_gravity_vertical_arm_with_cn_by_hand():
    """All links vertical: only cn gives a horizontal lever arm (-cn_k along x)."""
    p = ref.E20_PARAMS.copy()
    p[14:17] = [0.05, -0.03, 0.02]
    m, cn = p[0:3], p[14:17]
    G = ref.gravity_torque(np.deg2rad([90.0, 0.0, 0.0]), p, LEVEL)
    mc = m * cn
    np.testing.assert_allclose(G, -G0 * np.array([mc.sum(), mc[1:].sum(), mc[2]]),
                               rtol=1e-12, atol=1e-12)


def test_inertia_with_cn_by_hand(batch_cn):
    """D33 = I3 + m3 (c3^2 + cn3^2) at any q; straight arm D23, D22 by hand."""
    q, _, _, P, _ = batch_cn
    D = ref.inertia_matrix(q, P)
    m, c, L, inertia, cn = P[:, 0:3], P[:, 3:6], P[:, 6:9], P[:, 9:12], P[:, 14:17]
    jyy = inertia + m * (c**2 + cn**2)
    np.testing.assert_allclose(D[:, 2, 2], jyy[:, 2], rtol=1e-12)
    p = P[0]
    m, c, L, inertia, cn = p[0:3], p[3:6], p[6:9], p[9:12], p[14:17]
    D = ref.inertia_matrix(np.zeros(3), p)
    # joint 3 at distance L2 along x from joint 2; CoM 3 at (L2 + c3, cn3) from joint 2
    D23 = inertia[2] + m[2] * (c[2] * (L[1] + c[2]) + cn[2] ** 2)
    D22 = (inertia[1] + m[1] * (c[1] ** 2 + cn[1] ** 2)
           + inertia[2] + m[2] * ((L[1] + c[2]) ** 2 + cn[2] ** 2))
    np.testing.assert_allclose([D[1, 2], D[1, 1]], [D23, D22], rtol=1e-12)


# ---------------------------------------------------------------------------
# standard / base parameters and regressors
# ---------------------------------------------------------------------------
def _mv(Y, x):
    return np.einsum("...ij,...j->...i", Y, x)


def test_standard_parameters_by_definition(batch_cn):
    _, _, _, P, _ = batch_cn
    pi = ref.standard_parameters(P)
    assert pi.shape == (len(P), 12)
    assert ref.STANDARD_PARAM_NAMES == ("m1", "mx1", "mz1", "jyy1", "m2", "mx2", "mz2",
                                        "jyy2", "m3", "mx3", "mz3", "jyy3")
    for k in range(3):
        m, c, L, inertia, cn = (P[:, j] for j in (k, 3 + k, 6 + k, 9 + k, 14 + k))
        np.testing.assert_array_equal(pi[:, 4 * k], m)
        np.testing.assert_allclose(pi[:, 4 * k + 1], m * c, rtol=1e-15)
        np.testing.assert_allclose(pi[:, 4 * k + 2], m * cn, rtol=1e-15)
        np.testing.assert_allclose(pi[:, 4 * k + 3], inertia + m * (c**2 + cn**2), rtol=1e-14)


def test_regressor_reproduces_rnea(batch_cn):
    q, qd, qdd, P, gs = batch_cn
    Y = ref.regressor(q, qd, qdd, P, gs)
    assert Y.shape == (len(q), 3, 12)
    tau = ref.rnea(q, qd, qdd, P, gs)
    assert _rel(_mv(Y, ref.standard_parameters(P)), tau) < 1e-12
    # the parts: D, h, G
    zero = np.zeros_like(q)
    assert _rel(_mv(ref.regressor(q, zero, zero, P, gs), ref.standard_parameters(P)),
                ref.gravity_torque(q, P, gs)) < 1e-12
    assert _rel(_mv(ref.regressor(q, qd, zero, P, 0.0), ref.standard_parameters(P)),
                ref.coriolis_vector(q, qd, P)) < 1e-12
    for i in range(3):
        e = np.zeros_like(q)
        e[:, i] = 1.0
        assert _rel(_mv(ref.regressor(q, zero, e, P, np.zeros(3)), ref.standard_parameters(P)),
                    ref.inertia_matrix(q, P)[:, :, i]) < 1e-12


def test_regressor_depends_only_on_geometry(batch_cn):
    q, qd, qdd, P, gs = batch_cn
    P2 = P.copy()
    P2[:, [0, 1, 2, 3, 4, 5, 9, 10, 11, 12, 13, 14, 15, 16]] *= 1.7
    np.testing.assert_array_equal(ref.regressor(q, qd, qdd, P2, gs),
                                  ref.regressor(q, qd, qdd, P, gs))


def test_regressor_columns_are_euler_lagrange_of_energy_regressors():
    """Each column (a unit, possibly unphysical pi) against its own Lagrangian."""
    rng = np.random.default_rng(77)
    for _ in range(5):
        p = ref.random_params(rng, cn=True)
        g_s = ref.random_gravity(rng)
        q, qd, qdd = (a[0] for a in ref.random_states(rng, 1))
        Y = ref.regressor(q, qd, qdd, p, g_s)
        for j in range(12):
            def T(qq, vv, j=j):
                return ref.energy_regressors(qq, vv, p, g_s)[0][j]

            def V(qq, j=j):
                return ref.energy_regressors(qq, qd, p, g_s)[1][j]
            el, scale = _euler_lagrange_fd(q, qd, qdd, p, g_s, T=T, V=V)
            np.testing.assert_allclose(Y[:, j], el, rtol=0, atol=1e-7 * max(scale, 1.0),
                                       err_msg=ref.STANDARD_PARAM_NAMES[j])


def test_energy_regressors_reproduce_energies(batch_cn):
    q, qd, _, P, gs = batch_cn
    YT, YV = ref.energy_regressors(q, qd, P, gs)
    assert YT.shape == YV.shape == (len(q), 12)
    pi = ref.standard_parameters(P)
    T = ref.kinetic_energy(q, qd, P)
    V = ref.potential_energy(q, P, gs)
    np.testing.assert_allclose(np.sum(YT * pi, axis=1), T, rtol=1e-12)
    np.testing.assert_allclose(np.sum(YV * pi, axis=1), V, rtol=0,
                               atol=1e-12 * np.max(np.abs(V)))
    # single state, scalar results per column
    yt, yv = ref.energy_regressors(q[0], qd[0], P[0], gs[0])
    assert yt.shape == yv.shape == (12,)
    np.testing.assert_allclose(yt @ pi[0], T[0], rtol=1e-12)


def test_gravity_regressor_standard(batch_cn):
    q, _, _, P, gs = batch_cn
    Yg = ref.gravity_regressor_standard(q, P, gs)
    assert Yg.shape == (len(q), 3, 12)
    assert _rel(_mv(Yg, ref.standard_parameters(P)), ref.gravity_torque(q, P, gs)) < 1e-12
    assert np.all(Yg[..., [0, 3, 7, 11]] == 0.0)   # m1 and the jyy never enter G


def test_mass_columns_are_the_regrouped_combinations(batch_cn):
    """Y_m1 = 0, Y_m(k+1) = Y_mk + L_k Y_mxk + L_k^2 Y_jyyk (mass at the next joint)."""
    q, qd, qdd, P, gs = batch_cn
    L = P[:, 6:9, None]
    for Y in (ref.regressor(q, qd, qdd, P, gs), ref.gravity_regressor_standard(q, P, gs)):
        scale = np.max(np.abs(Y)) + 1.0
        np.testing.assert_allclose(Y[..., 0], 0.0, atol=1e-12 * scale)
        for k in range(2):
            comb = Y[..., 4 * k] + L[:, k] * Y[..., 4 * k + 1] + L[:, k] ** 2 * Y[..., 4 * k + 3]
            np.testing.assert_allclose(Y[..., 4 * (k + 1)], comb, rtol=0, atol=1e-12 * scale)


def test_base_parameters_closed_form(batch_cn):
    _, _, _, P, _ = batch_cn
    b = ref.base_parameters(P)
    assert b.shape == (len(P), 9)
    assert ref.BASE_PARAM_NAMES == ("MXR1", "MZR1", "YYR1", "MXR2", "MZR2", "YYR2",
                                    "MXR3", "MZR3", "YYR3")
    pi = ref.standard_parameters(P)
    m, L = P[:, 0:3], P[:, 6:9]
    M = [m[:, 1] + m[:, 2], m[:, 2], 0.0]
    for k in range(3):
        np.testing.assert_allclose(b[:, 3 * k], pi[:, 4 * k + 1] + L[:, k] * M[k], rtol=1e-14)
        np.testing.assert_array_equal(b[:, 3 * k + 1], pi[:, 4 * k + 2])
        np.testing.assert_allclose(b[:, 3 * k + 2], pi[:, 4 * k + 3] + L[:, k] ** 2 * M[k],
                                   rtol=1e-14)
    bg = ref.gravity_base_parameters(P)
    assert ref.GRAVITY_BASE_PARAM_NAMES == ("MXR1", "MZR1", "MXR2", "MZR2", "MXR3", "MZR3")
    np.testing.assert_array_equal(bg, b[:, [0, 1, 3, 4, 6, 7]])


def test_base_regressor_reproduces_rnea(batch_cn):
    q, qd, qdd, P, gs = batch_cn
    Yb = ref.base_regressor(q, qd, qdd, P, gs)
    assert Yb.shape == (len(q), 3, 9)
    assert _rel(_mv(Yb, ref.base_parameters(P)), ref.rnea(q, qd, qdd, P, gs)) < 1e-12
    Ygb = ref.gravity_base_regressor(q, P, gs)
    assert Ygb.shape == (len(q), 3, 6)
    assert _rel(_mv(Ygb, ref.gravity_base_parameters(P)), ref.gravity_torque(q, P, gs)) < 1e-12


def test_regressors_batched_match_scalar(batch_cn):
    q, qd, qdd, P, gs = batch_cn
    Y = ref.regressor(q, qd, qdd, P, gs)
    YT, YV = ref.energy_regressors(q, qd, P, gs)
    for i in range(0, len(q), 23):
        np.testing.assert_allclose(Y[i], ref.regressor(q[i], qd[i], qdd[i], P[i], gs[i]),
                                   rtol=1e-13, atol=1e-12)
        yt, yv = ref.energy_regressors(q[i], qd[i], P[i], gs[i])
        np.testing.assert_allclose(YT[i], yt, rtol=1e-13, atol=1e-12)
        np.testing.assert_allclose(YV[i], yv, rtol=1e-13, atol=1e-12)
    # one parameter vector for a batch of states
    Y1 = ref.regressor(q, qd, qdd, P[0], gs[0])
    np.testing.assert_allclose(Y1[5], ref.regressor(q[5], qd[5], qdd[5], P[0], gs[0]),
                               rtol=1e-13, atol=1e-12)


def _numerical_rank(A):
    s = np.linalg.svd(A, compute_uv=False)
    rank = int(np.sum(s > 1e-10 * s[0]))
    # a clear gap: the retained singular values are far from the dropped ones
    if rank < len(s):
        assert s[rank] < 1e-13 * s[0] and s[rank - 1] > 1e-4 * s[0], s / s[0]
    return rank


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_regressor_ranks(seed):
    rng = np.random.default_rng(seed)
    p = ref.random_params(rng, cn=True)
    g_s = ref.random_gravity(rng)
    q, qd, qdd = ref.random_states(rng, 50)
    assert _numerical_rank(ref.regressor(q, qd, qdd, p, g_s).reshape(-1, 12)) == 9
    assert _numerical_rank(ref.base_regressor(q, qd, qdd, p, g_s).reshape(-1, 9)) == 9
    assert _numerical_rank(ref.gravity_regressor_standard(q, p, g_s).reshape(-1, 12)) == 6
    assert _numerical_rank(ref.gravity_base_regressor(q, p, g_s).reshape(-1, 6)) == 6


def test_e20_base_parameters_by_hand():
    p = ref.E20_PARAMS
    m, c, L, inertia = p[0:3], p[3:6], p[6:9], p[9:12]
    b = ref.base_parameters(p)
    np.testing.assert_allclose(b[[1, 4, 7]], 0.0)
    np.testing.assert_allclose(b[0], m[0] * c[0] + L[0] * (m[1] + m[2]), rtol=1e-15)
    np.testing.assert_allclose(b[8], inertia[2] + m[2] * c[2] ** 2, rtol=1e-15)
    # straight arm on level ground: G1 = g (MXR1 + MXR2 + MXR3)
    G = ref.gravity_torque(np.zeros(3), p, LEVEL)
    np.testing.assert_allclose(G[0], G0 * (b[0] + b[3] + b[6]), rtol=1e-13)
