"""How every pipeline kernel is compiled: numba, cached on disk, with IEEE float arithmetic.

numba's default error model is Python's: a float division by zero raises ZeroDivisionError (and
inside a parallel kernel surfaces as SystemError). The pipeline computes as Mesa's C and
llvmpipe's generated code do, where 1/0 is inf and 0/0 is NaN, and the later stages decide what
a non-finite value draws; so every kernel uses numpy's error model.
"""
from numba import njit


def kernel(**options):
    """The decorator for a pipeline kernel: `@kernel()`, `@kernel(inline="always")`,
    `@kernel(parallel=True)`."""
    return njit(cache=True, error_model="numpy", **options)
