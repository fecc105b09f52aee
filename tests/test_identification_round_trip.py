"""The round trip of the identification: parameters -> simulate-measurements -> identify.

The acceptance test of the identification: on the designed experiment (slopesim excite's
holds and sweep on flat ground and a 10 deg slope), with 1 % torque noise, 16-bit encoders
and a 0.1 deg attitude bias for the whole record (simulate_measurements' defaults, and
identify's: one bias per dataset), each base parameter's 95 % interval covers the truth in
>= 90 % of the seeded trials, and the identified parameter set predicts G at held-out
postures and slopes within 1 %.

Trials: 300.  The intervals are calibrated (measured over 400 trials at these defaults:
coverage 0.93-0.965 per parameter, standardised-error sd 0.97-1.10), so a 95 % interval
covers in about 94 % of trials; with 100 trials the 90 % bar is then under 2 binomial standard
errors away and one of nine parameters falls below it by chance about one run in five
(seeds 0-99 at these defaults: YYR3 89 %).  With 300 it is about 3 standard errors away.
"""

import numpy as np
import pytest

from slopesim import ArmModel, default_params
from slopesim import regressor as rg
from slopesim.experiment import ExperimentDesign, design_holds, design_sweep, simulate_measurements
from slopesim.identification import identify
from slopesim.measurements import measurements_from_arrays

TRIALS = 300


@pytest.fixture(scope="module")
def design():
    holds = design_holds(n_holds=8, pitch_deg=[0.0, 10.0], seed=0, starts=2, max_iter=60)
    sweep = design_sweep(harmonics=4, period_s=20.0, pitch_deg=[0.0, 10.0], seed=0, max_iter=60)
    return ExperimentDesign(holds=holds, sweep=sweep.trajectory, hold_s=2.0, attitudes=holds.attitudes)


def _identify(design, true, seed, **kw):
    d = simulate_measurements(design, true, torque_noise_pct=1.0, encoder_bits=16, attitude_sd_deg=0.1, seed=seed)
    m = measurements_from_arrays(d["t_s"], d["q_rad"], d["tau_Nm"], d["pitch_rad"], d["roll_rad"],
                                 segment=d["segment"])
    return identify(m, **kw)


def test_intervals_cover_the_truth_in_90_percent_of_100_trials(design):
    true = default_params()
    beta = rg.base_parameters(true)
    hits = np.zeros(len(rg.BASE_NAMES))
    for seed in range(TRIALS):
        res = _identify(design, true, seed)
        assert res.names == rg.BASE_NAMES
        hits += (res.ci95[:, 0] <= beta) & (beta <= res.ci95[:, 1])
    cover = hits / TRIALS
    assert cover.min() >= 0.90, dict(zip(rg.BASE_NAMES, cover))


def test_without_the_attitude_term_the_normal_moments_are_overconfident(design):
    """The attitude bias is what the covariance must carry: ignoring it (attitude_sd_deg=0) the
    MZR intervals miss the truth far more often than 5 %; with it, MZR_k's std is MXR_k times
    the attitude sd (a pitch bias rotates every (MXR_k, MZR_k))."""
    true = default_params()
    beta = rg.base_parameters(true)
    results = [_identify(design, true, s, attitude_sd_deg=0.0) for s in range(30)]
    for link in (1, 2, 3):
        k = rg.BASE_NAMES.index(f"MZR{link}")
        miss = sum(not (r.ci95[k, 0] <= beta[k] <= r.ci95[k, 1]) for r in results)
        assert miss >= 18, (link, miss)          # measured: 25, 28, 28 of 30 (5 % would be 1 or 2)
    res = _identify(design, true, 0)
    for link in (1, 2, 3):
        mzr, mxr = rg.BASE_NAMES.index(f"MZR{link}"), rg.BASE_NAMES.index(f"MXR{link}")
        ratio = res.std[mzr] / (beta[mxr] * np.radians(0.1))
        assert 1.0 <= ratio < 1.05, (link, ratio)     # measured: 1.017, 1.006, 1.001 (torque noise adds a little)


def test_identified_set_predicts_gravity_at_held_out_postures_and_slopes(design, rng):
    true = default_params()
    res = _identify(design, true, seed=123)
    ident, truth = ArmModel(res.params), ArmModel(true)
    lo, hi = np.array(true.limits).T
    q = rng.uniform(lo, hi, (2000, 3))
    pitch = np.radians(rng.uniform(-20.0, 20.0, 2000))
    roll = np.radians(rng.uniform(-10.0, 10.0, 2000))
    g_s = truth.gravity_vector(pitch, roll)
    G_true, G_id = truth.gravity_torque(q, g_s), ident.gravity_torque(q, g_s)
    # relative to each joint's largest static torque over the workspace (a torque near zero has no 1 %)
    scale = np.abs(G_true).max(axis=0)
    err = np.abs(G_id - G_true) / scale
    assert err.max() < 0.01, err.max(axis=0)
