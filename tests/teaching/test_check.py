"""Tests of the answer checkers (oscillators.teaching.check).

Every checker gets right answers (from independent references: closed forms, SciPy, the
textbook's printed values), wrong answers, malformed and hostile input, and the property
that a wrong or unreadable answer never sees the reference value in the message or hint.
"""

from __future__ import annotations

import math
import re
import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import quad, solve_ivp
from scipy.optimize import brentq
from scipy.special import jn_zeros

from oscillators.teaching import check

EPS, A, TAU = sp.symbols("eps a tau")


# -- independent references -------------------------------------------------------------
def quadratic_period(eps: float, x0: float) -> float:
    """T = 2 * int dx / sqrt(2(E - U)), E - U = (eps/3)(x - xm)(xM - x)(x - x3), by quad
    with the algebraic end-point weight (independent of the package's substitution)."""
    e0 = x0**2 / 2 + eps * x0**3 / 3
    roots = np.sort(np.roots([eps / 3, 0.5, 0.0, -e0]).real)
    x3, xm, xM = roots if eps > 0 else roots[::-1]
    xm, xM = min(xm, xM), max(xm, xM)
    g = lambda x: 1.0 / math.sqrt(2 * abs(eps) / 3 * abs(x - x3))  # noqa: E731
    val, _ = quad(g, xm, xM, weight="alg", wvar=(-0.5, -0.5), epsabs=0, epsrel=1e-13)
    return 2 * val


def quadratic_other_turning_point(eps: float, x0: float) -> float:
    e0 = x0**2 / 2 + eps * x0**3 / 3
    roots = np.roots([eps / 3, 0.5, 0.0, -e0]).real
    return float(min(roots, key=lambda r: abs(r + x0) if abs(r - x0) > 1e-9 else 1e9))


def turbulent_pendulum_angles(c: float, phi0: float, n: int) -> list[float]:
    """Textbook Exercise 5.6: U*_+ and U*_- levels, each root bracketed on (0, pi)/(-pi, 0)."""
    al = 2 * c
    up = lambda p: math.exp(al * p) * (-math.cos(p) + al * math.sin(p))  # noqa: E731
    um = lambda p: -math.exp(-al * p) * (math.cos(p) + al * math.sin(p))  # noqa: E731
    out, p = [phi0], phi0
    for _ in range(n):
        if p < 0:
            level = up(p)
            p = brentq(lambda q, lv=level: up(q) - lv, 1e-12, math.pi)
        else:
            level = um(p)
            p = brentq(lambda q, lv=level: um(q) - lv, -math.pi, -1e-12)
        out.append(p)
    return out


def relaxation_period_numerical(mu: float) -> float:
    """x'' + x - mu(1 + x - x^2) x' = 0 by LSODA; period between late maxima of x."""
    rhs = lambda t, y: [y[1], -y[0] + mu * (1 + y[0] - y[0] ** 2) * y[1]]  # noqa: E731
    up = lambda t, y: y[1]  # noqa: E731
    up.direction = -1
    sol = solve_ivp(rhs, (0, 12 * mu * 2.5), [2.7, 0.0], method="LSODA", events=up,
                    rtol=1e-10, atol=1e-12)
    t = sol.t_events[0]
    x = sol.y_events[0][:, 0]
    maxima = t[x > 0]
    return float(np.mean(np.diff(maxima[-4:])))


def slow_time(x: float) -> float:
    return math.log(abs(x)) + x - x * x / 2


# -- the cases --------------------------------------------------------------------------
@dataclass
class Case:
    checker: str
    params: dict[str, Any]
    right: list[Any]
    wrong: list[Any]
    refs: list[Any]  # the reference values/formulas that must never leak
    bad_params: list[dict[str, Any]] = field(default_factory=list)

    @property
    def fn(self):
        return check.CHECKERS[self.checker]

    def __str__(self) -> str:
        return self.checker + (str(self.params) if self.params else "")


