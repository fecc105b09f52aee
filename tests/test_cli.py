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
    # the keys of the parked planar model, and since the moving-chassis terms: qdd, tau, base motion
    assert set(out) == {"q_rad", "qd_rad_s", "g_swing", "D", "h", "G", "tool_point", "tool_orientation_rad",
                        "model", "qdd_rad_s2", "swing_rad", "base_omega_rad_s", "base_alpha_rad_s2",
                        "base_accel_m_s2", "g_chassis", "tau_base", "tau"}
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


# ---------------------------------------------------------------- eval --model, --qdd, base motion (issue 13)

import reference_spatial as rs  # noqa: E402  (independent spatial Newton-Euler, tests/)


def eval_json(*args):
    """`slopesim eval ... --json` in this process (fast); the parsed JSON."""
    import contextlib
    import io
    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        assert main(["eval", *args, "--json"]) == 0
    return json.loads(buf.getvalue())


def gravity_in_chassis(pitch_deg, roll_deg, g=9.81):
    """g^B = (R_B^W)^T (0, 0, -g) with R_B^W = R_y(-pitch) R_x(roll), written out (docs/MODEL.md)."""
    a, b = np.radians(pitch_deg), np.radians(roll_deg)
    return np.array([-g * np.sin(a), -g * np.cos(a) * np.sin(b), -g * np.cos(a) * np.cos(b)])


def csv(v):
    return ",".join(repr(float(x)) for x in v)


def assert_close(got, want, rtol=1e-9):
    """Relative to the largest entry (torques of one state share a scale)."""
    want = np.asarray(want, dtype=float)
    np.testing.assert_allclose(got, want, rtol=0, atol=rtol * max(1.0, np.abs(want).max()))


def random_state(rng, n):
    """Angles [deg] within the E20 limits, rates, accelerations, attitude and base motion."""
    lim = np.degrees(ArmModel().params.limits_array)
    q = rng.uniform(lim[:, 0], lim[:, 1])
    if n == 4:
        q = np.concatenate([[rng.uniform(-180.0, 180.0)], q])
    return dict(q=q, qd=rng.normal(0, 0.6, n), qdd=rng.normal(0, 2.0, n), pitch=rng.uniform(-30, 30),
                roll=rng.uniform(-20, 20), omega=rng.normal(0, 0.5, 3), alpha=rng.normal(0, 1.5, 3),
                accel=rng.normal(0, 2.0, 3))


def state_args(st, model):
    return ["--model", model, "--q", csv(st["q"]), "--qd", csv(st["qd"]), "--qdd", csv(st["qdd"]),
            "--pitch", repr(st["pitch"]), "--roll", repr(st["roll"]), "--base-omega", csv(st["omega"]),
            "--base-alpha", csv(st["alpha"]), "--base-accel", csv(st["accel"])]


@pytest.mark.parametrize("backend", ["c", "reference"])
def test_eval_swing_matches_the_spatial_reference(backend):
    """tau, D, h, G, tau_base, g^B and the tool point of --model swing against the independent
    spatial recursive Newton-Euler at random moving-base states."""
    rng = np.random.default_rng(13)
    prm = ArmModel().params
    p, ps = prm.vector(), prm.swing_vector()
    for _ in range(6):
        st = random_state(rng, 4)
        out = eval_json(*state_args(st, "swing"), "--backend", backend)
        q = np.radians(st["q"])
        g_b = gravity_in_chassis(st["pitch"], st["roll"])
        np.testing.assert_allclose(out["g_chassis"], g_b, rtol=1e-14, atol=1e-14)
        np.testing.assert_allclose(out["q_rad"], q, rtol=1e-15)
        tau = rs.rnea_swing(q, st["qd"], st["qdd"], p, ps, g_b, st["omega"], st["alpha"], st["accel"])
        assert len(out["tau"]) == 4 and np.array(out["D"]).shape == (4, 4)
        assert_close(out["tau"], tau)
        assert_close(out["D"], rs.mass_matrix_swing(q, p, ps))
        assert_close(out["h"], rs.coriolis_swing(q, st["qd"], p, ps))
        assert_close(out["G"], rs.gravity_swing(q, p, ps, g_b))
        assert_close(out["tau_base"], rs.base_terms_swing(q, st["qd"], p, ps, st["omega"], st["alpha"], st["accel"]))
        assert_close(out["tool_point"], rs.tool_point_swing(q, p), rtol=1e-12)
        assert out["tool_orientation_rad"] == pytest.approx(q[1:].sum(), rel=1e-12)


def test_eval_planar_with_base_motion_matches_the_locked_reference():
    rng = np.random.default_rng(31)
    prm = ArmModel().params
    p, ps = prm.vector(), prm.swing_vector()
    for _ in range(6):
        st = random_state(rng, 3)
        psi = rng.uniform(-180.0, 180.0)
        out = eval_json(*state_args(st, "planar"), "--swing", repr(psi))
        g_b = gravity_in_chassis(st["pitch"], st["roll"])
        q = np.radians(st["q"])
        tau = rs.rnea_planar_locked(q, st["qd"], st["qdd"], np.radians(psi), p, ps, g_b,
                                    st["omega"], st["alpha"], st["accel"])
        assert len(out["tau"]) == 3 and out["swing_rad"] == pytest.approx(np.radians(psi), rel=1e-15)
        assert_close(out["tau"], tau)
        # the base-motion part alone: tau minus the parked terms at the same state
        parked = rs.rnea_planar_locked(q, st["qd"], st["qdd"], np.radians(psi), p, ps, g_b)
        assert_close(out["tau_base"], tau - parked)
        np.testing.assert_allclose(out["g_chassis"], g_b, rtol=1e-14, atol=1e-14)


