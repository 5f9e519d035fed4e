"""Helpers shared by the scene modules: clearing, projections, default state, coloured vertices.

Every helper issues plain GL calls in a fixed order, so a scene that uses one records exactly the
calls it would have written out itself. This module registers no scene.
"""
from __future__ import annotations

from contextlib import contextmanager

import numpy as np

# Distinct, saturated vertex colours; none equals a scene background.
PALETTE = [
    (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0), (1.0, 1.0, 0.0),
    (1.0, 0.0, 1.0), (0.0, 1.0, 1.0), (1.0, 0.5, 0.0), (0.5, 0.0, 1.0),
    (1.0, 1.0, 1.0), (0.0, 0.5, 0.25), (0.75, 0.75, 0.25), (0.25, 0.5, 1.0),
]


# ---------------------------------------------------------------------------------------------
# framebuffer, projection and default state

def clear(gl, background, depth=1.0, unmask_depth=False):
    """Clear colour to `background` and depth to `depth` (re-enabling depth writes first if asked)."""
    gl.glClearColor(*background)
    gl.glClearDepth(depth)
    if unmask_depth:
        gl.glDepthMask(gl.GL_TRUE)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)


def frustum_matrix(left, right, bottom, top, near, far):
    """glFrustum's matrix, column-major (as glLoadMatrixf reads it), float32."""
    a = (right + left) / (right - left)
    b = (top + bottom) / (top - bottom)
    c = -(far + near) / (far - near)
    d = -2.0 * far * near / (far - near)
    return np.array([2 * near / (right - left), 0, 0, 0,
                     0, 2 * near / (top - bottom), 0, 0,
                     a, b, c, -1,
                     0, 0, d, 0], dtype=np.float32)


def load_ortho(gl, left, right, bottom, top, near, far):
    """Load glOrtho(left, right, bottom, top, near, far) as the projection and an identity modelview."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(left, right, bottom, top, near, far)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def load_frustum(gl, left=-1.0, right=1.0, bottom=-1.0, top=1.0, near=1.0, far=10.0):
    """Load frustum_matrix(...) with glLoadMatrixf as the projection and an identity modelview."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadMatrixf(frustum_matrix(left, right, bottom, top, near, far))
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def set_depth_test(gl, enabled, func=None):
    """Enable or disable GL_DEPTH_TEST, then set glDepthFunc(func) if one is given."""
    if enabled:
        gl.glEnable(gl.GL_DEPTH_TEST)
    else:
        gl.glDisable(gl.GL_DEPTH_TEST)
    if func is not None:
        gl.glDepthFunc(func)


def reset_point_line_size(gl):
    """Point size and line width back to 1."""
    gl.glPointSize(1.0)
    gl.glLineWidth(1.0)


def setup_window(gl, w, h, background, depth_test=False, depth_func=None, flat=False,
                 unmask_depth=False):
    """Full w x h viewport cleared to `background`, glOrtho(0, w, 0, h, -1, 1), then depth, shading, sizes 1."""
    gl.glViewport(0, 0, w, h)
    clear(gl, background, unmask_depth=unmask_depth)
    load_ortho(gl, 0.0, float(w), 0.0, float(h), -1.0, 1.0)
    set_depth_test(gl, depth_test, depth_func)
    gl.glShadeModel(gl.GL_FLAT if flat else gl.GL_SMOOTH)
    reset_point_line_size(gl)


def unit_view(gl, w, h, background, depth_test=False):
    """Full w x h viewport cleared to `background`, glOrtho(-1, 1, -1, 1, -1, 1), smooth shading,
    depth test LESS or off."""
    gl.glViewport(0, 0, w, h)
    clear(gl, background)
    load_ortho(gl, -1.0, 1.0, -1.0, 1.0, -1.0, 1.0)
    gl.glShadeModel(gl.GL_SMOOTH)
    if depth_test:
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glDepthFunc(gl.GL_LESS)
    else:
        gl.glDisable(gl.GL_DEPTH_TEST)


def enable_fog(gl, mode, colour, start=None, end=None, density=None):
    """glEnable(GL_FOG) with glFogi(GL_FOG_MODE, mode), the fog colour, and start/end/density if given."""
    gl.glEnable(gl.GL_FOG)
    gl.glFogi(gl.GL_FOG_MODE, mode)
    gl.glFogfv(gl.GL_FOG_COLOR, list(colour))
    for pname, value in ((gl.GL_FOG_START, start), (gl.GL_FOG_END, end), (gl.GL_FOG_DENSITY, density)):
        if value is not None:
            gl.glFogf(pname, value)


def enable_blend(gl, src, dst):
    """glEnable(GL_BLEND) with glBlendFunc(src, dst)."""
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(src, dst)


# ---------------------------------------------------------------------------------------------
# drawing

def _corners(x0, y0, x1, y1):
    """The corners (x0, y0), (x1, y0), (x1, y1), (x0, y1), in that order."""
    return ((x0, y0), (x1, y0), (x1, y1), (x0, y1))


def _vertex(gl, x, y, z=None):
    """glVertex2f(x, y), or glVertex3f(x, y, z) when z is given."""
    if z is None:
        gl.glVertex2f(x, y)
    else:
        gl.glVertex3f(x, y, z)


def palette_colour(gl, i):
    """glColor3f with PALETTE entry i (cycled)."""
    gl.glColor3f(*PALETTE[i % len(PALETTE)])


def draw_palette(gl, mode, verts, first_colour=0, dx=0.0, dy=0.0):
    """glBegin(mode) of 2D `verts` moved by (dx, dy), vertex i coloured palette_colour(first_colour + i)."""
    gl.glBegin(mode)
    for i, (x, y) in enumerate(verts):
        palette_colour(gl, first_colour + i)
        gl.glVertex2f(x + dx, y + dy)
    gl.glEnd()


def rectangle(gl, mode, x0, y0, x1, y1, colour=None, z=None):
    """glColor3f(colour) if given, then glBegin(mode) of (x0,y0) (x1,y0) (x1,y1) (x0,y1), at z if given."""
    if colour is not None:
        gl.glColor3f(*colour)
    gl.glBegin(mode)
    for x, y in _corners(x0, y0, x1, y1):
        _vertex(gl, x, y, z)
    gl.glEnd()


def ramp_rectangle(gl, x0, y0, x1, y1, c0, c1, z0=None, z1=None, along="x"):
    """A GL_QUADS rectangle whose colour (and z) go from c0, z0 to c1, z1 along x (left->right) or y (up)."""
    # Which end each corner belongs to; glColor3f is issued only where the end changes.
    ends = (0, 1, 1, 0) if along == "x" else (0, 0, 1, 1)
    gl.glBegin(gl.GL_QUADS)
    current = None
    for (x, y), end in zip(_corners(x0, y0, x1, y1), ends):
        if end != current:
            gl.glColor3f(*(c0, c1)[end])
            current = end
        _vertex(gl, x, y, (z0, z1)[end])
    gl.glEnd()


@contextmanager
def vertex_colour_arrays(gl, positions=None, colours=None):
    """Vertex and colour arrays enabled for the block, pointing at the float32 `positions`/`colours` given."""
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    if positions is not None:
        gl.glVertexPointer(positions.shape[1], gl.GL_FLOAT, 0, positions)
    if colours is not None:
        gl.glColorPointer(colours.shape[1], gl.GL_FLOAT, 0, colours)
    try:
        yield
    finally:
        gl.glDisableClientState(gl.GL_COLOR_ARRAY)
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
