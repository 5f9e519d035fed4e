"""GL calls that set rasterization and per-fragment state: culling, polygon mode, offset and
stipple, line stipple, fog, scissor, alpha, stencil, blending, logic op, masks, hints, pixel
storage; glRect; the attribute stacks. softrender.GL re-exports them under PyOpenGL's names.

Each setter checks its arguments as Mesa 22.3 does (the errors below were measured on llvmpipe),
stores into the State's fields (state/gl_state.py, the values as tuples, which state/queries.py
reads back) and calls state.touch(), since the pipeline derives its fragment stage from them.
"""
import math

import numpy as np

from . import arguments as _arguments
from . import constants as C
from . import pixel_path as _pixel_path
from .errors import GL_INVALID_ENUM, GL_INVALID_VALUE, GL_STACK_OVERFLOW, GL_STACK_UNDERFLOW, Error
from .gl_base import _as_float, _clamp01, _ctx, _error, _int_to_float, _outside
from .state import attrib as _attrib
from .state.gl_state import (  # noqa: F401 - enumerants PyOpenGL's GL namespace has
    GL_BLEND_EQUATION_ALPHA, GL_EYE_PLANE_ABSOLUTE_NV, GL_EYE_RADIAL_NV, GL_FOG_DISTANCE_MODE_NV,
    GL_FRAGMENT_SHADER_DERIVATIVE_HINT, GL_ONE_MINUS_SRC1_ALPHA, GL_ONE_MINUS_SRC1_COLOR,
    GL_SRC1_COLOR)

COMPARE_FUNCS = range(C.GL_NEVER, C.GL_ALWAYS + 1)
FACES = (C.GL_FRONT, C.GL_BACK, C.GL_FRONT_AND_BACK)
POLYGON_MODES = (C.GL_POINT, C.GL_LINE, C.GL_FILL)
STENCIL_OPS = (C.GL_KEEP, C.GL_ZERO, C.GL_REPLACE, C.GL_INCR, C.GL_DECR, C.GL_INVERT,
               C.GL_INCR_WRAP, C.GL_DECR_WRAP)
# Source and destination factors alike: with ARB_blend_func_extended (llvmpipe has it) Mesa takes
# GL_SRC_ALPHA_SATURATE and the dual-source factors on either side.
BLEND_FACTORS = (C.GL_ZERO, C.GL_ONE, *range(C.GL_SRC_COLOR, C.GL_SRC_ALPHA_SATURATE + 1),
                 C.GL_CONSTANT_COLOR, C.GL_ONE_MINUS_CONSTANT_COLOR, C.GL_CONSTANT_ALPHA,
                 C.GL_ONE_MINUS_CONSTANT_ALPHA, C.GL_SRC1_ALPHA, GL_SRC1_COLOR,
                 GL_ONE_MINUS_SRC1_COLOR, GL_ONE_MINUS_SRC1_ALPHA)
BLEND_EQUATIONS = (C.GL_FUNC_ADD, C.GL_MIN, C.GL_MAX, C.GL_FUNC_SUBTRACT, C.GL_FUNC_REVERSE_SUBTRACT)
# KHR_blend_equation_advanced (llvmpipe lists it): glBlendEquation takes these modes, never
# glBlendEquationSeparate. They are stored and answered; nothing draws with them.
ADVANCED_BLEND_EQUATIONS = (*range(0x9294, 0x929D), 0x929E, 0x92A0, *range(0x92AD, 0x92B1))
LOGIC_OPS = range(C.GL_CLEAR, C.GL_SET + 1)
HINT_MODES = (C.GL_FASTEST, C.GL_NICEST, C.GL_DONT_CARE)
# glHint target -> field of state.hints (Mesa's compatibility profile takes these, and not
# GL_CLIP_VOLUME_CLIPPING_HINT_EXT)
HINT_TARGETS = {C.GL_PERSPECTIVE_CORRECTION_HINT: "perspective_correction",
                C.GL_POINT_SMOOTH_HINT: "point_smooth", C.GL_LINE_SMOOTH_HINT: "line_smooth",
                C.GL_POLYGON_SMOOTH_HINT: "polygon_smooth", C.GL_FOG_HINT: "fog",
                C.GL_GENERATE_MIPMAP_HINT: "generate_mipmap",
                C.GL_TEXTURE_COMPRESSION_HINT: "texture_compression",
                GL_FRAGMENT_SHADER_DERIVATIVE_HINT: "fragment_shader_derivative"}
