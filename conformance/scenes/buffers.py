"""Framebuffer configurations, clears, the accumulation buffer and read-back of depth and stencil.

Each scene asks for the buffers it needs (`framebuffer=`); every engine's context gets the same.
Coordinates are window x/y (glOrtho(0, W, 0, H, -1, 1)). Stencil contents come from clears only
(scissored, through the write mask): stencil-writing fragments belong to the fragment stage.
"""
from __future__ import annotations

from . import scene
from .common import ramp_rectangle, rectangle, setup_window

FEATURE = "buffers"
W = H = 32

RED, GREEN, BLUE = (1.0, 0.2, 0.1), (0.1, 0.9, 0.2), (0.2, 0.3, 1.0)
YELLOW, CYAN = (1.0, 0.9, 0.1), (0.1, 0.8, 0.9)
GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8 = 0x84F9, 0x84FA
# every type glReadPixels takes for depth and stencil (GL_HALF_FLOAT included, which Mesa allows)
READ_TYPES = ("GL_UNSIGNED_BYTE", "GL_BYTE", "GL_UNSIGNED_SHORT", "GL_SHORT", "GL_UNSIGNED_INT",
              "GL_INT", "GL_FLOAT", "GL_HALF_FLOAT")


def _errors(gl):
    """glGetError, so each call's error is an output."""
    gl.glGetError()


def _scissor(gl, x, y, w, h):
    gl.glScissor(x, y, w, h)
    gl.glEnable(gl.GL_SCISSOR_TEST)


def _accum_frame(gl, x):
    """One frame of the motion blur: cleared, a ramp square at x and a fixed bar."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    ramp_rectangle(gl, x, 8.0, x + 10.0, 24.0, RED, YELLOW, along="y")
    rectangle(gl, gl.GL_QUADS, 2.0, 2.0, 30.0, 5.0, CYAN)


@scene(feature=FEATURE, width=W, height=H, framebuffer=dict(accum=16))
def accum_motion_blur(gl, glu, glut):
    """Motion blur: five frames of a moving square, the first glAccum(GL_LOAD), then each earlier
    sum faded with GL_MULT 0.6 and the new frame added with GL_ACCUM 0.4, glAccum(GL_RETURN, 1);
    Mesa's int16 accumulation arithmetic (truncating products) shows in every trail step."""
    setup_window(gl, W, H, (0.05, 0.05, 0.1, 1.0))
    for i, x in enumerate((2.0, 6.0, 10.0, 14.0, 18.0)):
        _accum_frame(gl, x)
        if i == 0:
            gl.glAccum(gl.GL_LOAD, 1.0)
        else:
            gl.glAccum(gl.GL_MULT, 0.6)
            gl.glAccum(gl.GL_ACCUM, 0.4)
    gl.glAccum(gl.GL_RETURN, 1.0)
    _errors(gl)
    gl.glGetIntegerv(gl.GL_ACCUM_RED_BITS)
    gl.glGetIntegerv(gl.GL_ACCUM_ALPHA_BITS)


