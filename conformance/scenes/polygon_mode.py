"""glPolygonMode per face (GL_FILL, GL_LINE, GL_POINT) with edge flags: faces of both windings
under glFrontFace, with and without culling; glEdgeFlag, glEdgeFlagv and edge flag arrays hiding
the inner edges of meshes; flat and smooth shading; wide lines and large points; polygon offset
on the lines' side (hidden-line drawing); polygons clipped by the frustum and by a user plane.
"""
from __future__ import annotations

import math

import numpy as np

from . import scene
from .common import PALETTE, clear, load_frustum, set_depth_test, setup_window
from .lighting import _light, camera, draw_sphere_immediate

FEATURE = "polygon_mode"
BACKGROUND = (0.1, 0.1, 0.15, 1.0)


def _shapes(gl, dx=0.0, dy=0.0, s=1.0):
    """A counter-clockwise and a clockwise triangle, a quad and a pentagon (GL_POLYGON), smooth
    palette colours, in a 64 x 64 window space moved by (dx, dy) and scaled by s."""
    def v(i, x, y):
        gl.glColor3f(*PALETTE[i % len(PALETTE)])
        gl.glVertex2f(dx + s * x, dy + s * y)
    gl.glBegin(gl.GL_TRIANGLES)
    for i, (x, y) in enumerate(((3.5, 3.2), (28.3, 5.1), (10.2, 27.6))):       # CCW
        v(i, x, y)
    for i, (x, y) in enumerate(((34.4, 4.3), (40.1, 28.7), (60.6, 6.2))):      # CW
        v(i + 3, x, y)
    gl.glEnd()
    gl.glBegin(gl.GL_QUADS)
    for i, (x, y) in enumerate(((4.3, 35.5), (27.7, 33.2), (29.5, 60.4), (6.1, 57.8))):
        v(i + 6, x, y)
    gl.glEnd()
    gl.glBegin(gl.GL_POLYGON)                                                   # CW
    for i, a in enumerate(range(5)):
        angle = -2 * math.pi * a / 5 + 0.3
        v(i + 2, 47.0 + 13.0 * math.cos(angle), 47.0 + 13.0 * math.sin(angle))
    gl.glEnd()


@scene(feature=FEATURE, width=64, height=64)
def polygon_mode_front_line_back_fill(gl, glu, glut):
    """Front faces (GL_CCW) as lines, back faces filled: two triangles of opposite winding, a CCW quad and a CW pentagon, smooth colours."""
    setup_window(gl, 64, 64, BACKGROUND)
    gl.glPolygonMode(gl.GL_FRONT, gl.GL_LINE)
    _shapes(gl)


@scene(feature=FEATURE, width=64, height=64)
def polygon_mode_front_point_back_line_cw(gl, glu, glut):
    """glFrontFace(GL_CW): front faces as points, back faces as lines, over the same shapes."""
    setup_window(gl, 64, 64, BACKGROUND)
    gl.glFrontFace(gl.GL_CW)
    gl.glPolygonMode(gl.GL_FRONT, gl.GL_POINT)
    gl.glPolygonMode(gl.GL_BACK, gl.GL_LINE)
    _shapes(gl)


@scene(feature=FEATURE, width=64, height=64)
def polygon_mode_front_fill_back_point(gl, glu, glut):
    """Front faces filled, back faces as points of size 3, through a single glPolygonMode(GL_BACK) call."""
    setup_window(gl, 64, 64, BACKGROUND)
    gl.glPointSize(3.0)
    gl.glPolygonMode(gl.GL_BACK, gl.GL_POINT)
    _shapes(gl)


@scene(feature=FEATURE, width=128, height=64)
def polygon_mode_line_with_culling(gl, glu, glut):
    """GL_LINE on both faces with GL_CULL_FACE: back faces culled (left half), then front faces culled under glFrontFace(GL_CW) (right half, scaled); GL_FRONT_AND_BACK culls all of a last, overlapping set."""
    setup_window(gl, 128, 64, BACKGROUND)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glEnable(gl.GL_CULL_FACE)
    _shapes(gl)
    gl.glFrontFace(gl.GL_CW)
    gl.glCullFace(gl.GL_FRONT)
    _shapes(gl, dx=64.0)
    gl.glCullFace(gl.GL_FRONT_AND_BACK)
    _shapes(gl, dx=70.0, dy=3.0, s=0.8)


