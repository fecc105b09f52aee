"""Experiment design (slopesim excite) and simulated measurements (slopesim simulate-measurements)."""

import csv
import json
import math
import subprocess
import sys

import numpy as np
import pytest

from slopesim import ArmModel
from slopesim.experiment import (
    DERIVATIVE_COLUMNS,
    MEASUREMENT_COLUMNS,
    ExperimentDesign,
    base_condition,
    design_holds,
    design_sweep,
    gravity_condition,
    load_design,
    simulate_measurements,
    write_design,
    write_measurements_csv,
)

ATT = [0.0, 10.0]                       # design slope pitches [deg]
SMALL_SWEEP = dict(harmonics=3, max_iter=60, pitch_deg=ATT, seed=3)


def csv_rows(path):
    """The CSV rows of a file, its leading '#' provenance comment lines left out."""
    with open(path) as fh:
        return [r for r in csv.reader(fh) if not r[0].startswith("#")]


def run_cli(*args):
    return subprocess.run([sys.executable, "-m", "slopesim", *args], capture_output=True, text=True)


@pytest.fixture(scope="module")
def arm():
    return ArmModel()


@pytest.fixture(scope="module")
def holds():
    return design_holds(n_holds=5, starts=2, pitch_deg=ATT, seed=3)


@pytest.fixture(scope="module")
def sweep():
    return design_sweep(**SMALL_SWEEP)


@pytest.fixture(scope="module")
def design_dir(tmp_path_factory, holds, sweep):
    out = tmp_path_factory.mktemp("design") / "excite"
    write_design(out, holds, sweep)
    return out


def fourier(doc, t):
    """q, qd, qdd of trajectory.json's coefficients, written out here independently."""
    q0, a, b, T = (np.asarray(doc["q0_rad"]), np.asarray(doc["a_rad_s"]), np.asarray(doc["b_rad_s"]),
                   doc["period_s"])
    w = 2 * np.pi / T
    q = np.tile(q0, (len(t), 1)).astype(float)
    qd, qdd = np.zeros_like(q), np.zeros_like(q)
    for j in range(3):
        for k in range(1, a.shape[1] + 1):
            wk = w * k
            q[:, j] += a[j, k - 1] / wk * np.sin(wk * t) - b[j, k - 1] / wk * np.cos(wk * t)
            qd[:, j] += a[j, k - 1] * np.cos(wk * t) + b[j, k - 1] * np.sin(wk * t)
            qdd[:, j] += -a[j, k - 1] * wk * np.sin(wk * t) + b[j, k - 1] * wk * np.cos(wk * t)
    return q, qd, qdd


# ----------------------------------------------------------------------------- holds
def test_holds_within_limits_and_better_than_random(arm, holds):
    lim = arm.params.limits_array
    m = holds.margin
    assert holds.q.shape == (5, 3)
    assert np.all(holds.q >= lim[:, 0] + m - 1e-12) and np.all(holds.q <= lim[:, 1] - m + 1e-12)
    att = np.radians([[p, 0.0] for p in ATT])
    cond = gravity_condition(arm, holds.q, att)
    assert cond == pytest.approx(holds.cond, rel=1e-12)
    # naive design measured here: random postures in the same box with the same seed
    rng = np.random.default_rng(3)
    naive = rng.uniform(lim[:, 0] + m, lim[:, 1] - m, size=(5, 3))
    assert np.allclose(naive, holds.baseline_q)
    naive_cond = gravity_condition(arm, naive, att)
    assert cond < 0.8 * naive_cond, (cond, naive_cond)
    # and better than a second, differently seeded random design
    other = np.random.default_rng(99).uniform(lim[:, 0] + m, lim[:, 1] - m, size=(5, 3))
    assert cond < gravity_condition(arm, other, att)


def test_holds_deterministic(holds):
    again = design_holds(n_holds=5, starts=2, pitch_deg=ATT, seed=3)
    assert np.array_equal(again.q, holds.q)
    different = design_holds(n_holds=5, starts=2, pitch_deg=ATT, seed=4)
    assert not np.array_equal(different.q, holds.q)


def test_gravity_regressor_stack_rank(arm, holds):
    """The designed holds identify all 6 gravity base parameters (full column rank)."""
    Y = np.vstack([arm.gravity_regressor(holds.q, arm.gravity_vector(math.radians(p), 0.0)).reshape(-1, 6)
                   for p in ATT])
    assert np.linalg.matrix_rank(Y) == 6


