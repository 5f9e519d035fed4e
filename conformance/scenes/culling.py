"""Face culling: GL_CULL_FACE with glCullFace (FRONT, BACK, FRONT_AND_BACK) and glFrontFace (CCW, CW).

Facing is decided from the window-space winding after clipping, as Mesa decides it. Coordinates
are window x/y (glOrtho(0, W, 0, H, -1, 1)) unless a scene says perspective. Counter-clockwise
shapes are red-ish, clockwise ones green-ish where a scene compares the two, so a missing or extra face shows by its colour.
"""
from __future__ import annotations

from . import scene
from .common import load_frustum, setup_window

FEATURE = "culling"
BLACK = (0.0, 0.0, 0.0, 1.0)
CCW_COLOUR = (0.9, 0.2, 0.2)
CW_COLOUR = (0.2, 0.9, 0.3)


def _triangle(gl, x, y, size, clockwise, colour):
    """A right triangle with its right angle at (x, y), wound counter-clockwise or clockwise."""
    corners = [(x, y), (x + size, y), (x, y + size)]
    if clockwise:
        corners.reverse()
    gl.glColor3f(*colour)
    gl.glBegin(gl.GL_TRIANGLES)
    for cx, cy in corners:
        gl.glVertex2f(cx, cy)
    gl.glEnd()


def _set_cull(gl, mode):
    """mode None disables GL_CULL_FACE; otherwise enables it with glCullFace(mode)."""
    if mode is None:
        gl.glDisable(gl.GL_CULL_FACE)
    else:
        gl.glEnable(gl.GL_CULL_FACE)
        gl.glCullFace(mode)


def _cull_grid(gl, front_face):
    """Columns off, BACK, FRONT, FRONT_AND_BACK (24 px each); in each a CCW triangle above a CW one."""
    setup_window(gl, 96, 64, BLACK)
    gl.glFrontFace(front_face)
    for column, mode in enumerate((None, gl.GL_BACK, gl.GL_FRONT, gl.GL_FRONT_AND_BACK)):
        _set_cull(gl, mode)
        x = 24.0 * column + 2.3
        _triangle(gl, x, 34.3, 19.0, False, CCW_COLOUR)
        _triangle(gl, x, 2.3, 19.0, True, CW_COLOUR)
    gl.glGetIntegerv(gl.GL_CULL_FACE_MODE)
    gl.glGetIntegerv(gl.GL_FRONT_FACE)
    gl.glIsEnabled(gl.GL_CULL_FACE)


@scene(feature=FEATURE, width=96, height=64)
def cull_modes_front_ccw(gl, glu, glut):
    """glFrontFace(GL_CCW): columns culling off, BACK, FRONT, FRONT_AND_BACK; a CCW (red, top) and CW (green, bottom) triangle in each. Shows: both, red only, green only, none; the cull mode, front face and enable are queried."""
    _cull_grid(gl, gl.GL_CCW)


@scene(feature=FEATURE, width=96, height=64)
def cull_modes_front_cw(gl, glu, glut):
    """glFrontFace(GL_CW): columns culling off, BACK, FRONT, FRONT_AND_BACK; a CCW (red, top) and CW (green, bottom) triangle in each. Shows: both, green only, red only, none."""
    _cull_grid(gl, gl.GL_CW)


@scene(feature=FEATURE, width=64, height=64)
def cull_front_and_back_keeps_lines_points(gl, glu, glut):
    """GL_FRONT_AND_BACK culling removes every filled triangle (a big CCW and a big CW one) but no line, line loop or point (size 3): only the white lines and yellow points show."""
    setup_window(gl, 64, 64, BLACK)
    _set_cull(gl, gl.GL_FRONT_AND_BACK)
    _triangle(gl, 4.0, 4.0, 56.0, False, CCW_COLOUR)
    _triangle(gl, 60.0, 60.0, -56.0, True, CW_COLOUR)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glBegin(gl.GL_LINES)
    gl.glVertex2f(4.5, 10.5)
    gl.glVertex2f(59.5, 40.5)
    gl.glEnd()
    gl.glBegin(gl.GL_LINE_LOOP)
    for x, y in ((10.5, 50.5), (30.5, 58.5), (50.5, 50.5)):
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glPointSize(3.0)
    gl.glColor3f(1.0, 1.0, 0.0)
    gl.glBegin(gl.GL_POINTS)
    for x, y in ((8.0, 30.0), (32.0, 32.0), (56.0, 20.0)):
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glPointSize(1.0)


