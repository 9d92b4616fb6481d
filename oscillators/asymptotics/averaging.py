"""First-order amplitude and frequency equations for ``x'' + x = eps*f(x, x')``.

Two-timing with the slow time ``eta = eps*tau`` (textbook Sec. 5.4) gives, with
``x ~ a(eta) cos(tau)``, the amplitude equation and the frequency correction of textbook
Eq. (5.31)::

    a_eta(a)  = -(1/2pi)   * integral_0^2pi f(a cos s, -a sin s) sin s ds
    omega1(a) = -(1/2pi a) * integral_0^2pi f(a cos s, -a sin s) cos s ds

**Convention.** Here ``omega1`` is the coefficient of ``eps``: the frequency is
``omega = 1 + eps*omega1(a)``. The textbook's ``omega_1`` in Eq. (5.31) includes the factor
``eps``; it equals ``eps * omega1`` here.

Closed forms are found exactly, by rules, for polynomials, sines and cosines of ``x`` or
``v`` (Bessel functions) and ``Abs``/``sign`` (:mod:`oscillators.asymptotics.closed_form_means`).
Anything else, and any Python callable ``f(x, v)``, is averaged numerically
(:mod:`oscillators.asymptotics.quadrature_means`); then ``closed_form`` is False and
``a_eta``/``omega1`` are callables. The limit cycles of the averaged equation are in
:mod:`oscillators.asymptotics.averaged_cycles`, its solution ``a(eta)`` in
:mod:`oscillators.asymptotics.amplitude_law`. This module holds the result and the entry
point :func:`averaging`.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import sympy as sp

from oscillators.asymptotics.amplitude_law import (
    bernoulli_law,
    bernoulli_values,
    integrate_amplitude,
)
from oscillators.asymptotics.averaged_cycles import DEFAULT_A_MAX, CycleAmplitude, cycle_amplitudes
from oscillators.asymptotics.closed_form_means import closed_form_means
from oscillators.asymptotics.quadrature_means import quadrature_means, vectorised
from oscillators.core import validate as val
from oscillators.core.formula import to_expression
from oscillators.core.symbols import A, V, X
from oscillators.core.system import System

__all__ = ["AveragingResult", "averaging"]

Array = np.ndarray


def _lambdify(expr: sp.Expr) -> Callable[[Array], Array]:
    fn = sp.lambdify(A, expr, modules=["scipy", "numpy"])

    def call(amps: Array) -> Array:
        amps = np.atleast_1d(np.asarray(amps, dtype=float))
        return np.broadcast_to(np.asarray(fn(amps), dtype=float), amps.shape).copy()

    return call


@dataclass(frozen=True)
class AveragingResult:
    """First-order averaging of ``x'' + x = eps*f(x, v)`` (textbook Eq. (5.31)).

    Attributes
    ----------
    f : sympy.Expr or None
        The nonlinearity in ``x`` and ``v``, when it was given symbolically.
    a_eta : sympy.Expr or callable
        ``da/d(eta)`` as a function of the amplitude ``a`` (``eta = eps*tau``).
    omega1 : sympy.Expr or callable
        The frequency correction per unit ``eps``: ``omega = 1 + eps*omega1(a)``.
    closed_form : bool
        True when ``a_eta`` and ``omega1`` are SymPy expressions in ``symbol``.
    symbol : sympy.Symbol
        The amplitude symbol of the closed forms.
    amplitude_law : sympy.Expr or None
        The solution ``a(eta)`` with ``a(0) = a_0`` (symbols ``a_0``, ``eta``) when the
        amplitude equation is of Bernoulli type ``p*a - q*a**n`` (van der Pol: textbook
        Eq. (5.33)).
    cycles : tuple of CycleAmplitude
        (property) The limit cycles with amplitudes in ``(0, 12]``, in increasing order;
        :meth:`find_cycles` searches another range.

    Methods ``a_eta_at``, ``omega1_at``, ``frequency_at`` evaluate the equations at numbers;
    ``envelope(a0, eta)`` solves the amplitude equation. Made by :func:`averaging`.

    Examples
    --------
    >>> r = averaging("(1 - x**2)*v")                  # van der Pol, textbook Eq. (5.32)
    >>> r.closed_form, r.a_eta, r.a_eta_at(1.0)
    (True, a*(4 - a**2)/8, 0.375)
    >>> [(round(c.amplitude, 12), c.stable) for c in r.cycles]
    [(2.0, True)]
    >>> n = averaging(lambda x, v: (1 - x**2) * v)     # a callable: averaged by quadrature
    >>> n.closed_form, round(n.a_eta_at(1.0), 12), n.amplitude_law is None
    (False, 0.375, True)
    """

    f: sp.Expr | None
    a_eta: sp.Expr | Callable[[Any], Any]
    omega1: sp.Expr | Callable[[Any], Any]
    closed_form: bool
    symbol: sp.Symbol
    amplitude_law: sp.Expr | None
    _a_eta: Callable[[Array], Array] = field(repr=False)
    _omega1: Callable[[Array], Array] = field(repr=False)
    _slope: Callable[[Array], Array] | None = field(repr=False)
    _bernoulli: tuple[float, float, float] | None = field(repr=False)

    # -- values -----------------------------------------------------------------------
    @staticmethod
    def _amplitudes(a: Any, *, strict: bool) -> Array:
        arr = val.real_array("a", a)
        if not np.all(np.isfinite(arr)):
            raise ValueError(f"a must contain finite numbers only, got {a!r}")
        if strict and np.any(arr <= 0):
            raise ValueError(f"a must be > 0, got {a!r}")
        if np.any(arr < 0):
            raise ValueError(f"a must be >= 0, got {a!r}")
        return arr

    def a_eta_at(self, a: Any) -> Array | float:
        """``a_eta`` at amplitudes ``a >= 0`` (float for a scalar).

        Examples
        --------
        >>> averaging("sin(v)").a_eta_at([1.0, 2.0]).round(6).tolist()    # J1(a)
        [0.440051, 0.576725]
        """
        arr = self._amplitudes(a, strict=False)
        out = self._a_eta(arr.ravel()).reshape(arr.shape)
        return float(out) if out.ndim == 0 else out

    def omega1_at(self, a: Any) -> Array | float:
        """``omega1`` at amplitudes ``a > 0``; the frequency is ``1 + eps*omega1``.

        Examples
        --------
        >>> averaging("-x**3").omega1_at(2.0)              # Duffing: 3 a^2 / 8
        1.5
        """
        arr = self._amplitudes(a, strict=True)
        out = self._omega1(arr.ravel()).reshape(arr.shape)
        return float(out) if out.ndim == 0 else out

    def frequency_at(self, a: Any, eps: float) -> Array | float:
        """First-order frequency ``1 + eps*omega1(a)``.

        Examples
        --------
        >>> round(float(averaging("-x**3").frequency_at(2.0, 0.1)), 12)
        1.15
        """
        e = val.finite("eps", eps)
        return 1.0 + e * np.asarray(self.omega1_at(a))[()]

    # -- limit cycles -----------------------------------------------------------------
    def find_cycles(
        self, a_max: float = DEFAULT_A_MAX, *, a_min: float | None = None, samples: int = 600
    ) -> tuple[CycleAmplitude, ...]:
        """The limit cycles with amplitudes in ``[a_min, a_max]``: zeros of ``a_eta``.

        Zeros are bracketed by sign changes of ``a_eta`` on ``samples`` equally spaced
        amplitudes and refined with ``brentq``; a zero where ``a_eta`` touches zero
        without changing sign (a semi-stable cycle) is not reported, and an ``a_eta``
        that vanishes identically (a conservative ``f``) has no isolated cycles.

        Parameters
        ----------
        a_max : float
            Upper end of the search, > 0 (default 12).
        a_min : float, optional
            Lower end, ``0 < a_min < a_max``; default ``a_max * 1e-4``.
        samples : int
            Number of sample amplitudes (>= 10).

        Returns
        -------
        tuple of CycleAmplitude
            In increasing order of amplitude (empty when there is none).

        Examples
        --------
        >>> r = averaging("sin(v)")                        # textbook Exercise 5.8: J1(a)
        >>> [round(c.amplitude, 4) for c in r.find_cycles(a_max=14)]
        [3.8317, 7.0156, 10.1735, 13.3237]
        """
        return cycle_amplitudes(self._a_eta, self._slope, a_max, a_min=a_min, samples=samples)

    @functools.cached_property
    def cycles(self) -> tuple[CycleAmplitude, ...]:
        """The limit cycles with amplitudes in ``(0, 12]`` (see :meth:`find_cycles`)."""
        return self.find_cycles()

    # -- the slow evolution -----------------------------------------------------------
    def envelope(self, a0: float, eta: Any) -> Array | float:
        """Amplitude ``a(eta)`` from ``a(0) = a0`` (``eta = eps*tau``, ``tau ~ t``).

        Uses the closed Bernoulli solution where ``amplitude_law`` exists (textbook
        Eq. (5.33) for van der Pol), otherwise integrates ``a_eta`` with ``solve_ivp``.
        An amplitude that reaches zero stays there.

        Examples
        --------
        >>> r = averaging("-sign(v)")                      # Coulomb friction: a' = -2/pi
        >>> r.envelope(1.0, [0.0, 0.7853981633974483, 10.0]).round(12).tolist()
        [1.0, 0.5, 0.0]
        """
        a0 = val.positive("a0", a0)
        etas = val.real_array("eta", eta)
        if not np.all(np.isfinite(etas)) or np.any(etas < 0):
            raise ValueError(f"eta must contain finite numbers >= 0, got {eta!r}")
        flat = etas.ravel()
        if self._bernoulli is not None:
            out = bernoulli_values(*self._bernoulli, a0, flat)
        else:
            out = integrate_amplitude(self._a_eta, a0, flat)
        out = out.reshape(etas.shape)
        return float(out) if out.ndim == 0 else out


def _amplitude_symbol(a: Any) -> sp.Symbol:
    if a is None:
        return A
    if isinstance(a, str) and a.isidentifier():
        return sp.Symbol(a, positive=True)
    if isinstance(a, sp.Symbol):
        return a
    raise ValueError(f"a must be None, a SymPy Symbol or a symbol name, got {a!r}")


def _as_input(f: Any) -> sp.Expr | Callable[[Array, Array], Any]:
    if isinstance(f, System):
        expr = getattr(f, "f_expr", None)
        if expr is not None:
            return expr
        func = getattr(f, "f", None)
        if callable(func):
            return func
        raise ValueError(
            "f: this System carries no nonlinearity f(x, v); build it with weakly_nonlinear(f, eps)"
        )
    if isinstance(f, (str, sp.Basic, int, float)) and not isinstance(f, bool):
        return f
    if callable(f):
        return f
    raise ValueError(f"f must be a SymPy expression, a formula string or a callable, got {f!r}")


def averaging(f: Any, *, a: Any = None) -> AveragingResult:
    """First-order amplitude and frequency equations of ``x'' + x = eps*f(x, x')``.

    Parameters
    ----------
    f : sympy.Expr, str, callable or System
        The nonlinearity ``f(x, v)`` with ``v = x'``: a SymPy expression in symbols named
        ``x`` and ``v``, a formula string such as ``"(1 - x^2)*v"`` (parsed with a
        whitelist), a vectorised callable ``f(x, v)``, or a system made by
        ``weakly_nonlinear`` (its ``f_expr``, else its ``f``).
    a : sympy.Symbol or str, optional
        The amplitude symbol to use in closed forms (default: positive symbol ``a``).

    Returns
    -------
    AveragingResult
        ``a_eta``, ``omega1`` (frequency ``1 + eps*omega1``; the textbook's ``omega_1`` is
        ``eps*omega1``), ``closed_form``, ``cycles``, ``envelope`` ...

    Raises
    ------
    ValueError
        If ``f`` depends on anything but ``x`` and ``v``, is not callable, or returns
        non-finite values.

    Examples
    --------
    >>> r = averaging("(1 - x**2)*v")        # van der Pol, textbook Eq. (5.32)
    >>> r.a_eta, r.omega1
    (a*(4 - a**2)/8, 0)
    >>> [(round(c.amplitude, 6), c.stable) for c in r.cycles]
    [(2.0, True)]
    >>> round(r.envelope(4.0, 1.0), 6)
    2.350356
    """
    try:
        hash((f, a))
    except TypeError:
        return _averaging(f, a)
    return _averaging_cached(f, a)


@functools.lru_cache(maxsize=32)
def _averaging_cached(f: Any, a: Any) -> AveragingResult:
    """:func:`averaging` of a hashable ``f``, remembered: the symbolic means of one ``f``
    are the same for every ``eps`` and start (an explorer's frames ask for them again)."""
    return _averaging(f, a)


def _averaging(f: Any, a: Any) -> AveragingResult:
    symbol = _amplitude_symbol(a)
    source = _as_input(f)
    if callable(source) and not isinstance(source, sp.Basic):
        return _numerical(None, vectorised(source), symbol)

    expr = to_expression(source, {"x": X, "v": V}, "f", functions=True)
    means = closed_form_means(expr)
    if means is None:
        func = sp.lambdify((X, V), expr, modules=["scipy", "numpy"])
        return _numerical(expr, vectorised(func), symbol)

    a_eta, omega1 = means
    law = bernoulli_law(a_eta)
    rename = {A: symbol}
    return AveragingResult(
        f=expr,
        a_eta=a_eta.xreplace(rename),
        omega1=omega1.xreplace(rename),
        closed_form=True,
        symbol=symbol,
        amplitude_law=None if law is None else law[0],
        _a_eta=_lambdify(a_eta),
        _omega1=_lambdify(omega1),
        _slope=_lambdify(sp.diff(a_eta, A)),
        _bernoulli=None if law is None else law[1],
    )


def _numerical(
    expr: sp.Expr | None, func: Callable[[Array, Array], Array], symbol: sp.Symbol
) -> AveragingResult:
    """The result for an ``f`` averaged by quadrature (``a_eta``, ``omega1`` callables)."""
    a_num, w_num = quadrature_means(func)
    return AveragingResult(
        f=expr,
        a_eta=a_num,
        omega1=w_num,
        closed_form=False,
        symbol=symbol,
        amplitude_law=None,
        _a_eta=a_num,
        _omega1=w_num,
        _slope=None,
        _bernoulli=None,
    )
