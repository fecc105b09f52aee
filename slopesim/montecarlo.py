"""Monte Carlo propagation of mechanical and attitude priors (paper Section 2.5, Table 5).

What is sampled
---------------
``n`` independent samples at a nominal chassis pitch ``alpha_0`` (10 deg in the
paper), roll 0, swing 0.  Per sample ``i``:

- boom and stick masses ``m1, m2`` and the CoM distances ``c1, c2, c3``:
  independent, ``nominal * (1 + mass_rel * u)`` resp. ``nominal * (1 + com_rel * u)``
  with ``u ~ Uniform(-1, 1)`` (bounded priors, +/-5 % by default);
- payload mass ``m3 ~ Normal(payload_mean, payload_sd)`` (15 kg, 0.5 kg);
- pitch and roll estimation errors ``d_alpha, d_beta ~ Normal(0, attitude_sd_deg)``
  (0.25 deg), independent;
- link lengths and the boom-pivot offset: nominal (not sampled);
- link inertias ``I1..I3``: **kept nominal**.  This choice cannot matter: the
  gravity torque ``G`` and the tool point depend on masses, CoM distances,
  lengths and the base offset only, never on ``I_k`` (checked bit-for-bit by
  the tests), so scaling ``I_k`` with the sampled mass would leave every
  metric below unchanged.

"True" and "model"
------------------
- **true**: the sampled arm ``p_i`` (perturbed masses, CoMs, payload) at the
  true chassis attitude ``(pitch, roll) = (alpha_0 + d_alpha_i, d_beta_i)``;
- **model**: the nominal parameters ``arm.p`` at the nominal attitude estimate
  ``(alpha_0, 0)``.  Equivalently, the model believes the IMU, which reads
  ``(alpha_0, 0)`` while the chassis is at ``(alpha_0 + d_alpha, d_beta)``;
  the estimation error is ``d`` up to a sign, immaterial for a zero-mean
  symmetric prior.  The model is one fixed configuration shared by all
  samples.

Both are evaluated at the same commanded joint posture ``q``.

Metrics (per sample)
--------------------
``torque_pct``
    ``100 * ||G_true - G_model||_2 / ||G_true||_2`` with
    ``G_true = G(q; g^S(alpha_0 + d_alpha, d_beta), p_i)`` and
    ``G_model = G(q; g^S(alpha_0, 0), p_nominal)`` (eq. 4; the lateral
    ``g^S_y`` does no work on the planar coordinates).
``torque_mech_only_pct``, ``torque_att_only_pct``
    The same metric with only the mechanical part (``p_i`` at the model
    attitude) or only the attitude part (nominal ``p`` at the true attitude)
    of the same samples: the parameter/attitude split of contribution 3.
``tip_cm`` (the headline tip metric)
    The sensing (tool) point of the commanded ``q`` expressed in the WORLD
    frame, pivoting about the swing-frame origin:
    ``r^W = R_B^W(pitch, roll) [x, 0, z]^T`` (swing 0, so S = B), with
    ``(x, z)`` the swing-frame tool point of ``arm.tool_point``.  The error is
    the Euclidean 3-D norm ``||r^W_true - r^W_model||`` [cm], true =
    ``R_B^W(alpha_0 + d_alpha, d_beta)`` and ``(x, z)`` of ``p_i``, model =
    ``R_B^W(alpha_0, 0)`` and ``(x, z)`` of the nominal ``p``.  Lengths are
    nominal, so both tool points coincide and the tip error is purely
    attitude-driven.  Because ``R_B^W = R_y(-alpha) R_x(beta)``, the error
    equals ``||(R_y(-d_alpha) R_x(d_beta) - I) [x, 0, z]^T||``: it does not
    depend on the nominal pitch.
``tip_inplane_cm``
    The same with the lateral world ``y`` component excluded (world ``x, z``).
``tip_pivot_cm``, ``tip_pivot_inplane_cm``
    The same two, pivoting about the boom pivot instead of the swing-frame
    origin: ``R_B^W ([x, 0, z] - [bx, 0, bz])``.

Summary statistics
------------------
For each metric: the 95th percentile ``p95`` (``numpy.percentile``'s default
'linear' method), a bootstrap 95 % percentile interval for ``p95`` and the
maximum.  The bootstrap (:func:`bootstrap_percentile`) draws ``n_boot``
(default 2000) resamples of size ``n`` with replacement from its own
generator ``numpy.random.default_rng([seed, 1])``, so it never disturbs the
sample streams; the interval is the (2.5, 97.5) percentiles of the ``n_boot``
resampled ``p95`` values.

Random streams and reproducibility
----------------------------------
The samples come from two generators derived from ``seed``:
``default_rng(SeedSequence(seed).spawn(2)[k])``; ``k = 0`` draws the
``(n, 5)`` matrix of ``u`` for ``(m1, m2, c1, c2, c3)``, ``k = 1`` the
``(n, 3)`` matrix of standard normals for ``(m3, d_alpha, d_beta)``, both
row by row.  Hence:

- a fixed ``seed`` gives bit-identical results (same backend, same machine);
- the samples of a run of size ``n`` are the first ``n`` samples of any
  larger run with the same seed (nested sample sets, so the ``N`` convergence
  study of :func:`p95_convergence` refines one sample set);
- the random numbers do not depend on the prior widths (they are scaled
  afterwards), so zero priors give exactly the nominal arm.

The two ``ArmModel`` backends (C and the CasADi reference) agree to rounding,
not bit-for-bit; use one backend for reproducible numbers (``'c'`` is the fast one).

Speed
-----
On the ``'c'`` backend the per-sample work (three gravity torques, one tool
point, the world-frame points, the seven metrics) runs in one pass of the C
kernel ``slopesim_mc_evaluate`` (``slopesim/csrc/mc_kernels.c``,
``backend='c'``, the default); it mirrors the NumPy reference path
(``backend='reference'``: batched calls of ``arm`` and NumPy) operation for
operation; the two agree to 1e-12 relative (tested), and bit for bit where
NumPy computes every elementary operation as the C does (tested where so).  ``monte_carlo(arm, q, n=10**6, n_boot=0)`` -- sampling, all
metrics and their p95 / max / mean -- takes about 0.5 s on the 2-core test
machine (target <= 1 s).  The bootstrap is not part of that figure: it costs
``n_boot * n`` bounded random integers plus their order statistics (about
5 ns per integer, e.g. ~1 s for ``n_boot = 200`` at ``n = 10**6``), so at
``n = 10**6`` use ``n_boot = 0`` or a few hundred resamples.

Example
-------
>>> import numpy as np
>>> from slopesim import ArmModel
>>> from slopesim.montecarlo import monte_carlo
>>> res = monte_carlo(ArmModel(backend="c"), np.radians([35.0, -50.0, 10.0]))
>>> res["summary"]["torque_pct"]["p95"]            # doctest: +SKIP
"""

