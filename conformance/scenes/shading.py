"""Shading: smooth against flat colour for every primitive type, the provoking vertex, exact ramps.

Window coordinates throughout (glOrtho(0, W, 0, H, -1, 1), identity modelview) unless a scene
loads its own projection. Every vertex of a flat-shaded primitive carries its own colour, so the
picture shows which vertex provoked: OpenGL takes the last vertex of each line segment, triangle
and quad (strips and fans included) and the first vertex of a GL_POLYGON.
"""
from __future__ import annotations

import numpy as np

from . import scene
from .common import (PALETTE, draw_palette, load_frustum, ramp_rectangle, setup_window,
                     vertex_colour_arrays)

FEATURE = "shading"

BACKGROUND = (0.1, 0.1, 0.1, 1.0)


def _smooth_and_flat(gl, mode, verts, dx, half_height, first_colour=0):
    """Draw `verts` smooth in the lower half, then flat in the upper half of a column."""
    gl.glShadeModel(gl.GL_SMOOTH)
    draw_palette(gl, mode, verts, first_colour, dx, 0.0)
    gl.glShadeModel(gl.GL_FLAT)
    draw_palette(gl, mode, verts, first_colour, dx, half_height)
    gl.glShadeModel(gl.GL_SMOOTH)


@scene(feature=FEATURE, width=96, height=64)
def shade_flat_lines(gl, glu, glut):
    """GL_LINES, LINE_STRIP, LINE_LOOP smooth (bottom) and flat (top): flat segments take their second vertex's colour."""
    setup_window(gl, 96, 64, BACKGROUND)
    lines = [(2.3, 2.2), (28.4, 6.3), (3.1, 10.2), (29.2, 14.7), (4.2, 28.6), (27.6, 18.1)]
    _smooth_and_flat(gl, gl.GL_LINES, lines, 0.0, 32.0)
    strip = [(2.2, 3.3), (28.6, 8.4), (3.4, 15.7), (29.1, 21.2), (5.5, 29.4)]
    _smooth_and_flat(gl, gl.GL_LINE_STRIP, strip, 32.0, 32.0, first_colour=4)
    loop = [(4.2, 3.3), (28.1, 5.4), (25.6, 28.7), (6.3, 26.2)]
    _smooth_and_flat(gl, gl.GL_LINE_LOOP, loop, 64.0, 32.0, first_colour=8)


@scene(feature=FEATURE, width=96, height=64)
def shade_flat_triangles(gl, glu, glut):
    """GL_TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN smooth (bottom) and flat (top): each flat triangle has its last vertex's colour."""
    setup_window(gl, 96, 64, BACKGROUND)
    tris = [(2.3, 2.2), (28.4, 4.3), (6.1, 14.2), (8.2, 16.6), (29.5, 12.4), (20.1, 29.3)]
    _smooth_and_flat(gl, gl.GL_TRIANGLES, tris, 0.0, 32.0)
    strip = [(2.2, 2.3), (3.4, 28.7), (10.3, 3.1), (12.4, 29.2), (19.6, 2.6), (21.2, 28.1),
             (29.3, 3.7), (29.6, 29.4)]
    _smooth_and_flat(gl, gl.GL_TRIANGLE_STRIP, strip, 32.0, 32.0, first_colour=2)
    fan = [(15.6, 15.3)]
    for k in range(7):
        a = 0.2 + k * 0.95
        fan.append((15.6 + 13.7 * float(np.cos(a)), 15.3 + 13.7 * float(np.sin(a))))
    _smooth_and_flat(gl, gl.GL_TRIANGLE_FAN, fan, 64.0, 32.0, first_colour=5)


@scene(feature=FEATURE, width=64, height=64)
def shade_flat_quads(gl, glu, glut):
    """GL_QUADS and GL_QUAD_STRIP smooth (bottom) and flat (top): each flat quad has the colour of its 4th vertex."""
    setup_window(gl, 64, 64, BACKGROUND)
    quads = [(2.2, 2.3), (14.6, 3.4), (15.1, 14.2), (3.3, 13.7),
             (16.4, 4.2), (29.6, 2.7), (28.3, 28.6), (18.2, 26.1),
             (2.4, 16.5), (13.7, 16.2), (14.1, 29.4), (3.2, 28.8)]
    _smooth_and_flat(gl, gl.GL_QUADS, quads, 0.0, 32.0)
    band = [(2.3, 2.2), (29.2, 3.3), (3.1, 10.4), (28.7, 11.6), (2.6, 19.3), (29.5, 20.1),
            (3.8, 29.4), (28.1, 28.7)]
    _smooth_and_flat(gl, gl.GL_QUAD_STRIP, band, 32.0, 32.0, first_colour=3)


