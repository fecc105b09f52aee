"""Mathematical identities of the generated terms, and Lemma 1 (parked-base reuse of D and h)."""

import itertools

import numpy as np

from conftest import random_cases, rel_err
from slopesim import rotation_from_pitch_roll


def limit_grid(arm, n=9):
    lim = arm.params.limits_array
    axes = [np.linspace(lo, hi, n) for lo, hi in lim]
    return np.array(list(itertools.product(*axes)))


def test_inertia_symmetric_positive_definite_over_joint_limits(arm):
    q = limit_grid(arm)
    D = arm.inertia_matrix(q)
    assert np.array_equal(D, np.swapaxes(D, 1, 2))
    assert np.min(np.linalg.eigvalsh(D)) > 0
    # also for random physically valid parameters
    q, _, _, p, _ = random_cases(np.random.default_rng(3), 500)
    D = arm.inertia_matrix(q, p=p)
    assert np.min(np.linalg.eigvalsh(D)) > 0


def test_coriolis_vanishes_at_rest_and_is_quadratic_in_rates(arm, rng):
    q, qd, _, p, _ = random_cases(rng, 200)
    assert np.all(arm.coriolis_vector(q, np.zeros_like(qd), p=p) == 0.0)
    h1 = arm.coriolis_vector(q, qd, p=p)
    h2 = arm.coriolis_vector(q, 2.5 * qd, p=p)
    assert rel_err(h2, 6.25 * h1) < 1e-12


def test_christoffel_matrix_reproduces_h(arm, rng):
    q, qd, _, p, _ = random_cases(rng, 200)
    C = arm.coriolis_matrix(q, qd, p=p)
    assert rel_err(np.einsum("nij,nj->ni", C, qd), arm.coriolis_vector(q, qd, p=p)) < 1e-12


def test_ddot_minus_2c_is_skew_symmetric(arm, rng):
    q, qd, _, p, _ = random_cases(rng, 200)
    eps = 1e-6
    Ddot = (arm.inertia_matrix(q + eps * qd, p=p) - arm.inertia_matrix(q - eps * qd, p=p)) / (2 * eps)
    N = Ddot - 2 * arm.coriolis_matrix(q, qd, p=p)
    scale = np.max(np.abs(Ddot)) + 1.0
    assert np.max(np.abs(N + np.swapaxes(N, 1, 2))) < 1e-6 * scale
    # and a non-trivial N (so the check can fail)
    assert np.max(np.abs(N)) > 1e-3


def test_gravity_linear_in_g_and_blind_to_lateral_component(arm, rng):
    q, _, _, p, g1 = random_cases(rng, 200)
    g2 = rng.normal(size=g1.shape) * 9.81
    a, b = 0.7, -1.3
    G = arm.gravity_torque(q, a * g1 + b * g2, p=p)
    assert rel_err(G, a * arm.gravity_torque(q, g1, p=p) + b * arm.gravity_torque(q, g2, p=p)) < 1e-12
    g_lat = g1.copy()
    g_lat[:, 1] += 5.0
    assert np.array_equal(arm.gravity_torque(q, g_lat, p=p), arm.gravity_torque(q, g1, p=p))


def gravity_swing(pitch, roll, swing, g):
    """g^S = R_z(swing)^T R_x(roll)^T R_y(-pitch)^T (0, 0, -g), written out from docs/MODEL.md
    (independent of slopesim.attitude); arrays broadcast."""
    ca, sa, cr, sr = np.cos(pitch), np.sin(pitch), np.cos(roll), np.sin(roll)
    cs, ss = np.cos(swing), np.sin(swing)
    bx, by, bz = -g * sa, -g * ca * sr, -g * ca * cr        # R_B^W^T g^W, in the body frame
    return np.stack([cs * bx + ss * by, -ss * bx + cs * by, bz], axis=-1)


# Lemma 1 as a property that can fail: D and h take no attitude input, so instead the FULL inverse
# dynamics tau = D qdd + h + G is held to (a) changing with the attitude only through G and (b) the
# independent Newton-Euler torque (tests/reference.py) under each attitude's own gravity vector.
# Measured over 4000 random states, parameters and attitudes (both backends), relative to the
# largest |tau| of each sample: (b) 2.3e-14, (a) 2.9e-16.
TOL_TAU_RNEA = 1e-12
TOL_TAU_DIFF = 1e-14


def test_lemma1_attitude_enters_inverse_dynamics_only_through_gravity(arm, ref, rng):
    n = 400
    q, qd, qdd, p, _ = random_cases(rng, n)
    g = arm.params.g
    # attitude A: pitch and roll in +-35 deg, any swing; B: level ground for the first quarter,
    # another random attitude for the rest
    att_a = [rng.uniform(-0.6, 0.6, n), rng.uniform(-0.6, 0.6, n), rng.uniform(-np.pi, np.pi, n)]
    att_b = [rng.uniform(-0.6, 0.6, n), rng.uniform(-0.6, 0.6, n), rng.uniform(-np.pi, np.pi, n)]
    for x in att_b:
        x[: n // 4] = 0.0
    tau, G = [], []
    for pitch, roll, swing in (att_a, att_b):
        g_s = arm.gravity_vector(pitch, roll, swing)
        t = arm.inverse_dynamics(q, qd, qdd, g_s, p=p)
        assert rel_err(t, ref.rnea(q, qd, qdd, p, gravity_swing(pitch, roll, swing, g))) < TOL_TAU_RNEA
        tau.append(t)
        G.append(arm.gravity_torque(q, g_s, p=p))
    scale = np.maximum(np.abs(tau[0]).max(axis=1), np.abs(tau[1]).max(axis=1))[:, None]
    assert np.max(np.abs((tau[0] - tau[1]) - (G[0] - G[1])) / scale) < TOL_TAU_DIFF
    # the attitude change is not a no-op: gravity, and so tau, really moves
    assert np.median(np.max(np.abs(G[0] - G[1]), axis=1)) > 10.0


def test_lemma1_identity_attitude_is_level_ground(arm, rng):
    q, _, _, _, _ = random_cases(rng, 100)
    g_identity = arm.gravity_vector(R_bw=np.eye(3))
    np.testing.assert_array_equal(g_identity, [0.0, 0.0, -arm.params.g])
    np.testing.assert_array_equal(arm.gravity_torque(q, g_identity),
                                  arm.gravity_torque(q, arm.gravity_vector(0.0, 0.0)))
    # a general rotation matrix gives the same g^S as pitch/roll
    R = rotation_from_pitch_roll(np.radians(7.0), np.radians(-4.0))
    np.testing.assert_allclose(arm.gravity_vector(R_bw=R),
                               arm.gravity_vector(np.radians(7.0), np.radians(-4.0)), atol=1e-14)


def test_pitch_equals_rotating_the_boom(arm, rng):
    """On the planar chain, pitching the chassis by a acts on G like adding a to q1
    with the base offset rotated too; with zero base offset it is exactly q1 + a."""
    q, _, _, p, _ = random_cases(rng, 100)
    p = p.copy()
    p[:, 12:14] = 0.0
    a = np.radians(9.0)
    G_pitch = arm.gravity_torque(q, arm.gravity_vector(a), p=p)
    G_shift = arm.gravity_torque(q + [a, 0, 0], arm.gravity_vector(0.0), p=p)
    assert rel_err(G_pitch, G_shift) < 1e-12
