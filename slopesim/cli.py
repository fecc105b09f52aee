"""Command line: ``slopesim eval``, ``slopesim params``.

Angles on the command line are in degrees; rates in rad/s; every output is SI
with angles in radians (keys say so).
"""

import argparse
import json
import sys

import numpy as np

__all__ = ["main", "build_parser"]


def _triple(name):
    def parse(text):
        try:
            vals = [float(v) for v in text.split(",")]
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name}: expected three comma-separated numbers, got {text!r}")
        if len(vals) != 3 or not all(np.isfinite(vals)):
            raise argparse.ArgumentTypeError(f"{name}: expected three finite comma-separated numbers, got {text!r}")
        return vals
    return parse


def _finite(name):
    def parse(text):
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name}: expected a number, got {text!r}")
        if not np.isfinite(v):
            raise argparse.ArgumentTypeError(f"{name}: must be finite, got {text!r}")
        return v
    return parse


def build_parser():
    ap = argparse.ArgumentParser(prog="slopesim", description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="command", required=True)

    ev = sub.add_parser("eval", help="evaluate D, h, G and tool kinematics at one state",
                        description="Evaluate D(q), h(q, qd), G(q; g^S) and the tool point at one state. "
                                    "Joint angles and attitude in DEGREES; joint rates in RAD/S.")
    ev.add_argument("--q", required=True, type=_triple("--q"), metavar="B,S,T",
                    help="joint angles boom,stick,tool [deg], e.g. 35,-50,10")
    ev.add_argument("--qd", type=_triple("--qd"), default=[0.0, 0.0, 0.0], metavar="B,S,T",
                    help="joint rates [rad/s] (default 0,0,0)")
    ev.add_argument("--pitch", type=_finite("--pitch"), default=0.0, metavar="DEG",
                    help="chassis pitch, nose-up positive [deg] (default 0)")
    ev.add_argument("--roll", type=_finite("--roll"), default=0.0, metavar="DEG",
                    help="chassis roll, right-hand about x_B [deg] (default 0)")
    ev.add_argument("--swing", type=_finite("--swing"), default=0.0, metavar="DEG",
                    help="swing angle about z_B [deg] (default 0)")
    ev.add_argument("--params", metavar="FILE", help="parameter TOML (default: shipped E20 set)")
    ev.add_argument("--backend", choices=("casadi", "c"), default="casadi",
                    help="evaluator: saved CasADi Functions or compiled generated C (default casadi)")
    ev.add_argument("--json", action="store_true", help="print one JSON object instead of text")

    pr = sub.add_parser("params", help="print the default parameter file (TOML)")
    pr.add_argument("--params", metavar="FILE", help="validate FILE and print it instead")
    return ap


def _eval(args):
    from .model import ArmModel
    arm = ArmModel(args.params, backend=args.backend)
    q = np.radians(args.q)
    qd = np.asarray(args.qd, dtype=float)
    g_s = arm.gravity_vector(np.radians(args.pitch), np.radians(args.roll), np.radians(args.swing))
    D, h, G = arm.all_terms(q, qd, g_s)
    tip, _, phi = arm.tool_kinematics(q)
    out = {
        "q_rad": q.tolist(), "qd_rad_s": qd.tolist(), "g_swing": g_s.tolist(),
        "D": D.tolist(), "h": h.tolist(), "G": G.tolist(),
        "tool_point": tip.tolist(), "tool_orientation_rad": float(phi),
    }
    if args.json:
        print(json.dumps(out))
        return
    np.set_printoptions(precision=6, suppress=True)
    print(f"parameters : {arm.params.source}   backend: {arm.backend.name}")
    print(f"q          : {np.array(args.q)} deg  qd: {qd} rad/s")
    print(f"attitude   : pitch {args.pitch:g} deg, roll {args.roll:g} deg, swing {args.swing:g} deg")
    print(f"g^S        : {g_s} m/s^2")
    print(f"D [kg m^2] :\n{D}")
    print(f"h [N m]    : {h}")
    print(f"G [N m]    : {G}")
    print(f"tool point : x = {tip[0]:.6f} m, z = {tip[1]:.6f} m, orientation {np.degrees(phi):.4f} deg")


def main(argv=None):
    args = build_parser().parse_args(argv)
    try:
        if args.command == "eval":
            _eval(args)
        elif args.command == "params":
            from .params import default_params_text, load_params
            if args.params:
                load_params(args.params)
                with open(args.params) as fh:
                    sys.stdout.write(fh.read())
            else:
                sys.stdout.write(default_params_text())
    except ValueError as exc:
        print(f"slopesim: error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