@scene(feature=FEATURE, width=64, height=64)
def cull_degenerate_triangles(gl, glu, glut):
    """Zero-area triangles (collinear, coincident, a sliver far thinner than a subpixel) draw nothing, culled or not. Above them one triangle strip of two rows of counter-clockwise cells, joined by three repeated vertices (the first row's last once, the second row's first twice): they make degenerate triangles and flip the parity, so the second row winds clockwise. Left half culling off (both rows), right half GL_BACK (the lower row only)."""
    setup_window(gl, 64, 64, BLACK)
    for column, mode in enumerate((None, gl.GL_BACK)):
        _set_cull(gl, mode)
        ox = 32.0 * column + 0.3
        gl.glColor3f(1.0, 1.0, 1.0)
        gl.glBegin(gl.GL_TRIANGLES)
        for x, y in ((ox + 2.0, 2.0), (ox + 16.0, 9.0), (ox + 30.0, 16.0),      # collinear
                     (ox + 5.0, 20.0), (ox + 5.0, 20.0), (ox + 25.0, 28.0),     # coincident pair
                     (ox + 2.0, 30.0), (ox + 30.0, 30.001), (ox + 16.0, 30.0005)):  # sliver
            gl.glVertex2f(x, y)
        gl.glEnd()
        gl.glBegin(gl.GL_TRIANGLE_STRIP)
        for row, y in enumerate((34.3, 49.3)):
            for i in range(4):
                x = ox + 2.0 + 9.0 * i
                gl.glColor3f(*(CCW_COLOUR if i % 2 == 0 else CW_COLOUR))
                gl.glVertex2f(x, y + 12.0)
                gl.glVertex2f(x, y)
            if row == 0:
                gl.glVertex2f(x, y)             # the row's last vertex again, then the next
                gl.glVertex2f(ox + 2.0, 61.3)   # row's first twice more: three repeats, and
                gl.glVertex2f(ox + 2.0, 61.3)   # the second row starts at an odd index
        gl.glEnd()


@scene(feature=FEATURE, width=64, height=64)
def cull_near_plane_crossing(gl, glu, glut):
    """Perspective (near 1), GL_BACK culling. Bottom: a triangle with one vertex behind the eye whose visible, clipped part winds counter-clockwise (red, kept) although its three vertices projected through w < 0 wind clockwise; at the right its reverse (green, culled). Top: a pair wholly in front of the eye, red kept, green culled. Facing must be decided after clipping."""
    setup_window(gl, 64, 64, BLACK)
    load_frustum(gl, -1.0, 1.0, -1.0, 1.0, 1.0, 20.0)
    _set_cull(gl, gl.GL_BACK)
    crossing = [(-1.5, -1.0, -2.0), (1.5, -1.2, -2.5), (0.3, 1.0, 0.5)]
    front = [(-1.0, 0.5, -4.0), (1.0, 0.5, -4.0), (0.0, 2.5, -4.0)]
    for corners in (crossing, front):
        for colour, points, dx in ((CCW_COLOUR, corners, -0.5), (CW_COLOUR, corners[::-1], 0.5)):
            gl.glColor3f(*colour)
            gl.glBegin(gl.GL_TRIANGLES)
            for x, y, z in points:
                # x halved, then sheared by dx * -z: a linear map that moves every projected point,
                # clipped ones included, by dx in normalised device x
                gl.glVertex3f(0.5 * x - dx * z, y, z)
            gl.glEnd()


