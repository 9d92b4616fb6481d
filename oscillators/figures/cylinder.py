"""Phase portraits of an angle system on the cylinder ``phi in [-pi, pi)``.

:func:`draw_cylinder_portrait` wraps the trajectories of a system whose coordinate is an
angle (the pendulum) onto the strip ``[-pi, pi) x R``, breaking them where they cross the
seam, or onto a 3-D cylinder surface (textbook Fig. 5.8, right).

Every ``draw_*`` function returns the matplotlib :class:`~matplotlib.figure.Figure`
(it never calls ``plt.show``); pass ``ax`` to draw into existing axes. In a notebook,
assign the result (``fig = osc.figures.draw_...(...)``) so that it is not shown twice.

Examples
--------
>>> import matplotlib
>>> matplotlib.use("Agg")
>>> import oscillators as osc
>>> fig = draw_cylinder_portrait(osc.pendulum(), [(0.0, 2.5)], 10.0)
>>> fig.axes[0].get_xticklabels()[0].get_text()
'$-\\\\pi$'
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
from oscillators.core.system import System
from oscillators.figures._axes import axes
from oscillators.figures._pieces import fixed_point_markers, limits, simulate_starts

__all__ = ["draw_cylinder_portrait"]

Array = np.ndarray


def _wrap(phi: Array, v: Array) -> tuple[Array, Array]:
    """Wrap ``phi`` to [-pi, pi), with NaN breaks where the curve jumps across the seam."""
    w = (phi + np.pi) % (2 * np.pi) - np.pi
    jumps = np.nonzero(np.abs(np.diff(w)) > np.pi)[0] + 1
    return np.insert(w, jumps, np.nan), np.insert(v, jumps, np.nan)


def draw_cylinder_portrait(
    system: System,
    starts: Any,
    t_end: float = 20.0,
    *,
    vlim: Sequence[float] = (-3.0, 3.0),
    three_d: bool = False,
    ax: Axes | None = None,
    **line_kw: Any,
) -> Figure:
    """Trajectories of an angle system wrapped onto the cylinder ``phi in [-pi, pi)``.

    Parameters
    ----------
    system : System
        An oscillator whose coordinate is an angle (``system.angle``), e.g. the pendulum.
    starts : array of shape (n, 2)
        Initial states ``(phi0, phi'0)``.
    t_end : float
        Integration time, > 0.
    vlim : pair
        Range of the angular velocity.
    three_d : bool
        Draw on a 3-D cylinder surface ``(cos phi, sin phi, phi')`` instead of the strip.
    ax : Axes, optional
        Draw into this axes (a 3-D axes, ``projection="3d"``, when ``three_d``).
    **line_kw
        Passed to ``plot``.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import oscillators as osc
    >>> fig = draw_cylinder_portrait(osc.damped_pendulum(0.1), [(0.0, 2.5), (0.0, -2.5)], 30.0)
    >>> [float(b) for b in fig.axes[0].get_xlim()]
    [-3.141592653589793, 3.141592653589793]
    >>> fig3 = draw_cylinder_portrait(osc.pendulum(), [(0.0, 2.5)], 10.0, three_d=True)
    >>> fig3.axes[0].name
    '3d'
    >>> import matplotlib.pyplot as plt
    >>> plt.close("all")
    """
    val.system("system", system)
    if not system.angle:
        raise ValueError(f"system must have an angle coordinate (system.angle), got {system!r}")
    vlim = limits("vlim", vlim)
    tr = simulate_starts(system, starts, val.positive("t_end", t_end), 4001)
    curves = [_wrap(p, v) for p, v in zip(tr.x, tr.v, strict=True)]
    style = {"color": "tab:blue", "linewidth": 1.0, **line_kw}
    if three_d:
        return _cylinder_3d(curves, vlim, ax, style)
    fig, ax = axes(ax)
    for p, v in curves:
        ax.plot(p, v, **style)
    fixed_point_markers(ax, system, (-np.pi, np.pi - 1e-9), vlim)
    ax.set_xlim(-np.pi, np.pi)
    ax.set_ylim(*vlim)
    ax.set_xticks(
        [-np.pi, -np.pi / 2, 0, np.pi / 2, np.pi],
        [r"$-\pi$", r"$-\pi/2$", "0", r"$\pi/2$", r"$\pi$"],
    )
    ax.set_xlabel(f"${system.coordinate}$")
    ax.set_ylabel(rf"$\dot{{{system.coordinate}}}$")
    return fig


def _cylinder_3d(curves: list, vlim: tuple, ax: Axes | None, style: dict) -> Figure:
    fig, ax = axes(ax, projection="3d", figsize=(6.0, 6.0))
    phi, w = np.meshgrid(np.linspace(-np.pi, np.pi, 61), np.linspace(*vlim, 11))
    ax.plot_surface(np.cos(phi), np.sin(phi), w, color="0.9", alpha=0.3, linewidth=0)
    for p, v in curves:
        ax.plot(np.cos(p), np.sin(p), v, **style)
    ax.set_zlabel("angular velocity")
    return fig
