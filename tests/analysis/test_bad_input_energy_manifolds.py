"""Bad input to separatrices, energy_per_turn and trapping_region (issue #19, item 2)."""

from __future__ import annotations

import numpy as np
import pytest

import oscillators as osc


def test_separatrices_refuse_unbounded_t_end() -> None:
    with pytest.raises(ValueError, match="t_end - t_start"):
        osc.separatrices(osc.pendulum(), np.pi, t_end=1e300)


def test_trapping_region_refuses_huge_outer() -> None:
    with pytest.raises(ValueError, match="outer must lie in"):
        osc.trapping_region(osc.van_der_pol(0.3), 0.5, 1e300)


def test_energy_per_turn_refuses_huge_a0() -> None:
    with pytest.raises(ValueError, match="a0 must lie in"):
        osc.energy_per_turn(osc.van_der_pol(0.3), 1e300)


def test_energy_per_turn_bounds_the_work_of_stiff_turns() -> None:
    # the bound is a number of steps (named in the message), not a time: no timed assertion
    with pytest.raises(ValueError, match=r"a0 = 1e\+06: the turn needs more than 50000"):
        osc.energy_per_turn(osc.van_der_pol(0.3), 1e6)


def test_energy_per_turn_refuses_unbounded_max_time() -> None:
    with pytest.raises(ValueError, match="max_time"):
        osc.energy_per_turn(osc.van_der_pol(0.3), 3.0, max_time=1e300)
