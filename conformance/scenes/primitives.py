"""Primitive assembly: the ten glBegin modes, incomplete primitives, vertex arrays, call forms.

Every scene draws in window coordinates (glOrtho(0, W, 0, H, -1, 1), identity modelview) on a dark
grey background, smooth shading, no depth test unless it says otherwise.
"""
from __future__ import annotations

import numpy as np

from . import scene
from .common import PALETTE, draw_palette, palette_colour, setup_window, vertex_colour_arrays

FEATURE = "primitives"

BACKGROUND = (0.12, 0.12, 0.12, 1.0)


@scene(feature=FEATURE, width=64, height=64)
def prim_points(gl, glu, glut):
    """GL_POINTS: four rows of coloured points, sizes 1, 2, 3 and 5, one colour per point."""
    setup_window(gl, 64, 64, BACKGROUND)
    for row, size in enumerate((1.0, 2.0, 3.0, 5.0)):
        gl.glPointSize(size)
        gl.glBegin(gl.GL_POINTS)
        for col in range(7):
            palette_colour(gl, row * 7 + col)
            gl.glVertex2f(5.3 + col * 9.0, 8.6 + row * 15.0)
        gl.glEnd()


@scene(feature=FEATURE, width=96, height=64)
def prim_lines_strip_loop(gl, glu, glut):
    """GL_LINES (left), GL_LINE_STRIP (middle), GL_LINE_LOOP (right): colour ramps along every segment."""
    setup_window(gl, 96, 64, BACKGROUND)
    # Independent segments in several directions.
    draw_palette(gl, gl.GL_LINES, [(3.2, 4.1), (27.7, 9.3), (4.4, 58.6), (28.1, 40.2),
                                   (15.5, 12.7), (15.5, 36.2), (6.1, 47.0), (26.3, 20.4),
                                   (29.2, 61.3), (2.3, 26.8)])
    # A zig-zag strip.
    draw_palette(gl, gl.GL_LINE_STRIP, [(34.1, 4.2), (60.3, 14.6), (35.2, 24.9), (60.8, 35.3),
                                        (34.6, 45.5), (61.2, 58.7)], first_colour=3)
    # A closed star (five-pointed loop) with a vertex colour each.
    cx, cy, r = 78.3, 31.9, 15.7
    star = []
    for k in range(5):
        a = np.pi / 2 + k * 4 * np.pi / 5
        star.append((cx + r * float(np.cos(a)), cy + r * float(np.sin(a))))
    draw_palette(gl, gl.GL_LINE_LOOP, star, first_colour=6)


@scene(feature=FEATURE, width=64, height=64)
def prim_triangles(gl, glu, glut):
    """GL_TRIANGLES: five separate triangles of both windings, one overlapping another, smooth colours."""
    setup_window(gl, 64, 64, BACKGROUND)
    tris = [
        [(2.3, 3.1), (28.6, 5.4), (12.2, 27.9)],          # counter-clockwise
        [(33.4, 4.2), (45.1, 29.3), (61.7, 2.8)],         # clockwise
        [(4.1, 34.6), (29.3, 36.2), (3.6, 61.1)],
        [(35.7, 33.3), (61.2, 45.4), (40.9, 61.8)],
        [(20.2, 20.6), (44.4, 24.1), (31.7, 43.9)],       # drawn last, over the others
    ]
    gl.glBegin(gl.GL_TRIANGLES)
    for t, tri in enumerate(tris):
        for v, (x, y) in enumerate(tri):
            palette_colour(gl, t * 3 + v)
            gl.glVertex2f(x, y)
    gl.glEnd()


@scene(feature=FEATURE, width=96, height=64)
def prim_triangle_strip_fan(gl, glu, glut):
    """GL_TRIANGLE_STRIP (left, a zig-zag ribbon of 6 triangles) and GL_TRIANGLE_FAN (right, a 7-triangle fan)."""
    setup_window(gl, 96, 64, BACKGROUND)
    strip = []
    for k in range(4):
        strip.append((4.3 + k * 12.1, 8.2 + k * 3.3))
        strip.append((9.6 + k * 11.7, 30.4 + k * 6.9))
    draw_palette(gl, gl.GL_TRIANGLE_STRIP, strip)
    fan = [(72.4, 30.3)]
    for k in range(8):
        a = -0.3 + k * 0.72
        fan.append((72.4 + 21.5 * float(np.cos(a)), 30.3 + 26.1 * float(np.sin(a))))
    draw_palette(gl, gl.GL_TRIANGLE_FAN, fan, first_colour=2)


