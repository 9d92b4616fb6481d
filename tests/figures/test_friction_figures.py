"""Figures of Section 5.2 and Exercises 5.5-5.6: the data behind each drawing is checked
against independent references (closed forms, a simulation, quadrature of the energy
equation); every public function refuses bad input."""

import matplotlib

matplotlib.use("Agg")

import itertools
import math

import matplotlib.pyplot as plt
import numpy as np
import pytest
from scipy.integrate import quad
from scipy.optimize import brentq

import oscillators as osc
from oscillators.models.friction.braking_zone import braking_zone, braking_zone_turning_points
from oscillators.models.friction.coulomb import coulomb_turning_points
from oscillators.models.friction.quadratic_damping import turbulent_turning_points


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


# -- Figs. 5.6, 5.7 -------------------------------------------------------------------------------
def test_friction_force_diagram_draws_the_law_and_the_segment():
    fig = osc.figures.draw_friction_force(2.0, vmax=3.0)
    left, right, segment = fig.axes[0].lines[:3]
    assert set(left.get_ydata()) == {2.0} and max(left.get_xdata()) == 0.0
    assert set(right.get_ydata()) == {-2.0} and min(right.get_xdata()) == 0.0
    assert list(segment.get_xdata()) == [0.0, 0.0] and list(segment.get_ydata()) == [-2.0, 2.0]


def test_dissipation_diagram_supporting_lines_stay_below_the_graph():
    fig = osc.figures.draw_dissipation_function(1.5, subgradients=(-1.0, -0.3, 1.0))
    graph, *support = fig.axes[0].lines
    v, d = graph.get_xdata(), graph.get_ydata()
    np.testing.assert_allclose(d, 1.5 * np.abs(v))
    for line in support:  # a subgradient line never rises above the convex graph
        assert np.all(line.get_ydata() <= d + 1e-12)


@pytest.mark.parametrize("call", [
    lambda: osc.figures.draw_friction_force(0.0),
    lambda: osc.figures.draw_friction_force(1.0, vmax=-1.0),
    lambda: osc.figures.draw_dissipation_function(-1.0),
    lambda: osc.figures.draw_dissipation_function(1.0, subgradients=(1.5,)),
])
def test_friction_diagrams_refuse_bad_input(call):
    with pytest.raises(ValueError):
        call()


# -- Fig. 5.8 -------------------------------------------------------------------------------------
def test_damped_pendulum_figure_has_plane_and_cylinder():
    fig = osc.figures.draw_damped_pendulum(0.2, xlim=(-4.0, 4.0), n_starts=2, t_end=8.0,
                                           density=0.3)
    plane, cyl = fig.axes[:2]
    assert plane.get_xlim() == (-4.0, 4.0)
    assert cyl.get_xlim() == pytest.approx((-math.pi, math.pi))
    # the wrapped curves never leave the strip
    for line in cyl.lines:
        x = np.asarray(line.get_xdata(), float)
        assert np.all((x[np.isfinite(x)] >= -math.pi) & (x[np.isfinite(x)] <= math.pi))


def test_damped_pendulum_figure_refuses_bad_input():
    with pytest.raises(ValueError, match="delta"):
        osc.figures.draw_damped_pendulum(-0.1)
    with pytest.raises(ValueError, match="xlim"):
        osc.figures.draw_damped_pendulum(0.1, xlim=(2.0, 1.0))
    with pytest.raises(ValueError, match="n_starts"):
        osc.figures.draw_damped_pendulum(0.1, n_starts=0)
    with pytest.raises(ValueError, match="ax must be"):
        osc.figures.draw_damped_pendulum(0.1, ax=[plt.subplots()[1]])


# -- Figs. 5.9, 5.10 ------------------------------------------------------------------------------
def test_coulomb_energy_lines_meet_the_parabola_at_the_turning_points():
    seq = coulomb_turning_points(-4.2, 0.5, k=2.0)
    fig = osc.figures.draw_coulomb_energy(seq)
    lines = fig.axes[0].lines[1:1 + seq.half_vibrations]
    for i, line in enumerate(lines):
        x, e = line.get_xdata(), line.get_ydata()
        # both ends on the parabola k x^2 / 2 (independent of the package: closed form)
        np.testing.assert_allclose([e[0], e[-1]], [x[0] ** 2, x[-1] ** 2], atol=1e-12)
        np.testing.assert_allclose(np.diff(e) / np.diff(x), 2.0 * 0.5 * (1 if x[-1] < x[0] else -1))
        # the amplitude drops by 2 c0 = 1 per swing
        assert x[-1] == pytest.approx(-x[0] + math.copysign(1.0, x[0]), abs=1e-12), i


