"""GL lines rasterized as llvmpipe draws them: aliased ones by its own line setup
(lp_setup_line.c, below), stippled ones cut into pieces first (stipple.py),
smooth ones as Mesa's draw module widens them into two triangles (_smooth_line).

llvmpipe turns every line segment into a four-sided polygon and hands it to the same fixed-point
edge-function rasterizer that draws triangles (8 subpixel bits, exact integer edges):

* Width: the GL line width is clamped to at least 1 and rounded to a whole number of pixels
  (half away from zero: 1.5 -> 2, 2.5 -> 3). The polygon is that many pixels thick, measured
  along the minor axis (vertically for an x-major line, horizontally for a y-major one), so a
  wide line is a parallelogram with ends parallel to the minor axis, not a rotated rectangle.
* Ends: the diamond-exit rule. Each end is decided on its own: the first vertex's pixel is lit
  when the segment leaves that pixel's diamond (|dx| + |dy| < 1/2 around the centre), the last
  vertex's pixel is lit only when the segment leaves its diamond before ending. llvmpipe decides
  this with a few float32 tests on the end positions and then moves the polygon's ends by up to
  half a pixel along the line so the coverage rule lights exactly those pixels. A connected
  strip therefore lights the shared pixel once.
* x-major when |dx| >= |dy| (ties are x-major).
* Attributes: a plane that varies only along the major axis, a = a1 + (da/dx) * (x_centre - x1)
  for an x-major line (y for y-major), evaluated at each pixel centre. Colour is interpolated
  perspective-correctly (a/w and 1/w, then divided); depth is affine in window space. With flat
  shading the whole segment takes the second vertex's colour (GL's provoking vertex for lines).
* Zero-length segments draw nothing.

Window coordinates: llvmpipe works in Gallium's window space, where y grows downwards for a
window-system surface (OSMesa's buffer, an EGL pbuffer): y_gallium = H - y_gl, H the framebuffer
height, and the fill rule is flipped to match ("bottom_edge_rule"). All the end tests depend on
floor() of those coordinates, so the kernel repeats them in that space, in float32 as Mesa does.
Rendering into a GL framebuffer object is not flipped (y_down=0).
"""

import math

import numpy as np

from .fragment import fog_column, texcoord_column, write_fragment
from .jit import kernel
from .rounding import F0, F1, FHALF, FIXED_ONE, FIXED_ORDER, fma32, iround, snap
from .raster_points import triangle_plane
from .stipple import stipple_pieces
from .texture import T_FIRST, T_NEEDS_LOD, environment, level_of_detail, sample

MAX_LINE_WIDTH = np.float32(255.0)
# Planes A0/ADX/ADY[:, k]: colour 0-3, 1/w 4, z 5, a smooth line's coverage attribute 6-9, then
# the varyings after the colour (pipeline/varyings.py: secondary colour, fog coordinate, texture
# coordinates), column j >= 4 in plane EXTRA_PLANE + j - 4
EXTRA_PLANE = 10




@kernel(inline="always")
def _sign(f):
    return f >= F0


@kernel(inline="always")
def _frac(f):
    return np.float32(f - np.float32(np.floor(f)))


