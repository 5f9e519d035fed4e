"""The pixel path: the raster position (glRasterPos, glWindowPos), glBitmap, glDrawPixels and
glCopyPixels, as Mesa 22.3 computes them on llvmpipe.

- The raster position is Mesa's C code (main/rastpos.c, which st_RasterPos uses for the
  fixed-function pipeline): the point through the modelview and projection in float32, invalid
  outside the near/far planes, the x/y frustum sides or an enabled user plane (the old position is
  kept), then the viewport; w is the clip w; the distance |eye| (or the fog coordinate); the colour
  is the current one, or lit (pipeline/lighting.py); the texture coordinates go through each
  unit's texture matrix. glWindowPos sets it directly: z clamped to [0, 1] and mapped to the depth
  range, w 1, colours clamped, distance 0 (or the fog coordinate).
- Pixel rectangles become one screen-aligned quad (st_cb_bitmap.c, st_cb_drawpixels.c): glBitmap
  at floor(raster + 0.0001 - origin), glDrawPixels and glCopyPixels at lround(raster), the quad's
  far corner x + width * zoom; in y Mesa flips to its top-down space through
  (int)(y + height * zoom_y), which moves a quad whose far edge is fractional. A pixel whose centre
  the quad covers (edges on a centre: left and top included, as in Mesa's top-down space) reads
  image texel
  floor((centre - origin) / zoom), clamped (NEAREST, CLAMP_TO_EDGE). The fragments take the
  raster position's depth (through the quad's [-1, 1] round trip) and the fragment stage; their
  fog coordinate is 0 (measured: llvmpipe's pixel quads carry none, the raster distance is
  unused), scissor and every per-fragment operation apply.
- Depth images write the image's depth with the raster colour; the depth scale and bias of
  glPixelTransfer apply twice (measured: 0.1 with scale 0.5, bias 0.1 writes 0.175). Stencil
  images bypass the fragment stage: zoomed and scissored, they replace the stencil values through
  the stencil write mask whatever the stencil and depth tests say, and no colour is written.
"""
import math

import numpy as np

from . import constants as C
from . import pixel_pack
from .pipeline import clip as clipping
from .pipeline.draw import _bounds
from .pipeline.fragment import fragment_state, line_point_ops
from .pipeline.pixels import rectangle_fragments

F32 = np.float32
BITMAP_EPSILON = F32(0.0001)
NO_ZOOM = (1.0, 1.0)      # glBitmap ignores glPixelZoom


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
    return tuple(float(c) for c in front[0])


def _unit_texcoords(state, transform):
    """Each unit's current texture coordinates, through its texture matrix when `transform`."""
    coords = []
    for unit in state.textures.units:
        tc = np.asarray(unit.current_texcoord, dtype=F32)
        if transform:
            tc = _transform_point(unit.matrix_stack.top, tc)
        coords.append(tuple(float(v) for v in tc))
    return tuple(coords)


def _store_raster(state, position, distance, colour, secondary, texcoords):
    raster = state.raster
    raster.position = tuple(float(v) for v in position)
    raster.distance = (float(distance),)
    raster.color = tuple(float(c) for c in colour)
    raster.secondary_color = tuple(float(c) for c in secondary)
    raster.texcoords = texcoords
    raster.texcoord = texcoords[0]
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
                  _unit_texcoords(state, True))


def window_pos(state, x, y, z, w=1.0) -> None:
    """glWindowPos (rastpos.c window_pos3f): window coordinates given directly."""
    near, far = state.depth_range
    z = F32(F32(F32(min(max(float(F32(z)), 0.0), 1.0)) * F32(far - near)) + F32(near))
    clamp = lambda c: tuple(min(max(float(v), 0.0), 1.0) for v in c)
    distance = state.current.fog_coord[0] if state.fog.coord_source[0] == C.GL_FOG_COORD else 0.0
    _store_raster(state, (F32(x), F32(y), z, F32(w)), distance, clamp(state.color),
                  clamp(state.current.secondary_color), _unit_texcoords(state, False))


# -- the quad: which pixels, which texels ----------------------------------------------------------

