"""Input validation shared by every public function.

Each helper raises ``ValueError`` naming the parameter and its admissible range, so that
bad input never turns into a silent NaN further down.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from oscillators.core.system import System

__all__ = []


def finite(name: str, value: float) -> float:
    """Return ``value`` as a float, or raise if it is not a finite real number."""
    try:
        out = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a finite real number, got {value!r}") from None
    if not math.isfinite(out):
        raise ValueError(f"{name} must be a finite real number, got {value!r}")
    return out


def positive(name: str, value: float) -> float:
    """Return ``value`` as a float, or raise unless it is finite and > 0."""
    out = finite(name, value)
    if out <= 0:
        raise ValueError(f"{name} must be > 0, got {value!r}")
    return out


def nonnegative(name: str, value: float) -> float:
    """Return ``value`` as a float, or raise unless it is finite and >= 0."""
    out = finite(name, value)
    if out < 0:
        raise ValueError(f"{name} must be >= 0, got {value!r}")
    return out


def in_range(
    name: str,
    value: float,
    low: float = -math.inf,
    high: float = math.inf,
    *,
    low_open: bool = False,
    high_open: bool = False,
) -> float:
    """Return ``value`` as a float, or raise unless it lies in the given interval."""
    out = finite(name, value)
    bad_low = out <= low if low_open else out < low
    bad_high = out >= high if high_open else out > high
    if bad_low or bad_high:
        lb = "(" if low_open else "["
        hb = ")" if high_open else "]"
        raise ValueError(f"{name} must lie in {lb}{low}, {high}{hb}, got {value!r}")
    return out


def integer(name: str, value: int, low: int | None = None) -> int:
    """Return ``value`` as an int, or raise unless it is an integer (>= ``low``)."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise ValueError(f"{name} must be an integer, got {value!r}")
    out = int(value)
    if low is not None and out < low:
        raise ValueError(f"{name} must be an integer >= {low}, got {value!r}")
    return out


def real_array(name: str, value: object) -> np.ndarray:
    """Return ``value`` (a number or an array of them) as a float array, or raise.

    Booleans, ``None``, strings and complex numbers are refused (``np.asarray(None,
    dtype=float)`` would be a silent NaN); objects that convert to a float (SymPy numbers)
    are accepted. Non-finite entries are left to the caller, whose admissible range differs.
    """
    try:
        raw = np.asarray(value)
    except (TypeError, ValueError):  # ragged sequences
        raw = None
    if raw is not None and (raw.dtype.kind in "iuf" or (raw.dtype.kind == "O" and not any(
            v is None or isinstance(v, (bool, str, bytes, complex)) for v in raw.ravel()))):
        try:
            return np.asarray(value, dtype=float)
        except (TypeError, ValueError):
            pass
    raise ValueError(f"{name} must be a real number or an array of them, got {value!r}")


def finite_array(name: str, value: object) -> np.ndarray:
    """:func:`real_array` with every entry finite (times, arguments of exact solutions)."""
    arr = real_array(name, value)
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must contain finite numbers only, got {value!r}")
    return arr


def state(name: str, value: Sequence[float] | np.ndarray) -> np.ndarray:
    """Return a finite initial state as an array of shape (2,) or (n, 2).

    A single point ``(x0, v0)`` gives shape (2,); many points give shape (n, 2).
    """
    arr = np.asarray(value, dtype=float)
    if arr.ndim == 1 and arr.shape == (2,):
        pass
    elif arr.ndim == 2 and arr.shape[1] == 2 and arr.shape[0] >= 1:
        pass
    else:
        raise ValueError(
            f"{name} must be a pair (x0, v0) or an array of shape (n, 2), got shape {arr.shape}"
        )
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must contain finite numbers only, got {value!r}")
    return arr


def system(name: str, value: object, *, smooth: bool = False) -> System:
    """Return ``value`` if it is an oscillators :class:`System` (a smooth one if asked).

    Examples
    --------
    >>> import oscillators as osc
    >>> system("system", osc.duffing(0.5)).name
    'Duffing'
    >>> system("system", "duffing")
    Traceback (most recent call last):
    ...
    ValueError: system must be an oscillators System, got str
    """
    if not isinstance(value, System):
        raise ValueError(f"{name} must be an oscillators System, got {type(value).__name__}")
    if smooth and not value.smooth:
        raise ValueError(f"{name} must be a smooth oscillators System, got the non-smooth "
                         f"{value.name!r} (friction systems have their own integrate)")
    return value
