"""PyOpenGL's argument handling, call for call: the same calls on PyOpenGL over Mesa llvmpipe and on
softrender, compared by what each call did (returned, raised which exception type, which GL error).

Conformance traces cannot hold numpy scalars, ctypes objects or a run with PyOpenGL's error
checking on (the reference turns it off), so these classes are compared here. PyOpenGL freezes
OpenGL.ERROR_CHECKING at import, so Mesa runs in two child processes (this file run as a script,
`python tests/test_argument_handling.py 1|0`), one with checking on and one with it off, each case
in a fresh OSMesa context; softrender runs the same cases in this process with
softrender.ERROR_CHECKING set alike.

Calls that would make Mesa read memory PyOpenGL never filled (a NULL or short array for
glLightfv, a colour from glMaterialf, which Mesa reads as four floats from one) are left out:
their results are not defined.
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
W = H = 8


# ---------------------------------------------------------------------------------------------
# the cases: each a function of a recording GL namespace (see _Recorder)

def fixed_size_arrays(gl):
    """Fixed-size *v calls with too few or too many values, other containers and dtypes."""
    gl.glVertex3fv([-0.1, 0.9])
    gl.glVertex3fv([-0.1, 0.9, 1.0, 2.0])
    gl.glVertex3fv((1, 2, 3))
    gl.glVertex3fv(np.array([1, 2, 3], np.int64))
    gl.glVertex3fv(np.array([1, 2], np.float64))
    gl.glVertex3fv(np.zeros((3, 1), np.float32))
    gl.glVertex3fv([[1.0, 2.0, 3.0]])
    gl.glVertex3fv(5)
    gl.glVertex3fv(None)
    gl.glVertex3fv("abc")
    gl.glVertex3fv(b"abcdefghijkl")
    gl.glVertex3fv([1, "a", 2])
    gl.glVertex3fv([1, None, 2])
    gl.glVertex2fv([1.0, 2.0, 3.0])
    gl.glVertex4fv([1.0, 2.0, 3.0])
    gl.glVertex3dv([1.0, 2.0])
    gl.glVertex4dv(np.ones(4, np.float32))
    gl.glVertex3iv([1.5, 2, 3])
    gl.glVertex3iv([1, 2])
    gl.glVertex3sv([70000, 2, 3])
    gl.glVertex2iv(np.array([1.7, 2.2]))
    gl.glColor3fv([1.0, 0.5])
    gl.glColor4fv([1.0, 0.5, 0.25])
    gl.glColor4fv(np.array([0.5, 0.25, 1.0, 1.0], np.float64))
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)
    gl.glColor3ubv([1, 2])
    gl.glColor3ubv([1.5, 2, 3])
    gl.glColor3ubv([300, 256, -1])
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)
    gl.glColor4ubv(np.array([10, 20, 30, 40], np.int32))
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)
    gl.glColor3dv((0.25, 0.5, 0.75, 1.0))
    gl.glNormal3fv([1.0, 2.0])
    gl.glNormal3fv(np.array([0.0, 0.6, 0.8]))
    gl.glGetFloatv(gl.GL_CURRENT_NORMAL)
    gl.glNormal3bv([200, 1, -129])
    gl.glGetFloatv(gl.GL_CURRENT_NORMAL)
    gl.glNormal3sv([40000, 2])
    # a single number: converted first (TypeError, OverflowError), then no byte count for a
    # Python number (AttributeError), one element for a numpy scalar (ValueError)
    for number in (0, 0.5, True, 10 ** 30, 10 ** 400, np.float32(0.25), np.int64(5)):
        gl.glVertex3fv(number)
        gl.glVertex2sv(number)
        gl.glColor4ubv(number)
        gl.glMultMatrixd(number)
    gl.glGetError()


def matrices(gl):
    """glLoadMatrix/glMultMatrix take exactly 16 values."""
    gl.glLoadMatrixf(list(range(17)))
    gl.glLoadMatrixf(list(range(15)))
    gl.glLoadMatrixf(np.eye(3))
    gl.glLoadMatrixd(list(range(17)))
    gl.glMultMatrixf(list(range(15)))
    gl.glMultMatrixd(np.eye(3))
    gl.glLoadMatrixf(None)
    gl.glLoadMatrixf(5)
    gl.glLoadMatrixf(["a"] * 16)
    gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)            # still the identity
    gl.glLoadMatrixf([[2, 0, 0, 0], [0, 3, 0, 0], [0, 0, 4, 0], [1, 2, 3, 1]])
    gl.glMultMatrixd(np.eye(4, dtype=np.int32))
    gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
    gl.glLoadMatrixd(np.arange(16, dtype=np.uint8))
    gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX)
    gl.glTranslatef("a", 0, 0)
    gl.glTranslated(None, 0, 0)
    gl.glRotatef(1, 0, 0)
    gl.glScalef(2, 1, 1, 1)                            # a fourth argument C ignores
    gl.glScaled(1, 1, 1, 1.5)                           # ctypes cannot pass a float it has no type for
    gl.glRotated(np.float32(90), np.int64(0), True, 0)
    gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
    gl.glGetError()


def pointers(gl):
    """gl*Pointer: a type with no array type is a KeyError before GL; two faults in Mesa's order."""
    a3 = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], np.float32)
    gl.glVertexPointer(4, 0, 0, a3)
    gl.glVertexPointer(3, 0x1234, 0, None)
    gl.glVertexPointer(3, None, 0, a3)
    gl.glGetError()
    gl.glVertexPointer(5, gl.GL_FLOAT, 0, a3)
    gl.glGetError()
    gl.glVertexPointer(5, gl.GL_UNSIGNED_BYTE, 0, a3)       # bad size and bad type: ENUM
    gl.glGetError()
    gl.glVertexPointer(5, gl.GL_UNSIGNED_BYTE, -1, a3)      # and a bad stride: VALUE
    gl.glGetError()
    gl.glVertexPointer(3, gl.GL_BYTE, 0, a3)
    gl.glGetError()
    gl.glVertexPointer(3, gl.GL_FLOAT, 2048, a3)
    gl.glVertexPointer(3, gl.GL_UNSIGNED_BYTE, 2049, a3)     # a stride past Mesa's 2048: VALUE
    gl.glGetError()
    gl.glNormalPointer(gl.GL_FLOAT, 10 ** 30, a3)             # wraps to 2**30
    gl.glGetError()
    gl.glVertexPointer(2, gl.GL_DOUBLE, -1, a3)               # VALUE, and still set
    gl.glGetIntegerv(gl.GL_VERTEX_ARRAY_SIZE)
    gl.glGetIntegerv(gl.GL_VERTEX_ARRAY_STRIDE)
    gl.glColorPointer(5, gl.GL_FLOAT, 5000, a3)               # VALUE, and not set
    gl.glGetIntegerv(gl.GL_COLOR_ARRAY_SIZE)
    gl.glGetError()
    gl.glVertexPointer(3.0, gl.GL_FLOAT, 0, a3)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0.0, a3)
    gl.glVertexPointer(3, float(gl.GL_FLOAT), 0, a3)
    gl.glVertexPointer("3", gl.GL_FLOAT, 0, a3)
    gl.glVertexPointer(2 ** 32 + 3, gl.GL_FLOAT, 0, a3)     # size wraps to 3
    gl.glGetError()
    gl.glVertexPointer(3, gl.GL_FLOAT + 2 ** 32, 0, a3)     # no array type for the unwrapped value
    gl.glVertexPointer(3.0, 0x1234, 0, a3)                  # KeyError comes first
    gl.glColorPointer(2, gl.GL_FLOAT, 0, a3)
    gl.glGetError()
    gl.glColorPointer(2, 0x1234, 0, a3)
    gl.glColorPointer(5, gl.GL_UNSIGNED_SHORT, -1, a3)
    gl.glGetError()
    gl.glNormalPointer(gl.GL_UNSIGNED_BYTE, 0, a3)
    gl.glGetError()
    gl.glNormalPointer(gl.GL_UNSIGNED_BYTE, -1, a3)
    gl.glGetError()
    gl.glNormalPointer(0x1234, 0, a3)
    gl.glNormalPointer(gl.GL_FLOAT, None, a3)
    gl.glVertexPointerf([[1, 2], [3, 4]])
    gl.glVertexPointerf([[1, 2, 3, 4, 5]])
    gl.glGetError()
    gl.glVertexPointerf(5)
    gl.glVertexPointerd([[1, 2, 3]])
    gl.glVertexPointeri([[1, 2, 3]])
    gl.glVertexPointers([[1, 2, 3]])
    gl.glVertexPointerb([[1, 2, 3]])
    gl.glColorPointerf([[1, 2]])
    gl.glGetError()
    gl.glColorPointerub([[1, 2, 3]])
    gl.glColorPointerus([[1, 2, 3, 4]])
    gl.glNormalPointerf([[1, 2]])
    gl.glNormalPointerb([[1, 2, 3]])
    gl.glNormalPointers([[1, 2, 3]])
    gl.glNormalPointeri([[1, 2, 3]])
    gl.glGetIntegerv(gl.GL_VERTEX_ARRAY_SIZE)
    gl.glGetIntegerv(gl.GL_VERTEX_ARRAY_TYPE)
    gl.glGetIntegerv(gl.GL_NORMAL_ARRAY_TYPE)
    gl.glGetError()
    for half in (0x140B, 0x140B + 2 ** 32):                 # GL_HALF_FLOAT, as given and wrapped
        gl.glVertexPointer(3, half, 0, a3)
        gl.glColorPointer(4, half, 0, a3)
        gl.glColorPointer(2, half, 0, a3)                    # bad size: INVALID_VALUE
        gl.glNormalPointer(half, 0, a3)
        gl.glGetIntegerv(gl.GL_VERTEX_ARRAY_TYPE)
        gl.glGetIntegerv(gl.GL_COLOR_ARRAY_TYPE)
        gl.glGetIntegerv(gl.GL_NORMAL_ARRAY_TYPE)
        gl.glGetError()


