"""The GL state a context carries, with OpenGL's initial values.

Features that do not draw yet (fog, stencil, blending, texturing, ...) keep their state here too,
with OpenGL's defaults, so that every glGet answers (state/queries.py) and a new feature's setter
only has to set its field.
"""
from types import SimpleNamespace

import numpy as np

from .. import constants as C
from .transform import STACK_DEPTHS, MatrixStack
from . import evaluators
from .accuracy import EXACT
from .lighting import N_LIGHTS, LightingState
from .select import SelectState
from .texture import MAX_TEXTURE_UNITS, TEXGEN_ENABLES, TARGETS as TEXTURE_TARGETS, TextureState

# Capabilities glEnable accepts (OpenGL 1.x). Those the pipeline does not act on yet are still
# recorded, so glIsEnabled answers and no valid call raises GL_INVALID_ENUM.
CAPABILITIES = {
    C.GL_ALPHA_TEST, C.GL_AUTO_NORMAL, C.GL_BLEND, C.GL_COLOR_LOGIC_OP, C.GL_COLOR_MATERIAL,
    C.GL_CULL_FACE, C.GL_DEPTH_TEST, C.GL_DITHER, C.GL_FOG, C.GL_INDEX_LOGIC_OP, C.GL_LIGHTING,
    C.GL_LINE_SMOOTH, C.GL_LINE_STIPPLE, C.GL_NORMALIZE, C.GL_POINT_SMOOTH,
    C.GL_POLYGON_OFFSET_FILL, C.GL_POLYGON_OFFSET_LINE, C.GL_POLYGON_OFFSET_POINT,
    C.GL_POLYGON_SMOOTH, C.GL_POLYGON_STIPPLE, C.GL_RESCALE_NORMAL, C.GL_SCISSOR_TEST,
    C.GL_STENCIL_TEST, C.GL_TEXTURE_1D, C.GL_TEXTURE_2D, C.GL_TEXTURE_GEN_S, C.GL_TEXTURE_GEN_T,
    C.GL_TEXTURE_GEN_R, C.GL_TEXTURE_GEN_Q, C.GL_MAP1_VERTEX_3, C.GL_MAP1_VERTEX_4,
    C.GL_MAP2_VERTEX_3, C.GL_MAP2_VERTEX_4, C.GL_MAP1_COLOR_4, C.GL_MAP2_COLOR_4,
    C.GL_MAP1_NORMAL, C.GL_MAP2_NORMAL, C.GL_MAP1_INDEX, C.GL_MAP2_INDEX,
    C.GL_MAP1_TEXTURE_COORD_1, C.GL_MAP1_TEXTURE_COORD_2, C.GL_MAP1_TEXTURE_COORD_3,
    C.GL_MAP1_TEXTURE_COORD_4, C.GL_MAP2_TEXTURE_COORD_1, C.GL_MAP2_TEXTURE_COORD_2,
    C.GL_MAP2_TEXTURE_COORD_3, C.GL_MAP2_TEXTURE_COORD_4, C.GL_MULTISAMPLE,
    C.GL_SAMPLE_ALPHA_TO_COVERAGE, C.GL_SAMPLE_ALPHA_TO_ONE, C.GL_SAMPLE_COVERAGE,
    C.GL_TEXTURE_3D, C.GL_TEXTURE_CUBE_MAP, C.GL_COLOR_SUM,
    # Mesa's compatibility profile takes GL_SAMPLE_COVERAGE_INVERT as a capability as well
    C.GL_SAMPLE_COVERAGE_INVERT,
    *range(C.GL_LIGHT0, C.GL_LIGHT0 + 8), *range(C.GL_CLIP_PLANE0, C.GL_CLIP_PLANE0 + 8),
}
# glEnable(GL_DITHER) and GL_MULTISAMPLE start enabled in OpenGL.
INITIALLY_ENABLED = {C.GL_DITHER, C.GL_MULTISAMPLE}