# ----------------------------------------------------------------------------- sweep
def test_sweep_respects_limits_on_fine_grid(arm, sweep):
    doc = sweep.trajectory.to_dict()
    t = np.linspace(0.0, doc["period_s"], 20001)
    q, qd, qdd = fourier(doc, t)
    lim = arm.params.limits_array
    m = math.radians(5.0)
    assert np.all(q >= lim[:, 0] + m - 1e-9) and np.all(q <= lim[:, 1] - m + 1e-9)
    assert np.abs(qd).max() <= 0.3 + 1e-9
    assert np.abs(qdd).max() <= 0.5 + 1e-9
    # it moves (not a trivial design that satisfies the limits by standing still)
    assert np.all(np.ptp(q, axis=0) > math.radians(5.0))
    assert np.abs(qd).max() > 0.1
    # starts at rest, periodic
    assert np.allclose(qd[0], 0.0, atol=1e-12) and np.allclose(qdd[0], 0.0, atol=1e-12)
    assert np.allclose(q[0], q[-1], atol=1e-12)


def test_sweep_analytic_derivatives(sweep):
    t = np.linspace(0.0, sweep.trajectory.period, 4001)
    q, qd, qdd = sweep.trajectory.evaluate(t)
    dt = t[1] - t[0]
    assert np.allclose(np.gradient(q, dt, axis=0)[2:-2], qd[2:-2], atol=1e-5)
    assert np.allclose(np.gradient(qd, dt, axis=0)[2:-2], qdd[2:-2], atol=1e-5)


def test_sweep_condition_better_than_baselines(arm, sweep):
    att = np.radians([[p, 0.0] for p in ATT])
    t = np.arange(int(round(sweep.trajectory.period * 100)) + 1) / 100.0
    cond = base_condition(arm, *fourier(sweep.trajectory.to_dict(), t), att, scaled=True)
    assert cond == pytest.approx(sweep.cond, rel=1e-9)
    for name in ("random", "single_sine"):
        base = sweep.baselines[name]["trajectory"].to_dict()
        qb, qdb, qddb = fourier(base, t)
        assert np.abs(qdb).max() <= 0.3 + 1e-9 and np.abs(qddb).max() <= 0.5 + 1e-9
        bc = base_condition(arm, qb, qdb, qddb, att, scaled=True)
        assert bc == pytest.approx(sweep.baselines[name]["cond"], rel=1e-9)
        assert cond < 0.8 * bc, (name, cond, bc)
    Y = np.vstack([arm.base_regressor(*fourier(sweep.trajectory.to_dict(), t), arm.gravity_vector(a, b))
                   .reshape(-1, 9) for a, b in att])
    assert np.linalg.matrix_rank(Y) == 9


def test_sweep_deterministic(sweep):
    again = design_sweep(**SMALL_SWEEP)
    assert np.array_equal(again.trajectory.a, sweep.trajectory.a)
    assert np.array_equal(again.trajectory.b, sweep.trajectory.b)
    assert np.array_equal(again.trajectory.q0, sweep.trajectory.q0)


def test_sweep_per_joint_limits(arm):
    s = design_sweep(harmonics=2, max_iter=30, qd_max=[0.1, 0.2, 0.3], qdd_max=0.2, seed=1)
    t = np.linspace(0.0, s.trajectory.period, 20001)
    _, qd, qdd = s.trajectory.evaluate(t)
    assert np.all(np.abs(qd).max(axis=0) <= np.array([0.1, 0.2, 0.3]) + 1e-9)
    assert np.abs(qdd).max() <= 0.2 + 1e-9


@pytest.mark.parametrize("kwargs, match", [
    (dict(harmonics=1), "harmonics"), (dict(harmonics=25), "harmonics"), (dict(period_s=0.5), "period_s"),
    (dict(qd_max=-1.0), "qd_max"), (dict(qd_max=[0.1, 0.2]), "qd_max"), (dict(qdd_max=float("nan")), "qdd_max"),
    (dict(pitch_deg=[0, 80]), "pitch_deg"), (dict(margin_deg=60.0), "margin_deg"),
    (dict(roll_deg=[1, 2, 3], pitch_deg=[0, 1]), "roll_deg"),
])
def test_sweep_bad_options(kwargs, match):
    with pytest.raises(ValueError, match=match):
        design_sweep(**kwargs)


