"""The API of rasterization and per-fragment state: culling, polygon mode, offset and stipple,
line stipple, fog, scissor, alpha, stencil, blending, logic op, masks, hints, pixel storage,
glRect and the attribute stacks.

Every error Mesa raises for these calls (each bad call followed by glGetError), the state read
back in the four glGet forms (Mesa's clamping and conversions), the attribute stacks' overflow and
underflow, and push/pop restoring state, seen in glGet and in the pictures drawn before and after
the pop. Features that do not draw yet (fog, stencil, blending, ...) are set and read back, never
drawn with; the pictures use what draws: colour, viewport, depth test, shading, lighting, matrices.
"""
from __future__ import annotations

import numpy as np

from . import scene
from .common import rectangle, setup_window

FEATURE = "fragment_state"
SIZE = 32
NAN = float("nan")
# enumerants outside PyOpenGL's GL namespace
GL_FOG_DISTANCE_MODE_NV, GL_EYE_RADIAL_NV = 0x855A, 0x855B
GL_FILL_RECTANGLE_NV = 0x933C
GL_CLIP_VOLUME_CLIPPING_HINT_EXT = 0x80F0
GL_MULTIPLY_KHR, GL_HSL_LUMINOSITY_KHR = 0x9294, 0x92B0
GL_POLYGON_OFFSET_CLAMP = 0x8E1B
# GL_STENCIL_BACK_FUNC, _FAIL, _PASS_DEPTH_FAIL, _PASS_DEPTH_PASS, _REF, _VALUE_MASK, _WRITEMASK
STENCIL_BACK = (0x8800, 0x8801, 0x8802, 0x8803, 0x8CA3, 0x8CA4, 0x8CA5)


def _setup(gl, size=SIZE):
    """The size x size window in window coordinates over a dark blue, the error flag read."""
    setup_window(gl, size, size, (0.0, 0.0, 0.2, 1.0))
    gl.glGetError()


def _mark(gl, colour=(1.0, 1.0, 1.0)):
    """A small rectangle, so that a picture is never empty."""
    rectangle(gl, gl.GL_QUADS, 2, 2, 10, 10, colour)


def _get_all(gl, *pnames):
    """Each pname in the four glGet forms (Booleanv, Integerv, Floatv, Doublev)."""
    for pname in pnames:
        gl.glGetBooleanv(pname)
        gl.glGetIntegerv(pname)
        gl.glGetFloatv(pname)
        gl.glGetDoublev(pname)


