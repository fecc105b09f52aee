"""Experiment design and simulated measurements (``slopesim excite``, ``slopesim simulate-measurements``).

Design (``slopesim excite``)
----------------------------
*Static holds* (:func:`design_holds`): N postures, within the joint limits less a margin, that
minimise the condition number of the stacked gravity regressor ``Y_G`` (3 N M x 6 for N holds at
M slope attitudes).  Every column of ``Y_G`` has the same unit (torque per first moment, m/s^2),
so the plain 2-norm condition number is used; it is what static data can identify (the 6 gravity
base parameters, :data:`slopesim.regressor.GRAVITY_BASE_NAMES`).  Optimiser: L-BFGS-B on
log cond from several seeded random starts (box bounds = the margin-reduced limits).  Baseline:
the first random start (holds drawn uniformly in the same box with the same seed).

*Slow sweep* (:func:`design_sweep`): a finite Fourier series per joint (Swevers et al. 1997)::

    q_i(t) = q0_i + sum_k  a_ik/(w_f k) sin(w_f k t) - b_ik/(w_f k) cos(w_f k t),   w_f = 2 pi / period
    qd_i   =        sum_k  a_ik cos(w_f k t) + b_ik sin(w_f k t)
    qdd_i  =        sum_k -a_ik w_f k sin(w_f k t) + b_ik w_f k cos(w_f k t)

periodic, starting (and ending) at rest: ``qd(0) = sum_k a_ik = 0`` and ``qdd(0) = sum_k
b_ik w_f k = 0`` (equality constraints), so a real arm can enter it from a hold.  It minimises
the condition number of the *column-scaled* stacked base regressor ``Y_b`` (9 columns,
:data:`slopesim.regressor.BASE_NAMES`) over a time grid and the slope attitudes, with the joint
position (limits less the margin), velocity and acceleration limits as linear inequality
constraints on a coarse grid (20 points per period of the highest harmonic, 1 % inside the
limits), by SLSQP (scipy.optimize, gradients by batched central differences) from a seeded
random start.

Why column-scaled: the columns of ``Y_b`` have different units (the first moments MXR, MZR see
m/s^2, about g; the inertias YYR see rad/s^2, at most ``--qdd-max``).  The unscaled condition
number is then dominated by that unit ratio (expressing inertias in kg cm^2 instead of kg m^2
would change it by orders of magnitude).  Scaling every column to unit norm makes the criterion
independent of the parameters' units and measures what a design can change: the collinearity of
the columns (within a factor sqrt(9) of the best diagonal scaling, van der Sluis).  Both numbers
are reported.  The price: a column-scaled condition number is blind to how *strongly* a column
is excited relative to the torque noise, so the optimum need not use the full acceleration
budget.  After the optimisation the limits are verified on a fine uniform grid (at least 100 Hz
and 50 points per period of the highest harmonic), each extreme inflated by the most a degree-K
trigonometric polynomial can peak between grid points (Bernstein's inequality), and the
amplitudes are scaled down about ``q0`` until they hold: the limits then hold for every t, not
only on a grid.

Baselines: the random start (same seed, scaled to be feasible) and a single sine per joint
(all joints in phase at the fundamental, the largest amplitude the limits allow).

Simulated measurements (``slopesim simulate-measurements``)
-----------------------------------------------------------
:func:`simulate_measurements` builds one record: the static holds (each its own ``segment``,
constant q, at every slope attitude in turn), then the sweep (one ``segment`` per attitude,
``periods`` periods), segments separated by a time gap of ``gap_s``.  True torque = inverse
dynamics of the true parameters at the true attitude (qd, qdd analytic).  Errors:

* torque: Gaussian, independent per sample and joint, sd_j = sqrt((pct/100 * RMS_j)^2 + abs^2),
  RMS_j the RMS of joint j's true torque over the whole record;
* encoder: the logged q is rounded to a multiple of the resolution (2 pi / 2^bits, or given);
* attitude: the logged pitch and roll = true + Gaussian error of sd ``attitude_sd_deg``, drawn
  once for the whole record (``attitude_error='dataset'``, default: a mounted IMU's bias and
  misalignment, common to one log; ``slopesim identify`` assumes the same by default), once per
  segment (``'segment'``) or independently per sample (``'sample'``).

The record's size is checked before anything is allocated: at most
:data:`slopesim.measurements.MAX_TOTAL_SAMPLES` samples (what ``slopesim identify`` accepts),
and a written CSV at most :data:`slopesim.measurements.MAX_CSV_BYTES`.  The CSV starts with
``#`` comment lines (skipped by the measurement reader) recording the slopesim version, the
seed, the true-parameter file and its SHA-256, the noise model and the design's files.

Everything is deterministic given ``seed`` (one ``numpy.random.default_rng(seed)`` stream).
"""

import argparse
import hashlib
import io
import os
import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import measurements as _meas
from ._validate import integer_in_range, number_in_range, range_text

__all__ = [
    "add_parsers", "design_holds", "design_sweep", "HoldDesign", "SweepDesign", "FourierTrajectory",
    "TabulatedTrajectory", "ExperimentDesign", "load_design", "write_design",
    "simulate_measurements", "write_measurements_csv", "gravity_condition", "base_condition",
    "MEASUREMENT_COLUMNS", "DEFAULTS",
]

#: Defaults of the design and of the simulation (also the CLI defaults).
DEFAULTS = {
    "holds": 8, "harmonics": 5, "period_s": 20.0, "qd_max_rad_s": 0.3, "qdd_max_rad_s2": 0.5,
    "margin_deg": 5.0, "hold_s": 2.0, "seed": 0, "hold_starts": 4, "max_iter": 200,
    "rate_hz": 100.0, "torque_noise_pct": 1.0, "torque_noise_abs_Nm": 0.0, "encoder_bits": 16,
    "attitude_sd_deg": 0.1, "attitude_error": "dataset", "periods": 1, "gap_s": 1.0,
}
#: How the simulated attitude error is drawn: once for the whole record (an IMU's bias and
#: misalignment, common to a log), once per segment, or independently per sample.
ATTITUDE_ERRORS = ("dataset", "segment", "sample")
#: Duration of a hold [s]: --hold-s, design_holds' hold_s and a design's holds.csv.
HOLD_S_RANGE = (0.01, 3600.0)
#: Joint speed and acceleration limits of a design: (0, max].
QD_MAX_LIMIT = 10.0
QDD_MAX_LIMIT = 100.0
#: Largest |pitch|, |roll| accepted [deg].
MAX_ATTITUDE_DEG = 60.0

MEASUREMENT_COLUMNS = ("t_s", "q1_rad", "q2_rad", "q3_rad", "tau1_Nm", "tau2_Nm", "tau3_Nm",
                       "pitch_rad", "roll_rad")
DERIVATIVE_COLUMNS = ("qd1_rad_s", "qd2_rad_s", "qd3_rad_s", "qdd1_rad_s2", "qdd2_rad_s2", "qdd3_rad_s2")
TRAJECTORY_COLUMNS = ("t_s", "q1_rad", "q2_rad", "q3_rad") + DERIVATIVE_COLUMNS
HOLDS_COLUMNS = ("hold", "q1_deg", "q2_deg", "q3_deg", "hold_s")


# ----------------------------------------------------------------------------- helpers
def _arm(params):
    from .model import ArmModel
    return params if isinstance(params, ArmModel) else ArmModel(params)


def _positive(name, value, lo=0.0, hi=math.inf, lo_open=True, unit=""):
    return number_in_range(name, value, lo, hi, lo_open=lo_open, unit=unit)


def _int(name, value, lo, hi):
    return integer_in_range(name, value, lo, hi)


def _per_joint(name, value, lo, hi, unit):
    arr = np.atleast_1d(np.asarray(value, dtype=float))
    if arr.shape == (1,):
        arr = np.repeat(arr, 3)
    if arr.shape != (3,) or not np.all(np.isfinite(arr)) or np.any(arr <= lo) or np.any(arr > hi):
        raise ValueError(f"{name}: expected one value or three (boom, stick, tool), each in "
                         f"{range_text(lo, hi, lo_open=True)} {unit}, got {value!r}")
    return arr


def _attitudes(pitch_deg, roll_deg, name_pitch="pitch_deg", name_roll="roll_deg"):
    """(M, 2) array of (pitch, roll) [rad] from lists in degrees (roll broadcast from one value)."""
    p = np.atleast_1d(np.asarray(pitch_deg if pitch_deg is not None else 0.0, dtype=float))
    r = np.atleast_1d(np.asarray(roll_deg if roll_deg is not None else 0.0, dtype=float))
    if p.ndim != 1 or r.ndim != 1 or p.size == 0 or r.size == 0:
        raise ValueError(f"{name_pitch}/{name_roll}: expected lists of angles in degrees")
    if r.size == 1 and p.size > 1:
        r = np.repeat(r, p.size)
    if p.size == 1 and r.size > 1:
        p = np.repeat(p, r.size)
    if p.size != r.size:
        raise ValueError(f"{name_roll}: expected one value or one per {name_pitch} ({p.size}), got {r.size}")
    for name, v in ((name_pitch, p), (name_roll, r)):
        if not np.all(np.isfinite(v)) or np.any(np.abs(v) > MAX_ATTITUDE_DEG):
            raise ValueError(f"{name}: every angle must be in [-{MAX_ATTITUDE_DEG:g}, {MAX_ATTITUDE_DEG:g}] deg, "
                             f"got {v.tolist()}")
    return np.radians(np.column_stack([p, r]))