import math
import time

import numpy as np

from . import native
from .backends import check_backend
from ._validate import (as_finite_array, finite_number, integer_at_least, nonnegative_number,
                        positive_number, within_joint_limits)
from .attitude import rotation_from_pitch_roll
from .model import ArmModel
from .params import LINKS, PARAM_NAMES

__all__ = [
    "PRIOR_DEFAULTS",
    "METRICS",
    "TIP_VARIANTS",
    "sample_priors",
    "bootstrap_percentile",
    "monte_carlo",
    "p95_convergence",
    "format_summary",
]

#: Paper Section 2.5 priors (keyword defaults of :func:`monte_carlo`).
PRIOR_DEFAULTS = {
    "mass_rel": 0.05,         # m1, m2: +/- 5 % uniform
    "com_rel": 0.05,          # c1, c2, c3: +/- 5 % uniform
    "payload_mean": 15.0,     # m3 mean [kg]
    "payload_sd": 0.5,        # m3 standard deviation [kg]
    "attitude_sd_deg": 0.25,  # pitch and roll estimation error sd [deg]
}

#: Tip-error variants: name -> (pivot, in_plane_only).
TIP_VARIANTS = {
    "tip_cm": ("swing_origin", False),
    "tip_inplane_cm": ("swing_origin", True),
    "tip_pivot_cm": ("boom_pivot", False),
    "tip_pivot_inplane_cm": ("boom_pivot", True),
}

