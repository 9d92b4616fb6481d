"""Shared fixtures: the built editions served on localhost (see builtsite.py)."""

from __future__ import annotations

from collections.abc import Iterator

import pytest
from builtsite import require_site, require_student_site

from bookkit.local_browser import served


@pytest.fixture(scope="session")
def site_url() -> Iterator[str]:
    """Serve the built site on 127.0.0.1 (a free port) for the session."""
    with served(require_site()) as url:
        yield url


@pytest.fixture(scope="session")
def student_site_url() -> Iterator[str]:
    """Serve the built student edition (``make student``) on 127.0.0.1 for the session."""
    with served(require_student_site()) as url:
        yield url
