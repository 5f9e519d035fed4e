"""softrender.GL: OpenGL 1.x calls with PyOpenGL's names, argument conventions and return types.

This module parses arguments and validates them (GL errors as Mesa raises them); the work happens in
the context (context.py) and the pipeline stages (pipeline/). Arguments convert as PyOpenGL's ctypes
layer converts them, raising what it raises (softrender/arguments.py; the table of C signatures is
at the end of this module). With softrender.ERROR_CHECKING true, a call that sets an error raises
GLError at once, or, as in PyOpenGL, at glEnd for calls from glBegin (even a failed one) to glEnd.
"""
import math

import numpy as np

import softrender as _softrender

from . import context as _context
from . import pixel_pack
from . import pixel_path
from .constants import *  # noqa: F401,F403 - the GL enumerants are part of this module's API
from . import constants as C
from .errors import (GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE, GL_OUT_OF_MEMORY,
                     GL_STACK_OVERFLOW, GL_STACK_UNDERFLOW, GLError)
from .pipeline.assemble import DRAW_MODES
from . import arguments as _arguments
from .state import queries, transform
from .state.gl_state import (ARRAY_TYPES, CAPABILITIES, CLIENT_ARRAYS, GL_HALF_FLOAT, color_writemask,
                              reads_no_colour)
from . import gl_base as _base
from . import gl_texture_calls as _texture
from . import extensions as _extensions
from .gl_base import (NoContextError, _as_float, _byte_to_float, _clamp01, _ctx, _error,  # noqa: F401
                      _int_to_float, _outside, _short_to_float)

DEPTH_FUNCS = range(C.GL_NEVER, C.GL_ALWAYS + 1)
CLEAR_BITS = C.GL_COLOR_BUFFER_BIT | C.GL_DEPTH_BUFFER_BIT | C.GL_STENCIL_BUFFER_BIT | C.GL_ACCUM_BUFFER_BIT
INDEX_TYPES = {C.GL_UNSIGNED_BYTE: np.uint8, C.GL_UNSIGNED_SHORT: np.uint16, C.GL_UNSIGNED_INT: np.uint32}
MAX_VIEWPORT = 16384


def _equal_as_floats(a, b) -> bool:
    """Mesa checks glOrtho/glFrustum's double arguments after converting them to float."""
    return _as_float(a) == _as_float(b)


# ---------------------------------------------------------------------------------------------
# errors, strings, synchronisation

def glGetError():
    ctx = _ctx()
    if ctx.begin_mode is not None:
        # GL_INVALID_OPERATION itself, as Mesa: glGetError is not allowed inside glBegin/glEnd.
        ctx.set_error(GL_INVALID_OPERATION)
        return 0
    return ctx.take_error()


_STRINGS = {C.GL_VENDOR: b"softrender", C.GL_RENDERER: b"softrender (numba rasterizer)",
            C.GL_VERSION: ("1.5 softrender " + _softrender.__version__).encode(),
            C.GL_EXTENSIONS: _extensions.EXTENSIONS_STRING}


def glGetString(name):
    ctx = _ctx()
    if ctx.begin_mode is not None:
        return _error(ctx, GL_INVALID_OPERATION, glGetString, (name,))
    if name not in _STRINGS:
        return _error(ctx, GL_INVALID_ENUM, glGetString, (name,))
    return _STRINGS[name]


def glFinish():
    ctx = _ctx()
    if not _outside(ctx, glFinish, ()):    # draws what is batched (or errs inside glBegin/glEnd)
        pixel_path.flush_bitmaps(ctx)


def glFlush():
    ctx = _ctx()
    if not _outside(ctx, glFlush, ()):
        pixel_path.flush_bitmaps(ctx)


# ---------------------------------------------------------------------------------------------
# framebuffer state

def glViewport(x, y, width, height):
    ctx = _ctx()
    if _outside(ctx, glViewport, (x, y, width, height)):
        return
    if width < 0 or height < 0:
        return _error(ctx, GL_INVALID_VALUE, glViewport, (x, y, width, height))
    ctx.state.viewport = (int(x), int(y), min(int(width), MAX_VIEWPORT), min(int(height), MAX_VIEWPORT))


def glClearColor(red, green, blue, alpha):
    ctx = _ctx()
    if _outside(ctx, glClearColor, (red, green, blue, alpha)):
        return
    # Fixed-point colour buffers clamp the clear colour to [0, 1] when it is set (NaN to 0).
    ctx.state.clear_color = tuple(_clamp01(_as_float(v)) for v in (red, green, blue, alpha))


def glClearDepth(depth):
    ctx = _ctx()
    if _outside(ctx, glClearDepth, (depth,)):
        return
    ctx.state.clear_depth = _clamp01(depth)        # a GLclampd: Mesa keeps the double


glClearDepthf = glClearDepth


def glClear(mask):
    ctx = _ctx()
    if _outside(ctx, glClear, (mask,)):
        return
    if mask & ~CLEAR_BITS:
        return _error(ctx, GL_INVALID_VALUE, glClear, (mask,))
    pixel_path.flush_bitmaps(ctx)
    if ctx.pick_recorder is not None and ctx.state.select.render_mode == C.GL_RENDER:
        ctx.pick_recorder.new_frame()      # a clear starts softrender.pick's next frame
    state, fb = ctx.state, ctx.framebuffer
    # Mesa clears the draw buffer's bounds: the scissor box while the scissor test is on, each
    # buffer through its write mask; a buffer the framebuffer lacks is not cleared (no error).
    region = _draw_region(ctx)
    if mask & C.GL_COLOR_BUFFER_BIT:
        fb.clear_color(state.clear_color, region, color_writemask(state))
    if mask & C.GL_DEPTH_BUFFER_BIT and state.depth_mask:
        fb.clear_depth(state.clear_depth, region)
    if mask & C.GL_STENCIL_BUFFER_BIT:
        fb.clear_stencil(state.buffers.stencil_clear[0], state.buffers.stencil_writemask[0], region)
    if mask & C.GL_ACCUM_BUFFER_BIT:
        fb.clear_accum(state.buffers.accum_clear, region)


def _draw_region(ctx):
    """The framebuffer, cut to the scissor box while GL_SCISSOR_TEST is on (x0, y0, x1, y1)."""
    fb = ctx.framebuffer
    if C.GL_SCISSOR_TEST not in ctx.state.enabled:
        return fb.whole()
    return fb.clip(*(int(v) for v in ctx.state.fragment.scissor_box))


def _clamp_accum(value) -> float:
    """Mesa's CLAMP(v, -1, 1) of a GLfloat: NaN fails the lower comparison and becomes -1."""
    value = _as_float(value)
    return (1.0 if value > 1.0 else value) if value > -1.0 else -1.0


def glClearAccum(red, green, blue, alpha):
    ctx = _ctx()
    if _outside(ctx, glClearAccum, (red, green, blue, alpha)):
        return
    ctx.state.buffers.accum_clear = tuple(_clamp_accum(v) for v in (red, green, blue, alpha))


_ACCUM_OPS = {C.GL_ACCUM: "accum", C.GL_LOAD: "load", C.GL_RETURN: "return", C.GL_MULT: "mult",
              C.GL_ADD: "add"}


def glAccum(op, value):
    """The accumulation buffer operations over the draw region (the scissor box while the
    scissor test is on), as Mesa's main/accum.c computes them (pipeline/framebuffer.py)."""
    ctx = _ctx()
    if _outside(ctx, glAccum, (op, value)):
        return
    if op not in _ACCUM_OPS:
        return _error(ctx, GL_INVALID_ENUM, glAccum, (op, value))
    fb = ctx.framebuffer
    if fb.accum is None:
        return _error(ctx, GL_INVALID_OPERATION, glAccum, (op, value))
    fb.accumulate(_ACCUM_OPS[op], _as_float(value), _draw_region(ctx),
                  color_writemask(ctx.state))


def glEnable(cap):
    _set_capability(cap, True, glEnable)


def glDisable(cap):
    _set_capability(cap, False, glDisable)


def _set_capability(cap, on, func):
    ctx = _ctx()
    if _outside(ctx, func, (cap,)):
        return
    if cap not in CAPABILITIES and cap not in CLIENT_ARRAYS:
        return _error(ctx, GL_INVALID_ENUM, func, (cap,))
    if cap == C.GL_SCISSOR_TEST:
        pixel_path.flush_bitmaps(ctx)    # Mesa draws waiting bitmaps with the old scissor test
    code = _texture.capability_error(ctx.state, cap)
    if code:
        return _error(ctx, code, func, (cap,))
    ctx.state.set_enabled(cap, on)


def glIsEnabled(cap):
    ctx = _ctx()
    if ctx.begin_mode is not None:
        _error(ctx, GL_INVALID_OPERATION, glIsEnabled, (cap,))
        return 0
    code = GL_INVALID_ENUM if cap not in CAPABILITIES and cap not in CLIENT_ARRAYS else (
        _texture.capability_error(ctx.state, cap))
    if code:
        _error(ctx, code, glIsEnabled, (cap,))
        return 0
    return int(ctx.state.is_enabled(cap))


def glDepthFunc(func):
    ctx = _ctx()
    if _outside(ctx, glDepthFunc, (func,)):
        return
    if func not in DEPTH_FUNCS:
        return _error(ctx, GL_INVALID_ENUM, glDepthFunc, (func,))
    ctx.state.depth_func = int(func)
    ctx.state.touch()


def glDepthMask(flag):
    ctx = _ctx()
    if _outside(ctx, glDepthMask, (flag,)):
        return
    ctx.state.depth_mask = int(flag)      # the GLboolean as given: glGetIntegerv reads it back
    ctx.state.touch()


def glDepthRange(near, far):
    ctx = _ctx()
    if _outside(ctx, glDepthRange, (near, far)):
        return
    # Mesa keeps the clamped range as float32 (NaN clamps to 0)
    ctx.state.depth_range = (_as_float(_clamp01(near)), _as_float(_clamp01(far)))


