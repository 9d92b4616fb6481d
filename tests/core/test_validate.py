"""The shared validators, directly and through the public functions that use them."""

import numpy as np
import pytest
import sympy as sp

import oscillators as osc
from oscillators.core import validate as val


def test_real_array_accepts_numbers_and_arrays():
    assert val.real_array("mu", 3).shape == ()
    np.testing.assert_array_equal(val.real_array("mu", [1, 2.5]), [1.0, 2.5])
    assert np.isnan(val.real_array("mu", float("nan")))  # the range is the caller's to check
    assert val.real_array("mu", sp.Rational(1, 4)) == 0.25  # SymPy numbers convert
    np.testing.assert_array_equal(val.real_array("mu", [sp.Integer(2), 0.5]), [2.0, 0.5])


@pytest.mark.parametrize("bad", ["abc", [1, "x"], {"a": 1}, None, [1.0, None], 1j, True,
                                 [[1, 2], [3]], sp.Symbol("mu")])
def test_real_array_names_the_parameter(bad):
    with pytest.raises(ValueError, match="mu must be a real number or an array of them"):
        val.real_array("mu", bad)


@pytest.mark.parametrize(("call", "name"), [
    (lambda: osc.asymptotics.vdp_period_series("abc"), "mu"),
    (lambda: osc.relaxation("x**2 - 1").period("abc"), "mu"),
    (lambda: osc.averaging("(1 - x^2)*v").envelope(1.0, "abc"), "eta"),
    (lambda: osc.lindstedt("x**3", 2).x_at("abc", 0.1, 1.0), "tau"),
])
def test_public_functions_refuse_non_numbers_by_name(call, name):
    with pytest.raises(ValueError, match=f"{name} must be a real number"):
        call()


@pytest.mark.parametrize("bad", [float("nan"), float("inf"), -1.0])
def test_range_is_still_checked_after_conversion(bad):
    with pytest.raises(ValueError, match="mu must be finite"):
        osc.asymptotics.vdp_period_series(bad)


@pytest.mark.parametrize("bad", [None, float("nan"), [0.0, float("inf")], "abc"])
def test_exact_solutions_refuse_bad_times(bad):
    for sol in (osc.duffing_exact(0.5, 1.0), osc.pendulum_exact(1.0),
                osc.linear_damped_exact(0.1)):
        with pytest.raises(ValueError, match="t must"):
            sol.x(bad)
    with pytest.raises(ValueError, match="u must"):
        osc.analysis.cn_sn_dn(bad, 0.5)