def python_types(gl):
    """Each kind of scalar argument given a float where ctypes wants an int, None, text, bool,
    numpy scalars and huge ints."""
    for bad in (1.5, 3.0, None, "1", [1], np.float64(1.0), np.float32(2.0)):
        gl.glBegin(bad)
        gl.glColor3ub(bad, 0, 0)
        gl.glVertex3s(0, bad, 0)
        gl.glVertex2i(0, bad)
        gl.glNormal3b(0, 0, bad)
        gl.glLighti(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, bad)
        gl.glMateriali(gl.GL_FRONT, gl.GL_SHININESS, bad)
        gl.glColorMaterial(gl.GL_FRONT, bad)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, bad)
    gl.glEnd()          # PyOpenGL paused error checking at glBegin, even a glBegin that raised
    gl.glGetError()
    # (a numpy array of two values passes glNormal3f's cheap check: softrender reports it at the
    # next lit vertex or draw, see tests/test_bad_arguments.py; the other calls refuse it here)
    for bad in (None, "1", b"1", [1.0], 10 ** 400, np.array([1.0, 2.0])):
        gl.glVertex3f(bad, 0, 0)
        gl.glVertex2d(0, bad)
        gl.glVertex4f(0, 0, 0, bad)
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex3d(0, 0, bad)
        gl.glEnd()
        gl.glColor3f(0, bad, 0)
        gl.glColor4d(0, 0, 0, bad)
        if not isinstance(bad, np.ndarray):
            gl.glNormal3f(bad, 0, 1)
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, bad)
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, bad)
        gl.glLightModelf(gl.GL_LIGHT_MODEL_TWO_SIDE, bad)
        gl.glTranslatef(0, 0, bad)
    gl.glVertex3f(1, 2)
    gl.glColor3f(True, np.float32(0.5), np.int64(0))
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)
    gl.glColor3ub(True, np.int64(7), np.uint8(255))
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)
    gl.glNormal3f(10 ** 40, 0, 0)
    gl.glNormal3s(np.int16(3), False, 2 ** 20)
    gl.glGetFloatv(gl.GL_CURRENT_NORMAL)
    gl.glLightf(gl.GL_LIGHT0 + 2 ** 32, gl.GL_SPOT_EXPONENT, np.float32(2.5))
    gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT)
    gl.glColor(1, 2)
    gl.glColor(1, 2, 3, 4, 5)
    gl.glColor([0.5, 0.25, 0.125])
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)
    gl.glColor((1, 0.5, 0.25, 0.125))
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)
    gl.glVertex(1)
    gl.glVertex(1, 2, 3, 4, 5)
    gl.glVertex(None)
    gl.glVertex("ab")
    gl.glVertex([1, 2, 3])
    gl.glNormal([1, 2, 3])
    gl.glGetError()


