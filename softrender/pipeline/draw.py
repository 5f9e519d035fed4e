"""Runs one batch of vertices through the stages: vertex -> assemble -> clip -> raster -> fragment.

Inputs arrive as arrays: positions (N, 4) float32 in object space, colours (N, 4) float32, normals
(N, 3) float32 (only while lighting is enabled, else None) and the primitive index lists of
assemble.Primitives. Flat shading is applied by giving every vertex of a
primitive the provoking vertex's colour before clipping, so clipping cannot change it.
"""
import numpy as np

from .. import constants as C
from . import clip as clipping
from .assemble import LINES, TRIANGLES
from .fragment import fragment_ops
from .raster import raster_triangles
from .raster_lines import raster_lines
from .raster_points import point_sizes, raster_points
from .stipple import segment_resets
from .vertex import clipped_window, transform


def run(ctx, positions: np.ndarray, colors: np.ndarray, normals, prims, materials=None,
        constant_colors: int = 0) -> None:
    """Draw the batch. Its first `constant_colors` vertices take the colour as a constant of the
    draw (the current colour), the others as a per-vertex attribute: Mesa clamps the two apart."""
    state = ctx.state
    fb = ctx.framebuffer
    points, lines, lines_provoking, tris, tris_provoking = prims.arrays()
    if not (len(points) or len(lines) or len(tris)):
        return
    clip, win, codes = transform(positions, state.stacks[C.GL_MODELVIEW].top,
                                 state.stacks[C.GL_PROJECTION].top, state.viewport,
                                 state.depth_range, fb.height)
    flat = state.shade_model == C.GL_FLAT
    if prims.quad_blocks or prims.strip_blocks:
        prims.resplit_quads(tris, codes, flat)
    back = None
    if state.lighting:
        # Lighting (pipeline/lighting.py) replaces the colours by lit ones, already clamped as Mesa
        # clamps them; with two-sided lighting `back` holds the back faces' colours.
        vary, back = _lit_colors(state, positions, colors, normals, materials)
    else:
        vary = _clamped_colors(colors, constant_colors)
    fops = fragment_ops(state)
    bounds = _bounds(fb)
    vertices = (clip, win, codes, vary)
    tri_vertices = vertices
    stipple = _line_stipple(state)
    resets = segment_resets(prims.lines) if stipple[0] else NO_RESETS
    sizes = None
    if len(tris) and back is not None:      # two-sided lighting: each triangle picks its side's colours
        tri_vertices, tris, tris_provoking = _choose_faces(state, vertices, back, tris, tris_provoking)
    # GL's order: the runs one after another (a run is one kind of primitive; see assemble.py)
    for kind, first, end in prims.runs:
        if kind == TRIANGLES:
            _triangles(state, tri_vertices, tris[first:end],
                       tris_provoking[first:end] if flat else None, bounds, fb, fops)
        elif kind == LINES:
            _lines(ctx, vertices, lines[first:end],
                   lines_provoking[first:end] if flat else None, stipple,
                   resets[first:end] if stipple[0] else resets, bounds, fb, fops)
        else:
            if sizes is None:
                sizes = point_sizes(state, positions, state.stacks[C.GL_MODELVIEW].top)
            _points(state, vertices, points[first:end], sizes, bounds, fb, fops)


def _clamped_colors(colors, constant_colors):
    """Vertex colours clamped to [0, 1] before interpolation (MESA_RULES). A NaN channel comes
    out as 1 from a per-vertex colour and as 0 from a constant one (measured on llvmpipe: the
    current colour set outside glBegin/glEnd, or with no colour array)."""
    clamped = np.clip(np.nan_to_num(colors, nan=1.0, posinf=1.0, neginf=0.0), 0.0, 1.0).astype(np.float32)
    if constant_colors:
        head = colors[:constant_colors]
        clamped[:constant_colors][np.isnan(head)] = 0.0
    return clamped


# -- lighting ------------------------------------------------------------------------------------

def _lit_colors(state, positions, colors, normals, materials):
    from .lighting import light_vertices
    if normals is None:
        try:
            normal = np.asarray(state.normal, dtype=np.float32)
        except (TypeError, ValueError):
            from ..context import BatchValueError
            raise BatchValueError(state.normal) from None
        normals = np.broadcast_to(normal, (positions.shape[0], 3))
    return light_vertices(state, positions, colors, normals, materials)


def _choose_faces(state, vertices, back, tris, provoking):
    """Two-sided lighting: each triangle takes the back colours when it faces away.

    The facing is the sign of the triangle's window-space area, computed from clip coordinates as
    det[x y w] (the area's sign times sign(w0 w1 w2)): the pieces clipping cuts from a triangle
    share it, so it is also right for triangles that cross the eye plane. Front faces are counter-
    clockwise (glFrontFace's GL_CCW). Back-facing triangles index a second copy of the vertices
    that carries the back colours.
    """
    clip, win, codes, front = vertices
    xyw = clip[:, (0, 1, 3)].astype(np.float64)
    a, b, c = xyw[tris[:, 0]], xyw[tris[:, 1]], xyw[tris[:, 2]]
    det = np.einsum("ij,ij->i", a, np.cross(b, c))
    ccw = getattr(state, "front_face", C.GL_CCW) == C.GL_CCW
    is_back = (det < 0) if ccw else (det > 0)
    if not is_back.any():
        return vertices, tris, provoking
    offset = (is_back * clip.shape[0]).astype(tris.dtype)
    doubled = tuple(np.concatenate([v, v]) for v in (clip, win, codes)) + (np.concatenate([front, back]),)
    return doubled, tris + offset[:, None], (provoking + offset if provoking is not None else None)


