"""Tests of the student edition (bookkit.solutions, bookkit.answers, bookkit.student).

Fast unit tests build small synthetic notebooks and books. The output scan proves that no
solution survives in the result of ``make student``: it collects distinctive strings from
the solution cells of the full-edition notebooks (found here independently of the code
under test) and searches every file of ``_student/`` for them. It runs when
``_student/_build/html`` exists; otherwise it is skipped, except with ``CI=true``, where a
missing student build fails.
"""

from __future__ import annotations

import ast
import contextlib
import html
import io
import itertools
import json
import os
import re
import zlib
from collections.abc import Iterable, Iterator
from pathlib import Path
from typing import Any

import nbformat
import pytest
import yaml

from bookkit import answers, solutions, student
from oscillators.teaching import check

ROOT = Path(__file__).resolve().parents[2]
STUDENT = ROOT / "_student"
IN_CI = os.environ.get("CI", "").strip().lower() == "true"


# =======================================================================================
# An independent leak scanner
# =======================================================================================
def _src(cell: dict[str, Any]) -> str:
    s = cell.get("source", "")
    return "".join(s) if isinstance(s, list) else s


def split_cells(nb: dict[str, Any]) -> tuple[list[dict], list[dict]]:
    """(solution cells, other cells), by a plain scan for the marker text."""
    solution, other, inside = [], [], False
    for cell in nb.get("cells", []):
        text = _src(cell)
        md = cell.get("cell_type") == "markdown"
        starts = md and "{solution-start}" in text
        ends = md and "{solution-end}" in text
        tagged = "remove-from-student" in cell.get("metadata", {}).get("tags", [])
        single = md and re.search(r"[`~:]{3,}\s*\{solution\}", text)
        if inside or starts or ends or tagged or single:
            solution.append(cell)
        else:
            other.append(cell)
        if starts:
            inside = True
        if ends:
            inside = False
    return solution, other


def split_markdown(text: str) -> tuple[str, str]:
    """(solution lines, other lines) of a MyST page: from a solution-start line to the
    fence closing the solution-end directive, and whole single ``{solution}`` blocks."""
    solution, other = [], []
    state, fence = "out", ""
    for line in text.splitlines():
        if state == "out" and ("{solution-start}" in line or "{solution}" in line):
            state = "start" if "{solution-start}" in line else "single"
            fence = re.match(r"\s*([`~:]{3,})", line).group(1) if re.match(
                r"\s*[`~:]{3,}", line) else "```"
        elif state == "start" and "{solution-end}" in line:
            state = "end"
        elif state in ("end", "single") and line.strip() == fence:
            solution.append(line)
            state = "out"
            continue
        (other if state == "out" else solution).append(line)
    return "\n".join(solution), "\n".join(other)


def words(text: str) -> list[str]:
    return re.findall(r"[a-z0-9]+", text.lower())


def windows(ws: list[str], n: int) -> set[tuple[str, ...]]:
    return {tuple(ws[i:i + n]) for i in range(len(ws) - n + 1)}


WINDOW = 6
SIZES = (3, 4, 5, 6)


def check_table_names(cells: Iterable[dict]) -> set[str]:
    """First arguments of ``checks.number/formula/value(...)`` in code (literal parts)."""
    names = set()
    for cell in cells:
        if cell.get("cell_type") != "code":
            continue
        try:
            tree = ast.parse(_src(cell))
        except SyntaxError:
            continue
        for node in ast.walk(tree):
            if (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute)
                    and node.func.attr in ("number", "formula", "value") and node.args):
                arg = node.args[0]
                if isinstance(arg, ast.Constant) and isinstance(arg.value, str):
                    names.add(arg.value)
                elif isinstance(arg, ast.JoinedStr):
                    names.update(v.value for v in arg.values
                                 if isinstance(v, ast.Constant) and len(v.value) > 8)
    return names


def built_check_names(html_dir: Path) -> set[str]:
    """Check names rendered in the full edition's exercise pages (if it was built)."""
    names = set()
    for page in sorted((html_dir / "book" / "exercises").glob("*.html")):
        for m in re.finditer(r'data-checks="([^"]*)"', page.read_text(encoding="utf-8")):
            data = json.loads(html.unescape(m.group(1)))
            names.update(e["name"] for e in data.get("entries", []))
    return names


