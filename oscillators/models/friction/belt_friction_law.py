"""The friction law of a belt or shaft: the textbook's (Fig. 5.14) and the caller's.

The force ``r(v)`` depends on the relative velocity ``v = x' - v0``; it has one smooth
branch for ``v < 0`` and one for ``v > 0`` and is set-valued at ``v = 0`` (sticking).
:func:`friction_law` is the textbook's law, :func:`r_minus` and :func:`r_plus` its branches,
and :func:`friction_branches` splits a law given by the caller into its branches.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

__all__ = ["friction_branches", "friction_law", "r_minus", "r_plus"]

Array = np.ndarray


def r_minus(v: float) -> float:
    """The textbook law's branch for ``v < 0``: ``1/2 + (v + 1)^2 / 2``.

    Examples
    --------
    >>> r_minus(-1.0)
    0.5
    """
    return 0.5 + 0.5 * (v + 1.0) ** 2


def r_plus(v: float) -> float:
    """The textbook law's branch for ``v > 0``: ``-1/2 - (v - 1)^2 / 2``.

    Examples
    --------
    >>> r_plus(1.0)
    -0.5
    """
    return -0.5 - 0.5 * (v - 1.0) ** 2


def friction_law(v_rel: Array | float) -> Array:
    """The textbook's friction force ``r(v)`` against the relative velocity (Fig. 5.14).

    ``r(v) = 1/2 + (v + 1)^2 / 2`` for ``v < 0`` and ``-1/2 - (v - 1)^2 / 2`` for
    ``v > 0``. At ``v = 0`` the force is set-valued (any value in ``[-r0, r0]``); this
    function returns the middle of that set, 0, there.

    Examples
    --------
    >>> [float(r) for r in friction_law([-0.5, 0.0, 0.5])]
    [0.625, 0.0, -0.625]
    """
    v = np.asarray(v_rel, dtype=float)
    if not np.all(np.isfinite(v)):
        raise ValueError("v_rel must contain finite numbers only")
    slip = np.where(v > 0, -0.5 - 0.5 * (v - 1) ** 2, 0.0)
    return np.where(v < 0, 0.5 + 0.5 * (v + 1) ** 2, slip)


def friction_branches(
    r: Any, name: str
) -> tuple[Callable[[float], float], Callable[[float], float], Callable[[float], float] | None]:
    """The two slip branches of a friction law ``r`` given by the caller, and ``r_minus'``.

    ``r`` is None (the textbook's law), a callable of the relative velocity, or a pair of
    callables (branch ``v < 0``, branch ``v > 0``). The derivative of the lower branch is
    known only for the textbook's law (None otherwise). ``name`` is the parameter's name in
    error messages.

    Examples
    --------
    >>> rm, rp, drm = friction_branches(None, "r")
    >>> rm(-0.5), rp(0.5), drm(-0.5)
    (0.625, -0.625, 0.5)
    """
    if r is None:
        return r_minus, r_plus, lambda v: v + 1.0
    if isinstance(r, tuple) and len(r) == 2 and all(callable(f) for f in r):
        rm, rp = r
        return (lambda v: float(rm(v))), (lambda v: float(rp(v))), None
    if callable(r):
        return (lambda v: float(r(min(v, -1e-300)))), (lambda v: float(r(max(v, 1e-300)))), None
    raise ValueError(f"{name} must be None, a callable of the relative velocity, or a pair of "
                     f"callables (branch v < 0, branch v > 0), got {r!r}")
