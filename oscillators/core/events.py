"""Events along a trajectory: where a function of the state crosses zero.

:class:`Event` is the one description of an event that every integrator of the package
takes (:func:`~oscillators.core.simulate.simulate` and the hybrid friction systems):
a function ``fn(t, x, v)``, a crossing direction, whether it ends the integration, and a
name. :func:`section` builds the common one, a crossing of ``x = value`` (or
``v = value``). :func:`as_events` turns what a caller passed (an ``Event``, a bare
callable, or a list of them) into a list of ``Event``.

Examples
--------
>>> ev = section(0.0, direction=-1.0)
>>> ev.name, ev.direction, ev.fn(0.0, 0.5, 1.0)
('section x=0', -1.0, 0.5)
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from oscillators.core import validate as val

__all__ = ["Event", "as_events", "section"]


@dataclass(frozen=True)
class Event:
    """An event ``fn(t, x, v) = 0`` to locate along a trajectory.

    Attributes
    ----------
    name : str
        Key in ``Trajectory.events`` and ``Trajectory.event_states``.
    fn : callable
        ``fn(t, x, v) -> float`` for one state (scalars).
    direction : float
        As in ``solve_ivp``: +1 only upward zero crossings, -1 only downward, 0 both.
    terminal : bool or int
        Stop at the first (or the ``terminal``-th) occurrence (single trajectories only).

    Examples
    --------
    >>> e = Event(name="x = 1", fn=lambda t, x, v: x - 1.0, direction=1)
    >>> e.fn(0.0, 1.0, 0.0)
    0.0
    """

    name: str
    fn: Callable[[float, float, float], float]
    direction: float = 0.0
    terminal: bool | int = False


def section(value: float = 0.0, direction: float = 1.0, *, on: str = "x") -> Event:
    """A Poincaré section ``x = value`` (or ``v = value``) crossed in ``direction``.

    Parameters
    ----------
    value : float
        Position of the section line.
    direction : {1, -1, 0}
        +1 counts crossings with the coordinate increasing, -1 decreasing, 0 both.
    on : {"x", "v"}
        Which phase-plane coordinate the section fixes.

    Examples
    --------
    >>> section(0.5).name
    'section x=0.5'
    """
    value = val.finite("value", value)
    if isinstance(direction, bool) or direction not in (-1, 0, 1):
        raise ValueError(f"direction must be -1, 0 or 1, got {direction!r}")
    if on == "x":
        return Event(name=f"section x={value:g}", fn=lambda t, x, v: x - value,
                     direction=float(direction))
    if on == "v":
        return Event(name=f"section v={value:g}", fn=lambda t, x, v: v - value,
                     direction=float(direction))
    raise ValueError(f"on must be 'x' or 'v', got {on!r}")


_NAMED = {
    "turning": Event(name="turning", fn=lambda t, x, v: v, direction=0.0),
    "maximum": Event(name="maximum", fn=lambda t, x, v: v, direction=-1.0),
    "minimum": Event(name="minimum", fn=lambda t, x, v: v, direction=1.0),
    "section": Event(name="section", fn=lambda t, x, v: x, direction=1.0),
    "zero": Event(name="zero", fn=lambda t, x, v: x, direction=0.0),
}


def _as_event(spec: Any) -> Event:
    if isinstance(spec, Event):
        return spec
    if isinstance(spec, str):
        if spec not in _NAMED:
            raise ValueError(f"events: unknown event name {spec!r}; known: {sorted(_NAMED)}")
        return _NAMED[spec]
    if callable(spec):
        return Event(
            name=getattr(spec, "__name__", "event"),
            fn=spec,
            direction=float(getattr(spec, "direction", 0.0)),
            terminal=getattr(spec, "terminal", False),
        )
    raise ValueError(f"events must be names, Event objects or callables fn(t, x, v), got {spec!r}")


def as_events(events: Any) -> list[Event]:
    """The one normaliser of events: what a caller passed, as a list of :class:`Event`.

    Parameters
    ----------
    events : None, str, Event, callable or a sequence of them
        A name (``"turning"``, ``"maximum"``, ``"minimum"``, ``"section"``, ``"zero"``), an
        :class:`Event`, or a callable ``fn(t, x, v)`` (its ``direction`` and ``terminal``
        attributes are honoured, as in ``solve_ivp``).

    Returns
    -------
    list of Event
        With distinct names.

    Examples
    --------
    >>> [e.name for e in as_events(["turning", section(1.0)])]
    ['turning', 'section x=1']
    >>> as_events(None)
    []
    """
    if events is None:
        return []
    if isinstance(events, (str, Event)) or callable(events):
        events = [events]
    if not isinstance(events, (list, tuple)):
        raise ValueError(f"events must be a name, an Event, a callable fn(t, x, v) or a list "
                         f"of them, got {events!r}")
    out = [_as_event(e) for e in events]
    names = [e.name for e in out]
    if len(set(names)) != len(names):
        raise ValueError(f"events must have distinct names, got {names}")
    return out
