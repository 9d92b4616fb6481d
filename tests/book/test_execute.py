"""Parallel pre-execution into the build's cache: which notebooks, and when the cache empties."""

import base64
import os
import pathlib

import nbformat
from nbclient import NotebookClient

from bookkit import cache as nbcache
from bookkit import execute
from bookkit.package_hash import package_hash

ROOT = pathlib.Path(__file__).resolve().parents[2]


def test_toc_notebooks_are_the_chapters_of_the_table_of_contents():
    found = {p.relative_to(ROOT).as_posix() for p in execute.toc_notebooks(ROOT)}
    on_disk = {p.relative_to(ROOT).as_posix()
               for p in (ROOT / "book").rglob("*.ipynb") if ".ipynb_checkpoints" not in p.parts}
    assert found == on_disk  # every chapter notebook is listed, and nothing else
    assert "book/sections/5-1-conservative-oscillator.ipynb" in found


def test_cache_is_emptied_when_the_package_changed(tmp_path):
    cache = tmp_path / "cache"
    assert nbcache.fresh_cache(cache)  # no cache yet
    (cache / "executed.txt").write_text("outputs")
    assert not nbcache.fresh_cache(cache)  # same package: kept
    assert (cache / "executed.txt").exists()
    (cache / nbcache.STAMP).write_text("0" * 64 + "\n")  # outputs of other package code
    assert nbcache.fresh_cache(cache)
    assert not (cache / "executed.txt").exists()
    assert (cache / nbcache.STAMP).read_text().strip() == package_hash()


def _book(root: pathlib.Path, code: str) -> pathlib.Path:
    """A one-notebook book in ``root`` whose notebook prints ``code``'s output."""
    import nbformat

    root.mkdir(parents=True)
    (root / "_toc.yml").write_text("format: jb-book\nroot: intro\nchapters:\n- file: a\n")
    (root / "intro.md").write_text("# Intro\n")
    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(code)])
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3",
                                 "language": "python"}
    nbformat.write(nb, root / "a.ipynb")
    return root / "a.ipynb"


def test_a_build_is_read_back_and_shared_only_for_the_same_code_and_package(tmp_path, capsys):
    full = _book(tmp_path / "full", "print(6 * 7)")
    cache = full.parent / "_build" / ".jupyter_cache"
    assert nbcache.executed_notebook(full, cache) is None  # no build yet
    assert execute.execute(full.parent) == 0
    executed = nbcache.executed_notebook(full, cache)
    assert executed.cells[0].outputs[0].text == "42\n"
    # a second edition: the same code is taken from the first build, other code is executed
    capsys.readouterr()
    for name, code, printed, taken, runs in (("same", "print(6 * 7)", "42", 1, 0),
                                             ("other", "print(6 * 8)", "48", 0, 1)):
        edition = _book(tmp_path / name, code)
        assert execute.execute(edition.parent, reuse=cache) == 0
        said = capsys.readouterr().out
        assert f"{taken} notebooks taken from" in said and f"{runs} executed" in said
        ran = nbcache.executed_notebook(edition, edition.parent / "_build" / ".jupyter_cache")
        assert ran.cells[0].outputs[0].text == printed + "\n"
    # outputs of other package code are never read back
    (cache / nbcache.STAMP).write_text("0" * 64 + "\n")
    assert nbcache.executed_notebook(full, cache) is None


#: a cell of each kind the book's kernels must give as a kernel started from scratch does:
#: matplotlib's inline figure in the book's retina format (set when bookkit is imported),
#: a SymPy result shown as LaTeX, and which process ran it
_KINDS = """
import os
import matplotlib.pyplot as plt
import sympy as sp
import bookkit  # noqa: F401  (the retina figure format)
x = sp.Symbol("x")
display(sp.integrate(sp.cos(x) ** 3, x))
plt.figure(figsize=(2, 1.5)); plt.plot([0, 1], [1, 0]); plt.show()
print(os.getppid())
"""


def test_the_book_kernels_are_forked_and_give_what_a_fresh_kernel_gives(tmp_path):
    notebook = _book(tmp_path / "book", _KINDS)
    assert execute.execute(notebook.parent) == 0
    warm = nbcache.executed_notebook(notebook, notebook.parent / "_build" / ".jupyter_cache")
    cold = nbformat.read(notebook, as_version=4)
    NotebookClient(cold, kernel_name="python3",
                   resources={"metadata": {"path": str(notebook.parent)}}).execute()
    (w_math, w_figure, w_pid), (c_math, c_figure, c_pid) = (
        nb.cells[0].outputs for nb in (warm, cold))
    assert w_math["data"] == c_math["data"] and "text/latex" in w_math["data"]
    # the same PNG, twice the pixels of its displayed size
    assert w_figure["data"] == c_figure["data"] and "image/png" in w_figure["data"]
    assert w_figure["metadata"] == c_figure["metadata"]
    png = base64.b64decode(w_figure["data"]["image/png"])
    assert int.from_bytes(png[16:20], "big") == 2 * w_figure["metadata"]["image/png"]["width"]
    # the cold kernel is nbclient's child (this process's); the warm one is the fork
    # server's, in the execute's pool
    assert int(c_pid["text"]) == os.getpid() and int(w_pid["text"]) != os.getpid()