@scene(feature=FEATURE, width=96, height=64)
def prim_quads_quad_strip(gl, glu, glut):
    """GL_QUADS (left, three quads, one non-rectangular) and GL_QUAD_STRIP (right, a bent band of 3 quads)."""
    setup_window(gl, 96, 64, BACKGROUND)
    quads = [(3.2, 3.4), (20.6, 4.1), (21.3, 19.7), (2.8, 21.2),
             (25.4, 6.2), (44.9, 2.3), (41.2, 27.7), (28.8, 22.1),
             (6.3, 30.2), (40.7, 33.9), (35.2, 60.4), (10.1, 55.8)]
    draw_palette(gl, gl.GL_QUADS, quads)
    band = [(52.3, 4.1), (70.2, 6.3), (50.8, 20.6), (75.7, 21.2),
            (55.3, 38.4), (88.4, 36.2), (51.1, 60.7), (92.6, 58.3)]
    draw_palette(gl, gl.GL_QUAD_STRIP, band, first_colour=4)


@scene(feature=FEATURE, width=96, height=64)
def prim_polygon(gl, glu, glut):
    """GL_POLYGON: a triangle, a convex pentagon and an 8-sided polygon, each vertex its own colour."""
    setup_window(gl, 96, 64, BACKGROUND)
    draw_palette(gl, gl.GL_POLYGON, [(3.3, 4.2), (26.7, 8.8), (10.4, 28.1)])
    pent = [(45.2 + 14.3 * float(np.cos(a)), 40.1 + 14.3 * float(np.sin(a)))
            for a in np.linspace(0.2, 0.2 + 2 * np.pi, 5, endpoint=False)]
    draw_palette(gl, gl.GL_POLYGON, pent, first_colour=3)
    octo = [(77.6 + 15.2 * float(np.cos(a)), 20.3 + 17.9 * float(np.sin(a)))
            for a in np.linspace(0.1, 0.1 + 2 * np.pi, 8, endpoint=False)]
    draw_palette(gl, gl.GL_POLYGON, octo, first_colour=1)


