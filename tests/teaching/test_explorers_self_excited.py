"""Explorers of Section 5.3 driven headlessly: moving a slider redraws with the new value.

The drawing functions themselves are tested in tests/figures."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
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
