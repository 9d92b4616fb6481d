"""The axe-core audit of ``test_accessibility.py`` on every page of the student edition
(``make student``): zero WCAG 2 A/AA violations, no request leaving the machine."""

from __future__ import annotations

from builtsite import ROOT
from test_accessibility import audit
from test_browser import browser  # noqa: F401 (the fixture, reused)

STUDENT = ROOT / "_student" / "_build" / "html"


def test_student_edition_has_no_wcag_violations(browser, student_site_url):  # noqa: F811
    found, external, audited = audit(browser, student_site_url, STUDENT)
    assert audited >= 20
    assert external == [], f"requests leaving the machine: {external}"
    assert found == [], "\n".join(found)
