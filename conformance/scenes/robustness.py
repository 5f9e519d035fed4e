"""The pipeline under odd input, and the order in which a batch is drawn.

Zero, tiny and non-finite normals, vertices at w = 0 and at coordinates that overflow float32,
NaN and huge colours: softrender must not raise, and must draw what Mesa draws. And within one
batch (consecutive glBegin/glEnd blocks with no state change between them) primitives are drawn
in the order they were given, clipped or not, whatever their type.
"""
from __future__ import annotations

import numpy as np

from . import scene
from .common import load_frustum, unit_view

FEATURE = "robustness"

BACKGROUND = (0.1, 0.1, 0.15, 1.0)


def _start(gl, depth_test=False):
    """Clear to the background, identity matrices, smooth shading, depth test as asked."""
    unit_view(gl, 32, 32, BACKGROUND, depth_test)


def _triangle(gl, a, b, c, colour=None):
    gl.glBegin(gl.GL_TRIANGLES)
    if colour is not None:
        gl.glColor3f(*colour)
    for v in (a, b, c):
        gl.glVertex3f(*v)
    gl.glEnd()


# -- lighting ------------------------------------------------------------------------------------

@scene(feature=FEATURE, width=32, height=32)
def lit_zero_and_tiny_normals(gl, glu, glut):
    """GL_LIGHTING with GL_NORMALIZE: a triangle with a zero normal and one with the normal
    (1e-30, 1e-30, 0), whose squared length underflows float32: Mesa lights both (a zero normal
    gets the ambient term alone), softrender must not divide by zero."""
    _start(gl, depth_test=True)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_NORMALIZE)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glNormal3d(0.0, 0.0, 0.0)
    gl.glVertex3f(-0.9, -0.9, 0.0)
    gl.glVertex3f(0.0, -0.9, 0.0)
    gl.glVertex3f(-0.45, 0.9, 0.0)
    gl.glNormal3d(1e-30, 1e-30, 0.0)
    gl.glVertex3f(0.0, -0.9, 0.0)
    gl.glVertex3f(0.9, -0.9, 0.0)
    gl.glVertex3f(0.45, 0.9, 0.0)
    gl.glEnd()
    gl.glDisable(gl.GL_NORMALIZE)
    gl.glDisable(gl.GL_LIGHTING)


@scene(feature=FEATURE, width=32, height=32)
def lit_positional_light_w0_and_huge_vertex(gl, glu, glut):
    """A positional GL_LIGHT3 (constant attenuation 2 given with glLightiv) after an oblique
    gluLookAt, and a GL_LINE_LOOP through a vertex at w = 0 and one whose x (1e300 as a double)
    is infinite in float32: its eye position is infinite in x, y and z (no NaN), so the distance
    to the light is infinite and 1/distance is 0. A lit triangle follows in the same batch."""
    _start(gl)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    glu.gluLookAt(0.3, 0.4, 0.5, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT3)
    gl.glLightfv(gl.GL_LIGHT3, gl.GL_POSITION, (0.0, 0.0, 1.0, 1.0))
    gl.glLightiv(gl.GL_LIGHT3, gl.GL_CONSTANT_ATTENUATION, [2])
    gl.glNormal3f(0.0, 0.0, 1.0)
    gl.glBegin(gl.GL_LINE_LOOP)
    gl.glVertex4f(-0.0, 0.6, -0.6, 0.0)
    gl.glVertex3d(1e300, 0.2, -0.1)
    gl.glVertex3f(-0.5, -0.5, 0.0)
    gl.glEnd()
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex3f(-0.8, -0.8, 0.0)
    gl.glVertex3f(0.8, -0.8, 0.0)
    gl.glVertex3f(0.0, 0.2, 0.0)
    gl.glEnd()
    gl.glDisable(gl.GL_LIGHTING)


# -- submission order ----------------------------------------------------------------------------

