"""Parameter identification from measured joint torques (``slopesim identify``).

The dynamics are linear in the base parameters (:mod:`slopesim.regressor`)::

    moving samples   tau = Y_b(q, qd, qdd; g^S) beta        beta: 9 base parameters
    static holds     tau = Y_G(q; g^S) beta_G                beta_G: the 6 first moments

Method
------
1. Every log is split into segments and prepared (:func:`slopesim.measurements.prepare_segments`:
   static holds vs moving segments, rates and accelerations filtered when not given).
   Some segments are held out for validation (default: every :data:`DEFAULT_HOLDOUT_EVERY`-th
   segment of each kind, counted separately for moving and static segments).
2. The regressor of the fit segments is stacked (one batch call per kind): moving segments
   use Y_b, static holds Y_G in the gravity columns.  When no moving segment is fitted (only
   static holds, or ``static_only``), the 6 gravity base parameters are identified and the
   three YYR are reported as unidentifiable (``kind = 'static'``).
3. Weighted least squares: ordinary least squares first, then the per-joint residual
   variance sigma_j^2 = RSS_j / (N - p/3) weights each joint's equations by 1/sigma_j^2,
   repeated until sigma is stable (relative 1e-6, at most :data:`MAX_ITERATIONS` passes).
   The columns are scaled to unit norm; the numerical rank comes from the singular values
   of this weighted, column-scaled matrix (relative tolerance ``rank_tol``, default
   :data:`DEFAULT_RANK_TOL`), its condition number is reported.  A rank-deficient matrix
   is a ValueError naming each unexcited combination of base parameters (a basis of the
   null space in reduced echelon form, in SI).
4. Covariance ``H^-1 = (A^T A + P)^-1`` with ``A`` the weighted regressor and ``P`` the prior
   precision (0 without a prior), plus the attitude error: the logged pitch and roll carry
   an error that is constant over each file (an IMU's bias and misalignment, common to one
   log; sd ``attitude_sd_deg``, default :data:`DEFAULT_ATTITUDE_SD_DEG`;
   ``attitude_bias_per='segment'`` for one bias per segment).  It is carried with a prior
   too, also when the prior is what makes a rank-deficient problem solvable.  A bias delta_s moves segment s's torques by J_s delta_s, J_s = dG/d(pitch,
   roll) = Y_G(q; dg^S/d(pitch, roll)) beta_G; being correlated over the segment it does
   not average out like the torque noise, and the sandwich term
   ``H^-1 (sum_s sd^2 u_s u_s^T) H^-1``, ``u_s = sum_{i in s} A_i^T W J_i``, is added.
   It matters most for the normal first moments MZR_k: a pitch error rotates g^S in the
   arm plane exactly as rotating every (MXR_k, MZR_k) would, so MZR_k is known no better
   than MXR_k times the attitude error.  95 % intervals from Student's t with N_eq - p
   degrees of freedom.  Standardised residuals r / sigma_j above ``outlier_sigma`` (default 4) are
   reported (count and the worst, with file and data row); they are not removed.
5. Prior (optional): beta ~ N(beta_prior, diag(s^2)) with s_j = ``prior_rel_std`` (default
   0.2) times |beta_prior_j|, and for an MZR_k (often 0 for a straight link) the relative
   std times |MXR_k prior| of the same link; it is added as extra rows (Gaussian
   regularisation, i.e. the posterior mean and covariance).  With a prior, data that do
   not excite a combination no longer fail: the combination is reported as prior-determined.
6. A physically consistent parameter set (:func:`consistent_parameters`): masses are not
   identifiable, so they are taken from the prior (else ``params``, else the E20 set); com,
   com_normal (and inertia, kind 'full') follow uniquely from the base parameters and those
   masses.  When that gives a CoM outside [0, L], |com_normal| > L or an inertia <= 0, the
   masses closest to the chosen ones (least squares in log mass) for which the set is
   feasible (with a relative margin :data:`CONSISTENCY_MARGIN`) are found with SLSQP.
   For kind 'static', the inertias about the CoM come from the same source as the masses.

Output folder (:func:`write_identification`, written as a unit by
:func:`slopesim.results.replace_folder`): ``identified.toml``, ``base_parameters.json``,
``report.md``, ``torque_fit.png``, ``torque_holdout.png`` (when there is a hold-out) and
``provenance.json``.

Example
-------
>>> from slopesim.identification import identify, write_identification
>>> res = identify(["sweeps.csv", "holds.csv"], prior="my_arm.toml")   # doctest: +SKIP
>>> res.values, res.std, res.params.com                                # doctest: +SKIP
>>> write_identification(res, "ident")                                 # doctest: +SKIP
"""

import math
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import measurements as _meas
from ._validate import cli_number, number_in_range
from .params import LINKS, ArmParams, load_params
from .regressor import BASE_EXPRESSIONS, BASE_NAMES, BASE_UNITS, GRAVITY_BASE_INDEX, GRAVITY_BASE_NAMES

__all__ = [
    "IdentificationResult", "identify", "write_identification", "consistent_parameters",
    "params_toml", "unexcited_combinations", "add_parsers",
    "DEFAULT_PRIOR_REL_STD", "DEFAULT_HOLDOUT_EVERY", "DEFAULT_OUTLIER_SIGMA", "DEFAULT_RANK_TOL",
    "MAX_ITERATIONS", "CONSISTENCY_MARGIN", "DEFAULT_ATTITUDE_SD_DEG", "ATTITUDE_BIAS_GROUPS",
    "DEFAULT_ATTITUDE_BIAS_PER", "MAX_TOTAL_SAMPLES",
]
#: Most samples of all files of one identification together (the regressor takes 216 bytes a sample).
MAX_TOTAL_SAMPLES = _meas.MAX_TOTAL_SAMPLES

#: Prior std of each base parameter relative to its prior value.
DEFAULT_PRIOR_REL_STD = 0.2
#: Every n-th segment of each kind is held out by default.
DEFAULT_HOLDOUT_EVERY = 5
#: Standardised residuals above this are outliers.
DEFAULT_OUTLIER_SIGMA = 4.0
#: Singular values below this fraction of the largest count as zero.
DEFAULT_RANK_TOL = 1e-6
#: Passes of the re-weighting.
MAX_ITERATIONS = 50
#: Relative margin kept from the feasibility bounds when the masses must be adjusted.
CONSISTENCY_MARGIN = 1e-6
#: Worst outliers listed.
N_WORST_OUTLIERS = 10
#: Standard deviation of the logged attitude's error (a bias per file by default) [deg].
DEFAULT_ATTITUDE_SD_DEG = 0.1
ATTITUDE_BIAS_GROUPS = ("dataset", "segment")
#: What shares one attitude bias by default: the whole file (an IMU's bias and misalignment are
#: common to one log; ``simulate-measurements`` draws one per record by default too).
DEFAULT_ATTITUDE_BIAS_PER = "dataset"
_YYR_NAMES = tuple(n for n in BASE_NAMES if n.startswith("YYR"))