@scene(feature=FEATURE, width=128, height=96)
def prim_incomplete(gl, glu, glut):
    """Incomplete primitives drop leftovers: of 12 cells only the first five (triangle, -, quad, quad, line) show a shape."""
    setup_window(gl, 128, 96, BACKGROUND)
    # Each case lives in a 32x32 cell: (mode, vertices); only complete primitives may appear.
    cells = [
        # Five vertices for GL_TRIANGLES: one triangle, two vertices dropped.
        (gl.GL_TRIANGLES, [(2.2, 2.3), (28.7, 3.1), (15.2, 28.6), (20.1, 25.3), (29.4, 29.1)]),
        # Three vertices for GL_QUADS: nothing.
        (gl.GL_QUADS, [(2.2, 2.3), (28.7, 3.1), (15.2, 28.6)]),
        # Six vertices for GL_QUADS: one quad, two dropped.
        (gl.GL_QUADS, [(3.1, 3.3), (28.4, 4.4), (27.6, 27.2), (4.2, 28.7), (10.0, 10.0), (20.0, 12.0)]),
        # Five vertices for GL_QUAD_STRIP: one quad, the fifth dropped.
        (gl.GL_QUAD_STRIP, [(3.2, 4.1), (28.3, 3.3), (4.6, 27.4), (27.7, 28.8), (16.1, 16.2)]),
        # Three vertices for GL_LINES: one line.
        (gl.GL_LINES, [(2.4, 3.3), (29.1, 28.2), (3.7, 28.9)]),
        # Two vertices for GL_TRIANGLE_STRIP / GL_TRIANGLE_FAN, three for GL_QUAD_STRIP: nothing.
        (gl.GL_TRIANGLE_STRIP, [(2.2, 2.3), (28.7, 3.1)]),
        (gl.GL_TRIANGLE_FAN, [(2.2, 2.3), (28.7, 3.1)]),
        (gl.GL_QUAD_STRIP, [(2.2, 2.3), (28.7, 3.1), (15.2, 28.6)]),
        # Two vertices for GL_POLYGON, one for GL_LINE_STRIP and GL_LINE_LOOP: nothing.
        (gl.GL_POLYGON, [(2.2, 2.3), (28.7, 28.1)]),
        (gl.GL_LINE_STRIP, [(2.2, 2.3)]),
        (gl.GL_LINE_LOOP, [(28.7, 28.1)]),
        # No vertices at all.
        (gl.GL_POINTS, []),
    ]
    for index, (mode, verts) in enumerate(cells):
        ox, oy = (index % 4) * 32.0, (index // 4) * 32.0
        draw_palette(gl, mode, [(ox + x, oy + y) for x, y in verts], first_colour=index)


@scene(feature=FEATURE, width=96, height=64)
def prim_draw_arrays(gl, glu, glut):
    """glDrawArrays over float32 arrays: TRIANGLES from an offset, a strided TRIANGLE_STRIP, LINES, POINTS, ub colours."""
    setup_window(gl, 96, 64, BACKGROUND)
    # Tightly packed: 4 triangles, drawn from vertex 3 on (the first one is skipped), 7 vertices
    # requested so the last partial triangle is dropped.
    pos = np.array([[30, 60], [40, 60], [35, 50],                    # skipped
                    [2.3, 2.1], [20.4, 3.2], [10.8, 18.7],
                    [22.2, 4.6], [30.1, 22.3], [12.4, 21.2],
                    [3.1, 24.4], [14.2, 40.6], [2.6, 44.3],
                    [25.0, 30.0]], dtype=np.float32)
    col = np.array([PALETTE[i % len(PALETTE)] for i in range(len(pos))], dtype=np.float32)
    with vertex_colour_arrays(gl, pos, col):
        gl.glDrawArrays(gl.GL_TRIANGLES, 3, 10)
        # Strided: positions use 3 of every 4 floats (stride 16), colours 4 of every 5 (stride 20).
        spos = np.zeros((8, 4), dtype=np.float32)
        scol = np.zeros((8, 5), dtype=np.float32)
        for k in range(4):
            spos[2 * k] = (36.2 + k * 9.1, 4.3, 0.0, -99.0)
            spos[2 * k + 1] = (38.7 + k * 9.4, 28.6, 0.0, -99.0)
        for k in range(8):
            scol[k, :3] = PALETTE[(k + 5) % len(PALETTE)]
            scol[k, 3] = 1.0
            scol[k, 4] = -7.0
        gl.glVertexPointer(3, gl.GL_FLOAT, 16, spos)
        gl.glColorPointer(4, gl.GL_FLOAT, 20, scol)
        gl.glDrawArrays(gl.GL_TRIANGLE_STRIP, 0, 8)
        # Lines and points from one array, unsigned-byte colours.
        lpos = np.array([[36.3, 36.2], [92.4, 40.1], [38.2, 60.3], [90.6, 44.4],
                         [40.5, 50.5], [60.5, 50.5], [70.5, 52.5], [80.5, 56.5]], dtype=np.float32)
        lcol = np.array([[255, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255], [255, 255, 0, 255],
                         [255, 0, 255, 255], [0, 255, 255, 255], [255, 128, 0, 255],
                         [255, 255, 255, 255]], dtype=np.uint8)
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, lpos)
        gl.glColorPointer(4, gl.GL_UNSIGNED_BYTE, 0, lcol)
        gl.glDrawArrays(gl.GL_LINES, 0, 4)
        gl.glPointSize(3.0)
        gl.glDrawArrays(gl.GL_POINTS, 4, 4)
        gl.glPointSize(1.0)


