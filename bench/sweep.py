"""Sweep benchmark: cell throughput of ``slopesim sweep`` with 1 and 2 workers, memory per worker,
per-sample cost and the projected wall time of the full-workspace sweep (``make bench``).

Uses only public names of the installed slopesim package (``slopesim.sweep.load_config`` and
``run_sweep``).  See docs/SWEEPS.md ("Benchmark") for a full run and how to read it.

Method
------
- One representative sweep (:data:`BENCH_GRID`: boom x stick x tool across the joint limits,
  the full sweep's 7 pitches and 5 rolls, n = 10^4 Monte Carlo samples per cell) is run with
  ``workers=1`` (in-process, no cluster) and ``workers=2`` (a LocalCluster), each run in a fresh
  subprocess writing a fresh output folder (nothing reused).
- Runs are paired and interleaved (ABBA: 1, 2, 2, 1, 1, 2, ...) so drift of a shared machine
  hits both alike; each round gives one 2-worker / 1-worker ratio measured side by side.  The
  table gives medians over rounds (>= 3).
- Throughput is cells (and samples) per second of the sweep's own compute time
  (``summary["compute_seconds"]`` of ``run_sweep``, from the first task submitted; the wall time around the call, including cluster
  start-up, is reported too).
- Memory per worker: the peak resident set (Linux ``VmHWM``) of every worker process, sampled
  every 0.2 s from the run's process tree; with 1 worker the run's own process is the worker.
- Per-sample cost: 1-worker seconds / (cells x n).  A second, small-n run (n = 10^3, same grid,
  1 worker, once per round) separates the fixed cost per cell from the cost per sample:
  t_cell(n) = a + b n, so the projection to n = 10^5 is also given without the amortised
  per-cell cost.
- Projection of the issue's full sweep (31^3 postures x 7 pitches x 5 rolls x 10^5 samples):
  T_1 = total samples x per-sample cost; on this machine with 2 workers T_1 / speed-up(2);
  on 100 workers T_1 / (100 x efficiency), the efficiency being the measured 2-worker one
  (speed-up / 2), each worker as fast as one here, scheduler and storage not limiting.
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

__all__ = ["BENCH_GRID", "FULL_SWEEP", "run_bench", "format_table", "main"]

#: The benchmark's sweep: postures across the joint limits (E20: boom -20..60, stick -100..50,
#: tool -120..60 deg), the full sweep's attitudes.
BENCH_GRID = {
    "boom_deg": {"start": -15.0, "stop": 55.0, "num": 7},
    "stick_deg": {"start": -95.0, "stop": 45.0, "num": 7},
    "tool_deg": {"start": -110.0, "stop": 50.0, "num": 6},
    "pitch_deg": [0.0, 5.0, 10.0, 15.0, 20.0, 25.0, 30.0],
    "roll_deg": [-10.0, -5.0, 0.0, 5.0, 10.0],
}
#: The small-n run's grid (the per-cell fixed cost): BENCH_GRID at one tool angle.
SMALL_GRID = {**BENCH_GRID, "tool_deg": [10.0]}
BENCH_N = 10_000
SMALL_N = 1_000
#: --quick: a smoke run of a few seconds (tests); its numbers mean nothing.
QUICK_GRID = {"boom_deg": [0.0, 35.0], "stick_deg": [-50.0], "tool_deg": [10.0], "pitch_deg": [0.0, 10.0],
              "roll_deg": [0.0]}
QUICK_N = 1_000
QUICK_SMALL_GRID = QUICK_GRID
#: The issue's full-workspace sweep.
FULL_SWEEP = {"postures": 31 ** 3, "pitches": 7, "rolls": 5, "n": 10 ** 5}
SEED = 42
_SAMPLE_S = 0.2


# ----------------------------------------------------------------------------- helpers
def _toml_value(v):
    if isinstance(v, dict):
        return "{" + ", ".join(f"{k} = {_toml_value(x)}" for k, x in v.items()) + "}"
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    if isinstance(v, bool):
        return "true" if v else "false"
    return repr(v) if isinstance(v, (int, float)) else json.dumps(v)


def config_text(grid, n, seed=SEED):
    lines = ["[grid]"] + [f"{k} = {_toml_value(v)}" for k, v in grid.items()]
    lines += ["", "[monte_carlo]", f"n = {n}", f"seed = {seed}", ""]
    return "\n".join(lines)


def _grid_size(grid):
    size = 1
    for v in grid.values():
        size *= int(v["num"]) if isinstance(v, dict) else len(v)
    return size


def _sweep_available():
    """None if slopesim.sweep offers load_config and run_sweep, else the reason it does not."""
    try:
        import slopesim.sweep as sw
    except Exception as exc:   # ImportError, or a missing dependency failing at import
        return f"slopesim.sweep is not importable ({type(exc).__name__}: {exc})"
    missing = [n for n in ("load_config", "run_sweep") if not callable(getattr(sw, n, None))]
    if missing:
        return f"slopesim.sweep has no {' or '.join(missing)} (not implemented in this version)"
    return None


def _vm_hwm_bytes(pid):
    """Peak resident set of a process (Linux /proc VmHWM), or None."""
    try:
        with open(f"/proc/{pid}/status") as fh:
            for line in fh:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        return None
    return None


class _TreeMemory:
    """Samples the peak RSS of this process's worker descendants (multiprocessing spawn children)."""

    def __init__(self):
        self.peaks, self._stop = {}, threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    def _run(self):
        try:
            import psutil
        except ImportError:
            return
        me = psutil.Process()
        while not self._stop.is_set():
            try:
                kids = me.children(recursive=True)
            except psutil.Error:
                kids = []
            for k in kids:
                try:
                    cmd = " ".join(k.cmdline())
                except psutil.Error:
                    continue
                if "spawn_main" not in cmd and "forkserver" not in cmd:
                    continue
                if "resource_tracker" in cmd:
                    continue
                hwm = _vm_hwm_bytes(k.pid)
                if hwm is None:
                    try:
                        hwm = k.memory_info().rss
                    except psutil.Error:
                        continue
                self.peaks[k.pid] = max(self.peaks.get(k.pid, 0), hwm)
            self._stop.wait(_SAMPLE_S)

    def __enter__(self):
        self._thread.start()
        return self

    def __exit__(self, *exc):
        self._stop.set()
        self._thread.join()
        return False


