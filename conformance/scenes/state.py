"""Mesa's own answers: the state table in every glGet form, capabilities, the order of a draw's
checks, NaN given to state setters, glOrtho/glFrustum arguments that meet in float32, and
glReadPixels in every format and type of OpenGL 1.x.

The outputs (every query's value, every exception's type) must equal llvmpipe's exactly. The
reference context has an RGBA8 colour buffer, 24-bit depth and an 8-bit stencil buffer
(reference/mesa.py); a softrender Context answers GL_STENCIL_BITS 8 to match, and since nothing
writes stencil yet its stencil reads back as cleared (0).
"""
from __future__ import annotations

import numpy as np

from . import scene
from .common import setup_window

FEATURE = "state"
SIZE = 16
NAN = float("nan")
INF = float("inf")

# Every glGet pname of OpenGL 1.0-1.5 that Mesa 22.3's compatibility profile answers, without
# GL_CURRENT_SECONDARY_COLOR (PyOpenGL 3.1.10 sizes its result 1 while GL writes 4 values, which
# corrupts the reference process's memory) and the compressed texture formats (softrender has none;
# llvmpipe lists 12).
PNAMES = [
    "CURRENT_COLOR", "CURRENT_INDEX", "CURRENT_NORMAL", "CURRENT_TEXTURE_COORDS",
    "CURRENT_RASTER_COLOR", "CURRENT_RASTER_INDEX", "CURRENT_RASTER_TEXTURE_COORDS",
    "CURRENT_RASTER_POSITION", "CURRENT_RASTER_POSITION_VALID", "CURRENT_RASTER_DISTANCE",
    "POINT_SMOOTH", "POINT_SIZE", "POINT_SIZE_RANGE", "POINT_SIZE_GRANULARITY", "LINE_SMOOTH",
    "LINE_WIDTH", "LINE_WIDTH_RANGE", "LINE_WIDTH_GRANULARITY", "LINE_STIPPLE",
    "LINE_STIPPLE_PATTERN", "LINE_STIPPLE_REPEAT", "LIST_MODE", "MAX_LIST_NESTING", "LIST_BASE",
    "LIST_INDEX", "POLYGON_MODE", "POLYGON_SMOOTH", "POLYGON_STIPPLE", "EDGE_FLAG", "CULL_FACE",
    "CULL_FACE_MODE", "FRONT_FACE", "LIGHTING", "LIGHT_MODEL_LOCAL_VIEWER", "LIGHT_MODEL_TWO_SIDE",
    "LIGHT_MODEL_AMBIENT", "SHADE_MODEL", "COLOR_MATERIAL_FACE", "COLOR_MATERIAL_PARAMETER",
    "COLOR_MATERIAL", "FOG", "FOG_INDEX", "FOG_DENSITY", "FOG_START", "FOG_END", "FOG_MODE",
    "FOG_COLOR", "DEPTH_RANGE", "DEPTH_TEST", "DEPTH_WRITEMASK", "DEPTH_CLEAR_VALUE", "DEPTH_FUNC",
    "ACCUM_CLEAR_VALUE", "STENCIL_TEST", "STENCIL_CLEAR_VALUE", "STENCIL_FUNC",
    "STENCIL_VALUE_MASK", "STENCIL_FAIL", "STENCIL_PASS_DEPTH_FAIL", "STENCIL_PASS_DEPTH_PASS",
    "STENCIL_REF", "STENCIL_WRITEMASK", "MATRIX_MODE", "NORMALIZE", "VIEWPORT",
    "MODELVIEW_STACK_DEPTH", "PROJECTION_STACK_DEPTH", "TEXTURE_STACK_DEPTH", "MODELVIEW_MATRIX",
    "PROJECTION_MATRIX", "TEXTURE_MATRIX", "ATTRIB_STACK_DEPTH", "CLIENT_ATTRIB_STACK_DEPTH",
    "ALPHA_TEST", "ALPHA_TEST_FUNC", "ALPHA_TEST_REF", "DITHER", "BLEND_DST", "BLEND_SRC", "BLEND",
    "LOGIC_OP_MODE", "LOGIC_OP", "COLOR_LOGIC_OP", "AUX_BUFFERS", "DRAW_BUFFER", "READ_BUFFER",
    "SCISSOR_BOX", "SCISSOR_TEST", "INDEX_CLEAR_VALUE", "INDEX_WRITEMASK", "COLOR_CLEAR_VALUE",
    "COLOR_WRITEMASK", "INDEX_MODE", "RGBA_MODE", "DOUBLEBUFFER", "STEREO", "RENDER_MODE",
    "PERSPECTIVE_CORRECTION_HINT", "POINT_SMOOTH_HINT", "LINE_SMOOTH_HINT", "POLYGON_SMOOTH_HINT",
    "FOG_HINT", "TEXTURE_GEN_S", "TEXTURE_GEN_T", "TEXTURE_GEN_R", "TEXTURE_GEN_Q",
    "PIXEL_MAP_I_TO_I_SIZE", "PIXEL_MAP_S_TO_S_SIZE", "PIXEL_MAP_I_TO_R_SIZE",
    "PIXEL_MAP_I_TO_G_SIZE", "PIXEL_MAP_I_TO_B_SIZE", "PIXEL_MAP_I_TO_A_SIZE",
    "PIXEL_MAP_R_TO_R_SIZE", "PIXEL_MAP_G_TO_G_SIZE", "PIXEL_MAP_B_TO_B_SIZE",
    "PIXEL_MAP_A_TO_A_SIZE", "UNPACK_SWAP_BYTES", "UNPACK_LSB_FIRST", "UNPACK_ROW_LENGTH",
    "UNPACK_SKIP_ROWS", "UNPACK_SKIP_PIXELS", "UNPACK_ALIGNMENT", "PACK_SWAP_BYTES",
    "PACK_LSB_FIRST", "PACK_ROW_LENGTH", "PACK_SKIP_ROWS", "PACK_SKIP_PIXELS", "PACK_ALIGNMENT",
    "MAP_COLOR", "MAP_STENCIL", "INDEX_SHIFT", "INDEX_OFFSET", "RED_SCALE", "RED_BIAS", "ZOOM_X",
    "ZOOM_Y", "GREEN_SCALE", "GREEN_BIAS", "BLUE_SCALE", "BLUE_BIAS", "ALPHA_SCALE", "ALPHA_BIAS",
    "DEPTH_SCALE", "DEPTH_BIAS", "MAX_EVAL_ORDER", "MAX_LIGHTS", "MAX_CLIP_PLANES",
    "MAX_TEXTURE_SIZE", "MAX_PIXEL_MAP_TABLE", "MAX_ATTRIB_STACK_DEPTH",
    "MAX_MODELVIEW_STACK_DEPTH", "MAX_NAME_STACK_DEPTH", "MAX_PROJECTION_STACK_DEPTH",
    "MAX_TEXTURE_STACK_DEPTH", "MAX_VIEWPORT_DIMS", "MAX_CLIENT_ATTRIB_STACK_DEPTH",
    "SUBPIXEL_BITS", "INDEX_BITS", "RED_BITS", "GREEN_BITS", "BLUE_BITS", "ALPHA_BITS",
    "DEPTH_BITS", "STENCIL_BITS", "ACCUM_RED_BITS", "ACCUM_GREEN_BITS", "ACCUM_BLUE_BITS",
    "ACCUM_ALPHA_BITS", "NAME_STACK_DEPTH", "AUTO_NORMAL", "MAP1_COLOR_4", "MAP1_INDEX",
    "MAP1_NORMAL", "MAP1_TEXTURE_COORD_1", "MAP1_TEXTURE_COORD_2", "MAP1_TEXTURE_COORD_3",
    "MAP1_TEXTURE_COORD_4", "MAP1_VERTEX_3", "MAP1_VERTEX_4", "MAP2_COLOR_4", "MAP2_INDEX",
    "MAP2_NORMAL", "MAP2_TEXTURE_COORD_1", "MAP2_TEXTURE_COORD_2", "MAP2_TEXTURE_COORD_3",
    "MAP2_TEXTURE_COORD_4", "MAP2_VERTEX_3", "MAP2_VERTEX_4", "MAP1_GRID_DOMAIN",
    "MAP1_GRID_SEGMENTS", "MAP2_GRID_DOMAIN", "MAP2_GRID_SEGMENTS", "TEXTURE_1D", "TEXTURE_2D",
    "FEEDBACK_BUFFER_SIZE", "FEEDBACK_BUFFER_TYPE", "SELECTION_BUFFER_SIZE",
    "POLYGON_OFFSET_UNITS", "POLYGON_OFFSET_POINT", "POLYGON_OFFSET_LINE", "CLIP_PLANE0",
    "CLIP_PLANE1", "CLIP_PLANE2", "CLIP_PLANE3", "CLIP_PLANE4", "CLIP_PLANE5", "LIGHT0", "LIGHT1",
    "LIGHT2", "LIGHT3", "LIGHT4", "LIGHT5", "LIGHT6", "LIGHT7", "BLEND_COLOR", "BLEND_EQUATION",
    "POLYGON_OFFSET_FILL", "POLYGON_OFFSET_FACTOR", "RESCALE_NORMAL", "TEXTURE_BINDING_1D",
    "TEXTURE_BINDING_2D", "TEXTURE_BINDING_3D", "PACK_SKIP_IMAGES", "PACK_IMAGE_HEIGHT",
    "UNPACK_SKIP_IMAGES", "UNPACK_IMAGE_HEIGHT", "TEXTURE_3D", "MAX_3D_TEXTURE_SIZE",
    "VERTEX_ARRAY", "NORMAL_ARRAY", "COLOR_ARRAY", "INDEX_ARRAY", "TEXTURE_COORD_ARRAY",
    "EDGE_FLAG_ARRAY", "VERTEX_ARRAY_SIZE", "VERTEX_ARRAY_TYPE", "VERTEX_ARRAY_STRIDE",
    "NORMAL_ARRAY_TYPE", "NORMAL_ARRAY_STRIDE", "COLOR_ARRAY_SIZE", "COLOR_ARRAY_TYPE",
    "COLOR_ARRAY_STRIDE", "INDEX_ARRAY_TYPE", "INDEX_ARRAY_STRIDE", "TEXTURE_COORD_ARRAY_SIZE",
    "TEXTURE_COORD_ARRAY_TYPE", "TEXTURE_COORD_ARRAY_STRIDE", "EDGE_FLAG_ARRAY_STRIDE",
    "MULTISAMPLE", "SAMPLE_ALPHA_TO_COVERAGE", "SAMPLE_ALPHA_TO_ONE", "SAMPLE_COVERAGE",
    "SAMPLE_BUFFERS", "SAMPLES", "SAMPLE_COVERAGE_VALUE", "SAMPLE_COVERAGE_INVERT",
    "BLEND_DST_RGB", "BLEND_SRC_RGB", "BLEND_DST_ALPHA", "BLEND_SRC_ALPHA",
    "MAX_ELEMENTS_VERTICES", "MAX_ELEMENTS_INDICES", "POINT_SIZE_MIN", "POINT_SIZE_MAX",
    "POINT_FADE_THRESHOLD_SIZE", "POINT_DISTANCE_ATTENUATION", "GENERATE_MIPMAP_HINT",
    "LIGHT_MODEL_COLOR_CONTROL", "FOG_COORDINATE_SOURCE", "CURRENT_FOG_COORDINATE",
    "FOG_COORDINATE_ARRAY_TYPE", "FOG_COORDINATE_ARRAY_STRIDE", "FOG_COORDINATE_ARRAY",
    "COLOR_SUM", "SECONDARY_COLOR_ARRAY_SIZE", "SECONDARY_COLOR_ARRAY_TYPE",
    "SECONDARY_COLOR_ARRAY_STRIDE", "SECONDARY_COLOR_ARRAY", "ALIASED_POINT_SIZE_RANGE",
    "ALIASED_LINE_WIDTH_RANGE", "ACTIVE_TEXTURE", "CLIENT_ACTIVE_TEXTURE", "MAX_TEXTURE_UNITS",
    "TRANSPOSE_MODELVIEW_MATRIX", "TRANSPOSE_PROJECTION_MATRIX", "TRANSPOSE_TEXTURE_MATRIX",
    "TEXTURE_COMPRESSION_HINT", "MAX_TEXTURE_LOD_BIAS", "TEXTURE_CUBE_MAP",
    "TEXTURE_BINDING_CUBE_MAP", "MAX_CUBE_MAP_TEXTURE_SIZE", "ARRAY_BUFFER_BINDING",
    "ELEMENT_ARRAY_BUFFER_BINDING", "VERTEX_ARRAY_BUFFER_BINDING", "NORMAL_ARRAY_BUFFER_BINDING",
    "COLOR_ARRAY_BUFFER_BINDING", "INDEX_ARRAY_BUFFER_BINDING",
    "TEXTURE_COORD_ARRAY_BUFFER_BINDING", "EDGE_FLAG_ARRAY_BUFFER_BINDING",
    "SECONDARY_COLOR_ARRAY_BUFFER_BINDING", "FOG_COORDINATE_ARRAY_BUFFER_BINDING",
]
# Names that are no glGet pname: PyOpenGL raises KeyError for those it does not know, GL answers
# GL_INVALID_ENUM for those PyOpenGL sizes (light and texture parameters, attribute bits...).
NOT_PNAMES = ["FRONT", "LESS", "RGBA", "FLOAT", "MODELVIEW", "AMBIENT", "POSITION", "SHININESS",
              "TEXTURE_ENV_MODE", "CURRENT_BIT", "LINE_LOOP", "VERTEX_ARRAY_POINTER", "VENDOR"]
