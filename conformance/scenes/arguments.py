"""PyOpenGL's argument handling: what a call raises before GL sees it, and what GL then sees.

PyOpenGL converts each argument as ctypes converts it for the C type of its parameter: integers
wrap to the type's width (glColor3ub(300) is 44, glVertex2s(65538) is 2), floats where an integer
belongs, text and None raise ctypes.ArgumentError; fixed-size arrays (glVertex3fv, glLoadMatrixf)
must have exactly their size (ValueError); gl*Pointer with a type PyOpenGL has no array type for is
a KeyError before any GL call. The outputs compare the exception type of every call and every
glGetError; the pictures show what the wrapped values drew. The reference runs PyOpenGL with error
checking off, as every scene; tests/test_argument_handling.py compares the same classes with
checking on, and the argument kinds a trace cannot hold (numpy scalars).
"""
from __future__ import annotations

import numpy as np

from . import scene
from .common import setup_window

FEATURE = "arguments"
SIZE = 16
WRAP16 = 1 << 16
WRAP32 = 1 << 32


def _setup(gl):
    """The SIZE x SIZE window in window coordinates on dark blue, error flag read."""
    setup_window(gl, SIZE, SIZE, (0.0, 0.0, 0.2, 1.0))
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def arg_integer_vertices_wrap(gl, glu, glut):
    """glVertex*s/i with integers past the C type's range draw where the wrapped values lie: glVertex2s(65538, 65538) is (2, 2), glVertex3i(2**32 + 8, ...) is 8, glVertex3s(2147483647, ...) is -1."""
    _setup(gl)
    gl.glColor3f(1.0, 0.8, 0.0)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex2s(WRAP16 + 2, WRAP16 + 2)
    gl.glVertex2s(14, 2 - WRAP16)
    gl.glVertex3i(WRAP32 + 8, 14, 0)
    gl.glEnd()
    gl.glColor3f(0.0, 1.0, 0.5)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex3s(2147483647, 2147483647, 0)          # (-1, -1)
    gl.glVertex4s(6, 3 * WRAP16 - 1, -WRAP16, 1)        # (6, -1, 0, 1)
    gl.glVertex4i(-1, 6 - WRAP32, 2 * WRAP32, WRAP32 + 1)
    gl.glEnd()
    gl.glColor3f(1.0, 0.2, 0.6)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex2iv([WRAP32 + 10, 16])
    gl.glVertex3sv([16 + WRAP16, 10 - 4 * WRAP16, 0])
    gl.glVertex2sv([14 + WRAP16, 16])
    gl.glEnd()
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def arg_unsigned_byte_colours_wrap(gl, glu, glut):
    """glColor*ub and glColor*ubv with values past 0..255 colour with the wrapped byte: 300 is 44, -1 is 255, 384 is 128; the current colour is queried."""
    _setup(gl)
    quads = [((0, 0), lambda: gl.glColor3ub(300, -1, 256 + 128)),
             ((8, 0), lambda: gl.glColor4ub(2 ** 40 + 3, -255, 511, 10 ** 30)),
             ((0, 8), lambda: gl.glColor3ubv([300, 256 + 7, -100])),
             ((8, 8), lambda: gl.glColor4ubv((True, 1000, -2, 255)))]
    for (x, y), set_colour in quads:
        set_colour()
        gl.glGetFloatv(gl.GL_CURRENT_COLOR)
        gl.glBegin(gl.GL_QUADS)
        for dx, dy in ((0, 0), (8, 0), (8, 8), (0, 8)):
            gl.glVertex2i(x + dx, y + dy)
        gl.glEnd()
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def arg_integer_normals_and_lights(gl, glu, glut):
    """Lit quads whose normals come from glNormal3b/3s/3i with wrapped integers (200 is -56); glLighti(GL_LIGHT1, GL_LINEAR_ATTENUATION, 10**30) is accepted as 2**30, 2**31 + 5 is negative (INVALID_VALUE); glMateriali(GL_SHININESS, 2**32 + 7) is 7; the values are queried."""
    _setup(gl)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_LIGHT1)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.3, 0.5, 1.0, 0.0])
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, [8.0, 8.0, 4.0, 1.0])
    gl.glLighti(gl.GL_LIGHT1, gl.GL_LINEAR_ATTENUATION, 10 ** 30)
    gl.glGetError()                                              # 0: accepted
    gl.glGetLightfv(gl.GL_LIGHT1, gl.GL_LINEAR_ATTENUATION)
    gl.glLighti(gl.GL_LIGHT1, gl.GL_CONSTANT_ATTENUATION, 2 ** 31 + 5)
    gl.glGetError()                                              # INVALID_VALUE
    gl.glLighti(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, WRAP32 + 180)
    gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF)
    gl.glLightiv(gl.GL_LIGHT0, gl.GL_SPECULAR, [2 ** 31 - 1, WRAP32 + 2 ** 30, -1, 2 ** 31])
    gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR)
    gl.glMateriali(gl.GL_FRONT, gl.GL_SHININESS, WRAP32 + 7)
    gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_SHININESS)
    gl.glMateriali(gl.GL_FRONT, gl.GL_SHININESS, 10 ** 30)     # 2**30 > 128: INVALID_VALUE
    gl.glGetError()
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, WRAP32)        # 0
    gl.glGetIntegerv(gl.GL_LIGHT_MODEL_TWO_SIDE)
    normals = [lambda: gl.glNormal3b(200, 100, 127 + 256),
               lambda: gl.glNormal3s(40000, 3000, 20000 - WRAP16),
               lambda: gl.glNormal3i(2 ** 30, -2 ** 31 - 1 + WRAP32, 2 ** 31 + WRAP32),
               lambda: gl.glNormal3bv([20, 300, 100])]
    for (x, y), set_normal in zip(((0, 0), (8, 0), (0, 8), (8, 8)), normals):
        set_normal()
        gl.glGetFloatv(gl.GL_CURRENT_NORMAL)
        gl.glBegin(gl.GL_QUADS)
        for dx, dy in ((0, 0), (8, 0), (8, 8), (0, 8)):
            gl.glVertex2i(x + dx, y + dy)
        gl.glEnd()
    gl.glDisable(gl.GL_LIGHTING)
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def arg_fixed_size_arrays(gl, glu, glut):
    """Fixed-size *v calls with too few or too many values raise ValueError ("Expected 12 byte array, got 8 byte array") and give no vertex, colour or matrix; a number is an AttributeError; nested lists and other dtypes of the right size work."""
    _setup(gl)
    gl.glColor3fv([1.0, 0.0])                      # ValueError: the colour stays white
    gl.glColor4fv([1.0, 0.0, 0.0, 1.0, 0.0])
    gl.glLoadMatrixf(list(range(17)))
    gl.glLoadMatrixf(list(range(15)))
    gl.glMultMatrixd(np.eye(3))
    gl.glLoadMatrixd(None)
    gl.glMultMatrixf(5)
    gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)         # still the identity
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex3fv([-0.1, 0.9])
    gl.glVertex2fv([1.0, 1.0])
    gl.glVertex3fv([14.0, 1.0, 0.0, 1.0])
    gl.glVertex4dv([14.0, 1.0, 0.0])
    gl.glVertex3fv(5)
    gl.glVertex3dv(None)
    gl.glVertex2fv(np.array([[14.0], [1.0]]))
    gl.glVertex3iv([1.5, 14, 0])
    gl.glVertex3fv([[7.0, 14.0, 0.0]])
    gl.glEnd()
    gl.glColor3ubv(np.array([0, 200, 255], dtype=np.int64))
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex2dv(np.array([1.0, 15.0], dtype=np.float32))
    gl.glVertex2sv([15, 15, 0])
    gl.glVertex2iv((15, 8))
    gl.glVertex3sv(np.array([15, 15, 0], dtype=np.int32))
    gl.glEnd()
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def arg_wrong_python_types(gl, glu, glut):
    """A float where ctypes wants an integer (even 4.0), None, text, lists and huge ints raise ctypes.ArgumentError at the call and change nothing; bools pass as 0 and 1; a glBegin that raised leaves no glBegin."""
    _setup(gl)
    gl.glBegin(4.0)                                 # ArgumentError: no glBegin
    gl.glVertex2f(1.0, 1.0)
    gl.glEnd()
    gl.glGetError()                                  # INVALID_OPERATION from glEnd
    gl.glColor3ub(1.5, 0, 0)
    gl.glColor3f("1", 0.0, 0.0)
    gl.glColor3f(None, 0.0, 0.0)
    gl.glColor4f(1.0, 0.0, 0.0, [1.0])
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)              # still white
    gl.glTranslatef(None, 0.0, 0.0)
    gl.glRotatef(90.0, "z", 0.0, 1.0)
    gl.glScaled(10 ** 400, 1.0, 1.0)
    gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, "2")
    gl.glLighti(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, 2.0)
    gl.glColorMaterial(gl.GL_FRONT, 1.0)
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, None)
    gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex2f(1.0, 1.0)
    gl.glVertex2f("15", 1.0)
    gl.glVertex2f(None, 1.0)
    gl.glVertex3f(15.0, 1.0, [0.0])
    gl.glVertex2i(15.0, 1)
    gl.glVertex2s(15, None)
    gl.glVertex2d(10 ** 400, 1.0)
    gl.glVertex2f(15.0, 1.0)
    gl.glVertex2i(True, 15)
    gl.glEnd()
    gl.glColor3f(True, False, 1)
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex2f(12.5, 12.5)
    gl.glEnd()
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def arg_pointer_types_and_checks(gl, glu, glut):
    """gl*Pointer: a type with no PyOpenGL array type (0, 0x1234) is a KeyError before GL; with a bad size and a bad type Mesa reports GL_INVALID_ENUM, with a bad stride as well GL_INVALID_VALUE; a bad stride alone is GL_INVALID_VALUE and the pointer is still set; a float64 array given as GL_FLOAT is converted; typed helpers; a size of 2**32 + 2 wraps to 2."""
    _setup(gl)
    tri = np.array([[1.0, 1.0], [15.0, 1.0], [8.0, 15.0]])           # float64
    gl.glVertexPointer(4, 0, 0, tri)
    gl.glVertexPointer(2, 0x1234, 0, tri)
    gl.glColorPointer(3.0, 0x1234, 0, tri)                             # KeyError before ArgumentError
    gl.glNormalPointer(0x1234, 0, tri)
    gl.glGetError()                                                     # 0: GL saw nothing
    gl.glVertexPointer(5, gl.GL_UNSIGNED_BYTE, 0, tri)
    gl.glGetError()                                                     # INVALID_ENUM
    gl.glVertexPointer(5, gl.GL_UNSIGNED_BYTE, -1, tri)
    gl.glGetError()                                                     # INVALID_VALUE
    gl.glColorPointer(2, gl.GL_FLOAT, 0, tri)
    gl.glGetError()                                                     # INVALID_VALUE
    gl.glNormalPointer(gl.GL_UNSIGNED_BYTE, 0, tri)
    gl.glGetError()                                                     # INVALID_ENUM
    gl.glVertexPointer(3, gl.GL_DOUBLE, -1, tri)
    gl.glGetError()                                                     # INVALID_VALUE, yet set:
    gl.glGetIntegerv(gl.GL_VERTEX_ARRAY_SIZE)                          # 3
    gl.glColorPointer(3, gl.GL_FLOAT, 4096, tri)                       # past Mesa's 2048
    gl.glGetError()
    gl.glVertexPointer(2.0, gl.GL_FLOAT, 0, tri)
    gl.glVertexPointer(2, gl.GL_FLOAT, None, tri)
    gl.glVertexPointer(2 ** 32 + 2, gl.GL_FLOAT, 0, tri)               # size 2; the data as float32
    gl.glGetIntegerv(gl.GL_VERTEX_ARRAY_SIZE)
    gl.glColorPointerub([[255, 0, 0], [0, 255, 0], [0, 0, 255]])
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointerd([[10, 10], [15, 10], [15, 15]])
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
    gl.glVertexPointers(np.array([[1, 10, 0], [6, 10, 0], [1, 15, 0]]))
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glGetIntegerv(gl.GL_VERTEX_ARRAY_TYPE)
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def arg_begin_end_errors(gl, glu, glut):
    """glBegin with a bad mode, glBegin twice, glEnd without glBegin, state calls between glBegin and glEnd: the errors Mesa keeps (the first), read by glGetError, and what is still drawn."""
    _setup(gl)
    gl.glBegin(0x1234)                      # INVALID_ENUM, no glBegin
    gl.glVertex2f(1.0, 1.0)
    gl.glEnable(0xFFFF)
    gl.glEnd()                              # INVALID_OPERATION, not kept
    gl.glGetError()                         # INVALID_ENUM
    gl.glGetError()
    gl.glColor3f(0.0, 1.0, 0.0)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glBegin(gl.GL_POINTS)                # INVALID_OPERATION; still GL_TRIANGLES
    gl.glVertex2f(1.0, 1.0)
    gl.glEnable(gl.GL_DEPTH_TEST)           # not allowed inside: nothing changes
    gl.glGetError()                         # 0 inside glBegin/glEnd
    gl.glVertex2f(15.0, 1.0)
    gl.glVertex2f(8.0, 15.0)
    gl.glEnd()
    gl.glGetError()                         # INVALID_OPERATION
    gl.glIsEnabled(gl.GL_DEPTH_TEST)
    gl.glEnd()
    gl.glGetError()                         # INVALID_OPERATION
    gl.glBegin(2 ** 32 + gl.GL_LINES)       # wraps to GL_LINES
    gl.glVertex2f(0.5, 12.5)
    gl.glVertex2f(15.5, 12.5)
    gl.glEnd()
    gl.glGetError()


