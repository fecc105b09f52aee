"""Side-by-side speed benchmark of every evaluation path: ``make bench`` (``python bench/run.py``).

Uses only public names of the installed slopesim package.

One run times each operation through each path, with the rounds of all rows
of a kind interleaved so drift of a shared machine hits every row alike, and
reports the median, min and max over rounds.  Every call takes the next of a
pre-generated set of random states (cycling), so nothing can be hoisted or
cached.  See docs/PERFORMANCE.md for a full run and how to read it.

Operations
----------
``gravity_update``
    The gravity-only update after an attitude change: g^S from pitch/roll,
    then G(q; g^S) (paper Table 7, "gravity-only update").
``full_terms``
    D, h and G at (q, qd) for a given g^S ("full D + h + G recomputation").
``ik``
    Closed-form inverse kinematics of a reachable tool pose.
``forward_dynamics``
    qdd = D^-1 (tau - h - G) for a given g^S.
``gravity_torque``
    G for a given g^S (batched and C rows only: the target of 40 ns/sample).

Paths
-----
``python_baseline`` plain NumPy per sample (:mod:`slopesim.paper.baseline`);
``casadi`` the saved CasADi Functions called from Python;
``armmodel_c`` :class:`~slopesim.ArmModel` with the C backend (validating);
``c_from_python`` :class:`~slopesim.FastArm` (the native module's one-state calls);
``batched`` one ``*_batch`` C call over ``batch_n`` states (ns per sample);
``c_loop`` / ``c_loop_raw`` / ``c_handwritten`` the C harness ``bench/c_loop.c``:
the public API, the CasADi-convention functions it wraps, and the hand-written
``bench/handwritten.c``; ``c_batch`` the public ``*_batch`` functions in the same harness
over 1024 cache-resident states (ns per sample: the SIMD kernels where the CPU has them);
``c_simd_handwritten`` G batched by hand with AVX2 and glibc's vector sin/cos
(``bench/handwritten_simd.c``), the limit a batch is measured against;
``pinocchio`` the same arm in Pinocchio's Python bindings, if installed.

Single-call rows are ns per call including the Python loop that issues the
calls (``profile`` in the JSON gives that loop's own cost).
"""

import argparse
import itertools
import json
import math
import os
import platform
import shlex
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

__all__ = ["OPERATIONS", "PATHS", "EXPECTED", "run_bench", "format_table", "build_c_loop",
           "pinocchio_arm", "main_bench"]

OPERATIONS = ("gravity_update", "full_terms", "ik", "forward_dynamics", "gravity_torque",
              "gravity_rls_update", "swing_gravity_torque", "swing_full_terms", "swing_forward_dynamics",
              "swing_base_terms", "base_terms", "monte_carlo", "ctc_simulation", "identification")
PATHS = ("python_baseline", "casadi", "armmodel_c", "c_from_python",
         "batched", "c_loop", "c_loop_raw", "c_handwritten", "c_batch", "c_simd_handwritten",
         "pinocchio", "c_engine", "python_reference", "python_api")

_CORE = ("gravity_update", "full_terms", "forward_dynamics")
#: The (operation, path) rows of a run with every tool present.
EXPECTED = {
    "python_baseline": ("gravity_update", "full_terms", "ik", "forward_dynamics"),
    "casadi": _CORE,
    "armmodel_c": _CORE,
    "c_from_python": ("gravity_update", "full_terms", "ik", "forward_dynamics"),
    "batched": ("gravity_update", "gravity_torque", "full_terms", "forward_dynamics"),
    # gravity_rls_update: one step of the online gravity identification (slopesim_gravity_rls_update)
    # swing_*: the 4-DOF swing model, parked chassis; swing_base_terms and base_terms (planar, locked
    # swing): the moving-chassis torques
    "c_loop": ("gravity_update", "gravity_torque", "full_terms", "forward_dynamics", "ik", "gravity_rls_update",
               "swing_gravity_torque", "swing_full_terms", "swing_forward_dynamics", "swing_base_terms",
               "base_terms"),
    "c_loop_raw": ("gravity_update", "gravity_torque", "full_terms", "forward_dynamics"),
    "c_handwritten": ("gravity_update", "gravity_torque", "full_terms", "forward_dynamics"),
    "c_batch": ("gravity_update", "gravity_torque", "full_terms", "forward_dynamics"),
    # only where the CPU has AVX2 (x86-64): test_bench skips it elsewhere
    "c_simd_handwritten": ("gravity_torque",),
    "pinocchio": _CORE,
    # whole analyses, per run: Monte Carlo at the mid-range posture (N samples, no bootstrap) and
    # one 5 s computed-torque simulation at the paper's RK45 settings
    "c_engine": ("monte_carlo", "ctc_simulation"),
    "python_reference": ("monte_carlo", "ctc_simulation"),
    # slopesim.identification.identify on ~10^5 logged samples (rates filtered from the angles)
    "python_api": ("identification",),
}

