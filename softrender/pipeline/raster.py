"""Triangle rasterization as llvmpipe does it (lp_setup_tri.c, lp_rast_tri.c).

Coverage: vertex positions are snapped to 1/256 pixel (8 subpixel bits) and the edge functions are
evaluated exactly in 64-bit integers at pixel centres (x + 0.5, y + 0.5). A centre exactly on an
edge belongs to the triangle when that edge is a left edge or a bottom edge (GL window coordinates,
y up), so triangles sharing an edge never both or neither claim a pixel on it.

Attributes: plane equations built from the unsnapped window positions. Depth is affine in window
space; every varying is interpolated perspective-correctly as v/w and 1/w, then divided.

The screen is cut into horizontal bands processed in parallel; each band walks every triangle in
submission order, so the depth test and later per-fragment operations see fragments in GL order.
"""
import numpy as np
from numba import njit, prange

from .fragment import color_stage, depth_stage
from .rounding import F1, FHALF, fma32_fast

SUBPIXEL = 256          # 8 subpixel bits
HALF = SUBPIXEL // 2    # pixel centre offset in subpixel units
N_BANDS = 8             # horizontal bands handed to the worker threads


@njit(cache=True, inline="always")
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


@njit(cache=True, inline="always")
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


@njit(cache=True, inline="always")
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


@njit(cache=True)
def _raster_band(tris, win, vary, persp, y_lo, y_hi, bounds, color, depth, fops):
    k = vary.shape[1]
    height = color.shape[0]
    f0 = np.empty(k)
    fdx = np.empty(k)
    fdy = np.empty(k)
    for t in range(tris.shape[0]):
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
        py_lo = max((min(Y0, Y1, Y2) - HALF + SUBPIXEL - 1) // SUBPIXEL, bounds[1], y_lo)
        py_hi = min((max(Y0, Y1, Y2) - HALF) // SUBPIXEL, bounds[3] - 1, y_hi - 1)
        if px_lo > px_hi or py_lo > py_hi:
            continue
        a0, b0, c0, t0 = _edge(X0, Y0, X1, Y1)
        a1, b1, c1, t1 = _edge(X1, Y1, X2, Y2)
        a2, b2, c2, t2 = _edge(X2, Y2, X0, Y0)

        # Colour (and 1/w) planes in float64 from the unsnapped positions, stepped along each span:
        # within one unit of llvmpipe's float32 planes, and much cheaper per pixel.
        x0 = win[i0, 0]
        y0 = win[i0, 1]
        ex1 = win[i1, 0] - x0
        ey1 = win[i1, 1] - y0
        ex2 = win[i2, 0] - x0
        ey2 = win[i2, 1] - y0
        det = ex1 * ey2 - ex2 * ey1
        if det == 0.0:
            continue
        inv = 1.0 / det
        zo, zdx, zdy = _depth_plane(win, j0, j1, i2, height)
        q0 = win[i0, 3] if persp else 1.0
        q1 = win[i1, 3] if persp else 1.0
        q2 = win[i2, 3] if persp else 1.0
        dq1 = q1 - q0
        dq2 = q2 - q0
        qdx = (dq1 * ey2 - dq2 * ey1) * inv
        qdy = (dq2 * ex1 - dq1 * ex2) * inv
        for j in range(k):
            v0 = vary[i0, j] * q0
            d1 = vary[i1, j] * q1 - v0
            d2 = vary[i2, j] * q2 - v0
            f0[j] = v0
            fdx[j] = (d1 * ey2 - d2 * ey1) * inv
            fdy[j] = (d2 * ex1 - d1 * ex2) * inv

        # Colour gradients as scalars: the per-pixel loop below is the hot path.
        r0, g0, b0_, a0_ = f0[0], f0[1], f0[2], f0[3]
        rdx, gdx, bdx, adx = fdx[0], fdx[1], fdx[2], fdx[3]
        rdy, gdy, bdy, ady = fdy[0], fdy[1], fdy[2], fdy[3]
        for py in range(py_lo, py_hi + 1):
            lo, hi = _span(a0, b0 * py + c0, t0, px_lo, px_hi)
            lo, hi = _span(a1, b1 * py + c1, t1, lo, hi)
            lo, hi = _span(a2, b2 * py + c2, t2, lo, hi)
            if lo > hi:
                continue
            cy = py + 0.5 - y0
            cx = lo + 0.5 - x0
            py_down = np.float32(height - 1 - py)
            q = q0 + qdx * cx + qdy * cy
            r = r0 + rdx * cx + rdy * cy
            g = g0 + gdx * cx + gdy * cy
            b = b0_ + bdx * cx + bdy * cy
            a = a0_ + adx * cx + ady * cy
            for px in range(lo, hi + 1):
                z = fma32_fast(zdy, py_down, fma32_fast(zdx, np.float32(px), zo))
                if depth_stage(depth, fops, px, py, z):
                    w = 1.0 / q if persp else 1.0
                    color_stage(color, fops, px, py, r * w, g * w, b * w, a * w)
                q += qdx
                r += rdx
                g += gdx
                b += bdx
                a += adx


@njit(cache=True, parallel=True)
def raster_triangles(tris, win, vary, persp, bounds, color, depth, fops):
    """Rasterize triangles (indices into window positions `win` (N, 4: x, y, z, 1/w) and varyings
    `vary` (N, K), colour first) into the colour and depth buffers, within `bounds` (x0, y0, x1, y1)."""
    win = win.astype(np.float64)     # the setup arithmetic below is float64
    height = bounds[3] - bounds[1]
    step = (height + N_BANDS - 1) // N_BANDS
    for band in prange(N_BANDS):
        y_lo = bounds[1] + band * step
        y_hi = min(y_lo + step, bounds[3])
        if y_lo < y_hi:
            _raster_band(tris, win, vary, persp, y_lo, y_hi, bounds, color, depth, fops)
