"""Energy per turn, trapping regions, stick intervals and sticky sets (oscillators.self_excited).

References are independent of the package: the exact solution of the linear damped
oscillator, the small-mu energy estimate of textbook Eq. (5.23), and brute-force scans of
the sticking inequality.
"""

import itertools
import math

import numpy as np
import pytest

import oscillators as osc


# -- energy_per_turn -----------------------------------------------------------------------
@pytest.mark.parametrize("delta", [0.05, 0.3])
def test_energy_per_turn_matches_the_exact_damped_oscillator(delta):
    # x = a0 exp(-delta t) (cos nu t + delta/nu sin nu t): next right turning point at 2 pi/nu
    nu = math.sqrt(1 - delta**2)
    a0 = 1.7
    turn = osc.energy_per_turn(osc.linear_damped(delta), a0)
    a1 = a0 * math.exp(-2 * math.pi * delta / nu)
    assert turn.a1 == pytest.approx(a1, rel=1e-9)
    assert turn.time == pytest.approx(2 * math.pi / nu, rel=1e-9)
    assert turn.delta_E == pytest.approx(0.5 * (a1**2 - a0**2), rel=1e-8)
    assert turn.work == pytest.approx(turn.delta_E, rel=1e-8)  # the two sides of (5.23)
    assert not turn.gains
    assert turn.t[0] == 0 and turn.t[-1] == pytest.approx(turn.time)
    assert (turn.x[0], turn.v[0]) == pytest.approx((a0, 0.0))
    assert (turn.x[-1], turn.v[-1]) == pytest.approx((a1, 0.0), abs=1e-9)


@pytest.mark.parametrize("a0", [0.5, 1.0, 3.0])
def test_van_der_pol_energy_change_tends_to_the_small_mu_estimate(a0):
    mu = 1e-3
    estimate = -mu * math.pi / 4 * a0**2 * (a0**2 - 4)
    turn = osc.energy_per_turn(osc.van_der_pol(mu), a0)
    assert turn.delta_E == pytest.approx(estimate, rel=0.02)
    assert turn.gains == (a0 < 2)


def test_energy_per_turn_refuses_bad_input():
    vdp = osc.van_der_pol(0.1)
    with pytest.raises(ValueError, match="a0"):
        osc.energy_per_turn(vdp, -1.0)
    with pytest.raises(ValueError, match="a0"):
        osc.energy_per_turn(vdp, float("nan"))
    with pytest.raises(ValueError, match="smooth"):
        osc.energy_per_turn(osc.stick_slip(), 1.0)
    with pytest.raises(ValueError, match="system"):
        osc.energy_per_turn("van der Pol", 1.0)
    with pytest.raises(ValueError, match="max_time"):
        osc.energy_per_turn(vdp, 1.0, max_time=0.0)
    with pytest.raises(ValueError, match="does not"):  # overdamped: never crosses x = 0
        osc.energy_per_turn(osc.linear_damped(2.0), 1.0)
    with pytest.raises(ValueError, match="does not"):
        osc.energy_per_turn(vdp, 1.0, max_time=2.0)


# -- trapping_region -------------------------------------------------------------------------
def test_trapping_region_of_van_der_pol_contains_the_cycle_and_its_neighbours():
    vdp = osc.van_der_pol(0.3)
    region = osc.trapping_region(vdp, 0.5, 3.0)
    assert region.traps
    lc = osc.limit_cycle(vdp)
    assert region.contains(lc.orbit.x, lc.orbit.v).all()
    assert not region.contains(0.0, 0.0)
    assert not region.contains(4.0, 0.0)
    # a phase curve started inside never leaves
    tr = osc.simulate(vdp, (1.5, 0.0), 30.0, n_points=1501)
    assert region.contains(tr.x, tr.v).all()
    x, v = region.boundary("outer")
    assert (x[0], v[0]) == (x[-1], v[-1]) == (3.0, 0.0)


def test_a_ring_outside_the_cycle_does_not_trap():
    region = osc.trapping_region(osc.van_der_pol(0.3), 2.5, 3.0)
    assert not region.inner.gains
    assert not region.traps


