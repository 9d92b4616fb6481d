"""The student edition: the book without exercise solutions, with answer cells instead.

``python -m bookkit.student`` (``make student``) copies the book sources (``book/``,
``_config.yml``, ``_toc.yml``) into ``_student/`` and there

1. removes from every notebook each solution: every cell from a ``{solution-start}``
   marker cell to its ``{solution-end}`` marker cell, both included, text and code alike
   (also single-cell ``{solution}`` directives and cells tagged ``remove-from-student``);
2. inserts, where the solution was, for each question that :data:`oscillators.teaching.check.
   QUESTIONS` registers for the exercise: a markdown cell with the question, a code cell
   ``answer = None  # your answer`` and a code cell that runs the checker and prints the
   verdict (with ``None`` it says "no answer yet", so the build does not fail);
3. rewrites references to labels that lived only in the removed cells (a figure of a
   solution cited from another page) into plain text, so that ``-n`` still holds;
4. marks the edition in the introduction and on the coverage page, drops the launch
   buttons (they would open the full notebooks, solutions included) and registers this
   module as a Sphinx extension that drops exercise pages from the coverage table;
5. writes the notebooks in stored form (no outputs) to ``_student/notebooks/`` and builds
   the HTML with ``jupyter-book build _student -W -n --keep-going`` into
   ``_student/_build/html``.

Parameters of the checkers can be changed for a term with ``--set``, e.g.
``--set 5.3:eps=0.2`` (all questions of Exercise 5.3 that take ``eps``) or
``--set 5.3:period:eps=0.2`` (one question); the question cells then show the new values.

Examples
--------
>>> cells = [_md("# Exercise 5.3"), _md("````{exercise}\\n:label: ex-5-3\\n\\nDo it.\\n````"),
...          _md("```{solution-start} ex-5-3\\n```\\nFirst step."), _code("x = 1"),
...          _md("```{solution-end}\\n```")]
>>> nb = {"cells": cells, "metadata": {}, "nbformat": 4, "nbformat_minor": 5}
>>> out, report = student_notebook(nb, "exercise-5-03.ipynb")
>>> [c["cell_type"] for c in out["cells"]][:3], report.removed
(['markdown', 'markdown', 'markdown'], 3)
>>> any("x = 1" in c["source"] for c in out["cells"])
False
"""

from __future__ import annotations

import argparse
import ast
import copy
import json
import re
import shutil
import subprocess
import sys
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from oscillators.teaching import check

__all__ = [
    "SolutionMarkerError",
    "StudentReport",
    "build_student_edition",
    "exercise_number",
    "find_solution_blocks",
    "labels_defined",
    "question_cells",
    "replace_dangling_references",
    "strip_solutions",
    "student_notebook",
]

REMOVE_TAG = "remove-from-student"

MARKER_FILE = ".student-edition"

_FENCE = r"^[ \t]*(?:`{3,}|~{3,}|:{3,})[ \t]*"

_START = re.compile(_FENCE + r"\{solution-start\}[ \t]*(\S*)", re.M)

_END = re.compile(_FENCE + r"\{solution-end\}", re.M)

_SINGLE = re.compile(_FENCE + r"\{solution\}", re.M)


class SolutionMarkerError(ValueError):
    """The solution markers of a notebook do not pair up (the edition is not built)."""


Cell = dict[str, Any]


def _source(cell: Cell) -> str:
    src = cell.get("source", "")
    return "".join(src) if isinstance(src, list) else src


def _md(text: str, cell_id: str | None = None, tags: Sequence[str] = ()) -> Cell:
    cell: Cell = {"cell_type": "markdown", "metadata": {}, "source": text}
    if tags:
        cell["metadata"]["tags"] = list(tags)
    if cell_id:
        cell["id"] = cell_id
    return cell


def _code(text: str, cell_id: str | None = None, tags: Sequence[str] = ()) -> Cell:
    cell = _md(text, cell_id, tags)
    cell.update(cell_type="code", execution_count=None, outputs=[])
    return cell


