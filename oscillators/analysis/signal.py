"""Reading a frequency off a simulated signal.

:func:`measured_frequency` simulates a system from a release point and takes the
frequency of its oscillation from the spacing of the upward zero crossings of ``x(t)``,
the measurement that textbook Sec. 5.4 compares with the averaging method's frequency.

Examples
--------
>>> import oscillators as osc
>>> round(measured_frequency(osc.harmonic(), cycles=5), 9)
1.0
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from oscillators.core import validate as val
from oscillators.core.events import Event
from oscillators.core.simulate import simulate
from oscillators.core.system import System

__all__ = ["measured_frequency"]


def measured_frequency(
    system: System, y0: Sequence[float] = (1.0, 0.0), cycles: int = 10
) -> float:
    """Angular frequency ``2 pi / T`` read off the upward zero crossings of ``x(t)``.

    The mean spacing of ``cycles + 1`` successive crossings of ``x = 0`` (upward) is the
    period; for a linear damped oscillator it is exactly ``2 pi / nu`` whatever the decay.

    Parameters
    ----------
    system : System
        A smooth oscillator that keeps oscillating about ``x = 0``.
    y0 : pair of float
        Initial state.
    cycles : int
        Number of periods to average over, >= 1. The integration is controlled by the
        relative error alone (``rtol = 1e-12``), so decay does not spoil the crossings.

    Examples
    --------
    >>> import oscillators as osc
    >>> round(measured_frequency(osc.linear_damped(0.1)), 9) == round(math.sqrt(0.99), 9)
    True
    """
    val.system("system", system)
    cycles = val.integer("cycles", cycles, low=1)
    y0 = val.state("y0", y0)
    if y0.ndim != 1:
        raise ValueError("y0 must be a single state (x0, v0)")
    wanted = cycles + 1
    up = Event(name="up", fn=lambda t, x, v: x, direction=1.0, terminal=wanted)
    t_end = 16 * math.pi * (cycles + 2)  # allows frequencies down to about 1/8
    tr = simulate(system, y0, t_end, events=up, n_points=2, rtol=1e-12, atol=1e-30)
    ups = tr.events["up"]
    if ups.size < wanted:
        raise ValueError(
            f"x(t) crossed zero upward only {ups.size} times by t = {t_end:.4g}: "
            "not an oscillation (or one slower than 1/8 rad per unit time)"
        )
    return 2 * math.pi * cycles / float(ups[wanted - 1] - ups[0])
