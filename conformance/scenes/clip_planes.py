"""User clip planes: glClipPlane (stored in eye space by the modelview at the call), glEnable of
GL_CLIP_PLANE0..7, clipping of triangles and lines with interpolated colours, points dropped on
their centre, together with the frustum planes; glGetClipPlane and the errors of both calls.
"""
from __future__ import annotations

import math

from . import scene
from .common import clear, load_frustum, load_ortho, reset_point_line_size, set_depth_test
from .lighting import _light, camera, draw_sphere_arrays, draw_sphere_immediate

FEATURE = "clip_planes"
BACKGROUND = (0.1, 0.1, 0.15, 1.0)


def _lit_sphere_camera(gl, glu, w, h):
    camera(gl, glu, w, h)
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glEnable(gl.GL_LIGHTING)
    _light(gl, 0, (1.0, 1.0, 1.0, 0.0))


@scene(feature=FEATURE, width=96, height=64)
def clip_plane_cuts_lit_sphere(gl, glu, glut):
    """One oblique plane, set under the camera's modelview, cuts a lit sphere of quads (glBegin) and one drawn with vertex arrays."""
    _lit_sphere_camera(gl, glu, 96, 64)
    gl.glClipPlane(gl.GL_CLIP_PLANE0, (1.0, 0.4, -0.3, 1.1))
    gl.glEnable(gl.GL_CLIP_PLANE0)
    gl.glPushMatrix()
    gl.glTranslatef(-1.2, 0.0, 0.0)
    gl.glRotatef(30.0, 1.0, 0.0, 0.0)
    draw_sphere_immediate(gl, math.pi / 16)
    gl.glPopMatrix()
    gl.glPushMatrix()
    gl.glTranslatef(1.2, 0.0, 0.0)
    draw_sphere_arrays(gl, math.pi / 16)
    gl.glPopMatrix()


@scene(feature=FEATURE, width=96, height=64)
def clip_planes_several_cut_lit_sphere(gl, glu, glut):
    """Three planes (0, 2 and 5), each set under a different modelview (rotated, translated, scaled), carve one lit sphere; plane 1 is set but left disabled."""
    _lit_sphere_camera(gl, glu, 96, 64)
    gl.glPushMatrix()
    gl.glRotatef(40.0, 0.0, 0.0, 1.0)
    gl.glClipPlane(gl.GL_CLIP_PLANE0, (1.0, 0.0, 0.0, 0.5))
    gl.glPopMatrix()
    gl.glClipPlane(gl.GL_CLIP_PLANE1, (0.0, 1.0, 0.0, -0.2))
    gl.glPushMatrix()
    gl.glTranslatef(0.0, 0.3, 0.0)
    gl.glClipPlane(gl.GL_CLIP_PLANE2, (0.0, -1.0, 0.0, 0.5))
    gl.glPopMatrix()
    gl.glPushMatrix()
    gl.glScalef(2.0, 1.0, 0.5)
    gl.glRotatef(-25.0, 0.0, 1.0, 0.0)
    gl.glClipPlane(gl.GL_CLIP_PLANE5, (-1.0, 0.0, 0.2, 0.6))
    gl.glPopMatrix()
    for plane in (gl.GL_CLIP_PLANE0, gl.GL_CLIP_PLANE2, gl.GL_CLIP_PLANE5):
        gl.glEnable(plane)
    gl.glRotatef(20.0, 1.0, 0.0, 0.0)
    gl.glScalef(1.4, 1.4, 1.4)
    draw_sphere_immediate(gl, math.pi / 16)


