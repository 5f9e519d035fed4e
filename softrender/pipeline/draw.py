"""Runs one batch of vertices through the stages: vertex -> assemble -> clip -> raster -> fragment
(with polygon mode GL_LINE or GL_POINT, clipped triangles go through pipeline/unfilled.py first).

Inputs arrive as arrays: positions (N, 4) float32 in object space, colours (N, 4) float32, normals
(N, 3) float32 (only while lighting is enabled, else None) and the primitive index lists of
assemble.Primitives. Flat shading is applied by giving every vertex of a
primitive the provoking vertex's colour before clipping, so clipping cannot change it.
"""
import numpy as np

from .. import constants as C
from . import clip as clipping
from . import unfilled
from .assemble import LINES, TRIANGLES
from .fragment import fragment_ops
from .raster import raster_triangles
from .raster_lines import raster_lines
from .raster_points import raster_points
from .vertex import clipped_window, transform


def run(ctx, positions: np.ndarray, colors: np.ndarray, normals, prims, materials=None,
        constant_colors: int = 0, edge_flags=None) -> None:
    """Draw the batch. Its first `constant_colors` vertices take the colour as a constant of the
    draw (the current colour), the others as a per-vertex attribute: Mesa clamps the two apart.
    `edge_flags`: one bool per vertex (glEdgeFlag), or None when every flag is set."""
    state = ctx.state
    fb = ctx.framebuffer
    points, lines, lines_provoking, tris, tris_provoking = prims.arrays()
    if not (len(points) or len(lines) or len(tris)):
        return
    projection = state.stacks[C.GL_PROJECTION].top
    clip, win, codes = transform(positions, state.stacks[C.GL_MODELVIEW].top, projection,
                                 state.viewport, state.depth_range, fb.height)
    planes = _user_planes(state, projection, clip, codes)
    flat = state.shade_model == C.GL_FLAT
    polygon_modes = unfilled.active(state)
    if prims.quad_blocks or prims.strip_blocks:
        prims.resplit_quads(tris, codes, flat, through_pipeline=polygon_modes)
    edges = prims.edge_masks(tris, edge_flags) if polygon_modes and len(tris) else None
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
    if len(tris) and back is not None:      # two-sided lighting: each triangle picks its side's colours
        tri_vertices, tris, tris_provoking = _choose_faces(state, vertices, back, tris, tris_provoking)
    # GL's order: the runs one after another (a run is one kind of primitive; see assemble.py)
    for kind, first, end in prims.runs:
        if kind == TRIANGLES:
            _triangles(state, tri_vertices, tris[first:end],
                       tris_provoking[first:end] if flat else None, bounds, fb, fops, planes,
                       edges[first:end] if edges is not None else None)
        elif kind == LINES:
            _lines(state, vertices, lines[first:end],
                   lines_provoking[first:end] if flat else None, bounds, fb, fops, planes)
        else:
            _points(state, vertices, points[first:end], bounds, fb, fops)


def _user_planes(state, projection, clip, codes):
    """The planes the clipper takes: (user planes in clip space, how many planes to test). With
    user planes enabled their bits join the outcodes."""
    user = clipping.user_planes(state, projection)
    if user is None:
        return clipping.NO_PLANES, clipping.N_PLANES
    planes, enabled = user
    clipping.user_outcodes(clip, planes, enabled, codes)
    return planes, clipping.ALL_PLANES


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


def _clipped(state, vertices, prims, clip_kernel, height, planes, *per_prim):
    """Primitives inside the frustum and user planes keep their vertices; crossing ones are
    clipped into new ones, appended with their own window coordinates, each in its place among
    the others. `per_prim`: arrays of one value per primitive that the kernel carries along (the
    edge masks of clip_triangles). Returns (window coordinates, varyings, primitives, *per_prim)."""
    clip, win, codes, vary = vertices
    if not codes.any():
        return (win, vary, prims) + per_prim
    new_clip, new_vary, *clipped = clip_kernel(clip, vary, np.ascontiguousarray(prims), codes,
                                              clip.shape[0], *planes, *per_prim)
    if len(new_clip):
        new_win = clipped_window(new_clip, state.viewport, state.depth_range, height)
        win, vary = np.concatenate([win, new_win]), np.concatenate([vary, new_vary])
    return (win, vary, *clipped)


def _triangles(state, vertices, tris, provoking, bounds, fb, fops, planes, edges):
    """Triangles, clipped; with polygon mode LINE or POINT (`edges` given) through
    pipeline/unfilled.py, which turns them into the pieces to draw."""
    if provoking is not None:
        vertices, tris = _flat(vertices, tris, provoking)
    masks = clipping.NO_EDGES if edges is None else edges
    win, vary, tris, masks = _clipped(state, vertices, tris, clipping.clip_triangles, fb.height,
                                      planes, masks)
    if len(tris) == 0:
        return
    if edges is None:
        _draw_triangles(win, vary, tris, bounds, fb, fops)
        return
    for kind, piece_win, piece_vary, piece in unfilled.split(state, win, vary, tris, masks, fb.height):
        if kind == TRIANGLES:
            _draw_triangles(piece_win, piece_vary, piece, bounds, fb, fops)
        elif kind == LINES:
            _draw_lines(state, piece_win, piece_vary, piece, bounds, fb, fops)
        else:
            _draw_points(state, piece_win[piece], piece_vary[piece], bounds, fb, fops)


def _draw_triangles(win, vary, tris, bounds, fb, fops):
    persp = bool(np.any(win[:, 3] != win[0, 3]))
    raster_triangles(np.ascontiguousarray(tris), win, vary, persp, bounds, fb.color32, fb.depth, fops)


def _lines(state, vertices, segs, provoking, bounds, fb, fops, planes):
    if provoking is not None:
        vertices, segs = _flat(vertices, segs, provoking)
    win, vary, segs = _clipped(state, vertices, segs, clipping.clip_lines, fb.height, planes)
    if len(segs) == 0:
        return
    _draw_lines(state, win, vary, segs, bounds, fb, fops)


def _draw_lines(state, win, vary, segs, bounds, fb, fops):
    raster_lines(win, vary, np.ascontiguousarray(segs), 0, float(state.line_width),
                 fb.color32, fb.depth, fops, bounds)


def _points(state, vertices, points, bounds, fb, fops):
    """A point is kept or dropped whole, on its centre (by the frustum and the user planes)."""
    _, win, codes, vary = vertices
    inside = points[codes[points] == 0]
    if len(inside):
        _draw_points(state, win[inside], vary[inside], bounds, fb, fops)


def _draw_points(state, win, vary, bounds, fb, fops):
    raster_points(win, np.ascontiguousarray(vary), float(state.point_size),
                  fb.color32, fb.depth, fops, bounds)
