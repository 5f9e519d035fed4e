"""GLU quadrics and the rest of GLU against the system's libGLU on Mesa, in the same run.

The quadrics' vertices and texture coordinates are compared bit for bit with libGLU's own calls
read back through Mesa's feedback mode (window coordinates equal object coordinates exactly: a
scale by 2^-8, then a viewport of half size 256 about the origin; each coordinate read as window
x, the only exact one, under a permutation); the GLU_ERROR codes with what libGLU reports; the
strings with PyOpenGL's gluErrorString and gluGetString. Normals are checked by the lit scenes
(conformance/scenes/quadrics.py).
"""
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import softrender
from softrender import GL, GLU
from softrender import glu_quadrics

ROOT = Path(__file__).resolve().parents[1]

SHAPES = [("gluSphere", [0.8, 12, 8]), ("gluCylinder", [0.7, 0.25, 1.2, 10, 3]),
          ("gluCylinder", [0.0, 0.7, 1.2, 8, 2]), ("gluPartialDisk", [0.3, 0.85, 12, 3, 0.0, 360.0]),
          ("gluPartialDisk", [0.0, 0.85, 10, 3, 30.0, 250.0]), ("gluPartialDisk", [0.6, 0.6, 10, 2, 0.0, 360.0]),
          ("gluPartialDisk", [0.3, 0.8, 9, 2, 10.0, -400.0]), ("gluSphere", [0.8, 300, 3])]
CASES = [[shape, args, style, GLU.GLU_NONE, orientation, texture]
         for style in (GLU.GLU_FILL, GLU.GLU_LINE, GLU.GLU_SILHOUETTE, GLU.GLU_POINT)
         for orientation, texture in ((GLU.GLU_OUTSIDE, 1), (GLU.GLU_INSIDE, 1), (GLU.GLU_OUTSIDE, 0))
         for shape, args in SHAPES
         if style == GLU.GLU_FILL or (texture and args[1] != 300)]
# smooth and flat normals change which calls libGLU makes for the sphere's fans and strips
CASES += [["gluSphere", [0.8, 12, 8], GLU.GLU_FILL, normals, orientation, 0]
          for normals in (GLU.GLU_SMOOTH, GLU.GLU_FLAT) for orientation in (GLU.GLU_OUTSIDE, GLU.GLU_INSIDE)]

LIBGLU_PROBE = r"""
import json, sys
import numpy as np
from reference import mesa
mesa.configure("llvmpipe", "osmesa")
engine = mesa.MesaEngine(8, 8)
gl, glu = engine.gl, engine.glu
gl.glViewport(-256, -256, 512, 512)
s = 1 / 256
# column-major matrices putting object x, y, z into clip x in turn (window y is flipped twice: inexact)
MATRICES = [[s, 0, 0, 0, 0, s, 0, 0, 0, 0, s, 0, 0, 0, 0, 1],
            [0, 0, s, 0, s, 0, 0, 0, 0, s, 0, 0, 0, 0, 0, 1],
            [0, s, 0, 0, 0, 0, s, 0, s, 0, 0, 0, 0, 0, 0, 1]]
result = {"feedback": [], "errors": [], "strings": {}}
for shape, args, style, normals, orientation, texture in json.loads(sys.argv[1]):
    q = glu.gluNewQuadric()
    glu.gluQuadricDrawStyle(q, style); glu.gluQuadricNormals(q, normals)
    glu.gluQuadricOrientation(q, orientation); glu.gluQuadricTexture(q, texture)
    passes = []
    for matrix in MATRICES:
        buffer = np.zeros(1 << 18, np.float32)
        gl.glFeedbackBuffer(buffer.size, gl.GL_4D_COLOR_TEXTURE, buffer)
        gl.glRenderMode(gl.GL_FEEDBACK)
        gl.glLoadMatrixf(matrix)
        gl.glTexCoord4f(9, 9, 9, 9)
        getattr(glu, shape)(q, *args)
        gl.glRenderMode(gl.GL_RENDER)
        used = np.nonzero(buffer)[0]
        passes.append(buffer[:used[-1] + 1 if len(used) else 0].tolist())
    glu.gluDeleteQuadric(q)
    result["feedback"].append(passes)
codes = []
q = glu.gluNewQuadric()
glu.gluQuadricCallback(q, glu.GLU_ERROR, codes.append)
for call, args in json.loads(sys.argv[2]):
    codes.append(("call", call))
    getattr(glu, call)(q, *args)
result["errors"] = codes
for code in list(range(0x0500, 0x0508)) + [0x8031] + list(range(100000, 101000)):
    text = glu.gluErrorString(code)
    if text is not None:
        result["strings"][code] = text.decode()
result["version"] = glu.gluGetString(glu.GLU_VERSION).decode()
result["extensions"] = glu.gluGetString(glu.GLU_EXTENSIONS).decode()
print(json.dumps(result))
"""

