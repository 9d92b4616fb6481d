"""The damped pendulum in the plane and on the cylinder (textbook Fig. 5.8).

:func:`draw_damped_pendulum` draws the phase portrait of ``phi'' + 2 delta phi' + sin phi = 0``
with the separatrices of its saddles (left) and the same kind of curves on the cylinder
(right), for a damping ratio ``delta`` (the explorer's figure).

Every ``draw_*`` function returns the matplotlib :class:`~matplotlib.figure.Figure`
(it never calls ``plt.show``); pass ``ax`` to draw into existing axes. In a notebook,
assign the result (``fig = osc.figures.draw_...(...)``) so that it is not shown twice.

Examples
--------
>>> import matplotlib
>>> matplotlib.use("Agg")
>>> fig = draw_damped_pendulum(0.2, n_starts=2, t_end=8.0)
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

from oscillators.analysis.manifolds import separatrices
from oscillators.core import validate as val
from oscillators.figures._axes import finish, panels
from oscillators.figures.cylinder import draw_cylinder_portrait
from oscillators.figures.portraits import draw_phase_portrait
from oscillators.models.damped import damped_pendulum

__all__ = ["draw_damped_pendulum"]

Array = np.ndarray


# -- the damped pendulum (Fig. 5.8) -------------------------------------------------------------
def _edge_starts(xlim: tuple[float, float], vmax: float, n: int) -> Array:
    phi = np.linspace(xlim[0] + 0.1, xlim[1] - 0.1, n)
    return np.r_[np.c_[phi, np.full(n, 0.97 * vmax)], np.c_[phi, np.full(n, -0.97 * vmax)]]


def draw_damped_pendulum(
    delta: float = 0.1,
    *,
    xlim: Sequence[float] = (-7.0, 7.0),
    vmax: float = 3.2,
    n_starts: int = 8,
    t_end: float = 40.0,
    density: float = 0.6,
    ax: Sequence[Axes] | None = None,
) -> Figure:
    """Phase portrait of ``phi'' + 2 delta phi' + sin phi = 0`` on the plane and the cylinder.

    Left: streamlines of the vector field ``(omega, -sin phi - 2 delta omega)``, phase
    curves from the upper and lower edges, and (red) the separatrices of the saddles
    ``(pi + 2 pi n, 0)`` in view. Right: the same kind of curves wrapped onto the cylinder
    ``phi in [-pi, pi)`` (the seam is the line ``phi = +-pi``). Textbook Fig. 5.8.

    Parameters
    ----------
    delta : float
        Lehr's damping ratio, >= 0.
    xlim : pair
        Range of ``phi`` on the plane.
    vmax : float
        Range ``[-vmax, vmax]`` of ``phi'``, > 0.
    n_starts : int
        Starting points on each edge (>= 1).
    t_end : float
        Integration time, > 0.
    density : float
        Density of the streamlines of the vector field, > 0.
    ax : pair of Axes, optional
        Draw into these (plane, cylinder) instead of a new figure.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> fig = draw_damped_pendulum(0.3, n_starts=2, t_end=10.0)
    >>> [float(b) for b in fig.axes[1].get_xlim()]
    [-3.141592653589793, 3.141592653589793]
    >>> import matplotlib.pyplot as plt
    >>> mine, pair = plt.subplots(2, 1)
    >>> draw_damped_pendulum(0.3, n_starts=1, t_end=5.0, density=0.2, ax=pair) is mine
    True
    >>> plt.close("all")
    """
    system = damped_pendulum(delta)
    lo, hi = (val.finite("xlim", b) for b in xlim)
    if not hi > lo:
        raise ValueError(f"xlim must be increasing, got {xlim!r}")
    vmax = val.positive("vmax", vmax)
    n_starts = val.integer("n_starts", n_starts, 1)
    t_end = val.positive("t_end", t_end)
    own = ax is None
    _, (plane, cyl) = panels(ax, 2, figsize=(11, 4.2), width_ratios=(1.6, 1))
    vlim = (-vmax, vmax)
    draw_phase_portrait(system, plane, xlim=(lo, hi), vlim=vlim, t_end=t_end, density=density,
                   starts=_edge_starts((lo, hi), vmax, n_starts), color="tab:blue",
                   linewidth=0.9, title=rf"plane, $\delta = {delta:g}$")
    if delta > 0:
        k0, k1 = int(np.ceil((lo - np.pi) / (2 * np.pi))), int(np.floor((hi - np.pi) / (2 * np.pi)))
        for k in range(k0, k1 + 1):
            separatrices(system, np.pi + 2 * np.pi * k, t_end=t_end,
                         bounds=((lo, hi), vlim)).draw(plane, linewidth=1.1)
    plane.set_ylabel(r"$\varphi'$")
    cyl_starts = _edge_starts((-np.pi, np.pi), vmax, max(2, n_starts // 2))
    draw_cylinder_portrait(system, cyl_starts, t_end, vlim=vlim, ax=cyl, linewidth=0.9)
    cyl.set_ylabel(r"$\varphi'$")
    cyl.set_title(r"cylinder, $\varphi \in [-\pi, \pi)$", fontsize="medium")
    return finish([plane, cyl], own)
