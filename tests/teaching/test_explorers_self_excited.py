"""Figures and explorers of Section 5.3, driven headlessly."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest

import oscillators as osc


@pytest.fixture
def vdp_calls(monkeypatch):
    seen = []

    def fake(mu, *, start):
        seen.append((mu, start))
        return plt.figure()

    monkeypatch.setattr(osc.explorers, "draw_van_der_pol", fake)
    return seen


@pytest.fixture
def belt_calls(monkeypatch):
    seen = []

    def fake(v0, delta):
        seen.append((v0, delta))
        if v0 >= 1.0:
            raise osc.NoCycleError("no stick-slip cycle")
        return plt.figure()

    monkeypatch.setattr(osc.explorers, "draw_stick_slip", fake)
    return seen


def test_van_der_pol_explorer_redraws_on_each_slider(vdp_calls):
    box = osc.explorers.van_der_pol_explorer(mu=1.0, x0=4.0)
    s_mu, s_x0 = box.children[0].children
    assert vdp_calls[-1] == (1.0, (4.0, 0.0))
    s_mu.value = 10.0
    assert vdp_calls[-1][0] == pytest.approx(10.0)
    s_x0.value = 0.5
    assert vdp_calls[-1] == (pytest.approx(10.0), (0.5, 0.0))


def test_stick_slip_explorer_redraws_and_survives_a_belt_without_cycle(belt_calls, capsys):
    box = osc.explorers.stick_slip_explorer(v0=0.5, delta=0.01)
    s_v0, s_delta = box.children[0].children
    assert belt_calls[-1] == (0.5, 0.01)
    s_delta.value = 0.05
    assert belt_calls[-1] == (0.5, 0.05)
    s_v0.value = 1.2  # the fake raises NoCycleError: the explorer prints instead
    assert belt_calls[-1] == (pytest.approx(1.2), 0.05)
    assert "no stick-slip cycle" in capsys.readouterr().out  # headless: Output prints through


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
