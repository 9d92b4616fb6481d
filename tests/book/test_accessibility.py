"""One visit to every page of both built editions, in headless Chromium: an axe-core audit
(issue #17), the checks every page must pass in a browser, and the live explorers worked.

The full edition (``_build/html``) is audited in two halves: here every page but the
exercises, and the twelve exercise pages in ``test_accessibility_exercises.py``, which
runs this module's tests on its own half; the student edition (``_student/_build/html``)
in ``test_accessibility_student.py``. Three modules, so that under ``pytest -n 2 --dist
loadfile`` they share the two cores. Each page is loaded in one browser context, one after
the other, with every request to another host blocked and counted (none is allowed), its math
typeset and its collapsed blocks opened, and audited by axe-core against WCAG 2.0 and 2.1,
levels A and AA. The audit must find nothing.

The axe-core that runs is the version pinned in the Makefile (AXE_CORE, 4.14.1), which
``make venv`` installs with npm into the virtual environment, so nothing is downloaded at
test time; ``axe-playwright-python`` only drives it (:func:`builtsite.axe`, used by every
test that runs axe). Not the axe it bundles (4.12.1): that one's colour-contrast rule is
3-4 times slower (its Color class, fixed upstream in dequelabs/axe-core PR #5323), and it
leaves out WCAG 2.5.3 Label in Name (``label-content-name-mismatch``, then experimental),
which the book's frame now passes (``book/_templates``, :mod:`bookkit.aria`).

Colour contrast, by far the costliest rule, is measured on every page except inside the
code cells' source (``.cell_input``), whose thousands of highlighted tokens take most of
its time and have the same colours on every page (one Pygments stylesheet): those are
measured in full on ``CODE_PAGE``, the page with the most code. Every other rule sees every
element of every page. So each page has one axe run of every rule on the whole page, with
the colour-contrast rule told to leave out the code cells' source (``CONTRAST_OUTSIDE_CODE``,
an ``axe.configure`` of that rule's selector, made each time axe is injected); on
``CODE_PAGE`` the rule is left as axe ships it. One run instead of two (every rule outside
the code cells' source, then every rule but contrast inside it, which covered the same)
saves the second run's setup on each page: over the full edition's audit, 151 and 141 CPU
s against 140 and 167 (two runs each, alternated), a saving within this machine's noise.

Images whose alt text is missing are reported as such (``image-alt``): alt
texts come from the figure cells' metadata.

The same visit records what a reader's browser must do on every page: load with no console
error and no request leaving the machine, typeset all its math with the MathJax served from
the build, load every image, and (on the exercise pages) show each solution collapsed until
its title is clicked. It measures the code cells, solutions and check cells opened: none
scrolls sideways at 1280 px, and each shows at least the line length the notebooks are
formatted at (``test_code_width.CODE_WIDTH``, the ``line-length`` of ``book/ruff.toml``).
On three pages of the full edition (``SCREENSHOTS``) it takes a screenshot for a person to
look at, into ``_build/screenshots``. One visit per page, since loading and typesetting a
page costs more than any of the checks.

On each page of the full edition with a live explorer, the explorers are worked (held to
the Python engine, clicked, driven from the keyboard: :func:`live_explorers.check_live_page`)
once its blocks are open and before axe runs, so that axe audits the explorers in the
state a reader's clicks and keys leave them in, and a console error they cause is caught.

A page of the student edition whose article is byte-identical to the same page of the full
edition (:func:`same_article_pages`) is not visited again: everything it shows a reader
was audited on the full edition's page, and the page frame around it is audited on every
other page. Its images are checked on disk instead.
"""

from __future__ import annotations

import json
import pathlib
import re
from dataclasses import dataclass, field

import pytest
from builtsite import SITE, axe
from live_explorers import LIVE_PAGES, check_live_page
from test_browser import browser  # noqa: F401 (the fixture, reused)
from test_code_width import CODE_WIDTH

from bookkit.local_browser import record_external

pytest.importorskip("axe_playwright_python.sync_playwright")

