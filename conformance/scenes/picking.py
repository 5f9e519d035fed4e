"""Picking by selection and feedback: glRenderMode(GL_SELECT) with gluPickMatrix over named
objects (overlapping, clipped by the frustum and a user plane, culled, transformed, hierarchical
names), points, lines and polygon modes; glRenderMode(GL_FEEDBACK) in each buffer type with
glPassThrough, line reset tokens and the pixel calls' tokens; overflow and the calls' errors.

What these scenes compare is mostly not pixels: each glRenderMode result (hit records, feedback
records) is an output, names and tokens equal to llvmpipe's, depths and values equal or within
softpipe's spread (conformance/metrics.py render_mode_comparison). Scenes that pick also draw
the frame afterwards, so the pixels are compared too.
"""
from __future__ import annotations

import math

from . import scene
from .common import PALETTE, clear

FEATURE = "picking"
W = H = 48
BACKGROUND = (0.1, 0.1, 0.15, 1.0)


def _camera(gl, glu, pick=None):
    """A perspective camera; `pick` (x, y, size): gluPickMatrix about that window point first."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    if pick is not None:
        x, y, size = pick
        glu.gluPickMatrix(x, y, size, size, [0, 0, W, H])
    gl.glFrustum(-1.0, 1.0, -1.0, 1.0, 1.5, 8.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def _quad(gl, x0, y0, x1, y1, z, colour):
    gl.glColor3f(*colour)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1)):
        gl.glVertex3f(x, y, z)
    gl.glEnd()


def _objects(gl):
    """Named objects: 1 a red quad in front, 2 a green triangle behind it (rotated), 3 a blue
    quad tilted through the near plane (clipped), 4 a back-facing triangle (culled when culling is
    on), 5 a yellow quad half outside the left plane, 6 a strip cut by the user plane x < 1."""
    gl.glLoadName(1)
    _quad(gl, -1.0, -1.0, 0.6, 0.4, -3.0, PALETTE[0])
    gl.glLoadName(2)
    gl.glPushMatrix()
    gl.glTranslatef(0.3, 0.2, -4.5)
    gl.glRotatef(25.0, 0.3, 0.2, 1.0)
    gl.glColor3f(*PALETTE[1])
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex3f(-1.5, -1.2, 0.0)
    gl.glVertex3f(1.6, -0.9, 0.4)
    gl.glVertex3f(0.1, 1.7, -0.6)
    gl.glEnd()
    gl.glPopMatrix()
    gl.glLoadName(3)
    gl.glColor3f(*PALETTE[2])
    gl.glBegin(gl.GL_QUADS)
    for x, y, z in ((0.2, -1.4, -1.0), (1.4, -1.4, -1.0), (1.4, -0.2, -3.5), (0.2, -0.2, -3.5)):
        gl.glVertex3f(x, y, z)
    gl.glEnd()
    gl.glLoadName(4)
    gl.glColor3f(*PALETTE[4])
    gl.glBegin(gl.GL_TRIANGLES)                     # clockwise seen from the eye
    gl.glVertex3f(-1.2, 0.6, -2.5)
    gl.glVertex3f(-0.2, 1.4, -2.5)
    gl.glVertex3f(0.4, 0.5, -2.5)
    gl.glEnd()
    gl.glLoadName(5)
    _quad(gl, -3.5, -0.4, -1.2, 0.9, -3.2, PALETTE[3])
    gl.glLoadName(6)
    gl.glColor3f(*PALETTE[5])
    gl.glBegin(gl.GL_TRIANGLE_STRIP)
    for i in range(6):
        gl.glVertex3f(0.4 + 0.35 * i, 0.7 + 0.5 * (i % 2), -3.8 - 0.2 * i)
    gl.glEnd()


def _select(gl, glu, draw, pick, size=256):
    """One select pass about `pick` (or the whole view for None); its records are an output."""
    gl.glSelectBuffer(size)
    gl.glRenderMode(gl.GL_SELECT)
    gl.glInitNames()
    gl.glPushName(0)
    _camera(gl, glu, pick)
    draw(gl)
    gl.glRenderMode(gl.GL_RENDER)


def _frame(gl, glu, draw):
    """The scene drawn normally, for the pixels."""
    clear(gl, BACKGROUND)
    _camera(gl, glu)
    draw(gl)


def _user_plane(gl):
    gl.glClipPlane(gl.GL_CLIP_PLANE0, (-1.0, 0.0, 0.0, 1.0))     # keeps x <= 1 (eye space)
    gl.glEnable(gl.GL_CLIP_PLANE0)


# Window points to pick at: object centres, overlaps, edges and corners, a miss
PICKS = ((16, 20), (24, 24), (33, 14), (12, 33), (3, 26), (40, 34), (47, 47), (0, 0), (31, 31))


@scene(feature=FEATURE, width=W, height=H)
def picking_select_pick_matrix(gl, glu, glut):
    """gluPickMatrix 5x5 regions at nine window points over six named objects (overlapping, one clipped by the near plane, one half outside the frustum): the hit records, then the frame with depth test."""
    gl.glViewport(0, 0, W, H)
    gl.glEnable(gl.GL_DEPTH_TEST)
    for x, y in PICKS:
        _select(gl, glu, _objects, (x, y, 5.0))
    _frame(gl, glu, _objects)


@scene(feature=FEATURE, width=W, height=H)
def picking_select_culled_clipped(gl, glu, glut):
    """Select with back faces culled (object 4 gives no hit), a user clip plane cutting objects 3 and 6, the whole view and 3x3 picks; polygon offset (its factor moves the hit depths, its units do not in Mesa's select mode)."""
    gl.glViewport(0, 0, W, H)
    gl.glEnable(gl.GL_CULL_FACE)
    _user_plane(gl)
    _select(gl, glu, _objects, None)
    for x, y in PICKS[:5]:
        _select(gl, glu, _objects, (x, y, 3.0))
    gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
    gl.glPolygonOffset(1.5, 4.0)
    _select(gl, glu, _objects, None)
    gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)
    gl.glEnable(gl.GL_DEPTH_TEST)
    _frame(gl, glu, _objects)


