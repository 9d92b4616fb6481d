"""Fixed points of ``x' = v, v' = f(x, v)`` and their type from the linearisation.

Fixed points lie on the axis ``v = 0`` where ``f(x, 0) = 0``. They are bracketed by
sampling ``f(x, 0)`` on a grid (sign changes, plus near-zero local minima of ``|f|`` for
roots of even multiplicity), refined with ``brentq`` and de-duplicated. The Jacobian
``[[0, 1], [df/dx, df/dv]]`` is the system's analytic one, or central differences.

Examples
--------
>>> import oscillators as osc
>>> [(round(p.x, 6), p.kind) for p in fixed_points(osc.damped_pendulum(0.2), (-4, 4))]
[(-3.141593, 'saddle'), (0.0, 'stable focus'), (3.141593, 'saddle')]
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq, minimize_scalar

from oscillators.core import validate as val
from oscillators.core.system import System

__all__ = ["FixedPoint", "classify", "fixed_points", "jacobian_at", "linearise"]

Array = np.ndarray

KINDS = (
    "stable node",
    "unstable node",
    "stable focus",
    "unstable focus",
    "saddle",
    "centre",
    "degenerate",
)


@dataclass(frozen=True)
class FixedPoint:
    """A fixed point ``(x, v)`` with its linearisation.

    Attributes
    ----------
    x, v : float
        Position (``v`` is always 0 for ``x'' = f(x, x')``).
    jacobian : ndarray, shape (2, 2)
        ``[[0, 1], [df/dx, df/dv]]`` at the point.
    eigenvalues : ndarray, shape (2,)
        Eigenvalues of the Jacobian (complex dtype).
    eigenvectors : ndarray, shape (2, 2)
        The matching eigenvectors as columns (for saddles: the separatrix directions).
    kind : str
        One of ``"stable node"``, ``"unstable node"``, ``"stable focus"``,
        ``"unstable focus"``, ``"saddle"``, ``"centre"``, ``"degenerate"``.
    stable : bool
        True for stable nodes and foci, and for centres of conservative systems
        (Lyapunov stable); False otherwise.
    note : str
        A caveat, e.g. that a linear centre of a non-conservative system may be a weak focus.

    Examples
    --------
    >>> import oscillators as osc
    >>> from oscillators.analysis import linearise
    >>> p = linearise(osc.van_der_pol(0.1), 0.0)
    >>> (p.x, p.v), p.jacobian.tolist(), p.kind, p.stable
    ((0.0, 0.0), [[0.0, 1.0], [-1.0, 0.1]], 'unstable focus', False)
    >>> [complex(round(e.real, 6), round(e.imag, 6)) for e in p.eigenvalues]
    [(0.05+0.998749j), (0.05-0.998749j)]
    """

    x: float
    v: float
    jacobian: Array
    eigenvalues: Array
    eigenvectors: Array
    kind: str
    stable: bool
    note: str = ""


def jacobian_at(system: System, x: float, v: float = 0.0) -> Array:
    """The 2x2 Jacobian of the planar system at ``(x, v)``.

    Uses ``system.jac`` when present, central differences of ``accel`` otherwise.

    Examples
    --------
    >>> import oscillators as osc
    >>> jacobian_at(osc.damped_pendulum(0.5), np.pi)
    array([[ 0.,  1.],
           [ 1., -1.]])
    """
    val.system("system", system)
    x, v = val.finite("x", x), val.finite("v", v)
    if system.jac is not None:
        dfdx, dfdv = system.jac(np.asarray(x), np.asarray(v))
    else:
        f = system.accel
        hx, hv = 1e-6 * (1 + abs(x)), 1e-6 * (1 + abs(v))
        dfdx = (f(np.asarray(x + hx), np.asarray(v)) - f(np.asarray(x - hx), np.asarray(v))) / (
            2 * hx
        )
        dfdv = (f(np.asarray(x), np.asarray(v + hv)) - f(np.asarray(x), np.asarray(v - hv))) / (
            2 * hv
        )
    return np.array([[0.0, 1.0], [float(dfdx), float(dfdv)]])


def classify(jacobian: Array | Sequence[Sequence[float]], tol: float = 1e-9) -> str:
    """The type of a fixed point from its 2x2 Jacobian (trace-determinant plane).

    Parameters
    ----------
    jacobian : array_like, shape (2, 2)
        The Jacobian at the fixed point.
    tol : float
        Relative tolerance (to the Jacobian's size) below which the trace, the
        determinant or the discriminant count as zero.

    Examples
    --------
    >>> classify([[0, 1], [-1, -0.4]]), classify([[0, 1], [-1, -3.0]]), classify([[0, 1], [1, 0]])
    ('stable focus', 'stable node', 'saddle')
    >>> classify([[0, 1], [-1, 0]]), classify([[0, 1], [0, -1]])
    ('centre', 'degenerate')
    """
    j = np.asarray(jacobian, dtype=float)
    if j.shape != (2, 2) or not np.all(np.isfinite(j)):
        raise ValueError(f"jacobian must be a finite 2x2 matrix, got {jacobian!r}")
    tol = val.positive("tol", tol)
    scale = max(1.0, float(np.max(np.abs(j))))
    tr, det = float(np.trace(j)), float(np.linalg.det(j))
    if det < -tol * scale**2:
        return "saddle"
    if abs(det) <= tol * scale**2:
        return "degenerate"
    if abs(tr) <= tol * scale:
        return "centre"
    side = "stable" if tr < 0 else "unstable"
    disc = tr * tr - 4 * det
    return f"{side} focus" if disc < -tol * scale**2 else f"{side} node"


def linearise(system: System, x: float, v: float = 0.0) -> FixedPoint:
    """The linearisation at ``(x, v)`` as a :class:`FixedPoint` (no check that it is one).

    Examples
    --------
    >>> import oscillators as osc
    >>> p = linearise(osc.damped_pendulum(0.5), np.pi)
    >>> p.kind, np.round(np.sort(p.eigenvalues.real), 6)
    ('saddle', array([-1.618034,  0.618034]))
    """
    j = jacobian_at(system, x, v)
    kind = classify(j)
    w, vecs = np.linalg.eig(j)
    w = w.astype(complex)
    stable = kind in ("stable node", "stable focus") or (kind == "centre" and system.conservative)
    note = ""
    if kind == "centre" and not system.conservative:
        note = "linear centre of a non-conservative system: the nonlinear terms decide"
    elif kind == "degenerate":
        note = "zero eigenvalue: the linearisation does not decide the type"
    return FixedPoint(x=float(x), v=float(v), jacobian=j, eigenvalues=w, eigenvectors=vecs,
                      kind=kind, stable=bool(stable), note=note)


def _axis_roots(g: Callable, lo: float, hi: float, n: int) -> list[float]:
    """Roots of ``g`` on [lo, hi]: sign changes plus near-zero local minima of ``|g|``."""
    xs = np.linspace(lo, hi, n)
    with np.errstate(all="ignore"):
        gs = np.asarray(g(xs), dtype=float) + 0 * xs
    if not np.all(np.isfinite(gs)):
        raise ValueError(f"accel(x, 0) is not finite everywhere on region [{lo}, {hi}]")
    scale = max(1.0, float(np.max(np.abs(gs))))
    gsc = lambda x: float(g(np.asarray(x)))  # noqa: E731
    roots = list(xs[gs == 0.0])
    roots += [x for x, gx in ((lo, gs[0]), (hi, gs[-1])) if abs(gx) <= 1e-12 * scale]
    for i in np.nonzero(gs[:-1] * gs[1:] < 0)[0]:
        roots.append(brentq(gsc, xs[i], xs[i + 1], xtol=1e-15, rtol=1e-15))
    a = np.abs(gs)
    for i in range(1, n - 1):
        if a[i] < a[i - 1] and a[i] <= a[i + 1] and gs[i - 1] * gs[i + 1] > 0:
            res = minimize_scalar(
                lambda x: abs(gsc(x)),
                bounds=(xs[i - 1], xs[i + 1]),
                method="bounded",
                options={"xatol": 1e-12},
            )
            if abs(res.fun) <= 1e-10 * scale:
                roots.append(float(res.x))
    return sorted(roots)


def _dedupe(roots: list[float], spacing: float) -> list[float]:
    out: list[float] = []
    for r in roots:
        if not out or abs(r - out[-1]) > max(1e-9 * (1 + abs(r)), 1e-3 * spacing):
            out.append(r)
    return out


def fixed_points(
    system: System,
    region: Sequence[float] | Sequence[Sequence[float]] = (-10.0, 10.0),
    *,
    n: int = 2001,
) -> list[FixedPoint]:
    """All fixed points in a region of the phase plane, sorted by ``x``, with their type.

    Parameters
    ----------
    system : System
        The oscillator ``x'' = accel(x, v)``.
    region : ``(xmin, xmax)`` or ``((xmin, xmax), (vmin, vmax))``
        Where to look; fixed points have ``v = 0``, so only the x range matters (and
        whether ``v = 0`` lies in the v range).
    n : int
        Number of grid points used to bracket roots of ``accel(x, 0)`` (>= 3); roots closer
        together than the grid spacing may be missed.

    Examples
    --------
    >>> import oscillators as osc
    >>> p = fixed_points(osc.damped_pendulum(2.0), (-1, 1))[0]       # overdamped
    >>> p.kind, p.stable
    ('stable node', True)
    """
    val.system("system", system)
    (lo, hi), vlim = _region(region)
    n = val.integer("n", n, low=3)
    if not vlim[0] <= 0.0 <= vlim[1]:
        return []
    roots = _axis_roots(lambda x: system.accel(x, 0.0 * np.asarray(x, float)), lo, hi, n)
    roots = _dedupe(roots, (hi - lo) / (n - 1))
    return [linearise(system, r, 0.0) for r in roots]


def _region(region: object) -> tuple[tuple[float, float], tuple[float, float]]:
    arr = np.asarray(region, dtype=float) if _numeric(region) else None
    if arr is not None and arr.shape == (2,):
        xr, vr = arr, np.array([-math.inf, math.inf])
    elif arr is not None and arr.shape == (2, 2):
        xr, vr = arr
    else:
        raise ValueError(
            f"region must be (xmin, xmax) or ((xmin, xmax), (vmin, vmax)), got {region!r}"
        )
    if not (np.all(np.isfinite(xr)) and xr[1] > xr[0]) or not vr[1] >= vr[0]:
        raise ValueError(f"region must have finite, increasing bounds, got {region!r}")
    return (float(xr[0]), float(xr[1])), (float(vr[0]), float(vr[1]))


def _numeric(obj: object) -> bool:
    try:
        np.asarray(obj, dtype=float)
    except (TypeError, ValueError):
        return False
    return True
