"""Input checks shared by the Python layer: clear errors that name the argument.

Every check raises ``ValueError`` whose message starts with the argument's
name and, for a range check, states the valid range.
"""

import math
import numbers

import numpy as np

__all__ = [
    "as_finite_array",
    "as_real_array",
    "as_rows",
    "finite_number",
    "positive_number",
    "nonnegative_number",
    "integer_at_least",
    "joint_limit_violation",
    "within_joint_limits",
    "range_text",
    "number_in_range",
    "integer_in_range",
    "cli_number",
]


def as_real_array(name, value):
    """``value`` as a float ndarray of real numbers (NaN and inf allowed); ValueError naming ``name``.

    Integers and floats only: bools, complex numbers, strings (even "0.1") and other objects are
    rejected, not converted (a complex would lose its imaginary part: a wrong number).
    """
    if isinstance(value, (list, tuple)) and _holds_bool(value):   # NumPy would make them 0.0 / 1.0
        raise ValueError(f"{name}: expected numbers (int or float), got {_short(value)} (a bool in it)")
    try:
        raw = value if isinstance(value, np.ndarray) else np.asarray(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name}: expected numbers (int or float), got {_short(value)}") from None
    if raw.dtype.kind not in "iuf":
        if raw.dtype.kind != "O" or not all(isinstance(v, numbers.Real) and not isinstance(v, (bool, np.bool_))
                                            for v in raw.ravel()):
            raise ValueError(f"{name}: expected numbers (int or float), got {_short(value)} (dtype {raw.dtype})")
    try:
        return np.asarray(raw, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name}: expected numbers (int or float), got {_short(value)}") from None


def _holds_bool(seq):
    return any(isinstance(v, (bool, np.bool_)) or (isinstance(v, (list, tuple)) and _holds_bool(v)) for v in seq)


def as_finite_array(name, value):
    """``value`` as a float ndarray; ValueError naming ``name`` if not real numbers, NaN or inf
    (see :func:`as_real_array`)."""
    arr = as_real_array(name, value)
    if not np.all(np.isfinite(arr)):
        bad = np.argwhere(~np.isfinite(np.atleast_1d(arr)))[0]
        raise ValueError(f"{name}: must be finite (no NaN or inf); bad entry at index "
                         f"{tuple(int(i) for i in bad)}")
    return arr


def _short(value, limit=80):
    text = repr(value)
    return text if len(text) <= limit else text[:limit] + "..."


def as_rows(name, value, width):
    """Validate a single vector (width,) or a batch (N, width).

    Returns
    -------
    rows : ndarray, shape (N, width), C-contiguous float64
    single : bool
        True if ``value`` was one vector (the caller then drops the batch axis).
    """
    if type(value) is np.ndarray and value.dtype == np.float64 and value.shape == (width,) \
            and value.flags.c_contiguous and np.isfinite(value).all():  # hot-path shortcut, same result as below
        return value.reshape(1, width), True
    arr = as_finite_array(name, value)
    if arr.ndim == 1 and arr.shape[0] == width:
        return np.ascontiguousarray(arr.reshape(1, width)), True
    if arr.ndim == 2 and arr.shape[1] == width and arr.shape[0] >= 1:
        return np.ascontiguousarray(arr), False
    raise ValueError(f"{name}: expected shape ({width},) or (N, {width}) with N >= 1, got {arr.shape}")


def _unit(unit):
    return f" {unit}" if unit else ""


def finite_number(name, value):
    """A real scalar as a finite float.

    Parameters
    ----------
    name : str
        Argument name used in the error message.
    value : numbers.Real
        Any real number (``int``, ``float``, NumPy integer or floating
        scalar, ...) except ``bool``.  Strings, arrays and other objects are
        rejected, not converted.

    Returns
    -------
    float

    Raises
    ------
    ValueError
        ``"{name}: expected a real number, got ..."`` for a bool or a
        non-real value; ``"{name}: must be finite (no NaN or inf), got ..."``
        for NaN or +/-inf.
    """
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ValueError(f"{name}: expected a real number, got {value!r}")
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"{name}: must be finite (no NaN or inf), got {value!r}")
    return value


def positive_number(name, value, unit=""):
    """A finite float > 0.

    Parameters
    ----------
    name : str
        Argument name used in the error message.
    value : numbers.Real
        As for :func:`finite_number`.
    unit : str, optional
        Unit shown in the message (e.g. ``"kg"``); empty for none.

    Returns
    -------
    float

    Raises
    ------
    ValueError
        The errors of :func:`finite_number`, or
        ``"{name}: must be > 0 {unit} (valid range (0, inf)), got {value}"``.
    """
    value = finite_number(name, value)
    if value <= 0:
        raise ValueError(f"{name}: must be > 0{_unit(unit)} (valid range (0, inf)), got {value:g}")
    return value


def nonnegative_number(name, value, unit=""):
    """A finite float >= 0: as :func:`positive_number`, but 0 is accepted.

    Raises
    ------
    ValueError
        The errors of :func:`finite_number`, or
        ``"{name}: must be >= 0 {unit} (valid range [0, inf)), got {value}"``.
    """
    value = finite_number(name, value)
    if value < 0:
        raise ValueError(f"{name}: must be >= 0{_unit(unit)} (valid range [0, inf)), got {value:g}")
    return value


