"""A time series ``x(t)``, optionally with its envelope.

Every ``draw_*`` function returns the matplotlib :class:`~matplotlib.figure.Figure`
(it never calls ``plt.show``); pass ``ax`` to draw into existing axes. In a notebook,
assign the result (``fig = osc.figures.draw_...(...)``) so that it is not shown twice.

Examples
--------
>>> import matplotlib
>>> matplotlib.use("Agg")
>>> import numpy as np
>>> t = np.linspace(0, 10, 50)
>>> len(draw_time_series(t, np.cos(t)).axes[0].lines)
1
>>> import matplotlib.pyplot as plt
>>> plt.close("all")
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from oscillators.figures._axes import axes

__all__ = ["draw_time_series"]

Array = np.ndarray


def draw_time_series(
    t: Array,
    x: Array,
    envelope: Array | Callable[[Array], Array] | tuple | None = None,
    ax: Axes | None = None,
    *,
    label: str | None = None,
    ylabel: str = "$x$",
    **line_kw: Any,
) -> Figure:
    """Plot ``x(t)``, optionally with a dashed envelope ``+/- a(t)``.

    Parameters
    ----------
    t, x : array
        Times and values (same length).
    envelope : array, callable ``a(t)``, or pair ``(upper, lower)``, optional
        The envelope; a single array or callable is drawn as ``+a`` and ``-a``.
    ax : Axes, optional
        Draw into this axes.
    label, ylabel : str
        Legend label of the curve and the y-axis label.
    **line_kw
        Passed to ``plot`` for ``x(t)``.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> t = np.linspace(0, 20, 201)
    >>> fig = draw_time_series(t, np.exp(-0.1 * t) * np.cos(t), envelope=lambda s: np.exp(-0.1 * s))
    >>> len(fig.axes[0].lines)
    3
    >>> import matplotlib.pyplot as plt
    >>> plt.close("all")
    """
    t, x = np.asarray(t, float), np.asarray(x, float)
    if t.ndim != 1 or x.shape != t.shape:
        raise ValueError(f"t and x must be 1-D of equal length, got {t.shape} and {x.shape}")
    fig, ax = axes(ax, figsize=(7.0, 3.0))
    ax.plot(t, x, label=label, **{"color": "k", "linewidth": 1.0, **line_kw})
    if envelope is not None:
        upper, lower = _envelope(t, envelope)
        for e in (upper, lower):
            ax.plot(t, e, color="tab:red", linestyle="--", linewidth=1.0)
    ax.set_xlabel("$t$")
    ax.set_ylabel(ylabel)
    return fig


def _envelope(t: Array, envelope: Any) -> tuple[Array, Array]:
    if callable(envelope):
        a = np.asarray(envelope(t), float)
        return a, -a
    if isinstance(envelope, tuple) and len(envelope) == 2:
        upper, lower = (np.asarray(e, float) for e in envelope)
    else:
        upper = np.asarray(envelope, float)
        lower = -upper
    if upper.shape != t.shape or lower.shape != t.shape:
        raise ValueError(f"envelope must have the shape of t {t.shape}, got {upper.shape}")
    return upper, lower
