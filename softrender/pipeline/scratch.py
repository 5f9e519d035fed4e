"""Working arrays that the pipeline stages reuse from one draw to the next.

A fresh large array costs a page fault for every 4 KiB the first time it is written, because glibc
hands large freed blocks back to the system: for a small-triangle scene that was a third of the
frame. A stage asks for its array by name and gets a view of one kept for it, grown as needed.
Each thread has its own set: kernels release the interpreter lock, so contexts drawing in two
threads at once would otherwise write into the same arrays.
"""
import threading

import numpy as np

KEEP_LIMIT = 64 << 20       # bytes: larger arrays are not kept between draws


class _Kept(threading.local):
    def __init__(self):
        self.arrays: dict[str, np.ndarray] = {}


_kept = _Kept()


def scratch(name: str, n: int, width: int, dtype) -> np.ndarray:
    """An uninitialised (n, width) C-contiguous array of dtype, reused by the next call with the
    same name: so a caller must be done with it before it asks again."""
    kept = _kept.arrays
    array = kept.get(name)
    if array is None or array.shape[0] < n or array.shape[1] != width or array.dtype != dtype:
        grown = 2 * array.shape[0] if array is not None else 0     # doubling: few regrowths
        array = np.empty((max(n, 1024, grown), width), dtype=dtype)
        if array.nbytes <= KEEP_LIMIT:
            kept[name] = array
    return array[:n]
