"""The glGet state table: every OpenGL 1.x pname Mesa 22.3's compatibility profile answers.

Each pname has a getter (state -> values) and the type Mesa stores the state in, which decides how
glGetBooleanv, glGetIntegerv, glGetFloatv and glGetDoublev convert it (Mesa's get.c):

  INT     integers, enums and booleans: every form gives the number itself (Booleanv: != 0)
  FLOAT   plain floats, kept as float32: Integerv rounds half away from zero (lroundf, its long
          result cut to 32 bits: 3e9 -> -1294967296, inf and NaN -> 0)
  NORM    normalised float32 (colours, the normal, depth range, matrices): Integerv maps 1.0 to
          2147483647 (FLOAT_TO_INT: the product in double, truncated; out of range and NaN give
          -2147483648, as x86's conversion does)
  DNORM   normalised doubles (the clear depth): as NORM, but glGetDoublev sees the double
  UINT    unsigned integers (the stencil masks): Integerv gives at most 2147483647 (INT_MAX),
          Floatv and Doublev the value itself

glGetBooleanv is value != 0 for every type (NaN is true). The shape of the result is PyOpenGL's
(state/pyopengl_glget.py): PyOpenGL raises KeyError for a pname it does not know, before GL.

A feature that does not draw yet still has its state here with OpenGL's default, so adding its
setter is a matter of setting the field (state/gl_state.py).
"""
import numpy as np

from .. import constants as C
from . import pyopengl_glget
from .gl_state import (CAPABILITIES, CLIENT_ARRAYS, GL_BLEND_EQUATION_ALPHA, GL_FOG_DISTANCE_MODE_NV,
                       GL_FRAGMENT_SHADER_DERIVATIVE_HINT, IMPLEMENTATION, VISUAL_BITS)

INT, FLOAT, NORM, DNORM, UINT = "int", "float", "norm", "dnorm", "uint"
_STORAGE = {INT: np.float64, FLOAT: np.float32, NORM: np.float32, DNORM: np.float64, UINT: np.float64}
GL_POLYGON_OFFSET_CLAMP = 0x8E1B


def stencil_max(state) -> int:
    """The largest value the stencil buffer holds (0 without one): glGet clamps the reference."""
    return (1 << state.visual["stencil_bits"]) - 1

INT_MIN = -2147483648


def _matrix(mode, transpose=False):
    # PyOpenGL reads GL's column-major memory row by row: the transpose of the maths matrix
    return lambda s: s.matrix_stack(mode).top if transpose else s.matrix_stack(mode).top.T


def _const(*values):
    return lambda s: values


def _field(group, name):
    return lambda s: getattr(getattr(s, group), name)


def _pointer(array, attribute):
    return lambda s: (getattr(s.pointers[s.array_key(array)], attribute),)


_MATRICES = {C.GL_MODELVIEW_MATRIX: (C.GL_MODELVIEW, False),
             C.GL_PROJECTION_MATRIX: (C.GL_PROJECTION, False),
             C.GL_TEXTURE_MATRIX: (C.GL_TEXTURE, False),
             C.GL_TRANSPOSE_MODELVIEW_MATRIX: (C.GL_MODELVIEW, True),
             C.GL_TRANSPOSE_PROJECTION_MATRIX: (C.GL_PROJECTION, True),
             C.GL_TRANSPOSE_TEXTURE_MATRIX: (C.GL_TEXTURE, True)}
_STACK_DEPTHS = {C.GL_MODELVIEW_STACK_DEPTH: C.GL_MODELVIEW, C.GL_PROJECTION_STACK_DEPTH: C.GL_PROJECTION,
                 C.GL_TEXTURE_STACK_DEPTH: C.GL_TEXTURE}
