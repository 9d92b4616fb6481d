"""The page shows the physics: check registrations stand in cells of their own, collapsed.

A code cell that only registers checks (``checks.number(...)``, ...) is tagged
``check-registration`` (:mod:`bookkit.check_cells`); no other cell is. On the built pages
those cells' source is collapsed behind one button and in the single page the PDF is
printed from they are left out, while the check tables stay. Of the code lines a reader
sees without clicking a toggle (a solution's code counted as seen: it is what the reader
opens a solution for), check registrations make at most a tenth, on every page of both
editions and in the PDF; before the cells were split they made 46 % (counted this way).
"""

from __future__ import annotations

import pathlib
from typing import Any

import pytest
from bs4 import BeautifulSoup
from bs4.filter import ElementFilter
from builtsite import ROOT, chapter_pages, require, require_site, require_student_site

from bookkit import notebooks as nbf
from bookkit.check_cells import PROMPT_SHOW, TAG, code_lines, registration_lines
from bookkit.pdf import pdf_path

NOTEBOOKS = sorted((ROOT / "book").rglob("*.ipynb"))
#: the largest share of check registrations in the code a reader sees
MAX_SHARE = 0.10


def _only_registers(cell: dict) -> bool:
    source = nbf.cell_source(cell)
    return code_lines(source) > 0 and registration_lines(source) == code_lines(source)


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_tagged_cells_only_register_checks_and_still_run(path):
    for cell in nbf.load(path)["cells"]:
        tags = cell["metadata"].get("tags", [])
        if cell["cell_type"] != "code":
            continue
        if TAG in tags:
            assert _only_registers(cell), nbf.cell_source(cell)[:200]
            assert not {"skip-execution", "nbval-skip", "remove-cell"} & set(tags), tags
        else:
            # a cell of nothing but registrations is tagged, so that it is collapsed
            assert not _only_registers(cell), nbf.cell_source(cell)[:200]


class _CellInputsAndToggles(ElementFilter):
    """Builds only the ``details`` toggles and the ``div.cell_input`` blocks (with all
    they hold) of a page: what :func:`_cell_inputs` reads, a third less work than the
    whole tree of the 34 pages. A block inside a toggle is built as part of the toggle,
    so its ``details`` parents are all there."""

    def allow_tag_creation(self, nsprefix: str | None, name: str, attrs: Any) -> bool:
        classes = (attrs or {}).get("class") or ""
        classes = classes.split() if isinstance(classes, str) else classes
        return name == "details" or (name == "div" and "cell_input" in classes)

    def allow_string_creation(self, string: str) -> bool:
        return False  # text outside them


def _cell_inputs(page: pathlib.Path) -> list[tuple[str, bool]]:
    """(source, collapsed) of every code cell's input on a built page."""
    soup = BeautifulSoup(page.read_text(encoding="utf-8"), "html.parser",
                         parse_only=_CellInputsAndToggles())
    out = []
    for block in soup.select("div.cell_input"):
        pre = block.find("pre")
        collapsed = any("hide" in d.get("class", []) for d in block.find_parents("details"))
        out.append((pre.get_text() if pre else "", collapsed))
    return out


def _share(inputs: list[tuple[str, bool]]) -> tuple[int, int]:
    seen = [source for source, collapsed in inputs if not collapsed]
    return sum(map(registration_lines, seen)), sum(map(code_lines, seen))


def _notebook_pages(site: pathlib.Path) -> list[pathlib.Path]:
    return [site / page for page in chapter_pages()
            if (ROOT / page).with_suffix(".ipynb").exists()]


@pytest.mark.parametrize("edition", ["full", "student"])
def test_check_registrations_are_at_most_a_tenth_of_the_code_a_reader_sees(edition):
    site = require_site() if edition == "full" else require_student_site()
    pages = _notebook_pages(site)
    assert len(pages) == 16
    registering = shown = 0
    crowded = []
    for page in pages:
        r, n = _share(_cell_inputs(page))
        registering, shown = registering + r, shown + n
        if r > MAX_SHARE * n:
            crowded.append(f"{page.name}: {r} of {n} lines")
    assert shown > 1000
    assert registering <= MAX_SHARE * shown, f"{registering} of {shown} lines register checks"
    assert crowded == [], crowded  # and so does every single page


def test_check_cells_are_collapsed_behind_one_button():
    site = require_site()
    page = site / "book" / "exercises" / "exercise-5-03.html"
    soup = BeautifulSoup(page.read_text(encoding="utf-8"), "html.parser")
    cells = soup.select(f"div.cell.tag_{TAG}")
    assert len(cells) > 5
    for cell in cells:
        details = cell.find("details")
        assert details is not None and "open" not in details.attrs
        assert details.find("summary").get_text(" ", strip=True).startswith(PROMPT_SHOW)
        assert details.find("div", class_="cell_input") is not None
    # the check table is shown, not collapsed
    table = soup.find("table", class_="osc-checks")
    assert table is not None and not table.find_parents("details")


@pytest.mark.parametrize("edition", ["full", "student"])
def test_the_pdf_leaves_the_check_cells_out_and_keeps_the_tables(edition):
    root = ROOT if edition == "full" else ROOT / "_student"
    require(pdf_path(root).exists(), f"no {pdf_path(root).relative_to(ROOT)}: run `make pdf`")
    single = root / "_build" / "singlehtml" / "index.html"
    text = single.read_text(encoding="utf-8")
    assert f"tag_{TAG}" not in text
    # every chapter's table; in the student edition the exercises' tables went with their
    # solutions
    assert text.count('<table class="osc-checks"') >= (16 if edition == "full" else 4)
    registering, shown = _share(_cell_inputs(single))
    assert shown > 1000
    assert registering <= MAX_SHARE * shown, f"{registering} of {shown} lines register checks"
