"""slopesim.FastArm (the native module's one-state and batch calls) and the hand-written C of bench/ against the references."""

import ctypes
import dataclasses
import math
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from conftest import rel_err
from slopesim import ArmModel, default_params
from slopesim.fast import FastArm, SlopesimError

ROOT = Path(__file__).resolve().parent.parent
TOL = 1e-12


def _params_from_vector(p, g=9.81):
    base = default_params()
    return dataclasses.replace(base, mass=tuple(p[0:3]), com=tuple(p[3:6]), length=tuple(p[6:9]),
                               inertia=tuple(p[9:12]), base=tuple(p[12:14]),
                               com_normal=tuple(p[14:17]) if len(p) > 14 else (0.0, 0.0, 0.0), g=g,
                               source="random")


def _param_sets(rng, k=4):
    """The E20 set and k random parameter sets (with a random gravity magnitude)."""
    sets = [default_params()]
    for _ in range(k):
        from reference import random_params
        sets.append(_params_from_vector(random_params(rng), g=rng.uniform(9.7, 9.9)))
    return sets


def test_single_state_matches_casadi_and_rnea(rng, ref):
    for prm in _param_sets(rng):
        swing = rng.uniform(-1.0, 1.0)
        fa = FastArm(prm, swing=swing)
        arm = ArmModel(prm, backend="reference")
        p = prm.vector()
        q, qd, _ = ref.random_states(rng, 40)
        tau = rng.uniform(-2000, 2000, (40, 3))
        pitch, roll = rng.uniform(-0.5, 0.5, (2, 40))
        for k in range(40):
            g_s = arm.gravity_vector(pitch[k], roll[k], swing)
            G_ref = arm.gravity_torque(q[k], g_s)
            assert rel_err(fa.gravity_update(q[k], pitch[k], roll[k]), G_ref) < TOL
            assert rel_err(fa.gravity_update(tuple(q[k]), float(pitch[k]), float(roll[k])), G_ref) < TOL
            assert rel_err(fa.gravity_torque(list(q[k]), g_s), G_ref) < TOL
            assert rel_err(G_ref, ref.gravity_torque(q[k], p, g_s)) < 1e-10
            D, h, G = fa.all_terms(q[k], qd[k], g_s)
            D_ref, h_ref, G2 = arm.all_terms(q[k], qd[k], g_s)
            assert rel_err(D, D_ref) < TOL and rel_err(h, h_ref) < TOL and rel_err(G, G2) < TOL
            assert rel_err(D, ref.inertia_matrix(q[k], p)) < 1e-10
            assert rel_err(h, ref.coriolis_vector(q[k], qd[k], p)) < 1e-9
            qdd = fa.forward_dynamics(q[k], qd[k], tau[k], g_s)
            assert rel_err(qdd, arm.forward_dynamics(q[k], qd[k], tau[k], g_s)) < TOL
            tau_back = ref.rnea(q[k], qd[k], qdd, p, g_s)
            assert rel_err(tau_back, tau[k]) < 1e-9


def test_inverse_kinematics_round_trip(rng):
    prm = default_params()
    fa = FastArm(prm)
    arm = ArmModel(prm, backend="reference")
    lim = prm.limits_array
    q = rng.uniform(lim[:, 0], lim[:, 1], (200, 3))
    tip, _, phi = arm.tool_kinematics(q)
    for k in range(len(q)):
        branch = "up" if q[k, 1] <= 0 else "down"
        got = fa.inverse_kinematics(tip[k, 0], tip[k, 1], phi[k], branch)
        assert np.max(np.abs(got - q[k])) < 1e-9
    from slopesim.ik import inverse_kinematics
    q_py = inverse_kinematics(tip[0, 0], tip[0, 1], phi[0], prm, branch="up" if q[0, 1] <= 0 else "down",
                              check_limits=False)
    got = fa.inverse_kinematics(tip[0, 0], tip[0, 1], phi[0], "up" if q[0, 1] <= 0 else "down")
    assert np.max(np.abs(got - q_py)) < 1e-12


