"""Display lists: geometry, state (materials, matrices, colours), GL_COMPILE_AND_EXECUTE, nested
lists to and past Mesa's nesting limit (64), glCallLists with every id type and glListBase (as
text drawing uses them), lists redefined and deleted, vertex arrays dereferenced when the list is
compiled, errors read with glGetError and queries inside a list (which run at once).

List names are literal (a recorded scene cannot use glGenLists' result); the glGenLists calls made
are compared as queries.
"""
from __future__ import annotations

import math

import numpy as np

from . import scene
from .common import PALETTE, load_frustum, setup_window

FEATURE = "display_lists"
SIZE = 32


def _square(gl, x, y, size, colour):
    gl.glColor3f(*colour)
    gl.glBegin(gl.GL_QUADS)
    gl.glVertex2f(x, y)
    gl.glVertex2f(x + size, y)
    gl.glVertex2f(x + size, y + size)
    gl.glVertex2f(x, y + size)
    gl.glEnd()


def _sphere(gl, stacks, slices, radius=1.0):
    """Quad strips with unit normals, stack by stack (compiled into a list by the caller)."""
    for i in range(stacks):
        gl.glBegin(gl.GL_QUAD_STRIP)
        for j in range(slices + 1):
            for k in (i + 1, i):
                a, b = math.pi * k / stacks, 2.0 * math.pi * j / slices
                x, y, z = math.sin(a) * math.cos(b), math.sin(a) * math.sin(b), math.cos(a)
                gl.glNormal3f(x, y, z)
                gl.glVertex3f(radius * x, radius * y, radius * z)
        gl.glEnd()


