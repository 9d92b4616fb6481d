"""The hoop figure at the bifurcation omega = 1 (issue #19)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest

import oscillators as osc


def test_levels_at_bifurcation_are_continuous() -> None:
    at = osc.figures.hoop_levels(1.0)
    below = osc.figures.hoop_levels(1.0 - 1e-6)
    # bottom U(0) = -3/4, saddle U(pi) = 5/4: two levels in the well, the saddle, one above
    assert at == pytest.approx([-0.15, -0.55, 1.25, 1.55])
    assert np.allclose(at, below, atol=1e-5)


def test_draw_hoop_at_bifurcation() -> None:
    fig = osc.figures.draw_hoop(1.0)
    assert len(fig.axes) == 2
    plt.close("all")
