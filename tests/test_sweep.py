"""slopesim sweep: workspace sweeps on Dask into an xarray/Zarr dataset (slopesim/sweep.py).

Small sweeps only (a few dozen cells, n ~ 500): bit-for-bit equality across 1 and 2 workers, a
separate `dask scheduler` + `dask worker`, chunkings and an interrupted-then-resumed run; every cell
against cell_values and the single-posture `slopesim mc`; bad configurations; the dataset's layout.
Skipped where the 'sweep' extra (dask[distributed], xarray, zarr) is not installed.
"""

import json
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("dask")
pytest.importorskip("distributed")
xr = pytest.importorskip("xarray")
pytest.importorskip("zarr")

from slopesim import ArmModel  # noqa: E402
from slopesim import sweep  # noqa: E402
from slopesim.cli import main  # noqa: E402

SMALL = """\
[grid]
boom_deg = [0, 35, 50]
stick_deg = [-50, -20]
tool_deg = [10]
pitch_deg = [0, 10]
roll_deg = [0, 5]
[monte_carlo]
n = 500
seed = 42
"""
VARS5 = ("gravity_change_norm_pct", "torque_p95_pct", "tip_p95_cm", "tip_max_cm", "mc_seed")
VARS6 = ("gravity_torque_Nm", "gravity_change_pct")
VARS4 = ("gravity_flat_Nm", "trigger_deg")


def _write(folder, text, name="sweep.toml"):
    path = Path(folder) / name
    path.write_text(text)
    return path


def _assert_identical(a, b):
    assert set(a.data_vars) == set(b.data_vars)
    for v in a.data_vars:
        x, y = a[v].values, b[v].values
        assert x.dtype == y.dtype, v
        if x.dtype.kind == "f":
            assert np.array_equal(x.view(np.uint64), y.view(np.uint64)), v   # bit for bit, NaN too
        else:
            assert np.array_equal(x, y), v


@pytest.fixture(scope="module")
def small(tmp_path_factory):
    """The small sweep, run once in this process (--workers 1): (config path, dataset, summary)."""
    folder = tmp_path_factory.mktemp("sweep-small")
    cfg = _write(folder, SMALL)
    summary = sweep.run_sweep(cfg, folder / "out", workers=1)
    return cfg, sweep.open_sweep(folder / "out").load(), summary


def test_summary_and_resume_of_a_finished_sweep(small, tmp_path):
    cfg, ds, summary = small
    assert summary["cells"] == 24 and summary["chunks"] == 6
    assert summary["chunks_computed"] == 6 and summary["chunks_reused"] == 0
    assert summary["cells_per_s"] > 0 and summary["samples_per_s"] == pytest.approx(500 * summary["cells_per_s"])
    assert summary["mode"] == "in-process"
    again = sweep.run_sweep(cfg, Path(summary["store"]).parent, workers=1)
    assert again["chunks_computed"] == 0 and again["chunks_reused"] == 6


def test_dataset_layout_opens_with_plain_xarray(small):
    cfg, _, summary = small
    # plain xarray + zarr, as a reader without slopesim would
    ds = xr.open_zarr(summary["store"])
    assert dict(ds.sizes) == {"boom": 3, "stick": 2, "tool": 1, "pitch": 2, "roll": 2, "joint": 3}
    assert set(ds.data_vars) == set(sweep.VARIABLES) == {*VARS5, *VARS6, *VARS4, "chunk_done"}
    assert ds.chunk_done.dims == ("boom", "stick") and ds.chunk_done.dtype == np.uint8
    assert (ds.chunk_done.values == 1).all()
    for v in VARS5:
        assert ds[v].dims == ("boom", "stick", "tool", "pitch", "roll")
    for v in VARS6:
        assert ds[v].dims == ("boom", "stick", "tool", "pitch", "roll", "joint")
    for v in VARS4:
        assert ds[v].dims == ("boom", "stick", "tool", "joint")
    for v in ds.data_vars:
        assert ds[v].attrs["units"] and ds[v].attrs["long_name"], v
    assert ds.mc_seed.dtype == np.uint64
    for d, vals in (("boom", [0, 35, 50]), ("stick", [-50, -20]), ("tool", [10]), ("pitch", [0, 10]),
                    ("roll", [0, 5])):
        assert ds[d].values.tolist() == vals and ds[d].attrs["units"] == "deg"
    assert ds.joint.values.tolist() == ["boom", "stick", "tool"]
    a = ds.attrs
    from slopesim import __version__
    assert a["slopesim_version"] == __version__ and a["seed"] == 42 and a["n"] == 500
    assert len(a["parameters_sha256"]) == 64 and a["created_utc"]
    assert json.loads(a["config_json"])["grid"]["pitch_deg"] == [0.0, 10.0]
    assert a["config_toml"] == SMALL
    # every value is finite (the trigger may be NaN only where not reached by 45 deg)
    for v in ds.data_vars:
        if v != "trigger_deg":
            assert np.isfinite(ds[v].values.astype(float)).all(), v
    assert Path(summary["store"]).parent.joinpath("provenance.json").is_file()