#: Every per-sample metric returned by :func:`monte_carlo`, in report order.
METRICS = ("torque_pct", "torque_mech_only_pct", "torque_att_only_pct", *TIP_VARIANTS)

_IDX = {name: i for i, name in enumerate(PARAM_NAMES)}
_BOOT_STREAM = 1                # bootstrap generator: default_rng([seed, 1])
_BOOT_CHUNK_ELEMENTS = 1 << 22  # resample indices held at once (int32: 16 MB)


# ---------------------------------------------------------------------- validation
def _check_rel(name, value):
    value = finite_number(name, value)
    if not 0.0 <= value < 1.0:
        raise ValueError(f"{name}: relative bound must be in [0, 1) so the sampled values stay "
                         f"positive, got {value:g}")
    return value


def _check_open_unit(name, value, scale=1.0):
    value = finite_number(name, value)
    if not 0.0 < value < scale:
        raise ValueError(f"{name}: must be in (0, {scale:g}), got {value:g}")
    return value


def _check_priors(mass_rel, com_rel, payload_mean, payload_sd, attitude_sd_deg,
                  pitch_sd_deg=None, roll_sd_deg=None):
    pr = {
        "mass_rel": _check_rel("mass_rel", mass_rel),
        "com_rel": _check_rel("com_rel", com_rel),
        "payload_mean": positive_number("payload_mean", payload_mean, "kg"),
        "payload_sd": nonnegative_number("payload_sd", payload_sd, "kg"),
        "attitude_sd_deg": nonnegative_number("attitude_sd_deg", attitude_sd_deg, "deg"),
    }
    for name, value in (("pitch_sd_deg", pitch_sd_deg), ("roll_sd_deg", roll_sd_deg)):
        pr[name] = pr["attitude_sd_deg"] if value is None else nonnegative_number(name, value, "deg")
    return pr


def _check_arm(arm):
    if not isinstance(arm, ArmModel):
        raise ValueError(f"arm: expected a slopesim.ArmModel, got {type(arm).__name__}")
    return arm


def _check_q(arm, q, check_limits):
    q = as_finite_array("q", q)
    if q.shape != (3,):
        raise ValueError(f"q: expected one posture of shape (3,) in radians (boom, stick, tool), "
                         f"got shape {q.shape}")
    if check_limits:
        within_joint_limits("q", q, arm.params.limits, LINKS,
                            hint="q is in radians; pass check_limits=False to allow it")
    return q


def _check_pitch(pitch_deg):
    pitch_deg = finite_number("pitch_deg", pitch_deg)
    if not -90.0 < pitch_deg < 90.0:
        raise ValueError(f"pitch_deg: nominal pitch must be in (-90, 90) deg, got {pitch_deg:g}")
    return pitch_deg