@scene(feature=FEATURE, width=W, height=H, framebuffer=dict(accum=16))
def accum_values_beyond_unit(gl, glu, glut):
    """glAccum with values beyond [0, 1] in scissored bands (glAccum works in the scissor box):
    GL_LOAD 2 (0.6 * 2 wraps the int16 to negative: RETURN gives 0), GL_ADD -0.3 and 1.5 (a
    wrapping increment), GL_MULT -1 with GL_RETURN -1, GL_RETURN 1.7 clamping; glClearAccum
    clamped to [-1, 1] (NaN to -1) and read back in two forms; a partial colour mask on RETURN."""
    setup_window(gl, W, H, (0.0, 0.0, 0.0, 1.0))
    gl.glClearAccum(0.25, -2.0, 3.0, float("nan"))
    gl.glGetFloatv(gl.GL_ACCUM_CLEAR_VALUE)
    gl.glGetIntegerv(gl.GL_ACCUM_CLEAR_VALUE)
    gl.glClear(gl.GL_ACCUM_BUFFER_BIT)
    ramp_rectangle(gl, 0.0, 0.0, 32.0, 32.0, (0.0, 0.3, 0.6), (1.0, 0.7, 0.2), along="x")
    bands = (
        ((gl.GL_LOAD, 2.0), (gl.GL_RETURN, 1.0)),
        ((gl.GL_LOAD, 1.0), (gl.GL_ADD, -0.3), (gl.GL_RETURN, 1.0)),
        ((gl.GL_LOAD, 0.5), (gl.GL_ADD, 1.5), (gl.GL_RETURN, 1.0)),
        ((gl.GL_LOAD, 0.7), (gl.GL_MULT, -1.0), (gl.GL_RETURN, -1.0)),
        ((gl.GL_LOAD, 0.5), (gl.GL_RETURN, 1.7)),
        ((gl.GL_RETURN, 1.0),),           # the clear value, as cleared
    )
    for k, ops in enumerate(bands):
        _scissor(gl, 0, 5 * k, W, 5)
        for op, value in ops:
            gl.glAccum(op, value)
    _scissor(gl, 0, 30, W, 2)
    gl.glAccum(gl.GL_LOAD, 1.0)
    gl.glClearColor(0.5, 0.5, 0.5, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glColorMask(gl.GL_TRUE, gl.GL_FALSE, gl.GL_TRUE, gl.GL_TRUE)
    gl.glAccum(gl.GL_RETURN, 1.0)
    gl.glColorMask(gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE)
    gl.glDisable(gl.GL_SCISSOR_TEST)
    _errors(gl)


@scene(feature=FEATURE, width=W, height=H)
def accum_errors(gl, glu, glut):
    """glAccum errors as Mesa gives them: without an accumulation buffer GL_INVALID_OPERATION,
    a bad op GL_INVALID_ENUM (checked first), glAccum and glClearAccum between glBegin and glEnd
    GL_INVALID_OPERATION; clearing the missing buffer is no error; GL_ACCUM_*_BITS are 0."""
    setup_window(gl, W, H, (0.1, 0.1, 0.1, 1.0))
    gl.glAccum(gl.GL_ACCUM, 1.0)
    _errors(gl)
    gl.glAccum(gl.GL_RETURN, 1.0)
    _errors(gl)
    gl.glAccum(0x0105, 1.0)
    _errors(gl)
    gl.glClearAccum(0.5, 0.5, 0.5, 0.5)
    gl.glClear(gl.GL_ACCUM_BUFFER_BIT | gl.GL_COLOR_BUFFER_BIT)
    _errors(gl)
    gl.glGetIntegerv(gl.GL_ACCUM_RED_BITS)
    gl.glGetFloatv(gl.GL_ACCUM_CLEAR_VALUE)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glAccum(gl.GL_LOAD, 1.0)
    gl.glClearAccum(1.0, 1.0, 1.0, 1.0)
    gl.glEnd()
    _errors(gl)
    gl.glGetFloatv(gl.GL_ACCUM_CLEAR_VALUE)


@scene(feature=FEATURE, width=W, height=H, framebuffer=dict(accum=16))
def accum_errors_with_buffer(gl, glu, glut):
    """With an accumulation buffer: a bad op is still GL_INVALID_ENUM, glAccum inside
    glBegin/glEnd GL_INVALID_OPERATION, and a scissored GL_ACCUM_BUFFER_BIT clear changes only the
    box (seen through GL_RETURN)."""
    setup_window(gl, W, H, (0.3, 0.6, 0.9, 1.0))
    gl.glAccum(0x0105, 1.0)
    _errors(gl)
    gl.glBegin(gl.GL_POINTS)
    gl.glAccum(gl.GL_RETURN, 1.0)
    gl.glEnd()
    _errors(gl)
    gl.glAccum(gl.GL_LOAD, 1.0)
    gl.glClearAccum(1.0, 0.0, 0.5, 1.0)
    _scissor(gl, 8, 4, 12, 20)
    gl.glClear(gl.GL_ACCUM_BUFFER_BIT)
    gl.glDisable(gl.GL_SCISSOR_TEST)
    gl.glAccum(gl.GL_RETURN, 0.8)
    _errors(gl)


def _overlapping_squares(gl):
    """Depth test on (GL_LESS): a near square, then a far one over it, then a far bar."""
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_LESS)
    rectangle(gl, gl.GL_QUADS, 4.0, 4.0, 20.0, 20.0, RED, -0.5)
    rectangle(gl, gl.GL_QUADS, 12.0, 12.0, 28.0, 28.0, GREEN, 0.5)
    ramp_rectangle(gl, 2.0, 14.0, 30.0, 18.0, BLUE, YELLOW, 0.9, 0.9, along="x")


