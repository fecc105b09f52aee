"""The identified posterior of the gravity base parameters, as a Monte Carlo prior.

``slopesim identify --out DIR`` writes the base parameters it estimated with their
covariance (``DIR/base_parameters.json``) and a physically consistent parameter set
that reproduces them (``DIR/identified.toml``).  The gravity torque depends on the
inertial parameters only through the six gravity base parameters beta_G (the first
moments MXR_k, MZR_k: :mod:`slopesim.regressor`), so sampling
beta_G ~ N(estimate, covariance) samples every gravity torque the data allow.
:func:`load_identified` reads both files; :meth:`GravityPosterior.parameter_vectors`
turns samples of beta_G into runtime parameter vectors by moving each link's CoM
(``com`` and ``com_normal``) with the masses of the identified set held fixed, which
reproduces the sampled beta_G exactly.
"""

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .params import LINKS, PARAM_NAMES, load_params
from .regressor import GRAVITY_BASE_NAMES

__all__ = ["GravityPosterior", "load_identified", "link_com", "BASE_PARAMETERS_FILE", "IDENTIFIED_FILE"]

BASE_PARAMETERS_FILE = "base_parameters.json"
IDENTIFIED_FILE = "identified.toml"
_IDX = {n: i for i, n in enumerate(PARAM_NAMES)}
#: Largest base_parameters.json read (a few kB; anything far larger is not one).
_MAX_BYTES = 16 << 20


def link_com(mxr, mzr, mass, length):
    """The links' CoM (com, com_normal) [m] from their first-moment base parameters and masses.

    The inverse of the regrouping of :mod:`slopesim.regressor`: ``c_k = (MXR_k - L_k M_k) / m_k``
    and ``cn_k = MZR_k / m_k``, M_k the masses beyond link k.  ``mxr``, ``mzr``: (..., 3) [kg m];
    ``mass``, ``length``: (3,).  The one place this inversion is written (used by
    :meth:`GravityPosterior.parameter_vectors` and :func:`slopesim.identification.consistent_parameters`).
    """
    mass = np.asarray(mass, dtype=float)
    length = np.asarray(length, dtype=float)
    beyond = np.array([mass[1] + mass[2], mass[2], 0.0])
    return (np.asarray(mxr, dtype=float) - length * beyond) / mass, np.asarray(mzr, dtype=float) / mass


@dataclass(frozen=True)
class GravityPosterior:
    """Gaussian posterior of the gravity base parameters.

    Attributes
    ----------
    mean : ndarray, shape (6,)
        Estimate, :data:`slopesim.regressor.GRAVITY_BASE_NAMES` order [kg m].
    cov : ndarray, shape (6, 6)
        Covariance [kg^2 m^2], symmetric positive semi-definite.
    source : str
        Where it came from.
    """

    mean: np.ndarray
    cov: np.ndarray
    source: str = field(default="", compare=False)

    @property
    def std(self):
        """Standard deviations, (6,)."""
        return np.sqrt(np.diag(self.cov))

    def _factor(self):
        # eigh, not Cholesky: a covariance with an exactly known (zero-variance) direction is valid
        w, V = np.linalg.eigh(self.cov)
        return V * np.sqrt(np.clip(w, 0.0, None))

    def sample(self, rng, m):
        """m draws, (m, 6), from ``rng.standard_normal((m, 6))`` (one row per draw)."""
        z = rng.standard_normal((m, len(GRAVITY_BASE_NAMES)))
        return self.mean + z @ self._factor().T

    def parameter_vectors(self, p, beta_g):
        """Runtime parameter vectors (m, NP) with gravity base parameters ``beta_g`` (m, 6).

        From the nominal vector ``p``: link k's ``c_k = (MXR_k - L_k M_k) / m_k`` and
        ``cn_k = MZR_k / m_k`` (M_k the masses beyond link k; :func:`link_com`), everything else
        unchanged.  A draw with a CoM outside its link (com outside [0, L_k], |com_normal| > L_k)
        is a ValueError naming the link and the sampled range: the posterior is then too wide
        for the identified masses.
        """
        p = np.asarray(p, dtype=float)
        beta_g = np.atleast_2d(np.asarray(beta_g, dtype=float))
        out = np.tile(p, (beta_g.shape[0], 1))
        n = len(LINKS)
        mass = np.array([p[_IDX[f"m{k + 1}"]] for k in range(n)])
        length = np.array([p[_IDX[f"L{k + 1}"]] for k in range(n)])
        c, cn = link_com(beta_g[:, 0::2], beta_g[:, 1::2], mass, length)
        for k, link in enumerate(LINKS):
            for what, v, lo, hi in (("CoM distance com", c[:, k], 0.0, length[k]),
                                    ("normal CoM offset com_normal", cn[:, k], -length[k], length[k])):
                if not (np.all(v >= lo) and np.all(v <= hi)):
                    raise ValueError(
                        f"posterior: {link} {what} sampled from {v.min():.4g} to {v.max():.4g} m, outside its valid "
                        f"range [{lo:g}, {hi:g}] m in {int(np.sum((v < lo) | (v > hi)))} of {len(v)} draws: the "
                        f"identified posterior ({self.source or 'base_parameters.json'}) is too wide for the "
                        f"identified masses ({', '.join(f'{m:.4g}' for m in mass)} kg); identify from more or "
                        "better-excited data")
            out[:, _IDX[f"c{k + 1}"]] = c[:, k]
            out[:, _IDX[f"cn{k + 1}"]] = cn[:, k]
        return out

    def describe(self):
        """Plain-dict form (for provenance records)."""
        return {"names": list(GRAVITY_BASE_NAMES), "mean": self.mean.tolist(), "std": self.std.tolist(),
                "source": self.source}