# -- finding and removing solutions ---------------------------------------------------------
def find_solution_blocks(cells: Sequence[Cell]) -> list[tuple[int, int, str]]:
    """The solution blocks of a notebook as ``(first, last, label)`` cell indices.

    A block runs from a markdown cell with a ``{solution-start}`` directive to the next
    markdown cell with ``{solution-end}``, both included (one cell may hold both).

    Raises
    ------
    SolutionMarkerError
        For a start without an end, an end without a start, or nested starts.

    Examples
    --------
    >>> cells = [_md("intro"), _md("```{solution-start} ex-5-1\\n```"), _code("1"),
    ...          _md("```{solution-end}\\n```")]
    >>> find_solution_blocks(cells)
    [(1, 3, 'ex-5-1')]
    """
    blocks: list[tuple[int, int, str]] = []
    open_at: tuple[int, str] | None = None
    for i, cell in enumerate(cells):
        if cell.get("cell_type") != "markdown":
            continue
        text = _source(cell)
        start, end = _START.search(text), _END.search(text)
        if start:
            if open_at is not None:
                raise SolutionMarkerError(
                    f"cell {i}: a solution starts inside the solution opened in cell {open_at[0]}"
                )
            open_at = (i, start.group(1))
        if end:
            if open_at is None:
                raise SolutionMarkerError(f"cell {i}: a solution ends that never started")
            if start and end.start() < start.start():
                raise SolutionMarkerError(f"cell {i}: solution-end before solution-start")
            blocks.append((open_at[0], i, open_at[1]))
            open_at = None
    if open_at is not None:
        raise SolutionMarkerError(f"cell {open_at[0]}: the solution never ends")
    return blocks


@dataclass
class StudentReport:
    """What :func:`student_notebook` did to one notebook.

    Attributes
    ----------
    removed : int
        Number of cells removed (solution blocks, single ``{solution}`` cells, tagged cells).
    labels : set of str
        Labels (figures, equations, targets) that were defined only in removed cells.
    questions : int
        Number of questions inserted.
    exercise : str or None
        The exercise number (``"5.3"``) the questions belong to.
    """

    removed: int = 0
    labels: set[str] = field(default_factory=set)
    questions: int = 0
    exercise: str | None = None


def strip_solutions(cells: Sequence[Cell]) -> tuple[list[Cell], list[tuple[int, str]], list[Cell]]:
    """Remove every solution cell.

    Returns the kept cells, the places of the removed blocks (index in the kept list where
    each block was, and its label) and the removed cells.

    Examples
    --------
    >>> cells = [_md("a"), _md("```{solution-start} ex-5-2\\n```"), _code("secret = 1"),
    ...          _md("```{solution-end}\\n```"), _md("b"), _code("x", tags=[REMOVE_TAG])]
    >>> kept, places, removed = strip_solutions(cells)
    >>> [_source(c) for c in kept], places, len(removed)
    (['a', 'b'], [(1, 'ex-5-2')], 4)
    """
    blocks = find_solution_blocks(cells)
    inside: dict[int, str | None] = {}
    for first, last, label in blocks:
        for i in range(first, last + 1):
            inside[i] = label if i == first else None
    kept: list[Cell] = []
    places: list[tuple[int, str]] = []
    removed: list[Cell] = []
    for i, cell in enumerate(cells):
        if i in inside:
            if inside[i] is not None:
                places.append((len(kept), inside[i]))
            removed.append(cell)
        elif _solution_cell(cell):
            removed.append(cell)
        else:
            kept.append(cell)
    return kept, places, removed


def _solution_cell(cell: Cell) -> bool:
    tags = cell.get("metadata", {}).get("tags", [])
    if REMOVE_TAG in tags:
        return True
    return cell.get("cell_type") == "markdown" and bool(_SINGLE.search(_source(cell)))


