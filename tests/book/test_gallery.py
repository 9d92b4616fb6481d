"""The figure gallery of the coverage page (issue #17): the 32 textbook figures as
thumbnails with their textbook number, each linking to the figure in its chapter."""

from __future__ import annotations

from urllib.parse import urldefrag

import pytest
from bs4 import BeautifulSoup
from builtsite import require_site
from PIL import Image

from bookkit.coverage import N_FIGURES
from bookkit.gallery import THUMB_PX


@pytest.fixture(scope="module")
def gallery():
    site = require_site()
    page = site / "book" / "coverage.html"
    soup = BeautifulSoup(page.read_text(encoding="utf-8"), "html.parser")
    return page, soup.select(".osc-gallery .osc-gallery-item")


def test_32_thumbnails_in_textbook_order(gallery):
    _, items = gallery
    assert len(items) == N_FIGURES
    numbers = [item.select_one(".osc-gallery-number").get_text(strip=True) for item in items]
    assert numbers == [f"Textbook Fig. 5.{n}" for n in range(1, N_FIGURES + 1)]


def test_each_thumbnail_is_a_small_image_that_links_to_its_figure(gallery):
    page, items = gallery
    chapters: dict[str, BeautifulSoup] = {}
    for n, item in enumerate(items, start=1):
        link, img = item.find("a"), item.find("img")
        assert img.get("alt", "").startswith(f"Textbook Fig. 5.{n}: "), img.get("alt")
        thumb = (page.parent / img["src"]).resolve()
        with Image.open(thumb) as im:
            assert 0 < im.width <= THUMB_PX, (thumb, im.size)
        target, anchor = urldefrag(link["href"])
        assert anchor == f"fig-5-{n}"
        if target not in chapters:
            chapters[target] = BeautifulSoup(
                (page.parent / target).read_text(encoding="utf-8"), "html.parser")
        chapter = chapters[target]
        figure = chapter.find(id=anchor)
        assert figure is not None and figure.name == "figure", (target, anchor)
        assert figure.find("img") is not None