@scene(feature=FEATURE, width=64, height=64)
def clip_planes_lines_and_points(gl, glu, glut):
    """Smooth lines (GL_LINES and a GL_LINE_STRIP, one wide), and a row of large points, cut by two planes in glOrtho: lines end on the planes with interpolated colours, points go whole or not at all."""
    gl.glViewport(0, 0, 64, 64)
    clear(gl, BACKGROUND)
    load_ortho(gl, -1.0, 1.0, -1.0, 1.0, -1.0, 1.0)
    set_depth_test(gl, False)
    reset_point_line_size(gl)
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glClipPlane(gl.GL_CLIP_PLANE3, (1.0, 0.0, 0.0, 0.43))        # x >= -0.43
    gl.glClipPlane(gl.GL_CLIP_PLANE4, (-0.6, -1.0, 0.0, 0.61))      # below a slanted line
    gl.glEnable(gl.GL_CLIP_PLANE3)
    gl.glEnable(gl.GL_CLIP_PLANE4)
    gl.glBegin(gl.GL_LINES)
    for i in range(6):
        y = -0.9 + 0.3 * i
        gl.glColor3f(1.0, 0.2 * i, 0.0)
        gl.glVertex2f(-0.95, y)
        gl.glColor3f(0.0, 0.3, 1.0)
        gl.glVertex2f(0.95, y + 0.1)
    gl.glEnd()
    gl.glLineWidth(3.0)
    gl.glBegin(gl.GL_LINE_STRIP)
    for i, (x, y) in enumerate(((-0.9, -0.7), (-0.2, 0.9), (0.3, -0.95), (0.9, 0.8))):
        gl.glColor3f(0.2 + 0.25 * i, 1.0, 0.5)
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glPointSize(5.0)
    gl.glBegin(gl.GL_POINTS)
    for i in range(9):
        gl.glColor3f(1.0, 1.0, 0.1 * i)
        gl.glVertex2f(-0.8 + 0.2 * i, 0.2 - 0.12 * i)
    gl.glEnd()


@scene(feature=FEATURE, width=80, height=80)
def clip_planes_with_frustum(gl, glu, glut):
    """Perspective: smooth triangles crossing the near plane and the sides are cut by those and by two user planes at once; a plane set before the projection changes still clips where the eye-space plane is; depth tested."""
    gl.glViewport(0, 0, 80, 80)
    clear(gl, BACKGROUND)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.5, 0.0, 0.0)
    gl.glRotatef(15.0, 0.0, 1.0, 0.0)
    gl.glClipPlane(gl.GL_CLIP_PLANE0, (1.0, 0.5, 0.0, 0.7))
    gl.glLoadIdentity()
    gl.glClipPlane(gl.GL_CLIP_PLANE0 + 7, (0.1, 0.0, 1.0, 5.0))     # z >= -5 - x/10
    gl.glEnable(gl.GL_CLIP_PLANE0)
    gl.glEnable(gl.GL_CLIP_PLANE0 + 7)
    load_frustum(gl, near=1.0, far=8.0)       # a new projection; the planes stay in eye space
    set_depth_test(gl, True, gl.GL_LESS)
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glBegin(gl.GL_TRIANGLES)
    for (x, y, z), c in (((-4.0, -1.5, -0.5), (1, 0, 0)), ((3.5, -1.0, -6.0), (0, 1, 0)),
                         ((-0.5, 2.5, -3.0), (0, 0, 1)),
                         ((-2.0, 1.8, -2.5), (1, 1, 0)), ((2.5, 0.5, -0.2), (1, 0, 1)),
                         ((0.5, -2.0, -4.0), (0, 1, 1))):
        gl.glColor3f(*c)
        gl.glVertex3f(x, y, z)
    gl.glEnd()
    gl.glBegin(gl.GL_QUADS)
    gl.glColor3f(1.0, 0.6, 0.2)
    gl.glVertex3f(-3.0, -1.2, -0.8)
    gl.glVertex3f(3.0, -1.2, -0.8)
    gl.glColor3f(0.2, 0.4, 1.0)
    gl.glVertex3f(3.0, -1.2, -9.0)
    gl.glVertex3f(-3.0, -1.2, -9.0)
    gl.glEnd()


