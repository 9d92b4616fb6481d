"""Coulomb's friction law and its dissipation function (textbook Figs. 5.6, 5.7).

Every ``draw_*`` function returns the matplotlib :class:`~matplotlib.figure.Figure`
(it never calls ``plt.show``); pass ``ax`` to draw into existing axes. In a notebook,
assign the result (``fig = osc.figures.draw_...(...)``) so that it is not shown twice.

Examples
--------
>>> import matplotlib
>>> matplotlib.use("Agg")
>>> fig = draw_friction_force(1.0)
>>> len(fig.axes)
1
>>> import matplotlib.pyplot as plt
>>> plt.close("all")
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from oscillators.core import validate as val
from oscillators.figures._axes import axes

__all__ = ["draw_dissipation_function", "draw_friction_force"]


def _centre_axes(ax: Axes) -> None:
    """Axes through the origin, as in a schematic diagram."""
    for side in ("left", "bottom"):
        ax.spines[side].set_position("zero")
    for side in ("right", "top"):
        ax.spines[side].set_visible(False)


# -- Coulomb's friction law (Figs. 5.6, 5.7) ---------------------------------------------------
def draw_friction_force(f0: float = 1.0, *, vmax: float = 2.0, ax: Axes | None = None) -> Figure:
    """Coulomb's friction force against the velocity (textbook Fig. 5.6).

    ``f_r = f0`` for ``v < 0`` and ``-f0`` for ``v > 0``; at ``v = 0`` the force is
    set-valued, any value in ``[-f0, f0]``, drawn as the vertical segment.

    Parameters
    ----------
    f0 : float
        Friction threshold, > 0.
    vmax : float
        Half-range of the velocity axis, > 0.
    ax : Axes, optional
        Draw into this axes.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> fig = draw_friction_force(1.0)
    >>> [tuple(map(float, ln.get_xdata())) for ln in fig.axes[0].lines][2]   # the segment
    (0.0, 0.0)
    >>> import matplotlib.pyplot as plt
    >>> plt.close("all")
    """
    f0, vmax = val.positive("f0", f0), val.positive("vmax", vmax)
    fig, ax = axes(ax, figsize=(4.2, 3.0))
    style = {"color": "k", "lw": 2.2}
    ax.plot([-vmax, 0.0], [f0, f0], **style)
    ax.plot([0.0, vmax], [-f0, -f0], **style)
    ax.plot([0.0, 0.0], [-f0, f0], color="tab:red", lw=2.2, label="set-valued at $v = 0$")
    _centre_axes(ax)
    ax.set_xlim(-vmax, vmax)
    ax.set_ylim(-1.6 * f0, 1.6 * f0)
    ax.set_xticks([])
    ax.set_yticks([-f0, f0], ["$-f_0$", "$f_0$"])
    ax.set_xlabel(r"$\dot x$", loc="right")
    ax.set_ylabel("$f_r$", loc="top", rotation=0)
    ax.legend(loc="upper right", fontsize=8, frameon=False)
    return fig


def draw_dissipation_function(f0: float = 1.0, *, vmax: float = 2.0, ax: Axes | None = None,
                        subgradients: Sequence[float] = (-0.6, 0.0, 0.6)) -> Figure:
    """The dissipation function ``D = f0 |v|`` of Coulomb friction (textbook Fig. 5.7).

    Dashed: supporting lines ``s v`` through the kink with ``|s| <= f0``; their slopes
    make up the sub-differential of ``D`` at ``v = 0``, i.e. the possible friction
    forces ``-s`` at rest.

    Parameters
    ----------
    f0, vmax : float
        Threshold and half-range of the velocity axis, > 0.
    ax : Axes, optional
        Draw into this axes.
    subgradients : sequence of float
        Slopes ``s / f0`` of the dashed supporting lines, each in ``[-1, 1]``.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> fig = draw_dissipation_function(2.0, vmax=1.0)
    >>> float(max(fig.axes[0].lines[0].get_ydata()))
    2.0
    >>> import matplotlib.pyplot as plt
    >>> plt.close("all")
    """
    f0, vmax = val.positive("f0", f0), val.positive("vmax", vmax)
    slopes = [val.in_range("subgradients", s, -1.0, 1.0) for s in subgradients]
    fig, ax = axes(ax, figsize=(4.2, 3.0))
    v = np.linspace(-vmax, vmax, 201)
    ax.plot(v, f0 * np.abs(v), color="k", lw=2.2, label=r"$D = f_0|\dot x|$")
    for s in slopes:
        ax.plot(v, s * f0 * v, "--", color="tab:red", lw=0.9)
    _centre_axes(ax)
    ax.set_xlim(-vmax, vmax)
    ax.set_ylim(-0.5 * f0 * vmax, 1.15 * f0 * vmax)
    ax.set_xticks([])
    ax.set_yticks([])
    ax.set_xlabel(r"$\dot x$", loc="right")
    ax.set_ylabel("$D$", loc="top", rotation=0)
    ax.legend(loc="upper center", fontsize=8, frameon=False)
    return fig
