"""Limit cycles of planar oscillators: period, amplitude and Floquet multiplier.

A limit cycle is found as a fixed point of a Poincaré return map. The default section is
the set of right turning points ``{v = 0, x > center}``; the map sends a turning point
``a`` to the next one, ``P(a)``, and the cycle solves ``P(a) = a`` by a safeguarded Newton
iteration. Because the equation ``P(a) = a`` is solved directly (not by following the
flow to the attractor), unstable cycles are found as easily as stable ones.

The derivative of the map comes for free from Liouville's formula: along any arc of a
planar flow the return map between two sections has the slope
``P'(a) = exp(int div f dt) * phi(start) / phi(end)``, where ``phi`` is the component of
the vector field across the section. At a fixed point the ratio is 1 and ``P'(a)`` is the
non-trivial Floquet multiplier ``exp(oint div f dt)``; for van der Pol ``div f = -mu (x^2
- 1)``. The integral is carried along as an extra state and reported as
``log_multiplier`` (it is about ``-2.9 mu^2`` for large ``mu``, far below what ``exp``
can represent).

Everything numerical is chosen automatically:

* odd-symmetric systems (``accel(-x, -v) = -accel(x, v)``, e.g. van der Pol, Rayleigh)
  use the half-turn map from the right to the left turning point, half the work;
* stiff systems (``system.stiffness >= 10``) use LSODA, which switches by itself between
  Adams and implicit BDF steps, with the analytic Jacobian; when ``accel`` has the Liénard form
  ``-f(x) v - g(x)`` with a polynomial ``f`` (van der Pol, textbook Exercise 5.12) the
  orbit is integrated in Liénard coordinates ``(x, w = v + F(x))``, ``F' = f``, where the
  fast jumps are horizontal (see ``benchmarks/bench_limit_cycle.py``);
* other systems use the explicit DOP853 method in the phase plane ``(x, v)``.

Each arc is integrated by a lean step loop over scipy's solvers that stops at the section
(:mod:`oscillators._crossing`: the same steps as ``solve_ivp`` with a terminal event, at
about half the overhead). For van der Pol at ``mu = 1000`` the period to ``1e-9`` takes
about 20 ms, some 25 times less than a plain Radau run in ``(x, x')`` (measured side by
side in ``benchmarks/bench_limit_cycle.py``).

Failure is never silent: when the iteration finds no isolated periodic orbit (the orbit
spirals into an equilibrium, escapes, never returns, or belongs to a family of closed
orbits) :class:`NoCycleError`, a ``ValueError``, is raised; conservative and non-smooth
systems are refused at once with a ``ValueError``. A returned :class:`LimitCycle` is
always a converged orbit.

Examples
--------
>>> import oscillators as osc
>>> lc = limit_cycle(osc.van_der_pol(1.0))
>>> round(lc.period, 6), round(lc.amplitude, 6), lc.stable
(6.663287, 2.00862, True)
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.polynomial import Polynomial

from . import _validate as val
from ._crossing import IntegrationStopped, integrate_to_crossing
from .systems import System, Trajectory

__all__ = [
    "CycleScan",
    "LimitCycle",
    "NoCycleError",
    "ReturnMap",
    "limit_cycle",
    "limit_cycles",
    "return_map",
]

Array = np.ndarray

#: ``system.stiffness`` from which the implicit (stiff) path is used.
STIFF_THRESHOLD = 10.0
_SECTIONS = ("v=0", "x=0")
_COORDINATES = ("auto", "phase", "lienard")
_METHODS = ("auto", "DOP853", "RK45", "RK23", "Radau", "BDF", "LSODA")


class NoCycleError(ValueError):
    """No isolated periodic orbit was found where one was looked for."""


# -- results --------------------------------------------------------------------------------
@dataclass
class ReturnMap:
    """One evaluation of the Poincaré map (see :func:`return_map`).

    Attributes
    ----------
    a : float
        The starting point on the section (``x`` for ``"v=0"``, ``v`` for ``"x=0"``).
    value : float
        The image ``P(a)`` (for ``half=True`` the mirrored half-turn image).
    derivative : float
        ``P'(a)`` from Liouville's formula.
    time : float
        The return time.
    log_jacobian : float
        ``int div f dt`` along the arc.
    half : bool
        Whether this is the half-turn map of an odd-symmetric system.
    """

    a: float
    value: float
    derivative: float
    time: float
    log_jacobian: float
    half: bool

    @property
    def displacement(self) -> float:
        """``P(a) - a``: positive where amplitudes grow."""
        return self.value - self.a


@dataclass
class LimitCycle:
    """A periodic orbit found by :func:`limit_cycle`.

    Attributes
    ----------
    period : float
        The period ``T``.
    amplitude : float
        The largest ``x`` on the orbit.
    multiplier : float
        The non-trivial Floquet multiplier ``exp(oint div f dt)`` (0.0 when it underflows;
        see ``log_multiplier``).
    log_multiplier : float
        ``oint div f dt``, the logarithm of ``multiplier`` (the characteristic exponent
        times ``T``).
    stable : bool
        ``log_multiplier < 0``: neighbouring orbits are attracted.
    orbit : Trajectory
        One period starting on the section, ``t`` in ``[0, period]``, with dense output
        ``orbit.sol(t)`` (valid for any ``t``, periodically continued).
    point : tuple of float
        The state ``(x, v)`` where the orbit crosses the section.
    x_range, v_range : tuple of float
        ``(min, max)`` of ``x`` and of ``v`` on the orbit (located by events).
    section : str
        ``"v=0"`` or ``"x=0"``.
    symmetric : bool
        Whether the half-turn map of an odd-symmetric system was used.
    method, coordinates : str
        The integrator and the coordinates (``"phase"`` or ``"lienard"``).
    iterations : int
        Number of map evaluations of the Newton iteration.
    residual : float
        ``|P(a) - a|`` at the last evaluation.
    success : bool
        Always True for a returned cycle (failures raise :class:`NoCycleError`).
    message : str
        How the iteration ended.
    """

    period: float
    amplitude: float
    multiplier: float
    log_multiplier: float
    stable: bool
    orbit: Trajectory
    point: tuple[float, float]
    x_range: tuple[float, float]
    v_range: tuple[float, float]
    section: str
    symmetric: bool
    method: str
    coordinates: str
    iterations: int
    residual: float
    success: bool = True
    message: str = ""


@dataclass
class CycleScan:
    """All limit cycles crossing an interval of the section (see :func:`limit_cycles`).

    Iterating (or indexing) gives the cycles, ordered by their section point.

    Attributes
    ----------
    cycles : list of LimitCycle
        The cycles found, in increasing order of ``a``.
    a : ndarray
        The grid of section points that was scanned.
    displacement : ndarray
        ``P(a) - a`` on the grid (NaN where the orbit did not return).
    half : bool
        Whether ``P`` is the half-turn map.
    """

    cycles: list[LimitCycle]
    a: Array
    displacement: Array
    half: bool

    def __iter__(self) -> Iterator[LimitCycle]:
        return iter(self.cycles)

    def __len__(self) -> int:
        return len(self.cycles)

    def __getitem__(self, i: int) -> LimitCycle:
        return self.cycles[i]

    @property
    def amplitudes(self) -> list[float]:
        """The amplitudes of the cycles."""
        return [c.amplitude for c in self.cycles]


# -- structure detection -------------------------------------------------------------------
def _sample_accel(system: System, x: Array, v: Array) -> Array:
    """``accel`` on sample arrays; NaN where it cannot be evaluated (detection only)."""
    with np.errstate(all="ignore"):
        try:
            return np.asarray(system.accel(x, v), dtype=float) + 0.0 * x
        except Exception:  # a non-vectorised accel: structure detection is skipped
            return np.full(np.shape(x), np.nan)


def _is_odd(system: System, center: float) -> bool:
    """True when ``accel(2c - x, -v) = -accel(x, v)`` at sample points (to rounding)."""
    rng = np.random.default_rng(20240521)
    x = center + rng.uniform(-3.0, 3.0, 24)
    v = rng.uniform(-3.0, 3.0, 24)
    a1 = _sample_accel(system, x, v)
    a2 = _sample_accel(system, 2 * center - x, -v)
    if not (np.all(np.isfinite(a1)) and np.all(np.isfinite(a2))):
        return False
    return bool(np.max(np.abs(a1 + a2)) <= 1e-12 * max(1.0, float(np.max(np.abs(a1)))))


def _fit_polynomial(fun: Callable[[Array], Array], max_degree: int = 12) -> Polynomial | None:
    """The polynomial equal to ``fun`` on [-6, 6] (to rounding), or None if there is none."""
    n = 3 * max_degree + 8
    xs = 6.0 * np.cos(np.pi * (np.arange(n) + 0.5) / n)
    xc = np.linspace(-5.9, 5.7, 19)
    ys, yc = fun(xs), fun(xc)
    if not (np.all(np.isfinite(ys)) and np.all(np.isfinite(yc))):
        return None
    scale = max(1.0, float(np.max(np.abs(ys))))
    for deg in range(max_degree + 1):
        p = Polynomial.fit(xs, ys, deg).convert()
        if max(np.max(np.abs(p(xs) - ys)), np.max(np.abs(p(xc) - yc))) <= 1e-10 * scale:
            coef = np.where(np.abs(p.coef) < 1e-14 * scale, 0.0, p.coef)
            return Polynomial(coef)
    return None


def _lienard_form(system: System) -> tuple[Polynomial, Polynomial | None] | None:
    """``(f, g)`` when ``accel = -f(x) v - g(x)`` with polynomial ``f`` (``g`` may be None).

    ``g`` is returned as a polynomial when it is one (for fast evaluation), else None.
    """
    rng = np.random.default_rng(7)
    x = rng.uniform(-4.0, 4.0, 16)
    a = [_sample_accel(system, x, np.full_like(x, s)) for s in (-1.0, 0.0, 1.0, 2.0)]
    if not all(np.all(np.isfinite(ai)) for ai in a):
        return None
    scale = max(1.0, *(float(np.max(np.abs(ai))) for ai in a))
    # affine in v: equal differences
    d1, d2, d3 = a[1] - a[0], a[2] - a[1], a[3] - a[2]
    if max(np.max(np.abs(d1 - d2)), np.max(np.abs(d2 - d3))) > 1e-11 * scale:
        return None
    f = _fit_polynomial(
        lambda s: _sample_accel(system, s, 0.0 * s) - _sample_accel(system, s, 1.0 + 0.0 * s)
    )
    if f is None:
        return None
    g = _fit_polynomial(lambda s: -_sample_accel(system, s, 0.0 * s))
    return f, g


def _horner(coef: tuple[float, ...]) -> Callable[[float], float]:
    """Fast scalar evaluation of a polynomial with the given (ascending) coefficients."""
    rev = coef[::-1]

    def p(x: float) -> float:
        out = 0.0
        for c in rev:
            out = out * x + c
        return out

    return p


# -- the flow in the chosen coordinates ------------------------------------------------------
class _Coords:
    """The oscillator plus the divergence integral ``q`` in one set of coordinates.

    The state is ``z = (x, v, q)`` (phase) or ``z = (x, w, q)`` with ``w = v + F(x)``
    (Liénard). ``q' = div f`` in both, since the change of coordinates has determinant 1.
    """

    name = "phase"

    def __init__(self, system: System) -> None:
        accel, sjac = system.accel, system.jac
        if sjac is not None:

            def dfdv(x: float, v: float) -> float:
                return float(sjac(x, v)[1])

            def jac(t: float, z: Array) -> list[list[float]]:
                ax, av = sjac(z[0], z[1])
                return [[0.0, 1.0, 0.0], [float(ax), float(av), 0.0], [0.0, 0.0, 0.0]]

        else:

            def dfdv(x: float, v: float) -> float:
                h = 1e-6 * (1.0 + abs(v))
                return (float(accel(x, v + h)) - float(accel(x, v - h))) / (2 * h)

            def jac(t: float, z: Array) -> list[list[float]]:
                x, v = z[0], z[1]
                h = 1e-7 * (1.0 + abs(x))
                ax = (float(accel(x + h, v)) - float(accel(x - h, v))) / (2 * h)
                return [[0.0, 1.0, 0.0], [ax, dfdv(x, v), 0.0], [0.0, 0.0, 0.0]]

        def rhs(t: float, z: Array) -> list[float]:
            x, v = z[0], z[1]
            return [v, float(accel(x, v)), dfdv(x, v)]

        self.rhs, self.jac = rhs, jac

    def to_z(self, x: float, v: float) -> Array:
        return np.array([x, v, 0.0])

    def v_of(self, z: Array) -> Array:
        """The velocity ``v`` of state(s) ``z`` (shape (3,) or (3, n))."""
        return z[1]

    def scalar_v(self) -> Callable[[Array], float]:
        """A fast ``v(z)`` for one state (used by the event functions)."""
        return lambda z: z.item(1)


class _LienardCoords(_Coords):
    """Liénard coordinates ``(x, w = v + F(x))``: ``x' = w - F(x)``, ``w' = -g(x)``."""

    name = "lienard"

    def __init__(self, system: System, f: Polynomial, g: Polynomial | None) -> None:
        F = f.integ()
        self.F = F - F(0.0)
        fF, ff, fdf = (_horner(tuple(map(float, p.coef))) for p in (self.F, f, f.deriv()))
        if g is not None:
            fg, fdg = (_horner(tuple(map(float, p.coef))) for p in (g, g.deriv()))
        else:
            acc = system.accel

            def fg(x: float) -> float:
                return -float(acc(x, 0.0))

            def fdg(x: float) -> float:
                if system.jac is not None:
                    return -float(system.jac(x, 0.0)[0])
                h = 1e-7 * (1.0 + abs(x))
                return -(float(acc(x + h, 0.0)) - float(acc(x - h, 0.0))) / (2 * h)

        # states arrive as numpy arrays: z.tolist() gives Python floats, whose arithmetic
        # is several times faster than numpy scalars' (this is the inner loop)
        def rhs(t: float, z: Array) -> list[float]:
            x, w, _ = z.tolist()
            return [w - fF(x), -fg(x), -ff(x)]

        def jac(t: float, z: Array) -> list[list[float]]:
            x = z.item(0)
            return [[-ff(x), 1.0, 0.0], [-fdg(x), 0.0, 0.0], [-fdf(x), 0.0, 0.0]]

        self.rhs, self.jac, self.fF, self.ff, self.fg = rhs, jac, fF, ff, fg

    def to_z(self, x: float, v: float) -> Array:
        return np.array([x, v + self.fF(x), 0.0])

    def v_of(self, z: Array) -> Array:
        x = z[0]
        if np.ndim(x):
            return z[1] - self.F(np.asarray(x, dtype=float))
        return z[1] - self.fF(float(x))

    def scalar_v(self) -> Callable[[Array], float]:
        fF = self.fF

        def v(z: Array) -> float:
            x, w, _ = z.tolist()
            return w - fF(x)

        return v

    def resolves(self, x: float, rtol: float) -> bool:
        """Whether ``v = w - F(x)`` keeps its accuracy near ``x``.

        The solver controls ``w`` to ``rtol |F(x)|``; on a slow branch ``v`` is only about
        ``g(x)/f(x)``. Far out (a start far from the cycle) phase coordinates are safer.
        """
        slow = abs(self.fg(x)) / max(abs(self.ff(x)), 1e-300)
        return rtol * abs(self.fF(x)) <= 1e-2 * max(slow, 1e-300)


@dataclass
class _Flow:
    """What an evaluation of the return map needs: system, section, integrator, coordinates."""

    system: System
    coords: str
    method: str
    rtol: float
    atol: float
    center: float
    section: str
    escape: float
    lienard: tuple[Polynomial, Polynomial | None] | None = None
    phase: _Coords = field(init=False)
    lien: _LienardCoords | None = field(init=False, default=None)

    def __post_init__(self) -> None:
        self.phase = _Coords(self.system)
        if self.coords == "lienard" and self.lienard is not None:
            self.lien = _LienardCoords(self.system, *self.lienard)

    def coords_for(self, a: float) -> _Coords:
        """Liénard coordinates where preferred and accurate from this start, else phase."""
        if self.lien is None:
            return self.phase
        x = a if self.section == "v=0" else self.center
        k = 0.1 if self.method == "LSODA" else 1.0
        return self.lien if self.lien.resolves(x, k * self.rtol) else self.phase

    def transversal(self, x: float, v: float) -> float:
        """The vector field's component across the section (``f x tau``)."""
        if self.section == "v=0":
            return -float(self.system.accel(x, 0.0))
        return float(v)

    def point(self, a: float) -> tuple[float, float]:
        return (a, 0.0) if self.section == "v=0" else (self.center, a)

    def param(self, x: float, v: float, half: bool) -> float:
        if self.section == "v=0":
            return 2 * self.center - x if half else x
        return -v if half else v

    # integration
    def run(self, a: float, half: bool, t_max: float | None, dense: bool = False) -> _Arc:
        """Integrate from the section point ``a`` to the next (half-)return.

        ``t_max`` bounds each stage; None scales with the amplitude (the slow branches of a
        relaxation oscillation take a time growing like ``mu a^2``).
        """
        if t_max is None:
            size = max(1.0, abs(a - self.center) if self.section == "v=0" else 1.0)
            t_max = 50.0 * (2 * math.pi + 2.0 * max(1.0, float(self.system.stiffness)) * size**2)
        cs = self.coords_for(a)
        x0, v0 = self.point(a)
        z0 = cs.to_z(x0, v0)
        # first stage: to the opposite crossing; second stage (full map): back again
        d1 = 1.0 if self.section == "v=0" else -1.0
        stages = [d1] if half else [d1, -d1]

        vz, c, big = cs.scalar_v(), self.center, self.escape

        def esc(z: Array) -> bool:
            return abs(z.item(0) - c) + abs(vz(z)) > big

        # LSODA's global error is looser than its tolerance: run it ten times tighter
        k = 0.1 if self.method == "LSODA" else 1.0
        rtol, atol = max(k * self.rtol, 3e-14), k * self.atol
        pieces, t0, nfev = [], 0.0, 0
        # Each stage starts on the section and leaves it against the crossing direction d;
        # for a short guard time the event is held on that side, so that rounding in the
        # section value (w - F(x) in Liénard coordinates) cannot fake a crossing at t0.
        guard = 1e-9 * (2 * math.pi + float(self.system.stiffness))
        for d in stages:
            side = -d * 1e-300

            if self.section == "v=0":

                def sec(t: float, z: Array, d: float = d, start: float = t0,
                        side: float = side) -> float:
                    val = vz(z)
                    if t - start < guard:
                        return min(val, side) if d > 0 else max(val, side)
                    return val
            else:

                def sec(t: float, z: Array, d: float = d, start: float = t0,
                        side: float = side) -> float:
                    val = z.item(0) - c
                    if t - start < guard:
                        return min(val, side) if d > 0 else max(val, side)
                    return val

            try:
                piece = integrate_to_crossing(
                    self.method, cs.rhs, t0, z0, t0 + t_max, section=sec, direction=d,
                    rtol=rtol, atol=atol, jac=cs.jac, escaped=esc, dense=dense)
            except IntegrationStopped as exc:
                raise _NoReturn({
                    "failed": str(exc),
                    "escaped": f"the orbit from a = {a:.6g} escaped (|x| + |v| > {big:.3g})",
                    "time": f"the orbit from a = {a:.6g} did not return to the section within "
                            f"t = {t_max:.4g} (it may tend to an equilibrium)",
                }[exc.reason]) from None
            nfev += piece.nfev
            pieces.append(piece)
            t0, z0 = piece.t_cross, piece.y_cross
        x1, v1 = float(z0[0]), float(cs.v_of(z0))
        if self.section == "v=0":
            v1 = 0.0
        else:
            x1 = self.center
        q = float(z0[2])
        value = self.param(x1, v1, half)
        sign = -1.0 if half else 1.0
        phi0, phi1 = self.transversal(x0, v0), self.transversal(x1, v1)
        if phi0 == 0.0 or phi1 == 0.0:
            raise _NoReturn(f"the orbit from a = {a:.6g} touches the section tangentially")
        log_ratio = q + math.log(abs(phi0)) - math.log(abs(phi1))
        deriv = sign * math.copysign(1.0, phi0 * phi1) * math.exp(min(log_ratio, 700.0))
        return _Arc(a, value, deriv, t0, q, half, pieces, (x1, v1), nfev, cs)


