"""The course roster: one row per student, an id and optionally a name (CSV).

The standard library's :mod:`csv` reads the file; this module only says what a valid
roster is: ids that are safe as folder names, no id twice, nothing else in a row.
"""

from __future__ import annotations

import csv
import re
from dataclasses import dataclass
from pathlib import Path

__all__ = ["Student", "read_roster"]

#: An id is used as a folder name and matched against submitted file names.
ID_PATTERN = re.compile(r"[A-Za-z0-9][A-Za-z0-9._-]{0,63}")


@dataclass(frozen=True)
class Student:
    """One student of the roster.

    Examples
    --------
    >>> Student(id="s01", name="Ada Lovelace")
    Student(id='s01', name='Ada Lovelace')
    """

    id: str
    name: str = ""


def read_roster(path: str | Path) -> list[Student]:
    """The students of a roster CSV: ``id[,name]`` per row, an optional header ``id,name``.

    Raises
    ------
    ValueError
        For a missing or empty file, an id that is not 1-64 letters, digits, ``.``, ``_``
        or ``-`` (starting with a letter or digit), a duplicate id, or more than two columns.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> p = pathlib.Path(tempfile.mkdtemp()) / "roster.csv"
    >>> _ = p.write_text("id,name\\ns01,Ada\\ns02\\n")
    >>> [s.id for s in read_roster(p)]
    ['s01', 's02']
    """
    path = Path(path)
    if not path.is_file():
        raise ValueError(f"roster {path} is not a file")
    students: list[Student] = []
    seen: set[str] = set()
    with path.open(newline="", encoding="utf-8-sig") as handle:
        for line, row in enumerate(csv.reader(handle), start=1):
            cells = [c.strip() for c in row]
            if not any(cells):
                continue
            if line == 1 and cells[0].lower() in ("id", "student", "student id"):
                continue
            if len(cells) > 2:
                raise ValueError(f"roster {path}, line {line}: expected id[,name], got {row!r}")
            sid, name = cells[0], (cells[1] if len(cells) > 1 else "")
            if not ID_PATTERN.fullmatch(sid):
                raise ValueError(f"roster {path}, line {line}: id {sid!r} must be 1-64 letters, "
                                 "digits, '.', '_' or '-', starting with a letter or digit")
            if sid in seen:
                raise ValueError(f"roster {path}, line {line}: id {sid!r} appears twice")
            seen.add(sid)
            students.append(Student(id=sid, name=name))
    if not students:
        raise ValueError(f"roster {path} lists no student")
    return students
