"""Picking by raycasting: the named primitives of the last frame under a window position, found
from what the frame drew, with no second render (select mode's answer without its extra pass).

    import softrender
    from softrender import GL, pick
    ctx = softrender.Context(w, h); ctx.make_current()
    pick.enable(ctx)                       # from now on each frame keeps its primitives
    ... glClear, draw named objects (glInitNames, glPushName, glLoadName, glPopName) ...
    for near, far, names in pick.raycast(x, y):     # GL window coordinates: origin bottom left
        ...

While picking is enabled (`enable`), the pipeline hands the recorder every primitive it gives the
rasterizers, as they get it: after clipping (frustum and user planes), in window coordinates,
triangles culled as drawn, polygon mode GL_LINE / GL_POINT already turned into edges or corners.
Each primitive is kept with the name stack in effect when it was drawn: `state.select.drawn_names`,
the stack as the program's name calls build it in every render mode (GL ignores them outside
GL_SELECT, and so do its queries; see softrender/state/select.py). Disabled, none of this exists:
the draw path tests one attribute per draw.

A frame begins at each glClear (of any buffer) in GL_RENDER mode: raycast looks at what was drawn
since the last clear, which is what a window shows after its swap. `new_frame` starts one by hand.
Draws in GL_SELECT or GL_FEEDBACK mode are not part of any frame (they draw nothing).

The ray through window position (x, y) is the un-projection of its near and far points (x, y, 0)
and (x, y, 1): in window space a line parallel to z, so it is tested there, in two dimensions,
against the primitives as the rasterizers got them, and depths are window z. The ray has the
aperture select mode has under gluPickMatrix(x, y, width, height): the rectangle of that size
centred on (x, y) (by default 1 x 1: the pixel, for a pixel's centre). A primitive is hit when it
meets the rectangle (closed), by the rule select mode uses: a triangle or a line by its clipped
shape, a point by its centre (its size and a line's width do not count). A record's near and far
are the least and greatest window z of the hit primitives within the rectangle (the vertices of
each one clipped to it), per run of primitives drawn under one name stack (select mode writes a
record at every name call), scaled to 0..2^32-1 as Mesa's select records store depth and read back
as PyOpenGL reads them (raw / (2^32 - 1)); the records come nearest first. These are exactly the
numbers select mode finds with gluPickMatrix at the same position, up to the rounding of its
clip-space clipping (tests/test_raycast.py measures both).

A position outside the viewport that a primitive was drawn with hits nothing of it. glBitmap,
glDrawPixels and glCopyPixels, which select mode counts as hits at the raster position, are not
primitives here. Polygon offset: filled triangles are kept without it (llvmpipe adds it to each
fragment's depth); the edges and corners of polygon mode GL_LINE / GL_POINT carry it, as drawn.
"""
from __future__ import annotations

import math

import numpy as np

from . import constants as C
from .gl_select_calls import SelectRecord
from .pipeline import unfilled
from .state.select import depth_word


class PickingDisabled(RuntimeError):
    """raycast on a context whose picking was never enabled."""


# -- enabling ------------------------------------------------------------------------------------

def _context(ctx):
    if ctx is None:
        from .context import current_context
        ctx = current_context()
        if ctx is None:
            raise PickingDisabled("no current context: make a softrender.Context current first")
    return ctx


def enable(ctx=None) -> "FrameRecorder":
    """Keep each frame's primitives for raycast on `ctx` (the current context by default), from
    the next draw on. Enabling twice keeps the frame."""
    ctx = _context(ctx)
    if ctx.pick_recorder is None:
        ctx.flush()
        ctx.pick_recorder = FrameRecorder(ctx)
    return ctx.pick_recorder


def disable(ctx=None) -> None:
    """Stop keeping primitives and drop the frame."""
    ctx = _context(ctx)
    ctx.flush()
    ctx.pick_recorder = None


def enabled(ctx=None) -> bool:
    return _context(ctx).pick_recorder is not None


