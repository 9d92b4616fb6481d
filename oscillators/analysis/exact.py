"""Closed-form solutions: Duffing and the pendulum (elliptic), the linear damped oscillator.

Duffing's equation ``x'' + x + eps x^3 = 0`` released from ``x = a`` at rest is solved by
``x = a cn(b t | m)`` with ``b^2 = 1 + eps a^2``, ``m = eps a^2 / (2 (1 + eps a^2))``
(textbook Eqs. (5.12)-(5.13)); the period is ``4 K(m) / b``. A softening spring
(``eps < 0``) gives ``m < 0``, where ``scipy.special.ellipj`` returns NaN; there the
negative-parameter transformation (Abramowitz & Stegun 16.10)

    cn(u | -n) = cd(u sqrt(1 + n) | n / (1 + n)),   sn dn(u | -n) = sn / (sqrt(1 + n) dn^2)

maps the evaluation back to a parameter in [0, 1).

Examples
--------
>>> s = duffing_exact(-0.5, 1.0)
>>> round(s.m, 6), round(s.period, 6)
(-0.5, 8.008619)
>>> round(float(s.x(s.period)), 10)
1.0
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.special import ellipj, ellipk

from oscillators.core import validate as val

__all__ = [
    "DuffingSolution",
    "LinearDampedSolution",
    "PendulumSolution",
    "cn_sn_dn",
    "duffing_exact",
    "linear_damped_exact",
    "pendulum_exact",
    "pendulum_period",
]

Array = np.ndarray


def cn_sn_dn(u: Array | float, m: float) -> tuple[Array, Array, Array]:
    """Jacobian elliptic functions ``(cn, sn, dn)(u | m)`` for any real ``m < 1``.

    Parameters
    ----------
    u : array_like
        The argument.
    m : float
        The parameter (``m = k^2``), < 1; negative values are transformed to
        ``n / (1 + n)`` (see the module notes).

    Examples
    --------
    >>> cn, sn, dn = cn_sn_dn(0.7, -2.0)
    >>> bool(abs(cn**2 + sn**2 - 1) < 1e-15), bool(abs(dn**2 - 2.0 * sn**2 - 1) < 1e-14)
    (True, True)
    """
    m = val.in_range("m", m, high=1.0, high_open=True)
    u = val.finite_array("u", u)
    if m >= 0:
        sn, cn, dn, _ = ellipj(u, m)
        return cn, sn, dn
    n = -m
    r = math.sqrt(1.0 + n)
    sn1, cn1, dn1, _ = ellipj(u * r, n / (1.0 + n))
    return cn1 / dn1, sn1 / (r * dn1), 1.0 / dn1


def _ellipk(m: float) -> float:
    """``K(m)`` for any ``m < 1`` (``K(-n) = K(n/(1+n)) / sqrt(1+n)``)."""
    if m >= 0:
        return float(ellipk(m))
    return float(ellipk(-m / (1.0 - m)) / math.sqrt(1.0 - m))


@dataclass(frozen=True)
class DuffingSolution:
    """Exact periodic solution of Duffing's equation released from ``a`` at rest.

    Attributes
    ----------
    eps, a : float
        Nonlinearity and amplitude.
    b, m : float
        Frequency scale and elliptic parameter of textbook Eq. (5.13).
    period : float
        ``4 K(m) / b``.

    Examples
    --------
    >>> from oscillators.analysis import duffing_exact
    >>> s = duffing_exact(0.5, 1.0)
    >>> [round(float(x), 12) + 0.0 for x in s.x([0.0, s.period / 4, s.period / 2])]
    [1.0, 0.0, -1.0]
    >>> round(float(s.v(s.period / 4)) ** 2 / 2, 12)        # the energy a^2/2 + eps a^4/4
    0.625
    """

    eps: float
    a: float
    b: float
    m: float
    period: float

    def x(self, t: Array | float) -> Array:
        """``x(t) = a cn(b t | m)``, textbook Eq. (5.12)."""
        cn, _, _ = cn_sn_dn(self.b * val.finite_array("t", t), self.m)
        return self.a * cn

    def v(self, t: Array | float) -> Array:
        """``x'(t) = -a b sn(b t | m) dn(b t | m)``."""
        _, sn, dn = cn_sn_dn(self.b * val.finite_array("t", t), self.m)
        return -self.a * self.b * sn * dn

    @property
    def omega(self) -> float:
        """The angular frequency ``2 pi / period``."""
        return 2 * math.pi / self.period