# -- labels and references ------------------------------------------------------------------
_LABEL_PATTERNS = (
    re.compile(r"^[ \t]*:(?:label|name):[ \t]*(\S+)", re.M),
    re.compile(r"^\((\S+?)\)=[ \t]*$", re.M),
    re.compile(r"\$\$[ \t]*\((\S+?)\)"),
)


def labels_defined(cells: Iterable[Cell]) -> set[str]:
    """Labels that cells define: directive ``:label:``/``:name:``, ``(target)=``,
    ``$$ (eq)`` and the figure ``name`` in a code cell's ``mystnb``/``myst`` metadata.

    Examples
    --------
    >>> sorted(labels_defined([_md("(my-target)=\\n# A"), {"cell_type": "code", "source": "",
    ...        "metadata": {"mystnb": {"figure": {"name": "fig-5-24"}}}}]))
    ['fig-5-24', 'my-target']
    """
    found: set[str] = set()
    for cell in cells:
        text = _source(cell)
        for pattern in _LABEL_PATTERNS:
            found.update(pattern.findall(text))
        meta = cell.get("metadata", {})
        for key in ("mystnb", "myst"):
            fig = meta.get(key, {}).get("figure", {}) if isinstance(meta.get(key), dict) else {}
            if isinstance(fig, dict) and fig.get("name"):
                found.add(str(fig["name"]))
    return found


_ROLE = re.compile(r"\{(numref|ref|eq|prf:ref|doc)\}`([^`]*)`")

_LINK = re.compile(r"\[([^\]]*)\]\(#([^)\s]+)\)")


def replace_dangling_references(text: str, labels: set[str]) -> str:
    """Rewrite references to removed ``labels`` as plain text.

    ``{numref}`fig-5-N``` becomes "textbook Fig. 5.N", a reference with an explicit title
    becomes the title, any other one "the worked solution (full edition)"; markdown links
    ``[text](#label)`` keep their text.

    Examples
    --------
    >>> replace_dangling_references("see {numref}`fig-5-24` and {ref}`this <sol-a>`.",
    ...                             {"fig-5-24", "sol-a"})
    'see textbook Fig. 5.24 and this.'
    >>> replace_dangling_references("{numref}`fig-5-3`", {"fig-5-24"})
    '{numref}`fig-5-3`'
    """
    if not labels:
        return text

    def role(match: re.Match) -> str:
        body = match.group(2)
        titled = re.fullmatch(r"(.*?)\s*<([^<>]+)>", body, re.S)
        label = (titled.group(2) if titled else body).strip()
        if match.group(1) == "doc" or label not in labels:
            return match.group(0)
        if titled and titled.group(1).strip():
            return titled.group(1).strip().replace("%s", "").strip() or "the full edition"
        fig = re.fullmatch(r"fig-5-(\d+)", label)
        if fig:
            return f"textbook Fig. 5.{fig.group(1)}"
        return "the worked solution (full edition)"

    text = _ROLE.sub(role, text)
    return _LINK.sub(lambda m: m.group(1) if m.group(2) in labels else m.group(0), text)


# -- questions ------------------------------------------------------------------------------
def exercise_number(label: str = "", filename: str = "") -> str | None:
    """The exercise number ``"5.3"`` from a label ``ex-5-3`` or a file ``exercise-5-03``.

    Examples
    --------
    >>> exercise_number("ex-5-3"), exercise_number("", "book/exercises/exercise-5-12.ipynb")
    ('5.3', '5.12')
    >>> exercise_number("sol-a") is None
    True
    """
    pattern = r"(\d+)[-._]0*(\d+)"
    m = re.fullmatch(r"ex(?:ercise)?-" + pattern, label or "")
    if not m:
        m = re.fullmatch(r"exercise-" + pattern, Path(filename).stem) if filename else None
    return f"{int(m.group(1))}.{int(m.group(2))}" if m else None


def _param_text(params: Mapping[str, Any]) -> str:
    return ", ".join(f"`{k} = {v!r}`" for k, v in params.items())


