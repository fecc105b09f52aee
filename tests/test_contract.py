"""The error contract (docs/CONTRACT.md): a correct result or a clear error, on every path alike.

One test per finding of the reliability review: each failed before the fix (a NaN in JSON, a raw
traceback, a silently wrong number) and states what must happen instead.
"""

import json
import math
import os
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

from conftest import interrupt_nth_write, interrupt_slopesim
from slopesim import ArmModel, FastArm, SlopesimError, default_params_text, load_params
from slopesim.static import gravity_vs_pitch, identical_command_displacement, table3, torque_change

Q = np.radians([35.0, -50.0, 10.0])


def run(*args, **kw):
    return subprocess.run([sys.executable, "-m", "slopesim", *args], capture_output=True, text=True, **kw)


def assert_clean_error(res, *fragments):
    assert res.returncode == 2, (res.returncode, res.stdout[-500:], res.stderr[-500:])
    assert "Traceback" not in res.stderr and res.stderr.splitlines()[-1].startswith("slopesim"), res.stderr
    for f in fragments:
        assert f in res.stderr, (f, res.stderr)


def params_file(tmp_path, old, new, name="p.toml"):
    text = default_params_text()
    assert old in text
    f = tmp_path / name
    f.write_text(text.replace(old, new, 1))
    return f


# ---------------------------------------------------------------- every backend, same checks
@pytest.mark.parametrize("backend", ["c", "reference"])
def test_eval_overflow_is_an_error_not_nan_json(backend):
    res = run("eval", "--q", "35,-50,10", "--qd=1e200,1e200,1e200", "--json", "--backend", backend)
    assert_clean_error(res, "slopesim_all_terms: SLOPESIM_E_RESULT")
    assert res.stdout == ""


@pytest.mark.parametrize("backend", ["c", "reference"])
def test_bad_per_call_parameters_rejected_on_every_backend(backend):
    arm = ArmModel(backend=backend)
    g = arm.gravity_vector(0.1)
    for k, v in ((0, -1.0), (6, 0.0), (10, -0.5)):          # m1 < 0, L1 = 0, I2 < 0
        p = arm.p.copy()
        p[k] = v
        with pytest.raises(SlopesimError, match="SLOPESIM_E_PARAM"):
            arm.gravity_torque(Q, g, p)
    p = arm.p.copy()
    p[:3] = 0.0                                             # zero masses: was NaN in forward dynamics
    with pytest.raises(SlopesimError, match="slopesim_forward_dynamics: SLOPESIM_E_PARAM"):
        arm.forward_dynamics(Q, Q, Q, g, p)
    # a batch with one bad row is rejected as a whole, with the same status
    P = np.tile(arm.p, (4, 1))
    P[2, 1] = -3.0
    with pytest.raises(SlopesimError, match="SLOPESIM_E_PARAM"):
        arm.gravity_torque(np.tile(Q, (4, 1)), g, P)


def test_strict_json_everywhere(tmp_path):
    """No command prints NaN or Infinity (not JSON): trigger's 'never reached' is null with a reason."""
    res = run("trigger", "--threshold", "100", "--grid", "5")
    assert res.returncode == 0, res.stderr
    out = json.loads(res.stdout, parse_constant=lambda c: pytest.fail(f"non-JSON constant {c}"))
    assert out["trigger_deg"] == {"boom": None, "stick": None, "tool": None}
    assert set(out["not_reached"]) == {"boom", "stick", "tool"}


# ---------------------------------------------------------------- the command line
def test_negative_first_values_in_list_options():
    a = run("eval", "--q", "-20,-70,-12", "--qd", "-0.1,0.2,0.3", "--pitch", "-5e-3", "--json")
    b = run("eval", "--q=-20,-70,-12", "--qd=-0.1,0.2,0.3", "--pitch=-5e-3", "--json")
    assert a.returncode == 0, a.stderr
    assert json.loads(a.stdout) == json.loads(b.stdout)
    assert json.loads(a.stdout)["q_rad"][0] == pytest.approx(math.radians(-20.0))


@pytest.mark.parametrize("command", ["eval", "static"])
@pytest.mark.parametrize("tool_deg", [100, 720])
def test_outside_joint_limits_is_an_error_unless_allowed(command, tool_deg):
    q = f"--q=35,-50,{tool_deg}"
    assert_clean_error(run(command, q), f"--q: tool angle --q[2] = {tool_deg:.4f} deg is outside its joint "
                                        "limits [-120, 60] deg", "--allow-outside-limits")
    assert run(command, q, "--allow-outside-limits").returncode == 0


