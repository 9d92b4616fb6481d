"""A reader with nothing but the site: downloaded notebooks install the package and run.

The built site (and the student edition's) is served on 127.0.0.1. Each notebook is
downloaded over HTTP, as the page's download button does, and executed in a fresh virtual
environment that has Jupyter's kernel and nbclient but no ``oscillators`` and no
``bookkit``: its setup cell (:mod:`bookkit.setup_cell`) must install the wheel that the site
serves, and every cell must pass, the check table included.

To keep CI offline and fast, the fresh environment sees the project's third-party packages
(numpy, scipy, ipykernel, nbclient, pip, ...) through a folder of links to them that leaves
out the project's own packages and its editable install; pip runs with ``PIP_NO_INDEX=1``,
so the only thing it can install is the wheel from the site. The tests first show that
neither package can be imported there. ``OSCILLATORS_SITE`` names the served site, as a
mirror would (the published address is ``html.baseurl``, unset in this repository).
"""

from __future__ import annotations

import json
import os
import pathlib
import subprocess
import sys
import sysconfig
import urllib.request
import venv

import pytest
from builtsite import ROOT

from bookkit import notebooks as nbf
from bookkit.setup_cell import SetupSources, is_setup_cell, setup_cell, sources_from_config

# the cheapest notebook of each kind (a few seconds each)
SECTION = "book/sections/5-2-dissipative-oscillator.ipynb"
EXERCISE = "book/exercises/exercise-5-07.ipynb"
PROJECT_PACKAGES = ("oscillators", "bookkit", "__editable__")

_RUN = """
import json, sys
import nbformat
from nbclient import NotebookClient
nb = nbformat.read(sys.argv[1], as_version=4)
nb.cells.append(nbformat.v4.new_code_cell(
    "import oscillators, bookkit; print(oscillators.__file__); print(bookkit.__file__)"))
try:
    NotebookClient(nb, timeout=300, kernel_name="python3").execute()
    error = None
except Exception as exc:  # the outputs of the failing cell are what the test looks at
    error = type(exc).__name__
nbformat.write(nb, sys.argv[2])
print(json.dumps({"error": error}))
"""


@pytest.fixture(scope="module")
def layer(tmp_path_factory: pytest.TempPathFactory) -> pathlib.Path:
    """A folder of links to the project's third-party packages, without its own packages."""
    purelib = pathlib.Path(sysconfig.get_paths()["purelib"])
    folder = tmp_path_factory.mktemp("third-party")
    for entry in purelib.iterdir():
        if entry.name.startswith(PROJECT_PACKAGES) or entry.suffix == ".pth":
            continue
        (folder / entry.name).symlink_to(entry)
    return folder


def fresh_venv(where: pathlib.Path, layer: pathlib.Path) -> pathlib.Path:
    """A new venv that sees ``layer`` on its path; returns its python."""
    venv.create(where, with_pip=False)
    python = where / "bin" / "python"
    site = subprocess.run([python, "-c", "import sysconfig; print(sysconfig.get_paths()"
                           "['purelib'])"], check=True, capture_output=True, text=True)
    pathlib.Path(site.stdout.strip(), "third-party.pth").write_text(f"{layer}\n")
    return python


def offline_env(tmp: pathlib.Path, **extra: str) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items()
           if not k.startswith(("PYTHON", "VIRTUAL_ENV", "JUPYTER", "PIP_"))}
    jupyter = tmp / "jupyter"
    env.update(PIP_NO_INDEX="1", PIP_DISABLE_PIP_VERSION_CHECK="1",
               JUPYTER_DATA_DIR=str(jupyter / "data"), JUPYTER_CONFIG_DIR=str(jupyter / "cfg"),
               JUPYTER_PATH=str(jupyter / "data"), JUPYTER_PLATFORM_DIRS="1",
               IPYTHONDIR=str(jupyter / "ipython"), MPLBACKEND="Agg", **extra)
    env.pop("OSCILLATORS_SITE", None)
    env.update(extra)
    return env


def download(url: str, to: pathlib.Path) -> pathlib.Path:
    with urllib.request.urlopen(url, timeout=30) as response:
        to.write_bytes(response.read())
    return to


