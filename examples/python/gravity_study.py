"""Gravity study at your own slope and posture.

Shows how the gravity torque G(q; g^S) of the boom, stick and tool changes
when the parked chassis stands on a slope instead of level ground (paper
eq. 4, Table 4), and the pitch at which the 10 % sensitivity trigger of
paper eqs. 7-8 fires for this arm.

Run (from anywhere)::

    python examples/python/gravity_study.py
    python examples/python/gravity_study.py --q=20,-80,60 --pitch 15 --roll 3
    python examples/python/gravity_study.py --params my_arm.toml

Angles on the command line are in degrees; write ``--q=-10,-40,0`` (with
``=``) when the first angle is negative, so argparse does not read it as an
option.  Conventions (frames, signs): docs/MODEL.md.
"""

import argparse

import numpy as np

import slopesim
from slopesim.trigger import trigger_pitch

JOINTS = ("boom", "stick", "tool")


def parse_triple(text):
    """'35,-50,10' -> array of three floats (degrees)."""
    values = [float(v) for v in text.split(",")]
    if len(values) != 3:
        raise argparse.ArgumentTypeError(f"expected three comma-separated angles, got {text!r}")
    return np.array(values)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--q", type=parse_triple, default=parse_triple("35,-50,10"),
                    help="posture boom,stick,tool [deg] (default 35,-50,10)")
    ap.add_argument("--pitch", type=float, default=10.0, help="chassis pitch, nose-up > 0 [deg]")
    ap.add_argument("--roll", type=float, default=0.0, help="chassis roll [deg]")
    ap.add_argument("--params", default=None, help="parameter TOML file (default: the E20 set)")
    args = ap.parse_args()

    # load_params validates the file and names any bad key.
    arm = slopesim.ArmModel(slopesim.load_params(args.params))
    q = np.radians(args.q)

    lo, hi = arm.params.limits_array.T
    if np.any(q < lo) or np.any(q > hi):
        print("warning: the posture is outside the joint limits of this parameter set")

    g_level = arm.gravity_vector(0.0, 0.0)
    g_slope = arm.gravity_vector(np.radians(args.pitch), np.radians(args.roll))
    G_level = arm.gravity_torque(q, g_level)
    G_slope = arm.gravity_torque(q, g_slope)
    dG = G_slope - G_level

    print(f"posture q = ({', '.join(f'{v:g}' for v in args.q)}) deg, "
          f"pitch {args.pitch:g} deg, roll {args.roll:g} deg")
    print(f"g^S (swing frame) = [{g_slope[0]:.4f}, {g_slope[1]:.4f}, {g_slope[2]:.4f}] m/s^2"
          "   (g^S_y does no work on the planar joints)")
    print(f"{'joint':<6} {'G level [N m]':>14} {'G slope [N m]':>14} {'change [N m]':>13} {'change':>9}")
    for name, g0, ga, d in zip(JOINTS, G_level, G_slope, dG):
        # A near-zero level torque makes the relative change meaningless.
        pct = f"{100.0 * d / abs(g0):+8.2f}%" if abs(g0) > 1e-6 else "      n/a"
        print(f"{name:<6} {g0:14.2f} {ga:14.2f} {d:+13.2f} {pct}")
    print(f"||dG|| / ||G level|| = {100.0 * np.linalg.norm(dG) / np.linalg.norm(G_level):.2f} %")

    # The trigger is a property of the arm, not of this posture: rho_i is the
    # worst case over a posture grid spanning the joint limits (17^3 points here;
    # the paper's study uses 33^3) and a pure pitch, no roll.
    trig = trigger_pitch(arm, threshold=0.10, n=17)
    print("10 % sensitivity trigger (first pitch, 17^3 posture grid): "
          + ", ".join(f"{k} {v:.2f} deg" for k, v in trig.items()))


if __name__ == "__main__":
    main()