@scene(feature=FEATURE, width=32, height=32)
def order_clipped_then_unclipped(gl, glu, glut):
    """Depth test off, one batch: a red triangle that needs clipping (it pokes out on the left),
    then a green one inside the window over it, then a blue clipped one over both: each later
    triangle covers the earlier ones, clipped or not."""
    _start(gl)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1.0, 0.0, 0.0)
    for v in ((-2.0, -0.8, 0.0), (0.6, -0.8, 0.0), (0.0, 0.8, 0.0)):
        gl.glVertex3f(*v)
    gl.glColor3f(0.0, 1.0, 0.0)
    for v in ((-0.7, -0.6, 0.0), (0.7, -0.6, 0.0), (0.0, 0.6, 0.0)):
        gl.glVertex3f(*v)
    gl.glColor3f(0.0, 0.0, 1.0)
    for v in ((0.0, -0.3, 0.0), (3.0, -0.3, 0.0), (0.0, 0.3, 0.0)):
        gl.glVertex3f(*v)
    gl.glEnd()


@scene(feature=FEATURE, width=32, height=32)
def order_across_primitive_types(gl, glu, glut):
    """Depth test off, one batch of glBegin blocks of different modes and no state change between
    them: red GL_LINES, then a green GL_TRIANGLES over them, then wide yellow GL_POINTS on the
    triangle, then a blue GL_LINE_STRIP over everything: each later primitive is on top."""
    _start(gl)
    gl.glPointSize(3.0)
    gl.glBegin(gl.GL_LINES)
    gl.glColor3f(1.0, 0.0, 0.0)
    for y in (-0.5, 0.0, 0.5):
        gl.glVertex2f(-0.9, y)
        gl.glVertex2f(0.9, y + 0.1)
    gl.glEnd()
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(0.0, 1.0, 0.0)
    gl.glVertex2f(-0.6, -0.7)
    gl.glVertex2f(0.6, -0.7)
    gl.glVertex2f(0.0, 0.7)
    gl.glEnd()
    gl.glBegin(gl.GL_POINTS)
    gl.glColor3f(1.0, 1.0, 0.0)
    for x in (-0.2, 0.0, 0.2):
        gl.glVertex2f(x, -0.2)
    gl.glEnd()
    gl.glBegin(gl.GL_LINE_STRIP)
    gl.glColor3f(0.0, 0.0, 1.0)
    gl.glVertex2f(-0.8, -0.9)
    gl.glVertex2f(0.1, 0.9)
    gl.glVertex2f(0.8, -0.9)
    gl.glEnd()
    gl.glPointSize(1.0)


@scene(feature=FEATURE, width=32, height=32)
def order_clipped_lines_and_points(gl, glu, glut):
    """Depth test off: a red line clipped at both ends, a green triangle over it, then a cyan line
    clipped at one end over the triangle, then a point outside the window (dropped): lines that
    need clipping keep their place in the sequence too."""
    _start(gl)
    gl.glBegin(gl.GL_LINES)
    gl.glColor3f(1.0, 0.0, 0.0)
    gl.glVertex2f(-1.5, 0.1)
    gl.glVertex2f(1.5, 0.0)
    gl.glEnd()
    _triangle(gl, (-0.5, -0.5, 0.0), (0.5, -0.5, 0.0), (0.0, 0.5, 0.0), (0.0, 1.0, 0.0))
    gl.glBegin(gl.GL_LINES)
    gl.glColor3f(0.0, 1.0, 1.0)
    gl.glVertex2f(0.05, -2.0)
    gl.glVertex2f(0.0, 0.4)
    gl.glEnd()
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex2f(1.5, 1.5)
    gl.glEnd()


# -- overflow ------------------------------------------------------------------------------------