def test_holds_bad_options():
    with pytest.raises(ValueError, match="holds"):
        design_holds(n_holds=1)
    with pytest.raises(ValueError, match="margin_deg"):
        design_holds(margin_deg=-1)


# ----------------------------------------------------------------------------- design folder
def test_design_folder_contents(design_dir, holds, sweep):
    names = {p.name for p in design_dir.iterdir()}
    assert {"holds.csv", "trajectory.json", "trajectory.csv", "trajectory.png", "report.md",
            "provenance.json"} <= names
    with open(design_dir / "holds.csv") as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == 5
    assert np.allclose([[float(r[f"q{j}_deg"]) for j in (1, 2, 3)] for r in rows], np.degrees(holds.q), atol=1e-7)
    assert all(float(r["hold_s"]) == 2.0 for r in rows)
    doc = json.loads((design_dir / "trajectory.json").read_text())
    assert doc["sweep"]["condition_numbers"]["cond_Y_b_column_scaled"] == pytest.approx(sweep.cond)
    assert doc["holds"]["cond_Y_G"] == pytest.approx(holds.cond)
    assert doc["sweep"]["limits"]["qd_max_rad_s"] == [0.3] * 3
    assert [a["pitch"] for a in doc["attitudes_deg"]] == pytest.approx(ATT)
    tr = np.loadtxt(design_dir / "trajectory.csv", delimiter=",", skiprows=1)
    q, qd, qdd = fourier(doc["sweep"], tr[:, 0])
    assert np.allclose(tr[:, 1:4], q, atol=1e-12) and np.allclose(tr[:, 4:7], qd, atol=1e-12)
    assert np.allclose(tr[:, 7:10], qdd, atol=1e-12)
    report = (design_dir / "report.md").read_text()
    assert f"{holds.cond:.4g}" in report and f"{sweep.cond:.4g}" in report
    assert (design_dir / "trajectory.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    d = load_design(design_dir)
    assert np.allclose(d.hold_q, holds.q, atol=1e-9) and d.hold_s == 2.0
    assert np.allclose(d.attitudes, np.radians([[p, 0.0] for p in ATT]))


def test_design_folder_replaced_as_unit(tmp_path, holds, sweep):
    out = tmp_path / "d"
    write_design(out, holds, sweep)
    (out / "stale.txt").write_text("from an older run")
    write_design(out, holds, sweep)
    assert not (out / "stale.txt").exists() and (out / "holds.csv").is_file()
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]   # no staging left behind


# ----------------------------------------------------------------------------- measurements
EXACT = dict(torque_noise_pct=0.0, torque_noise_abs=0.0, attitude_sd_deg=0.0, encoder_resolution_rad=0.0)


def test_zero_noise_reproduces_inverse_dynamics(design_dir):
    data = simulate_measurements(design_dir, None, rate_hz=50.0, **EXACT)
    ref = ArmModel(backend="reference")          # the independent CasADi twin
    doc = json.loads((design_dir / "trajectory.json").read_text())
    cfg = data["config"]
    assert [s["kind"] for s in cfg["segments"]] == ["hold"] * 10 + ["sweep"] * 2
    holds_q = np.radians(np.loadtxt(design_dir / "holds.csv", delimiter=",", skiprows=1)[:, 1:4])
    seg = data["segment"]
    assert np.array_equal(np.unique(seg), np.arange(12))
    for k, s in enumerate(cfg["segments"]):
        sel = seg == k
        pitch = math.radians(ATT[s["attitude"]])
        g_s = ref.gravity_vector(pitch, 0.0)
        assert np.all(data["pitch_rad"][sel] == pitch) and np.all(data["roll_rad"][sel] == 0.0)
        if s["kind"] == "hold":
            qh = holds_q[k % 5]
            assert np.all(data["q_rad"][sel] == data["q_rad"][sel][0])
            assert np.allclose(data["q_rad"][sel][0], qh, atol=1e-12)
            G = ref.gravity_torque(qh, g_s)
            assert np.allclose(data["tau_Nm"][sel], G, rtol=1e-12, atol=1e-9)
        else:
            t = data["t_s"][sel] - data["t_s"][sel][0]
            q, qd, qdd = fourier(doc["sweep"], t)
            assert np.allclose(data["q_rad"][sel], q, atol=1e-12)
            assert np.allclose(data["qd_rad_s"][sel], qd, atol=1e-12)
            tau = ref.inverse_dynamics(q, qd, qdd, g_s)
            assert np.allclose(data["tau_Nm"][sel], tau, rtol=1e-10, atol=1e-8)
            assert t[-1] == pytest.approx(doc["sweep"]["period_s"])
    # segments are separated by a time gap
    ends = np.flatnonzero(np.diff(seg))
    assert np.all(np.diff(data["t_s"])[ends] > 0.5)