def _gravity_vectors(arm, attitudes):
    att = np.asarray(attitudes, dtype=float).reshape(-1, 2)
    return np.atleast_2d(arm.gravity_vector(att[:, 0], att[:, 1]))


def _cond(Y, scaled):
    Y = np.asarray(Y, dtype=float)
    if scaled:
        norms = np.linalg.norm(Y, axis=0)
        if not np.all(norms > 0):
            return math.inf
        Y = Y / norms
    s = np.linalg.svd(Y, compute_uv=False)
    return float(s[0] / s[-1]) if s[-1] > 0 else math.inf


def gravity_condition(arm, q, attitudes, scaled=False):
    """Condition number of the stacked gravity regressor Y_G over postures ``q`` (N, 3) [rad] and
    slope attitudes (M, 2) (pitch, roll) [rad]."""
    arm = _arm(arm)
    q = np.asarray(q, dtype=float).reshape(-1, 3)
    Y = [arm.gravity_regressor(q, g).reshape(-1, 6) for g in _gravity_vectors(arm, attitudes)]
    return _cond(np.vstack(Y), scaled)


def base_condition(arm, q, qd, qdd, attitudes, scaled=True):
    """Condition number of the stacked base regressor Y_b over samples (N, 3) and attitudes."""
    arm = _arm(arm)
    Y = [arm.base_regressor(q, qd, qdd, g).reshape(-1, 9) for g in _gravity_vectors(arm, attitudes)]
    return _cond(np.vstack(Y), scaled)


def _batched_log_cond(Y, scaled):
    """log of the 2-norm condition number of each matrix of a batch Y (B, rows, cols); 1e3 if singular."""
    if scaled:
        norms = np.linalg.norm(Y, axis=1, keepdims=True)
        with np.errstate(invalid="ignore", divide="ignore"):
            Y = Y / norms
    out = np.full(Y.shape[0], 1e3)
    ok = np.all(np.isfinite(Y), axis=(1, 2))
    if ok.any():
        s = np.linalg.svd(Y[ok], compute_uv=False)
        with np.errstate(divide="ignore"):
            out[ok] = np.where(s[:, -1] > 0, np.log(s[:, 0]) - np.log(np.maximum(s[:, -1], 1e-300)), 1e3)
    return np.minimum(out, 1e3)


def _fd_gradient(batch_fun, x, rel=1e-6):
    """Central-difference gradient of a scalar function evaluated on a batch of points at once."""
    h = rel * np.maximum(1.0, np.abs(x))
    P = np.vstack([x + np.diag(h), x - np.diag(h)])
    f = batch_fun(P)
    n = len(x)
    return (f[:n] - f[n:]) / (2 * h)


# ----------------------------------------------------------------------------- holds
@dataclass
class HoldDesign:
    """Static-hold postures and their conditioning.

    Attributes: ``q`` (N, 3) [rad]; ``hold_s`` [s]; ``attitudes`` (M, 2) (pitch, roll) [rad];
    ``cond`` (of Y_G stacked over holds and attitudes, unscaled) and ``cond_scaled``;
    ``baseline_q``, ``baseline_cond`` (random holds with the same seed); ``margin`` [rad];
    ``seed``.
    """

    q: np.ndarray
    hold_s: float
    attitudes: np.ndarray
    cond: float
    cond_scaled: float
    baseline_q: np.ndarray
    baseline_cond: float
    margin: float
    seed: int

    def summary(self):
        return {"holds": int(self.q.shape[0]), "hold_s": self.hold_s, "cond_Y_G": self.cond,
                "cond_Y_G_column_scaled": self.cond_scaled, "baseline": "random holds, same seed",
                "baseline_cond_Y_G": self.baseline_cond, "margin_deg": math.degrees(self.margin),
                "q_deg": np.degrees(self.q).tolist(), "seed": self.seed}


def _box(arm, margin, name="margin_deg"):
    lim = arm.params.limits_array
    lo, hi = lim[:, 0] + margin, lim[:, 1] - margin
    if np.any(hi - lo <= 0):
        k = int(np.argmax(hi - lo <= 0))
        raise ValueError(f"{name}: {math.degrees(margin):g} deg leaves no range of joint {k + 1} "
                         f"(limits {np.degrees(lim[k]).round(3).tolist()} deg); must be in "
                         f"[0, {np.degrees(np.min(lim[:, 1] - lim[:, 0]) / 2):.3g}) deg")
    return lo, hi


def design_holds(params=None, n_holds=DEFAULTS["holds"], pitch_deg=0.0, roll_deg=0.0,
                 margin_deg=DEFAULTS["margin_deg"], hold_s=DEFAULTS["hold_s"], seed=DEFAULTS["seed"],
                 starts=DEFAULTS["hold_starts"], max_iter=DEFAULTS["max_iter"]):
    """N static-hold postures minimising cond(Y_G) stacked over the holds and the slope attitudes.

    ``params``: ArmParams, TOML path, ArmModel or None (E20).  ``pitch_deg``/``roll_deg``: one
    angle or a list [deg] (roll broadcast).  Returns a :class:`HoldDesign`.
    """
    from scipy.optimize import minimize
    arm = _arm(params)
    n_holds = _int("holds", n_holds, 2, 200)
    starts = _int("starts", starts, 1, 100)
    max_iter = _int("max_iter", max_iter, 1, 100_000)
    seed = _int("seed", seed, 0, 2**63 - 1)
    hold_s = _positive("hold_s", hold_s, *HOLD_S_RANGE, lo_open=False, unit="s")
    margin = math.radians(_positive("margin_deg", margin_deg, 0.0, 90.0, lo_open=False, unit="deg"))
    attitudes = _attitudes(pitch_deg, roll_deg)
    lo, hi = _box(arm, margin)
    gs = _gravity_vectors(arm, attitudes)

    def log_conds(X):
        """log cond(Y_G) of a batch of designs X (B, 3N), in one regressor call."""
        B = X.shape[0]
        q = X.reshape(-1, 3)
        Y = np.concatenate([arm.gravity_regressor(q, g).reshape(B, -1, 6) for g in gs], axis=1)
        return _batched_log_cond(Y, scaled=False)

    def objective(x):
        return float(log_conds(x[None, :])[0])

    def gradient(x):
        return _fd_gradient(log_conds, x)

    rng = np.random.default_rng(seed)
    bounds = list(zip(np.tile(lo, n_holds), np.tile(hi, n_holds)))
    best, baseline = None, None
    for s in range(starts):
        x0 = rng.uniform(lo, hi, size=(n_holds, 3)).ravel()
        if baseline is None:
            baseline = x0.reshape(-1, 3).copy()
        res = minimize(objective, x0, jac=gradient, method="L-BFGS-B", bounds=bounds, options={"maxiter": max_iter})
        x = np.clip(res.x, np.tile(lo, n_holds), np.tile(hi, n_holds))
        f = objective(x)
        if best is None or f < best[0]:
            best = (f, x)
    q = best[1].reshape(-1, 3)
    return HoldDesign(q=q, hold_s=hold_s, attitudes=attitudes, cond=gravity_condition(arm, q, attitudes),
                      cond_scaled=gravity_condition(arm, q, attitudes, scaled=True), baseline_q=baseline,
                      baseline_cond=gravity_condition(arm, baseline, attitudes), margin=margin, seed=seed)


# ----------------------------------------------------------------------------- trajectories
@dataclass
class FourierTrajectory:
    """q_i(t) = q0_i + sum_k a_ik/(w k) sin(w k t) - b_ik/(w k) cos(w k t), w = 2 pi / period."""

    q0: np.ndarray   # (3,)
    a: np.ndarray    # (3, K)
    b: np.ndarray    # (3, K)
    period: float

    @property
    def harmonics(self):
        return int(self.a.shape[1])

    @property
    def duration(self):
        return self.period

    def evaluate(self, t):
        """(q, qd, qdd), each (len(t), 3), analytic."""
        t = np.asarray(t, dtype=float).reshape(-1)
        w = 2.0 * math.pi / self.period
        k = np.arange(1, self.harmonics + 1)
        wk = w * k
        arg = np.outer(t, wk)
        s, c = np.sin(arg), np.cos(arg)
        q = self.q0 + (s / wk) @ self.a.T - (c / wk) @ self.b.T
        qd = c @ self.a.T + s @ self.b.T
        qdd = -(s * wk) @ self.a.T + (c * wk) @ self.b.T
        return q, qd, qdd

    def to_dict(self):
        return {"q0_rad": self.q0.tolist(), "a_rad_s": self.a.tolist(), "b_rad_s": self.b.tolist(),
                "period_s": self.period, "harmonics": self.harmonics}

    @classmethod
    def from_dict(cls, d, name="trajectory"):
        try:
            q0 = np.asarray(d["q0_rad"], dtype=float)
            a = np.asarray(d["a_rad_s"], dtype=float)
            b = np.asarray(d["b_rad_s"], dtype=float)
            period = float(d["period_s"])
        except (KeyError, TypeError, ValueError) as exc:
            raise ValueError(f"{name}: not a Fourier trajectory (q0_rad, a_rad_s, b_rad_s, period_s): {exc}") from None
        if q0.shape != (3,) or a.ndim != 2 or a.shape[0] != 3 or b.shape != a.shape or a.shape[1] < 1 \
                or not (np.all(np.isfinite(q0)) and np.all(np.isfinite(a)) and np.all(np.isfinite(b))) \
                or not (math.isfinite(period) and period > 0):
            raise ValueError(f"{name}: bad Fourier trajectory (q0 needs 3 values, a and b 3 x K finite "
                             f"values, period_s > 0)")
        return cls(q0, a, b, period)


