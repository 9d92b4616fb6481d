"""The figure gallery of the coverage page: every regenerated textbook figure as a thumbnail.

While Sphinx reads the chapters, :func:`figure_images` records, per page, the image that
each textbook figure (``fig-5-N``) shows: the file that the executed notebook's output was
written to. When the coverage page is resolved, :func:`gallery` makes one small copy of each
(:func:`thumbnail`, with Pillow, into the site's ``_images/gallery``) and returns a grid of
thumbnails, each captioned with its textbook number and linked to the figure in its chapter.
A figure that no page regenerates is listed as missing, so the gallery cannot look complete
when it is not. The thumbnails are made from the build's own images: nothing is copied by
hand, and a rebuilt figure gives a new thumbnail (the images are named by their content).
"""

from __future__ import annotations

import pathlib
import posixpath

from docutils import nodes
from PIL import Image
from sphinx.application import Sphinx

from bookkit.numbering import caption_title, textbook_figure, textbook_number

__all__ = ["THUMB_PX", "figure_images", "gallery", "thumbnail"]

#: The thumbnails' width in pixels: twice the width they are shown at (high-DPI screens).
THUMB_PX = 360
GALLERY_DIR = "_images/gallery"


def figure_images(doctree: nodes.document) -> dict[str, tuple[str, str]]:
    """``{"fig-5-3": (image path relative to the source dir, caption words)}`` of a page.

    Examples
    --------
    >>> doc = nodes.document(None, None)
    >>> fig = textbook_figure("", nodes.image(uri="a.png", candidates={"image/png": "x/a.png"}),
    ...                       nodes.caption("", "— a sketch"), ids=["fig-5-1"])
    >>> doc += fig
    >>> figure_images(doc)
    {'fig-5-1': ('x/a.png', 'a sketch')}
    """
    out = {}
    for figure in doctree.findall(textbook_figure):
        image = next(iter(figure.findall(nodes.image)), None)
        label = figure["ids"][0]
        if image is None or textbook_number("textbook-figure", label) is None:
            continue
        candidates = image.get("candidates", {})
        uri = candidates.get("image/png") or candidates.get("*") or image["uri"]
        out[label] = (uri, caption_title(figure))
    return out


def thumbnail(source: pathlib.Path, target: pathlib.Path, width: int = THUMB_PX) -> None:
    """Write a copy of ``source`` at most ``width`` pixels wide (kept if already up to date).

    Examples
    --------
    >>> import tempfile
    >>> tmp = pathlib.Path(tempfile.mkdtemp())
    >>> Image.new("RGB", (1000, 500), "white").save(tmp / "a.png")
    >>> thumbnail(tmp / "a.png", tmp / "t" / "a.png", width=100)
    >>> Image.open(tmp / "t" / "a.png").size
    (100, 50)
    """
    if width <= 0:
        raise ValueError(f"width must be a positive number of pixels, got {width}")
    if target.exists() and target.stat().st_mtime >= source.stat().st_mtime:
        return
    target.parent.mkdir(parents=True, exist_ok=True)
    with Image.open(source) as image:
        image.thumbnail((width, width * 4))
        image.save(target, optimize=True)


def _item(app: Sphinx, fromdoc: str, number: int, found: tuple[str, str, str] | None
          ) -> nodes.container:
    item = nodes.container(classes=["osc-gallery-item"])
    label = f"Textbook Fig. 5.{number}"
    para = nodes.paragraph()
    if found is None:
        para += nodes.Text(f"{label}: missing")
        item += para
        return item
    docname, source, caption = found
    name = f"fig-5-{number}{pathlib.Path(source).suffix}"
    thumbnail(pathlib.Path(app.srcdir) / source, pathlib.Path(app.outdir) / GALLERY_DIR / name)
    # the single-page build (the PDF) puts every document on one page at the top folder
    here = "." if app.builder.name == "singlehtml" else posixpath.dirname(fromdoc) or "."
    src = posixpath.relpath(f"{GALLERY_DIR}/{name}", here)
    uri = app.builder.get_relative_uri(fromdoc, docname) + f"#fig-5-{number}"
    link = nodes.reference("", "", internal=True, refuri=uri)
    link += nodes.image(uri=src, candidates={"?": src}, alt=f"{label}: {caption}")
    link += nodes.inline("", label, classes=["osc-gallery-number"])
    para += link
    item += para
    return item


def gallery(app: Sphinx, fromdoc: str, n_figures: int) -> nodes.container:
    """The grid of thumbnails of textbook figures 5.1 to 5.``n_figures``, in that order."""
    images: dict[str, dict[str, tuple[str, str]]] = getattr(app.env, "osc_images", {})
    where = {label: (doc, *found) for doc, page in images.items()
             for label, found in page.items()}
    grid = nodes.container(classes=["osc-gallery"])
    for n in range(1, n_figures + 1):
        grid += _item(app, fromdoc, n, where.get(f"fig-5-{n}"))
    return grid
