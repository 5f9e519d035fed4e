"""Lines and points beyond the aliased 1-pixel kind: line stipple, wide lines and large points at
subpixel positions, smooth (antialiased) points and lines, point parameters, polygon smooth.

Every scene draws in window coordinates (glOrtho(0, W, 0, H, -1, 1), identity modelview) on a dark
grey background unless it says otherwise. Smooth points and lines put their coverage into the
fragment's alpha: the alpha scenes read it back with blending off, the blended ones show it
over other primitives. Depth is compared too: the lines carry depth ramps.
"""
from __future__ import annotations

from . import scene
from .common import PALETTE, setup_window

FEATURE = "lines_points"
BACKGROUND = (0.12, 0.12, 0.12, 1.0)


def _segments(gl, mode, vertices, first_colour=0, alpha=1.0):
    """One glBegin(mode) .. glEnd with a palette colour per vertex; vertices are (x, y, z)."""
    gl.glBegin(mode)
    for i, (x, y, z) in enumerate(vertices):
        r, g, b = PALETTE[(first_colour + i) % len(PALETTE)]
        gl.glColor4f(r, g, b, alpha)
        gl.glVertex3f(x, y, z)
    gl.glEnd()


def _blend_over(gl):
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)


# -- line stipple -----------------------------------------------------------------------------

@scene(feature=FEATURE, width=64, height=64)
def stipple_line_patterns(gl, glu, glut):
    """glLineStipple patterns with factors 1, 2 and 3 on separate GL_LINES segments (each restarts
    the pattern) in x-major, y-major and diagonal directions: the on-runs as pieces with their
    own end rule, colour and depth interpolated along them."""
    setup_window(gl, 64, 64, BACKGROUND, depth_test=True, depth_func=gl.GL_LESS)
    gl.glEnable(gl.GL_LINE_STIPPLE)
    rows = [(1, 0x00FF), (2, 0x0F0F), (3, 0x5555), (1, 0x1C47), (2, 0xF0A3), (3, 0x8001)]
    for k, (factor, pattern) in enumerate(rows):
        gl.glLineStipple(factor, pattern)
        y = 4.5 + 6.0 * k
        _segments(gl, gl.GL_LINES, [(1.5, y, -0.5), (62.3, y + 1.7, 0.5),
                                     (3.25 + 7.0 * k, 40.0, 0.2), (7.75 + 7.0 * k, 62.5, -0.4)], k)
    gl.glLineStipple(1, 0x3F07)
    _segments(gl, gl.GL_LINES, [(45.2, 38.6, 0.0), (62.7, 62.1, 0.0), (62.1, 39.3, 0.3), (44.4, 61.8, -0.3)], 3)


@scene(feature=FEATURE, width=64, height=64)
def stipple_strips_and_loops(gl, glu, glut):
    """The stipple counter goes on from segment to segment of a GL_LINE_STRIP and a GL_LINE_LOOP
    (also into the closing segment), restarts at each glBegin, and restarts for every segment of
    GL_LINES drawn through the same vertices (bottom) for comparison."""
    setup_window(gl, 64, 64, BACKGROUND)
    gl.glEnable(gl.GL_LINE_STIPPLE)
    gl.glLineStipple(2, 0x33F1)
    zigzag = [(2.5 + 8.3 * i, 30.5 + (6.2 if i % 2 else 0.0), 0.0) for i in range(8)]
    _segments(gl, gl.GL_LINE_STRIP, zigzag)
    pairs = []
    for a, b in zip(zigzag, zigzag[1:]):
        pairs += [(a[0], a[1] - 26.0, 0.0), (b[0], b[1] - 26.0, 0.0)]
    _segments(gl, gl.GL_LINES, pairs, 2)
    gl.glLineStipple(1, 0x0FF7)
    _segments(gl, gl.GL_LINE_LOOP, [(6.3, 44.2, 0.0), (30.6, 41.7, 0.0), (26.1, 61.4, 0.0), (4.9, 58.8, 0.0)], 4)
    _segments(gl, gl.GL_LINE_LOOP, [(36.2, 44.7, 0.0), (61.3, 47.2, 0.0), (48.8, 62.3, 0.0)], 7)


