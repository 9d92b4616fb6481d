"""Limit cycles of smooth self-excited oscillators (textbook Figs. 5.16-5.19).

* :func:`draw_trapping_region` -- the ring of the Poincare-Bendixson theorem with the
  trajectory inside it (Fig. 5.16);
* :func:`draw_van_der_pol` -- a phase curve of van der Pol's equation, its limit cycle and
  ``x(t)``, for any ``mu`` (Figs. 5.17-5.19).

Every ``draw_*`` function returns the matplotlib :class:`~matplotlib.figure.Figure`
(it never calls ``plt.show``); pass ``ax`` to draw into existing axes. In a notebook,
assign the result (``fig = osc.figures.draw_...(...)``) so that it is not shown twice.

Examples
--------
>>> import matplotlib
>>> matplotlib.use("Agg")
>>> fig = draw_van_der_pol(1.0, t_end=20.0)
>>> [ax.get_xlabel() for ax in fig.axes]
['$x$', '$t$']
>>> import matplotlib.pyplot as plt
>>> plt.close("all")
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from oscillators.analysis.cycles.finder import limit_cycle
from oscillators.analysis.energy_balance import TrappingRegion
from oscillators.core import validate as val
from oscillators.core.simulate import simulate
from oscillators.figures._axes import axes, finish, panels
from oscillators.models.self_excited import van_der_pol

__all__ = ["draw_trapping_region", "draw_van_der_pol"]

CYCLE_STYLE = {"color": "tab:red", "lw": 2.6}


# -- van der Pol ---------------------------------------------------------------------------
def draw_trapping_region(
    region: TrappingRegion,
    ax: Axes | None = None,
    *,
    trajectory: Any = None,
    circles: bool = True,
) -> Figure:
    """The ring between two one-turn arcs (textbook Fig. 5.16), shaded.

    Parameters
    ----------
    region : TrappingRegion
        From :func:`oscillators.trapping_region`.
    ax : Axes, optional
        Draw into this axes.
    trajectory : Trajectory, optional
        A phase curve to draw inside the ring.
    circles : bool
        Also draw the circles through the two starting points (dotted).

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> import oscillators as osc
    >>> region = osc.trapping_region(osc.van_der_pol(0.3), 0.5, 3.0)
    >>> fig, ax = plt.subplots()
    >>> draw_trapping_region(region, ax) is fig
    True
    >>> ax.get_aspect(), ax.get_xlabel()
    (1.0, '$x$')
    >>> plt.close("all")
    """
    if not isinstance(region, TrappingRegion):
        raise ValueError(f"region must be a TrappingRegion, got {type(region).__name__}")
    fig, ax = axes(ax, figsize=(5.2, 5.0))
    xo, vo = region.boundary("outer")
    xi, vi = region.boundary("inner")
    ax.fill(xo, vo, color="tab:blue", alpha=0.15, lw=0)
    ax.fill(xi, vi, color="white", lw=0)
    ax.plot(xo, vo, color="tab:blue", lw=1.6, label="outer turn (loses energy)")
    ax.plot(xi, vi, color="tab:green", lw=1.6, label="inner turn (gains energy)")
    for turn, color in ((region.inner, "tab:green"), (region.outer, "tab:blue")):
        lo, hi = sorted((turn.a0, turn.a1))
        ax.plot([lo, hi], [0, 0], color=color, lw=4, solid_capstyle="butt")
        ax.annotate("", (0.5 * (lo + hi), -0.25), (0.5 * (lo + hi), 0.25),
                    arrowprops={"arrowstyle": "->", "color": "k"})
        if circles:
            s = np.linspace(0, 2 * np.pi, 300)
            ax.plot(turn.a0 * np.cos(s), turn.a0 * np.sin(s), ":", color=color, lw=1)
    if trajectory is not None:
        ax.plot(trajectory.x, trajectory.v, color="k", lw=0.8, label="a phase curve in the ring")
    ax.set_aspect("equal")
    ax.set_xlabel("$x$")
    ax.set_ylabel(r"$y = \dot x$")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=2, fontsize=8)
    return fig


def draw_van_der_pol(
    mu: float,
    *,
    start: Sequence[float] = (4.0, 0.0),
    t_end: float | None = None,
    ax: Sequence[Axes] | None = None,
) -> Figure:
    """A phase curve of van der Pol's equation with its limit cycle, and ``x(t)``.

    Parameters
    ----------
    mu : float
        ``mu > 0``.
    start : (float, float)
        Initial state of the phase curve.
    t_end : float, optional
        Length of the simulation (default: 30 plus three periods of the cycle).
    ax : pair of Axes, optional
        Draw into these (phase plane, ``x(t)``) instead of a new figure.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> mine, pair = plt.subplots(2, 1)
    >>> draw_van_der_pol(1.0, t_end=10.0, ax=pair) is mine
    True
    >>> pair[0].get_title()
    '$\\\\mu = 1$, period $T = 6.6633$'
    >>> plt.close("all")
    """
    mu = val.positive("mu", mu)
    lc = limit_cycle(van_der_pol(mu))
    t_end = 30.0 + 3 * lc.period if t_end is None else val.positive("t_end", t_end)
    tr = simulate(van_der_pol(mu), tuple(start), t_end, n_points=3001)
    own = ax is None
    _, (left, right) = panels(ax, 2, figsize=(10, 4), width_ratios=(1, 1.5))
    left.plot(tr.x, tr.v, color="k", lw=0.8, label=f"from {tuple(map(float, start))}")
    left.plot(lc.orbit.x, lc.orbit.v, label=f"limit cycle, amplitude {lc.amplitude:.4f}",
              **CYCLE_STYLE)
    left.set_xlabel("$x$")
    left.set_ylabel(r"$\dot x$")
    left.legend(loc="lower left", fontsize=8)
    left.set_title(rf"$\mu = {mu:g}$, period $T = {lc.period:.4f}$", fontsize=10)
    right.plot(tr.t, tr.x, color="k", lw=1.0)
    for s in (1, -1):
        right.axhline(s * lc.amplitude, color="tab:red", ls="--", lw=0.8)
    right.set_xlabel("$t$")
    right.set_ylabel("$x$")
    return finish([left, right], own)
