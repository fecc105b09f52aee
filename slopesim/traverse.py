"""``slopesim traverse``: when does the parked static-slope model stop being good enough?

The chassis drives at track speed v over a terrain profile (:mod:`slopesim.terrain`: built-in
ramps, ISO 8608 roughness or a user CSV; the suspension-free track model gives its attitude
and base motion omega_B, alpha_B, a_B).  The arm -- the planar boom-stick-tool chain at a locked
swing angle -- holds the sensor at a constant joint reference q_ref with computed-torque control
(paper eq. 6, Kp = 400 I, Kd = 40 I as :mod:`slopesim.tracking`).  The plant is the full
moving-base model,

    qdd = D^-1 (tau - h - G(q; g_S,true) - tau_base(q, qd; swing, omega_B, alpha_B, a_B)),

and two controllers drive identical plants:

(a) the paper's parked static-slope model, tau = D v + h + G(q; g_S from the IMU estimate), with
    v = qdd_ref + Kd e_dot + Kp e and no base terms.  The IMU model (:class:`ImuModel`) delays
    the true pitch/roll by the latency, adds white noise sampled at the IMU rate (held between
    samples) and low-passes the result (first order at the bandwidth).  Of the paper's three
    IMU simplifications (its section 2.5) this covers the first (a time-invariant Gaussian
    prior instead of a stochastic process with finite bandwidth) and the second (latency not
    propagated); the third (magnetic disturbance and hydraulic vibration) is not modelled;
(b) the full moving-base model with the true attitude and base motion: tau = D v + h + G(true) +
    tau_base.  Its model is the plant's, so its tip error is 0 by construction: it is the
    reference, not a check of the model (tests/test_traverse.py checks the generated base terms
    against an independent spatial Newton-Euler used as the plant, ``plant_base_terms``).

Integration: classical RK4 with a fixed step (default 1 ms); the controller is evaluated at
every stage (a continuous-time control law), the IMU noise changes only at IMU sample instants,
which are step boundaries.  All runs -- every (speed, latency) of the map and both controllers
-- advance together as one batch (each model call is one C call for all active runs).

Tip error: |tool point(q) - tool point(q_ref)| in the swing frame (the sensor is held fixed
relative to the machine; the air gap to the terrain under the sensor changes with the terrain
anyway and is not what the controller can hold).
"""

import math
import sys
import time
from dataclasses import dataclass, field

import numbers

import numpy as np

from ._validate import as_finite_array, integer_in_range, number_in_range
from .attitude import _g_swing_components
from .model import ArmModel
from .terrain import (BUILTIN_PROFILES, ISO8608_GD0, ORIGIN_HEIGHT, TRACK_GAUGE, TRACK_LENGTH, TrackModel,
                      builtin_profile, read_profile_csv)
from .tracking import PAPER_KD, PAPER_KP, gain_matrix

__all__ = [
    "DT",
    "SPEEDS",
    "LATENCIES_MS",
    "QUICK_SPEEDS",
    "QUICK_LATENCIES_MS",
    "THRESHOLDS_CM",
    "E20_TRAVEL_SPEEDS",
    "SETTLE_S",
    "LEAD_M",
    "ImuModel",
    "RunSpec",
    "RunResult",
    "air_gap_posture",
    "reference_posture",
    "simulate",
    "first_crossing",
    "traverse_study",
    "summary_markdown",
    "run_traverse",
    "add_parsers",
]

DT = 1e-3
"""RK4 step [s]."""
SPEEDS = (0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.7, 1.0, 1.4, 2.0, 2.5, 3.0)
"""Track speeds of the full map [m/s]."""
LATENCIES_MS = (0.0, 10.0, 20.0, 50.0, 100.0, 150.0, 200.0)
"""IMU latencies of the full map [ms]."""
QUICK_SPEEDS = (0.5, 1.0, 1.5, 2.0, 2.5, 3.0)
QUICK_LATENCIES_MS = (0.0, 50.0, 100.0, 200.0)
THRESHOLDS_CM = (0.5, 1.0)
"""Tip-error levels whose first-crossing speed is reported [cm]."""
E20_TRAVEL_SPEEDS = (2.4 / 3.6, 4.3 / 3.6)
"""Bobcat E20 travel speeds, low and high range (2.4 and 4.3 km/h) [m/s]."""
SETTLE_S = 1.0
"""Time driven on after the patches have left the profile's active range [s]."""
LEAD_M = 0.2
"""Distance driven before the patches reach the profile's active range [m]."""
MAX_SPEED = 10.0
MAX_STEPS = 2_000_000
"""Most RK4 steps of one run (the slowest speed sets it)."""
MAX_ARRAY_BYTES = 1_500_000_000
"""Most bytes of the arrays a study keeps for its whole run (the chassis motion of every speed on
the stage grid, 112 B per stage point, the tip error of every run at every step, the IMU noise and
the recorded time series); with the interpreter, the libraries and the chunked temporaries the
peak resident memory then stays below about 2 GB."""
STATE_CHUNK = 100_000
"""Stage points of chassis motion evaluated at a time (bounds the temporaries)."""
MAX_SETTLE_S = 100.0

AIR_GAP = 0.10
"""Sensor air gap of the default posture [m] (the paper: 5-15 cm)."""
AIR_GAP_REACH = 3.5
"""Horizontal reach of the default posture's tool point from the swing axis [m] (the paper's
sweep starts at 3.50 m)."""
AIR_GAP_TOOL_ANGLE_DEG = -45.0
"""Tool angle q1 + q2 + q3 of the default posture [deg] (the gimbal levels the payload; -45 deg
puts the posture well inside the joint limits)."""


