"""Command line: ``slopesim eval``, ``slopesim reproduce``, ``slopesim mc``, ``slopesim params``, ….

Angles on the command line are in degrees; rates in rad/s; every output is SI
with angles in radians (keys say so).
"""

import argparse
import json
import re
import sys

import numpy as np

__all__ = ["main", "build_parser"]


_COUNT_WORDS = {3: "three", 4: "four"}


def _vector(name, text, n, hint=""):
    """``n`` finite comma-separated numbers from ``text``; ArgumentTypeError naming ``name`` and ``n``."""
    word = _COUNT_WORDS[n]
    try:
        vals = [float(v) for v in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"{name}: expected {word} comma-separated numbers{hint}, got {text!r}")
    if len(vals) != n or not all(np.isfinite(vals)):
        raise argparse.ArgumentTypeError(f"{name}: expected {word} finite comma-separated numbers{hint}, "
                                         f"got {text!r}")
    return vals


def _triple(name):
    return lambda text: _vector(name, text, 3)


def _finite(name, lo=None, hi=None):
    def parse(text):
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name}: expected a number, got {text!r}")
        if not np.isfinite(v):
            raise argparse.ArgumentTypeError(f"{name}: must be finite, got {text!r}")
        if lo is not None and not lo <= v <= hi:
            raise argparse.ArgumentTypeError(f"{name}: must be in [{lo:g}, {hi:g}], got {text!r}")
        return v
    return parse


def _integer(name, lo, hi=None):
    def parse(text):
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name}: expected an integer, got {text!r}")
        if v < lo or (hi is not None and v > hi):
            rng = f"in [{lo}, {hi}]" if hi is not None else f">= {lo}"
            raise argparse.ArgumentTypeError(f"{name}: must be an integer {rng}, got {text!r}")
        return v
    return parse


_NEGATIVE_VALUE = re.compile(r"^-(\d|\.\d)")


def _join_negative_values(argv, parser):
    """``--q -20,-70,-12`` -> ``--q=-20,-70,-12``: argparse takes a token starting with '-' that is
    not a plain negative number for an option, so an option's value that starts with a minus sign
    (a negative first angle, ``-5e-3``) is attached to its option here."""
    takes_value = set()
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for sub in action.choices.values():
                takes_value |= {o for a in sub._actions if a.nargs is None and a.option_strings
                                and not isinstance(a, (argparse._StoreTrueAction, argparse._HelpAction))
                                for o in a.option_strings}
    out, i = [], 0
    while i < len(argv):
        tok = argv[i]
        if tok in takes_value and i + 1 < len(argv) and _NEGATIVE_VALUE.match(argv[i + 1]):
            out.append(f"{tok}={argv[i + 1]}")
            i += 2
            continue
        out.append(tok)
        i += 1
    return out


def _print_json(obj):
    """Strict JSON (no NaN or Infinity, which are not JSON) on stdout."""
    print(json.dumps(obj, allow_nan=False))


