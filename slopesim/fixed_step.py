"""Fixed-step 1 kHz computed-torque simulation: the Python twin of ``examples/c/ctc_controller.c``.

:mod:`slopesim.tracking` integrates the closed loop with adaptive RK45, the
torque being a continuous function of the state (paper Sec. 2.6).  This
module runs the loop the way a digital controller runs it, exactly as the C
example does, so the two can be compared number for number
(``tests/test_ctc_example.py``):

- every control cycle (:data:`DT` = 1 ms) the controller samples the plant
  state, evaluates eq. 6 once (:func:`slopesim.tracking.computed_torque`) and
  holds that torque over the cycle (zero-order hold);
- the plant -- the nominal arm on a :data:`PITCH_TRUE_DEG` = 10 deg pitch
  slope -- is advanced by one classical RK4 step of length :data:`DT`
  (:func:`rk4_step`);
- two controllers drive identical plants: ``flat_ground`` (internal gravity
  model on level ground for ever) and ``slope_aware`` (gravity from the
  chassis attitude estimate of :func:`attitude_estimate_stream`, refreshed --
  the gravity-only update, Lemma 1 -- whenever the estimate changes);
- the reference is the paper's minimum-jerk sweep and the errors are those
  of :func:`slopesim.tracking.tracking_metrics`, on the samples
  t = 0, DT, ..., n DT.

The arithmetic follows the C file operation by operation (angles converted
as ``deg * (pi / 180)``, the same RK4 stage order, the same estimator
recursion), so the two agree to rounding.  Both controllers are simulated
together: every model evaluation is one batch call of two states.

Example
-------
>>> from slopesim import ArmModel
>>> from slopesim.fixed_step import simulate_fixed_step
>>> res = simulate_fixed_step(ArmModel(backend="c"))             # doctest: +SKIP
>>> res["flat_ground"].metrics["tip_err_max_cm"]                   # doctest: +SKIP
0.5365...
"""

import math
from dataclasses import dataclass, field

import numpy as np

from ._validate import as_finite_array
from .model import NQ, ArmModel
from .tracking import (PAPER_KD, PAPER_KP, PAPER_PITCH_DEG, PAPER_Q_END_DEG, PAPER_Q_START_DEG,
                       PAPER_T, computed_torque, gain_matrix, minimum_jerk, tracking_errors,
                       tracking_metrics)

__all__ = [
    "DT",
    "PITCH_TRUE_DEG",
    "ROLL_TRUE_DEG",
    "SWING",
    "IMU_DECIMATION",
    "IMU_ALPHA",
    "IMU_LSB_DEG",
    "PITCH_EST0_DEG",
    "ROLL_EST0_DEG",
    "QUICK_DURATION",
    "MODELS",
    "deg_to_rad",
    "cycles_for",
    "attitude_estimate_stream",
    "rk4_step",
    "FixedStepResult",
    "simulate_fixed_step",
]

DT = 1e-3
"""Control period = plant integration step [s] (1 kHz)."""
PITCH_TRUE_DEG = PAPER_PITCH_DEG
"""True chassis pitch of the plant [deg] (10 deg nose-up)."""
ROLL_TRUE_DEG = 0.0
"""True chassis roll of the plant [deg]."""
SWING = 0.0
"""Swing angle of the arm relative to the chassis [rad]."""
IMU_DECIMATION = 10
"""Control cycles per attitude estimate (10 -> estimates at 100 Hz)."""
IMU_ALPHA = 0.05
"""Attitude-filter gain per estimate (first-order lag, time constant -10 ms / ln 0.95 = 195 ms)."""
IMU_LSB_DEG = 0.01
"""Resolution of the reported attitude angles [deg]."""
PITCH_EST0_DEG = 9.0
"""Pitch estimate at t = 0 [deg]: 1 deg low (the paper's IMU error of Table 6)."""
ROLL_EST0_DEG = 0.5
"""Roll estimate at t = 0 [deg]: a spurious 0.5 deg."""
QUICK_DURATION = 0.5
"""Simulated time of the C example's ``--quick`` [s]."""
MODELS = ("flat_ground", "slope_aware")
"""The two internal gravity models, in the order of the batch rows."""

_DEG = math.pi / 180.0  # the C file's DEG = PI / 180.0


def deg_to_rad(x):
    """``x * (pi / 180)``: degrees to radians with the C example's rounding.

    (:func:`numpy.radians` may round differently in the last bit.)
    """
    return np.asarray(x, dtype=float) * _DEG


def cycles_for(duration, dt=DT):
    """Number of control cycles in ``duration`` seconds: ``floor(duration / dt + 0.5)``.

    Raises
    ------
    ValueError
        Non-finite or non-positive ``duration`` or ``dt``, or fewer than one cycle.
    """
    duration = float(as_finite_array("duration", duration))
    dt = float(as_finite_array("dt", dt))
    if not (duration > 0 and dt > 0):
        raise ValueError(f"duration, dt: must be > 0 s, got {duration:g} and {dt:g}")
    n = math.floor(duration / dt + 0.5)
    if n < 1:
        raise ValueError(f"duration: {duration:g} s is less than one {dt:g} s cycle")
    return n