CLIENT_ARRAYS = {C.GL_VERTEX_ARRAY, C.GL_COLOR_ARRAY, C.GL_NORMAL_ARRAY, C.GL_TEXTURE_COORD_ARRAY,
                 C.GL_INDEX_ARRAY, C.GL_EDGE_FLAG_ARRAY, C.GL_FOG_COORD_ARRAY,
                 C.GL_SECONDARY_COLOR_ARRAY}

# Implementation-dependent values as llvmpipe (Mesa 22.3) answers them: pname -> (values, type of
# state/queries.py). Where softrender lacks the feature outright it says so: no compressed
# texture formats, no multisampling, auxiliary or colour-index buffers. The bits of alpha, depth,
# stencil and accumulation come from the context's configuration (VISUAL_BITS).
IMPLEMENTATION = {
    C.GL_POINT_SIZE_RANGE: ((1.0, 255.0), "float"), C.GL_POINT_SIZE_GRANULARITY: ((0.1,), "float"),
    C.GL_LINE_WIDTH_RANGE: ((1.0, 255.0), "float"), C.GL_LINE_WIDTH_GRANULARITY: ((0.1,), "float"),
    C.GL_ALIASED_POINT_SIZE_RANGE: ((1.0, 255.0), "float"),
    C.GL_ALIASED_LINE_WIDTH_RANGE: ((1.0, 255.0), "float"),
    C.GL_MAX_TEXTURE_LOD_BIAS: ((16.0,), "float"),
    **{pname: ((value,), "int") for pname, value in {
        C.GL_MAX_LIST_NESTING: 64, C.GL_MAX_EVAL_ORDER: 30, C.GL_MAX_LIGHTS: N_LIGHTS,
        C.GL_MAX_CLIP_PLANES: 8, C.GL_MAX_TEXTURE_SIZE: 16384, C.GL_MAX_3D_TEXTURE_SIZE: 2048,
        C.GL_MAX_CUBE_MAP_TEXTURE_SIZE: 16384, C.GL_MAX_TEXTURE_UNITS: 8,
        C.GL_MAX_PIXEL_MAP_TABLE: 256, C.GL_MAX_ATTRIB_STACK_DEPTH: 16,
        C.GL_MAX_CLIENT_ATTRIB_STACK_DEPTH: 16, C.GL_MAX_NAME_STACK_DEPTH: 64,
        C.GL_MAX_ELEMENTS_VERTICES: 3000, C.GL_MAX_ELEMENTS_INDICES: 3000,
        C.GL_SUBPIXEL_BITS: 8, C.GL_RED_BITS: 8, C.GL_GREEN_BITS: 8, C.GL_BLUE_BITS: 8,
        C.GL_INDEX_BITS: 0, C.GL_AUX_BUFFERS: 0, C.GL_INDEX_MODE: 0, C.GL_RGBA_MODE: 1,
        C.GL_DOUBLEBUFFER: 0, C.GL_STEREO: 0, C.GL_SAMPLE_BUFFERS: 0, C.GL_SAMPLES: 0,
        C.GL_NUM_COMPRESSED_TEXTURE_FORMATS: 0}.items()},
    C.GL_MAX_VIEWPORT_DIMS: ((16384, 16384), "int"),
    C.GL_COMPRESSED_TEXTURE_FORMATS: ((), "int"),
}
# The framebuffer's configuration (softrender.Context's alpha_bits, depth_bits, ... options):
# pname -> the field of State.visual that answers it.
VISUAL_BITS = {
    C.GL_ALPHA_BITS: "alpha_bits", C.GL_DEPTH_BITS: "depth_bits", C.GL_STENCIL_BITS: "stencil_bits",
    C.GL_ACCUM_RED_BITS: "accum_bits", C.GL_ACCUM_GREEN_BITS: "accum_bits",
    C.GL_ACCUM_BLUE_BITS: "accum_bits", C.GL_ACCUM_ALPHA_BITS: "accum_bits",
}


