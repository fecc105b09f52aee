"""The 4-DOF swing model on a moving chassis (the paper's third future-work stage).

Joints q4 = (psi, q1, q2, q3) = (swing about z_B, boom, stick, tool): the planar chain of
:mod:`derive.kinematics` mounted on the swing body, which turns about z_B through the origin
of the chassis frame B.  Everything here is expressed in B (x forward, y left, z up):

- swing frame S = B turned by psi about z_B, R_S^B = R_z(psi); the planar chain lies in the
  x_S-z_S plane with the planar model's geometry (joint 1 at (bx, 0, bz) in S, link angles
  phi_k = q1 + ... + qk from +x_S toward +z_S, i.e. about -y_S);
- link k is a rigid body with mass m_k, CoM c_k along and cn_k normal to its pivot line, and
  an inertia tensor about its CoM that is diagonal in the link axes (d_k, y_S, n_k):
  diag(ia_k, I_k, it_k) -- ``inertia_axial``, the planar ``inertia``, ``inertia_transverse``;
- the swing body (house, cab, counterweight) has mass m0, CoM (x0, 0, z0) in S and the
  isotropic inertia I0 about its CoM (``inertia_zz``, the other two principal moments taken
  equal to it);
- gravity enters as g_b, the gravity vector in B; the chassis moves with angular velocity
  omega_b, angular acceleration alpha_b and origin acceleration a_b (gravity excluded), all
  in B.  The origin's velocity does not enter (Galilean invariance).

The equations of motion are the projected Newton-Euler (Kane) equations of the four bodies,

    tau = sum_b  J_vb^T m_b (a_cb - g_b) + J_wb^T (I_b w_dot_b + w_b x I_b w_b),

with a_cb the CoM's acceleration relative to the world and w_b, w_dot_b the body's angular
velocity and acceleration relative to the world (all in B, through the base motion), J_vb and
J_wb its partial velocities with respect to qd4.  They are Lagrange's equations of the world-frame
Lagrangian (the partial velocities are the qd-derivatives of the velocities): the tests check the
parked part against the Lagrangian D = d^2T/dqd^2, h = D_dot qd - dT/dq, G = dV/dq, the whole
against an independent spatial recursive Newton-Euler (tests/reference_spatial.py), and the
Jacobi integral on a base turning about the vertical.

The split is tau = D(q) qdd + h(q, qd) + G(q; g_b) + tau_base(q, qd; omega_b, alpha_b, a_b):
D, h, G are the parked model (Lemma 1 holds for them: no attitude in D and h); tau_base
collects every base-motion term and vanishes identically at omega_b = alpha_b = a_b = 0.  Its
a_b part is G(q; -a_b): a linear acceleration of the base is exactly a change of gravity.
"""

import sympy as sp

from . import geometry as geo

__all__ = [
    "NQ4",
    "SWING_PARAM_NAMES",
    "SWING_PARAM_DOC",
    "q4",
    "qd4",
    "qdd4",
    "ps",
    "g_b",
    "omega_b",
    "alpha_b",
    "a_b",
    "rotation_swing",
    "bodies",
    "tool_point",
    "derive_swing_terms",
    "planar_base_terms",
]

NQ4 = 4  # swing, boom, stick, tool

# The swing model's extra parameters (appended to the planar p as a vector of their own).
SWING_PARAM_NAMES = (
    "ia1", "ia2", "ia3",   # link inertia about its axis d_k (through the CoM) [kg m^2]
    "it1", "it2", "it3",   # link inertia about its in-plane normal n_k (through the CoM) [kg m^2]
    "m0", "x0", "z0",      # swing body mass [kg] and CoM (x, z) in the swing frame [m]
    "I0",                  # swing body inertia about the swing-parallel line through its CoM [kg m^2]
)
SWING_PARAM_DOC = {
    "ia1": "boom inertia about its pivot line (axial) [kg m^2]",
    "ia2": "stick inertia about its pivot line (axial) [kg m^2]",
    "ia3": "tool inertia about its pivot line (axial) [kg m^2]",
    "it1": "boom inertia about its in-plane normal (transverse) [kg m^2]",
    "it2": "stick inertia about its in-plane normal (transverse) [kg m^2]",
    "it3": "tool inertia about its in-plane normal (transverse) [kg m^2]",
    "m0": "swing body (house, cab, counterweight) mass [kg]",
    "x0": "swing body CoM x in the swing frame [m]",
    "z0": "swing body CoM z in the swing frame [m]",
    "I0": "swing body inertia about the swing-parallel axis through its CoM [kg m^2]",
}

psi, psid, psidd = sp.symbols("psi psid psidd", real=True)
q4 = sp.Matrix([psi, *geo.q])
qd4 = sp.Matrix([psid, *geo.qd])
qdd4 = sp.Matrix([psidd, *sp.symbols("qdd1:4", real=True)])
ps = sp.Matrix(sp.symbols(" ".join(SWING_PARAM_NAMES), real=True))
PS = {name: ps[i] for i, name in enumerate(SWING_PARAM_NAMES)}
g_b = sp.Matrix(sp.symbols("gbx gby gbz", real=True))
omega_b = sp.Matrix(sp.symbols("wbx wby wbz", real=True))
alpha_b = sp.Matrix(sp.symbols("abx aby abz", real=True))
a_b = sp.Matrix(sp.symbols("lbx lby lbz", real=True))


