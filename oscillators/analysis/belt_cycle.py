"""The stick-slip limit cycle on the belt, reached in finite time (textbook Figs. 5.20-5.21).

Every stick ends at the detachment point C, so the cycle is the slip from C back to the
sticky segment at B plus the stick from B to C: :func:`stick_slip_cycle`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from oscillators.analysis.cycles import NoCycleError
from oscillators.core import validate as val
from oscillators.core.system import Trajectory
from oscillators.models.friction.belt import BeltFriction

__all__ = ["StickSlipCycle", "stick_slip_cycle"]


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

    Examples
    --------
    >>> import oscillators as osc
    >>> c = osc.stick_slip_cycle(osc.stick_slip(), n_points=11)
    >>> c.A, c.C, round(c.B[0], 6)                 # the sticky segment and the return point
    ((-1.01, 0.5), (0.99, 0.5), -0.203631)
    >>> round(c.slip_time, 4), round(c.stick_time, 4), c.period == c.slip_time + c.stick_time
    (4.8714, 2.3873, True)
    >>> c.orbit.modes[0], c.orbit.modes[-1], (float(c.orbit.x[0]), float(c.orbit.v[0]))
    ('slip-', 'stick', (0.99, 0.5))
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
    >>> from oscillators.models.friction import stick_slip
    >>> c = stick_slip_cycle(stick_slip())
    >>> round(c.period, 4), round(c.B[0], 4), c.switches_per_cycle
    (7.2587, -0.2036, 2)
    """

    if not isinstance(system, BeltFriction):
        raise ValueError("system must come from stick_slip() or froude_pendulum(), got "
                         f"{type(system).__name__}")
    t_max = val.positive("t_max", t_max)
    rtol, atol = val.tolerances(rtol, atol)
    n_points = val.integer("n_points", n_points, 2)
    C = system.detachment_point
    if C is None:
        raise NoCycleError(system.forever_message())
    A = (system.sticky_segment[0], system.v0)

    def after_stick(sw: tuple[float, str, str, float, float]) -> bool:
        return sw[1] == "stick"

    cyc = system.run(C, t_max, rtol=rtol, atol=atol, stop=after_stick, mode="slip-")
    if cyc.switches and cyc.switches[-1][2] == "stick":  # stuck at B, still stuck at t_max
        raise NoCycleError(f"the stick phase of the cycle, from B = {cyc.switches[-1][3]:.6g} "
                           f"to C = {C[0]:.6g} at the belt speed {system.v0:g}, ends after "
                           f"t_max = {t_max:g}: raise t_max")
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
    tr = system.run(y0a, t_max, rtol=rtol, atol=atol, stop=after_stick)
    # the first stick is all that is needed (the cycle is joined in closed form from there),
    # so a stick that outlasts t_max (a slow belt) is not a failure to stick
    first = next((sw for sw in tr.switches if sw[2] == "stick"), None)
    if first is None:
        raise NoCycleError(f"the motion from y0 = {tuple(map(float, y0a))} does not stick "
                           f"within t_max = {t_max:g}")
    t_s, x_s = first[0], first[3]
    reached = t_s if x_s >= B[0] else t_s + (B[0] - x_s) / system.v0
    return StickSlipCycle(
        period=period, stick_time=period - stick_in[0], slip_time=stick_in[0], A=A, B=B, C=C,
        switches_per_cycle=len(cyc.switches), orbit=cyc.trajectory(system, n_points, None),
        y0=(float(y0a[0]), float(y0a[1])), first_stick_time=t_s, reached_time=reached,
        transient=tr.trajectory(system, n_points, None),
    )
