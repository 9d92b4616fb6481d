"""The Coulomb oscillator: energy construction, half circles, and both together.

* :func:`draw_coulomb_energy` -- the energy construction of the turning points (Fig. 5.9);
* :func:`draw_coulomb_phase` -- the half circles about ``-/+ c0`` (Fig. 5.10);
* :func:`draw_coulomb` -- both, for a friction level and a release point (the explorer's
  figure).

Every ``draw_*`` function returns the matplotlib :class:`~matplotlib.figure.Figure`
(it never calls ``plt.show``); pass ``ax`` to draw into existing axes. In a notebook,
assign the result (``fig = osc.figures.draw_...(...)``) so that it is not shown twice.

Examples
--------
>>> import matplotlib
>>> matplotlib.use("Agg")
>>> fig = draw_coulomb(0.5, -3.3)
>>> [ax.get_xlabel() for ax in fig.axes]
['$x$', '$x$']
>>> import matplotlib.pyplot as plt
>>> plt.close("all")
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from oscillators.core import validate as val
from oscillators.figures._axes import axes, finish, panels
from oscillators.models.friction.coulomb import CoulombSequence, coulomb, coulomb_turning_points

__all__ = ["draw_coulomb", "draw_coulomb_energy", "draw_coulomb_phase"]

Array = np.ndarray


def label_turning_points(ax: Axes, x: Array, energies: Array, n_max: int = 6) -> None:
    """Dots at the turning points ``(x_i, E_i)``, labelled on the outer side."""
    ax.plot(x, energies, "ko", ms=4, zorder=5)
    for i, (xi, ei) in enumerate(zip(x, energies, strict=True)):
        ax.vlines(xi, 0, ei, colors="0.6", lw=0.7, linestyles=":")
        if i < n_max:
            right = xi > 0
            ax.annotate(f"$x_{i}$", (xi, ei), xytext=(7 if right else -7, -2),
                        textcoords="offset points", ha="left" if right else "right",
                        va="top", fontsize=9)


# -- Coulomb friction: energy construction and half circles (Figs. 5.9, 5.10) ------------------
def _require_coulomb(seq: Any) -> CoulombSequence:
    if not isinstance(seq, CoulombSequence):
        raise ValueError(f"seq must come from coulomb_turning_points(), got {type(seq).__name__}")
    if seq.half_vibrations < 1:
        raise ValueError("seq must contain at least one swing (release outside the sticky zone)")
    return seq


def draw_coulomb_energy(seq: CoulombSequence, *, ax: Axes | None = None) -> Figure:
    """Potential energy and total energy of the Coulomb oscillator (textbook Fig. 5.9).

    The parabola ``k x^2 / 2`` and, for every swing ``i``, the straight line
    ``E_i - f0 |x - x_i|`` (slope ``-f0`` to the right, ``+f0`` to the left, textbook Eq.
    (5.19)); each line meets the parabola again at the next turning point. The sticky
    zone ``|x| <= f0/k`` is shaded.

    Parameters
    ----------
    seq : CoulombSequence
        From :func:`oscillators.coulomb_turning_points`, with at least one swing.
    ax : Axes, optional
        Draw into this axes.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from oscillators.models.friction import coulomb_turning_points
    >>> fig = draw_coulomb_energy(coulomb_turning_points(-3.3, 0.5))
    >>> len(fig.axes[0].lines)       # parabola, 3 energy lines, turning points
    5
    >>> import matplotlib.pyplot as plt
    >>> plt.close("all")
    """
    seq = _require_coulomb(seq)
    fig, ax = axes(ax, figsize=(6.5, 3.6))
    x = seq.turning_points
    a = float(np.max(np.abs(x))) * 1.08
    xs = np.linspace(-a, a, 301)
    ax.plot(xs, 0.5 * seq.k * xs**2, color="k", lw=1.6, label=r"$U = \frac{1}{2}kx^2$")
    for i in range(seq.half_vibrations):
        seg = np.linspace(x[i], x[i + 1], 50)
        ax.plot(seg, seq.energy_line(i, seg), color="tab:red" if x[i] < 0 else "tab:blue",
                lw=1.4, label=(r"$E_i - f_0|x - x_i|$" if i == 0 else None))
    label_turning_points(ax, x, seq.energies)
    ax.axvspan(-seq.c0, seq.c0, color="0.85", zorder=0, label="sticky zone")
    ax.set_xlim(-a, a)
    ax.set_ylim(0, 0.5 * seq.k * a**2 * 1.3)
    ax.set_xlabel("$x$")
    ax.set_ylabel("energy")
    ax.legend(loc="upper center", fontsize=8, ncols=3)
    return fig


def draw_coulomb_phase(seq: CoulombSequence, *, ax: Axes | None = None,
                       trajectory: Any = None) -> Figure:
    """Phase curves of the Coulomb oscillator: half circles about ``-/+ c0`` (Fig. 5.10).

    Upper half plane (moving right): centre ``-c0``; lower half plane: ``+c0``; the sticky
    zone ``[-c0, c0]`` between the two centres is drawn as a thick segment.

    Parameters
    ----------
    seq : CoulombSequence
        From :func:`oscillators.coulomb_turning_points`, with at least one swing.
    ax : Axes, optional
        Draw into this axes.
    trajectory : Trajectory, optional
        A simulated motion ``(x, x'/omega0)`` to overlay as dots.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from oscillators.models.friction import coulomb_turning_points
    >>> fig = draw_coulomb_phase(coulomb_turning_points(2.6, 0.5))
    >>> fig.axes[0].get_aspect()
    1.0
    >>> import matplotlib.pyplot as plt
    >>> plt.close("all")
    """
    seq = _require_coulomb(seq)
    fig, ax = axes(ax, figsize=(6.5, 3.8))
    for i in range(seq.half_vibrations):
        x, y = seq.half_circle(i)
        ax.plot(x, y, color="tab:red" if seq.centres[i] < 0 else "tab:blue", lw=1.6)
    for c, text in ((-seq.c0, "$-c_0$"), (seq.c0, "$+c_0$")):
        ax.annotate(text, (c, 0), xytext=(0, 8 if c < 0 else -9), textcoords="offset points",
                    ha="center", va="center", fontsize=8)
    ax.plot([-seq.c0, seq.c0], [0, 0], color="k", lw=5, solid_capstyle="butt",
            label=r"sticky zone $|x| \leq f_0/k$")
    if trajectory is not None:
        step = max(1, len(trajectory.t) // 150)
        ax.plot(trajectory.x[::step], trajectory.v[::step], ".", color="0.3", ms=2.5,
                label="simulation")
    ax.plot(seq.turning_points, 0 * seq.turning_points, "ko", ms=4)
    ax.axhline(0, color="0.5", lw=0.6)
    ax.set_aspect("equal")
    ax.set_xlabel("$x$")
    ax.set_ylabel(r"$y = \dot x/\omega_0$")
    ax.legend(loc="upper right", fontsize=8)
    return fig


def draw_coulomb(c0: float, x0: float, *, ax: Sequence[Axes] | None = None) -> Figure:
    """Energy construction (left) and half circles with a simulation (right), Coulomb.

    The title gives the number of half vibrations and the rest position (in given axes,
    the left title of the first panel).

    Parameters
    ----------
    c0 : float
        ``f0/k``, > 0.
    x0 : float
        Release point (at rest), outside the sticky zone: ``|x0| > c0``.
    ax : pair of Axes, optional
        Draw into these (energy, phase plane) instead of a new figure.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> fig = draw_coulomb(0.5, -3.3)
    >>> fig.get_suptitle()
    '$f_0/k = 0.5$, $x_0 = -3.3$: 3 half vibrations, rest at $x = 0.3$'
    >>> import matplotlib.pyplot as plt
    >>> mine, pair = plt.subplots(2, 1)
    >>> draw_coulomb(0.5, -3.3, ax=pair) is mine
    True
    >>> plt.close("all")
    """
    c0, x0 = val.positive("c0", c0), val.finite("x0", x0)
    if abs(x0) <= c0:
        raise ValueError(f"x0 must lie outside the sticky zone |x| <= c0 = {c0:g}: the mass "
                         f"released at {x0:g} never moves")
    seq = coulomb_turning_points(x0, c0)
    tr = coulomb(c0).integrate((x0, 0.0), np.pi * (seq.half_vibrations + 0.5), n_points=801)
    own = ax is None
    _, (left, right) = panels(ax, 2, figsize=(11, 4))
    draw_coulomb_energy(seq, ax=left)
    draw_coulomb_phase(seq, ax=right, trajectory=tr)
    return finish([left, right], own,
                  f"$f_0/k = {c0:g}$, $x_0 = {x0:g}$: {seq.half_vibrations} half vibrations, "
                  f"rest at $x = {seq.rest_position:.3g}$", fontsize=10)
