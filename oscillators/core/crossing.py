"""Integrate until a scalar function of the state crosses zero: a lean step loop.

``solve_ivp`` with a terminal event does the same job, but for the short, event-ended arcs
of a Poincaré map its generic bookkeeping (every event function evaluated through lists and
``find_active_events`` at each step, results assembled for ``t_eval``) costs about twice
the integration itself. :func:`integrate_to_crossing` drives one of scipy's ``OdeSolver``
classes directly, checks one section function per step, and locates the crossing inside
the step with ``brentq`` on the step's dense output, at the same tolerance ``solve_ivp``
uses (``4 * EPS``). The steps taken are exactly those of ``solve_ivp``.

Examples
--------
>>> import numpy as np
>>> arc = integrate_to_crossing(
...     "DOP853", lambda t, y: [y[1], -y[0]], 0.0, np.array([1.0, 0.0]), 10.0,
...     section=lambda t, y: y[0], direction=-1, rtol=1e-12, atol=1e-14)
>>> bool(abs(arc.t_cross - np.pi / 2) < 1e-11)          # cos t first vanishes at pi/2
True
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from scipy.integrate import BDF, DOP853, LSODA, RK23, RK45, OdeSolution, OdeSolver, Radau
from scipy.optimize import brentq

__all__ = []

Array = np.ndarray

_EPS = float(np.finfo(float).eps)

SOLVERS: dict[str, type[OdeSolver]] = {
    "RK23": RK23, "RK45": RK45, "DOP853": DOP853, "Radau": Radau, "BDF": BDF, "LSODA": LSODA,
}


#: methods whose ``OdeSolver`` accepts a Jacobian
IMPLICIT = ("Radau", "BDF", "LSODA")


class IntegrationStopped(Exception):
    """The arc ended without a crossing.

    ``reason`` is ``"failed"`` (the solver gave up), ``"escaped"`` or ``"time"`` (``t_bound``
    reached first).
    """

    def __init__(self, reason: str, message: str) -> None:
        super().__init__(message)
        self.reason = reason


@dataclass
class Crossing:
    """An arc from ``t0`` to the first crossing of the section.

    Attributes
    ----------
    t, y : ndarray
        The solver's steps, ``t`` of shape (n,) and ``y`` of shape (dim, n); the last
        entry is the crossing.
    sol : OdeSolution or None
        Dense output over ``[t[0], t_cross]`` (when asked for).
    t_cross : float
        The crossing time.
    y_cross : ndarray
        The state at the crossing.
    nfev : int
        Right-hand-side evaluations.
    """

    t: Array
    y: Array
    sol: OdeSolution | None
    t_cross: float
    y_cross: Array
    nfev: int


def integrate_to_crossing(
    method: str,
    fun: Callable[[float, Array], object],
    t0: float,
    y0: Array,
    t_bound: float,
    *,
    section: Callable[[float, Array], float],
    direction: float,
    rtol: float,
    atol: float,
    jac: Callable[[float, Array], object] | None = None,
    escaped: Callable[[Array], bool] | None = None,
    dense: bool = False,
) -> Crossing:
    """Integrate ``y' = fun(t, y)`` from ``t0`` until ``section`` crosses zero.

    Parameters
    ----------
    method : str
        One of ``"RK23", "RK45", "DOP853", "Radau", "BDF", "LSODA"``.
    fun, t0, y0, t_bound
        The problem, as for ``solve_ivp``; ``t_bound > t0``.
    section : callable
        ``section(t, y)``; the arc ends at its first zero crossed in ``direction``.
    direction : {1, -1}
        ``1``: from negative to non-negative values; ``-1``: the reverse (the convention
        of ``solve_ivp`` events). A start exactly on the section may count as crossed in
        the first step, as with ``solve_ivp``: hold ``section`` off zero near ``t0`` when
        the arc starts there.
    rtol, atol : float
        Solver tolerances.
    jac : callable, optional
        The Jacobian (implicit methods only).
    escaped : callable, optional
        ``escaped(y)`` checked after every step; when true the arc stops.
    dense : bool
        Keep the dense output of every step.

    Returns
    -------
    Crossing

    Raises
    ------
    ValueError
        For an unknown method or ``direction``, or ``t_bound <= t0``.
    IntegrationStopped
        When the solver fails, ``escaped`` fires, or ``t_bound`` is reached first
        (the message says which).
    """
    if method not in SOLVERS:
        raise ValueError(f"method must be one of {tuple(SOLVERS)}, got {method!r}")
    if direction not in (1, -1):  # 1.0 and -1.0 match too (1 == 1.0)
        raise ValueError(f"direction must be 1 or -1, got {direction!r}")
    if not t_bound > t0:
        raise ValueError(f"t_bound must be > t0 = {t0!r}, got {t_bound!r}")
    options: dict[str, object] = {"rtol": rtol, "atol": atol}
    if jac is not None and method in IMPLICIT:
        options["jac"] = jac
    solver = SOLVERS[method](fun, t0, y0, t_bound, **options)
    ts, ys, interpolants = [float(t0)], [np.asarray(y0, dtype=float)], []
    g_old = section(t0, ys[0])
    up = direction > 0
    while True:
        message = solver.step()
        if solver.status == "failed":
            raise IntegrationStopped("failed", f"the integrator failed: {message}")
        t, y = solver.t, solver.y
        g = section(t, y)
        if (g_old <= 0.0 <= g) if up else (g_old >= 0.0 >= g):
            step_sol = solver.dense_output()
            t_c = brentq(lambda s, interp=step_sol: section(s, interp(s)), solver.t_old, t,
                         xtol=4 * _EPS, rtol=4 * _EPS)
            y_c = step_sol(t_c)
            ts.append(t_c)
            ys.append(y_c)
            sol = None
            if dense:
                interpolants.append(step_sol)
                sol = OdeSolution(ts, interpolants, alt_segment=method in ("BDF", "LSODA"))
            return Crossing(t=np.array(ts), y=np.column_stack(ys), sol=sol, t_cross=t_c,
                            y_cross=y_c, nfev=solver.nfev)
        if escaped is not None and escaped(y):
            raise IntegrationStopped("escaped", f"escaped at t = {t:.6g}")
        if solver.status == "finished":
            raise IntegrationStopped("time", f"no crossing before t = {t_bound:.6g}")
        ts.append(t)
        ys.append(y)
        if dense:
            interpolants.append(solver.dense_output())
        g_old = g