@scene(feature=FEATURE, width=96, height=64)
def prim_draw_elements(gl, glu, glut):
    """glDrawElements with GL_UNSIGNED_BYTE (left), SHORT (middle), INT (right) indices over a shared 4x4 grid."""
    setup_window(gl, 96, 64, BACKGROUND)
    rng = np.random.default_rng(11)
    grid = np.array([(x * 9.3 + 1.7, y * 19.1 + 2.4) for y in range(4) for x in range(4)],
                    dtype=np.float32)
    colours = rng.uniform(0.0, 1.0, size=(16, 3)).astype(np.float32)
    with vertex_colour_arrays(gl, colours=colours):
        # Left: a triangle list over the grid, unsigned byte indices, some vertices shared.
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, grid)
        tri_idx = []
        for y in range(3):
            for x in range(3):
                if (x + y) % 2 == 0:
                    a, b, c, d = y * 4 + x, y * 4 + x + 1, (y + 1) * 4 + x + 1, (y + 1) * 4 + x
                    tri_idx += [a, b, c, a, c, d]
        gl.glDrawElements(gl.GL_TRIANGLES, len(tri_idx), gl.GL_UNSIGNED_BYTE,
                          np.array(tri_idx, dtype=np.uint8))
        # Middle: the same grid moved right, one triangle strip per row pair, unsigned short indices.
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, grid + np.float32([32.0, 0.0]))
        strip = [4, 0, 5, 1, 6, 2, 7, 3]
        gl.glDrawElements(gl.GL_TRIANGLE_STRIP, len(strip), gl.GL_UNSIGNED_SHORT,
                          np.array(strip, dtype=np.uint16))
        strip = [12, 8, 13, 9, 14, 10, 15, 11]
        gl.glDrawElements(gl.GL_TRIANGLE_STRIP, len(strip), gl.GL_UNSIGNED_SHORT,
                          np.array(strip, dtype=np.uint16))
        # Right: lines and quads with unsigned int indices, out of order and repeated.
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, grid + np.float32([64.0, 0.0]))
        quads = [0, 1, 5, 4, 10, 11, 15, 14]
        gl.glDrawElements(gl.GL_QUADS, len(quads), gl.GL_UNSIGNED_INT, np.array(quads, dtype=np.uint32))
        lines = [3, 12, 8, 2, 6, 9, 9, 7]
        gl.glDrawElements(gl.GL_LINES, len(lines), gl.GL_UNSIGNED_INT, np.array(lines, dtype=np.uint32))


@scene(feature=FEATURE, width=96, height=64)
def prim_array_element(gl, glu, glut):
    """glArrayElement inside glBegin/glEnd, mixed with glVertex; the last array colour stays current (yellow triangle)."""
    setup_window(gl, 96, 64, BACKGROUND)
    pos = np.array([[3.2, 3.3], [28.6, 4.1], [15.4, 29.7],
                    [34.1, 4.2], [60.3, 8.7], [40.6, 30.2], [58.2, 28.3],
                    [66.6, 60.4], [92.1, 34.2]], dtype=np.float32)
    col = np.array([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1],
                    [1, 0, 1, 1], [0, 1, 1, 1], [1, 1, 1, 1], [1, 0.5, 0, 1],
                    [0.25, 0.5, 1, 1], [1, 1, 0, 1]], dtype=np.float32)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, pos)
    gl.glColorPointer(4, gl.GL_FLOAT, 0, col)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glBegin(gl.GL_TRIANGLES)
    for i in (0, 1, 2):
        gl.glArrayElement(i)
    gl.glEnd()
    gl.glBegin(gl.GL_QUAD_STRIP)
    for i in (3, 4, 5, 6):
        gl.glArrayElement(i)
    gl.glEnd()
    # Mixed: two array elements and one explicit vertex (which takes the current colour, i.e. the
    # colour of the last array element).
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glArrayElement(7)
    gl.glArrayElement(8)
    gl.glVertex2f(70.3, 32.1)
    gl.glEnd()
    # Colour array only: glArrayElement sets the colour without emitting a vertex.
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glArrayElement(1)
    gl.glVertex2f(6.2, 36.3)
    gl.glArrayElement(2)
    gl.glVertex2f(30.4, 40.2)
    gl.glArrayElement(8)
    gl.glVertex2f(14.3, 60.1)
    gl.glEnd()
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    # After the arrays are off, a triangle with no glColor uses the last colour set (yellow).
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex2f(36.2, 40.3)
    gl.glVertex2f(60.1, 38.2)
    gl.glVertex2f(48.7, 61.4)
    gl.glEnd()
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)