#: Compiler flags of the C harness when this script builds it (as ``make bench``).
C_LOOP_CFLAGS = ("-std=c99", "-O3", "-Wall", "-Wextra", "-Werror", "-pedantic")

_SETTINGS = {  # rounds, target seconds per round of a Python row, batch size
    False: {"rounds": 25, "round_s": 0.02, "batch_n": 10**6, "batch_rounds": 11,
            "c_args": ["--rounds", "21", "--calls", "200000"]},
    True: {"rounds": 3, "round_s": 0.004, "batch_n": 10**4, "batch_rounds": 3, "c_args": ["--quick"]},
}
_N_STATES = 1024
_SWING = 0.0


# ---------------------------------------------------------------------- inputs
def _inputs(params, n, seed):
    """n random states within the joint limits, attitudes, torques and reachable IK targets."""
    from slopesim import forward_kinematics, gravity_swing_from_pitch_roll
    rng = np.random.default_rng(seed)
    lim = params.limits_array
    q = rng.uniform(lim[:, 0], lim[:, 1], (n, 3))
    qd = rng.uniform(-1.0, 1.0, (n, 3))
    tau = rng.uniform(-2000.0, 2000.0, (n, 3))
    pitch = rng.uniform(-0.3, 0.3, n)
    roll = rng.uniform(-0.3, 0.3, n)
    g_s = np.ascontiguousarray(gravity_swing_from_pitch_roll(pitch, roll, _SWING, params.g))
    tip, phi = forward_kinematics(q, params)
    return {"q": q, "qd": qd, "tau": tau, "pitch": pitch, "roll": roll, "g_s": g_s,
            "tip": tip, "phi": phi, "up": q[:, 1] <= 0}


# ---------------------------------------------------------------------- paths
def _python_rows(params, s):
    """{(operation, path): (function, list of argument tuples)} for the single-call Python paths."""
    from slopesim import ArmModel, FastArm, casadi_function
    from slopesim.paper import baseline

    n = len(s["pitch"])
    qs, qds, taus, gss = (list(s[k]) for k in ("q", "qd", "tau", "g_s"))  # (3,) arrays, as a user has
    pitch, roll = s["pitch"].tolist(), s["roll"].tolist()
    x, z, phi = s["tip"][:, 0].tolist(), s["tip"][:, 1].tolist(), s["phi"].tolist()
    up = s["up"].tolist()
    rows = {}

    g = params.g
    gu_args = list(zip(qs, pitch, roll))
    rows["gravity_update", "python_baseline"] = (
        lambda q, a, b: baseline.gravity_update(q, a, b, params), gu_args)
    rows["full_terms", "python_baseline"] = (
        lambda q, qd, gs: baseline.all_terms(q, qd, gs, params), list(zip(qs, qds, gss)))
    rows["forward_dynamics", "python_baseline"] = (
        lambda q, qd, t, gs: baseline.forward_dynamics(q, qd, t, gs, params), list(zip(qs, qds, taus, gss)))
    rows["ik", "python_baseline"] = (
        lambda x_, z_, f, u: baseline.closed_form_ik(x_, z_, f, params, u), list(zip(x, z, phi, up)))

    f_gs = casadi_function("slopesim_cg_gravity_swing_from_pitch_roll")
    f_G = casadi_function("slopesim_cg_gravity_torque")
    f_at = casadi_function("slopesim_cg_all_terms")
    f_fd = casadi_function("slopesim_cg_forward_dynamics")
    import casadi as ca
    p = ca.DM(params.vector())  # the constant parameter vector converted once; per-call inputs are numpy
    rows["gravity_update", "casadi"] = (lambda q, a, b: f_G(q, p, f_gs(a, b, _SWING, g)).full(), gu_args)
    rows["full_terms", "casadi"] = (
        lambda q, qd, gs: [y.full() for y in f_at(q, qd, p, gs)], list(zip(qs, qds, gss)))
    rows["forward_dynamics", "casadi"] = (
        lambda q, qd, t, gs: f_fd(q, qd, t, p, gs).full(), list(zip(qs, qds, taus, gss)))

    arm = ArmModel(params, backend="c")
    rows["gravity_update", "armmodel_c"] = (
        lambda q, a, b: arm.gravity_torque(q, arm.gravity_vector(a, b)), gu_args)
    rows["full_terms", "armmodel_c"] = (arm.all_terms, list(zip(qs, qds, gss)))
    rows["forward_dynamics", "armmodel_c"] = (arm.forward_dynamics, list(zip(qs, qds, taus, gss)))

    branch = ["up" if u else "down" for u in up]
    fa, path = FastArm(params, swing=_SWING), "c_from_python"
    rows["gravity_update", path] = (fa.gravity_update, gu_args)
    rows["full_terms", path] = (fa.all_terms, list(zip(qs, qds, gss)))
    rows["forward_dynamics", path] = (fa.forward_dynamics, list(zip(qs, qds, taus, gss)))
    rows["ik", path] = (fa.inverse_kinematics, list(zip(x, z, phi, branch)))
    assert all(len(a) == n for _, a in rows.values())
    return rows


