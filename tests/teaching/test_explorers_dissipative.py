"""Explorers of Section 5.2 driven headlessly: moving a slider redraws with the new values;
the drawing functions produce their panels and refuse bad input."""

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


def test_draw_coulomb_marks_the_simulated_rest():
    fig = osc.figures.draw_coulomb(0.5, -3.3)
    _, phase = fig.axes
    assert "3 half vibrations" in fig.get_suptitle()
    # the simulation dots end at the rest position 0.3 = -(-3.3 + 3 * 2 * 0.5)
    dots = next(ln for ln in phase.lines if ln.get_label() == "simulation")
    assert dots.get_xdata()[-1] == pytest.approx(0.3, abs=1e-8)


def test_draw_turbulent_compares_construction_and_simulation():
    fig = osc.figures.draw_turbulent(1.0, -3.0, "linear", n=4)
    _, motion = fig.axes
    sim, marks = motion.lines[:2]
    t, x = np.asarray(sim.get_xdata()), np.asarray(sim.get_ydata())
    for tt, xx in zip(marks.get_xdata(), marks.get_ydata(), strict=True):
        assert np.interp(tt, t, x) == pytest.approx(xx, abs=1e-3)


@pytest.mark.parametrize("call, match", [
    (lambda: osc.figures.draw_coulomb(0.0, -3.0), "c0"),
    (lambda: osc.figures.draw_coulomb(0.5, 0.4), "sticky"),
    (lambda: osc.figures.draw_turbulent(-1.0, -3.0), "alpha"),
    (lambda: osc.figures.draw_turbulent(1.0, 0.0), "x0"),
    (lambda: osc.figures.draw_turbulent(1.0, 3.5, "pendulum"), "x0"),
    (lambda: osc.figures.draw_turbulent(1.0, -3.0, "cubic"), "potential"),
    (lambda: osc.figures.draw_turbulent(1.0, -3.0, n=0), "n"),
])
def test_drawings_refuse_bad_input(call, match):
    with pytest.raises(ValueError, match=match):
        call()