@dataclass
class IdentificationResult:
    """Everything :func:`identify` found (arrays in SI, order of ``names``).

    Attributes
    ----------
    kind : {'full', 'static'}
        9 base parameters from motion, or the 6 gravity base parameters from static holds.
    names : tuple of str
        Identified parameters (:data:`slopesim.regressor.BASE_NAMES` or ``GRAVITY_BASE_NAMES``).
    values, std : ndarray (p,)
        Estimates and standard deviations.
    ci95 : ndarray (p, 2)
        95 % intervals (Student's t, ``dof`` degrees of freedom).
    covariance : ndarray (p, p)
    prior_values, prior_std : ndarray (p,) or None
    unidentifiable : tuple of str
        Base parameters these data cannot identify (the YYR for kind 'static').
    prior_determined : list of str
        Combinations the data do not excite, fixed by the prior (only with a prior).
    condition_number : float
        Of the weighted, column-scaled stacked regressor (data rows only; inf if rank deficient).
    condition_number_with_prior : float or None
    singular_values : ndarray
        Of that matrix, relative to the largest.
    joint_sigma : ndarray (3,)
        Per-joint residual std [N m] (the weights).
    dof : int
    n_samples, n_holdout_samples : int
        Samples in the fit and in the hold-out.
    n_segments : int
        Segments fitted.
    residual_rms_fit : ndarray (3,)
    residual_rms_holdout : ndarray (3,) or None
    outliers : dict
    params : ArmParams
        The physically consistent set (reproduces ``values``).
    base_parameters : ndarray (9,)
        All base parameters of ``params`` (:data:`BASE_NAMES` order).
    consistency_note : str
        Where masses (and inertias) came from and whether they were adjusted.
    segments : list of Segment
    roles : list of str
        Per segment: 'fit', 'holdout', 'skipped' (unusable) or 'excluded' (moving with static_only).
    holdout_note : str
    fit, holdout : dict
        ``tau``, ``predicted`` (n, 3) and ``segment`` (n,) index into ``segments``; holdout None if none.
    files : list of dict
        path, sha256, rows, segments of every input.
    options : dict
    seconds : float
        Time taken by :func:`identify`.
    """

    kind: str
    names: tuple
    values: np.ndarray
    std: np.ndarray
    ci95: np.ndarray
    covariance: np.ndarray
    prior_values: np.ndarray
    prior_std: np.ndarray
    unidentifiable: tuple
    prior_determined: list
    condition_number: float
    condition_number_with_prior: float
    singular_values: np.ndarray
    joint_sigma: np.ndarray
    dof: int
    n_samples: int
    n_holdout_samples: int
    n_segments: int
    residual_rms_fit: np.ndarray
    residual_rms_holdout: np.ndarray
    outliers: dict
    params: ArmParams
    base_parameters: np.ndarray
    consistency_note: str
    segments: list
    roles: list
    holdout_note: str
    fit: dict
    holdout: dict
    files: list
    options: dict
    geometry: ArmParams = None
    geometry_source: str = ""
    mass_source: str = ""
    seconds: float = 0.0
    extra: dict = field(default_factory=dict)

    def value(self, name):
        """Estimate of one parameter by name."""
        return float(self.values[self.names.index(name)])

    def to_json(self):
        """The content of ``base_parameters.json`` (a dict of plain Python values)."""
        from . import __version__
        params = []
        for k, n in enumerate(self.names):
            entry = {"name": n, "expression": BASE_EXPRESSIONS[n], "unit": BASE_UNITS[n],
                     "value": float(self.values[k]), "std": float(self.std[k]),
                     "ci95": [float(self.ci95[k, 0]), float(self.ci95[k, 1])]}
            if self.prior_values is not None:
                entry["prior_value"] = float(self.prior_values[k])
                entry["prior_std"] = float(self.prior_std[k])
            params.append(entry)
        return {
            "slopesim_version": __version__,
            "kind": self.kind,
            "names": list(self.names),
            "parameters": params,
            "covariance": self.covariance.tolist(),
            "unidentifiable": list(self.unidentifiable),
            "prior_determined": list(self.prior_determined),
            "condition_number": _finite_or_none(self.condition_number),
            "condition_number_with_prior": _finite_or_none(self.condition_number_with_prior),
            "n_samples": int(self.n_samples),
            "n_segments": int(self.n_segments),
            "n_holdout_samples": int(self.n_holdout_samples),
            "n_holdout_segments": int(sum(r == "holdout" for r in self.roles)),
            "dof": int(self.dof),
            "joint_sigma_Nm": self.joint_sigma.tolist(),
            "residual_rms_Nm": {"fit": self.residual_rms_fit.tolist(),
                                "holdout": None if self.residual_rms_holdout is None
                                else self.residual_rms_holdout.tolist()},
            "outliers": self.outliers,
            "segments": [_segment_summary(i, s, r) for i, (s, r) in enumerate(zip(self.segments, self.roles))],
            "consistent_parameters": {"file": "identified.toml", "note": self.consistency_note,
                                      **self.params.as_dict()},
            "notes": list(self.extra.get("notes", [])),
            "provenance": {"files": self.files, "options": self.options},
        }


def _finite_or_none(x):
    return None if x is None or not math.isfinite(x) else float(x)


def _segment_summary(i, s, role):
    return {"number": i + 1, "file": s.source, "segment_in_file": s.number, "label": s.label,
            "data_rows": [s.first_row, s.last_row], "samples": int(s.n), "kind": s.kind, "role": role,
            "max_rate_rad_s": _finite_or_none(s.max_rate), "note": s.note}


# ----------------------------------------------------------------------------- inputs

def _as_params(value, what):
    if value is None or isinstance(value, ArmParams):
        return value
    try:
        return load_params(value)
    except ValueError as exc:
        raise ValueError(f"{what}: {exc}") from None


def _check_number(name, value, lo, hi, lo_open=False):
    return number_in_range(name, value, lo, hi, lo_open=lo_open)


def _load_all(datasets, allow_extra_columns):
    """The Measurements of every dataset; a file given twice (same SHA-256) and more than
    :data:`MAX_TOTAL_SAMPLES` samples in all are refused."""
    if isinstance(datasets, (str, Path, _meas.Measurements)):
        datasets = [datasets]
    out, seen, total = [], {}, 0
    for d in datasets:
        m = d if isinstance(d, _meas.Measurements) else _meas.load_measurements(
            d, allow_extra_columns=allow_extra_columns)
        if m.sha256 is not None:
            if m.sha256 in seen:
                raise ValueError(f"datasets: {m.source} and {seen[m.sha256]} hold the same data (sha256 "
                                 f"{m.sha256[:16]}…): a file given twice counts its samples twice and narrows every "
                                 "interval by sqrt(2); give each file once")
            seen[m.sha256] = m.source
        total += m.n
        if total > MAX_TOTAL_SAMPLES:
            raise ValueError(f"datasets: more than {MAX_TOTAL_SAMPLES} samples in all (reached at {m.source}, "
                             f"{total} so far): the most one identification takes; decimate the logs or identify "
                             "from fewer files")
        out.append(m)
    if not out:
        raise ValueError("datasets: no measurement file given")
    return out


def _holdout_roles(segments, usable, holdout, holdout_segments):
    """Role of each usable segment index: 'fit' or 'holdout'; and a note."""
    roles = {}
    if holdout_segments is not None:
        chosen = set()
        for v in holdout_segments:
            if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or not 1 <= v <= len(segments):
                raise ValueError(f"holdout_segments: {v!r} is not a segment number (valid: 1 to {len(segments)}, "
                                 f"as numbered in report.md)")
            if (v - 1) not in usable:
                raise ValueError(f"holdout_segments: segment {v} is not used ({segments[v - 1].note})")
            chosen.add(v - 1)
        for i in usable:
            roles[i] = "holdout" if i in chosen else "fit"
        note = f"segments {', '.join(str(i + 1) for i in sorted(chosen))} held out (chosen)" if chosen \
            else "no segment held out (none chosen)"
        return roles, note
    for i in usable:
        roles[i] = "fit"
    notes = []
    for kind in ("moving", "static"):
        idx = [i for i in usable if segments[i].kind == kind]
        if not idx:
            continue
        if holdout is None:
            pick = idx[DEFAULT_HOLDOUT_EVERY - 1::DEFAULT_HOLDOUT_EVERY]
            rule = f"every {DEFAULT_HOLDOUT_EVERY}th {kind} segment"
        else:
            nh = int(math.floor(holdout * len(idx) + 0.5))
            nh = min(nh, len(idx) - 1)
            pick = [idx[int((k + 0.5) * len(idx) / nh)] for k in range(nh)] if nh > 0 else []
            rule = f"a fraction {holdout:g} of the {kind} segments"
        for i in pick:
            roles[i] = "holdout"
        if pick:
            notes.append(f"{rule} held out ({len(pick)} of {len(idx)}: {', '.join(str(i + 1) for i in pick)})")
        elif holdout == 0:
            notes.append(f"no {kind} segment held out (holdout 0)")
        else:
            notes.append(f"too few {kind} segments ({len(idx)}) for a hold-out by {rule}")
    return roles, "; ".join(notes) if notes else "no segments"


# ----------------------------------------------------------------------------- regression

#: Samples per block when the regressor is built and reduced (bounds the temporaries).
_BLOCK = 65536


def _blocks(segs):
    """(segment index, segment, slice within it, rows in the stack) in blocks of at most _BLOCK samples."""
    off = 0
    for i, s in segs:
        for a in range(0, s.n, _BLOCK):
            b = min(a + _BLOCK, s.n)
            yield i, s, slice(a, b), slice(off + a, off + b)
        off += s.n


def _stack(arm, segs, kind):
    """Stacked regressor (n, 3, p), torques (n, 3), segment index (n,), built block by block into
    arrays allocated once (no concatenated copies of the segments' arrays)."""
    p = len(BASE_NAMES) if kind == "full" else len(GRAVITY_BASE_NAMES)
    n = sum(s.n for _, s in segs)
    Y = np.zeros((n, 3, p))
    tau = np.empty((n, 3))
    seg_index = np.empty(n, dtype=np.int64)
    gcols = list(GRAVITY_BASE_INDEX) if kind == "full" else list(range(p))
    for i, s, sl, rows in _blocks(segs):
        g_s = np.asarray(arm.gravity_vector(s.pitch[sl], s.roll[sl], s.swing[sl])).reshape(-1, 3)
        if s.kind == "static":
            YG = np.asarray(arm.gravity_regressor(s.q[sl], g_s)).reshape(-1, 3, len(gcols))
            if kind == "full":
                Y[rows, :, gcols] = YG
            else:
                Y[rows] = YG
        else:
            if kind != "full":
                raise AssertionError("moving samples in a static identification")
            Y[rows] = np.asarray(arm.base_regressor(s.q[sl], s.qd[sl], s.qdd[sl], g_s)).reshape(-1, 3, p)
        tau[rows] = s.tau[sl]
        seg_index[rows] = i
    return Y, tau, seg_index


