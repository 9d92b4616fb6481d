"""The regularised (smoothed-friction) belt oscillator against independent references: the
closed-form motion while carried along, a Radau integration of the smooth slip branch, and
the cycle assembled from a Radau slip and the kinematics of sticking."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import oscillators as osc
from oscillators.analysis.regularised_friction import BAND, regularised_run

V0, DELTA = 0.5, 0.01


def _slip_branch(t, y):
    # the textbook's branch for v - v0 < 0 (no regularisation), Eq. (5.25)
    return [y[1], 0.5 + 0.5 * (y[1] - V0 + 1) ** 2 - 2 * DELTA * y[1] - y[0]]


def _radau_cycle():
    """Slip from C = (0.99, v0) to B with Radau, then stick from B to C at speed v0."""
    def back(t, y):
        return y[1] - V0

    back.terminal, back.direction = True, 1
    sol = solve_ivp(_slip_branch, (0, 50), [0.99, V0], method="Radau", events=back,
                    rtol=1e-12, atol=1e-14)
    x_b = sol.y_events[0][0, 0]
    return x_b, sol.t_events[0][0] + (0.99 - x_b) / V0


def test_carried_along_the_belt_until_the_spring_exceeds_the_threshold():
    w = 1e-5
    run = regularised_run(osc.stick_slip(), (0.0, V0), 3.0, width=w)
    (t_in, t_out), = run.stick_intervals
    assert t_in == 0.0 and run.stuck_since is None
    t = np.linspace(0.0, 1.9, 200)
    x, v = run.sol(t)
    np.testing.assert_allclose(x, V0 * t, atol=20 * w)        # x = v0 t while stuck
    assert np.max(np.abs(v - V0)) < BAND * w
    # the grip breaks at x_C = r0 - 2 delta v0 = 0.99 (t = 1.98); the slip leaves the belt
    # speed tangentially, v - v0 ~ -v0 s^2/2, so the band is left about sqrt(2 band / v0) later
    lag = math.sqrt(2 * BAND * w / V0)
    assert 1.98 < t_out < 1.98 + 1.2 * lag


def test_slipping_motion_is_the_smooth_branch():
    w = 1e-5
    run = regularised_run(osc.stick_slip(), (3.0, 0.0), 5.0, width=w)

    def reach(t, y):
        return y[1] - (V0 - BAND * w)

    reach.terminal, reach.direction = True, 1
    ref = solve_ivp(_slip_branch, (0, 5.0), [3.0, 0.0], method="Radau", events=reach,
                    rtol=1e-12, atol=1e-14, dense_output=True)
    t_hit = ref.t_events[0][0]
    assert not run.stick_intervals  # it reaches the belt speed and rides on to t = 5
    assert run.stuck_since == pytest.approx(t_hit, abs=1e-7)
    t = np.linspace(0.0, t_hit, 50)
    np.testing.assert_allclose(run.sol(t), ref.sol(t), atol=1e-7)


def test_cycle_period_converges_linearly_in_the_width():
    x_b, period = _radau_cycle()
    gaps = []
    for w in (1e-4, 1e-5):
        run = regularised_run(osc.stick_slip(), (0.7, 0.0), 60.0, width=w)
        (a, _), (b, _) = run.stick_intervals[-2:]
        gaps.append(abs((b - a) - period))
        assert run.sol(b)[0] == pytest.approx(x_b, abs=20 * w)  # back on the belt at B
    assert gaps[1] < 30 * 1e-5
    assert 5 < gaps[0] / gaps[1] < 20  # O(width)


def test_froude_without_detachment_never_lets_go():
    s = osc.froude_pendulum(omega0=0.9)  # r0 = 1 > omega0^2 + 2 delta v0 = 0.82
    run = regularised_run(s, (0.3, 0.0), 80.0)
    assert run.stuck_since is not None and run.success
    assert all(b < run.stuck_since for _, b in run.stick_intervals)
    late = run.t > run.stuck_since
    assert np.max(np.abs(run.v[late] - 0.5)) < BAND * run.width
    assert run.x[-1] - run.sol(run.stuck_since)[0] > 2 * math.pi  # over the top, round again


@pytest.mark.parametrize(("kwargs", "match"), [
    ({"system": osc.van_der_pol(1.0)}, "system"),
    ({"system": osc.stick_slip(r0=1.2)}, "r0"),
    ({"width": 0.0}, "width"),
    ({"width": 0.1}, "width"),
    ({"t_end": -1.0}, "t_end"),
    ({"y0": (1.0, 2.0, 3.0)}, "y0"),
    ({"y0": [(1.0, 0.0), (2.0, 0.0)]}, "y0"),
    ({"n_points": 1}, "n_points"),
    ({"rtol": 1.0}, "rtol"),
])
def test_bad_input_is_refused(kwargs, match):
    args = {"system": osc.stick_slip(), "y0": (0.7, 0.0), "t_end": 1.0} | kwargs
    with pytest.raises(ValueError, match=match):
        regularised_run(args.pop("system"), args.pop("y0"), args.pop("t_end"), **args)