TAGS = ["wcag2a", "wcag2aa", "wcag21a", "wcag21aa"]
OPTIONS = {"runOnly": {"type": "tag", "values": TAGS}, "resultTypes": ["violations"]}
CONTRAST = "color-contrast"
# the code cells' tokens are measured for contrast on this page only (same stylesheet on all)
CODE_PAGE = "book/sections/5-3-self-excited-oscillator.html"
# page -> what to scroll into view for its screenshot: typeset math and a figure on each
SCREENSHOTS = {
    "book/intro.html": "table",
    "book/sections/5-1-conservative-oscillator.html": "#fig-5-3",
    "book/exercises/exercise-5-03.html": ".solution.dropdown img",
}
#: the pages without math (every other page must have its math typeset)
WITHOUT_MATH = {"book/coverage.html", "book/errata.html", "book/instructors.html",
                "genindex.html", "prf-prf.html", "search.html"}
#: axe.configure's argument: colour contrast everywhere but in the code cells' source
CONTRAST_OUTSIDE_CODE = json.dumps(
    {"rules": [{"id": CONTRAST, "selector": "*:not(.cell_input, .cell_input *)"}]})
# every collapsed block open (solutions, toggles, <details>), so that axe sees its content:
# one click on each collapsed block's toggle button (for an admonition the click reaches its
# title's handler, as a reader's click on the title does; a second click, on the title and
# then on its button, would close it again)
OPEN_ALL = """() => {
  document.querySelectorAll('details').forEach(d => { d.open = true; });
  document.querySelectorAll('button.toggle-button').forEach(b => {
    const item = document.getElementById(b.dataset.target);
    if (item && item.classList.contains('toggle-hidden')) b.click(); });
}"""


#: Every ``pre`` of a code cell that needs sideways scrolling (its ``scrollWidth`` above its
#: ``clientWidth``), measured after the audit, when the opened blocks have finished opening.
WIDE_CODE = """() => [...document.querySelectorAll('div.cell_input pre')]
    .filter(pre => pre.offsetParent !== null && pre.scrollWidth > pre.clientWidth)
    .map(pre => pre.textContent.split('\\n').reduce((a, b) => a.length > b.length ? a : b))"""
#: The shown ``pre``s of the code cells: how many (a page whose blocks did not open would
#: show fewer), how many are in a solution, and each that shows fewer than ``width``
#: characters (its inner width over that of a character of its font).
SHOWN_CODE = """(width) => {
  const shown = [...document.querySelectorAll('div.cell_input pre')]
    .filter(pre => pre.offsetParent !== null);
  const narrow = shown.filter(pre => {
    const style = getComputedStyle(pre);
    const probe = document.createElement('span');
    probe.textContent = 'x'.repeat(100);
    pre.appendChild(probe);
    const char = probe.getBoundingClientRect().width / 100;
    probe.remove();
    const inner = pre.clientWidth - parseFloat(style.paddingLeft)
                  - parseFloat(style.paddingRight);
    return Math.floor(inner / char) < width; });
  return {shown: shown.length, narrow: narrow.map(pre => pre.textContent.slice(0, 60)),
          in_solutions: shown.filter(pre => pre.closest('.solution') !== null).length};
}"""
#: The theme's scan for scrollable blocks (debounced) has run since the blocks opened: every
#: block that scrolls has a tab stop. A page where it never runs fails here, by time-out.
SETTLED = """() => [...document.querySelectorAll('pre, .cell_output > .output')]
    .every(e => !(e.scrollWidth > e.clientWidth || e.scrollHeight > e.clientHeight)
                || e.tabIndex === 0)"""
#: No animation is running: the opened blocks have faded in (``collapsed-fade-in``, the
#: toggles' opacity transition), so that colour contrast is measured on their final colours.
STILL = "() => document.getAnimations().every(a => a.playState !== 'running')"
#: The text of every math element MathJax left untypeset.
UNTYPESET = """() => [...document.querySelectorAll('.math')]
    .filter(e => !e.querySelector('mjx-container')).map(e => e.textContent.slice(0, 60))"""
#: Every image that did not load.
BROKEN_IMAGES = """() => [...document.images]
    .filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.src)"""
