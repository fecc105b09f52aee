"""The command line: `slopesim eval` and `slopesim params`."""

import json
import subprocess
import sys
import tomllib

import numpy as np
import pytest

from slopesim import ArmModel, default_params_text
from slopesim.cli import main


def run(*args):
    return subprocess.run([sys.executable, "-m", "slopesim", *args], capture_output=True, text=True)


@pytest.mark.parametrize("backend", ["reference", "c"])
def test_eval_json(backend):
    res = run("eval", "--q", "35,-50,10", "--qd", "0.1,-0.05,0.02", "--pitch", "10",
              "--backend", backend, "--json")
    assert res.returncode == 0, res.stderr
    out = json.loads(res.stdout)
    assert set(out) == {"q_rad", "qd_rad_s", "g_swing", "D", "h", "G", "tool_point", "tool_orientation_rad"}
    arm = ArmModel()
    q = np.radians([35.0, -50.0, 10.0])
    np.testing.assert_allclose(out["q_rad"], q)
    g_s = arm.gravity_vector(np.radians(10.0))
    np.testing.assert_allclose(out["g_swing"], g_s, rtol=1e-15)
    D, h, G = arm.all_terms(q, [0.1, -0.05, 0.02], g_s)
    np.testing.assert_allclose(out["D"], D, rtol=1e-12)
    np.testing.assert_allclose(out["h"], h, rtol=1e-12)
    np.testing.assert_allclose(out["G"], G, rtol=1e-12)
    assert np.array(out["D"]).shape == (3, 3) and len(out["tool_point"]) == 2
    assert out["tool_orientation_rad"] == pytest.approx(np.radians(-5.0))


def test_eval_text_and_help(capsys):
    assert main(["eval", "--q", "35,-50,10", "--roll", "3", "--swing", "20"]) == 0
    text = capsys.readouterr().out
    assert "G [N m]" in text and "tool point" in text
    res = run("eval", "--help")
    assert "DEGREES" in res.stdout and "RAD/S" in res.stdout


def test_params_prints_default_toml():
    res = run("params")
    assert res.returncode == 0
    assert res.stdout == default_params_text()
    tomllib.loads(res.stdout)


@pytest.mark.parametrize("args, message", [
    (["eval", "--q", "35,-50"], "--q: expected three finite comma-separated numbers"),
    (["eval", "--q", "35,a,10"], "--q: expected three comma-separated numbers"),
    (["eval", "--q", "35,-50,10", "--pitch", "nan"], "--pitch: must be finite"),
    (["eval", "--q", "35,-50,10", "--backend", "gpu"], "invalid choice"),
])
def test_bad_arguments_exit_nonzero_with_message(args, message):
    res = run(*args)
    assert res.returncode != 0
    assert message in res.stderr
    assert "Traceback" not in res.stderr


