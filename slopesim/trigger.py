"""Gravity-torque sensitivity trigger (paper eqs. 7-8).

    rho_i(alpha) = max_{q in Q} |G_i(q; alpha) - G_i(q; 0)| / max_{q in Q} |G_i(q; 0)|

over an admissible posture grid Q spanning the joint limits.  The trigger of
joint i is the first pitch at which rho_i reaches a threshold (0.10 in the
paper), located by bracketing on a coarse pitch scan and then Brent's method
(``scipy.optimize.brentq``), not by stepping.
"""

import numpy as np
from scipy.optimize import brentq

from .params import LINKS

__all__ = ["MAX_GRID_POINTS", "posture_grid", "sensitivity_ratio", "trigger_pitch", "trigger_vs_resolution"]


#: Largest posture grid, points per joint: 161^3 = 4.2e6 postures keep the trigger's work arrays
#: (five (n^3, 3) float64 arrays) near 0.5 GB; finer grids change the trigger by < 0.01 deg.
MAX_GRID_POINTS = 161


def posture_grid(params, n):
    """Full-factorial grid of ``n`` points per joint across the joint limits: shape (n^3, 3) [rad].

    ``n`` is an integer in [2, :data:`MAX_GRID_POINTS`] (memory bound).
    """
    if not isinstance(n, (int, np.integer)) or isinstance(n, bool) or n < 2:
        raise ValueError(f"n: grid points per joint must be an integer >= 2, got {n!r}")
    if n > MAX_GRID_POINTS:
        raise ValueError(f"n: grid points per joint must be at most {MAX_GRID_POINTS} "
                         f"({MAX_GRID_POINTS ** 3:.2g} postures, ~0.5 GB of work arrays), got {n}")
    lim = params.limits_array
    axes = [np.linspace(lo, hi, int(n)) for lo, hi in lim]
    return np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)


class _Rho:
    """rho_i(alpha) on a fixed posture grid.

    G is linear in g^S (a tested identity), so G(q; alpha) = g_x(alpha) G(q; e_x)
    + g_z(alpha) G(q; e_z): two batched evaluations serve every pitch exactly.
    """

    def __init__(self, arm, grid):
        self.arm, self.grid = arm, grid
        self.Gx = arm.gravity_torque(grid, [1.0, 0.0, 0.0])
        self.Gz = arm.gravity_torque(grid, [0.0, 0.0, 1.0])
        self.G0 = self._G(0.0)
        self.denom = np.max(np.abs(self.G0), axis=0)

    def _G(self, pitch_deg):
        gx, _, gz = self.arm.gravity_vector(np.radians(pitch_deg))
        return gx * self.Gx + gz * self.Gz

    def __call__(self, pitch_deg):
        return np.max(np.abs(self._G(pitch_deg) - self.G0), axis=0) / self.denom


def sensitivity_ratio(arm, pitches_deg, n=33, grid=None):
    """rho_i at each pitch [deg]: array (len(pitches), 3)."""
    rho = _Rho(arm, posture_grid(arm.params, n) if grid is None else grid)
    return np.array([rho(a) for a in np.atleast_1d(pitches_deg)])


def trigger_pitch(arm, threshold=0.10, n=33, max_pitch_deg=45.0, grid=None):
    """First pitch [deg] at which rho_i reaches ``threshold``, per joint (dict link -> deg).

    rho_i is scanned on a 0.5 deg grid up to ``max_pitch_deg`` to find the first
    bracketing interval, then refined with Brent's method to 1e-10 deg.
    A joint whose rho stays below the threshold up to ``max_pitch_deg`` gets
    ``None`` (no trigger in that range).
    """
    if not (np.isfinite(threshold) and threshold > 0):
        raise ValueError(f"threshold: must be a positive number, got {threshold!r}")
    if not (np.isfinite(max_pitch_deg) and 0 < max_pitch_deg <= 90):
        raise ValueError(f"max_pitch_deg: must be in (0, 90], got {max_pitch_deg!r}")
    rho = _Rho(arm, posture_grid(arm.params, n) if grid is None else grid)
    scan = np.arange(0.0, max_pitch_deg + 1e-9, 0.5)
    values = np.array([rho(a) for a in scan])
    out = {}
    for i, link in enumerate(LINKS):
        above = np.flatnonzero(values[:, i] >= threshold)
        if above.size == 0:
            out[link] = None
            continue
        k = above[0]
        out[link] = float(brentq(lambda a: rho(a)[i] - threshold, scan[k - 1], scan[k], xtol=1e-10))
    return out


def trigger_vs_resolution(arm, resolutions=(5, 9, 17, 33, 65), threshold=0.10):
    """Trigger pitch per joint for each grid resolution (points per joint): dict n -> dict."""
    return {int(n): trigger_pitch(arm, threshold=threshold, n=int(n)) for n in resolutions}