@scene(feature=FEATURE, width=64, height=32)
def polygon_mode_zero_area_triangles(gl, glu, glut):
    """Zero-area triangles in GL_LINE and GL_POINT mode: drawn without culling (in the back face's mode under GL_CCW), dropped by glCullFace(GL_BACK) (counted as back faces) but kept by glCullFace(GL_FRONT)."""
    setup_window(gl, 64, 32, BACKGROUND)
    gl.glPointSize(3.0)

    def degenerate(y, mode):
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, mode)
        gl.glBegin(gl.GL_TRIANGLES)
        for x0 in (2.5, 22.5, 42.5):
            gl.glColor3f(1.0, 0.3, 0.1)
            gl.glVertex2f(x0, y)
            gl.glColor3f(0.2, 1.0, 0.3)
            gl.glVertex2f(x0 + 17.0, y + 3.0)
            gl.glColor3f(0.3, 0.4, 1.0)
            gl.glVertex2f(x0 + 8.5, y + 1.5)
        gl.glEnd()
    degenerate(2.5, gl.GL_LINE)
    degenerate(8.5, gl.GL_POINT)
    gl.glEnable(gl.GL_CULL_FACE)
    degenerate(14.5, gl.GL_LINE)
    gl.glCullFace(gl.GL_FRONT)
    degenerate(20.5, gl.GL_LINE)
    degenerate(26.5, gl.GL_POINT)


def _grid_mesh(gl, n, x0, y0, size, with_flags):
    """An n x n grid of GL_TRIANGLES (two per cell) whose inner edges have their edge flag off
    (glEdgeFlag before each vertex), so LINE mode shows only the outline of the whole grid."""
    step = size / n
    gl.glBegin(gl.GL_TRIANGLES)
    for j in range(n):
        for i in range(n):
            a = (x0 + i * step, y0 + j * step)
            b = (a[0] + step, a[1])
            c = (a[0] + step, a[1] + step)
            d = (a[0], a[1] + step)
            # triangle (a, b, c): a-b outer on the bottom row, b-c outer on the right column
            for k, (p, flag) in enumerate(((a, j == 0), (b, i == n - 1), (c, False))):
                if with_flags:
                    gl.glEdgeFlag(gl.GL_TRUE if flag else gl.GL_FALSE)
                gl.glColor3f(*PALETTE[(i + j + k) % len(PALETTE)])
                gl.glVertex2f(*p)
            # triangle (a, c, d): c-d outer on the top row, d-a outer on the left column
            for k, (p, flag) in enumerate(((a, False), (c, j == n - 1), (d, i == 0))):
                if with_flags:
                    gl.glEdgeFlagv([1 if flag else 0])
                gl.glColor3f(*PALETTE[(i + j + k + 1) % len(PALETTE)])
                gl.glVertex2f(*p)
    gl.glEnd()
    gl.glEdgeFlag(gl.GL_TRUE)


