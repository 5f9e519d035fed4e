"""freeglut 3.4's geometry calls (softrender/glut_geometry.py): the draw calls and vertex counts
freeglut's formulas give (src/fg_geometry.c, src/fg_teapot.c), the client state freeglut leaves,
and argument errors as PyOpenGL's ctypes layer and freeglut give them. The pictures themselves are
compared with freeglut on Mesa by the glut_geometry conformance scenes."""
from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

import softrender
from softrender import GL, GLUT
from softrender import glut_geometry

ARRAYS = (GL.GL_VERTEX_ARRAY, GL.GL_NORMAL_ARRAY, GL.GL_TEXTURE_COORD_ARRAY)


@pytest.fixture
def context():
    ctx = softrender.Context(16, 16)
    ctx.make_current()
    return ctx


class Recorder:
    """softrender.GL seen by glut_geometry, with each draw call and pointer noted; draw calls
    are noted only (test_client_state_left_as_freeglut_leaves_it draws)."""

    def __init__(self):
        self.draws, self.pointers = [], {}

    def __getattr__(self, name):
        return getattr(GL, name)

    def glVertexPointer(self, size, type_, stride, data):
        self.pointers["vertex"] = np.asarray(data)
        GL.glVertexPointer(size, type_, stride, data)

    def glNormalPointer(self, type_, stride, data):
        self.pointers["normal"] = np.asarray(data)
        GL.glNormalPointer(type_, stride, data)

    def glTexCoordPointer(self, size, type_, stride, data):
        self.pointers["texcoord"] = np.asarray(data)
        GL.glTexCoordPointer(size, type_, stride, data)

    def glDrawArrays(self, mode, first, count):
        self.draws.append((mode, count))

    def glDrawElements(self, mode, count, type_, indices):
        assert type_ == GL.GL_UNSIGNED_SHORT and len(indices) == count
        self.draws.append((mode, count))


@pytest.fixture
def recorder(context, monkeypatch):
    rec = Recorder()
    monkeypatch.setattr(glut_geometry, "GL", rec)
    return rec


def _runs(*groups):
    """[(mode, count)] from (n, mode, count) groups, in order."""
    return [(mode, count) for n, mode, count in groups for _ in range(n)]


def _strips(n, count):
    """freeglut's n triangle strips of `count` indices, drawn as their n * (count - 2) triangles
    in one GL_TRIANGLES draw (glut_geometry._strips)."""
    return [(GL.GL_TRIANGLES, n * (count - 2) * 3)]


TRI = GL.GL_TRIANGLES
LOOP, LSTRIP, LINES = GL.GL_LINE_LOOP, GL.GL_LINE_STRIP, GL.GL_LINES
SL, ST = 7, 4      # slices, stacks (sides, rings for the torus)