FORMS = ("glGetBooleanv", "glGetIntegerv", "glGetFloatv", "glGetDoublev")


def _setup(gl):
    setup_window(gl, SIZE, SIZE, (0.0, 0.0, 0.2, 1.0))
    gl.glGetError()


def _query_all(gl):
    """Every pname in every glGet form, then the names that are no pname, each with glGetError."""
    for name in PNAMES:
        pname = getattr(gl, "GL_" + name)
        for form in FORMS:
            getattr(gl, form)(pname)
    gl.glGetError()
    for name in NOT_PNAMES:
        for form in FORMS:
            getattr(gl, form)(getattr(gl, "GL_" + name))
            gl.glGetError()


def _triangle(gl, colour=(1.0, 0.8, 0.0)):
    gl.glColor3f(*colour)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex2f(2.0, 2.0)
    gl.glVertex2f(14.0, 3.0)
    gl.glVertex2f(7.0, 13.0)
    gl.glEnd()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def state_table_defaults(gl, glu, glut):
    """Every OpenGL 1.x glGet pname in all four forms on a fresh context (OpenGL's defaults and
    llvmpipe's limits), and names that are no pname (KeyError or GL_INVALID_ENUM)."""
    gl.glGetError()
    _query_all(gl)
    _setup(gl)
    _triangle(gl)


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def state_table_after_changes(gl, glu, glut):
    """Every pname in every form after setting all the state softrender can set to unusual values:
    conversions of out-of-range colours and normals, NaN, big floats, matrices beyond [-1, 1]."""
    _setup(gl)
    gl.glViewport(-3, 2, 20000, 9)                      # the width clamps to 16384
    gl.glClearColor(NAN, 2.0, -1.0, 0.3)
    gl.glClearDepth(0.3)
    gl.glDepthRange(0.3, NAN)
    gl.glDepthFunc(gl.GL_GEQUAL)
    gl.glDepthMask(gl.GL_FALSE)
    gl.glShadeModel(gl.GL_FLAT)
    gl.glPointSize(3e9)                                 # Integerv: lroundf cut to 32 bits
    gl.glLineWidth(2.5)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glPushMatrix()
    gl.glLoadMatrixf(np.array([2.0, -2.0, 0.5, 0.49999997, 1e10, -1.0, -0.5, 1e-9,
                               2.5, -2.5, 1.5, 0.25, -0.25, 3e9, 0.75, 0.0], dtype=np.float32))
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glPushMatrix()
    gl.glColor4f(-0.5, 2.0, 0.49999997, 1e-10)
    gl.glNormal3f(2.0, -1.0, 0.5)
    for cap in ("LIGHTING", "LIGHT3", "COLOR_MATERIAL", "NORMALIZE", "FOG", "CULL_FACE", "BLEND",
                "SCISSOR_TEST", "STENCIL_TEST", "ALPHA_TEST", "TEXTURE_2D", "CLIP_PLANE2",
                "POLYGON_OFFSET_FILL", "LINE_STIPPLE", "MAP2_VERTEX_3", "TEXTURE_GEN_S",
                "COLOR_LOGIC_OP", "SAMPLE_COVERAGE_INVERT", "VERTEX_ARRAY", "NORMAL_ARRAY"):
        gl.glEnable(getattr(gl, "GL_" + cap))
    gl.glDisable(gl.GL_DITHER)
    gl.glDisable(gl.GL_MULTISAMPLE)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(2, gl.GL_SHORT, 8, np.zeros(12, dtype=np.int16))
    gl.glColorPointer(3, gl.GL_UNSIGNED_BYTE, 0, np.zeros(9, dtype=np.uint8))
    gl.glNormalPointer(gl.GL_BYTE, 6, np.zeros(9, dtype=np.int8))
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, [2.0, -0.5, 0.25, 1.0])
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 1)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
    gl.glColorMaterial(gl.GL_BACK, gl.GL_SPECULAR)
    gl.glGetError()
    _query_all(gl)
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    gl.glDisable(gl.GL_VERTEX_ARRAY)
    gl.glDisable(gl.GL_NORMAL_ARRAY)
    gl.glGetError()


