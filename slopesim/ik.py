"""Closed-form inverse kinematics of the planar boom-stick-tool chain.

Given the tool point (x, z) in the swing frame and the absolute tool angle
phi = q1 + q2 + q3, the tool pivot (wrist) is ``(x, z) - L3 (cos phi, sin phi)``
and the boom-stick pair is a two-link problem with two branches:

- ``branch='up'``: stick angle q2 <= 0, the stick pivot above the line from the
  boom pivot to the wrist (the excavator's working posture, e.g. q2 = -50 deg);
- ``branch='down'``: q2 >= 0.

q3 is wrapped into (-pi, pi].  Targets farther than L1 + L2 or nearer than
|L1 - L2| from the boom pivot are unreachable (ValueError), and so are
solutions outside the joint limits when ``check_limits`` is true.
"""

import numpy as np

from ._validate import as_finite_array, joint_limit_violation
from .params import LINKS

__all__ = ["inverse_kinematics", "forward_kinematics"]

_REACH_TOL = 1e-12
_LIMIT_TOL = 1e-12   # [rad] slack on the joint limits (rounding of the closed form)


def forward_kinematics(q, params):
    """Tool point (x, z) and orientation phi from q, in closed form (NumPy)."""
    q = as_finite_array("q", q)
    if q.shape[-1] != 3:
        raise ValueError(f"q: expected shape (3,) or (N, 3), got {q.shape}")
    phi = np.cumsum(q, axis=-1)
    L = np.asarray(params.length)
    x = params.base[0] + np.sum(L * np.cos(phi), axis=-1)
    z = params.base[1] + np.sum(L * np.sin(phi), axis=-1)
    return np.stack([x, z], axis=-1), phi[..., 2]


def inverse_kinematics(x, z, phi, params, branch="up", check_limits=True):
    """Joint angles q (rad) reaching tool point (x, z) [m] with tool angle phi [rad].

    Scalars give shape (3,); arrays of shape (N,) give (N, 3).

    Raises
    ------
    ValueError
        Non-finite input, unknown branch, unreachable target, or (with
        ``check_limits``) a solution outside the joint limits.
    """
    if branch not in ("up", "down"):
        raise ValueError(f"branch: expected 'up' (q2 <= 0) or 'down' (q2 >= 0), got {branch!r}")
    x = as_finite_array("x", x)
    z = as_finite_array("z", z)
    phi = as_finite_array("phi", phi)
    x, z, phi = np.broadcast_arrays(x, z, phi)
    L1, L2, L3 = params.length
    wx = x - L3 * np.cos(phi) - params.base[0]
    wz = z - L3 * np.sin(phi) - params.base[1]
    with np.errstate(over="ignore"):   # a far target overflows r2 to inf: unreachable, below
        r2 = wx * wx + wz * wz
    c2 = (r2 - L1 * L1 - L2 * L2) / (2.0 * L1 * L2)
    bad = np.abs(c2) > 1.0 + _REACH_TOL
    if np.any(bad):
        i = np.flatnonzero(np.atleast_1d(bad))[0]
        r = np.sqrt(np.atleast_1d(r2)[i])
        raise ValueError(f"target unreachable: the tool pivot is {r:.6g} m from the boom pivot, "
                         f"reachable range is [{abs(L1 - L2):.6g}, {L1 + L2:.6g}] m"
                         + (f" (sample {i})" if np.ndim(bad) else ""))
    c2 = np.clip(c2, -1.0, 1.0)
    s2 = np.sqrt(1.0 - c2 * c2)
    if branch == "up":
        s2 = -s2
    q2 = np.arctan2(s2, c2)
    q1 = np.arctan2(wz, wx) - np.arctan2(L2 * s2, L1 + L2 * c2)
    q1 = np.angle(np.exp(1j * q1))
    q3 = np.angle(np.exp(1j * (phi - q1 - q2)))
    q = np.stack([q1, q2, q3], axis=-1)
    if check_limits:
        lim = params.limits_array
        bad = joint_limit_violation(q, lim, tol=_LIMIT_TOL)
        if bad is not None:
            *sample, j = bad
            raise ValueError(
                f"IK solution outside the joint limits: {LINKS[j]} = {np.degrees(q[bad]):.4f} deg, "
                f"limits [{np.degrees(lim[j, 0]):g}, {np.degrees(lim[j, 1]):g}] deg"
                + (f" (sample {', '.join(map(str, sample))})" if sample else "") + f"; branch={branch!r}")
    return q