def test_gravity_against_the_model(small):
    """G, G_flat and the changes, recomputed here from ArmModel.gravity_torque (C and reference)."""
    _, ds, _ = small
    arm_c, arm_ref = ArmModel(backend="c"), ArmModel(backend="reference")
    for b in ds.boom.values:
        for s in ds.stick.values:
            for t in ds.tool.values:
                q = np.radians([b, s, t])
                G0 = arm_c.gravity_torque(q, arm_c.gravity_vector(0.0, 0.0))
                cell = dict(boom=b, stick=s, tool=t)
                np.testing.assert_array_equal(ds.gravity_flat_Nm.sel(cell).values, G0)
                for p in ds.pitch.values:
                    for r in ds["roll"].values:
                        at = dict(cell, pitch=p, roll=r)
                        G = arm_ref.gravity_torque(q, arm_ref.gravity_vector(np.radians(p), np.radians(r)))
                        np.testing.assert_allclose(ds.gravity_torque_Nm.sel(at).values, G, rtol=1e-12)
                        np.testing.assert_allclose(ds.gravity_change_pct.sel(at).values,
                                                   100 * (G - G0) / np.abs(G0), rtol=1e-9, atol=1e-9)
                        np.testing.assert_allclose(ds.gravity_change_norm_pct.sel(at).values,
                                                   100 * np.linalg.norm(G - G0) / np.linalg.norm(G0),
                                                   rtol=1e-9, atol=1e-9)
    # on flat ground the change is zero
    assert np.all(ds.gravity_change_norm_pct.sel(pitch=0, roll=0).values == 0)


def test_every_cell_equals_cell_values_and_seed_rule(small):
    _, ds, _ = small
    arm = ArmModel(backend="c")
    shape = tuple(ds.sizes[d] for d in ("boom", "stick", "tool", "pitch", "roll"))
    from slopesim.trigger import trigger_pitch
    for idx in np.ndindex(shape):
        b, s, t, p, r = (float(ds[d].values[i]) for d, i in zip(("boom", "stick", "tool", "pitch", "roll"), idx))
        flat = int(np.ravel_multi_index(idx, shape))
        seed = int(np.random.SeedSequence([42, flat]).generate_state(1, np.uint64)[0])
        assert int(ds.mc_seed.values[idx]) == seed == sweep.cell_seed(42, flat)
        v = sweep.cell_values(arm, np.radians([b, s, t]), p, r, 500, seed)
        for name in VARS5[:-1] + VARS6:
            np.testing.assert_array_equal(ds[name].values[idx], v[name], err_msg=name)
        np.testing.assert_array_equal(ds.trigger_deg.values[idx[:3]], v["trigger_deg"])
        trig = trigger_pitch(arm, 0.10, grid=np.radians([b, s, t]).reshape(1, 3))
        np.testing.assert_array_equal(v["trigger_deg"], [np.nan if x is None else x for x in trig.values()])


