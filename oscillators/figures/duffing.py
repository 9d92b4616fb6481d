"""The exact Duffing oscillation against its Lindstedt-Poincare approximation.

:func:`draw_duffing_comparison` draws both solutions and their difference, whose growth
shows the drift of the approximate frequency (the explorer's figure).

Every ``draw_*`` function returns the matplotlib :class:`~matplotlib.figure.Figure`
(it never calls ``plt.show``); pass ``ax`` to draw into existing axes. In a notebook,
assign the result (``fig = osc.figures.draw_...(...)``) so that it is not shown twice.

Examples
--------
>>> import matplotlib
>>> matplotlib.use("Agg")
>>> fig = draw_duffing_comparison(0.5, 1.0, order=1, t_end=30.0)
>>> [ax.get_ylabel() for ax in fig.axes]
['$x$', 'error']
>>> import matplotlib.pyplot as plt
>>> plt.close("all")
"""

from __future__ import annotations

from collections.abc import Sequence

from matplotlib.axes import Axes
from matplotlib.figure import Figure

from oscillators.asymptotics.accuracy import duffing_error_growth
from oscillators.figures._axes import finish, panels

__all__ = ["draw_duffing_comparison"]


def draw_duffing_comparison(eps: float, a: float, *, order: int = 1, t_end: float = 60.0,
                            ax: Sequence[Axes] | None = None) -> Figure:
    """Exact Duffing solution against its Lindstedt–Poincaré approximation, and the error.

    The upper panel shows both solutions; the lower one their difference with its running
    maximum and the drift time ``1/|Δω|`` marked.

    Parameters
    ----------
    eps, a : float
        The nonlinearity of ``x'' + x + eps x^3 = 0`` and the amplitude, as for
        :func:`~oscillators.asymptotics.accuracy.duffing_error_growth`.
    order : int
        Order of the Lindstedt–Poincaré approximation.
    t_end : float
        Length of the comparison, > 0.
    ax : pair of Axes, optional
        Draw into these (solutions, error) instead of a new figure.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> mine, pair = plt.subplots(1, 2)
    >>> draw_duffing_comparison(0.5, 1.0, t_end=20.0, ax=pair) is mine
    True
    >>> pair[1].get_ylabel()
    'error'
    >>> plt.close("all")
    """
    g = duffing_error_growth(eps, a, order=order, t_end=t_end, n_points=4001)
    own = ax is None
    _, (top, bottom) = panels(ax, 2, vertical=True, sharex=True, figsize=(7.5, 4.8),
                              height_ratios=(2, 1))
    top.plot(g.t, g.exact, "k-", lw=2, label="exact, $a\\,\\mathrm{cn}(bt, m)$")
    top.plot(g.t, g.approx, "--", color="C3", lw=1.4, label=f"Lindstedt–Poincaré, order {order}")
    top.set_ylabel("$x$")
    top.legend(loc="upper right", fontsize=8)
    top.set_title(f"$\\varepsilon = {eps:g}$, $a = {a:g}$", fontsize=10)
    bottom.plot(g.t, g.error, color="0.6", lw=0.8)
    bottom.plot(g.t, g.envelope, color="C0", lw=1.5, label="running maximum")
    if g.drift_time <= t_end:
        bottom.axvline(g.drift_time, color="C2", ls=":", label="$1/|\\Delta\\omega|$")
    bottom.set_xlabel("$t$")
    bottom.set_ylabel("error")
    bottom.legend(loc="upper left", fontsize=8)
    return finish([top, bottom], own)
