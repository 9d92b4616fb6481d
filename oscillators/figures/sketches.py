"""Schematic drawings of the textbook's mechanical models, made of matplotlib patches.

Each ``fig_*`` function returns a new figure: the mass-spring oscillator (textbook Fig. 5.1),
a point mass on a curve (Fig. 5.2), a block on a rough floor (Fig. 5.5), the stick-slip
oscillator on a belt (Fig. 5.12), Froude's pendulum (Fig. 5.15) and the bead on a rotating
hoop (Fig. 5.22). The primitives (:func:`spring`, :func:`ground`, :func:`block`) are public
so that other drawings can reuse them.

Examples
--------
>>> import matplotlib
>>> matplotlib.use("Agg")
>>> fig = draw_mass_spring()
>>> len(fig.axes)
1
"""

from __future__ import annotations

from collections.abc import Callable

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import Circle, FancyArrowPatch, Rectangle

from oscillators.core import validate as val

__all__ = [
    "block",
    "draw_dry_friction",
    "draw_froude_pendulum",
    "draw_mass_spring",
    "draw_point_on_curve",
    "draw_rotating_hoop",
    "draw_stick_slip_belt",
    "ground",
    "spring",
]

_LW = 1.6


def _canvas(width: float = 5.0, height: float = 2.4) -> tuple[Figure, Axes]:
    fig, ax = plt.subplots(figsize=(width, height))
    ax.set_aspect("equal")
    ax.axis("off")
    return fig, ax


def spring(ax: Axes, start: tuple[float, float], end: tuple[float, float], *,
           coils: int = 6, width: float = 0.15, lead: float = 0.15, **style) -> None:
    """Draw a zig-zag spring from ``start`` to ``end`` (with straight leads at both ends)."""
    coils = val.integer("coils", coils, low=1)
    width = val.positive("width", width)
    p0, p1 = np.asarray(start, float), np.asarray(end, float)
    length = float(np.hypot(*(p1 - p0)))
    if length <= 2 * lead:
        raise ValueError("spring: start and end must be further apart than the two leads")
    axis = (p1 - p0) / length
    normal = np.array([-axis[1], axis[0]])
    s = np.concatenate([[0, lead], lead + (length - 2 * lead) *
                        (np.arange(1, 2 * coils + 1) - 0.5) / (2 * coils),
                        [length - lead, length]])
    off = np.zeros_like(s)
    off[2:-2] = width * np.where(np.arange(2 * coils) % 2 == 0, 1.0, -1.0)
    pts = p0 + np.outer(s, axis) + np.outer(off, normal)
    ax.plot(pts[:, 0], pts[:, 1], color=style.pop("color", "k"), lw=style.pop("lw", _LW),
            **style)


def ground(ax: Axes, x0: float, x1: float, y: float, *, side: str = "below",
           hatch_step: float = 0.12, depth: float = 0.1) -> None:
    """Draw a hatched ground line (or a wall, with ``side="left"``/``"right"``)."""
    if side not in ("below", "above", "left", "right"):
        raise ValueError(f"side must be 'below', 'above', 'left' or 'right', got {side!r}")
    if side in ("below", "above"):
        ax.plot([x0, x1], [y, y], color="k", lw=_LW)
        sgn = -1 if side == "below" else 1
        for xs in np.arange(x0, x1, hatch_step):
            ax.plot([xs, xs + depth], [y + sgn * depth, y], color="k", lw=0.8)
    else:  # a vertical wall at x = x0 from y = x1 ... y
        lo, hi = sorted((x1, y))
        ax.plot([x0, x0], [lo, hi], color="k", lw=_LW)
        sgn = -1 if side == "left" else 1
        for ys in np.arange(lo, hi, hatch_step):
            ax.plot([x0 + sgn * depth, x0], [ys, ys + depth], color="k", lw=0.8)


def block(ax: Axes, x: float, y: float, w: float, h: float, label: str = "m") -> None:
    """Draw a block with its lower-left corner at ``(x, y)`` and a label in the middle."""
    ax.add_patch(Rectangle((x, y), w, h, fc="0.85", ec="k", lw=_LW))
    if label:
        ax.text(x + w / 2, y + h / 2, f"${label}$", ha="center", va="center", fontsize=13)


