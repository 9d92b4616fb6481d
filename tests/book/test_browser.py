"""The built book in a real browser (headless Chromium driven by Playwright), offline.

The search page finds "van der Pol", and screenshots of three pages are written to
``_build/screenshots`` for a person to look at. What every page must do in a browser (load
offline without console errors, typeset its math, load its images, keep its solutions
collapsed until clicked) is checked during the one visit per page of the accessibility
audit, ``test_accessibility.py``.
"""

from __future__ import annotations

from urllib.parse import urlparse

import pytest
from builtsite import SITE, chromium_path, require

from bookkit.local_browser import CHROMIUM_ARGS

playwright_api = pytest.importorskip("playwright.sync_api")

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
