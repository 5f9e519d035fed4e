"""Lighting, normals and viewing through softrender's GL/GLU API, without Mesa: defaults, the
transforms glLight applies, errors, per-vertex materials, colour material, Mesa's modelview
inverse, two-sided face choice, separate specular colour, gluPerspective and gluLookAt.

(How the pictures compare with Mesa is the conformance scenes' job: conformance/scenes/lighting.py
and perspective.py.)
"""
from __future__ import annotations

import math

import numpy as np
import pytest

import softrender
from softrender import GL, GLU, GLError
from softrender.pipeline import lighting as stage

W = H = 32


@pytest.fixture
def ctx():
    context = softrender.Context(W, H)
    context.make_current()
    softrender.ERROR_CHECKING = True
    GL.glViewport(0, 0, W, H)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    return context


def read(x, y):
    data = GL.glReadPixels(0, 0, W, H, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
    return np.frombuffer(data, dtype=np.uint8).reshape(H, W, 4)[y, x].astype(int)


def quad(normal=(0.0, 0.0, 1.0), clockwise=False, z=0.0):
    GL.glNormal3f(*normal)
    corners = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
    if clockwise:
        corners.reverse()
    GL.glBegin(GL.GL_QUADS)
    for x, y in corners:
        GL.glVertex3f(x, y, z)
    GL.glEnd()


# -- defaults and queries --------------------------------------------------------------------

def test_light_defaults(ctx):
    assert list(GL.glGetLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE)) == [1, 1, 1, 1]
    assert list(GL.glGetLightfv(GL.GL_LIGHT0, GL.GL_SPECULAR)) == [1, 1, 1, 1]
    assert list(GL.glGetLightfv(GL.GL_LIGHT3, GL.GL_DIFFUSE)) == [0, 0, 0, 1]
    assert list(GL.glGetLightfv(GL.GL_LIGHT3, GL.GL_AMBIENT)) == [0, 0, 0, 1]
    assert list(GL.glGetLightfv(GL.GL_LIGHT7, GL.GL_POSITION)) == [0, 0, 1, 0]
    assert list(GL.glGetLightfv(GL.GL_LIGHT7, GL.GL_SPOT_DIRECTION)) == [0, 0, -1]
    assert GL.glGetLightfv(GL.GL_LIGHT0, GL.GL_SPOT_CUTOFF) == 180.0
    assert GL.glGetLightfv(GL.GL_LIGHT0, GL.GL_CONSTANT_ATTENUATION) == 1.0
    assert isinstance(GL.glGetLightfv(GL.GL_LIGHT0, GL.GL_SPOT_EXPONENT), np.float32)
    assert GL.glGetLightiv(GL.GL_LIGHT0, GL.GL_DIFFUSE).dtype == np.int32
    assert list(GL.glGetLightiv(GL.GL_LIGHT0, GL.GL_DIFFUSE)) == [2147483647] * 4
    assert GL.glGetIntegerv(GL.GL_MAX_LIGHTS) == 8


def test_material_and_model_defaults(ctx):
    assert np.allclose(GL.glGetMaterialfv(GL.GL_FRONT, GL.GL_AMBIENT), [0.2, 0.2, 0.2, 1])
    assert np.allclose(GL.glGetMaterialfv(GL.GL_BACK, GL.GL_DIFFUSE), [0.8, 0.8, 0.8, 1])
    assert GL.glGetMaterialfv(GL.GL_FRONT, GL.GL_SHININESS) == 0.0
    assert list(GL.glGetMaterialfv(GL.GL_FRONT, GL.GL_COLOR_INDEXES)) == [0, 1, 1]
    assert np.allclose(GL.glGetFloatv(GL.GL_LIGHT_MODEL_AMBIENT), [0.2, 0.2, 0.2, 1])
    assert GL.glGetIntegerv(GL.GL_LIGHT_MODEL_COLOR_CONTROL) == GL.GL_SINGLE_COLOR
    assert GL.glGetIntegerv(GL.GL_COLOR_MATERIAL_FACE) == GL.GL_FRONT_AND_BACK
    assert GL.glGetIntegerv(GL.GL_COLOR_MATERIAL_PARAMETER) == GL.GL_AMBIENT_AND_DIFFUSE
    assert list(GL.glGetFloatv(GL.GL_CURRENT_NORMAL)) == [0, 0, 1]