def _span(origin, zoom, count: int, lo_bound: int, hi_bound: int, upper_edge: bool):
    """Along one axis: the window pixels whose centres the quad from `origin` to origin + count *
    zoom covers (a centre on the lower edge is in, on the upper one out; the other way round
    with `upper_edge`), inside [lo_bound, hi_bound), and the image texel each reads."""
    origin = F32(origin)
    with np.errstate(all="ignore"):
        end = F32(origin + F32(F32(count) * F32(zoom)))
    lo, hi = (origin, end) if end >= origin else (end, origin)
    if not (math.isfinite(lo) and math.isfinite(hi)):
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    if upper_edge:
        first, stop = math.floor(float(lo) - 0.5) + 1, math.floor(float(hi) - 0.5) + 1
    else:
        first, stop = math.ceil(float(lo) - 0.5), math.ceil(float(hi) - 0.5)
    first, stop = max(first, lo_bound), min(stop, hi_bound)
    pixels = np.arange(first, max(stop, first), dtype=np.int64)
    texels = np.floor((pixels + 0.5 - float(origin)) / float(zoom)).astype(np.int64)
    return pixels, np.clip(texels, 0, count - 1)


def _quad_spans(state, fb, x: int, y: int, width: int, height: int, zoom):
    """(columns, source columns, rows, source rows) of the quad at window (x, y) zoomed by
    zoom = (x, y), inside the framebuffer and the scissor box."""
    zx, zy = F32(zoom[0]), F32(zoom[1])
    x0, y0, x1, y1 = (int(v) for v in _bounds(state, fb))
    cols, src_cols = _span(x, zx, width, x0, x1, False)
    with np.errstate(all="ignore"):
        far = F32(F32(y) + F32(F32(height) * zy))
        # Mesa's y flip truncates the far edge to an integer and measures the quad back from it
        top = F32(int(far)) if math.isfinite(far) and abs(far) < 2 ** 31 else far
        origin = F32(top - F32(F32(height) * zy))
    rows, src_rows = _span(origin, zy, height, y0, y1, True)
    return cols, src_cols, rows, src_rows


def _quad_depth(z) -> np.float32:
    """The raster z through the quad's clip space and llvmpipe's viewport: (2z - 1) * 0.5 + 0.5."""
    z = F32(z)
    with np.errstate(all="ignore"):
        return F32(F32(F32(F32(z * F32(2.0)) - F32(1.0)) * F32(0.5)) + F32(0.5))


def _draw_fragments(ctx, x, y, rgba, z, mask, zoom) -> None:
    """The fragments of an image (rgba (h, w, 4), z (h, w), mask (h, w)) zoomed at (x, y)."""
    state, fb = ctx.state, ctx.framebuffer
    h, w = mask.shape
    cols, src_cols, rows, src_rows = _quad_spans(state, fb, x, y, w, h, zoom)
    if not len(cols) or not len(rows):
        return
    ops = line_point_ops(fragment_state(state, fb), fb)
    rectangle_fragments(fb.color32, fb.depth, ops, cols, src_cols, rows, src_rows,
                        np.ascontiguousarray(rgba, dtype=F32), np.ascontiguousarray(z, dtype=F32),
                        np.ascontiguousarray(mask, dtype=np.uint8))


def _constant(shape, value) -> np.ndarray:
    return np.full(shape, value, dtype=F32)


# -- glBitmap ------------------------------------------------------------------------------------------
# Mesa's state tracker gathers bitmaps in a cache (st_cb_bitmap.c) and draws them all as one quad
# later: when a bitmap does not fit the cache's 512 x 32 window, has another raster colour or a
# raster z more than 1e-6 away, and before any draw, clear, read-back, glDrawPixels, glCopyPixels,
# glAccum, glFlush or glFinish. The quad is drawn with the state of that moment, not of the
# glBitmap calls (an alpha test enabled after a glBitmap applies to it), and overlapping bitmaps
# in one cache write each pixel once.

CACHE_W, CACHE_H = 512, 32
CACHE_Z_EPSILON = 1e-6


class BitmapCache:
    def __init__(self):
        self.bits = np.zeros((CACHE_H, CACHE_W), dtype=np.uint8)
        self.empty = True
        self.x = self.y = 0
        self.z = F32(0.0)
        self.colour = (0.0, 0.0, 0.0, 0.0)

    def fits(self, x, y, w, h, colour, z) -> bool:
        px, py = x - self.x, y - self.y
        return (0 <= px and px + w <= CACHE_W and 0 <= py and py + h <= CACHE_H
                and tuple(colour) == self.colour and not abs(float(z) - float(self.z)) > CACHE_Z_EPSILON)

    def add(self, x, y, bits, colour, z):
        h, w = bits.shape
        if self.empty:
            self.x, self.y = x, y - (CACHE_H - h) // 2
            self.z, self.colour, self.empty = z, tuple(colour), False
        px, py = x - self.x, y - self.y
        self.bits[py:py + h, px:px + w] |= bits


