"""GLU NURBS: surfaces, trimmed surfaces, curves, display modes and sampling methods as libGLU
draws them through GL's evaluators, and libGLU's errors through the GLU_ERROR callback.

On the reference each call is PyOpenGL's, on real libGLU 9.0.2 (its libnurbs) and Mesa.
"""
from __future__ import annotations

import numpy as np

from . import scene
from ..trace import CallbackRef
from .common import clear

FEATURE = "nurbs"
SIZE = 64


def _hill(nu=4, nv=4):
    """The redbook's surface.c control net: a 4x4 grid raised in the middle (nu x nv here)."""
    ctl = np.zeros((nu, nv, 3), dtype=np.float32)
    for u in range(nu):
        for v in range(nv):
            inner = 0 < u < nu - 1 and 0 < v < nv - 1
            ctl[u, v] = (2.0 * (u - (nu - 1) / 2), 2.0 * (v - (nv - 1) / 2), 3.0 if inner else -3.0)
    return ctl


_BEZIER_KNOTS = [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0]


def _lit_view(gl, glu, size=SIZE):
    """surface.c's set-up: a grey shiny material, light 0, depth test, perspective 45 degrees."""
    clear(gl, (0.0, 0.0, 0.0, 1.0))
    gl.glViewport(0, 0, size, size)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(45.0, 1.0, 3.0, 8.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.0, 0.0, -5.0)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.7, 0.7, 0.7, 1.0])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SHININESS, [100.0])
    for cap in (gl.GL_LIGHTING, gl.GL_LIGHT0, gl.GL_DEPTH_TEST, gl.GL_AUTO_NORMAL, gl.GL_NORMALIZE):
        gl.glEnable(cap)
    gl.glRotatef(330.0, 1.0, 0.0, 0.0)
    gl.glScalef(0.5, 0.5, 0.5)


