"""Rasterization rules: which pixels a triangle, quad, point or line covers, tie cases included.

Every scene uses glOrtho(0, W, 0, H, -1, 1) with an identity modelview and a full-window viewport,
so vertex coordinates are window coordinates; W and H are powers of two, which keeps the
projection and viewport arithmetic exact in float32 (a vertex at x = 3 + 37/256 reaches the
rasterizer as exactly that). Pixel centres are at (i + 0.5, j + 0.5).

Fill-rule scenes draw the same mesh twice: in the left panel with the depth test off (the later
triangle wins a pixel both cover) and in the right panel with GL_LESS at one constant depth (the
earlier triangle wins). A pixel whose owner differs between the panels was hit twice; a pixel
left at the background colour in both is a gap. With OpenGL's rule neither happens.
"""
from __future__ import annotations

import numpy as np

from . import scene
from .common import rectangle, setup_window

FEATURE = "raster"

BACKGROUND = (0.0, 0.0, 0.0, 1.0)
COLOURS = [
    (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0), (1.0, 1.0, 0.0),
    (1.0, 0.0, 1.0), (0.0, 1.0, 1.0), (1.0, 0.5, 0.0), (0.5, 0.5, 1.0),
]


def _setup(gl, w, h):
    """Window coordinates on a black background, flat shading, depth test off with GL_LESS set."""
    setup_window(gl, w, h, BACKGROUND, depth_func=gl.GL_LESS, flat=True)


def _triangles(gl, tris, dx=0.0):
    """Flat triangles, colour k for triangle k (cycled)."""
    gl.glBegin(gl.GL_TRIANGLES)
    for k, tri in enumerate(tris):
        gl.glColor3f(*COLOURS[k % len(COLOURS)])
        for x, y in tri:
            gl.glVertex2f(x + dx, y)
    gl.glEnd()


def _two_panels(gl, draw, panel_width):
    """draw(dx) in the left panel without depth test, then in the right panel with GL_LESS."""
    gl.glDisable(gl.GL_DEPTH_TEST)
    draw(0.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_LESS)
    draw(float(panel_width))
    gl.glDisable(gl.GL_DEPTH_TEST)


def _grid_triangles(xs, ys):
    """Split every cell of the grid of vertices xs[j][i], ys[j][i] into two triangles, alternating diagonals."""
    tris = []
    rows, cols = len(xs), len(xs[0])
    for j in range(rows - 1):
        for i in range(cols - 1):
            a = (xs[j][i], ys[j][i])
            b = (xs[j][i + 1], ys[j][i + 1])
            c = (xs[j + 1][i + 1], ys[j + 1][i + 1])
            d = (xs[j + 1][i], ys[j + 1][i])
            if (i + j) % 2 == 0:
                tris += [(a, b, c), (a, c, d)]
            else:
                tris += [(a, b, d), (b, c, d)]
    return tris


@scene(feature=FEATURE, width=128, height=64)
def raster_fill_pixel_centres(gl, glu, glut):
    """A triangle grid and a fan with every vertex on a pixel centre (edges through centres): both panels identical, no gaps."""
    _setup(gl, 128, 64)
    xs = [[2.5 + 7.0 * i for i in range(6)] for _ in range(5)]
    ys = [[2.5 + 6.0 * j for _ in range(6)] for j in range(5)]
    grid = _grid_triangles(xs, ys)
    # A fan around (47.5, 44.5) whose spokes end on centres, slopes 0, 1, 1/2, 2, ...
    centre = (47.5, 44.5)
    rim = [(61.5, 44.5), (61.5, 51.5), (54.5, 58.5), (47.5, 58.5), (40.5, 58.5), (33.5, 51.5),
           (33.5, 44.5), (33.5, 37.5), (40.5, 30.5), (47.5, 30.5), (54.5, 30.5), (61.5, 37.5)]
    fan = [(centre, rim[k], rim[(k + 1) % len(rim)]) for k in range(len(rim))]
    # Horizontal-edge ties: two triangles sharing the edge y = 40.5 from x 2.5 to 26.5.
    ties = [((2.5, 34.5), (26.5, 40.5), (2.5, 40.5)), ((2.5, 40.5), (26.5, 40.5), (14.5, 61.5)),
            ((26.5, 40.5), (26.5, 34.5), (2.5, 34.5))]
    _two_panels(gl, lambda dx: _triangles(gl, grid + fan + ties, dx), 64)


