"""Monte Carlo propagation of mechanical and attitude priors (paper Section 2.5, Table 5).

What is sampled
---------------
``n`` independent samples at a nominal chassis attitude: pitch ``alpha_0`` (10 deg
in the paper) and roll ``beta_0`` (0 in the paper; ``roll_deg``), swing 0.  Per
sample ``i``:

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
  true chassis attitude ``(pitch, roll) = (alpha_0 + d_alpha_i, beta_0 + d_beta_i)``;
- **model**: the nominal parameters ``arm.p`` at the nominal attitude estimate
  ``(alpha_0, beta_0)``.  Equivalently, the model believes the IMU, which reads
  ``(alpha_0, beta_0)`` while the chassis is at
  ``(alpha_0 + d_alpha, beta_0 + d_beta)``; the estimation error is ``d`` up to
  a sign, immaterial for a zero-mean symmetric prior.  The model is one fixed
  configuration shared by all samples.  With zero attitude errors the two
  attitudes coincide exactly (any nominal roll): the attitude-only metrics are
  then 0.

Both are evaluated at the same commanded joint posture ``q``.

Metrics (per sample)
--------------------
``torque_pct``
    ``100 * ||G_true - G_model||_2 / ||G_true||_2`` with
    ``G_true = G(q; g^S(alpha_0 + d_alpha, beta_0 + d_beta), p_i)`` and
    ``G_model = G(q; g^S(alpha_0, beta_0), p_nominal)`` (eq. 4; the lateral
    ``g^S_y`` does no work on the planar coordinates).  With swing 0 the
    in-plane gravity is ``(-g sin(pitch), -g cos(pitch) cos(roll))``, so a roll
    error enters the torque through ``cos(beta_0 + d_beta) - cos(beta_0)``:
    at second order in ``d_beta`` for ``beta_0 = 0``, at first order
    (``-sin(beta_0) d_beta``) for a nominal roll.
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
    ``R_B^W(alpha_0 + d_alpha, beta_0 + d_beta)`` and ``(x, z)`` of ``p_i``,
    model = ``R_B^W(alpha_0, beta_0)`` and ``(x, z)`` of the nominal ``p``.
    Lengths are nominal, so both tool points coincide and the tip error is
    purely attitude-driven.  Because ``R_B^W = R_y(-alpha) R_x(beta)`` and
    rotations about one axis compose, ``R_B^W(true) = R_y(-alpha_0)
    R_y(-d_alpha) R_x(d_beta) R_x(beta_0)`` and ``R_B^W(model) = R_y(-alpha_0)
    R_x(beta_0)``; ``R_y(-alpha_0)`` preserves the 3-D norm (and the world
    ``(x, z)`` norm and ``y``), so the error equals
    ``||(R_y(-d_alpha) R_x(d_beta) - I) R_x(beta_0) [x, 0, z]^T||`` with
    ``R_x(beta_0) [x, 0, z]^T = [x, -z sin(beta_0), z cos(beta_0)]^T``: it does
    not depend on the nominal pitch, but does depend on the nominal roll
    (for ``beta_0 = 0`` it is ``||(R_y(-d_alpha) R_x(d_beta) - I) [x, 0, z]^T||``).
    The same holds for the in-plane and pivot variants below.
``tip_inplane_cm``
    The same with the lateral world ``y`` component excluded (world ``x, z``).
``tip_pivot_cm``, ``tip_pivot_inplane_cm``
    The same two, pivoting about the boom pivot instead of the swing-frame
    origin: ``R_B^W ([x, 0, z] - [bx, 0, bz])``.

Summary statistics
------------------
For each metric: the 95th percentile ``p95`` (``numpy.percentile``'s default
'linear' method: the two order statistics around rank ``0.95 (n - 1)``,
interpolated), a 95 % interval for it (``ci``), the maximum and the mean.
The interval (``ci_method``) is either

- ``'bootstrap'`` (:func:`bootstrap_percentile`): ``n_boot`` (default 2000)
  resamples of size ``n`` with replacement from their own generator
  ``numpy.random.default_rng([seed, 1])``, so it never disturbs the sample
  streams; the interval is the (2.5, 97.5) percentiles of the ``n_boot``
  resampled ``p95`` values; or
- ``'order_statistic'`` (:func:`order_statistic_interval`): the
  distribution-free binomial interval ``(x_(l), x_(u))`` of the sorted
  sample, ranks from quantiles of ``Binomial(n, percentile / 100)``,
  coverage >= ``ci_level`` for any distribution (rank convention and the
  argument there).

The default ``'auto'`` is the bootstrap for runs held in memory and the
order-statistic interval for streamed runs, which cannot resample.

Runs of more than :data:`STREAM_MIN_N` samples (2 million), or with
``chunk`` given, are streamed: the samples are drawn, evaluated and reduced
chunk by chunk (:data:`STREAM_CHUNK` samples by default) in two passes over
the same regenerated samples, and only summaries are kept:

1. per metric the exact maximum, the sum (per-chunk sums added with
   ``math.fsum``) and a histogram of the top 20 bits of every value's
   float64 bit pattern -- the metrics are norms, >= 0, so the bit patterns
   are ordered as the values; a bin spans 1/256 of an octave;
2. the bins holding the ranks needed (the percentile's two order statistics,
   the interval's two) follow from the cumulative histogram; the second pass
   keeps only the values in those bins (their counts are known, so exactly
   that much is allocated) and ``numpy`` partitioning selects the order
   statistics exactly.

``p95``, ``ci`` and ``max`` are therefore the same numbers, bit for bit, as
an in-memory run of the same samples with ``ci_method='order_statistic'``
(``p95`` and ``max`` also as with the bootstrap), and ``mean`` agrees to
rounding (~1e-15 relative; the in-memory mean is NumPy's pairwise sum).
Memory is O(chunk) (~430 bytes per sample of a chunk, 110 MB by default),
29 MB of histograms, and the values of the selected bins: about
``1e-3 n`` per metric near the 95th percentile (a few million values, tens
of MB, for ``n = 10**9``).  A bin with more than 50 million distinct values would
raise a RuntimeError instead of filling memory (a bin of one repeated value,
such as a metric that is 0 for every sample, is handled).  The per-sample
arrays (``metrics``, ``samples``, ``G_true``, ``tip_world_true``) of a
streamed run are None.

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
  afterwards), so zero priors give exactly the nominal arm;
- a streamed run draws the same streams chunk by chunk (``(chunk, 5)``
  uniforms, ``(chunk, 3)`` normals, in turn), which concatenate to exactly
  the one-shot draw of :func:`sample_priors`: its samples, and so its
  statistics, do not depend on the chunk size.  The prior checks of
  :func:`sample_priors` apply to every chunk.

``backend='reference'`` (and :func:`sample_priors`) draws with
``Generator.uniform(-1, 1, size=(m, 5))`` and
``Generator.standard_normal(size=(m, 3))``.  ``backend='c'`` draws the same
numbers in C (``slopesim_mc_draw``, ``slopesim/csrc/mc_sampling.c``) with
NumPy's own distribution functions over the two generators' bit generators
(their ``capsule``; each generator's ``lock`` held, as ``Generator`` methods
hold it): ``random_uniform(bitgen, -1, 1 - (-1))``, which is what
``Generator.uniform(-1, 1)`` computes, ``-1 + 2 * next_double``, and
``random_standard_normal`` (the ziggurat of ``Generator.standard_normal``),
from NumPy's static ``npyrandom`` library compiled into the module, in the
order NumPy fills the arrays; then it scales them with the NumPy code's
operations.  So both backends draw the same ``p``, ``d_pitch``, ``d_roll``
bit for bit, leave the generators in the same state (a streamed run's chunks
continue the streams exactly) and reject the same samples with the same
messages (tested over seeds, prior widths including zero, chunkings, and
under NumPy 1.26 and 2.4).

The two ``ArmModel`` backends (C and the CasADi reference) agree to rounding,
not bit-for-bit; use one backend for reproducible numbers (``'c'`` is the fast one).

Speed
-----
On the ``'c'`` backend (the default) all per-sample work runs in C: the draw
(above), then one pass of the kernel ``slopesim_mc_evaluate``
(``slopesim/csrc/mc_kernels.c``) that forms each sample's attitude (from the
nominal pitch and roll and the sample's errors, added as the reference adds
them), g^S and rotation, its three gravity torques through the public batch API
(``slopesim_gravity_torque_batch``, one call each per block of 256 samples),
the tool point (computed once for every sample with the model's geometry,
which is all of them here: it reads only q, the lengths and the boom-pivot
offset), the world-frame points and the seven metrics, and a histogram of
each metric from which ``slopesim_order_stats_f64`` selects the percentile's
order statistics (one more pass over each metric; max and mean are NumPy's).
It mirrors the NumPy reference path (``backend='reference'``: the NumPy draw,
batched calls of ``arm`` and NumPy) operation for operation; the two agree to
1e-12 relative (tested), and bit for bit where NumPy computes every
elementary operation as the C does -- in particular where NumPy's float64
sin/cos are the C library's, as with NumPy 2.4 on x86-64 Linux (tested where
so).  ``monte_carlo(arm, q, n=10**6, n_boot=0)`` -- sampling, all metrics and
their p95 / max / mean -- takes about 0.27 s on the 2-core test machine
(sampling 0.07 s, evaluation 0.17 s, of which the batched gravity torques
are about 0.1 s, statistics 0.02 s; docs/PERFORMANCE.md), against about
1.2 s for the reference path; writing the ~230 MB of per-sample arrays the
call returns into fresh memory is part of it.  The bootstrap is not part of
that figure: it costs ``n_boot * n`` bounded random integers plus their order
statistics (about 5 ns per integer, e.g. ~1 s for ``n_boot = 200`` at
``n = 10**6``), so at ``n = 10**6`` use ``n_boot = 0`` or a few hundred
resamples.

A streamed run samples and evaluates everything twice (one pass for the
histograms, one for the selection), about 0.5 us per sample in all on the
test machine (single-threaded): ``n = 2 * 10**7`` took 11 s and
``n = 10**8`` 49 s, both with 225 MB peak resident memory (100 MB of it
the interpreter, NumPy and CasADi), so ``n = 10**9`` takes about 8 minutes
in about 0.3 GB.  ``progress`` reports
each chunk; a ``KeyboardInterrupt`` stops the run.

Example
-------
>>> import numpy as np
>>> from slopesim import ArmModel
>>> from slopesim.montecarlo import monte_carlo
>>> res = monte_carlo(ArmModel(backend="c"), np.radians([35.0, -50.0, 10.0]))
>>> res["summary"]["torque_pct"]["p95"]            # doctest: +SKIP
"""

