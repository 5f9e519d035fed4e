"""Evaluators: the calls against PyOpenGL on real Mesa (OSMesa llvmpipe) in the same run, call by
call (glGetMap's output arrays, shapes and conversions, the errors of glMap, glMapGrid, glEvalMesh
and glGetMap, PyOpenGL's own argument exceptions, the current values an evaluation leaves), with
error checking on and off (Mesa in child processes, this file run as a script, as in
test_argument_handling.py); and the evaluation arithmetic against the Bezier formulas of the
OpenGL specification (section 5.1), computed here in float64.
"""
from __future__ import annotations

import ctypes
import json
import math
import sys

import numpy as np
import pytest

from tests.test_argument_handling import (ROOT, assert_same_outcomes, mesa_children, mesa_outcomes,
                                          softrender_outcomes)

MAP1 = ("VERTEX_3", "VERTEX_4", "INDEX", "COLOR_4", "NORMAL", "TEXTURE_COORD_1", "TEXTURE_COORD_2",
        "TEXTURE_COORD_3", "TEXTURE_COORD_4")


def _read_back(gl, target, query, dtype=np.float64, size=12):
    """glGetMap{d,f,i}v(target, query) into an array of `size` sentinels; the array noted."""
    func = {np.float64: gl.glGetMapdv, np.float32: gl.glGetMapfv, np.int32: gl.glGetMapiv}[dtype]
    out = np.full(size, -7, dtype=dtype)
    func(target, query, out)
    gl.note(lambda _: out.tolist())


def initial_maps(gl):
    """Every target's initial map (order 1, domain [0, 1], the attribute's default) in the three
    forms of glGetMap."""
    for dimension in ("MAP1", "MAP2"):
        for kind in MAP1:
            target = getattr(gl, f"GL_{dimension}_{kind}")
            for query in (gl.GL_COEFF, gl.GL_ORDER, gl.GL_DOMAIN):
                for dtype in (np.float64, np.float32, np.int32):
                    _read_back(gl, target, query, dtype)
    gl.glGetError()


def maps_read_back(gl):
    """Maps set with glMap1f/1d/2f/2d read back: control points packed without strides (a 3-axis
    array's extra values skipped), float32 (doubles rounded), the domain as given, orders; the
    integer form rounds halves away from zero; the points are copied at the call."""
    points = np.array([[0.5, -1.5, 2.25], [2.5, -0.5, 1e10], [-3.5, 1.49999, 7.0]], dtype=np.float32)
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, -0.5, 2.5, points)
    points[:] = 0.0
    for query in (gl.GL_COEFF, gl.GL_ORDER, gl.GL_DOMAIN):
        for dtype in (np.float64, np.float32, np.int32):
            _read_back(gl, gl.GL_MAP1_VERTEX_3, query, dtype)
    gl.glMap1d(gl.GL_MAP1_TEXTURE_COORD_2, 0.1, 0.3, np.array([[1 / 3, 2 / 3, 9.0], [0.1, 1e-40, 9.0]]))
    _read_back(gl, gl.GL_MAP1_TEXTURE_COORD_2, gl.GL_COEFF)
    _read_back(gl, gl.GL_MAP1_TEXTURE_COORD_2, gl.GL_DOMAIN)
    gl.glMap1f(gl.GL_MAP1_COLOR_4, 0.0, 1.0, np.arange(24, dtype=np.float32).reshape(2, 3, 4))
    _read_back(gl, gl.GL_MAP1_COLOR_4, gl.GL_COEFF, size=10)
    gl.glMap2f(gl.GL_MAP2_NORMAL, 1.0, -1.0, 2.0, 3.0, np.arange(30, dtype=np.float32).reshape(2, 3, 5) + 0.5)
    for query in (gl.GL_COEFF, gl.GL_ORDER, gl.GL_DOMAIN):
        for dtype in (np.float64, np.int32):
            _read_back(gl, gl.GL_MAP2_NORMAL, query, dtype, size=20)
    gl.glMap2d(gl.GL_MAP2_INDEX, 0.0, 1.0, 0.0, 1.0, np.full((3, 1, 1), -2.5))
    _read_back(gl, gl.GL_MAP2_INDEX, gl.GL_COEFF, np.int32)
    _read_back(gl, gl.GL_MAP2_INDEX, gl.GL_ORDER, np.int32)
    gl.glGetError()


