"""Display lists against real Mesa (PyOpenGL over OSMesa llvmpipe) in the same run: names,
compilation and its errors, glCallList/glCallLists with every id type and data form, glListBase,
nesting to Mesa's limit, GL_COMPILE_AND_EXECUTE, the calls that run at once inside a list, lists
redefined and deleted, vertex arrays dereferenced at compile time; with PyOpenGL's error checking
on and off (Mesa runs in two child processes, this file run as a script, as in
test_argument_handling.py). Then the fast replay: a list's glBegin/glEnd blocks reach the batch
without the per-vertex Python path.
"""
from __future__ import annotations

import json
import sys

import numpy as np
import pytest

from tests.test_argument_handling import (ROOT, W, H, _Recorder, assert_same_outcomes, mesa_children,
                                          mesa_outcomes, softrender_outcomes)


class _ListRecorder(_Recorder):
    """Also records what glGenLists and glIsList return (the recorder hands every result back to
    the case)."""

    @staticmethod
    def describe(name, result):
        if name.startswith(("glGet", "glGen", "glIs")):
            return _Recorder.describe("glGet", result)
        return "ok"


def _translation(gl):
    """The modelview matrix's x translation, which the lists below add to."""
    return float(np.asarray(gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)).reshape(4, 4)[3, 0])


