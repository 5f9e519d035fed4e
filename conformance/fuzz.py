"""Random call sequences run on softrender and on Mesa side by side: the differential fuzzer.

    python -m conformance fuzz [--n N] [--seed S] [--out DIR] [--shrink | --no-shrink]

A sequence is a pure function of (seed, index) (`generate`): plausible GL 1.x programs over the
entry points softrender implements (matrices, glBegin/glEnd in every mode with every vertex, colour
and normal variant, lights and materials, client arrays of every type, stride and count, draws,
depth state, clears, viewport, point size and line width, queries, read-back), with invalid enums,
boundary values (0, -1, huge, NaN, inf, negative sizes and strides), calls in the wrong place,
stack overflows and underflows, and enough real drawing that the pictures are not blank.

`to_trace` turns a sequence into a trace with glGetError after every call made outside
glBegin/glEnd, so GL errors compare call by call. Each trace is replayed by the pool's long-lived
workers of both engines (conformance.pool); `classify` names the first difference: a GL error code,
an exception type or a query value at a given call, else the colour or depth picture by the default
pass rule, or a crash or hang of either engine's worker. Mismatches are grouped by that class and
counted; one sequence per class is shrunk (`shrink`: delta debugging over the calls, keeping each
glBegin with its glEnd) to a minimal sequence that shows the same class, and written to DIR as a
trace and a ready-to-paste scene. DIR/fuzz.json holds the summary.

The generator keeps a model of the client arrays so that no draw reads past the end of an array:
that would be undefined behaviour in any implementation, not a difference worth reporting. The one
exception is deliberate and rare: glArrayElement with an enabled array that has no pointer, which
crashes Mesa 22.3 (a known Mesa bug; the run reports it as a Mesa crash and goes on).
"""
from __future__ import annotations

import json
import math
import random
import re
import shutil
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterable

import numpy as np

from softrender import constants as C

from . import metrics
from .scenes import DEFAULT_RULE
from .runner import engine_run
from .fuzz_families import (ENUM_TABLES, INTERLEAVED, INTERLEAVED_LAYOUT, OBJECT_MAKERS, Families, floats,
                            query_pnames)
from .trace import CallbackRef, Handle, Trace, decode_arg, encode_arg

SIZE = 32                    # framebuffer side: small keeps a sequence cheap
FEATURE = "fuzz"
NAN, INF = float("nan"), float("inf")
TEST_TIMEOUT_S = 300.0       # a cold numba cache compiles kernels inside a render
REFERENCE_TIMEOUT_S = 60.0   # past this a Mesa worker counts as hung
SHRINK_EVALUATIONS = 250     # candidate sequences tried per shrink, at most


def _names(*names: str) -> dict[int, str]:
    return {getattr(C, n): n for n in names}


MODES = _names("GL_POINTS", "GL_LINES", "GL_LINE_LOOP", "GL_LINE_STRIP", "GL_TRIANGLES",
               "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON")
DRAWN_CAPS = _names("GL_DEPTH_TEST", "GL_LIGHTING", "GL_NORMALIZE", "GL_RESCALE_NORMAL",
                    "GL_COLOR_MATERIAL", *(f"GL_LIGHT{i}" for i in range(8)))
OTHER_CAPS = _names("GL_CULL_FACE", "GL_BLEND", "GL_FOG", "GL_ALPHA_TEST", "GL_SCISSOR_TEST",
                    "GL_STENCIL_TEST", "GL_TEXTURE_2D", "GL_DITHER", "GL_LINE_STIPPLE",
                    "GL_POLYGON_OFFSET_FILL")
ARRAYS = _names("GL_VERTEX_ARRAY", "GL_COLOR_ARRAY", "GL_NORMAL_ARRAY", "GL_TEXTURE_COORD_ARRAY",
                "GL_SECONDARY_COLOR_ARRAY", "GL_FOG_COORD_ARRAY", "GL_EDGE_FLAG_ARRAY", "GL_INDEX_ARRAY")
OTHER_ARRAYS = _names("GL_TEXTURE_COORD_ARRAY", "GL_INDEX_ARRAY", "GL_EDGE_FLAG_ARRAY",
                      "GL_FOG_COORD_ARRAY", "GL_SECONDARY_COLOR_ARRAY")
TYPES = _names("GL_BYTE", "GL_UNSIGNED_BYTE", "GL_SHORT", "GL_UNSIGNED_SHORT", "GL_INT",
               "GL_UNSIGNED_INT", "GL_FLOAT", "GL_DOUBLE")
DTYPES = {C.GL_BYTE: np.int8, C.GL_UNSIGNED_BYTE: np.uint8, C.GL_SHORT: np.int16,
          C.GL_UNSIGNED_SHORT: np.uint16, C.GL_INT: np.int32, C.GL_UNSIGNED_INT: np.uint32,
          C.GL_FLOAT: np.float32, C.GL_DOUBLE: np.float64}
# array -> (its gl*Pointer call, valid sizes (None: the call takes no size), valid types (None: no
# type argument, GLboolean)), as Mesa validates gl*Pointer
POINTER_RULES = {
    C.GL_VERTEX_ARRAY: ("glVertexPointer", (2, 3, 4), (C.GL_SHORT, C.GL_INT, C.GL_FLOAT, C.GL_DOUBLE)),
    C.GL_COLOR_ARRAY: ("glColorPointer", (3, 4), tuple(TYPES)),
    C.GL_NORMAL_ARRAY: ("glNormalPointer", None, (C.GL_BYTE, C.GL_SHORT, C.GL_INT, C.GL_FLOAT, C.GL_DOUBLE)),
    C.GL_TEXTURE_COORD_ARRAY: ("glTexCoordPointer", (1, 2, 3, 4), (C.GL_SHORT, C.GL_INT, C.GL_FLOAT, C.GL_DOUBLE)),
    C.GL_SECONDARY_COLOR_ARRAY: ("glSecondaryColorPointer", (3,), tuple(TYPES)),
    C.GL_FOG_COORD_ARRAY: ("glFogCoordPointer", None, (C.GL_FLOAT, C.GL_DOUBLE)),
    C.GL_EDGE_FLAG_ARRAY: ("glEdgeFlagPointer", None, None),
    C.GL_INDEX_ARRAY: ("glIndexPointer", None, (C.GL_UNSIGNED_BYTE, C.GL_SHORT, C.GL_INT, C.GL_FLOAT, C.GL_DOUBLE)),
}
IMPLIED_SIZES = {C.GL_NORMAL_ARRAY: 3}      # the others without a size argument hold one value
MAX_STRIDE = 2048          # Mesa's GL_MAX_VERTEX_ATTRIB_STRIDE: a larger stride is GL_INVALID_VALUE
INDEX_TYPES = _names("GL_UNSIGNED_BYTE", "GL_UNSIGNED_SHORT", "GL_UNSIGNED_INT")
DEPTH_FUNCS = _names("GL_NEVER", "GL_LESS", "GL_EQUAL", "GL_LEQUAL", "GL_GREATER", "GL_NOTEQUAL",
                     "GL_GEQUAL", "GL_ALWAYS")
MATRIX_MODES = _names("GL_MODELVIEW", "GL_PROJECTION", "GL_TEXTURE")
SHADE_MODELS = _names("GL_FLAT", "GL_SMOOTH")
LIGHTS = _names(*(f"GL_LIGHT{i}" for i in range(8)))
LIGHT_VECTORS = _names("GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_POSITION", "GL_SPOT_DIRECTION")
LIGHT_SCALARS = _names("GL_SPOT_EXPONENT", "GL_SPOT_CUTOFF", "GL_CONSTANT_ATTENUATION",
                       "GL_LINEAR_ATTENUATION", "GL_QUADRATIC_ATTENUATION")
FACES = _names("GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK")
MATERIAL_VECTORS = _names("GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION",
                          "GL_AMBIENT_AND_DIFFUSE", "GL_COLOR_INDEXES")
MODEL_PNAMES = _names("GL_LIGHT_MODEL_AMBIENT", "GL_LIGHT_MODEL_TWO_SIDE", "GL_LIGHT_MODEL_LOCAL_VIEWER",
                      "GL_LIGHT_MODEL_COLOR_CONTROL")
