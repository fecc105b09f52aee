"""Maps of a sweep's result (``slopesim sweep-plot``).

Reads ``DIR/sweep.zarr`` (written by ``slopesim sweep``; an xarray Dataset with dimensions
(boom, stick, tool, pitch, roll[, joint]), coordinates in degrees) and draws heatmaps over
boom x stick:

- ``maps_pitch<P>_roll<R>.png``, one per pitch (and roll): one row per chosen tool angle, one
  column per variable that depends on the attitude (default ``tip_p95_cm`` and
  ``torque_p95_pct``; a variable with a ``joint`` dimension gets one column per joint);
- ``<variable>.png`` for each chosen variable that depends on the posture only (default
  ``trigger_deg``, one column per joint; cells where the trigger is not reached by 45 deg are
  grey).

Tool angles: ``tool_deg`` picks the nearest grid value of each (an angle outside the grid's
range is an error); by default every tool angle of the grid, or three spread over it (first,
middle, last) if it has more.  Rolls: every roll if the grid has at most three, else the roll
nearest 0 (``roll_deg`` to choose).  Every pitch is drawn.

Each variable's colour scale is the same in every figure (its range over all the slices
drawn), so figures of different pitches compare at a glance.  The paper's three postures are
marked where they fall in the plotted plane: on the panels of the grid's tool angle nearest to
the posture's, when (boom, stick) lies inside the plotted range.  ``midrange`` is the paper's
(35, -50, 10) deg; ``extended`` and ``tucked`` come from
:func:`slopesim.paper.postures.find_postures` on the sweep's parameters (about 2 s), read from
the Dataset's provenance attributes when recorded there, else the shipped E20 set (a note
says so).

Figures are drawn with matplotlib's object API (no pyplot; the caller's backend is left
alone) and written atomically.
"""

import json
import math
from pathlib import Path

import numpy as np

__all__ = ["DEFAULT_VARIABLES", "DIMS", "open_result", "select_slices", "sweep_figures",
           "plot_sweep", "add_parsers"]

#: Dimensions of every variable of a sweep (a variable may lack pitch and roll, and add joint).
DIMS = ("boom", "stick", "tool", "pitch", "roll")
#: What ``slopesim sweep-plot`` draws by default.
DEFAULT_VARIABLES = ("tip_p95_cm", "torque_p95_pct", "trigger_deg")
#: Default tool slices: every tool angle of the grid up to this many, else this many spread over it.
MAX_DEFAULT_TOOLS = 3
#: Default rolls: every roll of the grid up to this many, else the roll nearest 0.
MAX_DEFAULT_ROLLS = 3
_UNITS_BY_SUFFIX = (("_cm", "cm"), ("_pct", "%"), ("_deg", "deg"), ("_Nm", "N m"))
_MARKERS = {"midrange": "o", "extended": "s", "tucked": "^"}
_AXIS_LABELS = {"boom": "boom angle q1", "stick": "stick angle q2 (relative to boom)",
                "tool": "tool angle q3 (relative to stick)"}
_API_NAMES = {"tool_deg": "tool_deg", "roll_deg": "roll_deg", "variables": "variables", "out": "out",
              "dir": "ds_or_dir"}
_CLI_NAMES = {"tool_deg": "--tool-deg", "roll_deg": "--roll-deg", "variables": "--vars", "out": "--out",
              "dir": "DIR"}
_SNAP = 1e-6   # deg: an angle this close outside the grid's range still counts as inside


def _need_xarray():
    try:
        import xarray
        import zarr  # noqa: F401  (open_zarr needs it)
    except ImportError as exc:
        raise RuntimeError(f"sweep maps need xarray and zarr ({exc.name} is not installed: "
                           "pip install xarray zarr dask)") from None
    return xarray


