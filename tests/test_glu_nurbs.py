"""softrender's GLU NURBS against real libGLU 9.0.2 (through PyOpenGL, in a process of its own):

- GLU_NURBS_TESSELLATOR streams (libGLU evaluates every vertex and normal itself and hands them to
  the callbacks): the same primitives, in the same order, vertices within float rounding;
- the GL calls of GLU_NURBS_RENDERER mode (glMap2f, glEvalCoord2f, glMapGrid2d, glEvalMesh2, ...)
  as libGLU makes them, recorded by tools/glu_call_trace.c preloaded into the libGLU process (where
  a C compiler is present), against the calls softrender's GLU makes;
- the errors libGLU reports through the GLU_ERROR callback, the properties gluGetNurbsProperty
  reads back, and PyOpenGL's own argument checks.
"""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import softrender
from softrender import GL, GLU

ROOT = Path(__file__).resolve().parents[1]

# Each case runs with GL, GLU, np and `n` (a new renderer) in scope, the view of the redbook's
# surface.c set up; `hill(nu, nv)` gives its control net.
PRELUDE = """
GL.glMatrixMode(GL.GL_PROJECTION); GL.glLoadIdentity(); GLU.gluPerspective(45.0, 1.0, 3.0, 8.0)
GL.glMatrixMode(GL.GL_MODELVIEW); GL.glLoadIdentity(); GL.glTranslatef(0, 0, -5)
GL.glRotatef(330, 1, 0, 0); GL.glScalef(0.5, 0.5, 0.5)
def hill(nu=4, nv=4):
    ctl = np.zeros((nu, nv, 3), dtype=np.float32)
    for u in range(nu):
        for v in range(nv):
            inner = 0 < u < nu - 1 and 0 < v < nv - 1
            ctl[u, v] = (2.0 * (u - (nu - 1) / 2), 2.0 * (v - (nv - 1) / 2), 3.0 if inner else -3.0)
    return ctl
n = GLU.gluNewNurbsRenderer()
B = [0, 0, 0, 0, 1, 1, 1, 1]
K2 = [0, 0, 0, 0, 1, 2, 2, 2, 2]
"""

