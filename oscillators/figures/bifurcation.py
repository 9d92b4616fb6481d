"""Equilibrium branches of a one-parameter family over the parameter.

:func:`draw_equilibria` draws an :class:`~oscillators.analysis.bifurcation.EquilibriumScan`:
stable branches solid, unstable ones dashed (textbook Fig. 5.24).

Every ``draw_*`` function returns the matplotlib :class:`~matplotlib.figure.Figure`
(it never calls ``plt.show``); pass ``ax`` to draw into existing axes. In a notebook,
assign the result (``fig = osc.figures.draw_...(...)``) so that it is not shown twice.

Examples
--------
>>> import matplotlib
>>> matplotlib.use("Agg")
>>> import oscillators as osc
>>> scan = osc.analysis.scan_equilibria(osc.rotating_hoop, [0.5, 1.5, 2.0], (-3.0, 3.0))
>>> len(draw_equilibria(scan).axes)
1
>>> import matplotlib.pyplot as plt
>>> plt.close("all")
"""

from __future__ import annotations

from matplotlib.axes import Axes
from matplotlib.figure import Figure

from oscillators.analysis.bifurcation import EquilibriumScan
from oscillators.figures._axes import axes

__all__ = ["draw_equilibria"]


def draw_equilibria(
    scan: EquilibriumScan,
    ax: Axes | None = None,
    *,
    max_jump: float | None = None,
    title: str | None = None,
) -> Figure:
    """Bifurcation diagram: fixed-point positions against the parameter.

    Stable branches are solid, unstable ones dashed; isolated points (e.g. a degenerate
    point exactly at the critical parameter) are drawn as markers.

    Parameters
    ----------
    scan : EquilibriumScan
        From :func:`oscillators.analysis.scan_equilibria`.
    ax : Axes, optional
        Draw into this axes instead of a new figure.
    max_jump : float, optional
        The largest step in ``x`` along a branch (default a tenth of the scanned range),
        as in :meth:`~oscillators.analysis.bifurcation.EquilibriumScan.branches`.
    title : str, optional
        Axes title.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import numpy as np
    >>> import oscillators as osc
    >>> s = osc.analysis.scan_equilibria(osc.rotating_hoop, np.linspace(0, 2, 21), (-3.5, 3.5))
    >>> fig = draw_equilibria(s)
    >>> len(fig.axes[0].lines) >= 5
    True
    >>> import matplotlib.pyplot as plt
    >>> plt.close("all")
    """
    if not isinstance(scan, EquilibriumScan):
        raise ValueError(f"scan must be an EquilibriumScan, got {type(scan).__name__}")
    fig, ax = axes(ax, figsize=(6.0, 3.6))
    labelled: set[bool] = set()
    for br in scan.branches(max_jump):
        style = {"color": "tab:blue", "ls": "-"} if br.stable else {"color": "tab:red", "ls": "--"}
        label = None
        if br.stable not in labelled:
            label = "stable" if br.stable else "unstable"
            labelled.add(br.stable)
        if len(br.parameter) == 1:
            ax.plot(br.parameter, br.x, "o", color="k", ms=4, zorder=4)
        else:
            ax.plot(br.parameter, br.x, lw=1.6, label=label, **style)
    ax.set_xlabel(f"${scan.name}$")
    ax.set_ylabel("position of the equilibrium")
    ax.legend(loc="best", fontsize="small")
    if title:
        ax.set_title(title, fontsize="medium")
    ax.set_xlim(scan.parameter[0], scan.parameter[-1])
    pad = 0.05 * (scan.region[1] - scan.region[0])
    ax.set_ylim(scan.region[0] - pad, scan.region[1] + pad)
    return fig