# ----------------------------------------------------------------------------- reading
def open_result(path, _names=_API_NAMES):
    """The Dataset of ``path/sweep.zarr`` (a folder, or an fsspec URL of one), opened lazily."""
    xr = _need_xarray()
    text = str(path)
    if "://" in text:
        store = text.rstrip("/") + "/sweep.zarr"
        try:
            from .sweep import url_to_fs
        except ImportError:   # pragma: no cover - sweep.py ships with this module
            url_to_fs = None
        if url_to_fs is not None:
            url_to_fs(store, _names["dir"])    # ValueError naming DIR: unknown protocol, missing driver
    else:
        folder = Path(path)
        if not folder.exists():
            raise ValueError(f"{_names['dir']}: {text}: no such folder")
        if not folder.is_dir():
            raise ValueError(f"{_names['dir']}: {text}: not a folder (give the --out folder of 'slopesim sweep')")
        if not (folder / "sweep.zarr").is_dir():
            raise ValueError(f"{_names['dir']}: {text} has no sweep.zarr (write one with "
                             f"'slopesim sweep CONFIG.toml --out {text}')")
        store = str(folder / "sweep.zarr")
    try:
        import dask  # noqa: F401  (lazy, chunked reading)
        chunks = {}          # lazy, the store's own chunks
    except ImportError:
        chunks = None        # no dask: plain lazily indexed arrays
    try:
        return xr.open_zarr(store, chunks=chunks)
    except ImportError as exc:
        raise ValueError(f"{_names['dir']}: {store}: a package this store needs is not installed "
                         f"({exc})") from None
    except (OSError, KeyError, ValueError, TypeError) as exc:   # zarr's errors derive from these
        raise ValueError(f"{_names['dir']}: {store} is not a readable Zarr store of a sweep "
                         f"({type(exc).__name__}: {exc})") from None


def _check_layout(ds, variables, names):
    missing = [d for d in DIMS if d not in ds.dims]
    if missing:
        raise ValueError(f"{names['dir']}: not a sweep result: dimension(s) {', '.join(missing)} missing "
                         f"(a sweep has {', '.join(DIMS)}[, joint]; this has {', '.join(map(str, ds.dims))})")
    have = sorted(str(v) for v in ds.data_vars if {"boom", "stick", "tool"} <= set(ds[v].dims))
    for v in variables:
        if v not in ds.data_vars:
            raise ValueError(f"{names['variables']}: unknown variable {v!r} (this sweep has: {', '.join(have)})")
        dims = set(ds[v].dims)
        if not {"boom", "stick", "tool"} <= dims or not dims <= set(DIMS) | {"joint"} \
                or len(dims & {"pitch", "roll"}) == 1:
            raise ValueError(f"{names['variables']}: {v!r} has dimensions {tuple(ds[v].dims)}, not a map over "
                             f"boom x stick (mappable: {', '.join(have)})")
        if not np.issubdtype(ds[v].dtype, np.number):
            raise ValueError(f"{names['variables']}: {v!r} is not numeric ({ds[v].dtype})")


def _pick(values, requested, what, label):
    """Nearest grid value of each requested angle (in order, without repeats)."""
    vals = np.asarray(values, dtype=float)
    lo, hi = float(vals.min()), float(vals.max())
    out = []
    for r in np.atleast_1d(np.asarray(requested, dtype=float)):
        if not np.isfinite(r):
            raise ValueError(f"{label}: {what} angles must be finite numbers, got {r!r}")
        if r < lo - _SNAP or r > hi + _SNAP:
            grid = ", ".join(f"{v:g}" for v in vals) if vals.size <= 12 else f"{vals.size} values"
            raise ValueError(f"{label}: {r:g} deg is outside the sweep's {what} grid [{lo:g}, {hi:g}] deg "
                             f"({grid})")
        v = float(vals[np.argmin(np.abs(vals - r))])
        if v not in out:
            out.append(v)
    if not out:
        raise ValueError(f"{label}: give at least one {what} angle")
    return out