@scene(feature=FEATURE, width=96, height=64)
def shade_flat_polygon_points(gl, glu, glut):
    """GL_POLYGON smooth (bottom) and flat (top, first vertex's colour: red, yellow, cyan); points look alike in both."""
    setup_window(gl, 96, 64, BACKGROUND)
    tri = [(2.2, 3.3), (27.4, 6.1), (10.3, 28.2)]
    _smooth_and_flat(gl, gl.GL_POLYGON, tri, 0.0, 32.0, first_colour=0)
    hexagon = [(15.5 + 13.2 * float(np.cos(a)), 15.4 + 13.2 * float(np.sin(a)))
               for a in np.linspace(0.3, 0.3 + 2 * np.pi, 6, endpoint=False)]
    _smooth_and_flat(gl, gl.GL_POLYGON, hexagon, 32.0, 32.0, first_colour=3)
    gl.glPointSize(4.0)
    pts = [(4.5 + 6.0 * k, 8.5 + 3.0 * k) for k in range(4)]
    _smooth_and_flat(gl, gl.GL_POINTS, pts, 64.0, 32.0, first_colour=6)
    quad = [(2.2, 22.2), (29.4, 21.7), (29.1, 29.6), (2.6, 29.3)]
    _smooth_and_flat(gl, gl.GL_POLYGON, quad, 64.0, 32.0, first_colour=5)
    gl.glPointSize(1.0)


@scene(feature=FEATURE, width=32, height=24)
def shade_ramp_8px(gl, glu, glut):
    """Smooth 0->1 ramps over exactly 8 pixels: red rows 16,48,80,112,143,175,207,239; green reversed; blue vertical."""
    setup_window(gl, 32, 24, (0.0, 0.0, 0.0, 1.0))
    # A quad from x=0 to 8, red 0 -> 1.
    ramp_rectangle(gl, 0.0, 0.0, 8.0, 4.0, (0.0, 0.0, 0.0), (1.0, 0.0, 0.0))
    # The same ramp built from two triangles at x = 8..16 (green 1 -> 0).
    gl.glBegin(gl.GL_TRIANGLES)
    for x, y, g in [(8, 0, 1), (16, 0, 0), (16, 4, 0), (8, 0, 1), (16, 4, 0), (8, 4, 1)]:
        gl.glColor3f(0.0, float(g), 0.0)
        gl.glVertex2f(float(x), float(y))
    gl.glEnd()
    # Vertical blue ramp over 8 rows at x = 16..20.
    gl.glBegin(gl.GL_QUADS)
    for x, y, b in [(16, 8, 0), (20, 8, 0), (20, 16, 1), (16, 16, 1)]:
        gl.glColor3f(0.0, 0.0, float(b))
        gl.glVertex2f(float(x), float(y))
    gl.glEnd()
    # A three-channel ramp with different end values: (0.25, 0.5, 0.75) -> (0.75, 0.0, 1.0).
    gl.glBegin(gl.GL_QUADS)
    for x, y, c in [(0, 8, (0.25, 0.5, 0.75)), (8, 8, (0.75, 0.0, 1.0)),
                    (8, 12, (0.75, 0.0, 1.0)), (0, 12, (0.25, 0.5, 0.75))]:
        gl.glColor3f(*c)
        gl.glVertex2f(float(x), float(y))
    gl.glEnd()
    # A ramp over 24 pixels with a horizontal line on top, line colours interpolated along x.
    gl.glBegin(gl.GL_QUADS)
    for x, y, c in [(0, 16, 0.0), (24, 16, 1.0), (24, 20, 1.0), (0, 20, 0.0)]:
        gl.glColor3f(c, c, c)
        gl.glVertex2f(float(x), float(y))
    gl.glEnd()
    gl.glBegin(gl.GL_LINES)
    gl.glColor3f(1.0, 0.0, 0.0)
    gl.glVertex2f(0.0, 22.5)
    gl.glColor3f(0.0, 0.0, 1.0)
    gl.glVertex2f(32.0, 22.5)
    gl.glEnd()