class _NoReturn(Exception):
    """The orbit did not come back to the section."""


@dataclass
class _Arc:
    a: float
    value: float
    derivative: float
    time: float
    q: float
    half: bool
    pieces: list[Any]
    end: tuple[float, float]
    nfev: int
    coords: _Coords


# -- set-up and validation -------------------------------------------------------------------
def _check_system(system: System) -> None:
    if not isinstance(system, System):
        raise ValueError(f"system must be an oscillators System, got {type(system).__name__}")
    if not system.smooth:
        raise ValueError(
            f"system {system.name!r} is non-smooth: limit_cycle needs a smooth vector field "
            "(use oscillators.stick_slip_cycle for friction oscillators)"
        )
    for name in ("mu", "eps", "epsilon"):
        if name in system.params and float(system.params[name]) <= 0:
            raise ValueError(
                f"{name} must be > 0 for a self-excited limit cycle of {system.name!r}, "
                f"got {system.params[name]!r}"
            )
    if system.conservative:
        raise ValueError(
            f"system {system.name!r} is conservative: its periodic orbits come in families "
            "around a centre, none is an isolated limit cycle"
        )


def _make_flow(
    system: System,
    *,
    section: str,
    center: float,
    rtol: float,
    atol: float | None,
    method: str,
    coordinates: str,
    symmetric: bool | str,
    guess_scale: float,
) -> tuple[_Flow, bool]:
    if section not in _SECTIONS:
        raise ValueError(f"section must be one of {_SECTIONS}, got {section!r}")
    if coordinates not in _COORDINATES:
        raise ValueError(f"coordinates must be one of {_COORDINATES}, got {coordinates!r}")
    if method not in _METHODS:
        raise ValueError(f"method must be one of {_METHODS}, got {method!r}")
    rtol = val.in_range("rtol", rtol, 1e-13, 1e-3)
    atol = rtol * 1e-2 if atol is None else val.positive("atol", atol)
    stiff = float(system.stiffness) >= STIFF_THRESHOLD
    lien = None
    if coordinates == "lienard" or (coordinates == "auto" and stiff):
        lien = _lienard_form(system)
        if lien is None and coordinates == "lienard":
            raise ValueError(
                "coordinates='lienard' needs accel(x, v) = -f(x) v - g(x) with a polynomial f"
            )
    coords = "lienard" if lien is not None else "phase"
    if method == "auto":
        method = "LSODA" if stiff else "DOP853"
    if symmetric == "auto":
        half = _is_odd(system, center)
    elif isinstance(symmetric, bool):
        half = symmetric
        if half and not _is_odd(system, center):
            raise ValueError("symmetric=True needs an odd-symmetric system: "
                             "accel(2 center - x, -v) = -accel(x, v)")
    else:
        raise ValueError(f"symmetric must be 'auto', True or False, got {symmetric!r}")
    escape = 1e6 * max(1.0, guess_scale) * max(1.0, float(system.stiffness))
    flow = _Flow(system, coords, method, rtol, atol, center, section, escape, lien)
    return flow, half


