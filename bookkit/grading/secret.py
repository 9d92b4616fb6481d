"""The course secret: from a file or an environment variable, never from the command line.

The secret keys every HMAC of the grading tools (the variants' seeds and the notebooks'
signatures). It is read here, kept in the instructor's processes, and never written into a
student's notebook nor passed to a kernel that runs student code
(:mod:`bookkit.grading.kernel` starts kernels with a scrubbed environment).
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from pathlib import Path

__all__ = ["SECRET_ENV", "load_secret"]

#: The environment variable that may hold the secret (a file given explicitly wins).
SECRET_ENV = "BOOKKIT_COURSE_SECRET"
MIN_BYTES = 16


def load_secret(path: str | Path | None = None,
                environ: Mapping[str, str] | None = None) -> bytes:
    """The course secret, from ``path`` or else from ``$BOOKKIT_COURSE_SECRET``.

    Surrounding white space is dropped (a trailing newline of a file does not count).

    Raises
    ------
    ValueError
        If neither gives a secret, the file does not exist, or the secret is shorter than
        16 bytes (make one with ``python -c "import secrets; print(secrets.token_hex(32))"``).

    Examples
    --------
    >>> load_secret(environ={SECRET_ENV: "correct horse battery staple"})
    b'correct horse battery staple'
    >>> load_secret(environ={})  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: no course secret: ...
    """
    environ = os.environ if environ is None else environ
    if path is not None:
        p = Path(path)
        if not p.is_file():
            raise ValueError(f"secret file {p} does not exist")
        secret = p.read_bytes().strip()
        where = f"secret file {p}"
    elif environ.get(SECRET_ENV):
        secret = environ[SECRET_ENV].strip().encode("utf-8")
        where = f"${SECRET_ENV}"
    else:
        raise ValueError(f"no course secret: give a file (SECRET=path, --secret-file) or set "
                         f"${SECRET_ENV}; refusing to make or grade variants without one")
    if len(secret) < MIN_BYTES:
        raise ValueError(f"the course secret ({where}) must have at least {MIN_BYTES} bytes, "
                         f"got {len(secret)}")
    return secret
