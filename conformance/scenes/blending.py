"""Blending: every OpenGL 1.4 source and destination factor, the five equations, glBlendFuncSeparate,
glBlendColor, blending with the depth test, blended lines and points.

The factor grids draw a destination gradient over the whole window (colour and alpha vary in x
and y; the corner colours form a plane, so either diagonal split of the quad interpolates alike),
then one small cell per (source, destination) pair: a source gradient along the cell's height
blended over it. Alpha is stored and compared too. Every scene sets the same blend colour.

llvmpipe blends in 8-bit fixed point, softpipe in float: on the factor grids they differ by up to
2 levels on under 1% of the pixels. llvmpipe is the reference.
"""
from __future__ import annotations

from . import scene
from .common import rectangle, setup_window

FEATURE = "blending"
W, H = 96, 64
BLEND_COLOUR = (0.3, 0.6, 0.9, 0.4)

DST_FACTORS = ("GL_ZERO", "GL_ONE", "GL_SRC_COLOR", "GL_ONE_MINUS_SRC_COLOR", "GL_DST_COLOR",
               "GL_ONE_MINUS_DST_COLOR", "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA", "GL_DST_ALPHA",
               "GL_ONE_MINUS_DST_ALPHA", "GL_CONSTANT_COLOR", "GL_ONE_MINUS_CONSTANT_COLOR",
               "GL_CONSTANT_ALPHA", "GL_ONE_MINUS_CONSTANT_ALPHA")
SRC_FACTORS = DST_FACTORS + ("GL_SRC_ALPHA_SATURATE",)

# The destination gradient: colour at the bottom left and its change across the window in x and y.
DST_ORIGIN = (0.1, 0.9, 0.2, 0.1)
DST_DX = (0.7, -0.3, 0.1, 0.5)
DST_DY = (0.1, -0.5, 0.6, 0.3)
# The source gradient, from the bottom of a cell to its top.
SRC_BOTTOM = (0.9, 0.2, 0.5, 0.9)
SRC_TOP = (0.2, 0.8, 0.6, 0.2)


def _window(gl, w=W, h=H):
    """The window cleared to black, smooth shading, the blend colour set, blending off."""
    setup_window(gl, w, h, (0.0, 0.0, 0.0, 1.0))
    gl.glBlendColor(*BLEND_COLOUR)
    gl.glDisable(gl.GL_BLEND)


def _destination(gl, x0, y0, x1, y1):
    """The destination gradient over x0..x1 x y0..y1 (DST_ORIGIN at the bottom left, a plane of colours)."""
    def colour(fx, fy):
        return [o + fx * dx + fy * dy for o, dx, dy in zip(DST_ORIGIN, DST_DX, DST_DY)]
    gl.glBegin(gl.GL_QUADS)
    for fx, fy in ((0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)):
        gl.glColor4f(*colour(fx, fy))
        gl.glVertex2f(x0 + fx * (x1 - x0), y0 + fy * (y1 - y0))
    gl.glEnd()


def _source(gl, x0, y0, x1, y1):
    """The source gradient over a cell: SRC_BOTTOM at y0 to SRC_TOP at y1."""
    gl.glBegin(gl.GL_QUADS)
    gl.glColor4f(*SRC_BOTTOM)
    gl.glVertex2f(x0, y0)
    gl.glVertex2f(x1, y0)
    gl.glColor4f(*SRC_TOP)
    gl.glVertex2f(x1, y1)
    gl.glVertex2f(x0, y1)
    gl.glEnd()