# -- the Newton iteration on P(a) = a ----------------------------------------------------------
def _lower_bound(flow: _Flow) -> float:
    return flow.center if flow.section == "v=0" else 0.0


def _newton(
    flow: _Flow,
    a0: float,
    half: bool,
    t_max: float | None,
    xtol: float,
    max_iter: int,
    bracket: tuple[float, float, float, float] | None = None,
) -> tuple[_Arc, float, int, str]:
    """Solve ``P(a) = a`` by Newton steps: deflated and capped, or kept inside a bracket.

    ``bracket = (a_lo, g_lo, a_hi, g_hi)`` with ``g = P(a) - a`` of opposite signs.
    The evaluations after the first keep their dense output, so the last one is the
    reported orbit (see :func:`_finish`).
    """
    lo = _lower_bound(flow)
    small = 1e-7 * max(1.0, abs(a0 - lo))
    a, good, step = a0, None, 0.0
    prev: _Arc | None = None
    for it in range(1, max_iter + 1):
        try:  # the first evaluation is rarely the last: it skips the dense output
            arc = flow.run(a, half, t_max, dense=it > 1)
        except _NoReturn as exc:
            if good is None or bracket is not None:
                raise NoCycleError(f"no limit cycle near a = {a0:.6g}: {exc}") from None
            a = good + 0.5 * (a - good)  # back off towards the last point that returned
            continue
        good = a
        g, d = arc.value - a, arc.derivative - 1.0
        if abs(d) < 1e3 * flow.rtol:
            raise NoCycleError(
                f"the periodic orbit through a = {a:.6g} is not isolated (multiplier within "
                f"{abs(d):.1e} of 1): a family of closed orbits, not a limit cycle"
            )
        step = -g / d
        if bracket is None and d > 0:
            # where the map expands, Newton heads against the flow, possibly to the trivial
            # fixed point a = lo (the equilibrium): deflate it, i.e. Newton on g / (a - lo),
            # which has the same other roots but does not attract to lo
            denom = d * (a - lo) - g
            if denom != 0.0 and math.isfinite(denom):
                step = -g * (a - lo) / denom
        scale = max(1.0, abs(a - lo))
        tol = max(xtol * scale, 3.0 * flow.rtol * scale / abs(d))
        done = abs(step) <= tol
        if bracket is not None and not done:
            b_lo, g_lo, b_hi, g_hi = bracket
            if (g > 0) == (g_lo > 0):
                b_lo, g_lo = a, g
            else:
                b_hi, g_hi = a, g
            bracket = (b_lo, g_lo, b_hi, g_hi)
            done = abs(b_hi - b_lo) <= tol
            if not done:
                trial = a + step
                inside = min(b_lo, b_hi) < trial < max(b_lo, b_hi)
                a = trial if inside and abs(step) < 0.5 * abs(b_hi - b_lo) else (
                    0.5 * (b_lo + b_hi))
        elif not done:
            cap = max(abs(g), 0.5 * abs(a - lo))
            step = max(-cap, min(cap, step))
            a = a + step
            if a - lo <= small:
                raise NoCycleError(
                    f"no limit cycle near a = {a0:.6g}: the iteration ran into the equilibrium "
                    f"(the orbits spiral inwards)"
                )
        if done:
            return _finish(flow, arc, prev, step, tol, it, half, t_max)
        prev = arc
    raise NoCycleError(
        f"no limit cycle near a = {a0:.6g}: not converged after {max_iter} map evaluations "
        f"(last a = {a:.6g}, Newton step {step:.1e})"
    )