# Every capability glEnable/glIsEnabled take in Mesa's compatibility profile (OpenGL 1.x names),
# the client arrays among them.
CAPS = ["POINT_SMOOTH", "LINE_SMOOTH", "LINE_STIPPLE", "POLYGON_SMOOTH", "POLYGON_STIPPLE",
        "CULL_FACE", "LIGHTING", "COLOR_MATERIAL", "FOG", "DEPTH_TEST", "STENCIL_TEST", "NORMALIZE",
        "ALPHA_TEST", "DITHER", "BLEND", "INDEX_LOGIC_OP", "COLOR_LOGIC_OP", "SCISSOR_TEST",
        "TEXTURE_GEN_S", "TEXTURE_GEN_T", "TEXTURE_GEN_R", "TEXTURE_GEN_Q", "AUTO_NORMAL",
        "MAP1_COLOR_4", "MAP1_INDEX", "MAP1_NORMAL", "MAP1_TEXTURE_COORD_1", "MAP1_TEXTURE_COORD_2",
        "MAP1_TEXTURE_COORD_3", "MAP1_TEXTURE_COORD_4", "MAP1_VERTEX_3", "MAP1_VERTEX_4",
        "MAP2_COLOR_4", "MAP2_INDEX", "MAP2_NORMAL", "MAP2_TEXTURE_COORD_1", "MAP2_TEXTURE_COORD_2",
        "MAP2_TEXTURE_COORD_3", "MAP2_TEXTURE_COORD_4", "MAP2_VERTEX_3", "MAP2_VERTEX_4",
        "TEXTURE_1D", "TEXTURE_2D", "TEXTURE_3D", "TEXTURE_CUBE_MAP", "POLYGON_OFFSET_POINT",
        "POLYGON_OFFSET_LINE", "POLYGON_OFFSET_FILL", "RESCALE_NORMAL", "MULTISAMPLE",
        "SAMPLE_ALPHA_TO_COVERAGE", "SAMPLE_ALPHA_TO_ONE", "SAMPLE_COVERAGE", "SAMPLE_COVERAGE_INVERT",
        "COLOR_SUM", "VERTEX_ARRAY", "NORMAL_ARRAY", "COLOR_ARRAY", "INDEX_ARRAY",
        "TEXTURE_COORD_ARRAY", "EDGE_FLAG_ARRAY", "FOG_COORD_ARRAY", "SECONDARY_COLOR_ARRAY",
        *(f"LIGHT{i}" for i in range(8))]


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def state_capabilities(gl, glu, glut):
    """glIsEnabled of every capability at its default, after glEnable and after glDisable (also
    GL_CLIP_PLANE0..7 and the client arrays); bad capabilities are GL_INVALID_ENUM; inside
    glBegin/glEnd GL_INVALID_OPERATION. Defaults are restored at the end and a triangle drawn."""
    _setup(gl)
    caps = [getattr(gl, "GL_" + name) for name in CAPS] + [0x3000 + i for i in range(8)]
    for cap in caps:
        gl.glIsEnabled(cap)
    gl.glGetError()
    for cap in caps:
        gl.glEnable(cap)
        gl.glIsEnabled(cap)
        gl.glGetBooleanv(cap)
        gl.glDisable(cap)
        gl.glIsEnabled(cap)
    gl.glGetError()
    for bad in (0, 0x3008, gl.GL_TRIANGLES, gl.GL_FRONT, gl.GL_TEXTURE_ENV, gl.GL_CLIENT_VERTEX_ARRAY_BIT,
                gl.GL_COLOR_MATERIAL_FACE, 0xFFFF):
        gl.glEnable(bad)
        gl.glGetError()
        gl.glDisable(bad)
        gl.glGetError()
        gl.glIsEnabled(bad)
        gl.glGetError()
    gl.glBegin(gl.GL_POINTS)
    gl.glEnable(gl.GL_VERTEX_ARRAY)
    gl.glEnd()
    gl.glGetError()
    gl.glIsEnabled(gl.GL_VERTEX_ARRAY)
    gl.glEnable(gl.GL_DITHER)
    gl.glEnable(gl.GL_MULTISAMPLE)
    _triangle(gl)
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def state_client_caps_draw(gl, glu, glut):
    """glEnable(GL_VERTEX_ARRAY)/glEnable(GL_COLOR_ARRAY) enable the client arrays (Mesa's
    compatibility profile): glDrawArrays draws with them; glDisable(GL_COLOR_ARRAY) falls back to
    the current colour; glDisableClientState undoes glEnable."""
    _setup(gl)
    pos = np.array([[1, 1], [15, 1], [1, 15], [15, 15]], dtype=np.float32)
    colours = np.array([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1], [1, 1, 1, 1]], dtype=np.float32)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, pos)
    gl.glColorPointer(4, gl.GL_FLOAT, 0, colours)
    gl.glEnable(gl.GL_VERTEX_ARRAY)
    gl.glEnable(gl.GL_COLOR_ARRAY)
    gl.glGetError()
    gl.glIsEnabled(gl.GL_COLOR_ARRAY)
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)              # smooth RGB lower-left triangle
    gl.glDisable(gl.GL_COLOR_ARRAY)
    gl.glColor3f(1.0, 1.0, 0.0)
    gl.glDrawArrays(gl.GL_TRIANGLES, 1, 3)              # yellow upper-right triangle
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glIsEnabled(gl.GL_VERTEX_ARRAY)
    gl.glColor3f(1.0, 0.0, 1.0)
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)              # nothing: no vertex array
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def state_draw_validation(gl, glu, glut):
    """Mesa 22.3's order of checks in glDrawArrays/glDrawElements: a negative count
    (GL_INVALID_VALUE) before a bad mode (GL_INVALID_ENUM) before a bad index type; a negative
    first is no error; GL_PATCHES is GL_INVALID_OPERATION; PyOpenGL raises KeyError for an index type
    it cannot convert to. With and without the vertex array enabled."""
    _setup(gl)
    idx = np.array([0, 1, 2], dtype=np.uint32)
    pos = np.array([[2, 2], [14, 3], [7, 13]], dtype=np.float32)
    cases = [
        lambda: gl.glDrawArrays(gl.GL_TRIANGLE_STRIP, -1, 3),
        lambda: gl.glDrawArrays(gl.GL_TRIANGLES, 0, -1),
        lambda: gl.glDrawArrays(gl.GL_TRIANGLES, -1, -1),
        lambda: gl.glDrawArrays(0x77, 0, -1),
        lambda: gl.glDrawArrays(0x77, -1, 3),
        lambda: gl.glDrawArrays(0x77, 0, 0),
        lambda: gl.glDrawArrays(0x0E, 0, 3),             # GL_PATCHES
        lambda: gl.glDrawArrays(0x0F, 0, 3),
        lambda: gl.glDrawArrays(gl.GL_TRIANGLES, 0, 0),
        lambda: gl.glDrawElements(0x77, -1, gl.GL_UNSIGNED_INT, idx),
        lambda: gl.glDrawElements(0x77, 3, gl.GL_FLOAT, idx),
        lambda: gl.glDrawElements(gl.GL_TRIANGLES, -1, gl.GL_FLOAT, idx),
        lambda: gl.glDrawElements(gl.GL_TRIANGLES, 0, gl.GL_FLOAT, idx),
        lambda: gl.glDrawElements(gl.GL_TRIANGLES, 3, gl.GL_BYTE, idx),
        lambda: gl.glDrawElements(gl.GL_TRIANGLES, 3, gl.GL_SHORT, idx),
        lambda: gl.glDrawElements(0x0E, 3, gl.GL_UNSIGNED_INT, idx),
        lambda: gl.glDrawElements(0x0E, -3, gl.GL_UNSIGNED_INT, idx),
        lambda: gl.glDrawElements(gl.GL_TRIANGLES, 3, 0x1234, idx),
        lambda: gl.glDrawElements(gl.GL_TRIANGLES, 3, 0, idx),
    ]
    for _ in range(2):
        for case in cases:
            case()
            gl.glGetError()
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, pos)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        cases = [c for c in cases[1:]]                  # a negative first would read before the array
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glDrawArrays(0x77, 0, -1)                        # inside glBegin/glEnd: INVALID_OPERATION first
    gl.glEnd()
    gl.glGetError()
    gl.glColor3f(0.0, 1.0, 0.5)
    gl.glDrawElements(gl.GL_TRIANGLES, 3, gl.GL_UNSIGNED_INT, idx)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def state_nan_setters(gl, glu, glut):
    """NaN and out-of-range values to the clamping setters: glClearColor/glClearDepth/glDepthRange
    store 0 for NaN (the clear shows it; a depth-tested triangle against the NaN-cleared depth);
    glPointSize(nan) and glLineWidth(nan) are no error and are queried back."""
    _setup(gl)
    gl.glClearColor(NAN, 0.5, INF, -INF)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glGetFloatv(gl.GL_COLOR_CLEAR_VALUE)
    gl.glClearDepth(NAN)
    gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
    gl.glGetDoublev(gl.GL_DEPTH_CLEAR_VALUE)
    gl.glDepthRange(NAN, 0.75)
    gl.glGetDoublev(gl.GL_DEPTH_RANGE)
    gl.glDepthRange(0.25, NAN)
    gl.glGetDoublev(gl.GL_DEPTH_RANGE)
    gl.glDepthRange(0.0, 1.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_LEQUAL)
    gl.glColor3f(1.0, 0.0, 0.0)
    gl.glBegin(gl.GL_TRIANGLES)                         # z = -1 (window depth 0) passes LEQUAL 0
    gl.glVertex3f(1.0, 1.0, 1.0)
    gl.glVertex3f(9.0, 1.0, 1.0)
    gl.glVertex3f(1.0, 9.0, 1.0)
    gl.glColor3f(0.0, 1.0, 0.0)                         # z = 0.5: fails
    gl.glVertex3f(6.0, 6.0, -0.5)
    gl.glVertex3f(15.0, 6.0, -0.5)
    gl.glVertex3f(6.0, 15.0, -0.5)
    gl.glEnd()
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glPointSize(NAN)
    gl.glGetError()
    gl.glGetFloatv(gl.GL_POINT_SIZE)
    gl.glGetIntegerv(gl.GL_POINT_SIZE)
    gl.glLineWidth(NAN)
    gl.glGetError()
    gl.glGetFloatv(gl.GL_LINE_WIDTH)
    gl.glPointSize(-0.0)
    gl.glGetError()
    gl.glLineWidth(-INF)
    gl.glGetError()
    gl.glPointSize(INF)
    gl.glGetError()
    gl.glGetIntegerv(gl.GL_POINT_SIZE)
    gl.glPointSize(1.0)
    gl.glLineWidth(1.0)
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def state_ortho_float_args(gl, glu, glut):
    """glOrtho and glFrustum compare their arguments after converting them to float, as Mesa does:
    1e300 and inf, or 1.0 and 1.0 + 1e-12, are equal (GL_INVALID_VALUE); a near plane of 1e-50 is 0
    for glFrustum. The projection is queried after each (unchanged by the rejected calls)."""
    _setup(gl)
    gl.glMatrixMode(gl.GL_PROJECTION)
    for args in ((1e300, INF, 0.0, 16.0, -1.0, 1.0), (0.0, 16.0, 1.0, 1.0 + 1e-12, -1.0, 1.0),
                 (0.0, 16.0, 0.0, 16.0, 1e40, INF), (0.0, 16.0, 0.0, 16.0, -1.0, 1.0 + 1e-9)):
        gl.glPushMatrix()
        gl.glOrtho(*args)
        gl.glGetError()
        gl.glGetFloatv(gl.GL_PROJECTION_MATRIX)
        gl.glPopMatrix()
    for args in ((-1.0, 1.0, -1.0, 1.0, 1e-50, 10.0), (-1.0, 1.0, -1.0, 1.0, 1.0, 1.0 + 1e-12),
                 (1e300, INF, -1.0, 1.0, 1.0, 10.0), (-1.0, 1.0, -1.0, 1.0, -0.0, 10.0)):
        gl.glPushMatrix()
        gl.glFrustum(*args)
        gl.glGetError()
        gl.glGetFloatv(gl.GL_PROJECTION_MATRIX)
        gl.glPopMatrix()
    # the other matrix calls taking doubles convert them to float as well: 1e300 becomes inf,
    # 1e-50 becomes 0, 1 + 1e-12 becomes 1
    for call, args in (("glTranslated", (1e300, 1e-50, 1.0 + 1e-12)), ("glScaled", (1e300, 1e-50, -1e39)),
                       ("glRotated", (30.0, 1e-50, 1e-50, 0.0))):
        gl.glPushMatrix()
        getattr(gl, call)(*args)
        gl.glGetError()
        gl.glGetFloatv(gl.GL_PROJECTION_MATRIX)
        gl.glGetDoublev(gl.GL_PROJECTION_MATRIX)
        gl.glPopMatrix()
    gl.glPushMatrix()
    gl.glLoadMatrixd(np.array([1e300, 1e-50, 1.0 + 1e-12, -1e300] * 4, dtype=np.float64))
    gl.glGetDoublev(gl.GL_PROJECTION_MATRIX)
    gl.glMultMatrixd(np.array([1e-300, 2.0, 3.0, 4.0] * 4, dtype=np.float64))
    gl.glGetDoublev(gl.GL_PROJECTION_MATRIX)
    gl.glPopMatrix()
    gl.glMatrixMode(gl.GL_MODELVIEW)
    _triangle(gl)
    gl.glGetError()


