"""The generated D, h, G agree with an independent recursive Newton-Euler formulation.

1000+ seeded random states within the joint limits, each with its own random
parameter set and random attitude (including a lateral gravity component).
"""

import numpy as np
import pytest

from conftest import random_cases, rel_err

N = 1200
TOL = 1e-9


@pytest.fixture(scope="module")
def cases():
    return random_cases(np.random.default_rng(7), N)


def test_inertia_matrix_matches_rnea(arm, ref, cases):
    q, _, _, p, _ = cases
    assert rel_err(arm.inertia_matrix(q, p=p), ref.inertia_matrix(q, p)) < TOL


def test_coriolis_vector_matches_rnea(arm, ref, cases):
    q, qd, _, p, _ = cases
    assert rel_err(arm.coriolis_vector(q, qd, p=p), ref.coriolis_vector(q, qd, p)) < TOL


def test_gravity_torque_matches_rnea(arm, ref, cases):
    q, _, _, p, g_s = cases
    assert rel_err(arm.gravity_torque(q, g_s, p=p), ref.gravity_torque(q, p, g_s)) < TOL


def test_inverse_dynamics_matches_full_rnea(arm, ref, cases):
    q, qd, qdd, p, g_s = cases
    assert rel_err(arm.inverse_dynamics(q, qd, qdd, g_s, p=p), ref.rnea(q, qd, qdd, p, g_s)) < TOL


def test_all_terms_equals_separate_functions(arm, cases):
    q, qd, _, p, g_s = cases
    D, h, G = arm.all_terms(q, qd, g_s, p=p)
    assert rel_err(D, arm.inertia_matrix(q, p=p)) < 1e-13
    assert rel_err(h, arm.coriolis_vector(q, qd, p=p)) < 1e-13
    assert rel_err(G, arm.gravity_torque(q, g_s, p=p)) < 1e-13


def test_forward_dynamics_inverts_rnea(arm, ref, cases):
    q, qd, qdd, p, g_s = cases
    tau = ref.rnea(q, qd, qdd, p, g_s)
    qdd_fd = arm.forward_dynamics(q, qd, tau, g_s, p=p)
    # conditioning of D amplifies rounding: compare in the D-weighted sense too
    assert rel_err(qdd_fd, qdd) < 1e-7
    D = ref.inertia_matrix(q, p)
    assert rel_err(np.einsum("nij,nj->ni", D, qdd_fd), np.einsum("nij,nj->ni", D, qdd)) < 1e-9


def test_energies_match_reference(arm, ref, cases):
    q, qd, _, p, g_s = cases
    assert rel_err(arm.kinetic_energy(q, qd, p=p), ref.kinetic_energy(q, qd, p)) < TOL
    V = arm.potential_energy(q, g_s, p=p)
    Vr = ref.potential_energy(q, p, g_s)
    assert np.max(np.abs(V - Vr) / np.maximum(np.abs(Vr), 1.0)) < TOL


def test_com_positions_and_tool_point_match_reference(arm, ref, cases):
    q, _, _, p, _ = cases
    assert rel_err(arm.com_positions(q, p=p), ref.com_positions(q, p)) < TOL
    assert rel_err(arm.tool_point(q, p=p), ref.tool_point(q, p)) < TOL
    np.testing.assert_allclose(arm.tool_orientation(q, p=p), q.sum(axis=1), rtol=0, atol=1e-15)


def test_jacobians_match_finite_differences_of_reference(arm, ref, cases):
    q, _, _, p, _ = cases
    q, p = q[:100], p[:100]
    J = arm.com_jacobians(q, p=p)           # (N, 3 links, 3, 3)
    _, Jt, _ = arm.tool_kinematics(q, p=p)  # (N, 2, 3)
    eps = 1e-6
    for i in range(3):
        dq = np.zeros(3)
        dq[i] = eps
        d_com = (ref.com_positions(q + dq, p) - ref.com_positions(q - dq, p)) / (2 * eps)
        d_tip = (ref.tool_point(q + dq, p) - ref.tool_point(q - dq, p)) / (2 * eps)
        np.testing.assert_allclose(J[:, :, :, i], d_com, atol=1e-7)
        np.testing.assert_allclose(Jt[:, :, i], d_tip, atol=1e-7)


def test_gravity_torque_is_minus_sum_of_jacobian_transpose_forces(arm, cases):
    """Eq. 4: G = -sum_k m_k J_ck^T g^S, from the generated CoM Jacobians."""
    q, _, _, p, g_s = cases
    J = arm.com_jacobians(q, p=p)
    m = p[:, 0:3]
    G = -np.einsum("nk,nkji,nj->ni", m, J, g_s)
    assert rel_err(arm.gravity_torque(q, g_s, p=p), G) < 1e-12