@dataclass
class TabulatedTrajectory:
    """A trajectory given as samples (a user CSV): used at its own sample times."""

    t: np.ndarray     # (N,)
    q: np.ndarray     # (N, 3)
    qd: np.ndarray    # (N, 3)
    qdd: np.ndarray   # (N, 3)
    source: str = ""
    derivatives: str = "columns"

    @property
    def duration(self):
        return float(self.t[-1] - self.t[0])


@dataclass
class SweepDesign:
    """A designed slow sweep: the :class:`FourierTrajectory` and its conditioning.

    ``cond`` is of the column-scaled stacked Y_b on the evaluation grid (``rate_hz``),
    ``cond_unscaled`` the plain one; ``baselines`` maps a name to ``{"trajectory", "cond",
    "cond_unscaled"}``; ``limits`` the position box used [rad] (joint limits less the margin).
    """

    trajectory: FourierTrajectory
    qd_max: np.ndarray
    qdd_max: np.ndarray
    limits: np.ndarray
    margin: float
    attitudes: np.ndarray
    cond: float
    cond_unscaled: float
    cond_optimisation_grid: float
    baselines: dict
    rate_hz: float
    seed: int
    optimiser: dict = field(default_factory=dict)

    def sample(self, rate_hz=None):
        """(t, q, qd, qdd) over one period at ``rate_hz`` (default the design's)."""
        rate = self.rate_hz if rate_hz is None else rate_hz
        t = np.arange(int(round(self.trajectory.period * rate)) + 1) / rate
        return (t, *self.trajectory.evaluate(t))

    def summary(self):
        return {"cond_Y_b_column_scaled": self.cond, "cond_Y_b_unscaled": self.cond_unscaled,
                "cond_Y_b_column_scaled_optimisation_grid": self.cond_optimisation_grid,
                "baselines": {k: {"cond_Y_b_column_scaled": v["cond"], "cond_Y_b_unscaled": v["cond_unscaled"]}
                              for k, v in self.baselines.items()}}


def _fourier_basis(t, period, K):
    w = 2.0 * math.pi / period
    wk = w * np.arange(1, K + 1)
    arg = np.outer(t, wk)
    s, c = np.sin(arg), np.cos(arg)
    # per joint: q = q0 + Ps a + Pc b; qd = Vs a + Vc b; qdd = As a + Ac b
    return (s / wk, -c / wk), (c, s), (-s * wk, c * wk)


def _unpack(x, K):
    return x[:3], x[3:3 + 3 * K].reshape(3, K), x[3 + 3 * K:].reshape(3, K)


def _linear_maps(t, period, K):
    """Matrices M_q, M_qd, M_qdd with value = M x + const for x = (q0, a, b); rows (sample, joint)."""
    (Ps, Pc), (Vs, Vc), (As, Ac) = _fourier_basis(t, period, K)
    n = len(t)
    nx = 3 + 6 * K
    maps = []
    for (S, C), with_q0 in (((Ps, Pc), True), ((Vs, Vc), False), ((As, Ac), False)):
        M = np.zeros((n, 3, nx))
        for j in range(3):
            if with_q0:
                M[:, j, j] = 1.0
            M[:, j, 3 + j * K:3 + (j + 1) * K] = S
            M[:, j, 3 + 3 * K + j * K:3 + 3 * K + (j + 1) * K] = C
        maps.append(M.reshape(n * 3, nx))
    return maps


def _feasible_scale(traj, lo, hi, qd_max, qdd_max, t, rigorous=False):
    """Largest s <= 1 such that q0 + s (q - q0), s qd, s qdd respect the limits on grid t.

    ``rigorous``: ``t`` is a uniform grid over the period and the limits must hold between its
    points too.  Each of q - q0, qd, qdd is a trigonometric polynomial of degree K, so (Bernstein)
    |f''| <= (K w)^2 sup|f| and, at a true extreme, f' = 0: the grid misses it by at most
    delta sup|f| with delta = (K w dt)^2 / 8.  The extremes are inflated by that much.
    """
    q, qd, qdd = traj.evaluate(t)
    dev = q - traj.q0
    delta = 0.0
    if rigorous:
        dt = float(np.max(np.diff(t)))
        delta = (traj.harmonics * 2.0 * math.pi / traj.period * dt) ** 2 / 8.0
        if delta >= 0.5:
            raise ValueError(f"rate_hz: the grid is too coarse for {traj.harmonics} harmonics")

    def inflate(f):   # per joint: delta * (an upper bound of sup|f|)
        return delta / (1.0 - delta) * np.abs(f).max(axis=0)

    s = 1.0
    up, dn = dev.max(axis=0) + inflate(dev), dev.min(axis=0) - inflate(dev)
    vmax, amax = np.abs(qd).max(axis=0) + inflate(qd), np.abs(qdd).max(axis=0) + inflate(qdd)
    for j in range(3):
        if up[j] > 0:
            s = min(s, (hi[j] - traj.q0[j]) / up[j])
        if dn[j] < 0:
            s = min(s, (lo[j] - traj.q0[j]) / dn[j])
        if vmax[j] > 0:
            s = min(s, qd_max[j] / vmax[j])
        if amax[j] > 0:
            s = min(s, qdd_max[j] / amax[j])
    return max(s, 0.0)


def _scaled(traj, s):
    return FourierTrajectory(traj.q0.copy(), traj.a * s, traj.b * s, traj.period)