glDepthRangef = glDepthRange


def glShadeModel(mode):
    ctx = _ctx()
    if _outside(ctx, glShadeModel, (mode,)):
        return
    # GL_PHONG_WIN: WIN_phong_shading (Mesa has no such extension and raises GL_INVALID_ENUM)
    if mode not in (C.GL_FLAT, C.GL_SMOOTH, C.GL_PHONG_WIN):
        return _error(ctx, GL_INVALID_ENUM, glShadeModel, (mode,))
    ctx.state.shade_model = int(mode)


def glPointSize(size):
    ctx = _ctx()
    if _outside(ctx, glPointSize, (size,)):
        return
    value = _as_float(size)
    if value <= 0.0:         # NaN passes, as in Mesa
        return _error(ctx, GL_INVALID_VALUE, glPointSize, (size,))
    ctx.state.point_size = value


def glLineWidth(width):
    ctx = _ctx()
    if _outside(ctx, glLineWidth, (width,)):
        return
    value = _as_float(width)
    if value <= 0.0:         # NaN passes, as in Mesa
        return _error(ctx, GL_INVALID_VALUE, glLineWidth, (width,))
    ctx.state.line_width = value


# GL 2.0's point sprite origin, which Mesa's glPointParameter takes
GL_POINT_SPRITE_COORD_ORIGIN, GL_LOWER_LEFT, GL_UPPER_LEFT = 0x8CA0, 0x8CA1, 0x8CA2
_POINT_SIZE_LIMITS = {C.GL_POINT_SIZE_MIN: "size_min", C.GL_POINT_SIZE_MAX: "size_max",
                      C.GL_POINT_FADE_THRESHOLD_SIZE: "fade_threshold"}


def _set_point_parameter(func, pname, params, ints):
    """glPointParameter* as Mesa's _mesa_PointParameterfv: integers become floats first; the size
    limits and the fade threshold must not be negative (NaN passes); the scalar forms give the
    distance attenuation (param, 0, 0)."""
    raw = _params(params, 3, ints)      # PyOpenGL converts the array before GL runs
    ctx = _ctx()
    args = (pname, params)
    if _outside(ctx, func, args):
        return
    values = raw.astype(np.float32)
    point = ctx.state.point
    if pname == C.GL_POINT_DISTANCE_ATTENUATION:
        point.distance_attenuation = tuple(float(v) for v in values[:3])
    elif pname in _POINT_SIZE_LIMITS:
        if values[0] < 0.0:
            return _error(ctx, GL_INVALID_VALUE, func, args)
        setattr(point, _POINT_SIZE_LIMITS[pname], (float(values[0]),))
    elif pname == GL_POINT_SPRITE_COORD_ORIGIN:
        # (GLenum) of the float; nothing draws point sprites yet
        origin = int(values[0]) if np.isfinite(values[0]) else 0
        if origin not in (GL_LOWER_LEFT, GL_UPPER_LEFT):
            return _error(ctx, GL_INVALID_VALUE, func, args)
        point.sprite_coord_origin = origin
    else:
        return _error(ctx, GL_INVALID_ENUM, func, args)
    ctx.state.touch()


def glPointParameterf(pname, param):
    _set_point_parameter(glPointParameterf, pname, param, False)


def glPointParameterfv(pname, params):
    _set_point_parameter(glPointParameterfv, pname, params, False)


def glPointParameteri(pname, param):
    _set_point_parameter(glPointParameteri, pname, param, True)


def glPointParameteriv(pname, params):
    _set_point_parameter(glPointParameteriv, pname, params, True)


def glLineStipple(factor, pattern):
    """Mesa clamps the repeat factor to [1, 256] and keeps the pattern's low 16 bits; no errors."""
    ctx = _ctx()
    if _outside(ctx, glLineStipple, (factor, pattern)):
        return
    ctx.state.line.stipple_repeat = (min(max(int(factor), 1), 256),)
    ctx.state.line.stipple_pattern = (int(pattern) & 0xFFFF,)
    ctx.state.touch()


# ---------------------------------------------------------------------------------------------
# matrices

def glMatrixMode(mode):
    ctx = _ctx()
    if _outside(ctx, glMatrixMode, (mode,)):
        return
    if mode not in transform.STACK_DEPTHS:
        return _error(ctx, GL_INVALID_ENUM, glMatrixMode, (mode,))
    ctx.state.matrix_mode = int(mode)


def glLoadIdentity():
    ctx = _ctx()
    if not _outside(ctx, glLoadIdentity, ()):
        ctx.state.stack.load(transform.IDENTITY)


def _matrix_call(func, args, matrix, multiply):
    ctx = _ctx()
    if _outside(ctx, func, args):
        return
    if matrix is None:
        return
    if multiply:
        ctx.state.stack.multiply(matrix)
    else:
        ctx.state.stack.load(matrix)


def _matrix_array(m, ctype):
    """glLoadMatrix/glMultMatrix's parameter: exactly 16 values, as PyOpenGL checks it."""
    return transform.from_gl(_arguments.fixed_array(m, ctype, 16))


def glLoadMatrixf(m):
    _matrix_call(glLoadMatrixf, (m,), _matrix_array(m, _arguments.GLfloat), False)


def glLoadMatrixd(m):
    _matrix_call(glLoadMatrixd, (m,), _matrix_array(m, _arguments.GLdouble), False)


def glMultMatrixf(m):
    _matrix_call(glMultMatrixf, (m,), _matrix_array(m, _arguments.GLfloat), True)


def glMultMatrixd(m):
    _matrix_call(glMultMatrixd, (m,), _matrix_array(m, _arguments.GLdouble), True)


def glTranslatef(x, y, z):
    _matrix_call(glTranslatef, (x, y, z), transform.translation(x, y, z), True)


def glTranslated(x, y, z):
    _matrix_call(glTranslated, (x, y, z), transform.translation(x, y, z), True)


def glScalef(x, y, z):
    _matrix_call(glScalef, (x, y, z), transform.scaling(x, y, z), True)


def glScaled(x, y, z):
    _matrix_call(glScaled, (x, y, z), transform.scaling(x, y, z), True)


def glRotatef(angle, x, y, z):
    _matrix_call(glRotatef, (angle, x, y, z), transform.rotation(angle, x, y, z), True)


def glRotated(angle, x, y, z):
    _matrix_call(glRotated, (angle, x, y, z), transform.rotation(angle, x, y, z), True)


def glOrtho(left, right, bottom, top, near, far):
    args = (left, right, bottom, top, near, far)
    ctx = _ctx()
    if _outside(ctx, glOrtho, args):
        return
    if _equal_as_floats(left, right) or _equal_as_floats(bottom, top) or _equal_as_floats(near, far):
        return _error(ctx, GL_INVALID_VALUE, glOrtho, args)
    ctx.state.stack.multiply(transform.ortho(*args))


def glFrustum(left, right, bottom, top, near, far):
    args = (left, right, bottom, top, near, far)
    ctx = _ctx()
    if _outside(ctx, glFrustum, args):
        return
    if (_as_float(near) <= 0.0 or _as_float(far) <= 0.0 or _equal_as_floats(near, far)
            or _equal_as_floats(left, right) or _equal_as_floats(bottom, top)):
        return _error(ctx, GL_INVALID_VALUE, glFrustum, args)
    ctx.state.stack.multiply(transform.frustum(*args))


def glPushMatrix():
    ctx = _ctx()
    if not _outside(ctx, glPushMatrix, ()) and not ctx.state.stack.push():
        _error(ctx, GL_STACK_OVERFLOW, glPushMatrix, ())


def glPopMatrix():
    ctx = _ctx()
    if not _outside(ctx, glPopMatrix, ()) and not ctx.state.stack.pop():
        _error(ctx, GL_STACK_UNDERFLOW, glPopMatrix, ())


# ---------------------------------------------------------------------------------------------
# glBegin / glEnd and the current attributes

def glBegin(mode):
    _base.checking_paused = True           # before the argument is converted, as in PyOpenGL
    mode = _arguments.convert(mode, _arguments.GLenum, 1)
    ctx = _ctx()
    if ctx.begin_mode is not None:
        return _error(ctx, GL_INVALID_OPERATION, glBegin, (mode,))
    if mode not in DRAW_MODES:
        return _error(ctx, GL_INVALID_ENUM, glBegin, (mode,))
    ctx.begin(int(mode))


def glEnd():
    ctx = _ctx()
    _base.checking_paused = False
    if ctx.begin_mode is None:
        return _error(ctx, GL_INVALID_OPERATION, glEnd, ())
    ctx.end()
    if _softrender.ERROR_CHECKING and ctx.error:
        raise GLError(ctx.take_error(), None, (), glEnd)


# The glVertex calls go straight to the current context's appender (context.py publishes it at
# glBegin/glEnd and make_current): they are the hottest calls of an immediate-mode program.
def _no_context_vertex(x, y, z, w):
    _ctx().vertex(x, y, z, w)     # raises NoContextError when no context is current


_vertex = _no_context_vertex


def _set_vertex_sink(sink):
    global _vertex
    _vertex = sink


_context.vertex_sink_listeners.append(_set_vertex_sink)


class _NoState:
    """Stands for the current state before any context is current: using it raises."""

    def __getattr__(self, name):
        _ctx()

    def __setattr__(self, name, value):
        _ctx()


# Where glColor* and glNormal* store the current colour and normal (context.py publishes them):
# the current context's State, or a context.FirstCallWatch.
_color_target = _normal_target = _NoState()


def _set_state(color_target, normal_target):
    global _color_target, _normal_target
    _color_target, _normal_target = color_target, normal_target


_context.state_listeners.append(_set_state)