def integer_at_least(name, value, minimum):
    """An integer >= ``minimum``, as a Python ``int``.

    Parameters
    ----------
    name : str
        Argument name used in the error message.
    value : numbers.Integral
        ``int`` or NumPy integer; ``bool`` and non-integral values (even
        ``2.0``) are rejected.
    minimum : int
        Smallest accepted value.

    Returns
    -------
    int

    Raises
    ------
    ValueError
        ``"{name}: expected an integer >= {minimum}, got ..."`` for a
        non-integer; ``"{name}: must be an integer >= {minimum}, got ..."``
        for one below ``minimum``.
    """
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise ValueError(f"{name}: expected an integer >= {minimum}, got {value!r}")
    value = int(value)
    if value < minimum:
        raise ValueError(f"{name}: must be an integer >= {minimum}, got {value}")
    return value


def joint_limit_violation(q, limits, tol=0.0):
    """Index of the first joint angle outside its limits, or None.

    Parameters
    ----------
    q : array_like, shape (..., n)
        Joint angles, one posture or a batch (last axis: joints).
    limits : array_like, shape (n, 2)
        (lower, upper) per joint, in the unit of ``q``.
    tol : float, optional
        Slack: angles in ``[lower - tol, upper + tol]`` are inside.

    Returns
    -------
    tuple of int or None
        ``None`` if every angle is inside (NaN never is); otherwise the index
        into ``q`` of the first violation in C order, ``(joint,)`` for one
        posture, ``(sample, joint)`` for a batch of shape (N, n).

    Raises
    ------
    ValueError
        If ``limits`` is not of shape (n, 2) with n the length of ``q``'s last axis.
    """
    q = np.asarray(q, dtype=float)
    lim = np.asarray(limits, dtype=float)
    if q.ndim == 0 or lim.shape != (q.shape[-1], 2):
        raise ValueError(f"limits: expected shape (n, 2) for q of shape (..., n), got limits "
                         f"{lim.shape} and q {q.shape}")
    inside = (q >= lim[:, 0] - tol) & (q <= lim[:, 1] + tol)
    if inside.all():
        return None
    return tuple(int(i) for i in np.argwhere(~inside)[0])


def within_joint_limits(name, q, limits, joints=None, *, tol=0.0, hint=""):
    """Joint angles [rad], checked against their limits [rad].

    Parameters
    ----------
    name : str
        Argument name used in the error message.
    q : array_like, shape (..., n)
        Joint angles [rad], one posture or a batch; must be finite.
    limits : array_like, shape (n, 2)
        (lower, upper) per joint [rad], e.g. ``ArmParams.limits``.
    joints : sequence of str, optional
        Joint names for the message (e.g. ``LINKS``); default ``joint 0``, ...
    tol : float, optional
        Slack [rad], as for :func:`joint_limit_violation`.
    hint : str, optional
        Appended to the message in parentheses (e.g. how to disable the check).

    Returns
    -------
    ndarray
        ``q`` as a float array.

    Raises
    ------
    ValueError
        The errors of :func:`as_finite_array`, or, for the first angle
        outside its limits, ``"{name}: {joint} angle {name}[{index}] =
        {angle} deg is outside its joint limits [{lower}, {upper}] deg
        ({hint})"``.
    """
    q = as_finite_array(name, q)
    bad = joint_limit_violation(q, limits, tol)
    if bad is None:
        return q
    j = bad[-1]
    lo, hi = (float(v) for v in np.asarray(limits, dtype=float)[j])
    joint = f"joint {j}" if joints is None else joints[j]
    raise ValueError(
        f"{name}: {joint} angle {name}[{', '.join(map(str, bad))}] = {math.degrees(q[bad]):.4f} deg "
        f"is outside its joint limits [{math.degrees(lo):g}, {math.degrees(hi):g}] deg"
        + (f" ({hint})" if hint else ""))


def range_text(lo, hi, lo_open=False):
    """``"[lo, hi]"`` or ``"(lo, hi]"``: how every range check states its range."""
    return f"{'(' if lo_open else '['}{lo:g}, {hi:g}]"


def number_in_range(name, value, lo, hi, *, lo_open=False, unit=""):
    """A real number in [lo, hi] (``(lo, hi]`` with ``lo_open``) as a float.

    Raises
    ------
    ValueError
        ``"{name}: expected a finite number, got ..."`` for a bool, a non-real or a non-finite
        value; ``"{name}: must be in [lo, hi] {unit}, got ..."`` outside the range.
    """
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real) or not math.isfinite(value):
        raise ValueError(f"{name}: expected a finite number, got {value!r}")
    if (value <= lo if lo_open else value < lo) or value > hi:
        raise ValueError(f"{name}: must be in {range_text(lo, hi, lo_open)}{_unit(unit)}, got {value!r}")
    return float(value)


def integer_in_range(name, value, lo, hi):
    """An integer (not bool, not 2.0) in [lo, hi] as a Python int; ValueError naming the range."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral) or not lo <= value <= hi:
        raise ValueError(f"{name}: must be an integer in [{lo}, {hi}], got {value!r}")
    return int(value)


def cli_number(name, lo, hi, lo_open=False):
    """An argparse ``type`` reading one number checked as :func:`number_in_range` checks it."""
    import argparse

    def parse(text):
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name}: expected a number, got {text!r}") from None
        try:
            return number_in_range(name, v, lo, hi, lo_open=lo_open)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name}: must be in {range_text(lo, hi, lo_open)}, got {text!r}") \
                from None
    return parse
