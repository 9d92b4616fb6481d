"""Equilibria of a one-parameter family of oscillators: scans, branches, bifurcations.

A *family* is a callable ``p -> System`` (for example ``osc.rotating_hoop`` with the spin
rate ``omega``, or ``osc.damped_pendulum`` with the damping ratio ``delta``).
:func:`scan_equilibria` applies :func:`~oscillators.analysis.fixed_points.fixed_points` at
each parameter value; the result joins the points into *branches* of one type (a stable
branch is drawn solid, an unstable one dashed by
:func:`oscillators.figures.draw_equilibria`), follows the eigenvalues of one fixed point,
and counts the points. :func:`critical_parameter` locates the parameter where the
determinant (a branch point) or the discriminant (node <-> focus) of the Jacobian at a
persisting fixed point vanishes, and :func:`classify_bifurcation` names the local
bifurcation there by counting the fixed points nearby on either side.

Examples
--------
>>> import oscillators as osc
>>> scan = scan_equilibria(osc.rotating_hoop, [0.5, 2.0], (-3.0, 3.0))
>>> scan.count().tolist()
[1, 3]
>>> round(critical_parameter(osc.rotating_hoop, (0.5, 2.0), x=0.0), 12)
1.0
>>> classify_bifurcation(osc.rotating_hoop, 1.0, x=0.0).kind
'supercritical pitchfork'
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from oscillators.analysis.fixed_points import FixedPoint, fixed_points, jacobian_at
from oscillators.core import validate as val
from oscillators.core.system import System

__all__ = [
    "Branch",
    "EquilibriumScan",
    "LocalBifurcation",
    "classify_bifurcation",
    "critical_parameter",
    "scan_equilibria",
]

Array = np.ndarray

Family = Callable[[float], System]


@dataclass(frozen=True)
class Branch:
    """A run of fixed points of one type, followed continuously in the parameter.

    Attributes
    ----------
    parameter, x : ndarray
        The parameter values and the positions of the fixed point (same length).
    kind : str
        The type, as :attr:`oscillators.analysis.FixedPoint.kind` (``"centre"``, ...).
    stable : bool
        Stability of the points (centres of conservative systems count as stable).

    Examples
    --------
    >>> import oscillators as osc
    >>> from oscillators.analysis import scan_equilibria
    >>> side = scan_equilibria(osc.rotating_hoop, [1.5, 2.0], (0.5, 3.0)).branches()
    >>> [(b.kind, b.stable, b.parameter.tolist(), b.x.round(6).tolist()) for b in side]
    [('centre', True, [1.5, 2.0], [1.110242, 1.318116])]
    """

    parameter: Array
    x: Array
    kind: str
    stable: bool


@dataclass(frozen=True)
class EquilibriumScan:
    """Fixed points at each value of a parameter (see :func:`scan_equilibria`).

    Attributes
    ----------
    parameter : ndarray, shape (n,)
        The parameter values, increasing.
    points : tuple of tuples of FixedPoint
        The fixed points found at each value, sorted by ``x``.
    region : tuple
        The x range searched.
    name : str
        The parameter's name (for axis labels).

    Examples
    --------
    >>> import oscillators as osc
    >>> from oscillators.analysis import scan_equilibria
    >>> scan = scan_equilibria(osc.rotating_hoop, [0.5, 1.5, 2.0], (-3.0, 3.0), name="omega")
    >>> scan.count().tolist(), [p.kind for p in scan.at(1.6)]
    ([1, 3, 3], ['centre', 'saddle', 'centre'])
    >>> scan.eigenvalues(0.0)[0].round(6).tolist()           # the bottom, a centre at 0.5
    [-0.866025j, 0.866025j]
    """

    parameter: Array
    points: tuple[tuple[FixedPoint, ...], ...]
    region: tuple[float, float]
    name: str = "p"

    def count(self) -> Array:
        """Number of fixed points at each parameter value."""
        return np.array([len(p) for p in self.points])

    def at(self, value: float) -> tuple[FixedPoint, ...]:
        """The fixed points at the scanned parameter value nearest to ``value``."""
        value = val.finite("value", value)
        return self.points[int(np.argmin(np.abs(self.parameter - value)))]

    def eigenvalues(self, x: float, tol: float = 1e-6) -> Array:
        """Eigenvalues of the fixed point at ``x`` for every parameter value.

        Returns an array of shape ``(n, 2)`` (complex, sorted by real then imaginary
        part); rows are NaN where no fixed point lies within ``tol`` of ``x``.
        """
        x, tol = val.finite("x", x), val.positive("tol", tol)
        out = np.full((len(self.parameter), 2), np.nan + 0j)
        for i, pts in enumerate(self.points):
            near = [p for p in pts if abs(p.x - x) <= tol]
            if near:
                out[i] = np.sort_complex(near[0].eigenvalues)
        return out

    def branches(self, max_jump: float | None = None) -> list[Branch]:
        """Join the fixed points into branches of one type.

        A point continues the branch of the previous parameter value that has the same
        type and the nearest position, if it moved by at most ``max_jump`` (default: a
        tenth of the scanned x range); otherwise it starts a new branch. A change of type
        (a centre becoming a saddle) therefore ends one branch and starts another.
        """
        lo, hi = self.region
        jump = 0.1 * (hi - lo) if max_jump is None else val.positive("max_jump", max_jump)
        done: list[list] = []
        open_: list[list] = []  # [kind, stable, [params], [xs]]
        for p, pts in zip(self.parameter, self.points, strict=True):
            taken: set[int] = set()
            continued: list[list] = []
            for fp in pts:
                best, dist = None, jump
                for j, br in enumerate(open_):
                    d = abs(br[3][-1] - fp.x)
                    if j not in taken and br[0] == fp.kind and d <= dist:
                        best, dist = j, d
                if best is None:
                    continued.append([fp.kind, fp.stable, [p], [fp.x]])
                else:
                    taken.add(best)
                    open_[best][2].append(p)
                    open_[best][3].append(fp.x)
                    continued.append(open_[best])
            done += [br for j, br in enumerate(open_) if j not in taken]
            open_ = continued
        done += open_
        out = [Branch(parameter=np.array(b[2]), x=np.array(b[3]), kind=b[0], stable=bool(b[1]))
               for b in done]
        return sorted(out, key=lambda b: (b.parameter[0], b.x[0]))


def _family(family: object) -> Family:
    if not callable(family):
        raise ValueError(f"family must be a callable parameter -> System, got {family!r}")
    return family  # type: ignore[return-value]


def _system(family: Family, p: float) -> System:
    return val.system(f"family({p!r})", family(p))


def scan_equilibria(
    family: Family,
    values: Sequence[float] | Array,
    region: Sequence[float] = (-10.0, 10.0),
    *,
    n: int = 2001,
    name: str = "p",
) -> EquilibriumScan:
    """The fixed points of ``family(p)`` in ``region`` for each ``p`` in ``values``.

    Parameters
    ----------
    family : callable
        ``family(p)`` returns the System at parameter ``p``.
    values : sequence of float
        Parameter values (at least one, finite); they are sorted.
    region : pair
        The x range searched, as for :func:`oscillators.fixed_points`.
    n : int
        Grid points used to bracket the fixed points (>= 3).
    name : str
        The parameter's name in LaTeX math (e.g. ``"\\omega"``), for axis labels.

    Examples
    --------
    >>> import oscillators as osc
    >>> s = scan_equilibria(osc.damped_pendulum, [0.5, 1.5], (-1.0, 4.0), name="delta")
    >>> [[p.kind for p in pts] for pts in s.points]
    [['stable focus', 'saddle'], ['stable node', 'saddle']]
    """
    family = _family(family)
    vals = np.asarray(values, dtype=float).ravel()
    if vals.size == 0 or not np.all(np.isfinite(vals)):
        raise ValueError(f"values must be a non-empty sequence of finite numbers, got {values!r}")
    vals = np.sort(vals)
    try:
        lo, hi = (val.finite("region", b) for b in region)
    except TypeError:
        raise ValueError(f"region must be a pair (xmin, xmax), got {region!r}") from None
    if not hi > lo:
        raise ValueError(f"region must be increasing, got {region!r}")
    pts = tuple(tuple(fixed_points(_system(family, p), (lo, hi), n=n)) for p in vals)
    return EquilibriumScan(parameter=vals, points=pts, region=(lo, hi), name=str(name))


def _jacobian_measure(family: Family, x: float, quantity: str) -> Callable[[float], float]:
    def measure(p: float) -> float:
        j = jacobian_at(_system(family, p), x)
        det = float(np.linalg.det(j))
        return det if quantity == "det" else float(np.trace(j)) ** 2 - 4.0 * det

    return measure


def critical_parameter(
    family: Family,
    bracket: Sequence[float],
    x: float = 0.0,
    *,
    quantity: str = "det",
) -> float:
    """The parameter in ``bracket`` where the fixed point at ``x`` changes its nature.

    Parameters
    ----------
    family : callable
        ``family(p)`` returns the System at parameter ``p``.
    bracket : pair
        ``(p_low, p_high)``; the chosen quantity must change sign between them.
    x : float
        A fixed point that persists over the whole bracket (``accel(x, 0) = 0``).
    quantity : {"det", "discriminant"}
        ``"det"``: the determinant of the Jacobian vanishes (a zero eigenvalue: fixed
        points branch off, e.g. a centre turns into a saddle). ``"discriminant"``:
        ``trace**2 - 4 det`` vanishes (a repeated eigenvalue: a focus turns into a node).

    Examples
    --------
    >>> import oscillators as osc
    >>> round(critical_parameter(osc.damped_pendulum, (0.5, 2.0), quantity="discriminant"), 12)
    1.0
    """
    family = _family(family)
    x = val.finite("x", x)
    if quantity not in ("det", "discriminant"):
        raise ValueError(f"quantity must be 'det' or 'discriminant', got {quantity!r}")
    try:
        p0, p1 = (val.finite("bracket", b) for b in bracket)
    except TypeError:
        raise ValueError(f"bracket must be a pair (p_low, p_high), got {bracket!r}") from None
    if not p1 > p0:
        raise ValueError(f"bracket must be increasing, got {bracket!r}")
    for p in (p0, p1):
        acc = float(_system(family, p).accel(np.asarray(x), np.asarray(0.0)))
        if abs(acc) > 1e-9 * (1 + abs(x)):
            raise ValueError(f"x = {x} is not a fixed point at parameter {p} (accel = {acc:.3g})")
    measure = _jacobian_measure(family, x, quantity)
    f0, f1 = measure(p0), measure(p1)
    if f0 * f1 > 0:
        raise ValueError(
            f"bracket: the {quantity} of the Jacobian at x = {x} has the same sign at both "
            f"ends ({f0:.3g}, {f1:.3g}); choose a bracket across the change"
        )
    if f0 == 0:
        return p0
    if f1 == 0:
        return p1
    return float(brentq(measure, p0, p1, xtol=1e-14, rtol=4 * np.finfo(float).eps))


@dataclass(frozen=True)
class LocalBifurcation:
    """The local bifurcation at a critical parameter (see :func:`classify_bifurcation`).

    Attributes
    ----------
    kind : str
        ``"saddle-node"``, ``"supercritical pitchfork"``, ``"subcritical pitchfork"``,
        ``"transcritical"``, ``"none"`` (nothing changes nearby) or ``"unknown"``.
    parameter : float
        The critical parameter.
    below, above : tuple of FixedPoint
        The fixed points near ``x`` just below and just above it.

    Examples
    --------
    >>> import oscillators as osc
    >>> from oscillators.analysis import classify_bifurcation
    >>> r = classify_bifurcation(osc.rotating_hoop, 1.0, x=0.0)
    >>> r.kind, r.parameter, len(r.below), len(r.above)
    ('supercritical pitchfork', 1.0, 1, 3)
    """

    kind: str
    parameter: float
    below: tuple[FixedPoint, ...]
    above: tuple[FixedPoint, ...]


def _name(below: tuple[FixedPoint, ...], above: tuple[FixedPoint, ...], x: float) -> str:
    counts = sorted((len(below), len(above)))
    if counts == [0, 2]:
        return "saddle-node"
    if counts == [1, 3]:
        three = below if len(below) == 3 else above
        pair_stable = [three[0].stable, three[2].stable]
        if all(pair_stable) and not three[1].stable:
            return "supercritical pitchfork"
        if not any(pair_stable) and three[1].stable:
            return "subcritical pitchfork"
        return "unknown"
    if counts == [2, 2]:
        near_b = min(below, key=lambda p: abs(p.x - x))
        near_a = min(above, key=lambda p: abs(p.x - x))
        other_b = next(p for p in below if p is not near_b)
        other_a = next(p for p in above if p is not near_a)
        if near_b.stable != near_a.stable and other_b.stable != other_a.stable:
            return "transcritical"  # the two branches cross and exchange stability
    if len(below) == len(above) and [p.stable for p in below] == [p.stable for p in above]:
        return "none"  # e.g. a focus turning into a node: same points, same stability
    return "unknown"


def classify_bifurcation(
    family: Family,
    critical: float,
    x: float = 0.0,
    *,
    step: float = 1e-2,
    window: float = 0.5,
    n: int = 2001,
) -> LocalBifurcation:
    """Name the bifurcation of ``family`` at ``critical`` near the point ``x``.

    The fixed points within ``window`` of ``x`` are found at ``critical -/+ step`` and
    counted: 0 <-> 2 is a saddle-node (two points meet and disappear); 1 <-> 3 is a
    pitchfork, *supercritical* when the new pair is stable and the middle point unstable,
    *subcritical* when the pair is unstable and the middle point stable; 2 <-> 2 with
    the stabilities exchanged is transcritical. The same points with the same stability
    on both sides is ``"none"`` (for example a stable focus turning into a stable node).

    Parameters
    ----------
    family : callable
        ``family(p)`` returns the System at parameter ``p``.
    critical : float
        The critical parameter (e.g. from :func:`critical_parameter`).
    x : float
        Where the bifurcation happens.
    step : float
        Distance in the parameter on either side, > 0 (small, but large enough for the
        new points to separate by more than the search grid).
    window : float
        Half-width of the x interval searched around ``x``, > 0.
    n : int
        Grid points for :func:`oscillators.fixed_points` (>= 3).

    Examples
    --------
    >>> import oscillators as osc
    >>> r = classify_bifurcation(osc.rotating_hoop, 1.0, x=0.0)
    >>> [p.kind for p in r.below], [p.kind for p in r.above]
    (['centre'], ['centre', 'saddle', 'centre'])
    """
    family = _family(family)
    critical, x = val.finite("critical", critical), val.finite("x", x)
    step, window = val.positive("step", step), val.positive("window", window)
    region = (x - window, x + window)
    below = tuple(fixed_points(_system(family, critical - step), region, n=n))
    above = tuple(fixed_points(_system(family, critical + step), region, n=n))
    return LocalBifurcation(kind=_name(below, above, x), parameter=critical, below=below,
                            above=above)