def _lights(gl):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 1.0, 2.0, 0.0))
    gl.glEnable(gl.GL_DEPTH_TEST)


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def dl_geometry(gl, glu, glut):
    """A list of glBegin/glEnd blocks (per-vertex colours, a colour set before the list runs for the vertices before the first glColor) called three times at different places."""
    setup_window(gl, SIZE, SIZE, (0.0, 0.0, 0.2, 1.0))
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex2f(0.0, 0.0)            # the current colour when the list runs
    gl.glColor3f(1.0, 0.0, 0.0)
    gl.glVertex2f(10.0, 0.0)
    gl.glColor3f(0.0, 1.0, 0.0)
    gl.glVertex2f(0.0, 10.0)
    gl.glEnd()
    gl.glBegin(gl.GL_LINES)
    gl.glVertex2f(0.5, 12.5)
    gl.glVertex2f(12.5, 12.5)
    gl.glEnd()
    gl.glEndList()
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glCallList(1)
    gl.glTranslatef(16.0, 2.0, 0.0)
    gl.glColor3f(0.0, 0.5, 1.0)
    gl.glCallList(1)                  # the first vertex takes this colour; the line stays green
    gl.glTranslatef(-10.0, 14.0, 0.0)
    gl.glCallList(1)
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def dl_lit_spheres(gl, glu, glut):
    """A lit sphere compiled once and called four times with different transforms and materials (the bench's case, small)."""
    gl.glViewport(0, 0, SIZE, SIZE)
    gl.glClearColor(0.1, 0.1, 0.1, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    load_frustum(gl, -0.5, 0.5, -0.5, 0.5, 1.0, 20.0)
    _lights(gl)
    gl.glNewList(5, gl.GL_COMPILE)
    _sphere(gl, 8, 12)
    gl.glEndList()
    for i, (x, y) in enumerate(((-1.1, -1.1), (1.1, -1.1), (-1.1, 1.1), (1.1, 1.1))):
        gl.glPushMatrix()
        gl.glTranslatef(x, y, -6.0)
        gl.glRotatef(30.0 * i, 0.0, 1.0, 0.0)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, PALETTE[i] + (1.0,))
        gl.glCallList(5)
        gl.glPopMatrix()
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def dl_quads(gl, glu, glut):
    """GL_QUADS and GL_POLYGON blocks in a list, with a colour per corner so that the split into triangles shows: Mesa's list path draws quads as indexed triangles (its split differs from immediate mode's)."""
    setup_window(gl, SIZE, SIZE, (0.0, 0.0, 0.0, 1.0))
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((1.0, 1.0), (17.0, 1.0)):
        for k, (dx, dy) in enumerate(((0, 0), (14, 1), (13, 14), (1, 12))):
            gl.glColor3f(*PALETTE[k])
            gl.glVertex2f(x + dx, y + dy)
    gl.glEnd()
    gl.glBegin(gl.GL_POLYGON)
    for k, (dx, dy) in enumerate(((0, 0), (14, 2), (12, 14), (2, 13), (-1, 6))):
        gl.glColor3f(*PALETTE[k + 3])
        gl.glVertex2f(3.0 + dx, 17.0 + dy)
    gl.glEnd()
    gl.glBegin(gl.GL_QUAD_STRIP)
    for k, (dx, dy) in enumerate(((0, 0), (1, 13), (7, 1), (6, 14), (13, 0), (14, 12))):
        gl.glColor3f(*PALETTE[k + 5])
        gl.glVertex2f(17.0 + dx, 17.0 + dy)
    gl.glEnd()
    gl.glEndList()
    gl.glCallList(1)
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def dl_state(gl, glu, glut):
    """Lists of state only: a material, a matrix (glMultMatrixf, glScalef), a colour, glEnable; state lists called around geometry, then the state queried."""
    gl.glViewport(0, 0, SIZE, SIZE)
    gl.glClearColor(0.0, 0.0, 0.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    load_frustum(gl, -0.5, 0.5, -0.5, 0.5, 1.0, 20.0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 1.0, 2.0, 0.0))
    gl.glNewList(10, gl.GL_COMPILE)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (1.0, 0.6, 0.1, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 20.0)
    gl.glEndList()
    gl.glNewList(11, gl.GL_COMPILE)
    gl.glMultMatrixf(np.array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.8, 0.5, -6, 1], np.float32))
    gl.glScalef(0.7, 0.7, 0.7)
    gl.glEndList()
    gl.glNewList(12, gl.GL_COMPILE)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glColor3f(0.2, 0.9, 0.4)
    gl.glEndList()
    gl.glNewList(13, gl.GL_COMPILE)
    _sphere(gl, 6, 10)
    gl.glEndList()
    gl.glCallList(10)
    gl.glPushMatrix()
    gl.glCallList(11)
    gl.glCallList(13)
    gl.glPopMatrix()
    gl.glCallList(12)
    gl.glPushMatrix()
    gl.glTranslatef(-0.9, -0.6, -6.0)
    gl.glScalef(0.5, 0.5, 0.5)
    gl.glCallList(13)
    gl.glPopMatrix()
    gl.glIsEnabled(gl.GL_LIGHTING), gl.glIsEnabled(gl.GL_DEPTH_TEST)
    gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE)
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def dl_compile_and_execute(gl, glu, glut):
    """GL_COMPILE_AND_EXECUTE draws while compiling (the left square) and the list draws again when called (right); GL_COMPILE draws nothing until called; GL_LIST_INDEX and GL_LIST_MODE inside and after."""
    setup_window(gl, SIZE, SIZE, (0.0, 0.0, 0.0, 1.0))
    gl.glNewList(1, gl.GL_COMPILE_AND_EXECUTE)
    gl.glGetIntegerv(gl.GL_LIST_INDEX), gl.glGetIntegerv(gl.GL_LIST_MODE)
    _square(gl, 2.0, 2.0, 10.0, (1.0, 0.5, 0.0))
    gl.glTranslatef(16.0, 0.0, 0.0)
    gl.glEndList()
    gl.glCallList(1)
    gl.glLoadIdentity()
    gl.glNewList(2, gl.GL_COMPILE)
    gl.glGetIntegerv(gl.GL_LIST_MODE)
    _square(gl, 2.0, 18.0, 10.0, (0.0, 1.0, 1.0))
    gl.glEndList()
    gl.glGetIntegerv(gl.GL_LIST_INDEX), gl.glGetIntegerv(gl.GL_LIST_MODE)
    gl.glTranslatef(14.0, 0.0, 0.0)
    gl.glCallList(2)
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def dl_nesting(gl, glu, glut):
    """A chain of 70 lists, each moving right by a step, drawing a point and calling the next: Mesa runs 64 levels and skips the deeper calls; a list calling itself stops at the same depth."""
    setup_window(gl, SIZE, SIZE, (0.0, 0.0, 0.0, 1.0))
    gl.glPointSize(1.0)
    for name in range(1, 71):
        gl.glNewList(name, gl.GL_COMPILE)
        gl.glTranslatef(0.4, 0.0, 0.0)
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex2f(1.5, 4.5)
        gl.glEnd()
        gl.glCallList(name + 1)
        gl.glEndList()
    gl.glColor3f(1.0, 1.0, 0.0)
    gl.glCallList(1)
    gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
    gl.glLoadIdentity()
    gl.glNewList(100, gl.GL_COMPILE)
    gl.glTranslatef(0.0, 0.4, 0.0)
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex2f(20.5, 1.5)
    gl.glEnd()
    gl.glCallList(100)
    gl.glEndList()
    gl.glColor3f(0.0, 1.0, 1.0)
    gl.glCallList(100)
    gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
    gl.glGetError()