def build_parser():
    from . import __version__
    from .backends import BACKENDS
    ap = argparse.ArgumentParser(prog="slopesim", description=__doc__.splitlines()[0])
    ap.add_argument("--version", action="version", version=f"slopesim {__version__}")
    sub = ap.add_subparsers(dest="command", required=True)

    def backend_option(p, what):
        p.add_argument("--backend", choices=BACKENDS, default="c",
                       help=f"{what}: the compiled C (default) or its reference twin")

    ev = sub.add_parser("eval", help="evaluate the inverse dynamics (D, h, G, base-motion terms) at one state",
                        description="Evaluate D(q), h(q, qd), G, the base-motion terms, tau = D qdd + h + G + "
                                    "tau_base and the tool point at one state, for the planar 3-DOF model at a "
                                    "locked swing angle (--model planar, default) or the 4-DOF swing model "
                                    "(--model swing). Joint angles and attitude in DEGREES; joint rates in RAD/S, "
                                    "accelerations in RAD/S^2; base motion in the chassis frame B, SI units.")
    ev.add_argument("--model", choices=("planar", "swing"), default="planar",
                    help="planar: boom, stick, tool at the swing angle --swing (default); swing: the 4-DOF model "
                         "with the swing angle psi as the first joint")
    # counts depend on --model: checked after parsing (_eval_vectors)
    ev.add_argument("--q", required=True, metavar="[PSI,]B,S,T",
                    help="joint angles [deg]: boom,stick,tool (e.g. 35,-50,10); with --model swing "
                         "swing,boom,stick,tool (e.g. 30,35,-50,10)")
    ev.add_argument("--qd", default=None, metavar="[PSI,]B,S,T",
                    help="joint rates [rad/s], as many as --q (default 0)")
    ev.add_argument("--qdd", default=None, metavar="[PSI,]B,S,T",
                    help="joint accelerations [rad/s^2], as many as --q (default 0)")
    ev.add_argument("--pitch", type=_finite("--pitch"), default=0.0, metavar="DEG",
                    help="chassis pitch, nose-up positive [deg] (default 0)")
    ev.add_argument("--roll", type=_finite("--roll"), default=0.0, metavar="DEG",
                    help="chassis roll, right-hand about x_B [deg] (default 0)")
    ev.add_argument("--swing", type=_finite("--swing"), default=None, metavar="DEG",
                    help="locked swing angle about z_B [deg], --model planar only (default 0)")
    ev.add_argument("--base-omega", type=_triple("--base-omega"), default=[0.0, 0.0, 0.0], metavar="WX,WY,WZ",
                    help="chassis angular velocity omega_b, in B [rad/s] (default 0,0,0)")
    ev.add_argument("--base-alpha", type=_triple("--base-alpha"), default=[0.0, 0.0, 0.0], metavar="AX,AY,AZ",
                    help="chassis angular acceleration alpha_b, in B [rad/s^2] (default 0,0,0)")
    ev.add_argument("--base-accel", type=_triple("--base-accel"), default=[0.0, 0.0, 0.0], metavar="AX,AY,AZ",
                    help="acceleration of B's origin (on the swing axis), in B, gravity excluded [m/s^2] "
                         "(default 0,0,0)")
    ev.add_argument("--params", metavar="FILE", help="parameter TOML (default: shipped E20 set)")
    backend_option(ev, "evaluator (reference: the shipped CasADi Functions)")
    ev.add_argument("--json", action="store_true", help="print one JSON object instead of text")
    ev.add_argument("--allow-outside-limits", action="store_true",
                    help="evaluate joint angles outside the joint limits of the parameters (an error otherwise)")
    ev.set_defaults(eval_parser=ev)

    rp = sub.add_parser("reproduce", help="reproduce the paper's Tables 3-7 and Figures 3-5",
                        description="Compute the paper's Section 3 results on the given parameters and write "
                                    "tables.json, tables.md (ours | paper | difference), CSVs, PNG figures and "
                                    "provenance.json into --out.")
    rp.add_argument("--out", default="results", metavar="DIR", help="output folder (default results/)")
    rp.add_argument("--params", metavar="FILE", help="parameter TOML (default: shipped E20 set)")
    rp.add_argument("--quick", action="store_true", help="coarser grids and smaller N for a fast look")
    rp.add_argument("--paper-values", metavar="FILE",
                    help="the paper's printed values to compare with (default: the copy shipped with slopesim)")

    mc = sub.add_parser("mc", help="Monte Carlo uncertainty at one posture (Table 5 row)",
                        description="Monte Carlo gravity-torque and sensing-point uncertainty (paper Section 2.5).")
    mc.add_argument("--posture", default=None,
                    help="midrange, extended or tucked (default midrange); or give --q")
    mc.add_argument("--q", type=_triple("--q"), default=None, metavar="B,S,T",
                    help="joint angles boom,stick,tool [deg], e.g. 35,-50,10, instead of --posture "
                         "(within the joint limits unless --allow-outside-limits)")
    mc.add_argument("--allow-outside-limits", action="store_true",
                    help="accept --q outside the joint limits of the parameters (an error otherwise)")
    mc.add_argument("--n", type=_integer("--n", 1, 10**10), default=1000,
                    help="samples (default 1000); above 2e6 they are streamed in chunks (bounded memory)")
    mc.add_argument("--seed", type=_integer("--seed", 0), default=42, help="seed (default 42)")
    mc.add_argument("--n-boot", type=_integer("--n-boot", 0, 1_000_000), default=2000,
                    help="bootstrap resamples of the p95 interval (default 2000; 0: no interval)")
    mc.add_argument("--ci-method", choices=("auto", "bootstrap", "order_statistic"), default="auto",
                    help="p95 interval: bootstrap up to 1e5 samples, distribution-free order statistic "
                         "above (auto, default), or either one")
    mc.add_argument("--pitch", type=_finite("--pitch"), default=10.0, metavar="DEG",
                    help="nominal pitch [deg], in (-90, 90) (default 10)")
    mc.add_argument("--roll", type=_finite("--roll"), default=0.0, metavar="DEG",
                    help="nominal roll, right-hand about x_B [deg], in (-90, 90) (default 0)")
    mc.add_argument("--attitude-sd-deg", type=_finite("--attitude-sd-deg"), default=0.25, metavar="DEG",
                    help="pitch/roll estimation error standard deviation [deg] (default 0.25)")
    mc.add_argument("--params", metavar="FILE", help="parameter TOML (default: shipped E20 set)")
    mc.add_argument("--identified", metavar="DIR",
                    help="sample the identified posterior of 'slopesim identify --out DIR' (its "
                         "identified.toml is the model) instead of the paper's mechanical priors")
    backend_option(mc, "per-sample engine (reference: NumPy)")

    st = sub.add_parser("static", help="gravity torque vs pitch at one posture (Table 4, Figure 3)")
    st.add_argument("--q", required=True, type=_triple("--q"), metavar="B,S,T", help="joint angles [deg]")
    st.add_argument("--pitch", type=_finite("--pitch", 0.0, 90.0), default=15.0, metavar="DEG",
                    help="largest pitch [deg], in [0, 90] (default 15); rows every 5 deg")
    st.add_argument("--params", metavar="FILE", help="parameter TOML (default: shipped E20 set)")
    st.add_argument("--allow-outside-limits", action="store_true",
                    help="accept joint angles outside the joint limits of the parameters (an error otherwise)")

    ct = sub.add_parser("ctc", help="computed-torque tracking scenarios on a 10 deg slope (Table 6)")
    ct.add_argument("--scenario", action="append", metavar="NAME",
                    help="scenario name (repeatable; default all): nominal, flat_ground, mass_plus_5pct, ...")
    ct.add_argument("--params", metavar="FILE", help="parameter TOML (default: shipped E20 set)")
    backend_option(ct, "closed-loop engine (reference: SciPy solve_ivp)")

    tr = sub.add_parser("trigger", help="gravity-torque sensitivity trigger (eqs. 7-8)")
    tr.add_argument("--grid", type=_integer("--grid", 2, 161), default=33,
                    help="grid points per joint, in [2, 161] (default 33)")
    tr.add_argument("--threshold", type=_finite("--threshold"), default=0.10, help="rho threshold (default 0.10)")
    tr.add_argument("--params", metavar="FILE", help="parameter TOML (default: shipped E20 set)")

    cs = sub.add_parser("c-sources", help="the C library's sources and headers (to vendor them)",
                        description="Print the path of every C source and header of the library, one per "
                                    "line (compile every .c, include slopesim.h; docs/EMBEDDING.md), or "
                                    "copy them all into DIR.")
    cs.add_argument("--copy", metavar="DIR", help="copy the C sources and headers into DIR (created if needed)")

    pr = sub.add_parser("params", help="print the default parameter file (TOML)")
    pr.add_argument("--params", metavar="FILE", help="validate FILE and print it instead")

    # Commands whose parser lives beside their code: each add_parsers(sub) registers its
    # subcommands with set_defaults(run=callable(args)).
    from . import experiment, identification, sweep, sweep_plot, traverse
    for module in (identification, experiment, sweep, sweep_plot, traverse):
        module.add_parsers(sub)
    return ap


