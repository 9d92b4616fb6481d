"""Build and test speed of the book, measured in one run on a fresh clone.

Measures, in a clone of the committed repository (with a virtual environment of its own,
made by ``make venv`` before any timing, so that installing packages is not part of one; not
this checkout's .venv, whose editable install points at this checkout's sources, which the
grading sandbox of the clone's tests does not show its kernels):

1. a clean build with every notebook executed (``make book``),
2. a rebuild with nothing changed,
3. a rebuild after one notebook's code changed (a comment added to a cell: re-executed),
4. ``make test`` (without ``CI``: the tests that need the student edition or the PDF skip),
5. the five slowest notebooks, each executed by itself, next to their times in the clean
   build (from the jupyter-cache records; two notebooks run at a time there),
6. the weight of the clean build's pages (the three heaviest, by what each page adds: its
   HTML with its images and players; and with the theme's shared files) and of the whole
   site, against the budgets of :mod:`bookkit.page_weight`,

then runs the package benchmarks (stacked ensemble vs loop, stiff limit cycle vs plain Radau,
Lindstedt order 8, the live explorers' redraw time in headless Chromium, grading) and prints
their result lines, and last runs ``bash .ci/run`` in a fresh clone of its own
(:mod:`ci_phases`): every phase of CI and every group of tests against its budget.
``--record`` writes the table, with the date, into benchmarks/README.md.

Usage: ``python benchmarks/bench_build.py [--record] [--skip-test] [--skip-ci]`` (``make
bench`` runs it).
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile
import time

import ci_phases

from bookkit.page_weight import MB, PAGE_BUDGET, SITE_BUDGET, page_weights, site_bytes
from bookkit.setup_cell import is_setup_cell

ROOT = pathlib.Path(__file__).resolve().parents[1]
GOALS = {"clean build": 75.0, "rebuild, nothing changed": 15.0,
         "rebuild, one notebook changed": 25.0, "make test": 150.0}
PER_NOTEBOOK = 10.0
TOUCHED = "book/sections/5-1-conservative-oscillator.ipynb"


def run(cmd: list[str], cwd: pathlib.Path) -> tuple[float, str]:
    start = time.perf_counter()
    out = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True,
                         env={**os.environ, "CI": ""})
    elapsed = time.perf_counter() - start
    if out.returncode != 0:
        sys.stderr.write(out.stdout[-4000:] + out.stderr[-4000:])
        raise SystemExit(f"failed: {' '.join(cmd)} (exit {out.returncode})")
    return elapsed, out.stdout + out.stderr


def make(target: str, cwd: pathlib.Path) -> tuple[float, str]:
    # -o: treat the venv stamp as up to date, so that no install runs inside a timing
    return run(["make", "-o", ".venv/.installed", target], cwd)


def slowest(cache: pathlib.Path, n: int = 5) -> list[tuple[str, float]]:
    """The slowest notebooks, from the execution times the jupyter-cache recorded."""
    from jupyter_cache import get_cache

    times = []
    for record in get_cache(str(cache)).list_cache_records():
        seconds = (record.data or {}).get("execution_seconds")
        if seconds is not None:
            times.append((pathlib.Path(record.uri).name, float(seconds)))
    return sorted(times, key=lambda p: -p[1])[:n]


def alone(root: pathlib.Path, n: int = 5) -> list[tuple[str, float]]:
    """Each notebook executed by itself (kernel start included), the slowest first."""
    from bookkit.execute import toc_notebooks
    from bookkit.notebooks import execute

    times = []
    for path in toc_notebooks(root):
        start = time.perf_counter()
        execute(path)
        times.append((path.name, time.perf_counter() - start))
    return sorted(times, key=lambda p: -p[1])[:n]


def edit_code(path: pathlib.Path) -> None:
    """Add a comment to the first code cell after the generated setup cell (which must stay
    as generated, or the hygiene tests of ``make test`` fail): the notebook must be executed
    again."""
    nb = json.loads(path.read_text())
    cell = next(c for c in nb["cells"] if c["cell_type"] == "code" and not is_setup_cell(c))
    src = cell["source"]
    cell["source"] = ("".join(src) if isinstance(src, list) else src) + "\n# edited by bench"
    path.write_text(json.dumps(nb, indent=1) + "\n")


def weight_lines(site: pathlib.Path, n: int = 3) -> list[str]:
    """The heaviest pages and the whole site, in MB, against their budgets."""
    heaviest = page_weights(site)
    size = site_bytes(site)
    lines = [f"Page weight (budget: each page adds <= {PAGE_BUDGET / MB:g} MB, its HTML with "
             f"its images and players; the whole site <= {SITE_BUDGET / MB:g} MB):", "",
             "| page | adds (MB) | with the theme's shared files (MB) | within budget |",
             "| --- | ---: | ---: | --- |"]
    for w in heaviest[:n]:
        lines.append(f"| {w.page} | {w.own / MB:.2f} | {w.total / MB:.2f} | "
                     f"{'yes' if w.own <= PAGE_BUDGET else 'NO'} |")
    lines.append(f"| whole site ({len(heaviest)} pages) | {size / MB:.1f} | | "
                 f"{'yes' if size <= SITE_BUDGET else 'NO'} |")
    return lines


def package_benchmarks() -> list[str]:
    lines = []
    patterns = {"bench_ensemble.py": r"speed ratio.*",
                "bench_limit_cycle.py": r"at 1e-9 relative accuracy.*",
                "bench_lindstedt.py": r"order  8:.*|highest order.*",
                "bench_grading.py": r"\d+ submissions graded.*|per submission.*|CPU time.*",
                "bench_explorers.py": r"slowest explorer.*"}
    for script, pattern in patterns.items():
        _, out = run([sys.executable, str(ROOT / "benchmarks" / script)], ROOT)
        for line in out.splitlines():
            if re.match(pattern, line.strip()):
                lines.append(f"{script}: {line.strip()}")
    return lines


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--record", action="store_true", help="write benchmarks/README.md")
    parser.add_argument("--skip-test", action="store_true", help="do not time make test")
    parser.add_argument("--skip-ci", action="store_true",
                        help="do not run .ci/run in a fresh clone for its phase table")
    args = parser.parse_args()
    rows: list[tuple[str, float, float | None]] = []
    with tempfile.TemporaryDirectory(prefix="bench-book-") as tmp:
        clone = pathlib.Path(tmp) / "repo"
        subprocess.run(["git", "clone", "-q", str(ROOT), str(clone)], check=True)
        run(["make", "venv"], clone)  # not timed
        t, _ = make("book", clone)
        rows.append(("clean build", t, GOALS["clean build"]))
        notebooks = slowest(clone / "_build" / ".jupyter_cache", n=100)
        weights = weight_lines(clone / "_build" / "html")
        t, _ = make("book", clone)
        rows.append(("rebuild, nothing changed", t, GOALS["rebuild, nothing changed"]))
        edit_code(clone / TOUCHED)
        t, _ = make("book", clone)
        rows.append(("rebuild, one notebook changed", t, GOALS["rebuild, one notebook changed"]))
        if not args.skip_test:
            t, _ = make("test", clone)
            rows.append(("make test", t, GOALS["make test"]))
        by_itself = alone(clone)
        shutil.rmtree(clone / "_build", ignore_errors=True)
    extra = package_benchmarks()
    ci = None if args.skip_ci else ci_phases.run_ci()

    width = max(len(r[0]) for r in rows)
    lines = [f"| {'measurement':<{width}} | seconds | goal | met |",
             f"| {'-' * width} | ------: | ---: | --- |"]
    for name, t, goal in rows:
        met = "yes" if goal is None or t <= goal else "NO"
        lines.append(f"| {name:<{width}} | {t:7.1f} | {goal:4.0f} | {met} |")
    lines.append("")
    lines.append(f"Five slowest notebooks (goal: each <= {PER_NOTEBOOK:g} s to execute), executed "
                 "by itself, and in the clean build, where two run at a time on the two cores:")
    lines.append("")
    lines.append("| notebook | alone (s) | in the build, two at a time (s) |")
    lines.append("| --- | ---: | ---: |")
    in_build = dict(notebooks)
    for name, t in by_itself:
        over = "" if t <= PER_NOTEBOOK else " (over budget)"
        shared = in_build.get(name)
        lines.append(f"| {name} | {t:.1f}{over} | {'' if shared is None else f'{shared:.1f}'} |")
    lines.append("")
    lines.extend(weights)
    lines.append("")
    lines.append("Package benchmarks (ratios measured side by side in one run):")
    lines.append("")
    lines.extend(f"- {line}" for line in extra)
    if ci is not None:
        lines += ["", "The phases of CI (`bash .ci/run` in a fresh clone, its own virtual "
                  "environment included, `CI=true`; `benchmarks/ci_phases.py`):", "", ci]
    table = "\n".join(lines)
    print(table)
    if args.record:
        readme = ROOT / "benchmarks" / "README.md"
        stamp = datetime.date.today().isoformat()
        commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT,
                                capture_output=True, text=True).stdout.strip()
        head = readme.read_text().split("<!-- results -->")[0] if readme.exists() else ""
        readme.write_text(f"{head}<!-- results -->\n\n## Measured {stamp} on {os.cpu_count()} "
                          f"cores\n\n(`make bench BENCH_ARGS=--record`, commit {commit}.)"
                          f"\n\n{table}\n")
        print(f"recorded in {readme}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