FOG_MODES = (C.GL_LINEAR, C.GL_EXP, C.GL_EXP2)
FOG_COORD_SOURCES = (C.GL_FOG_COORD, C.GL_FRAGMENT_DEPTH)
FOG_DISTANCE_MODES = (GL_EYE_RADIAL_NV, C.GL_EYE_PLANE, GL_EYE_PLANE_ABSOLUTE_NV)
# glFog pname -> field of state.fog (and the values an enum parameter takes)
FOG_ENUM_PARAMETERS = {C.GL_FOG_MODE: ("mode", FOG_MODES),
                       C.GL_FOG_COORD_SRC: ("coord_source", FOG_COORD_SOURCES),
                       GL_FOG_DISTANCE_MODE_NV: ("distance_mode", FOG_DISTANCE_MODES)}
FOG_FLOAT_PARAMETERS = {C.GL_FOG_START: "start", C.GL_FOG_END: "end", C.GL_FOG_INDEX: "index"}
STIPPLE_SIZE = 32
MAX_LINE_STIPPLE_FACTOR = 256


def _c_int(value: float) -> int:
    """(GLint) of a float as x86 converts it: truncation; NaN and what does not fit give INT_MIN."""
    if not math.isfinite(value) or not -2147483648.0 <= math.trunc(value) <= 2147483647.0:
        return -2147483648
    return math.trunc(value)


def _wrapped_int(value: float) -> int:
    """A float stored in a 32-bit integer through a 64-bit conversion (Mesa's (GLuint) casts on
    x86-64): truncated, cut to 32 bits; NaN, infinities and what exceeds 64 bits give 0."""
    if not math.isfinite(value) or abs(value) >= 2.0 ** 63:
        return 0
    return _arguments.wrap(math.trunc(value), _arguments.GLint)


def _setter(func, args):
    """The prologue of every setter here: the context, or None after an error inside glBegin/glEnd."""
    ctx = _ctx()
    return None if _outside(ctx, func, args) else ctx


def _store(ctx, namespace, **fields):
    for name, value in fields.items():
        setattr(namespace, name, value)
    ctx.state.touch()


# ---------------------------------------------------------------------------------------------
# polygons

def glCullFace(mode):
    ctx = _setter(glCullFace, (mode,))
    if ctx is None:
        return
    if mode not in FACES:
        return _error(ctx, GL_INVALID_ENUM, glCullFace, (mode,))
    _store(ctx, ctx.state.polygon, cull_face_mode=(int(mode),))


def glFrontFace(mode):
    ctx = _setter(glFrontFace, (mode,))
    if ctx is None:
        return
    if mode not in (C.GL_CW, C.GL_CCW):
        return _error(ctx, GL_INVALID_ENUM, glFrontFace, (mode,))
    _store(ctx, ctx.state.polygon, front_face=(int(mode),))


def glPolygonMode(face, mode):
    ctx = _setter(glPolygonMode, (face, mode))
    if ctx is None:
        return
    if mode not in POLYGON_MODES or face not in FACES:
        return _error(ctx, GL_INVALID_ENUM, glPolygonMode, (face, mode))
    front, back = ctx.state.polygon.mode
    if face != C.GL_BACK:
        front = int(mode)
    if face != C.GL_FRONT:
        back = int(mode)
    _store(ctx, ctx.state.polygon, mode=(front, back))