@scene(feature=FEATURE, width=128, height=64)
def raster_fill_subpixel(gl, glu, glut):
    """A jittered triangle grid with vertices on 1/256 steps, near-ties (127/256, 129/256) and thirds/sevenths: no gaps, no double hits."""
    _setup(gl, 128, 64)
    rng = np.random.default_rng(20240)
    fractions = [0.0, 1 / 256, 127 / 256, 0.5, 129 / 256, 255 / 256, 1 / 3, 2 / 3, 1 / 7, 5 / 7,
                 0.5 + 1 / 512, 0.25]
    xs, ys = [], []
    for j in range(6):
        xs.append([])
        ys.append([])
        for i in range(6):
            fx = fractions[int(rng.integers(len(fractions)))]
            fy = fractions[int(rng.integers(len(fractions)))]
            xs[-1].append(2.0 + 11.0 * i + fx if 0 < i < 5 else 2.0 + 11.0 * i)
            ys[-1].append(1.0 + 12.0 * j + fy if 0 < j < 5 else 1.0 + 12.0 * j)
    tris = _grid_triangles(xs, ys)
    _two_panels(gl, lambda dx: _triangles(gl, tris, dx), 64)


@scene(feature=FEATURE, width=64, height=32)
def raster_quads_half_pixel(gl, glu, glut):
    """Tie-case quads: 0.5..2.5 covers pixels {0,1}; 1..3 covers {1,2}; 0.6..1.4 covers nothing; x.5 edges belong left/bottom."""
    _setup(gl, 64, 32)
    quads = [
        ((0.5, 0.5), (2.5, 2.5)),        # pixels x, y in {0, 1}
        ((5.0, 1.0), (7.0, 3.0)),        # integer edges: {5, 6} x {1, 2}
        ((9.6, 0.6), (10.4, 1.4)),       # no centre inside: nothing
        ((12.5, 0.5), (13.5, 1.5)),      # exactly one pixel
        ((16.25, 0.25), (16.75, 0.75)),  # contains the centre (16.5, 0.5)
        ((19.5, 0.0), (19.5 + 1 / 256, 4.0)),   # 1/256 wide, left edge on centres
        ((22.5 - 1 / 256, 0.0), (22.5, 4.0)),   # 1/256 wide, right edge on centres
        ((25.5, 0.5), (29.5, 0.5 + 1 / 256)),   # 1/256 tall, bottom edge on centres
        ((31.0, 2.5 - 1 / 256), (35.0, 2.5)),   # 1/256 tall, top edge on centres
    ]
    gl.glBegin(gl.GL_QUADS)
    for k, ((x0, y0), (x1, y1)) in enumerate(quads):
        gl.glColor3f(*COLOURS[k % len(COLOURS)])
        gl.glVertex2f(x0, y0)
        gl.glVertex2f(x1, y0)
        gl.glVertex2f(x1, y1)
        gl.glVertex2f(x0, y1)
    gl.glEnd()
    # The same 0.5..2.5 square as two triangles of each diagonal, and as a clockwise quad.
    for k, (ox, oy) in enumerate([(40.0, 0.0), (44.0, 0.0), (48.0, 0.0)]):
        gl.glColor3f(*COLOURS[(k + 3) % len(COLOURS)])
        gl.glBegin(gl.GL_TRIANGLES if k < 2 else gl.GL_QUADS)
        p = [(ox + 0.5, oy + 0.5), (ox + 2.5, oy + 0.5), (ox + 2.5, oy + 2.5), (ox + 0.5, oy + 2.5)]
        order = [[0, 1, 2, 0, 2, 3], [0, 1, 3, 1, 2, 3], [0, 3, 2, 1]][k]
        for i in order:
            gl.glVertex2f(*p[i])
        gl.glEnd()
    # Larger tie squares in the upper half, one per colour, on centres and on quarter offsets.
    gl.glBegin(gl.GL_QUADS)
    for k in range(7):
        x0 = 2.5 + 9.0 * k + (0.25 * (k % 3))
        y0 = 8.5 + (0.5 * (k % 2))
        gl.glColor3f(*COLOURS[(k + 5) % len(COLOURS)])
        gl.glVertex2f(x0, y0)
        gl.glVertex2f(x0 + 5.0, y0)
        gl.glVertex2f(x0 + 5.0, y0 + 5.0 + 0.5 * (k % 2))
        gl.glVertex2f(x0, y0 + 5.0 + 0.5 * (k % 2))
    gl.glEnd()
    # Adjacent squares sharing edges on centres: a 4x2 checkerboard.
    gl.glBegin(gl.GL_QUADS)
    for j in range(2):
        for i in range(8):
            gl.glColor3f(*COLOURS[(i + j) % 2 * 3])
            x0, y0 = 2.5 + 3.0 * i, 20.5 + 4.0 * j
            gl.glVertex2f(x0, y0)
            gl.glVertex2f(x0 + 3.0, y0)
            gl.glVertex2f(x0 + 3.0, y0 + 4.0)
            gl.glVertex2f(x0, y0 + 4.0)
    gl.glEnd()


