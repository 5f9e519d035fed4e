"""Runs one batch of vertices through the stages: vertex -> assemble -> clip -> raster -> fragment
(with polygon mode GL_LINE or GL_POINT, clipped triangles go through pipeline/unfilled.py first).
In GL_SELECT and GL_FEEDBACK mode a slot (pipeline/select.py, pipeline/feedback.py) takes the
rasterizers' place after clipping, and every triangle goes through pipeline/unfilled.py's stages,
as Mesa's draw module runs them in those modes.

Inputs arrive as arrays: positions (N, 4) float32 in object space, colours (N, 4) float32, normals
(N, 3) float32 (only while lighting is enabled, else None) and the primitive index lists of
assemble.Primitives. Flat shading is applied by giving every vertex of a
primitive the provoking vertex's colour before clipping, so clipping cannot change it.
"""
import numpy as np

from .. import constants as C
from . import clip as clipping
from . import feedback as feedback_mode
from . import phong
from . import select as select_mode
from . import unfilled
from .assemble import LINES, TRIANGLES
from .fragment import fragment_state, line_point_ops, phong_fragment
from .raster import CULL_CCW, CULL_CW, NO_OFFSET, raster_triangles
from .raster_lines import raster_lines
from .raster_points import point_sizes, raster_points
from . import varyings
from .stipple import segment_resets
from .texcoord import texture_coordinates
from .vertex import clipped_window, transform
from ..state.texture import color_sum, enabled_units


def run(ctx, positions: np.ndarray, colors: np.ndarray, normals, prims, materials=None,
        constant_colors: int = 0, edge_flags=None, fog_coords=None, texcoords=None,
        secondary_colors=None) -> None:
    """Draw the batch, all of it or none: an exception inside the pipeline puts back the pixels
    the batch may have written before it is raised (the batch is dropped; see DrawUndo and
    _writes_in_steps)."""
    undo = DrawUndo(ctx.framebuffer)
    try:
        _run(ctx, positions, colors, normals, prims, materials, constant_colors, edge_flags, fog_coords,
             texcoords, secondary_colors, undo)
    except BaseException:
        undo.restore()
        raise


class DrawUndo:
    """The pixels a draw may write, kept before its first write: the colour, depth and stencil
    of the region its vertices' window positions span (grown by the widest a point or line may
    be), within the draw's bounds. Small draws keep little; selection and feedback write none."""

    MARGIN = 2          # pixels around a triangle's box (rounding, the fill rule)

    def __init__(self, fb):
        self.fb, self.saved = fb, None

    def save(self, state, win, codes, bounds, points_or_lines: bool) -> None:
        x0, y0, x1, y1 = (int(v) for v in bounds)
        if not points_or_lines:
            inside = win[codes == 0, :2] if codes.any() else win[:, :2]
            if codes.any():     # clipping makes vertices anywhere in the viewport
                vx, vy, vw, vh = state.viewport
                box = [vx, vy, vx + vw, vy + vh]
            else:
                box = [np.inf, np.inf, -np.inf, -np.inf]
            if len(inside):
                finite = inside[np.isfinite(inside).all(axis=1)]
                if len(finite):
                    low, high = finite.min(axis=0), finite.max(axis=0)
                    box = [min(box[0], low[0]), min(box[1], low[1]), max(box[2], high[0]), max(box[3], high[1])]
            if np.isfinite(box).all():
                m = self.MARGIN
                x0, y0 = max(x0, int(np.floor(box[0])) - m), max(y0, int(np.floor(box[1])) - m)
                x1, y1 = min(x1, int(np.ceil(box[2])) + m), min(y1, int(np.ceil(box[3])) + m)
        if x1 <= x0 or y1 <= y0:
            return
        fb = self.fb
        region = (slice(y0, y1), slice(x0, x1))
        self.saved = (region, fb.color[region].copy(), fb.depth[region].copy(), fb.stencil[region].copy())

    def restore(self) -> None:
        if self.saved is not None:
            region, color, depth, stencil = self.saved
            self.fb.color[region], self.fb.depth[region], self.fb.stencil[region] = color, depth, stencil
            self.saved = None


