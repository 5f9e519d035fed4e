"""Triangle rasterization as llvmpipe does it (lp_setup_tri.c, lp_rast_tri.c).

Coverage: vertex positions are snapped to 1/256 pixel (8 subpixel bits) and the edge functions are
evaluated exactly in 64-bit integers at pixel centres (x + 0.5, y + 0.5). A centre exactly on an
edge belongs to the triangle when that edge is a left edge or a bottom edge (GL window coordinates,
y up), so triangles sharing an edge never both or neither claim a pixel on it.

Attributes: plane equations built from the unsnapped window positions, exactly as llvmpipe builds
and evaluates them (float32 setup in its y-down window space, fused multiply-adds per pixel), for
depth, 1/w, colour and the fog coordinate alike: a colour rounds to the same 8 bits as llvmpipe's
even where it lies on a rounding tie. Depth is affine in window space; every varying is
interpolated perspective-correctly as v/w and 1/w, then divided.

Culling (glCullFace) and the polygon offset of filled triangles happen here too, in set-up, as
llvmpipe does them: the facing is the sign of the snapped triangle's area, after clipping.

The screen is cut into horizontal bands processed in parallel; each band walks every triangle in
submission order, so the per-fragment operations see fragments in GL order. The band loop is
compiled once per fragment state key (fragment.FragmentKey), in one of two orders:
- two passes, while no fragment reads the colour under it or is discarded by its own colour:
  first coverage, stipple, stencil and depth for every triangle, marking each pixel's last
  passing triangle; then each marked pixel's colour, once. A fragment drawn over costs no colour.
- one pass, with blending, a logic op or the alpha test: every fragment is shaded as it comes
  and goes through the whole chain of fragment.py in GL's order.
"""
import numpy as np
from numba import prange

from .fragment import (FragmentKey, compare, depth_stencil, depth_to_fixed, fog_column, texcoord_column,
                       I_ALPHA_FUNC, I_ALPHA_REF, shade, write_color)
from .jit import kernel
from .phong import NO_LIGHTS, lit_fragment
from .rounding import F1, FHALF, fma32_fast
from .texture import T_FIRST, T_NEEDS_LOD, environment, level_of_detail, sample
from .parts import MAX_PARTS, part_bounds, workers
from .scratch import scratch

SUBPIXEL = 256          # 8 subpixel bits
HALF = SUBPIXEL // 2    # pixel centre offset in subpixel units
N_BANDS = 8             # horizontal bands handed to the worker threads
PARALLEL_MIN_PIXELS = 32768   # smaller draws run on the calling thread (a hand-off costs ~50 us)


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
def _plane(win, j0, j1, j2, height, a0, a1, a2):
    """The plane of an attribute with values a0, a1, a2 at vertices j0, j1, j2 as llvmpipe's
    triangle setup builds it (lp_state_setup.c), in float32 and in its y-down window space: the
    value at the origin and the gradients over pixel indices. Evaluated as llvmpipe's fragment
    shader does (fused multiply-adds, x first), it gives llvmpipe's values bit for bit."""
    x0 = np.float32(win[j0, 0])
    y0 = np.float32(height - win[j0, 1])
    dx01 = x0 - np.float32(win[j1, 0])
    dy01 = y0 - np.float32(height - win[j1, 1])
    dx20 = np.float32(win[j2, 0]) - x0
    dy20 = np.float32(height - win[j2, 1]) - y0
    ooa = F1 / (dx01 * dy20 - dy01 * dx20)
    a0 = np.float32(a0)
    da01 = a0 - np.float32(a1)
    da20 = np.float32(a2) - a0
    dadx = da01 * (dy20 * ooa) - da20 * (dy01 * ooa)
    dady = da20 * (dx01 * ooa) - da01 * (dx20 * ooa)
    return a0 - (dadx * (x0 - FHALF) + dady * (y0 - FHALF)), dadx, dady