def _calls_with_errors(gl, calls):
    """Each call, then glGetError (so every call's error is compared on its own)."""
    for call in calls:
        call()
        gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def fs_invalid_enums(gl, glu, glut):
    """GL_INVALID_ENUM from every setter: bad faces, modes, functions, stencil ops in each position, blend factors and equations (glBlendEquationSeparate refuses the advanced modes glBlendEquation takes), logic ops, hint targets and modes (GL_CLIP_VOLUME_CLIPPING_HINT_EXT too), fog pnames and values, pixel-store pnames; the state read back unchanged."""
    _setup(gl)
    _calls_with_errors(gl, [
        lambda: gl.glCullFace(gl.GL_LEFT), lambda: gl.glCullFace(0),
        lambda: gl.glFrontFace(gl.GL_FRONT),
        lambda: gl.glPolygonMode(gl.GL_LEFT, gl.GL_LINE), lambda: gl.glPolygonMode(gl.GL_FRONT, gl.GL_FRONT),
        lambda: gl.glPolygonMode(gl.GL_FRONT_AND_BACK, GL_FILL_RECTANGLE_NV),
        lambda: gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINE), lambda: gl.glFogf(gl.GL_FOG_MODE, NAN),
        lambda: gl.glFogi(gl.GL_FOG_COORD_SRC, gl.GL_LINEAR),
        lambda: gl.glFogi(GL_FOG_DISTANCE_MODE_NV, gl.GL_LINEAR),
        lambda: gl.glFogf(0x1234, 1.0), lambda: gl.glFogfv(gl.GL_FOG_HINT, [1.0, 0.0, 0.0, 0.0]),
        lambda: gl.glAlphaFunc(gl.GL_ALWAYS + 1, 0.5), lambda: gl.glStencilFunc(gl.GL_NEVER - 1, 0, 255),
        lambda: gl.glStencilOp(0x1234, gl.GL_KEEP, gl.GL_KEEP),
        lambda: gl.glStencilOp(gl.GL_KEEP, gl.GL_ONE, gl.GL_KEEP),
        lambda: gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_COPY),
        lambda: gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_LINE), lambda: gl.glBlendFunc(0x0309, gl.GL_ONE),
        lambda: gl.glBlendFuncSeparate(gl.GL_ONE, gl.GL_ONE, gl.GL_ONE, gl.GL_FUNC_ADD),
        lambda: gl.glBlendEquation(gl.GL_ONE), lambda: gl.glBlendEquation(gl.GL_LOGIC_OP),
        lambda: gl.glBlendEquationSeparate(GL_MULTIPLY_KHR, gl.GL_FUNC_ADD),
        lambda: gl.glBlendEquationSeparate(gl.GL_FUNC_ADD, 0x8009),
        lambda: gl.glLogicOp(gl.GL_SET + 1), lambda: gl.glLogicOp(gl.GL_ONE),
        lambda: gl.glHint(gl.GL_FOG_HINT, 0x1234), lambda: gl.glHint(0x1234, gl.GL_NICEST),
        lambda: gl.glHint(GL_CLIP_VOLUME_CLIPPING_HINT_EXT, gl.GL_NICEST),
        lambda: gl.glPixelStorei(0x1234, 1),
    ])
    for pname in (gl.GL_CULL_FACE_MODE, gl.GL_FRONT_FACE, gl.GL_POLYGON_MODE, gl.GL_FOG_MODE,
                  gl.GL_FOG_COORD_SRC, gl.GL_ALPHA_TEST_FUNC, gl.GL_STENCIL_FUNC, gl.GL_STENCIL_FAIL,
                  gl.GL_BLEND_SRC, gl.GL_BLEND_DST, gl.GL_BLEND_EQUATION, gl.GL_LOGIC_OP_MODE,
                  gl.GL_FOG_HINT):
        gl.glGetIntegerv(pname)
    _mark(gl)
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def fs_accepted_values(gl, glu, glut):
    """What Mesa takes without an error: every blend factor on both sides (SRC_ALPHA_SATURATE and the dual-source factors as destination too), the advanced blend equations, all 16 logic ops, all eight stencil ops, every hint target, NaN fog density, every fog mode, coordinate source and distance mode."""
    _setup(gl)
    factors = [gl.GL_ZERO, gl.GL_ONE, gl.GL_SRC_COLOR, gl.GL_ONE_MINUS_SRC_COLOR, gl.GL_DST_COLOR,
               gl.GL_ONE_MINUS_DST_COLOR, gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA, gl.GL_DST_ALPHA,
               gl.GL_ONE_MINUS_DST_ALPHA, gl.GL_CONSTANT_COLOR, gl.GL_ONE_MINUS_CONSTANT_COLOR,
               gl.GL_CONSTANT_ALPHA, gl.GL_ONE_MINUS_CONSTANT_ALPHA, gl.GL_SRC_ALPHA_SATURATE,
               gl.GL_SRC1_ALPHA, gl.GL_SRC1_COLOR, gl.GL_ONE_MINUS_SRC1_COLOR, gl.GL_ONE_MINUS_SRC1_ALPHA]
    for factor in factors:
        gl.glBlendFunc(factor, factor)
        gl.glGetError()
        gl.glGetIntegerv(gl.GL_BLEND_DST)
    for mode in (gl.GL_FUNC_ADD, gl.GL_FUNC_SUBTRACT, gl.GL_FUNC_REVERSE_SUBTRACT, gl.GL_MIN, gl.GL_MAX,
                 GL_MULTIPLY_KHR, GL_HSL_LUMINOSITY_KHR, 0x929D):
        gl.glBlendEquation(mode)
        gl.glGetError()
        gl.glGetIntegerv(gl.GL_BLEND_EQUATION_ALPHA)
    for op in range(gl.GL_CLEAR, gl.GL_SET + 1):
        gl.glLogicOp(op)
        gl.glGetError()
    for op in (gl.GL_KEEP, gl.GL_ZERO, gl.GL_REPLACE, gl.GL_INCR, gl.GL_DECR, gl.GL_INVERT,
               gl.GL_INCR_WRAP, gl.GL_DECR_WRAP):
        gl.glStencilOp(op, op, op)
        gl.glGetError()
    gl.glGetIntegerv(gl.GL_STENCIL_PASS_DEPTH_PASS)
    for target in (gl.GL_PERSPECTIVE_CORRECTION_HINT, gl.GL_POINT_SMOOTH_HINT, gl.GL_LINE_SMOOTH_HINT,
                   gl.GL_POLYGON_SMOOTH_HINT, gl.GL_FOG_HINT, gl.GL_GENERATE_MIPMAP_HINT,
                   gl.GL_TEXTURE_COMPRESSION_HINT, gl.GL_FRAGMENT_SHADER_DERIVATIVE_HINT):
        gl.glHint(target, gl.GL_NICEST)
        gl.glGetError()
        gl.glGetIntegerv(target)
    gl.glFogf(gl.GL_FOG_DENSITY, NAN)
    gl.glGetError()
    for pname, value in ((gl.GL_FOG_MODE, gl.GL_LINEAR), (gl.GL_FOG_MODE, gl.GL_EXP2),
                         (gl.GL_FOG_COORD_SRC, gl.GL_FOG_COORD), (GL_FOG_DISTANCE_MODE_NV, GL_EYE_RADIAL_NV),
                         (GL_FOG_DISTANCE_MODE_NV, gl.GL_EYE_PLANE)):
        gl.glFogi(pname, value)
        gl.glGetError()
        gl.glGetIntegerv(pname)
    _mark(gl)
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def fs_invalid_values(gl, glu, glut):
    """GL_INVALID_VALUE: a negative scissor width or height, a negative fog density, a pixel-store alignment other than 1, 2, 4, 8 and negative lengths and skips (glPixelStoref rounds -0.4 to 0, -0.6 to -1); what Mesa clamps instead of refusing (glLineStipple's factor 0 and 300, a huge scissor box)."""
    _setup(gl)
    _calls_with_errors(gl, [
        lambda: gl.glScissor(0, 0, -1, 4), lambda: gl.glScissor(0, 0, 4, -1),
        lambda: gl.glScissor(-3, 2, 40000, 4),
        lambda: gl.glFogf(gl.GL_FOG_DENSITY, -0.1), lambda: gl.glFogi(gl.GL_FOG_DENSITY, -1),
        lambda: gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 3),
        lambda: gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 0),
        lambda: gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, -1),
        lambda: gl.glPixelStorei(gl.GL_PACK_SKIP_ROWS, -2),
        lambda: gl.glPixelStoref(gl.GL_UNPACK_SKIP_PIXELS, -0.4),
        lambda: gl.glPixelStoref(gl.GL_UNPACK_SKIP_PIXELS, -0.6),
        lambda: gl.glPixelStoref(gl.GL_UNPACK_ALIGNMENT, 1.6),
        lambda: gl.glLineStipple(0, 0x00FF), lambda: gl.glLineStipple(300, 0x0F0F),
    ])
    _get_all(gl, gl.GL_SCISSOR_BOX, gl.GL_FOG_DENSITY, gl.GL_UNPACK_ALIGNMENT, gl.GL_PACK_ALIGNMENT,
             gl.GL_UNPACK_SKIP_PIXELS, gl.GL_LINE_STIPPLE_REPEAT, gl.GL_LINE_STIPPLE_PATTERN)
    _mark(gl)
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def fs_calls_inside_begin_end(gl, glu, glut):
    """Every setter, glRect and the attribute stack calls between glBegin and glEnd: GL_INVALID_OPERATION (raised at glEnd) and no change, read back after; the one triangle drawn in the same glBegin/glEnd still draws."""
    _setup(gl)
    calls = [
        lambda: gl.glCullFace(gl.GL_FRONT), lambda: gl.glFrontFace(gl.GL_CW),
        lambda: gl.glPolygonMode(gl.GL_FRONT, gl.GL_LINE), lambda: gl.glPolygonOffset(1.0, 2.0),
        lambda: gl.glPolygonStipple(bytes(128)), lambda: gl.glLineStipple(2, 0x0F0F),
        lambda: gl.glFogf(gl.GL_FOG_START, 3.0), lambda: gl.glFogfv(gl.GL_FOG_COLOR, [1.0, 0.0, 0.0, 1.0]),
        lambda: gl.glScissor(1, 1, 2, 2), lambda: gl.glAlphaFunc(gl.GL_LESS, 0.5),
        lambda: gl.glStencilFunc(gl.GL_LESS, 1, 3),
        lambda: gl.glStencilOp(gl.GL_ZERO, gl.GL_ZERO, gl.GL_ZERO),
        lambda: gl.glStencilMask(3), lambda: gl.glClearStencil(5),
        lambda: gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE),
        lambda: gl.glBlendFuncSeparate(gl.GL_ONE, gl.GL_ONE, gl.GL_ZERO, gl.GL_ZERO),
        lambda: gl.glBlendColor(1.0, 1.0, 1.0, 1.0), lambda: gl.glBlendEquation(gl.GL_MAX),
        lambda: gl.glBlendEquationSeparate(gl.GL_MIN, gl.GL_MAX), lambda: gl.glLogicOp(gl.GL_XOR),
        lambda: gl.glColorMask(0, 0, 0, 0), lambda: gl.glIndexMask(3), lambda: gl.glClearIndex(2.0),
        lambda: gl.glHint(gl.GL_FOG_HINT, gl.GL_NICEST), lambda: gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1),
        lambda: gl.glRectf(0.0, 0.0, 30.0, 30.0), lambda: gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS),
        lambda: gl.glPopAttrib(), lambda: gl.glPushClientAttrib(gl.GL_CLIENT_ALL_ATTRIB_BITS),
        lambda: gl.glPopClientAttrib(),
    ]
    for call in calls:
        gl.glBegin(gl.GL_TRIANGLES)
        call()
        gl.glEnd()
        gl.glGetError()
    gl.glColor3f(1.0, 0.5, 0.0)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex2f(4.0, 20.0)
    gl.glRectf(0.0, 0.0, 30.0, 30.0)
    gl.glVertex2f(28.0, 20.0)
    gl.glVertex2f(16.0, 30.0)
    gl.glEnd()
    gl.glGetError()
    for pname in (gl.GL_CULL_FACE_MODE, gl.GL_FRONT_FACE, gl.GL_POLYGON_MODE, gl.GL_POLYGON_OFFSET_UNITS,
                  gl.GL_LINE_STIPPLE_REPEAT, gl.GL_FOG_START, gl.GL_FOG_COLOR, gl.GL_SCISSOR_BOX,
                  gl.GL_ALPHA_TEST_REF, gl.GL_STENCIL_REF, gl.GL_STENCIL_FAIL, gl.GL_STENCIL_WRITEMASK,
                  gl.GL_STENCIL_CLEAR_VALUE, gl.GL_BLEND_SRC, gl.GL_BLEND_DST_ALPHA, gl.GL_BLEND_COLOR,
                  gl.GL_BLEND_EQUATION, gl.GL_LOGIC_OP_MODE, gl.GL_COLOR_WRITEMASK, gl.GL_INDEX_WRITEMASK,
                  gl.GL_INDEX_CLEAR_VALUE, gl.GL_FOG_HINT, gl.GL_UNPACK_ALIGNMENT, gl.GL_ATTRIB_STACK_DEPTH,
                  gl.GL_CLIENT_ATTRIB_STACK_DEPTH):
        gl.glGetFloatv(pname)
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def fs_polygon_state_queries(gl, glu, glut):
    """Culling, front face, polygon mode per face, offset (NaN units kept) and line stipple (pattern cut to 16 bits by the call's type, factor clamped) in the four glGet forms; glGetPolygonStipple raises PyOpenGL's own Error whatever it is given."""
    _setup(gl)
    gl.glCullFace(gl.GL_FRONT_AND_BACK)
    gl.glFrontFace(gl.GL_CW)
    gl.glPolygonMode(gl.GL_BACK, gl.GL_POINT)
    gl.glPolygonMode(gl.GL_FRONT, gl.GL_LINE)
    gl.glPolygonOffset(1.5, -2.5)
    gl.glLineStipple(3, 0x1F0F3)
    gl.glGetError()
    _get_all(gl, gl.GL_CULL_FACE_MODE, gl.GL_FRONT_FACE, gl.GL_POLYGON_MODE, gl.GL_POLYGON_OFFSET_FACTOR,
             gl.GL_POLYGON_OFFSET_UNITS, gl.GL_LINE_STIPPLE_PATTERN, gl.GL_LINE_STIPPLE_REPEAT)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
    gl.glPolygonOffset(NAN, 0.25)
    gl.glLineStipple(-3, 0xFFFF)
    _get_all(gl, gl.GL_POLYGON_MODE, gl.GL_POLYGON_OFFSET_FACTOR, gl.GL_POLYGON_OFFSET_UNITS,
             gl.GL_LINE_STIPPLE_REPEAT, GL_POLYGON_OFFSET_CLAMP)
    gl.glPolygonStipple(np.arange(128, dtype=np.uint8))
    gl.glGetError()
    gl.glGetPolygonStipple()
    gl.glGetPolygonStipple(np.zeros(128, dtype=np.uint8))
    gl.glGetError()
    _mark(gl)
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def fs_fog_state_queries(gl, glu, glut):
    """glFog's state in the four glGet forms: the colour clamped to [0, 1] (glFogfv, glFogiv's INT_TO_FLOAT, glFogf/glFogi giving one component and zeros), start/end/index kept as given (Integerv rounds them), the mode truncated from a float, density, coordinate source and NV distance mode."""
    _setup(gl)
    _get_all(gl, gl.GL_FOG_MODE, gl.GL_FOG_DENSITY, gl.GL_FOG_START, gl.GL_FOG_END, gl.GL_FOG_COLOR,
             gl.GL_FOG_INDEX, gl.GL_FOG_COORD_SRC, GL_FOG_DISTANCE_MODE_NV)
    gl.glFogfv(gl.GL_FOG_COLOR, [2.0, -1.0, 0.5, 0.25])
    _get_all(gl, gl.GL_FOG_COLOR)
    gl.glFogiv(gl.GL_FOG_COLOR, [2147483647, 0, -2147483647, 1073741824])
    _get_all(gl, gl.GL_FOG_COLOR)
    gl.glFogf(gl.GL_FOG_COLOR, 0.5)
    gl.glGetFloatv(gl.GL_FOG_COLOR)
    gl.glFogi(gl.GL_FOG_COLOR, 1)
    gl.glGetFloatv(gl.GL_FOG_COLOR)
    gl.glFogf(gl.GL_FOG_MODE, float(gl.GL_LINEAR) + 0.7)
    gl.glFogf(gl.GL_FOG_START, -3.5)
    gl.glFogi(gl.GL_FOG_END, 7)
    gl.glFogiv(gl.GL_FOG_DENSITY, [3])
    gl.glFogf(gl.GL_FOG_INDEX, 3.7)
    gl.glFogi(gl.GL_FOG_COORD_SRC, gl.GL_FOG_COORD)
    gl.glFogf(GL_FOG_DISTANCE_MODE_NV, float(GL_EYE_RADIAL_NV))
    gl.glGetError()
    _get_all(gl, gl.GL_FOG_MODE, gl.GL_FOG_DENSITY, gl.GL_FOG_START, gl.GL_FOG_END, gl.GL_FOG_INDEX,
             gl.GL_FOG_COORD_SRC, GL_FOG_DISTANCE_MODE_NV)
    _mark(gl)
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def fs_fragment_state_queries(gl, glu, glut):
    """Scissor, alpha test (reference clamped, NaN as 0), stencil (reference clamped to 0..255 when read, masks unsigned: Integerv gives at most INT_MAX; the back face's queries read what glStencilFunc/Op/Mask set for both), clear stencil, blend factors, colour (clamped) and equations, logic op, colour mask (any non-zero is true), index mask and clear index (truncated) in the four glGet forms."""
    _setup(gl)
    _get_all(gl, gl.GL_STENCIL_VALUE_MASK, gl.GL_STENCIL_WRITEMASK, gl.GL_INDEX_WRITEMASK, *STENCIL_BACK)
    gl.glScissor(-3, 2, 40000, 4)
    gl.glAlphaFunc(gl.GL_GEQUAL, 2.0)
    gl.glStencilFunc(gl.GL_NOTEQUAL, 300, 0x1FF)
    gl.glStencilOp(gl.GL_INCR_WRAP, gl.GL_DECR_WRAP, gl.GL_INVERT)
    gl.glStencilMask(0xFFFFFFFF)
    gl.glClearStencil(-7)
    gl.glBlendFuncSeparate(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA, gl.GL_ZERO, gl.GL_DST_ALPHA)
    gl.glBlendColor(2.0, -1.0, NAN, 0.5)
    gl.glBlendEquationSeparate(gl.GL_FUNC_SUBTRACT, gl.GL_MAX)
    gl.glLogicOp(gl.GL_NAND)
    gl.glColorMask(2, 0, 1, 0)
    gl.glIndexMask(0x80000000)
    gl.glClearIndex(-1.5)
    gl.glGetError()
    _get_all(gl, gl.GL_SCISSOR_BOX, gl.GL_ALPHA_TEST_FUNC, gl.GL_ALPHA_TEST_REF, gl.GL_STENCIL_FUNC,
             gl.GL_STENCIL_REF, gl.GL_STENCIL_VALUE_MASK, gl.GL_STENCIL_FAIL, gl.GL_STENCIL_PASS_DEPTH_FAIL,
             gl.GL_STENCIL_PASS_DEPTH_PASS, gl.GL_STENCIL_WRITEMASK, gl.GL_STENCIL_CLEAR_VALUE,
             gl.GL_BLEND_SRC, gl.GL_BLEND_DST, gl.GL_BLEND_SRC_RGB, gl.GL_BLEND_DST_RGB,
             gl.GL_BLEND_SRC_ALPHA, gl.GL_BLEND_DST_ALPHA, gl.GL_BLEND_COLOR, gl.GL_BLEND_EQUATION,
             gl.GL_BLEND_EQUATION_ALPHA, gl.GL_LOGIC_OP_MODE, gl.GL_COLOR_WRITEMASK,
             gl.GL_INDEX_WRITEMASK, gl.GL_INDEX_CLEAR_VALUE, *STENCIL_BACK)
    gl.glAlphaFunc(gl.GL_LESS, NAN)
    gl.glStencilFunc(gl.GL_LESS, -5, 0xFFFFFFFF)
    gl.glBlendEquation(gl.GL_FUNC_REVERSE_SUBTRACT)
    gl.glBlendFunc(gl.GL_CONSTANT_ALPHA, gl.GL_SRC_ALPHA_SATURATE)
    gl.glClearIndex(3e9)
    _get_all(gl, gl.GL_ALPHA_TEST_REF, gl.GL_STENCIL_REF, gl.GL_STENCIL_VALUE_MASK, gl.GL_BLEND_EQUATION,
             gl.GL_BLEND_EQUATION_ALPHA, gl.GL_BLEND_SRC_ALPHA, gl.GL_BLEND_DST_ALPHA,
             gl.GL_INDEX_CLEAR_VALUE)
    gl.glColorMask(1, 1, 1, 1)
    _mark(gl)
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def fs_hint_and_pixel_store_queries(gl, glu, glut):
    """Every hint target and every pack and unpack pixel-store parameter set and read back (glPixelStoref rounds half away from zero, the byte-order flags are booleans)."""
    _setup(gl)
    for target, mode in ((gl.GL_PERSPECTIVE_CORRECTION_HINT, gl.GL_NICEST),
                         (gl.GL_POINT_SMOOTH_HINT, gl.GL_FASTEST),
                         (gl.GL_LINE_SMOOTH_HINT, gl.GL_NICEST), (gl.GL_POLYGON_SMOOTH_HINT, gl.GL_FASTEST),
                         (gl.GL_FOG_HINT, gl.GL_NICEST), (gl.GL_GENERATE_MIPMAP_HINT, gl.GL_FASTEST),
                         (gl.GL_TEXTURE_COMPRESSION_HINT, gl.GL_NICEST),
                         (gl.GL_FRAGMENT_SHADER_DERIVATIVE_HINT, gl.GL_FASTEST)):
        gl.glHint(target, mode)
        _get_all(gl, target)
    gl.glPixelStorei(gl.GL_UNPACK_SWAP_BYTES, 5)
    gl.glPixelStoref(gl.GL_UNPACK_LSB_FIRST, 0.4)
    gl.glPixelStoref(gl.GL_PACK_LSB_FIRST, 0.5)
    gl.glPixelStoref(gl.GL_UNPACK_ROW_LENGTH, 2.5)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_ROWS, 3)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 9)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 8)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_IMAGES, 2)
    gl.glPixelStoref(gl.GL_UNPACK_IMAGE_HEIGHT, 6.49)
    gl.glPixelStorei(gl.GL_PACK_ROW_LENGTH, 12)
    gl.glPixelStorei(gl.GL_PACK_SKIP_ROWS, 1)
    gl.glPixelStorei(gl.GL_PACK_SKIP_PIXELS, 2)
    gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 2)
    gl.glGetError()
    _get_all(gl, gl.GL_UNPACK_SWAP_BYTES, gl.GL_UNPACK_LSB_FIRST, gl.GL_PACK_LSB_FIRST,
             gl.GL_UNPACK_ROW_LENGTH,
             gl.GL_UNPACK_SKIP_ROWS, gl.GL_UNPACK_SKIP_PIXELS, gl.GL_UNPACK_ALIGNMENT,
             gl.GL_UNPACK_SKIP_IMAGES, gl.GL_UNPACK_IMAGE_HEIGHT, gl.GL_PACK_ROW_LENGTH,
             gl.GL_PACK_SKIP_ROWS, gl.GL_PACK_SKIP_PIXELS, gl.GL_PACK_ALIGNMENT)
    for pname in (gl.GL_PACK_ROW_LENGTH, gl.GL_PACK_SKIP_ROWS, gl.GL_PACK_SKIP_PIXELS):
        gl.glPixelStorei(pname, 0)          # the picture is read back with the pack state
    gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 4)
    _mark(gl)
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def fs_attrib_stack_limits(gl, glu, glut):
    """Both attribute stacks hold 16: the 17th push is GL_STACK_OVERFLOW and changes nothing, popping an empty stack is GL_STACK_UNDERFLOW; a push with mask 0 or with bits no group has still takes a level; the depths read back at each step."""
    _setup(gl)
    stacks = ((gl.glPushAttrib, gl.glPopAttrib, gl.GL_ATTRIB_STACK_DEPTH, gl.GL_ALL_ATTRIB_BITS),
              (gl.glPushClientAttrib, gl.glPopClientAttrib, gl.GL_CLIENT_ATTRIB_STACK_DEPTH,
               gl.GL_CLIENT_ALL_ATTRIB_BITS))
    for push, pop, depth, mask in stacks:
        gl.glGetIntegerv(depth)
        pop()
        gl.glGetError()
        push(0)
        push(0x40000000)
        gl.glGetError()
        gl.glGetIntegerv(depth)
        for _ in range(14):
            push(mask)
        gl.glGetError()
        gl.glGetIntegerv(depth)
        push(mask)
        gl.glGetError()
        gl.glGetIntegerv(depth)
        for _ in range(16):
            pop()
        gl.glGetError()
        gl.glGetIntegerv(depth)
        pop()
        gl.glGetError()
        gl.glGetIntegerv(gl.GL_MAX_ATTRIB_STACK_DEPTH)
        gl.glGetIntegerv(gl.GL_MAX_CLIENT_ATTRIB_STACK_DEPTH)
    _mark(gl)
    gl.glGetError()


