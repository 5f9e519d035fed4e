"""The pixel path: the raster position (glRasterPos, glWindowPos), glBitmap, glDrawPixels and
glCopyPixels, as Mesa 22.3 computes them on llvmpipe.

- The raster position is Mesa's C code (main/rastpos.c, which st_RasterPos uses for the
  fixed-function pipeline): the point through the modelview and projection in float32, invalid
  outside the near/far planes, the x/y frustum sides or an enabled user plane (the old position is
  kept), then the viewport; w is the clip w; the distance |eye| (or the fog coordinate); the colour
  is the current one, or lit (pipeline/lighting.py); the texture coordinates go through each
  unit's texgen and texture matrix (pipeline/texcoord.py). glWindowPos sets it directly: z clamped to [0, 1] and mapped to the depth
  range, w 1, colours clamped, distance 0 (or the fog coordinate).
- Pixel rectangles become one screen-aligned quad (st_cb_bitmap.c, st_cb_drawpixels.c): glBitmap
  at floor(raster + 0.0001 - origin), glDrawPixels and glCopyPixels at lround(raster), the quad's
  far corner x + width * zoom, through clip coordinates into llvmpipe's y-down window space. A
  pixel whose centre the quad covers (a centre on an edge: left and bottom included) reads the
  image texel its interpolated texture coordinate selects (floor(t * size), clamped: NEAREST,
  CLAMP_TO_EDGE), about floor((centre - origin) / zoom). The fragments take the
  raster position's depth (through the quad's [-1, 1] round trip) and the fragment stage; their
  fog coordinate is 0 (measured: llvmpipe's pixel quads carry none, the raster distance is
  unused), scissor and every per-fragment operation apply; enabled textures sample at the
  current texture coordinates (not the raster position's), one texel for the whole image
  (measured).
- Depth images write the image's depth with the raster colour; the depth scale and bias of
  glPixelTransfer apply twice (measured: 0.1 with scale 0.5, bias 0.1 writes 0.175). Stencil
  images bypass the fragment stage: zoomed and scissored, they replace the stencil values through
  the stencil write mask whatever the stencil and depth tests say, and no colour is written.
"""
import math

import numpy as np

from . import constants as C
from . import pixel_unpack
from .pipeline import clip as clipping
from .pipeline.draw import _bounds
from .pipeline.fragment import fragment_state, line_point_ops
from .pipeline.pixels import rectangle_fragments
from .pipeline.raster import _plane as raster_plane
from .pipeline.texcoord import texture_coordinates
from .pipeline.texture import texture_fragment
from .state.texture import enabled_units

F32 = np.float32
BITMAP_EPSILON = F32(0.0001)
NO_ZOOM = (1.0, 1.0)      # glBitmap ignores glPixelZoom
PLANE_HEIGHT = 0.0        # raster._plane's y flip: height - y; 0 - (-y) gives y back exactly


def _zoom(state):
    return state.pixel_transfer.zoom_x, state.pixel_transfer.zoom_y


# -- the raster position ---------------------------------------------------------------------------

def _transform_point(m, p) -> np.ndarray:
    """Mesa's TRANSFORM_POINT in float32: each row's products summed left to right."""
    m = np.asarray(m, dtype=F32)
    out = np.empty(4, dtype=F32)
    with np.errstate(all="ignore"):
        for r in range(4):
            acc = F32(m[r, 0] * p[0])
            for c in range(1, 4):
                acc = F32(acc + F32(m[r, c] * p[c]))
            out[r] = acc
    return out


def _outside_view(state, projection, clip) -> bool:
    """rastpos.c's tests: near and far planes, the x and y sides, then the user planes."""
    x, y, z, w = clip
    if z < -w or z > w or x > w or x < -w or y > w or y < -w:
        return True
    user = clipping.user_planes(state, projection)
    if user is None:
        return False
    planes, enabled = user
    with np.errstate(all="ignore"):
        for i in enabled:
            p = planes[i]
            dot = F32(F32(F32(F32(clip[0] * p[0]) + F32(clip[1] * p[1])) + F32(clip[2] * p[2])) + F32(clip[3] * p[3]))
            if dot < 0.0:
                return True
    return False


