"""Bad input to the model gets a ValueError that names the argument."""

import numpy as np
import pytest

from slopesim import ArmModel


@pytest.mark.parametrize("call, message", [
    (lambda a: a.gravity_torque([0.1, 0.2], a.gravity_vector()), r"q: expected shape \(3,\) or \(N, 3\)"),
    (lambda a: a.gravity_torque(np.zeros((2, 2, 3)), a.gravity_vector()), r"q: expected shape"),
    (lambda a: a.gravity_torque([0.1, np.nan, 0.0], a.gravity_vector()), "q: must be finite"),
    (lambda a: a.gravity_torque([0.1, 0.2, 0.3], [0, 0, np.inf]), "g_s: must be finite"),
    (lambda a: a.gravity_torque([0.1, 0.2, 0.3], [0, -9.81]), r"g_s: expected shape \(3,\)"),
    (lambda a: a.coriolis_vector([0, 0, 0], [0, 0, np.inf]), "qd: must be finite"),
    (lambda a: a.inertia_matrix([0, 0, 0], p=np.ones(5)), r"p: expected shape \(17,\)"),
    (lambda a: a.forward_dynamics([0, 0, 0], [0, 0, 0], ["a", 0, 0], a.gravity_vector()), "tau: expected numbers"),
    (lambda a: a.gravity_torque(np.zeros((4, 3)), np.zeros((5, 3))), r"batch sizes do not match \(q: 4, p: 1, g_s: 5\)"),
    (lambda a: a.gravity_torque(np.zeros((0, 3)), a.gravity_vector()), r"q: expected shape"),
    (lambda a: a.gravity_vector(R_bw=np.eye(3) * 2), "R_bw: not a rotation"),
    (lambda a: a.gravity_vector(pitch=np.nan), "pitch: must be finite"),
])
def test_bad_inputs(arm, call, message):
    with pytest.raises(ValueError, match=message):
        call(arm)


def test_unknown_backend():
    with pytest.raises(ValueError, match="backend: expected one of 'c', 'reference', got 'fortran'"):
        ArmModel(backend="fortran")


def test_bad_params_file(tmp_path):
    with pytest.raises(ValueError, match="cannot be read"):
        ArmModel(tmp_path / "missing.toml")


def test_inverse_dynamics_validates_qdd(arm):
    with pytest.raises(ValueError, match="qdd: must be finite"):
        arm.inverse_dynamics([0, 0, 0], [0, 0, 0], [0, np.nan, 0], arm.gravity_vector())
    with pytest.raises(ValueError, match=r"qdd: expected shape \(3,\)"):
        arm.inverse_dynamics([0, 0, 0], [0, 0, 0], [0, 0], arm.gravity_vector())
