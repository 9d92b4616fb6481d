"""Tests of oscillators.asymptotics.averaging against quadrature, scipy special functions, ODEs."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import quad, solve_ivp
from scipy.special import j1, jn_zeros

from oscillators.asymptotics import CycleAmplitude
from oscillators.asymptotics.averaging import averaging
from oscillators.asymptotics.lindstedt import lindstedt
from oscillators.core.system import System

A = sp.Symbol("a", positive=True)
X, V = sp.symbols("x v")
PI = sp.pi

# f, the textbook's a_eta (textbook Eq. (5.32), Exercises 5.9-5.11) and a numerical f
CASES = {
    "linear damping": ("-v", -A / 2, lambda x, v: -v),
    "van der Pol": ((1 - X**2) * V, A / 8 * (4 - A**2), lambda x, v: (1 - x**2) * v),
    "Rayleigh": ("(1 - v^2/3)*v", A / 8 * (4 - A**2), lambda x, v: (1 - v**2 / 3) * v),
    "Exercise 5.10": (
        "(1 - abs(x))*v",
        -A * (4 * A - 3 * PI) / (6 * PI),
        lambda x, v: (1 - np.abs(x)) * v,
    ),
    "Exercise 5.11": ("(1 - x**4)*v", A / 16 * (8 - A**4), lambda x, v: (1 - x**4) * v),
    "Exercise 5.8": ("sin(v)", sp.besselj(1, A), lambda x, v: np.sin(v)),
}


def _period_mean(func, a: float, weight) -> float:
    """(1/2 pi) times the integral of f(a cos s, -a sin s) weight(s) over a period, by quad."""
    value, _ = quad(
        lambda s: func(a * np.cos(s), -a * np.sin(s)) * weight(s),
        0,
        2 * np.pi,
        points=[np.pi / 2, np.pi, 3 * np.pi / 2],
        limit=200,
        epsabs=1e-13,
    )
    return value / (2 * np.pi)


def _quad_a_eta(func, a: float) -> float:
    """Textbook (5.31) by scipy.integrate.quad, independently of the package."""
    return -_period_mean(func, a, np.sin)


def _quad_omega1(func, a: float) -> float:
    return -_period_mean(func, a, np.cos) / a


@pytest.mark.parametrize("name", list(CASES))
def test_closed_forms_of_the_textbook(name):
    f, expected, func = CASES[name]
    res = averaging(f)
    assert res.closed_form
    assert sp.simplify(res.a_eta - expected) == 0
    assert res.omega1 == 0
    for a in (0.5, 1.7, 3.2):
        assert res.a_eta_at(a) == pytest.approx(_quad_a_eta(func, a), abs=1e-11)


@pytest.mark.parametrize("name", list(CASES))
def test_callables_by_quadrature(name):
    _, expected, func = CASES[name]
    res = averaging(func)
    assert not res.closed_form and callable(res.a_eta)
    amps = np.array([0.3, 1.1, 2.5, 4.0])
    exact = sp.lambdify(A, expected, modules=["scipy", "numpy"])(amps)
    assert res.a_eta_at(amps) == pytest.approx(exact, abs=1e-9)
    assert res.omega1_at(amps) == pytest.approx(np.zeros(4), abs=1e-9)


def test_bessel_closed_form_against_scipy_j1():
    res = averaging("sin(v)")
    assert res.a_eta == sp.besselj(1, A)
    amps = np.linspace(0.1, 15, 40)
    assert res.a_eta_at(amps) == pytest.approx(j1(amps), abs=1e-14)
    by_quad = [_quad_a_eta(lambda x, v: np.sin(v), a) for a in amps[::4]]
    assert res.a_eta_at(amps[::4]) == pytest.approx(by_quad, abs=1e-10)


def test_nonzero_frequency_correction_matches_lindstedt():
    # x'' + x + eps x^3 = 0 is f = -x^3: omega = 1 + eps*omega1 with omega1 = 3 a^2/8
    res = averaging(-(X**3))
    assert res.a_eta == 0
    assert sp.simplify(res.omega1 - sp.Rational(3, 8) * A**2) == 0
    ll = lindstedt("x**3", 1)
    eps = ll.symbols.eps
    assert sp.expand(res.omega1 * eps - ll.omega_terms[1]) == 0
    assert res.frequency_at(2.0, 0.1) == pytest.approx(1 + 0.1 * 1.5)
    assert res.cycles == ()
    assert averaging(lambda x, v: -(x**3)).omega1_at(2.0) == pytest.approx(1.5, rel=1e-10)
    assert _quad_omega1(lambda x, v: -(x**3), 2.0) == pytest.approx(1.5, rel=1e-10)


@pytest.mark.parametrize(
    ("f", "stable"),
    [
        ("(1 - x^2)*v", [2.0]),
        ("(1 - abs(x))*v", [3 * np.pi / 4]),
        ("(1 - x^4)*v", [8**0.25]),
        ("(1 - v^2/3)*v", [2.0]),
    ],
)
def test_stable_cycle_amplitudes(f, stable):
    for res in (averaging(f), averaging(CASES_BY_F[f])):
        cycles = res.cycles
        assert [c.stable for c in cycles] == [True] * len(stable)
        assert [c.amplitude for c in cycles] == pytest.approx(stable, abs=1e-9)
        assert all(c.slope < 0 for c in cycles)


CASES_BY_F = {
    "(1 - x^2)*v": CASES["van der Pol"][2],
    "(1 - abs(x))*v": CASES["Exercise 5.10"][2],
    "(1 - x^4)*v": CASES["Exercise 5.11"][2],
    "(1 - v^2/3)*v": CASES["Rayleigh"][2],
}


def test_exercise_5_8_cycles_are_zeros_of_j1():
    zeros = jn_zeros(1, 4)
    for res in (averaging("sin(v)"), averaging(lambda x, v: np.sin(v))):
        cycles = res.cycles
        assert [c.amplitude for c in cycles] == pytest.approx(zeros[:3], abs=1e-8)
        assert [c.stable for c in cycles] == [True, False, True]
        # textbook values 3.83171, 10.1735 (stable) and 7.01559 (unstable between them)
        assert cycles[0].amplitude == pytest.approx(3.83171, abs=5e-6)
        assert cycles[1].amplitude == pytest.approx(7.01559, abs=5e-6)
        assert cycles[2].amplitude == pytest.approx(10.1735, abs=5e-5)
        wider = res.find_cycles(a_max=14)
        assert [c.amplitude for c in wider] == pytest.approx(zeros[:4], abs=1e-8)
        assert res.find_cycles() == cycles


def test_cycles_are_a_plain_tuple_and_find_cycles_rescans():
    res = averaging("sin(v)")
    assert type(res.cycles) is tuple and not callable(res.cycles)
    assert all(isinstance(c, CycleAmplitude) for c in res.cycles)
    assert res.cycles is res.cycles  # computed once
    narrow = res.find_cycles(a_max=9.0, a_min=5.0, samples=50)
    assert type(narrow) is tuple and [c.stable for c in narrow] == [False]
    assert narrow[0].amplitude == pytest.approx(jn_zeros(1, 2)[1], abs=1e-10)


def _integrate_amplitude(rate, a0: float, etas: np.ndarray) -> np.ndarray:
    sol = solve_ivp(lambda t, y: rate(y), (0, etas[-1]), [a0], t_eval=etas, rtol=1e-11, atol=1e-13)
    return sol.y[0]


@pytest.mark.parametrize(
    "name", ["linear damping", "van der Pol", "Exercise 5.10", "Exercise 5.11"]
)
@pytest.mark.parametrize("a0", [0.5, 4.0])
def test_envelope_closed_form_against_integrated_amplitude_equation(name, a0):
    f, expected, _ = CASES[name]
    res = averaging(f)
    assert res.amplitude_law is not None
    rate = sp.lambdify(A, expected)
    etas = np.linspace(0, 12, 25)
    reference = _integrate_amplitude(rate, a0, etas)
    assert res.envelope(a0, etas) == pytest.approx(reference, rel=1e-8)
    law = sp.lambdify(sp.symbols("a_0 eta", positive=True), res.amplitude_law)
    assert law(a0, etas) == pytest.approx(reference, rel=1e-8)


def test_van_der_pol_law_is_textbook_5_33():
    law = averaging("(1 - x^2)*v").amplitude_law
    named = {s.name: s for s in law.free_symbols}
    a0, eta = named["a_0"], named["eta"]
    textbook = 2 * a0 * sp.exp(eta / 2) / sp.sqrt(4 + a0**2 * (sp.exp(eta) - 1))
    assert sp.simplify(law - textbook) == 0


def test_numerical_envelope_matches_closed_form():
    closed = averaging("(1 - x^2)*v")
    numeric = averaging(lambda x, v: (1 - x**2) * v)
    etas = np.array([3.0, 0.0, 1.0, 7.5])  # unsorted on purpose
    assert numeric.envelope(4.0, etas) == pytest.approx(closed.envelope(4.0, etas), rel=1e-7)
    assert numeric.envelope(0.3, 2.0) == pytest.approx(closed.envelope(0.3, 2.0), rel=1e-7)


def test_coulomb_amplitude_decreases_linearly_and_stops():
    res = averaging("-sign(v)")
    assert sp.simplify(res.a_eta + 2 / PI) == 0
    assert res.envelope(1.0, [0.0, np.pi / 4, 10.0]) == pytest.approx([1.0, 0.5, 0.0])
    numeric = averaging(lambda x, v: -np.sign(v))
    assert numeric.envelope(1.0, [np.pi / 4, 10.0]) == pytest.approx([0.5, 0.0], abs=1e-6)


def test_envelope_against_simulated_van_der_pol():
    """Fig. 5.18: mu = 0.1 from (4, 0); peaks of x(t) against (5.33), to O(eps)."""
    mu = 0.1

    def rhs(t, y):
        return [y[1], -y[0] + mu * (1 - y[0] ** 2) * y[1]]

    def peak(t, y):
        return y[1]

    peak.direction = -1
    sol = solve_ivp(rhs, (0, 60), [4.0, 0.0], events=peak, rtol=1e-10, atol=1e-12)
    times, peaks = sol.t_events[0], sol.y_events[0][:, 0]
    assert len(times) >= 8
    envelope = averaging("(1 - x^2)*v").envelope(4.0, mu * times)
    assert np.max(np.abs(peaks - envelope)) < mu / 2


def test_system_input_uses_f_expr_or_f():
    models = pytest.importorskip("oscillators.models")
    if not hasattr(models, "weakly_nonlinear"):
        pytest.skip("models.weakly_nonlinear not available yet")
    symbolic = averaging(models.weakly_nonlinear((1 - X**2) * V, 0.1))
    assert symbolic.closed_form and sp.simplify(symbolic.a_eta - A * (4 - A**2) / 8) == 0
    numeric = averaging(models.weakly_nonlinear(lambda x, v: (1 - x**2) * v, 0.1))
    assert not numeric.closed_form
    assert numeric.a_eta_at(1.0) == pytest.approx(3 / 8, rel=1e-10)


def test_other_amplitude_symbol_and_fallback_expression():
    r = sp.Symbol("r", positive=True)
    res = averaging("(1 - x^2)*v", a=r)
    assert sp.simplify(res.a_eta - r * (4 - r**2) / 8) == 0 and res.symbol == r
    assert averaging("(1 - x^2)*v", a="r").a_eta.free_symbols == {r}
    # no rule for exp(-x^2): quadrature of the symbolic f
    res = averaging("exp(-x^2)*v")
    assert not res.closed_form and res.f is not None
    a = 1.3
    expected = _quad_a_eta(lambda x, v: np.exp(-(x**2)) * v, a)
    assert res.a_eta_at(a) == pytest.approx(expected, rel=1e-9)
    assert res.cycles == ()


def test_scalar_and_array_outputs():
    res = averaging("(1 - x^2)*v")
    assert isinstance(res.a_eta_at(1.0), float)
    assert res.a_eta_at(np.ones((2, 3))).shape == (2, 3)
    assert res.omega1_at([1.0, 2.0]).shape == (2,)


@pytest.mark.parametrize(
    "f",
    [
        "x + mu*v",
        sp.Symbol("mu") * V,
        "__import__('os')",
        "v.conjugate()",
        "open('x')",
        [1, 2],
        None,
        object(),
        lambda x, v: np.full_like(x, np.nan),
        lambda x: x,
        System("harmonic", lambda x, v: -x),
    ],
)
def test_bad_f(f):
    with pytest.raises(ValueError):
        averaging(f)


def test_bad_arguments_of_the_result():
    res = averaging("(1 - x^2)*v")
    for call in (
        lambda: res.a_eta_at(-1.0),
        lambda: res.a_eta_at(np.nan),
        lambda: res.omega1_at(0.0),
        lambda: res.envelope(-1.0, 1.0),
        lambda: res.envelope(1.0, -1.0),
        lambda: res.envelope(1.0, np.inf),
        lambda: res.find_cycles(a_max=-1.0),
        lambda: res.find_cycles(a_max=2.0, a_min=3.0),
        lambda: res.find_cycles(samples=3),
        lambda: res.frequency_at(1.0, np.nan),
        lambda: averaging("(1 - x^2)*v", a=5),
    ):
        with pytest.raises(ValueError):
            call()
    with pytest.raises(ValueError, match="without bound"):
        averaging("v*x**2").envelope(1.0, 100.0)  # a_eta = a**3/8 blows up at eta = 4
    with pytest.raises(ValueError, match="without bound"):
        averaging(lambda x, v: v * x**2).envelope(1.0, [1.0, 100.0])