def _fail(path, what):
    return ValueError(f"{path}: {what}")


def _read_json(path):
    try:
        with open(path, "rb") as fh:
            raw = fh.read(_MAX_BYTES + 1)
    except OSError as exc:
        raise _fail(path, f"cannot be read ({exc.strerror or exc}); expected the output folder of "
                          "'slopesim identify'") from None
    if len(raw) > _MAX_BYTES:
        raise _fail(path, f"larger than {_MAX_BYTES} bytes, not a base_parameters.json")
    try:
        return json.loads(raw.decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError, RecursionError) as exc:
        raise _fail(path, f"not valid JSON ({exc})") from None


def _posterior_from_json(data, path):
    if not isinstance(data, dict):
        raise _fail(path, "expected a JSON object")
    for key in ("names", "parameters", "covariance"):
        if key not in data:
            raise _fail(path, f"missing key {key!r}")
    names = data["names"]
    if not isinstance(names, list) or not all(isinstance(n, str) for n in names):
        raise _fail(path, "names: expected a list of base-parameter names")
    missing = [n for n in GRAVITY_BASE_NAMES if n not in names]
    if missing:
        raise _fail(path, f"names: the gravity base parameters {', '.join(missing)} were not identified "
                          f"(need all of {', '.join(GRAVITY_BASE_NAMES)})")
    values = {}
    for i, entry in enumerate(data["parameters"] if isinstance(data["parameters"], list) else []):
        if isinstance(entry, dict) and isinstance(entry.get("name"), str):
            values[entry["name"]] = entry.get("value")
    try:
        mean = np.array([float(values[n]) for n in GRAVITY_BASE_NAMES])
        cov = np.array(data["covariance"], dtype=float)
    except (KeyError, TypeError, ValueError):
        raise _fail(path, "parameters/covariance: expected a numeric value for every name and a "
                          "numeric square covariance matrix") from None
    if cov.shape != (len(names), len(names)):
        raise _fail(path, f"covariance: expected shape ({len(names)}, {len(names)}) for the "
                          f"{len(names)} names, got {cov.shape}")
    if not (np.isfinite(mean).all() and np.isfinite(cov).all()):
        raise _fail(path, "parameters/covariance: values must be finite")
    idx = [names.index(n) for n in GRAVITY_BASE_NAMES]
    cov = cov[np.ix_(idx, idx)]
    scale = max(float(np.abs(cov).max()), np.finfo(float).tiny)
    if np.abs(cov - cov.T).max() > 1e-9 * scale:
        raise _fail(path, "covariance: must be symmetric")
    if np.linalg.eigvalsh(0.5 * (cov + cov.T)).min() < -1e-9 * scale:
        raise _fail(path, "covariance: must be positive semi-definite")
    return GravityPosterior(mean, 0.5 * (cov + cov.T), source=str(path))


def load_identified(folder):
    """The identified parameter set and the gravity posterior of a ``slopesim identify`` folder.

    Returns
    -------
    params : ArmParams
        ``folder/identified.toml``.
    posterior : GravityPosterior
        From ``folder/base_parameters.json``.

    Raises
    ------
    ValueError
        A missing or malformed file (named, with the key), or an ``identified.toml`` whose
        gravity base parameters differ from the estimate of ``base_parameters.json``.
    """
    folder = Path(folder)
    if not folder.is_dir():
        raise ValueError(f"--identified {folder}: not a folder (expected the --out folder of "
                         "'slopesim identify')")
    params = load_params(folder / IDENTIFIED_FILE)
    posterior = _posterior_from_json(_read_json(folder / BASE_PARAMETERS_FILE), folder / BASE_PARAMETERS_FILE)
    from .regressor import gravity_base_parameters
    nominal = gravity_base_parameters(params)
    tol = 1e-9 * max(1.0, float(np.abs(posterior.mean).max()))
    worst = float(np.abs(nominal - posterior.mean).max())
    if not worst <= tol:
        raise ValueError(f"{folder / IDENTIFIED_FILE}: its gravity base parameters differ from the estimate "
                         f"in {BASE_PARAMETERS_FILE} by up to {worst:.3g} kg m (the two files are not "
                         "from the same identification)")
    return params, posterior
