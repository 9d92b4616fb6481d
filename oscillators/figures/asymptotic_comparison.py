"""The asymptotic methods of textbook Sec. 5.4 drawn against the numerical solution.

* :func:`draw_envelope_comparison`: a simulated ``x'' + x = eps*f(x, x')`` with the
  amplitude ``a(eps*t)`` of the averaging method as a dashed envelope (small ``eps``);
* :func:`draw_relaxation_comparison`: the numerical limit cycle of
  ``x'' + x + mu*phi(x)*x' = 0`` against the slow-fast cycle of the relaxation analysis
  (large ``mu``), in ``x(t/mu)`` and in the Lienard plane.

Every ``draw_*`` function returns the matplotlib :class:`~matplotlib.figure.Figure`
(it never calls ``plt.show``); pass ``ax`` to draw into existing axes. In a notebook,
assign the result (``fig = osc.figures.draw_...(...)``) so that it is not shown twice.

Examples
--------
>>> import matplotlib
>>> matplotlib.use("Agg")
>>> fig = draw_relaxation_comparison("x**2 - 1", 10.0)
>>> len(fig.axes), fig.axes[1].get_xlabel()
(2, '$x$')
>>> import matplotlib.pyplot as plt
>>> plt.close("all")
"""

from __future__ import annotations

import warnings
from collections.abc import Sequence
from typing import Any

import numpy as np
import sympy as sp
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from oscillators.analysis.cycles.finder import limit_cycle
from oscillators.asymptotics.envelope import envelope_comparison
from oscillators.asymptotics.relaxation import (
    AsymptoticRangeWarning,
    RelaxationResult,
    relaxation,
    relaxation_system,
)
from oscillators.asymptotics.waveform import relaxation_waveform
from oscillators.core.symbols import X
from oscillators.figures._axes import finish, panels

__all__ = ["draw_envelope_comparison", "draw_relaxation_comparison"]


def draw_envelope_comparison(
    f: Any = "(1 - x**2)*v",
    eps: float = 0.1,
    a0: float = 4.0,
    *,
    t_end: float | None = None,
    ax: Sequence[Axes] | None = None,
) -> Figure:
    """Simulated ``x(t)`` with the averaged amplitude ``±a(eps*t)``, and their difference.

    The upper panel shows ``x(t)`` from ``(a0, 0)`` and the dashed envelope of the
    averaging method (textbook Eq. (5.31); Eq. (5.33) for van der Pol); the lower one the
    difference between the maxima of ``x(t)`` and the envelope.

    Parameters
    ----------
    f, eps, a0, t_end
        As for :func:`~oscillators.asymptotics.envelope.envelope_comparison`.
    ax : pair of Axes, optional
        Draw into these (``x(t)``, difference) instead of a new figure.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> fig = draw_envelope_comparison("(1 - x**2)*v", 0.2, 0.5, t_end=20.0)
    >>> [ax.get_ylabel() for ax in fig.axes]
    ['$x$', 'max $-$ $a$']
    >>> import matplotlib.pyplot as plt
    >>> mine, pair = plt.subplots(1, 2)
    >>> draw_envelope_comparison("(1 - x**2)*v", 0.2, 0.5, t_end=10.0, ax=pair) is mine
    True
    >>> plt.close("all")
    """
    c = envelope_comparison(f, eps, a0, t_end)
    own = ax is None
    _, (top, bottom) = panels(ax, 2, vertical=True, sharex=True, figsize=(7.5, 4.6),
                              height_ratios=(2.2, 1))
    top.plot(c.t, c.x, color="k", lw=0.9, label="simulation")
    top.plot(c.t, c.envelope, "--", color="tab:red", lw=1.4, label="averaging, $\\pm a$")
    top.plot(c.t, -c.envelope, "--", color="tab:red", lw=1.4)
    top.set_ylabel("$x$")
    top.legend(loc="lower right", bbox_to_anchor=(1.0, 1.0), ncol=2, fontsize=8, frameon=False)
    top.set_title(f"$\\varepsilon = {eps:g}$, start $({a0:g}, 0)$", fontsize=10, loc="left")
    bottom.axhline(0.0, color="0.6", lw=0.8)
    bottom.plot(c.peak_times, c.peaks - c.peak_envelope, ".-", color="C0", ms=3, lw=0.8)
    bottom.set_xlabel("$t$")
    bottom.set_ylabel("max $-$ $a$")
    return finish([top, bottom], own)