def _arrow(ax: Axes, p0: tuple[float, float], p1: tuple[float, float], text: str = "",
           **kw) -> None:
    ax.add_patch(FancyArrowPatch(p0, p1, arrowstyle="-|>", mutation_scale=12, lw=1.2,
                                 color=kw.pop("color", "k")))
    if text:
        ax.text(p1[0], p1[1], text, fontsize=12, **kw)


def draw_mass_spring() -> Figure:
    """Textbook Fig. 5.1: a mass on a frictionless floor held by a nonlinear spring."""
    fig, ax = _canvas()
    ground(ax, 0.0, 0.0, 1.0, side="left")
    ground(ax, 0.0, 4.2, 0.0)
    spring(ax, (0.0, 0.45), (2.2, 0.45), coils=7)
    block(ax, 2.2, 0.0, 0.9, 0.9)
    ax.plot([2.65, 2.65], [0.95, 1.25], color="k", lw=0.8)
    _arrow(ax, (2.65, 1.15), (3.6, 1.15), "$x$", va="bottom")
    ax.text(1.1, 0.75, r"$U(x)$", ha="center", fontsize=12)
    ax.set_xlim(-0.3, 4.3)
    ax.set_ylim(-0.25, 1.45)
    return fig


def draw_point_on_curve(y: Callable[[np.ndarray], np.ndarray] | None = None,
                       x_range: tuple[float, float] = (-1.5, 1.5), x_mass: float = 0.6) -> Figure:
    """Textbook Fig. 5.2: a point mass sliding on a frictionless curve ``y(x)``."""
    lo = val.finite("x_range[0]", x_range[0])
    hi = val.finite("x_range[1]", x_range[1])
    if not lo < hi:
        raise ValueError(f"x_range must be increasing, got {x_range!r}")
    xm = val.in_range("x_mass", x_mass, lo, hi)
    curve = y if y is not None else (lambda x: 0.5 * np.asarray(x) ** 2)
    fig, ax = _canvas(4.6, 3.2)
    xs = np.linspace(lo, hi, 300)
    ax.plot(xs, curve(xs), color="k", lw=_LW)
    ym = float(curve(np.array(xm)))
    ax.add_patch(Circle((xm, ym), 0.07, fc="k", zorder=3))
    ax.text(xm - 0.12, ym + 0.12, "$m$", fontsize=13, ha="right")
    _arrow(ax, (xm, ym), (xm, ym - 0.55), "$mg$", va="top", ha="left")
    top = float(np.max(curve(xs)))
    _arrow(ax, (lo, -0.15), (hi + 0.2, -0.15), "$x$", va="center")
    _arrow(ax, (0, -0.15), (0, top + 0.2), "$y$", ha="right")
    ax.text(hi, float(curve(np.array(hi))), "  $y(x)$", fontsize=12, va="center")
    ax.set_xlim(lo - 0.3, hi + 0.6)
    return fig


def draw_dry_friction() -> Figure:
    """Textbook Fig. 5.5: a mass on a rough floor, held by a linear spring."""
    fig, ax = _canvas()
    ground(ax, 0.0, 0.0, 1.0, side="left")
    ground(ax, 0.0, 4.2, 0.0)
    for xs in np.arange(0.1, 4.2, 0.09):  # rough surface
        ax.plot([xs, xs + 0.045, xs + 0.09], [0, 0.03, 0], color="k", lw=0.6)
    spring(ax, (0.0, 0.5), (2.2, 0.5), coils=6)
    ax.text(1.1, 0.78, "$k$", ha="center", fontsize=12)
    block(ax, 2.2, 0.03, 0.9, 0.9)
    _arrow(ax, (2.65, 1.15), (3.6, 1.15), "$x$", va="bottom")
    _arrow(ax, (2.5, -0.12), (1.8, -0.12), "$f_r$", va="top", ha="right")
    ax.set_xlim(-0.3, 4.3)
    ax.set_ylim(-0.45, 1.45)
    return fig