@scene(feature=FEATURE, width=W, height=H, framebuffer=dict(depth=0))
def no_depth_buffer(gl, glu, glut):
    """A context without a depth buffer: with GL_DEPTH_TEST on every fragment passes, so the far
    squares drawn later cover the near one (as with the test off); glIsEnabled still says on,
    GL_DEPTH_BITS is 0, a depth clear does nothing and reading depth is GL_INVALID_OPERATION."""
    setup_window(gl, W, H, (0.0, 0.0, 0.0, 1.0))
    _overlapping_squares(gl)
    gl.glIsEnabled(gl.GL_DEPTH_TEST)
    gl.glGetIntegerv(gl.GL_DEPTH_BITS)
    gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
    _errors(gl)
    gl.glReadPixels(0, 0, 2, 2, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT)
    _errors(gl)
    gl.glReadPixels(0, 0, 2, 2, gl.GL_DEPTH_COMPONENT, gl.GL_UNSIGNED_SHORT_5_6_5)
    _errors(gl)
    gl.glReadPixels(0, 0, 2, 2, gl.GL_DEPTH_COMPONENT, gl.GL_DOUBLE)
    _errors(gl)


@scene(feature=FEATURE, width=W, height=H)
def with_depth_buffer(gl, glu, glut):
    """The same squares with the default 24-bit depth buffer: the near square stays in front
    (the counterpart of no_depth_buffer)."""
    setup_window(gl, W, H, (0.0, 0.0, 0.0, 1.0))
    _overlapping_squares(gl)
    gl.glGetIntegerv(gl.GL_DEPTH_BITS)


@scene(feature=FEATURE, width=W, height=H, framebuffer=dict(stencil=0))
def no_stencil_buffer(gl, glu, glut):
    """A context without a stencil buffer: GL_STENCIL_BITS 0, the stencil reference reads back
    clamped to 0, a stencil clear does nothing, reading stencil is GL_INVALID_OPERATION (even
    with GL_DOUBLE, GL_INVALID_ENUM where the buffer exists), and drawing with GL_STENCIL_TEST on
    passes."""
    setup_window(gl, W, H, (0.2, 0.2, 0.2, 1.0), depth_test=True, depth_func=gl.GL_LESS)
    gl.glGetIntegerv(gl.GL_STENCIL_BITS)
    gl.glStencilFunc(gl.GL_EQUAL, 5, 0xFF)
    gl.glGetIntegerv(gl.GL_STENCIL_REF)
    gl.glClearStencil(3)
    gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
    _errors(gl)
    gl.glReadPixels(0, 0, 2, 2, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE)
    _errors(gl)
    gl.glReadPixels(0, 0, 2, 2, gl.GL_STENCIL_INDEX, gl.GL_DOUBLE)
    _errors(gl)
    gl.glEnable(gl.GL_STENCIL_TEST)
    rectangle(gl, gl.GL_QUADS, 4.0, 4.0, 28.0, 28.0, CYAN, 0.0)
    gl.glDisable(gl.GL_STENCIL_TEST)


