"""The built book in a real browser (headless Chromium driven by Playwright), offline.

Every chapter page loads with no console error and no request leaving localhost, its math is
typeset by the MathJax served from the build, every image loads; exercise solutions start
collapsed and open on click; the search page finds "van der Pol". Screenshots of three pages
are written to ``_build/screenshots`` for a person to look at.
"""

from __future__ import annotations

from urllib.parse import urlparse

import pytest
from builtsite import SITE, chapter_pages, chromium_path, require

from bookkit.local_browser import CHROMIUM_ARGS

playwright_api = pytest.importorskip("playwright.sync_api")

PAGES = chapter_pages()
LOCAL = {"127.0.0.1", "localhost", "::1", ""}
# page -> what to scroll into view: typeset math and a figure on each
SCREENSHOTS = {
    "book/intro.html": "table",
    "book/sections/5-1-conservative-oscillator.html": "#fig-5-3",
    "book/exercises/exercise-5-03.html": ".solution.dropdown img",
}


@pytest.fixture(scope="module")
def browser():
    path = chromium_path()
    require(path is not None, "no Chromium found (apt-get install chromium, or set CHROMIUM)")
    with playwright_api.sync_playwright() as p:
        b = p.chromium.launch(executable_path=path, args=CHROMIUM_ARGS)
        yield b
        b.close()


class Visit:
    """Open a page with every non-local request blocked and recorded."""

    def __init__(self, browser, url: str):
        self.context = browser.new_context(viewport={"width": 1280, "height": 900})
        self.page = self.context.new_page()
        self.external: list[str] = []
        self.errors: list[str] = []
        self.page.on("console", lambda m: m.type == "error" and self.errors.append(m.text))
        self.page.on("pageerror", lambda e: self.errors.append(str(e)))
        self.page.route("**/*", self._route)
        self.page.goto(url, wait_until="load")

    def _route(self, route) -> None:
        host = urlparse(route.request.url).hostname or ""
        if host in LOCAL or route.request.url.startswith(("data:", "blob:")):
            route.continue_()
        else:
            self.external.append(route.request.url)
            route.abort()

    def typeset(self) -> None:
        """Wait until MathJax has finished with the page."""
        self.page.wait_for_function(
            "window.MathJax && MathJax.startup && MathJax.startup.promise", timeout=20000)
        self.page.evaluate("MathJax.startup.promise")

    def close(self) -> None:
        self.context.close()


@pytest.fixture
def visit(browser, site_url):
    opened: list[Visit] = []

    def open_(path: str) -> Visit:
        v = Visit(browser, f"{site_url}/{path}")
        opened.append(v)
        return v

    yield open_
    for v in opened:
        v.close()


@pytest.mark.parametrize("path", PAGES)
def test_page_loads_offline_with_typeset_math_and_images(visit, path):
    v = visit(path)
    page = v.page
    n_math = page.locator(".math").count()
    if n_math:
        v.typeset()
        assert page.locator("mjx-container").count() >= n_math
        raw = page.evaluate("""[...document.querySelectorAll('.math')]
            .filter(e => !e.querySelector('mjx-container')).map(e => e.textContent)""")
        assert raw == [], f"math left untypeset: {raw[:3]}"
    broken = page.evaluate("""[...document.images]
        .filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.src)""")
    assert broken == [], f"images that did not load: {broken}"
    assert v.external == [], f"requests leaving localhost: {v.external}"
    assert v.errors == [], f"console errors: {v.errors}"


@pytest.mark.parametrize("path", [p for p in PAGES if "/exercises/" in p])
def test_solutions_start_collapsed_and_open_on_click(visit, path):
    v = visit(path)
    solutions = v.page.locator(".solution.dropdown")
    assert solutions.count() >= 1
    first = solutions.first
    body = first.locator(":scope > :not(.admonition-title)").first
    assert not body.is_visible(), "the solution is open before any click"
    first.locator(":scope > .admonition-title").click()
    body.wait_for(state="visible", timeout=5000)
    assert body.is_visible()


def test_search_finds_van_der_pol(visit):
    v = visit("search.html?q=van+der+Pol")
    results = v.page.locator("#search-results li")
    results.first.wait_for(timeout=20000)
    assert results.count() >= 1
    assert v.external == [] and v.errors == []


def test_screenshots_for_a_person_to_look_at(visit):
    out = SITE.parent / "screenshots"
    out.mkdir(exist_ok=True)
    for path, selector in SCREENSHOTS.items():
        v = visit(path)
        if v.page.locator(".math").count():
            v.typeset()
        for solution in v.page.locator(".solution.dropdown > .admonition-title").all():
            solution.click()  # open the solutions, so that their figures show
        v.page.locator(selector).first.scroll_into_view_if_needed()
        target = out / (path.replace("/", "_").removesuffix(".html") + ".png")
        v.page.screenshot(path=str(target), full_page=False)
        assert target.stat().st_size > 10_000