# ---------------------------------------------------------------------- sampling
def sample_priors(arm, n=1000, seed=42, *, mass_rel=0.05, com_rel=0.05, payload_mean=15.0,
                  payload_sd=0.5, attitude_sd_deg=0.25, pitch_sd_deg=None, roll_sd_deg=None):
    """Draw the Section 2.5 priors: per-sample parameter vectors and attitude errors.

    Parameters
    ----------
    arm : ArmModel
        Supplies the nominal parameter vector ``arm.p`` (links lengths,
        inertias and base offset are kept at these values).
    n : int
        Number of samples, >= 1.
    seed : int
        Non-negative seed; see the module docstring for the streams.
    mass_rel, com_rel : float
        Relative half-width in [0, 1) of the uniform priors on ``m1, m2``
        and on ``c1, c2, c3``.
    payload_mean, payload_sd : float
        Normal prior of ``m3`` [kg]; mean > 0, sd >= 0.
    attitude_sd_deg : float
        Standard deviation of the pitch and roll estimation errors [deg], >= 0.
    pitch_sd_deg, roll_sd_deg : float, optional
        Separate standard deviations [deg], >= 0, overriding
        ``attitude_sd_deg`` for pitch or roll (e.g. 0 for a pitch-only or
        roll-only study).  The underlying random numbers are the same.

    Returns
    -------
    dict
        ``p`` (n, 14) parameter vectors in ``PARAM_NAMES`` order,
        ``d_pitch`` and ``d_roll`` (n,) attitude errors [rad].

    Raises
    ------
    ValueError
        A bad argument (named in the message), a sampled payload mass <= 0
        (a normal prior that reaches zero mass is unphysical: the samples are
        rejected rather than silently truncated, which would change the
        prior), or a sampled CoM distance beyond its link length.
    """
    _check_arm(arm)
    n = integer_at_least("n", n, 1)
    seed = integer_at_least("seed", seed, 0)
    pr = _check_priors(mass_rel, com_rel, payload_mean, payload_sd, attitude_sd_deg,
                       pitch_sd_deg, roll_sd_deg)

    mech_ss, att_ss = np.random.SeedSequence(seed).spawn(2)
    u = np.random.default_rng(mech_ss).uniform(-1.0, 1.0, size=(n, 5))   # m1 m2 c1 c2 c3
    z = np.random.default_rng(att_ss).standard_normal(size=(n, 3))       # m3 d_alpha d_beta

    p = np.tile(np.asarray(arm.p, dtype=float), (n, 1))
    for col, name in enumerate(("m1", "m2")):
        p[:, _IDX[name]] *= 1.0 + pr["mass_rel"] * u[:, col]
    for col, name in enumerate(("c1", "c2", "c3"), start=2):
        p[:, _IDX[name]] *= 1.0 + pr["com_rel"] * u[:, col]
    p[:, _IDX["m3"]] = pr["payload_mean"] + pr["payload_sd"] * z[:, 0]

    bad = p[:, _IDX["m3"]] <= 0.0
    if np.any(bad):
        raise ValueError(f"payload_mean/payload_sd: {int(bad.sum())} of {n} sampled payload masses "
                         f"are <= 0 kg (Normal({pr['payload_mean']:g}, {pr['payload_sd']:g}) kg); "
                         f"use a prior that stays positive, e.g. payload_sd < payload_mean / 6")
    for k, link in enumerate(LINKS):
        c, L = p[:, _IDX[f"c{k + 1}"]], p[:, _IDX[f"L{k + 1}"]]
        if np.any(c > L):
            raise ValueError(f"com_rel: {link} CoM distance sampled beyond the link length "
                             f"({c.max():g} > {L[0]:g} m); com_rel = {pr['com_rel']:g} is too wide "
                             f"for this arm")

    return {"p": p, "d_pitch": math.radians(pr["pitch_sd_deg"]) * z[:, 1],
            "d_roll": math.radians(pr["roll_sd_deg"]) * z[:, 2]}


# ---------------------------------------------------------------------- statistics
def _lerp(a, b, t):
    """numpy.percentile's 'linear' interpolation, written the same way (same rounding)."""
    diff = b - a
    out = a + diff * t
    return np.where(t >= 0.5, b - diff * (1.0 - t), out)


def _order_positions(n, percentile):
    h = (percentile / 100.0) * (n - 1)
    k0 = int(math.floor(h))
    return k0, min(k0 + 1, n - 1), h - k0