def cell_text(cell: dict[str, Any]) -> str:
    return _src(cell) + "\n" + json.dumps(cell.get("metadata", {}), ensure_ascii=False)


class Fingerprints:
    """Distinctive word windows of the solutions, minus everything a student may see."""

    def __init__(self, root: Path, extra_allowed: Iterable[str] = ()):
        allowed_text: list[str] = list(extra_allowed)
        self.solution: dict[str, list[str]] = {}  # notebook -> solution texts
        names: set[str] = set()
        for path in sorted((root / "book").rglob("*.ipynb")):
            if ".ipynb_checkpoints" in path.parts:
                continue
            nb = json.loads(path.read_text(encoding="utf-8"))
            sol, other = split_cells(nb)
            allowed_text += [cell_text(c) for c in other]
            # and across cells, as the scan reads a notebook (a computing cell, then the cell
            # that registers its checks, may together repeat what a solution has in one cell)
            allowed_text.append("\n".join(cell_text(c) for c in other))
            if sol:
                self.solution[path.stem] = [_src(c) for c in sol]
                names |= check_table_names(sol)
        for path in sorted((root / "book").rglob("*.md")):
            sol_lines, other_lines = split_markdown(path.read_text(encoding="utf-8"))
            allowed_text.append(other_lines)
            if sol_lines.strip():
                self.solution[path.name] = [sol_lines]
        for package in ("oscillators", "bookkit"):
            for path in sorted((root / package).rglob("*.py")):
                allowed_text.append(path.read_text(encoding="utf-8"))
        for name in ("_config.yml", "_toc.yml"):
            if (root / name).exists():
                allowed_text.append((root / name).read_text(encoding="utf-8"))
        for exercise, qs in check.QUESTIONS.items():
            allowed_text += [_src(c) for c in answers.question_cells(exercise, qs)]
        if (root / "_build" / "html").is_dir():
            names |= built_check_names(root / "_build" / "html")
            # executed outputs of the pages without solutions (e.g. a section's SymPy
            # LaTeX) are not in the stored notebooks, but they are public all the same
            site = root / "_build" / "html" / "book"
            for page in [*sorted((site / "sections").glob("*.html")),
                         site / "intro.html", site / "instructors.html"]:
                if page.exists():
                    text = re.sub(r"<[^>]+>", " ", page.read_text(encoding="utf-8"))
                    allowed_text.append(html.unescape(text))
        allowed_ws = [words(t) for t in allowed_text]
        self.allowed = {n: set().union(*(windows(ws, n) for ws in allowed_ws)) for n in SIZES}
        self.forbidden: dict[tuple[str, ...], str] = {}
        for nbname, texts in self.solution.items():
            for text in texts:
                for line in text.splitlines():  # short lines of code or headings
                    ws = words(line)
                    if 4 <= len(ws) < WINDOW and len(line.strip()) >= 16:
                        self._add(tuple(ws), nbname)
                for win in windows(words(text), WINDOW):
                    self._add(win, nbname)
        for name in names:
            ws = words(name)
            if len(ws) >= 3:
                for win in windows(ws, min(len(ws), WINDOW)):
                    self._add(win, "check name: " + name)
        self.names = names
        self.sizes = sorted({len(win) for win in self.forbidden})
        # hits() looks for the windows where a text has their first two words
        assert min(self.sizes, default=2) >= 2, "a forbidden window of one word"
        self.heads = {win[:2] for win in self.forbidden}
        allowed_words = {w for ws in allowed_ws for w in ws}
        solution_words = {w for texts in self.solution.values() for t in texts
                          for w in re.findall(r"[a-z]{7,}", t.lower())}
        stem = _stemmer()
        self.stems = ({stem(w) for w in solution_words - allowed_words}
                      - {stem(w) for w in allowed_words})

    def _add(self, win: tuple[str, ...], where: str) -> None:
        lettered = [w for w in win if re.search(r"[a-z]{2}", w)]
        if len(lettered) < 2 or sum(map(len, lettered)) < 12:
            return  # numbers and symbols alone (e.g. 1 3 1 3 1 3) are not distinctive
        if win not in self.allowed[len(win)]:
            self.forbidden.setdefault(win, where)

    def hits(self, text: str) -> list[tuple[str, str]]:
        ws = words(text)
        found = []
        # every forbidden window has three words or more, so one can only start where the
        # text has the first two words of one: the windows made at those places alone are
        # the forbidden windows of the text, as with the windows made at every place
        places = [i for i, pair in enumerate(itertools.pairwise(ws)) if pair in self.heads]
        for n in self.sizes:
            candidates = {tuple(ws[i:i + n]) for i in places if i + n <= len(ws)}
            for win in candidates & self.forbidden.keys():
                found.append((" ".join(win), self.forbidden[win]))
        return found