def get_map_outputs(gl):
    """What glGetMap*v does with its output argument: a ctypes array of its type is written, a
    list is a temporary nothing reads back, a numpy array of another type is PyOpenGL's
    CopyError (an ArgumentError); two arguments are too few; bad target and query."""
    gl.glMap1f(gl.GL_MAP1_INDEX, 2.0, 4.0, np.array([[1.0], [2.0]], dtype=np.float32))
    doubles = (ctypes.c_double * 4)()
    gl.glGetMapdv(gl.GL_MAP1_INDEX, gl.GL_DOMAIN, doubles)
    gl.note(lambda _: list(doubles))
    ints = (ctypes.c_int * 4)()
    gl.glGetMapiv(gl.GL_MAP1_INDEX, gl.GL_COEFF, ints)
    gl.note(lambda _: list(ints))
    values = [0.0, 0.0]
    gl.glGetMapdv(gl.GL_MAP1_INDEX, gl.GL_DOMAIN, values)
    gl.note(lambda _: values)
    gl.glGetMapdv(gl.GL_MAP1_INDEX, gl.GL_DOMAIN, np.zeros(2, dtype=np.float32))
    gl.glGetMapfv(gl.GL_MAP1_INDEX, gl.GL_DOMAIN, np.zeros(2, dtype=np.float64))
    gl.glGetMapiv(gl.GL_MAP1_INDEX, gl.GL_DOMAIN, np.zeros(2, dtype=np.int64))
    gl.glGetMapfv(gl.GL_MAP1_INDEX, gl.GL_DOMAIN)
    out = np.full(4, -7.0, dtype=np.float32)
    gl.glGetMapfv(0x1234, gl.GL_ORDER, out)
    gl.glGetError()
    gl.glGetMapfv(gl.GL_MAP1_INDEX, 0x1234, out)
    gl.glGetError()
    gl.glGetMapfv(gl.GL_MAP1_INDEX, gl.GL_COEFF - 1, out)
    gl.glGetError()
    gl.note(lambda _: out.tolist())
    gl.glBegin(gl.GL_POINTS)
    gl.glGetMapfv(gl.GL_MAP1_INDEX, gl.GL_ORDER, out)
    gl.glEnd()
    gl.glGetError()
    gl.note(lambda _: out.tolist())


def map_arguments(gl):
    """PyOpenGL's glMap1/glMap2 read orders and strides off the array's shape: the exceptions it
    raises for arrays of other shapes, text, None, ragged lists and wrong argument counts; lists,
    tuples, other dtypes and ctypes scalars for the domain are converted; GL's errors for the
    rest, the map left as it was."""
    target1, target2 = gl.GL_MAP1_VERTEX_3, gl.GL_MAP2_VERTEX_3
    gl.glMap1f(target1, 0, 1, None)
    gl.glMap2f(target2, 0, 1, 0, 1, None)
    gl.glMap1f(target1, 0, 1, [[1, 2, 3], [1, 2]])
    gl.glMap1f(target1, 0, 1, "abcdef")
    gl.glMap1f(target1, 0, 1, [1, 2, 3])
    gl.glMap1f(target1, 0, 1, np.zeros((2, 3, 1)))
    gl.glMap2f(target2, 0, 1, 0, 1, np.zeros((2, 3)))
    gl.glMap2f(target2, 0, 1, 0, 1, np.zeros((2, 3, 3, 1)))
    gl.glMap1f(target1, 0, 1, ((1, 2, 3), (4, 5, 6)))
    gl.glMap1f(target1, 0, 1, np.ones((2, 3), np.int32))
    gl.glMap1d(target1, 0, 1, np.ones((2, 3), np.float32))
    gl.glMap1f(target1, "a", 1, np.ones((2, 3)))
    gl.glMap1f(float(target1), 0, 1, np.ones((2, 3)))
    gl.glMap1f(target1, 0, 1, 3, np.ones((2, 3)))
    gl.glMap2f(target2, 0, 1, 0, np.ones((2, 2, 3)))
    gl.glMap1f(target1, float("nan"), float("nan"), np.ones((2, 3)))   # NaN != NaN: accepted
    gl.glMap1f(target1, 0, 1, np.ones((0, 3)))
    gl.glGetError()
    gl.glMap2f(target2, 0, 1, 0, 1, np.ones((3, 0, 3)))
    gl.glGetError()
    gl.glMap2f(target2, 0, 1, 0, 1, np.ones((0, 0, 3)))
    gl.glGetError()
    _read_back(gl, target1, gl.GL_ORDER)
    _read_back(gl, target1, gl.GL_DOMAIN)
    _read_back(gl, target2, gl.GL_ORDER)
    gl.glBegin(gl.GL_POINTS)
    gl.glMap1f(target1, 0, 1, np.ones((4, 3)))
    gl.glEnd()
    gl.glGetError()
    _read_back(gl, target1, gl.GL_ORDER)
    gl.glGetError()