def _finish(
    flow: _Flow, arc: _Arc, prev: _Arc | None, step: float, tol: float, it: int, half: bool,
    t_max: float | None,
) -> tuple[_Arc, float, int, str]:
    """The converged orbit, re-evaluated at ``a + step`` when that step still matters.

    The reported period belongs to the last starting point ``a``; its error is about
    ``|dT/da| |step|``, with ``dT/da`` from the last two evaluations (large on the slow
    branches of a relaxation cycle). One more evaluation is made when that error, or the
    step itself, exceeds the tolerance, or when the last evaluation kept no dense output.
    """
    scale = max(1.0, abs(arc.a - _lower_bound(flow)))
    slope = 0.0
    if prev is not None and prev.a != arc.a:
        slope = (arc.time - prev.time) / (arc.a - prev.a)
    late = abs(slope * step) > flow.rtol * abs(arc.time) or abs(step) > 10 * flow.rtol * scale
    if it == 1 or late:
        try:
            arc = flow.run(arc.a + step, half, t_max, dense=True)
            it += 1
        except _NoReturn:  # pragma: no cover - a point this close to the cycle returns
            arc = flow.run(arc.a, half, t_max, dense=True)
    residual = abs(arc.value - arc.a)
    return arc, residual, it, (f"converged after {it} map evaluations (last Newton step "
                               f"{abs(step):.1e}; section point good to about {tol:.0e})")


