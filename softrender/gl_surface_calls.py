"""The rest of PyOpenGL's fixed-function surface: glColor's integer forms, glIndex, the transpose
matrices, PyOpenGL's convenience names (glRasterPos, glRotate, glScale, glTranslate), the index and
edge-flag arrays with PyOpenGL's typed pointer helpers and typed image calls (glReadPixelsub,
glTexImage2Dub, glDrawPixelsf ...),
glInterleavedArrays, glDrawElements{ub,us,ui},
glDrawRangeElements, glMultiDrawArrays and glMultiDrawElements. softrender.GL re-exports them.

They convert their arguments as PyOpenGL does, then go through the calls softrender.GL already
has (glColor4f, glLoadMatrixf, the pointer calls, glDrawArrays/glDrawElements), one way each.
"""
import ctypes

import numpy as np

from . import GL as _gl          # partly initialised: GL imports this module after its own calls
from . import arguments as _arguments
from . import constants as C
from .errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE
from .gl_base import _as_float, _clamp01, _ctx, _error, _outside
from .gl_texcoord_calls import _SECONDARY_FORMS
from .pipeline.assemble import DRAW_MODES
from .state import transform

# ---------------------------------------------------------------------------------------------
# glColor{3,4}{b,s,i,ub,us,ui}[v]: Mesa's conversions of integer components (those of the
# secondary colour), then glColor4f


def _make_color(name, count, ctype, to_float, vector):
    if vector:
        def color(v):
            values = [to_float(c) for c in _arguments.vector(v, ctype, count)]
            _gl.glColor4f(*values, *(1.0,) * (4 - count))
    else:
        def color(*values):
            _gl.glColor4f(*(to_float(c) for c in values), *(1.0,) * (4 - count))
        color = _arguments.with_signature(color, (ctype,) * count)
    color.__name__ = name
    return color


for _suffix, (_ctype, _to_float) in _SECONDARY_FORMS.items():
    for _count in (3, 4):
        for _vector in (False, True):
            _name = f"glColor{_count}{_suffix}{'v' if _vector else ''}"
            if _name not in vars(_gl):          # glColor3ub/4ub and their v forms exist
                globals()[_name] = _make_color(_name, _count, _ctype, _to_float, _vector)


# ---------------------------------------------------------------------------------------------
# glIndex: the current colour index, a vertex attribute (allowed between glBegin and glEnd);
# kept for GL_CURRENT_INDEX, it does not draw in RGBA mode

_INDEX_FORMS = {"d": _arguments.GLdouble, "f": _arguments.GLfloat, "i": _arguments.GLint,
                "s": _arguments.GLshort, "ub": _arguments.GLubyte}


def _set_index(value: float):
    _ctx().state.current.index = (float(np.float32(value)),)


def _make_index(name, ctype, vector):
    if vector:
        def index(c):
            _set_index(_arguments.fixed_array(c, ctype, 1)[0])
    else:
        def index(c):
            _set_index(c)
        index = _arguments.with_signature(index, (ctype,))
    index.__name__ = name
    return index


for _suffix, _ctype in _INDEX_FORMS.items():
    for _vector in (False, True):
        _name = f"glIndex{_suffix}{'v' if _vector else ''}"
        globals()[_name] = _make_index(_name, _ctype, _vector)


# ---------------------------------------------------------------------------------------------
# PyOpenGL's convenience names

glRotate, glScale, glTranslate = _gl.glRotated, _gl.glScaled, _gl.glTranslated
_RASTER_POS_BY_COUNT = {2: "glRasterPos2d", 3: "glRasterPos3d", 4: "glRasterPos4d"}


def glRasterPos(*args):
    """glRasterPos2d/3d/4d chosen by the number of values (one argument: a sequence of them)."""
    values = args[0] if len(args) == 1 else args
    return getattr(_gl, _RASTER_POS_BY_COUNT[len(values)])(*values)


# ---------------------------------------------------------------------------------------------
# glSampleCoverage (OpenGL 1.3): state only, as softrender's framebuffers have one sample

def glSampleCoverage(value, invert):
    value, invert = _arguments.convert_all((value, invert), (_arguments.GLfloat, _arguments.GLboolean))
    ctx = _ctx()
    if _outside(ctx, glSampleCoverage, (value, invert)):
        return
    ctx.state.multisample.coverage_value = (_clamp01(_as_float(value)),)
    ctx.state.set_enabled(C.GL_SAMPLE_COVERAGE_INVERT, bool(invert))


# ---------------------------------------------------------------------------------------------
# transpose matrices (OpenGL 1.3): row-major, so glLoadMatrix of the transpose

def _transposed(m, ctype):
    return transform.from_gl(_arguments.fixed_array(m, ctype, 16).reshape(4, 4).T.reshape(-1))