def _pinocchio_rows(params, s):
    """Pinocchio rows, or (None, note) if it is not installed."""
    try:
        import pinocchio as pin
    except ImportError:
        return None, "pinocchio: not installed (pip install pin), rows skipped"
    model, data = pinocchio_arm(params)
    grav = model.gravity  # a reference: setting .linear changes the model's gravity
    qs, qds, taus, gss = (list(s[k]) for k in ("q", "qd", "tau", "g_s"))
    g = params.g

    def gravity_update(q, pitch, roll):
        ca = math.cos(pitch)
        grav.linear = np.array([-g * math.sin(pitch), -g * ca * math.sin(roll), -g * ca * math.cos(roll)])
        return pin.computeGeneralizedGravity(model, data, q)

    def full_terms(q, qd, gs):
        grav.linear = gs
        return pin.crba(model, data, q), pin.nonLinearEffects(model, data, q, qd)

    def forward_dynamics(q, qd, tau, gs):
        grav.linear = gs
        return pin.aba(model, data, q, qd, tau)

    rows = {("gravity_update", "pinocchio"): (gravity_update, list(zip(qs, s["pitch"].tolist(),
                                                                       s["roll"].tolist()))),
            ("full_terms", "pinocchio"): (full_terms, list(zip(qs, qds, gss))),
            ("forward_dynamics", "pinocchio"): (forward_dynamics, list(zip(qs, qds, taus, gss)))}
    return rows, f"pinocchio {pin.__version__}: computeGeneralizedGravity, crba + nonLinearEffects, aba"


def pinocchio_arm(params, check=True):
    """The arm as a Pinocchio model: (model, data), checked against ours (to 1e-9) unless told not.

    Each joint turns +x toward +z about the swing-frame -y axis: the first
    joint frame is turned by pi about x, so Pinocchio's revolute-y joints
    (JointModelRY) turn the right way and q maps one to one.  Link k is a
    body of mass m_k with its CoM at c_k along the link and rotational
    inertia I_k about the CoM.  ``model.gravity.linear`` is g^S.
    """
    import pinocchio as pin
    model = pin.Model()
    base = np.array([params.base[0], 0.0, params.base[1]])
    placements = [pin.SE3(pin.utils.rotate("x", np.pi), base),
                  pin.SE3(np.eye(3), np.array([params.length[0], 0.0, 0.0])),
                  pin.SE3(np.eye(3), np.array([params.length[1], 0.0, 0.0]))]
    parent = 0
    for k in range(3):
        jid = model.addJoint(parent, pin.JointModelRY(), placements[k], f"joint{k + 1}")
        model.appendBodyToJoint(jid, pin.Inertia(params.mass[k], np.array([params.com[k], 0.0, 0.0]),
                                                 np.eye(3) * params.inertia[k]), pin.SE3.Identity())
        parent = jid
    data = model.createData()
    if check:
        _check_pinocchio(pin, model, data, params)
    return model, data


