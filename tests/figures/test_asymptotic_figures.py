"""Figures of Sec. 5.4: the asymptotic methods against the numerical solution."""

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


def test_envelope_drawing_shows_simulation_and_envelope():
    fig = osc.figures.draw_envelope_comparison("(1 - x**2)*v", 0.2, 0.5, t_end=20.0)
    top, _ = fig.axes
    x_line, upper, lower = top.lines[:3]
    # the dashed envelope is symmetric and starts at a0
    assert np.allclose(upper.get_ydata(), -lower.get_ydata())
    assert upper.get_ydata()[0] == pytest.approx(0.5)
    assert x_line.get_ydata()[0] == pytest.approx(0.5)
    plt.close(fig)
    with pytest.raises(ValueError, match="eps"):
        osc.figures.draw_envelope_comparison("(1 - x**2)*v", -0.1, 1.0)


def test_relaxation_drawing_compares_the_periods():
    fig = osc.figures.draw_relaxation_comparison("x**2 - 1", 20.0)
    left, _ = fig.axes
    numerical, limit = left.lines[:2]
    # both cycles start at their largest x; the limit cycle spans 3 - 2 ln 2 in t/mu
    assert numerical.get_ydata()[0] == pytest.approx(np.max(numerical.get_ydata()))
    assert limit.get_xdata()[-1] == pytest.approx(3 - 2 * np.log(2))
    assert "period" in fig.get_suptitle()
    plt.close(fig)
    with pytest.raises(ValueError, match="mu"):
        osc.figures.draw_relaxation_comparison("x**2 - 1", 0.0)
    with pytest.raises(ValueError, match="phi"):
        osc.figures.draw_relaxation_comparison("x**2 + 1", 10.0)


def test_duffing_drawing_has_both_panels_and_refuses_bad_input():
    fig = osc.figures.draw_duffing_comparison(0.5, 1.0, order=2, t_end=20.0)
    assert len(fig.axes) == 2
    plt.close(fig)
    with pytest.raises(ValueError):
        osc.figures.draw_duffing_comparison(0.5, -1.0)
