"""GL errors: a corpus of bad calls, each followed by glGetError so the error sequence is recorded
and compared; the state a bad call must leave alone is queried; NaN and infinite inputs inside
ordinary drawing must not crash and are compared as pictures.

Every scene is 16x16, draws a little so the picture is not empty, and ends with glGetError. The
expected codes: GL_INVALID_ENUM 0x500 (1280), GL_INVALID_VALUE 0x501, GL_INVALID_OPERATION 0x502,
GL_STACK_OVERFLOW 0x503, GL_STACK_UNDERFLOW 0x504. Only the first error is kept until glGetError
reads it. Between glBegin and glEnd only vertex-attribute calls (glVertex, glColor,
glArrayElement, ...) are allowed; anything else records GL_INVALID_OPERATION and does nothing.
"""
from __future__ import annotations

import numpy as np

from . import scene
from .common import setup_window

FEATURE = "errors"
SIZE = 16
NAN = float("nan")
INF = float("inf")


def _setup(gl):
    """The SIZE x SIZE window in window coordinates, depth test off with GL_LESS set, error flag read."""
    setup_window(gl, SIZE, SIZE, (0.0, 0.0, 0.2, 1.0), depth_func=gl.GL_LESS)
    gl.glGetError()                 # start from a clean error flag


def _tri(gl, x0, y0, x1, y1, x2, y2, colour=(1.0, 1.0, 1.0), z=0.0):
    """One triangle of one colour (set before glBegin) at depth z."""
    gl.glColor3f(*colour)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex3f(x0, y0, z)
    gl.glVertex3f(x1, y1, z)
    gl.glVertex3f(x2, y2, z)
    gl.glEnd()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def err_invalid_enums(gl, glu, glut):
    """Bad enums: glBegin(0x1234), glEnable(0xFFFF), glDepthFunc(GL_TRIANGLES), glMatrixMode(GL_LINE), ... each GL_INVALID_ENUM; one triangle drawn."""
    _setup(gl)
    gl.glGetError()                                     # 0
    gl.glBegin(0x1234)
    gl.glGetError()                                     # INVALID_ENUM
    gl.glEnd()                                          # not inside glBegin after all
    gl.glGetError()                                     # INVALID_OPERATION
    gl.glEnable(0xFFFF)
    gl.glGetError()
    gl.glDisable(0xFFFF)
    gl.glGetError()
    gl.glIsEnabled(0xFFFF)                              # returns 0
    gl.glGetError()
    gl.glDepthFunc(gl.GL_TRIANGLES)
    gl.glGetError()
    gl.glDepthFunc(0x01FF)                              # one below GL_NEVER
    gl.glGetError()
    gl.glDepthFunc(0x0208)                              # one above GL_ALWAYS
    gl.glGetError()
    gl.glMatrixMode(gl.GL_LINE)
    gl.glGetError()
    gl.glShadeModel(0)
    gl.glGetError()
    gl.glShadeModel(gl.GL_SMOOTH + 1)
    gl.glGetError()
    gl.glEnableClientState(gl.GL_DEPTH_TEST)
    gl.glGetError()
    gl.glDisableClientState(0x1234)
    gl.glGetError()
    gl.glClear(0x1)                                     # a bad bit is INVALID_VALUE, not ENUM
    gl.glGetError()
    pos = np.array([[2.0, 2.0], [14.0, 3.0], [7.0, 13.0]], dtype=np.float32)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, pos)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glDrawArrays(0x77, 0, 3)
    gl.glGetError()
    gl.glDrawElements(0x77, 3, gl.GL_UNSIGNED_INT, np.array([0, 1, 2], dtype=np.uint32))
    gl.glGetError()
    gl.glDrawElements(gl.GL_TRIANGLES, 3, gl.GL_FLOAT, np.array([0, 1, 2], dtype=np.float32))
    gl.glGetError()
    gl.glVertexPointer(2, gl.GL_UNSIGNED_BYTE, 0, np.array([[1, 1], [2, 2], [3, 3]], dtype=np.uint8))
    gl.glGetError()
    # The valid pointer set above is still in force: this draws the triangle.
    gl.glColor3f(1.0, 0.8, 0.0)
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def err_invalid_values(gl, glu, glut):
    """Negative or degenerate sizes: glViewport(0,0,-1,5), glPointSize(0/-1), glLineWidth(0), glOrtho(l=r), glClear with a bad bit (no clear)."""
    _setup(gl)
    gl.glViewport(0, 0, -1, 5)
    gl.glGetError()                                     # INVALID_VALUE
    gl.glViewport(0, 0, 5, -1)
    gl.glGetError()
    gl.glGetIntegerv(gl.GL_VIEWPORT)                    # unchanged: 0 0 16 16
    gl.glPointSize(0.0)
    gl.glGetError()
    gl.glPointSize(-1.0)
    gl.glGetError()
    gl.glLineWidth(0.0)
    gl.glGetError()
    gl.glLineWidth(-2.5)
    gl.glGetError()
    gl.glGetFloatv(gl.GL_POINT_SIZE)
    gl.glGetFloatv(gl.GL_LINE_WIDTH)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(0.0, 0.0, 0.0, 1.0, -1.0, 1.0)           # left == right
    gl.glGetError()
    gl.glOrtho(0.0, 1.0, 2.0, 2.0, -1.0, 1.0)           # bottom == top
    gl.glGetError()
    gl.glOrtho(0.0, 1.0, 0.0, 1.0, 1.0, 1.0)            # near == far
    gl.glGetError()
    glu.gluOrtho2D(1.0, 1.0, 0.0, 1.0)
    gl.glGetError()
    gl.glGetFloatv(gl.GL_PROJECTION_MATRIX)             # still the setup ortho
    gl.glMatrixMode(gl.GL_MODELVIEW)
    _tri(gl, 1.0, 1.0, 15.0, 2.0, 8.0, 15.0, (0.0, 1.0, 0.0))
    # A clear with an invalid bit does nothing: the green triangle survives.
    gl.glClearColor(1.0, 0.0, 0.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | 0x8)
    gl.glGetError()
    gl.glClear(0x1)
    gl.glGetError()
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def err_array_errors(gl, glu, glut):
    """Bad array calls: glVertexPointer size 1/5 or stride -1, glColorPointer size 2 or stride -4, negative counts: INVALID_VALUE; RGB triangle."""
    _setup(gl)
    good = np.array([[2.0, 2.0], [14.0, 2.0], [8.0, 14.0]], dtype=np.float32)
    colours = np.array([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1]], dtype=np.float32)
    other = np.array([[0.0, 0.0, 0.0, 0.0, 0.0], [16.0, 0.0, 0.0, 0.0, 0.0], [0.0, 16.0, 0.0, 0.0, 0.0]],
                     dtype=np.float32)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, good)
    gl.glColorPointer(4, gl.GL_FLOAT, 0, colours)
    gl.glGetError()                                     # 0
    gl.glVertexPointer(1, gl.GL_FLOAT, 0, other)
    gl.glGetError()                                     # INVALID_VALUE
    gl.glVertexPointer(5, gl.GL_FLOAT, 0, other)
    gl.glGetError()
    gl.glColorPointer(2, gl.GL_FLOAT, 0, other)
    gl.glGetError()
    gl.glGetIntegerv(gl.GL_VERTEX_ARRAY_SIZE)           # 2: the rejected calls changed nothing
    gl.glGetIntegerv(gl.GL_COLOR_ARRAY_SIZE)            # 4
    # Negative strides. (Mesa 22.3 reports the error but still stores the new size and stride, so
    # the pointers are set again below and not queried in between.)
    gl.glVertexPointer(3, gl.GL_FLOAT, -1, other)
    gl.glGetError()
    gl.glColorPointer(4, gl.GL_FLOAT, -4, other)
    gl.glGetError()
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, good)
    gl.glColorPointer(4, gl.GL_FLOAT, 0, colours)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, -3)
    gl.glGetError()                                     # INVALID_VALUE
    gl.glDrawElements(gl.GL_TRIANGLES, -3, gl.GL_UNSIGNED_INT, np.array([0, 1, 2], dtype=np.uint32))
    gl.glGetError()                                     # INVALID_VALUE
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 0)              # count 0 is fine and draws nothing
    gl.glGetError()
    gl.glDrawElements(gl.GL_TRIANGLES, 0, gl.GL_UNSIGNED_SHORT, np.array([0], dtype=np.uint16))
    gl.glGetError()
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)              # the smooth RGB triangle
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def err_inside_begin_end_state(gl, glu, glut):
    """glClear, glMatrixMode, glLoadIdentity, glViewport, glDepthFunc, glEnable inside glBegin/glEnd: INVALID_OPERATION, state kept, triangles drawn."""
    _setup(gl)
    gl.glTranslatef(0.5, 0.0, 0.0)
    cases = [
        lambda: gl.glClear(gl.GL_COLOR_BUFFER_BIT),
        lambda: gl.glMatrixMode(gl.GL_PROJECTION),
        lambda: gl.glLoadIdentity(),
        lambda: gl.glViewport(0, 0, 4, 4),
        lambda: gl.glDepthFunc(gl.GL_GREATER),
        lambda: gl.glEnable(gl.GL_DEPTH_TEST),
    ]
    colours = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (1, 0, 1), (0, 1, 1)]
    for k, bad in enumerate(cases):
        x, y = 1.0 + 5.0 * (k % 3), 1.0 + 7.0 * (k // 3)
        gl.glColor3f(*colours[k])
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glVertex2f(x, y)
        gl.glVertex2f(x + 4.0, y)
        bad()
        gl.glVertex2f(x, y + 6.0)
        gl.glEnd()
        gl.glGetError()                                 # INVALID_OPERATION
        gl.glGetError()                                 # 0
    gl.glGetIntegerv(gl.GL_MATRIX_MODE)                 # still GL_MODELVIEW
    gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)              # still the translation
    gl.glGetIntegerv(gl.GL_VIEWPORT)                    # still 0 0 16 16
    gl.glGetIntegerv(gl.GL_DEPTH_FUNC)                  # still GL_LESS
    gl.glIsEnabled(gl.GL_DEPTH_TEST)                    # still off
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def err_inside_begin_end_misc(gl, glu, glut):
    """More calls that are illegal between glBegin/glEnd (push/pop, sizes, glDrawArrays, glFlush, glGetError itself, glIsEnabled...): INVALID_OPERATION."""
    _setup(gl)
    pos = np.array([[0.0, 0.0], [16.0, 0.0], [0.0, 16.0]], dtype=np.float32)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, pos)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    cases = [
        lambda: gl.glPushMatrix(),
        lambda: gl.glPopMatrix(),
        lambda: gl.glPointSize(4.0),
        lambda: gl.glLineWidth(3.0),
        lambda: gl.glShadeModel(gl.GL_FLAT),
        lambda: gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3),
        lambda: gl.glFlush(),
        lambda: gl.glFinish(),
        lambda: gl.glDepthMask(gl.GL_FALSE),
        lambda: gl.glClearColor(1.0, 0.0, 0.0, 1.0),
        lambda: gl.glClearDepth(0.5),
        lambda: gl.glOrtho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0),
        lambda: gl.glDepthRange(0.2, 0.4),
        lambda: gl.glTranslatef(3.0, 3.0, 0.0),
        lambda: gl.glIsEnabled(gl.GL_DEPTH_TEST),      # returns 0 as well
        lambda: gl.glGetError(),                        # returns 0 and records the error
    ]
    for k, bad in enumerate(cases):
        x, y = 0.5 + 4.0 * (k % 4), 0.5 + 4.0 * (k // 4)
        gl.glColor3f(0.3 + 0.7 * (k % 2), 0.2 + 0.05 * k, 1.0 - 0.06 * k)
        gl.glBegin(gl.GL_QUADS)
        gl.glVertex2f(x, y)
        gl.glVertex2f(x + 3.0, y)
        bad()
        gl.glVertex2f(x + 3.0, y + 3.0)
        gl.glVertex2f(x, y + 3.0)
        gl.glEnd()
        gl.glGetError()                                 # INVALID_OPERATION
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glGetIntegerv(gl.GL_MODELVIEW_STACK_DEPTH)       # 1
    gl.glGetFloatv(gl.GL_POINT_SIZE)                    # 1
    gl.glGetFloatv(gl.GL_LINE_WIDTH)                    # 1
    gl.glGetIntegerv(gl.GL_SHADE_MODEL)                 # GL_SMOOTH
    gl.glGetBooleanv(gl.GL_DEPTH_WRITEMASK)             # true
    gl.glGetFloatv(gl.GL_COLOR_CLEAR_VALUE)
    gl.glGetFloatv(gl.GL_DEPTH_RANGE)
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def err_begin_end_pairing(gl, glu, glut):
    """glEnd without glBegin, glBegin twice, a bad glBegin inside a good one, glEnd twice: the right errors; the good triangles still draw."""
    _setup(gl)
    gl.glEnd()
    gl.glGetError()                                     # INVALID_OPERATION
    # glBegin twice: the second is an error, the first primitive continues.
    gl.glColor3f(1.0, 0.5, 0.0)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex2f(1.0, 1.0)
    gl.glVertex2f(9.0, 1.0)
    gl.glVertex2f(1.0, 9.0)
    gl.glEnd()
    gl.glGetError()                                     # INVALID_OPERATION
    gl.glGetError()                                     # 0
    # A glBegin with a bad mode inside a good glBegin.
    gl.glColor3f(0.0, 1.0, 0.5)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex2f(15.0, 15.0)
    gl.glBegin(0x1234)
    gl.glVertex2f(7.0, 15.0)
    gl.glVertex2f(15.0, 7.0)
    gl.glEnd()
    gl.glGetError()
    # glEnd twice.
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex2f(12.5, 3.5)
    gl.glEnd()
    gl.glEnd()
    gl.glGetError()                                     # INVALID_OPERATION
    # A bad glBegin leaves us outside: its glEnd is an error too, but only the first error sticks.
    gl.glBegin(0x1234)
    gl.glEnd()
    gl.glGetError()                                     # INVALID_ENUM
    gl.glGetError()                                     # 0
    gl.glGetError()


def _stack_scene(gl, mode, depth_query):
    """40 pushes and 40 pops on the `mode` stack with glGetError after each, drawing between them."""
    _setup(gl)
    gl.glMatrixMode(mode)
    gl.glGetIntegerv(depth_query)                       # 1
    # Push 40 times; the 32nd and later pushes overflow. The translations still apply to the top.
    for _ in range(40):
        gl.glPushMatrix()
        gl.glGetError()
        gl.glTranslatef(0.25, 0.0, 0.0)
    gl.glGetIntegerv(depth_query)                       # 32
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glPointSize(3.0)
    gl.glColor3f(1.0, 1.0, 0.0)
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex2f(2.5, 12.5)                            # shifted right by 40 translations
    gl.glEnd()
    gl.glMatrixMode(mode)
    # Pop 40 times; the 32nd and later pops underflow.
    for _ in range(40):
        gl.glPopMatrix()
        gl.glGetError()
    gl.glGetIntegerv(depth_query)                       # 1
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glColor3f(0.0, 1.0, 1.0)
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex2f(2.5, 4.5)                             # back at the base matrix
    gl.glEnd()
    gl.glPointSize(1.0)
    _tri(gl, 1.0, 7.0, 15.0, 7.0, 8.0, 10.0, (0.6, 0.3, 1.0))
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def err_stack_modelview(gl, glu, glut):
    """Modelview stack: 40 pushes (overflow from the 32nd on, GL_STACK_OVERFLOW) then 40 pops (GL_STACK_UNDERFLOW); two points, one bar."""
    _stack_scene(gl, gl.GL_MODELVIEW, gl.GL_MODELVIEW_STACK_DEPTH)
    gl.glGetIntegerv(gl.GL_PROJECTION_STACK_DEPTH)      # untouched: 1


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def err_stack_projection(gl, glu, glut):
    """Projection stack: 40 pushes (overflow) then 40 pops (underflow); the modelview stack is untouched; two points, one bar."""
    _stack_scene(gl, gl.GL_PROJECTION, gl.GL_PROJECTION_STACK_DEPTH)
    gl.glGetIntegerv(gl.GL_MODELVIEW_STACK_DEPTH)       # untouched: 1


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def err_first_error_sticks(gl, glu, glut):
    """Two bad calls then three glGetError: only the first error is reported (e.g. 0x500, 0, 0), for several pairs of error kinds."""
    _setup(gl)
    gl.glGetError()                                     # 0
    pairs = [
        (lambda: gl.glEnable(0xFFFF), lambda: gl.glViewport(0, 0, -1, -1)),       # ENUM, VALUE
        (lambda: gl.glViewport(0, 0, -1, -1), lambda: gl.glEnable(0xFFFF)),       # VALUE, ENUM
        (lambda: gl.glEnd(), lambda: gl.glShadeModel(0)),                        # OPERATION, ENUM
        (lambda: gl.glPopMatrix(), lambda: gl.glPointSize(-1.0)),                # UNDERFLOW, VALUE
        (lambda: gl.glDepthFunc(0), lambda: gl.glPopMatrix()),                   # ENUM, UNDERFLOW
        (lambda: (gl.glBegin(gl.GL_LINES), gl.glClear(gl.GL_COLOR_BUFFER_BIT), gl.glEnd()),
         lambda: gl.glMatrixMode(0)),                                             # OPERATION, ENUM
    ]
    for first, second in pairs:
        first()
        second()
        gl.glGetError()
        gl.glGetError()
        gl.glGetError()
    # Three errors of one kind: still one report.
    gl.glLineWidth(0.0)
    gl.glLineWidth(-1.0)
    gl.glPointSize(0.0)
    gl.glGetError()
    gl.glGetError()
    _tri(gl, 1.0, 1.0, 15.0, 8.0, 1.0, 15.0, (1.0, 0.4, 0.4))
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def err_state_unchanged(gl, glu, glut):
    """A rejected call leaves the previous value: viewport 2,2,12,12, flat shading, GREATER, sizes 3 and 2, projection mode; drawn with them."""
    _setup(gl)
    gl.glViewport(2, 2, 12, 12)
    gl.glViewport(0, 0, -1, 5)
    gl.glGetError()
    gl.glGetIntegerv(gl.GL_VIEWPORT)
    gl.glShadeModel(gl.GL_FLAT)
    gl.glShadeModel(0x1234)
    gl.glGetError()
    gl.glGetIntegerv(gl.GL_SHADE_MODEL)
    gl.glDepthFunc(gl.GL_GREATER)
    gl.glDepthFunc(gl.GL_POINTS)
    gl.glGetError()
    gl.glGetIntegerv(gl.GL_DEPTH_FUNC)
    gl.glPointSize(3.0)
    gl.glPointSize(-1.0)
    gl.glGetError()
    gl.glGetFloatv(gl.GL_POINT_SIZE)
    gl.glLineWidth(2.0)
    gl.glLineWidth(0.0)
    gl.glGetError()
    gl.glGetFloatv(gl.GL_LINE_WIDTH)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glMatrixMode(0x1234)
    gl.glGetError()
    gl.glGetIntegerv(gl.GL_MATRIX_MODE)
    gl.glOrtho(0.0, 0.0, 0.0, 16.0, -1.0, 1.0)
    gl.glGetError()
    gl.glGetFloatv(gl.GL_PROJECTION_MATRIX)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glClearDepth(0.0)
    gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
    # Drawn with GREATER against depth 0, flat shaded, inside the 12x12 viewport.
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1.0, 0.0, 0.0)
    gl.glVertex2f(0.0, 0.0)
    gl.glColor3f(0.0, 1.0, 0.0)
    gl.glVertex2f(16.0, 0.0)
    gl.glColor3f(0.0, 0.5, 1.0)
    gl.glVertex2f(0.0, 16.0)
    gl.glEnd()
    gl.glBegin(gl.GL_LINES)
    gl.glColor3f(1.0, 1.0, 0.0)
    gl.glVertex2f(0.0, 14.0)
    gl.glVertex2f(16.0, 14.0)
    gl.glEnd()
    gl.glBegin(gl.GL_POINTS)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glVertex2f(12.0, 8.0)
    gl.glEnd()
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE, compare_depth=False)
def err_nan_inf_vertices(gl, glu, glut):
    """NaN and infinite vertex coordinates (x, y, z, w) in triangles, lines, points between good triangles: no crash, good ones intact."""
    _setup(gl)
    gl.glEnable(gl.GL_DEPTH_TEST)
    _tri(gl, 1.0, 1.0, 7.0, 1.0, 1.0, 7.0, (1.0, 0.0, 0.0))
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glBegin(gl.GL_TRIANGLES)
    for bad in [(NAN, 5.0, 0.0, 1.0), (5.0, NAN, 0.0, 1.0), (5.0, 5.0, NAN, 1.0), (5.0, 5.0, 0.0, NAN),
                (INF, 5.0, 0.0, 1.0), (-INF, 5.0, 0.0, 1.0), (5.0, INF, 0.0, 1.0), (5.0, 5.0, INF, 1.0),
                (5.0, 5.0, 0.0, INF), (INF, INF, INF, INF)]:
        gl.glVertex2f(9.0, 9.0)
        gl.glVertex2f(15.0, 9.0)
        gl.glVertex4f(*bad)
    gl.glEnd()
    gl.glBegin(gl.GL_LINES)
    gl.glVertex2f(1.0, 14.5)
    gl.glVertex3f(NAN, 14.5, 0.0)
    gl.glVertex2f(1.0, 13.5)
    gl.glVertex2f(INF, 13.5)
    gl.glEnd()
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex2f(NAN, NAN)
    gl.glVertex3f(3.5, 10.5, INF)
    gl.glVertex4f(3.5, 11.5, 0.0, NAN)
    gl.glEnd()
    gl.glBegin(gl.GL_QUADS)
    gl.glVertex2d(9.0, 1.0)
    gl.glVertex2d(15.0, 1.0)
    gl.glVertex2d(NAN, 7.0)
    gl.glVertex2d(9.0, 7.0)
    gl.glEnd()
    _tri(gl, 9.0, 10.0, 15.0, 10.0, 15.0, 15.0, (0.0, 1.0, 0.0))
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE, compare_depth=False)
def err_nan_inf_colours(gl, glu, glut):
    """NaN and infinite colours on vertices of smooth and flat triangles, lines and points: no crash; inf clamps to 1, -inf to 0."""
    _setup(gl)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(INF, 0.0, 0.0)                         # clamps to (1, 0, 0)
    gl.glVertex2f(1.0, 1.0)
    gl.glColor3f(0.0, INF, -INF)
    gl.glVertex2f(7.0, 1.0)
    gl.glColor3f(-INF, 0.0, INF)
    gl.glVertex2f(1.0, 7.0)
    gl.glColor3f(NAN, 0.5, 0.5)
    gl.glVertex2f(9.0, 1.0)
    gl.glColor3f(0.5, NAN, 0.5)
    gl.glVertex2f(15.0, 1.0)
    gl.glColor4f(0.5, 0.5, NAN, NAN)
    gl.glVertex2f(9.0, 7.0)
    gl.glEnd()
    gl.glShadeModel(gl.GL_FLAT)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(0.0, 1.0, 0.0)
    gl.glVertex2f(1.0, 9.0)
    gl.glVertex2f(7.0, 9.0)
    gl.glColor4d(INF, -INF, 0.5, INF)                   # provoking vertex
    gl.glVertex2f(1.0, 15.0)
    gl.glEnd()
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glBegin(gl.GL_LINES)
    gl.glColor3f(NAN, NAN, NAN)
    gl.glVertex2f(9.0, 9.5)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glVertex2f(15.0, 9.5)
    gl.glEnd()
    gl.glPointSize(2.0)
    gl.glBegin(gl.GL_POINTS)
    gl.glColor3f(INF, INF, 0.0)
    gl.glVertex2f(10.0, 13.0)
    gl.glColor3f(-INF, NAN, INF)
    gl.glVertex2f(13.0, 13.0)
    gl.glEnd()
    gl.glPointSize(1.0)
    gl.glColor4f(INF, -INF, 0.25, INF)
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)                 # the unclamped current colour
    gl.glGetError()