def glPolygonOffset(factor, units):
    ctx = _setter(glPolygonOffset, (factor, units))
    if ctx is not None:
        _store(ctx, ctx.state.polygon, offset_factor=(_as_float(factor),), offset_units=(_as_float(units),))


def _bitmap_bits(data: np.ndarray, width: int, height: int, store) -> np.ndarray:
    """The (height, width) bits of a GL_BITMAP image in `data` (uint8) laid out as the pixel-store
    state `store` says (row length, alignment, skipped rows and pixels, bit order), row 0 first.
    Bits past the end of `data` read as 0."""
    row_pixels = store.row_length if store.row_length > 0 else width
    row_bytes = -(-((row_pixels + 7) // 8) // store.alignment) * store.alignment
    first_bit = store.skip_rows * row_bytes * 8 + store.skip_pixels
    offsets = first_bit + np.arange(height)[:, None] * (row_bytes * 8) + np.arange(width)[None, :]
    bits = np.unpackbits(np.asarray(data, dtype=np.uint8), bitorder="little" if store.lsb_first else "big")
    missing = int(offsets.max()) + 1 - bits.size
    if missing > 0:
        bits = np.concatenate([bits, np.zeros(missing, dtype=np.uint8)])
    return bits[offsets]


def glPolygonStipple(mask):
    """The 32x32 stipple as a bitmap, unpacked with the unpack pixel-store state as Mesa unpacks
    it; stored as polygon.stipple[y, x] (1: drawn) for window pixels (x mod 32, y mod 32)."""
    data = _arguments.as_array(mask, _arguments.GLubyte)
    ctx = _setter(glPolygonStipple, (mask,))
    if ctx is not None:
        stipple = _bitmap_bits(data, STIPPLE_SIZE, STIPPLE_SIZE, ctx.state.unpack)
        _store(ctx, ctx.state.polygon, stipple=stipple)


def glGetPolygonStipple(mask=None):
    """PyOpenGL 3.1.10 sizes this call's output with a pname argument it does not have
    ('128.0'), so it raises OpenGL.error.Error before GL is called, whatever it is given."""
    raise Error("Error finalising item 0 in cConverters for glGetPolygonStipple: "
                "\"No argument '128.0' in argument list ['mask']\"")


# ---------------------------------------------------------------------------------------------
# lines

def glLineStipple(factor, pattern):
    ctx = _setter(glLineStipple, (factor, pattern))
    if ctx is not None:
        repeat = min(max(int(factor), 1), MAX_LINE_STIPPLE_FACTOR)      # Mesa clamps, no error
        _store(ctx, ctx.state.line, stipple_pattern=(int(pattern),), stipple_repeat=(repeat,))


# ---------------------------------------------------------------------------------------------
# fog

def _fog(func, pname, values, args):
    """Mesa's glFogfv on `values` (four floats; glFogf/glFogi give one and zeros)."""
    ctx = _setter(func, args)
    if ctx is None:
        return
    fog, first = ctx.state.fog, values[0]
    if pname in FOG_ENUM_PARAMETERS:
        name, choices = FOG_ENUM_PARAMETERS[pname]
        value = _c_int(first)                       # (GLenum)(GLint) of the float
        if value not in choices:
            return _error(ctx, GL_INVALID_ENUM, func, args)
        return _store(ctx, fog, **{name: (value,)})
    if pname == C.GL_FOG_DENSITY:
        if first < 0.0:                             # NaN passes, as in Mesa
            return _error(ctx, GL_INVALID_VALUE, func, args)
        return _store(ctx, fog, density=(first,))
    if pname in FOG_FLOAT_PARAMETERS:
        return _store(ctx, fog, **{FOG_FLOAT_PARAMETERS[pname]: (first,)})
    if pname == C.GL_FOG_COLOR:
        return _store(ctx, fog, color=tuple(_clamp01(v) for v in values[:4]))
    _error(ctx, GL_INVALID_ENUM, func, args)


def _padded(values, n=4) -> list:
    values = [float(v) for v in values[:n]]
    return values + [0.0] * (n - len(values))


def glFogf(pname, param):
    _fog(glFogf, pname, _padded([_as_float(param)]), (pname, param))


def glFogi(pname, param):
    _fog(glFogi, pname, _padded([_as_float(param)]), (pname, param))


def glFogfv(pname, params):
    values = _arguments.as_array(params, _arguments.GLfloat)     # PyOpenGL converts first
    _fog(glFogfv, pname, _padded(values.tolist()), (pname, params))


def glFogiv(pname, params):
    """Integers as glFogiv passes them on: colours through INT_TO_FLOAT, the rest as floats."""
    values = _arguments.as_array(params, _arguments.GLint).tolist()
    if pname == C.GL_FOG_COLOR:
        values = [_int_to_float(v) for v in values]
    _fog(glFogiv, pname, _padded([_as_float(v) for v in values]), (pname, params))


# ---------------------------------------------------------------------------------------------
# per-fragment operations

def glScissor(x, y, width, height):
    args = (x, y, width, height)
    ctx = _setter(glScissor, args)
    if ctx is None:
        return
    if width < 0 or height < 0:
        return _error(ctx, GL_INVALID_VALUE, glScissor, args)
    _pixel_path.flush_bitmaps(ctx)       # Mesa draws waiting bitmaps in the old scissor box
    _store(ctx, ctx.state.fragment, scissor_box=(int(x), int(y), int(width), int(height)))


def glAlphaFunc(func, ref):
    ctx = _setter(glAlphaFunc, (func, ref))
    if ctx is None:
        return
    if func not in COMPARE_FUNCS:
        return _error(ctx, GL_INVALID_ENUM, glAlphaFunc, (func, ref))
    # the reference is kept clamped to [0, 1] (NaN as 0), as Mesa keeps it for 8-bit buffers
    _store(ctx, ctx.state.fragment, alpha_func=(int(func),), alpha_ref=(_clamp01(_as_float(ref)),))


def glStencilFunc(func, ref, mask):
    ctx = _setter(glStencilFunc, (func, ref, mask))
    if ctx is None:
        return
    if func not in COMPARE_FUNCS:
        return _error(ctx, GL_INVALID_ENUM, glStencilFunc, (func, ref, mask))
    # the reference as given (glGet and the test clamp it to the stencil range), the mask unsigned
    _store(ctx, ctx.state.fragment, stencil_func=(int(func),), stencil_ref=(int(ref),),
           stencil_value_mask=(int(mask),))


def glStencilOp(fail, zfail, zpass):
    ctx = _setter(glStencilOp, (fail, zfail, zpass))
    if ctx is None:
        return
    if fail not in STENCIL_OPS or zfail not in STENCIL_OPS or zpass not in STENCIL_OPS:
        return _error(ctx, GL_INVALID_ENUM, glStencilOp, (fail, zfail, zpass))
    _store(ctx, ctx.state.fragment, stencil_fail=(int(fail),), stencil_depth_fail=(int(zfail),),
           stencil_depth_pass=(int(zpass),))


def glStencilMask(mask):
    ctx = _setter(glStencilMask, (mask,))
    if ctx is not None:
        _store(ctx, ctx.state.buffers, stencil_writemask=(int(mask),))


def glClearStencil(s):
    ctx = _setter(glClearStencil, (s,))
    if ctx is not None:
        _store(ctx, ctx.state.buffers, stencil_clear=(int(s),))


def _blend_func(func, args, src_rgb, dst_rgb, src_alpha, dst_alpha):
    ctx = _setter(func, args)
    if ctx is None:
        return
    if any(factor not in BLEND_FACTORS for factor in (src_rgb, dst_rgb, src_alpha, dst_alpha)):
        return _error(ctx, GL_INVALID_ENUM, func, args)
    _store(ctx, ctx.state.fragment, blend_src_rgb=(int(src_rgb),), blend_dst_rgb=(int(dst_rgb),),
           blend_src_alpha=(int(src_alpha),), blend_dst_alpha=(int(dst_alpha),))


def glBlendFunc(sfactor, dfactor):
    _blend_func(glBlendFunc, (sfactor, dfactor), sfactor, dfactor, sfactor, dfactor)


def glBlendFuncSeparate(srcRGB, dstRGB, srcAlpha, dstAlpha):
    args = (srcRGB, dstRGB, srcAlpha, dstAlpha)
    _blend_func(glBlendFuncSeparate, args, *args)


def glBlendColor(red, green, blue, alpha):
    args = (red, green, blue, alpha)
    ctx = _setter(glBlendColor, args)
    if ctx is not None:
        _store(ctx, ctx.state.fragment, blend_color=tuple(_clamp01(_as_float(v)) for v in args))


def glBlendEquation(mode):
    ctx = _setter(glBlendEquation, (mode,))
    if ctx is None:
        return
    if mode not in BLEND_EQUATIONS and mode not in ADVANCED_BLEND_EQUATIONS:
        return _error(ctx, GL_INVALID_ENUM, glBlendEquation, (mode,))
    _store(ctx, ctx.state.fragment, blend_equation=(int(mode),), blend_equation_alpha=(int(mode),))


def glBlendEquationSeparate(modeRGB, modeAlpha):
    args = (modeRGB, modeAlpha)
    ctx = _setter(glBlendEquationSeparate, args)
    if ctx is None:
        return
    if modeRGB not in BLEND_EQUATIONS or modeAlpha not in BLEND_EQUATIONS:
        return _error(ctx, GL_INVALID_ENUM, glBlendEquationSeparate, args)
    _store(ctx, ctx.state.fragment, blend_equation=(int(modeRGB),), blend_equation_alpha=(int(modeAlpha),))


def glLogicOp(opcode):
    ctx = _setter(glLogicOp, (opcode,))
    if ctx is None:
        return
    if opcode not in LOGIC_OPS:
        return _error(ctx, GL_INVALID_ENUM, glLogicOp, (opcode,))
    _store(ctx, ctx.state.fragment, logic_op=(int(opcode),))


def glColorMask(red, green, blue, alpha):
    args = (red, green, blue, alpha)
    ctx = _setter(glColorMask, args)
    if ctx is not None:
        _store(ctx, ctx.state.buffers, color_writemask=tuple(int(bool(v)) for v in args))


def glIndexMask(mask):
    """Accepted by Mesa's RGBA contexts too, where it changes nothing drawn."""
    ctx = _setter(glIndexMask, (mask,))
    if ctx is not None:
        _store(ctx, ctx.state.buffers, index_writemask=(_arguments.wrap(int(mask), _arguments.GLint),))


def glClearIndex(c):
    ctx = _setter(glClearIndex, (c,))
    if ctx is not None:
        _store(ctx, ctx.state.buffers, index_clear=(_wrapped_int(_as_float(c)),))


# ---------------------------------------------------------------------------------------------
# hints and pixel storage

def glHint(target, mode):
    ctx = _setter(glHint, (target, mode))
    if ctx is None:
        return
    if mode not in HINT_MODES or target not in HINT_TARGETS:
        return _error(ctx, GL_INVALID_ENUM, glHint, (target, mode))
    _store(ctx, ctx.state.hints, **{HINT_TARGETS[target]: int(mode)})


_PIXEL_STORE_FIELDS = {}
for _name, (_pack, _unpack) in {"swap_bytes": (C.GL_PACK_SWAP_BYTES, C.GL_UNPACK_SWAP_BYTES),
                                "lsb_first": (C.GL_PACK_LSB_FIRST, C.GL_UNPACK_LSB_FIRST),
                                "row_length": (C.GL_PACK_ROW_LENGTH, C.GL_UNPACK_ROW_LENGTH),
                                "skip_rows": (C.GL_PACK_SKIP_ROWS, C.GL_UNPACK_SKIP_ROWS),
                                "skip_pixels": (C.GL_PACK_SKIP_PIXELS, C.GL_UNPACK_SKIP_PIXELS),
                                "alignment": (C.GL_PACK_ALIGNMENT, C.GL_UNPACK_ALIGNMENT),
                                "skip_images": (C.GL_PACK_SKIP_IMAGES, C.GL_UNPACK_SKIP_IMAGES),
                                "image_height": (C.GL_PACK_IMAGE_HEIGHT, C.GL_UNPACK_IMAGE_HEIGHT)}.items():
    _PIXEL_STORE_FIELDS[_pack] = ("pack", _name)
    _PIXEL_STORE_FIELDS[_unpack] = ("unpack", _name)


def _pixel_store(func, pname, value, args):
    ctx = _setter(func, args)
    if ctx is None:
        return
    if pname not in _PIXEL_STORE_FIELDS:
        return _error(ctx, GL_INVALID_ENUM, func, args)
    group, name = _PIXEL_STORE_FIELDS[pname]
    if name in ("swap_bytes", "lsb_first"):
        value = int(value != 0)                  # a GLboolean
    elif value < 0 or name == "alignment" and value not in (1, 2, 4, 8):
        return _error(ctx, GL_INVALID_VALUE, func, args)
    setattr(getattr(ctx.state, group), name, value)
    ctx.state.touch()


def glPixelStorei(pname, param):
    _pixel_store(glPixelStorei, pname, int(param), (pname, param))


def glPixelStoref(pname, param):
    """Mesa passes the float on as glPixelStorei(IROUND(param)): half away from zero, in float."""
    value = np.float32(_as_float(param))
    half = np.float32(0.5)
    with np.errstate(invalid="ignore", over="ignore"):
        rounded = float(value + half if value >= 0 else value - half)
    _pixel_store(glPixelStoref, pname, _c_int(rounded), (pname, param))


# ---------------------------------------------------------------------------------------------
# glRect: Mesa draws it as glBegin(GL_QUADS) and four glVertex2f, through the same path

def _rect(func, x1, y1, x2, y2):
    ctx = _ctx()
    if ctx.begin_mode is not None:
        return _outside(ctx, func, (x1, y1, x2, y2))
    x1, y1, x2, y2 = (_as_float(v) for v in (x1, y1, x2, y2))
    ctx.begin(C.GL_QUADS)
    for x, y in ((x1, y1), (x2, y1), (x2, y2), (x1, y2)):
        ctx.vertex(x, y, 0.0, 1.0)
    ctx.end()


def glRectf(x1, y1, x2, y2):
    _rect(glRectf, x1, y1, x2, y2)


def glRectd(x1, y1, x2, y2):
    _rect(glRectd, x1, y1, x2, y2)


def glRecti(x1, y1, x2, y2):
    _rect(glRecti, x1, y1, x2, y2)


def glRects(x1, y1, x2, y2):
    _rect(glRects, x1, y1, x2, y2)


def _vector_rect(name, ctype):
    """glRect{f,d,i,s}v(v1, v2): two arrays of exactly two values each, as PyOpenGL checks them."""
    def rect(v1, v2):
        first = _arguments.vector(v1, ctype, 2)
        second = _arguments.vector(v2, ctype, 2)
        _rect(rect, *first, *second)
    rect.__name__ = name
    return rect


glRectfv = _vector_rect("glRectfv", _arguments.GLfloat)
glRectdv = _vector_rect("glRectdv", _arguments.GLdouble)
glRectiv = _vector_rect("glRectiv", _arguments.GLint)
glRectsv = _vector_rect("glRectsv", _arguments.GLshort)


# ---------------------------------------------------------------------------------------------
# attribute stacks: the groups and how they are saved are declared in state/attrib.py

def _push(func, mask, stack, groups):
    ctx = _setter(func, (mask,))
    if ctx is None:
        return
    if len(stack) >= _attrib.MAX_ATTRIB_STACK_DEPTH:
        return _error(ctx, GL_STACK_OVERFLOW, func, (mask,))
    state = ctx.state
    if mask & (C.GL_CURRENT_BIT | C.GL_LIGHTING_BIT):
        state.light.flush_current(state.color)      # materials waiting in the current values
    stack.append(_attrib.save(state, groups, int(mask)))


def _pop(func, stack, groups):
    ctx = _setter(func, ())
    if ctx is None:
        return
    if not stack:
        return _error(ctx, GL_STACK_UNDERFLOW, func, ())
    state = ctx.state
    saved = stack.pop()
    if saved.mask & (C.GL_CURRENT_BIT | C.GL_LIGHTING_BIT):
        state.light.flush_current(state.color)      # Mesa copies the current values first
    _attrib.restore(state, groups, saved)


def glPushAttrib(mask):
    _push(glPushAttrib, mask, _ctx().state.attrib_stack, _attrib.GROUPS)


def glPopAttrib():
    _pop(glPopAttrib, _ctx().state.attrib_stack, _attrib.GROUPS)


def glPushClientAttrib(mask):
    _push(glPushClientAttrib, mask, _ctx().state.client_attrib_stack, _attrib.CLIENT_GROUPS)


def glPopClientAttrib():
    _pop(glPopClientAttrib, _ctx().state.client_attrib_stack, _attrib.CLIENT_GROUPS)


# ---------------------------------------------------------------------------------------------
# C signatures (softrender/arguments.py); None: an array PyOpenGL converts itself

_A = _arguments
_SIGNATURES = {
    "glCullFace": (_A.GLenum,), "glFrontFace": (_A.GLenum,), "glPolygonMode": (_A.GLenum,) * 2,
    "glPolygonOffset": (_A.GLfloat,) * 2, "glPolygonStipple": (None,),
    "glLineStipple": (_A.GLint, _A.GLushort),
    "glFogf": (_A.GLenum, _A.GLfloat), "glFogi": (_A.GLenum, _A.GLint),
    "glFogfv": (_A.GLenum, None), "glFogiv": (_A.GLenum, None),
    "glScissor": (_A.GLint, _A.GLint, _A.GLsizei, _A.GLsizei),
    "glAlphaFunc": (_A.GLenum, _A.GLfloat), "glStencilFunc": (_A.GLenum, _A.GLint, _A.GLuint),
    "glStencilOp": (_A.GLenum,) * 3, "glStencilMask": (_A.GLuint,), "glClearStencil": (_A.GLint,),
    "glBlendFunc": (_A.GLenum,) * 2, "glBlendFuncSeparate": (_A.GLenum,) * 4,
    "glBlendColor": (_A.GLfloat,) * 4, "glBlendEquation": (_A.GLenum,),
    "glBlendEquationSeparate": (_A.GLenum,) * 2, "glLogicOp": (_A.GLenum,),
    "glColorMask": (_A.GLboolean,) * 4, "glIndexMask": (_A.GLuint,), "glClearIndex": (_A.GLfloat,),
    "glHint": (_A.GLenum,) * 2,
    "glPixelStorei": (_A.GLenum, _A.GLint), "glPixelStoref": (_A.GLenum, _A.GLfloat),
    "glRectf": (_A.GLfloat,) * 4, "glRectd": (_A.GLdouble,) * 4, "glRecti": (_A.GLint,) * 4,
    "glRects": (_A.GLshort,) * 4,
    "glPushAttrib": (_A.GLbitfield,), "glPopAttrib": (), "glPushClientAttrib": (_A.GLbitfield,),
    "glPopClientAttrib": (),
}
_arguments.apply_signatures(globals(), _SIGNATURES)
glGetPolygonStippleub = glGetPolygonStipple

__all__ = [name for name in globals() if name.startswith(("gl", "GL_"))]