@scene(feature=FEATURE, width=64, height=64)
def clip_planes_all_eight(gl, glu, glut):
    """All eight planes enabled at once cut an octagon out of a large smooth quad."""
    gl.glViewport(0, 0, 64, 64)
    clear(gl, BACKGROUND)
    load_ortho(gl, -1.0, 1.0, -1.0, 1.0, -1.0, 1.0)
    set_depth_test(gl, False)
    gl.glShadeModel(gl.GL_SMOOTH)
    for i in range(8):
        angle = 2.0 * math.pi * (i + 0.3) / 8
        gl.glClipPlane(gl.GL_CLIP_PLANE0 + i, (-math.cos(angle), -math.sin(angle), 0.0, 0.7))
        gl.glEnable(gl.GL_CLIP_PLANE0 + i)
    gl.glBegin(gl.GL_QUADS)
    for (x, y), c in (((-1, -1), (1, 0, 0)), ((1, -1), (0, 1, 0)), ((1, 1), (0, 0, 1)), ((-1, 1), (1, 1, 1))):
        gl.glColor3f(*c)
        gl.glVertex2f(x, y)
    gl.glEnd()


@scene(feature=FEATURE, width=16, height=16)
def clip_plane_queries_and_errors(gl, glu, glut):
    """glGetClipPlane after planes set under a rotated and translated modelview (Mesa's float arithmetic, PyOpenGL's float64 array), glIsEnabled, and the errors: a plane past GL_CLIP_PLANE7, inside glBegin/glEnd, equations of the wrong length or type, a plane that is not an enum (the equation is converted first), an extra argument (passed on by ctypes)."""
    clear(gl, BACKGROUND)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(1.0, 2.0, 3.0)
    gl.glRotatef(30.0, 0.0, 0.0, 1.0)
    gl.glClipPlane(gl.GL_CLIP_PLANE0, (1.0, 0.5, 0.25, 1.0))
    gl.glGetClipPlane(gl.GL_CLIP_PLANE0)
    gl.glScalef(0.5, 2.0, 3.0)
    gl.glClipPlane(gl.GL_CLIP_PLANE0 + 6, [0.3, -0.7, 0.1, 2.0])
    gl.glGetClipPlane(gl.GL_CLIP_PLANE0 + 6)
    gl.glGetClipPlane(gl.GL_CLIP_PLANE3)
    gl.glEnable(gl.GL_CLIP_PLANE0 + 6)
    gl.glIsEnabled(gl.GL_CLIP_PLANE0 + 6)
    gl.glIsEnabled(gl.GL_CLIP_PLANE0)
    gl.glGetIntegerv(gl.GL_MAX_CLIP_PLANES)
    gl.glGetError()
    gl.glClipPlane(gl.GL_CLIP_PLANE0 + 8, (1.0, 0.0, 0.0, 0.0))
    gl.glGetError()
    gl.glGetClipPlane(gl.GL_CLIP_PLANE0 + 8)
    gl.glGetError()
    gl.glClipPlane(gl.GL_CLIP_PLANE0 - 1, (1.0, 0.0, 0.0, 0.0))
    gl.glGetError()
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glClipPlane(gl.GL_CLIP_PLANE1, (1.0, 0.0, 0.0, 0.0))
    gl.glEnd()
    gl.glGetError()
    gl.glGetClipPlane(gl.GL_CLIP_PLANE1)
    gl.glClipPlane(gl.GL_CLIP_PLANE1, (1.0, 2.0, 3.0))
    gl.glClipPlane(gl.GL_CLIP_PLANE1, [1.0, 2.0, 3.0, 4.0, 5.0])
    gl.glClipPlane(gl.GL_CLIP_PLANE1, 5)
    gl.glClipPlane(gl.GL_CLIP_PLANE1, None)
    gl.glClipPlane("plane", (1.0, 2.0, 3.0))
    gl.glClipPlane("plane", (1.0, 2.0, 3.0, 4.0))
    gl.glClipPlane(gl.GL_CLIP_PLANE1, (0.5, 0.25, 0.125, 2.0), 7)
    gl.glGetError()
    gl.glGetClipPlane(gl.GL_CLIP_PLANE1)


