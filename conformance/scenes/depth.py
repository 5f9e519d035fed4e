"""The depth buffer: the eight depth functions, write mask, clear values, depth range, test off.

Coordinates are window x/y (glOrtho(0, W, 0, H, -1, 1), identity modelview). That projection looks
down -z, so the helpers take a depth d in normalised device units and issue glVertex3f(x, y, -d):
d = -1 is nearest and maps to window depth (d + 1) / 2 with the default depth range.
"""
from __future__ import annotations

import numpy as np

from . import scene
from .common import clear, load_frustum, load_ortho, ramp_rectangle, rectangle, set_depth_test

FEATURE = "depth"

GREY = (0.5, 0.5, 0.5)
RED, GREEN, BLUE = (1.0, 0.1, 0.1), (0.1, 0.9, 0.1), (0.2, 0.3, 1.0)
YELLOW, MAGENTA = (1.0, 1.0, 0.0), (1.0, 0.0, 1.0)


def _setup(gl, w, h, clear_depth=1.0):
    """Full w x h window cleared to black and `clear_depth`, window ortho, default depth range, GL_LESS on."""
    gl.glViewport(0, 0, w, h)
    clear(gl, (0.0, 0.0, 0.0, 1.0), clear_depth, unmask_depth=True)
    load_ortho(gl, 0.0, float(w), 0.0, float(h), -1.0, 1.0)
    gl.glDepthRange(0.0, 1.0)
    gl.glShadeModel(gl.GL_SMOOTH)
    set_depth_test(gl, True, gl.GL_LESS)


def _v(gl, x, y, d):
    """A vertex at window x, y and device depth d (the ortho projection negates eye z)."""
    gl.glVertex3f(x, y, -d)


def _rect(gl, x0, y0, x1, y1, z, colour):
    """A quad of one colour at device depth z."""
    rectangle(gl, gl.GL_QUADS, x0, y0, x1, y1, colour, -z)


def _ramp_rect(gl, x0, y0, x1, y1, z0, z1, c0, c1, along="y"):
    """A quad whose device depth (and colour) goes from z0 to z1 along y (bottom to top) or x."""
    ramp_rectangle(gl, x0, y0, x1, y1, c0, c1, -z0, -z1, along)


def _function_panel(gl, ox, oy, func):
    """A 40x40 panel: a grey reference square at z=0.2, then bars tested with `func`.

    Bars: red nearer (z=-0.4), green equal (z=0.2), blue farther (z=0.6), and a yellow->magenta
    bar whose z runs from -1 to 1 upwards. Every bar also sticks out over the cleared background
    (depth 1.0) below the reference square.
    """
    gl.glDepthFunc(gl.GL_ALWAYS)
    _rect(gl, ox + 2.0, oy + 10.0, ox + 38.0, oy + 38.0, 0.2, GREY)
    gl.glDepthFunc(func)
    _rect(gl, ox + 4.0, oy + 2.0, ox + 11.0, oy + 36.0, -0.4, RED)
    _rect(gl, ox + 12.0, oy + 2.0, ox + 19.0, oy + 36.0, 0.2, GREEN)
    _rect(gl, ox + 20.0, oy + 2.0, ox + 27.0, oy + 36.0, 0.6, BLUE)
    _ramp_rect(gl, ox + 29.0, oy + 2.0, ox + 36.0, oy + 36.0, -1.0, 1.0, YELLOW, MAGENTA)


def _function_panels(gl, funcs):
    """An 80x80 window of four panels, `funcs` bottom left, bottom right, top left, top right; then the query."""
    _setup(gl, 80, 80)
    for (ox, oy), func in zip([(0.0, 0.0), (40.0, 0.0), (0.0, 40.0), (40.0, 40.0)], funcs):
        _function_panel(gl, ox, oy, func)
    gl.glGetIntegerv(gl.GL_DEPTH_FUNC)


@scene(feature=FEATURE, width=80, height=80)
def depth_funcs_never_less_equal_lequal(gl, glu, glut):
    """Over the grey square: NEVER (bottom left) no bars, LESS red, EQUAL (top left) green, LEQUAL red+green."""
    _function_panels(gl, [gl.GL_NEVER, gl.GL_LESS, gl.GL_EQUAL, gl.GL_LEQUAL])