import collections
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
    "STREAM_MIN_N",
    "BOOTSTRAP_MAX_N",
    "MAX_N",
    "MAX_N_BOOT",
    "STREAM_CHUNK",
    "CI_METHODS",
    "TIP_VARIANTS",
    "sample_priors",
    "bootstrap_percentile",
    "order_statistic_interval",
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

#: Largest ``n`` that :func:`monte_carlo` holds in memory; larger runs stream.
STREAM_MIN_N = 2_000_000
#: Samples per chunk of a streamed :func:`monte_carlo` run unless ``chunk`` is given.
STREAM_CHUNK = 1 << 18
#: Largest ``n`` of :func:`monte_carlo` (memory: see the error it raises beyond).
MAX_N = 10**10
#: Largest number of bootstrap resamples (their percentiles are held: n_boot x 7 floats).
MAX_N_BOOT = 1_000_000


def _check_n_boot(n_boot):
    if n_boot > MAX_N_BOOT:
        raise ValueError(f"n_boot: at most {MAX_N_BOOT} bootstrap resamples, got {n_boot}")
    return n_boot


#: Largest ``n`` for which ``ci_method='auto'`` bootstraps (n_boot resamples of n draws each:
#: ~2e8 random integers at the default 2000, about a second); larger runs use the
#: distribution-free order-statistic interval, which costs nothing extra.
BOOTSTRAP_MAX_N = 100_000
#: The percentile-interval methods of :func:`monte_carlo`.
CI_METHODS = ("auto", "bootstrap", "order_statistic")
_KEY_SHIFT = 44                 # histogram key of a value: the top 20 bits of its float64 pattern
_KEY_BINS = 1 << 19             # keys of the values >= +0.0 (sign bit clear)
_BIN_VALUES_MAX = 50_000_000    # values of one bin held in pass 2 of a streamed run (400 MB)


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


