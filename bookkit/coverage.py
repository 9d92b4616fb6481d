"""The tables of the coverage and errata pages, built from what the chapters recorded.

While Sphinx reads the executed chapters, :mod:`bookkit.sphinxext` collects per page the
check tables (their rows travel as JSON in the rendered table) and, from the notebook
itself, what pins the data of each textbook figure (the figure cell's metadata
``{"oscillators": {"checked_by": ["check: <entry>", "test: tests/...::test_x"]}}``). This
module turns that record into docutils tables:

- :func:`figure_rows`: every textbook figure 5.1-5.32, the page that regenerates it and the
  checks and tests that pin the data it shows;
- :func:`check_rows` and :func:`source_counts`: every checked value with its source
  (textbook, erratum, own, cross-check), and how many of each;
- :func:`errata_rows`: every place where the textbook is wrong or imprecise, with the
  corrected value and the page and check that prove it.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterator
from typing import Any

from docutils import nodes
from sphinx.application import Sphinx
from sphinx.environment import BuildEnvironment

from bookkit.check_entry import SOURCES

__all__ = ["N_FIGURES", "check_rows", "errata_rows", "figure_rows", "source_counts", "table"]

N_FIGURES = 32


def _row(*cells: nodes.Node | str) -> nodes.row:
    row = nodes.row()
    for cell in cells:
        entry = nodes.entry()
        para = nodes.paragraph()
        para += cell if isinstance(cell, nodes.Node) else nodes.Text(str(cell))
        entry += para
        row += entry
    return row


def table(header: list[str], rows: list[nodes.row], widths: list[int]) -> nodes.table:
    """A docutils table with a header row.

    Examples
    --------
    >>> t = table(["a", "b"], [], [1, 1])
    >>> t["classes"], len(t.children[0].children)    # a tgroup of two colspecs and a head
    (['osc-coverage'], 4)
    """
    out = nodes.table(classes=["osc-coverage"])
    group = nodes.tgroup(cols=len(header))
    for w in widths:
        group += nodes.colspec(colwidth=w)
    thead = nodes.thead()
    thead += _row(*header)
    group += thead
    body = nodes.tbody()
    for r in rows:
        body += r
    group += body
    out += group
    return out


def _link(app: Sphinx, fromdoc: str, todoc: str, anchor: str, text: str) -> nodes.reference:
    uri = app.builder.get_relative_uri(fromdoc, todoc)
    if anchor:
        uri += "#" + anchor
    return nodes.reference("", text, internal=True, refuri=uri)


def _title(env: BuildEnvironment, docname: str) -> str:
    title = env.titles.get(docname)
    return title.astext() if title is not None else docname


def _toc_order(app: Sphinx) -> list[str]:
    """Documents in reading order (the toctree), falling back to alphabetical."""
    env = app.env
    seen: list[str] = []

    def walk(doc: str) -> None:
        if doc in seen:
            return
        seen.append(doc)
        for child in env.toctree_includes.get(doc, []):
            walk(child)

    walk(app.config.root_doc)
    return seen + sorted(set(env.found_docs) - set(seen))


def _entries(app: Sphinx) -> Iterator[tuple[str, dict[str, Any]]]:
    """Every recorded check entry with its page, in reading order."""
    store: dict[str, list[dict[str, Any]]] = getattr(app.env, "osc_checks", {})
    order = {doc: i for i, doc in enumerate(_toc_order(app))}
    for docname in sorted(store, key=lambda d: (order.get(d, 10**6), d)):
        for recorded in store[docname]:
            for entry in recorded["entries"]:
                yield docname, entry


def figure_rows(app: Sphinx, fromdoc: str) -> tuple[list[nodes.row], int]:
    """One row per textbook figure: label, caption, page, what pins its data; and a count.

    Examples
    --------
    >>> from types import SimpleNamespace as NS
    >>> env = NS(domaindata={"std": {"labels": {}}}, osc_pins={})
    >>> rows, done = figure_rows(NS(env=env), "book/coverage")
    >>> len(rows), done
    (32, 0)
    """
    labels = app.env.domaindata["std"]["labels"]
    pins: dict[str, dict[str, list[str]]] = getattr(app.env, "osc_pins", {})
    by_figure = {fig: p for page in pins.values() for fig, p in page.items()}
    rows, done = [], 0
    for n in range(1, N_FIGURES + 1):
        key = f"fig-5-{n}"
        if key in labels:
            docname, anchor, caption = labels[key]
            done += 1
            rows.append(_row(f"Fig. 5.{n}", caption or "",
                             _link(app, fromdoc, docname, anchor, _title(app.env, docname)),
                             "; ".join(by_figure.get(key, [])) or "not pinned"))
        else:
            rows.append(_row(f"Fig. 5.{n}", "", "missing", ""))
    return rows, done


def source_counts(app: Sphinx) -> Counter[str]:
    """How many recorded entries come from each source, and how many ``passed``.

    Examples
    --------
    >>> from types import SimpleNamespace as NS
    >>> env = NS(osc_checks={"p": [{"entries": [{"source": "own", "passed": True}]}]},
    ...          toctree_includes={}, found_docs={"p"})
    >>> dict(source_counts(NS(env=env, config=NS(root_doc="p"))))
    {'own': 1, 'passed': 1}
    """
    counts: Counter[str] = Counter()
    for _doc, entry in _entries(app):
        counts[entry["source"]] += 1
        counts["passed"] += bool(entry["passed"])
    return counts


def check_rows(app: Sphinx, fromdoc: str) -> list[nodes.row]:
    """One row per checked value, in reading order, with its source."""
    rows = []
    for docname, e in _entries(app):
        value = e["textbook"] or e["reference"]
        if e["erratum"]:
            value += f" (erratum: {e['erratum']})"
        rows.append(_row(_link(app, fromdoc, docname, "", _title(app.env, docname)),
                         e["name"], e["source"], value, e["computed"], e["tolerance"],
                         "pass" if e["passed"] else "FAIL"))
    return rows


def errata_rows(app: Sphinx, fromdoc: str) -> list[nodes.row]:
    """One row per erratum entry: where, what the textbook prints, the correction, proof.

    Examples
    --------
    >>> from types import SimpleNamespace as NS
    >>> env = NS(osc_checks={}, toctree_includes={}, found_docs=set())
    >>> errata_rows(NS(env=env, config=NS(root_doc="intro")), "book/errata")
    []
    """
    return [_row(e["ref"], e["textbook"], e["erratum"] or "",
                 _link(app, fromdoc, docname, "", _title(app.env, docname)),
                 e["name"] + (f" ({e['note']})" if e["note"] else ""))
            for docname, e in _entries(app) if e["source"] == "erratum"]


def summary(app: Sphinx, done: int) -> str:
    """The coverage page's headline: figures regenerated and checks by source."""
    counts = source_counts(app)
    total = sum(counts[s] for s in SOURCES)
    return (f"Figures: {done} of {N_FIGURES} textbook figures regenerated. "
            f"Checks: {counts['passed']} of {total} checked values pass: "
            f"{counts['textbook'] + counts['erratum']} textbook values checked "
            f"({counts['erratum']} of them against an erratum), "
            f"{counts['cross-check']} cross-checks, {counts['own']} of our own.")
