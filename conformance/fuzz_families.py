"""The fuzzer's call families beyond the core (conformance/fuzz.py): per-fragment state, textures,
the pixel path, clip planes, attribute stacks, display lists, evaluators, selection and feedback,
GLU quadrics, tessellation and matrices, and calls made where they are not allowed (between
glBegin and glEnd, in select mode, while a list compiles).

`Families` is a mixin of fuzz._Generator: it uses the generator's value helpers (f, i, enum,
chance, emit) and its model of the client arrays. Every image handed to a call holds exactly the
bytes the call reads under the unpack alignment the generator set (a shorter one would make Mesa
read past the array: undefined, not a difference).
"""
from __future__ import annotations

import math

import numpy as np

from softrender import constants as C

from .trace import CallbackRef, Handle


def _names(*names: str) -> dict[int, str]:
    return {getattr(C, n): n for n in names}


FRAGMENT_CAPS = _names("GL_BLEND", "GL_FOG", "GL_ALPHA_TEST", "GL_SCISSOR_TEST", "GL_STENCIL_TEST",
                       "GL_CULL_FACE", "GL_POLYGON_OFFSET_FILL", "GL_POLYGON_OFFSET_LINE",
                       "GL_POLYGON_OFFSET_POINT", "GL_LINE_STIPPLE", "GL_POLYGON_STIPPLE",
                       "GL_COLOR_LOGIC_OP", "GL_DITHER", "GL_POINT_SMOOTH", "GL_LINE_SMOOTH",
                       "GL_COLOR_SUM", "GL_TEXTURE_2D", "GL_TEXTURE_1D", "GL_TEXTURE_GEN_S",
                       "GL_TEXTURE_GEN_T", "GL_AUTO_NORMAL")
COMPARE_FUNCS = _names("GL_NEVER", "GL_LESS", "GL_EQUAL", "GL_LEQUAL", "GL_GREATER", "GL_NOTEQUAL",
                       "GL_GEQUAL", "GL_ALWAYS")
BLEND_FACTORS = _names("GL_ZERO", "GL_ONE", "GL_SRC_COLOR", "GL_ONE_MINUS_SRC_COLOR", "GL_DST_COLOR",
                       "GL_ONE_MINUS_DST_COLOR", "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA", "GL_DST_ALPHA",
                       "GL_ONE_MINUS_DST_ALPHA", "GL_SRC_ALPHA_SATURATE", "GL_CONSTANT_COLOR",
                       "GL_ONE_MINUS_CONSTANT_COLOR", "GL_CONSTANT_ALPHA", "GL_ONE_MINUS_CONSTANT_ALPHA")
BLEND_EQUATIONS = _names("GL_FUNC_ADD", "GL_FUNC_SUBTRACT", "GL_FUNC_REVERSE_SUBTRACT", "GL_MIN", "GL_MAX")
STENCIL_OPS = _names("GL_KEEP", "GL_ZERO", "GL_REPLACE", "GL_INCR", "GL_DECR", "GL_INVERT",
                     "GL_INCR_WRAP", "GL_DECR_WRAP")
LOGIC_OPS = {C.GL_CLEAR + k: name for k, name in enumerate(
    ("GL_CLEAR", "GL_AND", "GL_AND_REVERSE", "GL_COPY", "GL_AND_INVERTED", "GL_NOOP", "GL_XOR", "GL_OR",
     "GL_NOR", "GL_EQUIV", "GL_INVERT", "GL_OR_REVERSE", "GL_COPY_INVERTED", "GL_OR_INVERTED", "GL_NAND",
     "GL_SET"))}
FOG_MODES = _names("GL_LINEAR", "GL_EXP", "GL_EXP2")
FOG_SCALARS = _names("GL_FOG_DENSITY", "GL_FOG_START", "GL_FOG_END", "GL_FOG_INDEX")
FACES = _names("GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK")
POLYGON_MODES = _names("GL_POINT", "GL_LINE", "GL_FILL")
HINT_TARGETS = _names("GL_PERSPECTIVE_CORRECTION_HINT", "GL_POINT_SMOOTH_HINT", "GL_LINE_SMOOTH_HINT",
                      "GL_POLYGON_SMOOTH_HINT", "GL_FOG_HINT", "GL_GENERATE_MIPMAP_HINT")
HINT_MODES = _names("GL_DONT_CARE", "GL_FASTEST", "GL_NICEST")

TEXTURE_TARGETS = _names("GL_TEXTURE_1D", "GL_TEXTURE_2D")
INTERNAL_FORMATS = {**_names("GL_RGBA", "GL_RGB", "GL_LUMINANCE", "GL_ALPHA", "GL_LUMINANCE_ALPHA",
                             "GL_INTENSITY", "GL_RGBA8", "GL_RGB5_A1", "GL_RGBA4", "GL_RGB8",
                             "GL_LUMINANCE8", "GL_R3_G3_B2"), 1: "1", 2: "2", 3: "3", 4: "4"}
# client formats with their component counts, and types with their numpy dtypes
IMAGE_FORMATS = {C.GL_RGBA: 4, C.GL_RGB: 3, C.GL_BGRA: 4, C.GL_BGR: 3, C.GL_LUMINANCE: 1,
                 C.GL_LUMINANCE_ALPHA: 2, C.GL_ALPHA: 1, C.GL_RED: 1, C.GL_GREEN: 1}
IMAGE_TYPES = {C.GL_UNSIGNED_BYTE: np.uint8, C.GL_BYTE: np.int8, C.GL_UNSIGNED_SHORT: np.uint16,
               C.GL_SHORT: np.int16, C.GL_UNSIGNED_INT: np.uint32, C.GL_FLOAT: np.float32}
FORMAT_NAMES = _names("GL_RGBA", "GL_RGB", "GL_BGRA", "GL_BGR", "GL_LUMINANCE", "GL_LUMINANCE_ALPHA",
                      "GL_ALPHA", "GL_RED", "GL_GREEN", "GL_DEPTH_COMPONENT", "GL_STENCIL_INDEX",
                      "GL_COLOR_INDEX")