def _run(ctx, positions, colors, normals, prims, materials, constant_colors, edge_flags, fog_coords, texcoords,
         secondary_colors, undo) -> None:
    """Draw the batch (run's body; `undo` keeps the pixels before the first write). Its first `constant_colors` vertices take the colour as a constant of the
    draw (the current colour), the others as a per-vertex attribute: Mesa clamps the two apart.
    `edge_flags`: one bool per vertex (glEdgeFlag), or None when every flag is set;
    `fog_coords`: one fog coordinate per vertex (glFogCoord), or None for the current one;
    `texcoords`: unit -> (N, 4) texture coordinates per vertex, for the texturing units whose
    coordinates are not the current ones; `secondary_colors`: (N, 3+) per vertex (glSecondaryColor,
    the array) or None for the current one, read while reads_secondary_color(state)."""
    state = ctx.state
    fb = ctx.framebuffer
    profile = ctx.profile       # softrender.frame_profile: None unless a frame is profiled
    if profile is not None:
        profile.lap("api_other")
    points, lines, lines_provoking, tris, tris_provoking = prims.arrays()
    if not (len(points) or len(lines) or len(tris)):
        return
    projection = state.stacks[C.GL_PROJECTION].top
    clip, win, codes = transform(positions, state.stacks[C.GL_MODELVIEW].top, projection,
                                 state.viewport, state.depth_range, fb.height)
    planes = _user_planes(state, projection, clip, codes)
    flat = state.shade_model == C.GL_FLAT
    render_mode = state.select.render_mode
    polygon_modes = unfilled.active(state) or render_mode != C.GL_RENDER
    if prims.quad_blocks or prims.strip_blocks:
        prims.resplit_quads(tris, codes, flat, through_pipeline=polygon_modes or _through_draw_stages(state))
    edges = prims.edge_masks(tris, edge_flags) if polygon_modes and len(tris) else None
    if render_mode == C.GL_FEEDBACK and edges is not None:
        edges |= feedback_mode.stipple_resets(prims, len(tris))
    back = None
    units = enabled_units(state)
    # Phong (per-pixel lighting) for filled triangles; lines and points keep per-vertex colours
    per_pixel = phong.active(state) and len(tris) and not polygon_modes
    lit_vary = None
    if per_pixel:
        lit_vary = phong.vertex_varyings(state, positions, colors, _normals(state, positions, normals))
    if per_pixel and not (len(lines) or len(points)):
        vary = lit_vary[:, :4]          # no primitive here takes per-vertex colours
    elif state.lighting:
        # Lighting (pipeline/lighting.py) replaces the colours by lit ones, already clamped as Mesa
        # clamps them; with two-sided lighting `back` holds the back faces' colours; with colour
        # sum (textures on) the secondary colour follows in columns 4-6.
        vary, back = _lit_colors(state, positions, colors, normals, materials)
        if color_sum(state) and vary.shape[1] == 4:     # the course's lighting has no secondary
            vary = np.concatenate([vary, np.zeros((len(vary), 3), dtype=np.float32)], axis=1)
    else:
        vary = _clamped_colors(colors, constant_colors)
        if reads_secondary_color(state):
            secondary = _secondary_colors(state, secondary_colors, len(positions))
            if color_sum(state):
                vary = np.concatenate([vary, secondary], axis=1)
            else:       # no textures: the sum per vertex (interpolation is linear)
                vary[:, :3] += secondary
    fragment = fragment_state(state, fb)
    has_fog = fragment[0].fog
    layout = varyings.layout(color_sum(state), has_fog, len(units))
    extra = []
    if has_fog:
        extra.append(_fog_coordinates(state, positions, fog_coords))
    if units:       # both faces carry the same texture coordinates
        extra.append(texture_coordinates(state, units, positions, normals, texcoords or {}))
    if extra:
        vary = np.concatenate([vary, *extra], axis=1)
        if back is not None:
            back = np.concatenate([back, *extra], axis=1)
        if per_pixel:
            lit_vary = np.concatenate([lit_vary, *extra], axis=1)
    if profile is not None:
        profile.batch(len(positions), "per_pixel" if per_pixel else "per_vertex" if state.lighting else "off",
                      len(units), bool(has_fog), bool(codes.any()), bool(polygon_modes))
        profile.lap("vertex")
    slot = None
    if render_mode == C.GL_SELECT:
        slot = select_mode.SelectSlot(state.select)
    elif render_mode == C.GL_FEEDBACK:
        column, vary, back = feedback_mode.texcoord_column(state, layout, units, vary, back, positions,
                                                           normals, texcoords or {})
        slot = feedback_mode.FeedbackSlot(state.select, column)
    bounds = _bounds(state, fb)
    if slot is None and _writes_in_steps(state, prims, polygon_modes, constant_colors):
        undo.save(state, win, codes, bounds, bool(len(points) or len(lines)) or polygon_modes)
    vertices = (clip, win, codes, vary)
    tri_vertices = vertices
    tri_fragment, lights = fragment, None
    if per_pixel:       # the triangles' facing picks the side per pixel: no back colours
        tri_vertices, back = (clip, win, codes, lit_vary), None
        tri_fragment, lights = phong_fragment(fragment), phong.light_parameters(state)
    stipple = _line_stipple(state) if slot is None else NO_STIPPLE
    resets = segment_resets(prims.lines) if stipple[0] else NO_RESETS
    sizes = None
    if len(tris) and back is not None:      # two-sided lighting: each triangle picks its side's colours
        tri_vertices, tris, tris_provoking = _choose_faces(state, vertices, back, tris, tris_provoking)
    # GL's order: the runs one after another (a run is one kind of primitive; see assemble.py)
    for kind, first, end in prims.runs:
        if kind == TRIANGLES:
            # llvmpipe draws the blocks before the first glColor inside glBegin/glEnd apart, in
            # their constant colour: those triangles (a leading share of the run) go first
            constant = 0 if state.lighting else _leading_constant(tris[first:end], constant_colors)
            for lo, hi in ((first, first + constant), (first + constant, end)):
                if hi > lo:
                    _triangles(ctx, tri_vertices, tris[lo:hi], tris_provoking[lo:hi] if flat else None,
                               bounds, fb, tri_fragment, planes, edges[lo:hi] if edges is not None else None,
                               constant_colour=lo == first and constant > 0,
                               flat_columns=layout.flat_columns, slot=slot, lights=lights)
        elif kind == LINES:
            _lines(ctx, vertices, lines[first:end], lines_provoking[first:end] if flat else None,
                   stipple, resets[first:end] if stipple[0] else resets, bounds, fb, fragment, planes,
                   layout.flat_columns, slot)
        else:
            if sizes is None and slot is None:
                sizes = point_sizes(state, positions, state.stacks[C.GL_MODELVIEW].top)
            _points(ctx, vertices, points[first:end], sizes, bounds, fb, fragment, slot)
    if profile is not None:     # what followed the last rasterizer call: clipping, or the slot
        if slot is not None:
            profile.drawn("select" if render_mode == C.GL_SELECT else "feedback",
                          len(points) + len(lines) + len(tris))
        profile.lap("clip_assembly" if slot is None else "raster_fragment")