@kernel(inline="always")
def _plane64(win, j0, j1, j2, height, a0, a1, a2):
    """_plane in float64 throughout (the context's color_planes="float64"): the same plane
    without llvmpipe's float32 rounding of each step."""
    x0 = win[j0, 0]
    y0 = height - win[j0, 1]
    dx01 = x0 - win[j1, 0]
    dy01 = y0 - (height - win[j1, 1])
    dx20 = win[j2, 0] - x0
    dy20 = (height - win[j2, 1]) - y0
    ooa = 1.0 / (dx01 * dy20 - dy01 * dx20)
    da01 = a0 - a1
    da20 = a2 - a0
    dadx = (da01 * dy20 - da20 * dy01) * ooa
    dady = (da20 * dx01 - da01 * dx20) * ooa
    return a0 - (dadx * (x0 - 0.5) + dady * (y0 - 0.5)), dadx, dady


@kernel(inline="always")
def _depth_plane(win, j0, j1, j2, height):
    """Window z's plane: depth, which a depth test compares bit for bit."""
    return _plane(win, j0, j1, j2, height, win[j0, 2], win[j1, 2], win[j2, 2])


@kernel(inline="always")
def _at(floats, f, px, py_down):
    """Plane f (origin value, d/dx, d/dy) at pixel (px, py_down) as llvmpipe evaluates it."""
    return fma32_fast(np.float32(floats[f + 2]), py_down,
                      fma32_fast(np.float32(floats[f + 1]), px, np.float32(floats[f])))


@kernel(inline="always")
def _at64(floats, f, px, py_down):
    """A _plane64 plane at pixel (px, py_down), in float64."""
    return floats[f] + floats[f + 1] * px + floats[f + 2] * py_down


# Per-triangle setup records: the rows it may cover (py_lo, py_hi; (0, -1) for none) in a table
# of their own, small enough to stay in cache while every band scans it; integers (columns and
# edges) and floats (attribute planes).
I_PX_LO, I_PX_HI, I_EDGES = 0, 1, 2   # edges: 3 x (a, b, c, t)
N_INT = I_EDGES + 12
# floats: x0, y0 (plane origin), z plane (origin value, d/dx, d/dy in llvmpipe's y-down space),
# 1/w plane, the polygon offset, the facing (1 counter-clockwise, -1 clockwise: Phong's two-sided
# lighting reads it), and the varying planes (value at vertex 0, d/dx, d/dy), one per column of
# pipeline/varyings.py's layout (the key says which columns there are)
F_X0, F_Y0, F_Z, F_Q, F_ZOFF, F_FACING = 0, 1, 2, 5, 8, 9
F_VARY = 10

# How varyings are interpolated (bits): PERSPECTIVE divides by the 1/w plane (1/w differs
# between vertices); FLAT keeps the colours constant over the triangle, as llvmpipe draws flat
# shading and an unlit current colour (measured: exact, no 1/w round trip): the primary colour,
# and the secondary colour too with FLAT_SECONDARY; the fog and texture coordinates stay smooth
PERSPECTIVE, FLAT, FLAT_SECONDARY = 1, 2, 4
# PLANES64: the primary colour's four planes in float64 (_plane64; the key's planes64 evaluates them)
PLANES64 = 8

# Culling: which signs of the snapped area are dropped (bit 1: counter-clockwise, 2: clockwise)
CULL_CCW, CULL_CW = 1, 2


@kernel(inline="always")
def _polygon_offset(win, i0, i1, i2, height, units, factor):
    """glPolygonOffset's depth offset as llvmpipe's triangle set-up computes it (lp_do_offset_tri):
    the slope max(|dz/dx|, |dz/dy|) from the cross product of two edges in its y-down float32
    window space, then units + slope * factor, each step rounded. The fragment shader adds it to
    every fragment's interpolated depth."""
    ex = np.float32(win[i0, 0]) - np.float32(win[i1, 0])
    ey = np.float32(height - win[i0, 1]) - np.float32(height - win[i1, 1])
    ez = np.float32(win[i0, 2]) - np.float32(win[i1, 2])
    fx = np.float32(win[i2, 0]) - np.float32(win[i0, 0])
    fy = np.float32(height - win[i2, 1]) - np.float32(height - win[i0, 1])
    fz = np.float32(win[i2, 2]) - np.float32(win[i0, 2])
    inv_det = np.float32(1.0) / np.float32(np.float32(ex * fy) - np.float32(ey * fx))
    dzdx = abs(np.float32(np.float32(np.float32(ey * fz) - np.float32(ez * fy)) * inv_det))
    dzdy = abs(np.float32(np.float32(np.float32(ez * fx) - np.float32(ex * fz)) * inv_det))
    slope = dzdx if dzdx > dzdy or dzdy != dzdy else dzdy     # an unordered compare, as LLVM's UGT
    return np.float32(units + np.float32(slope * factor))


