"""Interactive explorers for the chapters (ipywidgets).

Each explorer is a pure compute function (elsewhere in the package), a drawing function
here that returns a matplotlib figure, and a thin widget that redraws when a slider moves.
In the static HTML the chapter shows the drawing for the default values; run the notebook
in JupyterLab or Colab to move the sliders.

Examples
--------
>>> import matplotlib
>>> matplotlib.use("Agg")
>>> fig = draw_duffing_comparison(0.5, 1.0, order=1, t_end=30.0)
>>> [ax.get_ylabel() for ax in fig.axes]
['$x$', 'error']
"""

from __future__ import annotations

from typing import Any

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

from ._explorer import explorer
from .accuracy import duffing_error_growth

__all__ = [
    "draw_duffing_comparison",
    "draw_hoop",
    "duffing_explorer",
    "hoop_explorer",
    "hoop_levels",
]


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


def duffing_explorer(eps: float = 0.5, a: float = 1.0, order: int = 1,
                     t_end: float = 60.0) -> Any:
    """Sliders for ε, a and the order; redraws :func:`draw_duffing_comparison`.

    Returns the widget box; its ``children[-1]`` is the output area.
    """
    import ipywidgets as w

    controls = [w.FloatSlider(value=eps, min=-0.9, max=2.0, step=0.05, description="ε"),
                w.FloatSlider(value=a, min=0.1, max=1.0, step=0.05, description="a"),
                w.IntSlider(value=order, min=0, max=6, description="order")]
    # a ValueError: e.g. a softening spring above its separatrix
    return explorer(lambda e, a_, n: draw_duffing_comparison(e, a_, order=n, t_end=t_end),
                    controls, failure="no periodic solution")


def hoop_levels(omega: float) -> list[float]:
    """Energy levels that show every kind of orbit of the bead on the hoop at spin ``omega``.

    Two levels inside the deepest well, every saddle level (separatrices) and one level above
    the highest saddle (the bead goes round the hoop).

    Examples
    --------
    >>> [round(e, 4) for e in hoop_levels(0.5)]
    [-0.3375, -0.7375, 1.0625, 1.3625]
    """
    from .conservative import critical_points
    from .models import rotating_hoop

    points = critical_points(rotating_hoop(omega), (-np.pi - 0.5, np.pi + 0.5))
    bottom = min(p.energy for p in points if p.kind == "centre")
    saddles = sorted({round(p.energy, 12) for p in points if p.kind == "saddle"})
    if not saddles:  # pragma: no cover - the hoop always has a saddle at theta = pi
        raise ValueError("no saddle found on the hoop")
    low = saddles[0]
    return [bottom + 0.3 * (low - bottom), bottom + 0.1 * (low - bottom),
            *saddles, saddles[-1] + 0.3]


def draw_hoop(omega: float) -> Figure:
    """Modified potential and phase portrait of the bead on the hoop at spin ``omega``."""
    from .models import rotating_hoop
    from .plot import potential_and_portrait

    fig = potential_and_portrait(rotating_hoop(omega), hoop_levels(omega),
                                 xlim=(-np.pi, np.pi), figsize=(6.0, 6.0))
    fig.axes[0].set_title(f"$\\omega = {omega:g}$", fontsize=10)
    return fig


def hoop_explorer(omega: float = 2.0) -> Any:
    """A slider for the spin rate ω of the hoop; redraws :func:`draw_hoop`."""
    import ipywidgets as w

    return explorer(draw_hoop,
                    [w.FloatSlider(value=omega, min=0.0, max=3.0, step=0.05, description="ω")])
