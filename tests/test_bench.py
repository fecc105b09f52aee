"""bench/run.py: a quick smoke run produces every (operation, path) record (no timing is asserted)."""

import json
import math

import numpy as np
import pytest

from conftest import load_bench
from slopesim import default_params

bench = load_bench()
EXPECTED, OPERATIONS, PATHS, format_table, main = (bench.EXPECTED, bench.OPERATIONS, bench.PATHS,
                                                   bench.format_table, bench.main)

try:
    import pinocchio  # noqa: F401
    HAVE_PINOCCHIO = True
except ImportError:
    HAVE_PINOCCHIO = False


@pytest.fixture(scope="module")
def quick_run(tmp_path_factory, c_loop_exe):
    out = tmp_path_factory.mktemp("bench") / "bench.json"
    c_loop = ["--c-loop", str(c_loop_exe)] if c_loop_exe else []
    assert main(["--quick", "--json", str(out), *c_loop]) == 0
    return json.loads(out.read_text())


def test_every_operation_and_path_is_recorded(quick_run):
    got = {(r["operation"], r["path"]) for r in quick_run["records"]}
    c_skipped = any(n.startswith("c_loop, c_loop_raw, c_handwritten: skipped") for n in quick_run["notes"])
    for path, ops in EXPECTED.items():
        if path == "pinocchio" and not HAVE_PINOCCHIO:
            continue
        if path in ("c_loop", "c_loop_raw", "c_handwritten", "c_batch", "c_simd_handwritten") and c_skipped:
            continue
        if path == "c_simd_handwritten" and not quick_run["provenance"]["c_loop"].get("simd_handwritten"):
            continue
        for op in ops:
            assert (op, path) in got, f"missing record ({op}, {path})"
    assert {p for _, p in got} <= set(PATHS)
    assert {o for o, _ in got} <= set(OPERATIONS)
    assert len(got) == len(quick_run["records"])  # no duplicates
    if not HAVE_PINOCCHIO:
        assert any("pinocchio: not installed" in n for n in quick_run["notes"])


def test_records_are_well_formed(quick_run):
    for r in quick_run["records"] + quick_run["profile"]:
        assert {"operation", "path", "median_ns", "min_ns", "max_ns", "n"} <= set(r)
        assert all(math.isfinite(r[k]) and r[k] > 0 for k in ("median_ns", "min_ns", "max_ns"))
        assert r["min_ns"] <= r["median_ns"] <= r["max_ns"]
        assert isinstance(r["n"], int) and r["n"] > 0


def test_provenance(quick_run):
    prov = quick_run["provenance"]
    for key in ("git_commit", "versions", "machine", "created_utc", "c_compiler", "benchmark"):
        assert key in prov
    assert prov["machine"]["processor"]
    assert prov["benchmark"]["quick"] is True
    if "c_loop" in {r["path"] for r in quick_run["records"]}:
        assert prov["c_loop"]["cflags"] and prov["c_loop"]["compiler"]
        assert all(v <= 1e-12 for v in prov["c_loop"]["handwritten_max_rel_err"].values())


def test_table_lists_every_row(quick_run):
    text = format_table(quick_run)
    for r in quick_run["records"]:
        assert f"| {r['operation']} | {r['path']} |" in text
    assert "gravity-only / full" in text


def test_bench_errors_exit_2(tmp_path, capsys):
    assert main(["--quick", "--c-loop", str(tmp_path / "missing")]) == 2
    assert "--c-loop" in capsys.readouterr().err
    assert main(["--quick", "--json", str(tmp_path / "no" / "such" / "dir.json")]) == 2
    assert "--json" in capsys.readouterr().err


def test_pinocchio_model_matches_ours():
    pin = pytest.importorskip("pinocchio")
    from slopesim import ArmModel
    _check_pinocchio, pinocchio_arm = bench._check_pinocchio, bench.pinocchio_arm
    prm = default_params()
    model, data = pinocchio_arm(prm, check=False)
    worst = _check_pinocchio(pin, model, data, prm)
    assert worst["G"] < 1e-9 and worst["D"] < 1e-9 and worst["h"] < 1e-9 and worst["qdd"] < 1e-9
    # and explicitly: G on a slope at the paper's posture
    arm = ArmModel(prm)
    q = np.radians([35.0, -50.0, 10.0])
    g_s = arm.gravity_vector(np.radians(10.0), np.radians(3.0))
    model.gravity.linear = g_s
    G = pin.computeGeneralizedGravity(model, data, q)
    np.testing.assert_allclose(G, arm.gravity_torque(q, g_s), rtol=1e-9, atol=0)
