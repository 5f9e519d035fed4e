"""The GLU tessellator: concave, self-intersecting and holed polygons, as libGLU tessellates them.

softrender's tessellator (softrender/glu_tess/) follows libGLU's algorithm; the reference runs
libGLU itself through PyOpenGL. The callbacks forward to GL (gluTessCallback(t, GLU_TESS_VERTEX,
gl.glVertex3dv), or the colour-carrying ones of conformance/callbacks.py), so the pixels show
libGLU's triangles. Scenes drawn in polygon mode GL_LINE show every triangle's edges: the same
picture needs the same triangulation, not only the same covered area. tests/test_glu_tess.py
compares the callback streams themselves.

Coordinates: an orthographic window of 0..W by 0..H; shapes are made in a unit box and placed in
panels.
"""
from __future__ import annotations

import math

from conformance.trace import CallbackRef

from . import scene

FEATURE = "tessellation"
W, H = 64, 64


def _ortho(gl, glu, w, h, clear=(0.05, 0.05, 0.1, 1.0)):
    gl.glViewport(0, 0, w, h)
    gl.glClearColor(*clear)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluOrtho2D(0.0, float(w), 0.0, float(h))
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def _new_tess(gl, glu, vertex=None, combine="tess_combine", edge_flag=False):
    """A tessellator whose output goes straight to GL."""
    tess = glu.gluNewTess()
    glu.gluTessCallback(tess, glu.GLU_TESS_BEGIN, gl.glBegin)
    glu.gluTessCallback(tess, glu.GLU_TESS_VERTEX, vertex or gl.glVertex3dv)
    glu.gluTessCallback(tess, glu.GLU_TESS_END, gl.glEnd)
    if combine:
        glu.gluTessCallback(tess, glu.GLU_TESS_COMBINE, CallbackRef(combine))
    if edge_flag:
        glu.gluTessCallback(tess, glu.GLU_TESS_EDGE_FLAG, gl.glEdgeFlag)
    return tess


def _place(points, x0, y0, size, colors=None):
    """Unit-box points into a panel at (x0, y0), size pixels across; colours appended if given."""
    placed = []
    for k, (x, y) in enumerate(points):
        vertex = [x0 + x * size, y0 + y * size, 0.0]
        if colors:
            vertex += list(colors[k % len(colors)])
        placed.append(vertex)
    return placed


def _polygon(glu, tess, contours, polygon_data=None):
    glu.gluTessBeginPolygon(tess, polygon_data)
    for contour in contours:
        glu.gluTessBeginContour(tess)
        for vertex in contour:
            glu.gluTessVertex(tess, vertex[:3], vertex)
        glu.gluTessEndContour(tess)
    glu.gluTessEndPolygon(tess)


def _star(n, step, phase=0.31):
    return [(0.5 + 0.48 * math.cos(2 * math.pi * k * step / n + phase),
             0.5 + 0.48 * math.sin(2 * math.pi * k * step / n + phase)) for k in range(n)]


def _square(x0, y0, x1, y1, clockwise=False):
    points = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
    return points[::-1] if clockwise else points


CONCAVE = [(0.03, 0.05), (0.97, 0.08), (0.9, 0.95), (0.55, 0.35), (0.47, 0.9), (0.2, 0.4), (0.06, 0.93)]
COMB = [(0.02, 0.03), (0.98, 0.03), (0.98, 0.97)] + [
    (0.98 - 0.96 * k / 7 - (0.07 if k % 2 else 0.0), 0.97 - (0.55 if k % 2 else 0.0)) for k in range(1, 8)]
RULES = ("ODD", "NONZERO", "POSITIVE", "NEGATIVE", "ABS_GEQ_TWO")
OVERLAPPING = [_square(0.05, 0.05, 0.65, 0.65), _square(0.3, 0.3, 0.95, 0.95),
               _square(0.15, 0.45, 0.8, 0.8, clockwise=True)]


