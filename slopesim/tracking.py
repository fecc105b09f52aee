"""Computed-torque tracking on a static slope (paper Sec. 2.6, Table 6, Figure 5).

The controller (paper eq. 6) uses an *internal model* (subscript m: its own
parameter vector ``p_model`` and gravity vector ``g_model``)::

    tau = D_m(q) (qdd_d + Kd e_dot + Kp e) + h_m(q, qd) + G_m(q; g_model),
    e = q_d - q,

and drives a *plant* (the true arm: ``p_plant`` on gravity ``g_plant``)::

    qdd = D_p(q)^-1 (tau - h_p(q, qd) - G_p(q; g_plant)).

With a perfect model (``p_model == p_plant``, ``g_model == g_plant``) the
closed loop is e_ddot + Kd e_dot + Kp e = 0 exactly; every deviation from that
is model mismatch (or integrator error).

The reference is the fifth-order minimum-jerk interpolation between two
postures (:func:`minimum_jerk`).  The paper's case (:data:`PAPER_Q_START_DEG`
to :data:`PAPER_Q_END_DEG` in T = 5 s, Kp = 400 I, Kd = 40 I, plant on a 10 deg
pitch slope, RK45 with rtol 1e-8, atol 1e-10, max step 0.01 s) is the default
of :func:`simulate_tracking`.  The simulation covers t in [0, T] (the 5 s sweep)
unless ``t_final`` asks for more, and the error metrics are evaluated on a
uniform 1 ms grid through ``solve_ivp``'s ``t_eval`` (i.e. RK45's own
4th-order dense interpolant inside each accepted step).

Backends (the package-wide ``backend=`` switch): ``backend='c'`` (default)
runs the reference, controller, plant and a port of SciPy's RK45 in one call
of the native module (``slopesim/csrc/ctc_sim.c``, ~1 ms of integration, ~3 ms
with the metrics); ``backend='reference'`` is ``solve_ivp`` over a Python
right-hand side calling ``arm`` (~0.3 s for the paper's 5 s run, dominated by
per-call Python overhead).  Both take the same steps; results agree to
rounding (see ``simulate_tracking``).

Table 6 scenarios (:func:`table6_scenarios`, run by :func:`run_scenarios`)
perturb the *plant*; the internal model keeps the nominal parameters and, except
for the IMU row and the flat-ground comparison, the true slope gravity.

Example
-------
>>> from slopesim import ArmModel
>>> from slopesim.tracking import run_scenarios
>>> results = run_scenarios(ArmModel(backend="c"))          # doctest: +SKIP
>>> results["flat_ground"].metrics["tip_err_max_cm"]         # doctest: +SKIP
"""

import math
import time
import warnings
from dataclasses import dataclass, field

import numpy as np
from scipy.integrate import solve_ivp

from . import native
from .backends import check_backend
from ._validate import as_finite_array, positive_number
from .attitude import gravity_swing_from_pitch_roll
from .model import NP, NQ, ArmModel
from .params import LINKS, PARAM_NAMES, ArmParams

__all__ = [
    "PAPER_Q_START_DEG",
    "PAPER_Q_END_DEG",
    "PAPER_T",
    "PAPER_KP",
    "PAPER_KD",
    "PAPER_PITCH_DEG",
    "minimum_jerk",
    "gain_matrix",
    "computed_torque",
    "simulate_tracking",
    "tracking_errors",
    "tracking_metrics",
    "perturbed_params",
    "TrackingResult",
]

#: Longest simulation [s]: the native integration is one call that Ctrl-C cannot stop midway
#: (3600 s at the default 0.01 s max step is a few seconds of computing).
MAX_T_FINAL = 3600.0
#: Most points of the evaluation grid t_final / dt (six states each are kept: ~100 MB).
MAX_EVAL_POINTS = 2_000_000