ERROR_CALLS = [("gluSphere", [0.5, -3, 4]), ("gluSphere", [0.5, 6, 0]), ("gluSphere", [-1.0, 6, 4]),
               ("gluSphere", [0.5, 2, 1]), ("gluCylinder", [0.5, 0.5, 0.0, 6, 2]),
               ("gluCylinder", [0.5, -0.5, 1.0, 6, 2]), ("gluCylinder", [0.5, 0.5, -1.0, 6, 2]),
               ("gluCylinder", [0.5, 0.0, 1.0, 1, 2]), ("gluCylinder", [0.5, 0.0, 1.0, 3, 0]),
               ("gluPartialDisk", [0.9, 0.5, 6, 2, 0.0, 90.0]), ("gluPartialDisk", [0.0, 0.0, 6, 2, 0.0, 90.0]),
               ("gluPartialDisk", [-0.1, 0.5, 6, 2, 0.0, 90.0]), ("gluPartialDisk", [0.1, 0.5, 6, 0, 0.0, 90.0]),
               ("gluDisk", [0.0, 0.5, 1, 2]), ("gluQuadricDrawStyle", [0x1234]),
               ("gluQuadricNormals", [GLU.GLU_FILL]), ("gluQuadricOrientation", [GLU.GLU_SMOOTH]),
               ("gluQuadricDrawStyle", [GLU.GLU_LINE]), ("gluSphere", [0.5, 3, 2])]


@pytest.fixture(scope="module")
def libglu():
    """libGLU's feedback for CASES, its error codes for ERROR_CALLS and its strings, from a Mesa
    process of its own."""
    run = subprocess.run([sys.executable, "-c", LIBGLU_PROBE, json.dumps(CASES), json.dumps(ERROR_CALLS)],
                         cwd=ROOT, capture_output=True, text=True, timeout=240,
                         env={**os.environ, "PYTHONPATH": str(ROOT)})
    assert run.returncode == 0, run.stderr[-2000:]
    return json.loads(run.stdout)


@pytest.fixture
def ctx():
    context = softrender.Context(8, 8)
    context.make_current()
    return context


def _records(buffer):
    """(token, [12-float vertex records]) of a GL_4D_COLOR_TEXTURE feedback buffer."""
    values, k, out = np.asarray(buffer, np.float32), 0, []
    while k < len(values) and values[k] != 0:
        token = int(values[k])
        k += 1
        if token == 0x0703:             # GL_POLYGON_TOKEN, its vertex count
            n, k = int(values[k]), k + 1
        else:
            n = 1 if token == 0x0701 else 2
        out.append((token, [values[k + 12 * i:k + 12 * (i + 1)] for i in range(n)]))
        k += 12 * n
    return out


def _libglu_vertices(passes, textured):
    """(primitive token, [(x, y, z, s, t)]) per feedback record."""
    xs, ys, zs = (_records(p) for p in passes)
    out = []
    for (token, a), (_, b), (_, c) in zip(xs, ys, zs):
        out.append((token, [(u[0], v[0], w[0]) + ((u[8], u[9]) if textured else ())
                            for u, v, w in zip(a, b, c)]))
    return out


