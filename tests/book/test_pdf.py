"""The PDFs of ``make pdf``: the whole book and the student edition, read back with poppler.

``pdftotext`` gives the text layer, one page per form feed; each chapter starts on a new
sheet with its title. The tests find every chapter title, every textbook figure's caption
(all 32 in the full book), a row of each chapter's check table, as many colour images on
each chapter's pages as the chapter has figures (``pdfimages -list``; the grey ones are the
clip masks Chromium writes), no image the size of a sheet, and no math left as TeX outside
the printed code. They fail
under CI when a PDF is missing and skip locally (``make pdf``).
"""

from __future__ import annotations

import collections
import functools
import html as html_lib
import json
import re
import shutil
import subprocess

import pytest
from builtsite import ROOT, require

from bookkit import notebooks as nbf
from bookkit.execute import toc_notebooks
from bookkit.pdf import pdf_path

EDITIONS = {"full": ROOT, "student": ROOT / "_student"}


def squash(text: str) -> str:
    """Text without white space, hyphens and quote variants (pdftotext joins wrapped lines
    and drops the hyphen at a line end)."""
    return re.sub(r"[\s\-‐‑]+", "", text.replace("’", "'").replace("‘", "'"))


@functools.cache
def pdf_pages(edition: str) -> list[str]:
    path = pdf_path(EDITIONS[edition])
    require(path.exists(), f"no {path.relative_to(ROOT)}: run `make pdf`")
    require(shutil.which("pdftotext") is not None, "no pdftotext (apt-get install poppler-utils)")
    text = subprocess.run(["pdftotext", str(path), "-"], check=True, capture_output=True,
                          text=True).stdout
    return text.split("\f")


def chapters(edition: str) -> list[tuple[str, dict]]:
    """(title, notebook) of every chapter, in the order of the table of contents."""
    out = []
    for path in toc_notebooks(EDITIONS[edition]):
        nb = nbf.load(path)
        for cell in nb["cells"]:
            m = re.search(r"^# (.+)$", nbf.cell_source(cell), re.M)
            if cell["cell_type"] == "markdown" and m:
                out.append((m.group(1).strip(), nb))
                break
    return out


def chapter_pages(edition: str) -> dict[str, range]:
    """The pages (1-based) of each chapter: from the sheet its title opens to the next."""
    pages = pdf_pages(edition)
    starts = {}
    for title, _ in chapters(edition):
        want = squash(title)
        for number, page in enumerate(pages, 1):
            lines = [ln for ln in page.splitlines() if ln.strip()][1:]  # below the header
            if squash(" ".join(lines[:3])).startswith(want) and number > max(starts.values(),
                                                                            default=0):
                starts[title] = number
                break
    bounds = [*starts.values(), len(pages) + 1]
    return {t: range(a, b) for t, a, b in zip(starts, bounds, bounds[1:], strict=False)}


def check_tables(edition: str) -> list[list[tuple[str, list[str]]]]:
    """Per chapter, its check tables as (page name, row names), from its built HTML page."""
    site = EDITIONS[edition] / "_build" / "html"
    out = []
    for path in toc_notebooks(EDITIONS[edition]):
        page = site / path.relative_to(EDITIONS[edition]).with_suffix(".html")
        tables = [json.loads(html_lib.unescape(raw))
                  for raw in re.findall(r'data-checks="([^"]*)"', page.read_text("utf-8"))]
        out.append([(t["page"], [e["name"] for e in t["entries"]]) for t in tables])
    return out


@pytest.mark.parametrize("edition", EDITIONS)
def test_every_chapter_opens_a_sheet_with_its_title(edition):
    found = chapter_pages(edition)
    titles = [t for t, _ in chapters(edition)]
    assert len(titles) == 16
    assert list(found) == titles, set(titles) - set(found)


def test_all_32_textbook_figure_captions_are_in_the_full_book():
    text = squash(" ".join(pdf_pages("full")))
    missing = [n for n in range(1, 33) if squash(f"Textbook Fig. 5.{n} ") + "—" not in text]
    assert missing == [], f"captions not found: Textbook Fig. 5.{missing}"


@pytest.mark.parametrize("edition", EDITIONS)
def test_every_figure_caption_of_the_edition_is_printed(edition):
    text = squash(" ".join(pdf_pages(edition)))
    captions = [c["metadata"]["mystnb"]["figure"]["caption"] for _, nb in chapters(edition)
                for c in nb["cells"] if c["metadata"].get("mystnb", {}).get("figure")]
    assert captions
    missing = [c[:50] for c in captions if squash(c[:60]) not in text]
    assert missing == []


@pytest.mark.parametrize("edition", EDITIONS)
def test_a_check_table_row_of_every_chapter_is_printed(edition):
    pages = pdf_pages(edition)
    ranges = chapter_pages(edition)
    missing, with_tables = [], 0
    for (title, _), tables in zip(chapters(edition), check_tables(edition), strict=True):
        if not tables:  # the student edition's exercises have checkers, no check table
            assert edition == "student" and title.startswith("Exercise"), title
            continue
        with_tables += 1
        text = squash(" ".join(pages[p - 1] for p in ranges[title]))
        printed = [name for table, rows in tables if squash(f"Check table: {table}") in text
                   for name in rows if squash(name) in text]
        if not printed:
            missing.append(title)
    assert missing == [] and with_tables >= 4