def test_bad_params_file_is_a_clean_error(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text(default_params_text().replace("com = 0.729", "com = 9.0"))
    for args in (["eval", "--q", "35,-50,10", "--params", str(bad)], ["params", "--params", str(bad)]):
        res = run(*args)
        assert res.returncode == 2
        assert "boom.com: must be within [0, boom.length]" in res.stderr
        assert "Traceback" not in res.stderr


def test_static_and_ctc_commands():
    res = run("static", "--q", "35,-50,10")
    assert res.returncode == 0, res.stderr
    out = json.loads(res.stdout)
    assert out["pitch_deg"] == [0.0, 5.0, 10.0, 15.0]
    assert round(out["G_Nm"][0][0] - out["G_Nm"][3][0], 2) == 322.66
    res = run("ctc", "--scenario", "flat_ground")
    assert res.returncode == 0, res.stderr
    assert abs(json.loads(res.stdout)["flat_ground"]["tip_err_max_cm"] - 0.5375) < 0.01
    res = run("ctc", "--scenario", "bogus")
    assert res.returncode == 2 and "--scenario: unknown scenario 'bogus'" in res.stderr


def test_version():
    import slopesim
    res = run("--version")
    assert res.returncode == 0 and res.stdout.strip() == f"slopesim {slopesim.__version__}"
    assert slopesim.__version__[0].isdigit()


def test_c_sources(tmp_path):
    """c-sources lists every file of the C library; --copy vendors them into one folder that
    compiles on its own (every .c, include slopesim.h)."""
    import shutil
    from slopesim import c_library_files
    files = c_library_files()
    res = run("c-sources")
    assert res.returncode == 0 and res.stdout.split("\n")[:-1] == [str(f) for f in files]
    assert {f.suffix for f in files} == {".c", ".h"} and all(f.is_file() for f in files)
    vendor = tmp_path / "vendor"
    res = run("c-sources", "--copy", str(vendor))
    assert res.returncode == 0, res.stderr
    assert sorted(p.name for p in vendor.iterdir()) == sorted(f.name for f in files)
    for f in files:
        assert (vendor / f.name).read_bytes() == f.read_bytes()
    cc = shutil.which("gcc") or shutil.which("cc")
    if cc is None:
        return
    (tmp_path / "main.c").write_text(
        '#include <stdio.h>\n#include "slopesim.h"\n'
        "int main(void) {\n"
        "  double p[SLOPESIM_NP] = {250, 120, 15, .9, .7, .2, 1.8, 1.1, .35, 30, 10, .5, .3, .9, .05, -.02, .01};\n"
        "  double q[3] = {.6, -1, .3}, g_s[3] = {0, 0, -9.81}, G[3];\n"
        "  int st = slopesim_gravity_torque(q, p, g_s, G);\n"
        '  printf("%d %.17g\\n", st, G[0]);\n'
        "  return st;\n}\n")
    exe = tmp_path / "user"
    build = subprocess.run([cc, "-std=c99", "-O2", f"-I{vendor}", str(tmp_path / "main.c"),
                            *map(str, sorted(vendor.glob("*.c"))), "-lm", "-o", str(exe)],
                           capture_output=True, text=True)
    assert build.returncode == 0, build.stderr
    out = subprocess.run([str(exe)], capture_output=True, text=True)
    assert out.returncode == 0 and out.stdout.split()[0] == "0"
    from slopesim import casadi_function
    p = [250, 120, 15, .9, .7, .2, 1.8, 1.1, .35, 30, 10, .5, .3, .9, .05, -.02, .01]
    G = float(casadi_function("slopesim_cg_gravity_torque")([.6, -1, .3], p, [0, 0, -9.81])[0])
    assert abs(float(out.stdout.split()[1]) - G) <= 1e-12 * abs(G)


@pytest.mark.parametrize("command", [["mc", "--n", "200"], ["ctc", "--scenario", "nominal"]])
def test_backend_switch_on_the_engines(command):
    """--backend reference runs the NumPy / SciPy twins; the results agree with the C engines."""
    out = {b: json.loads(run(*command, "--backend", b).stdout) for b in ("c", "reference")}
    if command[0] == "mc":
        assert out["c"]["config"]["backend"] == "c" and out["reference"]["config"]["backend"] == "reference"
        for k, v in out["c"]["summary"].items():
            assert v["p95"] == pytest.approx(out["reference"]["summary"][k]["p95"], rel=1e-12, abs=1e-12)
    else:
        for k, v in out["c"]["nominal"].items():
            assert v == pytest.approx(out["reference"]["nominal"][k], rel=1e-9, abs=1e-12), k
    res = run(*command, "--backend", "casadi")
    assert res.returncode == 2 and "invalid choice: 'casadi'" in res.stderr


def test_mc_q_and_roll_end_to_end():
    """mc --q B,S,T --roll DEG: the posture in degrees (a negative first angle too) and the nominal
    roll reach monte_carlo; the JSON is the Python API's result, roll_deg and q in its config."""
    from slopesim.montecarlo import monte_carlo
    arm = ArmModel(backend="c")
    for q_text, q_deg, extra in (("30,-60,5", [30.0, -60.0, 5.0], []),
                                 ("-10,-70,-12", [-10.0, -70.0, -12.0], ["--backend", "reference"])):
        res = run("mc", "--n", "300", "--n-boot", "0", "--q", q_text, "--roll", "-7.5", "--pitch", "12",
                  *extra)
        assert res.returncode == 0, res.stderr
        out = json.loads(res.stdout)
        assert out["posture"] is None
        cfg = out["config"]
        assert cfg["roll_deg"] == -7.5 and cfg["pitch_deg"] == 12.0
        np.testing.assert_allclose(cfg["q_deg"], q_deg, rtol=1e-14)
        backend = "reference" if extra else "c"
        direct = monte_carlo(arm, np.radians(q_deg), n=300, n_boot=0, pitch_deg=12.0, roll_deg=-7.5,
                             backend=backend)
        for m, s in direct["summary"].items():
            assert out["summary"][m]["p95"] == s["p95"] and out["summary"][m]["max"] == s["max"], m
            assert out["summary"][m]["mean"] == pytest.approx(s["mean"], rel=1e-15)
        flat = monte_carlo(arm, np.radians(q_deg), n=300, n_boot=0, pitch_deg=12.0, backend=backend)
        assert out["summary"]["torque_pct"]["p95"] != flat["summary"]["torque_pct"]["p95"]
    # defaults: the mid-range posture, roll 0
    out = json.loads(run("mc", "--n", "100", "--n-boot", "0").stdout)
    assert out["posture"] == "midrange" and out["config"]["roll_deg"] == 0.0
    np.testing.assert_allclose(out["config"]["q_deg"], [35.0, -50.0, 10.0], rtol=1e-14)
    # outside the joint limits on request
    res = run("mc", "--n", "50", "--n-boot", "0", "--q", "35,-50,70", "--allow-outside-limits")
    assert res.returncode == 0, res.stderr
    np.testing.assert_allclose(json.loads(res.stdout)["config"]["q_deg"], [35.0, -50.0, 70.0], rtol=1e-14)


@pytest.mark.parametrize("args, message", [
    (["--roll", "95"], "slopesim: error: --roll: nominal roll must be in (-90, 90) deg, got 95"),
    (["--roll", "-90"], "slopesim: error: --roll: nominal roll must be in (-90, 90) deg, got -90"),
    (["--pitch", "90"], "slopesim: error: --pitch: nominal pitch must be in (-90, 90) deg, got 90"),
    (["--q", "70,-50,10"], ("slopesim: error: --q: boom angle --q[0] = 70.0000 deg is outside its joint "
                            "limits [-20, 60] deg (angles in degrees; --allow-outside-limits")),
    (["--q", "35,-50,70"], ("slopesim: error: --q: tool angle --q[2] = 70.0000 deg is outside its joint "
                            "limits [-120, 60] deg")),
    (["--q", "35,-50,10", "--posture", "midrange"],
     "slopesim: error: --q: give the joint angles (--q) or a named posture (--posture), not both"),
    (["--posture", "flat"], "slopesim: error: --posture: unknown posture 'flat'"),
])
def test_mc_bad_q_roll_posture(args, message):
    """Exit status 2 and one line on stderr naming the option and its valid range."""
    res = run("mc", "--n", "50", "--n-boot", "0", *args)
    assert res.returncode == 2
    assert res.stdout == ""
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(message), res.stderr