def select_slices(ds, tool_deg=None, roll_deg=None, _names=_API_NAMES):
    """The (tools, pitches, rolls) [deg] drawn: see the module docstring for the defaults."""
    tools = np.sort(np.asarray(ds["tool"].values, dtype=float))
    rolls = np.sort(np.asarray(ds["roll"].values, dtype=float))
    if tool_deg is None:
        if tools.size <= MAX_DEFAULT_TOOLS:
            tool_sel = tools.tolist()
        else:
            idx = np.unique(np.round(np.linspace(0, tools.size - 1, MAX_DEFAULT_TOOLS)).astype(int))
            tool_sel = tools[idx].tolist()
    else:
        tool_sel = _pick(tools, tool_deg, "tool", _names["tool_deg"])
    if roll_deg is None:
        roll_sel = rolls.tolist() if rolls.size <= MAX_DEFAULT_ROLLS else [float(rolls[np.argmin(np.abs(rolls))])]
    else:
        roll_sel = _pick(rolls, roll_deg, "roll", _names["roll_deg"])
    return tool_sel, np.sort(np.asarray(ds["pitch"].values, dtype=float)).tolist(), roll_sel


# ----------------------------------------------------------------------------- postures
def _attr_json(value):
    if isinstance(value, str):
        try:
            return json.loads(value)
        except ValueError:
            return None
    return value


def _recorded_parameters(attrs):
    """The parameters in a sweep's attributes (``parameters_json``: the ``ArmParams.as_dict`` form,
    as slopesim.sweep records them; or a provenance-style ``parameters``), or None."""
    for container in (attrs, _attr_json(attrs.get("provenance"))):
        if not isinstance(container, dict):
            continue
        p = _attr_json(container.get("parameters_json", container.get("parameters")))
        if isinstance(p, dict) and {"mass_kg", "length_m", "com_m", "inertia_kg_m2", "base_m", "g_m_s2",
                                    "limits_deg"} <= set(p):
            return p
    return None


def _params_from_record(p):
    from .params import ArmParams, SwingBody
    swing = {}
    if "inertia_axial_kg_m2" in p:   # recorded since the swing model (older sweeps: the defaults)
        b = p["swing_body"]
        transverse = tuple(map(float, p["inertia_transverse_kg_m2"]))
        swing = dict(inertia_axial=tuple(map(float, p["inertia_axial_kg_m2"])),
                     # recorded resolved; equal to the inertia it is the unset default
                     inertia_transverse=None if transverse == tuple(map(float, p["inertia_kg_m2"])) else transverse,
                     swing_body=SwingBody(float(b["mass_kg"]), float(b["com_x_m"]), float(b["com_z_m"]),
                                          float(b["inertia_zz_kg_m2"])))
    return ArmParams(**swing, mass=tuple(map(float, p["mass_kg"])), length=tuple(map(float, p["length_m"])),
                     com=tuple(map(float, p["com_m"])), inertia=tuple(map(float, p["inertia_kg_m2"])),
                     base=tuple(map(float, p["base_m"])), g=float(p["g_m_s2"]),
                     limits=tuple((math.radians(a), math.radians(b)) for a, b in p["limits_deg"]),
                     com_normal=tuple(map(float, p.get("com_normal_m", (0.0, 0.0, 0.0)))),
                     source=str(p.get("source", "sweep attributes")))


_POSTURE_CACHE = {}


def paper_postures(params=None, attrs=None, note=None):
    """{name: (boom, stick, tool) deg} of the paper's postures for these parameters.

    ``params``: an ArmParams or parameter file; default: the parameters recorded in ``attrs``
    (a sweep's attributes), else the shipped E20 set.  A posture the search does not find is
    left out (with a note).
    """
    from .model import ArmModel
    from .paper.postures import MIDRANGE_DEG, find_postures
    from .params import ArmParams, default_params, load_params
    say = note or (lambda msg: None)
    if params is None:
        rec = _recorded_parameters(attrs or {})
        if rec is not None:
            try:
                params = _params_from_record(rec)
            except (KeyError, TypeError, ValueError) as exc:
                say(f"the sweep's recorded parameters are unreadable ({exc}); postures from the shipped E20 set")
        else:
            say("the sweep records no parameters; 'extended' and 'tucked' found on the shipped E20 set")
    prm = params if isinstance(params, ArmParams) else (load_params(params) if params is not None
                                                        else default_params())
    key = (tuple(prm.vector()), tuple(prm.limits), prm.g)
    if key not in _POSTURE_CACHE:
        _POSTURE_CACHE[key] = find_postures(ArmModel(prm, backend="c"))
    found = _POSTURE_CACHE[key]
    out = {"midrange": tuple(MIDRANGE_DEG)}
    for name in ("extended", "tucked"):
        q = found.get(name, {}).get("q_deg")
        if q is None:
            say(f"posture {name!r}: not found on these parameters ({found[name]['rule']}); not marked")
        else:
            out[name] = tuple(float(v) for v in q)
    return out