TYPE_NAMES = _names("GL_UNSIGNED_BYTE", "GL_BYTE", "GL_UNSIGNED_SHORT", "GL_SHORT", "GL_UNSIGNED_INT",
                    "GL_INT", "GL_FLOAT", "GL_BITMAP")
TEX_PARAMS = {C.GL_TEXTURE_MIN_FILTER: _names("GL_NEAREST", "GL_LINEAR", "GL_NEAREST_MIPMAP_NEAREST",
                                              "GL_LINEAR_MIPMAP_NEAREST", "GL_NEAREST_MIPMAP_LINEAR",
                                              "GL_LINEAR_MIPMAP_LINEAR"),
              C.GL_TEXTURE_MAG_FILTER: _names("GL_NEAREST", "GL_LINEAR"),
              C.GL_TEXTURE_WRAP_S: _names("GL_REPEAT", "GL_CLAMP", "GL_CLAMP_TO_EDGE", "GL_CLAMP_TO_BORDER",
                                          "GL_MIRRORED_REPEAT"),
              C.GL_TEXTURE_WRAP_T: _names("GL_REPEAT", "GL_CLAMP", "GL_CLAMP_TO_EDGE", "GL_CLAMP_TO_BORDER",
                                          "GL_MIRRORED_REPEAT"),
              C.GL_GENERATE_MIPMAP: {0: "GL_FALSE", 1: "GL_TRUE"},
              C.GL_TEXTURE_BASE_LEVEL: {0: "0", 1: "1"}, C.GL_TEXTURE_MAX_LEVEL: {0: "0", 2: "2", 1000: "1000"}}
TEX_PARAM_NAMES = _names("GL_TEXTURE_MIN_FILTER", "GL_TEXTURE_MAG_FILTER", "GL_TEXTURE_WRAP_S",
                         "GL_TEXTURE_WRAP_T", "GL_GENERATE_MIPMAP", "GL_TEXTURE_BASE_LEVEL",
                         "GL_TEXTURE_MAX_LEVEL", "GL_TEXTURE_BORDER_COLOR", "GL_TEXTURE_MIN_LOD",
                         "GL_TEXTURE_MAX_LOD", "GL_TEXTURE_LOD_BIAS", "GL_TEXTURE_PRIORITY")
ENV_MODES = _names("GL_MODULATE", "GL_DECAL", "GL_BLEND", "GL_REPLACE", "GL_ADD", "GL_COMBINE")
TEXGEN_MODES = _names("GL_OBJECT_LINEAR", "GL_EYE_LINEAR", "GL_SPHERE_MAP", "GL_NORMAL_MAP",
                      "GL_REFLECTION_MAP")
LEVEL_PNAMES = _names("GL_TEXTURE_WIDTH", "GL_TEXTURE_HEIGHT", "GL_TEXTURE_INTERNAL_FORMAT",
                      "GL_TEXTURE_BORDER", "GL_TEXTURE_RED_SIZE", "GL_TEXTURE_ALPHA_SIZE",
                      "GL_TEXTURE_LUMINANCE_SIZE")
TEXTURE_UNITS = {C.GL_TEXTURE0: "GL_TEXTURE0", C.GL_TEXTURE1: "GL_TEXTURE1", C.GL_TEXTURE0 + 8: "GL_TEXTURE8"}

PIXEL_COPY_TYPES = _names("GL_COLOR", "GL_DEPTH", "GL_STENCIL")
TRANSFER_PNAMES = _names("GL_RED_SCALE", "GL_GREEN_BIAS", "GL_ALPHA_SCALE", "GL_DEPTH_SCALE",
                         "GL_DEPTH_BIAS", "GL_INDEX_SHIFT", "GL_MAP_COLOR")
STORE_PNAMES = _names("GL_UNPACK_ALIGNMENT", "GL_PACK_ALIGNMENT", "GL_UNPACK_LSB_FIRST",
                      "GL_UNPACK_SWAP_BYTES", "GL_PACK_SWAP_BYTES")
ACCUM_OPS = _names("GL_ACCUM", "GL_LOAD", "GL_RETURN", "GL_MULT", "GL_ADD")
CLIP_PLANES = {C.GL_CLIP_PLANE0 + k: f"GL_CLIP_PLANE{k}" for k in range(6)}
ATTRIB_BITS = _names("GL_CURRENT_BIT", "GL_POINT_BIT", "GL_LINE_BIT", "GL_POLYGON_BIT",
                     "GL_POLYGON_STIPPLE_BIT", "GL_PIXEL_MODE_BIT", "GL_LIGHTING_BIT", "GL_FOG_BIT",
                     "GL_DEPTH_BUFFER_BIT", "GL_ACCUM_BUFFER_BIT", "GL_STENCIL_BUFFER_BIT",
                     "GL_VIEWPORT_BIT", "GL_TRANSFORM_BIT", "GL_ENABLE_BIT", "GL_COLOR_BUFFER_BIT",
                     "GL_HINT_BIT", "GL_EVAL_BIT", "GL_LIST_BIT", "GL_TEXTURE_BIT", "GL_SCISSOR_BIT",
                     "GL_ALL_ATTRIB_BITS")
LIST_MODES = _names("GL_COMPILE", "GL_COMPILE_AND_EXECUTE")
LIST_ID_TYPES = {C.GL_UNSIGNED_BYTE: np.uint8, C.GL_BYTE: np.int8, C.GL_UNSIGNED_SHORT: np.uint16,
                 C.GL_SHORT: np.int16, C.GL_UNSIGNED_INT: np.uint32, C.GL_INT: np.int32,
                 C.GL_FLOAT: np.float32}
MAP1_TARGETS = {C.GL_MAP1_VERTEX_3: 3, C.GL_MAP1_VERTEX_4: 4, C.GL_MAP1_COLOR_4: 4, C.GL_MAP1_NORMAL: 3,
                C.GL_MAP1_TEXTURE_COORD_1: 1, C.GL_MAP1_TEXTURE_COORD_2: 2, C.GL_MAP1_INDEX: 1}