def _softrender_primitives(case):
    shape, args, style, normals, orientation, texture = case
    q = GLU.gluNewQuadric()
    GLU.gluQuadricDrawStyle(q, style)
    GLU.gluQuadricNormals(q, normals)
    GLU.gluQuadricOrientation(q, orientation)
    GLU.gluQuadricTexture(q, texture)
    issued = []
    original = glu_quadrics._issue
    glu_quadrics._issue = lambda prims, normal_first=None: issued.extend(prims)
    try:
        getattr(GLU, shape)(q, *args)
    finally:
        glu_quadrics._issue = original
    return issued


def _rows(prim, textured):
    vertices = prim.vertices.astype(np.float32)
    if textured:
        return [tuple(v) + tuple(t) for v, t in zip(vertices, prim.texcoords.astype(np.float32))]
    return [tuple(v) for v in vertices]


@pytest.mark.parametrize("index", range(len(CASES)),
                         ids=[f"{c[0]}-{'-'.join(map(str, c[1]))}-{c[2]}-{c[3]}-{c[4]}-{c[5]}" for c in CASES])
def test_vertices_and_texture_coordinates_are_libglus(libglu, ctx, index):
    """Points and line segments in libGLU's order; filled shapes' vertices as a set (Mesa's
    feedback splits the strips and fans into triangles)."""
    case = CASES[index]
    textured = bool(case[5])
    expected = _libglu_vertices(libglu["feedback"][index], textured)
    prims = _softrender_primitives(case)
    key = lambda row: tuple(float(np.float32(v)) for v in row)     # noqa: E731  (feedback's zeros are +0)
    if case[2] == GLU.GLU_POINT:
        assert [key(r) for p in prims for r in _rows(p, textured)] == [key(r[0]) for _, r in expected]
    elif case[2] in (GLU.GLU_LINE, GLU.GLU_SILHOUETTE):
        segments = [(key(a), key(b)) for p in prims for a, b in zip(_rows(p, textured), _rows(p, textured)[1:])]
        assert segments == [(key(a), key(b)) for _, (a, b) in expected]
    else:
        assert {t for t, _ in expected} == {0x0703}
        mine = {key(r) for p in prims for r in _rows(p, textured)}
        theirs = {key(r) for _, rows in expected for r in rows}
        assert theirs <= mine and len(mine - theirs) <= len(mine) // 4   # zero-area triangles drop
        if case[1][0] > 0 or case[0] == "gluSphere":
            assert theirs == mine


def test_error_codes_are_libglus(libglu, ctx):
    codes = []
    q = GLU.gluNewQuadric()
    assert GLU.gluQuadricCallback(q, GLU.GLU_ERROR, codes.append) is not None
    for call, args in ERROR_CALLS:
        codes.append(["call", call])
        getattr(GLU, call)(q, *args)
    assert codes == libglu["errors"]
    assert GL.glGetError() == 0          # GLU's errors are not GL errors


def test_quadric_shapes_as_pyopengl(ctx):
    q = GLU.gluNewQuadric()
    assert isinstance(q, GLU.GLUQuadric) and q.contents is q
    with pytest.raises(ValueError):
        GLU.gluQuadricCallback(q, GLU.GLU_TESS_BEGIN, print)
    import ctypes
    with pytest.raises(ctypes.ArgumentError):
        GLU.gluSphere(q, "x", 4, 4)
    with pytest.raises(ctypes.ArgumentError):
        GLU.gluSphere(q, 1.0, 4.5, 4)
    with pytest.raises(ctypes.ArgumentError):
        GLU.gluSphere(None, 1.0, 4, 4)
    GLU.gluQuadricCallback(q, GLU.GLU_ERROR, None)
    GLU.gluSphere(q, 1.0, 1, 1)          # an error with no callback: nothing happens
    GLU.gluDeleteQuadric(q)


def test_quadric_inside_glbegin_leaves_gl_errors_pending(ctx):
    """libGLU's glBegin inside the program's glBegin/glEnd fails as a C call does: the error waits
    for glGetError, nothing raises."""
    q = GLU.gluNewQuadric()
    softrender.ERROR_CHECKING, checking = False, softrender.ERROR_CHECKING
    try:
        GL.glBegin(GL.GL_TRIANGLES)
        GLU.gluDisk(q, 0.0, 1.0, 4, 1)
        GL.glEnd()
    finally:
        softrender.ERROR_CHECKING = checking
    assert GL.glGetError() == GL.GL_INVALID_OPERATION