# ----------------------------------------------------------------------------- one run (subprocess)
def _child(spec):
    """Run one sweep in this process; print one JSON line with the timings and memory."""
    from slopesim.sweep import load_config, run_sweep
    with tempfile.TemporaryDirectory(prefix="slopesim-bench-sweep-") as tmp:
        cfg_path = Path(tmp) / "sweep.toml"
        cfg_path.write_text(spec["config"])
        cfg = load_config(cfg_path)
        out = Path(tmp) / "out"
        marks = []

        def progress(done, total, info):
            marks.append((time.perf_counter(), int(info.get("cells_done", 0)), int(info.get("computed", 0))))

        import resource

        def cpu_now():
            return sum(getattr(resource.getrusage(who), f) for who in (resource.RUSAGE_SELF, resource.RUSAGE_CHILDREN)
                       for f in ("ru_utime", "ru_stime"))

        cpu0 = cpu_now()
        with _TreeMemory() as mem:
            t0 = time.perf_counter()
            summary = run_sweep(cfg, str(out), workers=spec["workers"], force=True, progress=progress)
            wall = time.perf_counter() - t0
        cpu = cpu_now() - cpu0    # this process and its reaped children (the cluster's workers)
        self_peak = _vm_hwm_bytes(os.getpid())
        if self_peak is None:
            self_peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
    workers = sorted(mem.peaks.values(), reverse=True)
    print(json.dumps({"wall_s": wall, "cpu_s": cpu, "load_before": spec.get("load_before"),
                      "summary": _jsonable(summary), "process_peak_rss_bytes": self_peak,
                      "worker_peak_rss_bytes": workers, "steady": _steady(marks, spec["workers"]),
                      "chunk_marks": [(t - t0, c) for t, c, _ in marks]}))


def _steady(marks, workers):
    """Cells per second after every worker finished its first chunk, to the last chunk
    (excludes the one-time cluster start-up and worker warm-up), or None with too few chunks."""
    done = [(t, c) for t, c, k in marks if k >= workers]
    if len(done) < 2 or done[-1][0] <= done[0][0]:
        return None
    (t_a, c_a), (t_b, c_b) = done[0], done[-1]
    return {"cells": c_b - c_a, "seconds": t_b - t_a, "cells_per_s": (c_b - c_a) / (t_b - t_a)}


def _jsonable(o):
    if isinstance(o, dict):
        return {str(k): _jsonable(v) for k, v in o.items()}
    if isinstance(o, (list, tuple)):
        return [_jsonable(v) for v in o]
    if isinstance(o, (str, int, float, bool)) or o is None:
        return o
    try:
        return float(o)
    except (TypeError, ValueError):
        return str(o)