# ----------------------------------------------------------------------------- IMU
@dataclass(frozen=True)
class ImuModel:
    """The attitude estimate of controller (a): delay, noise, first-order low-pass.

    estimate(t) = LP( [pitch, roll](t - latency) + n_k ),  n_k ~ N(0, noise^2) per axis, held
    over the IMU sample period 1/rate; LP: tau_f x_dot = u - x with tau_f = 1 / (2 pi bandwidth)
    (``bandwidth = inf``: no filter).  The filter starts at the true attitude.
    """

    latency: float = 0.05          # [s]
    bandwidth: float = 10.0        # [Hz]; inf: no low-pass
    noise_deg: float = 0.05        # [deg] per sample, white
    rate: float = 200.0            # [Hz]

    def __post_init__(self):
        checks = (("latency", self.latency, 0.0 <= self.latency <= 1.0, "in [0, 1] s"),
                  ("bandwidth", self.bandwidth, self.bandwidth > 0, "> 0 Hz (inf: no low-pass)"),
                  ("noise_deg", self.noise_deg, 0.0 <= self.noise_deg <= 5.0, "in [0, 5] deg"),
                  ("rate", self.rate, 0.0 < self.rate <= 1e4 and math.isfinite(self.rate), "in (0, 1e4] Hz"))
        for name, value, ok, rng in checks:
            if isinstance(value, bool) or not isinstance(value, (int, float)) or math.isnan(value) or not ok:
                raise ValueError(f"imu {name}: must be {rng}, got {value!r}")

    @property
    def tau(self):
        return 0.0 if math.isinf(self.bandwidth) else 1.0 / (2 * math.pi * self.bandwidth)

    def as_dict(self):
        return {"latency_s": self.latency, "bandwidth_hz": self.bandwidth if math.isfinite(self.bandwidth) else "inf",
                "filter_time_constant_s": self.tau, "noise_deg_per_sample": self.noise_deg, "rate_hz": self.rate}


# ----------------------------------------------------------------------------- postures
def air_gap_posture(arm, reach=AIR_GAP_REACH, gap=AIR_GAP, tool_angle_deg=AIR_GAP_TOOL_ANGLE_DEG,
                    origin_height=ORIGIN_HEIGHT):
    """Joint angles [rad] putting the tool point ``gap`` above the track contact plane at ``reach``.

    The tool point is at (reach, gap - origin_height) in the swing frame (level ground), the
    tool angle ``tool_angle_deg``; closed-form IK, working branch, inside the joint limits.
    """
    try:
        return arm.inverse_kinematics(reach, gap - origin_height, math.radians(tool_angle_deg))
    except ValueError as exc:
        raise ValueError(f"--air-gap/--reach: no posture puts the tool point {gap:g} m above the ground at "
                         f"{reach:g} m reach with tool angle {tool_angle_deg:g} deg ({exc})") from None


def reference_posture(arm, name="airgap", **kw):
    """The study's q_ref [rad]: ``'airgap'`` (:func:`air_gap_posture`) or ``'midrange'`` (the paper's
    (35, -50, 10) deg, its tool point 1.1 m above B's origin)."""
    if name == "airgap":
        return air_gap_posture(arm, **kw)
    if name == "midrange":
        from .paper.postures import MIDRANGE_DEG
        return np.radians(MIDRANGE_DEG)
    raise ValueError(f"--posture: expected airgap or midrange, got {name!r}")


# ----------------------------------------------------------------------------- simulation
@dataclass(frozen=True)
class RunSpec:
    """One closed-loop run: track speed [m/s], controller 'a' (parked model + IMU) or 'b' (full
    moving-base model), IMU latency [s] (controller a), noise seed and whether to keep the state."""

    speed: float
    controller: str = "a"
    latency: float = 0.0
    seed: tuple = (0,)
    record: bool = False

    def __post_init__(self):
        number_in_range("RunSpec speed", self.speed, 0.0, MAX_SPEED, lo_open=True, unit="m/s")
        if self.controller not in ("a", "b"):
            raise ValueError(f"RunSpec controller: expected 'a' or 'b', got {self.controller!r}")
        number_in_range("RunSpec latency", self.latency, 0.0, 1.0, unit="s")
        if not (isinstance(self.seed, tuple) and 1 <= len(self.seed) <= 8
                and all(isinstance(v, numbers.Integral) and not isinstance(v, (bool, np.bool_)) and v >= 0
                        for v in self.seed)):
            raise ValueError(f"RunSpec seed: expected a tuple of 1 to 8 integers >= 0, got {self.seed!r}")
        if not isinstance(self.record, (bool, np.bool_)):
            raise ValueError(f"RunSpec record: expected True or False, got {self.record!r}")


@dataclass
class RunResult:
    """Time series and metrics of one run (``t``, ``tip_err`` [m] at every step; for a recorded run
    also ``q``, ``qd``, ``estimate`` (pitch, roll the controller used) and ``chassis`` (true state))."""

    spec: RunSpec
    t: np.ndarray
    tip_err: np.ndarray
    metrics: dict
    q: np.ndarray = None
    qd: np.ndarray = None
    estimate: np.ndarray = None
    chassis: dict = field(default_factory=dict)
    latency_effective: float = 0.0


def _metrics(err):
    cm = 100.0
    return {"tip_err_p95_cm": cm * float(np.percentile(err, 95.0)), "tip_err_max_cm": cm * float(err.max()),
            "tip_err_rms_cm": cm * float(np.sqrt(np.mean(err * err)))}


def _gravity(pitch, roll, swing, g):
    return np.stack(_g_swing_components(np.sin, np.cos, pitch, roll, swing, g), axis=-1)


class _Kernels:
    """The generated C batch functions all_terms, forward_dynamics and base_terms, called as
    :class:`slopesim.FastArm`'s batch methods call them (same C entry points, same inputs), into
    preallocated outputs and without re-checking the shapes in the inner loop (the C checks every
    value).  Inputs: C-contiguous float64 (na, 3) arrays."""

    def __init__(self, params, swing, n):
        from . import native
        self._batch, self._raise = native.batch, native.raise_for_status
        self.p = np.ascontiguousarray(params.vector(), dtype=float)
        self.ps = np.ascontiguousarray(params.swing_vector(), dtype=float)
        self.sw = np.array([float(swing)])
        self.D, self.h, self.G = np.empty((n, 3, 3)), np.empty((n, 3)), np.empty((n, 3))
        self.qdd, self.tb = np.empty((n, 3)), np.empty((n, 3))

    def all_terms(self, q, qd, g_s, na):
        D, h, G = self.D[:na], self.h[:na], self.G[:na]
        self._raise("slopesim_all_terms_batch",
                    self._batch("all_terms", na, (q, qd, self.p, g_s), (3, 3, 0, 3), (D, h, G)))
        return D, h, G   # D symmetric: column-major per sample reads the same row-major

    def forward_dynamics(self, q, qd, tau, g_s, na):
        out = self.qdd[:na]
        self._raise("slopesim_forward_dynamics_batch",
                    self._batch("forward_dynamics", na, (q, qd, tau, self.p, g_s), (3, 3, 3, 0, 3), (out,)))
        return out

    def base_terms(self, q, qd, omega_b, alpha_b, a_b, na):
        out = self.tb[:na]
        self._raise("slopesim_base_terms_batch",
                    self._batch("base_terms", na, (q, qd, self.p, self.ps, self.sw, omega_b, alpha_b, a_b),
                                (3, 3, 0, 0, 0, 3, 3, 3), (out,)))
        return out