@scene(feature=FEATURE, width=32, height=32)
def huge_z_beside_clipped(gl, glu, glut):
    """A triangle, a line and a point with a vertex at z = 1e30 (outside the far plane), in the
    same batch as primitives that need clipping and ones wholly inside: the huge window
    coordinates must not overflow anything; the rest is drawn."""
    _start(gl, depth_test=True)
    _triangle(gl, (0.9, 0.6, 1e30), (-0.9, -0.9, 0.0), (0.2, -0.9, 0.0), (1.0, 0.0, 0.0))
    _triangle(gl, (-1.5, 0.0, 0.0), (0.5, 0.9, 0.5), (0.5, 0.2, -0.5), (0.0, 1.0, 0.0))
    gl.glBegin(gl.GL_LINES)
    gl.glColor3f(0.0, 0.0, 1.0)
    gl.glVertex3f(-0.8, 0.8, 1e30)
    gl.glVertex3f(0.8, -0.5, 0.0)
    gl.glVertex3f(-0.8, -0.95, 0.0)
    gl.glVertex3f(0.8, -0.95, 0.0)
    gl.glEnd()
    gl.glBegin(gl.GL_POINTS)
    gl.glColor3f(1.0, 1.0, 0.0)
    gl.glVertex3f(0.5, 0.5, 1e30)
    gl.glVertex3f(-0.5, 0.5, 0.0)
    gl.glEnd()


@scene(feature=FEATURE, width=32, height=32)
def huge_z_perspective(gl, glu, glut):
    """The same under a perspective frustum: vertices at z = +-1e30 and at w = 0, beside
    triangles that cross the near plane."""
    _start(gl, depth_test=True)
    load_frustum(gl)
    _triangle(gl, (0.9, 0.6, -1e30), (-2.0, -2.0, -3.0), (1.0, -2.0, -3.0), (1.0, 0.0, 0.0))
    _triangle(gl, (0.9, 0.6, 1e30), (-2.0, 1.0, -3.0), (1.0, 1.5, -3.0), (0.0, 1.0, 0.0))
    _triangle(gl, (-0.5, -0.5, -0.5), (0.5, -0.5, -4.0), (0.0, 0.5, -2.0), (0.0, 0.0, 1.0))
    gl.glBegin(gl.GL_LINES)
    gl.glColor3f(1.0, 1.0, 0.0)
    gl.glVertex3f(-0.8, 0.8, -1e30)
    gl.glVertex3f(0.8, -0.5, -2.0)
    gl.glVertex4f(0.3, 0.3, -1.0, 0.0)
    gl.glVertex3f(-0.8, -0.5, -2.0)
    gl.glEnd()


# -- NaN colours ---------------------------------------------------------------------------------

NAN = float("nan")


@scene(feature=FEATURE, width=32, height=32)
def nan_colour_current_vs_per_vertex(gl, glu, glut):
    """A NaN colour channel: llvmpipe draws it as 0 where the colour is the current value, set
    outside glBegin/glEnd (a constant of the draw: a triangle fan, a flat triangle, a line, a
    point), and as 1 where glColor was called inside glBegin/glEnd (a per-vertex attribute);
    vertices drawn before the batch's first glColor inside glBegin keep the constant rule."""
    _start(gl)
    gl.glColor3f(0.2, NAN, 0.7)            # current colour: the fan's green is 0
    gl.glBegin(gl.GL_TRIANGLE_FAN)
    for v in ((-1.0, 0.0), (0.0, 0.0), (0.0, 1.0), (-1.0, 1.0)):
        gl.glVertex2f(*v)
    gl.glEnd()
    gl.glBegin(gl.GL_TRIANGLES)            # per-vertex from here: red is 1
    gl.glColor3f(NAN, 0.2, 0.7)
    for v in ((0.0, 0.0), (1.0, 0.0), (1.0, 1.0)):
        gl.glVertex2f(*v)
    gl.glEnd()
    gl.glColor4f(0.5, 0.5, NAN, 1.0)       # outside, but the batch's colours are per-vertex now
    gl.glBegin(gl.GL_TRIANGLES)
    for v in ((0.0, 0.0), (1.0, 1.0), (0.0, 1.0)):
        gl.glVertex2f(*v)
    gl.glEnd()
    gl.glShadeModel(gl.GL_FLAT)            # a new batch: constant again
    gl.glColor3f(NAN, 0.6, 0.3)
    _triangle(gl, (-1.0, -1.0, 0.0), (0.0, -1.0, 0.0), (-1.0, 0.0, 0.0))
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glPointSize(3.0)                    # and for points and lines
    gl.glColor3f(0.9, NAN, NAN)
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex2f(0.5, -0.5)
    gl.glEnd()
    gl.glBegin(gl.GL_LINES)
    gl.glVertex2f(0.1, -0.8)
    gl.glVertex2f(0.9, -0.8)
    gl.glEnd()
    gl.glPointSize(1.0)


