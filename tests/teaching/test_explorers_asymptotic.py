"""Explorers of Sec. 5.4 driven headlessly: moving a slider redraws with the new value."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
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