COLOR_CONTROLS = _names("GL_SINGLE_COLOR", "GL_SEPARATE_SPECULAR_COLOR")
GET_PNAMES = _names(
    "GL_CURRENT_COLOR", "GL_CURRENT_NORMAL", "GL_MODELVIEW_MATRIX", "GL_PROJECTION_MATRIX",
    "GL_VIEWPORT", "GL_DEPTH_RANGE", "GL_DEPTH_FUNC", "GL_DEPTH_WRITEMASK", "GL_DEPTH_CLEAR_VALUE",
    "GL_COLOR_CLEAR_VALUE", "GL_MATRIX_MODE", "GL_MODELVIEW_STACK_DEPTH", "GL_PROJECTION_STACK_DEPTH",
    "GL_POINT_SIZE", "GL_LINE_WIDTH", "GL_SHADE_MODEL", "GL_LIGHTING", "GL_DEPTH_TEST",
    "GL_LIGHT_MODEL_AMBIENT", "GL_LIGHT_MODEL_TWO_SIDE", "GL_LIGHT_MODEL_LOCAL_VIEWER",
    "GL_LIGHT_MODEL_COLOR_CONTROL", "GL_COLOR_MATERIAL_FACE", "GL_COLOR_MATERIAL_PARAMETER",
    "GL_VERTEX_ARRAY_SIZE", "GL_VERTEX_ARRAY_TYPE", "GL_VERTEX_ARRAY_STRIDE", "GL_COLOR_ARRAY_SIZE",
    "GL_COLOR_ARRAY_TYPE", "GL_NORMAL_ARRAY_TYPE", "GL_MAX_MODELVIEW_STACK_DEPTH",
    "GL_MAX_PROJECTION_STACK_DEPTH", "GL_MAX_LIGHTS", "GL_MAX_VIEWPORT_DIMS", "GL_FRONT_FACE",
    "GL_CULL_FACE_MODE", "GL_ALPHA_TEST_FUNC", "GL_VERTEX_ARRAY", "GL_NORMALIZE")
READ_FORMATS = _names("GL_RGBA", "GL_RGB", "GL_BGRA", "GL_BGR", "GL_RED", "GL_GREEN", "GL_BLUE",
                      "GL_ALPHA", "GL_LUMINANCE", "GL_DEPTH_COMPONENT")
READ_TYPES = _names("GL_UNSIGNED_BYTE", "GL_FLOAT", "GL_UNSIGNED_INT", "GL_UNSIGNED_SHORT")
BAD_ENUMS = (0, 0x1234, 0xFFFF, 10, -1)
ERROR_NAMES = {0: "no error", 0x500: "GL_INVALID_ENUM", 0x501: "GL_INVALID_VALUE",
               0x502: "GL_INVALID_OPERATION", 0x503: "GL_STACK_OVERFLOW", 0x504: "GL_STACK_UNDERFLOW",
               0x505: "GL_OUT_OF_MEMORY"}

SPECIAL_FLOATS = (0.0, -0.0, 1.0, -1.0, 1e-30, 1e30, -1e30, 3.5e38, 1e300, NAN, INF, -INF)
SPECIAL_INTS = (0, -1, 1, 127, 128, 255, 256, 32767, -32768, 65535, 2147483647, -2147483648, 10 ** 30)

# Which arguments of a call are enums (named in reproducer scenes), as {call prefix: positions}.
ENUM_ARGS = {"glBegin": (0,), "glEnable": (0,), "glDisable": (0,), "glIsEnabled": (0,),
             "glEnableClientState": (0,), "glDisableClientState": (0,), "glMatrixMode": (0,),
             "glDepthFunc": (0,), "glShadeModel": (0,), "glGetIntegerv": (0,), "glGetFloatv": (0,),
             "glGetDoublev": (0,), "glGetBooleanv": (0,), "glLight": (0, 1), "glGetLight": (0, 1),
             "glMaterial": (0, 1), "glGetMaterial": (0, 1), "glLightModel": (0,),
             "glColorMaterial": (0, 1), "glVertexPointer": (1,), "glColorPointer": (1,),
             "glNormalPointer": (0,), "glDrawArrays": (0,), "glDrawElements": (0, 2),
             "glReadPixels": (4, 5),
             # the wider families (conformance/fuzz_families.py)
             "glBlendFunc": (0, 1, 2, 3), "glBlendEquation": (0,), "glAlphaFunc": (0,), "glStencilFunc": (0,),
             "glStencilOp": (0, 1, 2), "glLogicOp": (0,), "glFog": (0,), "glCullFace": (0,), "glFrontFace": (0,),
             "glPolygonMode": (0, 1), "glHint": (0, 1), "glTexImage1D": (0, 5, 6), "glTexImage2D": (0, 6, 7),
             "glTexSubImage2D": (0, 6, 7), "glCopyTexImage2D": (0,), "glCopyTexSubImage2D": (0,),
             "glBindTexture": (0,), "glTexParameter": (0, 1), "glGetTexParameter": (0, 1),
             "glGetTexLevelParameter": (0, 2), "glTexEnv": (0, 1), "glGetTexEnv": (0, 1), "glTexGen": (1,),
             "glGetTexImage": (0, 2, 3), "glActiveTexture": (0,), "glClientActiveTexture": (0,),
             "glMultiTexCoord": (0,), "glDrawPixels": (2, 3), "glCopyPixels": (4,), "glPixelTransfer": (0,),
             "glPixelStore": (0,), "glAccum": (0,), "glClipPlane": (0,), "glGetClipPlane": (0,),
             "glPushAttrib": (0,), "glNewList": (1,), "glCallLists": (1,), "glMap1": (0,), "glMap2": (0,),
             "glEvalMesh": (0,), "glGetMap": (0, 1), "glFeedbackBuffer": (1,), "glRenderMode": (0,),
             "glInterleavedArrays": (0,), "glTexCoordPointer": (1,), "glSecondaryColorPointer": (1,),
             "glFogCoordPointer": (0,), "glIndexPointer": (0,), "gluQuadricDrawStyle": (1,),
             "gluQuadricNormals": (1,), "gluQuadricOrientation": (1,), "gluTessCallback": (1,),
             "gluTessProperty": (1, 2)}

Call = tuple[str, tuple]


# ---------------------------------------------------------------------------------------------
# glBegin/glEnd structure

def begin_end_pairs(calls: list[Call]) -> tuple[list[bool], dict[int, int]]:
    """Whether GL is inside glBegin/glEnd before each call (one more entry: after the last call),
    and each matched glBegin/glEnd's partner. A glBegin with a bad mode, or inside another, opens
    nothing; a glEnd outside closes nothing."""
    inside_at, partner, opened = [], {}, None
    for i, (name, args) in enumerate(calls):
        inside_at.append(opened is not None)
        if name == "glBegin" and opened is None and args and _int_or_none(args[0]) in MODES:
            opened = i
        elif name == "glEnd" and opened is not None:
            partner[opened], partner[i] = i, opened
            opened = None
    inside_at.append(opened is not None)
    return inside_at, partner


def _int_or_none(value):
    return value if isinstance(value, int) and not isinstance(value, bool) else None


# Every trace starts from defined framebuffer contents (a new context's are undefined, and two
# implementations differ there), whatever the shrinker leaves of the sequence.
PROLOGUE: list[Call] = [("glClear", (C.GL_COLOR_BUFFER_BIT | C.GL_DEPTH_BUFFER_BIT,)), ("glGetError", ())]


def to_trace(calls: list[Call], name: str = "fuzz", width: int = SIZE, height: int = SIZE) -> Trace:
    """The sequence as a trace: a clear first (PROLOGUE), glGetError after every call made outside
    glBegin/glEnd (and not itself a glGetError), and a closing glEnd when the sequence leaves a
    glBegin open, so that the picture can be read back."""
    inside_at, _ = begin_end_pairs(calls)
    out: list[Call] = list(PROLOGUE)
    for i, (call, args) in enumerate(calls):
        out.append((call, args))
        if not inside_at[i + 1] and call != "glGetError":
            out.append(("glGetError", ()))
    if inside_at[-1]:
        out += [("glEnd", ()), ("glGetError", ())]
    trace = Trace(name, FEATURE, width, height)
    trace.calls = [(c, tuple(decode_arg(encode_arg(a)) for a in args)) for c, args in out]
    return trace


# ---------------------------------------------------------------------------------------------
# the generator

@dataclass
class _Array:
    enabled: bool = False
    capacity: int | None = None      # elements safely addressable; None: no pointer ever set