@kernel()
def _line(win, colors, ia, ib, flat, fixed_width, color_fb, depth_fb, fops,
          gx0, gy0, gx1, gy1, y_down, H, X, Y, C, DX, DY, A0, ADX, ADY):
    """One segment from vertex ia to vertex ib. (gx0, gy0, gx1, gy1): the writable pixel
    rectangle in Gallium rows, half-open. X .. ADY: scratch arrays (polygon corners, edge
    functions, attribute planes for r, g, b, a, 1/w, z)."""
    # v1, v2: the two ends in Gallium window space, float32.
    x1 = np.float32(win[ia, 0])
    x2 = np.float32(win[ib, 0])
    if y_down:
        y1 = np.float32(H - win[ia, 1])
        y2 = np.float32(H - win[ib, 1])
    else:
        y1 = np.float32(win[ia, 1])
        y2 = np.float32(win[ib, 1])
    z1 = np.float32(win[ia, 2])
    z2 = np.float32(win[ib, 2])
    w1 = np.float32(win[ia, 3])
    w2 = np.float32(win[ib, 3])

    dx = np.float32(x1 - x2)
    dy = np.float32(y1 - y2)
    area = np.float32(np.float32(dx * dx) + np.float32(dy * dy))
    if area == F0 or not (abs(x1) + abs(y1) + abs(x2) + abs(y2) < np.float32(1e9)):
        return
    oneoverarea = np.float32(F1 / area)
    half_w = fixed_width // 2

    x_off = F0
    y_off = F0
    x_off_end = F0
    y_off_end = F0

    x1diff = np.float32(np.float32(x1 - np.float32(np.floor(x1))) - FHALF)
    y1diff = np.float32(np.float32(y1 - np.float32(np.floor(y1))) - FHALF)
    x2diff = np.float32(np.float32(x2 - np.float32(np.floor(x2))) - FHALF)
    y2diff = np.float32(np.float32(y2 - np.float32(np.floor(y2))) - FHALF)

    if abs(dx) >= abs(dy):
        # x-major: the polygon's ends are vertical, its width is vertical.
        dydx = np.float32(dy / dx)
        if y2diff == -FHALF and dy < F0:
            y2diff = FHALF
        # Is the first vertex's pixel to be lit (the segment exits its diamond)?
        if np.float32(abs(x1diff) + abs(y1diff)) < FHALF:
            draw_start = True
        elif _sign(x1diff) == _sign(-dx):
            draw_start = False
        elif _sign(-y1diff) != _sign(dy):
            draw_start = True
        else:
            yi = np.float32(_frac(y1) + np.float32(x1diff * dydx))
            draw_start = yi < F1 and yi > F0
        # Is the last vertex's pixel to be lit (the segment exits its diamond before ending)?
        if np.float32(abs(x2diff) + abs(y2diff)) < FHALF:
            draw_end = False
        elif _sign(x2diff) != _sign(-dx):
            draw_end = False
        elif _sign(-y2diff) == _sign(dy):
            draw_end = True
        else:
            yi = np.float32(_frac(y2) + np.float32(x2diff * dydx))
            draw_end = yi < F1 and yi > F0
        # Would the plain polygon, ends at the vertices, light those pixels already?
        will_start = _sign(-x1diff) != _sign(dx)
        will_end = (_sign(x2diff) == _sign(-dx)) or x2diff == F0

        # Attribute plane along x only: dadx = da / dx.
        pdx = np.float32(dx * np.float32(F1 + np.float32(dydx * dydx)))
        pdy = F0

        if dx < F0:
            # the polygon is built from right (v1) to left (v2): swap the ends
            ax, ay, bx, by = x2, y2, x1, y1
            if will_start != draw_start:
                x_off_end = np.float32(-x1diff - FHALF)
                y_off_end = np.float32(x_off_end * dydx)
            if will_end != draw_end:
                x_off = np.float32(-x2diff - FHALF)
                y_off = np.float32(x_off * dydx)
        else:
            ax, ay, bx, by = x1, y1, x2, y2
            if will_start != draw_start:
                x_off = np.float32(-x1diff + FHALF)
                y_off = np.float32(x_off * dydx)
            if will_end != draw_end:
                x_off_end = np.float32(-x2diff + FHALF)
                y_off_end = np.float32(x_off_end * dydx)

        X[0] = snap(np.float32(np.float32(ax + x_off) - FHALF))
        X[1] = snap(np.float32(np.float32(bx + x_off_end) - FHALF))
        X[2] = X[1]
        X[3] = X[0]
        ya = snap(np.float32(np.float32(ay + y_off) - FHALF))
        yb = snap(np.float32(np.float32(by + y_off_end) - FHALF))
        Y[0] = ya - half_w
        Y[1] = yb - half_w
        Y[2] = yb + half_w
        Y[3] = ya + half_w
    else:
        # y-major: the polygon's ends are horizontal, its width is horizontal.
        dxdy = np.float32(dx / dy)
        if x2diff == -FHALF and dx < F0:
            x2diff = FHALF
        if np.float32(abs(x1diff) + abs(y1diff)) < FHALF:
            draw_start = True
        elif _sign(-y1diff) == _sign(dy):
            draw_start = False
        elif _sign(x1diff) != _sign(-dx):
            draw_start = True
        else:
            xi = np.float32(_frac(x1) + np.float32(y1diff * dxdy))
            draw_start = xi < F1 and xi > F0
        if np.float32(abs(x2diff) + abs(y2diff)) < FHALF:
            draw_end = False
        elif _sign(-y2diff) != _sign(dy):
            draw_end = False
        elif _sign(x2diff) == _sign(-dx):
            draw_end = True
        else:
            xi = np.float32(_frac(x2) + np.float32(y2diff * dxdy))
            draw_end = xi < F1 and xi >= F0
        will_start = _sign(y1diff) == _sign(dy)
        will_end = (_sign(-y2diff) == _sign(dy)) or y2diff == F0

        pdx = F0
        pdy = np.float32(dy * np.float32(F1 + np.float32(dxdy * dxdy)))

        if dy > F0:
            ax, ay, bx, by = x2, y2, x1, y1
            if will_start != draw_start:
                y_off_end = np.float32(-y1diff + FHALF)
                x_off_end = np.float32(y_off_end * dxdy)
            if will_end != draw_end:
                y_off = np.float32(-y2diff + FHALF)
                x_off = np.float32(y_off * dxdy)
        else:
            ax, ay, bx, by = x1, y1, x2, y2
            if will_start != draw_start:
                y_off = np.float32(-y1diff - FHALF)
                x_off = np.float32(y_off * dxdy)
            if will_end != draw_end:
                y_off_end = np.float32(-y2diff - FHALF)
                x_off_end = np.float32(y_off_end * dxdy)

        xa = snap(np.float32(np.float32(ax + x_off) - FHALF))
        xb = snap(np.float32(np.float32(bx + x_off_end) - FHALF))
        X[0] = xa - half_w
        X[1] = xb - half_w
        X[2] = xb + half_w
        X[3] = xa + half_w
        Y[0] = snap(np.float32(np.float32(ay + y_off) - FHALF))
        Y[1] = snap(np.float32(np.float32(by + y_off_end) - FHALF))
        Y[2] = Y[1]
        Y[3] = Y[0]

    # Attribute planes a = a0 + dadx * px + dady * py over pixel indices, built on the first
    # vertex in float32 and evaluated with fused multiply-adds, as llvmpipe's setup and its
    # fragment shader do: colour as c/w and 1/w (perspective-correct), depth affine.
    ox = np.float32(x1 - FHALF)
    oy = np.float32(y1 - FHALF)
    for k in range(6):
        if k < 4:
            if flat:
                A0[0, k] = colors[ib, k]
                ADX[0, k] = F0
                ADY[0, k] = F0
                continue
            a1 = np.float32(np.float32(colors[ia, k]) * w1)
            a2 = np.float32(np.float32(colors[ib, k]) * w2)
        elif k == 4:
            a1 = w1
            a2 = w2
        else:
            a1 = z1
            a2 = z2
        da = np.float32(a1 - a2)
        dadx = np.float32(np.float32(da * pdx) * oneoverarea)
        dady = np.float32(np.float32(da * pdy) * oneoverarea)
        ADX[0, k] = dadx
        ADY[0, k] = dady
        A0[0, k] = np.float32(a1 - np.float32(np.float32(dadx * ox) + np.float32(dady * oy)))
    n_flat = 7 if fops[0].color_sum else 4
    for j in range(4, colors.shape[1]):   # secondary colour (flat as the colour), fog, texcoords
        p = EXTRA_PLANE + j - 4
        if flat and j < n_flat:
            A0[0, p] = colors[ib, j]
            ADX[0, p] = F0
            ADY[0, p] = F0
            continue
        a1 = np.float32(np.float32(colors[ia, j]) * w1)
        da = np.float32(a1 - np.float32(np.float32(colors[ib, j]) * w2))
        ADX[0, p] = np.float32(np.float32(da * pdx) * oneoverarea)
        ADY[0, p] = np.float32(np.float32(da * pdy) * oneoverarea)
        A0[0, p] = np.float32(a1 - np.float32(np.float32(ADX[0, p] * ox) + np.float32(ADY[0, p] * oy)))

    _fill_quad(X, Y, C, DX, DY, A0, ADX, ADY, flat, 0, y_down, color_fb, depth_fb, fops,
               gx0, gy0, gx1, gy1, y_down, H)


