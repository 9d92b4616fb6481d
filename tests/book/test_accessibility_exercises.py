"""The audit of ``test_accessibility.py`` on the other half of the full edition: its twelve
exercise pages, each visited once (axe, offline loading, math, images, code width, the
live explorers worked), and their solutions collapsed until clicked. A module of its own,
so that under ``pytest -n 2 --dist loadfile`` the two halves run on the two workers at
once.

The tests of a half are ``test_accessibility.py``'s, imported: pytest collects them here
too, where they run on this module's ``full_audit``.
"""

from __future__ import annotations

import pytest
from builtsite import SITE
from test_accessibility import (  # noqa: F401 (the tests of a half, run on this half)
    Audit,
    audit,
    edition_pages,
    is_exercise,
    test_every_code_cell_shows_the_lint_line_length_at_1280_px,
    test_every_page_of_the_full_edition_loads_offline_typesets_its_math_and_images,
    test_full_edition_has_no_wcag_violations,
    test_live_explorers_agree_with_the_python_engine_and_answer_the_reader,
    test_no_code_cell_of_the_full_edition_scrolls_sideways_at_1280_px,
    test_screenshots_for_a_person_to_look_at,
)
from test_browser import browser  # noqa: F401 (the fixture, reused)


@pytest.fixture(scope="module")
def full_audit(browser, site_url) -> Audit:  # noqa: F811
    """The full edition's exercise pages."""
    pages = [path for path in edition_pages(SITE) if is_exercise(path)]
    return audit(browser, site_url, SITE, pages, screenshots=SITE.parent / "screenshots",
                 live=True)


def test_exercise_solutions_start_collapsed_and_open_on_click(full_audit):
    assert len(full_audit.pages) == 12 and sorted(full_audit.solutions) == full_audit.pages
    for path, (at_load, clicked) in full_audit.solutions.items():
        assert not any(at_load), f"{path}: a solution is open before any click"
        assert all(clicked), f"{path}: a solution did not open on click"
