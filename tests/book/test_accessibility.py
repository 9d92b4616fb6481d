"""An axe-core audit of every page of both built editions, in headless Chromium (issue #17).

Each page of the full edition (``_build/html``) and of the student edition
(``_student/_build/html``, audited in ``test_accessibility_student.py``, so that the two
audits can run on the two cores at once) is loaded in one browser context, one after the
other, with every request to another host blocked and counted (none is allowed), its math
typeset and its collapsed blocks opened, and audited by axe-core (``axe-playwright-python``,
which ships axe, so nothing is downloaded) against WCAG 2.0 and 2.1, levels A and AA. The
audit must find nothing.

Colour contrast, by far the costliest rule, is measured on every page except inside the
code cells' source (``.cell_input``), whose thousands of highlighted tokens take most of
its time and have the same colours on every page (one Pygments stylesheet): those are
measured in full on ``CODE_PAGE``, the page with the most code. Every other rule sees every
element of every page.

Images whose alt text is missing are reported as such (``image-alt``): alt
texts come from the figure cells' metadata.
"""

from __future__ import annotations

import pathlib
from dataclasses import dataclass, field
from urllib.parse import urlparse

import pytest
from builtsite import SITE
from test_browser import LOCAL, browser  # noqa: F401 (browser: the fixture, reused)

axe_api = pytest.importorskip("axe_playwright_python.sync_playwright")

TAGS = ["wcag2a", "wcag2aa", "wcag21a", "wcag21aa"]
OPTIONS = {"runOnly": {"type": "tag", "values": TAGS}, "resultTypes": ["violations"]}
CONTRAST = "color-contrast"
# the code cells' tokens are measured for contrast on this page only (same stylesheet on all)
CODE_PAGE = "book/sections/5-3-self-excited-oscillator.html"
CODE = {"exclude": [[".cell_input"]]}
# every collapsed block open (solutions, toggles, <details>), so that axe sees its content
OPEN_ALL = """() => {
  document.querySelectorAll('details').forEach(d => { d.open = true; });
  document.querySelectorAll('.dropdown > .admonition-title, .toggle-button').forEach(
    b => { if (!b.closest('.toggle-shown')) b.click(); });
}"""


#: Every ``pre`` of a code cell that needs sideways scrolling (its ``scrollWidth`` above its
#: ``clientWidth``), measured after the audit, when the opened blocks have finished opening.
WIDE_CODE = """() => [...document.querySelectorAll('div.cell_input pre')]
    .filter(pre => pre.offsetParent !== null && pre.scrollWidth > pre.clientWidth)
    .map(pre => pre.textContent.split('\\n').reduce((a, b) => a.length > b.length ? a : b))"""
#: How many code cells are shown (a page whose blocks did not open would show fewer).
SHOWN_CODE = """() => [...document.querySelectorAll('div.cell_input pre')]
    .filter(pre => pre.offsetParent !== null).length"""


@dataclass
class Audit:
    """What one pass over every page of an edition found (each page is visited once)."""

    violations: list[str] = field(default_factory=list)
    external: list[str] = field(default_factory=list)
    wide_code: list[str] = field(default_factory=list)
    code_cells: int = 0
    audited: int = 0


def site_pages(root: pathlib.Path) -> list[str]:
    """Every HTML page of a built site (not the theme's templates or the sources)."""
    return sorted(str(p.relative_to(root)) for p in root.rglob("*.html")
                  if not {"_static", "_sources"} & set(p.relative_to(root).parts))


def _is_redirect(root: pathlib.Path, path: str) -> bool:
    return 'http-equiv="Refresh"' in (root / path).read_text(encoding="utf-8")


def audit(chromium, base_url: str, root: pathlib.Path) -> Audit:
    """Audit every page of ``root`` with axe, and measure its code cells at 1280 px."""
    axe = axe_api.Axe()
    context = chromium.new_context(viewport={"width": 1280, "height": 900})
    page = context.new_page()
    external: list[str] = []

    def route(r) -> None:
        if (urlparse(r.request.url).hostname or "") in LOCAL or \
                r.request.url.startswith(("data:", "blob:")):
            r.continue_()
        else:
            external.append(r.request.url)
            r.abort()

    page.route("**/*", route)
    result = Audit(external=external)
    try:
        for path in site_pages(root):
            if _is_redirect(root, path):  # index.html: only a refresh to the first chapter
                continue
            page.goto(f"{base_url}/{path}", wait_until="load")
            if page.locator(".math").count():
                page.wait_for_function("window.MathJax && MathJax.startup && "
                                       "MathJax.startup.promise", timeout=20000)
                page.evaluate("MathJax.startup.promise")
            page.evaluate(OPEN_ALL)
            others = axe.run(page, options={**OPTIONS, "rules": {CONTRAST: {"enabled": False}}})
            contrast = axe.run(page, context=None if path == CODE_PAGE else CODE,
                               options={"runOnly": {"type": "rule", "values": [CONTRAST]},
                                        "resultTypes": ["violations"]})
            assert others.response["passes"], f"axe did not run on {path}"
            result.audited += 1
            result.wide_code += [f"{path}: {line}" for line in page.evaluate(WIDE_CODE)]
            result.code_cells += page.evaluate(SHOWN_CODE)
            for v in others.response["violations"] + contrast.response["violations"]:
                targets = [" ".join(n["target"]) for n in v["nodes"][:3]]
                note = " (alt text missing: set it in the figure cell's metadata)" \
                    if v["id"] == "image-alt" else ""
                result.violations.append(f"{path}: {v['id']} ({v['impact']}), {len(v['nodes'])} "
                             f"element(s), e.g. {targets}: {v['help']}{note}")
    finally:
        context.close()
    return result


@pytest.fixture(scope="module")
def full_audit(browser, site_url) -> Audit:  # noqa: F811
    assert (SITE / CODE_PAGE).exists()
    return audit(browser, site_url, SITE)


def test_full_edition_has_no_wcag_violations(full_audit):
    assert full_audit.audited >= 20
    assert full_audit.external == [], f"requests leaving the machine: {full_audit.external}"
    assert full_audit.violations == [], "\n".join(full_audit.violations)


def test_no_code_cell_of_the_full_edition_scrolls_sideways_at_1280_px(full_audit):
    # the solutions' code is shown too (opened), so there are more cells than pages
    assert full_audit.code_cells > 5 * full_audit.audited
    assert full_audit.wide_code == [], "\n".join(full_audit.wide_code[:5])


def test_the_audit_finds_a_planted_violation(browser):  # noqa: F811
    context = browser.new_context()
    page = context.new_page()
    try:
        page.set_content('<html lang="en"><title>t</title><main><img src="data:,">'
                         '<p style="color:#bbb;background:#fff">low contrast</p></main></html>')
        ids = {v["id"] for v in axe_api.Axe().run(page, options=OPTIONS).response["violations"]}
    finally:
        context.close()
    assert {"image-alt", "color-contrast"} <= ids
