"""The book's Sphinx extension: the coverage page, and re-execution when the package changed.

It does three things, registered by :func:`setup` (listed in ``_config.yml``):

- **The coverage page.** While Sphinx reads the executed chapters it collects, per page,
  the check tables that :class:`bookkit.CheckTable` rendered (their rows travel as JSON in
  the table's ``data-checks`` attribute). The directive ``coverage-table`` (used on
  ``book/coverage.md``) is replaced, once every page has been read, by two tables: every
  textbook figure 5.1-5.32 with a link to the page that regenerates it (or "missing"), and
  every checked number with its verdict.
- **No stale outputs.** When the source of the packages changed since the last build
  (:func:`bookkit.package_hash.package_hash`), the notebook cache is emptied
  (:func:`bookkit.cache.fresh_cache`) and every notebook is marked outdated, since Sphinx
  by itself only rebuilds pages whose own files changed.
- **One copy of each inline script** on a page (sphinx-thebe registers its configuration
  once per read, which would declare a constant twice).
"""

from __future__ import annotations

import html
import json
import re
from typing import Any

from docutils import nodes
from sphinx.application import Sphinx
from sphinx.environment import BuildEnvironment
from sphinx.util.docutils import SphinxDirective

from bookkit.cache import fresh_cache
from bookkit.package_hash import package_hash

__all__ = ["setup"]

N_FIGURES = 32

#: A check table as CheckTable.to_html renders it; its rows travel as JSON in data-checks.
CHECK_TABLE_HTML = re.compile(r'<table class="osc-checks" data-checks="([^"]*)"')


class coverage_placeholder(nodes.General, nodes.Element):  # docutils names nodes in lower case
    """Replaced by the coverage tables when the doctree is resolved."""


class CoverageTable(SphinxDirective):
    """``coverage-table``: the figure and check coverage of the whole book."""

    has_content = False

    def run(self) -> list[nodes.Node]:
        return [coverage_placeholder()]


def _collect_checks(app: Sphinx, doctree: nodes.document) -> None:
    env = app.env
    found = []
    for raw in doctree.findall(nodes.raw):
        for match in CHECK_TABLE_HTML.finditer(raw.astext()):
            found.append(json.loads(html.unescape(match.group(1))))
    if found:
        store = env.__dict__.setdefault("osc_checks", {})
        store[env.docname] = found


def _purge(app: Sphinx, env: BuildEnvironment, docname: str) -> None:
    env.__dict__.setdefault("osc_checks", {}).pop(docname, None)


def _merge(app: Sphinx, env: BuildEnvironment, docnames: Any, other: BuildEnvironment) -> None:
    store = env.__dict__.setdefault("osc_checks", {})
    store.update(getattr(other, "osc_checks", {}))


def _row(*cells: nodes.Node | str) -> nodes.row:
    row = nodes.row()
    for cell in cells:
        entry = nodes.entry()
        para = nodes.paragraph()
        para += cell if isinstance(cell, nodes.Node) else nodes.Text(str(cell))
        entry += para
        row += entry
    return row


def _table(header: list[str], rows: list[nodes.row], widths: list[int]) -> nodes.table:
    table = nodes.table(classes=["osc-coverage"])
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
    table += group
    return table


def _link(app: Sphinx, fromdoc: str, todoc: str, anchor: str, text: str) -> nodes.reference:
    uri = app.builder.get_relative_uri(fromdoc, todoc)
    if anchor:
        uri += "#" + anchor
    return nodes.reference("", text, internal=True, refuri=uri)


def _title(env: BuildEnvironment, docname: str) -> str:
    title = env.titles.get(docname)
    return title.astext() if title is not None else docname


def figure_rows(app: Sphinx, fromdoc: str) -> tuple[list[nodes.row], int]:
    """One row per textbook figure: label, caption, page, status."""
    labels = app.env.domaindata["std"]["labels"]
    rows, done = [], 0
    for n in range(1, N_FIGURES + 1):
        key = f"fig-5-{n}"
        if key in labels:
            docname, anchor, caption = labels[key]
            done += 1
            rows.append(_row(f"Fig. 5.{n}", caption or "",
                             _link(app, fromdoc, docname, anchor, _title(app.env, docname)),
                             "regenerated"))
        else:
            rows.append(_row(f"Fig. 5.{n}", "", "", "missing"))
    return rows, done


