"""ARIA roles of the rendered bibliography that an accessibility audit accepts.

docutils' HTML5 writer renders the citations of a page (the references that
sphinxcontrib-bibtex lists) as ``<div role="list">`` holding ``<div
role="doc-biblioentry">``. ARIA 1.3 deprecates ``doc-biblioentry``, and a ``list`` whose
children are not ``listitem`` is an error (axe-core: ``aria-deprecated-role``,
``aria-required-children``, WCAG 2 A). Neither docutils nor the theme has an option for this
role, so the book's writer renders each citation as a ``listitem`` of that list; everything
else of docutils' rendering (ids, classes, the closing of the list) is kept.
"""

from __future__ import annotations

from docutils import nodes
from sphinx.application import Sphinx
from sphinx.writers.html5 import HTML5Translator

__all__ = ["setup", "visit_citation"]


def visit_citation(self: HTML5Translator, node: nodes.citation) -> None:
    """Open a citation as a ``listitem`` of a ``list`` (docutils' markup, one role changed).

    Examples
    --------
    >>> from types import SimpleNamespace as NS
    >>> writer = NS(body=[], starttag=lambda n, tag, **kw: f"<{tag} role={kw['role']}>")
    >>> doc = nodes.document(None, None)
    >>> doc += nodes.citation()
    >>> visit_citation(writer, doc[0]); writer.body
    ['<div role="list" class="citation-list">\\n', '<div role=listitem>']
    """
    if not isinstance(node.previous_sibling(), type(node)):
        self.body.append('<div role="list" class="citation-list">\n')
    self.body.append(self.starttag(node, "div", classes=[node.tagname], role="listitem"))


def setup(app: Sphinx) -> None:
    """Use :func:`visit_citation` in the HTML writer (called by :mod:`bookkit.sphinxext`)."""
    app.add_node(nodes.citation, override=True,
                 html=(visit_citation, HTML5Translator.depart_citation))
