"""PyOpenGL's surface on softrender, compared with the real PyOpenGL of the venv.

- every function and enumerant PyOpenGL's OpenGL.GL and OpenGL.GLU export exists in softrender.GL
  and softrender.GLU, with PyOpenGL's values; a function is implemented or a not-built stand-in
  that is false and raises NotBuiltError (a NullFunctionError, a NotImplementedError) naming it;
- after install(), the modules programs import (OpenGL.constants, _bytes, arrays, error, the
  extension modules) give PyOpenGL's names, and each glInit...() check agrees with GL_EXTENSIONS;
- the attribute forms added here (glColor's integer forms, glIndex, transpose matrices) leave the
  state PyOpenGL leaves on Mesa (llvmpipe over OSMesa, in a child process).
"""
import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent

ARRAY_CALLS = """
def array_results(arrays):
    import numpy as np
    from OpenGL.constants import GLfloat_3
    GL_float3 = GLfloat_3(1, 2, 3)
    nested = [[1, 2, 3], [4, 5, 6]]
    out = []
    for cls in ("GLfloatArray", "GLdoubleArray", "GLubyteArray", "GLintArray", "GLuintArray", "GLshortArray"):
        kind = getattr(arrays, cls)
        a = kind.asArray(nested)
        z = kind.zeros((2, 3))
        n = kind.asArray(np.arange(3))
        out.append([cls, type(a).__mro__[1].__name__, type(a).__name__.split(".")[-1], type(z).__name__,
                    z.dtype.name, list(z.shape), type(n).__name__, n.dtype.name,
                    int(kind.arraySize(a)), [int(d) for d in kind.dimensions(a)], int(kind.arrayByteCount(a)),
                    type(kind.asArray(GL_float3)).__name__])
    return out
"""

REAL_NAMES = ARRAY_CALLS + """
import json
from OpenGL import GL, GLU
import OpenGL.GL.ARB.multitexture, OpenGL.GL.EXT.texture_env_combine
import types
def public(module, prefixes):
    return sorted(n for n in dir(module) if n.startswith(prefixes)
                  and not isinstance(getattr(module, n), types.ModuleType)
                  and (isinstance(getattr(module, n), int) if n[:3] in ("GL_", "GLU")
                       else callable(getattr(module, n))))
import importlib
gl1 = sorted({n for v in ("1_0", "1_1", "1_2", "1_3", "1_4", "1_5")
              for n in dir(importlib.import_module("OpenGL.raw.GL.VERSION.GL_" + v)) if n.startswith("gl")})
import pathlib, re
checks = {}
for vendor in ("ARB", "EXT", "SGIS", "WIN"):
    for path in (pathlib.Path(GL.__file__).parent / vendor).glob("[a-zA-Z]*.py"):
        found = re.search(r"def (glInit\\w+)\\(", path.read_text())
        if found:
            checks[vendor + "." + path.stem] = found[1]
from OpenGL import arrays
print(json.dumps({"GL": public(GL, ("gl", "GL_")), "GL_1": gl1, "checks": checks,
                  "arrays": array_results(arrays), "GLU": public(GLU, ("glu", "GLU_")),
                  "GL_values": {n: int(getattr(GL, n)) for n in public(GL, ("GL_",)) if isinstance(getattr(GL, n), int)},
                  "multitexture": public(OpenGL.GL.ARB.multitexture, ("gl", "GL_")),
                  "env_combine": public(OpenGL.GL.EXT.texture_env_combine, ("gl", "GL_"))}))
"""


def _child(code):
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT,
                            timeout=120)
    assert result.returncode == 0, result.stderr[-2000:]
    return json.loads(result.stdout.strip().splitlines()[-1])


@pytest.fixture(scope="module")
def real():
    return _child(REAL_NAMES)


