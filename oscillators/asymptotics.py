"""Numerical companions of the asymptotic results of textbook Sec. 5.4.

The averaging method (small parameter) and the slow–fast analysis (large parameter) give
limit-cycle amplitudes and periods as formulas; this module measures the same quantities
on the exact equations so that a chapter can say *how good* the formulas are:

* :func:`cycle_family` follows the limit cycle of ``make_system(p)`` over a range of ``p``
  (period, largest and smallest ``x``), each cycle started from the previous one;
* :func:`vdp_period_series` is the small-``mu`` expansion of van der Pol's period,
  ``T/2pi = 1 + mu**2/16 - 5 mu**4/3072`` (a Lindstedt–Poincaré expansion carried to fourth
  order; the large-``mu`` side is :meth:`RelaxationResult.period`);
* :func:`relaxation_system` builds ``x'' + x + mu*phi(x)*x' = 0`` from the same ``phi``
  that :func:`~oscillators.relaxation.relaxation` analyses;
* :func:`relaxation_waveform` turns that analysis into the limiting cycle ``x(eta)``,
  ``eta = t/mu``: two slow branches joined by instantaneous jumps;
* :func:`envelope_comparison` sets the amplitude law of the averaging method against the
  maxima of a simulated ``x(t)``;
* :func:`measured_frequency` reads the frequency of a decaying or growing oscillation off
  its upward zero crossings.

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

import dataclasses
import math
import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import sympy as sp

from . import _validate
from .averaging import AveragingResult, averaging
from .cycles import limit_cycle
from .lindstedt import X
from .models import lienard_system, weakly_nonlinear
from .relaxation import AsymptoticRangeWarning, RelaxationResult, relaxation
from .simulate import Event, simulate
from .systems import System

__all__ = [
    "CycleFamily",
    "EnvelopeComparison",
    "RelaxationWaveform",
    "cycle_family",
    "envelope_comparison",
    "measured_frequency",
    "relaxation_system",
    "relaxation_waveform",
    "vdp_period_series",
]

Array = np.ndarray

#: Largest ``mu`` for which :func:`vdp_period_series` is used without a warning (its
#: relative error is about 1 % there, and it grows like ``mu**6``).
SMALL_MU_MAX = 2.0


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

    Each cycle is found by :func:`~oscillators.cycles.limit_cycle` (which picks the method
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
        For bad input, or (as :class:`~oscillators.cycles.NoCycleError`) when a value has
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
    rtol = _validate.in_range("rtol", rtol, 1e-14, 1e-3)
    if guess is not None:
        guess = _validate.finite("guess", guess)
    periods, highs, lows = [], [], []
    for p in params:
        system = make_system(float(p))
        if not isinstance(system, System):
            raise ValueError(f"make_system must return a System, got {type(system).__name__}")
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
    :class:`~oscillators.relaxation.AsymptoticRangeWarning` for ``mu > 2``.

    Parameters
    ----------
    mu : float or array
        ``mu >= 0``.
    order : int
        Number of correction terms, 0, 1 or 2.

    Examples
    --------
    >>> round(vdp_period_series(0.5) / (2 * math.pi), 8)
    1.01552327
    """
    order = _validate.integer("order", order, low=0)
    if order > 2:
        raise ValueError(f"order must be 0, 1 or 2, got {order}")
    m = _validate.real_array("mu", mu)
    if not np.all(np.isfinite(m)) or np.any(m < 0):
        raise ValueError(f"mu must be finite and >= 0, got {mu!r}")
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