SURFACE_CASES = {
    "hill": "GLU.gluNurbsProperty(n, GLU.GLU_SAMPLING_TOLERANCE, 25.0)\n"
            "GLU.gluBeginSurface(n); GLU.gluNurbsSurface(n, B, B, hill(), GL.GL_MAP2_VERTEX_3); GLU.gluEndSurface(n)",
    "two_patches": "GLU.gluBeginSurface(n); GLU.gluNurbsSurface(n, K2, B, hill(5, 4), GL.GL_MAP2_VERTEX_3)\n"
                   "GLU.gluEndSurface(n)",
    "rational": "c = np.ones((5, 4, 4), np.float32); c[..., :3] = hill(5, 4); c[2, 1] *= 3\n"
                "GLU.gluBeginSurface(n); GLU.gluNurbsSurface(n, K2, B, c, GL.GL_MAP2_VERTEX_4); GLU.gluEndSurface(n)",
    "parametric": "GLU.gluNurbsProperty(n, GLU.GLU_SAMPLING_METHOD, GLU.GLU_PARAMETRIC_ERROR)\n"
                  "GLU.gluNurbsProperty(n, GLU.GLU_PARAMETRIC_TOLERANCE, 0.3)\n"
                  "GLU.gluBeginSurface(n); GLU.gluNurbsSurface(n, K2, B, hill(5, 4), GL.GL_MAP2_VERTEX_3)\n"
                  "GLU.gluEndSurface(n)",
    "domain": "GLU.gluNurbsProperty(n, GLU.GLU_SAMPLING_METHOD, GLU.GLU_DOMAIN_DISTANCE)\n"
              "GLU.gluNurbsProperty(n, GLU.GLU_U_STEP, 5); GLU.gluNurbsProperty(n, GLU.GLU_V_STEP, 3)\n"
              "GLU.gluBeginSurface(n); GLU.gluNurbsSurface(n, K2, B, hill(5, 4), GL.GL_MAP2_VERTEX_3)\n"
              "GLU.gluEndSurface(n)",
    "object_path": "GLU.gluNurbsProperty(n, GLU.GLU_SAMPLING_METHOD, GLU.GLU_OBJECT_PATH_LENGTH)\n"
                   "GLU.gluNurbsProperty(n, GLU.GLU_SAMPLING_TOLERANCE, 1.5)\n"
                   "GLU.gluBeginSurface(n); GLU.gluNurbsSurface(n, K2, B, hill(5, 4), GL.GL_MAP2_VERTEX_3)\n"
                   "GLU.gluEndSurface(n)",
    "coarse": "GLU.gluNurbsProperty(n, GLU.GLU_SAMPLING_TOLERANCE, 400.0)\n"
              "GLU.gluBeginSurface(n); GLU.gluNurbsSurface(n, K2, B, hill(5, 4), GL.GL_MAP2_VERTEX_3)\n"
              "GLU.gluEndSurface(n)",
    "steps_subdivide": "GLU.gluNurbsProperty(n, GLU.GLU_U_STEP, 3); GLU.gluNurbsProperty(n, GLU.GLU_V_STEP, 4)\n"
                       "GLU.gluBeginSurface(n); GLU.gluNurbsSurface(n, K2, B, hill(5, 4), GL.GL_MAP2_VERTEX_3)\n"
                       "GLU.gluEndSurface(n)",
    "normal_map": "m = np.zeros((4, 3, 3), np.float32); m[..., 2] = 1; m[1, 1] = (0.3, 0.2, 0.9)\n"
                  "GLU.gluBeginSurface(n)\n"
                  "GLU.gluNurbsSurface(n, [0, 0, 0, 0, 2, 2, 2, 2], [0, 0, 0, 1, 1, 1], m, GL.GL_MAP2_NORMAL)\n"
                  "GLU.gluNurbsSurface(n, K2, B, hill(5, 4), GL.GL_MAP2_VERTEX_3); GLU.gluEndSurface(n)",
    "outline_polygon": "GLU.gluNurbsProperty(n, GLU.GLU_DISPLAY_MODE, GLU.GLU_OUTLINE_POLYGON)\n"
                       "GLU.gluBeginSurface(n); GLU.gluNurbsSurface(n, K2, B, hill(5, 4), GL.GL_MAP2_VERTEX_3)\n"
                       "GLU.gluEndSurface(n)",
    "outline_patch": "GLU.gluNurbsProperty(n, GLU.GLU_DISPLAY_MODE, GLU.GLU_OUTLINE_PATCH)\n"
                     "GLU.gluBeginSurface(n); GLU.gluNurbsSurface(n, K2, K2, hill(5, 5), GL.GL_MAP2_VERTEX_3)\n"
                     "GLU.gluEndSurface(n)",
    "curves": "w = np.float32(np.sqrt(0.5))\n"
              "c = np.array([[1,0,0,1],[w,w,0,w],[0,1,0,1],[-w,w,0,w],[-1,0,0,1],[-w,-w,0,w],[0,-1,0,1],"
              "[w,-w,0,w],[1,0,0,1]], np.float32)\n"
              "GLU.gluBeginCurve(n); GLU.gluNurbsCurve(n, [0,0,0,1,1,2,2,3,3,4,4,4], c, GL.GL_MAP1_VERTEX_4)\n"
              "GLU.gluEndCurve(n)\n"
              "GLU.gluNurbsProperty(n, GLU.GLU_SAMPLING_TOLERANCE, 5.0)\n"
              "GLU.gluBeginCurve(n); GLU.gluNurbsCurve(n, K2, hill(5, 4)[:, 1], GL.GL_MAP1_VERTEX_3)\n"
              "GLU.gluEndCurve(n)",
    "culling": "GLU.gluNurbsProperty(n, GLU.GLU_CULLING, 1.0); GL.glTranslatef(6.0, 0, 0)\n"
               "GLU.gluBeginSurface(n); GLU.gluNurbsSurface(n, K2, K2, hill(5, 5), GL.GL_MAP2_VERTEX_3)\n"
               "GLU.gluEndSurface(n)\n"
               "GLU.gluBeginCurve(n); GLU.gluNurbsCurve(n, K2, hill(5, 4)[:, 1], GL.GL_MAP1_VERTEX_3)\n"
               "GLU.gluEndCurve(n)\n"
               "GL.glTranslatef(20.0, 0, 0)\n"
               "GLU.gluBeginSurface(n); GLU.gluNurbsSurface(n, K2, K2, hill(5, 5), GL.GL_MAP2_VERTEX_3)\n"
               "GLU.gluEndSurface(n)",
}