def glLoadTransposeMatrixf(m):
    _gl._matrix_call(glLoadTransposeMatrixf, (m,), _transposed(m, _arguments.GLfloat), False)


def glLoadTransposeMatrixd(m):
    _gl._matrix_call(glLoadTransposeMatrixd, (m,), _transposed(m, _arguments.GLdouble), False)


def glMultTransposeMatrixf(m):
    _gl._matrix_call(glMultTransposeMatrixf, (m,), _transposed(m, _arguments.GLfloat), True)


def glMultTransposeMatrixd(m):
    _gl._matrix_call(glMultTransposeMatrixd, (m,), _transposed(m, _arguments.GLdouble), True)


# ---------------------------------------------------------------------------------------------
# the colour index and edge flag arrays, PyOpenGL's typed pointer helpers

def glIndexPointer(type, stride, pointer):
    data = _gl._pointer_data(type, pointer)
    type, stride = _arguments.convert_all((type, stride), _gl._POINTER_C_TYPES[1:])
    _gl._set_pointer(C.GL_INDEX_ARRAY, glIndexPointer, 1, type, stride, data)


for _suffix, _type in (("b", C.GL_BYTE), ("d", C.GL_DOUBLE), ("f", C.GL_FLOAT), ("i", C.GL_INT),
                       ("s", C.GL_SHORT), ("ub", C.GL_UNSIGNED_BYTE)):
    globals()["glIndexPointer" + _suffix] = _gl._typed_pointer(
        "glIndexPointer" + _suffix, glIndexPointer, C.GL_INDEX_ARRAY, _type, 1)


def glEdgeFlagPointerb(pointer):
    """PyOpenGL's typed form: the flags as GLbytes, stride 0."""
    data = None if pointer is None else _arguments.as_array(pointer, _arguments.GLbyte).view(np.uint8)
    _gl._set_pointer(C.GL_EDGE_FLAG_ARRAY, glEdgeFlagPointerb, 1, C.GL_UNSIGNED_BYTE, 0, data)


# ---------------------------------------------------------------------------------------------
# glInterleavedArrays: the OpenGL 1.1 table of formats. Per format: texture coordinates, colour
# (components, type), normal, vertex components; the offsets and the default stride follow.

_F = 4      # sizeof(GLfloat)
_INTERLEAVED = {  # format: (texcoords, (colour components, type) or None, normal, vertex)
    C.GL_V2F: (0, None, False, 2), C.GL_V3F: (0, None, False, 3),
    C.GL_C4UB_V2F: (0, (4, C.GL_UNSIGNED_BYTE), False, 2),
    C.GL_C4UB_V3F: (0, (4, C.GL_UNSIGNED_BYTE), False, 3),
    C.GL_C3F_V3F: (0, (3, C.GL_FLOAT), False, 3), C.GL_N3F_V3F: (0, None, True, 3),
    C.GL_C4F_N3F_V3F: (0, (4, C.GL_FLOAT), True, 3), C.GL_T2F_V3F: (2, None, False, 3),
    C.GL_T4F_V4F: (4, None, False, 4), C.GL_T2F_C4UB_V3F: (2, (4, C.GL_UNSIGNED_BYTE), False, 3),
    C.GL_T2F_C3F_V3F: (2, (3, C.GL_FLOAT), False, 3), C.GL_T2F_N3F_V3F: (2, None, True, 3),
    C.GL_T2F_C4F_N3F_V3F: (2, (4, C.GL_FLOAT), True, 3),
    C.GL_T4F_C4F_N3F_V4F: (4, (4, C.GL_FLOAT), True, 4),
}


def interleaved_layout(format_):
    """{array: (components, type, byte offset)} and the default stride of an interleaved format."""
    texcoords, color, normal, vertex = _INTERLEAVED[format_]
    layout, offset = {}, 0
    if texcoords:
        layout[C.GL_TEXTURE_COORD_ARRAY] = (texcoords, C.GL_FLOAT, offset)
        offset += texcoords * _F
    if color:
        layout[C.GL_COLOR_ARRAY] = (color[0], color[1], offset)
        offset += 4 if color[1] == C.GL_UNSIGNED_BYTE else color[0] * _F
    if normal:
        layout[C.GL_NORMAL_ARRAY] = (3, C.GL_FLOAT, offset)
        offset += 3 * _F
    layout[C.GL_VERTEX_ARRAY] = (vertex, C.GL_FLOAT, offset)
    return layout, offset + vertex * _F


def _interleaved_bytes(pointer) -> np.ndarray:
    """The data as bytes, a view where it is a numpy array (GL reads it at the draw). A list is
    GLfloats, as it would be to glVertexPointerf."""
    if isinstance(pointer, np.ndarray):
        return np.ascontiguousarray(pointer).reshape(-1).view(np.uint8)
    if isinstance(pointer, (bytes, bytearray, memoryview)):
        return np.frombuffer(pointer, dtype=np.uint8)
    return _arguments.as_array(pointer, _arguments.GLfloat).view(np.uint8)