def _viewport_xform(state):
    """_mesa_get_viewport_xform: float32 scale and translate."""
    vx, vy, vw, vh = (F32(v) for v in state.viewport)
    near, far = state.depth_range
    half_w, half_h = F32(vw * F32(0.5)), F32(vh * F32(0.5))
    scale = (half_w, half_h, F32(0.5 * (far - near)))
    translate = (F32(half_w + vx), F32(half_h + vy), F32(0.5 * (near + far)))
    return scale, translate


def _raster_distance(state, eye) -> float:
    if state.fog.coord_source[0] == C.GL_FOG_COORD:
        return float(state.current.fog_coord[0])
    with np.errstate(all="ignore"):
        return float(np.sqrt(F32(F32(F32(eye[0] * eye[0]) + F32(eye[1] * eye[1])) + F32(eye[2] * eye[2]))))


def _lit_colour(state, obj):
    """The raster colour while lighting is on: the front colour of one vertex lit as any other
    (pipeline/lighting.py, whose arithmetic is the vertex program's where Mesa's rastpos.c has
    its own C loop: the two agree to rounding)."""
    from .pipeline.lighting import light_vertices
    state.light.flush_current(state.color)
    positions = np.asarray([obj], dtype=F32)
    colours = np.asarray([state.color], dtype=F32)
    normals = np.asarray([state.normal], dtype=F32)
    front, _ = light_vertices(state, positions, colours, normals)
    return tuple(float(c) for c in front[0, :4])     # the primary colour (secondary apart)


def _unit_texcoords(state, positions=None):
    """Each unit's texture coordinates: the current ones, or with `positions` (1, 4) those of a
    vertex there (texgen and the texture matrix, pipeline/texcoord.py)."""
    units = state.textures.units
    if positions is None:
        return tuple(tuple(float(v) for v in unit.current_texcoord) for unit in units)
    every = [(unit.index, None, None) for unit in units]
    coords = texture_coordinates(state, every, positions, None, {})[0].reshape(-1, 4)
    return tuple(tuple(float(v) for v in row) for row in coords)


def _store_raster(state, position, distance, colour, secondary, texcoords):
    raster = state.raster
    raster.position = tuple(float(v) for v in position)
    raster.distance = (float(distance),)
    raster.color = tuple(float(c) for c in colour)
    raster.secondary_color = tuple(float(c) for c in secondary)
    raster.texcoords = texcoords
    raster.valid = (1,)


def raster_pos(state, obj) -> None:
    """glRasterPos of object coordinates `obj` (four float32 values)."""
    obj = np.asarray(obj, dtype=F32)
    projection = state.stacks[C.GL_PROJECTION].top
    eye = _transform_point(state.stacks[C.GL_MODELVIEW].top, obj)
    clip = _transform_point(projection, eye)
    if _outside_view(state, projection, clip):
        state.raster.valid = (0,)
        return
    with np.errstate(all="ignore"):
        d = F32(1.0) if clip[3] == 0.0 else F32(F32(1.0) / clip[3])
        scale, translate = _viewport_xform(state)
        window = [F32(F32(F32(clip[k] * d) * scale[k]) + translate[k]) for k in range(3)]
    if state.lighting:
        colour = _lit_colour(state, obj)
        secondary = (0.0, 0.0, 0.0, 1.0)
    else:
        colour, secondary = state.color, state.current.secondary_color
    _store_raster(state, (*window, clip[3]), _raster_distance(state, eye), colour, secondary,
                  _unit_texcoords(state, obj[None, :]))


def window_pos(state, x, y, z, w=1.0) -> None:
    """glWindowPos (rastpos.c window_pos3f): window coordinates given directly."""
    near, far = state.depth_range
    z = F32(F32(F32(min(max(float(F32(z)), 0.0), 1.0)) * F32(far - near)) + F32(near))
    clamp = lambda c: tuple(min(max(float(v), 0.0), 1.0) for v in c)
    distance = state.current.fog_coord[0] if state.fog.coord_source[0] == C.GL_FOG_COORD else 0.0
    _store_raster(state, (F32(x), F32(y), z, F32(w)), distance, clamp(state.color),
                  clamp(state.current.secondary_color), _unit_texcoords(state))


# -- the quad: which pixels, which texels ----------------------------------------------------------

