"""Perspective and viewing: glFrustum, gluPerspective, gluLookAt, gluOrtho2D.

GLU builds its matrices as libGLU does (gluPerspective in double, multiplied in with
glMultMatrixd, which rounds to float; gluLookAt in float with glMultMatrixf and glTranslated), so
the matrices queried here must equal Mesa's exactly, and the pictures follow.

The course's two projections: glFrustum(-0.1, 0.1, -0.075, 0.075, 0.1, 10) and
gluPerspective(90, 640/480, 0.1, 10). Both have the aspect 4:3, but they are not the same
frustum: the glFrustum one opens 90 degrees horizontally (73.7 vertically), gluPerspective's
fovy of 90 is vertical (106.3 horizontally), so the second shows the scene 0.75 times as large.
`persp_course_examples` draws the same scene through both, side by side.
"""
from __future__ import annotations

import math

from . import scene

FEATURE = "perspective"


def _box(gl, size, colours):
    """An axis-aligned cube centred on the origin, one colour per face, unlit."""
    s = size / 2
    faces = [((1, 0, 0), [(s, -s, -s), (s, s, -s), (s, s, s), (s, -s, s)]),
             ((-1, 0, 0), [(-s, -s, s), (-s, s, s), (-s, s, -s), (-s, -s, -s)]),
             ((0, 1, 0), [(-s, s, -s), (-s, s, s), (s, s, s), (s, s, -s)]),
             ((0, -1, 0), [(-s, -s, s), (-s, -s, -s), (s, -s, -s), (s, -s, s)]),
             ((0, 0, 1), [(-s, -s, s), (s, -s, s), (s, s, s), (-s, s, s)]),
             ((0, 0, -1), [(s, -s, -s), (-s, -s, -s), (-s, s, -s), (s, s, -s)])]
    gl.glBegin(gl.GL_QUADS)
    for (normal, corners), colour in zip(faces, colours):
        gl.glColor3f(*colour)
        for corner in corners:
            gl.glVertex3f(*corner)
    gl.glEnd()


COLOURS = [(0.9, 0.2, 0.2), (0.2, 0.8, 0.3), (0.2, 0.4, 0.9), (0.9, 0.8, 0.2), (0.8, 0.3, 0.8), (0.3, 0.8, 0.8)]


def _floor(gl, n=10, y=-1.0, extent=6.0, depth=12.0):
    """A chequered floor from z = 1 to z = -depth (a checker of two greys, unlit)."""
    gl.glBegin(gl.GL_QUADS)
    for i in range(n):
        for j in range(n):
            shade = 0.35 if (i + j) % 2 else 0.65
            gl.glColor3f(shade, shade, shade * 0.9)
            x0 = -extent + 2 * extent * i / n
            x1 = -extent + 2 * extent * (i + 1) / n
            z0 = 1.0 - (depth + 1.0) * j / n
            z1 = 1.0 - (depth + 1.0) * (j + 1) / n
            gl.glVertex3f(x0, y, z0)
            gl.glVertex3f(x1, y, z0)
            gl.glVertex3f(x1, y, z1)
            gl.glVertex3f(x0, y, z1)
    gl.glEnd()


def _world(gl):
    """The test scene, seen from the origin looking slightly down: a floor and three boxes at
    increasing distance."""
    gl.glRotatef(14.0, 1.0, 0.0, 0.0)
    _floor(gl)
    for k, (x, z, angle) in enumerate([(-0.8, -1.6, 20.0), (0.7, -3.0, -35.0), (-0.2, -6.0, 60.0)]):
        gl.glPushMatrix()
        gl.glTranslatef(x, -0.5, z)
        gl.glRotatef(angle, 0.0, 1.0, 0.0)
        _box(gl, 0.8, COLOURS[k:] + COLOURS[:k])
        gl.glPopMatrix()


def _clear(gl, w, h):
    gl.glViewport(0, 0, w, h)
    gl.glClearColor(0.1, 0.1, 0.15, 1.0)
    gl.glClearDepth(1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_LESS)
    gl.glShadeModel(gl.GL_SMOOTH)


def _projection(gl, setup):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    setup()
    gl.glGetFloatv(gl.GL_PROJECTION_MATRIX)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


@scene(feature=FEATURE, width=160, height=60)
def persp_course_examples(gl, glu, glut):
    """The course's two projections on the same floor and boxes: left glFrustum(-0.1, 0.1, -0.075, 0.075, 0.1, 10), right gluPerspective(90, 640/480, 0.1, 10). Same aspect, but the left frustum is 90 degrees wide and the right one 90 degrees tall, so the right picture is the left one at 0.75 scale about the centre."""
    _clear(gl, 160, 60)
    gl.glViewport(0, 0, 80, 60)
    _projection(gl, lambda: gl.glFrustum(-0.1, 0.1, -0.075, 0.075, 0.1, 10.0))
    _world(gl)
    gl.glViewport(80, 0, 80, 60)
    _projection(gl, lambda: glu.gluPerspective(90.0, 640.0 / 480.0, 0.1, 10.0))
    _world(gl)


