"""Start an IPython kernel under resource limits: the grader's kernel-launch wrapper.

``python limited_kernel.py MEMORY_MB CPU_SECONDS -f CONNECTION_FILE`` sets, in the kernel's
own process and before any student code runs, the limits of :func:`resource.setrlimit`:
address space (``RLIMIT_AS``, so a huge allocation is a ``MemoryError``), CPU time
(``RLIMIT_CPU``, a backstop that ends the kernel even if the grader is gone) and the size of
a file it may write (``RLIMIT_FSIZE``, 64 MB); then it runs ipykernel's own launcher.
jupyter_client starts kernels from a kernel spec's command line, so a wrapper in that
command line is its documented way to run code in the kernel process first (a
``preexec_fn`` would also work but is unsafe in a threaded grader, e.g. a dask worker).
:mod:`bookkit.grading.kernel` runs this file by its path, so that starting a kernel does
not import the grading package.
"""

from __future__ import annotations

import resource
import sys

__all__: list[str] = []

FILE_LIMIT = 64 * 2**20


def apply_limits(memory_mb: int, cpu_seconds: int) -> None:
    """Set the limits of this process (0 leaves one unchanged)."""
    if memory_mb > 0:
        resource.setrlimit(resource.RLIMIT_AS, (memory_mb * 2**20, memory_mb * 2**20))
    if cpu_seconds > 0:
        resource.setrlimit(resource.RLIMIT_CPU, (cpu_seconds, cpu_seconds + 5))
    resource.setrlimit(resource.RLIMIT_FSIZE, (FILE_LIMIT, FILE_LIMIT))


def main(argv: list[str]) -> None:
    """Apply the limits named by ``argv[1:3]``, then start the kernel with ``argv[3:]``."""
    apply_limits(int(argv[1]), int(argv[2]))
    sys.argv = ["ipykernel_launcher", *argv[3:]]
    from ipykernel import kernelapp

    kernelapp.launch_new_instance()


if __name__ == "__main__":  # pragma: no cover
    main(sys.argv)
