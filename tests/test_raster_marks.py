"""The triangle rasterizer's per-pixel marks (pipeline/raster.py, _Owners) are kept between draws:
a pixel a draw did not cover must keep the colour it had, also when the marks' numbering wraps
and the marks are cleared. A leaked mark would repaint the pixel with the newer draw's colour.
"""
import numpy as np

import softrender
from softrender import GL
from softrender.pipeline import raster

W = H = 16
RED, GREEN, BLUE = (255, 0, 0, 255), (0, 255, 0, 255), (0, 0, 255, 255)


def _triangle(color, x0, x1):
    """A flat-coloured triangle over columns x0..x1 of the window (identity matrices)."""
    GL.glColor3f(*(c / 255.0 for c in color[:3]))
    GL.glBegin(GL.GL_TRIANGLES)
    for x, y in ((x0, 0.0), (x1, 0.0), (x0, float(H))):
        GL.glVertex2f(2.0 * x / W - 1.0, 2.0 * y / H - 1.0)
    GL.glEnd()
    GL.glFinish()


def _pixel(x, y):
    pixels = np.frombuffer(bytes(GL.glReadPixels(0, 0, W, H, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)), np.uint8)
    return tuple(int(v) for v in pixels.reshape(H, W, 4)[y, x])


def test_pixels_outside_a_draw_keep_their_colour_across_a_wrap_of_the_marks():
    softrender.Context(W, H).make_current()
    GL.glClearColor(0.0, 0.0, 0.0, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    _triangle(RED, 0.0, 8.0)
    assert _pixel(1, 1) == RED
    # The next draw numbers its triangle just below the int32 limit; the one after must wrap.
    raster._OWNERS.next_base[(H, W)] = np.iinfo(np.int32).max - 1
    _triangle(GREEN, 9.0, 12.0)
    assert raster._OWNERS.next_base[(H, W)] == np.iinfo(np.int32).max
    _triangle(BLUE, 13.0, 16.0)
    assert raster._OWNERS.next_base[(H, W)] == 2        # cleared and numbered from 1 again
    assert _pixel(1, 1) == RED
    assert _pixel(9, 1) == GREEN
    assert _pixel(13, 1) == BLUE
