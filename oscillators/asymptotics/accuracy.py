"""How long an asymptotic approximation of a periodic motion stays close to the exact one.

The Lindstedt–Poincaré series gets the shape of the orbit right to ``O(eps**(k+1))``, but
its truncated frequency differs from the exact one by ``Δω = O(eps**(k+1))`` as well, and
that phase error accumulates: after a time of about ``1/|Δω|`` the two solutions are out of
phase by a radian and their difference is of the order of the amplitude. For Duffing's
equation the exact solution is known (textbook Eqs. (5.12)–(5.13)), so the growth can be
measured exactly; see :func:`duffing_error_growth`.

Examples
--------
>>> g = duffing_error_growth(0.5, 1.0, order=1, t_end=80.0)
>>> round(g.frequency_error, 4)
0.0167
>>> 30 < g.time_to(0.5) < 36
True
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from oscillators.analysis.exact import duffing_exact
from oscillators.asymptotics.lindstedt import lindstedt
from oscillators.core import validate as val

__all__ = ["ErrorGrowth", "duffing_error_growth"]


@dataclass(frozen=True)
class ErrorGrowth:
    """Exact and approximate solutions side by side, and their difference.

    Attributes
    ----------
    eps, a : float
        Duffing parameter and amplitude.
    order : int
        Order of the Lindstedt–Poincaré approximation (0: ``a cos t``).
    t, exact, approx : ndarray
        Times and the two solutions.
    error : ndarray
        ``|approx - exact|``.
    envelope : ndarray
        The running maximum of ``error``.
    period : float
        The exact period ``4K(m)/b``.
    frequency_error : float
        Truncated minus exact angular frequency.
    drift_time : float
        ``1/|frequency_error|``: the time after which the phase error is one radian
        (``inf`` if the frequencies agree to rounding).

    Examples
    --------
    >>> from oscillators.asymptotics import duffing_error_growth
    >>> g = duffing_error_growth(0.1, 1.0, order=0, t_end=20.0, n_points=201)   # a cos t
    >>> g.t.shape, float(g.error[0]), round(g.frequency_error, 6), round(g.drift_time, 3)
    ((201,), 0.0, -0.036717, 27.235)
    >>> round(g.at(10.0), 4), round(g.time_to(0.1), 6)
    (0.2817, 3.9)
    """

    eps: float
    a: float
    order: int
    t: np.ndarray
    exact: np.ndarray
    approx: np.ndarray
    error: np.ndarray
    envelope: np.ndarray
    period: float
    frequency_error: float
    drift_time: float

    def time_to(self, threshold: float) -> float:
        """First time the error exceeds ``threshold`` (``inf`` if it never does here)."""
        thr = val.positive("threshold", threshold)
        above = np.nonzero(self.error > thr)[0]
        return float(self.t[above[0]]) if above.size else float("inf")

    def at(self, time: float) -> float:
        """The largest error up to ``time``."""
        tt = val.in_range("time", time, float(self.t[0]), float(self.t[-1]))
        return float(self.envelope[np.searchsorted(self.t, tt, side="right") - 1])


def duffing_error_growth(
    eps: float, a: float, *, order: int = 1, t_end: float = 100.0, n_points: int = 20001
) -> ErrorGrowth:
    """Compare the order-``order`` Lindstedt–Poincaré solution of ``x'' + x + eps x³ = 0``.

    Parameters
    ----------
    eps : float
        Nonlinearity (``eps a² > -1``).
    a : float
        Amplitude (release from rest at ``x = a``), > 0.
    order : int
        0 gives the linear solution ``a cos t``; 1 is textbook Eqs. (5.5), (5.8), (5.10).
    t_end : float
        Length of the comparison, > 0.
    n_points : int
        Number of samples (>= 100).

    Returns
    -------
    ErrorGrowth

    Examples
    --------
    >>> g0 = duffing_error_growth(0.1, 1.0, order=0, t_end=20.0, n_points=201)
    >>> g1 = duffing_error_growth(0.1, 1.0, order=1, t_end=20.0, n_points=201)
    >>> round(float(g0.envelope[-1]), 3), round(float(g1.envelope[-1]), 4)   # order 1 drifts less
    (0.714, 0.0152)
    >>> round(g1.drift_time)                 # Delta omega = O(eps**2)
    1277
    """
    eps = val.finite("eps", eps)
    a = val.positive("a", a)
    order = val.integer("order", order, low=0)
    t_end = val.positive("t_end", t_end)
    n_points = val.integer("n_points", n_points, low=100)
    exact = duffing_exact(eps, a)
    t = np.linspace(0.0, t_end, n_points)
    if order == 0:
        omega = 1.0
        approx = a * np.cos(t)
    else:
        series = lindstedt("x**3", order)
        omega = float(series.omega_at(eps, a))
        approx = np.asarray(series.x_at(omega * t, eps, a), dtype=float)
    xs = exact.x(t)
    error = np.abs(approx - xs)
    d_omega = omega - exact.omega
    return ErrorGrowth(
        eps=eps, a=a, order=order, t=t, exact=xs, approx=approx, error=error,
        envelope=np.maximum.accumulate(error), period=exact.period,
        frequency_error=d_omega,
        drift_time=float("inf") if abs(d_omega) < 1e-15 else 1.0 / abs(d_omega))
