"""Figures: the data behind them (nbval ignores images), layout, and input errors."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.figure import Figure

import oscillators as osc


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


def test_phase_portrait_trajectories_field_and_fixed_points() -> None:
    s = osc.damped_pendulum(0.2)
    starts = [(-3.0, 2.5), (3.0, -2.5), (0.5, 0.0)]
    fig = osc.figures.draw_phase_portrait(s, xlim=(-4, 4), vlim=(-3, 3), starts=starts, t_end=15.0)
    assert isinstance(fig, Figure)
    ax = fig.axes[0]
    lines = [ln for ln in ax.lines if ln.get_linestyle() != "None"]
    assert len(lines) == 3
    ref = osc.simulate(s, np.array(starts), 15.0, n_points=2001)
    np.testing.assert_allclose(lines[2].get_xdata(), ref.x[2])
    points = [ln for ln in ax.lines if ln.get_linestyle() == "None"]
    assert len(points) == 3  # -pi, 0, pi; one legend label per kind
    markers = {ln.get_label(): (ln.get_xdata()[0], ln.get_ydata()[0]) for ln in points}
    assert {k for k in markers if not k.startswith("_")} == {"saddle", "stable focus"}
    assert markers["stable focus"] == pytest.approx((0.0, 0.0), abs=1e-12)
    assert len(ax.collections) > 0  # streamlines
    assert ax.get_xlim() == (-4, 4) and ax.get_title().startswith("$")


def test_phase_portrait_quiver_energy_levels_and_existing_axes() -> None:
    fig0, ax = plt.subplots()
    s = osc.pendulum()
    fig = osc.figures.draw_phase_portrait(
        s, ax, xlim=(-4, 4), field="quiver", energy_levels=[0.5, 2.0], fixed_points=False
    )
    assert fig is fig0
    curve = ax.lines[0]
    x, v = np.asarray(curve.get_xdata()), np.asarray(curve.get_ydata())
    ok = np.isfinite(v)
    np.testing.assert_allclose(s.energy(x[ok], v[ok]), 0.5, atol=1e-12)


def test_level_curve_closes_at_turning_points() -> None:
    s = osc.duffing(-0.25)
    x, v = osc.figures.level_curve(s, 0.5, (-3, 3), n=61)
    ok = np.isfinite(v)
    np.testing.assert_allclose(s.energy(x[ok], v[ok]), 0.5, atol=1e-12)
    xm, xM = osc.turning_points(s, 0.5)
    assert np.any(np.isclose(x, xm, atol=1e-13)) and np.any(np.isclose(x, xM, atol=1e-13))
    assert np.nanmin(v) == 0.0


def test_potential_and_portrait_layout() -> None:
    s = osc.duffing(-0.25)
    energies = [0.3, 0.7, 1.0, 1.3]
    fig = osc.figures.draw_potential_and_portrait(s, energies, (-3, 3), labels=list("abcd"))
    top, bottom = fig.axes
    assert top.get_shared_x_axes().joined(top, bottom)
    u_line = top.lines[0]
    np.testing.assert_allclose(u_line.get_ydata(), s.potential(u_line.get_xdata()))
    texts = [t.get_text() for t in top.texts]
    assert texts == list("abcd")
    kinds = sorted(t.get_text() for t in bottom.texts)
    assert kinds == ["C", "S", "S"]


def test_time_series_envelopes() -> None:
    t = np.linspace(0, 10, 101)
    x = np.exp(-0.1 * t) * np.cos(t)
    a = np.exp(-0.1 * t)
    for env in (a, lambda s: np.exp(-0.1 * s), (a, -0.5 * a)):
        fig = osc.figures.draw_time_series(t, x, envelope=env, label="x")
        ax = fig.axes[0]
        assert len(ax.lines) == 3
        np.testing.assert_allclose(ax.lines[1].get_ydata(), a)
    assert len(osc.figures.draw_time_series(t, x).axes[0].lines) == 1


def test_cylinder_portrait_wraps_angles() -> None:
    s = osc.damped_pendulum(0.05)
    fig = osc.figures.draw_cylinder_portrait(s, [(0.0, 2.5), (0.0, -2.2)], 30.0)
    ax = fig.axes[0]
    traj = [ln for ln in ax.lines if ln.get_linestyle() != "None"]
    phi = np.concatenate([np.asarray(ln.get_xdata()) for ln in traj])
    phi = phi[np.isfinite(phi)]
    assert phi.min() >= -np.pi and phi.max() < np.pi
    assert np.any(np.isnan(traj[0].get_xdata()))  # a rotation crosses the seam
    fig3 = osc.figures.draw_cylinder_portrait(s, [(0.0, 2.5)], 20.0, three_d=True)
    assert fig3.axes[0].name == "3d"


def test_bad_input() -> None:
    s = osc.pendulum()
    with pytest.raises(ValueError, match="xlim"):
        osc.figures.draw_phase_portrait(s, xlim=(2, 1))
    with pytest.raises(ValueError, match="vlim"):
        osc.figures.draw_phase_portrait(s, vlim=(0, float("nan")))
    with pytest.raises(ValueError, match="density"):
        osc.figures.draw_phase_portrait(s, density=0.0)
    with pytest.raises(ValueError, match="t_end"):
        osc.figures.draw_phase_portrait(s, starts=[(1.0, 0.0)], t_end=-1.0)
    with pytest.raises(ValueError, match="system"):
        osc.figures.draw_phase_portrait("pendulum")
    with pytest.raises(ValueError, match="labels"):
        osc.figures.draw_potential_and_portrait(s, [0.5, 1.0], (-3, 3), labels=["a"])
    with pytest.raises(ValueError, match="energies"):
        osc.figures.draw_potential_and_portrait(s, [float("nan")], (-3, 3))
    with pytest.raises(ValueError, match="t and x"):
        osc.figures.draw_time_series(np.arange(3.0), np.arange(4.0))
    with pytest.raises(ValueError, match="envelope"):
        osc.figures.draw_time_series(np.arange(3.0), np.arange(3.0), envelope=np.ones(5))
    with pytest.raises(ValueError, match="system"):
        osc.figures.draw_cylinder_portrait(osc.duffing(0.1), [(0.0, 1.0)])
    with pytest.raises(ValueError, match="energy"):
        osc.figures.level_curve(s, float("inf"), (-1, 1))
    with pytest.raises(ValueError, match="xlim"):
        osc.figures.level_curve(s, 1.0, (1,))


def test_draw_hoop_has_the_two_panels():
    fig = osc.figures.draw_hoop(2.0)
    assert len(fig.axes) == 2
    plt.close(fig)
    with pytest.raises(ValueError):
        osc.figures.draw_hoop(float("nan"))
