"""Graded kernels forked from a server that has the libraries imported (jupyter_client side).

:class:`ForkedProvisioner` is a jupyter_client kernel provisioner, the library's extension
point for how a kernel process is started. It starts a kernel as
:class:`~jupyter_client.provisioning.LocalProvisioner` would, with the same command line
(that of :mod:`bookkit.grading.limited_kernel`), environment, working directory and
connection file, except that the process comes from this worker's fork server
(``limited_kernel.py --serve``): a new process whose libraries are already imported. It is
managed through a pidfd (:class:`ForkedProcess`), since it is the server's child, not
ours. Without the sandbox, when the server cannot be started or does not answer, the
provisioner falls back to LocalProvisioner's own launch, so grading never depends on it;
a sandboxed kernel is never launched that way.

One server per grading process and mode (sandboxed or not: a pool worker, or a dask
worker's process, whose threads share it under a lock), started on first use and ended
with that process.
"""

from __future__ import annotations

import atexit
import json
import multiprocessing.util
import os
import select
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path
from typing import Any, ClassVar

from jupyter_client.connect import KernelConnectionInfo
from jupyter_client.kernelspec import KernelSpecManager
from jupyter_client.provisioning import LocalProvisioner

from bookkit.grading.sandbox import WORKDIR, server_command

__all__ = ["PRELOAD", "ForkServer", "ForkedProcess", "ForkedProvisioner", "forked_manager"]

#: the kernel spec's command line (the plain launch, and what the provisioner reads back)
LAUNCHER = Path(__file__).with_name("limited_kernel.py")
SERVER = LAUNCHER  # the same file, run with --serve: the fork server
PRELOAD = ("numpy", "scipy.integrate", "scipy.optimize", "sympy", "matplotlib.pyplot",
           "IPython.display", "oscillators", "bookkit")


class ForkedProcess:
    """The part of :class:`subprocess.Popen` a provisioner uses, for a process that is not
    our child: it is watched and signalled through a pidfd (Linux), so a reused process id
    is never mistaken for it. Its exit status is not ours to read: it is -1 once it ended.

    Examples
    --------
    >>> child = subprocess.Popen([sys.executable, "-c", "pass"])
    >>> handle = ForkedProcess(child.pid)
    >>> _ = child.wait(); handle.wait(timeout=5)
    -1
    """

    stdin = stdout = stderr = None

    def __init__(self, pid: int) -> None:
        self.pid = pid
        self.returncode: int | None = None
        try:
            self._fd: int | None = os.pidfd_open(pid)
        except ProcessLookupError:  # already gone
            self._fd, self.returncode = None, -1

    def _ended(self, timeout: float) -> bool:
        if self._fd is not None and select.select([self._fd], [], [], timeout)[0]:
            os.close(self._fd)
            self._fd, self.returncode = None, -1
        return self.returncode is not None

    def poll(self) -> int | None:
        return self.returncode if self._ended(0) else None

    def wait(self, timeout: float | None = None) -> int:
        deadline = None if timeout is None else time.monotonic() + timeout
        while not self._ended(0.1):
            if deadline is not None and time.monotonic() > deadline:
                raise subprocess.TimeoutExpired(str(self.pid), timeout or 0)
        return -1

    def send_signal(self, signum: int) -> None:
        if self._fd is not None:
            try:
                signal.pidfd_send_signal(self._fd, signum)
            except ProcessLookupError:
                pass

    def kill(self) -> None:
        self.send_signal(signal.SIGKILL)

    def terminate(self) -> None:
        self.send_signal(signal.SIGTERM)