@scene(feature=FEATURE, width=48, height=16)
def dl_call_lists_text(gl, glu, glut):
    """Text-like use: one list per 'glyph' (a bar of its code's height that moves the pen), glListBase and glCallLists with bytes, then each id type (BYTE, UNSIGNED_BYTE, SHORT, UNSIGNED_SHORT, INT, UNSIGNED_INT, FLOAT, 2_BYTES, 3_BYTES, 4_BYTES) on its own row of pens."""
    setup_window(gl, 48, 16, (0.0, 0.0, 0.0, 1.0))
    base = 1000
    for code in range(1, 6):
        gl.glNewList(base + code, gl.GL_COMPILE)
        gl.glColor3f(*PALETTE[code])
        gl.glRectf(0.0, 0.0, 1.0, float(code))
        gl.glTranslatef(1.5, 0.0, 0.0)
        gl.glEndList()
    gl.glListBase(base)
    gl.glPushMatrix()
    gl.glCallLists(5, gl.GL_UNSIGNED_BYTE, b"\x01\x03\x05\x02\x04")
    gl.glPopMatrix()
    gl.glGetIntegerv(gl.GL_LIST_BASE)
    forms = [(gl.GL_BYTE, np.array([1, 2], np.int8)), (gl.GL_UNSIGNED_BYTE, b"\x02\x01"),
             (gl.GL_SHORT, np.array([3, 1], np.int16)), (gl.GL_UNSIGNED_SHORT, np.array([1, 3], np.uint16)),
             (gl.GL_INT, np.array([4, 1], np.int32)), (gl.GL_UNSIGNED_INT, np.array([1, 4], np.uint32)),
             (gl.GL_FLOAT, np.array([2.0, 5.0], np.float32)), (0x1407, b"\x00\x05\x00\x01"),
             (0x1408, b"\x00\x00\x01\x00\x00\x02"), (0x1409, b"\x00\x00\x00\x03\x00\x00\x00\x03")]
    gl.glTranslatef(0.0, 6.0, 0.0)
    for i, (type_, ids) in enumerate(forms):
        gl.glPushMatrix()
        gl.glTranslatef(4.5 * i + 1.0, 0.0, 0.0)
        gl.glCallLists(2, type_, ids)
        gl.glPopMatrix()
    gl.glListBase(base + 2)
    gl.glTranslatef(0.0, 5.0, 0.0)
    gl.glCallLists(3, gl.GL_BYTE, np.array([-1, 1, 3], np.int8))
    gl.glCallLists(2, gl.GL_DOUBLE, np.array([1.0, 2.0]))
    gl.glGetError()
    gl.glCallLists(-1, gl.GL_BYTE, b"\x01")
    gl.glGetError()
    gl.glListBase(0)