def _rref(M, tol=1e-10):
    """Reduced row echelon form of the rows of M (a basis of a subspace), pivots scaled to 1."""
    A = np.array(M, dtype=float)
    A = A / np.abs(A).max(axis=1, keepdims=True)
    rows, cols = A.shape
    r = 0
    for c in range(cols):
        if r >= rows:
            break
        piv = r + int(np.argmax(np.abs(A[r:, c])))
        if abs(A[piv, c]) <= tol:
            continue
        A[[r, piv]] = A[[piv, r]]
        A[r] /= A[r, c]
        for k in range(rows):
            if k != r:
                A[k] -= A[k, c] * A[r]
        r += 1
    return A[:r]


def unexcited_combinations(directions, names, rel_tol=1e-4):
    """Readable combinations ``"MXR3 + 0.5 MZR3"`` for null-space directions (rows, SI).

    The rows are brought to reduced echelon form (each combination has a leading parameter
    with coefficient 1); coefficients below ``rel_tol`` of the row's largest are dropped.
    """
    out = []
    for row in _rref(np.atleast_2d(directions)):
        big = np.abs(row).max()
        lead = int(np.flatnonzero(np.abs(row) > 1e-12)[0])    # the pivot, coefficient 1
        rest = [k for k in np.argsort(-np.abs(row), kind="stable") if k != lead and abs(row[k]) >= rel_tol * big]
        text = names[lead]
        for k in rest:
            mag = abs(row[k])
            coef = "" if abs(mag - 1) < 1e-12 else f"{mag:.6g} "
            text += f" {'-' if row[k] < 0 else '+'} {coef}{names[k]}"
        out.append(text)
    return out


def _prior_std(names, prior_beta_all, rel):
    """Prior std per identified name (see the module docstring)."""
    full = dict(zip(BASE_NAMES, prior_beta_all))
    s = []
    for n in names:
        v = abs(full[n])
        if n.startswith("MZR"):
            v = max(v, abs(full["MXR" + n[3:]]))
        s.append(rel * v)
    s = np.array(s)
    if not (s > 0).all():
        bad = [n for n, v in zip(names, s) if not v > 0]
        raise ValueError(f"prior: base parameter(s) {', '.join(bad)} of the prior are 0, so a relative prior "
                         f"std gives no spread")
    return s


def _r_factor(Yj, tj):
    """The (p+1, p+1) triangular factor of [Yj, tj] by blocks (tall-skinny QR): only R is kept."""
    p = Yj.shape[1]
    parts = []
    for a in range(0, Yj.shape[0], _BLOCK):
        M = np.empty((min(_BLOCK, Yj.shape[0] - a), p + 1))
        M[:, :p] = Yj[a:a + _BLOCK]
        M[:, p] = tj[a:a + _BLOCK]
        parts.append(np.linalg.qr(M, mode="r"))
        if len(parts) >= 64:
            parts = [np.linalg.qr(np.vstack(parts), mode="r")]
    R = np.linalg.qr(np.vstack(parts), mode="r")
    if R.shape[0] < p + 1:
        R = np.vstack([R, np.zeros((p + 1 - R.shape[0], p + 1))])
    return R


def _wls(Y, tau, prior_mean, prior_std, max_iterations=MAX_ITERATIONS):
    """Iterated per-joint weighted LS (see the module docstring). Returns a dict.

    Each joint's block is reduced once by a QR factorisation, Y_j = Q_j R_j: the weighted stacked
    problem min sum_j |tau_j - Y_j beta|^2 / sigma_j^2 is then the 3p x p problem
    min sum_j |Q_j^T tau_j - R_j beta|^2 / sigma_j^2 (same solution, same singular values), so a
    re-weighting pass costs nothing; residuals are always computed from the full data.
    """
    n, _, p = Y.shape
    dof_joint = n - p / 3.0
    Rs, cs = [], []
    for j in range(3):
        R = _r_factor(Y[:, j, :], tau[:, j])     # R of [Y_j, tau_j]: R_j and Q_j^T tau_j, no Q kept
        Rs.append(R[:p, :p])
        cs.append(R[:p, p])
    Rs, cs = np.array(Rs), np.array(cs)          # (3, p, p), (3, p)
    sigma = np.ones(3)
    floor = 1e-13 * np.maximum(np.sqrt(np.mean(tau ** 2, axis=0)), 1e-3)
    prev = None
    for it in range(max_iterations):
        A = (Rs / sigma[:, None, None]).reshape(-1, p)
        b = (cs / sigma[:, None]).reshape(-1)
        norms = np.linalg.norm(A, axis=0)
        norms[norms == 0] = 1.0
        D = 1.0 / norms
        As = A * D
        if prior_mean is not None:
            Aa = np.vstack([As, np.diag(D / prior_std)])
            ba = np.concatenate([b, prior_mean / prior_std])
        else:
            Aa, ba = As, b
        beta_s = np.linalg.lstsq(Aa, ba, rcond=None)[0]
        beta = D * beta_s
        r = tau - np.einsum("nij,j->ni", Y, beta)
        new = np.maximum(np.sqrt(np.sum(r ** 2, axis=0) / dof_joint), floor)
        converged = np.all(np.abs(new / sigma - 1) < 1e-6) or (
            prev is not None and np.all(np.abs(beta - prev) <= 1e-13 * np.abs(beta).max()))
        if it == 0:
            converged = False   # the OLS pass only gives the first weights
        if converged:
            break
        sigma, prev = new, beta
    # covariance and rank at the weights used for beta
    _, s, Vt = np.linalg.svd(As, full_matrices=False)
    _, sa, Vta = np.linalg.svd(Aa, full_matrices=False)
    with np.errstate(divide="ignore", invalid="ignore"):
        cov_s = (Vta.T / sa ** 2) @ Vta
    cov = cov_s * D[:, None] * D[None, :]
    return {"beta": beta, "residual": r, "sigma": sigma, "cov": cov, "s": s, "Vt": Vt, "D": D, "sa": sa, "Vta": Vta,
            "cond": float(s[0] / s[-1]) if s[-1] > 0 else float("inf"),
            "cond_prior": float(sa[0] / sa[-1]) if prior_mean is not None else None, "iterations": it + 1}


def _attitude_covariance(arm, segs, kind, beta, sol, group_of, sd, Y, rank):
    """Covariance of beta from an attitude bias shared by each group of samples (module docstring, 4).

    ``group_of[i]``: the group (bias) of segment i.  Built block by block: u_g = sum over the
    group's samples of A_i^T W J_i, never a per-sample array of the whole stack.
    """
    h = 1e-6
    beta_g = beta[list(GRAVITY_BASE_INDEX)] if kind == "full" else beta
    w = 1.0 / sol["sigma"] ** 2
    keys = sorted(set(group_of[i] for i, _ in segs))
    slot = {k: g for g, k in enumerate(keys)}
    u = np.zeros((len(keys), Y.shape[2], 2))
    for i, s, sl, rows in _blocks(segs):
        J = np.empty((sl.stop - sl.start, 3, 2))
        for a, (dp, dr) in enumerate(((h, 0.0), (0.0, h))):
            dg = (np.asarray(arm.gravity_vector(s.pitch[sl] + dp, s.roll[sl] + dr, s.swing[sl])).reshape(-1, 3)
                  - np.asarray(arm.gravity_vector(s.pitch[sl] - dp, s.roll[sl] - dr, s.swing[sl])).reshape(-1, 3)) \
                / (2 * h)
            J[:, :, a] = np.asarray(arm.gravity_regressor(s.q[sl], dg)).reshape(-1, 3, len(beta_g)) @ beta_g
        u[slot[group_of[i]]] += np.einsum("nip,i,nia->pa", Y[rows], w, J)     # sum of A_i^T W J_i
    # In the column-scaled basis u_s = D u, and the shift of beta_s by the biases is
    # cov_s u_s = Va diag(1/sa^2) Va^T u_s (Va, sa: the SVD of the scaled data + prior rows).
    # u_s lies in the row space of the data rows (their first ``rank`` right singular vectors):
    # it is projected on it, and directions with sa^2 below eps sa_max^2 (set by a prior far
    # weaker than the data) are left out: there the data fix nothing and the bias moves
    # nothing, and what rounding leaves would be amplified by 1/sa^2.  B B^T keeps it PSD.
    D = sol["D"]
    U = (u * D[None, :, None]).transpose(1, 0, 2).reshape(len(D), -1)
    Vr = sol["Vt"][:rank]
    U = Vr.T @ (Vr @ U)
    sa, Va = sol["sa"], sol["Vta"].T
    keep = sa ** 2 > np.finfo(float).eps * sa[0] ** 2
    B = D[:, None] * (Va[:, keep] @ ((Va[:, keep].T @ U) / sa[keep, None] ** 2))
    return sd * sd * (B @ B.T)


# ----------------------------------------------------------------------------- consistency

