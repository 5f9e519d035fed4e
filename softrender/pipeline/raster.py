"""Triangle rasterization as llvmpipe does it (lp_setup_tri.c, lp_rast_tri.c).

Coverage: vertex positions are snapped to 1/256 pixel (8 subpixel bits) and the edge functions are
evaluated exactly in 64-bit integers at pixel centres (x + 0.5, y + 0.5). A centre exactly on an
edge belongs to the triangle when that edge is a left edge or a bottom edge (GL window coordinates,
y up), so triangles sharing an edge never both or neither claim a pixel on it.

Attributes: plane equations built from the unsnapped window positions. Depth, which a depth test
compares bit for bit, is built and evaluated exactly as llvmpipe does it (float32 setup in its
y-down window space, fused multiply-adds per pixel); colour and 1/w planes are float64, within one
unit of llvmpipe's float32 ones. Depth is affine in window space; every varying is interpolated
perspective-correctly as v/w and 1/w, then divided.

The screen is cut into horizontal bands processed in parallel; each band walks every triangle in
submission order, so the depth test sees fragments in GL order, then colours each pixel once, from
the last triangle whose fragment passed there (see _raster_band).
"""
import numpy as np
from numba import prange

from .fragment import depth_mask_bits, depth_passes, depth_to_fixed, pack_rgba
from .jit import kernel
from .rounding import F1, FHALF, fma32_fast
from .parts import MAX_PARTS, part_bounds
from .scratch import scratch

SUBPIXEL = 256          # 8 subpixel bits
HALF = SUBPIXEL // 2    # pixel centre offset in subpixel units
N_BANDS = 8             # horizontal bands handed to the worker threads


@kernel(inline="always")
def _edge(xa, ya, xb, yb):
    """Edge a->b as E(px, py) = A*px + B*py + C over pixel indices, and its tie threshold.

    E > 0 on the interior side of a counter-clockwise triangle. Ties (E == 0) are inside only on
    left edges (going down) and bottom edges (horizontal, going right): threshold 0, else 1.
    """
    dx = xb - xa
    dy = yb - ya
    a = -SUBPIXEL * dy
    b = SUBPIXEL * dx
    c = dx * (HALF - ya) - dy * (HALF - xa)
    threshold = 0 if (dy < 0 or (dy == 0 and dx > 0)) else 1
    return a, b, c, threshold


