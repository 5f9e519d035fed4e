"""Feedback: the slot after clipping where the rasterizers would be, in GL_FEEDBACK mode.

As Mesa's state tracker does (st_cb_feedback.c, main/feedback.c): each primitive that reaches the
slot (after clipping, culling, polygon offset and polygon mode, pipeline/unfilled.py; never line
stipple or wide lines and points, which its draw context switches off) is written to the feedback
buffer as a token and its vertices, token for token:
- a triangle: GL_POLYGON_TOKEN, 3, then its vertices in the draw module's order;
- a line: GL_LINE_TOKEN, or GL_LINE_RESET_TOKEN where the draw module resets the stipple counter
  (only the first edge of a polygon-mode LINE triangle that starts a primitive: measured, a
  GL_LINES or GL_LINE_STRIP draw gives none), then its two vertices;
- a point: GL_POINT_TOKEN and its vertex.
A vertex is x, y (GL's window coordinates, y up), then per glFeedbackBuffer's type the window z,
the clip w (1 / (1/w), in float32), the colour (as the vertex stage gives it: lit and clamped;
flat shading does not reach feedback) and texture unit 0's coordinates (after texgen and the
texture matrix while the unit textures, else the vertex's own). glBitmap, glDrawPixels and
glCopyPixels write their tokens with the raster position (gl_pixel_calls.py).
"""
import numpy as np

from .. import constants as C
from ..state.select import FEEDBACK_TYPES

F32 = np.float32


class FeedbackSlot:
    """Receives the clipped primitives of a draw in GL_FEEDBACK mode. `texcoord_column`: the
    column of `vary` where unit 0's (s, t, r, q) are (None: the type has no texture)."""

    def __init__(self, select, texcoord_column=None):
        self.select = select
        self.has_z, self.has_w, self.has_color, self.has_texture = FEEDBACK_TYPES[select.feedback_type]
        self.texcoord_column = texcoord_column

    def vertices(self, win, vary, ids) -> np.ndarray:
        """(len(ids), k) float32: each vertex's values in the type's layout."""
        columns = [win[ids, 0], win[ids, 1]]
        if self.has_z:
            columns.append(win[ids, 2])
        if self.has_w:
            with np.errstate(divide="ignore", invalid="ignore"):
                columns.append(F32(1.0) / win[ids, 3].astype(F32))
        values = np.stack(columns, axis=1).astype(F32)
        if self.has_color:
            values = np.concatenate([values, vary[ids, :4].astype(F32)], axis=1)
        if self.has_texture:
            c = self.texcoord_column
            values = np.concatenate([values, vary[ids, c:c + 4].astype(F32)], axis=1)
        return values

    def _records(self, tokens, win, vary, prims):
        """Write one record per primitive: its token(s) then its vertices' values."""
        n, per = prims.shape
        values = self.vertices(win, vary, prims.reshape(-1)).reshape(n, -1)
        self.select.feedback(np.concatenate([tokens, values], axis=1))

    def triangles(self, win, vary, tris, resets=None):
        head = np.tile(np.array([C.GL_POLYGON_TOKEN, 3], dtype=F32), (len(tris), 1))
        self._records(head, win, vary, tris)

    def lines(self, win, vary, segs, resets=None):
        """`resets`: unfilled._line_resets' marks (a segment each, then whether one is pending
        after them); a reset still pending from earlier primitives marks the first segment."""
        marks = np.zeros(len(segs) + 1, dtype=bool) if resets is None else resets.copy()
        marks[0] |= self.select.line_reset_pending
        self.select.line_reset_pending = bool(marks[-1])
        tokens = np.full((len(segs), 1), C.GL_LINE_TOKEN, dtype=F32)
        tokens[marks[:len(segs)], 0] = C.GL_LINE_RESET_TOKEN
        if len(segs):
            self._records(tokens, win, vary, segs)

    def points(self, win, vary):
        ids = np.arange(len(win))
        tokens = np.full((len(ids), 1), C.GL_POINT_TOKEN, dtype=F32)
        self._records(tokens, win, vary, ids[:, None])


def pixel_token(select, token: int, raster):
    """glBitmap, glDrawPixels, glCopyPixels in GL_FEEDBACK mode: the token and the raster
    position, colour and unit 0's texture coordinates, in the buffer's type."""
    has_z, has_w, has_color, has_texture = FEEDBACK_TYPES[select.feedback_type]
    x, y, z, w = raster.position
    values = [token, x, y] + [z] * has_z + [w] * has_w
    if has_color:
        values += list(raster.color)
    if has_texture:
        values += list(raster.texcoords[0])
    select.feedback(values)


def stipple_resets(prims, n_tris: int) -> np.ndarray:
    """unfilled.RESET_BIT for each triangle of the batch that starts a primitive as Mesa's draw
    module flags it (draw_decompose: every triangle of GL_TRIANGLES, strips and fans, the first
    half of each quad, the first triangle of a polygon)."""
    from .unfilled import RESET_BIT
    bits = np.zeros(n_tris, dtype=np.uint8)
    for first, count, mode in prims.tri_blocks:
        if mode in (C.GL_QUADS, C.GL_QUAD_STRIP):
            bits[first:first + count:2] = RESET_BIT
        elif mode == C.GL_POLYGON:
            bits[first] = RESET_BIT
        else:
            bits[first:first + count] = RESET_BIT
    return bits


def texcoord_column(state, layout, units, vary, back, positions, normals, given):
    """Where unit 0's texture coordinates are in `vary` for a feedback type with texture:
    (column or None, vary, back). While unit 0 textures they are already there (after texgen and
    its matrix); otherwise Mesa's vertex program passes the vertex's own through, which are added
    as four more columns (so that clipping interpolates them too)."""
    if not FEEDBACK_TYPES[state.select.feedback_type][3]:
        return None, vary, back
    if units and units[0][0] == 0:
        return layout.texcoords, vary, back
    coords = given.get(0)
    if coords is None:
        coords = np.broadcast_to(np.asarray(state.textures.units[0].current_texcoord, dtype=F32),
                                 (len(vary), 4))
    column = vary.shape[1]
    vary = np.concatenate([vary, coords], axis=1)
    if back is not None:
        back = np.concatenate([back, coords], axis=1)
    return column, vary, back
