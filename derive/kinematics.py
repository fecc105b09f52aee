"""Forward kinematics of the planar chain in the swing frame.

Swing frame S: x forward, y left, z up; the arm moves in the x-z plane.
Joint angles are relative; the absolute angle of link k is
``phi_k = q_1 + ... + q_k``, measured from +x toward +z, i.e. ``phi = S q``
with S the lower-triangular matrix of ones (:func:`link_rate_matrix`); the
absolute link rates are ``w = S qd``.  Joint 1 (boom pivot)
sits at ``(bx, 0, bz)``; joint k+1 is ``L_k`` further along link k; the CoM of
link k is ``c_k`` along it and ``cn_k`` along its in-plane normal
(:func:`link_normal`: +z_S when the link points along +x_S, a bent boom);
the tool point is the far end of link 3.
"""

import sympy as sp

from .geometry import NQ, P, S, C
from .trig import diff_phi, diff_q

__all__ = [
    "link_direction",
    "link_normal",
    "joint_positions",
    "com_positions",
    "com_jacobians",
    "tool_point",
    "tool_jacobian",
    "tool_orientation",
    "link_rate_selectors",
    "link_rate_matrix",
    "w",
    "com_jacobians_abs",
]

# Absolute link rates w_k = d(phi_k)/dt = qd_1 + ... + qd_k: the generalised
# velocities of the chain in absolute link coordinates (see derive.terms).
w = sp.Matrix(sp.symbols("w1:4", real=True))


def link_direction(k):
    """Unit vector along link k (0-based) in the swing frame, as a 3-vector."""
    return sp.Matrix([C[k], 0, S[k]])


def link_normal(k):
    """Unit in-plane normal of link k, d(link_direction)/d(phi_k): +z_S for a link along +x_S."""
    return sp.Matrix([-S[k], 0, C[k]])


def joint_positions():
    """Positions of joints 1..3 and of the tool point (list of four 3-vectors)."""
    base = sp.Matrix([P["bx"], 0, P["bz"]])
    points = [base]
    for k in range(NQ):
        points.append(points[-1] + P[f"L{k + 1}"] * link_direction(k))
    return points


def com_positions():
    """CoM position p_ck^S of each link (list of three 3-vectors)."""
    joints = joint_positions()
    return [joints[k] + P[f"c{k + 1}"] * link_direction(k) + P[f"cn{k + 1}"] * link_normal(k)
            for k in range(NQ)]


def _jacobian(point):
    return sp.Matrix.hstack(*[point.applyfunc(lambda e, i=i: diff_q(e, i)) for i in range(NQ)])


def _jacobian_abs(point):
    return sp.Matrix.hstack(*[point.applyfunc(lambda e, k=k: diff_phi(e, k)) for k in range(NQ)])


def com_jacobians_abs():
    """d p_ck / d phi, the CoM Jacobians in absolute link angles (v_ck = J w)."""
    return [_jacobian_abs(pc) for pc in com_positions()]


def com_jacobians():
    """Translational Jacobians J_ck = d p_ck / dq (list of three 3x3 matrices)."""
    return [_jacobian(pc) for pc in com_positions()]


def tool_point():
    """Tool point (x, z) in the swing frame."""
    tip = joint_positions()[-1]
    return sp.Matrix([tip[0], tip[2]])


def tool_jacobian():
    """d(x, z)_tool / dq, a 2x3 matrix."""
    tip = joint_positions()[-1]
    jac = _jacobian(tip)
    return sp.Matrix.vstack(jac[0, :], jac[2, :])


def tool_orientation(qvec):
    """Absolute tool angle phi_3 = q1 + q2 + q3 (in terms of the joint symbols)."""
    return sum(qvec)


def link_rate_selectors():
    """Rows a_k with phi_k_dot = a_k . qd (link angular rate about the plane normal)."""
    return [sp.Matrix([[1 if i <= k else 0 for i in range(NQ)]]) for k in range(NQ)]


def link_rate_matrix():
    """S with phi = S q and w = S qd: the rows of :func:`link_rate_selectors` (lower-triangular ones)."""
    return sp.Matrix.vstack(*link_rate_selectors())
