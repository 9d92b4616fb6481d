"""Bad input to the asymptotic series (issue #19): refused, never a wrong number."""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from oscillators.asymptotics.cycle_family import SMALL_MU_LIMIT, vdp_period_series
from oscillators.asymptotics.relaxation import AsymptoticRangeWarning


@pytest.mark.parametrize("mu", [4.5, 10.0, 1e100, 1e200, np.array([0.1, 10.0])])
def test_vdp_period_series_refuses_mu_beyond_its_range(mu):
    with pytest.raises(ValueError, match=r"mu must be <= 4"):
        vdp_period_series(mu)


def test_vdp_period_series_only_warns_where_it_is_inaccurate():
    with pytest.warns(AsymptoticRangeWarning):
        assert vdp_period_series(SMALL_MU_LIMIT) == pytest.approx(
            2 * math.pi * (1 + 1 - 5 * 256 / 3072)
        )


@settings(max_examples=50, deadline=None)
@given(st.floats(min_value=0.0, max_value=SMALL_MU_LIMIT), st.integers(0, 2))
@example(0.0, 2)
@example(SMALL_MU_LIMIT, 2)
def test_vdp_period_series_is_positive_and_at_least_2pi_over_its_range(mu, order):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", AsymptoticRangeWarning)
        t = vdp_period_series(mu, order)
    assert math.isfinite(t) and t >= 2 * math.pi * (1 - 1e-15)


# -- lindstedt: the work is estimated and bounded up front ---------------------------------
@pytest.mark.parametrize(("g", "order"), [("x**40", 20), ("x**3 + x**5", 20), ("x**3", 25)])
def test_lindstedt_refuses_work_beyond_the_budget(g, order):
    import time

    from oscillators.asymptotics.lindstedt import lindstedt

    t0 = time.monotonic()
    with pytest.raises(ValueError, match=rf"order={order}.*degree \d+.*budget"):
        lindstedt(g, order)
    assert time.monotonic() - t0 < 1.0


def test_lindstedt_orders_of_the_book_are_within_the_budget():
    from oscillators.asymptotics.lindstedt import (
        MAX_WORK,
        rational_coefficients,
        work_estimate,
    )
    from oscillators.core.symbols import X

    for g, order in [(X**3, 16), (X**2, 16), (X**2 + X**3, 4), (X**3, 12), (2 * X - X**5 / 3, 5)]:
        assert work_estimate(rational_coefficients(g), order) <= MAX_WORK