def _factor_grid(gl, src_names):
    """Rows: the source factors `src_names` (bottom to top, 12 px); columns: the 14 destination
    factors (6 px, from x = 6)."""
    _window(gl)
    _destination(gl, 0.0, 0.0, float(W), float(H))
    gl.glEnable(gl.GL_BLEND)
    for row, src in enumerate(src_names):
        for column, dst in enumerate(DST_FACTORS):
            gl.glBlendFunc(getattr(gl, src), getattr(gl, dst))
            x, y = 6.0 + 6.0 * column, 2.0 + 12.0 * row
            _source(gl, x, y, x + 5.0, y + 11.0)
    gl.glGetIntegerv(gl.GL_BLEND_SRC)
    gl.glGetIntegerv(gl.GL_BLEND_DST)
    gl.glDisable(gl.GL_BLEND)


@scene(feature=FEATURE, width=W, height=H)
def blend_factors_zero_to_dst_color(gl, glu, glut):
    """Source factors ZERO, ONE, SRC_COLOR, ONE_MINUS_SRC_COLOR, DST_COLOR (rows, bottom to top) against all 14 destination factors (columns ZERO ... ONE_MINUS_CONSTANT_ALPHA): gradient over gradient, alpha included."""
    _factor_grid(gl, SRC_FACTORS[0:5])


@scene(feature=FEATURE, width=W, height=H)
def blend_factors_one_minus_dst_color_to_dst_alpha(gl, glu, glut):
    """Source factors ONE_MINUS_DST_COLOR, SRC_ALPHA, ONE_MINUS_SRC_ALPHA, DST_ALPHA, ONE_MINUS_DST_ALPHA (rows) against all 14 destination factors."""
    _factor_grid(gl, SRC_FACTORS[5:10])


@scene(feature=FEATURE, width=W, height=H)
def blend_factors_constant_and_saturate(gl, glu, glut):
    """Source factors CONSTANT_COLOR, ONE_MINUS_CONSTANT_COLOR, CONSTANT_ALPHA, ONE_MINUS_CONSTANT_ALPHA, SRC_ALPHA_SATURATE (rows) against all 14 destination factors, blend colour (0.3, 0.6, 0.9, 0.4)."""
    _factor_grid(gl, SRC_FACTORS[10:15])


@scene(feature=FEATURE, width=W, height=H)
def blend_equations(gl, glu, glut):
    """glBlendEquation FUNC_ADD, FUNC_SUBTRACT, FUNC_REVERSE_SUBTRACT, MIN, MAX (columns) with the factor pairs ONE/ONE, SRC_ALPHA/ONE_MINUS_SRC_ALPHA, DST_COLOR/SRC_COLOR, ONE_MINUS_DST_ALPHA/CONSTANT_COLOR (rows, bottom to top): subtraction clamps at 0, MIN and MAX ignore the factors. The equation is queried."""
    _window(gl)
    _destination(gl, 0.0, 0.0, float(W), float(H))
    gl.glEnable(gl.GL_BLEND)
    pairs = ((gl.GL_ONE, gl.GL_ONE), (gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA),
             (gl.GL_DST_COLOR, gl.GL_SRC_COLOR), (gl.GL_ONE_MINUS_DST_ALPHA, gl.GL_CONSTANT_COLOR))
    equations = (gl.GL_FUNC_ADD, gl.GL_FUNC_SUBTRACT, gl.GL_FUNC_REVERSE_SUBTRACT, gl.GL_MIN, gl.GL_MAX)
    for row, (src, dst) in enumerate(pairs):
        gl.glBlendFunc(src, dst)
        for column, equation in enumerate(equations):
            gl.glBlendEquation(equation)
            x, y = 2.0 + 19.0 * column, 1.0 + 16.0 * row
            _source(gl, x, y, x + 17.0, y + 14.0)
    gl.glGetIntegerv(gl.GL_BLEND_EQUATION)
    gl.glBlendEquation(gl.GL_FUNC_ADD)
    gl.glDisable(gl.GL_BLEND)


