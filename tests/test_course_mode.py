"""The course mode of the lighting stage: softrender.Context(w, h, lighting_model="course").

The course text simplifies the lighting model: with `light` the sum over the enabled lights of
max(n . L, 0) times the light's diffuse colour (n the unit eye-space normal, L the unit vector to
the light) and alpha 1,

    without GL_COLOR_MATERIAL:  colour = light * (0.8, 0.8, 0.8, 1) + (0.2, 0.2, 0.2, 0)
    with GL_COLOR_MATERIAL:     colour = light * current colour

clamped to [0, 1]. These tests compute the formulas here, in float64 with their own vector code,
and compare them with what the engine draws: large flat-shaded quads (each quad one lit colour),
read back with glReadPixels. The 8-bit conversion is OpenGL's (round half to even), so the
expected value is round(255 * c); float32 arithmetic in the engine allows 1 step of difference.
"""
from __future__ import annotations

import numpy as np
import pytest

import softrender
from softrender import GL

W, H = 64, 32


def course_colour(normal, lights, colour=None, modelview=np.eye(4), vertex=(0.0, 0.0, 0.0)):
    """The course's formula for one vertex: `lights` is a list of (position (4,), diffuse (3,))."""
    m = np.asarray(modelview, dtype=np.float64)
    n = np.linalg.inv(m[:3, :3]).T @ np.asarray(normal, dtype=np.float64)
    n = n / np.linalg.norm(n)
    v = (m @ np.array([*vertex, 1.0]))[:3]
    light = np.zeros(3)
    for position, diffuse in lights:
        p = np.asarray(position, dtype=np.float64)
        direction = p[:3] if p[3] == 0 else p[:3] / p[3] - v
        direction = direction / np.linalg.norm(direction)
        light += max(float(n @ direction), 0.0) * np.asarray(diffuse, dtype=np.float64)
    if colour is None:
        rgba = np.append(light * 0.8 + 0.2, 1.0)
    else:
        c = np.asarray(colour, dtype=np.float64)
        rgba = np.append(light * c[:3], c[3])
    return np.clip(rgba, 0.0, 1.0)


def to_8bit(rgba):
    return np.round(np.asarray(rgba) * 255.0).astype(int)     # numpy rounds half to even


@pytest.fixture
def ctx():
    context = softrender.Context(W, H, lighting_model="course")
    context.make_current()
    softrender.ERROR_CHECKING = True
    GL.glViewport(0, 0, W, H)
    GL.glClearColor(0.0, 0.0, 0.0, 0.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(0.0, W, 0.0, H, -10.0, 10.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glShadeModel(GL.GL_FLAT)
    GL.glEnable(GL.GL_LIGHTING)
    return context


def pixel(x, y):
    data = GL.glReadPixels(0, 0, W, H, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
    image = np.frombuffer(data, dtype=np.uint8).reshape(H, W, 4)
    return image[y, x].astype(int)


def flat_quad(x0, y0, size, normal, colour=None):
    """A quad whose provoking (last) vertex carries `normal` (and `colour`)."""
    GL.glBegin(GL.GL_QUADS)
    GL.glNormal3f(0.0, 0.0, 1.0)
    GL.glVertex3f(x0, y0, 0.0)
    GL.glVertex3f(x0 + size, y0, 0.0)
    GL.glVertex3f(x0 + size, y0 + size, 0.0)
    if colour is not None:
        GL.glColor4f(*colour)
    GL.glNormal3f(*normal)
    GL.glVertex3f(x0, y0 + size, 0.0)
    GL.glEnd()


def assert_close(actual, expected):
    assert np.abs(np.asarray(actual) - np.asarray(expected)).max() <= 1, (actual, expected)


NORMALS = [(0.0, 0.0, 1.0), (0.3, 0.4, 0.87), (-0.6, 0.2, 0.5), (0.0, 1.0, 0.2), (0.9, -0.3, 0.1),
           (0.0, 0.0, -1.0), (2.0, 1.0, 3.0)]


def test_default_model_is_opengl():
    assert softrender.Context(4, 4).state.light.model == "opengl"
    assert softrender.Context(4, 4, lighting_model="course").state.light.model == "course"
    with pytest.raises(ValueError):
        softrender.Context(4, 4, lighting_model="phong")


@pytest.mark.parametrize("normal", NORMALS)
def test_one_directional_light_without_colour_material(ctx, normal):
    position, diffuse = (0.2, 0.5, 1.0, 0.0), (1.0, 1.0, 1.0)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, list(position))
    GL.glEnable(GL.GL_LIGHT0)
    flat_quad(4, 4, 24, normal)
    assert_close(pixel(16, 16), to_8bit(course_colour(normal, [(position, diffuse)])))


@pytest.mark.parametrize("normal", NORMALS)
def test_colour_material_multiplies_the_colour(ctx, normal):
    position, diffuse = (-0.4, 0.3, 1.0, 0.0), (0.9, 0.8, 0.6)
    colour = (0.9, 0.5, 0.2, 0.75)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, list(position))
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, list(diffuse) + [1.0])
    GL.glEnable(GL.GL_LIGHT0)
    GL.glEnable(GL.GL_COLOR_MATERIAL)
    flat_quad(4, 4, 24, normal, colour)
    assert_close(pixel(16, 16), to_8bit(course_colour(normal, [(position, diffuse)], colour)))


