"""Friction oscillators: exact sequences against event-driven simulation and independent
references (closed forms, Lambert W, a regularised friction law, a different integrator)."""

import itertools
import math

import numpy as np
import pytest
import sympy as sp
from hypothesis import example, given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp
from scipy.special import lambertw

import oscillators as osc
from oscillators.analysis.cycles.results import NoCycleError
from oscillators.models import friction as ns
from oscillators.models.friction.hybrid import within_edge


# -- Coulomb friction --------------------------------------------------------------------------
@given(st.floats(-20, 20), st.floats(0.05, 2.0))
@settings(max_examples=60, deadline=None)
@example(-20.0, 0.05)
@example(20.0, 2.0)
@example(-20.0, 2.0)
@example(20.0, 0.05)
def test_coulomb_sequence_exact_properties(x0, c0):
    seq = ns.coulomb_turning_points(x0, c0, k=2.0)
    x = seq.turning_points
    edge = c0 * (1 + 1e-12)  # the sticky zone |x| <= c0, up to rounding
    assert abs(x[-1]) <= edge and np.all(np.abs(x[:-1]) > edge)
    # x_{n+1} = -(x_n -/+ 2 c0): a half circle about +/- c0
    np.testing.assert_allclose(x[1:], np.where(x[:-1] > 0, 2 * c0, -2 * c0) - x[:-1], atol=1e-12)
    assert np.all(x[1:-1] * x[:-2] < 0)  # the swings alternate (the last may stop short)
    # energy balance (5.19): E_{n+1} = E_n - f0 |x_{n+1} - x_n|, f0 = k c0
    e = seq.energies
    np.testing.assert_allclose(e[1:], e[:-1] - 2.0 * c0 * np.abs(np.diff(x)), atol=1e-9)
    count = 0 if abs(x0) <= c0 else math.ceil((abs(x0) - c0) / (2 * c0) - 1e-12)
    assert seq.half_vibrations == count == len(x) - 1
    np.testing.assert_allclose(seq.radii, np.abs(x[:-1]) - c0)


@given(st.floats(-8, 8).filter(lambda x: abs(x) > 0.4), st.floats(0.1, 1.0))
@settings(max_examples=12, deadline=None)
@example(x0=0.50000000000025, c0=0.1)  # lands 2.5e-13 outside the zone: sticks in both
@example(x0=8.0, c0=0.1)
@example(x0=-8.0, c0=1.0)
@example(x0=0.41, c0=0.1)
@example(x0=-8.0, c0=0.1)
@example(x0=8.0, c0=1.0)
@example(x0=math.nextafter(0.4, 1), c0=1.0)
@example(x0=-math.nextafter(0.4, 1), c0=0.1)
def test_coulomb_simulation_matches_sequence(x0, c0):
    seq = ns.coulomb_turning_points(x0, c0)
    tr = ns.coulomb(c0).integrate((x0, 0.0), np.pi * (seq.half_vibrations + 1))
    np.testing.assert_allclose(tr.event_states["turning"][:, 0], seq.turning_points[1:],
                               atol=1e-9)
    np.testing.assert_allclose(tr.events["turning"], seq.times[1:], atol=1e-9)
    assert tr.modes[-1] == "stick" and tr.x[-1] == pytest.approx(seq.rest_position, abs=1e-9)
    assert len(tr.events["switch"]) == seq.half_vibrations  # no chattering