def rotation_swing(angle):
    """R_S^B = R_z(angle): swing-frame vectors to the chassis frame."""
    c, s = sp.cos(angle), sp.sin(angle)
    return sp.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def _cross(a, b):
    return a.cross(b)


def bodies():
    """The four rigid bodies in B: a list of (mass, CoM r, J_v = dr/dq4, J_w, inertia about the CoM).

    J_w maps qd4 to the body's angular velocity relative to B; every quantity is in B.
    """
    P = geo.P
    R = rotation_swing(psi)
    e_z = sp.Matrix([0, 0, 1])
    y_s = R * sp.Matrix([0, 1, 0])
    out = []
    # swing body: turns with psi only
    r0 = R * sp.Matrix([PS["x0"], 0, PS["z0"]])
    J_w0 = sp.Matrix.hstack(e_z, sp.zeros(3, 3))
    out.append((PS["m0"], r0, r0.jacobian(q4), J_w0, PS["I0"] * sp.eye(3)))
    joint = sp.Matrix([P["bx"], 0, P["bz"]])
    phi = sp.Integer(0)
    for k in range(geo.NQ):
        phi = phi + geo.q[k]
        d = sp.Matrix([sp.cos(phi), 0, sp.sin(phi)])
        n = sp.Matrix([-sp.sin(phi), 0, sp.cos(phi)])
        r = R * (joint + P[f"c{k + 1}"] * d + P[f"cn{k + 1}"] * n)
        # angular velocity relative to B: psid about z_B, phi_k_dot about -y_S
        cols = [e_z] + [-y_s if j <= k else sp.zeros(3, 1) for j in range(geo.NQ)]
        R_link = R * sp.Matrix.hstack(d, sp.Matrix([0, 1, 0]), n)
        inertia = R_link * sp.diag(PS[f"ia{k + 1}"], P[f"I{k + 1}"], PS[f"it{k + 1}"]) * R_link.T
        out.append((P[f"m{k + 1}"], r, r.jacobian(q4), sp.Matrix.hstack(*cols), inertia))
        joint = joint + P[f"L{k + 1}"] * d
    return out


def tool_point():
    """The tool point (the distal end of link 3) in B: R_z(psi) (joint 1 + sum L_k d_k)."""
    P = geo.P
    x = sp.Matrix([P["bx"], 0, P["bz"]])
    phi = sp.Integer(0)
    for k in range(geo.NQ):
        phi = phi + geo.q[k]
        x = x + P[f"L{k + 1}"] * sp.Matrix([sp.cos(phi), 0, sp.sin(phi)])
    return rotation_swing(psi) * x


def _time_derivative(x):
    """d/dt of an expression in q4 (along qd4), in the rotating frame B."""
    return x.jacobian(q4) * qd4


def derive_swing_terms(simplify=True):
    """D (4x4), h (4), G (4) and tau_base (4) of the swing model (module docstring).

    Returns a dict with keys ``D``, ``h``, ``G``, ``tau_base``, ``tau_base_a`` (the a_b part)
    and ``T``/``V`` (kinetic energy relative to B and potential energy, for the checks).
    """
    D = sp.zeros(NQ4, NQ4)
    h = sp.zeros(NQ4, 1)
    G = sp.zeros(NQ4, 1)
    base = sp.zeros(NQ4, 1)
    base_a = sp.zeros(NQ4, 1)
    T = sp.Integer(0)
    V = sp.Integer(0)
    for m, r, J_v, J_w, inertia in bodies():
        v = J_v * qd4                    # CoM velocity relative to B
        w = J_w * qd4                    # angular velocity relative to B
        acc_rel = _time_derivative(v)    # J_v_dot qd
        # the inertia tensor turns with the body: d/dt_B (I w) = I w_dot_rel + w_rel x I w
        D += m * J_v.T * J_v + J_w.T * inertia * J_w
        h += m * J_v.T * acc_rel + J_w.T * (inertia * _time_derivative(w) + _cross(w, inertia * w))
        G += -m * J_v.T * g_b
        # base motion: the CoM's extra acceleration and the body's extra moment
        a_extra = (a_b + _cross(alpha_b, r) + _cross(omega_b, _cross(omega_b, r)) + 2 * _cross(omega_b, v))
        # (w_tot x I w_tot - w x I w with w_tot = omega_b + w, written so that every term carries a
        # base-motion factor: the emitted terms are then exactly 0 for a parked chassis, not 0 to rounding)
        m_extra = (inertia * (alpha_b + _cross(omega_b, w)) + _cross(omega_b, inertia * omega_b)
                   + _cross(omega_b, inertia * w) + _cross(w, inertia * omega_b))
        base += m * J_v.T * a_extra + J_w.T * m_extra
        base_a += m * J_v.T * a_b
        T += (m * v.dot(v) + w.dot(inertia * w)) / 2
        V += -m * g_b.dot(r)
    out = {"D": D, "h": h, "G": G, "tau_base": base, "tau_base_a": base_a, "T": T, "V": V}
    if simplify:
        out = {k: (v.applyfunc(sp.expand) if isinstance(v, sp.MatrixBase) else sp.expand(v)) for k, v in out.items()}
    return out


def planar_base_terms(terms=None):
    """The base-motion terms of the planar 3-DOF model at a locked swing angle psi.

    Rows boom, stick, tool of the swing model's tau_base at psid = 0 (psi is then a parameter:
    the planar model's ``swing``); its parked terms are the planar D, h, G exactly.
    """
    terms = terms or derive_swing_terms()
    return terms["tau_base"][1:, 0].subs(psid, 0)