def integer_wrapping(gl):
    """Integers out of the C type's range wrap as ctypes wraps them; the GL then sees the result."""
    gl.glColor3ub(300, -1, 256 + 128)
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)
    gl.glColor4ub(2 ** 40 + 3, -255, 511, 10 ** 30)
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)
    gl.glNormal3b(200, -129, 2 ** 33 + 5)
    gl.glGetFloatv(gl.GL_CURRENT_NORMAL)
    gl.glNormal3s(40000, -40000, 2 ** 31)
    gl.glGetFloatv(gl.GL_CURRENT_NORMAL)
    gl.glNormal3i(2 ** 31, -2 ** 31 - 1, 2 ** 40)
    gl.glGetFloatv(gl.GL_CURRENT_NORMAL)
    gl.glLighti(gl.GL_LIGHT1, gl.GL_LINEAR_ATTENUATION, 10 ** 30)     # 2**30 after wrapping
    gl.glGetError()
    gl.glGetLightfv(gl.GL_LIGHT1, gl.GL_LINEAR_ATTENUATION)
    gl.glLighti(gl.GL_LIGHT1, gl.GL_LINEAR_ATTENUATION, 2 ** 31 + 5)   # negative: INVALID_VALUE
    gl.glGetError()
    gl.glLighti(gl.GL_LIGHT1, gl.GL_DIFFUSE, 5)
    gl.glGetLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE)
    gl.glLightiv(gl.GL_LIGHT1, gl.GL_SPECULAR, [2 ** 31, 2 ** 32 + 5, -1, 10 ** 30])
    gl.glGetLightfv(gl.GL_LIGHT1, gl.GL_SPECULAR)
    gl.glLightiv(gl.GL_LIGHT1, gl.GL_AMBIENT, np.array([1.5, 2, 3, 4]))
    gl.glGetLightfv(gl.GL_LIGHT1, gl.GL_AMBIENT)
    gl.glLightiv(gl.GL_LIGHT1, gl.GL_AMBIENT, [1.5, 2, 3, 4])
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_AMBIENT, ["a", 1, 2, 3])
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, [1, 2, 3, 4, 5, 6])
    gl.glGetLightfv(gl.GL_LIGHT1, gl.GL_POSITION)
    gl.glLightiv(gl.GL_LIGHT1, gl.GL_CONSTANT_ATTENUATION, 3)
    gl.glGetLightfv(gl.GL_LIGHT1, gl.GL_CONSTANT_ATTENUATION)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 2 ** 32)
    gl.glGetIntegerv(gl.GL_LIGHT_MODEL_TWO_SIDE)
    gl.glLightModeliv(gl.GL_LIGHT_MODEL_AMBIENT, [2 ** 31 - 1, 0, 2 ** 32, -2 ** 31])
    gl.glGetFloatv(gl.GL_LIGHT_MODEL_AMBIENT)
    gl.glMateriali(gl.GL_FRONT, gl.GL_SHININESS, 10 ** 30)
    gl.glGetError()
    gl.glMateriali(gl.GL_FRONT, gl.GL_SHININESS, 2 ** 32 + 7)
    gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_SHININESS)
    gl.glMateriali(gl.GL_BACK, gl.GL_DIFFUSE, 3)                     # the int as a float: 3.0
    gl.note(lambda g: g.glGetMaterialfv(g.GL_BACK, g.GL_DIFFUSE)[0])
    gl.glMaterialiv(gl.GL_FRONT, gl.GL_EMISSION, [2 ** 31 - 1, 0, 2 ** 32, -2 ** 31])
    gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_EMISSION)
    gl.glColorMaterial(gl.GL_BACK + 2 ** 32, gl.GL_DIFFUSE)
    gl.glGetIntegerv(gl.GL_COLOR_MATERIAL_FACE)
    gl.glBegin(gl.GL_POINTS + 2 ** 32)
    gl.glVertex3s(2147483647, 2 ** 16 + 1, -32769)
    gl.glVertex4i(2 ** 32 + 1, 2 ** 31, 0, 1)
    gl.glEnd()
    gl.glGetError()