def _robot(gl):
    """Hierarchical names: a body (1) with two arms (1 2, 1 3), each with a hand (1 2 4 ...),
    drawn with glPushName/glPopName under nested transforms; glLoadName replaces the top."""
    gl.glPushName(1)
    _quad(gl, -0.5, -0.8, 0.5, 0.6, -4.0, PALETTE[6])
    for side, name in ((-1.0, 2), (1.0, 3)):
        gl.glPushMatrix()
        gl.glTranslatef(0.55 * side, 0.4, -4.0)
        gl.glRotatef(-40.0 * side, 0.0, 0.0, 1.0)
        gl.glPushName(name)
        _quad(gl, -0.12, -0.9, 0.12, 0.0, 0.1, PALETTE[7])
        gl.glTranslatef(0.0, -0.9, 0.2)
        gl.glPushName(4)
        _quad(gl, -0.2, -0.3, 0.2, 0.0, 0.0, PALETTE[8])
        gl.glLoadName(5)                  # the same hand, renamed: a second record
        _quad(gl, -0.1, -0.45, 0.1, -0.3, 0.1, PALETTE[9])
        gl.glPopName()
        gl.glPopName()
        gl.glPopMatrix()
    gl.glPopName()


@scene(feature=FEATURE, width=W, height=H)
def picking_select_hierarchy(gl, glu, glut):
    """Hierarchical names: glPushName/glPopName/glLoadName down a body, two arms and hands under nested transforms; picks on each part, the whole view, then the frame."""
    gl.glViewport(0, 0, W, H)
    for pick in ((24, 24, 4.0), (13, 22, 4.0), (34, 22, 4.0), (8, 12, 6.0), (39, 12, 6.0), None):
        _select(gl, glu, _robot, pick)
    gl.glEnable(gl.GL_DEPTH_TEST)
    _frame(gl, glu, _robot)