def bootstrap_percentile(x, percentile=95.0, n_boot=2000, seed=42, ci_level=0.95, backend="c"):
    """Percentile of ``x`` with a bootstrap percentile interval, vectorised.

    Parameters
    ----------
    x : array_like, shape (n,) or (n, m)
        Samples; with two dimensions every column is treated separately.
    percentile : float
        The percentile to estimate, in (0, 100).
    n_boot : int
        Number of bootstrap resamples, >= 1.
    seed : int
        The resamples come from ``numpy.random.default_rng([seed, 1])``.
    ci_level : float
        Coverage of the percentile interval, in (0, 1).
    backend : {'c', 'reference'}
        Selection of the order statistics: by counting in the native module
        (default) or by ``numpy.partition``; the integers are the same.

    Returns
    -------
    dict
        ``estimate``, ``ci_low``, ``ci_high`` (float, or arrays of shape (m,)),
        and ``boot`` (n_boot,) or (n_boot, m): the resampled percentiles.

    Notes
    -----
    Each column is sorted once.  A resample is drawn as ``n`` positions in
    the sorted column, uniformly with replacement, so its order statistic
    ``k`` is the sorted column at the ``k``-th smallest drawn position; one
    selection of the integer positions per resample serves every column
    (by counting in the compiled kernel ``slopesim_order_stats_i32`` of
    ``slopesim/csrc/mc_kernels.c``, or by ``numpy.partition`` with
    ``backend='reference'`` or for n >= 2**31; both give the same integers).  (The columns'
    resamples therefore share positions in sort order, not sample
    identities: each column's bootstrap is exact, joint statements across
    columns are not intended.)  The result equals
    ``numpy.percentile(x[idx], percentile)`` of an ordinary resample ``idx``
    and uses the same 'linear' interpolation.  Resamples are generated in
    chunks of at most 2**22 indices (memory bound for large ``n``); the
    chunking depends only on ``n``, so results are reproducible.
    """
    x = as_finite_array("x", x)
    if x.ndim not in (1, 2) or x.shape[0] < 1:
        raise ValueError(f"x: expected shape (n,) or (n, m) with n >= 1, got {x.shape}")
    percentile = _check_open_unit("percentile", percentile, 100.0)
    n_boot = integer_at_least("n_boot", n_boot, 1)
    seed = integer_at_least("seed", seed, 0)
    ci_level = _check_open_unit("ci_level", ci_level)

    single = x.ndim == 1
    xs = np.sort(x.reshape(x.shape[0], -1), axis=0)
    n = xs.shape[0]
    k0, k1, t = _order_positions(n, percentile)
    estimate = _lerp(xs[k0], xs[k1], t)

    rng = np.random.default_rng([seed, _BOOT_STREAM])
    dtype = np.int32 if n < 2 ** 31 else np.int64
    chunk = max(1, _BOOT_CHUNK_ELEMENTS // n)
    kth = (k0,) if k1 == k0 else (k0, k1)
    boot = np.empty((n_boot, xs.shape[1]))
    native_counting = check_backend(backend) == "c" and dtype is np.int32
    if native_counting:
        work = np.empty(native.order_stats_work(n), dtype=np.int32)
        lo, hi = np.empty(chunk, dtype=np.int32), np.empty(chunk, dtype=np.int32)
    for start in range(0, n_boot, chunk):
        b = min(chunk, n_boot - start)
        pos = rng.integers(0, n, size=(b, n), dtype=dtype)
        if native_counting:   # the same two order statistics, by counting in C
            native.raise_for_status("slopesim_order_stats_i32",
                                    native.order_stats_i32(b, n, pos, k0, k1, lo, hi, work))
            i0, i1 = lo[:b], hi[:b]
        else:
            pos = np.partition(pos, kth, axis=1)
            i0, i1 = pos[:, k0], pos[:, k1]
        boot[start:start + b] = _lerp(xs[i0], xs[i1], t)

    alpha = 100.0 * (1.0 - ci_level) / 2.0
    lo, hi = np.percentile(boot, [alpha, 100.0 - alpha], axis=0)
    if single:
        return {"estimate": float(estimate[0]), "ci_low": float(lo[0]), "ci_high": float(hi[0]),
                "boot": boot[:, 0]}
    return {"estimate": estimate, "ci_low": lo, "ci_high": hi, "boot": boot}


# ---------------------------------------------------------------------- Monte Carlo
def _world_points(R, tool_xz, origin_xz):
    """R_B^W [x - ox, 0, z - oz] for batched R (m, 3, 3) and points (m, 2)."""
    d = tool_xz - origin_xz
    v = np.stack([d[:, 0], np.zeros(len(d)), d[:, 1]], axis=-1)
    return np.einsum("nij,nj->ni", R, v)


def _zero_norm_error():
    return ValueError("q: ||G_true|| = 0 for some sample at this posture; the relative "
                      "torque error is undefined")


def _evaluate_numpy(arm, q, P, pitch, roll, g_all):
    """Per-sample metrics with batched model calls and NumPy (any backend): the reference.

    Row 0 of ``pitch``, ``roll``, ``g_all`` is the model, rows 1..n the samples of ``P``.
    Returns X (n, len(METRICS)), G_true (n, 3), G_model (3,), world_true (n, 3),
    world_model (3,).
    """
    n = P.shape[0]
    p0 = np.asarray(arm.p, dtype=float)
    g_model = np.broadcast_to(g_all[:1], (n, 3))
    # One batched call: model | true | mechanical only | attitude only.  Model and
    # samples go through the same code path, so identical inputs give identical bits.
    P_all = np.concatenate([p0[None, :], P, P, np.broadcast_to(p0, (n, p0.size))])
    g_stack = np.concatenate([g_all, g_model, g_all[1:]])
    G = arm.gravity_torque(q, g_stack, P_all)
    G_model, G_true, G_mech, G_att = G[0], G[1:n + 1], G[n + 1:2 * n + 1], G[2 * n + 1:]

    def rel_pct(G_t):
        norm = np.linalg.norm(G_t, axis=1)
        if np.any(norm == 0.0):
            raise _zero_norm_error()
        return 100.0 * np.linalg.norm(G_t - G_model, axis=1) / norm

    metrics = {"torque_pct": rel_pct(G_true), "torque_mech_only_pct": rel_pct(G_mech),
               "torque_att_only_pct": rel_pct(G_att)}

    # Tool point: one batched call (model row first), one batch of rotations.
    P_tip = np.concatenate([p0[None, :], P])
    tool = arm.tool_point(q, P_tip)                                    # (n+1, 2)
    R = rotation_from_pitch_roll(pitch, roll)                          # (n+1, 3, 3)
    origins = {"swing_origin": np.zeros_like(tool),
               "boom_pivot": P_tip[:, [_IDX["bx"], _IDX["bz"]]]}
    world = {k: _world_points(R, tool, o) for k, o in origins.items()}
    for name, (pivot, in_plane) in TIP_VARIANTS.items():
        d = world[pivot][1:] - world[pivot][:1]
        if in_plane:
            d = d[:, [0, 2]]
        metrics[name] = 100.0 * np.linalg.norm(d, axis=1)
    X = np.column_stack([metrics[m] for m in METRICS])
    return X, G_true, G_model, world["swing_origin"][1:], world["swing_origin"][0]


def _evaluate_c(arm, q, P, pitch, roll, g_all):
    """The same as :func:`_evaluate_numpy` in one pass of C (``slopesim/csrc/mc_kernels.c``).

    The C mirrors every NumPy operation of the reference (same order, no FMA) and takes the
    trigonometric values from NumPy, so the results are bit-identical to it.
    """
    n = P.shape[0]
    P = np.ascontiguousarray(P, dtype=float)
    p0 = np.ascontiguousarray(arm.p, dtype=float)
    a = -pitch                                     # R_B^W = R_y(-pitch) R_x(roll), as attitude._rot
    G_model, world_model = np.empty(3), np.empty(3)
    G_true, world_true = np.empty((n, 3)), np.empty((n, 3))
    X = np.empty((n, len(METRICS)))
    status = native.mc_evaluate(
        n, np.ascontiguousarray(q, dtype=float), p0, P, P.shape[1],
        np.ascontiguousarray(g_all, dtype=float), np.cos(a), np.sin(a), np.cos(roll), np.sin(roll),
        G_model, world_model, G_true, world_true, X)
    if status == _SIM_E_ZERO_NORM:
        raise _zero_norm_error()
    native.raise_for_status("slopesim_mc_evaluate", status)
    return X, G_true, G_model, world_true, world_model


_SIM_E_ZERO_NORM = 17       # slopesim_sim_status (csrc/ctc_sim.h)


def monte_carlo(arm, q, n=1000, seed=42, pitch_deg=10.0, *, mass_rel=0.05, com_rel=0.05,
                payload_mean=15.0, payload_sd=0.5, attitude_sd_deg=0.25, pitch_sd_deg=None,
                roll_sd_deg=None, n_boot=2000, percentile=95.0, ci_level=0.95, check_limits=True,
                backend="c"):
    """Monte Carlo gravity-torque and sensing-point uncertainty at one posture (Table 5).

    Definitions of "true", "model" and every metric: module docstring.

    Parameters
    ----------
    arm : ArmModel
        The nominal model (use ``backend='c'`` for speed).
    q : array_like, shape (3,)
        Commanded joint posture [rad], within the joint limits unless
        ``check_limits`` is false.
    n : int
        Number of samples, >= 1 (paper: 1000).
    seed : int
        Non-negative seed (paper: 42).
    pitch_deg : float
        Nominal chassis pitch [deg], in (-90, 90) (paper: 10).
    mass_rel, com_rel, payload_mean, payload_sd, attitude_sd_deg : float
        The priors; see :func:`sample_priors`.  Defaults: paper Section 2.5.
    pitch_sd_deg, roll_sd_deg : float, optional
        Per-axis overrides of ``attitude_sd_deg``; see :func:`sample_priors`.
    n_boot : int
        Bootstrap resamples for the percentile interval, >= 0; 0 skips the
        bootstrap (``ci`` is then ``None``).  The bootstrap costs about
        ``n_boot * n`` random draws: at ``n = 10**6`` use 0 or a few hundred.
    percentile, ci_level : float
        The reported percentile (95) and the interval coverage (0.95).
    check_limits : bool
        Reject postures outside the joint limits.
    backend : {'c', 'reference'}
        How the per-sample metrics are evaluated: ``'c'`` (default), one pass
        of the compiled kernel ``slopesim/csrc/mc_kernels.c``;
        ``'reference'``, batched model calls through ``arm`` and NumPy.

    Returns
    -------
    dict
        ``metrics``: name -> (n,) array for every name in :data:`METRICS`;
        ``summary``: name -> {``p95``, ``ci`` (low, high) or None, ``max``,
        ``mean``} (``p95`` is the requested ``percentile``);
        ``samples``: the output of :func:`sample_priors`;
        ``G_true`` (n, 3), ``G_model`` (3,) [N m];
        ``tip_world_true`` (n, 3), ``tip_world_model`` (3,) [m] (about the
        swing-frame origin);
        ``config``: the arguments and conventions used;
        ``timing_s``: wall time of the sampling, evaluation and statistics
        (``bootstrap``: the p95/interval step, also when ``n_boot = 0``).

    Raises
    ------
    ValueError
        Bad argument (named in the message, with its valid range), or a
        sample with ``||G_true|| = 0`` (relative torque error undefined).
    """
    _check_arm(arm)
    q = _check_q(arm, q, check_limits)
    n = integer_at_least("n", n, 1)
    seed = integer_at_least("seed", seed, 0)
    pitch_deg = _check_pitch(pitch_deg)
    priors = _check_priors(mass_rel, com_rel, payload_mean, payload_sd, attitude_sd_deg,
                           pitch_sd_deg, roll_sd_deg)
    n_boot = integer_at_least("n_boot", n_boot, 0)
    percentile = _check_open_unit("percentile", percentile, 100.0)
    ci_level = _check_open_unit("ci_level", ci_level)
    backend = check_backend(backend)

    t0 = time.perf_counter()
    smp = sample_priors(arm, n, seed, **priors)
    t1 = time.perf_counter()

    alpha0 = math.radians(pitch_deg)
    # Row 0 is the model; rows 1..n the true samples.
    pitch = np.concatenate([[alpha0], alpha0 + smp["d_pitch"]])
    roll = np.concatenate([[0.0], smp["d_roll"]])
    g_all = arm.gravity_vector(pitch, roll)                            # (n+1, 3)
    evaluate = _evaluate_c if backend == "c" else _evaluate_numpy
    X, G_true, G_model, world_true, world_model = evaluate(arm, q, smp["p"], pitch, roll, g_all)
    metrics = {m: X[:, j] for j, m in enumerate(METRICS)}
    t2 = time.perf_counter()

    k0, k1, t = _order_positions(n, percentile)
    if n_boot:
        bs = bootstrap_percentile(X, percentile, n_boot, seed, ci_level, backend=backend)
        est, cis = bs["estimate"], list(zip(bs["ci_low"], bs["ci_high"]))
    else:
        # only the two order statistics are needed: a partition gives them exactly
        kth = (k0,) if k1 == k0 else (k0, k1)
        lo_hi = [np.partition(X[:, j], kth)[[k0, k1]] for j in range(X.shape[1])]
        est = [_lerp(a, b, t) for a, b in lo_hi]
        cis = [None] * len(METRICS)
    t3 = time.perf_counter()

    summary = {}
    for j, m in enumerate(METRICS):
        summary[m] = {"p95": float(est[j]),
                      "ci": None if cis[j] is None else (float(cis[j][0]), float(cis[j][1])),
                      "max": float(X[:, j].max()), "mean": float(X[:, j].mean())}

    config = {"q_rad": q.tolist(), "q_deg": np.degrees(q).tolist(), "n": n, "seed": seed,
              "pitch_deg": pitch_deg, **priors, "n_boot": n_boot, "percentile": percentile,
              "ci_level": ci_level, "bootstrap_rng": f"numpy.random.default_rng([{seed}, {_BOOT_STREAM}])",
              "inertia": "nominal (G and the tool point do not depend on I_k)",
              "arm_backend": arm.backend.name, "backend": backend, "params_source": arm.params.source}
    return {"metrics": metrics, "summary": summary, "samples": smp,
            "G_true": G_true, "G_model": G_model,
            "tip_world_true": world_true, "tip_world_model": world_model,
            "config": config,
            "timing_s": {"sampling": t1 - t0, "evaluation": t2 - t1, "bootstrap": t3 - t2,
                         "total": t3 - t0}}


def p95_convergence(arm, q, ns=(1000, 10000, 100000), seed=42, *, n_boot=2000, **kwargs):
    """The summary statistics of :func:`monte_carlo` for several sample sizes, same seed.

    The sample sets are nested (the first ``N`` samples of a larger run are
    the run of size ``N``), so the table shows one sample set being refined.

    Parameters
    ----------
    arm, q, seed :
        As for :func:`monte_carlo`.
    ns : sequence of int
        Sample sizes, each >= 1.
    n_boot : int
        Bootstrap resamples per size (0 skips the intervals).
    **kwargs
        Further keyword arguments of :func:`monte_carlo` (priors, pitch_deg, ...).

    Returns
    -------
    dict
        ``n``: list of sizes; ``summary``: name -> list (one per size) of the
        summary dicts of :func:`monte_carlo`; ``timing_s``: list of the
        per-size timing dicts.
    """
    try:
        ns = list(ns)
    except TypeError:
        raise ValueError(f"ns: expected a sequence of integers >= 1, got {ns!r}") from None
    if not ns:
        raise ValueError("ns: expected at least one sample size")
    ns = [integer_at_least("ns", v, 1) for v in ns]
    out = {"n": ns, "summary": {m: [] for m in METRICS}, "timing_s": []}
    for v in ns:
        res = monte_carlo(arm, q, v, seed, n_boot=n_boot, **kwargs)
        for m in METRICS:
            out["summary"][m].append(res["summary"][m])
        out["timing_s"].append(res["timing_s"])
    return out


def format_summary(result):
    """Plain-text table of a :func:`monte_carlo` result's summary."""
    cfg = result["config"]
    lines = [f"Monte Carlo at q = ({', '.join(f'{v:g}' for v in cfg['q_deg'])}) deg, "
             f"pitch {cfg['pitch_deg']:g} deg, N = {cfg['n']}, seed {cfg['seed']}, "
             f"{cfg['n_boot']} bootstrap resamples",
             f"{'metric':<22} {'p95':>8} {'p95 CI':>19} {'max':>8} {'mean':>8}"]
    for m, s in result["summary"].items():
        ci = "" if s["ci"] is None else f"[{s['ci'][0]:.3f}, {s['ci'][1]:.3f}]"
        lines.append(f"{m:<22} {s['p95']:>8.3f} {ci:>19} {s['max']:>8.3f} {s['mean']:>8.3f}")
    return "\n".join(lines)


if __name__ == "__main__":  # python -m slopesim.montecarlo: the mid-range posture
    _arm = ArmModel(backend="c")
    _q = np.radians([35.0, -50.0, 10.0])
    print(format_summary(monte_carlo(_arm, _q)))
    _conv = p95_convergence(_arm, _q)
    for _m in METRICS:
        print(f"{_m:<22}", "  ".join(f"N={nn}: {s['p95']:.3f}" for nn, s in
                                      zip(_conv["n"], _conv["summary"][_m])))
