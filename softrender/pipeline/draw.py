"""Runs one batch of vertices through the stages: vertex -> assemble -> clip -> raster -> fragment.

Inputs arrive as arrays: positions (N, 4) float32 in object space, colours (N, 4) float32, normals
(N, 3) float32 (only while lighting is enabled, else None) and the primitive index lists of
assemble.Primitives. Flat shading is applied by giving every vertex of a
primitive the provoking vertex's colour before clipping, so clipping cannot change it.
"""
import numpy as np

from .. import constants as C
from . import clip as clipping
from .fragment import fragment_ops
from .raster import raster_triangles
from .vertex import to_clip, to_window


def run(ctx, positions: np.ndarray, colors: np.ndarray, normals, prims) -> None:
    state = ctx.state
    fb = ctx.framebuffer
    points, lines, lines_provoking, tris, tris_provoking = prims.arrays()
    if not (len(points) or len(lines) or len(tris)):
        return
    clip = to_clip(positions, state.stacks[C.GL_MODELVIEW].top, state.stacks[C.GL_PROJECTION].top)
    if prims.quad_blocks:
        prims.resplit_quads(tris, clipping.outcodes(clip))
    # Vertex colours are clamped to [0, 1] before interpolation (MESA_RULES); like llvmpipe's
    # clamp, a NaN channel comes out as 1.
    vary = np.clip(np.nan_to_num(colors, nan=1.0, posinf=1.0, neginf=0.0), 0.0, 1.0).astype(np.float32)
    fops = fragment_ops(state)
    bounds = _bounds(state, fb)
    flat = state.shade_model == C.GL_FLAT
    if len(tris):
        _triangles(state, clip, vary, tris, tris_provoking if flat else None, bounds, fb, fops)
    if len(lines):
        _lines(state, clip, vary, lines, lines_provoking, flat, bounds, fb, fops)
    if len(points):
        _points(state, clip, vary, points, bounds, fb, fops)


def _bounds(state, fb) -> np.ndarray:
    """The pixels a primitive may write: the framebuffer (llvmpipe's draw regions; the viewport
    is not among them, so a wide point or line may spill past it, as in Mesa)."""
    return np.array([0, 0, fb.width, fb.height], dtype=np.int64)


def _clipped(clip, vary, prims, clip_kernel):
    """Primitives inside the frustum keep their vertices; crossing ones are clipped into new ones."""
    codes = clipping.outcodes(clip)
    prim_codes = np.bitwise_or.reduce(codes[prims], axis=1)
    inside = prims[prim_codes == 0]
    crossing = prims[prim_codes != 0]
    if len(crossing) == 0:
        return clip, vary, inside, None
    new_pos, new_vary, new_prims = clip_kernel(clip, vary, crossing, codes, clip.shape[0])
    return (np.concatenate([clip, new_pos]), np.concatenate([vary, new_vary]),
            np.concatenate([inside, new_prims]), clip.shape[0])


def _triangles(state, clip, vary, tris, provoking, bounds, fb, fops):
    if provoking is not None:      # flat: each triangle gets its own vertices in the provoking colour
        clip = clip[tris.reshape(-1)]
        vary = np.repeat(vary[provoking], 3, axis=0)
        tris = np.arange(clip.shape[0], dtype=np.int32).reshape(-1, 3)
    clip, vary, tris, clipped_from = _clipped(clip, vary, tris, clipping.clip_triangles)
    if len(tris) == 0:
        return
    win = to_window(clip, state.viewport, state.depth_range, fb.height, clipped_from)
    persp = bool(np.any(clip[:, 3] != clip[0, 3]))
    raster_triangles(np.ascontiguousarray(tris), win, vary, persp, bounds, fb.color32, fb.depth, fops)


def _lines(state, clip, vary, segs, provoking, flat, bounds, fb, fops):
    from .raster_lines import raster_lines
    if flat:
        clip, vary = clip[segs.reshape(-1)], np.repeat(vary[provoking], 2, axis=0)
        segs = np.arange(clip.shape[0], dtype=np.int32).reshape(-1, 2)
    clip, vary, segs, clipped_from = _clipped(clip, vary, segs, clipping.clip_lines)
    if len(segs) == 0:
        return
    win = to_window(clip, state.viewport, state.depth_range, fb.height, clipped_from)
    raster_lines(win, vary, np.ascontiguousarray(segs), 0, float(state.line_width),
                 fb.color32, fb.depth, fops, bounds)


def _points(state, clip, vary, points, bounds, fb, fops):
    from .raster_points import raster_points
    inside = points[clipping.outcodes(clip)[points] == 0]
    if len(inside) == 0:
        return
    win = to_window(clip[inside], state.viewport, state.depth_range, fb.height)
    raster_points(win, np.ascontiguousarray(vary[inside]), float(state.point_size),
                  fb.color32, fb.depth, fops, bounds)
