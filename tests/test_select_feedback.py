"""Selection and feedback through softrender's GL against PyOpenGL on Mesa (llvmpipe) in the same
run, call by call, with error checking on and off: what glSelectBuffer, glFeedbackBuffer and
glRenderMode return (PyOpenGL's shapes and types: records with near/far/names, feedback tuples of
tokens and vertices), the raw buffers GL wrote, the errors and state queries. Then the name stack
kept for picking in every render mode, and the comparison of hit records between engines.
"""
from __future__ import annotations

import json
import os
import sys

import numpy as np
import pytest

from tests.test_argument_handling import (ROOT, _jsonable, _Recorder, assert_same_outcomes, mesa_children,
                                          softrender_outcomes)


def _describe_value(value):
    """A result with the types PyOpenGL gives it, so that shapes compare as well as values."""
    if isinstance(value, np.ndarray):
        return {"ndarray": str(value.dtype), "shape": list(value.shape), "data": _jsonable(value)}
    if isinstance(value, list):
        return [_describe_value(v) for v in value]
    if isinstance(value, tuple):
        return {"tuple": [_describe_value(v) for v in value]}
    if all(hasattr(value, a) for a in ("near", "far", "names")):
        near, far, names = value             # a record unpacks as a 3-tuple
        assert (value[0], value[1], value[2]) == (near, far, names)
        return {"record": [_describe_value(near), _describe_value(far), _describe_value(names)]}
    if all(hasattr(value, a) for a in ("vertex", "color", "texture")):
        return {"vertex": [_describe_value(v) for v in (value.vertex, value.color, value.texture)]}
    if isinstance(value, np.generic):
        return {type(value).__name__: value.item()}
    return {type(value).__name__ if not isinstance(value, int) else "int": _jsonable(value)}


class _SelectRecorder(_Recorder):
    @staticmethod
    def describe(name, result):
        if name.startswith(("glGet", "glRenderMode", "glSelectBuffer", "glFeedbackBuffer")):
            return _describe_value(result)
        return "ok"


def _triangle(gl, z=0.0, dx=0.0):
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1.0, 0.5, 0.25)
    gl.glVertex3f(-0.5 + dx, -0.5, z)
    gl.glColor3f(0.0, 1.0, 0.0)
    gl.glVertex3f(0.5 + dx, -0.5, z + 0.5)
    gl.glVertex3f(dx, 0.5, z - 0.25)
    gl.glEnd()


def select_records(gl):
    """Hit records with hierarchical names, a hit at depth 1 (Mesa's 32-bit value wraps to 0),
    no hit after a miss, the raw buffer."""
    buffer = gl.glSelectBuffer(64)
    gl.glGetIntegerv(gl.GL_SELECTION_BUFFER_SIZE)
    gl.glRenderMode(gl.GL_SELECT)
    gl.glInitNames()
    gl.glPushName(7)
    _triangle(gl)
    gl.glPushName(4000000000)
    _triangle(gl, z=0.75)
    gl.glGetIntegerv(gl.GL_NAME_STACK_DEPTH)
    gl.glLoadName(9)
    _triangle(gl, dx=5.0)                     # outside: no hit
    gl.glPopName()
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex3f(0.0, 0.0, 1.0)              # on the far plane: depth 1.0
    gl.glEnd()
    gl.glRenderMode(gl.GL_RENDER)
    gl.note(lambda g: buffer[:24].tolist())
    gl.glGetIntegerv(gl.GL_NAME_STACK_DEPTH)
    gl.glRenderMode(gl.GL_RENDER)
    gl.glRenderMode(gl.GL_SELECT)
    gl.glRenderMode(gl.GL_RENDER)              # no hits: an empty list


def feedback_types(gl):
    """Each feedback type's records (PyOpenGL's tuples and vertex slices), glPassThrough, a
    point and a line clipped, the raw buffer, the type query."""
    for type_ in (gl.GL_2D, gl.GL_3D, gl.GL_3D_COLOR, gl.GL_3D_COLOR_TEXTURE, gl.GL_4D_COLOR_TEXTURE):
        buffer = gl.glFeedbackBuffer(96, type_)
        gl.glRenderMode(gl.GL_FEEDBACK)
        gl.glGetIntegerv(gl.GL_FEEDBACK_BUFFER_TYPE)
        gl.glPassThrough(2.5)
        gl.glTexCoord2f(0.25, 0.75)
        _triangle(gl)
        gl.glBegin(gl.GL_LINES)
        gl.glVertex2f(-2.0, 0.1)
        gl.glVertex2f(0.3, 0.2)
        gl.glEnd()
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex2f(0.1, -0.3)
        gl.glVertex2f(3.0, 0.0)
        gl.glEnd()
        gl.glRenderMode(gl.GL_RENDER)
        gl.note(lambda g: buffer[:8].tolist())


