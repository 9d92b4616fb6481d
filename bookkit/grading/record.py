"""One row of the gradebook (:class:`Record`) and the statuses a row can have."""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass
from typing import Any

__all__ = ["COLUMNS", "Record", "Status", "answer_text"]


class Status:
    """The statuses of a gradebook row: a question's verdict, or what is wrong with a file.

    Examples
    --------
    >>> Status.CORRECT, Status.BAD_SIGNATURE
    ('correct', 'signature mismatch')
    """

    CORRECT = "correct"
    WRONG = "wrong"
    UNREADABLE = "unreadable"
    MISSING = "missing answer"
    CRASHED = "crashed"
    TIMEOUT = "timeout"
    DIED = "kernel died"
    CHECKER_ERROR = "checker error"
    NOT_NOTEBOOK = "not a notebook"
    NO_STAMP = "no variant stamp"
    BAD_SIGNATURE = "signature mismatch"
    OTHER_STUDENT = "other student's variant"
    DUPLICATE = "duplicate"
    UNKNOWN_STUDENT = "unknown student"
    UNKNOWN_EXERCISE = "unknown exercise"
    GRADER_ERROR = "grader error"


#: The gradebook's columns, in order (the first six are the ones an instructor sorts by).
COLUMNS = ("student", "exercise", "question", "points", "status", "message", "answer", "hint",
           "file")


@dataclass(frozen=True)
class Record:
    """One gradebook row: a question of a submission, or a file that could not be graded.

    ``question`` is empty for a row about the whole file. ``answer`` is the student's answer
    as JSON text (empty if none was read); ``hint`` the checker's hint, never the answer.

    Examples
    --------
    >>> r = Record(file="s01/exercise-5-03.ipynb", student="s01", exercise="5.3",
    ...            question="period", points=1, status=Status.CORRECT, message="Correct.")
    >>> r.row()["points"], r.row()["hint"]
    (1, '')
    """

    file: str
    student: str
    exercise: str = ""
    question: str = ""
    points: int = 0
    status: str = ""
    message: str = ""
    answer: str = ""
    hint: str = ""

    def row(self) -> dict[str, Any]:
        """The record as a dict of the gradebook's columns."""
        return asdict(self)


def answer_text(value: Any) -> str:
    """An answer as the gradebook shows it (JSON; empty for no answer).

    Examples
    --------
    >>> answer_text(6.3), answer_text("3*pi/4"), answer_text(None)
    ('6.3', '"3*pi/4"', '')
    """
    return "" if value is None else json.dumps(value, ensure_ascii=False)