GL_HALF_FLOAT = 0x140B      # PyOpenGL's GL.GL_HALF_FLOAT (OpenGL 3.0); Mesa takes it in gl*Pointer


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def arg_half_float_pointers(gl, glu, glut):
    """GL_HALF_FLOAT vertex, colour and normal arrays: Mesa accepts them (ARB_half_float_vertex) and reads each value as the half-precision float it holds, colours unnormalised (0.3 is 0.2998, 2.0 clamps to 1); float32 data given as GL_HALF_FLOAT is rounded to half by PyOpenGL; the array types are queried; GL_HALF_FLOAT with a bad size is GL_INVALID_VALUE."""
    _setup(gl)
    gl.glVertexPointer(3, GL_HALF_FLOAT, 0, np.array(
        [[0.3, 0.7, 0.0], [10.7, 1.3, 0.0], [2.2, 9.9, 0.0]], np.float16))
    gl.glColorPointer(4, GL_HALF_FLOAT, 0, np.array(
        [[0.3, 0.1, 2.0, 1.0], [-0.5, 0.6, 0.33, 0.5], [0.9, 0.45, 0.05, 1.0]], np.float16))
    gl.glGetError()
    gl.glGetIntegerv(gl.GL_VERTEX_ARRAY_TYPE)
    gl.glGetIntegerv(gl.GL_COLOR_ARRAY_TYPE)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
    # float32 data rounded to half by PyOpenGL; 4-component positions with w
    gl.glVertexPointer(4, GL_HALF_FLOAT, 0, np.array(
        [[15.3, 15.7, 0.0, 1.0], [5.55, 7.77, 0.0, 1.0], [7.3, 7.1, 0.0, 0.5]], np.float32))
    gl.glColorPointer(3, GL_HALF_FLOAT, 0, np.array(
        [[0.1, 0.2, 0.3], [0.7, 0.8, 0.9], [0.333, 0.667, 0.999]], np.float32))
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    gl.glColorPointer(2, GL_HALF_FLOAT, 0, np.zeros((3, 2), np.float16))
    gl.glGetError()                                                     # INVALID_VALUE
    gl.glVertexPointer(1, GL_HALF_FLOAT, 0, np.zeros((3, 1), np.float16))
    gl.glGetError()                                                     # INVALID_VALUE
    # half-float normals, lit
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.3, 0.5, 1.0, 0.0])
    gl.glNormalPointer(GL_HALF_FLOAT, 0, np.array(
        [[0.1, 0.3, 0.95], [0.7, 0.1, 0.7], [-0.2, 0.9, 0.4]], np.float16))
    gl.glGetIntegerv(gl.GL_NORMAL_ARRAY_TYPE)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl.glVertexPointer(2, GL_HALF_FLOAT, 0, np.array(
        [[1.1, 15.6], [6.6, 10.2], [9.1, 15.2]], np.float16))
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
    gl.glDisableClientState(gl.GL_NORMAL_ARRAY)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glGetError()
