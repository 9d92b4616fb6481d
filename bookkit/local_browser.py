"""The one way the tooling and the tests show the built site in a browser, offline.

:func:`served` serves a folder on 127.0.0.1 (the standard library's threading HTTP server
on a free port, quiet); :func:`chromium_path` finds Debian's Chromium, which Playwright
drives (it must not download a browser of its own); :data:`CHROMIUM_ARGS` starts it
without any of the background connections a closed network refuses. Used by
:mod:`bookkit.pdf` and by the browser tests in ``tests/book``.

Examples
--------
>>> import tempfile, pathlib, urllib.request
>>> folder = pathlib.Path(tempfile.mkdtemp())
>>> _ = (folder / "a.txt").write_text("hello")
>>> with served(folder) as url:
...     urllib.request.urlopen(url + "/a.txt").read()
b'hello'
"""

from __future__ import annotations

import functools
import http.server
import os
import pathlib
import shutil
import threading
from collections.abc import Iterator
from contextlib import contextmanager

__all__ = ["CHROMIUM_ARGS", "chromium_path", "served"]

CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                 "--no-first-run", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync"]


class _Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args: object) -> None:  # keep the output clean
        pass


@contextmanager
def served(folder: str | pathlib.Path) -> Iterator[str]:
    """Serve ``folder`` on 127.0.0.1 (a free port) until the block ends; yields its URL."""
    handler = functools.partial(_Quiet, directory=str(folder))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{server.server_address[1]}"
    finally:
        server.shutdown()
        server.server_close()


def chromium_path() -> str:
    """The Chromium to drive: ``$CHROMIUM`` or Debian's ``chromium``.

    Raises
    ------
    FileNotFoundError
        If there is none (``apt-get install chromium``).
    """
    for candidate in (os.environ.get("CHROMIUM"), shutil.which("chromium"),
                      shutil.which("chromium-browser")):
        if candidate and pathlib.Path(candidate).exists():
            return candidate
    raise FileNotFoundError("no Chromium found: apt-get install chromium, or set CHROMIUM")
