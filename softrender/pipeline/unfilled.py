"""Polygon mode LINE and POINT: clipped triangles become their edges or their corners.

While either face's polygon mode is not GL_FILL, Mesa sends every triangle through its draw
module's stages after clipping (draw_pipe_validate.c: cull, offset, flat shading, unfilled), and
so does this module, for the triangles of such a batch:

- Facing comes from the determinant of the clipped triangle in llvmpipe's y-down window space,
  det = ex * fy - ey * fx with e = v0 - v2, f = v1 - v2, in float32 (draw_pipe_cull.c): a face
  counter-clockwise in GL's y-up window has det < 0 (measured).
- Culling (GL_CULL_FACE): a triangle of the culled face is dropped; one of zero area counts as a
  back face. Without GL_CULL_FACE nothing is dropped, not even a zero-area triangle.
- The polygon mode is the front face's when det < 0 under GL_CCW (det >= 0 under GL_CW)
  (draw_pipe_unfilled.c; a zero-area triangle takes the back face's mode under GL_CCW).
- Polygon offset for the face's mode (GL_POLYGON_OFFSET_FILL, _LINE, _POINT) moves the window z
  of the triangle's own copies of its vertices by units * 2 / (2^24 - 1) + factor * max(|dz/dx|,
  |dz/dy|), clamped to [0, 1] (draw_pipe_offset.c, float32). In this path llvmpipe leaves the
  offset of filled triangles to the draw module too, so GL_FILL triangles here come offset.
- A LINE triangle gives its edges 2, 0, 1 (v2 -> v0, v0 -> v1, v1 -> v2), a POINT triangle its
  vertices 0, 1, 2, each only where the triangle's edge mask has the edge's bit (see
  pipeline/clip.py and assemble.Primitives.edge_masks).

The result keeps GL's order: consecutive triangles of one mode form one piece, drawn in turn by
the triangle, line or point rasterizer.
"""
import numpy as np

from .. import constants as C
from .assemble import LINES, POINTS, TRIANGLES

F32 = np.float32
MRD = 1.0 / ((1 << 24) - 1)     # the minimum resolvable depth difference of a 24-bit buffer

# A triangle's edges as drawn in LINE mode, with their bit in the edge mask; its corners in POINT mode.
_EDGE_ENDS = np.array([[2, 0], [0, 1], [1, 2]])
_EDGE_BITS = np.array([4, 1, 2], dtype=np.uint8)
# An edge-mask bit beyond the three edges: the triangle starts a primitive (Mesa's
# DRAW_PIPE_RESET_STIPPLE), set in feedback mode (pipeline/feedback.py); clipping keeps it on
# triangles it leaves whole and gives it to the first piece of each one it cuts (emit_poly).
RESET_BIT = np.uint8(8)
_CORNER_BITS = np.array([1, 2, 4], dtype=np.uint8)
_MODE_KIND = {C.GL_FILL: TRIANGLES, C.GL_LINE: LINES, C.GL_POINT: POINTS}
_OFFSET_CAPABILITY = {C.GL_FILL: C.GL_POLYGON_OFFSET_FILL, C.GL_LINE: C.GL_POLYGON_OFFSET_LINE,
                      C.GL_POINT: C.GL_POLYGON_OFFSET_POINT}


def active(state) -> bool:
    """Whether triangles take this path: a polygon mode other than GL_FILL on either face."""
    return state.polygon.mode != (C.GL_FILL, C.GL_FILL)


def determinants(win, tris, height) -> np.ndarray:
    """Each triangle's window-space determinant as draw_pipe_cull.c computes it (y down, float32)."""
    x = win[:, 0].astype(F32)
    y = (height - win[:, 1]).astype(F32)
    v0, v1, v2 = tris[:, 0], tris[:, 1], tris[:, 2]
    with np.errstate(invalid="ignore", over="ignore"):
        ex, ey = x[v0] - x[v2], y[v0] - y[v2]
        fx, fy = x[v1] - x[v2], y[v1] - y[v2]
        return ex * fy - ey * fx


def _front_ccw_down(state) -> bool:
    """Whether front faces have det < 0 in this y-down space: under GL_CCW (measured)."""
    return state.polygon.front_face[0] == C.GL_CCW


def culled(state, det) -> np.ndarray:
    """Which triangles GL_CULL_FACE drops, as draw_pipe_cull.c decides (zero area: a back face)."""
    if C.GL_CULL_FACE not in state.enabled:
        return np.zeros(det.shape, dtype=bool)
    mode = state.polygon.cull_face_mode[0]
    cull_front = mode in (C.GL_FRONT, C.GL_FRONT_AND_BACK)
    cull_back = mode in (C.GL_BACK, C.GL_FRONT_AND_BACK)
    front = (det < 0) == _front_ccw_down(state)
    return np.where(det != 0, np.where(front, cull_front, cull_back), cull_back)


def polygon_modes(state, det) -> np.ndarray:
    """The polygon mode of each triangle, by draw_pipe_unfilled.c's facing rule."""
    front_mode, back_mode = state.polygon.mode
    if _front_ccw_down(state):
        front_mode, back_mode = back_mode, front_mode
    return np.where(det >= 0, front_mode, back_mode)


