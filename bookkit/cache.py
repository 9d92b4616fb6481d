"""When the notebook cache is still valid: it is emptied once the package source changed.

The jupyter-cache of executed notebooks is keyed on the notebooks' code, but their outputs
also depend on :mod:`oscillators` and :mod:`bookkit`. A stamp file in the cache records
the :func:`bookkit.package_hash.package_hash` it was filled with; :func:`fresh_cache`
empties the cache when the stamp is missing or differs. Both the parallel pre-execution
(:mod:`bookkit.execute`) and the Sphinx extension (:mod:`bookkit.sphinxext`) call it, so no
output of older code survives whichever of them runs first.

Examples
--------
>>> import tempfile, pathlib
>>> d = pathlib.Path(tempfile.mkdtemp()) / "cache"
>>> fresh_cache(d), fresh_cache(d)
(True, False)
"""

from __future__ import annotations

import pathlib
import shutil

from bookkit.package_hash import package_hash

__all__ = ["STAMP", "fresh_cache"]

#: The file in the cache that holds the package hash the cache was filled with.
STAMP = "oscillators-package.sha256"


def fresh_cache(cache: str | pathlib.Path) -> bool:
    """Empty ``cache`` unless it was filled by the current package source.

    Parameters
    ----------
    cache : path
        The jupyter-cache folder (created if missing).

    Returns
    -------
    bool
        True if the cache was emptied (or created), False if it was kept.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> d = pathlib.Path(tempfile.mkdtemp()) / "cache"
    >>> fresh_cache(d)
    True
    >>> _ = (d / "old-output").write_text("computed by this package")
    >>> fresh_cache(d), (d / "old-output").exists()
    (False, True)
    >>> _ = (d / STAMP).write_text("0" * 64)  # as if filled by other package code
    >>> fresh_cache(d), (d / "old-output").exists()
    (True, False)
    """
    cache = pathlib.Path(cache)
    stamp = cache / STAMP
    current = package_hash()
    if stamp.exists() and stamp.read_text().strip() == current:
        return False
    shutil.rmtree(cache, ignore_errors=True)
    cache.mkdir(parents=True)
    stamp.write_text(current + "\n")
    return True
