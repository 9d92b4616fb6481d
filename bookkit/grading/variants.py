"""Per-student variants: each exercise's parameters drawn from the course secret.

For a student and an exercise the seed is ``HMAC-SHA256(secret, "student|exercise")``; each
parameter then takes the value of index ``SHA-256(seed | name | range) mod count`` of the
range its checker declares (:meth:`oscillators.teaching.check.Question.ranges`). Hashes
rather than a pseudo-random generator, because a generator's stream may change between
library versions and the same roster and secret must give the same numbers next year.
Questions of an exercise that declare the same parameter with the same range share its
value (the four questions of Exercise 5.3 use one ``eps`` and one ``x0``); a parameter set
with ``--set`` for the course is kept as set.
"""

from __future__ import annotations

import hashlib
import hmac
from collections.abc import Collection, Mapping, Sequence
from typing import Any

from oscillators.teaching import check

__all__ = ["draw_variant", "student_registry", "variant_seed"]

Registry = Mapping[str, Sequence[check.Question]]


def variant_seed(secret: bytes, student: str, exercise: str) -> bytes:
    """The seed of one student's variant of one exercise (32 bytes).

    Examples
    --------
    >>> variant_seed(b"k" * 16, "s01", "5.3") == variant_seed(b"k" * 16, "s01", "5.3")
    True
    >>> variant_seed(b"k" * 16, "s01", "5.3") == variant_seed(b"k" * 16, "s02", "5.3")
    False
    """
    return hmac.new(secret, f"{student}|{exercise}".encode(), hashlib.sha256).digest()


def draw_variant(secret: bytes, student: str, exercise: str,
                 questions: Sequence[check.Question],
                 fixed: Collection[str] = ()) -> dict[str, dict[str, float]]:
    """The drawn parameters of one exercise: question key -> parameter -> value.

    Only questions whose checkers declare ranges appear; parameters named in ``fixed`` are
    left as registered.

    Examples
    --------
    >>> drawn = draw_variant(b"k" * 16, "s01", "5.3", check.QUESTIONS["5.3"])
    >>> sorted(drawn), sorted(drawn["period"])
    (['energy', 'period', 'series-period', 'turning-point'], ['eps', 'x0'])
    >>> drawn["period"] == drawn["energy"]
    True
    """
    seed = variant_seed(secret, student, exercise)
    values: dict[tuple[str, check.Range], float] = {}
    drawn: dict[str, dict[str, float]] = {}
    for q in questions:
        for name, rng in q.ranges().items():
            if name in fixed:
                continue
            group = (name, rng)
            if group not in values:
                tag = f"|{name}|{rng.low!r}|{rng.high!r}|{rng.step!r}".encode()
                index = int.from_bytes(hashlib.sha256(seed + tag).digest(), "big") % rng.count
                values[group] = rng.value(index)
            drawn.setdefault(q.key, {})[name] = values[group]
    return drawn


def student_registry(
    secret: bytes, student: str, registry: Registry | None = None,
    changed: Mapping[str, Mapping[str, Mapping[str, Any]]] | None = None,
) -> tuple[dict[str, list[check.Question]], dict[str, dict[str, dict[str, Any]]]]:
    """One student's registry and the parameters that differ from the exercise statements.

    ``registry``/``changed`` are the course's (after ``--set``,
    :func:`bookkit.answers.apply_settings`); the result has the same form, for
    :func:`bookkit.student.student_notebook`, which shows the changed values in the
    question cells.

    Examples
    --------
    >>> reg, changed = student_registry(b"k" * 16, "s01")
    >>> reg["5.3"][2].params, changed["5.3"]["period"]
    ({'eps': 0.11, 'x0': 1.15}, {'eps': 0.11, 'x0': 1.15})
    >>> "5.2" in changed  # its checkers take formulas, not numbers: no variant
    False
    """
    source = check.QUESTIONS if registry is None else registry
    changed = changed or {}
    out_registry: dict[str, list[check.Question]] = {}
    out_changed: dict[str, dict[str, dict[str, Any]]] = {
        ex: {k: dict(v) for k, v in per.items()} for ex, per in changed.items()}
    for exercise, questions in source.items():
        fixed = {name for per in changed.get(exercise, {}).values() for name in per}
        drawn = draw_variant(secret, student, exercise, questions, fixed)
        out_registry[exercise] = [q.with_params(**drawn[q.key]) if q.key in drawn else q
                                  for q in questions]
        defaults = {q.key: q.params for q in questions}
        for key, params in drawn.items():
            differ = {k: v for k, v in params.items() if defaults[key].get(k) != v}
            if differ:  # the question cells point out the values that differ
                out_changed.setdefault(exercise, {}).setdefault(key, {}).update(differ)
    return out_registry, out_changed
