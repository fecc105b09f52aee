"""The 4-DOF swing model and the moving-chassis terms as shipped (issue 13): the ArmModel
methods on both backends against each other, against the SymPy derivation they were
generated from (derive/swing.py), and against the independent spatial recursive Newton-Euler
reference with a moving base (tests/reference_spatial.py); their identities; their errors.

Every tolerance below states the error measured when it was set (both backends, the seeds
of this file); errors are relative to the largest entry of each sample (conftest.rel_err).
"""

from types import SimpleNamespace

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import reference_spatial as rs
from conftest import import_derive, random_cases, rel_err
from slopesim.native import SlopesimError

#: Random states of the agreement tests (the issue asks for >= 1000).
N = 1200
#: The issue's agreement with the spatial Newton-Euler reference.
TOL_ISSUE = 1e-9
E_PARAM = 3   # enum slopesim_status


def rot_z(a):
    """R_z(a), shape (..., 3, 3): swing-frame vectors to the chassis frame B."""
    return rs.rot_z(a)


def ref_rotation(pitch, roll):
    """R_B^W = R_y(-pitch) R_x(roll) (docs/MODEL.md, eq. 1), written out for one attitude."""
    ca, sa = np.cos(-pitch), np.sin(-pitch)
    cb, sb = np.cos(roll), np.sin(roll)
    Ry = np.array([[ca, 0, sa], [0, 1, 0], [-sa, 0, ca]])
    Rx = np.array([[1, 0, 0], [0, cb, -sb], [0, sb, cb]])
    return Ry @ Rx


def draw_cases(arm, rng, n):
    """n random swing-model cases: the planar state and parameters of conftest.random_cases,
    a swing angle in [-pi, pi) with its rate and acceleration, valid swing parameters
    (reference_spatial.random_swing_params), an attitude (pitch, roll in +-0.6 rad, g_b from
    ArmModel.chassis_gravity) and a random base motion."""
    q, qd, qdd, p, _ = random_cases(rng, n)
    psi = rng.uniform(-np.pi, np.pi, n)
    q4 = np.column_stack([psi, q])
    qd4 = np.column_stack([rng.uniform(-1.5, 1.5, n), qd])
    qdd4 = np.column_stack([rng.uniform(-3.0, 3.0, n), qdd])
    ps = np.array([rs.random_swing_params(rng, pk) for pk in p])
    pitch, roll = rng.uniform(-0.6, 0.6, (2, n))
    g_b = arm.chassis_gravity(pitch, roll)
    omega = rng.normal(size=(n, 3)) * 0.5
    alpha = rng.normal(size=(n, 3)) * 1.0
    a_b = rng.normal(size=(n, 3)) * 2.0
    g_s = np.einsum("nji,nj->ni", rot_z(psi), g_b)     # R_z(psi)^T g_b: the planar model's gravity
    return SimpleNamespace(q4=q4, qd4=qd4, qdd4=qdd4, p=p, ps=ps, pitch=pitch, roll=roll, g_b=g_b, g_s=g_s,
                           omega=omega, alpha=alpha, a_b=a_b, psi=psi, q3=q, qd3=qd, qdd3=qdd, n=n)


@pytest.fixture(scope="module")
def cases(arm_ref):
    return draw_cases(arm_ref, np.random.default_rng(20261301), N)


# ------------------------------------------------------------------------- the SymPy derivation
@pytest.fixture(scope="module")
def sym():
    """derive.swing.derive_swing_terms(simplify=False) and its kinematics, lambdified and batched.

    ``sym.dyn(q4, qd4, p, ps, g_b, omega, alpha, a_b)`` -> (D (N, 4, 4), h, G, tau_base);
    ``sym.kin(q4, p, ps)`` -> (CoM positions (N, 4, 3), CoM Jacobians (N, 4, 3, 4),
    tool point (N, 3), tool Jacobian (N, 3, 4)).  Every argument is an (N, k) array.
    """
    geo, sw = import_derive("geometry", "swing")
    import sympy as sp
    terms = sw.derive_swing_terms(simplify=False)
    dyn_args = [*sw.q4, *sw.qd4, *geo.p, *sw.ps, *sw.g_b, *sw.omega_b, *sw.alpha_b, *sw.a_b]
    dyn_out = [*terms["D"], *terms["h"], *terms["G"], *terms["tau_base"]]          # D row-major
    bodies = sw.bodies()
    x_tool = sw.tool_point()
    kin_args = [*sw.q4, *geo.p, *sw.ps]
    kin_out = ([e for b in bodies for e in b[1]] + [e for b in bodies for e in b[2]]   # J row-major
               + [*x_tool] + [*x_tool.jacobian(sw.q4)])
    f_dyn = sp.lambdify(dyn_args, dyn_out, "numpy", cse=True)
    f_kin = sp.lambdify(kin_args, kin_out, "numpy", cse=True)

    def flat(f, arrays):
        cols = np.concatenate([np.atleast_2d(a) for a in arrays], axis=1).T
        n = cols.shape[1]
        return np.stack([np.broadcast_to(np.asarray(v, float), (n,)) for v in f(*cols)], axis=-1)

    def dyn(q4, qd4, p, ps, g_b, omega, alpha, a_b):
        y = flat(f_dyn, (q4, qd4, p, ps, g_b, omega, alpha, a_b))
        return y[:, :16].reshape(-1, 4, 4), y[:, 16:20], y[:, 20:24], y[:, 24:28]

    def kin(q4, p, ps):
        y = flat(f_kin, (q4, p, ps))
        return (y[:, :12].reshape(-1, 4, 3), y[:, 12:60].reshape(-1, 4, 3, 4),
                y[:, 60:63], y[:, 63:75].reshape(-1, 3, 4))

    return SimpleNamespace(dyn=dyn, kin=kin)