@pytest.mark.parametrize("backend", ["c", "reference"])
def test_eval_planar_parked_tau_is_the_parked_model(backend):
    """No base motion: tau_base = 0 exactly and tau = D qdd + h + G(g^S) of the planar model."""
    arm = ArmModel(backend=backend)
    q, qd, qdd = np.radians([30.0, -60.0, 5.0]), [0.2, -0.1, 0.3], [1.0, -2.0, 0.5]
    out = eval_json("--q", "30,-60,5", "--qd", csv(qd), "--qdd", csv(qdd), "--pitch", "12", "--roll", "-4",
                    "--swing", "25", "--backend", backend)
    g_s = arm.gravity_vector(np.radians(12.0), np.radians(-4.0), np.radians(25.0))
    D, h, G = arm.all_terms(q, qd, g_s)
    assert out["tau_base"] == [0.0, 0.0, 0.0]
    np.testing.assert_allclose(out["tau"], D @ qdd + h + G, rtol=1e-13)
    np.testing.assert_allclose(out["G"], G, rtol=1e-13)
    # independent: the planar Newton-Euler of tests/reference.py
    import reference as ref
    assert_close(out["tau"], ref.rnea(q, np.array(qd), np.array(qdd), arm.p, g_s), rtol=1e-12)
    # --qdd defaults to 0: tau = h + G
    out0 = eval_json("--q", "30,-60,5", "--qd", csv(qd), "--pitch", "12", "--roll", "-4", "--swing", "25",
                     "--backend", backend)
    assert out0["qdd_rad_s2"] == [0.0, 0.0, 0.0]
    np.testing.assert_allclose(out0["tau"], h + G, rtol=1e-13)


def test_eval_swing_at_rest_in_swing_gives_the_planar_torques():
    """psi_dot = psi_ddot = 0, parked: the boom/stick/tool rows of --model swing (gravity g^B)
    are the planar torques at --swing psi (gravity g^S = R_z(psi)^T g^B); the swing row is the
    torque that holds gravity's moment about the tilted swing axis."""
    prm = ArmModel().params
    for psi, q3, qd3, qdd3, pitch, roll in [(40.0, [35, -50, 10], [0.3, -0.2, 0.1], [1.0, 0.5, -0.4], 15.0, 8.0),
                                            (-120.0, [-10, -80, 40], [-0.5, 0.4, 0.9], [-2.0, 1.0, 3.0], -9.0, 20.0)]:
        sw = eval_json("--model", "swing", "--q", csv([psi, *q3]), "--qd", csv([0.0, *qd3]),
                       "--qdd", csv([0.0, *qdd3]), "--pitch", repr(pitch), "--roll", repr(roll))
        pl = eval_json("--q", csv(q3), "--qd", csv(qd3), "--qdd", csv(qdd3), "--swing", repr(psi),
                       "--pitch", repr(pitch), "--roll", repr(roll))
        assert_close(sw["tau"][1:], pl["tau"], rtol=1e-12)
        assert_close(np.array(sw["D"])[1:, 1:], pl["D"], rtol=1e-12)
        g_b = np.array(sw["g_chassis"])
        c, s = np.cos(np.radians(psi)), np.sin(np.radians(psi))
        np.testing.assert_allclose(pl["g_swing"], [c * g_b[0] + s * g_b[1], -s * g_b[0] + c * g_b[1], g_b[2]],
                                   rtol=1e-13, atol=1e-13)
        # swing row at rest (qd = qdd = 0): minus gravity's moment about z_B of the four bodies
        rest = eval_json("--model", "swing", "--q", csv([psi, *q3]), "--pitch", repr(pitch), "--roll", repr(roll))
        q = np.radians([psi, *q3])
        coms = rs.com_positions_swing(q, prm.vector(), prm.swing_vector())
        masses = [prm.swing_body.mass, *prm.mass]
        moment = sum(m * np.cross(r, g_b) for m, r in zip(masses, np.reshape(coms, (4, 3))))
        assert rest["tau"][0] == pytest.approx(-moment[2], rel=1e-10, abs=1e-9)
        assert abs(rest["tau"][0]) > 1.0   # the slope makes it non-trivial


