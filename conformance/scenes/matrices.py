"""Matrices and the viewport: both stacks, load/mult, rotate/translate/scale, glOrtho, gluOrtho2D, queries.

Most scenes draw a small orientation glyph: a right triangle with a red corner at the origin, a
green corner on +x and a blue corner on +y, and a white tick square at (0.6..0.9, 0.6..0.9), so
rotation, mirroring and shear are all visible in the picture.
"""
from __future__ import annotations

import numpy as np

from . import scene
from .common import clear, load_ortho, rectangle, set_depth_test

FEATURE = "matrices"

BACKGROUND = (0.08, 0.08, 0.16, 1.0)


def _clear(gl, w=None, h=None):
    """Set a full w x h viewport (if given), clear to the background, depth test off, smooth shading."""
    if w is not None:
        gl.glViewport(0, 0, w, h)
    clear(gl, BACKGROUND)
    set_depth_test(gl, False)
    gl.glShadeModel(gl.GL_SMOOTH)


def _setup(gl, w, h, extent=4.0):
    """_clear(gl, w, h), then an ortho projection +-extent high, as wide as the aspect ratio, centred on 0."""
    _clear(gl, w, h)
    aspect = w / h
    load_ortho(gl, -extent * aspect, extent * aspect, -extent, extent, -1.0, 1.0)


def _glyph(gl, tint=1.0):
    """The orientation glyph (see the module docstring), its colours scaled by `tint`."""
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1.0 * tint, 0.0, 0.0)
    gl.glVertex2f(0.0, 0.0)
    gl.glColor3f(0.0, 1.0 * tint, 0.0)
    gl.glVertex2f(1.0, 0.0)
    gl.glColor3f(0.0, 0.0, 1.0 * tint)
    gl.glVertex2f(0.0, 1.0)
    gl.glEnd()
    rectangle(gl, gl.GL_QUADS, 0.6, 0.6, 0.9, 0.9, (1.0 * tint, 1.0 * tint, 1.0 * tint))