class _Generator(Families):
    """Writes one random sequence, keeping the model of state it needs to stay within arrays and
    images: the client arrays, the unpack alignment, the GLU objects made so far."""

    def __init__(self, rng: random.Random):
        self.rng = rng
        self.calls: list[Call] = []
        self.inside = False          # between a glBegin and its glEnd (executed or compiled)
        self.compiling = False       # between glNewList and glEndList
        self.arrays = {kind: _Array() for kind in ARRAYS}
        self.unpack_alignment = 4
        self.objects = 0             # gluNewQuadric/gluNewTess calls so far (their handles)

    # -- values ----------------------------------------------------------------------------------

    def f(self, lo=-1.0, hi=1.0, special=0.05) -> float:
        if self.rng.random() < special:
            return self.rng.choice(SPECIAL_FLOATS)
        return round(self.rng.uniform(lo, hi), 3)

    def i(self, lo=-1, hi=1, special=0.05) -> int:
        if self.rng.random() < special:
            return self.rng.choice(SPECIAL_INTS)
        return self.rng.randint(lo, hi)

    def enum(self, table: dict, bad=0.05) -> int:
        if self.rng.random() < bad:
            return self.rng.choice(BAD_ENUMS)
        return self.rng.choice(list(table))

    def chance(self, p: float) -> bool:
        return self.rng.random() < p

    def wrong_type(self, args: list, p=0.004) -> list:
        """Now and then one argument of the wrong Python type (PyOpenGL's ctypes layer rejects it)."""
        if args and self.chance(p):
            args[self.rng.randrange(len(args))] = self.rng.choice((None, "1", [1.0]))
        return args

    # -- emitting ----------------------------------------------------------------------------------

    def emit(self, name: str, *args) -> None:
        self.calls.append((name, tuple(args)))
        if name == "glBegin" and not self.inside and _int_or_none(args[0]) in MODES:
            self.inside = True
        elif name == "glEnd":
            self.inside = False

    def generate(self, actions: int, wide: bool = True) -> list[Call]:
        """`actions` random actions; `wide` False: the core families alone (no textures, pixel
        path, lists, evaluators, select/feedback, GLU), cheaper for a slow engine under test."""
        self.emit("glClearColor", self.f(0, 0.4), self.f(0, 0.4), self.f(0, 0.4), 1.0)
        self.emit("glClear", C.GL_COLOR_BUFFER_BIT | C.GL_DEPTH_BUFFER_BIT)
        if self.chance(0.3):
            self.lit()
        table = [(self.lit, 3), (self.immediate, 30), (self.pointer, 9), (self.client_state, 5), (self.draw_arrays, 10),
                 (self.array_elements, 4), (self.capability, 7), (self.depth, 5), (self.raster, 4),
                 (self.matrix, 9), (self.stack, 3), (self.lighting, 8), (self.query, 10),
                 (self.clear, 2), (self.unbalanced, 1)]
        if wide:
            table += [(self.fragment_cap, 6), (self.fragment_state, 10), (self.texture, 9), (self.tex_coord, 2),
                      (self.pixels, 6), (self.accum, 1), (self.clip_plane, 2), (self.attrib_stack, 2),
                      (self.display_list, 5), (self.evaluator, 4), (self.select_or_feedback, 3),
                      (self.quadric, 3), (self.tessellate, 2), (self.glu_matrix, 2), (self.interleaved, 2)]
        actions_, weights = zip(*table)
        for _ in range(actions):
            self.rng.choices(actions_, weights)[0]()
        return self.calls

    # -- immediate mode ---------------------------------------------------------------------------

    def vertex(self) -> None:
        n = self.rng.choice((2, 3, 3, 3, 4))
        coords = [self.f(-1.1, 1.1) for _ in range(n)]
        if n == 4 and not self.chance(0.25):
            coords[3] = 1.0
        elif n == 4:
            coords[3] = self.rng.choice((0.5, 2.0, -1.0, 0.0, -0.0, 1e-30))
        suffix = self.rng.choice("ffffddis")
        if suffix in "is":
            coords = [self.i(-1, 1) for _ in range(n)]
        self.attribute("glVertex", n, suffix, coords)

    def color(self) -> None:
        n = self.rng.choice((3, 4))
        suffix = self.rng.choice("fffdu")
        if suffix == "u":
            values = [self.i(0, 255, special=0.03) for _ in range(n)]
            suffix = "ub"
        else:
            values = [self.f(0.0, 1.0) for _ in range(n)]
        self.attribute("glColor", n, suffix, values)

    def normal(self) -> None:
        suffix = self.rng.choice("fffdbsi")
        if self.chance(0.05):
            # zero and vanishing normals (GL_NORMALIZE divides by their length)
            self.attribute("glNormal", 3, "d", list(self.rng.choice(((0.0, 0.0, 0.0), (1e-30, 1e-30, 0.0)))))
            return
        if suffix in "fd":
            values = [self.f(-1.0, 1.0, special=0.08) for _ in range(3)]
        else:
            top = {"b": 127, "s": 32767, "i": 2147483647}[suffix]
            values = [self.rng.choice((-top, 0, top, self.rng.randint(-top, top))) for _ in range(3)]
        self.attribute("glNormal", 3, suffix, values)

    def attribute(self, base: str, n: int, suffix: str, values: list) -> None:
        """glVertex3f(x, y, z), glVertex3fv([x, y, z]) or glVertex(x, y, z) (and colours, normals);
        now and then a *v call with the wrong number of values."""
        style = self.rng.random()
        if style < 0.2:
            v = list(values)
            if self.chance(0.03):
                v = v[:-1] if self.chance(0.5) else v + [0.5]
            self.emit(f"{base}{n}{suffix}v", v)
        elif style < 0.27:
            self.emit(base, *values)
        else:
            self.emit(f"{base}{n}{suffix}", *self.wrong_type(list(values)))

    def vertex_count(self, mode: int) -> int:
        if self.chance(0.08):
            return self.rng.randint(0, 2)
        return {C.GL_POINTS: self.rng.randint(1, 6), C.GL_LINES: 2 * self.rng.randint(1, 3),
                C.GL_TRIANGLES: 3 * self.rng.randint(1, 2), C.GL_QUADS: 4 * self.rng.randint(1, 2),
                }.get(mode, self.rng.randint(3, 8))

    def immediate(self) -> None:
        mode = self.enum(MODES, bad=0.03)
        self.emit("glBegin", mode)
        for _ in range(self.vertex_count(mode)):
            if self.chance(0.35):
                self.color()
            if self.chance(0.3):
                self.normal()
            if self.chance(0.12):
                self.tex_coord()
            if self.chance(0.04):
                self.other_attribute()
            if self.chance(0.03):
                self.wrong_place() if self.chance(0.5) else self.wrong_in_begin()
            self.vertex()
        if self.compiling or self.chance(0.98):     # a list leaves no glBegin open behind its calls
            self.emit("glEnd")

    def other_attribute(self) -> None:
        """glSecondaryColor, glFogCoord, glEdgeFlag or glIndex inside glBegin/glEnd."""
        roll = self.rng.randrange(4)
        if roll == 0:
            self.emit(self.rng.choice(("glSecondaryColor3f", "glSecondaryColor3d")), *(self.f(0, 1) for _ in range(3)))
        elif roll == 1:
            self.emit(self.rng.choice(("glFogCoordf", "glFogCoordd")), self.f(-1, 2, special=0.05))
        elif roll == 2:
            self.emit("glEdgeFlag", self.rng.choice((0, 1, 1)))
        else:
            self.emit("glIndexi", self.rng.randint(0, 5))

    def wrong_place(self) -> None:
        """A call that is not allowed between glBegin and glEnd."""
        choice = self.rng.randrange(8)
        if choice == 0:
            self.emit("glEnable", C.GL_DEPTH_TEST)
        elif choice == 1:
            self.emit("glLoadIdentity")
        elif choice == 2:
            self.emit("glGetError")
        elif choice == 3:
            self.emit("glGetIntegerv", C.GL_MATRIX_MODE)
        elif choice == 4:
            self.emit("glClear", C.GL_COLOR_BUFFER_BIT)
        elif choice == 5:
            self.emit("glPushMatrix")
        elif choice == 6:
            self.emit("glDrawArrays", C.GL_POINTS, 0, 0)
        else:
            self.emit("glBegin", C.GL_POINTS)

    def unbalanced(self) -> None:
        """A lone glEnd, or a glBegin left open for the calls that follow."""
        if self.chance(0.6):
            self.emit("glEnd")
        else:
            self.emit("glBegin", self.enum(MODES, bad=0.0))

    # -- client arrays ------------------------------------------------------------------------------

    def array_data(self, kind: int, size: int, type_: int, count: int, columns: int) -> np.ndarray:
        dtype = np.dtype(DTYPES.get(type_, np.float32))
        if dtype.kind == "f":
            lo, hi = (0.0, 1.0) if kind == C.GL_COLOR_ARRAY else (-1.1, 1.1)
            values = [self.f(lo, hi, special=0.02) for _ in range(count * columns)]
        elif kind == C.GL_COLOR_ARRAY:
            info = np.iinfo(dtype)
            values = [self.rng.choice((0, info.max, self.rng.randint(0, info.max))) for _ in range(count * columns)]
        else:
            info = np.iinfo(dtype)
            small = (0, 1, 0, 1, info.max) + ((-1, info.min) if info.min < 0 else ())
            values = [self.rng.choice(small) for _ in range(count * columns)]
        with np.errstate(over="ignore"):      # 1e300 in a float32 array is inf, as intended
            return np.array(values, dtype=dtype).reshape(count, columns)

    def pointer(self) -> None:
        kind = self.rng.choice(list(ARRAYS))
        call, sizes, types = POINTER_RULES[kind]
        size = self.rng.choice(sizes) if sizes else IMPLIED_SIZES.get(kind, 1)
        if sizes and self.chance(0.05):
            size = self.rng.choice((0, 1, 2, 5, -1))
        if types is None:
            type_ = C.GL_UNSIGNED_BYTE
        elif self.chance(0.05):
            type_ = self.rng.choice((0, 0x1234, C.GL_UNSIGNED_INT, C.GL_BYTE))
        else:
            type_ = self.rng.choice(types)
        count = self.rng.randint(3, 12)
        itemsize = np.dtype(DTYPES.get(type_, np.float32)).itemsize
        columns = max(size, 1) if size in range(1, 5) else 3
        roll = self.rng.random()
        if roll < 0.7:
            stride = 0
        elif roll < 0.8:
            stride = columns * itemsize
        elif roll < 0.93:
            columns += self.rng.randint(1, 3)
            stride = columns * itemsize
        else:
            stride = self.rng.choice((-1, -4, MAX_STRIDE, 1 << 20))
        data = self.array_data(kind, size, type_, count, columns)
        typed = () if types is None else (type_,)
        self.emit(call, *((size,) if sizes else ()), *typed, stride, data)
        valid = (not sizes or size in sizes) and (types is None or type_ in types)
        if not self.inside and valid and 0 <= stride <= MAX_STRIDE:
            element = size * itemsize
            step = stride or element
            self.arrays[kind].capacity = 0 if data.nbytes < element else 1 + (data.nbytes - element) // step
        if self.chance(0.6):
            self.enable_array(kind, True)

    def interleaved(self) -> None:
        """glInterleavedArrays: sets the format's arrays, enables them and disables the others of
        its kinds, the edge flag and index arrays (so the model follows it exactly)."""
        if self.inside:
            return
        format_ = self.enum(INTERLEAVED, bad=0.04)
        count = self.rng.randint(3, 9)
        layout = INTERLEAVED_LAYOUT.get(format_)
        if layout is None:
            self.emit("glInterleavedArrays", format_, 0, np.zeros(16, np.float32))
            return
        texcoords, colour, normal, vertex = layout
        record = bytearray()
        for _ in range(count):
            record += floats([self.f(0, 1) for _ in range(texcoords)]).tobytes()
            if colour and colour[1]:
                record += bytes(self.rng.choice((0, 255, 128, 64)) for _ in range(4))
            elif colour:
                record += floats([self.f(0, 1) for _ in range(colour[0])]).tobytes()
            if normal:
                record += floats([self.f(-1, 1) for _ in range(3)]).tobytes()
            record += floats([self.f(-1.1, 1.1) for _ in range(vertex)]).tobytes()
        self.emit("glInterleavedArrays", format_, 0, np.frombuffer(bytes(record), np.uint8).copy())
        held = {C.GL_VERTEX_ARRAY: True, C.GL_COLOR_ARRAY: bool(colour), C.GL_NORMAL_ARRAY: normal,
                C.GL_TEXTURE_COORD_ARRAY: bool(texcoords), C.GL_EDGE_FLAG_ARRAY: False, C.GL_INDEX_ARRAY: False}
        for kind, on in held.items():
            self.arrays[kind].enabled = on
            if on:
                self.arrays[kind].capacity = count

    def enable_array(self, kind: int, on: bool) -> None:
        self.emit("glEnableClientState" if on else "glDisableClientState", kind)
        if not self.inside:
            self.arrays[kind].enabled = on

    def client_state(self) -> None:
        roll = self.rng.random()
        if roll < 0.75:
            self.enable_array(self.rng.choice(list(ARRAYS)), self.chance(0.6))
        elif roll < 0.85:
            # glEnable/glDisable accept the client arrays in Mesa's compatibility profile.
            kind, on = self.rng.choice(list(ARRAYS)), self.chance(0.5)
            self.emit("glEnable" if on else "glDisable", kind)
            if not self.inside:
                self.arrays[kind].enabled = on
        elif roll < 0.93:
            self.emit(self.rng.choice(("glEnableClientState", "glDisableClientState")),
                      self.rng.choice(BAD_ENUMS + (C.GL_DEPTH_TEST,)))
        else:
            self.emit("glClientActiveTexture", self.rng.choice((C.GL_TEXTURE0, C.GL_TEXTURE0 + 8, 0x1234)))
            self.emit("glClientActiveTexture", C.GL_TEXTURE0)   # the model knows unit 0's arrays only

    def readable(self) -> int | None:
        """How many elements every enabled array can give (None: a draw could read out of
        bounds or through a missing pointer, so no draw is generated)."""
        enabled = [a for a in self.arrays.values() if a.enabled]
        if any(a.capacity is None for a in enabled):
            return None
        return min((a.capacity for a in enabled), default=1000)

    def draw_arrays(self) -> None:
        limit = self.readable()
        if limit is None:
            return
        mode = self.enum(MODES, bad=0.04)
        any_enabled = any(a.enabled for a in self.arrays.values())
        if self.chance(0.6):
            first = self.rng.randint(0, max(0, limit - 1))
            count = self.rng.randint(0, max(0, limit - first))
            if self.chance(0.04):
                count = -1
            elif self.chance(0.04) and not any_enabled:
                first = -1
            self.emit("glDrawArrays", mode, first, count)
            return
        type_ = self.rng.choice(list(INDEX_TYPES)) if not self.chance(0.04) else C.GL_FLOAT
        n = self.rng.randint(1, 12)
        top = min(max(limit, 1) - 1, 255)
        indices = np.array([self.rng.randint(0, top) for _ in range(n)],
                           dtype=DTYPES.get(type_, np.uint32))
        count = self.rng.randint(0, n) if not self.chance(0.04) else -1
        self.emit("glDrawElements", mode, count, type_, indices)

    def array_elements(self) -> None:
        limit = self.readable()
        null_enabled = any(a.enabled and a.capacity is None for a in self.arrays.values())
        if limit is None and not (null_enabled and self.chance(0.12)):
            return          # the rare, deliberate Mesa crash when an enabled array has no pointer
        limit = limit or 3
        wrap = self.chance(0.85)
        if wrap:
            self.emit("glBegin", self.enum(MODES, bad=0.0))
        for _ in range(self.rng.randint(1, 6)):
            self.emit("glArrayElement", self.rng.randint(0, max(0, limit - 1)) if not self.chance(0.03) else -1)
        if wrap:
            self.emit("glEnd")

    # -- state ----------------------------------------------------------------------------------

    def capability(self) -> None:
        roll = self.rng.random()
        if roll < 0.85:
            cap = self.rng.choice(list(DRAWN_CAPS))
        else:
            cap = self.rng.choice(BAD_ENUMS)
        self.emit("glEnable" if self.chance(0.65) else "glDisable", cap)

    def depth(self) -> None:
        roll = self.rng.randrange(4)
        if roll == 0:
            self.emit("glDepthFunc", self.enum(DEPTH_FUNCS))
        elif roll == 1:
            self.emit("glDepthMask", self.rng.choice((0, 1, 1, 2)))
        elif roll == 2:
            self.emit("glDepthRange", self.f(0, 1, special=0.15), self.f(0, 1, special=0.15))
        else:
            self.emit("glClearDepth", self.f(0, 1, special=0.15))

    def clear(self) -> None:
        if self.chance(0.5):
            self.emit("glClearColor", *(self.f(0, 1, special=0.1) for _ in range(4)))
        mask = self.rng.choice((C.GL_COLOR_BUFFER_BIT | C.GL_DEPTH_BUFFER_BIT, C.GL_COLOR_BUFFER_BIT,
                                C.GL_DEPTH_BUFFER_BIT, C.GL_STENCIL_BUFFER_BIT, 0x1, 0))
        self.emit("glClear", mask)

    def raster(self) -> None:
        roll = self.rng.randrange(4)
        if roll == 0:
            if self.chance(0.7):
                x, y = self.rng.randint(-4, 8), self.rng.randint(-4, 8)
                self.emit("glViewport", x, y, self.rng.randint(8, SIZE), self.rng.randint(8, SIZE))
            else:
                self.emit("glViewport", 0, 0, self.rng.choice((-1, 0, 100000, SIZE)), self.rng.choice((-1, 0, SIZE)))
        elif roll == 1:
            self.emit("glPointSize", self.f(0.5, 6.0, special=0.2))
        elif roll == 2:
            self.emit("glLineWidth", self.f(0.5, 4.0, special=0.2))
        else:
            self.emit("glShadeModel", self.enum(SHADE_MODELS))

    def matrix_values(self) -> list[float]:
        values = [1.0 if k % 5 == 0 else 0.0 for k in range(16)]
        for k in self.rng.sample(range(16), self.rng.randint(1, 5)):
            values[k] = self.f(-1.0, 1.0, special=0.08)
        if self.chance(0.04):
            values = values[:15] if self.chance(0.5) else values + [0.0]
        return values

    def matrix(self) -> None:
        roll = self.rng.randrange(9)
        d = self.rng.choice("fd")
        if roll == 0:
            self.emit("glMatrixMode", self.enum(MATRIX_MODES))
        elif roll == 1:
            self.emit("glLoadIdentity")
        elif roll == 2:
            self.emit(self.rng.choice(("glLoadMatrix", "glMultMatrix")) + d, self.matrix_values())
        elif roll == 3:
            self.emit("glTranslate" + d, *self.wrong_type([self.f(-0.5, 0.5) for _ in range(3)]))
        elif roll == 4:
            self.emit("glScale" + d, *(self.f(0.5, 1.5) for _ in range(3)))
        elif roll == 5:
            axis = [self.f(-1, 1) for _ in range(3)] if not self.chance(0.1) else [0.0, 0.0, 0.0]
            self.emit("glRotate" + d, self.f(-180, 180), *axis)
        elif roll == 6:
            a, b = self.f(0.8, 2.0, special=0.1), self.f(0.8, 2.0, special=0.1)
            near, far = self.f(-2.0, 0.0, special=0.1), self.f(0.5, 2.0, special=0.1)
            if self.chance(0.05):
                a = -a          # left == right: GL_INVALID_VALUE
            self.emit("glOrtho", -a, a, -b, b, near, far)
        elif roll == 7:
            near = self.f(0.5, 1.5, special=0.1) if not self.chance(0.05) else self.rng.choice((0.0, -1.0))
            self.emit("glMatrixMode", C.GL_PROJECTION)
            self.emit("glLoadIdentity")
            self.emit("glFrustum", -0.5, 0.5, -0.5, 0.5, near, self.f(3.0, 10.0, special=0.05))
            self.emit("glMatrixMode", C.GL_MODELVIEW)
            self.emit("glLoadIdentity")
            self.emit("glTranslatef", 0.0, 0.0, -self.f(1.5, 3.0))
        else:
            self.emit("glMatrixMode", C.GL_PROJECTION)
            self.emit("glLoadIdentity")
            self.emit("glMatrixMode", C.GL_MODELVIEW)
            self.emit("glLoadIdentity")

    def stack(self) -> None:
        if self.chance(0.3):
            self.emit("glMatrixMode", self.enum(MATRIX_MODES, bad=0.0))
        pushes = self.rng.choice((1, 1, 2, 3, 33, 34))
        pops = self.rng.choice((0, 1, pushes, pushes + 1, pushes + 2))
        for _ in range(pushes):
            self.emit("glPushMatrix")
        if self.chance(0.5):
            self.emit("glTranslatef", self.f(-0.3, 0.3), self.f(-0.3, 0.3), 0.0)
        for _ in range(pops):
            self.emit("glPopMatrix")

    def light_params(self, pname: int, ints: bool) -> list:
        if pname == C.GL_POSITION:
            values = [self.f(-2, 2) for _ in range(3)] + [self.rng.choice((0.0, 1.0, 1.0, self.f(-1, 1)))]
        elif pname in (C.GL_SPOT_DIRECTION, C.GL_COLOR_INDEXES):
            values = [self.f(-1, 1) for _ in range(3)] + ([] if self.chance(0.5) else [0.0])
        elif pname == C.GL_SPOT_EXPONENT or pname == C.GL_SHININESS:
            values = [self.f(0, 128, special=0.1) if not self.chance(0.05) else self.rng.choice((129.0, -1.0))]
        elif pname == C.GL_SPOT_CUTOFF:
            values = [self.rng.choice((180.0, self.f(0, 90), 90.0, 91.0, -1.0))]
        elif pname in LIGHT_SCALARS:
            values = [self.f(0, 2, special=0.1) if not self.chance(0.05) else -1.0]
        else:
            values = [self.f(0, 1, special=0.05) for _ in range(4)]
        if ints:
            values = [self.i(-2, 2, special=0.1) if not (isinstance(v, float) and math.isfinite(v) and abs(v) > 2)
                      else int(v) for v in values]
        return values

    def lighting(self) -> None:
        roll = self.rng.randrange(6)
        ints = self.chance(0.2)
        if roll == 0:
            if self.chance(0.7):
                self.emit("glEnable", C.GL_LIGHTING)
            light = self.enum(LIGHTS, bad=0.03) if self.chance(0.6) else C.GL_LIGHT0
            self.emit("glEnable", light if light in LIGHTS else C.GL_LIGHT0)
        if roll <= 2:
            light = self.enum(LIGHTS, bad=0.03) if self.chance(0.5) else C.GL_LIGHT0
            vector = self.chance(0.6)
            pname = self.enum(LIGHT_VECTORS if vector else LIGHT_SCALARS, bad=0.03)
            params = self.light_params(pname, ints)
            if vector or self.chance(0.3):
                self.emit("glLightiv" if ints else "glLightfv", light, pname, params)
            else:
                self.emit("glLighti" if ints else "glLightf", light, pname, *self.wrong_type(params[:1]))
        elif roll == 3:
            face = self.enum(FACES, bad=0.03)
            if self.chance(0.6):
                pname = self.enum(MATERIAL_VECTORS, bad=0.03)
                self.emit("glMaterialiv" if ints else "glMaterialfv", face, pname, self.light_params(pname, ints))
            else:
                value = self.light_params(C.GL_SHININESS, ints)[0]
                self.emit("glMateriali" if ints else "glMaterialf", face, C.GL_SHININESS, value)
        elif roll == 4:
            pname = self.enum(MODEL_PNAMES, bad=0.03)
            if pname == C.GL_LIGHT_MODEL_AMBIENT:
                self.emit("glLightModelfv", pname, [self.f(0, 1) for _ in range(4)])
            elif pname == C.GL_LIGHT_MODEL_COLOR_CONTROL:
                self.emit("glLightModeli", pname, self.enum(COLOR_CONTROLS))
            else:
                self.emit(self.rng.choice(("glLightModeli", "glLightModelf")), pname, self.rng.choice((0, 1, 1, 5)))
        else:
            self.emit("glColorMaterial", self.enum(FACES), self.enum(MATERIAL_VECTORS))
            if self.chance(0.6):
                self.emit("glEnable", C.GL_COLOR_MATERIAL)

    def lit(self) -> None:
        """Lighting on with one or two lights, often with GL_NORMALIZE or GL_RESCALE_NORMAL, so that
        lit drawing is common rather than a coincidence of several random calls."""
        self.emit("glEnable", C.GL_LIGHTING)
        for light in self.rng.sample(list(LIGHTS), self.rng.choice((1, 1, 2))):
            self.emit("glEnable", light)
            if self.chance(0.6):
                self.emit("glLightfv", light, C.GL_POSITION, self.light_params(C.GL_POSITION, False))
        if self.chance(0.6):
            self.emit("glEnable", self.rng.choice((C.GL_NORMALIZE, C.GL_RESCALE_NORMAL)))

    def query(self) -> None:
        roll = self.rng.randrange(6)
        if roll <= 1:
            form = self.rng.choice(("glGetIntegerv", "glGetFloatv", "glGetDoublev", "glGetBooleanv"))
            if self.chance(0.5):
                self.emit(form, self.rng.choice(_query_pnames()))     # any pname of the state table
            else:
                self.emit(form, self.enum(GET_PNAMES, bad=0.04))
        elif roll == 2:
            caps = {**DRAWN_CAPS, **OTHER_CAPS, **ARRAYS}
            self.emit("glIsEnabled", self.enum(caps, bad=0.05))
        elif roll == 3:
            self.emit(self.rng.choice(("glGetLightfv", "glGetLightiv")), self.enum(LIGHTS, bad=0.04),
                      self.enum({**LIGHT_VECTORS, **LIGHT_SCALARS}, bad=0.04))
        elif roll == 4:
            self.emit(self.rng.choice(("glGetMaterialfv", "glGetMaterialiv")), self.enum(FACES, bad=0.04),
                      self.enum({**MATERIAL_VECTORS, C.GL_SHININESS: "GL_SHININESS"}, bad=0.04))
        else:
            w, h = self.rng.randint(0, 4), self.rng.randint(0, 4)
            if self.chance(0.05):
                w = -1
            # Inside the window: GL leaves pixels outside it undefined.
            x, y = self.rng.randint(0, SIZE - max(w, 0)), self.rng.randint(0, SIZE - h)
            self.emit("glReadPixels", x, y, w, h, self.enum(READ_FORMATS, bad=0.03),
                      self.enum(READ_TYPES, bad=0.03))