@pytest.mark.parametrize("idx", [(1, 0, 0, 1, 0), (2, 1, 0, 1, 1), (0, 1, 0, 0, 1)])
def test_cells_equal_slopesim_mc(small, idx, capsys):
    """`slopesim mc --q B,S,T --pitch P --roll R --n N --seed S` reproduces the cell."""
    _, ds, _ = small
    b, s, t, p, r = (float(ds[d].values[i]) for d, i in zip(("boom", "stick", "tool", "pitch", "roll"), idx))
    seed = int(ds.mc_seed.values[idx])
    capsys.readouterr()
    assert main(["mc", "--q", f"{b!r},{s!r},{t!r}", "--pitch", repr(p), "--roll", repr(r), "--n", "500",
                 "--seed", str(seed), "--n-boot", "0"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["summary"]["torque_pct"]["p95"] == float(ds.torque_p95_pct.values[idx])
    assert out["summary"]["tip_cm"]["p95"] == float(ds.tip_p95_cm.values[idx])
    assert out["summary"]["tip_cm"]["max"] == float(ds.tip_max_cm.values[idx])


def test_two_workers_and_other_chunkings_are_bitwise_identical(small, tmp_path):
    cfg, ds, _ = small
    two = sweep.run_sweep(cfg, tmp_path / "two", workers=2)
    assert two["mode"] == "local-cluster" and two["workers"] == 2 and two["chunks_computed"] == 6
    _assert_identical(ds, sweep.open_sweep(tmp_path / "two").load())
    # other chunkings (in this process): the same values
    for cb, cs in ((2, 2), (3, 1)):
        other = _write(tmp_path, SMALL + f"[chunks]\nboom = {cb}\nstick = {cs}\n", f"c{cb}{cs}.toml")
        res = sweep.run_sweep(other, tmp_path / f"c{cb}{cs}", workers=1)
        assert res["chunks"] == -(-3 // cb) * -(-2 // cs)
        _assert_identical(ds, sweep.open_sweep(tmp_path / f"c{cb}{cs}").load())
        assert sweep.open_sweep(tmp_path / f"c{cb}{cs}").tip_p95_cm.encoding["chunks"][:2] == (cb, cs)


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _stop(proc):
    if proc.poll() is None:
        os.killpg(proc.pid, signal.SIGTERM)
        try:
            proc.wait(timeout=15)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(timeout=15)


def test_scheduler_and_worker_as_separate_processes(small, tmp_path):
    """--scheduler: a `dask scheduler` and a `dask worker` on 127.0.0.1, stopped by the test."""
    cfg, ds, _ = small
    port = _free_port()
    addr = f"tcp://127.0.0.1:{port}"
    env = dict(os.environ, DASK_DISTRIBUTED__WORKER__DAEMON="False")
    log = open(tmp_path / "dask.log", "w")
    common = dict(stdout=subprocess.DEVNULL, stderr=log, cwd=tmp_path, env=env, start_new_session=True)
    procs = []
    try:
        procs.append(subprocess.Popen([sys.executable, "-m", "dask", "scheduler", "--host", "127.0.0.1",
                                       "--port", str(port), "--no-dashboard"], **common))
        procs.append(subprocess.Popen([sys.executable, "-m", "dask", "worker", addr, "--nworkers", "1",
                                       "--nthreads", "1", "--no-dashboard", "--name", "sweep-test"], **common))
        deadline = time.monotonic() + 60
        while True:   # the scheduler accepts connections
            try:
                socket.create_connection(("127.0.0.1", port), timeout=1).close()
                break
            except OSError:
                assert all(p.poll() is None for p in procs), (tmp_path / "dask.log").read_text()
                assert time.monotonic() < deadline, "the dask scheduler did not start within 60 s"
                time.sleep(0.2)
        res = sweep.run_sweep(cfg, tmp_path / "remote", scheduler=addr)
        assert res["mode"] == "scheduler" and res["chunks_computed"] == 6
        _assert_identical(ds, sweep.open_sweep(tmp_path / "remote").load())
    finally:
        for p in reversed(procs):
            _stop(p)
        log.close()
        assert all(p.poll() is not None for p in procs)


RESUME = """\
[grid]
boom_deg = {start = 0, stop = 50, num = 6}
stick_deg = [-60, -40, -20, 0]
tool_deg = [10]
pitch_deg = [0, 10, 20]
roll_deg = [0, 5]
[monte_carlo]
n = 30000
seed = 7
"""


@pytest.fixture(scope="module")
def resume_reference(tmp_path_factory):
    folder = tmp_path_factory.mktemp("sweep-resume")
    cfg = _write(folder, RESUME)
    sweep.run_sweep(cfg, folder / "ref", workers=1)
    return cfg, sweep.open_sweep(folder / "ref").load()


def _markers(out):
    d = Path(out) / sweep.DONE_FOLDER
    return sorted(d.glob("chunk-*.json")) if d.is_dir() else []


def test_killed_sweep_resumes_with_only_the_missing_chunks(resume_reference, tmp_path):
    """SIGKILL a `slopesim sweep` subprocess after some chunks are marked done; the rerun computes
    only the others and gives the uninterrupted result bit for bit."""
    cfg, ref = resume_reference
    out = tmp_path / "killed"
    proc = subprocess.Popen([sys.executable, "-m", "slopesim", "sweep", str(cfg), "--out", str(out),
                             "--workers", "1"], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            start_new_session=True)
    try:
        deadline = time.monotonic() + 120
        while len(_markers(out)) < 4 and proc.poll() is None and time.monotonic() < deadline:
            time.sleep(0.005)
        assert proc.poll() is None, "the sweep finished before it could be killed: make it larger"
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait(timeout=30)
    finally:
        _stop(proc)
    done = len(_markers(out))
    assert 4 <= done < 24
    res = sweep.run_sweep(cfg, out, workers=1)
    assert (res["chunks_reused"], res["chunks_computed"]) == (done, 24 - done)
    _assert_identical(ref, sweep.open_sweep(out).load())


def test_interrupted_sweep_half_written_chunks_and_resume(resume_reference, tmp_path):
    """An interruption after 3 chunks (from progress: deterministic); a marker cut short and a chunk
    written without its marker are computed again."""
    cfg, ref = resume_reference
    out = tmp_path / "stopped"

    def stop_after_three(done, total, info):
        if info["computed"] == 3:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        sweep.run_sweep(cfg, out, workers=1, progress=stop_after_three)
    markers = _markers(out)
    assert len(markers) == 3
    markers[0].write_text(markers[0].read_text()[:10])     # a marker cut short
    markers[1].unlink()                                     # data written, marker missing
    res = sweep.run_sweep(cfg, out, workers=1)
    assert (res["chunks_reused"], res["chunks_computed"]) == (1, 23)
    _assert_identical(ref, sweep.open_sweep(out).load())


def test_ctrl_c_on_a_local_cluster_stops_cleanly(resume_reference, tmp_path):
    """SIGINT to the process group (Ctrl-C in a terminal) of `slopesim sweep --workers 2`: one line,
    exit 130, finished chunks kept; the rerun finishes the sweep."""
    cfg, ref = resume_reference
    out = tmp_path / "ctrlc"
    proc = subprocess.Popen([sys.executable, "-m", "slopesim", "sweep", str(cfg), "--out", str(out),
                             "--workers", "2"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            start_new_session=True, text=True)
    try:
        deadline = time.monotonic() + 120
        while len(_markers(out)) < 2 and proc.poll() is None and time.monotonic() < deadline:
            time.sleep(0.005)
        assert proc.poll() is None, "the sweep finished before Ctrl-C: make it larger"
        os.killpg(proc.pid, signal.SIGINT)
        stdout, stderr = proc.communicate(timeout=60)
    finally:
        _stop(proc)
    assert proc.returncode == 130, stderr
    lines = [ln for ln in stderr.splitlines() if not ln.startswith("sweep: ")]
    assert len(lines) == 1 and lines[0].startswith("slopesim: interrupted; "), stderr
    assert "kept in" in lines[0] and stdout == ""
    done = len(_markers(out))
    res = sweep.run_sweep(cfg, out, workers=1)
    assert res["chunks_reused"] == done and res["chunks_computed"] == 24 - done
    _assert_identical(ref, sweep.open_sweep(out).load())


def test_a_different_config_into_the_same_folder(small, tmp_path, capsys):
    cfg, _, summary = small
    out = Path(summary["store"]).parent
    other = _write(tmp_path, SMALL.replace("pitch_deg = [0, 10]", "pitch_deg = [0, 5]"))
    with pytest.raises(ValueError, match=r"different configuration \(grid\.pitch_deg: \[0\.0, 5\.0\] here, "
                                         r"\[0\.0, 10\.0\] in the existing sweep"):
        sweep.run_sweep(other, out, workers=1)
    assert main(["sweep", str(other), "--out", str(out), "--workers", "1"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("slopesim: error: --out: ") and "grid.pitch_deg" in err[0]
    assert "--restart" in err[0]
    # --force does not start over (it only lifts the limits); --restart does (into a copy, so the
    # module's sweep stays)
    forced = tmp_path / "forced"
    sweep.run_sweep(cfg, forced, workers=1)
    with pytest.raises(ValueError, match=r"different configuration .*--restart"):
        sweep.run_sweep(other, forced, workers=1, force=True)
    res = sweep.run_sweep(other, forced, workers=1, restart=True)
    assert res["chunks_computed"] == 6 and sweep.open_sweep(forced).pitch.values.tolist() == [0, 5]
    # a folder that is not a sweep's is never used
    (tmp_path / "foreign").mkdir()
    (tmp_path / "foreign" / "notes.txt").write_text("mine")
    with pytest.raises(ValueError, match=r"--out: .* \(not a slopesim sweep folder"):
        sweep.run_sweep(cfg, tmp_path / "foreign", workers=1, force=True)


BAD = [
    ("[grid]\nboom_deg=[0]\nstick_deg=[-50]\ntool_deg=[10]\npitch_deg=[0]\nroll_deg=[0]\nyaw_deg=[0]\n"
     "[monte_carlo]\nn=10\nseed=1\n", r"unknown key grid\.yaw_deg \(valid keys of \[grid\]: boom_deg, "),
    ("[grid]\nboom_deg=[0]\nstick_deg=[-50]\ntool_deg=[10]\npitch_deg=[0]\nroll_deg=[0]\n"
     "[monte_carlo]\nn=10\nseed=1\n[plot]\nx=1\n", r"unknown section \[plot\] \(valid sections: grid, "),
    ("[grid]\nboom_deg=[]\nstick_deg=[-50]\ntool_deg=[10]\npitch_deg=[0]\nroll_deg=[0]\n"
     "[monte_carlo]\nn=10\nseed=1\n", r"grid\.boom_deg: empty grid"),
    ("[grid]\nboom_deg=[0, 70]\nstick_deg=[-50]\ntool_deg=[10]\npitch_deg=[0]\nroll_deg=[0]\n"
     "[monte_carlo]\nn=10\nseed=1\n", r"grid\.boom_deg: 70 deg is outside the boom joint limits \[-20, 60\] deg"),
    ("[grid]\nboom_deg=[0]\nstick_deg={start=-50, stop=0, num=0}\ntool_deg=[10]\npitch_deg=[0]\nroll_deg=[0]\n"
     "[monte_carlo]\nn=10\nseed=1\n", r"grid\.stick_deg\.num: must be >= 1"),
    ("[grid]\nboom_deg=[0]\nstick_deg=[-50]\ntool_deg=[10]\npitch_deg=[0, 95]\nroll_deg=[0]\n"
     "[monte_carlo]\nn=10\nseed=1\n", r"grid\.pitch_deg: 95 deg is outside the nominal pitch range \(-90, 90\)"),
    ("[grid]\nboom_deg=[0, 'a']\nstick_deg=[-50]\ntool_deg=[10]\npitch_deg=[0]\nroll_deg=[0]\n"
     "[monte_carlo]\nn=10\nseed=1\n", r"grid\.boom_deg\[1\]: expected a finite number"),
    ("[grid]\nboom_deg=[0]\nstick_deg=[-50]\ntool_deg=10\npitch_deg=[0]\nroll_deg=[0]\n"
     "[monte_carlo]\nn=10\nseed=1\n", r"grid\.tool_deg: expected a list of angles"),
    ("[grid]\nboom_deg=[0]\nstick_deg=[-50]\ntool_deg=[10]\npitch_deg=[0]\nroll_deg=[0]\n"
     "[monte_carlo]\nn='1000'\nseed=1\n", r"monte_carlo\.n: expected an integer >= 1, got '1000'"),
    ("[grid]\nboom_deg=[0]\nstick_deg=[-50]\ntool_deg=[10]\npitch_deg=[0]\nroll_deg=[0]\n"
     "[monte_carlo]\nn=10.0\nseed=1\n", r"monte_carlo\.n: expected an integer"),
    ("[grid]\nboom_deg=[0]\nstick_deg=[-50]\ntool_deg=[10]\npitch_deg=[0]\nroll_deg=[0]\n"
     "[monte_carlo]\nn=10\nseed=-1\n", r"monte_carlo\.seed: must be an integer >= 0"),
    ("[grid]\nboom_deg=[0]\nstick_deg=[-50]\ntool_deg=[10]\npitch_deg=[0]\nroll_deg=[0]\n"
     "[monte_carlo]\nn=10\n", r"missing key monte_carlo\.seed"),
    ("[grid]\nboom_deg=[0]\nstick_deg=[-50]\ntool_deg=[10]\npitch_deg=[0]\nroll_deg=[0]\n"
     "[monte_carlo]\nn=10\nseed=1\nattitude_sd_deg=true\n", r"monte_carlo\.attitude_sd_deg: expected a finite number"),
    ("[grid]\nboom_deg=[0]\nstick_deg=[-50]\ntool_deg=[10]\npitch_deg=[0]\nroll_deg=[0]\n"
     "[monte_carlo]\nn=10\nseed=1\n[trigger]\nthreshold=0\n", r"trigger\.threshold: must be in \(0, 10\]"),
    ("[grid]\nboom_deg=[0]\nstick_deg=[-50]\ntool_deg=[10]\npitch_deg=[0]\nroll_deg=[0]\n"
     "[monte_carlo]\nn=10\nseed=1\n[chunks]\nboom=0\n", r"chunks\.boom: must be an integer >= 1"),
    ("[grid]\nboom_deg=[0]\nstick_deg=[-50]\ntool_deg=[10]\npitch_deg=[0]\nroll_deg=[0]\n"
     "[monte_carlo]\nn=10\nseed=1\n[model]\nparams='missing.toml'\n", r"model\.params: parameter file .*missing\.toml"),
    ("[grid]\nboom_deg=[0]\nstick_deg=[-50]\ntool_deg=[10]\npitch_deg=[0]\nroll_deg=[0]\n"
     "[monte_carlo]\nn=10\nseed=1\n[model]\nparams='a.toml'\nidentified='d'\n", r"model: give model\.params or "),
    ("[grid]\nboom_deg=[0, 0]\nstick_deg=[-50]\ntool_deg=[10]\npitch_deg=[0]\nroll_deg=[0]\n"
     "[monte_carlo]\nn=10\nseed=1\n", r"grid\.boom_deg: the angle 0 appears more than once"),
    ("[grid]\nboom_deg=[0]\n", r"missing key grid\.stick_deg"),
    ("[grid\n", r"not valid TOML"),
]


@pytest.mark.parametrize("text, match", BAD, ids=range(len(BAD)))
def test_bad_configs_name_the_key(tmp_path, text, match):
    path = _write(tmp_path, text)
    with pytest.raises(ValueError, match=match):
        sweep.load_config(path)


LARGE = ("[grid]\nboom_deg={start=-20, stop=60, num=81}\nstick_deg={start=-100, stop=50, num=151}\n"
         "tool_deg={start=-120, stop=60, num=19}\npitch_deg=[0, 5, 10]\nroll_deg=[0]\n"
         "[monte_carlo]\nn=1000\nseed=1\n")


def test_limits_state_the_estimate_and_force_lifts_them(tmp_path, capsys):
    path = _write(tmp_path, LARGE)     # 81 * 151 * 19 * 3 = 697,167 cells: within the limit
    assert sweep.load_config(path).cells == 697_167
    big = _write(tmp_path, LARGE.replace("[0, 5, 10]", "[0, 5, 10, 15]").replace("roll_deg=[0]", "roll_deg=[0, 5]"),
                 "big.toml")
    with pytest.raises(ValueError, match=r"grid: 2,091,501 cells .* exceed the limit of 2,000,000"):
        sweep.load_config(_write(tmp_path, LARGE.replace("roll_deg=[0]", "roll_deg=[0, 2, 4]"), "c.toml"))
    assert sweep.load_config(big).cells == 1_859_112
    too_many = _write(tmp_path, LARGE.replace("roll_deg=[0]", "roll_deg=[0, 1, 2, 3]"), "d.toml")
    with pytest.raises(ValueError, match=r"grid: 2,788,668 cells \(81 x 151 x 19 x 3 x 4 .*--force"):
        sweep.load_config(too_many)
    assert sweep.load_config(too_many, force=True).cells == 2_788_668
    # memory: a whole grid in one chunk with a large in-memory Monte Carlo
    mem = _write(tmp_path, big.read_text().replace("n=1000", "n=2000000") + "[chunks]\nboom=81\nstick=151\n",
                 "m.toml")
    with pytest.raises(ValueError, match=r"monte_carlo\.n, chunks: a worker would need about 1\.\d\d GiB .* "
                                         r"above the limit of 1 GiB"):
        sweep.load_config(mem)
    sweep.load_config(mem, force=True)
    # on the command line: one line, exit 2, nothing created
    assert main(["sweep", str(too_many), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "exceed the limit of 2,000,000 cells" in err[0] and not (tmp_path / "o").exists()


def test_cli_runs_a_sweep_and_prints_the_summary(tmp_path, capsys):
    cfg = _write(tmp_path, SMALL.replace("roll_deg = [0, 5]", "roll_deg = [0]"))
    assert main(["sweep", str(cfg), "--out", str(tmp_path / "o"), "--workers", "1"]) == 0
    cap = capsys.readouterr()
    summary = json.loads(cap.out)
    assert summary["cells"] == 12 and summary["chunks_computed"] == 6
    assert "sweep: 6 of 6 chunks (100 %" in cap.err
    with pytest.raises(SystemExit):          # argparse: usage line, exit 2
        main(["sweep", str(cfg), "--out", str(tmp_path / "o2"), "--workers", "0"])
    assert "--workers: must be an integer >= 1" in capsys.readouterr().err
    assert main(["sweep", str(cfg), "--out", str(tmp_path / "o2"), "--scheduler", "nonsense"]) == 2
    assert "--scheduler: expected an address" in capsys.readouterr().err
    assert not (tmp_path / "o2").exists()


def test_fsspec_url_output(small, tmp_path):
    """--out as an fsspec URL (file://): the same dataset."""
    cfg, ds, _ = small
    url = (tmp_path / "viaurl").as_uri()
    res = sweep.run_sweep(cfg, url, workers=1)
    assert res["store"] == str(tmp_path / "viaurl" / "sweep.zarr")
    _assert_identical(ds, sweep.open_sweep(url).load())
    assert res["chunks_computed"] == 6
    assert sweep.run_sweep(cfg, url, workers=1)["chunks_reused"] == 6


TINY = SMALL.replace("n = 500", "n = 200")


@pytest.fixture(scope="module")
def tiny_reference(tmp_path_factory):
    folder = tmp_path_factory.mktemp("sweep-tiny")
    cfg = _write(folder, TINY)
    sweep.run_sweep(cfg, folder / "ref", workers=1)
    return cfg, sweep.open_sweep(folder / "ref").load()


def test_resume_checks_the_store_not_only_the_markers(tiny_reference, tmp_path):
    """A chunk file deleted: exactly that chunk is computed again; the store deleted: all of them;
    the result equals the uninterrupted run's bit for bit."""
    cfg, ref = tiny_reference
    out = tmp_path / "o"
    sweep.run_sweep(cfg, out, workers=1)
    (out / "sweep.zarr" / "tip_p95_cm" / "1.0.0.0.0").unlink()
    res = sweep.run_sweep(cfg, out, workers=1)
    assert (res["chunks_computed"], res["chunks_reused"], res["chunks_stale"]) == (1, 5, 1)
    _assert_identical(ref, sweep.open_sweep(out).load())
    # a posture-only variable's chunk (trigger_deg, possibly all NaN: it is written all the same)
    (out / "sweep.zarr" / "trigger_deg" / "2.1.0.0").unlink()
    assert sweep.run_sweep(cfg, out, workers=1)["chunks_computed"] == 1
    _assert_identical(ref, sweep.open_sweep(out).load())
    # the whole store
    import shutil
    shutil.rmtree(out / "sweep.zarr")
    res = sweep.run_sweep(cfg, out, workers=1)
    assert res["chunks_computed"] == 6 and res["store_recreated"] == "the store is missing"
    _assert_identical(ref, sweep.open_sweep(out).load())
    # a store of another configuration under the same record: recreated
    assert sweep.run_sweep(cfg, out, workers=1)["chunks_reused"] == 6


def test_chunk_done_tells_not_computed_from_nan(tiny_reference, tmp_path):
    cfg, _ = tiny_reference
    out = tmp_path / "stopped"

    def stop_after_two(done, total, info):
        if info["computed"] == 2:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        sweep.run_sweep(cfg, out, workers=1, progress=stop_after_two)
    ds = xr.open_zarr(out / "sweep.zarr")
    assert int(ds.chunk_done.values.sum()) == 2
    done = ds.chunk_done.values.astype(bool)
    assert np.isfinite(ds.tip_p95_cm.values[done]).all() and np.isnan(ds.tip_p95_cm.values[~done]).all()


def test_force_resumes_and_restart_discards(tiny_reference, tmp_path, capsys):
    cfg, ref = tiny_reference
    out = tmp_path / "o"
    sweep.run_sweep(cfg, out, workers=1)
    assert sweep.run_sweep(cfg, out, workers=1, force=True)["chunks_reused"] == 6
    assert main(["sweep", str(cfg), "--out", str(out), "--workers", "1", "--force"]) == 0
    assert json.loads(capsys.readouterr().out)["chunks_reused"] == 6
    assert main(["sweep", str(cfg), "--out", str(out), "--workers", "1", "--restart"]) == 0
    assert json.loads(capsys.readouterr().out)["chunks_computed"] == 6
    _assert_identical(ref, sweep.open_sweep(out).load())


def test_provenance_names_the_command(tiny_reference, tmp_path):
    cfg, _ = tiny_reference
    sweep.run_sweep(cfg, tmp_path / "o", workers=1)
    prov = json.loads((tmp_path / "o" / "provenance.json").read_text())
    assert prov["command"] == "sweep" and prov["sweep"]["identity"]["software"]["slopesim_version"]


def test_another_slopesim_version_is_an_error_naming_both(tiny_reference, tmp_path, monkeypatch):
    cfg, _ = tiny_reference
    out = tmp_path / "o"
    sweep.run_sweep(cfg, out, workers=1)
    from slopesim import __version__
    monkeypatch.setattr(sweep, "_software", lambda: {"slopesim_version": "9.9.9", "derive_sha256": "ab" * 32})
    with pytest.raises(ValueError, match=rf"slopesim {__version__} .*this is slopesim 9\.9\.9 .*--restart"):
        sweep.run_sweep(cfg, out, workers=1)
    assert sweep.run_sweep(cfg, out, workers=1, restart=True)["chunks_computed"] == 6


def test_a_task_of_a_replaced_store_writes_nothing(tiny_reference, tmp_path):
    cfg, _ = tiny_reference
    c = sweep.load_config(cfg)
    out = tmp_path / "o"
    sweep._prepare(c, str(out))
    plan = sweep._Plan(out=str(out), axes=tuple(getattr(c, k) for k in sweep._GRID_KEYS), chunk_boom=1,
                       chunk_stick=1, n=c.n, seed=c.seed, attitude_sd_deg=c.attitude_sd_deg,
                       threshold=c.threshold, params=c.params, posterior=None, config_hash="0" * 64)
    assert sweep._compute_chunk(plan, 0, 0) == 0
    assert not list((out / sweep.DONE_FOLDER).iterdir())
    assert not (out / "sweep.zarr" / "tip_p95_cm" / "0.0.0.0.0").exists()


def test_scheduler_that_does_not_answer(tiny_reference, tmp_path, monkeypatch):
    """A TCP peer that accepts and says nothing: an error naming --scheduler within the deadline,
    and no output folder."""
    cfg, _ = tiny_reference
    monkeypatch.setattr(sweep, "CONNECT_TIMEOUT_S", 1.5)
    srv = socket.socket()
    srv.bind(("127.0.0.1", 0))
    srv.listen(5)
    try:
        t0 = time.monotonic()
        with pytest.raises(ValueError, match=r"^--scheduler: "):
            sweep.run_sweep(cfg, tmp_path / "o", scheduler=f"tcp://127.0.0.1:{srv.getsockname()[1]}")
        assert time.monotonic() - t0 < 10
    finally:
        srv.close()
    assert not (tmp_path / "o").exists()


@pytest.mark.parametrize("url, match", [("s3://bucket/x", r"--out: s3://bucket/x: .*pip install s3fs"),
                                        ("foo://x", r"--out: foo://x: not a usable fsspec URL")])
def test_fsspec_url_without_its_driver(tiny_reference, url, match, capsys):
    cfg, _ = tiny_reference
    if url.startswith("s3") and __import__("importlib").util.find_spec("s3fs"):
        pytest.skip("s3fs is installed")
    with pytest.raises(ValueError, match=match):
        sweep.run_sweep(cfg, url, workers=1)
    assert main(["sweep", str(cfg), "--out", url, "--workers", "1"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--out: " in err[0]


def test_workers_and_chunk_count_are_capped(tiny_reference, tmp_path):
    cfg, _ = tiny_reference
    top = sweep.MAX_WORKERS_PER_CPU * (os.cpu_count() or 1)
    with pytest.raises(ValueError, match=rf"--workers: must be in \[1, {top}\]"):
        sweep.run_sweep(cfg, tmp_path / "o", workers=top + 1)
    assert not (tmp_path / "o").exists()
    wide = ("[grid]\nboom_deg={start=-20, stop=60, num=501}\nstick_deg={start=-100, stop=50, num=501}\n"
            "tool_deg=[10]\npitch_deg=[0]\nroll_deg=[0]\n[monte_carlo]\nn=10\nseed=1\n")
    auto = sweep.load_config(_write(tmp_path, wide, "auto.toml"))
    assert auto.chunks <= sweep.AUTO_CHUNKS and auto.chunk_boom * auto.chunk_stick > 1
    with pytest.raises(ValueError, match=r"chunks: 251,001 chunks .* exceed the limit of 200,000"):
        sweep.load_config(_write(tmp_path, wide + "[chunks]\nboom=1\nstick=1\n", "many.toml"))
