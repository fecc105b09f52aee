"""The shared input checks of slopesim._validate: accepted values and every kind of rejection."""

import math
from fractions import Fraction

import numpy as np
import pytest

from slopesim import _validate
from slopesim._validate import (finite_number, integer_at_least, joint_limit_violation,
                                nonnegative_number, positive_number, within_joint_limits)

LIMITS = np.radians([[-20.0, 60.0], [-160.0, -30.0], [-120.0, 60.0]])
JOINTS = ("boom", "stick", "tool")


def test_exports():
    for name in ("finite_number", "positive_number", "nonnegative_number", "integer_at_least",
                 "joint_limit_violation", "within_joint_limits", "as_finite_array", "as_rows"):
        assert name in _validate.__all__
        assert getattr(_validate, name).__doc__


# ---------------------------------------------------------------- finite_number
@pytest.mark.parametrize("value, expected", [
    (0, 0.0), (-3, -3.0), (2.5, 2.5), (-1e300, -1e300),
    (np.float64(1.5), 1.5), (np.float32(0.5), 0.5), (np.int64(7), 7.0), (Fraction(1, 4), 0.25),
])
def test_finite_number_accepts_real_numbers(value, expected):
    out = finite_number("x", value)
    assert type(out) is float and out == expected


@pytest.mark.parametrize("value, message", [
    (float("nan"), r"^x: must be finite \(no NaN or inf\), got nan$"),
    (float("inf"), r"^x: must be finite \(no NaN or inf\), got inf$"),
    (-np.inf, r"^x: must be finite \(no NaN or inf\), got -inf$"),
    (True, r"^x: expected a real number, got True$"),
    (np.bool_(False), r"^x: expected a real number, got "),
    ("1.5", r"^x: expected a real number, got '1\.5'$"),
    (None, r"^x: expected a real number, got None$"),
    ([1.0], r"^x: expected a real number, got \[1\.0\]$"),
    (np.array(1.0), r"^x: expected a real number"),
    (1 + 0j, r"^x: expected a real number"),
])
def test_finite_number_rejects(value, message):
    with pytest.raises(ValueError, match=message):
        finite_number("x", value)


# ---------------------------------------------------------------- positive / non-negative
def test_positive_number():
    assert positive_number("m", 2) == 2.0 and type(positive_number("m", 2)) is float
    assert positive_number("m", 1e-300, "kg") == 1e-300


@pytest.mark.parametrize("value, unit, message", [
    (0.0, "kg", r"^m: must be > 0 kg \(valid range \(0, inf\)\), got 0$"),
    (-0.0, "kg", r"^m: must be > 0 kg \(valid range \(0, inf\)\), got -0$"),
    (-1.5, "", r"^m: must be > 0 \(valid range \(0, inf\)\), got -1\.5$"),
    (-2, "m/s^2", r"^m: must be > 0 m/s\^2 \(valid range \(0, inf\)\), got -2$"),
    (float("nan"), "kg", r"^m: must be finite \(no NaN or inf\)"),
    (float("inf"), "kg", r"^m: must be finite \(no NaN or inf\)"),
    (True, "kg", r"^m: expected a real number, got True$"),
    ("3", "kg", r"^m: expected a real number, got '3'$"),
])
def test_positive_number_rejects(value, unit, message):
    with pytest.raises(ValueError, match=message):
        positive_number("m", value, unit)


def test_nonnegative_number():
    assert nonnegative_number("sd", 0) == 0.0
    assert nonnegative_number("sd", -0.0, "deg") == 0.0
    assert nonnegative_number("sd", np.float64(0.25), "deg") == 0.25


@pytest.mark.parametrize("value, unit, message", [
    (-0.1, "deg", r"^sd: must be >= 0 deg \(valid range \[0, inf\)\), got -0\.1$"),
    (-1, "", r"^sd: must be >= 0 \(valid range \[0, inf\)\), got -1$"),
    (float("nan"), "deg", r"^sd: must be finite \(no NaN or inf\)"),
    (-float("inf"), "deg", r"^sd: must be finite \(no NaN or inf\)"),
    (False, "deg", r"^sd: expected a real number, got False$"),
    ("0", "deg", r"^sd: expected a real number"),
])
def test_nonnegative_number_rejects(value, unit, message):
    with pytest.raises(ValueError, match=message):
        nonnegative_number("sd", value, unit)


# ---------------------------------------------------------------- integer_at_least
@pytest.mark.parametrize("value, minimum", [(1, 1), (0, 0), (10**20, 1), (np.int64(5), 1), (np.uint8(2), 2),
                                            (-3, -5)])
def test_integer_at_least_accepts(value, minimum):
    out = integer_at_least("n", value, minimum)
    assert type(out) is int and out == int(value)


