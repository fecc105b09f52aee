"""Static analyses (Table 3/4 building blocks), trigger and the plain-Python baseline."""

import numpy as np
import pytest

from conftest import rel_err
from slopesim import ArmModel, default_params
from slopesim.paper import baseline
from slopesim.static import gravity_vs_pitch, identical_command_displacement, table3, torque_change
from slopesim.trigger import posture_grid, sensitivity_ratio, trigger_pitch

Q_MID = np.radians([35.0, -50.0, 10.0])


QD_MID = np.array([0.10, -0.05, 0.02])

# Tolerances against the independent Newton-Euler reference (tests/reference.py), measured on the
# E20 parameters (both backends): gravity torques 1.4e-16 (one posture) and 4.0e-16 (500 random
# postures) relative to the largest entry; Table 3's gravity column 1.1e-16 relative to max |G|;
# boom_pct / norm_pct 7.1e-14 / 6.8e-14 percentage points (10 000 postures, pitches +-20 deg); the
# full inverse dynamics 1.8e-14 relative to max |tau|, its attitude change minus the change of G
# 2.0e-16; the tool-point displacement 2.2e-16 m (bound 1e-14 m).
TOL_G = 1e-14
TOL_PCT = 1e-12      # percentage points
TOL_TAU_RNEA = 1e-12
TOL_TAU_DIFF = 1e-14


def gravity_pitched(pitch_deg, g):
    """g^S on a chassis pitched nose-up (no roll, swing 0): (-g sin a, 0, -g cos a), docs/MODEL.md."""
    a = np.radians(pitch_deg)
    return np.stack(np.broadcast_arrays(-g * np.sin(a), 0.0, -g * np.cos(a)), axis=-1)


def test_table3_function(arm, ref, rng):
    pitches = (0.0, 5.0, 10.0, 15.0)
    rows = table3(arm, Q_MID, QD_MID, pitches)
    assert [round(rows[a]["gravity_diff"], 2) for a in pitches] == [0.0, 93.25, 201.07, 322.66]
    g = arm.params.g
    G0_ref = ref.gravity_torque(Q_MID, arm.p, gravity_pitched(0.0, g))
    qdd = rng.uniform(-5.0, 5.0, (100, 3))
    tau0 = arm.inverse_dynamics(Q_MID, QD_MID, qdd, arm.gravity_vector(0.0))
    G0 = arm.gravity_torque(Q_MID, arm.gravity_vector(0.0))
    for a in pitches:
        # the gravity column against the Newton-Euler gravity torque
        G_ref = ref.gravity_torque(Q_MID, arm.p, gravity_pitched(a, g))
        assert abs(rows[a]["gravity_diff"] - np.max(np.abs(G_ref - G0_ref))) <= TOL_G * np.max(np.abs(G0_ref))
        # the zero D and h columns, as a property that can fail: the full inverse dynamics moves
        # with the pitch only through G, and is the Newton-Euler torque at each pitch
        ga = arm.gravity_vector(np.radians(a))
        tau = arm.inverse_dynamics(Q_MID, QD_MID, qdd, ga)
        assert rel_err(tau, ref.rnea(Q_MID, QD_MID, qdd, arm.p, gravity_pitched(a, g))) < TOL_TAU_RNEA
        scale = np.maximum(np.abs(tau).max(axis=1), np.abs(tau0).max(axis=1))[:, None]
        dG = arm.gravity_torque(Q_MID, ga) - G0
        assert np.max(np.abs((tau - tau0) - dG) / scale) < TOL_TAU_DIFF


def test_gravity_vs_pitch_matches_pointwise(arm, ref):
    G = gravity_vs_pitch(arm, Q_MID, [0.0, 7.5, 15.0])
    np.testing.assert_array_equal(G[1], arm.gravity_torque(Q_MID, arm.gravity_vector(np.radians(7.5))))
    assert rel_err(G, ref.gravity_torque(Q_MID, arm.p, gravity_pitched(np.array([0.0, 7.5, 15.0]), arm.params.g))) < TOL_G
    with pytest.raises(ValueError, match="q: expected one posture"):
        gravity_vs_pitch(arm, np.zeros((2, 3)), [0.0])


def test_torque_change_metrics(arm, ref, rng):
    g = arm.params.g
    tc = torque_change(arm, Q_MID, 15.0)
    G0 = ref.gravity_torque(Q_MID, arm.p, gravity_pitched(0.0, g))
    G15 = ref.gravity_torque(Q_MID, arm.p, gravity_pitched(15.0, g))
    assert rel_err(tc["G_level"], G0) < TOL_G and rel_err(tc["G_pitched"], G15) < TOL_G
    assert abs(tc["boom_pct"] - (G0[0] - G15[0]) / abs(G0[0]) * 100) < TOL_PCT
    assert abs(tc["norm_pct"] - np.linalg.norm(G15 - G0) / np.linalg.norm(G0) * 100) < TOL_PCT
    # the boom torque changes most, so Table 3's 15-deg value is the boom's change
    assert np.argmax(np.abs(G15 - G0)) == 0
    assert abs(table3(arm, Q_MID, [0, 0, 0], [15.0])[15.0]["gravity_diff"] - (G0[0] - G15[0])) \
        <= TOL_G * np.max(np.abs(G0))
    # a batch of postures within the limits, a negative pitch
    lim = arm.params.limits_array
    q = rng.uniform(lim[:, 0], lim[:, 1], (500, 3))
    tc = torque_change(arm, q, -12.0)
    G0 = ref.gravity_torque(q, arm.p, gravity_pitched(0.0, g))
    Ga = ref.gravity_torque(q, arm.p, gravity_pitched(-12.0, g))
    assert rel_err(tc["G_level"], G0) < TOL_G and rel_err(tc["G_pitched"], Ga) < TOL_G
    assert np.max(np.abs(tc["boom_pct"] - (G0[:, 0] - Ga[:, 0]) / np.abs(G0[:, 0]) * 100)) < TOL_PCT
    assert np.max(np.abs(tc["norm_pct"] - np.linalg.norm(Ga - G0, axis=1) / np.linalg.norm(G0, axis=1) * 100)) \
        < TOL_PCT


@pytest.mark.parametrize("pivot", ["swing_origin", "boom_pivot"])
def test_identical_command_displacement_is_chord_of_rotation(arm, ref, pivot):
    d = identical_command_displacement(arm, Q_MID, 10.0, pivot=pivot)
    # independently: the reference tool point (x, z), relative to the pivot, turned nose-up by
    # 10 deg in the x-z plane (R_y(-a): x -> x cos a - z sin a, z -> x sin a + z cos a)
    x, z = ref.tool_point(Q_MID, arm.p)
    if pivot == "boom_pivot":
        x, z = x - arm.p[12], z - arm.p[13]
    a = np.radians(10.0)
    dx, dz = x * np.cos(a) - z * np.sin(a) - x, x * np.sin(a) + z * np.cos(a) - z
    assert d["dx_m"] == pytest.approx(dx, abs=1e-14) and d["dz_m"] == pytest.approx(dz, abs=1e-14)
    assert d["radius_m"] == pytest.approx(np.hypot(x, z), abs=1e-14)
    assert d["displacement_m"] == pytest.approx(2 * np.hypot(x, z) * np.sin(a / 2), abs=1e-14)
    assert d["dz_m"] > 0.5   # nose-up lifts the forward tool point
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