S5, S7, S3 = math.sqrt(5), math.sqrt(7), math.sqrt(3)
Z1 = jn_zeros(1, 3)
GOLD = ((1 - S5) / 2, (1 + S5) / 2)
LAND = (0.5 + S5, 0.5 - S5)
C512 = abs(slow_time(GOLD[1]) - slow_time(LAND[0])) + abs(slow_time(GOLD[0]) - slow_time(LAND[1]))
TURB = turbulent_pendulum_angles(0.5, -3.0, 4)
T_QUAD = quadratic_period(0.1, 1.0)
T_RELAX = relaxation_period_numerical(10.0)

CASES = [
    # 5.1 ---------------------------------------------------------------------------------
    Case("exercise_5_1_equilibrium_angle", {}, [math.acos(1 / 4), "acos(1/4)", "arccos(0.25)",
                                                sp.acos(sp.Rational(1, 4))],
         [math.acos(1 / 2), math.degrees(math.acos(0.25)), -math.acos(0.25), 0.0, 3.0],
         [math.acos(1 / 4)], [{"omega": 0.5}, {"omega": -2.0}, {"omega": math.nan}]),
    Case("exercise_5_1_equilibrium_angle", {"omega": 3.0}, [math.acos(1 / 9)],
         [math.acos(1 / 3)], [math.acos(1 / 9)]),
    Case("exercise_5_1_bifurcation_omega", {}, [1, "1", 1.00001], [2.0, 0.5, -1.0], [1.0],
         [{"rtol": 0}, {"rtol": 2.0}]),
    Case("exercise_5_1_equilibrium_type", {}, ["saddle", "Saddle point", "a saddle"],
         ["centre", "stable node", "unstable focus"], ["saddle"],
         [{"theta": 0.7}, {"omega": -1.0}, {"omega": 0.5, "theta": "off-axis"}]),
    Case("exercise_5_1_equilibrium_type", {"theta": "off-axis"}, ["centre", "center",
                                                                   "Center."],
         ["saddle", "stable focus"], ["centre", "center"]),
    Case("exercise_5_1_equilibrium_type", {"omega": 0.5, "theta": math.pi}, ["saddle"],
         ["centre"], ["saddle"]),
    Case("exercise_5_1_potential", {}, ["-cos(theta) + cos(2*theta)",
                                        "-cos(θ) + omega^2/4*cos(2θ) + 3".replace("2θ", "2*θ"),
                                        lambda t: -math.cos(t) + math.cos(2 * t) - 1,
                                        -sp.cos(sp.Symbol("theta")) + 1 - 2 * sp.sin(
                                            sp.Symbol("theta")) ** 2],
         ["-cos(theta)", "cos(theta) - cos(2*theta)", lambda t: math.sin(t)],
         [-sp.cos(sp.Symbol("theta")) + sp.cos(2 * sp.Symbol("theta"))],
         [{"omega": -1.0}, {"omega": "two"}]),
    # 5.2 ---------------------------------------------------------------------------------
    Case("exercise_5_2_omega2", {}, ["-21/256*eps^2*a^4", "-0.08203125*epsilon**2*a**4",
                                     -sp.Rational(21, 256) * EPS**2 * A**4],
         ["-21/256*a^4", "-21/256*eps*a^4", "-0.082*eps**2*a**4", "a + eps", 0],
         [-sp.Rational(21, 256) * EPS**2 * A**4, sp.Rational(21, 256)],
         [{"g": 3}, {"g": "x**2 + y"}]),
    Case("exercise_5_2_omega", {}, ["1 + 3/8*eps*a**2 - 21/256*eps**2*a**4"],
         ["1 + 3/8*eps*a**2", "1"],
         [1 + sp.Rational(3, 8) * EPS * A**2 - sp.Rational(21, 256) * EPS**2 * A**4]),
    Case("exercise_5_2_period", {}, ["2*pi*(1 - 3*eps*a**2/8 + 57*eps**2*a**4/256)",
                                     "2*pi/(1 + 3*eps*a^2/8 - 21*eps^2*a^4/256)"],
         ["2*pi*(1 - 3*eps*a**2/8)", "2*pi*(1 - 3*eps*a**2/8 + 21*eps**2*a**4/256)"],
         [2 * sp.pi * (1 - sp.Rational(3, 8) * EPS * A**2 + sp.Rational(57, 256) * EPS**2 * A**4),
          sp.Rational(57, 256)]),
    # 5.3 ---------------------------------------------------------------------------------
    Case("exercise_5_3_energy", {}, [0.533, 0.5 + 0.1 / 3, "1/2 + 0.1/3"], [0.5, 0.6, 1.0],
         [0.5 + 0.1 / 3], [{"x0": -1.0}, {"x0": 0.0}, {"eps": math.inf}, {"eps": 0.1, "x0": 20}]),
    Case("exercise_5_3_turning_point", {}, [-1.0718, quadratic_other_turning_point(0.1, 1.0)],
         [1.0, 1.0718, -1.2], [quadratic_other_turning_point(0.1, 1.0)], [{"x0": -0.5}]),
    Case("exercise_5_3_period", {}, [6.312, T_QUAD], [6.309, 2 * math.pi, 6.0, 6.31], [T_QUAD],
         [{"x0": -1.0}, {"eps": "a"}, {"rtol": -1e-3}, {"eps": 0.4, "x0": 2.0}]),
    Case("exercise_5_3_period", {"eps": 0.2, "x0": 0.8}, [quadratic_period(0.2, 0.8)],
         [T_QUAD], [quadratic_period(0.2, 0.8)]),
    Case("exercise_5_3_omega1", {}, [0, "0", "0*eps*a"], ["3/8*eps*a**2", 1], [sp.Integer(0)]),
    Case("exercise_5_3_x1", {}, ["eps*a**2/6*(-3 + 2*cos(tau) + cos(2*tau))",
                                 "eps*a^2*(-1/2 + cos(tau)/3 + cos(tau)**2/3 - 1/6)"],
         ["eps*a**2/6*(-3 + 2*cos(tau) + cos(2*tau)) + 1", "eps*a**3/32*(cos(3*tau) - cos(tau))"],
         [EPS * A**2 / 6 * (-3 + 2 * sp.cos(TAU) + sp.cos(2 * TAU))]),
    Case("exercise_5_3_omega2", {}, ["-5/12*eps^2*a^2", "-5*eps**2*a**2/12"],
         ["-5/12*a^2", "5/12*eps^2*a^2", "-21/256*eps^2*a^4"],
         [-sp.Rational(5, 12) * EPS**2 * A**2, sp.Rational(5, 12)]),
    Case("exercise_5_3_series_period", {}, [6.309, 2 * math.pi * (1 + 5 / 12 * 0.01)],
         [6.312, 2 * math.pi], [2 * math.pi * (1 + 5 / 12 * 0.01)], [{"x0": -1}]),
    # 5.4 ---------------------------------------------------------------------------------
    Case("exercise_5_4_fixed_point_type", {}, ["stable focus", "Stable spiral", "a stable focus"],
         ["stable node", "unstable focus", "saddle", "focus"], ["stable focus"],
         [{"delta": 0.0}, {"delta": -1.0}, {"n": 0.5}, {"n": True}]),
    Case("exercise_5_4_fixed_point_type", {"delta": 2.0}, ["stable node", "Stable Node."],
         ["stable focus", "node"], ["stable node"]),
    Case("exercise_5_4_fixed_point_type", {"n": 1}, ["saddle"], ["stable node"], ["saddle"]),
    Case("exercise_5_4_saddle_eigenvalues", {}, [
        [-0.5 - math.sqrt(1.25), -0.5 + math.sqrt(1.25)],
        (-0.5 + math.sqrt(1.25), -0.5 - math.sqrt(1.25)),
        "[-1/2 + sqrt(5/4), -1/2 - sqrt(5/4)]",
        ["-delta + sqrt(delta**2 + 1)", "-delta - sqrt(delta**2 + 1)"]],
        [[-0.5, 0.5], [1.0, -1.0], [-0.5 + math.sqrt(1.25)], ["-delta", "delta"],
         [-0.5 - math.sqrt(1.25), 0.2]],
        [-0.5 - math.sqrt(1.25), -0.5 + math.sqrt(1.25)], [{"delta": 0}]),
    Case("exercise_5_4_critical_delta", {}, [1.0, "1"], [0.5, 2.0, math.sqrt(2)], [1.0]),
    # 5.5 ---------------------------------------------------------------------------------
    Case("exercise_5_5_turning_points", {}, [
        [-3, S7, -S5, S3, -1, 0], [S7, -S5, S3, -1, 0], "[sqrt(7), -sqrt(5), sqrt(3), -1, 0]",
        np.array([-3.0, 2.6458, -2.2361, 1.7321, -1.0, 0.0])],
        [[S7, -S5, S3, -1], [3, -S7, S5, -S3, 1, 0], [S7, -S5, S3, -1, 0, 0.5], [S7]],
        [S7, -S5, S3, -1.0, 0.0, -3.0],
        [{"k": 0}, {"f": -1}, {"half_width": 0}, {"x0": math.nan}]),
    Case("exercise_5_5_turning_points", {"x0": 0.4}, [[0.4]], [[0.0], []], [0.4]),
    Case("exercise_5_5_energies", {}, [[9, 7, 5, 3, 1, 0], [7, 5, 3, 1, 0]],
         [[9, 7, 5, 3, 1], [8, 6, 4, 2, 0]], [9.0, 7.0, 5.0, 3.0, 1.0, 0.0]),
    Case("exercise_5_5_half_vibrations", {}, [5, 5.0, "5"], [4, 6, 0], [5],
         [{"k": -2.0}]),
    Case("exercise_5_5_sticky_half_width", {}, [0.5, "1/2"], [1.0, 0.25], [0.5],
         [{"f": 0.0}]),
    Case("exercise_5_5_sticky_half_width", {"f": 5.0}, [1.0], [2.5], [1.0]),
    # 5.6 ---------------------------------------------------------------------------------
    Case("exercise_5_6_first_turning_angle", {}, [TURB[1], round(TURB[1], 4)],
         [3.0, math.degrees(TURB[1]), -TURB[1], 0.5], [TURB[1]],
         [{"c": 0}, {"phi0": 0.0}, {"phi0": 4.0}, {"c": -0.5}]),
    Case("exercise_5_6_turning_angles", {}, [TURB[1:], TURB], [TURB[1:3], [-x for x in TURB[1:]]],
         TURB[1:], [{"n": 0}, {"n": 2.5}]),
    # 5.7 ---------------------------------------------------------------------------------
    Case("exercise_5_7_fixed_point_angle", {}, [math.asin(0.625 / 4), "asin(0.625/4)"],
         [math.asin(1 / 4), 0.625 / 4 * 2], [math.asin(0.625 / 4)],
         [{"v0": 0}, {"delta": -0.1}, {"omega0": 0}]),
    Case("exercise_5_7_fixed_point_type", {}, ["unstable focus", "unstable spiral"],
         ["stable focus", "unstable node", "saddle"], ["unstable focus"]),
    Case("exercise_5_7_detachment_threshold", {}, [4.01, 4 + 2 * 0.01 * 0.5],
         [4.0, 3.99, 1.0], [4.01]),
    # 5.8–5.11 ----------------------------------------------------------------------------
    Case("exercise_5_8_a_eta", {}, ["besselj(1, a)", "J1(a)", "jv(1, a)",
                                    lambda a: float(sp.besselj(1, a).evalf())],
         ["J0(a)", "sin(a)", "besselj(1, a) + a/1000"],
         [sp.besselj(1, A)], [{"f": 5}]),
    Case("exercise_5_8_cycle_amplitudes", {}, [[Z1[0], Z1[2]], "[3.83171, 10.1735]"],
         [list(Z1[:2]), [Z1[0]], [Z1[2], Z1[0]]], [Z1[0], Z1[2]],
         [{"count": 0}, {"f": "sin(y)"}]),
    Case("exercise_5_8_unstable_amplitude", {}, [Z1[1], 7.0156], [Z1[0], Z1[2]], [Z1[1]]),
    Case("exercise_5_9_a_eta", {}, ["a*(4 - a**2)/8", "a/2 - a^3/8"], ["a*(4 - a**2)/4",
                                                                       "a*(1 - a**2)"],
         [A * (4 - A**2) / 8]),
    Case("exercise_5_9_amplitude", {}, [2, 2.0, "2", "sqrt(4)"], [2 / math.sqrt(3), 1.0, 4.0],
         [2.0]),
    Case("exercise_5_10_a_eta", {}, ["-a*(4*a - 3*pi)/(6*pi)", "a/2 - 2*a**2/(3*pi)"],
         ["a/2 - 2*a**2/3", "a*(4*a - 3*pi)/(6*pi)"],
         [-A * (4 * A - 3 * sp.pi) / (6 * sp.pi)]),
    Case("exercise_5_10_amplitude", {}, [3 * math.pi / 4, "3*pi/4", "3π/4".replace("π", "*pi")],
         [1.0, math.pi / 2], [3 * math.pi / 4, 3 * sp.pi / 4]),
    Case("exercise_5_10_period", {}, [2 * math.pi, "2*pi"], [math.pi, 3 * math.pi / 4],
         [2 * math.pi, 2 * sp.pi], [{"mu": 0}]),
    Case("exercise_5_11_a_eta", {}, ["a/16*(8 - a**4)", "a/2 - a**5/16"],
         ["a/8*(8 - a**4)", "a*(4 - a**2)/8"], [A / 16 * (8 - A**4)]),
    Case("exercise_5_11_amplitude", {}, [8**0.25, "8**(1/4)", "8^(1/4)", "sqrt(2*sqrt(2))"],
         [2.0, 8**0.5], [8**0.25, sp.Integer(8) ** sp.Rational(1, 4)]),
    # 5.12 --------------------------------------------------------------------------------
    Case("exercise_5_12_folds", {}, [list(GOLD), ["(1 + sqrt(5))/2", "(1 - sqrt(5))/2"],
                                     "[1.618034, -0.618034]"],
         [list(LAND), [GOLD[1]], [1.0, -1.0]], list(GOLD), [{"phi": 1}]),
    Case("exercise_5_12_landings", {}, [list(LAND), [-1.736068, 2.736068], "[1/2 + sqrt(5), "
                                                                            "1/2 - sqrt(5)]"],
         [list(GOLD), [2.0, -2.0]], list(LAND)),
    Case("exercise_5_12_amplitude", {}, [LAND[0], 2.736], [2.0, GOLD[1]], [LAND[0]]),
    Case("exercise_5_12_period_coefficient", {}, [C512, "15/4 + 2*log(2) - log(19)"],
         [3 - 2 * math.log(2), 1.0], [C512]),
    Case("exercise_5_12_numerical_period", {}, [T_RELAX], [C512 * 10, 20.0], [T_RELAX],
         [{"mu": 0.0}]),
]