def _joint_angles(arm, q_deg, allow_outside, with_swing=False):
    """--q [deg] -> [rad], within the joint limits unless allowed; ``with_swing``: q_deg starts with
    the swing angle psi, which has no limit (the swing bearing turns freely)."""
    from ._validate import within_joint_limits
    from .params import LINKS
    q = np.radians(q_deg)
    if not allow_outside:
        limits, joints = arm.params.limits, LINKS
        if with_swing:
            limits, joints = [(-np.inf, np.inf), *limits], ("swing", *LINKS)
        within_joint_limits("--q", q, limits, joints,
                            hint="angles in degrees; --allow-outside-limits to evaluate it anyway")
    return q


def _eval_vectors(args):
    """--q/--qd/--qdd with the count of --model (3 planar, 4 swing); --swing only with planar.

    Errors are the eval parser's usage errors (exit status 2), as for any other bad option value.
    """
    ev = args.eval_parser
    n = 4 if args.model == "swing" else 3
    hint = " (PSI,B,S,T with --model swing)" if n == 4 else ""
    if args.model == "swing" and args.swing is not None:
        ev.error("argument --swing: not with --model swing (the swing angle is the first value of --q: PSI,B,S,T)")
    out = {}
    for option, attr in (("--q", "q"), ("--qd", "qd"), ("--qdd", "qdd")):
        text = getattr(args, attr)
        try:
            out[attr] = [0.0] * n if text is None else _vector(option, text, n, hint)
        except argparse.ArgumentTypeError as exc:
            ev.error(f"argument {option}: {exc}")
    return out["q"], out["qd"], out["qdd"]