def test_every_pyopengl_name_exists(real):
    from softrender import GL, GLU
    from softrender.not_built import NotBuilt
    for module, names in ((GL, real["GL"]), (GLU, real["GLU"])):
        missing = [name for name in names if not hasattr(module, name)]
        assert not missing, missing
    built = [n for n in real["GL"] if n.startswith("gl") and not isinstance(getattr(GL, n), NotBuilt)]
    stand_ins = [n for n in real["GL"] if isinstance(getattr(GL, n), NotBuilt)]
    # the fixed-function families are built, in every form PyOpenGL has
    families = ("glVertex", "glColor", "glNormal", "glTexCoord", "glRasterPos", "glRect", "glIndex",
                "glMultiTexCoord", "glSecondaryColor", "glWindowPos")
    unbuilt = [n for n in stand_ins if n.startswith(families)
               and not n.startswith(("glVertexAttrib", "glVertexArray", "glColorTable", "glColorSubTable",
                                     "glColorMaski", "glVertexBinding"))
               and not re.match(r"gl\w+P[1-4]uiv?$", n)]     # the packed forms are OpenGL 3.3
    assert not unbuilt, unbuilt
    for name in ("glInterleavedArrays", "glDrawRangeElements", "glMultiDrawArrays", "glMultiDrawElements",
                 "glGetPointerv", "glEdgeFlagPointerb", "glIndexPointerub", "glDrawElementsus"):
        assert name in built
    assert len(built) > 450 and len(stand_ins) > 0
    # an OpenGL 1.0-1.5 call not built yet belongs to a named feature (display lists, evaluators...)
    later = [n for n in real["GL_1"] if isinstance(getattr(GL, n), NotBuilt)
             and getattr(GL, n).feature.startswith("OpenGL 2.0")]
    assert not later, later


def test_stand_ins_are_false_and_name_the_feature():
    from softrender import GL
    from softrender.errors import NotBuiltError, NullFunctionError
    for function, feature in ((GL.glGetnMapdv, "evaluators"), (GL.glHistogram, "the imaging subset"),
                              (GL.glGenBuffers, "buffer objects"),
                              (GL.glUseProgram, "OpenGL 2.0")):
        assert not function
        with pytest.raises(NotBuiltError, match=f"{function.__name__} .*{feature}") as raised:
            function(1, 2)
        assert isinstance(raised.value, (NullFunctionError, NotImplementedError))


def test_enumerants_have_pyopengl_values(real):
    from softrender import GL
    wrong = {n: (getattr(GL, n), v) for n, v in real["GL_values"].items() if getattr(GL, n) != v}
    assert not wrong, wrong


