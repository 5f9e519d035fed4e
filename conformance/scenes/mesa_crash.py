"""Scenes that crash Mesa 22.3 itself: they check that the matrix survives a reference crash.

Mesa's glArrayElement reads every enabled client array without checking that a pointer was ever
set: with GL_COLOR_ARRAY (or GL_INDEX_ARRAY) enabled and no glColorPointer, it dereferences NULL
and the llvmpipe process dies of SIGSEGV. The matrix reports such a scene as "mesa-crash": nothing
can be compared, so it does not fail the matrix, but softrender must still run it without any
exception (conformance/runner.py, README "The conformance matrix"). The fuzzer found a second
crash: a glCallList (of any list) while a list compiles in GL_COMPILE_AND_EXECUTE, after a
primitive whose vertex format grew.
"""
from __future__ import annotations

from . import scene
from .common import setup_window

FEATURE = "mesa_crash"
SIZE = 16


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def mesa_crash_color_array_without_pointer(gl, glu, glut):
    """A triangle drawn, then GL_COLOR_ARRAY enabled with no colour pointer and glArrayElement(0) inside glBegin/glEnd: Mesa segfaults; softrender must raise nothing."""
    setup_window(gl, SIZE, SIZE, (0.0, 0.0, 0.2, 1.0))
    gl.glColor3f(1.0, 0.5, 0.0)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex2f(2.0, 2.0)
    gl.glVertex2f(14.0, 3.0)
    gl.glVertex2f(7.0, 13.0)
    gl.glEnd()
    gl.glGetError()
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glBegin(gl.GL_POINTS)
    gl.glArrayElement(0)
    gl.glEnd()
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def mesa_crash_list_called_while_it_compiles(gl, glu, glut):
    """Found by the fuzzer (seed 1, sequences 11 and 102, shrunk): in GL_COMPILE_AND_EXECUTE, a line whose vertex format grows (glNormal3b after its first vertex), then a glCallList (here of the list being compiled, not yet defined: GL calls nothing): Mesa segfaults; softrender must raise nothing."""
    setup_window(gl, SIZE, SIZE, (0.0, 0.0, 0.2, 1.0))
    gl.glNewList(2, gl.GL_COMPILE_AND_EXECUTE)
    gl.glBegin(gl.GL_LINES)
    gl.glVertex3dv([0.693, -0.499, -0.781])
    gl.glNormal3b(0, 0, 3)
    gl.glEnd()
    gl.glCallList(2)
    gl.glEndList()
    gl.glGetError()