def _eval(args):
    from .model import ArmModel
    q_deg, qd, qdd = _eval_vectors(args)
    arm = ArmModel(args.params, backend=args.backend)
    qd, qdd = np.asarray(qd, dtype=float), np.asarray(qdd, dtype=float)
    omega_b, alpha_b, a_b = (np.asarray(v, dtype=float) for v in (args.base_omega, args.base_alpha, args.base_accel))
    pitch, roll = np.radians(args.pitch), np.radians(args.roll)
    g_b = arm.chassis_gravity(pitch, roll)
    base = {"base_omega_rad_s": omega_b.tolist(), "base_alpha_rad_s2": alpha_b.tolist(),
            "base_accel_m_s2": a_b.tolist(), "g_chassis": g_b.tolist()}
    if args.model == "swing":
        q = _joint_angles(arm, q_deg, args.allow_outside_limits, with_swing=True)
        D, h, G = arm.swing_all_terms(q, qd, g_b)
        tau_base = arm.swing_base_terms(q, qd, omega_b, alpha_b, a_b)
        tau = arm.swing_inverse_dynamics(q, qd, qdd, g_b, omega_b, alpha_b, a_b)
        tip, _ = arm.swing_tool_kinematics(q)
        phi = float(np.sum(q[1:]))
        extra = {}
    else:
        swing = np.radians(0.0 if args.swing is None else args.swing)
        q = _joint_angles(arm, q_deg, args.allow_outside_limits)
        g_s = arm.gravity_vector(pitch, roll, swing)
        D, h, G = arm.all_terms(q, qd, g_s)
        tau_base = arm.base_terms(q, qd, swing, omega_b, alpha_b, a_b)
        tau = arm.moving_base_inverse_dynamics(q, qd, qdd, g_s, swing, omega_b, alpha_b, a_b)
        tip, _, phi = arm.tool_kinematics(q)
        extra = {"g_swing": g_s.tolist(), "swing_rad": float(swing)}
    out = {
        "model": args.model, "q_rad": q.tolist(), "qd_rad_s": qd.tolist(), "qdd_rad_s2": qdd.tolist(), **extra,
        **base, "D": D.tolist(), "h": h.tolist(), "G": G.tolist(), "tau_base": tau_base.tolist(),
        "tau": tau.tolist(), "tool_point": tip.tolist(), "tool_orientation_rad": float(phi),
    }
    if args.json:
        _print_json(out)
        return
    np.set_printoptions(precision=6, suppress=True)
    print(f"parameters : {arm.params.source}   backend: {arm.backend.name}   model: {args.model}")
    print(f"q          : {np.array(q_deg)} deg  qd: {qd} rad/s  qdd: {qdd} rad/s^2")
    if args.model == "swing":
        print(f"attitude   : pitch {args.pitch:g} deg, roll {args.roll:g} deg")
    else:
        print(f"attitude   : pitch {args.pitch:g} deg, roll {args.roll:g} deg, swing {np.degrees(swing):g} deg")
        print(f"g^S        : {np.array(extra['g_swing'])} m/s^2")
    print(f"g^B        : {g_b} m/s^2")
    print(f"base motion: omega_b {omega_b} rad/s, alpha_b {alpha_b} rad/s^2, a_b {a_b} m/s^2 (in B)")
    print(f"D [kg m^2] :\n{D}")
    print(f"h [N m]    : {h}")
    print(f"G [N m]    : {G}")
    print(f"tau_base   : {tau_base} N m")
    print(f"tau [N m]  : {tau}   (D qdd + h + G + tau_base)")
    if args.model == "swing":
        print(f"tool point : {tip} m in B, orientation {np.degrees(phi):.4f} deg")
    else:
        print(f"tool point : x = {tip[0]:.6f} m, z = {tip[1]:.6f} m, orientation {np.degrees(phi):.4f} deg")