INSTALLED = ARRAY_CALLS + """
import json, softrender, softrender.pyopengl
softrender.pyopengl.install()
softrender.Context(8, 8).make_current()
import OpenGL
assert (OpenGL.ERROR_CHECKING, OpenGL.ERROR_ON_COPY, OpenGL.ERROR_LOGGING) == (True, False, False)
OpenGL.ERROR_CHECKING = False
assert softrender.ERROR_CHECKING is False
OpenGL.ERROR_CHECKING = True
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
assert GLfloat_4(1, 2, 3, 4)[0] == 1.0 and GLint is ctypes.c_int and issubclass(GLError, Error)
assert GLUError and GLintArray.zeros(2).dtype.name == "int32" and as_8_bit("a") == b"a"
from OpenGL.constants import GLfloat, GLfloat_3, GLfloat_4, GLdouble_3, GLubyte_3
from OpenGL._bytes import as_8_bit, bytes, unicode
from OpenGL.arrays import GLfloatArray, GLubyteArray, GLintArray, ArrayDatatype
from OpenGL.error import GLError, NullFunctionError, Error
import OpenGL.GL.ARB.multitexture as multitexture, OpenGL.GL.EXT.texture_env_combine as env_combine
import OpenGL.GL.ARB.vertex_buffer_object as vbo
assert GLfloat_4(1, 2, 3, 4)[3] == 4.0 and as_8_bit("ab") == b"ab"
a = GLfloatArray.asArray([[1, 2, 3], [4, 5, 6]])
assert GLfloatArray.dimensions(a) == (2, 3) and GLfloatArray.arraySize(a) == 6
glLightfv(GL_LIGHT0, GL_DIFFUSE, GLfloat_4(0.5, 0.25, 1.0, 1.0))       # ctypes arrays as parameters
assert list(glGetLightfv(GL_LIGHT0, GL_DIFFUSE)) == [0.5, 0.25, 1.0, 1.0]
glColor3fv(GLfloatArray.asArray([0.5, 1.0, 0.25]))
assert list(glGetFloatv(GL_CURRENT_COLOR)) == [0.5, 1.0, 0.25, 1.0]
assert GLubyteArray.zeros((2, 3)).dtype.name == "uint8"
assert not vbo.glInitVertexBufferObjectARB() and not vbo.glGenBuffersARB
from OpenGL.GL.ARB.vertex_buffer_object import *
from OpenGL.GL.EXT.texture3D import *
from OpenGL.GL.ARB.shader_objects import *
assert not glInitVertexBufferObjectARB() and not glInitShaderObjectsARB() and glInitTexture3DEXT()
from softrender.errors import NotBuiltError
for stand_in in (glGenBuffersARB, glCreateProgramObjectARB):   # `import *` gives them, not built
    assert not stand_in
    try:
        stand_in(1)
        raise AssertionError(stand_in.__name__)
    except NotBuiltError as error:
        assert stand_in.__name__ in str(error)
multitexture.glActiveTextureARB(multitexture.GL_TEXTURE1_ARB)
assert glGetIntegerv(GL_ACTIVE_TEXTURE) == GL_TEXTURE1
listed = glGetString(GL_EXTENSIONS).split()
assert multitexture.glInitMultitextureARB() == (b"GL_ARB_multitexture" in listed) == True
assert env_combine.glInitTextureEnvCombineEXT() == (b"GL_EXT_texture_env_combine" in listed) == True
assert glInitGl15VERSION() and not glInitGl20VERSION()
from softrender.errors import NotBuiltImportError
for module in ("OpenGL.GL.shaders", "OpenGL.arrays.vbo", "OpenGL.GLE"):
    try:
        __import__(module)
        raise AssertionError(module)
    except ImportError as error:
        assert isinstance(error, NotBuiltImportError) and module in str(error)
try:
    glBegin(0x20)
    glEnd()
except GLError as error:
    assert error.err == GL_INVALID_ENUM
from OpenGL import arrays
print(json.dumps({"arrays": array_results(arrays), "multitexture": sorted(n for n in dir(multitexture) if n.startswith(("gl", "GL_"))),
                  "env_combine": sorted(n for n in dir(env_combine) if n.startswith(("gl", "GL_")))}))
"""


def test_extension_check_names(real):
    """A module softrender does not implement still gives its check, under PyOpenGL's name."""
    from softrender.pyopengl import _check_name
    assert len(real["checks"]) > 300
    wrong = {path: name for path, name in real["checks"].items() if _check_name(*path.split(".")) != name}
    assert not wrong, wrong


def test_modules_after_install(real):
    got = _child(INSTALLED)
    assert got["arrays"] == real["arrays"]
    for module in ("multitexture", "env_combine"):
        assert sorted(set(real[module]) - set(got[module])) == []