# PyOpenGL (ctypes) passes arguments past the declared ones on to C; here they are a TypeError:
# taking them (`*extra`, or a parameter defaulting to None) costs 2-4% of a glVertex3f pair.
def glVertex2f(x, y):
    _vertex(x, y, 0.0, 1.0)


def glVertex3f(x, y, z):
    _vertex(x, y, z, 1.0)


def glVertex4f(x, y, z, w):
    _vertex(x, y, z, w)


# GLdouble takes what GLfloat takes; Mesa rounds it to float as softrender does.
glVertex2d, glVertex3d, glVertex4d = glVertex2f, glVertex3f, glVertex4f


def _padding(count):
    """z and w a glVertex of `count` components leaves at 0 and 1."""
    return (0.0, 1.0)[count - 2:]


def _integer_vertex(name, count, ctype):
    """glVertex{count}{i,s}: integers wrapped to the C type (ctypes' conversion), then a vertex."""
    padding = _padding(count)

    def vertex(*values):
        _vertex(*values, *padding)
    vertex.__name__ = name
    return _arguments.with_signature(vertex, (ctype,) * count)


def _vector_vertex(name, count, ctype):
    """glVertex{count}{f,d,i,s}v: a fixed-size array parameter, then a vertex."""
    padding = _padding(count)

    def vertex(v):
        _vertex(*_arguments.vector(v, ctype, count), *padding)
    vertex.__name__ = name
    return vertex


for _count in (2, 3, 4):
    for _suffix, _ctype in (("i", _arguments.GLint), ("s", _arguments.GLshort)):
        globals()[f"glVertex{_count}{_suffix}"] = _integer_vertex(f"glVertex{_count}{_suffix}", _count, _ctype)
    for _suffix, _ctype in (("f", _arguments.GLfloat), ("d", _arguments.GLdouble),
                            ("i", _arguments.GLint), ("s", _arguments.GLshort)):
        globals()[f"glVertex{_count}{_suffix}v"] = _vector_vertex(f"glVertex{_count}{_suffix}v", _count, _ctype)


_VERTEX_BY_COUNT = {2: glVertex2d, 3: glVertex3d, 4: glVertex4d}


def glVertex(*args):
    """PyOpenGL's convenience form: glVertex2d/3d/4d chosen by the number of values."""
    values = args[0] if len(args) == 1 else args
    return _VERTEX_BY_COUNT[len(values)](*values)


# The current colour is stored as Python floats. float(v * 1.0) takes what ctypes' GLfloat takes:
# float() alone would also parse text, `* 1.0` alone would let an array through; the TypeError
# or OverflowError becomes ctypes' ArgumentError, as PyOpenGL raises it.
def glColor3f(red, green, blue):
    try:
        _color_target.color = (float(red * 1.0), float(green * 1.0), float(blue * 1.0), 1.0)
    except (TypeError, OverflowError):
        raise _arguments.first_wrong((red, green, blue)) from None


def glColor4f(red, green, blue, alpha):
    try:
        _color_target.color = (float(red * 1.0), float(green * 1.0), float(blue * 1.0), float(alpha * 1.0))
    except (TypeError, OverflowError):
        raise _arguments.first_wrong((red, green, blue, alpha)) from None


glColor3d, glColor4d = glColor3f, glColor4f


def _unsigned_byte_color(*values):
    _color_target.color = tuple(v / 255.0 for v in values) + (1.0,) * (4 - len(values))


def glColor3ub(red, green, blue):
    _unsigned_byte_color(red, green, blue)


def glColor4ub(red, green, blue, alpha):
    _unsigned_byte_color(red, green, blue, alpha)


def glColor3fv(v):
    glColor3f(*_arguments.vector(v, _arguments.GLfloat, 3))


def glColor4fv(v):
    glColor4f(*_arguments.vector(v, _arguments.GLfloat, 4))


def glColor3dv(v):
    glColor3f(*_arguments.vector(v, _arguments.GLdouble, 3))


def glColor4dv(v):
    glColor4f(*_arguments.vector(v, _arguments.GLdouble, 4))


def glColor3ubv(v):
    _unsigned_byte_color(*_arguments.vector(v, _arguments.GLubyte, 3))


def glColor4ubv(v):
    _unsigned_byte_color(*_arguments.vector(v, _arguments.GLubyte, 4))


_COLOR_VECTOR_BY_COUNT = {3: glColor3fv, 4: glColor4fv}


def glColor(*args):
    """PyOpenGL's convenience form: one array (glColor3fv/4fv by its size) or 3 or 4 numbers
    (glColor3d/4d); PyOpenGL has no glColor2d for two, and refuses more than four."""
    if len(args) == 1:
        values = _arguments.as_array(args[0], _arguments.GLfloat)
        return _COLOR_VECTOR_BY_COUNT[values.size](values)
    if len(args) == 2:
        raise AttributeError("module 'OpenGL.GL.VERSION.GL_1_1' has no attribute 'glColor2d'")
    if len(args) not in (3, 4):
        raise ValueError(f"Don't know how to handle arguments: {args}")
    return (glColor3d if len(args) == 3 else glColor4d)(*args)


# ---------------------------------------------------------------------------------------------
# vertex arrays

_POINTER_TYPES = {C.GL_VERTEX_ARRAY: ((2, 3, 4), (C.GL_SHORT, C.GL_INT, C.GL_FLOAT, C.GL_DOUBLE,
                                                  GL_HALF_FLOAT)),
                  C.GL_COLOR_ARRAY: ((3, 4), tuple(ARRAY_TYPES)),
                  C.GL_EDGE_FLAG_ARRAY: ((1,), (C.GL_UNSIGNED_BYTE,)),
                  C.GL_FOG_COORD_ARRAY: ((1,), (C.GL_FLOAT, C.GL_DOUBLE, GL_HALF_FLOAT)),
                  # measured: BYTE and UNSIGNED_BYTE are GL_INVALID_ENUM for texture coordinates
                  C.GL_TEXTURE_COORD_ARRAY: ((1, 2, 3, 4), (C.GL_SHORT, C.GL_INT, C.GL_FLOAT, C.GL_DOUBLE,
                                                            GL_HALF_FLOAT)),
                  C.GL_SECONDARY_COLOR_ARRAY: ((3, 4), tuple(ARRAY_TYPES)),
                  C.GL_INDEX_ARRAY: ((1,), (C.GL_UNSIGNED_BYTE, C.GL_SHORT, C.GL_INT, C.GL_FLOAT,
                                            C.GL_DOUBLE))}


def glEnableClientState(array):
    _client_state(array, True, glEnableClientState)


def glDisableClientState(array):
    _client_state(array, False, glDisableClientState)


def _client_state(array, on, func):
    ctx = _ctx()
    if _outside(ctx, func, (array,)):
        return
    if array not in CLIENT_ARRAYS:
        return _error(ctx, GL_INVALID_ENUM, func, (array,))
    ctx.state.set_enabled(array, on)


# The array type PyOpenGL converts a pointer's data to, by the GL type given (its
# GL_CONSTANT_TO_ARRAY_TYPE): a type not listed is a KeyError before GL is called. GL_FIXED is
# listed there but is no vertex array type of Mesa's compatibility profile (GL_INVALID_ENUM).
_POINTER_DATA_TYPES = {C.GL_BYTE: _arguments.GLbyte, C.GL_UNSIGNED_BYTE: _arguments.GLubyte,
                       C.GL_SHORT: _arguments.GLshort, C.GL_UNSIGNED_SHORT: _arguments.GLushort,
                       C.GL_INT: _arguments.GLint, C.GL_UNSIGNED_INT: _arguments.GLuint,
                       C.GL_FLOAT: _arguments.GLfloat, C.GL_DOUBLE: _arguments.GLdouble,
                       GL_HALF_FLOAT: _arguments.GLhalf, 0x140C: _arguments.GLint}
_POINTER_C_TYPES = (_arguments.GLint, _arguments.GLenum, _arguments.GLsizei)    # size, type, stride
MAX_VERTEX_ATTRIB_STRIDE = 2048     # Mesa's limit; a larger stride is GL_INVALID_VALUE


def _pointer_data(type_, pointer):
    """PyOpenGL's first step of a gl*Pointer call: the data as an array of the type named."""
    if type_ not in _POINTER_DATA_TYPES:
        raise KeyError(type_)
    return None if pointer is None else _arguments.as_array(pointer, _POINTER_DATA_TYPES[type_])


def _set_pointer(array, func, size, type_, stride, pointer):
    """Mesa's checks in its order: the stride (0..MAX_VERTEX_ATTRIB_STRIDE), the type, the size.
    A bad stride alone is recorded and the pointer still set (Mesa 22.3 does both)."""
    ctx = _ctx()
    args = (size, type_, stride, pointer)
    if _outside(ctx, func, args):
        return
    sizes, types = _POINTER_TYPES[array]
    bad_stride = not 0 <= stride <= MAX_VERTEX_ATTRIB_STRIDE
    if bad_stride:
        ctx.set_error(GL_INVALID_VALUE)
    if type_ not in types:
        return _error(ctx, GL_INVALID_ENUM, func, args)
    if size not in sizes:
        return _error(ctx, GL_INVALID_VALUE, func, args)
    target = ctx.state.pointers[ctx.state.array_key(array)]
    target.size, target.type, target.stride, target.data = size, type_, stride, pointer
    if bad_stride:
        _error(ctx, GL_INVALID_VALUE, func, args)      # raised after the change, as PyOpenGL


def glVertexPointer(size, type, stride, pointer):
    data = _pointer_data(type, pointer)
    size, type, stride = _arguments.convert_all((size, type, stride), _POINTER_C_TYPES)
    _set_pointer(C.GL_VERTEX_ARRAY, glVertexPointer, size, type, stride, data)