# Bad input: the GLU_ERROR codes libGLU reports for each.
ERROR_CASES = {
    "order_too_high": "GLU.gluBeginCurve(n); GLU.gluNurbsCurve(n, [0]*5 + [1]*6, hill()[0], GL.GL_MAP1_VERTEX_3)\n"
                      "GLU.gluEndCurve(n)",
    "empty_range": "GLU.gluBeginCurve(n); GLU.gluNurbsCurve(n, [1]*8, hill()[0], GL.GL_MAP1_VERTEX_3); GLU.gluEndCurve(n)",
    "decreasing": "GLU.gluBeginCurve(n); GLU.gluNurbsCurve(n, [0,0,0,0,1,.5,1,1], hill()[0], GL.GL_MAP1_VERTEX_3)\n"
                  "GLU.gluEndCurve(n)",
    "multiplicity": "GLU.gluBeginCurve(n)\n"
                    "GLU.gluNurbsCurve(n, [0,0,0,0,.5,.5,.5,.5,.5,1,1,1,1], hill(9, 4)[:, 0], GL.GL_MAP1_VERTEX_3)\n"
                    "GLU.gluEndCurve(n)",
    "surface_knots": "GLU.gluBeginSurface(n); GLU.gluNurbsSurface(n, B, [0,0,1,0,1,1,1,1], hill(), GL.GL_MAP2_VERTEX_3)\n"
                     "GLU.gluEndSurface(n)",
    "ends_without_begins": "GLU.gluEndCurve(n); GLU.gluEndSurface(n); GLU.gluEndTrim(n)",
    "pwl_outside_trim": "GLU.gluBeginSurface(n); GLU.gluPwlCurve(n, [[0, 0], [1, 1]], GLU.GLU_MAP1_TRIM_2)\n"
                        "GLU.gluEndSurface(n)",
    "nested": "GLU.gluBeginSurface(n); GLU.gluBeginSurface(n); GLU.gluEndSurface(n)\n"
              "GLU.gluBeginCurve(n); GLU.gluBeginCurve(n); GLU.gluEndCurve(n)",
    "trim_outside_surface": "GLU.gluBeginTrim(n); GLU.gluEndTrim(n); GLU.gluEndSurface(n)",
    "empty_trim": "GLU.gluBeginSurface(n); GLU.gluBeginTrim(n); GLU.gluEndTrim(n); GLU.gluEndSurface(n)",
    "open_trim": "GLU.gluBeginSurface(n); GLU.gluBeginTrim(n); GLU.gluBeginTrim(n)\n"
                 "GLU.gluPwlCurve(n, [[0, 0], [1, 0], [1, 1], [0, 0]], GLU.GLU_MAP1_TRIM_2); GLU.gluEndSurface(n)",
    "mixed_curve": "GLU.gluBeginSurface(n); GLU.gluBeginTrim(n); GLU.gluBeginCurve(n)\n"
                   "GLU.gluPwlCurve(n, [[0, 0], [1, 0]], GLU.GLU_MAP1_TRIM_2)\n"
                   "GLU.gluNurbsCurve(n, [0, 0, 1, 1], [[1, 0], [0, 0]], GLU.GLU_MAP1_TRIM_2)\n"
                   "GLU.gluEndCurve(n); GLU.gluEndTrim(n); GLU.gluEndSurface(n)",
    "pwl_curve_alone": "GLU.gluBeginCurve(n); GLU.gluEndCurve(n)",
    "bad_map_type": "GLU.gluBeginCurve(n); GLU.gluNurbsCurve(n, B, hill()[0], GL.GL_MAP2_VERTEX_3 + 100)\n"
                    "GLU.gluEndCurve(n)",
    "properties": "GLU.gluNurbsProperty(n, 100, 1.0); GLU.gluNurbsProperty(n, GLU.GLU_DISPLAY_MODE, 7.0)\n"
                  "GLU.gluNurbsProperty(n, GLU.GLU_SAMPLING_METHOD, 3.0); GLU.gluNurbsProperty(n, GLU.GLU_NURBS_MODE, 5.0)\n"
                  "GLU.gluGetNurbsProperty(n, 7, np.zeros(1, np.float32))",
}

