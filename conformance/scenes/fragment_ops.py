"""Per-fragment operations: scissor, alpha test, stencil, colour mask, dither, logic ops, and the
stencil and depth tests together.

Coordinates are window x/y (glOrtho(0, W, 0, H, -1, 1)). Stencil values cannot be read back by
the comparison, so the stencil scenes end by showing them: `_show_stencil` paints every pixel whose
stencil value equals one of a list of values in that value's colour (GL_EQUAL tests, stencil
unchanged), and a value not in the list leaves the pixel as it was.
"""
from __future__ import annotations

from . import scene
from .common import rectangle, setup_window
from .stipple import CHECKER_4

FEATURE = "fragment_ops"
BLACK = (0.0, 0.0, 0.0, 1.0)
NAVY = (0.05, 0.05, 0.2, 1.0)


def _window(gl, w, h, background=BLACK, stencil=0, depth_test=False):
    """setup_window, and the stencil buffer cleared to `stencil`."""
    setup_window(gl, w, h, background, depth_test=depth_test, depth_func=gl.GL_LESS, unmask_depth=True)
    gl.glClearStencil(stencil)
    gl.glClear(gl.GL_STENCIL_BUFFER_BIT)


def _show_stencil(gl, x0, y0, x1, y1, value_colours):
    """Over x0..x1 x y0..y1 paint the pixels whose stencil equals each value in its colour; depth test off."""
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
    for value, colour in value_colours:
        gl.glStencilFunc(gl.GL_EQUAL, value, 0xFF)
        rectangle(gl, gl.GL_QUADS, x0, y0, x1, y1, colour)
    gl.glDisable(gl.GL_STENCIL_TEST)


# ---------------------------------------------------------------------------------------------
# scissor

def _scissored_shapes(gl, colour):
    """A big triangle, three lines (one 3 wide) and a row of size-4 points over the whole window."""
    gl.glColor3f(*colour)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex2f(1.3, 1.3)
    gl.glVertex2f(62.7, 8.3)
    gl.glVertex2f(20.3, 62.7)
    gl.glEnd()
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glBegin(gl.GL_LINES)
    for y in (20.5, 40.5):
        gl.glVertex2f(0.5, y)
        gl.glVertex2f(63.5, y + 10.0)
    gl.glEnd()
    gl.glLineWidth(3.0)
    gl.glBegin(gl.GL_LINES)
    gl.glVertex2f(50.5, 0.5)
    gl.glVertex2f(50.5, 63.5)
    gl.glEnd()
    gl.glLineWidth(1.0)
    gl.glPointSize(4.0)
    gl.glColor3f(1.0, 1.0, 0.0)
    gl.glBegin(gl.GL_POINTS)
    for x in range(4, 64, 8):
        gl.glVertex2f(float(x), 56.0)
    gl.glEnd()
    gl.glPointSize(1.0)


@scene(feature=FEATURE, width=64, height=64)
def scissor_cuts_primitives(gl, glu, glut):
    """GL_SCISSOR_TEST cutting a triangle, lines (1 and 3 wide) and size-4 points: first with the box (-8, 30, 40, 50) reaching out of the window at the left and top (red triangle), then with (36, -4, 20, 40) out at the bottom (blue), then a zero-size box (nothing drawn). The box, the enable and a negative width (GL_INVALID_VALUE, box kept) are queried."""
    _window(gl, 64, 64)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(-8, 30, 40, 50)
    _scissored_shapes(gl, (0.9, 0.2, 0.2))
    gl.glScissor(36, -4, 20, 40)
    _scissored_shapes(gl, (0.2, 0.4, 1.0))
    gl.glScissor(10, 10, -1, 5)
    gl.glGetError()
    gl.glGetIntegerv(gl.GL_SCISSOR_BOX)
    gl.glScissor(20, 20, 0, 0)
    _scissored_shapes(gl, (0.2, 0.9, 0.2))
    gl.glIsEnabled(gl.GL_SCISSOR_TEST)
    gl.glDisable(gl.GL_SCISSOR_TEST)