@scene(feature=FEATURE, width=96, height=64)
def polygon_mode_edge_flags_hide_inner_edges(gl, glu, glut):
    """Edge flags: a triangle grid with every inner edge flagged off shows only its outline in GL_LINE (left) and the same grid without flags all its edges (middle); a GL_POLYGON and a GL_QUADS quad with one flag off each, a strip and a fan with flags off (Mesa honours them there too, right); GL_POINT mode drops the corners whose flag is off."""
    setup_window(gl, 96, 64, BACKGROUND)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    _grid_mesh(gl, 3, 2.5, 2.5, 27.0, True)
    _grid_mesh(gl, 3, 34.5, 2.5, 27.0, False)
    gl.glBegin(gl.GL_POLYGON)
    for k, ((x, y), flag) in enumerate((((66.5, 3.5), 1), ((93.5, 4.5), 0), ((92.5, 28.5), 1),
                                        ((79.5, 31.5), 1), ((65.5, 25.5), 1))):
        gl.glEdgeFlag(flag)
        gl.glColor3f(*PALETTE[k])
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glBegin(gl.GL_QUADS)
    for k, ((x, y), flag) in enumerate((((3.5, 35.5), 1), ((28.5, 36.5), 1), ((27.5, 61.5), 0),
                                        ((4.5, 60.5), 1))):
        gl.glEdgeFlag(flag)
        gl.glColor3f(*PALETTE[k + 4])
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glBegin(gl.GL_TRIANGLE_STRIP)
    for k, (x, y) in enumerate(((34.5, 36.5), (35.5, 60.5), (46.5, 37.5), (47.5, 61.5), (58.5, 36.5))):
        gl.glEdgeFlag(k % 2)
        gl.glColor3f(*PALETTE[k + 2])
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glBegin(gl.GL_TRIANGLE_FAN)
    for k, (x, y) in enumerate(((78.5, 48.5), (93.5, 38.5), (93.5, 60.5), (72.5, 61.5), (64.5, 42.5))):
        gl.glEdgeFlag(0 if k == 2 else 1)
        gl.glColor3f(*PALETTE[k + 5])
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glEdgeFlag(1)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_POINT)
    gl.glPointSize(3.0)
    gl.glBegin(gl.GL_QUADS)
    for k, ((x, y), flag) in enumerate((((66.5, 34.5), 1), ((76.5, 34.5), 0), ((76.5, 44.5), 1),
                                        ((66.5, 44.5), 0))):
        gl.glEdgeFlag(flag)
        gl.glColor3f(1.0, 1.0, 0.2 * k)
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glEdgeFlag(1)


@scene(feature=FEATURE, width=64, height=64)
def polygon_mode_edge_flags_with_arrays(gl, glu, glut):
    """Without an edge flag array, glDrawArrays and glDrawElements (GL_QUADS) in GL_LINE mode draw every edge even after glEdgeFlag(GL_FALSE), while a glBegin/glEnd block of glArrayElement then takes the current flag (no edge), and glArrayElement with glEdgeFlag inside glBegin/glEnd hides one edge. (llvmpipe reads GL_EDGE_FLAG_ARRAY wrongly: tests/test_mesa_deviations.py.)"""
    setup_window(gl, 64, 64, BACKGROUND)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    positions = np.array([[3.5, 3.5], [28.5, 4.5], [14.5, 28.5], [34.5, 4.5], [60.5, 3.5], [47.5, 28.5],
                          [4.5, 35.5], [28.5, 34.5], [29.5, 60.5], [3.5, 59.5],
                          [36.5, 36.5], [60.5, 35.5], [61.5, 60.5], [48.5, 50.5], [35.5, 58.5]],
                         dtype=np.float32)
    colours = np.array([PALETTE[i % len(PALETTE)] for i in range(len(positions))], dtype=np.float32)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, positions)
    gl.glColorPointer(3, gl.GL_FLOAT, 0, colours)
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
    gl.glEdgeFlag(gl.GL_FALSE)
    gl.glDrawArrays(gl.GL_TRIANGLES, 3, 3)
    gl.glDrawElements(gl.GL_QUADS, 4, gl.GL_UNSIGNED_INT, np.array([6, 7, 8, 9], dtype=np.uint32))
    gl.glBegin(gl.GL_TRIANGLES)
    for i in (0, 4, 13):
        gl.glArrayElement(i)
    gl.glEnd()
    gl.glEdgeFlag(gl.GL_TRUE)
    gl.glBegin(gl.GL_POLYGON)
    for i in range(10, 15):
        gl.glEdgeFlag(i != 12)
        gl.glArrayElement(i)
    gl.glEnd()
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glGetBooleanv(gl.GL_EDGE_FLAG)
    gl.glEdgeFlag(1)