@pytest.mark.parametrize("value, minimum, message", [
    (0, 1, r"^n: must be an integer >= 1, got 0$"),
    (-5, 0, r"^n: must be an integer >= 0, got -5$"),
    (np.int64(1), 2, r"^n: must be an integer >= 2, got 1$"),
    (2.0, 1, r"^n: expected an integer >= 1, got 2\.0$"),
    (2.5, 1, r"^n: expected an integer >= 1, got 2\.5$"),
    (float("nan"), 1, r"^n: expected an integer >= 1, got nan$"),
    (float("inf"), 1, r"^n: expected an integer >= 1, got inf$"),
    (True, 0, r"^n: expected an integer >= 0, got True$"),
    ("3", 1, r"^n: expected an integer >= 1, got '3'$"),
    (None, 1, r"^n: expected an integer >= 1, got None$"),
])
def test_integer_at_least_rejects(value, minimum, message):
    with pytest.raises(ValueError, match=message):
        integer_at_least("n", value, minimum)


# ---------------------------------------------------------------- joint limits
def test_joint_limit_violation():
    inside = np.radians([35.0, -50.0, 10.0])
    assert joint_limit_violation(inside, LIMITS) is None
    assert joint_limit_violation(LIMITS[:, 0], LIMITS) is None        # limits are inclusive
    assert joint_limit_violation(LIMITS[:, 1], LIMITS) is None
    assert joint_limit_violation(np.radians([35.0, -50.0, 70.0]), LIMITS) == (2,)
    assert joint_limit_violation(np.radians([80.0, -170.0, 70.0]), LIMITS) == (0,)   # first in order
    batch = np.radians([[35.0, -50.0, 10.0], [35.0, -20.0, 10.0], [80.0, -50.0, 10.0]])
    assert joint_limit_violation(batch, LIMITS) == (1, 1)
    assert joint_limit_violation(batch[:1], LIMITS) is None
    assert joint_limit_violation([0.1, np.nan, 0.0], LIMITS) == (1,)   # NaN is never inside


def test_joint_limit_violation_tolerance():
    just_out = LIMITS[:, 1] + 1e-13
    assert joint_limit_violation(just_out, LIMITS) == (0,)
    assert joint_limit_violation(just_out, LIMITS, tol=1e-12) is None
    assert joint_limit_violation(LIMITS[:, 0] - 2e-12, LIMITS, tol=1e-12) == (0,)


@pytest.mark.parametrize("q, limits", [(np.zeros(2), LIMITS), (np.zeros(3), LIMITS[:, :1]), (0.0, LIMITS)])
def test_joint_limit_violation_shape_mismatch(q, limits):
    with pytest.raises(ValueError, match=r"limits: expected shape \(n, 2\)"):
        joint_limit_violation(q, limits)


def test_within_joint_limits_accepts():
    q = within_joint_limits("q", [0.1, -1.0, 0.0], LIMITS, JOINTS)
    assert isinstance(q, np.ndarray) and q.dtype == float
    np.testing.assert_array_equal(q, [0.1, -1.0, 0.0])
    assert within_joint_limits("q", LIMITS[:, 0], [tuple(r) for r in LIMITS]).shape == (3,)


@pytest.mark.parametrize("q, kwargs, message", [
    (np.radians([35.0, -50.0, 70.0]), dict(joints=JOINTS),
     r"^q: tool angle q\[2\] = 70\.0000 deg is outside its joint limits \[-120, 60\] deg$"),
    ([35.0, -50.0, 10.0], dict(joints=JOINTS, hint="q is in radians"),
     r"^q: boom angle q\[0\] = 2005\.3523 deg is outside its joint limits \[-20, 60\] deg "
     r"\(q is in radians\)$"),
    (np.radians([35.0, -20.0, 10.0]), {},
     r"^q: joint 1 angle q\[1\] = -20\.0000 deg is outside its joint limits \[-160, -30\] deg$"),
    (np.radians([[35.0, -50.0, 10.0], [-25.0, -50.0, 10.0]]), dict(joints=JOINTS),
     r"^q: boom angle q\[1, 0\] = -25\.0000 deg is outside its joint limits \[-20, 60\] deg$"),
    ([0.1, np.nan, 0.0], dict(joints=JOINTS), r"^q: must be finite \(no NaN or inf\)"),
    ([0.1, np.inf, 0.0], dict(joints=JOINTS), r"^q: must be finite \(no NaN or inf\)"),
    (["a", 0.0, 0.0], dict(joints=JOINTS), r"^q: expected numbers"),
])
def test_within_joint_limits_rejects(q, kwargs, message):
    with pytest.raises(ValueError, match=message):
        within_joint_limits("q", q, LIMITS, **kwargs)


def test_within_joint_limits_degrees_in_message_match_math_degrees():
    q = np.array([LIMITS[0, 1] + 0.1, 0.0, 0.0])
    with pytest.raises(ValueError) as err:
        within_joint_limits("q", q, LIMITS, JOINTS)
    assert f"= {math.degrees(q[0]):.4f} deg" in str(err.value)