@scene(feature=FEATURE, width=64, height=32)
def shade_colour_clamp(gl, glu, glut):
    """Vertex colours outside [0,1] are clamped before interpolation: top ramps are plain 1->0 and 0->1, not saturating early."""
    setup_window(gl, 64, 32, BACKGROUND)
    # Lower band: reference ramp 1 -> 0 in red and 0 -> 1 in green.
    for y0, left, right in [(2.0, (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)),
                            # Upper band: the same ends written as 2.0 / -1.0 / 5.0.
                            (17.0, (2.0, -1.0, -0.5), (-3.0, 5.0, 0.0))]:
        ramp_rectangle(gl, 0.0, y0, 64.0, y0 + 13.0, left, right)
    # A line on top with an over-range double colour and alpha.
    gl.glBegin(gl.GL_LINES)
    gl.glColor4d(1.5, 0.5, -2.0, 3.0)
    gl.glVertex2f(0.0, 16.0)
    gl.glColor4d(-1.0, 0.5, 2.0, -1.0)
    gl.glVertex2f(64.0, 16.0)
    gl.glEnd()
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)


@scene(feature=FEATURE, width=96, height=64)
def shade_flat_arrays(gl, glu, glut):
    """Flat shading through glDrawArrays/glDrawElements: the provoking vertex is the last in index order, not in memory."""
    setup_window(gl, 96, 64, BACKGROUND)
    gl.glShadeModel(gl.GL_FLAT)
    pos = np.array([[2.3, 2.2], [29.4, 3.3], [15.6, 29.1], [3.1, 33.4], [28.7, 35.3], [16.2, 61.4]],
                   dtype=np.float32)
    col = np.array(PALETTE[:6], dtype=np.float32)
    with vertex_colour_arrays(gl, pos, col):
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, 6)                       # blue, cyan
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, pos + np.float32([32.0, 0.0]))
        gl.glDrawElements(gl.GL_TRIANGLES, 6, gl.GL_UNSIGNED_SHORT,
                          np.array([2, 0, 1, 5, 4, 3], dtype=np.uint16))   # green, yellow
        # A strip and a line strip through elements in scrambled order.
        grid = np.array([[66.1, 2.2], [66.4, 20.3], [78.2, 2.6], [78.6, 20.7], [93.4, 3.1],
                         [93.2, 20.2]], dtype=np.float32)
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, grid)
        gl.glDrawElements(gl.GL_TRIANGLE_STRIP, 6, gl.GL_UNSIGNED_BYTE,
                          np.array([0, 1, 2, 3, 4, 5], dtype=np.uint8))
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, grid + np.float32([0.0, 28.0]))
        gl.glDrawElements(gl.GL_QUADS, 4, gl.GL_UNSIGNED_INT,
                          np.array([0, 2, 3, 1], dtype=np.uint32))
        gl.glDrawElements(gl.GL_LINE_STRIP, 4, gl.GL_UNSIGNED_INT,
                          np.array([5, 3, 4, 2], dtype=np.uint32))
    gl.glShadeModel(gl.GL_SMOOTH)


@scene(feature=FEATURE, width=64, height=64)
def shade_perspective(gl, glu, glut):
    """A floor quad receding in perspective, red near -> blue far: colour is perspective-correct (red band is wide)."""
    setup_window(gl, 64, 64, BACKGROUND)
    load_frustum(gl, -1.0, 1.0, -1.0, 1.0, 1.0, 20.0)
    gl.glBegin(gl.GL_QUADS)
    gl.glColor3f(1.0, 0.0, 0.0)
    gl.glVertex3f(-1.2, -1.0, -1.2)
    gl.glVertex3f(1.2, -1.0, -1.2)
    gl.glColor3f(0.0, 0.0, 1.0)
    gl.glVertex3f(1.2, -1.0, -16.0)
    gl.glVertex3f(-1.2, -1.0, -16.0)
    gl.glEnd()
    # A tilted triangle above it with flat shading: one colour in spite of perspective.
    gl.glShadeModel(gl.GL_FLAT)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1.0, 1.0, 0.0)
    gl.glVertex3f(-0.8, 0.1, -1.5)
    gl.glColor3f(0.0, 1.0, 1.0)
    gl.glVertex3f(0.9, 0.2, -6.0)
    gl.glColor3f(0.0, 1.0, 0.0)
    gl.glVertex3f(-0.3, 0.9, -3.0)
    gl.glEnd()
    gl.glShadeModel(gl.GL_SMOOTH)
    # A smooth line receding in depth: white near, black far.
    gl.glBegin(gl.GL_LINES)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glVertex3f(0.95, -0.2, -1.1)
    gl.glColor3f(0.0, 0.0, 0.0)
    gl.glVertex3f(0.95, 0.9, -18.0)
    gl.glEnd()