@scene(FEATURE, W, H)
def tess_concave(gl, glu, glut):
    """A concave seven-vertex polygon and a comb of ten (one contour each, too concave for the
    single-fan fast path): filled, in orange, then their triangles outlined in polygon mode LINE."""
    _ortho(gl, glu, W, H)
    tess = _new_tess(gl, glu)
    gl.glColor3f(0.9, 0.55, 0.2)
    _polygon(glu, tess, [_place(CONCAVE, 1, 33, 30)])
    _polygon(glu, tess, [_place(COMB, 33, 33, 30)])
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glColor3f(1.0, 1.0, 1.0)
    _polygon(glu, tess, [_place(CONCAVE, 1, 1, 30)])
    _polygon(glu, tess, [_place(COMB, 33, 1, 30)])
    glu.gluDeleteTess(tess)


def _rule_panels(gl, glu, contours, outline):
    """One panel per winding rule, left to right: ODD, NONZERO, POSITIVE, NEGATIVE, ABS_GEQ_TWO."""
    _ortho(gl, glu, 5 * 32, 32)
    tess = _new_tess(gl, glu)
    if outline:
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    for i, rule in enumerate(RULES):
        glu.gluTessProperty(tess, glu.GLU_TESS_WINDING_RULE, getattr(glu, "GLU_TESS_WINDING_" + rule))
        gl.glColor3f(0.3 + 0.15 * i, 0.9 - 0.15 * i, 0.5)
        _polygon(glu, tess, [_place(c, 32 * i + 1, 1, 30) for c in contours])
    glu.gluDeleteTess(tess)


@scene(FEATURE, 5 * 32, 32)
def tess_star_winding_rules(gl, glu, glut):
    """A heptagram {7/3} (self-intersecting: winding numbers 1 to 3) under each winding rule,
    ODD to ABS_GEQ_TWO left to right; its crossings are new vertices from the combine callback."""
    _rule_panels(gl, glu, [_star(7, 3)], outline=False)


@scene(FEATURE, 5 * 32, 32)
def tess_overlap_winding_rules(gl, glu, glut):
    """Three overlapping squares, the third clockwise (winding -1 to 2), under each winding
    rule, outlined in polygon mode LINE: the triangles libGLU makes of each rule's region."""
    _rule_panels(gl, glu, OVERLAPPING, outline=True)


@scene(FEATURE, W, H)
def tess_holes(gl, glu, glut):
    """Holes: a square with a counter-clockwise and a clockwise square hole (ODD: both holes;
    POSITIVE: only the clockwise one), and nested squares with a pentagram inside (ODD)."""
    _ortho(gl, glu, W, H)
    tess = _new_tess(gl, glu)
    outer = _square(0.02, 0.02, 0.98, 0.98)
    holes = [outer, _square(0.12, 0.15, 0.45, 0.85), _square(0.55, 0.15, 0.88, 0.85, clockwise=True)]
    gl.glColor3f(0.3, 0.7, 0.9)
    _polygon(glu, tess, [_place(c, 1, 33, 30) for c in holes])
    glu.gluTessProperty(tess, glu.GLU_TESS_WINDING_RULE, glu.GLU_TESS_WINDING_POSITIVE)
    gl.glColor3f(0.9, 0.7, 0.3)
    _polygon(glu, tess, [_place(c, 33, 33, 30) for c in holes])
    glu.gluTessProperty(tess, glu.GLU_TESS_WINDING_RULE, glu.GLU_TESS_WINDING_ODD)
    nested = [_square(0.02, 0.02, 0.98, 0.98), _square(0.1, 0.1, 0.9, 0.9),
              [(0.5 + (x - 0.5) * 0.75, 0.5 + (y - 0.5) * 0.75) for x, y in _star(5, 2)]]
    gl.glColor3f(0.6, 0.9, 0.4)
    _polygon(glu, tess, [_place(c, 17, 1, 30) for c in nested])
    glu.gluDeleteTess(tess)


@scene(FEATURE, W, H)
def tess_combine_colors(gl, glu, glut):
    """Per-vertex colours through the tessellator, smooth shaded: a self-intersecting bow tie
    and pentagram whose crossing vertices get colours mixed by combine's weights."""
    _ortho(gl, glu, W, H)
    gl.glShadeModel(gl.GL_SMOOTH)
    tess = _new_tess(gl, glu, vertex=CallbackRef("tess_vertex_color"))
    rgb = [(1.0, 0.2, 0.2), (0.2, 1.0, 0.2), (0.2, 0.3, 1.0), (1.0, 1.0, 0.2), (1.0, 0.3, 1.0)]
    bowtie = [(0.02, 0.05), (0.98, 0.95), (0.98, 0.05), (0.02, 0.95)]
    _polygon(glu, tess, [_place(bowtie, 2, 33, 28, rgb)])
    _polygon(glu, tess, [_place(_star(5, 2), 33, 33, 30, rgb)])
    glu.gluTessProperty(tess, glu.GLU_TESS_WINDING_RULE, glu.GLU_TESS_WINDING_NONZERO)
    _polygon(glu, tess, [_place(_star(5, 2), 1, 1, 30, rgb)])
    _polygon(glu, tess, [_place(c, 33, 1, 30, rgb) for c in OVERLAPPING])
    glu.gluDeleteTess(tess)