@kernel(inline="always")
def _fill_quad(X, Y, C, DX, DY, A0, ADX, ADY, flat, smooth, bottom_rule, color_fb, depth_fb,
               fops, gx0, gy0, gx1, gy1, y_down, H):
    """Every pixel of the four-sided polygon X, Y (corners in 1/256 pixel, Gallium rows, in
    the winding the edge rule expects) through fragment.write_fragment, with llvmpipe's coverage
    rule. A0, ADX, ADY: the attribute planes (r, g, b, a as c/w, 1/w, z, and for smooth lines
    the coverage attribute as u/w, 4 values), row 0 for the whole polygon, or, with `smooth`,
    rows 0 and 1 for the two triangles of an antialiased line (_smooth_quad), split by the
    diagonal X[3], Y[3] -> X[1], Y[1]. bottom_rule: 1 when a centre on the polygon's
    horizontal edge at the GL bottom is in (llvmpipe's bottom_edge_rule on a window-system
    surface), 0 for the top-left rule in Gallium's axes (a framebuffer object)."""
    # Pixel bounding box; the +adj moves rows by one subpixel for the bottom-edge fill rule.
    adj = 1 if bottom_rule else 0
    xmin = min(min(X[0], X[1]), min(X[2], X[3]))
    xmax = max(max(X[0], X[1]), max(X[2], X[3]))
    ymin = min(min(Y[0], Y[1]), min(Y[2], Y[3]))
    ymax = max(max(Y[0], Y[1]), max(Y[2], Y[3]))
    bx0 = max((xmin + FIXED_ONE - 1) >> FIXED_ORDER, gx0)
    bx1 = min((xmax + FIXED_ONE - 1) >> FIXED_ORDER, gx1)          # exclusive
    by0 = max((ymin + FIXED_ONE - 1 + adj) >> FIXED_ORDER, gy0)
    by1 = min((ymax + FIXED_ONE - 1 + adj) >> FIXED_ORDER, gy1)    # exclusive
    if bx0 >= bx1 or by0 >= by1:
        return

    # Four edge functions E(px, py) = C - DX * px + DY * py over pixel indices (the half-pixel
    # centre offset was taken out of the vertices, so pixel px sits at px * 256 subpixels).
    # A pixel is covered when all four are > 0; the +1 puts pixel centres exactly on a left edge,
    # or on a horizontal edge at the GL bottom, inside.
    for i in range(4):
        j = (i + 1) & 3
        dcdy = X[i] - X[j]
        dcdx = Y[i] - Y[j]
        c = dcdx * X[i] - dcdy * Y[i]
        if dcdx < 0:
            c += 1
        elif dcdx == 0:
            if bottom_rule:
                if dcdy < 0:
                    c += 1
            elif dcdy > 0:
                c += 1
        C[i] = c
        DX[i] = dcdx * FIXED_ONE
        DY[i] = dcdy * FIXED_ONE

    if smooth:
        _smooth_rows(X, Y, C, DX, DY, A0, ADX, ADY, flat, bx0, bx1, by0, by1, y_down, H,
                     color_fb, depth_fb, fops)
        return
    for py in range(by0, by1):
        lo, hi = _row_span(C, DX, DY, py, bx0, bx1)
        if lo >= hi:
            continue
        gl_y = (H - 1 - py) if y_down else py
        fy = np.float32(py)
        for px in range(lo, hi):
            fx = np.float32(px)
            z = fma32(ADY[0, 5], fy, fma32(ADX[0, 5], fx, A0[0, 5]))
            fogc = _fog_coordinate(fops, A0, ADX, ADY, 0, fx, fy)
            if flat:
                r_ = A0[0, 0]
                g_ = A0[0, 1]
                b_ = A0[0, 2]
                a_ = A0[0, 3]
            else:
                inv = np.float32(F1 / fma32(ADY[0, 4], fy, fma32(ADX[0, 4], fx, A0[0, 4])))
                r_ = np.float32(fma32(ADY[0, 0], fy, fma32(ADX[0, 0], fx, A0[0, 0])) * inv)
                g_ = np.float32(fma32(ADY[0, 1], fy, fma32(ADX[0, 1], fx, A0[0, 1])) * inv)
                b_ = np.float32(fma32(ADY[0, 2], fy, fma32(ADX[0, 2], fx, A0[0, 2])) * inv)
                a_ = np.float32(fma32(ADY[0, 3], fy, fma32(ADX[0, 3], fx, A0[0, 3])) * inv)
            if fops[0].texture or fops[0].color_sum:
                r_, g_, b_, a_ = _textured(fops, A0, ADX, ADY, 0, px, py, flat, r_, g_, b_, a_)
            write_fragment(color_fb, depth_fb, fops, px, gl_y, z, r_, g_, b_, a_, fogc)