def _check_pinocchio(pin, model, data, params):
    from slopesim import ArmModel
    arm = ArmModel(params, backend="casadi")
    s = _inputs(params, 64, seed=7)
    worst = {"G": 0.0, "D": 0.0, "h": 0.0, "qdd": 0.0}
    for q, qd, tau, gs in zip(s["q"], s["qd"], s["tau"], s["g_s"]):
        model.gravity.linear = gs
        D, h, G = arm.all_terms(q, qd, gs)
        M = pin.crba(model, data, q).copy()
        M = np.triu(M) + np.triu(M, 1).T
        G_pin = pin.computeGeneralizedGravity(model, data, q).copy()
        got = {"G": G_pin, "D": M, "h": pin.nonLinearEffects(model, data, q, qd) - G_pin,
               "qdd": pin.aba(model, data, q, qd, tau)}
        ref = {"G": G, "D": D, "h": h, "qdd": arm.forward_dynamics(q, qd, tau, gs)}
        for k in worst:
            worst[k] = max(worst[k], float(np.max(np.abs(got[k] - ref[k])) / max(np.max(np.abs(ref[k])), 1e-300)))
    model.gravity.linear = np.array([0.0, 0.0, -params.g])
    bad = {k: v for k, v in worst.items() if not v <= 1e-9}
    if bad:
        raise RuntimeError(f"the Pinocchio model disagrees with slopesim (relative errors {bad}); "
                           "its rows would not time the same arm")
    return worst


# ---------------------------------------------------------------------- timing
def _calibrate(fn, args, round_s, lo=50, hi=200_000):
    t0 = time.perf_counter()
    k = 0
    for a in itertools.islice(itertools.cycle(args), 64):
        fn(*a)
        k += 1
    per_call = (time.perf_counter() - t0) / k
    return int(min(hi, max(lo, round_s / max(per_call, 1e-9))))


def _time_rows(rows, rounds, round_s):
    """Interleaved rounds over single-call rows; {key: (per-call ns list, calls)}."""
    plan = {}
    for key, (fn, args) in rows.items():
        calls = _calibrate(fn, args, round_s)
        plan[key] = (fn, [args[i % len(args)] for i in range(calls)], [])
    for _ in range(rounds):
        for fn, seq, out in plan.values():
            t0 = time.perf_counter_ns()
            for a in seq:
                fn(*a)
            out.append((time.perf_counter_ns() - t0) / len(seq))
    return {k: (v[2], len(v[1])) for k, v in plan.items()}


def _record(operation, path, times, n, unit="call", **extra):
    t = np.asarray(times, dtype=float)
    return {"operation": operation, "path": path, "median_ns": float(np.median(t)),
            "min_ns": float(t.min()), "max_ns": float(t.max()), "n": int(n), "rounds": int(t.size),
            "per": unit, **extra}


def _batched_records(params, n, rounds, seed):
    from slopesim import FastArm
    fa = FastArm(params, swing=_SWING)
    s = _inputs(params, n, seed)
    q, qd, tau, pitch, roll, g_s = (s[k] for k in ("q", "qd", "tau", "pitch", "roll", "g_s"))
    G, gs_work, qdd = np.empty((n, 3)), np.empty((n, 3)), np.empty((n, 3))
    D, h, Ga = np.empty((n, 3, 3)), np.empty((n, 3)), np.empty((n, 3))
    calls = {
        "gravity_update": lambda: fa.gravity_update_batch(q, pitch, roll, out=G, g_s=gs_work),
        "gravity_torque": lambda: fa.gravity_torque_batch(q, g_s, out=G),
        "full_terms": lambda: fa.all_terms_batch(q, qd, g_s, out=(D, h, Ga)),
        "forward_dynamics": lambda: fa.forward_dynamics_batch(q, qd, tau, g_s, out=qdd),
    }
    times = {k: [] for k in calls}
    for fn in calls.values():
        fn()  # warm up (touch every page)
    for _ in range(rounds):
        for k, fn in calls.items():
            t0 = time.perf_counter_ns()
            fn()
            times[k].append((time.perf_counter_ns() - t0) / n)
    return [_record(k, "batched", v, n, unit="sample") for k, v in times.items()]


