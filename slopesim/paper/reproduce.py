"""`slopesim reproduce`: compute paper Tables 3-7 and Figures 3-5, side by side with the paper.

Everything is computed from the shipped (or given) parameters; the paper's
printed values (shipped as ``slopesim/paper/paper_values.json``, or the file
given) are read only to print them next to ours.  All results are computed first and
then written into a staging folder that replaces ``--out`` as a unit
(:func:`slopesim.results.replace_folder`): an interrupted run leaves the previous
results whole and nothing half-written.
"""

import fnmatch
import itertools
import json
import math
from importlib import resources
import time
import timeit
from pathlib import Path

import numpy as np

from .. import __version__
from . import baseline
from ..model import ArmModel
from ..montecarlo import monte_carlo, p95_convergence
from ..params import load_params
from .postures import POSTURE_NAMES, find_postures, posture
from ..results import (atomic_write_bytes, atomic_write_csv, atomic_write_json, atomic_write_text,
                       check_result_folder, provenance, replace_folder)
from ..static import gravity_vs_pitch, identical_command_displacement, table3, torque_change
from .scenarios import SCENARIO_NAMES, run_scenarios
from ..trigger import trigger_vs_resolution

__all__ = ["reproduce", "compute", "side_by_side_markdown", "paper_values", "flat_values", "NOTES",
           "PAPER_VALUES_FILE"]

#: The paper's printed figures of Tables 3-7, shipped as package data (slopesim/paper/).
PAPER_VALUES_FILE = "paper_values.json"

MC_SEED = 42
Q_TABLE3_DEG = (35.0, -50.0, 10.0)
QD_TABLE3 = (0.10, -0.05, 0.02)
FIG3_PITCHES_DEG = np.linspace(0.0, 15.0, 61)

# One-line notes shown in tables.md where ours and the paper differ beyond rounding.
# Causes are worked out in docs/REPRODUCTION.md.
NOTES = {
    "table4.midrange_boom_gravity_torque_15deg_Nm":
        "paper Table 3 at the same posture implies 2009.0 - 322.66 = 1686.34; 1684.2 is inconsistent with it",
    "table4.midrange_boom_reduction_15deg_percent":
        "322.66 / 2009.0 = 16.06 %; the paper's 16.2 % follows from its inconsistent 1684.2",
    "table4.tucked_gravity_torque_change_percent":
        "posture found by search to meet 31.1 % and 3.65 cm to 0.5 % on a 31^3 grid",
    "table4.identical_command_tip_displacement_10deg_m":
        "chord 2 r sin(5 deg) about the swing origin; the paper's value implies r = 3.997 m, ours 4.016 m",
    "table4.mc_tip_p95_10deg_cm_range": "range of our three postures' tip p95",
    "table4.slope_aware_ctc_10deg_max_tip_error_cm":
        "ours is integrator noise (1e-8 cm); the paper's 4e-4 cm is not a perfect-model figure",
    "table4.trigger_10percent_deg.stick":
        "grid-resolution effect: the crossing tends to 2 asin(0.05) = 5.732 deg as the grid is refined",
    "table4.trigger_10percent_deg.tool":
        "grid-resolution effect: the crossing tends to 2 asin(0.05) = 5.732 deg as the grid is refined",
    "table5": "sampling noise at N = 1000 (unknowable RNG streams): the paper's value lies inside our "
              "bootstrap interval (docs/REPRODUCTION.md)",
    "table5_mc_10deg_N1000_seed42.midrange.torque_p95_pct":
        "unexplained: ours converges to 4.017 % [4.0166, 4.0171] at N = 1e9, outside the paper's own "
        "interval 4.06-4.44; other prior readings checked give 3.94-5.65 %, none 4.32",
    "table5_mc_10deg_N1000_seed42.midrange.torque_p95_ci_pct":
        "unexplained, with the mid-range torque p95 (converged 4.017 %)",
    "table5_*.torque_max_pct": "unexplained: all three paper maxima (7.0-8.0 %) exceed ours (6.2-6.4 %); "
                             "suggests wider priors than stated; not tuned",
    "table5_*.tip_max_cm": "unexplained: all three paper tip maxima exceed ours (by 0.2-0.6 cm); "
                           "maxima of 1000 samples are noisy, the tip p95s agree",
    "table5_*_ci_*": "an interval of a different sample (unknowable RNG streams): compare the ranges "
                     "(docs/REPRODUCTION.md)",
    "table6_ctc_10deg.nominal": "ours is integrator noise; the paper's nominal row is not at noise level",
    "table6_ctc_10deg": "unexplained: up to 6.5 % from the paper (joint error element-wise, plant m1, m2, m3 "
                        "+5 %); the readings that would explain it are ruled out in docs/REPRODUCTION.md",
    "table7_runtime_python_us": "different CPU and Python; only the ratio is comparable",
}


