"""The code cells are laid out at the line length the notebooks are formatted at.

The notebooks are formatted and linted at ``CODE_WIDTH`` characters (``book/ruff.toml``:
``ruff format`` and ``ruff check .`` in ``tests/test_lint.py``), one width for the whole
book, which the student edition's generated answer cells use too. That every code cell of
the built pages shows at least ``CODE_WIDTH`` characters at a 1280 px wide window (the
width of ``div.cell_input pre`` over that of a character of its font), solutions and check
cells opened, and that none needs sideways scrolling, is measured in headless Chromium on
every page of both editions during their accessibility audits
(``test_accessibility.py``, ``test_accessibility_student.py``), which visit each page once.
"""

from __future__ import annotations

import pathlib
import tomllib

from builtsite import ROOT

#: what ``book/ruff.toml`` sets for the notebooks
CODE_WIDTH = tomllib.loads((ROOT / "book" / "ruff.toml").read_text())["line-length"]


def test_the_notebook_config_extends_the_project_config():
    config = tomllib.loads((ROOT / "book" / "ruff.toml").read_text())
    assert pathlib.Path(config["extend"]).name == "pyproject.toml"
    assert "E501" not in str(config["lint"]["per-file-ignores"])
    assert CODE_WIDTH == 88
    # one width for the whole book: no folder below book/ sets another
    assert sorted(p.relative_to(ROOT) for p in (ROOT / "book").rglob("*ruff.toml")) == [
        pathlib.Path("book/ruff.toml")]


def test_the_student_editions_generated_cells_are_laid_out_at_the_same_width():
    from bookkit import answers

    assert answers.LINE_LENGTH == CODE_WIDTH