def _pixel(gl, x, y):
    data = gl.glReadPixels(x, y, 1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    return list(np.frombuffer(data, dtype=np.uint8))


def names(gl):
    """glGenLists reserves names (glIsList is true before any glNewList), glDeleteLists, the
    next name after a delete, range 0 and negative ranges."""
    base = gl.glGenLists(3)
    gl.glIsList(base), gl.glIsList(base + 2), gl.glIsList(base + 3), gl.glIsList(0)
    gl.glGenLists(0)
    gl.glGenLists(-1)
    gl.glGetError()
    gl.glDeleteLists(base + 1, 1)
    gl.glIsList(base + 1), gl.glIsList(base + 2)
    gl.glGenLists(1)
    gl.glDeleteLists(base, -1)
    gl.glGetError()
    gl.glDeleteLists(base, 0)
    gl.glIsList(base)
    gl.glNewList(50, gl.GL_COMPILE)
    gl.glEndList()
    gl.glIsList(50)
    gl.glGenLists(2)
    gl.glDeleteLists(0, 1000)
    gl.glIsList(50)
    gl.glGenLists(1)


def compile_errors(gl):
    """glNewList with name 0, a bad mode, inside a list; glEndList without one; the list state
    queried inside and after; errors of compiled calls come when the list runs."""
    gl.glNewList(0, gl.GL_COMPILE)
    gl.glGetError()
    gl.glNewList(7, 0x1234)
    gl.glGetError()
    gl.glEndList()
    gl.glGetError()
    gl.glGetIntegerv(gl.GL_LIST_INDEX), gl.glGetIntegerv(gl.GL_LIST_MODE)
    gl.glGetIntegerv(gl.GL_MAX_LIST_NESTING), gl.glGetIntegerv(gl.GL_LIST_BASE)
    gl.glNewList(7, gl.GL_COMPILE)
    gl.glGetIntegerv(gl.GL_LIST_INDEX), gl.glGetIntegerv(gl.GL_LIST_MODE)
    gl.glNewList(8, gl.GL_COMPILE)
    gl.glGetError()
    gl.glEnable(0x1234)                 # compiled: no error now
    gl.glMatrixMode(0x1234)
    gl.glGetError()
    gl.glEndList()
    gl.glGetError()
    gl.glIsList(7), gl.glIsList(8)
    gl.glCallList(7)
    gl.glGetError()
    gl.glGetError()
    gl.glCallList(12345)                # no list: nothing, no error
    gl.glCallList(0)
    gl.glGetError()
    gl.glNewList(9, gl.GL_COMPILE_AND_EXECUTE)
    gl.glGetIntegerv(gl.GL_LIST_MODE)
    gl.glEnable(0x1234)                 # executed as well: the error now
    gl.glGetError()
    gl.glEndList()
    gl.glGetIntegerv(gl.GL_LIST_INDEX), gl.glGetIntegerv(gl.GL_LIST_MODE)


def begin_end(gl):
    """The list calls between glBegin and glEnd: glCallList is allowed there, the others are
    GL_INVALID_OPERATION; glBegin/glEnd errors inside a list come when it runs."""
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glVertex2f(0.0, 0.0)
    gl.glVertex2f(0.9, 0.0)
    gl.glVertex2f(0.0, 0.9)
    gl.glEndList()
    gl.glNewList(2, gl.GL_COMPILE)
    gl.glEnd()                          # no glBegin: an error when list 2 runs
    gl.glBegin(0x1234)
    gl.glEndList()
    gl.glGetError()
    gl.glColor3f(0.0, 1.0, 0.0)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glCallList(1)
    gl.glEnd()
    gl.glGetError()
    gl.note(lambda g: _pixel(g, 2, 2))
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glGenLists(1)
    gl.glEnd()
    gl.glGetError()
    gl.glBegin(gl.GL_POINTS)
    gl.glNewList(3, gl.GL_COMPILE)
    gl.glEnd()
    gl.glGetError()
    gl.glIsList(3)
    gl.glBegin(gl.GL_POINTS)
    gl.glListBase(5)
    gl.glEnd()
    gl.glGetError()
    gl.glGetIntegerv(gl.GL_LIST_BASE)
    gl.glCallList(2)
    gl.glGetError()
    gl.glGetError()
    gl.glNewList(4, gl.GL_COMPILE_AND_EXECUTE)
    gl.glBegin(gl.GL_POINTS)
    gl.glEndList()                      # inside glBegin/glEnd while executing
    gl.glGetError()
    gl.glEnd()
    gl.glGetError()
    gl.glGetIntegerv(gl.GL_LIST_INDEX)


def _translate_lists(gl, first, count):
    """Lists first..first+count-1: list k moves x by k - first + 1, then scales x by 10, so the
    final translation spells the order the lists ran in (decimal digits)."""
    for k in range(count):
        gl.glNewList(first + k, gl.GL_COMPILE)
        gl.glTranslatef(float(k + 1), 0.0, 0.0)
        gl.glScalef(10.0, 1.0, 1.0)
        gl.glEndList()


def call_lists_types(gl):
    """glCallLists with each id type, glListBase offsets (negative BYTE ids from a base), every
    data form PyOpenGL takes, the type and count errors."""
    _translate_lists(gl, 1, 9)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    forms = [
        (3, gl.GL_UNSIGNED_BYTE, b"\x01\x02\x03"),
        (3, gl.GL_BYTE, np.array([1, 3, 2], np.int8)),
        (2, gl.GL_SHORT, np.array([4, 1], np.int16)),
        (2, gl.GL_UNSIGNED_SHORT, [5, 6]),
        (3, gl.GL_INT, np.array([7, 8, 9], np.int32)),
        (2, gl.GL_UNSIGNED_INT, np.array([2, 2], np.uint32)),
        (3, gl.GL_FLOAT, np.array([1.7, 2.2, 3.9], np.float32)),
        (2, 0x1407, b"\x00\x03\x00\x01"),               # GL_2_BYTES: big-endian pairs
        (1, 0x1408, b"\x00\x00\x05"),                   # GL_3_BYTES
        (2, 0x1409, b"\x00\x00\x00\x04\x00\x00\x00\x02"),  # GL_4_BYTES
        (2, gl.GL_UNSIGNED_BYTE, b"\x01\x02\x03"),      # fewer than given
        (0, gl.GL_UNSIGNED_BYTE, b"\x01"),
        (2, gl.GL_DOUBLE, np.array([1.0, 2.0])),
        (-1, gl.GL_UNSIGNED_BYTE, b"\x01"),
        (-1, 0x1234, b"\x01"),
    ]
    for n, type_, data in forms:
        gl.glLoadIdentity()
        gl.glCallLists(n, type_, data)
        gl.glGetError()
        gl.note(_translation)
    for data in (b"\x03\x01", [2, 1, 3], np.array([4, 4], np.uint32), (1,)):
        gl.glLoadIdentity()
        gl.glCallLists(data)
        gl.note(_translation)
    gl.glListBase(5)
    gl.glGetIntegerv(gl.GL_LIST_BASE)
    gl.glLoadIdentity()
    gl.glCallLists(3, gl.GL_BYTE, np.array([-4, -2, 1], np.int8))   # lists 1, 3, 6
    gl.note(_translation)
    gl.glListBase(0xFFFFFFFF)                                      # -1: ids wrap
    gl.glLoadIdentity()
    gl.glCallLists(2, gl.GL_UNSIGNED_BYTE, b"\x02\x05")
    gl.note(_translation)
    gl.glListBase(0)
    gl.glGetError()


def nesting(gl):
    """A chain of 70 lists each calling the next: Mesa runs 64 levels and skips deeper calls
    silently; a list calling itself; glCallList and glListBase compiled into a list."""
    for name in range(1, 71):
        gl.glNewList(name, gl.GL_COMPILE)
        gl.glTranslatef(1.0, 0.0, 0.0)
        gl.glCallList(name + 1)
        gl.glEndList()
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glCallList(1)
    gl.note(_translation)
    gl.glLoadIdentity()
    gl.glCallList(60)
    gl.note(_translation)
    gl.glNewList(100, gl.GL_COMPILE)
    gl.glTranslatef(2.0, 0.0, 0.0)
    gl.glCallList(100)
    gl.glEndList()
    gl.glLoadIdentity()
    gl.glCallList(100)
    gl.note(_translation)
    gl.glGetError()
    _translate_lists(gl, 201, 3)
    gl.glNewList(300, gl.GL_COMPILE)
    gl.glListBase(200)
    gl.glCallLists(3, gl.GL_UNSIGNED_BYTE, b"\x03\x01\x02")
    gl.glEndList()
    gl.glGetIntegerv(gl.GL_LIST_BASE)
    gl.glLoadIdentity()
    gl.glCallList(300)
    gl.note(_translation)
    gl.glGetIntegerv(gl.GL_LIST_BASE)


def execution(gl):
    """GL_COMPILE leaves the state alone, GL_COMPILE_AND_EXECUTE changes it as it compiles; the
    calls that run at once inside a list (queries, glGenLists, client state, pixel storage);
    a list redefined (the old one runs until glEndList), deleted, or called inside its own
    redefinition."""
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glColor3f(0.1, 0.2, 0.3)
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glColor3f(1.0, 0.0, 0.0)
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)
    gl.glTranslatef(1.0, 0.0, 0.0)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glIsEnabled(gl.GL_LIGHTING)
    gl.glGenLists(1)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 2)
    gl.glGetError()
    gl.glEndList()
    gl.note(_translation)
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)
    gl.glIsEnabled(gl.GL_LIGHTING), gl.glIsEnabled(gl.GL_VERTEX_ARRAY)
    gl.glGetIntegerv(gl.GL_UNPACK_ALIGNMENT)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glCallList(1)
    gl.note(_translation)
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)
    gl.glIsEnabled(gl.GL_LIGHTING), gl.glIsEnabled(gl.GL_VERTEX_ARRAY)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glLoadIdentity()
    gl.glNewList(2, gl.GL_COMPILE_AND_EXECUTE)
    gl.glTranslatef(3.0, 0.0, 0.0)
    gl.glColor3f(0.0, 0.0, 1.0)
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)
    gl.glEndList()
    gl.note(_translation)
    gl.glNewList(2, gl.GL_COMPILE_AND_EXECUTE)     # redefined; calls the old list 2 on its way
    gl.glTranslatef(5.0, 0.0, 0.0)
    gl.glCallList(2)
    gl.glEndList()
    gl.note(_translation)
    gl.glLoadIdentity()
    gl.glCallList(2)
    gl.note(_translation)
    gl.glDeleteLists(2, 1)
    gl.glLoadIdentity()
    gl.glCallList(2)
    gl.note(_translation)
    gl.glGetError()
    # the per-vertex attributes that end in the context: compiled, not run, then run by the list
    gl.glNewList(3, gl.GL_COMPILE)
    gl.glTexCoord2f(0.25, 0.5)
    gl.glMultiTexCoord3f(gl.GL_TEXTURE1, 1.0, 2.0, 3.0)
    gl.glSecondaryColor3f(0.5, 0.25, 1.0)
    gl.glEdgeFlag(gl.GL_FALSE)
    gl.glFogCoordf(7.0)
    gl.glEndList()
    queries = (gl.GL_CURRENT_TEXTURE_COORDS, gl.GL_CURRENT_SECONDARY_COLOR, gl.GL_EDGE_FLAG,
               gl.GL_CURRENT_FOG_COORD)
    for pname in queries:
        gl.glGetFloatv(pname)
    gl.glCallList(3)
    for pname in queries:
        gl.glGetFloatv(pname)
    gl.glActiveTexture(gl.GL_TEXTURE1)
    gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS)
    gl.glActiveTexture(gl.GL_TEXTURE0)
    gl.glGetError()