@kernel(inline="always")
def _fog_coordinate(fops, A0, ADX, ADY, t, fx, fy):
    """The fog coordinate at (fx, fy) from plane t's fog plane (perspective-correct), while fog
    is on; else 0."""
    if not fops[0].fog:
        return F0
    return _varying(A0, ADX, ADY, t, EXTRA_PLANE + fog_column(fops[0]) - 4, fx, fy)


@kernel(inline="always")
def _varying(A0, ADX, ADY, t, p, fx, fy):
    """Plane p of triangle t at (fx, fy), perspective-correct."""
    inv = np.float32(F1 / fma32(ADY[t, 4], fy, fma32(ADX[t, 4], fx, A0[t, 4])))
    return np.float32(fma32(ADY[t, p], fy, fma32(ADX[t, p], fx, A0[t, p])) * inv)


@kernel(inline="always")
def _texcoord(A0, ADX, ADY, t, p, fx, fy):
    """(s/q, t/q, r/q) from the planes p..p+3 at (fx, fy)."""
    rq = np.float32(F1 / _varying(A0, ADX, ADY, t, p + 3, fx, fy))
    return (np.float32(_varying(A0, ADX, ADY, t, p, fx, fy) * rq),
            np.float32(_varying(A0, ADX, ADY, t, p + 1, fx, fy) * rq),
            np.float32(_varying(A0, ADX, ADY, t, p + 2, fx, fy) * rq))