def _quantize(x, lsb):
    return math.floor(x / lsb + 0.5) * lsb


def attitude_estimate_stream(n_cycles):
    """The chassis attitude estimate the controller sees in each control cycle.

    A deterministic stand-in for an IMU attitude filter (identical to
    ``attitude_estimator`` in the C example).  A new estimate arrives every
    :data:`IMU_DECIMATION` cycles (100 Hz), at cycles 0, 10, 20, ...  The
    filter starts at (:data:`PITCH_EST0_DEG`, :data:`ROLL_EST0_DEG`); each
    later estimate moves it by the fraction :data:`IMU_ALPHA` towards the
    static truth (:data:`PITCH_TRUE_DEG`, :data:`ROLL_TRUE_DEG`), and the
    reported angles are the filter state rounded to :data:`IMU_LSB_DEG`, so
    they stop changing once the filter has converged (after about 1 s).

    Parameters
    ----------
    n_cycles : int
        Number of control cycles, >= 0.

    Returns
    -------
    pitch_deg, roll_deg : ndarray, shape (n_cycles,)
        Latest reported estimate in each cycle [deg].
    new : ndarray of bool, shape (n_cycles,)
        True in the cycles in which a new estimate arrived.
    """
    if isinstance(n_cycles, bool) or not isinstance(n_cycles, (int, np.integer)) or n_cycles < 0:
        raise ValueError(f"n_cycles: expected an integer >= 0, got {n_cycles!r}")
    pitch_out = np.empty(n_cycles)
    roll_out = np.empty(n_cycles)
    new = np.zeros(n_cycles, dtype=bool)
    pitch, roll = PITCH_EST0_DEG, ROLL_EST0_DEG
    p_out, r_out = _quantize(pitch, IMU_LSB_DEG), _quantize(roll, IMU_LSB_DEG)
    for k in range(n_cycles):
        if k % IMU_DECIMATION == 0:
            if k > 0:
                pitch += IMU_ALPHA * (PITCH_TRUE_DEG - pitch)
                roll += IMU_ALPHA * (ROLL_TRUE_DEG - roll)
            p_out, r_out = _quantize(pitch, IMU_LSB_DEG), _quantize(roll, IMU_LSB_DEG)
            new[k] = True
        pitch_out[k] = p_out
        roll_out[k] = r_out
    return pitch_out, roll_out, new


def rk4_step(arm, q, qd, tau, g_s, dt=DT, p=None):
    """One classical RK4 step of the plant under a constant torque (zero-order hold).

    x' = f(x) = (qd, D^-1 (tau - h - G)) with stages at 0, dt/2, dt/2, dt and
    weights (1, 2, 2, 1) / 6, in the C example's order of operations.

    Parameters
    ----------
    arm : ArmModel
        Evaluates the forward dynamics.
    q, qd : ndarray, shape (3,) or (N, 3)
        Plant state [rad, rad/s].
    tau : ndarray, same shape as ``q``
        Joint torque held over the step [N m].
    g_s : array_like, shape (3,) or (N, 3)
        True gravity in the swing frame [m/s^2].
    dt : float
        Step [s].
    p : array_like, shape (14,), optional
        Plant parameters; default ``arm.p``.

    Returns
    -------
    q, qd : ndarray
        State after the step, same shapes.
    """
    a = (0.0, 0.5 * dt, 0.5 * dt, dt)
    kq, kqd = [], []
    for s in range(4):
        qs = q if s == 0 else q + a[s] * kq[-1]
        qds = qd if s == 0 else qd + a[s] * kqd[-1]
        kq.append(qds)
        kqd.append(arm.forward_dynamics(qs, qds, tau, g_s, p))
    w = dt / 6.0
    return (q + w * (kq[0] + 2.0 * kq[1] + 2.0 * kq[2] + kq[3]),
            qd + w * (kqd[0] + 2.0 * kqd[1] + 2.0 * kqd[2] + kqd[3]))


@dataclass(frozen=True)
class FixedStepResult:
    """Time series and metrics of one controller in :func:`simulate_fixed_step`.

    Attributes
    ----------
    t : ndarray, shape (n + 1,)
        Sample times k DT [s].
    q, qd : ndarray, shape (n + 1, 3)
        Plant state at the samples [rad, rad/s].
    q_d : ndarray, shape (n + 1, 3)
        Reference at the samples [rad].
    tau : ndarray, shape (n, 3)
        Torque held over each cycle [N m].
    model_pitch_deg, model_roll_deg : ndarray, shape (n,)
        Attitude behind the model's gravity in each cycle [deg].
    gravity_updates : int
        Number of gravity-only updates (changes of the model's g^S).
    errors : dict of ndarray
        :func:`slopesim.tracking.tracking_errors` on the samples.
    metrics : dict
        :func:`slopesim.tracking.tracking_metrics`; the C example reports
        ``joint_err_elementwise_max_deg``, ``joint_err_elementwise_rms_deg``,
        ``tip_err_max_cm``, ``tip_err_rms_cm`` and ``tip_err_final_cm``.
    settings : dict
        Step, duration, gains, attitude stream and parameters used.
    """

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    q_d: np.ndarray
    tau: np.ndarray
    model_pitch_deg: np.ndarray
    model_roll_deg: np.ndarray
    gravity_updates: int
    errors: dict
    metrics: dict
    settings: dict = field(default_factory=dict)


