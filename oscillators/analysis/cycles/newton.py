"""The safeguarded Newton iteration on ``P(a) = a``."""

from __future__ import annotations

import math

from oscillators.analysis.cycles.flow import NoReturnError, SectionArc, SectionFlow
from oscillators.analysis.cycles.results import NoCycleError

__all__ = ["newton_cycle"]


def newton_cycle(
    flow: SectionFlow,
    a0: float,
    half: bool,
    t_max: float | None,
    xtol: float,
    max_iter: int,
    bracket: tuple[float, float, float, float] | None = None,
) -> tuple[SectionArc, float, int, str, bool]:
    """Solve ``P(a) = a`` by Newton steps: deflated and capped, or kept inside a bracket.

    ``bracket = (a_lo, g_lo, a_hi, g_hi)`` with ``g = P(a) - a`` of opposite signs.
    The evaluations after the first keep their dense output, so the last one is the
    reported orbit. Raises :class:`NoCycleError` when the iteration does not converge to
    an isolated periodic orbit.

    Returns
    -------
    arc : SectionArc
        The last evaluation, with dense output: the orbit of the cycle.
    residual : float
        ``|P(a) - a|`` there.
    iterations : int
        Number of map evaluations.
    message : str
        How the cycle was found (map, section, integrator, coordinates, start) and how
        accurate its section point is.
    hyperbolic : bool
        Whether ``P'(a) - 1`` is resolved, i.e. exceeds the change of ``P'`` over the
        uncertainty of the section point (see :func:`_multiplier_spread`); ``False`` for a
        semi-stable (double) or degenerate cycle, whose multiplier is 1.

    Examples
    --------
    >>> import oscillators as osc
    >>> from oscillators.analysis.cycles.options import prepare_flow
    >>> flow, half, t_max = prepare_flow(osc.van_der_pol(1.0))
    >>> arc, residual, iterations, message, hyp = newton_cycle(flow, 2.0, half, t_max, 1e-12, 50)
    >>> round(2 * arc.time, 6), residual < 1e-9, hyp
    (6.663287, True, True)
    >>> message.split(":")[0]
    "Newton iteration on the half-turn map of section 'v=0' (DOP853, phase coordinates) from a = 2"
    """
    lo = flow.lower_bound
    small = 1e-7 * max(1.0, abs(a0 - lo))
    a, good, step, scan = a0, None, 0.0, bracket
    prev: SectionArc | None = None
    for it in range(1, max_iter + 1):
        try:  # the first evaluation is rarely the last: it skips the dense output
            arc = flow.run(a, half, t_max, dense=it > 1)
        except NoReturnError as exc:
            if good is None or bracket is not None:
                raise NoCycleError(f"no limit cycle near a = {a0:.6g}: {exc}") from None
            a = good + 0.5 * (a - good)  # back off towards the last point that returned
            continue
        good = a
        g, d = arc.value - a, arc.derivative - 1.0
        if abs(d) < 1e3 * flow.rtol:
            raise NoCycleError(
                f"the multiplier of the orbit through a = {a:.6g} is within {abs(d):.1e} of 1, "
                f"below what the integration resolves ({1e3 * flow.rtol:.0e} at rtol = "
                f"{flow.rtol:.0e}), so it is not isolated to within the accuracy of the "
                "computation: either the damping is too weak to resolve an isolated cycle "
                "at this tolerance (lower rtol, or use the averaging method of "
                "oscillators.asymptotics), or the orbits form a family of closed orbits"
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
            spread = _multiplier_spread(arc, prev, step, tol)
            arc, it = _finish(flow, arc, prev, step, it, half, t_max)
            residual = abs(arc.value - arc.a)
            message = _message(flow, arc, a0, scan, it, step, tol, residual)
            if abs(d) <= spread:
                message += (
                    f"; not hyperbolic: the multiplier is 1 to within the accuracy of the "
                    f"computation (|P'(a) - 1| = {abs(d):.1e} <= {spread:.1e}, the change of "
                    "P' over the uncertainty of the section point), so its stability is not "
                    "decided (a semi-stable or degenerate cycle)"
                )
            return arc, residual, it, message, abs(d) > spread
        prev = arc
    raise NoCycleError(
        f"no limit cycle near a = {a0:.6g}: not converged after {max_iter} map evaluations "
        f"(last a = {a:.6g}, Newton step {step:.1e})"
    )


def _multiplier_spread(
    arc: SectionArc, prev: SectionArc | None, step: float, tol: float,
) -> float:
    """How far ``P'`` may be off at the converged point: ``8 |P''| max(|step|, tol)``.

    ``P''`` is the difference quotient of the last two evaluations. At a simple root the
    converged step is tiny against ``|P' - 1| / |P''|``; at a double root ``g = c (a - a*)^2``
    Newton halves the error, so ``a - a* = 2 |step|`` and ``|P' - 1| = 2 |P''| |step|``,
    well inside this spread (and likewise for roots of higher multiplicity).
    """
    if prev is None or prev.a == arc.a:
        return 0.0
    curvature = abs((arc.derivative - prev.derivative) / (arc.a - prev.a))
    return 8.0 * curvature * max(abs(step), tol) if math.isfinite(curvature) else 0.0


def _finish(
    flow: SectionFlow, arc: SectionArc, prev: SectionArc | None, step: float, it: int,
    half: bool, t_max: float | None,
) -> tuple[SectionArc, int]:
    """The converged orbit, re-evaluated at ``a + step`` when that step still matters.

    The reported period belongs to the last starting point ``a``; its error is about
    ``|dT/da| |step|``, with ``dT/da`` from the last two evaluations (large on the slow
    branches of a relaxation cycle). One more evaluation is made when that error, or the
    step itself, exceeds the tolerance, or when the last evaluation kept no dense output.
    """
    scale = max(1.0, abs(arc.a - flow.lower_bound))
    slope = 0.0
    if prev is not None and prev.a != arc.a:
        slope = (arc.time - prev.time) / (arc.a - prev.a)
    late = abs(slope * step) > flow.rtol * abs(arc.time) or abs(step) > 10 * flow.rtol * scale
    if it == 1 or late:
        try:
            arc = flow.run(arc.a + step, half, t_max, dense=True)
            it += 1
        except NoReturnError:  # pragma: no cover - a point this close to the cycle returns
            arc = flow.run(arc.a, half, t_max, dense=True)
    return arc, it


def _message(
    flow: SectionFlow, arc: SectionArc, a0: float, bracket: tuple[float, ...] | None, it: int,
    step: float, tol: float, residual: float,
) -> str:
    """How the cycle was found and how accurate it is, in one sentence."""
    kind = "half-turn" if arc.half else "return"
    coords = "Liénard" if arc.coords.name == "lienard" else "phase"
    start = (f"inside the scan bracket [{bracket[0]:.6g}, {bracket[2]:.6g}]" if bracket
             else f"from a = {a0:.6g}")
    return (f"Newton iteration on the {kind} map of section {flow.section!r} ({flow.method}, "
            f"{coords} coordinates) {start}: converged after {it} map evaluations, "
            f"last step {abs(step):.1e}, section point good to about {tol:.0e}, "
            f"|P(a) - a| = {residual:.1e}")
