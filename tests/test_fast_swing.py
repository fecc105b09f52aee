"""FastArm's swing-model and moving-chassis methods: the same C as ArmModel, reused buffers,
clear errors (one state and batches)."""

import dataclasses
import math
import threading

import numpy as np
import pytest

from reference_spatial import random_swing_params, rnea_planar_locked, rnea_swing
from slopesim import ArmModel, FastArm, SlopesimError, SwingBody, default_params


@pytest.fixture(scope="module")
def states():
    rng = np.random.default_rng(20261222)
    n = 64
    arm = ArmModel()
    g_b = arm.chassis_gravity(rng.uniform(-0.5, 0.5, n), rng.uniform(-0.5, 0.5, n))
    return dict(q4=rng.uniform(-2, 2, (n, 4)), qd4=rng.uniform(-1.5, 1.5, (n, 4)), tau4=rng.uniform(-3e3, 3e3, (n, 4)),
                g_b=g_b, w=rng.normal(0, 0.4, (n, 3)), al=rng.normal(0, 2, (n, 3)), a=rng.normal(0, 3, (n, 3)), n=n)


def test_one_state_equals_armmodel_bit_for_bit(states):
    """Each one-state method is the same C call as ArmModel's batch path: identical results."""
    s, fa, arm = states, FastArm(swing=0.4), ArmModel()
    for k in range(s["n"]):
        q, qd, gb = s["q4"][k], s["qd4"][k], s["g_b"][k]
        for got, want in zip(fa.swing_all_terms(q, qd, gb), arm.swing_all_terms(q, qd, gb)):
            np.testing.assert_array_equal(got, want)
        np.testing.assert_array_equal(fa.swing_forward_dynamics(q, qd, s["tau4"][k], gb),
                                      arm.swing_forward_dynamics(q, qd, s["tau4"][k], gb))
        np.testing.assert_array_equal(fa.swing_base_terms(q, qd, s["w"][k], s["al"][k], s["a"][k]),
                                      arm.swing_base_terms(q, qd, s["w"][k], s["al"][k], s["a"][k]))
        np.testing.assert_array_equal(fa.base_terms(q[1:], qd[1:], s["w"][k], s["al"][k], s["a"][k]),
                                      arm.base_terms(q[1:], qd[1:], 0.4, s["w"][k], s["al"][k], s["a"][k]))


def test_against_the_spatial_newton_euler(states):
    """FastArm's inverse dynamics on a moving chassis vs tests/reference_spatial.py, custom swing
    parameters (measured 4e-15 relative; bound 1e-12)."""
    s, rng = states, np.random.default_rng(3)
    prm = default_params().replace(inertia_axial=(2.0, 0.6, 0.05), inertia_transverse=(27.0, 6.2, 0.52),
                                   swing_body=SwingBody(700.0, -0.4, 0.6, 120.0))
    fa = FastArm(prm, swing=-0.7)
    errs = []
    for k in range(s["n"]):
        q, qd, gb = s["q4"][k], s["qd4"][k], s["g_b"][k]
        qdd = rng.uniform(-2, 2, 4)
        D, h, G = fa.swing_all_terms(q, qd, gb)
        tau = D @ qdd + h + G + fa.swing_base_terms(q, qd, s["w"][k], s["al"][k], s["a"][k])
        ref = rnea_swing(q, qd, qdd, prm.vector(), prm.swing_vector(), gb, s["w"][k], s["al"][k], s["a"][k])
        errs.append(np.abs(tau - ref).max() / np.abs(ref).max())
        D3, h3, G3 = (x.copy() for x in fa.all_terms(q[1:], qd[1:], np.array([[math.cos(-0.7), math.sin(-0.7), 0],
                                                                                [-math.sin(-0.7), math.cos(-0.7), 0],
                                                                                [0, 0, 1]]) @ gb))
        tau3 = D3 @ qdd[1:] + h3 + G3 + fa.base_terms(q[1:], qd[1:], s["w"][k], s["al"][k], s["a"][k])
        ref3 = rnea_planar_locked(q[1:], qd[1:], qdd[1:], -0.7, prm.vector(), prm.swing_vector(), gb,
                                  s["w"][k], s["al"][k], s["a"][k])
        errs.append(np.abs(tau3 - ref3).max() / np.abs(ref3).max())
    assert max(errs) < 1e-12, max(errs)