def begin_end_timing(gl):
    """PyOpenGL raises errors made between glBegin and glEnd at glEnd (with checking on)."""
    gl.glBegin(0x1234)
    gl.glVertex3f(0, 0, 0)
    gl.glEnable(0xFFFF)
    gl.glEnd()
    gl.glGetError()
    gl.glEnd()
    gl.glGetError()
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glEnd()
    gl.glGetError()
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glGetError()
    gl.glGetError()
    gl.glEnd()
    gl.glGetError()
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex3f("a", 0, 0)
    gl.glVertex3fv([1, 2])
    gl.glEnd()
    gl.glBegin(0x1234)
    gl.glEnd()
    gl.glEnd()
    gl.glGetError()
    gl.glEnable(0xFFFF)
    gl.glGetError()
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glEnd()
    gl.glBegin(gl.GL_POINTS)
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 500)
    gl.glEnd()
    gl.glGetError()
    gl.glBegin(gl.GL_POINTS)
    gl.glVertexPointer(3, 0x1234, 0, None)
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 100)
    gl.glLightiv(gl.GL_LIGHT0, gl.GL_DIFFUSE, [0.5, 1, 2, 3])   # converted before GL: TypeError
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, [None, 1, 2, 3])
    gl.glMaterialiv(gl.GL_FRONT, gl.GL_AMBIENT, [1.5, 1, 2, 3])
    gl.glEnd()
    gl.glGetError()
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 100)
    gl.glGetError()
    gl.glVertexPointer(3, gl.GL_FLOAT, -1, None)
    gl.glGetError()
    gl.glBegin(gl.GL_LINES)
    gl.glEnd()
    gl.glGetError()