def _points_lines(gl):
    """Named points (one outside the frustum), lines crossing the side planes, a line strip and
    loop, then polygons in the current polygon mode with an inner edge hidden by glEdgeFlag."""
    gl.glLoadName(10)
    gl.glPointSize(3.0)
    gl.glBegin(gl.GL_POINTS)
    for x, y, z in ((-0.5, 0.5, -2.0), (0.7, -0.3, -5.0), (4.0, 0.0, -2.0)):
        gl.glVertex3f(x, y, z)
    gl.glEnd()
    gl.glLoadName(11)
    gl.glBegin(gl.GL_LINES)
    gl.glVertex3f(-3.0, -0.6, -2.5)
    gl.glVertex3f(0.5, -0.2, -4.0)
    gl.glVertex3f(0.9, 0.9, -2.0)
    gl.glVertex3f(2.5, 1.9, -6.0)
    gl.glEnd()
    gl.glLoadName(12)
    gl.glBegin(gl.GL_LINE_LOOP)
    for i in range(5):
        a = 2 * math.pi * i / 5
        gl.glVertex3f(0.8 * math.cos(a) - 0.6, 0.8 * math.sin(a) - 0.9, -3.0 - 0.3 * i)
    gl.glEnd()
    gl.glLoadName(13)
    gl.glBegin(gl.GL_POLYGON)
    gl.glEdgeFlag(gl.GL_TRUE)
    gl.glVertex3f(0.1, 0.1, -2.2)
    gl.glVertex3f(1.2, 0.2, -2.6)
    gl.glEdgeFlag(gl.GL_FALSE)
    gl.glVertex3f(1.3, 1.1, -3.0)
    gl.glEdgeFlag(gl.GL_TRUE)
    gl.glVertex3f(0.5, 1.4, -3.0)
    gl.glEnd()
    gl.glLoadName(14)
    _quad(gl, -1.3, 0.2, -0.4, 1.2, -3.5, PALETTE[10])


@scene(feature=FEATURE, width=W, height=H)
def picking_select_points_lines_modes(gl, glu, glut):
    """Points and lines in select mode (points drop whole on their centre), then the polygons in polygon mode LINE and POINT (hidden edges and corners give no hit), picks and whole views, then the frame."""
    gl.glViewport(0, 0, W, H)
    for pick in (None, (14, 30, 3.0), (30, 33, 3.0), (37, 36, 3.0)):
        _select(gl, glu, _points_lines, pick)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    for pick in (None, (34, 34, 3.0), (30, 26, 3.0)):
        _select(gl, glu, _points_lines, pick)
    gl.glPolygonMode(gl.GL_FRONT, gl.GL_POINT)
    gl.glPolygonMode(gl.GL_BACK, gl.GL_FILL)
    _select(gl, glu, _points_lines, None)
    _frame(gl, glu, _points_lines)


@scene(feature=FEATURE, width=W, height=H)
def picking_select_overflow(gl, glu, glut):
    """Selection buffers too small for the hits (glRenderMode returns -1: PyOpenGL raises GLError GL_STACK_OVERFLOW), one exactly the records' size, and the counts after each."""
    gl.glViewport(0, 0, W, H)
    for size in (5, 12, 1, 34, 33):
        _select(gl, glu, _objects, None, size=size)
        gl.glGetIntegerv(gl.GL_SELECTION_BUFFER_SIZE)
        gl.glGetIntegerv(gl.GL_NAME_STACK_DEPTH)
    gl.glGetError()