def _writes_in_steps(state, prims, polygon_modes, constant_colors) -> bool:
    """Whether the batch reaches the framebuffer through more than one rasterizer call (runs of
    several kinds, polygon modes, the constant-colour triangles drawn apart): only then can a
    later step fail after an earlier one wrote. One call writes after everything in it that can
    raise (its allocations and set-up), so a batch of one call keeps no pixels: copying them cost
    a frame of 16 display-list spheres 30 ms."""
    return len(prims.runs) > 1 or bool(polygon_modes) or bool(constant_colors and not state.lighting)


def _user_planes(state, projection, clip, codes):
    """The planes the clipper takes: (user planes in clip space, how many planes to test). With
    user planes enabled their bits join the outcodes."""
    user = clipping.user_planes(state, projection)
    if user is None:
        return clipping.NO_PLANES, clipping.N_PLANES
    planes, enabled = user
    clipping.user_outcodes(clip, planes, enabled, codes)
    return planes, clipping.ALL_PLANES


def _through_draw_stages(state) -> bool:
    """Whether Mesa sends every triangle through its draw module's stages (draw_need_pipeline),
    which split quads as a clipped draw does: polygon stipple (llvmpipe installs draw's stipple
    stage), point or line polygon offset (unfilled modes are asked apart). Two-sided lighting,
    which draw_need_pipeline also names, does not change llvmpipe's split (measured)."""
    on = state.enabled.__contains__
    return on(C.GL_POLYGON_STIPPLE) or on(C.GL_POLYGON_OFFSET_POINT) or on(C.GL_POLYGON_OFFSET_LINE)


