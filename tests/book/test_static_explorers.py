"""The explorers' static twins on the built pages.

Every live explorer of a notebook (``osc.explorers.x_explorer(...)``, a cell that runs
only in a kernel) has its static twin, the same call with ``static=True``, whose output is
the live explorer that the reader's browser computes (``<div class="osc-live">``, worked
in headless Chromium by ``live_explorers.py`` during the audit); no page shows a frame player of
precomputed frames any more.
"""

from __future__ import annotations

import json
import re

from builtsite import ROOT, chapter_pages, require_site

_CALL = re.compile(r"osc\.explorers\.(\w+_explorer)\((.*)\)\s*$", re.S)


def _calls(page: str) -> tuple[list[str], list[str]]:
    """The live explorer calls and their static twins in the notebook of ``page``."""
    source = (ROOT / page).with_suffix(".ipynb")
    if not source.exists():
        return [], []
    live, twins = [], []
    for cell in json.loads(source.read_text())["cells"]:
        match = _CALL.match("".join(cell["source"])) if cell["cell_type"] == "code" else None
        if match:
            static = re.search(r"\bstatic=True\s*,?\s*$", match[2])
            (twins if static else live).append(match[1])
    return live, twins


CALLS = {page: _calls(page) for page in chapter_pages()}
TWIN_PAGES = sorted(page for page, (_, twins) in CALLS.items() if twins)


def test_every_live_explorer_has_its_static_twin_on_the_page():
    assert sum(len(live) for live, _ in CALLS.values()) >= 11
    for page, (live, twins) in CALLS.items():
        assert sorted(live) == sorted(twins), f"{page}: explorers {live}, static twins {twins}"
    site = require_site()
    for page in TWIN_PAGES:
        html = (site / page).read_text()
        assert html.count('<div class="osc-live"') == len(CALLS[page][1]), page
        assert '<div class="animation">' not in html, page
        assert "font-awesome.min.css" not in html, page