def glColorPointer(size, type, stride, pointer):
    data = _pointer_data(type, pointer)
    size, type, stride = _arguments.convert_all((size, type, stride), _POINTER_C_TYPES)
    _set_pointer(C.GL_COLOR_ARRAY, glColorPointer, size, type, stride, data)


def glTexCoordPointer(size, type, stride, pointer):
    """The texture coordinate array of the client-active unit (glClientActiveTexture)."""
    data = _pointer_data(type, pointer)
    size, type, stride = _arguments.convert_all((size, type, stride), _POINTER_C_TYPES)
    _set_pointer(C.GL_TEXTURE_COORD_ARRAY, glTexCoordPointer, size, type, stride, data)


def _untyped_pointer_data(type_, pointer):
    """glSecondaryColorPointer's and glFogCoordPointer's data: PyOpenGL hands the pointer on
    without looking the type up, so a type it does not know is GL's GL_INVALID_ENUM, no KeyError."""
    return _pointer_data(type_, pointer) if type_ in _POINTER_DATA_TYPES else pointer


def glSecondaryColorPointer(size, type, stride, pointer):
    data = _untyped_pointer_data(type, pointer)
    size, type, stride = _arguments.convert_all((size, type, stride), _POINTER_C_TYPES)
    _set_pointer(C.GL_SECONDARY_COLOR_ARRAY, glSecondaryColorPointer, size, type, stride, data)


_FIXED_SIZES = {C.GL_NORMAL_ARRAY: 3, C.GL_INDEX_ARRAY: 1}     # arrays whose call has no size


def _typed_pointer(name, func, array, type_, default_size):
    """PyOpenGL's gl*Pointer{f,d,i,...}(pointer): the type fixed, stride 0 and the size (where the
    call has one) the array's last dimension (default_size for None)."""
    ctype = _POINTER_DATA_TYPES[type_]

    def set_pointer(pointer):
        data = None if pointer is None else _arguments.as_array(pointer, ctype, cast_arrays=True)
        if array in _FIXED_SIZES:
            size = _FIXED_SIZES[array]
        elif pointer is None:
            size = default_size
        elif isinstance(pointer, (str, bytes)):    # ctypes refuses text (a number: IndexError below)
            raise _arguments.wrong_type(4)
        else:
            size = int(np.shape(pointer)[-1])
        _set_pointer(array, func, size, type_, 0, data)
    set_pointer.__name__ = name
    return set_pointer


for _name, _type in (("d", C.GL_DOUBLE), ("f", C.GL_FLOAT), ("i", C.GL_INT), ("s", C.GL_SHORT),
                     ("b", C.GL_INT)):      # PyOpenGL's glVertexPointerb passes GL_INT
    globals()["glVertexPointer" + _name] = _typed_pointer(
        "glVertexPointer" + _name, glVertexPointer, C.GL_VERTEX_ARRAY, _type, 3)
for _name, _type in (("d", C.GL_DOUBLE), ("f", C.GL_FLOAT), ("i", C.GL_INT), ("s", C.GL_SHORT),
                     ("b", C.GL_BYTE), ("ub", C.GL_UNSIGNED_BYTE), ("ui", C.GL_UNSIGNED_INT),
                     ("us", C.GL_UNSIGNED_SHORT)):
    globals()["glColorPointer" + _name] = _typed_pointer(
        "glColorPointer" + _name, glColorPointer, C.GL_COLOR_ARRAY, _type, 3)
for _name, _type in (("d", C.GL_DOUBLE), ("f", C.GL_FLOAT), ("i", C.GL_INT), ("s", C.GL_SHORT),
                     ("b", C.GL_BYTE)):      # PyOpenGL's glTexCoordPointerb passes GL_BYTE
    globals()["glTexCoordPointer" + _name] = _typed_pointer(
        "glTexCoordPointer" + _name, glTexCoordPointer, C.GL_TEXTURE_COORD_ARRAY, _type, 2)


# Beyond the draw modes (assemble.DRAW_MODES, which has the adjacency modes), GL_PATCHES: without
# a tessellation shader Mesa's compatibility profile makes it GL_INVALID_OPERATION.
_PATCHES = 0x000E
# The index types PyOpenGL can convert indices to; any other raises KeyError in PyOpenGL itself.
_PYOPENGL_INDEX_TYPES = {C.GL_BYTE, C.GL_UNSIGNED_BYTE, C.GL_SHORT, C.GL_UNSIGNED_SHORT, C.GL_INT,
                         C.GL_UNSIGNED_INT, C.GL_FLOAT, C.GL_DOUBLE,
                         0x140B, 0x140C}     # GL_HALF_FLOAT, GL_FIXED


def _draw_error(count, mode):
    """Mesa's checks of a vertex-array draw, in its order: the count, then the mode (a negative
    first is no error); None when the draw goes ahead."""
    if count < 0:
        return GL_INVALID_VALUE
    if mode in DRAW_MODES:
        return None
    return GL_INVALID_OPERATION if mode == _PATCHES else GL_INVALID_ENUM


def glDrawArrays(mode, first, count):
    ctx = _ctx()
    args = (mode, first, count)
    if _outside(ctx, glDrawArrays, args):
        return
    code = _draw_error(count, mode)
    if code is not None:
        return _error(ctx, code, glDrawArrays, args)
    if first < 0 and ctx.state.client_enabled & {C.GL_VERTEX_ARRAY, C.GL_COLOR_ARRAY, C.GL_NORMAL_ARRAY}:
        return     # Mesa would read before the array: nothing defined to draw
    ctx.draw_arrays(int(mode), slice(int(first), int(first) + int(count)))


def glDrawElements(mode, count, type, indices):
    if type not in _PYOPENGL_INDEX_TYPES:
        raise KeyError(type, "no array type for this GL type")
    ctx = _ctx()
    args = (mode, count, type, indices)
    if _outside(ctx, glDrawElements, args):
        return
    code = _draw_error(count, mode)
    if code is None and type not in INDEX_TYPES:
        code = GL_INVALID_ENUM
    if code is not None:
        return _error(ctx, code, glDrawElements, args)
    if _softrender.ERROR_ON_COPY:
        _arguments.refuse_copy(indices, _POINTER_DATA_TYPES[type], False)
    if isinstance(indices, (bytes, bytearray)):
        index_array = np.frombuffer(indices, dtype=INDEX_TYPES[type])
    else:
        index_array = np.asarray(indices).reshape(-1).astype(INDEX_TYPES[type])
    ctx.draw_arrays(int(mode), index_array[:count].astype(np.int64), indexed=True)


def glArrayElement(i):
    """Each enabled array sets its current attribute from element i; the vertex array, if
    enabled, then emits a vertex (so a colour array alone changes only the current colour)."""
    ctx = _ctx()
    state = ctx.state
    if C.GL_EDGE_FLAG_ARRAY in state.client_enabled:
        elements = state.pointers[C.GL_EDGE_FLAG_ARRAY].elements()
        if elements is not None and 0 <= i < len(elements):
            ctx.set_edge_flag(elements[i, 0] == 1)
    for array in (C.GL_COLOR_ARRAY, C.GL_NORMAL_ARRAY):
        if array in state.client_enabled:
            elements = state.pointers[array].elements()
            if elements is not None and 0 <= i < len(elements):
                values = tuple(float(v) for v in elements[i])
                if array == C.GL_COLOR_ARRAY:
                    _color_target.color = values + (1.0,) * (4 - len(values))
                else:
                    _normal_target.normal = values
    for unit in range(len(state.textures.units)):
        values = _array_element(state, (C.GL_TEXTURE_COORD_ARRAY, unit), i)
        if values is not None:
            ctx.set_texcoord(unit, values + (0.0, 0.0, 0.0, 1.0)[len(values):])
    values = _array_element(state, C.GL_SECONDARY_COLOR_ARRAY, i)
    if values is not None:
        ctx.set_secondary_color(values[:3] + (1.0,))
    if C.GL_VERTEX_ARRAY in state.client_enabled:
        elements = state.pointers[C.GL_VERTEX_ARRAY].elements()
        if elements is not None and 0 <= i < len(elements):
            x, y, z, w = tuple(float(v) for v in elements[i]) + (0.0, 1.0)[len(elements[i]) - 2:]
            ctx.vertex(x, y, z, w)


# glGetPointerv: pname -> the client array whose pointer it answers (None: the selection or
# feedback buffer, the array PyOpenGL keeps from glSelectBuffer / glFeedbackBuffer)
_POINTER_PNAMES = {C.GL_VERTEX_ARRAY_POINTER: C.GL_VERTEX_ARRAY, C.GL_NORMAL_ARRAY_POINTER: C.GL_NORMAL_ARRAY,
                   C.GL_COLOR_ARRAY_POINTER: C.GL_COLOR_ARRAY, C.GL_INDEX_ARRAY_POINTER: C.GL_INDEX_ARRAY,
                   C.GL_TEXTURE_COORD_ARRAY_POINTER: C.GL_TEXTURE_COORD_ARRAY,
                   C.GL_EDGE_FLAG_ARRAY_POINTER: C.GL_EDGE_FLAG_ARRAY,
                   C.GL_FOG_COORD_ARRAY_POINTER: C.GL_FOG_COORD_ARRAY,
                   C.GL_SECONDARY_COLOR_ARRAY_POINTER: C.GL_SECONDARY_COLOR_ARRAY,
                   C.GL_FEEDBACK_BUFFER_POINTER: None, C.GL_SELECTION_BUFFER_POINTER: None}


def glGetPointerv(pname):
    """As PyOpenGL answers: the array its gl*Pointer call stored (the texture coordinates' of the
    client-active unit), or a null ctypes.c_void_p where none was set."""
    import ctypes
    ctx = _ctx()
    if _outside(ctx, glGetPointerv, (pname,)):
        return ctypes.c_void_p()
    if pname not in _POINTER_PNAMES:
        _error(ctx, GL_INVALID_ENUM, glGetPointerv, (pname,))
        return ctypes.c_void_p()
    array = _POINTER_PNAMES[pname]
    if array is None:
        mode = C.GL_SELECT if pname == C.GL_SELECTION_BUFFER_POINTER else C.GL_FEEDBACK
        data = ctx.state.select.client_buffers.get(mode, (None, None))[0]
    else:
        data = ctx.state.pointers[ctx.state.array_key(array)].data
    return ctypes.c_void_p() if data is None else data


