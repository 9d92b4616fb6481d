"""The numbers of an exercise statement, restated with a course's or a student's values.

An exercise directive states its numbers in prose and math (``Take $\\varepsilon = 0.1$``);
the checkers of the student edition may use other values (``--set`` for a course, or each
student's variant, :mod:`bookkit.grading.variants`). Each number that a variant may change
is declared here once, as the exact text the statement prints and the same text with a slot
for the value (:data:`SPOTS`), or as a parameter the statement does not print, with the
reason (:data:`NOT_STATED`); a test holds every parameter with a declared range to one of
the two and every spot to one occurrence in its statement, so an edited statement fails the
test instead of keeping the textbook's number silently (and, built anyway, its questions
say that their values differ from the statement). A plain text replacement, not a
template language: the full edition's statement stays the textbook's, written as it reads.

Examples
--------
>>> text = "Take $\\\\varepsilon = 0.1$ and release it from rest at $x(0) = 1$."
>>> restated, stated = restate(text, "5.3", {"eps": 0.12, "x0": 1.0})
>>> restated, sorted(stated)
('Take $\\\\varepsilon = 0.12$ and release it from rest at $x(0) = 1$.', ['eps', 'x0'])
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from oscillators.teaching import check

__all__ = ["NOT_STATED", "SPOTS", "Spot", "restate", "restate_statement", "stated_values"]


@dataclass(frozen=True)
class Spot:
    """Where a statement prints one parameter: the text as printed, the same text with a
    slot for the value, and the textbook's value in short (for the statement's reference).

    Examples
    --------
    >>> Spot("for $c = 1/2$", "for $c = {}$", "$c = 1/2$").with_value(0.55)
    'for $c = 0.55$'
    """

    printed: str
    template: str
    textbook: str

    def with_value(self, value: float) -> str:
        return self.template.format(f"{value:g}")


SPOTS: dict[str, dict[str, Spot]] = {
    "5.3": {"eps": Spot(r"$\varepsilon = 0.1$", r"$\varepsilon = {}$", r"$\varepsilon = 0.1$"),
            "x0": Spot("$x(0) = 1$", "$x(0) = {}$", "$x(0) = 1$")},
    "5.5": {"k": Spot("($k = 2$ N/cm)", "($k = {}$ N/cm)", "$k = 2$ N/cm"),
            "f": Spot("friction force of 1 N", "friction force of {} N", "a friction force of 1 N"),
            "x0": Spot("at $x = -3$ cm", "at $x = {}$ cm", "$x(0) = -3$ cm")},
    "5.6": {"c": Spot("for $c = 1/2$", "for $c = {}$", "$c = 1/2$")},
}

NOT_STATED: dict[tuple[str, str], str] = {
    ("5.1", "omega"): "the statement keeps the spin rate symbolic; the questions give it",
    ("5.4", "delta"): "the statement asks for every damping; each question names its own",
    ("5.6", "phi0"): "the statement releases the pendulum from rest; the questions give where",
    ("5.7", "v0"): "the statement keeps the belt speed symbolic; the questions give it",
    ("5.7", "delta"): "the statement keeps the damping symbolic; the questions give it",
}


def restate(text: str, exercise: str, values: Mapping[str, float]) -> tuple[str, set[str]]:
    """``text`` with the declared spots of ``values`` restated, and the names restated.

    A parameter whose spot ``text`` does not print (a statement edited since, or another
    notebook's) is left out of the names, so that its question still says that its value
    differs from the statement.

    Examples
    --------
    >>> restate("braked by a constant friction force of 1 N", "5.5", {"f": 1.25})
    ('braked by a constant friction force of 1.25 N', {'f'})
    >>> restate("braked by a friction force of one newton", "5.5", {"f": 1.25})[1]
    set()
    """
    stated: set[str] = set()
    for name, value in values.items():
        spot = SPOTS.get(exercise, {}).get(name)
        if spot is not None and spot.printed in text:
            text = text.replace(spot.printed, spot.with_value(value))
            stated.add(name)
    return text, stated


def stated_values(questions: Sequence[check.Question],
                  changed: Mapping[str, Mapping[str, Any]] | None) -> dict[str, float]:
    """The changed parameters one value serves in the statement: those every question that
    uses them changed to the same value.

    Examples
    --------
    >>> qs = check.QUESTIONS["5.3"]
    >>> stated_values(qs, {q.key: {"eps": 0.12} for q in qs if "eps" in q.params})
    {'eps': 0.12}
    >>> stated_values(qs, {"period": {"eps": 0.12}})  # one question only: the note says it
    {}
    """
    changed = changed or {}
    out: dict[str, float] = {}
    names = {name for per in changed.values() for name in per}
    for name in sorted(names):
        users = [q for q in questions if name in q.params]
        given = {repr(changed.get(q.key, {}).get(name)) for q in users}
        if len(given) == 1 and all(name in changed.get(q.key, {}) for q in users):
            out[name] = changed[users[0].key][name]
    return out


_EXERCISE = re.compile(r"^`{3,}\{exercise\}", re.M)


def restate_statement(cells: Sequence[dict[str, Any]], exercise: str,
                      questions: Sequence[check.Question],
                      changed: Mapping[str, Mapping[str, Any]] | None,
                      ) -> tuple[list[dict[str, Any]], set[str]]:
    """``cells`` with the exercise directive restated (a new cell), and the changed
    parameters the statement now agrees with: those restated and those it does not print
    (``cells`` and their dicts are left unchanged).

    The statement's closing reference ``(Textbook Exercise 5.N.)`` then says that the
    numbers are the course's and which the textbook prints, since the textbook's printed
    results no longer apply.

    Examples
    --------
    >>> from bookkit.notebooks import markdown_cell
    >>> cells = [markdown_cell("````{exercise}\\n:label: ex-5-6\\n\\nDraw it for $c = 1/2$."
    ...                        "\\n\\n(Textbook Exercise 5.6.)\\n````")]
    >>> qs = check.QUESTIONS["5.6"]
    >>> new, agree = restate_statement(cells, "5.6", qs, {q.key: {"c": 0.6} for q in qs})
    >>> agree, new[0]["source"].splitlines()[3]
    ({'c'}, 'Draw it for $c = 0.6$.')
    >>> print(new[0]["source"].splitlines()[-2])
    (Textbook Exercise 5.6, with this course's numbers; the textbook's: $c = 1/2$.)
    """
    values = stated_values(questions, changed)
    out: list[dict[str, Any]] = []
    stated: set[str] = set()
    for cell in cells:
        text = "".join(cell.get("source", ""))
        if values and cell.get("cell_type") == "markdown" and _EXERCISE.search(text):
            text, stated = restate(text, exercise, values)
            if stated:
                was = ", ".join(s.textbook for n, s in SPOTS[exercise].items() if n in stated)
                text = text.replace(f"(Textbook Exercise {exercise}.)",
                                    f"(Textbook Exercise {exercise}, with this course's "
                                    f"numbers; the textbook's: {was}.)")
            cell = {**cell, "source": text}
        out.append(cell)
    unprinted = {name for per in (changed or {}).values() for name in per
                 if name not in SPOTS.get(exercise, {})}
    return out, stated | unprinted