@scene(feature=FEATURE, width=80, height=80)
def depth_funcs_greater_notequal_gequal_always(gl, glu, glut):
    """Over the grey square: GREATER (bottom left) blue, NOTEQUAL red+blue, GEQUAL (top left) green+blue, ALWAYS all bars."""
    _function_panels(gl, [gl.GL_GREATER, gl.GL_NOTEQUAL, gl.GL_GEQUAL, gl.GL_ALWAYS])


@scene(feature=FEATURE, width=96, height=64)
def depth_interpenetrating(gl, glu, glut):
    """Two tilted planes cutting through each other (LESS, left; GREATER with clear depth 0, right): a clean crossing line."""
    for side, (func, clear_depth) in enumerate([(gl.GL_LESS, 1.0), (gl.GL_GREATER, 0.0)]):
        if side == 0:
            _setup(gl, 96, 64, clear_depth=clear_depth)
        else:
            gl.glClearDepth(clear_depth)
            gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
        gl.glDepthFunc(func)
        ox = side * 48.0
        # Plane A: z from -0.9 (left) to 0.9 (right).
        _ramp_rect(gl, ox + 2.0, 4.0, ox + 46.0, 60.0, -0.9, 0.9, (1.0, 0.3, 0.0), (1.0, 1.0, 0.0),
                   along="x")
        # Plane B: z from 0.8 (bottom) to -0.8 (top).
        _ramp_rect(gl, ox + 6.0, 2.0, ox + 42.0, 62.0, 0.8, -0.8, (0.0, 0.4, 1.0), (0.0, 1.0, 0.6))
        # A triangle piercing both.
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3f(1.0, 0.0, 1.0)
        _v(gl, ox + 10.3, 20.2, 0.95)
        gl.glColor3f(1.0, 1.0, 1.0)
        _v(gl, ox + 38.6, 26.4, -0.95)
        gl.glColor3f(0.5, 0.0, 1.0)
        _v(gl, ox + 22.1, 50.7, 0.1)
        gl.glEnd()


@scene(feature=FEATURE, width=64, height=64)
def depth_mask(gl, glu, glut):
    """glDepthMask(GL_FALSE): a near red square leaves no depth, so a farther green one covers it; glClear respects the mask."""
    _setup(gl, 64, 64)
    gl.glGetBooleanv(gl.GL_DEPTH_WRITEMASK)
    # Pass 1, mask off: red near square, then green farther square overlapping it -> green wins.
    gl.glDepthMask(gl.GL_FALSE)
    gl.glGetBooleanv(gl.GL_DEPTH_WRITEMASK)
    _rect(gl, 4.0, 4.0, 36.0, 36.0, -0.5, RED)
    _rect(gl, 20.0, 20.0, 52.0, 52.0, 0.5, GREEN)
    # A depth clear while the mask is off changes nothing.
    gl.glClearDepth(0.0)
    gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
    # Pass 2, mask on: blue square at z=0 writes depth; then a yellow one at z=0.3 behind it is hidden
    # where they overlap, and a magenta one at z=-0.3 in front shows.
    gl.glDepthMask(gl.GL_TRUE)
    gl.glGetBooleanv(gl.GL_DEPTH_WRITEMASK)
    _rect(gl, 28.0, 6.0, 60.0, 30.0, 0.0, BLUE)
    _rect(gl, 40.0, 2.0, 62.0, 20.0, 0.3, YELLOW)
    _rect(gl, 32.0, 24.0, 48.0, 40.0, -0.3, MAGENTA)
    # Mask off again: a near white bar is drawn but leaves the depth buffer untouched.
    gl.glDepthMask(gl.GL_FALSE)
    _rect(gl, 2.0, 44.0, 62.0, 50.0, -0.9, (1.0, 1.0, 1.0))
    gl.glDepthMask(gl.GL_TRUE)
    # Then a grey bar at z=0.95 below it: passes over the cleared background (depth 1.0), and where
    # the white bar was, because the white bar wrote no depth.
    _rect(gl, 8.0, 46.0, 56.0, 60.0, 0.95, GREY)
    gl.glGetFloatv(gl.GL_DEPTH_CLEAR_VALUE)