def flush_bitmaps(ctx) -> None:
    """Draw the bitmaps waiting in the cache, with the current state (st_flush_bitmap_cache)."""
    cache = getattr(ctx, "bitmap_cache", None)
    if cache is None or cache.empty:
        return
    colour = np.broadcast_to(np.asarray(cache.colour, dtype=F32), (CACHE_H, CACHE_W, 4))
    _draw_fragments(ctx, cache.x, cache.y, colour, _constant((CACHE_H, CACHE_W), _quad_depth(cache.z)),
                    cache.bits, NO_ZOOM)
    ctx.bitmap_cache = BitmapCache()


def bitmap(ctx, bits, xorig, yorig, xmove, ymove) -> None:
    """glBitmap of bits (height, width) uint8 (None: no image), then the raster position moves."""
    state = ctx.state
    raster = state.raster
    if not raster.valid[0]:
        return
    rx, ry, rz, rw = (F32(v) for v in raster.position)
    if bits is not None and bits.size:
        with np.errstate(all="ignore"):
            x = math.floor(F32(F32(rx + BITMAP_EPSILON) - F32(xorig)))
            y = math.floor(F32(F32(ry + BITMAP_EPSILON) - F32(yorig)))
        h, w = bits.shape
        if w > CACHE_W or h > CACHE_H:       # drawn at once, the cache left as it is
            colour = np.broadcast_to(np.asarray(raster.color, dtype=F32), (h, w, 4))
            _draw_fragments(ctx, x, y, colour, _constant((h, w), _quad_depth(rz)), bits, NO_ZOOM)
        else:
            cache = getattr(ctx, "bitmap_cache", None) or BitmapCache()
            ctx.bitmap_cache = cache
            if not cache.empty and not cache.fits(x, y, w, h, raster.color, rz):
                flush_bitmaps(ctx)
                cache = ctx.bitmap_cache
            cache.add(x, y, bits, raster.color, rz)
    with np.errstate(all="ignore"):
        raster.position = (float(F32(rx + F32(xmove))), float(F32(ry + F32(ymove))), float(rz), float(rw))


# -- glDrawPixels and glCopyPixels -------------------------------------------------------------------

def _window_origin(raster):
    """lroundf of the raster position: halves away from zero."""
    def lround(v):
        v = float(F32(v))
        return int(math.floor(abs(v) + 0.5)) * (1 if v >= 0 else -1)
    return lround(raster.position[0]), lround(raster.position[1])


def _depth_transfer(depth, transfer) -> np.ndarray:
    """glPixelTransfer's depth scale and bias, clamped to [0, 1]."""
    with np.errstate(all="ignore"):
        z = depth.astype(F32) * F32(transfer.depth_scale) + F32(transfer.depth_bias)
    return np.clip(np.nan_to_num(z, nan=0.0), F32(0.0), F32(1.0)).astype(F32)


def draw_image(ctx, kind: str, image) -> None:
    """Draw an unpacked image at the raster position: kind "color" (image (h, w, 4) float32
    colours), "depth" ((h, w) float32 depth after one pass of the depth transfer) or "stencil"
    ((h, w) int64 indices after the index shift and offset)."""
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
        z = _depth_transfer(image, state.pixel_transfer)
    else:
        rgba, z = image, _constant((h, w), z_quad)
    _draw_fragments(ctx, x, y, rgba, z, np.ones((h, w), dtype=np.uint8), _zoom(state))


def _write_stencil(ctx, x, y, indices) -> None:
    state, fb = ctx.state, ctx.framebuffer
    h, w = indices.shape
    cols, src_cols, rows, src_rows = _quad_spans(state, fb, x, y, w, h, _zoom(state))
    if not len(cols) or not len(rows) or not fb.has_stencil:
        return
    mask = np.uint8(int(state.buffers.stencil_writemask[0]) & 0xFF)
    values = (indices[np.ix_(src_rows, src_cols)] & 0xFF).astype(np.uint8)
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
        image = _colour_transfer(rgba, transfer)
    elif kind == "depth":
        z = (fb.read(srcx, srcy, width, height, "depth") / 16777215.0).astype(F32)
        image = _depth_transfer(z, transfer)
    else:
        image = index_transfer(fb.read(srcx, srcy, width, height, "stencil").astype(np.int64), transfer)
    draw_image(ctx, kind, image)


def _colour_transfer(rgba, transfer) -> np.ndarray:
    """Scale and bias (pixel_pack's), then GL_MAP_COLOR through OpenGL's initial maps."""
    if transfer is None:
        return rgba
    out = pixel_pack._transferred(rgba, transfer)
    return np.zeros_like(out) if transfer.map_color else out.astype(F32)


def index_transfer(indices, transfer) -> np.ndarray:
    """glPixelTransfer's index shift (negative: right) and offset."""
    shift = transfer.index_shift
    shifted = (indices << shift) if shift >= 0 else (indices >> -shift)
    return shifted + transfer.index_offset
