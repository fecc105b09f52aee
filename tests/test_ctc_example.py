"""The C controller example (examples/c/ctc_controller.c) against its Python twin (slopesim.fixed_step).

The example is compiled here, straight from ``generated/`` with the strict
flags of the Makefile's example rule, into a temporary directory (so the test
does not depend on, or touch, ``build/``); skipped without a C compiler.
"""

import json
import math
import subprocess
from pathlib import Path

import numpy as np
import pytest


from slopesim.fixed_step import (DT, IMU_ALPHA, IMU_DECIMATION, IMU_LSB_DEG, MODELS,
                                 PITCH_EST0_DEG, PITCH_TRUE_DEG, QUICK_DURATION, ROLL_EST0_DEG,
                                 ROLL_TRUE_DEG, attitude_estimate_stream, cycles_for, rk4_step,
                                 simulate_fixed_step)
from slopesim.tracking import PAPER_KD, PAPER_KP, PAPER_Q_END_DEG, PAPER_Q_START_DEG, PAPER_T

ROOT = Path(__file__).resolve().parents[1]
SOURCE = ROOT / "examples" / "c" / "ctc_controller.c"
GENERATED = ROOT / "generated"
CSTRICT = ("-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Wmissing-prototypes", "-Wredundant-decls",
           "-Wshadow", "-Wstrict-prototypes", "-Werror")

# The numbers the example reports per model, with the keys of tracking_metrics.
METRIC_KEYS = ("joint_err_elementwise_max_deg", "joint_err_elementwise_rms_deg",
               "tip_err_max_cm", "tip_err_rms_cm", "tip_err_final_cm")
RTOL, ATOL = 1e-9, 1e-12  # relative; absolute (deg, cm) for values near zero

# Flat-ground CTC tip error max on the 10 deg slope: paper 0.54 cm (Sec. 4); our
# RK45 reproduction (tests/test_tracking.py) 0.5375 cm.
FLAT_GROUND_TIP_MAX_CM = 0.5375




@pytest.fixture(scope="module")
def build(tmp_path_factory, c_library):
    """(path of the compiled example, compiler stderr) -- linked with the session's library build."""
    cc, includes, objects = c_library
    exe = tmp_path_factory.mktemp("ctc_example") / "ctc_controller"
    cmd = [*cc, *CSTRICT, "-O2", *includes, str(SOURCE), *objects, "-lm", "-o", str(exe)]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    assert proc.returncode == 0, f"$ {' '.join(cmd)}\n{proc.stderr}"
    return exe, proc.stderr


@pytest.fixture(scope="module")
def example(build):
    return build[0]


def run(exe, *args):
    return subprocess.run([str(exe), *args], capture_output=True, text=True, timeout=120)


def run_json(exe, *args):
    proc = run(exe, "--json", *args)
    assert proc.returncode == 0, proc.stderr
    assert proc.stderr == ""
    return json.loads(proc.stdout)


@pytest.fixture(scope="module")
def c_full(example):
    """The example's full 5 s run."""
    return run_json(example)


@pytest.fixture(scope="module")
def py_full(arm_c):
    """The Python reproduction of the full 5 s run (about a second)."""
    return simulate_fixed_step(arm_c, PAPER_T)


def assert_agree(c_out, py_results):
    """Every reported error number of both models agrees to RTOL (ATOL near zero)."""
    for name in MODELS:
        c_m, py = c_out["models"][name], py_results[name]
        for key in METRIC_KEYS:
            a, b = c_m[key], py.metrics[key]
            assert abs(a - b) <= RTOL * abs(b) + ATOL, (name, key, a, b)
        assert c_m["samples"] == len(py.t)
        assert c_m["gravity_updates"] == py.gravity_updates
        assert c_m["model_pitch_deg"] == pytest.approx(py.model_pitch_deg[-1], rel=1e-12, abs=1e-12)
        assert c_m["model_roll_deg"] == pytest.approx(py.model_roll_deg[-1], rel=1e-12, abs=1e-12)


# ------------------------------------------------------------------ build
def test_example_builds_warning_free(build):
    assert build[1].strip() == ""


# ------------------------------------------------------------------ C vs Python
def test_settings_match_python(c_full, arm_c):
    s = c_full["settings"]
    assert c_full["slopesim_real_size"] == 8
    assert s["params"] == arm_c.p.tolist()  # the embedded E20 vector, bit for bit
    assert s["g"] == arm_c.params.g
    assert s["dt_s"] == DT and s["cycles"] == 5000 and s["duration_s"] == pytest.approx(PAPER_T)
    assert (s["T_s"], s["Kp"], s["Kd"]) == (PAPER_T, PAPER_KP, PAPER_KD)
    assert tuple(s["q_start_deg"]) == PAPER_Q_START_DEG and tuple(s["q_end_deg"]) == PAPER_Q_END_DEG
    assert (s["pitch_true_deg"], s["roll_true_deg"]) == (PITCH_TRUE_DEG, ROLL_TRUE_DEG)
    assert (s["imu_decimation"], s["imu_alpha"], s["imu_lsb_deg"]) == \
        (IMU_DECIMATION, IMU_ALPHA, IMU_LSB_DEG)
    assert (s["pitch_est0_deg"], s["roll_est0_deg"]) == (PITCH_EST0_DEG, ROLL_EST0_DEG)


def test_full_run_matches_python(c_full, py_full):
    assert_agree(c_full, py_full)