MAP2_TARGETS = {C.GL_MAP2_VERTEX_3: 3, C.GL_MAP2_VERTEX_4: 4, C.GL_MAP2_COLOR_4: 4, C.GL_MAP2_NORMAL: 3,
                C.GL_MAP2_TEXTURE_COORD_2: 2}
MAP_NAMES = {**{t: n for n, t in vars(C).items() if n.startswith(("GL_MAP1_", "GL_MAP2_")) and
                t in {**MAP1_TARGETS, **MAP2_TARGETS}}}
MESH_MODES = _names("GL_POINT", "GL_LINE", "GL_FILL")
MAP_QUERIES = _names("GL_COEFF", "GL_ORDER", "GL_DOMAIN")
FEEDBACK_TYPES = _names("GL_2D", "GL_3D", "GL_3D_COLOR", "GL_3D_COLOR_TEXTURE", "GL_4D_COLOR_TEXTURE")
RENDER_MODES = _names("GL_RENDER", "GL_SELECT", "GL_FEEDBACK")
INTERLEAVED = _names("GL_V2F", "GL_V3F", "GL_C4UB_V2F", "GL_C3F_V3F", "GL_N3F_V3F", "GL_C4F_N3F_V3F",
                     "GL_T2F_V3F", "GL_T2F_C4UB_V3F", "GL_T2F_C4F_N3F_V3F")
# format -> (texture coordinates, colour (size, ubyte?), normal, vertex size), in glInterleavedArrays' order
INTERLEAVED_LAYOUT = {C.GL_V2F: (0, None, False, 2), C.GL_V3F: (0, None, False, 3),
                      C.GL_C4UB_V2F: (0, (4, True), False, 2), C.GL_C3F_V3F: (0, (3, False), False, 3),
                      C.GL_N3F_V3F: (0, None, True, 3), C.GL_C4F_N3F_V3F: (0, (4, False), True, 3),
                      C.GL_T2F_V3F: (2, None, False, 3), C.GL_T2F_C4UB_V3F: (2, (4, True), False, 3),
                      C.GL_T2F_C4F_N3F_V3F: (2, (4, False), True, 3)}
QUADRIC_STYLES = {C.GLU_FILL: "GLU_FILL", C.GLU_LINE: "GLU_LINE", C.GLU_POINT: "GLU_POINT",
                  C.GLU_SILHOUETTE: "GLU_SILHOUETTE"}
QUADRIC_NORMALS = {C.GLU_SMOOTH: "GLU_SMOOTH", C.GLU_FLAT: "GLU_FLAT", C.GLU_NONE: "GLU_NONE"}
QUADRIC_ORIENTATIONS = {C.GLU_OUTSIDE: "GLU_OUTSIDE", C.GLU_INSIDE: "GLU_INSIDE"}
WINDING_RULES = {C.GLU_TESS_WINDING_ODD: "GLU_TESS_WINDING_ODD", C.GLU_TESS_WINDING_NONZERO:
                 "GLU_TESS_WINDING_NONZERO", C.GLU_TESS_WINDING_POSITIVE: "GLU_TESS_WINDING_POSITIVE",
                 C.GLU_TESS_WINDING_NEGATIVE: "GLU_TESS_WINDING_NEGATIVE",
                 C.GLU_TESS_WINDING_ABS_GEQ_TWO: "GLU_TESS_WINDING_ABS_GEQ_TWO"}
TESS_CALLBACKS = {C.GLU_TESS_BEGIN: "GLU_TESS_BEGIN", C.GLU_TESS_VERTEX: "GLU_TESS_VERTEX",
                  C.GLU_TESS_END: "GLU_TESS_END", C.GLU_TESS_COMBINE: "GLU_TESS_COMBINE",
                  C.GLU_TESS_EDGE_FLAG: "GLU_TESS_EDGE_FLAG", C.GLU_TESS_WINDING_RULE: "GLU_TESS_WINDING_RULE"}
OBJECT_MAKERS = ("gluNewQuadric", "gluNewTess", "gluNewNurbsRenderer")

# Names for reproducer scenes: every table above, by value (the first table that holds a value
# names it, so the tables where a value is ambiguous come first in ENUM_TABLES's users).
ENUM_TABLES = (FRAGMENT_CAPS, COMPARE_FUNCS, BLEND_FACTORS, BLEND_EQUATIONS, STENCIL_OPS, LOGIC_OPS,
               FOG_MODES, FOG_SCALARS, POLYGON_MODES, HINT_TARGETS, HINT_MODES, TEXTURE_TARGETS,
               FORMAT_NAMES, TYPE_NAMES, TEX_PARAM_NAMES, ENV_MODES, TEXGEN_MODES, LEVEL_PNAMES,
               TEXTURE_UNITS, PIXEL_COPY_TYPES, TRANSFER_PNAMES, STORE_PNAMES, ACCUM_OPS, CLIP_PLANES,
               LIST_MODES, MAP_NAMES, MESH_MODES, MAP_QUERIES, FEEDBACK_TYPES, RENDER_MODES, INTERLEAVED,
               QUADRIC_STYLES, QUADRIC_NORMALS, QUADRIC_ORIENTATIONS, WINDING_RULES, TESS_CALLBACKS)


def query_pnames() -> list[int]:
    """Every pname of softrender's glGet table (state/queries.py), in a fixed order."""
    from softrender.state import queries
    return sorted(queries.TABLE)


def floats(values, dtype=np.float32) -> np.ndarray:
    """values as a float array; 1e300 in float32 is inf, as intended."""
    with np.errstate(over="ignore"):
        return np.array(values, dtype=dtype)


def image_bytes(width: int, height: int, depth: int, components: int, itemsize: int, alignment: int) -> int:
    """Bytes an image of that size reads under GL_UNPACK_ALIGNMENT (rows padded, the last row not)."""
    if width <= 0 or height <= 0 or depth <= 0:
        return 0
    row = width * components * itemsize
    padded = math.ceil(row / alignment) * alignment if itemsize < alignment else row
    return padded * (height * depth - 1) + row


