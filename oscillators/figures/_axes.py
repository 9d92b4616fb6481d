"""Where a figure function draws: the axes it was given, or a new figure of its own.

Every ``draw_*`` function of :mod:`oscillators.figures` takes ``ax=None``: with ``None`` it
makes its own figure, otherwise it draws into the given axes (one ``Axes``, or a sequence
of them for a figure of several panels) and returns their figure.

* :func:`axes` -- one panel (optionally of a projection such as ``"3d"``);
* :func:`panels` -- ``n`` panels, in a row or a column;
* :func:`finish` -- the last step of a figure of several panels: its overall title and
  ``tight_layout``, which only a figure the function made itself receives. In given axes
  the title goes over the first panel instead, so that two drawings into one figure do
  not overwrite each other's title, and the caller's layout is left alone.

A bad ``ax`` raises :class:`ValueError` naming ``ax``.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import matplotlib.pyplot as plt
from matplotlib.axes import Axes
from matplotlib.figure import Figure

__all__ = ["axes", "finish", "panels"]


def axes(ax: Axes | None, *, projection: str | None = None, **fig_kw: Any) -> tuple[Figure, Axes]:
    """The figure and axes to draw into: ``ax`` itself, or a new figure (``fig_kw``).

    Parameters
    ----------
    ax : Axes or None
        The axes to draw into; ``None`` makes a new figure with ``plt.subplots(**fig_kw)``.
    projection : str, optional
        The projection the axes must have (e.g. ``"3d"``): that of a new figure's axes, and
        checked on a given ``ax``.
    **fig_kw
        Passed to ``plt.subplots`` for a new figure (e.g. ``figsize``).

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> fig, ax = axes(None, figsize=(3, 2))
    >>> axes(ax)[0] is fig
    True
    >>> axes(ax, projection="3d")
    Traceback (most recent call last):
    ...
    ValueError: ax must be a matplotlib Axes with projection '3d' or None, got 'rectilinear'
    >>> import matplotlib.pyplot as plt
    >>> plt.close("all")
    """
    if ax is None:
        if projection is not None:
            fig_kw["subplot_kw"] = {**fig_kw.get("subplot_kw", {}), "projection": projection}
        fig, ax = plt.subplots(**fig_kw)
        return fig, ax
    if not isinstance(ax, Axes):
        raise ValueError(f"ax must be a matplotlib Axes or None, got {type(ax).__name__}")
    if projection is not None and ax.name != projection:
        raise ValueError(f"ax must be a matplotlib Axes with projection {projection!r} or None, "
                         f"got {ax.name!r}")
    return ax.figure, ax


def panels(
    ax: Sequence[Axes] | None, n: int, *, vertical: bool = False, **fig_kw: Any
) -> tuple[Figure, list[Axes]]:
    """The ``n`` panels to draw into: the given axes, or a new row (column) of ``n``.

    Parameters
    ----------
    ax : sequence of Axes or None
        ``n`` distinct axes of one figure; ``None`` makes a new figure with
        ``plt.subplots(1, n, **fig_kw)`` (``plt.subplots(n, 1, ...)`` when ``vertical``).
    n : int
        The number of panels.
    vertical : bool
        Stack the panels of a new figure in a column instead of a row.
    **fig_kw
        Passed to ``plt.subplots`` (e.g. ``figsize``, ``width_ratios``, ``sharex``).

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> fig, (left, right) = panels(None, 2, figsize=(6, 2))
    >>> panels([left, right], 2)[0] is fig
    True
    >>> panels([left], 2)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: ax must be None or a sequence of 2 distinct matplotlib Axes of one figure, ...
    >>> import matplotlib.pyplot as plt
    >>> plt.close("all")
    """
    if ax is None:
        fig, out = plt.subplots(n, 1, **fig_kw) if vertical else plt.subplots(1, n, **fig_kw)
        return fig, list(out) if n > 1 else [out]
    try:
        out = [ax] if isinstance(ax, Axes) else list(ax)
    except TypeError:
        out = []
    if (len(out) != n or not all(isinstance(a, Axes) for a in out)
            or len({id(a) for a in out}) != n or len({id(a.figure) for a in out}) != 1):
        raise ValueError(f"ax must be None or a sequence of {n} distinct matplotlib Axes of one "
                         f"figure, got {ax!r}")
    return out[0].figure, out


def finish(
    drawn: Sequence[Axes], own: bool, title: str | None = None, **title_kw: Any
) -> Figure:
    """Title and lay out a figure of several panels; in given axes, only title the first.

    Parameters
    ----------
    drawn : sequence of Axes
        The panels drawn into (from :func:`panels`).
    own : bool
        Whether the figure function made their figure itself (it was called with
        ``ax=None``): then it gets ``title`` as ``suptitle`` and ``tight_layout``.
    title : str, optional
        The overall title; in given axes, the left title of the first panel.
    **title_kw
        Passed to ``suptitle`` or ``set_title`` (e.g. ``fontsize``).

    Returns
    -------
    Figure
        The figure of the panels.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> fig, (a, b, c) = plt.subplots(1, 3)
    >>> finish([b, c], False, "two panels") is fig
    True
    >>> b.get_title(loc="left"), a.get_title(loc="left"), fig.get_suptitle()
    ('two panels', '', '')
    >>> plt.close("all")
    """
    fig = drawn[0].figure
    if own:
        if title is not None:
            fig.suptitle(title, **title_kw)
        fig.tight_layout()
    elif title is not None:
        drawn[0].set_title(title, loc="left", **title_kw)
    return fig