def test_batches_equal_one_state(states):
    s, fa = states, FastArm(swing=0.25)
    D, h, G = fa.swing_all_terms_batch(s["q4"], s["qd4"], s["g_b"])
    b4 = fa.swing_base_terms_batch(s["q4"], s["qd4"], s["w"], s["al"], s["a"])
    b3 = fa.base_terms_batch(s["q4"][:, 1:], s["qd4"][:, 1:], s["w"][0], s["al"], s["a"])
    sw = np.linspace(-1, 1, s["n"])
    b3s = fa.base_terms_batch(s["q4"][:, 1:], s["qd4"][:, 1:], s["w"], s["al"], s["a"], swing=sw)
    arm = ArmModel()
    for k in range(s["n"]):
        for got, want in zip((D[k], h[k], G[k]), fa.swing_all_terms(s["q4"][k], s["qd4"][k], s["g_b"][k])):
            np.testing.assert_array_equal(got, want)
        np.testing.assert_array_equal(b4[k], fa.swing_base_terms(s["q4"][k], s["qd4"][k], s["w"][k], s["al"][k],
                                                                 s["a"][k]))
        np.testing.assert_array_equal(b3[k], fa.base_terms(s["q4"][k, 1:], s["qd4"][k, 1:], s["w"][0], s["al"][k],
                                                           s["a"][k]))
        np.testing.assert_array_equal(b3s[k], arm.base_terms(s["q4"][k, 1:], s["qd4"][k, 1:], sw[k], s["w"][k],
                                                             s["al"][k], s["a"][k]))


def test_results_are_reused_buffers_and_nan_after_an_error():
    fa = FastArm()
    gb = [0.0, 0.0, -9.81]
    D, h, G = fa.swing_all_terms([0.1, 0.2, -0.5, 0.1], [0.1, 0.2, 0.3, 0.4], gb)
    first = G.copy()
    D2, _, G2 = fa.swing_all_terms([1.0, 0.7, -1.0, 0.5], [0.0, 0.0, 0.0, 0.0], gb)
    assert D is D2 and G is G2 and not np.allclose(first, G2)
    np.testing.assert_array_equal(D, D.T)
    with pytest.raises(SlopesimError, match="slopesim_swing_base_terms: SLOPESIM_E_NONFINITE"):
        fa.swing_base_terms([0.0] * 4, [0.0] * 4, [0.0, math.nan, 0.0], [0.0] * 3, [0.0] * 3)
    assert np.all(np.isnan(fa._sb))


def test_bad_input_is_a_clear_error():
    fa = FastArm()
    with pytest.raises(ValueError, match="q: expected 4 numbers"):
        fa.swing_all_terms([0.1, 0.2, 0.3], [0.0] * 4, [0, 0, -9.81])
    with pytest.raises(ValueError, match="g_b: expected 3 numbers"):
        fa.swing_forward_dynamics([0.0] * 4, [0.0] * 4, [0.0] * 4, [0, -9.81])
    with pytest.raises(ValueError, match="a_b: expected 3 numbers"):
        fa.base_terms([0.0] * 3, [0.0] * 3, [0.0] * 3, [0.0] * 3, ["x", 0, 0])
    with pytest.raises(TypeError, match="missing .*required.* argument.*'a_b'"):
        fa.swing_base_terms([0.0] * 4, [0.0] * 4, [0.0] * 3, [0.0] * 3)
    with pytest.raises(ValueError, match=r"q: expected shape \(N, 4\)"):
        fa.swing_all_terms_batch(np.zeros((5, 3)), np.zeros((5, 4)), [0, 0, -9.81])
    with pytest.raises(ValueError, match=r"swing: expected a number or shape \(5,\)"):
        fa.base_terms_batch(np.zeros((5, 3)), np.zeros((5, 3)), [0.0] * 3, [0.0] * 3, [0.0] * 3, swing=np.zeros(4))


def test_bad_swing_parameters_are_e_param():
    """A swing vector out of range (here a negative swing-body inertia, built past the TOML checks)
    is the C library's SLOPESIM_E_PARAM on every swing method, with NaN outputs."""
    prm = dataclasses.replace(default_params(), swing_body=SwingBody(950.0, -0.25, 0.45, -1.0))
    fa = FastArm(prm)
    z4, z3 = [0.0] * 4, [0.0] * 3
    for call, name in ((lambda: fa.swing_all_terms(z4, z4, [0, 0, -9.81]), "swing_all_terms"),
                       (lambda: fa.swing_forward_dynamics(z4, z4, z4, [0, 0, -9.81]), "swing_forward_dynamics"),
                       (lambda: fa.swing_base_terms(z4, z4, z3, z3, z3), "swing_base_terms"),
                       (lambda: fa.swing_base_terms_batch(np.zeros((2, 4)), np.zeros((2, 4)), z3, z3, z3),
                        "swing_base_terms_batch"),
                       # the whole ps is checked, though the planar base terms do not use the swing body
                       (lambda: fa.base_terms(z3, z3, z3, z3, z3), "base_terms")):
        with pytest.raises(SlopesimError, match=f"slopesim_{name}: SLOPESIM_E_PARAM") as info:
            call()
        assert info.value.status == 3
    assert np.all(np.isnan(fa._sb)) and np.all(np.isnan(fa._b))


def test_one_state_calls_belong_to_the_creating_thread():
    fa = FastArm()
    out = {}

    def other():
        try:
            fa.swing_all_terms([0.0] * 4, [0.0] * 4, [0, 0, -9.81])
        except RuntimeError as exc:
            out["err"] = str(exc)
    t = threading.Thread(target=other)
    t.start()
    t.join()
    assert "give each thread its own FastArm" in out["err"]