# ----------------------------------------------------------------------------- drawing
def _units(da):
    u = da.attrs.get("units")
    if u:
        return str(u)
    for suffix, unit in _UNITS_BY_SUFFIX:
        if str(da.name).endswith(suffix):
            return unit
    return "-"


#: Short labels for panel titles and colour bars (the Dataset's long_name is a sentence).
SHORT_NAMES = {
    "tip_p95_cm": "sensing-point error p95", "tip_max_cm": "sensing-point error max",
    "torque_p95_pct": "gravity-torque error p95", "gravity_change_pct": "gravity-torque change from flat",
    "gravity_change_norm_pct": "||G|| change from flat", "gravity_torque_Nm": "gravity torque",
    "gravity_flat_Nm": "flat-ground gravity torque", "trigger_deg": "trigger pitch",
}


def _long_name(da):
    name = str(da.name)
    if name in SHORT_NAMES:
        return SHORT_NAMES[name]
    long = str(da.attrs.get("long_name") or "")
    return long if long and len(long) <= 40 else name


def _edges(v):
    """Cell edges around sorted centres (half-way between neighbours; a single value gets 1 deg)."""
    v = np.asarray(v, dtype=float)
    if v.size == 1:
        return np.array([v[0] - 0.5, v[0] + 0.5])
    mid = 0.5 * (v[1:] + v[:-1])
    return np.concatenate([[2 * v[0] - mid[0]], mid, [2 * v[-1] - mid[-1]]])


def _tag(x):
    return f"{x:g}".replace("-", "m").replace(".", "p")


def _columns(ds, variables):
    """[(variable, joint or None)] for the attitude maps and for the posture-only maps."""
    att, post = [], []
    for v in variables:
        target = att if "pitch" in ds[v].dims else post
        if "joint" in ds[v].dims:
            target.extend((v, str(j)) for j in ds[v]["joint"].values)
        else:
            target.append((v, None))
    return att, post


def _slice(da, tool, joint=None, pitch=None, roll=None):
    sel = {"tool": tool}
    if joint is not None:
        sel["joint"] = joint
    if pitch is not None:
        sel.update(pitch=pitch, roll=roll)
    return np.asarray(da.sel(sel).transpose("stick", "boom").values, dtype=float)


def _limits(ds, col, tools, pitches, rolls):
    v, joint = col
    da = ds[v].sel(tool=tools)
    if joint is not None:
        da = da.sel(joint=joint)
    if "pitch" in da.dims:
        da = da.sel(pitch=pitches, roll=rolls)
    vals = np.asarray(da.values, dtype=float)
    if not np.isfinite(vals).any():
        return 0.0, 1.0
    lo, hi = float(np.nanmin(vals)), float(np.nanmax(vals))
    return (lo - 0.5, hi + 0.5) if lo == hi else (lo, hi)