IDS = [str(c) for c in CASES]


def test_every_checker_has_a_case():
    covered = {c.checker for c in CASES}
    assert set(check.CHECKERS) == covered


@pytest.mark.parametrize("case", CASES, ids=IDS)
def test_right_answers_are_accepted(case):
    for answer in case.right:
        result = case.fn(answer, **case.params)
        assert result.correct, (answer, result)
        assert result.status == "correct" and result.hint == ""


# Every answer of the next three tests is also checked for a leak of the reference
# (``assert_no_leak``, defined with the leak detector below), on the same result, so that
# each checker runs each answer once.
@pytest.mark.parametrize("case", CASES, ids=IDS)
def test_wrong_answers_are_rejected_with_a_hint(case):
    for answer in case.wrong:
        result = case.fn(answer, **case.params)
        assert not result.correct, (answer, result)
        assert result.status == "wrong", (answer, result)
        assert result.hint, (answer, result)
        assert_no_leak(case, answer, result)


MALFORMED = ["2*", "(", "1 +* 2", "3 4", "[1, 2", "1,,2", "eps a", "sin", "@", "\x00"]


@pytest.mark.parametrize("case", CASES, ids=IDS)
def test_malformed_answers_are_unreadable(case):
    for answer in MALFORMED:
        result = case.fn(answer, **case.params)
        assert result.status == "unreadable", (answer, result)
        assert result.message.startswith("Could not read your answer"), result
        assert not result.correct
        assert_no_leak(case, answer, result)