class ForkServer:
    """This process's fork server: :meth:`fork` asks it for a kernel process.

    ``env`` is the server's whole environment (the grader passes a scrubbed one). With
    ``sandboxed`` the server runs in the sandbox of :mod:`bookkit.grading.sandbox` and
    every kernel it forks confines itself further. Either way the server has a private
    folder of the grader's (:attr:`private`): the kernels' socket folders, its log and its
    matplotlib cache; it is removed when the server ends.
    """

    _lock = threading.Lock()
    _current: ClassVar[dict[tuple[bool, tuple[str, ...]], ForkServer]] = {}  # by mode, modules

    def __init__(self, env: dict[str, str], modules: tuple[str, ...] = PRELOAD,
                 sandboxed: bool = False) -> None:
        self.owner = os.getpid()  # a pool worker forked from this process starts its own
        self.sandboxed = sandboxed
        self.private = tempfile.mkdtemp(prefix="bookkit-kernels-")
        own = os.path.join(self.private, ".server")
        os.mkdir(own)
        env = {**env, "MPLCONFIGDIR": own}
        _copy_font_cache(own)
        argv = [sys.executable, str(SERVER), "--serve", *modules]
        if sandboxed:
            argv, env["HOME"] = server_command(argv, self.private), WORKDIR
        with open(os.path.join(own, "server.log"), "wb") as log:
            self.process = subprocess.Popen(
                argv, stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=log, env=env,
                cwd=None if sandboxed else env.get("HOME"), text=True)
        atexit.register(self.close)
        multiprocessing.util.Finalize(self, self.close, exitpriority=10)  # a pool worker's end

    @classmethod
    def shared(cls, env: dict[str, str], sandboxed: bool = False,
               modules: tuple[str, ...] = PRELOAD) -> ForkServer:
        """The server of this process (one sandboxed, one not, for each set of
        ``modules``), started with ``env`` on first use."""
        key = (sandboxed, tuple(modules))
        with cls._lock:
            server = cls._current.get(key)
            if server is None or server.owner != os.getpid() or server.process.poll() is not None:
                if server is not None:
                    server.close()
                server = cls._current[key] = cls(env, modules=key[1], sandboxed=sandboxed)
            return server

    def fork(self, request: dict[str, Any], timeout: float) -> int:
        """The process id of a new kernel for ``request``; OSError if the server fails."""
        with self._lock:
            assert self.process.stdin is not None and self.process.stdout is not None
            try:
                self.process.stdin.write(json.dumps(request) + "\n")
                self.process.stdin.flush()
            except (BrokenPipeError, ValueError) as exc:
                raise OSError("the fork server ended") from exc
            if not select.select([self.process.stdout], [], [], timeout)[0]:
                self.close()
                raise OSError(f"the fork server did not answer within {timeout:g} s")
            line = self.process.stdout.readline()
        if not line:
            raise OSError("the fork server ended")
        return int(json.loads(line)["pid"])

    def close(self) -> None:
        if self.owner != os.getpid():
            return
        if self.process.poll() is None:
            if self.process.stdin:
                self.process.stdin.close()
            try:
                self.process.wait(timeout=5)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()
        shutil.rmtree(self.private, ignore_errors=True)


def _copy_font_cache(folder: str) -> None:
    """The grader's matplotlib font list, so that the server does not rebuild it."""
    try:
        import matplotlib

        for found in Path(matplotlib.get_cachedir()).glob("fontlist-*.json"):
            shutil.copyfile(found, os.path.join(folder, found.name))
    except (ImportError, OSError):
        pass


def _child_of(pid: int, timeout: float) -> int:
    """The process id of the (one) child of ``pid``: a kernel of the sandbox, forked by its
    confining parent ``pid``. (Linux lists children in ``/proc`` only with an option that
    not every kernel has, hence the scan of every process's parent.)"""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        for entry in os.scandir("/proc"):
            if entry.name.isdigit():
                try:
                    with open(f"/proc/{entry.name}/stat", "rb") as handle:
                        stat = handle.read()
                except OSError:
                    continue
                if int(stat.rsplit(b")", 1)[1].split()[1]) == pid:
                    return int(entry.name)
        if not os.path.exists(f"/proc/{pid}"):
            break
        time.sleep(0.01)
    raise OSError(f"the sandboxed kernel of process {pid} did not start")