@scene(feature=FEATURE, width=160, height=60)
def persp_course_examples_matched(gl, glu, glut):
    """Left the course's glFrustum(-0.1, 0.1, -0.075, 0.075, 0.1, 10); right gluPerspective with the same vertical field, 2 atan(0.075 / 0.1) = 73.74 degrees, aspect 4/3: the two pictures agree."""
    _clear(gl, 160, 60)
    gl.glViewport(0, 0, 80, 60)
    _projection(gl, lambda: gl.glFrustum(-0.1, 0.1, -0.075, 0.075, 0.1, 10.0))
    _world(gl)
    gl.glViewport(80, 0, 80, 60)
    _projection(gl, lambda: glu.gluPerspective(2.0 * math.degrees(math.atan(0.75)), 640.0 / 480.0, 0.1, 10.0))
    _world(gl)


@scene(feature=FEATURE, width=128, height=96)
def persp_frustum_off_centre(gl, glu, glut):
    """Asymmetric frustums in four viewports: shifted right, shifted up, a wide one and a near plane close to the boxes (floor clipped by near and far)."""
    _clear(gl, 128, 96)
    frustums = [(-0.05, 0.15, -0.075, 0.075, 0.1, 10.0), (-0.1, 0.1, -0.02, 0.13, 0.1, 10.0),
                (-0.3, 0.3, -0.1, 0.1, 0.1, 8.0), (-0.6, 0.6, -0.45, 0.45, 1.5, 5.0)]
    for k, f in enumerate(frustums):
        gl.glViewport((k % 2) * 64, (k // 2) * 48, 64, 48)
        _projection(gl, lambda f=f: gl.glFrustum(*f))
        _world(gl)


@scene(feature=FEATURE, width=128, height=96)
def persp_lookat(gl, glu, glut):
    """gluLookAt from four places around a box on a floor: from the front, from above-right, from below-left with a tilted up vector, and from far behind; gluPerspective(50, 4/3, 0.5, 30)."""
    _clear(gl, 128, 96)
    views = [((0.0, 0.5, 4.0), (0.0, 0.0, 0.0), (0.0, 1.0, 0.0)),
             ((3.0, 3.0, 2.0), (0.0, -0.5, 0.0), (0.0, 1.0, 0.0)),
             ((-2.5, -0.2, 2.5), (0.0, 0.0, 0.0), (0.3, 1.0, 0.1)),
             ((0.5, 2.0, -7.0), (0.0, -0.5, 0.0), (0.0, 1.0, 0.0))]
    for k, (eye, centre, up) in enumerate(views):
        gl.glViewport((k % 2) * 64, (k // 2) * 48, 64, 48)
        _projection(gl, lambda: glu.gluPerspective(50.0, 4.0 / 3.0, 0.5, 30.0))
        glu.gluLookAt(*eye, *centre, *up)
        gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
        _floor(gl, n=8, y=-0.5, extent=3.0, depth=3.0)
        gl.glPushMatrix()
        gl.glRotatef(25.0, 0.0, 1.0, 0.0)
        _box(gl, 1.0, COLOURS)
        gl.glPopMatrix()


@scene(feature=FEATURE, width=96, height=64)
def persp_ortho2d(gl, glu, glut):
    """gluOrtho2D(0, 96, 0, 64) (glOrtho with near -1, far 1): pixel-aligned squares and a triangle, then gluOrtho2D with flipped y (top-left origin) draws a second set mirrored; the projection matrices are queried."""
    _clear(gl, 96, 64)
    gl.glDisable(gl.GL_DEPTH_TEST)
    for flip in (False, True):
        _projection(gl, lambda: glu.gluOrtho2D(0.0, 96.0, 64.0, 0.0) if flip else glu.gluOrtho2D(0.0, 96.0, 0.0, 64.0))
        gl.glBegin(gl.GL_QUADS)
        for k in range(4):
            gl.glColor3f(*COLOURS[k + (2 if flip else 0)])
            x0, y0 = 4 + 22 * k, 4 + (30 if flip else 0)
            gl.glVertex2f(x0, y0)
            gl.glVertex2f(x0 + 16, y0)
            gl.glVertex2f(x0 + 16, y0 + 8 + 2 * k)
            gl.glVertex2f(x0, y0 + 8 + 2 * k)
        gl.glEnd()
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3f(1.0, 1.0, 1.0)
        gl.glVertex2f(40.5, 20.0)
        gl.glColor3f(0.0, 0.0, 0.0)
        gl.glVertex2f(56.5, 20.0)
        gl.glVertex2f(48.5, 28.0)
        gl.glEnd()


@scene(feature=FEATURE, width=96, height=96)
def persp_depth_receding(gl, glu, glut):
    """A long floor receding to the far plane under gluPerspective(60, 1, 0.5, 40) with boxes stacked in depth: depth is compared too (24-bit, within 2), also where near/far squeeze it."""
    _clear(gl, 96, 96)
    _projection(gl, lambda: glu.gluPerspective(60.0, 1.0, 0.5, 40.0))
    glu.gluLookAt(0.0, 1.0, 2.0, 0.0, 0.0, -10.0, 0.0, 1.0, 0.0)
    _floor(gl, n=12, y=-1.0, extent=4.0, depth=36.0)
    for k in range(5):
        gl.glPushMatrix()
        gl.glTranslatef(-1.5 + 0.75 * k, -0.4, -2.0 - 6.0 * k)
        gl.glRotatef(15.0 * k, 0.0, 1.0, 0.0)
        _box(gl, 1.0, COLOURS[k % 6:] + COLOURS[:k % 6])
        gl.glPopMatrix()


@scene(feature=FEATURE, width=32, height=32)
def persp_matrices(gl, glu, glut):
    """The matrices glFrustum, gluPerspective and gluLookAt build, queried with glGetFloatv and glGetDoublev (float32 in both), including degenerate calls libGLU ignores (zero aspect, zero depth range, zero field of view) and gluLookAt with the eye at the centre."""
    _clear(gl, 32, 32)
    gl.glMatrixMode(gl.GL_PROJECTION)
    cases = [lambda: glu.gluPerspective(30.0, 128.0 / 96.0, 1.0, 20.0),
             lambda: glu.gluPerspective(90.0, 640.0 / 480.0, 0.1, 10.0),
             lambda: glu.gluPerspective(45.0, 0.0, 1.0, 10.0),
             lambda: glu.gluPerspective(45.0, 1.0, 5.0, 5.0),
             lambda: glu.gluPerspective(0.0, 1.0, 1.0, 10.0),
             lambda: glu.gluPerspective(179.0, 2.5, 0.01, 1000.0),
             lambda: gl.glFrustum(-0.1, 0.1, -0.075, 0.075, 0.1, 10.0),
             lambda: gl.glFrustum(-1.0, 3.0, -2.0, 0.5, 0.25, 100.0)]
    for case in cases:
        gl.glLoadIdentity()
        gl.glTranslatef(0.5, 0.0, 0.0)
        case()
        gl.glGetFloatv(gl.GL_PROJECTION_MATRIX)
        gl.glGetDoublev(gl.GL_PROJECTION_MATRIX)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    looks = [(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0),
             (1.3, 2.7, 5.1, 0.2, -0.3, 0.1, 0.1, 1.0, 0.2),
             (0.0, 10.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1.0),
             (1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 0.0, 1.0, 0.0),
             (0.0, 0.0, 0.0, 0.0, 5.0, 0.0, 0.0, 1.0, 0.0)]
    for look in looks:
        gl.glLoadIdentity()
        gl.glRotatef(10.0, 0.0, 0.0, 1.0)
        glu.gluLookAt(*look)
        gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
    gl.glLoadIdentity()
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex3f(-0.5, -0.5, 0.0)
    gl.glVertex3f(0.5, -0.5, 0.0)
    gl.glVertex3f(0.0, 0.5, 0.0)
    gl.glEnd()


@scene(feature="errors", width=16, height=16)
def err_frustum_values(gl, glu, glut):
    """glFrustum with near <= 0, far <= 0, near == far, left == right, bottom == top: GL_INVALID_VALUE each, the matrix unchanged (queried); a valid one after; inside glBegin/glEnd GL_INVALID_OPERATION."""
    gl.glViewport(0, 0, 16, 16)
    gl.glClearColor(0.0, 0.0, 0.2, 1.0)
    gl.glClearDepth(1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glGetError()
    bad = [(-1.0, 1.0, -1.0, 1.0, 0.0, 10.0), (-1.0, 1.0, -1.0, 1.0, -1.0, 10.0),
           (-1.0, 1.0, -1.0, 1.0, 1.0, 0.0), (-1.0, 1.0, -1.0, 1.0, 1.0, -5.0),
           (-1.0, 1.0, -1.0, 1.0, 2.0, 2.0), (1.0, 1.0, -1.0, 1.0, 1.0, 10.0),
           (-1.0, 1.0, 0.5, 0.5, 1.0, 10.0), (-1.0, 1.0, -1.0, 1.0, 10.0, 1.0)]
    for args in bad:
        gl.glFrustum(*args)
        gl.glGetError()
        gl.glGetFloatv(gl.GL_PROJECTION_MATRIX)
    gl.glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0)
    gl.glGetError()
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0)
    gl.glEnd()
    gl.glGetError()
    gl.glGetFloatv(gl.GL_PROJECTION_MATRIX)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex3f(-0.5, -0.5, -2.0)
    gl.glVertex3f(0.5, -0.5, -2.0)
    gl.glVertex3f(0.0, 0.5, -2.0)
    gl.glEnd()
    gl.glGetError()