def question_cells(exercise: str, questions: Sequence[check.Question],
                   changed: Mapping[str, Mapping[str, Any]] | None = None) -> list[Cell]:
    """The cells inserted for the questions of one exercise.

    An introduction, then per question: the question (markdown), the answer cell
    ``answer = None  # your answer: ...`` and the cell that prints the checker's verdict.
    ``changed`` maps a question key to the parameters that differ from the registry's
    defaults; they are pointed out, since the exercise statement may still show the old ones.

    Examples
    --------
    >>> cells = question_cells("5.9", check.QUESTIONS["5.9"])
    >>> len(cells), cells[2]["source"].split("  #")[0]
    (7, 'answer = None')
    >>> print(cells[3]["source"])
    from oscillators import check
    <BLANKLINE>
    print(check.exercise_5_9_a_eta(answer, f='(1 - v**2/3)*v'))
    """
    if not questions:
        return []
    slug = exercise.replace(".", "-")
    cells = [_md(
        "## Your answers\n\n"
        "This is the student edition: the worked solution is not part of it. Work the "
        "exercise, then type each answer into the code cell under its question (replace "
        "`None`), run that cell and the one after it. The checker recomputes the result "
        "with the `oscillators` package and tells you whether your answer is right, with a "
        "hint when it is not.",
        f"student-{slug}-intro", ["student-question"])]
    changed = changed or {}
    for i, q in enumerate(questions):
        letter = chr(ord("a") + i) if i < 26 else str(i + 1)
        text = f"**Question {exercise} ({letter}).** {q.text()}\n\nAnswer with {q.answer_format}."
        if q.params:
            text += f" The checker uses {_param_text(q.params)}."
        if changed.get(q.key):
            text += (f"\n\n```{{note}}\nFor this course the values {_param_text(changed[q.key])} "
                     "differ from the exercise statement above: use these.\n```")
        fmt = q.answer_format.replace("`", "")
        cells.append(_md(text, f"student-{slug}-{q.key}-q", ["student-question"]))
        cells.append(_code(f"answer = None  # your answer: {fmt}", f"student-{slug}-{q.key}-a",
                           ["student-answer"]))
        cells.append(_code(f"from oscillators import check\n\nprint({q.call()})",
                           f"student-{slug}-{q.key}-c", ["student-check"]))
    return cells


def _stored(nb: dict[str, Any]) -> dict[str, Any]:
    """No outputs, no execution counts, no widget state (every cell, tagged or not)."""
    nb["metadata"] = {k: v for k, v in nb.get("metadata", {}).items()
                      if k in ("kernelspec", "language_info", "mystnb")}
    for cell in nb["cells"]:
        cell.setdefault("metadata", {}).pop("widgets", None)
        cell["metadata"].pop("execution", None)
        if cell.get("cell_type") == "code":
            cell["outputs"], cell["execution_count"] = [], None
        else:
            cell.pop("outputs", None)
            cell.pop("execution_count", None)
    return nb


def student_notebook(
    nb: Mapping[str, Any],
    filename: str = "",
    questions: Mapping[str, Sequence[check.Question]] | None = None,
    changed: Mapping[str, Mapping[str, Mapping[str, Any]]] | None = None,
) -> tuple[dict[str, Any], StudentReport]:
    """The student version of one notebook (a JSON dict), and what was done to it.

    Solutions are removed (see :func:`strip_solutions`); where the first solution of an
    exercise was, its questions are inserted (``questions`` defaults to
    :data:`oscillators.teaching.check.QUESTIONS`; ``changed`` maps exercise -> question key ->
    changed parameters). An exercise notebook without a solution block gets its questions
    after the exercise directive. The result is in stored form (no outputs at all).
    """
    questions = check.QUESTIONS if questions is None else questions
    changed = changed or {}
    out = copy.deepcopy(dict(nb))
    kept, places, removed = strip_solutions(out.get("cells", []))
    report = StudentReport(removed=len(removed))
    report.labels = labels_defined(removed) - labels_defined(kept)
    number = None
    for _, label in places:
        number = number or exercise_number(label)
    number = number or exercise_number("", filename)
    report.exercise = number
    qs = list(questions.get(number, [])) if number else []
    if qs:
        at = places[0][0] if places else _after_exercise(kept)
        new = question_cells(number, qs, changed.get(number))
        kept[at:at] = new
        report.questions = len(qs)
    out["cells"] = kept
    return _stored(out), report


