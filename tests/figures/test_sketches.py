"""Schematic drawings: each returns a figure with its elements; bad arguments are refused."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest

from oscillators.figures import friction_sketches, sketches

SKETCHES = [getattr(m, n) for m in (sketches, friction_sketches) for n in m.__all__
            if n.startswith("draw_")]


@pytest.mark.parametrize("draw", SKETCHES, ids=lambda f: f.__name__)
def test_each_sketch_draws_something(draw):
    fig = draw()
    ax = fig.axes[0]
    assert ax.lines or ax.patches
    assert not ax.axison and ax.get_aspect() == 1.0
    plt.close(fig)


def test_spring_spans_its_end_points():
    fig, ax = plt.subplots()
    sketches.spring(ax, (0, 0), (2, 0), coils=5)
    xs, ys = ax.lines[0].get_data()
    assert xs[0] == pytest.approx(0) and xs[-1] == pytest.approx(2)
    assert np.max(np.abs(ys)) == pytest.approx(0.15)
    plt.close(fig)


def test_bad_arguments():
    _, ax = plt.subplots()
    with pytest.raises(ValueError, match="coils"):
        sketches.spring(ax, (0, 0), (2, 0), coils=0)
    with pytest.raises(ValueError, match="apart"):
        sketches.spring(ax, (0, 0), (0.1, 0))
    with pytest.raises(ValueError, match="side"):
        sketches.ground(ax, 0, 1, 0, side="up")
    with pytest.raises(ValueError, match="x_mass"):
        sketches.draw_point_on_curve(x_mass=5.0)
    with pytest.raises(ValueError, match="x_range"):
        sketches.draw_point_on_curve(x_range=(1.0, -1.0))
    with pytest.raises(ValueError, match="angle"):
        friction_sketches.draw_froude_pendulum(angle=3.0)
    with pytest.raises(ValueError, match="theta"):
        sketches.draw_rotating_hoop(theta=float("nan"))
    plt.close("all")