def test_quantisation_step(design_dir):
    for kwargs, res in ((dict(encoder_bits=12), 2 * np.pi / 4096), (dict(encoder_resolution_rad=1e-3), 1e-3),
                        (dict(), 2 * np.pi / 65536)):
        data = simulate_measurements(design_dir, None, torque_noise_pct=0.0, attitude_sd_deg=0.0, **kwargs)
        assert data["config"]["encoder_resolution_rad"] == pytest.approx(res, rel=1e-15)
        q, qt = data["q_rad"], data["q_true_rad"]
        n = q / res
        assert np.allclose(n, np.round(n), atol=1e-6)
        assert np.abs(q - qt).max() <= res / 2 * (1 + 1e-9)
        assert np.abs(q - qt).max() > 0.3 * res          # it does quantise
        steps = np.abs(np.diff(q[data["segment"] == data["segment"].max()], axis=0))
        steps = steps[steps > 0]
        assert steps.min() == pytest.approx(res, rel=1e-6)


def test_torque_noise_statistics(design_dir):
    base = simulate_measurements(design_dir, None, **EXACT)
    rms = np.sqrt(np.mean(base["tau_true_Nm"] ** 2, axis=0))
    data = simulate_measurements(design_dir, None, torque_noise_pct=2.0, torque_noise_abs=0.0, seed=7)
    err = data["tau_Nm"] - data["tau_true_Nm"]
    assert np.allclose(data["tau_true_Nm"], base["tau_true_Nm"])
    sd = err.std(axis=0)
    assert np.allclose(sd, 0.02 * rms, rtol=0.05), (sd, 0.02 * rms)   # ~7000 samples: sd known to ~1 %
    assert np.all(np.abs(err.mean(axis=0)) < 4 * 0.02 * rms / np.sqrt(len(err)))
    data = simulate_measurements(design_dir, None, torque_noise_pct=0.0, torque_noise_abs=3.0, seed=7)
    assert np.allclose((data["tau_Nm"] - data["tau_true_Nm"]).std(axis=0), 3.0, rtol=0.05)
    data = simulate_measurements(design_dir, None, torque_noise_pct=1.0, torque_noise_abs=3.0, seed=7)
    expect = np.sqrt((0.01 * rms) ** 2 + 9.0)
    assert np.allclose(data["config"]["torque_noise_sd_Nm"], expect)
    assert np.allclose((data["tau_Nm"] - data["tau_true_Nm"]).std(axis=0), expect, rtol=0.05)


def test_attitude_error_models(arm):
    mid = arm.params.limits_array.mean(axis=1)
    design = ExperimentDesign(holds=np.tile(mid, (400, 1)), hold_s=0.5)
    # default: one bias for the whole record (an IMU's bias is common to a log; identify's default too)
    d = simulate_measurements(design, None, rate_hz=10.0, attitude_sd_deg=0.5, pitch_deg=5.0, seed=1)
    assert d["config"]["attitude_error"] == "dataset"
    for key in ("pitch", "roll"):
        err = d[f"{key}_rad"] - d[f"{key}_true_rad"]
        assert np.all(err == err[0]) and 0 < abs(err[0]) < math.radians(2.5)
    biases = [simulate_measurements(design, None, rate_hz=10.0, attitude_sd_deg=0.5, seed=s)["pitch_rad"][0]
              for s in range(200)]
    assert np.std(biases) == pytest.approx(math.radians(0.5), rel=0.15)
    d = simulate_measurements(design, None, rate_hz=10.0, attitude_sd_deg=0.5, pitch_deg=5.0, seed=1,
                              attitude_error="segment")
    err = d["pitch_rad"] - d["pitch_true_rad"]
    seg = d["segment"]
    per_seg = np.array([err[seg == k] for k in range(400)])
    assert np.all(per_seg == per_seg[:, :1])            # one bias per segment
    assert per_seg[:, 0].std() == pytest.approx(math.radians(0.5), rel=0.15)
    assert np.all(d["pitch_true_rad"] == math.radians(5.0))
    d = simulate_measurements(design, None, rate_hz=10.0, attitude_sd_deg=0.5, attitude_error="sample", seed=1)
    err = d["roll_rad"] - d["roll_true_rad"]
    assert err.std() == pytest.approx(math.radians(0.5), rel=0.06)
    assert np.abs(np.corrcoef(err[:-1], err[1:])[0, 1]) < 0.1


