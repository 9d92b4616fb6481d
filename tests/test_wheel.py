"""The wheel built from pyproject.toml holds every subpackage and imports in a clean venv.

The wheel is the one the book build ships (:func:`bookkit.wheel.cached_wheel`: after
``make book`` the build's own wheel of the current sources, otherwise built as it builds it,
from a copy of the sources, so the work tree gets no ``build/``), then
unpacked into a new virtual environment that has no ``oscillators`` of its own and sees the
project's third-party packages (numpy, scipy, ...) only through a path entry: exactly what
installing the pure-Python wheel does, without reaching a package registry.
"""

from __future__ import annotations

import pathlib
import subprocess
import sysconfig
import venv
import zipfile

import pytest

from bookkit.wheel import PACKAGES, cached_wheel

ROOT = pathlib.Path(__file__).resolve().parents[1]


def _subpackages() -> set[str]:
    return {str(p.parent.relative_to(ROOT)) for pkg in PACKAGES
            for p in (ROOT / pkg).rglob("__init__.py")}


@pytest.fixture(scope="module")
def wheel() -> pathlib.Path:
    built = cached_wheel(ROOT)  # the one the site ships
    assert built.name.startswith("oscillators-")
    return built


def test_wheel_contains_every_subpackage(wheel):
    names = set(zipfile.ZipFile(wheel).namelist())
    packages = {n.rpartition("/")[0] for n in names if n.endswith("/__init__.py")}
    assert packages == _subpackages()
    modules = {str(p.relative_to(ROOT)) for pkg in PACKAGES for p in (ROOT / pkg).rglob("*.py")}
    assert modules <= names


def test_wheel_imports_in_a_clean_venv(wheel, tmp_path):
    env = tmp_path / "venv"
    venv.create(env, with_pip=False)
    python = env / "bin" / "python"
    site = pathlib.Path(subprocess.run(
        [python, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
        check=True, capture_output=True, text=True).stdout.strip())
    zipfile.ZipFile(wheel).extractall(site)
    # the project's dependencies, but not its editable install (a .pth line adds a path;
    # the .pth files inside that path are not run, so the editable finder stays out)
    (site / "deps.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    probe = (
        "import importlib, pkgutil, oscillators as osc, bookkit\n"
        f"assert osc.__file__.startswith({str(site)!r}), osc.__file__\n"
        "for pkg in (osc, bookkit):\n"
        "    for m in pkgutil.walk_packages(pkg.__path__, pkg.__name__ + '.'):\n"
        "        importlib.import_module(m.name)\n"
        "print(round(osc.period(osc.duffing(0.0), amplitude=1.0), 9))\n"
    )
    result = subprocess.run([python, "-c", probe], capture_output=True, text=True,
                            cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == "6.283185307"
