"""Per-fragment operations, in OpenGL's order (Mesa's s_span.c order): depth test, then colour write.

Every rasterizer (triangles, lines, points) hands each covered pixel to these functions, so the
per-fragment rules live in one place. Fragment state arrives as `FragmentOps`, an immutable named
tuple built by `fragment_ops` from the context state (immutable, so the compiled loops keep it in
registers); a disabled operation is one untaken branch.
"""
from typing import NamedTuple

import numpy as np

from .jit import kernel

DEPTH_MAX = 16777215.0  # 2^24 - 1: the depth buffer holds 24-bit unsigned normalised values


class FragmentOps(NamedTuple):
    depth_test: int   # 1 when GL_DEPTH_TEST is enabled
    depth_func: int   # GL depth function minus GL_NEVER (0x200): 0 NEVER .. 7 ALWAYS
    depth_mask: int   # 1 when depth writes are enabled


def fragment_ops(state, fb) -> FragmentOps:
    # without a depth buffer OpenGL's depth test always passes and writes nothing
    depth_test = int(state.depth_test and fb.has_depth)
    return FragmentOps(depth_test, int(state.depth_func) - 0x200, int(state.depth_mask))


@kernel(inline="always")
def depth_to_fixed(z):
    """Window z to the stored 24-bit value as llvmpipe converts: clamp to [0, 1] (NaN -> 0), scale
    in float32 (the product rounds to float32 first), round half to even. Selects, no branches,
    so loops over it vectorise."""
    z = np.float32(z)
    z = z if z > 0.0 else np.float32(0.0)
    z = z if z < 1.0 else np.float32(1.0)
    return np.uint32(np.rint(np.float32(z * np.float32(DEPTH_MAX))))


@kernel(inline="always")
def depth_mask_bits(fops):
    """(less, equal, greater): which comparison outcomes pass. GL's depth functions encode exactly
    this in their low three bits (GL_LESS = NEVER + 1, GL_EQUAL = + 2, GL_GREATER = + 4)."""
    if not fops.depth_test:
        return True, True, True
    f = fops.depth_func
    return (f & 1) != 0, (f & 2) != 0, (f & 4) != 0


@kernel(inline="always")
def depth_passes(bits, incoming, stored):
    less, equal, greater = bits
    return (less & (incoming < stored)) | (equal & (incoming == stored)) | (greater & (incoming > stored))


@kernel(inline="always")
def color_to_unorm8(c):
    """Colour float to 8 bits (as uint32) as llvmpipe converts: clamp to [0, 1] (NaN -> 0), scale
    by 255 in float32, round half to even; without branches."""
    c = np.float32(c)
    c = c if c > 0.0 else np.float32(0.0)
    c = c if c < 1.0 else np.float32(1.0)
    return np.uint32(np.rint(np.float32(c * np.float32(255.0))))


@kernel(inline="always")
def pack_rgba(r, g, b, a):
    """RGBA8 in one little-endian uint32, R in the low byte (the colour buffer's uint32 view)."""
    return (color_to_unorm8(r) | (color_to_unorm8(g) << 8) | (color_to_unorm8(b) << 16)
            | (color_to_unorm8(a) << 24))


@kernel(inline="always")
def depth_stage(depth, fops, x, y, z):
    """The depth test (and depth write) for a fragment at (x, y); False when it is discarded.

    Rasterizers run it before computing the fragment's colour, so a hidden fragment costs little.
    """
    if fops.depth_test:
        z24 = depth_to_fixed(z)
        if not depth_passes(depth_mask_bits(fops), z24, depth[y, x]):
            return False
        if fops.depth_mask:
            depth[y, x] = z24
    return True


@kernel(inline="always")
def write_fragment(color, depth, fops, x, y, z, r, g, b, a):
    """Run one fragment at pixel (x, y) with window depth z and colour (r, g, b, a) through the
    ops; `color` is the colour buffer viewed as one uint32 per pixel."""
    if depth_stage(depth, fops, x, y, z):
        color[y, x] = pack_rgba(r, g, b, a)