@kernel(inline="always")
def _span(a, r, threshold, lo, hi):
    """Narrow [lo, hi] to the px where a*px + r >= threshold."""
    need = threshold - r
    if a > 0:
        first = -((-need) // a)       # ceil(need / a)
        if first > lo:
            lo = first
    elif a < 0:
        last = (-need) // (-a)        # floor(need / a) for negative a
        if last < hi:
            hi = last
    elif r < threshold:
        hi = lo - 1
    return lo, hi


@kernel(inline="always")
def _depth_plane(win, j0, j1, j2, height):
    """Window z as llvmpipe's triangle setup builds it (lp_state_setup.c), in float32 and in its
    y-down window space: the value at the origin and the gradients over pixel indices. Depth is
    evaluated exactly this way, because a depth test compares bits, not colours within a unit."""
    x0 = np.float32(win[j0, 0])
    y0 = np.float32(height - win[j0, 1])
    dx01 = x0 - np.float32(win[j1, 0])
    dy01 = y0 - np.float32(height - win[j1, 1])
    dx20 = np.float32(win[j2, 0]) - x0
    dy20 = np.float32(height - win[j2, 1]) - y0
    ooa = F1 / (dx01 * dy20 - dy01 * dx20)
    z0 = np.float32(win[j0, 2])
    dz01 = z0 - np.float32(win[j1, 2])
    dz20 = np.float32(win[j2, 2]) - z0
    dzdx = dz01 * (dy20 * ooa) - dz20 * (dy01 * ooa)
    dzdy = dz20 * (dx01 * ooa) - dz01 * (dx20 * ooa)
    return z0 - (dzdx * (x0 - FHALF) + dzdy * (y0 - FHALF)), dzdx, dzdy


# Per-triangle setup records: the rows it may cover (py_lo, py_hi; (0, -1) for none) in a table
# of their own, small enough to stay in cache while every band scans it; integers (columns and
# edges) and floats (attribute planes).
I_PX_LO, I_PX_HI, I_EDGES = 0, 1, 2   # edges: 3 x (a, b, c, t)
N_INT = I_EDGES + 12
# floats: x0, y0 (plane origin), z plane (origin value, d/dx, d/dy in llvmpipe's y-down space),
# 1/w plane and the colour planes (value at vertex 0, d/dx, d/dy)
F_X0, F_Y0, F_Z, F_Q = 0, 1, 2, 5
F_COLOR = 8
N_FLOAT = F_COLOR + 12


@kernel()
def _setup(tris, win, vary, persp, bounds, height, rows, ints, floats, first, last):
    """Coverage and plane equations of triangles first..last-1, once, before the bands share
    them out."""
    for t in range(first, last):
        rows[t, 0] = 0
        rows[t, 1] = -1
        i0 = tris[t, 0]
        i1 = tris[t, 1]
        i2 = tris[t, 2]
        x0 = win[i0, 0]
        y0 = win[i0, 1]
        x1 = win[i1, 0]
        y1 = win[i1, 1]
        x2 = win[i2, 0]
        y2 = win[i2, 1]
        if not (abs(x0) + abs(y0) + abs(x1) + abs(y1) + abs(x2) + abs(y2) < 1e9):
            continue   # NaN or absurd coordinates that clipping could not bound
        X0 = np.int64(round(x0 * SUBPIXEL))
        Y0 = np.int64(round(y0 * SUBPIXEL))
        X1 = np.int64(round(x1 * SUBPIXEL))
        Y1 = np.int64(round(y1 * SUBPIXEL))
        X2 = np.int64(round(x2 * SUBPIXEL))
        Y2 = np.int64(round(y2 * SUBPIXEL))
        area = (X1 - X0) * (Y2 - Y0) - (X2 - X0) * (Y1 - Y0)
        if area == 0:
            continue
        # llvmpipe sets a clockwise triangle up as (v1, v0, v2): that order decides its rounding.
        j0, j1 = (i1, i0) if area < 0 else (i0, i1)
        if area < 0:   # make it counter-clockwise for the edge functions
            X0, Y0, X1, Y1 = X1, Y1, X0, Y0
        # Pixel rows and columns whose centres can be inside.
        px_lo = max((min(X0, X1, X2) - HALF + SUBPIXEL - 1) // SUBPIXEL, bounds[0])
        px_hi = min((max(X0, X1, X2) - HALF) // SUBPIXEL, bounds[2] - 1)
        py_lo = max((min(Y0, Y1, Y2) - HALF + SUBPIXEL - 1) // SUBPIXEL, bounds[1])
        py_hi = min((max(Y0, Y1, Y2) - HALF) // SUBPIXEL, bounds[3] - 1)
        if px_lo > px_hi or py_lo > py_hi:
            continue
        ex1 = x1 - x0
        ey1 = y1 - y0
        ex2 = x2 - x0
        ey2 = y2 - y0
        det = ex1 * ey2 - ex2 * ey1
        if det == 0.0:
            continue
        rows[t, 0] = py_lo
        rows[t, 1] = py_hi
        ints[t, I_PX_LO] = px_lo
        ints[t, I_PX_HI] = px_hi
        e = I_EDGES
        ints[t, e], ints[t, e + 1], ints[t, e + 2], ints[t, e + 3] = _edge(X0, Y0, X1, Y1)
        ints[t, e + 4], ints[t, e + 5], ints[t, e + 6], ints[t, e + 7] = _edge(X1, Y1, X2, Y2)
        ints[t, e + 8], ints[t, e + 9], ints[t, e + 10], ints[t, e + 11] = _edge(X2, Y2, X0, Y0)

        floats[t, F_X0] = x0
        floats[t, F_Y0] = y0
        floats[t, F_Z], floats[t, F_Z + 1], floats[t, F_Z + 2] = _depth_plane(win, j0, j1, i2, height)
        # 1/w and colour planes in float64 from the unsnapped positions: within one unit of
        # llvmpipe's float32 planes.
        inv = 1.0 / det
        q0 = win[i0, 3] if persp else 1.0
        q1 = win[i1, 3] if persp else 1.0
        q2 = win[i2, 3] if persp else 1.0
        for j in range(-1, 4):
            if j < 0:
                v0, v1, v2, f = q0, q1, q2, F_Q
            else:
                v0, v1, v2, f = vary[i0, j] * q0, vary[i1, j] * q1, vary[i2, j] * q2, F_COLOR + 3 * j
            d1 = v1 - v0
            d2 = v2 - v0
            floats[t, f] = v0
            floats[t, f + 1] = (d1 * ey2 - d2 * ey1) * inv
            floats[t, f + 2] = (d2 * ex1 - d1 * ex2) * inv


@kernel()
def _raster_band(rows, ints, floats, persp, y_lo, y_hi, color, depth, fops, owner, base):
    """Rows y_lo..y_hi-1 of every triangle, in submission order, in two passes.

    First coverage and the depth test, which write depth and mark in `owner` each pixel's last
    triangle t whose fragment passed (as base + t: values below `base` are older draws'); then
    each marked pixel's colour from its triangle's planes, once. Only the last passing
    fragment's colour shows, because the colour a fragment writes depends neither on the colour
    under it nor on its own colour before the depth test; so a fragment drawn over costs no
    colour at all. (Blending, logic ops or the alpha test would need the one-pass order.)"""
    height = color.shape[0]
    width = color.shape[1]
    depth_bits = depth_mask_bits(fops)
    write_depth = (fops.depth_test != 0) & (fops.depth_mask != 0)
    zspan = np.empty(width + 1, dtype=np.uint32)          # one row's depths
    first = np.full(y_hi - y_lo, width, dtype=np.int64)   # each row's marked pixels lie in first..last
    last = np.full(y_hi - y_lo, -1, dtype=np.int64)
    for t in range(rows.shape[0]):
        if rows[t, 1] < y_lo or rows[t, 0] >= y_hi:
            continue
        e = I_EDGES
        a0, b0, c0, t0 = ints[t, e], ints[t, e + 1], ints[t, e + 2], ints[t, e + 3]
        a1, b1, c1, t1 = ints[t, e + 4], ints[t, e + 5], ints[t, e + 6], ints[t, e + 7]
        a2, b2, c2, t2 = ints[t, e + 8], ints[t, e + 9], ints[t, e + 10], ints[t, e + 11]
        zo = np.float32(floats[t, F_Z])
        zdx = np.float32(floats[t, F_Z + 1])
        zdy = np.float32(floats[t, F_Z + 2])
        for py in range(max(rows[t, 0], y_lo), min(rows[t, 1], y_hi - 1) + 1):
            lo, hi = _span(a0, b0 * py + c0, t0, ints[t, I_PX_LO], ints[t, I_PX_HI])
            lo, hi = _span(a1, b1 * py + c1, t1, lo, hi)
            lo, hi = _span(a2, b2 * py + c2, t2, lo, hi)
            if lo > hi:
                continue
            py_down = np.float32(height - 1 - py)
            drow = depth[py]
            orow = owner[py]
            # Depth for the whole span first: a loop without branches, which the compiler runs
            # several pixels at a time; then the depth test, pixel by pixel.
            for i in range(hi - lo + 1):
                zspan[i] = depth_to_fixed(
                    fma32_fast(zdy, py_down, fma32_fast(zdx, np.float32(lo + i), zo)))
            passed = False
            for px in range(lo, hi + 1):
                z24 = zspan[px - lo]
                if depth_passes(depth_bits, z24, drow[px]):
                    if write_depth:
                        drow[px] = z24
                    orow[px] = np.int32(base + t)
                    passed = True
            if passed:
                r = py - y_lo
                first[r] = min(first[r], lo)
                last[r] = max(last[r], hi)
    for r in range(y_hi - y_lo):
        py = y_lo + r
        orow = owner[py]
        crow = color[py]
        for px in range(first[r], last[r] + 1):
            t = orow[px] - base
            if t >= 0:
                crow[px] = _shade(floats, t, persp, px, py)


@kernel(inline="always")
def _shade(floats, t, persp, px, py):
    """Triangle t's colour at the centre of pixel (px, py), packed: its colour planes divided by
    its 1/w plane (perspective-correct)."""
    cx = px + 0.5 - floats[t, F_X0]
    cy = py + 0.5 - floats[t, F_Y0]
    c = F_COLOR
    w = 1.0 / ((floats[t, F_Q] + floats[t, F_Q + 2] * cy) + floats[t, F_Q + 1] * cx) if persp else 1.0
    return pack_rgba(((floats[t, c] + floats[t, c + 2] * cy) + floats[t, c + 1] * cx) * w,
                     ((floats[t, c + 3] + floats[t, c + 5] * cy) + floats[t, c + 4] * cx) * w,
                     ((floats[t, c + 6] + floats[t, c + 8] * cy) + floats[t, c + 7] * cx) * w,
                     ((floats[t, c + 9] + floats[t, c + 11] * cy) + floats[t, c + 10] * cx) * w)


MARK_MAX = int(np.iinfo(np.int32).max)    # marks are int32: past this the numbering restarts


class _Owners:
    """Per framebuffer size, the pixel -> last passing triangle marks of the band passes, kept
    between draws (clearing a full-window array for every draw would cost more than a small
    draw). Each draw numbers its triangles from a new base, so older marks read as none."""

    def __init__(self):
        self.marks: dict[tuple, np.ndarray] = {}
        self.next_base: dict[tuple, int] = {}

    def take(self, shape, n):
        if shape not in self.marks or self.next_base[shape] + n > MARK_MAX:
            self.marks[shape] = np.zeros(shape, dtype=np.int32)    # int32: half the memory traffic
            self.next_base[shape] = 1
        base = self.next_base[shape]
        self.next_base[shape] = base + n
        return self.marks[shape], base


_OWNERS = _Owners()


def raster_triangles(tris, win, vary, persp, bounds, color, depth, fops):
    """Rasterize triangles (indices into window positions `win` (N, 4: x, y, z, 1/w) and varyings
    `vary` (N, K), colour first) into the colour and depth buffers, within `bounds` (x0, y0, x1, y1)."""
    n = tris.shape[0]
    owner, base = _OWNERS.take(color.shape, n)
    _raster_triangles(tris, win, vary, persp, bounds, color, depth, fops, scratch("raster.rows", n, 2, np.int32),
                      scratch("raster.ints", n, N_INT, np.int64), scratch("raster.floats", n, N_FLOAT, np.float64),
                      owner, base)


# No loop fusion: the set-up loop and the band loop have the same trip count, and every band must
# see every triangle's set-up.
@kernel(parallel={"fusion": False})
def _raster_triangles(tris, win, vary, persp, bounds, color, depth, fops, rows, ints, floats, owner, base):
    n = tris.shape[0]
    for part in prange(MAX_PARTS):      # set-up in parallel too: a third of the time for small triangles
        first, last = part_bounds(n, MAX_PARTS, part)
        _setup(tris, win, vary, persp, bounds, color.shape[0], rows, ints, floats, first, last)
    height = bounds[3] - bounds[1]
    step = (height + N_BANDS - 1) // N_BANDS
    for band in prange(N_BANDS):
        y_lo = bounds[1] + band * step
        y_hi = min(y_lo + step, bounds[3])
        if y_lo < y_hi:
            _raster_band(rows, ints, floats, persp, y_lo, y_hi, color, depth, fops, owner, base)