def _analysis_records(params, quick):
    """Whole analyses per run: their C engines beside the NumPy/SciPy reference paths.

    ``monte_carlo``: :func:`slopesim.montecarlo.monte_carlo` at the mid-range
    posture, N = 10^6 samples (10^4 with ``quick``), no bootstrap (sampling,
    the seven metrics, p95/max/mean).  ``ctc_simulation``: one 5 s
    :func:`slopesim.tracking.simulate_tracking` at the paper's settings (RK45,
    rtol 1e-8, atol 1e-10, max step 0.01 s, metrics on the 1 ms grid).
    ``identification``: :func:`slopesim.identification.identify` on 96 000 simulated samples
    (:func:`_identification_data`), rates and accelerations filtered from the angles.
    """
    from slopesim import ArmModel
    from slopesim.montecarlo import monte_carlo
    from slopesim.paper.postures import MIDRANGE_DEG
    from slopesim.tracking import simulate_tracking
    arm = ArmModel(params, backend="c")
    q = np.radians(MIDRANGE_DEG)
    n_mc = 10**4 if quick else 10**6
    runs = {
        ("monte_carlo", "c_engine"): (lambda: monte_carlo(arm, q, n=n_mc, n_boot=0, backend="c"),
                                      1 if quick else 5, n_mc),
        ("monte_carlo", "python_reference"): (
            lambda: monte_carlo(arm, q, n=n_mc, n_boot=0, backend="reference"), 1 if quick else 3, n_mc),
        ("ctc_simulation", "c_engine"): (lambda: simulate_tracking(arm, backend="c"),
                                         2 if quick else 11, 1),
        ("ctc_simulation", "python_reference"): (lambda: simulate_tracking(arm, backend="reference"),
                                                 1 if quick else 3, 1),
    }
    meas = _identification_data(arm.params, quick)
    from slopesim.identification import identify
    runs[("identification", "python_api")] = (lambda: identify(meas), 1 if quick else 5, 1)
    out = []
    for (op, path), (fn, rounds, n) in runs.items():
        fn()  # warm up: builds and loads the C library, touches the memory
        times = []
        for _ in range(rounds):
            t0 = time.perf_counter_ns()
            fn()
            times.append(time.perf_counter_ns() - t0)
        out.append(_record(op, path, times, n, unit="run"))
    return out


def _identification_data(params, quick):
    """Simulated logs for the identification timing: designed holds and sweeps on flat ground
    and a 10 deg slope at 500 Hz, 1 % torque noise: 96 000 samples (7 200 at 100 Hz with quick)."""
    from slopesim.experiment import ExperimentDesign, design_holds, design_sweep, simulate_measurements
    from slopesim.measurements import measurements_from_arrays
    holds = design_holds(params, n_holds=8, pitch_deg=[0.0, 10.0], seed=0, starts=1, max_iter=30)
    sweep = design_sweep(params, harmonics=4, period_s=20.0, pitch_deg=[0.0, 10.0], seed=0, max_iter=30)
    design = ExperimentDesign(holds=holds, sweep=sweep.trajectory, hold_s=2.0, attitudes=holds.attitudes)
    d = simulate_measurements(design, params, rate_hz=100.0 if quick else 500.0, periods=1 if quick else 4,
                              seed=0)
    return measurements_from_arrays(d["t_s"], d["q_rad"], d["tau_Nm"], d["pitch_rad"], d["roll_rad"],
                                    segment=d["segment"])


def _python_profile(rounds, round_s):
    """Costs of the calling machinery itself: the Python loop issuing the calls."""

    def noop(a, b, c):
        return None

    rows = {
        ("python_loop_3_args", "py_profile"): (noop, [(1.0, 2.0, 3.0)] * 16),
    }
    return [_record(op, path, t, n) for (op, path), (t, n) in _time_rows(rows, rounds, round_s).items()]


# ---------------------------------------------------------------------- the C harness
_BENCH_DIR = Path(__file__).resolve().parent


def _compiler_version(cc):
    try:
        out = subprocess.run([*shlex.split(cc), "--version"], capture_output=True, text=True, timeout=10)
    except (OSError, subprocess.TimeoutExpired):
        return None
    return out.stdout.splitlines()[0] if out.returncode == 0 and out.stdout else None