_PNAMES: list[int] = []


def _query_pnames() -> list[int]:
    if not _PNAMES:
        _PNAMES.extend(query_pnames())
    return _PNAMES


def generate(seed: int, index: int, wide: bool = True) -> list[Call]:
    """Sequence `index` of run `seed`: the same pair always gives the same calls (`wide` False:
    the core call families alone)."""
    rng = random.Random(f"softrender-fuzz:{seed}:{index}")
    generator = _Generator(rng)
    return generator.generate(rng.randint(6, 24), wide)


# ---------------------------------------------------------------------------------------------
# comparing and classifying

@dataclass(frozen=True)
class Mismatch:
    """The first difference between the engine under test and the reference in one sequence."""
    kind: str          # error, exception, value, image, depth, mesa-crash, mesa-hang, test-crash, ...
    call: str          # where it shows ("glDrawArrays", "glGetIntegerv(GL_FRONT_FACE)"; "" for pictures)
    detail: str        # what each engine did
    index: int | None = None     # position in the trace (not part of the class)

    @property
    def key(self) -> str:
        return " | ".join(p for p in (self.kind, self.call, self.detail) if p)


def enum_name(value: Any) -> str:
    for table in (GET_PNAMES, DRAWN_CAPS, OTHER_CAPS, ARRAYS, OTHER_ARRAYS, READ_FORMATS, MODES,
                  _constant_names()):
        if isinstance(value, int) and value in table:
            return table[value]
    return hex(value) if isinstance(value, int) and not isinstance(value, bool) else repr(value)


