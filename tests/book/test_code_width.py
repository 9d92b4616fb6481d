"""No code cell of the built pages needs sideways scrolling at 1280 px.

At a 1280 px wide window the theme shows ``CODE_WIDTH`` characters of a code cell (the
width of ``div.cell_input pre`` over that of a character of its font, measured here), and
``SOLUTION_WIDTH`` in an exercise's solution, an admonition. The notebooks are linted at
those line lengths (``book/ruff.toml``, ``book/exercises/ruff.toml``, through ``ruff check
.`` in ``tests/test_lint.py``). In headless Chromium (the visits of ``test_browser.py``,
offline, solutions opened), every ``pre`` of a code cell fits: its ``scrollWidth`` is not
above its ``clientWidth``; that is measured on every page of both editions during their
accessibility audits (``test_accessibility.py``), which visit each page once.
"""

from __future__ import annotations

import pathlib
import tomllib

import pytest
from builtsite import ROOT

pytest.importorskip("playwright.sync_api")
from test_browser import browser, visit  # noqa: F401  (the fixtures, shared)

#: what ``book/ruff.toml`` sets for the notebooks, and ``book/exercises/ruff.toml`` for the
#: exercises, whose code is mostly in solutions
CODE_WIDTH = tomllib.loads((ROOT / "book" / "ruff.toml").read_text())["line-length"]
SOLUTION_WIDTH = tomllib.loads(
    (ROOT / "book" / "exercises" / "ruff.toml").read_text())["line-length"]

_WIDTHS = """() => [...document.querySelectorAll('div.cell_input pre')].map(pre => {
    const style = getComputedStyle(pre);
    const probe = document.createElement('span');
    probe.textContent = 'x'.repeat(100);
    pre.appendChild(probe);
    const char = probe.getBoundingClientRect().width / 100;
    probe.remove();
    const inner = pre.clientWidth - parseFloat(style.paddingLeft)
                  - parseFloat(style.paddingRight);
    return {fits: Math.floor(inner / char), scroll: pre.scrollWidth, client: pre.clientWidth,
            solution: pre.closest('.solution') !== null,
            text: pre.textContent.split('\\n').reduce((a, b) => a.length > b.length ? a : b)};
})"""


def _open_solutions(v) -> None:
    for title in v.page.locator(".solution.dropdown > .admonition-title").all():
        title.click()
    v.page.wait_for_timeout(300)  # the toggle's transition


def test_the_lint_line_lengths_are_what_the_theme_shows_at_1280_px(visit):  # noqa: F811
    v = visit("book/exercises/exercise-5-03.html")
    _open_solutions(v)
    widths = v.page.evaluate(_WIDTHS)
    assert {w["fits"] for w in widths if not w["solution"]} == {CODE_WIDTH}, widths[0]
    assert {w["fits"] for w in widths if w["solution"]} == {SOLUTION_WIDTH}, widths[-1]


def test_the_notebook_configs_extend_the_project_config():
    config = tomllib.loads((ROOT / "book" / "ruff.toml").read_text())
    assert pathlib.Path(config["extend"]).name == "pyproject.toml"
    assert "E501" not in str(config["lint"]["per-file-ignores"])
    exercises = tomllib.loads((ROOT / "book" / "exercises" / "ruff.toml").read_text())
    assert exercises["extend"] == "../ruff.toml"
    assert SOLUTION_WIDTH < CODE_WIDTH