def test_python_analyses_check_joint_limits_too():
    arm = ArmModel()
    q_out = np.radians([35.0, -50.0, 100.0])
    for call in (lambda **k: table3(arm, q_out, np.zeros(3), **k),
                 lambda **k: gravity_vs_pitch(arm, q_out, [0.0, 10.0], **k),
                 lambda **k: torque_change(arm, q_out, 10.0, **k),
                 lambda **k: identical_command_displacement(arm, q_out, 10.0, **k)):
        with pytest.raises(ValueError, match=r"q: tool angle .* outside its joint limits .*check_limits=False"):
            call()
        call(check_limits=False)


def test_trigger_grid_is_bounded():
    t0 = time.perf_counter()
    assert_clean_error(run("trigger", "--grid", "2000"), "--grid: must be an integer in [2, 161], got '2000'")
    from slopesim import trigger
    with pytest.raises(ValueError, match=r"n: grid points per joint must be at most 161 .* got 2000"):
        trigger.trigger_pitch(ArmModel(), n=2000)      # the Python API refuses before allocating
    assert time.perf_counter() - t0 < 30


def test_static_pitch_range():
    res = run("static", "--q", "35,-50,10", "--pitch", "1e308")
    assert res.returncode == 2 and "--pitch: must be in [0, 90]" in res.stderr and "Traceback" not in res.stderr


def test_out_must_name_a_folder(tmp_path):
    assert_clean_error(run("reproduce", "--quick", "--out", "", cwd=tmp_path), "--out: expected a folder path")
    assert list(tmp_path.iterdir()) == []
    (tmp_path / "mine.txt").write_text("not results")
    assert_clean_error(run("reproduce", "--quick", "--out", str(tmp_path)), "holds no provenance.json")
    assert (tmp_path / "mine.txt").read_text() == "not results"


# ---------------------------------------------------------------- parameter files
@pytest.mark.parametrize("old, new, message", [
    ("mass = 15.0", "mass = 1e308", "tool.mass: must be in [0.001, 1e+06] kg, got 1e+308"),
    ("length = 1.190 ", "length = 1e300 ", "stick.length: must be in [0.001, 100] m, got 1e+300"),
    ("g = 9.81", "g = 1e308", "gravity.g: must be in [0.001, 100] m/s^2"),
])
def test_parameter_bounds_catch_overflow(tmp_path, old, new, message):
    f = params_file(tmp_path, old, new)
    assert_clean_error(run("params", "--params", str(f)), message)
    assert_clean_error(run("eval", "--q", "35,-50,10", "--params", str(f)), message)


def test_parameter_file_read_is_bounded_and_named(tmp_path):
    assert_clean_error(run("params", "--params", "/dev/zero"), "parameter file /dev/zero: larger than")
    f = tmp_path / "latin1.toml"
    f.write_bytes(default_params_text().replace("#", "# \xe9", 1).encode("latin-1"))
    assert_clean_error(run("params", "--params", str(f)), f"parameter file {f}: not UTF-8")


def test_python_argument_errors_name_the_argument():
    with pytest.raises(ValueError, match="params: expected an ArmParams, a parameter file path or None, got int"):
        ArmModel(params=123)
    with pytest.raises(ValueError, match="params: expected"):
        load_params(3.5)
    arm = ArmModel()
    q = np.tile(Q, (5, 1))
    with pytest.raises(ValueError, match=r"batch sizes do not match \(qdd: 4, the other inputs: 5\)"):
        arm.inverse_dynamics(q, q, np.zeros((4, 3)), [0.0, 0.0, -9.81])


