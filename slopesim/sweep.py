"""Workspace-scale sweeps on Dask (``slopesim sweep CONFIG.toml --out DIR``).

A sweep evaluates every cell (boom, stick, tool, pitch, roll) of a grid: the gravity torque at
the cell's attitude and its change from flat ground, the Monte Carlo torque p95 and tip p95 /
max (:func:`slopesim.montecarlo.monte_carlo`, backend ``'c'``, no bootstrap) and, per posture,
the trigger angle of every joint (:func:`slopesim.trigger.trigger_pitch` on that one posture).
The work runs on Dask (``dask.distributed``); the result is an xarray Dataset in a Zarr store,
``DIR/sweep.zarr``, that plain ``xarray.open_zarr`` reads (no slopesim needed).

Configuration (TOML)
--------------------
::

    [grid]                      # each a list of numbers [deg] or {start, stop, num}
    boom_deg = [0, 35, 50]
    stick_deg = {start = -60, stop = -20, num = 5}
    tool_deg = [10]
    pitch_deg = [0, 10]
    roll_deg = [0]
    [monte_carlo]
    n = 1000                    # samples per cell
    seed = 42
    attitude_sd_deg = 0.25      # optional (default 0.25)
    [model]                     # optional: at most one of the two
    params = "my_arm.toml"      # a parameter file (relative to the config file)
    identified = "ident"        # or a 'slopesim identify' folder: its posterior is sampled
    [trigger]
    threshold = 0.10            # optional (default 0.10)
    [chunks]                    # optional: cells per task along boom and stick (default 1, 1)
    boom = 1
    stick = 1

Dataset ``DIR/sweep.zarr``
--------------------------
Dimensions ``boom, stick, tool, pitch, roll`` (coordinates in degrees, ``units = "deg"``) and
``joint = ["boom", "stick", "tool"]``; variables (each with ``units`` and ``long_name``):

===========================  =================================  ==============================
``gravity_torque_Nm``        boom, stick, tool, pitch, roll, joint  G(q; g^S(pitch, roll)) [N m]
``gravity_flat_Nm``          boom, stick, tool, joint           G(q; g^S(0, 0)) [N m]
``gravity_change_pct``       boom, stick, tool, pitch, roll, joint  100 (G - G_flat) / |G_flat|
``gravity_change_norm_pct``  boom, stick, tool, pitch, roll     100 ||G - G_flat|| / ||G_flat||
``torque_p95_pct``           boom, stick, tool, pitch, roll     Monte Carlo p95 of torque_pct
``tip_p95_cm``, ``tip_max_cm``  boom, stick, tool, pitch, roll  p95 and maximum of tip_cm
``trigger_deg``              boom, stick, tool, joint           trigger pitch; NaN: not by 45 deg
``mc_seed``                  boom, stick, tool, pitch, roll     the cell's Monte Carlo seed (uint64)
===========================  =================================  ==============================

Attributes: ``slopesim_version``, ``parameters_sha256``, ``seed``, ``n``, ``config_json``,
``config_toml``, ``created_utc`` and more (:func:`open_sweep` returns the Dataset).

Determinism
-----------
Cell ``i`` (its C-order flat index over boom, stick, tool, pitch, roll) runs the Monte Carlo
with the seed :func:`cell_seed` ``(seed, i)`` =
``int(np.random.SeedSequence([seed, i]).generate_state(1, np.uint64)[0])``, stored in
``mc_seed``, so ``slopesim mc --q B,S,T --pitch P --roll R --n N --seed S`` reproduces the
cell.  Every cell is computed by :func:`cell_values` alone, whatever the worker, the chunking or
the order tasks finish in, so the result is the same bit for bit.

Resuming
--------
A task computes one chunk of cells (``[chunks]`` along boom and stick, all of tool, pitch and
roll), writes its Zarr chunks, and only then writes its marker ``DIR/sweep-done/chunk-B-S.json``.
A rerun of the same command computes only the chunks without a (valid) marker; a chunk whose
writing was cut short has none and is computed again.  A rerun with a different configuration
into the same DIR is an error naming the difference (``force=True`` / ``--force`` starts over).
"""

import hashlib
import json
import math
import os
import sys
import time
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path

import numpy as np

from ._validate import integer_at_least, number_in_range

__all__ = ["SweepConfig", "load_config", "parse_config", "run_sweep", "open_sweep", "cell_values",
           "cell_seed", "add_parsers", "MAX_CELLS", "MAX_WORKER_MEMORY", "STORE_NAME", "DONE_FOLDER",
           "FIGURES_FOLDER", "MAX_CHUNKS", "AUTO_CHUNKS", "VARIABLES"]

#: Largest number of cells without ``--force`` (the output is ~100 bytes per cell; at 1e5 samples
#: a cell costs ~30 ms of one core).
MAX_CELLS = 2_000_000
#: Largest estimated peak memory of one worker without ``--force`` [bytes].
MAX_WORKER_MEMORY = 1 << 30
#: The Zarr store inside ``--out`` and the folder of the per-chunk completion markers.
STORE_NAME = "sweep.zarr"
DONE_FOLDER = "sweep-done"
#: The folder ``slopesim sweep-plot`` writes into a sweep folder (allowed there; removed by --restart).
FIGURES_FOLDER = "figures"
#: Largest number of chunks (tasks) of one sweep; without a [chunks] table the chunks are sized so
#: that a sweep has at most AUTO_CHUNKS of them.
MAX_CHUNKS = 200_000
AUTO_CHUNKS = 10_000
#: Largest --workers, as a multiple of os.cpu_count().
MAX_WORKERS_PER_CPU = 4
#: Deadline for connecting to a --scheduler (the handshake included) [s].
CONNECT_TIMEOUT_S = 10.0
_RECORD = "provenance.json"        # the sweep's record: written once the store's layout exists
_FORMAT = 1
_MAX_CONFIG_BYTES = 1 << 20
_JOINTS = ("boom", "stick", "tool")
_GRID_KEYS = ("boom_deg", "stick_deg", "tool_deg", "pitch_deg", "roll_deg")
_DIMS = ("boom", "stick", "tool", "pitch", "roll")
_SCHEMA = {
    "grid": {k: True for k in _GRID_KEYS},                               # key -> required
    "monte_carlo": {"n": True, "seed": True, "attitude_sd_deg": False},
    "model": {"params": False, "identified": False},
    "trigger": {"threshold": False},
    "chunks": {"boom": False, "stick": False},
}
_REQUIRED_SECTIONS = ("grid", "monte_carlo")

_CELL5 = _DIMS
_CELL6 = (*_DIMS, "joint")
_POSTURE4 = ("boom", "stick", "tool", "joint")
#: Variable -> (dims, units, long_name).
VARIABLES = {
    "gravity_torque_Nm": (_CELL6, "N m", "gravity torque G(q; g^S(pitch, roll)) per joint"),
    "gravity_flat_Nm": (_POSTURE4, "N m", "gravity torque on flat ground G(q; g^S(0, 0)) per joint"),
    "gravity_change_pct": (_CELL6, "%", "change of the gravity torque from flat ground, "
                                        "100 (G - G_flat) / |G_flat|, per joint"),
    "gravity_change_norm_pct": (_CELL5, "%", "change of the gravity torque vector from flat ground, "
                                             "100 ||G - G_flat|| / ||G_flat||"),
    "torque_p95_pct": (_CELL5, "%", "Monte Carlo 95th percentile of the relative gravity-torque "
                                    "error 100 ||G_true - G_model|| / ||G_true||"),
    "tip_p95_cm": (_CELL5, "cm", "Monte Carlo 95th percentile of the world-frame sensing-point error "
                                 "(about the swing-frame origin)"),
    "tip_max_cm": (_CELL5, "cm", "Monte Carlo maximum of the world-frame sensing-point error "
                                 "(about the swing-frame origin)"),
    "trigger_deg": (_POSTURE4, "deg", "pitch at which the joint's gravity-torque sensitivity ratio "
                                      "of this posture reaches the threshold (NaN: not reached by 45 deg)"),
    "mc_seed": (_CELL5, "1", "Monte Carlo seed of the cell: SeedSequence([seed, flat cell index])"
                             ".generate_state(1, uint64)[0]"),
    "chunk_done": (("boom", "stick"), "1", "1: the chunk holding this (boom, stick) is completely written "
                                           "(written last); 0: not computed yet"),
}
_COMPUTED = [v for v in VARIABLES if v != "chunk_done"]   # written by the tasks, then chunk_done
#: Peak memory per Monte Carlo sample held in memory [bytes] (measured: 258 at n = 1e6 and 2e6).
_MC_BYTES_PER_SAMPLE = 300
#: A chunk's result arrays and their copy for writing, per cell [bytes] (11 float64 + 3 x 3 joints).
_CHUNK_BYTES_PER_CELL = 2 * 8 * 11
_BASE_WORKER_BYTES = 250 << 20     # interpreter, NumPy, CasADi, xarray, zarr, dask worker


