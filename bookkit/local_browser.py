"""The one way the tooling and the tests show the built site in a browser, offline.

:func:`served` serves a folder on 127.0.0.1 (the standard library's threading HTTP server
on a free port, quiet); :func:`chromium_path` finds Debian's Chromium, which Playwright
drives (it must not download a browser of its own); :data:`CHROMIUM_ARGS` starts it
without any of the background connections a closed network refuses, and with no host name
but this machine's resolving, so that a page cannot reach another host even where a
network is up; :func:`record_external` lists what a page asked of other hosts. Used by
:mod:`bookkit.pdf` and by the browser tests in ``tests/book``.

The attempts are recorded from Playwright's request events rather than by routing every
request through Playwright (``page.route``), which would turn the browser's cache off and
send each request through the driver and back: a page of the book would fetch its 45
stylesheets, scripts and fonts afresh (about 0.9 s of CPU more for a page loaded by itself;
over the whole audit the difference was within the machine's noise).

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
from typing import Any
from urllib.parse import urlparse

__all__ = ["CHROMIUM_ARGS", "LOCAL_HOSTS", "chromium_path", "is_external", "record_external",
           "served"]

#: The hosts of this machine (``""``: a URL without one, e.g. ``about:blank``).
LOCAL_HOSTS = frozenset({"127.0.0.1", "localhost", "::1", ""})
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                 "--no-first-run", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync",
                 # every other host name fails to resolve: nothing leaves the machine
                 "--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE localhost, EXCLUDE 127.0.0.1"]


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


def is_external(url: str) -> bool:
    """Whether a request for ``url`` would leave the machine (``data:`` and ``blob:`` do not).

    Examples
    --------
    >>> is_external("http://127.0.0.1:8000/a.css"), is_external("https://cdn.example/m.js")
    (False, True)
    """
    return not url.startswith(("data:", "blob:")) and \
        (urlparse(url).hostname or "") not in LOCAL_HOSTS


def record_external(page: Any) -> list[str]:
    """The URLs of every request the Playwright ``page`` makes to another host, in a list
    that grows while the page runs (with :data:`CHROMIUM_ARGS`, none of them is answered)."""
    external: list[str] = []
    page.on("request", lambda request: is_external(request.url) and external.append(request.url))
    return external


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
