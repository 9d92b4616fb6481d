"""Bad input to the shared validators and to simulate (issue #19, items 2, 4, 5)."""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp
from hypothesis import example, given
from hypothesis import strategies as st

import oscillators as osc
from oscillators.core import validate as val


@pytest.mark.parametrize("bad", [True, False, np.bool_(True), "0.5", "1", b"1"])
def test_finite_refuses_bools_and_strings(bad: object) -> None:
    with pytest.raises(ValueError, match="mu must be a finite real number"):
        val.finite("mu", bad)


@pytest.mark.parametrize("good", [2, 2.5, np.float32(2.5), np.int64(3), sp.Rational(1, 2)])
def test_finite_accepts_numbers(good: object) -> None:
    assert val.finite("mu", good) == float(good)


@pytest.mark.parametrize("make, name", [(lambda: osc.van_der_pol(True), "mu"),
                                        (lambda: osc.duffing("0.5"), "eps")])
def test_models_refuse_bool_and_string_parameters(make: object, name: str) -> None:
    with pytest.raises(ValueError, match=name):
        make()  # type: ignore[operator]


def test_simulate_refuses_bool_time() -> None:
    with pytest.raises(ValueError, match="t_end"):
        osc.simulate(osc.duffing(0.5), (1.0, 0.0), True)


@pytest.mark.parametrize("kw, name", [
    (dict(rtol="0.5"), "rtol"),
    (dict(rtol=1e300, atol=1e300), "rtol"),
    (dict(rtol=0.5), "rtol"),
    (dict(rtol=1e-16), "rtol"),
    (dict(atol=1e300), "atol"),
    (dict(atol=0.0), "atol"),
])
def test_simulate_tolerances_are_bounded(kw: dict, name: str) -> None:
    with pytest.raises(ValueError, match=name):
        osc.simulate(osc.duffing(0.5), (1.0, 0.0), 10.0, **kw)


@pytest.mark.parametrize("kw", [dict(t_end=1e300), dict(t_end=10.0, t_start=-1e17),
                                dict(t_end=2e4)])
def test_simulate_refuses_unbounded_spans(kw: dict) -> None:
    with pytest.raises(ValueError, match=r"t_end - t_start must lie in \(0, 10000.0\]"):
        osc.simulate(osc.duffing(0.5), (1.0, 0.0), **kw)


@given(st.floats(min_value=1e-3, max_value=1e4))
@example(1e4)
@example(1e-3)
def test_time_span_accepts_the_admissible_range(span: float) -> None:
    assert val.time_span(0.0, span) == (0.0, span)


@given(st.floats(min_value=1e4, exclude_min=True, allow_infinity=False))
@example(1e300)
@example(math.nextafter(1e4, math.inf))
def test_time_span_refuses_longer(span: float) -> None:
    with pytest.raises(ValueError, match="t_end - t_start"):
        val.time_span(0.0, span)


def test_bounded_work_and_magnitude() -> None:
    val.bounded_work("n", 10.0, "steps")
    with pytest.raises(ValueError, match="n would need about"):
        val.bounded_work("n", float("nan"), "steps")
    with pytest.raises(ValueError, match=r"a0 must lie in \[-1000000.0, 1000000.0\]"):
        val.magnitude("a0", -2e6)
    assert val.magnitude("a0", -1e6) == -1e6
