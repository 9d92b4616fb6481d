"""Figures of the dissipative oscillators (textbook Section 5.2, Exercises 5.5 and 5.6).

Pure drawing functions: each takes the result of a computation in
:mod:`oscillators.nonsmooth` (or the parameters to make one) and returns the matplotlib
:class:`~matplotlib.figure.Figure`; pass ``ax`` (or ``axes``) to draw into existing axes.
The data behind the geometric constructions is available separately, so that it can be
tested without pictures:

* :func:`friction_force_diagram`, :func:`dissipation_diagram` -- Coulomb's law and its
  dissipation function (textbook Figs. 5.6, 5.7);
* :func:`damped_pendulum_figure` -- plane and cylinder portraits (Fig. 5.8);
* :func:`coulomb_energy_diagram`, :func:`coulomb_phase_diagram` -- the energy
  construction and the half circles (Figs. 5.9, 5.10);
* :func:`staircase_points`, :func:`turning_point_staircase` -- the ``U*_+-``
  construction under quadratic damping (Figs. 5.11, 5.27);
* :func:`braking_energy_path`, :func:`braking_energy_diagram` -- the braking zone of
  Exercise 5.5 (Fig. 5.26).

Examples
--------
>>> import matplotlib
>>> matplotlib.use("Agg")
>>> from oscillators.nonsmooth import turbulent_turning_points
>>> seq = turbulent_turning_points(-3.0, 1.0, n=3)
>>> x, y = staircase_points(seq)
>>> bool(abs(seq.U_plus(x[1]) - seq.U_minus(x[0])) < 1e-12)   # U*_+(a1) = U*_-(a0)
True
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from . import _validate as val
from .manifolds import separatrices
from .models import damped_pendulum
from .nonsmooth import (
    CoulombSequence,
    TurbulentSequence,
    braking_zone_turning_points,
)
from .plot import cylinder_portrait, phase_portrait

__all__ = [
    "braking_energy_diagram",
    "braking_energy_path",
    "coulomb_energy_diagram",
    "coulomb_phase_diagram",
    "damped_pendulum_figure",
    "dissipation_diagram",
    "friction_force_diagram",
    "staircase_points",
    "turning_point_staircase",
]

Array = np.ndarray


def _axes(ax: Axes | None, figsize: tuple[float, float]) -> tuple[Figure, Axes]:
    if ax is None:
        fig, ax = plt.subplots(figsize=figsize)
        return fig, ax
    return ax.figure, ax


def _centre_axes(ax: Axes) -> None:
    """Axes through the origin, as in a schematic diagram."""
    for side in ("left", "bottom"):
        ax.spines[side].set_position("zero")
    for side in ("right", "top"):
        ax.spines[side].set_visible(False)


# -- Coulomb's friction law (Figs. 5.6, 5.7) ---------------------------------------------------
def friction_force_diagram(f0: float = 1.0, *, vmax: float = 2.0, ax: Axes | None = None) -> Figure:
    """Coulomb's friction force against the velocity (textbook Fig. 5.6).

    ``f_r = f0`` for ``v < 0`` and ``-f0`` for ``v > 0``; at ``v = 0`` the force is
    set-valued, any value in ``[-f0, f0]``, drawn as the vertical segment.

    Parameters
    ----------
    f0 : float
        Friction threshold, > 0.
    vmax : float
        Half-range of the velocity axis, > 0.
    ax : Axes, optional
        Draw into this axes.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> fig = friction_force_diagram(1.0)
    >>> [tuple(map(float, ln.get_xdata())) for ln in fig.axes[0].lines][2]   # the segment
    (0.0, 0.0)
    """
    f0, vmax = val.positive("f0", f0), val.positive("vmax", vmax)
    fig, ax = _axes(ax, (4.2, 3.0))
    style = {"color": "k", "lw": 2.2}
    ax.plot([-vmax, 0.0], [f0, f0], **style)
    ax.plot([0.0, vmax], [-f0, -f0], **style)
    ax.plot([0.0, 0.0], [-f0, f0], color="tab:red", lw=2.2, label="set-valued at $v = 0$")
    _centre_axes(ax)
    ax.set_xlim(-vmax, vmax)
    ax.set_ylim(-1.6 * f0, 1.6 * f0)
    ax.set_xticks([])
    ax.set_yticks([-f0, f0], ["$-f_0$", "$f_0$"])
    ax.set_xlabel(r"$\dot x$", loc="right")
    ax.set_ylabel("$f_r$", loc="top", rotation=0)
    ax.legend(loc="upper right", fontsize=8, frameon=False)
    return fig


def dissipation_diagram(f0: float = 1.0, *, vmax: float = 2.0, ax: Axes | None = None,
                        subgradients: Sequence[float] = (-0.6, 0.0, 0.6)) -> Figure:
    """The dissipation function ``D = f0 |v|`` of Coulomb friction (textbook Fig. 5.7).

    Dashed: supporting lines ``s v`` through the kink with ``|s| <= f0``; their slopes
    make up the sub-differential of ``D`` at ``v = 0``, i.e. the possible friction
    forces ``-s`` at rest.

    Parameters
    ----------
    f0, vmax : float
        Threshold and half-range of the velocity axis, > 0.
    ax : Axes, optional
        Draw into this axes.
    subgradients : sequence of float
        Slopes ``s / f0`` of the dashed supporting lines, each in ``[-1, 1]``.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> fig = dissipation_diagram(2.0, vmax=1.0)
    >>> float(max(fig.axes[0].lines[0].get_ydata()))
    2.0
    """
    f0, vmax = val.positive("f0", f0), val.positive("vmax", vmax)
    slopes = [val.in_range("subgradients", s, -1.0, 1.0) for s in subgradients]
    fig, ax = _axes(ax, (4.2, 3.0))
    v = np.linspace(-vmax, vmax, 201)
    ax.plot(v, f0 * np.abs(v), color="k", lw=2.2, label=r"$D = f_0|\dot x|$")
    for s in slopes:
        ax.plot(v, s * f0 * v, "--", color="tab:red", lw=0.9)
    _centre_axes(ax)
    ax.set_xlim(-vmax, vmax)
    ax.set_ylim(-0.5 * f0 * vmax, 1.15 * f0 * vmax)
    ax.set_xticks([])
    ax.set_yticks([])
    ax.set_xlabel(r"$\dot x$", loc="right")
    ax.set_ylabel("$D$", loc="top", rotation=0)
    ax.legend(loc="upper center", fontsize=8, frameon=False)
    return fig


# -- the damped pendulum (Fig. 5.8) -------------------------------------------------------------
def _edge_starts(xlim: tuple[float, float], vmax: float, n: int) -> Array:
    phi = np.linspace(xlim[0] + 0.1, xlim[1] - 0.1, n)
    return np.r_[np.c_[phi, np.full(n, 0.97 * vmax)], np.c_[phi, np.full(n, -0.97 * vmax)]]


def damped_pendulum_figure(
    delta: float = 0.1,
    *,
    xlim: Sequence[float] = (-7.0, 7.0),
    vmax: float = 3.2,
    n_starts: int = 8,
    t_end: float = 40.0,
    density: float = 0.6,
    axes: Sequence[Axes] | None = None,
) -> Figure:
    """Phase portrait of ``phi'' + 2 delta phi' + sin phi = 0`` on the plane and the cylinder.

    Left: streamlines of the vector field ``(omega, -sin phi - 2 delta omega)``, phase
    curves from the upper and lower edges, and (red) the separatrices of the saddles
    ``(pi + 2 pi n, 0)`` in view. Right: the same kind of curves wrapped onto the cylinder
    ``phi in [-pi, pi)`` (the seam is the line ``phi = +-pi``). Textbook Fig. 5.8.

    Parameters
    ----------
    delta : float
        Lehr's damping ratio, >= 0.
    xlim : pair
        Range of ``phi`` on the plane.
    vmax : float
        Range ``[-vmax, vmax]`` of ``phi'``, > 0.
    n_starts : int
        Starting points on each edge (>= 1).
    t_end : float
        Integration time, > 0.
    density : float
        Density of the streamlines of the vector field, > 0.
    axes : pair of Axes, optional
        Draw into these (plane, cylinder).

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> fig = damped_pendulum_figure(0.3, n_starts=2, t_end=10.0)
    >>> [float(b) for b in fig.axes[1].get_xlim()]
    [-3.141592653589793, 3.141592653589793]
    """
    system = damped_pendulum(delta)
    lo, hi = (val.finite("xlim", b) for b in xlim)
    if not hi > lo:
        raise ValueError(f"xlim must be increasing, got {xlim!r}")
    vmax = val.positive("vmax", vmax)
    n_starts = val.integer("n_starts", n_starts, 1)
    t_end = val.positive("t_end", t_end)
    if axes is None:
        fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), width_ratios=(1.6, 1))
    else:
        if len(axes) != 2:
            raise ValueError("axes must be a pair (plane, cylinder)")
        fig = axes[0].figure
    plane, cyl = axes
    vlim = (-vmax, vmax)
    phase_portrait(system, plane, xlim=(lo, hi), vlim=vlim, t_end=t_end, density=density,
                   starts=_edge_starts((lo, hi), vmax, n_starts), color="tab:blue",
                   linewidth=0.9, title=rf"plane, $\delta = {delta:g}$")
    if delta > 0:
        k0, k1 = int(np.ceil((lo - np.pi) / (2 * np.pi))), int(np.floor((hi - np.pi) / (2 * np.pi)))
        for k in range(k0, k1 + 1):
            separatrices(system, np.pi + 2 * np.pi * k, t_end=t_end,
                         bounds=((lo, hi), vlim)).draw(plane, linewidth=1.1)
    plane.set_ylabel(r"$\varphi'$")
    cyl_starts = _edge_starts((-np.pi, np.pi), vmax, max(2, n_starts // 2))
    cylinder_portrait(system, cyl_starts, t_end, vlim=vlim, ax=cyl, linewidth=0.9)
    cyl.set_ylabel(r"$\varphi'$")
    cyl.set_title(r"cylinder, $\varphi \in [-\pi, \pi)$", fontsize="medium")
    fig.tight_layout()
    return fig


def _label_turning_points(ax: Axes, x: Array, energies: Array, n_max: int = 6) -> None:
    """Dots at the turning points ``(x_i, E_i)``, labelled on the outer side."""
    ax.plot(x, energies, "ko", ms=4, zorder=5)
    for i, (xi, ei) in enumerate(zip(x, energies, strict=True)):
        ax.vlines(xi, 0, ei, colors="0.6", lw=0.7, linestyles=":")
        if i < n_max:
            right = xi > 0
            ax.annotate(f"$x_{i}$", (xi, ei), xytext=(7 if right else -7, -2),
                        textcoords="offset points", ha="left" if right else "right",
                        va="top", fontsize=9)


# -- Coulomb friction: energy construction and half circles (Figs. 5.9, 5.10) ------------------
def _check_coulomb(seq: Any) -> CoulombSequence:
    if not isinstance(seq, CoulombSequence):
        raise ValueError(f"seq must come from coulomb_turning_points(), got {type(seq).__name__}")
    if seq.half_vibrations < 1:
        raise ValueError("seq must contain at least one swing (release outside the sticky zone)")
    return seq


def coulomb_energy_diagram(seq: CoulombSequence, *, ax: Axes | None = None) -> Figure:
    """Potential energy and total energy of the Coulomb oscillator (textbook Fig. 5.9).

    The parabola ``k x^2 / 2`` and, for every swing ``i``, the straight line
    ``E_i - f0 |x - x_i|`` (slope ``-f0`` to the right, ``+f0`` to the left, textbook Eq.
    (5.19)); each line meets the parabola again at the next turning point. The sticky
    zone ``|x| <= f0/k`` is shaded.

    Parameters
    ----------
    seq : CoulombSequence
        From :func:`oscillators.coulomb_turning_points`, with at least one swing.
    ax : Axes, optional
        Draw into this axes.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from oscillators.nonsmooth import coulomb_turning_points
    >>> fig = coulomb_energy_diagram(coulomb_turning_points(-3.3, 0.5))
    >>> len(fig.axes[0].lines)       # parabola, 3 energy lines, turning points
    5
    """
    seq = _check_coulomb(seq)
    fig, ax = _axes(ax, (6.5, 3.6))
    x = seq.turning_points
    a = float(np.max(np.abs(x))) * 1.08
    xs = np.linspace(-a, a, 301)
    ax.plot(xs, 0.5 * seq.k * xs**2, color="k", lw=1.6, label=r"$U = \frac{1}{2}kx^2$")
    for i in range(seq.half_vibrations):
        seg = np.linspace(x[i], x[i + 1], 50)
        ax.plot(seg, seq.energy_line(i, seg), color="tab:red" if x[i] < 0 else "tab:blue",
                lw=1.4, label=(r"$E_i - f_0|x - x_i|$" if i == 0 else None))
    _label_turning_points(ax, x, seq.energies)
    ax.axvspan(-seq.c0, seq.c0, color="0.85", zorder=0, label="sticky zone")
    ax.set_xlim(-a, a)
    ax.set_ylim(0, 0.5 * seq.k * a**2 * 1.3)
    ax.set_xlabel("$x$")
    ax.set_ylabel("energy")
    ax.legend(loc="upper center", fontsize=8, ncols=3)
    return fig


def coulomb_phase_diagram(seq: CoulombSequence, *, ax: Axes | None = None,
                          trajectory: Any = None) -> Figure:
    """Phase curves of the Coulomb oscillator: half circles about ``-/+ c0`` (Fig. 5.10).

    Upper half plane (moving right): centre ``-c0``; lower half plane: ``+c0``; the sticky
    zone ``[-c0, c0]`` between the two centres is drawn as a thick segment.

    Parameters
    ----------
    seq : CoulombSequence
        From :func:`oscillators.coulomb_turning_points`, with at least one swing.
    ax : Axes, optional
        Draw into this axes.
    trajectory : Trajectory, optional
        A simulated motion ``(x, x'/omega0)`` to overlay as dots.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from oscillators.nonsmooth import coulomb_turning_points
    >>> fig = coulomb_phase_diagram(coulomb_turning_points(2.6, 0.5))
    >>> fig.axes[0].get_aspect()
    1.0
    """
    seq = _check_coulomb(seq)
    fig, ax = _axes(ax, (6.5, 3.8))
    for i in range(seq.half_vibrations):
        x, y = seq.half_circle(i)
        ax.plot(x, y, color="tab:red" if seq.centres[i] < 0 else "tab:blue", lw=1.6)
    for c, text in ((-seq.c0, "$-c_0$"), (seq.c0, "$+c_0$")):
        ax.annotate(text, (c, 0), xytext=(0, 8 if c < 0 else -9), textcoords="offset points",
                    ha="center", va="center", fontsize=8)
    ax.plot([-seq.c0, seq.c0], [0, 0], color="k", lw=5, solid_capstyle="butt",
            label=r"sticky zone $|x| \leq f_0/k$")
    if trajectory is not None:
        step = max(1, len(trajectory.t) // 150)
        ax.plot(trajectory.x[::step], trajectory.v[::step], ".", color="0.3", ms=2.5,
                label="simulation")
    ax.plot(seq.turning_points, 0 * seq.turning_points, "ko", ms=4)
    ax.axhline(0, color="0.5", lw=0.6)
    ax.set_aspect("equal")
    ax.set_xlabel("$x$")
    ax.set_ylabel(r"$y = \dot x/\omega_0$")
    ax.legend(loc="upper right", fontsize=8)
    return fig


# -- quadratic damping: the U*+- construction (Figs. 5.11, 5.27) ---------------------------------
def _check_turbulent(seq: Any) -> TurbulentSequence:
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
    >>> from oscillators.nonsmooth import turbulent_turning_points
    >>> x, y = staircase_points(turbulent_turning_points(-5.0, 1.0, n=2))
    >>> [round(float(v), 6) for v in x]
    [5.0, 0.984901, 0.984901, 0.58842]
    """
    seq = _check_turbulent(seq)
    a = np.abs(seq.turning_points)
    level = np.asarray(seq.U_minus(a), float)
    xs, ys = [a[0]], [level[0]]
    for i in range(1, len(a)):
        xs += [a[i]] if i == len(a) - 1 else [a[i], a[i]]
        ys += [level[i - 1]] if i == len(a) - 1 else [level[i - 1], level[i]]
    return np.array(xs), np.array(ys)


def turning_point_staircase(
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
    >>> from oscillators.nonsmooth import turbulent_turning_points
    >>> fig = turning_point_staircase(turbulent_turning_points(-3.0, 1.0, n=4))
    >>> float(fig.axes[0].get_xlim()[0])
    0.0
    """
    seq = _check_turbulent(seq)
    a = np.abs(seq.turning_points)
    xmax = 1.08 * float(a[0]) if xmax is None else val.positive("xmax", xmax)
    if seq.potential == "pendulum":
        xmax = min(xmax, np.pi)
    ylo, yhi = (-1.05, 0.35) if ylim is None else (val.finite("ylim", b) for b in ylim)
    if not yhi > ylo:
        raise ValueError(f"ylim must be increasing, got {ylim!r}")
    fig, ax = _axes(ax, (6.5, 4.0))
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


# -- the braking zone of Exercise 5.5 (Fig. 5.26) -----------------------------------------------
def braking_energy_path(
    x0: float = -3.0, *, k: float = 2.0, f: float = 1.0, half_width: float = 1.0,
    n: int = 200,
) -> list[tuple[Array, Array]]:
    """Total energy along each swing of the braking-zone oscillator (textbook Exercise 5.5).

    On swing ``i`` (from ``x_i`` at rest, energy ``k x_i^2 / 2``) the total energy is
    ``E_i - f * |[x_i, x] ∩ [-w, w]|``: constant outside the zone, falling by ``f`` per
    unit of path inside it.

    Parameters
    ----------
    x0, k, f, half_width : float
        As in :func:`oscillators.braking_zone_turning_points`.
    n : int
        Points per swing (>= 2).

    Returns
    -------
    list of (x, E)
        One pair of arrays per swing; ``x`` runs from ``x_i`` to ``x_{i+1}`` and includes the
        edges of the zone, where the path has its corners (so it is exact between samples).

    Examples
    --------
    >>> path = braking_energy_path(-3.0)
    >>> [round(float(e[-1]), 9) for _, e in path]
    [7.0, 5.0, 3.0, 1.0, 0.0]
    """
    n = val.integer("n", n, 2)
    seq = braking_zone_turning_points(x0, k=k, f=f, half_width=half_width)
    w = half_width
    out = []
    for xi, xn in zip(seq.turning_points[:-1], seq.turning_points[1:], strict=True):
        x = np.linspace(xi, xn, n)
        corners = [c for c in (-w, w) if min(xi, xn) < c < max(xi, xn)]
        x = np.unique(np.r_[x, corners])                  # the corners exactly (sorted)
        x = x if xn > xi else x[::-1]
        lo, hi = np.minimum(xi, x), np.maximum(xi, x)
        braked = np.clip(np.minimum(hi, w) - np.maximum(lo, -w), 0.0, None)
        out.append((x, 0.5 * k * xi**2 - f * braked))
    return out


def braking_energy_diagram(
    x0: float = -3.0, *, k: float = 2.0, f: float = 1.0, half_width: float = 1.0,
    ax: Axes | None = None, units: tuple[str, str] = ("cm", "N cm"),
) -> Figure:
    """Energy change and turning points of the braking-zone oscillator (textbook Fig. 5.26).

    The parabola ``k x^2 / 2``, the total energy along every swing (flat outside the
    braking zone, slope ``-/+ f`` inside), the turning points, the braking zone
    ``|x| <= w`` (light) and the sticky zone ``|x| <= min(f/k, w)`` (dark).

    Parameters
    ----------
    x0, k, f, half_width : float
        As in :func:`oscillators.braking_zone_turning_points`.
    ax : Axes, optional
        Draw into this axes.
    units : (str, str)
        Units of length and energy for the axis labels.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> fig = braking_energy_diagram()
    >>> len(fig.axes[0].lines)       # parabola, 5 swings, turning points
    7
    """
    path = braking_energy_path(x0, k=k, f=f, half_width=half_width)
    seq = braking_zone_turning_points(x0, k=k, f=f, half_width=half_width)
    fig, ax = _axes(ax, (6.5, 3.8))
    x = seq.turning_points
    a = max(float(np.max(np.abs(x))), half_width) * 1.08
    xs = np.linspace(-a, a, 301)
    ax.plot(xs, 0.5 * k * xs**2, color="k", lw=1.6, label=r"$\frac{1}{2}kx^2$")
    for i, (px, pe) in enumerate(path):
        ax.plot(px, pe, color="tab:red" if x[i] < x[i + 1] else "tab:blue", lw=1.4,
                label=("total energy" if i == 0 else None))
    _label_turning_points(ax, x, seq.energies)
    ax.axvspan(-half_width, half_width, color="0.92", zorder=0, label="braking zone")
    c = min(f / k, half_width)
    ax.axvspan(-c, c, color="0.78", zorder=0, label="sticky zone")
    ax.set_xlim(-a, a)
    ax.set_ylim(0, 0.5 * k * a**2 * 1.3)
    ax.set_xlabel(f"$x$ [{units[0]}]")
    ax.set_ylabel(f"energy [{units[1]}]")
    ax.legend(loc="upper center", fontsize=8, ncols=2)
    return fig
