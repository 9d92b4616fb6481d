"""Checking the arguments and choosing section, coordinates, integrator and symmetry."""

from __future__ import annotations

from oscillators.analysis.cycles.flow import _Flow, _lower_bound
from oscillators.analysis.cycles.structure import _is_odd, _lienard_form
from oscillators.core import validate as val
from oscillators.core.system import System

__all__ = []

#: ``system.stiffness`` from which the implicit (stiff) path is used.


_SECTIONS = ("v=0", "x=0")

_COORDINATES = ("auto", "phase", "lienard")

_METHODS = ("auto", "DOP853", "RK45", "RK23", "Radau", "BDF", "LSODA")


def _require_system(system: System) -> None:
    val.system("system", system)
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
    stiff = system.is_stiff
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
    _require_system(system)
    center = val.finite("center", center)
    flow, half = _make_flow(
        system, section=section, center=center, rtol=rtol, atol=atol, method=method,
        coordinates=coordinates, symmetric=symmetric, guess_scale=scale,
    )
    t_max = None if max_time is None else val.positive("max_time", max_time)
    return flow, half, t_max


def _require_a(name: str, a: float, flow: _Flow) -> float:
    a = val.finite(name, a)
    lo = _lower_bound(flow)
    if a <= lo:
        what = f"> center = {lo:g} (a right turning point x)" if flow.section == "v=0" else (
            "> 0 (the upward velocity at x = center)"
        )
        raise ValueError(f"{name} must be {what} for section {flow.section!r}, got {a!r}")
    return a


def _require_iteration(xtol: float, max_iter: int, n_points: int) -> tuple[float, int, int]:
    """``xtol``, ``max_iter`` and ``n_points`` of :func:`limit_cycle` and :func:`limit_cycles`."""
    xtol = val.in_range("xtol", xtol, 0.0, 1e-2)
    max_iter = val.integer("max_iter", max_iter, 1)
    n_points = val.integer("n_points", n_points, 2)
    return xtol, max_iter, n_points