@scene(feature=FEATURE, width=96, height=32)
def dl_bitmap_font_lists(gl, glu, glut):
    """A GLUT program's font lists: one list per character holding glutBitmapCharacter (a glBitmap
    that unpacks its glyph), called with glCallLists over a string, once under the unpack state the
    lists were compiled with and once after glPixelStorei(GL_UNPACK_ALIGNMENT, 8) and a row length:
    GL unpacked the glyphs when the lists were compiled, so both lines look the same; a glDrawPixels
    and a glPolygonStipple compiled into lists replay likewise."""
    setup_window(gl, 96, 32, (0.0, 0.0, 0.0, 1.0))
    base = 2000
    for code in range(32, 128):
        gl.glNewList(base + code, gl.GL_COMPILE)
        glut.glutBitmapCharacter("GLUT_BITMAP_8_BY_13", code)
        gl.glEndList()
    pixels = np.arange(6 * 5 * 4, dtype=np.uint8).reshape(5, 6, 4) * 3
    gl.glNewList(base, gl.GL_COMPILE)
    gl.glDrawPixels(6, 5, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, pixels)
    gl.glEndList()
    stipple = np.tile(np.array([0xF0, 0x0F, 0xFF, 0x00], np.uint8), 32)
    gl.glNewList(base + 1, gl.GL_COMPILE)
    gl.glPolygonStipple(stipple)
    gl.glEndList()
    gl.glListBase(base)
    for row, (alignment, row_length) in enumerate(((4, 0), (8, 3))):
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, alignment)
        gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, row_length)
        gl.glColor3f(*PALETTE[row + 1])
        gl.glRasterPos2f(2.0, 18.0 - 14.0 * row)
        gl.glCallLists(7, gl.GL_UNSIGNED_BYTE, b"Lists!?")
        gl.glRasterPos2f(80.0 + 8.0 * row, 18.0 - 14.0 * row)
        gl.glCallList(base)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 4)
    gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, 0)
    gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, 1)
    gl.glCallList(base + 1)
    gl.glEnable(gl.GL_POLYGON_STIPPLE)
    gl.glColor3f(*PALETTE[3])
    gl.glRectf(60.0, 0.0, 76.0, 32.0)
    gl.glDisable(gl.GL_POLYGON_STIPPLE)
    gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, 0)
    gl.glListBase(0)


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def dl_redefine_delete(gl, glu, glut):
    """A list redefined: the new contents draw, and the glCallList(1) compiled into its new contents calls the new list (GL_COMPILE runs nothing while compiling), so the squares repeat to the right until they leave the window or the nesting limit; a list deleted (then calling it draws nothing); names reserved by glGenLists and freed by glDeleteLists."""
    setup_window(gl, SIZE, SIZE, (0.0, 0.0, 0.0, 1.0))
    gl.glGenLists(4)
    gl.glIsList(1), gl.glIsList(4), gl.glIsList(5)
    gl.glNewList(1, gl.GL_COMPILE)
    _square(gl, 2.0, 2.0, 8.0, (1.0, 0.0, 0.0))
    gl.glEndList()
    gl.glNewList(1, gl.GL_COMPILE)
    _square(gl, 2.0, 12.0, 8.0, (0.0, 1.0, 0.0))
    gl.glTranslatef(12.0, 0.0, 0.0)
    gl.glCallList(1)                   # compiled: the new list 1 when it runs, so it recurses
    gl.glEndList()
    gl.glCallList(1)
    gl.glLoadIdentity()
    gl.glNewList(2, gl.GL_COMPILE)
    _square(gl, 22.0, 22.0, 8.0, (0.0, 0.0, 1.0))
    gl.glEndList()
    gl.glDeleteLists(2, 3)
    gl.glIsList(2), gl.glIsList(3), gl.glIsList(1)
    gl.glCallList(2)
    gl.glGenLists(1)
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def dl_vertex_arrays(gl, glu, glut):
    """glDrawArrays, glDrawElements and glArrayElement compiled into a list take the arrays as they are then: the pointer set to other data afterwards, and the colour array disabled, change nothing when the list runs."""
    setup_window(gl, SIZE, SIZE, (0.0, 0.0, 0.0, 1.0))
    positions = np.array([[2, 2], [14, 2], [2, 14], [18, 18], [30, 18], [18, 30]], np.float32)
    colours = np.array([PALETTE[0], PALETTE[1], PALETTE[2]] * 2, np.float32)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, positions)
    gl.glColorPointer(3, gl.GL_FLOAT, 0, colours)
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
    gl.glDrawElements(gl.GL_TRIANGLES, 3, gl.GL_UNSIGNED_SHORT, np.array([5, 4, 3], np.uint16))
    gl.glBegin(gl.GL_LINES)
    gl.glArrayElement(1)
    gl.glArrayElement(4)
    gl.glEnd()
    gl.glEndList()
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, positions[::-1].copy() * 0.5)
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    gl.glColor3f(0.3, 0.3, 0.3)
    gl.glCallList(1)
    gl.glIsEnabled(gl.GL_COLOR_ARRAY)
    gl.glGetError()