# -- assembling the result ---------------------------------------------------------------------
class _OrbitSol:
    """Dense output of one period in (x, v), periodically continued."""

    def __init__(self, flow: _Flow, arc: _Arc, period: float) -> None:
        self.flow, self.arc, self.period = flow, arc, period
        self.starts = np.array([p.t[0] for p in arc.pieces])
        self.span = arc.time  # length of the integrated arc (half or full period)

    def __call__(self, t: Array | float) -> Array:
        t = np.asarray(t, dtype=float)
        tt = np.mod(t, self.period).ravel()
        mirror = tt >= self.span
        tt = np.where(mirror, tt - self.span, tt)
        tt = np.clip(tt, 0.0, self.span)
        out = np.empty((2, tt.size))
        idx = np.clip(np.searchsorted(self.starts, tt, side="right") - 1, 0, len(self.starts) - 1)
        for k, piece in enumerate(self.arc.pieces):
            m = idx == k
            if np.any(m):
                z = piece.sol(tt[m])
                out[0, m], out[1, m] = z[0], self.arc.coords.v_of(z)
        if np.any(mirror):
            c = self.flow.center
            out[0, mirror] = 2 * c - out[0, mirror]
            out[1, mirror] = -out[1, mirror]
        return out.reshape((2, *t.shape))