PAPER_Q_START_DEG = (20.0, -80.0, 60.0)
"""Start posture of the paper's sweep [deg] (q1 + q2 + q3 = 0)."""
PAPER_Q_END_DEG = (45.0, -35.0, -10.0)
"""End posture of the paper's sweep [deg] (q1 + q2 + q3 = 0)."""
PAPER_T = 5.0
"""Duration of the minimum-jerk sweep [s]."""
PAPER_KP = 400.0
"""Proportional gain, Kp = 400 I [1/s^2]."""
PAPER_KD = 40.0
"""Derivative gain, Kd = 40 I [1/s] (critically damped, omega_n = 20 rad/s)."""
PAPER_PITCH_DEG = 10.0
"""Chassis pitch of the plant in Table 6 and Figure 5 [deg]."""

def _positive_scalar(name, value, unit=""):
    """A finite float > 0 from a scalar or 0-d array_like (not bool), or ValueError naming ``name``."""
    if isinstance(value, bool):
        raise ValueError(f"{name}: expected a number, got {value!r}")
    arr = as_finite_array(name, value)
    if arr.ndim != 0:
        raise ValueError(f"{name}: expected a scalar, got shape {arr.shape}")
    return positive_number(name, float(arr), unit)


def _vector(name, value, n):
    """A finite float vector of shape (n,), or ValueError naming ``name``."""
    arr = as_finite_array(name, value)
    if arr.shape != (n,):
        raise ValueError(f"{name}: expected shape ({n},), got {arr.shape}")
    return arr


def _param_vector(name, value):
    """A parameter vector (14,) with masses and lengths > 0 and inertias >= 0 (the C API's rule)."""
    p = _vector(name, value, NP)
    for k, key in enumerate(PARAM_NAMES):
        if key[0] in "mL" and not p[k] > 0:
            raise ValueError(f"{name}: {key} = p[{k}] must be > 0, got {p[k]:g}")
        if key[0] == "I" and not p[k] >= 0:
            raise ValueError(f"{name}: {key} = p[{k}] must be >= 0, got {p[k]:g}")
    return p


# ---------------------------------------------------------------------- reference
def _min_jerk_shape(tau):
    """s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5 and its first two tau-derivatives."""
    t2 = tau * tau
    s = t2 * tau * (10.0 + tau * (-15.0 + 6.0 * tau))
    ds = t2 * (30.0 + tau * (-60.0 + 30.0 * tau))
    dds = tau * (60.0 + tau * (-180.0 + 120.0 * tau))
    return s, ds, dds


def minimum_jerk(t, q_start, q_end, T):
    """Fifth-order minimum-jerk joint reference, held at the end posture after ``T``.

    q_d(t) = q_start + s(t/T) (q_end - q_start) with
    s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5, so position, velocity and
    acceleration match at both ends (zero velocity and acceleration).  For
    t > T the reference stays at ``q_end`` (for t < 0 at ``q_start``).  Being a
    scalar interpolation it preserves every linear constraint satisfied by both
    end postures, e.g. the constant tool angle q1 + q2 + q3.

    Parameters
    ----------
    t : float or array_like, shape (N,)
        Time [s].
    q_start, q_end : array_like, shape (n,)
        End postures (any unit; the outputs use the same one).
    T : float
        Duration of the motion [s], > 0.

    Returns
    -------
    q_d, qd_d, qdd_d : ndarray
        Position, velocity [unit/s] and acceleration [unit/s^2]; shape (n,)
        for scalar ``t``, (N, n) for a 1-D ``t``.

    Raises
    ------
    ValueError
        Non-finite input, ``T <= 0``, or shapes other than the above.
    """
    T = _positive_scalar("T", T, "s")
    t = as_finite_array("t", t)
    if t.ndim > 1:
        raise ValueError(f"t: expected a scalar or shape (N,), got {t.shape}")
    q_start = as_finite_array("q_start", q_start)
    q_end = as_finite_array("q_end", q_end)
    if q_start.ndim != 1:
        raise ValueError(f"q_start: expected shape (n,), got {q_start.shape}")
    if q_end.shape != q_start.shape:
        raise ValueError(f"q_end: expected shape {q_start.shape} like q_start, got {q_end.shape}")
    tau = np.clip(t / T, 0.0, 1.0)
    s, ds, dds = _min_jerk_shape(tau)
    dq = q_end - q_start
    s, ds, dds = (np.asarray(x)[..., None] for x in (s, ds, dds))
    return q_start + s * dq, (ds / T) * dq, (dds / (T * T)) * dq