def _check_roll(roll_deg):
    roll_deg = finite_number("roll_deg", roll_deg)
    if not -90.0 < roll_deg < 90.0:
        raise ValueError(f"roll_deg: nominal roll must be in (-90, 90) deg, got {roll_deg:g}")
    return roll_deg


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
    return _draw_priors(arm, pr, *_prior_streams(seed), n)


def _prior_streams(seed):
    """The two sample generators of ``seed`` (module docstring): mechanical, attitude."""
    mech_ss, att_ss = np.random.SeedSequence(seed).spawn(2)
    return np.random.default_rng(mech_ss), np.random.default_rng(att_ss)


def _draw_priors(arm, pr, mech_rng, att_rng, m, first=None):
    """The next ``m`` samples of the two streams, as :func:`sample_priors` returns them.

    ``pr`` are checked priors (:func:`_check_priors`).  Successive calls on the same
    generators continue the streams, so chunks of a streamed run concatenate to the
    one-shot draw; ``first`` (the index of the chunk's first sample, None for a one-shot
    draw) only enters the error messages.
    """
    u = mech_rng.uniform(-1.0, 1.0, size=(m, 5))   # m1 m2 c1 c2 c3
    z = att_rng.standard_normal(size=(m, 3))       # m3 d_alpha d_beta

    p = np.tile(np.asarray(arm.p, dtype=float), (m, 1))
    for col, name in enumerate(("m1", "m2")):
        p[:, _IDX[name]] *= 1.0 + pr["mass_rel"] * u[:, col]
    for col, name in enumerate(("c1", "c2", "c3"), start=2):
        p[:, _IDX[name]] *= 1.0 + pr["com_rel"] * u[:, col]
    p[:, _IDX["m3"]] = pr["payload_mean"] + pr["payload_sd"] * z[:, 0]

    bad = p[:, _IDX["m3"]] <= 0.0
    if np.any(bad):
        raise _payload_error(pr, m, first, int(bad.sum()))
    for k, link in enumerate(LINKS):
        c, L = p[:, _IDX[f"c{k + 1}"]], p[:, _IDX[f"L{k + 1}"]]
        if np.any(c > L):
            raise _com_error(pr, m, first, link, c.max(), L[0])

    return {"p": p, "d_pitch": math.radians(pr["pitch_sd_deg"]) * z[:, 1],
            "d_roll": math.radians(pr["roll_sd_deg"]) * z[:, 2]}


def _draw_posterior(arm, pr, mech_rng, att_rng, m, first=None, out=None):
    """The next ``m`` samples with the mechanical prior replaced by an identified posterior.

    The mechanical stream draws ``(m, 6)`` standard normals for the gravity base parameters
    (:meth:`slopesim.posterior.GravityPosterior.sample`); the attitude stream is drawn as
    :func:`_draw_priors` draws it (its first column, the payload's normal, is unused), so a
    posterior run and a prior run with the same seed see the same attitude errors.  NumPy on
    either backend; ``out`` (the C engine's chunk arrays) is filled when given.
    """
    post = pr["posterior"]
    beta_g = post.sample(mech_rng, m)
    z = att_rng.standard_normal(size=(m, 3))
    p = post.parameter_vectors(arm.p, beta_g)
    d_pitch = math.radians(pr["pitch_sd_deg"]) * z[:, 1]
    d_roll = math.radians(pr["roll_sd_deg"]) * z[:, 2]
    if out is not None:
        out["p"][:m], out["d_pitch"][:m], out["d_roll"][:m] = p, d_pitch, d_roll
        p, d_pitch, d_roll = out["p"][:m], out["d_pitch"][:m], out["d_roll"][:m]
    return {"p": p, "d_pitch": d_pitch, "d_roll": d_roll}


def _draw_priors_c(arm, pr, mech_rng, att_rng, m, first=None, out=None):
    """:func:`_draw_priors` in C (``slopesim_mc_draw``, ``csrc/mc_sampling.c``): the same arrays
    bit for bit, the same prior checks and errors.

    The C draws with NumPy's own ``random_uniform`` and ``random_standard_normal`` over the
    generators' bit generators (any ``numpy.random.BitGenerator``: their ``capsule``), holding
    each generator's ``lock`` as ``Generator`` does, and continues the streams as
    ``Generator.uniform`` / ``standard_normal`` would.  ``out``: arrays to draw into (from
    :func:`_c_chunk_buffers`, reused chunk after chunk), new ones if None.
    """
    p0 = np.ascontiguousarray(arm.p, dtype=float)
    if out is None:
        p, d_pitch, d_roll = np.empty((m, p0.size)), np.empty(m), np.empty(m)
    else:
        p, d_pitch, d_roll = out["p"][:m], out["d_pitch"][:m], out["d_roll"][:m]
    mech, att = mech_rng.bit_generator, att_rng.bit_generator
    with mech.lock, att.lock:
        status, n_bad, *com_max = native.mc_draw(
            mech.capsule, att.capsule, m, p0, pr["mass_rel"], pr["com_rel"], pr["payload_mean"],
            pr["payload_sd"], math.radians(pr["pitch_sd_deg"]), math.radians(pr["roll_sd_deg"]),
            p, d_pitch, d_roll)
    native.raise_for_status("slopesim_mc_draw", status)
    if n_bad:
        raise _payload_error(pr, m, first, n_bad)
    for k, link in enumerate(LINKS):
        L = p0[_IDX[f"L{k + 1}"]]
        if com_max[k] > L:
            raise _com_error(pr, m, first, link, com_max[k], L)
    return {"p": p, "d_pitch": d_pitch, "d_roll": d_roll}


def _where(m, first):
    return "" if first is None else f" (samples {first} to {first + m - 1} of a streamed run)"


def _payload_error(pr, m, first, n_bad):
    return ValueError(f"payload_mean/payload_sd: {n_bad} of {m} sampled payload masses"
                      f"{_where(m, first)} are <= 0 kg (Normal({pr['payload_mean']:g}, "
                      f"{pr['payload_sd']:g}) kg); use a prior that stays positive, "
                      f"e.g. payload_sd < payload_mean / 6")