@scene(feature=FEATURE, width=32, height=32)
def nan_colour_arrays(gl, glu, glut):
    """Vertex arrays: with no colour array the current colour (green NaN) is a constant, NaN
    drawn as 0; with a colour array holding NaN, a per-vertex attribute, NaN drawn as 1."""
    import numpy as np
    _start(gl)
    left = np.array([(-1.0, -1.0), (0.0, -1.0), (0.0, 1.0), (-1.0, 1.0)], np.float32)
    right = left + np.float32(1.0)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, left)
    gl.glColor3f(0.2, NAN, 0.7)
    gl.glDrawArrays(gl.GL_QUADS, 0, 4)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, right - np.float32([0.0, 1.0]))
    gl.glColorPointer(3, gl.GL_FLOAT, 0, np.array([(0.2, NAN, 0.7)] * 4, np.float32))
    gl.glDrawArrays(gl.GL_QUADS, 0, 4)
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)


# -- the pixel examples ------------------------------------------------------------------

@scene(feature=FEATURE, width=32, height=32)
def huge_colour_and_huge_z_quad(gl, glu, glut):
    """glColor(0.2, 3.5e38, 0.7, 0.2) (green beyond float32's range: infinite, clamped to 1) on a
    GL_QUADS quad with a vertex at z = 1e30 (outside the far plane, so the quad is clipped), then
    a quad wholly inside."""
    _start(gl, depth_test=True)
    gl.glBegin(gl.GL_QUADS)
    gl.glColor4d(0.2, 3.5e38, 0.7, 0.2)
    gl.glVertex3f(-0.9, -0.9, 0.0)
    gl.glVertex3f(0.8, -0.7, 0.2)
    gl.glVertex3f(0.9, 0.6, 1e30)
    gl.glVertex3f(-0.7, 0.8, -0.3)
    gl.glColor3f(0.9, 0.3, 0.1)
    gl.glVertex3f(-0.5, -0.5, -0.5)
    gl.glVertex3f(0.2, -0.6, -0.5)
    gl.glVertex3f(0.3, 0.1, -0.5)
    gl.glVertex3f(-0.6, 0.2, -0.5)
    gl.glEnd()


@scene(feature=FEATURE, width=32, height=32)
def quad_strip_vertex_w2(gl, glu, glut):
    """A smooth GL_QUAD_STRIP and GL_QUADS with one vertex given as glVertex4d(-0.6, -0.2, -0.5,
    2.0): w other than 1 changes the window position and the perspective weights of the
    colours across the quad's two triangles."""
    _start(gl)
    gl.glBegin(gl.GL_QUAD_STRIP)
    for i, (x, y) in enumerate(((-0.9, -0.9), (-0.9, 0.9), (0.0, -0.8), (0.1, 0.7), (0.9, -0.9), (0.8, 0.9))):
        gl.glColor3f(*((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))[i % 3])
        if i == 2:
            gl.glVertex4d(-0.6, -0.2, -0.5, 2.0)
        else:
            gl.glVertex2f(x, y)
    gl.glEnd()