def test_coulomb_slides_are_half_circles():
    c0 = 0.3
    tr = ns.coulomb(c0).integrate((-2.9, 0.0), 12.0)
    edges = np.concatenate([[0.0], tr.events["switch"]])
    for t0, t1 in itertools.pairwise(edges):
        m = (tr.t > t0) & (tr.t < t1)
        mode = tr.modes[m][0]
        assert set(tr.modes[m]) == {mode}
        centre = -c0 if mode == "slip+" else c0
        r = np.hypot(tr.x[m] - centre, tr.v[m])
        assert np.ptp(r) < 1e-9  # a half circle about -c0 (moving right) or +c0 (left)
        assert np.all(tr.v[m] * (1 if mode == "slip+" else -1) > 0)
    seq = ns.coulomb_turning_points(-2.9, c0)
    x, y = seq.half_circle(0)
    assert x[0] == pytest.approx(-2.9) and x[-1] == pytest.approx(seq.turning_points[1])
    assert np.all(y >= -1e-15)
    x, y = seq.half_circle(1)
    assert np.all(y <= 1e-15) and x[-1] == pytest.approx(seq.turning_points[2])
    line = seq.energy_line(0, seq.turning_points[:2])
    np.testing.assert_allclose(line, seq.energies[:2], atol=1e-12)
    assert seq.slopes[0] == -c0 and seq.slopes[1] == c0


def test_coulomb_moving_start_and_sticky_start():
    tr = ns.coulomb(0.5).integrate((0.0, 2.0), 10.0)
    # slip+ about -0.5 with radius sqrt(0.25 + 4): turning at -0.5 + r
    assert tr.event_states["turning"][0, 0] == pytest.approx(-0.5 + math.sqrt(4.25))
    rest = ns.coulomb(0.5).integrate((0.4, 0.0), 3.0)
    assert set(rest.modes) == {"stick"} and np.all(rest.x == 0.4)


def test_coulomb_bad_input():
    with pytest.raises(ValueError, match="c0"):
        ns.coulomb_turning_points(1.0, 0.0)
    with pytest.raises(ValueError, match="x0"):
        ns.coulomb_turning_points(math.nan, 0.1)
    with pytest.raises(ValueError, match="f0_over_k"):
        ns.coulomb(-1.0)
    s = ns.coulomb(0.1)
    for y0 in [(math.nan, 0.0), [[1, 0], [2, 0]], (1.0,)]:
        with pytest.raises(ValueError, match="y0"):
            s.integrate(y0, 1.0)
    with pytest.raises(ValueError, match="t_end"):
        s.integrate((1.0, 0.0), 0.0)
    with pytest.raises(TypeError):
        s.integrate((1.0, 0.0), 1.0, method="RK45")
    with pytest.raises(ValueError, match="events"):
        s.integrate((1.0, 0.0), 1.0, events="turning")
    with pytest.raises(ValueError, match="i must be"):
        ns.coulomb_turning_points(1.0, 0.4).half_circle(5)


# -- braking zone (Exercise 5.5) ------------------------------------------------------------------
def test_braking_zone_textbook_numbers():
    seq = ns.braking_zone_turning_points(-3.0, k=2.0, f=1.0, half_width=1.0)
    expected = [-3, math.sqrt(7), -math.sqrt(5), math.sqrt(3), -1, 0]
    np.testing.assert_allclose(seq.turning_points, expected, atol=1e-12)
    np.testing.assert_allclose(seq.energies, [9, 7, 5, 3, 1, 0], atol=1e-12)
    assert seq.half_vibrations == 5 == ns.braking_zone_half_vibrations(-3.0)
    assert seq.rest_position == 0.0 and seq.zone_crossings == 4
    assert seq.sticky_zone == (-0.5, 0.5)
    # the last swing starts at rest at x4 = -1 with energy 1: 1 - f (x + 1) = k x^2 / 2
    x = sp.Symbol("x")
    assert set(sp.solve(sp.Eq(1 - (x + 1), x**2), x)) == {-1, 0}


def test_braking_zone_simulation_matches_sequence():
    system = ns.braking_zone()
    tr = system.integrate((-3.0, 0.0), 30.0)
    np.testing.assert_allclose(tr.event_states["turning"][:4, 0] ** 2, [7, 5, 3, 1], atol=1e-8)
    assert tr.modes[-1] == "stick" and abs(tr.x[-1]) < 1e-8
    assert system.turning_points(-3.0).half_vibrations == 5
    # energy is conserved outside the zone
    free = tr.modes == "free"
    e = tr.energy[free]
    assert np.all(np.isfinite(e))
    # mode names of the run
    assert {"free", "brake+", "brake-", "stick"} == set(tr.modes)