@scene(feature=FEATURE, width=64, height=64)
def clip_planes_vertices_on_the_planes(gl, glu, glut):
    """Perspective, a rotated and translated modelview: a fan of thin smooth triangles whose corners lie on or next to two user planes (and their crossing), so that which side each corner is on, and where the cuts fall, show the arithmetic of the distances."""
    gl.glViewport(0, 0, 64, 64)
    clear(gl, BACKGROUND)
    load_frustum(gl, left=-0.6, right=0.6, bottom=-0.6, top=0.6, near=1.0, far=10.0)
    set_depth_test(gl, False)
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glTranslatef(0.1, -0.05, -3.0)
    gl.glRotatef(17.0, 0.3, 1.0, 0.2)
    gl.glClipPlane(gl.GL_CLIP_PLANE0, (1.0, 0.0, 0.0, -0.1))     # x >= 0.1 in these coordinates
    gl.glClipPlane(gl.GL_CLIP_PLANE1, (0.0, 1.0, 0.0, 0.3))      # y >= -0.3
    gl.glEnable(gl.GL_CLIP_PLANE0)
    gl.glEnable(gl.GL_CLIP_PLANE1)
    gl.glBegin(gl.GL_TRIANGLES)
    for k in range(24):
        angle = 2.0 * math.pi * k / 24
        x1, y1 = 0.1 + 1.4 * math.cos(angle), -0.3 + 1.4 * math.sin(angle)
        x2, y2 = 0.1 + 1.4 * math.cos(angle + 0.2), -0.3 + 1.4 * math.sin(angle + 0.2)
        gl.glColor3f(1.0, 1.0, 1.0)
        gl.glVertex3f(0.1, -0.3 + 0.01 * (k % 3 - 1), 0.05 * (k % 5))
        gl.glColor3f(1.0, 0.2 * (k % 5), 0.0)
        gl.glVertex3f(x1, y1, 0.0)
        gl.glColor3f(0.0, 0.3, 1.0)
        gl.glVertex3f(x2 if k % 4 else 0.1, y2, -0.2)
    gl.glEnd()
    gl.glBegin(gl.GL_LINES)
    for k in range(12):
        gl.glColor3f(0.0, 1.0, 0.4)
        gl.glVertex3f(0.1, -1.2 + 0.2 * k, 0.1)
        gl.glColor3f(1.0, 1.0, 0.0)
        gl.glVertex3f(-0.9 + 0.18 * k, -0.3, 0.3)
    gl.glEnd()


@scene(feature=FEATURE, width=64, height=64)
def clip_plane_points_on_the_plane(gl, glu, glut):
    """A grid of points lying on a user plane (in object space, under a rotated modelview and a perspective projection): each is drawn or dropped by the sign its distance to the plane gets in Mesa's arithmetic (the plane carried into clip space, multiply-adds fused)."""
    gl.glViewport(0, 0, 64, 64)
    clear(gl, BACKGROUND)
    load_frustum(gl, left=-0.7, right=0.7, bottom=-0.7, top=0.7, near=1.0, far=10.0)
    set_depth_test(gl, False)
    gl.glTranslatef(0.05, 0.1, -3.0)
    gl.glRotatef(23.0, 0.4, 1.0, 0.3)
    a, b, c, d = 0.3, -0.5, 0.8, 0.17
    gl.glClipPlane(gl.GL_CLIP_PLANE2, (a, b, c, d))
    gl.glEnable(gl.GL_CLIP_PLANE2)
    gl.glBegin(gl.GL_POINTS)
    for j in range(30):
        for i in range(30):
            x, y = -1.45 + 0.1 * i, -1.45 + 0.1 * j
            gl.glColor3f(0.3 + 0.02 * i, 1.0, 0.3 + 0.02 * j)
            gl.glVertex3f(x, y, -(a * x + b * y + d) / c)
    gl.glEnd()