@scene(feature=FEATURE, width=64, height=64)
def raster_slivers(gl, glu, glut):
    """Thin slivers and needles (0.1..0.6 px wide, any direction), tiny triangles and zero-area ones: only centres inside light up."""
    _setup(gl, 64, 64)
    tris = [
        ((2.0, 2.3), (62.0, 2.9), (62.0, 3.1)),          # near-horizontal needle
        ((2.0, 6.5), (62.0, 6.5), (62.0, 6.6)),          # bottom edge on a row of centres
        ((2.0, 10.4), (62.0, 10.5), (2.0, 10.6)),        # straddling a row of centres
        ((4.3, 12.0), (4.8, 62.0), (4.6, 62.0)),         # near-vertical needle
        ((8.5, 12.0), (8.5, 62.0), (8.9, 62.0)),         # left edge on a column of centres
        ((12.0, 14.0), (60.0, 60.0), (60.0, 60.6)),      # diagonal sliver
        ((16.0, 14.0), (60.0, 56.2), (60.4, 56.0)),      # another diagonal, other side
        ((30.1, 20.1), (30.9, 20.2), (30.4, 20.9)),      # sub-pixel, holds the centre (30.5, 20.5)
        ((34.6, 20.6), (35.4, 20.6), (35.0, 21.4)),      # sub-pixel, no centre inside
        ((40.0, 20.0), (50.0, 30.0), (45.0, 25.0)),      # zero area (collinear)
        ((40.0, 34.0), (40.0, 34.0), (50.0, 40.0)),      # zero area (repeated vertex)
        ((22.0, 40.0), (24.0, 40.0 + 1 / 256), (26.0, 40.0)),   # 1/256 tall
    ]
    _triangles(gl, tris)
    # A fan of eight needles sharing the vertex (30.5, 48.5).
    gl.glBegin(gl.GL_TRIANGLES)
    for k in range(8):
        a = k * np.pi / 4
        gl.glColor3f(*COLOURS[(k + 2) % len(COLOURS)])
        gl.glVertex2f(30.5, 48.5)
        gl.glVertex2f(30.5 + 14.0 * float(np.cos(a)), 48.5 + 14.0 * float(np.sin(a)))
        gl.glVertex2f(30.5 + 14.0 * float(np.cos(a + 0.03)), 48.5 + 14.0 * float(np.sin(a + 0.03)))
    gl.glEnd()


