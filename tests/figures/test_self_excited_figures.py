"""Figures of Section 5.3: limit cycles of van der Pol's equation and the stick-slip cycle,
with the data behind them; bad input is refused."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest

import oscillators as osc


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


def test_van_der_pol_drawing_shows_the_cycle_amplitude():
    fig = osc.figures.draw_van_der_pol(1.0, t_end=20.0)
    left, right = fig.axes
    cycle = left.lines[1]
    assert np.max(cycle.get_xdata()) == pytest.approx(2.00862, abs=1e-5)  # van der Pol, mu = 1
    assert right.get_xlabel() == "$t$"
    plt.close(fig)
    with pytest.raises(ValueError, match="mu"):
        osc.figures.draw_van_der_pol(0.0)
    with pytest.raises(ValueError, match="t_end"):
        osc.figures.draw_van_der_pol(1.0, t_end=-1.0)


def test_stick_slip_drawing_marks_the_stick_phases():
    fig = osc.figures.draw_stick_slip(0.5, 0.01)
    portrait, velocity = fig.axes
    assert {t.get_text() for t in portrait.texts} >= {"A", "B", "C", "S"}
    assert len(velocity.patches) == 3  # three periods, one stick phase each
    plt.close(fig)


def test_stick_slip_drawing_raises_without_a_cycle():
    with pytest.raises(ValueError):  # NoCycleError is a ValueError
        osc.figures.draw_stick_slip(1.5, 0.1)


def test_building_blocks_refuse_bad_input():
    with pytest.raises(ValueError, match="TrappingRegion"):
        osc.figures.draw_trapping_region("ring")
    with pytest.raises(ValueError, match="stick_slip"):
        osc.figures.draw_belt_portrait(osc.van_der_pol(1.0))
    with pytest.raises(ValueError, match="StickSlipCycle"):
        osc.figures.draw_stick_slip_velocity(osc.limit_cycle(osc.van_der_pol(1.0)))
    cyc = osc.stick_slip_cycle(osc.stick_slip())
    with pytest.raises(ValueError, match="periods"):
        osc.figures.draw_stick_slip_velocity(cyc, periods=0)
    region = osc.trapping_region(osc.van_der_pol(0.3), 0.5, 3.0)
    fig = osc.figures.draw_trapping_region(region)
    assert len(fig.axes[0].lines) >= 4
    plt.close(fig)
