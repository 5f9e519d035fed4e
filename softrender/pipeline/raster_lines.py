"""Non-antialiased GL lines (stippled ones as pieces, stipple.py), rasterized as llvmpipe does (lp_setup_line.c).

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

import numpy as np

from .fragment import write_fragment
from .jit import kernel
from .rounding import F0, F1, FHALF, FIXED_ONE, FIXED_ORDER, fma32, iround, snap
from .stipple import interpolate_end, segment_length, stipple_bit

MAX_LINE_WIDTH = np.float32(255.0)   # llvmpipe's GL_ALIASED_LINE_WIDTH_RANGE upper end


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
    bottom_rule = y_down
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

    # Attribute planes a = a0 + dadx * px + dady * py over pixel indices, built on the first
    # vertex in float32 and evaluated with fused multiply-adds, as llvmpipe's setup and its
    # fragment shader do: colour as c/w and 1/w (perspective-correct), depth affine.
    ox = np.float32(x1 - FHALF)
    oy = np.float32(y1 - FHALF)
    for k in range(6):
        if k < 4:
            if flat:
                A0[k] = colors[ib, k]
                ADX[k] = F0
                ADY[k] = F0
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
        ADX[k] = dadx
        ADY[k] = dady
        A0[k] = np.float32(a1 - np.float32(np.float32(dadx * ox) + np.float32(dady * oy)))

    for py in range(by0, by1):
        # The covered pixels of a row form one span: narrow [lo, hi) edge by edge.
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
        if lo >= hi:
            continue
        gl_y = (H - 1 - py) if y_down else py
        fy = np.float32(py)
        for px in range(lo, hi):
            fx = np.float32(px)
            z = fma32(ADY[5], fy, fma32(ADX[5], fx, A0[5]))
            if flat:
                r_ = A0[0]
                g_ = A0[1]
                b_ = A0[2]
                a_ = A0[3]
            else:
                inv = np.float32(F1 / fma32(ADY[4], fy, fma32(ADX[4], fx, A0[4])))
                r_ = np.float32(fma32(ADY[0], fy, fma32(ADX[0], fx, A0[0])) * inv)
                g_ = np.float32(fma32(ADY[1], fy, fma32(ADX[1], fx, A0[1])) * inv)
                b_ = np.float32(fma32(ADY[2], fy, fma32(ADX[2], fx, A0[2])) * inv)
                a_ = np.float32(fma32(ADY[3], fy, fma32(ADX[3], fx, A0[3])) * inv)
            write_fragment(color_fb, depth_fb, fops, px, gl_y, z, r_, g_, b_, a_)


@kernel()
def _stippled_line(win, colors, ia, ib, counter, factor, pattern, flat, fixed_width, color_fb,
                   depth_fb, fops, gx0, gy0, gx1, gy1, y_down, H, X, Y, C, DX, DY, A0, ADX, ADY,
                   P, Q, SW, SC):
    """Segment ia -> ib cut into the "on" pieces of the stipple pattern (see stipple.py), each
    drawn by _line; returns the counter after the segment. P, Q: (2, 8) float32 scratch (x, y in
    Gallium rows, z, 1/w, r, g, b, a of the ends); SW, SC: the piece as _line's win and colours."""
    for e in range(2):
        v = ia if e == 0 else ib
        P[e, 0] = np.float32(win[v, 0])
        P[e, 1] = np.float32(H - win[v, 1]) if y_down else np.float32(win[v, 1])
        P[e, 2] = np.float32(win[v, 2])
        P[e, 3] = np.float32(win[v, 3])
        for k in range(4):
            P[e, 4 + k] = colors[v, k]
    n, length = segment_length(P[0, 0], P[0, 1], P[1, 0], P[1, 1])
    on = 0
    start = 0
    for i in range(n + 1):
        bit = stipple_bit(counter + i, pattern, factor) if i < n else 0
        if bit == on:
            continue
        if on:
            # a run of "on" pixels [start, i) ends: draw it; the last one ends at the vertex
            t0 = np.float32(np.float32(start) / length)
            t1 = np.float32(np.float32(i) / length) if i < n else F1
            if start > 0:
                interpolate_end(Q[0], P[0], P[1], t0)
            else:
                Q[0, :] = P[0]
            if t1 < F1:
                interpolate_end(Q[1], P[0], P[1], t1)
            else:
                Q[1, :] = P[1]
            for e in range(2):
                SW[e, 0] = Q[e, 0]
                SW[e, 1] = (H - np.float64(Q[e, 1])) if y_down else Q[e, 1]
                SW[e, 2] = Q[e, 2]
                SW[e, 3] = Q[e, 3]
                for k in range(4):
                    SC[e, k] = Q[e, 4 + k]
            _line(SW, SC, 0, 1, flat, fixed_width, color_fb, depth_fb, fops,
                  gx0, gy0, gx1, gy1, y_down, H, X, Y, C, DX, DY, A0, ADX, ADY)
        else:
            start = i
        on = bit
    return counter + n