def _leading_constant(tris, constant_colors) -> int:
    """How many of the leading triangles use only the first `constant_colors` vertices (those
    with the constant current colour)."""
    if not constant_colors or not len(tris):
        return 0
    per_vertex = tris.max(axis=1) >= constant_colors
    return len(tris) if not per_vertex.any() else int(np.argmax(per_vertex))


def _clamped_colors(colors, constant_colors):
    """Vertex colours clamped to [0, 1] before interpolation (MESA_RULES). A NaN channel comes
    out as 1 from a per-vertex colour and as 0 from a constant one (measured on llvmpipe: the
    current colour set outside glBegin/glEnd, or with no colour array)."""
    clamped = np.clip(np.nan_to_num(colors, nan=1.0, posinf=1.0, neginf=0.0), 0.0, 1.0).astype(np.float32)
    if constant_colors:
        head = colors[:constant_colors]
        clamped[:constant_colors][np.isnan(head)] = 0.0
    return clamped


def reads_secondary_color(state) -> bool:
    """Whether a draw reads the secondary colour attribute: unlit with GL_COLOR_SUM (lit, the
    secondary colour is the specular term lighting computes)."""
    return not state.lighting and C.GL_COLOR_SUM in state.enabled


def _secondary_colors(state, secondary_colors, n: int) -> np.ndarray:
    """(n, 3) secondary colours clamped to [0, 1] as the primary colour is, from the per-vertex
    ones or the current one."""
    if secondary_colors is None:
        secondary_colors = np.broadcast_to(
            np.asarray(state.current.secondary_color[:3], dtype=np.float32), (n, 3))
    return _clamped_colors(np.asarray(secondary_colors, dtype=np.float32)[:, :3], 0)


# -- lighting ------------------------------------------------------------------------------------

def _lit_colors(state, positions, colors, normals, materials):
    from .lighting import light_vertices
    return light_vertices(state, positions, colors, _normals(state, positions, normals), materials)


def _normals(state, positions, normals):
    """The batch's normals, (N, 3): the current normal for every vertex when it has none."""
    if normals is not None:
        return normals
    try:
        normal = np.asarray(state.normal, dtype=np.float32)
    except (TypeError, ValueError):
        from ..context import BatchValueError
        raise BatchValueError(state.normal) from None
    return np.broadcast_to(normal, (positions.shape[0], 3))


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
    ccw = state.polygon.front_face[0] == C.GL_CCW
    is_back = (det < 0) if ccw else (det > 0)
    if not is_back.any():
        return vertices, tris, provoking
    offset = (is_back * clip.shape[0]).astype(tris.dtype)
    doubled = tuple(np.concatenate([v, v]) for v in (clip, win, codes)) + (np.concatenate([front, back]),)
    return doubled, tris + offset[:, None], (provoking + offset if provoking is not None else None)


