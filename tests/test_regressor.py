"""The regressors and the base parameters against the independent Newton-Euler reference.

tau = Y pi = Y_b beta = D qdd + h + G (derive/regressor.py), G = Y_G beta_G, T = Y_T pi,
V = Y_V pi; the base-parameter count equals the numerical rank of stacked standard
regressors, for the full dynamics (9) and for static holds on slopes (6).
"""

import numpy as np
import pytest

from conftest import random_cases, rel_err
from slopesim import ArmModel, default_params, load_params
from slopesim import regressor as rg

TOL = 1e-12


def _rank(A):
    s = np.linalg.svd(A, compute_uv=False)
    return int(np.sum(s > s[0] * 1e-10)), s


def test_names_and_expressions_are_the_derived_ones(ref):
    assert rg.STANDARD_NAMES == ref.STANDARD_PARAM_NAMES
    assert rg.BASE_NAMES == ref.BASE_PARAM_NAMES
    assert rg.GRAVITY_BASE_NAMES == ref.GRAVITY_BASE_PARAM_NAMES
    assert rg.BASE_EXPRESSIONS["MXR1"] == "L1*(m2 + m3) + mx1"
    assert rg.BASE_EXPRESSIONS["YYR2"] == "L2**2*m3 + jyy2"


@pytest.mark.parametrize("backend", ["reference", "c"])
def test_regressor_times_pi_is_the_inverse_dynamics(backend, rng, ref):
    """Y pi equals the model's D qdd + h + G and the Newton-Euler torque, random bent-link sets."""
    arm = ArmModel(backend=backend)
    q, qd, qdd, p, g_s = random_cases(rng, 300)
    Y = arm.regressor(q, qd, qdd, g_s, p)
    pi, beta = arm.inertial_parameters(p)
    assert np.abs(p[:, 14:]).max() > 0.05        # the cases have bent links
    tau = np.einsum("nij,nj->ni", Y, pi)
    tau_model = arm.inverse_dynamics(q, qd, qdd, g_s, p)
    tau_rnea = ref.rnea(q, qd, qdd, p, g_s)
    assert rel_err(tau, tau_model) < TOL
    assert rel_err(tau, tau_rnea) < TOL
    np.testing.assert_allclose(Y, ref.regressor(q, qd, qdd, p, g_s), rtol=0, atol=1e-12 * np.abs(Y).max())
    np.testing.assert_allclose(pi, ref.standard_parameters(p), rtol=1e-14)
    np.testing.assert_allclose(beta, ref.base_parameters(p), rtol=1e-14)
    Yb = arm.base_regressor(q, qd, qdd, g_s, p)
    assert rel_err(np.einsum("nij,nj->ni", Yb, beta), tau_rnea) < TOL


@pytest.mark.parametrize("backend", ["reference", "c"])
def test_gravity_regressor_and_energy_regressors(backend, rng, ref):
    arm = ArmModel(backend=backend)
    q, qd, _, p, g_s = random_cases(rng, 300)
    beta = arm.inertial_parameters(p)[1]
    beta_g = beta[:, list(rg.GRAVITY_BASE_INDEX)]
    YG = arm.gravity_regressor(q, g_s)
    assert rel_err(np.einsum("nij,nj->ni", YG, beta_g), ref.gravity_torque(q, p, g_s)) < TOL
    pi = arm.inertial_parameters(p)[0]
    YT, YV = arm.energy_regressors(q, qd, g_s, p)
    assert rel_err(np.einsum("nj,nj->n", YT, pi), ref.kinetic_energy(q, qd, p)) < TOL
    assert rel_err(np.einsum("nj,nj->n", YV, pi), ref.potential_energy(q, p, g_s)) < TOL


def test_regressor_uses_only_the_geometry(rng):
    """Y depends on p only through the lengths and the boom pivot: the inertial entries do not move it."""
    arm = ArmModel()
    q, qd, qdd, p, g_s = random_cases(rng, 50)
    p2 = p.copy()
    inertial = [0, 1, 2, 3, 4, 5, 9, 10, 11, 14, 15, 16]
    p2[:, inertial] *= rng.uniform(0.5, 2.0, (50, len(inertial)))
    np.testing.assert_array_equal(arm.regressor(q, qd, qdd, g_s, p), arm.regressor(q, qd, qdd, g_s, p2))
    p2[:, 6] *= 1.1   # L1: the regressor must change
    assert np.abs(arm.regressor(q, qd, qdd, g_s, p) - arm.regressor(q, qd, qdd, g_s, p2)).max() > 1e-3