def _one_run(grid, n, workers, timeout_s):
    spec = {"config": config_text(grid, n), "workers": workers, "load_before": os.getloadavg()[0]}
    cmd = [sys.executable, str(Path(__file__).resolve()), "--_child", json.dumps(spec)]
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout_s)
    except subprocess.TimeoutExpired:
        raise RuntimeError(f"a {workers}-worker sweep run took longer than {timeout_s:g} s") from None
    if proc.returncode != 0:
        tail = (proc.stderr.strip().splitlines() or ["(no output)"])[-1]
        raise RuntimeError(f"the {workers}-worker sweep run failed (exit {proc.returncode}): {tail}")
    rec = json.loads(proc.stdout.strip().splitlines()[-1])
    s = rec["summary"]
    cells = _grid_size(grid)
    if s.get("cells") not in (None, cells):
        raise RuntimeError(f"the sweep computed {s['cells']} cells, the benchmark grid has {cells}")
    reused = s.get("chunks_reused")
    if reused:
        raise RuntimeError(f"the sweep reused {reused} chunks of a fresh output folder")
    sweep_s = next((float(s[k]) for k in ("compute_seconds", "seconds")
                    if isinstance(s.get(k), (int, float)) and s[k] > 0), rec["wall_s"])
    workers_rss = rec["worker_peak_rss_bytes"] if workers > 1 else [rec["process_peak_rss_bytes"]]
    steady = rec["steady"]["cells_per_s"] if rec.get("steady") else cells / sweep_s
    return {"workers": workers, "n": n, "cells": cells, "samples": cells * n, "wall_s": rec["wall_s"],
            "sweep_s": sweep_s, "cells_per_s": cells / sweep_s, "samples_per_s": cells * n / sweep_s,
            "steady_cells_per_s": steady, "steady_window": rec.get("steady"),
            "worker_peak_rss_bytes": workers_rss, "process_peak_rss_bytes": rec["process_peak_rss_bytes"],
            "cpu_s": rec.get("cpu_s"), "load_before": rec.get("load_before"),
            "summary": s, "chunk_marks": rec.get("chunk_marks")}