_MAX_STACK_DEPTHS = {C.GL_MAX_MODELVIEW_STACK_DEPTH: C.GL_MODELVIEW,
                     C.GL_MAX_PROJECTION_STACK_DEPTH: C.GL_PROJECTION,
                     C.GL_MAX_TEXTURE_STACK_DEPTH: C.GL_TEXTURE}
_ARRAYS = {  # array -> (size pname, type pname, stride pname); None where GL has no such query
    C.GL_VERTEX_ARRAY: (C.GL_VERTEX_ARRAY_SIZE, C.GL_VERTEX_ARRAY_TYPE, C.GL_VERTEX_ARRAY_STRIDE),
    C.GL_NORMAL_ARRAY: (None, C.GL_NORMAL_ARRAY_TYPE, C.GL_NORMAL_ARRAY_STRIDE),
    C.GL_COLOR_ARRAY: (C.GL_COLOR_ARRAY_SIZE, C.GL_COLOR_ARRAY_TYPE, C.GL_COLOR_ARRAY_STRIDE),
    C.GL_INDEX_ARRAY: (None, C.GL_INDEX_ARRAY_TYPE, C.GL_INDEX_ARRAY_STRIDE),
    C.GL_TEXTURE_COORD_ARRAY: (C.GL_TEXTURE_COORD_ARRAY_SIZE, C.GL_TEXTURE_COORD_ARRAY_TYPE,
                               C.GL_TEXTURE_COORD_ARRAY_STRIDE),
    C.GL_EDGE_FLAG_ARRAY: (None, None, C.GL_EDGE_FLAG_ARRAY_STRIDE),
    C.GL_FOG_COORD_ARRAY: (None, C.GL_FOG_COORD_ARRAY_TYPE, C.GL_FOG_COORD_ARRAY_STRIDE),
    C.GL_SECONDARY_COLOR_ARRAY: (C.GL_SECONDARY_COLOR_ARRAY_SIZE, C.GL_SECONDARY_COLOR_ARRAY_TYPE,
                                 C.GL_SECONDARY_COLOR_ARRAY_STRIDE),
}
# Buffer objects are not implemented: every binding is 0 (none), as it starts in GL.
_BUFFER_BINDINGS = (C.GL_ARRAY_BUFFER_BINDING, C.GL_ELEMENT_ARRAY_BUFFER_BINDING,
                    C.GL_VERTEX_ARRAY_BUFFER_BINDING, C.GL_NORMAL_ARRAY_BUFFER_BINDING,
                    C.GL_COLOR_ARRAY_BUFFER_BINDING, C.GL_INDEX_ARRAY_BUFFER_BINDING,
                    C.GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING, C.GL_EDGE_FLAG_ARRAY_BUFFER_BINDING,
                    C.GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING, C.GL_FOG_COORD_ARRAY_BUFFER_BINDING)
# Hints: pname -> field of state.hints
_HINTS = {C.GL_PERSPECTIVE_CORRECTION_HINT: "perspective_correction", C.GL_POINT_SMOOTH_HINT: "point_smooth",
          C.GL_LINE_SMOOTH_HINT: "line_smooth", C.GL_POLYGON_SMOOTH_HINT: "polygon_smooth",
          C.GL_FOG_HINT: "fog", C.GL_GENERATE_MIPMAP_HINT: "generate_mipmap",
          C.GL_TEXTURE_COMPRESSION_HINT: "texture_compression",
          GL_FRAGMENT_SHADER_DERIVATIVE_HINT: "fragment_shader_derivative"}
