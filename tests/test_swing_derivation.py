"""The 4-DOF swing model on a moving chassis (derive/swing.py) against identities, the
Lagrangian, the planar model and the independent spatial Newton-Euler reference
(tests/reference_spatial.py)."""


import numpy as np
import pytest
from scipy.integrate import solve_ivp

from conftest import import_derive
import reference as ref
import reference_spatial as rs

geo, sw = import_derive("geometry", "swing")
import sympy as sp  # noqa: E402

ARGS = (list(sw.q4) + list(sw.qd4) + list(sw.qdd4) + list(geo.p) + list(sw.ps) + list(sw.g_b)
        + list(sw.omega_b) + list(sw.alpha_b) + list(sw.a_b))


@pytest.fixture(scope="module")
def terms():
    return sw.derive_swing_terms()


@pytest.fixture(scope="module")
def numeric(terms):
    """The derived terms as numpy functions of ARGS: tau (all terms), D, h, G, tau_base, T, V."""
    tau = terms["D"] * sw.qdd4 + terms["h"] + terms["G"] + terms["tau_base"]
    f = sp.lambdify(ARGS, [tau, terms["D"], terms["h"], terms["G"], terms["tau_base"], terms["T"], terms["V"]],
                    "numpy", cse=True)

    def call(q4, qd4, qdd4, p, ps, g_b, omega=(0, 0, 0), alpha=(0, 0, 0), a=(0, 0, 0)):
        out = f(*q4, *qd4, *qdd4, *p, *ps, *g_b, *omega, *alpha, *a)
        vec = [np.asarray(o, float).reshape(-1) for o in (out[0], out[2], out[3], out[4])]
        return {"tau": vec[0], "D": np.asarray(out[1], float), "h": vec[1], "G": vec[2], "tau_base": vec[3],
                "T": float(out[5]), "V": float(out[6])}
    return call


def _random_swing_params(rng):
    ps = np.empty(10)
    ps[0:3] = rng.uniform(0, 3, 3)      # axial
    ps[3:6] = rng.uniform(0.1, 30, 3)   # transverse
    ps[6] = rng.uniform(200, 1500)      # m0
    ps[7] = rng.uniform(-0.8, 0.3)      # x0
    ps[8] = rng.uniform(0.1, 0.8)       # z0
    ps[9] = rng.uniform(50, 500)        # I0
    return ps


def _state(rng):
    q4 = np.concatenate([[rng.uniform(-np.pi, np.pi)], rng.uniform(-1.2, 1.0, 3)])
    return q4, rng.uniform(-1.5, 1.5, 4), rng.uniform(-3, 3, 4)