def test_trapping_region_refuses_bad_input():
    region = osc.trapping_region(osc.van_der_pol(0.3), 0.5, 3.0)
    with pytest.raises(ValueError, match="which"):
        region.boundary("middle")
    with pytest.raises(ValueError, match="outer"):
        osc.trapping_region(osc.van_der_pol(0.3), 3.0, 0.5)
    with pytest.raises(ValueError, match="inner"):
        osc.trapping_region(osc.van_der_pol(0.3), float("inf"), 3.0)


# -- stick_intervals -------------------------------------------------------------------------
def test_stick_intervals_on_the_stick_slip_cycle():
    cyc = osc.stick_slip_cycle(osc.stick_slip())
    (start, end), = osc.analysis.stick_intervals(cyc.orbit)
    assert end == pytest.approx(cyc.period, rel=1e-12)
    # while stuck the mass rides with the belt from B to C
    assert end - start == pytest.approx((cyc.C[0] - cyc.B[0]) / 0.5, rel=1e-12)


def test_stick_intervals_of_a_transient_that_sticks_several_times():
    belt = osc.stick_slip()
    tr = belt.integrate((0.7, 0.0), 40.0)
    intervals = osc.analysis.stick_intervals(tr)
    assert len(intervals) >= 3
    for a, b in intervals:
        inside = (tr.t > a) & (tr.t < b)
        assert np.all(tr.v[inside] == 0.5)
    assert all(b1 < a2 for (_, b1), (a2, _) in itertools.pairwise(intervals))


def test_stick_intervals_refuses_smooth_trajectories():
    tr = osc.simulate(osc.van_der_pol(1.0), (1.0, 0.0), 5.0)
    with pytest.raises(ValueError, match="modes"):
        osc.analysis.stick_intervals(tr)
    with pytest.raises(ValueError, match="Trajectory"):
        osc.analysis.stick_intervals([1, 2, 3])


# -- sticky_set ----------------------------------------------------------------------------
def _scan(system):
    """Brute force: where |g(phi) + 2 delta v0| <= r0 on a fine grid of [-pi, pi)."""
    phi = np.linspace(-np.pi, np.pi, 200001)[:-1]
    g = system.omega0**2 * np.sin(phi)
    return phi, np.abs(g + 2 * system.delta * system.v0) <= system.r0


def _member(phi, arcs):
    out = np.zeros(phi.shape, bool)
    for a, b in arcs:
        out |= (np.mod(phi - a, 2 * np.pi) <= b - a)
    return out


@pytest.mark.parametrize("kwargs, n_arcs", [
    ({}, 2),                                              # textbook-like: two arcs
    ({"omega0": 1.0, "delta": 0.1, "v0": 1.0}, 1),        # lower bound below -1: one arc
    ({"omega0": 0.9}, 1),                                 # r0 > omega0^2 + 2 delta v0
    ({"omega0": 1.2, "delta": 0.3, "v0": 0.4}, 2),
])
def test_sticky_set_of_the_pendulum_matches_a_scan(kwargs, n_arcs):
    system = osc.froude_pendulum(**kwargs)
    arcs = osc.analysis.sticky_set(system)
    assert len(arcs) == n_arcs
    for a, b in arcs:
        assert -np.pi <= a < np.pi and b > a
    phi, sticky = _scan(system)
    member = _member(phi, arcs)
    mismatch = phi[member != sticky]
    # only grid points next to an end may differ
    ends = np.array([e for arc in arcs for e in arc])
    if mismatch.size:
        dist = np.min(np.abs(np.mod(mismatch[:, None] - ends[None, :] + np.pi, 2 * np.pi) - np.pi),
                      axis=1)
        assert dist.max() < 1e-4


def test_sticky_set_of_the_belt_is_the_textbook_segment():
    assert osc.analysis.sticky_set(osc.stick_slip()) == [pytest.approx((-1.01, 0.99))]


def test_the_integrator_sticks_on_the_second_arc():
    froude = osc.froude_pendulum()
    (_, b1), (a2, b2) = osc.analysis.sticky_set(froude)
    assert froude.integrate((0.5 * (a2 + b2), 0.5), 0.1).modes[0] == "stick"
    assert froude.integrate((0.5 * (b1 + a2), 0.5), 0.1).modes[0] != "stick"


def test_sticky_set_refuses_smooth_systems():
    with pytest.raises(ValueError, match="stick_slip"):
        osc.analysis.sticky_set(osc.van_der_pol(1.0))
