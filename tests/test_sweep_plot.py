"""slopesim sweep-plot: maps of a synthetic sweep Dataset (the layout of slopesim.sweep's sweep.zarr).

Every value of the synthetic Dataset is a distinct function of its coordinates, so a heatmap
showing the wrong slice, a transposed one or a shifted one fails the equality checks.
"""

import numpy as np
import pytest

xr = pytest.importorskip("xarray")
pytest.importorskip("zarr")
pytest.importorskip("matplotlib")

from slopesim import sweep_plot  # noqa: E402
from slopesim.cli import main  # noqa: E402
from slopesim.paper.postures import MIDRANGE_DEG  # noqa: E402
from slopesim.params import default_params  # noqa: E402

# zarr 3 on writing the synthetic store (string coordinate 'joint', consolidated metadata)
pytestmark = pytest.mark.filterwarnings("ignore:.*Zarr V3 specification:Warning",
                                        "ignore:Consolidated metadata:UserWarning")

JOINTS = ["boom", "stick", "tool"]
# Covers the paper's postures: midrange (35, -50, 10), and for the E20 set extended
# (-20, -70, -12) and tucked (57.3, -65, 54), each on its nearest tool slice.
GRID = {"boom": [-20.0, 0.0, 20.0, 35.0, 60.0], "stick": [-100.0, -70.0, -50.0, -20.0, 0.0, 50.0],
        "tool": [-12.0, 10.0, 54.0], "pitch": [0.0, 10.0], "roll": [0.0, 5.0]}


def synthetic_sweep(grid=GRID, attrs=None):
    """A Dataset with the layout of sweep.zarr; values encode their coordinates."""
    c = {k: np.asarray(v, dtype=float) for k, v in grid.items()}
    B, S, T, P, R = np.meshgrid(c["boom"], c["stick"], c["tool"], c["pitch"], c["roll"], indexing="ij")
    J = np.arange(3.0)
    base = B + 1e-3 * S + 1e-6 * T
    att = base + 1e2 * P + 1e4 * R
    dims5, dims5j, dims3j = ("boom", "stick", "tool", "pitch", "roll"), \
        ("boom", "stick", "tool", "pitch", "roll", "joint"), ("boom", "stick", "tool", "joint")
    trig = (base[..., 0, 0][..., None] + 1e3 * J) % 40.0 + 1.0
    trig[trig > 35.0] = np.nan                      # 'not reached by 45 deg'
    ds = xr.Dataset(
        {
            "gravity_torque_Nm": (dims5j, att[..., None] * 10 + J),
            "gravity_flat_Nm": (dims3j, base[..., 0, 0][..., None] * 10 + J),
            "gravity_change_pct": (dims5j, att[..., None] + 0.5 * J),
            "gravity_change_norm_pct": (dims5, att * 0.3),
            "torque_p95_pct": (dims5, att * 0.01 + 2.0),
            "tip_p95_cm": (dims5, att * 0.02 + 1.0),
            "tip_max_cm": (dims5, att * 0.05 + 3.0),
            "trigger_deg": (dims3j, trig),
            "mc_seed": (dims5, np.arange(att.size, dtype=np.int64).reshape(att.shape)),
        },
        coords={**{k: (k, v, {"units": "deg"}) for k, v in c.items()}, "joint": JOINTS},
        attrs=attrs or {"title": "synthetic sweep"},
    )
    for v, (units, name) in {"tip_p95_cm": ("cm", "sensing-point error p95"),
                             "torque_p95_pct": ("%", "gravity-torque uncertainty p95"),
                             "trigger_deg": ("deg", "trigger pitch"),
                             "tip_max_cm": ("cm", "sensing-point error max")}.items():
        ds[v].attrs.update(units=units, long_name=name)
    return ds


@pytest.fixture(scope="module")
def ds():
    return synthetic_sweep()


@pytest.fixture(scope="module")
def sweep_dir(tmp_path_factory, ds):
    d = tmp_path_factory.mktemp("sweep")
    ds.to_zarr(d / "sweep.zarr")
    return d