@scene(feature=FEATURE, width=64, height=64)
def stipple_wide_lines(gl, glu, glut):
    """Stippled lines 2, 3 and 5 pixels wide (each piece as wide as the line, its ends cut
    parallel to the minor axis), and a stippled strip 2.5 wide whose first segment lies outside
    the viewport: clipped away, it takes its counter reset with it, so the strip goes on counting
    from where the previous stippled line stopped (Mesa's stipple stage keeps its counter)."""
    setup_window(gl, 64, 64, BACKGROUND)
    gl.glEnable(gl.GL_LINE_STIPPLE)
    for k, (width, factor, pattern) in enumerate([(2.0, 1, 0x0F0F), (3.0, 2, 0x3333), (5.0, 3, 0x7171)]):
        gl.glLineWidth(width)
        gl.glLineStipple(factor, pattern)
        y = 6.5 + 11.0 * k
        _segments(gl, gl.GL_LINES, [(3.2, y, 0.0), (60.7, y + 5.3, 0.0)], 2 * k)
    gl.glLineWidth(2.5)
    gl.glLineStipple(1, 0x1F3F)
    _segments(gl, gl.GL_LINE_STRIP, [(-20.0, 70.0, 0.0), (-5.0, 75.0, 0.0), (4.4, 43.3, 0.0),
                                     (60.1, 61.2, 0.0)], 5)


# -- wide lines and large points at subpixel positions ----------------------------------------

@scene(feature=FEATURE, width=96, height=64)
def wide_lines_subpixel(gl, glu, glut):
    """Lines of widths 1 to 9 (1.5, 2.5, 4.49 and 6.5 among them: rounded to whole pixels) with ends
    at .0, .25, .5 and .75 of a pixel, x-major, y-major and at 45 degrees."""
    setup_window(gl, 96, 64, BACKGROUND)
    widths = [1.0, 1.5, 2.0, 2.5, 3.0, 4.49, 5.0, 6.5, 9.0]
    for k, width in enumerate(widths):
        gl.glLineWidth(width)
        f = (0.0, 0.25, 0.5, 0.75)[k % 4]
        x = 4.0 + 10.0 * k + f
        _segments(gl, gl.GL_LINES, [(x, 3.0 + f, 0.9), (x + 5.0 + f, 30.0 - f, -0.9),
                                     (x - 2.0, 36.0 + f, 0.0), (x + 6.0, 36.0 + 8.0 + f, 0.3)], k)
    gl.glLineWidth(3.0)
    _segments(gl, gl.GL_LINE_STRIP, [(2.25, 50.5, 0.0), (40.75, 58.0, 0.5), (93.5, 49.25, -0.5)], 6)


@scene(feature=FEATURE, width=96, height=48)
def large_points_subpixel(gl, glu, glut):
    """Points of sizes 1 to 9 (0.5, 1.5, 2.5, 4.51, 7.3 among them) at .0, .25, .5 and .75 of a
    pixel in x and y: odd sizes centre on the pixel holding the vertex, even ones on the nearest
    pixel corner, exact halves round down."""
    setup_window(gl, 96, 48, BACKGROUND)
    sizes = [0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 4.51, 5.0, 6.0, 7.3, 9.0]
    fractions = (0.0, 0.25, 0.5, 0.75)
    for k, size in enumerate(sizes):
        gl.glPointSize(size)
        gl.glBegin(gl.GL_POINTS)
        for j, f in enumerate(fractions):
            r, g, b = PALETTE[(k + j) % len(PALETTE)]
            gl.glColor3f(r, g, b)
            gl.glVertex2f(4.0 + 7.8 * k + f, 5.0 + 11.0 * j + fractions[(j + k) % 4])
        gl.glEnd()


# -- smooth points and lines ------------------------------------------------------------------

