"""What one run of a hybrid (friction) system records, and the Trajectory made from it.

A run of :class:`~oscillators.models.friction.hybrid.HybridSystem` is a sequence of
:class:`Segment` objects, one per mode (the dense output of a slip, or the exact motion of
a stick), joined into one dense solution by :class:`PiecewiseSolution`. :class:`HybridRun`
keeps them with the mode switches, the turning points, the hits of the caller's events and
how the run ended; :meth:`HybridRun.trajectory` samples it into a
:class:`~oscillators.core.system.Trajectory`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from oscillators.core.events import Event
from oscillators.core.system import System, Trajectory

__all__ = []

Array = np.ndarray

#: A mode switch: ``(t, old mode, new mode, x, v)``.
Switch = tuple[float, str, str, float, float]

#: A point found along the run (a turning point, a hit of an event): ``(t, x, v)``.
Hit = tuple[float, float, float]


class TerminalEventReached(Exception):
    """A terminal event of the caller fired: the run ends at ``t``."""

    def __init__(self, t: float, message: str) -> None:
        super().__init__(message)
        self.t, self.message = t, message


@dataclass
class Segment:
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


class PiecewiseSolution:
    """Dense output of a hybrid trajectory: ``sol(t)`` gives the state(s) ``(x, v)``."""

    def __init__(self, segments: list[Segment]) -> None:
        self.segments = segments
        self.starts = np.array([s.t0 for s in segments])

    def index(self, t: Array) -> Array:
        """Index of the segment each of the times ``t`` (1-d) falls in."""
        return np.clip(np.searchsorted(self.starts, t, side="right") - 1, 0,
                       len(self.segments) - 1)

    def __call__(self, t: Array | float) -> Array:
        t = np.asarray(t, dtype=float)
        flat = t.ravel()
        idx = self.index(flat)
        out = np.empty((2, flat.size))
        for k in np.unique(idx):
            m = idx == k
            out[:, m] = self.segments[k](flat[m])
        return out.reshape((2, *t.shape))


@dataclass
class HybridRun:
    """The record of one run: segments, switches, turning points, event hits, outcome.

    Attributes
    ----------
    segments : list of Segment
        One per mode, in time order.
    switches : list of Switch
        The mode switches ``(t, old, new, x, v)``.
    turning : list of Hit
        Where a slip reached ``v = 0``.
    success : bool
        False when the run stopped early (too many switches, or the integrator failed).
    message : str
        How the run ended.
    nfev : int
        Right-hand-side evaluations over all slips.
    t_end : float
        Where the run ended.
    sticks_forever : bool
        True when the last stick never ends.
    user : dict
        Name of each of the caller's events -> its hits ``(t, x, v)``.
    """

    segments: list[Segment]
    switches: list[Switch]
    turning: list[Hit]
    success: bool
    message: str
    nfev: int
    t_end: float
    sticks_forever: bool = False
    user: dict[str, list[Hit]] = field(default_factory=dict)

    def record(self, event: Event, hits: list[Hit]) -> None:
        """Add the ``hits`` of one of the caller's events.

        Raises :class:`TerminalEventReached` at the hit that ends the run (the
        ``event.terminal``-th one of a terminal event).
        """
        for hit in hits:
            self.user[event.name].append(hit)
            if event.terminal and len(self.user[event.name]) >= event.terminal:
                raise TerminalEventReached(hit[0], f"terminal event {event.name!r} at t = "
                                                   f"{hit[0]:g}")

    def trajectory(
        self, system: System, n_points: int, t_eval: Sequence[float] | None,
        t_start: float = 0.0, t_end: float | None = None,
    ) -> Trajectory:
        """Sample the run: at ``t_eval``, or on ``n_points`` uniform times plus every step.

        ``t_end`` is the end the caller asked for (``t_eval`` is checked against it); the
        samples stop where the run ended.
        """
        segs = self.segments
        sol = PiecewiseSolution(segs)
        if t_eval is not None:
            t = np.asarray(t_eval, dtype=float)
            if t.ndim != 1 or not np.all(np.isfinite(t)):
                raise ValueError("t_eval must be a 1-d array of finite times")
            hi = self.t_end if t_end is None else t_end
            if t.size and (t.min() < t_start or t.max() > hi + 1e-12 * (1 + abs(hi))):
                raise ValueError(f"t_eval must lie in [{t_start:g}, {hi:g}]")
            t = t[t <= self.t_end]  # a terminal event may have ended the run earlier
        else:
            parts = [np.linspace(t_start, self.t_end, n_points)]
            for s in segs:
                parts.append(s.steps if s.steps is not None else np.array([s.t0, s.t1]))
            t = np.unique(np.concatenate(parts))
            t = t[t <= self.t_end]
        xv = sol(t)
        modes = np.array([segs[i].mode for i in sol.index(t)], dtype=object)
        sw, tp = self.switches, self.turning
        events = {"turning": np.array([p[0] for p in tp]),
                  "switch": np.array([s[0] for s in sw])}
        states = {"turning": np.array([[p[1], p[2]] for p in tp]).reshape(-1, 2),
                  "switch": np.array([[s[3], s[4]] for s in sw]).reshape(-1, 2)}
        for name, hits in self.user.items():
            events[name] = np.array([h[0] for h in hits])
            states[name] = np.array([[h[1], h[2]] for h in hits]).reshape(-1, 2)
        return Trajectory(
            t=t, x=xv[0], v=xv[1], system=system, success=self.success, message=self.message,
            method="event-driven (DOP853 per mode, exact sticking)", nfev=self.nfev,
            events=events, event_states=states, sol=sol, modes=modes,
        )