# ---------------------------------------------------------------------- control law
def gain_matrix(name, K):
    """A 3x3 gain matrix from a scalar (K I), a diagonal (3,) or a full (3, 3) array.

    Raises
    ------
    ValueError
        Non-finite entries or another shape; the message names ``name``.
    """
    if isinstance(K, bool):
        raise ValueError(f"{name}: expected a number or array, got {K!r}")
    K = as_finite_array(name, K)
    if K.ndim == 0:
        return float(K) * np.eye(NQ)
    if K.shape == (NQ,):
        return np.diag(K)
    if K.shape == (NQ, NQ):
        return K.copy()
    raise ValueError(f"{name}: expected a scalar, shape ({NQ},) or ({NQ}, {NQ}), got {K.shape}")


def computed_torque(arm, q, qd, q_d, qd_d, qdd_d, Kp, Kd, g_model, p_model=None):
    """Computed-torque command of paper eq. 6 from the internal model.

    tau = D_m(q) (qdd_d + Kd (qd_d - qd) + Kp (q_d - q)) + h_m(q, qd) + G_m(q; g_model).

    Parameters
    ----------
    arm : ArmModel
        Evaluates the model terms (its backend; ``p_model`` overrides its parameters).
    q, qd : array_like, shape (3,) or (N, 3)
        Measured joint state [rad, rad/s].
    q_d, qd_d, qdd_d : array_like, same shape as ``q``
        Reference [rad, rad/s, rad/s^2].
    Kp, Kd : ndarray, shape (3, 3)
        Gain matrices (see :func:`gain_matrix`).
    g_model : array_like, shape (3,)
        Gravity vector the model believes in, swing frame [m/s^2].
    p_model : array_like, shape (14,), optional
        Model parameter vector; default ``arm.p``.

    Returns
    -------
    tau : ndarray, same shape as ``q``
        Joint torques [N m].
    """
    D, h, G = arm.all_terms(q, qd, g_model, p_model)
    v = (np.asarray(qdd_d, dtype=float) + (np.asarray(qd_d) - qd) @ Kd.T
         + (np.asarray(q_d) - q) @ Kp.T)
    return np.einsum("...ij,...j->...i", D, v) + h + G


# ---------------------------------------------------------------------- results
@dataclass(frozen=True)
class TrackingResult:
    """Time series and metrics of one closed-loop simulation.

    Attributes
    ----------
    t : ndarray, shape (N,)
        Uniform evaluation grid [s].
    q, qd : ndarray, shape (N, 3)
        Plant state [rad, rad/s].
    q_d, qd_d : ndarray, shape (N, 3)
        Reference [rad, rad/s].
    errors : dict of ndarray
        Error time series from :func:`tracking_errors`.
    metrics : dict of float
        Summary from :func:`tracking_metrics`.
    nfev : int
        Right-hand-side evaluations used by the integrator.
    wall_time_s : float
        Wall-clock time of the integration.
    settings : dict
        Gains, tolerances, horizon, grid and backend actually used.
    n_steps : int
        Accepted RK45 steps.
    n_rejected : int
        Rejected step attempts (each costs 6 right-hand-side evaluations).
    step_t : ndarray, shape (n_steps,)
        End time of every accepted step [s].
    """

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    q_d: np.ndarray
    qd_d: np.ndarray
    errors: dict
    metrics: dict
    nfev: int
    wall_time_s: float
    settings: dict = field(default_factory=dict)
    n_steps: int = 0
    n_rejected: int = 0
    step_t: np.ndarray = None