@scene(feature=FEATURE, width=128, height=64)
def polygon_mode_flat_shading(gl, glu, glut):
    """Flat shading in GL_LINE (left) and GL_POINT (right, size 3): every edge and corner of a primitive takes its provoking vertex's colour (the last; the first of a GL_POLYGON)."""
    setup_window(gl, 128, 64, BACKGROUND, flat=True)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    _shapes(gl)
    gl.glPointSize(3.0)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_POINT)
    _shapes(gl, dx=64.0)


@scene(feature=FEATURE, width=64, height=64)
def polygon_mode_wide_lines_large_points(gl, glu, glut):
    """GL_LINE with glLineWidth(4) on front faces and GL_POINT with glPointSize(6) on back faces, at subpixel positions."""
    setup_window(gl, 64, 64, BACKGROUND)
    gl.glLineWidth(4.0)
    gl.glPointSize(6.0)
    gl.glPolygonMode(gl.GL_FRONT, gl.GL_LINE)
    gl.glPolygonMode(gl.GL_BACK, gl.GL_POINT)
    _shapes(gl, dx=0.37, dy=0.21)


@scene(feature=FEATURE, width=96, height=64)
def polygon_mode_hidden_lines_by_offset(gl, glu, glut):
    """Hidden-line drawing of a sphere: filled in the background colour with depth test, then drawn again in GL_LINE with GL_POLYGON_OFFSET_LINE pulling the lines towards the eye (glPolygonOffset(-1, -2)); a second sphere's lines without offset for comparison."""
    camera(gl, glu, 96, 64)
    gl.glShadeModel(gl.GL_SMOOTH)
    for dx, offset in ((-1.2, True), (1.2, False)):
        gl.glPushMatrix()
        gl.glTranslatef(dx, 0.0, 0.0)
        gl.glRotatef(25.0, 1.0, 0.0, 0.0)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
        gl.glColor3f(0.05, 0.05, 0.1)
        draw_sphere_immediate(gl, math.pi / 8)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        if offset:
            gl.glEnable(gl.GL_POLYGON_OFFSET_LINE)
            gl.glPolygonOffset(-1.0, -2.0)
        gl.glColor3f(1.0, 0.9, 0.3)
        draw_sphere_immediate(gl, math.pi / 8)
        gl.glDisable(gl.GL_POLYGON_OFFSET_LINE)
        gl.glPopMatrix()


@scene(feature=FEATURE, width=96, height=64)
def polygon_mode_points_offset(gl, glu, glut):
    """GL_POINT faces with GL_POLYGON_OFFSET_POINT (factor and units) over a depth-tested, tilted filled quad at the same depth; front faces filled with GL_POLYGON_OFFSET_FILL left off."""
    setup_window(gl, 96, 64, BACKGROUND, depth_test=True, depth_func=gl.GL_LESS)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0.0, 96.0, 0.0, 64.0, -50.0, 50.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glPointSize(3.0)

    def tilted_grid(colour):
        gl.glColor3f(*colour)
        gl.glBegin(gl.GL_QUADS)
        for j in range(4):
            for i in range(6):
                for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)):
                    x, y = 4.5 + 14.7 * (i + di), 4.5 + 14.1 * (j + dj)
                    gl.glVertex3f(x, y, 0.3 * x - 0.45 * y)
        gl.glEnd()
    tilted_grid((0.3, 0.3, 0.6))
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_POINT)
    gl.glEnable(gl.GL_POLYGON_OFFSET_POINT)
    gl.glPolygonOffset(-1.5, -4.0)
    tilted_grid((1.0, 1.0, 0.4))