@scene(feature=FEATURE, width=64, height=32)
def shade_alpha(gl, glu, glut):
    """Alpha is interpolated and written like any channel (no blending): the alpha plane ramps 0->1; clear alpha is 0.25."""
    setup_window(gl, 64, 32, (0.2, 0.3, 0.4, 0.25))
    gl.glBegin(gl.GL_QUADS)
    gl.glColor4f(1.0, 0.5, 0.0, 0.0)
    gl.glVertex2f(2.0, 2.0)
    gl.glColor4f(1.0, 0.5, 0.0, 1.0)
    gl.glVertex2f(62.0, 2.0)
    gl.glColor4f(0.0, 0.5, 1.0, 1.0)
    gl.glVertex2f(62.0, 14.0)
    gl.glColor4f(0.0, 0.5, 1.0, 0.0)
    gl.glVertex2f(2.0, 14.0)
    gl.glEnd()
    gl.glShadeModel(gl.GL_FLAT)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor4ub(255, 255, 255, 10)
    gl.glVertex2f(3.3, 17.2)
    gl.glColor4ub(255, 0, 0, 200)
    gl.glVertex2f(30.4, 18.1)
    gl.glColor4ub(0, 255, 0, 77)
    gl.glVertex2f(15.6, 30.2)
    gl.glEnd()
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor4f(1.0, 1.0, 1.0, 0.1)
    gl.glVertex2f(34.2, 17.3)
    gl.glColor4f(1.0, 1.0, 0.0, 0.6)
    gl.glVertex2f(61.6, 18.4)
    gl.glColor4f(1.0, 0.0, 1.0, 0.9)
    gl.glVertex2f(47.1, 30.6)
    gl.glEnd()


@scene(feature=FEATURE, width=64, height=64)
def shade_model_switch(gl, glu, glut):
    """glShadeModel toggled between primitives and queried; a flat line loop's closing segment and a flat fan of many colours."""
    setup_window(gl, 64, 64, BACKGROUND)
    gl.glGetIntegerv(gl.GL_SHADE_MODEL)
    gl.glShadeModel(gl.GL_FLAT)
    gl.glGetIntegerv(gl.GL_SHADE_MODEL)
    # A flat fan where every triangle shows a different provoking colour.
    fan = [(16.3, 16.2)]
    for k in range(9):
        a = k * 2 * np.pi / 8 + 0.1
        fan.append((16.3 + 14.6 * float(np.cos(a)), 16.2 + 14.6 * float(np.sin(a))))
    draw_palette(gl, gl.GL_TRIANGLE_FAN, fan, first_colour=0)
    gl.glShadeModel(gl.GL_SMOOTH)
    draw_palette(gl, gl.GL_TRIANGLE_FAN, fan, dx=32.0, first_colour=0)
    gl.glGetIntegerv(gl.GL_SHADE_MODEL)
    # Flat line loops: the closing segment (last -> first vertex) is provoked by the first vertex.
    gl.glShadeModel(gl.GL_FLAT)
    gl.glLineWidth(2.0)
    draw_palette(gl, gl.GL_LINE_LOOP, [(4.2, 36.3), (28.6, 36.7), (28.1, 60.4), (4.6, 60.2)], first_colour=1)
    gl.glLineWidth(1.0)
    draw_palette(gl, gl.GL_LINE_LOOP, [(36.3, 36.4), (60.2, 44.1), (40.7, 60.5)], first_colour=6)
    draw_palette(gl, gl.GL_LINE_LOOP, [(44.5, 40.5), (54.5, 46.5), (46.5, 54.5)], first_colour=9)
    gl.glShadeModel(gl.GL_SMOOTH)
