"""Execute the book's notebooks in parallel into the cache that the HTML build reads.

``make book`` first runs ``python -m bookkit.execute``: every notebook of ``_toc.yml``
whose cached outputs are missing or out of date is executed, two at a time on this 2-core
machine, into the jupyter-cache at ``_build/.jupyter_cache``; the Sphinx build
(``execute_notebooks: cache``) then takes the outputs from there and executes only what is
still missing. A notebook that fails is not cached, so the build runs it again and fails
with its traceback.

The cache is keyed on the notebooks' code. Their results also depend on the package, so the
cache is emptied whenever the source changed (:func:`bookkit.cache.fresh_cache`); on a clean
clone (CI) every notebook is executed.

Three things keep that fast. Each worker takes one notebook at a time, the next one as soon
as it is free (jupyter-cache's own ``local-parallel`` hands out notebooks two by two, in the
order of the table of contents, so one worker could be left alone with the last two). The
bytecode of :mod:`oscillators` and :mod:`bookkit` is written once before the kernels start
(:func:`compile_packages`): where writing bytecode is off (``PYTHONDONTWRITEBYTECODE``),
every kernel would otherwise compile their 120 modules again, some 0.4 s each. And each
notebook's kernel is forked from a server of the worker's that has imported ipykernel and
:data:`WARM_MODULES` (:class:`bookkit.grading.forked_kernel.ForkServer`, the grader's, here
without sandbox or limits), instead of starting Python and importing them again: a kernel
started from scratch takes about 3 s before its first cell has run, a forked one about
1.4 s, and the 16 notebooks of the book take 52-54 s instead of 69-75 s (measured side by
side). jupyter-cache runs each notebook with nbclient, which takes the kernel manager to
use (:class:`_WarmWorker`); a server that fails falls back to a plain launch.
"""

from __future__ import annotations

import argparse
import compileall
import logging
import multiprocessing
import os
import pathlib
import sys
import time
import uuid
from typing import Any

import yaml
from jupyter_cache import get_cache
from jupyter_cache.executors import load_executor
from jupyter_cache.executors.base import ExecutorRunResult
from jupyter_cache.executors.basic import REPORT_LEVEL, ExecutionWorkerLocalMProc, ProcessData
from jupyter_cache.executors.utils import single_nb_execution
from jupyter_client.manager import AsyncKernelManager

import bookkit
import oscillators
from bookkit.cache import copy_executions, fresh_cache
from bookkit.grading.forked_kernel import ForkServer, forked_manager

__all__ = ["WARM_MODULES", "compile_packages", "execute", "toc_notebooks"]

#: What each worker's fork server imports before it forks a kernel per notebook: the
#: libraries the notebooks import whose import does nothing that depends on the kernel.
#: Not matplotlib, :mod:`oscillators` or :mod:`bookkit`: imported, they configure the
#: running IPython shell (matplotlib's inline backend, the retina figure format) or read
#: what the kernel sets up (``MPLBACKEND``), which a server has not got; each kernel imports
#: them itself, as a kernel started from scratch does (with matplotlib in the server, a
#: kernel shows no figure: ``tests/book/test_execute.py``).
WARM_MODULES = ("numpy", "scipy.integrate", "scipy.optimize", "scipy.special", "sympy")


def toc_notebooks(root: str | pathlib.Path) -> list[pathlib.Path]:
    """The notebooks listed in ``root/_toc.yml``, in order (entries without one are skipped).

    Examples
    --------
    >>> import tempfile, pathlib
    >>> root = pathlib.Path(tempfile.mkdtemp())
    >>> _ = (root / "_toc.yml").write_text(
    ...     "format: jb-book\\nroot: intro\\nchapters:\\n- file: a\\n- file: b\\n")
    >>> for name in ("intro.md", "a.ipynb", "b.ipynb"):
    ...     _ = (root / name).write_text("")
    >>> [p.name for p in toc_notebooks(root)]
    ['a.ipynb', 'b.ipynb']
    """
    root = pathlib.Path(root)
    toc = yaml.safe_load((root / "_toc.yml").read_text())
    found: list[pathlib.Path] = []

    def walk(node: object) -> None:
        if isinstance(node, dict):
            for key, value in node.items():
                if key in ("file", "root") and isinstance(value, str):
                    path = root / f"{value}.ipynb"
                    if path.exists():
                        found.append(path)
                else:
                    walk(value)
        elif isinstance(node, list):
            for item in node:
                walk(item)

    walk(toc)
    return found