@scene(feature=FEATURE, width=64, height=64)
def scissor_clear(gl, glu, glut):
    """glClear honours the scissor box: colour and depth cleared to grey and 0.0 inside (8, 8, 30, 24) only; then a full-window green quad at depth 0.5 with GL_LESS shows through only outside the box (depth 0 inside rejects it). With the scissor test off again a glClear reaches everything it covers."""
    _window(gl, 64, 64, depth_test=True)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(8, 8, 30, 24)
    gl.glClearColor(0.5, 0.5, 0.5, 1.0)
    gl.glClearDepth(0.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glDisable(gl.GL_SCISSOR_TEST)
    rectangle(gl, gl.GL_QUADS, 0.0, 0.0, 64.0, 64.0, (0.2, 0.8, 0.3), 0.0)
    gl.glScissor(40, 40, 20, 20)        # the box changes, the test stays off: the clear is whole
    gl.glClearDepth(1.0)
    gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
    rectangle(gl, gl.GL_QUADS, 4.0, 36.0, 60.0, 60.0, (0.9, 0.3, 0.9), 0.2)


# ---------------------------------------------------------------------------------------------
# alpha test

def _alpha_ramp(gl, x0, y0, x1, y1, rgb):
    """A smooth quad of colour `rgb` whose alpha runs from 0 at x0 to 1 at x1."""
    gl.glBegin(gl.GL_QUADS)
    gl.glColor4f(*rgb, 0.0)
    gl.glVertex2f(x0, y0)
    gl.glColor4f(*rgb, 1.0)
    gl.glVertex2f(x1, y0)
    gl.glVertex2f(x1, y1)
    gl.glColor4f(*rgb, 0.0)
    gl.glVertex2f(x0, y1)
    gl.glEnd()


def _alpha_rows(gl, ref):
    """Eight rows of 8 px, one per function (NEVER ... ALWAYS, bottom to top), each tested against
    `ref`: a smooth ramp of alpha 0 -> 1 over x 0..64, then flat cells of alpha 0, 0.25, 0.5, 1."""
    _window(gl, 96, 64, NAVY)
    gl.glEnable(gl.GL_ALPHA_TEST)
    functions = (gl.GL_NEVER, gl.GL_LESS, gl.GL_EQUAL, gl.GL_LEQUAL,
                 gl.GL_GREATER, gl.GL_NOTEQUAL, gl.GL_GEQUAL, gl.GL_ALWAYS)
    for row, func in enumerate(functions):
        gl.glAlphaFunc(func, ref)
        y0, y1 = 8.0 * row + 1.0, 8.0 * row + 7.0
        gl.glShadeModel(gl.GL_SMOOTH)
        _alpha_ramp(gl, 0.0, y0, 64.0, y1, (1.0, 0.6, 0.2))
        gl.glShadeModel(gl.GL_FLAT)
        for k, alpha in enumerate((0.0, 0.25, 0.5, 1.0)):
            gl.glColor4f(0.3, 0.9, 1.0, alpha)
            rectangle(gl, gl.GL_QUADS, 64.0 + 8.0 * k, y0, 71.0 + 8.0 * k, y1)
    gl.glGetFloatv(gl.GL_ALPHA_TEST_REF)
    gl.glGetIntegerv(gl.GL_ALPHA_TEST_FUNC)
    gl.glDisable(gl.GL_ALPHA_TEST)


@scene(feature=FEATURE, width=96, height=64)
def alpha_test_ref_0(gl, glu, glut):
    """glAlphaFunc with reference 0, rows bottom to top NEVER, LESS, EQUAL, LEQUAL, GREATER, NOTEQUAL, GEQUAL, ALWAYS, over an alpha ramp (left) and flat alpha 0, 0.25, 0.5, 1 cells (right): LESS passes nothing, EQUAL and LEQUAL only alpha 0, GREATER and NOTEQUAL all but alpha 0."""
    _alpha_rows(gl, 0.0)


@scene(feature=FEATURE, width=96, height=64)
def alpha_test_ref_half(gl, glu, glut):
    """glAlphaFunc with reference 0.5 in the eight functions (rows as in alpha_test_ref_0): the ramp is cut at its middle; EQUAL passes the alpha 0.5 cell only."""
    _alpha_rows(gl, 0.5)


@scene(feature=FEATURE, width=96, height=64)
def alpha_test_ref_1(gl, glu, glut):
    """glAlphaFunc with reference 1 in the eight functions: GREATER passes nothing, EQUAL and GEQUAL only the flat alpha 1 cell (the ramp stays below 1 at every pixel centre), LESS and NOTEQUAL all the rest."""
    _alpha_rows(gl, 1.0)


@scene(feature=FEATURE, width=96, height=64)
def alpha_test_ref_clamped(gl, glu, glut):
    """glAlphaFunc with reference 1.7 (clamped to 1; the stored reference is queried): on llvmpipe the same picture as reference 1. softpipe compares with the unclamped 1.7 (its EQUAL and GEQUAL rows pass nothing, LESS and NOTEQUAL everything): it differs from llvmpipe here by design."""
    _alpha_rows(gl, 1.7)


@scene(feature=FEATURE, width=96, height=64)
def alpha_test_ref_0_3(gl, glu, glut):
    """glAlphaFunc with reference 0.3 (no flat cell equals it): the ramp is cut at 30 percent of its width (19 of 64 columns below), EQUAL passes nothing, the cells split between 0.25 and 0.5."""
    _alpha_rows(gl, 0.3)


# ---------------------------------------------------------------------------------------------
# stencil

def _square(gl, cx, cy, half, colour, z=None):
    """An axis-aligned square of half-size `half` around (cx, cy)."""
    rectangle(gl, gl.GL_QUADS, cx - half, cy - half, cx + half, cy + half, colour, z)


def _diamond(gl, cx, cy, r, colour):
    """A diamond (a square turned 45 degrees) of radius r around (cx, cy), as a GL_POLYGON."""
    gl.glColor3f(*colour)
    gl.glBegin(gl.GL_POLYGON)
    for dx, dy in ((0.0, -r), (r, 0.0), (0.0, r), (-r, 0.0)):
        gl.glVertex2f(cx + dx, cy + dy)
    gl.glEnd()


@scene(feature=FEATURE, width=64, height=64)
def stencil_outline(gl, glu, glut):
    """Stencil outlining: two diamonds drawn in blue writing stencil 1 (GL_ALWAYS, GL_REPLACE), then larger yellow copies drawn where stencil != 1: a yellow outline around each blue diamond and none over it."""
    _window(gl, 64, 64, NAVY)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_ALWAYS, 1, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_REPLACE)
    _diamond(gl, 22.3, 24.55, 14.0, (0.2, 0.4, 1.0))
    _diamond(gl, 44.3, 42.55, 12.0, (0.2, 0.4, 1.0))
    gl.glStencilFunc(gl.GL_NOTEQUAL, 1, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
    _diamond(gl, 22.3, 24.55, 17.0, (1.0, 0.9, 0.1))
    _diamond(gl, 44.3, 42.55, 15.0, (1.0, 0.9, 0.1))
    gl.glDisable(gl.GL_STENCIL_TEST)


def _tree(gl, sign):
    """A small coloured object standing on y = 0 (mirrored below it when sign is -1), in depth."""
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(0.2, 0.8, 0.2)
    gl.glVertex3f(-10.0, sign * 6.0, 0.2)
    gl.glVertex3f(10.0, sign * 6.0, 0.2)
    gl.glColor3f(0.9, 0.9, 0.3)
    gl.glVertex3f(0.0, sign * 26.0, 0.2)
    gl.glEnd()
    rectangle(gl, gl.GL_QUADS, -2.0, 0.0, 2.0, sign * 6.0, (0.6, 0.3, 0.1), 0.2)


@scene(feature=FEATURE, width=64, height=64)
def stencil_reflection(gl, glu, glut):
    """A stencil-masked reflection: a mirror rectangle below a horizon marks stencil 1 without colour or depth writes; the object mirrored in y is drawn where stencil == 1 (so its reflection is cut at the mirror's edge, and appears nowhere else), the mirror is blended over the reflection, and the object itself drawn last above the horizon."""
    _window(gl, 64, 64, NAVY, depth_test=True)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glTranslatef(30.3, 30.3, 0.0)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_ALWAYS, 1, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_REPLACE)
    gl.glColorMask(gl.GL_FALSE, gl.GL_FALSE, gl.GL_FALSE, gl.GL_FALSE)
    gl.glDepthMask(gl.GL_FALSE)
    rectangle(gl, gl.GL_QUADS, -16.0, -18.0, 26.0, 0.0, (1.0, 1.0, 1.0), 0.0)
    gl.glColorMask(gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE)
    gl.glDepthMask(gl.GL_TRUE)
    gl.glStencilFunc(gl.GL_EQUAL, 1, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
    _tree(gl, -1.0)
    gl.glDisable(gl.GL_STENCIL_TEST)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glColor4f(0.6, 0.7, 0.9, 0.4)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((-16.0, -18.0), (26.0, -18.0), (26.0, 0.0), (-16.0, 0.0)):
        gl.glVertex3f(x, y, 0.0)
    gl.glEnd()
    gl.glDisable(gl.GL_BLEND)
    _tree(gl, 1.0)


# Stencil values that the op scenes can produce from the start values 0, 5 and 255 with reference
# 7, each shown in its own colour.
OP_VALUES = ((0, (0.2, 0.2, 0.2)), (1, (0.9, 0.1, 0.1)), (4, (0.1, 0.9, 0.1)), (5, (0.1, 0.3, 1.0)),
             (6, (1.0, 1.0, 0.1)), (7, (1.0, 0.1, 1.0)), (250, (0.1, 1.0, 1.0)), (254, (1.0, 0.6, 0.1)),
             (255, (1.0, 1.0, 1.0)))
STARTS = (0, 5, 255)


def _stencil_ops(gl, slot):
    """Columns KEEP, ZERO, REPLACE, INCR, DECR, INVERT, INCR_WRAP, DECR_WRAP (8 px each), rows of
    start values 0, 5, 255 (21 px each); each op applied on `slot` ("sfail", "zfail" or "zpass")
    with reference 7, the other two slots given INVERT (ZERO in the INVERT column) so that an op in
    the wrong slot shows. Then the stencil values are shown in OP_VALUES colours."""
    _window(gl, 64, 64, NAVY, depth_test=True)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilOp(gl.GL_REPLACE, gl.GL_REPLACE, gl.GL_REPLACE)
    gl.glDepthFunc(gl.GL_ALWAYS)
    for row, start in enumerate(STARTS):
        gl.glStencilFunc(gl.GL_ALWAYS, start, 0xFF)
        rectangle(gl, gl.GL_QUADS, 0.0, 21.0 * row, 64.0, 21.0 * row + 20.0, (0.0, 0.0, 0.0))
    ops = (gl.GL_KEEP, gl.GL_ZERO, gl.GL_REPLACE, gl.GL_INCR, gl.GL_DECR, gl.GL_INVERT,
           gl.GL_INCR_WRAP, gl.GL_DECR_WRAP)
    # sfail: the stencil test fails (NEVER); zfail: it passes but the depth test fails (NEVER).
    gl.glStencilFunc(gl.GL_NEVER if slot == "sfail" else gl.GL_ALWAYS, 7, 0xFF)
    gl.glDepthFunc(gl.GL_NEVER if slot == "zfail" else gl.GL_ALWAYS)
    for column, op in enumerate(ops):
        other = gl.GL_ZERO if op == gl.GL_INVERT else gl.GL_INVERT
        slots = {"sfail": other, "zfail": other, "zpass": other}
        slots[slot] = op
        gl.glStencilOp(slots["sfail"], slots["zfail"], slots["zpass"])
        rectangle(gl, gl.GL_QUADS, 8.0 * column, 0.0, 8.0 * column + 7.0, 64.0, (0.5, 0.5, 0.5))
    _show_stencil(gl, 0.0, 0.0, 64.0, 64.0, OP_VALUES)


@scene(feature=FEATURE, width=64, height=64)
def stencil_ops_zpass(gl, glu, glut):
    """Every glStencilOp on depth pass: columns KEEP, ZERO, REPLACE (7), INCR, DECR, INVERT, INCR_WRAP, DECR_WRAP over rows of start values 0, 5, 255 (bottom to top); the resulting values painted in their colours (0 grey, 1 red, 4 green, 5 blue, 6 yellow, 7 magenta, 250 cyan, 254 orange, 255 white): INCR saturates at 255, DECR at 0, the WRAP ops wrap."""
    _stencil_ops(gl, "zpass")


@scene(feature=FEATURE, width=64, height=64)
def stencil_ops_sfail(gl, glu, glut):
    """Every glStencilOp on stencil fail (GL_NEVER): the same columns, rows and colours as stencil_ops_zpass; the grey quads that set the ops never draw."""
    _stencil_ops(gl, "sfail")


@scene(feature=FEATURE, width=64, height=64)
def stencil_ops_zfail(gl, glu, glut):
    """Every glStencilOp on depth fail (stencil GL_ALWAYS, depth GL_NEVER): the same columns, rows and colours as stencil_ops_zpass."""
    _stencil_ops(gl, "zfail")


@scene(feature=FEATURE, width=64, height=64)
def stencil_func_value_masks(gl, glu, glut):
    """glStencilFunc with value masks: four vertical bands hold stencil 0x00, 0x13, 0x23, 0xF3; each row tests them with one function, reference and mask and draws where it passes: EQUAL 0x03/0x0F (bands 2-4), EQUAL 0x13/0xFF (band 2), LESS 0x10/0xF0 (bands 3, 4: masked ref < masked value), GEQUAL 0x20/0x30 (bands 1-3), NOTEQUAL 0x00/0x0C (none), GREATER 0x05/0x07 (all: 5 > value & 7), LEQUAL 0xF3/0x0F (bands 2-4), ALWAYS (all), rows bottom to top."""
    _window(gl, 64, 64, NAVY)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_REPLACE)
    for band, value in enumerate((0x00, 0x13, 0x23, 0xF3)):
        gl.glStencilFunc(gl.GL_ALWAYS, value, 0xFF)
        rectangle(gl, gl.GL_QUADS, 16.0 * band, 0.0, 16.0 * band + 15.0, 64.0, (0.15, 0.15, 0.3))
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
    tests = ((gl.GL_EQUAL, 0x03, 0x0F), (gl.GL_EQUAL, 0x13, 0xFF), (gl.GL_LESS, 0x10, 0xF0),
             (gl.GL_GEQUAL, 0x20, 0x30), (gl.GL_NOTEQUAL, 0x00, 0x0C), (gl.GL_GREATER, 0x05, 0x07),
             (gl.GL_LEQUAL, 0xF3, 0x0F), (gl.GL_ALWAYS, 0x00, 0x00))
    for row, (func, ref, mask) in enumerate(tests):
        gl.glStencilFunc(func, ref, mask)
        rectangle(gl, gl.GL_QUADS, 0.0, 8.0 * row + 1.0, 64.0, 8.0 * row + 7.0,
                  (0.3 + 0.1 * row, 0.9 - 0.1 * row, 0.2 + 0.1 * (row % 3)))
    gl.glGetIntegerv(gl.GL_STENCIL_VALUE_MASK)
    gl.glGetIntegerv(gl.GL_STENCIL_REF)
    gl.glGetIntegerv(gl.GL_STENCIL_FUNC)
    gl.glDisable(gl.GL_STENCIL_TEST)