def design_sweep(params=None, harmonics=DEFAULTS["harmonics"], period_s=DEFAULTS["period_s"],
                 qd_max=DEFAULTS["qd_max_rad_s"], qdd_max=DEFAULTS["qdd_max_rad_s2"], pitch_deg=0.0,
                 roll_deg=0.0, margin_deg=DEFAULTS["margin_deg"], seed=DEFAULTS["seed"],
                 max_iter=DEFAULTS["max_iter"], rate_hz=DEFAULTS["rate_hz"], grid=None):
    """A periodic Fourier sweep, starting at rest, minimising cond of the column-scaled stacked Y_b.

    ``qd_max`` [rad/s], ``qdd_max`` [rad/s^2]: one value or one per joint.  ``grid``: points per
    period of the optimisation grid (default 20 per period of the highest harmonic, at least 100).
    The limits are verified, and the amplitudes scaled down if needed, on the ``rate_hz`` grid.
    Returns a :class:`SweepDesign`.
    """
    from scipy.optimize import minimize
    arm = _arm(params)
    K = _int("harmonics", harmonics, 2, 20)
    period = _positive("period_s", period_s, 1.0, 600.0, unit="s")
    qd_max = _per_joint("qd_max", qd_max, 0.0, QD_MAX_LIMIT, "rad/s")
    qdd_max = _per_joint("qdd_max", qdd_max, 0.0, QDD_MAX_LIMIT, "rad/s^2")
    seed = _int("seed", seed, 0, 2**63 - 1)
    max_iter = _int("max_iter", max_iter, 1, 100_000)
    rate_hz = _positive("rate_hz", rate_hz, 0.0, 10_000.0, unit="Hz")
    margin = math.radians(_positive("margin_deg", margin_deg, 0.0, 90.0, lo_open=False, unit="deg"))
    attitudes = _attitudes(pitch_deg, roll_deg)
    lo, hi = _box(arm, margin)
    nt = max(100, 20 * K) if grid is None else _int("grid", grid, 10, 100_000)
    t_opt = np.arange(nt) * (period / nt)
    t_eval = np.arange(int(round(period * rate_hz)) + 1) / rate_hz    # reported conditioning
    t_fine = np.linspace(0.0, period, max(int(round(period * rate_hz)), 50 * K) + 1)   # limits
    gs = _gravity_vectors(arm, attitudes)
    Mq, Mv, Ma = _linear_maps(t_opt, period, K)
    MTs = [np.ascontiguousarray(M.T) for M in (Mq, Mv, Ma)]
    nx = 3 + 6 * K
    tight = 0.99   # a little inside the limits on the coarse grid: peaks between its points

    def traj_of(x):
        q0, a, b = _unpack(x, K)
        return FourierTrajectory(q0.copy(), a.copy(), b.copy(), period)

    def log_conds(X):
        """log cond(column-scaled Y_b) of a batch of coefficient vectors X (B, nx), one call per attitude."""
        B = X.shape[0]
        q, qd, qdd = ((X @ MT).reshape(-1, 3) for MT in MTs)
        if not (np.all(np.isfinite(q)) and np.all(np.isfinite(qd)) and np.all(np.isfinite(qdd))):
            return np.full(B, 1e3)
        Y = np.concatenate([arm.base_regressor(q, qd, qdd, g).reshape(B, -1, 9) for g in gs], axis=1)
        return _batched_log_cond(Y, scaled=True)

    def objective(x):
        return float(log_conds(x[None, :])[0])

    def gradient(x):
        return _fd_gradient(log_conds, x)

    # inequalities G x + h >= 0 on the grid; equalities (at rest at t = 0) E x = 0
    lo_rep, hi_rep = np.tile(lo, nt), np.tile(hi, nt)
    v_rep, a_rep = np.tile(qd_max, nt) * tight, np.tile(qdd_max, nt) * tight
    mid, half = (lo_rep + hi_rep) / 2, (hi_rep - lo_rep) / 2 * tight
    Gm = np.vstack([-Mq, Mq, -Mv, Mv, -Ma, Ma])
    hv = np.concatenate([mid + half, -(mid - half), v_rep, v_rep, a_rep, a_rep])
    E = np.zeros((6, nx))
    w = 2.0 * math.pi / period
    for j in range(3):
        E[j, 3 + j * K:3 + (j + 1) * K] = 1.0                                       # qd(0) = sum a = 0
        E[3 + j, 3 + 3 * K + j * K:3 + 3 * K + (j + 1) * K] = w * np.arange(1, K + 1)   # qdd(0) = 0
    cons = [{"type": "ineq", "fun": lambda x: Gm @ x + hv, "jac": lambda x: Gm},
            {"type": "eq", "fun": lambda x: E @ x, "jac": lambda x: E}]
    bounds = [(lo[j], hi[j]) for j in range(3)] + [(None, None)] * (6 * K)

    # random start (seeded), projected on the rest constraints, scaled to be feasible
    rng = np.random.default_rng(seed)
    x0 = np.concatenate([(lo + hi) / 2 + rng.uniform(-0.25, 0.25, 3) * (hi - lo), rng.standard_normal(6 * K)])
    x0 = x0 - np.linalg.pinv(E) @ (E @ x0)
    start = traj_of(x0)
    start = _scaled(start, 0.9 * _feasible_scale(start, lo, hi, qd_max * tight, qdd_max * tight, t_opt))
    x0 = np.concatenate([start.q0, start.a.ravel(), start.b.ravel()])

    res = minimize(objective, x0, method="SLSQP", jac=gradient, bounds=bounds, constraints=cons,
                   options={"maxiter": max_iter, "ftol": 1e-9})
    x = res.x if np.all(np.isfinite(res.x)) else x0
    x = np.concatenate([np.clip(x[:3], lo, hi), x[3:]])
    if objective(x) > objective(x0):
        x = x0
    best = traj_of(x)
    s = _feasible_scale(best, lo, hi, qd_max, qdd_max, t_fine, rigorous=True)
    if s < 1.0:
        best = _scaled(best, s)

    def conds(traj, t):
        q, qd, qdd = traj.evaluate(t)
        return base_condition(arm, q, qd, qdd, attitudes, True), base_condition(arm, q, qd, qdd, attitudes, False)

    # single sine per joint at the fundamental, the largest amplitude the limits allow
    mid3 = (lo + hi) / 2
    amp = np.minimum.reduce([(hi - lo) / 2, qd_max / w, qdd_max / w ** 2])
    a1 = np.zeros((3, K))
    a1[:, 0] = amp * w
    sine = FourierTrajectory(mid3, a1, np.zeros((3, K)), period)
    sine = _scaled(sine, _feasible_scale(sine, lo, hi, qd_max, qdd_max, t_fine, rigorous=True))
    rand = _scaled(start, _feasible_scale(start, lo, hi, qd_max, qdd_max, t_fine, rigorous=True))
    baselines = {}
    for name, traj in (("random", rand), ("single_sine", sine)):
        c, cu = conds(traj, t_eval)
        baselines[name] = {"trajectory": traj, "cond": c, "cond_unscaled": cu}
    c, cu = conds(best, t_eval)
    return SweepDesign(trajectory=best, qd_max=qd_max, qdd_max=qdd_max, limits=np.column_stack([lo, hi]),
                       margin=margin, attitudes=attitudes, cond=c, cond_unscaled=cu,
                       cond_optimisation_grid=float(math.exp(objective(np.concatenate(
                           [best.q0, best.a.ravel(), best.b.ravel()])))),
                       baselines=baselines, rate_hz=rate_hz, seed=seed,
                       optimiser={"method": "SLSQP", "success": bool(res.success), "message": str(res.message),
                                  "iterations": int(getattr(res, "nit", 0)), "grid_points": nt,
                                  "scaled_after_by": float(min(s, 1.0))})


# ----------------------------------------------------------------------------- design folder
@dataclass
class ExperimentDesign:
    """Holds and/or a sweep, with the slope attitudes (M, 2) [rad] they were designed for."""

    holds: object = None          # HoldDesign, or an (N, 3) array [rad] with hold_s
    sweep: object = None          # FourierTrajectory or TabulatedTrajectory
    hold_s: float = DEFAULTS["hold_s"]
    attitudes: np.ndarray = None
    source: str = ""
    files: list = field(default_factory=list)     # [{"file", "sha256"}] read by load_design
    hold_s_source: str = None                       # where hold_s came from (None: the default or the API)

    @property
    def hold_q(self):
        if self.holds is None:
            return np.zeros((0, 3))
        return np.asarray(self.holds.q if isinstance(self.holds, HoldDesign) else self.holds, dtype=float).reshape(-1, 3)