def _glyph_grid(gl, translate, cases):
    """A 3x3 grid of glyphs: each case is applied after `translate` moves to its cell, inside a push/pop."""
    for k, case in enumerate(cases):
        gl.glPushMatrix()
        translate(-2.6 + 2.6 * (k % 3), 2.6 - 2.6 * (k // 3), 0.0)
        case()
        _glyph(gl)
        gl.glPopMatrix()


def _column_major(rows):
    """A 4x4 matrix written as rows (as on paper) turned into the 16 column-major values GL reads."""
    return np.array(rows, dtype=np.float64).T.reshape(16)


@scene(feature=FEATURE, width=96, height=96)
def mat_push_pop_modelview(gl, glu, glut):
    """Nested glPushMatrix/glPopMatrix on the modelview stack: a 3-level arm of glyphs; each pop restores its parent frame."""
    _setup(gl, 96, 96)
    gl.glTranslatef(-3.0, -3.0, 0.0)
    _glyph(gl, 0.6)                                   # root, unrotated, at (-3,-3)
    gl.glPushMatrix()
    gl.glRotatef(20.0, 0.0, 0.0, 1.0)
    gl.glTranslatef(2.0, 0.0, 0.0)
    _glyph(gl)
    for k in range(3):
        gl.glPushMatrix()
        gl.glRotatef(35.0 + 40.0 * k, 0.0, 0.0, 1.0)
        gl.glTranslatef(1.5, 0.0, 0.0)
        gl.glScalef(0.8, 0.8, 1.0)
        _glyph(gl)
        gl.glPushMatrix()
        gl.glTranslatef(1.2, 0.4, 0.0)
        gl.glScalef(0.5, 0.5, 1.0)
        _glyph(gl, 0.8)
        gl.glPopMatrix()
        gl.glPopMatrix()
    gl.glTranslatef(3.0, 2.0, 0.0)
    _glyph(gl)
    gl.glPopMatrix()
    # Back at the root frame: this glyph lands next to the first one, unrotated.
    gl.glTranslatef(0.0, 5.0, 0.0)
    _glyph(gl, 0.6)
    gl.glGetIntegerv(gl.GL_MODELVIEW_STACK_DEPTH)


@scene(feature=FEATURE, width=96, height=64)
def mat_push_pop_projection(gl, glu, glut):
    """Projection pushed, changed, popped while the modelview stack is used in between: glyphs at 4 places, one mirrored."""
    _setup(gl, 96, 64)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glPushMatrix()
    gl.glLoadIdentity()
    gl.glOrtho(0.0, 12.0, 0.0, 8.0, -1.0, 1.0)       # a different projection
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glPushMatrix()
    gl.glTranslatef(1.0, 1.0, 0.0)
    gl.glScalef(2.0, 2.0, 1.0)
    _glyph(gl)                                        # lower left, big
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glPushMatrix()
    gl.glLoadIdentity()
    gl.glScalef(-1.0, 1.0, 1.0)                       # mirror the device x axis ...
    gl.glOrtho(0.0, 12.0, 0.0, 8.0, -1.0, 1.0)       # ... after the same ortho
    gl.glMatrixMode(gl.GL_MODELVIEW)
    _glyph(gl, 0.7)                                   # mirrored copy on the right
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glGetIntegerv(gl.GL_PROJECTION_STACK_DEPTH)
    gl.glPopMatrix()
    gl.glPopMatrix()                                  # back to the setup projection
    gl.glGetIntegerv(gl.GL_PROJECTION_STACK_DEPTH)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glGetIntegerv(gl.GL_MODELVIEW_STACK_DEPTH)
    _glyph(gl)                                        # still translated and scaled by the modelview
    gl.glPopMatrix()
    gl.glTranslatef(-5.0, 1.5, 0.0)
    _glyph(gl, 0.5)
    gl.glGetIntegerv(gl.GL_MODELVIEW_STACK_DEPTH)
    gl.glGetFloatv(gl.GL_PROJECTION_MATRIX)


@scene(feature=FEATURE, width=96, height=64)
def mat_load_matrix(gl, glu, glut):
    """glLoadMatrixf/d with a shear, a rotation+scale+translation and a written-out ortho projection: three distorted glyphs."""
    _clear(gl, 96, 64)
    # Projection: glOrtho(-6, 6, -4, 4, -1, 1) written out, loaded in double.
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadMatrixd(_column_major([[1 / 6, 0, 0, 0],
                                    [0, 1 / 4, 0, 0],
                                    [0, 0, -1, 0],
                                    [0, 0, 0, 1]]))
    gl.glMatrixMode(gl.GL_MODELVIEW)
    # A shear x += 0.8 y, translated left; float.
    gl.glLoadMatrixf(_column_major([[2.0, 1.6, 0, -5.0],
                                    [0, 2.0, 0, -3.0],
                                    [0, 0, 1, 0],
                                    [0, 0, 0, 1]]).astype(np.float32))
    _glyph(gl)
    # Rotation by 120 degrees, scale 2.5, translation; double.
    c, s = np.cos(np.radians(120.0)), np.sin(np.radians(120.0))
    gl.glLoadMatrixd(_column_major([[2.5 * c, -2.5 * s, 0, 1.5],
                                    [2.5 * s, 2.5 * c, 0, -0.5],
                                    [0, 0, 1, 0],
                                    [0, 0, 0, 1]]))
    _glyph(gl)
    # A (4,4) float32 array: GL reads its memory column-major, so this is the transpose of what it
    # looks like: a y-shear with translation (3, 1).
    m = np.array([[1.5, 0.9, 0.0, 0.0],
                  [0.0, 1.5, 0.0, 0.0],
                  [0.0, 0.0, 1.0, 0.0],
                  [3.0, 1.0, 0.0, 1.0]], dtype=np.float32)
    gl.glLoadMatrixf(m)
    _glyph(gl)
    gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)


@scene(feature=FEATURE, width=96, height=64)
def mat_mult_matrix(gl, glu, glut):
    """glMultMatrixf/d composing shear, projective-free rotation and translation on top of translate/scale: a chain of 4 glyphs."""
    _setup(gl, 96, 64)
    shear = _column_major([[1, 0.5, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
    move = _column_major([[1, 0, 0, 1.6], [0, 1, 0, 0.3], [0, 0, 1, 0], [0, 0, 0, 1]])
    c, s = np.cos(np.radians(-25.0)), np.sin(np.radians(-25.0))
    turn = _column_major([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
    gl.glTranslatef(-5.5, -2.5, 0.0)
    gl.glScalef(1.4, 1.4, 1.0)
    _glyph(gl, 0.6)
    gl.glMultMatrixf(move.astype(np.float32))
    gl.glMultMatrixd(shear)
    _glyph(gl)
    gl.glMultMatrixd(move)
    gl.glMultMatrixf(turn.astype(np.float32))
    _glyph(gl)
    gl.glMultMatrixd(move)
    gl.glMultMatrixd(turn)
    gl.glMultMatrixf(shear.astype(np.float32))
    _glyph(gl, 0.8)
    gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)


@scene(feature=FEATURE, width=96, height=96)
def mat_rotate_translate_scale_f(gl, glu, glut):
    """glRotatef about z, x, y and a skew axis, glTranslatef, glScalef (non-uniform and mirrored): a 3x3 grid of transformed glyphs."""
    _setup(gl, 96, 96)
    cases = [
        lambda: gl.glRotatef(30.0, 0.0, 0.0, 1.0),
        lambda: gl.glRotatef(-135.0, 0.0, 0.0, 1.0),
        lambda: gl.glRotatef(60.0, 1.0, 0.0, 0.0),          # foreshortened in y
        lambda: gl.glRotatef(70.0, 0.0, 1.0, 0.0),          # foreshortened in x
        lambda: gl.glRotatef(50.0, 1.0, 1.0, 1.0),          # non-unit skew axis
        lambda: gl.glScalef(1.5, 0.5, 1.0),
        lambda: gl.glScalef(-1.0, 1.0, 1.0),                # mirrored
        lambda: (gl.glScalef(0.7, -1.2, 1.0), gl.glRotatef(15.0, 0.0, 0.0, 1.0)),
        lambda: gl.glTranslatef(0.25, -0.375, 0.0),
    ]
    _glyph_grid(gl, gl.glTranslatef, cases)


@scene(feature=FEATURE, width=96, height=96)
def mat_rotate_translate_scale_d(gl, glu, glut):
    """glRotated/glTranslated/glScaled, including rotation about a negative axis and large angles: a 3x3 grid of glyphs."""
    _setup(gl, 96, 96)
    cases = [
        lambda: gl.glRotated(30.0, 0.0, 0.0, -1.0),         # same as -30 about +z
        lambda: gl.glRotated(390.0, 0.0, 0.0, 1.0),         # same as 30
        lambda: gl.glRotated(45.0, 0.0, 0.0, 7.0),          # axis normalised
        lambda: gl.glRotated(-75.0, 1.0, 0.0, 0.0),
        lambda: gl.glRotated(110.0, 0.3, -0.6, 0.2),
        lambda: gl.glScaled(0.5, 1.5, 2.0),
        lambda: gl.glScaled(-0.8, -0.8, 1.0),               # rotation by 180 in disguise
        lambda: (gl.glTranslated(0.5, 0.0, 0.0), gl.glRotated(90.0, 0.0, 0.0, 1.0),
                 gl.glTranslated(-0.5, 0.0, 0.0)),
        lambda: (gl.glRotated(20.0, 0.0, 0.0, 1.0), gl.glScaled(1.3, 0.6, 1.0),
                 gl.glRotated(-20.0, 0.0, 0.0, 1.0)),
    ]
    _glyph_grid(gl, gl.glTranslated, cases)


@scene(feature=FEATURE, width=96, height=64)
def mat_ortho_asymmetric(gl, glu, glut):
    """glOrtho with asymmetric bounds (-3,5,-1,7,-2,10) on the left; a reversed glOrtho (x from 5 to -3) on the right mirrors it."""
    _clear(gl)
    for side, (left, right) in enumerate([(-3.0, 5.0), (5.0, -3.0)]):
        gl.glViewport(side * 48, 0, 48, 64)
        load_ortho(gl, left, right, -1.0, 7.0, -2.0, 10.0)
        # z in [-10, 2] is inside; draw at z = -9 and z = 1.5.
        gl.glPushMatrix()
        gl.glTranslatef(-2.5, -0.5, -9.0)
        gl.glScalef(3.0, 3.0, 1.0)
        _glyph(gl)
        gl.glPopMatrix()
        gl.glPushMatrix()
        gl.glTranslatef(1.0, 3.0, 1.5)
        gl.glScalef(3.5, 3.5, 1.0)
        _glyph(gl, 0.7)
        gl.glPopMatrix()
        # A marker at the origin.
        gl.glPointSize(3.0)
        gl.glBegin(gl.GL_POINTS)
        gl.glColor3f(1.0, 1.0, 0.0)
        gl.glVertex2f(0.0, 0.0)
        gl.glEnd()
        gl.glPointSize(1.0)
    gl.glGetFloatv(gl.GL_PROJECTION_MATRIX)


@scene(feature=FEATURE, width=96, height=64)
def mat_glu_ortho2d(gl, glu, glut):
    """gluOrtho2D in three viewports: window pixels, a unit square, and flipped y (0..1, 1..0): the last glyph is upside down."""
    _clear(gl)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    for k, (bounds, scale) in enumerate([((0.0, 32.0, 0.0, 64.0), 24.0),
                                         ((0.0, 1.0, 0.0, 1.0), 0.8),
                                         ((-0.2, 1.2, 1.1, -0.1), 0.9)]):
        gl.glViewport(k * 32, 0, 32, 64)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        glu.gluOrtho2D(*bounds)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glTranslatef(0.1 * scale, 0.1 * scale, 0.0)
        gl.glScalef(scale, scale, 1.0)
        _glyph(gl)
    gl.glGetDoublev(gl.GL_PROJECTION_MATRIX)


@scene(feature=FEATURE, width=128, height=96)
def mat_viewport_subrects(gl, glu, glut):
    """The same glyph scene in 5 viewports: two quadrants, a squashed strip, one half off the left edge, one larger than the window's top right."""
    _clear(gl)
    load_ortho(gl, -1.2, 1.2, -1.2, 1.2, -1.0, 1.0)
    viewports = [(0, 0, 40, 40), (40, 0, 40, 40), (80, 4, 48, 16), (-20, 44, 48, 48), (96, 64, 64, 64)]
    for x, y, w, h in viewports:
        gl.glViewport(x, y, w, h)
        gl.glGetIntegerv(gl.GL_VIEWPORT)
        # A frame just inside the viewport's clip rectangle, then a glyph.
        rectangle(gl, gl.GL_LINE_LOOP, -1.1, -1.1, 1.1, 1.1, (0.4, 0.4, 0.4))
        gl.glPushMatrix()
        gl.glTranslatef(-0.9, -0.9, 0.0)
        gl.glScalef(1.7, 1.7, 1.0)
        _glyph(gl)
        gl.glPopMatrix()


@scene(feature=FEATURE, width=64, height=64)
def mat_query_state(gl, glu, glut):
    """State queries compared between engines (matrices, viewport, mode, colour, masks, stack depths); draws one glyph."""
    gl.glGetIntegerv(gl.GL_MATRIX_MODE)                 # the default: GL_MODELVIEW
    gl.glGetIntegerv(gl.GL_MODELVIEW_STACK_DEPTH)
    gl.glGetIntegerv(gl.GL_PROJECTION_STACK_DEPTH)
    gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)              # identity
    _setup(gl, 64, 64)
    gl.glViewport(3, 5, 50, 41)
    gl.glGetIntegerv(gl.GL_VIEWPORT)
    gl.glGetIntegerv(gl.GL_MATRIX_MODE)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glGetIntegerv(gl.GL_MATRIX_MODE)
    gl.glGetFloatv(gl.GL_PROJECTION_MATRIX)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glTranslatef(1.5, -2.0, 0.25)
    gl.glScalef(2.0, 0.5, 4.0)
    gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
    gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX)
    gl.glPushMatrix()
    gl.glPushMatrix()
    gl.glGetIntegerv(gl.GL_MODELVIEW_STACK_DEPTH)
    gl.glLoadIdentity()
    gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
    gl.glPopMatrix()
    gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)              # the translate/scale again
    gl.glPopMatrix()
    gl.glGetIntegerv(gl.GL_MODELVIEW_STACK_DEPTH)
    gl.glGetIntegerv(gl.GL_MAX_MODELVIEW_STACK_DEPTH)
    gl.glGetIntegerv(gl.GL_MAX_PROJECTION_STACK_DEPTH)
    gl.glColor4f(0.25, 0.5, 0.75, 1.0)
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)
    gl.glColor4ub(255, 128, 0, 64)
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)
    gl.glColor3d(0.1, 0.2, 0.3)
    gl.glGetDoublev(gl.GL_CURRENT_COLOR)
    gl.glGetBooleanv(gl.GL_DEPTH_WRITEMASK)
    gl.glDepthMask(gl.GL_FALSE)
    gl.glGetBooleanv(gl.GL_DEPTH_WRITEMASK)
    gl.glDepthMask(gl.GL_TRUE)
    gl.glIsEnabled(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glIsEnabled(gl.GL_DEPTH_TEST)
    gl.glGetBooleanv(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_GEQUAL)
    gl.glGetIntegerv(gl.GL_DEPTH_FUNC)
    gl.glDepthFunc(gl.GL_LESS)
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glShadeModel(gl.GL_FLAT)
    gl.glGetIntegerv(gl.GL_SHADE_MODEL)
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glClearColor(0.1, 0.2, 0.3, 0.4)
    gl.glGetFloatv(gl.GL_COLOR_CLEAR_VALUE)
    gl.glClearDepth(0.625)
    gl.glGetFloatv(gl.GL_DEPTH_CLEAR_VALUE)
    gl.glDepthRange(0.125, 0.875)
    gl.glGetDoublev(gl.GL_DEPTH_RANGE)
    gl.glDepthRange(0.0, 1.0)
    gl.glPointSize(4.5)
    gl.glGetFloatv(gl.GL_POINT_SIZE)
    gl.glPointSize(1.0)
    gl.glLineWidth(2.5)
    gl.glGetFloatv(gl.GL_LINE_WIDTH)
    gl.glLineWidth(1.0)
    gl.glIsEnabled(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glIsEnabled(gl.GL_VERTEX_ARRAY)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glIsEnabled(gl.GL_COLOR_ARRAY)
    gl.glLoadIdentity()
    gl.glScalef(1.5, 1.5, 1.0)
    _glyph(gl)
    gl.glGetError()


@scene(feature=FEATURE, width=64, height=64)
def mat_query_conversions(gl, glu, glut):
    """Matrices after rotations (float32 arithmetic) and state read through other types (int/bool/float conversions); one glyph."""
    _setup(gl, 64, 64)
    gl.glRotatef(30.0, 0.0, 0.0, 1.0)
    gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
    gl.glRotatef(45.0, 1.0, 1.0, 0.0)
    gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
    gl.glLoadIdentity()
    gl.glRotated(90.0, 0.0, 0.0, 1.0)
    gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX)
    gl.glLoadIdentity()
    gl.glMultMatrixd(_column_major([[0.1, 0.2, 0.3, 0.4], [0.5, 0.6, 0.7, 0.8],
                                    [0.9, 1.0, 1.1, 1.2], [0.0, 0.0, 0.0, 1.0]]))
    gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX)              # the doubles rounded to float32
    gl.glMultMatrixf(_column_major([[1.0, 0.0, 0.0, 0.3], [0.0, 1.0, 0.0, 0.7],
                                    [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]).astype(np.float32))
    gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
    gl.glLoadIdentity()
    gl.glTranslatef(1.0 / 3.0, 0.1, 0.0)
    gl.glScalef(3.0, 3.0, 3.0)
    gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
    # The same state read through other types.
    gl.glViewport(0, 0, 64, 64)
    gl.glGetFloatv(gl.GL_VIEWPORT)
    gl.glGetBooleanv(gl.GL_VIEWPORT)
    gl.glLineWidth(2.5)
    gl.glGetIntegerv(gl.GL_LINE_WIDTH)
    gl.glLineWidth(1.0)
    gl.glGetIntegerv(gl.GL_DEPTH_FUNC)
    gl.glGetFloatv(gl.GL_DEPTH_FUNC)
    gl.glGetBooleanv(gl.GL_DEPTH_WRITEMASK)
    gl.glGetIntegerv(gl.GL_DEPTH_WRITEMASK)
    gl.glColor4f(1.0, 0.0, 0.5, 0.25)
    gl.glGetIntegerv(gl.GL_CURRENT_COLOR)
    gl.glGetBooleanv(gl.GL_CURRENT_COLOR)
    gl.glLoadIdentity()
    gl.glRotatef(30.0, 0.0, 0.0, 1.0)
    gl.glScalef(2.5, 2.5, 1.0)
    _glyph(gl)
    gl.glGetError()