@kernel()
def _setup(tris, win, vary, interp, bounds, height, cull, offset, rows, ints, floats, first, last):
    """Coverage and plane equations of triangles first..last-1, once, before the bands share
    them out. `offset`: (units, factor) of the polygon offset, or an empty array."""
    n_vary = vary.shape[1]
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
        if area == 0 or (cull & (CULL_CCW if area > 0 else CULL_CW)):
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
        floats[t, F_FACING] = 1.0 if area > 0 else -1.0
        floats[t, F_Z], floats[t, F_Z + 1], floats[t, F_Z + 2] = _depth_plane(win, j0, j1, i2, height)
        floats[t, F_ZOFF] = _polygon_offset(win, j0, j1, i2, height, offset[0], offset[1]) if len(offset) else 0.0
        # 1/w and varying planes as llvmpipe's: float32, varyings times 1/w at each vertex
        perspective = interp & PERSPECTIVE
        q0 = np.float32(win[i0, 3]) if perspective else F1
        q1 = np.float32(win[i1, 3]) if perspective else F1
        q2 = np.float32(win[i2, 3]) if perspective else F1
        qj0, qj1 = (q1, q0) if area < 0 else (q0, q1)
        floats[t, F_Q], floats[t, F_Q + 1], floats[t, F_Q + 2] = _plane(win, j0, j1, i2, height, qj0, qj1, q2)
        n_flat = (7 if interp & FLAT_SECONDARY else 4) if interp & FLAT else 0
        n_double = 4 if interp & PLANES64 else 0
        for j in range(n_vary):
            f = F_VARY + 3 * j
            if j < n_flat:     # llvmpipe's constant coefficients: no 1/w round trip
                floats[t, f], floats[t, f + 1], floats[t, f + 2] = np.float32(vary[j0, j]), 0.0, 0.0
                continue
            if j < n_double:
                floats[t, f], floats[t, f + 1], floats[t, f + 2] = _plane64(
                    win, j0, j1, i2, height, np.float64(vary[j0, j]) * qj0, np.float64(vary[j1, j]) * qj1,
                    np.float64(vary[i2, j]) * q2)
                continue
            floats[t, f], floats[t, f + 1], floats[t, f + 2] = _plane(
                win, j0, j1, i2, height, np.float32(vary[j0, j]) * qj0, np.float32(vary[j1, j]) * qj1,
                np.float32(vary[i2, j]) * q2)


@kernel(parallel=True)
def _setup_all(tris, win, vary, interp, bounds, height, cull, offset, rows, ints, floats):
    n = tris.shape[0]
    for part in prange(MAX_PARTS):      # set-up in parallel: a third of the time for small triangles
        first, last = part_bounds(n, MAX_PARTS, part)
        _setup(tris, win, vary, interp, bounds, height, cull, offset, rows, ints, floats, first, last)


@kernel(inline="always")
def _colour(key, ft, f, interp, x, y, wc):
    """Colour plane f at pixel (x, y) times wc: llvmpipe's float32 evaluation, or the float64
    plane of the key's planes64 (flat colours are constants either way)."""
    if key.planes64 and not interp & FLAT:
        return np.float32(_at64(ft, f, x, y) * wc)
    return np.float32(_at(ft, f, x, y) * wc)