@scene(feature=FEATURE, width=80, height=80)
def polygon_mode_clipped_polygons(gl, glu, glut):
    """GL_LINE polygons cut by the frustum (no edge along the cut) and by a user plane (an edge along the cut), smooth colours, perspective."""
    gl.glViewport(0, 0, 80, 80)
    clear(gl, BACKGROUND)
    load_frustum(gl, near=1.0, far=10.0)
    set_depth_test(gl, False)
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glClipPlane(gl.GL_CLIP_PLANE0, (-1.0, -0.3, 0.0, 0.9))
    gl.glEnable(gl.GL_CLIP_PLANE0)
    gl.glBegin(gl.GL_TRIANGLES)
    for (x, y, z), c in (((-5.0, -1.0, -3.0), (1, 0, 0)), ((0.5, -2.5, -3.0), (0, 1, 0)),
                         ((-1.0, 2.0, -0.5), (0, 0, 1))):
        gl.glColor3f(*c)
        gl.glVertex3f(x, y, z)
    gl.glEnd()
    gl.glBegin(gl.GL_QUADS)
    for (x, y, z), c in (((-2.0, -2.0, -4.0), (1, 1, 0)), ((3.0, -2.0, -4.0), (1, 0, 1)),
                         ((3.0, 1.5, -4.0), (0, 1, 1)), ((-2.0, 1.5, -4.0), (1, 1, 1))):
        gl.glColor3f(*c)
        gl.glVertex3f(x, y, z)
    gl.glEnd()
    gl.glDisable(gl.GL_CLIP_PLANE0)
    gl.glBegin(gl.GL_POLYGON)
    for k in range(6):
        angle = 2 * math.pi * k / 6
        gl.glColor3f(*PALETTE[k])
        gl.glVertex3f(1.5 + 2.5 * math.cos(angle), 1.5 + 2.5 * math.sin(angle), -2.5)
    gl.glEnd()


@scene(feature=FEATURE, width=96, height=64)
def polygon_mode_lit_sphere_two_sided(gl, glu, glut):
    """A lit sphere of quads, opened by a user plane, with two-sided lighting: front faces as lines, back faces (seen inside) filled with the back material."""
    camera(gl, glu, 96, 64)
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_TRUE)
    _light(gl, 0, (1.0, 1.0, 1.0, 0.0))
    gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, [0.9, 0.3, 0.2, 1.0])
    gl.glClipPlane(gl.GL_CLIP_PLANE0, (0.0, 0.0, -1.0, 0.3))
    gl.glEnable(gl.GL_CLIP_PLANE0)
    gl.glPolygonMode(gl.GL_FRONT, gl.GL_LINE)
    gl.glRotatef(35.0, 1.0, 1.0, 0.0)
    gl.glScalef(1.5, 1.5, 1.5)
    draw_sphere_immediate(gl, math.pi / 12)


@scene(feature=FEATURE, width=16, height=16)
def polygon_mode_queries_and_errors(gl, glu, glut):
    """GL_POLYGON_MODE, GL_CULL_FACE_MODE, GL_FRONT_FACE, the offsets and GL_EDGE_FLAG read back; glEdgeFlag(2) reads as GL_FALSE; bad enums for glPolygonMode, glCullFace and glFrontFace; calls inside glBegin/glEnd; glEdgeFlag and glEdgeFlagv with arguments of the wrong type."""
    clear(gl, BACKGROUND)
    gl.glPolygonMode(gl.GL_FRONT, gl.GL_LINE)
    gl.glGetIntegerv(gl.GL_POLYGON_MODE)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_POINT)
    gl.glGetIntegerv(gl.GL_POLYGON_MODE)
    gl.glPolygonMode(gl.GL_BACK, gl.GL_FILL)
    gl.glGetIntegerv(gl.GL_POLYGON_MODE)
    gl.glPolygonMode(gl.GL_FRONT, gl.GL_FRONT)
    gl.glGetError()
    gl.glPolygonMode(gl.GL_LEFT, gl.GL_LINE)
    gl.glGetError()
    gl.glGetIntegerv(gl.GL_POLYGON_MODE)
    gl.glCullFace(gl.GL_FRONT_AND_BACK)
    gl.glGetIntegerv(gl.GL_CULL_FACE_MODE)
    gl.glCullFace(gl.GL_LINE)
    gl.glGetError()
    gl.glFrontFace(gl.GL_CW)
    gl.glGetIntegerv(gl.GL_FRONT_FACE)
    gl.glFrontFace(gl.GL_FRONT)
    gl.glGetError()
    gl.glPolygonOffset(1.5, -2.25)
    gl.glGetFloatv(gl.GL_POLYGON_OFFSET_FACTOR)
    gl.glGetFloatv(gl.GL_POLYGON_OFFSET_UNITS)
    gl.glEdgeFlag(gl.GL_FALSE)
    gl.glGetBooleanv(gl.GL_EDGE_FLAG)
    gl.glEdgeFlag(2)
    gl.glGetIntegerv(gl.GL_EDGE_FLAG)
    gl.glEdgeFlag(True)
    gl.glGetIntegerv(gl.GL_EDGE_FLAG)
    gl.glEdgeFlagv([0])
    gl.glGetIntegerv(gl.GL_EDGE_FLAG)
    gl.glEdgeFlag(0.5)
    gl.glEdgeFlag(None)
    gl.glEdgeFlagv(1)
    gl.glEdgeFlagv([1, 1])
    gl.glGetIntegerv(gl.GL_EDGE_FLAG)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glEdgeFlag(gl.GL_TRUE)
    gl.glPolygonMode(gl.GL_FRONT, gl.GL_LINE)
    gl.glEnd()
    gl.glGetError()
    gl.glGetIntegerv(gl.GL_EDGE_FLAG)
    gl.glGetIntegerv(gl.GL_POLYGON_MODE)
    gl.glEdgeFlagPointer(-1, [1, 0, 1])
    gl.glGetError()