@scene(feature=FEATURE, width=W, height=H)
def blend_func_separate(gl, glu, glut):
    """glBlendFuncSeparate: colour and alpha blended with different factors, one column each: (SRC_ALPHA, ONE_MINUS_SRC_ALPHA | ONE, ZERO), (ONE, ONE | ZERO, ONE), (DST_COLOR, ZERO | ONE_MINUS_DST_ALPHA, ONE), (CONSTANT_COLOR, ONE_MINUS_SRC_COLOR | CONSTANT_ALPHA, SRC_ALPHA), (SRC_ALPHA_SATURATE, ONE | SRC_ALPHA_SATURATE, ZERO); the stored alpha shows the alpha factors. The four factors are queried."""
    _window(gl)
    _destination(gl, 0.0, 0.0, float(W), float(H))
    gl.glEnable(gl.GL_BLEND)
    settings = ((gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA, gl.GL_ONE, gl.GL_ZERO),
                (gl.GL_ONE, gl.GL_ONE, gl.GL_ZERO, gl.GL_ONE),
                (gl.GL_DST_COLOR, gl.GL_ZERO, gl.GL_ONE_MINUS_DST_ALPHA, gl.GL_ONE),
                (gl.GL_CONSTANT_COLOR, gl.GL_ONE_MINUS_SRC_COLOR, gl.GL_CONSTANT_ALPHA, gl.GL_SRC_ALPHA),
                (gl.GL_SRC_ALPHA_SATURATE, gl.GL_ONE, gl.GL_SRC_ALPHA_SATURATE, gl.GL_ZERO))
    for column, factors in enumerate(settings):
        gl.glBlendFuncSeparate(*factors)
        x = 2.0 + 19.0 * column
        _source(gl, x, 2.0, x + 17.0, 62.0)
    for pname in ("GL_BLEND_SRC_RGB", "GL_BLEND_DST_RGB", "GL_BLEND_SRC_ALPHA", "GL_BLEND_DST_ALPHA"):
        gl.glGetIntegerv(getattr(gl, pname))
    gl.glDisable(gl.GL_BLEND)


@scene(feature=FEATURE, width=W, height=H)
def blend_color_sweep(gl, glu, glut):
    """glBlendColor values in turn, each for one column blended with (CONSTANT_COLOR, ONE_MINUS_CONSTANT_ALPHA): (0, 0, 0, 0), (1, 1, 1, 1), (0.25, 0.5, 0.75, 0.5), (0.9, 0.1, 0.5, 0.2), and one out of range, (-0.5, 1.5, 0.5, 2), which Mesa clamps: the query returns (0, 1, 0.5, 1)."""
    _window(gl)
    _destination(gl, 0.0, 0.0, float(W), float(H))
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_CONSTANT_COLOR, gl.GL_ONE_MINUS_CONSTANT_ALPHA)
    colours = ((0.0, 0.0, 0.0, 0.0), (1.0, 1.0, 1.0, 1.0), (0.25, 0.5, 0.75, 0.5),
               (0.9, 0.1, 0.5, 0.2), (-0.5, 1.5, 0.5, 2.0))
    for column, colour in enumerate(colours):
        gl.glBlendColor(*colour)
        x = 2.0 + 19.0 * column
        _source(gl, x, 2.0, x + 17.0, 62.0)
    gl.glGetFloatv(gl.GL_BLEND_COLOR)
    gl.glDisable(gl.GL_BLEND)


