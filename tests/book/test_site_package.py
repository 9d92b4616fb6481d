"""The built sites ship the package, every downloadable notebook installs it, no dead button.

- ``_static/`` of the site holds the wheel of exactly the package source the book was built
  from, and the introduction links it with a one-line install command;
- every notebook a reader can take away (the download button's ``_sources/*.ipynb`` of both
  editions, the student edition's ``notebooks/``) starts with the one generated setup cell;
- no launch button (Colab, Binder, JupyterHub) points anywhere while ``repository.url`` is
  unset, and once set they point into that repository only.
"""

from __future__ import annotations

import html.parser
import pathlib
import re
import zipfile

import pytest
import yaml
from builtsite import ROOT, STUDENT_SITE, chapter_pages, require, require_site

from bookkit import notebooks as nbf
from bookkit.setup_cell import setup_cell, setup_cell_problem, sources_from_config, wheel_name
from bookkit.wheel import PACKAGES

SOURCES = sources_from_config(ROOT)
WHEEL = wheel_name(SOURCES.version)
NOTEBOOK_PAGES = [p for p in chapter_pages() if (ROOT / p).with_suffix(".ipynb").exists()]
LAUNCH_HOSTS = ("colab.research.google.com", "mybinder.org", "/hub/user-redirect", "/v2/gh/",
                "deepnote.com")


class _Links(html.parser.HTMLParser):
    def __init__(self) -> None:
        super().__init__()
        self.links: list[str] = []

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        for key, value in attrs:
            if key in ("href", "onclick", "data-url") and value:
                self.links.append(value)


def links(page: pathlib.Path) -> list[str]:
    parser = _Links()
    parser.feed(page.read_text(encoding="utf-8"))
    return parser.links


def test_the_site_ships_the_wheel_of_exactly_this_source():
    wheel = require_site() / "_static" / WHEEL
    assert wheel.exists(), "no wheel in _build/html/_static"
    archive = zipfile.ZipFile(wheel)
    sources = {p.relative_to(ROOT).as_posix(): p for pkg in PACKAGES
               for p in (ROOT / pkg).rglob("*.py")}
    assert {n for n in archive.namelist() if n.endswith(".py")} == set(sources)
    changed = [n for n, p in sources.items() if archive.read(n) != p.read_bytes()]
    assert changed == [], f"the site's wheel is not built from this source: {changed[:5]}"
    metadata = archive.read(f"oscillators-{SOURCES.version}.dist-info/METADATA").decode()
    assert f"Version: {SOURCES.version}" in metadata


def test_the_introduction_links_the_wheel_with_an_install_command():
    page = (require_site() / "book" / "intro.html").read_text(encoding="utf-8")
    assert f'href="../_static/{WHEEL}"' in page
    target = f"{SOURCES.site.rstrip('/')}/_static/{WHEEL}" if SOURCES.site else WHEEL
    text = re.sub(r"<[^>]+>", "", page)
    assert f"pip install {target}" in text
    assert "&lt;repository URL&gt;" not in page and "<repository URL>" not in text


@pytest.mark.parametrize("page", NOTEBOOK_PAGES)
def test_the_download_button_gives_a_notebook_with_the_setup_cell(page):
    site = require_site()
    source = pathlib.Path("_sources") / pathlib.Path(page).with_suffix(".ipynb")
    assert any(link.endswith(source.as_posix()) for link in links(site / page)), \
        "no download link to the notebook"
    nb = nbf.load(site / source)
    assert setup_cell_problem(nb, setup_cell(SOURCES)) is None


def test_every_student_notebook_starts_with_the_setup_cell():
    require((STUDENT_SITE / "index.html").exists(), "no student edition: run `make student`")
    taken = [*sorted((ROOT / "_student" / "notebooks").rglob("*.ipynb")),
             *sorted((STUDENT_SITE / "_sources").rglob("*.ipynb"))]
    assert len(taken) == 2 * len(NOTEBOOK_PAGES)
    cell = setup_cell(SOURCES)
    assert {str(p): setup_cell_problem(nbf.load(p), cell) for p in taken} == \
        {str(p): None for p in taken}
    assert (STUDENT_SITE / "_static" / WHEEL).exists()


def test_no_launch_button_points_to_an_unset_repository():
    site = require_site()
    config = yaml.safe_load((ROOT / "_config.yml").read_text(encoding="utf-8"))
    repository = str((config.get("repository") or {}).get("url") or "").rstrip("/")
    launchers = {page: [link for link in links(site / page)
                        if any(host in link for host in LAUNCH_HOSTS)]
                 for page in chapter_pages()}
    found = [link for page_links in launchers.values() for link in page_links]
    if not repository:
        assert found == [], f"launch buttons without a repository: {found[:3]}"
    else:
        org_repo = "/".join(repository.split("/")[-2:])
        assert found and all(org_repo in link for link in found), found[:3]
