"""The energy path of an oscillator through a braking zone (Exercise 5.5, Fig. 5.26).

:func:`braking_energy_path` gives the segments of the energy as the motion crosses the
zone (data), :func:`draw_braking_energy` draws them over the potential.

Every ``draw_*`` function returns the matplotlib :class:`~matplotlib.figure.Figure`
(it never calls ``plt.show``); pass ``ax`` to draw into existing axes. In a notebook,
assign the result (``fig = osc.figures.draw_...(...)``) so that it is not shown twice.

Examples
--------
>>> segments = braking_energy_path(3.0, k=1.0, f=0.5, half_width=1.0)
>>> len(segments) > 1
True
"""

from __future__ import annotations

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from oscillators.core import validate as val
from oscillators.figures._axes import axes
from oscillators.figures.coulomb import label_turning_points
from oscillators.models.friction.braking_zone import braking_zone_turning_points

__all__ = ["braking_energy_path", "draw_braking_energy"]

Array = np.ndarray


# -- the braking zone of Exercise 5.5 (Fig. 5.26) -----------------------------------------------
def braking_energy_path(
    x0: float = -3.0, *, k: float = 2.0, f: float = 1.0, half_width: float = 1.0,
    n: int = 200,
) -> list[tuple[Array, Array]]:
    """Total energy along each swing of the braking-zone oscillator (textbook Exercise 5.5).

    On swing ``i`` (from ``x_i`` at rest, energy ``k x_i^2 / 2``) the total energy is
    ``E_i - f * |[x_i, x] ∩ [-w, w]|``: constant outside the zone, falling by ``f`` per
    unit of path inside it.

    Parameters
    ----------
    x0, k, f, half_width : float
        As in :func:`oscillators.braking_zone_turning_points`.
    n : int
        Points per swing (>= 2).

    Returns
    -------
    list of (x, E)
        One pair of arrays per swing; ``x`` runs from ``x_i`` to ``x_{i+1}`` and includes the
        edges of the zone, where the path has its corners (so it is exact between samples).

    Examples
    --------
    >>> path = braking_energy_path(-3.0)
    >>> [round(float(e[-1]), 9) for _, e in path]
    [7.0, 5.0, 3.0, 1.0, 0.0]
    """
    n = val.integer("n", n, 2)
    seq = braking_zone_turning_points(x0, k=k, f=f, half_width=half_width)
    w = half_width
    out = []
    for xi, xn in zip(seq.turning_points[:-1], seq.turning_points[1:], strict=True):
        x = np.linspace(xi, xn, n)
        corners = [c for c in (-w, w) if min(xi, xn) < c < max(xi, xn)]
        x = np.unique(np.r_[x, corners])                  # the corners exactly (sorted)
        x = x if xn > xi else x[::-1]
        lo, hi = np.minimum(xi, x), np.maximum(xi, x)
        braked = np.clip(np.minimum(hi, w) - np.maximum(lo, -w), 0.0, None)
        out.append((x, 0.5 * k * xi**2 - f * braked))
    return out


def draw_braking_energy(
    x0: float = -3.0, *, k: float = 2.0, f: float = 1.0, half_width: float = 1.0,
    ax: Axes | None = None, units: tuple[str, str] = ("cm", "N cm"),
) -> Figure:
    """Energy change and turning points of the braking-zone oscillator (textbook Fig. 5.26).

    The parabola ``k x^2 / 2``, the total energy along every swing (flat outside the
    braking zone, slope ``-/+ f`` inside), the turning points, the braking zone
    ``|x| <= w`` (light) and the sticky zone ``|x| <= min(f/k, w)`` (dark).

    Parameters
    ----------
    x0, k, f, half_width : float
        As in :func:`oscillators.braking_zone_turning_points`.
    ax : Axes, optional
        Draw into this axes.
    units : (str, str)
        Units of length and energy for the axis labels.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> fig = draw_braking_energy()
    >>> len(fig.axes[0].lines)       # parabola, 5 swings, turning points
    7
    >>> import matplotlib.pyplot as plt
    >>> plt.close("all")
    """
    path = braking_energy_path(x0, k=k, f=f, half_width=half_width)
    seq = braking_zone_turning_points(x0, k=k, f=f, half_width=half_width)
    fig, ax = axes(ax, figsize=(6.5, 3.8))
    x = seq.turning_points
    a = max(float(np.max(np.abs(x))), half_width) * 1.08
    xs = np.linspace(-a, a, 301)
    ax.plot(xs, 0.5 * k * xs**2, color="k", lw=1.6, label=r"$\frac{1}{2}kx^2$")
    for i, (px, pe) in enumerate(path):
        ax.plot(px, pe, color="tab:red" if x[i] < x[i + 1] else "tab:blue", lw=1.4,
                label=("total energy" if i == 0 else None))
    label_turning_points(ax, x, seq.energies)
    ax.axvspan(-half_width, half_width, color="0.92", zorder=0, label="braking zone")
    c = min(f / k, half_width)
    ax.axvspan(-c, c, color="0.78", zorder=0, label="sticky zone")
    ax.set_xlim(-a, a)
    ax.set_ylim(0, 0.5 * k * a**2 * 1.3)
    ax.set_xlabel(f"$x$ [{units[0]}]")
    ax.set_ylabel(f"energy [{units[1]}]")
    ax.legend(loc="upper center", fontsize=8, ncols=2)
    return fig