def _figure(ds, cols, tools, grid_tools, limits, postures, title, pitch=None, roll=None):
    from matplotlib.figure import Figure
    import matplotlib

    boom, stick = ds["boom"].values.astype(float), ds["stick"].values.astype(float)
    bx, sy = _edges(boom), _edges(stick)
    nrow, ncol = len(tools), len(cols)
    fig = Figure(figsize=(4.6 * ncol + 0.4, 3.7 * nrow + 0.9), layout="constrained")
    axes = fig.subplots(nrow, ncol, squeeze=False)
    any_nan = False
    for r, tool in enumerate(tools):
        for c, (v, joint) in enumerate(cols):
            ax = axes[r, c]
            data = _slice(ds[v], tool, joint, pitch, roll)
            any_nan |= bool(np.isnan(data).any())
            cmap = matplotlib.colormaps["viridis"].with_extremes(bad="0.8")
            mesh = ax.pcolormesh(bx, sy, np.ma.masked_invalid(data), cmap=cmap, shading="flat",
                                 vmin=limits[v, joint][0], vmax=limits[v, joint][1])
            mesh.set_gid(f"{v}|{joint or ''}|{tool:g}")
            what = _long_name(ds[v]) + (f" ({joint})" if joint else "")
            cb = fig.colorbar(mesh, ax=ax)
            cb.set_label(f"{what} [{_units(ds[v])}]")
            ax.set_title(f"{what}\ntool {tool:g} deg", fontsize=9)
            ax.set_xlabel(f"{_AXIS_LABELS['boom']} [deg]")
            ax.set_ylabel(f"{_AXIS_LABELS['stick']} [deg]")
            ax.set_xlim(bx[0], bx[-1])
            ax.set_ylim(sy[0], sy[-1])
            for name, (pb, ps, pt) in postures.items():
                nearest = float(grid_tools[np.argmin(np.abs(grid_tools - pt))])
                if nearest != tool or not (bx[0] <= pb <= bx[-1] and sy[0] <= ps <= sy[-1]):
                    continue
                # not clipped: a posture on the grid's edge (extended, tucked) stays visible
                ax.plot([pb], [ps], linestyle="none", marker=_MARKERS.get(name, "D"), markersize=9,
                        markerfacecolor="white", markeredgecolor="black", markeredgewidth=1.5,
                        label=f"{name} ({pb:g}, {ps:g}, {pt:g}) deg", gid=f"posture:{name}", clip_on=False,
                        zorder=5)
                right = pb > 0.5 * (bx[0] + bx[-1])
                ax.annotate(name, (pb, ps), xytext=(-7 if right else 7, 7), textcoords="offset points",
                            ha="right" if right else "left", fontsize=8, color="white", fontweight="bold",
                            bbox={"boxstyle": "round,pad=0.15", "fc": "black", "alpha": 0.55, "lw": 0},
                            zorder=6)
    notes = []
    if postures:
        notes.append("markers: " + "; ".join(f"{n} = ({b:g}, {s:g}, {t:g}) deg" for n, (b, s, t) in
                                             postures.items()) + ", on the panels of the nearest tool angle")
    if any_nan:
        notes.append("grey: no value" + (" (trigger not reached by 45 deg pitch)"
                                         if any(v == "trigger_deg" for v, _ in cols) else ""))
    import textwrap
    width = max(60, int(58 * ncol))
    fig.suptitle("\n".join(textwrap.fill(t, width) for t in [title, *notes]), fontsize=10)
    return fig


def sweep_figures(ds, tool_deg=None, roll_deg=None, variables=None, params=None, postures=True,
                  note=None, _names=_API_NAMES):
    """The sweep maps as ``[(file name, matplotlib Figure)]`` without writing anything.

    ``postures``: True (the paper's three, see :func:`paper_postures`), False (none) or a dict
    name -> (boom, stick, tool) deg.  The other arguments are those of :func:`plot_sweep`.
    """
    variables = list(DEFAULT_VARIABLES if variables is None else variables)
    if not variables:
        raise ValueError(f"{_names['variables']}: give at least one variable")
    _check_layout(ds, variables, _names)
    for d in ("boom", "stick"):   # pcolormesh cells need increasing centres
        if not np.all(np.diff(ds[d].values.astype(float)) > 0):
            ds = ds.sortby(d)
    tools, pitches, rolls = select_slices(ds, tool_deg, roll_deg, _names)
    if postures is True:
        marks = paper_postures(params, dict(ds.attrs), note)
    elif postures is False or postures is None:
        marks = {}
    else:
        marks = {str(k): tuple(float(x) for x in v) for k, v in dict(postures).items()}
    grid_tools = np.asarray(ds["tool"].values, dtype=float)
    attrs = dict(ds.attrs)
    # only what is drawn, read once (a Zarr store has one chunk per boom x stick block: reading it
    # slice by slice would read every chunk once per figure)
    sub = ds[variables]
    sel = {"tool": tools, **({"pitch": pitches, "roll": rolls} if "pitch" in sub.dims else {})}
    ds = sub.sel(sel).load()      # (posture-only variables alone have no pitch, roll)
    att, post = _columns(ds, variables)
    limits = {col: _limits(ds, col, tools, pitches, rolls) for col in att + post}
    say = note or (lambda msg: None)
    for v, joint in att:
        da = ds[v].sel(tool=tools, pitch=pitches, roll=rolls)
        if joint is not None:
            da = da.sel(joint=joint)
        n_nan = int(np.isnan(np.asarray(da.values, dtype=float)).sum())
        if n_nan:
            say(f"{v}{f' ({joint})' if joint else ''}: {n_nan} of {da.size} cells drawn have no value "
                f"(an unfinished sweep? rerun 'slopesim sweep' with the same command to complete it)")
    n, seed = attrs.get("n"), attrs.get("seed")
    mc = f"; Monte Carlo N = {n} per cell, seed {seed}" if n is not None and seed is not None else ""
    figs = []
    if att:
        for p in pitches:
            for r in rolls:
                title = f"sweep maps at pitch {p:g} deg, roll {r:g} deg (over boom x stick; rows: tool angle{mc})"
                figs.append((f"maps_pitch{_tag(p)}_roll{_tag(r)}.png",
                             _figure(ds, att, tools, grid_tools, limits, marks, title, p, r)))
    for v in dict.fromkeys(v for v, _ in post):
        cols = [c for c in post if c[0] == v]
        title = f"{_long_name(ds[v])} over boom x stick (posture only; rows: tool angle)"
        figs.append((f"{v}.png", _figure(ds, cols, tools, grid_tools, limits, marks, title)))
    return figs