def _change_everything(gl):
    """Changes to state of every attribute group (state Mesa 22.3 restores as OpenGL says)."""
    gl.glClearColor(0.5, 0.25, 0.75, 1.0)
    gl.glColorMask(1, 0, 1, 1)
    gl.glAlphaFunc(gl.GL_GREATER, 0.25)
    gl.glBlendFuncSeparate(gl.GL_SRC_ALPHA, gl.GL_ONE, gl.GL_ZERO, gl.GL_DST_ALPHA)
    gl.glBlendEquationSeparate(gl.GL_MIN, gl.GL_MAX)
    gl.glBlendColor(0.1, 0.2, 0.3, 0.4)
    gl.glLogicOp(gl.GL_XOR)
    gl.glEnable(gl.GL_BLEND)
    gl.glDisable(gl.GL_DITHER)
    gl.glColor4f(0.1, 0.2, 0.3, 0.4)
    gl.glNormal3f(0.0, 1.0, 0.0)
    gl.glDepthFunc(gl.GL_GREATER)
    gl.glClearDepth(0.25)
    gl.glDepthMask(0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
    gl.glFogf(gl.GL_FOG_START, 2.0)
    gl.glFogfv(gl.GL_FOG_COLOR, [1.0, 0.5, 0.0, 1.0])
    gl.glEnable(gl.GL_FOG)
    gl.glHint(gl.GL_FOG_HINT, gl.GL_NICEST)
    gl.glHint(gl.GL_PERSPECTIVE_CORRECTION_HINT, gl.GL_FASTEST)
    gl.glShadeModel(gl.GL_FLAT)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, [0.5, 0.25, 0.0, 1.0])
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    gl.glLineWidth(3.0)
    gl.glLineStipple(2, 0x0F0F)
    gl.glEnable(gl.GL_LINE_STIPPLE)
    gl.glPointSize(5.0)
    gl.glEnable(gl.GL_POINT_SMOOTH)
    gl.glCullFace(gl.GL_FRONT)
    gl.glFrontFace(gl.GL_CW)
    gl.glPolygonMode(gl.GL_BACK, gl.GL_LINE)
    gl.glPolygonOffset(2.0, 3.0)
    gl.glEnable(gl.GL_CULL_FACE)
    gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
    gl.glScissor(1, 2, 3, 4)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glStencilFunc(gl.GL_LESS, 3, 7)
    gl.glStencilOp(gl.GL_ZERO, gl.GL_INCR, gl.GL_DECR)
    gl.glStencilMask(5)
    gl.glClearStencil(2)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glEnable(gl.GL_NORMALIZE)
    gl.glEnable(gl.GL_RESCALE_NORMAL)
    gl.glViewport(1, 2, 3, 4)
    gl.glDepthRange(0.25, 0.5)
    gl.glGetError()


