"""Static analyses (Table 3/4 building blocks), trigger and the plain-Python baseline."""

import numpy as np
import pytest

from conftest import rel_err
from slopesim import ArmModel, default_params
from slopesim.paper import baseline
from slopesim.static import gravity_vs_pitch, identical_command_displacement, table3, torque_change
from slopesim.trigger import posture_grid, sensitivity_ratio, trigger_pitch

Q_MID = np.radians([35.0, -50.0, 10.0])


def test_table3_function(arm):
    rows = table3(arm, Q_MID, [0.10, -0.05, 0.02])
    assert [round(rows[a]["gravity_diff"], 2) for a in (0.0, 5.0, 10.0, 15.0)] == [0.0, 93.25, 201.07, 322.66]
    assert all(r["inertia_diff"] == 0.0 and r["coriolis_diff"] == 0.0 for r in rows.values())


def test_gravity_vs_pitch_matches_pointwise(arm):
    G = gravity_vs_pitch(arm, Q_MID, [0.0, 7.5, 15.0])
    np.testing.assert_array_equal(G[1], arm.gravity_torque(Q_MID, arm.gravity_vector(np.radians(7.5))))
    with pytest.raises(ValueError, match="q: expected one posture"):
        gravity_vs_pitch(arm, np.zeros((2, 3)), [0.0])


def test_torque_change_metrics(arm):
    tc = torque_change(arm, Q_MID, 15.0)
    assert tc["boom_pct"] == pytest.approx((tc["G_level"][0] - tc["G_pitched"][0]) / tc["G_level"][0] * 100)
    # the boom torque is the largest component, so Table 3's 15-deg value is the boom's change
    assert tc["G_level"][0] - tc["G_pitched"][0] == pytest.approx(table3(arm, Q_MID, [0, 0, 0], [15.0])[15.0]["gravity_diff"])


def test_identical_command_displacement_is_chord_of_rotation(arm):
    d = identical_command_displacement(arm, Q_MID, 10.0)
    assert d["displacement_m"] == pytest.approx(2 * d["radius_m"] * np.sin(np.radians(5.0)), rel=1e-12)
    with pytest.raises(ValueError, match="pivot: expected"):
        identical_command_displacement(arm, Q_MID, 10.0, pivot="moon")


def test_sensitivity_ratio_by_brute_force(arm_c):
    grid = posture_grid(arm_c.params, 5)
    rho = sensitivity_ratio(arm_c, [6.0], grid=grid)[0]
    G0 = arm_c.gravity_torque(grid, arm_c.gravity_vector(0.0))
    G6 = arm_c.gravity_torque(grid, arm_c.gravity_vector(np.radians(6.0)))
    np.testing.assert_allclose(rho, np.abs(G6 - G0).max(0) / np.abs(G0).max(0), rtol=1e-12)


def test_trigger_is_a_root_and_matches_paper(arm_c):
    trig = trigger_pitch(arm_c, n=33)
    grid = posture_grid(arm_c.params, 33)
    for i, (link, printed) in enumerate(zip(("boom", "stick", "tool"), (6.27, 5.75, 5.74))):
        rho = sensitivity_ratio(arm_c, [trig[link]], grid=grid)[0, i]
        assert rho == pytest.approx(0.10, abs=1e-9)
        assert abs(trig[link] - printed) <= 0.02
    # stick/tool reach every direction on the grid: the trigger tends to 2 asin(0.05)
    assert trig["tool"] == pytest.approx(np.degrees(2 * np.arcsin(0.05)), abs=1e-3)


def test_trigger_bad_input(arm_c):
    with pytest.raises(ValueError, match="n: grid points per joint must be an integer >= 2"):
        trigger_pitch(arm_c, n=1)
    with pytest.raises(ValueError, match="threshold: must be a positive number"):
        trigger_pitch(arm_c, threshold=-0.1)


def test_baseline_matches_reference(ref, rng):
    prm = default_params()
    p = prm.vector()
    for _ in range(50):
        q, qd, _ = ref.random_states(rng, 1)
        q, qd = q[0], qd[0]
        pitch, roll = rng.uniform(-0.3, 0.3, 2)
        g_s = ArmModel(prm).gravity_vector(pitch, roll)
        D, h, G = baseline.full_terms(q, qd, pitch, roll, prm)
        assert rel_err(D, ref.inertia_matrix(q, p)) < 1e-12
        assert rel_err(h, ref.coriolis_vector(q, qd, p)) < 1e-12
        assert rel_err(G, ref.gravity_torque(q, p, g_s)) < 1e-12
        assert rel_err(baseline.gravity_update(q, pitch, roll, prm), G) < 1e-15
        tip = ref.tool_point(q, p)
        q_ik = baseline.closed_form_ik(tip[0], tip[1], q.sum(), prm, elbow_up=q[1] <= 0)
        np.testing.assert_allclose(ref.tool_point(q_ik, p), tip, atol=1e-9)