def new_frame(ctx=None) -> None:
    """Start a new frame by hand: what was drawn so far is forgotten."""
    _recorder(_context(ctx)).new_frame()


def _recorder(ctx) -> "FrameRecorder":
    recorder = ctx.pick_recorder
    if recorder is None:
        raise PickingDisabled("picking is not enabled for this context: call "
                              "softrender.pick.enable(ctx) before drawing the frame")
    return recorder


# -- the frame -----------------------------------------------------------------------------------

TRIANGLE, LINE, POINT = 3, 2, 1        # vertices per primitive


class FrameRecorder:
    """A context's primitives since its last clear, each with its name group: the run of draws
    between two name calls, whose name stack `groups` holds."""

    def __init__(self, ctx):
        self.ctx = ctx
        self.new_frame()

    def new_frame(self) -> None:
        self.chunks = []     # (vertices per primitive, (n, k, 3) window x y z, group, viewport)
        self.groups = []     # each group's name stack: the tuple state.select.drawn_names held

    # what the pipeline hands over, in window coordinates (x, y up, z, 1/w rows)
    def triangles(self, win, tris, culled_here: bool) -> None:
        """Clipped triangles; `culled_here`: GL_CULL_FACE still applies (the rasterizer would cull
        them), by the draw module's facing rule that select mode follows."""
        if culled_here:
            det = unfilled.determinants(win, tris, self.ctx.framebuffer.height)
            tris = tris[~unfilled.culled(self.ctx.state, det)]
        self._keep(TRIANGLE, win[tris][:, :, :3])

    def lines(self, win, segs) -> None:
        self._keep(LINE, win[segs][:, :, :3])

    def points(self, win) -> None:
        self._keep(POINT, win[:, None, :3])

    def _keep(self, kind: int, vertices) -> None:
        state = self.ctx.state
        if len(vertices) and state.select.render_mode == C.GL_RENDER:
            names = state.select.drawn_names
            if not self.groups or self.groups[-1] is not names:    # a name call came between
                self.groups.append(names)
            self.chunks.append((kind, np.array(vertices, dtype=np.float64),
                                len(self.groups) - 1, tuple(state.viewport)))

    # the ray
    def cast(self, x: float, y: float, width: float, height: float) -> list:
        box = (x - width / 2, y - height / 2, x + width / 2, y + height / 2)
        near = np.full(len(self.groups), np.inf)
        far = np.full(len(self.groups), -np.inf)
        for kind, vertices, group, (vx, vy, vw, vh) in self.chunks:
            if not (vx <= x <= vx + vw and vy <= y <= vy + vh):
                continue
            low, high = _depths_within(kind, vertices, box)
            if low is not None:
                near[group] = min(near[group], low)
                far[group] = max(far[group], high)
        hits = np.flatnonzero(np.isfinite(near))
        order = hits[np.argsort(near[hits], kind="stable")]
        return [SelectRecord(depth_word(near[g]), depth_word(far[g]),
                             [np.uint32(n) for n in self.groups[g]]) for g in order]


def raycast(x, y, width=1.0, height=1.0, ctx=None) -> list:
    """The hits of the ray through window position (x, y) (GL's window coordinates: origin at the
    bottom left of the window, y up; a pixel (i, j) has its centre at (i + 0.5, j + 0.5)) on the
    frame that `ctx` (the current context by default) drew since its last clear, nearest first,
    as select records: near, far, names (see the module docstring). `width`, `height`: the ray's
    aperture, as gluPickMatrix's region (1 x 1 by default). A position outside the viewport, or
    not a finite number, hits nothing. Picking must be enabled (`enable`) before the frame is drawn."""
    ctx = _context(ctx)
    recorder = _recorder(ctx)
    try:
        x, y, width, height = (float(v) for v in (x, y, width, height))
    except (TypeError, ValueError):
        raise TypeError(f"raycast takes numbers, not {(x, y, width, height)!r}") from None
    if not all(math.isfinite(v) for v in (x, y, width, height)) or width <= 0 or height <= 0:
        return []
    ctx.flush()                 # the batch drawn but not yet flushed belongs to the frame
    return recorder.cast(x, y, width, height)