@kernel()
def _textured(fops, A0, ADX, ADY, t, px, py, flat, r, g, b, a):
    """The colour after texturing and the colour sum of the fragment at pixel (px, py) (Gallium
    rows), each unit's level of detail from the 2x2 quad holding it, as for triangles."""
    key = fops[0]
    ti_all, tf_all, texels = fops[4], fops[5], fops[6]
    work = np.empty((key.texture + 3, 4), np.float32)
    fx = np.float32(px)
    fy = np.float32(py)
    qx = np.float32(px & ~1)
    qy = np.float32(py & ~1)
    for slot in range(key.texture):
        ti = ti_all[slot]
        tf = tf_all[slot]
        p = EXTRA_PLANE + texcoord_column(key) - 4 + 4 * slot
        s, tc, rc = _texcoord(A0, ADX, ADY, t, p, fx, fy)
        level0 = level1 = ti[T_FIRST]
        frac = F0
        minified = False
        if key.tex_lod and ti[T_NEEDS_LOD]:
            s0, t0, r0 = _texcoord(A0, ADX, ADY, t, p, qx, qy)
            s1, t1, r1 = _texcoord(A0, ADX, ADY, t, p, qx + F1, qy)
            s2, t2, r2 = _texcoord(A0, ADX, ADY, t, p, qx, qy + F1)
            level0, level1, frac, minified = level_of_detail(
                ti, tf, np.float32(s1 - s0), np.float32(t1 - t0), np.float32(r1 - r0),
                np.float32(s2 - s0), np.float32(t2 - t0), np.float32(r2 - r0))
        work[slot, 0], work[slot, 1], work[slot, 2], work[slot, 3] = sample(
            ti, tf, texels, s, tc, rc, level0, level1, frac, minified)
    if key.texture:
        r, g, b, a = environment(ti_all, tf_all, work, key.texture, r, g, b, a)
    if key.color_sum:
        for k in range(3):
            p = EXTRA_PLANE + k
            v = A0[t, p] if flat else _varying(A0, ADX, ADY, t, p, fx, fy)
            if k == 0:
                r = np.float32(r + v)
            elif k == 1:
                g = np.float32(g + v)
            else:
                b = np.float32(b + v)
    return r, g, b, a


@kernel(inline="always")
def _row_span(C, DX, DY, py, bx0, bx1):
    """The covered pixels [lo, hi) of row py: the bounding box narrowed edge by edge
    (E = C - DX * px + DY * py > 0 for each of the four edges)."""
    lo = bx0
    hi = bx1
    for i in range(4):
        r = C[i] + DY[i] * py          # need r - DX * px > 0
        d = DX[i]
        if d > 0:
            last = (r - 1) // d + 1    # px < r / d
            if last < hi:
                hi = last
        elif d < 0:
            first = (-r) // (-d) + 1   # px > r / d
            if first > lo:
                lo = first
        elif r <= 0:
            hi = lo
    return lo, hi


