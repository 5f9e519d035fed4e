"""Polygon stipple: glPolygonStipple's 32 x 32 mask, anchored to window pixels (bit x % 32 of row
y % 32; rows from the bottom, each row 4 bytes, most significant bit first), applied to filled
polygons only: lines and points are not stippled by it. Line stipple is not covered here.
"""
from __future__ import annotations

import numpy as np

from . import scene
from .common import rectangle, setup_window

FEATURE = "stipple"


def _pattern(bit):
    """The 128-byte mask whose bit at window (x, y), 0 <= x, y < 32, is bit(x, y)."""
    rows = []
    for y in range(32):
        word = 0
        for x in range(32):
            word = (word << 1) | (1 if bit(x, y) else 0)
        rows.append(word.to_bytes(4, "big"))
    return b"".join(rows)


CHECKER_1 = _pattern(lambda x, y: (x + y) % 2 == 0)
CHECKER_4 = _pattern(lambda x, y: (x // 4 + y // 4) % 2 == 0)
VERTICAL_STRIPES = _pattern(lambda x, y: x % 6 < 2)
DIAGONAL_STRIPES = _pattern(lambda x, y: (x + 2 * y) % 8 < 3)

# The fly of the OpenGL Programming Guide's polygon stipple example, bottom row first.
FLY = bytes([
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
    0x03, 0x80, 0x01, 0xC0, 0x06, 0xC0, 0x03, 0x60,
    0x04, 0x60, 0x06, 0x20, 0x04, 0x30, 0x0C, 0x20,
    0x04, 0x18, 0x18, 0x20, 0x04, 0x0C, 0x30, 0x20,
    0x04, 0x06, 0x60, 0x20, 0x44, 0x03, 0xC0, 0x22,
    0x44, 0x01, 0x80, 0x22, 0x44, 0x01, 0x80, 0x22,
    0x44, 0x01, 0x80, 0x22, 0x44, 0x01, 0x80, 0x22,
    0x44, 0x01, 0x80, 0x22, 0x44, 0x01, 0x80, 0x22,
    0x66, 0x01, 0x80, 0x66, 0x33, 0x01, 0x80, 0xCC,
    0x19, 0x81, 0x81, 0x98, 0x0C, 0xC1, 0x83, 0x30,
    0x07, 0xE1, 0x87, 0xE0, 0x03, 0x3F, 0xFC, 0xC0,
    0x03, 0x31, 0x8C, 0xC0, 0x03, 0x33, 0xCC, 0xC0,
    0x06, 0x64, 0x26, 0x60, 0x0C, 0xCC, 0x33, 0x30,
    0x18, 0xCC, 0x33, 0x18, 0x10, 0xC4, 0x23, 0x08,
    0x10, 0x63, 0xC6, 0x08, 0x10, 0x30, 0x0C, 0x08,
    0x10, 0x18, 0x18, 0x08, 0x10, 0x00, 0x00, 0x08,
])


def _stippled(gl, pattern):
    """glPolygonStipple(pattern) and GL_POLYGON_STIPPLE on."""
    gl.glPolygonStipple(pattern)
    gl.glEnable(gl.GL_POLYGON_STIPPLE)


@scene(feature=FEATURE, width=64, height=64)
def stipple_checker_and_stripes(gl, glu, glut):
    """Four patterns, one per quadrant, each on a smooth quad placed at odd, fractional offsets: a 1-pixel checker (bottom left), a 4-pixel checker, vertical stripes 2 of 6, diagonal stripes (top right). The pattern stays fixed to window pixels: it does not move with the quad."""
    setup_window(gl, 64, 64, (0.05, 0.05, 0.15, 1.0))
    for (ox, oy), pattern in zip(((0, 0), (32, 0), (0, 32), (32, 32)),
                                 (CHECKER_1, CHECKER_4, VERTICAL_STRIPES, DIAGONAL_STRIPES)):
        _stippled(gl, pattern)
        gl.glBegin(gl.GL_QUADS)
        for k, (x, y) in enumerate(((3.3, 5.7), (29.6, 3.2), (30.1, 29.4), (1.8, 27.9))):
            gl.glColor3f(*((1.0, 0.3, 0.2), (1.0, 0.9, 0.2), (0.2, 0.9, 1.0), (0.8, 0.3, 1.0))[k])
            gl.glVertex2f(ox + x, oy + y)
        gl.glEnd()
    gl.glIsEnabled(gl.GL_POLYGON_STIPPLE)
    gl.glDisable(gl.GL_POLYGON_STIPPLE)


@scene(feature=FEATURE, width=96, height=64)
def stipple_fly(gl, glu, glut):
    """The Programming Guide's fly pattern on a large triangle at an odd offset and a quad (the pattern given as a numpy uint8 array); then, with the stipple still enabled, white lines and size-4 points, which are not stippled, and the same quad's outline with GL_LINE_LOOP."""
    setup_window(gl, 96, 64, (0.0, 0.0, 0.0, 1.0))
    _stippled(gl, FLY)
    gl.glColor3f(0.9, 0.6, 0.1)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex2f(1.7, 2.3)
    gl.glVertex2f(60.2, 7.9)
    gl.glVertex2f(13.1, 62.6)
    gl.glEnd()
    gl.glPolygonStipple(np.frombuffer(FLY, dtype=np.uint8).copy())
    rectangle(gl, gl.GL_QUADS, 53.4, 21.6, 94.6, 60.2, (0.3, 0.7, 1.0))
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glBegin(gl.GL_LINE_LOOP)
    for x, y in ((53.5, 21.5), (94.5, 21.5), (94.5, 60.5), (53.5, 60.5)):
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glBegin(gl.GL_LINES)
    gl.glVertex2f(2.5, 10.5)
    gl.glVertex2f(93.5, 16.5)
    gl.glEnd()
    gl.glPointSize(4.0)
    gl.glBegin(gl.GL_POINTS)
    for x in (64.0, 74.0, 84.0):
        gl.glVertex2f(x, 8.0)
    gl.glEnd()
    gl.glPointSize(1.0)
    gl.glDisable(gl.GL_POLYGON_STIPPLE)


@scene(feature=FEATURE, width=64, height=64)
def stipple_under_viewport(gl, glu, glut):
    """A 4-pixel checker under glViewport(13, 7, 44, 50) and a rotated, scaled modelview: a quad filling the viewport and a rotated square inside it both show the checker aligned to window pixels (cells start at window x, y multiples of 4), not to the viewport or the geometry."""
    gl.glViewport(0, 0, 64, 64)
    gl.glClearColor(0.1, 0.1, 0.1, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glViewport(13, 7, 44, 50)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    _stippled(gl, CHECKER_4)
    rectangle(gl, gl.GL_QUADS, -1.0, -1.0, 1.0, 1.0, (0.2, 0.5, 0.9))
    gl.glRotatef(30.0, 0.0, 0.0, 1.0)
    gl.glScalef(0.6, 0.6, 1.0)
    gl.glPolygonStipple(CHECKER_1)
    rectangle(gl, gl.GL_QUADS, -1.0, -1.0, 1.0, 1.0, (1.0, 0.8, 0.2))
    gl.glDisable(gl.GL_POLYGON_STIPPLE)
    gl.glViewport(0, 0, 64, 64)


@scene(feature=FEATURE, width=64, height=64)
def stipple_with_depth(gl, glu, glut):
    """Stipple with the depth test (GL_LESS): a stippled red quad in front (diagonal stripes) writes depth only where the stipple lets fragments through; a green quad behind it, drawn afterwards without stipple, shows through the holes and not through the stripes. Depth is compared too."""
    setup_window(gl, 64, 64, (0.0, 0.0, 0.0, 1.0), depth_test=True, depth_func=gl.GL_LESS,
                 unmask_depth=True)
    _stippled(gl, DIAGONAL_STRIPES)
    rectangle(gl, gl.GL_QUADS, 4.3, 4.3, 44.7, 44.7, (0.9, 0.1, 0.1), 0.5)
    gl.glDisable(gl.GL_POLYGON_STIPPLE)
    rectangle(gl, gl.GL_QUADS, 18.3, 18.3, 60.7, 60.7, (0.1, 0.9, 0.2), -0.2)
