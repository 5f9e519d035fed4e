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

In GL_SELECT and GL_FEEDBACK mode nothing is drawn (Mesa's drawpix.c): a valid glRasterPos or
glWindowPos is a hit in GL_SELECT mode; with a valid raster position glBitmap, glDrawPixels and
glCopyPixels write GL_BITMAP_TOKEN, GL_DRAW_PIXEL_TOKEN, GL_COPY_PIXEL_TOKEN and the raster
position's vertex in GL_FEEDBACK mode (whatever the image's size), and glBitmap still moves the
raster position.
"""
from . import arguments as _arguments
from . import constants as C
from . import pixel_path
from . import pixel_unpack
from .errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE
from .gl_base import _as_float, _ctx, _error, _outside
from .pipeline import feedback, select
from .state.gl_state import reads_no_colour

COPY_TYPES = {C.GL_COLOR: "color", C.GL_DEPTH: "depth", C.GL_STENCIL: "stencil"}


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
        _raster_hit(ctx.state)


def _raster_hit(state):
    """In GL_SELECT mode a valid raster position (glRasterPos, glWindowPos) is a hit."""
    if state.select.render_mode == C.GL_SELECT and state.raster.valid[0]:
        select.SelectSlot(state.select).raster_position(state.raster.position)


def _window_pos(func, values):
    ctx = _prologue(func, tuple(values))
    if ctx is not None:
        x, y, z = (tuple(values) + (0.0,))[:3]
        pixel_path.window_pos(ctx.state, _as_float(x), _as_float(y), _as_float(z))
        _raster_hit(ctx.state)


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


def _not_rendering(state, token) -> bool:
    """Whether a pixel call draws nothing in this render mode; in GL_FEEDBACK mode its token
    and the raster position go to the feedback buffer first (while the position is valid)."""
    mode = state.select.render_mode
    if mode == C.GL_FEEDBACK and state.raster.valid[0]:
        feedback.pixel_token(state.select, token, state.raster)
    return mode != C.GL_RENDER


# -- glBitmap --------------------------------------------------------------------------------------

def glBitmap(width, height, xorig, yorig, xmove, ymove, bitmap):
    args = (width, height, xorig, yorig, xmove, ymove, bitmap)
    data = pixel_unpack.data_bytes(bitmap, C.GL_BITMAP)
    ctx = _prologue(glBitmap, args)
    if ctx is None:
        return
    if width < 0 or height < 0:
        return _error(ctx, GL_INVALID_VALUE, glBitmap, args)
    if _not_rendering(ctx.state, C.GL_BITMAP_TOKEN):
        data = None                  # the raster position moves all the same
    bits = None if data is None else pixel_unpack.unpack_image(
        ctx.state, width, height, 1, C.GL_BITMAP, C.GL_BITMAP, data, what="glBitmap")[0]
    pixel_path.bitmap(ctx, bits, _as_float(xorig), _as_float(yorig), _as_float(xmove), _as_float(ymove))


# -- glDrawPixels ------------------------------------------------------------------------------------

def _draw_pixels_error(format_, type_, framebuffer):
    """Mesa's glDrawPixels checks after the size (its error code, or None): the format and type
    (pixel_unpack.check_format_type), then the buffer a depth or stencil image needs."""
    code = pixel_unpack.check_format_type(format_, type_, "glDrawPixels")
    if code:
        return code
    if (format_ == C.GL_DEPTH_COMPONENT and not framebuffer.has_depth
            or format_ == C.GL_STENCIL_INDEX and not framebuffer.has_stencil):
        return GL_INVALID_OPERATION
    return None


def glDrawPixels(width, height, format, type, pixels):
    args = (width, height, format, type, pixels)
    ctx = _ctx()
    # PyOpenGL's conversion first (its KeyError for a type it has no array type for)
    data = pixel_unpack.pyopengl_pixels(ctx.state, 3, pixels, type)
    ctx = _prologue(glDrawPixels, args)
    if ctx is None:
        return
    if width < 0 or height < 0:
        return _error(ctx, GL_INVALID_VALUE, glDrawPixels, args)
    code = _draw_pixels_error(format, type, ctx.framebuffer)
    if code is not None:
        return _error(ctx, code, glDrawPixels, args)
    if _not_rendering(ctx.state, C.GL_DRAW_PIXEL_TOKEN):
        return
    if data is None or not ctx.state.raster.valid[0] or width == 0 or height == 0:
        return
    kind, image = _unpacked(ctx.state, width, height, format, type, data)
    pixel_path.draw_image(ctx, kind, image)


def _unpacked(state, width, height, format_, type_, data):
    """(kind, image) for pixel_path.draw_image: the image unpacked with pixel transfer applied."""
    kind = {C.GL_DEPTH_COMPONENT: "depth", C.GL_STENCIL_INDEX: "stencil"}.get(format_, "color")
    image = pixel_unpack.unpack_image(state, width, height, 1, format_, type_, data, what="glDrawPixels")[0]
    return kind, (image if kind == "color" else image[..., 0])      # depth, stencil: channel 0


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
    if type == C.GL_COLOR and reads_no_colour(ctx.state):
        return _error(ctx, GL_INVALID_OPERATION, glCopyPixels, args)
    if _not_rendering(ctx.state, C.GL_COPY_PIXEL_TOKEN):
        return
    pixel_path.copy_pixels(ctx, int(x), int(y), width, height, COPY_TYPES[type])


_A = _arguments
_arguments.apply_signatures(globals(), {
    "glPixelZoom": (_A.GLfloat,) * 2,
    "glBitmap": (_A.GLsizei, _A.GLsizei, _A.GLfloat, _A.GLfloat, _A.GLfloat, _A.GLfloat, None),
    "glDrawPixels": (_A.GLsizei, _A.GLsizei, _A.GLenum, _A.GLenum, None),
    "glCopyPixels": (_A.GLint, _A.GLint, _A.GLsizei, _A.GLsizei, _A.GLenum),
})

__all__ = [name for name in globals() if name.startswith(("gl", "GL_"))]