def _array_element(state, key, i):
    """Element i of the enabled array `key` as floats, or None (disabled, unset, past the end)."""
    if key not in state.client_enabled:
        return None
    elements = state.pointers[key].elements()
    if elements is None or not 0 <= i < len(elements):
        return None
    return tuple(float(v) for v in elements[i])


def glEdgeFlagPointer(stride, pointer):
    """GLboolean elements, one per vertex (PyOpenGL's signature: no size or type)."""
    data = _pointer_data(C.GL_UNSIGNED_BYTE, pointer)
    _set_pointer(C.GL_EDGE_FLAG_ARRAY, glEdgeFlagPointer, 1, C.GL_UNSIGNED_BYTE, stride, data)


# ---------------------------------------------------------------------------------------------
# user clip planes, edge flags and polygon state

MAX_CLIP_PLANES = 8     # Mesa's GL_MAX_CLIP_PLANES


def glClipPlane(plane, equation):
    """The plane a*x + b*y + c*z + d*w >= 0, stored in eye space: Mesa converts the doubles to
    float and multiplies the row vector by its inverse of the modelview current at the call."""
    values = _arguments.fixed_array(equation, _arguments.GLdouble, 4)   # PyOpenGL's array first,
    plane = _arguments.convert(plane, _arguments.GLenum, 1)           # then ctypes' scalar
    ctx = _ctx()
    if _outside(ctx, glClipPlane, (plane, equation)):
        return
    index = plane - C.GL_CLIP_PLANE0
    if not 0 <= index < MAX_CLIP_PLANES:
        return _error(ctx, GL_INVALID_ENUM, glClipPlane, (plane, equation))
    ctx.state.clip_planes[index] = _base.eye_plane(ctx.state, values)
    ctx.state.touch()


def glGetClipPlane(plane):
    """The eye-space plane as float64 (4,), PyOpenGL's shape (zeros after an error)."""
    ctx = _ctx()
    result = np.zeros(4, dtype=np.float64)
    if ctx.begin_mode is not None:
        _error(ctx, GL_INVALID_OPERATION, glGetClipPlane, (plane,))
        return result
    index = plane - C.GL_CLIP_PLANE0
    if not 0 <= index < MAX_CLIP_PLANES:
        _error(ctx, GL_INVALID_ENUM, glGetClipPlane, (plane,))
        return result
    result[:] = ctx.state.clip_planes[index]
    return result


def glEdgeFlag(flag):
    """A vertex attribute (allowed between glBegin and glEnd). Mesa keeps the GLboolean as a
    float and takes only 1 as set: glEdgeFlag(2) hides the edge and reads back as GL_FALSE."""
    _ctx().set_edge_flag(flag == 1)


def glEdgeFlagv(flag):
    glEdgeFlag(int(_arguments.fixed_array(flag, _arguments.GLboolean, 1)[0]))


def glFogCoordf(coord):
    """A vertex attribute (allowed between glBegin and glEnd): the fog coordinate that fog uses
    while GL_FOG_COORD_SRC is GL_FOG_COORD."""
    _ctx().set_fog_coord(_as_float(coord))


glFogCoordd = glFogCoordf


def glFogCoordfv(coord):
    glFogCoordf(float(_arguments.fixed_array(coord, _arguments.GLfloat, 1)[0]))


def glFogCoorddv(coord):
    glFogCoordf(float(_arguments.fixed_array(coord, _arguments.GLdouble, 1)[0]))


def glFogCoordPointer(type, stride, pointer):
    data = _untyped_pointer_data(type, pointer)
    type, stride = _arguments.convert_all((type, stride), _POINTER_C_TYPES[1:])
    _set_pointer(C.GL_FOG_COORD_ARRAY, glFogCoordPointer, 1, type, stride, data)


# ---------------------------------------------------------------------------------------------
# read-back

def _pyopengl_int(value):
    """PyOpenGL's asInt for glReadPixels' rectangle: floats round (half to even), ints stay."""
    return int(round(value, 0)) if isinstance(value, float) else value


def glReadPixels(x, y, width, height, format, type, pixels=None):
    """The rectangle as PyOpenGL returns it: bytes for GL_UNSIGNED_BYTE, else an array of shape
    (width, height[, components]) holding GL's rows bottom-up (pixel_pack.py has the conversions)."""
    x, y, width, height = (_pyopengl_int(v) for v in (x, y, width, height))
    dtype = pixel_pack.result_dtype(type)                 # KeyError, as PyOpenGL
    ctx = _ctx()
    args = (x, y, width, height, format, type)
    inside = ctx.begin_mode is not None
    if not inside:
        # PyOpenGL sets these pack parameters (glPixelStorei) before every read
        ctx.state.pack.swap_bytes = ctx.state.pack.lsb_first = 0
        ctx.state.pack.skip_images = ctx.state.pack.image_height = 0
        ctx.state.pack.alignment = 1
    shape = pixel_pack.result_shape(format, type, width, height)      # ValueError, as PyOpenGL
    if dtype is None:
        raise KeyError("GL_FIXED")
    # PyOpenGL's array, and for bytes its copy: one this process cannot hold is GL_OUT_OF_MEMORY
    # (allocated lazily, it would be filled and copied into an out-of-memory kill)
    if np.prod(shape, dtype=np.float64) * np.dtype(dtype).itemsize * (1 + (type == C.GL_UNSIGNED_BYTE)) > \
            _base.available_memory():
        return _error(ctx, GL_OUT_OF_MEMORY, glReadPixels, args)
    values = np.zeros(shape, dtype=dtype)
    if not _outside(ctx, glReadPixels, args):
        pixel_path.flush_bitmaps(ctx)
        code = pixel_pack.read_error(format, type, ctx.framebuffer)
        if code is None and format not in _NOT_COLOUR and reads_no_colour(ctx.state):
            code = GL_INVALID_OPERATION            # glReadBuffer(GL_NONE): no colour to read
        if code is not None:
            _error(ctx, code, glReadPixels, args)
        else:
            values = _read_inside(ctx, values, int(x), int(y), width, height, format, type)
    return values.tobytes() if type == C.GL_UNSIGNED_BYTE else values


def _read_inside(ctx, values, x, y, width, height, format, type):
    """The read into PyOpenGL's zeroed array `values`: Mesa clips the rectangle to the framebuffer
    and leaves the rest unwritten, so only the part inside is packed (a huge rectangle costs no
    more than the framebuffer)."""
    fb, transfer = ctx.framebuffer, ctx.state.pixel_transfer
    x0, y0, x1, y1 = fb.clip(x, y, width, height)
    if (x0, y0, x1, y1) == (x, y, x + width, y + height) or type == C.GL_BITMAP:
        return pixel_pack.pack(fb, x, y, width, height, format, type, transfer).reshape(values.shape)
    if x0 < x1 and y0 < y1:
        part = pixel_pack.pack(fb, x0, y0, x1 - x0, y1 - y0, format, type, transfer)
        rows = values.reshape(height, width, -1)        # GL's rows, bottom-up
        rows[y0 - y:y1 - y, x0 - x:x1 - x] = part.reshape(y1 - y0, x1 - x0, -1)
    return values


# glPixelTransfer: pname -> (field of state.pixel_transfer, stored as Mesa stores it)
_PIXEL_TRANSFER = {
    C.GL_MAP_COLOR: ("map_color", lambda v: int(v != 0.0)),
    C.GL_MAP_STENCIL: ("map_stencil", lambda v: int(v != 0.0)),
    C.GL_INDEX_SHIFT: ("index_shift", lambda v: int(queries.c_int(v))),
    C.GL_INDEX_OFFSET: ("index_offset", lambda v: int(queries.c_int(v))),
    **{pname: (name, float) for pname, name in (
        (C.GL_RED_SCALE, "red_scale"), (C.GL_RED_BIAS, "red_bias"),
        (C.GL_GREEN_SCALE, "green_scale"), (C.GL_GREEN_BIAS, "green_bias"),
        (C.GL_BLUE_SCALE, "blue_scale"), (C.GL_BLUE_BIAS, "blue_bias"),
        (C.GL_ALPHA_SCALE, "alpha_scale"), (C.GL_ALPHA_BIAS, "alpha_bias"),
        (C.GL_DEPTH_SCALE, "depth_scale"), (C.GL_DEPTH_BIAS, "depth_bias"))},
}


def glPixelTransferf(pname, param):
    """Pixel transfer state, which glReadPixels applies as Mesa does (pixel_pack.py): colour
    scales and biases, depth scale and bias, index shift and offset, and the maps (OpenGL's
    initial ones: glPixelMap is not implemented)."""
    ctx = _ctx()
    if _outside(ctx, glPixelTransferf, (pname, param)):
        return
    if pname not in _PIXEL_TRANSFER:
        return _error(ctx, GL_INVALID_ENUM, glPixelTransferf, (pname, param))
    name, convert = _PIXEL_TRANSFER[pname]
    setattr(ctx.state.pixel_transfer, name, convert(_as_float(param)))
    ctx.state.touch()


def glPixelTransferi(pname, param):
    glPixelTransferf(pname, param)       # Mesa converts the GLint to a GLfloat


# glPixelMap: the tables of state.pixel_transfer.maps, stored and read back as Mesa's pixel.c
_PIXEL_MAPS = range(C.GL_PIXEL_MAP_I_TO_I, C.GL_PIXEL_MAP_A_TO_A + 1)
_INDEX_MAPS = (C.GL_PIXEL_MAP_I_TO_I, C.GL_PIXEL_MAP_S_TO_S)      # hold indices, not colours
_MAX_PIXEL_MAP = 256