def test_determinism_by_seed(design_dir):
    a = simulate_measurements(design_dir, None, seed=11)
    b = simulate_measurements(design_dir, None, seed=11)
    c = simulate_measurements(design_dir, None, seed=12)
    for key in ("t_s", "q_rad", "tau_Nm", "pitch_rad", "roll_rad", "segment"):
        assert np.array_equal(a[key], b[key]), key
    assert not np.array_equal(a["tau_Nm"], c["tau_Nm"])
    assert not np.array_equal(a["pitch_rad"], c["pitch_rad"])


def test_true_parameters_change_torque(design_dir, tmp_path):
    from slopesim.params import default_params_text
    text = default_params_text().replace("mass = 15.0", "mass = 20.0")
    assert text != default_params_text()
    p = tmp_path / "heavy.toml"
    p.write_text(text)
    a = simulate_measurements(design_dir, None, **EXACT)
    b = simulate_measurements(design_dir, p, **EXACT)
    heavy = ArmModel(p, backend="reference")
    sel = b["segment"] == 0
    assert not np.allclose(a["tau_Nm"][sel], b["tau_Nm"][sel])
    G = heavy.gravity_torque(b["q_true_rad"][sel][0], heavy.gravity_vector(0.0, 0.0))
    assert np.allclose(b["tau_Nm"][sel], G, rtol=1e-12)


def test_csv_roundtrip_and_user_trajectory(design_dir, tmp_path):
    data = simulate_measurements(design_dir, None, seed=2)
    out = tmp_path / "data.csv"
    write_measurements_csv(out, data, with_derivatives=True)
    header = csv_rows(out)[0]
    assert header == list(MEASUREMENT_COLUMNS) + list(DERIVATIVE_COLUMNS) + ["segment"]
    arr = np.array(csv_rows(out)[1:], dtype=float)
    assert np.array_equal(arr[:, 0], data["t_s"]) and np.array_equal(arr[:, 1:4], data["q_rad"])
    assert np.array_equal(arr[:, 4:7], data["tau_Nm"]) and np.array_equal(arr[:, 9:12], data["qd_rad_s"])
    assert np.array_equal(arr[:, 12:15], data["qdd_rad_s2"])
    assert np.array_equal(arr[:, -1].astype(int), data["segment"])
    write_measurements_csv(out, data)
    assert csv_rows(out)[0] == list(MEASUREMENT_COLUMNS) + ["segment"]
    # the design's trajectory.csv as a user trajectory: same sweep torques (its own times, given qd, qdd)
    user = simulate_measurements(design_dir / "trajectory.csv", None, pitch_deg=10.0, **EXACT)
    full = simulate_measurements(design_dir, None, pitch_deg=10.0, **EXACT)
    sw = full["segment"] == full["segment"].max()
    assert np.allclose(user["tau_Nm"], full["tau_Nm"][sw], rtol=1e-9, atol=1e-8)
    # without derivative columns: a quintic spline, close to the analytic derivatives
    tr = np.loadtxt(design_dir / "trajectory.csv", delimiter=",", skiprows=1)
    p = tmp_path / "q_only.csv"
    np.savetxt(p, tr[:, :4], delimiter=",", header="t_s,q1_rad,q2_rad,q3_rad", comments="", fmt="%.17g")
    spline = simulate_measurements(p, None, pitch_deg=10.0, **EXACT)
    assert spline["config"]["sweep_derivatives"] == "quintic interpolating spline"
    assert np.allclose(spline["qdd_rad_s2"][10:-10], tr[10:-10, 7:10], atol=1e-4)


