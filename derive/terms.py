"""The rigid-body terms of tau = D(q) qdd + h(q, qd) + G(q; g^S)   (eq. 5).

Lagrange's equations are applied in *absolute* link coordinates first: the
link angles phi = S q and rates w = S qd (S lower-triangular ones,
:func:`derive.kinematics.link_rate_matrix`).  There

- T = 1/2 w^T M(phi) w with M_jk = a_jk cos(phi_k - phi_j) + a'_jk sin(phi_k - phi_j)
  (a'_jk from the normal CoM offsets cn): every link turns with one coordinate
  rate, so M couples link pairs only, through constant parameter combinations;
- h_abs = M_dot w - dT/dphi is purely centrifugal (checked below);
- G_abs = dV/dphi, G_abs_k = b_k (gx sin phi_k - gz cos phi_k) + e_k (gx cos phi_k + gz sin phi_k)
  with the first moments b_k = m_k c_k + L_k sum_{i>k} m_i along the link and
  e_k = m_k cn_k normal to it.

The joint-space terms follow exactly from phi = S q: virtual work gives
tau = S^T tau_abs, so

- D = S^T M S (= d^2 T / d qd^2; depends on q2, q3 only);
- h = S^T h_abs(w = S qd) (= D_dot qd - dT/dq; no gravity in it, unlike
  Pinocchio's nle);
- G = S^T G_abs (= dV/dq, eq. 4);
- C, the Christoffel-form matrix of D, with C qd = h.

Both forms are kept: the absolute-coordinate M, h_abs, G_abs and S are what
the emitter evaluates (S^T x is a suffix sum from the tip, so the congruence
stays a few additions instead of being expanded into every entry), the
expanded joint-space D, h, G, C are checked here against the joint-space
Lagrangian of :func:`derive.energy.kinetic_energy` and feed C.  D is never
inverted symbolically: forward dynamics is solved numerically in the emitted
code (see :mod:`derive.emit`).
"""

import sympy as sp

from .energy import kinetic_energy, kinetic_energy_abs, potential_energy
from .geometry import NQ, C, S, g_s, qd
from .kinematics import link_rate_matrix, w
from .trig import diff_phi, diff_q, time_derivative, time_derivative_phi, to_relative

__all__ = ["RigidBodyTerms", "derive_terms"]


class RigidBodyTerms:
    """Container of the derived symbolic expressions (all SymPy).

    Joint space: T, V, D, h, C, G (relative angles q, rates qd).  Absolute
    link coordinates: M, h_abs (in the rates w), G_abs, and S with phi = S q,
    w = S qd, D = S^T M S, h = S^T h_abs, G = S^T G_abs.
    """

    def __init__(self, T, V, D, h, Cmat, G, M, h_abs, G_abs, S, b, e):
        self.T, self.V, self.D, self.h, self.C, self.G = T, V, D, h, Cmat, G
        self.M, self.h_abs, self.G_abs, self.S = M, h_abs, G_abs, S
        self.b = b  # first moments along the links: G_abs_k = b_k (gx S_k - gz C_k) + e_k (...)
        self.e = e  # first moments normal to the links


def _expand(m):
    return m.applyfunc(sp.expand)


def _check_centrifugal(h_abs):
    """h_abs_j must be sum_{k != j} (coefficient of Sd, Cd) * w_k^2: no w_j w_k products, no w_j^2."""
    for j in range(NQ):
        for mono in sp.Poly(h_abs[j], *w).monoms():
            if sorted(mono) != [0] * (NQ - 1) + [2] or mono[j] != 0:
                raise AssertionError(f"h_abs[{j}] is not purely centrifugal: monomial {mono} in w")


def _first_moments(G_abs):
    """(b, e) with G_abs_k = b_k (gx S_k - gz C_k) + e_k (gx C_k + gz S_k): the first mass moments
    about the link's proximal joint, along the link (b_k) and normal to it (e_k)."""
    gx, gz = g_s[0], g_s[2]
    b = [sp.expand(sp.diff(G_abs[k], gx, S[k])) for k in range(NQ)]
    e = [sp.expand(sp.diff(G_abs[k], gx, C[k])) for k in range(NQ)]
    if any(sp.expand(G_abs[k] - b[k] * (gx * S[k] - gz * C[k]) - e[k] * (gx * C[k] + gz * S[k])) != 0
           for k in range(NQ)):
        raise AssertionError("G_abs_k is not b_k (gx sin phi_k - gz cos phi_k) + e_k (gx cos phi_k + gz sin phi_k)")
    return b, e


def derive_terms():
    """Run the Lagrangian derivation and return a :class:`RigidBodyTerms`."""
    # Lagrange's equations in absolute link coordinates (phi, w).
    T_abs = to_relative(kinetic_energy_abs())   # raises if T depends on the chain's attitude
    V = potential_energy()
    M = sp.Matrix(NQ, NQ, lambda j, k: sp.expand(sp.diff(T_abs, w[j], w[k])))
    dT_dphi = sp.Matrix([diff_phi(T_abs, k) for k in range(NQ)])
    h_abs = _expand(M.applyfunc(lambda e: time_derivative_phi(e, w)) * w - dT_dphi)
    G_abs = sp.Matrix([sp.expand(diff_phi(V, k)) for k in range(NQ)])
    _check_centrifugal(h_abs)
    b, e = _first_moments(G_abs)

    # Joint coordinates: phi = S q, w = S qd, tau = S^T tau_abs.
    Sm = link_rate_matrix()
    to_joint = dict(zip(w, Sm * qd))
    T = sp.expand(T_abs.subs(to_joint))
    D = _expand(Sm.T * M * Sm)
    h = _expand(Sm.T * h_abs.subs(to_joint))
    G = _expand(Sm.T * G_abs)

    # The same terms from the joint-space Lagrangian must agree exactly.
    T_q = to_relative(kinetic_energy())
    if sp.expand(T - T_q) != 0:
        raise AssertionError("T(phi, w = S qd) differs from the joint-space kinetic energy")
    D_q = sp.Matrix(NQ, NQ, lambda i, j: sp.expand(sp.diff(T_q, qd[i], qd[j])))
    dT_dq = sp.Matrix([diff_q(T_q, i) for i in range(NQ)])
    h_q = _expand(D_q.applyfunc(time_derivative) * qd - dT_dq)
    G_q = sp.Matrix([sp.expand(diff_q(V, i)) for i in range(NQ)])
    for name, new, ref in (("D", D, D_q), ("h", h, h_q), ("G", G, G_q)):
        if any(e != 0 for e in _expand(new - ref)):
            raise AssertionError(f"S^T-transformed {name} differs from the joint-space Lagrangian's")

    # Christoffel symbols of the first kind: c_ijk = 1/2 (dD_ij/dq_k + dD_ik/dq_j - dD_jk/dq_i)
    dD = [D.applyfunc(lambda e, k=k: diff_q(e, k)) for k in range(NQ)]
    Cmat = sp.Matrix(NQ, NQ, lambda i, j: sp.expand(sum(
        sp.Rational(1, 2) * (dD[k][i, j] + dD[j][i, k] - dD[i][j, k]) * qd[k] for k in range(NQ))))
    check = (Cmat * qd - h).applyfunc(sp.expand)
    if any(e != 0 for e in check):
        raise AssertionError("Christoffel C(q, qd) qd differs from h(q, qd)")
    return RigidBodyTerms(T, V, D, h, Cmat, G, M, h_abs, G_abs, Sm, b, e)