def _com_error(pr, m, first, link, c_max, length):
    return ValueError(f"com_rel: {link} CoM distance sampled beyond the link length "
                      f"({c_max:g} > {length:g} m){_where(m, first)}; com_rel = {pr['com_rel']:g} "
                      f"is too wide for this arm")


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
    n_boot = _check_n_boot(integer_at_least("n_boot", n_boot, 1))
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


def _order_statistic_ranks(n, percentile, ci_level):
    """1-based ranks (l, u) of the order-statistic interval (:func:`order_statistic_interval`)."""
    from scipy.stats import binom   # here: importing scipy.stats takes ~0.5 s
    p, tail = percentile / 100.0, (1.0 - ci_level) / 2.0
    low = int(binom.ppf(tail, n, p))
    high = int(binom.ppf(1.0 - tail, n, p)) + 1
    return min(max(low, 1), n), min(max(high, 1), n)


def _interval_unsupported(n, percentile, ci_level, ci_method):
    """Why no ``ci_level`` interval is reported for n samples (None if one is).

    The order-statistic interval has its coverage only if neither rank is clipped to the
    sample (for the p95 at 95 %: n >= 72); a bootstrap of a single sample is a point.
    """
    if ci_method == "bootstrap":
        return None if n > 1 else "no interval from a single sample (a bootstrap of one value is a point)"
    from scipy.stats import binom   # here: importing scipy.stats takes ~0.5 s
    p, tail = percentile / 100.0, (1.0 - ci_level) / 2.0
    if binom.ppf(tail, n, p) >= 1 and binom.ppf(1.0 - tail, n, p) + 1 <= n:
        return None
    return (f"no {100 * ci_level:g} % order-statistic interval of the p{percentile:g} from {n} samples "
            "(its ranks would fall outside the sample, so its coverage would be below the level)")


def order_statistic_interval(x, percentile=95.0, ci_level=0.95):
    """Percentile of ``x`` with the distribution-free (binomial) order-statistic interval.

    Parameters
    ----------
    x : array_like, shape (n,) or (n, m)
        Samples; with two dimensions every column is treated separately.
    percentile : float
        The percentile to estimate, in (0, 100); ``p = percentile / 100``.
    ci_level : float
        Coverage ``c`` of the interval, in (0, 1).

    Returns
    -------
    dict
        ``estimate`` (``numpy.percentile``'s 'linear' value, as
        :func:`bootstrap_percentile` returns it), ``ci_low``, ``ci_high``
        (float, or arrays of shape (m,)) and ``ranks``: the 1-based ranks
        ``(l, u)`` of the interval ends in the sorted sample.

    Notes
    -----
    With ``B ~ Binomial(n, p)`` and ``a = (1 - c) / 2``, the ranks are
    ``l = F_B^{-1}(a)`` and ``u = F_B^{-1}(1 - a) + 1``, ``F_B^{-1}(q)`` being
    the smallest ``k`` with ``P(B <= k) >= q`` (``scipy.stats.binom.ppf``),
    then clipped to ``[1, n]``; the interval is ``(x_(l), x_(u))``, ``x_(1) <=
    ... <= x_(n)`` the sorted sample (``ci_low = numpy.sort(x)[l - 1]``,
    ``ci_high = numpy.sort(x)[u - 1]``).  The number of samples at or below
    the true quantile ``xi_p`` is stochastically at least ``B``, and the
    number below it at most ``B``, so ``P(x_(l) <= xi_p <= x_(u)) >= P(l <= B <= u - 1) >=
    1 - a - a = c`` for any distribution of ``x`` (continuous or not): the
    coverage is at least ``c`` whenever no clipping occurs.  Clipping happens
    only for small ``n`` (for p = 0.95, c = 0.95: ``u`` for n < 72, where
    ``x_(n)`` then covers with probability ``1 - p^n`` below ``c``, and
    ``l`` for n = 1).  Unlike the bootstrap it needs no resampling, only
    four order statistics, so :func:`monte_carlo` can compute it from a
    stream of samples.
    """
    x = as_finite_array("x", x)
    if x.ndim not in (1, 2) or x.shape[0] < 1:
        raise ValueError(f"x: expected shape (n,) or (n, m) with n >= 1, got {x.shape}")
    percentile = _check_open_unit("percentile", percentile, 100.0)
    ci_level = _check_open_unit("ci_level", ci_level)

    cols = x.reshape(x.shape[0], -1)
    n = cols.shape[0]
    k0, k1, t = _order_positions(n, percentile)
    low, high = _order_statistic_ranks(n, percentile, ci_level)
    ranks = [k0, k1, low - 1, high - 1]
    at = np.partition(cols, sorted(set(ranks)), axis=0)[ranks]
    estimate = _lerp(at[0], at[1], t)
    if x.ndim == 1:
        return {"estimate": float(estimate[0]), "ci_low": float(at[2, 0]),
                "ci_high": float(at[3, 0]), "ranks": (low, high)}
    return {"estimate": estimate, "ci_low": at[2], "ci_high": at[3], "ranks": (low, high)}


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
    Returns X (len(METRICS), n): one contiguous row per metric, G_true (n, 3), G_model (3,),
    world_true (n, 3), world_model (3,).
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
    X = np.stack([metrics[m] for m in METRICS])
    return X, G_true, G_model, world["swing_origin"][1:], world["swing_origin"][0]


def _raise_for_evaluation(function, status):
    if status == _SIM_E_ZERO_NORM:
        raise _zero_norm_error()
    native.raise_for_status(function, status)


_SIM_E_ZERO_NORM = 17       # slopesim_sim_status (csrc/ctc_sim.h)


#: What evaluating samples gives: the metrics ``X`` (len(METRICS), n), one contiguous row per
#: metric, ``G_true`` (n, 3), ``G_model`` (3,), ``world_true`` (n, 3), ``world_model`` (3,), and
#: ``hist``: the metrics' histograms for :func:`_order_stats_c` (C engine, when asked) or None.
_Evaluation = collections.namedtuple("_Evaluation", "X G_true G_model world_true world_model hist")


