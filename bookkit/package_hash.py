"""The hash that decides whether executed notebooks are still valid.

A chapter's outputs depend on the science package and on the check table, so the hash
covers the source of both :mod:`oscillators` and :mod:`bookkit`, every subpackage included.
When it changes, :func:`bookkit.cache.fresh_cache` empties the notebook cache and the
Sphinx extension (:mod:`bookkit.sphinxext`) marks every chapter outdated, so no old number
survives a code change.
"""

from __future__ import annotations

import hashlib
import pathlib

import bookkit
import oscillators

__all__ = ["package_hash"]


def package_hash() -> str:
    """A hash of the source of :mod:`oscillators` and :mod:`bookkit`.

    Examples
    --------
    >>> h = package_hash()
    >>> len(h), h == package_hash()
    (64, True)
    """
    digest = hashlib.sha256()
    for package in (oscillators, bookkit):
        root = pathlib.Path(package.__file__).resolve().parent
        for path in sorted(root.rglob("*.py")):
            name = f"{package.__name__}/{path.relative_to(root).as_posix()}"
            digest.update(name.encode() + b"\0" + path.read_bytes())
    return digest.hexdigest()