# call, arguments, unique vertices, draw calls: freeglut 3.4.0's formulas
CASES = [
    ("glutSolidSphere", (1.0, SL, ST), SL * (ST - 1) + 2, _strips(ST, (SL + 1) * 2)),
    ("glutWireSphere", (1.0, SL, ST), SL * (ST - 1) + 2,
     _runs((SL, LSTRIP, ST + 1), (ST - 1, LOOP, SL))),
    ("glutSolidCone", (1.0, 2.0, SL, ST), SL * (ST + 2) + 1, _strips(ST + 1, (SL + 1) * 2)),
    ("glutWireCone", (1.0, 2.0, SL, ST), SL * (ST + 2) + 1,
     _runs((1, LINES, 2 * SL), (ST, LOOP, SL))),
    ("glutSolidCylinder", (1.0, 2.0, SL, ST), SL * (ST + 3) + 2, _strips(ST + 2, (SL + 1) * 2)),
    ("glutWireCylinder", (1.0, 2.0, SL, ST), SL * (ST + 3) + 2,
     _runs((1, LINES, 2 * SL), (ST + 1, LOOP, SL))),
    ("glutSolidTorus", (0.3, 1.0, SL, ST), SL * ST, _strips(SL, (ST + 1) * 2)),
    ("glutWireTorus", (0.3, 1.0, SL, ST), SL * ST, _runs((ST, LOOP, SL), (SL, LOOP, ST))),
    ("glutSolidCube", (1.0,), 24, _runs((1, TRI, 36))),
    ("glutWireCube", (1.0,), 24, _runs((6, LOOP, 4))),
    ("glutSolidTetrahedron", (), 12, _runs((1, TRI, 12))),
    ("glutWireTetrahedron", (), 12, _runs((4, LOOP, 3))),
    ("glutSolidOctahedron", (), 24, _runs((1, TRI, 24))),
    ("glutWireOctahedron", (), 24, _runs((8, LOOP, 3))),
    ("glutSolidIcosahedron", (), 60, _runs((1, TRI, 60))),
    ("glutWireIcosahedron", (), 60, _runs((20, LOOP, 3))),
    ("glutSolidDodecahedron", (), 60, _runs((1, TRI, 12 * 9))),
    ("glutWireDodecahedron", (), 60, _runs((12, LOOP, 5))),
    ("glutSolidRhombicDodecahedron", (), 48, _runs((1, TRI, 12 * 6))),
    ("glutWireRhombicDodecahedron", (), 48, _runs((12, LOOP, 4))),
    ("glutSolidSierpinskiSponge", (2, (0.0, 0.0, 0.0), 1.0), 16 * 12, _runs((1, TRI, 16 * 12))),
    ("glutWireSierpinskiSponge", (2, [0.0, 0.0, 0.0], 1.0), 16 * 12, _runs((64, LOOP, 3))),
    # the teaset: 8x8 (solid) or 10x10 (wire) points per patch; the teapot's 10 patches make 32
    # (6 rotated into four quadrants, 4 mirrored), the teacup's 7 make 26, the teaspoon has 16
    ("glutSolidTeapot", (1.0,), 32 * 64, _runs((1, TRI, 32 * 49 * 6))),
    ("glutWireTeapot", (1.0,), 32 * 100, _runs((32 * 20, LSTRIP, 10))),
    ("glutSolidTeacup", (1.0,), 26 * 64, _runs((1, TRI, 26 * 49 * 6))),
    ("glutWireTeacup", (1.0,), 26 * 100, _runs((26 * 20, LSTRIP, 10))),
    ("glutSolidTeaspoon", (1.0,), 16 * 64, _runs((1, TRI, 16 * 49 * 6))),
    ("glutWireTeaspoon", (1.0,), 16 * 100, _runs((16 * 20, LSTRIP, 10))),
]


@pytest.mark.parametrize("name, args, n_vertices, draws", CASES, ids=[c[0] for c in CASES])
def test_draw_calls_and_vertex_counts(recorder, name, args, n_vertices, draws):
    """With line stipple on, a wire shape draws freeglut's loops and strips one call each (the
    pattern restarts at each); solid shapes draw the same either way."""
    GL.glEnable(GL.GL_LINE_STIPPLE)
    getattr(GLUT, name)(*args)
    assert recorder.draws == draws
    assert recorder.pointers["vertex"].reshape(-1, 3).shape == (n_vertices, 3)
    assert recorder.pointers["normal"].reshape(-1, 3).shape == (n_vertices, 3)
    textured = name.startswith("glutSolidTea")       # only the solid teaset has texcoords
    assert ("texcoord" in recorder.pointers) == textured
    assert GL.glGetError() == GL.GL_NO_ERROR


