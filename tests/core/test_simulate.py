"""simulate: exactness on known solutions, stacked ensembles, events, stiffness, errors."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp

import oscillators as osc
from oscillators.core.system import Trajectory


def test_harmonic_matches_cos_sin() -> None:
    tr = osc.simulate(osc.harmonic(), (1.0, 0.5), 20.0)
    assert tr.success and tr.method == "DOP853"
    np.testing.assert_allclose(tr.x, np.cos(tr.t) + 0.5 * np.sin(tr.t), atol=1e-8)
    np.testing.assert_allclose(tr.v, -np.sin(tr.t) + 0.5 * np.cos(tr.t), atol=1e-8)
    t, x, v = tr
    assert t.shape == x.shape == v.shape == (1001,)


def test_ensemble_equals_single_runs() -> None:
    s = osc.duffing(0.4)
    starts = np.array([[1.0, 0.0], [0.0, 2.0], [-1.5, 0.3], [0.2, -0.1]])
    t = np.linspace(0, 15, 301)
    ens = osc.simulate(s, starts, 15.0, t_eval=t)
    assert ens.x.shape == ens.v.shape == (4, 301)
    for i, y0 in enumerate(starts):
        ref = solve_ivp(s.rhs, (0, 15), y0, t_eval=t, rtol=1e-11, atol=1e-12, method="DOP853")
        np.testing.assert_allclose(ens.x[i], ref.y[0], atol=1e-7)
        np.testing.assert_allclose(ens.v[i], ref.y[1], atol=1e-7)


def test_ensemble_of_one_keeps_ensemble_shape() -> None:
    tr = osc.simulate(osc.harmonic(), [(1.0, 0.0)], 1.0, n_points=11)
    assert tr.x.shape == (1, 11)


#: Energy drift allowed per unit of the relative tolerance over t_end = 30 (about five
#: periods). DOP853 controls the local error per step, so the global error grows with the
#: number of steps: measured on a 20 x 25 grid of the strategy below, the drift stays below
#: 28 rtol at rtol = 1e-9 and 42 rtol at 1e-10. The budget is 100 rtol.
DRIFT_BUDGET = 100.0


@settings(max_examples=20, deadline=None)
@given(a=st.floats(0.1, 2.0), eps=st.floats(-0.2, 1.0))
@example(a=2.0, eps=0.015625)  # drifted 1.6e-8 (the old claim was 1e-8)
@example(a=2.0, eps=1.0)
@example(a=2.0, eps=-0.2)
@example(a=0.1, eps=-0.2)
@example(a=0.1, eps=1.0)
def test_energy_conserved_along_trajectories(a: float, eps: float) -> None:
    s = osc.duffing(eps)
    rtol = 1e-9
    tr = osc.simulate(s, (a, 0.0), 30.0, n_points=200, rtol=rtol)
    e = tr.energy
    assert tr.success
    assert np.max(np.abs(e - e[0])) < DRIFT_BUDGET * rtol * max(1.0, e[0])


@settings(max_examples=15, deadline=None)
@given(a=st.floats(0.2, 2.5), v0=st.floats(-1.0, 1.0))
@example(a=0.2, v0=-1.0)
@example(a=2.5, v0=1.0)
@example(a=0.2, v0=1.0)
@example(a=2.5, v0=-1.0)
def test_odd_system_symmetry(a: float, v0: float) -> None:
    s = osc.van_der_pol(0.5)
    ens = osc.simulate(s, [(a, v0), (-a, -v0)], 10.0, n_points=101)
    np.testing.assert_allclose(ens.x[0], -ens.x[1], atol=1e-7)
    np.testing.assert_allclose(ens.v[0], -ens.v[1], atol=1e-7)


def test_turning_and_section_events() -> None:
    tr = osc.simulate(osc.harmonic(), (1.0, 0.0), 10.0, events=["turning", "section", "maximum"])
    np.testing.assert_allclose(tr.events["turning"], [np.pi, 2 * np.pi, 3 * np.pi], atol=1e-8)
    np.testing.assert_allclose(tr.events["section"], [1.5 * np.pi], atol=1e-8)
    np.testing.assert_allclose(tr.events["maximum"], [2 * np.pi], atol=1e-8)
    states = tr.event_states["turning"]
    assert states.shape == (3, 2)
    np.testing.assert_allclose(states[:, 0], [-1, 1, -1], atol=1e-8)
    np.testing.assert_allclose(states[:, 1], 0.0, atol=1e-8)


def test_named_section_and_custom_events() -> None:
    def hit_half(t, x, v):
        return x - 0.5

    hit_half.terminal = True
    tr = osc.simulate(osc.harmonic(), (1.0, 0.0), 10.0, events=[osc.section(0.0, -1), hit_half])
    assert tr.events["hit_half"][0] == pytest.approx(np.arccos(0.5), abs=1e-8)
    assert tr.t[-1] <= np.arccos(0.5) < 1.1  # stopped by the terminal event
    assert len(tr.events["section x=0"]) == 0
    zero = osc.simulate(osc.harmonic(), (1.0, 0.0), 10.0, events=osc.section(0.0, -1))
    np.testing.assert_allclose(zero.events["section x=0"], [np.pi / 2, 2.5 * np.pi], atol=1e-8)


def test_ensemble_events_per_trajectory() -> None:
    ens = osc.simulate(osc.harmonic(), [(1.0, 0.0), (2.0, 0.0)], 7.0, events="maximum")
    assert len(ens.events["maximum"]) == 2
    for k, amp in enumerate([1.0, 2.0]):
        assert ens.events["maximum"][k] == pytest.approx([2 * np.pi], abs=1e-8)
        assert ens.event_states["maximum"][k][0, 0] == pytest.approx(amp, abs=1e-8)


def test_stiff_van_der_pol_without_choosing_a_method() -> None:
    s = osc.van_der_pol(100.0)
    tr = osc.simulate(s, (2.0, 0.0), 400.0, events="maximum", rtol=1e-6, atol=1e-8)
    assert tr.success and tr.method == "Radau"
    assert np.max(np.abs(tr.x)) == pytest.approx(2.0, abs=0.02)
    # relaxation period mu (3 - 2 ln 2) (textbook Sec. 5.4) plus its known O(mu^-1/3) correction
    period = np.diff(tr.events["maximum"]).mean()
    assert period == pytest.approx(100 * (3 - 2 * np.log(2)) + 7.0143 * 100 ** (-1 / 3), rel=0.01)


def test_stiff_ensemble_uses_block_jacobian_and_matches_singles() -> None:
    s = osc.van_der_pol(30.0)
    starts = np.array([[2.0, 0.0], [0.5, 1.0]])
    t = np.linspace(0, 40, 41)
    ens = osc.simulate(s, starts, 40.0, t_eval=t, rtol=1e-7, atol=1e-9)
    assert ens.method == "Radau" and ens.success
    for i, y0 in enumerate(starts):
        one = osc.simulate(s, y0, 40.0, t_eval=t, rtol=1e-7, atol=1e-9)
        np.testing.assert_allclose(ens.x[i], one.x, atol=1e-3)


def test_explicit_method_and_jacobian_free_implicit() -> None:
    s = osc.lienard_system(lambda x: 20.0 * (x**2 - 1), lambda x: x, stiffness=20.0)
    tr = osc.simulate(s, [(2.0, 0.0), (1.0, 0.0)], 30.0, rtol=1e-6, atol=1e-8)
    ref = osc.simulate(osc.van_der_pol(20.0), [(2.0, 0.0), (1.0, 0.0)], 30.0, rtol=1e-6, atol=1e-8)
    assert tr.method == "Radau" and tr.success
    np.testing.assert_allclose(tr.x, ref.x, atol=1e-2)
    rk = osc.simulate(osc.harmonic(), (1.0, 0.0), 1.0, method="RK45")
    assert rk.method == "RK45"


def test_dense_output_and_solver_steps() -> None:
    tr = osc.simulate(osc.harmonic(), (1.0, 0.0), 5.0, dense=True, n_points=None)
    assert tr.sol is not None and len(tr.t) < 1001
    np.testing.assert_allclose(tr.sol(2.0), [np.cos(2.0), -np.sin(2.0)], atol=1e-8)
    ens = osc.simulate(osc.harmonic(), [(1.0, 0.0), (0.0, 1.0)], 5.0, dense=True)
    assert ens.sol(np.array([1.0, 2.0])).shape == (2, 2, 2)
    np.testing.assert_allclose(ens.sol(1.0)[1], [np.sin(1.0), np.cos(1.0)], atol=1e-8)


def test_blow_up_is_reported_not_hidden() -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        tr = osc.simulate(osc.duffing(-1.0), (2.0, 0.0), 10.0)
    assert not tr.success
    assert "blow" in tr.message or "grew" in tr.message


def test_t_start_and_t_eval() -> None:
    t = np.linspace(1.0, 3.0, 5)
    tr = osc.simulate(osc.harmonic(), (np.cos(1.0), -np.sin(1.0)), 3.0, t_start=1.0, t_eval=t)
    np.testing.assert_allclose(tr.t, t)
    np.testing.assert_allclose(tr.x, np.cos(t), atol=1e-8)


class _Kick(osc.System):
    """A minimal non-smooth system that records how it was called."""

    smooth = False

    def integrate(self, y0, t_end, **options):
        t = options["t_eval"]
        return Trajectory(
            t=t,
            x=np.full_like(t, y0[0]),
            v=np.zeros_like(t),
            system=self,
            method="event-driven",
            message=str(sorted(options)),
        )


def test_non_smooth_systems_are_delegated() -> None:
    s = _Kick("kick", lambda x, v: -x)
    tr = osc.simulate(s, (1.5, 0.0), 2.0, n_points=3)
    assert tr.method == "event-driven" and tr.x.tolist() == [1.5, 1.5, 1.5]
    assert "rtol" in tr.message and "t_start" in tr.message
    ens = osc.simulate(s, [(1.0, 0.0), (2.0, 0.0)], 2.0, n_points=3)
    assert ens.x.shape == (2, 3)


BAD = [
    (dict(t_end=0.0), "t_end"),
    (dict(t_end=float("nan")), "t_end"),
    (dict(y0=(1.0, 2.0, 3.0)), "y0"),
    (dict(y0=(np.nan, 0.0)), "y0"),
    (dict(rtol=0.0), "rtol"),
    (dict(atol=-1.0), "atol"),
    (dict(events="bogus"), "events"),
    (dict(events=[42]), "events"),
    (dict(events=["turning", "turning"]), "events"),
    (dict(t_eval=[0.0, 20.0]), "t_eval"),
    (dict(t_eval=[2.0, 1.0]), "t_eval"),
    (dict(n_points=1), "n_points"),
    (dict(max_step=0.0), "max_step"),
    (dict(system="harmonic"), "system"),
    (
        dict(y0=[(1.0, 0.0), (2.0, 0.0)], events=osc.Event("e", lambda t, x, v: x, 0, True)),
        "events",
    ),
]


@pytest.mark.parametrize(("kwargs", "name"), BAD, ids=[b[1] for b in BAD])
def test_bad_input_raises(kwargs, name) -> None:
    args = {"system": osc.harmonic(), "y0": (1.0, 0.0), "t_end": 10.0, **kwargs}
    with pytest.raises(ValueError, match=name):
        osc.simulate(args.pop("system"), args.pop("y0"), args.pop("t_end"), **args)


def test_section_bad_input() -> None:
    with pytest.raises(ValueError, match="direction"):
        osc.section(0.0, direction=2)
    with pytest.raises(ValueError, match="on"):
        osc.section(0.0, on="z")
    with pytest.raises(ValueError, match="value"):
        osc.section(float("inf"))
