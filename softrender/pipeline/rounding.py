"""The number formats llvmpipe computes in, shared by every rasterizer.

Window coordinates snap to 1/256 pixel with util_iround (half away from zero); llvmpipe's shaders
evaluate attribute planes with fused multiply-adds (llvm.fmuladd, a real FMA on current x86-64).
"""
import math

import numpy as np

from .jit import kernel

FIXED_ORDER = 8
FIXED_ONE = 1 << FIXED_ORDER        # 256 subpixel steps per pixel
F0 = np.float32(0.0)
F1 = np.float32(1.0)
FHALF = np.float32(0.5)


@kernel(inline="always")
def iround(f):
    """util_iround: float32 to the nearest integer, halves away from zero."""
    if f >= F0:
        return np.int64(np.float32(f + FHALF))
    return np.int64(np.float32(f - FHALF))


@kernel(inline="always")
def snap(f):
    """util_iround(256 * f): float32 to 1/256 fixed point, rounding half away from zero."""
    return iround(np.float32(f * np.float32(FIXED_ONE)))


@kernel(inline="always")
def fma32(a, b, c):
    """float32 fused multiply-add: a * b + c with one rounding, as llvmpipe's shaders compute
    (llvm.fmuladd becomes an FMA instruction on CPUs that have one).

    The product of two float32 is exact in float64. The sum is rounded to float64 "to odd" (an
    inexact result gets an odd last bit), which makes the final rounding to float32 exact.
    """
    p = np.float64(a) * np.float64(b)
    q = np.float64(c)
    s = p + q
    t = s - p
    err = (p - (s - t)) + (q - t)          # s + err == p + q exactly
    if err != 0.0:
        m, e = math.frexp(s)
        if np.int64(math.ldexp(m, 53)) & 1 == 0:
            s = np.nextafter(s, s + err)
    return np.float32(s)


@kernel(inline="always")
def fma32_fast(a, b, c):
    """a * b + c rounded once to float32 via float64. It differs from fma32 only when the float64
    sum lands exactly on a float32 rounding tie (rarer than 1 in 2^28): used in the per-pixel loops."""
    return np.float32(np.float64(a) * np.float64(b) + np.float64(c))