@scene(feature=FEATURE, width=16, height=16)
def dl_errors(gl, glu, glut):
    """The errors of the list calls read with glGetError: glNewList with name 0, a bad mode, inside a list; glEndList without a list; glCallList(0); negative ranges; a compiled bad call's error when the list runs, not when compiled; list calls between glBegin and glEnd; queries inside a list run at once."""
    setup_window(gl, 16, 16, (0.0, 0.0, 0.2, 1.0))
    gl.glGetError()
    gl.glNewList(0, gl.GL_COMPILE)
    gl.glGetError()
    gl.glNewList(1, 0x1234)
    gl.glGetError()
    gl.glEndList()
    gl.glGetError()
    gl.glCallList(0)
    gl.glGetError()
    gl.glGenLists(-2)
    gl.glGetError()
    gl.glDeleteLists(1, -1)
    gl.glGetError()
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glNewList(2, gl.GL_COMPILE)
    gl.glGetError()
    gl.glColor3f(1.0, 0.0, 0.0)
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)       # runs now: the colour is not yet red
    gl.glDepthFunc(0x1234)
    gl.glGetError()                           # compiled calls report nothing now
    _square(gl, 4.0, 4.0, 8.0, (0.0, 1.0, 0.0))
    gl.glEndList()
    gl.glCallList(1)
    gl.glGetError()
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glGenLists(1)
    gl.glEnd()
    gl.glGetError()
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glDeleteLists(1, 1)
    gl.glEnd()
    gl.glGetError()
    gl.glIsList(1)
    gl.glGetError()


# ---------------------------------------------------------------------------------------------
# the bench case (conformance/bench.py): a lit sphere compiled once, called 16 times a frame

BENCH_W, BENCH_H = 320, 240
BENCH_DP = math.pi / 40            # 80 x 40 = 3,200 quads


def bench_sphere_list_setup(gl, glu, glut):
    """Camera, one light, and list 1: the unit sphere at dp = pi/40 (3,200 GL_QUADS with normals)."""
    from .lighting import _light, camera, draw_sphere_immediate
    camera(gl, glu, BENCH_W, BENCH_H, fovy=40.0, eye=(0.0, 0.0, 8.0))
    gl.glEnable(gl.GL_LIGHTING)
    _light(gl, 0, (1.0, 1.0, 1.0, 0.0))
    gl.glNewList(1, gl.GL_COMPILE)
    draw_sphere_immediate(gl, BENCH_DP)
    gl.glEndList()


def bench_sphere_list_frame(gl, glu, glut):
    """One frame: clear, then list 1 called 16 times in a 4 x 4 grid, each with its own transform and diffuse material."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    for i in range(16):
        gl.glPushMatrix()
        gl.glTranslatef(-2.4 + 1.6 * (i % 4), -1.8 + 1.2 * (i // 4), 0.0)
        gl.glRotatef(22.5 * i, 0.3, 1.0, 0.0)
        gl.glScalef(0.55, 0.55, 0.55)
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, PALETTE[i % len(PALETTE)] + (1.0,))
        gl.glCallList(1)
        gl.glPopMatrix()


def bench_sphere_arrays_setup(gl, glu, glut):
    """As bench_sphere_list_setup, the sphere in vertex and normal arrays instead of a list."""
    from .lighting import _light, camera, sphere_quads
    camera(gl, glu, BENCH_W, BENCH_H, fovy=40.0, eye=(0.0, 0.0, 8.0))
    gl.glEnable(gl.GL_LIGHTING)
    _light(gl, 0, (1.0, 1.0, 1.0, 0.0))
    positions, normals = sphere_quads(BENCH_DP)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, np.asarray(positions, np.float32))
    gl.glNormalPointer(gl.GL_FLOAT, 0, np.asarray(normals, np.float32))


def bench_sphere_arrays_frame(gl, glu, glut):
    """bench_sphere_list_frame's frame with glDrawArrays in place of glCallList: what drawing arrays costs."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    count = 4 * round(math.pi / BENCH_DP) * round(2 * math.pi / BENCH_DP)
    for i in range(16):
        gl.glPushMatrix()
        gl.glTranslatef(-2.4 + 1.6 * (i % 4), -1.8 + 1.2 * (i // 4), 0.0)
        gl.glRotatef(22.5 * i, 0.3, 1.0, 0.0)
        gl.glScalef(0.55, 0.55, 0.55)
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, PALETTE[i % len(PALETTE)] + (1.0,))
        gl.glDrawArrays(gl.GL_QUADS, 0, count)
        gl.glPopMatrix()