def paper_values(path=None):
    """The paper's printed values: the copy shipped with slopesim, or the JSON file ``path``.

    Returns
    -------
    (dict, str)
        The values (keys as in ``slopesim/paper/paper_values.json``: one per
        table, e.g. ``table5_mc_10deg_N1000_seed42``) and where they came from.

    Raises
    ------
    ValueError
        If ``path`` is given but missing, unreadable, not JSON, or not a JSON
        object with at least one ``table...`` key; the message names the file.
    """
    if path is None:
        text = resources.files(__package__).joinpath(PAPER_VALUES_FILE).read_text()
        return json.loads(text), f"slopesim {__version__}: slopesim/paper/{PAPER_VALUES_FILE}"
    p = Path(path)
    try:
        data = json.loads(p.read_text())
    except FileNotFoundError:
        raise ValueError(f"--paper-values: {p}: no such file") from None
    except (OSError, UnicodeDecodeError) as e:
        raise ValueError(f"--paper-values: {p}: cannot read it ({e})") from None
    except json.JSONDecodeError as e:
        raise ValueError(f"--paper-values: {p}: not valid JSON ({e})") from None
    shipped, _ = paper_values()
    if not isinstance(data, dict) or not any(k in shipped for k in data):
        raise ValueError(f"--paper-values: {p}: expected a JSON object with the keys of "
                         f"slopesim/paper/paper_values.json ({', '.join(k for k in shipped if not k.startswith('_'))})")
    for key, value in flat_values(data):
        top = key.split(".")[0]
        if top not in shipped:
            raise ValueError(f"--paper-values: {p}: unknown key {key!r}")
        ok = (isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)) or (
            isinstance(value, list) and value and all(isinstance(v, (int, float)) and not isinstance(v, bool)
                                                      and math.isfinite(v) for v in value))
        if not ok:
            raise ValueError(f"--paper-values: {p}: {key}: expected a finite number or a list of them, "
                             f"got {value!r}")
    return data, str(p)


class _Progress:
    def __init__(self, echo):
        self.echo, self.t0 = echo, time.perf_counter()

    def __call__(self, msg):
        if self.echo:
            self.echo(f"[{time.perf_counter() - self.t0:6.1f} s] {msg}")


def _median_us(fn, number, repeat=7):
    times = timeit.repeat(fn, number=number, repeat=repeat)
    return float(np.median(times) / number * 1e6)


def _runtime(arm_c, arm_ca, params, quick):
    """Table 7 in the paper's sense (plain Python, one state per call) beside our generated paths.

    ``c_from_python`` is :class:`slopesim.fast.FastArm` (the low-overhead path);
    ``armmodel_c`` and ``casadi`` are :class:`ArmModel` with its Python-side
    validation.  The full side-by-side benchmark is ``slopesim bench``.
    """
    from ..fast import FastArm
    rng = np.random.default_rng(0)
    qs = rng.uniform(params.limits_array[:, 0], params.limits_array[:, 1], (64, 3))
    qds = rng.uniform(-1, 1, (64, 3))
    pitches = rng.uniform(-0.3, 0.3, 64)
    cycle = itertools.cycle(range(len(qs)))  # vary the input every call

    xz = [(*arm_c.tool_point(q), q.sum()) for q in qs]
    number = 100 if quick else 300
    out = {"python_baseline": {
        "gravity_only": _median_us(
            lambda: baseline.gravity_update(qs[(i := next(cycle))], pitches[i], 0.0, params), number),
        "full_D_h_G": _median_us(
            lambda: baseline.full_terms(qs[(i := next(cycle))], qds[i], pitches[i], 0.0, params), number),
        "closed_form_ik": _median_us(lambda: baseline.closed_form_ik(*xz[next(cycle)], params), number),
    }}
    for name, arm in (("casadi", arm_ca), ("armmodel_c", arm_c)):
        out[name] = {
            "gravity_only": _median_us(
                lambda: arm.gravity_torque(qs[(i := next(cycle))], arm.gravity_vector(pitches[i])), number),
            "full_D_h_G": _median_us(
                lambda: arm.all_terms(qs[(i := next(cycle))], qds[i], arm.gravity_vector(pitches[i])), number),
        }
    fast = FastArm(params)
    g_s = [arm_c.gravity_vector(a) for a in pitches]
    n_fast = 100 * number
    out["c_from_python"] = {
        "gravity_only": _median_us(
            lambda: fast.gravity_update(qs[(i := next(cycle))], pitches[i], 0.0), n_fast),
        "full_D_h_G": _median_us(
            lambda: fast.all_terms(qs[(i := next(cycle))], qds[i], g_s[i]), n_fast),
        "closed_form_ik": _median_us(lambda: fast.inverse_kinematics(*xz[next(cycle)]), n_fast),
    }
    for v in out.values():
        v["gravity_over_full_ratio"] = v["gravity_only"] / v["full_D_h_G"]
    return out