PROPERTY_CASE = """
values = {}
def read(tag):
    data = np.zeros(1, np.float32)
    GLU.gluGetNurbsProperty(n, tag, data)
    return float(data[0])
tags = [GLU.GLU_AUTO_LOAD_MATRIX, GLU.GLU_CULLING, GLU.GLU_SAMPLING_METHOD, GLU.GLU_SAMPLING_TOLERANCE,
        GLU.GLU_PARAMETRIC_TOLERANCE, GLU.GLU_U_STEP, GLU.GLU_V_STEP, GLU.GLU_DISPLAY_MODE, GLU.GLU_NURBS_MODE]
values["defaults"] = [read(t) for t in tags]
GLU.gluNurbsProperty(n, GLU.GLU_SAMPLING_METHOD, GLU.GLU_OBJECT_PATH_LENGTH)
GLU.gluNurbsProperty(n, GLU.GLU_U_STEP, -4.0); GLU.gluNurbsProperty(n, GLU.GLU_V_STEP, 7.5)
GLU.gluNurbsProperty(n, GLU.GLU_DISPLAY_MODE, GLU.GLU_OUTLINE_PATCH); GLU.gluNurbsProperty(n, GLU.GLU_CULLING, 2.0)
GLU.gluNurbsProperty(n, GLU.GLU_NURBS_MODE, GLU.GLU_NURBS_TESSELLATOR)
values["set"] = [read(t) for t in tags]
GLU.gluNurbsProperty(n, GLU.GLU_AUTO_LOAD_MATRIX, 1.0)
GLU.gluNurbsProperty(n, GLU.GLU_SAMPLING_METHOD, GLU.GLU_DOMAIN_DISTANCE)
values["again"] = [read(t) for t in tags]
"""

TESSELLATOR_SETUP = """
stream = []
GLU.gluNurbsProperty(n, GLU.GLU_NURBS_MODE, GLU.GLU_NURBS_TESSELLATOR)
GLU.gluNurbsCallback(n, GLU.GLU_NURBS_BEGIN, lambda t: stream.append(["begin", int(t)]))
GLU.gluNurbsCallback(n, GLU.GLU_NURBS_VERTEX, lambda v: stream.append(["vertex"] + [float(x) for x in v[:3]]))
GLU.gluNurbsCallback(n, GLU.GLU_NURBS_NORMAL, lambda v: stream.append(["normal"] + [float(x) for x in v[:3]]))
GLU.gluNurbsCallback(n, GLU.GLU_NURBS_END, lambda: stream.append(["end"]))
"""

TESSELLATOR_CASES = ("hill", "two_patches", "rational", "parametric", "object_path", "coarse", "curves")


def _run_cases(GL, GLU, kind):
    """Each case's result on this GLU: 'stream' (tessellator mode), 'errors', 'properties'."""
    results = {}
    if kind == "stream":
        for name in TESSELLATOR_CASES:
            scope = {"GL": GL, "GLU": GLU, "np": np}
            exec(PRELUDE + TESSELLATOR_SETUP + SURFACE_CASES[name], scope)
            results[name] = scope["stream"]
    elif kind == "errors":
        for name, code in ERROR_CASES.items():
            scope = {"GL": GL, "GLU": GLU, "np": np, "errors": []}
            exec(PRELUDE + "GLU.gluNurbsCallback(n, GLU.GLU_NURBS_ERROR, errors.append)\n" + code, scope)
            results[name] = [int(e) for e in scope["errors"]]
    else:
        scope = {"GL": GL, "GLU": GLU, "np": np}
        exec(PRELUDE + PROPERTY_CASE, scope)
        results = scope["values"]
    return results


CALL_CASES = ("hill", "two_patches", "rational", "parametric", "domain", "object_path", "coarse", "normal_map",
              "outline_polygon", "outline_patch", "curves", "steps_subdivide", "culling")