def execute(root: str | pathlib.Path = ".", *, cache: str = "_build/.jupyter_cache",
            timeout: int = 120, reuse: str | pathlib.Path | None = None) -> int:
    """Fill the cache for the book in ``root``; return the number of notebooks that failed.

    Parameters
    ----------
    root : path
        The book (the folder of ``_toc.yml``).
    cache : str
        The jupyter-cache folder, relative to ``root``; emptied first if the package changed.
    timeout : int
        Seconds a cell may run.
    reuse : path, optional
        Another build's cache (the full edition's, for the student edition): a notebook
        whose code it executed with the current package is copied from it, not executed
        (:func:`bookkit.cache.copy_executions`).

    Examples
    --------
    >>> import tempfile, pathlib
    >>> root = pathlib.Path(tempfile.mkdtemp())
    >>> _ = (root / "_toc.yml").write_text("format: jb-book\\nroot: intro\\n")
    >>> _ = (root / "intro.md").write_text("# A book without notebooks\\n")
    >>> execute(root)  # doctest: +ELLIPSIS
    execute: package changed or no cache: emptied _build/.jupyter_cache
    execute: 0 executed, 0 failed, 0 crashed, in ... s (the rest were cached)
    0
    """
    root = pathlib.Path(root).resolve()
    cache_dir = root / cache
    if fresh_cache(cache_dir):
        print(f"execute: package changed or no cache: emptied {cache}")
    notebooks = toc_notebooks(root)
    if reuse is not None:
        copied = copy_executions(reuse, cache_dir, notebooks)
        print(f"execute: {len(copied)} notebooks taken from {reuse}, where their code is the "
              "same")
    jc = get_cache(str(cache_dir))
    for path in notebooks:
        jc.add_nb_to_project(str(path))
    start = time.perf_counter()
    compile_packages()
    result = _run_one_at_a_time(load_executor("local-parallel", cache=jc), timeout)
    elapsed = time.perf_counter() - start
    print(f"execute: {len(result.succeeded)} executed, {len(result.errored)} failed, "
          f"{len(result.excepted)} crashed, in {elapsed:.1f} s (the rest were cached)")
    for uri in result.errored + result.excepted:
        print(f"execute: FAILED {uri} (the build will run it again and show the error)")
    return len(result.errored) + len(result.excepted)


def compile_packages() -> list[pathlib.Path]:
    """Write the bytecode of :mod:`oscillators` and :mod:`bookkit` into their ``__pycache__``.

    Python reads bytecode even where it writes none (``PYTHONDONTWRITEBYTECODE``, ``-B``),
    so the kernels of the book, its tests and Sphinx then import the two packages without
    compiling their source. Up-to-date bytecode is left as it is.

    Returns
    -------
    list of Path
        The folders of the two packages.

    Examples
    --------
    >>> [p.name for p in compile_packages()]
    ['oscillators', 'bookkit']
    """
    roots = [pathlib.Path(p.__file__).resolve().parent for p in (oscillators, bookkit)]
    for root in roots:
        compileall.compile_dir(root, quiet=1)
    return roots


def _warm_manager() -> AsyncKernelManager:
    """A kernel manager whose kernel is forked by this process's fork server (started on
    first use, with :data:`WARM_MODULES`): the same ipykernel, environment and working
    directory as a plain launch, no limits (the launcher's ``0 0``, but for its file size
    limit of 64 MB)."""
    server = ForkServer.shared(dict(os.environ), modules=WARM_MODULES)
    # the kernel spec in the server's folder, removed with the server
    return forked_manager(AsyncKernelManager, pathlib.Path(server.private, "kernels"), "warm",
                          0, 0, server, "Python 3 (forked)", kernel_id=str(uuid.uuid4()))


class _WarmWorker(ExecutionWorkerLocalMProc):
    """jupyter-cache's worker of ``local-parallel``, with the kernel of
    :func:`_warm_manager`."""

    @staticmethod
    def execute(project_nb: Any, data: ProcessData) -> Any:
        cwd = str(pathlib.Path(project_nb.uri).parent)
        return single_nb_execution(project_nb.nb, cwd=cwd, timeout=data.timeout,
                                   allow_errors=data.allow_errors, km=_warm_manager())


def _run_one_at_a_time(executor: Any, timeout: int) -> Any:
    """``executor.run_and_cache()`` of jupyter-cache's ``local-parallel``, with each worker
    given one notebook at a time (``chunksize=1``) instead of ``Pool.map``'s chunks, and
    the kernels forked (:class:`_WarmWorker`)."""
    records = executor.get_records(clear_tracebacks=True)
    executor.logger.info(f"Executing {len(records)} notebook(s) over pool of "
                         f"{os.cpu_count()} processors")
    level = executor.logger.level
    multiprocessing.log_to_stderr(REPORT_LEVEL if level == logging.INFO else level)
    work = [ProcessData(r.pk, r.uri, executor.cache, timeout, False) for r in records]
    with multiprocessing.Pool() as pool:
        results = list(pool.imap(_WarmWorker(), work, chunksize=1))
        pool.close()  # the workers end normally (not terminated), their fork servers with
        pool.join()  # them, each removing its folder
    return ExecutorRunResult(succeeded=[uri for code, uri in results if code == 0],
                             excepted=[uri for code, uri in results if code == 1],
                             errored=[uri for code, uri in results if code == 2])


def main(argv: list[str] | None = None) -> int:
    """Command-line entry point. Failures are left for the build to report."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("root", nargs="?", default=".")
    parser.add_argument("--timeout", type=int, default=120)
    args = parser.parse_args(argv)
    execute(args.root, timeout=args.timeout)
    return 0


if __name__ == "__main__":
    sys.exit(main())
