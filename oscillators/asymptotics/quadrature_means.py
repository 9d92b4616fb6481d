"""Numerical period means of ``f(a cos s, -a sin s)``: ``a_eta(a)``, ``omega1(a)`` by quadrature.

For Python callables ``f(x, v)`` and for expressions without a closed-form rule (see
:mod:`oscillators.asymptotics.closed_form_means`), vectorised over amplitudes:
Gauss–Legendre on the quarters of the period, adaptive ``quad_vec`` when that does not
converge.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
from scipy.integrate import quad_vec

__all__ = ["quadrature_means", "vectorised"]

Array = np.ndarray


def vectorised(func: Callable[[Array, Array], Any]) -> Callable[[Array, Array], Array]:
    """``f(x, v)`` checked on sample points and made to accept arrays.

    A function that rejects arrays is wrapped with ``np.vectorize``; the result always has
    the shape of ``x``.

    Raises
    ------
    ValueError
        If ``f`` cannot be called as ``f(x, v)`` with numbers or returns non-finite values.

    Examples
    --------
    >>> import math, numpy as np
    >>> f = vectorised(lambda x, v: math.sin(v))           # scalars only
    >>> f(np.zeros(3), np.full(3, math.pi / 2)).tolist()
    [1.0, 1.0, 1.0]
    >>> vectorised(lambda x, v: np.log(x))
    Traceback (most recent call last):
    ...
    ValueError: f(x, v) must return finite real numbers
    """
    xs = np.array([0.3, -1.2, 2.0])
    vs = np.array([0.7, 0.4, -1.5])
    try:
        with np.errstate(all="ignore"):
            out = np.asarray(func(xs, vs), dtype=float)
        if out.shape not in ((), xs.shape):
            raise TypeError
        wrapped = func
    except Exception:
        wrapped = np.vectorize(func, otypes=[float])
        try:
            out = np.asarray(wrapped(xs, vs), dtype=float)
        except Exception as exc:
            raise ValueError(f"f must be callable as f(x, v) with numbers: {exc}") from None
    if not np.all(np.isfinite(out)):
        raise ValueError("f(x, v) must return finite real numbers")

    def call(x: Array, v: Array) -> Array:
        return np.broadcast_to(np.asarray(wrapped(x, v), dtype=float), np.shape(x))

    return call


def _gauss_quarters(n: int) -> tuple[Array, Array]:
    """Gauss–Legendre nodes and weights with n points on each quarter of [0, 2pi]."""
    x, w = np.polynomial.legendre.leggauss(n)
    half = np.pi / 4
    nodes = np.concatenate([half * (x + 1) + q * np.pi / 2 for q in range(4)])
    return nodes, np.tile(half * w, 4)


_COARSE = _gauss_quarters(40)

_FINE = _gauss_quarters(80)


def quadrature_means(func: Callable[[Array, Array], Array]) -> tuple[Callable, Callable]:
    """Numerical ``a_eta(a)`` and ``omega1(a)`` of a vectorised ``f`` (vectorised over a).

    Gauss–Legendre rules on the four quarters of the period (kinks of ``|x|``, ``|v|`` and
    jumps of ``sign(v)`` sit at their ends) with 40 and 80 nodes; when the two disagree,
    adaptive quadrature (``quad_vec``) takes over.

    Examples
    --------
    >>> import numpy as np
    >>> a_eta, omega1 = quadrature_means(vectorised(lambda x, v: (1 - x**2) * v))
    >>> np.round(a_eta(np.array([1.0, 2.0])), 12).tolist()     # a (4 - a^2) / 8
    [0.375, 0.0]
    >>> bool(abs(omega1(np.array([1.0]))[0]) < 1e-15)
    True
    """
    points = (np.pi / 2, np.pi, 3 * np.pi / 2)

    def gauss(amps: Array, rule: tuple[Array, Array], weight: Callable) -> Array:
        nodes, weights = rule
        x = amps[:, None] * np.cos(nodes)
        v = -amps[:, None] * np.sin(nodes)
        return (func(x, v) * weight(nodes)) @ weights / (2 * np.pi)

    def mean(amps: Array, weight: Callable[[Any], Any]) -> Array:
        amps = np.atleast_1d(np.asarray(amps, dtype=float))
        coarse, fine = gauss(amps, _COARSE, weight), gauss(amps, _FINE, weight)
        scale = np.maximum(1.0, np.abs(fine))
        if np.all(np.isfinite(fine)) and np.all(np.abs(fine - coarse) <= 1e-12 * scale):
            return fine

        def integrand(s: float) -> Array:
            return func(amps * np.cos(s), -amps * np.sin(s)) * weight(s)

        value, _ = quad_vec(integrand, 0.0, 2 * np.pi, epsabs=1e-12, epsrel=1e-10, points=points)
        return np.asarray(value, dtype=float) / (2 * np.pi)

    def a_eta(amps: Array) -> Array:
        return -mean(amps, np.sin)

    def omega1(amps: Array) -> Array:
        amps = np.atleast_1d(np.asarray(amps, dtype=float))
        return -mean(amps, np.cos) / amps

    return a_eta, omega1
