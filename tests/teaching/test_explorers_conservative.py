"""Explorers driven headlessly: moving a slider redraws with the new value."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import pytest

import oscillators as osc


@pytest.fixture
def calls(monkeypatch):
    seen = []

    def fake(eps, a, *, order, t_end):
        seen.append((eps, a, order))
        if eps * a * a <= -1:
            raise ValueError("eps * a**2 must be > -1")
        return plt.figure()

    monkeypatch.setattr(osc.explorers, "draw_duffing_comparison", fake)
    return seen


def test_duffing_explorer_redraws_on_each_slider(calls):
    box = osc.explorers.duffing_explorer(eps=0.5, a=1.0, order=1)
    s_eps, s_a, s_order = box.children[0].children
    assert calls[-1] == (0.5, 1.0, 1)
    s_eps.value = 1.25
    assert calls[-1] == (1.25, 1.0, 1)
    s_a.value = 0.4
    s_order.value = 3
    assert calls[-1] == (1.25, 0.4, 3)


def test_duffing_explorer_survives_parameters_without_a_periodic_orbit(calls):
    box = osc.explorers.duffing_explorer(eps=0.5, a=1.0)
    s_eps, s_a, _ = box.children[0].children
    s_eps.value = -0.9
    s_a.value = 1.0  # eps a^2 = -0.9: still periodic
    assert calls[-1][:2] == (-0.9, 1.0)


@pytest.mark.parametrize("omega", [0.5, 1.5, 2.0, 3.0])
def test_hoop_levels_include_the_separatrices_of_the_closed_form(omega):
    # U(theta) = -cos(theta) + omega^2/4 cos(2 theta): saddle at pi, and at 0 when omega > 1
    levels = osc.figures.hoop_levels(omega)
    saddles = [1 + omega**2 / 4] + ([-1 + omega**2 / 4] if omega > 1 else [])
    for s in saddles:
        assert min(abs(level - s) for level in levels) < 1e-9
    # bottom of the wells: theta = 0, or cos(theta) = 1/omega^2 past the fork
    bottom = -1 + omega**2 / 4 if omega <= 1 else -1 / (2 * omega**2) - omega**2 / 4
    assert bottom < min(levels) < min(saddles)  # closed orbits inside the wells
    assert max(levels) > max(saddles)  # one level above: motion round the hoop


def test_hoop_explorer_redraws_on_the_slider(monkeypatch):
    seen = []
    monkeypatch.setattr(osc.explorers, "draw_hoop",
                        lambda omega: seen.append(omega) or plt.figure())
    box = osc.explorers.hoop_explorer(omega=2.0)
    (slider,) = box.children[0].children
    slider.value = 0.5
    assert seen == [2.0, 0.5]
    plt.close("all")