def _back_to_defaults(gl):
    """What _change_everything changed, set back to OpenGL's initial values by the setters (not by
    a pop: Mesa 22.3's outer glPopAttrib misses what changed inside a nested push, see
    tests/test_mesa_deviations.py)."""
    gl.glClearColor(0.0, 0.0, 0.0, 0.0)
    gl.glColorMask(1, 1, 1, 1)
    gl.glAlphaFunc(gl.GL_ALWAYS, 0.0)
    gl.glBlendFunc(gl.GL_ONE, gl.GL_ZERO)
    gl.glBlendEquation(gl.GL_FUNC_ADD)
    gl.glBlendColor(0.0, 0.0, 0.0, 0.0)
    gl.glLogicOp(gl.GL_COPY)
    gl.glDisable(gl.GL_BLEND)
    gl.glEnable(gl.GL_DITHER)
    gl.glColor4f(1.0, 1.0, 1.0, 1.0)
    gl.glNormal3f(0.0, 0.0, 1.0)
    gl.glDepthFunc(gl.GL_LESS)
    gl.glClearDepth(1.0)
    gl.glDepthMask(1)
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glFogi(gl.GL_FOG_MODE, gl.GL_EXP)
    gl.glFogf(gl.GL_FOG_START, 0.0)
    gl.glFogfv(gl.GL_FOG_COLOR, [0.0, 0.0, 0.0, 0.0])
    gl.glDisable(gl.GL_FOG)
    gl.glHint(gl.GL_FOG_HINT, gl.GL_DONT_CARE)
    gl.glHint(gl.GL_PERSPECTIVE_CORRECTION_HINT, gl.GL_DONT_CARE)
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, [0.0, 0.0, 0.0, 1.0])
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 0)
    gl.glLineWidth(1.0)
    gl.glLineStipple(1, 0xFFFF)
    gl.glDisable(gl.GL_LINE_STIPPLE)
    gl.glPointSize(1.0)
    gl.glDisable(gl.GL_POINT_SMOOTH)
    gl.glCullFace(gl.GL_BACK)
    gl.glFrontFace(gl.GL_CCW)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
    gl.glPolygonOffset(0.0, 0.0)
    gl.glDisable(gl.GL_CULL_FACE)
    gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)
    gl.glScissor(0, 0, SIZE, SIZE)
    gl.glDisable(gl.GL_SCISSOR_TEST)
    gl.glStencilFunc(gl.GL_ALWAYS, 0, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
    gl.glStencilMask(0xFF)
    gl.glClearStencil(0)
    gl.glDisable(gl.GL_STENCIL_TEST)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glDisable(gl.GL_NORMALIZE)
    gl.glDisable(gl.GL_RESCALE_NORMAL)
    gl.glViewport(0, 0, SIZE, SIZE)
    gl.glDepthRange(0.0, 1.0)
    gl.glGetError()


_RESTORED = ("COLOR_CLEAR_VALUE", "COLOR_WRITEMASK", "ALPHA_TEST_FUNC", "ALPHA_TEST_REF", "BLEND_SRC_RGB",
             "BLEND_DST_RGB", "BLEND_SRC_ALPHA", "BLEND_DST_ALPHA", "BLEND_EQUATION", "BLEND_EQUATION_ALPHA",
             "BLEND_COLOR", "LOGIC_OP_MODE", "BLEND", "DITHER", "CURRENT_COLOR", "CURRENT_NORMAL",
             "DEPTH_FUNC", "DEPTH_CLEAR_VALUE", "DEPTH_WRITEMASK", "DEPTH_TEST", "FOG_MODE", "FOG_START",
             "FOG_COLOR", "FOG", "FOG_HINT", "PERSPECTIVE_CORRECTION_HINT", "SHADE_MODEL", "LIGHTING",
             "LIGHT_MODEL_TWO_SIDE", "LINE_WIDTH", "LINE_STIPPLE_PATTERN", "LINE_STIPPLE_REPEAT",
             "LINE_STIPPLE", "POINT_SIZE", "POINT_SMOOTH", "CULL_FACE_MODE", "FRONT_FACE", "POLYGON_MODE",
             "POLYGON_OFFSET_FACTOR", "POLYGON_OFFSET_UNITS", "CULL_FACE", "POLYGON_OFFSET_FILL",
             "SCISSOR_BOX", "SCISSOR_TEST", "STENCIL_FUNC", "STENCIL_REF", "STENCIL_VALUE_MASK",
             "STENCIL_FAIL", "STENCIL_PASS_DEPTH_FAIL", "STENCIL_PASS_DEPTH_PASS", "STENCIL_WRITEMASK",
             "STENCIL_CLEAR_VALUE", "STENCIL_TEST", "MATRIX_MODE", "NORMALIZE", "RESCALE_NORMAL",
             "VIEWPORT", "DEPTH_RANGE", "ATTRIB_STACK_DEPTH")


def _read_restored(gl):
    for name in _RESTORED:
        gl.glGetFloatv(getattr(gl, "GL_" + name))
    gl.glGetLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE)


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def fs_push_pop_all_groups(gl, glu, glut):
    """glPushAttrib(GL_ALL_ATTRIB_BITS), a change to state of every group, glPopAttrib: everything reads back as before (colour buffer, current, depth, enables, fog, hints, lighting, line, point, polygon, scissor, stencil, transform, viewport); then the same groups pushed one bit at a time, each popped after the changes: only its own state reads back restored."""
    _setup(gl)
    gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS)
    _change_everything(gl)
    _read_restored(gl)
    gl.glPopAttrib()
    gl.glGetError()
    _read_restored(gl)
    for bit in ("COLOR_BUFFER", "CURRENT", "DEPTH_BUFFER", "ENABLE", "FOG", "HINT", "LIGHTING", "LINE",
                "POINT", "POLYGON", "SCISSOR", "STENCIL_BUFFER", "TRANSFORM", "VIEWPORT"):
        gl.glPushAttrib(getattr(gl, f"GL_{bit}_BIT"))
        _change_everything(gl)
        gl.glPopAttrib()
        _read_restored(gl)
        _back_to_defaults(gl)
    _setup(gl)
    _mark(gl)
    gl.glGetError()