def test_two_lights_add_and_clamp(ctx):
    lights = [((0.0, 0.0, 1.0, 0.0), (0.7, 0.9, 0.3)), ((1.0, 1.0, 1.0, 0.0), (0.8, 0.6, 0.4))]
    for i, (position, diffuse) in enumerate(lights):
        GL.glLightfv(GL.GL_LIGHT0 + i, GL.GL_POSITION, list(position))
        GL.glLightfv(GL.GL_LIGHT0 + i, GL.GL_DIFFUSE, list(diffuse) + [1.0])
        GL.glEnable(GL.GL_LIGHT0 + i)
    normal = (0.3, 0.3, 0.9)
    flat_quad(4, 4, 24, normal)
    expected = course_colour(normal, lights)
    assert expected[1] == 1.0          # green saturates: the clamp is part of the formula
    assert_close(pixel(16, 16), to_8bit(expected))


def test_positional_light_and_modelview(ctx):
    """A positional light (P/w - V) under a rotated, scaled modelview: the normal goes through the
    inverse transpose and is normalised, the light position is fixed in eye space at the call."""
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, [40.0, 20.0, 30.0, 2.0])   # eye space (20, 10, 15)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glTranslatef(32.0, 16.0, 0.0)
    GL.glRotatef(25.0, 0.0, 0.0, 1.0)
    GL.glScalef(1.5, 0.5, 1.0)
    m = GL.glGetDoublev(GL.GL_MODELVIEW_MATRIX).T
    normal = (0.4, 0.7, 0.6)
    GL.glBegin(GL.GL_QUADS)
    for x, y in ((-4, -4), (4, -4), (4, 4)):
        GL.glVertex3f(x, y, 0.0)
    GL.glNormal3f(*normal)
    GL.glVertex3f(-4.0, 4.0, 0.0)          # the provoking vertex
    GL.glEnd()
    expected = course_colour(normal, [((20.0, 10.0, 15.0, 1.0), (1.0, 1.0, 1.0))], modelview=m,
                             vertex=(-4.0, 4.0, 0.0))
    assert_close(pixel(32, 16), to_8bit(expected))


def test_materials_and_ambient_are_not_part_of_the_course_formula(ctx):
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, [0.0, 0.0, 1.0, 0.0])
    GL.glEnable(GL.GL_LIGHT0)
    GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_DIFFUSE, [0.1, 0.9, 0.1, 1.0])
    GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    GL.glMaterialf(GL.GL_FRONT_AND_BACK, GL.GL_SHININESS, 10.0)
    GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, [1.0, 0.0, 0.0, 1.0])
    normal = (0.5, 0.0, 0.8)
    flat_quad(4, 4, 24, normal)
    assert_close(pixel(16, 16), to_8bit(course_colour(normal, [((0.0, 0.0, 1.0, 0.0), (1.0, 1.0, 1.0))])))


