"""Shared fixtures: the built editions served on localhost (see builtsite.py)."""

from __future__ import annotations

import contextlib
import functools
import http.server
import pathlib
import threading
from collections.abc import Iterator

import pytest
from builtsite import require_site, require_student_site


class _Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args: object) -> None:  # keep test output clean
        pass


@contextlib.contextmanager
def _serve(root: pathlib.Path) -> Iterator[str]:
    """Serve ``root`` on 127.0.0.1 (a free port) until the block ends."""
    handler = functools.partial(_Quiet, directory=str(root))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{server.server_address[1]}"
    finally:
        server.shutdown()
        server.server_close()


@pytest.fixture(scope="session")
def site_url() -> Iterator[str]:
    """Serve the built site on 127.0.0.1 (a free port) for the session."""
    with _serve(require_site()) as url:
        yield url


@pytest.fixture(scope="session")
def student_site_url() -> Iterator[str]:
    """Serve the built student edition (``make student``) on 127.0.0.1 for the session."""
    with _serve(require_student_site()) as url:
        yield url
