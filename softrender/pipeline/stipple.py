"""Line stipple as llvmpipe applies it: Mesa's draw module cuts each stippled line into its "on"
pieces (draw_pipe_stipple.c), after clipping, in window space, and llvmpipe draws every piece as
a line of its own (with the diamond-exit rule at the piece's ends, and the full width).

* The counter: reset to 0 by every GL_LINES segment and by the first segment of each
  GL_LINE_STRIP / GL_LINE_LOOP (draw's DRAW_PIPE_RESET_STIPPLE flag, set in primitive assembly);
  the later segments of a strip or loop go on counting. A segment clipped away entirely is never
  seen, so its reset is lost and the counter does not advance for it.
* A segment's length in pixels is max(|dx|, |dy|) in float32 window coordinates (its Euclidean
  length for a smooth line, which Mesa treats as "rectangular"), and it advances
  the counter by ceil(length) (0 for inf or NaN). Pixel i of the segment (i = 0 .. ceil - 1) is on
  when bit ((counter + i) / factor) & 15 of the pattern is set.
* An "on" run of pixels [i0, i1) becomes the piece from t0 = i0 / length to t1 = i1 / length (the
  last run ends at t = 1); the piece's ends interpolate every attribute linearly in window space,
  v0 + t (v1 - v0) in float32 (window x, y, z, 1/w and the colour), and an end at t = 0 or 1 is
  the vertex itself.
"""
import numpy as np

from .jit import kernel


def segment_resets(parts) -> np.ndarray:
    """Per segment, 1 where the stipple counter restarts: the first segment of each part (one
    glBegin/glEnd or one array draw, assemble.Primitives.lines) and every segment that does not
    start where the previous one ended (GL_LINES)."""
    flags = []
    for segs in parts:
        f = np.ones(len(segs), dtype=np.uint8)
        f[1:] = segs[1:, 0] != segs[:-1, 1]
        flags.append(f)
    return np.concatenate(flags) if flags else np.empty(0, dtype=np.uint8)


@kernel(inline="always")
def stipple_bit(counter, pattern, factor):
    return (pattern >> ((counter // factor) & 15)) & 1


@kernel(inline="always")
def segment_length(x0, y0, x1, y1, euclidean):
    """ceil(length) and the length in float32 as the stipple stage measures it: max(|dx|, |dy|),
    or sqrt(dx^2 + dy^2) for a smooth line (a "rectangular" one)."""
    if euclidean:
        dx = np.float32(x1 - x0)
        dy = np.float32(y1 - y0)
        length = np.float32(np.sqrt(np.float32(np.float32(dx * dx) + np.float32(dy * dy))))
    else:
        dx = np.float32(abs(np.float32(x1 - x0)))
        dy = np.float32(abs(np.float32(y1 - y0)))
        length = dx if dx > dy else dy
    if not np.isfinite(length):
        return 0, length
    return np.int64(np.ceil(length)), length


@kernel(inline="always")
def interpolate_end(dst, src0, src1, t):
    """dst = src0 + t (src1 - src0) per component, in float32 (draw's screen_interp)."""
    for k in range(dst.shape[0]):
        a = np.float32(src0[k])
        dst[k] = np.float32(a + np.float32(np.float32(t) * np.float32(np.float32(src1[k]) - a)))


@kernel(inline="always")
def _ends(win, colors, ia, ib, H, y_down, P):
    """P[0], P[1]: the segment's ends as the stage sees them, float32: x, y (Gallium rows), z,
    1/w, r, g, b, a (and the fog coordinate while fog is on)."""
    for e in range(2):
        v = ia if e == 0 else ib
        P[e, 0] = np.float32(win[v, 0])
        P[e, 1] = np.float32(H - win[v, 1]) if y_down else np.float32(win[v, 1])
        P[e, 2] = np.float32(win[v, 2])
        P[e, 3] = np.float32(win[v, 3])
        for k in range(colors.shape[1]):
            P[e, 4 + k] = colors[v, k]


@kernel()
def stipple_pieces(win, colors, segments, resets, counter, factor, pattern, euclidean, flat, H,
                   y_down):
    """The stipple stage: every segment cut into its "on" pieces. Returns the pieces as new
    vertices (window coordinates in win's layout, colours) and segments, and the counter after
    the last segment. flat: the pieces keep the segment's second (provoking) colour."""
    P = np.zeros((2, 4 + colors.shape[1]), np.float32)
    Q = np.zeros((2, 4 + colors.shape[1]), np.float32)
    most = 0                                   # pieces at most: one per two counter values
    for s in range(segments.shape[0]):
        _ends(win, colors, segments[s, 0], segments[s, 1], H, y_down, P)
        n, _ = segment_length(P[0, 0], P[0, 1], P[1, 0], P[1, 1], euclidean)
        most += n // 2 + 1
    out_win = np.empty((2 * most, 4), np.float64)
    out_colors = np.empty((2 * most, colors.shape[1]), np.float32)
    out_segments = np.empty((most, 2), np.int32)
    m = 0
    for s in range(segments.shape[0]):
        if resets[s]:
            counter = 0
        _ends(win, colors, segments[s, 0], segments[s, 1], H, y_down, P)
        n, length = segment_length(P[0, 0], P[0, 1], P[1, 0], P[1, 1], euclidean)
        on = 0
        start = 0
        for i in range(n + 1):
            bit = stipple_bit(counter + i, pattern, factor) if i < n else 0
            if bit == on:
                continue
            if on:
                # a run of "on" values [start, i) ends: a piece; the last one ends at the vertex
                t1 = np.float32(np.float32(i) / length) if i < n else np.float32(1.0)
                if start > 0:
                    interpolate_end(Q[0], P[0], P[1], np.float32(np.float32(start) / length))
                else:
                    Q[0, :] = P[0]
                if t1 < np.float32(1.0):
                    interpolate_end(Q[1], P[0], P[1], t1)
                else:
                    Q[1, :] = P[1]
                for e in range(2):
                    row = 2 * m + e
                    out_win[row, 0] = Q[e, 0]
                    out_win[row, 1] = (H - np.float64(Q[e, 1])) if y_down else Q[e, 1]
                    out_win[row, 2] = Q[e, 2]
                    out_win[row, 3] = Q[e, 3]
                    for k in range(colors.shape[1]):      # the fog coordinate is never flat
                        out_colors[row, k] = P[1, 4 + k] if flat and k < 4 else Q[e, 4 + k]
                out_segments[m, 0] = 2 * m
                out_segments[m, 1] = 2 * m + 1
                m += 1
            else:
                start = i
            on = bit
        counter += n
    return out_win[:2 * m], out_colors[:2 * m], out_segments[:m], counter