def state_calls(gl):
    """The rasterization and fragment setters, glRect and the attribute stacks: scalar arguments
    as ctypes converts them, arrays as PyOpenGL converts them, GL errors raised at the call or at
    glEnd, and glGetPolygonStipple's own failure in PyOpenGL."""
    gl.glCullFace(1.5)
    gl.glCullFace(None)
    gl.glCullFace(0)
    gl.glGetError()
    gl.glPolygonOffset("a", 1)
    gl.glPolygonOffset(np.float32(1.5), True)
    gl.glGetFloatv(gl.GL_POLYGON_OFFSET_UNITS)
    gl.glColorMask(256, 1, 2, 1)
    gl.glGetIntegerv(gl.GL_COLOR_WRITEMASK)
    gl.glColorMask(1.0, 1, 1, 1)
    gl.glColorMask(1, 1, 1, 1)
    gl.glStencilFunc(gl.GL_LESS, 2 ** 40 + 3, -1)
    gl.glGetIntegerv(gl.GL_STENCIL_REF)
    gl.glGetDoublev(gl.GL_STENCIL_VALUE_MASK)
    gl.glLineStipple(1, 0x12345)
    gl.glGetIntegerv(gl.GL_LINE_STIPPLE_PATTERN)
    gl.glLineStipple(1.0, 5)
    gl.glFogfv(gl.GL_FOG_COLOR, [None, 1, 2, 3])
    gl.glFogiv(gl.GL_FOG_COLOR, [1.5, 0, 0, 0])
    gl.glFogfv(gl.GL_FOG_START, 2)
    gl.glFogf(gl.GL_FOG_END, "a")
    gl.glFogfv(gl.GL_FOG_COLOR, np.array([0.5, 0.25, 0.0, 1.0], np.float64))
    gl.glGetFloatv(gl.GL_FOG_COLOR)
    gl.glGetFloatv(gl.GL_FOG_START)
    gl.glPolygonStipple([0.5] * 128)
    gl.glPolygonStipple(np.zeros(128, np.float32))
    gl.glPolygonStipple(list(range(128)))
    gl.glGetPolygonStipple()
    gl.glRectf("a", 0, 1, 1)
    gl.glRecti(1.5, 0, 1, 1)
    gl.glRectsv([1, 2, 3], [1, 2])
    gl.glRectfv(5, [1, 2])
    gl.glRectiv(np.array([1, 2], np.int64), (3, 4))
    gl.glHint(gl.GL_FOG_HINT, 1.5)
    gl.glScissor(0, 0, 2 ** 31, 1)
    gl.glGetError()
    gl.glPixelStoref(gl.GL_UNPACK_ALIGNMENT, "2")
    gl.glClearIndex(None)
    gl.glIndexMask(-1)
    gl.glGetIntegerv(gl.GL_INDEX_WRITEMASK)
    gl.glPushAttrib(1.0)
    gl.glPushAttrib(-1)
    gl.glPushClientAttrib(2 ** 32 + 1)
    gl.glGetIntegerv(gl.GL_ATTRIB_STACK_DEPTH)
    gl.glGetIntegerv(gl.GL_CLIENT_ATTRIB_STACK_DEPTH)
    gl.glPopAttrib()
    gl.glPopClientAttrib()
    gl.glPopClientAttrib()
    gl.glGetError()
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glCullFace(0x1234)
    gl.glRectf(0, 0, 1, 1)
    gl.glPushAttrib(gl.GL_CURRENT_BIT)
    gl.glEnd()
    gl.glGetError()
    gl.glGetIntegerv(gl.GL_ATTRIB_STACK_DEPTH)


