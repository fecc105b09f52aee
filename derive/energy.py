"""Kinetic and potential energy of the chain (paper eq. 3, Appendix A3).

T is written in the swing frame.  For a parked chassis the base rotation
R_B^W R_S^B is constant and orthonormal, so it drops out of |v|^2 (Lemma 1):
T, and everything derived from it, does not depend on the attitude.  Only V
sees the attitude, through the swing-frame gravity vector g^S.
"""

import sympy as sp

from .geometry import NQ, P, g_s, qd
from .kinematics import com_jacobians, com_jacobians_abs, com_positions, link_rate_selectors, w

__all__ = ["kinetic_energy", "kinetic_energy_abs", "potential_energy"]


def kinetic_energy():
    """T(q, qd) = 1/2 sum_k (m_k |J_ck qd|^2 + I_k phi_k_dot^2)."""
    T = sp.Integer(0)
    for k, (J, a) in enumerate(zip(com_jacobians(), link_rate_selectors())):
        v = J * qd
        w = (a * qd)[0]
        T += sp.Rational(1, 2) * (P[f"m{k + 1}"] * (v.T * v)[0] + P[f"I{k + 1}"] * w**2)
    return sp.expand(T)


def kinetic_energy_abs():
    """T(phi, w) = 1/2 sum_k (m_k |(dp_ck/dphi) w|^2 + I_k w_k^2), w the absolute link rates.

    The same energy as :func:`kinetic_energy` with qd replaced by w = S qd:
    each link's angular rate is one coordinate rate, so T is a quadratic form
    1/2 w^T M(phi) w whose entries couple link pairs only (see derive.terms).
    """
    T = sp.Integer(0)
    for k, J in enumerate(com_jacobians_abs()):
        v = J * w
        T += sp.Rational(1, 2) * (P[f"m{k + 1}"] * (v.T * v)[0] + P[f"I{k + 1}"] * w[k] ** 2)
    return sp.expand(T)


def potential_energy():
    """V(q; g^S) = -sum_k m_k (g^S)^T p_ck^S(q)   (eq. 3)."""
    return sp.expand(-sum((P[f"m{k + 1}"] * (g_s.T * pc)[0]
                          for k, pc in enumerate(com_positions())), sp.Integer(0)))


assert NQ == 3
