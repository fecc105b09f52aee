"""Paper Table 3 and the mid-range boom torque, computed (not copied) on the E20 parameters."""

import numpy as np
import pytest

Q_TABLE3 = np.radians([35.0, -50.0, 10.0])
QD_TABLE3 = np.array([0.10, -0.05, 0.02])


def table3_row(arm, pitch_deg):
    """Max abs differences of D, h, G at pitch vs level ground (Table 3's columns)."""
    D0, h0, G0 = arm.all_terms(Q_TABLE3, QD_TABLE3, arm.gravity_vector(0.0))
    D, h, G = arm.all_terms(Q_TABLE3, QD_TABLE3, arm.gravity_vector(np.radians(pitch_deg)))
    return np.max(np.abs(D - D0)), np.max(np.abs(h - h0)), np.max(np.abs(G - G0))


@pytest.mark.parametrize("pitch_deg, printed", [(0, 0.00), (5, 93.25), (10, 201.07), (15, 322.66)])
def test_table3_to_printed_precision(arm, pitch_deg, printed):
    dD, dh, dG = table3_row(arm, pitch_deg)
    assert dD == 0.0 and dh == 0.0          # exactly zero, as printed
    assert round(dG, 2) == pytest.approx(printed, abs=1e-9)


def test_midrange_boom_gravity_torque_level_ground(arm):
    G = arm.gravity_torque(Q_TABLE3, arm.gravity_vector(0.0))
    assert round(G[0], 1) == pytest.approx(2009.0, abs=1e-9)