def hostile_inputs(tmp_path) -> list[Any]:
    sentinel = tmp_path / "executed"
    return [
        f"__import__('pathlib').Path({str(sentinel)!r}).touch()",
        "__import__('os').system('echo hacked')",
        "().__class__.__bases__[0].__subclasses__()",
        "open('/etc/passwd').read()",
        "exec('x = 1')",
        "eval('1')",
        "lambda: 1",
        "(lambda x: x)(1)",
        "a.real",
        "[x for x in (1, 2)]",
        "9**9**9",
        "10**10**10",
        "(10**40)**64",
        "2**(2**70)",
        "'a'*10**9",
        "f'{1}'",
        "1 if 1 else 2",
        "x := 1",
        "1" + "+1" * 2000,
        "(" * 300 + "1" + ")" * 300,
        "-" * 400 + "1",
        "sin(" * 60 + "1" + ")" * 60,
        "1j",
        "besselj(10**9, 1)",
        "exp(exp(exp(100)))",
        "exp(exp(exp(exp(a))))",
        "cosh(cosh(cosh(cosh(9))))",
        "sin(10**31)",
        "__builtins__",
        "import os",
        object(),
        {"a": 1},
        b"1",
        1j,
        float("nan"),
        float("inf"),
        10**400,
        True,
        [[1, 2], 3],
        sp.Function("f")(sp.Symbol("a")),
        lambda: 1,
    ]


