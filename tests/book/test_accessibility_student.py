"""The axe-core audit of ``test_accessibility.py`` on every page of the student edition
(``make student``): zero WCAG 2 A/AA violations, no request leaving the machine, no console
error, all math typeset and images loaded, no solution left, and no code cell that scrolls
sideways at 1280 px or shows fewer characters than the notebooks' line length. In a file of
its own, so that the two editions' audits run on the two cores at once. A page whose
article is the full edition's, byte for byte, was audited there and is not visited again
(:func:`test_accessibility.same_article_pages`)."""

from __future__ import annotations

import pytest
from builtsite import ROOT, SITE
from test_accessibility import Audit, audit, check_pages_load, edition_pages, same_article_pages
from test_browser import browser  # noqa: F401 (the fixture, reused)

STUDENT = ROOT / "_student" / "_build" / "html"


@pytest.fixture(scope="module")
def student_audit(browser, student_site_url) -> Audit:  # noqa: F811
    return audit(browser, student_site_url, STUDENT, edition_pages(STUDENT),
                 same_article_pages(SITE, STUDENT))


def test_student_edition_has_no_wcag_violations(student_audit):
    assert len(student_audit.pages) >= 20
    assert student_audit.audited + len(student_audit.shared) == len(student_audit.pages)
    assert student_audit.external == [], f"requests leaving the machine: {student_audit.external}"
    assert student_audit.violations == [], "\n".join(student_audit.violations)


def test_no_code_cell_of_the_student_edition_is_too_narrow_at_1280_px(student_audit):
    assert student_audit.code_cells > 2 * student_audit.audited
    assert student_audit.wide_code == [], "\n".join(student_audit.wide_code[:5])
    assert student_audit.narrow_code == [], "\n".join(student_audit.narrow_code[:5])


def test_every_student_page_loads_offline_typesets_its_math_and_images(student_audit):
    assert len(student_audit.pages) >= 20
    check_pages_load(student_audit)
    assert student_audit.solutions == {}, "a solution block in the student edition"