def test_display_list_compiles_the_calls(ctx):
    q = GLU.gluNewQuadric()
    GL.glNewList(1, GL.GL_COMPILE)
    GLU.gluSphere(q, 1.0, 6, 4)
    GL.glEndList()
    GL.glCallList(1)
    GL.glFinish()
    assert GL.glGetError() == 0


def test_error_strings_are_libglus(libglu, ctx):
    for code, text in libglu["strings"].items():
        assert GLU.gluErrorString(int(code)) == text.encode(), code
    for code in list(range(100000, 101000)):
        if str(code) not in libglu["strings"]:
            assert GLU.gluErrorString(code) is None, code
    assert GLU.gluGetString(GLU.GLU_VERSION) == libglu["version"].encode()
    assert GLU.gluGetString(GLU.GLU_EXTENSIONS) == libglu["extensions"].encode()
    assert GLU.gluCheckExtension(b"GLU_EXT_a", b"GLU_EXT_b GLU_EXT_a ")
    assert not GLU.gluCheckExtension(b"GLU_EXT", b"GLU_EXT_b")


def _libglu():
    import ctypes
    import ctypes.util
    library = ctypes.CDLL(ctypes.util.find_library("GLU") or "libGLU.so.1")
    d, pd, pi = ctypes.c_double, ctypes.POINTER(ctypes.c_double), ctypes.POINTER(ctypes.c_int)
    library.gluUnProject4.argtypes = [d, d, d, d, pd, pd, pi, d, d, pd, pd, pd, pd]
    library.gluProject.argtypes = [d, d, d, pd, pd, pi, pd, pd, pd]
    return library


def test_projection_calls_compute_what_libglu_computes(ctx):
    """gluUnProject4 and gluProject against libGLU's own (called directly: they make no GL call),
    for a perspective and a look-at matrix."""
    import ctypes
    library = _libglu()
    GL.glMatrixMode(GL.GL_PROJECTION)
    GLU.gluPerspective(40.0, 1.3, 0.5, 30.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GLU.gluLookAt(1.0, 2.0, 5.0, 0.2, 0.1, 0.0, 0.0, 1.0, 0.1)
    model = np.asarray(GL.glGetDoublev(GL.GL_MODELVIEW_MATRIX), np.float64).reshape(-1)
    proj = np.asarray(GL.glGetDoublev(GL.GL_PROJECTION_MATRIX), np.float64).reshape(-1)
    view = np.array([3, 5, 8, 8], np.int32)
    as_c = lambda a, t: a.ctypes.data_as(ctypes.POINTER(t))      # noqa: E731
    out = [ctypes.c_double() for _ in range(4)]
    for win in ((4.0, 6.0, 0.25, 1.0), (10.5, 2.0, 0.9, 0.5), (3.0, 5.0, 0.0, 2.0)):
        near, far = 0.1, 0.8
        assert library.gluUnProject4(*win, as_c(model, ctypes.c_double), as_c(proj, ctypes.c_double),
                                     as_c(view, ctypes.c_int), near, far, *map(ctypes.byref, out))
        mine = GLU.gluUnProject4(*win, model, proj, view, near, far)
        assert mine == pytest.approx([o.value for o in out], rel=1e-12, abs=1e-12)
    for obj in ((0.3, -0.2, 0.5), (1.0, 1.0, -2.0)):
        assert library.gluProject(*obj, as_c(model, ctypes.c_double), as_c(proj, ctypes.c_double),
                                  as_c(view, ctypes.c_int), *map(ctypes.byref, out[:3]))
        assert GLU.gluProject(*obj, model, proj, view) == pytest.approx([o.value for o in out[:3]],
                                                                        rel=1e-12, abs=1e-12)
    with pytest.raises(ValueError):
        GLU.gluUnProject4(1.0, 1.0, 0.5, 1.0, np.zeros(16), proj, view)
