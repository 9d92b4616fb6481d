"""Where a figure function draws: the axes it was given, or a new figure of its own.

Every ``draw_*`` function of :mod:`oscillators.figures` takes ``ax=None``: with ``None`` it
makes its own figure, otherwise it draws into the given axes (one ``Axes``, or a sequence
of them for a figure of several panels) and returns their figure.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import matplotlib.pyplot as plt
from matplotlib.axes import Axes
from matplotlib.figure import Figure

__all__ = ["axes", "panels"]


def axes(ax: Axes | None, **fig_kw: Any) -> tuple[Figure, Axes]:
    """The figure and axes to draw into: ``ax`` itself, or a new figure (``fig_kw``).

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> fig, ax = axes(None, figsize=(3, 2))
    >>> axes(ax)[0] is fig
    True
    """
    if ax is None:
        fig, ax = plt.subplots(**fig_kw)
        return fig, ax
    if not isinstance(ax, Axes):
        raise ValueError(f"ax must be a matplotlib Axes or None, got {type(ax).__name__}")
    return ax.figure, ax


def panels(ax: Sequence[Axes] | None, n: int, **fig_kw: Any) -> tuple[Figure, list[Axes]]:
    """The ``n`` panels to draw into: the given axes, or a new row of ``n`` (``fig_kw``).

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> fig, (left, right) = panels(None, 2, figsize=(6, 2))
    >>> panels([left, right], 2)[0] is fig
    True
    """
    if ax is None:
        fig, out = plt.subplots(1, n, **fig_kw)
        return fig, list(out) if n > 1 else [out]
    out = list(ax) if not isinstance(ax, Axes) else [ax]
    if len(out) != n or not all(isinstance(a, Axes) for a in out):
        raise ValueError(f"ax must be None or a sequence of {n} matplotlib Axes, got {ax!r}")
    return out[0].figure, out