@scene(FEATURE, W, H)
def tess_boundary_only(gl, glu, glut):
    """GLU_TESS_BOUNDARY_ONLY: the region's outline as GL_LINE_LOOPs, crossings included
    (overlapping squares under NONZERO and ABS_GEQ_TWO, a pentagram under ODD and NONZERO)."""
    _ortho(gl, glu, W, H)
    tess = _new_tess(gl, glu)
    glu.gluTessProperty(tess, glu.GLU_TESS_BOUNDARY_ONLY, gl.GL_TRUE)
    gl.glColor3f(1.0, 0.9, 0.4)
    for (x, y), rule, contours in (((1, 33), "NONZERO", OVERLAPPING), ((33, 33), "ABS_GEQ_TWO", OVERLAPPING),
                                   ((1, 1), "ODD", [_star(5, 2)]), ((33, 1), "NONZERO", [_star(5, 2)])):
        glu.gluTessProperty(tess, glu.GLU_TESS_WINDING_RULE, getattr(glu, "GLU_TESS_WINDING_" + rule))
        _polygon(glu, tess, [_place(c, x, y, 30) for c in contours])
    glu.gluDeleteTess(tess)


@scene(FEATURE, W, H)
def tess_edge_flags(gl, glu, glut):
    """An edge-flag callback (glEdgeFlag): libGLU then draws only GL_TRIANGLES, flagging the
    edges on the polygon's boundary; polygon mode LINE draws just those. Filled behind in grey."""
    _ortho(gl, glu, W, H)
    contours = [[_place(CONCAVE, 1, 33, 30)], [_place(c, 33, 33, 30) for c in OVERLAPPING[:2]],
                [_place(_star(7, 3), 1, 1, 30)], [_place(c, 33, 1, 30) for c in OVERLAPPING]]
    plain = _new_tess(gl, glu)
    gl.glColor3f(0.3, 0.3, 0.35)
    for c in contours:
        _polygon(glu, plain, c)
    flagged = _new_tess(gl, glu, edge_flag=True)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glColor3f(1.0, 0.5, 0.3)
    for c in contours:
        _polygon(glu, flagged, c)
    glu.gluDeleteTess(plain)
    glu.gluDeleteTess(flagged)


@scene(FEATURE, W, H)
def tess_obsolete_calls(gl, glu, glut):
    """The GLU 1.1 calls: gluBeginPolygon, gluNextContour (GLU_EXTERIOR, GLU_INTERIOR, and an empty
    contour between two), gluEndPolygon: a frame with a star-shaped hole, outlined and filled."""
    _ortho(gl, glu, W, H)
    tess = _new_tess(gl, glu)
    frame = _place(_square(0.02, 0.02, 0.98, 0.98), 1, 1, 62)
    hole = _place([(0.5 + (x - 0.5) * 0.8, 0.5 + (y - 0.5) * 0.8) for x, y in _star(5, 2, 1.2)], 1, 1, 62)
    for mode, color in ((gl.GL_FILL, (0.4, 0.6, 0.9)), (gl.GL_LINE, (1.0, 1.0, 1.0))):
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, mode)
        gl.glColor3f(*color)
        glu.gluBeginPolygon(tess)
        for vertex in frame:
            glu.gluTessVertex(tess, vertex, vertex)
        glu.gluNextContour(tess, glu.GLU_INTERIOR)
        glu.gluNextContour(tess, glu.GLU_UNKNOWN)
        for vertex in hole:
            glu.gluTessVertex(tess, vertex, vertex)
        glu.gluEndPolygon(tess)
    glu.gluDeleteTess(tess)