def _evaluate_samples(arm, q, smp, alpha0, evaluate=_evaluate_numpy, histogram=False, *,
                      beta0=0.0):
    """Metrics of the samples ``smp`` (as :func:`sample_priors` returns them) at nominal pitch
    ``alpha0`` and roll ``beta0`` [rad]: row 0 of the attitudes is the model
    ``(alpha0, beta0)``, rows 1..m the samples ``(alpha0 + d_pitch, beta0 + d_roll)``; an
    :class:`_Evaluation` of what ``evaluate`` (:func:`_evaluate_numpy`, the reference) returns.
    ``histogram`` is ignored (the NumPy order statistics need none).  With ``beta0 = 0`` the
    sample rolls ``0.0 + d_roll`` are ``d_roll`` except that a roll error of -0.0 becomes +0.0,
    which changes no result: the sign of a zero roll reaches only sin(roll), hence g^S_y, which
    the gravity torque does not read, and the rotation entries that are sums ``0 + t`` (+0 for
    either sign); tests/test_montecarlo.py checks roll_deg=0 against the roll-free values."""
    pitch = np.concatenate([[alpha0], alpha0 + smp["d_pitch"]])
    roll = np.concatenate([[beta0], beta0 + smp["d_roll"]])
    g_all = arm.gravity_vector(pitch, roll)                            # (m+1, 3)
    return _Evaluation(*evaluate(arm, q, smp["p"], pitch, roll, g_all), hist=None)


def _evaluate_c(arm, q, smp, alpha0, g=None, histogram=False, out=None, *, beta0=0.0):
    """:func:`_evaluate_samples` in one pass of C (``slopesim_mc_evaluate``, ``csrc/mc_kernels.c``).

    The kernel forms each row's pitch, roll, g^S and rotation from ``alpha0``, ``beta0`` (the
    nominal pitch and roll [rad]) and the attitude errors itself and mirrors every NumPy operation of the reference (same order, no FMA),
    with the C library's sin and cos: bit-identical to :func:`_evaluate_samples` wherever
    NumPy's float64 sin/cos are the C library's, equal to rounding elsewhere.  ``g``: the
    gravity magnitude, ``arm.params.g`` unless given; ``histogram``: also return the metrics'
    histograms (``hist``, for :func:`_order_stats_c`), made as the metrics are computed;
    ``out``: arrays for the per-sample results (from :func:`_c_chunk_buffers`), new if None.
    """
    P = smp["p"]
    n = P.shape[0]
    G_model, world_model = np.empty(3), np.empty(3)
    if out is None:
        G_true, world_true = np.empty((n, 3)), np.empty((n, 3))
        X = np.empty((len(METRICS), n))
    else:
        G_true, world_true = out["G_true"][:n], out["world_true"][:n]
        X = out["X"][:len(METRICS) * n].reshape(len(METRICS), n)
    hist = np.empty((len(METRICS), native.F64_BINS), dtype=np.int32) if histogram else None
    status = native.mc_evaluate(
        n, np.ascontiguousarray(q, dtype=float), np.ascontiguousarray(arm.p, dtype=float), P,
        P.shape[1], alpha0, smp["d_pitch"], smp["d_roll"], arm.params.g if g is None else g,
        G_model, world_model, G_true, world_true, X, hist, beta0)
    _raise_for_evaluation("slopesim_mc_evaluate", status)
    return _Evaluation(X, G_true, G_model, world_true, world_model, hist)


def _order_stats_numpy(ev, k0, k1):
    """The k0-th and k1-th smallest value of each metric row of the :class:`_Evaluation` ``ev``,
    by ``numpy.partition``: (len(METRICS), 2)."""
    kth = (k0,) if k1 == k0 else (k0, k1)
    return np.stack([np.partition(row, kth)[[k0, k1]] for row in ev.X])


def _order_stats_c(ev, k0, k1):
    """:func:`_order_stats_numpy` by counting in C (``slopesim_order_stats_f64``, from the
    histograms of ``ev.hist``, made here if None): the same values."""
    X = ev.X
    n = X.shape[1]
    if n >= 2 ** 31:
        return _order_stats_numpy(ev, k0, k1)
    hist = ev.hist
    if hist is None:
        hist = np.empty((len(X), native.F64_BINS), dtype=np.int32)
        for row, h in zip(X, hist):
            native.raise_for_status("slopesim_f64_histogram", native.f64_histogram(n, row, h))
    work, out = np.empty(n), np.empty((len(X), 2))
    for row, h, o in zip(X, hist, out):
        native.raise_for_status("slopesim_order_stats_f64",
                                native.order_stats_f64(n, row, k0, k1, h, work, o))
    return out


def _c_chunk_buffers(m):
    """Arrays for the draw and the per-sample results of chunks of up to ``m`` samples of the C
    engine, reused chunk after chunk by a streamed run (keyword arguments of
    :func:`_draw_priors_c` and :func:`_evaluate_c`)."""
    draw = {"p": np.empty((m, len(PARAM_NAMES))), "d_pitch": np.empty(m), "d_roll": np.empty(m)}
    results = {"G_true": np.empty((m, 3)), "world_true": np.empty((m, 3)),
               "X": np.empty(len(METRICS) * m)}
    return {"out": draw}, {"out": results}


def _no_chunk_buffers(m):
    """The reference engine allocates its arrays per chunk."""
    return {}, {}


#: What differs between ``backend='reference'`` and ``'c'``: drawing the samples, evaluating
#: them (an :class:`_Evaluation`), the order statistics of the metric rows, and the arrays a
#: streamed run reuses for its chunks (keyword arguments of ``draw`` and ``evaluate``).
_Engine = collections.namedtuple("_Engine", "draw evaluate order_stats chunk_buffers")
_ENGINES = {
    "reference": _Engine(_draw_priors, _evaluate_samples, _order_stats_numpy, _no_chunk_buffers),
    "c": _Engine(_draw_priors_c, _evaluate_c, _order_stats_c, _c_chunk_buffers),
}


