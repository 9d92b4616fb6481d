"""The bad-input sweep (issue #19): every public function, each parameter, each kind of bad value.

Every public callable (the curated ``osc`` names, ``osc.check``, ``osc.explorers``) is called
with valid arguments except ONE parameter, which gets each of the probe's bad values: None,
NaN, +/-inf, 0, a negative number, 1e300, True, ``"0.5"``, ``[]`` and a raising callable
(:data:`sweep_cases.BAD`). Each call runs under a time limit (an interval timer: a hang
fails the case), and must either

- raise ``ValueError`` or ``TypeError`` whose message names the parameter, or
- return a result without a NaN or an infinity in it, where the value is admissible.

Admissible are: 0, a negative number and 1e300 where they are values of the parameter
(zero damping, a negative coefficient, a large but meaningful number; results must still
be finite), and the few other cases of :data:`ADMISSIBLE`, each with its reason. The
checkers' answers have their own sweep: a checker never raises because of an answer.
One test per function runs all of its cases and lists every case that fails (as one test
item per case, pytest's own bookkeeping of the 3,671 items cost more than the calls).
``python tests/sweep_cases.py [name ...]`` prints every outcome with its time.
"""

from __future__ import annotations

import inspect
import signal
import time

import matplotlib
import pytest
import sweep_cases as sc

import oscillators as osc
from oscillators.teaching import check

matplotlib.use("Agg")

FUNCTIONS = sc.functions()

#: Values that may be admissible (a result is then required to be finite).
SOFT = {"zero", "negative", "huge"}

#: The other admissible cases, with the reason. ``None`` is also admissible wherever it is
#: the parameter's default (it means "choose for me").
ADMISSIBLE: dict[tuple[str, str, str], str] = {
    **{(fn, p, "str"): '"0.5" is the formula 0.5 (a constant), a valid formula'
       for fn, p in [("averaging", "f"), ("lienard_conditions", "f"), ("lienard_conditions", "g"),
                     ("lindstedt", "g"), ("variational", "g"), ("read_formula", "text"),
                     ("exercise_5_2_omega", "g"), ("exercise_5_2_omega2", "g"),
                     ("exercise_5_2_period", "g"), ("exercise_5_3_omega1", "g"),
                     ("exercise_5_3_omega2", "g"), ("exercise_5_3_x1", "g"),
                     ("exercise_5_8_a_eta", "f"), ("exercise_5_9_a_eta", "f"),
                     ("exercise_5_10_a_eta", "f"), ("exercise_5_11_a_eta", "f"),
                     ("envelope_explorer", "f")]},
    **{(fn, p, "True"): "a boolean option"
       for fn, p in [("limit_cycle", "symmetric"), ("limit_cycles", "symmetric"),
                     ("return_map", "half"), ("simulate", "dense")]},
    ("simulate", "events", "list"): "no events",
    ("simulate", "max_step", "+inf"): "the default: no limit on the step",
    ("simulate", "n_points", "None"): "documented: the solver's own steps",
}

#: Errors that rightly name another parameter than the bad one.
NAMED_OTHERWISE: dict[tuple[str, str, str], str] = {
    # no variables allowed, so the formula "a + 1" is what is wrong
    ("read_formula", "variables", "list"): "unknown name 'a'",
}


def _default_is_none(name: str, param: str) -> bool:
    return inspect.signature(FUNCTIONS[name]).parameters[param].default is None


def _invoke(name: str, kwargs: dict) -> tuple:
    fn = FUNCTIONS[name]
    if name.endswith("_explorer"):
        from oscillators.teaching._explorer import headless

        return sc.call_limited(lambda **kw: headless(fn, **kw), kwargs)
    return sc.call_limited(fn, kwargs)