def test_coulomb_phase_diagram_half_circles_match_a_simulation():
    seq = coulomb_turning_points(3.1, 0.4)
    tr = osc.coulomb(0.4).integrate((3.1, 0.0), math.pi * (seq.half_vibrations + 1), rtol=1e-11,
                                    atol=1e-13)
    fig = osc.figures.draw_coulomb_phase(seq, trajectory=tr)
    arcs = fig.axes[0].lines[: seq.half_vibrations]
    for arc, c in zip(arcs, seq.centres, strict=True):
        x, y = arc.get_xdata(), arc.get_ydata()
        r = np.hypot(x - c, y)
        assert np.ptp(r) < 1e-12
        # the simulated slide with this centre passes through the arc's end points
        assert np.min(np.hypot(tr.x - x[-1], tr.v - y[-1])) < 1e-2


def test_coulomb_diagrams_refuse_bad_input():
    with pytest.raises(ValueError, match="seq"):
        osc.figures.draw_coulomb_energy(turbulent_turning_points(-1.0, 1.0))
    with pytest.raises(ValueError, match="swing"):
        osc.figures.draw_coulomb_phase(coulomb_turning_points(0.1, 0.5))


def test_draw_coulomb_marks_the_simulated_rest():
    fig = osc.figures.draw_coulomb(0.5, -3.3)
    _, phase = fig.axes
    assert "3 half vibrations" in fig.get_suptitle()
    # the simulation dots end at the rest position 0.3 = -(-3.3 + 3 * 2 * 0.5)
    dots = next(ln for ln in phase.lines if ln.get_label() == "simulation")
    assert dots.get_xdata()[-1] == pytest.approx(0.3, abs=1e-8)


@pytest.mark.parametrize("call, match", [
    (lambda: osc.figures.draw_coulomb(0.0, -3.0), "c0"),
    (lambda: osc.figures.draw_coulomb(0.5, 0.4), "sticky"),
    (lambda: osc.figures.draw_turbulent(-1.0, -3.0), "alpha"),
    (lambda: osc.figures.draw_turbulent(1.0, 0.0), "x0"),
    (lambda: osc.figures.draw_turbulent(1.0, 3.5, "pendulum"), "x0"),
    (lambda: osc.figures.draw_turbulent(1.0, -3.0, "cubic"), "potential"),
    (lambda: osc.figures.draw_turbulent(1.0, -3.0, n=0), "n"),
])
def test_coulomb_and_turbulent_drawings_refuse_bad_input(call, match):
    with pytest.raises(ValueError, match=match):
        call()


# -- Figs. 5.11, 5.27 -----------------------------------------------------------------------------
def _u_level(x, alpha, sign):
    """U_+-(x) = 2 int_0^x s exp(+-alpha s) ds by quadrature (linear spring, unit mass)."""
    return 2.0 * quad(lambda s: s * math.exp(sign * alpha * s), 0.0, x)[0]


@pytest.mark.parametrize("x0, alpha", [(-3.0, 1.0), (2.0, 0.5), (-8.0, 2.0)])
def test_staircase_corners_are_the_turning_amplitudes(x0, alpha):
    seq = turbulent_turning_points(x0, alpha, n=6)
    x, _ = osc.figures.staircase_points(seq)
    a = np.abs(seq.turning_points)
    np.testing.assert_allclose(x[0::2], a[:-1], atol=1e-14)
    np.testing.assert_allclose(x[1::2], a[1:], atol=1e-14)
    # a horizontal step joins U*_-(a_i) and U*_+(a_{i+1}); check it with the unstarred U by
    # quadrature: U_+(a_{i+1}) = U_-(a_i) (the factor and the constant drop out)
    for ai, an in itertools.pairwise(a):
        assert _u_level(an, alpha, 1.0) == pytest.approx(_u_level(ai, alpha, -1.0), rel=1e-9)
    assert np.all(a[1:] < 1.0 / alpha)


