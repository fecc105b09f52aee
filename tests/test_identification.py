"""Parameter identification (slopesim.identification, `slopesim identify`) on synthetic data.

The data come from the generator below: ArmModel.inverse_dynamics at known parameters on
multi-sine sweeps and static holds at random postures and slopes, plus Gaussian torque noise
(a fraction of each joint's RMS torque).  It does not use slopesim.experiment.
"""

import json
import re
import subprocess
import sys

import numpy as np
import pytest

from slopesim import ArmModel, load_params
from slopesim.identification import consistent_parameters, identify, unexcited_combinations, write_identification
from slopesim.measurements import measurements_from_arrays
from slopesim.regressor import BASE_NAMES, GRAVITY_BASE_INDEX, GRAVITY_BASE_NAMES

HEADER = ["t_s", "q1_rad", "q2_rad", "q3_rad", "tau1_Nm", "tau2_Nm", "tau3_Nm", "pitch_rad", "roll_rad"]


# ----------------------------------------------------------------------------- synthetic data

def synth(prm=None, *, n_moving=6, n_static=4, samples=300, rate=50.0, noise=0.0, seed=0, static_samples=20,
          with_rates=True, fixed_posture=None, fixed_slope=None):
    """Synthetic measurements: a dict of arrays (t, q, qd, qdd, tau, pitch, roll, segment).

    Moving segments: q_j = centre + 3 sines (0.1-0.6 Hz) inside the joint limits, analytic qd, qdd.
    Static holds: a constant posture.  Each segment has its own slope (|pitch| <= 14 deg,
    |roll| <= 6 deg).  Noise: N(0, (noise * RMS(tau_j))^2) per joint, independent.
    """
    arm = ArmModel(prm)
    rng = np.random.default_rng(seed)
    lim = arm.params.limits_array
    mid, half = lim.mean(axis=1), 0.5 * (lim[:, 1] - lim[:, 0])
    parts = []
    for _ in range(n_moving):
        t = np.arange(samples) / rate
        q = np.tile(mid + rng.uniform(-0.3, 0.3, 3) * half, (samples, 1))
        qd, qdd = np.zeros_like(q), np.zeros_like(q)
        for j in range(3):
            for _ in range(3):
                a = rng.uniform(0.05, 0.2) * half[j]
                w = 2 * np.pi * rng.uniform(0.1, 0.6)
                ph = rng.uniform(0, 2 * np.pi)
                q[:, j] += a * np.sin(w * t + ph)
                qd[:, j] += a * w * np.cos(w * t + ph)
                qdd[:, j] -= a * w * w * np.sin(w * t + ph)
        parts.append((t, q, qd, qdd, rng.uniform(-0.25, 0.25), rng.uniform(-0.1, 0.1)))
    for _ in range(n_static):
        t = np.arange(static_samples) / rate
        q0 = mid + rng.uniform(-0.8, 0.8, 3) * half if fixed_posture is None else np.asarray(fixed_posture)
        q = np.tile(q0, (static_samples, 1))
        slope = (rng.uniform(-0.25, 0.25), rng.uniform(-0.1, 0.1)) if fixed_slope is None else fixed_slope
        parts.append((t, q, np.zeros_like(q), np.zeros_like(q), *slope))
    cols = {k: [] for k in ("t", "q", "qd", "qdd", "pitch", "roll", "segment")}
    for k, (t, q, qd, qdd, p, r) in enumerate(parts):
        for name, v in zip(("t", "q", "qd", "qdd"), (t, q, qd, qdd)):
            cols[name].append(v)
        cols["pitch"].append(np.full(len(t), p))
        cols["roll"].append(np.full(len(t), r))
        cols["segment"].append(np.full(len(t), k))
    d = {k: np.concatenate(v) for k, v in cols.items()}
    tau = arm.inverse_dynamics(d["q"], d["qd"], d["qdd"], arm.gravity_vector(d["pitch"], d["roll"]))
    if noise:
        tau = tau + rng.normal(size=tau.shape) * noise * np.sqrt(np.mean(tau ** 2, axis=0))
    d["tau"] = tau
    d["with_rates"] = with_rates
    return d


def as_measurements(d, source="synthetic"):
    wr = d["with_rates"]
    return measurements_from_arrays(d["t"], d["q"], d["tau"], d["pitch"], d["roll"],
                                    qd=d["qd"] if wr else None, qdd=d["qdd"] if wr else None,
                                    segment=d["segment"], source=source)