def _stemmer():
    """The stemmer of Sphinx's English search index."""
    from sphinx.search.en import SearchEnglish

    return SearchEnglish({}).stem


def index_terms(text: str) -> set[str]:
    """The (stemmed) terms and title terms of a Sphinx ``searchindex.js``."""
    data = json.loads(text[text.index("(") + 1: text.rindex(")")])
    return set(data.get("terms", {})) | set(data.get("titleterms", {}))


def output_texts(folder: Path) -> Iterator[tuple[Path, str]]:
    """Every readable file under ``folder`` as text (HTML both raw and without tags,
    notebooks cell by cell, ``objects.inv`` decompressed); images and doctrees skipped."""
    for path in sorted(folder.rglob("*")):
        if not path.is_file() or ".doctrees" in path.parts:
            continue
        if "_static" in path.parts and "mathjax" in path.parts:
            continue  # MathJax, copied as it is from sphinx-mathjax-offline (24 MB a build)
        if path.suffix.lower() in (".png", ".jpg", ".jpeg", ".gif", ".ico", ".woff", ".woff2",
                                   ".ttf", ".eot", ".pickle", ".doctree", ".pdf"):
            continue
        data = path.read_bytes()
        if path.name == "objects.inv":
            head = data.split(b"\n", 4)
            yield path, b"\n".join(head[:4]).decode() + zlib.decompress(head[4]).decode()
            continue
        try:
            text = data.decode("utf-8")
        except UnicodeDecodeError:
            continue
        if path.suffix == ".ipynb":
            nb = json.loads(text)
            parts = []
            for cell in nb.get("cells", []):
                parts.append(cell_text(cell))
                for out in cell.get("outputs", []):
                    parts.append(json.dumps(out, ensure_ascii=False))
                    parts.append("".join(out.get("text", "")))
                    for v in out.get("data", {}).values():
                        parts.append("".join(v) if isinstance(v, list) else str(v))
            yield path, "\n".join(parts)
        elif path.suffix in (".html", ".htm"):
            yield path, html.unescape(text)
            yield path, html.unescape(re.sub(r"<[^>]+>", " ", text))
        else:
            yield path, text


MARKERS = re.compile(r"\{solution-start\}|\{solution-end\}|[`~:]{3,}\s*\{solution\}")


def scan(root: Path, out: Path, prints: Fingerprints | None = None) -> list[str]:
    """Every leak of a full-edition solution into the student edition ``out`` (``prints``:
    the fingerprints of ``root``, made here if not given)."""
    prints = prints or Fingerprints(root)
    problems = []
    for path, text in output_texts(out):
        rel = path.relative_to(out)
        if MARKERS.search(text):
            problems.append(f"{rel}: solution marker {MARKERS.search(text).group(0)!r}")
        if path.suffix == ".html" and "_static" not in rel.parts and re.search(
                r'class="[^"]*\bsolution\b', text):
            problems.append(f"{rel}: a rendered solution block")
        for window, where in prints.hits(text):
            problems.append(f"{rel}: {window!r} (from {where})")
        if path.name == "searchindex.js":
            for term in sorted(index_terms(text) & prints.stems):
                problems.append(f"{rel}: the search term {term!r} occurs only in solutions")
    return problems


# =======================================================================================
# Synthetic notebooks
# =======================================================================================
def md(text: str, **meta: Any) -> dict:
    return {"cell_type": "markdown", "metadata": meta, "source": text}


def code(text: str, **meta: Any) -> dict:
    return {"cell_type": "code", "metadata": meta, "source": text, "outputs": [],
            "execution_count": None}


