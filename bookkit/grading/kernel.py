"""Run one submitted notebook in a fresh, limited kernel and read its answers (nbclient).

Each run gets a new kernel process, forked by this worker's fork server
(:mod:`bookkit.grading.forked_kernel`: the libraries imported, no student code ever run)
and started by :mod:`bookkit.grading.limited_kernel` (memory, CPU and file size limits set
in the kernel process), in the sandbox of :mod:`bookkit.grading.sandbox` (its own empty
working directory and ``HOME``, no network, nothing of the grader's visible), and a
scrubbed environment: only ``PATH``, ``LANG`` and a few settings that keep the kernel
cheap, so that no variable of the grader's (the course secret above all) reaches student
code. The grader speaks to the kernel over Unix sockets (jupyter_client's ``ipc``
transport) in a folder shared with that kernel alone, and keeps nothing of what the kernel
sends but the results of its own reading cells, up to a size. Without the sandbox
(``sandboxed=False``, the instructor's ``--no-sandbox``) the working directory is a
temporary folder of the grader's.

nbclient runs the cells one at a time, which gives a time limit per cell (its ``timeout``)
and per notebook (what is left of the notebook's budget when a cell starts); the first
failing cell ends the run, as "Run All" does in Jupyter. The answers are read
(:mod:`bookkit.grading.extract`) after every cell that names an answer variable and at the
end, so a later crash or endless loop does not lose the answers given before it.
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import shutil
import sys
import tempfile
import time
import uuid
from collections.abc import Collection, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import nbformat
import zmq
import zmq.asyncio
from jupyter_client.manager import AsyncKernelManager
from nbclient import NotebookClient
from nbclient.exceptions import CellExecutionError, CellTimeoutError, DeadKernelError
from traitlets import default

from bookkit.grading.extract import MAX_TEXT, parse_answers, read_code
from bookkit.grading.forked_kernel import ForkServer, forked_manager
from bookkit.grading.sandbox import NOBODY, SOCKETS, WORKDIR, readonly_paths

__all__ = ["Execution", "Limits", "run_submission"]

KERNEL_NAME = "bookkit-graded"
MAX_MESSAGE = 16 * 2**20  # bytes of one message from a kernel


@dataclass(frozen=True)
class Limits:
    """The limits of one run: time per cell, per notebook and to start, memory (MB), and
    in the sandbox the processes (threads count too) and the size of each of its scratch
    folders (MB: the working directory, ``/tmp`` and ``/dev/shm``, in memory).

    Examples
    --------
    >>> Limits(cell_seconds=5).notebook_seconds
    120.0
    """

    cell_seconds: float = 30.0
    notebook_seconds: float = 120.0
    memory_mb: int = 2048
    startup_seconds: float = 60.0
    processes: int = 64
    scratch_mb: int = 128

    def __post_init__(self) -> None:
        for name in ("cell_seconds", "notebook_seconds", "startup_seconds"):
            value = getattr(self, name)
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
                raise ValueError(f"{name} must be a positive number of seconds, got {value!r}")
        if not isinstance(self.memory_mb, int) or self.memory_mb < 0:
            raise ValueError(f"memory_mb must be an integer >= 0 (0: no limit), got "
                             f"{self.memory_mb!r}")
        for name, low in (("processes", 16), ("scratch_mb", 1)):
            value = getattr(self, name)
            if not isinstance(value, int) or value < low:
                raise ValueError(f"{name} must be an integer >= {low}, got {value!r}")


@dataclass
class Execution:
    """What one run gave: the answers read, how it ended, and where the time went.

    ``status`` is ``"completed"``, ``"crashed"`` (a cell raised), ``"timeout"`` (a cell or
    the notebook ran out of time) or ``"died"`` (the kernel ended, e.g. at a limit).

    Examples
    --------
    >>> Execution().status
    'completed'
    """

    answers: dict[str, Any] = field(default_factory=dict)
    status: str = "completed"
    message: str = ""
    kernel_seconds: float = 0.0
    run_seconds: float = 0.0


def scrubbed_env(workdir: str, tmpdir: str | None = None) -> dict[str, str]:
    """The kernel's whole environment: nothing of the grader's but ``PATH`` and the locale."""
    return {
        "PATH": os.pathsep.join([str(Path(sys.executable).parent), "/usr/bin", "/bin"]),
        "HOME": workdir, "TMPDIR": tmpdir or workdir, "LANG": "C.UTF-8",
        "IPYTHONDIR": os.path.join(workdir, ".ipython"),
        "MPLBACKEND": "Agg", "MPLCONFIGDIR": os.path.join(workdir, ".matplotlib"),
        "OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1", "MKL_NUM_THREADS": "1",
        "PYTHONDONTWRITEBYTECODE": "1", "PYDEVD_DISABLE_FILE_VALIDATION": "1",
    }


class _QuietClient(NotebookClient):
    """nbclient keeping, of all a kernel sends, only what the grader reads: the result of
    a cell (at most :data:`bookkit.grading.extract.MAX_TEXT` characters, the last one).
    A submission that floods its output costs the grader no memory; nbclient has no
    option for that, hence the override of its one method that stores outputs."""

    def output(self, outs: list, msg: dict[str, Any], display_id: str | None,
               cell_index: int) -> Any:
        if msg.get("msg_type") != "execute_result":
            return None
        text = msg.get("content", {}).get("data", {}).get("text/plain", "")
        if not isinstance(text, str) or len(text) > MAX_TEXT:
            return None
        outs[:] = [nbformat.v4.new_output("execute_result", data={"text/plain": text})]
        return outs[0]


class _Context(zmq.asyncio.Context):
    """A zmq context whose sockets refuse a message larger than :data:`MAX_MESSAGE` (the
    connection ends, instead of the grader's memory filling up) and drop what is still
    unsent when they close: a graded kernel is killed, nothing need reach it then
    (jupyter_client lingers 100 ms per socket, a fifth of a short notebook's time)."""

    def __init__(self) -> None:
        super().__init__()
        self.setsockopt(zmq.MAXMSGSIZE, MAX_MESSAGE)
        self.setsockopt(zmq.LINGER, 0)

    def destroy(self, linger: int | None = None) -> None:
        super().destroy(linger=0)


class _Manager(AsyncKernelManager):
    """The kernel manager whose own and clients' zmq contexts are :class:`_Context`."""

    @default("context")
    def _context_default(self) -> zmq.asyncio.Context:
        self._created_context = True
        return _Context()

    def client(self, **kwargs: Any) -> Any:
        client = super().client(**{"context": _Context(), **kwargs})
        client._created_context = True  # the client destroys it when its channels stop
        return client


def _kernel_manager(specs: str, limits: Limits, sandboxed: bool) -> AsyncKernelManager:
    cpu = math.ceil(limits.notebook_seconds + limits.startup_seconds) + 10
    server = ForkServer.shared(scrubbed_env(WORKDIR if sandboxed else tempfile.gettempdir()),
                               sandboxed)
    uid = NOBODY if sandboxed and os.geteuid() == 0 else None
    # sandboxed, the kernel's sockets are in a tmpfs of its own (the provisioner gives the
    # path); else in a folder of the server's
    sockets = specs if sandboxed else tempfile.mkdtemp(prefix="", dir=server.private)
    km = forked_manager(_Manager, specs, KERNEL_NAME, limits.memory_mb, cpu, server,
                        "graded (limited)", kernel_id=str(uuid.uuid4()), transport="ipc",
                        ip=os.path.join(sockets, "k"),
                        connection_file=os.path.join(sockets, "kernel.json"))
    km.provisioner.startup_seconds = limits.startup_seconds
    if sandboxed:
        km.provisioner.sandbox = {"sockets": SOCKETS, "workdir": WORKDIR, "uid": uid,
                                  "processes": limits.processes, "hide": server.private,
                                  "scratch_mb": limits.scratch_mb, "keep": readonly_paths()}
    return km


def _read(client: NotebookClient, names: Sequence[str], index: int) -> dict[str, Any] | None:
    cell = nbformat.v4.new_code_cell(read_code(names))
    client.timeout = 10
    try:
        client.execute_cell(cell, index, store_history=False)
    except Exception:  # a kernel the student broke: keep what was read before
        return None
    for out in cell.get("outputs", []):
        if out.get("output_type") == "execute_result":
            return parse_answers(out.get("data", {}).get("text/plain", ""), names)
    return None


def run_submission(nb: dict[str, Any], names: Sequence[str], limits: Limits,
                   skip: Collection[str] = (), sandboxed: bool = True) -> Execution:
    """Execute ``nb`` (a JSON dict) under ``limits``; the answers ``names`` it gave.

    Code cells whose source is in ``skip`` are not run: the grader passes the check cells
    it handed out, which only print a verdict in the kernel (the grader judges in its own
    process), when the student left them unchanged. ``sandboxed=False`` runs the kernel
    without the sandbox of :mod:`bookkit.grading.sandbox` (the instructor's
    ``--no-sandbox``).

    Examples
    --------
    >>> from bookkit.notebooks import code_cell
    >>> nb = {"cells": [code_cell("x = 6.3", "a"), code_cell("1/0", "b")], "metadata": {},
    ...       "nbformat": 4, "nbformat_minor": 5}
    >>> run = run_submission(nb, ["x"], Limits(cell_seconds=20))
    >>> run.answers, run.status, run.message
    ({'x': 6.3}, 'crashed', 'cell 2 raised ZeroDivisionError')
    """
    node = nbformat.reads(json.dumps(nb), as_version=4)  # sources joined into strings
    result = Execution()
    with contextlib.ExitStack() as stack:
        specs = stack.enter_context(tempfile.TemporaryDirectory(prefix="bookkit-spec-"))
        workdir = WORKDIR if sandboxed else stack.enter_context(
            tempfile.TemporaryDirectory(prefix="bookkit-grade-"))
        try:
            km = _kernel_manager(specs, limits, sandboxed)
        except OSError as exc:
            result.status, result.message = "died", f"the kernel did not start ({exc})"
            return result
        if not sandboxed:
            stack.callback(shutil.rmtree, os.path.dirname(km.connection_file), True)
        client = _QuietClient(
            node, km=km, timeout=math.ceil(limits.cell_seconds),
            startup_timeout=math.ceil(limits.startup_seconds), allow_errors=False,
            shutdown_kernel="immediate", interrupt_on_timeout=False, record_timing=False,
            resources={"metadata": {"path": workdir}})
        start = time.perf_counter()
        try:
            # cleanup_kc: shut the kernel down at the end although the manager is ours
            env = scrubbed_env(workdir, "/tmp" if sandboxed else None)
            with client.setup_kernel(env=env, cwd=workdir, cleanup_kc=True):
                began = time.perf_counter()
                result.kernel_seconds = began - start
                _run_cells(client, node, names, limits, result, frozenset(skip))
                if result.status in ("completed", "crashed"):
                    final = _read(client, names, len(node.cells))
                    if final is not None:
                        result.answers = final
                result.run_seconds = time.perf_counter() - began
        except DeadKernelError as exc:
            result.status, result.message = "died", f"the kernel died ({exc})"
        except (RuntimeError, OSError) as exc:  # the kernel did not start
            result.status, result.message = "died", f"the kernel did not start ({exc})"
    return result


def _run_cells(client: NotebookClient, node: Any, names: Sequence[str], limits: Limits,
               result: Execution, skip: frozenset[str]) -> None:
    deadline = time.monotonic() + limits.notebook_seconds
    for index, cell in enumerate(node.cells):
        if cell.cell_type != "code" or not cell.source.strip() or cell.source in skip:
            continue
        remaining = deadline - time.monotonic()
        if remaining <= 0:
            result.status = "timeout"
            result.message = (f"the notebook ran longer than {limits.notebook_seconds:g} s "
                              f"(stopped before cell {index + 1})")
            return
        client.timeout = max(1, math.ceil(min(limits.cell_seconds, remaining)))
        try:
            client.execute_cell(cell, index)
        except CellTimeoutError:
            which = ("the cell limit" if limits.cell_seconds <= remaining
                     else "the notebook's limit")
            result.status = "timeout"
            result.message = f"cell {index + 1} was stopped at {which} ({client.timeout} s)"
            return
        except DeadKernelError:
            result.status = "died"
            result.message = f"the kernel died in cell {index + 1} (a limit was reached)"
            return
        except CellExecutionError as exc:
            result.status = "crashed"
            result.message = f"cell {index + 1} raised {exc.ename}"
            return
        if any(name in cell.source for name in names):
            snapshot = _read(client, names, index)
            if snapshot is not None:
                result.answers = snapshot