GL_HALF_FLOAT = 0x140B      # OpenGL 3.0 (ARB_half_float_vertex), which Mesa's gl*Pointer take
# NV_fog_distance, which llvmpipe lists: glFog(GL_FOG_DISTANCE_MODE_NV, ...)
GL_FOG_DISTANCE_MODE_NV, GL_EYE_RADIAL_NV, GL_EYE_PLANE_ABSOLUTE_NV = 0x855A, 0x855B, 0x855C
# OpenGL 2.0 and ARB_blend_func_extended enumerants that PyOpenGL's GL namespace has
GL_FRAGMENT_SHADER_DERIVATIVE_HINT, GL_BLEND_EQUATION_ALPHA = 0x8B8B, 0x883D
GL_SRC1_COLOR, GL_ONE_MINUS_SRC1_COLOR, GL_ONE_MINUS_SRC1_ALPHA = 0x88F9, 0x88FA, 0x88FB

# Client array element types -> numpy dtypes, and the divisor that normalises colours (None: the
# float types, read as the values they hold).
ARRAY_TYPES = {C.GL_BYTE: (np.int8, 127.0), C.GL_UNSIGNED_BYTE: (np.uint8, 255.0),
               C.GL_SHORT: (np.int16, 32767.0), C.GL_UNSIGNED_SHORT: (np.uint16, 65535.0),
               C.GL_INT: (np.int32, 2147483647.0), C.GL_UNSIGNED_INT: (np.uint32, 4294967295.0),
               C.GL_FLOAT: (np.float32, None), C.GL_DOUBLE: (np.float64, None),
               GL_HALF_FLOAT: (np.float16, None)}


class ArrayPointer:
    """A client array set with gl*Pointer: components per element, type, stride and the data.

    GL reads the array when it draws, not when the pointer is set, so `elements()` converts at
    draw time. Integer colours are normalised to [0, 1] (signed ones to [-1, 1]) as GL converts them.
    """

    def __init__(self, size=4, type_=C.GL_FLOAT, stride=0, data=None, normalize=False):
        self.size, self.type, self.stride, self.data = size, type_, stride, data
        self.normalize = normalize

    def __deepcopy__(self, memo):
        """A copy that points at the same data, as GL saves a pointer (glPushClientAttrib)."""
        return ArrayPointer(self.size, self.type, self.stride, self.data, self.normalize)

    def elements(self) -> np.ndarray | None:
        if self.data is None:
            return None
        dtype, scale = ARRAY_TYPES[self.type]
        raw = self.data
        if isinstance(raw, np.ndarray) and raw.dtype == dtype and self.stride in (0, raw.itemsize * self.size):
            flat = raw.reshape(-1)
        else:
            buffer = raw.tobytes() if isinstance(raw, np.ndarray) else bytes(raw) if isinstance(
                raw, (bytes, bytearray, memoryview)) else np.asarray(raw, dtype=dtype).tobytes()
            item = np.dtype(dtype).itemsize
            stride = self.stride or item * self.size
            whole = len(buffer) >= item * self.size
            if stride > 0:
                count = (len(buffer) - item * self.size) // stride + 1 if whole else 0
            else:
                # Mesa keeps a negative stride (with GL_INVALID_VALUE) and reads element i at
                # i * stride bytes: only element 0 lies inside the array
                count, stride = int(whole), 0
            flat = np.lib.stride_tricks.as_strided(
                np.frombuffer(buffer, dtype=np.uint8), (count, self.size * item), (stride, 1)
            ).copy().view(dtype).reshape(-1)
        count = flat.size // self.size
        # float32 data is returned as a view of the caller's array: the pipeline only reads it
        values = flat[:count * self.size].reshape(count, self.size).astype(np.float32, copy=False)
        if self.normalize and scale is not None:
            values = values / np.float32(scale)
        return values


