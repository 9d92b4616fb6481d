"""A limit cycle followed over a parameter, and van der Pol's small-mu period series.

* :func:`cycle_family` follows the limit cycle of ``make_system(p)`` over a range of ``p``
  (period, largest and smallest ``x``), each cycle started from the previous one, so that
  a chapter can set the asymptotic formulas of textbook Sec. 5.4 against the exact cycles;
* :func:`vdp_period_series` is the small-``mu`` expansion of van der Pol's period,
  ``T/2pi = 1 + mu**2/16 - 5 mu**4/3072`` (Lindstedt-Poincare to fourth order; the
  large-``mu`` side is
  :meth:`~oscillators.asymptotics.relaxation.RelaxationResult.period`).

Examples
--------
>>> import oscillators as osc
>>> fam = cycle_family(osc.van_der_pol, [0.1, 1.0])
>>> [round(float(p), 6) for p in fam.period]
[6.287111, 6.663287]
>>> round(vdp_period_series(0.1), 6)
6.287111
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from oscillators.analysis.cycles import limit_cycle
from oscillators.asymptotics.relaxation import AsymptoticRangeWarning
from oscillators.core import validate as val
from oscillators.core.system import System

__all__ = ["SMALL_MU_LIMIT", "SMALL_MU_MAX", "CycleFamily", "cycle_family", "vdp_period_series"]

Array = np.ndarray


#: Largest ``mu`` for which :func:`vdp_period_series` is used without a warning (its
#: relative error is about 1 % there, and it grows like ``mu**6``).
SMALL_MU_MAX = 2.0

#: Largest ``mu`` accepted by :func:`vdp_period_series`: the series runs in powers of
#: ``mu**2 / 16``, which reaches 1 at ``mu = 4``; beyond it the truncated series is no
#: approximation at all (at ``mu = 10`` it gives a negative period).
SMALL_MU_LIMIT = 4.0


@dataclass(frozen=True)
class CycleFamily:
    """Limit cycles of a one-parameter family of oscillators (see :func:`cycle_family`).

    Attributes
    ----------
    parameter : ndarray
        The parameter values, in the order given.
    period : ndarray
        The period of the cycle at each value.
    amplitude : ndarray
        The largest ``x`` on the cycle.
    x_min : ndarray
        The smallest ``x`` on the cycle (``-amplitude`` for odd-symmetric systems).
    name : str
        The parameter's name, for labels.

    Examples
    --------
    >>> import oscillators as osc
    >>> from oscillators.asymptotics import cycle_family, vdp_period_series
    >>> fam = cycle_family(osc.van_der_pol, [0.1, 0.5])
    >>> fam.name, fam.parameter.tolist(), bool((fam.x_min == -fam.amplitude).all())
    ('mu', [0.1, 0.5], True)
    >>> [f"{e:.1e}" for e in fam.relative_error(vdp_period_series(fam.parameter))]
    ['4.9e-10', '7.1e-06']
    >>> fam.relative_error(2.0, of="amplitude").round(5).tolist()      # the amplitude -> 2
    [-5e-05, -0.00124]
    """

    parameter: Array
    period: Array
    amplitude: Array
    x_min: Array
    name: str

    def relative_error(self, estimate: Any, of: str = "period") -> Array:
        """``(estimate - measured) / measured`` for ``of`` = ``"period"`` or ``"amplitude"``.

        ``estimate`` is an array over the parameter values, or a single number.
        """
        if of not in ("period", "amplitude"):
            raise ValueError(f"of must be 'period' or 'amplitude', got {of!r}")
        measured = getattr(self, of)
        try:
            est = np.broadcast_to(np.asarray(estimate, dtype=float), measured.shape)
        except (TypeError, ValueError):
            raise ValueError(
                f"estimate must be a number or an array of shape {measured.shape}, "
                f"got {estimate!r}"
            ) from None
        return (est - measured) / measured


def cycle_family(
    make_system: Callable[[float], System],
    values: Sequence[float] | Array,
    *,
    guess: float | None = None,
    rtol: float = 1e-10,
    name: str = "mu",
) -> CycleFamily:
    """Follow the limit cycle of ``make_system(p)`` through the parameter values.

    Each cycle is found by :func:`~oscillators.analysis.cycles.limit_cycle` (which picks the method
    itself, from weakly nonlinear to stiff relaxation oscillations); the search at each
    value starts from the amplitude found at the previous one, so give the values in a
    monotone order.

    Parameters
    ----------
    make_system : callable
        ``p -> System``, e.g. :func:`oscillators.van_der_pol`.
    values : sequence of float
        Parameter values (at least one, finite).
    guess : float, optional
        Starting amplitude for the first value (default: that of ``limit_cycle``).
    rtol : float
        Integration tolerance passed to ``limit_cycle``; the periods are accurate to
        about this relative error.
    name : str
        Name of the parameter, for labels.

    Returns
    -------
    CycleFamily

    Raises
    ------
    ValueError
        For bad input, or (as :class:`~oscillators.analysis.cycles.NoCycleError`) when a value has
        no limit cycle near the previous one.

    Examples
    --------
    >>> import oscillators as osc
    >>> fam = cycle_family(osc.van_der_pol, [10.0, 100.0])
    >>> [round(float(p), 4) for p in fam.period], [round(float(a), 4) for a in fam.amplitude]
    ([19.0784, 162.8371], [2.0143, 2.0013])
    """
    if not callable(make_system):
        raise ValueError(f"make_system must be callable p -> System, got {make_system!r}")
    try:
        params = np.atleast_1d(np.asarray(values, dtype=float))
    except (TypeError, ValueError):
        raise ValueError(f"values must be a sequence of numbers, got {values!r}") from None
    if params.ndim != 1 or params.size == 0 or not np.all(np.isfinite(params)):
        raise ValueError(
            f"values must be a non-empty 1-D sequence of finite numbers, got {values!r}"
        )
    rtol = val.in_range("rtol", rtol, 1e-14, 1e-3)
    if guess is not None:
        guess = val.finite("guess", guess)
    periods, highs, lows = [], [], []
    for p in params:
        system = val.system(f"make_system({float(p)!r})", make_system(float(p)))
        cycle = limit_cycle(system, guess=guess, rtol=rtol)
        periods.append(cycle.period)
        lows.append(cycle.x_range[0])
        highs.append(cycle.x_range[1])
        guess = cycle.point[0]
    return CycleFamily(
        parameter=params,
        period=np.array(periods),
        amplitude=np.array(highs),
        x_min=np.array(lows),
        name=str(name),
    )


def vdp_period_series(mu: Any, order: int = 2) -> Array | float:
    """Small-``mu`` period of van der Pol's limit cycle, ``x'' + x + mu (x^2 - 1) x' = 0``.

    ``T = 2 pi (1 + mu**2/16 - 5 mu**4/3072)`` (``order=2``), or ``2 pi (1 + mu**2/16)``
    (``order=1``); ``order=0`` is ``2 pi``. Warns with
    :class:`~oscillators.asymptotics.relaxation.AsymptoticRangeWarning` for
    ``2 < mu <= 4`` (:data:`SMALL_MU_MAX` < mu <= :data:`SMALL_MU_LIMIT`), where it is
    only inaccurate; refuses ``mu > 4``, where the expansion parameter ``mu**2 / 16``
    exceeds 1 and the truncated series means nothing.

    Parameters
    ----------
    mu : float or array
        ``0 <= mu <= 4``.
    order : int
        Number of correction terms, 0, 1 or 2.

    Raises
    ------
    ValueError
        For ``mu`` outside ``[0, 4]`` or not finite, or ``order`` not 0, 1 or 2.

    Examples
    --------
    >>> round(vdp_period_series(0.5) / (2 * math.pi), 8)
    1.01552327
    """
    order = val.integer("order", order, low=0)
    if order > 2:
        raise ValueError(f"order must be 0, 1 or 2, got {order}")
    m = val.real_array("mu", mu)
    if not np.all(np.isfinite(m)) or np.any(m < 0):
        raise ValueError(f"mu must be finite and >= 0, got {mu!r}")
    if np.any(m > SMALL_MU_LIMIT):
        raise ValueError(
            f"mu must be <= {SMALL_MU_LIMIT:g} for the small-mu period series, got "
            f"mu = {np.max(m):g}: the series runs in powers of mu**2/16, which exceeds 1 "
            "there (use RelaxationResult.period or limit_cycle for larger mu)"
        )
    if np.any(m > SMALL_MU_MAX):
        warnings.warn(
            f"the small-mu period series is used at mu = {np.max(m):g} > {SMALL_MU_MAX:g}, "
            "outside its range",
            AsymptoticRangeWarning,
            stacklevel=2,
        )
    coefficients = (1.0, 1.0 / 16.0, -5.0 / 3072.0)[: order + 1]
    out = 2 * math.pi * sum(c * m ** (2 * k) for k, c in enumerate(coefficients))
    out = np.asarray(out, dtype=float)
    return float(out) if out.ndim == 0 else out