SEGMENTS = {LOOP: lambda k: k, LSTRIP: lambda k: k - 1, LINES: lambda k: k // 2}


@pytest.mark.parametrize("name, args, draws", [(c[0], c[1], c[3]) for c in CASES if "Wire" in c[0]],
                         ids=[c[0] for c in CASES if "Wire" in c[0]])
def test_wire_shapes_without_stipple_are_one_draw_of_their_segments(recorder, name, args, draws):
    getattr(GLUT, name)(*args)
    segments = sum(SEGMENTS[mode](count) for mode, count in draws)
    assert recorder.draws == [(LINES, 2 * segments)]


def test_every_freeglut_shape_is_defined():
    shapes = ["Sphere", "Cone", "Cylinder", "Torus", "Cube", "Tetrahedron", "Octahedron",
              "Dodecahedron", "Icosahedron", "RhombicDodecahedron", "SierpinskiSponge", "Teapot",
              "Teacup", "Teaspoon"]
    expected = {f"glut{style}{shape}" for style in ("Solid", "Wire") for shape in shapes}
    assert expected == {c[0] for c in CASES}
    assert all(callable(getattr(GLUT, name)) for name in expected)


def test_client_state_left_as_freeglut_leaves_it(context):
    """freeglut enables the arrays it uses and disables them afterwards, whatever they were
    before (the texture coordinate array only in the solid teaset, the one user of it); an
    array it does not use (colour, texture coordinates elsewhere) keeps its state."""
    GL.glEnableClientState(GL.GL_COLOR_ARRAY)
    for enabled_before in (0, 1):
        for name, args, _, _ in CASES:
            for array in ARRAYS:
                (GL.glEnableClientState if enabled_before else GL.glDisableClientState)(array)
            getattr(GLUT, name)(*args)
            texcoords_after = 0 if name.startswith("glutSolidTea") else enabled_before
            assert [GL.glIsEnabled(a) for a in ARRAYS] == [0, 0, texcoords_after], name
            assert GL.glIsEnabled(GL.GL_COLOR_ARRAY) == 1, name
    assert GL.glGetError() == GL.GL_NO_ERROR


def test_nothing_drawn_where_freeglut_generates_nothing(recorder):
    """freeglut returns before drawing for slices == 0, too few stacks (sphere < 2, cone and
    cylinder < 1), a torus with fewer than 2 sides or rings, and a sponge of negative level."""
    GLUT.glutSolidSphere(1.0, 0, 5)
    GLUT.glutWireSphere(1.0, 5, 1)
    GLUT.glutSolidCone(1.0, 1.0, 5, 0)
    GLUT.glutWireCylinder(1.0, 1.0, 0, 3)
    GLUT.glutSolidTorus(0.2, 1.0, 1, 8)
    GLUT.glutWireTorus(0.2, 1.0, -4, 8)
    GLUT.glutSolidSierpinskiSponge(-1, (0, 0, 0), 1.0)
    assert recorder.draws == []


@pytest.mark.parametrize("call, args", [
    ("glutSolidSphere", (1.0, -6, 4)), ("glutWireSphere", (1.0, -6, 4)),
    ("glutSolidCone", (1.0, 1.0, -3, 2)), ("glutWireCylinder", (1.0, 1.0, -3, 2))])
def test_negative_slices_refused(context, call, args):
    """freeglut's allocation of a negative size fails and fgError ends the program: here an
    error naming the call."""
    with pytest.raises(ValueError, match=call):
        getattr(GLUT, call)(*args)


BAD_ARGUMENTS = [
    ("glutSolidSphere", (1.0, 8.5, 4)),
    ("glutWireSphere", ("1", 8, 4)),
    ("glutSolidTorus", (0.2, 1.0, 6, 4.0)),
    ("glutWireCone", (None, 1.0, 6, 4)),
    ("glutSolidCube", ("big",)),
    ("glutSolidTeapot", ()),
    ("glutSolidSphere", (1.0, 8)),
]


def _pyopengl_errors(cases):
    """Each case run through real PyOpenGL's GLUT binding in a child process: every one fails in
    ctypes' conversion or argument count, before freeglut is called (freeglut without glutInit
    would end the process, so an unexpected success shows as a missing result)."""
    program = (
        "import json, sys\nfrom OpenGL import GLUT\nout = []\n"
        "for name, args in json.loads(sys.argv[1]):\n"
        "    try:\n        getattr(GLUT, name)(*args)\n        out.append(None)\n"
        "    except Exception as error:\n        out.append([type(error).__name__, str(error)])\n"
        "    print(json.dumps(out[-1]), flush=True)\n")
    done = subprocess.run([sys.executable, "-c", program, json.dumps(cases)],
                          capture_output=True, text=True, timeout=120)
    return [json.loads(line) for line in done.stdout.splitlines()]


def test_argument_errors_match_pyopengl(context):
    pytest.importorskip("OpenGL.GLUT")
    expected = _pyopengl_errors(BAD_ARGUMENTS)
    assert len(expected) == len(BAD_ARGUMENTS), "PyOpenGL's GLUT accepted a case"
    for (name, args), want in zip(BAD_ARGUMENTS, expected):
        with pytest.raises(Exception) as raised:
            getattr(GLUT, name)(*args)
        assert [type(raised.value).__name__, str(raised.value)] == want, name


def test_inside_begin_end_gives_gl_errors_as_freeglut_does(context):
    """freeglut's array calls between glBegin and glEnd are GL errors (GL_INVALID_OPERATION),
    raised by PyOpenGL at glEnd."""
    GL.glBegin(GL.GL_TRIANGLES)
    GLUT.glutSolidCube(1.0)
    with pytest.raises(softrender.GLError) as raised:
        GL.glEnd()
    assert raised.value.err == GL.GL_INVALID_OPERATION


def test_sphere_geometry_from_freeglut_formulas(recorder):
    """Vertices at radius r on freeglut's rings (the stacks from the pole at +z), the normals the
    unit positions; float32 values within an ulp or so of the double formula."""
    slices, stacks, radius = 9, 5, 2.0
    GLUT.glutSolidSphere(radius, slices, stacks)
    v = recorder.pointers["vertex"].reshape(-1, 3)
    n = recorder.pointers["normal"].reshape(-1, 3)
    assert v.dtype == np.float32
    np.testing.assert_allclose(v, n * radius, rtol=1e-6, atol=1e-6)
    i, j = np.meshgrid(np.arange(1, stacks), np.arange(slices), indexing="ij")
    theta, phi = np.pi * i / stacks, -2 * np.pi * j / slices       # slices run clockwise
    ring = np.stack([np.cos(phi) * np.sin(theta), np.sin(phi) * np.sin(theta), np.cos(theta)], 2)
    np.testing.assert_allclose(n[1:-1], ring.reshape(-1, 3), atol=2e-6)
    assert n[0].tolist() == [0, 0, 1] and n[-1].tolist() == [0, 0, -1]


def test_teapot_normals_from_the_first_size(recorder):
    """freeglut caches the teapot: a new size regenerates the vertices only, the normals stay."""
    GLUT.glutSolidTeapot(1.0)
    first_v, first_n = recorder.pointers["vertex"].copy(), recorder.pointers["normal"].copy()
    GLUT.glutSolidTeapot(2.0)
    np.testing.assert_array_equal(recorder.pointers["normal"], first_n)
    np.testing.assert_allclose(recorder.pointers["vertex"], 2 * first_v, rtol=1e-6, atol=1e-6)


def test_reference_reaches_every_call():
    """The reference draws with freeglut itself: every call defined here must reach it, the
    teacup and teaspoon too, which PyOpenGL 3.1 does not wrap (reference/mesa.py binds them)."""
    glut_module = pytest.importorskip("OpenGL.GLUT")
    from reference.mesa import HeadlessGlut
    headless = HeadlessGlut(glut_module)
    for name in glut_geometry.__all__:
        assert callable(getattr(headless, name)), name
