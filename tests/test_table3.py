"""Paper Table 3 and the mid-range boom torque, computed (not copied) on the E20 parameters."""

import numpy as np
import pytest

from conftest import rel_err

Q_TABLE3 = np.radians([35.0, -50.0, 10.0])
QD_TABLE3 = np.array([0.10, -0.05, 0.02])

# Table 3's D and h columns are zero because the attitude enters the dynamics only through G.
# D and h take no attitude input, so that is checked on the FULL inverse dynamics instead, at
# Table 3's posture and rates with random accelerations: tau(pitch) - tau(0) == G(pitch) - G(0),
# and tau(pitch) == the independent Newton-Euler torque (tests/reference.py) under that pitch's
# gravity.  Measured (1000 accelerations, pitches 0-15 deg, both backends), relative to the largest
# |tau|: 1.8e-14 against the Newton-Euler torque, 2.0e-16 for the difference.
TOL_TAU_RNEA = 1e-12
TOL_TAU_DIFF = 1e-14


def gravity_pitched(pitch_deg, g):
    """g^S on a chassis pitched nose-up (no roll, swing 0): (-g sin a, 0, -g cos a), docs/MODEL.md."""
    a = np.radians(pitch_deg)
    return np.array([-g * np.sin(a), 0.0, -g * np.cos(a)])


def table3_row(arm, pitch_deg):
    """Max abs differences of D, h, G at pitch vs level ground (Table 3's columns)."""
    D0, h0, G0 = arm.all_terms(Q_TABLE3, QD_TABLE3, arm.gravity_vector(0.0))
    D, h, G = arm.all_terms(Q_TABLE3, QD_TABLE3, arm.gravity_vector(np.radians(pitch_deg)))
    return np.max(np.abs(D - D0)), np.max(np.abs(h - h0)), np.max(np.abs(G - G0))


@pytest.mark.parametrize("pitch_deg, printed", [(0, 0.00), (5, 93.25), (10, 201.07), (15, 322.66)])
def test_table3_to_printed_precision(arm, ref, pitch_deg, printed):
    _, _, dG = table3_row(arm, pitch_deg)
    assert round(dG, 2) == pytest.approx(printed, abs=1e-9)
    # the same column from the independent Newton-Euler gravity torque
    G0_ref = ref.gravity_torque(Q_TABLE3, arm.p, gravity_pitched(0.0, arm.params.g))
    G_ref = ref.gravity_torque(Q_TABLE3, arm.p, gravity_pitched(pitch_deg, arm.params.g))
    assert round(float(np.max(np.abs(G_ref - G0_ref))), 2) == pytest.approx(printed, abs=1e-9)


@pytest.mark.parametrize("pitch_deg", [5.0, 10.0, 15.0])
def test_table3_attitude_enters_inverse_dynamics_only_through_gravity(arm, ref, rng, pitch_deg):
    qdd = rng.uniform(-5.0, 5.0, (200, 3))
    g = arm.params.g
    g0, ga = arm.gravity_vector(0.0), arm.gravity_vector(np.radians(pitch_deg))
    tau0 = arm.inverse_dynamics(Q_TABLE3, QD_TABLE3, qdd, g0)
    tau = arm.inverse_dynamics(Q_TABLE3, QD_TABLE3, qdd, ga)
    assert rel_err(tau0, ref.rnea(Q_TABLE3, QD_TABLE3, qdd, arm.p, gravity_pitched(0.0, g))) < TOL_TAU_RNEA
    assert rel_err(tau, ref.rnea(Q_TABLE3, QD_TABLE3, qdd, arm.p, gravity_pitched(pitch_deg, g))) < TOL_TAU_RNEA
    dG = arm.gravity_torque(Q_TABLE3, ga) - arm.gravity_torque(Q_TABLE3, g0)
    scale = np.maximum(np.abs(tau).max(axis=1), np.abs(tau0).max(axis=1))[:, None]
    assert np.max(np.abs((tau - tau0) - dG) / scale) < TOL_TAU_DIFF
    assert np.max(np.abs(dG)) > 90.0   # Table 3: >= 93 N m from 5 deg on


def test_midrange_boom_gravity_torque_level_ground(arm):
    G = arm.gravity_torque(Q_TABLE3, arm.gravity_vector(0.0))
    assert round(G[0], 1) == pytest.approx(2009.0, abs=1e-9)