@scene(feature=FEATURE, width=64, height=64)
def stencil_write_mask(gl, glu, glut):
    """glStencilMask limits which stencil bits change: from start 0x05 (all rows), bands of REPLACE 0xF7 with mask 0x0F (-> 0x07), INVERT with mask 0xF0 (-> 0xF5), INCR with mask 0x01 (-> 0x04: 6 keeps only bit 0 of the new value), ZERO with mask 0x04 (-> 0x01); glClear of the stencil with mask 0x0F and clear value 0xFE on the top band (-> 0x0E). The values are shown in colour; the write mask is queried."""
    _window(gl, 64, 64, NAVY, stencil=0x05)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_ALWAYS, 0xF7, 0xFF)
    bands = ((gl.GL_REPLACE, 0x0F), (gl.GL_INVERT, 0xF0), (gl.GL_INCR, 0x01), (gl.GL_ZERO, 0x04))
    for band, (op, mask) in enumerate(bands):
        gl.glStencilMask(mask)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, op)
        rectangle(gl, gl.GL_QUADS, 16.0 * band, 0.0, 16.0 * band + 15.0, 48.0, (0.15, 0.15, 0.3))
    gl.glGetIntegerv(gl.GL_STENCIL_WRITEMASK)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(0, 52, 64, 12)
    gl.glStencilMask(0x0F)
    gl.glClearStencil(0xFE)
    gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
    gl.glDisable(gl.GL_SCISSOR_TEST)
    gl.glStencilMask(0xFF)
    _show_stencil(gl, 0.0, 0.0, 64.0, 64.0,
                  ((0x05, (0.3, 0.3, 0.3)), (0x07, (1.0, 0.2, 0.2)), (0xF5, (0.2, 1.0, 0.2)),
                   (0x04, (0.2, 0.4, 1.0)), (0x01, (1.0, 1.0, 0.2)), (0x0E, (1.0, 0.3, 1.0))))


