"""Explorers of Section 5.2 driven headlessly: moving a slider redraws with the new values.

The drawing functions themselves are tested in tests/figures."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import pytest

import oscillators as osc


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


@pytest.fixture
def calls(monkeypatch):
    seen = []

    def fake(name, fails=lambda *a: False):
        def draw(*args, **kw):
            seen.append((name, args))
            if fails(*args):
                raise ValueError("no motion")
            return plt.figure()

        return draw

    monkeypatch.setattr(osc.explorers, "draw_damped_pendulum", fake("pendulum"))
    monkeypatch.setattr(osc.explorers, "draw_coulomb",
                        fake("coulomb", lambda c0, x0: abs(x0) <= c0))
    monkeypatch.setattr(osc.explorers, "draw_turbulent", fake("turbulent"))
    return seen


def test_damped_pendulum_explorer_redraws(calls):
    box = osc.explorers.damped_pendulum_explorer(delta=0.2)
    (s_delta,) = box.children[0].children
    assert calls[-1] == ("pendulum", (0.2,))
    s_delta.value = 1.1
    assert calls[-1] == ("pendulum", (1.1,))


def test_coulomb_explorer_redraws_and_survives_a_release_in_the_sticky_zone(calls):
    box = osc.explorers.coulomb_explorer(c0=0.5, x0=-4.2)
    s_c0, s_x0 = box.children[0].children
    assert calls[-1] == ("coulomb", (0.5, -4.2))
    s_x0.value = 0.3  # inside the sticky zone: the drawing raises, the widget prints instead
    assert calls[-1] == ("coulomb", (0.5, 0.3))
    s_c0.value = 0.2
    assert calls[-1] == ("coulomb", (0.2, 0.3))


def test_turbulent_explorer_redraws_on_each_control(calls):
    box = osc.explorers.turbulent_explorer(alpha=1.0, x0=-3.0, potential="linear")
    s_alpha, s_x0, d_pot = box.children[0].children
    assert calls[-1] == ("turbulent", (1.0, -3.0, "linear"))
    s_alpha.value = 2.0
    s_x0.value = 1.5
    d_pot.value = "pendulum"
    assert calls[-1] == ("turbulent", (2.0, 1.5, "pendulum"))