def _flat_view(gl, glu, size=SIZE, extent=5.0):
    clear(gl, (0.0, 0.0, 0.0, 1.0))
    gl.glViewport(0, 0, size, size)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-extent, extent, -extent, extent, -extent, extent)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def nurbs_surface_hill(gl, glu, glut):
    """The redbook's surface.c: one bicubic Bezier-knotted NURBS patch, lit with GL_AUTO_NORMAL, sampling tolerance 25 (libGLU's fans along the sides and a glEvalMesh2 grid inside)."""
    _lit_view(gl, glu)
    nurb = glu.gluNewNurbsRenderer()
    glu.gluNurbsProperty(nurb, glu.GLU_SAMPLING_TOLERANCE, 25.0)
    glu.gluNurbsProperty(nurb, glu.GLU_DISPLAY_MODE, glu.GLU_FILL)
    glu.gluBeginSurface(nurb)
    glu.gluNurbsSurface(nurb, _BEZIER_KNOTS, _BEZIER_KNOTS, _hill(), gl.GL_MAP2_VERTEX_3)
    glu.gluEndSurface(nurb)
    glu.gluDeleteNurbsRenderer(nurb)


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def nurbs_surface_knots(gl, glu, glut):
    """A 6x5 net with interior knots (3x2 Bezier patches), a normal map of its own knots, rational weights on two points, default tolerance 50: libGLU's breakpoints, one glMap2f per quilt and patch, the sampling-rate subdivision of the steep patches."""
    _lit_view(gl, glu)
    gl.glDisable(gl.GL_AUTO_NORMAL)
    ctl = np.ones((6, 5, 4), dtype=np.float32)
    ctl[..., :3] = _hill(6, 5) * np.float32(0.8)
    ctl[2, 2] *= 2.0
    ctl[3, 1] *= 0.5
    normals = np.zeros((3, 3, 3), dtype=np.float32)
    normals[..., 2] = 1.0
    normals[1, 1] = (0.6, 0.3, 0.7)
    nurb = glu.gluNewNurbsRenderer()
    glu.gluBeginSurface(nurb)
    glu.gluNurbsSurface(nurb, [0, 0, 0, 1.5, 1.5, 1.5], [0, 0, 0, 2, 2, 2], normals, gl.GL_MAP2_NORMAL)
    glu.gluNurbsSurface(nurb, [0, 0, 0, 0, 0.5, 1.0, 1.5, 1.5, 1.5, 1.5], [0, 0, 0, 0, 1.0, 2, 2, 2, 2],
                        ctl, gl.GL_MAP2_VERTEX_4)
    glu.gluEndSurface(nurb)


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def nurbs_outline_polygon(gl, glu, glut):
    """GLU_OUTLINE_POLYGON: the hill's triangles as lines (glPolygonMode GL_LINE, glEvalMesh2 GL_LINE), unlit, over two patches; the polygon mode restored afterwards (a filled quad drawn last)."""
    _flat_view(gl, glu)
    gl.glRotatef(330.0, 1.0, 0.0, 0.0)
    gl.glScalef(0.7, 0.7, 0.7)
    gl.glColor3f(1.0, 0.8, 0.2)
    nurb = glu.gluNewNurbsRenderer()
    glu.gluNurbsProperty(nurb, glu.GLU_DISPLAY_MODE, glu.GLU_OUTLINE_POLYGON)
    glu.gluNurbsProperty(nurb, glu.GLU_SAMPLING_TOLERANCE, 60.0)
    glu.gluBeginSurface(nurb)
    glu.gluNurbsSurface(nurb, [0, 0, 0, 0, 1, 2, 2, 2, 2], _BEZIER_KNOTS, _hill(5, 4), gl.GL_MAP2_VERTEX_3)
    glu.gluEndSurface(nurb)
    gl.glLoadIdentity()
    gl.glColor3f(0.2, 0.4, 1.0)
    gl.glRectf(3.5, 3.5, 4.8, 4.8)


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def nurbs_outline_patch(gl, glu, glut):
    """GLU_OUTLINE_PATCH: only the sides of each Bezier patch of a 2x2-patch surface, as sampled line strips."""
    _flat_view(gl, glu)
    gl.glRotatef(320.0, 1.0, 0.0, 0.0)
    gl.glRotatef(20.0, 0.0, 0.0, 1.0)
    gl.glScalef(0.7, 0.7, 0.7)
    gl.glColor3f(0.3, 1.0, 0.4)
    nurb = glu.gluNewNurbsRenderer()
    glu.gluNurbsProperty(nurb, glu.GLU_DISPLAY_MODE, glu.GLU_OUTLINE_PATCH)
    glu.gluNurbsProperty(nurb, glu.GLU_SAMPLING_TOLERANCE, 10.0)
    glu.gluBeginSurface(nurb)
    glu.gluNurbsSurface(nurb, [0, 0, 0, 0, 1, 2, 2, 2, 2], [0, 0, 0, 0, 1, 2, 2, 2, 2], _hill(5, 5),
                        gl.GL_MAP2_VERTEX_3)
    glu.gluEndSurface(nurb)