def test_position_and_spot_direction_use_the_modelview_at_the_call(ctx):
    GL.glTranslatef(1.0, 2.0, 3.0)
    GL.glRotatef(90.0, 0.0, 0.0, 1.0)
    GL.glLightfv(GL.GL_LIGHT1, GL.GL_POSITION, [1.0, 0.0, 0.0, 1.0])
    GL.glLightfv(GL.GL_LIGHT1, GL.GL_SPOT_DIRECTION, [1.0, 0.0, 0.0])
    GL.glLightfv(GL.GL_LIGHT2, GL.GL_POSITION, [1.0, 0.0, 0.0, 0.0])
    GL.glLoadIdentity()          # later matrix changes do not move them
    assert np.allclose(GL.glGetLightfv(GL.GL_LIGHT1, GL.GL_POSITION), [1.0, 3.0, 3.0, 1.0], atol=1e-6)
    assert np.allclose(GL.glGetLightfv(GL.GL_LIGHT1, GL.GL_SPOT_DIRECTION), [0.0, 1.0, 0.0], atol=1e-6)
    assert np.allclose(GL.glGetLightfv(GL.GL_LIGHT2, GL.GL_POSITION), [0.0, 1.0, 0.0, 0.0], atol=1e-6)


def test_normal_calls_and_integer_conversion(ctx):
    GL.glNormal3b(127, -128, 0)
    assert np.allclose(GL.glGetFloatv(GL.GL_CURRENT_NORMAL), [1.0, -1.0, 1 / 255], atol=1e-7)
    GL.glNormal3s(32767, -32768, 1)
    assert np.allclose(GL.glGetFloatv(GL.GL_CURRENT_NORMAL), [1.0, -1.0, 3 / 65535], atol=1e-9)
    GL.glNormal3dv([0.25, 0.5, -0.75])
    assert list(GL.glGetFloatv(GL.GL_CURRENT_NORMAL)) == [0.25, 0.5, -0.75]
    GL.glNormal(0.0, 1.0, 0.0)
    assert list(GL.glGetFloatv(GL.GL_CURRENT_NORMAL)) == [0.0, 1.0, 0.0]


# -- errors ----------------------------------------------------------------------------------