@scene(feature=FEATURE, width=32, height=32)
def enabled_colour_array_without_pointer(gl, glu, glut):
    """glVertexPointer(3, GL_DOUBLE, ...) with GL_COLOR_ARRAY enabled but no colour pointer ever
    set, then glDrawArrays(GL_QUAD_STRIP, 0, 5) and glDrawElements: Mesa reads the NULL array as
    zeros, so the strip is drawn in (0, 0, 0, 0), not in the current colour; then, lit, an
    enabled normal array without a pointer gives a zero normal (the ambient terms alone). With
    the arrays disabled again the current colour shows."""
    import numpy as np
    _start(gl)
    positions = np.array([(-0.9, -0.9, 0.0), (-0.9, 0.9, 0.0), (0.0, -0.8, 0.0), (0.1, 0.7, 0.0),
                          (0.9, -0.9, 0.0)], np.float64)
    gl.glColor3f(0.3, 0.8, 0.2)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(3, gl.GL_DOUBLE, 0, positions)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glDrawArrays(gl.GL_QUAD_STRIP, 0, 5)
    gl.glDrawElements(gl.GL_TRIANGLES, 3, gl.GL_UNSIGNED_INT, np.array([0, 2, 1], np.uint32))
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl.glVertexPointer(3, gl.GL_DOUBLE, 0, positions * 0.8)
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
    gl.glDisableClientState(gl.GL_NORMAL_ARRAY)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glVertexPointer(3, gl.GL_DOUBLE, 0, positions * 0.5)
    gl.glDrawArrays(gl.GL_QUAD_STRIP, 0, 5)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)


@scene(feature=FEATURE, width=32, height=32)
def depth_always_line_loop_then_fan(gl, glu, glut):
    """glDepthFunc(GL_ALWAYS) with a GL_LINE_LOOP, then a GL_TRIANGLE_FAN whose vertices come from
    glVertex4s, glVertex3d and glVertex3f, in one batch: every fragment passes and writes its
    depth, so the depth buffer holds the last primitive's depth at each pixel."""
    _start(gl, depth_test=True)
    gl.glDepthFunc(gl.GL_ALWAYS)
    gl.glBegin(gl.GL_LINE_LOOP)
    gl.glColor3f(1.0, 0.0, 0.0)
    gl.glVertex3f(-0.8, -0.8, 0.5)
    gl.glVertex3f(0.8, -0.6, -0.5)
    gl.glVertex3f(0.0, 0.8, 0.1)
    gl.glEnd()
    gl.glBegin(gl.GL_TRIANGLE_FAN)
    gl.glColor3f(0.0, 1.0, 0.0)
    gl.glVertex4s(0, 0, 0, 1)
    gl.glVertex3d(1.0, -0.7, 0.6)
    gl.glVertex3f(0.9, 0.9, -0.9)
    gl.glVertex4s(-1, 1, 1, 2)
    gl.glVertex3f(-0.9, -0.2, 0.3)
    gl.glEnd()
    gl.glDepthFunc(gl.GL_LESS)


@scene(feature=FEATURE, width=32, height=32)
def quad_split_after_first_colour_call(gl, glu, glut):
    """GL_QUADS under the current colour, then quads whose vertices get glColor inside
    glBegin/glEnd and one of which needs clipping: Mesa's vbo draws the vertices before the
    first glColor inside glBegin as a draw of their own (its vertex format grows there), so the
    first quads keep the ordinary split while the clipped draw's quads are split the other way.
    The first quad is concave in window space, so the split decides its pixels. Twice: as two
    blocks, and with the first glColor in the middle of one block."""
    _start(gl)
    concave = ((-0.9, -0.9), (0.0, -0.9), (-0.6, -0.6), (-0.9, 0.0))
    clipped = ((0.2, -0.9), (1.5, -0.9), (0.9, -0.2), (0.2, -0.2))
    colours = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0), (1.0, 1.0, 0.0))
    for same_block, dy in ((False, 0.0), (True, 1.0)):
        gl.glColor3f(1.0, 1.0, 1.0)
        gl.glBegin(gl.GL_QUADS)
        for x, y in concave:
            gl.glVertex2f(x, y + dy)
        if not same_block:
            gl.glEnd()
            gl.glBegin(gl.GL_QUADS)
        for (x, y), colour in zip(clipped, colours):
            gl.glColor3f(*colour)
            gl.glVertex2f(x, y + dy)
        gl.glEnd()
        gl.glFlush()