def arrays(gl):
    """glDrawArrays, glDrawElements and glArrayElement in a list draw the arrays as they were at
    compile time: changing the array or the pointer afterwards changes nothing."""
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glClearColor(0.0, 0.0, 0.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    left = np.array([[-1.0, -1.0], [0.0, -1.0], [-1.0, 1.0]], np.float32)
    colours = np.array([[1.0, 0.0, 0.0]] * 3, np.float32)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, left)
    gl.glColorPointer(3, gl.GL_FLOAT, 0, colours)
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
    gl.glDrawElements(gl.GL_TRIANGLES, 3, gl.GL_UNSIGNED_INT, np.array([2, 1, 0], np.uint32))
    gl.glBegin(gl.GL_POINTS)
    gl.glArrayElement(1)
    gl.glEnd()
    gl.glEndList()
    left[:, 0] += 1.0                 # the array now lies on the right half, and is green
    colours[:] = (0.0, 1.0, 0.0)
    gl.glCallList(1)
    gl.note(lambda g: _pixel(g, 1, 4))
    gl.note(lambda g: _pixel(g, 5, 4))
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, np.zeros((3, 2), np.float32))
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glCallList(1)
    gl.note(lambda g: _pixel(g, 1, 4))
    gl.glIsEnabled(gl.GL_COLOR_ARRAY)
    gl.glGetError()