CASES = {f.__name__: f for f in (fixed_size_arrays, matrices, pointers, python_types,
                                  integer_wrapping, begin_end_timing, state_calls)}


# ---------------------------------------------------------------------------------------------
# recording what each call did

def _jsonable(value):
    from conformance.trace import to_jsonable
    return to_jsonable(value)


class _Recorder:
    """Stands for a GL module: each gl* call runs and its outcome is appended to `outcomes`:
    ["glX", "ok"], ["glGetX", value], ["glX", "GLError 1280"] or ["glX", "raised ValueError"].
    A subclass may describe results otherwise (`describe`)."""

    @staticmethod
    def describe(name, result):
        return _jsonable(result) if name.startswith("glGet") else "ok"

    def __init__(self, gl):
        self._gl = gl
        self.outcomes = []

    def __getattr__(self, name):
        target = getattr(self._gl, name)
        if not name.startswith("gl"):
            return target

        def call(*args):
            try:
                result = target(*args)
            except Exception as exc:
                err = getattr(exc, "err", None)
                self.outcomes.append([name, f"GLError {int(err)}" if type(exc).__name__ == "GLError"
                                      else f"raised {type(exc).__name__}"])
                return None
            self.outcomes.append([name, self.describe(name, result)])
            return result
        return call

    def note(self, query):
        """Record a value derived from a query (for results only partly defined)."""
        self.outcomes.append(["note", _jsonable(query(self._gl))])