def _pixel_map(func, map_, mapsize, values, ctype, to_float):
    """Store `mapsize` entries of `values` (PyOpenGL's array of `ctype`) in map `map_`:
    GL_INVALID_VALUE for a size outside [1, 256] or, for S_TO_S and I_TO_*, not a power of two,
    then GL_INVALID_ENUM for an unknown map; colour maps keep to_float(value) clamped to
    [0, 1], I_TO_I the float value, S_TO_S it rounded (half away from zero)."""
    args = (map_, mapsize, values)
    array = _arguments.as_array(values, ctype)
    ctx = _ctx()
    if _outside(ctx, func, args):
        return
    mapsize = int(mapsize)
    if not 1 <= mapsize <= _MAX_PIXEL_MAP or (
            C.GL_PIXEL_MAP_S_TO_S <= map_ <= C.GL_PIXEL_MAP_I_TO_A and mapsize & (mapsize - 1)):
        return _error(ctx, GL_INVALID_VALUE, func, args)
    if map_ not in _PIXEL_MAPS:
        return _error(ctx, GL_INVALID_ENUM, func, args)
    if array.size < mapsize:    # C would read past the end of the array
        raise ValueError(f"{func.__name__}: {mapsize} entries asked for, the array holds {array.size}")
    raw = array[:mapsize]
    if map_ in _INDEX_MAPS:
        table = raw.astype(np.float32)
        if map_ == C.GL_PIXEL_MAP_S_TO_S:
            table = (np.sign(table) * np.floor(np.abs(table) + np.float32(0.5))).astype(np.float32)
    else:
        table = np.clip(to_float(raw), np.float32(0.0), np.float32(1.0)).astype(np.float32)
    transfer = ctx.state.pixel_transfer
    transfer.maps[map_] = table
    transfer.map_sizes[map_ + (C.GL_PIXEL_MAP_I_TO_I_SIZE - C.GL_PIXEL_MAP_I_TO_I)] = mapsize
    ctx.state.touch()


def glPixelMapfv(map, mapsize, values):
    _pixel_map(glPixelMapfv, map, mapsize, values, _arguments.GLfloat, lambda v: v.astype(np.float32))


def glPixelMapuiv(map, mapsize, values):
    # Mesa's UINT_TO_FLOAT: the product in double, then float
    _pixel_map(glPixelMapuiv, map, mapsize, values, _arguments.GLuint,
               lambda v: (v.astype(np.float64) * (1.0 / 4294967295.0)).astype(np.float32))


def glPixelMapusv(map, mapsize, values):
    _pixel_map(glPixelMapusv, map, mapsize, values, _arguments.GLushort,
               lambda v: v.astype(np.float32) * np.float32(1.0 / 65535.0))


def _get_pixel_map(func, map_, dtype, convert):
    """glGetPixelMap*v(map): the map's entries as PyOpenGL returns them (an array of the map's
    size, a numpy scalar for one entry; KeyError for a map PyOpenGL has no size for)."""
    if map_ not in _PIXEL_MAPS:
        raise KeyError(f"Unknown specifier {int(map_)}")
    ctx = _ctx()
    transfer = ctx.state.pixel_transfer
    table = transfer.maps[map_]
    values = np.zeros(table.size, dtype=dtype)
    if not _outside(ctx, func, (map_,)):
        values = convert(table, map_).astype(dtype)
    return values[0] if values.size == 1 else values


def _map_as_uint(table, map_):
    """Mesa's glGetPixelMapuiv: S_TO_S's float bits as they are (a memcpy), the others
    (GLuint)(value * (2^32 - 1)) in double, wrapping as the x86 conversion does (through a
    64-bit integer: out of its range, 0)."""
    if map_ == C.GL_PIXEL_MAP_S_TO_S:
        return table.astype(np.float32).view(np.uint32)
    product = np.trunc(table.astype(np.float64) * 4294967295.0)
    in_range = np.abs(product) < 2.0 ** 63
    return (np.where(in_range, product, 0.0).astype(np.int64) % (1 << 32)).astype(np.uint32)


def _map_as_ushort(table, map_):
    """Mesa's glGetPixelMapusv: index maps clamped to [0, 65535] and truncated, colour maps
    rounded value * 65535."""
    if map_ in _INDEX_MAPS:
        return np.trunc(np.clip(table, 0.0, 65535.0))
    return np.floor(table * np.float32(65535.0) + np.float32(0.5))


def glGetPixelMapfv(map, values=None):
    return _get_pixel_map(glGetPixelMapfv, map, np.float32, lambda table, _: table)


def glGetPixelMapuiv(map, values=None):
    return _get_pixel_map(glGetPixelMapuiv, map, np.uint32, _map_as_uint)


def glGetPixelMapusv(map, values=None):
    return _get_pixel_map(glGetPixelMapusv, map, np.uint16, _map_as_ushort)


# ---------------------------------------------------------------------------------------------
# state queries (the table and Mesa's conversions between the four forms: state/queries.py)

def _get(pname, func, form):
    """glGet*v: the state of `pname` converted to `form`, in PyOpenGL's shape. After an error
    the result is PyOpenGL's zero-filled array, which GL leaves untouched."""
    size = queries.shape(pname)          # KeyError for a pname PyOpenGL does not know, as PyOpenGL
    ctx = _ctx()
    values = None
    if _outside(ctx, func, (pname,)):
        pass
    elif pname not in queries.TABLE:
        _error(ctx, GL_INVALID_ENUM, func, (pname,))
    elif _texture.query_error(ctx.state, pname):
        _error(ctx, _texture.query_error(ctx.state, pname), func, (pname,))
    else:
        try:
            stored, kind = queries.values(ctx.state, pname)
        except (TypeError, ValueError):   # a current attribute set to something not a number
            raise _context.BatchValueError(queries.TABLE[pname][0](ctx.state)) from None
        values = queries.convert(stored, kind, form)
    if values is None:
        values = np.zeros(max(1, int(np.prod(size))), dtype=queries.DTYPES[form])
    return queries.result(values, pname)


def glGetBooleanv(pname):
    return _get(pname, glGetBooleanv, "b")


def glGetIntegerv(pname):
    return _get(pname, glGetIntegerv, "i")


def glGetFloatv(pname):
    return _get(pname, glGetFloatv, "f")


def glGetDoublev(pname):
    return _get(pname, glGetDoublev, "d")


glGetFloat, glGetDouble, glGetInteger, glGetBoolean = glGetFloatv, glGetDoublev, glGetIntegerv, glGetBooleanv


# ---------------------------------------------------------------------------------------------
# normals, lights, materials, the light model, colour material
# (state: state/lighting.py; the per-vertex lighting stage: pipeline/lighting.py)

from .state import lighting as _lighting  # noqa: E402

_F32 = np.float32


def glNormal3f(nx, ny, nz):
    # `* 1.0` is the argument check (text, None, lists, huge ints), cheaper than glColor3f's on
    # this hotter call; a numpy array passes it and is reported by the vertex or draw that uses
    # it (context.BatchValueError), where PyOpenGL raises ArgumentError here. The exact checks
    # cost 10-17% of a glNormal3f+glVertex3f pair: glColor3f's float(v * 1.0), math.ldexp(v, 0)
    # or a struct pack and unpack.
    try:
        _normal_target.normal = (nx * 1.0, ny * 1.0, nz * 1.0)
    except (TypeError, OverflowError):
        raise _arguments.first_wrong((nx, ny, nz)) from None


def glNormal3fv(v):
    _normal_target.normal = _arguments.vector(v, _arguments.GLfloat, 3)


def glNormal3dv(v):
    _normal_target.normal = _arguments.vector(v, _arguments.GLdouble, 3)


glNormal3d = glNormal3f
glNormal = glNormal3f   # PyOpenGL's glNormal is glNormal3d


def glNormal3b(nx, ny, nz):
    _normal_target.normal = (_byte_to_float(nx), _byte_to_float(ny), _byte_to_float(nz))


def glNormal3s(nx, ny, nz):
    _normal_target.normal = (_short_to_float(nx), _short_to_float(ny), _short_to_float(nz))


def glNormal3i(nx, ny, nz):
    _normal_target.normal = (_int_to_float(nx), _int_to_float(ny), _int_to_float(nz))


def glNormal3bv(v):
    glNormal3b(*_arguments.vector(v, _arguments.GLbyte, 3))


def glNormal3sv(v):
    glNormal3s(*_arguments.vector(v, _arguments.GLshort, 3))


def glNormal3iv(v):
    glNormal3i(*_arguments.vector(v, _arguments.GLint, 3))


_POINTER_TYPES[C.GL_NORMAL_ARRAY] = ((3,), (C.GL_BYTE, C.GL_SHORT, C.GL_INT, C.GL_FLOAT, C.GL_DOUBLE,
                                            GL_HALF_FLOAT))


def glNormalPointer(type, stride, pointer):
    data = _pointer_data(type, pointer)
    type, stride = _arguments.convert_all((type, stride), _POINTER_C_TYPES[1:])
    _set_pointer(C.GL_NORMAL_ARRAY, glNormalPointer, 3, type, stride, data)


for _name, _type in (("d", C.GL_DOUBLE), ("f", C.GL_FLOAT), ("i", C.GL_INT), ("b", C.GL_BYTE),
                     ("s", C.GL_SHORT)):
    globals()["glNormalPointer" + _name] = _typed_pointer(
        "glNormalPointer" + _name, glNormalPointer, C.GL_NORMAL_ARRAY, _type, None)