@scene(feature=FEATURE, width=64, height=64)
def raster_points(gl, glu, glut):
    """Points of size 1, 2, 3, 4.5 (rows) at pixel centres, corners, and between (columns): which pixels each size covers."""
    _setup(gl, 64, 64)
    offsets = [(0.5, 0.5), (0.0, 0.0), (0.25, 0.75), (0.75, 0.25), (0.5, 0.0), (0.0, 0.5), (0.99, 0.01)]
    for row, size in enumerate((1.0, 2.0, 3.0, 4.5)):
        gl.glPointSize(size)
        gl.glBegin(gl.GL_POINTS)
        for col, (fx, fy) in enumerate(offsets):
            gl.glColor3f(*COLOURS[(row + col) % len(COLOURS)])
            gl.glVertex2f(4.0 + 8.0 * col + fx, 6.0 + 14.0 * row + fy)
        gl.glEnd()
    # The documented case: size 1 at (2.0, 2.0) lands on pixel (2, 2).
    gl.glPointSize(1.0)
    gl.glBegin(gl.GL_POINTS)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glVertex2f(2.0, 2.0)
    gl.glEnd()
    # Sizes that round: 1.4, 1.6, 2.5, 3.5, 0.6 (still at least one pixel).
    for k, size in enumerate((1.4, 1.6, 2.5, 3.5, 0.6)):
        gl.glPointSize(size)
        gl.glBegin(gl.GL_POINTS)
        gl.glColor3f(1.0, 1.0, 1.0)
        gl.glVertex2f(60.5, 4.5 + 11.0 * k)
        gl.glEnd()
    gl.glPointSize(1.0)


@scene(feature=FEATURE, width=64, height=64)
def raster_lines_axis(gl, glu, glut):
    """Horizontal and vertical width-1 lines on pixel centres and exactly on pixel edges (y = 1.0 lands on row 0), endpoints both ways."""
    _setup(gl, 64, 64)
    gl.glBegin(gl.GL_LINES)
    segments = [
        ((0.5, 0.5), (4.5, 0.5)),       # lights x = 0..3 of row 0
        ((8.0, 1.0), (20.0, 1.0)),      # on the edge between rows 0 and 1
        ((24.0, 3.0), (36.0, 3.0)),     # on an edge, integer endpoints
        ((40.5, 3.5), (52.5, 3.5)),     # centres
        ((4.5, 8.5), (0.5, 8.5)),       # right to left
        ((8.25, 8.75), (20.75, 8.75)),  # off centre
        ((24.0, 8.5), (36.0, 8.5)),     # endpoints on pixel edges
        ((40.5, 9.0), (52.5, 9.0)),
        # vertical counterparts
        ((2.5, 12.5), (2.5, 24.5)),
        ((6.0, 12.0), (6.0, 24.0)),
        ((10.0, 12.5), (10.0, 24.5)),
        ((14.5, 24.5), (14.5, 12.5)),    # downwards
        ((18.75, 12.25), (18.75, 24.75)),
        ((22.5, 12.0), (22.5, 24.0)),
        ((26.0, 12.5), (26.0, 12.5 + 1 / 256)),   # tiny vertical
        # long lines spanning the window
        ((0.0, 30.0), (64.0, 30.0)),
        ((0.5, 32.5), (63.5, 32.5)),
        ((63.0, 34.5), (1.0, 34.5)),
        ((40.0, 12.0), (40.0, 28.0)),
        ((44.5, 28.5), (44.5, 12.5)),
    ]
    for k, (a, b) in enumerate(segments):
        gl.glColor3f(*COLOURS[k % len(COLOURS)])
        gl.glVertex2f(*a)
        gl.glVertex2f(*b)
    gl.glEnd()
    # Strips of horizontal/vertical steps on centres (shared endpoints).
    gl.glBegin(gl.GL_LINE_STRIP)
    gl.glColor3f(1.0, 1.0, 1.0)
    for k in range(6):
        gl.glVertex2f(4.5 + 8.0 * k, 40.5 + (k % 2) * 6.0)
        gl.glVertex2f(4.5 + 8.0 * k + 8.0, 40.5 + (k % 2) * 6.0)
    gl.glEnd()
    gl.glBegin(gl.GL_LINE_STRIP)
    gl.glColor3f(1.0, 0.5, 0.0)
    for k in range(6):
        gl.glVertex2f(4.0 + 8.0 * k, 52.0 + (k % 2) * 6.0)
        gl.glVertex2f(4.0 + 8.0 * k + 8.0, 52.0 + (k % 2) * 6.0)
    gl.glEnd()


