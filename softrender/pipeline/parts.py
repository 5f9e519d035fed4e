"""How a large batch is cut into consecutive parts that the worker threads process side by side
(vertex transform, lighting, triangle set-up). Each element is handled on its own, so the parts
are independent; a part costs a thread hand-off, hence a minimum size."""
from .jit import kernel

MAX_PARTS = 8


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