def _in_memory_run(arm, q, n, seed, priors, alpha0, beta0, engine, *, n_boot, percentile,
                   ci_level, ci_method, backend):
    """All ``n`` samples and metrics at once; the statistics of the (7, n) metric rows."""
    t0 = time.perf_counter()
    smp = engine.draw(arm, priors, *_prior_streams(seed), n)
    t1 = time.perf_counter()
    ev = engine.evaluate(arm, q, smp, alpha0, histogram=not n_boot, beta0=beta0)
    X = ev.X
    t2 = time.perf_counter()

    if n_boot:
        if ci_method == "bootstrap":
            iv = bootstrap_percentile(X.T, percentile, n_boot, seed, ci_level, backend=backend)
        else:
            iv = order_statistic_interval(X.T, percentile, ci_level)
        est, cis = iv["estimate"], list(zip(iv["ci_low"], iv["ci_high"]))
    else:
        # only the two order statistics are needed: a selection gives them exactly
        k0, k1, t = _order_positions(n, percentile)
        lo_hi = engine.order_stats(ev, k0, k1)
        est = [_lerp(a, b, t) for a, b in lo_hi]
        cis = [None] * len(METRICS)
    t3 = time.perf_counter()

    return {"p95": est, "ci": cis, "max": [row.max() for row in X], "mean": [row.mean() for row in X],
            "metrics": dict(zip(METRICS, X)), "samples": smp,
            "G_true": ev.G_true, "G_model": ev.G_model,
            "tip_world_true": ev.world_true, "tip_world_model": ev.world_model,
            "timing_s": {"sampling": t1 - t0, "evaluation": t2 - t1, "bootstrap": t3 - t2,
                         "total": t3 - t0}}


class _BinValues:
    """The values of one metric in one histogram bin, gathered in pass 2 of a streamed run."""

    def __init__(self, metric, key, count):
        self.metric, self.key, self.count = metric, key, count
        # beyond the limit only the extremes are kept: enough if the bin holds one repeated value
        self.values = np.empty(count) if count <= _BIN_VALUES_MAX else None
        self.filled = 0
        self.lo, self.hi = math.inf, -math.inf

    def add(self, values):
        if self.values is not None:
            self.values[self.filled:self.filled + values.size] = values
        elif values.size:
            self.lo, self.hi = min(self.lo, values.min()), max(self.hi, values.max())
        self.filled += values.size

    def order_statistic(self, k):
        """The value of 0-based rank ``k`` among the bin's values."""
        if self.filled != self.count:
            raise RuntimeError(f"monte_carlo: pass 2 found {self.filled} {self.metric} values in a "
                               f"histogram bin where pass 1 counted {self.count}: the regenerated "
                               f"samples differ from the first pass")
        if self.values is not None:
            self.values.partition(k)
            return self.values[k]
        if self.lo == self.hi:      # one repeated value, e.g. a metric that is 0 for every sample
            return self.lo
        edges = np.array([self.key, self.key + 1], dtype=np.int64) << _KEY_SHIFT
        lo_edge, hi_edge = edges.view(np.float64)
        raise RuntimeError(f"monte_carlo: {self.count} values of {self.metric} lie in the "
                           f"histogram bin [{lo_edge:.6g}, {hi_edge:.6g}) that holds a requested "
                           f"order statistic; selecting it exactly would hold more than "
                           f"{_BIN_VALUES_MAX} values in memory.  Use a smaller n")


def _streamed_run(arm, q, n, seed, priors, alpha0, beta0, engine, *, n_boot, percentile,
                  ci_level, chunk, progress):
    """The statistics of every metric in bounded memory: two passes over regenerated chunks.

    Pass 1: exact maximum, per-chunk sums (their total by ``math.fsum``) and a histogram of
    the top 20 bits of every value's float64 pattern.  The bins holding the ranks needed
    (the percentile's two order statistics and the interval's two) follow from the
    histogram; pass 2 regenerates the same chunks and keeps only the values in those bins,
    where ``ndarray.partition`` selects the order statistics exactly.
    """
    timing = {"sampling": 0.0, "evaluation": 0.0, "bootstrap": 0.0}

    def metric_chunks(stage):
        """Per chunk: its metrics, one contiguous row per metric (7, m), G_model, world_model.
        The C engine's metrics are views of arrays the next chunk reuses."""
        mech_rng, att_rng = _prior_streams(seed)
        draw_buffers, result_buffers = engine.chunk_buffers(min(chunk, n))
        for first in range(0, n, chunk):
            m = min(chunk, n - first)
            t0 = time.perf_counter()
            smp = engine.draw(arm, priors, mech_rng, att_rng, m, first, **draw_buffers)
            t1 = time.perf_counter()
            ev = engine.evaluate(arm, q, smp, alpha0, beta0=beta0, **result_buffers)
            cols, G_model, world_model = ev.X, ev.G_model, ev.world_model
            del smp, ev             # only the metrics stay alive while the chunk is reduced
            t2 = time.perf_counter()
            yield cols, G_model, world_model
            timing["sampling"] += t1 - t0
            timing["evaluation"] += t2 - t1
            timing["bootstrap"] += time.perf_counter() - t2
            if progress is not None:
                progress(first + m, n, stage)

    k0, k1, t = _order_positions(n, percentile)
    ranks = [k0, k1]
    if n_boot:
        low, high = _order_statistic_ranks(n, percentile, ci_level)
        ranks += [low - 1, high - 1]

    n_metrics = len(METRICS)
    hist = np.zeros((n_metrics, _KEY_BINS), dtype=np.int64)
    maxima = np.full(n_metrics, -np.inf)
    sums = []
    for cols, G_model, world_model in metric_chunks("pass 1/2"):
        np.maximum(maxima, cols.max(axis=1), out=maxima)
        sums.append(cols.sum(axis=1))               # pairwise summation along each row
        # The metrics are norms (>= +0.0): their int64 bit patterns are non-negative and
        # ordered as the values, so the top bits are a monotonic histogram key.
        keys = cols.view(np.int64) >> _KEY_SHIFT
        for j, key in enumerate(keys):
            first_key = int(key.min())
            counts = np.bincount(key - first_key)
            hist[j, first_key:first_key + counts.size] += counts
    means = [math.fsum(s[j] for s in sums) / n for j in range(n_metrics)]

    bins, rank_in_bin = [], []                      # per metric: {key: _BinValues}, per rank
    for j, name in enumerate(METRICS):
        cum = np.cumsum(hist[j])
        keys_at = np.searchsorted(cum, ranks, side="right")      # first bin with cum > rank
        below = cum[keys_at] - hist[j, keys_at]
        bins.append({int(b): _BinValues(name, int(b), int(hist[j, b])) for b in keys_at})
        rank_in_bin.append([(int(b), r - int(c)) for b, r, c in zip(keys_at, ranks, below)])
    del hist

    for cols, _, _ in metric_chunks("pass 2/2"):
        keys = cols.view(np.int64) >> _KEY_SHIFT
        for j, metric_bins in enumerate(bins):
            for b, values in metric_bins.items():
                values.add(cols[j][keys[j] == b])

    t0 = time.perf_counter()
    at = np.array([[bins[j][b].order_statistic(r) for b, r in rank_in_bin[j]]
                   for j in range(n_metrics)])      # (7, len(ranks))
    est = _lerp(at[:, 0], at[:, 1], t)
    cis = list(zip(at[:, 2], at[:, 3])) if n_boot else [None] * n_metrics
    timing["bootstrap"] += time.perf_counter() - t0
    timing["total"] = sum(timing.values())
    return {"p95": est, "ci": cis, "max": maxima, "mean": means,
            "metrics": None, "samples": None, "G_true": None, "G_model": G_model,
            "tip_world_true": None, "tip_world_model": world_model, "timing_s": timing}