@pytest.mark.parametrize("case", CASES, ids=IDS)
def test_hostile_answers_are_refused_and_never_run(case, tmp_path):
    for answer in hostile_inputs(tmp_path):
        start = time.perf_counter()
        result = case.fn(answer, **case.params)  # must not raise
        assert time.perf_counter() - start < 2.0, answer
        assert not result.correct, (answer, result)
        assert result.status in ("unreadable", "wrong"), (answer, result)
        if isinstance(answer, str):
            assert result.status == "unreadable", (answer, result)
            assert "Could not read your answer" in result.message
        assert_no_leak(case, answer, result)
    assert not (tmp_path / "executed").exists()


@pytest.mark.parametrize("case", CASES, ids=IDS)
def test_no_answer_yet(case):
    for answer in (None, ..., "", "   "):
        result = case.fn(answer, **case.params)
        assert result.status == "no answer" and not result.correct
        assert "No answer yet" in result.message


@pytest.mark.parametrize("case", [c for c in CASES if c.bad_params], ids=str)
def test_bad_parameters_raise_value_error(case):
    for params in case.bad_params:
        with pytest.raises(ValueError):
            case.fn(None, **{**case.params, **params})


# -- the answer never leaks ---------------------------------------------------------------
def forbidden_patterns(ref: Any) -> list[re.Pattern]:
    """The reference in many formats; short ones must stand alone (not inside 10⁻⁴, x1)."""
    forms: set[str] = set()
    if isinstance(ref, str):
        forms.add(ref)
    elif isinstance(ref, sp.Basic) and ref.free_symbols:
        for e in {ref, sp.factor(ref), sp.expand(ref), sp.simplify(ref), sp.nsimplify(ref)}:
            for text in (sp.sstr(e), str(e), sp.latex(e)):
                forms.add(text.replace(" ", ""))
                forms.add(text.replace("epsilon", "eps").replace(" ", ""))
        for num in ref.atoms(sp.Rational):
            if num.q != 1:
                forms.update({f"{abs(num.p)}/{num.q}", f"{float(abs(num)):.4g}"})
    else:
        v = float(sp.N(ref)) if isinstance(ref, sp.Basic) else float(ref)
        if isinstance(ref, sp.Basic):
            forms.update({sp.sstr(ref).replace(" ", ""), sp.latex(ref).replace(" ", "")})
        for x in {v, abs(v)}:
            forms.update({repr(x), str(x)})
            forms.update(f"{x:.{n}f}" for n in range(1, 9))
            forms.update(f"{x:.{n}g}" for n in range(3, 13))
            forms.update(f"{x:.{n}e}" for n in range(2, 7))
            if x == round(x):
                forms.update({str(round(x)), f"{x:.1f}"})
    patterns = []
    for form in forms:
        if not form or form in ("-0", "0.0e+00"):
            continue
        digits = len(re.sub(r"\D", "", form).lstrip("0"))
        if len(form) >= 4 and (digits >= 3 or not re.fullmatch(r"[-+.\deE]+", form)):
            patterns.append(re.compile(re.escape(form)))
        else:
            patterns.append(re.compile(r"(?<![\w⁻])(?<!\d\.)" + re.escape(form) + r"(?!\w|\.\d)"))
    return patterns