def _meshes(fig):
    """[(axes, QuadMesh, variable, joint or None, tool)] of a figure."""
    from matplotlib.collections import QuadMesh
    out = []
    for ax in fig.axes:
        for coll in ax.collections:
            if isinstance(coll, QuadMesh) and coll.get_gid():   # (a colour bar's mesh has none)
                v, j, t = coll.get_gid().split("|")
                out.append((ax, coll, v, j or None, float(t)))
    return out


def test_files_written_as_nonempty_pngs(sweep_dir):
    paths = sweep_plot.plot_sweep(sweep_dir)
    names = sorted(p.name for p in paths)
    assert names == sorted([f"maps_pitch{p}_roll{r}.png" for p in ("0", "10") for r in ("0", "5")]
                           + ["trigger_deg.png"])
    for p in paths:
        assert p.parent == sweep_dir / "figures"
        data = p.read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10_000
        assert not list(p.parent.glob(".*.tmp"))


def test_heatmaps_equal_the_dataset_slices(ds):
    figs = dict(sweep_plot.sweep_figures(ds, postures=False))
    n_checked = 0
    for name, fig in figs.items():
        sel = {}
        if name.startswith("maps_"):
            p, r = name[len("maps_pitch"):-len(".png")].split("_roll")
            sel = {"pitch": float(p.replace("m", "-")), "roll": float(r.replace("m", "-"))}
        meshes = _meshes(fig)
        expected_cols = [("tip_p95_cm", None), ("torque_p95_pct", None)] if sel else \
            [("trigger_deg", j) for j in JOINTS]
        assert len(meshes) == len(expected_cols) * len(GRID["tool"])
        for ax, mesh, v, j, t in meshes:
            assert (v, j) in expected_cols
            want = ds[v].sel(tool=t, **sel, **({"joint": j} if j else {})).transpose("stick", "boom").values
            got = np.ma.filled(np.ma.asarray(mesh.get_array(), dtype=float), np.nan).reshape(want.shape)
            np.testing.assert_array_equal(got, want)
            assert ax.get_xlabel() == "boom angle q1 [deg]"
            assert ax.get_ylabel().startswith("stick angle q2") and ax.get_ylabel().endswith("[deg]")
            assert len(ax.images) == 0 and f"tool {t:g} deg" in ax.get_title()
            cbar_label = mesh.colorbar.ax.get_ylabel()
            assert cbar_label.endswith(f"[{ds[v].attrs['units']}]") and sweep_plot.SHORT_NAMES[v] in cbar_label
            n_checked += 1
    assert n_checked == 4 * 2 * 3 + 3 * 3


def test_colour_scale_shared_across_pitches(ds):
    figs = sweep_plot.sweep_figures(ds, postures=False)
    clims = {}
    for _, fig in figs:
        for _, mesh, v, j, _ in _meshes(fig):
            clims.setdefault((v, j), set()).add(mesh.get_clim())
    assert all(len(c) == 1 for c in clims.values())
    lo, hi = clims["tip_p95_cm", None].pop()
    vals = ds["tip_p95_cm"].values
    assert (lo, hi) == (vals.min(), vals.max())


def test_paper_postures_marked_inside_the_axes_on_the_nearest_tool_slice(ds):
    found = sweep_plot.paper_postures()
    assert found["midrange"] == tuple(MIDRANGE_DEG) and set(found) == {"midrange", "extended", "tucked"}
    figs = dict(sweep_plot.sweep_figures(ds))
    tools = np.array(GRID["tool"])
    for name, fig in figs.items():
        seen = set()
        for ax, _, v, j, t in _meshes(fig):
            for line in ax.lines:
                gid = line.get_gid() or ""
                if not gid.startswith("posture:"):
                    continue
                pname = gid.split(":", 1)[1]
                b, s, pt = found[pname]
                assert tools[np.argmin(np.abs(tools - pt))] == t      # on its nearest tool slice
                (x,), (y,) = line.get_xdata(), line.get_ydata()
                assert (x, y) == (b, s)
                x0, x1 = ax.get_xlim()
                y0, y1 = ax.get_ylim()
                assert x0 <= x <= x1 and y0 <= y <= y1
                seen.add(pname)
        assert seen == {"midrange", "extended", "tucked"}, name