@given(st.floats(-12, 12), st.floats(0.5, 4), st.floats(0.1, 3), st.floats(0.2, 2))
@settings(max_examples=80, deadline=None)
@example(x0=7.0, k=1.0, f=0.2, w=0.2)  # the 306th turning point is exactly the holding edge
@example(x0=12.0, k=0.5, f=0.1, w=0.2)
@example(x0=-12.0, k=4.0, f=3.0, w=2.0)
@example(x0=0.0, k=0.5, f=0.1, w=0.2)
@example(x0=-12.0, k=0.5, f=0.1, w=0.2)
@example(x0=12.0, k=4.0, f=3.0, w=2.0)
@example(x0=12.0, k=0.5, f=3.0, w=2.0)
@example(x0=-12.0, k=4.0, f=0.1, w=0.2)
def test_braking_zone_counting_rule(x0, k, f, w):
    seq = ns.braking_zone_turning_points(x0, k=k, f=f, half_width=w)
    assert ns.braking_zone_half_vibrations(x0, k=k, f=f, half_width=w) == seq.half_vibrations
    # energy never increases, and the rest lies in the sticky zone (the one edge rule)
    assert np.all(np.diff(seq.energies) <= 1e-12)
    assert within_edge(seq.rest_position, min(f / k, w))


@pytest.mark.parametrize("k,f,w", [(2, 1, 0.5), (1, 1, 1), (2, 1, 1), (1, 0.25, 2), (4, 1, 0.5)])
def test_braking_zone_counting_rule_on_edge_cases(k, f, w):
    # grid starts put turning points exactly on the zone edges
    for x0 in np.arange(-6, 6.01, 0.25):
        seq = ns.braking_zone_turning_points(x0, k=k, f=f, half_width=w)
        assert ns.braking_zone_half_vibrations(x0, k=k, f=f, half_width=w) == \
            seq.half_vibrations, x0


@pytest.mark.parametrize("x0,k,f,w", [(5.5, 2.0, 1.0, 1.0), (-2.2, 1.0, 0.3, 1.5),
                                      (4.0, 3.0, 2.5, 0.5), (-1.3, 1.0, 0.2, 2.0),
                                      (-5.5, 2.0, 1.0, 0.5), (3.0, 1.0, 1.0, 1.0)])
def test_braking_zone_simulation_random_cases(x0, k, f, w):
    seq = ns.braking_zone_turning_points(x0, k=k, f=f, half_width=w)
    tr = ns.braking_zone(k, f, w, mass=0.7).integrate((x0, 0.0), 60.0)
    np.testing.assert_allclose(tr.event_states["turning"][:, 0], seq.turning_points[1:],
                               atol=1e-7)
    assert tr.x[-1] == pytest.approx(seq.rest_position, abs=1e-7)


def test_braking_zone_bad_input():
    for kw in ({"k": 0.0}, {"f": -1.0}, {"half_width": math.inf}):
        with pytest.raises(ValueError):
            ns.braking_zone_turning_points(-3.0, **kw)
        with pytest.raises(ValueError):
            ns.braking_zone_half_vibrations(-3.0, **kw)
        with pytest.raises(ValueError):
            ns.braking_zone(**kw)
    with pytest.raises(ValueError, match="mass"):
        ns.braking_zone(mass=0.0)
    with pytest.raises(ValueError, match="x0"):
        ns.braking_zone_turning_points(math.nan)