def test_eval_swing_uses_every_swing_key_of_the_params_file(tmp_path):
    """--params accepts every swing key and the swing model uses them (against the reference)."""
    text = (default_params_text()
            .replace("# inertia_axial = 0.0         # default 0 (slender rod)\n# inertia_transverse = 26.0876295",
                     "inertia_axial = 3.0\ninertia_transverse = 24.0")
            .replace("mass = 950.0", "mass = 1234.5").replace("com_x = -0.25", "com_x = -0.4")
            .replace("com_z = 0.45", "com_z = 0.6").replace("inertia_zz = 190.0", "inertia_zz = 321.0"))
    f = tmp_path / "swing.toml"
    f.write_text(text)
    from slopesim import load_params
    prm = load_params(f)
    ps = prm.swing_vector()
    np.testing.assert_array_equal(ps[[0, 3, 6, 7, 8, 9]], [3.0, 24.0, 1234.5, -0.4, 0.6, 321.0])
    st = random_state(np.random.default_rng(5), 4)
    out = eval_json(*state_args(st, "swing"), "--params", str(f))
    q = np.radians(st["q"])
    g_b = gravity_in_chassis(st["pitch"], st["roll"])
    tau = rs.rnea_swing(q, st["qd"], st["qdd"], prm.vector(), ps, g_b, st["omega"], st["alpha"], st["accel"])
    assert_close(out["tau"], tau)
    default = eval_json(*state_args(st, "swing"))
    assert abs(out["tau"][0] - default["tau"][0]) > 1e-3 * abs(default["tau"][0])


def test_eval_swing_end_to_end_and_text():
    res = run("eval", "--model", "swing", "--q", "-30,35,-50,10", "--qd", "0.2,0,0,0", "--pitch", "10",
              "--base-omega", "0,0,0.3", "--json")
    assert res.returncode == 0, res.stderr
    out = json.loads(res.stdout)
    assert out["model"] == "swing" and len(out["q_rad"]) == 4 and len(out["tool_point"]) == 3
    assert {"tau", "D", "h", "G", "tau_base", "g_chassis", "tool_point"} <= set(out)
    res = run("eval", "--model", "swing", "--q", "400,35,-50,10")   # the swing bearing has no limits
    assert res.returncode == 0, res.stderr
    assert "tau [N m]" in res.stdout and "tau_base" in res.stdout and "m in B" in res.stdout


@pytest.mark.parametrize("args, message", [
    (["--model", "swing", "--q", "35,-50,10"],
     "argument --q: --q: expected four finite comma-separated numbers (PSI,B,S,T with --model swing)"),
    (["--model", "swing", "--q", "0,35,-50,10", "--qd", "0,0,0"], "argument --qd: --qd: expected four finite"),
    (["--model", "swing", "--q", "0,35,-50,10", "--qdd", "0,0,0,0,0"], "argument --qdd: --qdd: expected four"),
    (["--model", "swing", "--q", "0,35,-50,10", "--swing", "20"],
     "argument --swing: not with --model swing (the swing angle is the first value of --q"),
    (["--model", "swing", "--q", "0,35,x,10"], "--q: expected four comma-separated numbers"),
    (["--model", "swing", "--q", "0,35,-50,inf"], "--q: expected four finite comma-separated numbers"),
    (["--q", "35,-50,10,0"], "argument --q: --q: expected three finite comma-separated numbers, got '35,-50,10,0'"),
    (["--q", "35,-50,10", "--qdd", "0,0,0,0"], "argument --qdd: --qdd: expected three finite comma-separated"),
    (["--q", "35,-50,10", "--qdd", "nan,0,0"], "--qdd: expected three finite comma-separated numbers"),
    (["--q", "35,-50,10", "--base-omega", "0,0,nan"], "--base-omega: expected three finite comma-separated"),
    (["--q", "35,-50,10", "--base-alpha", "1,2"], "--base-alpha: expected three finite comma-separated"),
    (["--q", "35,-50,10", "--base-accel", "1,a,2"], "--base-accel: expected three comma-separated numbers"),
    (["--q", "35,-50,10", "--base-accel", "1e400,0,0"], "--base-accel: expected three finite"),
    (["--q", "35,-50,10", "--model", "spatial"], "argument --model: invalid choice: 'spatial'"),
    (["--model", "swing", "--q", "0,70,-50,10"],
     "slopesim: error: --q: boom angle --q[1] = 70.0000 deg is outside its joint limits [-20, 60] deg"),
])
def test_eval_model_errors_name_the_option(args, message):
    res = run("eval", *args)
    assert res.returncode == 2, res.stdout
    assert message in res.stderr, res.stderr
    assert "Traceback" not in res.stderr and res.stdout == ""


@pytest.mark.parametrize("args", [
    ["--q", "35,-50,10", "--qdd", "1e308,0,0"],
    ["--model", "swing", "--q", "0,35,-50,10", "--qdd", "0,1e308,0,0", "--base-omega", "0,0.1,0"],
    ["--q", "35,-50,10", "--base-accel", "1e307,0,0", "--qdd", "1e306,0,0"],
])
def test_eval_overflowing_tau_is_an_error_not_inf(args):
    """A tau that overflows is the C contract's E_RESULT, as from the model methods: exit 2, one line,
    no inf printed (JSON cannot carry it)."""
    res = run("eval", *args, "--json")
    assert res.returncode == 2, res.stdout
    assert "SLOPESIM_E_RESULT" in res.stderr and "Traceback" not in res.stderr
    assert "inf" not in res.stdout.lower()