def build_c_loop(out_dir=None):
    """Build bench/c_loop.c + bench/handwritten.c + the shipped generated C; the executable's path.

    Built with ``$CC`` (default ``cc``) into ``out_dir`` (default ``build/bench``
    beside this script).  Raises RuntimeError if there is no C compiler or the
    build fails.
    """
    from slopesim.generated import c_include_dirs, c_library_sources
    out_dir = Path(out_dir) if out_dir else _BENCH_DIR.parent / "build" / "bench"
    out_dir.mkdir(parents=True, exist_ok=True)
    exe = out_dir / "c_loop"
    cc = os.environ.get("CC", "cc")
    libmvec = ["-lmvec"] if sys.platform.startswith("linux") and platform.machine() == "x86_64" else []
    cmd = [*shlex.split(cc), *C_LOOP_CFLAGS, f"-DBENCH_CFLAGS=\"{' '.join(C_LOOP_CFLAGS)}\"",
           *(f"-I{d}" for d in c_include_dirs()), str(_BENCH_DIR / "c_loop.c"),
           str(_BENCH_DIR / "handwritten.c"), str(_BENCH_DIR / "handwritten_simd.c"),
           *map(str, c_library_sources()), *libmvec, "-lm", "-o", str(exe)]
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True)
    except FileNotFoundError:
        raise RuntimeError(f"C compiler {cc!r} not found") from None
    if proc.returncode != 0:
        raise RuntimeError(f"building the C harness failed:\n$ {shlex.join(cmd)}\n{proc.stderr}")
    return exe


def _run_c_loop(path, args):
    try:
        proc = subprocess.run([str(path), *args], capture_output=True, text=True, timeout=900)
    except OSError as exc:
        raise RuntimeError(f"cannot run the C harness {path}: {exc}") from None
    if proc.returncode != 0:
        raise RuntimeError(f"the C harness {path} failed (exit {proc.returncode}):\n{proc.stderr.strip()}")
    meta, records, profile = {}, [], []
    for line in proc.stdout.splitlines():
        obj = json.loads(line)
        if "meta" in obj:
            meta = obj["meta"]
        else:
            obj["per"] = "call"
            (profile if obj["path"] == "c_profile" else records).append(obj)
    return meta, records, profile


# ---------------------------------------------------------------------- the run
def run_bench(params=None, quick=False, c_loop=None, progress=None, seed=0):
    """Run every path; returns the result dict (records, profile, comparisons, notes, provenance).

    Parameters
    ----------
    params : ArmParams, str or path, optional
        Parameters (default E20).
    quick : bool
        Few rounds and small batches: a smoke run of a few seconds.
    c_loop : str or path, optional
        A built C harness (``make bench`` passes its own); default: build it
        into the cache; without a C compiler the C rows are skipped with a note.
    progress : callable, optional
        Called with a line of text per stage.
    """
    from slopesim import load_params
    from slopesim.results import provenance
    say = progress or (lambda msg: None)
    prm = params if hasattr(params, "vector") else load_params(params)
    cfg = _SETTINGS[bool(quick)]
    notes, records, profile = [], [], []

    s = _inputs(prm, _N_STATES, seed)
    say("single-call Python paths (python_baseline, casadi, armmodel_c, c_from_python)")
    rows = _python_rows(prm, s)
    pin_rows, pin_note = _pinocchio_rows(prm, s)
    notes.append(pin_note)
    if pin_rows:
        rows.update(pin_rows)
    timed = _time_rows(rows, cfg["rounds"], cfg["round_s"])
    for (op, path), (t, n) in timed.items():
        records.append(_record(op, path, t, n))
    profile += _python_profile(cfg["rounds"], cfg["round_s"])

    say(f"batched: one *_batch call over {cfg['batch_n']} states")
    records += _batched_records(prm, cfg["batch_n"], cfg["batch_rounds"], seed + 1)

    say("analyses: Monte Carlo and computed-torque simulation, C engine vs NumPy/SciPy reference")
    records += _analysis_records(prm, quick)

    c_meta = {}
    try:
        exe = Path(c_loop) if c_loop else build_c_loop()
        c_meta["executable"] = str(exe)
        c_meta["cflags_if_built_here"] = " ".join(C_LOOP_CFLAGS)
        say(f"C loop harness {exe}")
        meta, c_records, c_profile = _run_c_loop(exe, cfg["c_args"])
        c_meta.update(meta)
        records += c_records
        profile += c_profile
    except RuntimeError as exc:
        if c_loop:  # an explicitly given harness must work
            raise
        notes.append(f"c_loop, c_loop_raw, c_handwritten: skipped ({str(exc).splitlines()[0]})")

    cc = os.environ.get("CC", "cc")
    extra = {
        "benchmark": {"quick": bool(quick), "states_cycled": _N_STATES, **cfg, "seed": seed},
        "c_compiler": _compiler_version(cc),
        "c_loop": c_meta,
        "python_implementation": platform.python_implementation(),
    }
    import slopesim
    extra["slopesim_native"] = slopesim.native_build_info()
    if pin_rows:
        import pinocchio
        extra["pinocchio_version"] = pinocchio.__version__
    result = {"provenance": provenance(prm, {"bench": seed}, extra), "records": records,
              "profile": profile, "comparisons": _comparisons(records), "notes": notes}
    return result