@kernel(inline="always")
def _varyings(key, floats, t, interp, px, py_down):
    """Triangle t's colour and fog coordinate at the centre of pixel px of row py_down (counted
    from the top), as llvmpipe's fragment shader interpolates them: each varying's plane (of
    v/w) times 1 / (the 1/w plane)."""
    x = np.float32(px)
    y = np.float32(py_down)
    ft = floats[t]
    w = F1 / _at(ft, F_Q, x, y) if interp & PERSPECTIVE else F1
    wc = F1 if interp & FLAT else w
    c = F_VARY
    r = _colour(key, ft, c, interp, x, y, wc)
    g = _colour(key, ft, c + 3, interp, x, y, wc)
    b = _colour(key, ft, c + 6, interp, x, y, wc)
    a = _colour(key, ft, c + 9, interp, x, y, wc)
    fogc = np.float32(_at(ft, F_VARY + 3 * fog_column(key), x, y) * w) if key.fog else np.float32(0.0)
    return r, g, b, a, fogc


@kernel(inline="always")
def _lit(floats, t, interp, px, py_down, r, g, b, a, lights):
    """Phong: the lit colour and separate specular of triangle t's fragment, from its
    interpolated colour (r, g, b, a), normal and eye position (pipeline/phong.py)."""
    x = np.float32(px)
    y = np.float32(py_down)
    ft = floats[t]
    w = F1 / _at(ft, F_Q, x, y) if interp & PERSPECTIVE else F1
    c = F_VARY + 12
    return lit_fragment(np.float32(_at(ft, c, x, y) * w), np.float32(_at(ft, c + 3, x, y) * w),
                        np.float32(_at(ft, c + 6, x, y) * w), np.float32(_at(ft, c + 9, x, y) * w),
                        np.float32(_at(ft, c + 12, x, y) * w), np.float32(_at(ft, c + 15, x, y) * w),
                        r, g, b, a, ft[F_FACING] > 0.0, lights[0], lights[1], lights[2], lights[3],
                        lights[4])


@kernel(inline="always")
def _texcoord(ft, c, interp, x, y):
    """(s/q, t/q, r/q) from the planes of (s, t, r, q) starting at float c, at pixel (x, y):
    perspective-correct, then multiplied by 1/q, as Mesa lowers TXP."""
    w = F1 / _at(ft, F_Q, x, y) if interp & PERSPECTIVE else F1
    s = np.float32(_at(ft, c, x, y) * w)
    t = np.float32(_at(ft, c + 3, x, y) * w)
    r = np.float32(_at(ft, c + 6, x, y) * w)
    q = np.float32(_at(ft, c + 9, x, y) * w)
    rq = np.float32(F1 / q)
    return np.float32(s * rq), np.float32(t * rq), np.float32(r * rq)


@kernel(inline="always")
def _quad_lod(ft, c, interp, ti, tf, qx, qy):
    """level_of_detail of the quad whose top-left pixel is (qx, qy): the differences of the
    coordinates to its right and lower neighbours."""
    s0, t0, r0 = _texcoord(ft, c, interp, qx, qy)
    s1, t1, r1 = _texcoord(ft, c, interp, qx + F1, qy)
    s2, t2, r2 = _texcoord(ft, c, interp, qx, qy + F1)
    return level_of_detail(ti, tf, np.float32(s1 - s0), np.float32(t1 - t0), np.float32(r1 - r0),
                           np.float32(s2 - s0), np.float32(t2 - t0), np.float32(r2 - r0))


