"""The parameter ranges a checker declares valid for per-student variants.

A checker whose exercise has numeric parameters declares, next to its definition, the
ranges from which an instructor's tool may draw other values (:func:`variants`): ranges in
which the exercise keeps its regime (a closed orbit, an under- or overdamped pendulum, a
self-exciting Froude pendulum, ...) and the checker's tolerances still separate the right
answer from the usual wrong ones. It also names the reference answer for any values in
those ranges, computed with the package, so that a test can show that every variant's
reference passes its own checker. Nothing here draws values: the drawing (seeded by a
course secret) belongs to the book's tooling (``bookkit.grading``).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

__all__ = []


@dataclass(frozen=True)
class Range:
    """The values ``low, low + step, ..., high`` a parameter may take in a variant.

    Values are multiples of ``step`` (rounded to its decimals), so that a statement shows
    short numbers such as ``0.12``.

    Examples
    --------
    >>> r = Range(0.08, 0.16, 0.01)
    >>> r.count, r.value(4), r.contains(0.12), r.contains(0.125)
    (9, 0.12, True, False)
    """

    low: float
    high: float
    step: float

    def __post_init__(self) -> None:
        if not (math.isfinite(self.low) and math.isfinite(self.high) and self.step > 0
                and self.high >= self.low):
            raise ValueError(f"Range needs finite low <= high and step > 0, got {self}")

    @property
    def decimals(self) -> int:
        return max(0, -math.floor(math.log10(self.step) + 1e-9))

    @property
    def count(self) -> int:
        return round((self.high - self.low) / self.step) + 1

    def value(self, i: int) -> float:
        """The ``i``-th value (0 <= i < count)."""
        if not 0 <= i < self.count:
            raise ValueError(f"i must lie in [0, {self.count}), got {i}")
        return round(self.low + i * self.step, self.decimals)

    def contains(self, x: float) -> bool:
        """Whether ``x`` is one of the values of the range."""
        i = round((x - self.low) / self.step)
        return 0 <= i < self.count and abs(self.value(i) - x) <= 1e-12 * max(1.0, abs(x))


Ranges = Mapping[str, Range]


@dataclass(frozen=True)
class Variants:
    """What one checker declares: its valid ranges and its reference answer.

    ``ranges(params)`` gives, for a question's registered parameters, the ranges of the
    parameters a variant may change (a function, since the regime can depend on the
    question: the underdamped and the overdamped questions of Exercise 5.4 use the same
    checker); ``reference(**params)`` gives the right answer, as a student would type it.

    Examples
    --------
    >>> v = Variants(lambda p: {"eps": Range(0.1, 0.2, 0.1)}, lambda eps: 2 * eps)
    >>> v.ranges({"eps": 0.1})["eps"].count, v.reference(eps=0.2)
    (2, 0.4)
    """

    ranges: Callable[[Mapping[str, Any]], Ranges]
    reference: Callable[..., Any]


#: Checker name -> its declaration (filled by :func:`variants` as the modules load).
VARIANTS: dict[str, Variants] = {}


def variants(ranges: Ranges | Callable[[Mapping[str, Any]], Ranges],
             reference: Callable[..., Any]) -> Callable[[Callable], Callable]:
    """Decorator: declare the variant ranges and the reference answer of a checker.

    Examples
    --------
    >>> @variants({"x": Range(1.0, 2.0, 0.5)}, reference=lambda x: x)
    ... def exercise_0_0_demo(answer, x=1.0): ...
    >>> VARIANTS.pop("exercise_0_0_demo").ranges({})["x"].count
    3
    """
    fixed = ranges if callable(ranges) else (lambda params, r=dict(ranges): r)

    def mark(checker: Callable) -> Callable:
        VARIANTS[checker.__name__] = Variants(fixed, reference)
        return checker

    return mark