def plot_sweep(ds_or_dir, out=None, tool_deg=None, roll_deg=None, variables=None, params=None,
               postures=True, note=None, _names=_API_NAMES):
    """Draw a sweep's maps into PNG files; returns their paths (list of Path).

    Parameters
    ----------
    ds_or_dir : xarray.Dataset or path
        The Dataset, or the ``--out`` folder of ``slopesim sweep`` (holding ``sweep.zarr``).
    out : path, optional
        Folder for the figures (created); default ``DIR/figures`` (required for a Dataset or a URL).
    tool_deg : sequence of float, optional
        Tool angles [deg]; each snaps to the nearest grid value.  Default: the grid's, at most 3.
    roll_deg : sequence of float, optional
        Rolls [deg], nearest grid values.  Default: every roll if at most 3, else the one nearest 0.
    variables : sequence of str, optional
        Variables to map (default :data:`DEFAULT_VARIABLES`).
    params : ArmParams or path, optional
        Parameters for finding the 'extended' and 'tucked' postures (default: the sweep's
        recorded parameters, else the shipped E20 set).
    postures : bool or dict
        Mark the paper's postures (default), none, or the given {name: (boom, stick, tool) deg}.
    note : callable(str), optional
        Receives notes (missing cells, where the postures' parameters came from).
    """
    from .results import atomic_write_json, check_result_folder, replace_folder
    if isinstance(ds_or_dir, (str, Path)):
        ds = open_result(ds_or_dir, _names)
        if out is None:
            if "://" in str(ds_or_dir):
                raise ValueError(f"{_names['out']}: give a local folder for the figures of {ds_or_dir}")
            out = Path(ds_or_dir) / "figures"
    else:
        ds = ds_or_dir
        if out is None:
            raise ValueError(f"{_names['out']}: give the folder for the figures (a Dataset has no folder)")
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        raise RuntimeError("sweep maps need matplotlib (a dependency of slopesim: pip install matplotlib)") from None
    out_path = Path(out).expanduser().resolve()
    legacy = (out_path.is_dir() and not (out_path / "provenance.json").exists() and any(out_path.iterdir())
              and all(f.is_file() and f.suffix == ".png" for f in out_path.iterdir()))
    # a figures folder of an older sweep-plot (PNG files only, no provenance) is replaced too
    out = out_path if legacy else check_result_folder(out, _names["out"], command="sweep-plot")
    figs = sweep_figures(ds, tool_deg, roll_deg, variables, params, postures, note, _names)
    names = [name for name, _ in figs]

    def write(folder):
        for name, fig in figs:
            fig.savefig(folder / name, format="png", dpi=110)
        atomic_write_json(folder / "provenance.json", _provenance(ds, ds_or_dir, names, tool_deg, roll_deg,
                                                                  variables, postures))

    replace_folder(out, write)      # the folder as a unit: figures of an earlier run do not linger
    return [out / name for name in names]