def _fma(a, b, c):
    """A float32 fused multiply-add (the float64 product of two float32 values is exact)."""
    return F32(float(a) * float(b) + float(c))


def _to_window(v, size: int, invert: bool):
    """A quad corner through the clip coordinates Mesa gives it (v / size * 2 - 1) and llvmpipe's
    viewport (one fused multiply-add), into Gallium's window space (y down when `invert`)."""
    half = F32(size * 0.5)
    clip = F32(F32(F32(F32(v) / F32(size)) * F32(2.0)) - F32(1.0))
    return _fma(clip, -half if invert else half, half)


def _plane(corners, values):
    """An attribute's plane over a triangle of window corners (y down), as llvmpipe's set-up
    builds it: pipeline/raster.py's _plane, fed the corners as the GL-window rows it reads.
    Returns (value at pixel index (0, 0), d/dx, d/dy)."""
    win = np.zeros((3, 4), dtype=np.float64)
    for k, (x, y) in enumerate(corners):
        win[k, 0], win[k, 1] = float(x), PLANE_HEIGHT - float(y)
    return raster_plane(win, 0, 1, 2, PLANE_HEIGHT, *(F32(v) for v in values))


def _setup_order(corners, tri):
    """The vertex order llvmpipe sets a triangle up in: a clockwise one (in its y-down space) has
    its first two vertices swapped (lp_setup_tri.c)."""
    (x0, y0), (x1, y1), (x2, y2) = (corners[i] for i in tri)
    det = (float(x1) - float(x0)) * (float(y2) - float(y0)) - (float(x2) - float(x0)) * (float(y1) - float(y0))
    return (tri[1], tri[0], tri[2]) if det > 0 else tri


def _quad_texels(gx0, gx1, gy0, gy1, cols, g_rows, width, height, flipped):
    """The image texel (rows, columns: (len(g_rows), len(cols)) each) every covered pixel reads.
    st_draw_quad draws a fan of corners v0 (gx0, gy1), v1 (gx1, gy1), v2 (gx1, gy0), v3 (gx0, gy0):
    s runs from 0 at gx0 to 1 at gx1, t from 0 at gy0 (the raster position's side) to 1 at gy1,
    or the other way round for a `flipped` image (glCopyPixels reads its source upside down),
    whose row is then counted from the top. The triangles (v0, v1, v2) and (v0, v2, v3) are set
    up in llvmpipe's order (_setup_order), each from its first vertex: the orders that reproduce
    every tie measured (a coordinate times the size exactly an integer: 1.9999999 on one side of
    the diagonal v0-v2, 2.0 on the other, for each sign of the zoom factors). A pixel takes its
    own triangle's planes, evaluated with fused multiply-adds, x first, then NEAREST:
    floor(coord * size), clamped to the edge."""
    corners = ((gx0, gy1), (gx1, gy1), (gx1, gy0), (gx0, gy0))
    s_values, t_values = (0, 1, 1, 0), ((0, 0, 1, 1) if flipped else (1, 1, 0, 0))
    triangles = [_setup_order(corners, tri) for tri in ((0, 1, 2), (0, 2, 3))]
    px = cols.astype(np.float64)[None, :]
    py = g_rows.astype(np.float64)[:, None]
    # the side of the diagonal from v0 to v2: the first triangle's corner v1 gives the sign of its pixels
    dx, dy = float(gx1) - float(gx0), float(gy0) - float(gy1)
    side = (px + 0.5 - float(gx0)) * dy - (py + 0.5 - float(gy1)) * dx
    in_first = np.sign(side) == np.sign(dx * dy)
    texels = []
    for size, values in ((width, s_values), (height, t_values)):
        coords = []
        for tri in triangles:
            origin, dadx, dady = _plane([corners[i] for i in tri], [values[i] for i in tri])
            along_x = (px * float(dadx) + float(origin)).astype(F32).astype(np.float64)
            coords.append((py * float(dady) + along_x).astype(F32))
        chosen = np.where(in_first, coords[0], coords[1])
        texels.append(np.clip(np.floor(chosen * F32(size)), 0, size - 1).astype(np.int64))
    src_cols, src_rows = texels
    return (height - 1 - src_rows if flipped else src_rows), src_cols