def _ctc_row(m):
    return {"joint_deg": [m["joint_err_elementwise_max_deg"], m["joint_err_elementwise_rms_deg"]],
            "tip_cm": [m["tip_err_max_cm"], m["tip_err_rms_cm"]],
            "orientation_deg": [m["orientation_err_max_deg"], m["orientation_err_rms_deg"]]}


def compute(params=None, quick=False, progress=print, backend="c"):
    """Compute every result; returns (tables, curves) without writing anything."""
    say = _Progress(progress)
    prm = load_params(params) if not hasattr(params, "vector") else params
    arm = ArmModel(prm, backend=backend)
    arm_ca = ArmModel(prm, backend="reference")
    q3 = np.radians(Q_TABLE3_DEG)
    tables, extra, curves = {}, {}, {}

    say("Table 3: D, h, G differences vs pitch at q = (35, -50, 10) deg")
    t3 = table3(arm, q3, QD_TABLE3)
    tables["table3_gravity_torque_diff_Nm"] = {f"{a:g}": r["gravity_diff"] for a, r in t3.items()}
    extra["table3_inertia_and_coriolis_diff"] = {f"{a:g}": [r["inertia_diff"], r["coriolis_diff"]] for a, r in t3.items()}

    say("postures: searching the joint-limit grid for 'extended' and 'tucked'")
    found = find_postures(arm)  # same grid in --quick: the postures must not depend on it
    extra["postures"] = found
    qs = {name: posture(name, found) for name in POSTURE_NAMES}

    say("Table 4 / Figure 3: static gravity torque vs pitch")
    for name, q in qs.items():
        curves[f"fig3_{name}"] = gravity_vs_pitch(arm, q, FIG3_PITCHES_DEG)
    mid15 = torque_change(arm, q3, 15.0)
    tuck15 = torque_change(arm, qs["tucked"], 15.0)
    disp = identical_command_displacement(arm, q3, 10.0)
    extra["identical_command_displacement"] = {
        "swing_origin": disp, "boom_pivot": identical_command_displacement(arm, q3, 10.0, "boom_pivot")}
    extra["tucked_change_15deg"] = {"boom_pct": tuck15["boom_pct"], "norm_pct": tuck15["norm_pct"]}
    extra["midrange_change_15deg"] = {"boom_pct": mid15["boom_pct"], "norm_pct": mid15["norm_pct"]}

    say("trigger: rho_i(alpha) = 0.10 by Brent's method, and its grid-resolution dependence")
    res = (5, 9, 17, 33) if quick else (5, 9, 17, 33, 65)
    trig_res = trigger_vs_resolution(arm, res)
    trig = trig_res[33]
    extra["trigger_vs_grid_points_per_joint"] = {str(k): v for k, v in trig_res.items()}

    say("Monte Carlo (Table 5, Figure 4): N = 1000, seed 42, 10 deg pitch")
    t5, mc_tip = {}, {}
    for name, q in qs.items():
        r = monte_carlo(arm, q, n=1000, seed=MC_SEED, pitch_deg=10.0)
        s = r["summary"]
        t5[name] = {"torque_p95_pct": s["torque_pct"]["p95"], "torque_p95_ci_pct": list(s["torque_pct"]["ci"]),
                    "torque_max_pct": s["torque_pct"]["max"], "tip_p95_cm": s["tip_cm"]["p95"],
                    "tip_p95_ci_cm": list(s["tip_cm"]["ci"]), "tip_max_cm": s["tip_cm"]["max"]}
        mc_tip[name] = r["metrics"]["tip_cm"]
        extra.setdefault("mc_all_metrics", {})[name] = {k: {"p95": v["p95"], "ci": list(v["ci"]), "max": v["max"]}
                                                         for k, v in s.items()}
    tables["table5_mc_10deg_N1000_seed42"] = t5
    curves["fig4"] = mc_tip
    say("Monte Carlo convergence: p95 at N = 1e3, 1e4" + ("" if quick else ", 1e5"))
    ns = (1000, 10000) if quick else (1000, 10000, 100000)
    conv = {}
    for name, q in qs.items():
        c = p95_convergence(arm, q, ns=ns, seed=MC_SEED, n_boot=500 if quick else 2000)
        conv[name] = c
    extra["mc_p95_convergence"] = conv

    say("computed-torque tracking (Table 6, Figure 5): 5 scenarios, RK45 rtol 1e-8")
    runs = run_scenarios(arm)
    t6 = {k: _ctc_row(runs[k].metrics) for k in SCENARIO_NAMES if k != "flat_ground"}
    tables["table6_ctc_10deg"] = t6
    extra["ctc_all_metrics"] = {k: v.metrics for k, v in runs.items()}
    curves["fig5"] = {k: (runs[k].t, runs[k].errors["tip"]) for k in ("flat_ground", "nominal")}

    tables["table4"] = {
        "midrange_boom_gravity_torque_0deg_Nm": float(mid15["G_level"][0]),
        "midrange_boom_gravity_torque_15deg_Nm": float(mid15["G_pitched"][0]),
        "midrange_boom_reduction_15deg_percent": float(mid15["boom_pct"]),
        "tucked_gravity_torque_change_percent": float(tuck15["boom_pct"]),
        "identical_command_tip_displacement_10deg_m": disp["displacement_m"],
        "mc_tip_p95_10deg_cm_range": [min(v["tip_p95_cm"] for v in t5.values()),
                                      max(v["tip_p95_cm"] for v in t5.values())],
        "flat_ground_ctc_10deg_max_tip_error_cm": runs["flat_ground"].metrics["tip_err_max_cm"],
        "slope_aware_ctc_10deg_max_tip_error_cm": runs["nominal"].metrics["tip_err_max_cm"],
        "trigger_10percent_deg": trig,
    }

    say("runtime (Table 7): plain Python vs generated code, one state per call, medians")
    rt = _runtime(arm, arm_ca, prm, quick)
    tables["table7_runtime_python_us"] = {k: rt["python_baseline"][k]
                                          for k in ("gravity_only", "full_D_h_G", "closed_form_ik")}
    extra["runtime_us"] = rt
    tables["extra"] = extra
    say("done computing")
    order = ["table3_gravity_torque_diff_Nm", "table4", "table5_mc_10deg_N1000_seed42",
             "table6_ctc_10deg", "table7_runtime_python_us", "extra"]
    return {k: tables[k] for k in order}, curves, prm


