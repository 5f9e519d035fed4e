"""Non-antialiased, non-sprite GL points, rasterized as llvmpipe does (lp_setup_point.c).

llvmpipe draws a GL 1.x point (no GL_POINT_SPRITE, no multisampling) with the "legacy" rules of
OpenGL 2.1, section 3.4 (Basic Point Rasterization): a square of whole pixels.

* Size: the point size in 1/256 pixel, plus 127/256, truncated to whole pixels, at least 1:
  0.3 -> 1, 1.49 -> 1, 2.0 -> 2, 4.5 -> 4 (exact halves round down), 4.51 -> 5.
* Position, odd size n: the pixel containing the vertex, (n - 1) / 2 pixels either side.
  Even size n: the pixel corner nearest the vertex, n / 2 pixels either side of it.
  "Containing" follows the fill rule on pixel boundaries: a vertex at (2.0, 2.0) lands on pixel
  (2, 2) (x = 2.0 belongs to the pixel on its right, y = 2.0 to the pixel above it).
* Colour and depth are the vertex's own, constant over the square (the colour makes llvmpipe's
  perspective round trip, (c * q) * (1 / q) in float32 with q = 1/w_clip).
* The square is cut to the framebuffer and the scissor rectangle only: llvmpipe does not cut it
  to the viewport, so a wide point near the viewport's edge spills out of it. A point whose
  centre lies outside the view volume was already removed by clipping, even if its square would
  overlap the viewport.

Window coordinates: llvmpipe rounds in Gallium's window space, where y grows downwards for a
window-system surface (OSMesa, EGL pbuffer): y_gallium = H - y_gl with H the framebuffer height,
float32. y_down=0 gives the unflipped rules of a GL framebuffer object.
"""
import numpy as np

from .fragment import fog_column, texcoord_column, write_fragment
from .jit import kernel
from .rounding import F0, F1, FHALF, FIXED_ONE, FIXED_ORDER, fma32, snap
from .texture import texture_constant

MAX_POINT_SIZE = np.float32(255.0)   # llvmpipe's GL_ALIASED_POINT_SIZE_RANGE upper end