def _covered(g0, g1, lower_edge_in: bool):
    """Pixel indices whose centres lie between g0 and g1; a centre on an edge is in on the
    larger side when `lower_edge_in` (Gallium's bottom edge rule for rows), else on the smaller."""
    lo, hi = float(min(g0, g1)), float(max(g0, g1))
    if lower_edge_in:
        first, stop = math.floor(lo - 0.5) + 1, math.floor(hi - 0.5) + 1
    else:
        first, stop = math.ceil(lo - 0.5), math.ceil(hi - 0.5)
    return np.arange(first, max(stop, first), dtype=np.int64)


def _quad_spans(bounds, fb, x: int, y: int, width: int, height: int, zoom, flipped=False):
    """(columns, source columns, rows, source rows) of the quad at window (x, y) zoomed by
    zoom = (x, y), inside `bounds` (the framebuffer and the scissor box; llvmpipe's y-down window space
    turned back into GL rows); the source indices are (rows, columns) arrays."""
    bx0, by0, bx1, by1 = (int(v) for v in bounds)
    with np.errstate(all="ignore"):
        far_x = F32(F32(x) + F32(F32(width) * F32(zoom[0])))
        far_y = F32(F32(y) + F32(F32(height) * F32(zoom[1])))
        gx0, gx1 = _to_window(x, fb.width, False), _to_window(far_x, fb.width, False)
        gy0, gy1 = _to_window(y, fb.height, True), _to_window(far_y, fb.height, True)
        if not all(math.isfinite(v) for v in (gx0, gx1, gy0, gy1)) or gx0 == gx1 or gy0 == gy1:
            empty = np.zeros(0, np.int64)
            return empty, empty, empty, empty
        cols, g_rows = _covered(gx0, gx1, False), _covered(gy0, gy1, True)
        rows = fb.height - 1 - g_rows
        keep_c, keep_r = (cols >= bx0) & (cols < bx1), (rows >= by0) & (rows < by1)
        cols, g_rows, rows = cols[keep_c], g_rows[keep_r], rows[keep_r]
        src_rows, src_cols = _quad_texels(gx0, gx1, gy0, gy1, cols, g_rows, width, height, flipped)
    return cols, src_cols, rows, src_rows


def _quad_depth(z) -> np.float32:
    """The raster z through the quad's clip space and llvmpipe's viewport: (2z - 1) * 0.5 + 0.5."""
    z = F32(z)
    with np.errstate(all="ignore"):
        return F32(F32(F32(F32(z * F32(2.0)) - F32(1.0)) * F32(0.5)) + F32(0.5))


def _draw_fragments(ctx, x, y, rgba, z, mask, zoom, validated=None, flipped=False) -> None:
    """The fragments of an image (rgba (h, w, 4), z (h, w), mask (h, w)) zoomed at (x, y), with
    the current state or the `validated` one ((fragment state, bounds)); `flipped`: see
    _quad_texels."""
    state, fb = ctx.state, ctx.framebuffer
    if ctx.profile is not None:     # softrender.frame_profile
        ctx.profile.lap("api_other")
    fragment, bounds = validated or (fragment_state(state, fb), _bounds(state, fb))
    rgba = _textured(state, fragment[3], rgba)
    h, w = mask.shape
    cols, src_cols, rows, src_rows = _quad_spans(bounds, fb, x, y, w, h, zoom, flipped)
    if not len(cols) or not len(rows):
        return
    rectangle_fragments(fb.color32, fb.depth, line_point_ops(fragment, fb), cols, src_cols, rows,
                        src_rows, np.ascontiguousarray(rgba, dtype=F32),
                        np.ascontiguousarray(z, dtype=F32), np.ascontiguousarray(mask, dtype=np.uint8))
    if ctx.profile is not None:
        ctx.profile.drawn("pixels", len(cols) * len(rows), fragment[0])
        ctx.profile.lap("raster_fragment")