def test_staircase_for_the_pendulum_agrees_with_a_simulation():
    seq = turbulent_turning_points(-2.5, 1.0, n=4, potential="pendulum")
    fig = osc.figures.draw_turning_point_staircase(seq, variable="varphi")
    assert fig.axes[0].get_xlim() == (0.0, pytest.approx(2.7))
    import sympy as sp

    s = osc.turbulent(0.5, 1 - sp.cos(sp.Symbol("x")))
    tr = osc.simulate(s, (-2.5, 0.0), 25.0, events="turning", n_points=None, rtol=1e-11,
                      atol=1e-13)
    np.testing.assert_allclose(tr.event_states["turning"][:4, 0], seq.turning_points[1:],
                               atol=1e-8)


def test_staircase_refuses_sequences_without_closed_forms():
    general = turbulent_turning_points(-1.0, 1.0, n=2, method="quadrature")
    with pytest.raises(ValueError, match="closed forms"):
        osc.figures.staircase_points(general)
    with pytest.raises(ValueError, match="seq"):
        osc.figures.draw_turning_point_staircase(coulomb_turning_points(-3.0, 0.5))
    with pytest.raises(ValueError, match="ylim"):
        osc.figures.draw_turning_point_staircase(turbulent_turning_points(-1.0, 1.0),
                                                 ylim=(1.0, 0.0))
    with pytest.raises(ValueError, match="xmax"):
        osc.figures.draw_turning_point_staircase(turbulent_turning_points(-1.0, 1.0), xmax=0.0)


def test_draw_turbulent_compares_construction_and_simulation():
    fig = osc.figures.draw_turbulent(1.0, -3.0, "linear", n=4)
    _, motion = fig.axes
    sim, marks = motion.lines[:2]
    t, x = np.asarray(sim.get_xdata()), np.asarray(sim.get_ydata())
    for tt, xx in zip(marks.get_xdata(), marks.get_ydata(), strict=True):
        assert np.interp(tt, t, x) == pytest.approx(xx, abs=1e-3)


# -- Fig. 5.26 ------------------------------------------------------------------------------------
def test_braking_energy_path_follows_the_simulated_energy():
    k, f, w = 2.0, 1.0, 1.0
    path = osc.figures.braking_energy_path(-3.0, k=k, f=f, half_width=w, n=50)
    tr = braking_zone(k, f, w).integrate((-3.0, 0.0), 20.0, rtol=1e-11, atol=1e-13)
    energy = 0.5 * tr.v**2 + 0.5 * k * tr.x**2
    edges = np.r_[0.0, tr.events["turning"]]
    for i, (px, pe) in enumerate(path):
        m = (tr.t > edges[i]) & (tr.t < edges[i + 1])
        order = np.argsort(px)
        np.testing.assert_allclose(energy[m], np.interp(tr.x[m], px[order], pe[order]), atol=1e-8)
        for corner in (-w, w):  # the corners of the path are sampled exactly
            if min(px[0], px[-1]) < corner < max(px[0], px[-1]):
                assert corner in px


def test_braking_energy_path_ends_on_the_textbook_energies():
    ends = [float(e[-1]) for _, e in osc.figures.braking_energy_path(-3.0)]
    assert ends == pytest.approx([7.0, 5.0, 3.0, 1.0, 0.0], abs=1e-12)
    seq = braking_zone_turning_points(-3.0)
    fig = osc.figures.draw_braking_energy(-3.0)
    assert len(fig.axes[0].lines) == seq.half_vibrations + 2


def test_braking_functions_refuse_bad_input():
    with pytest.raises(ValueError, match="n"):
        osc.figures.braking_energy_path(-3.0, n=1)
    with pytest.raises(ValueError, match="half_width"):
        osc.figures.draw_braking_energy(-3.0, half_width=0.0)


def test_first_turning_point_bound_for_the_pendulum():
    # independent: the bound phi* solves e^phi (sin phi - cos phi) = e^-pi (alpha = 1)
    phi_star = brentq(lambda p: math.exp(p) * (math.sin(p) - math.cos(p)) - math.exp(-math.pi),
                      0.1, 2.0)
    for s in (-3.1, -2.0, -0.7):
        seq = turbulent_turning_points(s, 1.0, n=1, potential="pendulum")
        assert 0 < seq.turning_points[1] < phi_star