def monte_carlo(arm, q, n=1000, seed=42, pitch_deg=10.0, roll_deg=0.0, *, mass_rel=0.05, com_rel=0.05,
                payload_mean=15.0, payload_sd=0.5, attitude_sd_deg=0.25, pitch_sd_deg=None,
                roll_sd_deg=None, n_boot=2000, percentile=95.0, ci_level=0.95, check_limits=True,
                backend="c", ci_method="auto", chunk=None, progress=None, posterior=None):
    """Monte Carlo gravity-torque and sensing-point uncertainty at one posture (Table 5).

    Definitions of "true", "model" and every metric: module docstring.  Up to
    :data:`STREAM_MIN_N` samples (and without ``chunk``) the run is held in
    memory; beyond, it streams: the samples are generated, evaluated and
    reduced chunk by chunk, twice (module docstring, "Summary statistics"),
    in memory bounded independently of ``n``, and the per-sample arrays are
    not returned.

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
    roll_deg : float
        Nominal chassis roll [deg], in (-90, 90) (paper: 0).  The model's attitude is
        ``(pitch_deg, roll_deg)``, each sample's ``(pitch_deg + d_alpha, roll_deg +
        d_beta)``; with 0 the results are those of the roll-free model bit for bit.
    mass_rel, com_rel, payload_mean, payload_sd, attitude_sd_deg : float
        The priors; see :func:`sample_priors`.  Defaults: paper Section 2.5.
    pitch_sd_deg, roll_sd_deg : float, optional
        Per-axis overrides of ``attitude_sd_deg``; see :func:`sample_priors`.
    n_boot : int
        Bootstrap resamples for the percentile interval, >= 0; 0 skips the
        interval (``ci`` is then ``None``), whatever ``ci_method``.  With the
        order-statistic interval any ``n_boot >= 1`` asks for the interval
        (nothing is resampled).  The bootstrap costs about ``n_boot * n``
        random draws: at ``n = 10**6`` use 0 or a few hundred.
    percentile, ci_level : float
        The reported percentile (95) and the interval coverage (0.95).
    check_limits : bool
        Reject postures outside the joint limits.
    backend : {'c', 'reference'}
        How the samples are drawn and evaluated: ``'c'`` (default), in C
        (``slopesim/csrc/mc_sampling.c``, one pass of the kernel in
        ``slopesim/csrc/mc_kernels.c``, the p95's order statistics selected in
        C); ``'reference'``, the NumPy draw, batched model calls through
        ``arm`` and NumPy.  Both draw the same samples bit for bit (module
        docstring, "Random streams").
    ci_method : {'auto', 'bootstrap', 'order_statistic'}
        The percentile interval: ``'bootstrap'`` (:func:`bootstrap_percentile`,
        needs every sample in memory), ``'order_statistic'`` (the
        distribution-free binomial interval of
        :func:`order_statistic_interval`: coverage >= ``ci_level``), or
        ``'auto'`` (default): bootstrap up to :data:`BOOTSTRAP_MAX_N` samples,
        order statistic above (and always when streaming).  ``'bootstrap'``
        with a streamed run is an error.
    chunk : int, optional
        Stream with chunks of this many samples (>= 1), whatever ``n``.  By
        default runs with ``n > STREAM_MIN_N`` stream with chunks of
        :data:`STREAM_CHUNK` samples.  The results do not depend on it: the
        chunks are consecutive pieces of the same random streams, and the
        percentile, interval and maximum are exact order statistics (``mean``
        agrees to rounding, ~1e-15 relative).
    progress : callable, optional
        Streamed runs only: called as ``progress(done, total, stage)`` after
        every chunk of each pass, ``stage`` being ``'pass 1/2'`` or
        ``'pass 2/2'``, ``done`` the samples of that pass finished so far and
        ``total = n`` (``done`` restarts for pass 2 and reaches ``n`` in each
        pass).  Never called on the in-memory path.  An exception it raises
        (``KeyboardInterrupt`` to stop a run) propagates; nothing is left
        behind.
    posterior : slopesim.posterior.GravityPosterior, optional
        Replace the mechanical priors (``mass_rel``, ``com_rel``, ``payload_*``,
        then ignored) by an identified posterior of the gravity base
        parameters (:func:`slopesim.posterior.load_identified`); ``arm`` is
        then the identified set, the model.  The attitude errors are drawn as
        without it.  Samples are drawn with NumPy on both backends.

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
        ``config``: the arguments and conventions used (``pitch_deg`` and
        ``roll_deg`` included), with ``ci_method``
        as resolved (``'bootstrap'`` or ``'order_statistic'``), ``streamed``
        (bool) and ``chunk`` (samples per chunk, None in memory);
        ``timing_s``: wall time of the sampling, evaluation and statistics
        (``bootstrap``: the p95/interval step, also when ``n_boot = 0`` or
        the interval is the order-statistic one; streamed: summed over both
        passes, the histogram and selection counting as ``bootstrap``).
        In a streamed run ``metrics``, ``samples``, ``G_true`` and
        ``tip_world_true`` are None (they would take O(n) memory).

    Raises
    ------
    ValueError
        Bad argument (named in the message, with its valid range), a sample
        with ``||G_true|| = 0`` (relative torque error undefined), or
        ``ci_method='bootstrap'`` with a streamed run.
    RuntimeError
        Streamed run only, practically never: more than 50 million distinct
        values of one metric in the histogram bin of a requested order
        statistic (a bin spans 1/256 of an octave of values).
    """
    _check_arm(arm)
    q = _check_q(arm, q, check_limits)
    n = integer_at_least("n", n, 1)
    if n > MAX_N:
        raise ValueError(f"n: at most {MAX_N:.0e} samples (a streamed run keeps ~1 % of the samples of "
                         f"the bins around the percentile: ~1 GB at {MAX_N:.0e}), got {n}")
    seed = integer_at_least("seed", seed, 0)
    pitch_deg = _check_pitch(pitch_deg)
    roll_deg = _check_roll(roll_deg)
    priors = _check_priors(mass_rel, com_rel, payload_mean, payload_sd, attitude_sd_deg,
                           pitch_sd_deg, roll_sd_deg)
    n_boot = _check_n_boot(integer_at_least("n_boot", n_boot, 0))
    percentile = _check_open_unit("percentile", percentile, 100.0)
    ci_level = _check_open_unit("ci_level", ci_level)
    backend = check_backend(backend)
    if ci_method not in CI_METHODS:
        raise ValueError(f"ci_method: expected one of {', '.join(map(repr, CI_METHODS))}, "
                         f"got {ci_method!r}")
    if chunk is not None:
        chunk = integer_at_least("chunk", chunk, 1)
    if progress is not None and not callable(progress):
        raise ValueError(f"progress: expected a callable progress(done, total, stage) or None, "
                         f"got {type(progress).__name__}")

    streamed = chunk is not None or n > STREAM_MIN_N
    if streamed:
        if ci_method == "bootstrap":
            why = (f"chunk = {chunk} is given" if chunk is not None
                   else f"n = {n} > STREAM_MIN_N = {STREAM_MIN_N}")
            raise ValueError(f"ci_method: 'bootstrap' needs all n samples in memory (every "
                             f"resample draws n of them), but this run streams its samples "
                             f"({why}); use ci_method='order_statistic' (what 'auto' chooses) "
                             f"or n_boot=0")
        ci_method = "order_statistic"
        chunk = STREAM_CHUNK if chunk is None else chunk
    elif ci_method == "auto":
        ci_method = "bootstrap" if n <= BOOTSTRAP_MAX_N else "order_statistic"

    alpha0, beta0 = math.radians(pitch_deg), math.radians(roll_deg)
    engine = _ENGINES[backend]
    if posterior is not None:
        from .posterior import GravityPosterior
        if not isinstance(posterior, GravityPosterior):
            raise ValueError(f"posterior: expected a GravityPosterior (slopesim.posterior.load_identified) "
                             f"or None, got {type(posterior).__name__}")
        priors = {"pitch_sd_deg": priors["pitch_sd_deg"], "roll_sd_deg": priors["roll_sd_deg"],
                  "attitude_sd_deg": priors["attitude_sd_deg"], "posterior": posterior}
        engine = engine._replace(draw=_draw_posterior)
    stats = dict(n_boot=n_boot, percentile=percentile, ci_level=ci_level)
    if streamed:
        run = _streamed_run(arm, q, n, seed, priors, alpha0, beta0, engine, **stats, chunk=chunk,
                            progress=progress)
    else:
        run = _in_memory_run(arm, q, n, seed, priors, alpha0, beta0, engine, **stats,
                             ci_method=ci_method, backend=backend)

    ci_note = _interval_unsupported(n, percentile, ci_level, ci_method) if n_boot else None
    summary = {}
    for j, m in enumerate(METRICS):
        ci = None if ci_note else run["ci"][j]
        summary[m] = {"p95": float(run["p95"][j]),
                      "ci": None if ci is None else (float(ci[0]), float(ci[1])),
                      "max": float(run["max"][j]), "mean": float(run["mean"][j])}

    interval = ({"bootstrap_rng": f"numpy.random.default_rng([{seed}, {_BOOT_STREAM}])"}
                if ci_method == "bootstrap" else {})
    shown = {k: (v.describe() if k == "posterior" else v) for k, v in priors.items()}
    config = {"q_rad": q.tolist(), "q_deg": np.degrees(q).tolist(), "n": n, "seed": seed,
              "pitch_deg": pitch_deg, "roll_deg": roll_deg, **shown, "n_boot": n_boot, "percentile": percentile,
              "ci_level": ci_level, "ci_method": ci_method, **interval,
              "inertia": "nominal (G and the tool point do not depend on I_k)",
              "arm_backend": arm.backend.name, "backend": backend, "params_source": arm.params.source,
              "streamed": streamed, "chunk": chunk, **({"ci_note": ci_note} if ci_note else {})}
    return {"metrics": run["metrics"], "summary": summary, "samples": run["samples"],
            "G_true": run["G_true"], "G_model": run["G_model"],
            "tip_world_true": run["tip_world_true"], "tip_world_model": run["tip_world_model"],
            "config": config, "timing_s": run["timing_s"]}