def _textured(state, tex, rgba):
    """The image's colours after the enabled texture units, through pipeline/texture.py, once
    per distinct colour. Every fragment samples at the unit's current texture coordinates
    (glTexCoord, untransformed: Mesa's pixel shaders read the current attribute, not the raster
    position's; measured with a texture matrix, and for cached bitmaps at their flush)."""
    if not tex.n_units:
        return rgba
    units = state.textures.units
    coords = [units[index].current_texcoord for index, _, _ in enabled_units(state)]
    colours, inverse = np.unique(np.asarray(rgba, dtype=F32).reshape(-1, 4), axis=0, return_inverse=True)
    textured = np.array([texture_fragment(tex, coords, c) for c in colours], dtype=F32)
    return textured[inverse.reshape(-1)].reshape(rgba.shape)


def _constant(shape, value) -> np.ndarray:
    return np.full(shape, value, dtype=F32)


# -- glBitmap ------------------------------------------------------------------------------------------
# Mesa's state tracker gathers bitmaps in a cache (st_cb_bitmap.c) and draws them all as one quad
# later: when a bitmap does not fit the cache's 512 x 32 window, has another raster colour or a
# raster z more than 1e-6 away, and before any draw, clear, read-back, glDrawPixels, glCopyPixels,
# glFlush or glFinish, and before a change of the scissor test or box (measured). Drawn by the
# next glBitmap, which brings Gallium's state up to date first, the quad has the current state (an
# alpha test enabled after the bitmaps applies to them); drawn by anything else, it has the
# state as the last glBitmap left it (a logic op disabled since still applies: measured).
# Overlapping bitmaps in one cache write each pixel once.

CACHE_W, CACHE_H = 512, 32
CACHE_Z_EPSILON = 1e-6


class BitmapCache:
    def __init__(self):
        self.bits = np.zeros((CACHE_H, CACHE_W), dtype=np.uint8)
        self.empty = True
        self.x = self.y = 0
        self.z = F32(0.0)
        self.colour = (0.0, 0.0, 0.0, 0.0)
        self.validated = None          # (fragment state, bounds) at the last glBitmap

    def fits(self, x, y, w, h, colour, z) -> bool:
        px, py = x - self.x, y - self.y
        return (0 <= px and px + w <= CACHE_W and 0 <= py and py + h <= CACHE_H
                and tuple(colour) == self.colour and not abs(float(z) - float(self.z)) > CACHE_Z_EPSILON)

    def add(self, x, y, bits, colour, z, validated):
        h, w = bits.shape
        if self.empty:
            self.x, self.y = x, y - (CACHE_H - h) // 2
            self.z, self.colour, self.empty = z, tuple(colour), False
        px, py = x - self.x, y - self.y
        self.bits[py:py + h, px:px + w] |= bits
        self.validated = validated


def flush_bitmaps(ctx, current: bool = False) -> None:
    """Draw the bitmaps waiting in the cache (st_flush_bitmap_cache), with the state the last
    glBitmap validated, or the current one (`current`: a glBitmap's own flush)."""
    cache = getattr(ctx, "bitmap_cache", None)
    if cache is None or cache.empty:
        return
    colour = np.broadcast_to(np.asarray(cache.colour, dtype=F32), (CACHE_H, CACHE_W, 4))
    _draw_fragments(ctx, cache.x, cache.y, colour, _constant((CACHE_H, CACHE_W), _quad_depth(cache.z)),
                    cache.bits, NO_ZOOM, None if current else cache.validated)
    ctx.bitmap_cache = BitmapCache()


def bitmap(ctx, bits, xorig, yorig, xmove, ymove) -> None:
    """glBitmap of bits (height, width) uint8 (None: no image), then the raster position moves."""
    state = ctx.state
    raster = state.raster
    if not raster.valid[0]:
        return
    rx, ry, rz, rw = (F32(v) for v in raster.position)
    with np.errstate(all="ignore"):
        left, bottom = F32(F32(rx + BITMAP_EPSILON) - F32(xorig)), F32(F32(ry + BITMAP_EPSILON) - F32(yorig))
    # an infinite or NaN corner (an infinite origin): no pixel is drawn, the raster position
    # still moves (where Mesa's IFLOOR puts such a bitmap is not matched yet)
    if bits is not None and bits.size and math.isfinite(left) and math.isfinite(bottom):
        x, y = math.floor(left), math.floor(bottom)
        h, w = bits.shape
        if w > CACHE_W or h > CACHE_H:       # drawn at once, the cache left as it is
            colour = np.broadcast_to(np.asarray(raster.color, dtype=F32), (h, w, 4))
            _draw_fragments(ctx, x, y, colour, _constant((h, w), _quad_depth(rz)), bits, NO_ZOOM)
        else:
            cache = getattr(ctx, "bitmap_cache", None) or BitmapCache()
            ctx.bitmap_cache = cache
            if not cache.empty and not cache.fits(x, y, w, h, raster.color, rz):
                flush_bitmaps(ctx, current=True)
                cache = ctx.bitmap_cache
            cache.add(x, y, bits, raster.color, rz, (fragment_state(state, ctx.framebuffer),
                                                     _bounds(state, ctx.framebuffer)))
    with np.errstate(all="ignore"):
        raster.position = (float(F32(rx + F32(xmove))), float(F32(ry + F32(ymove))), float(rz), float(rw))