def test_batches_match_single_state(rng, ref):
    prm = _params_from_vector(ref.random_params(rng))
    fa = FastArm(prm, swing=0.3)
    arm = ArmModel(prm, backend="reference")
    n = 300
    q, qd, _ = ref.random_states(rng, n)
    tau = rng.uniform(-500, 500, (n, 3))
    pitch, roll = rng.uniform(-0.5, 0.5, (2, n))
    g_s = arm.gravity_vector(pitch, roll, 0.3)
    G_ref = arm.gravity_torque(q, g_s)
    assert rel_err(fa.gravity_update_batch(q, pitch, roll), G_ref) < TOL
    assert rel_err(fa.gravity_swing_batch(pitch, roll), g_s) < TOL
    assert rel_err(fa.gravity_torque_batch(q, g_s), G_ref) < TOL
    # one attitude for the whole batch: stride 0
    assert rel_err(fa.gravity_update_batch(q, 0.1, -0.2), arm.gravity_torque(q, arm.gravity_vector(0.1, -0.2, 0.3))) < TOL
    assert rel_err(fa.gravity_torque_batch(q, g_s[0]), arm.gravity_torque(q, g_s[0])) < TOL
    D, h, G = fa.all_terms_batch(q, qd, g_s)
    D_ref, h_ref, G2 = arm.all_terms(q, qd, g_s)
    assert rel_err(D, D_ref) < TOL and rel_err(h, h_ref) < TOL and rel_err(G, G2) < TOL
    assert rel_err(fa.forward_dynamics_batch(q, qd, tau, g_s), arm.forward_dynamics(q, qd, tau, g_s)) < TOL
    out = np.empty((n, 3))
    assert fa.forward_dynamics_batch(q, qd, tau, g_s, out=out) is out
    with pytest.raises(ValueError, match="out"):
        fa.gravity_torque_batch(q, g_s, out=np.empty((n, 2)))
    with pytest.raises(ValueError, match="qd"):
        fa.all_terms_batch(q, qd[:-1], g_s)
    with pytest.raises(ValueError, match="pitch"):
        fa.gravity_update_batch(q, pitch[:-1], roll)
    assert fa.gravity_torque_batch(np.empty((0, 3)), g_s[0]).shape == (0, 3)


def test_results_are_reused_buffers():
    fa = FastArm()
    a = fa.gravity_update([0.1, -0.5, 0.2], 0.0, 0.0)
    first = a.copy()
    b = fa.gravity_update([0.7, -1.0, 0.5], 0.2, 0.0)
    assert a is b and not np.allclose(first, b)
    D, h, G = fa.all_terms([0.1, -0.5, 0.2], [0.1, 0.2, 0.3], [0.0, 0.0, -9.81])
    assert D.shape == (3, 3) and np.allclose(D, D.T)


def test_keyword_arguments_as_documented():
    fa = FastArm()
    q, qd, gs = [0.1, -0.5, 0.2], [0.1, 0.2, 0.3], [0.0, 0.0, -9.81]
    G = fa.gravity_update(q, 0.1, 0.02).copy()
    np.testing.assert_array_equal(fa.gravity_update(q=q, pitch=0.1, roll=0.02), G)
    np.testing.assert_array_equal(fa.gravity_update(q, roll=0.02, pitch=0.1), G)
    Gt = fa.gravity_torque(q, gs).copy()
    np.testing.assert_array_equal(fa.gravity_torque(q, g_s=gs), Gt)
    D = fa.all_terms(q, qd, gs)[0].copy()
    np.testing.assert_array_equal(fa.all_terms(q=q, qd=qd, g_s=gs)[0], D)
    qdd = fa.forward_dynamics(q, qd, [1.0, 2.0, 3.0], gs).copy()
    np.testing.assert_array_equal(fa.forward_dynamics(q, qd, tau=[1.0, 2.0, 3.0], g_s=gs), qdd)
    up = fa.inverse_kinematics(2.5, 0.5, 0.0).copy()
    down = fa.inverse_kinematics(2.5, 0.5, 0.0, branch="down").copy()
    assert up[1] < 0 < down[1]
    np.testing.assert_array_equal(fa.inverse_kinematics(x=2.5, z=0.5, phi=0.0, branch="up"), up)
    with pytest.raises(TypeError, match="unexpected keyword argument 'pich'"):
        fa.gravity_update(q, pich=0.1, roll=0.0)
    with pytest.raises(TypeError, match="multiple values for argument 'q'"):
        fa.gravity_update(q, 0.1, 0.0, q=q)
    with pytest.raises(TypeError, match="missing .*required.* argument.*'roll'"):
        fa.gravity_update(q, 0.1)
    with pytest.raises(TypeError):
        fa.gravity_update(q, 0.1, 0.0, 0.0)