def _plot(path, sweep, holds, arm):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    t, q, qd, qdd = sweep.sample()
    names = ("boom", "stick", "tool")
    fig, axes = plt.subplots(3, 1, figsize=(8.5, 8), sharex=True)
    lim = np.degrees(arm.params.limits_array)
    for j in range(3):
        line, = axes[0].plot(t, np.degrees(q[:, j]), label=names[j])
        for v in lim[j]:
            axes[0].axhline(v, color=line.get_color(), ls=":", lw=0.8)
        axes[1].plot(t, qd[:, j], color=line.get_color())
        axes[2].plot(t, qdd[:, j], color=line.get_color())
    for ax, m in ((axes[1], sweep.qd_max), (axes[2], sweep.qdd_max)):
        for v in np.unique(m):
            ax.axhline(v, color="k", ls="--", lw=0.8)
            ax.axhline(-v, color="k", ls="--", lw=0.8)
    axes[0].set_ylabel("q [deg]")
    axes[1].set_ylabel("qd [rad/s]")
    axes[2].set_ylabel("qdd [rad/s^2]")
    axes[2].set_xlabel("t [s]")
    axes[0].legend(loc="upper right", fontsize=8)
    axes[0].set_title(f"Excitation sweep: {sweep.trajectory.harmonics} harmonics, period "
                      f"{sweep.trajectory.period:g} s, cond(Y_b, column-scaled) = {sweep.cond:.3g} "
                      f"({len(holds.q)} holds: cond(Y_G) = {holds.cond:.3g})", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _report_md(holds, sweep, arm, options):
    att = np.degrees(holds.attitudes)
    lines = [
        "# Excitation design", "",
        f"Parameters: `{arm.params.source}`; slope attitudes (pitch, roll) [deg]: "
        + ", ".join(f"({p:g}, {r:g})" for p, r in att) + f"; seed {holds.seed}.", "",
        "## Condition numbers", "",
        "| design | matrix | designed | baseline: random (same seed) | baseline: single sine |",
        "|---|---|---|---|---|",
        f"| {len(holds.q)} static holds | Y_G (3 N M x 6), unscaled | {holds.cond:.4g} | {holds.baseline_cond:.4g} | - |",
        f"| sweep | Y_b (9 columns), column-scaled | {sweep.cond:.4g} | {sweep.baselines['random']['cond']:.4g} | "
        f"{sweep.baselines['single_sine']['cond']:.4g} |",
        f"| sweep | Y_b, unscaled | {sweep.cond_unscaled:.4g} | {sweep.baselines['random']['cond_unscaled']:.4g} | "
        f"{sweep.baselines['single_sine']['cond_unscaled']:.4g} |", "",
        "Y_G columns share one unit (m/s^2 per kg m), so it is conditioned unscaled. Y_b is optimised "
        "column-scaled (each column to unit norm): its inertia columns (rad/s^2, at most qdd_max) and "
        "first-moment columns (about g) differ in unit, and the unscaled number mostly measures that ratio. "
        f"Sweep numbers on the {sweep.rate_hz:g} Hz grid over one period.", "",
        "## Sweep", "",
        f"Finite Fourier series, {sweep.trajectory.harmonics} harmonics, period {sweep.trajectory.period:g} s, "
        "starting and ending at rest; limits used: position = joint limits less "
        f"{math.degrees(sweep.margin):g} deg, |qd| <= {np.round(sweep.qd_max, 6).tolist()} rad/s, "
        f"|qdd| <= {np.round(sweep.qdd_max, 6).tolist()} rad/s^2 (verified on the {sweep.rate_hz:g} Hz grid). "
        f"Optimiser: SLSQP, {sweep.optimiser['iterations']} iterations ({sweep.optimiser['message']}).", "",
        "## Holds", "",
        f"{len(holds.q)} postures, {holds.hold_s:g} s each (`holds.csv`), within the joint limits less "
        f"{math.degrees(holds.margin):g} deg. Static holds identify only the 6 gravity base parameters.", "",
        "| hold | boom [deg] | stick [deg] | tool [deg] |", "|---|---|---|---|",
    ]
    lines += [f"| {i + 1} | {a:.2f} | {b:.2f} | {c:.2f} |" for i, (a, b, c) in enumerate(np.degrees(holds.q))]
    lines += ["", "Files: `holds.csv`, `trajectory.json`, `trajectory.csv`, `trajectory.png`, `provenance.json`.", ""]
    return "\n".join(lines)


def write_design(out, holds, sweep, params=None, options=None):
    """Write ``holds.csv``, ``trajectory.json``, ``trajectory.csv``, ``trajectory.png``,
    ``report.md`` and ``provenance.json`` into the folder ``out``, replaced as a unit."""
    from .results import (
        atomic_write_csv,
        atomic_write_json,
        atomic_write_text,
        check_result_folder,
        provenance,
        replace_folder,
    )
    arm = _arm(params)
    outdir = check_result_folder(out, command="excite")
    t, q, qd, qdd = sweep.sample()
    doc = {
        "format": "slopesim excitation design 1",
        "parameter_file": arm.params.source,
        "attitudes_deg": [{"pitch": float(p), "roll": float(r)} for p, r in np.degrees(sweep.attitudes)],
        "sweep": {**sweep.trajectory.to_dict(),
                  "model": "q_i(t) = q0_i + sum_k a_ik/(w k) sin(w k t) - b_ik/(w k) cos(w k t), w = 2 pi/period_s",
                  "starts_at_rest": True,
                  "limits": {"q_rad": sweep.limits.tolist(), "margin_deg": math.degrees(sweep.margin),
                             "qd_max_rad_s": sweep.qd_max.tolist(), "qdd_max_rad_s2": sweep.qdd_max.tolist()},
                  "condition_numbers": {**sweep.summary(), "evaluation_grid_hz": sweep.rate_hz,
                                        "criterion": "cond of the column-scaled stacked base regressor Y_b"},
                  "baseline_trajectories": {k: v["trajectory"].to_dict() for k, v in sweep.baselines.items()},
                  "optimiser": sweep.optimiser},
        "holds": {**holds.summary(), "criterion": "cond of the stacked gravity regressor Y_G (unscaled)",
                  "baseline_q_deg": np.degrees(holds.baseline_q).tolist()},
        "options": options or {},
    }

    def write(d):
        atomic_write_csv(d / "holds.csv", HOLDS_COLUMNS,
                         [[i + 1, *map(float, np.degrees(r)), float(holds.hold_s)] for i, r in enumerate(holds.q)])
        atomic_write_json(d / "trajectory.json", doc)
        atomic_write_text(d / "trajectory.csv", _csv_text(TRAJECTORY_COLUMNS, np.column_stack([t, q, qd, qdd])))
        _plot(d / "trajectory.png", sweep, holds, arm)
        atomic_write_text(d / "report.md", _report_md(holds, sweep, arm, options))
        atomic_write_json(d / "provenance.json", provenance(arm.params, {"design": holds.seed},
                                                              {"command": "excite", "options": options or {}}))
    replace_folder(outdir, write)
    return outdir


def _csv_text(header, values, int_cols=()):
    buf = io.StringIO()
    buf.write(",".join(header) + "\n")
    fmt = ["%d" if i in int_cols else "%.17g" for i in range(values.shape[1])]
    np.savetxt(buf, values, fmt=fmt, delimiter=",")
    return buf.getvalue()


def _sha256(path):
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def _load_trajectory_csv(path, name="DESIGN"):
    """A user trajectory CSV, read by the measurement files' reader (:func:`slopesim.measurements.read_table`:
    the same errors naming file, data row, line and column)."""
    what = f"{name} trajectory file"
    tab = _meas.read_table(path, what=what, required=TRAJECTORY_COLUMNS[:4], optional=DERIVATIVE_COLUMNS,
                           groups=(DERIVATIVE_COLUMNS,), min_rows=6,
                           extra_hint="; a trajectory CSV holds t_s, the angles and optionally all six derivatives")
    prefix = f"{what} {tab.source}"
    col = tab.columns
    t = col["t_s"]
    _meas.check_time(t, tab.where, prefix, why="t_s must be strictly increasing in a trajectory")
    q = np.column_stack([col[c] for c in TRAJECTORY_COLUMNS[1:4]])
    checks = [(c, q[:, j], _meas.MAX_JOINT_ANGLE, "rad", "degrees instead of radians?")
              for j, c in enumerate(TRAJECTORY_COLUMNS[1:4])]
    if DERIVATIVE_COLUMNS[0] in col:
        qd = np.column_stack([col[c] for c in DERIVATIVE_COLUMNS[:3]])
        qdd = np.column_stack([col[c] for c in DERIVATIVE_COLUMNS[3:]])
        how = "columns"
    else:
        from scipy.interpolate import make_interp_spline
        spl = make_interp_spline(t, q, k=5)
        with np.errstate(all="ignore"):     # a wild spline is reported by the checks below
            qd, qdd = spl.derivative(1)(t), spl.derivative(2)(t)
        how = "quintic interpolating spline"
    kind = "" if how == "columns" else " (from the quintic spline through the angles)"
    checks += [(c, qd[:, j], _meas.MAX_RATE, "rad/s", "not a joint rate in rad/s" + kind)
               for j, c in enumerate(DERIVATIVE_COLUMNS[:3])]
    checks += [(c, qdd[:, j], _meas.MAX_ACCEL, "rad/s^2", "not a joint acceleration in rad/s^2" + kind)
               for j, c in enumerate(DERIVATIVE_COLUMNS[3:])]
    _meas.check_magnitudes(checks, tab.where, prefix)
    traj = TabulatedTrajectory(t - t[0], q, qd, qdd, source=str(path), derivatives=how)
    return traj, {"file": tab.source, "sha256": tab.sha256}


def _load_holds_csv(hp, name):
    """(q (N, 3) [rad], hold_s or None) of a design's holds.csv, read by the shared reader."""
    what = f"{name} holds file"
    tab = _meas.read_table(hp, what=what, required=HOLDS_COLUMNS[1:4], optional=(HOLDS_COLUMNS[0], "hold_s"),
                           min_rows=1, extra_hint="; holds.csv is written by slopesim excite")
    prefix = f"{what} {tab.source}"
    col = tab.columns
    _meas.check_magnitudes([(c, col[c], 360.0, "deg", "joint angles in degrees") for c in HOLDS_COLUMNS[1:4]],
                           tab.where, prefix)
    q = np.radians(np.column_stack([col[c] for c in HOLDS_COLUMNS[1:4]]))
    hold_s = None
    if "hold_s" in col:
        hs = col["hold_s"]
        diff = np.flatnonzero(hs != hs[0])
        if diff.size:
            k = int(diff[0])
            raise ValueError(f"{prefix}: column 'hold_s': one duration for all holds expected, got {hs[0]:g} s "
                             f"({tab.where(0)}) and {hs[k]:g} s ({tab.where(k)})")
        hold_s = float(hs[0])     # range-checked where it is used (--hold-s may override it)
    return q, hold_s, {"file": tab.source, "sha256": tab.sha256, "where": f"{prefix}: {tab.where(0)}, column 'hold_s'"}


def load_design(path, name="DESIGN"):
    """An :class:`ExperimentDesign` from an ``excite`` folder (holds.csv and/or trajectory.json)
    or from a trajectory CSV (``t_s,q1_rad,q2_rad,q3_rad`` [+ all six qd, qdd columns]).

    The CSV files are read by :func:`slopesim.measurements.read_table` (errors name file, data
    row, line and column); a holds.csv ``hold_s`` must lie in :data:`HOLD_S_RANGE`.  The files
    read and their SHA-256 are in ``ExperimentDesign.files``.
    """
    path = Path(path)
    if path.is_dir():
        hp, jp = path / "holds.csv", path / "trajectory.json"
        if not hp.is_file() and not jp.is_file():
            raise ValueError(f"{name} {path}: a design folder needs holds.csv and/or trajectory.json "
                             "(from slopesim excite)")
        holds, hold_s, hold_from, sweep, att, files = None, DEFAULTS["hold_s"], None, None, None, []
        if hp.is_file():
            holds, hs, info = _load_holds_csv(hp, name)
            files.append(info)
            if hs is not None:
                hold_s, hold_from = hs, info.pop("where")
        if jp.is_file():
            try:
                raw = jp.read_bytes()
                doc = json.loads(raw.decode("utf-8"))
            except (OSError, UnicodeDecodeError, json.JSONDecodeError, RecursionError) as exc:
                raise ValueError(f"{name} {jp}: not readable JSON ({exc})") from None
            files.append({"file": str(jp), "sha256": hashlib.sha256(raw).hexdigest()})
            if not isinstance(doc, dict) or "sweep" not in doc:
                raise ValueError(f"{name} {jp}: no 'sweep' entry (not a slopesim excite trajectory.json)")
            sweep = FourierTrajectory.from_dict(doc["sweep"], f"{name} {jp}")
            try:
                att = np.radians([[float(a["pitch"]), float(a["roll"])] for a in doc.get("attitudes_deg", [])])
            except (TypeError, KeyError, ValueError):
                raise ValueError(f"{name} {jp}: attitudes_deg must be a list of {{pitch, roll}}") from None
            att = att.reshape(-1, 2) if len(att) else None
            if att is not None and (not np.all(np.isfinite(att)) or np.any(np.abs(att) > math.radians(MAX_ATTITUDE_DEG))):
                raise ValueError(f"{name} {jp}: attitudes_deg: every angle must be in [-{MAX_ATTITUDE_DEG:g}, "
                                 f"{MAX_ATTITUDE_DEG:g}] deg")
        return ExperimentDesign(holds=holds, sweep=sweep, hold_s=hold_s, attitudes=att, source=str(path),
                                files=files, hold_s_source=hold_from)
    if path.is_file():
        traj, info = _load_trajectory_csv(path, name)
        return ExperimentDesign(sweep=traj, source=str(path), files=[info])
    raise ValueError(f"{name} {path}: no such file or folder (an excite folder or a trajectory CSV)")


# ----------------------------------------------------------------------------- simulation
def _as_design(design):
    if isinstance(design, ExperimentDesign):
        return design
    if isinstance(design, (str, Path)):
        return load_design(design)
    if isinstance(design, HoldDesign):
        return ExperimentDesign(holds=design, hold_s=design.hold_s, attitudes=design.attitudes)
    if isinstance(design, SweepDesign):
        return ExperimentDesign(sweep=design.trajectory, attitudes=design.attitudes)
    if isinstance(design, (FourierTrajectory, TabulatedTrajectory)):
        return ExperimentDesign(sweep=design)
    if isinstance(design, tuple) and len(design) == 2 and isinstance(design[0], HoldDesign) \
            and isinstance(design[1], SweepDesign):
        return ExperimentDesign(holds=design[0], sweep=design[1].trajectory, hold_s=design[0].hold_s,
                                attitudes=design[0].attitudes)
    raise ValueError(f"design: expected a design folder or trajectory CSV path, an ExperimentDesign, "
                     f"HoldDesign, SweepDesign, (HoldDesign, SweepDesign) or a trajectory, got {type(design).__name__}")


def encoder_resolution(bits=None, resolution_rad=None):
    """The encoder step [rad]: 2 pi / 2^bits, or the given resolution (0: no quantisation)."""
    if bits is not None and resolution_rad is not None:
        raise ValueError("--encoder-bits and --encoder-resolution-rad: give one, not both")
    if resolution_rad is not None:
        return _positive("--encoder-resolution-rad", resolution_rad, 0.0, 0.1, lo_open=False, unit="rad")
    bits = DEFAULTS["encoder_bits"] if bits is None else bits
    return 2.0 * math.pi / 2 ** _int("--encoder-bits", bits, 4, 48)


def simulate_measurements(design, true_params, *, pitch_deg=None, roll_deg=None, rate_hz=DEFAULTS["rate_hz"],
                          hold_s=None, periods=DEFAULTS["periods"], torque_noise_pct=DEFAULTS["torque_noise_pct"],
                          torque_noise_abs=DEFAULTS["torque_noise_abs_Nm"], encoder_bits=None,
                          encoder_resolution_rad=None, attitude_sd_deg=DEFAULTS["attitude_sd_deg"],
                          attitude_error=DEFAULTS["attitude_error"], seed=DEFAULTS["seed"], gap_s=DEFAULTS["gap_s"],
                          check_limits=True):
    """Simulated measurements of a design on the "true" arm: a dict of NumPy arrays.

    Keys (per sample): ``t_s``, ``q_rad`` (logged, quantised), ``q_true_rad``, ``qd_rad_s``,
    ``qdd_rad_s2`` (exact), ``tau_Nm`` (noisy), ``tau_true_Nm``, ``pitch_rad``, ``roll_rad``
    (logged), ``pitch_true_rad``, ``roll_true_rad``, ``segment`` (int), ``is_hold`` (bool); and
    ``config`` (a dict: resolution, noise sds, attitudes, segment kinds).  See the module docstring
    for the error models.  A user trajectory is used at its own sample times.
    """
    from ._validate import joint_limit_violation
    from .params import LINKS
    from .results import parameter_file_sha256
    d = _as_design(design)
    arm = _arm(true_params)
    rate_hz = _positive("--rate-hz", rate_hz, 0.0, 100_000.0, unit="Hz")
    periods = _int("--periods", periods, 1, 1000)
    if hold_s is None:
        hold_s, hold_name = d.hold_s, d.hold_s_source or "hold_s (the design's)"
        try:
            hold_s = _positive(hold_name, hold_s, *HOLD_S_RANGE, lo_open=False, unit="s")
        except ValueError as exc:
            raise ValueError(f"{exc} (the range of --hold-s; give --hold-s to override the design)") from None
    else:
        hold_name = "--hold-s"
        hold_s = _positive("--hold-s", hold_s, *HOLD_S_RANGE, lo_open=False, unit="s")
    pct = _positive("--torque-noise-pct", torque_noise_pct, 0.0, 100.0, lo_open=False, unit="%")
    abs_sd = _positive("--torque-noise-abs", torque_noise_abs, 0.0, 1e6, lo_open=False, unit="N m")
    att_sd = math.radians(_positive("--attitude-sd-deg", attitude_sd_deg, 0.0, 10.0, lo_open=False, unit="deg"))
    gap_s = _positive("gap_s", gap_s, 0.0, 3600.0, unit="s")
    if attitude_error not in ATTITUDE_ERRORS:
        raise ValueError(f"--attitude-error: must be one of {', '.join(repr(v) for v in ATTITUDE_ERRORS)}, "
                         f"got {attitude_error!r}")
    seed = _int("--seed", seed, 0, 2**63 - 1)
    res = encoder_resolution(encoder_bits, encoder_resolution_rad)
    if pitch_deg is None and roll_deg is None and d.attitudes is not None:
        attitudes = np.asarray(d.attitudes, dtype=float).reshape(-1, 2)
        att_name = f"the design's {len(attitudes)} attitudes"
    else:
        attitudes = _attitudes(pitch_deg, roll_deg, "--pitch-deg", "--roll-deg")
        att_name = f"{len(attitudes)} attitudes (--pitch-deg/--roll-deg)"
    hq = d.hold_q
    if len(hq) == 0 and d.sweep is None:
        raise ValueError(f"design {d.source}: holds no static hold and no sweep")

    # the record's size, checked before anything is allocated
    n_hold = int(round(hold_s * rate_hz))
    if len(hq) and n_hold < 1:
        raise ValueError(f"{hold_name}: {hold_s:g} s at --rate-hz {rate_hz:g} Hz is no sample; must be >= 1/rate")
    n_att = len(attitudes)
    terms = []
    n_sweep = 0
    if len(hq):
        terms.append(f"{len(hq)} holds x {hold_name} {hold_s:g} s x --rate-hz {rate_hz:g} Hz")
    if d.sweep is not None:
        if isinstance(d.sweep, FourierTrajectory):
            n_sweep = int(round(periods * d.sweep.period * rate_hz)) + 1
            terms.append(f"sweep {d.sweep.period:g} s x --periods {periods} x --rate-hz {rate_hz:g} Hz")
        else:
            n_sweep = len(d.sweep.t) * periods
            terms.append(f"trajectory {len(d.sweep.t)} samples x --periods {periods}")
    total = n_att * (len(hq) * n_hold + n_sweep)
    if total > _meas.MAX_TOTAL_SAMPLES:
        raise ValueError(f"simulated record too long: {total} samples, more than {_meas.MAX_TOTAL_SAMPLES} (the most "
                         f"slopesim identify accepts): ({' + '.join(terms)}) x {att_name}; lower one of them")

    # segments: holds at every attitude, then the sweep at every attitude
    segs = []   # (kind, attitude index, t_local, q, qd, qdd)
    for m in range(len(attitudes)):
        for qh in hq:
            tl = np.arange(n_hold) / rate_hz
            segs.append(("hold", m, tl, np.tile(qh, (n_hold, 1)), np.zeros((n_hold, 3)), np.zeros((n_hold, 3))))
    if d.sweep is not None:
        if isinstance(d.sweep, FourierTrajectory):
            tl = np.arange(n_sweep) / rate_hz
            q, qd, qdd = d.sweep.evaluate(tl)
        else:
            sw = d.sweep
            reps = [sw.t + r * (sw.duration + (sw.t[1] - sw.t[0])) for r in range(periods)]
            tl = np.concatenate(reps)
            q, qd, qdd = (np.tile(v, (periods, 1)) for v in (sw.q, sw.qd, sw.qdd))
        for m in range(len(attitudes)):
            segs.append(("sweep", m, tl, q, qd, qdd))
    if check_limits:
        allq = np.vstack([s[3] for s in segs])
        bad = joint_limit_violation(allq, arm.params.limits)
        if bad is not None:
            i, j = bad
            lim = np.degrees(arm.params.limits[j])
            raise ValueError(f"design {d.source}: {LINKS[j]} angle {math.degrees(allq[i, j]):.4g} deg is outside "
                             f"its joint limits [{lim[0]:g}, {lim[1]:g}] deg of {arm.params.source}")

    rng = np.random.default_rng(seed)
    t_all, seg_id, m_all = [], [], []
    t0 = 0.0
    for k, (kind, m, tl, *_rest) in enumerate(segs):
        t_all.append(t0 + tl)
        seg_id.append(np.full(len(tl), k, dtype=np.int64))
        m_all.append(np.full(len(tl), m, dtype=np.int64))
        t0 = t0 + tl[-1] + gap_s
    t = np.concatenate(t_all)
    segment = np.concatenate(seg_id)
    m_idx = np.concatenate(m_all)
    q_true = np.vstack([s[3] for s in segs])
    qd = np.vstack([s[4] for s in segs])
    qdd = np.vstack([s[5] for s in segs])
    is_hold = np.concatenate([np.full(len(s[2]), s[0] == "hold") for s in segs])
    pitch_true, roll_true = attitudes[m_idx, 0], attitudes[m_idx, 1]

    gs = _gravity_vectors(arm, attitudes)
    tau_true = np.empty_like(q_true)
    for m in range(len(attitudes)):
        sel = m_idx == m
        tau_true[sel] = np.asarray(arm.inverse_dynamics(q_true[sel], qd[sel], qdd[sel], gs[m])).reshape(-1, 3)

    # errors, in a fixed order from one stream: torque, attitude, (encoder is deterministic)
    rms = np.sqrt(np.mean(tau_true ** 2, axis=0))
    tau_sd = np.sqrt((pct / 100.0 * rms) ** 2 + abs_sd ** 2)
    tau = tau_true + rng.standard_normal(tau_true.shape) * tau_sd
    if attitude_error == "dataset":
        err = np.broadcast_to(rng.standard_normal((1, 2)) * att_sd, (len(t), 2))
    elif attitude_error == "segment":
        bias = rng.standard_normal((len(segs), 2)) * att_sd
        err = bias[segment]
    else:
        err = rng.standard_normal((len(t), 2)) * att_sd
    pitch, roll = pitch_true + err[:, 0], roll_true + err[:, 1]
    q_log = np.round(q_true / res) * res if res > 0 else q_true.copy()
    return {
        "t_s": t, "q_rad": q_log, "q_true_rad": q_true, "qd_rad_s": qd, "qdd_rad_s2": qdd,
        "tau_Nm": tau, "tau_true_Nm": tau_true, "pitch_rad": pitch, "roll_rad": roll,
        "pitch_true_rad": pitch_true, "roll_true_rad": roll_true, "segment": segment, "is_hold": is_hold,
        "config": {
            "true_parameters": arm.params.source, "true_parameters_sha256": parameter_file_sha256(arm.params),
            "design": d.source, "design_files": list(d.files), "seed": seed, "rate_hz": rate_hz,
            "hold_s": hold_s, "periods": periods, "gap_s": gap_s,
            "encoder_resolution_rad": res, "torque_noise_pct": pct, "torque_noise_abs_Nm": abs_sd,
            "torque_rms_Nm": rms.tolist(), "torque_noise_sd_Nm": tau_sd.tolist(),
            "attitude_sd_deg": math.degrees(att_sd), "attitude_error": attitude_error,
            "attitudes_deg": np.degrees(attitudes).tolist(),
            "segments": [{"segment": k, "kind": s[0], "attitude": int(s[1]), "samples": len(s[2])}
                         for k, s in enumerate(segs)],
            "sweep_derivatives": (None if d.sweep is None else "analytic Fourier" if isinstance(
                d.sweep, FourierTrajectory) else d.sweep.derivatives),
        },
    }


def _same_file(a, b):
    try:
        if os.path.exists(a) and os.path.exists(b):
            return os.path.samefile(a, b)
    except OSError:
        pass
    return Path(a).resolve() == Path(b).resolve()


def _comment_text(value):
    """A value for a ``#`` comment line: one line, printable."""
    text = str(value)
    return text if text.isprintable() else repr(text)


def _provenance_lines(cfg):
    from . import __version__
    noise = (f"torque: Gaussian sd = sqrt(({cfg['torque_noise_pct']:g} % of each joint's RMS torque)^2 + "
             f"({cfg['torque_noise_abs_Nm']:g} N m)^2) = {', '.join(f'{v:.6g}' for v in cfg['torque_noise_sd_Nm'])} "
             f"N m; encoder resolution {cfg['encoder_resolution_rad']:.6g} rad; attitude error sd "
             f"{cfg['attitude_sd_deg']:g} deg per {cfg['attitude_error']}")
    lines = [f"written by slopesim simulate-measurements (slopesim {__version__})",
             f"seed: {cfg['seed']}",
             f"true parameters: {_comment_text(cfg['true_parameters'])} (sha256 {cfg['true_parameters_sha256']})",
             f"noise model: {noise}",
             f"design: {_comment_text(cfg['design'] or '<in memory>')}"]
    lines += [f"design file: {_comment_text(f['file'])} (sha256 {f['sha256']})" for f in cfg.get("design_files", [])]
    lines.append(f"rate {cfg['rate_hz']:g} Hz, hold {cfg['hold_s']:g} s, {cfg['periods']} period(s), attitudes "
                 f"(pitch, roll) [deg]: " + "; ".join(f"{p:g} {r:g}" for p, r in cfg["attitudes_deg"]))
    return "".join(f"# {ln}\n" for ln in lines)


def write_measurements_csv(path, data, with_derivatives=False, name="--out"):
    """Write the measurements (:func:`simulate_measurements`) as one CSV, atomically:
    ``#`` provenance comment lines, then the header
    ``t_s,q1_rad,q2_rad,q3_rad,tau1_Nm,tau2_Nm,tau3_Nm,pitch_rad,roll_rad``, then the exact
    ``qd``/``qdd`` columns if ``with_derivatives``, then ``segment``.

    Refuses a ``path`` that is one of the inputs (the true-parameter file, a design file) and a
    file larger than :data:`slopesim.measurements.MAX_CSV_BYTES` (what identify reads).
    """
    from .results import atomic_write_text
    path = Path(path)
    if not str(path).strip() or path.is_dir():
        raise ValueError(f"{name}: expected a CSV file path, got {str(path)!r}"
                         + (" (a folder)" if path.is_dir() else ""))
    if not path.parent.is_dir():
        raise ValueError(f"{name}: folder {path.parent} does not exist")
    cfg = data["config"]
    inputs = [("the true-parameter file (--true)", cfg.get("true_parameters"))]
    inputs += [("the design file", f["file"]) for f in cfg.get("design_files", [])]
    if cfg.get("design"):
        inputs.append(("the design (DESIGN)", cfg["design"]))
    for what, inp in inputs:
        if inp and Path(inp).is_file() and _same_file(path, inp):
            raise ValueError(f"{name}: {path} is {what} {inp}; it would overwrite an input: choose another --out")
    cols = [data["t_s"][:, None], data["q_rad"], data["tau_Nm"], data["pitch_rad"][:, None], data["roll_rad"][:, None]]
    header = list(MEASUREMENT_COLUMNS)
    if with_derivatives:
        cols += [data["qd_rad_s"], data["qdd_rad_s2"]]
        header += list(DERIVATIVE_COLUMNS)
    header.append("segment")
    n = len(data["t_s"])
    cols.append(data["segment"][:, None].astype(float))
    head = np.hstack([c[:1000] for c in cols])
    estimate = len(_csv_text(header, head, int_cols={len(header) - 1})) * n / max(len(head), 1)
    if estimate > 1.1 * _meas.MAX_CSV_BYTES:       # refused before formatting it all
        raise ValueError(f"{name}: {n} samples with {len(header)} columns make a CSV of about {estimate:.3g} bytes, "
                         f"more than the {_meas.MAX_CSV_BYTES} slopesim identify reads from one file; lower "
                         "--rate-hz, --periods or --hold-s, use fewer attitudes, or drop --with-derivatives")
    values = np.hstack(cols)
    text = _provenance_lines(cfg) + _csv_text(header, values, int_cols={len(header) - 1})
    del values
    if len(text) > _meas.MAX_CSV_BYTES:
        raise ValueError(f"{name}: the CSV would be {len(text)} bytes, more than the {_meas.MAX_CSV_BYTES} slopesim "
                         "identify reads from one file; lower --rate-hz, --periods or --hold-s, use fewer attitudes, "
                         "or drop --with-derivatives")
    try:
        atomic_write_text(path, text)
    except OSError as exc:
        raise ValueError(f"{name}: cannot write {path} ({exc.strerror or exc})") from None
    return path


# ----------------------------------------------------------------------------- CLI
def _list_of(name, lo=None, hi=None, lo_open=False):
    def parse(text):
        try:
            vals = [float(v) for v in text.split(",") if v.strip() != ""]
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name}: expected comma-separated numbers, got {text!r}")
        if not vals or not all(math.isfinite(v) for v in vals):
            raise argparse.ArgumentTypeError(f"{name}: expected finite comma-separated numbers, got {text!r}")
        if lo is not None and not all((lo < v if lo_open else lo <= v) and v <= hi for v in vals):
            raise argparse.ArgumentTypeError(f"{name}: every value must be in {range_text(lo, hi, lo_open)}, "
                                             f"got {text!r}")
        return vals
    return parse