def _extremes(fun: Callable[[Array], Array], t: Array, y: Array) -> tuple[float, float]:
    """``(min, max)`` of ``fun`` over a period, polished around the extreme samples.

    The bracket around the extreme sample is resampled (vectorised) and narrowed three
    times, which locates the extreme value to rounding.
    """
    out = []
    for sign in (-1.0, 1.0):
        k = int(np.argmax(sign * y))
        lo, hi = float(t[max(k - 1, 0)]), float(t[min(k + 1, len(t) - 1)])
        best = float(y[k])
        for _ in range(3):
            if not hi > lo:
                break
            ts = np.linspace(lo, hi, 65)
            ys = np.asarray(fun(ts), dtype=float)
            j = int(np.argmax(sign * ys))
            if sign * ys[j] > sign * best:
                best = float(ys[j])
            lo, hi = ts[max(j - 1, 0)], ts[min(j + 1, 64)]
        out.append(best)
    return out[0], out[1]


def _build_cycle(
    flow: _Flow, arc: _Arc, residual: float, iterations: int, message: str, n_points: int
) -> LimitCycle:
    half = arc.half
    period = 2.0 * arc.time if half else arc.time
    log_mult = 2.0 * arc.q if half else arc.q
    multiplier = math.exp(log_mult) if log_mult < 700 else math.inf
    sol = _OrbitSol(flow, arc, period)
    # samples: the solver's own steps (stored states, free) and a uniform grid (dense output)
    ts = np.concatenate([p.t for p in arc.pieces])
    zs = np.concatenate([p.y for p in arc.pieces], axis=1)
    xs, vs = zs[0], arc.coords.v_of(zs)
    if half:
        c = flow.center
        ts, xs, vs = (np.concatenate([ts, ts + arc.time]), np.concatenate([xs, 2 * c - xs]),
                      np.concatenate([vs, -vs]))
    grid = np.linspace(0.0, period, n_points)
    t = np.concatenate([ts, grid])
    on_grid = sol(grid)  # one call: each evaluation walks the dense output's segments
    x_all, v_all = np.concatenate([xs, on_grid[0]]), np.concatenate([vs, on_grid[1]])
    t, keep = np.unique(t, return_index=True)
    xv = np.vstack([x_all[keep], v_all[keep]])
    inside = (t >= 0) & (t <= period)
    t, xv = t[inside], xv[:, inside]
    x0, v0 = flow.point(arc.a)
    x_range = _extremes(lambda s: sol(s)[0], t, xv[0])
    v_range = _extremes(lambda s: sol(s)[1], t, xv[1])
    if half:  # the second half is the mirror image of the first
        c = flow.center
        x_range = (min(x_range[0], 2 * c - x_range[1]), max(x_range[1], 2 * c - x_range[0]))
        v_range = (min(v_range[0], -v_range[1]), max(v_range[1], -v_range[0]))
    method = flow.method + (" (Liénard coordinates)" if arc.coords.name == "lienard" else "")
    orbit = Trajectory(
        t=t, x=xv[0], v=xv[1], system=flow.system, success=True, message=message, method=method,
        nfev=arc.nfev, events={"section": np.array([0.0, period])},
        event_states={"section": np.array([[x0, v0], [x0, v0]])}, sol=sol,
    )
    return LimitCycle(
        period=period,
        amplitude=x_range[1],
        multiplier=multiplier,
        log_multiplier=log_mult,
        stable=log_mult < 0,
        orbit=orbit,
        point=(float(x0), float(v0)),
        x_range=x_range,
        v_range=v_range,
        section=flow.section,
        symmetric=half,
        method=flow.method,
        coordinates=arc.coords.name,
        iterations=iterations,
        residual=residual,
        message=message,
    )