def _link_values(full, m, L):
    """c, cn, I (I only where the YYR are given) from base parameters and masses (the CoMs by
    :func:`slopesim.posterior.link_com`, the one inverse of the regrouping)."""
    from .posterior import link_com
    m = np.asarray(m, dtype=float)
    M = (m[1] + m[2], m[2], 0.0)
    cs, cns = link_com([full[f"MXR{k + 1}"] for k in range(3)], [full[f"MZR{k + 1}"] for k in range(3)], m, L)
    out = []
    for k in range(3):
        c, cn = float(cs[k]), float(cns[k])
        I = None
        if f"YYR{k + 1}" in full:
            mx, mz = c * m[k], cn * m[k]
            jyy = full[f"YYR{k + 1}"] - L[k] ** 2 * M[k]
            I = jyy - (mx * mx + mz * mz) / m[k]
        out.append((c, cn, I))
    return out


def _violations(full, m, L, inertia, margin=0.0):
    """List of (constraint text) that masses ``m`` violate; empty if feasible."""
    from .params import MAX_VALUE, MIN_PIVOT_INERTIA_FRACTION, MIN_VALUE
    bad = []
    for k, (c, cn, I) in enumerate(_link_values(full, m, L)):
        link = LINKS[k]
        I = inertia[k] if I is None else I
        if not MIN_VALUE["kg"] <= m[k] <= MAX_VALUE["kg"]:
            bad.append(f"{link}.mass {m[k]:.4g} kg outside [{MIN_VALUE['kg']:g}, {MAX_VALUE['kg']:g}]")
        if not margin * L[k] <= c <= (1 - margin) * L[k]:
            bad.append(f"{link}.com {c:.4g} m outside [0, {L[k]:g}]")
        if not abs(cn) <= (1 - margin) * L[k]:
            bad.append(f"|{link}.com_normal| {abs(cn):.4g} m > {L[k]:g}")
        floor = max(margin, MIN_PIVOT_INERTIA_FRACTION * (1 + 1e-6)) * m[k] * L[k] ** 2
        if not I >= (margin * m[k] * L[k] ** 2 if margin else np.nextafter(0, 1)) or I > MAX_VALUE["kg m^2"]:
            bad.append(f"{link}.inertia {I:.4g} kg m^2 not > 0")
        elif not I + m[k] * (c * c + cn * cn) >= floor:
            bad.append(f"{link} inertia about its pivot below {MIN_PIVOT_INERTIA_FRACTION:g} mass length^2")
    return bad


def _mass_interval(full, k, S, L, inertia_k, margin):
    """[lo, hi] of link k's mass for which its com, com_normal and inertia are feasible (relative
    margin ``margin``), given the mass S beyond it; (inf, -inf) if none."""
    from .params import MAX_VALUE, MIN_PIVOT_INERTIA_FRACTION, MIN_VALUE
    Lk = L[k]
    mx = full[f"MXR{k + 1}"] - Lk * S
    mz = abs(full[f"MZR{k + 1}"])
    empty = (math.inf, -math.inf)
    if mx <= 0:
        return empty
    lo, hi = MIN_VALUE["kg"], MAX_VALUE["kg"]
    lo = max(lo, mx / ((1 - margin) * Lk), mz / ((1 - margin) * Lk))      # com <= (1-mg) L, |cn| <= (1-mg) L
    if margin > 0:
        hi = min(hi, mx / (margin * Lk))                                   # com >= mg L
    f = max(margin, MIN_PIVOT_INERTIA_FRACTION * (1 + 1e-6))
    a2 = mx * mx + mz * mz
    if inertia_k is None:                                  # I = jyy - a2/m, jyy = YYR - L^2 S
        jyy = full[f"YYR{k + 1}"] - Lk * Lk * S
        if jyy <= 0:
            return empty
        hi = min(hi, jyy / (f * Lk * Lk))                                  # pivot inertia >= f m L^2
        if margin > 0:                                     # I >= mg m L^2: mg L^2 m^2 - jyy m + a2 <= 0
            disc = jyy * jyy - 4 * margin * Lk * Lk * a2
            if disc < 0:
                return empty
            r = math.sqrt(disc)
            lo = max(lo, 2 * a2 / (jyy + r))
            hi = min(hi, (jyy + r) / (2 * margin * Lk * Lk))
        else:
            lo = max(lo, a2 / jyy * (1 + 1e-12))
        if jyy > MAX_VALUE["kg m^2"]:
            hi = min(hi, a2 / (jyy - MAX_VALUE["kg m^2"]))
    else:                                                  # I given: I + a2/m >= f m L^2, I >= mg m L^2
        I = inertia_k
        hi = min(hi, (I + math.sqrt(I * I + 4 * f * Lk * Lk * a2)) / (2 * f * Lk * Lk))
        if margin > 0:
            hi = min(hi, I / (margin * Lk * Lk))
    return (lo, hi) if lo <= hi else empty


def _feasible_starts(full, m0, L, inertia, margin):
    """Feasible masses built from the tool to the boom (each link's interval given the masses beyond
    it): one as close to m0 as each interval allows, one with the smallest masses (which leaves the
    proximal links the most room).  Returns a list of mass vectors (possibly empty)."""
    out = []
    for pick in ("closest", "smallest"):
        m = np.zeros(3)
        S = 0.0
        ok = True
        for k in (2, 1, 0):
            lo, hi = _mass_interval(full, k, S, L, inertia[k], margin)
            if not lo <= hi:
                ok = False
                break
            width = math.log(hi / lo)
            lo_in, hi_in = lo * math.exp(min(1e-3, width / 4)), hi * math.exp(-min(1e-3, width / 4))
            m[k] = min(max(m0[k], lo_in), hi_in) if pick == "closest" else lo_in
            S += m[k]
        if ok:
            out.append(m)
    return out


def _infeasibility(full, L, inertia, margin=0.0):
    """Why no masses work: the first link (from the tool) whose mass interval is empty when every
    link beyond it takes its smallest feasible mass; None if that chain is feasible."""
    S = 0.0
    for k in (2, 1, 0):
        lo, hi = _mass_interval(full, k, S, L, inertia[k], margin)
        n = k + 1
        if not lo <= hi:
            beyond = f" with at least {S:.4g} kg beyond it (the smallest masses the links beyond allow)" if k < 2 else ""
            if full[f"MXR{n}"] - L[k] * S <= 0:
                return (f"the {LINKS[k]}'s first moment MXR{n} = {full[f'MXR{n}']:.4g} kg m is at most L{n} times the "
                        f"mass beyond it{beyond}: its CoM would be behind its pivot")
            if inertia[k] is None and full[f"YYR{n}"] - L[k] ** 2 * S <= 0:
                return (f"the {LINKS[k]}'s YYR{n} = {full[f'YYR{n}']:.4g} kg m^2 leaves no inertia for the link "
                        f"itself{beyond}")
            return (f"no {LINKS[k]} mass gives a CoM within the link and a positive inertia about it"
                    f"{beyond} (MXR{n} = {full[f'MXR{n}']:.4g} kg m, MZR{n} = {full[f'MZR{n}']:.4g} kg m"
                    + (f", YYR{n} = {full[f'YYR{n}']:.4g} kg m^2" if inertia[k] is None else "") + ")")
        S += lo
    return None


def _adjust_masses(full, m0, L, inertia):
    """Masses closest to m0 (least squares in log m) with a feasible set, or None.

    A feasible start is built link by link from the tool (:func:`_feasible_starts`), then SLSQP
    minimises the distance to m0 under the constraints; the closest feasible point found wins.
    """
    import warnings
    from scipy.optimize import minimize
    u0 = np.log(np.asarray(m0, dtype=float))
    mg = CONSISTENCY_MARGIN
    Lr = np.asarray(L)

    def cons(u):
        m = np.exp(u)
        g = []
        for k, (c, cn, I) in enumerate(_link_values(full, m, L)):
            I = inertia[k] if I is None else I
            g += [c / Lr[k] - 2 * mg, 1 - 2 * mg - c / Lr[k], (1 - 2 * mg) ** 2 - (cn / Lr[k]) ** 2,
                  I / (m[k] * Lr[k] ** 2) - 2 * mg]
        return np.array(g)

    bounds = [(math.log(1e-3) + 1e-9, math.log(1e6) - 1e-9)] * 3
    feasible = [m for m in _feasible_starts(full, m0, L, inertia, 2 * mg) if not _violations(full, m, L, inertia, mg)]
    candidates = list(feasible)
    for start in [u0] + [np.log(m) for m in feasible]:
        with warnings.catch_warnings(), np.errstate(all="ignore"):
            warnings.simplefilter("ignore")
            try:
                res = minimize(lambda u: float(np.sum((u - u0) ** 2)), start, jac=lambda u: 2 * (u - u0),
                               method="SLSQP", bounds=bounds, constraints=[{"type": "ineq", "fun": cons}],
                               options={"maxiter": 500})
            except (ValueError, ArithmeticError):
                continue
        if np.all(np.isfinite(res.x)):
            m = np.exp(res.x)
            if not _violations(full, m, L, inertia, margin=mg):
                candidates.append(m)
    if not candidates:
        return None
    return min(candidates, key=lambda m: float(np.sum((np.log(m) - u0) ** 2)))