_CLI_NAMES = {"holds": "--holds", "harmonics": "--harmonics", "period_s": "--period", "qd_max": "--qd-max",
              "qdd_max": "--qdd-max", "pitch_deg": "--pitch-deg", "roll_deg": "--roll-deg",
              "margin_deg": "--margin-deg", "hold_s": "--hold-s", "seed": "--seed", "max_iter": "--max-iter"}


def _cli_params(path, option):
    from .model import ArmModel
    try:
        return ArmModel(path)
    except ValueError as exc:
        raise ValueError(f"{option}: {exc}") from None


def _excite(args):
    try:
        _excite_run(args)
    except ValueError as exc:   # API argument names -> option names
        msg = str(exc)
        head, sep, rest = msg.partition(":")
        raise ValueError(f"{_CLI_NAMES.get(head, head)}{sep}{rest}") from None


def _excite_run(args):
    options = {k: v for k, v in vars(args).items() if k not in ("run", "command") and not callable(v)}
    args.params = _cli_params(args.params, "--params")
    holds = design_holds(args.params, n_holds=args.holds, pitch_deg=args.pitch_deg, roll_deg=args.roll_deg,
                         margin_deg=args.margin_deg, hold_s=args.hold_s, seed=args.seed)
    sweep = design_sweep(args.params, harmonics=args.harmonics, period_s=args.period, qd_max=args.qd_max,
                         qdd_max=args.qdd_max, pitch_deg=args.pitch_deg, roll_deg=args.roll_deg,
                         margin_deg=args.margin_deg, seed=args.seed, max_iter=args.max_iter)
    out = write_design(args.out, holds, sweep, args.params, options)
    print(json.dumps({"out": str(out), "holds": {"cond_Y_G": holds.cond, "baseline_random": holds.baseline_cond},
                      "sweep": sweep.summary()}, indent=2))