def _quadrant(gl, index, size=SIZE):
    half = size // 2
    gl.glViewport((index % 2) * half, (index // 2) * half, half, half)


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def nurbs_sampling_methods(gl, glu, glut):
    """The hill under four sampling methods, one renderer each, lit: PARAMETRIC_ERROR (tolerance 0.25), DOMAIN_DISTANCE (U/V steps 6 and 3: libGLU's untrimmed grid shortcut), OBJECT_PATH_LENGTH (1.5) and OBJECT_PARAMETRIC_ERROR (0.1), each in a quarter of the window."""
    _lit_view(gl, glu)
    settings = [(glu.GLU_PARAMETRIC_ERROR, glu.GLU_PARAMETRIC_TOLERANCE, 0.25),
                (glu.GLU_DOMAIN_DISTANCE, glu.GLU_U_STEP, 6.0),
                (glu.GLU_OBJECT_PATH_LENGTH, glu.GLU_SAMPLING_TOLERANCE, 1.5),
                (glu.GLU_OBJECT_PARAMETRIC_ERROR, glu.GLU_PARAMETRIC_TOLERANCE, 0.1)]
    for index, (method, tolerance, value) in enumerate(settings):
        _quadrant(gl, index)
        nurb = glu.gluNewNurbsRenderer()
        glu.gluNurbsProperty(nurb, glu.GLU_SAMPLING_METHOD, method)
        glu.gluNurbsProperty(nurb, tolerance, value)
        glu.gluNurbsProperty(nurb, glu.GLU_V_STEP, 3.0)
        glu.gluBeginSurface(nurb)
        glu.gluNurbsSurface(nurb, _BEZIER_KNOTS, _BEZIER_KNOTS, _hill(), gl.GL_MAP2_VERTEX_3)
        glu.gluEndSurface(nurb)


@scene(feature=FEATURE, width=48, height=48)
def nurbs_circle(gl, glu, glut):
    """A rational quadratic NURBS circle (nine homogeneous points, weights 1 and 1/sqrt2, GL_MAP1_VERTEX_4, as proesch/nurbsCurve), beside a cubic curve with uneven knots, path-length sampled at 10 and 25 pixels."""
    _flat_view(gl, glu, 48, 5.0)
    w = np.float32(np.sqrt(0.5))
    circle = np.array([[1, 0, 0, 1], [w, w, 0, w], [0, 1, 0, 1], [-w, w, 0, w], [-1, 0, 0, 1],
                       [-w, -w, 0, w], [0, -1, 0, 1], [w, -w, 0, w], [1, 0, 0, 1]], dtype=np.float32)
    circle[:, :2] *= np.float32(2.5)
    nurb = glu.gluNewNurbsRenderer()
    glu.gluNurbsProperty(nurb, glu.GLU_SAMPLING_TOLERANCE, 10.0)
    gl.glColor3f(1.0, 1.0, 0.0)
    gl.glPushMatrix()
    gl.glTranslatef(-1.8, 1.5, 0.0)
    glu.gluBeginCurve(nurb)
    glu.gluNurbsCurve(nurb, [0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4], circle, gl.GL_MAP1_VERTEX_4)
    glu.gluEndCurve(nurb)
    gl.glPopMatrix()
    wave = np.array([[-4.5, -4.0, 0], [-3.5, -1.0, 0], [-2.0, -4.5, 0], [-0.5, 0.5, 0], [1.0, -4.0, 0],
                     [2.5, -0.5, 0], [4.5, -3.5, 0]], dtype=np.float32)
    glu.gluNurbsProperty(nurb, glu.GLU_SAMPLING_TOLERANCE, 25.0)
    gl.glColor3f(0.2, 1.0, 1.0)
    glu.gluBeginCurve(nurb)
    glu.gluNurbsCurve(nurb, [0, 0, 0, 0, 0.5, 2.0, 2.5, 4, 4, 4, 4], wave, gl.GL_MAP1_VERTEX_3)
    glu.gluEndCurve(nurb)


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def nurbs_curve_colors(gl, glu, glut):
    """A curve with a colour map beside its vertex map (two quilts of one curve: a glMap1f of each per segment), parametric-error sampling, and a curve in GLU_NURBS_TESSELLATOR mode whose vertices go back to glBegin/glVertex3fv/glEnd."""
    _flat_view(gl, glu)
    points = np.array([[-4, 4, 0], [-1, 0, 0], [1, 4.5, 0], [4, 1, 0], [2, -1, 0]], dtype=np.float32)
    colors = np.array([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1], [1, 1, 0, 1], [1, 0, 1, 1]], dtype=np.float32)
    knots = [0, 0, 0, 0, 1, 2, 2, 2, 2]
    nurb = glu.gluNewNurbsRenderer()
    glu.gluNurbsProperty(nurb, glu.GLU_SAMPLING_METHOD, glu.GLU_PARAMETRIC_ERROR)
    glu.gluNurbsProperty(nurb, glu.GLU_SAMPLING_TOLERANCE, 0.5)
    glu.gluBeginCurve(nurb)
    glu.gluNurbsCurve(nurb, knots, colors, gl.GL_MAP1_COLOR_4)
    glu.gluNurbsCurve(nurb, knots, points, gl.GL_MAP1_VERTEX_3)
    glu.gluEndCurve(nurb)
    tess = glu.gluNewNurbsRenderer()
    glu.gluNurbsProperty(tess, glu.GLU_NURBS_MODE, glu.GLU_NURBS_TESSELLATOR)
    glu.gluNurbsCallback(tess, glu.GLU_NURBS_BEGIN, gl.glBegin)
    glu.gluNurbsCallback(tess, glu.GLU_NURBS_VERTEX, gl.glVertex3fv)
    glu.gluNurbsCallback(tess, glu.GLU_NURBS_END, gl.glEnd)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glTranslatef(0.0, -4.5, 0.0)
    glu.gluBeginCurve(tess)
    glu.gluNurbsCurve(tess, knots, points, gl.GL_MAP1_VERTEX_3)
    glu.gluEndCurve(tess)


def _gl_matrix(m):
    """A matrix in GL's column-major order, as glGetFloatv returns it."""
    return [float(x) for x in np.asarray(m, dtype=np.float32).T.reshape(-1)]


def _perspective(fovy, near, far):
    f = 1.0 / np.tan(np.radians(fovy) / 2.0)
    return np.array([[f, 0, 0, 0], [0, f, 0, 0], [0, 0, (far + near) / (near - far), 2 * far * near / (near - far)],
                     [0, 0, -1, 0]])


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def nurbs_culling(gl, glu, glut):
    """GLU_CULLING with GLU_AUTO_LOAD_MATRIX off: gluLoadSamplingMatrices hands libGLU a projection narrower (20 degrees) than GL's (45), so the patches of a 4x4-patch hill that lie outside the narrow frustum are culled (never drawn) though GL would show them; a curve across the view loses its outer segments the same way."""
    _lit_view(gl, glu)
    gl.glScalef(0.7, 0.7, 0.7)
    c, s = np.cos(np.radians(330.0)), np.sin(np.radians(330.0))
    model = np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, -5.0], [0, 0, 0, 1]]) \
        @ np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1]]) @ np.diag([0.35, 0.35, 0.35, 1.0])
    nurb = glu.gluNewNurbsRenderer()
    glu.gluNurbsProperty(nurb, glu.GLU_CULLING, 1.0)
    glu.gluNurbsProperty(nurb, glu.GLU_AUTO_LOAD_MATRIX, 0.0)
    glu.gluLoadSamplingMatrices(nurb, _gl_matrix(model), _gl_matrix(_perspective(20.0, 3.0, 8.0)), [0, 0, SIZE, SIZE])
    knots = [0, 0, 0, 0, 1, 2, 3, 4, 4, 4, 4]
    glu.gluBeginSurface(nurb)
    glu.gluNurbsSurface(nurb, knots, knots, _hill(7, 7), gl.GL_MAP2_VERTEX_3)
    glu.gluEndSurface(nurb)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glColor3f(1.0, 0.3, 0.2)
    glu.gluBeginCurve(nurb)
    front = np.array([[2.0 * (u - 3), -2.0 + (u % 2), 3.0] for u in range(7)], dtype=np.float32)
    glu.gluNurbsCurve(nurb, knots, front, gl.GL_MAP1_VERTEX_3)
    glu.gluEndCurve(nurb)


