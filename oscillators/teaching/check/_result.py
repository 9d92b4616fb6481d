"""The verdict on an answer: :class:`CheckResult` and the ways to build one."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

__all__ = []

@dataclass(frozen=True)
class CheckResult:
    """The verdict on one answer.

    Attributes
    ----------
    correct : bool
        True when the answer matches the reference within the stated tolerance.
    message : str
        What was found (for a wrong answer it never contains the reference).
    hint : str
        A pointer for a wrong or unreadable answer (never the answer itself); empty when
        correct.
    status : str
        ``"correct"``, ``"wrong"``, ``"no answer"`` (``None``/``...``) or ``"unreadable"``.

    Examples
    --------
    >>> r = CheckResult(False, "Not correct.", "Look at the energy.", "wrong")
    >>> print(r)
    ✗ Not correct.
    Hint: Look at the energy.
    >>> bool(r)
    False
    """

    correct: bool
    message: str
    hint: str = ""
    status: str = "wrong"

    def __bool__(self) -> bool:
        return self.correct

    def __str__(self) -> str:
        mark = {"correct": "✓ ", "wrong": "✗ "}.get(self.status, "")
        text = mark + self.message
        return text + (f"\nHint: {self.hint}" if self.hint else "")


class Unreadable(Exception):
    """The answer could not be read (the text says why)."""


def correct_result(message: str) -> CheckResult:
    return CheckResult(True, message, "", "correct")


def wrong_result(hint: str, message: str = "Not correct.") -> CheckResult:
    return CheckResult(False, message, hint, "wrong")


def unreadable_result(reason: str, hint: str) -> CheckResult:
    return CheckResult(False, f"Could not read your answer: {reason}.", hint, "unreadable")


NO_ANSWER = CheckResult(
    False,
    "No answer yet: replace None by your answer in the cell above, run it, then run this "
    "cell again.",
    "",
    "no answer",
)


def is_no_answer(answer: Any) -> bool:
    if answer is None or answer is Ellipsis:
        return True
    return isinstance(answer, str) and answer.strip() in ("", "...")


def tolerance_text(rtol: float) -> str:
    """A tolerance in words-and-superscripts (no bare digits that could look like answers)."""
    exponent = math.log10(rtol)
    if abs(exponent - round(exponent)) < 1e-9:
        sup = str(round(exponent)).translate(str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹"))
        return f"10{sup}"
    return f"{rtol:.0e}"
