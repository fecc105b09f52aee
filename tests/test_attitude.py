"""Attitude helpers: paper's sign convention, quaternions, swing, rejection of non-rotations."""

import numpy as np
import pytest

from slopesim import (check_rotation, gravity_swing_frame, gravity_swing_from_pitch_roll,
                      rotation_from_pitch_roll, rotation_from_quaternion)

G = 9.81


@pytest.mark.parametrize("a_deg, b_deg", [(0, 0), (10, 0), (-7, 12), (15, 5), (30, -25)])
def test_in_plane_components_match_paper(a_deg, b_deg):
    a, b = np.radians(a_deg), np.radians(b_deg)
    g_s = gravity_swing_from_pitch_roll(a, b, 0.0, G)
    np.testing.assert_allclose(g_s[[0, 2]], [-G * np.sin(a), -G * np.cos(a) * np.cos(b)], atol=1e-14)
    assert np.linalg.norm(g_s) == pytest.approx(G, rel=1e-15)


def test_nose_up_pitch_raises_the_body_x_axis():
    R = rotation_from_pitch_roll(np.radians(10.0), 0.0)
    assert R[2, 0] > 0  # world z component of x_B


def test_right_hand_roll_about_x_lifts_the_left_side():
    R = rotation_from_pitch_roll(0.0, np.radians(10.0))
    assert R[2, 1] > 0  # positive roll about x lifts y_B (left) -- right-hand rule
    np.testing.assert_allclose(R[:, 0], [1, 0, 0], atol=1e-15)


def test_swing_rotates_about_body_z():
    a = np.radians(10.0)
    g_b = gravity_swing_from_pitch_roll(a, 0.0, 0.0, G)
    psi = np.radians(90.0)
    g_s = gravity_swing_from_pitch_roll(a, 0.0, psi, G)
    # arm turned to the left: the body's backward gravity component is now along +y_S
    np.testing.assert_allclose(g_s, [g_b[1], -g_b[0], g_b[2]], atol=1e-14)


def test_quaternion_matches_pitch_roll():
    a, b = np.radians(12.0), np.radians(-5.0)
    # R_y(-a) R_x(b) as a quaternion product
    qy = np.array([np.cos(-a / 2), 0, np.sin(-a / 2), 0])
    qx = np.array([np.cos(b / 2), np.sin(b / 2), 0, 0])
    w1, x1, y1, z1 = qy
    w2, x2, y2, z2 = qx
    quat = [w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2]
    np.testing.assert_allclose(rotation_from_quaternion(quat), rotation_from_pitch_roll(a, b), atol=1e-15)


def test_batches():
    a = np.radians([0.0, 5.0, 10.0])
    R = rotation_from_pitch_roll(a, np.zeros(3))
    assert R.shape == (3, 3, 3)
    g_s = gravity_swing_frame(R, 0.0, G)
    assert g_s.shape == (3, 3)
    np.testing.assert_allclose(g_s[:, 0], -G * np.sin(a), atol=1e-14)


@pytest.mark.parametrize("R, message", [
    (np.eye(3) * 1.01, "not a rotation"),
    (np.diag([1.0, 1.0, -1.0]), "not a rotation"),          # reflection, det -1
    (np.array([[1, 1e-6, 0], [0, 1, 0], [0, 0, 1.0]]), "not a rotation"),
    (np.eye(2), r"expected a 3x3"),
    (np.full((3, 3), np.nan), "must be finite"),
])
def test_non_rotations_rejected(R, message):
    with pytest.raises(ValueError, match=message):
        gravity_swing_frame(R)
    with pytest.raises(ValueError, match=message):
        check_rotation(R)


def test_nearly_orthonormal_within_tolerance_accepted():
    R = rotation_from_pitch_roll(0.1, 0.2) + 1e-12
    check_rotation(R)


def test_bad_quaternion_and_gravity():
    with pytest.raises(ValueError, match="unit norm"):
        rotation_from_quaternion([1.0, 0.1, 0.0, 0.0])
    with pytest.raises(ValueError, match=r"quat: expected shape \(4,\)"):
        rotation_from_quaternion([1.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="g: gravity magnitude must be > 0"):
        gravity_swing_frame(np.eye(3), 0.0, -9.81)
    with pytest.raises(ValueError, match="pitch: must be finite"):
        rotation_from_pitch_roll(np.inf, 0.0)


@pytest.mark.parametrize("a, b, s", [(0.1, 0.2, 0.3), (-0.5, 0.1, 2.0), (0.0, 0.0, 0.0)])
def test_scalar_closed_form_equals_rotation_path(a, b, s):
    scalar = gravity_swing_from_pitch_roll(a, b, s, G)
    batch = gravity_swing_from_pitch_roll(np.array([a, a]), b, s, G)
    via_R = gravity_swing_frame(rotation_from_pitch_roll(a, b), s, G)
    np.testing.assert_allclose(scalar, via_R, atol=1e-14)
    np.testing.assert_array_equal(batch[1], scalar)
    with pytest.raises(ValueError, match="g: gravity magnitude must be > 0"):
        gravity_swing_from_pitch_roll(a, b, s, -1.0)
