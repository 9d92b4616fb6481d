"""The separatrices of a saddle: its stable and unstable invariant curves.

Near a saddle the linearisation has one negative and one positive eigenvalue; the orbits
that tend to the saddle (the *stable* curves) and those that leave it (the *unstable*
curves) start tangent to the two eigenvectors. Each of the four branches is traced from a
point a small ``offset`` along its eigenvector: the unstable ones forward in time, the
stable ones forward in time for the time-reversed system ``x'' = accel(x, -x')`` (then
mapped back). In a damped system the stable curves are the boundaries between the basins
of attraction of neighbouring equilibria.

Examples
--------
>>> import oscillators as osc
>>> s = separatrices(osc.pendulum(), np.pi, t_end=8.0)
>>> e = [osc.pendulum().energy(x, v) for x, v in s.stable + s.unstable]
>>> bool(max(np.nanmax(np.abs(ei - 2.0)) for ei in e) < 1e-8)     # all on the level E = 2
True
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from matplotlib.axes import Axes

from oscillators.analysis.fixed_points import FixedPoint, linearise
from oscillators.core import validate as val
from oscillators.core.events import Event
from oscillators.core.simulate import simulate
from oscillators.core.system import System

__all__ = ["Separatrices", "separatrices"]

Array = np.ndarray

Curve = tuple[Array, Array]

_FAR = 1e3  # without bounds, a branch stops this far from the saddle


@dataclass(frozen=True)
class Separatrices:
    """The four separatrix branches of a saddle (see :func:`separatrices`).

    Attributes
    ----------
    saddle : FixedPoint
        The saddle, with its eigenvalues and eigenvectors.
    stable : tuple of two (x, v) pairs
        The branches that tend to the saddle, each ordered in forward time (its last
        point is next to the saddle).
    unstable : tuple of two (x, v) pairs
        The branches that leave the saddle, in forward time (the first point is next to
        the saddle).

    Examples
    --------
    >>> import numpy as np
    >>> import oscillators as osc
    >>> from oscillators.analysis import separatrices
    >>> s = separatrices(osc.pendulum(), np.pi, t_end=8.0, n_points=51)
    >>> s.saddle.kind, [round(float(e), 12) for e in np.sort(s.saddle.eigenvalues.real)]
    ('saddle', [-1.0, 1.0])
    >>> (xu, vu), (xs, vs) = s.unstable[0], s.stable[0]
    >>> bool(np.hypot(xu[0] - np.pi, vu[0]) < 1e-5), bool(np.hypot(xs[-1] - np.pi, vs[-1]) < 1e-5)
    (True, True)
    """

    saddle: FixedPoint
    stable: tuple[Curve, Curve]
    unstable: tuple[Curve, Curve]

    def draw(self, ax: Axes, color: str = "tab:red", linewidth: float = 1.4) -> Axes:
        """Draw the stable curves solid and the unstable ones dashed into ``ax``."""
        for x, v in self.stable:
            ax.plot(x, v, color=color, linestyle="-", linewidth=linewidth)
        for x, v in self.unstable:
            ax.plot(x, v, color=color, linestyle="--", linewidth=linewidth)
        return ax


def _reversed(system: System) -> System:
    """``x'' = accel(x, -x')``: the same orbits run backwards, with ``v -> -v``."""
    acc, jac = system.accel, system.jac

    def accel(x: Array, v: Array) -> Array:
        return acc(x, -np.asarray(v, float))

    rjac = None
    if jac is not None:

        def rjac(x: Array, v: Array) -> tuple[Array, Array]:
            dfdx, dfdv = jac(x, -np.asarray(v, float))
            return dfdx, -np.asarray(dfdv, float)

    return System(
        name=f"{system.name} (time reversed)",
        accel=accel,
        params=dict(system.params),
        jac=rjac,
        stiffness=system.stiffness,
        coordinate=system.coordinate,
        angle=system.angle,
    )


def _leave(box: tuple[tuple[float, float], tuple[float, float]], sign: float) -> Event:
    (x0, x1), (v0, v1) = box

    def outside(t: float, x: float, v: float) -> float:
        return min(x - x0, x1 - x, sign * v - v0, v1 - sign * v)

    return Event(name="leave", fn=outside, direction=-1.0, terminal=True)


def _box(bounds: object, x: float) -> tuple[tuple[float, float], tuple[float, float]]:
    try:
        (a, b), (c, d) = bounds  # type: ignore[misc]
    except (TypeError, ValueError):
        raise ValueError(f"bounds must be ((xmin, xmax), (vmin, vmax)), got {bounds!r}") from None
    a, b, c, d = (val.finite("bounds", q) for q in (a, b, c, d))
    if not (b > a and d > c and a < x < b and c < 0 < d):
        raise ValueError(f"bounds must be increasing and contain the saddle, got {bounds!r}")
    return (a, b), (c, d)


def separatrices(
    system: System,
    x: float,
    *,
    t_end: float = 20.0,
    offset: float = 1e-6,
    bounds: Sequence[Sequence[float]] | None = None,
    n_points: int = 1001,
) -> Separatrices:
    """Trace the stable and unstable curves of the saddle at ``(x, 0)``.

    Parameters
    ----------
    system : System
        A smooth oscillator ``x'' = accel(x, x')``.
    x : float
        Position of the saddle (``accel(x, 0) = 0``, opposite-sign eigenvalues).
    t_end : float
        How long each branch is followed, > 0. Getting away from the saddle alone takes
        about ``ln(1/offset) / |lambda|`` (14 / |lambda| for the default offset).
    offset : float
        Distance from the saddle along the eigenvector where each branch starts, > 0.
    bounds : ``((xmin, xmax), (vmin, vmax))``, optional
        Stop a branch when it leaves this box (e.g. the plot limits); by default when it
        is 1000 away from the saddle in ``x`` or ``v``.
    n_points : int
        Samples per branch (>= 2).

    Examples
    --------
    >>> import oscillators as osc
    >>> s = separatrices(osc.damped_pendulum(1.5), np.pi, bounds=((-5, 5), (-3, 3)))
    >>> np.round(np.sort(s.saddle.eigenvalues.real), 6)
    array([-3.302776,  0.302776])
    >>> xs, vs = s.stable[0]
    >>> bool(abs(xs[-1] - np.pi) < 1e-5 and abs(vs[-1]) < 1e-5)
    True
    """
    val.system("system", system, smooth=True)
    x = val.magnitude("x", x)
    t_end = val.positive("t_end", t_end)
    offset = val.in_range("offset", offset, 0.0, 0.1, low_open=True)  # a small step off the saddle
    val.time_span(0.0, t_end)  # the bounded-work rule of simulate, checked up front
    n_points = val.integer("n_points", n_points, low=2)
    acc = float(system.accel(np.asarray(x), np.asarray(0.0)))
    if abs(acc) > 1e-9 * (1 + abs(x)):
        raise ValueError(f"x = {x} is not a fixed point (accel(x, 0) = {acc:.3g})")
    saddle = linearise(system, x)
    if saddle.kind != "saddle":
        raise ValueError(f"x = {x} is a {saddle.kind}, not a saddle: it has no separatrices")
    box = _box(((x - _FAR, x + _FAR), (-_FAR, _FAR)) if bounds is None else bounds, x)
    order = np.argsort(saddle.eigenvalues.real)  # [stable, unstable]
    reverse = _reversed(system)
    curves: dict[str, list[Curve]] = {"stable": [], "unstable": []}
    for name, idx in (("stable", order[0]), ("unstable", order[1])):
        w = np.real(saddle.eigenvectors[:, idx])
        w = w / np.hypot(*w)
        for side in (1.0, -1.0):
            x0, v0 = x + side * offset * w[0], side * offset * w[1]
            sign = 1.0 if name == "unstable" else -1.0
            tr = simulate(system if sign > 0 else reverse, (x0, sign * v0), t_end,
                          n_points=n_points, events=_leave(box, sign))
            if not tr.success:
                raise ValueError(f"t_end: tracing a separatrix failed ({tr.message})")
            xs, vs = tr.x, tr.v
            if len(tr.events["leave"]):  # end exactly on the edge of the box
                xs = np.append(xs, tr.event_states["leave"][0, 0])
                vs = np.append(vs, tr.event_states["leave"][0, 1])
            curves[name].append((xs, vs) if sign > 0 else (xs[::-1], -vs[::-1]))
    st, un = curves["stable"], curves["unstable"]
    return Separatrices(saddle=saddle, stable=(st[0], st[1]), unstable=(un[0], un[1]))