# Typed variants of one entry point (glVertex3fv, glVertex2s, glVertex) share a class: the issue is
# the entry point's handling, not the suffix. *v forms stay apart (they take a sequence).
_FAMILY = re.compile(r"^(glVertex|glColor|glNormal|glTranslate|glRotate|glScale|glLoadMatrix|glMultMatrix|"
                     r"glLightModel|glLight|glMaterial|glGetLight|glGetMaterial|glGet(?:Integer|Float|Double|Boolean))"
                     r"\d?(?:ub|f|d|i|s|b)?(v?)$")


def call_family(name: str) -> str:
    """glVertex3fv -> glVertex*v, glColor4ub -> glColor*, glGetIntegerv -> glGet*v."""
    match = _FAMILY.match(name)
    if not match:
        return name
    base = "glGet" if match.group(1).startswith("glGet") and match.group(1) not in ("glGetLight", "glGetMaterial") \
        else match.group(1)
    return f"{base}*{match.group(2)}"


def call_label(name: str, args: tuple) -> str:
    """A call as a class names it: its family, and for queries the enum they ask about."""
    family = call_family(name)
    if name.startswith(("glGetInteger", "glGetFloat", "glGetDouble", "glGetBoolean", "glIsEnabled")) and args:
        return f"{family}({enum_name(args[0])})"
    if name.startswith(("glGetLight", "glGetMaterial")) and len(args) >= 2:
        pnames = {**LIGHT_VECTORS, **LIGHT_SCALARS, **MATERIAL_VECTORS, C.GL_SHININESS: "GL_SHININESS"}
        return f"{family}({pnames.get(args[1], enum_name(args[1]))})"
    if name == "glReadPixels" and len(args) >= 6:
        return f"glReadPixels({enum_name(args[4])}, {READ_TYPES.get(args[5], enum_name(args[5]))})"
    return family


