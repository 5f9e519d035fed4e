"""GL calls of the pixel path: glRasterPos*, glWindowPos*, glBitmap, glDrawPixels, glCopyPixels and
glPixelZoom, with PyOpenGL's names and argument conversions and Mesa 22.3's errors (measured on
llvmpipe). softrender.GL re-exports them; the work is in softrender/pixel_path.py.

Errors: every call is GL_INVALID_OPERATION between glBegin and glEnd; a negative width or height
is GL_INVALID_VALUE before anything else; glDrawPixels then checks an integer format
(GL_INVALID_OPERATION), the format and type (GL_INVALID_ENUM, or GL_INVALID_OPERATION for a
packed type the format does not fit) and the buffer a depth or stencil image needs
(GL_INVALID_OPERATION); glCopyPixels a type other than GL_COLOR, GL_DEPTH, GL_STENCIL
(GL_INVALID_ENUM), then the buffers. An invalid raster position draws nothing, without an error.
A type PyOpenGL has no array type for raises its KeyError before GL is called.
"""
import numpy as np

from . import arguments as _arguments
from . import constants as C
from . import pixel_pack
from . import pixel_path
from .errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE
from .gl_base import _as_float, _ctx, _error, _outside
from .gl_state_calls import _bitmap_bits

COPY_TYPES = {C.GL_COLOR: "color", C.GL_DEPTH: "depth", C.GL_STENCIL: "stencil"}
BITMAP_FORMATS = (C.GL_COLOR_INDEX, C.GL_STENCIL_INDEX)


def _prologue(func, args):
    """The context, or None after GL_INVALID_OPERATION inside glBegin/glEnd."""
    ctx = _ctx()
    return None if _outside(ctx, func, args) else ctx


# -- glRasterPos and glWindowPos --------------------------------------------------------------------

def _raster_pos(func, values):
    ctx = _prologue(func, tuple(values))
    if ctx is not None:
        x, y, z, w = (tuple(values) + (0.0, 1.0)[len(values) - 2:])[:4]
        pixel_path.raster_pos(ctx.state, [_as_float(v) for v in (x, y, z, w)])


def _window_pos(func, values):
    ctx = _prologue(func, tuple(values))
    if ctx is not None:
        x, y, z = (tuple(values) + (0.0,))[:3]
        pixel_path.window_pos(ctx.state, _as_float(x), _as_float(y), _as_float(z))


_CTYPES = {"s": _arguments.GLshort, "i": _arguments.GLint, "f": _arguments.GLfloat,
           "d": _arguments.GLdouble}


def _make_position_calls(prefix, sizes, setter):
    """glRasterPos2f ... glRasterPos4dv (or glWindowPos*): scalar and vector forms."""
    made = {}
    for n in sizes:
        for suffix, ctype in _CTYPES.items():
            def scalar(*values, _name=f"{prefix}{n}{suffix}"):
                setter(made[_name], values)

            def vector(v, _n=n, _ctype=ctype, _name=f"{prefix}{n}{suffix}v"):
                setter(made[_name], _arguments.vector(v, _ctype, _n))
            scalar.__name__, vector.__name__ = f"{prefix}{n}{suffix}", f"{prefix}{n}{suffix}v"
            made[scalar.__name__] = _arguments.with_signature(scalar, (ctype,) * n)
            made[vector.__name__] = vector
    return made


globals().update(_make_position_calls("glRasterPos", (2, 3, 4), _raster_pos))
globals().update(_make_position_calls("glWindowPos", (2, 3), _window_pos))


# -- glPixelZoom -------------------------------------------------------------------------------------

def glPixelZoom(xfactor, yfactor):
    ctx = _prologue(glPixelZoom, (xfactor, yfactor))
    if ctx is not None:
        ctx.state.pixel_transfer.zoom_x = _as_float(xfactor)
        ctx.state.pixel_transfer.zoom_y = _as_float(yfactor)


# -- glBitmap --------------------------------------------------------------------------------------

def glBitmap(width, height, xorig, yorig, xmove, ymove, bitmap):
    args = (width, height, xorig, yorig, xmove, ymove, bitmap)
    data = None if bitmap is None else _arguments.as_array(bitmap, _arguments.GLubyte)
    ctx = _prologue(glBitmap, args)
    if ctx is None:
        return
    if width < 0 or height < 0:
        return _error(ctx, GL_INVALID_VALUE, glBitmap, args)
    bits = None if data is None else _bitmap_bits(data, width, height, ctx.state.unpack)
    pixel_path.bitmap(ctx, bits, _as_float(xorig), _as_float(yorig), _as_float(xmove), _as_float(ymove))


