"""With ``repository.url`` set, the launch buttons open that repository's notebook (#16).

The book's own build has the URL unset, and ``test_site_package.py`` shows that it then has
no launch button at all. Here a one-notebook book with the book's own ``repository`` and
``launch_buttons`` settings and extensions, but a URL, is built by Jupyter Book (no
execution): its page must carry a Colab button that opens this notebook of that repository
and branch, and the notebook it opens starts with the setup cell that installs the package
from that repository (``bookkit.setup_cell``).
"""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import yaml

from bookkit.notebooks import code_cell, markdown_cell
from bookkit.setup_cell import setup_cell, sources_from_config

ROOT = Path(__file__).resolve().parents[2]
URL = "https://github.com/example-course/oscillators-book"


def test_with_a_repository_the_colab_button_opens_its_notebook(tmp_path):
    book = yaml.safe_load((ROOT / "_config.yml").read_text(encoding="utf-8"))
    repository = {**book["repository"], "url": URL}
    config = {
        "title": "Launch test", "only_build_toc_files": True,
        "execute": {"execute_notebooks": "off"},
        "repository": repository, "launch_buttons": book["launch_buttons"],
        "sphinx": {"extra_extensions": ["bookkit.launch_buttons"]},
    }
    (tmp_path / "_config.yml").write_text(yaml.safe_dump(config))
    (tmp_path / "_toc.yml").write_text("format: jb-book\nroot: chapter\n")
    (tmp_path / "pyproject.toml").write_text((ROOT / "pyproject.toml").read_text())
    cell = setup_cell(sources_from_config(tmp_path))  # as the normaliser makes it
    nb = {"cells": [cell, markdown_cell("# A chapter", "t"), code_cell("x = 1", "c")],
          "metadata": {"kernelspec": {"name": "python3", "display_name": "Python 3",
                                      "language": "python"}},
          "nbformat": 4, "nbformat_minor": 5}
    (tmp_path / "chapter.ipynb").write_text(json.dumps(nb))
    jupyter_book = Path(sys.executable).with_name("jupyter-book")
    subprocess.run([str(jupyter_book), "build", str(tmp_path), "--builder", "html", "-W",
                    "-n", "--keep-going"], check=True, capture_output=True, text=True)
    page = (tmp_path / "_build" / "html" / "chapter.html").read_text(encoding="utf-8")
    links = set(re.findall(r'href="(https://colab[^"]+)"', page))
    owner_repo = URL.removeprefix("https://github.com/")
    assert links == {f"https://colab.research.google.com/github/{owner_repo}/blob/"
                     f"{repository['branch']}/chapter.ipynb"}
    assert f'"git+{URL}@{repository["branch"]}"' in cell["source"]