def _after_exercise(cells: Sequence[Cell]) -> int:
    for i, cell in enumerate(cells):
        if cell.get("cell_type") == "markdown" and re.search(_FENCE + r"\{exercise\}",
                                                            _source(cell), re.M):
            for j in range(i + 1, len(cells)):  # after the set-up code that follows it
                if cells[j].get("cell_type") != "code":
                    return j
            return len(cells)
    return len(cells)


# -- markdown pages -------------------------------------------------------------------------
def _strip_markdown_solutions(text: str) -> str:
    """Remove solution directives from a MyST markdown page (start…end, or {solution})."""
    lines = text.splitlines(keepends=True)
    out: list[str] = []
    i = 0
    while i < len(lines):
        line = lines[i]
        fence = re.match(r"^[ \t]*(`{3,}|~{3,}|:{3,})[ \t]*\{solution(-start)?\}", line)
        if not fence:
            if re.match(_FENCE + r"\{solution-end\}", line):
                raise SolutionMarkerError("a solution ends that never started (markdown page)")
            out.append(line)
            i += 1
            continue
        end_marker = bool(fence.group(2))
        j = i + 1
        if end_marker:
            while j < len(lines) and not re.match(_FENCE + r"\{solution-end\}", lines[j]):
                j += 1
            if j == len(lines):
                raise SolutionMarkerError("the solution never ends (markdown page)")
            fence_text = re.match(r"^[ \t]*(`{3,}|~{3,}|:{3,})", lines[j]).group(1)
        else:
            fence_text = fence.group(1)
        j += 1
        while j < len(lines) and lines[j].strip() != fence_text:
            j += 1
        i = j + 1
    return "".join(out)


# -- the whole edition ----------------------------------------------------------------------
_EDITION_NOTE = (
    "\n```{note}\nThis is the **student edition**: the exercise pages contain the problems and "
    "answer cells with automatic checkers, but no worked solutions.\n```\n"
)

_COVERAGE_NOTE = (
    "\n```{note}\nIn the student edition the exercise solutions are removed, and with them the "
    "figures they draw and the values they check: the tables below list the section pages "
    "only, and figures drawn in exercise solutions appear as missing.\n```\n"
)


def _insert_after_title(text: str, note: str) -> str:
    m = re.search(r"^# .*$", text, re.M)
    if not m:
        return note.lstrip("\n") + text
    return text[: m.end()] + "\n" + note + text[m.end():]


def _student_config(path: Path) -> None:
    import yaml

    config = yaml.safe_load(path.read_text(encoding="utf-8")) or {}
    config["title"] = f"{config.get('title', 'Book')} (student edition)"
    patterns = list(config.get("exclude_patterns", []))
    config["exclude_patterns"] = [*patterns, "notebooks", "notebooks/**", MARKER_FILE]
    launch = dict(config.get("launch_buttons", {}) or {})
    launch.update(colab_url="", binderhub_url="", jupyterhub_url="", thebe=False)
    config["launch_buttons"] = launch
    sphinx = dict(config.get("sphinx", {}) or {})
    extensions = list(sphinx.get("extra_extensions", []) or [])
    if "bookkit.student" not in extensions:
        extensions.append("bookkit.student")
    sphinx["extra_extensions"] = extensions
    config["sphinx"] = sphinx
    header = "# Student edition, generated by `python -m bookkit.student`: do not edit.\n"
    path.write_text(header + yaml.safe_dump(config, sort_keys=False, allow_unicode=True),
                    encoding="utf-8")