# Calls whose effect is read back with glGet: the same list on Mesa and on softrender.
STATE_CALLS = """
def run(GL):
    out = []
    for call, args in (("glColor3b", (127, 0, -128)), ("glColor4s", (32767, -32768, 0, 100)),
                       ("glColor3i", (2147483647, 0, -5)), ("glColor4ui", (4294967295, 0, 7, 2147483648)),
                       ("glColor3us", (65535, 0, 32768)), ("glColor4bv", ([1, 2, 3, 4],)),
                       ("glColor3usv", ([1, 65535, 3],)), ("glColor4iv", ([-1, 0, 1, 2147483647],))):
        getattr(GL, call)(*args)
        out.append([call, [float(v) for v in GL.glGetFloatv(GL.GL_CURRENT_COLOR)]])
    for call, arg in (("glIndexi", 7), ("glIndexf", 2.5), ("glIndexub", 300 % 256), ("glIndexsv", [9])):
        getattr(GL, call)(arg)
        out.append([call, float(GL.glGetFloatv(GL.GL_CURRENT_INDEX))])
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadTransposeMatrixd([1, 2, 0, 5, 0, 1, 0, 6, 0, 0, 1, 7, 0, 0, 0, 1])
    GL.glMultTransposeMatrixf([2, 0, 0, 1, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1])
    out.append(["transpose", [float(v) for v in GL.glGetFloatv(GL.GL_MODELVIEW_MATRIX).reshape(-1)]])
    for value, invert in ((0.3, 1), (1.5, 0), (-2.0, 1)):
        GL.glSampleCoverage(value, invert)
        out.append(["glSampleCoverage", [float(GL.glGetFloatv(GL.GL_SAMPLE_COVERAGE_VALUE)),
                                         float(GL.glIsEnabled(GL.GL_SAMPLE_COVERAGE_INVERT))]])
    GL.glRasterPos(0.5, 0.25)
    out.append(["glRasterPos", [float(v) for v in GL.glGetFloatv(GL.GL_CURRENT_RASTER_POSITION)]])
    GL.glClearColor(0.5, 0.25, 1.0, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    # glMultiDrawElements with a ctypes array of pointers, as a PyOpenGL program must pass them
    import ctypes
    import numpy as np
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(0, 8, 0, 8, -1, 1)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glColor3f(1.0, 1.0, 0.0)
    vertices = np.array([[1, 1], [7, 1], [1, 7], [7, 7], [3, 1], [3, 5]], np.float32)
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glVertexPointer(2, GL.GL_FLOAT, 0, vertices)
    lists = [np.array([0, 1, 2], np.uint16), np.array([1, 3, 5], np.uint16)]
    pointers = (ctypes.c_void_p * 2)(*[a.ctypes.data for a in lists])
    GL.glMultiDrawElements(GL.GL_TRIANGLES, np.array([3, 3], np.int32), GL.GL_UNSIGNED_SHORT, pointers, 2)
    GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
    out.append(["glMultiDrawElements", bytes(GL.glReadPixels(0, 0, 8, 8, GL.GL_RED, GL.GL_UNSIGNED_BYTE)).hex()])
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    for name, format_ in (("glReadPixelsub", GL.GL_RGBA), ("glReadPixelsf", GL.GL_RGB),
                          ("glReadPixelsus", GL.GL_RED), ("glReadPixelsb", GL.GL_RGBA)):
        pixels = getattr(GL, name)(0, 0, 3, 2, format_)
        shape = [len(pixels)] if isinstance(pixels, bytes) else list(pixels.shape) + [pixels.dtype.name]
        out.append([name, f"{type(pixels).__name__} {shape} {bytes(pixels)[:8].hex()}"])
    # typed uploads: the sizes are the array's first dimensions (width, height)
    image = (np.arange(2 * 4 * 4) * 7 % 256).astype(np.uint8).reshape(2, 4, 4)
    GL.glTexImage2Dub(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 0, GL.GL_RGBA, image)
    GL.glTexSubImage2Dus(GL.GL_TEXTURE_2D, 0, 1, 1, GL.GL_RGBA, np.full((1, 2, 4), 40000, np.uint16))
    out.append(["glTexImage2Dub sizes", [int(GL.glGetTexLevelParameteriv(GL.GL_TEXTURE_2D, 0, p))
                                         for p in (GL.GL_TEXTURE_WIDTH, GL.GL_TEXTURE_HEIGHT)]])
    out.append(["glGetTexImageub", bytes(GL.glGetTexImageub(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA)).hex()])
    GL.glRasterPos2i(1, 2)
    GL.glDrawPixelsf(GL.GL_RGB, np.linspace(0, 1, 3 * 2 * 3, dtype=np.float32).reshape(3, 2, 3))
    out.append(["glDrawPixelsf", bytes(GL.glReadPixelsub(0, 0, 8, 8, GL.GL_RGB)).hex()])
    return out
"""