def _feedback(gl, glu, type_, draw, size=2048):
    gl.glFeedbackBuffer(size, type_)
    gl.glRenderMode(gl.GL_FEEDBACK)
    _camera(gl, glu)
    draw(gl)
    gl.glRenderMode(gl.GL_RENDER)


def _coloured(gl):
    """Smooth-coloured triangles (one clipped by the near plane), a line, a point, with
    per-vertex texture coordinates; a fan and a quad strip."""
    gl.glBegin(gl.GL_TRIANGLES)
    for i, (x, y, z) in enumerate(((-1.0, -1.0, -3.0), (0.8, -0.8, -2.0), (0.0, 0.9, -1.0),
                                   (-1.5, 0.5, -4.0), (-0.4, 0.2, -3.0), (-0.9, 1.4, -5.0))):
        gl.glColor4f(*PALETTE[i], 0.25 + 0.1 * i)
        gl.glTexCoord2f(0.1 * i, 1.0 - 0.15 * i)
        gl.glVertex3f(x, y, z)
    gl.glEnd()
    gl.glBegin(gl.GL_LINES)
    gl.glColor3f(1.0, 0.5, 0.25)
    gl.glVertex3f(-1.2, -0.2, -2.0)
    gl.glColor3f(0.2, 0.4, 0.9)
    gl.glVertex3f(1.2, 0.4, -6.0)
    gl.glEnd()
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex3f(0.3, 0.3, -2.5)
    gl.glEnd()
    gl.glBegin(gl.GL_TRIANGLE_FAN)
    for i in range(5):
        gl.glColor3f(*PALETTE[i + 3])
        gl.glVertex3f(0.9 + 0.5 * math.cos(0.6 * i), -0.9 + 0.5 * math.sin(0.6 * i), -3.0)
    gl.glEnd()
    gl.glBegin(gl.GL_QUAD_STRIP)
    for i in range(6):
        gl.glVertex3f(-1.6 + 0.3 * (i // 2), -1.5 + 0.4 * (i % 2), -3.0 - 0.2 * i)
    gl.glEnd()


@scene(feature=FEATURE, width=W, height=H)
def picking_feedback_types(gl, glu, glut):
    """The same smooth-coloured primitives (triangles, one clipped, a line, a point, a fan, a quad strip) in feedback mode in each buffer type: GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE, GL_4D_COLOR_TEXTURE."""
    gl.glViewport(0, 0, W, H)
    for type_ in (gl.GL_2D, gl.GL_3D, gl.GL_3D_COLOR, gl.GL_3D_COLOR_TEXTURE, gl.GL_4D_COLOR_TEXTURE):
        _feedback(gl, glu, type_, _coloured)
        gl.glGetIntegerv(gl.GL_FEEDBACK_BUFFER_TYPE)


@scene(feature=FEATURE, width=W, height=H)
def picking_feedback_lit_textured(gl, glu, glut):
    """Feedback colours and texture coordinates as the vertex stage gives them: lit (two-sided, a back face takes the back colour), texture unit 0 with its matrix and texgen while it textures, the vertex's own coordinates while it does not."""
    gl.glViewport(0, 0, W, H)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glTranslatef(0.5, 0.25, 0.0)
    gl.glScalef(2.0, 1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    _feedback(gl, glu, gl.GL_3D_COLOR_TEXTURE, _coloured)           # texture off: no matrix
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(range(16)))
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glEnable(gl.GL_TEXTURE_2D)
    _feedback(gl, glu, gl.GL_3D_COLOR_TEXTURE, _coloured)           # the matrix applies
    gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR)
    gl.glEnable(gl.GL_TEXTURE_GEN_S)
    _feedback(gl, glu, gl.GL_4D_COLOR_TEXTURE, _coloured)
    gl.glDisable(gl.GL_TEXTURE_GEN_S)
    gl.glDisable(gl.GL_TEXTURE_2D)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_TRUE)
    gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.2, 0.9, 0.3, 1.0))
    gl.glNormal3f(0.3, 0.4, 0.866)
    _feedback(gl, glu, gl.GL_3D_COLOR, _objects)


