"""The built book in a real browser (headless Chromium driven by Playwright), offline.

The search page finds "van der Pol". What every page must do in a browser (load offline
without console errors, typeset its math, load its images, keep its solutions collapsed
until clicked), and the screenshots of three pages for a person to look at
(``_build/screenshots``), are done during the one visit per page of the accessibility
audit, ``test_accessibility.py``. The fixtures here (the browser, a visit) are shared by
the browser tests.
"""

from __future__ import annotations

import pytest
from builtsite import chromium_path, require

from bookkit.local_browser import CHROMIUM_ARGS, record_external

playwright_api = pytest.importorskip("playwright.sync_api")


@pytest.fixture(scope="module")
def browser():
    path = chromium_path()
    require(path is not None, "no Chromium found (apt-get install chromium, or set CHROMIUM)")
    with playwright_api.sync_playwright() as p:
        b = p.chromium.launch(executable_path=path, args=CHROMIUM_ARGS)
        yield b
        b.close()


class Visit:
    """Open a page; every request to another host is recorded (and, with CHROMIUM_ARGS,
    never answered)."""

    def __init__(self, browser, url: str):
        self.context = browser.new_context(viewport={"width": 1280, "height": 900})
        self.page = self.context.new_page()
        self.external = record_external(self.page)
        self.errors: list[str] = []
        self.page.on("console", lambda m: m.type == "error" and self.errors.append(m.text))
        self.page.on("pageerror", lambda e: self.errors.append(str(e)))
        self.page.goto(url, wait_until="load")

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


def test_a_request_for_another_host_is_recorded_and_never_answered(visit):
    v = visit("book/intro.html")
    outcome = v.page.evaluate("""async () => {
      try { await fetch('http://example.org/x.js'); return 'answered'; }
      catch (e) { return 'refused'; } }""")
    v.page.set_content('<img src="https://cdn.example.net/pic.png">')
    v.page.wait_for_load_state("load")
    assert outcome == "refused"
    assert v.external == ["http://example.org/x.js", "https://cdn.example.net/pic.png"]