@kernel()
def _smooth_rows(X, Y, C, DX, DY, A0, ADX, ADY, flat, bx0, bx1, by0, by1, y_down, H,
                 color_fb, depth_fb, fops):
    """_fill_quad's rows for a smooth line: each pixel from the planes of its triangle (the side
    of the diagonal X[3] -> X[1]), alpha times the coverage. Loops of their own: the per-pixel
    choice would cost the aliased loop a third of its speed."""
    for py in range(by0, by1):
        lo, hi = _row_span(C, DX, DY, py, bx0, bx1)
        gl_y = (H - 1 - py) if y_down else py
        fy = np.float32(py)
        for px in range(lo, hi):
            fx = np.float32(px)
            t = 0
            if (X[1] - X[3]) * (py * FIXED_ONE - Y[3]) - (Y[1] - Y[3]) * (px * FIXED_ONE - X[3]) > 0:
                t = 1
            z = fma32(ADY[t, 5], fy, fma32(ADX[t, 5], fx, A0[t, 5]))
            inv = np.float32(F1 / fma32(ADY[t, 4], fy, fma32(ADX[t, 4], fx, A0[t, 4])))
            if flat:
                r_ = A0[t, 0]
                g_ = A0[t, 1]
                b_ = A0[t, 2]
                a_ = A0[t, 3]
            else:
                r_ = np.float32(fma32(ADY[t, 0], fy, fma32(ADX[t, 0], fx, A0[t, 0])) * inv)
                g_ = np.float32(fma32(ADY[t, 1], fy, fma32(ADX[t, 1], fx, A0[t, 1])) * inv)
                b_ = np.float32(fma32(ADY[t, 2], fy, fma32(ADX[t, 2], fx, A0[t, 2])) * inv)
                a_ = np.float32(fma32(ADY[t, 3], fy, fma32(ADX[t, 3], fx, A0[t, 3])) * inv)
            if fops[0].texture or fops[0].color_sum:
                r_, g_, b_, a_ = _textured(fops, A0, ADX, ADY, t, px, py, flat, r_, g_, b_, a_)
            a_ = np.float32(a_ * _smooth_coverage(A0, ADX, ADY, t, fx, fy, inv))
            fogc = _fog_coordinate(fops, A0, ADX, ADY, t, fx, fy)
            write_fragment(color_fb, depth_fb, fops, px, gl_y, z, r_, g_, b_, a_, fogc)


@kernel(inline="always")
def _saturate(v):
    return v if v < F1 else F1 if v >= F0 else F0     # NaN -> 0 as well


@kernel(inline="always")
def _smooth_coverage(A0, ADX, ADY, t, fx, fy, inv):
    """The antialiased line's coverage at a pixel, as nir_lower_aaline_fs computes it from the
    attribute (u, hw, v, hl): saturate(hw - |u|) * saturate(hl - |v|)."""
    u = np.float32(fma32(ADY[t, 6], fy, fma32(ADX[t, 6], fx, A0[t, 6])) * inv)
    hw = np.float32(fma32(ADY[t, 7], fy, fma32(ADX[t, 7], fx, A0[t, 7])) * inv)
    v = np.float32(fma32(ADY[t, 8], fy, fma32(ADX[t, 8], fx, A0[t, 8])) * inv)
    hl = np.float32(fma32(ADY[t, 9], fy, fma32(ADX[t, 9], fx, A0[t, 9])) * inv)
    return np.float32(_saturate(np.float32(hw - abs(u))) * _saturate(np.float32(hl - abs(v))))