def _simulate(args):
    data = simulate_measurements(
        args.design, _cli_params(args.true, "--true"), pitch_deg=args.pitch_deg, roll_deg=args.roll_deg, rate_hz=args.rate_hz,
        hold_s=args.hold_s, periods=args.periods, torque_noise_pct=args.torque_noise_pct,
        torque_noise_abs=args.torque_noise_abs, encoder_bits=args.encoder_bits,
        encoder_resolution_rad=args.encoder_resolution_rad, attitude_sd_deg=args.attitude_sd_deg,
        attitude_error=args.attitude_error, seed=args.seed)
    write_measurements_csv(args.out, data, with_derivatives=args.with_derivatives)
    cfg = data["config"]
    print(json.dumps({"out": str(args.out), "samples": int(len(data["t_s"])), "segments": len(cfg["segments"]),
                      "encoder_resolution_rad": cfg["encoder_resolution_rad"],
                      "torque_noise_sd_Nm": cfg["torque_noise_sd_Nm"], "attitudes_deg": cfg["attitudes_deg"]},
                     indent=2))


def add_parsers(sub):
    """Register this module's subcommands on the ``slopesim`` parser."""
    from .cli import _finite, _integer
    ex = sub.add_parser(
        "excite", help="design static holds and a slow Fourier sweep for parameter identification",
        description="Design N static-hold postures minimising cond(Y_G) and a periodic Fourier sweep minimising "
                    "cond of the column-scaled base regressor Y_b within position, velocity and acceleration "
                    "limits; write holds.csv, trajectory.json, trajectory.csv, trajectory.png, report.md into --out.")
    ex.add_argument("--out", required=True, metavar="DIR", help="output folder (replaced as a unit)")
    ex.add_argument("--params", metavar="FILE", help="parameter TOML: geometry and joint limits (default E20)")
    ex.add_argument("--holds", type=_integer("--holds", 2, 200), default=DEFAULTS["holds"],
                    help=f"number of static holds, in [2, 200] (default {DEFAULTS['holds']})")
    ex.add_argument("--harmonics", type=_integer("--harmonics", 2, 20), default=DEFAULTS["harmonics"],
                    help=f"Fourier harmonics per joint, in [2, 20] (default {DEFAULTS['harmonics']})")
    ex.add_argument("--period", type=_finite("--period", 1.0, 600.0), default=DEFAULTS["period_s"], metavar="S",
                    help=f"sweep period [s], in [1, 600] (default {DEFAULTS['period_s']:g})")
    ex.add_argument("--qd-max", type=_list_of("--qd-max", 0.0, QD_MAX_LIMIT, lo_open=True), default=[DEFAULTS["qd_max_rad_s"]],
                    metavar="V[,V,V]", help=f"joint speed limit [rad/s], one or per joint (default "
                                            f"{DEFAULTS['qd_max_rad_s']:g}: slow)")
    ex.add_argument("--qdd-max", type=_list_of("--qdd-max", 0.0, QDD_MAX_LIMIT, lo_open=True), default=[DEFAULTS["qdd_max_rad_s2"]],
                    metavar="A[,A,A]", help=f"joint acceleration limit [rad/s^2], one or per joint (default "
                                            f"{DEFAULTS['qdd_max_rad_s2']:g})")
    ex.add_argument("--pitch-deg", type=_list_of("--pitch-deg", -MAX_ATTITUDE_DEG, MAX_ATTITUDE_DEG), default=[0.0],
                    metavar="LIST", help="slope pitch angle(s) the design is for [deg], e.g. 0,10 (default 0)")
    ex.add_argument("--roll-deg", type=_list_of("--roll-deg", -MAX_ATTITUDE_DEG, MAX_ATTITUDE_DEG), default=[0.0],
                    metavar="LIST", help="roll angle(s) [deg], one or one per pitch (default 0)")
    ex.add_argument("--margin-deg", type=_finite("--margin-deg", 0.0, 45.0), default=DEFAULTS["margin_deg"],
                    help=f"stay this far inside the joint limits [deg] (default {DEFAULTS['margin_deg']:g})")
    ex.add_argument("--hold-s", type=_finite("--hold-s", *HOLD_S_RANGE), default=DEFAULTS["hold_s"], metavar="S",
                    help=f"duration of each hold [s] (default {DEFAULTS['hold_s']:g})")
    ex.add_argument("--max-iter", type=_integer("--max-iter", 1, 100000), default=DEFAULTS["max_iter"],
                    help=f"optimiser iterations (default {DEFAULTS['max_iter']})")
    ex.add_argument("--seed", type=_integer("--seed", 0), default=DEFAULTS["seed"],
                    help=f"seed of the random starts and baselines (default {DEFAULTS['seed']})")
    ex.set_defaults(run=_excite)

    sm = sub.add_parser(
        "simulate-measurements", help="simulate a measurement CSV of a design on a 'true' arm",
        description="Static holds (one segment each, at every slope attitude), then the sweep: true torque = "
                    "inverse dynamics of --true at the true attitude, plus Gaussian torque noise (sd = pct of "
                    "each joint's RMS torque, combined with an absolute sd), encoder quantisation of q, and an "
                    "attitude error (per segment: an IMU bias; or per sample). Deterministic given --seed.")
    sm.add_argument("design", metavar="DESIGN", help="a folder from slopesim excite, or a trajectory CSV "
                                                     "(t_s,q1_rad,q2_rad,q3_rad[,qd..,qdd..]) used at its own times")
    sm.add_argument("--true", required=True, metavar="FILE", help="parameter TOML of the 'true' arm")
    sm.add_argument("--out", required=True, metavar="DATA.csv", help="measurement CSV to write")
    sm.add_argument("--torque-noise-pct", type=_finite("--torque-noise-pct", 0.0, 100.0),
                    default=DEFAULTS["torque_noise_pct"], metavar="PCT",
                    help="torque noise sd, percent of each joint's RMS torque over the record (default 1)")
    sm.add_argument("--torque-noise-abs", type=_finite("--torque-noise-abs", 0.0, 1e6), default=0.0, metavar="NM",
                    help="absolute torque noise sd [N m], combined in quadrature with the relative one (default 0)")
    enc = sm.add_mutually_exclusive_group()
    enc.add_argument("--encoder-bits", type=_integer("--encoder-bits", 4, 48), default=None,
                     help="encoder resolution 2 pi / 2^bits, in [4, 48] (default 16)")
    enc.add_argument("--encoder-resolution-rad", type=_finite("--encoder-resolution-rad", 0.0, 0.1), default=None,
                     metavar="R", help="encoder resolution [rad], in [0, 0.1] (0: no quantisation)")
    sm.add_argument("--attitude-sd-deg", type=_finite("--attitude-sd-deg", 0.0, 10.0),
                    default=DEFAULTS["attitude_sd_deg"], metavar="DEG",
                    help="sd of the logged pitch/roll error [deg] (default 0.1)")
    sm.add_argument("--attitude-error", choices=ATTITUDE_ERRORS, default=DEFAULTS["attitude_error"],
                    help="attitude error drawn once for the whole record (an IMU's bias, default; what identify "
                         "assumes by default), once per segment, or per sample")
    sm.add_argument("--rate-hz", type=_finite("--rate-hz", 1.0, 100000.0), default=DEFAULTS["rate_hz"],
                    help="sample rate [Hz] of holds and of a designed sweep (default 100)")
    sm.add_argument("--hold-s", type=_finite("--hold-s", *HOLD_S_RANGE), default=None, metavar="S",
                    help="duration of each hold [s] (default: the design's holds.csv, else 2)")
    sm.add_argument("--periods", type=_integer("--periods", 1, 1000), default=DEFAULTS["periods"],
                    help="periods of the sweep per attitude (default 1)")
    sm.add_argument("--pitch-deg", type=_list_of("--pitch-deg", -MAX_ATTITUDE_DEG, MAX_ATTITUDE_DEG), default=None,
                    metavar="LIST", help="true slope pitch(es) [deg] (default: the design's attitudes, else 0)")
    sm.add_argument("--roll-deg", type=_list_of("--roll-deg", -MAX_ATTITUDE_DEG, MAX_ATTITUDE_DEG), default=None,
                    metavar="LIST", help="true roll(s) [deg], one or one per pitch (default 0)")
    sm.add_argument("--seed", type=_integer("--seed", 0), default=DEFAULTS["seed"], help="seed (default 0)")
    sm.add_argument("--with-derivatives", action="store_true",
                    help="also write the exact qd1_rad_s.. and qdd1_rad_s2.. columns")
    sm.set_defaults(run=_simulate)