def leaked(result: check.CheckResult, refs: list[Any],
           patterns: list[re.Pattern] | None = None) -> list[str]:
    text = f"{result.message}\n{result.hint}".replace(check.KIND_VOCABULARY, "")
    squeezed = re.sub(r"\s+", "", text)
    if patterns is None:
        patterns = [p for ref in refs for p in forbidden_patterns(ref)]
    return [p.pattern for p in patterns
            if p.search(text) or (len(p.pattern) > 6 and p.search(squeezed))]


_PATTERNS: dict[str, list[re.Pattern]] = {}


def assert_no_leak(case: Case, answer: Any, result: check.CheckResult) -> None:
    """A result that is not "correct" shows none of the case's references (patterns made
    once per case)."""
    if result.correct:
        return
    patterns = _PATTERNS.get(str(case))
    if patterns is None:
        patterns = _PATTERNS[str(case)] = [p for ref in case.refs
                                           for p in forbidden_patterns(ref)]
    hits = leaked(result, case.refs, patterns)
    assert not hits, (answer, result, hits)


@pytest.mark.parametrize("case", CASES, ids=IDS)
def test_wrong_or_unreadable_answers_never_reveal_the_reference(case):
    # the wrong, malformed and hostile answers are checked for leaks by their own tests
    # above (on the result those tests get); here the answers only this test gives
    for answer in [None, 123456.789, "12345.678", [123.0, 456.0], "q + w"]:
        assert_no_leak(case, answer, case.fn(answer, **case.params))