def relaxation_system(phi: Any, mu: float) -> System:
    """The oscillator ``x'' + x + mu*phi(x)*x' = 0`` for a polynomial ``phi``.

    ``phi`` is given as for :func:`~oscillators.relaxation.relaxation` (van der Pol:
    ``"x**2 - 1"``; textbook Exercise 5.12: ``"-(1 + x - x**2)"``). The system carries
    ``params={"mu": mu}`` and the stiffness hint ``max(1, mu)``, so that
    :func:`~oscillators.cycles.limit_cycle` integrates it in Liénard coordinates when
    ``mu`` is large.

    Parameters
    ----------
    phi : str or sympy expression
        A polynomial in ``x`` accepted by ``relaxation``.
    mu : float
        ``mu > 0``.

    Examples
    --------
    >>> s = relaxation_system("-(1 + x - x**2)", 10.0)
    >>> float(s.accel(1.0, 1.0)), s.params
    (9.0, {'mu': 10.0})
    """
    mu = _validate.positive("mu", mu)
    result = phi if isinstance(phi, RelaxationResult) else relaxation(phi)
    system = lienard_system(mu * result.phi, X, stiffness=max(1.0, mu))
    equation = rf"\ddot x + x + {mu:g}\left({sp.latex(result.phi)}\right)\dot x = 0"
    return dataclasses.replace(
        system, name="relaxation oscillator", params={"mu": mu}, equation=equation
    )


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
        From :func:`~oscillators.relaxation.relaxation`.
    n : int
        Samples per slow branch, >= 2.

    Examples
    --------
    >>> w = relaxation_waveform(relaxation("x**2 - 1"), n=5)
    >>> w.x[:5].round(3).tolist(), bool(abs(w.eta[4] - (1.5 - math.log(2))) < 1e-12)
    ([2.0, 1.75, 1.5, 1.25, 1.0], True)
    """
    if not isinstance(result, RelaxationResult):
        raise ValueError(f"result must be a RelaxationResult, got {type(result).__name__}")
    n = _validate.integer("n", n, low=2)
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
    if not isinstance(system, System):
        raise ValueError(f"system must be a System, got {type(system).__name__}")
    cycles = _validate.integer("cycles", cycles, low=1)
    y0 = _validate.state("y0", y0)
    if y0.ndim != 1:
        raise ValueError("y0 must be a single state (x0, v0)")
    wanted = cycles + 1
    up = Event("up", lambda t, x, v: x, direction=1.0, terminal=wanted)
    t_end = 16 * math.pi * (cycles + 2)  # allows frequencies down to about 1/8
    tr = simulate(system, y0, t_end, events=up, n_points=2, rtol=1e-12, atol=1e-30)
    ups = tr.events["up"]
    if ups.size < wanted:
        raise ValueError(
            f"x(t) crossed zero upward only {ups.size} times by t = {t_end:.4g}: "
            "not an oscillation (or one slower than 1/8 rad per unit time)"
        )
    return 2 * math.pi * cycles / float(ups[wanted - 1] - ups[0])


@dataclass(frozen=True)
class EnvelopeComparison:
    """A simulation of ``x'' + x = eps*f(x, x')`` beside its averaged amplitude.

    Attributes
    ----------
    eps, a0 : float
        The small parameter and the start ``(a0, 0)``.
    t, x : ndarray
        The simulated motion.
    envelope : ndarray
        The amplitude ``a(eps*t)`` of the averaging method at the times ``t``.
    peak_times, peaks : ndarray
        Times and values of the maxima of ``x(t)`` (the start included).
    peak_envelope : ndarray
        ``a(eps*t)`` at the peak times.
    max_deviation : float
        ``max |peaks - peak_envelope|``; first-order averaging makes it ``O(eps)``.
    averaged : AveragingResult
        The amplitude and frequency equations that were used.
    """

    eps: float
    a0: float
    t: Array
    x: Array
    envelope: Array
    peak_times: Array
    peaks: Array
    peak_envelope: Array
    max_deviation: float
    averaged: AveragingResult


def envelope_comparison(
    f: Any = "(1 - x**2)*v", eps: float = 0.1, a0: float = 4.0, t_end: float | None = None,
    *, n_points: int | None = None,
) -> EnvelopeComparison:
    """Simulate ``x'' + x = eps*f(x, x')`` from ``(a0, 0)`` and average it (Eq. (5.31)).

    Parameters
    ----------
    f : str, sympy expression or callable
        The perturbation, as for :func:`~oscillators.averaging.averaging` (default: van der
        Pol's ``(1 - x**2)*v``).
    eps : float
        ``eps > 0``.
    a0 : float
        Initial amplitude, > 0.
    t_end : float, optional
        End of the simulation; default ``6/eps`` clipped to ``[30, 600]``.
    n_points : int, optional
        Output samples; default 40 per unit time (at least 2001).

    Examples
    --------
    >>> c = envelope_comparison("(1 - x**2)*v", 0.1, 4.0, 30.0)
    >>> round(float(c.envelope[-1]), 4), bool(c.max_deviation < 0.1)
    (2.0384, True)
    """
    eps = _validate.positive("eps", eps)
    a0 = _validate.positive("a0", a0)
    if t_end is None:
        t_end = min(max(6.0 / eps, 30.0), 600.0)
    t_end = _validate.positive("t_end", t_end)
    if n_points is None:
        n_points = max(2001, int(40 * t_end))
    n_points = _validate.integer("n_points", n_points, low=2)
    averaged = averaging(f)
    system = weakly_nonlinear(averaged.f if averaged.f is not None else f, eps)
    tr = simulate(system, (a0, 0.0), t_end, events="maximum", n_points=n_points)
    if not tr.success:
        raise ValueError(f"the simulation failed: {tr.message}")
    peak_times = np.concatenate([[0.0], tr.events["maximum"]])
    peaks = np.concatenate([[a0], tr.event_states["maximum"][:, 0]])
    envelope = np.asarray(averaged.envelope(a0, eps * tr.t), dtype=float)
    peak_envelope = np.asarray(averaged.envelope(a0, eps * peak_times), dtype=float)
    return EnvelopeComparison(
        eps=eps, a0=a0, t=tr.t, x=tr.x, envelope=envelope, peak_times=peak_times,
        peaks=peaks, peak_envelope=peak_envelope,
        max_deviation=float(np.max(np.abs(peaks - peak_envelope))), averaged=averaged,
    )