def _method_table():
    """name -> (call(arm, c, s) -> outputs, expected(s, c) -> the same outputs from SymPy), with c the
    cases and s the SymPy values at them (s.tau: the parked torque that realises c.qdd4)."""
    t = {}
    t["swing_gravity_torque"] = (lambda a, c, s: [a.swing_gravity_torque(c.q4, c.g_b, p=c.p, ps=c.ps)],
                                 lambda s, c: [s.parked[2]])
    t["swing_inertia_matrix"] = (lambda a, c, s: [a.swing_inertia_matrix(c.q4, p=c.p, ps=c.ps)],
                                 lambda s, c: [s.parked[0]])
    t["swing_coriolis_vector"] = (lambda a, c, s: [a.swing_coriolis_vector(c.q4, c.qd4, p=c.p, ps=c.ps)],
                                  lambda s, c: [s.parked[1]])
    t["swing_all_terms"] = (lambda a, c, s: list(a.swing_all_terms(c.q4, c.qd4, c.g_b, p=c.p, ps=c.ps)),
                            lambda s, c: list(s.parked[:3]))
    t["swing_forward_dynamics"] = (
        lambda a, c, s: [a.swing_forward_dynamics(c.q4, c.qd4, s.tau, c.g_b, p=c.p, ps=c.ps)],
        lambda s, c: [c.qdd4])
    t["swing_base_terms"] = (
        lambda a, c, s: [a.swing_base_terms(c.q4, c.qd4, c.omega, c.alpha, c.a_b, p=c.p, ps=c.ps)],
        lambda s, c: [s.moving[3]])
    t["swing_inverse_dynamics"] = (
        lambda a, c, s: [a.swing_inverse_dynamics(c.q4, c.qd4, c.qdd4, c.g_b, c.omega, c.alpha, c.a_b,
                                               p=c.p, ps=c.ps)],
        lambda s, c: [np.einsum("nij,nj->ni", s.moving[0], c.qdd4) + s.moving[1] + s.moving[2] + s.moving[3]])
    t["swing_com_kinematics"] = (lambda a, c, s: list(a.swing_com_kinematics(c.q4, p=c.p, ps=c.ps)),
                                 lambda s, c: list(s.kin[:2]))
    t["swing_tool_kinematics"] = (lambda a, c, s: list(a.swing_tool_kinematics(c.q4, p=c.p)),
                                  lambda s, c: list(s.kin[2:]))
    t["base_terms"] = (
        lambda a, c, s: [a.base_terms(c.q3, c.qd3, c.psi, c.omega, c.alpha, c.a_b, p=c.p, ps=c.ps)],
        lambda s, c: [s.locked[3][:, 1:]])
    t["moving_base_inverse_dynamics"] = (
        lambda a, c, s: [a.moving_base_inverse_dynamics(c.q3, c.qd3, c.qdd3, c.g_s, swing=c.psi, omega_b=c.omega,
                                                     alpha_b=c.alpha, a_b=c.a_b, p=c.p, ps=c.ps)],
        lambda s, c: [np.einsum("nij,nj->ni", s.locked[0][:, 1:, 1:], c.qdd3)
                      + s.locked[1][:, 1:] + s.locked[2][:, 1:] + s.locked[3][:, 1:]])
    return t


METHODS = _method_table()


@pytest.fixture(scope="module")
def sym_values(sym, cases):
    """The SymPy terms at the cases: parked, with the base motion, at a locked swing (psi_dot = 0)."""
    c = cases
    zero = np.zeros((c.n, 3))
    parked = sym.dyn(c.q4, c.qd4, c.p, c.ps, c.g_b, zero, zero, zero)
    moving = sym.dyn(c.q4, c.qd4, c.p, c.ps, c.g_b, c.omega, c.alpha, c.a_b)
    qd_locked = np.column_stack([np.zeros(c.n), c.qd3])
    locked = sym.dyn(c.q4, qd_locked, c.p, c.ps, c.g_b, c.omega, c.alpha, c.a_b)
    tau = np.einsum("nij,nj->ni", parked[0], c.qdd4) + parked[1] + parked[2]
    return SimpleNamespace(parked=parked, moving=moving, locked=locked, kin=sym.kin(c.q4, c.p, c.ps), tau=tau)


#: Max relative error vs SymPy measured on both backends (N = 1200): G and all_terms 3.7e-14
#: (G's small entries are differences of large moments), moving_base_inverse_dynamics 2.4e-14,
#: base_terms 1.2e-14, h 5.5e-15, inverse dynamics 3.4e-15, base terms 2.0e-15, D 5.8e-16, the
#: kinematics 0; the forward dynamics 7.6e-13 (the solve amplifies rounding by cond(D)).
TOL_SYMPY = {name: 1e-12 for name in METHODS}
TOL_SYMPY["swing_forward_dynamics"] = 1e-11


@pytest.mark.parametrize("name", list(METHODS))
def test_method_agrees_with_sympy_derivation(arm, cases, sym_values, name):
    """Each new ArmModel method against the lambdified derive/swing.py terms
    (derive_swing_terms(simplify=False), bodies(), tool_point()) over N random states,
    parameters, attitudes and base motions; measured errors at :data:`TOL_SYMPY`."""
    call, expected = METHODS[name]
    got, want = call(arm, cases, sym_values), expected(sym_values, cases)
    assert len(got) == len(want)
    worst = max(rel_err(g, w) for g, w in zip(got, want))
    assert worst < TOL_SYMPY[name], worst


