"""Input checks shared by the Python layer: clear errors that name the argument."""

import numpy as np

__all__ = ["as_finite_array", "as_rows"]


def as_finite_array(name, value):
    """``value`` as a float ndarray; ValueError naming ``name`` if non-numeric, NaN or inf."""
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name}: expected numbers, got {value!r}") from None
    if not np.all(np.isfinite(arr)):
        bad = np.argwhere(~np.isfinite(np.atleast_1d(arr)))[0]
        raise ValueError(f"{name}: must be finite (no NaN or inf); bad entry at index "
                         f"{tuple(int(i) for i in bad)}")
    return arr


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