class _ProgressLine:
    """progress(done, total, stage) -> one stderr line per second or so, with the ETA.

    ``stage`` is ``'pass k/m'`` (streamed Monte Carlo: m passes over the samples)."""

    def __init__(self, prefix):
        import time
        self.prefix, self.clock = prefix, time.monotonic
        self.t0, self.last = self.clock(), -1.0

    def __call__(self, done, total, stage):
        now = self.clock()
        if now - self.last < 1.0 and done < total:
            return
        self.last = now
        k, m = (int(v) for v in stage.split()[-1].split("/"))
        frac = ((k - 1) + done / total) / m
        elapsed = now - self.t0
        eta = elapsed * (1 - frac) / frac if frac > 0 else float("nan")
        print(f"{self.prefix}: {stage}: {done:,} of {total:,} samples ({100 * frac:.0f} % done, "
              f"{elapsed:.0f} s, about {eta:.0f} s left)", file=sys.stderr, flush=True)


def _mc(args):
    from .model import ArmModel
    from .montecarlo import monte_carlo
    from .paper.postures import POSTURE_NAMES, find_postures, posture
    if args.q is not None and args.posture is not None:
        raise ValueError("--q: give the joint angles (--q) or a named posture (--posture), not both")
    name = "midrange" if args.q is None and args.posture is None else args.posture
    if name is not None and name not in POSTURE_NAMES:
        raise ValueError(f"--posture: unknown posture {name!r} (valid: {', '.join(POSTURE_NAMES)})")
    for option, value in (("--pitch", args.pitch), ("--roll", args.roll)):
        if not -90.0 < value < 90.0:
            raise ValueError(f"{option}: nominal {option[2:]} must be in (-90, 90) deg, got {value:g}")
    params, posterior = args.params, None
    if args.identified is not None:
        if args.params is not None:
            raise ValueError("--identified: takes its parameters from DIR/identified.toml; "
                             "give --params or --identified, not both")
        from .posterior import load_identified
        params, posterior = load_identified(args.identified)
    arm = ArmModel(params, backend="c")
    if name is None:
        q = _joint_angles(arm, args.q, args.allow_outside_limits)
    else:
        q = posture(name, find_postures(arm) if name != "midrange" else None)
    res = monte_carlo(arm, q, n=args.n, seed=args.seed, pitch_deg=args.pitch, roll_deg=args.roll,
                      attitude_sd_deg=args.attitude_sd_deg, backend=args.backend, n_boot=args.n_boot,
                      ci_method=args.ci_method, progress=_ProgressLine("mc"), posterior=posterior,
                      check_limits=not args.allow_outside_limits)
    summary = {k: {"p95": v["p95"], "ci95": None if v["ci"] is None else list(v["ci"]), "max": v["max"],
                   "mean": v["mean"]} for k, v in res["summary"].items()}
    _print_json({"posture": name, "config": res["config"], "summary": summary})