# ----------------------------------------------------------------------------- the benchmark
def run_bench(rounds=3, quick=False, progress=None, timeout_s=900.0):
    """Run the benchmark; returns the result dict (runs, medians, ratio, memory, projection)."""
    say = progress or (lambda msg: None)
    grid, n, small_grid = (QUICK_GRID, QUICK_N, QUICK_SMALL_GRID) if quick else (BENCH_GRID, BENCH_N, SMALL_GRID)
    small_n = max(1, n // 10)
    cells = _grid_size(grid)
    runs = []
    for r in range(rounds):
        order = (1, 2) if r % 2 == 0 else (2, 1)          # ABBA pairs
        for w in order:
            say(f"round {r + 1}/{rounds}: {w} worker(s), {cells} cells x {n} samples")
            runs.append({"round": r, **_one_run(grid, n, w, timeout_s)})
        say(f"round {r + 1}/{rounds}: 1 worker, n = {small_n} (per-cell fixed cost)")
        runs.append({"round": r, "small_n": True, **_one_run(small_grid, small_n, 1, timeout_s)})
    return summarise(runs, grid, n, small_grid, small_n, rounds, quick)


def _med(xs):
    return statistics.median(xs) if xs else None


def summarise(runs, grid, n, small_grid, small_n, rounds, quick):
    from slopesim import default_params
    from slopesim.results import provenance
    main = [r for r in runs if not r.get("small_n")]
    by_w = {w: [r for r in main if r["workers"] == w] for w in (1, 2)}
    small = [r for r in runs if r.get("small_n")]
    med = {w: {k: _med([r[k] for r in rs]) for k in ("sweep_s", "wall_s", "cells_per_s", "samples_per_s",
                                                         "steady_cells_per_s")}
           for w, rs in by_w.items()}
    for w, rs in by_w.items():
        cpu = [r["cpu_s"] / r["wall_s"] for r in rs if r.get("cpu_s") is not None]
        med[w]["cpu_per_wall"] = _med(cpu)
    ratios = []
    for r in range(rounds):
        one = [x for x in by_w[1] if x["round"] == r]
        two = [x for x in by_w[2] if x["round"] == r]
        if one and two:
            ratios.append({"steady": two[0]["steady_cells_per_s"] / one[0]["steady_cells_per_s"],
                           "throughput": two[0]["cells_per_s"] / one[0]["cells_per_s"],
                           "wall": one[0]["wall_s"] / two[0]["wall_s"]})
    speedup = _med([x["steady"] for x in ratios])
    cells = _grid_size(grid)
    # cost model t_cell(n) = a + b n from the n and small_n 1-worker runs (medians)
    t_big = med[1]["sweep_s"] / cells
    t_small = _med([r["sweep_s"] / r["cells"] for r in small])
    b = (t_big - t_small) / (n - small_n)
    a = t_big - b * n
    per_sample = t_big / n
    full_cells = FULL_SWEEP["postures"] * FULL_SWEEP["pitches"] * FULL_SWEEP["rolls"]
    full_samples = full_cells * FULL_SWEEP["n"]
    t1 = full_samples * per_sample
    t1_model = full_cells * (max(a, 0.0) + b * FULL_SWEEP["n"]) if b > 0 else None
    eff = speedup / 2.0
    mem_workers = [m for r in by_w[2] for m in r["worker_peak_rss_bytes"]]
    mem_one = [m for r in by_w[1] for m in r["worker_peak_rss_bytes"]]
    loads = [r["load_before"] for r in runs if r.get("load_before") is not None]
    result = {
        "load_average_before_runs": {"median": _med(loads), "max": max(loads) if loads else None},
        "benchmark": {"grid": grid, "cells": cells, "n": n, "small_grid": small_grid,
                      "small_cells": _grid_size(small_grid), "small_n": small_n, "rounds": rounds,
                      "quick": quick, "seed": SEED, "order": "ABBA pairs per round, each run a fresh subprocess "
                                                             "and a fresh output folder",
                      "cpu_count": os.cpu_count()},
        "runs": runs,
        "medians": {str(w): v for w, v in med.items()},
        "ratios_per_round": ratios,
        "speedup_2_over_1": speedup,
        "speedup_2_over_1_compute": _med([x["throughput"] for x in ratios]),
        "speedup_2_over_1_wall": _med([x["wall"] for x in ratios]),
        "memory": {"worker_peak_rss_mb_2_workers": _med(mem_workers) / 1e6 if mem_workers else None,
                   "worker_peak_rss_mb_2_workers_max": max(mem_workers) / 1e6 if mem_workers else None,
                   "process_peak_rss_mb_1_worker": _med(mem_one) / 1e6 if mem_one else None,
                   "client_peak_rss_mb_2_workers": _med([r["process_peak_rss_bytes"] for r in by_w[2]]) / 1e6},
        "cost": {"per_sample_ns": per_sample * 1e9, "per_cell_ms_at_n": t_big * 1e3,
                 "per_cell_fixed_ms": a * 1e3, "per_sample_marginal_ns": b * 1e9},
        "projection": {
            "full_sweep": {**FULL_SWEEP, "cells": full_cells, "samples": full_samples},
            "one_worker_s": t1,
            "this_machine_2_workers_s": t1 / speedup if speedup else None,
            "workers_100_s": t1 / (100 * eff) if eff else None,
            "efficiency_assumed": eff,
            "cost_model_one_worker_s": t1_model,
            "cost_model_this_machine_2_workers_s": t1_model / speedup if t1_model and speedup else None,
            "cost_model_workers_100_s": t1_model / (100 * eff) if t1_model and eff else None,
        },
    }
    import slopesim
    result["provenance"] = provenance(default_params(), {"sweep": SEED},
                                      {"slopesim_native": slopesim.native_build_info(),
                                       "versions_sweep": _versions()})
    return result


def _versions():
    out = {}
    for mod in ("dask", "distributed", "xarray", "zarr", "numpy"):
        try:
            out[mod] = __import__(mod).__version__
        except Exception:
            out[mod] = None
    return out


def _dur(s):
    if s is None:
        return "-"
    if s >= 86400:
        return f"{s / 86400:.1f} d"
    if s >= 3600:
        return f"{s / 3600:.1f} h"
    if s >= 60:
        return f"{s / 60:.1f} min"
    return f"{s:.1f} s"


def format_table(res):
    b, med, mem, cost, pr = res["benchmark"], res["medians"], res["memory"], res["cost"], res["projection"]
    lines = [f"sweep: {b['cells']} cells x {b['n']} samples, {b['rounds']} rounds (ABBA), "
             f"{b['cpu_count']} CPUs" + (" -- QUICK: numbers mean nothing" if b["quick"] else ""), "",
             "| workers | compute time | wall incl. start-up | cells/s (compute) | cells/s (steady) | "
             "samples/s (steady) | peak RSS per worker | CPU time / wall |",
             "|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for w, m_key in (("1", "process_peak_rss_mb_1_worker"), ("2", "worker_peak_rss_mb_2_workers")):
        m = med[w]
        rss = f"{mem[m_key]:.0f} MB" if mem[m_key] else "-"
        lines.append(f"| {w} | {m['sweep_s']:.2f} s | {m['wall_s']:.2f} s | {m['cells_per_s']:.1f} | "
                     f"{m['steady_cells_per_s']:.1f} | {m['steady_cells_per_s'] * b['n']:.3g} | {rss} | "
                     f"{m['cpu_per_wall']:.2f} |" if m.get("cpu_per_wall") is not None else
                     f"{m['steady_cells_per_s']:.1f} | {m['steady_cells_per_s'] * b['n']:.3g} | {rss} | - |")
    per_round = ", ".join(f"{x['steady']:.2f}" for x in res["ratios_per_round"])
    load = res.get("load_average_before_runs", {})
    if load.get("max") is not None and load["max"] > 0.5:
        lines += ["", f"WARNING: the machine was busy: 1-min load average before the runs median {load['median']:.2f}, "
                      f"max {load['max']:.2f} (other processes compete for the {b['cpu_count']} CPUs; the "
                      "2-worker numbers suffer most)"]
    lines += ["", "medians over rounds; steady = after each worker's first chunk, to the last chunk",
              f"2-worker / 1-worker throughput, steady: {res['speedup_2_over_1']:.2f} (paired rounds: {per_round}); "
              f"compute time incl. cluster start-up: {res['speedup_2_over_1_compute']:.2f}; "
              f"wall: {res['speedup_2_over_1_wall']:.2f}",
              f"client process peak RSS with 2 workers: {mem['client_peak_rss_mb_2_workers']:.0f} MB",
              f"cost (1 worker): {cost['per_sample_ns']:.0f} ns per sample at n = {b['n']} "
              f"({cost['per_cell_ms_at_n']:.2f} ms per cell); model t_cell = {cost['per_cell_fixed_ms']:.2f} ms + "
              f"{cost['per_sample_marginal_ns']:.0f} ns x n (from n = {b['small_n']} and {b['n']})", "",
              f"projection, full sweep ({pr['full_sweep']['cells']:,} cells x {pr['full_sweep']['n']:,} samples = "
              f"{pr['full_sweep']['samples']:.3g} samples):", "",
              "| where | from the per-sample cost | from the cost model |", "|---|---:|---:|",
              f"| 1 worker | {_dur(pr['one_worker_s'])} | {_dur(pr['cost_model_one_worker_s'])} |",
              f"| this machine, 2 workers | {_dur(pr['this_machine_2_workers_s'])} | "
              f"{_dur(pr['cost_model_this_machine_2_workers_s'])} |",
              f"| 100 workers (efficiency {pr['efficiency_assumed']:.2f}) | {_dur(pr['workers_100_s'])} | "
              f"{_dur(pr['cost_model_workers_100_s'])} |"]
    return "\n".join(lines)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="bench/sweep.py", description=__doc__.splitlines()[0])
    ap.add_argument("--json", metavar="FILE", help="also write the result as JSON (atomically)")
    ap.add_argument("--rounds", type=int, default=3, help="paired rounds (default 3, at least 1)")
    ap.add_argument("--quick", action="store_true", help="a tiny sweep: a smoke run of seconds")
    ap.add_argument("--require", action="store_true",
                    help="fail (exit 2) instead of skipping when slopesim.sweep is not available")
    ap.add_argument("--_child", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args._child:
        _child(json.loads(args._child))
        return 0
    if args.rounds < 1:
        print("bench/sweep.py: error: --rounds: must be at least 1", file=sys.stderr)
        return 2
    why = _sweep_available()
    if why is not None:
        msg = f"{why}; the sweep benchmark needs 'slopesim sweep' (slopesim.sweep.run_sweep) and dask[distributed], " \
              f"xarray, zarr"
        if args.json:
            from slopesim.results import atomic_write_json
            Path(args.json).parent.mkdir(parents=True, exist_ok=True)
            atomic_write_json(args.json, {"skipped": msg})
        if args.require:
            print(f"bench/sweep.py: error: {msg}", file=sys.stderr)
            return 2
        print(f"bench/sweep.py: skipped: {msg}", file=sys.stderr)
        return 0
    try:
        res = run_bench(args.rounds, args.quick, progress=lambda m: print(f"bench/sweep: {m}", file=sys.stderr,
                                                                           flush=True))
    except (RuntimeError, ValueError, OSError) as exc:
        print(f"bench/sweep.py: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("bench/sweep.py: interrupted" + (f"; {args.json} unchanged" if args.json else ""), file=sys.stderr)
        return 130
    print(format_table(res))
    if args.json:
        from slopesim.results import atomic_write_json
        Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        atomic_write_json(args.json, res)
        print(f"\nwritten to {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
