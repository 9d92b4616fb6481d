"""The exact Duffing oscillation against its Lindstedt-Poincare approximation.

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
"""

from __future__ import annotations

import matplotlib.pyplot as plt
from matplotlib.figure import Figure

from oscillators.asymptotics.accuracy import duffing_error_growth

__all__ = ["draw_duffing_comparison"]

def draw_duffing_comparison(eps: float, a: float, *, order: int = 1,
                            t_end: float = 60.0) -> Figure:
    """Exact Duffing solution against its Lindstedt–Poincaré approximation, and the error.

    The upper panel shows both solutions; the lower one their difference with its running
    maximum and the drift time ``1/|Δω|`` marked.
    """
    g = duffing_error_growth(eps, a, order=order, t_end=t_end, n_points=4001)
    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(7.5, 4.8),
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
    fig.tight_layout()
    return fig
