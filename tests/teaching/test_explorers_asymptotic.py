"""Explorers of Sec. 5.4 driven headlessly: moving a slider redraws with the new value."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest

import oscillators as osc


@pytest.fixture
def envelope_calls(monkeypatch):
    seen = []

    def fake(f, eps, a0, *, t_end=None):
        seen.append((f, eps, a0))
        return plt.figure()

    monkeypatch.setattr(osc.explorers, "draw_envelope_comparison", fake)
    return seen


@pytest.fixture
def relaxation_calls(monkeypatch):
    seen = []

    def fake(phi, mu):
        seen.append(mu)
        if mu > 500:
            raise ValueError("too stiff for this test")
        return plt.figure()

    monkeypatch.setattr(osc.explorers, "draw_relaxation_comparison", fake)
    return seen


def test_envelope_explorer_redraws_on_each_slider(envelope_calls):
    box = osc.explorers.envelope_explorer("(1 - x**4)*v", eps=0.1, a0=2.0)
    s_eps, s_a0 = box.children[0].children
    assert envelope_calls[-1] == ("(1 - x**4)*v", 0.1, 2.0)
    s_eps.value = 0.3
    assert envelope_calls[-1][1:] == (0.3, 2.0)
    s_a0.value = 0.5
    assert envelope_calls[-1][1:] == (0.3, 0.5)


def test_relaxation_explorer_redraws_and_survives_errors(relaxation_calls):
    box = osc.explorers.relaxation_explorer("x**2 - 1", mu=10.0)
    (s_mu,) = box.children[0].children
    assert relaxation_calls[-1] == pytest.approx(10.0)
    s_mu.value = 100.0
    assert relaxation_calls[-1] == pytest.approx(100.0)
    s_mu.value = 1000.0  # the fake drawing raises: the explorer prints instead of failing
    assert relaxation_calls[-1] == pytest.approx(1000.0)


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
    assert "period" in fig._suptitle.get_text()
    plt.close(fig)
    with pytest.raises(ValueError, match="mu"):
        osc.figures.draw_relaxation_comparison("x**2 - 1", 0.0)
    with pytest.raises(ValueError, match="phi"):
        osc.figures.draw_relaxation_comparison("x**2 + 1", 10.0)