def _bounds(state, fb) -> np.ndarray:
    """The pixels a primitive may write: the framebuffer, cut to the scissor box while the
    scissor test is on (llvmpipe's draw regions; the viewport is not among them, so a wide point
    or line may spill past it, as in Mesa). The scissor test costs nothing per fragment."""
    def build(state):
        x0, y0, x1, y1 = 0, 0, fb.width, fb.height
        if C.GL_SCISSOR_TEST in state.enabled:
            sx, sy, sw, sh = state.fragment.scissor_box
            x0, y0 = max(x0, sx), max(y0, sy)
            x1, y1 = max(x0, min(x1, sx + sw)), max(y0, min(y1, sy + sh))
        return np.array([x0, y0, x1, y1], dtype=np.int64)
    return state.derived("bounds", build)


def _fog_coordinates(state, positions, fog_coords):
    """Each vertex's fog coordinate (N, 1), as Mesa's fixed-function vertex program computes it:
    |z| in eye space (GL_EYE_PLANE_ABSOLUTE_NV, Mesa's default distance mode), or |fog
    coordinate| when GL_FOG_COORD_SRC is GL_FOG_COORD; float32."""
    if state.fog.coord_source[0] == C.GL_FOG_COORD:
        fogc = np.abs(fog_coords if fog_coords is not None else np.full(
            len(positions), np.float32(state.current.fog_coord[0]), dtype=np.float32))
    else:
        row = state.stacks[C.GL_MODELVIEW].top[2].astype(np.float32)     # eye z = row 2 . position
        size = positions.shape[1]
        fogc = row[3] if size < 4 else positions[:, 3] * row[3]
        for c in range(min(size, 3)):
            fogc = fogc + positions[:, c].astype(np.float32) * row[c]
        fogc = np.abs(np.broadcast_to(fogc, (len(positions),))).astype(np.float32)
    return fogc[:, None]


def _cull_and_offset(state):
    """Triangle set-up's culling bits and polygon offset of filled triangles, from the state."""
    def build(state):
        cull = 0
        if C.GL_CULL_FACE in state.enabled:
            mode = state.polygon.cull_face_mode[0]
            front = CULL_CCW if state.polygon.front_face[0] == C.GL_CCW else CULL_CW
            back = CULL_CW if front == CULL_CCW else CULL_CCW
            cull = {C.GL_FRONT: front, C.GL_BACK: back, C.GL_FRONT_AND_BACK: front | back}[mode]
        offset = NO_OFFSET
        if C.GL_POLYGON_OFFSET_FILL in state.enabled:
            # llvmpipe's units: offset_units * mrd * 2, mrd = 1 / (2^24 - 1) for a 24-bit buffer
            units = np.float32(state.polygon.offset_units[0] * OFFSET_UNIT)
            offset = np.array([units, state.polygon.offset_factor[0]], dtype=np.float32)
        return cull, offset
    return state.derived("cull_offset", build)


OFFSET_UNIT = 2.0 / 16777215.0


def _flat(vertices, prims, provoking, flat_columns: int):
    """Give each primitive its own vertices, all in its provoking vertex's colours (the leading
    `flat_columns` of `vary`; the fog and texture coordinates stay the vertices' own)."""
    clip, win, codes, vary = vertices
    ids = prims.reshape(-1)
    per_prim = prims.shape[1]
    if flat_columns >= vary.shape[1]:
        flat_vary = np.repeat(vary[provoking], per_prim, axis=0)
    else:
        flat_vary = vary[ids]
        flat_vary[:, :flat_columns] = np.repeat(vary[provoking, :flat_columns], per_prim, axis=0)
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