def _bounds(fb) -> np.ndarray:
    """The pixels a primitive may write: the framebuffer (llvmpipe's draw regions; the viewport
    is not among them, so a wide point or line may spill past it, as in Mesa)."""
    return np.array([0, 0, fb.width, fb.height], dtype=np.int64)


def _flat(vertices, prims, provoking):
    """Give each primitive its own vertices, all in its provoking vertex's colour."""
    clip, win, codes, vary = vertices
    ids = prims.reshape(-1)
    per_prim = prims.shape[1]
    flat_vary = np.repeat(vary[provoking], per_prim, axis=0)
    return ((clip[ids], win[ids], codes[ids], flat_vary),
            np.arange(len(ids), dtype=np.int32).reshape(-1, per_prim))


def _clipped(state, vertices, prims, clip_kernel, height):
    """Primitives inside the frustum keep their vertices; crossing ones are clipped into new ones,
    appended with their own window coordinates, each in its place among the others. Returns
    (window coordinates, varyings, primitives)."""
    clip, win, codes, vary = vertices
    if not codes.any():
        return win, vary, prims
    new_clip, new_vary, prims = clip_kernel(clip, vary, np.ascontiguousarray(prims), codes, clip.shape[0])
    if not len(new_clip):
        return win, vary, prims
    new_win = clipped_window(new_clip, state.viewport, state.depth_range, height)
    return np.concatenate([win, new_win]), np.concatenate([vary, new_vary]), prims


def _triangles(state, vertices, tris, provoking, bounds, fb, fops):
    if provoking is not None:
        vertices, tris = _flat(vertices, tris, provoking)
    win, vary, tris = _clipped(state, vertices, tris, clipping.clip_triangles, fb.height)
    if len(tris) == 0:
        return
    persp = bool(np.any(win[:, 3] != win[0, 3]))
    raster_triangles(np.ascontiguousarray(tris), win, vary, persp, bounds, fb.color32, fb.depth, fops)


NO_RESETS = np.zeros(0, dtype=np.uint8)


def _line_stipple(state):
    """(factor, pattern) for raster_lines; factor 0 while GL_LINE_STIPPLE is off."""
    if C.GL_LINE_STIPPLE not in state.enabled:
        return (0, 0xFFFF)
    return (int(state.line.stipple_repeat[0]), int(state.line.stipple_pattern[0]))


def _clipped_with_resets(state, vertices, segs, resets, height):
    """_clipped for stippled lines, which also keeps the stipple reset flags of the segments that
    survive (a segment clipped away takes its reset along, as in Mesa). A marker segment after
    each one, at an added vertex inside the volume, is always kept: the markers count the input
    segments off."""
    clip, win, codes, vary = vertices
    if not codes.any():
        return win, vary, segs, resets
    n = len(clip)
    marked = np.full((2 * len(segs), 2), n, dtype=np.int32)
    marked[0::2] = segs
    inside = (np.concatenate([clip, [[0.0, 0.0, 0.0, 1.0]]]).astype(clip.dtype),
              np.concatenate([win, win[:1] * 0]), np.concatenate([codes, codes[:1] * 0]),
              np.concatenate([vary, vary[:1] * 0]))
    win, vary, out = _clipped(state, inside, marked, clipping.clip_lines, height)
    is_marker = (out[:, 0] == n) & (out[:, 1] == n)
    source = np.cumsum(is_marker)[~is_marker]
    return win, vary, out[~is_marker], resets[source]


def _lines(ctx, vertices, segs, provoking, stipple, resets, bounds, fb, fops):
    state = ctx.state
    if provoking is not None:
        vertices, segs = _flat(vertices, segs, provoking)
    if stipple[0]:
        win, vary, segs, resets = _clipped_with_resets(state, vertices, segs, resets, fb.height)
    else:
        win, vary, segs = _clipped(state, vertices, segs, clipping.clip_lines, fb.height)
    if len(segs) == 0:
        return
    # Mesa's stipple stage keeps its counter from draw to draw: a strip whose first segment was
    # clipped away goes on from where the previous stippled line stopped
    smooth = int(C.GL_LINE_SMOOTH in state.enabled)
    ctx.stipple_counter = raster_lines(win, vary, np.ascontiguousarray(segs), 0,
                                       float(state.line_width), smooth, stipple, resets,
                                       fb.color32, fb.depth, fops, bounds, 1,
                                       getattr(ctx, "stipple_counter", 0))


def _points(state, vertices, points, sizes, bounds, fb, fops):
    """A point is kept or dropped whole, on its centre."""
    _, win, codes, vary = vertices
    inside = points[codes[points] == 0]
    if len(inside):
        raster_points(win[inside], np.ascontiguousarray(vary[inside]),
                      np.concatenate([sizes[:1], sizes[1:][inside]]) if len(sizes) > 1 else sizes,
                      int(C.GL_POINT_SMOOTH in state.enabled), fb.color32, fb.depth, fops, bounds)