def test_posture_outside_the_plotted_plane_is_not_marked(ds):
    figs = sweep_plot.sweep_figures(ds, postures={"far": (200.0, 0.0, 10.0), "near": (0.0, 0.0, 11.0)},
                                    variables=["tip_p95_cm"])
    marks = [(line.get_gid(), t) for _, fig in figs for ax, _, _, _, t in _meshes(fig) for line in ax.lines
             if line.get_gid()]
    assert marks and all(g == "posture:near" and t == 10.0 for g, t in marks)


def test_tool_angles_snap_to_the_grid_and_default_to_at_most_three():
    ds = synthetic_sweep({**GRID, "tool": [-60.0, -30.0, 0.0, 30.0, 60.0], "roll": [-5.0, -2.0, 0.0, 3.0]})
    tools, pitches, rolls = sweep_plot.select_slices(ds)
    assert tools == [-60.0, 0.0, 60.0] and pitches == GRID["pitch"] and rolls == [0.0]
    assert sweep_plot.select_slices(ds, tool_deg=[-44, 29, 31])[0] == [-30.0, 30.0]
    assert sweep_plot.select_slices(ds, roll_deg=[-5, 3])[2] == [-5.0, 3.0]
    figs = sweep_plot.sweep_figures(ds, tool_deg=[12], postures=False, variables=["tip_max_cm"])
    assert [n for n, _ in figs] == ["maps_pitch0_roll0.png", "maps_pitch10_roll0.png"]
    assert {t for _, f in figs for *_, t in _meshes(f)} == {0.0}


def test_unsorted_coordinates_and_joint_variables(ds):
    shuffled = ds.isel(boom=[3, 0, 4, 1, 2], stick=[5, 2, 0, 1, 4, 3])
    figs = sweep_plot.sweep_figures(shuffled, postures=False, variables=["gravity_change_pct"],
                                    tool_deg=[10])
    name, fig = figs[0]
    assert name == "maps_pitch0_roll0.png"
    ms = _meshes(fig)
    assert sorted(j for *_, j, _ in ms) == JOINTS
    for _, mesh, v, j, t in ms:   # drawn on the sorted grid: equal to the sorted dataset's slice
        want = ds[v].sel(tool=t, pitch=0.0, roll=0.0, joint=j).transpose("stick", "boom").values
        np.testing.assert_array_equal(np.asarray(mesh.get_array()).reshape(want.shape), want)


def test_missing_cells_are_noted(ds):
    holey = ds.copy(deep=True)
    holey["tip_p95_cm"][0, 0, 0, 0, 0] = np.nan
    notes = []
    sweep_plot.sweep_figures(holey, postures=False, note=notes.append, variables=["tip_p95_cm"])
    assert any("tip_p95_cm: 1 of" in n and "unfinished sweep" in n for n in notes)


def test_recorded_parameters_are_read_back():
    prm = default_params()
    rec = sweep_plot._recorded_parameters({"provenance": {"parameters": prm.as_dict()}})
    assert sweep_plot._params_from_record(rec) == prm
    import json
    assert sweep_plot._recorded_parameters({"parameters": json.dumps(prm.as_dict())}) is not None
    # what slopesim.sweep writes: attrs["parameters_json"]
    rec = sweep_plot._recorded_parameters({"parameters_json": json.dumps(prm.as_dict())})
    assert sweep_plot._params_from_record(rec) == prm
    notes = []
    sweep_plot.paper_postures(attrs={}, note=notes.append)
    assert any("records no parameters" in n for n in notes)