@pytest.mark.parametrize("call, code", [
    (lambda: GL.glLightfv(GL.GL_LIGHT0 + 8, GL.GL_DIFFUSE, [1, 1, 1, 1]), GL.GL_INVALID_ENUM),
    (lambda: GL.glLightf(GL.GL_LIGHT0, GL.GL_SHININESS, 1.0), GL.GL_INVALID_ENUM),
    (lambda: GL.glLightf(GL.GL_LIGHT0, GL.GL_SPOT_CUTOFF, 90.5), GL.GL_INVALID_VALUE),
    (lambda: GL.glLightf(GL.GL_LIGHT0, GL.GL_SPOT_CUTOFF, -1.0), GL.GL_INVALID_VALUE),
    (lambda: GL.glLightf(GL.GL_LIGHT0, GL.GL_SPOT_EXPONENT, 128.5), GL.GL_INVALID_VALUE),
    (lambda: GL.glLightf(GL.GL_LIGHT0, GL.GL_LINEAR_ATTENUATION, -0.5), GL.GL_INVALID_VALUE),
    (lambda: GL.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL, 0), GL.GL_INVALID_ENUM),
    (lambda: GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 128.5), GL.GL_INVALID_VALUE),
    (lambda: GL.glMaterialfv(GL.GL_LEFT, GL.GL_AMBIENT, [1, 1, 1, 1]), GL.GL_INVALID_ENUM),
    (lambda: GL.glColorMaterial(GL.GL_FRONT, GL.GL_SHININESS), GL.GL_INVALID_ENUM),
    (lambda: GL.glGetMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_AMBIENT), GL.GL_INVALID_ENUM),
    (lambda: GL.glNormalPointer(GL.GL_UNSIGNED_BYTE, 0, np.zeros(3, np.uint8)), GL.GL_INVALID_ENUM),
    (lambda: GL.glNormalPointer(GL.GL_FLOAT, -1, np.zeros(3, np.float32)), GL.GL_INVALID_VALUE),
    (lambda: GL.glFrustum(-1, 1, -1, 1, 0.0, 1.0), GL.GL_INVALID_VALUE),
    (lambda: GL.glFrustum(-1, 1, -1, 1, 1.0, 1.0), GL.GL_INVALID_VALUE),
    (lambda: GL.glFrustum(1, 1, -1, 1, 1.0, 2.0), GL.GL_INVALID_VALUE),
])
def test_bad_calls_raise_as_mesa(ctx, call, code):
    with pytest.raises(GLError) as info:
        call()
    assert info.value.err == code


def test_valid_boundaries_are_accepted(ctx):
    GL.glLightf(GL.GL_LIGHT0, GL.GL_SPOT_CUTOFF, 90.0)
    GL.glLightf(GL.GL_LIGHT0, GL.GL_SPOT_CUTOFF, 180.0)
    GL.glLightf(GL.GL_LIGHT0, GL.GL_SPOT_EXPONENT, 128.0)
    GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 128.0)
    assert GL.glGetError() == 0


def test_light_calls_inside_begin_end_fail_at_glend(ctx):
    GL.glBegin(GL.GL_POINTS)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_AMBIENT, [1.0, 0.0, 0.0, 1.0])
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, [0.5, 0.5, 0.5, 1.0])    # allowed
    GL.glVertex2f(0.0, 0.0)
    with pytest.raises(GLError) as info:
        GL.glEnd()
    assert info.value.err == GL.GL_INVALID_OPERATION
    assert list(GL.glGetLightfv(GL.GL_LIGHT0, GL.GL_AMBIENT)) == [0, 0, 0, 1]
    assert np.allclose(GL.glGetMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE), [0.5, 0.5, 0.5, 1.0])


def test_unknown_getter_pname_raises_keyerror_like_pyopengl(ctx):
    with pytest.raises(KeyError):
        GL.glGetLightfv(GL.GL_LIGHT0, 0x1234)


# -- lighting results ----------------------------------------------------------------------------

def test_default_lit_colour_is_opengls_not_the_courses(ctx):
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    quad()
    # 0.2 * 0.2 (global ambient x material ambient) + 0.8 * n.L (n.L = 1) = 0.84 -> 214
    assert list(read(16, 16)) == [214, 214, 214, 255]


def test_lighting_disabled_uses_the_colour(ctx):
    GL.glColor3f(0.2, 0.4, 0.6)
    quad()
    assert list(read(16, 16)) == [51, 102, 153, 255]


def test_per_vertex_material_inside_begin_end(ctx):
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glShadeModel(GL.GL_FLAT)
    GL.glNormal3f(0.0, 0.0, 1.0)
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, [1.0, 0.0, 0.0, 1.0])
    for x, y in ((-1, -1), (1, -1), (-1, 1)):            # red triangle (lower left)
        GL.glVertex2f(x, y)
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, [0.0, 0.0, 1.0, 1.0])
    for x, y in ((1, -1), (1, 1), (-1, 1)):              # blue triangle (upper right)
        GL.glVertex2f(x, y)
    GL.glEnd()
    assert list(read(4, 4)) == [255, 10, 10, 255]        # 0.04 + 1.0, 0.04, 0.04
    assert list(read(28, 28)) == [10, 10, 255, 255]
    assert list(GL.glGetMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE)) == [0, 0, 1, 1]