def _unfilled(gl):
    """Polygon-mode shapes for line reset tokens: separate triangles, a strip, a fan, quads, a
    polygon with an edge flag off; then a line strip and separate lines (no reset in Mesa)."""
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex3f(-1.0, -1.0, -3.0)
    gl.glVertex3f(-0.2, -1.0, -3.0)
    gl.glVertex3f(-0.6, -0.3, -3.0)
    gl.glVertex3f(0.0, -1.0, -3.0)
    gl.glVertex3f(0.8, -1.0, -3.0)
    gl.glVertex3f(0.4, -0.3, -3.0)
    gl.glEnd()
    gl.glBegin(gl.GL_TRIANGLE_STRIP)
    for i in range(5):
        gl.glVertex3f(-1.0 + 0.3 * i, 0.0 + 0.3 * (i % 2), -3.0)
    gl.glEnd()
    gl.glBegin(gl.GL_QUADS)
    for x0 in (0.3, 0.8):
        for x, y in ((x0, 0.0), (x0 + 0.4, 0.0), (x0 + 0.4, 0.4), (x0, 0.4)):
            gl.glVertex3f(x, y, -3.0)
    gl.glEnd()
    gl.glBegin(gl.GL_POLYGON)
    for i in range(6):
        gl.glEdgeFlag(gl.GL_FALSE if i == 3 else gl.GL_TRUE)
        a = 2 * math.pi * i / 6
        gl.glVertex3f(-0.4 + 0.4 * math.cos(a), 0.9 + 0.3 * math.sin(a), -3.0)
    gl.glEnd()
    gl.glEdgeFlag(gl.GL_TRUE)
    gl.glBegin(gl.GL_LINE_STRIP)
    for i in range(4):
        gl.glVertex3f(0.3 + 0.2 * i, 0.7 + 0.2 * (i % 2), -3.0)
    gl.glEnd()


@scene(feature=FEATURE, width=W, height=H)
def picking_feedback_line_reset(gl, glu, glut):
    """Feedback of polygon mode LINE (GL_LINE_RESET_TOKEN first on each primitive's edges, none inside quads and polygons, hidden edges left out), with line stipple on (feedback ignores it), then polygon mode POINT and front LINE / back FILL with culling."""
    gl.glViewport(0, 0, W, H)
    gl.glEnable(gl.GL_LINE_STIPPLE)
    gl.glLineStipple(2, 0x0F0F)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    _feedback(gl, glu, gl.GL_2D, _unfilled)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_POINT)
    _feedback(gl, glu, gl.GL_3D, _unfilled)
    gl.glPolygonMode(gl.GL_FRONT, gl.GL_LINE)
    gl.glPolygonMode(gl.GL_BACK, gl.GL_FILL)
    gl.glEnable(gl.GL_CULL_FACE)
    gl.glCullFace(gl.GL_FRONT)
    _feedback(gl, glu, gl.GL_2D, _objects)
    gl.glCullFace(gl.GL_BACK)
    _feedback(gl, glu, gl.GL_2D, _objects)


def _pixels(gl):
    """glPassThrough markers between the pixel calls: glBitmap (moving the raster position),
    glDrawPixels, glCopyPixels at a valid raster position, then at an invalid one."""
    gl.glPassThrough(1.0)
    gl.glColor3f(0.9, 0.3, 0.1)
    gl.glRasterPos3f(-0.5, -0.25, -2.5)
    gl.glBitmap(8, 2, 0.0, 0.0, 3.5, -1.25, bytes(range(8)))
    gl.glBitmap(0, 0, 0.0, 0.0, 2.0, 2.0, None)
    gl.glPassThrough(2.5)
    gl.glDrawPixels(2, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(range(8)))
    gl.glCopyPixels(0, 0, 2, 2, gl.GL_COLOR)
    gl.glRasterPos3f(9.0, 0.0, -2.0)                 # outside the frustum: invalid
    gl.glBitmap(8, 2, 0.0, 0.0, 1.0, 1.0, bytes(range(8)))
    gl.glDrawPixels(2, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(range(8)))
    gl.glPassThrough(-3.0)