def _triangles(ctx, vertices, tris, provoking, bounds, fb, fragment, planes, edges, constant_colour=False,
               flat_columns=4, slot=None, lights=None):
    """Triangles, clipped; with polygon mode LINE or POINT (`edges` given) through
    pipeline/unfilled.py, which turns them into the pieces to draw (culled there already).
    `constant_colour`: every vertex has the current colour, unlit (no glColor inside
    glBegin/glEnd, no colour array): llvmpipe draws it unchanged, not interpolated through 1/w.
    `slot`: the select or feedback slot that takes the pieces instead of the rasterizers (flat
    shading does not reach it, as in Mesa's feedback)."""
    state = ctx.state
    if provoking is not None and slot is None:
        vertices, tris = _flat(vertices, tris, provoking, flat_columns)
    masks = clipping.NO_EDGES if edges is None else edges
    win, vary, tris, masks = _clipped(state, vertices, tris, clipping.clip_triangles, fb.height,
                                      planes, masks)
    if len(tris) == 0:
        return
    cull, offset = _cull_and_offset(state)
    if edges is None:
        _draw_triangles(ctx, win, vary, tris, bounds, fb, fragment, cull, offset, constant_colour, lights)
        return
    pieces = unfilled.split(state, win, vary, tris, masks, fb.height,
                            mrd=unfilled.MRD if slot is None else 0.0, keep_resets=slot is not None)
    if slot is not None:
        for kind, piece_win, piece_vary, piece, resets in pieces:
            if kind == TRIANGLES:
                slot.triangles(piece_win, piece_vary, piece)
            elif kind == LINES:
                slot.lines(piece_win, piece_vary, piece, resets)
            else:
                slot.points(piece_win[piece], piece_vary[piece])
        return
    for kind, piece_win, piece_vary, piece, _ in pieces:
        if kind == TRIANGLES:
            # culled and offset per vertex by the draw stages already, as in Mesa
            _draw_triangles(ctx, piece_win, piece_vary, piece, bounds, fb, fragment, 0, NO_OFFSET,
                            constant_colour)
        elif kind == LINES:   # polygon edges: not stippled (as a gap: Mesa's stipple stage follows)
            _draw_lines(ctx, piece_win, piece_vary, piece, NO_STIPPLE, NO_RESETS, bounds, fb, fragment)
        else:
            size = point_sizes(state, piece_win[:0, :3], state.stacks[C.GL_MODELVIEW].top)[:1]
            _draw_points(ctx, piece_win[piece], piece_vary[piece], size, bounds, fb, fragment)


def _draw_triangles(ctx, win, vary, tris, bounds, fb, fragment, cull, offset, constant_colour=False,
                    lights=None):
    state = ctx.state
    if ctx.profile is not None:
        ctx.profile.lap("clip_assembly")
    if ctx.pick_recorder is not None:       # softrender.pick: the frame keeps what is drawn
        ctx.pick_recorder.triangles(win, tris, culled_here=cull != 0)
    # affine interpolation (the context's perspective=False) sets up no 1/w plane
    persp = state.accuracy.perspective and bool(np.any(win[:, 3] != win[0, 3]))
    raster_triangles(np.ascontiguousarray(tris), win, np.ascontiguousarray(vary), persp, bounds, fb,
                     fragment, state.polygon.stipple, cull, offset,
                     flat=constant_colour or state.shade_model == C.GL_FLAT,
                     lights=lights if lights is not None else phong.NO_LIGHTS)
    if ctx.profile is not None:
        ctx.profile.drawn("triangles", len(tris), fragment[0])
        ctx.profile.lap("raster_fragment")


NO_RESETS = np.zeros(0, dtype=np.uint8)
NO_STIPPLE = (0, 0xFFFF)


def _line_stipple(state):
    """(factor, pattern) for raster_lines; factor 0 while GL_LINE_STIPPLE is off."""
    if C.GL_LINE_STIPPLE not in state.enabled:
        return NO_STIPPLE
    return (int(state.line.stipple_repeat[0]), int(state.line.stipple_pattern[0]))