def _smooth_points(gl, alpha):
    sizes = [1.0, 2.0, 3.0, 4.5, 5.0, 6.25, 8.0, 9.0]
    for k, size in enumerate(sizes):
        gl.glPointSize(size)
        gl.glBegin(gl.GL_POINTS)
        for j, f in enumerate((0.0, 0.25, 0.5, 0.75)):
            r, g, b = PALETTE[(k + 2 * j) % len(PALETTE)]
            gl.glColor4f(r, g, b, alpha)
            gl.glVertex2f(5.0 + 11.0 * k + f, 7.0 + 15.0 * j + f)
        gl.glEnd()


@scene(feature=FEATURE, width=96, height=64)
def smooth_points_alpha(gl, glu, glut):
    """GL_POINT_SMOOTH without blending, so the coverage shows in the alpha read back: each point is
    a square of two triangles (side 2 up to size 2, else the size) whose fragments beyond the
    inscribed circle are discarded; Mesa 22.3 multiplies the inner disc's alpha by
    (1 - d) / (1 - k) (d the squared distance, k = (1 - 2/size)^2) and keeps the rim's."""
    setup_window(gl, 96, 64, BACKGROUND)
    gl.glEnable(gl.GL_POINT_SMOOTH)
    _smooth_points(gl, 0.6)


def _smooth_lines(gl, alpha):
    widths = [1.0, 1.5, 2.0, 3.0, 4.5, 6.0]
    for k, width in enumerate(widths):
        gl.glLineWidth(width)
        y = 5.0 + 10.0 * k
        _segments(gl, gl.GL_LINES, [(2.3, y, -0.6), (40.2, y + 4.1 + k, 0.6),
                                     (46.5 + 7.0 * k, 3.3, 0.5), (50.25 + 8.0 * k, 61.4, -0.5)], k, alpha)
    gl.glLineWidth(1.0)
    _segments(gl, gl.GL_LINE_LOOP, [(70.4, 20.2, 0.0), (92.6, 30.7, 0.0), (78.1, 60.5, 0.0)], 3, alpha)
    _segments(gl, gl.GL_LINES, [(60.5, 40.5, 0.0), (60.9, 40.7, 0.0)], 5, alpha)    # shorter than a pixel


@scene(feature=FEATURE, width=96, height=64)
def smooth_lines_alpha(gl, glu, glut):
    """GL_LINE_SMOOTH without blending, the coverage in alpha: each segment is a rectangle half a
    pixel longer at each end and (width + 1) / 2 to either side (at least 1), and alpha is
    multiplied by the coverage across and along it; widths 1 to 6, a loop, and a segment shorter
    than a pixel; depth ramps along the lines."""
    setup_window(gl, 96, 64, BACKGROUND, depth_test=True, depth_func=gl.GL_LESS)
    gl.glEnable(gl.GL_LINE_SMOOTH)
    _smooth_lines(gl, 0.9)


@scene(feature=FEATURE, width=64, height=64)
def smooth_lines_stippled(gl, glu, glut):
    """GL_LINE_SMOOTH with GL_LINE_STIPPLE: the pieces are measured by Euclidean length (Mesa's
    rectangular lines) and each is drawn as its own smooth segment, a piece shorter than a pixel
    fainter; widths 1, 2.5 and 4, a strip continuing the counter."""
    setup_window(gl, 64, 64, BACKGROUND)
    gl.glEnable(gl.GL_LINE_SMOOTH)
    gl.glEnable(gl.GL_LINE_STIPPLE)
    for k, (width, factor, pattern) in enumerate([(1.0, 1, 0x5555), (2.5, 2, 0x9796), (4.0, 3, 0x0F0F)]):
        gl.glLineWidth(width)
        gl.glLineStipple(factor, pattern)
        _segments(gl, gl.GL_LINES, [(3.1, 4.2 + 12.0 * k, 0.0), (60.6, 9.7 + 14.0 * k, 0.0)], 2 * k, 0.8)
    gl.glLineWidth(1.5)
    gl.glLineStipple(1, 0x3F1F)
    _segments(gl, gl.GL_LINE_STRIP, [(4.0, 60.0, 0.0), (25.5, 44.3, 0.0), (40.0, 61.0, 0.0), (61.2, 45.8, 0.0)], 6, 0.8)