# -- glDrawPixels and glCopyPixels -------------------------------------------------------------------

def _window_origin(raster):
    """lroundf of the raster position: halves away from zero."""
    def lround(v):
        v = float(F32(v))
        return int(math.floor(abs(v) + 0.5)) * (1 if v >= 0 else -1)
    return lround(raster.position[0]), lround(raster.position[1])


def draw_image(ctx, kind: str, image, flipped: bool = False) -> None:
    """Draw an unpacked image at the raster position: kind "color" (image (h, w, 4) float32
    colours), "depth" ((h, w) float32 depth after one pass of the depth transfer) or "stencil"
    ((h, w) int64 indices after the index shift and offset); `flipped` for glCopyPixels'
    upside-down source (_quad_texels)."""
    state = ctx.state
    if not state.raster.valid[0] or image.shape[0] == 0 or image.shape[1] == 0:
        return
    flush_bitmaps(ctx)
    x, y = _window_origin(state.raster)
    h, w = image.shape[:2]
    if kind == "stencil":
        _write_stencil(ctx, x, y, image)
        return
    z_quad = _quad_depth(state.raster.position[2])
    if kind == "depth":
        rgba = np.broadcast_to(np.asarray(state.raster.color, dtype=F32), (h, w, 4))
        z = pixel_unpack.transfer_depth(image.astype(F32), state.pixel_transfer).astype(F32)
    else:
        rgba, z = image, _constant((h, w), z_quad)
    _draw_fragments(ctx, x, y, rgba, z, np.ones((h, w), dtype=np.uint8), _zoom(state), flipped=flipped)


def _write_stencil(ctx, x, y, indices) -> None:
    state, fb = ctx.state, ctx.framebuffer
    h, w = indices.shape
    cols, src_cols, rows, src_rows = _quad_spans(_bounds(state, fb), fb, x, y, w, h, _zoom(state))
    if not len(cols) or not len(rows) or not fb.has_stencil:
        return
    mask = np.uint8(int(state.buffers.stencil_writemask[0]) & 0xFF)
    values = (indices[src_rows, src_cols] & 0xFF).astype(np.uint8)
    area = fb.stencil[np.ix_(rows, cols)]
    fb.stencil[np.ix_(rows, cols)] = (area & ~mask) | (values & mask)


def copy_pixels(ctx, srcx, srcy, width, height, kind: str) -> None:
    """glCopyPixels: the rectangle read first (so source and destination may overlap), with the
    pixel transfer of a read, then drawn as glDrawPixels draws."""
    state, fb = ctx.state, ctx.framebuffer
    if not state.raster.valid[0] or width == 0 or height == 0:
        return
    flush_bitmaps(ctx)
    transfer = state.pixel_transfer
    if kind == "color":
        rgba = fb.read(srcx, srcy, width, height, "color").astype(F32) * F32(1.0 / 255.0)
        image = pixel_unpack.transfer_colour(rgba, transfer).astype(F32)
    elif kind == "depth":
        z = (fb.read(srcx, srcy, width, height, "depth") / 16777215.0).astype(F32)
        image = pixel_unpack.transfer_depth(z, transfer).astype(F32)
    else:
        stencil = fb.read(srcx, srcy, width, height, "stencil").astype(np.int64)
        image = pixel_unpack.map_stencil(pixel_unpack.shift_offset(stencil, transfer), transfer)
    draw_image(ctx, kind, image, flipped=True)
