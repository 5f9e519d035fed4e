"""Evaluators: Bezier curves and surfaces through glMap1/glMap2, drawn with glEvalMesh (every mode),
glEvalCoord and glEvalPoint; GL_AUTO_NORMAL under lighting, rational (VERTEX_4) maps, evaluated
colours and texture coordinates, which map wins where several are enabled, maps inside display
lists (the control points copied when the list compiles), GL_EVAL_BIT, and the errors Mesa gives
for bad maps, grids and meshes, read with glGetError.

The redbook programs (bezcurve.c, bezmesh.c, texturesurf.c) are kept with their control points
and their calls, drawn small.
"""
from __future__ import annotations

import math

import numpy as np

from . import scene
from .common import clear, load_ortho, setup_window

FEATURE = "evaluators"
SIZE = 48

# bezmesh.c / texturesurf.c: a 4x4 bicubic patch
PATCH = np.array([
    [[-1.5, -1.5, 4.0], [-0.5, -1.5, 2.0], [0.5, -1.5, -1.0], [1.5, -1.5, 2.0]],
    [[-1.5, -0.5, 1.0], [-0.5, -0.5, 3.0], [0.5, -0.5, 0.0], [1.5, -0.5, -1.0]],
    [[-1.5, 0.5, 4.0], [-0.5, 0.5, 0.0], [0.5, 0.5, 3.0], [1.5, 0.5, 4.0]],
    [[-1.5, 1.5, -2.0], [-0.5, 1.5, -2.0], [0.5, 1.5, 0.0], [1.5, 1.5, -1.0]]], dtype=np.float32)
# bezcurve.c: a cubic curve
CURVE = np.array([[-4.0, -4.0, 0.0], [-2.0, 4.0, 0.0], [2.0, -4.0, 0.0], [4.0, 4.0, 0.0]], dtype=np.float32)


def _patch_view(gl, size=SIZE):
    """bezmesh.c's view: glOrtho(-4, 4, -4, 4, -4, 4), the patch turned 85 degrees about (1, 1, 1)."""
    gl.glViewport(0, 0, size, size)
    load_ortho(gl, -4.0, 4.0, -4.0, 4.0, -4.0, 4.0)
    gl.glRotatef(85.0, 1.0, 1.0, 1.0)


def _bezmesh_lights(gl):
    """bezmesh.c's initlights."""
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, (0.2, 0.2, 0.2, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.0, 0.0, 2.0, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.6, 0.6, 0.6, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SHININESS, (50.0,))


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def eval_bezmesh(gl, glu, glut):
    """The redbook's bezmesh.c: a lit bicubic patch, its normals from GL_AUTO_NORMAL (de Casteljau
    derivatives), drawn with glEvalMesh2(GL_FILL) over a 20x20 grid."""
    clear(gl, (0.0, 0.0, 0.0, 1.0))
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, PATCH)
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glEnable(gl.GL_AUTO_NORMAL)
    gl.glMapGrid2f(20, 0.0, 1.0, 20, 0.0, 1.0)
    _bezmesh_lights(gl)
    _patch_view(gl)
    gl.glEvalMesh2(gl.GL_FILL, 0, 20, 0, 20)
    gl.glFlush()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def eval_bezcurve(gl, glu, glut):
    """The redbook's bezcurve.c: a cubic Bezier curve from 31 glEvalCoord1f calls in a
    GL_LINE_STRIP, and its control points as 5-pixel points."""
    clear(gl, (0.0, 0.0, 0.0, 1.0))
    gl.glViewport(0, 0, SIZE, SIZE)
    load_ortho(gl, -5.0, 5.0, -5.0, 5.0, -5.0, 5.0)
    gl.glShadeModel(gl.GL_FLAT)
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, CURVE)
    gl.glEnable(gl.GL_MAP1_VERTEX_3)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glBegin(gl.GL_LINE_STRIP)
    for i in range(31):
        gl.glEvalCoord1f(i / 30.0)
    gl.glEnd()
    gl.glPointSize(5.0)
    gl.glColor3f(1.0, 1.0, 0.0)
    gl.glBegin(gl.GL_POINTS)
    for point in CURVE:
        gl.glVertex3fv(point)
    gl.glEnd()
    gl.glPointSize(1.0)