#: For each exercise solution: is its body (what follows its title) shown?
#: (Shown as Playwright defines it: a box of some size, not ``visibility: hidden``; the
#: collapsed body keeps ``display``, so ``checkVisibility()`` would call it shown.)
SOLUTIONS_SHOWN = """() => [...document.querySelectorAll('.solution.dropdown')].map(s => {
    const body = s.querySelector(':scope > :not(.admonition-title)');
    if (body === null) return false;
    const box = body.getBoundingClientRect();
    return box.width > 0 && box.height > 0 && getComputedStyle(body).visibility !== 'hidden';
    })"""


@dataclass
class Audit:
    """What one pass over the pages of an edition found (each page is visited once)."""

    #: the pages of the pass (redirects left out), audited or ``shared``
    pages: list[str] = field(default_factory=list)
    violations: list[str] = field(default_factory=list)
    external: list[str] = field(default_factory=list)
    wide_code: list[str] = field(default_factory=list)
    #: code cells that show fewer than CODE_WIDTH characters
    narrow_code: list[str] = field(default_factory=list)
    #: page -> how many code cells of its solutions are shown (pages with solutions only)
    solution_code: dict[str, int] = field(default_factory=dict)
    code_cells: int = 0
    audited: int = 0
    errors: list[str] = field(default_factory=list)
    untypeset: list[str] = field(default_factory=list)
    broken_images: list[str] = field(default_factory=list)
    typeset_pages: int = 0
    #: exercise page -> (solutions shown at load, shown once their titles were clicked)
    solutions: dict[str, tuple[list[bool], list[bool]]] = field(default_factory=dict)
    #: pages not visited, since the other edition's page has the same article
    shared: list[str] = field(default_factory=list)
    #: the screenshots written (SCREENSHOTS, full edition only)
    screenshots: list[pathlib.Path] = field(default_factory=list)
    #: page with live explorers -> the first of its live checks that failed ("" if none)
    live: dict[str, str] = field(default_factory=dict)


ARTICLE = re.compile(r'<article class="bd-article"[^>]*>(.*?)</article>', re.S)
IMAGE = re.compile(r'<img [^>]*src="([^"]+)"')


def same_article_pages(full: pathlib.Path, other: pathlib.Path) -> list[str]:
    """The pages of the built site ``other`` whose article is byte-identical to the article
    of the same page of ``full`` (none where ``full`` is not built)."""
    same = []
    for path in site_pages(other):
        mine, theirs = other / path, full / path
        if not theirs.exists():
            continue
        a = ARTICLE.search(mine.read_text(encoding="utf-8"))
        b = ARTICLE.search(theirs.read_text(encoding="utf-8"))
        if a and b and a.group(1) == b.group(1):
            same.append(path)
    return same


def missing_images(root: pathlib.Path, path: str) -> list[str]:
    """The local images the article of ``path`` shows that are not in the site ``root``."""
    article = ARTICLE.search((root / path).read_text(encoding="utf-8"))
    sources = IMAGE.findall(article.group(1)) if article else []
    return [f"{path}: {src}" for src in sources if not src.startswith("data:")
            and not ((root / path).parent / src.split("#")[0]).resolve().is_file()]


def site_pages(root: pathlib.Path) -> list[str]:
    """Every HTML page of a built site (not the theme's templates or the sources)."""
    return sorted(str(p.relative_to(root)) for p in root.rglob("*.html")
                  if not {"_static", "_sources"} & set(p.relative_to(root).parts))


def _is_redirect(root: pathlib.Path, path: str) -> bool:
    return 'http-equiv="Refresh"' in (root / path).read_text(encoding="utf-8")


def edition_pages(root: pathlib.Path) -> list[str]:
    """The pages of the built site ``root`` a reader reads: all but the redirect
    (``index.html``, only a refresh to the first chapter)."""
    return [path for path in site_pages(root) if not _is_redirect(root, path)]


def is_exercise(path: str) -> bool:
    """Whether ``path`` is an exercise page (the half ``test_accessibility_exercises.py``
    audits)."""
    return "/exercises/" in path


def screenshot(page, path: str, folder: pathlib.Path) -> pathlib.Path:
    """The viewport of ``page`` (the site's ``path``) with ``SCREENSHOTS[path]`` in view,
    written into ``folder``."""
    page.locator(SCREENSHOTS[path]).first.scroll_into_view_if_needed()
    folder.mkdir(exist_ok=True)
    target = folder / (path.replace("/", "_").removesuffix(".html") + ".png")
    target.unlink(missing_ok=True)
    page.screenshot(path=str(target), full_page=False)
    return target