# ---------------------------------------------------------------------- metrics
def tracking_errors(arm, q, q_d, p_plant=None):
    """Error time series between the plant posture ``q`` and the reference ``q_d``.

    Parameters
    ----------
    arm : ArmModel
        Provides the tool kinematics.
    q, q_d : array_like, shape (N, 3)
        Plant and reference postures [rad].
    p_plant : array_like, shape (14,), optional
        Plant parameters: the tool points of both postures use the plant's
        geometry (default ``arm.p``).

    Returns
    -------
    dict of ndarray
        ``joint`` (N, 3) e = q_d - q [rad]; ``joint_norm`` (N,) Euclidean norm
        |e| [rad]; ``joint_maxabs`` (N,) max_j |e_j| [rad]; ``tip`` (N,)
        distance between the tool points of q and q_d in the swing frame [m];
        ``orientation`` (N,) |(q1 + q2 + q3) - (q1d + q2d + q3d)| [rad].
    """
    q = np.atleast_2d(as_finite_array("q", q))
    q_d = np.atleast_2d(as_finite_array("q_d", q_d))
    if q.shape != q_d.shape or q.shape[-1] != NQ:
        raise ValueError(f"q, q_d: expected equal shapes (N, {NQ}), got {q.shape} and {q_d.shape}")
    e = q_d - q
    tip, _, phi = arm.tool_kinematics(q, p_plant)
    tip_d, _, phi_d = arm.tool_kinematics(q_d, p_plant)
    return {
        "joint": e,
        "joint_norm": np.linalg.norm(e, axis=1),
        "joint_maxabs": np.max(np.abs(e), axis=1),
        "tip": np.linalg.norm(tip - tip_d, axis=1),
        "orientation": np.abs(phi - phi_d),
    }


def _rms(x, axis=None):
    """Root mean square over equally weighted samples of a uniform grid."""
    return np.sqrt(np.mean(np.square(x), axis=axis))


def tracking_metrics(errors):
    """Max and RMS over time of the error series of :func:`tracking_errors`.

    RMS is sqrt(mean(x^2)) over the (uniform) grid samples, endpoints included.
    The default joint error (``joint_err_*``) is the Euclidean norm of the
    3-vector e(t).  Because the paper does not define it, alternatives are
    reported too: ``joint_err_maxjoint_*`` (max_j |e_j(t)|, then max/RMS over
    time), ``joint_err_elementwise_*`` (max |e| and RMS over all time samples
    *and* joints, i.e. ``np.abs(e).max()`` and ``sqrt(mean(e**2))`` on the
    (N, 3) array) and ``joint_err_per_joint_*`` (max and RMS of each joint).

    Returns
    -------
    dict
        Floats (lists for per-joint entries); units in the key names.
    """
    deg, cm = math.degrees(1.0), 100.0
    e = errors["joint"]
    m = {
        "joint_err_max_deg": deg * float(np.max(errors["joint_norm"])),
        "joint_err_rms_deg": deg * float(_rms(errors["joint_norm"])),
        "tip_err_max_cm": cm * float(np.max(errors["tip"])),
        "tip_err_rms_cm": cm * float(_rms(errors["tip"])),
        "orientation_err_max_deg": deg * float(np.max(errors["orientation"])),
        "orientation_err_rms_deg": deg * float(_rms(errors["orientation"])),
        "joint_err_maxjoint_max_deg": deg * float(np.max(errors["joint_maxabs"])),
        "joint_err_maxjoint_rms_deg": deg * float(_rms(errors["joint_maxabs"])),
        "joint_err_elementwise_max_deg": deg * float(np.max(np.abs(e))),
        "joint_err_elementwise_rms_deg": deg * float(_rms(e)),
        "joint_err_per_joint_max_deg": (deg * np.max(np.abs(e), axis=0)).tolist(),
        "joint_err_per_joint_rms_deg": (deg * _rms(e, axis=0)).tolist(),
        "tip_err_final_cm": cm * float(errors["tip"][-1]),
    }
    return m