def _stripes(size=16):
    """texturesurf.c's image, at size x size: sine and cosine ramps in the three channels."""
    i, j = np.meshgrid(np.arange(size), np.arange(size), indexing="ij")
    ti, tj = 2.0 * math.pi * i / size, 2.0 * math.pi * j / size
    image = np.stack([127 * (1 + np.sin(ti)), 127 * (1 + np.cos(2 * tj)), 127 * (1 + np.cos(ti + tj))], axis=2)
    return image.astype(np.uint8)


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def eval_texturesurf(gl, glu, glut):
    """The redbook's texturesurf.c: the patch with texture coordinates from a GL_MAP2_TEXTURE_COORD_2
    map (a bilinear 2x2 map over [0, 1]^2), GL_DECAL, flat shading, depth test."""
    clear(gl, (0.0, 0.0, 0.0, 1.0))
    texpts = np.array([[[0.0, 0.0], [0.0, 1.0]], [[1.0, 0.0], [1.0, 1.0]]], dtype=np.float32)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, PATCH)
    gl.glMap2f(gl.GL_MAP2_TEXTURE_COORD_2, 0.0, 1.0, 0.0, 1.0, texpts)
    gl.glEnable(gl.GL_MAP2_TEXTURE_COORD_2)
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glMapGrid2f(20, 0.0, 1.0, 20, 0.0, 1.0)
    gl.glTexEnvf(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_DECAL)
    for pname in (gl.GL_TEXTURE_WRAP_S, gl.GL_TEXTURE_WRAP_T):
        gl.glTexParameteri(gl.GL_TEXTURE_2D, pname, gl.GL_REPEAT)
    for pname in (gl.GL_TEXTURE_MAG_FILTER, gl.GL_TEXTURE_MIN_FILTER):
        gl.glTexParameteri(gl.GL_TEXTURE_2D, pname, gl.GL_NEAREST)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, 3, 16, 16, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, _stripes(16))
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glShadeModel(gl.GL_FLAT)
    _patch_view(gl)
    gl.glEvalMesh2(gl.GL_FILL, 0, 20, 0, 20)


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def eval_colour_maps(gl, glu, glut):
    """Evaluated colours: a GL_MAP2_COLOR_4 map (bicubic in u, linear in v) over a flat square of
    a GL_MAP2_VERTEX_3 map, and a GL_MAP1_COLOR_4 curve drawn by glEvalMesh1(GL_LINE); the current
    colour, set before, is left as it was (queried)."""
    setup_window(gl, SIZE, SIZE, (0.0, 0.0, 0.0, 1.0))
    square = np.array([[[4.0, 4.0, 0.0], [4.0, 34.0, 0.0]], [[44.0, 4.0, 0.0], [44.0, 34.0, 0.0]]], dtype=np.float32)
    colours = np.array([[[1.0, 0.0, 0.0, 1.0], [0.0, 0.0, 1.0, 1.0]], [[0.0, 1.0, 0.0, 1.0], [1.0, 1.0, 0.0, 1.0]],
                        [[0.0, 1.0, 1.0, 1.0], [1.0, 0.0, 1.0, 1.0]], [[1.0, 1.0, 1.0, 1.0], [0.2, 0.2, 0.2, 1.0]]],
                       dtype=np.float32)
    gl.glColor3f(0.25, 0.5, 0.75)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, square)
    gl.glMap2f(gl.GL_MAP2_COLOR_4, 0.0, 1.0, 0.0, 1.0, colours)
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glEnable(gl.GL_MAP2_COLOR_4)
    gl.glMapGrid2f(8, 0.0, 1.0, 4, 0.0, 1.0)
    gl.glEvalMesh2(gl.GL_FILL, 0, 8, 0, 4)
    # queried before any flush: Mesa garbles the current values once the mesh's vertices are
    # flushed (tests/test_evaluators.py, test_mesa_garbles_the_current_values_after_a_mesh)
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)
    line = np.array([[2.0, 40.0, 0.0], [16.0, 47.0, 0.0], [32.0, 36.0, 0.0], [46.0, 44.0, 0.0]], dtype=np.float32)
    line_colours = np.array([[1.0, 0.0, 0.0, 1.0], [0.0, 1.0, 0.0, 1.0], [0.0, 0.0, 1.0, 1.0]], dtype=np.float32)
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, line)
    gl.glMap1f(gl.GL_MAP1_COLOR_4, 0.0, 1.0, line_colours)
    gl.glEnable(gl.GL_MAP1_VERTEX_3)
    gl.glEnable(gl.GL_MAP1_COLOR_4)
    gl.glMapGrid1f(24, 0.0, 1.0)
    gl.glEvalMesh1(gl.GL_LINE, 0, 24)