@scene(feature=FEATURE, width=32, height=32)
def quad_strip_clipped_through_w0(gl, glu, glut):
    """GL_QUAD_STRIPs with a vertex at w = 0.5 and one at w = -0.5 (the quad crosses the eye
    plane, so its draw is clipped): Mesa's clipped draw takes each quad's halves in the order
    (v2, v0, v3), (v0, v1, v3), and the second covers the first where the clipped halves overlap
    along their shared diagonal. Smooth, then flat."""
    _start(gl)
    vertices = (((0.05, 0.55, 0.41, 1.0), (-0.9559, -1.1542, -0.7847, 1.0)),
                ((0.66, 0.52, 0.17, 0.62), (-0.2605, 0.2546, -0.4069, 1.0)),
                ((1.07, 0.06, 0.43, 0.75), (-0.2607, 0.2693, -0.7078, 0.5)),
                ((0.58, 1.26, 0.55, 0.65), (-0.2512, 0.7868, -0.7402, -0.5)))
    for shade, dx in ((gl.GL_SMOOTH, 0.0), (gl.GL_FLAT, 1.1)):
        gl.glShadeModel(shade)
        gl.glBegin(gl.GL_QUAD_STRIP)
        for colour, (x, y, z, w) in vertices:
            gl.glColor4f(*colour)
            gl.glVertex4f(x + dx * w, y, z, w)
        gl.glEnd()
    gl.glShadeModel(gl.GL_SMOOTH)


@scene(feature=FEATURE, width=32, height=32)
def polygon_clipped_depth(gl, glu, glut):
    """Clipped GL_POLYGONs under GL_ALWAYS (found by a random-sequence run): Mesa's draw module
    lists a polygon's triangles as (v[i], v[i+1], v0), and the clipper starts each clipped
    polygon from that first vertex, so the order decides the new vertices' depth (up to 18
    units off with the fan order (v0, v[i], v[i+1])). Unlit, then lit with GL_NORMALIZE."""
    _start(gl, depth_test=True)
    gl.glDepthFunc(gl.GL_ALWAYS)
    gl.glBegin(gl.GL_POLYGON)
    gl.glColor4f(0.89, 0.35, 0.84, 0.6)
    for v in ((-1.0939, 0.7064, 0.9648), (-0.1403, -1.2076, -0.7492), (-0.0272, 1.0747, 0.0416)):
        gl.glVertex3f(*v)
    gl.glEnd()
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_NORMALIZE)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 0.5, 1.0, 1.0))
    gl.glBegin(gl.GL_POLYGON)
    gl.glNormal3f(0.79, -1.259, 1.199)
    gl.glVertex4f(-1.1107, 1.2649, 0.5222, 1.0)
    gl.glVertex4f(0.8463, -0.9779, -0.2691, 2.0)
    gl.glNormal3f(0.019, 0.147, 0.624)
    gl.glVertex4f(1.0355, 0.2762, -0.199, 1.0)
    gl.glVertex4f(0.2, 1.4, 0.3, 1.0)
    gl.glEnd()
    gl.glDisable(gl.GL_NORMALIZE)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glDepthFunc(gl.GL_LESS)