# -- glDrawPixels ------------------------------------------------------------------------------------

def _client_array(data, type_):
    """The image as PyOpenGL hands it to GL: bytes as they are, other values converted to the
    type's array; None stays None (a null pointer)."""
    if data is None:
        return None
    dtype = pixel_pack.result_dtype(type_)
    if isinstance(data, (bytes, bytearray, memoryview)):
        return np.frombuffer(bytes(data), dtype=np.uint8)
    return np.ascontiguousarray(np.asarray(data).astype(dtype, copy=False)).view(np.uint8).reshape(-1)


def _draw_pixels_error(format_, type_, framebuffer):
    """Mesa's glDrawPixels checks after the size (its error code, or None)."""
    if format_ in pixel_pack.INTEGER_FORMATS:
        return GL_INVALID_OPERATION
    code = _format_type_error(format_, type_)
    if code is not None:
        return code
    if (format_ == C.GL_DEPTH_COMPONENT and not framebuffer.has_depth
            or format_ == C.GL_STENCIL_INDEX and not framebuffer.has_stencil):
        return GL_INVALID_OPERATION
    return None


def _format_type_error(format_, type_):
    """_mesa_error_check_format_and_type for glDrawPixels, through the unpack module's check."""
    try:
        from .pixel_unpack import check_format_type
    except ImportError:
        return _fallback_format_type_error(format_, type_)
    return check_format_type(format_, type_, "glDrawPixels") or None


def _fallback_format_type_error(format_, type_):
    if type_ == C.GL_BITMAP:
        return None if format_ in BITMAP_FORMATS else GL_INVALID_ENUM
    if format_ not in pixel_pack.PYOPENGL_FORMATS or format_ == C.GL_BITMAP:
        return GL_INVALID_ENUM
    code = pixel_pack._format_type_error(format_, type_)
    if format_ == C.GL_COLOR_INDEX and code == GL_INVALID_OPERATION:
        return None                    # drawn through the I_TO_* maps
    if format_ in (C.GL_DEPTH_COMPONENT, C.GL_STENCIL_INDEX, C.GL_COLOR_INDEX) and type_ in pixel_pack.PACKED_TYPES:
        return GL_INVALID_OPERATION
    return code


def glDrawPixels(width, height, format, type, pixels):
    args = (width, height, format, type, pixels)
    data = _client_array(pixels, type)             # PyOpenGL's KeyError for an unknown type
    ctx = _prologue(glDrawPixels, args)
    if ctx is None:
        return
    if width < 0 or height < 0:
        return _error(ctx, GL_INVALID_VALUE, glDrawPixels, args)
    code = _draw_pixels_error(format, type, ctx.framebuffer)
    if code is not None:
        return _error(ctx, code, glDrawPixels, args)
    if data is None or not ctx.state.raster.valid[0] or width == 0 or height == 0:
        return
    kind, image = _unpacked(ctx.state, width, height, format, type, data)
    pixel_path.draw_image(ctx, kind, image)


def _unpacked(state, width, height, format_, type_, data):
    """(kind, image) for pixel_path.draw_image, from the unpack module (pixel transfer applied)."""
    kind = {C.GL_DEPTH_COMPONENT: "depth", C.GL_STENCIL_INDEX: "stencil"}.get(format_, "color")
    try:
        from .pixel_unpack import unpack_image
    except ImportError:
        unpack_image = _interim_unpack
    rgba = unpack_image(state, width, height, 1, format_, type_, data, what="glDrawPixels")[0]
    if kind == "depth":
        return kind, rgba[..., 0].astype(np.float32)
    if kind == "stencil":
        return kind, rgba[..., 0].astype(np.int64)
    return kind, rgba


_UNSIGNED = {C.GL_UNSIGNED_BYTE: 255.0, C.GL_UNSIGNED_SHORT: 65535.0, C.GL_UNSIGNED_INT: 4294967295.0}
_SIGNED = {C.GL_BYTE: 127.0, C.GL_SHORT: 32767.0, C.GL_INT: 2147483647.0}
_CHANNELS = {**pixel_pack.COLOR_FORMATS, C.GL_LUMINANCE: (0, 1, 2), C.GL_LUMINANCE_ALPHA: ((0, 1, 2), 3)}