def _wave(gl):
    """A 4x3 patch over the window's lower two thirds (window coordinates), GL_MAP2_VERTEX_3."""
    points = np.array([[[x, y, 0.0] for y in (2.0, 10.0, 18.0)] for x in (2.0, 8.0, 10.0, 14.0)], dtype=np.float32)
    points[1, 1, 1] += 6.0
    points[2, 0, 1] -= 2.0
    return points


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def eval_mesh_modes(gl, glu, glut):
    """One patch (orders 4 x 3) drawn by glEvalMesh2 in GL_POINT, GL_LINE and GL_FILL side by side,
    with a grid over part of its domain and index ranges inside and past the grid; a 1D curve by
    glEvalMesh1 in GL_POINT and GL_LINE; an empty range draws nothing."""
    setup_window(gl, SIZE, SIZE, (0.0, 0.0, 0.0, 1.0))
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, _wave(gl))
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glMapGrid2f(6, 0.0, 1.0, 5, 0.0, 1.0)
    for k, (mode, colour) in enumerate(((gl.GL_POINT, (1.0, 1.0, 0.0)), (gl.GL_LINE, (0.0, 1.0, 1.0)),
                                        (gl.GL_FILL, (1.0, 0.5, 0.0)))):
        gl.glLoadIdentity()
        gl.glTranslatef(16.0 * k, 20.0, 0.0)
        gl.glColor3f(*colour)
        gl.glEvalMesh2(mode, 0, 6, 0, 5)
    gl.glLoadIdentity()
    gl.glMapGrid2f(4, 0.25, 1.25, 4, -0.25, 0.75)       # a grid past the map's domain
    gl.glColor3f(0.6, 0.6, 1.0)
    gl.glEvalMesh2(gl.GL_FILL, 1, 4, 0, 3)
    gl.glEvalMesh2(gl.GL_FILL, 3, 1, 0, 3)               # i2 < i1: nothing
    gl.glTranslatef(28.0, 0.0, 0.0)
    gl.glEvalMesh2(gl.GL_LINE, -1, 5, 2, 2)
    gl.glLoadIdentity()
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, -1.0, 1.0, np.array([[30.0, 2.0, 0.0], [38.0, 20.0, 0.0], [46.0, 2.0, 0.0]],
                                                       dtype=np.float32))
    gl.glEnable(gl.GL_MAP1_VERTEX_3)
    gl.glMapGrid1f(10, -1.0, 1.0)
    gl.glColor3f(1.0, 0.0, 1.0)
    gl.glEvalMesh1(gl.GL_LINE, 0, 10)
    gl.glTranslatef(0.0, 3.0, 0.0)
    gl.glColor3f(0.0, 1.0, 0.0)
    gl.glEvalMesh1(gl.GL_POINT, 0, 10)
    gl.glEvalMesh1(gl.GL_POINT, 5, 4)


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def eval_coords_points(gl, glu, glut):
    """glEvalCoord1/2 in their f, d and v forms and glEvalPoint1/2, between glBegin and glEnd and
    mixed with glVertex; a normal map under lighting for the evaluated vertices only (the others
    take the current normal, which the evaluation leaves alone, as the current texture coordinate
    and colour: queried); glEvalCoord with no vertex map gives no vertex."""
    setup_window(gl, SIZE, SIZE, (0.0, 0.0, 0.0, 1.0))
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, _wave(gl))
    gl.glMap2f(gl.GL_MAP2_NORMAL, 0.0, 1.0, 0.0, 1.0,
               np.array([[[0.0, 0.0, 1.0], [1.0, 0.0, 0.3]], [[0.0, 1.0, 0.3], [-0.5, -0.5, 1.0]]], dtype=np.float32))
    gl.glMap2f(gl.GL_MAP2_TEXTURE_COORD_2, 0.0, 1.0, 0.0, 1.0, np.ones((2, 2, 2), dtype=np.float32))
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glEnable(gl.GL_MAP2_NORMAL)
    gl.glEnable(gl.GL_MAP2_TEXTURE_COORD_2)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_NORMALIZE)
    gl.glNormal3f(0.0, 0.6, 0.8)
    gl.glTexCoord2f(0.25, 0.5)
    gl.glBegin(gl.GL_TRIANGLE_STRIP)
    gl.glEvalCoord2f(0.0, 0.0)
    gl.glEvalCoord2d(0.0, 1.0)
    gl.glVertex3f(24.0, 2.0, 0.0)
    gl.glEvalCoord2fv((0.7, 0.9))
    gl.glEvalCoord2dv([1.0, 0.0])
    gl.glEvalCoord2f(1.0, 1.0)
    gl.glEnd()
    gl.glGetFloatv(gl.GL_CURRENT_NORMAL)
    gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glMapGrid2f(4, 0.0, 1.0, 2, 0.0, 1.0)
    gl.glTranslatef(28.0, 2.0, 0.0)
    gl.glColor3f(1.0, 1.0, 0.0)
    gl.glPointSize(3.0)
    gl.glBegin(gl.GL_POINTS)
    for i in range(5):
        for j in range(3):
            gl.glEvalPoint2(i, j)
    gl.glEnd()
    gl.glPointSize(1.0)
    gl.glLoadIdentity()
    gl.glMap1d(gl.GL_MAP1_VERTEX_4, 0.0, 2.0, np.array([[2.0, 46.0, 0.0, 1.0], [23.0, 20.0, 0.0, 0.5],
                                                       [46.0, 46.0, 0.0, 1.0]]))
    gl.glEnable(gl.GL_MAP1_VERTEX_4)
    gl.glMapGrid1d(12, 0.0, 2.0)
    gl.glColor3f(0.0, 1.0, 1.0)
    gl.glBegin(gl.GL_LINE_STRIP)
    for i in range(13):
        gl.glEvalPoint1(i)
    gl.glEvalCoord1d(0.25)
    gl.glEvalCoord1fv([0.5])
    gl.glEvalCoord1dv((1.5,))
    gl.glEnd()
    gl.glDisable(gl.GL_MAP1_VERTEX_4)
    gl.glBegin(gl.GL_LINES)
    gl.glVertex2f(2.0, 30.0)
    gl.glEvalCoord1f(0.5)             # no vertex map: no vertex
    gl.glVertex2f(20.0, 36.0)
    gl.glEnd()
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)