def pixels(gl):
    """glBitmap, glDrawPixels, glCopyPixels tokens; the raster position as a hit."""
    gl.glFeedbackBuffer(64, gl.GL_3D_COLOR)
    gl.glRenderMode(gl.GL_FEEDBACK)
    gl.glColor3f(0.2, 0.4, 0.6)
    gl.glRasterPos3f(0.25, -0.5, 0.5)
    gl.glBitmap(0, 0, 0.0, 0.0, 2.0, 3.0, None)
    gl.glDrawPixels(1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, b"\x01\x02\x03\x04")
    gl.glCopyPixels(0, 0, 1, 1, gl.GL_COLOR)
    gl.glRenderMode(gl.GL_RENDER)
    gl.glSelectBuffer(16)
    gl.glRenderMode(gl.GL_SELECT)
    gl.glRasterPos3f(0.25, -0.5, 0.5)
    gl.glRasterPos3f(4.0, 0.0, 0.0)           # invalid: no hit
    gl.glPushName(3)
    gl.glWindowPos3f(2.0, 3.0, 0.25)          # a hit as well
    gl.glRenderMode(gl.GL_RENDER)


def overflow(gl):
    """Buffers too small: glRenderMode's -1 becomes PyOpenGL's GLError GL_STACK_OVERFLOW."""
    buffer = gl.glSelectBuffer(4)
    gl.glRenderMode(gl.GL_SELECT)
    gl.glPushName(1)
    _triangle(gl)
    gl.glPushName(2)
    _triangle(gl)
    gl.glRenderMode(gl.GL_RENDER)
    gl.note(lambda g: buffer.tolist())
    gl.glFeedbackBuffer(10, gl.GL_2D)
    gl.glRenderMode(gl.GL_FEEDBACK)
    _triangle(gl)
    gl.glRenderMode(gl.GL_RENDER)
    gl.glFeedbackBuffer(8, gl.GL_2D)
    gl.glRenderMode(gl.GL_FEEDBACK)
    _triangle(gl)
    gl.glRenderMode(gl.GL_RENDER)


def errors(gl):
    """The name calls outside GL_SELECT (ignored), their errors inside it, the buffers' errors,
    glRenderMode's, calls between glBegin and glEnd."""
    def queries():
        for pname in (gl.GL_RENDER_MODE, gl.GL_NAME_STACK_DEPTH, gl.GL_SELECTION_BUFFER_SIZE,
                      gl.GL_FEEDBACK_BUFFER_SIZE, gl.GL_FEEDBACK_BUFFER_TYPE, gl.GL_MAX_NAME_STACK_DEPTH):
            gl.glGetIntegerv(pname)
        gl.glGetError()
    gl.glPopName()
    gl.glLoadName(1)
    gl.glPushName(2)
    queries()
    gl.glRenderMode(gl.GL_FEEDBACK)           # no feedback buffer: an error, the mode changes
    queries()
    gl.glSelectBuffer(8)
    gl.glRenderMode(gl.GL_SELECT)
    gl.glLoadName(3)
    gl.glPopName()
    for name in range(65):
        gl.glPushName(name)
    queries()
    gl.glSelectBuffer(4)
    gl.glFeedbackBuffer(4, 0x0601)
    queries()
    gl.glBegin(gl.GL_POINTS)
    gl.glPopName()
    gl.glEnd()
    gl.glRenderMode(0x1C04)
    queries()
    gl.glRenderMode(gl.GL_RENDER)
    gl.glFeedbackBuffer(4, gl.GL_2D)
    gl.glRenderMode(gl.GL_FEEDBACK)
    gl.glFeedbackBuffer(4, gl.GL_3D)
    queries()
    gl.glRenderMode(gl.GL_RENDER)
    queries()


def display_lists(gl):
    """The name calls and glPassThrough compile; glRenderMode and the buffers run at once."""
    gl.glSelectBuffer(32)
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glRenderMode(gl.GL_SELECT)
    gl.glPushName(5)
    _triangle(gl)
    gl.glLoadName(6)
    gl.glPassThrough(1.0)
    _triangle(gl, z=0.5)
    gl.glEndList()
    gl.glGetIntegerv(gl.GL_RENDER_MODE)
    gl.glGetIntegerv(gl.GL_NAME_STACK_DEPTH)
    gl.glCallList(1)
    gl.glRenderMode(gl.GL_RENDER)
    gl.glFeedbackBuffer(64, gl.GL_2D)
    gl.glRenderMode(gl.GL_FEEDBACK)
    gl.glCallList(1)
    gl.glRenderMode(gl.GL_RENDER)


