"""One number per figure and exercise in the built HTML (issue #17).

A textbook figure's caption shows its textbook number only ("Textbook Fig. 5.N", from its
label fig-5-N), the book's own figures are numbered apart ("Companion Fig. n"), no caption
carries a second figure number, a cross-reference to a figure reads the number its caption
shows, and an exercise title reads "Exercise 5.N" once, N being the page's exercise.
"""

from __future__ import annotations

import re
from typing import Any

import pytest
from bs4 import BeautifulSoup
from bs4.filter import ElementFilter
from builtsite import ROOT, SITE, chapter_pages, require

EDITIONS = {"full": SITE, "student": ROOT / "_student" / "_build" / "html"}
FIG_NUMBER = re.compile(r"\b(?:Textbook |Companion )?Fig(?:ure)?\.?\s*\d+(?:\.\d+)?")


class _Numbered(ElementFilter):
    """Builds only what the tests below select, with all it holds: figures, internal
    references (``a.reference.internal``), exercises (``div[id^='ex-5-']``) and solutions
    (``.solution``); the pages' other tags and text are parsed but not built, which takes
    half the time of the whole tree."""

    def allow_tag_creation(self, nsprefix: str | None, name: str, attrs: Any) -> bool:
        attrs = attrs or {}
        classes = attrs.get("class") or ""
        classes = set(classes.split() if isinstance(classes, str) else classes)
        return (name == "figure" or "solution" in classes
                or (name == "a" and {"reference", "internal"} <= classes)
                or (name == "div" and str(attrs.get("id", "")).startswith("ex-5-")))

    def allow_string_creation(self, string: str) -> bool:
        return False  # text outside them


@pytest.fixture(scope="module", params=sorted(EDITIONS))
def pages(request):
    root = EDITIONS[request.param]
    require((root / "index.html").exists(), f"no {request.param} edition built in {root}")
    return {p: BeautifulSoup((root / p).read_text(encoding="utf-8"), "html.parser",
                             parse_only=_Numbered())
            for p in chapter_pages() if (root / p).exists()}


def _figures(pages):
    for path, soup in pages.items():
        for fig in soup.find_all("figure"):
            caption = fig.find("figcaption")
            if caption is not None:
                number = caption.find(class_="caption-number")
                text = caption.find(class_="caption-text")
                yield (path, fig.get("id", ""), number.get_text(" ", strip=True) if number
                       else "", text.get_text(" ", strip=True) if text else "")


def test_no_caption_carries_two_figure_numbers(pages):
    seen = list(_figures(pages))
    assert len(seen) >= 20
    for path, ident, number, text in seen:
        assert len(FIG_NUMBER.findall(number)) == 1, (path, ident, number)
        assert not FIG_NUMBER.match(text.lstrip("— ")), (path, ident, number, text[:60])


def test_textbook_figures_show_their_textbook_number(pages):
    textbook = [f for f in _figures(pages) if re.fullmatch(r"fig-5-\d+", f[1])]
    assert len(textbook) >= 16
    for path, ident, number, text in textbook:
        n = ident.removeprefix("fig-5-")
        assert f"{number} {text}".startswith(f"Textbook Fig. 5.{n} — "), (path, number, text)


def test_own_figures_are_numbered_apart(pages):
    own = [f for f in _figures(pages) if not re.fullmatch(r"fig-5-\d+", f[1])]
    assert own, "the book's own captioned figures are expected (Section 5.4 has one)"
    numbers = [number for *_, number, _ in own]
    assert all(re.fullmatch(r"Companion Fig\. \d+", n) for n in numbers), numbers
    assert len(set(numbers)) == len(numbers)


def test_references_to_figures_read_the_caption_number(pages):
    captions = {(path, ident): number for path, ident, number, _ in _figures(pages)}
    by_id = {ident: number for (_, ident), number in captions.items()}
    refs = [(path, a) for path, soup in pages.items()
            for a in soup.select("a.reference.internal") if a.find(class_="std-numref")]
    assert refs, "the chapters cross-reference figures with {numref}"
    for path, a in refs:
        target = a["href"].rpartition("#")[2]
        if target in by_id:
            assert a.get_text(strip=True) == by_id[target], (path, target)


def test_exercise_titles_show_one_number(pages):
    exercises = {p: s for p, s in pages.items() if "/exercises/" in p}
    assert len(exercises) == 12
    for path, soup in exercises.items():
        n = int(re.search(r"exercise-5-(\d+)", path).group(1))
        titles = [t.get_text(" ", strip=True)
                  for t in soup.select("div[id^='ex-5-'] > .admonition-title")]
        assert titles, path
        for title in titles:
            assert re.findall(r"Exercise\s*[\d.]+", title) == [f"Exercise 5.{n}"], (path, title)
        for title in soup.select(".solution > .admonition-title"):
            assert title.get_text(" ", strip=True) == f"Solution to Exercise 5.{n}", path


def test_numbers_come_from_labels_and_unchanged_pages_are_not_rewritten():
    from types import SimpleNamespace

    from bookkit.numbering import assign_textbook_numbers, restore_counted_numbers

    counted = {"a": {"textbook-figure": {"fig-5-3": (7,)}, "exercise": {"ex-5-2": (1,)},
                     "figure": {"own-plot": (2,)}}}
    env = SimpleNamespace(toc_fignumbers=counted)
    assert restore_counted_numbers(None, env) == []
    assert assign_textbook_numbers(None, env) == ["a"]
    assert env.toc_fignumbers["a"] == {"textbook-figure": {"fig-5-3": (5, 3)},
                                       "exercise": {"ex-5-2": (5, 2)},
                                       "figure": {"own-plot": (2,)}}
    restore_counted_numbers(None, env)  # the next build: Sphinx sees its own count again
    assert env.toc_fignumbers["a"]["textbook-figure"] == {"fig-5-3": (7,)}
    assert assign_textbook_numbers(None, env) == []