@scene(feature=FEATURE, width=W, height=H)
def picking_feedback_pixels_passthrough(gl, glu, glut):
    """GL_BITMAP_TOKEN, GL_DRAW_PIXEL_TOKEN and GL_COPY_PIXEL_TOKEN with the raster position (moved by glBitmap, none while invalid) and glPassThrough, in GL_4D_COLOR_TEXTURE and GL_2D; the raster positions as hits in select mode."""
    gl.glViewport(0, 0, W, H)
    gl.glTexCoord4f(0.25, 0.5, 0.75, 2.0)
    _feedback(gl, glu, gl.GL_4D_COLOR_TEXTURE, _pixels)
    _feedback(gl, glu, gl.GL_2D, _pixels)
    _select(gl, glu, _pixels, None)
    gl.glGetFloatv(gl.GL_CURRENT_RASTER_POSITION)


@scene(feature=FEATURE, width=W, height=H)
def picking_feedback_overflow(gl, glu, glut):
    """Feedback buffers too small (glRenderMode returns -1: PyOpenGL raises GLError GL_STACK_OVERFLOW) and one exactly the values' size; glPassThrough outside feedback mode writes nothing."""
    gl.glViewport(0, 0, W, H)
    gl.glPassThrough(5.0)
    for size in (3, 40, 52, 53):
        _feedback(gl, glu, gl.GL_3D, _unfilled, size=size)
        gl.glGetIntegerv(gl.GL_FEEDBACK_BUFFER_SIZE)


@scene(feature=FEATURE, width=W, height=H)
def picking_errors(gl, glu, glut):
    """Mesa's errors: name calls outside select mode (ignored), glLoadName on an empty stack, glPopName underflow, glPushName overflow at 64, glSelectBuffer in select mode, glFeedbackBuffer in feedback mode, a bad feedback type, glRenderMode of a bad mode and of a mode without its buffer, calls inside glBegin/glEnd; the state queries after each."""
    def state():
        for pname in (gl.GL_RENDER_MODE, gl.GL_NAME_STACK_DEPTH, gl.GL_MAX_NAME_STACK_DEPTH,
                      gl.GL_SELECTION_BUFFER_SIZE, gl.GL_FEEDBACK_BUFFER_SIZE, gl.GL_FEEDBACK_BUFFER_TYPE):
            gl.glGetIntegerv(pname)
        gl.glGetError()
    gl.glPushName(3)
    gl.glPopName()
    gl.glPopName()
    gl.glLoadName(4)
    state()
    gl.glRenderMode(gl.GL_SELECT)              # no buffer yet: an error, the mode changes all the same
    state()
    gl.glRenderMode(gl.GL_RENDER)              # PyOpenGL finds no buffer to parse
    gl.glSelectBuffer(64)
    gl.glRenderMode(gl.GL_SELECT)
    gl.glLoadName(1)
    state()
    gl.glPopName()
    state()
    for i in range(66):
        gl.glPushName(i)
    state()
    gl.glSelectBuffer(16)
    state()
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glPushName(1)
    gl.glVertex2f(0.0, 0.0)
    gl.glEnd()
    state()
    gl.glRenderMode(0x1C03)                    # not a mode: the hits are dropped
    state()
    gl.glRenderMode(gl.GL_RENDER)
    gl.glFeedbackBuffer(8, 0x0605)             # not a type
    state()
    gl.glFeedbackBuffer(8, gl.GL_3D)
    gl.glRenderMode(gl.GL_FEEDBACK)
    gl.glFeedbackBuffer(16, gl.GL_2D)
    gl.glPassThrough(1.0)
    state()
    gl.glBegin(gl.GL_POINTS)
    gl.glPassThrough(2.0)
    gl.glEnd()
    state()
    gl.glRenderMode(gl.GL_RENDER)
    state()


