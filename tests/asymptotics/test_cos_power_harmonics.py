"""cos(tau)**n as a sum of harmonics: every power, not only those one product-to-sum pass
reaches, against the binomial formula."""

import math

import pytest
import sympy

import oscillators as osc


@pytest.mark.parametrize("n", range(9))
def test_cos_power_is_the_binomial_sum_of_harmonics(n):
    tau = sympy.Symbol("tau")
    expr = osc.asymptotics.cos_power(n, tau)
    # cos^n = 2^(1-n) sum_{k < n/2} C(n, k) cos((n - 2k) tau) + [n even] C(n, n/2) / 2^n
    ref = sum(sympy.Rational(math.comb(n, k), 2 ** (n - 1)) * sympy.cos((n - 2 * k) * tau)
              for k in range((n + 1) // 2))
    if n % 2 == 0:
        ref += sympy.Rational(math.comb(n, n // 2), 2**n)
    assert expr == sympy.expand(ref)  # the same terms, not merely an equal function
