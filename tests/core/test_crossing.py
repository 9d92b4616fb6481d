"""The lean step loop against exact crossings and against solve_ivp's terminal events."""

import math

import numpy as np
import pytest
from hypothesis import assume, example, given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp

from oscillators.core.crossing import SOLVERS, IntegrationStopped, integrate_to_crossing


def harmonic(t, y):
    return [y[1], -y[0]]


def harmonic_jac(t, y):
    return [[0.0, 1.0], [-1.0, 0.0]]


def x_of(t, y):
    return y[0]


@pytest.mark.parametrize("method", list(SOLVERS))
def test_crossing_time_and_state_are_exact_for_the_harmonic_oscillator(method):
    # x = cos t first crosses zero downward at pi/2, where v = -1
    arc = integrate_to_crossing(method, harmonic, 0.0, np.array([1.0, 0.0]), 10.0,
                                section=x_of, direction=-1, rtol=1e-10, atol=1e-12,
                                jac=harmonic_jac, dense=True)
    tol = 1e-6 if method == "RK23" else 1e-8
    assert arc.t_cross == pytest.approx(math.pi / 2, abs=tol)
    assert arc.y_cross == pytest.approx([0.0, -1.0], abs=tol)
    assert arc.t[0] == 0.0 and arc.t[-1] == arc.t_cross
    assert arc.y.shape == (2, arc.t.size)
    s = np.linspace(0.0, arc.t_cross, 37)
    assert arc.sol(s)[0] == pytest.approx(np.cos(s), abs=10 * tol)
    assert arc.nfev > 0


@pytest.mark.parametrize("method", ["DOP853", "Radau", "LSODA"])
@pytest.mark.parametrize("direction", [1, -1])
def test_same_steps_and_crossing_as_solve_ivp(method, direction):
    def sec(t, y):  # x = 0.3: first crossed downward, later upward
        return y[0] - 0.3

    jac = harmonic_jac if method != "DOP853" else None
    arc = integrate_to_crossing(method, harmonic, 0.0, np.array([1.0, 0.0]), 20.0,
                                section=sec, direction=direction, rtol=1e-9, atol=1e-11,
                                jac=jac, dense=True)
    sec.terminal, sec.direction = True, direction
    extra = {"jac": jac} if jac is not None else {}
    ref = solve_ivp(harmonic, (0.0, 20.0), [1.0, 0.0], method=method, events=sec, rtol=1e-9,
                    atol=1e-11, dense_output=True, **extra)
    assert arc.t_cross == pytest.approx(ref.t_events[0][0], rel=1e-14)
    np.testing.assert_allclose(arc.t, ref.t, rtol=1e-14)
    np.testing.assert_allclose(arc.y, ref.y, rtol=1e-12, atol=1e-14)
    s = np.linspace(0.0, arc.t_cross, 29)
    np.testing.assert_allclose(arc.sol(s), ref.sol(s), rtol=1e-12, atol=1e-14)
    assert arc.nfev == ref.nfev


@settings(max_examples=25, deadline=None)
@given(amplitude=st.floats(0.1, 10.0), phase=st.floats(0.0, 2 * math.pi),
       level=st.floats(-0.9, 0.9))
@example(amplitude=0.1, phase=0.0, level=-0.9)
@example(amplitude=10.0, phase=2 * math.pi, level=0.9)
@example(amplitude=0.1, phase=2 * math.pi, level=0.9)
@example(amplitude=10.0, phase=0.0, level=-0.9)
@example(amplitude=10.0, phase=0.0, level=0.9)
@example(amplitude=0.1, phase=2 * math.pi, level=-0.9)
def test_first_crossing_of_any_level_matches_the_exact_solution(amplitude, phase, level):
    # x = A cos(t + phi); the first t > 0 with x = level A and x decreasing
    y0 = np.array([amplitude * math.cos(phase), -amplitude * math.sin(phase)])
    arc = integrate_to_crossing("DOP853", harmonic, 0.0, y0, 20.0,
                                section=lambda t, y: y[0] - level * amplitude, direction=-1,
                                rtol=1e-12, atol=1e-12 * amplitude)
    exact = (math.acos(level) - phase) % (2 * math.pi)
    assume(exact > 1e-3)  # a start on the level itself is the caller's to guard
    assert arc.t_cross == pytest.approx(exact, abs=1e-8)


def test_no_crossing_before_the_time_bound():
    with pytest.raises(IntegrationStopped, match="no crossing before") as info:
        integrate_to_crossing("RK45", lambda t, y: [-y[0]], 0.0, np.array([1.0]), 5.0,
                              section=x_of, direction=-1, rtol=1e-8, atol=1e-10)
    assert info.value.reason == "time"


def test_escape_stops_the_arc():
    with pytest.raises(IntegrationStopped, match="escaped") as info:
        integrate_to_crossing("DOP853", lambda t, y: [y[0]], 0.0, np.array([1.0]), 50.0,
                              section=lambda t, y: -1.0, direction=1, rtol=1e-8,
                              atol=1e-10, escaped=lambda y: abs(y[0]) > 1e3)
    assert info.value.reason == "escaped"


def test_solver_failure_is_reported():
    # y' = y^2 from 1 blows up at t = 1: the step size collapses
    with pytest.raises(IntegrationStopped, match="integrator failed") as info:
        integrate_to_crossing("RK45", lambda t, y: [y[0] ** 2], 0.0, np.array([1.0]), 2.0,
                              section=lambda t, y: -1.0, direction=1, rtol=1e-8, atol=1e-10)
    assert info.value.reason == "failed"


@pytest.mark.parametrize(("kw", "match"), [
    ({"method": "Euler"}, "method must be one of"),
    ({"direction": 0}, "direction must be 1 or -1"),
    ({"t_bound": 0.0}, "t_bound must be > t0"),
])
def test_bad_arguments_are_refused(kw, match):
    args = {"method": "RK45", "t_bound": 1.0, "direction": 1} | kw
    with pytest.raises(ValueError, match=match):
        integrate_to_crossing(args["method"], harmonic, 0.0, np.array([1.0, 0.0]),
                              args["t_bound"], section=x_of, direction=args["direction"],
                              rtol=1e-8, atol=1e-10)
