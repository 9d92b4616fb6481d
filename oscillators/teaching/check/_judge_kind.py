"""Judge the type of a fixed point given in words ("stable focus", "saddle", ...)."""

from __future__ import annotations

import re
from typing import Any

from oscillators.teaching.check._judge import guarded
from oscillators.teaching.check._result import CheckResult, Unreadable, correct_result, wrong_result

__all__ = []

KIND_VOCABULARY = (
    "Name the type in words: node, focus (spiral), saddle or centre, with 'stable' or "
    "'unstable' for nodes and foci."
)


def _read_kind(answer: Any) -> str:
    if not isinstance(answer, str) or len(answer) > 100:
        raise Unreadable("give the type as a short text")
    text = re.sub(r"[^a-z ]", " ", answer.lower())
    words = [w for w in text.split() if w not in ("a", "an", "the", "point", "fixed", "is",
                                                  "asymptotically", "linearly", "equilibrium")]
    swap = {"center": "centre", "spiral": "focus",
            "attracting": "stable", "repelling": "unstable", "repulsive": "unstable"}
    words = [swap.get(w, w) for w in words]
    if words in (["stable"], ["unstable"]) or not words:
        raise Unreadable("say which kind of fixed point it is")
    text = " ".join(words)
    if text in ("saddle", "centre", "degenerate"):
        return text
    if text in ("node", "focus"):
        return text  # stability missing: judged as wrong with a hint
    if text in ("stable node", "unstable node", "stable focus", "unstable focus"):
        return text
    if text in ("stable nodal", "unstable nodal"):
        return text.replace("nodal", "node")
    raise Unreadable("this is not a type of fixed point")


@guarded
def judge_kind(answer: Any, reference: str, *, hint: str) -> CheckResult:
    kind = _read_kind(answer)
    if kind == reference:
        return correct_result(f"Correct: {kind}.")
    if kind in ("node", "focus"):
        return wrong_result("Say also whether it is stable or unstable. " + hint)
    return wrong_result(hint)