@scene(feature=FEATURE, width=32, height=32)
def quads_trailing_vertex_behind_eye(gl, glu, glut):
    """GL_QUADS and GL_QUAD_STRIP blocks whose whole quads lie inside the view volume but which
    end with one more vertex, at w < 0 (an incomplete quad, found by a random-sequence run):
    Mesa trims that vertex from the draw before testing for clipping, so the quads keep their
    ordinary split; the first quad is concave in window space, so the split decides its pixels."""
    _start(gl)
    colours = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0), (1.0, 1.0, 0.0), (1.0, 1.0, 1.0))
    gl.glBegin(gl.GL_QUADS)
    for (x, y, w), colour in zip(((-0.9, -0.9, 1.0), (0.0, -0.9, 1.0), (-0.6, -0.6, 1.0), (-0.9, 0.0, 1.0),
                                  (0.3, 0.2, -0.5)), colours):
        gl.glColor3f(*colour)
        gl.glVertex4f(x * w, y * w, 0.0, w)
    gl.glEnd()
    gl.glBegin(gl.GL_QUAD_STRIP)
    for (x, y, w), colour in zip(((0.1, 0.1, 1.0), (0.1, 0.9, 1.0), (0.9, 0.1, 1.0), (0.4, 0.4, 1.0),
                                  (0.5, 0.5, -0.3)), colours):
        gl.glColor3f(*colour)
        gl.glVertex4f(x * w, y * w, 0.0, w)
    gl.glEnd()


# -- draws Mesa takes that GL 1.x would not ----------------------------------------------------

@scene(feature=FEATURE, width=32, height=32)
def draw_without_vertex_array(gl, glu, glut):
    """glDrawArrays/glDrawElements with the vertex array disabled: Mesa draws every vertex at the
    position attribute's current value (0, 0, 0, 1), which glVertex outside glBegin/glEnd does
    not change: 3-pixel points at the centre of each of four viewports, in the current colour, the
    last colour of a colour array, and nothing for lines and triangles (all their vertices
    coincide). A huge count draws the same as a small one, and a negative first, which reads no
    array here, draws too."""
    _start(gl)
    gl.glPointSize(3.0)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glViewport(0, 0, 16, 16)
    gl.glDrawArrays(gl.GL_POINTS, -1, 163)           # a negative first reads no array here
    gl.glVertex3f(0.5, 0.5, 0.0)                     # outside glBegin/glEnd: no effect
    gl.glViewport(16, 0, 16, 16)
    gl.glColor3f(0.0, 1.0, 0.0)
    gl.glDrawElements(gl.GL_POINTS, 6, gl.GL_UNSIGNED_BYTE, np.array([132, 242, 36, 98, 216, 71], dtype=np.uint8))
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 30000)
    gl.glDrawArrays(gl.GL_LINES, 0, 8)
    gl.glViewport(0, 16, 16, 16)
    colours = np.array([[1, 0, 0, 1], [0, 0, 1, 1], [1, 1, 0, 1]], dtype=np.float32)
    gl.glColorPointer(4, gl.GL_FLOAT, 0, colours)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glDrawArrays(gl.GL_POINTS, 0, 3)              # the last colour wins
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    gl.glViewport(16, 16, 16, 16)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_ALWAYS)
    gl.glColor3f(0.0, 1.0, 1.0)
    gl.glDrawArrays(gl.GL_POINTS, 0, 20000)
    gl.glGetError()


@scene(feature=FEATURE, width=32, height=32)
def begin_adjacency_modes(gl, glu, glut):
    """glBegin with the adjacency modes, which Mesa's compatibility profile takes with no error
    and draws as their base primitives (the adjacent vertices unused): lines, a line strip,
    triangles and a triangle strip with adjacency, smooth colours, then flat shading."""
    _start(gl)
    points = [(-0.9, -0.9), (-0.6, -0.2), (0.2, -0.8), (0.9, -0.3), (0.4, 0.2), (-0.3, 0.5),
              (0.6, 0.8), (-0.8, 0.7), (0.0, 0.0), (0.8, -0.9)]
    colours = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (1, 0, 1), (0, 1, 1), (1, 1, 1),
               (1, 0.5, 0), (0.5, 0, 1), (0, 0.5, 0.25)]
    for shade, shift in ((gl.GL_SMOOTH, 0.0), (gl.GL_FLAT, 0.05)):
        gl.glShadeModel(shade)
        for mode in (0x0C, 0x0D, 0x0A, 0x0B):          # triangles, strip, lines, line strip
            gl.glBegin(mode)
            for (x, y), c in zip(points, colours):
                gl.glColor3f(*c)
                gl.glVertex2f(x + shift, y - shift)
            gl.glEnd()
            gl.glGetError()