@scene(feature=FEATURE, width=32, height=32)
def quad_split_after_first_edge_flag_call(gl, glu, glut):
    """GL_FILL: the first glEdgeFlag inside glBegin/glEnd (even one that keeps the flag) starts a new draw in Mesa's vbo as the first glColor does: a GL_QUADS block whose first quad has a vertex at w = 0 (it needs clipping) and whose second quad follows the glEdgeFlag takes two quad splits, the second one's as unclipped."""
    gl.glViewport(0, 0, 32, 32)
    clear(gl, BACKGROUND)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    set_depth_test(gl, False)
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glBegin(gl.GL_QUADS)
    gl.glColor3f(1.0, 0.5, 0.0)
    gl.glVertex4f(1.0, 1.0, 0.0, 0.0)
    gl.glColor3f(0.0, 0.5, 1.0)
    gl.glVertex3f(-0.01, 0.599, -0.064)
    gl.glVertex2f(0.0, 0.0)
    gl.glVertex3f(-0.26, -0.505, -0.111)
    gl.glEdgeFlag(gl.GL_TRUE)
    gl.glColor3f(1.0, 0.0, 0.0)
    gl.glVertex4f(0.0, 1.0, 0.0, 1.0)
    gl.glColor3f(0.0, 1.0, 0.0)
    gl.glVertex2f(0.158, 0.965)
    gl.glColor3f(0.0, 0.0, 1.0)
    gl.glVertex3f(-1.0, 1.0, -1.0)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glVertex2f(-0.375, 0.351)
    gl.glEnd()


@scene(feature=FEATURE, width=64, height=64)
def polygon_mode_fill_offset_beside_line_faces(gl, glu, glut):
    """With back faces in GL_LINE, front faces filled and GL_POLYGON_OFFSET_FILL: llvmpipe leaves the offset of the filled faces to Mesa's draw module too (per vertex, before rasterization); a tilted grid drawn twice, the second time offset towards the eye, wins the depth test everywhere."""
    setup_window(gl, 64, 64, BACKGROUND, depth_test=True, depth_func=gl.GL_LESS)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0.0, 64.0, 0.0, 64.0, -50.0, 50.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)

    def tilted_grid(colour):
        gl.glColor3f(*colour)
        gl.glBegin(gl.GL_QUADS)
        for j in range(3):
            for i in range(3):
                for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)):
                    x, y = 3.5 + 19.1 * (i + di), 3.5 + 18.7 * (j + dj)
                    gl.glVertex3f(x, y, 0.35 * x - 0.5 * y + 0.01 * x * y)
        gl.glEnd()
    gl.glPolygonMode(gl.GL_BACK, gl.GL_LINE)
    tilted_grid((0.8, 0.2, 0.2))
    gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
    gl.glPolygonOffset(-1.0, -1.0)
    tilted_grid((0.2, 0.9, 0.3))