def _interim_unpack(state, width, height, depth, format_, type_, data, *, what):
    """Stands in for pixel_unpack.unpack_image until that module exists: the unpacked (not packed)
    types only, under glPixelStore's alignment, row length, skips and byte swapping, with the
    pixel transfer's scales and biases; (1, height, width, 4) float32 (index or depth in channel
    0). Data shorter than the image reads as zeros."""
    store = state.unpack
    dtype = np.dtype(pixel_pack.result_dtype(type_))
    if type_ not in pixel_pack.BASIC_TYPES:
        raise NotImplementedError(f"{what}: type {type_:#x} needs softrender.pixel_unpack")
    count = 1 if format_ in (C.GL_DEPTH_COMPONENT, C.GL_STENCIL_INDEX, C.GL_COLOR_INDEX) else \
        pixel_pack.PYOPENGL_FORMATS[format_]
    row_pixels = store.row_length if store.row_length > 0 else width
    group = count * dtype.itemsize
    row_bytes = -(-row_pixels * group // store.alignment) * store.alignment if dtype.itemsize < store.alignment \
        else row_pixels * group
    start = store.skip_rows * row_bytes + store.skip_pixels * group
    need = start + (height - 1) * row_bytes + width * group
    raw = np.zeros(max(need, 0), dtype=np.uint8)
    raw[:min(len(data), need)] = data[:need]
    rows = [raw[start + r * row_bytes:start + r * row_bytes + width * group] for r in range(height)]
    values = np.frombuffer(b"".join(r.tobytes() for r in rows), dtype=dtype.newbyteorder(
        ">" if store.swap_bytes != (dtype.byteorder == ">") and dtype.itemsize > 1 else "="))
    values = values.astype(np.float64).reshape(height, width, count)
    out = np.zeros((1, height, width, 4), dtype=np.float32)
    transfer = state.pixel_transfer
    if count == 1 and format_ in (C.GL_STENCIL_INDEX, C.GL_COLOR_INDEX):
        out[0, ..., 0] = pixel_path.index_transfer(values[..., 0].astype(np.int64), transfer)
        return out
    scale = _UNSIGNED.get(type_) or _SIGNED.get(type_)
    f = values if scale is None else np.maximum(values / scale, -1.0)
    if format_ == C.GL_DEPTH_COMPONENT:
        out[0, ..., 0] = pixel_path._depth_transfer(f.astype(np.float32)[..., 0], transfer)
        return out
    out[0, ..., 3] = 1.0
    for k, channel in enumerate(_CHANNELS[format_]):
        out[0, ..., channel] = f[..., k, None] if isinstance(channel, tuple) else f[..., k]
    return pixel_path._colour_transfer(out[0], transfer)[None]


# -- glCopyPixels ------------------------------------------------------------------------------------

def glCopyPixels(x, y, width, height, type):
    args = (x, y, width, height, type)
    ctx = _prologue(glCopyPixels, args)
    if ctx is None:
        return
    if width < 0 or height < 0:
        return _error(ctx, GL_INVALID_VALUE, glCopyPixels, args)
    if type not in COPY_TYPES:
        return _error(ctx, GL_INVALID_ENUM, glCopyPixels, args)
    fb = ctx.framebuffer
    if type == C.GL_DEPTH and not fb.has_depth or type == C.GL_STENCIL and not fb.has_stencil:
        return _error(ctx, GL_INVALID_OPERATION, glCopyPixels, args)
    pixel_path.copy_pixels(ctx, int(x), int(y), width, height, COPY_TYPES[type])


_A = _arguments
_arguments.apply_signatures(globals(), {
    "glPixelZoom": (_A.GLfloat,) * 2,
    "glBitmap": (_A.GLsizei, _A.GLsizei, _A.GLfloat, _A.GLfloat, _A.GLfloat, _A.GLfloat, None),
    "glDrawPixels": (_A.GLsizei, _A.GLsizei, _A.GLenum, _A.GLenum, None),
    "glCopyPixels": (_A.GLint, _A.GLint, _A.GLsizei, _A.GLsizei, _A.GLenum),
})

__all__ = [name for name in globals() if name.startswith(("gl", "GL_"))]
