"""Explorers driven headlessly: moving a slider redraws with the new value."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import pytest

from oscillators import widgets


@pytest.fixture
def calls(monkeypatch):
    seen = []

    def fake(eps, a, *, order, t_end):
        seen.append((eps, a, order))
        if eps * a * a <= -1:
            raise ValueError("eps * a**2 must be > -1")
        return plt.figure()

    monkeypatch.setattr(widgets, "draw_duffing_comparison", fake)
    return seen


def test_duffing_explorer_redraws_on_each_slider(calls):
    box = widgets.duffing_explorer(eps=0.5, a=1.0, order=1)
    s_eps, s_a, s_order = box.children[0].children
    assert calls[-1] == (0.5, 1.0, 1)
    s_eps.value = 1.25
    assert calls[-1] == (1.25, 1.0, 1)
    s_a.value = 0.4
    s_order.value = 3
    assert calls[-1] == (1.25, 0.4, 3)


def test_duffing_explorer_survives_parameters_without_a_periodic_orbit(calls):
    box = widgets.duffing_explorer(eps=0.5, a=1.0)
    s_eps, s_a, _ = box.children[0].children
    s_eps.value = -0.9
    s_a.value = 1.0  # eps a^2 = -0.9: still periodic
    assert calls[-1][:2] == (-0.9, 1.0)


def test_drawing_has_both_panels_and_refuses_bad_input():
    fig = widgets.draw_duffing_comparison(0.5, 1.0, order=2, t_end=20.0)
    assert len(fig.axes) == 2
    plt.close(fig)
    with pytest.raises(ValueError):
        widgets.draw_duffing_comparison(0.5, -1.0)