# ------------------------------------------------------------------------------ output
def flat_values(d, prefix=""):
    """(dotted key, value) of every leaf of nested tables, skipping '_' keys (comments): the
    row keys of tables.md, e.g. ``table4.trigger_10percent_deg.boom``."""
    for k, v in d.items():
        if k.startswith("_"):
            continue
        key = f"{prefix}.{k}" if prefix else k
        if isinstance(v, dict):
            yield from flat_values(v, key)
        else:
            yield key, v


def _decimals(x):
    s = repr(float(x))
    return len(s.split(".")[1]) if "." in s and "e" not in s else 6


def _note_for(key):
    """The most specific note: NOTES keys are key prefixes or fnmatch patterns."""
    best = ""
    for k in NOTES:
        if (key.startswith(k) or fnmatch.fnmatchcase(key, k)) and len(k) > len(best):
            best = k
    return NOTES.get(best, "")


def side_by_side_markdown(tables, paper, paper_path):
    lines = ["# slopesim reproduction: ours | paper | difference", "",
             f"Paper values: `{paper_path}`. Causes of every difference: docs/REPRODUCTION.md.", "",
             "| quantity | ours | paper | ours - paper | note |", "|---|---|---|---|---|"]
    ours = dict(flat_values({k: v for k, v in tables.items() if k != "extra"}))
    theirs = dict(flat_values(paper)) if paper else {}
    for key, val in ours.items():
        pv = theirs.get(key)
        vals = val if isinstance(val, list) else [val]
        pvs = (pv if isinstance(pv, list) else [pv]) if pv is not None else [None] * len(vals)
        for j, (v, p) in enumerate(zip(vals, pvs)):
            label = key + (f"[{j}]" if len(vals) > 1 else "")
            if p is None:
                lines.append(f"| {label} | {v:.6g} | – | – | not in the paper |")
                continue
            dec = max(_decimals(p), 2 if key.startswith("table3") else 0)
            rounded = round(v, dec)
            diff = rounded - p
            note = "" if abs(diff) < 0.5 * 10 ** (-dec) else _note_for(key)
            lines.append(f"| {label} | {v:.{dec}f} | {p:.{dec}f} | {diff:+.{dec}f} | {note} |")
    return "\n".join(lines) + "\n"