# Pixel storage (glPixelStore): pname -> field of state.pack / state.unpack
_PIXEL_STORE = {"swap_bytes": (C.GL_PACK_SWAP_BYTES, C.GL_UNPACK_SWAP_BYTES),
                "lsb_first": (C.GL_PACK_LSB_FIRST, C.GL_UNPACK_LSB_FIRST),
                "row_length": (C.GL_PACK_ROW_LENGTH, C.GL_UNPACK_ROW_LENGTH),
                "skip_rows": (C.GL_PACK_SKIP_ROWS, C.GL_UNPACK_SKIP_ROWS),
                "skip_pixels": (C.GL_PACK_SKIP_PIXELS, C.GL_UNPACK_SKIP_PIXELS),
                "alignment": (C.GL_PACK_ALIGNMENT, C.GL_UNPACK_ALIGNMENT),
                "skip_images": (C.GL_PACK_SKIP_IMAGES, C.GL_UNPACK_SKIP_IMAGES),
                "image_height": (C.GL_PACK_IMAGE_HEIGHT, C.GL_UNPACK_IMAGE_HEIGHT)}
# Pixel transfer (glPixelTransfer, glPixelZoom): pname -> (field of state.pixel_transfer, type)
_PIXEL_TRANSFER = {C.GL_MAP_COLOR: ("map_color", INT), C.GL_MAP_STENCIL: ("map_stencil", INT),
                   C.GL_INDEX_SHIFT: ("index_shift", INT), C.GL_INDEX_OFFSET: ("index_offset", INT),
                   C.GL_RED_SCALE: ("red_scale", FLOAT), C.GL_RED_BIAS: ("red_bias", FLOAT),
                   C.GL_GREEN_SCALE: ("green_scale", FLOAT), C.GL_GREEN_BIAS: ("green_bias", FLOAT),
                   C.GL_BLUE_SCALE: ("blue_scale", FLOAT), C.GL_BLUE_BIAS: ("blue_bias", FLOAT),
                   C.GL_ALPHA_SCALE: ("alpha_scale", FLOAT), C.GL_ALPHA_BIAS: ("alpha_bias", FLOAT),
                   C.GL_DEPTH_SCALE: ("depth_scale", FLOAT), C.GL_DEPTH_BIAS: ("depth_bias", FLOAT),
                   C.GL_ZOOM_X: ("zoom_x", FLOAT), C.GL_ZOOM_Y: ("zoom_y", FLOAT)}
_STENCIL_BACK = {0x8800: C.GL_STENCIL_FUNC, 0x8801: C.GL_STENCIL_FAIL, 0x8802: C.GL_STENCIL_PASS_DEPTH_FAIL,
                 0x8803: C.GL_STENCIL_PASS_DEPTH_PASS, 0x8CA3: C.GL_STENCIL_REF,
                 0x8CA4: C.GL_STENCIL_VALUE_MASK, 0x8CA5: C.GL_STENCIL_WRITEMASK}
_TEXTURE_BINDINGS = {C.GL_TEXTURE_BINDING_1D: C.GL_TEXTURE_1D, C.GL_TEXTURE_BINDING_2D: C.GL_TEXTURE_2D,
                     C.GL_TEXTURE_BINDING_3D: C.GL_TEXTURE_3D,
                     C.GL_TEXTURE_BINDING_CUBE_MAP: C.GL_TEXTURE_CUBE_MAP}
# The error glGet answers while the active unit is past the fixed-function units (Mesa's get.c:
# EXTRA_VALID_TEXTURE_UNIT, and LOC_TEXUNIT for the texgen enables)
FIXED_UNIT_PNAMES = {**dict.fromkeys((C.GL_TEXTURE_MATRIX, C.GL_TRANSPOSE_TEXTURE_MATRIX,
                                      C.GL_TEXTURE_STACK_DEPTH, C.GL_CURRENT_TEXTURE_COORDS), 0x0502),
                     **dict.fromkeys((C.GL_TEXTURE_GEN_S, C.GL_TEXTURE_GEN_T, C.GL_TEXTURE_GEN_R,
                                      C.GL_TEXTURE_GEN_Q), 0x0501)}
_PIXEL_MAP_SIZES = range(C.GL_PIXEL_MAP_I_TO_I_SIZE, C.GL_PIXEL_MAP_A_TO_A_SIZE + 1)