def write_csv(path, d, rates=True):
    """The data as a measurement CSV (columns deliberately not in the documented order)."""
    cols = ["segment", "tau3_Nm", "t_s", "q1_rad", "q2_rad", "q3_rad", "tau1_Nm", "tau2_Nm", "pitch_rad", "roll_rad"]
    data = [d["segment"], d["tau"][:, 2], d["t"], *d["q"].T, d["tau"][:, 0], d["tau"][:, 1], d["pitch"], d["roll"]]
    if rates:
        cols += ["qd1_rad_s", "qd2_rad_s", "qd3_rad_s", "qdd1_rad_s2", "qdd2_rad_s2", "qdd3_rad_s2"]
        data += [*d["qd"].T, *d["qdd"].T]
    lines = [",".join(cols)]
    for row in zip(*data):
        lines.append(",".join([str(int(row[0]))] + [repr(float(v)) for v in row[1:]]))
    path.write_text("\n".join(lines) + "\n")
    return path


def true_beta(prm=None):
    return ArmModel(prm).inertial_parameters()[1]


def scale_of(names, beta_all):
    """Per-name error scale: |value|, and for an MZR (0 on a straight link) the MXR of its link."""
    full = dict(zip(BASE_NAMES, beta_all))
    return np.array([max(abs(full[n]), abs(full["MXR" + n[3:]])) if n.startswith("MZR") else abs(full[n])
                     for n in names])



def bent_params():
    prm = load_params()
    return prm.replace(com_normal=(0.12, -0.06, 0.04), com=(0.70, 0.50, 0.30), inertia=(20.0, 5.0, 0.4))


def run(*args):
    return subprocess.run([sys.executable, "-m", "slopesim", *args], capture_output=True, text=True)


# ----------------------------------------------------------------------------- recovery

def test_noiseless_recovery_of_the_nine_base_parameters():
    res = identify(as_measurements(synth()))
    beta = true_beta()
    assert res.kind == "full" and res.names == BASE_NAMES
    err = np.abs(res.values - beta) / scale_of(BASE_NAMES, beta)
    assert err.max() < 1e-8, dict(zip(BASE_NAMES, err))
    assert res.unidentifiable == ()
    assert res.residual_rms_fit.max() < 1e-8 and res.residual_rms_holdout.max() < 1e-8
    assert 1 < res.condition_number < 1e3


def test_bent_links_are_recovered_and_the_consistent_set_is_the_truth():
    truth = bent_params()
    res = identify(as_measurements(synth(truth, seed=5)), prior=truth)
    beta = true_beta(truth)
    assert np.abs(res.values - beta).max() / np.abs(beta).max() < 1e-9
    assert abs(res.value("MZR1") - 119.285 * 0.12) < 1e-8
    # the masses come from the prior (= the truth), so com, com_normal and inertia are the truth
    np.testing.assert_allclose(res.params.com_normal, truth.com_normal, rtol=1e-8, atol=1e-10)
    np.testing.assert_allclose(res.params.com, truth.com, rtol=1e-8)
    np.testing.assert_allclose(res.params.inertia, truth.inertia, rtol=1e-7)
    np.testing.assert_allclose(res.params.mass, truth.mass, rtol=0)


def test_one_percent_noise_intervals_cover_the_truth():
    """300 seeded trials on small data sets (~5 ms each): each parameter's 95 % interval covers the
    truth in >= 90 % of them (expected 95 %; with 300 trials 90 % is 4 binomial standard errors
    below, so a correct method fails with probability ~1e-4), and the average coverage is not far
    above 95 % either (intervals not inflated)."""
    beta = true_beta()
    hits = np.zeros(len(BASE_NAMES))
    z = []
    trials = 300
    for seed in range(trials):
        d = synth(n_moving=3, n_static=3, samples=120, noise=0.01, seed=1000 + seed)
        res = identify(as_measurements(d), holdout=0.0, attitude_sd_deg=0.0)   # synth logs the true attitude
        hits += (res.ci95[:, 0] <= beta) & (beta <= res.ci95[:, 1])
        z.append((res.values - beta) / res.std)
    cover = hits / trials
    assert cover.min() >= 0.90, dict(zip(BASE_NAMES, cover))
    assert 0.93 <= cover.mean() <= 0.97, cover
    z = np.array(z)
    # standardised errors: mean ~0, std ~1 (2700 values)
    assert abs(z.mean()) < 0.1 and abs(z.std() - 1) < 0.1, (z.mean(), z.std())