def _outcome(record: dict | None, engine: str) -> str:
    if record is None:
        return f"{engine} nothing"
    if "raised" in record:
        return f"{engine} raises {record['raised']}"
    value = record.get("value")
    if record.get("call") == "glGetError":
        return f"{engine} {ERROR_NAMES.get(value, value)}"
    return f"{engine} value"


def _failure_kind(run, role: str) -> str:
    if run.failure == "timeout":
        return f"{role}-hang"
    if run.failure in ("crash", "exit", "protocol"):
        return f"{role}-crash"
    return f"{role}-failure"


def _exception_type(error: str | None) -> str:
    """The exception named on the last line of a worker's error text ("ZeroDivisionError")."""
    for line in reversed((error or "").splitlines()):
        match = re.match(r"\s*([A-Za-z_][\w.]*(Error|Exception|Exit|Interrupt|Warning))\b", line)
        if match:
            return match.group(1).rsplit(".", 1)[-1]
    return (error or "").splitlines()[0][:80] if error else ""


def classify(trace: Trace, test, ref, test_name: str = "softrender",
             reference: str = "llvmpipe") -> Mismatch | None:
    """The first difference between two EngineRuns of `trace` (None when they agree)."""
    if not ref.ok:      # the reference is a Mesa driver: mesa-crash, mesa-hang or mesa-failure
        detail = (ref.error or "").splitlines()[0][:120] if ref.failure not in ("crash", "timeout") else ""
        if ref.failure == "crash":
            match = re.search(r"signal \d+, (\w+)", ref.error or "")
            detail = match.group(1) if match else ""
        return Mismatch(_failure_kind(ref, "mesa"), "", detail)
    if not test.ok:
        return Mismatch(_failure_kind(test, "test"), "", _exception_type(test.error))
    for row in metrics.output_rows(test.outputs, ref.outputs):
        if row["match"]:
            continue
        index, name = row["index"], row["call"]
        t, r = row["test"], row["ref"]
        outcome = f"{_outcome(t, test_name)}, {_outcome(r, reference)}"
        if (t and "raised" in t) or (r and "raised" in r):
            return Mismatch("exception", call_label(name, _args(trace, index)), outcome, index)
        if name == "glGetError":
            before = _previous_call(trace, index)
            return Mismatch("error", call_label(*before) if before else "start", outcome, index)
        return Mismatch("value", call_label(name, _args(trace, index)),
                        outcome if (t is None or r is None) else "values differ", index)
    return picture_mismatch(trace, test, ref)


def picture_mismatch(trace: Trace, test, ref) -> Mismatch | None:
    """Colour, then depth, of two successful runs by the default pass rule (None when they pass)."""
    if not (test.ok and ref.ok):
        return None
    clear = _clear_depth(trace)
    comparison = metrics.compare(test.color, ref.color, test.depth, ref.depth, clear, with_flip=False)
    broken = metrics.check_rule(comparison.metrics, DEFAULT_RULE, True)
    if any(not reason.startswith("depth") for reason in broken):
        alpha_only = comparison.metrics["alpha_max_diff"] > 1 and \
            metrics.channel_diff(test.color[..., :3], ref.color[..., :3]).max() <= 1
        return Mismatch("image", "", "alpha only" if alpha_only else "colour")
    if broken:
        return Mismatch("depth", "", "")
    return None


def _args(trace: Trace, index: int | None) -> tuple:
    return trace.calls[index][1] if index is not None and 0 <= index < len(trace.calls) else ()


def _previous_call(trace: Trace, index: int | None) -> Call | None:
    """The call whose error a glGetError at `index` reports (the last one before it)."""
    i = (index if index is not None else len(trace.calls)) - 1
    while i >= 0 and trace.calls[i][0] == "glGetError":
        i -= 1
    return trace.calls[i] if i >= 0 else None


def _clear_depth(trace: Trace) -> float:
    try:
        return metrics.clear_depth_value(trace.calls)
    except (TypeError, ValueError):
        return 1.0


# Exceptions that are GL's own (raised only with error checking on) and so never an engine's bug.
GL_EXCEPTIONS = ("GLError",)


def internal_exceptions(test, ref) -> list[dict]:
    """softrender's exceptions that are neither GLError nor what PyOpenGL raised at the same call,
    and a failed softrender replay (an exception outside any call, at read-back)."""
    found = []
    if not test.ok:
        if test.failure in (None, "exception"):
            found.append({"call": "(read-back)", "raised": _exception_type(test.error),
                          "message": (test.error or "").splitlines()[-1][:200]})
        return found
    ref_raised = {r.get("index"): r.get("raised") for r in (ref.outputs if ref.ok else []) if "raised" in r}
    for record in test.outputs:
        raised = record.get("raised")
        if raised and raised not in GL_EXCEPTIONS and ref.ok and ref_raised.get(record.get("index")) != raised:
            found.append({"index": record.get("index"), "call": record.get("call"), "raised": raised,
                          "message": record.get("message", "")})
    return found


# ---------------------------------------------------------------------------------------------
# running sequences on both engines

@dataclass
class Outcome:
    index: int
    calls: list[Call]
    trace: Trace
    mismatch: Mismatch | None
    internal: list[dict] = field(default_factory=list)
    picture: Mismatch | None = None     # the final picture's difference, even when an output differed first


class Differ:
    """Runs traces on the engine under test and the reference through an EnginePool's workers."""

    def __init__(self, pool, work_dir: Path, test_engine: str = "softrender", reference: str = "llvmpipe"):
        self.pool, self.work_dir = pool, Path(work_dir)
        self.test_engine, self.reference = test_engine, reference
        self.work_dir.mkdir(parents=True, exist_ok=True)
        self._serial = 0

    def submit(self, trace: Trace):
        """Start both renders of `trace`; returns what `collect` needs."""
        self._serial += 1
        stem = self.work_dir / f"t{self._serial}"
        path = stem.with_suffix(".jsonl")
        trace.save(path)
        futures = {}
        for engine, timeout in ((self.test_engine, TEST_TIMEOUT_S), (self.reference, REFERENCE_TIMEOUT_S)):
            npz = Path(f"{stem}.{engine}.npz")
            futures[engine] = (self.pool.submit(engine, str(path), str(npz), 0, timeout), npz)
        return trace, path, futures

    def collect(self, pending) -> tuple[Any, Any]:
        trace, path, futures = pending
        runs = {}
        for engine, (future, npz) in futures.items():
            try:
                reply = future.result()
            except Exception as exc:
                reply = {"ok": False, "error": f"{type(exc).__name__}: {exc}"}
            runs[engine] = engine_run(engine, reply, None)
            npz.unlink(missing_ok=True)
        path.unlink(missing_ok=True)
        return runs[self.test_engine], runs[self.reference]

    def compare(self, trace: Trace) -> tuple[Mismatch | None, list[dict]]:
        test, ref = self.collect(self.submit(trace))
        return classify(trace, test, ref, self.test_engine, self.reference), internal_exceptions(test, ref)