def _table():
    f = _field
    t = {
        # current values
        C.GL_CURRENT_COLOR: (lambda s: s.color, NORM),
        C.GL_CURRENT_INDEX: (f("current", "index"), FLOAT),
        C.GL_CURRENT_NORMAL: (lambda s: s.normal, NORM),
        C.GL_CURRENT_TEXTURE_COORDS: (lambda s: s.textures.unit.current_texcoord, FLOAT),
        C.GL_CURRENT_SECONDARY_COLOR: (f("current", "secondary_color"), NORM),
        C.GL_CURRENT_FOG_COORD: (f("current", "fog_coord"), FLOAT),
        C.GL_EDGE_FLAG: (f("current", "edge_flag"), INT),
        C.GL_CURRENT_RASTER_COLOR: (f("raster", "color"), NORM),
        C.GL_CURRENT_RASTER_INDEX: (f("raster", "index"), FLOAT),
        C.GL_CURRENT_RASTER_TEXTURE_COORDS: (lambda s: s.raster.texcoords[s.textures.active], FLOAT),
        C.GL_CURRENT_RASTER_POSITION: (f("raster", "position"), FLOAT),
        C.GL_CURRENT_RASTER_POSITION_VALID: (f("raster", "valid"), INT),
        C.GL_CURRENT_RASTER_DISTANCE: (f("raster", "distance"), FLOAT),
        # transformation
        C.GL_MATRIX_MODE: (lambda s: (s.matrix_mode,), INT),
        C.GL_VIEWPORT: (lambda s: s.viewport, INT),
        C.GL_DEPTH_RANGE: (lambda s: s.depth_range, NORM),
        # colouring and lighting
        C.GL_SHADE_MODEL: (lambda s: (s.shade_model,), INT),
        C.GL_LIGHT_MODEL_AMBIENT: (lambda s: s.light.model_ambient, NORM),
        C.GL_LIGHT_MODEL_LOCAL_VIEWER: (lambda s: (s.light.local_viewer,), INT),
        C.GL_LIGHT_MODEL_TWO_SIDE: (lambda s: (s.light.two_side,), INT),
        C.GL_LIGHT_MODEL_COLOR_CONTROL: (lambda s: (s.light.color_control,), INT),
        C.GL_COLOR_MATERIAL_FACE: (lambda s: (s.light.color_material_face,), INT),
        C.GL_COLOR_MATERIAL_PARAMETER: (lambda s: (s.light.color_material_mode,), INT),
        C.GL_FOG_COLOR: (f("fog", "color"), NORM),
        C.GL_FOG_INDEX: (f("fog", "index"), FLOAT),
        C.GL_FOG_DENSITY: (f("fog", "density"), FLOAT),
        C.GL_FOG_START: (f("fog", "start"), FLOAT),
        C.GL_FOG_END: (f("fog", "end"), FLOAT),
        C.GL_FOG_MODE: (f("fog", "mode"), INT),
        C.GL_FOG_COORD_SRC: (f("fog", "coord_source"), INT),
        GL_FOG_DISTANCE_MODE_NV: (f("fog", "distance_mode"), INT),
        # rasterization
        C.GL_POINT_SIZE: (lambda s: (s.point_size,), FLOAT),
        C.GL_POINT_SIZE_MIN: (f("point", "size_min"), FLOAT),
        C.GL_POINT_SIZE_MAX: (f("point", "size_max"), FLOAT),
        C.GL_POINT_FADE_THRESHOLD_SIZE: (f("point", "fade_threshold"), FLOAT),
        C.GL_POINT_DISTANCE_ATTENUATION: (f("point", "distance_attenuation"), FLOAT),
        C.GL_LINE_WIDTH: (lambda s: (s.line_width,), FLOAT),
        C.GL_LINE_STIPPLE_PATTERN: (f("line", "stipple_pattern"), INT),
        C.GL_LINE_STIPPLE_REPEAT: (f("line", "stipple_repeat"), INT),
        C.GL_POLYGON_MODE: (f("polygon", "mode"), INT),
        C.GL_CULL_FACE_MODE: (f("polygon", "cull_face_mode"), INT),
        C.GL_FRONT_FACE: (f("polygon", "front_face"), INT),
        C.GL_POLYGON_OFFSET_FACTOR: (f("polygon", "offset_factor"), FLOAT),
        C.GL_POLYGON_OFFSET_UNITS: (f("polygon", "offset_units"), FLOAT),
        GL_POLYGON_OFFSET_CLAMP: (_const(0.0), FLOAT),     # glPolygonOffsetClamp: not implemented
        C.GL_SAMPLE_COVERAGE_VALUE: (f("multisample", "coverage_value"), FLOAT),
        # texturing: the bindings of the active unit
        C.GL_ACTIVE_TEXTURE: (lambda s: (C.GL_TEXTURE0 + s.textures.active,), INT),
        C.GL_CLIENT_ACTIVE_TEXTURE: (lambda s: (C.GL_TEXTURE0 + s.textures.client_active,), INT),
        # pixel operations
        C.GL_SCISSOR_BOX: (f("fragment", "scissor_box"), INT),
        C.GL_ALPHA_TEST_FUNC: (f("fragment", "alpha_func"), INT),
        C.GL_ALPHA_TEST_REF: (f("fragment", "alpha_ref"), NORM),
        C.GL_STENCIL_FUNC: (f("fragment", "stencil_func"), INT),
        C.GL_STENCIL_VALUE_MASK: (f("fragment", "stencil_value_mask"), UINT),
        # the reference as given, clamped to the stencil buffer's range when read
        C.GL_STENCIL_REF: (lambda s: (min(max(s.fragment.stencil_ref[0], 0), stencil_max(s)),), INT),
        C.GL_STENCIL_FAIL: (f("fragment", "stencil_fail"), INT),
        C.GL_STENCIL_PASS_DEPTH_FAIL: (f("fragment", "stencil_depth_fail"), INT),
        C.GL_STENCIL_PASS_DEPTH_PASS: (f("fragment", "stencil_depth_pass"), INT),
        C.GL_DEPTH_FUNC: (lambda s: (s.depth_func,), INT),
        C.GL_BLEND_SRC: (f("fragment", "blend_src_rgb"), INT),
        C.GL_BLEND_DST: (f("fragment", "blend_dst_rgb"), INT),
        C.GL_BLEND_SRC_RGB: (f("fragment", "blend_src_rgb"), INT),
        C.GL_BLEND_DST_RGB: (f("fragment", "blend_dst_rgb"), INT),
        C.GL_BLEND_SRC_ALPHA: (f("fragment", "blend_src_alpha"), INT),
        C.GL_BLEND_DST_ALPHA: (f("fragment", "blend_dst_alpha"), INT),
        C.GL_BLEND_EQUATION: (f("fragment", "blend_equation"), INT),
        GL_BLEND_EQUATION_ALPHA: (f("fragment", "blend_equation_alpha"), INT),
        C.GL_BLEND_COLOR: (f("fragment", "blend_color"), NORM),
        C.GL_LOGIC_OP_MODE: (f("fragment", "logic_op"), INT),
        # framebuffer control
        C.GL_DRAW_BUFFER: (f("buffers", "draw"), INT),
        C.GL_READ_BUFFER: (f("buffers", "read"), INT),
        C.GL_INDEX_WRITEMASK: (f("buffers", "index_writemask"), INT),
        C.GL_COLOR_WRITEMASK: (f("buffers", "color_writemask"), INT),
        C.GL_DEPTH_WRITEMASK: (lambda s: (s.depth_mask,), INT),
        C.GL_STENCIL_WRITEMASK: (f("buffers", "stencil_writemask"), UINT),
        C.GL_COLOR_CLEAR_VALUE: (lambda s: s.clear_color, NORM),
        C.GL_INDEX_CLEAR_VALUE: (f("buffers", "index_clear"), INT),
        C.GL_DEPTH_CLEAR_VALUE: (lambda s: (s.clear_depth,), DNORM),
        C.GL_STENCIL_CLEAR_VALUE: (f("buffers", "stencil_clear"), INT),
        C.GL_ACCUM_CLEAR_VALUE: (f("buffers", "accum_clear"), NORM),
        # evaluators
        C.GL_MAP1_GRID_DOMAIN: (f("evaluators", "grid1_domain"), FLOAT),
        C.GL_MAP1_GRID_SEGMENTS: (f("evaluators", "grid1_segments"), INT),
        C.GL_MAP2_GRID_DOMAIN: (f("evaluators", "grid2_domain"), FLOAT),
        C.GL_MAP2_GRID_SEGMENTS: (f("evaluators", "grid2_segments"), INT),
        # display lists, select and feedback, attribute stacks
        C.GL_LIST_MODE: (f("lists", "mode"), INT),
        C.GL_LIST_BASE: (f("lists", "base"), INT),
        C.GL_LIST_INDEX: (f("lists", "index"), INT),
        C.GL_RENDER_MODE: (lambda s: (s.select.render_mode,), INT),
        C.GL_FEEDBACK_BUFFER_SIZE: (lambda s: (s.select.feedback_size,), INT),
        C.GL_FEEDBACK_BUFFER_TYPE: (lambda s: (s.select.feedback_type,), INT),
        C.GL_SELECTION_BUFFER_SIZE: (lambda s: (s.select.selection_size,), INT),
        C.GL_NAME_STACK_DEPTH: (lambda s: (s.select.name_stack_depth,), INT),
        C.GL_ATTRIB_STACK_DEPTH: (lambda s: (len(s.attrib_stack),), INT),
        C.GL_CLIENT_ATTRIB_STACK_DEPTH: (lambda s: (len(s.client_attrib_stack),), INT),
    }
    # Two-sided stencil is not implemented: glStencilFunc/Op/Mask set both faces, so the back
    # face's queries (OpenGL 2.0) read the same fields
    for back, front in _STENCIL_BACK.items():
        t[back] = t[front]
    for pname, (mode, transpose) in _MATRICES.items():
        t[pname] = (_matrix(mode, transpose), NORM)
    # Mesa 22.3 answers GL_TRANSPOSE_TEXTURE_MATRIX from the first unit's stack whatever unit is
    # active (get_hash_params.py points it at TextureMatrixStack[0])
    t[C.GL_TRANSPOSE_TEXTURE_MATRIX] = (lambda s: s.textures.units[0].matrix_stack.top, NORM)
    for pname, mode in _STACK_DEPTHS.items():
        t[pname] = ((lambda m: lambda s: (len(s.matrix_stack(m).matrices),))(mode), INT)
    for pname, mode in _MAX_STACK_DEPTHS.items():
        t[pname] = ((lambda m: lambda s: (s.matrix_stack(m).max_depth,))(mode), INT)
    for pname, target in _TEXTURE_BINDINGS.items():
        t[pname] = ((lambda g: lambda s: (s.textures.unit.bound[g].name,))(target), INT)
    for array, pnames in _ARRAYS.items():
        for pname, attribute in zip(pnames, ("size", "type", "stride")):
            if pname is not None:
                t[pname] = (_pointer(array, attribute), INT)
    for pname in _BUFFER_BINDINGS:
        t[pname] = (_const(0), INT)
    for pname, name in _HINTS.items():
        t[pname] = ((lambda n: lambda s: (getattr(s.hints, n),))(name), INT)
    for name, (pack, unpack) in _PIXEL_STORE.items():
        t[pack] = ((lambda n: lambda s: (getattr(s.pack, n),))(name), INT)
        t[unpack] = ((lambda n: lambda s: (getattr(s.unpack, n),))(name), INT)
    for pname, (name, kind) in _PIXEL_TRANSFER.items():
        t[pname] = ((lambda n: lambda s: (getattr(s.pixel_transfer, n),))(name), kind)
    for pname in _PIXEL_MAP_SIZES:
        t[pname] = ((lambda p: lambda s: (s.pixel_transfer.map_sizes[p],))(pname), INT)
    for pname, (values, kind) in IMPLEMENTATION.items():
        t[pname] = (_const(*values), kind)
    for pname, name in VISUAL_BITS.items():
        t[pname] = ((lambda n: lambda s: (s.visual[n],))(name), INT)
    for cap in CAPABILITIES | CLIENT_ARRAYS:
        if cap in pyopengl_glget.SCALARS:
            t[cap] = ((lambda c: lambda s: (s.is_enabled(c),))(cap), INT)
    return t