@scene(feature=FEATURE, width=128, height=32)
def depth_clear_values(gl, glu, glut):
    """Depth-only clears at 0, 0.25, 0.5, 0.75: in each 32-px column the ramp (depth 0 at left -> 1) is drawn where it is nearer."""
    _setup(gl, 128, 32)
    for i, value in enumerate((0.0, 0.25, 0.5, 0.75)):
        gl.glClearDepth(value)
        gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
        ox = i * 32.0
        _ramp_rect(gl, ox + 0.0, 2.0, ox + 32.0, 30.0, -1.0, 1.0, (1.0, 0.2, 0.2), (0.2, 0.2, 1.0),
                   along="x")
        gl.glGetDoublev(gl.GL_DEPTH_CLEAR_VALUE)
    # Out-of-range clear values clamp to [0, 1].
    gl.glClearDepth(1.5)
    gl.glGetDoublev(gl.GL_DEPTH_CLEAR_VALUE)
    gl.glClearDepth(-0.5)
    gl.glGetDoublev(gl.GL_DEPTH_CLEAR_VALUE)
    gl.glClearDepth(0.75)


@scene(feature=FEATURE, width=128, height=48)
def depth_range(gl, glu, glut):
    """glDepthRange (0,1), (0.25,0.75), (1,0), (0.5,0.5): red near / blue far squares; reversed range lets blue win; equal range, LEQUAL draws last."""
    _setup(gl, 128, 48)
    ranges = [(0.0, 1.0), (0.25, 0.75), (1.0, 0.0), (0.5, 0.5)]
    for i, (n, f) in enumerate(ranges):
        ox = i * 32.0
        gl.glDepthRange(n, f)
        gl.glGetFloatv(gl.GL_DEPTH_RANGE)
        gl.glDepthFunc(gl.GL_LEQUAL if n == f else gl.GL_LESS)
        # Far blue drawn first, near red second, overlapping in the middle.
        _rect(gl, ox + 2.0, 4.0, ox + 22.0, 30.0, 0.5, BLUE)
        _rect(gl, ox + 10.0, 14.0, ox + 30.0, 44.0, -0.5, RED)
        # A depth ramp strip along the bottom so the depth buffer holds the mapped range.
        _ramp_rect(gl, ox + 0.0, 0.0, ox + 32.0, 3.0, -1.0, 1.0, (0.2, 0.8, 0.2), (0.8, 0.8, 0.2),
                   along="x")
    # Out-of-range values clamp to [0, 1].
    gl.glDepthRange(-1.0, 2.0)
    gl.glGetFloatv(gl.GL_DEPTH_RANGE)
    gl.glDepthRange(0.0, 1.0)


@scene(feature=FEATURE, width=64, height=64)
def depth_test_disabled(gl, glu, glut):
    """Depth test off: draw order decides (last square on top) and no depth is written, so a later far quad with LESS covers all."""
    _setup(gl, 64, 64)
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glIsEnabled(gl.GL_DEPTH_TEST)
    _rect(gl, 4.0, 4.0, 40.0, 40.0, -0.8, RED)
    _rect(gl, 16.0, 16.0, 52.0, 52.0, 0.8, GREEN)
    _rect(gl, 28.0, 8.0, 60.0, 30.0, 0.0, BLUE)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glIsEnabled(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_LESS)
    # The buffer still holds the clear value 1.0 everywhere: this far band is drawn over all three.
    _rect(gl, 0.0, 34.0, 64.0, 44.0, 0.9, YELLOW)
    # And with the test on, a nearer magenta band then hides part of the yellow one.
    _rect(gl, 30.0, 30.0, 40.0, 60.0, 0.5, MAGENTA)
    gl.glDisable(gl.GL_DEPTH_TEST)
    # Test off again: drawn over everything, depth untouched.
    _rect(gl, 2.0, 56.0, 62.0, 62.0, 0.99, (1.0, 1.0, 1.0))


