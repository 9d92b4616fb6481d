"""The limiting relaxation cycle as a waveform ``x(eta)``, ``eta = t/mu``.

:func:`relaxation_waveform` turns the slow-fast analysis of
:func:`~oscillators.asymptotics.relaxation.relaxation` into the cycle it predicts for
``mu -> oo``: two slow branches of the Lienard plane, travelled in slow time, joined by
instantaneous jumps at the folds (textbook Sec. 5.4, Fig. 5.30).

Examples
--------
>>> import oscillators as osc
>>> w = relaxation_waveform(osc.relaxation("x**2 - 1"))
>>> round(float(w.x.max()), 6)
2.0
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import sympy as sp

from oscillators.asymptotics.relaxation import RelaxationResult
from oscillators.core import validate as val
from oscillators.core.symbols import X

__all__ = ["RelaxationWaveform", "relaxation_waveform"]

Array = np.ndarray


@dataclass(frozen=True)
class RelaxationWaveform:
    """The limiting (``mu -> infinity``) relaxation cycle in the slow time ``eta = t/mu``.

    Attributes
    ----------
    eta : ndarray
        Slow time over one period, from 0 to ``period_coefficient``; each jump appears as
        two samples with the same ``eta``.
    x : ndarray
        The coordinate; the cycle starts at its largest value (the landing point of the
        jump from the lower fold).
    period_coefficient : float
        ``c`` in ``T ~ c*mu`` (the total slow time).
    jump_times : tuple of float
        The ``eta`` of the two jumps.

    Examples
    --------
    >>> from oscillators.asymptotics import relaxation, relaxation_waveform
    >>> w = relaxation_waveform(relaxation("x**2 - 1"), n=3)             # van der Pol
    >>> w.x.tolist()                          # 2 -> 1, jump to -2, -2 -> -1, jump back to 2
    [2.0, 1.5, 1.0, -2.0, -1.5, -1.0, 2.0]
    >>> round(w.period_coefficient, 6), [round(t, 6) for t in w.jump_times]   # 3 - 2 ln 2
    (1.613706, [0.806853, 1.613706])
    >>> bool(abs(w.eta[3] - w.eta[2]) < 1e-12)             # a jump takes no slow time
    True
    """

    eta: Array
    x: Array
    period_coefficient: float
    jump_times: tuple[float, float]


def relaxation_waveform(result: RelaxationResult, n: int = 200) -> RelaxationWaveform:
    """Sample the limiting relaxation cycle of a :class:`RelaxationResult`.

    Along a slow branch the first integral ``S(x) = eta + const`` gives ``eta`` as a
    function of ``x`` directly, so the branch is sampled uniformly in ``x`` (which also
    resolves the steep approach to the fold); the jumps take no slow time.

    Parameters
    ----------
    result : RelaxationResult
        From :func:`~oscillators.asymptotics.relaxation.relaxation`.
    n : int
        Samples per slow branch, >= 2.

    Examples
    --------
    >>> import math
    >>> from oscillators.asymptotics.relaxation import relaxation
    >>> w = relaxation_waveform(relaxation("x**2 - 1"), n=5)
    >>> w.x[:5].round(3).tolist(), bool(abs(w.eta[4] - (1.5 - math.log(2))) < 1e-12)
    ([2.0, 1.75, 1.5, 1.25, 1.0], True)
    """
    if not isinstance(result, RelaxationResult):
        raise ValueError(f"result must be a RelaxationResult, got {type(result).__name__}")
    n = val.integer("n", n, low=2)
    slow = sp.lambdify(X, result.slow_integral, modules="numpy")
    etas, xs, jumps = [], [], []
    offset = 0.0
    for branch in result.branches:
        x = np.linspace(float(branch.start), float(branch.end), n)
        s = np.asarray(slow(x), dtype=float)
        etas.append(offset + (s - s[0]))
        xs.append(x)
        offset += float(branch.duration)
        jumps.append(offset)
    eta = np.concatenate([*etas, [offset]])
    x = np.concatenate([*xs, [float(result.branches[0].start)]])
    return RelaxationWaveform(
        eta=eta, x=x, period_coefficient=float(result.period_coefficient),
        jump_times=(jumps[0], jumps[1]),
    )
