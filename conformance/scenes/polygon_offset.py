"""Polygon offset of filled polygons (GL_POLYGON_OFFSET_FILL): each fragment's depth moves by
factor * max(|dz/dx|, |dz/dy|) + units * r, r the smallest resolvable depth difference, clamped to
the depth range. A grey base is drawn first under GL_LESS, then coplanar overlays in colour with
offsets: where the overlay moves nearer it shows, where it does not the base stays (or z-fights).

Coordinates are window x/y (glOrtho(0, W, 0, H, -1, 1)): a vertex at z has window depth (1 - z) / 2.
Depth is compared too, so the offset depths themselves must match.
"""
from __future__ import annotations

from . import scene
from .common import load_frustum, setup_window

FEATURE = "polygon_offset"
W, H = 96, 64
GREY = (0.5, 0.5, 0.5)
STRIP_COLOURS = ((0.9, 0.2, 0.2), (0.9, 0.6, 0.1), (0.9, 0.9, 0.2), (0.2, 0.9, 0.3),
                 (0.2, 0.8, 0.9), (0.3, 0.4, 1.0))


def _window(gl):
    setup_window(gl, W, H, (0.0, 0.0, 0.0, 1.0), depth_test=True, depth_func=gl.GL_LESS,
                 unmask_depth=True)


def _plane(gl, x0, y0, x1, y1, depth_at, colour):
    """A quad over x0..x1 x y0..y1 whose vertex z is depth_at(x, y) (a plane: any split agrees)."""
    gl.glColor3f(*colour)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1)):
        gl.glVertex3f(x, y, depth_at(x, y))
    gl.glEnd()


def _offset_strips(gl, depth_at, offsets):
    """The grey base over the window, then one coplanar strip per (factor, units) with the offset
    on (None: the offset set to (-4, -4) but GL_POLYGON_OFFSET_FILL off)."""
    _window(gl)
    _plane(gl, 0.0, 0.0, float(W), float(H), depth_at, GREY)
    width = W / len(offsets)
    for i, offset in enumerate(offsets):
        if offset is None:
            gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)
            gl.glPolygonOffset(-4.0, -4.0)
        else:
            gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
            gl.glPolygonOffset(*offset)
        _plane(gl, i * width + 1.0, 4.0, (i + 1) * width - 1.0, H - 4.0, depth_at, STRIP_COLOURS[i % 6])
    gl.glGetFloatv(gl.GL_POLYGON_OFFSET_FACTOR)
    gl.glGetFloatv(gl.GL_POLYGON_OFFSET_UNITS)
    gl.glIsEnabled(gl.GL_POLYGON_OFFSET_FILL)
    gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)


@scene(feature=FEATURE, width=W, height=H)
def offset_units_sweep_flat(gl, glu, glut):
    """A flat base at depth 0.5 and coplanar strips with (factor, units) = (0, 0), (0, -1), (0, -4), (0, 1), (-4, 0) and (-4, -4) with GL_POLYGON_OFFSET_FILL off: on a flat plane only the units matter; negative units pull the strip in front (it shows), zero and positive units leave it behind the base (grey), and so do the factor alone and a disabled offset."""
    _offset_strips(gl, lambda x, y: 0.0, [(0.0, 0.0), (0.0, -1.0), (0.0, -4.0), (0.0, 1.0), (-4.0, 0.0), None])


@scene(feature=FEATURE, width=W, height=H)
def offset_factor_sweep_tilted(gl, glu, glut):
    """A base tilted along x (window depth 0.1 at the left to 0.9 at the right) and coplanar strips with factors 0, -0.25, -1, -2, 1 and (0, -2) units only: without an offset the strip's depths equal the base's and fail GL_LESS (grey), the negative factors scale with the slope and pull the strip clear, the positive one pushes it behind, and two units alone suffice too."""
    _offset_strips(gl, lambda x, y: 0.8 - 1.6 * x / W,
                   [(0.0, 0.0), (-0.25, 0.0), (-1.0, 0.0), (-2.0, 0.0), (1.0, 0.0), (0.0, -2.0)])


