"""How a large batch is cut into consecutive parts that the worker threads process side by side
(vertex transform, lighting, triangle set-up). Each element is handled on its own, so the parts
are independent; a part costs a thread hand-off, hence a minimum size."""
import os
from concurrent.futures import ThreadPoolExecutor

from .jit import kernel

MAX_PARTS = 8
_workers = None


def workers() -> ThreadPoolExecutor:
    """Threads for kernels that release the interpreter lock (nogil) and are called per part
    from Python: one per core."""
    global _workers
    if _workers is None:
        _workers = ThreadPoolExecutor(max_workers=len(os.sched_getaffinity(0)), thread_name_prefix="softrender")
    return _workers


@kernel(inline="always")
def part_count(n, min_size):
    """How many parts n elements make with at least min_size elements each (1 to MAX_PARTS)."""
    return max(1, min(MAX_PARTS, n // min_size))


@kernel(inline="always")
def part_bounds(n, parts, part):
    """Elements lo..hi-1 of part `part` of `parts` nearly equal parts of n elements."""
    size = (n + parts - 1) // parts
    lo = min(n, part * size)
    return lo, min(n, lo + size)