def _refusal_or_finite(name: str, param: str, bad: str) -> str | None:
    """What is wrong with the call of ``name`` with ``param`` = the bad value, or None."""
    kwargs = sc.base(name, param)
    kwargs[param] = sc.BAD[bad]
    result, exc, _ = _invoke(name, kwargs)
    if isinstance(exc, sc.Hang):
        return f"{name}({param}={bad}) did not return within {sc.TIME_LIMIT} s"
    if exc is None:
        admissible = (bad in SOFT or (name, param, bad) in ADMISSIBLE
                      or (bad == "None" and _default_is_none(name, param)))
        if not admissible:
            return f"{name}({param}={bad}) was accepted, not refused"
        where = sc.non_finite(result)
        if where is not None:
            return f"{name}({param}={bad}) gave a non-finite result: {where}"
        return None
    if not isinstance(exc, (ValueError, TypeError)):
        return f"{name}({param}={bad}) raised {type(exc).__name__}: {exc}"
    named = NAMED_OTHERWISE.get((name, param, bad), param)
    if named not in str(exc):
        return f"{name}({param}={bad}): the message does not name it: {exc}"
    return None


#: The cases (parameter, bad value) of each function.
BY_FUNCTION: dict[str, list[tuple[str, str]]] = {}
for _name, _param, _bad in sc.cases():
    BY_FUNCTION.setdefault(_name, []).append((_param, _bad))


@pytest.mark.parametrize("name", BY_FUNCTION)
def test_bad_value_is_refused_by_name_or_gives_a_finite_result(name: str) -> None:
    failures = [f for param, bad in BY_FUNCTION[name]
                if (f := _refusal_or_finite(name, param, bad)) is not None]
    assert not failures, "\n".join(failures)


def _answer_problem(name: str, bad: str) -> str | None:
    """What is wrong with the checker ``name``'s result for the bad answer, or None."""
    result, exc, _ = sc.call_limited(FUNCTIONS[name], {"answer": sc.BAD_ANSWERS[bad]})
    if exc is not None:
        return f"{name}(answer={bad}) raised {type(exc).__name__}: {exc}"
    if not (isinstance(result, check.CheckResult)
            and result.status in ("correct", "wrong", "unreadable", "no answer")
            and result.message):
        return f"{name}(answer={bad}) gave {result!r}"
    return None


@pytest.mark.parametrize("name", sorted({n for n, _ in sc.answer_cases()}))
def test_a_checker_never_raises_because_of_an_answer(name: str) -> None:
    failures = [f for n, bad in sc.answer_cases() if n == name
                if (f := _answer_problem(name, bad)) is not None]
    assert not failures, "\n".join(failures)


def test_the_sweep_covers_every_public_function() -> None:
    swept = {name for name, _, _ in sc.cases()}
    public = {n for n in osc.__all__ if inspect.isfunction(getattr(osc, n))} - {"harmonic"}
    assert public <= swept
    assert {n for n in check.__all__ if n.startswith("exercise_")} <= swept
    assert set(osc.explorers.__all__) <= swept


def test_the_time_limit_catches_an_endless_loop() -> None:
    def endless() -> None:
        while True:
            pass

    _, exc, seconds = sc.call_limited(endless, {}, seconds=0.2)
    assert isinstance(exc, sc.Hang) and seconds < 5


def test_a_checker_keeps_a_callers_time_limit() -> None:
    # the checkers time a student's callable with their own timer; the caller's goes on
    signal.setitimer(signal.ITIMER_REAL, 30.0)
    try:
        start = time.monotonic()
        check.exercise_5_9_a_eta(lambda a: a)
        left, _ = signal.getitimer(signal.ITIMER_REAL)
        assert 0 < left <= 30.0 - (time.monotonic() - start) + 1e-3
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)


def test_the_non_finite_finder_finds() -> None:
    assert sc.non_finite(osc.duffing_exact(0.5, 1.0)) is None
    assert sc.non_finite({"a": [1.0, float("nan")]}) == "[0]: [1]: nan"
    assert "accel" in sc.non_finite(osc.System("nan", lambda x, v: x * float("nan")))
