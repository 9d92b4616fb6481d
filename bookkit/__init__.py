"""bookkit: the machinery that turns the notebooks into the book, kept apart from the science.

Nothing in :mod:`oscillators` imports this package. It holds:

- :mod:`bookkit.checktable`: the page check table (:class:`CheckTable`), the last cell of
  every chapter;
- :mod:`bookkit.notebooks`: notebooks as JSON dicts, and their stored form (no outputs but
  the checked ones);
- :mod:`bookkit.package_hash`: the hash of the package source that executed outputs
  depend on, and :mod:`bookkit.cache`, which empties the notebook cache when it changes;
- :mod:`bookkit.execute`: executes the notebooks, two at a time, into the build's cache;
- :mod:`bookkit.sphinxext`: the Sphinx extension (the coverage page, re-execution when the
  package changed);
- the student edition: :mod:`bookkit.solutions` finds and removes the solutions,
  :mod:`bookkit.answers` writes the answer cells, :mod:`bookkit.student` builds the edition
  (``python -m bookkit.student``);
- :mod:`bookkit.figure_format`: figures at twice the resolution in a running kernel
  (importing this package turns it on, since every chapter's first cell imports it);
- the pieces the Sphinx extension registers: :mod:`bookkit.numbering` (textbook numbers
  for figures and exercises), :mod:`bookkit.gallery` (the coverage page's thumbnails),
  :mod:`bookkit.aria` (roles an accessibility audit accepts);
- what a reader takes away: :mod:`bookkit.setup_cell`, the generated first cell of every
  notebook that installs the package where it is missing; :mod:`bookkit.wheel`, the
  package's wheel shipped with the site; :mod:`bookkit.launch_buttons`, no Colab button
  without a repository; :mod:`bookkit.pdf`, the book as one PDF (``make pdf``).

Examples
--------
>>> from bookkit import CheckTable
>>> t = CheckTable("demo")
>>> t.number("period of Exercise 5.3", "6.312", 6.31204, ref="Exercise 5.3")
>>> t.ok
True
"""

from bookkit.check_entry import SOURCES, CheckEntry
from bookkit.checktable import CheckFailure, CheckTable
from bookkit.figure_format import use_high_dpi
from bookkit.textbook_values import printed_tolerance

use_high_dpi()  # every chapter imports bookkit first: its figures are drawn for high DPI

__all__ = ["SOURCES", "CheckEntry", "CheckFailure", "CheckTable", "printed_tolerance"]