# ---------------------------------------------------------------------- simulation
def _integrate_scipy(arm, y0, t_final, t_eval, q_start, dq, T, Kp, Kd, p_model, g_model,
                     p_plant, g_plant, rtol, atol, max_step):
    """The reference: ``solve_ivp`` RK45 over a Python right-hand side (model calls via ``arm``)."""
    inv_T, inv_T2 = 1.0 / T, 1.0 / (T * T)
    KpT, KdT = Kp.T.copy(), Kd.T.copy()

    def rhs(t, y):
        q, qd = y[:NQ], y[NQ:]
        tau_ = min(max(t * inv_T, 0.0), 1.0)
        s, ds, dds = _min_jerk_shape(tau_)
        v = (dds * inv_T2) * dq + (ds * inv_T * dq - qd) @ KdT + (q_start + s * dq - q) @ KpT
        D, h, G = arm.all_terms(q, qd, g_model, p_model)
        tau = D @ v + h + G
        qdd = arm.forward_dynamics(q, qd, tau, g_plant, p_plant)
        return np.concatenate((qd, qdd))

    # dense_output=True changes nothing in the t_eval values (the same interpolants are
    # evaluated); it only keeps the step times, so the step count can be reported.
    sol = solve_ivp(rhs, (0.0, t_final), y0, method="RK45", t_eval=t_eval, rtol=rtol,
                    atol=atol, max_step=max_step, dense_output=True)
    if not sol.success:
        raise RuntimeError(f"computed-torque simulation failed: {sol.message}")
    step_t = np.asarray(sol.sol.ts[1:], dtype=float)
    n_rejected = (int(sol.nfev) - 2) // 6 - step_t.size   # 2 + 6 per attempted step
    return sol.y.T, int(sol.nfev), step_t, n_rejected


def _step_buffer_size(t_final, max_step):
    """Room for the step end times: enough unless error control keeps the steps well below
    ``max_step``, in which case the (deterministic) integration is rerun with the exact count."""
    return min(int(1.25 * math.ceil(t_final / max_step)) + 1024, 1 << 22)


def _integrate_c(y0, t_final, t_eval, q_start, q_end, T, Kp, Kd, p_model, g_model,
                 p_plant, g_plant, rtol, atol, max_step):
    """The same integration in C (``slopesim/csrc/ctc_sim.c``), one native call."""
    if rtol < 100 * np.finfo(float).eps:   # what solve_ivp does (common.validate_tol)
        warnings.warn("At least one element of `rtol` is too small. "
                      f"Setting `rtol = np.maximum(rtol, {100 * np.finfo(float).eps})`.",
                      stacklevel=3)

    def f64(a):
        return np.ascontiguousarray(a, dtype=np.float64)

    args = [f64(q_start), f64(q_end), T, f64(Kp), f64(Kd), f64(p_model), f64(g_model),
            f64(p_plant), f64(g_plant), 0.0, t_final, f64(y0), rtol, atol, max_step]
    t_eval = f64(t_eval)
    y_eval = np.empty((t_eval.size, 2 * NQ))
    cap = _step_buffer_size(t_final, max_step)
    while True:
        step_t = np.empty(cap)
        status, accepted, rejected, nfev = native.ctc_simulate(*args, t_eval, y_eval, step_t)
        if status or accepted <= cap:
            break
        cap = accepted   # deterministic: the rerun takes the same steps
    if status:
        raise RuntimeError(f"computed-torque simulation failed: {native.status_string(status)} "
                           f"(C status {status}, after {accepted} steps)")
    return y_eval, nfev, step_t[:accepted].copy(), rejected


