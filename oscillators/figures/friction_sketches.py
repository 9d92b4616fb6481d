"""Schematic drawings of the friction models, made of the primitives of the sketches.

A mass on a rough floor (textbook Fig. 5.5), the stick-slip oscillator on a belt
(Fig. 5.12) and Froude's pendulum, whose sleeve rubs on a turning shaft (Fig. 5.15). Each
``draw_*`` function returns its figure; pass ``ax`` to draw into existing axes (their
aspect is set equal and their frame turned off). The primitives (:func:`spring`,
:func:`ground`, :func:`block`) are in :mod:`oscillators.figures.sketches`.

Examples
--------
>>> import matplotlib
>>> matplotlib.use("Agg")
>>> fig = draw_froude_pendulum()
>>> fig.axes[0].axison
False
>>> import matplotlib.pyplot as plt
>>> plt.close("all")
"""

from __future__ import annotations

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import Circle, FancyArrowPatch

from oscillators.core import validate as val
from oscillators.figures.sketches import LINE_WIDTH, arrow, block, canvas, ground, spring

__all__ = ["draw_dry_friction", "draw_froude_pendulum", "draw_stick_slip_belt"]


def draw_dry_friction(*, ax: Axes | None = None) -> Figure:
    """Textbook Fig. 5.5: a mass on a rough floor, held by a linear spring.

    Parameters
    ----------
    ax : Axes, optional
        Draw into this axes instead of a new figure.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots()
    >>> draw_dry_friction(ax=ax) is fig
    True
    >>> sorted(t.get_text() for t in ax.texts)
    ['$f_r$', '$k$', '$m$', '$x$']
    >>> plt.close("all")
    """
    fig, ax = canvas(ax)
    ground(ax, 0.0, 0.0, 1.0, side="left")
    ground(ax, 0.0, 4.2, 0.0)
    for xs in np.arange(0.1, 4.2, 0.09):  # rough surface
        ax.plot([xs, xs + 0.045, xs + 0.09], [0, 0.03, 0], color="k", lw=0.6)
    spring(ax, (0.0, 0.5), (2.2, 0.5), coils=6)
    ax.text(1.1, 0.78, "$k$", ha="center", fontsize=12)
    block(ax, 2.2, 0.03, 0.9, 0.9)
    arrow(ax, (2.65, 1.15), (3.6, 1.15), "$x$", va="bottom")
    arrow(ax, (2.5, -0.12), (1.8, -0.12), "$f_r$", va="top", ha="right")
    ax.set_xlim(-0.3, 4.3)
    ax.set_ylim(-0.45, 1.45)
    return fig


def draw_stick_slip_belt(*, ax: Axes | None = None) -> Figure:
    """Textbook Fig. 5.12: a mass on a spring, resting on a belt that moves with ``v0``.

    Parameters
    ----------
    ax : Axes, optional
        Draw into this axes instead of a new figure.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> fig = draw_stick_slip_belt()
    >>> [float(v) for v in fig.get_size_inches()]
    [5.4, 2.6]
    >>> "$v_0$" in [t.get_text() for t in fig.axes[0].texts]
    True
    >>> import matplotlib.pyplot as plt
    >>> plt.close("all")
    """
    fig, ax = canvas(ax, 5.4, 2.6)
    ground(ax, 0.0, 0.0, 1.2, side="left")
    spring(ax, (0.0, 0.7), (2.2, 0.7), coils=6)
    ax.text(1.1, 0.98, "$k$", ha="center", fontsize=12)
    block(ax, 2.2, 0.25, 0.9, 0.9)
    r = 0.22
    for cx in (0.8, 4.4):
        ax.add_patch(Circle((cx, 0.0), r, fc="white", ec="k", lw=LINE_WIDTH))
        ax.add_patch(Circle((cx, 0.0), 0.03, fc="k"))
    ax.plot([0.8, 4.4], [r, r], color="k", lw=LINE_WIDTH)
    ax.plot([0.8, 4.4], [-r, -r], color="k", lw=LINE_WIDTH)
    arrow(ax, (3.3, 0.05), (4.1, 0.05), "$v_0$", va="center", ha="left")
    arrow(ax, (2.65, 1.35), (3.6, 1.35), "$x$", va="bottom")
    ax.set_xlim(-0.3, 4.9)
    ax.set_ylim(-0.5, 1.7)
    return fig


def draw_froude_pendulum(angle: float = 0.35, *, ax: Axes | None = None) -> Figure:
    """Textbook Fig. 5.15: a pendulum whose sleeve rubs on a shaft turning at ``v0``.

    Parameters
    ----------
    angle : float
        The deflection of the pendulum from the vertical, in ``[-1.2, 1.2]``.
    ax : Axes, optional
        Draw into this axes instead of a new figure.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> fig = draw_froude_pendulum(0.0)
    >>> rod = fig.axes[0].lines[0]                       # hangs straight down, length 2
    >>> [float(v) for v in rod.get_xdata()], [float(v) for v in rod.get_ydata()]
    ([0.0, 0.0], [0.0, -2.0])
    >>> import matplotlib.pyplot as plt
    >>> plt.close("all")
    """
    phi = val.in_range("angle", angle, -1.2, 1.2)
    fig, ax = canvas(ax, 3.2, 3.6)
    ax.add_patch(Circle((0, 0), 0.32, fc="0.85", ec="k", lw=LINE_WIDTH))  # sleeve
    ax.add_patch(Circle((0, 0), 0.2, fc="white", ec="k", lw=LINE_WIDTH))  # shaft
    ax.add_patch(FancyArrowPatch((0.12, 0.16), (-0.12, 0.16), connectionstyle="arc3,rad=0.6",
                                 arrowstyle="-|>", mutation_scale=9, lw=1.0))
    ax.text(0.0, 0.42, "$v_0$", ha="center", fontsize=12)
    tip = np.array([np.sin(phi), -np.cos(phi)]) * 2.0
    ax.plot([0, tip[0]], [0, tip[1]], color="k", lw=3)
    ax.add_patch(Circle(tuple(tip), 0.22, fc="0.6", ec="k", lw=LINE_WIDTH))
    ax.plot([0, 0], [0, -2.3], color="k", lw=0.8, ls="--")
    ax.text(0.25 * np.sin(phi / 2) + 0.05, -0.9, r"$\varphi$", fontsize=12)
    ax.text(0.05, 0.02, "$O$", fontsize=10)
    sx, sy = tip * 0.6
    ax.add_patch(Circle((sx, sy), 0.04, fc="k"))
    ax.text(sx + 0.1, sy, "$S$", fontsize=11)
    ax.set_xlim(-1.2, 1.6)
    ax.set_ylim(-2.6, 0.7)
    return fig