TABLE = _table()


def shape(pname):
    """The shape of PyOpenGL's result array for `pname`; KeyError (PyOpenGL's) if it knows none."""
    if pname in pyopengl_glget.SCALARS:
        return (1,)
    if pname in pyopengl_glget.SHAPES:
        return pyopengl_glget.SHAPES[pname]
    raise KeyError(f"Unknown specifier {pname}")


def values(state, pname):
    """The state of `pname` as stored (float32, float64 or integers as float64) and its type."""
    getter, kind = TABLE[pname]
    with np.errstate(over="ignore"):       # a current value beyond float32 (glTexCoord4d(1e300)) is inf
        return np.asarray(getter(state), dtype=_STORAGE[kind]).reshape(-1), kind


def lround_int(v) -> np.ndarray:
    """(GLint) lroundf(v): half away from zero, the 64-bit long cut to 32 bits; non-finite -> 0."""
    d = np.asarray(v, dtype=np.float64)
    rounded = np.where(d >= 0, np.floor(d + 0.5), np.ceil(d - 0.5))
    fits = np.isfinite(rounded) & (np.abs(rounded) < 2.0 ** 63)
    return np.where(fits, rounded, 0.0).astype(np.int64).astype(np.int32)


def c_int(v) -> np.ndarray:
    """C's (GLint) cast of a float on x86: truncation; what does not fit (NaN too) is INT_MIN."""
    d = np.trunc(np.asarray(v, dtype=np.float64))
    fits = (d >= INT_MIN) & (d <= 2147483647.0)      # false for NaN
    return np.where(fits, d, INT_MIN).astype(np.int32)