def _provenance(ds, source, names, tool_deg, roll_deg, variables, postures):
    from datetime import datetime, timezone

    from . import __version__
    attrs = dict(ds.attrs)
    return {"command": "sweep-plot", "slopesim_version": __version__,
            "created_utc": datetime.now(timezone.utc).isoformat(timespec="seconds"),
            "sweep": str(source) if isinstance(source, (str, Path)) else "<Dataset>",
            "sweep_config_sha256": attrs.get("config_sha256"), "sweep_created_utc": attrs.get("created_utc"),
            "sweep_slopesim_version": attrs.get("slopesim_version"),
            "options": {"tool_deg": None if tool_deg is None else [float(t) for t in tool_deg],
                        "roll_deg": None if roll_deg is None else [float(r) for r in roll_deg],
                        "variables": list(variables) if variables is not None else list(DEFAULT_VARIABLES),
                        "postures": postures if isinstance(postures, bool) else
                        {k: [float(x) for x in v] for k, v in dict(postures).items()}},
            "figures": names}


# ----------------------------------------------------------------------------- command line
def _angle_list(name):
    import argparse

    def parse(text):
        try:
            vals = [float(v) for v in text.split(",") if v.strip()]
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name}: expected comma-separated angles in degrees, got {text!r}")
        if not vals or not all(math.isfinite(v) for v in vals):
            raise argparse.ArgumentTypeError(f"{name}: expected finite comma-separated angles in degrees, "
                                             f"got {text!r}")
        return vals
    return parse


def _names_list(text):
    return [v.strip() for v in text.split(",") if v.strip()]


def _run(args):
    import sys

    def note(msg):
        print(f"sweep-plot: {msg}", file=sys.stderr, flush=True)

    paths = plot_sweep(args.dir, args.out, tool_deg=args.tool_deg, roll_deg=args.roll_deg,
                       variables=args.vars, params=args.params, postures=not args.no_postures, note=note,
                       _names=_CLI_NAMES)
    for p in paths:
        print(p)
    print(f"{len(paths)} figure(s) written to {paths[0].parent}/" if paths else "no figures", file=sys.stderr)


def add_parsers(sub):
    """Register this module's subcommands on the ``slopesim`` parser."""
    p = sub.add_parser(
        "sweep-plot", help="heatmaps of a sweep (tip p95, torque p95 per pitch; trigger angle) as PNG",
        description="Draw the maps of 'slopesim sweep --out DIR' over boom x stick: per pitch (and roll) "
                    "the tip p95 and torque p95 at chosen tool angles, and the trigger angle per joint; the "
                    "paper's three postures are marked. PNG files into --out (default DIR/figures/).")
    p.add_argument("dir", metavar="DIR", help="the --out folder of 'slopesim sweep' (holding sweep.zarr)")
    p.add_argument("--tool-deg", type=_angle_list("--tool-deg"), metavar="LIST",
                   help="tool angles [deg], comma-separated; each snaps to the nearest grid value "
                        f"(default: the grid's tool angles, at most {MAX_DEFAULT_TOOLS} spread over it)")
    p.add_argument("--roll-deg", type=_angle_list("--roll-deg"), metavar="LIST",
                   help=f"rolls [deg], nearest grid values (default: every roll if at most {MAX_DEFAULT_ROLLS}, "
                        "else the roll nearest 0)")
    p.add_argument("--vars", type=_names_list, metavar="LIST",
                   help=f"variables to map, comma-separated (default {','.join(DEFAULT_VARIABLES)}; also e.g. "
                        "tip_max_cm, gravity_change_norm_pct, gravity_change_pct)")
    p.add_argument("--out", metavar="FIGDIR", help="folder for the PNG files (default DIR/figures)")
    p.add_argument("--params", metavar="FILE",
                   help="parameters for finding the 'extended' and 'tucked' postures (default: the sweep's "
                        "recorded parameters, else the shipped E20 set)")
    p.add_argument("--no-postures", action="store_true", help="do not mark the paper's postures")
    p.set_defaults(run=_run)