@kernel()
def _textured(key, floats, t, interp, px, py_down, r, g, b, a, tex_ints, tex_floats, texels, work, lods):
    """The colour after texturing and the colour sum for triangle t's fragment at (px, py_down):
    each unit sampled at its coordinates, its level of detail from the 2x2 quad (aligned in
    llvmpipe's y-down space) that holds the pixel, then the environments unit after unit.
    `lods` (units, 7) keeps each unit's last quad (triangle, x, y) and its level of detail: the
    next pixel of a row is mostly in the same quad.
    Not inlined: one compiled function serves every key's band loop (the key arrives as values
    here), so a new key costs no recompilation of the sampler; its helpers are inlined in it."""
    ft = floats[t]
    x = np.float32(px)
    y = np.float32(py_down)
    qx = np.float32(px & ~1)
    qy = np.float32(py_down & ~1)
    for slot in range(key.texture):
        ti = tex_ints[slot]
        tf = tex_floats[slot]
        c = F_VARY + 3 * (texcoord_column(key) + 4 * slot)
        s, tc, rc = _texcoord(ft, c, interp, x, y)
        level0 = level1 = ti[T_FIRST]
        frac = np.float32(0.0)
        minified = False
        if key.tex_lod and ti[T_NEEDS_LOD]:
            cached = lods[slot]
            if cached[0] == t and cached[1] == qx and cached[2] == qy:
                level0, level1, frac, minified = (np.int64(cached[3]), np.int64(cached[4]),
                                                  np.float32(cached[5]), cached[6] != 0.0)
            else:
                level0, level1, frac, minified = _quad_lod(ft, c, interp, ti, tf, qx, qy)
                cached[0], cached[1], cached[2] = t, qx, qy
                cached[3], cached[4], cached[5], cached[6] = level0, level1, frac, 1.0 if minified else 0.0
        work[slot, 0], work[slot, 1], work[slot, 2], work[slot, 3] = sample(
            ti, tf, texels, s, tc, rc, level0, level1, frac, minified)
    r, g, b, a = environment(tex_ints, tex_floats, work, key.texture, r, g, b, a)
    if key.color_sum:
        wc = F1 if interp & FLAT else (F1 / _at(ft, F_Q, x, y) if interp & PERSPECTIVE else F1)
        r = np.float32(r + np.float32(_at(ft, F_VARY + 12, x, y) * wc))
        g = np.float32(g + np.float32(_at(ft, F_VARY + 15, x, y) * wc))
        b = np.float32(b + np.float32(_at(ft, F_VARY + 18, x, y) * wc))
    return r, g, b, a


@kernel(inline="always")
def _depth_span(zspan, floats, t, py_down, lo, hi):
    """Triangle t's depth for a whole span first (with the polygon offset, 0 without): a loop
    without branches, which the compiler runs several pixels at a time."""
    zo = np.float32(floats[t, F_Z])
    zdx = np.float32(floats[t, F_Z + 1])
    zdy = np.float32(floats[t, F_Z + 2])
    zoff = np.float32(floats[t, F_ZOFF])
    for i in range(hi - lo + 1):
        z = fma32_fast(zdy, py_down, fma32_fast(zdx, np.float32(lo + i), zo))
        zspan[i] = depth_to_fixed(np.float32(z + zoff))


@kernel(inline="always")
def _row_span(ints, t, py):
    e = I_EDGES
    lo, hi = _span(ints[t, e], ints[t, e + 1] * py + ints[t, e + 2], ints[t, e + 3], ints[t, I_PX_LO], ints[t, I_PX_HI])
    lo, hi = _span(ints[t, e + 4], ints[t, e + 5] * py + ints[t, e + 6], ints[t, e + 7], lo, hi)
    return _span(ints[t, e + 8], ints[t, e + 9] * py + ints[t, e + 10], ints[t, e + 11], lo, hi)