@pytest.mark.parametrize("kwargs, match", [
    (dict(rate_hz=0.0), "--rate-hz"), (dict(torque_noise_pct=-1.0), "--torque-noise-pct"),
    (dict(encoder_bits=2), "--encoder-bits"), (dict(encoder_bits=12, encoder_resolution_rad=1e-3), "one, not both"),
    (dict(attitude_sd_deg=20.0), "--attitude-sd-deg"), (dict(attitude_error="hold"), "--attitude-error"),
    (dict(pitch_deg=70.0), "--pitch-deg"), (dict(hold_s=-1.0), "--hold-s"), (dict(periods=0), "--periods"),
])
def test_simulate_bad_options(design_dir, kwargs, match):
    with pytest.raises(ValueError, match=match):
        simulate_measurements(design_dir, None, **kwargs)


def test_simulate_bad_designs(tmp_path, arm):
    with pytest.raises(ValueError, match="no such file"):
        simulate_measurements(tmp_path / "missing", None)
    (tmp_path / "empty").mkdir()
    with pytest.raises(ValueError, match="holds.csv and/or trajectory.json"):
        simulate_measurements(tmp_path / "empty", None)
    t = np.arange(50) * 0.01
    q = np.tile(np.radians([10.0, -30.0, 0.0]), (50, 1))
    q[:, 0] = np.radians(np.linspace(10, 70, 50))      # boom beyond 60 deg
    p = tmp_path / "outside.csv"
    np.savetxt(p, np.column_stack([t, q]), delimiter=",", header="t_s,q1_rad,q2_rad,q3_rad", comments="")
    with pytest.raises(ValueError, match=r"boom angle .* outside its joint limits \[-20, 60\] deg"):
        simulate_measurements(p, None)
    bad = tmp_path / "bad.csv"
    bad.write_text("t_s,q1_rad\n0,1\n")
    with pytest.raises(ValueError, match="missing column"):
        simulate_measurements(bad, None)
    bad.write_text("t_s,q1_rad,q2_rad,q3_rad\n" + "".join(f"{1 - i},0,0,0\n" for i in range(8)))
    with pytest.raises(ValueError, match="strictly increasing"):
        simulate_measurements(bad, None)
    with pytest.raises(ValueError, match="parameter file"):
        simulate_measurements(ExperimentDesign(holds=np.zeros((1, 3))), tmp_path / "nope.toml")


# ----------------------------------------------------------------------------- CLI
def test_cli_end_to_end(tmp_path):
    out = tmp_path / "ex"
    r = run_cli("excite", "--out", str(out), "--holds", "4", "--harmonics", "2", "--max-iter", "30",
                "--pitch-deg", "-5,5", "--seed", "1", "--qd-max", "0.2")
    assert r.returncode == 0, r.stderr
    summary = json.loads(r.stdout)
    assert summary["holds"]["cond_Y_G"] < summary["holds"]["baseline_random"]
    doc = json.loads((out / "trajectory.json").read_text())
    assert doc["sweep"]["limits"]["qd_max_rad_s"] == [0.2] * 3
    assert [a["pitch"] for a in doc["attitudes_deg"]] == [-5.0, 5.0]
    true = tmp_path / "true.toml"
    true.write_text(run_cli("params").stdout)
    data = tmp_path / "data.csv"
    r = run_cli("simulate-measurements", str(out), "--true", str(true), "--out", str(data), "--seed", "5",
                "--encoder-bits", "14", "--rate-hz", "50", "--with-derivatives")
    assert r.returncode == 0, r.stderr
    info = json.loads(r.stdout)
    assert info["segments"] == 4 * 2 + 2
    assert info["encoder_resolution_rad"] == pytest.approx(2 * np.pi / 2 ** 14)
    rows = csv_rows(data)
    assert rows[0] == list(MEASUREMENT_COLUMNS) + list(DERIVATIVE_COLUMNS) + ["segment"]
    assert len(rows) - 1 == info["samples"]
    assert {int(r[-1]) for r in rows[1:]} == set(range(10))
    # same seed, same file; the folder is replaced as a unit on a second run
    data2 = tmp_path / "data2.csv"
    run_cli("simulate-measurements", str(out), "--true", str(true), "--out", str(data2), "--seed", "5",
            "--encoder-bits", "14", "--rate-hz", "50", "--with-derivatives")
    assert data.read_bytes() == data2.read_bytes()


