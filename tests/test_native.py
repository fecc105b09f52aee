"""slopesim._native through its one binding (slopesim.native): the batch table, argument checks, errors."""

import numpy as np
import pytest

from slopesim import native
from slopesim.generated import manifest

P = None


def _p():
    from slopesim import default_params
    return default_params().vector()


def test_batch_table_matches_the_manifest():
    """Every generated function has a batch entry with the manifest's names and widths, and no other."""
    table = native.batch_functions()
    expected = {}
    for info in manifest()["functions"].values():
        name = info["c_api"].removeprefix("slopesim_")
        expected[name] = (tuple(n for n, _ in info["inputs"]), tuple(r * c for _, (r, c) in info["inputs"]),
                          tuple(n for n, _ in info["outputs"]), tuple(r * c for _, (r, c) in info["outputs"]))
    assert table == expected


def test_native_was_built_from_these_generated_sources():
    assert native.DERIVE_SHA256 == manifest()["derive_sources_sha256"]


def test_batch_checks_every_buffer():
    q, g = np.zeros((4, 3)), np.array([0.0, 0.0, -9.81])
    G = np.empty((4, 3))
    assert native.batch("gravity_torque", 4, (q, _p(), g), (3, 0, 0), (G,)) == 0
    with pytest.raises(ValueError, match=r"q has 9 values, needs at least 12"):
        native.batch("gravity_torque", 4, (q[:3], _p(), g), (3, 0, 0), (G,))
    with pytest.raises(ValueError, match=r"G has 9 values, needs at least 12"):
        native.batch("gravity_torque", 4, (q, _p(), g), (3, 0, 0), (G[:3],))
    with pytest.raises(ValueError, match="G must be a writeable C-contiguous float64 array"):
        ro = np.empty((4, 3))
        ro.flags.writeable = False
        native.batch("gravity_torque", 4, (q, _p(), g), (3, 0, 0), (ro,))
    with pytest.raises(ValueError, match="q must be a float64 array"):
        native.batch("gravity_torque", 4, (q.astype(np.float32), _p(), g), (3, 0, 0), (G,))
    with pytest.raises(ValueError, match="q must be a C-contiguous float64 array"):
        native.batch("gravity_torque", 2, (np.zeros((3, 4)).T[:, :3], _p(), g), (3, 0, 0), (G,))
    with pytest.raises(ValueError, match=r"stride must be an integer in \[0"):
        native.batch("gravity_torque", 4, (q, _p(), g), (-3, 0, 0), (G,))
    with pytest.raises(ValueError, match=r"n must be an integer in \[0"):
        native.batch("gravity_torque", -1, (q, _p(), g), (3, 0, 0), (G,))
    with pytest.raises(ValueError, match="expected 3 inputs, 3 strides and 1 outputs"):
        native.batch("gravity_torque", 4, (q, _p()), (3, 0), (G,))
    with pytest.raises(ValueError, match="no function 'gravity'"):
        native.batch("gravity", 4, (q, _p(), g), (3, 0, 0), (G,))
    with pytest.raises(ValueError, match="overflows"):
        native.batch("gravity_torque", 2**40, (q, _p(), g), (2**40, 0, 0), (G,))


def test_nonfinite_input_is_a_named_status():
    q = np.array([[np.nan, 0.0, 0.0]])
    G = np.empty((1, 3))
    st = native.batch("gravity_torque", 1, (q, _p(), np.array([0.0, 0.0, -9.81])), (3, 0, 0), (G,))
    assert native.STATUS_NAMES[st] == "SLOPESIM_E_NONFINITE" and np.isnan(G).all()
    with pytest.raises(native.SlopesimError, match=r"slopesim_x: SLOPESIM_E_NONFINITE \(2\)"):
        native.raise_for_status("slopesim_x", st)


def test_engine_entry_points_check_lengths():
    with pytest.raises(ValueError, match="X has 0 values, needs at least 7"):
        native.mc_evaluate(1, np.zeros(3), _p(), _p(), 14, 0.1, np.zeros(1), np.zeros(1), 9.81,
                           np.empty(3), np.empty(3), np.empty(3), np.empty(3), np.empty(0), None)
    with pytest.raises(ValueError, match="d_roll has 1 values, needs at least 2"):
        native.mc_evaluate(2, np.zeros(3), _p(), _p(), 0, 0.1, np.zeros(2), np.zeros(1), 9.81,
                           np.empty(3), np.empty(3), np.empty(6), np.empty(6), np.empty(len(_p())), None)
    with pytest.raises(ValueError, match=f"hist has 1 values, needs at least {7 * native.F64_BINS}"):
        native.mc_evaluate(2, np.zeros(3), _p(), _p(), 0, 0.1, np.zeros(2), np.zeros(2), 9.81,
                           np.empty(3), np.empty(3), np.empty(6), np.empty(6), np.empty(len(_p())),
                           np.empty(1, np.int32))
    with pytest.raises(ValueError, match=f"hist has 10 values, needs at least {native.F64_BINS}"):
        native.order_stats_f64(3, np.zeros(3), 0, 1, np.empty(10, np.int32), np.empty(3), np.empty(2))
    with pytest.raises(ValueError, match="work has 2 values, needs at least 3"):
        native.order_stats_f64(3, np.zeros(3), 0, 1, np.empty(native.F64_BINS, np.int32), np.empty(2),
                               np.empty(2))
    with pytest.raises(ValueError, match="work has 1 values"):
        native.order_stats_i32(1, 10, np.zeros(10, np.int32), 0, 1, np.empty(1, np.int32),
                               np.empty(1, np.int32), np.empty(1, np.int32))
    with pytest.raises(ValueError, match="pos must be a int32 array"):
        native.order_stats_i32(1, 10, np.zeros(10), 0, 1, np.empty(1, np.int32),
                               np.empty(1, np.int32), np.empty(native.order_stats_work(10), np.int32))
    with pytest.raises(ValueError, match="y_eval has 6 values, needs at least 12"):
        native.ctc_simulate(np.zeros(3), np.zeros(3), 1.0, np.eye(3).ravel(), np.eye(3).ravel(),
                            _p(), np.zeros(3), _p(), np.zeros(3), 0.0, 1.0, np.zeros(6),
                            1e-8, 1e-10, 0.01, np.array([0.0, 1.0]), np.empty(6), np.empty(10))


def test_arm_type_needs_its_constructor():
    arm = native.Arm.__new__(native.Arm)
    with pytest.raises(RuntimeError, match="not initialised"):
        arm.gravity_torque([0.0, 0.0, 0.0], [0.0, 0.0, -9.81])


def test_build_info():
    info = native.build_info()
    assert info["module"].endswith((".so", ".pyd")) and info["compiler"] and info["derive_sha256"]
