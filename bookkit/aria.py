"""ARIA roles of the rendered bibliography that an accessibility audit accepts.

docutils' HTML5 writer renders the citations of a page (the references that
sphinxcontrib-bibtex lists) as ``<div role="list">`` holding ``<div
role="doc-biblioentry">``. ARIA 1.3 deprecates ``doc-biblioentry``, and a ``list`` whose
children are not ``listitem`` is an error (axe-core: ``aria-deprecated-role``,
``aria-required-children``, WCAG 2 A). Neither docutils nor the theme has an option for this
role, so the book's writer renders each citation as a ``listitem`` of that list; everything
else of docutils' rendering (ids, classes, the closing of the list) is kept.

myst-nb renders a cell with a hidden input (the student edition's check registrations,
:mod:`bookkit.check_cells`) as a ``<details>`` whose ``<summary aria-label="Toggle hidden
content">`` shows the cell's prompt ("Show the check registrations"): a name that does not
contain the visible text (WCAG 2.5.3 Label in Name, axe-core: ``label-content-name-mismatch``).
The book's writer renders it without that aria-label, so the summary is named by its prompt.
"""

from __future__ import annotations

from docutils import nodes
from myst_nb.sphinx_ import HideCodeCellNode, depart_HideCellInput, visit_HideCellInput
from sphinx.application import Sphinx
from sphinx.writers.html5 import HTML5Translator

__all__ = ["setup", "visit_citation", "visit_hidden_cell"]

_MYST_NB_LABEL = ' aria-label="Toggle hidden content"'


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


def visit_hidden_cell(self: HTML5Translator, node: HideCodeCellNode) -> None:
    """Open a cell with a hidden input as myst-nb does, without the summary's aria-label.

    Examples
    --------
    >>> from types import SimpleNamespace as NS
    >>> writer = NS(body=["<p>before</p>"])
    >>> cell = HideCodeCellNode(classes=["above-input"], prompt_show="Show", prompt_hide="Hide")
    >>> visit_hidden_cell(writer, cell); writer.body[2]
    '<summary>\\n'
    """
    start = len(self.body)
    visit_HideCellInput(self, node)
    self.body[start:] = [part.replace(_MYST_NB_LABEL, "") for part in self.body[start:]]


def setup(app: Sphinx) -> None:
    """Use :func:`visit_citation` and :func:`visit_hidden_cell` in the HTML writer (called
    by :mod:`bookkit.sphinxext`)."""
    app.add_node(nodes.citation, override=True,
                 html=(visit_citation, HTML5Translator.depart_citation))
    app.add_node(HideCodeCellNode, override=True,
                 html=(visit_hidden_cell, depart_HideCellInput))