@scene(FEATURE, W, H)
def tess_data_callbacks(gl, glu, glut):
    """The _DATA callbacks: BEGIN_DATA sets the colour that gluTessBeginPolygon passed as the
    polygon's data, VERTEX_DATA, END_DATA and COMBINE_DATA draw; two polygons, two colours."""
    _ortho(gl, glu, W, H)
    tess = glu.gluNewTess()
    glu.gluTessCallback(tess, glu.GLU_TESS_BEGIN_DATA, CallbackRef("tess_begin_data_color"))
    glu.gluTessCallback(tess, glu.GLU_TESS_VERTEX_DATA, CallbackRef("tess_vertex_data"))
    glu.gluTessCallback(tess, glu.GLU_TESS_END_DATA, CallbackRef("tess_end_data"))
    glu.gluTessCallback(tess, glu.GLU_TESS_COMBINE_DATA, CallbackRef("tess_combine_data"))
    _polygon(glu, tess, [_place(_star(7, 2), 1, 1, 40)], polygon_data=[0.9, 0.3, 0.6])
    _polygon(glu, tess, [_place(c, 26, 26, 36) for c in OVERLAPPING], polygon_data=[0.3, 0.9, 0.8])
    glu.gluDeleteTess(tess)


@scene(FEATURE, W, H)
def tess_fast_path_and_orientation(gl, glu, glut):
    """The single-contour fast path (one GL_TRIANGLE_FAN, or GL_TRIANGLES for three vertices):
    a counter-clockwise hexagon, a clockwise one (the fan reversed), a triangle; a 120-vertex
    circle (past libGLU's cache of 100: the full sweep, strips), outlined in polygon mode LINE
    over the fill; then, under POSITIVE, the clockwise hexagon again with no normal (the fast path
    computes one from the polygon itself: drawn) and with gluTessNormal(0, 0, 1) (culled)."""
    _ortho(gl, glu, W, H)
    tess = _new_tess(gl, glu)
    hexagon = [(0.5 + 0.48 * math.cos(k * math.pi / 3 + 0.2), 0.5 + 0.48 * math.sin(k * math.pi / 3 + 0.2))
               for k in range(6)]
    circle = [(0.5 + 0.48 * math.cos(k * math.tau / 120), 0.5 + 0.48 * math.sin(k * math.tau / 120))
              for k in range(120)]
    shapes = [(hexagon, 1, 33), (hexagon[::-1], 33, 33), ([(0.1, 0.1), (0.9, 0.2), (0.4, 0.9)], 1, 1),
              (circle, 33, 1)]
    for mode, color in ((gl.GL_FILL, (0.5, 0.4, 0.9)), (gl.GL_LINE, (1.0, 1.0, 0.6))):
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, mode)
        gl.glColor3f(*color)
        for points, x, y in shapes:
            _polygon(glu, tess, [_place(points, x, y, 30)])
    glu.gluTessProperty(tess, glu.GLU_TESS_WINDING_RULE, glu.GLU_TESS_WINDING_POSITIVE)
    gl.glColor3f(0.9, 0.3, 0.3)
    _polygon(glu, tess, [_place(hexagon[::-1], 25, 25, 14)])
    glu.gluTessNormal(tess, 0.0, 0.0, 1.0)
    gl.glColor3f(0.3, 0.9, 0.3)
    _polygon(glu, tess, [_place(hexagon[::-1], 25, 6, 14)])
    glu.gluDeleteTess(tess)


