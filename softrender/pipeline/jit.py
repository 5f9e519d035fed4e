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

Processes that share the cache (the conformance matrix runs several softrender workers) take a
file lock per kernel and signature from the cache miss to the save, so that one compiles what
another is compiling and then loads it from disk instead of compiling it twice.
"""
import fcntl
import hashlib
import os
import tempfile
import time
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


LOCK_DIR = Path(tempfile.gettempdir()) / "softrender-kernel-locks"
LOCK_WAIT_S = 600.0    # past this a waiting process compiles anyway (the holder may be stuck)


class _PipelineCache(FunctionCache):
    _impl_class = _PipelineCacheImpl

    def __init__(self, py_func):
        super().__init__(py_func)
        self._held_locks: dict = {}       # signature -> lock held from a miss until the save

    def load_overload(self, sig, target_context):
        found = super().load_overload(sig, target_context)
        if found is not None:
            return found
        # A miss: wait for whoever compiles it now, then look again; else hold the lock while
        # this process compiles (released by save_overload, or at exit if compiling fails).
        lock = self._compile_lock(sig, target_context)
        if lock is not None:
            found = super().load_overload(sig, target_context)
            if found is not None:
                os.close(lock)
            else:
                self._held_locks[sig] = lock
        return found

    def save_overload(self, sig, data):
        try:
            super().save_overload(sig, data)
        finally:
            lock = self._held_locks.pop(sig, None)
            if lock is not None:
                os.close(lock)

    def _compile_lock(self, sig, target_context):
        """A file descriptor holding the kernel's lock, or None where locking is not possible."""
        name = hashlib.sha256(repr((self._cache_file._index_path, self._index_key(sig, target_context.codegen())))
                              .encode()).hexdigest()[:32]
        try:
            LOCK_DIR.mkdir(exist_ok=True)
            fd = os.open(LOCK_DIR / name, os.O_RDWR | os.O_CREAT, 0o666)
        except OSError:
            return None
        deadline = time.monotonic() + LOCK_WAIT_S
        while True:
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
                return fd
            except BlockingIOError:
                if time.monotonic() > deadline:
                    os.close(fd)
                    return None
                time.sleep(0.05)


def kernel(**options):
    """The decorator for a pipeline kernel: `@kernel()`, `@kernel(inline="always")`,
    `@kernel(parallel=True)`."""
    def compile_lazily(func):
        dispatcher = njit(error_model="numpy", **options)(func)
        dispatcher._cache = _PipelineCache(dispatcher.py_func)     # what cache=True sets, keyed
        return dispatcher
    return compile_lazily
