"""Chassis attitude and the gravity vector in the swing frame (paper eq. 1).

Frames (docs/MODEL.md): world W has z up and g^W = (0, 0, -g); body B has x
forward, y left, z up; the swing frame S is B turned by the swing angle psi
about z_B.  Positive pitch alpha is nose-up, positive roll beta is a
right-hand rotation about x_B, so

    R_B^W = R_y(-alpha) R_x(beta),   R_S^B = R_z(psi),
    g^S = (R_S^B)^T (R_B^W)^T g^W.

For psi = 0 the in-plane components are (-g sin alpha, -g cos alpha cos beta).
All angles are radians.  Every function accepts a single attitude or a batch
(leading axis).
"""

import math

import numpy as np

from ._validate import as_finite_array

__all__ = [
    "rotation_from_pitch_roll",
    "rotation_from_quaternion",
    "check_rotation",
    "gravity_swing_frame",
    "gravity_swing_from_pitch_roll",
]

ROTATION_TOL = 1e-9


def _rot(axis, a):
    a = np.asarray(a, dtype=float)
    c, s = np.cos(a), np.sin(a)
    z, o = np.zeros_like(a), np.ones_like(a)
    if axis == "x":
        m = [[o, z, z], [z, c, -s], [z, s, c]]
    elif axis == "y":
        m = [[c, z, s], [z, o, z], [-s, z, c]]
    else:
        m = [[c, -s, z], [s, c, z], [z, z, o]]
    return np.moveaxis(np.array(m), (0, 1), (-2, -1))


def rotation_from_pitch_roll(pitch, roll):
    """Body-to-world rotation R_B^W for nose-up ``pitch`` and right-hand ``roll`` [rad]."""
    pitch = as_finite_array("pitch", pitch)
    roll = as_finite_array("roll", roll)
    return _rot("y", -pitch) @ _rot("x", roll)


def rotation_from_quaternion(quat):
    """R_B^W from a unit quaternion (w, x, y, z), shape (4,) or (N, 4).

    The quaternion must have unit norm to 1e-9 (it is not renormalised
    silently: a non-unit quaternion usually means a bug upstream).
    """
    quat = as_finite_array("quat", quat)
    if quat.shape[-1] != 4:
        raise ValueError(f"quat: expected shape (4,) or (N, 4) as (w, x, y, z), got {quat.shape}")
    norm = np.linalg.norm(quat, axis=-1)
    if np.any(np.abs(norm - 1.0) > ROTATION_TOL):
        raise ValueError(f"quat: must have unit norm (|q| = 1 to {ROTATION_TOL:g}), got |q| = "
                         f"{np.atleast_1d(norm)[np.argmax(np.abs(np.atleast_1d(norm) - 1))]:.12g}")
    w, x, y, z = np.moveaxis(quat, -1, 0)
    m = [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
         [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
         [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]
    return np.moveaxis(np.array(m), (0, 1), (-2, -1))


def check_rotation(R, name="R_bw"):
    """Return R as a float array after checking it is a rotation (orthonormal, det +1, to 1e-9)."""
    R = as_finite_array(name, R)
    if R.shape[-2:] != (3, 3):
        raise ValueError(f"{name}: expected a 3x3 rotation matrix (or (N, 3, 3)), got shape {R.shape}")
    err = np.abs(np.swapaxes(R, -1, -2) @ R - np.eye(3)).max(axis=(-2, -1))
    det = np.linalg.det(R)
    if np.any(err > ROTATION_TOL) or np.any(np.abs(det - 1.0) > ROTATION_TOL):
        raise ValueError(f"{name}: not a rotation matrix (need R^T R = I and det R = +1 to "
                         f"{ROTATION_TOL:g}; max |R^T R - I| = {np.max(err):.3g}, "
                         f"det = {np.atleast_1d(det).flat[0]:.12g})")
    return R


def gravity_swing_frame(R_bw, swing=0.0, g=9.81):
    """Gravity in the swing frame, g^S = R_z(swing)^T (R_B^W)^T (0, 0, -g)   (eq. 1).

    Parameters
    ----------
    R_bw : array_like, shape (3, 3) or (N, 3, 3)
        Body-to-world rotation; rejected unless it is a rotation to 1e-9.
    swing : float or array_like, shape (N,)
        Swing angle about z_B [rad].
    g : float
        Gravity magnitude [m/s^2], > 0.

    Returns
    -------
    ndarray, shape (3,) or (N, 3)
    """
    R = check_rotation(R_bw)
    swing = as_finite_array("swing", swing)
    g_w = np.array([0.0, 0.0, -_gravity_magnitude(g)])
    g_b = np.swapaxes(R, -1, -2) @ g_w
    return np.einsum("...ji,...j->...i", _rot("z", swing), g_b)


def _gravity_magnitude(g):
    g = float(as_finite_array("g", g))
    if g <= 0:
        raise ValueError(f"g: gravity magnitude must be > 0 m/s^2, got {g:g}")
    return g


def _g_swing_components(sin, cos, pitch, roll, swing, g):
    """R_z(swing)^T (R_B^W)^T (0, 0, -g) for R_B^W = R_y(-pitch) R_x(roll), in closed form."""
    ca = cos(pitch)
    b0, b1, b2 = -g * sin(pitch), -g * ca * sin(roll), -g * ca * cos(roll)
    sp, cp = sin(swing), cos(swing)
    return cp * b0 + sp * b1, -sp * b0 + cp * b1, b2


def gravity_swing_from_pitch_roll(pitch, roll=0.0, swing=0.0, g=9.81):
    """g^S for a chassis at ``pitch`` (nose-up) and ``roll`` [rad]; see :func:`gravity_swing_frame`.

    Evaluated in closed form (R_y(-pitch) R_x(roll) is a rotation by construction,
    so nothing needs checking); batches broadcast over pitch, roll and swing.
    """
    if all(type(v) in (float, int, np.float64) for v in (pitch, roll, swing, g)) \
            and all(math.isfinite(v) for v in (pitch, roll, swing, g)) and g > 0:
        # scalar fast path (the gravity-only update in a control loop): math instead of numpy
        return np.array(_g_swing_components(math.sin, math.cos, pitch, roll, swing, g))
    pitch = as_finite_array("pitch", pitch)
    roll = as_finite_array("roll", roll)
    swing = as_finite_array("swing", swing)
    g = _gravity_magnitude(g)
    return np.stack(np.broadcast_arrays(*_g_swing_components(np.sin, np.cos, pitch, roll, swing, g)), axis=-1)