def glInterleavedArrays(format, stride, pointer):
    """Enables and sets the arrays the format holds (texture coordinates on the client-active
    unit), disables the others of the format's kinds, the edge flag and index arrays, as Mesa."""
    format, stride = _arguments.convert_all((format, stride), (_arguments.GLenum, _arguments.GLsizei))
    ctx = _ctx()
    args = (format, stride, pointer)
    if _outside(ctx, glInterleavedArrays, args):
        return
    if stride < 0:
        return _error(ctx, GL_INVALID_VALUE, glInterleavedArrays, args)
    if format not in _INTERLEAVED:
        return _error(ctx, GL_INVALID_ENUM, glInterleavedArrays, args)
    layout, default_stride = interleaved_layout(format)
    stride = stride or default_stride
    data = _interleaved_bytes(pointer)
    state = ctx.state
    for array in (C.GL_EDGE_FLAG_ARRAY, C.GL_INDEX_ARRAY, C.GL_TEXTURE_COORD_ARRAY, C.GL_COLOR_ARRAY,
                  C.GL_NORMAL_ARRAY, C.GL_VERTEX_ARRAY):
        state.set_enabled(array, array in layout)
        if array in layout:
            size, type_, offset = layout[array]
            target = state.pointers[state.array_key(array)]
            target.size, target.type, target.stride, target.data = size, type_, stride, data[offset:]


# ---------------------------------------------------------------------------------------------
# PyOpenGL's typed image calls. Read-backs (glReadPixels{t}, glGetTexImage{t}) take the type as a
# default; uploads (glTexImage2D{t}, glTexSubImage2D{t}, glDrawPixels{t} ...) take neither the
# type nor the sizes: width, height and depth are the pixel array's first dimensions.

_TYPED_IMAGE_TYPES = {"b": _arguments.GLbyte, "f": _arguments.GLfloat, "i": _arguments.GLint,
                      "s": _arguments.GLshort, "ub": _arguments.GLubyte, "ui": _arguments.GLuint,
                      "us": _arguments.GLushort}
_READ_TYPES = {"b": C.GL_BYTE, "d": C.GL_DOUBLE, "f": C.GL_FLOAT, "i": C.GL_INT, "s": C.GL_SHORT,
               "ub": C.GL_UNSIGNED_BYTE, "ui": C.GL_UNSIGNED_INT, "us": C.GL_UNSIGNED_SHORT}
# call: (arguments before the sizes, number of sizes, arguments between the sizes and format)
_IMAGE_UPLOADS = {"glTexImage1D": (3, 1, 1), "glTexImage2D": (3, 2, 1), "glTexImage3D": (3, 3, 1),
                  "glTexSubImage1D": (3, 1, 0), "glTexSubImage2D": (4, 2, 0),
                  "glTexSubImage3D": (5, 3, 0), "glDrawPixels": (0, 2, 0)}


def _typed_read_pixels(name, default_type):
    def read(x, y, width, height, format, type=default_type, array=None):
        return _gl.glReadPixels(x, y, width, height, format, type, array)
    read.__name__ = name
    return read


def _typed_get_tex_image(name, default_type):
    def get(target, level, format, type=default_type, array=None, outputType=bytes):
        return _gl.glGetTexImage(target, level, format, type, array, outputType)
    get.__name__ = name
    return get


def _typed_pixels(pixels, ctype) -> np.ndarray:
    """The pixels as PyOpenGL's array type makes them, their shape kept."""
    if isinstance(pixels, np.ndarray):
        return pixels.astype(ctype.dtype, copy=False)
    if isinstance(pixels, ctypes.Array):
        return np.ctypeslib.as_array(pixels).astype(ctype.dtype, copy=False)
    return _arguments.as_array(pixels, ctype).reshape(np.shape(pixels))


def _typed_upload(name, call, suffix):
    lead, rank, between = _IMAGE_UPLOADS[call]
    ctype = _TYPED_IMAGE_TYPES[suffix]

    def upload(*args):
        _arguments._check_count(len(args), lead + between + 2)
        pixels = _typed_pixels(args[-1], ctype)
        sizes = [int(pixels.shape[i]) for i in range(rank)]     # IndexError, as PyOpenGL
        return getattr(_gl, call)(*args[:lead], *sizes, *args[lead:lead + between], args[-2],
                                  _READ_TYPES[suffix], pixels)
    upload.__name__ = name
    return upload


for _suffix, _type in _READ_TYPES.items():
    globals()["glReadPixels" + _suffix] = _typed_read_pixels("glReadPixels" + _suffix, _type)
    globals()["glGetTexImage" + _suffix] = _typed_get_tex_image("glGetTexImage" + _suffix, _type)