# ====================================================================== configuration
@dataclass(frozen=True)
class SweepConfig:
    """A validated sweep configuration (:func:`load_config`).

    Angles in degrees.  ``params`` is the :class:`~slopesim.params.ArmParams` (the model);
    ``posterior`` the identified :class:`~slopesim.posterior.GravityPosterior` or None.
    """

    boom_deg: tuple
    stick_deg: tuple
    tool_deg: tuple
    pitch_deg: tuple
    roll_deg: tuple
    n: int
    seed: int
    attitude_sd_deg: float
    threshold: float
    chunk_boom: int
    chunk_stick: int
    params: object
    posterior: object = None
    params_file: str = None
    identified: str = None
    source: str = "<dict>"
    text: str = ""

    @property
    def shape(self):
        """Grid shape (boom, stick, tool, pitch, roll)."""
        return tuple(len(getattr(self, k)) for k in _GRID_KEYS)

    @property
    def cells(self):
        return math.prod(self.shape)

    @property
    def chunk_grid(self):
        """Number of chunks along boom and stick."""
        nb, ns = self.shape[:2]
        return -(-nb // self.chunk_boom), -(-ns // self.chunk_stick)

    @property
    def chunks(self):
        cb, cs = self.chunk_grid
        return cb * cs

    @property
    def chunk_cells(self):
        """Cells of one (full) chunk."""
        nb, ns, nt, npi, nr = self.shape
        return min(self.chunk_boom, nb) * min(self.chunk_stick, ns) * nt * npi * nr

    def worker_memory_estimate(self):
        """Estimated peak memory of one worker [bytes]: (base, Monte Carlo of one cell, one chunk's
        result arrays).  A run of more than STREAM_MIN_N samples streams: chunks of STREAM_CHUNK
        samples and its histograms (slopesim.montecarlo)."""
        from .montecarlo import STREAM_CHUNK, STREAM_MIN_N
        streamed = self.n > STREAM_MIN_N
        mc = (STREAM_CHUNK * 2 * _MC_BYTES_PER_SAMPLE + (30 << 20) if streamed
              else self.n * _MC_BYTES_PER_SAMPLE)
        return _BASE_WORKER_BYTES, mc, self.chunk_cells * _CHUNK_BYTES_PER_CELL

    def identity(self):
        """What must match for a sweep to be resumed: everything the values or the layout depend
        on (parameter and posterior contents by hash, not by path)."""
        return {
            "grid": {k: list(getattr(self, k)) for k in _GRID_KEYS},
            "monte_carlo": {"n": self.n, "seed": self.seed, "attitude_sd_deg": self.attitude_sd_deg},
            "model": {"parameters_sha256": parameters_sha256(self.params),
                      "posterior_sha256": (None if self.posterior is None
                                           else _posterior_sha256(self.posterior))},
            "trigger": {"threshold": self.threshold},
            "chunks": {"boom": self.chunk_boom, "stick": self.chunk_stick},
            "software": _software(),
            "format": _FORMAT,
        }

    def as_dict(self):
        """The normalized configuration (JSON-compatible), as stored in the dataset."""
        d = self.identity()
        d["model"].update(params=self.params_file, identified=self.identified,
                          parameter_source=self.params.source)
        d["source"] = self.source
        return d


def _software():
    """The slopesim version and the native build's derive hash (the values depend on both)."""
    from . import __version__
    try:
        from .native import DERIVE_SHA256
    except ImportError:   # pragma: no cover - the native module is part of every install
        DERIVE_SHA256 = None
    return {"slopesim_version": __version__, "derive_sha256": DERIVE_SHA256}


def parameters_sha256(params):
    """sha256 of the parameter vector, g and the joint limits (float64 little-endian)."""
    vec = np.concatenate([params.vector(), [params.g], np.ravel(params.limits)]).astype("<f8")
    return hashlib.sha256(vec.tobytes()).hexdigest()


def _posterior_sha256(posterior):
    data = np.concatenate([posterior.mean.ravel(), posterior.cov.ravel()]).astype("<f8")
    return hashlib.sha256(data.tobytes()).hexdigest()


def _err(source, msg):
    return ValueError(f"{source}: {msg}")


def _is_number(v):
    return not isinstance(v, bool) and isinstance(v, (int, float))


def _grid_values(source, key, value, limits):
    name = f"grid.{key}"
    if isinstance(value, dict):
        allowed = ("start", "stop", "num")
        for k in value:
            if k not in allowed:
                raise _err(source, f"{name}: unknown key {k!r} (valid keys: start, stop, num)")
        for k in allowed:
            if k not in value:
                raise _err(source, f"{name}: missing key {k!r} of {{start, stop, num}}")
        for k in ("start", "stop"):
            if not _is_number(value[k]) or not math.isfinite(value[k]):
                raise _err(source, f"{name}.{k}: expected a finite number [deg], got {value[k]!r}")
        num = value["num"]
        if isinstance(num, bool) or not isinstance(num, int):
            raise _err(source, f"{name}.num: expected an integer >= 1, got {num!r}")
        if num < 1:
            raise _err(source, f"{name}.num: must be >= 1, got {num}")
        if num > MAX_CELLS:
            raise _err(source, f"{name}.num: at most {MAX_CELLS} points, got {num}")
        vals = [float(value["start"])] if num == 1 else \
            [float(v) for v in np.linspace(float(value["start"]), float(value["stop"]), num)]
    elif isinstance(value, list):
        if not value:
            raise _err(source, f"{name}: empty grid (give at least one angle [deg])")
        for i, v in enumerate(value):
            if not _is_number(v) or not math.isfinite(v):
                raise _err(source, f"{name}[{i}]: expected a finite number [deg], got {v!r}")
        vals = [float(v) for v in value]
    else:
        raise _err(source, f"{name}: expected a list of angles [deg] or {{start, stop, num}}, "
                           f"got {value!r}")
    if len(set(vals)) != len(vals):
        dup = next(v for v in vals if vals.count(v) > 1)
        raise _err(source, f"{name}: the angle {dup:g} appears more than once")
    lo, hi, what, closed, rad = limits
    for v in vals:
        if rad is not None:    # joint limits: compared in radians, as the analyses do
            inside = rad[0] <= math.radians(v) <= rad[1]
        else:
            inside = lo < v < hi
        if not inside:
            rng = f"[{lo:g}, {hi:g}]" if closed else f"({lo:g}, {hi:g})"
            raise _err(source, f"{name}: {v:g} deg is outside {what} {rng} deg")
    return tuple(vals)


def _integer(source, name, value, lo):
    """:func:`slopesim._validate.integer_at_least`, the message prefixed with the config's source."""
    try:
        return integer_at_least(name, value, lo)
    except ValueError as exc:
        raise _err(source, str(exc)) from None


def _real(source, name, value, lo, hi, lo_open=False):
    """:func:`slopesim._validate.number_in_range`, the message prefixed with the config's source."""
    try:
        return number_in_range(name, value, lo, hi, lo_open=lo_open)
    except ValueError as exc:
        raise _err(source, str(exc)) from None


def parse_config(data, source="<dict>", base_dir=None, text="", force=False):
    """A :class:`SweepConfig` from parsed TOML (a dict); ``base_dir`` resolves relative paths.

    Raises ValueError naming the key (``grid.boom_deg``, ``monte_carlo.n``, ...) and the valid
    range or keys.  ``force`` lifts the cell-count and memory limits.
    """
    from .montecarlo import MAX_N
    from .params import load_params
    if not isinstance(data, dict):
        raise _err(source, "expected a TOML table at the top level")
    for section, table in data.items():
        if section not in _SCHEMA:
            raise _err(source, f"unknown section [{section}] (valid sections: {', '.join(_SCHEMA)})")
        if not isinstance(table, dict):
            raise _err(source, f"{section}: expected a table [{section}], got {table!r}")
        for key in table:
            if key not in _SCHEMA[section]:
                raise _err(source, f"unknown key {section}.{key} (valid keys of [{section}]: "
                                   f"{', '.join(_SCHEMA[section])})")
    for section in _REQUIRED_SECTIONS:
        for key, required in _SCHEMA[section].items():
            if section in data and required and key not in data[section]:
                raise _err(source, f"missing key {section}.{key}")
        if section not in data:
            raise _err(source, f"missing section [{section}] (keys: {', '.join(_SCHEMA[section])})")
    base_dir = Path(base_dir) if base_dir is not None else Path.cwd()

    model = data.get("model", {})
    params_file = identified = None
    posterior = None
    for key in ("params", "identified"):
        if key in model and (not isinstance(model[key], str) or not model[key].strip()):
            raise _err(source, f"model.{key}: expected a path (a string), got {model[key]!r}")
    if "params" in model and "identified" in model:
        raise _err(source, "model: give model.params or model.identified, not both (an identify folder "
                           "holds its own parameters, identified.toml)")
    try:
        if "identified" in model:
            from .posterior import load_identified
            identified = str((base_dir / model["identified"]).resolve())
            params, posterior = load_identified(identified)
        else:
            if "params" in model:
                params_file = str((base_dir / model["params"]).resolve())
            params = load_params(params_file)
    except ValueError as exc:
        key = "model.identified" if "identified" in model else "model.params"
        raise _err(source, f"{key}: {exc}") from None

    grid = data["grid"]
    limits = {f"{j}_deg": (math.degrees(params.limits[k][0]), math.degrees(params.limits[k][1]),
                           f"the {j} joint limits", True, params.limits[k]) for k, j in enumerate(_JOINTS)}
    limits["pitch_deg"] = (-90.0, 90.0, "the nominal pitch range", False, None)
    limits["roll_deg"] = (-90.0, 90.0, "the nominal roll range", False, None)
    axes = {k: _grid_values(source, k, grid[k], limits[k]) for k in _GRID_KEYS}

    mc = data["monte_carlo"]
    n = _integer(source, "monte_carlo.n", mc["n"], 1)
    if n > MAX_N:
        raise _err(source, f"monte_carlo.n: at most {MAX_N:.0e} samples per cell, got {n}")
    seed = _integer(source, "monte_carlo.seed", mc["seed"], 0)
    att = _real(source, "monte_carlo.attitude_sd_deg", mc.get("attitude_sd_deg", 0.25), 0.0, 10.0)
    threshold = _real(source, "trigger.threshold", data.get("trigger", {}).get("threshold", 0.10),
                      0.0, 10.0, lo_open=True)
    ch = data.get("chunks", {})
    cb = _integer(source, "chunks.boom", ch.get("boom", 1), 1)
    cs = _integer(source, "chunks.stick", ch.get("stick", 1), 1)
    nb, ns = len(axes["boom_deg"]), len(axes["stick_deg"])
    cb, cs = min(cb, nb), min(cs, ns)
    if not ch:          # no [chunks]: 1 x 1 unless that makes more than AUTO_CHUNKS tasks
        while -(-nb // cb) * -(-ns // cs) > AUTO_CHUNKS:
            if (cs >= ns) or (cb < nb and -(-nb // cb) >= -(-ns // cs)):
                cb = min(2 * cb, nb)
            else:
                cs = min(2 * cs, ns)
    elif -(-nb // cb) * -(-ns // cs) > MAX_CHUNKS:
        raise _err(source, f"chunks: {-(-nb // cb) * -(-ns // cs):,} chunks ({cb} x {cs} boom x stick cells "
                           f"each) exceed the limit of {MAX_CHUNKS:,}; give larger chunks.boom / chunks.stick "
                           "(or leave [chunks] out to size them automatically)")

    cfg = SweepConfig(**axes, n=n, seed=seed, attitude_sd_deg=att, threshold=threshold, chunk_boom=cb,
                      chunk_stick=cs, params=params, posterior=posterior, params_file=params_file,
                      identified=identified, source=source, text=text)
    check_limits(cfg, force)
    return cfg


def check_limits(cfg, force=False):
    """The cell-count and memory limits (ValueError stating the limit and the estimate)."""
    if force:
        return
    if cfg.cells > MAX_CELLS:
        shape = " x ".join(str(s) for s in cfg.shape)
        raise _err(cfg.source, f"grid: {cfg.cells:,} cells ({shape} boom x stick x tool x pitch x roll) "
                               f"exceed the limit of {MAX_CELLS:,} cells; use --force (force=True) "
                               "to run it anyway")
    base, mc, chunk = cfg.worker_memory_estimate()
    mem = base + mc + chunk
    if mem > MAX_WORKER_MEMORY:
        gib = 2.0 ** 30
        raise _err(cfg.source, f"monte_carlo.n, chunks: a worker would need about {mem / gib:.2f} GiB "
                               f"({base / gib:.2f} GiB base, {mc / gib:.2f} GiB for the Monte Carlo of "
                               f"n = {cfg.n} samples, {chunk / gib:.2f} GiB for a chunk of "
                               f"{cfg.chunk_boom} x {cfg.chunk_stick} boom x stick = {cfg.chunk_cells:,} "
                               f"cells), above the limit of {MAX_WORKER_MEMORY / gib:.0f} GiB; use fewer "
                               "samples or smaller chunks, or --force (force=True) to run it anyway")


def load_config(path, force=False):
    """Read and validate a sweep configuration file (TOML): a :class:`SweepConfig`.

    Paths inside it (``model.params``, ``model.identified``) are relative to the file.
    Raises ValueError naming the file and the key.
    """
    if not isinstance(path, (str, os.PathLike)):
        raise ValueError(f"config: expected a path to a TOML file, got {type(path).__name__}")
    from .params import read_toml
    path = Path(path)
    data, text = read_toml(path, "sweep config", _MAX_CONFIG_BYTES)
    return parse_config(data, source=f"sweep config {path}", base_dir=path.resolve().parent, text=text,
                        force=force)


# ====================================================================== one cell
def cell_seed(seed, index):
    """The Monte Carlo seed of the cell with C-order flat index ``index``."""
    return int(np.random.SeedSequence([int(seed), int(index)]).generate_state(1, np.uint64)[0])


def _posture_trigger(arm, q, threshold):
    from .trigger import trigger_pitch
    with np.errstate(divide="ignore", invalid="ignore"):
        trig = trigger_pitch(arm, threshold, grid=np.asarray(q, dtype=float).reshape(1, 3))
    return np.array([np.nan if trig[j] is None else trig[j] for j in _JOINTS])


def cell_values(arm, q, pitch_deg, roll_deg, n, seed, *, attitude_sd_deg=0.25, posterior=None,
                threshold=0.10, trigger=True):
    """Every quantity of one sweep cell (what a sweep stores for it).

    Parameters
    ----------
    arm : ArmModel
        The model (``backend='c'``).
    q : array_like, (3,)
        Posture [rad].
    pitch_deg, roll_deg : float
        Nominal attitude [deg].
    n, seed : int
        Monte Carlo samples and seed (a sweep passes :func:`cell_seed`).
    attitude_sd_deg, posterior :
        As for :func:`slopesim.montecarlo.monte_carlo`.
    threshold : float
        Trigger threshold of :func:`slopesim.trigger.trigger_pitch`.
    trigger : bool or ndarray
        True: compute the posture's trigger angles; an array: use it (a sweep computes them once
        per posture); False: NaN.

    Returns
    -------
    dict
        ``gravity_torque_Nm``, ``gravity_flat_Nm``, ``gravity_change_pct`` (3,),
        ``gravity_change_norm_pct``, ``torque_p95_pct``, ``tip_p95_cm``, ``tip_max_cm`` (float),
        ``trigger_deg`` (3,), ``mc_seed`` (int).
    """
    from .montecarlo import monte_carlo
    q = np.asarray(q, dtype=float)
    G = arm.gravity_torque(q, arm.gravity_vector(math.radians(pitch_deg), math.radians(roll_deg)))
    G0 = arm.gravity_torque(q, arm.gravity_vector(0.0, 0.0))
    with np.errstate(divide="ignore", invalid="ignore"):
        change = 100.0 * (G - G0) / np.abs(G0)
        norm = 100.0 * float(np.linalg.norm(G - G0)) / float(np.linalg.norm(G0))
    res = monte_carlo(arm, q, n=n, seed=seed, pitch_deg=pitch_deg, roll_deg=roll_deg, n_boot=0,
                      backend="c", attitude_sd_deg=attitude_sd_deg, posterior=posterior)
    s = res["summary"]
    if trigger is True:
        trig = _posture_trigger(arm, q, threshold)
    elif trigger is False:
        trig = np.full(3, np.nan)
    else:
        trig = np.asarray(trigger, dtype=float)
    return {"gravity_torque_Nm": G, "gravity_flat_Nm": G0, "gravity_change_pct": change,
            "gravity_change_norm_pct": norm, "torque_p95_pct": s["torque_pct"]["p95"],
            "tip_p95_cm": s["tip_cm"]["p95"], "tip_max_cm": s["tip_cm"]["max"], "trigger_deg": trig,
            "mc_seed": int(seed)}


# ====================================================================== the store
def _fs(out, name="--out"):
    """(filesystem, root path, is_local) of ``out``, a local path or any fsspec URL.

    ValueError naming ``name`` for an unknown protocol or a protocol whose driver is not installed.
    """
    import fsspec
    from fsspec.implementations.local import LocalFileSystem
    text = os.fspath(out)
    if "://" not in text:
        text = str(Path(text).expanduser().resolve())
    fs, root = url_to_fs(text, name)
    return fs, root.rstrip("/"), isinstance(fs, LocalFileSystem)


#: fsspec protocol -> the package that provides it (for the error message).
_FSSPEC_DRIVERS = {"s3": "s3fs", "s3a": "s3fs", "gs": "gcsfs", "gcs": "gcsfs", "az": "adlfs", "abfs": "adlfs",
                   "abfss": "adlfs", "http": "aiohttp", "https": "aiohttp", "sftp": "paramiko",
                   "ssh": "paramiko", "hdfs": "pyarrow", "webhdfs": "requests"}


def url_to_fs(text, name="--out"):
    """``fsspec.core.url_to_fs(text)`` with one-line errors naming ``name`` (and the package to
    install when the protocol's driver is missing)."""
    import fsspec
    proto = text.split("://", 1)[0] if "://" in text else "file"
    try:
        return fsspec.core.url_to_fs(text)
    except ImportError as exc:
        pkg = _FSSPEC_DRIVERS.get(proto.lower())
        hint = f"pip install {pkg}" if pkg else "install the fsspec driver of that protocol"
        raise ValueError(f"{name}: {text}: the {proto}:// file system needs a package that is not "
                         f"installed ({hint}; {exc})") from None
    except ValueError as exc:
        raise ValueError(f"{name}: {text}: not a usable fsspec URL ({exc}); give a local folder or a URL "
                         "such as file:///path, s3://bucket/path, gs://bucket/path") from None


def _store_url(out):
    """The store's location: a local path (also for file:// URLs) or the fsspec URL."""
    text = os.fspath(out)
    if "://" in text:
        fs, root, local = _fs(text)
        return f"{root}/{STORE_NAME}" if local else text.rstrip("/") + "/" + STORE_NAME
    return str(Path(text).expanduser().resolve() / STORE_NAME)


def _zarr_kwargs():
    """Write Zarr format 2 with either zarr major version (readable by both)."""
    import zarr
    return {"zarr_format": 2} if int(zarr.__version__.split(".")[0]) >= 3 else {}


def open_sweep(out):
    """The sweep's Dataset (``out/sweep.zarr``, read lazily with ``xarray.open_zarr``)."""
    import warnings

    import xarray as xr
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)   # consolidated-metadata notes
        return xr.open_zarr(_store_url(out))


def _put(fs, local, path, data):
    if local:
        from .results import atomic_write_bytes
        atomic_write_bytes(path, data)
    else:
        fs.pipe_file(path, data)


def _marker_name(ib, js):
    return f"chunk-{ib:05d}-{js:05d}.json"


def _done_chunks(fs, root, config_hash):
    """Block indices (ib, js) whose marker is complete and belongs to this configuration."""
    folder = f"{root}/{DONE_FOLDER}"
    if not fs.exists(folder):
        return set()
    done = set()
    for path in fs.ls(folder, detail=False):
        name = path.rstrip("/").rsplit("/", 1)[-1]
        if not (name.startswith("chunk-") and name.endswith(".json")):
            continue
        try:
            rec = json.loads(fs.cat_file(path))
            if rec.get("config_sha256") == config_hash and rec.get("complete") is True:
                done.add((int(rec["chunk"][0]), int(rec["chunk"][1])))
        except (ValueError, KeyError, TypeError, IndexError, OSError):
            continue   # cut short: computed again
    return done


def _config_hash(identity):
    return hashlib.sha256(json.dumps(identity, sort_keys=True).encode()).hexdigest()


def _differences(old, new, prefix=""):
    out = []
    for key in sorted(set(old) | set(new)):
        a, b = old.get(key, "<absent>"), new.get(key, "<absent>")
        if isinstance(a, dict) and isinstance(b, dict):
            out += _differences(a, b, f"{prefix}{key}.")
        elif a != b:
            out.append(f"{prefix}{key}: {_short(b)} here, {_short(a)} in the existing sweep")
    return out


def _short(v, limit=60):
    text = json.dumps(v)
    return text if len(text) <= limit else text[:limit] + "..."


def _attrs(cfg, created):
    from . import __version__
    from .results import _git_commit
    params = cfg.params
    file_hash = None
    if cfg.params_file or cfg.identified:
        src = Path(params.source)
        file_hash = hashlib.sha256(src.read_bytes()).hexdigest() if src.is_file() else None
    else:
        from .params import default_params_text
        file_hash = hashlib.sha256(default_params_text().encode()).hexdigest()
    attrs = {
        "title": "slopesim sweep: gravity torque, Monte Carlo uncertainty and trigger angle per cell",
        "slopesim_version": __version__,
        "git_commit": _git_commit() or "",
        "parameters_sha256": parameters_sha256(params),
        "parameters_sha256_of": "float64 little-endian: the parameter vector (PARAM_NAMES order), g, "
                                "the joint limits [rad]",
        "parameter_source": params.source,
        "parameter_file_sha256": file_hash or "",
        "parameters_json": json.dumps(params.as_dict()),
        "posterior": "" if cfg.posterior is None else json.dumps(cfg.posterior.describe()),
        "seed": cfg.seed,
        "n": cfg.n,
        "attitude_sd_deg": cfg.attitude_sd_deg,
        "trigger_threshold": cfg.threshold,
        "mc_backend": "c",
        "mc_seed_rule": "int(numpy.random.SeedSequence([seed, flat_cell_index]).generate_state(1, "
                        "numpy.uint64)[0]), flat_cell_index the C-order index over "
                        "(boom, stick, tool, pitch, roll)",
        "reproduce_cell": _reproduce_cell(cfg),
        "config_json": json.dumps(cfg.as_dict()),
        "config_sha256": _config_hash(cfg.identity()),
        "chunk_done_rule": "chunk_done[boom, stick] = 1 once every variable of the chunk holding that "
                           "(boom, stick) is written (written last); 0: not computed (NaN values there "
                           "mean not computed, not 'not reached')",
        "config_toml": cfg.text,
        "created_utc": created,
    }
    return attrs


def _reproduce_cell(cfg):
    """The ``slopesim mc`` command that reproduces one cell (B, S, T, P, R, MC_SEED from the cell)."""
    cmd = f"slopesim mc --q B,S,T --pitch P --roll R --n {cfg.n} --seed MC_SEED"
    if cfg.attitude_sd_deg != 0.25:
        cmd += f" --attitude-sd-deg {cfg.attitude_sd_deg:g}"
    if cfg.identified:
        cmd += f" --identified {cfg.identified}"
    elif cfg.params_file:
        cmd += f" --params {cfg.params_file}"
    return cmd


def _write_chunk_done(out, region, value):
    """Set chunk_done over a (boom, stick) region of the store to ``value`` (0 or 1)."""
    import xarray as xr
    shape = tuple(r.stop - r.start for r in (region["boom"], region["stick"]))
    import warnings
    flag = xr.Dataset({"chunk_done": (("boom", "stick"), np.full(shape, value, dtype=np.uint8))})
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")       # zarr 3's notes on format 2
        flag.to_zarr(_store_url(out), mode="r+", region=region, write_empty_chunks=True, **_zarr_kwargs())


def _template(cfg, created):
    """The lazy Dataset that lays out the store: coordinates, attributes, chunking; mc_seed eager."""
    import dask.array as da
    import xarray as xr
    nb, ns, nt, npi, nr = cfg.shape
    sizes = {"boom": nb, "stick": ns, "tool": nt, "pitch": npi, "roll": nr, "joint": 3}
    chunks = {"boom": cfg.chunk_boom, "stick": cfg.chunk_stick, "tool": nt, "pitch": npi, "roll": nr,
              "joint": 3}
    coords = {d: (d, np.array(getattr(cfg, f"{d}_deg"), dtype=float),
                  {"units": "deg", "long_name": f"{d} {'joint angle' if d in _JOINTS else 'angle'}"
                                                f"{' (relative)' if d in ('stick', 'tool') else ''}"
                   if d in _JOINTS else f"nominal chassis {d}"})
              for d in _DIMS}
    coords["joint"] = ("joint", np.array(_JOINTS), {"long_name": "joint"})
    data_vars, encoding = {}, {}
    for name, (dims, units, long_name) in VARIABLES.items():
        shape = tuple(sizes[d] for d in dims)
        ch = tuple(chunks[d] for d in dims)
        attrs = {"units": units, "long_name": long_name}
        if name == "chunk_done":
            data = da.zeros(shape, chunks=ch, dtype=np.uint8)
            encoding[name] = {"chunks": ch}
        elif name == "mc_seed":
            data = da.zeros(shape, chunks=ch, dtype=np.uint64)
            encoding[name] = {"chunks": ch}
        else:
            data = da.full(shape, np.nan, chunks=ch, dtype=np.float64)
            encoding[name] = {"chunks": ch, "_FillValue": np.nan}
        data_vars[name] = (dims, data, attrs)
    return xr.Dataset(data_vars, coords=coords, attrs=_attrs(cfg, created)), encoding


def _remove(fs, root, entries, names):
    for e in names:
        if e in entries:
            if fs.isdir(f"{root}/{e}"):
                fs.rm(f"{root}/{e}", recursive=True)
            else:
                fs.rm(f"{root}/{e}")


def _prepare(cfg, out, restart=False):
    """Create, verify or recreate the store.  Returns (fs, root, local, config_hash, done chunks,
    info) -- ``info``: ``{"recreated": reason or None, "stale": chunks marked done whose data were
    missing}``.

    ``restart`` discards whatever sweep ``out`` holds (its store, markers, record and figures)
    first, then starts over.
    """
    fs, root, local = _fs(out)
    identity = cfg.identity()
    chash = _config_hash(identity)
    record_path = f"{root}/{_RECORD}"
    ours = {STORE_NAME, DONE_FOLDER, _RECORD}
    info = {"recreated": None, "stale": 0}
    if fs.exists(root):
        if not fs.isdir(root):
            raise ValueError(f"--out: {out} exists and is not a folder")
        entries = {p.rstrip("/").rsplit("/", 1)[-1] for p in fs.ls(root, detail=False)}
        foreign = {e for e in entries if e not in ours and not e.startswith(".")
                   and not (e == FIGURES_FOLDER and fs.isdir(f"{root}/{e}"))}
        record = None
        if _RECORD in entries:
            try:
                record = json.loads(fs.cat_file(record_path))
            except (ValueError, OSError):
                record = None
            if not isinstance(record, dict) or "sweep" not in record:
                raise ValueError(f"--out: {out} holds a {_RECORD} that is not a slopesim sweep's (another "
                                 "slopesim result?); choose a new or empty folder")
        elif foreign:
            raise ValueError(f"--out: {out} is not empty and holds no {_RECORD} (not a slopesim sweep "
                             f"folder: {', '.join(sorted(foreign)[:3])}); choose a new or empty folder")
        if record is not None:
            if foreign:
                raise ValueError(f"--out: {out} holds other files besides a sweep "
                                 f"({', '.join(sorted(foreign)[:3])}); choose a new or empty folder")
            old = record["sweep"].get("identity", {})
            if old == identity and not restart:
                done, stale = _verify_store(fs, root, out, cfg, chash)
                if done is not None:
                    info["stale"] = stale
                    return fs, root, local, chash, done, info
                info["recreated"] = stale     # the store is gone or unreadable: computed again
            elif not restart:
                was, now = (old.get("software") or {}), identity["software"]
                if was != now:
                    raise ValueError(
                        f"--out: {out} holds a sweep computed by slopesim {was.get('slopesim_version', '<unknown>')} "
                        f"(derive {str(was.get('derive_sha256'))[:12]}), this is slopesim {now['slopesim_version']} "
                        f"(derive {str(now['derive_sha256'])[:12]}): its values may differ; use --restart to "
                        "start over (it discards the existing result), or another --out")
                diff = _differences(old, identity)
                raise ValueError(f"--out: {out} holds a sweep of a different configuration ("
                                 f"{'; '.join(diff[:4])}{'; ...' if len(diff) > 4 else ''}); rerun with "
                                 "the same configuration to resume it, choose another --out, or "
                                 "--restart to discard it and start over")
        # start over: remove our own entries only (a store without a record was cut short); the
        # record first, so that a removal cut short leaves a folder that is started over again
        _remove(fs, root, entries, (_RECORD, DONE_FOLDER, STORE_NAME) + ((FIGURES_FOLDER,) if restart else ()))
    else:
        fs.makedirs(root, exist_ok=True)
    fs.makedirs(f"{root}/{DONE_FOLDER}", exist_ok=True)

    import warnings
    created = datetime.now(timezone.utc).isoformat(timespec="seconds")
    ds, encoding = _template(cfg, created)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")       # zarr 3's notes on format 2 / consolidated metadata
        ds.to_zarr(_store_url(out), mode="w", compute=False, encoding=encoding, consolidated=True,
                   **_zarr_kwargs())
        # chunk_done has no fill value (xarray would decode an integer _FillValue to floats), and
        # zarr 2 reads an unwritten block of such an array as uninitialised memory: write its zeros
        _write_chunk_done(out, {"boom": slice(0, cfg.shape[0]), "stick": slice(0, cfg.shape[1])}, 0)
    from .results import provenance
    seeds = {"seed": cfg.seed, "mc_seed": "SeedSequence([seed, flat_cell_index]).generate_state(1, uint64)[0]"}
    rec = provenance(cfg.params, seeds, extra={"command": "sweep",
                                               "sweep": {"format": _FORMAT, "identity": identity,
                                                         "config": cfg.as_dict(), "config_sha256": chash,
                                                         "store": STORE_NAME, "created_utc": created}})
    _put(fs, local, record_path, (json.dumps(rec, indent=2, default=str) + "\n").encode())
    return fs, root, local, chash, set(), info


def _chunk_key(dims, sep, ib, js):
    return sep.join(str(ib if d == "boom" else js if d == "stick" else 0) for d in dims)


def _verify_store(fs, root, out, cfg, chash):
    """Chunks of an existing store that are really there: (done, stale count), or (None, reason)
    when the store must be created again (gone, unreadable, another layout or configuration).

    A chunk counts as done when its marker says so, ``chunk_done`` is 1 there and every
    variable's Zarr chunk file exists (one listing per variable); a chunk marked done without its
    data loses its marker (and its ``chunk_done``) and is computed again.
    """
    store = f"{root}/{STORE_NAME}"
    if not fs.exists(store):
        return None, "the store is missing"
    try:
        attrs = json.loads(fs.cat_file(f"{store}/.zattrs"))
        if attrs.get("config_sha256") != chash:
            return None, "the store belongs to another configuration"
        ds = open_sweep(out)
        sizes = dict(zip(_DIMS, cfg.shape))
        if any(ds.sizes.get(d) != n for d, n in sizes.items()) or set(ds.data_vars) != set(VARIABLES):
            return None, "the store's layout differs"
        for d in _DIMS:
            if not np.array_equal(ds[d].values, np.array(getattr(cfg, f"{d}_deg"), dtype=float)):
                return None, f"the store's {d} coordinate differs"
        flags = np.asarray(ds["chunk_done"].values)
        listing, seps = {}, {}
        for v in VARIABLES:
            meta = json.loads(fs.cat_file(f"{store}/{v}/.zarray"))
            seps[v] = meta.get("dimension_separator") or "."
            base = f"{store}/{v}/"
            listing[v] = {p[len(base):] if p.startswith(base) else p.rsplit("/", 1)[-1]
                          for p in fs.find(f"{store}/{v}")}
    except Exception as exc:   # noqa: BLE001 - any failure to read the store: start it over
        return None, f"the store is unreadable ({type(exc).__name__}: {exc})"
    marked = _done_chunks(fs, root, chash)
    done, stale = set(), []
    for ib, js in marked:
        b0, s0 = ib * cfg.chunk_boom, js * cfg.chunk_stick
        ok = (b0 < flags.shape[0] and s0 < flags.shape[1] and flags[b0, s0] == 1
              and all(_chunk_key(VARIABLES[v][0], seps[v], ib, js) in listing[v] for v in VARIABLES))
        (done.add if ok else stale.append)((ib, js))
    for ib, js in stale:   # forget them: computed again (chunk_done first: a reader sees "not computed")
        b0, s0 = ib * cfg.chunk_boom, js * cfg.chunk_stick
        _write_chunk_done(out, {"boom": slice(b0, min(b0 + cfg.chunk_boom, cfg.shape[0])),
                                "stick": slice(s0, min(s0 + cfg.chunk_stick, cfg.shape[1]))}, 0)
        try:
            fs.rm(f"{root}/{DONE_FOLDER}/{_marker_name(ib, js)}")
        except FileNotFoundError:
            pass
    return done, len(stale)


def _store_config_hash(fs, root):
    """The configuration hash in the store's attributes (None if unreadable)."""
    try:
        return json.loads(fs.cat_file(f"{root}/{STORE_NAME}/.zattrs")).get("config_sha256")
    except Exception:   # noqa: BLE001 - gone, replaced, cut short
        return None


# ====================================================================== the tasks
@dataclass(frozen=True)
class _Plan:
    """What a task needs (picklable): the grid, the Monte Carlo settings, the model, the store."""

    out: str
    axes: tuple          # five tuples of angles [deg]
    chunk_boom: int
    chunk_stick: int
    n: int
    seed: int
    attitude_sd_deg: float
    threshold: float
    params: object
    posterior: object
    config_hash: str


_ARMS = {}


def _arm_for(params):
    from .model import ArmModel
    key = parameters_sha256(params)
    if key not in _ARMS:
        _ARMS.clear()
        _ARMS[key] = ArmModel(params, backend="c")
    return _ARMS[key]


def _compute_chunk(plan, ib, js):
    """Compute chunk (ib, js), write its Zarr chunks, then its ``chunk_done`` block, then its marker.
    Returns its cell count (0 when the store no longer belongs to this sweep: nothing written)."""
    import warnings

    import xarray as xr
    t0 = time.perf_counter()
    arm = _arm_for(plan.params)
    boom, stick, tool, pitch, roll = plan.axes
    shape = tuple(len(a) for a in plan.axes)
    b0, s0 = ib * plan.chunk_boom, js * plan.chunk_stick
    b1, s1 = min(b0 + plan.chunk_boom, shape[0]), min(s0 + plan.chunk_stick, shape[1])
    cs = (b1 - b0, s1 - s0, *shape[2:])
    out = {name: np.full(tuple(cs[_DIMS.index(d)] if d != "joint" else 3 for d in dims), np.nan)
           for name, (dims, _, _) in VARIABLES.items() if name not in ("mc_seed", "chunk_done")}
    out["mc_seed"] = np.zeros(cs, dtype=np.uint64)
    for i in range(cs[0]):
        for j in range(cs[1]):
            for k in range(cs[2]):
                q = np.radians([boom[b0 + i], stick[s0 + j], tool[k]])
                trig = _posture_trigger(arm, q, plan.threshold)
                for m in range(cs[3]):
                    for r in range(cs[4]):
                        index = np.ravel_multi_index((b0 + i, s0 + j, k, m, r), shape)
                        seed = cell_seed(plan.seed, index)
                        out["mc_seed"][i, j, k, m, r] = seed
                        v = cell_values(arm, q, pitch[m], roll[r], plan.n, seed,
                                        attitude_sd_deg=plan.attitude_sd_deg, posterior=plan.posterior,
                                        threshold=plan.threshold, trigger=trig)
                        cell = (i, j, k, m, r)
                        for name in ("gravity_torque_Nm", "gravity_change_pct"):
                            out[name][cell] = v[name]
                        for name in ("gravity_change_norm_pct", "torque_p95_pct", "tip_p95_cm", "tip_max_cm"):
                            out[name][cell] = v[name]
                out["gravity_flat_Nm"][i, j, k] = v["gravity_flat_Nm"]
                out["trigger_deg"][i, j, k] = trig
    block = xr.Dataset({name: (VARIABLES[name][0], arr) for name, arr in out.items()})
    fs, root, local = _fs(plan.out)
    region = {"boom": slice(b0, b1), "stick": slice(s0, s1)}
    # a task still running after its sweep was stopped and started over (--restart, another
    # configuration) must not write into the new store
    if _store_config_hash(fs, root) != plan.config_hash:
        return 0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        block.to_zarr(_store_url(plan.out), mode="r+", region=region, write_empty_chunks=True,
                      **_zarr_kwargs())
        if _store_config_hash(fs, root) != plan.config_hash:
            return 0
        _write_chunk_done(plan.out, {"boom": region["boom"], "stick": region["stick"]}, 1)
    cells = math.prod(cs)
    marker = {"chunk": [ib, js], "boom": [b0, b1], "stick": [s0, s1], "cells": cells,
              "config_sha256": plan.config_hash, "seconds": round(time.perf_counter() - t0, 3),
              "complete": True}
    _put(fs, local, f"{root}/{DONE_FOLDER}/{_marker_name(ib, js)}", json.dumps(marker).encode())
    return cells


def _worker_info():
    """On a worker: import what the tasks use (so that the first task does not pay for it, nor the
    throughput measured) and return its slopesim version."""
    import xarray  # noqa: F401
    import zarr  # noqa: F401

    from . import __version__
    from .params import default_params
    _arm_for(default_params())
    return __version__


# ====================================================================== running
class _Progress:
    """progress(done, total, stage) -> one stderr line per chunk, at most one a second, with the ETA."""

    def __init__(self, prefix="sweep"):
        self.prefix, self.t0, self.last = prefix, None, -1.0

    def __call__(self, done, total, stage):
        now = time.monotonic()
        if self.t0 is None:
            self.t0 = now
        if now - self.last < 1.0 and done < total:
            return
        self.last = now
        elapsed = now - self.t0
        info = stage if isinstance(stage, dict) else {}
        new_done = done - info.get("reused", 0)
        todo = total - info.get("reused", 0)
        eta = elapsed * (todo - new_done) / new_done if new_done > 0 else float("nan")
        eta_text = f"about {eta:.0f} s left" if math.isfinite(eta) else "ETA after the first chunk"
        rate = info.get("cells_done", 0) / elapsed if elapsed > 0 else 0.0
        print(f"{self.prefix}: {done} of {total} chunks ({100 * done / max(total, 1):.0f} %, "
              f"{info.get('reused', 0)} reused), {rate:,.0f} cells/s, {elapsed:.0f} s, {eta_text}",
              file=sys.stderr, flush=True)


def run_sweep(config, out, workers=None, scheduler=None, force=False, progress=None, restart=False):
    """Run (or resume) a sweep into ``out`` (a folder or fsspec URL); returns a summary dict.

    Parameters
    ----------
    config : SweepConfig or path
        A :class:`SweepConfig` or a TOML file (:func:`load_config`).
    out : str or path
        Output folder (local path or fsspec URL): ``out/sweep.zarr``, ``out/sweep-done/``,
        ``out/provenance.json``.  Workers write their chunks there, so on a cluster it must be
        reachable from every worker.
    workers : int, optional
        Local worker processes (default: the number of cores); 1 runs in this process, without
        a cluster.
    scheduler : str, optional
        Address of a running Dask scheduler (``tcp://HOST:PORT``); its workers need slopesim
        installed (same version).  Exclusive with ``workers``.
    force : bool
        Lift the cell-count and memory limits (a sweep of the same configuration is still resumed).
    restart : bool
        Discard the sweep ``out`` holds (store, markers, record, figures) -- first, before the new
        one exists -- and start over; needed when ``out`` holds a sweep of another configuration
        or slopesim version.
    progress : callable, optional
        ``progress(done, total, info)`` after every finished chunk (and once at the start):
        ``done``/``total`` count chunks (reused ones included); ``info`` a dict with ``reused``,
        ``computed``, ``cells_done`` (cells computed so far in this run).  An exception it raises
        stops the run (finished chunks are kept).

    Returns
    -------
    dict
        ``cells``, ``chunks``, ``chunks_computed``, ``chunks_reused``, ``cells_computed``,
        ``seconds`` (wall time of the call), ``startup_seconds`` (configuration, store, cluster
        start), ``compute_seconds`` (from the first task submitted),
        ``cells_per_s`` and ``samples_per_s`` (computed cells / samples over ``compute_seconds``),
        ``workers``, ``mode`` (``'in-process'``, ``'local-cluster'``, ``'scheduler'``), ``store``.

    Raises
    ------
    ValueError
        A bad configuration or argument, an ``out`` that is not a sweep folder or holds a sweep of
        another configuration or version (without ``restart``), an unreachable scheduler (nothing
        is created then).
    RuntimeError
        A task failed (its chunk and the chunks not yet finished are not marked done).
    KeyboardInterrupt
        Ctrl-C (or from ``progress``): the tasks are cancelled, the cluster closed, finished
        chunks kept.
    """
    t_start = time.perf_counter()
    cfg = config if isinstance(config, SweepConfig) else load_config(config, force=force)
    check_limits(cfg, force)
    if workers is not None and scheduler is not None:
        raise ValueError("--workers: give --workers or --scheduler, not both")
    if workers is not None:
        if isinstance(workers, bool) or not isinstance(workers, (int, np.integer)) or workers < 1:
            raise ValueError(f"--workers: expected an integer >= 1, got {workers!r}")
        workers = int(workers)
        top = MAX_WORKERS_PER_CPU * (os.cpu_count() or 1)
        if workers > top:
            raise ValueError(f"--workers: must be in [1, {top}] ({MAX_WORKERS_PER_CPU} x the {os.cpu_count() or 1} "
                             f"cores of this machine), got {workers}; use --scheduler for a cluster")
    if scheduler is not None and (not isinstance(scheduler, str) or "://" not in scheduler):
        raise ValueError(f"--scheduler: expected an address such as tcp://HOST:PORT, got {scheduler!r}")
    if progress is not None and not callable(progress):
        raise ValueError(f"progress: expected a callable progress(done, total, info) or None, "
                         f"got {type(progress).__name__}")
    out_text = os.fspath(out)
    if "://" not in out_text:
        out_text = str(Path(out_text).expanduser().resolve())

    client = None
    if scheduler is not None:      # connect (and check the workers) before creating anything
        client = _connect(scheduler)
    try:
        fs, root, local, chash, done, info = _prepare(cfg, out_text, restart)
    except BaseException:
        if client is not None:
            _close_quietly(client)
        raise
    nbc, nsc = cfg.chunk_grid
    todo = [(ib, js) for ib in range(nbc) for js in range(nsc) if (ib, js) not in done]
    total, reused = nbc * nsc, nbc * nsc - len(todo)
    plan = _Plan(out=out_text, axes=tuple(getattr(cfg, k) for k in _GRID_KEYS), chunk_boom=cfg.chunk_boom,
                 chunk_stick=cfg.chunk_stick, n=cfg.n, seed=cfg.seed, attitude_sd_deg=cfg.attitude_sd_deg,
                 threshold=cfg.threshold, params=cfg.params, posterior=cfg.posterior, config_hash=chash)
    state = {"reused": reused, "computed": 0, "cells_done": 0, "skipped": 0}

    def report():
        if progress is not None:
            progress(reused + state["computed"], total,
                     {k: state[k] for k in ("reused", "computed", "cells_done")})

    mode = "in-process" if (workers == 1 and scheduler is None) else (
        "scheduler" if scheduler is not None else "local-cluster")
    n_workers = 1
    state["t_compute"] = time.perf_counter()
    try:
        report()
        if todo and mode == "in-process":
            for ib, js in todo:
                cells = _compute_chunk(plan, ib, js)
                if cells == 0:
                    raise RuntimeError(f"sweep: the store in {out_text} was replaced by another sweep "
                                       "while this one ran; nothing more is written")
                state["cells_done"] += cells
                state["computed"] += 1
                report()
        elif todo:
            n_workers = _run_distributed(plan, todo, workers, client, state, report)
        elif mode != "in-process":
            n_workers = (workers or (os.cpu_count() or 1) if scheduler is None
                         else len(client.scheduler_info().get("workers", {})))
    finally:
        if client is not None:
            _close_quietly(client)
    t_end = time.perf_counter()
    compute_s = t_end - state["t_compute"]
    cells_done = state.pop("cells_done")
    return {"cells": cfg.cells, "shape": dict(zip(_DIMS, cfg.shape)), "chunks": total,
            "chunks_computed": state["computed"], "chunks_reused": reused, "cells_computed": cells_done,
            "n": cfg.n, "seconds": t_end - t_start, "compute_seconds": compute_s,
            "cells_per_s": cells_done / compute_s if cells_done and compute_s > 0 else 0.0,
            "samples_per_s": cells_done * cfg.n / compute_s if cells_done and compute_s > 0 else 0.0,
            "startup_seconds": state["t_compute"] - t_start, "workers": n_workers, "mode": mode,
            "store": _store_url(out_text), "chunks_stale": info["stale"],
            "store_recreated": info["recreated"]}


def _distributed():
    try:
        import distributed
    except ImportError:   # pragma: no cover - the 'sweep' extra brings it
        raise ValueError("--workers/--scheduler: dask.distributed is not installed "
                         "(pip install 'slopesim[sweep]'); --workers 1 runs without it") from None
    return distributed


class _quiet_logs:
    """Silence the loggers of distributed, tornado and asyncio (a lost scheduler or a cancelled
    task logs pages of tracebacks above the one-line error); restored on exit."""

    _PREFIXES = ("distributed", "tornado", "asyncio")

    def __enter__(self):
        import logging
        names = [n for n in list(logging.root.manager.loggerDict) if n.split(".")[0] in self._PREFIXES]
        self._old = {}
        for n in set(names) | set(self._PREFIXES):
            lg = logging.getLogger(n)
            self._old[n] = (lg.level, lg.disabled)
            lg.setLevel(logging.CRITICAL + 1)
        return self

    def __exit__(self, *exc):
        import logging
        for n, (level, disabled) in self._old.items():
            lg = logging.getLogger(n)
            lg.setLevel(level)
            lg.disabled = disabled
        return False


def _close_quietly(client):
    with _quiet_logs():
        try:
            client.close(timeout=10)
        except Exception:   # noqa: BLE001 - best effort while stopping
            pass


def _connect(scheduler, timeout=None):
    """A Client of the scheduler at ``scheduler`` whose workers run this slopesim, within a hard
    deadline (``Client(timeout=...)`` does not bound the handshake with a peer that accepts the
    connection but does not speak Dask): ValueError naming --scheduler otherwise."""
    import threading

    import dask
    distributed = _distributed()
    timeout = CONNECT_TIMEOUT_S if timeout is None else timeout
    box = {"abandoned": False}

    def connect():
        try:
            with _quiet_logs():
                client = distributed.Client(scheduler, timeout=f"{timeout}s", set_as_default=False)
        except BaseException as exc:   # noqa: BLE001 - reported by the caller
            box["error"] = exc
            return
        if box["abandoned"]:
            _close_quietly(client)
        else:
            box["client"] = client

    with dask.config.set({"distributed.comm.timeouts.connect": f"{timeout}s"}):
        th = threading.Thread(target=connect, name="slopesim-sweep-connect", daemon=True)
        th.start()
        th.join(timeout + 2)
    if th.is_alive() or ("client" not in box and "error" not in box):
        box["abandoned"] = True
        raise ValueError(f"--scheduler: no Dask scheduler answered at {scheduler} within {timeout + 2:g} s "
                         "(is it a 'dask scheduler' address, tcp://HOST:PORT?)")
    if "error" in box:
        exc = box["error"]
        raise ValueError(f"--scheduler: cannot connect to {scheduler} ({type(exc).__name__}: {exc})") from None
    client = box["client"]
    try:
        _check_workers(client, scheduler)
    except BaseException:
        _close_quietly(client)
        raise
    return client


def _run_distributed(plan, todo, workers, client, state, report):
    import logging
    distributed = _distributed()
    cluster = None
    own_client = client is None
    futures = []
    with _quiet_logs():
        try:
            if own_client:
                n = min(workers or os.cpu_count() or 1, len(todo))   # no idle workers
                # CRITICAL in the workers too: on a Ctrl-C a worker can outlive the scheduler
                # by a heartbeat and log a page of tracebacks (a chunk's own failure still
                # reaches the driver through its future)
                cluster = _local_cluster(distributed.LocalCluster, n, logging.CRITICAL)
                client = distributed.Client(cluster)
                client.run(_worker_info)
            n_workers = len(client.scheduler_info().get("workers", {})) or (workers or 0)
            state["t_compute"] = time.perf_counter()      # throughput: from the cluster being ready
            futures = [client.submit(_compute_chunk, plan, ib, js, key=f"slopesim-sweep-{plan.config_hash[:12]}-"
                                     f"{ib}-{js}-{time.time_ns()}", pure=False, retries=0)
                       for ib, js in todo]
            for fut in distributed.as_completed(futures, loop=client.loop):
                try:
                    cells = fut.result()
                except Exception as exc:
                    raise RuntimeError(f"sweep: a chunk failed on a worker: {type(exc).__name__}: {exc}") from None
                if cells == 0:
                    raise RuntimeError(f"sweep: the store in {plan.out} was replaced by another sweep while this "
                                       "one ran; nothing more is written")
                state["cells_done"] += cells
                state["computed"] += 1
                report()
            return n_workers
        finally:
            if client is not None and futures:
                try:
                    client.cancel(futures)
                except Exception:   # noqa: BLE001 - best effort while stopping
                    pass
            if own_client and client is not None:
                _close_quietly(client)
            if cluster is not None:
                try:
                    cluster.close(timeout=10)
                except Exception:   # noqa: BLE001
                    pass


#: glibc malloc thresholds set in the LocalCluster's worker processes (see _local_cluster) [bytes].
WORKER_MALLOC_TRIM = 1 << 30
WORKER_MALLOC_MMAP = 32 << 20


def _local_cluster(LocalCluster, n, log_level):
    """A LocalCluster of n single-threaded worker processes; workers ignore SIGINT (a Ctrl-C in the
    terminal reaches the whole process group: the driver alone stops them, cleanly)."""
    import signal
    import threading
    main = threading.current_thread() is threading.main_thread()
    old = signal.signal(signal.SIGINT, signal.SIG_IGN) if main else None
    import dask
    try:
        # dask's default MALLOC_TRIM_THRESHOLD_ = 64 kB makes glibc hand every Monte Carlo's
        # ~100 MB of per-sample arrays back to the kernel and fault them in again: measured 2.8 s
        # of system time per worker for 25 s of work; the thresholds below keep them mapped.
        with dask.config.set({"distributed.nanny.pre-spawn-environ.MALLOC_TRIM_THRESHOLD_": WORKER_MALLOC_TRIM,
                              "distributed.nanny.pre-spawn-environ.MALLOC_MMAP_THRESHOLD_": WORKER_MALLOC_MMAP}):
            return LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=":0",
                                silence_logs=log_level)
    finally:
        if main:
            signal.signal(signal.SIGINT, old)


def _check_workers(client, scheduler):
    from . import __version__
    try:
        client.wait_for_workers(1, timeout=60)
    except (TimeoutError, OSError) as exc:
        raise ValueError(f"--scheduler: no worker joined {scheduler} within 60 s ({exc})") from None
    try:
        versions = client.run(_worker_info)
    except Exception as exc:   # noqa: BLE001 - e.g. ModuleNotFoundError on the worker
        raise ValueError(f"--scheduler: the workers of {scheduler} cannot run slopesim ({type(exc).__name__}: "
                         f"{exc}); install the slopesim wheel on every worker") from None
    bad = {w: v for w, v in versions.items() if v != __version__}
    if bad:
        w, v = next(iter(bad.items()))
        raise ValueError(f"--scheduler: worker {w} runs slopesim {v}, this is {__version__}; install the same "
                         "version everywhere")


# ====================================================================== command line
def _cli(args):
    if args.workers is not None and args.scheduler is not None:
        raise ValueError("--workers: give --workers or --scheduler, not both")
    cfg = load_config(args.config, force=args.force)
    progress = _Progress("sweep")
    try:
        summary = run_sweep(cfg, args.sweep_out, workers=args.workers, scheduler=args.scheduler,
                            force=args.force, progress=progress, restart=args.restart)
    except KeyboardInterrupt as exc:
        try:
            fs, root, _ = _fs(args.sweep_out)
            kept = len(_done_chunks(fs, root, _config_hash(cfg.identity())))
        except Exception:   # noqa: BLE001 - the message only
            kept = "?"
        what = "terminated" if type(exc).__name__ == "_Terminated" else "interrupted"
        again = " ".join(a for a in ("--force" if args.force else "",) if a)
        print(f"slopesim: {what}; {kept} of {cfg.chunks} chunks are done and kept in {args.sweep_out} "
              f"(rerun the same command{' (with ' + again + ')' if again else ''} without --restart to "
              "compute the rest)", file=sys.stderr, flush=True)
        raise SystemExit(143 if what == "terminated" else 130) from None
    print(f"sweep: {summary['chunks_computed']} chunks computed, {summary['chunks_reused']} reused, "
          f"{summary['cells']:,} cells in {summary['seconds']:.1f} s -> {summary['store']}",
          file=sys.stderr, flush=True)
    print(json.dumps(summary, allow_nan=False))


def add_parsers(sub):
    """Register this module's subcommands on the ``slopesim`` parser."""
    from .cli import _integer
    sw = sub.add_parser("sweep", help="workspace sweep of gravity, Monte Carlo and trigger maps on Dask",
                        description="Evaluate every (boom, stick, tool, pitch, roll) cell of CONFIG's grid "
                                    "on Dask into OUT/sweep.zarr (xarray + Zarr); resumable.")
    sw.add_argument("config", metavar="CONFIG.toml", help="sweep configuration (TOML)")
    sw.add_argument("--out", required=True, dest="sweep_out", metavar="DIR",
                    help="output folder or fsspec URL (DIR/sweep.zarr); rerun the same command to resume")
    where = sw.add_mutually_exclusive_group()
    where.add_argument("--workers", type=_integer("--workers", 1), metavar="N",
                       help="local worker processes (default: one per core); 1: in this process, no cluster")
    where.add_argument("--scheduler", metavar="ADDRESS",
                       help="an existing Dask scheduler, tcp://HOST:PORT (workers need slopesim installed)")
    sw.add_argument("--force", action="store_true",
                    help=f"run beyond the limits ({MAX_CELLS:,} cells, {MAX_WORKER_MEMORY >> 30} GiB per "
                         "worker); a sweep of the same configuration in DIR is still resumed")
    sw.add_argument("--restart", action="store_true",
                    help="discard the sweep DIR holds (first: its store, markers and figures are deleted "
                         "before the new sweep exists) and start over; needed for another configuration")
    sw.set_defaults(run=_cli)
