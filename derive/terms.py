"""The rigid-body terms of tau = D(q) qdd + h(q, qd) + G(q; g^S)   (eq. 5).

- D = d^2 T / d qd^2, rewritten in relative-angle trigonometry (it depends on
  q2, q3 only: the whole chain's orientation cannot change its inertia);
- h = D_dot qd - dT/dq, the Coriolis/centrifugal torque from the Euler-Lagrange
  equations, with *no* gravity in it (unlike Pinocchio's nle);
- C, the Christoffel-form matrix of the same D, with C qd = h;
- G = dV/dq   (eq. 4).
D is never inverted symbolically: forward dynamics is solved numerically in
the emitted code (see :mod:`derive.emit`).
"""

import sympy as sp

from .energy import kinetic_energy, potential_energy
from .geometry import NQ, qd
from .trig import diff_q, time_derivative, to_relative

__all__ = ["RigidBodyTerms", "derive_terms"]


class RigidBodyTerms:
    """Container of the derived symbolic expressions (all SymPy)."""

    def __init__(self, T, V, D, h, Cmat, G):
        self.T, self.V, self.D, self.h, self.C, self.G = T, V, D, h, Cmat, G


def derive_terms():
    """Run the Lagrangian derivation and return a :class:`RigidBodyTerms`."""
    T = to_relative(kinetic_energy())
    V = potential_energy()
    D = sp.Matrix(NQ, NQ, lambda i, j: sp.expand(sp.diff(T, qd[i], qd[j])))
    dT_dq = sp.Matrix([diff_q(T, i) for i in range(NQ)])
    h = (D.applyfunc(time_derivative) * qd - dT_dq).applyfunc(sp.expand)
    # Christoffel symbols of the first kind: c_ijk = 1/2 (dD_ij/dq_k + dD_ik/dq_j - dD_jk/dq_i)
    dD = [D.applyfunc(lambda e, k=k: diff_q(e, k)) for k in range(NQ)]
    Cmat = sp.Matrix(NQ, NQ, lambda i, j: sp.expand(sum(
        sp.Rational(1, 2) * (dD[k][i, j] + dD[j][i, k] - dD[i][j, k]) * qd[k] for k in range(NQ))))
    G = sp.Matrix([sp.expand(diff_q(V, i)) for i in range(NQ)])
    check = (Cmat * qd - h).applyfunc(sp.expand)
    if any(e != 0 for e in check):
        raise AssertionError("Christoffel C(q, qd) qd differs from h(q, qd)")
    return RigidBodyTerms(T, V, D, h, Cmat, G)