def duffing_exact(eps: float, a: float) -> DuffingSolution:
    """The exact solution of ``x'' + x + eps x^3 = 0``, ``x(0) = a``, ``x'(0) = 0``.

    Parameters
    ----------
    eps : float
        Nonlinearity, finite; softening (``eps < 0``) needs ``eps a^2 > -1`` (below the
        separatrix).
    a : float
        Amplitude, >= 0.

    Examples
    --------
    >>> s = duffing_exact(0.5, 1.0)                   # textbook Fig. 5.4
    >>> round(s.b**2, 12), round(s.m, 12), round(s.period, 6)
    (1.5, 0.166666666667, 5.366659)
    """
    eps = val.finite("eps", eps)
    a = val.nonnegative("a", val.magnitude("a", a))
    q = eps * a * a
    if q <= -1.0:
        raise ValueError(
            f"eps * a**2 must be > -1 for a periodic solution (softening spring below the "
            f"separatrix), got eps = {eps!r}, a = {a!r}"
        )
    b = math.sqrt(1.0 + q)
    m = q / (2.0 * (1.0 + q))
    return DuffingSolution(eps=eps, a=a, b=b, m=m, period=4.0 * _ellipk(m) / b)


def pendulum_period(theta0: float, omega0: float = 1.0) -> float:
    """Exact period ``4 K(sin^2(theta0 / 2)) / omega0`` of the pendulum.

    Parameters
    ----------
    theta0 : float
        Amplitude in radians, in [0, pi).
    omega0 : float
        Small-amplitude angular frequency, > 0.

    Examples
    --------
    >>> round(pendulum_period(np.pi / 2), 6)
    7.416299
    """
    return pendulum_exact(theta0, omega0).period


@dataclass(frozen=True)
class PendulumSolution:
    """Exact libration of ``phi'' + omega0^2 sin(phi) = 0`` released from ``theta0`` at rest.

    With ``k = sin(theta0/2)``, ``m = k^2`` and ``w = K(m) + omega0 t``:
    ``sin(phi/2) = k sn(w | m)`` and ``phi' = 2 k omega0 cn(w | m)``.

    Attributes
    ----------
    theta0, omega0 : float
        Amplitude (radians) and small-amplitude angular frequency.
    m : float
        Elliptic parameter ``sin^2(theta0/2)``.
    period : float
        ``4 K(m) / omega0``.

    Examples
    --------
    >>> import numpy as np
    >>> from oscillators.analysis import pendulum_exact
    >>> s = pendulum_exact(np.pi / 2)
    >>> round(s.m, 12), round(s.period, 6)
    (0.5, 7.416299)
    >>> round(float(s.x(s.period / 4)), 12) + 0.0, round(float(s.v(s.period / 4)), 12)
    (0.0, -1.414213562373)
    """

    theta0: float
    omega0: float
    m: float
    period: float

    def x(self, t: Array | float) -> Array:
        """The angle ``phi(t)``."""
        k = math.sqrt(self.m)
        _, sn, _ = cn_sn_dn(_ellipk(self.m) + self.omega0 * val.finite_array("t", t), self.m)
        return 2.0 * np.arcsin(np.clip(k * sn, -1.0, 1.0))

    def v(self, t: Array | float) -> Array:
        """The angular velocity ``phi'(t)``."""
        k = math.sqrt(self.m)
        cn, _, _ = cn_sn_dn(_ellipk(self.m) + self.omega0 * val.finite_array("t", t), self.m)
        return 2.0 * k * self.omega0 * cn


def pendulum_exact(theta0: float, omega0: float = 1.0) -> PendulumSolution:
    """The exact pendulum libration released from ``theta0`` at rest.

    Parameters
    ----------
    theta0 : float
        Amplitude in radians, in [0, pi) (``pi`` is the separatrix).
    omega0 : float
        Small-amplitude angular frequency, > 0.

    Examples
    --------
    >>> s = pendulum_exact(2.0)
    >>> round(float(s.x(0.0)), 12), round(float(s.x(s.period / 2)), 12)
    (2.0, -2.0)
    """
    theta0 = val.in_range("theta0", theta0, 0.0, math.pi, high_open=True)
    omega0 = val.positive("omega0", omega0)
    m = math.sin(theta0 / 2) ** 2
    return PendulumSolution(theta0=theta0, omega0=omega0, m=m, period=4 * _ellipk(m) / omega0)


