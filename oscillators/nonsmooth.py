"""Friction oscillators: Coulomb friction, a braking zone, quadratic damping and stick-slip.

Dry friction makes the vector field discontinuous, so these systems are *hybrid*: a set of
modes, each with a smooth law of motion, and events that switch between them. The
friction law is never smoothed (no ``tanh``, no ``sign`` inside a right-hand side): every
slip mode has a constant-sign friction branch and is integrated by ``solve_ivp`` up to its
switching event; sticking is a mode of its own whose motion (rest, or riding along with a
belt at speed ``v0``) is known exactly, and whose end (the friction needed to stick
exceeds the threshold) is computed in closed form. So there is no chattering: a mode
switch happens only where the physics switches.

Contents (textbook Sections 5.2-5.3):

* :func:`coulomb` -- ``x'' + x = -c0 sgn(x')`` (Eqs. (5.15)-(5.16)) and
  :func:`coulomb_turning_points`, the exact sequence from the energy balance (5.19);
* :func:`braking_zone` -- a spring with a braking force acting only in ``|x| <= w``
  (Exercise 5.5), :func:`braking_zone_turning_points` and the counting rule
  :func:`braking_zone_half_vibrations`;
* :func:`turbulent_turning_points` -- quadratic damping, Eq. (5.17), for a linear spring,
  the pendulum of Exercise 5.6, or any potential;
* :func:`stick_slip` (Eqs. (5.25)-(5.26)) and :func:`froude_pendulum` (Example 5.8,
  Exercise 5.7) on a moving belt or shaft, and :func:`stick_slip_cycle`, the limit cycle
  that is reached in finite time.

Examples
--------
>>> s = coulomb(0.5)
>>> tr = s.integrate((3.2, 0.0), 20.0)
>>> [round(float(x), 9) for x in tr.event_states["turning"][:, 0]]
[-2.2, 1.2, -0.2]
>>> tr.modes[-1], round(float(tr.x[-1]), 9)
('stick', -0.2)
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any, ClassVar

import numpy as np
import sympy as sp
from scipy.integrate import quad, solve_ivp
from scipy.optimize import brentq

from . import _validate as val
from .systems import System, Trajectory

__all__ = [
    "BeltEquilibrium",
    "BeltFriction",
    "BrakingSequence",
    "BrakingZone",
    "Coulomb",
    "CoulombSequence",
    "StickSlipCycle",
    "TurbulentSequence",
    "braking_zone",
    "braking_zone_half_vibrations",
    "braking_zone_turning_points",
    "coulomb",
    "coulomb_turning_points",
    "friction_law",
    "froude_pendulum",
    "stick_slip",
    "stick_slip_cycle",
    "turbulent_turning_points",
]

Array = np.ndarray
Rhs = Callable[[float, Array], list[float]]
#: Relative tolerance for a turning point on the edge of a sticky zone (integration error).
_EDGE = 1e-9
#: An event: (label, g(x, v), direction); the mode ends where g crosses 0 in that direction.
Event = tuple[str, Callable[[float, float], float], float]


# -- the event-driven engine ---------------------------------------------------------------
@dataclass
class _Segment:
    """One mode on ``[t0, t1]``: dense output of a slip, or the exact motion of a stick."""

    mode: str
    t0: float
    t1: float
    sol: Any = None
    x0: float = 0.0
    v: float = 0.0
    steps: Array | None = None

    def __call__(self, t: Array) -> Array:
        if self.sol is None:
            return np.vstack([self.x0 + self.v * (t - self.t0), np.full_like(t, self.v)])
        return self.sol(t)


class _PiecewiseSol:
    """Dense output of a hybrid trajectory: ``sol(t)`` gives the state(s) ``(x, v)``."""

    def __init__(self, segments: list[_Segment]) -> None:
        self.segments = segments
        self.starts = np.array([s.t0 for s in segments])

    def __call__(self, t: Array | float) -> Array:
        t = np.asarray(t, dtype=float)
        flat = t.ravel()
        idx = np.clip(np.searchsorted(self.starts, flat, side="right") - 1, 0,
                      len(self.segments) - 1)
        out = np.empty((2, flat.size))
        for k in np.unique(idx):
            m = idx == k
            out[:, m] = self.segments[k](flat[m])
        return out.reshape((2, *t.shape))


@dataclass
class _UserEvent:
    name: str
    fn: Callable[[float, float, float], float]
    direction: float
    terminal: int  # 0: record only; k: stop at the k-th occurrence


def _user_events(events: Any) -> list[_UserEvent]:
    """Events as passed by :func:`oscillators.simulate` (``Event`` objects) or callables."""
    if events is None:
        return []
    items = list(events) if isinstance(events, (list, tuple)) else [events]
    out = []
    for e in items:
        fn = getattr(e, "fn", e)
        if isinstance(e, str) or not callable(fn):
            raise ValueError("events must be Event objects or callables fn(t, x, v) (named "
                             f"events are resolved by oscillators.simulate), got {e!r}")
        name = getattr(e, "name", None) or getattr(fn, "__name__", "event")
        terminal = getattr(e, "terminal", False)
        out.append(_UserEvent(str(name), fn, float(getattr(e, "direction", 0.0)), int(terminal)))
    return out


@dataclass
class _Run:
    segments: list[_Segment]
    switches: list[tuple[float, str, str, float, float]]
    turning: list[tuple[float, float, float]]
    success: bool
    message: str
    nfev: int
    t_end: float
    sticks_forever: bool = False
    user: dict[str, list[tuple[float, float, float]]] = field(default_factory=dict)


class _Stop(Exception):
    """A terminal user event: the run ends at ``t``."""

    def __init__(self, t: float, message: str) -> None:
        super().__init__(message)
        self.t, self.message = t, message


@dataclass(frozen=True, eq=False, repr=False)
class _Hybrid(System):
    """A non-smooth oscillator integrated mode by mode (subclasses define the modes)."""

    smooth: ClassVar[bool] = False
    stick_mode: ClassVar[str] = "stick"

    # -- what a subclass defines -------------------------------------------------------------
    def _initial_mode(self, x: float, v: float) -> str:
        raise NotImplementedError

    def _rhs(self, mode: str) -> Rhs:
        raise NotImplementedError

    def _events(self, mode: str) -> list[Event]:
        raise NotImplementedError

    def _transition(self, mode: str, label: str, x: float, v: float) -> tuple[str, float, float]:
        raise NotImplementedError

    def _stick_velocity(self) -> float:
        return 0.0

    def _stick_exit(self, x: float) -> tuple[float, str, float, float] | None:
        """``(duration, next mode, x, v)`` at the end of a stick, or None (sticks forever)."""
        return None

    def _forever_message(self) -> str:
        return "came to rest in the sticky zone"

    # -- the engine ----------------------------------------------------------------------------
    def _run(
        self,
        y0: Sequence[float],
        t_end: float,
        *,
        t_start: float = 0.0,
        rtol: float = 1e-11,
        atol: float = 1e-13,
        max_step: float = math.inf,
        max_switches: int = 100_000,
        stop: Callable[[tuple[float, str, str, float, float]], bool] | None = None,
        mode: str | None = None,
        user_events: Sequence[_UserEvent] = (),
    ) -> _Run:
        x, v = float(y0[0]), float(y0[1])
        mode = self._initial_mode(x, v) if mode is None else mode
        run = _Run([], [], [], True, f"reached t_end = {t_end:g}", 0, t_start,
                   user={e.name: [] for e in user_events})
        t = t_start
        try:
            while t < t_end:
                if len(run.switches) >= max_switches:
                    run.success = False
                    run.message = (f"stopped after {max_switches} mode switches (max_switches) "
                                   f"at t = {t:g}")
                    break
                if mode == self.stick_mode:
                    nxt = self._stick_phase(run, t, x, t_end, user_events)
                else:
                    nxt = self._slip_phase(run, mode, t, x, v, t_end, rtol, atol, max_step,
                                           user_events)
                if nxt is None:
                    break
                run.switches.append(nxt)
                self._junction_events(run, nxt, user_events)
                t, _, mode, x, v = nxt
                if stop is not None and stop(nxt):
                    break
        except _Stop as hit:
            run.message = hit.message
            seg = run.segments[-1]
            seg.t1 = hit.t
            if seg.steps is not None:
                seg.steps = np.append(seg.steps[seg.steps < hit.t], hit.t)
            run.turning = [p for p in run.turning if p[0] <= hit.t]
        run.t_end = max(t, run.segments[-1].t1) if run.segments else t
        return run

    def _stick_phase(
        self, run: _Run, t: float, x: float, t_end: float, user_events: Sequence[_UserEvent]
    ) -> tuple[float, str, str, float, float] | None:
        """Stick from ``(t, x)``; returns the switch ``(t, old, new, x, v)`` or None."""
        vs = self._stick_velocity()
        exit_ = self._stick_exit(x)
        if exit_ is not None and exit_[0] == 0.0:  # leaves at once (e.g. stuck exactly at C)
            return t, self.stick_mode, exit_[1], exit_[2], exit_[3]
        t1 = t_end if exit_ is None else min(t_end, t + exit_[0])
        seg = _Segment(self.stick_mode, t, t1, x0=x, v=vs)
        run.segments.append(seg)
        self._user_roots_stick(run, seg, user_events)
        if exit_ is None:
            run.sticks_forever, run.message = True, self._forever_message()
            return None
        if t + exit_[0] >= t_end:
            return None
        return t + exit_[0], self.stick_mode, exit_[1], exit_[2], exit_[3]

    def _slip_phase(
        self, run: _Run, mode: str, t: float, x: float, v: float, t_end: float, rtol: float,
        atol: float, max_step: float, user_events: Sequence[_UserEvent],
    ) -> tuple[float, str, str, float, float] | None:
        """One slip mode up to its switching event; returns the switch or None."""
        events = self._events(mode)
        funcs: list[Callable[[float, Array], float]] = []
        for _label, g, direction in events:

            def ev(tt: float, y: Array, g: Callable[[float, float], float] = g) -> float:
                return g(y[0], y[1])

            ev.terminal, ev.direction = True, direction  # type: ignore[attr-defined]
            funcs.append(ev)

        def turn(tt: float, y: Array) -> float:
            return y[1]

        funcs.append(turn)
        for ue in user_events:

            def uev(tt: float, y: Array, fn: Callable[..., float] = ue.fn) -> float:
                return float(fn(tt, y[0], y[1]))

            uev.direction = ue.direction  # type: ignore[attr-defined]
            funcs.append(uev)
        sol = solve_ivp(self._rhs(mode), (t, t_end), [x, v], method="DOP853", rtol=rtol,
                        atol=atol, max_step=max_step, events=funcs, dense_output=True)
        run.nfev += sol.nfev
        if sol.status == -1:
            run.success, run.message = False, f"integration failed in mode {mode!r}: {sol.message}"
            return None
        t1 = float(sol.t[-1])
        run.segments.append(_Segment(mode, t, t1, sol=sol.sol, steps=sol.t))
        eps = 1e-12 * (1.0 + abs(t))
        n_own = len(events)
        run.turning += [(float(te), float(ye[0]), 0.0) for te, ye in
                        zip(sol.t_events[n_own], sol.y_events[n_own], strict=True) if te > t + eps]
        for k, ue in enumerate(user_events):
            hits = [(float(te), float(ye[0]), float(ye[1])) for te, ye in
                    zip(sol.t_events[n_own + 1 + k], sol.y_events[n_own + 1 + k], strict=True)
                    if te > t + eps]
            self._record(run, ue, hits)
        if sol.status != 1:
            return None
        fired = [i for i in range(n_own) if sol.t_events[i].size]
        k = min(fired, key=lambda i: abs(sol.t_events[i][-1] - t1))
        label = events[k][0]
        xe, ve = (float(c) for c in sol.y_events[k][-1])
        new, xe, ve = self._transition(mode, label, xe, ve)
        if label == "turn" and not (run.turning and abs(run.turning[-1][0] - t1) <= eps):
            run.turning.append((t1, xe, 0.0))
        return t1, mode, new, xe, ve

    def _user_roots_stick(self, run: _Run, seg: _Segment, user_events: Sequence[_UserEvent]
                          ) -> None:
        if not user_events or not seg.t1 > seg.t0:
            return
        ts = np.linspace(seg.t0, seg.t1, 129)
        eps = 1e-12 * (1.0 + abs(seg.t0))
        for ue in user_events:

            def h(tt: float, ue: _UserEvent = ue) -> float:
                x, v = seg(np.array([tt]))[:, 0]
                return float(ue.fn(tt, x, v))

            vals = np.array([h(tt) for tt in ts])
            hits = []
            for a, b, ga, gb in zip(ts[:-1], ts[1:], vals[:-1], vals[1:], strict=True):
                up, down = ga < 0 <= gb, ga > 0 >= gb
                if (up and ue.direction >= 0) or (down and ue.direction <= 0):
                    te = b if gb == 0 else brentq(h, a, b, xtol=1e-14)
                    if te > seg.t0 + eps:
                        x, v = seg(np.array([te]))[:, 0]
                        hits.append((float(te), float(x), float(v)))
            self._record(run, ue, hits)

    def _junction_events(self, run: _Run, switch: tuple[float, str, str, float, float],
                         user_events: Sequence[_UserEvent]) -> None:
        """Events whose zero falls exactly on a mode switch (e.g. ``v = 0`` for Coulomb).

        The sign just before comes from the finished segment, the sign just after from a
        short step of the next mode's law of motion.
        """
        if not user_events:
            return
        t1, _, new, x1, v1 = switch
        h = 1e-8 * (1.0 + abs(t1))
        before = run.segments[-1](np.array([t1 - h]))[:, 0]
        if new == self.stick_mode:
            vs = self._stick_velocity()
            after = (x1 + h * vs, vs)
        else:
            dx, dv = self._rhs(new)(t1, np.array([x1, v1]))
            after = (x1 + h * dx, v1 + h * dv)
        for ue in user_events:
            if run.user[ue.name] and abs(run.user[ue.name][-1][0] - t1) <= 10 * h:
                continue
            ga, gb = float(ue.fn(t1 - h, *before)), float(ue.fn(t1 + h, *after))
            up, down = ga < 0 < gb, ga > 0 > gb
            if (up and ue.direction >= 0) or (down and ue.direction <= 0):
                self._record(run, ue, [(t1, x1, v1)])

    @staticmethod
    def _record(run: _Run, ue: _UserEvent, hits: list[tuple[float, float, float]]) -> None:
        for hit in hits:
            run.user[ue.name].append(hit)
            if ue.terminal and len(run.user[ue.name]) >= ue.terminal:
                raise _Stop(hit[0], f"terminal event {ue.name!r} at t = {hit[0]:g}")

    def integrate(
        self,
        y0: Sequence[float],
        t_end: float,
        *,
        rtol: float = 1e-11,
        atol: float = 1e-13,
        n_points: int = 2001,
        t_eval: Sequence[float] | None = None,
        t_start: float = 0.0,
        max_step: float = math.inf,
        events: Any = None,
        dense: bool = True,
        max_switches: int = 100_000,
    ) -> Trajectory:
        """Event-driven integration from ``y0 = (x0, v0)`` over ``[t_start, t_end]``.

        Parameters
        ----------
        y0 : (float, float)
            Initial state (one point; ensembles go through :func:`oscillators.simulate`).
        t_end : float
            Final time, > ``t_start``.
        rtol, atol : float
            Tolerances of DOP853 inside each slip mode.
        n_points : int
            Uniform samples added to the solver's steps (ignored when ``t_eval`` is given).
        t_eval : array_like, optional
            Exactly the sample times to return.
        t_start : float
            Initial time.
        max_step : float
            Largest step inside a slip mode.
        events : Event, callable ``fn(t, x, v)`` or a list of them, optional
            Extra events to locate (attributes ``name``, ``direction``, ``terminal`` as in
            :class:`oscillators.simulate.Event`), reported under their names.
        dense : bool
            Accepted for :func:`oscillators.simulate`; the dense output ``sol`` is always
            kept (it is exact in the sticking modes).
        max_switches : int
            Safety stop against runaway switching (never reached by these models).

        Returns
        -------
        Trajectory
            With ``modes`` (the mode of each sample), ``events["turning"]`` (times where a
            slip reaches ``v = 0``, including a final one where the mass comes to rest;
            states in ``event_states``), ``events["switch"]`` (mode switches) and the extra
            events (an extra event named ``"turning"``, as :func:`oscillators.simulate`
            passes it, replaces the built-in one and counts sign changes of ``v`` only).
        """
        y0 = val.state("y0", y0)
        if y0.ndim != 1:
            raise ValueError("y0 must be one state (x0, v0): hybrid systems are integrated one "
                             "initial condition at a time")
        t_start = val.finite("t_start", t_start)
        t_end = val.finite("t_end", t_end)
        if not t_end > t_start:
            raise ValueError(f"t_end must be > t_start = {t_start:g}, got {t_end!r}")
        rtol = val.in_range("rtol", rtol, 1e-13, 1e-3)
        atol = val.positive("atol", atol)
        max_step = math.inf if max_step == math.inf else val.positive("max_step", max_step)
        n_points = val.integer("n_points", n_points, 2)
        max_switches = val.integer("max_switches", max_switches, 1)
        if not isinstance(dense, bool):
            raise ValueError(f"dense must be True or False, got {dense!r}")
        user = _user_events(events)
        run = self._run(y0, t_end, t_start=t_start, rtol=rtol, atol=atol, max_step=max_step,
                        max_switches=max_switches, user_events=user)
        return self._trajectory(run, n_points, t_eval, t_start, t_end)

    def _trajectory(
        self, run: _Run, n_points: int, t_eval: Sequence[float] | None, t_start: float = 0.0,
        t_end: float | None = None,
    ) -> Trajectory:
        segs = run.segments
        sol = _PiecewiseSol(segs)
        if t_eval is not None:
            t = np.asarray(t_eval, dtype=float)
            if t.ndim != 1 or not np.all(np.isfinite(t)):
                raise ValueError("t_eval must be a 1-d array of finite times")
            hi = run.t_end if t_end is None else t_end
            if t.size and (t.min() < t_start or t.max() > hi + 1e-12 * (1 + abs(hi))):
                raise ValueError(f"t_eval must lie in [{t_start:g}, {hi:g}]")
            t = t[t <= run.t_end]  # a terminal event may have ended the run earlier
        else:
            parts = [np.linspace(t_start, run.t_end, n_points)]
            for s in segs:
                parts.append(s.steps if s.steps is not None else np.array([s.t0, s.t1]))
            t = np.unique(np.concatenate(parts))
            t = t[t <= run.t_end]
        xv = sol(t)
        starts = np.array([s.t0 for s in segs])
        idx = np.clip(np.searchsorted(starts, t, side="right") - 1, 0, len(segs) - 1)
        modes = np.array([segs[i].mode for i in idx], dtype=object)
        sw, tp = run.switches, run.turning
        events = {"turning": np.array([p[0] for p in tp]),
                  "switch": np.array([s[0] for s in sw])}
        states = {"turning": np.array([[p[1], p[2]] for p in tp]).reshape(-1, 2),
                  "switch": np.array([[s[3], s[4]] for s in sw]).reshape(-1, 2)}
        for name, hits in run.user.items():
            events[name] = np.array([h[0] for h in hits])
            states[name] = np.array([[h[1], h[2]] for h in hits]).reshape(-1, 2)
        return Trajectory(
            t=t, x=xv[0], v=xv[1], system=self, success=run.success, message=run.message,
            method="event-driven (DOP853 per mode, exact sticking)", nfev=run.nfev,
            events=events, event_states=states, sol=sol, modes=modes,
        )


def _zeros_like(x: Any, v: Any) -> Array:
    return np.zeros(np.broadcast(np.asarray(x), np.asarray(v)).shape)


# -- Coulomb friction ------------------------------------------------------------------------
@dataclass(frozen=True, eq=False, repr=False)
class Coulomb(_Hybrid):
    """``x'' + x = -c0 sgn(x')`` with sticking for ``|x| <= c0`` (see :func:`coulomb`).

    Modes: ``"slip+"`` (``v > 0``, a half circle about ``-c0``), ``"slip-"`` (``v < 0``,
    about ``+c0``) and ``"stick"`` (rest, forever).
    """

    c0: float = 0.25

    def _initial_mode(self, x: float, v: float) -> str:
        if v > 0:
            return "slip+"
        if v < 0:
            return "slip-"
        if abs(x) <= self.c0:
            return "stick"
        return "slip-" if x > 0 else "slip+"

    def _rhs(self, mode: str) -> Rhs:
        centre = -self.c0 if mode == "slip+" else self.c0
        return lambda t, y: [y[1], centre - y[0]]

    def _events(self, mode: str) -> list[Event]:
        return [("turn", lambda x, v: v, -1.0 if mode == "slip+" else 1.0)]

    def _transition(self, mode: str, label: str, x: float, v: float) -> tuple[str, float, float]:
        # a turning point on the edge of the sticky zone (up to integration error) sticks
        if abs(x) <= self.c0 * (1 + _EDGE):
            return "stick", x, 0.0
        return self._initial_mode(x, 0.0), x, 0.0


def coulomb(f0_over_k: float = 0.25) -> Coulomb:
    """The mass-spring oscillator with Coulomb friction, textbook Eqs. (5.15)-(5.16).

    Dimensionless (``omega0 = 1``): ``x'' + x = -c0 sgn(x')`` while sliding, with
    ``c0 = f0/k``; at rest the friction force takes any value up to ``f0``, so the mass
    sticks where ``|x| <= c0`` (the sticky zone).

    Parameters
    ----------
    f0_over_k : float
        ``c0 = f0/k``, the half-width of the sticky zone, > 0.

    Examples
    --------
    >>> s = coulomb(0.25)
    >>> s.smooth, float(s.accel(1.0, 0.5)), float(s.accel(0.2, 0.0))
    (False, -1.25, 0.0)
    """
    c0 = val.positive("f0_over_k", f0_over_k)

    def accel(x: Array, v: Array) -> Array:
        # for vector-field plots only; integration goes mode by mode
        x, v = np.asarray(x, float), np.asarray(v, float)
        at_rest = np.where(np.abs(x) <= c0, 0.0, np.where(x > 0, c0 - x, -c0 - x))
        return np.where(v > 0, -x - c0, np.where(v < 0, -x + c0, at_rest)) + _zeros_like(x, v)

    return Coulomb(
        "Coulomb friction", accel, params={"c0": c0},
        potential=lambda x: 0.5 * np.asarray(x, float) ** 2,
        equation=rf"\ddot x + x = -{c0:g}\,\mathrm{{sgn}}(\dot x)", c0=c0,
    )


@dataclass
class CoulombSequence:
    """Turning points of the Coulomb oscillator released from rest (textbook Fig. 5.9/5.10).

    Attributes
    ----------
    turning_points : ndarray
        ``x_0, x_1, ..., x_n``; the last lies in the sticky zone ``|x| <= c0``.
    energies : ndarray
        ``k x_i^2 / 2`` at the turning points.
    centres : ndarray
        Centre of the half circle of swing ``i`` (from ``x_i`` to ``x_{i+1}``): ``-c0``
        for a swing to the right (``x' > 0``), ``+c0`` to the left.
    radii : ndarray
        ``|x_i| - c0``.
    slopes : ndarray
        Slope ``-/+ f0`` of the energy line ``E(x) = E_i - f0 |x - x_i|`` of swing ``i``.
    half_vibrations : int
        Number of swings.
    rest_position : float
        Where the mass sticks.
    times : ndarray
        Times of the turning points (each swing lasts ``pi`` with ``omega0 = 1``).
    c0, k : float
        Sticky half-width ``f0/k`` and stiffness (``f0 = k c0``).
    """

    turning_points: Array
    energies: Array
    centres: Array
    radii: Array
    slopes: Array
    half_vibrations: int
    rest_position: float
    times: Array
    c0: float
    k: float

    def half_circle(self, i: int, n: int = 101) -> tuple[Array, Array]:
        """``(x, y)`` on the phase curve of swing ``i`` (``y = x'/omega0``)."""
        i = val.integer("i", i, 0)
        if i >= self.half_vibrations:
            raise ValueError(f"i must be < half_vibrations = {self.half_vibrations}, got {i}")
        c, r = self.centres[i], self.radii[i]
        # to the right (upper half plane) theta runs pi -> 0, to the left 0 -> -pi
        theta = np.linspace(np.pi, 0.0, n) if c < 0 else np.linspace(0.0, -np.pi, n)
        return c + r * np.cos(theta), r * np.sin(theta)

    def energy_line(self, i: int, x: Array) -> Array:
        """Total energy ``E_i - f0 |x - x_i|`` along swing ``i`` (textbook Eq. (5.19))."""
        i = val.integer("i", i, 0)
        if i >= self.half_vibrations:
            raise ValueError(f"i must be < half_vibrations = {self.half_vibrations}, got {i}")
        x = np.asarray(x, float)
        return self.energies[i] - self.k * self.c0 * np.abs(x - self.turning_points[i])


def coulomb_turning_points(x0: float, c0: float, *, k: float = 1.0) -> CoulombSequence:
    """The exact turning points of the Coulomb oscillator from the energy balance (5.19).

    Released from rest at ``x0``, each swing is a half circle about ``-/+ c0`` and ends at
    ``x_{i+1} = -(x_i - 2 c0)`` (for ``x_i > c0``) or ``-(x_i + 2 c0)`` (for
    ``x_i < -c0``): the amplitude drops by ``2 c0`` per swing and the energy by
    ``f0 |x_{i+1} - x_i|``, until ``|x_n| <= c0``, where the mass sticks.

    Parameters
    ----------
    x0 : float
        Release point (at rest).
    c0 : float
        ``f0/k``, > 0.
    k : float
        Stiffness, > 0 (it only scales the energies: ``E = k x^2 / 2``).

    Examples
    --------
    >>> seq = coulomb_turning_points(-3.3, 0.5)
    >>> [round(float(x), 12) for x in seq.turning_points], seq.half_vibrations
    ([-3.3, 2.3, -1.3, 0.3], 3)
    """
    x0 = val.finite("x0", x0)
    c0 = val.positive("c0", c0)
    k = val.positive("k", k)
    xs = [x0]
    while abs(xs[-1]) > c0 * (1 + 1e-12):  # (rounding: 2 c0 - x can land next to c0)
        xn = xs[-1]
        xs.append(2 * c0 - xn if xn > 0 else -2 * c0 - xn)
    x = np.array(xs)
    n = len(xs) - 1
    centres = np.where(x[:-1] > 0, c0, -c0)
    return CoulombSequence(
        turning_points=x, energies=0.5 * k * x**2, centres=centres,
        radii=np.abs(x[:-1]) - c0, slopes=np.where(x[:-1] < 0, -k * c0, k * c0),
        half_vibrations=n, rest_position=float(x[-1]), times=np.pi * np.arange(n + 1),
        c0=c0, k=k,
    )


# -- a braking zone (textbook Exercise 5.5) ----------------------------------------------------
@dataclass(frozen=True, eq=False, repr=False)
class BrakingZone(_Hybrid):
    """``m x'' + k x = f_r`` with a braking force ``f`` only in ``|x| <= w`` (Exercise 5.5).

    Modes: ``"free"`` (``|x| > w``), ``"brake+"`` / ``"brake-"`` (in the zone, moving right /
    left) and ``"stick"`` (at rest in the zone with ``k |x| <= f``).
    """

    k: float = 2.0
    f: float = 1.0
    half_width: float = 1.0
    mass: float = 1.0

    def turning_points(self, x0: float) -> BrakingSequence:
        """The exact sequence from rest at ``x0`` (see :func:`braking_zone_turning_points`)."""
        return braking_zone_turning_points(x0, k=self.k, f=self.f, half_width=self.half_width)

    def _at_rest(self, x: float) -> str:
        w = self.half_width
        if abs(x) <= w * (1 + _EDGE) and self.k * abs(x) <= self.f * (1 + _EDGE):
            return "stick"
        if abs(x) > w:
            return "free"
        return "brake-" if x > 0 else "brake+"

    def _initial_mode(self, x: float, v: float) -> str:
        if v == 0:
            return self._at_rest(x)
        if abs(x) > self.half_width:
            return "free"
        return "brake+" if v > 0 else "brake-"

    def _rhs(self, mode: str) -> Rhs:
        k, m = self.k, self.mass
        push = {"free": 0.0, "brake+": -self.f, "brake-": self.f}[mode]
        return lambda t, y: [y[1], (push - k * y[0]) / m]

    def _events(self, mode: str) -> list[Event]:
        w = self.half_width
        if mode == "free":
            return [("enter", lambda x, v: x - w, -1.0), ("enter", lambda x, v: x + w, 1.0)]
        if mode == "brake+":
            return [("exit", lambda x, v: x - w, 1.0), ("turn", lambda x, v: v, -1.0)]
        return [("exit", lambda x, v: x + w, -1.0), ("turn", lambda x, v: v, 1.0)]

    def _transition(self, mode: str, label: str, x: float, v: float) -> tuple[str, float, float]:
        w = self.half_width
        if label == "enter":
            return ("brake+" if v > 0 else "brake-"), math.copysign(w, x), v
        if label == "exit":
            xe = math.copysign(w, x)
            if abs(v) <= 1e-9 * math.sqrt(self.k / self.mass) * w:  # turning on the boundary
                return self._at_rest(xe), xe, 0.0
            return "free", xe, v
        return self._at_rest(x), x, 0.0


def braking_zone(
    k: float = 2.0, f: float = 1.0, half_width: float = 1.0, *, mass: float = 1.0
) -> BrakingZone:
    """A linear spring braked by a constant force only inside ``|x| <= half_width``.

    Textbook Exercise 5.5 (units N, cm): ``k = 2 N/cm``, ``f = 1 N``, zone ``|x| <= 1 cm``.
    Outside the zone the motion is free; inside, the force ``f`` opposes the motion and,
    at rest, holds the mass where ``k |x| <= f``.

    Parameters
    ----------
    k, f, half_width, mass : float
        Stiffness, braking force, half-width of the zone and mass, all > 0 (the mass only
        sets the time scale ``sqrt(m/k)``).

    Examples
    --------
    >>> s = braking_zone()
    >>> tr = s.integrate((-3.0, 0.0), 20.0)
    >>> [round(float(x) ** 2, 6) for x in tr.event_states["turning"][:4, 0]]
    [7.0, 5.0, 3.0, 1.0]
    >>> tr.modes[-1], abs(round(float(tr.x[-1]), 6))
    ('stick', 0.0)
    """
    k = val.positive("k", k)
    f = val.positive("f", f)
    w = val.positive("half_width", half_width)
    m = val.positive("mass", mass)

    def accel(x: Array, v: Array) -> Array:
        # for vector-field plots only; integration goes mode by mode
        x, v = np.asarray(x, float), np.asarray(v, float)
        inside = np.abs(x) <= w
        brake = np.where(v > 0, -f, np.where(v < 0, f, np.clip(k * x, -f, f)))
        return (-k * x + np.where(inside, brake, 0.0)) / m + _zeros_like(x, v)

    return BrakingZone(
        "braking zone", accel, params={"k": k, "f": f, "half_width": w, "mass": m},
        potential=lambda x: 0.5 * k / m * np.asarray(x, float) ** 2,
        equation=rf"{m:g}\,\ddot x + {k:g}\,x = f_r,\ |f_r| = {f:g}\ \mathrm{{for}}\ |x| \le {w:g}",
        k=k, f=f, half_width=w, mass=m,
    )


@dataclass
class BrakingSequence:
    """Turning points of the braking-zone oscillator released from rest (Exercise 5.5).

    Attributes
    ----------
    turning_points : ndarray
        ``x_0`` (release), the turning points, and last the rest position.
    energies : ndarray
        ``k x^2 / 2`` at those points (the total energy there, the mass being at rest).
    half_vibrations : int
        Number of swings between successive rests (the last one ends at rest).
    rest_position : float
        Where the mass finally sticks (``|x| <= f/k`` inside the zone).
    zone_crossings : int
        Number of complete crossings of the zone (each costs ``2 f w`` of energy).
    sticky_zone : tuple of float
        ``(-min(f/k, w), min(f/k, w))``.
    """

    turning_points: Array
    energies: Array
    half_vibrations: int
    rest_position: float
    zone_crossings: int
    sticky_zone: tuple[float, float]


def _next_turning_point(x: float, k: float, f: float, w: float) -> float:
    """From rest at ``x`` (which does not stick), the next point where ``v = 0``.

    The path toward the other side is cut into pieces with constant friction (0 outside
    the zone, ``f`` inside); on each the kinetic energy ``K`` is a quadratic in the
    distance ``tau`` travelled: ``K = K_p - (k p s + phi) tau - k tau^2 / 2``.
    """
    s = -1.0 if x > 0 else 1.0
    bounds = [b for b in (-s * w, s * w) if s * (b - x) > 0] + [s * math.inf]
    p, K = x, 0.0
    for q in bounds:
        phi = 0.0 if math.isinf(q) or abs(0.5 * (p + q)) > w else f
        b = k * p * s + phi
        disc = b * b + 2 * k * K
        tau = (-b + math.sqrt(disc)) / k if disc > 0 else 0.0
        if K == 0.0:
            tau = max(0.0, -2 * b / k)
        if tau <= s * (q - p):
            return p + s * tau
        K = K - b * s * (q - p) - 0.5 * k * (q - p) ** 2
        p = q
    raise AssertionError("unreachable: the last piece is unbounded")  # pragma: no cover


def braking_zone_turning_points(
    x0: float = -3.0, *, k: float = 2.0, f: float = 1.0, half_width: float = 1.0
) -> BrakingSequence:
    """The exact turning points of the braking-zone oscillator (textbook Exercise 5.5).

    Energy is conserved outside the zone and drops by ``f`` per unit of path inside it, so
    a complete crossing costs ``2 f w``. Each swing is followed piece by piece (free /
    braked) from the energy balance; a turning point inside the zone with ``k |x| <= f`` is
    the final rest.

    Parameters
    ----------
    x0 : float
        Release point (at rest), default -3 (cm).
    k, f, half_width : float
        Stiffness (2 N/cm), braking force (1 N) and zone half-width (1 cm), > 0.

    Examples
    --------
    >>> seq = braking_zone_turning_points()
    >>> [round(float(x) ** 2, 9) for x in seq.turning_points]
    [9.0, 7.0, 5.0, 3.0, 1.0, 0.0]
    >>> [round(float(e), 9) for e in seq.energies], seq.half_vibrations, seq.rest_position
    ([9.0, 7.0, 5.0, 3.0, 1.0, 0.0], 5, 0.0)
    """
    x0 = val.finite("x0", x0)
    k, f, w = val.positive("k", k), val.positive("f", f), val.positive("half_width", half_width)
    xs, crossings = [x0], 0
    tol = 1 + 1e-12  # (rounding next to the edges)
    while not (abs(xs[-1]) <= w * tol and k * abs(xs[-1]) <= f * tol):
        xn = _next_turning_point(xs[-1], k, f, w)
        if abs(xs[-1]) >= w and abs(xn) >= w and xn * xs[-1] < 0:
            crossings += 1
        xn = 0.0 if abs(xn) < 1e-15 * max(1.0, abs(x0)) else xn
        xs.append(xn)
        if len(xs) > 10_000_000:  # pragma: no cover - guarded by the energy loss per swing
            raise RuntimeError("too many swings")
    x = np.array(xs)
    c = min(f / k, w)
    return BrakingSequence(x, 0.5 * k * x**2, len(xs) - 1, float(x[-1]), crossings, (-c, c))


def braking_zone_half_vibrations(
    x0: float = -3.0, *, k: float = 2.0, f: float = 1.0, half_width: float = 1.0
) -> int:
    """The number of swings of the braking-zone oscillator, by a closed-form rule.

    With ``E0 = k x0^2 / 2``, ``w`` the half-width and ``c = f/k``:

    1. a complete crossing of the zone costs ``2 f w``; the mass gets through as long as
       it keeps at least ``k w^2 / 2`` at the far edge, so for ``|x0| >= w`` there are
       ``N = floor((E0 - k w^2 / 2) / (2 f w))`` complete crossings;
    2. the next swing ends inside the zone, at signed distance
       ``d = (-f + sqrt(f^2 + 2 k (E_N - f w))) / k`` past the centre, with
       ``E_N = E0 - 2 N f w`` (the root of ``k d^2 / 2 + f (d + w) = E_N``);
    3. inside the zone the motion is a Coulomb oscillator: each further swing shortens the
       amplitude by ``2 c`` until it is ``<= c``: ``ceil((|d| - c) / (2 c))`` more swings.

    The count is ``N + 1 + max(0, ceil((|d| - c) / (2 c)))`` (the same rule from rest
    inside the zone, with ``N = 0`` and ``d = |x0|``, without the ``+ 1``), except that
    when the ``N``-th turning point falls exactly on the edge (``E_N = k w^2 / 2``) and the
    edge holds (``k w <= f``) the mass stays there after ``N`` swings. For the textbook
    data: ``N = 4``, the 4th turning point is the edge ``x = -1`` but ``k w = 2 > f = 1``,
    ``d = 0``: 5 swings.

    Examples
    --------
    >>> braking_zone_half_vibrations(-3.0), braking_zone_half_vibrations(-10.0)
    (5, 51)
    """
    x0 = val.finite("x0", x0)
    k, f, w = val.positive("k", k), val.positive("f", f), val.positive("half_width", half_width)
    c = f / k
    a = abs(x0)

    def coulomb_swings(d: float) -> int:
        return 0 if abs(d) <= c else math.ceil((abs(d) - c) / (2 * c) - 1e-12)

    if a <= w:
        return coulomb_swings(a)
    e0 = 0.5 * k * a * a
    n = max(0, math.floor((e0 - 0.5 * k * w * w) / (2 * f * w) + 1e-12))
    en = e0 - 2 * n * f * w
    if n > 0 and en <= 0.5 * k * w * w * (1 + 1e-12) and k * w <= f * (1 + 1e-12):
        return n  # the N-th turning point is on the edge of the zone, and the edge holds
    d = (-f + math.sqrt(max(0.0, f * f + 2 * k * (en - f * w)))) / k
    return n + 1 + coulomb_swings(d)


# -- quadratic ("turbulent") damping, textbook Eq. (5.17) and Exercise 5.6 ------------------------
@dataclass
class TurbulentSequence:
    """Turning points of ``x'' + c |x'| x' + U'(x) = 0`` (``alpha = 2c``), from rest at ``x0``.

    Attributes
    ----------
    turning_points : ndarray
        ``x_0, x_1, ..., x_n``.
    directions : ndarray
        ``+1`` where swing ``i`` (from ``x_i`` to ``x_{i+1}``) moves right (it keeps
        ``U_+`` constant), ``-1`` where it moves left (``U_-``).
    alpha : float
        ``2 c`` (per unit mass).
    potential : str
        ``"linear"``, ``"pendulum"`` or ``"general"``.
    method : str
        ``"closed"`` (the closed forms ``U*_+-``) or ``"quadrature"``.
    U_plus, U_minus : callable
        The functions whose levels give the turning points: ``U*_+-`` for the closed forms,
        ``U_+-(x) = 2 int_0^x U'(s) exp(+-alpha s) ds`` for quadrature.
    amplitude_bound : float or None
        ``1/alpha`` for the linear spring: every turning point after the release is closer
        to 0 than this.
    """

    turning_points: Array
    directions: Array
    alpha: float
    potential: str
    method: str
    U_plus: Callable[[Array], Array]
    U_minus: Callable[[Array], Array]
    amplitude_bound: float | None


def _psi(y: float) -> float:
    """``1 - exp(y) (1 - y)``, accurate also for small ``|y|`` (a series there)."""
    if abs(y) < 0.5:
        term, total = y, 0.0
        for n in range(2, 40):
            term *= y / n
            total += (n - 1) * term
        return total
    return 1.0 - math.exp(y) * (1.0 - y)


def _linear_next(a: float, alpha: float) -> float:
    """Next amplitude ``|x_{i+1}|`` of the linear spring from ``|x_i| = a``.

    With ``u = alpha a``, ``y = alpha |x_{i+1}|``, the condition ``U*_+(x_{i+1}) =
    U*_+(x_i)`` reads ``psi(y) = psi(-u)``; ``psi`` rises from 0 to 1 on ``[0, 1]``, so
    ``y < 1``: the bound ``1/alpha`` of textbook Fig. 5.11.
    """
    target = _psi(-alpha * a)
    if target >= 1.0:  # pragma: no cover - psi(-u) < 1 for every finite u
        return 1.0 / alpha
    y = brentq(lambda y: _psi(y) - target, 0.0, 1.0, xtol=1e-300, rtol=4 * np.finfo(float).eps)
    return y / alpha


def _potential_gradient(potential: Any, omega0: float) -> tuple[str, Callable[[float], float]]:
    w2 = omega0 * omega0
    if potential is None:
        return "linear", lambda x: w2 * x
    if isinstance(potential, str):
        if potential != "pendulum":
            raise ValueError(f"potential must be None, 'pendulum', a sympy expression in x or a "
                             f"callable U(x), got {potential!r}")
        return "pendulum", lambda x: w2 * math.sin(x)
    if isinstance(potential, sp.Basic):
        names = {s.name for s in potential.free_symbols}
        if not names <= {"x"}:
            raise ValueError(f"potential may only contain the symbol x, got {sorted(names)}")
        xs = next(iter(potential.free_symbols), sp.Symbol("x"))
        d = sp.lambdify(xs, sp.diff(potential, xs), modules="math")
        return "general", lambda x: w2 * float(d(x))
    if callable(potential):
        def grad(x: float) -> float:  # fourth-order central difference of U
            h = 1e-3 * (1.0 + abs(x))
            u = potential
            return w2 * float(-u(x + 2 * h) + 8 * u(x + h) - 8 * u(x - h) + u(x - 2 * h)) / (12 * h)

        return "general", grad
    raise ValueError(f"potential must be None, 'pendulum', a sympy expression in x or a callable "
                     f"U(x), got {potential!r}")


def _scan_root(d: Callable[[float], float], x: float, s: float, h: float, limit: float) -> float:
    """First point beyond ``x`` in direction ``s`` where ``d`` (> 0 just after ``x``) hits 0."""
    prev = x
    for j in range(1, int(limit / h) + 2):
        nxt = x + s * j * h
        if d(nxt) <= 0.0:
            if j > 1:
                return brentq(d, prev, nxt, xtol=1e-15, rtol=4 * np.finfo(float).eps)
            if h < 1e-13 * (1.0 + abs(x)):
                return x  # no room to move: x is (numerically) an equilibrium
            return _scan_root(d, x, s, h / 64, h)  # the root is closer than one step
        prev = nxt
    raise ValueError(f"no turning point within {limit:g} of x = {x:g}: the motion does not reverse")


def turbulent_turning_points(
    x0: float,
    alpha: float,
    n: int = 10,
    potential: Any = None,
    *,
    omega0: float = 1.0,
    method: str = "auto",
) -> TurbulentSequence:
    """Turning points under quadratic damping, textbook Eq. (5.17) and Exercise 5.6.

    For ``x'' + c |x'| x' + U'(x) = 0`` (unit mass, ``alpha = 2c``) the energy equation is
    linear in ``v^2``; moving right, ``v^2 = exp(-alpha x) [U_+(x_i) - U_+(x)]``, moving
    left, ``v^2 = exp(alpha x) [U_-(x_i) - U_-(x)]``, with
    ``U_+-(x) = 2 int_0^x U'(s) exp(+-alpha s) ds``. The next turning point is where the
    bracket vanishes again. Closed forms: linear spring ``U*_+-(x) = -exp(+-alpha x)(1 -+
    alpha x)`` (the next amplitude then solves ``psi(y) = psi(-alpha |x_i|)``, ``psi(y) =
    1 - e^y (1 - y)``, so it is below ``1/alpha``); pendulum (Exercise 5.6, ``U' =
    omega0^2 sin x``) ``U*_+ = e^{alpha x}(-cos x + alpha sin x)``, ``U*_- = -e^{-alpha
    x}(cos x + alpha sin x)``. Any other potential is integrated by quadrature.

    Parameters
    ----------
    x0 : float
        Release point (at rest).
    alpha : float
        ``2c``, > 0.
    n : int
        Number of turning points after ``x0`` (>= 1).
    potential : None, "pendulum", sympy expression in ``x``, or callable ``U(x)``
        ``None`` is the linear spring ``U = omega0^2 x^2 / 2``; "pendulum" is
        ``omega0^2 (1 - cos x)``; an expression or callable ``U`` is multiplied by
        ``omega0^2``. The turning points are found moving away from ``x0`` toward the
        force, the equilibrium being assumed near 0 (or ``2 pi k`` for the pendulum).
    omega0 : float
        Frequency scale, > 0.
    method : {"auto", "closed", "quadrature"}
        Closed forms where they exist (linear spring, pendulum), else quadrature.

    Examples
    --------
    >>> seq = turbulent_turning_points(-5.0, 1.0, n=3)
    >>> [round(float(x), 6) for x in seq.turning_points]
    [-5.0, 0.984901, -0.58842, 0.421313]
    >>> bool(np.all(np.abs(seq.turning_points[1:]) < seq.amplitude_bound))
    True
    """
    x0 = val.finite("x0", x0)
    alpha = val.positive("alpha", alpha)
    n = val.integer("n", n, 1)
    omega0 = val.positive("omega0", omega0)
    if method not in ("auto", "closed", "quadrature"):
        raise ValueError(f"method must be 'auto', 'closed' or 'quadrature', got {method!r}")
    kind, du = _potential_gradient(potential, omega0)
    if method == "closed" and kind == "general":
        raise ValueError("method='closed' exists only for the linear spring and the pendulum")
    use_closed = kind != "general" and method != "quadrature"
    a = alpha

    if kind == "linear" and use_closed:
        def up(x: Array) -> Array:
            return -np.exp(a * np.asarray(x, float)) * (1 - a * np.asarray(x, float))

        def um(x: Array) -> Array:
            return -np.exp(-a * np.asarray(x, float)) * (1 + a * np.asarray(x, float))
    elif kind == "pendulum" and use_closed:
        def up(x: Array) -> Array:
            x = np.asarray(x, float)
            return np.exp(a * x) * (-np.cos(x) + a * np.sin(x))

        def um(x: Array) -> Array:
            x = np.asarray(x, float)
            return -np.exp(-a * x) * (np.cos(x) + a * np.sin(x))
    else:
        def _u(x: float, s: float) -> float:
            return 2.0 * quad(lambda q: du(q) * math.exp(s * a * q), 0.0, x, limit=200)[0]

        up = np.vectorize(lambda x: _u(float(x), 1.0), otypes=[float])
        um = np.vectorize(lambda x: _u(float(x), -1.0), otypes=[float])

    xs, dirs = [x0], []
    for _ in range(n):
        xi = xs[-1]
        force = -du(xi)
        if force == 0.0:
            break  # at an equilibrium: no further motion
        s = 1.0 if force > 0 else -1.0
        if kind == "linear" and use_closed:
            xn = s * _linear_next(abs(xi), a)
        else:
            if use_closed:
                fun = up if s > 0 else um
                level = float(fun(xi))
                # U*_s(x_i) - U*_s(x) has the sign of v^2; scaled by exp(-s alpha x_i)
                d = lambda x, fun=fun, level=level, xi=xi, s=s: (  # noqa: E731
                    (level - float(fun(x))) * math.exp(-s * a * xi))
            else:
                d = lambda x, xi=xi, s=s: -2.0 * quad(  # noqa: E731
                    lambda q: du(q) * math.exp(s * a * (q - xi)), xi, x, limit=200)[0]
            if kind == "pendulum":
                eq = 2 * math.pi * round(xi / (2 * math.pi))
                scale, limit = min(1.0, abs(xi - eq)), 2 * math.pi * 200
            else:
                scale, limit = min(1.0, max(abs(xi), 1e-12)), 1e3 * max(1.0, abs(xi))
            xn = _scan_root(d, xi, s, 0.02 * scale, limit)
        xs.append(xn)
        dirs.append(s)
    return TurbulentSequence(
        turning_points=np.array(xs), directions=np.array(dirs), alpha=a, potential=kind,
        method="closed" if use_closed else "quadrature", U_plus=up, U_minus=um,
        amplitude_bound=1.0 / a if kind == "linear" else None,
    )


# -- stick-slip on a moving belt and Froude's pendulum ---------------------------------------------
def _r_minus(v: float) -> float:
    return 0.5 + 0.5 * (v + 1.0) ** 2


def _r_plus(v: float) -> float:
    return -0.5 - 0.5 * (v - 1.0) ** 2


def friction_law(v_rel: Array | float) -> Array:
    """The textbook's friction force ``r(v)`` against the relative velocity (Fig. 5.14).

    ``r(v) = 1/2 + (v + 1)^2 / 2`` for ``v < 0`` and ``-1/2 - (v - 1)^2 / 2`` for
    ``v > 0``. At ``v = 0`` the force is set-valued (any value in ``[-r0, r0]``); this
    function returns the middle of that set, 0, there.

    Examples
    --------
    >>> [float(r) for r in friction_law([-0.5, 0.0, 0.5])]
    [0.625, 0.0, -0.625]
    """
    v = np.asarray(v_rel, dtype=float)
    if not np.all(np.isfinite(v)):
        raise ValueError("v_rel must contain finite numbers only")
    slip = np.where(v > 0, -0.5 - 0.5 * (v - 1) ** 2, 0.0)
    return np.where(v < 0, 0.5 + 0.5 * (v + 1) ** 2, slip)


@dataclass
class BeltEquilibrium:
    """The equilibrium of a belt-friction oscillator and its linear stability.

    Attributes
    ----------
    x : float
        Position (velocity 0): ``g(x) = r(-v0)``.
    jacobian : ndarray
        ``[[0, 1], [-g'(x), r'(-v0) - 2 delta]]``.
    eigenvalues : ndarray
        Of the Jacobian.
    kind : str
        ``"unstable focus"``, ``"stable focus"``, ``"unstable node"``, ``"stable node"``,
        ``"centre"`` or ``"saddle"``.
    self_excited : bool
        ``r'(-v0) > 2 delta``: small vibrations grow.
    dr : float
        ``r'(-v0)``, the slope of the friction law at the equilibrium.
    """

    x: float
    jacobian: Array
    eigenvalues: Array
    kind: str
    self_excited: bool
    dr: float


def _classify(ev: Array) -> str:
    re = ev.real
    if np.all(np.abs(ev.imag) > 0):
        if abs(re[0]) < 1e-14:
            return "centre"
        return "unstable focus" if re[0] > 0 else "stable focus"
    if re[0] * re[1] < 0:
        return "saddle"
    return "unstable node" if re.max() > 0 else "stable node"


@dataclass(frozen=True, eq=False, repr=False)
class BeltFriction(_Hybrid):
    """``x'' + 2 delta x' + g(x) = r(x' - v0)`` on a belt or shaft moving at ``v0``.

    ``g(x) = x`` for the stick-slip oscillator (textbook Eq. (5.25)),
    ``omega0^2 sin x`` for Froude's pendulum (Exercise 5.7). Modes: ``"slip-"``
    (``v < v0``), ``"slip+"`` (``v > v0``) and ``"stick"`` (``v = v0`` exactly, ``x``
    growing linearly), which lasts while the friction needed, ``g(x) + 2 delta v0``, stays
    within ``[-r0, r0]``. See :func:`stick_slip` and :func:`froude_pendulum`.
    """

    v0: float = 0.5
    delta: float = 0.01
    r0: float = 1.0
    omega0: float = 1.0
    restoring: str = "linear"
    r_minus: Callable[[float], float] = _r_minus
    r_plus: Callable[[float], float] = _r_plus
    dr_minus: Callable[[float], float] | None = None

    # restoring force and the friction needed to stick
    def g(self, x: float) -> float:
        """The restoring force ``g(x)``."""
        return x if self.restoring == "linear" else self.omega0**2 * math.sin(x)

    def dg(self, x: float) -> float:
        """``g'(x)``."""
        return 1.0 if self.restoring == "linear" else self.omega0**2 * math.cos(x)

    def _required(self, x: float) -> float:
        return self.g(x) + 2 * self.delta * self.v0

    def _ginv(self, value: float, what: str) -> float:
        if self.restoring == "linear":
            return value
        s = value / self.omega0**2
        if abs(s) > 1:
            raise ValueError(f"no {what}: |{value:g}| exceeds omega0^2 = {self.omega0**2:g}")
        return math.asin(s)

    # textbook quantities
    def fixed_point(self) -> BeltEquilibrium:
        """The equilibrium ``x0`` with ``g(x0) = r(-v0)`` and its linear stability."""
        x0 = self._ginv(self.r_minus(-self.v0), "equilibrium: the friction at rest")
        if self.dr_minus is not None:
            dr = float(self.dr_minus(-self.v0))
        else:
            h = 1e-5 * self.v0
            dr = (self.r_minus(-self.v0 + h) - self.r_minus(-self.v0 - h)) / (2 * h)
        jac = np.array([[0.0, 1.0], [-self.dg(x0), dr - 2 * self.delta]])
        ev = np.linalg.eigvals(jac)
        ev = ev[np.argsort(ev.imag)]
        return BeltEquilibrium(x0, jac, ev, _classify(ev), dr > 2 * self.delta, dr)

    @property
    def slope_jump(self) -> float:
        """Jump of the phase-curve slope ``dy/dx`` across ``y = v0``: ``(r(0+) - r(0-))/v0``."""
        return (self.r_plus(0.0) - self.r_minus(0.0)) / self.v0

    @property
    def sticky_segment(self) -> tuple[float, float | None]:
        """``(x_A, x_C)``: where ``|g(x) + 2 delta v0| <= r0`` on the jump line.

        ``x_C`` is None when there is no detachment (Froude with ``r0 > omega0^2 + 2 delta
        v0``); for the pendulum the lower end is clipped at ``-pi/2``.
        """
        lo_val, hi_val = -self.r0 - 2 * self.delta * self.v0, self.r0 - 2 * self.delta * self.v0
        if self.restoring == "linear":
            return lo_val, hi_val
        w2 = self.omega0**2
        lo = math.asin(max(-1.0, lo_val / w2))
        hi = math.asin(hi_val / w2) if abs(hi_val) <= w2 else None
        return lo, hi

    @property
    def detachment_point(self) -> tuple[float, float] | None:
        """Point C ``(x_C, v0)`` where sticking ends, or None if it never does."""
        hi = self.sticky_segment[1]
        return None if hi is None else (hi, self.v0)

    # the modes
    def _initial_mode(self, x: float, v: float) -> str:
        if v < self.v0:
            return "slip-"
        if v > self.v0:
            return "slip+"
        h = self._required(x)
        if -self.r0 <= h <= self.r0:
            return "stick"
        return "slip-" if h > self.r0 else "slip+"

    def _rhs(self, mode: str) -> Rhs:
        r = self.r_minus if mode == "slip-" else self.r_plus
        v0, d2, g = self.v0, 2 * self.delta, self.g
        return lambda t, y: [y[1], r(y[1] - v0) - d2 * y[1] - g(y[0])]

    def _events(self, mode: str) -> list[Event]:
        v0 = self.v0
        return [("belt", lambda x, v: v - v0, 1.0 if mode == "slip-" else -1.0)]

    def _transition(self, mode: str, label: str, x: float, v: float) -> tuple[str, float, float]:
        h = self._required(x)
        if -self.r0 <= h <= self.r0:
            return "stick", x, self.v0
        if h > self.r0:
            return "slip-", x, self.v0
        return "slip+", x, self.v0

    def _stick_velocity(self) -> float:
        return self.v0

    def _stick_exit(self, x: float) -> tuple[float, str, float, float] | None:
        v0, r0 = self.v0, self.r0
        lo_val, hi_val = -r0 - 2 * self.delta * v0, r0 - 2 * self.delta * v0
        if self.restoring == "linear":
            xe = max(x, hi_val)
            return (xe - x) / v0, "slip-", xe, v0
        w2, two_pi = self.omega0**2, 2 * math.pi
        cands: list[tuple[float, str]] = []
        if abs(hi_val) <= w2:  # sin rises through hi_val/w2 (cos >= 0)
            base = math.asin(hi_val / w2)
            k = math.ceil((x - base) / two_pi - 1e-12)
            cands.append((base + k * two_pi, "slip-"))
        if abs(lo_val) <= w2:  # sin falls through lo_val/w2 (cos <= 0)
            base = math.pi - math.asin(lo_val / w2)
            k = math.ceil((x - base) / two_pi - 1e-12)
            cands.append((base + k * two_pi, "slip+"))
        if not cands:
            return None
        xe, new = min(cands)
        xe = max(xe, x)
        return (xe - x) / v0, new, xe, v0

    def _forever_message(self) -> str:
        return (f"sticks and moves with the {'belt' if self.restoring == 'linear' else 'shaft'} "
                f"forever: r0 = {self.r0:g} > omega0^2 + 2 delta v0 = "
                f"{self.omega0**2 + 2 * self.delta * self.v0:g}, no detachment point")


def _friction_branches(
    r: Any, name: str
) -> tuple[Callable[[float], float], Callable[[float], float], Callable[[float], float] | None]:
    if r is None:
        return _r_minus, _r_plus, lambda v: v + 1.0
    if isinstance(r, tuple) and len(r) == 2 and all(callable(f) for f in r):
        rm, rp = r
        return (lambda v: float(rm(v))), (lambda v: float(rp(v))), None
    if callable(r):
        return (lambda v: float(r(min(v, -1e-300)))), (lambda v: float(r(max(v, 1e-300)))), None
    raise ValueError(f"{name} must be None, a callable of the relative velocity, or a pair of "
                     f"callables (branch v < 0, branch v > 0), got {r!r}")


def _belt_system(
    name: str, restoring: str, v0: float, delta: float, r: Any, r0: float, omega0: float,
    rname: str,
) -> BeltFriction:
    v0 = val.positive("v0", v0)
    delta = val.nonnegative("delta", delta)
    r0 = val.positive("r0", r0)
    omega0 = val.positive("omega0", omega0)
    rm, rp, drm = _friction_branches(r, rname)
    if not (math.isfinite(rm(0.0)) and math.isfinite(rp(0.0))):
        raise ValueError(f"{rname} must be finite next to zero relative velocity")
    if rm(0.0) > r0 * (1 + 1e-12) or rp(0.0) < -r0 * (1 + 1e-12):
        raise ValueError(f"{rname}(0-) and -{rname}(0+) must not exceed the static threshold "
                         f"r0 = {r0:g} (got {rm(0.0):g}, {-rp(0.0):g})")
    w2 = omega0**2
    g = (lambda x: np.asarray(x, float)) if restoring == "linear" else (
        lambda x: w2 * np.sin(np.asarray(x, float)))
    rm_v, rp_v = np.vectorize(rm, otypes=[float]), np.vectorize(rp, otypes=[float])

    def accel(x: Array, v: Array) -> Array:
        # for vector-field plots only; integration goes mode by mode
        x, v = np.asarray(x, float), np.asarray(v, float)
        vr = v - v0
        need = g(x) + 2 * delta * v0
        at_belt = np.where(np.abs(need) <= r0, 0.0, np.where(need > 0, r0 - need, -r0 - need))
        slip = np.where(vr < 0, rm_v(np.minimum(vr, 0.0)), rp_v(np.maximum(vr, 0.0)))
        return np.where(vr == 0, at_belt, slip - 2 * delta * v - g(x)) + _zeros_like(x, v)

    coord = "x" if restoring == "linear" else r"\varphi"
    gtex = "x" if restoring == "linear" else rf"{w2:g}\sin\varphi"
    return BeltFriction(
        name, accel, params={"v0": v0, "delta": delta, "r0": r0, "omega0": omega0},
        potential=(lambda x: 0.5 * np.asarray(x, float) ** 2) if restoring == "linear" else (
            lambda x: w2 * (1 - np.cos(x))),
        equation=(rf"\ddot {coord} + {2 * delta:g}\,\dot {coord} + {gtex}"
                  rf" = r(\dot {coord} - {v0:g})"),
        coordinate=coord, angle=restoring != "linear",
        v0=v0, delta=delta, r0=r0, omega0=omega0, restoring=restoring,
        r_minus=rm, r_plus=rp, dr_minus=drm,
    )


def stick_slip(
    v0: float = 0.5, delta: float = 0.01, r: Any = None, r0: float = 1.0
) -> BeltFriction:
    """The stick-slip oscillator on a treadmill belt, textbook Eqs. (5.25)-(5.26).

    ``x'' + 2 delta x' + x = r(x' - v0)``: the belt moves at ``v0``, ``r`` is the friction
    force against the relative velocity and ``r0`` the static threshold.

    Parameters
    ----------
    v0 : float
        Belt speed, > 0 (textbook 0.5).
    delta : float
        Lehr's damping ratio of the air resistance, >= 0 (textbook 0.01).
    r : None, callable or (callable, callable)
        Friction law: None for the textbook's (see :func:`friction_law`); a callable of
        the relative velocity; or its two smooth branches (``v < 0``, ``v > 0``).
    r0 : float
        Static friction threshold, > 0, not below ``r(0-)`` and ``-r(0+)`` (textbook 1).

    Examples
    --------
    >>> s = stick_slip()
    >>> fp = s.fixed_point()
    >>> fp.x, fp.dr, fp.kind, s.slope_jump, s.sticky_segment
    (0.625, 0.5, 'unstable focus', -4.0, (-1.01, 0.99))
    """
    return _belt_system("stick-slip", "linear", v0, delta, r, r0, 1.0, "r")


def froude_pendulum(
    v0: float = 0.5, delta: float = 0.01, omega0: float = 2.0, m_r: Any = None, r0: float = 1.0
) -> BeltFriction:
    """Froude's pendulum on a rotating shaft, textbook Example 5.8 and Exercise 5.7.

    ``phi'' + 2 delta phi' + omega0^2 sin(phi) = m_r(phi' - v0)``, on the same machinery as
    :func:`stick_slip`. It sticks on ``asin((-r0 - 2 delta v0)/omega0^2) < phi <
    asin((r0 - 2 delta v0)/omega0^2)`` and detaches only if ``r0 <= omega0^2 + 2 delta
    v0``; otherwise, once stuck, it turns with the shaft for ever (``integrate`` says so in
    its message).

    Parameters
    ----------
    v0, delta, r0 : float
        Shaft speed (> 0), damping ratio (>= 0) and static threshold (> 0).
    omega0 : float
        Small-oscillation frequency, > 0. The default 2 keeps the cycle at small angles; with
        ``omega0^2`` close to ``r0`` the slip from C can swing past ``pi/2`` and stick again
        in the second sticky interval near ``pi`` (then the cycle includes a full turn with
        the shaft).
    m_r : None, callable or (callable, callable)
        Friction moment against the relative angular velocity (None: the textbook's law).

    Examples
    --------
    >>> s = froude_pendulum()
    >>> fp = s.fixed_point()
    >>> round(fp.x, 6), fp.kind, round(s.detachment_point[0], 6)
    (0.156893, 'unstable focus', 0.250099)
    >>> froude_pendulum(r0=4.5).detachment_point is None     # r0 > omega0^2 + 2 delta v0
    True
    """
    return _belt_system("Froude's pendulum", "sine", v0, delta, m_r, r0, omega0, "m_r")


@dataclass
class StickSlipCycle:
    """The stick-slip limit cycle (textbook Fig. 5.20-5.21), see :func:`stick_slip_cycle`.

    Attributes
    ----------
    period : float
        Slip from C to B plus stick from B to C.
    stick_time, slip_time : float
        The two parts of the period.
    A, B, C : tuple of float
        Ends of the sticky segment (A, C) and the point B where the slip from C comes back
        to the jump line ``v = v0``.
    switches_per_cycle : int
        Mode switches in one period (2: stick at B, slip at C).
    orbit : Trajectory
        One period, starting at C.
    y0 : tuple of float
        Start of the transient.
    first_stick_time : float
        When the motion from ``y0`` first sticks.
    reached_time : float
        From then on the motion from ``y0`` is exactly on the cycle (the stick time, or
        the later passage through B if it stuck between A and B).
    transient : Trajectory
        From ``y0`` to the end of its first stick (arrival at C).
    """

    period: float
    stick_time: float
    slip_time: float
    A: tuple[float, float]
    B: tuple[float, float]
    C: tuple[float, float]
    switches_per_cycle: int
    orbit: Trajectory
    y0: tuple[float, float]
    first_stick_time: float
    reached_time: float
    transient: Trajectory


def stick_slip_cycle(
    system: BeltFriction,
    y0: Sequence[float] | None = None,
    *,
    t_max: float = 1e4,
    rtol: float = 1e-11,
    atol: float = 1e-13,
    n_points: int = 2001,
) -> StickSlipCycle:
    """The stick-slip limit cycle, which the motion reaches in finite time.

    Every stick ends at the detachment point C, so the cycle is the slip from C until it
    sticks again at B, plus the stick from B back to C. The motion from ``y0`` joins it
    exactly as soon as it sticks at or after B.

    Parameters
    ----------
    system : BeltFriction
        From :func:`stick_slip` or :func:`froude_pendulum`.
    y0 : (float, float), optional
        Start of the transient; default: 0.05 to the right of the equilibrium, at rest.
    t_max : float
        Longest time to wait for sticking, > 0.
    rtol, atol, n_points
        As in ``system.integrate``.

    Raises
    ------
    NoCycleError
        When there is no detachment point, the slip from C never sticks again, or the
        motion from ``y0`` does not stick within ``t_max``.

    Examples
    --------
    >>> c = stick_slip_cycle(stick_slip())
    >>> round(c.period, 4), round(c.B[0], 4), c.switches_per_cycle
    (7.2587, -0.2036, 2)
    """
    from .cycles import NoCycleError  # late import: cycles is a sibling module

    if not isinstance(system, BeltFriction):
        raise ValueError("system must come from stick_slip() or froude_pendulum(), got "
                         f"{type(system).__name__}")
    t_max = val.positive("t_max", t_max)
    rtol = val.in_range("rtol", rtol, 1e-13, 1e-3)
    atol = val.positive("atol", atol)
    n_points = val.integer("n_points", n_points, 2)
    C = system.detachment_point
    if C is None:
        raise NoCycleError(system._forever_message())
    A = (system.sticky_segment[0], system.v0)

    def after_stick(sw: tuple[float, str, str, float, float]) -> bool:
        return sw[1] == "stick"

    cyc = system._run(C, t_max, rtol=rtol, atol=atol, stop=after_stick, mode="slip-")
    if not cyc.switches or cyc.switches[-1][1] != "stick":
        raise NoCycleError(f"the slip from C = ({C[0]:.6g}, {C[1]:g}) does not return to the "
                           f"sticky segment within t_max = {t_max:g}: no stick-slip cycle")
    stick_in = next(sw for sw in cyc.switches if sw[2] == "stick")
    period = cyc.switches[-1][0]
    B = (stick_in[3], system.v0)
    if y0 is None:
        try:
            y0 = (system.fixed_point().x + 0.05, 0.0)
        except ValueError:
            y0 = (0.0, 0.0)
    y0a = val.state("y0", y0)
    if y0a.ndim != 1:
        raise ValueError("y0 must be one state (x0, v0)")
    tr = system._run(y0a, t_max, rtol=rtol, atol=atol, stop=after_stick)
    first = next((sw for sw in tr.switches if sw[2] == "stick"), None)
    if first is None or tr.switches[-1][1] != "stick":
        raise NoCycleError(f"the motion from y0 = {tuple(map(float, y0a))} does not stick "
                           f"within t_max = {t_max:g}")
    t_s, x_s = first[0], first[3]
    reached = t_s if x_s >= B[0] else t_s + (B[0] - x_s) / system.v0
    return StickSlipCycle(
        period=period, stick_time=period - stick_in[0], slip_time=stick_in[0], A=A, B=B, C=C,
        switches_per_cycle=len(cyc.switches), orbit=system._trajectory(cyc, n_points, None),
        y0=(float(y0a[0]), float(y0a[1])), first_stick_time=t_s, reached_time=reached,
        transient=system._trajectory(tr, n_points, None),
    )