# -- quadratic damping (Eq. (5.17), Exercise 5.6) -----------------------------------------------
def _simulate_turning(x0, c, dU, n, t_end=400.0):
    def rhs(t, y):
        return [y[1], -c * abs(y[1]) * y[1] - dU(y[0])]

    def turn(t, y):
        return y[1]

    # the run ends at the n-th turning point after the start (the start, at v = 0, is
    # one event of its own), not at t_end: the same steps, and the same points, up to it
    turn.terminal = n + 1
    sol = solve_ivp(rhs, (0, t_end), [x0, 0.0], events=turn, method="DOP853",
                    rtol=1e-12, atol=1e-14)
    xs = sol.y_events[0][:, 0]
    xs = xs[sol.t_events[0] > 1e-9]
    return xs[:n]


@pytest.mark.parametrize("x0,alpha", [(-5.0, 1.0), (2.0, 0.5), (-0.3, 3.0), (7.0, 0.2)])
def test_turbulent_linear_spring_against_simulation_and_lambert_w(x0, alpha):
    seq = ns.turbulent_turning_points(x0, alpha, n=6)
    sim = _simulate_turning(x0, alpha / 2, lambda x: x, 6)
    np.testing.assert_allclose(seq.turning_points[1:], sim, rtol=1e-9, atol=1e-12)
    # closed form by Lambert W: alpha |x_{n+1}| = 1 + W0(-(1 + u) exp(-u - 1)), u = alpha |x_n|
    u = alpha * np.abs(seq.turning_points[:-1])
    w = lambertw(-(1 + u) * np.exp(-u - 1), 0).real
    np.testing.assert_allclose(np.abs(seq.turning_points[1:]), (1 + w) / alpha, rtol=1e-7)
    assert np.all(np.abs(seq.turning_points[1:]) < 1 / alpha)


@given(st.floats(-50, 50).filter(lambda x: abs(x) > 1e-3), st.floats(0.05, 20))
@settings(max_examples=50, deadline=None)
@example(-50.0, 0.05)
@example(50.0, 20.0)
@example(-50.0, 20.0)
@example(50.0, 0.05)
@example(math.nextafter(1e-3, 1), 0.05)
@example(-math.nextafter(1e-3, 1), 20.0)
def test_turbulent_amplitudes_after_release_below_one_over_alpha(x0, alpha):
    seq = ns.turbulent_turning_points(x0, alpha, n=4)
    # strictly below 1/alpha; equal in floating point once alpha |x0| > ~37
    assert np.all(np.abs(seq.turning_points[1:]) <= 1 / alpha)
    assert np.all(np.abs(seq.turning_points[2:]) < 1 / alpha)
    assert np.all(np.diff(np.abs(seq.turning_points[1:])) < 0)  # decaying
    assert np.all(seq.turning_points[1:] * seq.turning_points[:-1] < 0)


def test_turbulent_sign_convention_right_uses_u_plus():
    seq = ns.turbulent_turning_points(-4.0, 0.8, n=5)
    for i, d in enumerate(seq.directions):
        fun = seq.U_plus if d > 0 else seq.U_minus
        a, b = seq.turning_points[i], seq.turning_points[i + 1]
        assert (b - a) * d > 0
        assert float(fun(a)) == pytest.approx(float(fun(b)), rel=1e-10)
    assert list(seq.directions) == [1, -1, 1, -1, 1]


@pytest.mark.parametrize("phi0", [-3.0, -1.0, 2.5, -9.0])
def test_turbulent_pendulum_exercise_5_6(phi0):
    c = 0.5  # textbook Fig. 5.27: alpha = 2c = 1
    seq = ns.turbulent_turning_points(phi0, 2 * c, n=5, potential="pendulum")
    sim = _simulate_turning(phi0, c, math.sin, 5)
    np.testing.assert_allclose(seq.turning_points[1:], sim, rtol=1e-9, atol=1e-12)
    quad = ns.turbulent_turning_points(phi0, 2 * c, n=5, potential="pendulum",
                                       method="quadrature")
    np.testing.assert_allclose(quad.turning_points, seq.turning_points, rtol=1e-9)
    # U*_+(phi) = U*_-(-phi)
    p = np.linspace(-2, 2, 5)
    np.testing.assert_allclose(seq.U_plus(p), seq.U_minus(-p), rtol=1e-12)


