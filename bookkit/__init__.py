"""bookkit: the machinery that turns the notebooks into the book, kept apart from the science.

Nothing in :mod:`oscillators` imports this package. It holds:

- :mod:`bookkit.checktable`: the page check table (:class:`CheckTable`), the last cell of
  every chapter;
- :mod:`bookkit.execute`: executes the notebooks into the build's cache, emptied when the
  package changes (:mod:`bookkit.package_hash`);
- :mod:`bookkit.sphinxext`: the Sphinx extension that writes the coverage page;
- :mod:`bookkit.notebooks`: the stored form of a notebook (no outputs but the checked ones);
- :mod:`bookkit.student`: the student edition (solutions removed, answer cells added).

Examples
--------
>>> from bookkit import CheckTable
>>> t = CheckTable("demo")
>>> t.number("period of Exercise 5.3", "6.312", 6.31204)
>>> t.ok
True
"""

from bookkit.checktable import CheckEntry, CheckFailure, CheckTable, printed_tolerance

__all__ = ["CheckEntry", "CheckFailure", "CheckTable", "printed_tolerance"]
