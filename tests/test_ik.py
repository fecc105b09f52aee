"""Closed-form IK: FK(IK(x)) = x, both branches, unreachable and out-of-limit targets."""

import numpy as np
import pytest

from slopesim import default_params, forward_kinematics, inverse_kinematics

PRM = default_params()


def random_postures(rng, n):
    lim = PRM.limits_array
    return rng.uniform(lim[:, 0], lim[:, 1], size=(n, 3))


def test_fk_ik_roundtrip_within_limits(rng):
    q = random_postures(rng, 5000)
    tip, phi = forward_kinematics(q, PRM)
    branch_up = q[:, 1] <= 0
    for branch, sel in (("up", branch_up), ("down", ~branch_up)):
        q_ik = inverse_kinematics(tip[sel, 0], tip[sel, 1], phi[sel], PRM, branch=branch)
        tip2, phi2 = forward_kinematics(q_ik, PRM)
        assert np.max(np.abs(tip2 - tip[sel])) < 1e-9
        assert np.max(np.abs(np.angle(np.exp(1j * (phi2 - phi[sel]))))) < 1e-9
        np.testing.assert_allclose(q_ik, q[sel], atol=1e-7)  # same branch -> same posture


def test_both_branches_reach_the_same_point(rng):
    q = np.radians([30.0, -60.0, 20.0])
    (x, z), phi = forward_kinematics(q, PRM)
    up = inverse_kinematics(x, z, phi, PRM, branch="up", check_limits=False)
    down = inverse_kinematics(x, z, phi, PRM, branch="down", check_limits=False)
    assert up[1] < 0 < down[1]
    for sol in (up, down):
        tip, ph = forward_kinematics(sol, PRM)
        np.testing.assert_allclose(tip, [x, z], atol=1e-12)


def test_ik_agrees_with_generated_tool_point(arm, rng):
    q = random_postures(rng, 200)
    q[:, 1] = -np.abs(q[:, 1])
    tip = arm.tool_point(q)
    phi = arm.tool_orientation(q)
    q_ik = arm.inverse_kinematics(tip[:, 0], tip[:, 1], phi, check_limits=False)
    np.testing.assert_allclose(arm.tool_point(q_ik), tip, atol=1e-9)


def test_unreachable_target():
    with pytest.raises(ValueError, match=r"target unreachable.*reachable range is \[0\.43, 2\.81\] m"):
        inverse_kinematics(10.0, 0.0, 0.0, PRM)
    with pytest.raises(ValueError, match="target unreachable"):
        inverse_kinematics(0.746 + 0.638, 0.551, 0.0, PRM)  # wrist on the boom pivot


def test_outside_joint_limits():
    q = np.radians([80.0, -50.0, 0.0])  # boom beyond its 60 deg limit
    (x, z), phi = forward_kinematics(q, PRM)
    with pytest.raises(ValueError, match=r"outside the joint limits: boom = 80\.0000 deg, limits \[-20, 60\]"):
        inverse_kinematics(x, z, phi, PRM)
    inverse_kinematics(x, z, phi, PRM, check_limits=False)


def test_bad_arguments():
    with pytest.raises(ValueError, match="branch: expected 'up'"):
        inverse_kinematics(3.0, 1.0, 0.0, PRM, branch="left")
    with pytest.raises(ValueError, match="x: must be finite"):
        inverse_kinematics(np.nan, 1.0, 0.0, PRM)
