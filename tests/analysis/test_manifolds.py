"""Separatrices of saddles against exact invariant curves and energy conservation."""

from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest

import oscillators as osc
from oscillators.analysis.manifolds import separatrices

LINEAR_SADDLE = osc.System("linear saddle", lambda x, v: x + 0 * v,
                           jac=lambda x, v: (1.0 + 0 * x, 0 * v))


def test_linear_saddle_has_the_diagonals_as_separatrices():
    s = separatrices(LINEAR_SADDLE, 0.0, t_end=5.0)
    for x, v in s.stable:
        np.testing.assert_allclose(v, -x, atol=1e-9)
        assert abs(x[-1]) < abs(x[0])  # forward time: towards the saddle
    for x, v in s.unstable:
        np.testing.assert_allclose(v, x, atol=1e-9)
        assert abs(x[-1]) > abs(x[0])


def test_pendulum_separatrices_lie_on_the_level_of_the_saddle():
    p = osc.pendulum()
    s = separatrices(p, math.pi, t_end=30.0, bounds=((-1.0, 7.5), (-2.5, 2.5)))
    for x, v in s.stable + s.unstable:
        energy = 0.5 * v**2 + (1 - np.cos(x))  # independent of the package's potential
        np.testing.assert_allclose(energy, 2.0, atol=1e-8)
        assert np.all((x >= -1.0 - 1e-6) & (x <= 7.5 + 1e-6))
    # the unstable curves of the undamped pendulum rotate on towards the saddles at
    # -pi and 3 pi, and stop where they leave the box
    ends = sorted(float(x[-1]) for x, _ in s.unstable)
    np.testing.assert_allclose(ends, [-1.0, 7.5], atol=1e-2)


@pytest.mark.parametrize("delta", [0.25, 1.5])
def test_damped_pendulum_branches_leave_along_the_eigenvectors(delta):
    s = separatrices(osc.damped_pendulum(delta), math.pi, t_end=60.0,
                     bounds=((-5.0, 8.0), (-4.0, 4.0)))
    lam_s = -delta - math.sqrt(delta**2 + 1)
    lam_u = -delta + math.sqrt(delta**2 + 1)
    for x, v in s.stable:
        assert v[-1] / (x[-1] - math.pi) == pytest.approx(lam_s, rel=1e-4)
    for x, v in s.unstable:
        assert v[0] / (x[0] - math.pi) == pytest.approx(lam_u, rel=1e-4)
        # damped: the unstable curves end in the foci/nodes at 0 and 2 pi
        assert min(abs(x[-1]), abs(x[-1] - 2 * math.pi)) < 0.05


def test_draw_styles_stable_solid_unstable_dashed():
    s = separatrices(osc.damped_pendulum(0.5), math.pi, t_end=30.0, bounds=((-4, 4), (-3, 3)))
    fig, ax = plt.subplots()
    s.draw(ax)
    assert [line.get_linestyle() for line in ax.lines] == ["-", "-", "--", "--"]
    plt.close(fig)


def test_bad_input():
    with pytest.raises(ValueError, match="not a saddle"):
        separatrices(osc.pendulum(), 0.0)
    with pytest.raises(ValueError, match="not a fixed point"):
        separatrices(osc.pendulum(), 1.0)
    with pytest.raises(ValueError, match="offset"):
        separatrices(osc.pendulum(), math.pi, offset=0.0)
    with pytest.raises(ValueError, match="t_end"):
        separatrices(osc.pendulum(), math.pi, t_end=-1.0)
    with pytest.raises(ValueError, match="bounds"):
        separatrices(osc.pendulum(), math.pi, bounds=((0, 1), (-1, 1)))
    with pytest.raises(ValueError, match="bounds"):
        separatrices(osc.pendulum(), math.pi, bounds=3.0)
    with pytest.raises(ValueError, match="system"):
        separatrices("pendulum", math.pi)
    with pytest.raises(ValueError, match="n_points"):
        separatrices(osc.pendulum(), math.pi, n_points=1)
