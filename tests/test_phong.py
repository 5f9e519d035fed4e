"""Phong shading (WIN_phong_shading): glShadeModel(GL_PHONG_WIN), softrender/pipeline/phong.py.

The pictures are checked against the lighting equation computed here in float64 from the spec
(a quad under an orthographic camera, so the eye position at a pixel centre is exact), against
what GL_SMOOTH draws where the extension says Phong draws as Gouraud, and against the course's
formulas in the course mode. The conformance scenes (conformance/scenes/phong.py) compare with
Mesa running the same equation as a GLSL program (reference/phong.py).
"""
from __future__ import annotations

import numpy as np
import pytest

import softrender
from softrender import GL, GLError, extensions

N = 32      # framebuffer side


def _context(model="opengl"):
    ctx = softrender.Context(N, N, lighting_model=model)
    ctx.make_current()
    softrender.ERROR_CHECKING = True
    GL.glViewport(0, 0, N, N)
    GL.glClearColor(0.0, 0.0, 0.0, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)           # the same fragment state as the scenes: one variant
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(0.0, N, 0.0, N, -10.0, 10.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    return ctx


def _pixels():
    data = GL.glReadPixels(0, 0, N, N, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
    return np.frombuffer(data, np.uint8).reshape(N, N, 4).astype(int)


def _quad(normal=(0.0, 0.0, 1.0), colours=None):
    GL.glBegin(GL.GL_QUADS)
    GL.glNormal3f(*normal)
    for k, (x, y) in enumerate(((0, 0), (N, 0), (N, N), (0, N))):
        if colours is not None:
            GL.glColor4f(*colours[k])
        GL.glVertex3f(x, y, 0.0)
    GL.glEnd()


LIGHT = (12.0, 20.0, 6.0, 1.0)          # a point light close above the quad


def _point_light(specular=True):
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, list(LIGHT))
    GL.glLightf(GL.GL_LIGHT0, GL.GL_LINEAR_ATTENUATION, 0.02)
    if specular:
        GL.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, [0.5, 0.5, 0.5, 1.0])
        GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 10.0)


def _expected_point_light():
    """The spec's lighting equation at every pixel centre of the quad (float64): default material
    (ambient 0.2, diffuse 0.8) with specular 0.5, shininess 10; light 0 (white) at LIGHT with
    linear attenuation 0.02; global ambient 0.2; infinite viewer."""
    y, x = np.mgrid[0:N, 0:N] + 0.5
    v = np.stack([x, y, np.zeros_like(x)], axis=-1)
    d = np.asarray(LIGHT[:3]) - v
    dist = np.linalg.norm(d, axis=-1)
    l = d / dist[..., None]
    att = 1.0 / (1.0 + 0.02 * dist)
    n = np.array([0.0, 0.0, 1.0])
    nl = l @ n
    h = l + np.array([0.0, 0.0, 1.0])
    nh = (h / np.linalg.norm(h, axis=-1)[..., None]) @ n
    spec = np.where(nl > 0, np.maximum(nh, 0.0) ** 10.0, 0.0)
    grey = 0.2 * 0.2 + att * (0.8 * np.maximum(nl, 0.0) + 0.5 * spec)    # light ambient is 0
    return np.round(np.clip(grey, 0.0, 1.0) * 255.0).astype(int)


def test_phong_evaluates_the_lighting_equation_per_pixel():
    _context()
    _point_light()
    GL.glShadeModel(GL.GL_PHONG_WIN)
    _quad()
    picture = _pixels()
    expected = _expected_point_light()
    for c in range(3):
        assert np.abs(picture[..., c] - expected).max() <= 1
    assert (picture[..., 3] == 255).all()


def test_gouraud_misses_the_light_in_the_middle():
    """What the per-pixel lighting buys: Gouraud interpolates the four dim corners."""
    _context()
    _point_light()
    _quad()
    gouraud = _pixels()[..., 0]
    assert np.abs(gouraud - _expected_point_light()).max() > 40


def test_smooth_and_flat_turn_it_off():
    for mode in (GL.GL_SMOOTH, GL.GL_FLAT):
        _context()
        _point_light()
        GL.glShadeModel(GL.GL_PHONG_WIN)
        assert GL.glGetIntegerv(GL.GL_SHADE_MODEL) == GL.GL_PHONG_WIN
        GL.glShadeModel(mode)
        assert GL.glGetIntegerv(GL.GL_SHADE_MODEL) == mode
        _quad()
        after = _pixels()
        _context()
        _point_light()
        GL.glShadeModel(mode)
        _quad()
        assert (after == _pixels()).all()


def test_without_lighting_it_is_smooth():
    colours = [(1, 0, 0, 1), (0, 1, 0, 1), (0, 0, 1, 1), (1, 1, 0, 0.5)]
    pictures = []
    for mode in (GL.GL_SMOOTH, GL.GL_PHONG_WIN):
        _context()
        GL.glShadeModel(mode)
        _quad(colours=colours)
        pictures.append(_pixels())
    assert (pictures[0] == pictures[1]).all()


