"""Hypothesis profiles: deterministic under CI, exploring at random elsewhere; and the
slowest test modules run first.

Under CI (the environment variable ``CI`` set, as ``.ci/run`` does) every property test
runs the same derandomized examples on every run, without an example database, so a green
CI run is reproducible. Locally the default profile draws new examples each run; pass
``--hypothesis-seed=N`` to replay one. The tests set only ``max_examples`` and ``deadline``
themselves, so the profile decides randomness.

``make test`` runs ``pytest -n 2 --dist loadfile --no-loadscope-reorder``: each module on
one worker, handed out in collection order as a worker frees up. The slowest modules
(``SLOWEST_FIRST``) are moved to the front of that order, so that they start at once and
the short modules fill in behind them, and the two workers end together. (xdist's own
reordering, by number of tests per module, would start the browser audits, which have few
tests, last.)
"""

from __future__ import annotations

import os

import pytest
from hypothesis import settings

settings.register_profile("ci", derandomize=True, database=None, print_blob=True)
settings.register_profile("explore", print_blob=True)
settings.load_profile("ci" if os.environ.get("CI") else "explore")

#: The slowest modules, slowest first (worker seconds under ``.ci/run``, from its JUnit
#: report, ``benchmarks/ci_phases.py``): the audits of the two halves of the full edition
#: and of the student edition, then the modules of 10 to 35 s.
SLOWEST_FIRST = [
    "tests/book/test_accessibility.py",
    "tests/book/test_accessibility_exercises.py",
    "tests/book/test_accessibility_student.py",
    "tests/book/test_offline_notebooks.py",
    "tests/book/test_grading_sandbox.py",
    "tests/book/test_grading.py",
    "tests/book/test_execute.py",
    "tests/book/test_recorded_checks.py",
    "tests/book/test_forked_kernel.py",
    "tests/book/test_check_cells.py",
]


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    """Move the tests of ``SLOWEST_FIRST`` to the front, in its order (otherwise stable)."""
    rank = {module: k for k, module in enumerate(SLOWEST_FIRST)}
    items.sort(key=lambda item: rank.get(item.nodeid.split("::")[0], len(rank)))
