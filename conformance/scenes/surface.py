"""PyOpenGL's surface: the forms of one call draw what the same forms draw on Mesa.

Every glColor form PyOpenGL has (integer components converted as Mesa converts them), the typed
pointer helpers, the 14 glInterleavedArrays formats, glDrawElements{ub,us,ui}, glDrawRangeElements
and glMultiDrawArrays. On the reference each is the real PyOpenGL call.
"""
from __future__ import annotations

import numpy as np

from . import scene
from .common import setup_window

FEATURE = "pyopengl_surface"
SIZE = 32

_COLOR_FORMS = (("glColor3b", (100, -20, 60)), ("glColor3s", (30000, 9000, -100)),
                ("glColor3i", (2000000000, 700000000, 5)), ("glColor3ub", (200, 40, 90)),
                ("glColor3us", (50000, 20000, 65535)), ("glColor3ui", (4000000000, 100, 2000000000)),
                ("glColor4b", (50, 100, 127, 90)), ("glColor4s", (-5, 20000, 30000, 32767)),
                ("glColor4i", (1500000000, 2147483647, 0, 2147483647)), ("glColor4us", (1000, 60000, 30000, 65535)),
                ("glColor4ui", (0, 3000000000, 4294967295, 4294967295)), ("glColor3bv", ([127, 64, 0],)),
                ("glColor3sv", ([0, 16000, 32767],)), ("glColor3iv", ([1073741824, 0, 2147483647],)),
                ("glColor4ubv", ([10, 250, 120, 255],)), ("glColor3usv", ([65535, 32768, 0],)))


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def surface_color_forms(gl, glu, glut):
    """Sixteen 8x8 squares, each coloured by another glColor form (b, s, i, ub, us, ui, 3 and 4 components, scalar and v): Mesa's integer-to-float conversions."""
    setup_window(gl, SIZE, SIZE, (0.0, 0.0, 0.0, 1.0))
    for i, (name, args) in enumerate(_COLOR_FORMS):
        x, y = 8 * (i % 4), 8 * (i // 4)
        getattr(gl, name)(*args)
        gl.glRecti(x, y, x + 8, y + 8)


def _cell_triangle(i):
    x, y = 8 * (i % 4), 8 * (i // 4)
    return [(x + 1, y + 1), (x + 7, y + 1), (x + 4, y + 7)]


def _interleaved(format_, triangle, gl):
    """One vertex record per corner for `format_`, as bytes: texcoords, colour, normal, vertex."""
    names = {gl.GL_V2F: "V2F", gl.GL_V3F: "V3F", gl.GL_C4UB_V2F: "C4UB_V2F", gl.GL_C4UB_V3F: "C4UB_V3F",
             gl.GL_C3F_V3F: "C3F_V3F", gl.GL_N3F_V3F: "N3F_V3F", gl.GL_C4F_N3F_V3F: "C4F_N3F_V3F",
             gl.GL_T2F_V3F: "T2F_V3F", gl.GL_T4F_V4F: "T4F_V4F", gl.GL_T2F_C4UB_V3F: "T2F_C4UB_V3F",
             gl.GL_T2F_C3F_V3F: "T2F_C3F_V3F", gl.GL_T2F_N3F_V3F: "T2F_N3F_V3F",
             gl.GL_T2F_C4F_N3F_V3F: "T2F_C4F_N3F_V3F", gl.GL_T4F_C4F_N3F_V4F: "T4F_C4F_N3F_V4F"}
    parts = names[format_].split("_")
    colors = ((1.0, 0.2, 0.1, 1.0), (0.1, 0.9, 0.3, 1.0), (0.2, 0.4, 1.0, 1.0))
    records = b""
    for corner, (x, y) in enumerate(triangle):
        for part in parts:
            count = int(part[1])
            if part.startswith("T"):
                records += np.array([0.5] * count, np.float32).tobytes()
            elif part == "C4UB":
                records += bytes(int(c * 255) for c in colors[corner])
            elif part.startswith("C"):
                records += np.array(colors[corner][:count], np.float32).tobytes()
            elif part.startswith("N"):
                records += np.array([0.0, 0.0, 1.0], np.float32).tobytes()
            else:
                records += np.array([x, y, 0.0, 1.0][:count], np.float32).tobytes()
    return np.frombuffer(records, dtype=np.uint8).copy()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def surface_interleaved_formats(gl, glu, glut):
    """The 14 glInterleavedArrays formats, one triangle each (colour formats shade red, green, blue; the others draw in the current grey): each sets and enables its arrays at its offsets and disables the rest."""
    setup_window(gl, SIZE, SIZE, (0.0, 0.0, 0.0, 1.0))
    formats = (gl.GL_V2F, gl.GL_V3F, gl.GL_C4UB_V2F, gl.GL_C4UB_V3F, gl.GL_C3F_V3F, gl.GL_N3F_V3F,
               gl.GL_C4F_N3F_V3F, gl.GL_T2F_V3F, gl.GL_T4F_V4F, gl.GL_T2F_C4UB_V3F, gl.GL_T2F_C3F_V3F,
               gl.GL_T2F_N3F_V3F, gl.GL_T2F_C4F_N3F_V3F, gl.GL_T4F_C4F_N3F_V4F)
    gl.glShadeModel(gl.GL_SMOOTH)
    for i, format_ in enumerate(formats):
        gl.glColor3f(0.6, 0.6, 0.6)
        data = _interleaved(format_, _cell_triangle(i), gl)
        gl.glInterleavedArrays(format_, 0, data)
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
    for array in (gl.GL_VERTEX_ARRAY, gl.GL_COLOR_ARRAY, gl.GL_NORMAL_ARRAY, gl.GL_TEXTURE_COORD_ARRAY):
        gl.glDisableClientState(array)


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def surface_typed_pointers(gl, glu, glut):
    """The typed pointer helpers: glVertexPointer{d,f,i,s} with glColorPointer{f,d,ub,us,b,i,ui,s}, one triangle each, drawn with glDrawArrays."""
    setup_window(gl, SIZE, SIZE, (0.0, 0.0, 0.0, 1.0))
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    vertex_forms = (("glVertexPointerd", np.float64), ("glVertexPointerf", np.float32),
                    ("glVertexPointeri", np.int32), ("glVertexPointers", np.int16))
    color_forms = (("glColorPointerf", np.float32, 1.0), ("glColorPointerd", np.float64, 1.0),
                   ("glColorPointerub", np.uint8, 255), ("glColorPointerus", np.uint16, 65535),
                   ("glColorPointerb", np.int8, 127), ("glColorPointeri", np.int32, 2147483647),
                   ("glColorPointerui", np.uint32, 4294967295), ("glColorPointers", np.int16, 32767))
    kept = []
    for i in range(8):
        vertex_name, vertex_type = vertex_forms[i % 4]
        color_name, color_type, scale = color_forms[i]
        vertices = np.array([(x, y, 0) for x, y in _cell_triangle(i)], dtype=vertex_type)
        colors = (np.array([[1.0, 0.3, 0.0], [0.0, 0.8, 0.4], [0.3, 0.0, 1.0]]) * scale).astype(color_type)
        kept += [vertices, colors]
        getattr(gl, vertex_name)(vertices)
        getattr(gl, color_name)(colors)
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def surface_range_and_multi_draws(gl, glu, glut):
    """glDrawElements{ub,us,ui}, glDrawRangeElements and glMultiDrawArrays (two triangles, a skipped empty draw between) over one vertex array of sixteen grid triangles."""
    setup_window(gl, SIZE, SIZE, (0.0, 0.0, 0.0, 1.0))
    vertices = np.array([corner for i in range(16) for corner in _cell_triangle(i)], dtype=np.float32)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointerf(vertices)
    gl.glColor3f(1.0, 0.5, 0.0)
    gl.glDrawElementsub(gl.GL_TRIANGLES, np.array([0, 1, 2, 3, 4, 5], np.uint8))
    gl.glColor3f(0.0, 1.0, 0.5)
    gl.glDrawElementsus(gl.GL_TRIANGLES, np.array([6, 7, 8], np.uint16))
    gl.glColor3f(0.5, 0.0, 1.0)
    gl.glDrawElementsui(gl.GL_TRIANGLES, np.array([9, 10, 11, 12, 13, 14], np.uint32))
    gl.glColor3f(1.0, 1.0, 0.0)
    gl.glDrawRangeElements(gl.GL_TRIANGLES, 15, 20, 6, gl.GL_UNSIGNED_SHORT, np.array([15, 16, 17, 18, 19, 20], np.uint16))
    gl.glColor3f(0.0, 0.7, 1.0)
    gl.glMultiDrawArrays(gl.GL_TRIANGLES, np.array([24, 0, 33], np.int32), np.array([6, 0, 9], np.int32), 3)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def surface_vertex_forms(gl, glu, glut):
    """Twenty-four small triangles, one per glVertex form (2, 3 and 4 components; s, i, f, d; scalar and v); the 4-component forms give w = 2 with doubled coordinates."""
    setup_window(gl, SIZE, SIZE, (0.0, 0.0, 0.0, 1.0))
    forms = [f"glVertex{n}{t}{v}" for n in (2, 3, 4) for t in ("s", "i", "f", "d") for v in ("", "v")]
    gl.glColor3f(0.9, 0.7, 0.2)
    gl.glBegin(gl.GL_TRIANGLES)
    for i, name in enumerate(forms):
        x, y = 5 * (i % 6) + 1, 5 * (i // 6) + 1
        for cx, cy in ((x, y), (x + 4, y), (x, y + 4)):
            values = {2: (cx, cy), 3: (cx, cy, 0), 4: (2 * cx, 2 * cy, 0, 2)}[int(name[8])]
            values = tuple((int if name[9] in "si" else float)(v) for v in values)
            call = getattr(gl, name)
            call(values) if name.endswith("v") else call(*values)
    gl.glEnd()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def surface_normal_forms(gl, glu, glut):
    """Ten lit squares, one per glNormal3 form (b, s, i, f, d; scalar and v), unnormalised: the diffuse term shows each form's conversion of its integers to [-1, 1] as Mesa converts them."""
    setup_window(gl, SIZE, SIZE, (0.0, 0.0, 0.0, 1.0))
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.0, 0.0, 1.0, 0.0))
    normals = {"b": (40, -60, 100), "s": (10000, -15000, 25000), "i": (400000000, -600000000, 1000000000),
               "f": (0.4, -0.6, 0.9), "d": (0.2, -0.3, 0.5)}
    for i, (suffix, v) in enumerate([(t, v) for t in "bsifd" for v in ("", "v")]):
        x, y = 6 * (i % 5) + 1, 8 * (i // 5) + 4
        call = getattr(gl, f"glNormal3{suffix}{v}")
        call(normals[suffix]) if v else call(*normals[suffix])
        gl.glRecti(x, y, x + 5, y + 6)
    gl.glDisable(gl.GL_LIGHTING)