def simulate(arm, track, specs, q_ref, *, x_start, x_end, swing=0.0, imu=None, dt=DT, Kp=PAPER_KP, Kd=PAPER_KD,
             settle=SETTLE_S, base_terms=None, plant_base_terms=None, progress=None):
    """Integrate every run of ``specs`` (RK4, fixed step ``dt``) as one batch.

    Parameters
    ----------
    arm : ArmModel
        Model and plant (the same parameters: a perfect rigid-body model).
    track : slopesim.terrain.TrackModel
        Covers [x_start, x_end + max speed x (settle + dt)] (checked).
    specs : sequence of RunSpec
    q_ref : array_like (3,)
        Joint reference [rad] (held: qd_ref = qdd_ref = 0).
    x_start, x_end : float
        Patch-centre distance at t = 0 and where the run ends (then ``settle`` s more) [m].
    swing : float
        Locked swing angle [rad].
    imu : ImuModel
        Bandwidth, noise and rate for controller (a) (each spec gives its latency, rounded to
        the half step dt/2: the stage grid).
    dt : float
        RK4 step [s]; the IMU period 1/rate must be a whole number of steps.
    base_terms : callable, optional
        ``base_terms(q, qd, swing, omega_b, alpha_b, a_b) -> (N, 3)`` for controller (b) and, unless
        ``plant_base_terms`` is given, the plant; default the generated ``base_terms``
        (``arm.base_terms``), called in one C batch.
    plant_base_terms : callable, optional
        The plant's own base terms (same signature), e.g. an independent reference, so that (b)'s
        model and the plant differ; default: those of ``base_terms``.
    progress : callable, optional
        ``progress(step, total_steps)`` now and then.

    Returns
    -------
    list of RunResult, in the order of ``specs``.
    """
    if not isinstance(arm, ArmModel):
        raise ValueError(f"arm: expected an ArmModel, got {type(arm).__name__}")
    if not isinstance(track, TrackModel):
        raise ValueError(f"track: expected a TrackModel, got {type(track).__name__}")
    imu = imu or ImuModel()
    if not isinstance(imu, ImuModel):
        raise ValueError(f"imu: expected an ImuModel, got {type(imu).__name__}")
    specs = list(specs)
    if not specs or not all(isinstance(s, RunSpec) for s in specs):
        raise ValueError("specs: expected a non-empty sequence of RunSpec")
    dt = number_in_range("dt", dt, 1e-5, 0.1, unit="s")
    settle = number_in_range("settle", settle, 0.0, MAX_SETTLE_S, unit="s")
    swing = number_in_range("swing", swing, -4 * math.pi, 4 * math.pi, unit="rad")
    x_start = number_in_range("x_start", x_start, *track.x_range, unit="m (the track model's x_range)")
    x_end = number_in_range("x_end", x_end, x_start, track.x_range[1], lo_open=True,
                            unit="m (after x_start, inside the track model's x_range)")
    for nm, fn in (("base_terms", base_terms), ("plant_base_terms", plant_base_terms)):
        if fn is not None and not callable(fn):
            raise ValueError(f"{nm}: expected a callable or None, got {type(fn).__name__}")
    n_imu = int(round(1.0 / (imu.rate * dt))) if dt > 0 else 0
    if not (dt > 0 and n_imu >= 1 and abs(n_imu * imu.rate * dt - 1.0) < 1e-9):
        raise ValueError(f"--imu-rate: the IMU period 1/{imu.rate:g} Hz must be a whole number of --dt = "
                         f"{dt:g} s steps")
    Kp, Kd = gain_matrix("Kp", Kp), gain_matrix("Kd", Kd)
    q_ref = as_finite_array("q_ref", q_ref)
    if q_ref.shape != (3,):
        raise ValueError(f"q_ref: expected 3 joint angles [rad], got shape {q_ref.shape}")
    g = arm.params.g
    tip = arm.tool_point
    tip_ref = tip(q_ref)
    cs, ss = math.cos(swing), math.sin(swing)

    # --- one chassis motion per speed, sampled on the half-step (stage) grid
    groups = {}
    need = x_end + max(s.speed for s in specs) * (settle + dt)   # the last step may pass t(x_end) + settle by dt
    if need > track.x_range[1] + 1e-9:
        raise ValueError(f"track: its x_range ends at {track.x_range[1]:g} m; the runs reach {need:g} m "
                         "(x_end + largest speed x (settle + dt))")
    for v in sorted({s.speed for s in specs}):
        motion = track.motion(v, x_start)
        n = int(math.ceil((float(motion.time_at(x_end)) + settle) / dt - 1e-9))
        if n > MAX_STEPS:
            raise ValueError(f"--speeds: {v:g} m/s needs {n:,} steps of {dt:g} s (at most {MAX_STEPS:,}); "
                             "use a higher speed, a shorter profile or a larger --dt")
        groups[v] = (motion, n)
    recorded = {s.speed for s in specs if s.record}
    n_rec = sum(groups[s.speed][1] + 1 for s in specs if s.record)
    stage_points = sum(2 * n + 1 for _, n in groups.values())
    run_steps = sum(groups[s.speed][1] + 1 for s in specs)
    noise_rows = sum(groups[s.speed][1] // n_imu + 2 for s in specs)
    need_bytes = (8 * (14 * stage_points + run_steps + 2 * noise_rows + 10 * n_rec)
                  + 8 * 20 * sum(groups[v][1] + 1 for v in recorded))
    if need_bytes > MAX_ARRAY_BYTES:
        raise ValueError(f"the runs need about {need_bytes / 1e9:.1f} GB of arrays (at most "
                         f"{MAX_ARRAY_BYTES / 1e9:.1f} GB: {stage_points:,} chassis stage points of all --speeds, "
                         f"{run_steps:,} steps of all runs); use fewer or higher --speeds, fewer --latencies, "
                         "a shorter profile (--rough-length, the CSV) or a larger --dt")
    omega_f, alpha_f, acc_f, g_f = (np.empty((stage_points, 3)) for _ in range(4))
    att_f = np.empty((stage_points, 2))
    offsets, chassis, off = {}, {}, 0
    for v, (motion, n) in groups.items():
        keep = v in recorded
        for c0 in range(0, 2 * n + 1, STATE_CHUNK):
            c1 = min(c0 + STATE_CHUNK, 2 * n + 1)
            st = motion.state(0.5 * dt * np.arange(c0, c1))
            sl = slice(off + c0, off + c1)
            omega_f[sl], alpha_f[sl], acc_f[sl] = st["omega_b"], st["alpha_b"], st["a_b"]
            g_f[sl] = _gravity(st["pitch"], st["roll"], swing, g)
            att_f[sl, 0], att_f[sl, 1] = st["pitch"], st["roll"]
            if keep:   # the step points (even stage indices) of the recorded speed, without R_bw
                if c0 == 0:
                    chassis[v] = {k_: np.empty((n + 1,) + a_.shape[1:]) for k_, a_ in st.items() if k_ != "R_bw"}
                for k_, arr in chassis[v].items():
                    arr[(c0 + 1) // 2:(c1 + 1) // 2] = st[k_][(c0 % 2)::2]
        offsets[v] = off
        off += 2 * n + 1

    # --- runs, longest first (the active runs are then a prefix of the batch)
    order = sorted(range(len(specs)), key=lambda i: -groups[specs[i].speed][1])
    runs = [specs[i] for i in order]
    nr = len(runs)
    n_steps = np.array([groups[s.speed][1] for s in runs])
    boff = np.array([offsets[s.speed] for s in runs])
    dly = np.array([int(round(2 * s.latency / dt)) if s.controller == "a" else 0 for s in runs])
    bmask = np.array([[1.0 if s.controller == "b" else 0.0] for s in runs])
    tau_f = imu.tau
    # the estimate is f + w (u - f): the filter state f for controller (a) with a low-pass, the
    # (delayed, noisy) attitude u itself without one; for (b) u is the true attitude (no delay, no noise)
    w = np.array([[1.0 if (s.controller == "b" or tau_f == 0) else 0.0] for s in runs])
    inv_tau = np.array([[0.0 if (s.controller == "b" or tau_f == 0) else 1.0 / tau_f] for s in runs])
    noise_parts, noff, pos = [], np.zeros(nr, dtype=np.int64), 0
    sigma = math.radians(imu.noise_deg)
    for i, s in enumerate(runs):
        m = n_steps[i] // n_imu + 2
        noise_parts.append(np.random.default_rng(list(s.seed)).standard_normal((m, 2)) * sigma
                           if (s.controller == "a" and sigma > 0) else np.zeros((m, 2)))
        noff[i] = pos
        pos += m
    noise_f = np.concatenate(noise_parts)
    err_off = np.concatenate([[0], np.cumsum(n_steps + 1)[:-1]])
    err_flat = np.zeros(int(np.sum(n_steps + 1)))
    rec = {i: {"y": np.empty((n_steps[i] + 1, 8)), "est": np.empty((n_steps[i] + 1, 2))}
           for i, s in enumerate(runs) if s.record}

    kern = _Kernels(arm.params, swing, nr)
    KpT, KdT = Kp.T.copy(), Kd.T.copy()
    # state, one row per run: q, qd at rest on the reference; the filter on the true attitude
    Q = np.tile(q_ref, (nr, 1))
    QD = np.zeros((nr, 3))
    F = att_f[boff].copy()
    gm = np.empty((nr, 3))
    est_now = np.empty((nr, 2))

    def rhs(q, qd, f, j, k, na):
        ib = boff[:na] + j
        omega, alpha, acc, gt = omega_f[ib], alpha_f[ib], acc_f[ib], g_f[ib]
        u = att_f[boff[:na] + np.maximum(j - dly[:na], 0)] + noise_f[noff[:na] + k // n_imu]
        du = u - f
        est = f + w[:na] * du
        if j == 2 * k:
            est_now[:na] = est
        sp_, cp_ = np.sin(est[:, 0]), np.cos(est[:, 0])
        b0, b1, b2 = -g * sp_, (-g * cp_) * np.sin(est[:, 1]), (-g * cp_) * np.cos(est[:, 1])
        gg = gm[:na]
        gg[:, 0] = cs * b0 + ss * b1
        gg[:, 1] = cs * b1 - ss * b0
        gg[:, 2] = b2
        D, h, G = kern.all_terms(q, qd, gg, na)
        tb = (kern.base_terms(q, qd, omega, alpha, acc, na) if base_terms is None else
              np.ascontiguousarray(base_terms(q, qd, swing, omega, alpha, acc), dtype=float))
        tp = tb if plant_base_terms is None else \
            np.ascontiguousarray(plant_base_terms(q, qd, swing, omega, alpha, acc), dtype=float)
        vv = (q_ref - q) @ KpT - qd @ KdT
        tau = np.matmul(D, vv[:, :, None])[:, :, 0] + h + G + bmask[:na] * tb
        qdd = kern.forward_dynamics(q, qd, tau - tp, gt, na).copy()
        return qd, qdd, du * inv_tau[:na]

    n_max = int(n_steps.max())
    active = np.searchsorted(-n_steps, -np.arange(n_max), side="left")   # runs with n_steps > k
    last = time.monotonic()
    h2, h6 = 0.5 * dt, dt / 6.0
    for k in range(n_max):
        na = int(active[k])
        q, qd, f = Q[:na], QD[:na], F[:na]
        j = 2 * k
        a1, b1_, c1 = rhs(q, qd, f, j, k, na)
        for i, r in rec.items():
            if i < na:
                r["y"][k] = np.concatenate([Q[i], QD[i], F[i]])
                r["est"][k] = est_now[i]
        a2, b2_, c2 = rhs(q + h2 * a1, qd + h2 * b1_, f + h2 * c1, j + 1, k, na)
        a3, b3_, c3 = rhs(q + h2 * a2, qd + h2 * b2_, f + h2 * c2, j + 1, k, na)
        a4, b4_, c4 = rhs(q + dt * a3, qd + dt * b3_, f + dt * c3, j + 2, k, na)
        Q[:na] = q + h6 * (a1 + 2.0 * (a2 + a3) + a4)
        QD[:na] = qd + h6 * (b1_ + 2.0 * (b2_ + b3_) + b4_)
        F[:na] = f + h6 * (c1 + 2.0 * (c2 + c3) + c4)
        d = tip(Q[:na]) - tip_ref
        err_flat[err_off[:na] + k + 1] = np.hypot(d[:, 0], d[:, 1])
        if progress is not None and time.monotonic() - last > 2.0:
            last = time.monotonic()
            progress(k, n_max)
    # the last step of each recorded run (its state stopped changing when the run ended)
    for i, r in rec.items():
        n = n_steps[i]
        r["y"][n] = np.concatenate([Q[i], QD[i], F[i]])
        u = att_f[boff[i] + max(2 * n - dly[i], 0)] + noise_f[noff[i] + n // n_imu]
        r["est"][n] = F[i] + w[i] * (u - F[i])
    if progress is not None:
        progress(n_max, n_max)

    out = [None] * nr
    for i, s in enumerate(runs):
        n = n_steps[i]
        err = err_flat[err_off[i]:err_off[i] + n + 1]
        res = RunResult(spec=s, t=dt * np.arange(n + 1), tip_err=err, metrics=_metrics(err),
                        latency_effective=0.5 * dt * dly[i])
        if s.record:
            res.q, res.qd = rec[i]["y"][:, 0:3], rec[i]["y"][:, 3:6]
            res.estimate = rec[i]["est"]
            res.chassis = chassis[s.speed]
        out[order[i]] = res
    return out


# ----------------------------------------------------------------------------- the study
def first_crossing(speeds, values, threshold):
    """The speed at which ``values`` (increasing speeds) first exceed ``threshold``.

    Linear interpolation between the last grid speed at or below and the first above.  Returns
    (speed or None, note): None with ``'not reached up to V m/s'`` or ``'exceeded at the lowest
    speed V m/s'``.
    """
    s = np.asarray(speeds, dtype=float)
    y = np.asarray(values, dtype=float)
    above = np.flatnonzero(y > threshold)
    if above.size == 0:
        return None, f"not reached up to {s[-1]:g} m/s"
    i = int(above[0])
    if i == 0:
        return None, f"exceeded at the lowest speed {s[0]:g} m/s"
    v = s[i - 1] + (threshold - y[i - 1]) * (s[i] - s[i - 1]) / (y[i] - y[i - 1])
    return float(v), "interpolated"


def traverse_study(arm, profile, *, speeds=SPEEDS, latencies_ms=LATENCIES_MS, ts_speed=1.2, ts_latency_ms=50.0,
                   imu=None, dt=DT, swing=0.0, q_ref=None, seed=0, track_length=TRACK_LENGTH,
                   gauge=TRACK_GAUGE, origin_height=ORIGIN_HEIGHT, base_terms=None, progress=None):
    """Run the map over speed x latency (controller a; b per speed) and the time series.

    Returns a dict: ``map`` (arrays), ``thresholds`` (per latency), ``timeseries`` (RunResults a
    and b at ``ts_speed``, ``ts_latency_ms``), ``q_ref``, ``track``, ``settings``.
    """
    speeds, latencies_ms = list(speeds), list(latencies_ms)
    _check_list("speeds", speeds, 0.0, MAX_SPEED, "m/s", lo_open=True)
    _check_list("latencies_ms", latencies_ms, 0.0, 1000.0, "ms")
    speeds = sorted(float(v) for v in speeds)
    latencies_ms = sorted(float(v) for v in latencies_ms)
    ts_speed = number_in_range("ts_speed", ts_speed, 0.0, MAX_SPEED, lo_open=True, unit="m/s")
    ts_latency_ms = number_in_range("ts_latency_ms", ts_latency_ms, 0.0, 1000.0, unit="ms")
    seed = integer_in_range("seed", seed, 0, 2 ** 63 - 1)
    dt = number_in_range("dt", dt, 1e-5, 0.1, unit="s")
    track_length = number_in_range("track_length", track_length, 0.0, 10.0, lo_open=True, unit="m")
    imu = imu or ImuModel()
    if not isinstance(imu, ImuModel):
        raise ValueError(f"imu: expected an ImuModel, got {type(imu).__name__}")
    q_ref = reference_posture(arm, "airgap", origin_height=origin_height) if q_ref is None else np.asarray(q_ref)
    x_start = profile.start - track_length / 2 - LEAD_M
    x_end = profile.end + track_length / 2
    v_max = max(speeds + [ts_speed])
    # the last step of a run ends at most dt after t(x_end) + settle, at most v dt further on
    track = TrackModel(profile, (x_start - 0.01, x_end + v_max * (SETTLE_S + dt) + 0.05), track_length=track_length,
                       gauge=gauge, origin_height=origin_height)
    specs = []
    for i, v in enumerate(speeds):
        specs.append(RunSpec(v, "b", 0.0, (seed, i, 0)))
        for j, lat in enumerate(latencies_ms):
            specs.append(RunSpec(v, "a", lat / 1000.0, (seed, i, j + 1)))
    n_map = len(specs)
    specs.append(RunSpec(ts_speed, "a", ts_latency_ms / 1000.0, (seed, len(speeds), 1), record=True))
    specs.append(RunSpec(ts_speed, "b", 0.0, (seed, len(speeds), 0), record=True))
    t0 = time.perf_counter()
    res = simulate(arm, track, specs, q_ref, x_start=x_start, x_end=x_end, swing=swing,
                   imu=ImuModel(0.0, imu.bandwidth, imu.noise_deg, imu.rate), dt=dt, base_terms=base_terms,
                   progress=progress)
    wall = time.perf_counter() - t0
    ns, nl = len(speeds), len(latencies_ms)
    p95_a, max_a = np.empty((ns, nl)), np.empty((ns, nl))
    p95_b, max_b = np.empty(ns), np.empty(ns)
    lat_eff = np.empty(nl)
    for k, (spec, r) in enumerate(zip(specs[:n_map], res[:n_map])):
        i = speeds.index(spec.speed)
        if spec.controller == "b":
            p95_b[i], max_b[i] = r.metrics["tip_err_p95_cm"], r.metrics["tip_err_max_cm"]
        else:
            j = int(np.argmin(np.abs(np.array(latencies_ms) - spec.latency * 1000.0)))
            p95_a[i, j], max_a[i, j] = r.metrics["tip_err_p95_cm"], r.metrics["tip_err_max_cm"]
            lat_eff[j] = r.latency_effective
    thresholds = []
    for j, lat in enumerate(latencies_ms):
        row = {"latency_ms": lat}
        for metric, arr in (("p95", p95_a), ("max", max_a)):
            row[metric] = {}
            for thr in THRESHOLDS_CM:
                v, note = first_crossing(speeds, arr[:, j], thr)
                row[metric][f"{thr:g}cm"] = {"speed_m_s": v, "note": note}
        thresholds.append(row)
    return {"map": {"speeds_m_s": speeds, "latencies_ms": latencies_ms, "latency_effective_s": lat_eff,
                    "p95_a_cm": p95_a, "max_a_cm": max_a, "p95_b_cm": p95_b, "max_b_cm": max_b},
            "thresholds": thresholds, "timeseries": {"a": res[n_map], "b": res[n_map + 1]},
            "q_ref": q_ref, "tip_ref": arm.tool_point(q_ref), "track": track, "x_start": x_start,
            "x_end": x_end, "simulate_seconds": wall,
            "steps": int(sum(len(r.t) - 1 for r in res)), "runs": len(res)}


# ----------------------------------------------------------------------------- output
def _fmt_speed(entry):
    v = entry["speed_m_s"]
    if v is not None:
        return f"{v:.2f}"
    bound = entry["note"].split()[-2]    # '... up to V m/s' / '... lowest speed V m/s'
    return f"> {bound}" if entry["note"].startswith("not reached") else f"< {bound}"


def summary_markdown(study, settings):
    """The threshold table and the context of a study, as markdown."""
    m = study["map"]
    prof = settings["profile"]
    lines = [f"# slopesim traverse: {prof['description']}", "",
             f"Controller (a): the paper's parked static-slope model with the IMU attitude "
             f"(bandwidth {settings['imu']['bandwidth_hz']} Hz, noise {settings['imu']['noise_deg_per_sample']:g} deg "
             f"per sample at {settings['imu']['rate_hz']:g} Hz, latency per column); controller (b): the full "
             "moving-base model with the true attitude and base motion.  Tip error = |tool point(q) - "
             "tool point(q_ref)| in the swing frame, p95 and max over the run.", "",
             f"Posture q_ref = ({', '.join(f'{v:.2f}' for v in np.degrees(study['q_ref']))}) deg, tool point "
             f"({study['tip_ref'][0]:.3f}, {study['tip_ref'][1]:.3f}) m in the swing frame; swing "
             f"{settings['swing_deg']:g} deg; RK4 step {settings['dt_s'] * 1000:g} ms; speeds "
             f"{', '.join(f'{v:g}' for v in m['speeds_m_s'])} m/s.", "",
             "Speed [m/s] at which (a) first exceeds the tip-error level (linear interpolation between grid "
             "speeds; '> v': not reached on the grid, '< v': already above at its lowest speed):", "",
             "| IMU latency [ms] | p95 > 0.5 cm | p95 > 1 cm | max > 0.5 cm | max > 1 cm |",
             "|---|---|---|---|---|"]
    for row in study["thresholds"]:
        cells = [_fmt_speed(row[mt][f"{thr:g}cm"]) for mt in ("p95", "max") for thr in THRESHOLDS_CM]
        lines.append(f"| {row['latency_ms']:g} | " + " | ".join(cells) + " |")
    lines += ["", f"Controller (b): largest tip error over all speeds {max(m['max_b_cm']):.2e} cm "
                  "(its model is the plant's, so 0 by construction: the reference, not a check of the model).", "",
              f"E20 travel speeds: {E20_TRAVEL_SPEEDS[0]:.2f} and {E20_TRAVEL_SPEEDS[1]:.2f} m/s (2.4 and 4.3 km/h).",
              ""]
    return "\n".join(lines)


def _figures(study, settings):
    import io

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    def png(fig):
        buf = io.BytesIO()
        fig.savefig(buf, format="png", dpi=110)
        plt.close(fig)
        return buf.getvalue()

    out = {}
    a, b = study["timeseries"]["a"], study["timeseries"]["b"]
    fig, (ax0, ax1) = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True)
    ch = a.chassis
    ax0.plot(a.t, np.degrees(ch["pitch"]), label="pitch (true)")
    ax0.plot(a.t, np.degrees(ch["roll"]), label="roll (true)")
    ax0.plot(a.t, np.degrees(a.estimate[:, 0]), "--", label="pitch (IMU, controller a)")
    ax0.plot(a.t, np.degrees(a.estimate[:, 1]), ":", label="roll (IMU, controller a)")
    ax0.set_ylabel("chassis attitude [deg]")
    ax0.legend(fontsize=8)
    ax0.grid(alpha=0.3)
    ax0.set_title(f"{settings['profile']['name']}: {a.spec.speed:g} m/s, IMU latency {a.spec.latency * 1000:g} ms")
    ax1.semilogy(a.t, np.maximum(a.tip_err * 100, 1e-12), label="(a) parked static-slope model + IMU")
    ax1.semilogy(b.t, np.maximum(b.tip_err * 100, 1e-12), label="(b) full moving-base model (0 drawn at 1e-12)")
    for thr in THRESHOLDS_CM:
        ax1.axhline(thr, color="grey", lw=0.8, ls="--")
    ax1.set_xlabel("time [s]")
    ax1.set_ylabel("tip error [cm]")
    ax1.legend(fontsize=8)
    ax1.grid(alpha=0.3, which="both")
    fig.tight_layout()
    out["timeseries.png"] = png(fig)

    m = study["map"]
    sp, lat = np.asarray(m["speeds_m_s"]), np.asarray(m["latencies_ms"])
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.6))
    for ax, key, title in ((axes[0], "p95_a_cm", "tip error p95"), (axes[1], "max_a_cm", "tip error max")):
        z = np.asarray(m[key]).T   # (latency, speed)
        mesh = ax.pcolormesh(sp, lat, z, shading="nearest", cmap="viridis")
        mesh.set_gid(key)
        cb = fig.colorbar(mesh, ax=ax)
        cb.set_label(f"{title} of (a) [cm]")
        if len(sp) > 1 and len(lat) > 1 and np.nanmax(z) > min(THRESHOLDS_CM):
            cs = ax.contour(sp, lat, z, levels=[t for t in THRESHOLDS_CM if np.nanmin(z) < t < np.nanmax(z)],
                            colors="white", linewidths=1.2)
            ax.clabel(cs, fmt="%g cm", fontsize=8)
        for v in E20_TRAVEL_SPEEDS:
            ax.axvline(v, color="red", lw=0.8, ls=":")
        ax.set_xlabel("track speed [m/s] (red: E20 travel speeds)")
        ax.set_ylabel("IMU latency [ms]")
        ax.set_title(f"{settings['profile']['name']}: {title}, controller (a)")
    fig.tight_layout()
    out["map.png"] = png(fig)
    return out


def run_traverse(out, *, params=None, profile="ramp", profile_csv=None, quick=False, speeds=None, latencies_ms=None,
                 ts_speed=1.2, ts_latency_ms=50.0, imu_bandwidth=10.0, imu_noise_deg=0.05, imu_rate=200.0, dt=DT,
                 swing_deg=0.0, posture="airgap", air_gap=AIR_GAP, iso_class="C", rough_length=10.0, seed=0,
                 progress=None):
    """Run the study and write its result folder ``out`` as a unit (see :func:`add_parsers`).

    Returns (study, markdown)."""
    from .params import load_params
    from .results import (atomic_write_bytes, atomic_write_csv, atomic_write_json, atomic_write_text,
                          check_result_folder, provenance, replace_folder)
    prm = load_params(params)
    try:   # the figures need it: fail now, not after the computation
        import matplotlib  # noqa: F401
    except ImportError:
        raise RuntimeError("slopesim traverse needs matplotlib for the figures (pip install matplotlib)") from None
    speeds = list(QUICK_SPEEDS if quick else SPEEDS) if speeds is None else list(speeds)
    latencies_ms = list(QUICK_LATENCIES_MS if quick else LATENCIES_MS) if latencies_ms is None else list(latencies_ms)
    _check_list("--speeds", speeds, 0.0, MAX_SPEED, "m/s", lo_open=True)
    _check_list("--latencies", latencies_ms, 0.0, 1000.0, "ms")
    imu = ImuModel(ts_latency_ms / 1000.0, imu_bandwidth, imu_noise_deg, imu_rate)
    prof = read_profile_csv(profile_csv) if profile_csv is not None else \
        builtin_profile(profile, seed=seed, iso_class=iso_class, rough_length=rough_length)
    arm = ArmModel(prm, backend="c")
    q_ref = reference_posture(arm, posture, **({"gap": air_gap} if posture == "airgap" else {}))
    outdir = check_result_folder(out, command="traverse")
    t0 = time.perf_counter()
    study = traverse_study(arm, prof, speeds=speeds, latencies_ms=latencies_ms, ts_speed=ts_speed,
                           ts_latency_ms=ts_latency_ms, imu=imu, dt=dt, swing=math.radians(swing_deg), q_ref=q_ref,
                           seed=seed, progress=progress)
    compute = time.perf_counter() - t0
    settings = {
        "profile": {"name": prof.name, "description": prof.description, "csv": None if profile_csv is None
                    else str(profile_csv), "start_m": prof.start, "end_m": prof.end, **prof.info},
        "track_model": {"track_length_m": TRACK_LENGTH, "gauge_m": TRACK_GAUGE, "origin_height_m": ORIGIN_HEIGHT,
                        "grid_step_m": float(study["track"].x[1] - study["track"].x[0]),
                        "x_start_m": study["x_start"], "x_end_m": study["x_end"], "settle_s": SETTLE_S},
        "imu": imu.as_dict(), "dt_s": dt, "integrator": "classical RK4, fixed step", "Kp": PAPER_KP, "Kd": PAPER_KD,
        "swing_deg": swing_deg, "posture": posture, "air_gap_m": air_gap if posture == "airgap" else None,
        "q_ref_deg": np.degrees(study["q_ref"]).tolist(), "tool_point_ref_m": study["tip_ref"].tolist(),
        "speeds_m_s": study["map"]["speeds_m_s"], "latencies_ms": study["map"]["latencies_ms"],
        "latency_effective_ms": (1000 * study["map"]["latency_effective_s"]).tolist(),
        "timeseries": {"speed_m_s": ts_speed, "latency_ms": ts_latency_ms},
        "thresholds_cm": list(THRESHOLDS_CM), "quick": quick,
    }
    md = summary_markdown(study, settings)
    figures = _figures(study, settings)
    prov = provenance(prm, {"imu_noise": f"numpy.random.default_rng([{seed}, speed index, latency index + 1])",
                            "rough_profile": f"numpy.random.default_rng([{seed}, track])", "seed": seed},
                      {"command": "traverse", "quick": quick, "options": settings, "compute_seconds": compute,
                       "runs": study["runs"], "rk4_steps": study["steps"]})
    m = study["map"]
    thresholds = {"thresholds_cm": list(THRESHOLDS_CM), "interpolation": "linear in speed between grid speeds",
                  "controller": "a (parked static-slope model + IMU)", "per_latency": study["thresholds"],
                  "profile": prof.name}
    a, b = study["timeseries"]["a"], study["timeseries"]["b"]

    def write(d):
        ch = a.chassis
        atomic_write_csv(d / "timeseries.csv",
                         ["t_s", "x_m", "pitch_deg", "roll_deg", "pitch_imu_deg", "roll_imu_deg",
                          "tip_err_a_m", "tip_err_b_m"],
                         [(float(t), float(x), float(p), float(r), float(pi), float(ri), float(ea), float(eb))
                          for t, x, p, r, pi, ri, ea, eb in zip(a.t, ch["x"], np.degrees(ch["pitch"]),
                                                                np.degrees(ch["roll"]), np.degrees(a.estimate[:, 0]),
                                                                np.degrees(a.estimate[:, 1]), a.tip_err, b.tip_err)])
        rows = []
        for i, v in enumerate(m["speeds_m_s"]):
            for j, lat in enumerate(m["latencies_ms"]):
                rows.append((float(v), float(lat), float(m["p95_a_cm"][i, j]), float(m["max_a_cm"][i, j]),
                             float(m["p95_b_cm"][i]), float(m["max_b_cm"][i])))
        atomic_write_csv(d / "map.csv", ["speed_m_s", "latency_ms", "tip_err_p95_a_cm", "tip_err_max_a_cm",
                                         "tip_err_p95_b_cm", "tip_err_max_b_cm"], rows)
        atomic_write_json(d / "thresholds.json", thresholds)
        atomic_write_text(d / "summary.md", md)
        for name, data in figures.items():
            atomic_write_bytes(d / name, data)
        atomic_write_json(d / "provenance.json", prov)   # the marker of a result folder: last

    replace_folder(outdir, write)
    return study, md


def _check_list(name, values, lo, hi, unit, lo_open=False):
    if not values:
        raise ValueError(f"{name}: expected at least one value")
    if len(values) > 40:
        raise ValueError(f"{name}: at most 40 values, got {len(values)}")
    for v in values:
        if isinstance(v, (bool, np.bool_)) or not isinstance(v, numbers.Real):
            raise ValueError(f"{name}: expected numbers, got {v!r}")
        if not (math.isfinite(v) and (lo < v if lo_open else lo <= v) and v <= hi):
            raise ValueError(f"{name}: {v:g} is outside {'(' if lo_open else '['}{lo:g}, {hi:g}] {unit}")
    if len(set(values)) != len(values):
        raise ValueError(f"{name}: values must be distinct, got {', '.join(f'{v:g}' for v in values)}")


# ----------------------------------------------------------------------------- CLI
def _number_list(name):
    import argparse

    def parse(text):
        try:
            vals = [float(v) for v in text.split(",") if v.strip()]
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name}: expected comma-separated numbers, got {text!r}") from None
        if not vals:
            raise argparse.ArgumentTypeError(f"{name}: expected comma-separated numbers, got {text!r}")
        return vals
    return parse


