"""Selection: the slot after clipping where the rasterizers would be, in GL_SELECT mode.

Mesa (22.3, the state tracker's st_cb_feedback.c) draws in GL_SELECT mode through its draw
module with a last stage that rasterizes nothing: every point, line and triangle that reaches it
(after clipping, culling, polygon offset and polygon mode, pipeline/unfilled.py) marks a hit and
widens the hit's depth range by its vertices' window z (_mesa_update_hitflag). The record itself
is written by the next name call or glRenderMode (state/select.py).
"""
import numpy as np


class SelectSlot:
    """Receives the clipped primitives of a draw in GL_SELECT mode."""

    def __init__(self, select):
        self.select = select

    def _hit(self, z):
        if z.size:
            z = z.astype(np.float32)
            finite = z[~np.isnan(z)]         # Mesa's comparisons skip a NaN depth; the hit stays
            if finite.size:
                self.select.record_depth(finite.min(), finite.max())
            else:
                self.select.hit = True

    def triangles(self, win, vary, tris, resets=None):
        self._hit(win[tris.reshape(-1), 2])

    def lines(self, win, vary, segs, resets=None):
        self._hit(win[segs.reshape(-1), 2])

    def points(self, win, vary):
        self._hit(win[:, 2])

    def raster_position(self, position):
        """A valid raster position (glRasterPos) is a hit at its window z, as in rastpos.c."""
        self._hit(np.asarray(position[2:3], dtype=np.float32))
