"""The GL state a context carries, with OpenGL's initial values."""
import numpy as np

from .. import constants as C
from .transform import STACK_DEPTHS, MatrixStack
from .lighting import LightingState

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
    *range(C.GL_LIGHT0, C.GL_LIGHT0 + 8), *range(C.GL_CLIP_PLANE0, C.GL_CLIP_PLANE0 + 6),
}
# glEnable(GL_DITHER) and GL_MULTISAMPLE start enabled in OpenGL.
INITIALLY_ENABLED = {C.GL_DITHER, C.GL_MULTISAMPLE}

CLIENT_ARRAYS = {C.GL_VERTEX_ARRAY, C.GL_COLOR_ARRAY, C.GL_NORMAL_ARRAY, C.GL_TEXTURE_COORD_ARRAY,
                 C.GL_INDEX_ARRAY, C.GL_EDGE_FLAG_ARRAY, C.GL_FOG_COORD_ARRAY,
                 C.GL_SECONDARY_COLOR_ARRAY}


# Client array element types -> numpy dtypes, and the divisor that normalises colours.
ARRAY_TYPES = {C.GL_BYTE: (np.int8, 127.0), C.GL_UNSIGNED_BYTE: (np.uint8, 255.0),
               C.GL_SHORT: (np.int16, 32767.0), C.GL_UNSIGNED_SHORT: (np.uint16, 65535.0),
               C.GL_INT: (np.int32, 2147483647.0), C.GL_UNSIGNED_INT: (np.uint32, 4294967295.0),
               C.GL_FLOAT: (np.float32, None), C.GL_DOUBLE: (np.float64, None)}


class ArrayPointer:
    """A client array set with gl*Pointer: components per element, type, stride and the data.

    GL reads the array when it draws, not when the pointer is set, so `elements()` converts at
    draw time. Integer colours are normalised to [0, 1] (signed ones to [-1, 1]) as GL converts them.
    """

    def __init__(self, size=4, type_=C.GL_FLOAT, stride=0, data=None, normalize=False):
        self.size, self.type, self.stride, self.data = size, type_, stride, data
        self.normalize = normalize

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
            count = (len(buffer) - item * self.size) // stride + 1 if len(buffer) >= item * self.size else 0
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
        self.stacks = {mode: MatrixStack(depth) for mode, depth in STACK_DEPTHS.items()}
        self.color = (1.0, 1.0, 1.0, 1.0)      # the current colour
        self.normal = (0.0, 0.0, 1.0)          # the current normal
        self.lighting = 0                      # GL_LIGHTING, mirrored for the per-vertex paths
        self.client_enabled = set()
        self.pointers = {C.GL_VERTEX_ARRAY: ArrayPointer(4), C.GL_COLOR_ARRAY: ArrayPointer(4, normalize=True),
                         C.GL_NORMAL_ARRAY: ArrayPointer(3, normalize=True)}
        # lights, materials, light model, colour material (state/lighting.py)
        self.light = LightingState()

    @property
    def stack(self) -> MatrixStack:
        return self.stacks[self.matrix_mode]

    def set_enabled(self, cap: int, on: bool):
        if on:
            self.enabled.add(cap)
        else:
            self.enabled.discard(cap)
        if cap == C.GL_DEPTH_TEST:
            self.depth_test = int(on)
        elif cap == C.GL_LIGHTING:
            self.lighting = int(on)
        elif cap == C.GL_COLOR_MATERIAL:
            self.light.set_color_material_enabled(on, self.color)