@dataclass(frozen=True)
class LinearDampedSolution:
    """Exact solution of ``x'' + 2 delta x' + x = 0`` from ``(x0, v0)``.

    ``x = x0 C(t) + (v0 + delta x0) S(t)`` and ``x' = v0 C(t) - (x0 + delta v0) S(t)``,
    where ``C = e^{-delta t} cos(nu t)``, ``S = e^{-delta t} sin(nu t) / nu`` with
    ``nu = sqrt(1 - delta^2)`` (underdamped; the hyperbolic forms with
    ``kappa = sqrt(delta^2 - 1)`` when overdamped, ``C = e^{-t}``, ``S = t e^{-t}`` when
    critical). For ``v0 = 0`` this is ``x0 e^{-delta t} (cos nu t + (delta/nu) sin nu t)``.

    Attributes
    ----------
    delta, x0, v0 : float
        Damping ratio and initial state.
    regime : str
        ``"undamped"``, ``"underdamped"``, ``"critical"`` or ``"overdamped"``.
    nu : float
        Damped frequency ``sqrt(1 - delta^2)`` (0 unless underdamped).

    Examples
    --------
    >>> import math
    >>> from oscillators.analysis import linear_damped_exact
    >>> s = linear_damped_exact(1.0)                 # critical: x = (1 + t) e^{-t}
    >>> s.regime, s.nu, math.isclose(float(s.x(1.0)), 2 / math.e, rel_tol=1e-15)
    ('critical', 0.0, True)
    >>> linear_damped_exact(2.0).regime, float(linear_damped_exact(2.0).v(0.0))
    ('overdamped', 0.0)
    """

    delta: float
    x0: float
    v0: float
    regime: str
    nu: float

    def _cs(self, t: Array | float) -> tuple[Array, Array]:
        t = val.finite_array("t", t)
        d = self.delta
        if self.regime in ("undamped", "underdamped"):
            decay = np.exp(-d * t)
            return decay * np.cos(self.nu * t), decay * np.sin(self.nu * t) / self.nu
        if self.regime == "critical":
            decay = np.exp(-t)
            return decay, t * decay
        kappa = math.sqrt(d * d - 1.0)
        slow, fast = 1.0 / (d + kappa), d + kappa  # the two decay rates
        small = kappa * np.abs(t) < 1.0
        ts = np.where(small, t, 0.0)  # hyperbolic form, no cancellation for kappa t < 1
        tl = np.where(small, 0.0, t)  # exponential form, no overflow for kappa t >= 1
        c = np.where(
            small,
            np.exp(-d * ts) * np.cosh(kappa * ts),
            0.5 * (np.exp(-slow * tl) + np.exp(-fast * tl)),
        )
        s = np.where(
            small,
            np.exp(-d * ts) * np.sinh(kappa * ts) / kappa,
            (np.exp(-slow * tl) - np.exp(-fast * tl)) / (2 * kappa),
        )
        return c, s

    def x(self, t: Array | float) -> Array:
        """The displacement ``x(t)``."""
        c, s = self._cs(t)
        return self.x0 * c + (self.v0 + self.delta * self.x0) * s

    def v(self, t: Array | float) -> Array:
        """The velocity ``x'(t)``."""
        c, s = self._cs(t)
        return self.v0 * c - (self.x0 + self.delta * self.v0) * s


def linear_damped_exact(delta: float, x0: float = 1.0, v0: float = 0.0) -> LinearDampedSolution:
    """The exact solution of ``x'' + 2 delta x' + x = 0`` (all damping regimes).

    Parameters
    ----------
    delta : float
        Damping ratio, >= 0.
    x0, v0 : float
        Initial displacement and velocity (the textbook's ``a0`` and 0).

    Examples
    --------
    >>> s = linear_damped_exact(0.1)
    >>> s.regime, round(s.nu, 6), round(float(s.x(2 * np.pi / s.nu)), 6)
    ('underdamped', 0.994987, 0.531802)
    """
    delta = val.nonnegative("delta", delta)
    x0, v0 = val.finite("x0", x0), val.finite("v0", v0)
    if delta == 0:
        regime = "undamped"
    elif delta < 1:
        regime = "underdamped"
    elif delta == 1:
        regime = "critical"
    else:
        regime = "overdamped"
    nu = math.sqrt(1 - delta * delta) if delta < 1 else 0.0
    return LinearDampedSolution(delta=delta, x0=x0, v0=v0, regime=regime, nu=nu)