def notebook(cells: list[dict]) -> dict:
    for i, c in enumerate(cells):
        c.setdefault("id", f"cell-{i}")
    return {"cells": cells, "metadata": {"kernelspec": {"name": "python3",
                                                        "display_name": "Python 3",
                                                        "language": "python"}},
            "nbformat": 4, "nbformat_minor": 5}


SECRET_CODE = "secret_quadrature_value = osc.period(osc.quadratic(0.1), x0=1.0)"
SECRET_TEXT = ("The lopsided well makes the mass linger on the shallow side, which is "
               "exactly why the period grows")


def exercise_nb(label: str = "ex-5-3") -> dict:
    return notebook([
        md("# Exercise 5.3: a test"),
        md(f"````{{exercise}}\n:label: {label}\n\nTake $\\varepsilon = 0.1$ and release from "
           "rest at $x(0) = 1$. Find the period.\n\n(Textbook Exercise 5.3.)\n````"),
        code("import oscillators as osc\n\nchecks = bookkit.CheckTable('Exercise 5.3')"),
        md(f"```{{solution-start}} {label}\n:class: dropdown\n```\n\n{SECRET_TEXT}."),
        code(SECRET_CODE + "\nchecks.number('period of the lopsided test spring', '6.312', "
             "secret_quadrature_value)"),
        code("import matplotlib.pyplot as plt\nplt.plot([1, 2]);",
             mystnb={"figure": {"name": "fig-5-99", "caption": "Textbook Fig. 5.99 — test"}}),
        md("(secret-target)=\n### A heading inside the solution\n\nSee {numref}`fig-5-99`."),
        code("checks.show()", tags=["nbval-check-output"]),
        md("```{solution-end}\n```"),
    ])


def test_find_solution_blocks_pairs_markers():
    cells = exercise_nb()["cells"]
    assert solutions.find_solution_blocks(cells) == [(3, 8, "ex-5-3")]
    one = [md("```{solution-start} ex-5-1\n```\ntext\n```{solution-end}\n```")]
    assert solutions.find_solution_blocks(one) == [(0, 0, "ex-5-1")]


@pytest.mark.parametrize("cells", [
    [md("```{solution-start} a\n```")],
    [md("```{solution-end}\n```")],
    [md("```{solution-start} a\n```"), md("```{solution-start} b\n```"),
     md("```{solution-end}\n```")],
    [md("```{solution-end}\n```\n```{solution-start} a\n```")],
])
def test_unpaired_markers_raise(cells):
    with pytest.raises(solutions.SolutionMarkerError):
        solutions.find_solution_blocks(cells)


def test_strip_solutions_removes_every_cell_between_markers_inclusive():
    cells = exercise_nb()["cells"] + [
        md("````{solution} ex-5-3\nsingle-cell solution\n````"),
        code("x = 'tagged'", tags=["remove-from-student"]),
        md("after"),
    ]
    kept, places, removed = solutions.strip_solutions(cells)
    assert [_src(c) for c in kept][-1] == "after"
    assert len(removed) == 6 + 2 and places == [(3, "ex-5-3")]
    text = "\n".join(_src(c) for c in kept)
    assert "solution" not in text and SECRET_CODE not in text and "tagged" not in text


def test_student_notebook_inserts_questions_where_the_solution_was():
    nb, report = student.student_notebook(exercise_nb(), "exercise-5-03.ipynb")
    cells = nb["cells"]
    n = len(check.QUESTIONS["5.3"])
    assert report.exercise == "5.3" and report.questions == n and report.removed == 6
    assert report.labels == {"fig-5-99", "secret-target"}
    assert _src(cells[2]).startswith("import oscillators")  # set-up code stays
    inserted = cells[3:]
    assert len(inserted) == 1 + 3 * n
    for i, q in enumerate(check.QUESTIONS["5.3"]):
        question, answer, checker = inserted[1 + 3 * i: 4 + 3 * i]
        assert question["cell_type"] == "markdown" and q.text() in _src(question)
        name = answers.answer_variable("5.3", q.key)
        code = [ln for ln in _src(answer).splitlines() if not ln.startswith("#")]
        assert answer["cell_type"] == "code" and code[0] == f"{name} = ..."  # cleared first
        assert f"\n{name} = None" in _src(answer)
        assert "student-answer" in answer["metadata"]["tags"]
        assert checker["cell_type"] == "code"
        # the checker's call, as code (its arguments may go on a second line to fit the cell)
        expected = f"import oscillators as osc\n\nprint({q.call(name)})"
        assert ast.dump(ast.parse(_src(checker))) == ast.dump(ast.parse(expected))
        assert max(map(len, _src(checker).splitlines())) <= answers.LINE_LENGTH
    ids = [c["id"] for c in cells]
    assert len(ids) == len(set(ids))
    nbformat.validate(nbformat.from_dict(nb))
    assert all(c.get("outputs", []) == [] and c.get("execution_count") is None
               for c in cells if c["cell_type"] == "code")
    assert SECRET_CODE not in json.dumps(nb) and SECRET_TEXT not in json.dumps(nb)