@scene(feature=FEATURE, width=128, height=96)
def prim_vertex_color_forms(gl, glu, glut):
    """Every glVertex{2,3,4}{f,d}[v] and glColor{3,4}{f,d,ub}[v] form: 12 equal smooth triangles in a 4x3 grid."""
    setup_window(gl, 128, 96, BACKGROUND)
    r, g, b = 0.8, 0.2, 0.6
    ub = (204, 51, 153)
    colour_forms = [
        lambda: gl.glColor3f(r, g, b), lambda: gl.glColor4f(g, b, r, 1.0),
        lambda: gl.glColor3d(b, r, g), lambda: gl.glColor4d(r, b, g, 1.0),
        lambda: gl.glColor3ub(*ub), lambda: gl.glColor4ub(ub[1], ub[2], ub[0], 255),
        lambda: gl.glColor3fv([r, g, b]), lambda: gl.glColor4fv(np.array([g, b, r, 1.0], np.float32)),
        lambda: gl.glColor3dv([b, r, g]), lambda: gl.glColor4dv(np.array([r, b, g, 1.0], np.float64)),
        lambda: gl.glColor3ubv(np.array(ub, np.uint8)), lambda: gl.glColor4ubv([ub[1], ub[2], ub[0], 255]),
    ]
    vertex_forms = [
        lambda x, y: gl.glVertex2f(x, y), lambda x, y: gl.glVertex2d(x, y),
        lambda x, y: gl.glVertex3f(x, y, 0.25), lambda x, y: gl.glVertex3d(x, y, -0.25),
        lambda x, y: gl.glVertex4f(x, y, 0.0, 1.0), lambda x, y: gl.glVertex4d(x, y, 0.5, 1.0),
        lambda x, y: gl.glVertex2fv([x, y]), lambda x, y: gl.glVertex2dv(np.array([x, y], np.float64)),
        lambda x, y: gl.glVertex3fv(np.array([x, y, 0.0], np.float32)), lambda x, y: gl.glVertex3dv([x, y, 0.0]),
        lambda x, y: gl.glVertex4fv([x, y, 0.0, 1.0]), lambda x, y: gl.glVertex4dv([x, y, 0.0, 1.0]),
    ]
    for k in range(12):
        ox, oy = (k % 4) * 32.0, (k // 4) * 32.0
        gl.glBegin(gl.GL_TRIANGLES)
        for v, (x, y) in enumerate([(2.3, 2.6), (29.4, 6.2), (12.8, 29.1)]):
            if v == 0:
                colour_forms[k]()
            elif v == 1:
                colour_forms[(k + 5) % 12]()
            else:
                colour_forms[(k + 7) % 12]()
            vertex_forms[k](ox + x, oy + y)
        gl.glEnd()
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)


def _homogeneous(gl, mode, vertices, vertex4=None):
    """glBegin(mode) of ((x, y), colour index, w) vertices, each sent as vertex4(x*w, y*w, 0, w) (glVertex4f)."""
    vertex4 = vertex4 or gl.glVertex4f
    gl.glBegin(mode)
    for (x, y), c, w in vertices:
        palette_colour(gl, c)
        vertex4(x * w, y * w, 0.0, w)
    gl.glEnd()


@scene(feature=FEATURE, width=96, height=64)
def prim_vertex_w(gl, glu, glut):
    """Vertices with w != 1 via glVertex4f: same places as w=1, but colour varies perspective-correctly (non-linear ramp)."""
    setup_window(gl, 96, 64, BACKGROUND)
    # Left: a quad with w = 1 everywhere (linear ramp).
    _homogeneous(gl, gl.GL_QUADS, [((2.0, 4.0), 0, 1.0), ((46.0, 4.0), 1, 1.0), ((46.0, 28.0), 1, 1.0),
                                   ((2.0, 28.0), 0, 1.0)])
    # Below it the same quad with w = 0.25 on the left and 4 on the right: the ramp bends.
    _homogeneous(gl, gl.GL_QUADS, [((2.0, 34.0), 0, 0.25), ((46.0, 34.0), 1, 4.0), ((46.0, 60.0), 1, 4.0),
                                   ((2.0, 60.0), 0, 0.25)])
    # Right: a triangle whose three vertices carry w = 0.5, 2 and 3, and lines and points with w.
    _homogeneous(gl, gl.GL_TRIANGLES, [((50.3, 3.2), 2, 0.5), ((93.1, 10.4), 3, 2.0), ((60.2, 40.6), 4, 3.0)])
    _homogeneous(gl, gl.GL_LINES, [((52.2, 50.3), 5, 0.2), ((94.1, 44.2), 6, 5.0),
                                   ((52.4, 60.6), 0, 8.0), ((94.5, 56.7), 1, 0.125)])
    gl.glPointSize(3.0)
    _homogeneous(gl, gl.GL_POINTS, [((80.5, 30.5), 8, 2.5), ((88.5, 30.5), 7, 0.1)], gl.glVertex4d)