@scene(feature=FEATURE, width=64, height=64)
def stencil_with_depth(gl, glu, glut):
    """Stencil and depth together: a grey occluder at depth 0 over the middle; then, colour writes off, the top quad behind it (window depth 0.75) with stencil ops (KEEP, INCR on depth fail, REPLACE 3 on depth pass) under GL_LESS: 1 (yellow) behind the occluder, 3 (cyan) elsewhere; the bottom quad in front (0.25, depth writes off) under GL_GREATER with (KEEP, DECR_WRAP, INCR) fails depth everywhere: 255 (white), 2 and 0 where the quads overlap. Values shown in colour. Then a red quad at depth 0.6 with GL_GREATER where stencil == 1: it shows only if the depth-failed fragments of the top quad left the occluder's depth 0.5 unwritten."""
    _window(gl, 64, 64, NAVY, depth_test=True)
    rectangle(gl, gl.GL_QUADS, 16.3, 8.3, 48.3, 56.3, (0.5, 0.5, 0.5), 0.0)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glColorMask(gl.GL_FALSE, gl.GL_FALSE, gl.GL_FALSE, gl.GL_FALSE)
    gl.glStencilFunc(gl.GL_ALWAYS, 3, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_INCR, gl.GL_REPLACE)
    rectangle(gl, gl.GL_QUADS, 4.3, 30.3, 60.3, 60.3, (1.0, 1.0, 1.0), -0.5)
    gl.glDepthFunc(gl.GL_GREATER)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_DECR_WRAP, gl.GL_INCR)
    gl.glDepthMask(gl.GL_FALSE)
    rectangle(gl, gl.GL_QUADS, 4.3, 4.3, 60.3, 40.3, (1.0, 1.0, 1.0), 0.5)
    gl.glDepthMask(gl.GL_TRUE)
    gl.glColorMask(gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE)
    _show_stencil(gl, 0.0, 0.0, 64.0, 64.0,
                  ((0, (0.1, 0.1, 0.1)), (1, (0.9, 0.9, 0.2)), (3, (0.2, 0.8, 0.9)), (4, (0.9, 0.4, 0.9)),
                   (255, (1.0, 1.0, 1.0))))
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_GREATER)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_EQUAL, 1, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
    rectangle(gl, gl.GL_QUADS, 0.0, 0.0, 64.0, 64.0, (0.9, 0.1, 0.1), -0.2)
    gl.glDisable(gl.GL_STENCIL_TEST)