def simulate_tracking(arm, *, p_plant=None, g_plant=None, p_model=None, g_model=None,
                      q_start=None, q_end=None, T=PAPER_T, t_final=None,
                      Kp=PAPER_KP, Kd=PAPER_KD, q0=None, qd0=None,
                      rtol=1e-8, atol=1e-10, max_step=0.01, dt=1e-3, backend="c"):
    """Simulate computed-torque tracking of a minimum-jerk sweep (paper Sec. 2.6).

    The plant (true arm: ``p_plant`` on ``g_plant``) is integrated with RK45
    under the eq. 6 torque computed from the internal model (``p_model``,
    ``g_model``).  Each right-hand-side evaluation makes one ``all_terms``
    call (model) and one ``forward_dynamics`` call (plant).

    Two backends compute the same thing:

    - ``'reference'``: ``solve_ivp(method="RK45")`` over a Python right-hand
      side that calls the model through ``arm`` (on its own backend);
    - ``'c'``: the whole closed loop in C (``slopesim/csrc/ctc_sim.c``): the
      right-hand side calls ``slopesim_all_terms`` / ``slopesim_forward_dynamics``
      of the generated C API, integrated by a port of SciPy's RK45 (same
      tableau, error norm, step-size control, initial step, max-step handling
      and dense output).  It takes the same steps as the reference; states and
      metrics agree to rounding (tests: same accepted and rejected step counts,
      states to 1e-12 relative).

    Parameters
    ----------
    arm : ArmModel
        Evaluates both model and plant for ``backend='reference'``, and
        for the tool kinematics of the metrics.
    p_plant, p_model : array_like, shape (14,), optional
        Plant / internal-model parameter vectors; default ``arm.p`` each.
    g_plant : array_like, shape (3,), optional
        True gravity in the swing frame [m/s^2]; default: a
        :data:`PAPER_PITCH_DEG` = 10 deg pitch slope.
    g_model : array_like, shape (3,), optional
        Gravity the model uses; default ``g_plant`` (slope-aware model).
    q_start, q_end : array_like, shape (3,), optional
        End postures of the reference [rad]; default the paper's
        (20, -80, 60) deg and (45, -35, -10) deg.
    T : float
        Duration of the minimum-jerk motion [s].
    t_final : float, optional
        End of the simulation [s]; default ``T`` (the reference is held at
        ``q_end`` beyond T if a longer horizon is asked for).
    Kp, Kd : float or array_like
        Gains: scalar (times I), diagonal (3,) or (3, 3).
    q0, qd0 : array_like, shape (3,), optional
        Initial plant state; default: exactly on the reference at rest
        (``q_start``, zero velocity).
    rtol, atol, max_step : float
        RK45 settings (the paper's 1e-8, 1e-10, 0.01 s by default).
    dt : float
        Spacing of the uniform evaluation grid [s] (``t_eval``; RK45 dense
        interpolation inside each step).
    backend : {'c', 'reference'}
        The native closed loop (default) or SciPy's ``solve_ivp`` reference.

    Returns
    -------
    TrackingResult

    Raises
    ------
    ValueError
        Bad shapes, non-finite values, non-positive ``T``, ``t_final``,
        ``dt``, ``rtol``, ``atol`` or ``max_step``, a parameter vector with a
        mass or length <= 0 or an inertia < 0, or an unknown ``backend``; the
        message names the argument.
    RuntimeError
        If the integrator fails.
    """
    if not isinstance(arm, ArmModel):
        raise ValueError(f"arm: expected an ArmModel, got {type(arm).__name__}")
    backend = check_backend(backend)
    T = _positive_scalar("T", T, "s")
    t_final = T if t_final is None else _positive_scalar("t_final", t_final, "s")
    dt = _positive_scalar("dt", dt, "s")
    rtol = _positive_scalar("rtol", rtol)
    atol = _positive_scalar("atol", atol)
    max_step = _positive_scalar("max_step", max_step, "s")
    Kp = gain_matrix("Kp", Kp)
    Kd = gain_matrix("Kd", Kd)
    p_plant = arm.p if p_plant is None else _param_vector("p_plant", p_plant)
    p_model = arm.p if p_model is None else _param_vector("p_model", p_model)
    if g_plant is None:
        g_plant = arm.gravity_vector(pitch=math.radians(PAPER_PITCH_DEG))
    g_plant = _vector("g_plant", g_plant, 3)
    g_model = g_plant if g_model is None else _vector("g_model", g_model, 3)
    q_start = np.radians(PAPER_Q_START_DEG) if q_start is None else _vector("q_start", q_start, NQ)
    q_end = np.radians(PAPER_Q_END_DEG) if q_end is None else _vector("q_end", q_end, NQ)
    q0 = q_start.copy() if q0 is None else _vector("q0", q0, NQ)
    qd0 = np.zeros(NQ) if qd0 is None else _vector("qd0", qd0, NQ)

    if t_final > MAX_T_FINAL:
        raise ValueError(f"t_final: must be <= {MAX_T_FINAL:g} s (one uninterruptible native call), got {t_final:g}")
    if t_final / dt > MAX_EVAL_POINTS:
        raise ValueError(f"dt: t_final / dt must be <= {MAX_EVAL_POINTS:.0e} evaluation points "
                         f"(the state is kept at each), got {t_final:g} / {dt:g} = {t_final / dt:.3g}")
    n = int(round(t_final / dt))
    t_eval = np.linspace(0.0, t_final, n + 1) if abs(n * dt - t_final) <= 1e-9 * t_final \
        else np.append(np.arange(0.0, t_final, dt), t_final)
    y0 = np.concatenate((q0, qd0))
    start = time.perf_counter()
    if backend == "reference":
        y, nfev, step_t, n_rejected = _integrate_scipy(
            arm, y0, t_final, t_eval, q_start, q_end - q_start, T, Kp, Kd, p_model, g_model,
            p_plant, g_plant, rtol, atol, max_step)
    else:
        y, nfev, step_t, n_rejected = _integrate_c(
            y0, t_final, t_eval, q_start, q_end, T, Kp, Kd, p_model, g_model,
            p_plant, g_plant, rtol, atol, max_step)
    wall = time.perf_counter() - start

    q, qd = y[:, :NQ], y[:, NQ:]
    q_d, qd_d, _ = minimum_jerk(t_eval, q_start, q_end, T)
    errors = tracking_errors(arm, q, q_d, p_plant)
    settings = {"T_s": T, "t_final_s": t_final, "dt_s": dt, "Kp": Kp.tolist(), "Kd": Kd.tolist(),
                "rtol": rtol, "atol": atol, "max_step_s": max_step, "method": "RK45",
                "metric_grid": "solve_ivp t_eval (RK45 dense interpolant)",
                "q_start_rad": q_start.tolist(), "q_end_rad": q_end.tolist(),
                "q0_rad": q0.tolist(), "qd0_rad_s": qd0.tolist(),
                "g_plant": g_plant.tolist(), "g_model": g_model.tolist(),
                "p_plant": np.asarray(p_plant).tolist(), "p_model": np.asarray(p_model).tolist(),
                "arm_backend": arm.backend.name, "backend": backend}
    return TrackingResult(t=t_eval, q=q, qd=qd, q_d=q_d, qd_d=qd_d, errors=errors,
                          metrics=tracking_metrics(errors), nfev=nfev, wall_time_s=wall,
                          settings=settings, n_steps=int(step_t.size), n_rejected=n_rejected,
                          step_t=step_t)