@kernel()
def _smooth_line(win, colors, ia, ib, flat, half_width, color_fb, depth_fb, fops,
                 gx0, gy0, gx1, gy1, y_down, H, X, Y, C, DX, DY, A0, ADX, ADY, V):
    """An antialiased segment as Mesa's aaline stage draws it (draw_pipe_aaline.c): a rectangle
    half_width either side of the segment and half a pixel longer at each end, corners
    v0, v1 at the first vertex (left and right of the direction), v2, v3 at the second, as the
    triangles (v2, v1, v0) and (v3, v1, v2); the attribute (u, hw, v, hl) runs from -hw to hw
    across and -hl to hl along (hl = length / 2 + 1/2, or the length itself when under 1), and
    the coverage (_smooth_coverage)
    multiplies the fragment's alpha. V: (4, 12) float32 scratch (x, y, then the attributes)."""
    x0 = np.float32(win[ia, 0])
    x1 = np.float32(win[ib, 0])
    y0 = np.float32(H - win[ia, 1]) if y_down else np.float32(win[ia, 1])
    y1 = np.float32(H - win[ib, 1]) if y_down else np.float32(win[ib, 1])
    if not (abs(x0) + abs(y0) + abs(x1) + abs(y1) < np.float32(1e9)):
        return
    dx = np.float32(x1 - x0)
    dy = np.float32(y1 - y0)
    angle = np.float32(math.atan2(dy, dx))          # atan2f, cosf, sinf of the C library
    ca = np.float32(math.cos(angle))
    sa = np.float32(math.sin(angle))
    length = np.float32(math.sqrt(np.float32(np.float32(dx * dx) + np.float32(dy * dy))))
    hl = np.float32(np.float32(FHALF * length) + FHALF)
    if length < F1:
        # measured: a segment shorter than a pixel (a short stipple piece) takes its length as
        # the attribute's half length, so its coverage shrinks with it
        hl = length
    lc = np.float32(FHALF * ca)
    ls = np.float32(FHALF * sa)
    wc = np.float32(half_width * ca)
    ws = np.float32(half_width * sa)
    for c in range(4):
        end = c >> 1
        side = F1 if c & 1 else np.float32(-1.0)     # v1, v3: the other side
        v = ib if end else ia
        along = F1 if end else np.float32(-1.0)
        V[c, 0] = np.float32((x1 if end else x0) + np.float32(np.float32(along * lc) + np.float32(side * ws)))
        V[c, 1] = np.float32((y1 if end else y0) + np.float32(np.float32(along * ls) - np.float32(side * wc)))
        q = np.float32(win[v, 3])
        for k in range(4):
            V[c, 2 + k] = colors[v, k] if flat else np.float32(np.float32(colors[v, k]) * q)
        V[c, 6] = q
        V[c, 7] = np.float32(win[v, 2])
        V[c, 8] = np.float32(np.float32(side * half_width) * q)
        V[c, 9] = np.float32(half_width * q)
        V[c, 10] = np.float32(np.float32(along * hl) * q)
        V[c, 11] = np.float32(hl * q)
        n_flat = 7 if fops[0].color_sum else 4
        for j in range(4, colors.shape[1]):
            V[c, 2 + EXTRA_PLANE + j - 4] = colors[v, j] if flat and j < n_flat else np.float32(
                np.float32(colors[v, j]) * q)
    # the outline v0 -> v2 -> v3 -> v1, in the winding the edge rule expects (as _line's)
    order = (0, 2, 3, 1)
    xs = np.empty(4, np.int64)
    ys = np.empty(4, np.int64)
    for i in range(4):
        xs[i] = snap(np.float32(V[order[i], 0] - FHALF))
        ys[i] = snap(np.float32(V[order[i], 1] - FHALF))
    winding = 0
    for i in range(4):
        j = (i + 1) & 3
        winding += xs[i] * ys[j] - xs[j] * ys[i]
    if winding == 0:
        return
    for i in range(4):
        src = i if winding < 0 else (4 - i) & 3     # reversed: v0, v1, v3, v2
        X[i] = xs[src]
        Y[i] = ys[src]
    # which side of the diagonal X[3] -> X[1] (v1 <-> v2) triangle (v2, v1, v0) lies on
    s0 = (X[1] - X[3]) * (snap(np.float32(V[0, 1] - FHALF)) - Y[3]) \
        - (Y[1] - Y[3]) * (snap(np.float32(V[0, 0] - FHALF)) - X[3])
    first = 1 if s0 > 0 else 0
    for t in range(2):
        a, b, c = (2, 1, 0) if t == 0 else (3, 1, 2)
        # llvmpipe sets up a triangle of positive area in Gallium's axes (clockwise on a
        # window-system surface) from its second vertex
        if (V[b, 0] - V[a, 0]) * (V[c, 1] - V[a, 1]) - (V[c, 0] - V[a, 0]) * (V[b, 1] - V[a, 1]) > 0:
            a, b = b, a
        row = first if t == 0 else 1 - first
        n_flat = 7 if fops[0].color_sum else 4
        for k in range(EXTRA_PLANE + colors.shape[1] - 4):
            if flat and (k < 4 or EXTRA_PLANE <= k < EXTRA_PLANE + n_flat - 4):
                A0[row, k] = V[2 if t == 0 else 3, 2 + k]
                ADX[row, k] = F0
                ADY[row, k] = F0
                continue
            A0[row, k], ADX[row, k], ADY[row, k] = triangle_plane(
                V[a, 0], V[a, 1], V[a, 2 + k], V[b, 0], V[b, 1], V[b, 2 + k],
                V[c, 0], V[c, 1], V[c, 2 + k])
    _fill_quad(X, Y, C, DX, DY, A0, ADX, ADY, flat, 1, y_down, color_fb, depth_fb, fops,
               gx0, gy0, gx1, gy1, y_down, H)