# ---------------------------------------------------------------------------------------------
# glReadPixels

READ_FORMATS = ["RGBA", "RGB", "BGRA", "BGR", "RED", "GREEN", "BLUE", "ALPHA", "LUMINANCE",
                "LUMINANCE_ALPHA", "DEPTH_COMPONENT", "STENCIL_INDEX", "COLOR_INDEX"]
BASIC_TYPES = ["UNSIGNED_BYTE", "BYTE", "UNSIGNED_SHORT", "SHORT", "UNSIGNED_INT", "INT", "FLOAT",
               "HALF_FLOAT"]
PACKED_TYPES = ["UNSIGNED_BYTE_3_3_2", "UNSIGNED_BYTE_2_3_3_REV", "UNSIGNED_SHORT_5_6_5",
                "UNSIGNED_SHORT_5_6_5_REV", "UNSIGNED_SHORT_4_4_4_4", "UNSIGNED_SHORT_4_4_4_4_REV",
                "UNSIGNED_SHORT_5_5_5_1", "UNSIGNED_SHORT_1_5_5_5_REV", "UNSIGNED_INT_8_8_8_8",
                "UNSIGNED_INT_8_8_8_8_REV", "UNSIGNED_INT_10_10_10_2", "UNSIGNED_INT_2_10_10_10_REV"]