# ---------------------------------------------------------------------------------------------
# child side: PyOpenGL over OSMesa llvmpipe

def mesa_outcomes(checking: bool, cases=None, recorder=_Recorder) -> dict:
    os.environ["PYOPENGL_PLATFORM"] = "osmesa"
    os.environ["GALLIUM_DRIVER"] = "llvmpipe"
    os.environ["LIBGL_ALWAYS_SOFTWARE"] = "1"
    import OpenGL
    OpenGL.ERROR_CHECKING = checking
    from OpenGL import GL, osmesa
    found, kept = {}, []
    for name, case in (cases or CASES).items():
        context = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 0, None)
        buffer = np.zeros((H, W, 4), dtype=np.uint8)
        if not context or not osmesa.OSMesaMakeCurrent(context, buffer, GL.GL_UNSIGNED_BYTE, W, H):
            raise RuntimeError("cannot make an OSMesa llvmpipe context")
        recording = recorder(GL)
        case(recording)
        found[name] = recording.outcomes
        # kept, not destroyed: OSMesaDestroyContext of a current context crashes in Mesa 22.3
        # after some of these cases; the process ends right after
        kept.append((context, buffer))
    return found


# ---------------------------------------------------------------------------------------------
# parent side

def softrender_outcomes(case, checking: bool, recorder=_Recorder) -> list:
    import softrender
    from softrender import GL
    softrender.ERROR_CHECKING = checking
    try:
        softrender.Context(W, H).make_current()
        recording = recorder(GL)
        case(recording)
        return recording.outcomes
    finally:
        softrender.ERROR_CHECKING = True


def mesa_children(script) -> dict:
    """Each checking mode's Mesa outcomes, from `script` run as a child process (which prints
    mesa_outcomes' JSON for the mode given as its argument)."""
    env = dict(os.environ)
    env["PYTHONPATH"] = str(ROOT) + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
    children = {checking: subprocess.Popen([sys.executable, str(script), str(int(checking))],
                                           stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                           env=env, cwd=str(ROOT))
                for checking in (True, False)}
    found = {}
    for checking, child in children.items():
        out, err = child.communicate(timeout=300)
        assert child.returncode == 0, f"Mesa child failed: {err.decode()[-2000:]}"
        found[checking] = json.loads(out.decode().strip().splitlines()[-1])
    return found


def assert_same_outcomes(expected, got):
    """Mesa's outcomes and softrender's, call by call: as many, and each the same."""
    differences = [f"call {i}: {e[0]}: Mesa {e[1]!r}, softrender {g[1]!r}"
                   for i, (e, g) in enumerate(zip(expected, got)) if e != g]
    assert not differences, "\n".join(differences)
    assert len(got) == len(expected), f"softrender gave {len(got)} outcomes, Mesa {len(expected)}"


@pytest.fixture(scope="module")
def mesa():
    return mesa_children(__file__)


@pytest.mark.parametrize("checking", (True, False), ids=("checking-on", "checking-off"))
@pytest.mark.parametrize("name", list(CASES))
def test_same_outcome_call_by_call(mesa, name, checking):
    expected = mesa[checking][name]
    got = softrender_outcomes(CASES[name], checking)
    assert_same_outcomes(expected, got)


def test_the_comparison_can_fail():
    """The recorder tells a ValueError from success and from a GLError."""
    import softrender
    from softrender import GL
    softrender.Context(W, H).make_current()
    recorder = _Recorder(GL)
    recorder.glVertex3fv([1.0])
    recorder.glVertex3fv([1.0, 2.0, 3.0])
    recorder.glBegin(0x1234)
    recorder.glEnd()
    assert recorder.outcomes == [["glVertex3fv", "raised ValueError"], ["glVertex3fv", "ok"],
                                 ["glBegin", "ok"], ["glEnd", "GLError 1280"]]


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT))
    sys.stdout.write(json.dumps(mesa_outcomes(sys.argv[1] == "1")) + "\n")