IMAGE = 64


def _palette_quad(gl, x0, y0, x1, y1, z=0.0):
    """A quad whose four corners are red, green, blue and yellow (flat shading shows the last)."""
    gl.glBegin(gl.GL_QUADS)
    for (x, y), colour in zip(((x0, y0), (x1, y0), (x1, y1), (x0, y1)),
                              ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0), (1.0, 1.0, 0.0))):
        gl.glColor3f(*colour)
        gl.glVertex3f(x, y, z)
    gl.glEnd()


@scene(feature=FEATURE, width=IMAGE, height=IMAGE)
def fs_push_pop_restores_drawing(gl, glu, glut):
    """Push all groups; draw under flat shading, lighting, GL_ALWAYS depth, a half-width viewport and GL_PROJECTION as matrix mode; pop; draw again: a rectangle in the current colour restored (orange, set before the push), then a quad smooth, unlit, in the full viewport, moved by a glTranslatef that reaches the modelview, and depth-tested with GL_LESS (hidden behind the nearer flat yellow quad, over the farther lit one); GL_CURRENT_BIT alone restores the colour too."""
    setup_window(gl, IMAGE, IMAGE, (0.1, 0.1, 0.1, 1.0), depth_test=True, depth_func=gl.GL_LESS)
    gl.glColor3f(1.0, 0.5, 0.0)
    gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS)
    gl.glShadeModel(gl.GL_FLAT)
    gl.glDepthFunc(gl.GL_ALWAYS)
    gl.glViewport(0, 0, IMAGE // 2, IMAGE)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glNormal3f(0.0, 0.0, 1.0)
    _palette_quad(gl, 8.0, 8.0, 40.0, 40.0, z=-0.5)    # lit: one grey
    gl.glDisable(gl.GL_LIGHTING)
    _palette_quad(gl, 40.0, 24.0, 56.0, 56.0, z=0.5)   # flat: yellow, squeezed into the left half
    gl.glColor3f(0.0, 0.0, 1.0)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glPopAttrib()
    gl.glGetError()
    gl.glRectf(2.0, 34.0, 6.0, 62.0)                   # orange again
    gl.glTranslatef(4.0, 4.0, 0.0)                     # the modelview again
    _palette_quad(gl, 12.0, 16.0, 44.0, 48.0, z=0.0)   # smooth, behind the flat quad (GL_LESS)
    gl.glRectf(2.0, 50.0, 12.0, 58.0)                  # the current colour: the last of the quad
    gl.glPushAttrib(gl.GL_CURRENT_BIT)
    gl.glColor3f(0.0, 1.0, 1.0)
    gl.glPopAttrib()
    gl.glRectf(50.0, 2.0, 58.0, 12.0)                  # the same colour again, restored
    _get_all(gl, gl.GL_SHADE_MODEL, gl.GL_DEPTH_FUNC, gl.GL_VIEWPORT, gl.GL_LIGHTING, gl.GL_MATRIX_MODE,
             gl.GL_CURRENT_COLOR)
    gl.glGetError()


@scene(feature=FEATURE, width=IMAGE, height=IMAGE)
def fs_push_pop_lighting_restores_lights(gl, glu, glut):
    """A lit quad; GL_LIGHTING_BIT pushed, the light's diffuse colour, the light model's ambient and the material changed and a second quad drawn with them; popped: a third quad lit as the first (light, light model, material and shade model restored, seen in the picture and in glGetLight/glGetMaterial)."""
    setup_window(gl, IMAGE, IMAGE, (0.0, 0.0, 0.0, 1.0))
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.0, 0.0, 1.0, 0.0])
    gl.glNormal3f(0.0, 0.0, 1.0)
    rectangle(gl, gl.GL_QUADS, 4, 4, 28, 28)
    gl.glPushAttrib(gl.GL_LIGHTING_BIT)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, [1.0, 0.2, 0.2, 1.0])
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, [0.0, 0.0, 0.5, 1.0])
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, [0.5, 1.0, 0.5, 1.0])
    gl.glShadeModel(gl.GL_FLAT)
    rectangle(gl, gl.GL_QUADS, 36, 4, 60, 28)
    gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE)
    gl.glPopAttrib()
    gl.glGetError()
    rectangle(gl, gl.GL_QUADS, 20, 36, 44, 60)
    gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE)
    gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE)
    _get_all(gl, gl.GL_LIGHT_MODEL_AMBIENT, gl.GL_SHADE_MODEL)
    gl.glGetError()


