"""The book as one PDF: a single-page HTML build printed by Chromium (``make pdf``).

``python -m bookkit.pdf ROOT...`` (``make pdf``: the book and the student edition) does for
each book

1. ``jupyter-book build ROOT --builder singlehtml`` with the book's flags: every chapter on
   one page, outputs taken from the execution cache that ``make book`` / ``make student``
   filled (nothing is executed again while the package is unchanged);
2. serves that page on 127.0.0.1, opens it in Debian's Chromium driven by Playwright with
   every request that would leave the machine blocked, opens the collapsed solutions, adds
   a table of contents of the chapters, starts each chapter on a new sheet, waits until
   MathJax (served from the build) has typeset the math and every image has loaded;
3. prints it with ``page.pdf`` (A4, page numbers, PDF outline) to
   ``ROOT/_build/pdf/book.pdf``.

Why not the alternatives: Jupyter Book 1's ``pdfhtml`` builder does the same through
pyppeteer, which downloads its own Chromium and fails offline; its ``pdflatex`` route needs
TeX Live (not installed here, and about a gigabyte), takes minutes, and drops what the
notebooks output as HTML, which includes every check table. Printing the HTML keeps the
figures, the typeset math and the check tables exactly as the site shows them.

As a Sphinx extension (listed in ``_config.yml``) this module lets the single-page builder
render every node the HTML builder renders (:func:`_html_handlers_for_singlehtml`).

Examples
--------
>>> pdf_path("/book")
PosixPath('/book/_build/pdf/book.pdf')
"""

from __future__ import annotations

import argparse
import pathlib
import shutil
import subprocess
import sys
import time
from collections.abc import Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from typing import Any

from bookkit.local_browser import CHROMIUM_ARGS, chromium_path, record_external, served

__all__ = ["PdfResult", "build_pdf", "build_singlehtml", "pdf_path", "print_pdf", "setup"]

#: Run in the page before printing: open the solutions, start each chapter on a new sheet,
#: wrap long code lines and table cells and let every box show all of its content
#: (``overflow: auto`` would cut it at the sheet's edge); returns the number of chapters.
#: No shadows: the theme gives every admonition one, marked ``!important``, which Chromium
#: prints as a page-sized raster mask on every sheet a solution spans (about 250 images of
#: the 446, and a quarter of the printing time); the selector has an id's weight, so that
#: it wins over the theme's classes.
#: The single page opens with the book's table of contents (the introduction's toctree),
#: and ``outline=True`` adds it as PDF bookmarks.
_PREPARE = """() => {
  document.querySelectorAll('.toggle-hidden').forEach(e => e.classList.remove('toggle-hidden'));
  document.querySelectorAll('details').forEach(d => { d.open = true; });
  document.querySelectorAll('button.toggle-button').forEach(b => b.remove());
  const style = document.createElement('style');
  style.textContent = `
    span[id^="document-"] + section { break-before: page; }
    figure, img, table.osc-checks tr { break-inside: avoid; }
    pre { white-space: pre-wrap !important; overflow-wrap: anywhere; }
    * { overflow: visible !important; }
    :is(html, #no-such-id) * { box-shadow: none !important; }
    table { width: 100% !important; max-width: 100% !important; }
    td, th { overflow-wrap: anywhere; font-size: 7.5pt !important; padding: 2px 4px !important; }
    td code, td pre { font-size: 7pt !important; }
    th, table.osc-checks td:is(:nth-child(2), :nth-child(7), :nth-child(8)) {
      overflow-wrap: normal; }`;
  document.head.appendChild(style);
  return document.querySelectorAll('span[id^="document-"] + section').length;
}"""

_IMAGES_LOADED = """() => Promise.all([...document.images].map(i => i.complete ? null :
  new Promise(r => { i.onload = r; i.onerror = r; })))
  .then(() => [...document.images].filter(i => !(i.naturalWidth > 0)).map(i => i.src))"""

#: Print scale: the theme's screen type is large for an A4 sheet.
SCALE = 0.8
TAGGED = True

_FOOTER = ('<div style="font-size:8px;width:100%;text-align:center;">'
           '<span class="pageNumber"></span> / <span class="totalPages"></span></div>')


@dataclass(frozen=True)
class PdfResult:
    """One printed book.

    Attributes
    ----------
    path : pathlib.Path
        The PDF.
    chapters : int
        Chapters (documents of the single-page build) it contains.
    build_seconds, print_seconds : float
        Time of the single-page HTML build and of the printing.
    """

    path: pathlib.Path
    chapters: int
    build_seconds: float
    print_seconds: float


def pdf_path(root: str | pathlib.Path) -> pathlib.Path:
    """Where :func:`build_pdf` writes the PDF of the book at ``root``."""
    return pathlib.Path(root) / "_build" / "pdf" / "book.pdf"


def build_singlehtml(root: str | pathlib.Path, flags: Sequence[str] = ("-W", "-n", "--keep-going"),
                     jupyter_book: str | None = None) -> pathlib.Path:
    """Build the book at ``root`` as one HTML page; return ``ROOT/_build/singlehtml/index.html``.

    Raises
    ------
    RuntimeError
        If the build fails (its output is shown).
    """
    root = pathlib.Path(root).resolve()
    jb = jupyter_book or str(pathlib.Path(sys.executable).with_name("jupyter-book"))
    if not pathlib.Path(jb).exists():
        jb = shutil.which("jupyter-book") or jb
    cmd = [jb, "build", str(root), "--builder", "singlehtml", *flags]
    print("+", " ".join(cmd), flush=True)
    if subprocess.run(cmd, check=False).returncode:
        raise RuntimeError(f"the single-page build of {root} failed")
    import yaml

    # The page is written as ROOT_DOC.html (book/intro.html) but its links are relative to
    # the build's top folder, where index.html only redirects to it: put it there instead.
    out = root / "_build" / "singlehtml"
    start = yaml.safe_load((root / "_toc.yml").read_text(encoding="utf-8"))["root"]
    shutil.copyfile(out / f"{start}.html", out / "index.html")
    return out / "index.html"