def _figures(curves):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    written = {}
    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    for name in POSTURE_NAMES:
        G = curves[f"fig3_{name}"]
        for i, ax in enumerate(axes):
            ax.plot(FIG3_PITCHES_DEG, G[:, i], label=name)
    for ax, joint in zip(axes, ("boom", "stick", "tool")):
        ax.set_xlabel("chassis pitch α [deg]")
        ax.set_ylabel(f"{joint} gravity torque G [N m]")
        ax.set_title(joint)
        ax.grid(alpha=0.3)
    axes[0].legend()
    fig.suptitle("Figure 3 (ours): gravity torque vs static pitch, representative postures")
    fig.tight_layout()
    written["fig3_gravity_vs_pitch.png"] = _png(fig)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for name in POSTURE_NAMES:
        x = curves["fig4"][name]
        ax.hist(x, bins=40, histtype="step", linewidth=1.5,
                label=f"{name} (p95 {np.percentile(x, 95):.2f} cm)")
    ax.set_xlabel("sensing-point position error [cm]")
    ax.set_ylabel("samples (of 1000)")
    ax.set_title("Figure 4 (ours): Monte Carlo tip error at 10° pitch, N = 1000, seed 42")
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    written["fig4_mc_tip_error.png"] = _png(fig)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for name, label in (("flat_ground", "flat-ground internal model"), ("nominal", "slope-aware internal model")):
        t, tip = curves["fig5"][name]
        ax.semilogy(t, np.maximum(tip * 100.0, 1e-12), label=label)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("tip error [cm]")
    ax.set_title("Figure 5 (ours): computed-torque tracking on a 10° slope")
    ax.legend()
    ax.grid(alpha=0.3, which="both")
    fig.tight_layout()
    written["fig5_ctc_tip_error.png"] = _png(fig)
    plt.close(fig)
    return written


def _png(fig):
    import io
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110)
    return buf.getvalue()


def reproduce(out="results", params=None, quick=False, progress=print, paper_values_file=None):
    """Compute everything, then write tables.json, tables.md, CSVs, figures and provenance.json."""
    prm = load_params(params)  # validated before anything is created
    paper, paper_path = paper_values(paper_values_file)
    try:   # the figures need it: fail now, not after the computation
        import matplotlib  # noqa: F401
    except ImportError:
        raise RuntimeError("slopesim reproduce needs matplotlib for the figures "
                           "(a dependency of slopesim: pip install matplotlib)") from None
    outdir = check_result_folder(out, command="reproduce")
    t0 = time.perf_counter()
    tables, curves, prm = compute(prm, quick=quick, progress=progress)
    figures = _figures(curves)
    prov = provenance(prm, {"monte_carlo": MC_SEED, "bootstrap": f"default_rng([{MC_SEED}, 1])"},
                      {"command": "reproduce", "quick": quick, "paper_values": paper_path,
                       "compute_seconds": time.perf_counter() - t0})
    tables_json = {"_provenance": prov, **tables}
    md = side_by_side_markdown(tables, paper, paper_path)

    def write(d):
        atomic_write_json(d / "tables.json", tables_json)
        atomic_write_text(d / "tables.md", md)
        rows = []
        for name in POSTURE_NAMES:
            G = curves[f"fig3_{name}"]
            rows += [(name, float(a), *map(float, g)) for a, g in zip(FIG3_PITCHES_DEG, G)]
        atomic_write_csv(d / "fig3_gravity_vs_pitch.csv", ["posture", "pitch_deg", "G1_Nm", "G2_Nm", "G3_Nm"],
                         rows)
        atomic_write_csv(d / "fig4_mc_tip_error.csv", ["sample", *POSTURE_NAMES],
                         [(i, *(float(curves["fig4"][n][i]) for n in POSTURE_NAMES)) for i in range(1000)])
        t, flat = curves["fig5"]["flat_ground"]
        _, nom = curves["fig5"]["nominal"]
        atomic_write_csv(d / "fig5_ctc_tip_error.csv", ["t_s", "tip_err_flat_ground_m", "tip_err_slope_aware_m"],
                         [(float(a), float(b), float(c)) for a, b, c in zip(t, flat, nom)])
        for name, data in figures.items():
            atomic_write_bytes(d / name, data)
        atomic_write_json(d / "provenance.json", prov)   # the marker of a result folder: last

    replace_folder(outdir, write)
    return tables_json, md