def audit(chromium, base_url: str, root: pathlib.Path, pages: list[str], shared: list[str] = (),
          screenshots: pathlib.Path | None = None, live: bool = False) -> Audit:
    """Audit the ``pages`` of ``root`` with axe, and measure their code cells at 1280 px; the
    pages in ``shared`` (audited in the other edition) only get their images checked. With
    ``screenshots`` (a folder), the pages of ``SCREENSHOTS`` are photographed there; with
    ``live``, the live explorers of the pages in ``LIVE_PAGES`` are worked before axe runs."""
    runners = {True: axe(), False: axe(CONTRAST_OUTSIDE_CODE)}  # key: path == CODE_PAGE
    context = chromium.new_context(viewport={"width": 1280, "height": 900})
    page = context.new_page()
    external = record_external(page)
    result = Audit(pages=list(pages), external=external,
                   shared=[path for path in shared if path in pages])
    # console errors are the page's own until the audit starts: axe then fetches the
    # stylesheets itself, and resolves the theme's ``@import "../basic.css"`` against the
    # site's root (a 404 of axe's, not of the page)
    current: list[str | None] = [None]

    def error(text: str) -> None:
        if current[0] is not None:
            result.errors.append(f"{current[0]}: {text}")

    page.on("console", lambda m: m.type == "error" and error(f"{m.text} ({m.location['url']})"))
    page.on("pageerror", lambda e: error(str(e)))
    try:
        for path in result.pages:
            if path in result.shared:
                result.broken_images += missing_images(root, path)
                continue
            current[0] = path
            page.goto(f"{base_url}/{path}", wait_until="load")
            if page.locator(".math").count():
                page.wait_for_function("window.MathJax && MathJax.startup && "
                                       "MathJax.startup.promise", timeout=20000)
                page.evaluate("MathJax.startup.promise")
                result.typeset_pages += 1
                result.untypeset += [f"{path}: {t}" for t in page.evaluate(UNTYPESET)]
            at_load = page.evaluate(SOLUTIONS_SHOWN)
            page.evaluate(OPEN_ALL)  # clicks each solution's title, as a reader would
            page.wait_for_function(SETTLED, timeout=10000)
            page.wait_for_function(STILL, timeout=10000)
            if live and path in LIVE_PAGES:
                result.live[path] = _work_live_explorers(page, path)
                page.wait_for_function(STILL, timeout=10000)
            current[0] = None
            run = runners[path == CODE_PAGE].run(page, options=OPTIONS)
            assert run.response["passes"], f"axe did not run on {path}"
            result.audited += 1
            result.wide_code += [f"{path}: {line}" for line in page.evaluate(WIDE_CODE)]
            code = page.evaluate(SHOWN_CODE, CODE_WIDTH)
            result.narrow_code += [f"{path}: {line}" for line in code["narrow"]]
            result.code_cells += code["shown"]
            result.broken_images += [f"{path}: {src}" for src in page.evaluate(BROKEN_IMAGES)]
            if at_load:
                result.solutions[path] = (at_load, page.evaluate(SOLUTIONS_SHOWN))
                result.solution_code[path] = code["in_solutions"]
            if screenshots is not None and path in SCREENSHOTS:
                result.screenshots.append(screenshot(page, path, screenshots))
            for v in run.response["violations"]:
                targets = [" ".join(n["target"]) for n in v["nodes"][:3]]
                note = " (alt text missing: set it in the figure cell's metadata)" \
                    if v["id"] == "image-alt" else ""
                result.violations.append(f"{path}: {v['id']} ({v['impact']}), {len(v['nodes'])} "
                             f"element(s), e.g. {targets}: {v['help']}{note}")
    finally:
        context.close()
    return result


def _work_live_explorers(page, path: str) -> str:
    """The live checks of ``path`` on ``page``: "" if all pass, else what failed first."""
    try:
        check_live_page(page, path)
    except Exception as error:  # an assertion or the browser's error, reported by the test
        return f"{type(error).__name__}: {error}"
    return ""