def grid_and_eval_arguments(gl):
    """glMapGrid, glEvalCoord, glEvalPoint and glEvalMesh arguments as ctypes converts them, the
    grid's errors and what a failed call leaves (queried)."""
    gl.glMapGrid1f(2.5, 0, 1)
    gl.glMapGrid1d(3, 0, 0)                  # u1 == u2 is allowed for a grid
    gl.glGetFloatv(gl.GL_MAP1_GRID_DOMAIN), gl.glGetIntegerv(gl.GL_MAP1_GRID_SEGMENTS)
    gl.glMapGrid1f(-1, 5, 6)
    gl.glGetError()
    gl.glMapGrid2f(1, 0, 1, -2, 0, 1)
    gl.glGetError()
    gl.glMapGrid2d(7, 0.1, 0.7, 3, 1e40, -1)
    gl.glGetDoublev(gl.GL_MAP2_GRID_DOMAIN), gl.glGetIntegerv(gl.GL_MAP2_GRID_SEGMENTS)
    gl.glGetFloatv(gl.GL_MAP2_GRID_DOMAIN), gl.glGetBooleanv(gl.GL_MAP2_GRID_SEGMENTS)
    gl.glEvalCoord2f("a", 1)
    gl.glEvalCoord2fv([1, 2, 3])
    gl.glEvalCoord1fv([1])
    gl.glEvalCoord1dv(0.5)
    gl.glEvalCoord1f(None)
    gl.glEvalPoint2(1.5, 2)
    gl.glEvalPoint1(2 ** 33)
    gl.glEvalMesh2(gl.GL_FILL, 0.5, 2, 0, 1)
    gl.glEvalMesh1(gl.GL_LINE, 0, 3, 4)
    gl.glEvalMesh1(gl.GL_FILL, 0, 3)
    gl.glGetError()
    gl.glGetIntegerv(gl.GL_MAX_EVAL_ORDER)
    gl.glIsEnabled(gl.GL_AUTO_NORMAL), gl.glIsEnabled(gl.GL_MAP2_TEXTURE_COORD_4)
    gl.glEnable(gl.GL_MAP1_INDEX)
    gl.glGetBooleanv(gl.GL_MAP1_INDEX)
    gl.glGetError()


def current_values(gl):
    """An evaluation inside glBegin/glEnd leaves the current colour, normal and texture
    coordinate as they were; outside glBegin/glEnd it draws nothing and changes nothing."""
    gl.glColor4f(0.1, 0.2, 0.3, 0.4)
    gl.glNormal3f(0.0, 1.0, 0.0)
    gl.glTexCoord2f(0.5, 0.25)
    for target, size in ((gl.GL_MAP2_VERTEX_3, 3), (gl.GL_MAP2_COLOR_4, 4), (gl.GL_MAP2_NORMAL, 3),
                         (gl.GL_MAP2_TEXTURE_COORD_3, 3)):
        gl.glMap2f(target, 0, 1, 0, 1, np.linspace(0.0, 1.0, 4 * size, dtype=np.float32).reshape(2, 2, size))
        gl.glEnable(target)
    gl.glEvalCoord2f(0.5, 0.5)
    gl.glGetFloatv(gl.GL_CURRENT_COLOR), gl.glGetFloatv(gl.GL_CURRENT_NORMAL)
    gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glEvalCoord2f(0.25, 0.5)
    gl.glEvalCoord2f(1.0, 0.0)
    gl.glEvalPoint2(1, 1)
    gl.glEnd()
    gl.glGetFloatv(gl.GL_CURRENT_COLOR), gl.glGetFloatv(gl.GL_CURRENT_NORMAL)
    gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS)
    gl.glEvalMesh2(gl.GL_FILL, 0, 1, 0, 1)
    gl.glGetFloatv(gl.GL_CURRENT_COLOR), gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS)
    gl.glGetError()