@scene(feature=FEATURE, width=64, height=64)
def raster_lines_diagonal(gl, glu, glut):
    """Diagonal lines: 45 degrees through centres and through corners, slopes 1/2, 2, 1/3, and a 16-spoke star from a centre."""
    _setup(gl, 64, 64)
    gl.glBegin(gl.GL_LINES)
    segments = [
        ((0.5, 0.5), (10.5, 10.5)),      # through centres
        ((12.0, 0.0), (22.0, 10.0)),     # through corners
        ((24.5, 0.5), (34.5, 5.5)),      # slope 1/2
        ((36.5, 0.5), (41.5, 10.5)),     # slope 2
        ((42.0, 0.25), (62.0, 6.9166)),  # slope 1/3
        ((10.5, 12.5), (0.5, 22.5)),     # -45 degrees
        ((12.2, 12.7), (22.9, 21.3)),    # arbitrary
        ((34.5, 22.5), (24.5, 12.5)),    # 45 degrees backwards
    ]
    for k, (a, b) in enumerate(segments):
        gl.glColor3f(*COLOURS[k % len(COLOURS)])
        gl.glVertex2f(*a)
        gl.glVertex2f(*b)
    gl.glEnd()
    # The star: spokes from (31.5, 43.5) to points on a radius-18 circle.
    gl.glBegin(gl.GL_LINES)
    for k in range(16):
        a = k * np.pi / 8 + 0.05
        gl.glColor3f(*COLOURS[k % len(COLOURS)])
        gl.glVertex2f(31.5, 43.5)
        gl.glVertex2f(31.5 + 18.0 * float(np.cos(a)), 43.5 + 18.0 * float(np.sin(a)))
    gl.glEnd()
    # Smooth colour along a long diagonal.
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glBegin(gl.GL_LINES)
    gl.glColor3f(1.0, 0.0, 0.0)
    gl.glVertex2f(36.3, 14.1)
    gl.glColor3f(0.0, 0.0, 1.0)
    gl.glVertex2f(63.2, 23.8)
    gl.glEnd()
    gl.glShadeModel(gl.GL_FLAT)


@scene(feature=FEATURE, width=64, height=32)
def raster_lines_short(gl, glu, glut):
    """Lines shorter than a pixel in many positions, zero-length ones, and ones ending exactly on diamond corners: few pixels, by the exit rule."""
    _setup(gl, 64, 32)
    gl.glBegin(gl.GL_LINES)
    k = 0
    for row, (dx, dy) in enumerate([(0.6, 0.0), (0.0, 0.6), (0.45, 0.45), (0.3, -0.2), (0.0, 0.0), (1.0, 0.0)]):
        for col, (fx, fy) in enumerate([(0.1, 0.5), (0.5, 0.5), (0.3, 0.3), (0.0, 0.0), (0.7, 0.2),
                                        (0.5, 0.0), (0.2, 0.8), (0.45, 0.55)]):
            x, y = 2.0 + 7.0 * col + fx, 2.0 + 5.0 * row + fy
            gl.glColor3f(*COLOURS[k % len(COLOURS)])
            gl.glVertex2f(x, y)
            gl.glVertex2f(x + dx, y + dy)
            k += 1
    gl.glEnd()
    # A line strip of many short steps: a ragged curve.
    gl.glBegin(gl.GL_LINE_STRIP)
    gl.glColor3f(1.0, 1.0, 1.0)
    for i in range(40):
        gl.glVertex2f(58.0 + 0.13 * i * float(np.cos(i * 0.4)), 4.0 + 0.6 * i)
    gl.glEnd()


