"""The stick-slip cycle on a belt (textbook Figs. 5.20-5.21).

* :func:`draw_belt_portrait` -- the phase portrait with the sticky segment and the cycle;
* :func:`draw_stick_slip_velocity` -- the velocity over time with the stick phases;
* :func:`draw_stick_slip` -- both, for a belt speed and a damping (the explorer's figure).

Every ``draw_*`` function returns the matplotlib :class:`~matplotlib.figure.Figure`
(it never calls ``plt.show``); pass ``ax`` to draw into existing axes. In a notebook,
assign the result (``fig = osc.figures.draw_...(...)``) so that it is not shown twice.

Examples
--------
>>> import matplotlib
>>> matplotlib.use("Agg")
>>> fig = draw_stick_slip(0.5, 0.01)
>>> len(fig.axes)
2
>>> import matplotlib.pyplot as plt
>>> plt.close("all")
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from oscillators.analysis.belt_cycle import StickSlipCycle, stick_slip_cycle
from oscillators.analysis.sticking import stick_intervals
from oscillators.core import validate as val
from oscillators.figures._axes import axes, finish, panels
from oscillators.figures.limit_cycles import CYCLE_STYLE
from oscillators.models.friction.belt import BeltFriction, stick_slip

__all__ = ["draw_belt_portrait", "draw_stick_slip", "draw_stick_slip_velocity"]


# -- stick-slip ------------------------------------------------------------------------------
def draw_belt_portrait(
    system: BeltFriction,
    cycle: StickSlipCycle | None = None,
    ax: Axes | None = None,
    *,
    starts: Sequence[Sequence[float]] = (),
    t_end: float = 40.0,
    xlim: Sequence[float] = (-2.0, 2.5),
    vlim: Sequence[float] = (-2.0, 1.5),
    field: bool = True,
) -> Figure:
    """Vector field, phase curves and the stick-slip limit cycle (textbook Fig. 5.20).

    The jump line ``v = v0`` is dashed, its sticky segment A-C drawn thick; S marks the
    equilibrium, B the point where the slip from C comes back to the belt.

    Parameters
    ----------
    system : BeltFriction
        From :func:`oscillators.stick_slip` or :func:`oscillators.froude_pendulum`.
    cycle : StickSlipCycle, optional
        Its stick-slip cycle (from :func:`oscillators.stick_slip_cycle`), drawn with the
        points A, B, C and the sticky segment.
    ax : Axes, optional
        Draw into this axes instead of a new figure.
    starts : sequence of (float, float)
        Starting points of further phase curves.
    t_end : float
        Integration time of those curves, > 0.
    xlim, vlim : pair
        Plot limits.
    field : bool
        Draw the direction of the flow as unit arrows.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> import oscillators as osc
    >>> fig, ax = plt.subplots()
    >>> draw_belt_portrait(osc.stick_slip(0.5, 0.01), ax=ax, field=False) is fig
    True
    >>> ax.get_xlabel(), [t.get_text() for t in ax.texts]
    ('$x$', ['S'])
    >>> plt.close("all")
    """
    if not isinstance(system, BeltFriction):
        raise ValueError("system must come from stick_slip() or froude_pendulum()")
    t_end = val.positive("t_end", t_end)
    fig, ax = axes(ax, figsize=(6.4, 5.0))
    (x0, x1), (y0, y1) = (tuple(map(float, xlim)), tuple(map(float, vlim)))
    if field:  # unit arrows: the direction of the flow
        X, Y = np.meshgrid(np.linspace(x0, x1, 23), np.linspace(y0, y1, 19))
        Y = np.where(np.abs(Y - system.v0) < 1e-9, Y + 1e-6, Y)  # off the jump line
        U, V = Y, system.accel(X, Y)
        norm = np.hypot(U, V) + 1e-300
        ax.quiver(X, Y, U / norm, V / norm, color="0.65", angles="xy", scale=30, width=0.003,
                  headwidth=4)
    ax.axhline(system.v0, color="0.3", ls="--", lw=0.8)
    for y in starts:
        tr = system.integrate(tuple(map(float, y)), t_end, n_points=4001)
        ax.plot(tr.x, tr.v, color="tab:blue", lw=0.9)
        ax.plot([y[0]], [y[1]], "o", color="tab:blue", ms=3)
    try:
        fp = system.fixed_point()
        ax.plot([fp.x], [0.0], "o", color="tab:red", mfc="white", ms=6, zorder=5)
        ax.annotate("S", (fp.x, 0.0), xytext=(4, -12), textcoords="offset points")
    except ValueError:  # no equilibrium (Froude with a friction moment above omega0^2)
        pass
    if cycle is not None:
        ax.plot(cycle.orbit.x, cycle.orbit.v, **CYCLE_STYLE, zorder=4, label="limit cycle")
        for name, (px, py), dy in (("A", cycle.A, 6), ("B", cycle.B, 6), ("C", cycle.C, 6)):
            ax.plot([px], [py], "ko", ms=4, zorder=6)
            ax.annotate(name, (px, py), xytext=(-4, dy), textcoords="offset points")
        ax.plot([cycle.A[0], cycle.C[0]], [system.v0] * 2, color="0.35", lw=6,
                solid_capstyle="butt", zorder=3, label="sticky segment AC")
        ax.legend(loc="lower left", fontsize=8)
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    c = system.coordinate
    ax.set_xlabel(f"${c}$")
    ax.set_ylabel(rf"$y = \dot {c}$")
    return fig


def draw_stick_slip_velocity(
    cycle: StickSlipCycle, ax: Axes | None = None, *, periods: float = 3.0
) -> Figure:
    """The velocity on the stick-slip cycle against time, stick phases shaded (Fig. 5.21).

    Parameters
    ----------
    cycle : StickSlipCycle
        From :func:`oscillators.stick_slip_cycle`.
    ax : Axes, optional
        Draw into this axes instead of a new figure.
    periods : float
        How many periods to draw, > 0.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import oscillators as osc
    >>> cycle = osc.stick_slip_cycle(osc.stick_slip(0.5, 0.01))
    >>> fig = draw_stick_slip_velocity(cycle, periods=2)
    >>> len(fig.axes[0].patches)          # one shaded stick phase per period
    2
    >>> import matplotlib.pyplot as plt
    >>> plt.close("all")
    """
    if not isinstance(cycle, StickSlipCycle):
        raise ValueError(f"cycle must be a StickSlipCycle, got {type(cycle).__name__}")
    periods = val.positive("periods", periods)
    fig, ax = axes(ax, figsize=(7.5, 3.0))
    t = np.linspace(0.0, periods * cycle.period, 3001)
    # the samples of the orbit contain both ends of every mode; repeat them period by period
    n = int(np.ceil(periods))
    tt = np.concatenate([cycle.orbit.t + k * cycle.period for k in range(n)])
    vv = np.tile(cycle.orbit.v, n)
    keep = tt <= t[-1]
    ax.plot(tt[keep], vv[keep], color="k", lw=1.2)
    for k in range(n):
        for a, b in stick_intervals(cycle.orbit):
            a, b = a + k * cycle.period, min(b + k * cycle.period, t[-1])
            if a < b:
                ax.axvspan(a, b, color="tab:orange", alpha=0.25, lw=0,
                           label="stick" if k == 0 else None)
    ax.axhline(cycle.C[1], color="0.4", ls=":", lw=0.8)
    c = cycle.orbit.system.coordinate if cycle.orbit.system is not None else "x"
    ax.set_xlabel("$t$")
    ax.set_ylabel(rf"$\dot {c}$")
    ax.legend(loc="lower right", fontsize=8)
    return fig


def draw_stick_slip(v0: float = 0.5, delta: float = 0.01, *,
                    ax: Sequence[Axes] | None = None) -> Figure:
    """Stick-slip oscillator on a belt of speed ``v0``: portrait with cycle, and velocity.

    Raises ValueError (a :class:`~oscillators.analysis.cycles.NoCycleError`) when the slip
    from the detachment point never sticks again (no stick-slip cycle).

    Parameters
    ----------
    v0 : float
        Speed of the belt.
    delta : float
        Damping ratio.
    ax : pair of Axes, optional
        Draw into these (portrait, velocity) instead of a new figure.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> mine, pair = plt.subplots(2, 1)
    >>> draw_stick_slip(0.5, 0.01, ax=pair) is mine
    True
    >>> pair[0].get_title().startswith("$v_0 = 0.5$") and "period" in pair[0].get_title()
    True
    >>> plt.close("all")
    """
    system = stick_slip(v0, delta)
    cycle = stick_slip_cycle(system)
    own = ax is None
    _, (left, right) = panels(ax, 2, figsize=(11, 4.2), width_ratios=(1, 1.3))
    lo = min(-2.0, 1.1 * float(np.min(cycle.orbit.x)))
    hi = max(2.0, 1.1 * float(np.max(cycle.orbit.x)))
    vlo = min(-1.5, 1.1 * float(np.min(cycle.orbit.v)))
    draw_belt_portrait(system, cycle, left, xlim=(lo, hi), vlim=(vlo, max(1.5, 2 * v0)))
    left.set_title(rf"$v_0 = {v0:g}$, $\delta = {delta:g}$: period {cycle.period:.4f}",
                   fontsize=10)
    draw_stick_slip_velocity(cycle, right)
    right.set_title(f"stick {cycle.stick_time:.3f}, slip {cycle.slip_time:.3f}", fontsize=10)
    return finish([left, right], own)