def test_lines_and_points_are_lit_per_vertex():
    pictures = []
    for mode in (GL.GL_SMOOTH, GL.GL_PHONG_WIN):
        _context()
        _point_light()
        GL.glShadeModel(mode)
        GL.glBegin(GL.GL_LINES)
        GL.glNormal3f(0.0, 0.0, 1.0)
        GL.glVertex3f(1.0, 3.5, 0.0)
        GL.glVertex3f(31.0, 28.5, 0.0)
        GL.glEnd()
        GL.glPointSize(3.0)
        GL.glBegin(GL.GL_POINTS)
        GL.glVertex3f(20.5, 5.5, 0.0)
        GL.glEnd()
        pictures.append(_pixels())
    assert pictures[0].any() and (pictures[0] == pictures[1]).all()


def test_attribute_stack_restores_it():
    _context()
    GL.glShadeModel(GL.GL_PHONG_WIN)
    GL.glPushAttrib(GL.GL_LIGHTING_BIT)
    GL.glShadeModel(GL.GL_FLAT)
    GL.glPopAttrib()
    assert GL.glGetIntegerv(GL.GL_SHADE_MODEL) == GL.GL_PHONG_WIN


def test_errors():
    _context()
    with pytest.raises(GLError) as info:
        GL.glShadeModel(GL.GL_PHONG_HINT_WIN)       # not a shade model
    assert info.value.err == GL.GL_INVALID_ENUM
    assert GL.glGetIntegerv(GL.GL_SHADE_MODEL) == GL.GL_SMOOTH
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glShadeModel(GL.GL_PHONG_WIN)
    with pytest.raises(GLError) as info:
        GL.glEnd()
    assert info.value.err == GL.GL_INVALID_OPERATION
    assert GL.glGetIntegerv(GL.GL_SHADE_MODEL) == GL.GL_SMOOTH


def test_extension_is_listed():
    _context()
    assert "GL_WIN_phong_shading" in GL.glGetString(GL.GL_EXTENSIONS).decode().split()
    assert extensions.check_function("glInitPhongShadingWIN")()


def test_two_sided_uses_the_back_material_on_back_faces():
    """A clockwise quad (a back face) with two-sided lighting: the back material (blue) and the
    flipped normal, which faces the light; one-sided, the front material (red) and no diffuse."""
    for two_side, expected in ((1, (10, 10, 255)), (0, (51, 0, 0))):
        _context()
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)           # directional along +z
        GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, two_side)
        GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, [1.0, 0.0, 0.0, 1.0])
        GL.glMaterialfv(GL.GL_FRONT, GL.GL_AMBIENT, [1.0, 0.0, 0.0, 1.0])
        GL.glMaterialfv(GL.GL_BACK, GL.GL_DIFFUSE, [0.0, 0.0, 1.0, 1.0])
        GL.glShadeModel(GL.GL_PHONG_WIN)
        GL.glBegin(GL.GL_QUADS)
        GL.glNormal3f(0.0, 0.0, -1.0)
        for x, y in ((0, 0), (0, N), (N, N), (N, 0)):
            GL.glVertex3f(x, y, 0.0)
        GL.glEnd()
        # two-sided: 0.2 x 0.2 (global ambient x the back's default ambient) + the blue diffuse;
        # one-sided: 0.2 x the red ambient only
        assert (_pixels()[..., :3] == expected).all()


def test_course_mode_per_pixel():
    """lighting_model="course": light * (0.8, 0.8, 0.8) + 0.2 from max(n.L, 0) at each pixel."""
    _context("course")
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, list(LIGHT))
    GL.glShadeModel(GL.GL_PHONG_WIN)
    _quad()
    picture = _pixels()
    y, x = np.mgrid[0:N, 0:N] + 0.5
    d = np.stack([LIGHT[0] - x, LIGHT[1] - y, np.full_like(x, LIGHT[2])], axis=-1)
    nl = d[..., 2] / np.linalg.norm(d, axis=-1)
    expected = np.round(np.clip(np.maximum(nl, 0.0) * 0.8 + 0.2, 0.0, 1.0) * 255.0).astype(int)
    assert np.abs(picture[..., 0] - expected).max() <= 1
    assert picture[..., 0].max() - picture[..., 0].min() > 60       # lit in the middle


def test_pyopengl_extension_module():
    """`from OpenGL.GL.WIN.phong_shading import *` under softrender.pyopengl.install()."""
    import subprocess
    import sys
    program = ("import softrender, softrender.pyopengl\n"
               "softrender.pyopengl.install()\n"
               "softrender.Context(4, 4).make_current()\n"
               "from OpenGL.GL.WIN.phong_shading import glInitPhongShadingWIN, GL_PHONG_WIN\n"
               "print(glInitPhongShadingWIN(), int(GL_PHONG_WIN))\n")
    done = subprocess.run([sys.executable, "-c", program], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout.split() == ["True", str(0x80EA)]