@scene(feature=FEATURE, width=32, height=32)
def quad_split_after_first_normal_call(gl, glu, glut):
    """The first glNormal inside glBegin/glEnd, lighting off, starts a new draw in Mesa's vbo as
    the first glColor does: a GL_QUADS block whose first quad has a vertex at w = 0 (it needs
    clipping) and whose second quad follows a glNormal3b; each part takes its own quad split, so
    the second quad is split as an unclipped one. (Found by the fuzzer, seed 0 sequence 39.)"""
    _start(gl)
    gl.glColor3f(1.0, 0.5, 0.0)
    gl.glBegin(gl.GL_QUADS)
    gl.glVertex4s(1, 1, 0, 0)
    gl.glVertex3f(-0.01, 0.599, -0.064)
    gl.glVertex2iv([0, 0])
    gl.glVertex3f(-0.26, -0.505, -0.111)
    gl.glNormal3b(127, 0, -127)
    gl.glVertex4i(0, 1, 0, 1)
    gl.glVertex2f(0.158, 0.965)
    gl.glVertex3sv([-1, 1, -1])
    gl.glVertex2d(-0.375, 0.351)
    gl.glEnd()
    gl.glGetError()


@scene(feature=FEATURE, width=32, height=32)
def quad_strip_split_after_first_colour_call_lit(gl, glu, glut):
    """Lit, without colour material (lighting does not read the colour): a GL_QUAD_STRIP whose
    last vertex lies past the right edge (it needs clipping). The first glNormal (after two
    vertices) and the first glColor (after four) each start a new draw in Mesa's vbo, and each
    draw decides on its own whether its quads' halves come in the clipped order: the first quad,
    drawn before the clipped vertex, keeps the unclipped order. (Found by the fuzzer, seed 7
    sequence 19.)"""
    _start(gl)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glBegin(gl.GL_QUAD_STRIP)
    gl.glVertex3d(-0.969, 0.451, 0.522)
    gl.glVertex2d(0.332, -0.286)
    gl.glNormal3f(0.744, -0.253, 0.627)
    gl.glVertex2i(1, 0)
    gl.glVertex3i(0, -1, 0)
    gl.glColor3fv([0.39, 0.986, 0.424])
    gl.glVertex2d(0.202, -0.794)
    gl.glVertex3d(1.014, 0.038, -0.291)
    gl.glEnd()
    gl.glGetError()


@scene(feature=FEATURE, width=32, height=32)
def rotated_sliver_clipped_by_near_and_far(gl, glu, glut):
    """A thin triangle cut by the near and far planes, under glRotatef(285, 0.606, 0.081, 0.481):
    its depth is llvmpipe's only when glRotate's matrix is Mesa's to the bit. Mesa's glRotate takes
    libm's sinf and cosf, which numpy's float32 sin and cos miss by one ulp for about a quarter of
    the angles, and a sliver's depth plane turns one ulp of the matrix into tens of depth units."""
    _start(gl, depth_test=True)
    load_frustum(gl, far=3.0)
    gl.glTranslatef(0.0, 0.0, -3.0)
    gl.glRotatef(285.0, 0.606, 0.081, 0.481)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(0.9, 0.6, 0.2)
    gl.glVertex3f(0.386, -2.583, 1.517)
    gl.glVertex3f(-1.764, -1.087, -7.565)
    gl.glVertex3f(3.744, 2.524, -11.695)
    gl.glEnd()