@scene(feature=FEATURE, width=96, height=64)
def smooth_points_blended(gl, glu, glut):
    """Smooth points blended over a striped background (SRC_ALPHA, ONE_MINUS_SRC_ALPHA), as
    programs draw them."""
    setup_window(gl, 96, 64, BACKGROUND)
    _stripes(gl, 96, 64)
    gl.glEnable(gl.GL_POINT_SMOOTH)
    _blend_over(gl)
    _smooth_points(gl, 0.8)


@scene(feature=FEATURE, width=96, height=64)
def smooth_lines_blended(gl, glu, glut):
    """Smooth lines blended over a striped background (SRC_ALPHA, ONE_MINUS_SRC_ALPHA), as
    programs draw them."""
    setup_window(gl, 96, 64, BACKGROUND)
    _stripes(gl, 96, 64)
    gl.glEnable(gl.GL_LINE_SMOOTH)
    _blend_over(gl)
    _smooth_lines(gl, 1.0)


def _stripes(gl, w, h):
    """Vertical bars of two greys behind the blended primitives."""
    gl.glBegin(gl.GL_QUADS)
    for i in range(0, w, 8):
        gl.glColor3f(0.3, 0.3, 0.35)
        for x, y in ((i, 0), (i + 4, 0), (i + 4, h), (i, h)):
            gl.glVertex2f(float(x), float(y))
    gl.glEnd()


@scene(feature=FEATURE, width=64, height=64)
def polygon_smooth_ignored(gl, glu, glut):
    """GL_POLYGON_SMOOTH: llvmpipe does not antialias polygons, so the triangles and quads draw as
    without it (alpha 0.75 unchanged, measured with and without blending)."""
    setup_window(gl, 64, 64, BACKGROUND)
    gl.glEnable(gl.GL_POLYGON_SMOOTH)
    gl.glBegin(gl.GL_TRIANGLES)
    for i, (x, y) in enumerate([(2.3, 3.1), (40.6, 9.4), (12.2, 47.9), (30.2, 30.3), (61.4, 35.1), (45.3, 62.2)]):
        r, g, b = PALETTE[i]
        gl.glColor4f(r, g, b, 0.75)
        gl.glVertex2f(x, y)
    gl.glEnd()


# -- point parameters -------------------------------------------------------------------------