# -- public functions --------------------------------------------------------------------------
def _common(
    system: System,
    section: str,
    center: float,
    rtol: float,
    atol: float | None,
    method: str,
    coordinates: str,
    symmetric: bool | str,
    max_time: float | None,
    scale: float,
) -> tuple[_Flow, bool, float | None]:
    _check_system(system)
    center = val.finite("center", center)
    flow, half = _make_flow(
        system, section=section, center=center, rtol=rtol, atol=atol, method=method,
        coordinates=coordinates, symmetric=symmetric, guess_scale=scale,
    )
    t_max = None if max_time is None else val.positive("max_time", max_time)
    return flow, half, t_max


def _check_a(name: str, a: float, flow: _Flow) -> float:
    a = val.finite(name, a)
    lo = _lower_bound(flow)
    if a <= lo:
        what = f"> center = {lo:g} (a right turning point x)" if flow.section == "v=0" else (
            "> 0 (the upward velocity at x = center)"
        )
        raise ValueError(f"{name} must be {what} for section {flow.section!r}, got {a!r}")
    return a


def return_map(
    system: System,
    a: float,
    *,
    section: str = "v=0",
    center: float = 0.0,
    half: bool = False,
    rtol: float = 1e-10,
    atol: float | None = None,
    method: str = "auto",
    coordinates: str = "auto",
    max_time: float | None = None,
) -> ReturnMap:
    """Evaluate the Poincaré return map ``P(a)`` and its slope ``P'(a)``.

    Parameters
    ----------
    system : System
        A smooth oscillator.
    a : float
        Start on the section: the turning point ``x = a > center`` (``section="v=0"``)
        or the upward velocity ``v = a > 0`` at ``x = center`` (``section="x=0"``).
    section : {"v=0", "x=0"}
        The Poincaré section.
    center : float
        The equilibrium the orbits turn around.
    half : bool
        The half-turn map of an odd-symmetric system, mirrored back onto the section
        (``P = H o H``); its fixed points are the same cycles.
    rtol, atol, method, coordinates, max_time
        As in :func:`limit_cycle`.

    Returns
    -------
    ReturnMap

    Examples
    --------
    >>> import oscillators as osc
    >>> r = return_map(osc.van_der_pol(0.1), 1.0)       # amplitudes grow inside the cycle
    >>> r.displacement > 0, round(r.time, 2)
    (True, 6.27)
    """
    flow, _, t_max = _common(system, section, center, rtol, atol, method, coordinates, False,
                             max_time, abs(float(a)) if np.isfinite(a) else 1.0)
    a = _check_a("a", a, flow)
    if not isinstance(half, bool):
        raise ValueError(f"half must be True or False, got {half!r}")
    if half and not _is_odd(system, flow.center):
        raise ValueError("half=True needs an odd-symmetric system: accel(-x, -v) = -accel(x, v)")
    try:
        arc = flow.run(a, half, t_max)
    except _NoReturn as exc:
        raise NoCycleError(str(exc)) from None
    return ReturnMap(arc.a, arc.value, arc.derivative, arc.time, arc.q, half)


def limit_cycle(
    system: System,
    *,
    guess: float | None = None,
    section: str = "v=0",
    center: float = 0.0,
    rtol: float = 1e-10,
    atol: float | None = None,
    xtol: float = 1e-12,
    max_iter: int = 50,
    method: str = "auto",
    coordinates: str = "auto",
    symmetric: bool | str = "auto",
    max_time: float | None = None,
    n_points: int = 200,
) -> LimitCycle:
    """The limit cycle through (or near) a point of a Poincaré section.

    Solves ``P(a) = a`` for the return map of the section by a safeguarded Newton
    iteration whose derivative comes from Liouville's formula (see the module docstring).
    Stable and unstable cycles are found alike; the integrator, the coordinates and the
    use of symmetry are chosen automatically.

    Parameters
    ----------
    system : System
        A smooth, non-conservative oscillator. Parameters named ``mu`` or ``eps`` must be
        > 0 (self-excitation).
    guess : float, optional
        Start of the iteration on the section (a turning point ``x`` for ``"v=0"``, an
        upward velocity for ``"x=0"``). Default ``center + 2`` (the van der Pol amplitude
        of the averaging method) or 2.
    section : {"v=0", "x=0"}
        Right turning points ``v = 0, x > center`` (default), or upward crossings of
        ``x = center``.
    center : float
        The equilibrium inside the cycle (0 for the oscillators of the chapter).
    rtol, atol : float
        Integrator tolerances (``atol`` defaults to ``rtol / 100``; LSODA, whose global
        error is looser, runs at a tenth of both). The period is then accurate to about
        ``rtol`` (measured for van der Pol from ``mu = 0.01`` to ``1000``).
    xtol : float
        Relative tolerance of the section point; the iteration also stops when the Newton
        step is down to the integration noise.
    max_iter : int
        Maximum number of map evaluations.
    method : str
        ``"auto"`` (LSODA for ``system.stiffness >= 10``, else DOP853) or any
        ``solve_ivp`` method.
    coordinates : {"auto", "phase", "lienard"}
        ``"auto"`` uses Liénard coordinates for stiff systems of Liénard form with a
        polynomial damping coefficient.
    symmetric : {"auto", True, False}
        Use the half-turn map; ``"auto"`` detects odd symmetry about ``(center, 0)``.
    max_time : float, optional
        Longest time to wait for one (half) return; by default ``50 (2 pi + 2 stiffness
        a^2)`` for a start ``a`` (``a >= 1``), since relaxation orbits need a time growing
        like ``stiffness a^2``.
    n_points : int
        Number of uniform samples added to the solver steps in ``orbit``.

    Returns
    -------
    LimitCycle

    Raises
    ------
    NoCycleError
        When there is no isolated periodic orbit to converge to from ``guess``.
    ValueError
        For bad input (non-finite or out-of-range values, a conservative or non-smooth
        system, ``mu <= 0``).

    Examples
    --------
    >>> import oscillators as osc
    >>> lc = limit_cycle(osc.van_der_pol(1000.0))          # stiff: no method to choose
    >>> round(lc.period, 5), lc.coordinates
    (1614.40113, 'lienard')
    >>> round(lc.log_multiplier / 1000.0**2, 3)             # about -(3/2 + 2 ln 2)
    -2.887
    """
    flow, half, t_max = _common(system, section, center, rtol, atol, method, coordinates,
                                symmetric, max_time, 2.0 if guess is None else 1.0)
    if guess is None:
        guess = _lower_bound(flow) + 2.0
    a0 = _check_a("guess", guess, flow)
    xtol = val.in_range("xtol", xtol, 0.0, 1e-2)
    max_iter = val.integer("max_iter", max_iter, 1)
    n_points = val.integer("n_points", n_points, 2)
    arc, res, it, msg = _newton(flow, a0, half, t_max, xtol, max_iter)
    return _build_cycle(flow, arc, res, it, msg, n_points)