def check_rows(app: Sphinx, fromdoc: str) -> tuple[list[nodes.row], int, int]:
    """One row per checked number, in the order of the table of contents."""
    store: dict[str, list[dict[str, Any]]] = getattr(app.env, "osc_checks", {})
    order = {doc: i for i, doc in enumerate(_toc_order(app))}
    rows, total, passed = [], 0, 0
    for docname in sorted(store, key=lambda d: (order.get(d, 10**6), d)):
        for table in store[docname]:
            for e in table["entries"]:
                total += 1
                passed += bool(e["passed"])
                textbook = e["textbook"] + (f" (erratum: {e['erratum']})" if e["erratum"] else "")
                rows.append(_row(_link(app, fromdoc, docname, "", _title(app.env, docname)),
                                 e["name"], textbook, e["computed"], e["tolerance"],
                                 "pass" if e["passed"] else "FAIL"))
    return rows, total, passed


def _toc_order(app: Sphinx) -> list[str]:
    """Documents in reading order (the toctree), falling back to alphabetical."""
    env = app.env
    root = app.config.root_doc
    seen: list[str] = []

    def walk(doc: str) -> None:
        if doc in seen:
            return
        seen.append(doc)
        for child in env.toctree_includes.get(doc, []):
            walk(child)

    walk(root)
    return seen + sorted(set(env.found_docs) - set(seen))


def _resolve(app: Sphinx, doctree: nodes.document, fromdoc: str) -> None:
    for node in list(doctree.findall(coverage_placeholder)):
        frows, done = figure_rows(app, fromdoc)
        crows, total, passed = check_rows(app, fromdoc)
        out: list[nodes.Node] = []
        out.append(nodes.paragraph(text=(
            f"Figures: {done} of {N_FIGURES} textbook figures regenerated. "
            f"Checks: {passed} of {total} checked values pass.")))
        out.append(_table(["figure", "caption", "regenerated on", "status"], frows,
                          [8, 60, 24, 10]))
        out.append(_table(["page", "check", "textbook", "computed", "tolerance", "verdict"],
                          crows, [20, 34, 16, 16, 10, 6]))
        node.replace_self(out)


def _dedupe_scripts(app: Sphinx, pagename: str, templatename: str, context: dict[str, Any],
                    doctree: Any) -> None:
    """Drop repeated inline scripts from a page.

    sphinx-thebe registers its configuration script once per read of the documents, and a
    page that declares ``const THEBE_JS_URL`` twice logs an error in the browser console.
    """
    seen, kept = set(), []
    for script in context.get("script_files", []):
        attributes = getattr(script, "attributes", {})
        key = (str(getattr(script, "filename", None) or ""), tuple(sorted(attributes.items())))
        if key not in seen:
            seen.add(key)
            kept.append(script)
    if "script_files" in context:  # in place: later handlers (MathJax) append to this list
        context["script_files"][:] = kept


def _outdated_by_package(app: Sphinx, env: BuildEnvironment, added: set[str],
                         changed: set[str], removed: set[str]) -> list[str]:
    """Re-execute every notebook when the package changed since the last build.

    Sphinx rebuilds incrementally from the pages' own modification times; a change in
    ``oscillators`` alone would otherwise leave old numbers and figures in place.
    """
    nb_config = getattr(env, "mystnb_config", None)  # myst-nb resolves the cache's path
    cache = getattr(nb_config, "execution_cache_path", "")
    if getattr(nb_config, "execution_mode", "") == "cache" and cache:
        fresh_cache(cache)  # cached outputs computed by other package code are dropped
    current = package_hash()
    if getattr(env, "osc_package_hash", None) == current:
        return []
    env.osc_package_hash = current
    return [doc for doc in env.found_docs if str(env.doc2path(doc)).endswith(".ipynb")]


def setup(app: Sphinx) -> dict[str, Any]:
    """Register the directive ``coverage-table`` and the event handlers with Sphinx.

    Parameters
    ----------
    app : sphinx.application.Sphinx
        The application; Sphinx calls this for every extension listed in the configuration.

    Returns
    -------
    dict
        The extension's metadata (safe for parallel reading and writing).

    Examples
    --------
    >>> class App:  # records what the extension registers
    ...     def __init__(self):
    ...         self.events = []
    ...     def add_node(self, node): pass
    ...     def add_directive(self, name, cls): self.directive = name
    ...     def connect(self, event, handler, priority=500): self.events.append(event)
    >>> app = App()
    >>> setup(app)["parallel_read_safe"], app.directive
    (True, 'coverage-table')
    >>> app.events[:3]
    ['doctree-read', 'env-purge-doc', 'env-get-outdated']
    """
    app.add_node(coverage_placeholder)
    app.add_directive("coverage-table", CoverageTable)
    app.connect("doctree-read", _collect_checks)
    app.connect("env-purge-doc", _purge)
    app.connect("env-get-outdated", _outdated_by_package)
    app.connect("env-merge-info", _merge)
    app.connect("doctree-resolved", _resolve)
    app.connect("html-page-context", _dedupe_scripts, priority=100)  # before the theme
    return {"version": "0.1", "parallel_read_safe": True, "parallel_write_safe": True,
            "env_version": 1}
