"""No input makes the pipeline raise: extreme, non-finite and degenerate values through every
primitive type, lit and unlit, immediate mode and vertex arrays. (What they draw is compared with
Mesa by the scenes of conformance/scenes/robustness.py; this checks, over many more
combinations, that drawing and reading back never raise.)"""
from __future__ import annotations

import random
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

import softrender  # noqa: E402
from softrender import GL, GLU  # noqa: E402

ODD = [0.0, -0.0, 1e-30, -1e-30, 1e30, -1e30, 1e300, -1e300, 3.5e38, float("inf"), float("-inf"),
       float("nan"), 0.5, -0.7, 2.0]
MODES = [GL.GL_POINTS, GL.GL_LINES, GL.GL_LINE_LOOP, GL.GL_LINE_STRIP, GL.GL_TRIANGLES,
         GL.GL_TRIANGLE_STRIP, GL.GL_TRIANGLE_FAN, GL.GL_QUADS, GL.GL_QUAD_STRIP, GL.GL_POLYGON]


def _value(rng):
    return rng.choice(ODD) if rng.random() < 0.3 else rng.uniform(-1.5, 1.5)


def _setup(rng):
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    if rng.random() < 0.5:
        GL.glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GLU.gluLookAt(rng.uniform(-1, 1), rng.uniform(-1, 1), 3.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    for cap in (GL.GL_LIGHTING, GL.GL_NORMALIZE, GL.GL_DEPTH_TEST, GL.GL_COLOR_MATERIAL):
        (GL.glEnable if rng.random() < 0.5 else GL.glDisable)(cap)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, [_value(rng) for _ in range(3)] + [rng.choice([0.0, 1.0])])
    GL.glLightf(GL.GL_LIGHT0, GL.GL_CONSTANT_ATTENUATION, rng.choice([1.0, 2.0]))
    GL.glLightf(GL.GL_LIGHT0, GL.GL_LINEAR_ATTENUATION, rng.choice([0.0, 0.5]))
    GL.glShadeModel(rng.choice([GL.GL_SMOOTH, GL.GL_FLAT]))


def _immediate(rng):
    for _ in range(rng.randint(1, 3)):
        GL.glBegin(rng.choice(MODES))
        for _ in range(rng.randint(1, 9)):
            if rng.random() < 0.5:
                GL.glColor4f(*(_value(rng) for _ in range(4)))
            if rng.random() < 0.5:
                GL.glNormal3d(*(_value(rng) for _ in range(3)))
            GL.glVertex4d(*(_value(rng) for _ in range(3)), rng.choice([1.0, 1.0, 0.0, -0.5, 2.0, _value(rng)]))
        GL.glEnd()


def _arrays(rng):
    n = rng.randint(1, 9)
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glVertexPointer(3, GL.GL_DOUBLE, 0, np.array([[_value(rng) for _ in range(3)] for _ in range(n)]))
    if rng.random() < 0.5:
        GL.glEnableClientState(GL.GL_COLOR_ARRAY)
        GL.glColorPointer(4, GL.GL_FLOAT, 0, np.array([[_value(rng) for _ in range(4)] for _ in range(n)],
                                                      dtype=np.float32))
    GL.glDrawArrays(rng.choice(MODES), 0, n)
    GL.glDisableClientState(GL.GL_COLOR_ARRAY)
    GL.glDisableClientState(GL.GL_VERTEX_ARRAY)


@pytest.mark.parametrize("seed", range(4))
def test_odd_values_never_raise(seed):
    rng = random.Random(seed)
    softrender.Context(16, 16).make_current()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)     # numpy's overflow notes, not errors
        for _ in range(60):
            _setup(rng)
            (_immediate if rng.random() < 0.7 else _arrays)(rng)
            GL.glFinish()
        pixels = GL.glReadPixels(0, 0, 16, 16, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
    assert len(pixels) == 16 * 16 * 4


def test_a_negative_array_stride_draws_without_raising():
    """Mesa keeps a negative stride (GL_INVALID_VALUE) and reads element i at i * stride bytes,
    before the array for i > 0: softrender reads element 0 only, so an index past it draws
    nothing, and nothing raises."""
    import softrender
    from softrender import GL
    softrender.Context(8, 8).make_current()
    colours = np.arange(16, dtype=np.int8).reshape(4, 4)
    checking, softrender.ERROR_CHECKING = softrender.ERROR_CHECKING, False
    try:
        GL.glColorPointer(4, GL.GL_BYTE, -4, colours)
        assert GL.glGetError() == GL.GL_INVALID_VALUE
        GL.glEnableClientState(GL.GL_COLOR_ARRAY)
        GL.glDrawElements(GL.GL_POINTS, 4, GL.GL_UNSIGNED_BYTE, np.array([1, 0, 3, 2], dtype=np.uint8))
        GL.glDrawArrays(GL.GL_POINTS, 0, 1)
        GL.glFinish()
        assert GL.glGetError() == GL.GL_NO_ERROR
    finally:
        softrender.ERROR_CHECKING = checking