@scene(feature=FEATURE, width=IMAGE, height=IMAGE)
def fs_push_pop_client_arrays(gl, glu, glut):
    """glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT) around a second vertex and colour array: after the pop glDrawArrays draws the first triangle again with the current colour (the colour array's enable restored) and the array queries read the first pointer's size; GL_CLIENT_PIXEL_STORE_BIT restores the pixel-store state."""
    setup_window(gl, IMAGE, IMAGE, (0.0, 0.0, 0.2, 1.0))
    first = np.array([[4.0, 4.0], [30.0, 4.0], [4.0, 30.0]], dtype=np.float32)
    second = np.array([[34.0, 34.0, 0.0], [60.0, 34.0, 0.0], [34.0, 60.0, 0.0]], dtype=np.float32)
    colours = np.array([[1.0, 0.0, 0.0, 1.0], [0.0, 1.0, 0.0, 1.0], [0.0, 0.0, 1.0, 1.0]], dtype=np.float32)
    gl.glColor3f(1.0, 1.0, 0.0)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, first)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glPushClientAttrib(gl.GL_CLIENT_VERTEX_ARRAY_BIT)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, second)
    gl.glColorPointer(4, gl.GL_FLOAT, 0, colours)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
    gl.glGetIntegerv(gl.GL_VERTEX_ARRAY_SIZE)
    gl.glPopClientAttrib()
    gl.glGetError()
    gl.glTranslatef(30.0, 0.0, 0.0)
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
    for pname in (gl.GL_VERTEX_ARRAY_SIZE, gl.GL_COLOR_ARRAY, gl.GL_VERTEX_ARRAY, gl.GL_COLOR_ARRAY_SIZE,
                  gl.GL_CLIENT_ATTRIB_STACK_DEPTH):
        gl.glGetIntegerv(pname)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glPushClientAttrib(gl.GL_CLIENT_PIXEL_STORE_BIT)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glPixelStorei(gl.GL_PACK_SKIP_ROWS, 3)
    gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, 1)
    gl.glPopClientAttrib()
    _get_all(gl, gl.GL_UNPACK_ALIGNMENT, gl.GL_PACK_SKIP_ROWS, gl.GL_UNPACK_LSB_FIRST)
    gl.glGetError()