def _offsets(state, z, win, tris, det, height, mrd) -> np.ndarray:
    """Each triangle's depth offset (float32), as draw_pipe_offset.c computes it."""
    factor = F32(state.polygon.offset_factor[0])
    units = F32(float(F32(state.polygon.offset_units[0])) * mrd * 2)
    x = win[:, 0].astype(F32)
    y = (height - win[:, 1]).astype(F32)
    v0, v1, v2 = tris[:, 0], tris[:, 1], tris[:, 2]
    with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
        ex, ey, ez = x[v0] - x[v2], y[v0] - y[v2], z[v0] - z[v2]
        fx, fy, fz = x[v1] - x[v2], y[v1] - y[v2], z[v1] - z[v2]
        a = ey * fz - ez * fy
        b = ez * fx - ex * fz
        inv_det = F32(1.0) / det
        slope = np.maximum(np.abs(a * inv_det), np.abs(b * inv_det))
        return units + slope * factor


def _with_offset(state, win, vary, tris, det, modes, height, mrd):
    """Window coordinates with polygon offset applied where the triangle's mode has it enabled:
    each triangle gets its own three vertices (Mesa offsets copies), (win, vary, tris) for them."""
    offset_modes = [m for m, cap in _OFFSET_CAPABILITY.items() if cap in state.enabled]
    if not offset_modes or (state.polygon.offset_factor[0] == 0 and state.polygon.offset_units[0] == 0):
        return win, vary, tris     # Mesa's state tracker enables offset only for a nonzero one
    apply = np.isin(modes, offset_modes)
    if not apply.any():
        return win, vary, tris
    ids = tris.reshape(-1)
    own_win = win[ids]
    z = win[:, 2].astype(F32)
    offset = _offsets(state, z, win, tris, det, height, mrd)
    with np.errstate(invalid="ignore"):
        moved = z[tris] + offset[:, None]
        moved = np.where(moved > 1, F32(1), np.where(moved < 0, F32(0), moved))
    z_own = np.where(apply[:, None], moved, z[tris])
    own_win[:, 2] = z_own.reshape(-1)
    own_tris = np.arange(len(ids), dtype=np.int32).reshape(-1, 3)
    return own_win, vary[ids], own_tris


def _piece(kind, tris, edges):
    """(indices, resets): see _line_resets (None while no triangle carries RESET_BIT)."""
    if kind == TRIANGLES:
        return tris, None
    if kind == LINES:
        segments = tris[:, _EDGE_ENDS]                       # (n, 3, 2) in drawing order
        shown = (edges[:, None] & _EDGE_BITS) != 0
        return np.ascontiguousarray(segments[shown], dtype=np.int32), _line_resets(shown, edges)
    shown = (edges[:, None] & _CORNER_BITS) != 0
    return np.ascontiguousarray(tris[shown], dtype=np.int32), None


def _line_resets(shown, edges):
    """Mesa's unfilled stage resets the line stipple before the edges of a triangle flagged
    DRAW_PIPE_RESET_STIPPLE: the next segment drawn is marked (GL_LINE_RESET_TOKEN in feedback),
    though it may come later (a flagged triangle with every edge hidden). One bool per segment,
    and one more: whether a reset is still pending after the last."""
    flagged = np.flatnonzero(edges & RESET_BIT)
    if not len(flagged):
        return None
    segment_triangle = np.nonzero(shown)[0]
    first = np.searchsorted(segment_triangle, flagged)
    resets = np.zeros(len(segment_triangle) + 1, dtype=bool)
    resets[first] = True
    return resets


def split(state, win, vary, tris, edges, height, mrd=MRD, keep_resets=False):
    """The clipped triangles `tris` (indices into `win`, `vary`) with their edge masks, as the
    pieces to draw in order: (kind, window coordinates, varyings, indices, resets): triangles
    (n, 3), line segments (n, 2) or points (n,); resets (see _line_resets) or None.
    `mrd`: the depth unit of glPolygonOffset's units; 0 in select and feedback mode, where Mesa's
    state tracker draws through a draw context of its own that no driver gave a depth format
    (measured: the units add nothing there, the factor does). `keep_resets`: keep a LINES piece
    without segments whose reset is still pending (feedback mode)."""
    det = determinants(win, tris, height)
    keep = ~culled(state, det)
    if not keep.all():
        tris, edges, det = tris[keep], edges[keep], det[keep]
    if not len(tris):
        return []
    modes = polygon_modes(state, det)
    win, vary, tris = _with_offset(state, win, vary, tris, det, modes, height, mrd)
    starts = np.concatenate([[0], np.flatnonzero(modes[1:] != modes[:-1]) + 1, [len(modes)]])
    pieces = []
    for first, end in zip(starts[:-1], starts[1:]):
        kind = _MODE_KIND[int(modes[first])]
        indices, resets = _piece(kind, tris[first:end], edges[first:end])
        if len(indices) or keep_resets and resets is not None:
            pieces.append((kind, win, vary, indices, resets))
    return pieces