def test_the_leak_detector_detects_leaks():
    fake = check.CheckResult(False, "Not correct.", "The answer is 6.3116.", "wrong")
    assert leaked(fake, [T_QUAD])
    assert leaked(check.CheckResult(False, "It is 5.", "", "wrong"), [5])
    assert not leaked(check.CheckResult(False, "tolerance 10⁻⁴, see Eq. (5.3)", "", "wrong"),
                      [5, 4, 3])
    assert leaked(check.CheckResult(False, "", "try -21/256*eps**2*a**4", "wrong"),
                  [-sp.Rational(21, 256) * EPS**2 * A**4])


# -- specific behaviour -------------------------------------------------------------------
def test_hints_for_known_mistakes():
    assert "erratum" in check.exercise_5_1_equilibrium_angle(math.acos(0.5)).hint
    assert "radians" in check.exercise_5_1_equilibrium_angle(75.52248781407008).hint
    assert "series" in check.exercise_5_3_period(6.3094).hint
    assert "quadrature" in check.exercise_5_3_series_period(6.3116).hint
    assert "ε" in check.exercise_5_2_omega2("-21/256*a^4").hint
    assert "stable or unstable" in check.exercise_5_4_fixed_point_type("focus").hint
    assert "finally stays" in check.exercise_5_5_turning_points([S7, -S5, S3, -1]).hint
    assert "asymptotic" in check.exercise_5_12_numerical_period(C512 * 10).hint
    assert "one percent" in check.exercise_5_3_period(6.31).hint


def test_result_object_fields_and_text():
    r = check.exercise_5_3_period(6.312)
    assert (r.correct, r.status, r.hint) == (True, "correct", "") and bool(r)
    assert str(r).startswith("✓")
    w = check.exercise_5_3_period(7.0)
    assert str(w).startswith("✗") and "Hint:" in str(w) and not w


def test_instructor_can_change_parameters():
    for eps, x0 in ((0.2, 0.8), (-0.1, 0.5), (0.05, 2.0)):
        t = quadratic_period(eps, x0)
        assert check.exercise_5_3_period(t, eps=eps, x0=x0).correct
        assert not check.exercise_5_3_period(t * 1.001, eps=eps, x0=x0).correct
        e0 = x0**2 / 2 + eps * x0**3 / 3
        assert check.exercise_5_3_energy(e0, eps=eps, x0=x0).correct
    for omega in (1.5, 4.0):
        assert check.exercise_5_1_equilibrium_angle(math.acos(omega**-2), omega=omega).correct
    assert check.exercise_5_4_saddle_eigenvalues([-2 - S5, -2 + S5], delta=2.0).correct
    angles = turbulent_pendulum_angles(0.25, 2.0, 3)
    assert check.exercise_5_6_turning_angles(angles[1:], c=0.25, phi0=2.0, n=3).correct