def _clipped_with_resets(state, vertices, segs, resets, height, planes):
    """_clipped for stippled lines, which also keeps the stipple reset flags of the segments that
    survive (a segment clipped away takes its reset along, as in Mesa). A marker segment after
    each one, at an added vertex at the clip-space origin (inside the frustum), is kept: the
    markers count the input segments off."""
    clip, win, codes, vary = vertices
    if not codes.any():
        return win, vary, segs, resets
    n = len(clip)
    marked = np.full((2 * len(segs), 2), n, dtype=np.int32)
    marked[0::2] = segs
    inside = (np.concatenate([clip, [[0.0, 0.0, 0.0, 1.0]]]).astype(clip.dtype),
              np.concatenate([win, win[:1] * 0]), np.concatenate([codes, codes[:1] * 0]),
              np.concatenate([vary, vary[:1] * 0]))
    win, vary, out = _clipped(state, inside, marked, clipping.clip_lines, height, planes)
    is_marker = (out[:, 0] == n) & (out[:, 1] == n)
    source = np.cumsum(is_marker)[~is_marker]
    return win, vary, out[~is_marker], resets[source]


def _lines(ctx, vertices, segs, provoking, stipple, resets, bounds, fb, fragment, planes, flat_columns=4,
           slot=None):
    state = ctx.state
    if provoking is not None and slot is None:
        vertices, segs = _flat(vertices, segs, provoking, flat_columns)
    if stipple[0]:
        win, vary, segs, resets = _clipped_with_resets(state, vertices, segs, resets, fb.height, planes)
    else:
        win, vary, segs = _clipped(state, vertices, segs, clipping.clip_lines, fb.height, planes)
    if len(segs) == 0:
        return
    if slot is not None:
        slot.lines(win, vary, segs)
        return
    _draw_lines(ctx, win, vary, segs, stipple, resets, bounds, fb, fragment)


def _draw_lines(ctx, win, vary, segs, stipple, resets, bounds, fb, fragment):
    # Mesa's stipple stage keeps its counter from draw to draw: a strip whose first segment was
    # clipped away goes on from where the previous stippled line stopped
    if ctx.profile is not None:
        ctx.profile.lap("clip_assembly")
    if ctx.pick_recorder is not None:
        ctx.pick_recorder.lines(win, segs)
    smooth = int(C.GL_LINE_SMOOTH in ctx.state.enabled)
    ctx.stipple_counter = raster_lines(win, vary, np.ascontiguousarray(segs), 0,
                                       float(ctx.state.line_width), smooth, stipple, resets,
                                       fb.color32, fb.depth, line_point_ops(fragment, fb), bounds, 1,
                                       getattr(ctx, "stipple_counter", 0))
    if ctx.profile is not None:
        ctx.profile.drawn("lines", len(segs), fragment[0])
        ctx.profile.lap("raster_fragment")


def _points(ctx, vertices, points, sizes, bounds, fb, fragment, slot=None):
    """A point is kept or dropped whole, on its centre (by the frustum and the user planes)."""
    _, win, codes, vary = vertices
    inside = points[codes[points] == 0]
    if len(inside) and slot is not None:
        slot.points(win[inside], vary[inside])
    elif len(inside):
        sizes = np.concatenate([sizes[:1], sizes[1:][inside]]) if len(sizes) > 1 else sizes
        _draw_points(ctx, win[inside], vary[inside], sizes, bounds, fb, fragment)


def _draw_points(ctx, win, vary, sizes, bounds, fb, fragment):
    state = ctx.state
    if ctx.profile is not None:
        ctx.profile.lap("clip_assembly")
    if ctx.pick_recorder is not None:
        ctx.pick_recorder.points(win)
    raster_points(win, np.ascontiguousarray(vary), sizes, int(C.GL_POINT_SMOOTH in state.enabled),
                  fb.color32, fb.depth, line_point_ops(fragment, fb), bounds)
    if ctx.profile is not None:
        ctx.profile.drawn("points", len(win), fragment[0])
        ctx.profile.lap("raster_fragment")