CASES = {f.__name__: f for f in (select_records, feedback_types, pixels, overflow, errors, display_lists)}


@pytest.fixture(scope="module")
def mesa():
    return mesa_children(__file__)


@pytest.mark.parametrize("checking", (True, False), ids=("checking-on", "checking-off"))
@pytest.mark.parametrize("name", list(CASES))
def test_same_results_as_pyopengl_on_mesa(mesa, name, checking):
    expected = mesa[checking][name]
    got = json.loads(json.dumps(softrender_outcomes(CASES[name], checking, _SelectRecorder)))
    assert_same_outcomes(expected, got)


def test_cases_see_records_and_errors(mesa):
    """The comparison above has something to compare: records, tokens and errors from Mesa."""
    outcomes = mesa[True]
    records = [r for call, r in outcomes["select_records"] if call == "glRenderMode" and r]
    assert any("record" in str(r) for r in records)
    assert any("1792" in str(r) for call, r in outcomes["feedback_types"] if call == "glRenderMode")
    assert ["glRenderMode", "GLError 1283"] in outcomes["overflow"]
    assert ["glLoadName", "GLError 1282"] in outcomes["errors"]


def test_name_stack_for_picking():
    """state.select.names is GL's stack (changed by the name calls only in GL_SELECT mode);
    drawn_names follows the calls in every mode, as a raycast needs."""
    import softrender
    from softrender import GL
    ctx = softrender.Context(8, 8)
    ctx.make_current()
    select = ctx.state.select
    GL.glPushName(1)
    GL.glPushName(2)
    GL.glLoadName(3)
    assert select.names == () and select.drawn_names == (1, 3)
    GL.glPopName()
    assert select.drawn_names == (1,) and int(GL.glGetIntegerv(GL.GL_NAME_STACK_DEPTH)) == 0
    GL.glSelectBuffer(8)
    GL.glRenderMode(GL.GL_SELECT)
    GL.glInitNames()
    GL.glPushName(4)
    assert select.names == select.drawn_names == (4,)
    before = select.drawn_names
    GL.glPushName(5)
    assert select.drawn_names is not before and select.names == (4, 5)
    GL.glRenderMode(GL.GL_RENDER)
    assert select.names == () and select.drawn_names == (4, 5)


def test_depth_words_as_mesa_scales_them():
    """(GLuint)(z * (float)0xffffffff), the float32 product through x86-64's conversion."""
    from softrender.state.select import depth_word
    assert depth_word(0.5) == 2147483648
    assert depth_word(0.75) == 3221225472
    assert depth_word(1.0) == 0             # 2^32 wraps
    assert depth_word(0.0) == 0


def test_record_comparison_can_fail():
    """Hit depths beyond the second engine's spread fail; names that differ fail the outputs."""
    from conformance import metrics
    ref = [{"index": 3, "call": "glRenderMode", "value": [{"names": [1], "near": 10, "far": 20}]}]
    same = json.loads(json.dumps(ref))
    deeper = [{"index": 3, "call": "glRenderMode", "value": [{"names": [1], "near": 12, "far": 20}]}]
    renamed = [{"index": 3, "call": "glRenderMode", "value": [{"names": [2], "near": 10, "far": 20}]}]
    assert metrics.render_mode_comparison(same, ref, same)["within"]
    assert not metrics.render_mode_comparison(deeper, ref, same)["within"]
    assert metrics.render_mode_comparison(deeper, ref, deeper)["within"]      # the spread allows it
    assert metrics.outputs_match(deeper, ref) and not metrics.outputs_match(renamed, ref)
    assert metrics.render_mode_comparison(renamed, ref, same)["diff"] is None


if __name__ == "__main__":
    os.environ["PYOPENGL_PLATFORM"] = "osmesa"
    sys.path.insert(0, str(ROOT))
    import OpenGL
    OpenGL.ERROR_CHECKING = sys.argv[1] == "1"
    from reference.mesa import _patch_osmesa_context_pointer
    from tests.test_argument_handling import mesa_outcomes
    _patch_osmesa_context_pointer()       # PyOpenGL's own select/feedback parsing needs it on OSMesa
    sys.stdout.write(json.dumps(mesa_outcomes(sys.argv[1] == "1", CASES, _SelectRecorder)) + "\n")