@scene(feature=FEATURE, width=W, height=H)
def picking_display_list(gl, glu, glut):
    """Name calls and glPassThrough compiled into a display list (glRenderMode and glSelectBuffer in the list run at once), then the list called in select and feedback mode."""
    gl.glViewport(0, 0, W, H)
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glSelectBuffer(128)
    gl.glRenderMode(gl.GL_SELECT)          # runs now, not in the list
    gl.glPassThrough(9.0)
    gl.glPushName(20)
    _quad(gl, -1.0, -1.0, 0.5, 0.5, -3.0, PALETTE[0])
    gl.glLoadName(21)
    _quad(gl, -0.5, -0.5, 1.0, 1.0, -4.0, PALETTE[1])
    gl.glPopName()
    gl.glEndList()
    gl.glRenderMode(gl.GL_RENDER)
    gl.glInitNames()
    _camera(gl, glu)
    gl.glRenderMode(gl.GL_SELECT)
    gl.glInitNames()
    gl.glCallList(1)
    gl.glRenderMode(gl.GL_RENDER)
    gl.glFeedbackBuffer(256, gl.GL_3D)
    gl.glRenderMode(gl.GL_FEEDBACK)
    gl.glCallList(1)
    gl.glRenderMode(gl.GL_RENDER)
    clear(gl, BACKGROUND)
    gl.glCallList(1)


# -- the bench: a select pass over a 10,000-triangle scene ----------------------------------------
BENCH_W, BENCH_H = 320, 240
BENCH_OBJECTS = 20                          # named meshes of 25 x 10 quads: 10,000 triangles


def _bench_mesh():
    """20 wavy grids of 500 triangles each (10,000 in all), float32 (x, y, z) per vertex, one
    object after another as glDrawArrays reads them."""
    import numpy as np
    x, y = np.meshgrid(np.linspace(-1.0, 1.0, 26, dtype=np.float32),
                       np.linspace(-1.0, 1.0, 11, dtype=np.float32))
    objects = []
    for k in range(BENCH_OBJECTS):
        ox, oy = (k % 5) - 2.0, (k // 5) - 1.5
        z = -6.0 + 0.3 * np.sin(3.0 * x + k) * np.cos(2.0 * y)
        grid = np.stack([0.45 * x + ox, 0.45 * y + oy, z], axis=-1)
        a, b = grid[:-1, :-1], grid[:-1, 1:]
        c, d = grid[1:, :-1], grid[1:, 1:]
        objects.append(np.stack([a, b, d, a, d, c], axis=2).reshape(-1, 3))
    return np.ascontiguousarray(np.concatenate(objects), dtype=np.float32)


def bench_select_setup(gl, glu, glut):
    mesh = _bench_mesh()
    gl.glViewport(0, 0, BENCH_W, BENCH_H)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, mesh)


def bench_select_frame(gl, glu, glut):
    """One select pass: a 9x9 pick region at the window's centre over the 20 named meshes."""
    per_object = len(_bench_mesh()) // BENCH_OBJECTS
    gl.glSelectBuffer(512)
    gl.glRenderMode(gl.GL_SELECT)
    gl.glInitNames()
    gl.glPushName(0)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPickMatrix(BENCH_W / 2, BENCH_H / 2, 9.0, 9.0, [0, 0, BENCH_W, BENCH_H])
    glu.gluPerspective(45.0, BENCH_W / BENCH_H, 1.0, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    for k in range(BENCH_OBJECTS):
        gl.glLoadName(k + 1)
        gl.glDrawArrays(gl.GL_TRIANGLES, k * per_object, per_object)
    gl.glRenderMode(gl.GL_RENDER)