@scene(FEATURE, W, H)
def tess_normal_and_3d(gl, glu, glut):
    """Polygons off the z = 0 plane under a perspective camera: a concave one in a tilted plane
    (libGLU computes the normal and its sign), the same with gluTessNormal given both ways under
    POSITIVE (one draws, the other culls itself), and one in the x-z plane."""
    gl.glViewport(0, 0, W, H)
    gl.glClearColor(0.05, 0.05, 0.1, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(40.0, 1.0, 1.0, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    glu.gluLookAt(0.3, 0.8, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    tess = _new_tess(gl, glu)

    def tilted(dx, dy):     # the concave outline on the plane z = 0.4 x - 0.3 y
        return [[dx + x, dy + y, 0.4 * x - 0.3 * y] for x, y in CONCAVE]

    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glColor3f(0.9, 0.9, 0.5)
    _polygon(glu, tess, [tilted(-1.4, 0.2)])
    glu.gluTessProperty(tess, glu.GLU_TESS_WINDING_RULE, glu.GLU_TESS_WINDING_POSITIVE)
    gl.glColor3f(0.5, 0.9, 0.9)
    glu.gluTessNormal(tess, -0.4, 0.3, 1.0)
    _polygon(glu, tess, [tilted(0.3, 0.2)])
    glu.gluTessNormal(tess, 0.4, -0.3, -1.0)
    _polygon(glu, tess, [tilted(0.3, -1.3)])
    glu.gluTessNormal(tess, 0.0, 0.0, 0.0)
    glu.gluTessProperty(tess, glu.GLU_TESS_WINDING_RULE, glu.GLU_TESS_WINDING_ODD)
    gl.glColor3f(0.9, 0.5, 0.9)
    _polygon(glu, tess, [[[-1.4 + x, -1.2, -0.5 + y] for x, y in CONCAVE]])
    glu.gluDeleteTess(tess)


@scene(FEATURE, W, H)
def tess_degenerate_input(gl, glu, glut):
    """Input libGLU cleans up: repeated vertices, a zero-width spike, a contour of two vertices,
    a collinear contour (nothing), a vertex on another contour's edge (T-junction), two squares
    sharing a corner, and two identical contours (merged, winding 2) crossed by a triangle."""
    _ortho(gl, glu, W, H)
    tess = _new_tess(gl, glu)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glColor3f(0.8, 0.9, 1.0)
    repeated = [(0.05, 0.05), (0.05, 0.05), (0.95, 0.05), (0.95, 0.05), (0.95, 0.6), (0.5, 0.95), (0.05, 0.6)]
    spike = [(0.05, 0.05), (0.95, 0.05), (0.95, 0.5), (0.5, 0.5), (0.5, 0.95), (0.5, 0.5), (0.05, 0.5)]
    _polygon(glu, tess, [_place(repeated, 1, 33, 30)])
    _polygon(glu, tess, [_place(spike, 33, 33, 30), _place([(0.1, 0.7), (0.3, 0.8)], 33, 33, 30),
                         _place([(0.6, 0.6), (0.7, 0.7), (0.8, 0.8)], 33, 33, 30)])
    t_junction = [_square(0.05, 0.05, 0.5, 0.95), [(0.5, 0.5), (0.95, 0.1), (0.95, 0.9)]]
    _polygon(glu, tess, [_place(c, 1, 1, 30) for c in t_junction])
    corner = [_square(0.05, 0.05, 0.5, 0.5), _square(0.5, 0.5, 0.95, 0.95),
              _square(0.05, 0.05, 0.5, 0.5), [(0.3, 0.2), (0.9, 0.3), (0.6, 0.9)]]
    glu.gluTessProperty(tess, glu.GLU_TESS_WINDING_RULE, glu.GLU_TESS_WINDING_NONZERO)
    _polygon(glu, tess, [_place(c, 33, 1, 30) for c in corner])
    glu.gluDeleteTess(tess)


# ---------------------------------------------------------------------------------------------
# the bench: a 1,000-vertex concave polygon (conformance/bench.py)

BENCH_W, BENCH_H = 320, 240


def bench_polygon_1000():
    """A star-like outline of 1,000 vertices, radii alternating (concave at every other vertex)
    with a slow wobble, in window coordinates."""
    points = []
    for k in range(1000):
        angle = 2 * math.pi * k / 1000
        radius = (100.0 if k % 2 else 70.0) + 12.0 * math.sin(7 * angle)
        points.append([160.0 + radius * math.cos(angle), 120.0 + radius * math.sin(angle), 0.0])
    return points


def bench_tessellated_polygon(gl, glu, glut):
    """gluNewTess, the 1,000-vertex concave polygon tessellated (ODD rule) and drawn through
    glBegin/glVertex3dv/glEnd callbacks, gluDeleteTess; 320x240."""
    _ortho(gl, glu, BENCH_W, BENCH_H)
    gl.glColor3f(0.8, 0.6, 0.3)
    tess = _new_tess(gl, glu)
    _polygon(glu, tess, [bench_polygon_1000()])
    glu.gluDeleteTess(tess)
