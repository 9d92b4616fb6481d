"""Trajectories of one or many initial conditions, in one ``solve_ivp`` call.

Many initial conditions are integrated together as one stacked state
``(x_1 .. x_n, v_1 .. v_n)`` with a vectorised right-hand side; this is far faster than a
loop of calls (see ``benchmarks/bench_ensemble.py``). Stiff systems (see
:meth:`~oscillators.core.system.System.is_stiff`) switch to the implicit Radau method with
the analytic, block-diagonal sparse Jacobian, so that the caller never has to choose a
method. Non-smooth systems are handed over to their own event-driven ``integrate`` method.

Examples
--------
>>> import oscillators as osc
>>> tr = simulate(osc.harmonic(), (1.0, 0.0), 2 * np.pi, n_points=5)
>>> np.abs(np.round(tr.x, 6))
array([1., 0., 1., 0., 1.])
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
import scipy.sparse as sps
from scipy.integrate import solve_ivp

from oscillators.core import validate as val
from oscillators.core.events import Event, as_events
from oscillators.core.system import System, Trajectory

__all__ = ["BLOWUP", "simulate"]

Array = np.ndarray

BLOWUP = 1e100  # a state beyond this magnitude stops the integration (success=False)


def _times(t_start: float, t_end: float, t_eval: Any, n_points: int | None) -> Array | None:
    if t_eval is not None:
        t_eval = val.real_array("t_eval", t_eval)
        if t_eval.ndim != 1 or t_eval.size == 0 or not np.all(np.isfinite(t_eval)):
            raise ValueError("t_eval must be a non-empty 1-D array of finite times")
        if np.any(np.diff(t_eval) <= 0) or t_eval[0] < t_start or t_eval[-1] > t_end:
            raise ValueError(
                f"t_eval must increase strictly within [t_start, t_end] = [{t_start}, {t_end}]"
            )
        return t_eval
    if n_points is None:
        return None
    n_points = val.integer("n_points", n_points, low=2)
    return np.linspace(t_start, t_end, n_points)


# -- the stacked right-hand side ---------------------------------------------------------------
def _stacked_rhs(system: System, n: int) -> Callable[[float, Array], Array]:
    accel = system.accel

    def rhs(t: float, y: Array) -> Array:
        # (v, accel) written into a new array: the assignment broadcasts a scalar
        # acceleration, and is much cheaper than concatenate(broadcast_to(...)) per call
        out = np.empty(2 * n)
        out[:n] = y[n:]
        out[n:] = accel(y[:n], y[n:])
        return out

    return rhs


def _block_jacobian(system: System, n: int) -> Callable[[float, Array], Any]:
    """Jacobian ``[[0, I], [diag(df/dx), diag(df/dv)]]`` of the stacked rhs (sparse if n > 1)."""
    i = np.arange(n)
    indices = np.concatenate([n + i, np.stack([i, n + i], axis=1).ravel()])
    indptr = np.concatenate([np.arange(n + 1), n + 2 * np.arange(1, n + 1)])
    ones = np.ones(n)

    def jac(t: float, y: Array) -> Any:
        x, v = y[:n], y[n:]
        dfdx, dfdv = system.jac(x, v)
        dfdx = np.broadcast_to(np.asarray(dfdx, float), x.shape)
        dfdv = np.broadcast_to(np.asarray(dfdv, float), x.shape)
        if n == 1:
            return np.array([[0.0, 1.0], [dfdx[0], dfdv[0]]])
        data = np.concatenate([dfdx, np.stack([ones, dfdv], axis=1).ravel()])
        return sps.csc_matrix((data, indices, indptr), shape=(2 * n, 2 * n))

    return jac


def _sparsity(n: int) -> Any:
    eye = sps.identity(n, format="csc")
    return sps.bmat([[None, eye], [eye, eye]], format="csc")


def _event_fns(evs: list[Event], n: int, single: bool) -> list[Callable]:
    """One solve_ivp event per (event, trajectory), plus the blow-up guard."""
    fns: list[Callable] = []
    for ev in evs:
        for i in range(n):

            def fn(t: float, y: Array, ev: Event = ev, i: int = i) -> float:
                return float(ev.fn(t, y[i], y[n + i]))

            fn.direction = ev.direction  # type: ignore[attr-defined]
            fn.terminal = ev.terminal if single else False  # type: ignore[attr-defined]
            fns.append(fn)

    def blowup(t: float, y: Array) -> float:
        big = np.abs(y).max()  # the method: np.max's dispatch costs more than the maximum
        return BLOWUP - big if np.isfinite(big) else -1.0

    blowup.terminal = True  # type: ignore[attr-defined]
    fns.append(blowup)
    return fns


def _choose_method(system: System, method: str | None) -> str:
    if method is not None:
        return method
    return "Radau" if system.is_stiff else "DOP853"


def _collect_events(
    sol: Any, evs: list[Event], n: int, single: bool, t_start: float
) -> tuple[dict, dict]:
    times: dict[str, Any] = {}
    states: dict[str, Any] = {}
    for k, ev in enumerate(evs):
        ts, ss = [], []
        for i in range(n):
            j = k * n + i
            tj = np.asarray(sol.t_events[j], float)
            yv = np.asarray(sol.y_events[j], float).reshape(-1, 2 * n)
            later = tj > t_start  # an event exactly at the start (released at rest) is dropped
            ts.append(tj[later])
            ss.append(yv[later][:, [i, n + i]])
        times[ev.name], states[ev.name] = (ts[0], ss[0]) if single else (ts, ss)
    return times, states


def _dense(sol: Any, n: int, single: bool) -> Callable[[Any], Array] | None:
    if sol.sol is None:
        return None

    def state_at(t: Any) -> Array:
        y = np.asarray(sol.sol(t))  # shape (2n,) or (2n, k)
        y = y.reshape((2, n, *y.shape[1:]))
        return y[:, 0] if single else np.moveaxis(y, 1, 0)

    return state_at


def _require_args(system: Any, t_start: float, t_end: float, rtol: float, atol: float) -> None:
    val.system("system", system)
    val.time_span(t_start, t_end)
    val.tolerances(rtol, atol)


def simulate(
    system: System,
    y0: Sequence[float] | Array,
    t_end: float,
    *,
    t_eval: Any = None,
    n_points: int | None = 1001,
    events: Any = None,
    method: str | None = None,
    rtol: float = 1e-9,
    atol: float = 1e-11,
    dense: bool = False,
    t_start: float = 0.0,
    max_step: float = np.inf,
) -> Trajectory:
    """Integrate ``x' = v, v' = accel(x, v)`` from one or many initial states.

    Parameters
    ----------
    system : System
        The oscillator (see :mod:`oscillators.models`).
    y0 : pair or array of shape (n, 2)
        Initial state ``(x0, v0)``, or ``n`` of them integrated together in one call.
    t_end : float
        Final time, > ``t_start``, with ``t_end - t_start <= 1e4`` (the bounded-work rule
        :data:`oscillators.core.validate.MAX_SPAN`).
    t_eval : array, optional
        Output times (increasing, within ``[t_start, t_end]``); overrides ``n_points``.
    n_points : int or None
        Number of equally spaced output times (default 1001); None keeps the solver's steps.
    events : str, Event, callable or a list of them, optional
        ``"turning"`` (v = 0), ``"maximum"`` / ``"minimum"`` (v = 0 downward / upward),
        ``"section"`` (x = 0 upward), ``"zero"`` (x = 0), :func:`section` objects, or
        callables ``fn(t, x, v)`` (optional attributes ``direction``, ``terminal``).
        For an ensemble each event name maps to a list with one array per trajectory.
        An event exactly at ``t_start`` (e.g. ``"turning"`` when released at rest) is not
        reported.
    method : str, optional
        A ``solve_ivp`` method. By default DOP853, or Radau with the analytic Jacobian
        when ``system.is_stiff``.
    rtol, atol : float
        Tolerances: ``rtol`` in ``[1e-13, 1e-3]``, ``atol`` in ``(0, 1e-3]``.
    dense : bool
        Keep the dense output as ``Trajectory.sol``.
    t_start : float
        Initial time.
    max_step : float
        Largest step allowed, > 0.

    Returns
    -------
    Trajectory
        ``x``, ``v`` of shape ``(m,)`` for one initial state, ``(n, m)`` for ``n``;
        ``success`` is False (with a ``message``) if the solver failed or the solution
        grew beyond 1e100.

    Examples
    --------
    >>> import oscillators as osc
    >>> tr = simulate(osc.van_der_pol(100.0), (2.0, 0.0), 10.0, n_points=3)
    >>> tr.method, tr.success
    ('Radau', True)
    >>> ens = simulate(osc.duffing(0.1), [(1, 0), (2, 0)], 10.0, events="maximum")
    >>> ens.x.shape, len(ens.events["maximum"])
    ((2, 1001), 2)
    """
    t_start, t_end = val.finite("t_start", t_start), val.finite("t_end", t_end)
    _require_args(system, t_start, t_end, rtol, atol)
    rtol, atol = float(rtol), float(atol)
    if max_step != np.inf:
        max_step = val.positive("max_step", max_step)
    y0 = val.state("y0", y0)
    times = _times(t_start, t_end, t_eval, n_points)
    evs = as_events(events)
    first = y0.reshape(-1, 2)[0]
    for ev in evs:  # a caller's event function that raises is named before integrating
        val.probe(f"events ({ev.name})", ev.fn, t_start, float(first[0]), float(first[1]))
    dense = val.flag("dense", dense)
    if method is not None and not isinstance(method, str):
        raise ValueError(f"method must be None or the name of a solve_ivp method, got {method!r}")
    if not system.smooth:
        return _nonsmooth(system, y0, t_end, times, evs, rtol, atol, dense, t_start, max_step)
    single = y0.ndim == 1
    ys = y0.reshape(-1, 2)
    n = ys.shape[0]
    if any(e.terminal for e in evs) and not single:
        raise ValueError("events: terminal events are only allowed for a single initial state")
    method = _choose_method(system, method)
    options: dict[str, Any] = {"rtol": rtol, "atol": atol, "max_step": max_step}
    if method in ("Radau", "BDF", "LSODA"):
        if system.jac is not None:
            options["jac"] = _block_jacobian(system, n)
        elif method != "LSODA":
            options["jac_sparsity"] = _sparsity(n) if n > 1 else None
    with np.errstate(all="ignore"):  # overflow is caught below and reported, not hidden
        sol = solve_ivp(
            _stacked_rhs(system, n),
            (t_start, t_end),
            np.concatenate([ys[:, 0], ys[:, 1]]),
            method=method,
            t_eval=times,
            events=_event_fns(evs, n, single),
            dense_output=dense,
            **options,
        )
    return _trajectory(system, sol, evs, n, single, method)


def _trajectory(
    system: System, sol: Any, evs: list[Event], n: int, single: bool, method: str
) -> Trajectory:
    success, message = bool(sol.success), str(sol.message)
    if not np.size(sol.t):  # not even the start was kept: nothing to return
        raise ValueError(f"the integration failed at its first step ({message}): the "
                         "system or y0 is outside the range it can be integrated in")
    if sol.t_events is not None and len(sol.t_events[-1]):
        success = False
        message = f"the solution grew beyond {BLOWUP:g} at t = {sol.t_events[-1][0]:.6g}"
    elif not np.all(np.isfinite(sol.y)):
        success, message = False, "the solver produced non-finite values: " + message
    elif not success and sol.y.size:
        big = float(np.max(np.abs(sol.y[:, -1])))
        message += f" (t = {sol.t[-1]:.6g}, largest |x|, |v| = {big:.3g}: blow-up?)"
    x, v = sol.y[:n], sol.y[n:]
    if single:
        x, v = x[0], v[0]
    ev_t, ev_y = _collect_events(sol, evs, n, single, float(sol.t[0]))
    return Trajectory(
        t=sol.t,
        x=x,
        v=v,
        system=system,
        success=success,
        message=message,
        method=method,
        nfev=int(sol.nfev),
        events=ev_t,
        event_states=ev_y,
        sol=_dense(sol, n, single),
    )


def _nonsmooth(
    system: System,
    y0: Array,
    t_end: float,
    times: Array | None,
    evs: list[Event],
    rtol: float,
    atol: float,
    dense: bool,
    t_start: float,
    max_step: float,
) -> Trajectory:
    """Hand a non-smooth system to its own event-driven ``integrate`` (member by member)."""
    options: dict[str, Any] = {"t_eval": times, "rtol": rtol, "atol": atol, "t_start": t_start}
    if np.isfinite(max_step):
        options["max_step"] = max_step
    if dense:
        options["dense"] = True
    if evs:
        options["events"] = evs
    if y0.ndim == 1:
        return system.integrate(y0, t_end, **options)
    if times is None:
        raise ValueError("t_eval or n_points is required for an ensemble of a non-smooth system")
    runs = [system.integrate(y, t_end, **options) for y in y0]
    first = runs[0]
    return Trajectory(
        t=first.t,
        x=np.stack([r.x for r in runs]),
        v=np.stack([r.v for r in runs]),
        system=system,
        success=all(r.success for r in runs),
        message="; ".join(sorted({r.message for r in runs})),
        method=first.method,
        nfev=sum(r.nfev for r in runs),
        events={k: [r.events[k] for r in runs] for k in first.events},
        event_states={k: [r.event_states[k] for r in runs] for k in first.event_states},
        modes=None if first.modes is None else np.stack([r.modes for r in runs]),
    )
