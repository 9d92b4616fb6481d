"""Figures and explorers for self-excited oscillators (textbook Section 5.3).

Pure drawing functions return a matplotlib figure (they never call ``plt.show``); the two
explorers are thin ipywidgets wrappers that redraw when a slider moves:

* :func:`draw_van_der_pol` / :func:`van_der_pol_explorer` -- a phase curve of van der
  Pol's equation, its limit cycle and ``x(t)``, for any ``mu`` (textbook Figs. 5.17-5.19);
* :func:`draw_stick_slip` / :func:`stick_slip_explorer` -- the stick-slip cycle on a belt
  of speed ``v0`` and its velocity with the stick phases (textbook Figs. 5.20-5.21);
* :func:`draw_trapping_region`, :func:`draw_belt_portrait`, :func:`draw_stick_slip_velocity`
  -- the building blocks, also used on their own for the textbook figures.

Examples
--------
>>> import matplotlib
>>> matplotlib.use("Agg")
>>> fig = draw_van_der_pol(1.0, t_end=20.0)
>>> [ax.get_xlabel() for ax in fig.axes]
['$x$', '$t$']
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from . import _validate as val
from ._explorer import explorer
from .cycles import limit_cycle
from .models import van_der_pol
from .nonsmooth import BeltFriction, StickSlipCycle, stick_slip, stick_slip_cycle
from .self_excited import TrappingRegion, stick_intervals
from .simulate import simulate

__all__ = [
    "draw_belt_portrait",
    "draw_stick_slip",
    "draw_stick_slip_velocity",
    "draw_trapping_region",
    "draw_van_der_pol",
    "stick_slip_explorer",
    "van_der_pol_explorer",
]

Array = np.ndarray
_CYCLE = {"color": "tab:red", "lw": 2.6}


def _axes(ax: Axes | None, figsize: tuple[float, float]) -> tuple[Figure, Axes]:
    if ax is None:
        fig, ax = plt.subplots(figsize=figsize)
        return fig, ax
    return ax.figure, ax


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
    """
    if not isinstance(region, TrappingRegion):
        raise ValueError(f"region must be a TrappingRegion, got {type(region).__name__}")
    fig, ax = _axes(ax, (5.2, 5.0))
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
    mu: float, *, start: Sequence[float] = (4.0, 0.0), t_end: float | None = None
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
    """
    mu = val.positive("mu", mu)
    lc = limit_cycle(van_der_pol(mu))
    t_end = 30.0 + 3 * lc.period if t_end is None else val.positive("t_end", t_end)
    tr = simulate(van_der_pol(mu), tuple(start), t_end, n_points=3001)
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4), width_ratios=(1, 1.5))
    left.plot(tr.x, tr.v, color="k", lw=0.8, label=f"from {tuple(map(float, start))}")
    left.plot(lc.orbit.x, lc.orbit.v, label=f"limit cycle, amplitude {lc.amplitude:.4f}",
              **_CYCLE)
    left.set_xlabel("$x$")
    left.set_ylabel(r"$\dot x$")
    left.legend(loc="lower left", fontsize=8)
    left.set_title(rf"$\mu = {mu:g}$, period $T = {lc.period:.4f}$", fontsize=10)
    right.plot(tr.t, tr.x, color="k", lw=1.0)
    for s in (1, -1):
        right.axhline(s * lc.amplitude, color="tab:red", ls="--", lw=0.8)
    right.set_xlabel("$t$")
    right.set_ylabel("$x$")
    fig.tight_layout()
    return fig


def van_der_pol_explorer(mu: float = 1.0, x0: float = 4.0) -> Any:
    """Sliders for ``mu`` (log scale) and the start ``x0``; redraws :func:`draw_van_der_pol`.

    Returns the widget box; its ``children[-1]`` is the output area.
    """
    import ipywidgets as w

    controls = [w.FloatLogSlider(value=mu, base=10, min=-2, max=1.5, step=0.05, description="μ"),
                w.FloatSlider(value=x0, min=0.1, max=5.0, step=0.1, description="x(0)")]
    return explorer(lambda m, x: draw_van_der_pol(m, start=(x, 0.0)), controls)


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
    """
    if not isinstance(system, BeltFriction):
        raise ValueError("system must come from stick_slip() or froude_pendulum()")
    t_end = val.positive("t_end", t_end)
    fig, ax = _axes(ax, (6.4, 5.0))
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
        ax.plot(cycle.orbit.x, cycle.orbit.v, **_CYCLE, zorder=4, label="limit cycle")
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
    """The velocity on the stick-slip cycle against time, stick phases shaded (Fig. 5.21)."""
    if not isinstance(cycle, StickSlipCycle):
        raise ValueError(f"cycle must be a StickSlipCycle, got {type(cycle).__name__}")
    periods = val.positive("periods", periods)
    fig, ax = _axes(ax, (7.5, 3.0))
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


def draw_stick_slip(v0: float = 0.5, delta: float = 0.01) -> Figure:
    """Stick-slip oscillator on a belt of speed ``v0``: portrait with cycle, and velocity.

    Raises ValueError (a :class:`~oscillators.cycles.NoCycleError`) when the slip from the
    detachment point never sticks again (no stick-slip cycle).
    """
    system = stick_slip(v0, delta)
    cycle = stick_slip_cycle(system)
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2), width_ratios=(1, 1.3))
    lo = min(-2.0, 1.1 * float(np.min(cycle.orbit.x)))
    hi = max(2.0, 1.1 * float(np.max(cycle.orbit.x)))
    vlo = min(-1.5, 1.1 * float(np.min(cycle.orbit.v)))
    draw_belt_portrait(system, cycle, left, xlim=(lo, hi), vlim=(vlo, max(1.5, 2 * v0)))
    left.set_title(rf"$v_0 = {v0:g}$, $\delta = {delta:g}$: period {cycle.period:.4f}",
                   fontsize=10)
    draw_stick_slip_velocity(cycle, right)
    right.set_title(f"stick {cycle.stick_time:.3f}, slip {cycle.slip_time:.3f}", fontsize=10)
    fig.tight_layout()
    return fig


def stick_slip_explorer(v0: float = 0.5, delta: float = 0.01) -> Any:
    """Sliders for the belt speed ``v0`` and the damping ``delta``; redraws
    :func:`draw_stick_slip`. Returns the widget box; ``children[-1]`` is the output."""
    import ipywidgets as w

    controls = [w.FloatSlider(value=v0, min=0.05, max=1.5, step=0.05, description="v0"),
                w.FloatSlider(value=delta, min=0.0, max=0.2, step=0.005, description="δ",
                              readout_format=".3f")]
    # NoCycleError is a ValueError
    return explorer(draw_stick_slip, controls, failure="no stick-slip cycle")