@kernel(inline="always")
def point_pixels(size):
    """The side of the square, in whole pixels, for GL point size `size`."""
    s = np.float32(size)
    if s > MAX_POINT_SIZE:
        s = MAX_POINT_SIZE
    fixed = (snap(s) + FIXED_ONE // 2 - 1) & ~np.int64(FIXED_ONE - 1)
    if fixed < FIXED_ONE:
        fixed = FIXED_ONE
    return fixed >> FIXED_ORDER


@kernel(inline="always")
def point_origin(v, n, adj):
    """First pixel (lowest index) of an n-pixel square centred on coordinate v (float32)."""
    f = snap(v) - adj
    if n == 1:
        return f >> FIXED_ORDER
    if n & 1:
        return (f >> FIXED_ORDER) - (n - 1) // 2
    return ((f + FIXED_ONE // 2) >> FIXED_ORDER) - n // 2


def point_sizes(state, positions, modelview) -> np.ndarray:
    """The point size as Mesa's fixed-function vertex program and state tracker give it: one size
    for all points, CLAMP(size, GL_POINT_SIZE_MIN, GL_POINT_SIZE_MAX), unless the distance
    attenuation (a, b, c) differs from (1, 0, 0); then per vertex, in float32 (ffvertex_prog.c
    build_pointsize): d = |z_eye|, size / sqrt(|a + d (b + d c)|) clamped to
    [max(MIN, 1), min(MAX, 255)] (the implementation's point size range), after the size
    itself: (N + 1,) float32 (raster_points' sizes)."""
    size = np.float32(state.point_size)
    lo = np.float32(state.point.size_min[0])
    hi = np.float32(state.point.size_max[0])
    a, b, c = (np.float32(v) for v in state.point.distance_attenuation)
    if (a, b, c) == (1.0, 0.0, 0.0):
        return np.array([lo if size < lo else hi if size > hi else size], np.float32)
    lo = lo if lo >= 1.0 else np.float32(1.0)
    hi = hi if hi <= MAX_POINT_SIZE else MAX_POINT_SIZE
    return _attenuated_sizes(np.ascontiguousarray(positions, dtype=np.float32),
                             np.asarray(modelview, np.float32)[2].copy(), a, b, c, size, lo, hi)


@kernel()
def _attenuated_sizes(positions, row, a, b, c, size, lo, hi):
    """Per vertex: eye z as the vertex program's MUL/MAD chain (each step rounded), then the
    attenuated, clamped size; out[v + 1] for vertex v."""
    n = positions.shape[0]
    out = np.empty(n + 1, np.float32)
    out[0] = size
    dims = positions.shape[1]
    for v in range(n):
        z = np.float32(positions[v, 0] * row[0])
        z = np.float32(z + np.float32(positions[v, 1] * row[1]))
        if dims > 2:
            z = np.float32(z + np.float32(positions[v, 2] * row[2]))
        w = positions[v, 3] if dims > 3 else np.float32(1.0)
        z = np.float32(z + np.float32(w * row[3]))
        d = np.float32(abs(z))
        f = np.float32(np.float32(d * c) + b)
        f = np.float32(np.float32(d * f) + a)
        s = np.float32(np.float32(F1 / np.float32(np.sqrt(np.float32(abs(f))))) * size)
        s = s if s >= lo else lo         # MAX, MIN: a NaN size comes out as the bound
        s = s if s <= hi else hi
        out[v + 1] = s
    return out


@kernel(inline="always")
def triangle_plane(x0, y0, a0, x1, y1, a1, x2, y2, a2):
    """An attribute plane as llvmpipe's triangle setup builds it (lp_state_setup.c), float32: the
    value at pixel index (0, 0) and the gradients over pixel indices, from the corners in the
    set-up order."""
    dx01 = np.float32(x0 - x1)
    dy01 = np.float32(y0 - y1)
    dx20 = np.float32(x2 - x0)
    dy20 = np.float32(y2 - y0)
    ooa = np.float32(F1 / np.float32(np.float32(dx01 * dy20) - np.float32(dy01 * dx20)))
    da01 = np.float32(a0 - a1)
    da20 = np.float32(a2 - a0)
    dadx = np.float32(np.float32(da01 * np.float32(dy20 * ooa)) - np.float32(da20 * np.float32(dy01 * ooa)))
    dady = np.float32(np.float32(da20 * np.float32(dx01 * ooa)) - np.float32(da01 * np.float32(dx20 * ooa)))
    origin = np.float32(np.float32(dadx * np.float32(x0 - FHALF)) + np.float32(dady * np.float32(y0 - FHALF)))
    return np.float32(a0 - origin), dadx, dady


@kernel(inline="always")
def _smooth_setup(x, y, q, radius, P):
    """The two triangles Mesa's aapoint stage draws for a smooth point (draw_pipe_aapoint.c):
    the square x +- radius, y +- radius (Gallium rows), corners v0 (-,-), v1 (+,-), v2 (+,+),
    v3 (-,+), as triangles (v0, v1, v2) and (v0, v2, v3), each set up from its second corner
    (llvmpipe's order for a triangle that is clockwise in GL), with a generic attribute running
    from -1 to 1 across the square, perspective-interpolated (times q = 1/w). P[t] holds
    triangle t's planes: tex x, tex y and q, each (a0, dadx, dady)."""
    xl = np.float32(x - radius)
    xr = np.float32(x + radius)
    yt = np.float32(y - radius)
    yb = np.float32(y + radius)
    m = np.float32(-q)
    for t in range(2):
        # corner order (v1, v0, v2) or (v2, v0, v3)
        if t == 0:
            ax, ay, au, av = xr, yt, q, m
            cx, cy, cu, cv = xr, yb, q, q
        else:
            ax, ay, au, av = xr, yb, q, q
            cx, cy, cu, cv = xl, yb, m, q
        P[t, 0], P[t, 1], P[t, 2] = triangle_plane(ax, ay, au, xl, yt, m, cx, cy, cu)
        P[t, 3], P[t, 4], P[t, 5] = triangle_plane(ax, ay, av, xl, yt, m, cx, cy, cv)
        P[t, 6], P[t, 7], P[t, 8] = triangle_plane(ax, ay, q, xl, yt, q, cx, cy, q)
    return snap(np.float32(xl - FHALF)), snap(np.float32(xr - FHALF)), \
        snap(np.float32(yt - FHALF)), snap(np.float32(yb - FHALF))


@kernel(inline="always")
def _coverage(P, X0, Y0, X2, Y2, px, py, k):
    """The smooth point's coverage at pixel (px, py) (Gallium row), as the fragment shader that
    nir_lower_aapoint_fs adds computes it: d = u^2 + v^2, discarded (-1) when d > 1; Mesa 22.3
    picks (1 - d) / (1 - k) where d <= k and 1 elsewhere (the reverse of the GL idea, measured:
    the inner disc comes out brighter, the rim at the colour's own alpha)."""
    # which triangle: the side of the diagonal v0 -> v2 the pixel centre lies on
    t = 0 if (X2 - X0) * (py * FIXED_ONE - Y0) - (Y2 - Y0) * (px * FIXED_ONE - X0) <= 0 else 1
    fx = np.float32(px)
    fy = np.float32(py)
    inv = np.float32(F1 / fma32(P[t, 8], fy, fma32(P[t, 7], fx, P[t, 6])))
    u = np.float32(fma32(P[t, 2], fy, fma32(P[t, 1], fx, P[t, 0])) * inv)
    v = np.float32(fma32(P[t, 5], fy, fma32(P[t, 4], fx, P[t, 3])) * inv)
    d = np.float32(np.float32(u * u) + np.float32(v * v))
    if F1 < d:
        return np.float32(-1.0)
    if k >= d:
        return np.float32(np.float32(F1 / np.float32(F1 - k)) * np.float32(F1 - d))
    return F1


@kernel(inline="always")
def _constant(colors, v, j, w, inv):
    """Varying j of vertex v through llvmpipe's perspective path: (c * q) * (1 / q), q = 1/w_clip."""
    return np.float32(np.float32(np.float32(colors[v, j]) * w) * inv)


@kernel(inline="always")
def _point_colour(fops, colors, v, w, work, coords):
    """The point's colour after texturing and the colour sum, and its fog coordinate (0 while
    fog is off), each varying constant over the point."""
    key = fops[0]
    inv = np.float32(F1 / w)
    fogc = _constant(colors, v, fog_column(key), w, inv) if key.fog else np.float32(0.0)
    r = _constant(colors, v, 0, w, inv)
    g = _constant(colors, v, 1, w, inv)
    b = _constant(colors, v, 2, w, inv)
    a = _constant(colors, v, 3, w, inv)
    if key.texture:
        for slot in range(key.texture):
            c = texcoord_column(key) + 4 * slot
            rq = np.float32(F1 / _constant(colors, v, c + 3, w, inv))
            for k in range(3):
                coords[slot, k] = np.float32(_constant(colors, v, c + k, w, inv) * rq)
        r, g, b, a = texture_constant(fops[4], fops[5], fops[6], work, key.texture, coords, r, g, b, a)
    if key.color_sum:
        r = np.float32(r + _constant(colors, v, 4, w, inv))
        g = np.float32(g + _constant(colors, v, 5, w, inv))
        b = np.float32(b + _constant(colors, v, 6, w, inv))
    return r, g, b, a, fogc


def raster_points(win, colors, sizes, smooth, color_fb, depth_fb, fops, bounds, y_down=1):
    """Rasterize points and send every covered pixel to fragment.write_fragment.

    win: float64 (N, 4) window x, y, z and 1/w_clip (points already clipped: centres inside the
    view volume); colors: float32 (N, 4) in [0, 1]; sizes: float32 (N + 1,): the point size per
    vertex from the vertex program, or (1,) the rasterizer's one size for all (point_sizes: sizes[0]
    is unused when sizes[1:] are given); smooth: 1 for GL_POINT_SMOOTH (_smooth_points);
    color_fb, depth_fb, fops: passed to fragment.write_fragment unchanged (rows bottom-up);
    color_fb.shape[0] is the framebuffer height. bounds: (x0, y0, x1, y1), the half-open GL
    pixel rectangle that may be written: framebuffer ∩ scissor (llvmpipe does not cut points
    and lines to the viewport);
    y_down: 1 for a window-system surface (OSMesa, EGL pbuffer: Gallium flips y), 0 for an FBO.

    One compiled loop per kind (aliased, smooth), so smooth points cost the aliased ones nothing,
    compilation included.
    """
    draw = _smooth_points if smooth else _aliased_points
    draw(win, colors, sizes, color_fb, depth_fb, fops, bounds, y_down)


@kernel()
def _aliased_points(win, colors, sizes, color_fb, depth_fb, fops, bounds, y_down):
    H = color_fb.shape[0]
    per_vertex = sizes.shape[0] > 1
    n = point_pixels(sizes[0])
    gx0 = np.int64(bounds[0])
    gx1 = np.int64(bounds[2])
    gy0 = np.int64(bounds[1])
    gy1 = np.int64(bounds[3])
    work = np.empty((fops[0].texture + 3, 4), np.float32)
    coords = np.empty((fops[0].texture, 3), np.float32)
    for v in range(win.shape[0]):
        if per_vertex:
            n = point_pixels(sizes[v + 1])
        xf = np.float32(win[v, 0])
        yw = win[v, 1]
        if not (abs(xf) < np.float32(1e9) and abs(yw) < 1e9):
            continue
        x0 = point_origin(xf, n, 0)
        if y_down:
            # Gallium rows grow downwards; the one-subpixel nudge is the bottom-edge fill rule.
            g0 = point_origin(np.float32(H - yw), n, 1)
            y0 = H - (g0 + n)               # lowest GL row of the square
        else:
            y0 = point_origin(np.float32(yw), n, 0)
        xa = max(x0, gx0)
        xb = min(x0 + n, gx1)
        ya = max(y0, gy0)
        yb = min(y0 + n, gy1)
        if xa >= xb or ya >= yb:
            continue
        z = np.float32(win[v, 2])
        r, g, b, a, fogc = _point_colour(fops, colors, v, np.float32(win[v, 3]), work, coords)
        for py in range(ya, yb):
            for px in range(xa, xb):
                write_fragment(color_fb, depth_fb, fops, px, py, z, r, g, b, a, fogc)


@kernel()
def _smooth_points(win, colors, sizes, color_fb, depth_fb, fops, bounds, y_down):
    """raster_points for GL_POINT_SMOOTH: each point's square of two triangles (_smooth_setup),
    its fragments' alpha times the coverage (_coverage)."""
    H = color_fb.shape[0]
    per_vertex = sizes.shape[0] > 1
    # the square's half side: 1 up to size 2, else size / 2; with attenuation the vertex's size / 2
    radius = F1 if sizes[0] <= np.float32(2.0) else np.float32(FHALF * sizes[0])
    P = np.zeros((2, 9), np.float32)
    work = np.empty((fops[0].texture + 3, 4), np.float32)
    coords = np.empty((fops[0].texture, 3), np.float32)
    for v in range(win.shape[0]):
        xf = np.float32(win[v, 0])
        yw = win[v, 1]
        if not (abs(xf) < np.float32(1e9) and abs(yw) < 1e9):
            continue
        w = np.float32(win[v, 3])
        if per_vertex:
            radius = np.float32(FHALF * sizes[v + 1])
        # the coverage threshold k = (1 - 1/radius)^2, as Mesa computes it
        k = np.float32(F1 / radius)
        k = np.float32(np.float32(F1 - np.float32(np.float32(2.0) * k)) + np.float32(k * k))
        gy = np.float32(H - yw) if y_down else np.float32(yw)
        X0, X2, Y0, Y2 = _smooth_setup(xf, gy, w, radius, P)
        # centres on the left edge are in, on the right edge out; in y the edge at the GL
        # bottom is in on a window-system surface (llvmpipe's bottom_edge_rule), the Gallium
        # top edge in a framebuffer object
        xa = max(-((-X0) // FIXED_ONE), bounds[0])
        xb = min(-((-X2) // FIXED_ONE), bounds[2])
        if y_down:
            ya = max(H - (Y2 // FIXED_ONE + 1), bounds[1])
            yb = min(H - (Y0 // FIXED_ONE + 1), bounds[3])
        else:
            ya = max(-((-Y0) // FIXED_ONE), bounds[1])
            yb = min(-((-Y2) // FIXED_ONE), bounds[3])
        if xa >= xb or ya >= yb:
            continue
        z = np.float32(win[v, 2])
        r, g, b, a, fogc = _point_colour(fops, colors, v, w, work, coords)
        for py in range(ya, yb):
            for px in range(xa, xb):
                cover = _coverage(P, X0, Y0, X2, Y2, px, (H - 1 - py) if y_down else py, k)
                if cover >= F0:
                    write_fragment(color_fb, depth_fb, fops, px, py, z, r, g, b,
                                   np.float32(a * cover), fogc)