def _median(records, op, path):
    for r in records:
        if r["operation"] == op and r["path"] == path:
            return r["median_ns"]
    return None


#: The ratios docs/PERFORMANCE.md reports, each measured within one run:
#: (name, numerator (operation, path), denominator (operation, path)).
RATIOS = (
    ("batched G per sample / scalar hand-written G", ("gravity_torque", "batched"),
     ("gravity_torque", "c_handwritten")),
    ("C batch G per sample / scalar hand-written G", ("gravity_torque", "c_batch"),
     ("gravity_torque", "c_handwritten")),
    ("hand-written SIMD G per sample / scalar hand-written G", ("gravity_torque", "c_simd_handwritten"),
     ("gravity_torque", "c_handwritten")),
    ("batched D+h+G per sample / scalar hand-written D+h+G", ("full_terms", "batched"),
     ("full_terms", "c_handwritten")),
    ("C batch D+h+G per sample / scalar hand-written D+h+G", ("full_terms", "c_batch"),
     ("full_terms", "c_handwritten")),
    ("Monte Carlo, C engine / NumPy reference", ("monte_carlo", "c_engine"),
     ("monte_carlo", "python_reference")),
    ("one-state public API / raw kernel: G", ("gravity_torque", "c_loop"), ("gravity_torque", "c_loop_raw")),
    ("one-state public API / raw kernel: D+h+G", ("full_terms", "c_loop"), ("full_terms", "c_loop_raw")),
    ("one-state public API / raw kernel: forward dynamics", ("forward_dynamics", "c_loop"),
     ("forward_dynamics", "c_loop_raw")),
    ("scalar kernel / hand-written: G", ("gravity_torque", "c_loop_raw"), ("gravity_torque", "c_handwritten")),
    ("scalar kernel / hand-written: D+h+G", ("full_terms", "c_loop_raw"), ("full_terms", "c_handwritten")),
    ("swing model / planar: G", ("swing_gravity_torque", "c_loop"), ("gravity_torque", "c_loop")),
    ("swing model / planar: D+h+G", ("swing_full_terms", "c_loop"), ("full_terms", "c_loop")),
    ("swing model / planar: forward dynamics", ("swing_forward_dynamics", "c_loop"), ("forward_dynamics", "c_loop")),
    ("swing base terms / swing D+h+G", ("swing_base_terms", "c_loop"), ("swing_full_terms", "c_loop")),
    ("planar base terms / planar D+h+G", ("base_terms", "c_loop"), ("full_terms", "c_loop")),
)


def _comparisons(records):
    """Generated vs hand-written, API checks, gravity/full per path, the RATIOS."""
    out = {"generated_over_handwritten": {}, "api_checks_ns": {}, "gravity_over_full": {}, "ratios": {}}
    for name, num, den in RATIOS:
        a, b = _median(records, *num), _median(records, *den)
        if a and b:
            out["ratios"][name] = a / b
    for op in ("gravity_update", "gravity_torque", "full_terms", "forward_dynamics"):
        hw = _median(records, op, "c_handwritten")
        api, raw = _median(records, op, "c_loop"), _median(records, op, "c_loop_raw")
        if hw and api and raw:
            out["generated_over_handwritten"][op] = {"c_loop": api / hw, "c_loop_raw": raw / hw}
            out["api_checks_ns"][op] = api - raw
    for path in PATHS:
        gu, ft = _median(records, "gravity_update", path), _median(records, "full_terms", path)
        if gu and ft:
            out["gravity_over_full"][path] = gu / ft
    return out


# ---------------------------------------------------------------------- output
def _fmt(ns):
    if ns is None:
        return "-"
    if ns >= 1e9:
        return f"{ns / 1e9:.2f} s"
    if ns >= 1e6:
        return f"{ns / 1e6:.2f} ms"
    if ns >= 1e3:
        return f"{ns / 1e3:.2f} us"
    return f"{ns:.1f} ns"


