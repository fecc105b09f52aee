"""The identification workflow end to end, on a simulated machine, and what it buys.

    python examples/python/identification_workflow.py [--out DIR] [--noise-pct 1] [--n 100000]

1. ``slopesim excite``: static holds and a slow Fourier sweep on flat ground and a 10 deg slope;
2. ``slopesim simulate-measurements``: the "true" arm is the E20 set with a bent boom and a
   heavier payload than the engineering estimate (what identification is for), 1 % torque
   noise, 16-bit encoders, a 0.1 deg attitude bias per segment;
3. ``slopesim identify``, with the E20 estimate as the prior;
4. ``slopesim mc`` at the paper's three postures: the engineering priors (paper Section 2.5)
   against the identified posterior (``--identified``), same seed and attitude error.

The same commands work on a real machine's logs (docs/IDENTIFICATION.md).
"""

import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

SLOPESIM = [sys.executable, "-m", "slopesim"]

TRUE_ARM = """
[gravity]
g = 9.81
[base]
x = 0.746
z = 0.551
[boom]
mass = 124.0
length = 1.620
com = 0.70
com_normal = 0.08
limits_deg = [-20.0, 60.0]
[stick]
mass = 49.0
length = 1.190
com = 0.49
limits_deg = [-100.0, 50.0]
[tool]
mass = 16.2
length = 0.638
com = 0.335
limits_deg = [-120.0, 60.0]
"""


def run(*args):
    res = subprocess.run([*SLOPESIM, *map(str, args)], capture_output=True, text=True)
    if res.returncode:
        sys.exit(f"slopesim {' '.join(map(str, args))} failed:\n{res.stderr}")
    return res.stdout


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", help="work folder to keep (default: a temporary one)")
    ap.add_argument("--noise-pct", type=float, default=1.0, help="torque noise, %% of each joint's RMS torque")
    ap.add_argument("--n", type=int, default=10000, help="Monte Carlo samples per posture (default 10000)")
    args = ap.parse_args()
    if args.out is None:
        with tempfile.TemporaryDirectory() as tmp:
            workflow(Path(tmp), args)
    else:
        Path(args.out).mkdir(parents=True, exist_ok=True)
        workflow(Path(args.out), args)


def workflow(out, args):
    (out / "true_arm.toml").write_text(TRUE_ARM)

    run("excite", "--out", out / "design", "--pitch-deg", "0,10")
    run("simulate-measurements", out / "design", "--true", out / "true_arm.toml", "--out", out / "data.csv",
        "--torque-noise-pct", args.noise_pct, "--seed", 1)
    prior_file = out / "prior_e20.toml"          # the engineering estimate (paper Table 2)
    prior_file.write_text(run("params"))
    print(run("identify", out / "data.csv", "--out", out / "identified", "--prior", prior_file))

    rows = []
    for posture in ("midrange", "extended", "tucked"):
        prior = json.loads(run("mc", "--posture", posture, "--n", args.n, "--n-boot", 0))
        ident = json.loads(run("mc", "--posture", posture, "--n", args.n, "--n-boot", 0,
                               "--identified", out / "identified"))
        rows.append((posture, prior["summary"], ident["summary"]))
    print(f"\nMonte Carlo, pitch 10 deg, attitude error 0.25 deg, N = {args.n}, seed 42")
    print("| posture | torque p95, priors [%] | torque p95, identified [%] | tip p95, priors [cm] | "
          "tip p95, identified [cm] |")
    print("|---|---:|---:|---:|---:|")
    for posture, p, i in rows:
        print(f"| {posture} | {p['torque_pct']['p95']:.3f} | {i['torque_pct']['p95']:.3f} | "
              f"{p['tip_cm']['p95']:.3f} | {i['tip_cm']['p95']:.3f} |")
    print("| (mechanical part only) | "
          + " / ".join(f"{p['torque_mech_only_pct']['p95']:.3f}" for _, p, _ in rows) + " | "
          + " / ".join(f"{i['torque_mech_only_pct']['p95']:.3f}" for _, _, i in rows) + " | | |")


if __name__ == "__main__":
    main()