LIBGLU_PROBE = """
import ctypes, json, os, sys
sys.path.insert(0, os.getcwd())
from reference.mesa import configure, MesaEngine
configure("llvmpipe", "osmesa")
engine = MesaEngine(64, 64)
import numpy as np
from OpenGL import GL, GLU
sys.path.insert(0, os.path.join(os.getcwd(), "tests"))
from test_glu_nurbs import _run_cases, SURFACE_CASES, PRELUDE, CALL_CASES
results = {kind: _run_cases(GL, GLU, kind) for kind in ("stream", "errors", "properties")}
if os.environ.get("LD_PRELOAD"):
    mark = ctypes.CDLL(os.environ["LD_PRELOAD"]).glu_trace_mark
    mark.argtypes = [ctypes.c_char_p]
    for name in CALL_CASES:
        mark(name.encode())
        exec(PRELUDE + SURFACE_CASES[name], {"GL": GL, "GLU": GLU, "np": np})
print(json.dumps(results))
"""


@pytest.fixture(scope="module")
def libglu(tmp_path_factory):
    """Every case run once on real libGLU, in one process: its tessellator streams, errors and
    properties, and (with tools/glu_call_trace.c compiled and preloaded) its GL calls per case."""
    env = {"PYTHONPATH": str(ROOT)}
    trace = None
    compiler = shutil.which("cc") or shutil.which("gcc")
    if compiler is not None:
        folder = tmp_path_factory.mktemp("trace")
        library, trace = folder / "glu_call_trace.so", folder / "calls.txt"
        subprocess.run([compiler, "-shared", "-fPIC", "-O1", "-o", str(library),
                        str(ROOT / "tools/glu_call_trace.c"), "-ldl"], check=True, capture_output=True)
        env.update(LD_PRELOAD=str(library), GLU_TRACE=str(trace))
    run = subprocess.run([sys.executable, "-c", LIBGLU_PROBE], cwd=ROOT, capture_output=True, text=True,
                         timeout=180, env={**os.environ, **env})
    assert run.returncode == 0, run.stderr[-3000:]
    results = json.loads(run.stdout.strip().splitlines()[-1])
    results["calls"] = _cases_of(trace.read_text().splitlines()) if trace else None
    return results


def _cases_of(lines):
    cases, current = {}, None
    for line in lines:
        if line.startswith("# "):
            current = cases.setdefault(line[2:], [])
        elif current is not None:
            current.append(line)
    return cases


@pytest.fixture(scope="module")
def context():
    ctx = softrender.Context(64, 64)
    ctx.make_current()
    return ctx


def test_tessellator_streams_match_libglu(context, libglu):
    expected = libglu["stream"]
    got = _run_cases(GL, GLU, "stream")
    for name in TESSELLATOR_CASES:
        want, have = expected[name], got[name]
        assert [item[:1] if item[0] != "begin" else item for item in have] == \
            [item[:1] if item[0] != "begin" else item for item in want], name
        values = [(w[1:], h[1:]) for w, h in zip(want, have) if w[0] in ("vertex", "normal")]
        assert values, name
        difference = max(np.max(np.abs(np.subtract(w, h))) for w, h in values)
        assert difference <= 2e-6, (name, difference)


def test_errors_match_libglu(context, libglu):
    expected = libglu["errors"]
    checking = softrender.ERROR_CHECKING
    softrender.ERROR_CHECKING = False          # as PyOpenGL runs on the reference side
    try:
        got = _run_cases(GL, GLU, "errors")
    finally:
        softrender.ERROR_CHECKING = checking
    assert any(expected.values())
    assert got == expected


def test_properties_match_libglu(context, libglu):
    assert _run_cases(GL, GLU, "properties") == libglu["properties"]