def _params(values, n=4, ints=False) -> np.ndarray:
    """A parameter as PyOpenGL passes it (a number, a sequence, an array), flat, padded to n."""
    flat = _arguments.as_array(values, _arguments.GLint if ints else _arguments.GLfloat)
    flat = flat.astype(np.float64)
    if flat.size < n:
        flat = np.concatenate([flat, np.zeros(n - flat.size)])
    return flat


def _int_colors(values) -> np.ndarray:
    return np.array([_int_to_float(v) for v in values], dtype=_F32)


def _transform_point(m, p) -> np.ndarray:
    """m @ p in float32, summed left to right (TRANSFORM_POINT)."""
    m, p = np.asarray(m, dtype=_F32), np.asarray(p, dtype=_F32)
    out = np.empty(4, dtype=_F32)
    for r in range(4):
        out[r] = m[r, 0] * p[0] + m[r, 1] * p[1] + m[r, 2] * p[2] + m[r, 3] * p[3]
    return out


def _transform_direction(m, d) -> np.ndarray:
    """The upper 3x3 of m times d in float32 (TRANSFORM_DIRECTION)."""
    m, d = np.asarray(m, dtype=_F32), np.asarray(d, dtype=_F32)
    out = np.empty(3, dtype=_F32)
    for r in range(3):
        out[r] = m[r, 0] * d[0] + m[r, 1] * d[1] + m[r, 2] * d[2]
    return out


_LIGHT_COLORS = (C.GL_AMBIENT, C.GL_DIFFUSE, C.GL_SPECULAR)
_ATTENUATIONS = (C.GL_CONSTANT_ATTENUATION, C.GL_LINEAR_ATTENUATION, C.GL_QUADRATIC_ATTENUATION)
# How many values PyOpenGL's glGetLight*/glGetMaterial* return per pname (a pname it does not
# know raises KeyError before GL is called).
_GET_SIZES = {C.GL_AMBIENT: 4, C.GL_DIFFUSE: 4, C.GL_SPECULAR: 4, C.GL_POSITION: 4,
              C.GL_SPOT_DIRECTION: 3, C.GL_SPOT_EXPONENT: 1, C.GL_SPOT_CUTOFF: 1,
              C.GL_CONSTANT_ATTENUATION: 1, C.GL_LINEAR_ATTENUATION: 1,
              C.GL_QUADRATIC_ATTENUATION: 1, C.GL_EMISSION: 4, C.GL_SHININESS: 1,
              C.GL_COLOR_INDEXES: 3, C.GL_AMBIENT_AND_DIFFUSE: 4}


def _set_light(func, light, pname, params, ints):
    raw = _params(params, 4, ints)      # PyOpenGL converts the array before GL runs
    ctx = _ctx()
    args = (light, pname, params)
    if _outside(ctx, func, args):
        return
    index = int(light) - C.GL_LIGHT0
    if not 0 <= index < _lighting.N_LIGHTS:
        return _error(ctx, GL_INVALID_ENUM, func, args)
    values = _int_colors(raw) if ints and pname in _LIGHT_COLORS else raw.astype(_F32)
    target = ctx.state.light.lights[index]
    first = values[0]
    if pname == C.GL_AMBIENT:
        target.ambient = values[:4].copy()
    elif pname == C.GL_DIFFUSE:
        target.diffuse = values[:4].copy()
    elif pname == C.GL_SPECULAR:
        target.specular = values[:4].copy()
    elif pname == C.GL_POSITION:
        # Stored in eye coordinates: transformed by the modelview matrix current now.
        target.position = _transform_point(ctx.state.stacks[C.GL_MODELVIEW].top, values[:4])
    elif pname == C.GL_SPOT_DIRECTION:
        target.spot_direction = _transform_direction(ctx.state.stacks[C.GL_MODELVIEW].top, values[:3])
    elif pname == C.GL_SPOT_EXPONENT:
        if first < 0.0 or first > _lighting.MAX_SPOT_EXPONENT:
            return _error(ctx, GL_INVALID_VALUE, func, args)
        target.spot_exponent = first
    elif pname == C.GL_SPOT_CUTOFF:
        if (first < 0.0 or first > 90.0) and first != 180.0:
            return _error(ctx, GL_INVALID_VALUE, func, args)
        target.spot_cutoff = first
        # cosf of the angle in radians (computed in double, passed as float), never below 0
        target.cos_cutoff = max(transform.cosf(float(first) * math.pi / 180.0), _F32(0.0))
    elif pname in _ATTENUATIONS:
        if first < 0.0:
            return _error(ctx, GL_INVALID_VALUE, func, args)
        target.attenuation[_ATTENUATIONS.index(pname)] = first
    else:
        return _error(ctx, GL_INVALID_ENUM, func, args)


def glLightfv(light, pname, params):
    _set_light(glLightfv, light, pname, params, False)


def glLightf(light, pname, param):
    _set_light(glLightf, light, pname, param, False)


def glLightiv(light, pname, params):
    _set_light(glLightiv, light, pname, params, True)


def glLighti(light, pname, param):
    _set_light(glLighti, light, pname, param, True)


def _get_size(pname):
    if pname not in _GET_SIZES:
        raise KeyError(f"Unknown specifier {pname}")
    return _GET_SIZES[pname]


def _get_result(values, size, dtype):
    values = np.asarray(values, dtype=dtype).reshape(-1)[:size]
    return values.reshape(())[()] if size == 1 else values


def _light_values(func, light, pname):
    """A light parameter as float32 values, or None (zeros returned) after an error."""
    size = _get_size(pname)
    ctx = _ctx()
    if _outside(ctx, func, (light, pname)):
        return None, size
    index = int(light) - C.GL_LIGHT0
    if not 0 <= index < _lighting.N_LIGHTS:
        _error(ctx, GL_INVALID_ENUM, func, (light, pname))
        return None, size
    source = ctx.state.light.lights[index]
    getters = {C.GL_AMBIENT: lambda: source.ambient, C.GL_DIFFUSE: lambda: source.diffuse,
               C.GL_SPECULAR: lambda: source.specular, C.GL_POSITION: lambda: source.position,
               C.GL_SPOT_DIRECTION: lambda: source.spot_direction,
               C.GL_SPOT_EXPONENT: lambda: [source.spot_exponent],
               C.GL_SPOT_CUTOFF: lambda: [source.spot_cutoff],
               **{p: (lambda k=k: [source.attenuation[k]]) for k, p in enumerate(_ATTENUATIONS)}}
    if pname not in getters:
        _error(ctx, GL_INVALID_ENUM, func, (light, pname))
        return None, size
    return np.asarray(getters[pname](), dtype=_F32), size


def glGetLightfv(light, pname):
    values, size = _light_values(glGetLightfv, light, pname)
    return _get_result(np.zeros(size) if values is None else values, size, np.float32)


def glGetLightiv(light, pname):
    values, size = _light_values(glGetLightiv, light, pname)
    if values is None:
        ints = np.zeros(size)
    elif pname in _LIGHT_COLORS:
        ints = queries.float_to_int(values)
    else:
        ints = queries.c_int(values)
    return _get_result(ints, size, np.int32)


def _set_light_model(func, pname, params, ints):
    raw = _params(params, 4, ints)      # PyOpenGL converts the array before GL runs
    ctx = _ctx()
    args = (pname, params)
    if _outside(ctx, func, args):
        return
    model = ctx.state.light
    if pname == C.GL_LIGHT_MODEL_AMBIENT:
        model.model_ambient = _int_colors(raw[:4]) if ints else raw[:4].astype(_F32)
    elif pname == C.GL_LIGHT_MODEL_LOCAL_VIEWER:
        model.local_viewer = int(_F32(raw[0]) != 0.0)
    elif pname == C.GL_LIGHT_MODEL_TWO_SIDE:
        model.two_side = int(_F32(raw[0]) != 0.0)
    elif pname == C.GL_LIGHT_MODEL_COLOR_CONTROL:
        value = _F32(raw[0])
        if value == _F32(C.GL_SINGLE_COLOR):
            model.color_control = C.GL_SINGLE_COLOR
        elif value == _F32(C.GL_SEPARATE_SPECULAR_COLOR):
            model.color_control = C.GL_SEPARATE_SPECULAR_COLOR
        else:
            return _error(ctx, GL_INVALID_ENUM, func, args)
        ctx.state.touch()       # with textures on it decides the varyings' layout (colour sum)
    else:
        return _error(ctx, GL_INVALID_ENUM, func, args)


def glLightModelfv(pname, params):
    _set_light_model(glLightModelfv, pname, params, False)


def glLightModelf(pname, param):
    _set_light_model(glLightModelf, pname, param, False)


def glLightModeliv(pname, params):
    _set_light_model(glLightModeliv, pname, params, True)


def glLightModeli(pname, param):
    _set_light_model(glLightModeli, pname, param, True)



def _set_material(func, face, pname, params, ints):
    """glMaterial: allowed between glBegin and glEnd, where it is a per-vertex attribute."""
    raw = _params(params, 4, ints)      # PyOpenGL converts the array before GL runs
    ctx = _ctx()
    args = (face, pname, params)
    inside = ctx.begin_mode is not None
    if not inside:
        ctx.flush()
    if face not in _lighting.FACES:
        return _error(ctx, GL_INVALID_ENUM, func, args)
    if pname not in _lighting.MATERIAL_ROWS and pname != C.GL_COLOR_INDEXES:
        return _error(ctx, GL_INVALID_ENUM, func, args)
    if pname in (C.GL_SHININESS, C.GL_COLOR_INDEXES) or not ints:
        values = raw.astype(_F32)
    else:
        values = _int_colors(raw[:4])
    light = ctx.state.light
    if pname == C.GL_SHININESS:
        if values[0] < 0.0 or values[0] > _lighting.MAX_SHININESS:
            return _error(ctx, GL_INVALID_VALUE, func, args)
        values = values[:1]
    elif pname == C.GL_COLOR_INDEXES:
        for f in _lighting.FACES[face]:
            light.indexes[f] = values[:3]
        return
    else:
        values = values[:4]
    light.set_material(face, pname, values.copy(), ctx.batch_count() if inside else None)