GL_HALF_FLOAT = 0x140B


def _gl_enum(gl, name):
    return GL_HALF_FLOAT if name == "HALF_FLOAT" else getattr(gl, "GL_" + name)


def _all_byte_values(gl):
    """Each pixel of the 16x16 window a distinct RGBA8 value: channel values 0..255 each occur once
    per channel (points of size 1 at pixel centres, colours k/255, which both engines store
    exactly)."""
    gl.glBegin(gl.GL_POINTS)
    for k in range(256):
        r, g, b, a = k, (k * 3 + 40) % 256, (k * 7) % 256, (k * 13 + 5) % 256
        gl.glColor4f(r / 255.0, g / 255.0, b / 255.0, a / 255.0)
        gl.glVertex2f(k % 16 + 0.5, k // 16 + 0.5)
    gl.glEnd()


def _depth_ramp(gl):
    """A quad whose depth runs from 1 to 0 across x (and a little across y); depth test GL_ALWAYS."""
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_ALWAYS)
    gl.glBegin(gl.GL_QUADS)
    gl.glColor3f(0.2, 0.9, 0.4)
    gl.glVertex3f(0.0, 0.0, 1.0)
    gl.glVertex3f(16.0, 0.0, -1.0)
    gl.glVertex3f(16.0, 16.0, -0.999)
    gl.glVertex3f(0.0, 16.0, 0.9993)
    gl.glEnd()
    gl.glDisable(gl.GL_DEPTH_TEST)


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def state_readpixels_values(gl, glu, glut):
    """Every 8-bit channel value read back in every type: RGBA in the basic and packed types, BGRA
    and RGB in their packed types, single channels, and GL_LUMINANCE/GL_LUMINANCE_ALPHA (R + G + B
    clamped, through float: GL_UNSIGNED_INT of 1.0 is 0 on Mesa)."""
    _setup(gl)
    _all_byte_values(gl)
    reads = ([("RGBA", t) for t in BASIC_TYPES + PACKED_TYPES[4:]]
             + [("BGRA", t) for t in PACKED_TYPES[4:]] + [("RGB", t) for t in PACKED_TYPES[:4]]
             + [(f, t) for f in ("LUMINANCE", "LUMINANCE_ALPHA") for t in BASIC_TYPES]
             + [("ALPHA", "UNSIGNED_INT"), ("GREEN", "FLOAT"), ("BGR", "SHORT"), ("BLUE", "BYTE")])
    for fmt, typ in reads:
        gl.glReadPixels(0, 0, SIZE, SIZE, _gl_enum(gl, fmt), _gl_enum(gl, typ))
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def state_readpixels_pairs(gl, glu, glut):
    """Every format and type pair of OpenGL 1.x (with GL_HALF_FLOAT, GL_DOUBLE, GL_BITMAP, GL_FIXED,
    an integer format, unknown enums) on a 3x2 rectangle: PyOpenGL's result (bytes or an array of
    (w, h[, n])) or its exception (KeyError for an unknown type, ValueError for an unknown format or
    a packed type with too few fields), and Mesa's error (GL_INVALID_ENUM or
    GL_INVALID_OPERATION). PyOpenGL sets GL_PACK_ALIGNMENT to 1 before each read."""
    _setup(gl)
    _all_byte_values(gl)
    _depth_ramp(gl)
    gl.glGetIntegerv(gl.GL_PACK_ALIGNMENT)              # 4: the default
    formats = [_gl_enum(gl, f) for f in READ_FORMATS] + [0x8D99, 0x1234]    # GL_RGBA_INTEGER
    types = [_gl_enum(gl, t) for t in BASIC_TYPES + PACKED_TYPES] + [
        gl.GL_DOUBLE, gl.GL_BITMAP, 0x140C, 0x1234]                          # GL_FIXED
    for fmt in formats:
        for typ in types:
            if typ == gl.GL_BITMAP and fmt in (gl.GL_STENCIL_INDEX, gl.GL_COLOR_INDEX):
                continue        # Mesa 22.3 does not return from these (it loops on its own message)
            gl.glReadPixels(1, 2, 3, 2, fmt, typ)
            gl.glGetError()
    gl.glGetIntegerv(gl.GL_PACK_ALIGNMENT)              # 1, set by PyOpenGL


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def state_readpixels_depth_stencil(gl, glu, glut):
    """A depth ramp read back as GL_DEPTH_COMPONENT in every type (Mesa's conversions of 24-bit
    depth), and the stencil buffer (8 bits, cleared, never written) in every type."""
    _setup(gl)
    _depth_ramp(gl)
    for typ in BASIC_TYPES:
        gl.glReadPixels(0, 0, SIZE, SIZE, gl.GL_DEPTH_COMPONENT, _gl_enum(gl, typ))
    gl.glClearDepth(0.3)
    gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
    for typ in BASIC_TYPES:
        gl.glReadPixels(2, 3, 2, 2, gl.GL_DEPTH_COMPONENT, _gl_enum(gl, typ))
        gl.glReadPixels(2, 3, 2, 2, gl.GL_STENCIL_INDEX, _gl_enum(gl, typ))
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def state_readpixels_bounds(gl, glu, glut):
    """Rectangles partly or wholly outside the window (the pixels outside stay 0 in PyOpenGL's
    zeroed array), zero sizes, float coordinates (PyOpenGL rounds them half to even), a negative
    size (ValueError from PyOpenGL) and a read between glBegin and glEnd (GL_INVALID_OPERATION)."""
    _setup(gl)
    _all_byte_values(gl)
    _depth_ramp(gl)
    for x, y, w, h in ((-2, -1, 4, 3), (14, 15, 4, 3), (-3, 5, 20, 2), (20, 20, 2, 2), (-5, -5, 3, 3),
                       (0, 0, 0, 0), (3, 3, 0, 4), (2.5, 3.5, 2.0, 1.5), (1.4999, 0.5, 3.6, 1.0)):
        gl.glReadPixels(x, y, w, h, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
        gl.glReadPixels(x, y, w, h, gl.GL_RGB, gl.GL_FLOAT)
        gl.glReadPixels(x, y, w, h, gl.GL_DEPTH_COMPONENT, gl.GL_UNSIGNED_INT)
        gl.glReadPixels(x, y, w, h, gl.GL_LUMINANCE, gl.GL_UNSIGNED_SHORT)
        gl.glGetError()
    gl.glReadPixels(0, 0, -1, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    gl.glGetError()
    gl.glReadPixels(0, 0, 2, -1, gl.GL_RGBA, gl.GL_FLOAT)
    gl.glGetError()
    gl.glBegin(gl.GL_POINTS)
    gl.glReadPixels(0, 0, 1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    gl.glEnd()
    gl.glGetError()


def _sized_point_and_line(gl, size):
    """A point at (4.5, 4.5), then a line from (9, 8) to (13, 11), drawn with point size and line
    width `size` (both are clamped to 255 when drawn; NaN draws as 1)."""
    _setup(gl)
    gl.glPointSize(size)
    gl.glLineWidth(size)
    gl.glGetError()
    gl.glColor3f(1.0, 0.5, 0.0)
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex2f(4.5, 4.5)
    gl.glEnd()
    gl.glFinish()           # the point is drawn before the line (order across primitive types)
    gl.glColor3f(0.0, 0.5, 1.0)
    gl.glBegin(gl.GL_LINES)
    gl.glVertex2f(9.0, 8.0)
    gl.glVertex2f(13.0, 11.0)
    gl.glEnd()
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def state_nan_size_draw(gl, glu, glut):
    """A point and a line drawn after glPointSize(nan) and glLineWidth(nan), which Mesa accepts."""
    _sized_point_and_line(gl, NAN)


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def state_inf_size_draw(gl, glu, glut):
    """A point and a line drawn after glPointSize(inf) and glLineWidth(inf)."""
    _sized_point_and_line(gl, INF)


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def state_huge_size_draw(gl, glu, glut):
    """A point and a line drawn with size 1e10 (far beyond GL_POINT_SIZE_RANGE's 255)."""
    _sized_point_and_line(gl, 1e10)


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def state_light_material_int_queries(gl, glu, glut):
    """glGetLightiv/glGetMaterialiv of values beyond the int conversions' range: colours through
    FLOAT_TO_INT (2.0 and NaN give -2147483648), positions and attenuations through a (GLint) cast
    (1e10 gives -2147483648), shininess and colour indexes through lroundf (3e9 wraps to
    -1294967296); the float forms alongside."""
    _setup(gl)
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_AMBIENT, [2.0, -3.0, NAN, 0.49999997])
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, [1e10, -2.7, 2.5, 1.0])
    gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_EXPONENT, 2.7)
    gl.glLightf(gl.GL_LIGHT1, gl.GL_LINEAR_ATTENUATION, 3e9)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [2.0, NAN, -1.0, 0.49999997])
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 2.5)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_COLOR_INDEXES, [2.5, -1.5, 3e9])
    gl.glGetError()
    for pname in (gl.GL_AMBIENT, gl.GL_POSITION, gl.GL_SPOT_EXPONENT, gl.GL_LINEAR_ATTENUATION):
        gl.glGetLightiv(gl.GL_LIGHT1, pname)
        gl.glGetLightfv(gl.GL_LIGHT1, pname)
    for pname in (gl.GL_DIFFUSE, gl.GL_SHININESS, gl.GL_COLOR_INDEXES):
        gl.glGetMaterialiv(gl.GL_FRONT, pname)
        gl.glGetMaterialfv(gl.GL_FRONT, pname)
    gl.glGetError()
    _triangle(gl)


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def state_queries_inside_begin_end(gl, glu, glut):
    """glGet* between glBegin and glEnd: GL_INVALID_OPERATION, and PyOpenGL's zero-filled result
    (a scalar, a vector, a matrix); a pname PyOpenGL does not know still raises KeyError there."""
    _setup(gl)
    gl.glColor3f(0.3, 0.6, 0.9)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex2f(2.0, 2.0)
    for form in FORMS:
        getattr(gl, form)(gl.GL_DEPTH_FUNC)
        getattr(gl, form)(gl.GL_CURRENT_COLOR)
        getattr(gl, form)(gl.GL_MODELVIEW_MATRIX)
    gl.glGetIntegerv(gl.GL_LESS)
    gl.glVertex2f(14.0, 3.0)
    gl.glVertex2f(7.0, 13.0)
    gl.glEnd()
    gl.glGetError()
    gl.glGetError()