ON_MESA = """
import os, json
os.environ["PYOPENGL_PLATFORM"] = "osmesa"
os.environ["GALLIUM_DRIVER"] = "llvmpipe"
from OpenGL import GL, osmesa, arrays
context = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 0, None)
buffer = arrays.GLubyteArray.zeros((8, 8, 4))
assert osmesa.OSMesaMakeCurrent(context, buffer, GL.GL_UNSIGNED_BYTE, 8, 8)
""" + STATE_CALLS + "\nprint(json.dumps(run(GL)))\n"


def test_attribute_forms_match_mesa():
    import numpy as np
    import softrender
    from softrender import GL
    mesa = _child(ON_MESA)
    softrender.Context(8, 8).make_current()
    namespace = {}
    exec(STATE_CALLS, namespace)
    soft = namespace["run"](GL)
    assert [label for label, _ in soft] == [label for label, _ in mesa]
    for (label, got), (_, wanted) in zip(soft, mesa):
        if isinstance(wanted, str):
            assert got == wanted, label
            continue
        assert np.allclose(got, wanted, rtol=0, atol=1e-6), (label, got, wanted)


GLU_CALLS = """
def run(GL, GLU):
    out = []
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(50.0, 1.5, 0.5, 20.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glTranslatef(0.3, -0.2, -4.0)
    GL.glRotatef(30.0, 1.0, 1.0, 0.0)
    for point in ((0.0, 0.0, 0.0), (1.0, -0.5, 0.25), (-2.0, 1.0, 1.5)):
        window = GLU.gluProject(*point)
        out.append(["gluProject", list(window)])
        out.append(["gluUnProject", list(GLU.gluUnProject(*window))])
    out.append(["given matrices", list(GLU.gluProject(1.0, 2.0, 3.0, [1.0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1],
                                                      [2.0, 0, 0, 0, 0, 2, 0, 0, 0, 0, -1, -1, 0, 0, -1, 0], [1, 2, 30, 40]))])
    GL.glLoadIdentity()
    GLU.gluPickMatrix(10.0, 5.0, 4.0, 6.0, [0, 0, 8, 8])
    out.append(["gluPickMatrix", [float(v) for v in GL.glGetFloatv(GL.GL_MODELVIEW_MATRIX).reshape(-1)]])
    for code in (0, 0x500, 0x501, 0x502, 0x503, 0x504, 0x505, 100900, 100901, 100902, 100903, 100904):
        out.append([f"gluErrorString({code})", repr(GLU.gluErrorString(code))])
    out.append(["gluGetString(GLU_VERSION)", repr(GLU.gluGetString(GLU.GLU_VERSION))])
    for name, string in ((b"GL_ARB_a", b"GL_ARB_ab GL_ARB_a"), (b"GL_ARB_a", b"GL_ARB_ab"), (b"x", b"")):
        out.append(["gluCheckExtension", repr(bool(GLU.gluCheckExtension(name, string)))])
    return out
"""

GLU_ON_MESA = ON_MESA.split("def run")[0] + "from OpenGL import GLU\n" + GLU_CALLS + "\nprint(json.dumps(run(GL, GLU)))\n"