@pytest.mark.parametrize("args, match", [
    (["excite", "--out", "{tmp}/x", "--holds", "1"], "--holds"),
    (["excite", "--out", "{tmp}/x", "--margin-deg", "44"], "--margin-deg: 44 deg leaves no range"),
    (["excite", "--out", "{tmp}/x", "--qd-max", "0.1,abc"], "--qd-max"),
    (["excite", "--out", "{tmp}/notours", "--holds", "2"], "not a slopesim result folder"),
    (["excite", "--out", "{tmp}/x", "--params", "{tmp}/missing.toml"], "--params: parameter file"),
    (["simulate-measurements", "{tmp}/nothing", "--true", "{tmp}/true.toml", "--out", "{tmp}/d.csv"], "nothing"),
    (["simulate-measurements", "{tmp}/traj.csv", "--true", "{tmp}/missing.toml", "--out", "{tmp}/d.csv"],
     "--true: parameter file"),
    (["simulate-measurements", "{tmp}/traj.csv", "--true", "{tmp}/true.toml", "--out", "{tmp}/no/d.csv"],
     "--out"),
    (["simulate-measurements", "{tmp}/traj.csv", "--true", "{tmp}/true.toml", "--out", "{tmp}/d.csv",
      "--encoder-bits", "12", "--encoder-resolution-rad", "0.001"], "not allowed with"),
    (["simulate-measurements", "{tmp}/traj.csv", "--true", "{tmp}/true.toml", "--out", "{tmp}/d.csv",
      "--attitude-sd-deg", "-1"], "--attitude-sd-deg"),
    (["simulate-measurements", "{tmp}/outside.csv", "--true", "{tmp}/true.toml", "--out", "{tmp}/d.csv"],
     "outside its joint limits"),
])
def test_cli_errors(tmp_path, args, match):
    (tmp_path / "true.toml").write_text(run_cli("params").stdout)
    (tmp_path / "notours").mkdir()
    (tmp_path / "notours" / "keep.txt").write_text("mine")
    t = np.arange(20) * 0.01
    np.savetxt(tmp_path / "traj.csv", np.column_stack([t, np.tile(np.radians([10, -30, 0]), (20, 1))]),
               delimiter=",", header="t_s,q1_rad,q2_rad,q3_rad", comments="")
    np.savetxt(tmp_path / "outside.csv", np.column_stack([t, np.tile(np.radians([10, -30, 80]), (20, 1))]),
               delimiter=",", header="t_s,q1_rad,q2_rad,q3_rad", comments="")
    r = run_cli(*[a.replace("{tmp}", str(tmp_path)) for a in args])
    assert r.returncode == 2, (r.stdout, r.stderr)
    assert match in r.stderr
    assert "Traceback" not in r.stderr
    if "notours" in " ".join(args):
        assert (tmp_path / "notours" / "keep.txt").read_text() == "mine"
    assert not (tmp_path / "d.csv").exists()


# ----------------------------------------------------------------------------- review fixes (issue 12)
def _copy_design(design_dir, tmp_path, hold_s):
    import shutil
    d = tmp_path / "design"
    shutil.copytree(design_dir, d)
    text = (d / "holds.csv").read_text().splitlines()
    head = text[0].split(",")
    k = head.index("hold_s")
    rows = [r.split(",") for r in text[1:]]
    for r in rows:
        r[k] = hold_s
    (d / "holds.csv").write_text("\n".join([text[0]] + [",".join(r) for r in rows]) + "\n")
    return d


@pytest.mark.parametrize("hold_s", ["1e9", "1e-9"])
def test_hold_s_of_a_design_file_is_range_checked_naming_the_file(design_dir, tmp_path, hold_s):
    d = _copy_design(design_dir, tmp_path, hold_s)
    with pytest.raises(ValueError) as err:
        simulate_measurements(d, None)
    msg = str(err.value)
    assert f"holds file {d / 'holds.csv'}: data row 1 (line 2), column 'hold_s'" in msg, msg
    assert "must be in [0.01, 3600] s" in msg and not msg.startswith("--hold-s"), msg
    assert simulate_measurements(d, None, hold_s=0.5)["config"]["hold_s"] == 0.5     # --hold-s overrides