def test_rates_estimated_by_filtering_recover_the_parameters():
    """No rate/acceleration columns: 100 Hz angles, filtered and differentiated per segment."""
    d = synth(n_moving=5, n_static=3, samples=2000, rate=100.0, seed=11, with_rates=False)
    res = identify(as_measurements(d), holdout=0.0)
    beta = true_beta()
    err = np.abs(res.values - beta) / scale_of(BASE_NAMES, beta)
    assert err.max() < 2e-3, dict(zip(BASE_NAMES, err))
    assert all(s.kind == ("moving" if i < 5 else "static") for i, s in enumerate(res.segments))


# ----------------------------------------------------------------------------- static data

def test_static_holds_identify_the_six_gravity_parameters_only():
    d = synth(n_moving=0, n_static=12, seed=2)
    res = identify(as_measurements(d))
    beta = true_beta()[list(GRAVITY_BASE_INDEX)]
    assert res.kind == "static" and res.names == GRAVITY_BASE_NAMES
    assert res.unidentifiable == ("YYR1", "YYR2", "YYR3")
    assert np.abs(res.values - beta).max() / np.abs(beta).max() < 1e-9
    js = res.to_json()
    assert js["kind"] == "static" and js["unidentifiable"] == ["YYR1", "YYR2", "YYR3"]
    assert np.array(js["covariance"]).shape == (6, 6)
    # inertias from the E20 set (not identified), and stated
    np.testing.assert_allclose(res.params.inertia, load_params().inertia)
    assert "inertias about the CoM from the default E20 set" in res.consistency_note


def test_static_only_option_uses_only_the_holds():
    d = synth(n_moving=3, n_static=8, seed=3)
    res = identify(as_measurements(d), static_only=True)
    assert res.kind == "static" and res.roles[:3] == ["excluded"] * 3
    beta = true_beta()[list(GRAVITY_BASE_INDEX)]
    assert np.abs(res.values - beta).max() / np.abs(beta).max() < 1e-9


# ----------------------------------------------------------------------------- identified.toml

def test_identified_toml_reproduces_gravity_and_base_parameters(tmp_path):
    d = synth(n_moving=6, n_static=6, samples=400, noise=0.01, seed=21)
    res = identify(as_measurements(d))
    out = write_identification(res, tmp_path / "ident", plots=False)
    prm = load_params(out / "identified.toml")
    arm_id, arm_true = ArmModel(prm), ArmModel()
    beta_file = dict(zip(BASE_NAMES, arm_id.inertial_parameters()[1]))
    got = np.array([beta_file[n] for n in res.names])
    np.testing.assert_allclose(got, res.values, rtol=1e-12, atol=1e-12 * np.abs(res.values).max())
    # held-out postures and slopes (not in the data): G within 1 % of the joint's gravity-torque scale
    rng = np.random.default_rng(99)
    lim = arm_true.params.limits_array
    q = rng.uniform(lim[:, 0], lim[:, 1], (500, 3))
    g_s = arm_true.gravity_vector(rng.uniform(-0.3, 0.3, 500), rng.uniform(-0.1, 0.1, 500))
    G_true, G_id = arm_true.gravity_torque(q, g_s), arm_id.gravity_torque(q, g_s)
    rel = np.abs(G_id - G_true).max(axis=0) / np.abs(G_true).max(axis=0)
    assert rel.max() < 0.01, rel
    # and the set is complete: every command can use it
    assert run("eval", "--q", "20,-40,0", "--params", str(out / "identified.toml"), "--json").returncode == 0


def test_infeasible_prior_masses_are_adjusted_to_the_closest_feasible():
    truth = load_params()
    res = identify(as_measurements(synth(seed=4)))
    # a tool mass of 5 kg would put its CoM at MXR3 / 5 = 0.957 m > L3 = 0.638 m, and leave a negative
    # inertia about the CoM, YYR3 - MXR3^2 / m3 < 0: the smallest feasible m3 is the larger bound
    m0 = (119.285, 51.29, 5.0)
    prm, adjusted, note = consistent_parameters(res.values, res.names, truth, m0)
    assert adjusted and "adjusted" in note
    mx3, yy3 = res.value("MXR3"), res.value("YYR3")
    bound = max(mx3 / truth.length[2], mx3 ** 2 / yy3)
    assert bound < prm.mass[2] < 1.001 * bound       # feasible now, and the closest: at the bound
    assert prm.mass[0] == pytest.approx(m0[0], rel=0.2)
    beta = ArmModel(prm).inertial_parameters()[1]
    np.testing.assert_allclose(beta, res.values, rtol=1e-10, atol=1e-12)
    assert 0 <= prm.com[2] <= truth.length[2]


