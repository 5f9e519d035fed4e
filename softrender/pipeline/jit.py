"""How every pipeline kernel is compiled: numba, cached on disk, with IEEE float arithmetic.

numba's default error model is Python's: a float division by zero raises ZeroDivisionError (and
inside a parallel kernel surfaces as SystemError). The pipeline computes as Mesa's C and
llvmpipe's generated code do, where 1/0 is inf and 0/0 is NaN, and the later stages decide what
a non-finite value draws; so every kernel uses numpy's error model.

numba's on-disk cache checks only the source file of the function itself, but the kernels
inline helpers from other files (fragment.py, rounding.py, ...): an edit there would leave stale
kernels in the cache, and a renamed type can make the cache index unreadable. So the cache
files of every kernel carry a hash of all the pipeline's sources in their names: any change to
any of them makes every kernel compile afresh (and old files are never read again).
"""
import hashlib
from pathlib import Path

from numba import njit
from numba.core.caching import CompileResultCacheImpl, FunctionCache


def sources_hash(folder: Path) -> str:
    """A hash of every Python source in `folder`: names and contents."""
    digest = hashlib.sha256()
    for path in sorted(folder.glob("*.py")):
        digest.update(path.name.encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()[:16]


SOURCES_HASH = sources_hash(Path(__file__).parent)


class _PipelineCacheImpl(CompileResultCacheImpl):
    def get_filename_base(self, fullname, abiflags):
        return f"{super().get_filename_base(fullname, abiflags)}-{SOURCES_HASH}"


class _PipelineCache(FunctionCache):
    _impl_class = _PipelineCacheImpl


def kernel(**options):
    """The decorator for a pipeline kernel: `@kernel()`, `@kernel(inline="always")`,
    `@kernel(parallel=True)`."""
    def compile_lazily(func):
        dispatcher = njit(error_model="numpy", **options)(func)
        dispatcher._cache = _PipelineCache(dispatcher.py_func)     # what cache=True sets, keyed
        return dispatcher
    return compile_lazily