def _await_sockets(ip: str, info: KernelConnectionInfo, pid: int, timeout: float) -> None:
    """Wait until the kernel has bound all its sockets, so that the grader's first
    connection finds them (instead of retrying after zmq's reconnection interval)."""
    names = [f"{ip}-{info[f'{c}_port']}" for c in ("shell", "iopub", "stdin", "hb", "control")]
    deadline = time.monotonic() + timeout
    while not all(os.path.exists(n) for n in names):
        if time.monotonic() > deadline or not os.path.exists(f"/proc/{pid}"):
            raise OSError(f"the sandboxed kernel of process {pid} did not open its sockets")
        time.sleep(0.01)


class ForkedProvisioner(LocalProvisioner):
    """LocalProvisioner whose kernel process is forked by :class:`ForkServer`.

    ``server`` (None launches as LocalProvisioner does), ``sandbox`` (the kernel's own
    sandbox, :func:`bookkit.grading.confine.confine`'s arguments, or None) and
    ``startup_seconds`` (how long to wait for the server's first answer, which includes its
    imports) are set by the grader. A sandboxed kernel that the server cannot fork is an
    error, never a plain launch.
    """

    server: ForkServer | None = None
    sandbox: dict[str, Any] | None = None
    startup_seconds: float = 60.0

    async def launch_kernel(self, cmd: list[str], **kwargs: Any) -> KernelConnectionInfo:
        """Fork the kernel of ``cmd`` (``python limited_kernel.py MB CPU -f FILE``)."""
        # a kernel launched plainly writes to nothing the grader shows either
        kwargs.update(stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        if self.server is None:
            return await super().launch_kernel(cmd, **kwargs)
        connection_file = cmd[cmd.index("-f") + 1]
        request = {"cwd": str(kwargs.get("cwd") or os.getcwd()), "env": dict(kwargs["env"]),
                   "memory_mb": cmd[2], "cpu_seconds": cmd[3],
                   "connection_file": connection_file, "sandbox": None}
        if self.sandbox:  # the kernel's sockets: in its own tmpfs, ip as the kernel sees it
            info = {k: v.decode() if isinstance(v, bytes) else v
                    for k, v in self.connection_info.items()}
            inside = os.path.join(self.sandbox["sockets"], "k")
            request["sandbox"] = {**self.sandbox, "connection": {**info, "ip": inside}}
        try:
            pid = self.server.fork(request, self.startup_seconds)
            if self.sandbox:  # and as the grader reaches them: through the kernel's root
                kernel = _child_of(pid, self.startup_seconds)
                ip = f"/proc/{kernel}/root{self.sandbox['sockets']}/k"
                _await_sockets(ip, self.connection_info, pid, self.startup_seconds)
                self.connection_info = {**self.connection_info, "ip": ip}
        except (OSError, ValueError, KeyError, IndexError):
            if self.sandbox:
                raise
            return await super().launch_kernel(cmd, **kwargs)
        self.process = ForkedProcess(pid)  # type: ignore[assignment]
        self.pid = self.pgid = pid
        self.cwd = request["cwd"]
        return self.connection_info


def forked_manager(manager: type, specs: str | Path, name: str, memory_mb: int,
                   cpu_seconds: int, server: ForkServer | None, display_name: str,
                   **kwargs: Any) -> Any:
    """A kernel manager of class ``manager`` (``AsyncKernelManager`` or a subclass) whose
    kernel :class:`ForkedProvisioner` forks from ``server`` (None: a plain launch).

    Its kernel spec ``name`` is written into the folder ``specs``: the command line of
    ``limited_kernel.py`` with its limits (0: none), which the provisioner reads back.
    ``kwargs`` go to the manager (its transport, say).
    """
    folder = Path(specs) / name
    if not folder.is_dir():
        folder.mkdir(parents=True)
        argv = [sys.executable, str(LAUNCHER), str(memory_mb), str(cpu_seconds),
                "-f", "{connection_file}"]
        (folder / "kernel.json").write_text(json.dumps(
            {"argv": argv, "display_name": display_name, "language": "python"}))
    km = manager(kernel_name=name, kernel_spec_manager=KernelSpecManager(kernel_dirs=[str(specs)]),
                 **kwargs)
    km.provisioner = ForkedProvisioner(kernel_id=km.kernel_id, kernel_spec=km.kernel_spec,
                                       parent=km)
    km.provisioner.server = server
    return km