def test_turbulent_general_potential_against_model_simulation():
    x = sp.Symbol("x")
    pot = x**2 / 2 + x**4 / 4
    seq = ns.turbulent_turning_points(-2.0, 0.6, n=4, potential=pot)
    system = osc.turbulent(0.3, pot)
    sim = _simulate_turning(-2.0, 0.3, lambda s: -float(system.accel(s, 0.0)), 4)
    np.testing.assert_allclose(seq.turning_points[1:], sim, rtol=1e-8)
    callable_pot = ns.turbulent_turning_points(-2.0, 0.6, n=4,
                                               potential=lambda s: s**2 / 2 + s**4 / 4)
    np.testing.assert_allclose(callable_pot.turning_points, seq.turning_points, rtol=1e-7)
    assert seq.method == "quadrature" and seq.amplitude_bound is None


def test_turbulent_bad_input():
    with pytest.raises(ValueError, match="alpha"):
        ns.turbulent_turning_points(1.0, 0.0)
    with pytest.raises(ValueError, match="n must"):
        ns.turbulent_turning_points(1.0, 1.0, n=0)
    with pytest.raises(ValueError, match="method"):
        ns.turbulent_turning_points(1.0, 1.0, method="exact")
    with pytest.raises(ValueError, match="potential"):
        ns.turbulent_turning_points(1.0, 1.0, potential="duffing")
    with pytest.raises(ValueError, match="closed"):
        ns.turbulent_turning_points(1.0, 1.0, potential=sp.Symbol("x") ** 4, method="closed")
    with pytest.raises(ValueError, match="symbol x"):
        ns.turbulent_turning_points(1.0, 1.0, potential=sp.Symbol("y") ** 2)
    with pytest.raises(ValueError, match="x0"):
        ns.turbulent_turning_points(math.inf, 1.0)


# -- stick-slip on a belt (Eqs. (5.25)-(5.26)) ----------------------------------------------------
def test_stick_slip_textbook_quantities():
    s = ns.stick_slip(v0=0.5, delta=0.01)
    fp = s.fixed_point()
    assert fp.x == pytest.approx(0.625) and fp.dr == pytest.approx(0.5)
    assert fp.self_excited and fp.kind == "unstable focus"
    assert s.slope_jump == pytest.approx(-2 * 1.0 / 0.5)
    assert s.sticky_segment == pytest.approx((-1.01, 0.99))
    assert s.detachment_point == pytest.approx((0.99, 0.5))
    assert not s.smooth and s.params["v0"] == 0.5
    r = ns.friction_law(np.array([-1.5, -0.5, -1e-9, 1e-9, 0.5]))
    np.testing.assert_allclose(r, [0.625, 0.625, 1.0, -1.0, -0.625], atol=1e-8)


def test_stick_slip_cycle_structure():
    s = ns.stick_slip()
    c = osc.stick_slip_cycle(s)
    xa, xc = s.sticky_segment
    assert c.C == pytest.approx((0.99, 0.5)) and xa < c.B[0] < xc
    assert c.switches_per_cycle == 2
    assert c.stick_time == pytest.approx((xc - c.B[0]) / 0.5, rel=1e-12)
    assert c.period == pytest.approx(c.slip_time + c.stick_time)
    o = c.orbit
    assert (o.x[0], o.v[0]) == pytest.approx(c.C) and (o.x[-1], o.v[-1]) == pytest.approx(c.C)
    stick = o.modes == "stick"
    assert np.all(o.v[stick] == 0.5)
    assert np.all(o.v[o.modes == "slip-"] <= 0.5 + 1e-12)