def test_inserted_cells_run_and_report_no_answer_then_correct():
    cells = answers.question_cells("5.3", check.QUESTIONS["5.3"][2:3])
    answer_src, check_src = _src(cells[2]), _src(cells[3])
    ns: dict[str, Any] = {}
    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        exec(answer_src, ns)  # our own generated cells, as the build runs them
        exec(check_src, ns)
        exec(answer_src.replace("None", "6.312", 1), ns)
        exec(check_src, ns)
    lines = buf.getvalue().splitlines()
    assert lines[0].startswith("No answer yet") and lines[-1].startswith("✓")


def test_exercise_without_solution_gets_questions_after_its_setup():
    nb = notebook([md("# Exercise 5.9"), md("````{exercise}\n:label: ex-5-9\n\nGo.\n````"),
                   code("import oscillators as osc"), md("Closing words.")])
    out, report = student.student_notebook(nb, "exercise-5-09.ipynb")
    assert report.questions == len(check.QUESTIONS["5.9"])
    assert _src(out["cells"][3]).startswith("## Your answers")
    assert _src(out["cells"][-1]) == "Closing words."


def test_sections_get_no_questions_and_keep_their_cells():
    nb = notebook([md("# 5.1"), code("x = 1", tags=["nbval-check-output"])])
    nb["cells"][1]["outputs"] = [{"output_type": "stream", "name": "stdout", "text": "1\n"}]
    nb["cells"][1]["execution_count"] = 1
    out, report = student.student_notebook(nb, "5-1-conservative-oscillator.ipynb")
    assert report.questions == 0 and report.removed == 0 and len(out["cells"]) == 2
    assert out["cells"][1]["outputs"] == [] and out["cells"][1]["execution_count"] is None


def test_exercise_number():
    assert answers.exercise_number("ex-5-3") == "5.3"
    assert answers.exercise_number("", "exercise-5-11.ipynb") == "5.11"
    assert answers.exercise_number("sol-1", "5-1-conservative.ipynb") is None


def test_labels_and_dangling_references():
    cells = exercise_nb()["cells"]
    assert {"fig-5-99", "secret-target", "ex-5-3"} <= solutions.labels_defined(cells)
    text = ("{numref}`fig-5-99`, {ref}`the note <secret-target>`, [here](#secret-target), "
            "{numref}`fig-5-3`, {doc}`intro`")
    out = solutions.replace_dangling_references(text, {"fig-5-99", "secret-target"})
    assert out == ("textbook Fig. 5.99, the note, here, {numref}`fig-5-3`, {doc}`intro`")


def test_coverage_filter_extension():
    class Env:
        pass

    env = Env()
    env.osc_checks = {"book/exercises/exercise-5-03": [1], "book/sections/5-1": [2]}
    assert student._drop_exercise_checks(None, env) == []
    assert list(env.osc_checks) == ["book/sections/5-1"]