def test_no_consistent_set_is_a_clear_error():
    prm = load_params()
    vals = true_beta().copy()
    vals[BASE_NAMES.index("MXR3")] = -1.0
    with pytest.raises(ValueError, match=r"MXR3 = -1 kg m < 0"):
        consistent_parameters(vals, BASE_NAMES, prm, prm.mass)


# ----------------------------------------------------------------------------- excitation

def _parse_combination(text, names):
    v = np.zeros(len(names))
    for sign, coef, name in re.findall(r"([+-]?)\s*([0-9.eE+-]+\s)?\s*([A-Z]{3}\d)", text):
        c = float(coef) if coef else 1.0
        v[names.index(name)] = -c if sign == "-" else c
    return v


def test_unexcited_tool_is_named():
    """Static holds, one posture, one slope (the tool never moves): rank 3 of 6."""
    d = synth(n_moving=0, n_static=5, seed=6, fixed_posture=[0.3, -0.8, 0.2], fixed_slope=(0.1, 0.0))
    with pytest.raises(ValueError) as err:
        identify(as_measurements(d))
    msg = str(err.value)
    assert "numerical rank 3 of 6" in msg and "MXR3" in msg and "MZR3" in msg, msg
    combos = re.findall(r"(?:: |; )([^;:]*?) is not excited", msg)
    assert len(combos) == 3, msg
    arm = ArmModel()
    YG = arm.gravity_regressor(np.array([0.3, -0.8, 0.2]), arm.gravity_vector(0.1, 0.0))
    tool = [c for c in combos if "MXR3" in c]
    assert len(tool) == 1 and "MXR1" not in tool[0] and "MXR2" not in tool[0]
    for c in combos:   # each named direction really leaves every torque unchanged
        v = _parse_combination(c, GRAVITY_BASE_NAMES)
        assert np.linalg.norm(YG @ v) < 1e-5 * np.linalg.norm(YG) * np.linalg.norm(v), (c, YG @ v)
    # and a prior makes it identifiable: the direction is then fixed by the prior
    res = identify(as_measurements(d), prior=load_params())
    assert len(res.prior_determined) == 3


def test_unexcited_combinations_text():
    names = ("MXR3", "MZR3")
    assert unexcited_combinations([[2.0, 1.0]], names) == ["MXR3 + 0.5 MZR3"]
    assert unexcited_combinations([[0.0, -3.0]], names) == ["MZR3"]
    assert unexcited_combinations([[1.0, -0.25]], names) == ["MXR3 - 0.25 MZR3"]


# ----------------------------------------------------------------------------- prior, hold-out, outliers

def test_prior_regularises_toward_its_base_parameters():
    d = synth(n_moving=3, n_static=3, samples=120, noise=0.01, seed=7)
    prior = load_params().replace(mass=(100.0, 45.0, 13.0))
    pb = true_beta(prior)
    free = identify(as_measurements(d), holdout=0.0)
    tight = identify(as_measurements(d), prior=prior, prior_rel_std=1e-7, holdout=0.0)
    loose = identify(as_measurements(d), prior=prior, prior_rel_std=1e4, holdout=0.0)
    np.testing.assert_allclose(tight.values, pb, rtol=1e-4, atol=1e-6)
    np.testing.assert_allclose(loose.values, free.values, rtol=1e-6, atol=1e-6)
    js = tight.to_json()
    assert js["parameters"][0]["prior_value"] == pytest.approx(pb[0])
    # the posterior std never exceeds the data-only std
    assert np.all(identify(as_measurements(d), prior=prior, holdout=0.0).std <= free.std * (1 + 1e-9))
    # masses of the consistent set from the prior
    assert tight.params.mass == prior.mass


