"""Schematic drawings of the conservative models, and the primitives of every sketch.

Each ``draw_*`` function draws one model and returns its figure: the mass-spring oscillator
(textbook Fig. 5.1), a point mass on a curve (Fig. 5.2) and the bead on a rotating hoop
(Fig. 5.22); pass ``ax`` to draw into existing axes (their aspect is set equal and their
frame turned off). The primitives (:func:`spring`, :func:`ground`, :func:`block`) take the
axes as first argument and are public so that other drawings can reuse them, as the
sketches of the friction models in :mod:`oscillators.figures.friction_sketches` do.

Examples
--------
>>> import matplotlib
>>> matplotlib.use("Agg")
>>> fig = draw_mass_spring()
>>> len(fig.axes)
1
>>> import matplotlib.pyplot as plt
>>> plt.close("all")
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import Circle, FancyArrowPatch, Rectangle

from oscillators.core import validate as val
from oscillators.figures._axes import axes

__all__ = [
    "block",
    "draw_mass_spring",
    "draw_point_on_curve",
    "draw_rotating_hoop",
    "ground",
    "spring",
]

LINE_WIDTH = 1.6


def canvas(ax: Axes | None, width: float = 5.0, height: float = 2.4) -> tuple[Figure, Axes]:
    """The axes of a sketch (a new figure ``width x height``): equal aspect, no frame."""
    fig, ax = axes(ax, figsize=(width, height))
    ax.set_aspect("equal")
    ax.axis("off")
    return fig, ax


def spring(ax: Axes, start: tuple[float, float], end: tuple[float, float], *,
           coils: int = 6, width: float = 0.15, lead: float = 0.15, **style) -> None:
    """Draw a zig-zag spring from ``start`` to ``end`` (with straight leads at both ends).

    Parameters
    ----------
    ax : Axes
        Draw into this axes.
    start, end : (float, float)
        The end points of the spring.
    coils : int
        Number of coils (>= 1); each has two zig-zag corners.
    width : float
        Distance of the corners from the axis of the spring, > 0.
    lead : float
        Length of the straight piece at each end; ``start`` and ``end`` must be more than
        two leads apart.
    **style
        Passed to ``plot`` (default: black, line width 1.6).

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots()
    >>> spring(ax, (0, 0), (2, 0), coils=5)
    >>> x, y = ax.lines[0].get_data()
    >>> len(x), float(x[0]), float(x[-1]), float(max(y))   # 2 x 5 corners and 4 lead points
    (14, 0.0, 2.0, 0.15)
    >>> plt.close("all")
    """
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
    ax.plot(pts[:, 0], pts[:, 1], color=style.pop("color", "k"), lw=style.pop("lw", LINE_WIDTH),
            **style)


def ground(ax: Axes, x0: float, x1: float, y: float, *, side: str = "below",
           hatch_step: float = 0.12, depth: float = 0.1) -> None:
    """Draw a hatched ground line (or a wall, with ``side="left"``/``"right"``).

    Parameters
    ----------
    ax : Axes
        Draw into this axes.
    x0, x1, y : float
        A floor (ceiling) from ``x0`` to ``x1`` at height ``y``; for a wall, the wall stands
        at ``x = x0`` and runs from height ``x1`` to ``y``.
    side : {"below", "above", "left", "right"}
        The side of the hatching: below a floor, above a ceiling, left or right of a wall.
    hatch_step, depth : float
        Spacing and depth of the hatch strokes.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots()
    >>> ground(ax, 0.0, 1.0, 0.0)                       # a floor: the line and 9 strokes
    >>> len(ax.lines)
    10
    >>> ground(ax, 0.0, 0.0, 1.0, side="left")         # a wall at x = 0 from y = 0 to 1
    >>> [float(v) for v in ax.lines[10].get_xdata()]
    [0.0, 0.0]
    >>> plt.close("all")
    """
    if side not in ("below", "above", "left", "right"):
        raise ValueError(f"side must be 'below', 'above', 'left' or 'right', got {side!r}")
    if side in ("below", "above"):
        ax.plot([x0, x1], [y, y], color="k", lw=LINE_WIDTH)
        sgn = -1 if side == "below" else 1
        for xs in np.arange(x0, x1, hatch_step):
            ax.plot([xs, xs + depth], [y + sgn * depth, y], color="k", lw=0.8)
    else:  # a vertical wall at x = x0 from y = x1 ... y
        lo, hi = sorted((x1, y))
        ax.plot([x0, x0], [lo, hi], color="k", lw=LINE_WIDTH)
        sgn = -1 if side == "left" else 1
        for ys in np.arange(lo, hi, hatch_step):
            ax.plot([x0 + sgn * depth, x0], [ys, ys + depth], color="k", lw=0.8)


def block(ax: Axes, x: float, y: float, w: float, h: float, label: str = "m") -> None:
    """Draw a block with its lower-left corner at ``(x, y)`` and a label in the middle.

    Parameters
    ----------
    ax : Axes
        Draw into this axes.
    x, y : float
        The lower-left corner.
    w, h : float
        Width and height.
    label : str
        A TeX label written in the middle (as ``$label$``); empty for none.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots()
    >>> block(ax, 1.0, 0.0, 0.9, 0.9, label="M")
    >>> ax.patches[0].get_xy(), ax.texts[0].get_text()
    ((1.0, 0.0), '$M$')
    >>> plt.close("all")
    """
    ax.add_patch(Rectangle((x, y), w, h, fc="0.85", ec="k", lw=LINE_WIDTH))
    if label:
        ax.text(x + w / 2, y + h / 2, f"${label}$", ha="center", va="center", fontsize=13)


def arrow(ax: Axes, p0: tuple[float, float], p1: tuple[float, float], text: str = "",
          **kw) -> None:
    ax.add_patch(FancyArrowPatch(p0, p1, arrowstyle="-|>", mutation_scale=12, lw=1.2,
                                 color=kw.pop("color", "k")))
    if text:
        ax.text(p1[0], p1[1], text, fontsize=12, **kw)


def draw_mass_spring(*, ax: Axes | None = None) -> Figure:
    """Textbook Fig. 5.1: a mass on a frictionless floor held by a nonlinear spring.

    Parameters
    ----------
    ax : Axes, optional
        Draw into this axes instead of a new figure.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> fig = draw_mass_spring()
    >>> [t.get_text() for t in fig.axes[0].texts]
    ['$m$', '$x$', '$U(x)$']
    >>> import matplotlib.pyplot as plt
    >>> plt.close("all")
    """
    fig, ax = canvas(ax)
    ground(ax, 0.0, 0.0, 1.0, side="left")
    ground(ax, 0.0, 4.2, 0.0)
    spring(ax, (0.0, 0.45), (2.2, 0.45), coils=7)
    block(ax, 2.2, 0.0, 0.9, 0.9)
    ax.plot([2.65, 2.65], [0.95, 1.25], color="k", lw=0.8)
    arrow(ax, (2.65, 1.15), (3.6, 1.15), "$x$", va="bottom")
    ax.text(1.1, 0.75, r"$U(x)$", ha="center", fontsize=12)
    ax.set_xlim(-0.3, 4.3)
    ax.set_ylim(-0.25, 1.45)
    return fig


def draw_point_on_curve(y: Callable[[np.ndarray], np.ndarray] | None = None,
                        x_range: tuple[float, float] = (-1.5, 1.5), x_mass: float = 0.6, *,
                        ax: Axes | None = None) -> Figure:
    """Textbook Fig. 5.2: a point mass sliding on a frictionless curve ``y(x)``.

    Parameters
    ----------
    y : callable, optional
        The curve ``y(x)`` (vectorised; default the parabola ``x^2/2``).
    x_range : (float, float)
        The stretch of the curve drawn, increasing.
    x_mass : float
        Where the mass sits, inside ``x_range``.
    ax : Axes, optional
        Draw into this axes instead of a new figure.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import numpy as np
    >>> fig = draw_point_on_curve(np.cosh, (-1.0, 1.0), x_mass=0.5)
    >>> mass = fig.axes[0].patches[0]
    >>> float(mass.center[1]) == float(np.cosh(0.5))
    True
    >>> import matplotlib.pyplot as plt
    >>> plt.close("all")
    """
    lo = val.finite("x_range[0]", x_range[0])
    hi = val.finite("x_range[1]", x_range[1])
    if not lo < hi:
        raise ValueError(f"x_range must be increasing, got {x_range!r}")
    xm = val.in_range("x_mass", x_mass, lo, hi)
    curve = y if y is not None else (lambda x: 0.5 * np.asarray(x) ** 2)
    fig, ax = canvas(ax, 4.6, 3.2)
    xs = np.linspace(lo, hi, 300)
    ax.plot(xs, curve(xs), color="k", lw=LINE_WIDTH)
    ym = float(curve(np.array(xm)))
    ax.add_patch(Circle((xm, ym), 0.07, fc="k", zorder=3))
    ax.text(xm - 0.12, ym + 0.12, "$m$", fontsize=13, ha="right")
    arrow(ax, (xm, ym), (xm, ym - 0.55), "$mg$", va="top", ha="left")
    top = float(np.max(curve(xs)))
    arrow(ax, (lo, -0.15), (hi + 0.2, -0.15), "$x$", va="center")
    arrow(ax, (0, -0.15), (0, top + 0.2), "$y$", ha="right")
    ax.text(hi, float(curve(np.array(hi))), "  $y(x)$", fontsize=12, va="center")
    ax.set_xlim(lo - 0.3, hi + 0.6)
    return fig


def draw_rotating_hoop(theta: float = 0.8, *, ax: Axes | None = None) -> Figure:
    """Textbook Fig. 5.22: a bead on a circular wire turning about its vertical diameter.

    Parameters
    ----------
    theta : float
        The angle of the bead from the bottom of the hoop, in ``[-pi, pi]``.
    ax : Axes, optional
        Draw into this axes instead of a new figure.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> fig = draw_rotating_hoop(theta=0.0)
    >>> bead = fig.axes[0].patches[0]                    # at the bottom of the unit hoop
    >>> [float(c) for c in bead.center]
    [0.0, -1.0]
    >>> import matplotlib.pyplot as plt
    >>> plt.close("all")
    """
    th = val.in_range("theta", theta, -np.pi, np.pi)
    fig, ax = canvas(ax, 3.4, 3.8)
    t = np.linspace(0, 2 * np.pi, 300)
    ax.plot(np.cos(t), np.sin(t), color="k", lw=LINE_WIDTH)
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