def draw_stick_slip_belt() -> Figure:
    """Textbook Fig. 5.12: a mass on a spring, resting on a belt that moves with ``v0``."""
    fig, ax = _canvas(5.4, 2.6)
    ground(ax, 0.0, 0.0, 1.2, side="left")
    spring(ax, (0.0, 0.7), (2.2, 0.7), coils=6)
    ax.text(1.1, 0.98, "$k$", ha="center", fontsize=12)
    block(ax, 2.2, 0.25, 0.9, 0.9)
    r = 0.22
    for cx in (0.8, 4.4):
        ax.add_patch(Circle((cx, 0.0), r, fc="white", ec="k", lw=_LW))
        ax.add_patch(Circle((cx, 0.0), 0.03, fc="k"))
    ax.plot([0.8, 4.4], [r, r], color="k", lw=_LW)
    ax.plot([0.8, 4.4], [-r, -r], color="k", lw=_LW)
    _arrow(ax, (3.3, 0.05), (4.1, 0.05), "$v_0$", va="center", ha="left")
    _arrow(ax, (2.65, 1.35), (3.6, 1.35), "$x$", va="bottom")
    ax.set_xlim(-0.3, 4.9)
    ax.set_ylim(-0.5, 1.7)
    return fig


def draw_froude_pendulum(angle: float = 0.35) -> Figure:
    """Textbook Fig. 5.15: a pendulum whose sleeve rubs on a shaft turning at ``v0``."""
    phi = val.in_range("angle", angle, -1.2, 1.2)
    fig, ax = _canvas(3.2, 3.6)
    ax.add_patch(Circle((0, 0), 0.32, fc="0.85", ec="k", lw=_LW))  # sleeve
    ax.add_patch(Circle((0, 0), 0.2, fc="white", ec="k", lw=_LW))  # shaft
    ax.add_patch(FancyArrowPatch((0.12, 0.16), (-0.12, 0.16), connectionstyle="arc3,rad=0.6",
                                 arrowstyle="-|>", mutation_scale=9, lw=1.0))
    ax.text(0.0, 0.42, "$v_0$", ha="center", fontsize=12)
    tip = np.array([np.sin(phi), -np.cos(phi)]) * 2.0
    ax.plot([0, tip[0]], [0, tip[1]], color="k", lw=3)
    ax.add_patch(Circle(tuple(tip), 0.22, fc="0.6", ec="k", lw=_LW))
    ax.plot([0, 0], [0, -2.3], color="k", lw=0.8, ls="--")
    ax.text(0.25 * np.sin(phi / 2) + 0.05, -0.9, r"$\varphi$", fontsize=12)
    ax.text(0.05, 0.02, "$O$", fontsize=10)
    sx, sy = tip * 0.6
    ax.add_patch(Circle((sx, sy), 0.04, fc="k"))
    ax.text(sx + 0.1, sy, "$S$", fontsize=11)
    ax.set_xlim(-1.2, 1.6)
    ax.set_ylim(-2.6, 0.7)
    return fig


def draw_rotating_hoop(theta: float = 0.8) -> Figure:
    """Textbook Fig. 5.22: a bead on a circular wire turning about its vertical diameter."""
    th = val.in_range("theta", theta, -np.pi, np.pi)
    fig, ax = _canvas(3.4, 3.8)
    t = np.linspace(0, 2 * np.pi, 300)
    ax.plot(np.cos(t), np.sin(t), color="k", lw=_LW)
    ax.plot(0.25 * np.cos(t), np.sin(t), color="0.6", lw=0.8, ls="--")  # the hoop seen turning
    ax.plot([0, 0], [-1.35, 1.35], color="k", lw=0.8, ls="-.")
    bead = (np.sin(th), -np.cos(th))
    ax.plot([0, bead[0]], [0, bead[1]], color="k", lw=0.8)
    ax.add_patch(Circle(bead, 0.07, fc="k", zorder=3))
    ax.text(bead[0] + 0.1, bead[1] - 0.05, "$m$", fontsize=12)
    ax.text(0.5 * np.sin(th / 2) + 0.03, -0.42, r"$\theta$", fontsize=12)
    ax.text(-0.35 * np.sin(th) - 0.1, -0.5 * np.cos(th) + 0.15, "$r$", fontsize=12)
    ax.add_patch(FancyArrowPatch((-0.25, 1.25), (0.25, 1.25), connectionstyle="arc3,rad=0.4",
                                 arrowstyle="-|>", mutation_scale=10, lw=1.0))
    ax.text(0.3, 1.3, r"$\Omega$", fontsize=12)
    ax.set_xlim(-1.4, 1.5)
    ax.set_ylim(-1.5, 1.6)
    return fig