def limit_cycles(
    system: System,
    a_range: Sequence[float],
    *,
    n: int = 40,
    section: str = "v=0",
    center: float = 0.0,
    rtol: float = 1e-10,
    atol: float | None = None,
    xtol: float = 1e-12,
    max_iter: int = 50,
    method: str = "auto",
    coordinates: str = "auto",
    symmetric: bool | str = "auto",
    max_time: float | None = None,
    n_points: int = 200,
) -> CycleScan:
    """All limit cycles crossing an interval of the section, stable and unstable.

    ``P(a) - a`` is evaluated on ``n`` equally spaced points of ``a_range``; each sign
    change is refined by Newton steps kept inside the bracket. Cycles that touch the
    section tangentially (semi-stable, a double root) or two cycles closer than the grid
    spacing can be missed: refine ``n``.

    Parameters
    ----------
    system : System
        A smooth, non-conservative oscillator.
    a_range : (float, float)
        ``(a_min, a_max)`` on the section, ``center < a_min < a_max``.
    n : int
        Number of grid points (>= 2).
    section, center, rtol, atol, xtol, max_iter, method, coordinates, symmetric, max_time,
    n_points
        As in :func:`limit_cycle`.

    Returns
    -------
    CycleScan
        Iterable over the cycles, with the scanned displacement ``P(a) - a``.

    Examples
    --------
    >>> import oscillators as osc, sympy as sp
    >>> s = osc.weakly_nonlinear(sp.sin(sp.Symbol("v")), 0.1)     # textbook Exercise 5.8
    >>> scan = limit_cycles(s, (2.0, 12.0), n=11, rtol=1e-8)
    >>> [(round(c.amplitude, 2), c.stable) for c in scan]
    [(3.83, True), (7.02, False), (10.17, True)]
    """
    try:
        a_min, a_max = (float(v) for v in a_range)
    except (TypeError, ValueError):
        raise ValueError(f"a_range must be a pair (a_min, a_max), got {a_range!r}") from None
    flow, half, t_max = _common(system, section, center, rtol, atol, method, coordinates,
                                symmetric, max_time, abs(a_max) if np.isfinite(a_max) else 1.0)
    a_min, a_max = _check_a("a_range[0]", a_min, flow), _check_a("a_range[1]", a_max, flow)
    if a_max <= a_min:
        raise ValueError(f"a_range must have a_min < a_max, got {a_range!r}")
    n = val.integer("n", n, 2)
    xtol = val.in_range("xtol", xtol, 0.0, 1e-2)
    max_iter = val.integer("max_iter", max_iter, 1)
    n_points = val.integer("n_points", n_points, 2)
    grid = np.linspace(a_min, a_max, n)
    disp = np.full(n, np.nan)
    for k, a in enumerate(grid):
        try:
            disp[k] = flow.run(float(a), half, t_max).value - a
        except _NoReturn:
            pass
    cycles: list[LimitCycle] = []
    for k in range(n - 1):
        g0, g1 = disp[k], disp[k + 1]
        if not (np.isfinite(g0) and np.isfinite(g1)) or g0 * g1 > 0:
            continue
        if g0 == 0 and k > 0 and disp[k - 1] * g1 < 0:
            continue  # already bracketed by the previous interval
        a0 = grid[k] - g0 * (grid[k + 1] - grid[k]) / (g1 - g0) if g1 != g0 else grid[k]
        bracket = (float(grid[k]), float(g0), float(grid[k + 1]), float(g1))
        arc, res, it, msg = _newton(flow, float(a0), half, t_max, xtol, max_iter, bracket)
        cycles.append(_build_cycle(flow, arc, res, it, msg, n_points))
    return CycleScan(cycles=cycles, a=grid, displacement=disp, half=half)