def _bandwidth(text):
    import argparse
    if text.strip().lower() in ("inf", "none", "off"):
        return math.inf
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--imu-bandwidth: expected a number [Hz] or 'inf', got {text!r}") from None
    if not (math.isfinite(v) and 0.01 <= v <= 1000.0):
        raise argparse.ArgumentTypeError(f"--imu-bandwidth: must be in [0.01, 1000] Hz or 'inf' (no low-pass), "
                                         f"got {text!r}")
    return v


def add_parsers(sub):
    """Register ``slopesim traverse``."""
    from .cli import _finite, _integer
    tr = sub.add_parser(
        "traverse", help="moving chassis: tip error of the parked static-slope model vs speed and IMU latency",
        description="The chassis drives over a terrain profile (suspension-free track model); the arm holds the "
                    "sensor at a constant posture with computed-torque control using (a) the paper's parked "
                    "static-slope model with an IMU attitude (latency, bandwidth, noise) or (b) the full moving-base "
                    "model. Writes the tip error vs time, the map over speed and IMU latency and the speeds at which "
                    "(a) first exceeds 0.5 and 1 cm into --out (replaced as a unit). docs/TRAVERSE.md.")
    src = tr.add_mutually_exclusive_group()
    src.add_argument("--profile", choices=BUILTIN_PROFILES, default="ramp",
                     help="built-in terrain: ramp (pitch 0 -> 15 deg over 3 m, default), side-slope (roll 0 -> 10 deg "
                          "over 3 m), rough (ISO 8608 random roughness, --iso-class, --rough-length, --seed)")
    src.add_argument("--profile-csv", metavar="FILE",
                     help="your terrain: CSV with the header distance_m,pitch_deg,roll_deg (horizontal distance, "
                          "ground pitch and roll; distance increasing, |angles| <= 30 deg)")
    tr.add_argument("--out", default="results/traverse", metavar="DIR",
                    help="result folder (default results/traverse), replaced as a unit")
    tr.add_argument("--quick", action="store_true",
                    help=f"smaller map: speeds {','.join(f'{v:g}' for v in QUICK_SPEEDS)} m/s, latencies "
                         f"{','.join(f'{v:g}' for v in QUICK_LATENCIES_MS)} ms")
    tr.add_argument("--speeds", type=_number_list("--speeds"), metavar="V,V,...",
                    help=f"map speeds [m/s] in (0, {MAX_SPEED:g}] (default {','.join(f'{v:g}' for v in SPEEDS)})")
    tr.add_argument("--latencies", type=_number_list("--latencies"), metavar="MS,MS,...",
                    help=f"map IMU latencies [ms] in [0, 1000] (default {','.join(f'{v:g}' for v in LATENCIES_MS)})")
    tr.add_argument("--speed", type=_finite("--speed", 0.01, MAX_SPEED), default=1.2, metavar="V",
                    help="speed of the time series [m/s] (default 1.2, the E20's 4.3 km/h)")
    tr.add_argument("--latency", type=_finite("--latency", 0.0, 1000.0), default=50.0, metavar="MS",
                    help="IMU latency of the time series [ms] (default 50)")
    tr.add_argument("--imu-bandwidth", type=_bandwidth, default=10.0, metavar="HZ",
                    help="IMU estimate low-pass bandwidth [Hz] (first order; default 10; 'inf': none)")
    tr.add_argument("--imu-noise", type=_finite("--imu-noise", 0.0, 5.0), default=0.05, metavar="DEG",
                    help="white noise on pitch and roll per IMU sample [deg] (default 0.05)")
    tr.add_argument("--imu-rate", type=_finite("--imu-rate", 1.0, 10000.0), default=200.0, metavar="HZ",
                    help="IMU sample rate [Hz] (default 200; its period must be a whole number of --dt steps)")
    tr.add_argument("--dt", type=_finite("--dt", 1e-4, 0.01), default=DT, metavar="S",
                    help="RK4 step [s] in [1e-4, 0.01] (default 0.001)")
    tr.add_argument("--swing", type=_finite("--swing", -180.0, 180.0), default=0.0, metavar="DEG",
                    help="locked swing angle [deg] (default 0: the arm forward)")
    tr.add_argument("--posture", choices=("airgap", "midrange"), default="airgap",
                    help=f"q_ref: airgap (tool point --air-gap above the ground at {AIR_GAP_REACH:g} m reach, "
                         "default) or midrange (the paper's (35, -50, 10) deg)")
    tr.add_argument("--air-gap", type=_finite("--air-gap", 0.0, 1.0), default=AIR_GAP, metavar="M",
                    help=f"sensor height above the track contact plane for --posture airgap [m] (default {AIR_GAP:g})")
    tr.add_argument("--iso-class", choices=tuple(ISO8608_GD0), default="C",
                    help="ISO 8608 roughness class of --profile rough (default C)")
    tr.add_argument("--rough-length", type=_finite("--rough-length", 3.0, 200.0), default=10.0, metavar="M",
                    help="length of --profile rough [m] (default 10)")
    tr.add_argument("--seed", type=_integer("--seed", 0), default=0, help="seed of the IMU noise and the rough profile")
    tr.add_argument("--params", metavar="FILE", help="parameter TOML (default: shipped E20 set)")
    tr.set_defaults(run=_cli)