def _quarter_cylinder():
    """A rational quadratic (x) linear patch: a quarter of a cylinder, weights 1, sqrt(1/2), 1
    (the middle control points are given premultiplied by their weight, as GL_MAP2_VERTEX_4 takes them)."""
    w = math.sqrt(0.5)
    arc = [(1.0, 0.0, 1.0), (w, w, w), (0.0, 1.0, 1.0)]
    return np.array([[[x, y, z * weight, weight] for z in (-1.0, 1.0)]
                     for (x, y, weight) in arc], dtype=np.float32)


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def eval_rational(gl, glu, glut):
    """Rational maps: a lit quarter cylinder from a GL_MAP2_VERTEX_4 map (its GL_AUTO_NORMAL normals
    from the derivatives of the projected point), which wins over an enabled GL_MAP2_VERTEX_3, and
    a circular arc from a GL_MAP1_VERTEX_4 map as a line strip."""
    clear(gl, (0.0, 0.0, 0.0, 1.0))
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glViewport(0, 0, SIZE, SIZE)
    load_ortho(gl, -1.5, 1.5, -1.5, 1.5, -3.0, 3.0)
    gl.glRotatef(30.0, 1.0, 0.0, 0.0)
    gl.glRotatef(-20.0, 0.0, 1.0, 0.0)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, PATCH)
    gl.glMap2f(gl.GL_MAP2_VERTEX_4, 0.0, 1.0, 0.0, 1.0, _quarter_cylinder())
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glEnable(gl.GL_MAP2_VERTEX_4)
    gl.glEnable(gl.GL_AUTO_NORMAL)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.2, 0.8, 0.3, 1.0))
    gl.glMapGrid2f(12, 0.0, 1.0, 3, 0.0, 1.0)
    gl.glEvalMesh2(gl.GL_FILL, 0, 12, 0, 3)
    gl.glDisable(gl.GL_LIGHTING)
    w = math.sqrt(0.5)
    gl.glMap1f(gl.GL_MAP1_VERTEX_4, 0.0, 1.0, np.array([[-1.4, -0.4, 0.0, 1.0], [-1.4 * w, 0.6 * w, 0.0, w],
                                                       [-0.4, 0.6, 0.0, 1.0]], dtype=np.float32))
    gl.glEnable(gl.GL_MAP1_VERTEX_4)
    gl.glMapGrid1f(16, 0.0, 1.0)
    gl.glColor3f(1.0, 1.0, 0.0)
    gl.glEvalMesh1(gl.GL_LINE, 0, 16)


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def eval_priorities(gl, glu, glut):
    """Which map acts where several are enabled: the highest texture-coordinate map (4 over 3, 2,
    1), VERTEX_4 over VERTEX_3, AUTO_NORMAL over a NORMAL map; a 1D texture-coordinate map's
    missing components (0, 0, 1); GL_MAP*_INDEX stored but read by nothing in RGBA."""
    setup_window(gl, SIZE, SIZE, (0.0, 0.0, 0.0, 1.0))
    ramp = np.array([[255, 0, 0], [0, 255, 0], [0, 0, 255], [255, 255, 255]], dtype=np.uint8)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 4, 1, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, ramp)
    for pname in (gl.GL_TEXTURE_MAG_FILTER, gl.GL_TEXTURE_MIN_FILTER):
        gl.glTexParameteri(gl.GL_TEXTURE_2D, pname, gl.GL_NEAREST)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_2D)
    square = np.array([[[2.0, 2.0, 0.0], [2.0, 22.0, 0.0]], [[22.0, 2.0, 0.0], [22.0, 22.0, 0.0]]], dtype=np.float32)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, square)
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    # s runs 0..1 across u in each map; the higher maps scale it down, so the winner shows
    for k, target in enumerate((gl.GL_MAP2_TEXTURE_COORD_1, gl.GL_MAP2_TEXTURE_COORD_2,
                                gl.GL_MAP2_TEXTURE_COORD_3, gl.GL_MAP2_TEXTURE_COORD_4)):
        size = k + 1
        points = np.zeros((2, 2, size), dtype=np.float32)
        points[1, :, 0] = 1.0 / size
        if size == 4:
            points[..., 3] = 1.0
        gl.glMap2f(target, 0.0, 1.0, 0.0, 1.0, points)
    for target in (gl.GL_MAP2_TEXTURE_COORD_1, gl.GL_MAP2_TEXTURE_COORD_3, gl.GL_MAP2_TEXTURE_COORD_2):
        gl.glEnable(target)
    gl.glMap2f(gl.GL_MAP2_INDEX, 0.0, 1.0, 0.0, 1.0, np.full((2, 2, 1), 3.0, dtype=np.float32))
    gl.glEnable(gl.GL_MAP2_INDEX)
    gl.glMapGrid2f(4, 0.0, 1.0, 1, 0.0, 1.0)
    gl.glEvalMesh2(gl.GL_FILL, 0, 4, 0, 1)           # TEXTURE_COORD_3 wins
    gl.glTranslatef(24.0, 0.0, 0.0)
    gl.glEnable(gl.GL_MAP2_TEXTURE_COORD_4)
    gl.glEvalMesh2(gl.GL_FILL, 0, 4, 0, 1)           # TEXTURE_COORD_4 wins
    gl.glDisable(gl.GL_MAP2_TEXTURE_COORD_4)
    gl.glDisable(gl.GL_MAP2_TEXTURE_COORD_3)
    gl.glDisable(gl.GL_MAP2_TEXTURE_COORD_2)
    gl.glTranslatef(-24.0, 24.0, 0.0)
    gl.glEvalMesh2(gl.GL_FILL, 0, 4, 0, 1)           # TEXTURE_COORD_1: (s, 0, 0, 1)
    gl.glDisable(gl.GL_TEXTURE_2D)
    gl.glDisable(gl.GL_MAP2_TEXTURE_COORD_1)
    # VERTEX_4 (a square moved right by w = 2 halving it) over VERTEX_3, AUTO_NORMAL over NORMAL
    homogeneous = np.array([[[48.0, 4.0, 0.0, 2.0], [48.0, 44.0, 0.0, 2.0]],
                            [[88.0, 4.0, 0.0, 2.0], [88.0, 44.0, 0.0, 2.0]]], dtype=np.float32)
    gl.glTranslatef(0.0, -24.0, 0.0)
    gl.glMap2f(gl.GL_MAP2_VERTEX_4, 0.0, 1.0, 0.0, 1.0, homogeneous)
    gl.glMap2f(gl.GL_MAP2_NORMAL, 0.0, 1.0, 0.0, 1.0, np.full((2, 2, 3), -1.0, dtype=np.float32))
    gl.glEnable(gl.GL_MAP2_VERTEX_4)
    gl.glEnable(gl.GL_MAP2_NORMAL)
    gl.glEnable(gl.GL_AUTO_NORMAL)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glMapGrid2f(2, 0.0, 1.0, 2, 0.0, 1.0)
    gl.glTranslatef(0.0, 24.0, 0.0)
    gl.glEvalMesh2(gl.GL_FILL, 0, 2, 0, 2)


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def eval_display_list(gl, glu, glut):
    """Evaluators inside display lists: a list holding glMap2f (its control points copied at
    compilation: the array is changed after it), glMapGrid2f and glEvalMesh2, called twice; a
    list of glEvalCoord calls in a glBegin/glEnd; GL_COMPILE_AND_EXECUTE of a glEvalMesh1; maps
    set after the list are replaced when it runs."""
    setup_window(gl, SIZE, SIZE, (0.0, 0.0, 0.0, 1.0))
    points = _wave(gl)
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, points)
    gl.glMapGrid2f(5, 0.0, 1.0, 4, 0.0, 1.0)
    gl.glEvalMesh2(gl.GL_FILL, 0, 5, 0, 4)
    gl.glEndList()
    points[:, :, 1] += 20.0
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, points)    # replaced by the list's
    gl.glColor3f(1.0, 0.5, 0.0)
    gl.glCallList(1)
    gl.glTranslatef(16.0, 4.0, 0.0)
    gl.glColor3f(0.0, 0.5, 1.0)
    gl.glCallList(1)
    gl.glLoadIdentity()
    gl.glNewList(2, gl.GL_COMPILE)
    gl.glBegin(gl.GL_LINE_STRIP)
    for i in range(9):
        gl.glEvalCoord2f(i / 8.0, 0.5)
    gl.glEnd()
    gl.glEndList()
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glTranslatef(0.0, 24.0, 0.0)
    gl.glCallList(2)
    gl.glTranslatef(24.0, 0.0, 0.0)
    gl.glCallList(2)
    gl.glLoadIdentity()
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, np.array([[2.0, 46.0, 0.0], [24.0, 30.0, 0.0], [46.0, 46.0, 0.0]],
                                                     dtype=np.float32))
    gl.glEnable(gl.GL_MAP1_VERTEX_3)
    gl.glMapGrid1f(8, 0.0, 1.0)
    gl.glNewList(3, gl.GL_COMPILE_AND_EXECUTE)
    gl.glColor3f(0.0, 1.0, 0.0)
    gl.glEvalMesh1(gl.GL_LINE, 0, 8)
    gl.glEndList()
    gl.glTranslatef(0.0, -3.0, 0.0)
    gl.glCallList(3)


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def eval_attrib(gl, glu, glut):
    """GL_EVAL_BIT: glPushAttrib saves the map enables, GL_AUTO_NORMAL and both grids (not the maps
    themselves); changes made after the push are undone by glPopAttrib; the state is queried
    before and after, and the mesh drawn with what is restored."""
    setup_window(gl, SIZE, SIZE, (0.0, 0.0, 0.0, 1.0))
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, _wave(gl))
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glMapGrid2f(3, 0.0, 1.0, 2, 0.0, 1.0)
    gl.glMapGrid1f(7, -1.0, 2.0)
    gl.glPushAttrib(gl.GL_EVAL_BIT)
    gl.glDisable(gl.GL_MAP2_VERTEX_3)
    gl.glEnable(gl.GL_MAP1_COLOR_4)
    gl.glEnable(gl.GL_AUTO_NORMAL)
    gl.glMapGrid2f(9, 0.0, 0.5, 9, 0.0, 0.5)
    gl.glMapGrid1d(2, 0.0, 1.0)
    moved = _wave(gl)
    moved[..., 0] += 20.0
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, moved)     # a map: not restored
    gl.glIsEnabled(gl.GL_MAP2_VERTEX_3), gl.glIsEnabled(gl.GL_AUTO_NORMAL)
    gl.glGetFloatv(gl.GL_MAP2_GRID_DOMAIN), gl.glGetIntegerv(gl.GL_MAP2_GRID_SEGMENTS)
    gl.glPopAttrib()
    gl.glIsEnabled(gl.GL_MAP2_VERTEX_3), gl.glIsEnabled(gl.GL_MAP1_COLOR_4), gl.glIsEnabled(gl.GL_AUTO_NORMAL)
    gl.glGetFloatv(gl.GL_MAP2_GRID_DOMAIN), gl.glGetIntegerv(gl.GL_MAP2_GRID_SEGMENTS)
    gl.glGetDoublev(gl.GL_MAP1_GRID_DOMAIN), gl.glGetIntegerv(gl.GL_MAP1_GRID_SEGMENTS)
    gl.glGetIntegerv(gl.GL_MAX_EVAL_ORDER)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glEvalMesh2(gl.GL_LINE, 0, 3, 0, 2)
    gl.glTranslatef(0.0, 24.0, 0.0)
    gl.glEvalMesh2(gl.GL_FILL, 0, 3, 0, 2)


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def eval_errors(gl, glu, glut):
    """Mesa's evaluator errors, each read with glGetError: orders 0 and 31 (GL_MAX_EVAL_ORDER is
    30), u1 == u2 and v1 == v2 (equal once converted to float), strides below the target's
    components, targets that are not maps (and a MAP1 target given to glMap2), glMap with a
    texture unit other than 0 active, glMapGrid with no segments, glEvalMesh modes that are not
    allowed, evaluator calls between glBegin and glEnd; a failed glMap leaves the map as it was."""
    setup_window(gl, SIZE, SIZE, (0.0, 0.0, 0.0, 1.0))
    gl.glGetError()
    good1 = np.array([[2.0, 2.0, 0.0], [24.0, 46.0, 0.0], [46.0, 2.0, 0.0]], dtype=np.float32)
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, good1)
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, np.zeros((0, 3), dtype=np.float32))
    gl.glGetError()
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, np.zeros((31, 3), dtype=np.float32))
    gl.glGetError()
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.5, 0.5, good1)
    gl.glGetError()
    gl.glMap1d(gl.GL_MAP1_VERTEX_3, 1.0, 1.0 + 1e-12, good1.astype(np.float64))
    gl.glGetError()
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, np.zeros((3, 2), dtype=np.float32))      # stride 2 < 3
    gl.glGetError()
    gl.glMap1f(gl.GL_MAP1_COLOR_4, 0.0, 1.0, np.zeros((3, 3), dtype=np.float32))       # stride 3 < 4
    gl.glGetError()
    gl.glMap1f(0x1234, 0.0, 1.0, good1)
    gl.glGetError()
    gl.glMap1f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, good1)
    gl.glGetError()
    gl.glMap1f(0x1234, 0.0, 0.0, good1)               # two faults: the range is checked first
    gl.glGetError()
    patch = _wave(gl)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, patch)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 1.0, 1.0, patch)
    gl.glGetError()
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, np.zeros((2, 31, 3), dtype=np.float32))
    gl.glGetError()
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, np.zeros((2, 2, 2), dtype=np.float32))
    gl.glGetError()
    gl.glMap2f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, 0.0, 1.0, patch)
    gl.glGetError()
    gl.glMap2d(gl.GL_MAP2_COLOR_4, 0.0, 1.0, 0.0, 1.0, np.zeros((2, 2, 3)))
    gl.glGetError()
    gl.glActiveTexture(gl.GL_TEXTURE1)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, patch * 0.5)
    gl.glGetError()
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, good1 * 0.5)
    gl.glGetError()
    gl.glActiveTexture(gl.GL_TEXTURE0)
    gl.glMapGrid1f(0, 0.0, 1.0)
    gl.glGetError()
    gl.glMapGrid2f(4, 0.0, 1.0, -1, 0.0, 1.0)
    gl.glGetError()
    gl.glMapGrid2d(0, 0.0, 1.0, 4, 0.0, 1.0)
    gl.glGetError()
    gl.glGetIntegerv(gl.GL_MAP2_GRID_SEGMENTS), gl.glGetIntegerv(gl.GL_MAP1_GRID_SEGMENTS)
    gl.glEvalMesh1(gl.GL_FILL, 0, 4)
    gl.glGetError()
    gl.glEvalMesh2(gl.GL_LINE_STRIP, 0, 4, 0, 4)
    gl.glGetError()
    gl.glEvalMesh2(gl.GL_POINTS, 0, 4, 0, 4)              # GL_POINTS (0) is not GL_POINT
    gl.glGetError()
    gl.glGetMapfv(0x1234, gl.GL_ORDER, np.zeros(2, dtype=np.float32))
    gl.glGetError()
    gl.glGetMapfv(gl.GL_MAP1_VERTEX_3, 0x1234, np.zeros(2, dtype=np.float32))
    gl.glGetError()
    gl.glBegin(gl.GL_POINTS)
    gl.glMapGrid1f(2, 0.0, 1.0)
    gl.glEnd()
    gl.glGetError()
    gl.glBegin(gl.GL_POINTS)
    gl.glEvalMesh1(gl.GL_POINT, 0, 2)
    gl.glEnd()
    gl.glGetError()
    gl.glGetIntegerv(gl.GL_MAP1_GRID_SEGMENTS)
    # what the failed calls left: the good maps, drawn
    gl.glEnable(gl.GL_MAP1_VERTEX_3)
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glMapGrid1f(12, 0.0, 1.0)
    gl.glMapGrid2f(4, 0.0, 1.0, 4, 0.0, 1.0)
    gl.glColor3f(1.0, 1.0, 0.0)
    gl.glEvalMesh1(gl.GL_LINE, 0, 12)
    gl.glTranslatef(24.0, 24.0, 0.0)
    gl.glColor3f(0.0, 1.0, 1.0)
    gl.glEvalMesh2(gl.GL_FILL, 0, 4, 0, 4)
    gl.glGetError()


# ---------------------------------------------------------------------------------------------
# bench: a 64x64 evaluated mesh (conformance/bench.py), the maps set once, the mesh each frame

BENCH_W, BENCH_H = 320, 240


def bench_mesh_setup(gl, glu, glut):
    """bezmesh.c's lit patch with GL_AUTO_NORMAL, its grid 64 x 64 (4,225 points, 8,192 triangles)."""
    gl.glViewport(0, 0, BENCH_W, BENCH_H)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, PATCH)
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glEnable(gl.GL_AUTO_NORMAL)
    gl.glMapGrid2f(64, 0.0, 1.0, 64, 0.0, 1.0)
    _bezmesh_lights(gl)
    load_ortho(gl, -4.0 * BENCH_W / BENCH_H, 4.0 * BENCH_W / BENCH_H, -4.0, 4.0, -4.0, 4.0)
    gl.glRotatef(85.0, 1.0, 1.0, 1.0)


def bench_mesh_frame(gl, glu, glut):
    clear(gl, (0.0, 0.0, 0.0, 1.0))
    gl.glEvalMesh2(gl.GL_FILL, 0, 64, 0, 64)