@scene(feature=FEATURE, width=W, height=H)
def blend_with_depth_test(gl, glu, glut):
    """Translucent quads over depth-tested opaque geometry: an opaque green bar in front (window depth 0.2) and a red one behind (0.7); three overlapping translucent quads (alpha 0.5, SRC_ALPHA/ONE_MINUS_SRC_ALPHA) at depths 0.45, 0.5, 0.55, drawn in that order with depth writes off, blend over the red bar, the background and each other (in submission order) but are hidden by the green bar."""
    _window(gl)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_LESS)
    gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
    rectangle(gl, gl.GL_QUADS, 4.3, 36.3, 92.3, 48.3, (0.9, 0.1, 0.1), -0.4)
    rectangle(gl, gl.GL_QUADS, 4.3, 12.3, 92.3, 24.3, (0.1, 0.8, 0.2), 0.6)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glDepthMask(gl.GL_FALSE)
    for k, (colour, z) in enumerate((((0.2, 0.3, 1.0, 0.5), 0.1), ((1.0, 1.0, 0.2, 0.5), 0.0),
                                     ((1.0, 0.3, 1.0, 0.5), -0.1))):
        gl.glColor4f(*colour)
        rectangle(gl, gl.GL_QUADS, 10.3 + 22.0 * k, 4.3, 42.3 + 22.0 * k, 58.3, None, z)
    gl.glDepthMask(gl.GL_TRUE)
    gl.glDisable(gl.GL_BLEND)


@scene(feature=FEATURE, width=64, height=64)
def blend_lines_and_points(gl, glu, glut):
    """Additive (ONE, ONE) crossing lines of widths 1 and 3 and overlapping size-6 points: overlaps add up; then SRC_ALPHA/ONE_MINUS_SRC_ALPHA smooth-coloured lines with alpha 0.5 over them. softpipe builds lines and points differently (about 5% of pixels differ from llvmpipe)."""
    setup_window(gl, 64, 64, (0.1, 0.1, 0.1, 1.0))
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE)
    gl.glColor3f(0.5, 0.2, 0.1)
    for width, offset in ((1.0, 0.0), (3.0, 30.0)):
        gl.glLineWidth(width)
        gl.glBegin(gl.GL_LINES)
        gl.glVertex2f(2.5, 2.5 + offset)
        gl.glVertex2f(61.5, 28.5 + offset)
        gl.glVertex2f(2.5, 28.5 + offset)
        gl.glVertex2f(61.5, 2.5 + offset)
        gl.glEnd()
    gl.glLineWidth(1.0)
    gl.glPointSize(6.0)
    gl.glColor3f(0.2, 0.3, 0.5)
    gl.glBegin(gl.GL_POINTS)
    for x, y in ((20.0, 16.0), (23.0, 18.0), (26.0, 16.0), (40.0, 46.0), (43.0, 48.0)):
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glPointSize(1.0)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glBegin(gl.GL_LINE_STRIP)
    for i, (x, y) in enumerate(((4.5, 60.5), (32.5, 4.5), (60.5, 60.5))):
        gl.glColor4f(*((1.0, 1.0, 0.2, 0.5), (0.2, 1.0, 1.0, 0.5), (1.0, 0.2, 1.0, 0.5))[i])
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glDisable(gl.GL_BLEND)


@scene(feature=FEATURE, width=16, height=16)
def blend_bad_enums(gl, glu, glut):
    """Bad blend arguments, each followed by glGetError: glBlendFunc with an unknown factor, glBlendFunc(GL_ONE, GL_SRC_ALPHA_SATURATE) (source-only in OpenGL 1.4, but Mesa accepts it as a destination: no error), glBlendFuncSeparate with an unknown alpha factor, glBlendEquation(GL_ONE); the stored factors and equation are queried after."""
    setup_window(gl, 16, 16, (0.0, 0.0, 0.0, 1.0))
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glBlendFunc(gl.GL_ONE, 0x1234)
    gl.glGetError()
    gl.glBlendFunc(gl.GL_ONE, gl.GL_SRC_ALPHA_SATURATE)
    gl.glGetError()
    gl.glBlendFuncSeparate(gl.GL_ONE, gl.GL_ZERO, gl.GL_ONE, 0x1234)
    gl.glGetError()
    gl.glBlendEquation(gl.GL_ONE)
    gl.glGetError()
    gl.glGetIntegerv(gl.GL_BLEND_SRC)
    gl.glGetIntegerv(gl.GL_BLEND_DST)
    gl.glGetIntegerv(gl.GL_BLEND_EQUATION)