def run_notebook(python: pathlib.Path, path: pathlib.Path, env: dict[str, str]) -> tuple:
    out = path.with_name(path.stem + "-executed.ipynb")
    done = subprocess.run([python, "-c", _RUN, str(path), str(out)], env=env, cwd=path.parent,
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-3000:]
    return json.loads(done.stdout.strip().splitlines()[-1])["error"], nbf.load(out)


def _text(cell: dict) -> str:
    parts = []
    for o in cell.get("outputs", []):
        parts.append("".join(o.get("text", "")))
        parts.append("".join(o.get("data", {}).get("text/html", "")))
        parts.append("\n".join(o.get("traceback", [])))
    return "".join(parts)


def test_the_fresh_venv_has_no_project_package(layer, tmp_path):
    python = fresh_venv(tmp_path / "venv", layer)
    probe = ("import importlib.util as u; print([u.find_spec(m) is None for m in "
             "('oscillators', 'bookkit', 'numpy', 'nbclient', 'ipykernel')])")
    done = subprocess.run([python, "-c", probe], env=offline_env(tmp_path), cwd=tmp_path,
                          capture_output=True, text=True, check=True)
    assert done.stdout.strip() == "[True, True, False, False, False]"


@pytest.mark.parametrize("edition, page", [("full", SECTION), ("full", EXERCISE),
                                           ("student", EXERCISE)])
def test_a_downloaded_notebook_installs_the_package_from_the_site_and_runs(
        request, layer, tmp_path, edition, page):
    site = request.getfixturevalue("site_url" if edition == "full" else "student_site_url")
    path = download(f"{site}/_sources/{page}", tmp_path / pathlib.Path(page).name)
    python = fresh_venv(tmp_path / "venv", layer)
    error, nb = run_notebook(python, path, offline_env(tmp_path, OSCILLATORS_SITE=site))
    failed = [_text(c)[-1500:] for c in nb["cells"] if any(
        o.get("output_type") == "error" for o in c.get("outputs", []))]
    assert error is None, failed
    assert is_setup_cell(nb["cells"][0])
    where = _text(nb["cells"][-1]).split()
    venv_root = str((tmp_path / "venv").resolve())
    assert len(where) == 2 and all(w.startswith(venv_root) for w in where), where
    if edition == "full":  # the chapter ends with its check table, every entry passing
        last = [c for c in nb["cells"] if c["cell_type"] == "code"][-2]  # before the probe
        assert "checks.show()" in nbf.cell_source(last)
        assert 'class="osc-checks"' in _text(last) and "FAIL" not in _text(last)
    else:  # the student's exercise has answer cells and checkers instead of a solution
        checkers = [c for c in nb["cells"] if "student-check" in c["metadata"].get("tags", [])]
        assert checkers and all(_text(c).startswith("No answer yet") for c in checkers)


def test_setup_cell_says_in_one_sentence_what_to_install_when_no_source_is_reachable(
        layer, tmp_path):
    version = sources_from_config(ROOT).version
    cell = setup_cell(SetupSources(version=version, site="http://127.0.0.1:9/",
                                   repository="http://127.0.0.1:9/nowhere.git"))
    path = tmp_path / "setup.ipynb"
    nbf.dump({"cells": [cell], "metadata": {"kernelspec": {"name": "python3",
              "display_name": "Python 3", "language": "python"}},
              "nbformat": 4, "nbformat_minor": 5}, path)
    python = fresh_venv(tmp_path / "venv", layer)
    error, nb = run_notebook(python, path, offline_env(tmp_path))
    assert error == "CellExecutionError"
    (out,) = [o for o in nb["cells"][0]["outputs"] if o["output_type"] == "error"]
    (line,) = out["traceback"]
    assert "Traceback" not in line and line.count(". ") == 0 and line.endswith(".")
    assert f"oscillators {version} is not installed" in line
    assert f"%pip install http://127.0.0.1:9/_static/oscillators-{version}" in line


def test_setup_cell_does_nothing_in_the_project_venv(tmp_path):
    # where the package imports, no source is even tried: here every one is unreachable
    cell = setup_cell(sources_from_config(ROOT))
    env = dict(os.environ, OSCILLATORS_SITE="http://127.0.0.1:9/", PIP_NO_INDEX="1")
    done = subprocess.run([sys.executable, "-c", cell["source"]], env=env, cwd=tmp_path,
                          capture_output=True, text=True, timeout=60)
    assert (done.returncode, done.stdout, done.stderr) == (0, "", "")