@pytest.mark.parametrize("name", list(METHODS))
def test_c_agrees_with_casadi(arm_c, arm_ref, cases, name):
    """The compiled C against the CasADi Functions it was generated from, method by method
    (measured: bit-identical for the nine generated functions; 4.1e-15 for
    moving_base_inverse_dynamics, whose planar D, h, G differ in rounding between backends).
    Needs no SymPy: the forward dynamics gets the spatial RNEA's parked torque."""
    call, _ = METHODS[name]
    c = cases
    s = SimpleNamespace(tau=rs.rnea_swing(c.q4, c.qd4, c.qdd4, c.p, c.ps, c.g_b))
    worst = max(rel_err(g, w) for g, w in zip(call(arm_c, c, s), call(arm_ref, c, s)))
    assert worst < 1e-13, worst


# ------------------------------------------------------------------------- the issue's check
def test_swing_inverse_dynamics_matches_spatial_newton_euler(arm, cases):
    """The issue's check, 4-DOF: D qdd + h + G(g_b) + tau_base(omega_b, alpha_b, a_b) against
    reference_spatial.rnea_swing over N = 1200 random states, swing angles, parameters,
    attitudes and base motions, one batched call (measured 3.7e-15 on both backends)."""
    c = cases
    got = arm.swing_inverse_dynamics(c.q4, c.qd4, c.qdd4, c.g_b, c.omega, c.alpha, c.a_b, p=c.p, ps=c.ps)
    want = rs.rnea_swing(c.q4, c.qd4, c.qdd4, c.p, c.ps, c.g_b, omega_B=c.omega, alpha_B=c.alpha, a_B=c.a_b)
    err = rel_err(got, want)
    assert err < TOL_ISSUE
    assert err < 1e-12, err


def test_moving_base_inverse_dynamics_matches_spatial_newton_euler(arm, cases):
    """The issue's check, planar at a locked swing: the planar D qdd + h + G(g_s) plus
    base_terms against reference_spatial.rnea_planar_locked (rows boom..tool of the 4-DOF RNEA
    at psi_dot = psi_ddot = 0), g_s = R_z(psi)^T g_b, a per-sample swing angle (measured
    1.6e-14 on both backends)."""
    c = cases
    got = arm.moving_base_inverse_dynamics(c.q3, c.qd3, c.qdd3, c.g_s, swing=c.psi, omega_b=c.omega,
                                           alpha_b=c.alpha, a_b=c.a_b, p=c.p, ps=c.ps)
    want = rs.rnea_planar_locked(c.q3, c.qd3, c.qdd3, c.psi, c.p, c.ps, c.g_b, omega_B=c.omega,
                                 alpha_B=c.alpha, a_B=c.a_b)
    err = rel_err(got, want)
    assert err < TOL_ISSUE
    assert err < 1e-12, err


def test_each_term_matches_its_newton_euler_counterpart(arm, cases):
    """D, h, G and tau_base one by one against reference_spatial's decomposition
    (mass_matrix_swing, coriolis_swing, gravity_swing, base_terms_swing); measured D 6.4e-16,
    h 6.8e-15, G 3.0e-14, tau_base 3.7e-15."""
    c = cases
    D, h, G = arm.swing_all_terms(c.q4, c.qd4, c.g_b, p=c.p, ps=c.ps)
    base = arm.swing_base_terms(c.q4, c.qd4, c.omega, c.alpha, c.a_b, p=c.p, ps=c.ps)
    errs = {"D": rel_err(D, rs.mass_matrix_swing(c.q4, c.p, c.ps)),
            "h": rel_err(h, rs.coriolis_swing(c.q4, c.qd4, c.p, c.ps)),
            "G": rel_err(G, rs.gravity_swing(c.q4, c.p, c.ps, c.g_b)),
            "base": rel_err(base, rs.base_terms_swing(c.q4, c.qd4, c.p, c.ps, c.omega, c.alpha, c.a_b))}
    assert max(errs.values()) < 1e-12, errs


# ------------------------------------------------------------------------- identities
def test_chassis_gravity_is_gravity_in_the_chassis_frame(arm, cases):
    """g_b = R_B^W^T (0, 0, -g) (written out here), and the planar g_s at swing 0."""
    c = cases
    want = np.array([ref_rotation(a, b).T @ [0.0, 0.0, -arm.params.g] for a, b in zip(c.pitch, c.roll)])
    assert np.max(np.abs(c.g_b - want)) < 1e-14 * arm.params.g
    np.testing.assert_array_equal(arm.chassis_gravity(c.pitch, c.roll), arm.gravity_vector(c.pitch, c.roll, 0.0))
    R = ref_rotation(0.2, -0.1)
    np.testing.assert_allclose(arm.chassis_gravity(R_bw=R), arm.chassis_gravity(0.2, -0.1), rtol=0, atol=1e-14)


def test_swing_inertia_matrix_symmetric_positive_definite(arm, cases):
    """D = D^T and min eig(D) > 0 for the random parameters and for the E20 set over a grid
    of the joint limits at several swing angles; its swing-arm block D[0, 1:] is zero (the
    swing velocity is normal to the arm plane and y_S is a principal axis of every link;
    measured: D exactly symmetric, D[0, 1:] 9.5e-18 of max |D|)."""
    c = cases
    D = arm.swing_inertia_matrix(c.q4, p=c.p, ps=c.ps)
    asym = np.max(np.abs(D - np.swapaxes(D, 1, 2))) / np.max(np.abs(D))
    assert asym < 1e-15
    assert np.min(np.linalg.eigvalsh(D)) > 0
    lim = arm.params.limits_array
    grid = np.stack(np.meshgrid(np.linspace(-np.pi, np.pi, 5), *[np.linspace(lo, hi, 7) for lo, hi in lim],
                                indexing="ij"), axis=-1).reshape(-1, 4)
    assert np.min(np.linalg.eigvalsh(arm.swing_inertia_matrix(grid))) > 0
    assert np.max(np.abs(D[:, 0, 1:]) / np.abs(D).max(axis=(1, 2))[:, None]) < 1e-15