def pdf_images(edition: str) -> list[list[str]]:
    """The fields of each image of ``pdfimages -list`` (page, num, type, width, height,
    color, comp, bpc, enc, interp, object, ID, x-ppi, y-ppi, size, ratio)."""
    pdf_pages(edition)  # requires the PDF
    listing = subprocess.run(["pdfimages", "-list", str(pdf_path(EDITIONS[edition]))],
                             check=True, capture_output=True, text=True).stdout
    return [line.split() for line in listing.splitlines()[2:]]


@pytest.mark.parametrize("edition", EDITIONS)
def test_no_sheet_carries_a_page_sized_image(edition):
    # what Chromium prints for a shadow that a page break cuts: a grey raster mask the
    # size of the sheet, on every sheet of the box (the admonitions' shadows made 250 of
    # them, until bookkit.pdf removed every shadow); no figure is half a sheet
    sheet = 595.0 * 842.0  # A4, in points
    big = [f for f in pdf_images(edition)
           if int(f[3]) / int(f[12]) * int(f[4]) / int(f[13]) * 72**2 > sheet / 2]
    assert big == [], f"{len(big)} page-sized images, the first on sheet {big[0][0]}"


@pytest.mark.parametrize("edition", EDITIONS)
def test_every_chapter_has_its_figures_as_images(edition):
    colour = collections.Counter(int(f[0]) for f in pdf_images(edition)
                                 if f[2] == "image" and f[5] != "gray")
    single = (EDITIONS[edition] / "_build" / "singlehtml" / "index.html").read_text(
        encoding="utf-8")
    parts = re.split(r'<span id="document-([^"]+)"></span>', single)
    # an image is a figure's <img>, the frame of an explorer's player (its src is set by
    # the player's script) or a live explorer's canvas (printed as its picture); the pages
    # between two chapters' sheets (the coverage page's thumbnails after the last
    # exercise, say) count for the chapter before them
    docs = parts[1::2]
    images = [len(re.findall(r'<img [^>]*(?:src="(?:\.\./)*_images/|id="_anim_img)'
                             r'|<div class="osc-live"', body))
              for body in parts[2::2]]
    ranges = chapter_pages(edition)
    chapter_docs = [nb_path.relative_to(EDITIONS[edition]).with_suffix("").as_posix()
                    for nb_path in toc_notebooks(EDITIONS[edition])]
    starts = [docs.index(doc) for doc in chapter_docs]
    counts = {}
    for (title, _), a, b in zip(chapters(edition), starts, [*starts[1:], len(docs)],
                                strict=True):
        counts[title] = (sum(colour[p] for p in ranges[title]), sum(images[a:b]))
    wrong = {t: c for t, c in counts.items() if c[0] != c[1]}
    assert wrong == {}, f"(printed, expected) images: {wrong}"
    # every chapter of the full book has figures; the student edition loses those of the
    # solutions, and some exercises then have none
    with_figures = [t for t, (_, expected) in counts.items() if expected]
    assert len(with_figures) == 16 if edition == "full" else len(with_figures) >= 4


def code_text(edition: str) -> str:
    """The printed code: the text of every ``<pre>`` of the single page, squashed."""
    pdf_pages(edition)  # requires the PDF (and with it the single page)
    single = (EDITIONS[edition] / "_build" / "singlehtml" / "index.html").read_text("utf-8")
    blocks = re.findall(r"<pre[^>]*>(.*?)</pre>", single, re.S)
    return squash(" ".join(html_lib.unescape(re.sub(r"<[^>]+>", "", b)) for b in blocks))


@pytest.mark.parametrize("edition", EDITIONS)
def test_math_is_typeset_no_tex_left_outside_the_code(edition):
    code = code_text(edition)
    raw = [line for page in pdf_pages(edition) for line in page.splitlines()
           if ("$" in line or "\\frac" in line) and squash(line) not in code]
    assert raw == [], raw[:10]


@pytest.mark.parametrize("edition", EDITIONS)
def test_every_line_of_every_cell_output_is_printed_whole(edition):
    # a line that ran past the sheet's edge would be cut off and missing from the text layer
    # (read with -layout, which keeps the columns of a printed table on their line)
    path = pdf_path(EDITIONS[edition])
    pdf_pages(edition)  # requires the PDF
    text = squash(subprocess.run(["pdftotext", "-layout", str(path), "-"], check=True,
                                 capture_output=True, text=True).stdout)
    single = (EDITIONS[edition] / "_build" / "singlehtml" / "index.html").read_text("utf-8")
    outputs = re.findall(r'<div class="cell_output[^"]*">(.*?)</div>\s*</div>', single, re.S)
    lines = [squash(html_lib.unescape(re.sub(r"<[^>]+>", "", line)))
             for out in outputs for pre in re.findall(r"<pre[^>]*>(.*?)</pre>", out, re.S)
             for line in pre.splitlines()]
    lines = [line for line in lines if line]
    assert len(lines) > (100 if edition == "full" else 20)
    missing = [line for line in lines if line not in text]
    assert missing == [], missing[:5]
