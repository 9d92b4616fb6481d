"""One number per figure and exercise: the textbook's own numbers, not Sphinx's running count.

With ``numfig`` and no numbered toctree, Sphinx counts figures and exercises through the
whole book ("Fig. 7", "Exercise 3"), which contradicts the textbook number that a caption
or a page title carries ("Textbook Fig. 5.3", "Exercise 5.3"). Sphinx has no setting that
takes a number from a label, so this module does it, in three small steps:

- :class:`TextbookFigures` (a read transform) turns each figure labelled ``fig-5-N`` into a
  :class:`textbook_figure`, an enumerable node of its own type ``textbook-figure``
  (``numfig_format``: "Textbook Fig. %s"), and takes the words "Textbook Fig. 5.N" off the
  front of its caption, since Sphinx now prints them as the caption's number. The book's own
  captioned figures stay ordinary figures with their own format (``numfig_format.figure``
  in ``_config.yml``).
- :func:`assign_textbook_numbers` (``env-get-updated``, after Sphinx has counted) replaces
  the counted number of every ``fig-5-N`` and every exercise labelled ``ex-5-N`` by
  ``(5, N)``; captions, exercise titles, "Solution to Exercise 5.N" and every ``{numref}``
  then read the textbook number.
- :func:`restore_counted_numbers` (``env-get-updated``, before Sphinx counts) puts back the
  numbers as Sphinx counted them, so that Sphinx's own check for changed numbers compares
  like with like and an unchanged book is not rewritten on every build.

A caption that does not begin with its own textbook number is reported as a warning, which
fails the ``-W`` build.
"""

from __future__ import annotations

import copy
import re
from typing import Any

from docutils import nodes
from sphinx.application import Sphinx
from sphinx.environment import BuildEnvironment
from sphinx.transforms import SphinxTransform
from sphinx.util import logging
from sphinx.writers.html5 import HTML5Translator
from sphinx.writers.latex import LaTeXTranslator
from sphinx.writers.text import TextTranslator

__all__ = ["FIGURE_TYPE", "TextbookFigures", "assign_textbook_numbers", "caption_title",
           "restore_counted_numbers", "setup", "textbook_figure", "textbook_number"]

logger = logging.getLogger(__name__)

#: The enumerable type of the textbook's figures (a key of ``numfig_format``).
FIGURE_TYPE = "textbook-figure"
FIGURE_FORMAT = "Textbook Fig. %s"
#: Labels that carry a textbook number, per enumerable type.
LABELS = {FIGURE_TYPE: re.compile(r"fig-5-(\d+)"), "exercise": re.compile(r"ex-5-(\d+)")}


class textbook_figure(nodes.figure):  # docutils names nodes in lower case
    """A figure of the textbook, numbered by its label ``fig-5-N`` as "Textbook Fig. 5.N"."""


def textbook_number(figtype: str, label: str) -> tuple[int, int] | None:
    """The textbook number that a label carries, or None.

    Examples
    --------
    >>> textbook_number("textbook-figure", "fig-5-17"), textbook_number("exercise", "ex-5-3")
    ((5, 17), (5, 3))
    >>> textbook_number("exercise", "fig-5-17") is None
    True
    """
    pattern = LABELS.get(figtype)
    match = pattern.fullmatch(label) if pattern else None
    return (5, int(match.group(1))) if match else None


def caption_title(node: nodes.Element) -> str:
    """The words of a textbook figure's caption without its number (the label's title).

    Examples
    --------
    >>> fig = textbook_figure("", nodes.caption("", "— a sketch"))
    >>> caption_title(fig)
    'a sketch'
    """
    caption = next(iter(node.findall(nodes.caption)), None)
    return caption.astext().lstrip("— ").strip() if caption is not None else ""


class TextbookFigures(SphinxTransform):
    """Make each figure labelled ``fig-5-N`` a :class:`textbook_figure` (before the domains
    record the labels, priority 850), its caption without the number Sphinx now prints."""

    default_priority = 800

    def apply(self, **kwargs: Any) -> None:
        for figure in list(self.document.findall(nodes.figure)):
            number = next((n for n in map(lambda i: textbook_number(FIGURE_TYPE, i),
                                          figure["ids"]) if n), None)
            if number is None or isinstance(figure, textbook_figure):
                continue
            new = textbook_figure(figure.rawsource, *figure.children, **figure.attributes)
            new.source, new.line = figure.source, figure.line
            figure.replace_self(new)
            for ident in new["ids"]:
                self.document.ids[ident] = new
            self._strip_number(new, "Textbook Fig. {}.{}".format(*number))

    def _strip_number(self, figure: textbook_figure, prefix: str) -> None:
        caption = next(iter(figure.findall(nodes.caption)), None)
        text = next(iter(caption.findall(nodes.Text)), None) if caption is not None else None
        if text is None or not (str(text) + " ").startswith(prefix + " "):
            logger.warning("the caption of %s does not begin with %r", figure["ids"][0],
                           prefix, location=figure)
            return
        text.parent.replace(text, nodes.Text(str(text)[len(prefix):].lstrip(" ")))


def restore_counted_numbers(app: Sphinx, env: BuildEnvironment) -> list[str]:
    """Before Sphinx counts (``env-get-updated``, priority 100): its counted numbers back."""
    counted = getattr(env, "osc_counted_fignumbers", None)
    if counted is not None:
        env.toc_fignumbers = copy.deepcopy(counted)
    return []


def assign_textbook_numbers(app: Sphinx, env: BuildEnvironment) -> list[str]:
    """After Sphinx counted (``env-get-updated``, priority 900): textbook numbers in place.

    Returns the pages whose numbers changed since the last build (to be written again).
    """
    env.osc_counted_fignumbers = copy.deepcopy(env.toc_fignumbers)
    for by_type in env.toc_fignumbers.values():
        for figtype in LABELS:
            numbers = by_type.get(figtype, {})
            for label in numbers:
                numbers[label] = textbook_number(figtype, label) or numbers[label]
    previous = getattr(env, "osc_textbook_fignumbers", {})
    changed = [doc for doc, n in env.toc_fignumbers.items() if previous.get(doc) != n]
    env.osc_textbook_fignumbers = copy.deepcopy(env.toc_fignumbers)
    return changed


def _default_format(app: Sphinx, config: Any) -> None:
    config.numfig_format.setdefault(FIGURE_TYPE, FIGURE_FORMAT)


def setup(app: Sphinx) -> None:
    """Register the node, the transform and the handlers (called by :mod:`bookkit.sphinxext`).

    Examples
    --------
    >>> class App:
    ...     def __init__(self): self.calls = []
    ...     def __getattr__(self, name): return lambda *a, **k: self.calls.append(name)
    >>> app = App(); setup(app); sorted(set(app.calls))
    ['add_enumerable_node', 'add_transform', 'connect']
    """
    app.add_enumerable_node(  # written as a figure by every writer
        textbook_figure, FIGURE_TYPE, caption_title,
        html=(HTML5Translator.visit_figure, HTML5Translator.depart_figure),
        latex=(LaTeXTranslator.visit_figure, LaTeXTranslator.depart_figure),
        text=(TextTranslator.visit_figure, TextTranslator.depart_figure))
    app.add_transform(TextbookFigures)
    app.connect("config-inited", _default_format, priority=900)  # after Sphinx's defaults
    app.connect("env-get-updated", restore_counted_numbers, priority=100)
    app.connect("env-get-updated", assign_textbook_numbers, priority=900)