def _prepare_out(out: Path) -> None:
    if out.exists():
        if any(out.iterdir()) and not (out / MARKER_FILE).exists():
            raise ValueError(f"{out} exists and is not a student edition (no {MARKER_FILE}); "
                             "refusing to delete it")
        shutil.rmtree(out)
    out.mkdir(parents=True)
    (out / MARKER_FILE).write_text("generated by python -m bookkit.student\n")


def _overrides(specs: Sequence[str]) -> tuple[dict[str, list[check.Question]],
                                              dict[str, dict[str, dict[str, Any]]]]:
    """Apply ``EX:[KEY:]PARAM=VALUE`` settings to a copy of the registry."""
    registry = {ex: list(qs) for ex, qs in check.QUESTIONS.items()}
    changed: dict[str, dict[str, dict[str, Any]]] = {}
    for spec in specs:
        m = re.fullmatch(r"(\d+\.\d+):(?:([\w-]+):)?(\w+)=(.+)", spec.strip())
        if not m:
            raise ValueError(f"--set {spec!r}: expected EXERCISE:[QUESTION:]PARAM=VALUE, "
                             "e.g. 5.3:eps=0.2")
        ex, key, name, raw = m.groups()
        try:
            value = ast.literal_eval(raw)
        except (ValueError, SyntaxError):
            value = raw
        hits = 0
        for i, q in enumerate(registry.get(ex, [])):
            if (key is None or q.key == key) and name in q.params:
                registry[ex][i] = q.with_params(**{name: value})
                changed.setdefault(ex, {}).setdefault(q.key, {})[name] = value
                hits += 1
        if not hits:
            raise ValueError(f"--set {spec!r}: no question of Exercise {ex} has parameter {name!r}")
        for q in registry[ex]:
            if name in q.params:
                q.check(None)  # parameters are validated by the checker: ValueError if bad
    return registry, changed