def _band_kernel(key: FragmentKey):
    """The band loop compiled for one fragment key, in the order the key needs (cached on disk
    per key: numba keys a closure's cache entry by the values it closes over, plain ints here).

    The loops are the closures' own bodies, and every test of an operation that has a helper of
    its own reads a closed-over int (texture, stipple_on, tests, alpha_test): numba prunes such a
    branch before it inlines or types anything, so an operation the key leaves out is not in the
    compiled loop at all and costs no compile time either (the sampler is a large function:
    typing it for every untextured key cost 3-5 s each). The loops are not inline helpers called
    by the closures for the same reason: numba's inliner copies a callee's IR block by block with
    its whole scope, and the band loop is the largest IR there is (9 s of every variant's 15)."""
    (depth_test, depth_write, stencil_on, alpha_test, fog, blend, logic, color_write, stipple_on,
     texture, tex_lod, csum, phong, planes64) = (int(v) for v in key)
    tests = int(depth_test or stencil_on)

    @kernel(nogil=True)
    def one_pass(rows, ints, floats, interp, y_lo, y_hi, color, depth, stencil, owner, base, ivals, fvals, stipple,
                 tex_ints, tex_floats, texels, lights):
        """Rows y_lo..y_hi-1 of every triangle, in submission order, each fragment shaded and
        taken through the whole chain as it comes: alpha test, stencil and depth, blend or logic
        op, mask."""
        k = FragmentKey(depth_test, depth_write, stencil_on, alpha_test, fog, blend, logic,
                        color_write, stipple_on, texture, tex_lod, csum, phong, planes64)
        height = color.shape[0]
        width = color.shape[1]
        zspan = np.empty(width + 1, dtype=np.uint32)
        work = np.empty((texture + 3, 4), dtype=np.float32)
        lods = np.full((texture, 7), -1.0)
        for t in range(rows.shape[0]):
            if rows[t, 1] < y_lo or rows[t, 0] >= y_hi:
                continue
            for py in range(max(rows[t, 0], y_lo), min(rows[t, 1], y_hi - 1) + 1):
                lo, hi = _row_span(ints, t, py)
                if lo > hi:
                    continue
                if tests:
                    _depth_span(zspan, floats, t, np.float32(height - 1 - py), lo, hi)
                for px in range(lo, hi + 1):
                    if stipple_on:
                        if not stipple[py & 31, px & 31]:
                            continue
                    cr, cg, cb, ca, fogc = _varyings(k, floats, t, interp, px, height - 1 - py)
                    if phong:
                        cr, cg, cb, ca, sr, sg, sb = _lit(floats, t, interp, px, height - 1 - py, cr, cg, cb,
                                                          ca, lights)
                    if texture:
                        cr, cg, cb, ca = _textured(k, floats, t, interp, px, height - 1 - py, cr, cg, cb, ca,
                                                   tex_ints, tex_floats, texels, work, lods)
                    if phong:       # the colour sum, after texturing
                        cr, cg, cb = cr + sr, cg + sg, cb + sb
                    packed = shade(k, fvals, cr, cg, cb, ca, fogc)
                    if alpha_test:
                        if not compare(ivals[I_ALPHA_FUNC], np.int64(packed >> 24), ivals[I_ALPHA_REF]):
                            continue
                    if tests:
                        if not depth_stencil(k, depth, stencil, ivals, px, py, zspan[px - lo]):
                            continue
                    write_color(k, color, ivals, px, py, packed)

    @kernel(nogil=True)
    def two_pass(rows, ints, floats, interp, y_lo, y_hi, color, depth, stencil, owner, base, ivals, fvals, stipple,
                 tex_ints, tex_floats, texels, lights):
        """Rows y_lo..y_hi-1 of every triangle, in submission order, in two passes: coverage,
        stipple, stencil and depth, marking in `owner` each pixel's last triangle t whose
        fragment passed (as base + t: values below `base` are older draws'); then each marked
        pixel's colour from its triangle's planes, once. Right because a fragment's colour here
        depends neither on the colour under it nor decides whether the fragment survives."""
        k = FragmentKey(depth_test, depth_write, stencil_on, alpha_test, fog, blend, logic,
                        color_write, stipple_on, texture, tex_lod, csum, phong, planes64)
        height = color.shape[0]
        width = color.shape[1]
        zspan = np.empty(width + 1, dtype=np.uint32)
        first = np.full(y_hi - y_lo, width, dtype=np.int64)   # each row's marked pixels lie in first..last
        last = np.full(y_hi - y_lo, -1, dtype=np.int64)
        for t in range(rows.shape[0]):
            if rows[t, 1] < y_lo or rows[t, 0] >= y_hi:
                continue
            for py in range(max(rows[t, 0], y_lo), min(rows[t, 1], y_hi - 1) + 1):
                lo, hi = _row_span(ints, t, py)
                if lo > hi:
                    continue
                orow = owner[py]
                if tests:
                    _depth_span(zspan, floats, t, np.float32(height - 1 - py), lo, hi)
                passed = False
                for px in range(lo, hi + 1):
                    if stipple_on:
                        if not stipple[py & 31, px & 31]:
                            continue
                    if tests:
                        if not depth_stencil(k, depth, stencil, ivals, px, py, zspan[px - lo]):
                            continue
                    orow[px] = np.int32(base + t)
                    passed = True
                if passed:
                    r = py - y_lo
                    first[r] = min(first[r], lo)
                    last[r] = max(last[r], hi)
        if color_write == 0:
            return
        work = np.empty((texture + 3, 4), dtype=np.float32)
        lods = np.full((texture, 7), -1.0)
        for r in range(y_hi - y_lo):
            py = y_lo + r
            orow = owner[py]
            for px in range(first[r], last[r] + 1):
                t = orow[px] - base
                if t >= 0:
                    cr, cg, cb, ca, fogc = _varyings(k, floats, t, interp, px, height - 1 - py)
                    if phong:
                        cr, cg, cb, ca, sr, sg, sb = _lit(floats, t, interp, px, height - 1 - py, cr, cg, cb,
                                                          ca, lights)
                    if texture:
                        cr, cg, cb, ca = _textured(k, floats, t, interp, px, height - 1 - py, cr, cg, cb, ca,
                                                   tex_ints, tex_floats, texels, work, lods)
                    if phong:       # the colour sum, after texturing
                        cr, cg, cb = cr + sr, cg + sg, cb + sb
                    write_color(k, color, ivals, px, py, shade(k, fvals, cr, cg, cb, ca, fogc))

    return one_pass if key.one_pass else two_pass