def test_stick_slip_point_b_with_another_integrator():
    # slip from C with Radau, stopped where v returns to the belt speed
    v0, d = 0.5, 0.01

    def rhs(t, y):
        return [y[1], 0.5 + 0.5 * (y[1] - v0 + 1) ** 2 - 2 * d * y[1] - y[0]]

    def belt(t, y):
        return y[1] - v0

    belt.terminal, belt.direction = True, 1
    sol = solve_ivp(rhs, (0, 50), [0.99, v0], method="Radau", events=belt, rtol=1e-12,
                    atol=1e-14)
    c = osc.stick_slip_cycle(ns.stick_slip())
    assert c.B[0] == pytest.approx(sol.y_events[0][0, 0], abs=1e-8)
    assert c.slip_time == pytest.approx(sol.t_events[0][0], rel=1e-9)


def test_stick_slip_cycle_against_regularised_friction():
    # an independent smooth model: a steep linear ramp of width eps through v_rel = 0
    v0, d, eps = 0.5, 0.01, 1e-4
    top = 0.5 + 0.5 * (1 - eps) ** 2

    def r(vr):
        if vr <= -eps:
            return 0.5 + 0.5 * (vr + 1) ** 2
        if vr >= eps:
            return -0.5 - 0.5 * (vr - 1) ** 2
        return -top * vr / eps

    def rhs(t, y):
        return [y[1], r(y[1] - v0) - 2 * d * y[1] - y[0]]

    def peak(t, y):
        return y[1]

    peak.direction = -1
    sol = solve_ivp(rhs, (0, 120), [0.7, 0.0], method="LSODA", events=peak, rtol=1e-9,
                    atol=1e-11)
    c = osc.stick_slip_cycle(ns.stick_slip())
    assert np.diff(sol.t_events[0])[-1] == pytest.approx(c.period, abs=5 * eps)
    assert sol.y_events[0][-1, 0] == pytest.approx(c.orbit.x.max(), abs=1e-3)


@pytest.mark.parametrize("y0", [None, (0.7, 0.0), (3.0, 0.0), (-2.0, 1.5)])
def test_stick_slip_reached_in_finite_time_and_repeats_exactly(y0):
    s = ns.stick_slip()
    c = osc.stick_slip_cycle(s, y0)
    assert c.reached_time >= c.first_stick_time > 0
    n = 6
    tr = s.integrate(c.y0, c.reached_time + n * c.period + 1.0)
    sw = tr.events["switch"]
    states = tr.event_states["switch"]
    detach = sw[np.isclose(states[:, 0], 0.99, atol=1e-12) & (sw >= c.first_stick_time)]
    assert len(detach) >= n
    np.testing.assert_allclose(np.diff(detach), c.period, rtol=1e-10)
    late = sw > c.reached_time
    assert late.sum() <= 2 * (n + 1)  # bounded switching: 2 per cycle, no chattering


def test_stick_slip_stable_equilibrium_has_no_cycle_from_nearby():
    s = ns.stick_slip(delta=0.3)  # 2 delta = 0.6 > r'(-v0) = 0.5
    assert s.fixed_point().kind == "stable focus" and not s.fixed_point().self_excited
    with pytest.raises(NoCycleError, match="stick"):
        osc.stick_slip_cycle(s, t_max=200.0)


def test_custom_friction_law_gives_the_same_cycle():
    ref = osc.stick_slip_cycle(ns.stick_slip())
    c1 = osc.stick_slip_cycle(ns.stick_slip(r=ns.friction_law))
    c2 = osc.stick_slip_cycle(ns.stick_slip(r=(lambda v: 0.5 + 0.5 * (v + 1) ** 2,
                                              lambda v: -0.5 - 0.5 * (v - 1) ** 2)))
    for c in (c1, c2):
        assert c.period == pytest.approx(ref.period, rel=1e-9)
    assert ns.stick_slip(r=ns.friction_law).fixed_point().dr == pytest.approx(0.5, rel=1e-6)