def p95_convergence(arm, q, ns=(1000, 10000, 100000), seed=42, *, n_boot=2000, **kwargs):
    """The summary statistics of :func:`monte_carlo` for several sample sizes, same seed.

    The sample sets are nested (the first ``N`` samples of a larger run are
    the run of size ``N``), so the table shows one sample set being refined.
    Sizes above :data:`STREAM_MIN_N` are streamed (with the order-statistic
    interval under the default ``ci_method='auto'``), so large sizes run in
    bounded memory.

    Parameters
    ----------
    arm, q, seed :
        As for :func:`monte_carlo`.
    ns : sequence of int
        Sample sizes, each >= 1.
    n_boot : int
        Bootstrap resamples per size (0 skips the intervals).
    **kwargs
        Further keyword arguments of :func:`monte_carlo` (priors, pitch_deg, roll_deg,
        posterior, chunk, ...), passed to every run.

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
    if cfg["ci_method"] == "bootstrap":
        interval = f"{cfg['n_boot']} bootstrap resamples"
    elif cfg["n_boot"]:
        interval = f"order-statistic {100 * cfg['ci_level']:g} % interval"
    else:
        interval = "no interval"
    lines = [(f"Monte Carlo at q = ({', '.join(f'{v:g}' for v in cfg['q_deg'])}) deg, "
              f"pitch {cfg['pitch_deg']:g} deg, roll {cfg.get('roll_deg', 0.0):g} deg, "
              f"N = {cfg['n']}, seed {cfg['seed']}, {interval}"),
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
