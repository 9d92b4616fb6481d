"""The turning-point staircase of quadratic damping (textbook Figs. 5.11, 5.27).

Under quadratic damping the turning points follow from ``U*_+(a_{i+1}) = U*_-(a_i)``;
drawn between the two modified potentials this is a staircase.
:func:`staircase_points` gives its corners (data that can be tested without a picture),
:func:`draw_turning_point_staircase` draws it, and :func:`draw_turbulent` draws it with the
phase curve for a damping and a release point (the explorer's figure).

Every ``draw_*`` function returns the matplotlib :class:`~matplotlib.figure.Figure`
(it never calls ``plt.show``); pass ``ax`` to draw into existing axes. In a notebook,
assign the result (``fig = osc.figures.draw_...(...)``) so that it is not shown twice.

Examples
--------
>>> import oscillators as osc
>>> seq = osc.turbulent_turning_points(-3.0, 1.0, n=3)
>>> x, y = staircase_points(seq)
>>> bool(abs(seq.U_plus(x[1]) - seq.U_minus(x[0])) < 1e-12)   # U*_+(a1) = U*_-(a0)
True
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
import sympy as sp
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from oscillators.core import validate as val
from oscillators.core.simulate import simulate
from oscillators.figures._axes import axes, finish, panels
from oscillators.models.friction.quadratic_damping import (
    TurbulentSequence,
    turbulent,
    turbulent_turning_points,
)

__all__ = ["draw_turbulent", "draw_turning_point_staircase", "staircase_points"]

Array = np.ndarray


# -- quadratic damping: the U*+- construction (Figs. 5.11, 5.27) ---------------------------------
def _require_turbulent(seq: Any) -> TurbulentSequence:
    if not isinstance(seq, TurbulentSequence):
        raise ValueError("seq must come from turbulent_turning_points(), got "
                         f"{type(seq).__name__}")
    if seq.method != "closed" or seq.potential not in ("linear", "pendulum"):
        raise ValueError("seq must use the closed forms U*_+- of the linear spring or the "
                         "pendulum (an even potential), got "
                         f"potential={seq.potential!r}, method={seq.method!r}")
    return seq


def staircase_points(seq: TurbulentSequence) -> tuple[Array, Array]:
    """Corners of the turning-point staircase between ``U*_-`` and ``U*_+`` for ``x > 0``.

    Because ``U*_+(x) = U*_-(-x)``, every swing obeys ``U*_+(a_{i+1}) = U*_-(a_i)`` with
    the amplitudes ``a_i = |x_i|``: from ``(a_i, U*_-(a_i))`` go horizontally to the
    curve ``U*_+``, which is met above ``a_{i+1}``; then vertically down to ``U*_-`` and
    repeat.

    Parameters
    ----------
    seq : TurbulentSequence
        From :func:`oscillators.turbulent_turning_points` with the closed forms (linear
        spring or pendulum).

    Returns
    -------
    x, y : ndarray
        The polyline ``(a_0, U*_-(a_0)), (a_1, U*_-(a_0)), (a_1, U*_-(a_1)), ...``.

    Examples
    --------
    >>> from oscillators.models.friction import turbulent_turning_points
    >>> x, y = staircase_points(turbulent_turning_points(-5.0, 1.0, n=2))
    >>> [round(float(v), 6) for v in x]
    [5.0, 0.984901, 0.984901, 0.58842]
    """
    seq = _require_turbulent(seq)
    a = np.abs(seq.turning_points)
    level = np.asarray(seq.U_minus(a), float)
    xs, ys = [a[0]], [level[0]]
    for i in range(1, len(a)):
        xs += [a[i]] if i == len(a) - 1 else [a[i], a[i]]
        ys += [level[i - 1]] if i == len(a) - 1 else [level[i - 1], level[i]]
    return np.array(xs), np.array(ys)


def draw_turning_point_staircase(
    seq: TurbulentSequence,
    *,
    xmax: float | None = None,
    ylim: Sequence[float] | None = None,
    ax: Axes | None = None,
    variable: str = "x",
) -> Figure:
    """The functions ``U*_+`` and ``U*_-`` for ``x > 0`` and the sequence of turning points.

    Textbook Fig. 5.11 (linear spring; the bound ``1/alpha`` where ``U*_+`` crosses 0 is
    marked) and Fig. 5.27 (pendulum, ``variable="varphi"``).

    Parameters
    ----------
    seq : TurbulentSequence
        From :func:`oscillators.turbulent_turning_points` with the closed forms.
    xmax : float, optional
        Right end of the axis (default a little beyond the release amplitude).
    ylim : pair, optional
        Range of the vertical axis (default ``[-1.05, 0.3]`` times the scale).
    ax : Axes, optional
        Draw into this axes.
    variable : str
        Name of the coordinate in the labels (``"x"`` or ``"varphi"``).

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from oscillators.models.friction import turbulent_turning_points
    >>> fig = draw_turning_point_staircase(turbulent_turning_points(-3.0, 1.0, n=4))
    >>> float(fig.axes[0].get_xlim()[0])
    0.0
    >>> import matplotlib.pyplot as plt
    >>> plt.close("all")
    """
    seq = _require_turbulent(seq)
    a = np.abs(seq.turning_points)
    xmax = 1.08 * float(a[0]) if xmax is None else val.positive("xmax", xmax)
    if seq.potential == "pendulum":
        xmax = min(xmax, np.pi)
    ylo, yhi = (-1.05, 0.35) if ylim is None else (val.finite("ylim", b) for b in ylim)
    if not yhi > ylo:
        raise ValueError(f"ylim must be increasing, got {ylim!r}")
    fig, ax = axes(ax, figsize=(6.5, 4.0))
    xs = np.linspace(0.0, xmax, 400)
    v = "\\" + variable if variable != "x" else "x"
    with np.errstate(over="ignore"):
        ax.plot(xs, seq.U_plus(xs), color="tab:red", lw=1.8, label=rf"$U_+^*({v})$")
        ax.plot(xs, seq.U_minus(xs), color="tab:blue", lw=1.8, label=rf"$U_-^*({v})$")
    sx, sy = staircase_points(seq)
    ax.plot(sx, sy, color="k", lw=0.9)
    ax.plot(a, np.full_like(a, ylo), "k|", ms=10, clip_on=False)
    for i, ai in enumerate(a[: min(len(a), 3)]):
        ax.annotate(f"$|{v}_{i}|$", (ai, ylo), xytext=(0, 6), textcoords="offset points",
                    ha="center", fontsize=8)
    ax.vlines(a, ylo, np.asarray(seq.U_minus(a), float), colors="0.6", lw=0.6, linestyles=":")
    if seq.amplitude_bound is not None:
        ax.axvline(seq.amplitude_bound, color="tab:red", lw=0.8, ls="--")
        ax.annotate(r"$1/\alpha$", (seq.amplitude_bound, yhi), xytext=(3, -12),
                    textcoords="offset points", color="tab:red", fontsize=9)
    ax.axhline(0.0, color="0.5", lw=0.6)
    ax.set_xlim(0.0, xmax)
    ax.set_ylim(ylo, yhi)
    ax.set_xlabel(f"${v}$")
    ax.legend(loc="lower right", fontsize=8)
    return fig


def draw_turbulent(alpha: float, x0: float, potential: str = "linear", n: int = 8, *,
                   ax: Sequence[Axes] | None = None) -> Figure:
    """The ``U*_+-`` staircase (left) and the simulated motion with its turning points (right).

    The title gives the damping and the release point (in given axes, the left title of
    the first panel).

    Parameters
    ----------
    alpha : float
        ``2c``, > 0.
    x0 : float
        Release point (at rest), nonzero; for the pendulum in ``(-pi, pi)``.
    potential : {"linear", "pendulum"}
        ``x^2/2`` or ``1 - cos x``.
    n : int
        Number of turning points after the release (>= 1).
    ax : pair of Axes, optional
        Draw into these (staircase, motion) instead of a new figure.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> fig = draw_turbulent(1.0, -3.0, n=3)
    >>> [ax.get_ylabel() for ax in fig.axes], fig.get_suptitle()
    (['', '$x$'], '$\\\\alpha = 1$, released from $-3$ (linear)')
    >>> import matplotlib.pyplot as plt
    >>> mine, pair = plt.subplots(2, 1)
    >>> draw_turbulent(1.0, 2.0, "pendulum", n=2, ax=pair) is mine
    True
    >>> plt.close("all")
    """
    alpha, x0 = val.positive("alpha", alpha), val.finite("x0", x0)
    n = val.integer("n", n, 1)
    if potential not in ("linear", "pendulum"):
        raise ValueError(f"potential must be 'linear' or 'pendulum', got {potential!r}")
    if x0 == 0 or (potential == "pendulum" and not abs(x0) < np.pi):
        raise ValueError("x0 must be nonzero (and inside (-pi, pi) for the pendulum), "
                         f"got {x0!r}")
    seq = turbulent_turning_points(x0, alpha, n=n,
                                   potential=None if potential == "linear" else "pendulum")
    xs = sp.Symbol("x")
    system = turbulent(alpha / 2, xs**2 / 2 if potential == "linear" else 1 - sp.cos(xs))
    tr = simulate(system, (x0, 0.0), np.pi * (n + 1.5), n_points=1501, events="turning")
    own = ax is None
    _, (left, right) = panels(ax, 2, figsize=(11, 4))
    var = "x" if potential == "linear" else "varphi"
    draw_turning_point_staircase(seq, ax=left, variable=var)
    right.plot(tr.t, tr.x, color="k", lw=1.2, label="simulation")
    tt = tr.events["turning"][:n]
    right.plot(tt, seq.turning_points[1:len(tt) + 1], "o", mfc="none", color="tab:red",
               label=r"from $U_\pm^*$")
    if seq.amplitude_bound is not None:
        for s in (1, -1):
            right.axhline(s * seq.amplitude_bound, color="tab:red", ls="--", lw=0.8)
    right.set_xlabel("$t$")
    right.set_ylabel("$x$" if var == "x" else r"$\varphi$")
    right.legend(loc="upper right", fontsize=8)
    return finish([left, right], own,
                  rf"$\alpha = {alpha:g}$, released from ${x0:g}$ ({potential})", fontsize=10)