MAX_VARIANTS = 64      # compiled band kernels kept per process (least recently used dropped)
_variants: dict = {}


def band_kernel(key: FragmentKey):
    found = _variants.pop(key, None)
    if found is None:
        found = _band_kernel(key)
        if len(_variants) >= MAX_VARIANTS:
            _variants.pop(next(iter(_variants)))
    _variants[key] = found       # most recently used last
    return found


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
NO_OFFSET = np.zeros(0, dtype=np.float32)


def raster_triangles(tris, win, vary, persp, bounds, fb, fragment, stipple, cull=0, offset=NO_OFFSET,
                     flat=False, lights=NO_LIGHTS):
    """Rasterize triangles (indices into window positions `win` (N, 4: x, y, z, 1/w) and varyings
    `vary` (N, K): the columns of pipeline/varyings.py's layout) into the framebuffer `fb`
    within `bounds` (x0, y0, x1, y1). `fragment`: (key, ivals, fvals, texture) of
    fragment.fragment_state;
    `stipple`: the 32x32 polygon stipple mask; `cull`: CULL_* bits; `offset`: the polygon offset
    (units in depth-buffer units scaled to [0, 1], factor) as float32, or empty; `flat`: every
    vertex holds its triangle's colour (flat shading, or an unlit current colour); `lights`: the
    per-pixel lighting's parameters (phong.light_parameters) while the key has Phong."""
    key, ivals, fvals, tex = fragment
    n = tris.shape[0]
    rows = scratch("raster.rows", n, 2, np.int32)
    ints = scratch("raster.ints", n, N_INT, np.int64)
    floats = scratch("raster.floats", n, F_VARY + 3 * vary.shape[1], np.float64)
    interp = ((PERSPECTIVE if persp else 0) | (FLAT if flat else 0) | (FLAT_SECONDARY if key.color_sum else 0)
              | (PLANES64 if key.planes64 else 0))
    _setup_all(tris, win, vary, interp, bounds, fb.height, cull, offset, rows, ints, floats)
    owner, base = _OWNERS.take(fb.color32.shape, n) if not key.one_pass else (_NO_OWNER, 0)
    band = band_kernel(key)
    args = (rows, ints, floats, interp)
    buffers = (fb.color32, fb.depth, fb.stencil, owner, base, ivals, fvals, stipple) + tex.arrays + (lights,)
    y0, y1 = int(bounds[1]), int(bounds[3])
    if _covered_estimate(rows, ints) < PARALLEL_MIN_PIXELS:
        band(*args, y0, y1, *buffers)
        return
    step = -(-(y1 - y0) // N_BANDS)
    list(workers().map(lambda y_lo: band(*args, y_lo, min(y_lo + step, y1), *buffers),
                       range(y0, y1, step)))


def _covered_estimate(rows, ints) -> int:
    """The pixels of the triangles' bounding boxes: whether bands on several threads pay."""
    heights = rows[:, 1].astype(np.int64) - rows[:, 0] + 1
    widths = ints[:, I_PX_HI] - ints[:, I_PX_LO] + 1
    return int(np.dot(heights, np.where(heights > 0, widths, 0)))


_NO_OWNER = np.zeros((1, 1), dtype=np.int32)