@scene(feature=FEATURE, width=W, height=H, framebuffer=dict(alpha=0))
def no_alpha_buffer(gl, glu, glut):
    """A context without alpha: GL_ALPHA_BITS 0; the clear's alpha (0.3) and a drawn colour's
    (0.5) are not stored, so glReadPixels gives alpha 1 (255, 1.0) in every format that has it.
    Mesa's reference here is EGL's XRGB8888 config (OSMesa's RGB formats draw wrong)."""
    setup_window(gl, W, H, (0.2, 0.4, 0.6, 0.3))
    gl.glGetIntegerv(gl.GL_ALPHA_BITS)
    gl.glColor4f(0.9, 0.5, 0.1, 0.5)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex2f(4.0, 4.0)
    gl.glVertex2f(28.0, 6.0)
    gl.glVertex2f(14.0, 28.0)
    gl.glEnd()
    gl.glReadPixels(0, 0, 2, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    gl.glReadPixels(14, 12, 2, 1, gl.GL_RGBA, gl.GL_FLOAT)
    gl.glReadPixels(14, 12, 2, 1, gl.GL_ALPHA, gl.GL_UNSIGNED_SHORT)
    gl.glReadPixels(0, 0, 2, 1, gl.GL_LUMINANCE_ALPHA, gl.GL_FLOAT)
    gl.glReadPixels(14, 12, 1, 1, gl.GL_BGRA, gl.GL_UNSIGNED_INT_8_8_8_8)
    _errors(gl)


@scene(feature=FEATURE, width=W, height=H)
def scissored_masked_clears(gl, glu, glut):
    """Clears cut by the scissor box (partly outside the window, and empty) and through the colour
    mask: a red-only and a green+alpha clear over a blue one; a scissored depth clear to 0.25
    that a GL_LESS square drawn at 0.5 shows (and the final depth shows); a depth clear with
    glDepthMask off changes nothing."""
    setup_window(gl, W, H, (0.0, 0.0, 0.6, 1.0), unmask_depth=True)
    _scissor(gl, 20, 20, 40, 40)
    gl.glClearColor(1.0, 1.0, 1.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    _scissor(gl, 2, 2, 12, 10)
    gl.glColorMask(gl.GL_TRUE, gl.GL_FALSE, gl.GL_FALSE, gl.GL_FALSE)
    gl.glClearColor(0.9, 0.9, 0.9, 0.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    _scissor(gl, 8, 6, 10, 12)
    gl.glColorMask(gl.GL_FALSE, gl.GL_TRUE, gl.GL_FALSE, gl.GL_TRUE)
    gl.glClearColor(0.2, 0.7, 0.9, 0.4)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glColorMask(gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE)
    _scissor(gl, 5, 5, 0, 10)
    gl.glClearColor(1.0, 0.0, 1.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    _scissor(gl, 4, 18, 14, 10)
    gl.glClearDepth(0.25)
    gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
    _scissor(gl, 22, 2, 8, 8)
    gl.glDepthMask(gl.GL_FALSE)
    gl.glClearDepth(0.0)
    gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
    gl.glDepthMask(gl.GL_TRUE)
    gl.glDisable(gl.GL_SCISSOR_TEST)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_LESS)
    rectangle(gl, gl.GL_QUADS, 2.0, 14.0, 30.0, 30.0, YELLOW, 0.0)
    rectangle(gl, gl.GL_QUADS, 20.0, 0.0, 32.0, 12.0, GREEN, 0.0)
    _errors(gl)


@scene(feature=FEATURE, width=W, height=H)
def stencil_clears_read_back(gl, glu, glut):
    """Stencil contents made by clears: the whole buffer to 0x5A, a scissored clear to 0xC3
    through write mask 0x0F, another to 0xFF through 0xF0, read back over the edges of both boxes
    in every type (GL_BYTE keeps 7 bits); a region partly outside the window reads zeros there;
    GL_DEPTH_STENCIL is refused by PyOpenGL itself."""
    setup_window(gl, W, H, (0.1, 0.1, 0.1, 1.0))
    gl.glClearStencil(0x5A)
    gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
    _scissor(gl, 4, 4, 8, 8)
    gl.glStencilMask(0x0F)
    gl.glClearStencil(0xC3)
    gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
    _scissor(gl, 9, 2, 6, 4)
    gl.glStencilMask(0xF0)
    gl.glClearStencil(0xFF)
    gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
    gl.glStencilMask(0xFF)
    gl.glDisable(gl.GL_SCISSOR_TEST)
    for name in READ_TYPES:
        gl.glReadPixels(2, 1, 14, 5, gl.GL_STENCIL_INDEX, getattr(gl, name))
        _errors(gl)
    gl.glReadPixels(30, 30, 4, 3, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE)
    gl.glReadPixels(0, 0, 2, 2, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_SHORT_5_6_5)
    _errors(gl)
    gl.glReadPixels(0, 0, 2, 2, gl.GL_STENCIL_INDEX, gl.GL_DOUBLE)
    _errors(gl)
    # GL_DEPTH_STENCIL and its types: PyOpenGL 3.1.10 knows neither (ValueError, KeyError)
    gl.glReadPixels(0, 0, 2, 2, GL_DEPTH_STENCIL, gl.GL_UNSIGNED_BYTE)
    gl.glReadPixels(0, 0, 2, 2, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8)
    gl.glReadPixels(0, 0, 2, 2, gl.GL_STENCIL_INDEX, GL_UNSIGNED_INT_24_8)
    _errors(gl)


@scene(feature=FEATURE, width=W, height=H)
def depth_read_back_types(gl, glu, glut):
    """Depth read back in every type: scissored depth clears to 0, 0.3, 0.5 and 1 and a depth
    ramp drawn across them, read over a strip that crosses them all (and past the window's
    edge); a packed type is GL_INVALID_OPERATION, GL_DOUBLE GL_INVALID_ENUM."""
    setup_window(gl, W, H, (0.0, 0.0, 0.0, 1.0), unmask_depth=True)
    for k, depth in enumerate((0.0, 0.3, 0.5, 1.0)):
        _scissor(gl, 8 * k, 0, 8, 16)
        gl.glClearDepth(depth)
        gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
    gl.glDisable(gl.GL_SCISSOR_TEST)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_ALWAYS)
    ramp_rectangle(gl, 0.0, 16.0, 32.0, 32.0, RED, BLUE, 0.99, -0.99, along="x")
    for name in READ_TYPES:
        gl.glReadPixels(1, 14, 31, 4, gl.GL_DEPTH_COMPONENT, getattr(gl, name))
        _errors(gl)
    gl.glReadPixels(30, 0, 4, 2, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT)
    gl.glReadPixels(0, 0, 2, 2, gl.GL_DEPTH_COMPONENT, gl.GL_UNSIGNED_SHORT_5_6_5)
    _errors(gl)
    gl.glReadPixels(0, 0, 2, 2, gl.GL_DEPTH_COMPONENT, gl.GL_DOUBLE)
    _errors(gl)


@scene(feature=FEATURE, width=W, height=H)
def read_back_pixel_transfer(gl, glu, glut):
    """glPixelTransfer on depth and stencil read-back: depth scale and bias (beyond [0, 1], so
    the result clamps; GL_UNSIGNED_INT takes Mesa's float path then), index shift (both ways)
    and offset on stencil, cut to its 8 bits, GL_MAP_STENCIL with the initial map; glGet of what
    was set; a pname that is not a
    transfer parameter is GL_INVALID_ENUM, glPixelTransferf inside glBegin/glEnd
    GL_INVALID_OPERATION."""
    setup_window(gl, W, H, (0.0, 0.0, 0.0, 1.0), unmask_depth=True)
    gl.glClearStencil(0xA5)
    gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_ALWAYS)
    ramp_rectangle(gl, 0.0, 0.0, 32.0, 32.0, RED, BLUE, 0.9, -0.9, along="x")
    for scale, bias in ((2.0, 0.1), (-1.0, 0.5), (0.5, -0.25)):
        gl.glPixelTransferf(gl.GL_DEPTH_SCALE, scale)
        gl.glPixelTransferf(gl.GL_DEPTH_BIAS, bias)
        for name in ("GL_FLOAT", "GL_UNSIGNED_INT", "GL_UNSIGNED_SHORT", "GL_UNSIGNED_BYTE", "GL_INT"):
            gl.glReadPixels(0, 4, 32, 1, gl.GL_DEPTH_COMPONENT, getattr(gl, name))
    gl.glGetFloatv(gl.GL_DEPTH_SCALE)
    gl.glGetDoublev(gl.GL_DEPTH_BIAS)
    gl.glPixelTransferf(gl.GL_DEPTH_SCALE, 1.0)
    gl.glPixelTransferf(gl.GL_DEPTH_BIAS, 0.0)
    for shift, offset in ((2, 3), (-3, -30), (0, 100)):
        gl.glPixelTransferi(gl.GL_INDEX_SHIFT, shift)
        gl.glPixelTransferi(gl.GL_INDEX_OFFSET, offset)
        for name in ("GL_UNSIGNED_BYTE", "GL_BYTE", "GL_INT", "GL_FLOAT"):
            gl.glReadPixels(0, 0, 2, 1, gl.GL_STENCIL_INDEX, getattr(gl, name))
    gl.glPixelTransferi(gl.GL_MAP_STENCIL, 1)    # the initial map: every index 0
    gl.glReadPixels(0, 0, 2, 1, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE)
    gl.glPixelTransferi(gl.GL_MAP_STENCIL, 0)
    gl.glPixelTransferf(gl.GL_INDEX_SHIFT, 1.7)
    gl.glGetIntegerv(gl.GL_INDEX_SHIFT)
    gl.glGetIntegerv(gl.GL_INDEX_OFFSET)
    gl.glPixelTransferi(gl.GL_INDEX_SHIFT, 0)
    gl.glPixelTransferi(gl.GL_INDEX_OFFSET, 0)
    _errors(gl)
    gl.glPixelTransferf(gl.GL_ZOOM_X, 2.0)
    _errors(gl)
    gl.glBegin(gl.GL_POINTS)
    gl.glPixelTransferf(gl.GL_DEPTH_SCALE, 3.0)
    gl.glEnd()
    _errors(gl)
    gl.glGetFloatv(gl.GL_DEPTH_SCALE)


@scene(feature=FEATURE, width=W, height=H)
def masked_clear_rounding(gl, glu, glut):
    """The clear colour's conversion with and without a partial colour mask: 32 scissored
    columns cleared to values at and 1e-4 either side of rounding points (k + 0.5) / 255, the
    bottom half with every channel written, the top half with green masked off (Mesa clears a
    partly masked buffer another way than a whole one)."""
    setup_window(gl, W, H, (0.0, 0.5, 0.0, 1.0))
    for k in range(W):
        value = (8 * k + 0.5) / 255.0 + (k % 3 - 1) * 1e-4
        _scissor(gl, k, 0, 1, 16)
        gl.glClearColor(value, 1.0 - value, value * 0.5, 1.0 - 0.5 * value)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        _scissor(gl, k, 16, 1, 16)
        gl.glColorMask(gl.GL_TRUE, gl.GL_FALSE, gl.GL_TRUE, gl.GL_TRUE)
        gl.glClearColor(value, 1.0 - value, value * 0.5, 1.0 - 0.5 * value)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glColorMask(gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE)
    gl.glDisable(gl.GL_SCISSOR_TEST)
    gl.glReadPixels(0, 0, W, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    gl.glReadPixels(0, 20, W, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)


@scene(feature=FEATURE, width=W, height=H)
def read_back_colour_transfer(gl, glu, glut):
    """glPixelTransfer's colour scales and biases on colour read-back, through Mesa's float
    path: 32 columns of exact colours (scissored clears) read with four scale/bias sets, ties at
    half units included, in unsigned and signed types, GL_FLOAT (unclamped), luminance (from the
    clamped components) and packed types (8-bit fields round half to even, narrower ones half
    up); GL_MAP_COLOR with the initial maps."""
    setup_window(gl, W, H, (0.0, 0.0, 0.0, 1.0))
    for k in range(W):
        _scissor(gl, k, 0, 1, H)
        gl.glClearColor(8 * k / 255.0, 1.0 - 8 * k / 255.0, 4 * k / 255.0, 200 / 255.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glDisable(gl.GL_SCISSOR_TEST)
    reads = (("GL_RGBA", "GL_UNSIGNED_BYTE"), ("GL_RGBA", "GL_SHORT"), ("GL_RGBA", "GL_FLOAT"),
             ("GL_RGBA", "GL_UNSIGNED_INT"), ("GL_LUMINANCE_ALPHA", "GL_UNSIGNED_BYTE"),
             ("GL_RGBA", "GL_UNSIGNED_SHORT_4_4_4_4"), ("GL_BGRA", "GL_UNSIGNED_INT_8_8_8_8_REV"),
             ("GL_RGBA", "GL_UNSIGNED_INT_10_10_10_2"), ("GL_RGB", "GL_UNSIGNED_SHORT_5_6_5"))
    sets = ((0.5, 0.1, 1.0, 0.0, 2.0, -0.3), (1.7, -0.2, 0.3, 0.33, 1.0, 0.0),
            (1.0, 0.5 / 255.0, 1.0, -0.5 / 255.0, 0.25, 0.0), (-1.0, 1.0, 0.5, 0.5 / 255.0, 1.0, 0.0))
    for red_scale, red_bias, green_scale, green_bias, alpha_scale, alpha_bias in sets:
        gl.glPixelTransferf(gl.GL_RED_SCALE, red_scale)
        gl.glPixelTransferf(gl.GL_RED_BIAS, red_bias)
        gl.glPixelTransferf(gl.GL_GREEN_SCALE, green_scale)
        gl.glPixelTransferf(gl.GL_GREEN_BIAS, green_bias)
        gl.glPixelTransferf(gl.GL_ALPHA_SCALE, alpha_scale)
        gl.glPixelTransferf(gl.GL_ALPHA_BIAS, alpha_bias)
        for format_, type_ in reads:
            gl.glReadPixels(0, 3, W, 1, getattr(gl, format_), getattr(gl, type_))
    gl.glGetFloatv(gl.GL_RED_BIAS)
    gl.glGetIntegerv(gl.GL_ALPHA_SCALE)
    gl.glPixelTransferi(gl.GL_MAP_COLOR, 1)      # the initial maps: every channel 0
    gl.glReadPixels(0, 3, 4, 1, gl.GL_RGBA, gl.GL_FLOAT)
    gl.glReadPixels(0, 3, 4, 1, gl.GL_LUMINANCE, gl.GL_UNSIGNED_BYTE)
    gl.glGetBooleanv(gl.GL_MAP_COLOR)
    gl.glPixelTransferi(gl.GL_MAP_COLOR, 0)
    for pname in ("GL_RED_SCALE", "GL_GREEN_SCALE", "GL_ALPHA_SCALE"):
        gl.glPixelTransferf(getattr(gl, pname), 1.0)
    for pname in ("GL_RED_BIAS", "GL_GREEN_BIAS", "GL_ALPHA_BIAS"):
        gl.glPixelTransferf(getattr(gl, pname), 0.0)
    _errors(gl)


@scene(feature=FEATURE, width=W, height=H, framebuffer=dict(depth=0, stencil=0))
def no_depth_no_stencil(gl, glu, glut):
    """A context with colour only (llvmpipe may take its "linear" rasterizer here): a smooth
    triangle and a flat quad, with the depth test on (it passes)."""
    setup_window(gl, W, H, (0.1, 0.1, 0.1, 1.0), depth_test=True, depth_func=gl.GL_LESS)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(*RED)
    gl.glVertex3f(2.0, 3.0, 0.5)
    gl.glColor3f(*GREEN)
    gl.glVertex3f(29.0, 7.0, -0.5)
    gl.glColor3f(*BLUE)
    gl.glVertex3f(11.0, 30.0, 0.0)
    gl.glEnd()
    rectangle(gl, gl.GL_QUADS, 16.0, 2.0, 30.0, 12.0, YELLOW, 0.9)
    gl.glGetIntegerv(gl.GL_DEPTH_BITS)
    gl.glGetIntegerv(gl.GL_STENCIL_BITS)


# glDrawBuffer / glReadBuffer: Mesa's OSMesa framebuffer has one colour buffer, front and back
DRAW_READ_VALUES = (0x0000, 0x0400, 0x0401, 0x0402, 0x0403, 0x0404, 0x0405, 0x0406, 0x0407, 0x0408,
                    0x0409, 0x040C, 0x040D, 0x8CE0, 0x8CFF, 0x1234, 0x1702)


@scene(feature=FEATURE, width=W, height=H)
def draw_buffer_none_and_back(gl, glu, glut):
    """glDrawBuffer: GL_NONE writes no colour (a clear, a triangle and a glDrawPixels drawn under
    it leave the red background; depth is still written, so a later green square behind it is
    hidden), GL_BACK and GL_FRONT_AND_BACK draw into the one colour buffer (the blue and yellow
    squares); the draw and read buffer as queried after each of the values OpenGL names (the
    right and auxiliary buffers and colour attachments: GL_INVALID_OPERATION; others
    GL_INVALID_ENUM); glReadBuffer(GL_NONE) makes colour reads GL_INVALID_OPERATION (glReadPixels,
    glCopyPixels, glCopyTexSubImage), depth reads not; in a display list both calls compile; GL_COLOR_BUFFER_BIT and GL_PIXEL_MODE_BIT restore
    them."""
    setup_window(gl, W, H, (*RED, 1.0), depth_test=True)
    gl.glDrawBuffer(gl.GL_NONE)
    gl.glClearColor(*CYAN, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    rectangle(gl, gl.GL_QUADS, 2, 2, 14, 14, YELLOW, z=0.5)
    gl.glRasterPos2i(20, 2)
    gl.glDrawPixels(4, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes([0, 255, 0, 255] * 16))
    gl.glDrawBuffer(gl.GL_BACK)
    rectangle(gl, gl.GL_QUADS, 4, 4, 12, 12, GREEN, z=-0.5)    # behind the unseen square: hidden
    rectangle(gl, gl.GL_QUADS, 18, 18, 30, 30, BLUE)
    gl.glDrawBuffer(gl.GL_FRONT_AND_BACK)
    rectangle(gl, gl.GL_QUADS, 22, 8, 30, 14, YELLOW)
    for call, query in (("glDrawBuffer", gl.GL_DRAW_BUFFER), ("glReadBuffer", gl.GL_READ_BUFFER)):
        for value in DRAW_READ_VALUES:
            getattr(gl, call)(value)
            _errors(gl)
            gl.glGetIntegerv(query)
        getattr(gl, call)(gl.GL_FRONT)
    gl.glReadBuffer(gl.GL_NONE)
    gl.glReadPixels(0, 0, 2, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    _errors(gl)
    gl.glReadPixels(0, 0, 2, 2, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT)
    _errors(gl)
    gl.glCopyPixels(0, 0, 2, 2, gl.GL_COLOR)
    _errors(gl)
    # (glCopyTexImage here would crash Mesa 22.3: tests/test_mesa_deviations.py)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 4, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(64))
    gl.glCopyTexSubImage2D(gl.GL_TEXTURE_2D, 0, 0, 0, 0, 0, 2, 2)
    _errors(gl)
    gl.glReadBuffer(gl.GL_BACK)
    gl.glReadPixels(20, 20, 2, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glDrawBuffer(gl.GL_NONE)
    gl.glReadBuffer(gl.GL_NONE)
    gl.glEndList()
    gl.glGetIntegerv(gl.GL_DRAW_BUFFER)
    gl.glGetIntegerv(gl.GL_READ_BUFFER)
    gl.glPushAttrib(gl.GL_COLOR_BUFFER_BIT | gl.GL_PIXEL_MODE_BIT)
    gl.glCallList(1)
    gl.glGetIntegerv(gl.GL_DRAW_BUFFER)
    gl.glGetIntegerv(gl.GL_READ_BUFFER)
    gl.glPopAttrib()
    gl.glGetIntegerv(gl.GL_DRAW_BUFFER)
    gl.glGetIntegerv(gl.GL_READ_BUFFER)
    gl.glBegin(gl.GL_POINTS)
    gl.glDrawBuffer(gl.GL_NONE)
    gl.glEnd()
    _errors(gl)
