"""Pieces shared by the phase portraits in the plane and on the cylinder.

* :data:`FIXED_POINT_STYLE` -- the marker of a fixed point by its type;
* :func:`limits` -- a checked plot range ``(low, high)``;
* :func:`fixed_point_markers` -- the fixed points in view, marked by type;
* :func:`simulate_starts` -- the trajectories from several starting points, in one call.

Examples
--------
>>> limits("xlim", (-1, 2))
(-1.0, 2.0)
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from matplotlib.axes import Axes

from oscillators.analysis.fixed_points import fixed_points as find_fixed_points
from oscillators.core import validate as val
from oscillators.core.simulate import simulate
from oscillators.core.system import System, Trajectory

__all__ = ["FIXED_POINT_STYLE", "fixed_point_markers", "limits", "simulate_starts"]

FIXED_POINT_STYLE: dict[str, dict[str, Any]] = {
    "stable node": {"marker": "o", "color": "tab:green"},
    "stable focus": {"marker": "o", "color": "tab:green"},
    "centre": {"marker": "o", "color": "tab:blue"},
    "unstable node": {"marker": "o", "color": "tab:red", "markerfacecolor": "white"},
    "unstable focus": {"marker": "o", "color": "tab:red", "markerfacecolor": "white"},
    "saddle": {"marker": "X", "color": "tab:red"},
    "degenerate": {"marker": "s", "color": "tab:gray"},
}


def limits(name: str, lim: Sequence[float]) -> tuple[float, float]:
    """``lim`` as an increasing pair of finite floats; else a ValueError naming ``name``.

    Examples
    --------
    >>> limits("vlim", (2, 1))
    Traceback (most recent call last):
    ...
    ValueError: vlim must be increasing, got (2, 1)
    """
    try:
        lo, hi = lim
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a pair (low, high), got {lim!r}") from None
    lo, hi = val.finite(name, lo), val.finite(name, hi)
    if not hi > lo:
        raise ValueError(f"{name} must be increasing, got {lim!r}")
    return lo, hi


def fixed_point_markers(ax: Axes, system: System, xlim: tuple, vlim: tuple) -> None:
    """Mark the fixed points of ``system`` in ``xlim x vlim``, styled and labelled by type."""
    seen = set()
    for p in find_fixed_points(system, (xlim, vlim)):
        style = FIXED_POINT_STYLE[p.kind]
        label = None if p.kind in seen else p.kind
        seen.add(p.kind)
        ax.plot([p.x], [p.v], linestyle="none", markersize=7, zorder=5, label=label, **style)


def simulate_starts(system: System, starts: Any, t_end: float, n_points: int) -> Trajectory:
    """The trajectories from the states ``starts`` (shape ``(n, 2)``), in one stacked run.

    Raises a ValueError naming ``starts`` when the integration fails.

    Examples
    --------
    >>> import oscillators as osc
    >>> simulate_starts(osc.harmonic(), [(1.0, 0.0), (2.0, 0.0)], 1.0, 11).x.shape
    (2, 11)
    """
    tr = simulate(system, np.atleast_2d(np.asarray(starts, float)), t_end, n_points=n_points)
    if not tr.success:
        raise ValueError(f"starts: the integration failed ({tr.message})")
    return tr