@pytest.fixture(scope="module")
def full_audit(browser, site_url) -> Audit:  # noqa: F811
    """The full edition's pages but the exercises (audited in
    ``test_accessibility_exercises.py``)."""
    assert (SITE / CODE_PAGE).exists()
    pages = [path for path in edition_pages(SITE) if not is_exercise(path)]
    assert len(pages) >= 10 and CODE_PAGE in pages
    return audit(browser, site_url, SITE, pages, screenshots=SITE.parent / "screenshots",
                 live=True)


# The tests of a half of the full edition: test_accessibility_exercises.py imports them,
# so that pytest runs them there on its own ``full_audit``.

def test_full_edition_has_no_wcag_violations(full_audit):
    assert full_audit.pages and full_audit.audited == len(full_audit.pages)
    assert full_audit.external == [], f"requests leaving the machine: {full_audit.external}"
    assert full_audit.violations == [], "\n".join(full_audit.violations)


def check_pages_load(result: Audit) -> None:
    """Every page loaded offline, without console errors, its math typeset and its images."""
    assert result.pages and result.audited + len(result.shared) == len(result.pages)
    assert result.external == [], f"requests leaving the machine: {result.external}"
    assert result.errors == [], f"console errors: {result.errors[:5]}"
    with_math = [path for path in result.pages if path not in WITHOUT_MATH]
    assert result.typeset_pages + len(result.shared) >= len(with_math)
    assert result.untypeset == [], f"math left untypeset: {result.untypeset[:3]}"
    assert result.broken_images == [], f"images that did not load: {result.broken_images[:3]}"


def test_every_page_of_the_full_edition_loads_offline_typesets_its_math_and_images(
        full_audit):
    check_pages_load(full_audit)


def test_no_code_cell_of_the_full_edition_scrolls_sideways_at_1280_px(full_audit):
    # the solutions' code is shown too (opened), so there are more cells than pages
    assert full_audit.code_cells > 5 * full_audit.audited
    assert full_audit.wide_code == [], "\n".join(full_audit.wide_code[:5])


def test_every_code_cell_shows_the_lint_line_length_at_1280_px(full_audit):
    # on every page, solutions and check cells opened; the exercise pages' solutions do
    # have code cells (measured, so shown)
    assert full_audit.narrow_code == [], "\n".join(full_audit.narrow_code[:5])
    solutions = [path for path in full_audit.pages if is_exercise(path)]
    assert sorted(full_audit.solution_code) == solutions
    assert all(full_audit.solution_code.values())


def test_screenshots_for_a_person_to_look_at(full_audit):
    assert len(full_audit.screenshots) == len(set(SCREENSHOTS) & set(full_audit.pages))
    assert all(shot.stat().st_size > 10_000 for shot in full_audit.screenshots)


def test_live_explorers_agree_with_the_python_engine_and_answer_the_reader(full_audit):
    # every check of live_explorers.py, on each page of the half that has a live explorer
    assert sorted(full_audit.live) == [path for path in LIVE_PAGES if path in full_audit.pages]
    failed = {path: why for path, why in full_audit.live.items() if why}
    assert not failed, "\n\n".join(f"{path}: {why}" for path, why in failed.items())


def test_the_audit_finds_a_planted_violation(browser):  # noqa: F811
    context = browser.new_context()
    page = context.new_page()
    try:
        page.set_content('<html lang="en"><title>t</title><main><img src="data:,">'
                         '<p style="color:#bbb;background:#fff">low contrast</p></main></html>')
        ids = {v["id"] for v in axe().run(page, options=OPTIONS).response["violations"]}
        # in the code cells' source colour contrast is measured on CODE_PAGE only
        page.set_content('<html lang="en"><title>t</title><main><div class="cell_input">'
                         '<pre style="color:#bbb;background:#fff">x = 1</pre></div>'
                         '<p style="color:#bbb;background:#fff">low contrast</p></main></html>')
        found = {run: [" ".join(n["target"]) for v in axe(*config).run(page, options=OPTIONS)
                       .response["violations"] if v["id"] == CONTRAST for n in v["nodes"]]
                 for run, config in (("everywhere", ()), ("outside", (CONTRAST_OUTSIDE_CODE,)))}
    finally:
        context.close()
    assert {"image-alt", "color-contrast"} <= ids
    assert found == {"everywhere": ["pre", "p"], "outside": ["p"]}