@scene(feature=FEATURE, width=64, height=64)
def raster_line_widths(gl, glu, glut):
    """Lines of width 1, 2, 3, 4 (and 1.5, 2.5) horizontal, vertical and diagonal, on centres and edges: wide lines are axis-aligned slabs."""
    _setup(gl, 64, 64)
    for k, width in enumerate((1.0, 2.0, 3.0, 4.0, 1.5, 2.5)):
        gl.glLineWidth(width)
        gl.glBegin(gl.GL_LINES)
        gl.glColor3f(*COLOURS[k % len(COLOURS)])
        y = 3.5 + 7.0 * k
        gl.glVertex2f(2.5, y)                       # horizontal on centres
        gl.glVertex2f(18.5, y)
        gl.glVertex2f(20.0, y + 0.5)                # horizontal on an edge
        gl.glVertex2f(34.0, y + 0.5)
        x = 38.5 + 4.5 * k
        gl.glVertex2f(x, 2.5)                       # vertical
        gl.glVertex2f(x, 22.5)
        gl.glVertex2f(2.0 + 10.0 * k, 44.0)         # diagonal, x-major
        gl.glVertex2f(10.0 + 10.0 * k, 48.0)
        gl.glVertex2f(2.0 + 10.0 * k, 50.0)         # diagonal, y-major
        gl.glVertex2f(6.0 + 10.0 * k, 62.0)
        gl.glEnd()
    gl.glLineWidth(1.0)


@scene(feature=FEATURE, width=64, height=64)
def raster_line_loop_box(gl, glu, glut):
    """Line loops forming boxes on pixel centres, on pixel edges and off-grid, widths 1 and 2: closed outlines, corners as the exit rule gives."""
    _setup(gl, 64, 64)
    boxes = [((2.5, 2.5), (20.5, 20.5), 1.0), ((24.0, 2.0), (42.0, 20.0), 1.0),
             ((46.3, 2.7), (61.6, 19.2), 1.0), ((2.5, 24.5), (20.5, 42.5), 2.0),
             ((24.0, 24.0), (42.0, 42.0), 2.0), ((46.5, 24.5), (47.5, 25.5), 1.0),
             ((50.0, 24.0), (52.0, 26.0), 1.0)]
    for k, ((x0, y0), (x1, y1), width) in enumerate(boxes):
        gl.glLineWidth(width)
        rectangle(gl, gl.GL_LINE_LOOP, x0, y0, x1, y1, COLOURS[k % len(COLOURS)])
    gl.glLineWidth(1.0)
    # A diamond loop and a triangle loop, smooth-coloured.
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glBegin(gl.GL_LINE_LOOP)
    for k, (x, y) in enumerate([(11.5, 46.5), (20.5, 54.5), (11.5, 62.5), (2.5, 54.5)]):
        gl.glColor3f(*COLOURS[k])
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glBegin(gl.GL_LINE_LOOP)
    for k, (x, y) in enumerate([(26.2, 46.3), (60.7, 49.9), (41.1, 62.4)]):
        gl.glColor3f(*COLOURS[k + 4])
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glShadeModel(gl.GL_FLAT)


@scene(feature=FEATURE, width=128, height=64)
def raster_fan_shared_vertex(gl, glu, glut):
    """Two 24-triangle fans, centred on a pixel centre and on a subpixel point, and a strip: identical panels, no gaps or overlaps."""
    _setup(gl, 128, 64)

    def draw(dx):
        for cx, cy, r, first in ((16.5, 16.5, 14.0, 0), (47.3 + 13 / 256, 16.6 + 1 / 3, 14.0, 3)):
            gl.glBegin(gl.GL_TRIANGLE_FAN)
            gl.glColor3f(1.0, 1.0, 1.0)
            gl.glVertex2f(cx + dx, cy)
            for k in range(25):
                a = k * 2 * np.pi / 24
                gl.glColor3f(*COLOURS[(first + k) % len(COLOURS)])
                gl.glVertex2f(cx + dx + r * float(np.cos(a)), cy + r * float(np.sin(a)))
            gl.glEnd()
        # A strip of thin triangles (1.3 px apart) with shared edges.
        gl.glBegin(gl.GL_TRIANGLE_STRIP)
        for k in range(40):
            gl.glColor3f(*COLOURS[k % len(COLOURS)])
            gl.glVertex2f(dx + 2.0 + 1.5 * k + 0.3 * (k % 3), 36.0 + 26.0 * (k % 2) - 0.1 * k)
        gl.glEnd()
    _two_panels(gl, draw, 64)
