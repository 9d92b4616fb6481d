"""Parallel pre-execution into the build's cache: which notebooks, and when the cache empties."""

import pathlib

from bookkit import cache as nbcache
from bookkit import execute
from bookkit.package_hash import package_hash

ROOT = pathlib.Path(__file__).resolve().parents[2]


def test_toc_notebooks_are_the_chapters_of_the_table_of_contents():
    found = {p.relative_to(ROOT).as_posix() for p in execute.toc_notebooks(ROOT)}
    on_disk = {p.relative_to(ROOT).as_posix()
               for p in (ROOT / "book").rglob("*.ipynb") if ".ipynb_checkpoints" not in p.parts}
    assert found == on_disk  # every chapter notebook is listed, and nothing else
    assert "book/sections/5-1-conservative-oscillator.ipynb" in found


def test_cache_is_emptied_when_the_package_changed(tmp_path):
    cache = tmp_path / "cache"
    assert nbcache.fresh_cache(cache)  # no cache yet
    (cache / "executed.txt").write_text("outputs")
    assert not nbcache.fresh_cache(cache)  # same package: kept
    assert (cache / "executed.txt").exists()
    (cache / nbcache.STAMP).write_text("0" * 64 + "\n")  # outputs of other package code
    assert nbcache.fresh_cache(cache)
    assert not (cache / "executed.txt").exists()
    assert (cache / nbcache.STAMP).read_text().strip() == package_hash()