def build_student_edition(
    root: str | Path = ".",
    out: str | Path | None = None,
    *,
    build: bool = True,
    settings: Sequence[str] = (),
    jupyter_book: str | None = None,
    flags: Sequence[str] = ("-W", "-n", "--keep-going"),
) -> int:
    """Write the student edition of the book at ``root`` into ``out`` (``root/_student``).

    Parameters
    ----------
    root : path
        The repository (with ``book/``, ``_config.yml``, ``_toc.yml``).
    out : path, optional
        Where to write (default ``root/_student``); an existing folder is replaced only if
        it is a previous student edition.
    build : bool
        Run ``jupyter-book build OUT --builder html FLAGS`` at the end.
    settings : sequence of str
        Parameter changes ``EXERCISE:[QUESTION:]PARAM=VALUE`` for the checkers.
    jupyter_book : str, optional
        The ``jupyter-book`` executable (default: the one next to this Python).
    flags : sequence of str
        Build flags (``make student`` passes the Makefile's ``JB_FLAGS``).

    Returns
    -------
    int
        The exit status of the build (0 without a build).
    """
    root = Path(root).resolve()
    out = (root / "_student") if out is None else Path(out).resolve()
    for needed in ("book", "_config.yml", "_toc.yml"):
        if not (root / needed).exists():
            raise ValueError(f"{root} is not the book's repository: {needed} is missing")
    registry, changed = _overrides(settings)
    _prepare_out(out)
    shutil.copytree(root / "book", out / "book", ignore=shutil.ignore_patterns(
        ".ipynb_checkpoints", "__pycache__", "_build", "*.pyc"))
    for name in ("_config.yml", "_toc.yml"):
        shutil.copy2(root / name, out / name)

    import nbformat

    notebooks = sorted((out / "book").rglob("*.ipynb"))
    documents: dict[Path, Any] = {}
    dangling: set[str] = set()
    removed = inserted = 0
    for path in notebooks:
        nb = json.loads(path.read_text(encoding="utf-8"))
        try:
            new, report = student_notebook(nb, path.name, registry, changed)
        except SolutionMarkerError as exc:
            raise SolutionMarkerError(f"{path.relative_to(out)}: {exc}") from None
        documents[path] = new
        dangling |= report.labels
        removed += report.removed
        inserted += report.questions
    pages = sorted((out / "book").rglob("*.md"))
    for path, nb in documents.items():
        for cell in nb["cells"]:
            if cell.get("cell_type") == "markdown":
                cell["source"] = replace_dangling_references(_source(cell), dangling)
        nbformat.validate(nbformat.from_dict(nb))
        text = json.dumps(nb, indent=1, ensure_ascii=False) + "\n"
        path.write_text(text, encoding="utf-8")
        target = out / "notebooks" / path.relative_to(out / "book")
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_text(text, encoding="utf-8")
    for path in pages:
        text = _strip_markdown_solutions(path.read_text(encoding="utf-8"))
        text = replace_dangling_references(text, dangling)
        if path == out / "book" / "intro.md":
            text = _insert_after_title(text, _EDITION_NOTE)
        if path == out / "book" / "coverage.md":
            text = _insert_after_title(text, _COVERAGE_NOTE)
        path.write_text(text, encoding="utf-8")
    _student_config(out / "_config.yml")
    print(f"student edition: {len(notebooks)} notebooks, {removed} solution cells removed, "
          f"{inserted} questions inserted -> {out}")
    if not build:
        return 0
    jb = jupyter_book or str(Path(sys.executable).with_name("jupyter-book"))
    if not Path(jb).exists():
        jb = shutil.which("jupyter-book") or jb
    from bookkit.execute import execute  # the notebooks two at a time into the build's cache

    execute(out)
    cmd = [jb, "build", str(out), "--builder", "html", *flags]
    print("+", " ".join(cmd), flush=True)
    status = subprocess.run(cmd, check=False).returncode
    if status == 0:
        print(f"student HTML: {out / '_build' / 'html' / 'index.html'}; notebooks: "
              f"{out / 'notebooks'}")
    return status


# -- Sphinx extension: keep exercise pages out of the coverage table ------------------------
def _drop_exercise_checks(app: Any, env: Any) -> list[str]:
    store = getattr(env, "osc_checks", None)
    if isinstance(store, dict):
        for docname in [d for d in store if "exercises/" in d or d.startswith("exercise")]:
            del store[docname]
    return []


def setup(app: Any) -> dict[str, Any]:
    """Sphinx entry point (listed in the student ``_config.yml`` only)."""
    app.connect("env-updated", _drop_exercise_checks)
    return {"version": "0.1", "parallel_read_safe": True, "parallel_write_safe": True}


def main(argv: Sequence[str] | None = None) -> int:
    """Command line: ``python -m bookkit.student [--no-build] [--set EX:PARAM=VALUE]``."""
    parser = argparse.ArgumentParser(prog="python -m bookkit.student",
                                     description=__doc__.split("\n\n")[0])
    parser.add_argument("--root", default=".", help="the repository (default: .)")
    parser.add_argument("--out", default=None, help="output folder (default: ROOT/_student)")
    parser.add_argument("--no-build", action="store_true", help="write the sources only")
    parser.add_argument("--set", dest="settings", action="append", default=[],
                        metavar="EX:[KEY:]PARAM=VALUE",
                        help="change a checker parameter, e.g. 5.3:eps=0.2 (repeatable)")
    parser.add_argument("--jupyter-book", default=None, help="jupyter-book executable")
    parser.add_argument("--jb-flags", default="-W -n --keep-going",
                        help="jupyter-book build flags (default: %(default)s)")
    args = parser.parse_args(argv)
    try:
        return build_student_edition(args.root, args.out, build=not args.no_build,
                                     settings=args.settings, jupyter_book=args.jupyter_book,
                                     flags=args.jb_flags.split())
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
