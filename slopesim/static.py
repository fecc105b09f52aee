"""Static gravity-torque analysis on a parked, pitched chassis (paper Tables 3-4, Figure 3).

All functions take an :class:`~slopesim.model.ArmModel` and postures in
radians; pitches are given in degrees where the paper tabulates degrees (the
argument names say so).  Nothing here is fitted: every number is evaluated
from the generated G(q; g^S).

One rule for postures, as everywhere in slopesim's analyses (and the CLI's
``--allow-outside-limits``): a posture outside the joint limits of
``arm.params`` is a ValueError naming the joint, unless ``check_limits=False``.
The model itself (:class:`~slopesim.ArmModel`) evaluates any finite state.
"""

import numpy as np

from ._validate import as_finite_array, as_rows, within_joint_limits
from .attitude import rotation_from_pitch_roll
from .params import LINKS

_HINT = "q is in radians; pass check_limits=False to allow it"


def _postures(arm, q, check_limits):
    rows, single = as_rows("q", q, 3)
    if check_limits:
        within_joint_limits("q", rows[0] if single else rows, arm.params.limits, LINKS, hint=_HINT)
    return rows, single

__all__ = [
    "table3",
    "gravity_vs_pitch",
    "torque_change",
    "identical_command_displacement",
]


def table3(arm, q, qd, pitches_deg=(0.0, 5.0, 10.0, 15.0), check_limits=True):
    """Paper Table 3: max |difference| of D, h and G between each pitch and level ground.

    Returns
    -------
    dict
        pitch (deg, as given) -> {"inertia_diff", "coriolis_diff", "gravity_diff"} as floats
        (max absolute entry difference, kg m^2 / N m / N m).
    """
    pitches = as_finite_array("pitches_deg", pitches_deg)
    _postures(arm, q, check_limits)
    D0, h0, G0 = arm.all_terms(q, qd, arm.gravity_vector(0.0))
    rows = {}
    for a in np.atleast_1d(pitches):
        D, h, G = arm.all_terms(q, qd, arm.gravity_vector(np.radians(a)))
        rows[float(a)] = {"inertia_diff": float(np.max(np.abs(D - D0))),
                          "coriolis_diff": float(np.max(np.abs(h - h0))),
                          "gravity_diff": float(np.max(np.abs(G - G0)))}
    return rows


def gravity_vs_pitch(arm, q, pitches_deg, check_limits=True):
    """G(q; pitch) for each pitch [deg]: array of shape (len(pitches), 3) [N m]."""
    pitches = np.atleast_1d(as_finite_array("pitches_deg", pitches_deg))
    q, single = _postures(arm, q, check_limits)
    if not single:
        raise ValueError(f"q: expected one posture, shape (3,), got {q.shape}")
    g_s = arm.gravity_vector(np.radians(pitches))
    return arm.gravity_torque(np.repeat(q, len(pitches), axis=0), g_s)


def torque_change(arm, q, pitch_deg, check_limits=True):
    """Relative gravity-torque changes between level ground and ``pitch_deg``.

    Returns a dict with the metrics used in docs/REPRODUCTION.md:
    ``boom_pct`` = (G1(0) - G1(a)) / |G1(0)| * 100 (signed: positive = reduction),
    ``norm_pct`` = ||G(a) - G(0)||_2 / ||G(0)||_2 * 100, and the torques themselves.
    Works on a batch of postures (N, 3) too.
    """
    q_rows, single = _postures(arm, q, check_limits)
    G0 = arm.gravity_torque(q_rows, arm.gravity_vector(0.0))
    Ga = arm.gravity_torque(q_rows, arm.gravity_vector(np.radians(float(pitch_deg))))
    out = {
        "G_level": G0, "G_pitched": Ga,
        "boom_pct": (G0[:, 0] - Ga[:, 0]) / np.abs(G0[:, 0]) * 100.0,
        "norm_pct": np.linalg.norm(Ga - G0, axis=1) / np.linalg.norm(G0, axis=1) * 100.0,
    }
    return {k: v[0] for k, v in out.items()} if single else out


def identical_command_displacement(arm, q, pitch_deg, pivot="swing_origin", check_limits=True):
    """World-frame shift of the tool point when the same joint command is applied on a pitched chassis.

    The tool point p^S(q) is fixed in the swing frame; on level ground its world position is
    p^S (relative to the pivot), on a chassis pitched by ``pitch_deg`` it is R_B^W p^S.  The
    displacement |R_B^W p - p| = 2 |p| sin(pitch/2) is a geometric projection, not a tracking error.

    Parameters
    ----------
    pivot : {'swing_origin', 'boom_pivot'}
        Point the chassis rotates about: the swing-frame origin (default) or the boom pivot.

    Returns
    -------
    dict with ``displacement_m``, ``dx_m``, ``dz_m`` (world frame) and ``radius_m``.
    """
    if pivot not in ("swing_origin", "boom_pivot"):
        raise ValueError(f"pivot: expected 'swing_origin' or 'boom_pivot', got {pivot!r}")
    q, single = _postures(arm, q, check_limits)
    if not single:
        raise ValueError(f"q: expected one posture, shape (3,), got {q.shape}")
    tip = np.asarray(arm.tool_point(q[0]))
    p = np.array([tip[0], 0.0, tip[1]])
    if pivot == "boom_pivot":
        p -= np.array([arm.params.base[0], 0.0, arm.params.base[1]])
    R = rotation_from_pitch_roll(np.radians(float(pitch_deg)), 0.0)
    d = R @ p - p
    return {"displacement_m": float(np.linalg.norm(d)), "dx_m": float(d[0]), "dz_m": float(d[2]),
            "radius_m": float(np.linalg.norm(p))}