# ---------------------------------------------------------------- FastArm
def test_fastarm_refuses_use_from_another_thread():
    fa = FastArm()
    G = fa.gravity_update(Q, 0.1, 0.0).copy()
    errors, results = [], []

    def work():
        try:
            results.append(fa.gravity_update(Q, 0.2, 0.0).copy())
        except RuntimeError as exc:
            errors.append(str(exc))
        results.append(fa.gravity_torque_batch(Q[None, :], [0.0, 0.0, -9.81]))   # batches: any thread
    threads = [threading.Thread(target=work) for _ in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(errors) == 8 and all("give each thread its own FastArm" in e for e in errors)
    assert len(results) == 8
    np.testing.assert_array_equal(fa.gravity_update(Q, 0.1, 0.0), G)    # the owner's view is intact


@pytest.mark.parametrize("bad", [{0: 0.1, 1: 0.2, 2: 0.3}, {0.1, 0.2, 0.3}, "abc", iter([0.1, 0.2, 0.3]),
                                 np.zeros((3, 1)), [[0.1], 0.2, 0.3], (np.array([0.1]), 0.2, 0.3)])
def test_fastarm_rejects_non_sequences(bad):
    fa = FastArm()
    with pytest.raises(ValueError, match="q: expected"):
        fa.gravity_update(bad, 0.1, 0.0)
    with pytest.raises(ValueError, match="q: expected"):
        fa.gravity_torque(bad, [0.0, 0.0, -9.81])
    if isinstance(bad, (dict, set, str)):
        with pytest.raises(ValueError, match="q: expected numbers"):
            fa.gravity_torque_batch(bad, [0.0, 0.0, -9.81])
    with pytest.raises(ValueError, match="q: expected"):      # and ArmModel says the same
        ArmModel().gravity_torque(bad, [0.0, 0.0, -9.81])


# ---------------------------------------------------------------- results as a unit, interrupts
def test_interrupted_write_leaves_previous_results_whole(tmp_path, monkeypatch):
    from slopesim.paper import reproduce as rp
    out = tmp_path / "results"
    rp.reproduce(out, quick=True, progress=None)
    before = {f.name: f.read_bytes() for f in out.iterdir()}
    interrupt_nth_write(monkeypatch, rp, 2)
    with pytest.raises(KeyboardInterrupt):
        rp.reproduce(out, quick=True, progress=None)
    assert {f.name: f.read_bytes() for f in out.iterdir()} == before
    assert [p.name for p in tmp_path.iterdir()] == ["results"]      # no staging folder left
    monkeypatch.undo()
    rp.reproduce(out, quick=True, progress=None)                   # a full run replaces the set
    assert json.loads((out / "provenance.json").read_text())["created_utc"] >= \
        json.loads(before["provenance.json"])["created_utc"]
    assert [p.name for p in tmp_path.iterdir()] == ["results"]


def test_sigint_during_reproduce_is_one_line_and_keeps_results(tmp_path):
    out = tmp_path / "results"
    assert run("reproduce", "--quick", "--out", str(out)).returncode == 0
    before = {f.name: f.read_bytes() for f in out.iterdir()}
    code, err = interrupt_slopesim(["reproduce", "--quick", "--out", str(out)], "Monte Carlo", tmp_path)
    assert code == 130 and err.strip().splitlines()[-1] == f"slopesim: interrupted; results in {out} unchanged", err
    assert "Traceback" not in err
    assert {f.name: f.read_bytes() for f in out.iterdir()} == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["results"]


def test_sigint_during_ctc_is_one_line(tmp_path):
    code, err = interrupt_slopesim(["ctc", "--backend", "reference"], "(2/5)", tmp_path)   # ~0.2 s per scenario
    assert code == 130 and err.strip().splitlines()[-1] == "slopesim: interrupted", err
    assert "Traceback" not in err


@pytest.mark.skipif(os.name != "posix", reason="SIGINT delivery")
def test_sigint_during_mc_is_one_line(tmp_path):
    code, err = interrupt_slopesim(["mc", "--n", "30000000"], "mc:", tmp_path)
    assert code == 130 and err.strip().splitlines()[-1] == "slopesim: interrupted", err
    assert "Traceback" not in err


# ---------------------------------------------------------------- found by review
def test_fastarm_survives_a_float_that_mutates_its_list():
    """An element whose __float__ empties the list being read (was a segmentation fault)."""
    fa = FastArm()

    class Evil:
        def __float__(self):
            items.clear()
            return 0.1
    for _ in range(100):
        items = [Evil(), 0.2, 0.3]
        G = fa.gravity_torque(items, [0.0, 0.0, -9.81])
        np.testing.assert_allclose(G, ArmModel().gravity_torque([0.1, 0.2, 0.3], [0.0, 0.0, -9.81]))


@pytest.mark.parametrize("bad", [b"abc", ["0.1", "0.2", "0.3"], (True, 0.2, 0.3), np.array([1 + 1j, 0, 0]),
                                 np.array([True, False, True])])
def test_not_real_numbers_are_rejected_on_every_path(bad):
    g = [0.0, 0.0, -9.81]
    for call in (lambda: FastArm().gravity_torque(bad, g), lambda: FastArm().gravity_torque_batch(bad, g),
                 lambda: ArmModel().gravity_torque(bad, g), lambda: ArmModel(backend="reference").gravity_torque(bad, g)):
        with pytest.raises(ValueError, match="q: expected"):
            call()


def test_inverse_dynamics_never_returns_inf():
    for backend in ("c", "reference"):
        with pytest.raises(SlopesimError, match="SLOPESIM_E_RESULT"):
            ArmModel(backend=backend).inverse_dynamics([0.1, 0.2, 0.3], [0, 0, 0], [1e308] * 3, [0.0, 0.0, -9.81])


def test_monte_carlo_sizes_are_bounded():
    from slopesim.montecarlo import monte_carlo
    with pytest.raises(ValueError, match="n_boot: at most 1000000"):
        monte_carlo(ArmModel(), Q, n=10, n_boot=10**8)
    with pytest.raises(ValueError, match="n: at most 1e"):
        monte_carlo(ArmModel(), Q, n=10**11)
    assert_clean_error(run("mc", "--n", "10", "--n-boot", "99999999999"), "--n-boot: must be an integer in [0, 1000000]")


def test_no_interval_where_none_is_honest():
    res = json.loads(run("mc", "--n", "2", "--ci-method", "order_statistic").stdout)
    assert res["summary"]["tip_cm"]["ci95"] is None and "order-statistic" in res["config"]["ci_note"]
    res = json.loads(run("mc", "--n", "1", "--n-boot", "5").stdout)
    assert res["summary"]["tip_cm"]["ci95"] is None and "single sample" in res["config"]["ci_note"]


def test_tracking_horizon_is_bounded():
    from slopesim.tracking import simulate_tracking
    with pytest.raises(ValueError, match=r"t_final: must be <= 3600 s"):
        simulate_tracking(ArmModel(), t_final=1e9, dt=1e3)
    with pytest.raises(ValueError, match=r"dt: t_final / dt must be <= 2e\+06"):
        simulate_tracking(ArmModel(), dt=1e-12)


def test_invalid_paper_values_files_are_errors(tmp_path):
    from slopesim.paper.reproduce import paper_values
    for name, obj, message in (("a", {"table_zzz": 1}, "expected a JSON object with the keys"),
                               ("b", {"table3_gravity_torque_diff_Nm": "abc"}, "expected a finite number"),
                               ("c", {"table3_gravity_torque_diff_Nm": {"15": float("nan")}}, "15: expected a finite"),
                               ("d", {"table4": {"midrange_boom_gravity_torque_0deg_Nm": 1.0}, "zz": 1}, "unknown key 'zz'")):
        f = tmp_path / f"{name}.json"
        f.write_text(json.dumps(obj))
        with pytest.raises(ValueError, match=f"--paper-values: {f}: .*{message}"):
            paper_values(f)


def test_parameter_value_errors_name_the_file(tmp_path):
    f = params_file(tmp_path, "mass = 15.0", "mass = 1e308")
    assert_clean_error(run("params", "--params", str(f)), f"parameter file {f}: tool.mass")
    deep = tmp_path / "deep.toml"
    deep.write_text("a = " + "[" * 5000 + "]" * 5000)
    assert_clean_error(run("params", "--params", str(deep)), f"parameter file {deep}: not valid TOML")
    assert_clean_error(run("params", "--params", ""), "parameter file")


def test_fastarm_out_arrays_are_checked():
    fa = FastArm()
    q = np.tile(Q, (4, 1))
    with pytest.raises(ValueError, match="out: expected a tuple of three arrays"):
        fa.all_terms_batch(q, q, [0.0, 0.0, -9.81], out=(np.empty((4, 3, 3)), np.empty((4, 3))))
    with pytest.raises(ValueError, match="g_s: must not share memory with the input q"):
        fa.gravity_update_batch(q, 0.1, 0.0, g_s=q)
    with pytest.raises(ValueError, match="out: must not share memory with the input q"):
        fa.gravity_torque_batch(q, [0.0, 0.0, -9.81], out=q)


def test_sigterm_during_reproduce_keeps_results_and_cleans_up(tmp_path):
    out = tmp_path / "results"
    assert run("reproduce", "--quick", "--out", str(out)).returncode == 0
    before = {f.name: f.read_bytes() for f in out.iterdir()}
    log = tmp_path / "log.txt"
    with open(log, "w") as fh:
        proc = subprocess.Popen([sys.executable, "-u", "-m", "slopesim", "reproduce", "--quick", "--out", str(out)],
                                stdout=fh, stderr=subprocess.PIPE, text=True)
        t0 = time.monotonic()
        while "Monte Carlo" not in log.read_text() and time.monotonic() - t0 < 120 and proc.poll() is None:
            time.sleep(0.05)
        proc.send_signal(signal.SIGTERM)
        _, err = proc.communicate(timeout=60)
    assert proc.returncode == 143 and err.strip().splitlines()[-1] == f"slopesim: terminated; results in {out} unchanged"
    assert {f.name: f.read_bytes() for f in out.iterdir()} == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["log.txt", "results"]


def test_a_killed_swap_is_recovered(tmp_path):
    """What SIGKILL can leave (a staging folder; the old set moved aside) is undone by the next run."""
    from slopesim.results import replace_folder
    out = tmp_path / "results"
    (tmp_path / ".results.new-abc").mkdir()
    (tmp_path / ".results.new-abc" / "half.tmp").write_text("x")
    (tmp_path / ".results.old-def" / "results").mkdir(parents=True)
    (tmp_path / ".results.old-def" / "results" / "provenance.json").write_text("{}")
    replace_folder(out, lambda d: (d / "provenance.json").write_text('{"new": 1}'))
    assert sorted(p.name for p in tmp_path.iterdir()) == ["results"]
    assert (out / "provenance.json").read_text() == '{"new": 1}'