@scene(feature=FEATURE, width=W, height=H)
def offset_slopes(gl, glu, glut):
    """Six cells, each a base and a coplanar overlay with (factor, units) = (-1, -1) at a different slope: flat, gently and steeply tilted in x, in y, in both, and steep the other way. max(|dz/dx|, |dz/dy|) decides how far each overlay moves; every overlay shows fully, and the depth buffer holds the offset depths."""
    _window(gl)
    slopes = ((0.0, 0.0), (0.004, 0.0), (0.02, 0.0), (0.0, 0.015), (0.01, 0.01), (-0.02, 0.005))
    for i, (sx, sy) in enumerate(slopes):
        x0, y0 = 32.0 * (i % 3), 32.0 * (i // 3)

        def depth_at(x, y, x0=x0, y0=y0, sx=sx, sy=sy):
            return 0.2 - sx * (x - x0 - 16.0) - sy * (y - y0 - 16.0)
        gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)
        _plane(gl, x0 + 1.0, y0 + 1.0, x0 + 31.0, y0 + 31.0, depth_at, GREY)
        gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
        gl.glPolygonOffset(-1.0, -1.0)
        _plane(gl, x0 + 6.3, y0 + 6.3, x0 + 25.7, y0 + 25.7, depth_at, STRIP_COLOURS[i])
    gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)


@scene(feature=FEATURE, width=W, height=H)
def offset_negative_pulls_through(gl, glu, glut):
    """Large negative offsets pull a surface that lies behind the base in front of it: a flat base at depth 0.5, strips behind it at 0.505 with units -20000 (too little: hidden), -100000 and -1000000 (shown), factor -1 alone on a strip tilted behind (too little: hidden), and the last strip near the front (0.001) with units -1000000, whose depth clamps at 0. Which strips show measures the size of one unit; the depths are compared."""
    _window(gl)
    _plane(gl, 0.0, 0.0, float(W), float(H), lambda x, y: 0.0, GREY)
    gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
    strips = (((0.0, -20000.0), lambda x, y: -0.01),
              ((0.0, -100000.0), lambda x, y: -0.01),
              ((0.0, -1000000.0), lambda x, y: -0.01),
              ((-1.0, 0.0), lambda x, y: -0.01 - 0.02 * (x - 56.0) / 16.0),
              ((0.0, -1000000.0), lambda x, y: 0.998))
    for i, ((factor, units), depth_at) in enumerate(strips):
        gl.glPolygonOffset(factor, units)
        x0 = 2.0 + 19.0 * i
        _plane(gl, x0, 4.0, x0 + 17.0, H - 4.0, depth_at, STRIP_COLOURS[i])
    gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)


@scene(feature=FEATURE, width=W, height=H)
def offset_perspective_decals(gl, glu, glut):
    """Decals on a receding floor in perspective: coplanar squares drawn over the floor without an offset (left column: z-fighting, the pattern of llvmpipe's depth rounding) and with (-1, -1) (right column: clean decals at every distance). softpipe rounds depth differently, so its z-fighting pattern differs (2% of pixels)."""
    setup_window(gl, W, H, (0.1, 0.1, 0.2, 1.0), depth_test=True, depth_func=gl.GL_LESS, unmask_depth=True)
    load_frustum(gl, -0.6, 0.6, -0.7, 0.1, 1.0, 30.0)
    gl.glColor3f(*GREY)
    gl.glBegin(gl.GL_QUADS)
    for x, z in ((-12.0, -2.5), (12.0, -2.5), (12.0, -28.0), (-12.0, -28.0)):
        gl.glVertex3f(x, -2.0, z)
    gl.glEnd()
    for side, offset in ((-1.0, None), (1.0, (-1.0, -1.0))):
        if offset:
            gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
            gl.glPolygonOffset(*offset)
        gl.glBegin(gl.GL_QUADS)
        for k, z in enumerate((-4.0, -6.0, -9.0, -14.0, -22.0)):
            gl.glColor3f(*STRIP_COLOURS[k])
            x, half = side * 0.3 * -z, 0.1 * -z
            for dx, dz in ((-half, half), (half, half), (half, -half), (-half, -half)):
                gl.glVertex3f(x + dx, -2.0, z + dz)
        gl.glEnd()
    gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)
