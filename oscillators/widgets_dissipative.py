"""Interactive explorers for the dissipative oscillators (textbook Section 5.2).

Same pattern as :mod:`oscillators.widgets`: a pure drawing function that returns a
matplotlib figure, and a thin ipywidgets wrapper that redraws when a slider moves. In the
static HTML the chapter shows the drawing for the default values; run the notebook in
JupyterLab or Colab to move the sliders.

* :func:`damped_pendulum_explorer` -- the damping ratio of the pendulum (Fig. 5.8);
* :func:`draw_coulomb`, :func:`coulomb_explorer` -- ``f0/k`` and the release point of the
  Coulomb oscillator (Figs. 5.9-5.10);
* :func:`draw_turbulent`, :func:`turbulent_explorer` -- ``alpha`` and the release point
  under quadratic damping, linear spring or pendulum (Figs. 5.11, 5.27).

Examples
--------
>>> import matplotlib
>>> matplotlib.use("Agg")
>>> fig = draw_coulomb(0.5, -3.3)
>>> [ax.get_xlabel() for ax in fig.axes]
['$x$', '$x$']
"""

from __future__ import annotations

from typing import Any

import matplotlib.pyplot as plt
import numpy as np
import sympy as sp
from matplotlib.figure import Figure

from . import _validate as val
from ._explorer import explorer
from .dissipative_plots import (
    coulomb_energy_diagram,
    coulomb_phase_diagram,
    damped_pendulum_figure,
    turning_point_staircase,
)
from .models import turbulent
from .nonsmooth import coulomb, coulomb_turning_points, turbulent_turning_points
from .simulate import simulate

__all__ = [
    "coulomb_explorer",
    "damped_pendulum_explorer",
    "draw_coulomb",
    "draw_turbulent",
    "turbulent_explorer",
]


def draw_coulomb(c0: float, x0: float) -> Figure:
    """Energy construction (left) and half circles with a simulation (right), Coulomb.

    Parameters
    ----------
    c0 : float
        ``f0/k``, > 0.
    x0 : float
        Release point (at rest), outside the sticky zone: ``|x0| > c0``.
    """
    c0, x0 = val.positive("c0", c0), val.finite("x0", x0)
    if abs(x0) <= c0:
        raise ValueError(f"x0 must lie outside the sticky zone |x| <= c0 = {c0:g}: the mass "
                         f"released at {x0:g} never moves")
    seq = coulomb_turning_points(x0, c0)
    tr = coulomb(c0).integrate((x0, 0.0), np.pi * (seq.half_vibrations + 0.5), n_points=801)
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4))
    coulomb_energy_diagram(seq, ax=left)
    coulomb_phase_diagram(seq, ax=right, trajectory=tr)
    fig.suptitle(f"$f_0/k = {c0:g}$, $x_0 = {x0:g}$: {seq.half_vibrations} half vibrations, "
                 f"rest at $x = {seq.rest_position:.3g}$", fontsize=10)
    fig.tight_layout()
    return fig


def draw_turbulent(alpha: float, x0: float, potential: str = "linear", n: int = 8) -> Figure:
    """The ``U*_+-`` staircase (left) and the simulated motion with its turning points (right).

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
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4))
    var = "x" if potential == "linear" else "varphi"
    turning_point_staircase(seq, ax=left, variable=var)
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
    fig.suptitle(rf"$\alpha = {alpha:g}$, released from ${x0:g}$ ({potential})", fontsize=10)
    fig.tight_layout()
    return fig


def damped_pendulum_explorer(delta: float = 0.1) -> Any:
    """A slider for Lehr's damping ratio; redraws :func:`damped_pendulum_figure`.

    Returns the widget box; its ``children[-1]`` is the output area.
    """
    import ipywidgets as w

    return explorer(lambda d: damped_pendulum_figure(d, n_starts=6, t_end=30.0, density=0.5),
                    [w.FloatSlider(value=delta, min=0.0, max=1.5, step=0.05, description="δ")])


def coulomb_explorer(c0: float = 0.5, x0: float = -4.2) -> Any:
    """Sliders for ``f0/k`` and the release point; redraws :func:`draw_coulomb`.

    Returns the widget box; its ``children[-1]`` is the output area.
    """
    import ipywidgets as w

    return explorer(draw_coulomb,
                    [w.FloatSlider(value=c0, min=0.05, max=1.5, step=0.05, description="f0/k"),
                     w.FloatSlider(value=x0, min=-6.0, max=6.0, step=0.1, description="x0")])


def turbulent_explorer(alpha: float = 1.0, x0: float = -3.0, potential: str = "linear") -> Any:
    """Sliders for ``alpha`` and the release point, and the potential; redraws
    :func:`draw_turbulent`.

    Returns the widget box; its ``children[-1]`` is the output area.
    """
    import ipywidgets as w

    controls = [w.FloatSlider(value=alpha, min=0.1, max=3.0, step=0.1, description="α"),
                w.FloatSlider(value=x0, min=-3.1, max=3.1, step=0.05, description="x0"),
                w.Dropdown(options=["linear", "pendulum"], value=potential, description="U")]
    return explorer(draw_turbulent, controls)