class _Progress:
    def __init__(self):
        self.t0 = time.monotonic()

    def __call__(self, k, n):
        el = time.monotonic() - self.t0
        frac = k / n if n else 1.0
        eta = el * (1 - frac) / frac if frac > 0 else float("nan")
        print(f"traverse: step {k:,} of {n:,} ({100 * frac:.0f} % done, {el:.0f} s, about {eta:.0f} s left)",
              file=sys.stderr, flush=True)


def _cli(args):
    print(f"traverse: {'quick ' if args.quick else ''}map on the "
          f"{'CSV ' + args.profile_csv if args.profile_csv else args.profile} profile", file=sys.stderr, flush=True)
    _, md = run_traverse(args.out, params=args.params, profile=args.profile, profile_csv=args.profile_csv,
                         quick=args.quick, speeds=args.speeds, latencies_ms=args.latencies, ts_speed=args.speed,
                         ts_latency_ms=args.latency, imu_bandwidth=args.imu_bandwidth, imu_noise_deg=args.imu_noise,
                         imu_rate=args.imu_rate, dt=args.dt, swing_deg=args.swing, posture=args.posture,
                         air_gap=args.air_gap, iso_class=args.iso_class, rough_length=args.rough_length,
                         seed=args.seed, progress=_Progress())
    print(md)
    print(f"results written to {str(args.out).rstrip('/')}/")