_TRIM_EDGE = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.0, 0.0]], dtype=np.float32)
_TRIM_CURVE = np.array([[0.25, 0.5], [0.25, 0.75], [0.75, 0.75], [0.75, 0.5]], dtype=np.float32)
_TRIM_PWL = np.array([[0.75, 0.5], [0.5, 0.25], [0.25, 0.5]], dtype=np.float32)


_TRIMMED_DEVIATION = (
    "libGLU triangulates the trimmed region's boundary with its monotone-polygon sampler "
    "(nurbtess sampleMonoPoly: fans between the trim points and the grid), which softrender does not "
    "port: it cuts the region at the same irregular s values, grids each piece as libGLU does and draws "
    "the same glMapGrid2d/glEvalMesh2 blocks inside (identical calls, traced), but fills the boundary "
    "cells with 4x4 sub-cells kept by their centres. Measured against llvmpipe: frac_gt1 0.0898, "
    "frac_gt8 0.0557 (lighting interpolated over other triangles along the border rows and the hole), "
    "depth_max_diff 3175582 (pixels the hole's edge covers in one engine only); llvmpipe against "
    "softpipe: 0, 0 and 17. The scene keeps the default rule, so it fails until the sampler is built.")


@scene(feature=FEATURE, width=SIZE, height=SIZE, known_deviation=_TRIMMED_DEVIATION)
def nurbs_trimmed_surface(gl, glu, glut):
    """The redbook's trim.c: the hill with a hole cut by a loop of a NURBS trim curve and a pwl curve (clockwise), inside the outer pwl square (counterclockwise)."""
    _lit_view(gl, glu)
    nurb = glu.gluNewNurbsRenderer()
    glu.gluNurbsProperty(nurb, glu.GLU_SAMPLING_TOLERANCE, 25.0)
    glu.gluBeginSurface(nurb)
    glu.gluNurbsSurface(nurb, _BEZIER_KNOTS, _BEZIER_KNOTS, _hill(), gl.GL_MAP2_VERTEX_3)
    glu.gluBeginTrim(nurb)
    glu.gluPwlCurve(nurb, _TRIM_EDGE, glu.GLU_MAP1_TRIM_2)
    glu.gluEndTrim(nurb)
    glu.gluBeginTrim(nurb)
    glu.gluNurbsCurve(nurb, _BEZIER_KNOTS, _TRIM_CURVE, glu.GLU_MAP1_TRIM_2)
    glu.gluPwlCurve(nurb, _TRIM_PWL, glu.GLU_MAP1_TRIM_2)
    glu.gluEndTrim(nurb)
    glu.gluEndSurface(nurb)


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def nurbs_errors(gl, glu, glut):
    """libGLU's errors through the GLU_ERROR callback, each drawn as a bar as tall as its GLU_NURBS_ERRORn number (GLU_INVALID_ENUM and GLU_INVALID_VALUE as full bars of their own colours): bad order, too few knots, an empty range, decreasing knots, a knot repeated past the order, an end without a begin, a pwl curve outside a trim, a nested surface, a bad property, display mode and sampling method, a callback PyOpenGL has no type for (its ValueError); then a good curve drawn by the same renderer."""
    _flat_view(gl, glu)
    nurb = glu.gluNewNurbsRenderer()
    glu.gluNurbsCallback(nurb, glu.GLU_NURBS_ERROR, CallbackRef("nurbs_error_bars"))
    line = np.array([[-4, -4, 0], [-2, 4, 0], [2, -4, 0], [4, 4, 0]], dtype=np.float32)
    glu.gluBeginCurve(nurb)
    glu.gluNurbsCurve(nurb, [0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2], line, gl.GL_MAP1_VERTEX_3)  # order 7: 2
    glu.gluEndCurve(nurb)
    for knots in ([1, 1, 1, 1, 1, 1, 1, 1], [0, 0, 0, 0, 1, 0.5, 1, 1], [0, 0, 0, 0, 0, 1, 1, 1]):
        glu.gluBeginCurve(nurb)
        glu.gluNurbsCurve(nurb, knots, line, gl.GL_MAP1_VERTEX_3)
        glu.gluEndCurve(nurb)
    glu.gluEndCurve(nurb)                       # 7: no curve open
    glu.gluEndSurface(nurb)                     # 13: no surface open
    glu.gluEndTrim(nurb)                        # 17: no trim open
    glu.gluBeginSurface(nurb)
    glu.gluPwlCurve(nurb, _TRIM_PWL, glu.GLU_MAP1_TRIM_2)     # 19: pwl outside a trim
    glu.gluBeginSurface(nurb)                   # 27: a surface inside a surface
    glu.gluEndSurface(nurb)
    glu.gluNurbsProperty(nurb, 100, 1.0)        # GLU_INVALID_ENUM
    glu.gluNurbsProperty(nurb, glu.GLU_DISPLAY_MODE, 7.0)     # GLU_INVALID_VALUE
    glu.gluNurbsProperty(nurb, glu.GLU_SAMPLING_METHOD, 3.0)  # GLU_INVALID_VALUE
    glu.gluNurbsCallback(nurb, 100, CallbackRef("nurbs_error_bars"))  # PyOpenGL: ValueError
    gl.glColor3f(0.4, 0.8, 1.0)
    glu.gluBeginCurve(nurb)
    glu.gluNurbsCurve(nurb, _BEZIER_KNOTS, line, gl.GL_MAP1_VERTEX_3)
    glu.gluEndCurve(nurb)