# =======================================================================================
# A synthetic book, built without Sphinx
# =======================================================================================
def make_repo(tmp: Path) -> Path:
    (tmp / "book" / "sections").mkdir(parents=True)
    (tmp / "book" / "exercises").mkdir()
    (tmp / "oscillators").mkdir()
    (tmp / "book" / "intro.md").write_text("# Intro\n\nWelcome. {doc}`coverage`\n")
    (tmp / "book" / "coverage.md").write_text("# Coverage\n\n```{coverage-table}\n```\n")
    (tmp / "book" / "notes.md").write_text(
        "# Notes\n\nThe figure {numref}`fig-5-99`.\n\n```{solution-start} ex-5-3\n```\n"
        "Markdown-page secret about the lopsided well and its shallow side.\n\n"
        "```{solution-end}\n```\n\nEnd.\n")
    section = notebook([md("# 5.1 Section"), md("Compare {numref}`fig-5-99` here."),
                        code("import numpy as np")])
    (tmp / "book" / "sections" / "5-1-test.ipynb").write_text(json.dumps(section))
    (tmp / "book" / "exercises" / "exercise-5-03.ipynb").write_text(json.dumps(exercise_nb()))
    config = {"title": "Test book", "exclude_patterns": ["_build"],
              "launch_buttons": {"colab_url": "https://colab.research.google.com"},
              "sphinx": {"extra_extensions": ["sphinx_exercise"]}}
    (tmp / "_config.yml").write_text(yaml.safe_dump(config))
    (tmp / "_toc.yml").write_text("format: jb-book\nroot: book/intro\n")
    return tmp


def test_build_without_sphinx_writes_a_clean_edition(tmp_path, capsys):
    repo = make_repo(tmp_path)
    assert student.build_student_edition(repo, build=False) == 0
    out = repo / "_student"
    assert (out / student.MARKER_FILE).exists()
    for rel in ("book/intro.md", "_config.yml", "_toc.yml",
                "notebooks/exercises/exercise-5-03.ipynb", "notebooks/sections/5-1-test.ipynb"):
        assert (out / rel).exists(), rel
    config = yaml.safe_load((out / "_config.yml").read_text())
    assert "bookkit.student" in config["sphinx"]["extra_extensions"]
    assert config["launch_buttons"]["colab_url"] == "" and "student" in config["title"]
    assert "notebooks" in config["exclude_patterns"]
    assert "student edition" in (out / "book" / "intro.md").read_text()
    section = (out / "book" / "sections" / "5-1-test.ipynb").read_text()
    assert "textbook Fig. 5.99" in section and "{numref}`fig-5-99`" not in section
    notes = (out / "book" / "notes.md").read_text()
    assert "lopsided" not in notes and "End." in notes and "textbook Fig. 5.99" in notes
    assert not scan(repo, out)
    assert "questions inserted" in capsys.readouterr().out


def test_the_scanner_finds_a_planted_leak(tmp_path):
    repo = make_repo(tmp_path)
    student.build_student_edition(repo, build=False)
    out = repo / "_student"
    prints = Fingerprints(repo)
    assert prints.forbidden and "period of the lopsided test spring" in prints.names
    assert "notes.md" in prints.solution
    target = out / "notebooks" / "exercises" / "exercise-5-03.ipynb"
    nb = json.loads(target.read_text())
    nb["cells"].append(md("Note: " + SECRET_TEXT[20:90]))
    target.write_text(json.dumps(nb))
    page = out / "book" / "intro.md"
    page.write_text(page.read_text() + "\n" + SECRET_CODE + "\n")
    found = scan(repo, out)
    assert any("exercise-5-03.ipynb" in p for p in found)
    assert any("intro.md" in p for p in found)
    html_page = out / "_build" / "html" / "x.html"
    html_page.parent.mkdir(parents=True)
    html_page.write_text('<div class="solution dropdown">{solution-start}</div>')
    assert "lopsid" in prints.stems and "welcom" not in prints.stems
    index = {"terms": {"lopsid": [0], "welcom": [0]}, "titleterms": {}}
    (html_page.parent / "searchindex.js").write_text(f"Search.setIndex({json.dumps(index)})")
    found = scan(repo, out)
    assert any("rendered solution" in p for p in found) and any("marker" in p for p in found)
    assert any("'lopsid'" in p for p in found) and not any("'welcom'" in p for p in found)