def current_after_mesh_and_flush(gl):
    """Mesa 22.3's deviation: after an evaluated mesh whose vertices are then flushed (glFlush, or
    any state change), the current values read back garbled: here the colour (0.25, 0.5, 0.75, 1)
    given by glColor3f and the normal (0, 1, 0) (measured: the colour becomes (0, 0, 0, 0); with a
    texture-coordinate map instead, the texture coordinate lands in the colour). OpenGL: the
    evaluation leaves the current values alone (section 5.1)."""
    gl.glColor3f(0.25, 0.5, 0.75)
    gl.glNormal3f(0.0, 1.0, 0.0)
    for target in (gl.GL_MAP2_VERTEX_3, gl.GL_MAP2_NORMAL):
        gl.glMap2f(target, 0, 1, 0, 1, np.linspace(0.0, 1.0, 12, dtype=np.float32).reshape(2, 2, 3))
        gl.glEnable(target)
    gl.glMapGrid2f(2, 0.0, 1.0, 2, 0.0, 1.0)
    gl.glEvalMesh2(gl.GL_FILL, 0, 2, 0, 2)
    gl.glFlush()
    gl.glEvalMesh2(gl.GL_FILL, 0, 2, 0, 2)
    gl.glGetFloatv(gl.GL_CURRENT_COLOR), gl.glGetFloatv(gl.GL_CURRENT_NORMAL)


DEVIATIONS = {"current_after_mesh_and_flush": (current_after_mesh_and_flush,
                                               [[0.25, 0.5, 0.75, 1.0], [0.0, 1.0, 0.0]])}


CASES = {f.__name__: f for f in (initial_maps, maps_read_back, get_map_outputs, map_arguments,
                                  grid_and_eval_arguments, current_values)}


@pytest.fixture(scope="module")
def mesa():
    return mesa_children(__file__)


@pytest.mark.parametrize("checking", (True, False), ids=("checking-on", "checking-off"))
@pytest.mark.parametrize("name", list(CASES))
def test_same_outcome_as_pyopengl_on_mesa(mesa, name, checking):
    expected = mesa[checking][name]
    got = softrender_outcomes(CASES[name], checking)
    assert_same_outcomes(expected, got)


def test_mesa_garbles_the_current_values_after_a_mesh(mesa):
    """softrender gives the specified current values where Mesa garbles them (the test notices
    when a Mesa update fixes it)."""
    case, spec = DEVIATIONS["current_after_mesh_and_flush"]
    mesa_values = [value for call, value in mesa[True]["current_after_mesh_and_flush"] if call == "glGetFloatv"]
    got = [value for call, value in softrender_outcomes(case, True) if call == "glGetFloatv"]
    assert mesa_values != spec, "Mesa now keeps the current values: drop this deviation"
    np.testing.assert_allclose(np.concatenate(got), np.concatenate(spec))


# ---------------------------------------------------------------------------------------------
# the arithmetic against the spec's Bezier formulas (float64)

def _bernstein(n: int, i: int, t):
    return math.comb(n, i) * t ** i * (1.0 - t) ** (n - i)


def _bezier_curve(points, t):
    n = len(points) - 1
    return sum(_bernstein(n, i, t)[:, None] * points[i] for i in range(n + 1))


def _bezier_surface(points, u, v):
    n, m = points.shape[0] - 1, points.shape[1] - 1
    return sum(_bernstein(n, i, u)[:, None] * _bernstein(m, j, v)[:, None] * points[i, j]
               for i in range(n + 1) for j in range(m + 1))


def _bezier_derivatives(points, u, v):
    """dS/du and dS/dv of the tensor-product Bezier surface."""
    n, m = points.shape[0] - 1, points.shape[1] - 1
    du = sum(n * _bernstein(n - 1, i, u)[:, None] * _bernstein(m, j, v)[:, None] * (points[i + 1, j] - points[i, j])
             for i in range(n) for j in range(m + 1)) if n else 0.0 * points[0, 0]
    dv = sum(m * _bernstein(n, i, u)[:, None] * _bernstein(m - 1, j, v)[:, None] * (points[i, j + 1] - points[i, j])
             for i in range(n + 1) for j in range(m)) if m else 0.0 * points[0, 0]
    return du, dv


RNG = np.random.default_rng(12)
PARAMS = RNG.random(40).astype(np.float32)


@pytest.mark.parametrize("order", (1, 2, 3, 4, 7, 12))
def test_horner_curve_is_the_bezier_curve(order):
    from softrender import evaluators
    points = RNG.uniform(-4.0, 4.0, (order, 3)).astype(np.float32)
    got = evaluators.horner(points, PARAMS)
    want = _bezier_curve(points.astype(np.float64), PARAMS.astype(np.float64))
    np.testing.assert_allclose(got, want, rtol=0, atol=2e-5 * 4 * 2 ** order)