def test_swing_coriolis_vanishes_at_rest_and_is_quadratic_in_rates(arm, cases):
    """h(q, 0) = 0 exactly; h(q, k qd) = k^2 h(q, qd) (measured 5.9e-15)."""
    c = cases
    assert np.all(arm.swing_coriolis_vector(c.q4, np.zeros(4), p=c.p, ps=c.ps) == 0.0)
    h1 = arm.swing_coriolis_vector(c.q4, c.qd4, p=c.p, ps=c.ps)
    h2 = arm.swing_coriolis_vector(c.q4, -2.5 * c.qd4, p=c.p, ps=c.ps)
    err = rel_err(h2, 6.25 * h1)
    assert err < 1e-13, err


def test_swing_gravity_linear_in_g_b(arm, cases, rng):
    """G(a g1 + b g2) = a G(g1) + b G(g2) for arbitrary vectors g1, g2 (measured 3.8e-15)."""
    c = cases
    g2 = rng.normal(size=c.g_b.shape) * 9.81
    G = arm.swing_gravity_torque(c.q4, 0.7 * c.g_b - 1.3 * g2, p=c.p, ps=c.ps)
    want = (0.7 * arm.swing_gravity_torque(c.q4, c.g_b, p=c.p, ps=c.ps)
            - 1.3 * arm.swing_gravity_torque(c.q4, g2, p=c.p, ps=c.ps))
    err = rel_err(G, want)
    assert err < 1e-13, err


def test_swing_forward_dynamics_inverts_inverse_dynamics(arm, cases):
    """qdd = FD(q, qd, ID(q, qd, qdd)) parked, and on a moving chassis with the spatial RNEA
    torque minus swing_base_terms as tau (measured on qdd 6.5e-13 parked and 1.9e-12 moving,
    amplified by cond(D); D-weighted, D (qdd_fd - qdd), 2.0e-15 and 6.3e-15)."""
    c = cases
    D = arm.swing_inertia_matrix(c.q4, p=c.p, ps=c.ps)
    tau = arm.swing_inverse_dynamics(c.q4, c.qd4, c.qdd4, c.g_b, p=c.p, ps=c.ps)
    qdd = arm.swing_forward_dynamics(c.q4, c.qd4, tau, c.g_b, p=c.p, ps=c.ps)
    tau_m = rs.rnea_swing(c.q4, c.qd4, c.qdd4, c.p, c.ps, c.g_b, omega_B=c.omega, alpha_B=c.alpha, a_B=c.a_b)
    base = arm.swing_base_terms(c.q4, c.qd4, c.omega, c.alpha, c.a_b, p=c.p, ps=c.ps)
    qdd_m = arm.swing_forward_dynamics(c.q4, c.qd4, tau_m - base, c.g_b, p=c.p, ps=c.ps)
    errs = [rel_err(qdd, c.qdd4), rel_err(qdd_m, c.qdd4),
            rel_err(np.einsum("nij,nj->ni", D, qdd), np.einsum("nij,nj->ni", D, c.qdd4)),
            rel_err(np.einsum("nij,nj->ni", D, qdd_m), np.einsum("nij,nj->ni", D, c.qdd4))]
    assert max(errs[:2]) < 1e-10, errs
    assert max(errs[2:]) < 1e-12, errs


def test_base_terms_vanish_on_a_parked_chassis(arm, cases):
    """omega_b = alpha_b = a_b = 0 gives base torques that are exactly zero, at rest and with
    joint rates: every emitted term carries a base-motion factor (derive/swing.py writes the
    gyroscopic difference w_tot x I w_tot - w x I w without the w x I w that would cancel only
    to rounding); each input alone gives torques."""
    c = cases
    z = np.zeros(3)
    for qd4, qd3 in ((np.zeros(4), np.zeros(3)), (c.qd4, c.qd3)):
        assert np.all(arm.swing_base_terms(c.q4, qd4, z, z, z, p=c.p, ps=c.ps) == 0.0)
        assert np.all(arm.base_terms(c.q3, qd3, c.psi, z, z, z, p=c.p, ps=c.ps) == 0.0)
    for k, x in enumerate((c.omega, c.alpha, c.a_b)):
        motion = [z, z, z]
        motion[k] = x
        assert np.median(np.abs(arm.swing_base_terms(c.q4, c.qd4, *motion, p=c.p, ps=c.ps)).max(axis=1)) > 1.0
        assert np.median(np.abs(arm.base_terms(c.q3, c.qd3, c.psi, *motion, p=c.p, ps=c.ps)).max(axis=1)) > 1.0