def _soft_calls(name):
    """softrender's GL calls for a case, written as the trace library writes libGLU's."""
    lines = []
    f = lambda x: "%.9g" % np.float32(x)       # noqa: E731
    names = {
        "glBegin": lambda m: f"glBegin {m}", "glEnd": lambda: "glEnd",
        "glEvalCoord2f": lambda u, v: f"glEvalCoord2f {f(u)} {f(v)}",
        "glMapGrid2d": lambda nu, a, b, nv, c, d: "glMapGrid2d %d %.17g %.17g %d %.17g %.17g" % (nu, a, b, nv, c, d),
        "glMapGrid1f": lambda nu, a, b: f"glMapGrid1f {nu} {f(a)} {f(b)}",
        "glEvalMesh2": lambda m, a, b, c, d: f"glEvalMesh2 {m} {a} {b} {c} {d}",
        "glEvalMesh1": lambda m, a, b: f"glEvalMesh1 {m} {a} {b}",
        "glEnable": lambda c: f"glEnable {c}", "glPushAttrib": lambda m: "glPushAttrib 0x%x" % m,
        "glPopAttrib": lambda: "glPopAttrib", "glPolygonMode": lambda face, m: f"glPolygonMode {face} {m}",
        "glMap2f": lambda t, u1, u2, v1, v2, p: f"glMap2f {t} {f(u1)} {f(u2)} {f(v1)} {f(v2)} "
                                                + " ".join(f(x) for x in np.asarray(p).reshape(-1)),
        "glMap1f": lambda t, u1, u2, p: f"glMap1f {t} {f(u1)} {f(u2)} " + " ".join(f(x) for x in np.asarray(p).reshape(-1)),
    }
    saved = {}
    for call, describe in names.items():
        saved[call] = getattr(GL, call)
        setattr(GL, call, lambda *args, _d=describe: lines.append(_d(*args)))
    try:
        exec(PRELUDE + SURFACE_CASES[name], {"GL": GL, "GLU": GLU, "np": np})
    finally:
        for call, func in saved.items():
            setattr(GL, call, func)
    return lines


def _libglu_calls(lines):
    """The trace library's lines in the form _soft_calls writes (queries dropped, glMap strides
    and orders dropped: PyOpenGL's glMap forms carry them in the array's shape)."""
    calls = []
    for line in lines:
        words = line.split()
        if words[0] in ("glGetFloatv", "glGetIntegerv"):
            continue
        if words[0] == "glMap2f":
            words = words[:4] + words[6:8] + words[10:]
        elif words[0] == "glMap1f":
            words = words[:4] + words[6:]
        calls.append(" ".join(words))
    return calls


def _libglu_case_calls(libglu, name):
    if libglu["calls"] is None:
        pytest.skip("no C compiler for tools/glu_call_trace.c")
    expected = _libglu_calls(libglu["calls"][name])
    assert any(line.startswith("glEval") for line in expected)
    return expected


@pytest.mark.parametrize("name", [c for c in CALL_CASES if c != "steps_subdivide"])
def test_renderer_calls_match_libglu(context, libglu, name):
    assert _soft_calls(name) == _libglu_case_calls(libglu, name)


def test_sampling_subdivision_calls_match_libglu_but_for_the_order_of_split_triangles(context, libglu):
    """Where libGLU halves a patch for GLU_U_STEP/V_STEP it draws a degenerate triangle at each
    cut edge, in the order of its arc lists (not kept here): the same calls, that order aside."""
    expected = _libglu_case_calls(libglu, "steps_subdivide")
    got = _soft_calls("steps_subdivide")
    assert sorted(got) == sorted(expected)
    assert got[:3] == expected[:3] and got[-3:] == expected[-3:]


def test_pyopengl_argument_checks_raise_while_error_checking(context):
    n = GLU.gluNewNurbsRenderer()
    line = np.zeros((4, 3), np.float32)
    assert softrender.ERROR_CHECKING
    with pytest.raises(softrender.errors.GLError):        # decreasing knots (PyOpenGL's checkKnots)
        GLU.gluNurbsCurve(n, [0, 0, 0, 0, 1, 0.5, 1, 1], line, GL.GL_MAP1_VERTEX_3)
    with pytest.raises(softrender.errors.GLError):        # order 9 (checkOrder)
        GLU.gluNurbsCurve(n, [0] * 13, line, GL.GL_MAP1_VERTEX_3)
    with pytest.raises(softrender.errors.GLError):        # a control array of the wrong rank
        GLU.gluNurbsSurface(n, [0, 0, 1, 1], [0, 0, 1, 1], line, GL.GL_MAP2_VERTEX_3)
    with pytest.raises(ValueError):                       # a pwl type PyOpenGL does not know
        GLU.gluPwlCurve(n, [[0, 0], [1, 1]], GL.GL_MAP1_VERTEX_3)