def consistent_parameters(values, names, geometry, masses, inertias=None, prior_given=False):
    """A physically consistent ArmParams reproducing the given base parameters.

    Parameters
    ----------
    values : array (p,)
        Base parameters, in the order of ``names`` (all 9, or the 6 gravity ones).
    names : sequence of str
    geometry : ArmParams
        Lengths, boom pivot, joint limits and g (its masses etc. are not used).
    masses : array (3,)
        Masses to use [kg] (adjusted only if they give an infeasible set).
    inertias : array (3,), optional
        Inertias about the CoM [kg m^2], required when the YYR are not among ``names``.
    prior_given : bool
        The masses came from a prior (the error then does not suggest giving one).

    Returns
    -------
    params : ArmParams
    masses_adjusted : bool
    note : str
        What was adjusted.

    Raises
    ------
    ValueError
        If no positive masses give a consistent set (e.g. MXR3 < 0), naming the violations.
    """
    full = dict(zip(names, (float(v) for v in values)))
    L = tuple(geometry.length)
    if inertias is None and not all(n in full for n in _YYR_NAMES):
        raise ValueError("consistent_parameters: inertias are needed when the YYR are not identified")
    inertia = tuple(inertias) if inertias is not None else (None, None, None)
    m = np.array(masses, dtype=float)
    adjusted = False
    bad = _violations(full, m, L, inertia)
    note = ""
    if bad:
        hard = []
        for k in range(3):
            if full[f"MXR{k + 1}"] < 0:
                hard.append(f"MXR{k + 1} = {full[f'MXR{k + 1}']:.4g} kg m < 0 (no positive masses put the "
                            f"{LINKS[k]}'s CoM at com >= 0)")
            if f"YYR{k + 1}" in full and full[f"YYR{k + 1}"] <= 0:
                hard.append(f"YYR{k + 1} = {full[f'YYR{k + 1}']:.4g} kg m^2 <= 0")
        found = None if hard else _adjust_masses(full, m, L, inertia)
        if found is None:
            why = None if hard else _infeasibility(full, L, inertia)
            detail = "; ".join(hard) if hard else (
                f"{why}; with the masses {', '.join(f'{v:.4g}' for v in m)} kg: {'; '.join(bad)}" if why
                else "; ".join(bad))
            hint = ("the prior pulls the estimate toward its own base parameters: a prior closer to the machine, "
                    "a larger --prior-rel-std, or more or better-excited data may help" if prior_given
                    else "more or better-excited data, or a prior (--prior), may help")
            raise ValueError(f"the identified base parameters admit no physically consistent parameter set "
                             f"({detail}); {hint}")
        note = (f"the masses {', '.join(f'{v:.6g}' for v in m)} kg gave an infeasible set ({'; '.join(bad)}); "
                f"adjusted to the closest feasible masses {', '.join(f'{v:.6g}' for v in found)} kg")
        m, adjusted = found, True
    links = _link_values(full, m, L)
    com = tuple(float(c) for c, _, _ in links)
    cn = tuple(float(v) for _, v, _ in links)
    I = tuple(float(inertia[k] if links[k][2] is None else links[k][2]) for k in range(3))
    prm = geometry.replace(mass=tuple(float(v) for v in m), com=com, com_normal=cn, inertia=I)
    return prm, adjusted, note


def params_toml(prm, header_lines=()):
    """TOML text of a parameter set (exact floats), loadable by :func:`slopesim.load_params`."""
    def f(x):
        return repr(float(x))

    def deg(x):
        return repr(float(round(math.degrees(x), 9)))
    out = [f"# {line}" if line else "#" for line in header_lines]
    out += ["", "[gravity]", f"g = {f(prm.g)}", "", "[base]", f"x = {f(prm.base[0])}", f"z = {f(prm.base[1])}"]
    for k, link in enumerate(LINKS):
        lo, hi = prm.limits[k]
        out += ["", f"[{link}]", f"mass = {f(prm.mass[k])}", f"length = {f(prm.length[k])}",
                f"com = {f(prm.com[k])}", f"com_normal = {f(prm.com_normal[k])}",
                f"inertia = {f(prm.inertia[k])}", f"limits_deg = [{deg(lo)}, {deg(hi)}]"]
        out.append(f"inertia_axial = {f(prm.inertia_axial[k])}")
        if prm.inertia_transverse is not None:   # unset: equal to inertia, as it was
            out.append(f"inertia_transverse = {f(prm.inertia_transverse[k])}")
    b = prm.swing_body
    out += ["", "[swing_body]", f"mass = {f(b.mass)}", f"com_x = {f(b.com_x)}", f"com_z = {f(b.com_z)}",
            f"inertia_zz = {f(b.inertia_zz)}"]
    return "\n".join(out) + "\n"


def _check_reproduces(prm, names, values):
    """Assert that prm's base parameters equal the identified ones (float rounding)."""
    from .model import ArmModel
    beta = ArmModel(prm).inertial_parameters()[1]
    full = dict(zip(BASE_NAMES, beta))
    got = np.array([full[n] for n in names])
    scale = np.array([max(abs(v), 1e-9 * np.abs(values).max()) for v in values])
    err = np.abs(got - values) / scale
    if not (err <= 1e-9).all():
        k = int(np.argmax(err))
        raise RuntimeError(f"internal error: the consistent parameter set does not reproduce {names[k]}: {got[k]!r} vs "
                             f"{values[k]!r}")
    return beta


# ----------------------------------------------------------------------------- identify

