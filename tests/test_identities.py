"""Mathematical identities of the generated terms, and Lemma 1 (parked-base reuse of D and h)."""

import itertools

import numpy as np
import pytest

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


@pytest.mark.parametrize("pitch_deg, roll_deg", [(0, 0), (5, 0), (10, 3), (-15, 8), (25, -20)])
def test_lemma1_inertia_and_coriolis_independent_of_attitude(arm, rng, pitch_deg, roll_deg):
    q, qd, _, _, _ = random_cases(rng, 100)
    level = arm.gravity_vector()
    tilted = arm.gravity_vector(np.radians(pitch_deg), np.radians(roll_deg))
    D0, h0, G0 = arm.all_terms(q, qd, level)
    D1, h1, G1 = arm.all_terms(q, qd, tilted)
    assert np.array_equal(D0, D1) and np.array_equal(h0, h1)  # exactly, not approximately
    if pitch_deg or roll_deg:
        assert np.max(np.abs(G1 - G0)) > 1.0  # only gravity moves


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