def raster_lines(win, colors, segments, flat, width, smooth, stipple, resets, color_fb,
                 depth_fb, fops, bounds, y_down=1, counter=0):
    """Rasterize line segments and send every covered pixel to fragment.write_fragment.

    win: float64 (N, 4) window x, y, z and 1/w_clip; colors: float32 (N, K): the varyings of
    pipeline/varyings.py's layout (colour in [0, 1] first);
    segments: int32 (M, 2) vertex pairs, already clipped to the view volume; flat: 1 takes the
    whole segment's colour from its second vertex; width: the GL line width; smooth: 1 for
    GL_LINE_SMOOTH (_smooth_line);
    stipple: (factor, pattern), factor 0 when GL_LINE_STIPPLE is off; resets: uint8 (M,), 1 where
    a segment restarts the stipple counter (stipple.py; read only while stippling); counter: the
    stipple counter before the first segment. Returns the counter after the last one.
    color_fb, depth_fb, fops: passed to fragment.write_fragment unchanged (rows bottom-up);
    color_fb.shape[0] is the framebuffer height. bounds: (x0, y0, x1, y1), the half-open GL
    pixel rectangle that may be written: framebuffer ∩ scissor (llvmpipe does not cut points
    and lines to the viewport);
    y_down: 1 for a window-system surface (OSMesa, EGL pbuffer: Gallium flips y), 0 for an FBO.

    One compiled loop per kind (aliased, smooth) and the stipple pieces as a pass before it, so
    a feature not in use costs neither time nor compilation.
    """
    factor, pattern = stipple
    if factor:
        win, colors, segments, counter = stipple_pieces(
            win, colors, segments, resets, counter, factor, pattern, smooth, flat,
            color_fb.shape[0], y_down)
    draw = _smooth_lines if smooth else _aliased_lines
    draw(win, colors, segments, flat, width, color_fb, depth_fb, fops, bounds, y_down)
    return counter


@kernel(inline="always")
def _line_setup(width, bounds, H, y_down):
    """The width in 1/256 pixel (aliased lines), the half width of a smooth line, and the
    writable pixel rectangle in Gallium rows, half-open."""
    wf = np.float32(width)
    if not (wf >= F1):          # also NaN
        wf = F1
    if wf > MAX_LINE_WIDTH:
        wf = MAX_LINE_WIDTH
    fixed_width = iround(wf) * FIXED_ONE
    half_width = F1 if wf <= F1 else np.float32(np.float32(FHALF * wf) + FHALF)
    gx0 = np.int64(bounds[0])
    gx1 = np.int64(bounds[2])
    if y_down:
        gy0 = np.int64(H - bounds[3])
        gy1 = np.int64(H - bounds[1])
    else:
        gy0 = np.int64(bounds[1])
        gy1 = np.int64(bounds[3])
    return fixed_width, half_width, gx0, gy0, gx1, gy1


@kernel()
def _aliased_lines(win, colors, segments, flat, width, color_fb, depth_fb, fops, bounds, y_down):
    H = color_fb.shape[0]
    fixed_width, _, gx0, gy0, gx1, gy1 = _line_setup(width, bounds, H, y_down)
    X = np.zeros(4, np.int64)
    Y = np.zeros(4, np.int64)
    C = np.zeros(4, np.int64)
    DX = np.zeros(4, np.int64)
    DY = np.zeros(4, np.int64)
    A0 = np.zeros((2, EXTRA_PLANE + max(colors.shape[1] - 4, 1)), np.float32)
    ADX = np.zeros_like(A0)
    ADY = np.zeros_like(A0)
    for s in range(segments.shape[0]):
        _line(win, colors, segments[s, 0], segments[s, 1], flat, fixed_width, color_fb,
              depth_fb, fops, gx0, gy0, gx1, gy1, y_down, H, X, Y, C, DX, DY, A0, ADX, ADY)


@kernel()
def _smooth_lines(win, colors, segments, flat, width, color_fb, depth_fb, fops, bounds, y_down):
    H = color_fb.shape[0]
    _, half_width, gx0, gy0, gx1, gy1 = _line_setup(width, bounds, H, y_down)
    X = np.zeros(4, np.int64)
    Y = np.zeros(4, np.int64)
    C = np.zeros(4, np.int64)
    DX = np.zeros(4, np.int64)
    DY = np.zeros(4, np.int64)
    A0 = np.zeros((2, EXTRA_PLANE + max(colors.shape[1] - 4, 1)), np.float32)
    ADX = np.zeros_like(A0)
    ADY = np.zeros_like(A0)
    V = np.zeros((4, 2 + A0.shape[1]), np.float32)
    for s in range(segments.shape[0]):
        _smooth_line(win, colors, segments[s, 0], segments[s, 1], flat, half_width, color_fb,
                     depth_fb, fops, gx0, gy0, gx1, gy1, y_down, H, X, Y, C, DX, DY, A0, ADX,
                     ADY, V)
