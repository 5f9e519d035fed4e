"""Submission order across primitive types: GL draws points, lines and triangles in the order they
were submitted, also when they gather in one batch (glColor between glBegin/glEnd pairs changes no
state, so nothing forces a flush between them). With the depth test off, the later primitive covers
the earlier one; with blending on, the order changes the blended colour.

Each cell draws a triangle (T), a 3-wide line (L) and a size-8 point (P) over one another in its
centre, in one of the six orders. Line width, point size and blending are set before the sequence.

softpipe builds wide lines and large points differently from llvmpipe: on these scenes 0.7% of the
pixels differ (5% on order_strips_loops_fans, mostly its lines); llvmpipe is the reference.
"""
from __future__ import annotations

from itertools import permutations

import numpy as np

from . import scene
from .common import enable_blend, setup_window, vertex_colour_arrays

FEATURE = "ordering"
W, H = 96, 64
ORDERS = ["".join(p) for p in permutations("TLP")]      # TLP, TPL, LTP, LPT, PTL, PLT
COLOURS = {"T": (0.1, 0.8, 0.2, 0.6), "L": (0.9, 0.1, 0.1, 0.6), "P": (0.2, 0.3, 1.0, 0.6)}


def _cell_origin(index):
    """The bottom-left corner of cell `index` in a 3 x 2 grid of 32 x 32 cells."""
    return 32.0 * (index % 3), 32.0 * (index // 3)


def _shape_vertices(kind, ox, oy):
    """The vertices of the cell's triangle, line or point around the centre (ox + 16, oy + 16)."""
    if kind == "T":
        return [(ox + 3.3, oy + 4.3), (ox + 29.3, oy + 6.3), (ox + 14.3, oy + 28.3)]
    if kind == "L":
        return [(ox + 2.5, oy + 16.5), (ox + 29.5, oy + 18.5)]
    return [(ox + 16.0, oy + 16.0)]


def _immediate(gl, kind, ox, oy):
    mode = {"T": gl.GL_TRIANGLES, "L": gl.GL_LINES, "P": gl.GL_POINTS}[kind]
    gl.glBegin(mode)
    gl.glColor4f(*COLOURS[kind])
    for x, y in _shape_vertices(kind, ox, oy):
        gl.glVertex2f(x, y)
    gl.glEnd()


def _prepare(gl, blended):
    setup_window(gl, W, H, (0.0, 0.0, 0.0, 1.0))
    gl.glLineWidth(3.0)
    gl.glPointSize(8.0)
    if blended:
        enable_blend(gl, gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)


def _immediate_orders(gl, blended):
    _prepare(gl, blended)
    for index, order in enumerate(ORDERS):
        ox, oy = _cell_origin(index)
        for kind in order:
            _immediate(gl, kind, ox, oy)


@scene(feature=FEATURE, width=64, height=32)
def order_line_then_triangle(gl, glu, glut):
    """The first report: red GL_LINES, then a green GL_TRIANGLES over them in the same batch (no state change between), depth test off: green wins where they overlap (left). At the right the triangle comes first and the red lines cross it."""
    setup_window(gl, 64, 32, (0.0, 0.0, 0.0, 1.0))
    for ox, parts in ((0.0, ("lines", "triangle")), (32.0, ("triangle", "lines"))):
        for part in parts:
            if part == "lines":
                gl.glBegin(gl.GL_LINES)
                gl.glColor3f(1.0, 0.0, 0.0)
                for y in (8.5, 16.5, 24.5):
                    gl.glVertex2f(ox + 1.5, y)
                    gl.glVertex2f(ox + 30.5, y)
                gl.glEnd()
            else:
                gl.glBegin(gl.GL_TRIANGLES)
                gl.glColor3f(0.0, 1.0, 0.0)
                gl.glVertex2f(ox + 4.3, 2.3)
                gl.glVertex2f(ox + 28.3, 2.3)
                gl.glVertex2f(ox + 16.3, 30.3)
                gl.glEnd()


@scene(feature=FEATURE, width=W, height=H)
def order_all_permutations_opaque(gl, glu, glut):
    """The six orders of triangle (green), 3-wide line (red) and size-8 point (blue), one per cell (TLP, TPL, LTP on the bottom row, LPT, PTL, PLT on top), immediate mode, one batch, depth test and blending off: the last-drawn shape is on top in each cell."""
    _immediate_orders(gl, blended=False)


@scene(feature=FEATURE, width=W, height=H)
def order_all_permutations_blended(gl, glu, glut):
    """The six orders as in order_all_permutations_opaque, with SRC_ALPHA/ONE_MINUS_SRC_ALPHA blending at alpha 0.6: where all three overlap the six cells show six different colours, each the blend in its submission order."""
    _immediate_orders(gl, blended=True)


@scene(feature=FEATURE, width=W, height=H)
def order_vertex_arrays(gl, glu, glut):
    """The six blended orders drawn from one interleaved set of vertex and colour arrays with glDrawArrays (bottom row) and glDrawElements (top row) per shape, no state change between the draws: each cell blends in its submission order."""
    _prepare(gl, blended=True)
    positions, colours, first = [], [], {}
    for index in range(6):
        ox, oy = _cell_origin(index)
        for kind in "TLP":
            first[index, kind] = len(positions)
            for x, y in _shape_vertices(kind, ox, oy):
                positions.append((x, y))
                colours.append(COLOURS[kind])
    counts = {"T": 3, "L": 2, "P": 1}
    modes = {"T": gl.GL_TRIANGLES, "L": gl.GL_LINES, "P": gl.GL_POINTS}
    with vertex_colour_arrays(gl, np.array(positions, dtype=np.float32), np.array(colours, dtype=np.float32)):
        for index, order in enumerate(ORDERS):
            for kind in order:
                start, count = first[index, kind], counts[kind]
                if index < 3:
                    gl.glDrawArrays(modes[kind], start, count)
                else:
                    indices = np.arange(start, start + count, dtype=np.uint16)
                    gl.glDrawElements(modes[kind], count, gl.GL_UNSIGNED_SHORT, indices)


@scene(feature=FEATURE, width=W, height=H)
def order_strips_loops_fans(gl, glu, glut):
    """Every primitive type interleaved in one batch, blended (SRC_ALPHA/ONE_MINUS_SRC_ALPHA, alpha 0.5): a triangle fan, then a line loop over it, a quad strip over that, a line strip, points, a polygon, GL_QUADS and a triangle strip, each overlapping the one before, so each overlap shows which came later."""
    _prepare(gl, blended=True)
    gl.glLineWidth(2.0)
    gl.glPointSize(5.0)
    steps = (
        (gl.GL_TRIANGLE_FAN, (0.9, 0.2, 0.2, 0.5), [(20.3, 40.3), (4.3, 30.3), (36.3, 30.3), (36.3, 60.3), (4.3, 60.3)]),
        (gl.GL_LINE_LOOP, (1.0, 1.0, 0.2, 0.5), [(8.5, 34.5), (44.5, 34.5), (44.5, 56.5), (8.5, 56.5)]),
        (gl.GL_QUAD_STRIP, (0.2, 0.4, 1.0, 0.5), [(30.3, 58.3), (30.3, 36.3), (50.3, 60.3), (50.3, 38.3), (66.3, 58.3), (66.3, 36.3)]),
        (gl.GL_LINE_STRIP, (1.0, 1.0, 1.0, 0.5), [(40.5, 30.5), (60.5, 62.5), (80.5, 30.5), (92.5, 62.5)]),
        (gl.GL_POINTS, (0.2, 1.0, 1.0, 0.5), [(54.0, 48.0), (62.0, 48.0), (70.0, 48.0), (78.0, 48.0)]),
        (gl.GL_POLYGON, (1.0, 0.3, 1.0, 0.5), [(66.3, 4.3), (92.3, 10.3), (90.3, 40.3), (70.3, 44.3), (60.3, 24.3)]),
        (gl.GL_QUADS, (0.3, 1.0, 0.3, 0.5), [(40.3, 2.3), (76.3, 2.3), (76.3, 26.3), (40.3, 26.3)]),
        (gl.GL_TRIANGLE_STRIP, (1.0, 0.6, 0.1, 0.5), [(4.3, 26.3), (4.3, 4.3), (24.3, 28.3), (24.3, 6.3), (52.3, 20.3), (52.3, 8.3)]),
    )
    for mode, colour, vertices in steps:
        gl.glBegin(mode)
        gl.glColor4f(*colour)
        for x, y in vertices:
            gl.glVertex2f(x, y)
        gl.glEnd()


@scene(feature=FEATURE, width=W, height=H)
def order_depth_lequal_equal_depth(gl, glu, glut):
    """With the depth test on (GL_LEQUAL) and every shape at the same depth, the six orders of triangle, line and point (opaque) still show the last one on top: equal depths pass, so submission order decides. Depth is compared too."""
    _prepare(gl, blended=False)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_LEQUAL)
    for index, order in enumerate(ORDERS):
        ox, oy = _cell_origin(index)
        for kind in order:
            _immediate(gl, kind, ox, oy)
