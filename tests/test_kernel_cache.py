"""The kernel cache never serves a kernel compiled from other pipeline sources (pipeline/jit.py)."""
import shutil
from pathlib import Path

from softrender.pipeline import jit, raster


def test_any_pipeline_source_change_changes_the_hash(tmp_path):
    """An edit to a helper in any pipeline file (not only the kernel's own) gives new cache names."""
    pipeline = Path(jit.__file__).parent
    copy = tmp_path / "pipeline"
    shutil.copytree(pipeline, copy, ignore=shutil.ignore_patterns("__pycache__"))
    assert jit.sources_hash(copy) == jit.SOURCES_HASH
    helper = copy / "rounding.py"
    helper.write_text(helper.read_text() + "\n# an edit\n")
    assert jit.sources_hash(copy) != jit.SOURCES_HASH


def test_cache_files_carry_the_hash():
    """Every kernel's cache index is named with the sources hash."""
    cache = raster._setup._cache
    assert jit.SOURCES_HASH in cache._cache_file._index_name
