"""The package's wheel, built by the book build and shipped with the site.

:func:`build_wheel` builds the pure-Python wheel of ``pyproject.toml`` (``pip wheel
--no-deps --no-build-isolation``, offline: setuptools is already installed) from a copy of
the sources, so the work tree gets no ``build/`` or ``*.egg-info``. The wheel holds
``oscillators`` and the part of ``bookkit`` the chapters import (``from bookkit import
CheckTable``; its Sphinx and build modules import Sphinx, which a reader does not need).

As a Sphinx extension (listed in ``_config.yml``) it puts that wheel into the HTML output,
``_static/oscillators-<version>-py3-none-any.whl``, once the build has finished: the setup
cell of every notebook (:mod:`bookkit.setup_cell`) installs it from there. The directive
``package-install`` (on ``book/intro.md``) renders a link to it and the one-line command
that installs it: with ``html.baseurl`` set the command names the published wheel,
otherwise the downloaded file.

Examples
--------
>>> PACKAGES  # build_wheel(out="dist") writes dist/oscillators-0.1.0-py3-none-any.whl
('oscillators', 'bookkit')
"""

from __future__ import annotations

import hashlib
import pathlib
import shutil
import subprocess
import sys
import tempfile
from typing import Any

from docutils import nodes
from sphinx.application import Sphinx
from sphinx.util.docutils import SphinxDirective
from sphinx.util.osutil import relative_uri

from bookkit.package_hash import package_hash
from bookkit.setup_cell import sources_from_config, wheel_name

__all__ = ["PACKAGES", "build_wheel", "cached_wheel", "setup"]

ROOT = pathlib.Path(__file__).resolve().parents[1]
#: The packages of ``pyproject.toml``; the wheel holds both.
PACKAGES = ("oscillators", "bookkit")


def build_wheel(root: str | pathlib.Path = ROOT, out: str | pathlib.Path = ".") -> pathlib.Path:
    """Build the wheel of the project at ``root`` into the folder ``out``; return its path.

    Parameters
    ----------
    root : path
        The repository (``pyproject.toml``, ``README.md`` and the packages).
    out : path
        The folder to write the wheel into (created if missing).
    """
    root, out = pathlib.Path(root), pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="oscillators-wheel-") as tmp:
        src = pathlib.Path(tmp) / "src"
        src.mkdir()
        for name in ("pyproject.toml", "README.md"):
            shutil.copy(root / name, src / name)
        for pkg in PACKAGES:
            shutil.copytree(root / pkg, src / pkg,
                            ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
        dist = pathlib.Path(tmp) / "dist"
        done = subprocess.run([sys.executable, "-m", "pip", "wheel", "--quiet", "--no-deps",
                               "--no-build-isolation", "--wheel-dir", str(dist), str(src)],
                              capture_output=True, text=True, cwd=tmp)
        if done.returncode:
            raise RuntimeError(f"pip wheel failed:\n{done.stdout}\n{done.stderr}")
        (built,) = dist.glob("oscillators-*.whl")
        target = out / built.name
        shutil.copyfile(built, target)
    return target


# -- Sphinx extension --------------------------------------------------------------------
class install_placeholder(nodes.General, nodes.Element):  # docutils names nodes in lower case
    """Replaced by the link to the wheel and its install command when the page is written."""


class PackageInstall(SphinxDirective):
    """``package-install``: a link to the site's wheel and the command that installs it."""

    has_content = False

    def run(self) -> list[nodes.Node]:
        return [install_placeholder()]


def _resolve(app: Sphinx, doctree: nodes.document, fromdoc: str) -> None:
    found = list(doctree.findall(install_placeholder))
    if not found:
        return
    sources = sources_from_config(ROOT)  # the student edition's copy has the same baseurl
    name = wheel_name(sources.version)
    href = relative_uri(app.builder.get_target_uri(fromdoc), f"_static/{name}")
    target = f"{sources.site.rstrip('/')}/_static/{name}" if sources.site else name
    for node in found:
        link = nodes.reference("", "", nodes.literal(text=name), refuri=href)
        para = nodes.paragraph("", "", nodes.Text("The package this book was built with: "),
                               link, nodes.Text(". Install it with pip:"))
        command = nodes.literal_block(text=f"pip install {target}")
        command["language"] = "bash"
        node.replace_self([para, command])


def cached_wheel(root: str | pathlib.Path = ROOT) -> pathlib.Path:
    """The wheel of the current sources, built once into ``root/_build/.wheel/<hash>/``.

    The full and the student edition ship the same file; it is rebuilt only when the
    package source (:func:`bookkit.package_hash.package_hash`) or ``pyproject.toml`` changed.
    """
    root = pathlib.Path(root)
    key = hashlib.sha256((package_hash() + (root / "pyproject.toml").read_text()).encode())
    folder = root / "_build" / ".wheel" / key.hexdigest()[:16]
    found = sorted(folder.glob("oscillators-*.whl"))
    if found:
        return found[0]
    shutil.rmtree(folder.parent, ignore_errors=True)  # older wheels
    return build_wheel(root, folder)


def _ship_wheel(app: Sphinx, exception: Exception | None) -> None:
    if exception is not None or app.builder.name != "html":  # not into the PDF's build
        return
    static = pathlib.Path(app.outdir) / "_static"
    static.mkdir(parents=True, exist_ok=True)
    wheel = cached_wheel(ROOT)
    shutil.copyfile(wheel, static / wheel.name)


def setup(app: Sphinx) -> dict[str, Any]:
    """Register the directive ``package-install`` and the wheel's copy into ``_static``.

    Examples
    --------
    >>> class App:  # records what the extension registers
    ...     def __init__(self):
    ...         self.events = []
    ...     def add_node(self, node): pass
    ...     def add_directive(self, name, cls): self.directive = name
    ...     def connect(self, event, handler): self.events.append(event)
    >>> app = App()
    >>> setup(app)["parallel_read_safe"], app.directive, app.events
    (True, 'package-install', ['doctree-resolved', 'build-finished'])
    """
    app.add_node(install_placeholder)
    app.add_directive("package-install", PackageInstall)
    app.connect("doctree-resolved", _resolve)
    app.connect("build-finished", _ship_wheel)
    return {"version": "0.1", "parallel_read_safe": True, "parallel_write_safe": True}