def run_sequences(differ: Differ, sequences: Iterable[tuple[int, list[Call]]], window: int = 8,
                  on_outcome: Callable[[Outcome], None] | None = None) -> list[Outcome]:
    """Compare every (index, calls) sequence, keeping up to `window` in flight so both workers stay
    busy; a crash or hang costs only its own sequence (the pool replaces the worker)."""
    outcomes, in_flight = [], []

    def finish(entry):
        index, calls, pending = entry
        test, ref = differ.collect(pending)
        trace = pending[0]
        outcome = Outcome(index, calls, trace, classify(trace, test, ref, differ.test_engine, differ.reference),
                          internal_exceptions(test, ref), picture_mismatch(trace, test, ref))
        outcomes.append(outcome)
        if on_outcome:
            on_outcome(outcome)

    for index, calls in sequences:
        trace = to_trace(calls, f"fuzz-{index}")
        in_flight.append((index, calls, differ.submit(trace)))
        if len(in_flight) >= window:
            finish(in_flight.pop(0))
    while in_flight:
        finish(in_flight.pop(0))
    return outcomes


# ---------------------------------------------------------------------------------------------
# shrinking

def shrink(calls: list[Call], still_fails: Callable[[list[Call]], bool],
           budget: int = SHRINK_EVALUATIONS) -> tuple[list[Call], int]:
    """Delta debugging: remove chunks of calls, halving the chunk size when no chunk can go, while
    `still_fails` holds. A matched glBegin/glEnd pair is removed together (an unmatched one alone),
    so the reduced sequence is as balanced as the original. Returns the calls and the number of
    candidates tried."""
    tried = 0
    chunks = 2
    while len(calls) >= 1 and tried < budget:
        size = max(1, math.ceil(len(calls) / chunks))
        removed_any = False
        start = 0
        while start < len(calls) and tried < budget:
            _, partner = begin_end_pairs(calls)
            drop = set(range(start, min(start + size, len(calls))))
            drop |= {partner[i] for i in drop if i in partner}
            candidate = [c for i, c in enumerate(calls) if i not in drop]
            tried += 1
            if len(candidate) < len(calls) and still_fails(candidate):
                calls = candidate
                removed_any = True
            else:
                start += size
        if not removed_any:
            if size == 1:
                break
            chunks = min(len(calls), chunks * 2)
        else:
            chunks = max(2, chunks - 1)
    return calls, tried


def shrink_mismatch(differ: Differ, calls: list[Call], mismatch: Mismatch,
                    budget: int = SHRINK_EVALUATIONS) -> tuple[list[Call], int]:
    def same_class(candidate):
        found, _ = differ.compare(to_trace(candidate, "fuzz-shrink"))
        return found is not None and found.key == mismatch.key
    return shrink(calls, same_class, budget)


# ---------------------------------------------------------------------------------------------
# reproducers: a trace file and a scene to paste

def _literal(value: Any) -> str:
    if isinstance(value, float):
        if math.isnan(value):
            return 'float("nan")'
        if math.isinf(value):
            return 'float("inf")' if value > 0 else '-float("inf")'
        return repr(value)
    if isinstance(value, np.ndarray):
        # float32 elements as their shortest float32 spelling (0.378, not 0.3779999911785126)
        data = ", ".join(str(v) if value.dtype == np.float32 and np.isfinite(v) else _literal(v.item())
                         for v in value.reshape(-1))
        return f"np.array([{data}], dtype=np.{value.dtype.name}).reshape{tuple(value.shape)!r}"
    if isinstance(value, (list, tuple)):
        inner = ", ".join(_literal(v) for v in value)
        return f"[{inner}]" if isinstance(value, list) else f"({inner}{',' if len(value) == 1 else ''})"
    if isinstance(value, np.generic):
        return _literal(value.item())
    if isinstance(value, Handle):
        return f"h{value.index}"
    if isinstance(value, CallbackRef):         # an engine function, or one of conformance/callbacks.py
        if value.name.startswith("gl"):
            return f"{'glu' if value.name.startswith('glu') else 'gl'}.{value.name}"
        return f"CallbackRef({value.name!r})"
    if isinstance(value, (bytes, bytearray)):
        return repr(bytes(value))
    return repr(value)


def _enum_literal(name: str, position: int, value: Any) -> str:
    for prefix, positions in ENUM_ARGS.items():
        if name.startswith(prefix) and position in positions and isinstance(value, int):
            tables = (MODES, DRAWN_CAPS, OTHER_CAPS, ARRAYS, OTHER_ARRAYS, GET_PNAMES, LIGHTS, FACES,
                      LIGHT_VECTORS, LIGHT_SCALARS, MATERIAL_VECTORS, MODEL_PNAMES, DEPTH_FUNCS,
                      MATRIX_MODES, SHADE_MODELS, TYPES, READ_FORMATS, READ_TYPES, COLOR_CONTROLS,
                      {C.GL_SHININESS: "GL_SHININESS"}, *ENUM_TABLES, _constant_names())
            if name in ("glDrawArrays", "glDrawElements", "glBegin") and position == 0:
                tables = (MODES,)
            for table in tables:
                if value in table:
                    return f"{'glu' if table[value].startswith('GLU_') else 'gl'}.{table[value]}"
    return _literal(value)


_CONSTANT_NAMES: dict[int, str] = {}


def _constant_names() -> dict[int, str]:
    """Every GL_ constant's value to its name (the shortest of the names a value has)."""
    if not _CONSTANT_NAMES:
        for name, value in sorted(vars(C).items(), key=lambda kv: (len(kv[0]), kv[0])):
            if name.startswith("GL_") and isinstance(value, int) and value > 1:
                _CONSTANT_NAMES.setdefault(value, name)
    return _CONSTANT_NAMES


def scene_source(function: str, description: str, trace: Trace) -> str:
    """A scene module holding the trace's calls as code."""
    lines = ['"""A difference found by `python -m conformance fuzz`, shrunk: paste the function into a',
             'module under conformance/scenes/ to keep it as a regression scene."""',
             "import numpy as np  # noqa: F401  (arrays, when the calls have any)", "",
             "from conformance.scenes import scene", "", "",
             f"@scene(feature={FEATURE!r}, width={trace.width}, height={trace.height})",
             f"def {function}(gl, glu, glut):",
             f'    """{description}"""']
    objects = 0
    for name, args in trace.calls:
        namespace = "glut" if name.startswith("glut") else "glu" if name.startswith("glu") else "gl"
        rendered = ", ".join(_enum_literal(name, k, a) for k, a in enumerate(args))
        made = ""
        if name in OBJECT_MAKERS:       # the handle later calls name as h0, h1, ...
            made, objects = f"h{objects} = ", objects + 1
        lines.append(f"    {made}{namespace}.{name}({rendered})")
    if any(isinstance(a, CallbackRef) for _, args in trace.calls for a in args):
        lines.insert(4, "from conformance.trace import CallbackRef  # noqa: F401  (named callbacks)")
    return "\n".join(lines) + "\n"


def _slug(text: str) -> str:
    return re.sub(r"[^a-z0-9]+", "_", text.lower()).strip("_")[:60] or "mismatch"


# ---------------------------------------------------------------------------------------------
# a whole run

@dataclass
class ClassReport:
    mismatch: Mismatch
    sequences: list[int] = field(default_factory=list)
    reproducer: list[Call] | None = None
    original_length: int = 0
    tried: int = 0
    files: dict[str, str] = field(default_factory=dict)
    more: list[dict] = field(default_factory=list)     # further distinct reproducers (--examples)