def test_colour_material_tracks_per_vertex_colours(ctx):
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glEnable(GL.GL_COLOR_MATERIAL)
    GL.glShadeModel(GL.GL_FLAT)
    GL.glNormal3f(0.0, 0.0, 1.0)
    GL.glBegin(GL.GL_QUADS)
    GL.glColor3f(0.5, 0.25, 1.0)
    for x, y in ((-1, -1), (1, -1), (1, 1)):
        GL.glVertex2f(x, y)
    GL.glColor3f(0.5, 1.0, 0.25)
    GL.glVertex2f(-1, 1)
    GL.glEnd()
    # ambient and diffuse follow the colour: c * (0.2 + 1.0)
    expected = [round(min(1.0, c * 1.2) * 255) for c in (0.5, 1.0, 0.25)]
    assert list(read(16, 16)[:3]) == expected
    assert np.allclose(GL.glGetMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE), [0.5, 1.0, 0.25, 1.0])


def test_two_sided_lighting_picks_the_back_material(ctx):
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, [1.0, 0.0, 0.0, 1.0])
    GL.glMaterialfv(GL.GL_BACK, GL.GL_DIFFUSE, [0.0, 1.0, 0.0, 1.0])
    # a clockwise quad is a back face; its normal points away from the light (0, 0, -1)
    GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, 1)
    quad(normal=(0.0, 0.0, -1.0), clockwise=True)
    assert list(read(16, 16)) == [10, 255, 10, 255]      # back material, flipped normal
    GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, 0)
    quad(normal=(0.0, 0.0, -1.0), clockwise=True)
    assert list(read(16, 16)) == [10, 10, 10, 255]       # front material, n.L < 0: ambient only


def test_separate_specular_sums_after_clamping(ctx):
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, [0.9, 0.2, 0.2, 1.0])
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, [0.5, 0.5, 0.5, 1.0])
    GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 1.0)
    GL.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL, GL.GL_SEPARATE_SPECULAR_COLOR)
    quad()
    # primary 0.04 + 0.9 = 0.94 (and 0.24), specular 0.5 * (n.h = 1): sums 1.44 -> 255, 0.74
    assert list(read(16, 16)) == [255, 189, 189, 255]


def test_spot_cutoff_darkens_outside_the_cone(ctx):
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, [0.0, 0.0, 1.0, 1.0])
    GL.glLightf(GL.GL_LIGHT0, GL.GL_SPOT_CUTOFF, 10.0)
    GL.glShadeModel(GL.GL_FLAT)
    quad()        # the provoking corner (-1, 1) is 54.7 degrees off the spot's axis
    assert list(read(16, 16)) == [10, 10, 10, 255]


# -- normals under the modelview -------------------------------------------------------------------

def test_mesa_inverse_matches_numpy_for_regular_matrices():
    rng = np.random.default_rng(3)
    for _ in range(20):
        m = np.eye(4, dtype=np.float32)
        m[:3, :4] = rng.uniform(-2, 2, (3, 4))
        inv, _, _ = stage.invert(m)
        assert np.allclose(inv, np.linalg.inv(m.astype(np.float64)), rtol=1e-4, atol=1e-4)


def test_singular_modelview_inverts_to_identity():
    m = np.diag([1.0, 0.0, 1.0, 1.0]).astype(np.float32)
    inv, _, _ = stage.invert(m)
    assert np.array_equal(inv, np.eye(4, dtype=np.float32))


def test_singular_modelview_draws_without_nan(ctx):
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glEnable(GL.GL_NORMALIZE)
    GL.glRotatef(60.0, 1.0, 0.0, 0.0)
    GL.glScalef(1.0, 0.0, 1.0)
    quad(normal=(0.0, 1.0, 1.0))
    GL.glLoadIdentity()
    GL.glScalef(0.0, 0.0, 0.0)
    quad()
    assert GL.glGetError() == 0