def identify(datasets, prior=None, params=None, *, prior_rel_std=DEFAULT_PRIOR_REL_STD, static_only=False,
             holdout=None, holdout_segments=None, cutoff_hz=None, trim_s=None,
             gap_factor=_meas.DEFAULT_GAP_FACTOR, static_rate=_meas.DEFAULT_STATIC_RATE,
             outlier_sigma=DEFAULT_OUTLIER_SIGMA, rank_tol=DEFAULT_RANK_TOL, allow_extra_columns=False,
             attitude_sd_deg=DEFAULT_ATTITUDE_SD_DEG, attitude_bias_per=DEFAULT_ATTITUDE_BIAS_PER):
    """Identify the base parameters from measured torques.

    Parameters
    ----------
    datasets : path, Measurements or a list of them
        Measurement CSV files (:mod:`slopesim.measurements`) or prepared Measurements.
    prior : ArmParams or path, optional
        Prior parameter set: Gaussian prior on its base parameters (std ``prior_rel_std``
        relative), and the masses (and, for static data, inertias) of the consistent set.
    params : ArmParams or path, optional
        Geometry (lengths, boom pivot, joint limits, g); default the prior's, else E20.
        Its masses are used when there is no prior.
    prior_rel_std : float
        Relative prior std (module docstring).
    static_only : bool
        Use only the static holds and identify the 6 gravity base parameters.
    holdout : float, optional
        Fraction in [0, 0.9] of each kind of segment held out (evenly spread); default:
        every :data:`DEFAULT_HOLDOUT_EVERY`-th segment of each kind.
    holdout_segments : sequence of int, optional
        Explicit 1-based segment numbers (as numbered in the report) to hold out.
    cutoff_hz, trim_s, gap_factor, static_rate
        Segment preparation (:func:`slopesim.measurements.prepare_segments`).
    outlier_sigma : float
        Standardised residual above which a sample is reported as an outlier.
    rank_tol : float
        Relative singular-value tolerance of the numerical rank.
    allow_extra_columns : bool
        Ignore unknown CSV columns.
    attitude_sd_deg : float
        Standard deviation [deg] of the logged pitch and roll's error, a bias per file
        (default) or per segment (``attitude_bias_per='segment'``), added to the covariance
        (module docstring, step 4); 0 for an exactly known attitude.
    attitude_bias_per : {'dataset', 'segment'}
        What shares one attitude bias (default :data:`DEFAULT_ATTITUDE_BIAS_PER`).

    A file given twice (same SHA-256) and more than :data:`MAX_TOTAL_SAMPLES` samples in all
    are refused; holding out every usable segment too.

    Returns
    -------
    IdentificationResult

    Raises
    ------
    ValueError
        Bad input (naming file, row and column), too few samples, data that do not excite
        some combination of base parameters (named), or no consistent parameter set.
    """
    from .model import ArmModel
    from .params import default_params
    from scipy import stats
    t0 = time.perf_counter()
    if holdout is not None and holdout_segments is not None:
        raise ValueError("holdout and holdout_segments: give one or the other")
    if holdout is not None:
        holdout = _check_number("holdout", holdout, 0.0, 0.9)
    if holdout_segments is not None:
        holdout_segments = list(holdout_segments)
    prior_rel_std = _check_number("prior_rel_std", prior_rel_std, 0.0, 1e6, lo_open=True)
    outlier_sigma = _check_number("outlier_sigma", outlier_sigma, 0.0, 1e6, lo_open=True)
    rank_tol = _check_number("rank_tol", rank_tol, 0.0, 0.5, lo_open=True)
    attitude_sd_deg = _check_number("attitude_sd_deg", attitude_sd_deg, 0.0, 10.0)
    if attitude_bias_per not in ATTITUDE_BIAS_GROUPS:
        raise ValueError(f"attitude_bias_per: expected one of {', '.join(ATTITUDE_BIAS_GROUPS)}, "
                         f"got {attitude_bias_per!r}")
    prior = _as_params(prior, "prior")
    geom_given = _as_params(params, "params")
    geometry = geom_given or prior or default_params()
    mass_from = prior or geom_given or default_params()
    arm = ArmModel(geometry)

    meas = _load_all(datasets, allow_extra_columns)
    segments, files, seg_file = [], [], []
    for k, m in enumerate(meas):
        segs = _meas.prepare_segments(m, cutoff_hz=cutoff_hz, gap_factor=gap_factor, static_rate=static_rate,
                                      trim_s=trim_s)
        segments += segs
        seg_file += [k] * len(segs)
        files.append({"path": m.source, "sha256": m.sha256, "rows": int(m.n), "segments": len(segs)})
    roles = ["skipped" if not s.usable else "fit" for s in segments]
    if static_only:
        roles = ["excluded" if (r == "fit" and s.kind == "moving") else r for s, r in zip(segments, roles)]
    usable = [i for i, r in enumerate(roles) if r == "fit"]
    if not usable:
        what = "static holds" if static_only else "usable segments"
        raise ValueError(f"datasets: no {what} in {', '.join(f['path'] for f in files)} "
                         f"({'; '.join(f'segment {i + 1}: {s.note}' for i, s in enumerate(segments))})"[:2000])
    hroles, holdout_note = _holdout_roles(segments, usable, holdout, holdout_segments)
    for i, r in hroles.items():
        roles[i] = r
    fit_idx = [i for i, r in enumerate(roles) if r == "fit"]
    hold_idx = [i for i, r in enumerate(roles) if r == "holdout"]
    if not fit_idx:
        raise ValueError(f"holdout_segments (--holdout-segments): every usable segment "
                         f"({', '.join(str(i + 1) for i in hold_idx)}) is held out, none is left to fit; "
                         "hold out fewer segments")
    kind = "full" if any(segments[i].kind == "moving" for i in fit_idx) else "static"
    if kind == "static" and any(segments[i].kind == "moving" for i in hold_idx):
        for i in hold_idx:
            if segments[i].kind == "moving":
                roles[i] = "excluded"
        hold_idx = [i for i in hold_idx if segments[i].kind == "static"]
        holdout_note += ("; held-out moving segments excluded: no moving segment is fitted, so the static "
                         "identification cannot predict them")
    names = BASE_NAMES if kind == "full" else GRAVITY_BASE_NAMES
    p = len(names)

    Y, tau, seg_of = _stack(arm, [(i, segments[i]) for i in fit_idx], kind)
    n = tau.shape[0]
    if n < p + 1:
        raise ValueError(f"datasets: too few samples to identify {p} parameters: {n} fitted samples, need at "
                         f"least {p + 1}")

    prior_mean = prior_std = None
    if prior is not None:
        pb = ArmModel(prior).inertial_parameters()[1]
        full_prior = dict(zip(BASE_NAMES, pb))
        prior_mean = np.array([full_prior[nm] for nm in names])
        prior_std = _prior_std(names, pb, prior_rel_std)
    sol = _wls(Y, tau, prior_mean, prior_std)
    s_rel = sol["s"] / sol["s"][0] if sol["s"][0] > 0 else sol["s"]
    rank = int(np.sum(s_rel > rank_tol))
    combos = []
    if rank < p:
        dirs = sol["Vt"][rank:] * sol["D"][None, :]     # beta = D beta_scaled
        combos = unexcited_combinations(dirs, names)
        if prior is None:
            raise ValueError(
                f"the data do not excite {p - rank} combination(s) of the base parameters (numerical rank {rank} "
                f"of {p}: singular values of the weighted, column-scaled regressor below {rank_tol:g} of the "
                f"largest): " + "; ".join(f"{c} is not excited" for c in combos)
                + " (adding any multiple of one leaves every fitted torque unchanged); add postures, slopes or "
                  "motions that move these links, or give a prior (--prior)")
    beta = sol["beta"]
    cov = sol["cov"]
    if attitude_sd_deg > 0 and (rank == p or prior is not None):
        group_of = {i: (i if attitude_bias_per == "segment" else seg_file[i]) for i in fit_idx}
        cov = cov + _attitude_covariance(arm, [(i, segments[i]) for i in fit_idx], kind, beta, sol,
                                         group_of, math.radians(attitude_sd_deg), Y, rank)
    std = np.sqrt(np.diag(cov))
    dof = 3 * n - p
    tq = float(stats.t.ppf(0.975, dof))
    ci = np.column_stack([beta - tq * std, beta + tq * std])
    sigma = sol["sigma"]
    r = sol["residual"]
    rms_fit = np.sqrt(np.mean(r ** 2, axis=0))
    fit = {"tau": tau, "predicted": tau - r, "segment": seg_of}

    hold = None
    rms_hold = None
    if hold_idx:
        Yh, tauh, segh = _stack(arm, [(i, segments[i]) for i in hold_idx], kind)
        pred = np.einsum("nij,j->ni", Yh, beta)
        hold = {"tau": tauh, "predicted": pred, "segment": segh}
        rms_hold = np.sqrt(np.mean((tauh - pred) ** 2, axis=0))

    # outliers
    z = r / sigma[None, :]
    mask = np.abs(z) > outlier_sigma
    count = int(mask.sum())
    worst = []
    if count:
        flat = np.flatnonzero(mask.reshape(-1))
        order = flat[np.argsort(-np.abs(z.reshape(-1)[flat]), kind="stable")][:N_WORST_OUTLIERS]
        offsets = _sample_offsets(segments, fit_idx)
        for f_ in order:
            i, j = divmod(int(f_), 3)
            s_i = int(seg_of[i])
            seg = segments[s_i]
            local = i - offsets[s_i]
            worst.append({"file": seg.source, "data_row": int(seg.data_rows[local]),
                          "line": None if seg.lines is None else int(seg.lines[local]),
                          "segment": s_i + 1, "joint": j + 1, "tau_Nm": float(tau[i, j]),
                          "residual_Nm": float(r[i, j]), "z": float(z[i, j])})
    outliers = {"threshold_sigma": outlier_sigma, "count": count, "fraction": count / float(3 * n),
                "expected_count_gaussian": float(3 * n * 2 * stats.norm.sf(outlier_sigma)), "worst": worst}

    # physically consistent set
    unident = tuple(_YYR_NAMES) if kind == "static" else ()
    inertias = None if kind == "full" else tuple(mass_from.inertia)
    prm, adjusted, cnote = consistent_parameters(beta, names, geometry, mass_from.mass, inertias,
                                                 prior_given=prior is not None)
    src = mass_from.source or "the E20 set"
    which = "prior" if mass_from is prior else ("--params" if mass_from is geom_given else "default E20 set")
    note = f"masses from the {which} ({src})"
    if kind == "static":
        note += f"; inertias about the CoM from the {which} (not identifiable from static holds)"
    if adjusted:
        note += f"; {cnote}"
    # the swing-model keys (out-of-plane inertias, the swing body) are not identified: kept from
    # the set the masses come from (the planar torques do not see them)
    prm = ArmParams(prm.mass, prm.length, prm.com, prm.inertia, prm.base, prm.g, prm.limits,
                    com_normal=prm.com_normal, inertia_axial=mass_from.inertia_axial,
                    inertia_transverse=mass_from.inertia_transverse, swing_body=mass_from.swing_body,
                    source="identified by slopesim identify")
    beta_all = _check_reproduces(prm, names, beta)

    notes = []
    if any(segments[i].cutoff_hz is not None for i in fit_idx):
        notes.append("rates/accelerations of some segments were estimated by filtering and differentiating the "
                     "angles; their (small) errors are not in the covariance, which assumes exact q, qd, qdd")
    if prior is not None and geom_given is not None and (
            tuple(prior.length) != tuple(geom_given.length) or tuple(prior.base) != tuple(geom_given.base)
            or prior.g != geom_given.g):
        notes.append(f"the prior ({prior.source}) has another geometry than --params ({geom_given.source}); its "
                     "base parameters are taken as they are")
    options = {"prior": None if prior is None else prior.source, "prior_rel_std": prior_rel_std,
               "params": None if geom_given is None else geom_given.source, "static_only": bool(static_only),
               "holdout": holdout, "holdout_segments": holdout_segments,
               "cutoff_hz": cutoff_hz if cutoff_hz is not None else _meas.DEFAULT_CUTOFF_HZ,
               "trim_s": trim_s, "gap_factor": gap_factor, "static_rate_rad_s": static_rate,
               "outlier_sigma": outlier_sigma, "rank_tol": rank_tol, "allow_extra_columns": allow_extra_columns,
               "filter": f"Butterworth order {_meas.FILTER_ORDER}, zero phase (sosfiltfilt)",
               "weights": "per-joint residual variance, iterated", "iterations": sol["iterations"],
               "attitude_sd_deg": attitude_sd_deg, "attitude_bias_per": attitude_bias_per}
    return IdentificationResult(
        kind=kind, names=tuple(names), values=beta, std=std, ci95=ci, covariance=cov,
        prior_values=prior_mean, prior_std=prior_std, unidentifiable=unident, prior_determined=combos,
        condition_number=sol["cond"], condition_number_with_prior=sol["cond_prior"], singular_values=s_rel,
        joint_sigma=sigma, dof=dof, n_samples=n, n_holdout_samples=0 if hold is None else hold["tau"].shape[0],
        n_segments=len(fit_idx), residual_rms_fit=rms_fit, residual_rms_holdout=rms_hold, outliers=outliers,
        params=prm, base_parameters=beta_all, consistency_note=note, segments=segments, roles=roles,
        holdout_note=holdout_note, fit=fit, holdout=hold, files=files, options=options,
        geometry=geometry, geometry_source=geometry.source, mass_source=src, seconds=time.perf_counter() - t0,
        extra={"notes": notes})


