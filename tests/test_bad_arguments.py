"""Arguments of the wrong Python type: the error PyOpenGL raises at the call (ctypes.ArgumentError;
tests/test_argument_handling.py compares them with PyOpenGL call by call), or, for what only the
draw can see, a clear error at the draw; never a failure deep inside the pipeline, and the context
stays usable."""
import ctypes

import numpy as np
import pytest

import softrender
from softrender import GL
from softrender.context import BatchValueError


@pytest.fixture
def context():
    softrender.ERROR_CHECKING = True
    ctx = softrender.Context(16, 16).make_current()
    yield ctx
    softrender.ERROR_CHECKING = True


def _draw_ok():
    GL.glClearColor(0, 0, 0, 1)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glColor3f(1.0, 1.0, 1.0)
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glVertex2f(-1, -1)
    GL.glVertex2f(1, -1)
    GL.glVertex2f(0, 1)
    GL.glEnd()
    pixels = np.frombuffer(GL.glReadPixels(0, 0, 16, 16, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE), np.uint8)
    return (pixels.reshape(16, 16, 4)[..., 0] == 255).sum()


def test_colour_checked_at_the_call(context):
    with pytest.raises(ctypes.ArgumentError):
        GL.glColor3f("red", 0.0, 0.0)
    assert _draw_ok() > 50


def test_vertex_checked_at_the_call(context):
    GL.glBegin(GL.GL_TRIANGLES)
    with pytest.raises(ctypes.ArgumentError, match="argument 2"):
        GL.glVertex3f(0.0, [1, 2], 0.0)
    GL.glEnd()
    assert _draw_ok() > 50


def test_arrays_refused_at_the_call(context):
    """A numpy array of two values where a number belongs: ctypes.ArgumentError, as PyOpenGL."""
    GL.glBegin(GL.GL_TRIANGLES)
    with pytest.raises(ctypes.ArgumentError, match="argument 2"):
        GL.glVertex3f(0.0, np.array([1.0, 2.0]), 0.0)
    with pytest.raises(ctypes.ArgumentError, match="argument 2"):
        GL.glColor3f(0.0, np.array([1.0, 2.0]), 0.0)
    GL.glEnd()
    assert _draw_ok() > 50


def test_lit_vertex_checked_at_the_call(context):
    GL.glEnable(GL.GL_LIGHTING)
    with pytest.raises(ctypes.ArgumentError, match="argument 1"):
        GL.glNormal3f("up", 0.0, 1.0)
    GL.glNormal3f(np.array([0.0, 1.0]), 0.0, 1.0)      # passes the cheap check; the vertex sees it
    GL.glBegin(GL.GL_TRIANGLES)
    with pytest.raises(BatchValueError):
        GL.glVertex3f(0.0, 0.0, 0.0)
    with pytest.raises(ctypes.ArgumentError, match="argument 3"):
        GL.glVertex3f(0.0, 0.0, "far")
    GL.glEnd()
    GL.glNormal3f(0.0, 0.0, 1.0)
    GL.glDisable(GL.GL_LIGHTING)
    assert _draw_ok() > 50