def test_base_acceleration_is_a_change_of_gravity(arm, cases):
    """a_b alone gives G(q; -a_b) (4-DOF) and the planar G(q; -R_z(psi)^T a_b); with the
    rotation terms present, a_b adds exactly that (measured 4.1e-15)."""
    c = cases
    z = np.zeros(3)
    a_s = np.einsum("nji,nj->ni", rot_z(c.psi), c.a_b)
    errs = [
        rel_err(arm.swing_base_terms(c.q4, c.qd4, z, z, c.a_b, p=c.p, ps=c.ps),
                arm.swing_gravity_torque(c.q4, -c.a_b, p=c.p, ps=c.ps)),
        rel_err(arm.base_terms(c.q3, c.qd3, c.psi, z, z, c.a_b, p=c.p, ps=c.ps),
                arm.gravity_torque(c.q3, -a_s, p=c.p)),
        rel_err(arm.swing_base_terms(c.q4, c.qd4, c.omega, c.alpha, c.a_b, p=c.p, ps=c.ps),
                arm.swing_base_terms(c.q4, c.qd4, c.omega, c.alpha, z, p=c.p, ps=c.ps)
                + arm.swing_gravity_torque(c.q4, -c.a_b, p=c.p, ps=c.ps)),
        # ... so the inverse dynamics sees only g_b - a_b
        rel_err(arm.swing_inverse_dynamics(c.q4, c.qd4, c.qdd4, c.g_b, c.omega, c.alpha, c.a_b, p=c.p, ps=c.ps),
                arm.swing_inverse_dynamics(c.q4, c.qd4, c.qdd4, c.g_b - c.a_b, c.omega, c.alpha, None,
                                           p=c.p, ps=c.ps)),
    ]
    assert max(errs) < 1e-12, errs


def test_planar_base_terms_are_the_swing_rows_at_a_still_swing(arm, cases):
    """base_terms(q, qd, swing) = rows 1..3 of swing_base_terms((swing, q), (0, qd))
    (measured 7.6e-15)."""
    c = cases
    qd_locked = np.column_stack([np.zeros(c.n), c.qd3])
    got = arm.base_terms(c.q3, c.qd3, c.psi, c.omega, c.alpha, c.a_b, p=c.p, ps=c.ps)
    want = arm.swing_base_terms(c.q4, qd_locked, c.omega, c.alpha, c.a_b, p=c.p, ps=c.ps)[:, 1:]
    err = rel_err(got, want)
    assert err < 1e-12, err


def test_still_swing_on_a_parked_chassis_is_the_planar_model(arm, cases):
    """psi_dot = psi_ddot = 0, no base motion: the boom, stick and tool torques are the planar
    model's with g_s = R_z(psi)^T g_b (measured 6.8e-15), and the swing torque G[0] is minus the
    moment of gravity about the tilted swing axis z_B, sum_b m_b (r_b x g_b) . z_B with r_b from
    swing_com_kinematics (measured 1.3e-13 of max(|moment|, 1 N m))."""
    c = cases
    qd4 = np.column_stack([np.zeros(c.n), c.qd3])
    qdd4 = np.column_stack([np.zeros(c.n), c.qdd3])
    tau = arm.swing_inverse_dynamics(c.q4, qd4, qdd4, c.g_b, p=c.p, ps=c.ps)
    planar = arm.inverse_dynamics(c.q3, c.qd3, c.qdd3, c.g_s, p=c.p)
    err_planar = rel_err(tau[:, 1:], planar)
    pc, _ = arm.swing_com_kinematics(c.q4, p=c.p, ps=c.ps)
    masses = np.column_stack([c.ps[:, 6], c.p[:, :3]])
    moment = np.einsum("nb,nb->n", masses, np.cross(pc, c.g_b[:, None, :])[..., 2])
    G0 = arm.swing_gravity_torque(c.q4, c.g_b, p=c.p, ps=c.ps)[:, 0]
    err_swing = np.max(np.abs(G0 + moment) / np.maximum(np.abs(moment), 1.0))
    assert err_planar < 1e-12, err_planar
    assert err_swing < 1e-11, err_swing
    # on level ground the swing needs no holding torque; on a slope it does
    level = arm.swing_gravity_torque(c.q4, arm.chassis_gravity(0.0, 0.0), p=c.p, ps=c.ps)[:, 0]
    assert np.max(np.abs(level)) < 1e-9
    assert np.median(np.abs(G0)) > 10.0


