"""Named representative postures: 'mid-range', 'extended', 'tucked'.

The paper gives only the mid-range posture q = (35, -50, 10) deg (Table 3
note).  For 'extended' and 'tucked' it gives numbers but no angles, so we
*search* the joint-limit grid for postures consistent with those numbers and
break the remaining freedom with the posture's name.  This is a choice of an
under-specified input, never a change of a model constant.

- tucked: boom gravity-torque change at 15 deg pitch = 31.1 % (metric
  ``boom_pct`` of :func:`slopesim.static.torque_change`) and Monte Carlo tip
  p95 = 3.65 cm (Table 5, N = 1000, seed 42); among postures meeting both to
  ``tol`` relative, the one whose tool point is closest to the boom pivot
  (the most folded).
- extended: Monte Carlo tip p95 = 2.63 cm; among postures meeting it, the one
  whose tool point is farthest from the boom pivot (the most stretched).

The tip p95 of every grid posture is evaluated with the *same* attitude-error
samples as :func:`slopesim.montecarlo.monte_carlo` (tip error depends only on
the attitude error and the tool point, link lengths being nominal).
"""

import numpy as np

from ..attitude import rotation_from_pitch_roll
from ..montecarlo import sample_priors
from ..static import torque_change
from ..trigger import posture_grid

__all__ = ["MIDRANGE_DEG", "POSTURE_NAMES", "tip_p95_cm", "find_postures", "posture"]

MIDRANGE_DEG = (35.0, -50.0, 10.0)
POSTURE_NAMES = ("midrange", "extended", "tucked")

# The paper's numbers each search uses (targets to be consistent with, not results).
SEARCH_TARGETS = {
    "tucked": {"boom_pct_15deg": 31.1, "tip_p95_cm": 3.65},
    "extended": {"tip_p95_cm": 2.63},
}


def tip_p95_cm(arm, q_grid, n=1000, seed=42, pitch_deg=10.0, chunk=2000):
    """Monte Carlo tip-error p95 [cm] for many postures, same samples for all."""
    s = sample_priors(arm, n=n, seed=seed)
    a = np.radians(pitch_deg)
    R_model = rotation_from_pitch_roll(a, 0.0)
    R_true = rotation_from_pitch_roll(a + s["d_pitch"], s["d_roll"])
    M = R_true - R_model  # (n, 3, 3): error = M t for tool point t (about the swing origin)
    tips = arm.tool_point(q_grid)
    t3 = np.stack([tips[:, 0], np.zeros(len(tips)), tips[:, 1]], axis=1)
    out = np.empty(len(t3))
    for i in range(0, len(t3), chunk):
        err = np.linalg.norm(np.einsum("kij,nj->nki", M, t3[i:i + chunk]), axis=2)
        out[i:i + chunk] = np.percentile(err, 95.0, axis=1) * 100.0
    return out


def find_postures(arm, n_grid=31, tol=0.005, seed=42):
    """Search the joint-limit grid for the 'tucked' and 'extended' postures.

    Returns
    -------
    dict name -> {"q_deg", "matched" (our values of the search targets), "candidates" (count),
    "rule"}
    """
    grid = posture_grid(arm.params, n_grid)
    tip95 = tip_p95_cm(arm, grid, seed=seed)
    boom15 = torque_change(arm, grid, 15.0)["boom_pct"]
    tips = arm.tool_point(grid)
    reach = np.hypot(tips[:, 0] - arm.params.base[0], tips[:, 1] - arm.params.base[1])
    out = {}
    for name, targets in SEARCH_TARGETS.items():
        ok = np.abs(tip95 - targets["tip_p95_cm"]) <= tol * targets["tip_p95_cm"]
        if "boom_pct_15deg" in targets:
            ok &= np.abs(boom15 - targets["boom_pct_15deg"]) <= tol * targets["boom_pct_15deg"]
        idx = np.flatnonzero(ok)
        if idx.size == 0:
            out[name] = {"q_deg": None, "candidates": 0, "rule": "no grid posture meets the targets"}
            continue
        pick = idx[np.argmin(reach[idx])] if name == "tucked" else idx[np.argmax(reach[idx])]
        out[name] = {
            "q_deg": np.degrees(grid[pick]).round(6).tolist(),
            "matched": {"tip_p95_cm": float(tip95[pick]), "boom_pct_15deg": float(boom15[pick])},
            "tool_point_m": tips[pick].tolist(),
            "reach_from_boom_pivot_m": float(reach[pick]),
            "candidates": int(idx.size),
            "candidate_reach_range_m": [float(reach[idx].min()), float(reach[idx].max())],
            "rule": ("closest tool point to the boom pivot" if name == "tucked"
                     else "farthest tool point from the boom pivot") + f" among {idx.size} grid postures "
                    f"meeting {targets} to {tol:.1%}",
        }
    out["midrange"] = {"q_deg": list(MIDRANGE_DEG), "rule": "paper, Table 3 note"}
    return out


def posture(name, found=None):
    """Posture by name [rad]; 'extended'/'tucked' need the result of :func:`find_postures`."""
    if name not in POSTURE_NAMES:
        raise ValueError(f"posture: unknown name {name!r} (valid: {', '.join(POSTURE_NAMES)})")
    if name == "midrange":
        return np.radians(MIDRANGE_DEG)
    if found is None or found.get(name, {}).get("q_deg") is None:
        raise ValueError(f"posture: {name!r} must be found first (find_postures) and was not")
    return np.radians(found[name]["q_deg"])