@kernel()
def raster_lines(win, colors, segments, flat, width, stipple, resets, color_fb, depth_fb, fops,
                 bounds, y_down=1, counter=0):
    """Rasterize line segments and send every covered pixel to fragment.write_fragment.

    win: float64 (N, 4) window x, y, z and 1/w_clip; colors: float32 (N, 4) in [0, 1];
    segments: int32 (M, 2) vertex pairs, already clipped to the view volume; flat: 1 takes the
    whole segment's colour from its second vertex; width: the GL line width;
    stipple: (factor, pattern), factor 0 when GL_LINE_STIPPLE is off; resets: uint8 (M,), 1 where
    a segment restarts the stipple counter (stipple.py; read only while stippling); counter: the
    stipple counter before the first segment. Returns the counter after the last one.
    color_fb, depth_fb, fops: passed to fragment.write_fragment unchanged (rows bottom-up);
    color_fb.shape[0] is the framebuffer height. bounds: (x0, y0, x1, y1), the half-open GL
    pixel rectangle that may be written: framebuffer ∩ scissor (llvmpipe does not cut points
    and lines to the viewport);
    y_down: 1 for a window-system surface (OSMesa, EGL pbuffer: Gallium flips y), 0 for an FBO.
    """
    H = color_fb.shape[0]
    wf = np.float32(width)
    if not (wf >= F1):          # also NaN
        wf = F1
    if wf > MAX_LINE_WIDTH:
        wf = MAX_LINE_WIDTH
    fixed_width = iround(wf) * FIXED_ONE
    gx0 = np.int64(bounds[0])
    gx1 = np.int64(bounds[2])
    if y_down:
        gy0 = np.int64(H - bounds[3])
        gy1 = np.int64(H - bounds[1])
    else:
        gy0 = np.int64(bounds[1])
        gy1 = np.int64(bounds[3])
    X = np.zeros(4, np.int64)
    Y = np.zeros(4, np.int64)
    C = np.zeros(4, np.int64)
    DX = np.zeros(4, np.int64)
    DY = np.zeros(4, np.int64)
    A0 = np.zeros(6, np.float32)
    ADX = np.zeros(6, np.float32)
    ADY = np.zeros(6, np.float32)
    factor, pattern = stipple
    if factor:
        P = np.zeros((2, 8), np.float32)
        Q = np.zeros((2, 8), np.float32)
        SW = np.zeros((2, 4), np.float64)
        SC = np.zeros((2, 4), np.float32)
        for s in range(segments.shape[0]):
            if resets[s]:
                counter = 0
            counter = _stippled_line(win, colors, segments[s, 0], segments[s, 1], counter, factor,
                                     pattern, flat, fixed_width, color_fb, depth_fb, fops,
                                     gx0, gy0, gx1, gy1, y_down, H, X, Y, C, DX, DY, A0, ADX, ADY,
                                     P, Q, SW, SC)
        return counter
    for s in range(segments.shape[0]):
        _line(win, colors, segments[s, 0], segments[s, 1], flat, fixed_width, color_fb,
              depth_fb, fops, gx0, gy0, gx1, gy1, y_down, H, X, Y, C, DX, DY, A0, ADX, ADY)
    return counter
