"""The record of a hybrid run: the piecewise dense output, the event bookkeeping, and the
Trajectory sampled from it, against the engine's own ``integrate``."""

import numpy as np
import pytest

import oscillators as osc
from oscillators.core.events import Event
from oscillators.models.friction.hybrid import HybridSystem
from oscillators.models.friction.hybrid_run import (
    HybridRun,
    PiecewiseSolution,
    Segment,
    TerminalEventReached,
)


def test_piecewise_solution_picks_the_segment_of_each_time():
    stick = Segment(mode="stick", t0=1.0, t1=3.0, x0=2.0, v=0.5)  # x = 2 + (t - 1) / 2
    slip = Segment(mode="slip", t0=0.0, t1=1.0, sol=lambda t: np.vstack([-t, 0 * t + 7.0]))
    sol = PiecewiseSolution([slip, stick])
    t = np.array([[0.0, 0.5], [1.0, 2.0]])
    x, v = sol(t)
    assert x.shape == v.shape == (2, 2)
    np.testing.assert_array_equal(x, [[0.0, -0.5], [2.0, 2.5]])
    np.testing.assert_array_equal(v, [[7.0, 7.0], [0.5, 0.5]])
    np.testing.assert_array_equal(sol.index(np.array([-1.0, 0.5, 1.0, 9.0])), [0, 0, 1, 1])


def test_record_stops_at_the_terminal_hit():
    run = HybridRun(segments=[], switches=[], turning=[], success=True, message="",
                    nfev=0, t_end=0.0, user={"x=0": []})
    event = Event(name="x=0", fn=lambda t, x, v: x, terminal=2)
    run.record(event, [(1.0, 0.0, -1.0)])
    with pytest.raises(TerminalEventReached) as stop:
        run.record(event, [(2.0, 0.0, 1.0), (3.0, 0.0, -1.0)])
    assert stop.value.t == 2.0 and "'x=0'" in stop.value.message
    assert run.user["x=0"] == [(1.0, 0.0, -1.0), (2.0, 0.0, 1.0)]


def test_run_sampled_into_the_trajectory_of_integrate():
    system = osc.coulomb(0.5)
    assert isinstance(system, HybridSystem)
    run = system.run((3.2, 0.0), 20.0)
    assert run.success and run.sticks_forever and run.message == system.forever_message()
    assert [s.mode for s in run.segments] == ["slip-", "slip+", "slip-", "stick"]
    assert [(sw[1], sw[2]) for sw in run.switches] == [
        ("slip-", "slip+"), ("slip+", "slip-"), ("slip-", "stick")]
    tr = run.trajectory(system, 101, None, 0.0, 20.0)
    ref = system.integrate((3.2, 0.0), 20.0, n_points=101)
    np.testing.assert_array_equal(tr.t, ref.t)
    np.testing.assert_array_equal(tr.x, ref.x)
    assert list(tr.modes) == list(ref.modes)
    assert tr.message == ref.message and tr.nfev == ref.nfev
    np.testing.assert_array_equal(tr.events["turning"], ref.events["turning"])


def test_trajectory_checks_t_eval_against_the_requested_end():
    system = osc.coulomb(0.5)
    run = system.run((3.2, 0.0), 5.0)
    tr = run.trajectory(system, 2, [0.0, 2.5, 5.0], 0.0, 5.0)
    np.testing.assert_array_equal(tr.t, [0.0, 2.5, 5.0])
    with pytest.raises(ValueError, match="t_eval must lie in"):
        run.trajectory(system, 2, [0.0, 6.0], 0.0, 5.0)