def _polygon_shapes(gl, ox, clockwise):
    """A quad, a quad strip, a triangle fan, a polygon and a triangle strip in a 32 px wide column."""
    def emit(mode, points, colour):
        pts = points
        if clockwise and mode in (gl.GL_QUADS, gl.GL_POLYGON):
            pts = points[::-1]
        if clockwise and mode == gl.GL_TRIANGLE_FAN:
            pts = points[:1] + points[:0:-1]                   # the same centre, the rim reversed
        if clockwise and mode in (gl.GL_QUAD_STRIP, gl.GL_TRIANGLE_STRIP):
            pts = [pts[i ^ 1] for i in range(len(pts))]        # swapping each pair flips the winding
        gl.glColor3f(*colour)
        gl.glBegin(mode)
        for x, y in pts:
            gl.glVertex2f(ox + x, y)
        gl.glEnd()
    emit(gl.GL_QUADS, [(2, 2), (14, 2), (14, 12), (2, 12)], (0.9, 0.2, 0.2))
    emit(gl.GL_QUAD_STRIP, [(17, 12), (17, 2), (23, 12), (23, 2), (30, 11), (30, 3)], (0.9, 0.6, 0.1))
    emit(gl.GL_TRIANGLE_FAN, [(8, 22), (2, 16), (14, 16), (14, 28), (2, 28)], (0.2, 0.5, 1.0))
    emit(gl.GL_POLYGON, [(18, 16), (30, 18), (28, 28), (22, 30), (17, 24)], (0.8, 0.3, 0.9))
    emit(gl.GL_TRIANGLE_STRIP, [(2, 44), (2, 34), (12, 46), (12, 36), (22, 44), (22, 34), (30, 42), (30, 36)],
         (0.3, 0.9, 0.9))


@scene(feature=FEATURE, width=64, height=64)
def cull_quads_strips_fans_polygons(gl, glu, glut):
    """GL_BACK culling of GL_QUADS, GL_QUAD_STRIP, GL_TRIANGLE_FAN, GL_POLYGON and GL_TRIANGLE_STRIP: left column counter-clockwise (all drawn), right column the same shapes clockwise (all culled)."""
    setup_window(gl, 64, 64, BLACK)
    _set_cull(gl, gl.GL_BACK)
    _polygon_shapes(gl, 0.3, False)
    _polygon_shapes(gl, 32.3, True)


@scene(feature=FEATURE, width=64, height=64)
def cull_bowtie_quad(gl, glu, glut):
    """A self-intersecting (bow-tie) GL_QUADS quad and a bow-tie GL_POLYGON under GL_BACK culling: each splits into triangles that wind opposite ways, and culling keeps the counter-clockwise part of each. Which part that is depends on how the implementation splits them: llvmpipe and softpipe split the quad differently, so softpipe differs from llvmpipe here by design."""
    setup_window(gl, 64, 64, BLACK)
    _set_cull(gl, gl.GL_BACK)
    for mode, oy, colour in ((gl.GL_QUADS, 2.3, (0.9, 0.9, 0.2)), (gl.GL_POLYGON, 34.3, (0.2, 0.6, 1.0))):
        gl.glColor3f(*colour)
        gl.glBegin(mode)
        for x, y in ((2.3, oy), (60.3, oy + 27.0), (60.3, oy), (2.3, oy + 27.0)):
            gl.glVertex2f(x, y)
        gl.glEnd()


@scene(feature=FEATURE, width=64, height=64)
def cull_two_sided_lighting_front_cw(gl, glu, glut):
    """Two-sided lighting with glFrontFace(GL_CW): front material red, back blue; top row culling off (a CW triangle red, a CCW one blue, a CW GL_POLYGON red), bottom row GL_FRONT culling (only the CCW, blue faces remain). Lighting and culling agree on which side is the front."""
    setup_window(gl, 64, 64, BLACK)
    gl.glFrontFace(gl.GL_CW)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, [0.0, 0.0, 0.0, 1.0])
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.0, 0.0, 1.0, 0.0])
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, [0.6, 0.6, 0.6, 1.0])
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, [0.4, 0.4, 0.4, 1.0])
    gl.glEnable(gl.GL_LIGHT0)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE, [1.0, 0.2, 0.2, 1.0])
    gl.glMaterialfv(gl.GL_BACK, gl.GL_AMBIENT_AND_DIFFUSE, [0.2, 0.3, 1.0, 1.0])
    gl.glNormal3f(0.0, 0.0, 1.0)
    for row, mode in enumerate((None, gl.GL_FRONT)):
        _set_cull(gl, mode)
        y = 34.3 - 32.0 * row
        for column, clockwise in enumerate((True, False)):
            corners = [(2.3, y), (20.3, y), (2.3, y + 26.0)]
            gl.glBegin(gl.GL_TRIANGLES)
            for x, yy in (reversed(corners) if clockwise else corners):
                gl.glVertex2f(x + 20.0 * column, yy)
            gl.glEnd()
        gl.glBegin(gl.GL_POLYGON)
        for x, yy in ((44.3, y), (50.3, y + 26.0), (62.3, y + 20.0), (62.3, y + 4.0)):
            gl.glVertex2f(x, yy)
        gl.glEnd()