def print_pdf(html: str | pathlib.Path, out: str | pathlib.Path,
              title: str = "") -> tuple[int, pathlib.Path]:
    """Print the single-page book ``html`` to ``out``; return (chapters, path).

    Raises
    ------
    RuntimeError
        If the page asked for something outside the machine, or an image did not load.
    """
    from playwright.sync_api import sync_playwright

    html, out = pathlib.Path(html), pathlib.Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)

    site = next(p for p in html.parents if (p / "_static").is_dir())
    with served(site) as url, sync_playwright() as p:
        browser = p.chromium.launch(executable_path=chromium_path(), args=CHROMIUM_ARGS)
        try:
            page = browser.new_page()
            external = record_external(page)
            page.goto(f"{url}/{html.relative_to(site).as_posix()}", wait_until="load",
                      timeout=120_000)
            chapters = page.evaluate(_PREPARE)
            page.wait_for_function("window.MathJax && MathJax.startup && MathJax.startup.promise",
                                   timeout=300_000)
            page.evaluate("MathJax.startup.promise")
            broken = page.evaluate(_IMAGES_LOADED)
            if broken:
                raise RuntimeError(f"images that did not load: {broken[:5]}")
            if external:
                raise RuntimeError(f"requests leaving the machine: {external[:5]}")
            page.pdf(path=str(out), format="A4", print_background=True, outline=True,
                     tagged=TAGGED, display_header_footer=True,
                     header_template=f'<div style="font-size:8px;width:100%;'
                                     f'text-align:center;">{title}</div>',
                     footer_template=_FOOTER,
                     margin={"top": "18mm", "bottom": "18mm", "left": "14mm",
                             "right": "14mm"}, scale=SCALE)
        finally:
            browser.close()
    return chapters, out


def build_pdf(root: str | pathlib.Path = ".", flags: Sequence[str] = ("-W", "-n", "--keep-going"),
              jupyter_book: str | None = None) -> PdfResult:
    """Build the single-page HTML of the book at ``root`` and print it to :func:`pdf_path`."""
    import yaml

    root = pathlib.Path(root).resolve()
    start = time.perf_counter()
    html = build_singlehtml(root, flags, jupyter_book)
    built = time.perf_counter()
    title = (yaml.safe_load((root / "_config.yml").read_text(encoding="utf-8")) or {}).get(
        "title", "")
    chapters, path = print_pdf(html, pdf_path(root), title=str(title))
    done = time.perf_counter()
    return PdfResult(path=path, chapters=chapters, build_seconds=built - start,
                     print_seconds=done - built)


# -- Sphinx extension: the single-page build renders every node the HTML build renders ----
def _html_handlers_for_singlehtml(app: Any) -> None:
    """Give the ``singlehtml`` builder the node handlers extensions registered for ``html``.

    Sphinx looks up an extension's node visitors by the builder's name and falls back to its
    format only when no extension registered any for that name; sphinx-exercise registers
    some for ``singlehtml``, so the others (e.g. the hidden toctree nodes of
    sphinx-jupyterbook-latex) would be unknown to the single-page build.
    """
    if app.builder.name != "singlehtml":
        return
    handlers = app.registry.translation_handlers
    single = handlers.setdefault("singlehtml", {})
    for node, visitors in handlers.get("html", {}).items():
        single.setdefault(node, visitors)


def setup(app: Any) -> dict[str, Any]:
    """Sphinx entry point (listed in ``_config.yml``): see :func:`_html_handlers_for_singlehtml`."""
    app.connect("builder-inited", _html_handlers_for_singlehtml)
    return {"version": "0.1", "parallel_read_safe": True, "parallel_write_safe": True}


def main(argv: Sequence[str] | None = None) -> int:
    """Command line: ``python -m bookkit.pdf [ROOT...] [--jb-flags=...]``."""
    parser = argparse.ArgumentParser(prog="python -m bookkit.pdf",
                                     description=__doc__.split("\n\n")[0])
    parser.add_argument("roots", nargs="*", default=["."],
                        help="books to print (default: .); `make pdf` passes . and _student")
    parser.add_argument("--jb-flags", default="-W -n --keep-going",
                        help="jupyter-book build flags (default: %(default)s)")
    args = parser.parse_args(argv)
    for root in args.roots:
        if not (pathlib.Path(root) / "_config.yml").exists():
            print(f"error: {root} is not a book (no _config.yml); for _student run "
                  "`make student` first", file=sys.stderr)
            return 2
    start = time.perf_counter()
    # one book per core: each build and each Chromium renderer is mostly one process
    with ThreadPoolExecutor(max_workers=2) as pool:
        results = list(pool.map(lambda r: build_pdf(r, args.jb_flags.split()), args.roots))
    for result in results:
        print(f"pdf: {result.path} ({result.chapters} chapters): single-page build "
              f"{result.build_seconds:.1f} s, printing {result.print_seconds:.1f} s")
    print(f"pdf: {len(results)} books in {time.perf_counter() - start:.1f} s")
    return 0

if __name__ == "__main__":
    sys.exit(main())
