"""The compiled generated C equals the CasADi Functions; single and batched calls agree."""

import numpy as np
import pytest

from conftest import random_cases, rel_err
from reference_spatial import random_swing_params
from slopesim import rotation_from_pitch_roll
from slopesim.backends import get_backend
from slopesim.generated import manifest

TOL = 1e-12


def _random_inputs(rng, fname, n):
    info = manifest()["functions"][fname]
    q, qd, qdd, p, g_s = random_cases(rng, n)
    pitch = rng.uniform(-0.5, 0.5, n)
    roll = rng.uniform(-0.5, 0.5, n)
    R = rotation_from_pitch_roll(pitch, roll)
    pool = {"q": q, "qd": qd, "qdd": qdd, "tau": qdd * 100.0, "p": p, "g_s": g_s,
            "R_bw": np.swapaxes(R, 1, 2).reshape(n, 9),  # column-major per sample
            "swing": rng.uniform(-3, 3, (n, 1)), "g": rng.uniform(9.7, 9.9, (n, 1)),
            "pitch": pitch[:, None], "roll": roll[:, None],
            # the swing model: the swing angle psi before the planar joints, the swing parameters
            "q4": np.column_stack([rng.uniform(-3, 3, n), q]), "qd4": np.column_stack([rng.uniform(-2, 2, n), qd]),
            "tau4": np.column_stack([rng.uniform(-1e4, 1e4, n), qdd * 100.0]),
            "ps": np.array([random_swing_params(rng, p[k]) for k in range(n)]), "g_b": g_s,
            "omega_b": rng.normal(0, 0.5, (n, 3)), "alpha_b": rng.normal(0, 2, (n, 3)), "a_b": rng.normal(0, 3, (n, 3))}
    four = {"q": "q4", "qd": "qd4", "tau": "tau4"}
    return [np.ascontiguousarray(pool[four[name] if (name in four and shape == [4, 1]) else name])
            for name, shape in info["inputs"]]


@pytest.mark.parametrize("fname", sorted(manifest()["functions"]))
def test_c_equals_casadi(fname, rng):
    n = 400
    inputs = _random_inputs(rng, fname, n)
    out_ca = get_backend("reference").evaluate(fname, inputs, n)
    out_c = get_backend("c").evaluate(fname, inputs, n)
    assert len(out_ca) == len(out_c)
    for a, b in zip(out_c, out_ca):
        assert a.shape == b.shape == (n, a.shape[1])
        assert rel_err(a, b) < TOL


# all_terms of one state against the independent Newton-Euler reference (tests/reference.py):
# measured max 2.5e-15 (D), 9.3e-15 (h), 1.4e-15 (G) relative over 1000 random cases
TOL_RNEA = 1e-13


def test_single_state_equals_row_of_batch(arm, rng, ref):
    q, qd, _, p, g_s = random_cases(rng, 5)
    D, h, G = arm.all_terms(q, qd, g_s, p=p)
    for k in range(5):
        Dk, hk, Gk = arm.all_terms(q[k], qd[k], g_s[k], p=p[k])
        assert Dk.shape == (3, 3) and hk.shape == (3,) and Gk.shape == (3,)
        np.testing.assert_array_equal(Dk, D[k])
        np.testing.assert_array_equal(hk, h[k])
        np.testing.assert_array_equal(Gk, G[k])
        assert rel_err(Dk, ref.inertia_matrix(q[k], p[k])) < TOL_RNEA
        assert rel_err(hk, ref.coriolis_vector(q[k], qd[k], p[k])) < TOL_RNEA
        assert rel_err(Gk, ref.gravity_torque(q[k], p[k], g_s[k])) < TOL_RNEA


def test_shared_vector_broadcasts_over_batch(arm, rng):
    q, _, _, _, _ = random_cases(rng, 50)
    g = arm.gravity_vector(0.2)
    G = arm.gravity_torque(q, g)
    assert G.shape == (50, 3)
    np.testing.assert_array_equal(G[7], arm.gravity_torque(q[7], g))


def test_output_shapes(arm):
    q = np.zeros((4, 3))
    assert arm.inertia_matrix(q).shape == (4, 3, 3)
    assert arm.com_positions(q).shape == (4, 3, 3)
    assert arm.com_jacobians(q).shape == (4, 3, 3, 3)
    tip, J, phi = arm.tool_kinematics(q)
    assert tip.shape == (4, 2) and J.shape == (4, 2, 3) and phi.shape == (4,)
    assert arm.kinetic_energy(q, q).shape == (4,)
    assert np.ndim(arm.kinetic_energy(q[0], q[0])) == 0


def test_strided_and_non_float_inputs(arm):
    """Views (e.g. a column of a matrix), ints and lists give the same result as a fresh array."""
    M = np.radians([[35.0, 1.0], [-50.0, 2.0], [10.0, 3.0]])
    g = arm.gravity_vector(0.1)
    expected = arm.gravity_torque(np.ascontiguousarray(M[:, 0]), g)
    np.testing.assert_array_equal(arm.gravity_torque(M[:, 0], g), expected)
    np.testing.assert_array_equal(arm.gravity_torque(list(M[:, 0]), g), expected)
    Q = np.asfortranarray(np.radians([[35.0, -50.0, 10.0], [20.0, -80.0, 60.0]]))
    np.testing.assert_array_equal(arm.gravity_torque(Q, g)[0], expected)
    np.testing.assert_array_equal(arm.gravity_torque([0, 0, 0], g), arm.gravity_torque(np.zeros(3), g))