def simulate_fixed_step(arm=None, duration=PAPER_T, dt=DT):
    """Simulate the C example's fixed-step loop for both internal gravity models.

    Parameters
    ----------
    arm : ArmModel, optional
        Evaluates model and plant (nominal parameters ``arm.p`` for both);
        default ``ArmModel(backend="c")``, the compiled code the C example
        links.
    duration : float
        Simulated time [s], rounded to whole cycles (:func:`cycles_for`);
        the reference is the paper's T = 5 s sweep (held at its end posture
        after T).
    dt : float
        Control period and RK4 step [s].

    Returns
    -------
    dict of str -> FixedStepResult
        Keyed by :data:`MODELS`.

    Raises
    ------
    ValueError
        ``arm`` not an ArmModel, bad ``duration`` or ``dt``.
    """
    if arm is None:
        arm = ArmModel(backend="c")
    if not isinstance(arm, ArmModel):
        raise ValueError(f"arm: expected an ArmModel, got {type(arm).__name__}")
    n = cycles_for(duration, dt)
    dt = float(dt)
    Kp, Kd = gain_matrix("Kp", PAPER_KP), gain_matrix("Kd", PAPER_KD)
    q_start, q_end = deg_to_rad(PAPER_Q_START_DEG), deg_to_rad(PAPER_Q_END_DEG)
    t = np.arange(n + 1) * dt
    q_d, qd_d, qdd_d = minimum_jerk(t, q_start, q_end, PAPER_T)

    g_plant = arm.gravity_vector(PITCH_TRUE_DEG * _DEG, ROLL_TRUE_DEG * _DEG, SWING)
    pitch_est, roll_est, new = attitude_estimate_stream(n)

    n_models = len(MODELS)
    slope = MODELS.index("slope_aware")
    # model attitude [rad] per row; both start on level ground (the C ctc_init)
    attitude = [(0.0, 0.0)] * n_models
    g_model = np.array([arm.gravity_vector(0.0, 0.0, SWING)] * n_models)
    updates = [0] * n_models
    model_att = np.zeros((n, n_models, 2))

    q = np.tile(q_start, (n_models, 1))
    qd = np.zeros((n_models, NQ))
    q_hist = np.empty((n + 1, n_models, NQ))
    qd_hist = np.empty((n + 1, n_models, NQ))
    tau_hist = np.empty((n, n_models, NQ))
    for k in range(n):
        q_hist[k], qd_hist[k] = q, qd
        if new[k]:  # the gravity-only update of the slope-aware model
            att = (float(pitch_est[k]) * _DEG, float(roll_est[k]) * _DEG)
            if att != attitude[slope]:
                attitude[slope] = att
                g_model[slope] = arm.gravity_vector(att[0], att[1], SWING)
                updates[slope] += 1
        model_att[k] = attitude
        tau = computed_torque(arm, q, qd, q_d[k], qd_d[k], qdd_d[k], Kp, Kd, g_model)
        tau_hist[k] = tau
        q, qd = rk4_step(arm, q, qd, tau, g_plant, dt)
    q_hist[n], qd_hist[n] = q, qd

    settings = {"dt_s": dt, "cycles": n, "duration_s": n * dt, "T_s": PAPER_T, "Kp": PAPER_KP,
                "Kd": PAPER_KD, "g": arm.params.g, "q_start_deg": list(PAPER_Q_START_DEG),
                "q_end_deg": list(PAPER_Q_END_DEG), "pitch_true_deg": PITCH_TRUE_DEG,
                "roll_true_deg": ROLL_TRUE_DEG, "imu_decimation": IMU_DECIMATION,
                "imu_alpha": IMU_ALPHA, "imu_lsb_deg": IMU_LSB_DEG,
                "pitch_est0_deg": PITCH_EST0_DEG, "roll_est0_deg": ROLL_EST0_DEG,
                "params": arm.p.tolist(), "backend": arm.backend.name}
    results = {}
    for i, name in enumerate(MODELS):
        errors = tracking_errors(arm, q_hist[:, i], q_d, arm.p)
        results[name] = FixedStepResult(
            t=t, q=q_hist[:, i].copy(), qd=qd_hist[:, i].copy(), q_d=q_d, tau=tau_hist[:, i].copy(),
            model_pitch_deg=model_att[:, i, 0] / _DEG, model_roll_deg=model_att[:, i, 1] / _DEG,
            gravity_updates=updates[i], errors=errors, metrics=tracking_metrics(errors),
            settings=settings)
    return results