def test_holdout_choices():
    d = synth(n_moving=10, n_static=5, seed=8, noise=0.01)
    m = as_measurements(d)
    res = identify(m)
    assert [i + 1 for i, r in enumerate(res.roles) if r == "holdout"] == [5, 10, 15]
    assert res.residual_rms_holdout is not None
    assert np.all(res.residual_rms_holdout < 2 * res.residual_rms_fit)
    res = identify(m, holdout_segments=[1, 2])
    assert [i + 1 for i, r in enumerate(res.roles) if r == "holdout"] == [1, 2]
    res = identify(m, holdout=0.2)
    assert sum(r == "holdout" for r in res.roles) == 3   # 2 of 10 moving, 1 of 5 static
    res = identify(as_measurements(synth(n_moving=3, n_static=2, seed=8)))
    assert res.residual_rms_holdout is None and "too few moving segments (3)" in res.holdout_note
    with pytest.raises(ValueError, match="holdout_segments: 99 is not a segment number"):
        identify(m, holdout_segments=[99])
    with pytest.raises(ValueError, match=r"holdout: must be in \[0, 0.9\]"):
        identify(m, holdout=1.5)


def test_outliers_are_reported_with_file_and_row(tmp_path):
    d = synth(n_moving=4, n_static=2, seed=9, noise=0.01)
    d["tau"][123, 1] += 500.0          # a glitch on the stick torque at data row 124
    f = write_csv(tmp_path / "glitch.csv", d)
    res = identify([str(f)], holdout=0.0)
    worst = res.outliers["worst"][0]
    assert res.outliers["count"] >= 1
    assert (worst["file"], worst["data_row"], worst["line"], worst["joint"]) == (str(f), 124, 125, 2)
    assert worst["z"] > 10


def test_too_few_samples():
    d = synth(n_moving=0, n_static=1, static_samples=2, seed=10)
    with pytest.raises(ValueError, match="too few samples to identify 6 parameters: 2 fitted samples"):
        identify(as_measurements(d))


# ----------------------------------------------------------------------------- CLI

