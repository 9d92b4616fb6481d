"""The bead on the rotating hoop: potential and phase portrait for a spin rate.

:func:`hoop_levels` chooses the energies to draw (including the separatrices),
:func:`draw_hoop` draws the potential and the portrait (Exercise 5.1).

Every ``draw_*`` function returns the matplotlib :class:`~matplotlib.figure.Figure`
(it never calls ``plt.show``); pass ``ax`` to draw into existing axes. In a notebook,
assign the result (``fig = osc.figures.draw_...(...)``) so that it is not shown twice.

Examples
--------
>>> import matplotlib
>>> matplotlib.use("Agg")
>>> len(draw_hoop(2.0).axes)
2
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

__all__ = ["draw_hoop", "hoop_levels"]

def hoop_levels(omega: float) -> list[float]:
    """Energy levels that show every kind of orbit of the bead on the hoop at spin ``omega``.

    Two levels inside the deepest well, every saddle level (separatrices) and one level above
    the highest saddle (the bead goes round the hoop).

    Examples
    --------
    >>> [round(e, 4) for e in hoop_levels(0.5)]
    [-0.3375, -0.7375, 1.0625, 1.3625]
    """
    from oscillators.analysis.energy import critical_points
    from oscillators.models.conservative import rotating_hoop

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
    from oscillators.figures.portraits import draw_potential_and_portrait
    from oscillators.models.conservative import rotating_hoop

    fig = draw_potential_and_portrait(rotating_hoop(omega), hoop_levels(omega),
                                 xlim=(-np.pi, np.pi), figsize=(6.0, 6.0))
    fig.axes[0].set_title(f"$\\omega = {omega:g}$", fontsize=10)
    return fig
