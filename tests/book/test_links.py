"""Every internal link and resource of the built HTML resolves; external links are listed.

External links are written to ``_build/external-links.txt`` for a person to review; they are
never fetched (CI has no internet, and a lecture hall may not either).
"""

from __future__ import annotations

import html.parser
import pathlib
from urllib.parse import unquote, urldefrag, urlparse

import pytest
from builtsite import require_site

ATTRS = {"a": "href", "link": "href", "img": "src", "script": "src", "source": "src"}


class _Collector(html.parser.HTMLParser):
    def __init__(self) -> None:
        super().__init__()
        self.links: list[str] = []
        self.ids: set[str] = set()

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        found = dict(attrs)
        for key in ("id", "name"):
            if found.get(key):
                self.ids.add(found[key])
        wanted = ATTRS.get(tag)
        if wanted and found.get(wanted):
            self.links.append(found[wanted])


def _parse(path: pathlib.Path) -> _Collector:
    c = _Collector()
    c.feed(path.read_text(encoding="utf-8", errors="replace"))
    return c


@pytest.fixture(scope="module")
def pages():
    site = require_site()
    # pages, not the theme's Jinja templates that are copied into _static
    return site, {p: _parse(p) for p in site.rglob("*.html") if "_static" not in p.parts}


def test_internal_links_and_anchors_resolve(pages):
    site, parsed = pages
    broken, external = [], set()
    for page, c in parsed.items():
        for link in c.links:
            scheme = urlparse(link).scheme
            if scheme in ("http", "https"):
                external.add(link)
                continue
            if scheme in ("mailto", "data", "javascript") or link == "#":
                continue
            target, anchor = urldefrag(link)
            target = urlparse(target).path  # drop ?v=... cache busters
            path = page if not target else (page.parent / unquote(target)).resolve()
            if path.is_dir():
                path = path / "index.html"
            if not path.exists():
                broken.append(f"{page.relative_to(site)} -> {link}")
                continue
            if anchor and path.suffix == ".html":
                ids = parsed[path].ids if path in parsed else _parse(path).ids
                if unquote(anchor) not in ids:
                    broken.append(f"{page.relative_to(site)} -> {link} (no such anchor)")
    (site.parent / "external-links.txt").write_text("\n".join(sorted(external)) + "\n")
    assert broken == [], "\n".join(broken[:30])


def test_pages_exist_for_every_chapter(pages):
    from builtsite import chapter_pages

    site, parsed = pages
    for page in chapter_pages():
        assert (site / page) in parsed, page