def test_cli_end_to_end(tmp_path):
    d = synth(n_moving=10, n_static=5, seed=12, noise=0.01)
    f1 = write_csv(tmp_path / "sweeps.csv", d, rates=True)
    s = synth(n_moving=0, n_static=6, seed=13, noise=0.01)
    f2 = write_csv(tmp_path / "holds.csv", s, rates=False)
    out = tmp_path / "ident"
    r = run("identify", str(f1), str(f2), "--out", str(out))
    assert r.returncode == 0, r.stderr
    assert {p.name for p in out.iterdir()} == {"identified.toml", "base_parameters.json", "report.md",
                                               "torque_fit.png", "torque_holdout.png", "provenance.json"}
    js = json.loads((out / "base_parameters.json").read_text())
    for key in ("slopesim_version", "kind", "names", "parameters", "covariance", "unidentifiable",
                "condition_number", "n_samples", "n_segments", "residual_rms_Nm", "outliers", "provenance"):
        assert key in js, key
    assert js["kind"] == "full" and js["names"] == list(BASE_NAMES)
    assert set(js["parameters"][0]) >= {"name", "expression", "unit", "value", "std", "ci95"}
    cov = np.array(js["covariance"])
    assert cov.shape == (9, 9) and np.allclose(cov, cov.T) and np.all(np.linalg.eigvalsh(cov) > 0)
    assert [p["std"] for p in js["parameters"]] == pytest.approx(np.sqrt(np.diag(cov)).tolist())
    beta = true_beta()
    vals = np.array([p["value"] for p in js["parameters"]])
    sd = np.array([p["std"] for p in js["parameters"]])
    assert np.all(np.abs(vals - beta) < 5 * sd)
    assert len(js["residual_rms_Nm"]["fit"]) == 3 and len(js["residual_rms_Nm"]["holdout"]) == 3
    files = js["provenance"]["files"]
    assert [f["path"] for f in files] == [str(f1), str(f2)] and all(len(f["sha256"]) == 64 for f in files)
    assert js["n_segments"] == 21 - 4          # every 5th moving (2 of 10) and static (2 of 11) held out
    md = (out / "report.md").read_text()
    assert "](torque_fit.png)" in md and "](torque_holdout.png)" in md and "condition number" in md
    assert (out / "torque_fit.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    prm = load_params(out / "identified.toml")
    got = dict(zip(BASE_NAMES, ArmModel(prm).inertial_parameters()[1]))
    np.testing.assert_allclose([got[n] for n in BASE_NAMES], vals, rtol=1e-12, atol=1e-12)
    assert run("static", "--q", "20,-40,0", "--params", str(out / "identified.toml")).returncode == 0
    # a second run replaces the folder as a unit
    r = run("identify", str(f2), "--out", str(out), "--static-only")
    assert r.returncode == 0, r.stderr
    js2 = json.loads((out / "base_parameters.json").read_text())
    assert js2["kind"] == "static" and js2["unidentifiable"] == ["YYR1", "YYR2", "YYR3"]
    assert not (out / "torque_holdout.png").exists() or js2["residual_rms_Nm"]["holdout"] is not None
    assert "NOT identified" in (out / "identified.toml").read_text()


def test_cli_bad_input_is_one_line_and_exit_2(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text(",".join(HEADER) + "\n0,0.1,0.2,0.3,1,2,3,0,0\n0.1,0.1,abc,0.3,1,2,3,0,0\n")
    out = tmp_path / "o"
    r = run("identify", str(bad), "--out", str(out))
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("slopesim: error: ")
    assert str(bad) in lines[0] and "data row 2 (line 3)" in lines[0] and "'q2_rad'" in lines[0]
    assert not out.exists()
    r = run("identify", str(tmp_path / "missing.csv"), "--out", str(out))
    assert r.returncode == 2 and "missing.csv: cannot be read" in r.stderr and not out.exists()
    # the unexcited error through the CLI, one line
    d = synth(n_moving=0, n_static=3, seed=6, fixed_posture=[0.3, -0.8, 0.2], fixed_slope=(0.1, 0.0))
    f = write_csv(tmp_path / "one_posture.csv", d)
    r = run("identify", str(f), "--out", str(out))
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1 and "is not excited" in r.stderr
    # an existing non-result folder is not replaced
    other = tmp_path / "mine"
    other.mkdir()
    (other / "notes.txt").write_text("keep")
    d = synth(n_moving=2, n_static=2, seed=1)
    r = run("identify", str(write_csv(tmp_path / "ok.csv", d)), "--out", str(other))
    assert r.returncode == 2 and (other / "notes.txt").read_text() == "keep"


# ----------------------------------------------------------------------------- review fixes (issue 12)

def test_attitude_term_is_kept_when_a_prior_makes_a_rank_deficient_problem_solvable():
    """One static hold at one slope: rank 3 of 6, solvable only with the prior.  The attitude bias
    still moves the data-determined combinations, so the std must grow with attitude_sd_deg."""
    d = synth(n_moving=0, n_static=1, static_samples=200, seed=6, noise=0.01,
              fixed_posture=[0.3, -0.8, 0.2], fixed_slope=(0.1, 0.0))
    m = as_measurements(d)
    stds = [identify(m, prior=load_params(), attitude_sd_deg=a).std for a in (0.0, 0.5, 2.0)]
    assert np.all(stds[1] >= stds[0]) and np.all(stds[2] >= stds[1])
    assert np.any(stds[1] > stds[0] * (1 + 1e-5)) and np.any(stds[2] > stds[0] * 1.01), stds


def test_masses_are_found_from_a_feasible_start_built_from_the_tool():
    from slopesim.identification import _feasible_starts, _violations
    truth = load_params()
    beta = true_beta()
    full = dict(zip(BASE_NAMES, beta))
    for m0 in [(119.285, 0.5, 0.5), (1.0, 1.0, 1.0), (500.0, 0.5, 300.0)]:
        starts = _feasible_starts(full, m0, truth.length, (None,) * 3, 2e-6)
        assert starts and all(not _violations(full, m, truth.length, (None,) * 3, 1e-6) for m in starts)
        prm, adjusted, _ = consistent_parameters(beta, BASE_NAMES, truth, m0)
        assert adjusted and not _violations(full, np.array(prm.mass), truth.length, (None,) * 3)
        np.testing.assert_allclose(ArmModel(prm).inertial_parameters()[1], beta, rtol=1e-10, atol=1e-12)


def test_no_consistent_set_with_a_prior_explains_why_and_does_not_suggest_a_prior():
    """What a prior with stick and tool masses of 0.5 kg did to good data (review of issue 12): it
    pulled YYR3 to 0.19 kg m^2 while the data fix MXR3 = 5.15 kg m, so the tool needs
    m3 >= MXR3^2 / YYR3 = 140 kg, more than the stick's first moment can carry: no masses work,
    and the error says why, without suggesting the prior that was given."""
    prm = load_params()
    vals = true_beta().copy()
    vals[BASE_NAMES.index("YYR3")] = 0.19
    vals[BASE_NAMES.index("MXR3")] = 5.15
    for given, hint in ((True, "--prior-rel-std"), (False, "(--prior)")):
        with pytest.raises(ValueError, match="no physically consistent parameter set") as err:
            consistent_parameters(vals, BASE_NAMES, prm, (119.285, 0.5, 0.5), prior_given=given)
        msg = str(err.value)
        assert hint in msg and "stick's first moment MXR2" in msg and "at least 139.6 kg beyond it" in msg, msg
        assert given is False or "(--prior)" not in msg


def test_holding_out_every_segment_is_a_clear_error():
    d = synth(n_moving=2, n_static=2, seed=15)
    with pytest.raises(ValueError, match=r"holdout_segments \(--holdout-segments\): every usable segment "
                                         r"\(1, 2, 3, 4\) is held out"):
        identify(as_measurements(d), holdout_segments=[1, 2, 3, 4])
    res = identify(as_measurements(d), holdout=0.0)
    assert "holdout 0" in res.holdout_note and "too few" not in res.holdout_note


def test_the_same_file_twice_and_too_many_samples_are_refused(tmp_path, monkeypatch):
    import slopesim.identification as si
    d = synth(n_moving=3, n_static=2, seed=16, noise=0.01)
    f = write_csv(tmp_path / "a.csv", d)
    g = tmp_path / "copy.csv"
    g.write_bytes(f.read_bytes())
    with pytest.raises(ValueError, match=rf"{g} and {f} hold the same data .*sqrt\(2\)"):
        identify([str(f), str(g)])
    monkeypatch.setattr(si, "MAX_TOTAL_SAMPLES", 100)
    with pytest.raises(ValueError, match=r"more than 100 samples in all"):
        identify([str(f)])


def test_attitude_bias_is_per_dataset_by_default():
    d1 = synth(n_moving=4, n_static=3, seed=17, noise=0.01)
    d2 = synth(n_moving=4, n_static=3, seed=18, noise=0.01)
    ms = [as_measurements(d1, "a"), as_measurements(d2, "b")]
    res = identify(ms, attitude_sd_deg=0.5)
    assert res.options["attitude_bias_per"] == "dataset"
    per_seg = identify(ms, attitude_sd_deg=0.5, attitude_bias_per="segment")
    # one bias shared by a whole file cannot average out over its segments: wider MZR intervals
    k = BASE_NAMES.index("MZR1")
    assert res.std[k] > 1.15 * per_seg.std[k], (res.std[k], per_seg.std[k])   # measured: 1.24 times


def test_identify_refuses_to_replace_another_commands_folder(tmp_path):
    from slopesim.experiment import design_holds, design_sweep, write_design
    d = synth(n_moving=3, n_static=3, seed=19, noise=0.01)
    res = identify(as_measurements(d))
    design = tmp_path / "design"
    write_design(design, design_holds(n_holds=2, starts=1, max_iter=5), design_sweep(harmonics=2, max_iter=5))
    before = sorted(p.name for p in design.iterdir())
    with pytest.raises(ValueError, match=r"holds the results of 'slopesim excite', which 'slopesim identify' "
                                         r"does not replace; choose another --out"):
        write_identification(res, design, plots=False)
    assert sorted(p.name for p in design.iterdir()) == before
    ident = write_identification(res, tmp_path / "ident", plots=False)
    with pytest.raises(ValueError, match=r"holds the results of 'slopesim identify', which 'slopesim excite'"):
        write_design(ident, design_holds(n_holds=2, starts=1, max_iter=5), design_sweep(harmonics=2, max_iter=5))
    assert (ident / "base_parameters.json").is_file()
    assert json.loads((ident / "provenance.json").read_text())["command"] == "identify"
    write_identification(res, ident, plots=False)             # its own folder: replaced
    # an older identify folder (provenance without "command") is recognised by its files
    prov = json.loads((ident / "provenance.json").read_text())
    del prov["command"]
    (ident / "provenance.json").write_text(json.dumps(prov))
    write_identification(res, ident, plots=False)
    odd = tmp_path / "odd"
    odd.mkdir()
    (odd / "provenance.json").write_text("{}")
    (odd / "x.txt").write_text("?")
    with pytest.raises(ValueError, match="unknown command"):
        write_identification(res, odd, plots=False)
