"""Gravity in the swing frame from the chassis attitude (paper eq. 1).

    g^S = (R_S^B)^T (R_B^W)^T g^W,   g^W = (0, 0, -g)

Convention (docs/MODEL.md): body x forward, y left, z up.  Positive pitch
alpha is nose-up, positive roll beta is a right-hand rotation about x_B, so
R_B^W = R_y(-alpha) R_x(beta) (a right-hand rotation about +y_B would lower the
nose).  With swing 0 this gives the paper's in-plane components
(-g sin(alpha), -g cos(alpha) cos(beta)).  Swing psi is a rotation about z_B:
R_S^B = R_z(psi).
"""

import sympy as sp

__all__ = ["rot_x", "rot_y", "rot_z", "rotation_from_pitch_roll", "gravity_swing",
           "R_bw", "pitch", "roll", "swing", "g"]

R_bw = sp.Matrix(3, 3, sp.symbols("R11 R21 R31 R12 R22 R32 R13 R23 R33", real=True)).T
pitch, roll, swing, g = sp.symbols("pitch roll swing g", real=True)


def rot_x(a):
    c, s = sp.cos(a), sp.sin(a)
    return sp.Matrix([[1, 0, 0], [0, c, -s], [0, s, c]])


def rot_y(a):
    c, s = sp.cos(a), sp.sin(a)
    return sp.Matrix([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rot_z(a):
    c, s = sp.cos(a), sp.sin(a)
    return sp.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def rotation_from_pitch_roll(alpha, beta):
    """R_B^W for nose-up pitch alpha and right-hand roll beta."""
    return rot_y(-alpha) * rot_x(beta)


def gravity_swing(R, psi, gmag):
    """g^S = R_z(psi)^T R^T (0, 0, -g)."""
    return (rot_z(psi).T * R.T * sp.Matrix([0, 0, -gmag])).applyfunc(sp.expand)