def format_table(result):
    """The benchmark as Markdown tables (text)."""
    recs = result["records"]
    lines = ["| operation | path | median | min | max | speed-up vs python_baseline (or _reference) | n |",
             "|---|---|---:|---:|---:|---:|---:|"]
    order = {p: i for i, p in enumerate(PATHS)}
    for op in OPERATIONS:
        base = _median(recs, op, "python_baseline") or _median(recs, op, "python_reference")
        for r in sorted((r for r in recs if r["operation"] == op), key=lambda r: order.get(r["path"], 99)):
            sp = f"{base / r['median_ns']:.0f}x" if base and r["median_ns"] > 0 else "-"
            per = {"sample": " /sample", "run": " /run"}.get(r.get("per"), "")
            lines.append(f"| {op} | {r['path']} | {_fmt(r['median_ns'])}{per} | {_fmt(r['min_ns'])} | "
                         f"{_fmt(r['max_ns'])} | {sp} | {r['n']} |")
    cmp_ = result["comparisons"]
    lines += ["", "| path | gravity_update | full_terms | gravity-only / full |", "|---|---:|---:|---:|"]
    for path, ratio in cmp_["gravity_over_full"].items():
        lines.append(f"| {path} | {_fmt(_median(recs, 'gravity_update', path))} | "
                     f"{_fmt(_median(recs, 'full_terms', path))} | {ratio:.2f} |")
    if cmp_["generated_over_handwritten"]:
        lines += ["", "| operation | generated API / hand-written | generated raw / hand-written | "
                      "API checks [ns] |", "|---|---:|---:|---:|"]
        for op, v in cmp_["generated_over_handwritten"].items():
            lines.append(f"| {op} | {v['c_loop']:.2f} | {v['c_loop_raw']:.2f} | "
                         f"{cmp_['api_checks_ns'][op]:.1f} |")
    if cmp_.get("ratios"):
        lines += ["", "| ratio (medians of this run) | value |", "|---|---:|"]
        for name, v in cmp_["ratios"].items():
            lines.append(f"| {name} | {v:.2f} |")
    if result["profile"]:
        lines += ["", "| building block | path | median | min | max |", "|---|---|---:|---:|---:|"]
        for r in result["profile"]:
            lines.append(f"| {r['operation']} | {r['path']} | {_fmt(r['median_ns'])} | {_fmt(r['min_ns'])} | "
                         f"{_fmt(r['max_ns'])} |")
    prov = result["provenance"]
    lines += ["", f"machine: {prov['machine']['processor']}; C compiler: {prov.get('c_compiler')}; "
                  f"Python {prov['versions']['python']}"]
    lines += [f"note: {n}" for n in result["notes"]]
    return "\n".join(lines)


def main_bench(json_path=None, quick=False, c_loop=None, params=None, echo=print):
    """Run, print the table, optionally write the JSON atomically."""
    from slopesim.results import atomic_write_json
    if json_path is not None:
        parent = Path(json_path).resolve().parent
        if not parent.is_dir():
            raise ValueError(f"--json: folder {parent} does not exist")
    if c_loop is not None and not (Path(c_loop).is_file() and os.access(c_loop, os.X_OK)):
        raise ValueError(f"--c-loop: {c_loop} is not an executable file")
    result = run_bench(params, quick=quick, c_loop=c_loop,
                       progress=lambda m: print(f"bench: {m}", file=sys.stderr))
    echo(format_table(result))
    if json_path is not None:
        atomic_write_json(json_path, result)
        echo(f"\nwritten to {json_path}")
    return result


def main(argv=None):
    ap = argparse.ArgumentParser(prog="bench/run.py", description=__doc__.splitlines()[0])
    ap.add_argument("--json", metavar="FILE", help="also write the records and provenance as JSON (atomically)")
    ap.add_argument("--quick", action="store_true", help="few rounds, small batches: a smoke run of seconds")
    ap.add_argument("--c-loop", metavar="PATH",
                    help="the built C harness (`make bench` builds it); default: build it into build/bench, "
                         "or skip the C-loop rows with a note if there is no C compiler")
    ap.add_argument("--params", metavar="FILE", help="parameter TOML (default: shipped E20 set)")
    args = ap.parse_args(argv)
    try:
        main_bench(args.json, quick=args.quick, c_loop=args.c_loop, params=args.params)
    except (ValueError, RuntimeError, OSError) as exc:
        print(f"bench: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        where = f"; {args.json} unchanged" if args.json else ""
        print(f"bench: interrupted{where}", file=sys.stderr)
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main())