def float_to_int(v) -> np.ndarray:
    """Mesa's FLOAT_TO_INT: (GLint)(2147483647.0 * v), so 1.0 -> 2147483647."""
    return c_int(np.asarray(v, dtype=np.float64) * 2147483647.0)


def convert(stored: np.ndarray, kind: str, form: str) -> np.ndarray:
    """Mesa's conversion of stored values to the glGet form: "b", "i", "f" or "d"."""
    if form == "b":
        return (stored != 0).astype(np.uint8)
    if form == "f":
        return stored.astype(np.float32)
    if form == "d":
        return stored.astype(np.float64)
    if kind == INT:
        return stored.astype(np.int64).astype(np.int32)
    if kind == UINT:
        return np.minimum(stored, 2147483647.0).astype(np.int32)
    if kind == FLOAT:
        return lround_int(stored)
    return float_to_int(stored)


DTYPES = {"b": np.uint8, "i": np.int32, "f": np.float32, "d": np.float64}


def result(values_: np.ndarray, pname) -> np.ndarray:
    """`values_` in PyOpenGL's shape for `pname`: a numpy scalar for one value, else an array."""
    size = shape(pname)
    count = int(np.prod(size)) if size != (0,) else values_.size
    out = values_[:count]
    if count == 1:
        return out.reshape(())[()]
    return out.reshape(size if size != (0,) else (count,))
