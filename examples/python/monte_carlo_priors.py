"""Monte Carlo uncertainty study with your own priors, read from a TOML file.

Shows how to drive :func:`slopesim.montecarlo.monte_carlo` (paper Section 2.5,
Table 5) from a small priors file: mechanical priors (masses, CoM distances,
payload) and attitude-estimation priors (pitch and roll sd), plus the run
settings (samples, seed, nominal pitch, posture).  Keys missing from the file
keep the paper's defaults; unknown keys are an error naming the key.  The
printed table gives, per metric, the 95th percentile with its bootstrap
interval, the maximum and the mean.

Run::

    python examples/python/monte_carlo_priors.py                  # the shipped my_priors.toml
    python examples/python/monte_carlo_priors.py --priors mine.toml --n-boot 2000

File layout: see ``my_priors.toml`` next to this script.
"""

import argparse
import sys
import tomllib
from pathlib import Path

import numpy as np

import slopesim
from slopesim.montecarlo import format_summary, monte_carlo

# Resolved next to this file, so the script works from any working directory.
DEFAULT_PRIORS = Path(__file__).resolve().parent / "my_priors.toml"

PRIOR_KEYS = {"mass_rel", "com_rel", "payload_mean", "payload_sd", "pitch_sd_deg", "roll_sd_deg"}
RUN_KEYS = {"n", "seed", "pitch_deg", "posture_deg"}
RUN_DEFAULTS = {"n": 5000, "seed": 42, "pitch_deg": 10.0, "posture_deg": [35.0, -50.0, 10.0]}


def read_priors(path):
    """Parse and check the priors file: (prior keyword arguments, run settings)."""
    try:
        with open(path, "rb") as fh:
            data = tomllib.load(fh)
    except (OSError, tomllib.TOMLDecodeError) as exc:
        raise ValueError(f"cannot read priors file: {exc}") from None

    run = data.pop("run", {})
    if not isinstance(run, dict):
        raise TypeError("'run' must be a table ([run])")
    for key in data:
        if key not in PRIOR_KEYS:
            raise ValueError(f"unknown key {key!r}; expected one of {sorted(PRIOR_KEYS)} or [run]")
    for key in run:
        if key not in RUN_KEYS:
            raise ValueError(f"unknown key {key!r} in [run]; expected one of {sorted(RUN_KEYS)}")

    run = {**RUN_DEFAULTS, **run}
    posture = run["posture_deg"]
    if not (isinstance(posture, list) and len(posture) == 3
            and all(isinstance(v, (int, float)) for v in posture)):
        raise ValueError(f"[run] posture_deg: expected three numbers [deg], got {posture!r}")
    # Value ranges are checked by monte_carlo itself, which names the argument.
    return data, run


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--priors", type=Path, default=DEFAULT_PRIORS,
                    help=f"priors TOML file (default: {DEFAULT_PRIORS.name} next to this script)")
    ap.add_argument("--n-boot", type=int, default=500,
                    help="bootstrap resamples for the p95 interval (0 skips it)")
    args = ap.parse_args()

    try:
        priors, run = read_priors(args.priors)
        result = monte_carlo(slopesim.ArmModel(backend="c"), np.radians(run["posture_deg"]),
                             n=run["n"], seed=run["seed"], pitch_deg=run["pitch_deg"],
                             n_boot=args.n_boot, **priors)
    except (TypeError, ValueError) as exc:
        sys.exit(f"{args.priors}: {exc}")

    print(f"priors from {args.priors}: "
          + (", ".join(f"{k} = {v:g}" for k, v in sorted(priors.items())) or "paper defaults"))
    print(format_summary(result))
    print(f"(metrics: torque_* in % of ||G_true||, tip_* in cm; "
          f"monte_carlo wall time {result['timing_s']['total']:.3f} s)")


if __name__ == "__main__":
    main()