def test_normalize_and_rescale(ctx):
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glScalef(0.5, 0.5, 0.5)              # normals grow by 2 in eye space
    quad()
    assert list(read(16, 16)) == [255, 255, 255, 255]    # 0.04 + 0.8 * 2: saturated
    GL.glEnable(GL.GL_RESCALE_NORMAL)
    quad()
    assert list(read(16, 16)) == [214, 214, 214, 255]
    GL.glDisable(GL.GL_RESCALE_NORMAL)
    GL.glEnable(GL.GL_NORMALIZE)
    quad(normal=(0.0, 0.0, 3.0))
    assert list(read(16, 16)) == [214, 214, 214, 255]


def test_normal_arrays(ctx):
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glEnableClientState(GL.GL_NORMAL_ARRAY)
    GL.glVertexPointer(2, GL.GL_FLOAT, 0, np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]], np.float32))
    GL.glNormalPointer(GL.GL_BYTE, 0, np.array([[0, 0, 127]] * 4, np.int8))
    GL.glDrawArrays(GL.GL_QUADS, 0, 4)
    assert list(read(16, 16)) == [214, 214, 214, 255]
    assert GL.glGetIntegerv(GL.GL_NORMAL_ARRAY_TYPE) == GL.GL_BYTE


# -- GLU ---------------------------------------------------------------------------------------

def test_glu_perspective_matrix(ctx):
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(90.0, 640.0 / 480.0, 0.1, 10.0)
    m = GL.glGetDoublev(GL.GL_PROJECTION_MATRIX).T
    f = 1.0 / math.tan(math.radians(45.0))
    expected = np.array([[f / (640 / 480), 0, 0, 0], [0, f, 0, 0],
                         [0, 0, -10.1 / 9.9, -2 * 10 * 0.1 / 9.9], [0, 0, -1, 0]])
    assert np.allclose(m, expected.astype(np.float32), atol=1e-6)
    before = GL.glGetDoublev(GL.GL_PROJECTION_MATRIX)
    GLU.gluPerspective(45.0, 0.0, 1.0, 2.0)          # zero aspect: libGLU leaves the matrix alone
    assert np.array_equal(GL.glGetDoublev(GL.GL_PROJECTION_MATRIX), before)


def test_course_projections_share_the_aspect_not_the_field(ctx):
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glFrustum(-0.1, 0.1, -0.075, 0.075, 0.1, 10.0)
    a = GL.glGetDoublev(GL.GL_PROJECTION_MATRIX).T
    GL.glLoadIdentity()
    GLU.gluPerspective(90.0, 640.0 / 480.0, 0.1, 10.0)
    b = GL.glGetDoublev(GL.GL_PROJECTION_MATRIX).T
    assert math.isclose(a[1, 1] / a[0, 0], b[1, 1] / b[0, 0], rel_tol=1e-6)     # both 4:3
    assert math.isclose(b[1, 1] / a[1, 1], 0.75, rel_tol=1e-6)                   # 90 deg tall vs wide
    assert np.allclose(a[2:], b[2:], atol=1e-6)


def test_glu_lookat(ctx):
    GLU.gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    m = GL.glGetDoublev(GL.GL_MODELVIEW_MATRIX).T
    assert np.allclose(m, [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, -5], [0, 0, 0, 1]], atol=1e-6)
    GL.glLoadIdentity()
    GLU.gluLookAt(3.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    m = GL.glGetDoublev(GL.GL_MODELVIEW_MATRIX).T
    eye_point = m @ np.array([0.0, 0.0, 0.0, 1.0])
    assert np.allclose(eye_point, [0.0, 0.0, -3.0, 1.0], atol=1e-6)   # the centre is straight ahead