# ----------------------------------------------------------------------------- errors
def test_api_errors(tmp_path, ds):
    with pytest.raises(ValueError, match="no such folder"):
        sweep_plot.plot_sweep(tmp_path / "nowhere")
    with pytest.raises(ValueError, match="has no sweep.zarr"):
        sweep_plot.plot_sweep(tmp_path)
    with pytest.raises(ValueError, match="unknown variable 'tip_p99_cm'"):
        sweep_plot.sweep_figures(ds, variables=["tip_p99_cm"], postures=False)
    with pytest.raises(ValueError, match="not a map over boom x stick"):
        sweep_plot.sweep_figures(ds.assign(x=(("stick",), np.zeros(6))), variables=["x"], postures=False)
    with pytest.raises(ValueError, match=r"tool_deg: 70 deg is outside the sweep's tool grid \[-12, 54\]"):
        sweep_plot.sweep_figures(ds, tool_deg=[10, 70], postures=False)
    with pytest.raises(ValueError, match="roll_deg: -1 deg is outside"):
        sweep_plot.sweep_figures(ds, roll_deg=[-1], postures=False)
    with pytest.raises(ValueError, match="dimension"):
        sweep_plot.sweep_figures(ds.isel(roll=0, drop=True), postures=False)
    with pytest.raises(ValueError, match="out: give the folder"):
        sweep_plot.plot_sweep(ds)
    (tmp_path / "bad").mkdir()
    (tmp_path / "bad" / "sweep.zarr").mkdir()
    with pytest.raises(ValueError, match="not a readable Zarr store"):
        sweep_plot.plot_sweep(tmp_path / "bad")


def test_cli_writes_figures(sweep_dir, tmp_path, capsys):
    out = tmp_path / "figs"
    assert main(["sweep-plot", str(sweep_dir), "--tool-deg", "-12,11", "--out", str(out), "--no-postures",
                 "--roll-deg", "0"]) == 0
    printed = capsys.readouterr().out.split()
    assert sorted(printed) == sorted(str(out / n) for n in
                                     ("maps_pitch0_roll0.png", "maps_pitch10_roll0.png", "trigger_deg.png"))


@pytest.mark.parametrize("argv, message", [
    (["{tmp}/nowhere"], "DIR: {tmp}/nowhere: no such folder"),
    (["{tmp}"], "DIR: {tmp} has no sweep.zarr"),
    (["{sweep}", "--vars", "tip_p95_cm,bogus"], "--vars: unknown variable 'bogus'"),
    (["{sweep}", "--tool-deg", "-40"], "--tool-deg: -40 deg is outside the sweep's tool grid"),
])
def test_cli_errors_are_one_line(argv, message, sweep_dir, tmp_path, capsys):
    fill = {"tmp": str(tmp_path), "sweep": str(sweep_dir)}
    assert main(["sweep-plot", *(a.format(**fill) for a in argv), "--no-postures"]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"slopesim: error: {message.format(**fill)}") and err.count("\n") == 1


def test_cli_rejects_bad_angle_list(sweep_dir, capsys):
    with pytest.raises(SystemExit) as exc:
        main(["sweep-plot", str(sweep_dir), "--tool-deg", "ten"])
    assert exc.value.code == 2 and "--tool-deg: expected comma-separated angles" in capsys.readouterr().err