@pytest.mark.parametrize("args, duration", [(("--quick",), QUICK_DURATION),
                                            (("--duration", "1.2345"), 1.2345)])
def test_short_runs_match_python(example, arm_c, args, duration):
    c_out = run_json(example, *args)
    assert c_out["settings"]["cycles"] == cycles_for(duration)
    assert_agree(c_out, simulate_fixed_step(arm_c, duration))


# ------------------------------------------------------------------ what the example shows
def test_slope_aware_model_beats_flat_ground(c_full, py_full):
    flat, slope = c_full["models"]["flat_ground"], c_full["models"]["slope_aware"]
    # the fixed-step loop reproduces the RK45 flat-ground tip error within 1 %
    assert flat["tip_err_max_cm"] == pytest.approx(FLAT_GROUND_TIP_MAX_CM, rel=0.01)
    for key in METRIC_KEYS:
        assert slope[key] < 0.1 * flat[key], key
    assert flat["gravity_updates"] == 0 and flat["model_pitch_deg"] == 0.0
    # the estimate settles on the truth, and updates stop once it has
    assert slope["model_pitch_deg"] == pytest.approx(PITCH_TRUE_DEG, abs=1e-12)
    assert slope["model_roll_deg"] == pytest.approx(ROLL_TRUE_DEG, abs=1e-12)
    assert 10 < slope["gravity_updates"] < 5000 // IMU_DECIMATION
    pitch = py_full["slope_aware"].model_pitch_deg
    assert np.all(np.diff(pitch) >= 0)
    assert np.all(pitch[2000:] == pitch[-1])


def test_timing_reported(c_full):
    tm = c_full["timing_ns"]
    assert tm["cycles"] == 5000
    for key in ("gravity_only_update", "full_recompute", "g_s_only", "clock_overhead"):
        assert isinstance(tm[key]["median"], int) and isinstance(tm[key]["p99"], int)
        assert 0 <= tm[key]["median"] <= tm[key]["p99"], key
    assert tm["full_recompute"]["median"] > 0 and tm["gravity_only_update"]["median"] > 0


def test_text_output(example):
    proc = run(example, "--quick")
    assert proc.returncode == 0 and proc.stderr == ""
    for text in ("flat ground (pitch 0)", "slope-aware (estimate)", "gravity-only update",
                 "full recompute", "500 cycles"):
        assert text in proc.stdout


# ------------------------------------------------------------------ command line
def test_help(example):
    proc = run(example, "--help")
    assert proc.returncode == 0 and proc.stdout.startswith("usage: ctc_controller")
    assert proc.stderr == ""


@pytest.mark.parametrize("args", [["--bogus"], ["extra"], ["--duration"], ["--duration", "x"],
                                  ["--duration", "1s"], ["--duration", "0"],
                                  ["--duration", "-1"], ["--duration", "5.5"],
                                  ["--duration", "nan"], ["--duration", "0.0001"],
                                  ["--quick", "--duration", "1"], ["--quick", "--quick"]])
def test_bad_options_exit_2(example, args):
    proc = run(example, *args)
    assert proc.returncode == 2
    assert "usage: ctc_controller" in proc.stderr and proc.stdout == ""


# ------------------------------------------------------------------ Python helpers
def test_attitude_estimate_stream():
    pitch, roll, new = attitude_estimate_stream(3000)
    assert np.array_equal(np.flatnonzero(new), np.arange(0, 3000, IMU_DECIMATION))
    assert (pitch[0], roll[0]) == (PITCH_EST0_DEG, ROLL_EST0_DEG)
    assert np.all(pitch[:IMU_DECIMATION] == pitch[0])  # held between estimates
    assert pitch[-1] == pytest.approx(PITCH_TRUE_DEG, abs=1e-12)
    assert roll[-1] == pytest.approx(ROLL_TRUE_DEG, abs=1e-12)
    # first estimate after t = 0: the filter moved by IMU_ALPHA of the error
    expected = PITCH_EST0_DEG + IMU_ALPHA * (PITCH_TRUE_DEG - PITCH_EST0_DEG)
    assert pitch[IMU_DECIMATION] == pytest.approx(expected, abs=IMU_LSB_DEG / 2)
    with pytest.raises(ValueError, match="n_cycles"):
        attitude_estimate_stream(-1)


def test_rk4_step_is_fourth_order(arm_c):
    """Halving the step over a fixed interval cuts the error ~16x (local error O(dt^5))."""
    q0, qd0 = np.radians([30.0, -60.0, 20.0]), np.array([0.3, -0.2, 0.5])
    g_s, tau = arm_c.gravity_vector(math.radians(10.0)), np.array([3000.0, 1000.0, 100.0])

    def integrate(dt, n):
        q, qd = q0, qd0
        for _ in range(n):
            q, qd = rk4_step(arm_c, q, qd, tau, g_s, dt)
        return np.concatenate((q, qd))

    ref = integrate(0.0025, 16)
    err1 = np.abs(integrate(0.04, 1) - ref).max()
    err2 = np.abs(integrate(0.02, 2) - ref).max()
    assert 10.0 < err1 / err2 < 40.0


def test_cycles_for():
    assert cycles_for(PAPER_T) == 5000 and cycles_for(0.5) == 500 and cycles_for(0.0016) == 2
    for bad in (0.0, -1.0, float("nan"), 1e-4):
        with pytest.raises(ValueError):
            cycles_for(bad)