@scene(feature=FEATURE, width=64, height=64)
def depth_lines_points(gl, glu, glut):
    """Lines and points are depth tested too: lines piercing a grey z=0 square show only their near halves over it."""
    _setup(gl, 64, 64)
    _rect(gl, 8.0, 8.0, 56.0, 56.0, 0.0, GREY)
    gl.glLineWidth(2.0)
    gl.glBegin(gl.GL_LINES)
    for k in range(6):
        y = 6.3 + k * 9.7
        gl.glColor3f(1.0, 0.0, 0.0)
        _v(gl, 2.2, y, -0.9 + 0.05 * k)
        gl.glColor3f(0.0, 1.0, 0.0)
        _v(gl, 61.6, y + 3.1, 0.9 - 0.1 * k)
    gl.glEnd()
    gl.glLineWidth(1.0)
    gl.glBegin(gl.GL_LINES)
    gl.glColor3f(1.0, 1.0, 0.0)
    _v(gl, 5.5, 2.5, 0.7)
    gl.glColor3f(0.0, 1.0, 1.0)
    _v(gl, 58.5, 61.5, -0.7)
    gl.glEnd()
    gl.glPointSize(3.0)
    gl.glBegin(gl.GL_POINTS)
    for k in range(8):
        gl.glColor3f(0.2 + 0.1 * k, 0.2, 1.0)
        _v(gl, 12.5 + k * 6.0, 32.5, -0.35 + 0.1 * k)      # front for k <= 3, hidden after
    gl.glEnd()
    gl.glPointSize(1.0)


@scene(feature=FEATURE, width=64, height=64)
def depth_equal_redraw(gl, glu, glut):
    """A tilted smooth mesh redrawn with GL_EQUAL in flat white-ish colours: the second pass covers exactly the first."""
    _setup(gl, 64, 64)
    rng = np.random.default_rng(5)
    grid = [(4.0 + 14.0 * i + float(rng.uniform(-3, 3)), 4.0 + 14.0 * j + float(rng.uniform(-3, 3)))
            for j in range(5) for i in range(5)]
    zs = [float(rng.uniform(-0.9, 0.9)) for _ in grid]
    tris = []
    for j in range(4):
        for i in range(4):
            a, b, c, d = j * 5 + i, j * 5 + i + 1, (j + 1) * 5 + i + 1, (j + 1) * 5 + i
            tris += [(a, b, c), (a, c, d)]
    for pass_no, func in enumerate((gl.GL_LESS, gl.GL_EQUAL)):
        gl.glDepthFunc(func)
        gl.glBegin(gl.GL_TRIANGLES)
        for t, tri in enumerate(tris):
            for v in tri:
                if pass_no == 0:
                    gl.glColor3f(0.5 + 0.5 * zs[v], 0.2, 0.5 - 0.5 * zs[v])
                else:
                    gl.glColor3f(0.6 + 0.02 * (t % 10), 0.9, 0.6)
                _v(gl, grid[v][0], grid[v][1], zs[v])
        gl.glEnd()
        if pass_no == 0:
            # Only the left half is redrawn in the second pass.
            tris = [t for t in tris if grid[t[0]][0] < 32.0]


@scene(feature=FEATURE, width=96, height=64)
def depth_perspective(gl, glu, glut):
    """Perspective depth (non-linear in z): three squares at distances 2, 4, 8 intersected by a long receding slab."""
    _setup(gl, 96, 64)
    load_frustum(gl, -1.5, 1.5, -1.0, 1.0, 1.0, 10.0)
    for k, (dist, colour) in enumerate([(8.0, BLUE), (4.0, GREEN), (2.0, RED)]):
        # Square k covers x_ndc -0.9+0.6k .. -0.3+0.6k and y_ndc -0.6 .. 0.6 at distance dist.
        x0, x1 = (-0.9 + 0.6 * k) * 1.5 * dist, (-0.3 + 0.6 * k) * 1.5 * dist
        rectangle(gl, gl.GL_QUADS, x0, -0.6 * dist, x1, 0.6 * dist, colour, -dist)
    # The slab recedes from z=-1.5 to z=-9.5, rising, and passes through all three squares.
    gl.glBegin(gl.GL_QUADS)
    gl.glColor3f(1.0, 1.0, 0.0)
    gl.glVertex3f(-2.0, -0.5, -1.5)
    gl.glVertex3f(2.0, -0.5, -1.5)
    gl.glColor3f(1.0, 0.0, 1.0)
    gl.glVertex3f(6.0, 2.0, -9.5)
    gl.glVertex3f(-6.0, 2.0, -9.5)
    gl.glEnd()