@scene(feature=FEATURE, width=32, height=32)
def state_adjacency_draws(gl, glu, glut):
    """glDrawArrays/glDrawElements with the adjacency modes (GL_LINES_ADJACENCY ..
    GL_TRIANGLE_STRIP_ADJACENCY): Mesa's compatibility profile takes them with no error and, with
    no geometry shader, draws their base primitives without the adjacent vertices. Smooth colours
    from a colour array, then flat shading."""
    setup_window(gl, 32, 32, (0.0, 0.0, 0.2, 1.0))
    gl.glGetError()
    pos = np.array([[2, 2], [30, 3], [3, 29], [29, 30], [16, 4], [4, 16], [28, 16], [16, 28],
                    [10, 20], [22, 12]], dtype=np.float32)
    colours = np.array([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1], [1, 1, 0, 1], [1, 0, 1, 1],
                        [0, 1, 1, 1], [1, 1, 1, 1], [1, 0.5, 0, 1], [0.5, 0, 1, 1], [0, 0.5, 0.25, 1]],
                       dtype=np.float32)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, pos)
    gl.glColorPointer(4, gl.GL_FLOAT, 0, colours)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    for row, shade in enumerate((gl.GL_SMOOTH, gl.GL_FLAT)):
        gl.glShadeModel(shade)
        for mode in (0x0C, 0x0D):                       # triangles, triangle strip with adjacency
            gl.glDrawArrays(mode, 0, 10)
            gl.glGetError()
        gl.glTranslatef(0.5, 0.5, 0.0)
    gl.glLoadIdentity()
    for mode in (0x0A, 0x0B):                           # lines, line strip with adjacency
        gl.glDrawArrays(mode, 0, 10)
        gl.glGetError()
    idx = np.array([9, 8, 7, 6, 5, 4, 3, 2, 1, 0], dtype=np.uint16)
    gl.glTranslatef(1.0, 0.0, 0.0)
    for mode in range(0x0A, 0x0E):
        gl.glDrawElements(mode, 10, gl.GL_UNSIGNED_SHORT, idx)
        gl.glGetError()
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glGetError()
