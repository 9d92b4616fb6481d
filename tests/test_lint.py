"""ruff runs as part of the test suite; the notebooks at the width a code cell shows."""

import pathlib
import re
import shutil
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
RUFF = shutil.which("ruff", path=str(pathlib.Path(sys.executable).parent)) or "ruff"
#: characters of a code cell the book theme shows at 1280 px, on the page and in an exercise's
#: solution (measured by tests/book/test_code_width.py)
NOTEBOOK_WIDTH = {"sections": 77, "exercises": 69}


def test_ruff_is_clean():
    result = subprocess.run(
        [RUFF, "check", "--no-cache", "."], cwd=ROOT, capture_output=True, text=True
    )
    assert result.returncode == 0, result.stdout + result.stderr


@pytest.mark.parametrize("folder", sorted(NOTEBOOK_WIDTH))
def test_notebooks_are_linted_at_the_width_of_a_code_cell(folder):
    # `ruff check .` lints each notebook with the closest config file: book/ruff.toml,
    # book/exercises/ruff.toml
    for notebook in sorted((ROOT / "book" / folder).glob("*.ipynb")):
        result = subprocess.run([RUFF, "check", "--show-settings", str(notebook)], cwd=ROOT,
                                capture_output=True, text=True, check=True)
        settings = result.stdout
        width = str(NOTEBOOK_WIDTH[folder])
        assert re.search(r"^linter\.line_length = (\d+)$", settings, re.M)[1] == width
        assert re.search(r"^linter\.pycodestyle\.max_line_length = (\d+)$", settings,
                         re.M)[1] == width
        ignored = re.search(r"^linter\.per_file_ignores = \{(.*?)^\}", settings,
                            re.M | re.S)[1]
        assert "E501" not in ignored and "line-too-long" not in ignored