def test_braking_zone_bookkeeping_by_hand():
    # k = 1, f = 0.1, w = 1, from -2: E0 = 2; first crossing costs 0.2 -> x1 = sqrt(3.6)
    x1 = math.sqrt(2 * (2 - 0.2))
    r = check.exercise_5_5_turning_points([x1], k=1.0, f=0.1, half_width=1.0, x0=-2.0)
    assert r.status == "wrong" and "number of entries" in r.hint
    assert check.exercise_5_5_half_vibrations(0, x0=0.3).correct  # sticks at once


def test_braking_zone_agrees_with_the_simulation_module():
    nonsmooth = pytest.importorskip("oscillators.models.friction")
    if not hasattr(nonsmooth, "braking_zone_turning_points"):
        pytest.skip("oscillators.models.friction has no braking_zone_turning_points")
    rng = np.random.default_rng(5)
    for _ in range(25):
        k, f, w = rng.uniform(0.5, 3), rng.uniform(0.1, 2), rng.uniform(0.2, 2)
        x0 = rng.choice([-1, 1]) * rng.uniform(0.01, 8)
        seq = nonsmooth.braking_zone_turning_points(x0, k=k, f=f, half_width=w)
        assert check.exercise_5_5_turning_points(list(seq.turning_points), k=k, f=f,
                                                 half_width=w, x0=x0).correct
        assert check.exercise_5_5_half_vibrations(seq.half_vibrations, k=k, f=f,
                                                  half_width=w, x0=x0).correct


@pytest.mark.parametrize("text, expected", [
    ("0.375*eps*a^2", sp.Rational(3, 8) * sp.Symbol("epsilon", real=True)
     * sp.Symbol("a", positive=True) ** 2),
    ("3*pi/4", 3 * sp.pi / 4),
    ("2 × 3 − 1", sp.Integer(5)),
    ("a²", sp.Symbol("a", positive=True) ** 2),
])
def test_read_formula(text, expected):
    assert sp.simplify(check.read_formula(text, ["eps", "a"]) - expected) == 0


@pytest.mark.parametrize("text", ["__import__('os')", "a.b", "lambda: 0", "9**9**9", "x" * 600,
                                  "y + 1", "1/0", "[1, 2]", "sin(1, 2)", "'s'"])
def test_read_formula_refuses(text):
    with pytest.raises(ValueError, match="could not read the formula"):
        check.read_formula(text, ["a"])


def test_read_formula_bad_arguments():
    with pytest.raises(ValueError):
        check.read_formula("a", ["b"])
    with pytest.raises(ValueError):
        check.read_formula(3, ["a"])


# -- the registry -------------------------------------------------------------------------
def test_registry_covers_every_exercise():
    assert sorted(check.QUESTIONS, key=lambda k: int(k.split(".")[1])) == [
        f"5.{n}" for n in range(1, 13)]
    for exercise, questions in check.QUESTIONS.items():
        assert questions
        keys = [q.key for q in questions]
        assert len(keys) == len(set(keys))
        for q in questions:
            assert q.exercise == exercise and q.checker in check.CHECKERS
            assert q.prompt and q.answer_format
            assert "{{" not in q.text()
            assert q.check(None).status == "no answer"
            call = q.call()
            tree = compile(call, "<call>", "eval", flags=0x400)  # PyCF_ONLY_AST
            assert isinstance(tree.body, __import__("ast").Call)
            assert call.startswith(f"osc.check.{q.checker}(answer")


def test_registry_questions_accept_their_right_answers():
    right = {("5.3", "period"): 6.312, ("5.5", "half-vibrations"): 5,
             ("5.9", "amplitude"): 2.0, ("5.11", "amplitude"): "8^(1/4)"}
    for (ex, key), answer in right.items():
        q = next(q for q in check.QUESTIONS[ex] if q.key == key)
        assert q.check(answer).correct


def test_question_with_params():
    q = check.QUESTIONS["5.3"][2]
    q2 = q.with_params(eps=0.2)
    assert q2.params["eps"] == 0.2 and q.params["eps"] == 0.1
    assert "0.2" in q2.text() and "eps=0.2" in q2.call()
    with pytest.raises(ValueError):
        q.with_params(omega=3)