# ----------------------------------------------------------------------------- bench/sweep.py
def _load_sweep_bench():
    import importlib.util
    from pathlib import Path
    path = Path(__file__).resolve().parent.parent / "bench" / "sweep.py"
    if not path.is_file():
        pytest.skip("bench/sweep.py is not here (not a source checkout)")
    spec = importlib.util.spec_from_file_location("slopesim_bench_sweep", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_bench_sweep_skips_clearly_without_the_sweep_module(monkeypatch, tmp_path, capsys):
    bench = _load_sweep_bench()
    monkeypatch.setattr(bench, "_sweep_available", lambda: "slopesim.sweep is not importable (ImportError: x)")
    out = tmp_path / "b" / "sweep.json"
    assert bench.main(["--json", str(out)]) == 0
    assert "bench/sweep.py: skipped: slopesim.sweep is not importable" in capsys.readouterr().err
    assert "skipped" in __import__("json").loads(out.read_text())
    assert bench.main(["--require"]) == 2
    assert capsys.readouterr().err.startswith("bench/sweep.py: error: slopesim.sweep is not importable")


def test_bench_sweep_config_is_valid(tmp_path):
    bench = _load_sweep_bench()
    sweep = pytest.importorskip("slopesim.sweep")
    if not hasattr(sweep, "load_config"):
        pytest.skip("slopesim.sweep has no load_config yet")
    for grid, n in ((bench.BENCH_GRID, bench.BENCH_N), (bench.SMALL_GRID, bench.SMALL_N),
                    (bench.QUICK_GRID, bench.QUICK_N)):
        path = tmp_path / "c.toml"
        path.write_text(bench.config_text(grid, n))
        cfg = sweep.load_config(path)
        assert cfg.cells == bench._grid_size(grid) and cfg.n == n


# ----------------------------------------------------------------------------- a real sweep
def test_figures_folder_is_replaced_as_a_unit(sweep_dir, tmp_path):
    out = tmp_path / "figs"
    sweep_plot.plot_sweep(sweep_dir, out, postures=False)
    prov = __import__("json").loads((out / "provenance.json").read_text())
    assert prov["command"] == "sweep-plot" and "trigger_deg.png" in prov["figures"]
    # a narrower second run: the PNGs of the first do not linger
    paths = sweep_plot.plot_sweep(sweep_dir, out, postures=False, variables=["trigger_deg"])
    assert sorted(p.name for p in out.iterdir()) == ["provenance.json", "trigger_deg.png"]
    assert [p.name for p in paths] == ["trigger_deg.png"]
    # another command's folder, or a folder of someone else's files, is never replaced
    (tmp_path / "mine").mkdir()
    (tmp_path / "mine" / "notes.txt").write_text("mine")
    with pytest.raises(ValueError, match="not a slopesim result folder"):
        sweep_plot.plot_sweep(sweep_dir, tmp_path / "mine", postures=False)


def test_url_without_its_driver_names_dir():
    with pytest.raises(ValueError, match=r"^ds_or_dir: foo://x/sweep.zarr: not a usable fsspec URL"):
        sweep_plot.plot_sweep("foo://x", "unused", postures=False)


def test_plot_a_real_sweep_then_resume_it(tmp_path, capsys):
    """`slopesim sweep` (tiny) -> `slopesim sweep-plot DIR` (DIR/figures) -> `slopesim sweep` again:
    the sweep resumes in its own folder (the figures folder is allowed there)."""
    pytest.importorskip("dask")
    pytest.importorskip("distributed")
    sweep = pytest.importorskip("slopesim.sweep")
    cfg = tmp_path / "s.toml"
    cfg.write_text("[grid]\nboom_deg = [0, 35]\nstick_deg = [-50, -20]\ntool_deg = [10]\npitch_deg = [0, 10]\n"
                   "roll_deg = [0]\n[monte_carlo]\nn = 100\nseed = 3\n")
    out = tmp_path / "run"
    assert main(["sweep", str(cfg), "--out", str(out), "--workers", "1"]) == 0
    capsys.readouterr()
    assert main(["sweep-plot", str(out), "--no-postures"]) == 0
    capsys.readouterr()
    names = sorted(p.name for p in (out / "figures").iterdir())
    assert names == ["maps_pitch0_roll0.png", "maps_pitch10_roll0.png", "provenance.json", "trigger_deg.png"]
    assert main(["sweep", str(cfg), "--out", str(out), "--workers", "1"]) == 0
    summary = __import__("json").loads(capsys.readouterr().out)
    assert summary["chunks_reused"] == 4 and summary["chunks_computed"] == 0
    assert main(["sweep-plot", str(out), "--no-postures"]) == 0    # and plotted again