class Families:
    """The wider call families; the generator's `table` weighs them (see fuzz._Generator.generate)."""

    # -- values ----------------------------------------------------------------------------------

    def image(self, width: int, height: int, format_: int, type_: int, depth: int = 1) -> np.ndarray:
        """Pixel data of exactly the bytes the call reads (a flat array of the type's dtype)."""
        dtype = np.dtype(IMAGE_TYPES.get(type_, np.uint8))
        components = IMAGE_FORMATS.get(format_, 1)
        size = image_bytes(width, height, depth, components, dtype.itemsize, self.unpack_alignment)
        count = math.ceil(size / dtype.itemsize)
        if dtype.kind == "f":
            return floats([self.f(0.0, 1.0, special=0.02) for _ in range(count)], dtype)
        info = np.iinfo(dtype)
        return np.array([self.rng.choice((info.min, info.max, 0, self.rng.randint(info.min, info.max)))
                         for _ in range(count)], dtype=dtype)

    def count(self, lo: int, hi: int) -> int:
        """A count of steps GL or GLU loops over (slices, loops, grid segments): now and then 0, -1
        or one past a limit, never 2**31 (libGLU would loop that many times: a hang of its own,
        not a difference)."""
        if self.chance(0.08):
            return self.rng.choice((0, -1, 1, 2, 241, 1000))
        return self.rng.randint(lo, hi)

    def size(self, top: int = 8) -> int:
        if self.chance(0.04):
            return self.rng.choice((0, -1))
        return self.rng.randint(1, top)

    # -- per-fragment state ----------------------------------------------------------------------

    def fragment_cap(self) -> None:
        self.emit("glEnable" if self.chance(0.6) else "glDisable", self.enum(FRAGMENT_CAPS, bad=0.02))

    def fragment_state(self) -> None:
        roll = self.rng.randrange(12)
        if roll == 0:
            if self.chance(0.8):
                self.emit("glBlendFunc", self.enum(BLEND_FACTORS), self.enum(BLEND_FACTORS))
            else:
                self.emit("glBlendFuncSeparate", *(self.enum(BLEND_FACTORS) for _ in range(4)))
        elif roll == 1:
            if self.chance(0.5):
                self.emit("glBlendEquation", self.enum(BLEND_EQUATIONS))
            else:
                self.emit("glBlendColor", *(self.f(0, 1, special=0.1) for _ in range(4)))
        elif roll == 2:
            self.emit("glAlphaFunc", self.enum(COMPARE_FUNCS), self.f(0, 1, special=0.1))
        elif roll == 3:
            self.emit("glStencilFunc", self.enum(COMPARE_FUNCS), self.i(0, 3, special=0.1),
                      self.rng.choice((0xFF, 0x0F, 1, 0xFFFFFFFF, 0)))
        elif roll == 4:
            if self.chance(0.7):
                self.emit("glStencilOp", *(self.enum(STENCIL_OPS) for _ in range(3)))
            else:
                self.emit(self.rng.choice(("glStencilMask", "glClearStencil")), self.i(0, 255, special=0.1))
        elif roll == 5:
            x, y = self.rng.randint(-2, 20), self.rng.randint(-2, 20)
            self.emit("glScissor", x, y, self.size(32), self.size(32))
        elif roll == 6:
            if self.chance(0.5):
                self.emit("glColorMask", *(self.rng.choice((0, 1, 1)) for _ in range(4)))
            else:
                self.emit("glLogicOp", self.enum(LOGIC_OPS))
        elif roll == 7:
            self.fog()
        elif roll == 8:
            if self.chance(0.5):
                self.emit("glCullFace", self.enum(FACES))
            else:
                self.emit("glFrontFace", self.enum(_names("GL_CW", "GL_CCW")))
        elif roll == 9:
            if self.chance(0.6):
                self.emit("glPolygonMode", self.enum(FACES), self.enum(POLYGON_MODES))
            else:
                self.emit("glPolygonOffset", self.f(-2, 2, special=0.1), self.f(-2, 2, special=0.1))
        elif roll == 10:
            if self.chance(0.6):
                self.emit("glLineStipple", self.i(1, 3, special=0.1), self.rng.choice((0xFFFF, 0x0F0F, 0xAAAA, 0)))
            else:
                self.emit("glPolygonStipple", bytes(self.rng.choice((0x55, 0xFF, 0x0F, 0x00)) for _ in range(128)))
        else:
            self.emit("glHint", self.enum(HINT_TARGETS), self.enum(HINT_MODES))

    def fog(self) -> None:
        roll = self.rng.randrange(4)
        if roll == 0:
            self.emit(self.rng.choice(("glFogi", "glFogf")), C.GL_FOG_MODE, self.enum(FOG_MODES))
        elif roll == 1:
            self.emit("glFogf", self.enum(FOG_SCALARS), self.f(-1, 2, special=0.1))
        elif roll == 2:
            self.emit("glFogfv", C.GL_FOG_COLOR, [self.f(0, 1) for _ in range(4)])
        else:
            self.emit("glFogi", C.GL_FOG_COORD_SRC,
                      self.rng.choice((C.GL_FOG_COORD, C.GL_FRAGMENT_DEPTH, C.GL_FOG_COORD)))

    # -- textures ----------------------------------------------------------------------------------

    def texture(self) -> None:
        roll = self.rng.randrange(11)
        target = self.enum(TEXTURE_TARGETS, bad=0.02) if self.chance(0.3) else C.GL_TEXTURE_2D
        if roll <= 2:
            self.tex_image(target)
        elif roll == 3:
            self.emit("glBindTexture", target, self.rng.choice((0, 1, 1, 2, 3)))
        elif roll == 4:
            pname = self.rng.choice(list(TEX_PARAMS))
            self.emit(self.rng.choice(("glTexParameteri", "glTexParameterf")), target, pname,
                      self.enum(TEX_PARAMS[pname], bad=0.04))
        elif roll == 5:
            self.emit("glTexParameterfv", target, C.GL_TEXTURE_BORDER_COLOR, [self.f(0, 1) for _ in range(4)])
        elif roll == 6:
            if self.chance(0.7):
                self.emit("glTexEnvi", C.GL_TEXTURE_ENV, C.GL_TEXTURE_ENV_MODE, self.enum(ENV_MODES))
            else:
                self.emit("glTexEnvfv", C.GL_TEXTURE_ENV, C.GL_TEXTURE_ENV_COLOR, [self.f(0, 1) for _ in range(4)])
        elif roll == 7:
            coord = self.rng.choice((C.GL_S, C.GL_T))
            self.emit("glTexGeni", coord, C.GL_TEXTURE_GEN_MODE, self.enum(TEXGEN_MODES))
        elif roll == 8:
            self.tex_sub_image(target)
        elif roll == 9:
            self.texture_objects()
        else:
            self.texture_query(target)

    def tex_image(self, target: int) -> None:
        internal = self.enum(INTERNAL_FORMATS, bad=0.03)
        format_ = self.rng.choice(list(IMAGE_FORMATS))
        type_ = self.rng.choice(list(IMAGE_TYPES)) if self.chance(0.4) else C.GL_UNSIGNED_BYTE
        level = 0 if self.chance(0.85) else self.rng.choice((1, 2, -1))
        border = 0 if self.chance(0.95) else self.rng.choice((1, 2))
        width = self.size()
        height = 1 if target == C.GL_TEXTURE_1D else self.size()
        data = self.image(width, height, format_, type_)
        if self.chance(0.1):
            self.emit("glCopyTexImage2D", C.GL_TEXTURE_2D, level, internal, self.rng.randint(0, 24),
                      self.rng.randint(0, 24), width, height, border)
        elif target == C.GL_TEXTURE_1D:
            self.emit("glTexImage1D", target, level, internal, width, border, format_, type_, data)
        else:
            self.emit("glTexImage2D", target, level, internal, width, height, border, format_, type_, data)

    def tex_sub_image(self, target: int) -> None:
        x, y = self.rng.randint(-1, 4), self.rng.randint(-1, 4)
        width, height = self.size(4), self.size(4)
        if self.chance(0.3):
            self.emit("glCopyTexSubImage2D", C.GL_TEXTURE_2D, 0, x, y, self.rng.randint(0, 24),
                      self.rng.randint(0, 24), width, height)
            return
        format_ = self.rng.choice(list(IMAGE_FORMATS))
        type_ = self.rng.choice((C.GL_UNSIGNED_BYTE, C.GL_FLOAT))
        data = self.image(width, height, format_, type_)
        self.emit("glTexSubImage2D", C.GL_TEXTURE_2D, 0, x, y, width, height, format_, type_, data)

    def texture_objects(self) -> None:
        roll = self.rng.randrange(4)
        if roll == 0:
            self.emit("glGenTextures", self.rng.choice((1, 2, 0, -1)))
        elif roll == 1:
            self.emit("glDeleteTextures", [self.rng.choice((0, 1, 2, 3, 7))])
        elif roll == 2:
            self.emit("glIsTexture", self.rng.choice((0, 1, 2, 3)))
        else:
            self.emit("glActiveTexture", self.enum(TEXTURE_UNITS, bad=0.05))

    def texture_query(self, target: int) -> None:
        roll = self.rng.randrange(4)
        if roll == 0:
            self.emit(self.rng.choice(("glGetTexParameteriv", "glGetTexParameterfv")), target,
                      self.enum(TEX_PARAM_NAMES, bad=0.04))
        elif roll == 1:
            self.emit("glGetTexLevelParameteriv", target, self.rng.choice((0, 0, 1, -1)),
                      self.enum(LEVEL_PNAMES, bad=0.04))
        elif roll == 2:
            self.emit("glGetTexEnviv", C.GL_TEXTURE_ENV, self.rng.choice((C.GL_TEXTURE_ENV_MODE, 0x1234)))
        else:
            self.emit("glGetTexImage", target, 0, self.rng.choice((C.GL_RGBA, C.GL_RGB, C.GL_ALPHA)),
                      self.rng.choice((C.GL_UNSIGNED_BYTE, C.GL_FLOAT)))

    def tex_coord(self) -> None:
        """A texture coordinate (inside glBegin/glEnd from `immediate`, or current outside)."""
        n = self.rng.choice((1, 2, 2, 3, 4))
        values = [self.f(-0.5, 1.5, special=0.03) for _ in range(n)]
        if self.chance(0.15):
            self.emit(f"glMultiTexCoord{n}f", self.enum(TEXTURE_UNITS, bad=0.05), *values)
        else:
            self.attribute("glTexCoord", n, self.rng.choice("ffd"), values)

    # -- the pixel path ------------------------------------------------------------------------------

    def pixels(self) -> None:
        roll = self.rng.randrange(8)
        if roll == 0:
            n = self.rng.choice((2, 3, 4))
            suffix = self.rng.choice("fdi")
            values = [self.f(-1.2, 1.2) if suffix != "i" else self.i(-1, 1) for _ in range(n)]
            if n == 4:
                values[3] = self.rng.choice((1.0, 1.0, 0.0, -1.0)) if suffix != "i" else 1
            self.emit(f"glRasterPos{n}{suffix}", *values)
        elif roll == 1:
            self.emit("glWindowPos2i", self.rng.randint(-4, 36), self.rng.randint(-4, 36))
        elif roll == 2:
            width, height = self.size(12), self.size(12)
            rows = max(height, 0)
            row = math.ceil(max(width, 0) / 8)
            padded = math.ceil(row / self.unpack_alignment) * self.unpack_alignment
            length = padded * (rows - 1) + row if rows and row else 0
            data = bytes(self.rng.choice((0xFF, 0xAA, 0x0F, 0x81)) for _ in range(length))
            self.emit("glBitmap", width, height, self.f(-2, 4), self.f(-2, 4), self.f(-4, 8), self.f(-4, 8), data)
        elif roll == 3:
            self.draw_pixels()
        elif roll == 4:
            self.emit("glCopyPixels", self.rng.randint(0, 20), self.rng.randint(0, 20), self.size(10),
                      self.size(10), self.enum(PIXEL_COPY_TYPES, bad=0.04))
        elif roll == 5:
            self.emit("glPixelZoom", self.rng.choice((1.0, 2.0, -1.0, 0.5, 1.5)),
                      self.rng.choice((1.0, 2.0, -1.0, 0.5)))
        elif roll == 6:
            pname = self.enum(TRANSFER_PNAMES, bad=0.03)
            value = self.i(0, 1) if pname in (C.GL_INDEX_SHIFT, C.GL_MAP_COLOR) else self.f(-0.5, 1.5, special=0.05)
            self.emit("glPixelTransferi" if isinstance(value, int) else "glPixelTransferf", pname, value)
        else:
            self.pixel_store()

    def pixel_store(self) -> None:
        pname = self.enum(STORE_PNAMES, bad=0.03)
        if pname in (C.GL_UNPACK_ALIGNMENT, C.GL_PACK_ALIGNMENT):
            value = self.rng.choice((1, 2, 4, 8, 4, 3, 0))
        else:
            value = self.rng.choice((0, 1))
        self.emit("glPixelStorei", pname, value)
        if pname == C.GL_UNPACK_ALIGNMENT and value in (1, 2, 4, 8) and not self.inside and not self.compiling:
            self.unpack_alignment = value
        if pname == C.GL_UNPACK_SWAP_BYTES:
            pass    # byte order changes values, never sizes

    def draw_pixels(self) -> None:
        width, height = self.size(8), self.size(8)
        roll = self.rng.random()
        if roll < 0.7:
            format_ = self.rng.choice(list(IMAGE_FORMATS))
            type_ = self.rng.choice((C.GL_UNSIGNED_BYTE, C.GL_FLOAT, C.GL_UNSIGNED_SHORT))
            data = self.image(width, height, format_, type_)
        elif roll < 0.85:
            format_, type_ = C.GL_DEPTH_COMPONENT, C.GL_FLOAT
            data = floats([self.f(0, 1, special=0.05) for _ in range(max(width * height, 0))])
        else:
            format_, type_ = C.GL_STENCIL_INDEX, C.GL_UNSIGNED_BYTE
            data = self.image(width, height, C.GL_ALPHA, type_)
        if self.chance(0.03):
            format_ = self.rng.choice((0x1234, C.GL_COLOR_INDEX))
        self.emit("glDrawPixels", width, height, format_, type_, data)

    def accum(self) -> None:
        if self.chance(0.3):
            self.emit("glClearAccum", *(self.f(0, 1) for _ in range(4)))
        self.emit("glAccum", self.enum(ACCUM_OPS), self.f(0, 1.5, special=0.1))

    # -- clip planes ---------------------------------------------------------------------------------

    def clip_plane(self) -> None:
        plane = self.enum(CLIP_PLANES, bad=0.05)
        roll = self.rng.randrange(3)
        if roll == 0:
            self.emit("glClipPlane", plane, [self.f(-1, 1, special=0.05) for _ in range(4)])
        elif roll == 1:
            self.emit("glEnable" if self.chance(0.7) else "glDisable", plane)
        else:
            self.emit("glGetClipPlane", plane)

    # -- attribute stacks --------------------------------------------------------------------------

    def attrib_stack(self) -> None:
        client = self.chance(0.25)
        push, pop = ("glPushClientAttrib", "glPopClientAttrib") if client else ("glPushAttrib", "glPopAttrib")
        pushes = self.rng.choice((1, 1, 2, 17, 18))
        pops = self.rng.choice((0, 1, pushes, pushes + 1))
        for _ in range(pushes):
            mask = (self.rng.choice((C.GL_CLIENT_PIXEL_STORE_BIT, C.GL_CLIENT_VERTEX_ARRAY_BIT,
                                     C.GL_CLIENT_ALL_ATTRIB_BITS)) if client else
                    self.rng.choice(list(ATTRIB_BITS)) | (self.rng.choice(list(ATTRIB_BITS)) if self.chance(0.3) else 0))
            self.emit(push, mask)
        if client:
            return      # pops of client state would undo the array model; they are not drawn after
        for _ in range(self.rng.randint(0, 2)):
            self.rng.choice((self.fragment_state, self.fragment_cap, self.capability, self.depth))()
        for _ in range(pops):
            self.emit(pop)

    # -- display lists -------------------------------------------------------------------------------

    def display_list(self) -> None:
        roll = self.rng.randrange(6)
        if roll <= 2:
            self.compile_list()
        elif roll == 3:
            self.emit("glCallList", self.rng.choice((1, 2, 3, 0, 99)))
        elif roll == 4:
            base = self.rng.choice((0, 0, 1))
            if self.chance(0.3):
                self.emit("glListBase", base)
            type_ = self.rng.choice(list(LIST_ID_TYPES)) if not self.chance(0.05) else 0x1234
            ids = np.array([self.rng.choice((1, 2, 3, 0)) for _ in range(self.rng.randint(1, 4))],
                           dtype=LIST_ID_TYPES.get(type_, np.uint8))
            self.emit("glCallLists", len(ids) if not self.chance(0.05) else -1, type_, ids)
            if base:
                self.emit("glListBase", 0)
        else:
            self.rng.choice((lambda: self.emit("glGenLists", self.rng.choice((1, 2, 0, -1))),
                             lambda: self.emit("glDeleteLists", self.rng.choice((1, 2, 0)), self.rng.choice((1, 3, 0, -1))),
                             lambda: self.emit("glIsList", self.rng.choice((0, 1, 2)))))()

    def compile_list(self) -> None:
        name = self.rng.choice((1, 1, 2, 3)) if not self.chance(0.04) else 0
        self.emit("glNewList", name, self.enum(LIST_MODES, bad=0.04))
        self.compiling = True
        body = ((self.immediate, 6), (self.capability, 2), (self.fragment_cap, 2), (self.fragment_state, 2),
                (self.matrix, 3), (self.lighting, 2), (self.texture, 1), (self.pixels, 1), (self.draw_arrays, 2),
                (self.evaluator, 1), (self.quadric, 1), (self.wrong_in_list, 1))
        actions, weights = zip(*body)
        for _ in range(self.rng.randint(1, 5)):
            self.rng.choices(actions, weights)[0]()
        if self.chance(0.3):
            self.emit("glCallList", self.rng.choice((1, 2, name)))      # nesting and recursion
        self.compiling = False
        if self.chance(0.97):
            self.emit("glEndList")
        if self.chance(0.5):
            self.emit("glCallList", name)

    def wrong_in_list(self) -> None:
        """Calls that GL executes at once even while a list compiles, or refuses then."""
        self.rng.choice((lambda: self.emit("glNewList", 4, C.GL_COMPILE),
                         lambda: self.emit("glGenLists", 1),
                         lambda: self.emit("glIsList", 1),
                         lambda: self.emit("glGetIntegerv", C.GL_LIST_INDEX),
                         lambda: self.emit("glDeleteLists", 1, 1),
                         lambda: self.emit("glReadPixels", 0, 0, 2, 2, C.GL_RGBA, C.GL_UNSIGNED_BYTE),
                         lambda: self.emit("glRenderMode", C.GL_RENDER),
                         lambda: self.emit("glFinish"),
                         lambda: self.emit("glIsEnabled", C.GL_BLEND)))()

    # -- evaluators ------------------------------------------------------------------------------

    def evaluator(self) -> None:
        roll = self.rng.randrange(6)
        if roll <= 1:
            target = self.enum(MAP1_TARGETS, bad=0.03)
            dims = MAP1_TARGETS.get(target, 3) if not self.chance(0.05) else 2
            order = self.rng.randint(1, 5) if not self.chance(0.05) else self.rng.choice((0, 31))
            u1, u2 = self.f(-1, 0), self.f(0.5, 2)
            if self.chance(0.04):
                u2 = u1
            points = floats([[self.f(-1, 1) for _ in range(dims)] for _ in range(max(order, 1))])
            self.emit(self.rng.choice(("glMap1f", "glMap1d")), target, u1, u2, points)
            if self.chance(0.7):
                self.emit("glEnable", target)
        elif roll == 2:
            target = self.enum(MAP2_TARGETS, bad=0.03)
            dims = MAP2_TARGETS.get(target, 3)
            uorder, vorder = self.rng.randint(1, 4), self.rng.randint(1, 4)
            points = floats([[[self.f(-1, 1) for _ in range(dims)] for _ in range(vorder)]
                             for _ in range(uorder)])
            self.emit(self.rng.choice(("glMap2f", "glMap2d")), target, 0.0, 1.0, 0.0, 1.0, points)
            if self.chance(0.7):
                self.emit("glEnable", target)
        elif roll == 3:
            if self.chance(0.5):
                self.emit("glMapGrid1f", self.count(1, 12), self.f(-1, 0), self.f(0.5, 2))
            else:
                self.emit("glMapGrid2f", self.count(1, 8), 0.0, 1.0, self.count(1, 8), 0.0, 1.0)
        elif roll == 4:
            if self.chance(0.5):
                self.emit("glEvalMesh1", self.enum(_names("GL_POINT", "GL_LINE")), self.count(0, 2), self.count(3, 12))
            else:
                self.emit("glEvalMesh2", self.enum(MESH_MODES), 0, self.count(1, 8), 0, self.count(1, 8))
        else:
            mode = self.rng.choice(list(_names("GL_LINE_STRIP", "GL_POINTS", "GL_TRIANGLE_STRIP")))
            self.emit("glBegin", mode)
            for k in range(self.rng.randint(2, 6)):
                roll = self.rng.random()
                if roll < 0.6:
                    self.emit("glEvalCoord1f", self.f(0, 1))
                elif roll < 0.8:
                    self.emit("glEvalCoord2f", self.f(0, 1), self.f(0, 1))
                else:
                    self.emit("glEvalPoint1", k)
            self.emit("glEnd")
        if self.chance(0.1):
            target = self.rng.choice(list({**MAP1_TARGETS, **MAP2_TARGETS}))
            self.emit("glGetMapfv", target, self.enum(MAP_QUERIES, bad=0.05))

    # -- selection and feedback ------------------------------------------------------------------------

    def select_or_feedback(self) -> None:
        select = self.chance(0.6)
        if select:
            self.emit("glSelectBuffer", self.rng.choice((64, 64, 4, 1, 0, -1)))
        else:
            self.emit("glFeedbackBuffer", self.rng.choice((256, 256, 8, 0, -1)),
                      self.enum(FEEDBACK_TYPES, bad=0.04))
        self.emit("glRenderMode", C.GL_SELECT if select else C.GL_FEEDBACK)
        if select:
            self.emit("glInitNames")
        for _ in range(self.rng.randint(1, 4)):
            roll = self.rng.random()
            if roll < 0.25 and select:
                self.emit(self.rng.choice(("glPushName", "glLoadName")), self.rng.randint(0, 9))
            elif roll < 0.35 and select:
                self.emit("glPopName")
            elif roll < 0.4 and not select:
                self.emit("glPassThrough", self.f(0, 10))
            elif roll < 0.47:
                self.wrong_in_render_mode()
            elif roll < 0.55:
                self.pixels()
            else:
                self.immediate()
        if self.chance(0.92):
            self.emit("glRenderMode", self.enum(RENDER_MODES, bad=0.03) if self.chance(0.1) else C.GL_RENDER)

    def wrong_in_render_mode(self) -> None:
        self.rng.choice((lambda: self.emit("glSelectBuffer", 16),
                         lambda: self.emit("glFeedbackBuffer", 16, C.GL_2D),
                         lambda: self.emit("glRenderMode", C.GL_SELECT),
                         lambda: self.emit("glPushName", 1),
                         lambda: self.emit("glPopName"),
                         lambda: self.emit("glGetIntegerv", C.GL_RENDER_MODE),
                         lambda: self.emit("glPushName", 1) or self.emit("glPushName", 2),
                         lambda: [self.emit("glPushName", k) for k in range(65)]))()

    # -- GLU ---------------------------------------------------------------------------------------

    def new_object(self, maker: str) -> Handle:
        self.emit(maker)
        self.objects += 1
        return Handle(self.objects - 1)

    def quadric(self) -> None:
        q = self.new_object("gluNewQuadric")
        if self.chance(0.6):
            self.emit("gluQuadricDrawStyle", q, self.enum(QUADRIC_STYLES, bad=0.04))
        if self.chance(0.5):
            self.emit("gluQuadricNormals", q, self.enum(QUADRIC_NORMALS, bad=0.04))
        if self.chance(0.3):
            self.emit("gluQuadricOrientation", q, self.enum(QUADRIC_ORIENTATIONS, bad=0.04))
        if self.chance(0.3):
            self.emit("gluQuadricTexture", q, self.rng.choice((0, 1)))
        slices, stacks = self.count(1, 10), self.count(1, 5)
        roll = self.rng.randrange(4)
        if roll == 0:
            self.emit("gluSphere", q, self.f(0.2, 0.9, special=0.05), slices, stacks)
        elif roll == 1:
            self.emit("gluCylinder", q, self.f(0, 0.8), self.f(0, 0.8), self.f(0.1, 1.0), slices, stacks)
        elif roll == 2:
            self.emit("gluDisk", q, self.f(0, 0.3), self.f(0.3, 0.9), slices, stacks)
        else:
            self.emit("gluPartialDisk", q, self.f(0, 0.3), self.f(0.3, 0.9), slices, stacks,
                      self.f(-90, 90), self.f(-360, 360))
        self.emit("gluDeleteQuadric", q)

    def tessellate(self) -> None:
        t = self.new_object("gluNewTess")
        self.emit("gluTessCallback", t, C.GLU_TESS_BEGIN, CallbackRef("glBegin"))
        self.emit("gluTessCallback", t, C.GLU_TESS_VERTEX, CallbackRef("glVertex3dv"))
        self.emit("gluTessCallback", t, C.GLU_TESS_END, CallbackRef("glEnd"))
        self.emit("gluTessCallback", t, C.GLU_TESS_COMBINE, CallbackRef("tess_combine"))
        if self.chance(0.3):
            self.emit("gluTessCallback", t, C.GLU_TESS_EDGE_FLAG, CallbackRef("glEdgeFlag"))
        if self.chance(0.5):
            self.emit("gluTessProperty", t, C.GLU_TESS_WINDING_RULE, self.enum(WINDING_RULES, bad=0.04))
        self.emit("gluTessBeginPolygon", t, None)
        for _ in range(self.rng.choice((1, 1, 2))):
            self.emit("gluTessBeginContour", t)
            for _ in range(self.rng.randint(3, 7)):
                vertex = [self.f(-0.9, 0.9), self.f(-0.9, 0.9), 0.0]
                self.emit("gluTessVertex", t, vertex, vertex)
            self.emit("gluTessEndContour", t)
        self.emit("gluTessEndPolygon", t)
        self.emit("gluDeleteTess", t)

    def glu_matrix(self) -> None:
        roll = self.rng.randrange(4)
        if roll == 0:
            self.emit("gluPerspective", self.f(20, 120, special=0.05), self.f(0.5, 2, special=0.05),
                      self.f(0.1, 1, special=0.05), self.f(2, 10))
        elif roll == 1:
            self.emit("gluLookAt", *(self.f(-1, 1) for _ in range(3)), 0.0, 0.0, -2.0, 0.0, 1.0, 0.0)
        elif roll == 2:
            self.emit("gluOrtho2D", -1.0, self.f(0.5, 2, special=0.05), -1.0, 1.0)
        else:
            self.emit("gluPickMatrix", self.f(0, 32), self.f(0, 32), self.f(1, 8, special=0.05),
                      self.f(1, 8, special=0.05), [0, 0, 32, 32])

    # -- calls in the wrong place ---------------------------------------------------------------

    def wrong_in_begin(self) -> None:
        """A call of the wider families made between glBegin and glEnd (GL_INVALID_OPERATION, or
        allowed: glCallList, glEvalCoord, glMaterial ...)."""
        self.rng.choice((lambda: self.emit("glNewList", 5, C.GL_COMPILE),
                         lambda: self.emit("glEndList"),
                         lambda: self.emit("glCallList", 1),
                         lambda: self.emit("glPushAttrib", C.GL_ALL_ATTRIB_BITS),
                         lambda: self.emit("glPopAttrib"),
                         lambda: self.emit("glRenderMode", C.GL_SELECT),
                         lambda: self.emit("glSelectBuffer", 8),
                         lambda: self.emit("glBindTexture", C.GL_TEXTURE_2D, 1),
                         lambda: self.emit("glGenTextures", 1),
                         lambda: self.emit("glBlendFunc", C.GL_ONE, C.GL_ONE),
                         lambda: self.emit("glFogf", C.GL_FOG_DENSITY, 0.5),
                         lambda: self.emit("glClipPlane", C.GL_CLIP_PLANE0, [1.0, 0.0, 0.0, 0.0]),
                         lambda: self.emit("glPixelStorei", C.GL_PACK_ALIGNMENT, 1),
                         lambda: self.emit("glRasterPos2f", 0.0, 0.0),
                         lambda: self.emit("glEvalMesh1", C.GL_LINE, 0, 4),
                         lambda: self.emit("glEvalCoord1f", 0.5),
                         lambda: self.emit("glMaterialf", C.GL_FRONT, C.GL_SHININESS, 10.0),
                         lambda: self.emit("glEdgeFlag", 0),
                         lambda: self.emit("glFogCoordf", 0.5),
                         lambda: self.emit("glSecondaryColor3f", 0.2, 0.3, 0.4),
                         lambda: self.emit("glIsList", 1),
                         lambda: self.emit("glFlush"),
                         lambda: self.emit("glAccum", C.GL_ACCUM, 0.5),
                         lambda: self.emit("glPushName", 1)))()