def _c_sources(args):
    import shutil
    from pathlib import Path
    from .generated import c_library_files
    files = c_library_files()
    if not args.copy:
        print("\n".join(str(f) for f in files))
        return
    dest = Path(args.copy)
    dest.mkdir(parents=True, exist_ok=True)
    for f in files:
        shutil.copyfile(f, dest / f.name)
    print(f"copied {len(files)} files ({', '.join(f.name for f in files)}) to {dest}/; "
          f"compile every .c file, include slopesim.h")


def _terminated(signum, frame):
    raise _Terminated


class _Terminated(KeyboardInterrupt):
    """SIGTERM, handled as Ctrl-C is: results left whole, one line, exit 143."""


def main(argv=None):
    import signal
    import threading
    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGTERM, _terminated)
    parser = build_parser()
    args = parser.parse_args(_join_negative_values(sys.argv[1:] if argv is None else list(argv), parser))
    try:
        if getattr(args, "run", None) is not None:
            args.run(args)
        elif args.command == "eval":
            _eval(args)
        elif args.command == "reproduce":
            from .paper.reproduce import reproduce
            _, md = reproduce(args.out, args.params, quick=args.quick, progress=print,
                              paper_values_file=args.paper_values)
            print(md)
            print(f"results written to {args.out.rstrip('/')}/")
        elif args.command == "mc":
            _mc(args)
        elif args.command == "static":
            from .model import ArmModel
            from .static import gravity_vs_pitch, torque_change
            arm = ArmModel(args.params, backend="c")
            q = _joint_angles(arm, args.q, args.allow_outside_limits)
            pitches = np.arange(0.0, args.pitch + 1e-9, 5.0) if args.pitch > 0 else np.array([0.0])
            G = gravity_vs_pitch(arm, q, pitches, check_limits=False)
            tc = torque_change(arm, q, float(pitches[-1]), check_limits=False)
            _print_json({"q_deg": args.q, "pitch_deg": pitches.tolist(), "G_Nm": G.tolist(),
                              "boom_change_pct": float(tc["boom_pct"]), "norm_change_pct": float(tc["norm_pct"])})
        elif args.command == "ctc":
            from .model import ArmModel
            from .paper.scenarios import SCENARIO_NAMES, run_scenarios, table6_scenarios
            names = args.scenario or list(SCENARIO_NAMES)
            for n in names:
                if n not in SCENARIO_NAMES:
                    raise ValueError(f"--scenario: unknown scenario {n!r} (valid: {', '.join(SCENARIO_NAMES)})")
            arm = ArmModel(args.params, backend="c")
            scen = {k: v for k, v in table6_scenarios(arm.params).items() if k in names}
            runs = {}
            for k, (name, sc) in enumerate(scen.items()):
                print(f"ctc: scenario {name} ({k + 1}/{len(scen)})", file=sys.stderr, flush=True)
                runs.update(run_scenarios(arm, scenarios={name: sc}, backend=args.backend))
            _print_json({k: r.metrics for k, r in runs.items()})
        elif args.command == "trigger":
            from .model import ArmModel
            from .trigger import trigger_pitch
            arm = ArmModel(args.params, backend="c")
            trig = trigger_pitch(arm, args.threshold, n=args.grid)
            out = {"grid_points_per_joint": args.grid, "threshold": args.threshold, "trigger_deg": trig}
            never = [k for k, v in trig.items() if v is None]
            if never:
                out["not_reached"] = {k: f"rho stays below {args.threshold:g} up to 45 deg pitch" for k in never}
            _print_json(out)
        elif args.command == "c-sources":
            _c_sources(args)
        elif args.command == "params":
            from .params import default_params_text, load_params
            if args.params is not None:
                load_params(args.params)   # bounded read, UTF-8, every key checked
                with open(args.params, encoding="utf-8") as fh:
                    sys.stdout.write(fh.read())
            else:
                sys.stdout.write(default_params_text())
    except (ValueError, RuntimeError, OSError) as exc:
        print(f"slopesim: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt as exc:
        where = f"; results in {args.out} unchanged" if getattr(args, "out", None) else ""
        what = "terminated" if isinstance(exc, _Terminated) else "interrupted"
        print(f"slopesim: {what}{where}", file=sys.stderr)
        return 143 if isinstance(exc, _Terminated) else 130
    return 0


if __name__ == "__main__":
    sys.exit(main())