def test_lemma1_attitude_enters_only_through_gravity(arm, cases, rng):
    """D and h take no gravity or base-motion input (the generated signatures), and the full
    inverse dynamics, base motion included, changes with the attitude only through G:
    tau(g1) - tau(g2) = G(g1) - G(g2) (measured 2.0e-15 of max |tau|)."""
    from slopesim.generated import manifest
    functions = manifest()["functions"]
    for name, allowed in (("swing_inertia_matrix", {"q", "p", "ps"}),
                          ("swing_coriolis_vector", {"q", "qd", "p", "ps"})):
        assert {n for n, _ in functions["slopesim_cg_" + name]["inputs"]} == allowed
    c = cases
    g2 = arm.chassis_gravity(*rng.uniform(-0.6, 0.6, (2, c.n)))
    g2[: c.n // 4] = arm.chassis_gravity(0.0, 0.0)
    tau = [arm.swing_inverse_dynamics(c.q4, c.qd4, c.qdd4, g, c.omega, c.alpha, c.a_b, p=c.p, ps=c.ps)
           for g in (c.g_b, g2)]
    G = [arm.swing_gravity_torque(c.q4, g, p=c.p, ps=c.ps) for g in (c.g_b, g2)]
    scale = np.maximum(np.abs(tau[0]).max(axis=1), np.abs(tau[1]).max(axis=1))[:, None]
    err = np.max(np.abs((tau[0] - tau[1]) - (G[0] - G[1])) / scale)
    assert err < 1e-14, err
    assert np.median(np.max(np.abs(G[0] - G[1]), axis=1)) > 10.0


def test_swing_com_kinematics_positions_and_jacobians(arm, cases):
    """CoM positions equal reference_spatial.com_positions_swing (measured 4.6e-16) and the
    Jacobians equal central differences of the positions (step 1e-6; measured 3.7e-10)."""
    c = cases
    pc, J = arm.swing_com_kinematics(c.q4, p=c.p, ps=c.ps)
    err_pos = rel_err(pc, rs.com_positions_swing(c.q4, c.p, c.ps))
    eps = 1e-6
    fd = np.stack([(arm.swing_com_kinematics(c.q4 + eps * e, p=c.p, ps=c.ps)[0]
                    - arm.swing_com_kinematics(c.q4 - eps * e, p=c.p, ps=c.ps)[0]) / (2 * eps)
                   for e in np.eye(4)], axis=-1)
    err_fd = rel_err(J, fd)
    assert err_pos < 1e-14, err_pos
    assert err_fd < 1e-8, err_fd
    # the swing body moves with the swing only
    assert np.all(J[:, 0, :, 1:] == 0.0)


def test_swing_tool_kinematics_is_the_planar_tool_point_turned(arm, cases):
    """x_tool = R_z(psi) (x, 0, z) of the planar tool point, J_tool[:, 1:] = R_z(psi) of the
    planar Jacobian's rows (x, 0, z), J_tool[:, 0] = z_B x x_tool; also the spatial reference's
    tool point (measured 2.2e-15) and central differences (measured 3.6e-10); the rotations
    measured 1.1e-15 and below."""
    c = cases
    x, J = arm.swing_tool_kinematics(c.q4, p=c.p)
    xz, Jxz, _ = arm.tool_kinematics(c.q3, p=c.p)
    R = rot_z(c.psi)
    planar = np.stack([xz[:, 0], np.zeros(c.n), xz[:, 1]], axis=-1)
    Jp = np.stack([Jxz[:, 0], np.zeros((c.n, 3)), Jxz[:, 1]], axis=-2)
    errs = {"x": rel_err(x, np.einsum("nij,nj->ni", R, planar)),
            "J_arm": rel_err(J[..., 1:], np.einsum("nij,njk->nik", R, Jp)),
            "J_swing": rel_err(J[..., 0], np.cross([0.0, 0.0, 1.0], x)),
            "ref": rel_err(x, rs.tool_point_swing(c.q4, c.p))}
    eps = 1e-6
    fd = np.stack([(arm.swing_tool_kinematics(c.q4 + eps * e, p=c.p)[0]
                    - arm.swing_tool_kinematics(c.q4 - eps * e, p=c.p)[0]) / (2 * eps) for e in np.eye(4)],
                  axis=-1)
    errs["fd"] = rel_err(J, fd)
    assert max(v for k, v in errs.items() if k != "fd") < 1e-14, errs
    assert errs["fd"] < 1e-8, errs


# ------------------------------------------------------------------------- energy
def test_jacobi_integral_on_a_base_turning_about_the_vertical(arm_c):
    """tau = 0 on a tilted chassis turning at a constant 0.6 rad/s about the world vertical
    (its origin on the axis, so a_b = 0): g_b and omega_b are constant in B, the Lagrangian
    does not depend on time, and its Jacobi integral

        E_J = T_rel - T_0 + V   (= T_world - omega . L_world + V)

    is conserved; T_rel = qd^T D qd / 2 from the emitted D, V = -sum m_b g_b . r_b from
    swing_com_kinematics, T_0 the kinetic energy of the bodies carried by the base alone
    (reference_spatial.kinetic_energy_swing at qd = 0).  Integrated with the emitted forward
    dynamics, tau = -swing_base_terms (solve_ivp DOP853, rtol 1e-11): drift measured 7.3e-13 of
    max |E_J|, while T_rel + V moves by 0.9 % of it.  The C backend only (~4000 right-hand
    sides; the CasADi twin takes 5 s here and equals the C to rounding above)."""
    arm = arm_c
    p = arm.p
    ps = rs.random_swing_params(np.random.default_rng(14), p)
    g_b = arm.chassis_gravity(0.15, -0.1)
    omega = ref_rotation(0.15, -0.1).T @ [0.0, 0.0, 0.6]
    zero = np.zeros(3)
    masses = np.concatenate([[ps[6]], p[:3]])

    def rhs(_t, x):
        q, qd = x[:4], x[4:]
        tau = -arm.swing_base_terms(q, qd, omega, zero, zero, p=p, ps=ps)
        return np.concatenate([qd, arm.swing_forward_dynamics(q, qd, tau, g_b, p=p, ps=ps)])

    x0 = np.array([0.3, 0.4, -0.8, -0.5, 0.2, 0.0, 0.3, -0.4])
    t = np.linspace(0.0, 3.0, 31)
    sol = solve_ivp(rhs, (0.0, 3.0), x0, method="DOP853", rtol=1e-11, atol=1e-12, t_eval=t)
    assert sol.success
    q, qd = sol.y[:4].T, sol.y[4:].T
    T_rel = 0.5 * np.einsum("ni,nij,nj->n", qd, arm.swing_inertia_matrix(q, p=p, ps=ps), qd)
    assert rel_err(T_rel, rs.kinetic_energy_swing(q, qd, p, ps)) < 1e-13
    V = -np.einsum("b,nb->n", masses, arm.swing_com_kinematics(q, p=p, ps=ps)[0] @ g_b)
    T0 = rs.kinetic_energy_swing(q, np.zeros(4), p, ps, omega_B=omega)
    J, E_rel = T_rel - T0 + V, T_rel + V
    scale = np.abs(J).max()
    assert np.ptp(J) / scale < 1e-10, np.ptp(J) / scale
    assert np.ptp(E_rel) / scale > 1e-3   # the check can fail: the carried energy T_0 changes with q


# ------------------------------------------------------------------------- errors and batches
Q4 = np.array([0.3, 0.4, -0.8, -0.5])
QD4 = np.array([0.2, 0.1, 0.3, -0.4])
W = np.array([0.05, -0.02, 0.3])
AL = np.array([0.1, 0.2, -0.1])
AB = np.array([0.5, -0.3, 0.2])
G_B = np.array([-1.5, 0.8, -9.66])

#: name -> (C API function, call(arm, **overrides)); every new method that takes ps.
PS_CALLS = {
    "swing_gravity_torque": lambda a, ps: a.swing_gravity_torque(Q4, G_B, ps=ps),
    "swing_inertia_matrix": lambda a, ps: a.swing_inertia_matrix(Q4, ps=ps),
    "swing_coriolis_vector": lambda a, ps: a.swing_coriolis_vector(Q4, QD4, ps=ps),
    "swing_all_terms": lambda a, ps: a.swing_all_terms(Q4, QD4, G_B, ps=ps),
    "swing_forward_dynamics": lambda a, ps: a.swing_forward_dynamics(Q4, QD4, np.zeros(4), G_B, ps=ps),
    "swing_base_terms": lambda a, ps: a.swing_base_terms(Q4, QD4, W, AL, AB, ps=ps),
    "swing_com_kinematics": lambda a, ps: a.swing_com_kinematics(Q4, ps=ps),
    "base_terms": lambda a, ps: a.base_terms(Q4[1:], QD4[1:], 0.3, W, AL, AB, ps=ps),
}


@pytest.mark.parametrize("name", list(PS_CALLS))
@pytest.mark.parametrize("index, label", [(0, "ia1"), (4, "it2"), (6, "m0"), (9, "I0")])
def test_negative_swing_inertia_or_mass_is_E_PARAM(arm, name, index, label):
    """A ps with a negative inertia or swing-body mass: SlopesimError SLOPESIM_E_PARAM naming
    the C API function, on both backends; also for one bad sample inside a batch.  A negative
    CoM offset (x0, z0) is valid."""
    ps = arm.ps.copy()
    ps[index] = -0.5
    with pytest.raises(SlopesimError) as info:
        PS_CALLS[name](arm, ps)
    assert info.value.status == E_PARAM
    assert info.value.function == f"slopesim_{name}"
    assert f"slopesim_{name}" in str(info.value)
    batch = np.tile(arm.ps, (5, 1))
    batch[3] = ps
    with pytest.raises(SlopesimError, match=f"slopesim_{name}"):
        PS_CALLS[name](arm, batch)
    ok = arm.ps.copy()
    ok[7:9] = -0.7
    PS_CALLS[name](arm, ok)


@pytest.mark.parametrize("call, name", [
    (lambda a: a.swing_inertia_matrix(Q4[:3]), "q"),
    (lambda a: a.swing_gravity_torque(np.tile(Q4, (2, 2)), G_B), "q"),
    (lambda a: a.swing_gravity_torque(Q4, G_B[:2]), "g_b"),
    (lambda a: a.swing_coriolis_vector(Q4, QD4[:3]), "qd"),
    (lambda a: a.swing_forward_dynamics(Q4, QD4, np.zeros(3), G_B), "tau"),
    (lambda a: a.swing_inertia_matrix(Q4, ps=np.zeros(9)), "ps"),
    (lambda a: a.swing_inertia_matrix(Q4, p=np.zeros(14)), "p"),
    (lambda a: a.swing_base_terms(Q4, QD4, W[:2], AL, AB), "omega_b"),
    (lambda a: a.swing_base_terms(Q4, QD4, W, np.zeros(4), AB), "alpha_b"),
    (lambda a: a.swing_base_terms(Q4, QD4, W, AL, np.zeros((2, 2))), "a_b"),
    (lambda a: a.swing_inverse_dynamics(Q4, QD4, np.zeros(3), G_B), "qdd"),
    (lambda a: a.swing_tool_kinematics(np.zeros(5)), "q"),
    (lambda a: a.base_terms(Q4, QD4[1:], 0.3, W, AL, AB), "q"),
    (lambda a: a.base_terms(Q4[1:], QD4[1:], np.zeros((2, 1)), W, AL, AB), "swing"),
    (lambda a: a.base_terms(Q4[1:], QD4[1:], np.zeros(0), W, AL, AB), "swing"),
    (lambda a: a.moving_base_inverse_dynamics(Q4[1:], QD4[1:], np.zeros(3), G_B, 0.3, W[:1]), "omega_b"),
])
def test_wrong_shape_is_a_value_error_naming_the_input(arm, call, name):
    with pytest.raises(ValueError, match=rf"^{name}: "):
        call(arm)


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
@pytest.mark.parametrize("call, name", [
    (lambda a, x: a.swing_gravity_torque(np.r_[Q4[:2], x, Q4[3]], G_B), "q"),
    (lambda a, x: a.swing_gravity_torque(Q4, np.r_[G_B[:2], x]), "g_b"),
    (lambda a, x: a.swing_coriolis_vector(Q4, np.r_[x, QD4[1:]]), "qd"),
    (lambda a, x: a.swing_forward_dynamics(Q4, QD4, np.r_[0.0, 0.0, x, 0.0], G_B), "tau"),
    (lambda a, x: a.swing_inertia_matrix(Q4, ps=np.r_[a.ps[:7], x, a.ps[8:]]), "ps"),
    (lambda a, x: a.swing_base_terms(Q4, QD4, np.r_[x, 0.0, 0.0], AL, AB), "omega_b"),
    (lambda a, x: a.swing_base_terms(Q4, QD4, W, np.r_[0.0, x, 0.0], AB), "alpha_b"),
    (lambda a, x: a.swing_base_terms(Q4, QD4, W, AL, np.r_[0.0, 0.0, x]), "a_b"),
    (lambda a, x: a.base_terms(Q4[1:], QD4[1:], x, W, AL, AB), "swing"),
    (lambda a, x: a.base_terms(Q4[1:], QD4[1:], np.array([0.1, x]), W, AL, AB), "swing"),
    (lambda a, x: a.swing_inverse_dynamics(Q4, QD4, np.zeros(4), G_B, omega_b=np.r_[0.0, x, 0.0]), "omega_b"),
    (lambda a, x: a.moving_base_inverse_dynamics(Q4[1:], QD4[1:], np.zeros(3), G_B, x, W, AL, AB), "swing"),
])
def test_non_finite_input_is_a_value_error_naming_it(arm, call, name, bad):
    with pytest.raises(ValueError, match=rf"^{name}: .*finite"):
        call(arm, bad)


def test_base_terms_take_a_scalar_or_a_per_sample_swing(arm, cases):
    """One swing angle for the batch, or one per sample: the same as one call per sample."""
    c = cases
    n = 20
    args = (c.q3[:n], c.qd3[:n])
    motion = (c.omega[:n], c.alpha[:n], c.a_b[:n])
    per_sample = arm.base_terms(*args, c.psi[:n], *motion, p=c.p[:n], ps=c.ps[:n])
    assert per_sample.shape == (n, 3)
    one_by_one = np.array([arm.base_terms(c.q3[i], c.qd3[i], float(c.psi[i]), c.omega[i], c.alpha[i], c.a_b[i],
                                          p=c.p[i], ps=c.ps[i]) for i in range(n)])
    assert one_by_one.shape == (n, 3)
    np.testing.assert_array_equal(per_sample, one_by_one)
    shared = arm.base_terms(*args, 0.7, *motion, p=c.p[:n], ps=c.ps[:n])
    np.testing.assert_array_equal(shared, arm.base_terms(*args, np.full(n, 0.7), *motion, p=c.p[:n], ps=c.ps[:n]))
    np.testing.assert_array_equal(arm.base_terms(*args, np.float64(0.7), *motion, p=c.p[:n], ps=c.ps[:n]), shared)
    assert arm.base_terms(c.q3[0], c.qd3[0], 0.7, c.omega[0], c.alpha[0], c.a_b[0]).shape == (3,)
    # a batch of swing angles with one state is a batch
    assert arm.base_terms(c.q3[0], c.qd3[0], c.psi[:n], c.omega[0], c.alpha[0], c.a_b[0]).shape == (n, 3)
    with pytest.raises(ValueError, match="batch sizes do not match"):
        arm.base_terms(*args, c.psi[: n - 1], *motion)


def test_batches_broadcast(arm, cases):
    """A single input is shared by the batch (any input), mismatched batch sizes are a
    ValueError, and a single state gives unbatched shapes."""
    c = cases
    n = 16
    q4, qd4 = c.q4[:n], c.qd4[:n]
    one = arm.swing_base_terms(q4, qd4, W, AL, AB)
    assert one.shape == (n, 4)
    np.testing.assert_array_equal(one, arm.swing_base_terms(q4, qd4, np.tile(W, (n, 1)), np.tile(AL, (n, 1)),
                                                            np.tile(AB, (n, 1)), p=np.tile(arm.p, (n, 1)),
                                                            ps=np.tile(arm.ps, (n, 1))))
    np.testing.assert_array_equal(one[5], arm.swing_base_terms(q4[5], qd4[5], W, AL, AB))
    # one state, a batch of parameters / gravities
    G = arm.swing_gravity_torque(Q4, c.g_b[:n], p=c.p[:n], ps=c.ps[:n])
    assert G.shape == (n, 4)
    np.testing.assert_array_equal(G[3], arm.swing_gravity_torque(Q4, c.g_b[3], p=c.p[3], ps=c.ps[3]))
    shapes = {"D": arm.swing_inertia_matrix(Q4).shape, "D_n": arm.swing_inertia_matrix(q4).shape,
              "all": [x.shape for x in arm.swing_all_terms(q4, QD4, G_B)],
              "com": [x.shape for x in arm.swing_com_kinematics(Q4)],
              "com_n": [x.shape for x in arm.swing_com_kinematics(q4)],
              "tool": [x.shape for x in arm.swing_tool_kinematics(Q4)],
              "tool_n": [x.shape for x in arm.swing_tool_kinematics(q4)],
              "id": arm.swing_inverse_dynamics(q4, QD4, np.zeros(4), G_B, omega_b=W).shape,
              "mb": arm.moving_base_inverse_dynamics(c.q3[:n], QD4[1:], np.zeros(3), c.g_s[:n], 0.2, a_b=AB).shape}
    assert shapes == {"D": (4, 4), "D_n": (n, 4, 4), "all": [(n, 4, 4), (n, 4), (n, 4)],
                      "com": [(4, 3), (4, 3, 4)], "com_n": [(n, 4, 3), (n, 4, 3, 4)],
                      "tool": [(3,), (3, 4)], "tool_n": [(n, 3), (n, 3, 4)], "id": (n, 4), "mb": (n, 3)}
    # swing_inverse_dynamics: one qdd for the batch, or one per sample
    tau = arm.swing_inverse_dynamics(q4, qd4, c.qdd4[0], c.g_b[:n], W, AL, AB)
    np.testing.assert_allclose(tau[2], arm.swing_inverse_dynamics(q4[2], qd4[2], c.qdd4[0], c.g_b[2], W, AL, AB),
                               rtol=1e-15, atol=0)
    for call in (lambda: arm.swing_base_terms(q4, qd4[: n - 1], W, AL, AB),
                 lambda: arm.swing_gravity_torque(q4, c.g_b[: n + 1]),
                 lambda: arm.swing_inverse_dynamics(q4, qd4, c.qdd4[: n - 2], G_B)):
        with pytest.raises(ValueError, match="batch sizes do not match"):
            call()