def test_base_parameter_count_is_the_numerical_rank(rng):
    """Stacked standard regressors over random states have rank 9 (full) and 6 (static, on slopes)."""
    arm = ArmModel()
    q, qd, qdd, _, g_s = random_cases(rng, 80)
    Y = arm.regressor(q, qd, qdd, g_s).reshape(-1, 12)
    r_full, s = _rank(Y)
    assert r_full == len(rg.BASE_NAMES) == 9
    assert s[8] / s[0] > 1e-2 and s[9] / s[0] < 1e-14        # a clear gap (measured 0.07 and 5e-17)
    Ys = arm.regressor(q, 0 * qd, 0 * qdd, g_s).reshape(-1, 12)
    r_static, s = _rank(Ys)
    assert r_static == len(rg.GRAVITY_BASE_NAMES) == 6
    assert s[5] / s[0] > 1e-2 and s[6] / s[0] < 1e-14        # measured 0.14 and 4e-17
    # the base regressor has full column rank, the null space of Y is the regrouping
    assert _rank(arm.base_regressor(q, qd, qdd, g_s).reshape(-1, 9))[0] == 9
    assert _rank(arm.gravity_regressor(q, g_s).reshape(-1, 6))[0] == 6


def test_masses_leave_no_trace_in_the_torque(rng):
    """Moving mass between links along the regrouping (beta fixed) leaves tau unchanged: unidentifiable."""
    arm = ArmModel()
    q, qd, qdd, _, g_s = random_cases(rng, 40)
    prm = default_params()
    dm = 3.0                                   # kg more payload, compensated in the boom and stick
    L = prm.length
    m = list(prm.mass)
    m[2] += dm
    # keep MXR_k, YYR_k: mx_k -= L_k dm, jyy_k -= L_k^2 dm for k = 1, 2; keep mx3, jyy3 (c3 scales)
    mx = [m0 * c0 for m0, c0 in zip(prm.mass, prm.com)]
    jyy = [i0 + m0 * c0 * c0 for i0, m0, c0 in zip(prm.inertia, prm.mass, prm.com)]
    mx = [mx[0] - L[0] * dm, mx[1] - L[1] * dm, mx[2]]
    jyy = [jyy[0] - L[0] ** 2 * dm, jyy[1] - L[1] ** 2 * dm, jyy[2]]
    com = [x / mm for x, mm in zip(mx, m)]
    inertia = [j - mm * c * c for j, mm, c in zip(jyy, m, com)]
    other = prm.replace(mass=tuple(m), com=tuple(com), inertia=tuple(inertia))
    b1, b2 = rg.base_parameters(prm), rg.base_parameters(other)
    np.testing.assert_allclose(b1, b2, rtol=1e-13, atol=1e-12)
    t1 = arm.inverse_dynamics(q, qd, qdd, g_s, prm.vector())
    t2 = arm.inverse_dynamics(q, qd, qdd, g_s, other.vector())
    assert rel_err(t1, t2) < 1e-12
    assert abs(other.mass[2] - prm.mass[2]) == dm


def test_com_normal_from_toml_changes_gravity_as_a_bent_link(tmp_path):
    """A boom CoM offset normal to its line: G changes by hand-computed amounts at two postures."""
    text = (default_params_text_with("boom", "com_normal = 0.12"))
    f = tmp_path / "bent.toml"
    f.write_text(text)
    bent = load_params(f)
    assert bent.com_normal == (0.12, 0.0, 0.0)
    arm0, arm1 = ArmModel(), ArmModel(bent)
    q = np.zeros(3)
    g_s = np.array([0.0, 0.0, -9.81])
    # boom horizontal: the offset raises the CoM straight up, no lever about the pivot
    np.testing.assert_allclose(arm1.gravity_torque(q, g_s), arm0.gravity_torque(q, g_s), rtol=0, atol=1e-12)
    # boom vertical (phi1 = 90 deg): the normal offset points to -x, a lever of cn1 against gravity
    q = np.array([np.pi / 2, 0.0, 0.0])
    dG = arm1.gravity_torque(q, g_s) - arm0.gravity_torque(q, g_s)
    m1 = bent.mass[0]
    assert dG[0] == pytest.approx(-m1 * 9.81 * 0.12, rel=1e-12)
    assert dG[1] == pytest.approx(0.0, abs=1e-12) and dG[2] == pytest.approx(0.0, abs=1e-12)


def default_params_text_with(section, line):
    from slopesim import default_params_text
    out = []
    for ln in default_params_text().splitlines():
        out.append(ln)
        if ln.strip() == f"[{section}]":
            out.append(line)
    return "\n".join(out) + "\n"


@pytest.mark.parametrize("value, message", [
    ("2.0", r"boom.com_normal: must be within \[-boom.length, boom.length\] = \[-1.62, 1.62\] m, got 2"),
    ('"x"', r"boom.com_normal: expected a number"),
    ("nan", r"boom.com_normal: must be finite"),
])
def test_com_normal_errors_name_the_key_and_range(tmp_path, value, message):
    f = tmp_path / "bad.toml"
    f.write_text(default_params_text_with("boom", f"com_normal = {value}"))
    with pytest.raises(ValueError, match=message):
        load_params(f)
