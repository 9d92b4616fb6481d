"""Helpers for the tests of the built HTML (``make book`` output in ``_build/html``).

The site tests need a built book, and the browser tests a Chromium. On a developer machine
without them the tests are skipped with the reason; under CI (``CI=true``) a missing build or
browser is a failure, since CI builds the book first and installs Chromium.
"""

from __future__ import annotations

import functools
import os
import pathlib
import sys

import pytest
import yaml

from bookkit import local_browser

ROOT = pathlib.Path(__file__).resolve().parents[2]
SITE = ROOT / "_build" / "html"
STUDENT_SITE = ROOT / "_student" / "_build" / "html"
IN_CI = os.environ.get("CI", "").lower() == "true"
#: The axe-core the audits run: the version pinned in the Makefile (AXE_CORE), which
#: ``make venv`` installs with npm into the virtual environment (see ``axe``).
AXE_JS = pathlib.Path(sys.prefix) / "axe" / "node_modules" / "axe-core" / "axe.min.js"


def require(condition: bool, reason: str) -> None:
    """Skip with ``reason`` unless under CI, where the missing piece is a failure."""
    if not condition:
        if IN_CI:
            pytest.fail(f"{reason} (CI=true: this is required)")
        pytest.skip(reason)


def require_site() -> pathlib.Path:
    require((SITE / "index.html").exists(), "no built book in _build/html: run `make book`")
    return SITE


def require_student_site() -> pathlib.Path:
    require((STUDENT_SITE / "index.html").exists(),
            "no built student edition in _student/_build/html: run `make student`")
    return STUDENT_SITE


def chromium_path() -> str | None:
    """The Chromium to drive (:func:`bookkit.local_browser.chromium_path`), or None."""
    try:
        return local_browser.chromium_path()
    except FileNotFoundError:
        return None


@functools.cache
def axe(configuration: str = "") -> object:
    """The axe-core runner of every audit: an ``axe_playwright_python`` ``Axe`` on ``AXE_JS``;
    with ``configuration`` (the argument of ``axe.configure``, as JSON), axe is configured
    so each time the runner injects it into a page.

    Not the older axe bundled in ``axe-playwright-python``, whose colour-contrast rule is 3-4
    times slower (see the Makefile's AXE_CORE). Skips (fails under CI) when it is missing.
    Call it after ``pytest.importorskip("axe_playwright_python.sync_playwright")``.

    Example
    -------
    >>> axe().run(page, options={"runOnly": ["image-alt"]})  # doctest: +SKIP
    """
    from axe_playwright_python.sync_playwright import Axe

    require(AXE_JS.is_file(), f"no axe-core in {AXE_JS}: `make venv` installs it with npm")
    script = AXE_JS.read_text(encoding="utf-8")
    return Axe(script + (f"\naxe.configure({configuration});" if configuration else ""))


def toc_files() -> list[str]:
    """Every file of ``_toc.yml`` (root first), without suffix: ``book/intro``, ..."""
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    files = [toc["root"]]

    def walk(node: object) -> None:
        if isinstance(node, dict):
            if "file" in node:
                files.append(node["file"])
            for value in node.values():
                walk(value)
        elif isinstance(node, list):
            for item in node:
                walk(item)

    walk({k: v for k, v in toc.items() if k != "root"})
    return files


def chapter_pages() -> list[str]:
    """The pages of the table of contents, as paths relative to the site ('book/intro.html')."""
    return [f + ".html" for f in toc_files()]