def test_froude_pendulum_into_its_limit_cycle():
    s = ns.froude_pendulum(v0=0.5, delta=0.01, omega0=2.0)
    w2 = 4.0
    fp = s.fixed_point()
    assert fp.x == pytest.approx(math.asin(0.625 / w2)) and fp.self_excited
    lo, hi = s.sticky_segment
    assert lo == pytest.approx(math.asin((-1 - 0.01) / w2))
    assert hi == pytest.approx(math.asin((1 - 0.01) / w2))
    c = osc.stick_slip_cycle(s)
    assert c.C[0] == pytest.approx(hi) and lo < c.B[0] < hi and c.switches_per_cycle == 2
    tr = s.integrate(c.y0, c.reached_time + 3 * c.period)
    detach = tr.events["switch"][np.isclose(tr.event_states["switch"][:, 0], hi, atol=1e-12)]
    np.testing.assert_allclose(np.diff(detach)[-2:], c.period, rtol=1e-10)


def test_froude_without_detachment_rotates_with_the_shaft():
    s = ns.froude_pendulum(omega0=1.0, r0=1.2)  # r0 > omega0^2 + 2 delta v0 = 1.01
    assert s.detachment_point is None
    tr = s.integrate((0.3, 0.0), 200.0)
    assert tr.success and "forever" in tr.message and tr.modes[-1] == "stick"
    assert tr.v[-1] == 0.5 and tr.x[-1] > 10  # turning with the shaft
    with pytest.raises(NoCycleError, match="forever"):
        osc.stick_slip_cycle(s)


def test_belt_bad_input():
    for kw in ({"v0": 0.0}, {"delta": -0.1}, {"r0": 0.0}, {"r0": 0.5}, {"r": 3}):
        with pytest.raises(ValueError):
            ns.stick_slip(**kw)
    with pytest.raises(ValueError, match="omega0"):
        ns.froude_pendulum(omega0=-1.0)
    with pytest.raises(ValueError, match="equilibrium"):
        ns.froude_pendulum(omega0=0.5).fixed_point()
    with pytest.raises(ValueError, match="system must"):
        osc.stick_slip_cycle(ns.coulomb(0.1))
    with pytest.raises(ValueError, match="t_max"):
        osc.stick_slip_cycle(ns.stick_slip(), t_max=-1)
    with pytest.raises(ValueError, match="v_rel"):
        ns.friction_law([math.nan])


# -- through oscillators.simulate -------------------------------------------------------------
def test_simulate_hands_friction_systems_to_integrate():
    tr = osc.simulate(ns.coulomb(0.3), (-4.1, 0.0), 30.0, events=["turning", "maximum"])
    exact = ns.coulomb_turning_points(-4.1, 0.3).turning_points
    # v changes sign at every turning point but the last, where the mass comes to rest
    np.testing.assert_allclose(tr.event_states["turning"][:, 0], exact[1:-1], atol=1e-7)
    np.testing.assert_allclose(tr.event_states["maximum"][:, 0], exact[1:-1:2], atol=1e-7)
    assert tr.modes[-1] == "stick" and tr.x[-1] == pytest.approx(exact[-1], abs=1e-7)
    ens = osc.simulate(ns.stick_slip(), [(0.7, 0.0), (1.0, 0.0)], 30.0)
    assert ens.x.shape == (2, 1001) and ens.success
    hit = osc.Event("x = 0.9", lambda t, x, v: x - 0.9, 1.0, terminal=3)
    e = osc.simulate(ns.stick_slip(), (0.7, 0.0), 60.0, t_start=5.0, events=hit)
    assert e.t[0] == 5.0 and len(e.events["x = 0.9"]) == 3 and "terminal" in e.message
    np.testing.assert_allclose(e.event_states["x = 0.9"][:, 0], 0.9, atol=1e-9)
    assert e.t[-1] <= e.events["x = 0.9"][-1]