def _receding_points(gl, count=30):
    """Points marching away from the eye, z from -1.5 to -24, spread over the view."""
    gl.glBegin(gl.GL_POINTS)
    for i in range(count):
        z = -1.5 - 0.75 * i
        r, g, b = PALETTE[i % len(PALETTE)]
        gl.glColor3f(r, g, b)
        gl.glVertex3f(((i % 6) - 2.5) * 0.33 * -z, ((i // 6) - 2.0) * 0.36 * -z, z)
    gl.glEnd()


@scene(feature=FEATURE, width=64, height=64)
def point_distance_attenuation(gl, glu, glut):
    """glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION) under a perspective projection: each
    point's size is size / sqrt(a + b d + c d^2) with d its eye distance |z_eye|, clamped to
    GL_POINT_SIZE_MIN / MAX (set with glPointParameterf); a fade threshold that changes nothing
    without multisampling."""
    gl.glViewport(0, 0, 64, 64)
    gl.glClearColor(*BACKGROUND)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 30.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glPointSize(10.0)
    gl.glPointParameterfv(gl.GL_POINT_DISTANCE_ATTENUATION, [1.0, 0.0, 0.02])
    gl.glPointParameterf(gl.GL_POINT_SIZE_MIN, 3.0)
    gl.glPointParameterf(gl.GL_POINT_SIZE_MAX, 8.5)
    gl.glPointParameterf(gl.GL_POINT_FADE_THRESHOLD_SIZE, 6.0)
    _receding_points(gl)


@scene(feature=FEATURE, width=64, height=64)
def point_smooth_attenuated(gl, glu, glut):
    """Smooth points with distance attenuation: the square's half side is half the per-vertex size
    (no minimum of 1 as for a constant size), so far points shrink to faint specks; alpha read
    back."""
    gl.glViewport(0, 0, 64, 64)
    gl.glClearColor(*BACKGROUND)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 30.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glEnable(gl.GL_POINT_SMOOTH)
    gl.glPointSize(11.0)
    gl.glPointParameteriv(gl.GL_POINT_DISTANCE_ATTENUATION, [1, 0, 0])
    gl.glPointParameterfv(gl.GL_POINT_DISTANCE_ATTENUATION, (0.0, 0.25, 0.01))
    _receding_points(gl)


@scene(feature=FEATURE, width=16, height=16)
def point_parameter_errors(gl, glu, glut):
    """glPointParameter* errors and values as Mesa gives them: negative size limits and fade
    threshold are GL_INVALID_VALUE, unknown pnames (GL_POINT_SPRITE_R_MODE_NV included)
    GL_INVALID_ENUM, GL_POINT_SPRITE_COORD_ORIGIN takes only LOWER_LEFT / UPPER_LEFT, the scalar
    forms set the attenuation to (param, 0, 0), calls inside glBegin/glEnd GL_INVALID_OPERATION;
    float arguments of the integer forms are ctypes errors; glLineStipple clamps its factor to
    1..256 and keeps 16 bits of the pattern. Every value is read back."""
    setup_window(gl, 16, 16, BACKGROUND)
    gl.glGetError()
    calls = [
        ("glPointParameterf", gl.GL_POINT_SIZE_MIN, -1.0), ("glPointParameterf", gl.GL_POINT_SIZE_MIN, 2.0),
        ("glPointParameterf", gl.GL_POINT_SIZE_MAX, -0.5), ("glPointParameterf", gl.GL_POINT_SIZE_MAX, 40.0),
        ("glPointParameteri", gl.GL_POINT_FADE_THRESHOLD_SIZE, -3), ("glPointParameteri", gl.GL_POINT_FADE_THRESHOLD_SIZE, 2),
        ("glPointParameterf", gl.GL_POINT_DISTANCE_ATTENUATION, 2.0), ("glPointParameterf", 0x1234, 1.0),
        ("glPointParameterf", 0x8863, 0.0), ("glPointParameteri", 0x8CA0, 0x8CA2), ("glPointParameteri", 0x8CA0, 5),
        ("glPointParameteri", gl.GL_POINT_SIZE_MIN, 1.5), ("glPointParameterfv", gl.GL_POINT_SIZE_MAX, [12.5]),
        ("glPointParameteriv", gl.GL_POINT_DISTANCE_ATTENUATION, [1, 2, 3]),
    ]
    for name, pname, value in calls:
        getattr(gl, name)(pname, value)
        gl.glGetError()
    for pname in (gl.GL_POINT_SIZE_MIN, gl.GL_POINT_SIZE_MAX, gl.GL_POINT_FADE_THRESHOLD_SIZE,
                  gl.GL_POINT_DISTANCE_ATTENUATION):
        gl.glGetFloatv(pname)
    gl.glBegin(gl.GL_POINTS)
    gl.glPointParameterf(gl.GL_POINT_SIZE_MIN, 1.0)
    gl.glVertex2f(8.0, 8.0)
    gl.glEnd()
    gl.glGetError()
    for factor, pattern in ((0, 0x12345), (300, 0xFFFF), (3, -1)):
        gl.glLineStipple(factor, pattern)
        gl.glGetIntegerv(gl.GL_LINE_STIPPLE_REPEAT)
        gl.glGetIntegerv(gl.GL_LINE_STIPPLE_PATTERN)
        gl.glGetError()