# ---------------------------------------------------------------------------------------------
# colour mask, dither, logic ops

@scene(feature=FEATURE, width=64, height=64)
def colour_mask_channels(gl, glu, glut):
    """glColorMask per channel: cleared to (0.2, 0.4, 0.6, 0.8), then under the mask (R, -, B, -) cleared to (1, 1, 0, 0) (clears honour the mask); 16 cells, one per combination of the four channel masks, each a quad of (0.9, 0.1, 0.7, 0.3): each channel keeps the clear's value where masked. The alpha channel is compared too. The mask is queried."""
    setup_window(gl, 64, 64, (0.2, 0.4, 0.6, 0.8))
    gl.glColorMask(gl.GL_TRUE, gl.GL_FALSE, gl.GL_TRUE, gl.GL_FALSE)
    gl.glClearColor(1.0, 1.0, 0.0, 0.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glGetIntegerv(gl.GL_COLOR_WRITEMASK)
    gl.glColor4f(0.9, 0.1, 0.7, 0.3)
    for cell in range(16):
        bits = [bool(cell & (8 >> k)) for k in range(4)]
        gl.glColorMask(*bits)
        x, y = 16.0 * (cell % 4), 16.0 * (cell // 4)
        rectangle(gl, gl.GL_QUADS, x + 1.0, y + 1.0, x + 15.0, y + 15.0)
    gl.glColorMask(gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE)
    gl.glGetBooleanv(gl.GL_COLOR_WRITEMASK)


@scene(feature=FEATURE, width=64, height=64)
def dither_on_off(gl, glu, glut):
    """GL_DITHER (on by default, queried) on and off over the same smooth gradient: Mesa does not dither 8-bit colour buffers, so the top half (dither on) shows no dither pattern and matches the bottom half (off) up to one level on 0.2% of the pixels (rounding of the colour planes at other rows). A dither of one level would stay within the pass rule; this scene checks the state and that dithering changes nothing more."""
    setup_window(gl, 64, 64, BLACK)
    gl.glIsEnabled(gl.GL_DITHER)
    for half, enabled in enumerate((False, True)):
        if enabled:
            gl.glEnable(gl.GL_DITHER)
        else:
            gl.glDisable(gl.GL_DITHER)
        y = 32.0 * half
        gl.glBegin(gl.GL_QUADS)
        gl.glColor3f(0.0, 0.1, 0.3)
        gl.glVertex2f(0.0, y)
        gl.glColor3f(0.3, 0.13, 0.2)
        gl.glVertex2f(64.0, y)
        gl.glColor3f(0.35, 0.83, 0.5)      # the colours form a plane: either quad split alike
        gl.glVertex2f(64.0, y + 32.0)
        gl.glColor3f(0.05, 0.8, 0.6)
        gl.glVertex2f(0.0, y + 32.0)
        gl.glEnd()
    gl.glIsEnabled(gl.GL_DITHER)


LOGIC_OPS = ("GL_CLEAR", "GL_AND", "GL_AND_REVERSE", "GL_COPY", "GL_AND_INVERTED", "GL_NOOP",
             "GL_XOR", "GL_OR", "GL_NOR", "GL_EQUIV", "GL_INVERT", "GL_OR_REVERSE",
             "GL_COPY_INVERTED", "GL_OR_INVERTED", "GL_NAND", "GL_SET")
DEST_BYTES = ((0xF0, 0x3C, 0xAA, 0xFF), (0x0F, 0xC3, 0x55, 0x00), (0x96, 0x69, 0x00, 0xCC))
SOURCE_BYTES = ((0xCC, 0x55, 0x0F, 0x80), (0x33, 0xAA, 0xF0, 0x7F))


def _byte_stripes(gl, x0, y0, size, colours, vertical):
    """Stripes of exact byte colours (glColor4ub, flat) over a size x size cell, across x or y."""
    step = size / len(colours)
    for i, c in enumerate(colours):
        gl.glColor4ub(*c)
        if vertical:
            rectangle(gl, gl.GL_QUADS, x0 + i * step, y0, x0 + (i + 1) * step, y0 + size)
        else:
            rectangle(gl, gl.GL_QUADS, x0, y0 + i * step, x0 + size, y0 + (i + 1) * step)


@scene(feature=FEATURE, width=64, height=64)
def logic_ops_all(gl, glu, glut):
    """All 16 glLogicOp operations (GL_COLOR_LOGIC_OP), one per 16x16 cell from CLEAR (bottom left) to SET (top right) in the order of their enum values: over three vertical stripes of exact byte colours, two horizontal source stripes; every channel, alpha included, combined bit by bit. The op is queried."""
    setup_window(gl, 64, 64, BLACK, flat=True)
    for i, name in enumerate(LOGIC_OPS):
        x, y = 16.0 * (i % 4), 16.0 * (i // 4)
        gl.glDisable(gl.GL_COLOR_LOGIC_OP)
        _byte_stripes(gl, x, y, 16.0, DEST_BYTES, vertical=True)
        gl.glEnable(gl.GL_COLOR_LOGIC_OP)
        gl.glLogicOp(getattr(gl, name))
        _byte_stripes(gl, x + 2.0, y + 2.0, 12.0, SOURCE_BYTES, vertical=False)
    gl.glGetIntegerv(gl.GL_LOGIC_OP_MODE)
    gl.glDisable(gl.GL_COLOR_LOGIC_OP)


@scene(feature=FEATURE, width=64, height=64)
def logic_op_with_blend_lines_points(gl, glu, glut):
    """GL_XOR with blending also enabled: the logic op wins and blending is ignored (bottom left); GL_INDEX_LOGIC_OP (GL_LOGIC_OP) enabled alone does nothing in RGBA mode (bottom right: plain copy); GL_INVERT on lines and size-3 points (top) and on a smooth-shaded triangle (XOR of interpolated colours)."""
    setup_window(gl, 64, 64, BLACK, flat=True)
    for x in (0.0, 32.0):
        _byte_stripes(gl, x, 0.0, 32.0, DEST_BYTES, vertical=True)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE)
    gl.glEnable(gl.GL_COLOR_LOGIC_OP)
    gl.glLogicOp(gl.GL_XOR)
    _byte_stripes(gl, 4.0, 4.0, 24.0, SOURCE_BYTES, vertical=False)
    gl.glDisable(gl.GL_COLOR_LOGIC_OP)
    gl.glDisable(gl.GL_BLEND)
    gl.glEnable(gl.GL_INDEX_LOGIC_OP)
    gl.glIsEnabled(gl.GL_INDEX_LOGIC_OP)
    _byte_stripes(gl, 36.0, 4.0, 24.0, SOURCE_BYTES, vertical=False)
    gl.glDisable(gl.GL_INDEX_LOGIC_OP)
    rectangle(gl, gl.GL_QUADS, 0.0, 32.0, 64.0, 64.0, (0.3, 0.6, 0.9))
    gl.glEnable(gl.GL_COLOR_LOGIC_OP)
    gl.glLogicOp(gl.GL_INVERT)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glBegin(gl.GL_LINES)
    gl.glVertex2f(2.5, 34.5)
    gl.glVertex2f(61.5, 62.5)
    gl.glVertex2f(2.5, 62.5)
    gl.glVertex2f(30.5, 34.5)
    gl.glEnd()
    gl.glPointSize(3.0)
    gl.glBegin(gl.GL_POINTS)
    for x in (40.0, 48.0, 56.0):
        gl.glVertex2f(x, 40.0)
    gl.glEnd()
    gl.glPointSize(1.0)
    gl.glLogicOp(gl.GL_XOR)
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1.0, 0.0, 0.0)
    gl.glVertex2f(34.3, 46.3)
    gl.glColor3f(0.0, 1.0, 0.0)
    gl.glVertex2f(62.3, 46.3)
    gl.glColor3f(0.0, 0.0, 1.0)
    gl.glVertex2f(48.3, 62.3)
    gl.glEnd()
    gl.glDisable(gl.GL_COLOR_LOGIC_OP)


@scene(feature=FEATURE, width=64, height=64)
def discards_before_stencil_and_depth(gl, glu, glut):
    """GL's order of fragment operations: scissor, polygon stipple and alpha test come before the stencil and depth tests, so fragments they discard change neither buffer. A quad with stencil ops REPLACE 1 on every outcome is drawn with the scissor box (4, 4, 44, 56), a 4-pixel checker stipple over its top half and an alpha ramp tested with GL_GREATER 0.4, writing depth 0.25; the stencil then shows in yellow where it was written, and a blue quad at depth 0.5 drawn afterwards with GL_LESS everywhere shows where depth was not written."""
    _window(gl, 64, 64, NAVY, depth_test=True)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_ALWAYS, 1, 0xFF)
    gl.glStencilOp(gl.GL_REPLACE, gl.GL_REPLACE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(4, 4, 44, 56)
    gl.glEnable(gl.GL_ALPHA_TEST)
    gl.glAlphaFunc(gl.GL_GREATER, 0.4)
    gl.glPolygonStipple(CHECKER_4)
    for y0, y1, stippled in ((0.0, 32.0, False), (32.0, 64.0, True)):
        if stippled:
            gl.glEnable(gl.GL_POLYGON_STIPPLE)
        gl.glBegin(gl.GL_QUADS)
        for x, y, alpha in ((0.0, y0, 0.0), (64.0, y0, 1.0), (64.0, y1, 1.0), (0.0, y1, 0.0)):
            gl.glColor4f(0.9, 0.3, 0.2, alpha)
            gl.glVertex3f(x, y, 0.5)
        gl.glEnd()
    gl.glDisable(gl.GL_POLYGON_STIPPLE)
    gl.glDisable(gl.GL_ALPHA_TEST)
    gl.glDisable(gl.GL_SCISSOR_TEST)
    _show_stencil(gl, 0.0, 0.0, 64.0, 64.0, ((1, (1.0, 0.9, 0.2)),))
    gl.glEnable(gl.GL_DEPTH_TEST)
    rectangle(gl, gl.GL_QUADS, 0.0, 0.0, 64.0, 64.0, (0.2, 0.4, 1.0), 0.0)


@scene(feature=FEATURE, width=64, height=64)
def stencil_counts_overlaps_in_one_batch(gl, glu, glut):
    """Six overlapping triangles in one glBegin(GL_TRIANGLES) with GL_INCR on depth pass (colour writes off, depth test GL_ALWAYS): every fragment must see the stencil left by the triangles before it in the same batch, so each pixel counts how many triangles cover it; counts 0 to 6 shown as a colour ramp."""
    _window(gl, 64, 64, NAVY, depth_test=True)
    gl.glDepthFunc(gl.GL_ALWAYS)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_ALWAYS, 0, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)
    gl.glColorMask(gl.GL_FALSE, gl.GL_FALSE, gl.GL_FALSE, gl.GL_FALSE)
    gl.glBegin(gl.GL_TRIANGLES)
    for k in range(6):
        dx, dy = 5.0 * (k % 3), 6.0 * (k // 3)
        gl.glVertex2f(2.3 + dx, 3.7 + dy)
        gl.glVertex2f(50.1 + dx, 9.9 + dy)
        gl.glVertex2f(20.6 + dx * 1.5, 52.2 + dy)
    gl.glEnd()
    gl.glColorMask(gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE)
    _show_stencil(gl, 0.0, 0.0, 64.0, 64.0,
                  [(n, (n / 6.0, 0.3 + 0.1 * n, 1.0 - n / 6.0)) for n in range(7)])