def glMaterialfv(face, pname, params):
    _set_material(glMaterialfv, face, pname, params, False)


def glMaterialf(face, pname, param):
    _set_material(glMaterialf, face, pname, param, False)


def glMaterialiv(face, pname, params):
    _set_material(glMaterialiv, face, pname, params, True)


def glMateriali(face, pname, param):
    # Mesa passes the integer on as a float (glMaterialf), for colours too: no INT_TO_FLOAT
    _set_material(glMateriali, face, pname, float(param), False)


def glMaterial(face, pname, *args):
    """PyOpenGL's convenience form: one argument -> glMaterialfv, else glMaterialf."""
    if len(args) == 1:
        return glMaterialfv(face, pname, args[0])
    return glMaterialf(face, pname, *args)


def _material_values(func, face, pname):
    size = _get_size(pname)
    ctx = _ctx()
    if _outside(ctx, func, (face, pname)):
        return None, size
    if face not in (C.GL_FRONT, C.GL_BACK):
        _error(ctx, GL_INVALID_ENUM, func, (face, pname))
        return None, size
    f = 0 if face == C.GL_FRONT else 1
    light = ctx.state.light
    light.flush_current(ctx.state.color)
    if pname == C.GL_COLOR_INDEXES:
        return light.indexes[f].copy(), size
    rows = {C.GL_AMBIENT: _lighting.AMBIENT, C.GL_DIFFUSE: _lighting.DIFFUSE,
            C.GL_SPECULAR: _lighting.SPECULAR, C.GL_EMISSION: _lighting.EMISSION,
            C.GL_SHININESS: _lighting.SHININESS}
    if pname not in rows:
        _error(ctx, GL_INVALID_ENUM, func, (face, pname))
        return None, size
    return light.material[f, rows[pname], :size].copy(), size


def glGetMaterialfv(face, pname):
    values, size = _material_values(glGetMaterialfv, face, pname)
    return _get_result(np.zeros(size) if values is None else values, size, np.float32)


def glGetMaterialiv(face, pname):
    values, size = _material_values(glGetMaterialiv, face, pname)
    if values is None:
        ints = np.zeros(size)
    elif pname in (C.GL_SHININESS, C.GL_COLOR_INDEXES):
        ints = queries.lround_int(values)
    else:
        ints = queries.float_to_int(values)
    return _get_result(ints, size, np.int32)


def glColorMaterial(face, mode):
    ctx = _ctx()
    if _outside(ctx, glColorMaterial, (face, mode)):
        return
    if mode not in _lighting.COLOR_MATERIAL_MODES or face not in _lighting.FACES:
        return _error(ctx, GL_INVALID_ENUM, glColorMaterial, (face, mode))
    ctx.state.light.set_color_material(face, mode, ctx.state.color)




# ---------------------------------------------------------------------------------------------
# C signatures: the scalar parameters of these calls convert as ctypes converts them for PyOpenGL
# (softrender/arguments.py); None marks a parameter PyOpenGL converts itself (an array). The hot
# per-vertex calls (glVertex*f/d, glColor*f/d, glNormal3f/d) check their arguments inline instead.

_A = _arguments
_arguments.apply_signatures(globals(), {
    "glEnd": (),
    "glColor3ub": (_A.GLubyte,) * 3, "glColor4ub": (_A.GLubyte,) * 4,
    "glNormal3b": (_A.GLbyte,) * 3, "glNormal3s": (_A.GLshort,) * 3, "glNormal3i": (_A.GLint,) * 3,
    "glTranslatef": (_A.GLfloat,) * 3, "glTranslated": (_A.GLdouble,) * 3,
    "glScalef": (_A.GLfloat,) * 3, "glScaled": (_A.GLdouble,) * 3,
    "glRotatef": (_A.GLfloat,) * 4, "glRotated": (_A.GLdouble,) * 4,
    "glLightf": (_A.GLenum, _A.GLenum, _A.GLfloat), "glLighti": (_A.GLenum, _A.GLenum, _A.GLint),
    "glLightfv": (_A.GLenum, _A.GLenum, None), "glLightiv": (_A.GLenum, _A.GLenum, None),
    "glLightModelf": (_A.GLenum, _A.GLfloat), "glLightModeli": (_A.GLenum, _A.GLint),
    "glLightModelfv": (_A.GLenum, None), "glLightModeliv": (_A.GLenum, None),
    "glMaterialf": (_A.GLenum, _A.GLenum, _A.GLfloat), "glMateriali": (_A.GLenum, _A.GLenum, _A.GLint),
    "glMaterialfv": (_A.GLenum, _A.GLenum, None), "glMaterialiv": (_A.GLenum, _A.GLenum, None),
    "glColorMaterial": (_A.GLenum, _A.GLenum),
    # state, matrices and drawing
    "glEnable": (_A.GLenum,), "glDisable": (_A.GLenum,), "glIsEnabled": (_A.GLenum,),
    "glEnableClientState": (_A.GLenum,), "glDisableClientState": (_A.GLenum,),
    "glDepthFunc": (_A.GLenum,), "glDepthMask": (_A.GLboolean,), "glShadeModel": (_A.GLenum,),
    "glMatrixMode": (_A.GLenum,), "glClear": (_A.GLbitfield,),
    "glClearColor": (_A.GLfloat,) * 4, "glClearDepth": (_A.GLdouble,),
    "glClearAccum": (_A.GLfloat,) * 4, "glAccum": (_A.GLenum, _A.GLfloat),
    "glPixelTransferf": (_A.GLenum, _A.GLfloat), "glPixelTransferi": (_A.GLenum, _A.GLint),
    "glPixelMapfv": (_A.GLenum, _A.GLsizei, None), "glPixelMapuiv": (_A.GLenum, _A.GLsizei, None),
    "glPixelMapusv": (_A.GLenum, _A.GLsizei, None),
    "glDepthRange": (_A.GLdouble,) * 2, "glPointSize": (_A.GLfloat,), "glLineWidth": (_A.GLfloat,),
    "glLineStipple": (_A.GLint, _A.GLushort),
    "glPointParameterf": (_A.GLenum, _A.GLfloat), "glPointParameteri": (_A.GLenum, _A.GLint),
    "glPointParameterfv": (_A.GLenum, None), "glPointParameteriv": (_A.GLenum, None),
    "glViewport": (_A.GLint, _A.GLint, _A.GLsizei, _A.GLsizei),
    "glOrtho": (_A.GLdouble,) * 6, "glFrustum": (_A.GLdouble,) * 6,
    "glDrawArrays": (_A.GLenum, _A.GLint, _A.GLsizei), "glArrayElement": (_A.GLint,),
    "glPushMatrix": (), "glPopMatrix": (), "glLoadIdentity": (), "glFinish": (), "glFlush": (),
    "glGetError": (),
    "glClipPlane": (None, None), "glGetClipPlane": (_A.GLenum,),
    "glEdgeFlag": (_A.GLboolean,), "glEdgeFlagPointer": (_A.GLsizei, None),
    "glGetPointerv": (_A.GLenum,),
    "glFogCoordf": (_A.GLfloat,), "glFogCoordd": (_A.GLdouble,),
})
glLight = glLightfv      # as PyOpenGL (bound after glLightfv took its signature)
glClearDepthf, glDepthRangef = glClearDepth, glDepthRange


# Rasterization and per-fragment state, pixel storage, glRect and the attribute stacks
from .gl_state_calls import *  # noqa: F401,F403,E402
# Texture coordinates and the secondary colour
from .gl_texcoord_calls import *  # noqa: F401,F403,E402
# Texture objects, images, parameters, environments, texgen and units
from .gl_texture_calls import *  # noqa: F401,F403,E402
# The pixel path: raster position, bitmaps, pixel rectangles, zoom
from .gl_pixel_calls import *  # noqa: F401,F403,E402
# Render modes: selection, the name stack, feedback
from .gl_select_calls import *  # noqa: F401,F403,E402

# glDrawBuffer, glReadBuffer
from .gl_buffer_calls import *  # noqa: F401,F403,E402
_NOT_COLOUR = (C.GL_DEPTH_COMPONENT, C.GL_STENCIL_INDEX)

# glColor's integer forms, glIndex, transpose matrices, the index and interleaved arrays, the
# multiple and range draws, PyOpenGL's convenience names
from .gl_surface_calls import *  # noqa: F401,F403,E402
# Evaluators: glMap1/glMap2, grids, glEvalCoord/glEvalPoint/glEvalMesh, glGetMap
from .gl_eval_calls import *  # noqa: F401,F403,E402

# Display lists: the list calls, then every call above in its compiling form (display_lists.py)
from . import display_lists as _display_lists  # noqa: E402
from .display_lists import *  # noqa: F401,F403,E402

# The rest of PyOpenGL's OpenGL.GL: its enumerants softrender.constants lacks, its glInit*
# availability checks, and a not-built stand-in (softrender/not_built.py) for each other call.
from . import pyopengl_names as _names  # noqa: E402
from . import not_built as _not_built  # noqa: E402
for _name, _value in _names.GL_ENUMERANTS.items():
    globals().setdefault(_name, _value)
for _name in _names.GL_FUNCTIONS:
    if _extensions.is_check(_name):
        globals().setdefault(_name, _extensions.check_function(_name))
_not_built.fill(globals(), _names.GL_FUNCTIONS)

# `from OpenGL.GL import *` (through softrender.pyopengl) gives the GL calls and enumerants only.
__all__ = [name for name in globals() if name.startswith(("gl", "GL_"))]
# Last, so that it covers every entry point, those added later too: each is compiled into a list
# unless display_lists.executes_at_once says GL runs it at once.
_display_lists.install(globals(), __all__)