def test_error_status_is_named():
    fa = FastArm()
    with pytest.raises(SlopesimError, match="SLOPESIM_E_NONFINITE.*NaN or infinite") as info:
        fa.gravity_update([math.nan, 0.0, 0.0], 0.0, 0.0)
    assert info.value.status == 2 and info.value.function == "slopesim_gravity_update"
    with pytest.raises(SlopesimError, match="SLOPESIM_E_NONFINITE"):
        fa.gravity_update([0.0, 0.0, 0.0], math.inf, 0.0)
    with pytest.raises(SlopesimError, match="slopesim_all_terms: SLOPESIM_E_NONFINITE"):
        fa.all_terms([0.0, 0.0, 0.0], [0.0, math.nan, 0.0], [0.0, 0.0, -9.81])
    with pytest.raises(SlopesimError, match="slopesim_forward_dynamics: SLOPESIM_E_NONFINITE"):
        fa.forward_dynamics([0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [math.nan, 0, 0], [0.0, 0.0, -9.81])
    with pytest.raises(SlopesimError, match="SLOPESIM_E_UNREACHABLE.*out of reach"):
        fa.inverse_kinematics(20.0, 0.0, 0.0)
    # the outputs of a failed call are NaN (the C library's promise), never stale numbers
    with pytest.raises(SlopesimError):
        fa.gravity_torque([0.0, 0.0, math.nan], [0.0, 0.0, -9.81])
    assert np.all(np.isnan(fa._Gt))


def test_bad_input_is_a_clear_error():
    fa = FastArm()
    with pytest.raises(ValueError, match="q: expected 3 numbers"):
        fa.gravity_update([0.1, 0.2], 0.0, 0.0)
    with pytest.raises(ValueError, match="q: expected 3 numbers"):
        fa.gravity_update(np.zeros(4), 0.0, 0.0)
    with pytest.raises((TypeError, ValueError), match="q: expected 3 numbers"):
        fa.gravity_update(0.5, 0.0, 0.0)
    with pytest.raises((TypeError, ValueError), match="g_s: expected 3 numbers"):
        fa.gravity_torque([0.1, 0.2, 0.3], ["a", "b", "c"])
    with pytest.raises(TypeError, match="pitch: expected a number"):
        fa.gravity_update([0.1, 0.2, 0.3], "10", 0.0)
    with pytest.raises(ValueError, match="branch"):
        fa.inverse_kinematics(2.0, 0.5, 0.0, "sideways")
    with pytest.raises(TypeError, match="swing"):
        FastArm(swing="up")


def test_bad_parameters_rejected_by_the_library():
    bad = dataclasses.replace(default_params(), mass=(-1.0, 51.29, 15.0))
    with pytest.raises(SlopesimError, match="slopesim_check_params: SLOPESIM_E_PARAM"):
        FastArm(bad)


# ---------------------------------------------------------------------- hand-written C
@pytest.fixture(scope="module")
def handwritten(tmp_path_factory):
    cc = shutil.which("cc") or shutil.which("gcc")
    if cc is None:
        pytest.skip("no C compiler")
    out = tmp_path_factory.mktemp("hw") / "libhandwritten.so"
    subprocess.run([cc, "-std=c99", "-O2", "-fPIC", "-shared", "-Wall", "-Wextra", "-Werror", "-pedantic",
                    str(ROOT / "bench" / "handwritten.c"), "-lm", "-o", str(out)], check=True)
    lib = ctypes.CDLL(str(out))
    arr = np.ctypeslib.ndpointer(dtype=np.float64, flags="C_CONTIGUOUS")
    d = ctypes.c_double
    lib.hw_gravity_torque.argtypes = [arr, arr, arr, arr]
    lib.hw_gravity_update.argtypes = [arr, arr, d, d, d, d, arr]
    lib.hw_all_terms.argtypes = [arr, arr, arr, arr, arr, arr, arr]
    lib.hw_forward_dynamics.argtypes = [arr, arr, arr, arr, arr, arr]
    for f in (lib.hw_gravity_torque, lib.hw_gravity_update, lib.hw_all_terms, lib.hw_forward_dynamics):
        f.restype = None
    return lib


def test_handwritten_equals_generated(handwritten, rng, ref):
    for prm in _param_sets(rng, k=6):
        p = prm.vector()
        arm = ArmModel(prm, backend="c")
        q, qd, _ = ref.random_states(rng, 60)
        tau = rng.uniform(-2000, 2000, (60, 3))
        for k in range(60):
            pitch, roll, swing = rng.uniform(-0.5, 0.5, 3)
            g_s = arm.gravity_vector(pitch, roll, swing)
            G, D, h, G2, qdd = (np.empty(3), np.empty(9), np.empty(3), np.empty(3), np.empty(3))
            handwritten.hw_gravity_torque(q[k], p, g_s, G)
            G_ref = arm.gravity_torque(q[k], g_s)
            assert rel_err(G, G_ref) < TOL
            handwritten.hw_gravity_update(q[k], p, pitch, roll, swing, prm.g, G)
            assert rel_err(G, G_ref) < TOL
            handwritten.hw_all_terms(q[k], qd[k], p, g_s, D, h, G2)
            D_ref, h_ref, _ = arm.all_terms(q[k], qd[k], g_s)
            assert rel_err(D.reshape(3, 3), D_ref) < TOL
            assert rel_err(h, h_ref) < TOL and rel_err(G2, G_ref) < TOL
            handwritten.hw_forward_dynamics(q[k], qd[k], tau[k], p, g_s, qdd)
            assert rel_err(qdd, arm.forward_dynamics(q[k], qd[k], tau[k], g_s)) < 1e-11


def test_c_loop_harness_self_check(c_loop_exe):
    exe = c_loop_exe
    if exe is None:
        pytest.skip("no C compiler to build bench/c_loop.c")
    proc = subprocess.run([str(exe), "--check"], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    import json
    meta = json.loads(proc.stdout.splitlines()[0])["meta"]
    assert set(meta["handwritten_max_rel_err"]) == {"gravity_torque", "gravity_update", "full_terms",
                                                    "forward_dynamics", "gravity_torque_batch",
                                                    "gravity_torque_simd_handwritten"}
    assert all(v <= TOL for v in meta["handwritten_max_rel_err"].values())