def draw_relaxation_comparison(
    phi: Any = "x**2 - 1", mu: float = 10.0, *, ax: Sequence[Axes] | None = None
) -> Figure:
    """Numerical limit cycle against the slow–fast (``mu -> infinity``) cycle.

    Left: ``x`` against the slow time ``t/mu`` over one period, both starting at the
    largest ``x``. Right: the Liénard plane ``(x, w)`` with ``w = x'/mu + Phi(x)``,
    ``Phi' = phi``, where the slow motion follows the curve ``w = Phi(x)`` and the jumps
    are horizontal. The title compares the periods (in given axes, the left title of the
    first panel).

    Parameters
    ----------
    phi : str, sympy expression or RelaxationResult
        The damping coefficient (van der Pol: ``"x**2 - 1"``).
    mu : float
        ``mu > 0``.
    ax : pair of Axes, optional
        Draw into these (``x(t/mu)``, Liénard plane) instead of a new figure.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> mine, pair = plt.subplots(2, 1)
    >>> draw_relaxation_comparison("x**2 - 1", 10.0, ax=pair) is mine
    True
    >>> pair[0].get_title(loc="left").startswith("period: numerical")
    True
    >>> plt.close("all")
    """
    result = phi if isinstance(phi, RelaxationResult) else relaxation(phi)
    system = relaxation_system(result, mu)
    cycle = limit_cycle(system, guess=result.landing_values[0], n_points=2000)
    wave = relaxation_waveform(result, n=400)
    big_phi = sp.lambdify(X, result.fast_integral, modules="numpy")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", AsymptoticRangeWarning)
        leading, two = result.period(mu), result.period(mu, terms=2)
    t, x, v = cycle.orbit.t, cycle.orbit.x, cycle.orbit.v

    own = ax is None
    _, (left, right) = panels(ax, 2, figsize=(10, 3.8))
    left.plot(t / mu, x, color="k", lw=1.4, label=f"numerical, $\\mu = {mu:g}$")
    left.plot(wave.eta, wave.x, "--", color="tab:red", lw=1.4, label="slow–fast limit")
    left.set_xlabel("$t/\\mu$")
    left.set_ylabel("$x$")
    left.legend(loc="upper right", fontsize=8)

    lo, hi = min(x.min(), wave.x.min()), max(x.max(), wave.x.max())
    grid = np.linspace(lo - 0.15, hi + 0.15, 400)
    right.plot(grid, big_phi(grid), color="0.75", lw=3, label="$w = \\Phi(x)$")
    right.plot(x, v / mu + big_phi(x), color="k", lw=1.2, label="numerical")
    right.plot(wave.x, big_phi(wave.x), "--", color="tab:red", lw=1.4, label="slow–fast limit")
    for fold, landing in zip(result.fold_values, result.landing_values, strict=True):
        right.plot([fold, landing], [big_phi(fold)] * 2, "--", color="tab:red", lw=1.4)
    right.set_xlabel("$x$")
    right.set_ylabel("$w = \\dot x/\\mu + \\Phi(x)$")
    right.legend(loc="upper left", fontsize=8)
    title = (
        f"period: numerical {cycle.period:.4g}, $c\\mu$ = {leading:.4g} "
        f"({(leading - cycle.period) / cycle.period:+.1%}), with $\\mu^{{-1/3}}$ term "
        f"{two:.4g} ({(two - cycle.period) / cycle.period:+.1%})"
    )
    return finish([left, right], own, title, fontsize=10)