for _suffix in _TYPED_IMAGE_TYPES:
    for _call in _IMAGE_UPLOADS:
        globals()[_call + _suffix] = _typed_upload(_call + _suffix, _call, _suffix)


# ---------------------------------------------------------------------------------------------
# indexed and multiple draws

def _typed_elements(name, type_, dtype):
    def draw(mode, indices):
        values = _arguments.as_array(indices, _arguments.CType(name, dtype, 8 * np.dtype(dtype).itemsize, False))
        _gl.glDrawElements(mode, values.size, type_, values)
    draw.__name__ = name
    return draw


glDrawElementsub = _typed_elements("glDrawElementsub", C.GL_UNSIGNED_BYTE, np.uint8)
glDrawElementsus = _typed_elements("glDrawElementsus", C.GL_UNSIGNED_SHORT, np.uint16)
glDrawElementsui = _typed_elements("glDrawElementsui", C.GL_UNSIGNED_INT, np.uint32)


def glDrawRangeElements(mode, start, end, count, type, indices):
    """glDrawElements with the promise that the indices lie in [start, end]: Mesa checks that
    end >= start, then as glDrawElements."""
    mode, start, end, count, type = _arguments.convert_all(
        (mode, start, end, count, type), (_arguments.GLenum, _arguments.GLuint, _arguments.GLuint,
                                          _arguments.GLsizei, _arguments.GLenum))
    ctx = _ctx()
    if end < start and not _outside(ctx, glDrawRangeElements, (mode, start, end, count, type)):
        return _error(ctx, GL_INVALID_VALUE, glDrawRangeElements, (mode, start, end, count, type))
    _gl.glDrawElements(mode, count, type, indices)


def _multi_draw_error(mode, counts, drawcount):
    """Mesa's checks of glMultiDraw*: the draw count, the mode, then each count."""
    if drawcount < 0:
        return GL_INVALID_VALUE
    if mode not in DRAW_MODES:
        return GL_INVALID_OPERATION if mode == _gl._PATCHES else GL_INVALID_ENUM
    if (counts[:drawcount] < 0).any():
        return GL_INVALID_VALUE
    return None


def glMultiDrawArrays(mode, first, count, drawcount):
    """glDrawArrays(mode, first[i], count[i]) for each i below drawcount."""
    firsts = _arguments.as_array(first, _arguments.GLint)
    counts = _arguments.as_array(count, _arguments.GLsizei)
    mode, drawcount = _arguments.convert_all((mode, drawcount), (_arguments.GLenum, _arguments.GLsizei))
    ctx = _ctx()
    args = (mode, first, count, drawcount)
    if _outside(ctx, glMultiDrawArrays, args):
        return
    code = _multi_draw_error(mode, counts, drawcount)
    if code is not None:
        return _error(ctx, code, glMultiDrawArrays, args)
    for i in range(min(drawcount, counts.size, firsts.size)):
        if counts[i] > 0:
            _gl.glDrawArrays(mode, int(firsts[i]), int(counts[i]))


def _index_list(indices, i, count, type_):
    """indices[i]: an index array, or (as PyOpenGL programs pass a ctypes array of pointers) the
    address of `count` indices of `type_`."""
    entry = indices[i]
    if isinstance(entry, int) or entry is None:
        if not entry:
            return np.empty(0, dtype=_gl.INDEX_TYPES[type_])
        dtype = _gl.INDEX_TYPES[type_]
        return np.frombuffer(ctypes.string_at(entry, count * np.dtype(dtype).itemsize), dtype=dtype)
    return entry


def glMultiDrawElements(mode, count, type, indices, drawcount):
    """glDrawElements(mode, count[i], type, indices[i]) for each i below drawcount; `indices` is a
    sequence of index arrays or a ctypes array of pointers to them."""
    counts = _arguments.as_array(count, _arguments.GLsizei)
    mode, type, drawcount = _arguments.convert_all(
        (mode, type, drawcount), (_arguments.GLenum, _arguments.GLenum, _arguments.GLsizei))
    ctx = _ctx()
    args = (mode, count, type, indices, drawcount)
    if _outside(ctx, glMultiDrawElements, args):
        return
    code = _multi_draw_error(mode, counts, drawcount)
    if code is None and type not in _gl.INDEX_TYPES:
        code = GL_INVALID_ENUM
    if code is not None:
        return _error(ctx, code, glMultiDrawElements, args)
    for i in range(min(drawcount, counts.size, len(indices))):
        if counts[i] > 0:
            _gl.glDrawElements(mode, int(counts[i]), type, _index_list(indices, i, int(counts[i]), type))


__all__ = [name for name in globals() if name.startswith("gl")]
