"""`slopesim reproduce` end to end (quick mode), against the paper where the paper is consistent."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from slopesim.paper.reproduce import flat_values, paper_values, reproduce

PAPER, PAPER_SOURCE = paper_values()     # the copy shipped in the package
SPEC = Path(__file__).resolve().parent.parent.parent / "shared" / "spec" / "paper_values.json"


@pytest.fixture(scope="module")
def quick_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("results")
    tables, md = reproduce(out, quick=True, progress=None)
    return out, tables, md


def test_writes_every_output(quick_run):
    out, tables, md = quick_run
    for name in ("tables.json", "tables.md", "provenance.json", "fig3_gravity_vs_pitch.png",
                 "fig4_mc_tip_error.png", "fig5_ctc_tip_error.png", "fig3_gravity_vs_pitch.csv",
                 "fig4_mc_tip_error.csv", "fig5_ctc_tip_error.csv"):
        assert (out / name).stat().st_size > 0, name
    assert not list(out.glob(".*.tmp"))
    on_disk = json.loads((out / "tables.json").read_text())
    prov = on_disk["_provenance"]
    assert prov["seeds"]["monte_carlo"] == 42 and prov["slopesim_version"]
    assert prov["parameter_file_sha256"] and prov["versions"]["casadi"]
    assert (out / "fig3_gravity_vs_pitch.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_has_every_paper_key(quick_run):
    _, tables, md = quick_run

    def keys(d, prefix=""):
        for k, v in d.items():
            if k.startswith("_"):
                continue
            yield prefix + k
            if isinstance(v, dict):
                yield from keys(v, prefix + k + ".")

    ours = set(keys(tables))
    missing = [k for k in keys(PAPER) if k not in ours]
    assert not missing, missing
    assert "| table3_gravity_torque_diff_Nm.15 | 322.66 | 322.66 |" in md
    assert f"Paper values: `{PAPER_SOURCE}`" in md and "not in the paper" not in md.split("extra")[0]


def test_every_paper_value_has_a_filled_paper_column(quick_run):
    """Each printed figure of the shipped paper_values.json appears in tables.md beside ours."""
    _, _, md = quick_run
    rows = {line.split("|")[1].strip(): line.split("|")[3].strip() for line in md.splitlines()
            if line.startswith("| table")}
    for key, v in flat_values(PAPER):
        labels = [f"{key}[{j}]" for j in range(len(v))] if isinstance(v, list) else [key]
        for label in labels:
            assert label in rows and rows[label] not in ("", "–"), label


@pytest.mark.skipif(not SPEC.is_file(), reason="no shared/spec/paper_values.json beside this checkout")
def test_shipped_paper_values_are_the_specs():
    assert PAPER == json.loads(SPEC.read_text())


def test_paper_values_override_and_errors(tmp_path):
    f = tmp_path / "pv.json"
    f.write_text(json.dumps({"table3_gravity_torque_diff_Nm": {"15": 1.0}}))
    data, src = paper_values(f)
    assert data["table3_gravity_torque_diff_Nm"]["15"] == 1.0 and src == str(f)
    with pytest.raises(ValueError, match=r"--paper-values: .*missing.json: no such file"):
        paper_values(tmp_path / "missing.json")
    (tmp_path / "bad.json").write_text("{not json")
    with pytest.raises(ValueError, match=r"--paper-values: .*bad.json: not valid JSON"):
        paper_values(tmp_path / "bad.json")
    (tmp_path / "list.json").write_text("[1, 2]")
    with pytest.raises(ValueError, match=r"--paper-values: .*list.json: expected a JSON object"):
        paper_values(tmp_path / "list.json")
    res = run("reproduce", "--quick", "--out", str(tmp_path / "o"), "--paper-values", str(tmp_path / "missing.json"))
    assert res.returncode == 2 and "missing.json: no such file" in res.stderr
    assert not (tmp_path / "o").exists()


def test_deterministic_results_match_paper(quick_run):
    _, t, _ = quick_run
    for a, v in PAPER["table3_gravity_torque_diff_Nm"].items():
        if not a.startswith("_"):
            assert round(t["table3_gravity_torque_diff_Nm"][a], 2) == pytest.approx(v, abs=1e-9)
    assert round(t["table4"]["midrange_boom_gravity_torque_0deg_Nm"], 1) == pytest.approx(2009.0)
    for joint, v in PAPER["table4"]["trigger_10percent_deg"].items():
        assert abs(t["table4"]["trigger_10percent_deg"][joint] - v) <= 0.02
    assert abs(t["table4"]["flat_ground_ctc_10deg_max_tip_error_cm"] - 0.5375) / 0.5375 < 0.01


def test_table6_within_ten_percent(quick_run):
    _, t, _ = quick_run
    for scen, cols in PAPER["table6_ctc_10deg"].items():
        if scen.startswith("_"):
            continue
        for col, vals in cols.items():
            for ours, theirs in zip(t["table6_ctc_10deg"][scen][col], vals):
                if scen == "nominal":  # paper at numerical-noise level
                    assert abs(ours - theirs) <= 0.005
                else:
                    assert abs(ours - theirs) <= 0.10 * theirs, (scen, col, ours, theirs)


def test_monte_carlo_against_paper_within_our_bootstrap_interval(quick_run):
    """Tip p95 of all three postures lies inside our bootstrap CI; so does torque p95 for
    extended and tucked. Mid-range torque p95 does not (documented in docs/REPRODUCTION.md)."""
    _, t, _ = quick_run
    ours, paper = t["table5_mc_10deg_N1000_seed42"], PAPER["table5_mc_10deg_N1000_seed42"]
    for name in ("midrange", "extended", "tucked"):
        lo, hi = ours[name]["tip_p95_ci_cm"]
        assert lo <= paper[name]["tip_p95_cm"] <= hi, name
    for name in ("extended", "tucked"):
        lo, hi = ours[name]["torque_p95_ci_pct"]
        assert lo <= paper[name]["torque_p95_pct"] <= hi, name
    lo, hi = ours["midrange"]["torque_p95_ci_pct"]
    assert not lo <= paper["midrange"]["torque_p95_pct"] <= hi  # the documented discrepancy


def test_reproducible(tmp_path, quick_run):
    from slopesim import ArmModel
    from slopesim.montecarlo import monte_carlo
    arm = ArmModel(backend="c")
    a = monte_carlo(arm, np.radians([35.0, -50.0, 10.0]))
    b = monte_carlo(arm, np.radians([35.0, -50.0, 10.0]))
    np.testing.assert_array_equal(a["metrics"]["torque_pct"], b["metrics"]["torque_pct"])
    assert quick_run[1]["table5_mc_10deg_N1000_seed42"]["midrange"]["tip_p95_cm"] == a["summary"]["tip_cm"]["p95"]


def run(*args):
    return subprocess.run([sys.executable, "-m", "slopesim", *args], capture_output=True, text=True)


def test_bad_inputs_exit_nonzero_without_partial_files(tmp_path):
    bad = tmp_path / "bad.toml"
    from slopesim import default_params_text
    bad.write_text(default_params_text().replace("mass = 15.0", "mass = -15.0"))
    out = tmp_path / "out"
    res = run("reproduce", "--out", str(out), "--params", str(bad), "--quick")
    assert res.returncode == 2 and "tool.mass: must be > 0 kg" in res.stderr and "Traceback" not in res.stderr
    assert not out.exists()
    afile = tmp_path / "afile"
    afile.write_text("")
    res = run("reproduce", "--out", str(afile / "sub"), "--quick")
    assert res.returncode == 2 and "--out: cannot write to" in res.stderr
    for args, msg in ((["mc", "--posture", "folded"], "--posture: unknown posture 'folded'"),
                      (["mc", "--n", "0"], "--n: must be an integer in [1, 10000000000], got '0'"),
                      (["mc", "--attitude-sd-deg", "-0.1"], "attitude_sd_deg: must be >= 0"),
                      (["trigger", "--grid", "1"], "--grid: must be an integer in [2, 161], got '1'")):
        res = run(*args)
        assert res.returncode == 2 and msg in res.stderr and "Traceback" not in res.stderr, (args, res.stderr)


def test_missing_matplotlib_fails_before_computing(tmp_path, monkeypatch):
    import builtins
    real_import = builtins.__import__

    def no_matplotlib(name, *args, **kwargs):
        if name == "matplotlib" or name.startswith("matplotlib."):
            raise ImportError("No module named 'matplotlib'")
        return real_import(name, *args, **kwargs)
    monkeypatch.setattr(builtins, "__import__", no_matplotlib)
    with pytest.raises(RuntimeError, match="needs matplotlib"):
        reproduce(tmp_path / "out", quick=True, progress=None)
    assert not (tmp_path / "out").exists()