# ---------------------------------------------------------------------- scenarios
def perturbed_params(params, mass_scale=1.0, links=LINKS, payload_delta_kg=0.0,
                     scale_inertia=True):
    """A copy of ``params`` with scaled link masses and a payload mass error.

    Masses of ``links`` are multiplied by ``mass_scale``; then ``payload_delta_kg``
    is added to the tool (payload) mass m3.  With ``scale_inertia`` each
    link's CoM inertia I_k scales with its mass (m_new / m_old), which keeps the
    slender-rod default I = m L^2 / 12 consistent; otherwise inertias stay
    nominal.  Lengths and CoM distances are unchanged.

    Parameters
    ----------
    params : ArmParams
    mass_scale : float
        Factor (> 0) on the masses of ``links``.
    links : sequence of {'boom', 'stick', 'tool'}
        Which masses the factor applies to.
    payload_delta_kg : float
        Added to m3 after scaling [kg].
    scale_inertia : bool

    Returns
    -------
    ArmParams
        Validated copy.
    """
    if not isinstance(params, ArmParams):
        raise ValueError(f"params: expected ArmParams, got {type(params).__name__}")
    mass_scale = _positive_scalar("mass_scale", mass_scale)
    payload_delta_kg = float(as_finite_array("payload_delta_kg", payload_delta_kg))
    unknown = [k for k in links if k not in LINKS]
    if unknown or isinstance(links, str):
        raise ValueError(f"links: expected a sequence of {', '.join(LINKS)}, got {links!r}")
    mass = [m * (mass_scale if link in links else 1.0) for m, link in zip(params.mass, LINKS)]
    mass[2] += payload_delta_kg
    changes = {}
    if scale_inertia:   # every principal moment with the mass, so the tensor stays a body's
        ratio = [m_new / m_old for m_new, m_old in zip(mass, params.mass)]
        changes["inertia"] = tuple(i * r for i, r in zip(params.inertia, ratio))
        changes["inertia_axial"] = tuple(i * r for i, r in zip(params.inertia_axial, ratio))
        if params.inertia_transverse is not None:
            changes["inertia_transverse"] = tuple(i * r for i, r in zip(params.inertia_transverse, ratio))
    return params.replace(mass=tuple(mass), source=f"{params.source} (perturbed)", **changes)
