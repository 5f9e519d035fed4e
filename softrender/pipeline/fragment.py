"""Per-fragment operations, in OpenGL's order (Mesa's s_span.c order): depth test, then colour write.

Every rasterizer (triangles, lines, points) hands each covered pixel to `write_fragment`, so the
per-fragment rules live in one place. Fragment state arrives as one small int32 array, `fops`,
built by `fragment_ops` from the context state; a disabled operation is one untaken branch.
"""
import numpy as np
from numba import njit

# Indices into the fragment-ops array.
OP_DEPTH_TEST = 0   # 1 when GL_DEPTH_TEST is enabled
OP_DEPTH_FUNC = 1   # GL depth function minus GL_NEVER (0x200): 0 NEVER .. 7 ALWAYS
OP_DEPTH_MASK = 2   # 1 when depth writes are enabled
N_OPS = 3

DEPTH_MAX = 16777215.0  # 2^24 - 1: the depth buffer holds 24-bit unsigned normalised values


def fragment_ops(state) -> np.ndarray:
    fops = np.zeros(N_OPS, dtype=np.int32)
    fops[OP_DEPTH_TEST] = state.depth_test
    fops[OP_DEPTH_FUNC] = state.depth_func - 0x200
    fops[OP_DEPTH_MASK] = state.depth_mask
    return fops


@njit(cache=True, inline="always")
def depth_to_fixed(z):
    """Window z in [0, 1] to the stored 24-bit value: clamp, scale, round half to even (llvmpipe)."""
    if not (z > 0.0):       # also catches NaN
        return np.uint32(0)
    if z > 1.0:
        z = 1.0
    return np.uint32(round(z * DEPTH_MAX))


@njit(cache=True, inline="always")
def depth_passes(func, incoming, stored):
    if func == 1:
        return incoming < stored
    if func == 3:
        return incoming <= stored
    if func == 7:
        return True
    if func == 2:
        return incoming == stored
    if func == 4:
        return incoming > stored
    if func == 5:
        return incoming != stored
    if func == 6:
        return incoming >= stored
    return False


@njit(cache=True, inline="always")
def color_to_unorm8(c):
    """Colour float to 8 bits as llvmpipe converts: clamp to [0, 1], scale by 255, round half to even."""
    if not (c > 0.0):
        return np.uint8(0)
    if c > 1.0:
        c = 1.0
    return np.uint8(round(c * 255.0))


@njit(cache=True, inline="always")
def write_fragment(color, depth, fops, x, y, z, r, g, b, a):
    """Run one fragment at pixel (x, y) with window depth z and colour (r, g, b, a) through the ops."""
    if fops[OP_DEPTH_TEST]:
        z24 = depth_to_fixed(z)
        if not depth_passes(fops[OP_DEPTH_FUNC], z24, depth[y, x]):
            return
        if fops[OP_DEPTH_MASK]:
            depth[y, x] = z24
    color[y, x, 0] = color_to_unorm8(r)
    color[y, x, 1] = color_to_unorm8(g)
    color[y, x, 2] = color_to_unorm8(b)
    color[y, x, 3] = color_to_unorm8(a)