CASES = {f.__name__: f for f in (names, compile_errors, begin_end, call_lists_types, nesting,
                                  execution, arrays)}


@pytest.fixture(scope="module")
def mesa():
    return mesa_children(__file__)


@pytest.mark.parametrize("checking", (True, False), ids=("checking-on", "checking-off"))
@pytest.mark.parametrize("name", list(CASES))
def test_same_outcome_as_mesa(mesa, name, checking):
    expected = mesa[checking][name]
    got = softrender_outcomes(CASES[name], checking, _ListRecorder)
    assert_same_outcomes(expected, got)


# ---------------------------------------------------------------------------------------------
# the fast replay

def _sphere_list(GL, stacks=8, slices=8):
    import math
    GL.glNewList(1, GL.GL_COMPILE)
    for i in range(stacks):
        GL.glBegin(GL.GL_QUAD_STRIP)
        for j in range(slices + 1):
            for k in (i, i + 1):
                a, b = math.pi * k / stacks, 2 * math.pi * j / slices
                x, y, z = math.sin(a) * math.cos(b), math.sin(a) * math.sin(b), math.cos(a)
                GL.glNormal3f(x, y, z)
                GL.glVertex3f(0.8 * x, 0.8 * y, 0.8 * z)
        GL.glEnd()
    GL.glEndList()


def test_replay_does_not_take_the_vertex_path(monkeypatch):
    """Calling a list of glBegin/glEnd blocks appends each block's vertices in one step: the
    per-vertex sink and the list's vertex op are never called; the picture is the one the same
    calls draw in immediate mode."""
    import softrender
    from softrender import GL, display_lists
    softrender.Context(W, H).make_current()
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    _sphere_list(GL)
    ops = display_lists.store(softrender.current_context()).lists[1].ops
    assert not any(func is display_lists._emit_vertex for func, _ in ops)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    immediate_frame = None
    calls = []
    original = softrender.context.Context._make_sink

    def counting_make_sink(self):
        sink = original(self)

        def counted(*args):
            calls.append(args)
            return sink(*args)
        return counted
    monkeypatch.setattr(softrender.context.Context, "_make_sink", counting_make_sink)
    GL.glCallList(1)
    listed = GL.glReadPixels(0, 0, W, H, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
    assert calls == []
    # the same calls in immediate mode go through the sink and draw the same pixels
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glDeleteLists(1, 1)
    import math
    for i in range(8):
        GL.glBegin(GL.GL_QUAD_STRIP)
        for j in range(9):
            for k in (i, i + 1):
                a, b = math.pi * k / 8, 2 * math.pi * j / 8
                x, y, z = math.sin(a) * math.cos(b), math.sin(a) * math.sin(b), math.cos(a)
                GL.glNormal3f(x, y, z)
                GL.glVertex3f(0.8 * x, 0.8 * y, 0.8 * z)
        GL.glEnd()
    immediate_frame = GL.glReadPixels(0, 0, W, H, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
    assert len(calls) == 8 * 9 * 2
    assert listed == immediate_frame
    assert len(set(np.frombuffer(listed, np.uint8).tolist())) > 2      # something was lit


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT))
    sys.stdout.write(json.dumps(mesa_outcomes(sys.argv[1] == "1", CASES, _ListRecorder)) + "\n")
