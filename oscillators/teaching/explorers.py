"""Interactive explorers for live notebooks (ipywidgets).

Each explorer is a thin widget around a drawing function of :mod:`oscillators.figures`:
it redraws that figure when a slider moves. In the static HTML a chapter shows the
drawing for the default values; run the notebook in JupyterLab or Colab to move the
sliders.

Examples
--------
>>> import matplotlib
>>> matplotlib.use("Agg")
>>> import inspect
>>> list(inspect.signature(duffing_explorer).parameters)
['eps', 'a', 'order', 't_end']
"""

from __future__ import annotations

from typing import Any

from oscillators.asymptotics.relaxation import RelaxationResult, relaxation
from oscillators.figures.asymptotic_comparison import (
    draw_envelope_comparison,
    draw_relaxation_comparison,
)
from oscillators.figures.coulomb import draw_coulomb
from oscillators.figures.damped_pendulum import draw_damped_pendulum
from oscillators.figures.duffing import draw_duffing_comparison
from oscillators.figures.hoop import draw_hoop
from oscillators.figures.limit_cycles import draw_van_der_pol
from oscillators.figures.staircase import draw_turbulent
from oscillators.figures.stick_slip import draw_stick_slip
from oscillators.teaching._explorer import explorer

__all__ = [
    "coulomb_explorer",
    "damped_pendulum_explorer",
    "duffing_explorer",
    "envelope_explorer",
    "hoop_explorer",
    "relaxation_explorer",
    "stick_slip_explorer",
    "turbulent_explorer",
    "van_der_pol_explorer",
]

def duffing_explorer(eps: float = 0.5, a: float = 1.0, order: int = 1,
                     t_end: float = 60.0) -> Any:
    """Sliders for ε, a and the order; redraws :func:`draw_duffing_comparison`.

    Returns the widget box; its ``children[-1]`` is the output area.
    """
    import ipywidgets as w

    controls = [w.FloatSlider(value=eps, min=-0.9, max=2.0, step=0.05, description="ε"),
                w.FloatSlider(value=a, min=0.1, max=1.0, step=0.05, description="a"),
                w.IntSlider(value=order, min=0, max=6, description="order")]
    # a ValueError: e.g. a softening spring above its separatrix
    return explorer(lambda e, a_, n: draw_duffing_comparison(e, a_, order=n, t_end=t_end),
                    controls, failure="no periodic solution")


def hoop_explorer(omega: float = 2.0) -> Any:
    """A slider for the spin rate ω of the hoop; redraws :func:`draw_hoop`."""
    import ipywidgets as w

    return explorer(draw_hoop,
                    [w.FloatSlider(value=omega, min=0.0, max=3.0, step=0.05, description="ω")])


def envelope_explorer(
    f: Any = "(1 - x**2)*v", eps: float = 0.1, a0: float = 4.0
) -> Any:
    """Sliders for ``eps`` and ``a0``; redraws :func:`draw_envelope_comparison`.

    Returns the widget box; its ``children[-1]`` is the output area.
    """
    import ipywidgets as w

    controls = [w.FloatSlider(value=eps, min=0.01, max=1.0, step=0.01, description="ε"),
                w.FloatSlider(value=a0, min=0.1, max=5.0, step=0.05, description="a₀")]
    return explorer(lambda e, a: draw_envelope_comparison(f, e, a), controls)


def relaxation_explorer(phi: Any = "x**2 - 1", mu: float = 10.0) -> Any:
    """A logarithmic slider for ``mu`` (1 to 1000); redraws :func:`draw_relaxation_comparison`.

    Returns the widget box; its ``children[-1]`` is the output area.
    """
    import ipywidgets as w

    result = phi if isinstance(phi, RelaxationResult) else relaxation(phi)
    return explorer(lambda m: draw_relaxation_comparison(result, m),
                    [w.FloatLogSlider(value=mu, base=10, min=0, max=3, step=0.05,
                                      description="μ")])


def damped_pendulum_explorer(delta: float = 0.1) -> Any:
    """A slider for Lehr's damping ratio; redraws :func:`draw_damped_pendulum`.

    Returns the widget box; its ``children[-1]`` is the output area.
    """
    import ipywidgets as w

    return explorer(lambda d: draw_damped_pendulum(d, n_starts=6, t_end=30.0, density=0.5),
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


def van_der_pol_explorer(mu: float = 1.0, x0: float = 4.0) -> Any:
    """Sliders for ``mu`` (log scale) and the start ``x0``; redraws :func:`draw_van_der_pol`.

    Returns the widget box; its ``children[-1]`` is the output area.
    """
    import ipywidgets as w

    controls = [w.FloatLogSlider(value=mu, base=10, min=-2, max=1.5, step=0.05, description="μ"),
                w.FloatSlider(value=x0, min=0.1, max=5.0, step=0.1, description="x(0)")]
    return explorer(lambda m, x: draw_van_der_pol(m, start=(x, 0.0)), controls)


def stick_slip_explorer(v0: float = 0.5, delta: float = 0.01) -> Any:
    """Sliders for the belt speed ``v0`` and the damping ``delta``; redraws
    :func:`draw_stick_slip`. Returns the widget box; ``children[-1]`` is the output."""
    import ipywidgets as w

    controls = [w.FloatSlider(value=v0, min=0.05, max=1.5, step=0.05, description="v0"),
                w.FloatSlider(value=delta, min=0.0, max=0.2, step=0.005, description="δ",
                              readout_format=".3f")]
    # NoCycleError is a ValueError
    return explorer(draw_stick_slip, controls, failure="no stick-slip cycle")
