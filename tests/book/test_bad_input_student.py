"""Bad input to the student builder and stale answers in its cells (issue #19)."""

from __future__ import annotations

import ast
import contextlib
import io
import re
from pathlib import Path
from typing import Any

import pytest

from bookkit import answers, student
from oscillators.teaching import check


def _repo(tmp_path: Path) -> Path:
    root = tmp_path / "repo"
    (root / "book").mkdir(parents=True)
    (root / "book" / "intro.md").write_text("# Intro\n")
    (root / "_config.yml").write_text("title: Demo\n")
    (root / "_toc.yml").write_text("format: jb-book\nroot: book/intro\n")
    return root


def test_out_inside_the_sources_is_refused(tmp_path: Path) -> None:
    root = _repo(tmp_path)
    with pytest.raises(ValueError, match="inside the book sources"):
        student.build_student_edition(root, root / "book" / "_student", build=False)
    assert not (root / "book" / "_student").exists()
    with pytest.raises(ValueError, match="contains the book's repository"):
        student.build_student_edition(root, root, build=False)


def test_out_a_file_is_refused(tmp_path: Path) -> None:
    root = _repo(tmp_path)
    (root / "afile").write_text("x")
    with pytest.raises(ValueError, match="is a file, not a folder"):
        student.build_student_edition(root, root / "afile", build=False)
    with pytest.raises(ValueError, match="is a file, not a folder"):
        student.build_student_edition(root, root / "afile" / "sub", build=False)


def test_out_a_symlink_is_refused(tmp_path: Path) -> None:
    root = _repo(tmp_path)
    (root / "real").mkdir()
    (root / "real" / "keep.txt").write_text("keep")
    (root / "_student").symlink_to(root / "real")
    with pytest.raises(ValueError, match="symbolic link"):
        student.build_student_edition(root, build=False)
    assert (root / "real" / "keep.txt").exists()


def test_main_reports_a_bad_out_as_an_error(tmp_path: Path,
                                            capsys: pytest.CaptureFixture[str]) -> None:
    root = _repo(tmp_path)
    status = student.main(["--root", str(root), "--no-build", "--out",
                           str(root / "book" / "_student")])
    assert status == 2 and "inside the book sources" in capsys.readouterr().err


def test_string_value_for_a_number_is_refused() -> None:
    with pytest.raises(ValueError, match=r"eps must be a number.*the string '0\.2'"):
        answers.apply_settings(["5.3:eps='0.2'"])


def test_formula_setting_is_still_accepted() -> None:
    _registry, changed = answers.apply_settings(["5.9:f=(1 - v**2)*v"])
    assert changed["5.9"]["a-eta"]["f"] == "(1 - v**2)*v"


def test_unclosed_orbit_setting_names_eps_x0_and_the_release_point() -> None:
    with pytest.raises(ValueError) as info:
        answers.apply_settings(["5.3:eps=-5"])
    message = str(info.value)
    assert "eps = -5" in message and "x0 = 1" in message and "release point" in message
    assert "0 < x0 < 0.2" in message


def _run(source: str, ns: dict[str, Any]) -> str:
    buf = io.StringIO()
    with contextlib.redirect_stdout(buf), contextlib.suppress(NameError):
        exec(source, ns)  # our own generated cells, as a student runs them
    return buf.getvalue()


def test_failed_answer_cell_leaves_no_stale_answer() -> None:
    cells = answers.question_cells("5.9", check.QUESTIONS["5.9"])
    answer_src, check_src = cells[2]["source"], cells[3]["source"]
    ns: dict[str, Any] = {}
    _run(answer_src.replace("None", '"a*(4 - a**2)/8"', 1), ns)
    assert _run(check_src, ns).startswith("✓")
    _run(answer_src.replace("None", "a/2 - a**3/8", 1), ns)  # NameError: a is not defined
    assert _run(check_src, ns).startswith("No answer yet")


def test_each_question_has_its_own_answer_variable() -> None:
    for exercise, qs in check.QUESTIONS.items():
        cells = answers.question_cells(exercise, qs)
        names = [answers.answer_variable(exercise, q.key) for q in qs]
        assert len(set(names)) == len(names)
        for i, name in enumerate(names):
            assert name.isidentifier()
            code = [ln for ln in cells[2 + 3 * i]["source"].splitlines()
                    if not ln.startswith("#")]
            assert code[0] == f"{name} = ..."  # cleared before it is set
            assert re.search(rf"\(\s*{name}\b", cells[3 + 3 * i]["source"])
            # the checker cell is the registry's call, as code, within the cell's width
            call = f"import oscillators as osc\n\nprint({qs[i].call(name)})"
            src = cells[3 + 3 * i]["source"]
            assert ast.dump(ast.parse(src)) == ast.dump(ast.parse(call)), src
            assert max(map(len, src.splitlines())) <= answers.LINE_LENGTH, src