def _rz(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _gravity_b(rng, g=9.81):
    pitch, roll = rng.uniform(-0.6, 0.6, 2)
    R = ref_rotation(pitch, roll)
    return R.T @ np.array([0.0, 0.0, -g])


def ref_rotation(pitch, roll):
    """R_B^W = R_y(-pitch) R_x(roll) (docs/MODEL.md, eq. 1)."""
    ca_, sa = np.cos(-pitch), np.sin(-pitch)
    cb, sb = np.cos(roll), np.sin(roll)
    Ry = np.array([[ca_, 0, sa], [0, 1, 0], [-sa, 0, ca_]])
    Rx = np.array([[1, 0, 0], [0, cb, -sb], [0, sb, cb]])
    return Ry @ Rx


# ------------------------------------------------------------------------- exact, symbolic
def test_base_terms_vanish_identically_on_a_parked_chassis(terms):
    zero = {s: 0 for s in list(sw.omega_b) + list(sw.alpha_b) + list(sw.a_b)}
    assert all(sp.expand(e.subs(zero)) == 0 for e in terms["tau_base"])
    # and they are there when the base moves
    assert all(e.has(*sw.omega_b) for e in terms["tau_base"])


def test_base_acceleration_is_exactly_a_change_of_gravity(terms):
    """tau_base at omega_b = alpha_b = 0 is G(q; -a_b), so G(g_b) + tau_base = G(g_b - a_b)."""
    still = {s: 0 for s in list(sw.omega_b) + list(sw.alpha_b)}
    G_minus_a = terms["G"].subs({g: -a for g, a in zip(sw.g_b, sw.a_b)}, simultaneous=True)
    assert all(sp.expand(e) == 0 for e in terms["tau_base"].subs(still) - G_minus_a)
    assert all(sp.expand(e) == 0 for e in terms["tau_base_a"] - G_minus_a)
    # a_b enters nowhere else: the rest of tau_base does not depend on it
    rest = terms["tau_base"] - terms["tau_base_a"]
    assert not any(e.has(*sw.a_b) for e in rest)


def test_parked_terms_obey_lemma_1(terms):
    """D and h take no gravity and no base motion; G is linear in g_b."""
    motion = set(sw.g_b) | set(sw.omega_b) | set(sw.alpha_b) | set(sw.a_b)
    assert not (terms["D"].free_symbols | terms["h"].free_symbols) & motion
    for e in terms["G"]:
        assert sp.expand(e - sum(sp.diff(e, g) * g for g in sw.g_b)) == 0
    assert all(sp.expand(e.subs({s: 0 for s in sw.qd4})) == 0 for e in terms["h"])


# ------------------------------------------------------------------------- numerical identities
def test_D_symmetric_positive_definite_and_h_is_the_lagrangian(numeric, terms):
    """h = D_dot qd - dT/dq from the derived T (a second derivation: Lagrange, not Kane)."""
    T = terms["T"]
    dTdq = sp.Matrix([sp.diff(T, s) for s in sw.q4])
    Ddot_qd = sp.Matrix([sum(sp.diff(sp.diff(T, sw.qd4[i]), sw.q4[j]) * sw.qd4[j] for j in range(4))
                         for i in range(4)])
    h_lag = sp.lambdify(ARGS[:12] + list(geo.p) + list(sw.ps), Ddot_qd - dTdq, "numpy", cse=True)
    rng = np.random.default_rng(11)
    worst = 0.0
    for _ in range(200):
        p, ps = ref.random_params(rng, cn=True), _random_swing_params(rng)
        q4, qd4, qdd4 = _state(rng)
        out = numeric(q4, qd4, qdd4, p, ps, np.zeros(3))
        D = out["D"]
        assert np.allclose(D, D.T, rtol=0, atol=1e-12 * np.abs(D).max())
        assert np.linalg.eigvalsh(D).min() > 0
        hl = np.asarray(h_lag(*q4, *qd4, *qdd4, *p, *ps), float).ravel()
        worst = max(worst, np.abs(out["h"] - hl).max() / max(np.abs(hl).max(), 1e-300))
    assert worst < 1e-13, worst   # measured 4e-15


def test_planar_rows_at_a_still_swing_are_the_planar_model(numeric):
    """psid = psidd = 0, parked: boom, stick, tool torques equal the planar model's with
    g^S = R_z(psi)^T g_b (tests/reference.py); the swing torque is the moment of gravity about
    the tilted swing axis."""
    rng = np.random.default_rng(12)
    worst_planar = worst_swing = 0.0
    for _ in range(300):
        p, ps = ref.random_params(rng, cn=True), _random_swing_params(rng)
        q4, qd4, qdd4 = _state(rng)
        qd4[0] = qdd4[0] = 0.0
        gb = _gravity_b(rng)
        out = numeric(q4, qd4, qdd4, p, ps, gb)
        planar = ref.rnea(q4[1:], qd4[1:], qdd4[1:], p, _rz(q4[0]).T @ gb)
        worst_planar = max(worst_planar, np.abs(out["tau"][1:] - planar).max() / np.abs(planar).max())
        # moment of gravity about z_B of every body: sum r_k x m_k g_b; the drive must balance it
        R = _rz(q4[0])
        r0 = R @ np.array([ps[7], 0.0, ps[8]])
        moment = np.cross(r0, ps[6] * gb)[2]
        pc = ref.com_positions(q4[1:], p)
        for k in range(3):
            moment += np.cross(R @ pc[k], p[k] * gb)[2]
        G0 = numeric(q4, np.zeros(4), np.zeros(4), p, ps, gb)["tau"][0]
        worst_swing = max(worst_swing, abs(G0 + moment) / max(abs(moment), 1.0))
    assert worst_planar < 1e-13, worst_planar   # measured 5e-15
    assert worst_swing < 1e-11, worst_swing     # measured 3e-13 (of max(|moment|, 1 N m))


# ------------------------------------------------------------------------- the independent reference
def test_against_the_spatial_newton_euler_reference(numeric):
    """1000 random states, parameters, swing angles, attitudes and base motions: the derived
    inverse dynamics (D qdd + h + G + tau_base) equals the spatial RNEA (measured 1.6e-14
    relative to the largest torque; the issue asks for 1e-9)."""
    rng = np.random.default_rng(13)
    worst = 0.0
    for _ in range(1000):
        p, ps = ref.random_params(rng, cn=True), _random_swing_params(rng)
        q4, qd4, qdd4 = _state(rng)
        gb = _gravity_b(rng)
        omega, alpha, a = rng.normal(size=3) * 0.5, rng.normal(size=3) * 1.0, rng.normal(size=3) * 2.0
        out = numeric(q4, qd4, qdd4, p, ps, gb, omega, alpha, a)
        want = rs.rnea_swing(q4, qd4, qdd4, p, ps, gb, omega_B=omega, alpha_B=alpha, a_B=a)
        worst = max(worst, np.abs(out["tau"] - want).max() / np.abs(want).max())
    assert worst < 1e-12, worst


def test_jacobi_integral_on_a_base_turning_about_the_vertical(numeric):
    """tau = 0, the chassis tilted and turning at a constant rate about the world vertical (its
    origin on the axis): g_b and omega_b are constant in B, and the Jacobi integral
    T_2 - T_0 + V (relative kinetic energy, minus the part quadratic in omega_b, plus V) is
    conserved while the energy relative to B is not."""
    rng = np.random.default_rng(14)
    p, ps = np.array(ref.E20_PARAMS), _random_swing_params(rng)
    R0 = ref_rotation(0.15, -0.1)
    gb = R0.T @ np.array([0.0, 0.0, -9.81])
    omega = R0.T @ np.array([0.0, 0.0, 0.6])
    zero = np.zeros(3)

    def rhs(_t, x):
        q4, qd4 = x[:4], x[4:]
        out = numeric(q4, qd4, np.zeros(4), p, ps, gb, omega, zero, zero)
        # tau = D qdd + (everything at qdd = 0) = 0
        return np.concatenate([qd4, np.linalg.solve(out["D"], -out["tau"])])

    def jacobi(x):
        q4, qd4 = x[:4], x[4:]
        rel = numeric(q4, qd4, np.zeros(4), p, ps, gb)
        # T_0: the kinetic energy of the bodies carried by the base alone (qd = 0)
        T0 = _carried_energy(q4, p, ps, omega)
        return rel["T"] - T0 + rel["V"], rel["T"] + rel["V"]

    x0 = np.concatenate([[0.3, 0.4, -0.8, -0.5], [0.2, 0.0, 0.3, -0.4]])
    sol = solve_ivp(rhs, (0.0, 3.0), x0, method="DOP853", rtol=1e-11, atol=1e-12, dense_output=True)
    assert sol.success
    values = np.array([jacobi(sol.sol(t)) for t in np.linspace(0, 3, 31)])
    J, E_rel = values[:, 0], values[:, 1]
    scale = np.abs(J).max()
    assert np.ptp(J) / scale < 1e-10, np.ptp(J) / scale   # measured 2.7e-12
    assert np.ptp(E_rel) / scale > 1e-3   # measured 0.022: the carried energy T_0 changes with q


def _carried_energy(q4, p, ps, omega):
    """T_0 = 1/2 sum_b (m_b |omega x r_b|^2 + omega . I_b omega): the bodies frozen in B."""
    return float(rs.kinetic_energy_swing(q4, np.zeros(4), p, ps, omega_B=omega))