@scene(feature=FEATURE, width=IMAGE, height=IMAGE)
def fs_rect_variants(gl, glu, glut):
    """glRect in each form (f, d, i, s and their v forms) as Mesa draws it, glBegin(GL_QUADS) with (x1,y1) (x2,y1) (x2,y2) (x1,y2): one per cell with its own colour, some with reversed corners (clockwise), fractional corners on the f and d forms, one under a rotated modelview, one with smooth-shaded current colour; a short v-form array is PyOpenGL's ValueError."""
    setup_window(gl, IMAGE, IMAGE, (0.0, 0.0, 0.0, 1.0))
    gl.glColor3f(1.0, 0.0, 0.0)
    gl.glRectf(2.25, 2.5, 14.75, 13.5)
    gl.glColor3f(0.0, 1.0, 0.0)
    gl.glRectd(30.0, 14.0, 18.5, 2.0)                   # reversed: clockwise
    gl.glColor3f(0.0, 0.0, 1.0)
    gl.glRecti(34, 2, 46, 14)
    gl.glColor3f(1.0, 1.0, 0.0)
    gl.glRects(62, 2, 50, 14)
    gl.glColor3f(1.0, 0.0, 1.0)
    gl.glRectfv([2.5, 18.0], [14.0, 30.5])
    gl.glColor3f(0.0, 1.0, 1.0)
    gl.glRectdv((18.0, 18.0), (30.0, 30.0))
    gl.glColor3f(1.0, 0.5, 0.0)
    gl.glRectiv([46, 30], [34, 18])
    gl.glColor3f(0.5, 0.0, 1.0)
    gl.glRectsv(np.array([50, 18], dtype=np.int16), np.array([62, 30], dtype=np.int16))
    gl.glRectfv([1.0, 2.0], [3.0])
    gl.glGetError()
    gl.glPushMatrix()
    gl.glTranslatef(16.0, 48.0, 0.0)
    gl.glRotatef(30.0, 0.0, 0.0, 1.0)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glRectf(-8.0, -6.0, 8.0, 6.0)
    gl.glPopMatrix()
    gl.glColor3f(0.0, 0.5, 0.25)
    gl.glRecti(36, 38, 60, 60)
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def fs_push_pop_capability_groups(gl, glu, glut):
    """The enables each group owns besides GL_ENABLE_BIT: evaluator maps and GL_AUTO_NORMAL (GL_EVAL_BIT), texture targets and coordinate generation (GL_TEXTURE_BIT), multisampling (GL_MULTISAMPLE_BIT), clip planes, GL_NORMALIZE and GL_RESCALE_NORMAL (GL_TRANSFORM_BIT), polygon and line enables; each group pushed alone, its enables turned over, popped and read back with glIsEnabled, then the same with GL_ENABLE_BIT."""
    _setup(gl)
    groups = {
        "EVAL": ["MAP1_VERTEX_3", "MAP1_COLOR_4", "MAP2_VERTEX_4", "MAP2_TEXTURE_COORD_2", "AUTO_NORMAL"],
        "TEXTURE": ["TEXTURE_1D", "TEXTURE_2D", "TEXTURE_3D", "TEXTURE_GEN_S", "TEXTURE_GEN_Q"],
        "MULTISAMPLE": ["MULTISAMPLE", "SAMPLE_COVERAGE", "SAMPLE_ALPHA_TO_COVERAGE", "SAMPLE_ALPHA_TO_ONE"],
        "TRANSFORM": ["CLIP_PLANE0", "CLIP_PLANE5", "NORMALIZE", "RESCALE_NORMAL"],
        "POLYGON": ["CULL_FACE", "POLYGON_SMOOTH", "POLYGON_STIPPLE", "POLYGON_OFFSET_LINE"],
        "LINE": ["LINE_SMOOTH", "LINE_STIPPLE"],
        "POINT": ["POINT_SMOOTH"],
    }
    every = [cap for caps in groups.values() for cap in caps]
    for bit, caps in list(groups.items()) + [("ENABLE", every)]:
        gl.glPushAttrib(getattr(gl, f"GL_{bit}_BIT"))
        for cap in caps:       # all start disabled but GL_MULTISAMPLE
            (gl.glDisable if cap == "MULTISAMPLE" else gl.glEnable)(getattr(gl, "GL_" + cap))
        gl.glPopAttrib()
        for cap in every:
            gl.glIsEnabled(getattr(gl, "GL_" + cap))
    gl.glGetError()
    _mark(gl)
    gl.glGetError()