def _sample_offsets(segments, idx):
    off, pos = {}, 0
    for i in idx:
        off[i] = pos
        pos += segments[i].n
    return off


# ----------------------------------------------------------------------------- output

def _fmt(x, digits=6):
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "—"
    return f"{x:.{digits}g}"


def _figure(data, title, segments):
    from matplotlib.figure import Figure
    import io
    tau, pred = data["tau"], data["predicted"]
    n = tau.shape[0]
    step = max(1, n // 20000)
    x = np.arange(n)[::step]
    fig = Figure(figsize=(9, 7.5))
    axes = fig.subplots(3, 1, sharex=True)
    bounds = np.flatnonzero(np.diff(data["segment"])) + 0.5
    for j, ax in enumerate(axes):
        ax.plot(x, tau[::step, j], color="0.6", lw=1.8, label="measured")
        ax.plot(x, pred[::step, j], color="C3", lw=0.7, label="predicted")
        for b in bounds[:200]:
            ax.axvline(b, color="0.85", lw=0.5, zorder=0)
        ax.set_ylabel(f"tau{j + 1} [N m]\n({LINKS[j]})")
        ax.grid(alpha=0.3)
    axes[0].legend(loc="upper right", fontsize=8)
    axes[0].set_title(title)
    axes[-1].set_xlabel("sample (segments concatenated; thin lines: segment boundaries)")
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100)
    return buf.getvalue()


def _report(res, plots):
    from . import __version__
    L = [f"# Identification report (slopesim {__version__})", ""]
    kinds = {"static": 0, "moving": 0}
    for s, r in zip(res.segments, res.roles):
        if s.usable:
            kinds[s.kind] += 1
    files = ", ".join(f"`{f['path']}` ({f['rows']} rows, sha256 {str(f['sha256'])[:12]}…)" for f in res.files)
    L += ["## Data", "",
          f"- files: {files}",
          f"- segments: {len(res.segments)} ({kinds['moving']} moving, {kinds['static']} static holds usable; "
          f"{sum(r == 'skipped' for r in res.roles)} skipped, {sum(r == 'excluded' for r in res.roles)} excluded)",
          f"- fitted: {res.n_segments} segments, {res.n_samples} samples ({3 * res.n_samples} equations, "
          f"{res.dof} degrees of freedom); held out: {sum(r == 'holdout' for r in res.roles)} segments, "
          f"{res.n_holdout_samples} samples",
          f"- hold-out: {res.holdout_note}",
          f"- identification: **{res.kind}** ({len(res.names)} parameters"
          + (", the 6 gravity base parameters from static holds" if res.kind == "static" else "") + ")",
          f"- geometry (lengths, boom pivot, limits, g): {res.geometry_source}"]
    L += [f"- note: {n}" for n in res.extra.get("notes", [])] + [""]
    L += ["| # | file | segment | data rows | samples | kind | role | max rate [rad/s] | note |",
          "|---|---|---|---|---|---|---|---|---|"]
    for i, (s, r) in enumerate(zip(res.segments, res.roles)):
        if i >= 200:
            L.append(f"| … | {len(res.segments) - 200} more segments (all in base_parameters.json) | | | | | | | |")
            break
        L.append(f"| {i + 1} | `{Path(s.source).name}` | {s.number}{'' if s.label is None else f' ({s.label})'} | "
                 f"{s.first_row}–{s.last_row} | {s.n} | {s.kind} | {r} | {_fmt(s.max_rate, 3)} | {s.note} |")
    L += ["", "## Base parameters", "",
          "Estimates by per-joint weighted least squares"
          + (f" with a Gaussian prior (relative std {res.options['prior_rel_std']:g})" if res.prior_values is not None
             else "") + "; 95 % intervals from Student's t.", ""]
    head = "| name | expression | value | std | 95 % CI | unit |" + (" prior |" if res.prior_values is not None else "")
    L += [head, "|" + "---|" * (head.count("|") - 1)]
    for k, nm in enumerate(res.names):
        row = (f"| {nm} | `{BASE_EXPRESSIONS[nm]}` | {_fmt(res.values[k])} | {_fmt(res.std[k], 3)} | "
               f"[{_fmt(res.ci95[k, 0])}, {_fmt(res.ci95[k, 1])}] | {BASE_UNITS[nm]} |")
        if res.prior_values is not None:
            row += f" {_fmt(res.prior_values[k])} ± {_fmt(res.prior_std[k], 3)} |"
        L.append(row)
    if res.unidentifiable:
        L += ["", f"Not identifiable from these data: {', '.join(res.unidentifiable)} (static holds see only "
                  "gravity, which holds no inertia)."]
    if res.prior_determined:
        L += ["", "Combinations the data do not excite (set by the prior): "
              + "; ".join(f"`{c}`" for c in res.prior_determined) + "."]
    L += ["", "## Fit quality", "",
          f"- condition number of the weighted, column-scaled regressor: {_fmt(res.condition_number, 4)}"
          + (f" (with the prior rows: {_fmt(res.condition_number_with_prior, 4)})"
             if res.condition_number_with_prior is not None else ""),
          f"- per-joint residual std (weights): {', '.join(f'{v:.4g}' for v in res.joint_sigma)} N m", "",
          "| joint | residual RMS, fit [N m] | residual RMS, hold-out [N m] |", "|---|---|---|"]
    for j in range(3):
        h = "—" if res.residual_rms_holdout is None else f"{res.residual_rms_holdout[j]:.4g}"
        L.append(f"| {j + 1} ({LINKS[j]}) | {res.residual_rms_fit[j]:.4g} | {h} |")
    if res.residual_rms_holdout is None:
        L += ["", f"No hold-out residuals: {res.holdout_note}."]
    o = res.outliers
    L += ["", "### Outliers", "",
          f"{o['count']} standardised residuals above {o['threshold_sigma']:g} sigma "
          f"({100 * o['fraction']:.3g} % of the equations; about {o['expected_count_gaussian']:.2g} expected for "
          "Gaussian noise). They are reported, not removed."]
    if o["worst"]:
        L += ["", "| file | data row | line | segment | joint | tau [N m] | residual [N m] | z |",
              "|---|---|---|---|---|---|---|---|"]
        for w in o["worst"]:
            L.append(f"| `{Path(w['file']).name}` | {w['data_row']} | {w['line'] if w['line'] is not None else '—'} | "
                     f"{w['segment']} | {w['joint']} | {w['tau_Nm']:.5g} | {w['residual_Nm']:.4g} | {w['z']:.2f} |")
    prm = res.params
    L += ["", "## Physically consistent parameter set (`identified.toml`)", "",
          f"Reproduces the identified base parameters exactly (checked); {res.consistency_note}. "
          "Use it with `--params identified.toml` in every command.", "",
          "| link | mass [kg] | length [m] | com [m] | com_normal [m] | inertia about CoM [kg m^2] |",
          "|---|---|---|---|---|---|"]
    for k, link in enumerate(LINKS):
        L.append(f"| {link} | {prm.mass[k]:.6g} | {prm.length[k]:.6g} | {prm.com[k]:.6g} | "
                 f"{prm.com_normal[k]:.6g} | {prm.inertia[k]:.6g} |")
    L += ["", "## Measured vs predicted torque", ""]
    for name, title in plots:
        L += [f"### {title}", "", f"![{title}]({name})", ""]
    if not plots:
        L += ["(no plots)", ""]
    return "\n".join(L) + "\n"


