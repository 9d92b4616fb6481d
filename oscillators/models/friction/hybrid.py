"""The event-driven engine of the friction oscillators: modes switched at events.

A :class:`HybridSystem` is a set of modes, each with a smooth law of motion, and events
that switch between them. Every slip mode is integrated by ``solve_ivp`` (DOP853) up to its
switching event; sticking is a mode of its own whose motion is known exactly and whose end
a subclass gives in closed form. Subclasses (:mod:`~oscillators.models.friction.coulomb`,
:mod:`~oscillators.models.friction.braking_zone`, :mod:`~oscillators.models.friction.belt`)
define the modes; this module does the rest: the switching and the caller's events. What a
run records, and the :class:`~oscillators.core.system.Trajectory` made from it, are in
:mod:`oscillators.models.friction.hybrid_run`.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from oscillators.core import validate as val
from oscillators.core.events import Event, as_events
from oscillators.core.system import System, Trajectory
from oscillators.models.friction.hybrid_run import (
    HybridRun,
    Segment,
    Switch,
    TerminalEventReached,
)

__all__ = []

Array = np.ndarray

#: The law of motion of one mode, as ``solve_ivp`` takes it: ``rhs(t, (x, v)) -> [x', v']``.
Rhs = Callable[[float, Array], list[float]]


#: Relative tolerance for a turning point on the edge of a sticky zone (integration error).
EDGE_RTOL = 1e-9


def within_edge(value: float, edge: float) -> bool:
    """The one sticky-zone rule: ``|value| <= edge``, up to the relative :data:`EDGE_RTOL`.

    The simulations and the exact sequences of the friction oscillators both use it, so
    that a turning point that lands on the edge of a sticky zone (up to the integration
    error, or the rounding of an exact recursion) sticks in both.

    Examples
    --------
    >>> within_edge(0.1 + 1e-12, 0.1), within_edge(0.1 + 1e-6, 0.1)
    (True, False)
    """
    return abs(value) <= edge * (1 + EDGE_RTOL)


#: The longest ``t_end - t_start`` of :meth:`HybridSystem.integrate` (one ODE solve per
#: swing: about 600 swings), the bounded-work rule of :func:`oscillators.core.validate.time_span`.
HYBRID_SPAN = 2e3

#: A switch out of a mode: (label, g(x, v), direction); the mode ends where g crosses 0
#: in that direction. (Events that a caller asks for along the trajectory are
#: :class:`~oscillators.core.events.Event`.)
ModeSwitch = tuple[str, Callable[[float, float], float], float]


@dataclass(frozen=True, eq=False, repr=False)
class HybridSystem(System):
    """A non-smooth oscillator integrated mode by mode (subclasses define the modes)."""

    smooth: ClassVar[bool] = False
    stick_mode: ClassVar[str] = "stick"

    # -- what a subclass defines -------------------------------------------------------------
    def _initial_mode(self, x: float, v: float) -> str:
        raise NotImplementedError

    def _rhs(self, mode: str) -> Rhs:
        raise NotImplementedError

    def _events(self, mode: str) -> list[ModeSwitch]:
        raise NotImplementedError

    def _transition(self, mode: str, label: str, x: float, v: float) -> tuple[str, float, float]:
        raise NotImplementedError

    def _stick_velocity(self) -> float:
        return 0.0

    def _stick_exit(self, x: float) -> tuple[float, str, float, float] | None:
        """``(duration, next mode, x, v)`` at the end of a stick, or None (sticks forever)."""
        return None

    def forever_message(self) -> str:
        """The message of a run that ends in a stick that never ends."""
        return "came to rest in the sticky zone"

    # -- the engine ----------------------------------------------------------------------------
    def run(
        self,
        y0: Sequence[float],
        t_end: float,
        *,
        t_start: float = 0.0,
        rtol: float = 1e-11,
        atol: float = 1e-13,
        max_step: float = math.inf,
        max_switches: int = 100_000,
        stop: Callable[[Switch], bool] | None = None,
        mode: str | None = None,
        user_events: Sequence[Event] = (),
    ) -> HybridRun:
        """Integrate mode by mode from ``y0`` until ``t_end`` (or ``stop(switch)`` is true).

        ``mode`` forces the first mode (default: the one the state is in); the tolerances
        and ``max_step`` apply inside the slips. Returns the record of the run.
        """
        x, v = float(y0[0]), float(y0[1])
        mode = self._initial_mode(x, v) if mode is None else mode
        run = HybridRun(segments=[], switches=[], turning=[], success=True,
                        message=f"reached t_end = {t_end:g}", nfev=0, t_end=t_start,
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
        except TerminalEventReached as hit:
            run.message = hit.message
            seg = run.segments[-1]
            seg.t1 = hit.t
            if seg.steps is not None:
                seg.steps = np.append(seg.steps[seg.steps < hit.t], hit.t)
            run.turning = [p for p in run.turning if p[0] <= hit.t]
        run.t_end = max(t, run.segments[-1].t1) if run.segments else t
        return run

    def _stick_phase(
        self, run: HybridRun, t: float, x: float, t_end: float, user_events: Sequence[Event]
    ) -> Switch | None:
        """Stick from ``(t, x)``; returns the switch ``(t, old, new, x, v)`` or None."""
        vs = self._stick_velocity()
        exit_ = self._stick_exit(x)
        if exit_ is not None and exit_[0] == 0.0:  # leaves at once (e.g. stuck exactly at C)
            return t, self.stick_mode, exit_[1], exit_[2], exit_[3]
        t1 = t_end if exit_ is None else min(t_end, t + exit_[0])
        seg = Segment(mode=self.stick_mode, t0=t, t1=t1, x0=x, v=vs)
        run.segments.append(seg)
        self._user_roots_stick(run, seg, user_events)
        if exit_ is None:
            run.sticks_forever, run.message = True, self.forever_message()
            return None
        if t + exit_[0] >= t_end:
            return None
        return t + exit_[0], self.stick_mode, exit_[1], exit_[2], exit_[3]

    def _slip_phase(
        self, run: HybridRun, mode: str, t: float, x: float, v: float, t_end: float, rtol: float,
        atol: float, max_step: float, user_events: Sequence[Event],
    ) -> Switch | None:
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
        run.segments.append(Segment(mode=mode, t0=t, t1=t1, sol=sol.sol, steps=sol.t))
        eps = 1e-12 * (1.0 + abs(t))
        n_own = len(events)
        run.turning += [(float(te), float(ye[0]), 0.0) for te, ye in
                        zip(sol.t_events[n_own], sol.y_events[n_own], strict=True) if te > t + eps]
        for k, ue in enumerate(user_events):
            hits = [(float(te), float(ye[0]), float(ye[1])) for te, ye in
                    zip(sol.t_events[n_own + 1 + k], sol.y_events[n_own + 1 + k], strict=True)
                    if te > t + eps]
            run.record(ue, hits)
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

    def _user_roots_stick(self, run: HybridRun, seg: Segment, user_events: Sequence[Event]
                          ) -> None:
        if not user_events or not seg.t1 > seg.t0:
            return
        ts = np.linspace(seg.t0, seg.t1, 129)
        eps = 1e-12 * (1.0 + abs(seg.t0))
        for ue in user_events:

            def h(tt: float, ue: Event = ue) -> float:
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
            run.record(ue, hits)

    def _junction_events(self, run: HybridRun, switch: Switch,
                         user_events: Sequence[Event]) -> None:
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
                run.record(ue, [(t1, x1, v1)])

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
            Initial state (one point; ensembles go through :func:`oscillators.simulate`),
            each entry of magnitude <= 1e6 (:data:`oscillators.core.validate.MAX_MAGNITUDE`).
        t_end : float
            Final time, > ``t_start``, with ``t_end - t_start <= 2000`` (:data:`HYBRID_SPAN`,
            the bounded-work rule).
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
            :class:`oscillators.core.events.Event`), reported under their names.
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
        for name, value in zip(("y0[0] (x0)", "y0[1] (v0)"), y0, strict=True):
            val.magnitude(name, value)
        t_start, t_end = val.time_span(t_start, t_end, HYBRID_SPAN)
        rtol = val.in_range("rtol", rtol, 1e-13, 1e-3)
        atol = val.positive("atol", atol)
        max_step = math.inf if max_step == math.inf else val.positive("max_step", max_step)
        n_points = val.integer("n_points", n_points, 2)
        max_switches = val.integer("max_switches", max_switches, 1)
        dense = val.flag("dense", dense)
        if isinstance(events, str) or (isinstance(events, (list, tuple))
                                        and any(isinstance(e, str) for e in events)):
            raise ValueError("events must be Event objects or callables fn(t, x, v) (named "
                             f"events are resolved by oscillators.simulate), got {events!r}")
        user = as_events(events)
        run = self.run(y0, t_end, t_start=t_start, rtol=rtol, atol=atol, max_step=max_step,
                       max_switches=max_switches, user_events=user)
        return run.trajectory(self, n_points, t_eval, t_start, t_end)

