"""Where the time of a CI run goes: its phases, and its test phase by group of test files.

``.ci/run`` times each of its phases (venv, book, student, pdf, test, and grading as a
user beside the pdf) and the whole run into ``_build/ci-phases.tsv`` and has ``make test``
write a JUnit report (``_build/test-report.xml``). This script turns the two into one
table, each phase and each group of tests next to its budget, so that the next addition
shows what it costs:

- ``python benchmarks/ci_phases.py``: the table of the last CI run in this checkout (what
  ``.ci/run`` prints at its end);
- ``python benchmarks/ci_phases.py --run``: ``bash .ci/run`` in a fresh clone of the
  committed repository (its own virtual environment included, as in CI), then its table
  (``make bench`` runs this).

The test groups are measured in worker seconds (``make test`` runs on both cores, so the
test phase takes about half their sum); a test's time includes its setup, so a fixture
shared by a file (a build, a browser visit of every page) counts in its first test.
"""

from __future__ import annotations

import argparse
import os
import pathlib
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET

ROOT = pathlib.Path(__file__).resolve().parents[1]
PHASES_FILE = pathlib.Path("_build") / "ci-phases.tsv"
REPORT_FILE = pathlib.Path("_build") / "test-report.xml"

#: Wall-clock budget of each phase of ``.ci/run`` on the 2-core machine (seconds); the run
#: as a whole: about 6 minutes.
PHASE_BUDGETS = {"venv": 40.0, "book": 75.0, "student": 35.0, "pdf": 45.0, "test": 180.0,
                 "grading as a user": 30.0}
TOTAL_BUDGET = 360.0
#: Phases that ``.ci/run`` runs at the same time as another (shown beside it); the whole
#: run's time is then not the sum of the phases, so ``.ci/run`` records it too ("whole run").
BESIDE = {"grading as a user": "pdf"}
WHOLE = "whole run"

#: Test groups, by the first matching prefix of the test's module path, and their budgets
#: in worker seconds (the test phase has 2 x 180 of them).
GROUPS: list[tuple[str, tuple[str, ...], float]] = [
    ("grading", ("tests/book/test_grading", "tests/book/test_forked_kernel",
                 "tests/book/test_hostile", "tests/book/test_sandbox",
                 "tests/book/test_instructor", "bookkit/grading"), 60.0),
    ("PDF", ("tests/book/test_pdf",), 20.0),
    ("browser", ("tests/book/test_accessibility", "tests/book/test_browser",
                 "tests/book/test_static_explorers", "tests/book/test_live_explorers",
                 "tests/book/test_explorer"), 130.0),
    ("notebooks", ("book/", "tests/book/test_notebooks", "tests/book/test_stored_outputs",
                   "tests/book/test_recorded_checks", "tests/book/test_offline_notebooks",
                   "tests/book/test_code_width"), 50.0),
    ("book tooling", ("tests/book/", "bookkit/"), 50.0),
    ("package", ("tests/", "oscillators/"), 60.0),
]


def group_of(module: str) -> str:
    """The group of a test, from its module path (``tests/book/test_pdf.py``).

    Examples
    --------
    >>> group_of("tests/book/test_pdf.py"), group_of("oscillators/core/simulate.py")
    ('PDF', 'package')
    >>> group_of("book/sections/5-1-conservative-oscillator.ipynb")
    'notebooks'
    """
    for name, prefixes, _ in GROUPS:
        if module.startswith(prefixes):
            return name
    return "package"


def _module(case: ET.Element) -> str:
    """The file of a JUnit test case (pytest writes it as a dotted class name)."""
    classname = case.get("classname", "")
    if ".ipynb" in classname:  # nbval: "book.sections.5-1-....ipynb"
        return classname.split(".ipynb")[0].replace(".", "/") + ".ipynb"
    parts = classname.split(".")
    # drop a test class (capitalised) after the module
    while parts and parts[-1][:1].isupper():
        parts.pop()
    return "/".join(parts) + ".py"


def group_seconds(report: pathlib.Path) -> dict[str, tuple[float, int]]:
    """Worker seconds and number of tests per group, from a JUnit report."""
    totals: dict[str, tuple[float, int]] = {name: (0.0, 0) for name, _, _ in GROUPS}
    for case in ET.parse(report).getroot().iter("testcase"):
        name = group_of(_module(case))
        seconds, count = totals[name]
        totals[name] = (seconds + float(case.get("time", 0.0)), count + 1)
    return totals


def table(phases: dict[str, float], groups: dict[str, tuple[float, int]]) -> str:
    """The phase table and the group table, as Markdown."""
    lines = ["| CI phase | seconds | budget | met |", "| --- | ---: | ---: | --- |"]
    phases = dict(phases)
    total = phases.pop(WHOLE, None)
    if total is None:  # an older record, or a run without overlapping phases
        total = sum(phases.values())
    for name, seconds in phases.items():
        budget = PHASE_BUDGETS.get(name)
        met = "" if budget is None else ("yes" if seconds <= budget else "NO")
        label = f"{name} (beside {BESIDE[name]})" if name in BESIDE else name
        lines.append(f"| {label} | {seconds:.1f} | {'' if budget is None else f'{budget:g}'} "
                     f"| {met} |")
    lines.append(f"| {WHOLE} | {total:.1f} | {TOTAL_BUDGET:g} | "
                 f"{'yes' if total <= TOTAL_BUDGET else 'NO'} |")
    if groups:
        lines += ["", "| test group | tests | worker seconds | budget | met |",
                  "| --- | ---: | ---: | ---: | --- |"]
        budgets = {name: budget for name, _, budget in GROUPS}
        for name, (seconds, count) in groups.items():
            lines.append(f"| {name} | {count} | {seconds:.1f} | {budgets[name]:g} | "
                         f"{'yes' if seconds <= budgets[name] else 'NO'} |")
    return "\n".join(lines)


def read_phases(path: pathlib.Path) -> dict[str, float]:
    phases: dict[str, float] = {}
    for line in path.read_text().splitlines():
        name, seconds = line.split("\t")
        phases[name] = float(seconds)
    return phases


def report(root: pathlib.Path) -> str:
    """The table of the CI run whose records are in ``root``."""
    phases = read_phases(root / PHASES_FILE)
    xml = root / REPORT_FILE
    return table(phases, group_seconds(xml) if xml.exists() else {})


def run_ci() -> str:
    """``bash .ci/run`` in a fresh clone (as CI runs it), and its table."""
    with tempfile.TemporaryDirectory(prefix="bench-ci-") as tmp:
        clone = pathlib.Path(tmp) / "repo"
        subprocess.run(["git", "clone", "-q", str(ROOT), str(clone)], check=True)
        start = time.perf_counter()
        out = subprocess.run(["bash", ".ci/run"], cwd=clone, capture_output=True, text=True,
                             env={**os.environ, "CI": "true"})
        if out.returncode != 0:
            sys.stderr.write(out.stdout[-4000:] + out.stderr[-4000:])
            raise SystemExit(f"failed: .ci/run (exit {out.returncode})")
        elapsed = time.perf_counter() - start
        return report(clone) + f"\n\n(.ci/run took {elapsed:.1f} s from start to end)"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--run", action="store_true",
                        help="run .ci/run in a fresh clone first (make bench)")
    args = parser.parse_args()
    print(run_ci() if args.run else report(pathlib.Path.cwd()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