def test_facing_away_gives_the_ambient_term(ctx):
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, [0.0, 0.0, 1.0, 0.0])
    GL.glEnable(GL.GL_LIGHT0)
    flat_quad(4, 4, 24, (0.0, 0.0, -1.0))
    assert_close(pixel(16, 16), [51, 51, 51, 255])      # 0.2 -> 51


def test_opengl_model_differs_from_the_course(ctx):
    """The same quad in OpenGL's model: 0.04 + 0.8 * n.L (default material, global ambient)."""
    normal = (0.3, 0.4, 0.87)
    other = softrender.Context(W, H)
    other.make_current()
    GL.glViewport(0, 0, W, H)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glOrtho(0.0, W, 0.0, H, -10.0, 10.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glShadeModel(GL.GL_FLAT)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    flat_quad(4, 4, 24, normal)
    n = np.asarray(normal) / np.linalg.norm(normal)
    opengl = 0.04 + 0.8 * max(n[2], 0.0)
    assert_close(pixel(16, 16)[:3], [round(opengl * 255)] * 3)
    course = course_colour(normal, [((0.0, 0.0, 1.0, 0.0), (1.0, 1.0, 1.0))])
    assert abs(round(course[0] * 255) - round(opengl * 255)) > 10
    ctx.make_current()


# -- the nearest texel: softrender.Context(w, h, texture_model="course") ------------------------
# OpenGL (and Mesa) take texel floor(u * size) for GL_NEAREST; the course text rounds u * size
# to the nearest integer (halves up). A 4-texel ramp of distinct values across a 64-pixel quad
# with coordinates 0..1 shows the difference: each pixel's texel by the course's formula.

RAMP = np.array([10, 90, 170, 250], np.uint8)


def _ramp_quad(model, wrap):
    context = softrender.Context(W, H, texture_model=model)
    context.make_current()
    GL.glViewport(0, 0, W, H)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(0.0, W, 0.0, H, -1.0, 1.0)
    GL.glBindTexture(GL.GL_TEXTURE_1D, 1)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glTexImage1D(GL.GL_TEXTURE_1D, 0, GL.GL_LUMINANCE, 4, 0, GL.GL_LUMINANCE, GL.GL_UNSIGNED_BYTE, RAMP)
    for pname, value in ((GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST), (GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST),
                         (GL.GL_TEXTURE_WRAP_S, wrap)):
        GL.glTexParameteri(GL.GL_TEXTURE_1D, pname, value)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE)
    GL.glEnable(GL.GL_TEXTURE_1D)
    GL.glBegin(GL.GL_QUADS)
    for x, y, s in ((0.0, 0.0, 0.0), (W, 0.0, 1.0), (W, H, 1.0), (0.0, H, 0.0)):
        GL.glTexCoord1f(s)
        GL.glVertex2f(x, y)
    GL.glEnd()
    data = GL.glReadPixels(0, 0, W, 1, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
    return np.frombuffer(bytes(data), np.uint8).reshape(W, 4)[:, 0].astype(int)


def _texels(rule, wrap):
    s = (np.arange(W) + 0.5) / W                      # the coordinate at each pixel centre
    i = rule(s * 4)
    i = i % 4 if wrap == GL.GL_REPEAT else np.clip(i, 0, 3)
    return RAMP[i].astype(int)


@pytest.mark.parametrize("wrap", [GL.GL_REPEAT, GL.GL_CLAMP_TO_EDGE])
def test_course_nearest_texel_rounds(wrap):
    assert _ramp_quad("course", wrap).tolist() == _texels(lambda u: np.floor(u + 0.5).astype(int), wrap).tolist()


@pytest.mark.parametrize("wrap", [GL.GL_REPEAT, GL.GL_CLAMP_TO_EDGE])
def test_opengl_nearest_texel_floors(wrap):
    assert _ramp_quad("opengl", wrap).tolist() == _texels(lambda u: np.floor(u).astype(int), wrap).tolist()


def test_course_texel_rule_differs_from_opengl():
    course, opengl = _ramp_quad("course", GL.GL_REPEAT), _ramp_quad("opengl", GL.GL_REPEAT)
    assert (course != opengl).sum() >= W // 2          # half of each texel's pixels move on


def test_texture_model_is_checked():
    with pytest.raises(ValueError):
        softrender.Context(4, 4, texture_model="rounded")