def test_the_record_size_is_capped_before_allocating(design_dir):
    with pytest.raises(ValueError, match=r"simulated record too long: \d+ samples, more than 5000000 .*"
                                         r"5 holds x DESIGN holds file .*holds.csv: data row 1 \(line 2\), column 'hold_s' 2 s x --rate-hz 100000 Hz \+ sweep 20 s x "
                                         r"--periods 1000 x --rate-hz 100000 Hz\) x the design's 2 attitudes"):
        simulate_measurements(design_dir, None, rate_hz=100_000.0, periods=1000)


def test_out_must_not_be_an_input_and_the_csv_records_its_provenance(design_dir, tmp_path):
    import hashlib
    from slopesim.measurements import load_measurements
    from slopesim.params import default_params_text
    true = tmp_path / "true.toml"
    true.write_text(default_params_text())
    data = simulate_measurements(design_dir, true, seed=4)
    for target in (true, tmp_path / "." / "true.toml"):
        with pytest.raises(ValueError, match="is the true-parameter file .* choose another --out"):
            write_measurements_csv(target, data)
    assert true.read_text() == default_params_text()
    traj = tmp_path / "traj.csv"
    traj.write_bytes((design_dir / "trajectory.csv").read_bytes())
    user = simulate_measurements(traj, true, **EXACT)
    with pytest.raises(ValueError, match="is the design file"):
        write_measurements_csv(traj, user)
    with pytest.raises(ValueError, match="is the design file"):
        write_measurements_csv(design_dir / "holds.csv", data)
    out = write_measurements_csv(tmp_path / "data.csv", data)
    head = [ln for ln in out.read_text().splitlines() if ln.startswith("#")]
    text = "\n".join(head)
    assert "slopesim simulate-measurements" in text and "seed: 4" in text
    assert f"true parameters: {true} (sha256 {hashlib.sha256(true.read_bytes()).hexdigest()})" in text
    assert "noise model: torque" in text and "per dataset" in text
    assert f"design file: {design_dir / 'holds.csv'} (sha256 " in text
    m = load_measurements(out)                      # the reader skips the comment lines
    assert m.n == len(data["t_s"]) and m.data_rows[0] == 1 and m.lines[0] == len(head) + 2
    np.testing.assert_array_equal(m.tau, data["tau_Nm"])


@pytest.mark.parametrize("text, pattern", [
    ("t_s,q1_rad,q2_rad,q3_rad,q1_rad\n", r"duplicate column 'q1_rad' \(columns 2 and 5\)"),
    ("t_s,q1_rad,q2_rad,q3_rad,qd1_rad_s\n", r"must be given all six or none \(missing qd2_rad_s"),
    ("t_s,q1_rad,q2_rad,q3_rad\n", None),
])
def test_trajectory_csv_is_read_by_the_measurement_reader(tmp_path, text, pattern):
    import warnings
    p = tmp_path / "traj.csv"
    width = text.count(",") + 1
    rows = [[0.01 * k, 0.1, -0.5, 0.2] + [0.0] * (width - 4) for k in range(10)]
    if pattern is None:                      # a bad cell and tiny time steps, named by row and column
        rows[6][2] = "x"
        pattern = r"trajectory file .*traj.csv: data row 7 \(line 8\), column 'q2_rad': 'x', not a number"
    p.write_text(text + "".join(",".join(str(v) for v in r) + "\n" for r in rows))
    with pytest.raises(ValueError, match=pattern):
        simulate_measurements(p, None)
    rows = [[1e-300 * k, 0.1 + 0.01 * k, -0.5, 0.2] for k in range(10)]
    p.write_text("t_s,q1_rad,q2_rad,q3_rad\n" + "".join(",".join(str(v) for v in r) + "\n" for r in rows))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(ValueError, match=r"data row 2 \(line 3\), column 't_s': time step 1e-300 s"):
            simulate_measurements(p, None)


def test_qd_max_states_one_range():
    with pytest.raises(ValueError, match=r"qd_max: .*each in \(0, 10\] rad/s"):
        design_sweep(qd_max=0.0)
    r = run_cli("excite", "--out", "x", "--qd-max", "0")
    assert r.returncode == 2 and "--qd-max: every value must be in (0, 10]" in r.stderr, r.stderr