def test_settings_change_parameters_and_are_pointed_out(tmp_path):
    repo = make_repo(tmp_path)
    student.build_student_edition(repo, build=False, settings=["5.3:eps=0.2",
                                                               "5.3:period:x0=0.8"])
    nb = json.loads((repo / "_student" / "notebooks" / "exercises" /
                     "exercise-5-03.ipynb").read_text())
    # a checker call that is too long for the code cell has its arguments on the next line
    text = "\n".join(_src(c) for c in nb["cells"]).replace("(\n    ", "(")
    assert ("print(osc.check.exercise_5_3_period(answer_5_3_period, eps=0.2, x0=0.8))"
            in text)
    assert ("print(osc.check.exercise_5_3_energy(answer_5_3_energy, eps=0.2, x0=1.0))"
            in text)
    assert "from oscillators import check" not in text
    # eps, changed for every question, is restated; x0, changed for one, is pointed out
    statement = next(_src(c) for c in nb["cells"] if "{exercise}" in _src(c))
    assert "Take $\\varepsilon = 0.2$ and release from rest at $x(0) = 1$." in statement
    assert "the textbook's: $\\varepsilon = 0.1$.)" in statement
    notes = {c["id"]: _src(c) for c in nb["cells"] if c["id"].endswith("-q")}
    assert "differ from the exercise statement" in notes["student-5-3-period-q"]
    assert "`eps = 0.2` are this course's own" in notes["student-5-3-energy-q"]
    assert check.QUESTIONS["5.3"][2].params["eps"] == 0.1  # the registry is untouched


@pytest.mark.parametrize("setting", ["5.3:omega=2", "5.3 eps 0.2", "5.3:eps=-1.0",
                                     "5.99:eps=1"])
def test_bad_settings_raise(tmp_path, setting):
    repo = make_repo(tmp_path)
    with pytest.raises(ValueError):
        student.build_student_edition(repo, build=False, settings=[setting])
    assert student.main(["--root", str(repo), "--no-build", "--set", setting]) == 2


def test_refuses_to_replace_a_folder_that_is_not_a_student_edition(tmp_path):
    repo = make_repo(tmp_path)
    (repo / "_student").mkdir()
    (repo / "_student" / "precious.txt").write_text("keep me")
    with pytest.raises(ValueError, match="not a student edition"):
        student.build_student_edition(repo, build=False)
    assert (repo / "_student" / "precious.txt").exists()
    with pytest.raises(ValueError, match="not the book"):
        student.build_student_edition(repo / "book", build=False)


def test_unpaired_markers_stop_the_edition(tmp_path):
    repo = make_repo(tmp_path)
    nb = exercise_nb()
    nb["cells"] = nb["cells"][:-1]  # no solution-end
    (repo / "book" / "exercises" / "exercise-5-03.ipynb").write_text(json.dumps(nb))
    with pytest.raises(solutions.SolutionMarkerError, match="exercise-5-03"):
        student.build_student_edition(repo, build=False)


# =======================================================================================
# The real student edition (after `make student`)
# =======================================================================================
def test_student_edition_contains_no_solution():
    built = STUDENT / "_build" / "html"
    if not built.is_dir():
        if IN_CI:
            pytest.fail("CI=true but there is no student build (_student/_build/html): run "
                        "`make student` before `make test`")
        pytest.skip("no student build in _student/_build/html: run `make student` to scan it")
    exercises = sorted((ROOT / "book" / "exercises").glob("exercise-*.ipynb"))
    if IN_CI:
        missing = [p.name for p in exercises
                   if not (STUDENT / "notebooks" / "exercises" / p.name).exists()]
        assert not missing, f"student edition older than the book: {missing}"
    prints = Fingerprints(ROOT)
    with_solutions = [p.stem for p in exercises if p.stem in prints.solution]
    assert not exercises or with_solutions, "no solution found in the exercise notebooks"
    assert prints.forbidden or not with_solutions
    full = ROOT / "_build" / "html" / "book" / "exercises"
    for stem in with_solutions:  # the fingerprints do match the full edition
        page = full / f"{stem}.html"
        if page.exists() and page.stat().st_mtime >= (ROOT / "book" / "exercises" /
                                                       f"{stem}.ipynb").stat().st_mtime:
            text = html.unescape(re.sub(r"<[^>]+>", " ", page.read_text(encoding="utf-8")))
            own = sum(1 for where in prints.forbidden.values() if where == stem)
            found = sum(1 for _, where in prints.hits(text) if where == stem)
            assert found >= 0.5 * own, f"only {found} of {own} fingerprints of {stem} match "\
                                       "its full-edition page: the scanner would miss leaks"
    problems = scan(ROOT, STUDENT, prints)
    assert not problems, f"{len(problems)} leaks, e.g.:\n" + "\n".join(problems[:25])