def fuzz(pool, out_dir: str | Path, seed: int = 0, n: int = 100, shrink_classes: bool = True,
         test_engine: str = "softrender", reference: str = "llvmpipe",
         sequences: Iterable[tuple[int, list[Call]]] | None = None, shrink_budget: int = SHRINK_EVALUATIONS,
         progress: bool = False, examples: int = 1, total: int | None = None) -> dict:
    """Generate and compare `n` sequences (or the given ones), group the mismatches by class, shrink
    the first `examples` sequences of each class (a large class such as "image | colour" often
    holds several causes; identical reductions are kept once), write the reproducers and
    DIR/fuzz.json; returns the summary."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    work = out_dir / "work"
    differ = Differ(pool, work, test_engine, reference)
    started = time.perf_counter()
    todo = sequences if sequences is not None else ((i, generate(seed, i)) for i in range(n))
    if total is None:
        total = len(sequences) if isinstance(sequences, (list, tuple)) else n
    done = [0]

    def tick(outcome):
        done[0] += 1
        if progress and (done[0] % 25 == 0 or done[0] == total):
            print(f"  {done[0]}/{total} sequences", file=sys.stderr)

    # each engine's workers kept busy: a few sequences queued per worker
    window = 8 * getattr(pool, "workers_per_engine", 1)
    outcomes = run_sequences(differ, todo, window=window, on_outcome=tick)
    compared_s = time.perf_counter() - started
    classes: dict[str, ClassReport] = {}
    for outcome in outcomes:
        if outcome.mismatch is not None:
            report = classes.setdefault(outcome.mismatch.key, ClassReport(outcome.mismatch))
            report.sequences.append(outcome.index)
    ordered = sorted(classes.values(), key=lambda c: (-len(c.sequences), c.mismatch.key))
    by_index = {o.index: o for o in outcomes}
    shutil.rmtree(out_dir / "reproducers", ignore_errors=True)     # a previous run's are not this run's
    (out_dir / "reproducers").mkdir()
    for number, report in enumerate(ordered, start=1):
        seen: set[str] = set()
        for k, index in enumerate(report.sequences[:max(1, examples)]):
            outcome = by_index[index]
            calls, tried = outcome.calls, 0
            if shrink_classes:
                calls, tried = shrink_mismatch(differ, outcome.calls, report.mismatch, shrink_budget)
            text = json.dumps([_call_text(c) for c in calls])
            if text in seen:
                continue
            seen.add(text)
            stem = f"{number:02d}-{_slug(report.mismatch.key)}" + (f"-{chr(ord('a') + k)}" if k else "")
            files = _write_reproducer(out_dir / "reproducers", stem, seed, index, report.mismatch,
                                      len(outcome.calls), calls)
            if k == 0:
                report.original_length, report.tried, report.reproducer, report.files = \
                    len(outcome.calls), tried, calls, files
            else:
                report.more.append({"sequence": index, "original_calls": len(outcome.calls),
                                    "shrunk_calls": len(calls), "reproducer": [_call_text(c) for c in calls],
                                    **files})
    internal_classes = _internal_classes(differ, outcomes, out_dir / "reproducers", seed,
                                         shrink_budget if shrink_classes else 0)
    shutil.rmtree(work, ignore_errors=True)
    internal = [{"sequence": o.index, **e} for o in outcomes for e in o.internal]
    summary = {
        "seed": seed, "sequences": len(outcomes), "test_engine": test_engine, "reference": reference,
        "size": [SIZE, SIZE], "mismatching": sum(o.mismatch is not None for o in outcomes),
        "pictures_differ": sum(o.picture is not None for o in outcomes),
        "by_kind": _count_kinds(outcomes),
        "elapsed_s": round(time.perf_counter() - started, 1), "compare_s": round(compared_s, 1),
        "classes": [{"class": c.mismatch.key, "kind": c.mismatch.kind, "call": c.mismatch.call,
                     "detail": c.mismatch.detail, "count": len(c.sequences), "sequences": c.sequences,
                     "original_calls": c.original_length, "shrunk_calls": len(c.reproducer or []),
                     "shrink_tried": c.tried, "reproducer": [_call_text(x) for x in c.reproducer or []],
                     **c.files, "more_reproducers": c.more} for c in ordered],
        "internal_exceptions": internal,
        "internal_classes": internal_classes,
    }
    (out_dir / "fuzz.json").write_text(json.dumps(summary, indent=1) + "\n")
    return summary


def internal_key(exception: dict) -> str:
    """The class of a softrender-internal exception: its type and the start of its message, numbers
    left out. Not the call: an exception from the pipeline surfaces at whichever call flushes the
    batch (glGetError, glEnable, read-back), so the call says nothing about its cause."""
    message = re.sub(r"[-+]?\d[\d.e+-]*", "#", str(exception.get("message", "")))
    message = message.split("\n")[-1].split(": ", 1)[-1] if exception.get("call") == "(read-back)" else message
    return f"{exception['raised']}: {message[:48]}".rstrip(": ")


def _internal_classes(differ: Differ, outcomes: list[Outcome], folder: Path, seed: int,
                      budget: int) -> list[dict]:
    """softrender's own exceptions grouped by type and call family, one sequence of each shrunk
    (while the same exception at the same family persists) and written like the classes."""
    groups: dict[str, list[Outcome]] = {}
    for outcome in outcomes:
        for key in dict.fromkeys(internal_key(e) for e in outcome.internal):
            groups.setdefault(key, []).append(outcome)
    found = []
    for number, (key, members) in enumerate(sorted(groups.items(), key=lambda kv: (-len(kv[1]), kv[0])), 1):
        first = members[0]

        def persists(candidate, key=key):
            test, ref = differ.collect(differ.submit(to_trace(candidate, "fuzz-shrink")))
            return any(internal_key(e) == key for e in internal_exceptions(test, ref))
        calls, tried = shrink(first.calls, persists, budget) if budget else (first.calls, 0)
        stem = f"internal-{number:02d}-{_slug(key)}"
        files = _write_reproducer(folder, stem, seed, first.index,
                                  Mismatch("internal", "", key), len(first.calls), calls)
        found.append({"class": key, "count": len(members), "sequences": [o.index for o in members],
                      "original_calls": len(first.calls), "shrunk_calls": len(calls), "shrink_tried": tried,
                      "reproducer": [_call_text(c) for c in calls], **files})
    return found


def _write_reproducer(folder: Path, stem: str, seed: int, index: int, mismatch: Mismatch,
                      original_length: int, calls: list[Call]) -> dict[str, str]:
    """The shrunk sequence as DIR/reproducers/STEM.jsonl.gz and as a scene in STEM.py."""
    trace = to_trace(calls, stem)
    trace.save(folder / f"{stem}.jsonl.gz")
    function = f"fuzz_s{seed}_{index}_{_slug(mismatch.kind)}"
    description = (f"{mismatch.key}. Sequence {index} of `python -m conformance fuzz --seed {seed}`, "
                   f"shrunk from {original_length} to {len(calls)} calls.")
    (folder / f"{stem}.py").write_text(scene_source(function, description, trace))
    return {"trace": f"reproducers/{stem}.jsonl.gz", "scene": f"reproducers/{stem}.py"}


def _count_kinds(outcomes: list[Outcome]) -> dict[str, int]:
    """Sequences by the kind of their first difference (error, exception, value, image, ...)."""
    counts: dict[str, int] = {}
    for outcome in outcomes:
        if outcome.mismatch is not None:
            counts[outcome.mismatch.kind] = counts.get(outcome.mismatch.kind, 0) + 1
    return dict(sorted(counts.items(), key=lambda kv: -kv[1]))


def _call_text(call: Call) -> str:
    name, args = call
    return f"{name}({', '.join(_enum_literal(name, k, a).replace('gl.', '') for k, a in enumerate(args))})"


def table(summary: dict, max_calls: int = 12) -> str:
    """The terminal summary: classes by count, each with its minimal reproducer."""
    kinds = ", ".join(f"{count} {kind}" for kind, count in summary["by_kind"].items())
    lines = [f"{summary['sequences']} sequences (seed {summary['seed']}), {summary['mismatching']} differ "
             f"from {summary['reference']}" + (f" first in: {kinds}" if kinds else "")
             + f"; {summary['pictures_differ']} final pictures differ; {len(summary['classes'])} classes; "
             f"{len(summary['internal_exceptions'])} internal exceptions in {summary['test_engine']}; "
             f"{summary['elapsed_s']} s"]
    if summary["classes"]:
        width = max(len(str(c["count"])) for c in summary["classes"])
        lines.append("")
        lines.append(f"{'count':>{max(width, 5)}}  class")
    for c in summary["classes"]:
        lines.append(f"{c['count']:>{max(width, 5)}}  {c['class']}")
        for example in [c] + c.get("more_reproducers", []):
            shown = example["reproducer"][:max_calls]
            more = len(example["reproducer"]) - len(shown)
            lines.append(f"{'':>{max(width, 5)}}    " + "; ".join(shown)
                         + (f"; ... {more} more" if more > 0 else "")
                         + (f"  [{example['trace']}]" if example.get("trace") else ""))
    if summary.get("internal_classes"):
        lines.append("")
        lines.append(f"{summary['test_engine']}'s own exceptions (neither GLError nor what PyOpenGL raised "
                     "at that call), by type and message:")
        for c in summary["internal_classes"]:
            lines.append(f"{c['count']:>5}  {c['class']}")
            shown = c["reproducer"][:max_calls]
            more = len(c["reproducer"]) - len(shown)
            lines.append("         " + "; ".join(shown) + (f"; ... {more} more" if more > 0 else "")
                         + f"  [{c['trace']}]")
    return "\n".join(lines)