class State:
    def __init__(self, width: int, height: int):
        self.viewport = (0, 0, width, height)
        self.depth_range = (0.0, 1.0)
        self.clear_color = (0.0, 0.0, 0.0, 0.0)
        self.clear_depth = 1.0
        self.enabled = set(INITIALLY_ENABLED)
        self.depth_test = 0
        self.depth_func = C.GL_LESS
        self.depth_mask = 1
        self.shade_model = C.GL_SMOOTH
        self.point_size = 1.0
        self.line_width = 1.0
        self.matrix_mode = C.GL_MODELVIEW
        # the texture matrix stacks are the units' (state.textures; matrix_stack(GL_TEXTURE))
        self.stacks = {mode: MatrixStack(depth) for mode, depth in STACK_DEPTHS.items()
                       if mode != C.GL_TEXTURE}
        self.color = (1.0, 1.0, 1.0, 1.0)      # the current colour
        self.normal = (0.0, 0.0, 1.0)          # the current normal
        self.lighting = 0                      # GL_LIGHTING, mirrored for the per-vertex paths
        self.client_enabled = set()
        self.pointers = {C.GL_VERTEX_ARRAY: ArrayPointer(4), C.GL_COLOR_ARRAY: ArrayPointer(4, normalize=True),
                         C.GL_NORMAL_ARRAY: ArrayPointer(3, normalize=True),
                         C.GL_INDEX_ARRAY: ArrayPointer(1),
                         C.GL_EDGE_FLAG_ARRAY: ArrayPointer(1, C.GL_UNSIGNED_BYTE),
                         C.GL_FOG_COORD_ARRAY: ArrayPointer(1),
                         C.GL_SECONDARY_COLOR_ARRAY: ArrayPointer(3, normalize=True),
                         # one texture coordinate array per unit (glClientActiveTexture picks it)
                         **{(C.GL_TEXTURE_COORD_ARRAY, unit): ArrayPointer(4)
                            for unit in range(MAX_TEXTURE_UNITS)}}
        # lights, materials, light model, colour material (state/lighting.py)
        self.light = LightingState()
        # the engine's speed/accuracy settings (state/accuracy.py; the context's options)
        self.accuracy = EXACT
        # glPushAttrib / glPushClientAttrib: saved groups (state/attrib.py), the last on top
        self.attrib_stack, self.client_attrib_stack = [], []
        self._init_undrawn_state(width, height)
        self._derived = {}
        # what the framebuffer has (the context sets it from its options)
        self.visual = dict(alpha_bits=8, depth_bits=24, stencil_bits=8, accum_bits=0)

    # -- derived state ------------------------------------------------------------------------------
    # Values computed from the state (the fragment stage's variant key and constants, ...) are
    # built when first needed and kept until a setter that affects them calls touch(): the
    # analogue of llvmpipe's dirty bits, coarse but cheap (vertex attributes and matrices do not
    # touch, so a draw loop that only moves objects never rebuilds them).
    def touch(self):
        self._derived.clear()

    def derived(self, name: str, build):
        value = self._derived.get(name)
        if value is None:
            value = self._derived[name] = build(self)
        return value

    def _init_undrawn_state(self, width: int, height: int):
        """State of features that do not draw yet, with OpenGL's initial values."""
        # (the current texture coordinates are the units', state/texture.py)
        self.current = SimpleNamespace(index=(1.0,),
                                       secondary_color=(0.0, 0.0, 0.0, 1.0), fog_coord=(0.0,),
                                       edge_flag=(1,))
        self.raster = SimpleNamespace(position=(0.0, 0.0, 0.0, 1.0), distance=(0.0,),
                                      color=(1.0, 1.0, 1.0, 1.0), index=(1.0,),
                                      valid=(1,),
                                      texcoords=((0.0, 0.0, 0.0, 1.0),) * MAX_TEXTURE_UNITS,
                                      secondary_color=(0.0, 0.0, 0.0, 1.0))
        self.point = SimpleNamespace(size_min=(0.0,), size_max=(255.0,), fade_threshold=(1.0,),
                                     distance_attenuation=(1.0, 0.0, 0.0))
        self.line = SimpleNamespace(stipple_pattern=(0xFFFF,), stipple_repeat=(1,))
        # stipple[y, x]: 1 where the polygon stipple lets window pixel (x mod 32, y mod 32) through
        self.polygon = SimpleNamespace(mode=(C.GL_FILL, C.GL_FILL), cull_face_mode=(C.GL_BACK,),
                                       front_face=(C.GL_CCW,), offset_factor=(0.0,), offset_units=(0.0,),
                                       stipple=np.ones((32, 32), dtype=np.uint8))
        # User clip planes in eye space (glClipPlane transforms them by the modelview at the call)
        self.clip_planes = [(0.0, 0.0, 0.0, 0.0)] * 8
        # fog.color is clamped to [0, 1] as Mesa keeps it for fixed-point colour buffers
        self.fog = SimpleNamespace(mode=(C.GL_EXP,), density=(1.0,), start=(0.0,), end=(1.0,),
                                   index=(0.0,), color=(0.0, 0.0, 0.0, 0.0),
                                   coord_source=(C.GL_FRAGMENT_DEPTH,),
                                   distance_mode=(GL_EYE_PLANE_ABSOLUTE_NV,))
        self.fragment = SimpleNamespace(
            scissor_box=(0, 0, width, height), alpha_func=(C.GL_ALWAYS,), alpha_ref=(0.0,),
            stencil_func=(C.GL_ALWAYS,), stencil_ref=(0,), stencil_value_mask=(0xFF,),
            stencil_fail=(C.GL_KEEP,), stencil_depth_fail=(C.GL_KEEP,), stencil_depth_pass=(C.GL_KEEP,),
            blend_src_rgb=(C.GL_ONE,), blend_dst_rgb=(C.GL_ZERO,), blend_src_alpha=(C.GL_ONE,),
            blend_dst_alpha=(C.GL_ZERO,), blend_equation=(C.GL_FUNC_ADD,),
            blend_equation_alpha=(C.GL_FUNC_ADD,), blend_color=(0.0, 0.0, 0.0, 0.0),
            logic_op=(C.GL_COPY,))
        self.buffers = SimpleNamespace(draw=(C.GL_FRONT,), read=(C.GL_FRONT,), index_writemask=(-1,),
                                       color_writemask=(1, 1, 1, 1), stencil_writemask=(0xFF,),
                                       index_clear=(0,), stencil_clear=(0,),
                                       accum_clear=(0.0, 0.0, 0.0, 0.0))
        self.multisample = SimpleNamespace(coverage_value=(1.0,))
        # texture objects and units (state/texture.py)
        self.textures = TextureState()
        self.hints = SimpleNamespace(perspective_correction=C.GL_DONT_CARE, point_smooth=C.GL_DONT_CARE,
                                     line_smooth=C.GL_DONT_CARE, polygon_smooth=C.GL_DONT_CARE,
                                     fog=C.GL_DONT_CARE, generate_mipmap=C.GL_DONT_CARE,
                                     texture_compression=C.GL_DONT_CARE,
                                     fragment_shader_derivative=C.GL_DONT_CARE)
        self.pack = SimpleNamespace(swap_bytes=0, lsb_first=0, row_length=0, skip_rows=0, skip_pixels=0,
                                    alignment=4, skip_images=0, image_height=0)
        self.unpack = SimpleNamespace(**vars(self.pack))
        self.pixel_transfer = SimpleNamespace(
            map_color=0, map_stencil=0, index_shift=0, index_offset=0, red_scale=1.0, red_bias=0.0,
            green_scale=1.0, green_bias=0.0, blue_scale=1.0, blue_bias=0.0, alpha_scale=1.0,
            alpha_bias=0.0, depth_scale=1.0, depth_bias=0.0, zoom_x=1.0, zoom_y=1.0,
            map_sizes={pname: 1 for pname in range(C.GL_PIXEL_MAP_I_TO_I_SIZE, C.GL_PIXEL_MAP_A_TO_A_SIZE + 1)},
            # glPixelMap's tables (float32, as Mesa keeps them), each of map_sizes entries
            maps={pname: np.zeros(1, dtype=np.float32)
                  for pname in range(C.GL_PIXEL_MAP_I_TO_I, C.GL_PIXEL_MAP_A_TO_A + 1)})
        self.evaluators = SimpleNamespace(grid1_domain=(0.0, 1.0), grid1_segments=(1,),
                                          grid2_domain=(0.0, 1.0, 0.0, 1.0), grid2_segments=(1, 1))
        self.eval_maps = evaluators.initial_maps()     # target -> Map1/Map2 (in no attribute group)
        self.lists = SimpleNamespace(mode=(0,), base=(0,), index=(0,))
        # render mode, name stack, selection and feedback buffers (state/select.py)
        self.select = SelectState()

    @property
    def stack(self) -> MatrixStack:
        return self.matrix_stack(self.matrix_mode)

    def matrix_stack(self, mode: int) -> MatrixStack:
        """The stack of matrix mode `mode`: GL_TEXTURE's is the active texture unit's."""
        return self.textures.unit.matrix_stack if mode == C.GL_TEXTURE else self.stacks[mode]

    def _enable_set(self, cap: int):
        """The set that holds capability `cap`: texture targets and texgen enables are the
        active unit's (None past the fixed-function units, where glEnable changes nothing)."""
        if cap in CLIENT_ARRAYS:
            return self.client_enabled
        if cap in TEXTURE_TARGETS or cap in TEXGEN_ENABLES:
            if not self.textures.fixed_function:
                return None
            unit = self.textures.unit
            return unit.enabled if cap in TEXTURE_TARGETS else unit.texgen_enabled
        return self.enabled

    def array_key(self, array: int):
        """The key of `array` in `pointers` and `client_enabled`: the texture coordinate array
        is one per unit, (GL_TEXTURE_COORD_ARRAY, unit), the client-active unit's."""
        if array == C.GL_TEXTURE_COORD_ARRAY:
            return (array, self.textures.client_active)
        return array

    def is_enabled(self, cap: int) -> bool:
        """glIsEnabled: a capability, or a client array (Mesa's compatibility profile takes both)."""
        if cap in CLIENT_ARRAYS:
            return self.array_key(cap) in self.client_enabled
        found = self._enable_set(cap)
        return found is not None and cap in found

    def set_enabled(self, cap: int, on: bool):
        if cap in CLIENT_ARRAYS:     # glEnable(GL_VERTEX_ARRAY) is glEnableClientState in Mesa
            key = self.array_key(cap)
            (self.client_enabled.add if on else self.client_enabled.discard)(key)
            return
        if cap in TEXTURE_TARGETS or cap in TEXGEN_ENABLES:
            found = self._enable_set(cap)
            if found is not None:
                (found.add if on else found.discard)(cap)
                self.touch()
            return
        if on:
            self.enabled.add(cap)
        else:
            self.enabled.discard(cap)
        self.touch()
        if cap == C.GL_DEPTH_TEST:
            self.depth_test = int(on)
        elif cap == C.GL_LIGHTING:
            self.lighting = int(on)
        elif cap == C.GL_COLOR_MATERIAL:
            self.light.set_color_material_enabled(on, self.color)


def color_writemask(state) -> tuple:
    """The colour write mask the draw buffer leaves: none at all for glDrawBuffer(GL_NONE)."""
    return (0, 0, 0, 0) if state.buffers.draw[0] == C.GL_NONE else state.buffers.color_writemask


def reads_no_colour(state) -> bool:
    """glReadBuffer(GL_NONE): colour reads (glReadPixels, glCopyPixels, glCopyTex*) are errors."""
    return state.buffers.read[0] == C.GL_NONE