def test_glu_projection_and_strings_match_mesa():
    import numpy as np
    import softrender
    from softrender import GL, GLU
    mesa = _child(GLU_ON_MESA)
    softrender.Context(8, 8).make_current()
    namespace = {}
    exec(GLU_CALLS, namespace)
    soft = namespace["run"](GL, GLU)
    assert [label for label, _ in soft] == [label for label, _ in mesa]
    for (label, got), (_, wanted) in zip(soft, mesa):
        if isinstance(wanted, str):
            assert got == wanted, label
        else:   # libGLU inverts by cofactors, numpy by LU: the same doubles within rounding
            assert np.allclose(got, wanted, rtol=1e-12, atol=1e-12), (label, got, wanted)


# With OpenGL.ERROR_ON_COPY set before the first import: which array parameters raise CopyError.
# (PyOpenGL raises some, glLightfv's for one, as ctypes.ArgumentError wrapping the CopyError;
# softrender raises the CopyError itself there, so those calls are not in this list.)
COPY_CALLS = """
import numpy as np
def run(GL):
    from OpenGL import GLU
    out = []
    for label, call in (("glColor3fv list", lambda: GL.glColor3fv([1, 2, 3])),
                        ("gluPerspective", lambda: GLU.gluPerspective(45.0, 1.5, 0.25, 200.0)),
                        ("gluLookAt", lambda: GLU.gluLookAt(0, 0, 5, 0, 0, 0, 0, 1, 0)),
                        ("gluOrtho2D", lambda: GLU.gluOrtho2D(0, 1, 0, 1)),
                        ("glVertex3fv tuple", lambda: GL.glVertex3fv((1.0, 2.0, 3.0))),
                        ("glLightfv float32", lambda: GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, np.ones(4, np.float32))),
                        ("glVertexPointer float64 as GL_FLOAT", lambda: GL.glVertexPointer(3, GL.GL_FLOAT, 0, np.ones((3, 3)))),
                        ("glVertexPointerf list", lambda: GL.glVertexPointerf([[1, 2, 3]])),
                        ("glVertexPointerf float64", lambda: GL.glVertexPointerf(np.ones((3, 3)))),
                        ("glLoadMatrixf list", lambda: GL.glLoadMatrixf([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1])),
                        ("glMultMatrixd float32", lambda: GL.glMultMatrixd(np.eye(4, dtype=np.float32))),
                        ("glDrawElements list", lambda: GL.glDrawElements(GL.GL_POINTS, 1, GL.GL_UNSIGNED_INT, [0])),
                        ("glDrawElements uint32", lambda: GL.glDrawElements(GL.GL_POINTS, 1, GL.GL_UNSIGNED_INT, np.zeros(1, np.uint32))),
                        ("glTexImage2D bytes", lambda: GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 1, 1, 0, GL.GL_RGBA,
                                                                        GL.GL_UNSIGNED_BYTE, b"abcd"))):
        try:
            call()
            out.append([label, "ok"])
        except Exception as error:
            out.append([label, type(error).__name__])
    return out
"""

COPY_ON_MESA = ON_MESA.replace('from OpenGL import GL, osmesa', 'import OpenGL\nOpenGL.ERROR_ON_COPY = True\nfrom OpenGL import GL, osmesa').split("def run")[0] + COPY_CALLS + "\nprint(json.dumps(run(GL)))\n"

COPY_ON_SOFTRENDER = """
import json, softrender, softrender.pyopengl
softrender.pyopengl.install()
import OpenGL
OpenGL.ERROR_ON_COPY = True
from OpenGL import GL
softrender.Context(8, 8).make_current()
""" + COPY_CALLS + "\nprint(json.dumps(run(GL)))\n"


def test_error_on_copy_as_pyopengl():
    mesa = _child(COPY_ON_MESA)
    assert ["glColor3fv list", "CopyError"] in mesa and ["glLightfv float32", "ok"] in mesa
    assert ["gluPerspective", "ok"] in mesa and ["gluLookAt", "ok"] in mesa
    assert _child(COPY_ON_SOFTRENDER) == mesa