# -- geometry: what of a primitive lies in the box ------------------------------------------------

def _depths_within(kind: int, vertices: np.ndarray, box) -> tuple:
    """The least and greatest window z over the parts of these primitives inside `box`, or
    (None, None) when none meets it. Each primitive's part inside is convex, so its extreme
    depths are at its corners: the primitive's vertices inside the box, the crossings of its
    edges with the box's sides, and (triangles) the box's corners inside the triangle."""
    x0, y0, x1, y1 = box
    xy = vertices[:, :, :2]
    near = (xy[:, :, 0].min(1) <= x1) & (xy[:, :, 0].max(1) >= x0) & \
           (xy[:, :, 1].min(1) <= y1) & (xy[:, :, 1].max(1) >= y0)
    v = vertices[near]
    if not len(v):
        return None, None
    candidates = [_inside(v, box)]
    if kind == LINE:
        candidates.append(_edge_crossings(v[:, 0], v[:, 1], box))
    elif kind == TRIANGLE:
        for a, b in ((0, 1), (1, 2), (2, 0)):
            candidates.append(_edge_crossings(v[:, a], v[:, b], box))
        candidates.append(_corners_inside(v, box))
    z = np.concatenate(candidates, axis=1)
    if np.isnan(z).all():
        return None, None
    z = z.astype(np.float32)          # Mesa's window z (clipped vertices included) is float32
    return float(np.nanmin(z)), float(np.nanmax(z))


def _inside(v, box):
    """(n, k) z of each vertex inside the box, NaN outside."""
    x0, y0, x1, y1 = box
    x, y = v[:, :, 0], v[:, :, 1]
    return np.where((x >= x0) & (x <= x1) & (y >= y0) & (y <= y1), v[:, :, 2], np.nan)


def _edge_crossings(p, q, box):
    """(n, 4) z where the segments p -> q (n, 3) cross the box's four sides, NaN where not."""
    x0, y0, x1, y1 = box
    out = np.full((len(p), 4), np.nan)
    d = q - p
    with np.errstate(divide="ignore", invalid="ignore"):
        for column, (axis, level) in enumerate(((0, x0), (0, x1), (1, y0), (1, y1))):
            other = 1 - axis
            t = (level - p[:, axis]) / d[:, axis]
            across = p[:, other] + t * d[:, other]
            low, high = (y0, y1) if axis == 0 else (x0, x1)
            ok = (t >= 0) & (t <= 1) & (across >= low) & (across <= high)
            out[:, column] = np.where(ok, p[:, 2] + t * d[:, 2], np.nan)
    return out


def _corners_inside(v, box):
    """(n, 4) z of the triangle's plane at each box corner inside the triangle, NaN elsewhere
    (and for triangles of zero area, whose part inside the box the edges already bound)."""
    x0, y0, x1, y1 = box
    a, b, c = v[:, 0], v[:, 1], v[:, 2]
    ab, ac = b - a, c - a
    det = ab[:, 0] * ac[:, 1] - ac[:, 0] * ab[:, 1]
    out = np.full((len(v), 4), np.nan)
    with np.errstate(divide="ignore", invalid="ignore"):
        for column, (px, py) in enumerate(((x0, y0), (x1, y0), (x0, y1), (x1, y1))):
            dx, dy = px - a[:, 0], py - a[:, 1]
            u = (dx * ac[:, 1] - ac[:, 0] * dy) / det        # weight of b
            w = (ab[:, 0] * dy - dx * ab[:, 1]) / det        # weight of c
            ok = (det != 0) & (u >= 0) & (w >= 0) & (u + w <= 1)
            out[:, column] = np.where(ok, a[:, 2] + u * ab[:, 2] + w * ac[:, 2], np.nan)
    return out
