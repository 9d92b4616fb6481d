"""Bad input to the friction and conservative models (issue #19, items 1-3)."""

from __future__ import annotations

from collections.abc import Callable

import pytest
from hypothesis import example, given
from hypothesis import strategies as st

import oscillators as osc


@pytest.mark.parametrize("x0, c0", [(1e17, 1.0), (1e6, 1e-6), (-1e300, 1.0)])
def test_coulomb_turning_points_refuses_endless_sequences(x0: float, c0: float) -> None:
    # refused before any swing is computed (the message gives the count it would need)
    with pytest.raises(ValueError, match=r"x0, c0 would need about .* swings"):
        osc.coulomb_turning_points(x0, c0)


def test_coulomb_turning_points_unchanged_for_the_book() -> None:
    seq = osc.coulomb_turning_points(-3.3, 0.5)
    assert [round(float(x), 12) for x in seq.turning_points] == [-3.3, 2.3, -1.3, 0.3]
    assert osc.coulomb_turning_points(1000.0, 0.5).half_vibrations == 1000


@given(st.floats(min_value=-100.0, max_value=100.0), st.floats(min_value=0.01, max_value=10.0))
@example(100.0, 0.01)
@example(-3.5, 0.5)
@example(-100.0, 0.01)
@example(100.0, 10.0)
@example(-100.0, 10.0)
def test_coulomb_turning_points_count(x0: float, c0: float) -> None:
    seq = osc.coulomb_turning_points(x0, c0)
    assert abs(seq.rest_position) <= c0 * (1 + 1e-9)
    assert seq.half_vibrations <= (abs(x0) - c0) / (2 * c0) + 2


@pytest.mark.parametrize("make, y0, t_end, name", [
    (osc.stick_slip, (1e10, 0.0), 10.0, "x0"),
    (osc.stick_slip, (1e300, 0.0), 10.0, "x0"),
    (lambda: osc.coulomb(0.5), (1e300, 0.0), 10.0, "x0"),
    (lambda: osc.coulomb(0.5), (0.0, 1e200), 10.0, "v0"),
    (lambda: osc.coulomb(1e-9), (1.0, 0.0), 1e5, "t_end - t_start"),
    (osc.stick_slip, (1.0, 0.0), 1e300, "t_end - t_start"),
])
def test_hybrid_integrate_refuses_unbounded_work(
    make: Callable, y0: tuple, t_end: float, name: str
) -> None:
    # refused up front, by the parameter's name, before any integration
    with pytest.raises(ValueError, match=name):
        make().integrate(y0, t_end)


def test_hybrid_integrate_via_simulate_refuses_unbounded_work() -> None:
    with pytest.raises(ValueError, match="t_end - t_start"):
        osc.simulate(osc.coulomb(0.5), (1.0, 0.0), 10.0, t_start=-1e17)


@pytest.mark.parametrize("make, name", [
    (lambda: osc.pendulum(1e200), "omega0"),
    (lambda: osc.rotating_hoop(1e300), "omega"),
    (lambda: osc.froude_pendulum(omega0=1e300), "omega0"),
    (lambda: osc.braking_zone_turning_points(1e300), "x0"),
    (lambda: osc.models.braking_zone_half_vibrations(1e300), "x0"),
    (lambda: osc.braking_zone_turning_points(1e5), "x0"),
])
def test_overflowing_parameters_are_named(make: Callable, name: str) -> None:
    with pytest.raises(ValueError, match=name):
        make()


def test_braking_zone_unchanged_for_the_book() -> None:
    assert osc.braking_zone_turning_points(-3.0).half_vibrations == 5
    assert osc.models.braking_zone_half_vibrations(-10.0) == 51


def test_friction_law_that_raises_is_named() -> None:
    with pytest.raises(ValueError, match="friction law r raised ZeroDivisionError"):
        osc.stick_slip(r=lambda v: 1 / 0)
    with pytest.raises(ValueError, match="friction law m_r raised"):
        osc.froude_pendulum(m_r=lambda v: 1 / 0)


def test_stick_slip_cycle_of_a_slow_belt_whose_transient_sticks_long() -> None:
    # the transient sticks at t = 3.5 and rides with the belt for 2.6e4 > t_max = 1e4: it
    # sticks, so the cycle is found (it used to say "does not stick within t_max")
    cyc = osc.stick_slip_cycle(osc.stick_slip(v0=1e-5))
    assert cyc.first_stick_time < 10.0
    assert cyc.reached_time > 1e4
    assert cyc.period == pytest.approx(cyc.slip_time + (cyc.C[0] - cyc.B[0]) / 1e-5, rel=1e-9)


def test_stick_slip_cycle_whose_own_stick_outlasts_t_max_says_so() -> None:
    with pytest.raises(osc.NoCycleError, match=r"stick phase of the cycle.*ends after t_max = 5"):
        osc.stick_slip_cycle(osc.stick_slip(v0=1e-5), t_max=5.0)