def write_identification(res, out, *, plots=True, name="--out"):
    """Write the result folder ``out`` as a unit (previous folder left whole on any failure).

    Files: ``identified.toml``, ``base_parameters.json``, ``report.md``, ``torque_fit.png``,
    ``torque_holdout.png`` (with a hold-out), ``provenance.json`` (the result-folder marker).

    Returns
    -------
    pathlib.Path
        The folder.
    """
    from datetime import datetime, timezone
    from . import __version__
    from .results import (atomic_write_bytes, atomic_write_json, atomic_write_text, check_result_folder,
                          provenance, replace_folder)
    outdir = check_result_folder(out, name, command="identify")
    js = res.to_json()
    prov = provenance(res.geometry, None,
                      {"command": "identify", "files": res.files, "options": res.options,
                       "identify_seconds": res.seconds})
    js["provenance"] = prov
    stamp = datetime.now(timezone.utc).isoformat(timespec="seconds")
    header = [f"slopesim parameter file written by `slopesim identify` (slopesim {__version__}, {stamp}).",
              "Physically consistent: it reproduces the identified base parameters of base_parameters.json",
              f"exactly ({res.kind} identification: {', '.join(res.names)}).",
              "Masses are NOT identifiable from joint torques; " + res.consistency_note + ".",
              "com and com_normal" + (" and inertia" if res.kind == "full" else "")
              + " follow from the identified base parameters and these masses.",
              f"Geometry (lengths, base, limits, g) from {res.geometry_source}.",
              "Units: SI (kg, m, kg m^2, m/s^2); joint limits in degrees (docs/MODEL.md)."]
    if res.kind == "static":
        header.insert(5, "inertia: NOT identified (static holds only); taken from " + res.mass_source + ".")
    toml_text = params_toml(res.params, header)
    _check_reproduces(_roundtrip(toml_text), res.names, res.values)   # exactly what a reader loads
    figs = []
    if plots:
        figs.append(("torque_fit.png", "Fit segments", _figure(res.fit, "Fit segments: measured vs predicted",
                                                               res.segments)))
        if res.holdout is not None:
            figs.append(("torque_holdout.png", "Held-out segments",
                         _figure(res.holdout, "Held-out segments: measured vs predicted", res.segments)))
    md = _report(res, [(n, t) for n, t, _ in figs])

    def write(d):
        atomic_write_text(d / "identified.toml", toml_text)
        atomic_write_json(d / "base_parameters.json", js)
        for n, _, data in figs:
            atomic_write_bytes(d / n, data)
        atomic_write_text(d / "report.md", md)
        atomic_write_json(d / "provenance.json", prov)   # the marker of a result folder: last

    replace_folder(outdir, write)
    return outdir


def _roundtrip(text):
    import tomllib
    from .params import params_from_toml
    return params_from_toml(tomllib.loads(text), source="identified.toml")


# ----------------------------------------------------------------------------- CLI

_num = cli_number


def _segment_list(text):
    import argparse
    try:
        vals = [int(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError(f"--holdout-segments: expected comma-separated segment numbers, got {text!r}")
    if not vals or any(v < 1 for v in vals):
        raise argparse.ArgumentTypeError(f"--holdout-segments: expected segment numbers >= 1, got {text!r}")
    return vals


def _run(args):
    res = identify(args.data, prior=args.prior, params=args.params, prior_rel_std=args.prior_rel_std,
                   static_only=args.static_only, holdout=args.holdout, holdout_segments=args.holdout_segments,
                   cutoff_hz=args.cutoff_hz, trim_s=args.trim_s, gap_factor=args.gap_factor,
                   static_rate=args.static_rate, outlier_sigma=args.outlier_sigma, rank_tol=args.rank_tol,
                   allow_extra_columns=args.ignore_extra_columns, attitude_sd_deg=args.attitude_sd_deg,
                   attitude_bias_per=args.attitude_bias_per)
    out = write_identification(res, args.out, plots=not args.no_plots)
    print(f"identified {len(res.names)} base parameters ({res.kind}) from {res.n_samples} samples in "
          f"{res.n_segments} segments; condition number {_fmt(res.condition_number, 4)}; residual RMS fit "
          f"{', '.join(f'{v:.3g}' for v in res.residual_rms_fit)} N m"
          + ("" if res.residual_rms_holdout is None
             else f", hold-out {', '.join(f'{v:.3g}' for v in res.residual_rms_holdout)} N m"))
    for k, nm in enumerate(res.names):
        print(f"  {nm:5s} = {res.values[k]: .6g} ± {res.std[k]:.3g} {BASE_UNITS[nm]}")
    if res.unidentifiable:
        print(f"  not identifiable from these data: {', '.join(res.unidentifiable)}")
    print(f"results written to {out}/ (identified.toml, base_parameters.json, report.md)")


def add_parsers(sub):
    """Register this module's subcommands on the ``slopesim`` parser."""
    p = sub.add_parser(
        "identify", help="identify the base inertial parameters from measured joint torques",
        description="Identify the base inertial parameters (9 from motion; the 6 gravity ones from static holds) "
                    "from measured joint torques by weighted least squares, and write identified.toml (a "
                    "physically consistent parameter set), base_parameters.json (values, covariance), report.md "
                    "and plots into --out. CSV columns: t_s,q1_rad,q2_rad,q3_rad,tau1_Nm,tau2_Nm,tau3_Nm,"
                    "pitch_rad,roll_rad; optional qd1_rad_s.., qdd1_rad_s2.., swing_rad, segment (radians, SI).")
    p.add_argument("data", nargs="+", metavar="DATA.csv", help="measurement CSV file(s)")
    p.add_argument("--out", required=True, metavar="DIR", help="output folder (replaced as a unit)")
    p.add_argument("--prior", metavar="FILE", help="prior parameter TOML: Gaussian prior on its base parameters, "
                                                   "and the masses of identified.toml")
    p.add_argument("--prior-rel-std", type=_num("--prior-rel-std", 0.0, 1e6, lo_open=True),
                   default=DEFAULT_PRIOR_REL_STD, metavar="REL",
                   help=f"prior std relative to each prior base parameter (default {DEFAULT_PRIOR_REL_STD:g}; "
                        "an MZR uses the MXR of its link as the scale)")
    p.add_argument("--params", metavar="FILE", help="geometry (lengths, base, limits, g); default: the prior's, "
                                                    "else the shipped E20 set")
    h = p.add_mutually_exclusive_group()
    h.add_argument("--holdout", type=_num("--holdout", 0.0, 0.9), metavar="FRACTION",
                   help=f"fraction of each kind of segment held out for validation (default: every "
                        f"{DEFAULT_HOLDOUT_EVERY}th segment of each kind; 0: none)")
    h.add_argument("--holdout-segments", type=_segment_list, metavar="N[,N...]",
                   help="segment numbers (as in report.md) to hold out")
    p.add_argument("--static-only", action="store_true",
                   help="use only static holds; identify the 6 gravity base parameters")
    p.add_argument("--cutoff-hz", type=_num("--cutoff-hz", 0.0, 1e6, lo_open=True), metavar="HZ",
                   help=f"low-pass cutoff for estimated rates/accelerations (default {_meas.DEFAULT_CUTOFF_HZ:g} Hz)")
    p.add_argument("--trim-s", type=_num("--trim-s", 0.0, 1e6), metavar="S",
                   help="time dropped at each end of a filtered segment (default 2/cutoff)")
    p.add_argument("--gap-factor", type=_num("--gap-factor", 1.0, 1e9, lo_open=True),
                   default=_meas.DEFAULT_GAP_FACTOR, metavar="X",
                   help=f"a time step above X median steps starts a new segment (default {_meas.DEFAULT_GAP_FACTOR:g})")
    p.add_argument("--static-rate", type=_num("--static-rate", 0.0, 1e3, lo_open=True),
                   default=_meas.DEFAULT_STATIC_RATE, metavar="RAD_S",
                   help=f"a segment whose joint rates stay below this is a static hold (default "
                        f"{_meas.DEFAULT_STATIC_RATE:g} rad/s)")
    p.add_argument("--outlier-sigma", type=_num("--outlier-sigma", 0.0, 1e6, lo_open=True),
                   default=DEFAULT_OUTLIER_SIGMA, metavar="Z",
                   help=f"report standardised residuals above Z (default {DEFAULT_OUTLIER_SIGMA:g})")
    p.add_argument("--rank-tol", type=_num("--rank-tol", 0.0, 0.5, lo_open=True), default=DEFAULT_RANK_TOL,
                   metavar="TOL", help=f"relative singular-value tolerance of the rank check (default "
                                       f"{DEFAULT_RANK_TOL:g})")
    p.add_argument("--attitude-sd-deg", type=_num("--attitude-sd-deg", 0.0, 10.0), metavar="DEG",
                   default=DEFAULT_ATTITUDE_SD_DEG,
                   help="sd of the logged pitch/roll error, a bias per file (--attitude-bias-per), carried into "
                        "the intervals "
                        f"(default {DEFAULT_ATTITUDE_SD_DEG:g}; 0: attitude known exactly)")
    p.add_argument("--attitude-bias-per", choices=ATTITUDE_BIAS_GROUPS, default=DEFAULT_ATTITUDE_BIAS_PER,
                   help="what shares one attitude bias: each file (default: an IMU's bias is common to a log) or "
                        "each segment (re-mounted or re-levelled between segments)")
    p.add_argument("--ignore-extra-columns", action="store_true", help="ignore unknown CSV columns")
    p.add_argument("--no-plots", action="store_true", help="skip the PNG plots")
    p.set_defaults(run=_run)
