"""Vertex stage: object coordinates -> clip coordinates, outcodes and window coordinates.

float32 throughout, as Mesa: the modelview-projection product is formed in float32 and every
position is multiplied by it in float32 (ffvertex_prog.c, draw's viewport/emit). Window
coordinates come back as float64 rows (x, y, z, 1/w) holding float32 values, except y: Mesa works
with y pointing down on a window-system surface (y_down = height - y), so y is computed in that
space and turned round exactly in float64; the rasterizers turn it back where they need Mesa's
rounding. The per-vertex loop is one numba kernel: a chain of numpy passes over small arrays
cost more than the rasterization of a small-triangle scene.

llvmpipe's draw module runs its vertex shaders with the CPU's denormals-are-zero and
flush-to-zero modes on (Mesa's C code, matrix products included, keeps denormals): a denormal
coordinate or matrix entry reads as 0 there and a product or sum below float32's smallest normal
comes out as 0 (measured: a vertex at x = 3.5e-39 under glScalef(1e38) lands at x = 0 in
llvmpipe's feedback, not at 0.35). The kernel flushes each input and each rounded result alike.
"""
import numpy as np
from numba import prange

from ..state.transform import multiply
from .clip import outcode
from .jit import kernel
from .parts import part_bounds, part_count

F0 = np.float32(0.0)
SMALLEST_NORMAL = np.float32(np.finfo(np.float32).tiny)     # 2^-126

PART_MIN = 2048     # vertices per part at least (a part costs a thread hand-off); smaller
                    # batches are transformed in one piece, without the parallel launch


def viewport_transform(viewport, depth_range, height: int):
    """Mesa's viewport scale and offset in its y-down window space, float32."""
    vx, vy, vw, vh = viewport
    near, far = depth_range
    scale = np.array([vw * 0.5, -vh * 0.5, (far - near) * 0.5], dtype=np.float32)
    offset = np.array([vx + vw * 0.5, height - (vy + vh * 0.5), (far + near) * 0.5], dtype=np.float32)
    return scale, offset


def transform(positions: np.ndarray, modelview, projection, viewport, depth_range, height: int):
    """Object positions (N, 2..4) float32 -> clip coordinates (N, 4) float32, window coordinates
    (N, 4) float64 (x, y, z, 1/w; see the module docstring) and outcodes (N,) int32 (clip.outcode)."""
    mvp = flush_denormals(multiply(projection, modelview)).astype(np.float64)
    scale, offset = viewport_transform(viewport, depth_range, height)
    n = positions.shape[0]
    clip = np.empty((n, 4), dtype=np.float32)
    win = np.empty((n, 4), dtype=np.float64)
    codes = np.empty(n, dtype=np.int32)
    kernel = _transform_parts if n >= 2 * PART_MIN else _transform
    kernel(np.ascontiguousarray(positions, dtype=np.float32), mvp, scale.astype(np.float64),
           offset.astype(np.float64), float(height), clip, win, codes)
    return clip, win, codes


def flush_denormals(values: np.ndarray) -> np.ndarray:
    """float32 values with every denormal replaced by a zero of its sign (the shader's
    denormals-are-zero mode reading them)."""
    values = np.asarray(values, dtype=np.float32)
    return np.where(np.abs(values) < SMALLEST_NORMAL, values * F0, values)


@kernel(inline="always")
def ftz(f):
    """f (float32) flushed to a zero of its sign when it is denormal."""
    return f * F0 if abs(f) < SMALLEST_NORMAL else f


@kernel(parallel=True)
def _transform_parts(positions, mvp, scale, offset, height, clip, win, codes):
    """_transform over consecutive parts of a large batch, side by side."""
    n = positions.shape[0]
    parts = part_count(n, PART_MIN)
    for part in prange(parts):
        lo, hi = part_bounds(n, parts, part)
        _transform(positions[lo:hi], mvp, scale, offset, height, clip[lo:hi], win[lo:hi], codes[lo:hi])


@kernel()
def _transform(positions, mvp, scale, offset, height, clip, win, codes):
    """Per vertex, as Mesa's fixed-function vertex program and llvmpipe's draw module compute it:
    clip = x*col0 + y*col1 + z*col2 + w*col3, each product and each sum rounded (ffvertex_prog.c's
    MUL/MAD form, not fused: checked against Mesa's feedback coordinates), 1/w, x/w as a product,
    then one fused multiply-add with the viewport scale and offset (draw_llvm.c). The float64
    product of two float32 values is exact, so each rounding to float32 is the only one; every
    input and result is flushed as the shader's denormal modes flush it (`mvp` already is)."""
    size = positions.shape[1]
    for i in range(positions.shape[0]):
        x = np.float64(ftz(positions[i, 0]))
        y = np.float64(ftz(positions[i, 1]))
        z = np.float64(ftz(positions[i, 2])) if size > 2 else 0.0
        w = np.float64(ftz(positions[i, 3])) if size > 3 else 1.0
        for r in range(4):
            c = ftz(np.float32(x * mvp[r, 0]))
            c = ftz(np.float32(ftz(np.float32(y * mvp[r, 1])) + c))
            c = ftz(np.float32(ftz(np.float32(z * mvp[r, 2])) + c))
            clip[i, r] = ftz(np.float32(ftz(np.float32(w * mvp[r, 3])) + c))
        codes[i] = outcode(clip[i])
        cw = clip[i, 3]
        inv_w = np.float32(1.0) / cw if cw != 0 else np.float32(np.inf)
        for c in range(3):
            ndc = np.float64(np.float32(clip[i, c] * inv_w))
            win[i, c] = np.float32(ndc * scale[c] + offset[c])
        win[i, 1] = height - win[i, 1]
        win[i, 3] = inv_w


def clipped_window(clip: np.ndarray, viewport, depth_range, height: int) -> np.ndarray:
    """Window coordinates (as transform's) of vertices made by clipping: Mesa's clipper computes
    them in C, x * (1/w) * scale + offset, rounding the product and the sum separately."""
    scale, offset = viewport_transform(viewport, depth_range, height)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        inv_w = np.float32(1.0) / clip[:, 3]
        down = (clip[:, :3] * inv_w[:, None]) * scale + offset
    win = np.empty((clip.shape[0], 4), dtype=np.float64)
    win[:, 0] = down[:, 0]
    win[:, 1] = height - down[:, 1].astype(np.float64)
    win[:, 2] = down[:, 2]
    win[:, 3] = inv_w
    return win