ORDERS = ((1, 3), (3, 1), (2, 2), (2, 5), (5, 2), (3, 3), (3, 6), (6, 4), (4, 4))


@pytest.mark.parametrize("uorder,vorder", ORDERS)
def test_surfaces_and_derivatives_are_the_bezier_surface(uorder, vorder):
    """Horner's point and de Casteljau's point match the surface; de Casteljau's derivative
    directions are the partial derivatives divided by (order - 1), as Mesa's comment says."""
    from softrender import evaluators
    points = RNG.uniform(-2.0, 2.0, (uorder, vorder, 4)).astype(np.float32)
    u, v = PARAMS, RNG.random(len(PARAMS)).astype(np.float32)
    want = _bezier_surface(points.astype(np.float64), u.astype(np.float64), v.astype(np.float64))
    np.testing.assert_allclose(evaluators.horner_surface(points, u, v), want, atol=2e-5)
    if min(uorder, vorder) < 2:
        return              # Mesa's de Casteljau reads past an order-1 net: no result to check
    point, du, dv = evaluators.de_casteljau_surface(points, u, v)
    np.testing.assert_allclose(point, want, atol=2e-5)
    want_du, want_dv = _bezier_derivatives(points.astype(np.float64), u.astype(np.float64), v.astype(np.float64))
    np.testing.assert_allclose(du * (uorder - 1), want_du, atol=1e-4)
    np.testing.assert_allclose(dv * (vorder - 1), want_dv, atol=1e-4)


@pytest.mark.parametrize("size", (3, 4))
def test_auto_normal_is_the_unit_normal_of_the_surface(size):
    """The normal of a VERTEX_3 map is du x dv normalised; of a VERTEX_4 map, that of the surface
    x/w (its partial derivatives from the quotient rule)."""
    from softrender import evaluators
    points = RNG.uniform(0.5, 2.0, (3, 4, size)).astype(np.float32)
    u, v = PARAMS, RNG.random(len(PARAMS)).astype(np.float32)
    normals = evaluators.auto_normals(*evaluators.de_casteljau_surface(points, u, v))
    p64 = points.astype(np.float64)
    s = _bezier_surface(p64, u.astype(np.float64), v.astype(np.float64))
    su, sv = _bezier_derivatives(p64, u.astype(np.float64), v.astype(np.float64))
    if size == 4:
        w, wu, wv = s[:, 3:], su[:, 3:], sv[:, 3:]
        su, sv = (su[:, :3] * w - s[:, :3] * wu) / w ** 2, (sv[:, :3] * w - s[:, :3] * wv) / w ** 2
    want = np.cross(su[:, :3], sv[:, :3])
    want /= np.linalg.norm(want, axis=1, keepdims=True)
    np.testing.assert_allclose(normals, want, atol=1e-4)


def test_a_mesh_draws_its_evaluated_points():
    """glEvalMesh1(GL_POINT) of a straight cubic map lights the pixels of the points the formula
    puts there (a map whose points fall on pixel centres)."""
    import softrender
    from softrender import GL
    softrender.Context(16, 16).make_current()
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glOrtho(0, 16, 0, 16, -1, 1)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    control = np.array([[0.5, 0.5, 0.0], [5.5, 9.5, 0.0], [10.5, -3.5, 0.0], [15.5, 15.5, 0.0]], dtype=np.float32)
    GL.glMap1f(GL.GL_MAP1_VERTEX_3, 0.0, 1.0, control)
    GL.glEnable(GL.GL_MAP1_VERTEX_3)
    GL.glMapGrid1f(6, 0.0, 1.0)
    GL.glEvalMesh1(GL.GL_POINT, 0, 6)
    image = np.frombuffer(GL.glReadPixels(0, 0, 16, 16, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE), np.uint8).reshape(16, 16, 4)
    lit = {(int(x), int(y)) for y, x in zip(*np.nonzero(image[..., 0]))}
    points = _bezier_curve(control.astype(np.float64), np.arange(7) / 6.0)
    assert lit == {(int(math.floor(x)), int(math.floor(y))) for x, y, _ in points}


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT))
    cases = {**CASES, **{name: case for name, (case, _) in DEVIATIONS.items()}}
    sys.stdout.write(json.dumps(mesa_outcomes(sys.argv[1] == "1", cases)) + "\n")
