"""The texture state API: objects and bindings, units, images and proxies, sub-images and copies,
parameters, environments, coordinate generation, and the attribute groups that save them.

Every bad call is followed by glGetError, so each error is compared on its own; the state is read
back with glGet*, glGetTexParameter, glGetTexLevelParameter, glGetTexEnv and glGetTexGen in their
integer and float forms (Mesa's conversions). The pictures draw untextured marks only (sampling
is the texture scenes' part); texturing is disabled before each mark.
"""
from __future__ import annotations

import numpy as np

from . import scene
from .common import rectangle, setup_window

FEATURE = "texture_state"
SIZE = 16
NAN = float("nan")
# enumerants outside PyOpenGL's GL namespace or unusual
GL_TEXTURE_RECTANGLE, GL_TEXTURE_1D_ARRAY = 0x84F5, 0x8C18
GL_MIRROR_CLAMP_EXT, GL_MIRROR_CLAMP_TO_EDGE_EXT = 0x8742, 0x8743
GL_MODULATE_ADD_ATI = 0x8744
GL_POINT_SPRITE, GL_COORD_REPLACE = 0x8861, 0x8862


def _setup(gl):
    setup_window(gl, SIZE, SIZE, (0.0, 0.0, 0.2, 1.0))
    gl.glGetError()


def _mark(gl, colour=(1.0, 1.0, 1.0)):
    """A small untextured rectangle on unit 0, so that a picture is never empty."""
    gl.glActiveTexture(gl.GL_TEXTURE0)
    for target in (gl.GL_TEXTURE_1D, gl.GL_TEXTURE_2D, gl.GL_TEXTURE_3D, gl.GL_TEXTURE_CUBE_MAP):
        gl.glDisable(target)
    rectangle(gl, gl.GL_QUADS, 2, 2, 10, 10, colour)
    gl.glGetError()


def _checked(gl, *calls):
    """Each call, then glGetError."""
    for call in calls:
        call()
        gl.glGetError()


def _get_all(gl, *pnames):
    for pname in pnames:
        gl.glGetIntegerv(pname)
        gl.glGetFloatv(pname)
        gl.glGetBooleanv(pname)
    gl.glGetError()


def _rgba(width, height=1, depth=1, seed=0):
    """A deterministic RGBA8 image (depth, height, width, 4)."""
    values = (np.arange(width * height * depth * 4, dtype=np.int64) * 37 + seed * 11) % 256
    return values.astype(np.uint8).reshape(depth, height, width, 4)


def _levels(gl, target, level, pnames=None):
    """glGetTexLevelParameter of each pname (both forms) of `target`'s `level`."""
    pnames = pnames or (gl.GL_TEXTURE_WIDTH, gl.GL_TEXTURE_HEIGHT, gl.GL_TEXTURE_DEPTH,
                        gl.GL_TEXTURE_BORDER, gl.GL_TEXTURE_INTERNAL_FORMAT, gl.GL_TEXTURE_RED_SIZE,
                        gl.GL_TEXTURE_ALPHA_SIZE, gl.GL_TEXTURE_LUMINANCE_SIZE,
                        gl.GL_TEXTURE_INTENSITY_SIZE)
    for pname in pnames:
        gl.glGetTexLevelParameteriv(target, level, pname)
        gl.glGetTexLevelParameterfv(target, level, pname)
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def ts_objects(gl, glu, glut):
    """glGenTextures, glBindTexture (first bind creates with the target; another target is GL_INVALID_OPERATION; unknown names are created), glIsTexture before and after binding, glDeleteTextures of bound textures on two units (back to 0) and of 0 and unknown names, n < 0, glAreTexturesResident (PyOpenGL's array), glPrioritizeTextures clamping, bad bind targets; bindings read per unit."""
    _setup(gl)
    gl.glGenTextures(1)
    gl.glGenTextures(3)
    gl.glGenTextures(0)
    _checked(gl,
             lambda: gl.glIsTexture(1), lambda: gl.glIsTexture(0), lambda: gl.glIsTexture(77),
             lambda: gl.glBindTexture(gl.GL_TEXTURE_2D, 1), lambda: gl.glIsTexture(1),
             lambda: gl.glBindTexture(gl.GL_TEXTURE_1D, 1),                     # INVALID_OPERATION
             lambda: gl.glBindTexture(gl.GL_TEXTURE_3D, 2),
             lambda: gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, 3),
             lambda: gl.glBindTexture(gl.GL_TEXTURE_1D, 50),                    # never generated
             lambda: gl.glIsTexture(50),
             lambda: gl.glBindTexture(gl.GL_TEXTURE_ENV, 4),                    # INVALID_ENUM
             lambda: gl.glBindTexture(gl.GL_PROXY_TEXTURE_2D, 4),
             lambda: gl.glBindTexture(GL_TEXTURE_RECTANGLE, 60),
             lambda: gl.glBindTexture(GL_TEXTURE_RECTANGLE, 0),
             lambda: gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, 1),               # a 2D texture
             lambda: gl.glBindTexture(gl.GL_TEXTURE_2D, 0x7FFFFFFF))
    _get_all(gl, gl.GL_TEXTURE_BINDING_1D, gl.GL_TEXTURE_BINDING_2D, gl.GL_TEXTURE_BINDING_3D,
             gl.GL_TEXTURE_BINDING_CUBE_MAP)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    gl.glActiveTexture(gl.GL_TEXTURE3)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    gl.glBindTexture(gl.GL_TEXTURE_3D, 2)
    _get_all(gl, gl.GL_TEXTURE_BINDING_2D, gl.GL_TEXTURE_BINDING_3D)
    _checked(gl,
             lambda: gl.glAreTexturesResident([1]), lambda: gl.glAreTexturesResident([1, 2]),
             lambda: gl.glAreTexturesResident([1, 0]), lambda: gl.glAreTexturesResident([99]),
             lambda: gl.glPrioritizeTextures(3, [1, 0, 99], [2.0, 0.5, 0.5]),
             lambda: gl.glGetTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_PRIORITY),
             lambda: gl.glPrioritizeTextures(2, [1, 2], [-1.0, 0.25]),
             lambda: gl.glGetTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_PRIORITY),
             lambda: gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_PRIORITY),
             lambda: gl.glGetTexParameteriv(gl.GL_TEXTURE_3D, gl.GL_TEXTURE_PRIORITY),
             lambda: gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_RESIDENT),
             lambda: gl.glPrioritizeTextures(-1, [1], [0.5]),
             lambda: gl.glDeleteTextures(-1, [1]),
             lambda: gl.glDeleteTextures([0, 99]),
             lambda: gl.glDeleteTextures([1]))
    _get_all(gl, gl.GL_TEXTURE_BINDING_2D, gl.GL_TEXTURE_BINDING_3D)
    gl.glActiveTexture(gl.GL_TEXTURE0)
    _get_all(gl, gl.GL_TEXTURE_BINDING_2D, gl.GL_TEXTURE_BINDING_3D)
    _checked(gl, lambda: gl.glIsTexture(1), lambda: gl.glBindTexture(gl.GL_TEXTURE_1D, 1),
             lambda: gl.glIsTexture(1), lambda: gl.glDeleteTextures(2, [2, 3]),
             lambda: gl.glIsTexture(2))
    _get_all(gl, gl.GL_TEXTURE_BINDING_1D)
    _mark(gl)


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def ts_units(gl, glu, glut):
    """glActiveTexture up to GL_TEXTURE0 + 191 and past it, glClientActiveTexture past GL_TEXTURE7; enables per unit (glIsEnabled and glGet), units past the eighth (texture enables ignored, texgen GL_INVALID_OPERATION, texture matrix queries GL_INVALID_OPERATION, bindings kept); a texture matrix per unit with glMatrixMode(GL_TEXTURE) following glActiveTexture, stack depths and overflow per unit."""
    _setup(gl)
    _checked(gl,
             lambda: gl.glActiveTexture(gl.GL_TEXTURE0 + 191), lambda: gl.glActiveTexture(gl.GL_TEXTURE0 + 192),
             lambda: gl.glActiveTexture(gl.GL_TEXTURE0 - 1), lambda: gl.glGetIntegerv(gl.GL_ACTIVE_TEXTURE),
             lambda: gl.glClientActiveTexture(gl.GL_TEXTURE7), lambda: gl.glClientActiveTexture(gl.GL_TEXTURE8),
             lambda: gl.glGetIntegerv(gl.GL_CLIENT_ACTIVE_TEXTURE),
             lambda: gl.glGetIntegerv(gl.GL_MAX_TEXTURE_UNITS))
    gl.glActiveTexture(gl.GL_TEXTURE2)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glEnable(gl.GL_TEXTURE_GEN_S)
    gl.glEnable(gl.GL_TEXTURE_GEN_Q)
    gl.glActiveTexture(gl.GL_TEXTURE5)
    gl.glEnable(gl.GL_TEXTURE_1D)
    gl.glEnable(gl.GL_TEXTURE_3D)
    gl.glEnable(gl.GL_TEXTURE_CUBE_MAP)
    gl.glDisable(gl.GL_TEXTURE_3D)
    for unit in (0, 2, 5, 7):
        gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
        for cap in (gl.GL_TEXTURE_1D, gl.GL_TEXTURE_2D, gl.GL_TEXTURE_3D, gl.GL_TEXTURE_CUBE_MAP,
                    gl.GL_TEXTURE_GEN_S, gl.GL_TEXTURE_GEN_T, gl.GL_TEXTURE_GEN_Q):
            gl.glIsEnabled(cap)
            gl.glGetBooleanv(cap)
    gl.glGetError()
    gl.glActiveTexture(gl.GL_TEXTURE9)
    _checked(gl,
             lambda: gl.glBindTexture(gl.GL_TEXTURE_2D, 3), lambda: gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D),
             lambda: gl.glEnable(gl.GL_TEXTURE_2D), lambda: gl.glIsEnabled(gl.GL_TEXTURE_2D),
             lambda: gl.glGetBooleanv(gl.GL_TEXTURE_2D),
             lambda: gl.glEnable(gl.GL_TEXTURE_GEN_S), lambda: gl.glDisable(gl.GL_TEXTURE_GEN_T),
             lambda: gl.glIsEnabled(gl.GL_TEXTURE_GEN_S), lambda: gl.glGetBooleanv(gl.GL_TEXTURE_GEN_S),
             lambda: gl.glGetFloatv(gl.GL_TEXTURE_MATRIX), lambda: gl.glGetIntegerv(gl.GL_TEXTURE_STACK_DEPTH),
             lambda: gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS),
             lambda: gl.glMatrixMode(gl.GL_TEXTURE), lambda: gl.glLoadIdentity(),
             lambda: gl.glMatrixMode(gl.GL_MODELVIEW))
    gl.glActiveTexture(gl.GL_TEXTURE0)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glTranslatef(1.0, 2.0, 3.0)
    gl.glPushMatrix()
    gl.glScalef(2.0, 2.0, 2.0)
    gl.glActiveTexture(gl.GL_TEXTURE1)
    gl.glRotatef(30.0, 0.0, 0.0, 1.0)
    for unit in (0, 1, 2):
        gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
        gl.glGetFloatv(gl.GL_TEXTURE_MATRIX)
        gl.glGetDoublev(gl.GL_TRANSPOSE_TEXTURE_MATRIX)
        gl.glGetIntegerv(gl.GL_TEXTURE_STACK_DEPTH)
    gl.glActiveTexture(gl.GL_TEXTURE0)
    gl.glPopMatrix()
    gl.glGetFloatv(gl.GL_TEXTURE_MATRIX)
    gl.glActiveTexture(gl.GL_TEXTURE3)
    for _ in range(10):
        gl.glPushMatrix()
        gl.glGetError()
    gl.glGetIntegerv(gl.GL_TEXTURE_STACK_DEPTH)
    gl.glGetIntegerv(gl.GL_MAX_TEXTURE_STACK_DEPTH)
    gl.glActiveTexture(gl.GL_TEXTURE4)
    _checked(gl, lambda: gl.glPopMatrix(), lambda: gl.glGetIntegerv(gl.GL_TEXTURE_STACK_DEPTH))
    gl.glMatrixMode(gl.GL_MODELVIEW)
    _mark(gl)


def _teximage_error_calls(gl):
    data = _rgba(6, 6)
    return [
        # glTexImage2D: target, level, border, sizes, format and type, internal format, pairing
        lambda: gl.glTexImage2D(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data),
        lambda: gl.glTexImage2D(gl.GL_TEXTURE_1D, -1, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data),
        lambda: gl.glTexImage2D(gl.GL_TEXTURE_CUBE_MAP, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data),
        lambda: gl.glTexImage2D(gl.GL_TEXTURE_2D, -1, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data),
        lambda: gl.glTexImage2D(gl.GL_TEXTURE_2D, 15, gl.GL_RGBA, 0, 0, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data),
        lambda: gl.glTexImage2D(gl.GL_TEXTURE_2D, 14, gl.GL_RGBA, 1, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data),
        lambda: gl.glTexImage2D(gl.GL_TEXTURE_2D, 14, gl.GL_RGBA, 2, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data),
        lambda: gl.glTexImage2D(gl.GL_TEXTURE_2D, -1, gl.GL_RGBA, 2, 2, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data),
        lambda: gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 2, 0x1234, gl.GL_UNSIGNED_BYTE, data),
        lambda: gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, -1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data),
        lambda: gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, -1, 2, 0, 0x1234, gl.GL_UNSIGNED_BYTE, data),
        lambda: gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, -1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data),
        lambda: gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, 7, 2, 2, 0, 0x1234, gl.GL_UNSIGNED_BYTE, data),
        lambda: gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, 5, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data),
        lambda: gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, 0, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data),
        lambda: gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE, data),
        lambda: gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_DEPTH_COMPONENT, gl.GL_UNSIGNED_BYTE, data),
        lambda: gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_SHORT_5_6_5, data),
        lambda: gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 1, 6, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data),
        lambda: gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 16385, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None),
        lambda: gl.glTexImage2D(gl.GL_TEXTURE_2D, 1, gl.GL_RGBA, 8193, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None),
        lambda: gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA16, 16384, 16384, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None),
        lambda: gl.glTexImage2D(gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, gl.GL_RGBA, 2, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data),
        lambda: gl.glTexImage2D(gl.GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data),
        # glTexImage1D and glTexImage3D
        lambda: gl.glTexImage1D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data),
        lambda: gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, 16386, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None),
        lambda: gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, 16387, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None),
        lambda: gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, 3, 5, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, data),
        lambda: gl.glTexImage3D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data),
        lambda: gl.glTexImage3D(gl.GL_TEXTURE_3D, 12, gl.GL_RGBA, 1, 1, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data),
        lambda: gl.glTexImage3D(gl.GL_TEXTURE_3D, 11, gl.GL_RGBA, 1, 1, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data),
        lambda: gl.glTexImage3D(gl.GL_TEXTURE_3D, 0, gl.GL_RGBA, 2049, 1, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None),
        lambda: gl.glTexImage3D(gl.GL_TEXTURE_3D, 0, gl.GL_RGBA, 2048, 2048, 2048, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None),
        lambda: gl.glTexImage3D(gl.GL_TEXTURE_3D, 0, gl.GL_RGBA, 1, 1, -1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data),
        lambda: gl.glTexImage3D(gl.GL_TEXTURE_3D, 0, gl.GL_LUMINANCE, 2, 3, 2, 0, gl.GL_LUMINANCE, gl.GL_UNSIGNED_BYTE, data),
    ]


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def ts_teximage_errors(gl, glu, glut):
    """glTexImage1D/2D/3D's errors in Mesa's order (target, level, border, negative sizes, format and type, internal format, depth/stencil pairing, sizes past 16384 >> level, cube faces not square, GL_OUT_OF_MEMORY for what llvmpipe cannot allocate), each followed by the level's size as it stands."""
    _setup(gl)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    gl.glBindTexture(gl.GL_TEXTURE_1D, 2)
    gl.glBindTexture(gl.GL_TEXTURE_3D, 3)
    gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, 4)
    for call in _teximage_error_calls(gl):
        call()
        gl.glGetError()
        gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0, gl.GL_TEXTURE_WIDTH)
    _levels(gl, gl.GL_TEXTURE_1D, 0)
    _levels(gl, gl.GL_TEXTURE_3D, 0)
    _levels(gl, gl.GL_TEXTURE_3D, 11)
    _levels(gl, gl.GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0)
    _levels(gl, gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0)
    _mark(gl)


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def ts_proxies(gl, glu, glut):
    """Proxy textures: sizes that fit answer their sizes and internal format, those too large (16385 wide, 16384x16384 RGBA16, a 2048^3 3D texture) zeros; bad levels and targets stay errors; the level-parameter queries' own errors (bad target, level, pname; GL_TEXTURE_CUBE_MAP itself)."""
    _setup(gl)
    cases = [
        (gl.GL_PROXY_TEXTURE_2D, 0, gl.GL_RGBA, 16384, 16384), (gl.GL_PROXY_TEXTURE_2D, 0, gl.GL_RGBA, 16385, 1),
        (gl.GL_PROXY_TEXTURE_2D, 0, gl.GL_RGBA16, 16384, 16384), (gl.GL_PROXY_TEXTURE_2D, 0, gl.GL_RGBA16, 16384, 8192),
        (gl.GL_PROXY_TEXTURE_2D, 3, gl.GL_LUMINANCE8_ALPHA8, 2048, 5), (gl.GL_PROXY_TEXTURE_2D, 0, 2, 3, 7),
        (gl.GL_PROXY_TEXTURE_2D, 20, gl.GL_RGBA, 1, 1),
        (gl.GL_PROXY_TEXTURE_CUBE_MAP, 0, gl.GL_RGB, 64, 64), (gl.GL_PROXY_TEXTURE_CUBE_MAP, 0, gl.GL_RGB, 64, 32),
    ]
    for target, level, internal, width, height in cases:
        gl.glTexImage2D(target, level, internal, width, height, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None)
        gl.glGetError()
        _levels(gl, target, min(level, 14))
    gl.glTexImage1D(gl.GL_PROXY_TEXTURE_1D, 0, gl.GL_ALPHA, 16384, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None)
    gl.glGetError()
    _levels(gl, gl.GL_PROXY_TEXTURE_1D, 0)
    gl.glTexImage1D(gl.GL_PROXY_TEXTURE_1D, 0, gl.GL_ALPHA, 16387, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None)
    gl.glGetError()
    _levels(gl, gl.GL_PROXY_TEXTURE_1D, 0)
    for size in ((2048, 2048, 2048), (512, 512, 512), (3, 5, 7), (2049, 1, 1)):
        gl.glTexImage3D(gl.GL_PROXY_TEXTURE_3D, 0, gl.GL_RGBA, *size, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None)
        gl.glGetError()
        _levels(gl, gl.GL_PROXY_TEXTURE_3D, 0)
    _checked(gl,
             lambda: gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_CUBE_MAP, 0, gl.GL_TEXTURE_WIDTH),
             lambda: gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_ENV, 0, gl.GL_TEXTURE_WIDTH),
             lambda: gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 15, gl.GL_TEXTURE_WIDTH),
             lambda: gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_3D, 12, gl.GL_TEXTURE_WIDTH),
             lambda: gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, -1, gl.GL_TEXTURE_WIDTH),
             lambda: gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0, gl.GL_TEXTURE_MIN_FILTER),
             lambda: gl.glGetTexLevelParameterfv(gl.GL_TEXTURE_2D, 3, gl.GL_TEXTURE_INTERNAL_FORMAT))
    gl.glBindTexture(gl.GL_TEXTURE_2D, 5)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _rgba(2, 2))
    _checked(gl, lambda: gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0, gl.GL_TEXTURE_MIN_FILTER),
             lambda: gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0, gl.GL_TEXTURE_COMPRESSED))
    _mark(gl)


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def ts_level_parameters(gl, glu, glut):
    """Images of the 1.x internal formats (1-4, the base and sized formats) with borders stripped as Mesa strips them, zero-sized images, non-power-of-two sizes, cube faces, 1D and 3D images: every level parameter in both forms."""
    _setup(gl)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    formats = (1, 2, 3, 4, gl.GL_ALPHA, gl.GL_LUMINANCE, gl.GL_LUMINANCE_ALPHA, gl.GL_INTENSITY,
               gl.GL_RGB, gl.GL_RGBA, gl.GL_ALPHA4, gl.GL_LUMINANCE12_ALPHA4, gl.GL_INTENSITY16,
               gl.GL_R3_G3_B2, gl.GL_RGB5, gl.GL_RGB10, gl.GL_RGBA2, gl.GL_RGB5_A1, gl.GL_RGB10_A2,
               gl.GL_RGBA12)
    for level, internal in enumerate(formats):
        size = max(1, 16384 >> level) if level < 15 else 1
        width, height = min(size, 5), min(size, 3)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, level % 15, internal, width, height, 0, gl.GL_RGBA,
                        gl.GL_UNSIGNED_BYTE, _rgba(width, height, seed=level))
        gl.glGetError()
        _levels(gl, gl.GL_TEXTURE_2D, level % 15)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 6, 6, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _rgba(6, 6))
    _levels(gl, gl.GL_TEXTURE_2D, 0)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _rgba(2, 2))
    _levels(gl, gl.GL_TEXTURE_2D, 0)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 0, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None)
    _levels(gl, gl.GL_TEXTURE_2D, 0)
    # the sizes of unsized formats follow the client type, as llvmpipe chooses the stored format
    for internal, fmt, typ in ((gl.GL_RGB, gl.GL_RGB, gl.GL_UNSIGNED_SHORT_5_6_5),
                               (gl.GL_RGBA, gl.GL_RGBA, gl.GL_UNSIGNED_SHORT_4_4_4_4),
                               (4, gl.GL_RGBA, gl.GL_FLOAT), (gl.GL_RGBA, gl.GL_BGRA, gl.GL_UNSIGNED_SHORT_1_5_5_5_REV)):
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, internal, 2, 2, 0, fmt, typ, None)
        _levels(gl, gl.GL_TEXTURE_2D, 0, (gl.GL_TEXTURE_RED_SIZE, gl.GL_TEXTURE_GREEN_SIZE,
                                          gl.GL_TEXTURE_BLUE_SIZE, gl.GL_TEXTURE_ALPHA_SIZE))
        gl.glTexImage2D(gl.GL_PROXY_TEXTURE_2D, 0, internal, 2, 2, 0, fmt, typ, None)
        _levels(gl, gl.GL_PROXY_TEXTURE_2D, 0, (gl.GL_TEXTURE_RED_SIZE, gl.GL_TEXTURE_GREEN_SIZE))
    gl.glBindTexture(gl.GL_TEXTURE_1D, 2)
    gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_LUMINANCE_ALPHA, 9, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _rgba(9))
    _levels(gl, gl.GL_TEXTURE_1D, 0)
    gl.glBindTexture(gl.GL_TEXTURE_3D, 3)
    gl.glTexImage3D(gl.GL_TEXTURE_3D, 1, gl.GL_INTENSITY8, 3, 4, 5, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _rgba(3, 4, 5))
    _levels(gl, gl.GL_TEXTURE_3D, 1)
    gl.glTexImage3D(gl.GL_TEXTURE_3D, 0, gl.GL_RGB, 4, 4, 4, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _rgba(4, 4, 4))
    _levels(gl, gl.GL_TEXTURE_3D, 0)
    gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, 4)
    gl.glTexImage2D(gl.GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 2, gl.GL_RGBA4, 3, 3, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _rgba(3, 3))
    _levels(gl, gl.GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 2)
    _levels(gl, gl.GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 2)
    _mark(gl)


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def ts_subimage_errors(gl, glu, glut):
    """glTexSubImage1D/2D/3D and glCopyTexImage1D/2D, glCopyTexSubImage1D/2D/3D errors: targets (proxies), levels, missing images, negative sizes, offsets past the image, format pairing, bad copy internal formats (GL_INVALID_ENUM for copies), borders; the sizes after each."""
    _setup(gl)
    _mark(gl)
    data = _rgba(4, 4, 2)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 4, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data)
    gl.glBindTexture(gl.GL_TEXTURE_1D, 2)
    gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGB, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data)
    gl.glBindTexture(gl.GL_TEXTURE_3D, 3)
    gl.glTexImage3D(gl.GL_TEXTURE_3D, 0, gl.GL_RGBA, 4, 4, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data)
    gl.glGetError()
    T2, T1, T3 = gl.GL_TEXTURE_2D, gl.GL_TEXTURE_1D, gl.GL_TEXTURE_3D
    RGBA, UB = gl.GL_RGBA, gl.GL_UNSIGNED_BYTE
    _checked(gl,
             lambda: gl.glTexSubImage2D(gl.GL_PROXY_TEXTURE_2D, 0, 0, 0, 1, 1, RGBA, UB, data),
             lambda: gl.glTexSubImage2D(T1, 0, 0, 0, 1, 1, RGBA, UB, data),
             lambda: gl.glTexSubImage2D(T2, -1, 0, 0, 1, 1, RGBA, UB, data),
             lambda: gl.glTexSubImage2D(T2, 15, 0, 0, 1, 1, RGBA, UB, data),
             lambda: gl.glTexSubImage2D(T2, 1, 0, 0, 1, 1, RGBA, UB, data),
             lambda: gl.glTexSubImage2D(T2, 1, 0, 0, -1, 1, RGBA, UB, data),
             lambda: gl.glTexSubImage2D(T2, 0, 0, 0, -1, 1, 0x1234, UB, data),
             lambda: gl.glTexSubImage2D(T2, 0, 0, 0, 1, 1, 0x1234, UB, data),
             lambda: gl.glTexSubImage2D(T2, 0, 0, 0, 1, 1, gl.GL_DEPTH_COMPONENT, UB, data),
             lambda: gl.glTexSubImage2D(T2, 0, 3, 0, 2, 1, RGBA, UB, data),
             lambda: gl.glTexSubImage2D(T2, 0, -1, 0, 1, 1, RGBA, UB, data),
             lambda: gl.glTexSubImage2D(T2, 0, 0, 3, 1, 2, RGBA, UB, data),
             lambda: gl.glTexSubImage2D(T2, 0, 4, 4, 0, 0, RGBA, UB, data),
             lambda: gl.glTexSubImage2D(T2, 0, 1, 1, 2, 2, gl.GL_LUMINANCE, UB, data),
             lambda: gl.glTexSubImage1D(T1, 0, 2, 2, RGBA, UB, data),
             lambda: gl.glTexSubImage1D(T1, 0, 3, 2, RGBA, UB, data),
             lambda: gl.glTexSubImage1D(T2, 0, 0, 2, RGBA, UB, data),
             lambda: gl.glTexSubImage3D(T3, 0, 0, 0, 1, 4, 4, 1, RGBA, UB, data),
             lambda: gl.glTexSubImage3D(T3, 0, 0, 0, 1, 4, 4, 2, RGBA, UB, data),
             lambda: gl.glTexSubImage3D(T3, 0, 0, 0, 0, 1, 1, -1, RGBA, UB, data),
             lambda: gl.glCopyTexImage2D(gl.GL_PROXY_TEXTURE_2D, 0, RGBA, 0, 0, 4, 4, 0),
             lambda: gl.glCopyTexImage2D(T2, -1, RGBA, 0, 0, 4, 4, 0),
             lambda: gl.glCopyTexImage2D(T2, 0, RGBA, 0, 0, 4, 4, 2),
             lambda: gl.glCopyTexImage2D(T2, 0, 7, 0, 0, 4, 4, 0),
             lambda: gl.glCopyTexImage2D(T2, 0, 4, 0, 0, 4, 4, 0),     # a component count (fuzz)
             lambda: gl.glCopyTexImage1D(T1, 0, 1, 0, 0, 8, 0),
             lambda: gl.glCopyTexImage2D(T2, 0, RGBA, 0, 0, -1, 4, 0),
             lambda: gl.glCopyTexImage2D(T2, 0, RGBA, 0, 0, 1, 4, 1),
             lambda: gl.glCopyTexImage2D(T2, 2, gl.GL_LUMINANCE, 0, 0, 6, 5, 0),
             lambda: gl.glCopyTexImage2D(T2, 0, gl.GL_RGB, 1, 1, 8, 8, 1),
             lambda: gl.glCopyTexImage1D(T1, 0, RGBA, 0, 0, 8, 0),
             lambda: gl.glCopyTexImage1D(T2, 0, RGBA, 0, 0, 8, 0),
             lambda: gl.glCopyTexSubImage2D(T2, 1, 0, 0, 0, 0, 2, 2),
             lambda: gl.glCopyTexSubImage2D(T2, 3, 0, 0, 0, 0, -2, 2),
             lambda: gl.glCopyTexSubImage2D(T2, 0, 0, 0, 0, 0, -2, 2),
             lambda: gl.glCopyTexSubImage2D(T2, 0, 5, 0, 0, 0, 2, 2),
             lambda: gl.glCopyTexSubImage2D(T2, 0, 1, 1, 0, 0, 2, 2),
             lambda: gl.glCopyTexSubImage1D(T1, 0, 6, 0, 0, 2),
             lambda: gl.glCopyTexSubImage1D(T1, 0, 1, 0, 0, 2),
             lambda: gl.glCopyTexSubImage3D(T3, 0, 0, 0, 2, 0, 0, 2, 2),
             lambda: gl.glCopyTexSubImage3D(T3, 0, 0, 0, 1, 0, 0, 2, 2),
             lambda: gl.glCopyTexSubImage3D(T2, 0, 0, 0, 0, 0, 0, 2, 2))
    _levels(gl, T2, 0)
    _levels(gl, T2, 2)
    _levels(gl, T1, 0)
    _mark(gl, (0.5, 1.0, 0.5))


def _parameter_calls(gl, target):
    P, T = gl.glTexParameteri, target
    pf, piv, pfv = gl.glTexParameterf, gl.glTexParameteriv, gl.glTexParameterfv
    return [
        lambda: P(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR),
        lambda: P(gl.GL_PROXY_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR),
        lambda: P(gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR),
        lambda: P(T, 0x1234, gl.GL_LINEAR), lambda: P(gl.GL_TEXTURE_ENV, 0x1234, gl.GL_LINEAR),
        lambda: P(T, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR_MIPMAP_LINEAR),
        lambda: P(T, gl.GL_TEXTURE_MIN_FILTER, gl.GL_REPEAT),
        lambda: P(T, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST_MIPMAP_NEAREST),
        lambda: P(T, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST),
        lambda: P(T, gl.GL_TEXTURE_WRAP_S, gl.GL_CLAMP_TO_BORDER),
        lambda: P(T, gl.GL_TEXTURE_WRAP_T, gl.GL_MIRRORED_REPEAT),
        lambda: P(T, gl.GL_TEXTURE_WRAP_R, gl.GL_CLAMP),
        lambda: P(T, gl.GL_TEXTURE_WRAP_S, GL_MIRROR_CLAMP_EXT),
        lambda: P(T, gl.GL_TEXTURE_WRAP_T, GL_MIRROR_CLAMP_TO_EDGE_EXT),
        lambda: P(T, gl.GL_TEXTURE_WRAP_R, gl.GL_LINEAR),
        lambda: pf(T, gl.GL_TEXTURE_WRAP_R, float(gl.GL_CLAMP_TO_EDGE) + 0.75),
        lambda: P(T, gl.GL_TEXTURE_BASE_LEVEL, -1), lambda: P(T, gl.GL_TEXTURE_BASE_LEVEL, 2),
        lambda: P(T, gl.GL_TEXTURE_MAX_LEVEL, -1), lambda: pf(T, gl.GL_TEXTURE_MAX_LEVEL, 7.9),
        lambda: pf(T, gl.GL_TEXTURE_MAX_LEVEL, 3e9),
        lambda: P(T, gl.GL_GENERATE_MIPMAP, 5), lambda: pf(T, gl.GL_TEXTURE_PRIORITY, 1.5),
        lambda: P(T, gl.GL_TEXTURE_MIN_LOD, -3), lambda: pf(T, gl.GL_TEXTURE_MAX_LOD, 2.5),
        lambda: pf(T, gl.GL_TEXTURE_LOD_BIAS, -1.5), lambda: pf(T, gl.GL_TEXTURE_LOD_BIAS, 100.0),
        lambda: P(T, gl.GL_TEXTURE_BORDER_COLOR, 1), lambda: pf(T, gl.GL_TEXTURE_BORDER_COLOR, 1.0),
        lambda: pfv(T, gl.GL_TEXTURE_BORDER_COLOR, [2.0, -1.0, 0.25, NAN]),
        lambda: P(T, gl.GL_TEXTURE_RESIDENT, 1),
        lambda: P(T, gl.GL_TEXTURE_COMPARE_MODE, gl.GL_COMPARE_R_TO_TEXTURE),
        lambda: P(T, gl.GL_TEXTURE_COMPARE_FUNC, gl.GL_GEQUAL),
        lambda: P(T, gl.GL_TEXTURE_COMPARE_FUNC, gl.GL_REPLACE),
        lambda: P(T, gl.GL_DEPTH_TEXTURE_MODE, gl.GL_INTENSITY),
        lambda: P(T, gl.GL_DEPTH_TEXTURE_MODE, gl.GL_RGB),
        lambda: piv(T, gl.GL_TEXTURE_MIN_LOD, [7]),
        lambda: piv(T, gl.GL_TEXTURE_PRIORITY, [0]),
    ]


_PARAMETER_PNAMES = ("TEXTURE_MIN_FILTER", "TEXTURE_MAG_FILTER", "TEXTURE_WRAP_S", "TEXTURE_WRAP_T",
                     "TEXTURE_WRAP_R", "TEXTURE_BASE_LEVEL", "TEXTURE_MAX_LEVEL", "GENERATE_MIPMAP",
                     "TEXTURE_PRIORITY", "TEXTURE_MIN_LOD", "TEXTURE_MAX_LOD", "TEXTURE_LOD_BIAS",
                     "TEXTURE_BORDER_COLOR", "TEXTURE_RESIDENT", "TEXTURE_COMPARE_MODE",
                     "TEXTURE_COMPARE_FUNC", "DEPTH_TEXTURE_MODE")


def _read_parameters(gl, target):
    for name in _PARAMETER_PNAMES:
        gl.glGetTexParameteriv(target, getattr(gl, "GL_" + name))
        gl.glGetTexParameterfv(target, getattr(gl, "GL_" + name))
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def ts_parameters(gl, glu, glut):
    """glTexParameter{i,f}[v] of every 1.x pname with good and bad values (targets, filters, the wraps Mesa takes, levels < 0, the non-scalar border colour in scalar forms, clamped priorities), the defaults and the results read back in both forms (rounded LODs, the border colour clamped on query, INT_TO_FLOAT border colours), on the 2D, 3D and cube map targets and the default object; glGetTexParameter's errors."""
    _setup(gl)
    _read_parameters(gl, gl.GL_TEXTURE_2D)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    _checked(gl, *_parameter_calls(gl, gl.GL_TEXTURE_2D))
    _read_parameters(gl, gl.GL_TEXTURE_2D)
    gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, 2)
    _checked(gl, *_parameter_calls(gl, gl.GL_TEXTURE_CUBE_MAP)[20:])
    _read_parameters(gl, gl.GL_TEXTURE_CUBE_MAP)
    gl.glTexParameteriv(gl.GL_TEXTURE_3D, gl.GL_TEXTURE_BORDER_COLOR, [2147483647, -2147483647, 1073741824, 0])
    gl.glTexParameterfv(gl.GL_TEXTURE_3D, gl.GL_TEXTURE_MIN_FILTER, [float(gl.GL_LINEAR)])
    gl.glTexParameterf(gl.GL_TEXTURE_3D, gl.GL_TEXTURE_MIN_LOD, -2.5)
    gl.glTexParameterf(gl.GL_TEXTURE_3D, gl.GL_TEXTURE_MAX_LOD, 0.5)
    gl.glTexParameterf(gl.GL_TEXTURE_3D, gl.GL_TEXTURE_PRIORITY, 0.3)
    gl.glGetError()
    _read_parameters(gl, gl.GL_TEXTURE_3D)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 0)
    _read_parameters(gl, gl.GL_TEXTURE_2D)
    _checked(gl, lambda: gl.glGetTexParameteriv(gl.GL_PROXY_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER),
             lambda: gl.glGetTexParameteriv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_MIN_FILTER),
             lambda: gl.glGetTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WIDTH))
    _mark(gl)


_ENV_PNAMES = ("TEXTURE_ENV_MODE", "TEXTURE_ENV_COLOR", "COMBINE_RGB", "COMBINE_ALPHA",
               "SOURCE0_RGB", "SOURCE1_RGB", "SOURCE2_RGB", "SOURCE0_ALPHA", "SOURCE1_ALPHA",
               "SOURCE2_ALPHA", "OPERAND0_RGB", "OPERAND1_RGB", "OPERAND2_RGB", "OPERAND0_ALPHA",
               "OPERAND1_ALPHA", "OPERAND2_ALPHA", "RGB_SCALE", "ALPHA_SCALE")


def _read_env(gl):
    for name in _ENV_PNAMES:
        gl.glGetTexEnviv(gl.GL_TEXTURE_ENV, getattr(gl, "GL_" + name))
        gl.glGetTexEnvfv(gl.GL_TEXTURE_ENV, getattr(gl, "GL_" + name))
    gl.glGetTexEnvfv(gl.GL_TEXTURE_FILTER_CONTROL, gl.GL_TEXTURE_LOD_BIAS)
    gl.glGetTexEnviv(gl.GL_TEXTURE_FILTER_CONTROL, gl.GL_TEXTURE_LOD_BIAS)
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def ts_environment(gl, glu, glut):
    """glTexEnv{i,f}[v] and glGetTexEnv{i,f}v: every GL_TEXTURE_ENV pname with good and bad values (modes, combine functions with DOT3 only for RGB and ATI's combine3 modes, sources incl. GL_TEXTUREn crossbar, GL_ZERO and GL_ONE, operands with colour operands only for RGB, scales 1/2/4 only), the colour clamped when read and as INT_TO_FLOAT from integers, GL_TEXTURE_FILTER_CONTROL's LOD bias, GL_POINT_SPRITE's GL_COORD_REPLACE; per unit, and ignored past the eighth unit."""
    _setup(gl)
    _read_env(gl)
    E, TE = gl.glTexEnvi, gl.GL_TEXTURE_ENV
    _checked(gl,
             lambda: E(TE, gl.GL_TEXTURE_ENV_MODE, gl.GL_DECAL), lambda: E(TE, gl.GL_TEXTURE_ENV_MODE, gl.GL_COMBINE),
             lambda: E(TE, gl.GL_TEXTURE_ENV_MODE, gl.GL_SUBTRACT), lambda: E(0x1234, gl.GL_TEXTURE_ENV_MODE, gl.GL_ADD),
             lambda: E(TE, 0x1234, gl.GL_ADD),
             lambda: E(TE, gl.GL_COMBINE_RGB, gl.GL_DOT3_RGBA), lambda: E(TE, gl.GL_COMBINE_ALPHA, gl.GL_DOT3_RGB),
             lambda: E(TE, gl.GL_COMBINE_ALPHA, gl.GL_SUBTRACT), lambda: E(TE, gl.GL_COMBINE_ALPHA, GL_MODULATE_ADD_ATI),
             lambda: E(TE, gl.GL_COMBINE_RGB, gl.GL_DECAL),
             lambda: E(TE, gl.GL_SOURCE0_RGB, gl.GL_TEXTURE3), lambda: E(TE, gl.GL_SOURCE1_RGB, gl.GL_TEXTURE8),
             lambda: E(TE, gl.GL_SOURCE2_RGB, gl.GL_ZERO), lambda: E(TE, gl.GL_SOURCE0_ALPHA, gl.GL_ONE),
             lambda: E(TE, gl.GL_SOURCE1_ALPHA, gl.GL_PRIMARY_COLOR), lambda: E(TE, gl.GL_SOURCE2_ALPHA, gl.GL_SRC_COLOR),
             lambda: E(TE, gl.GL_OPERAND0_RGB, gl.GL_ONE_MINUS_SRC_ALPHA), lambda: E(TE, gl.GL_OPERAND1_RGB, gl.GL_ZERO),
             lambda: E(TE, gl.GL_OPERAND2_ALPHA, gl.GL_SRC_COLOR),
             lambda: E(TE, gl.GL_OPERAND1_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA),
             lambda: gl.glTexEnvf(TE, gl.GL_RGB_SCALE, 2.0), lambda: gl.glTexEnvf(TE, gl.GL_ALPHA_SCALE, 3.0),
             lambda: gl.glTexEnvf(TE, gl.GL_ALPHA_SCALE, 4.0), lambda: E(TE, gl.GL_RGB_SCALE, 0),
             lambda: gl.glTexEnvfv(TE, gl.GL_TEXTURE_ENV_COLOR, [2.0, -0.5, 0.25, 0.75]))
    _read_env(gl)
    _checked(gl,
             lambda: gl.glTexEnviv(TE, gl.GL_TEXTURE_ENV_COLOR, [2147483647, 0, 1073741824, -5]),
             lambda: gl.glTexEnvf(TE, gl.GL_TEXTURE_ENV_COLOR, 0.5),
             lambda: gl.glTexEnvf(TE, gl.GL_TEXTURE_ENV_MODE, float(gl.GL_ADD) + 0.5),
             lambda: gl.glTexEnvf(gl.GL_TEXTURE_FILTER_CONTROL, gl.GL_TEXTURE_LOD_BIAS, -2.75),
             lambda: gl.glTexEnvf(gl.GL_TEXTURE_FILTER_CONTROL, gl.GL_TEXTURE_ENV_MODE, 1.0),
             lambda: gl.glGetTexEnviv(gl.GL_TEXTURE_FILTER_CONTROL, gl.GL_TEXTURE_ENV_MODE),
             lambda: gl.glGetTexEnviv(0x1234, gl.GL_TEXTURE_ENV_MODE),
             lambda: gl.glGetTexEnviv(TE, gl.GL_TEXTURE_LOD_BIAS),
             lambda: gl.glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, 1),
             lambda: gl.glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, 2),
             lambda: gl.glTexEnvi(GL_POINT_SPRITE, gl.GL_TEXTURE_ENV_MODE, 1))
    _read_env(gl)
    gl.glActiveTexture(gl.GL_TEXTURE6)
    gl.glTexEnvi(TE, gl.GL_TEXTURE_ENV_MODE, gl.GL_BLEND)
    _read_env(gl)
    gl.glActiveTexture(gl.GL_TEXTURE12)
    _checked(gl, lambda: E(TE, gl.GL_TEXTURE_ENV_MODE, gl.GL_DECAL), lambda: E(TE, gl.GL_TEXTURE_ENV_MODE, 0x1234),
             lambda: gl.glTexEnvf(gl.GL_TEXTURE_FILTER_CONTROL, gl.GL_TEXTURE_LOD_BIAS, 1.5),
             lambda: gl.glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, 1))
    _read_env(gl)
    gl.glActiveTexture(gl.GL_TEXTURE0)
    _read_env(gl)
    _mark(gl)


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def ts_texgen(gl, glu, glut):
    """glTexGen{i,f,d}[v] and glGetTexGen{i,f,d}v: the modes each coordinate takes (SPHERE_MAP only S and T, NORMAL_MAP and REFLECTION_MAP not Q), bad coordinates and pnames, object planes as given, eye planes transformed by the modelview's inverse at the call (a rotation and scale, a singular matrix), the defaults, per unit; GL_INVALID_OPERATION past the eighth unit."""
    _setup(gl)
    for coord in (gl.GL_S, gl.GL_T, gl.GL_R, gl.GL_Q):
        gl.glGetTexGeniv(coord, gl.GL_TEXTURE_GEN_MODE)
        gl.glGetTexGenfv(coord, gl.GL_OBJECT_PLANE)
        gl.glGetTexGendv(coord, gl.GL_EYE_PLANE)
    G = gl.glTexGeni
    calls = []
    for coord in (gl.GL_S, gl.GL_T, gl.GL_R, gl.GL_Q):
        for mode in (gl.GL_SPHERE_MAP, gl.GL_NORMAL_MAP, gl.GL_REFLECTION_MAP, gl.GL_OBJECT_LINEAR,
                     gl.GL_EYE_LINEAR, gl.GL_LINEAR):
            calls.append((lambda c, m: lambda: G(c, gl.GL_TEXTURE_GEN_MODE, m))(coord, mode))
            calls.append((lambda c: lambda: gl.glGetTexGeniv(c, gl.GL_TEXTURE_GEN_MODE))(coord))
    _checked(gl, *calls,
             lambda: G(0x1234, gl.GL_TEXTURE_GEN_MODE, gl.GL_EYE_LINEAR),
             lambda: G(gl.GL_S, 0x1234, gl.GL_EYE_LINEAR),
             lambda: gl.glTexGenf(gl.GL_T, gl.GL_TEXTURE_GEN_MODE, float(gl.GL_OBJECT_LINEAR)),
             lambda: gl.glTexGend(gl.GL_R, gl.GL_TEXTURE_GEN_MODE, float(gl.GL_NORMAL_MAP)),
             lambda: gl.glTexGenfv(gl.GL_S, gl.GL_OBJECT_PLANE, [1.5, -2.0, 0.25, 3.0]),
             lambda: gl.glTexGeniv(gl.GL_T, gl.GL_OBJECT_PLANE, [1, -2, 3, 2147483647]),
             lambda: gl.glTexGendv(gl.GL_Q, gl.GL_OBJECT_PLANE, [0.1, 0.2, 0.3, 1e40]),
             lambda: gl.glGetTexGenfv(0x1234, gl.GL_OBJECT_PLANE),
             lambda: gl.glGetTexGenfv(gl.GL_S, gl.GL_TEXTURE_ENV_MODE))
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glPushMatrix()
    gl.glLoadIdentity()
    gl.glRotatef(30.0, 1.0, 2.0, 3.0)
    gl.glScalef(2.0, 0.5, 1.0)
    gl.glTranslatef(0.5, -1.0, 2.0)
    gl.glTexGenfv(gl.GL_S, gl.GL_EYE_PLANE, [1.0, 0.5, -0.25, 2.0])
    gl.glTexGendv(gl.GL_R, gl.GL_EYE_PLANE, [0.3, -0.7, 0.1, 0.0])
    gl.glLoadIdentity()
    gl.glScalef(0.0, 1.0, 1.0)                          # singular: Mesa's inverse falls back
    gl.glTexGenfv(gl.GL_T, gl.GL_EYE_PLANE, [1.0, 2.0, 3.0, 4.0])
    gl.glPopMatrix()
    gl.glActiveTexture(gl.GL_TEXTURE3)
    gl.glTexGenfv(gl.GL_Q, gl.GL_EYE_PLANE, [4.0, 3.0, 2.0, 1.0])
    gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP)
    gl.glGetError()
    for unit in (0, 3):
        gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
        for coord in (gl.GL_S, gl.GL_T, gl.GL_R, gl.GL_Q):
            gl.glGetTexGeniv(coord, gl.GL_TEXTURE_GEN_MODE)
            gl.glGetTexGenfv(coord, gl.GL_TEXTURE_GEN_MODE)
            gl.glGetTexGenfv(coord, gl.GL_OBJECT_PLANE)
            gl.glGetTexGeniv(coord, gl.GL_OBJECT_PLANE)
            gl.glGetTexGenfv(coord, gl.GL_EYE_PLANE)
            gl.glGetTexGendv(coord, gl.GL_EYE_PLANE)
    gl.glGetError()
    gl.glActiveTexture(gl.GL_TEXTURE8)
    _checked(gl, lambda: G(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_EYE_LINEAR),
             lambda: G(0x1234, gl.GL_TEXTURE_GEN_MODE, gl.GL_EYE_LINEAR),
             lambda: gl.glGetTexGeniv(gl.GL_S, gl.GL_TEXTURE_GEN_MODE))
    _mark(gl)


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def ts_attrib(gl, glu, glut):
    """glPushAttrib(GL_TEXTURE_BIT) / glPopAttrib restoring the active unit, every unit's enables, environment, texgen and bindings, and the bound objects' parameters (not their images), a texture deleted while pushed; GL_ENABLE_BIT restoring texture enables of every unit; glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT) keeping the client-active unit."""
    _setup(gl)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _rgba(2, 2))
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
    gl.glActiveTexture(gl.GL_TEXTURE2)
    gl.glBindTexture(gl.GL_TEXTURE_3D, 2)
    gl.glEnable(gl.GL_TEXTURE_3D)
    gl.glEnable(gl.GL_TEXTURE_GEN_T)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_ADD)
    gl.glPushAttrib(gl.GL_TEXTURE_BIT)
    gl.glActiveTexture(gl.GL_TEXTURE0)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S, gl.GL_CLAMP)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 4, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _rgba(4, 4))
    gl.glBindTexture(gl.GL_TEXTURE_2D, 3)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP)
    gl.glActiveTexture(gl.GL_TEXTURE2)
    gl.glDisable(gl.GL_TEXTURE_3D)
    gl.glDeleteTextures([2])
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_DECAL)
    gl.glActiveTexture(gl.GL_TEXTURE5)
    gl.glBindTexture(gl.GL_TEXTURE_1D, 4)
    gl.glPopAttrib()
    gl.glGetError()
    gl.glGetIntegerv(gl.GL_ACTIVE_TEXTURE)
    for unit in (0, 2, 5):
        gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
        _get_all(gl, gl.GL_TEXTURE_BINDING_1D, gl.GL_TEXTURE_BINDING_2D, gl.GL_TEXTURE_BINDING_3D,
                 gl.GL_TEXTURE_2D, gl.GL_TEXTURE_3D, gl.GL_TEXTURE_GEN_T)
        gl.glGetTexEnviv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE)
        gl.glGetTexGeniv(gl.GL_S, gl.GL_TEXTURE_GEN_MODE)
        gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER)
        gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S)
        gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0, gl.GL_TEXTURE_WIDTH)
    gl.glGetError()
    gl.glIsTexture(2)
    gl.glActiveTexture(gl.GL_TEXTURE1)
    gl.glEnable(gl.GL_TEXTURE_1D)
    gl.glPushAttrib(gl.GL_ENABLE_BIT)
    gl.glDisable(gl.GL_TEXTURE_1D)
    gl.glActiveTexture(gl.GL_TEXTURE4)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glEnable(gl.GL_TEXTURE_GEN_R)
    gl.glPopAttrib()
    gl.glGetIntegerv(gl.GL_ACTIVE_TEXTURE)
    for unit in (1, 4):
        gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
        gl.glIsEnabled(gl.GL_TEXTURE_1D)
        gl.glIsEnabled(gl.GL_TEXTURE_2D)
        gl.glIsEnabled(gl.GL_TEXTURE_GEN_R)
    gl.glClientActiveTexture(gl.GL_TEXTURE3)
    gl.glPushClientAttrib(gl.GL_CLIENT_VERTEX_ARRAY_BIT)
    gl.glClientActiveTexture(gl.GL_TEXTURE6)
    gl.glPopClientAttrib()
    gl.glGetIntegerv(gl.GL_CLIENT_ACTIVE_TEXTURE)
    gl.glGetError()
    _mark(gl)


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def ts_get_tex_image(gl, glu, glut):
    """glGetTexImage in PyOpenGL's shapes (bytes for GL_UNSIGNED_BYTE) for 1D, 2D, 3D and cube-face images of RGBA, RGB, luminance, intensity, luminance-alpha and alpha textures, read as every colour format (luminance is the red channel, Mesa's rebase gives L, 0, 0) and several types (packed ones too), the pack alignment PyOpenGL resets, without pixel transfer; errors for targets, levels, formats and depth from a colour texture; missing levels."""
    _setup(gl)
    src = _rgba(3, 2, seed=5)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    for internal in (gl.GL_RGBA, gl.GL_RGB, gl.GL_LUMINANCE, gl.GL_INTENSITY, gl.GL_LUMINANCE_ALPHA,
                     gl.GL_ALPHA, gl.GL_RGBA4):
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, internal, 3, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, src)
        for fmt in (gl.GL_RGBA, gl.GL_RGB, gl.GL_BGRA, gl.GL_LUMINANCE, gl.GL_LUMINANCE_ALPHA,
                    gl.GL_ALPHA, gl.GL_GREEN):
            gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, fmt, gl.GL_UNSIGNED_BYTE)
        gl.glGetError()
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 3, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, src)
    for fmt, typ in ((gl.GL_RGBA, gl.GL_FLOAT), (gl.GL_RGB, gl.GL_UNSIGNED_SHORT), (gl.GL_RGBA, gl.GL_BYTE),
                     (gl.GL_BGR, gl.GL_INT), (gl.GL_RGB, gl.GL_UNSIGNED_SHORT_5_6_5),
                     (gl.GL_BGRA, gl.GL_UNSIGNED_INT_8_8_8_8_REV), (gl.GL_RGBA, gl.GL_UNSIGNED_SHORT_4_4_4_4),
                     (gl.GL_LUMINANCE, gl.GL_FLOAT), (gl.GL_RED, gl.GL_UNSIGNED_INT)):
        gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, fmt, typ)
    gl.glGetError()
    gl.glPixelTransferf(gl.GL_RED_SCALE, 0.5)
    gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_FLOAT)
    gl.glPixelTransferf(gl.GL_RED_SCALE, 1.0)
    # PyOpenGL sets the pack alignment to 1 before reading (pack skips or a row length would
    # make Mesa write past PyOpenGL's array, so none is set here)
    gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 8)
    gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE)
    gl.glGetIntegerv(gl.GL_PACK_ALIGNMENT)
    gl.glGetError()
    _checked(gl,
             lambda: gl.glGetTexImage(gl.GL_TEXTURE_2D, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE),
             lambda: gl.glGetTexImage(gl.GL_TEXTURE_2D, -1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE),
             lambda: gl.glGetTexImage(gl.GL_TEXTURE_2D, 15, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE),
             lambda: gl.glGetTexImage(gl.GL_PROXY_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE),
             lambda: gl.glGetTexImage(gl.GL_TEXTURE_CUBE_MAP, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE),
             lambda: gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_DEPTH_COMPONENT, gl.GL_UNSIGNED_BYTE),
             lambda: gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE),
             lambda: gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_COLOR_INDEX, gl.GL_UNSIGNED_BYTE),
             lambda: gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_SHORT_5_6_5),
             lambda: gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_DOUBLE),
             lambda: gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, 0x1234, gl.GL_UNSIGNED_BYTE),
             lambda: gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 0x1234))
    gl.glBindTexture(gl.GL_TEXTURE_1D, 2)
    gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGB, 5, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _rgba(5, seed=2))
    gl.glGetTexImage(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    gl.glGetTexImage(gl.GL_TEXTURE_1D, 0, gl.GL_RGB, gl.GL_FLOAT)
    gl.glBindTexture(gl.GL_TEXTURE_3D, 3)
    gl.glTexImage3D(gl.GL_TEXTURE_3D, 0, gl.GL_LUMINANCE_ALPHA, 2, 3, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    _rgba(2, 3, 2, seed=3))
    gl.glGetTexImage(gl.GL_TEXTURE_3D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    gl.glGetTexImage(gl.GL_TEXTURE_3D, 0, gl.GL_LUMINANCE_ALPHA, gl.GL_FLOAT)
    gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, 4)
    gl.glTexImage2D(gl.GL_TEXTURE_CUBE_MAP_NEGATIVE_X, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    _rgba(2, 2, seed=4))
    gl.glGetTexImage(gl.GL_TEXTURE_CUBE_MAP_NEGATIVE_X, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    gl.glGetTexImage(gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    gl.glGetError()
    _mark(gl)


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def ts_subimage_and_copy_contents(gl, glu, glut):
    """What glTexSubImage2D/1D/3D and glCopyTexImage2D/glCopyTexSubImage2D store, read back with glGetTexImage: sub-rectangles with unpack row length and skips, a copy of the framebuffer into RGB, luminance and small sized formats (llvmpipe's copy truncates to 5-bit channels), a copy with a border, a copy reaching outside the window, a 3D slice copied."""
    _setup(gl)
    rectangle(gl, gl.GL_QUADS, 0, 0, 8, 8, (1.0, 0.5, 0.25))
    rectangle(gl, gl.GL_QUADS, 8, 0, 16, 8, (0.2, 0.9, 0.6))
    rectangle(gl, gl.GL_QUADS, 0, 8, 8, 16, (0.0, 0.3, 1.0))
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 4, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _rgba(4, 4))
    gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, 5)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 1)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_ROWS, 1)
    gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 1, 2, 3, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _rgba(5, 4, seed=9))
    gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, 0)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 0)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_ROWS, 0)
    gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 0, 0, 2, 1, gl.GL_LUMINANCE, gl.GL_FLOAT, [0.25, 0.75])
    gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    gl.glCopyTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 6, 6, 4, 4, 0)
    gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    # (with pixel transfer on, llvmpipe's copy fallback garbles rows past the first: not compared)
    gl.glCopyTexImage2D(gl.GL_TEXTURE_2D, 1, gl.GL_LUMINANCE, 6, 6, 4, 3, 0)
    gl.glGetTexImage(gl.GL_TEXTURE_2D, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    for internal in (gl.GL_RGB5_A1, gl.GL_RGB5, gl.GL_RGBA4, gl.GL_RGB10_A2, gl.GL_LUMINANCE6_ALPHA2):
        gl.glCopyTexImage2D(gl.GL_TEXTURE_2D, 3, internal, 4, 5, 7, 6, 0)
        gl.glGetTexImage(gl.GL_TEXTURE_2D, 3, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    gl.glCopyTexSubImage2D(gl.GL_TEXTURE_2D, 3, 1, 1, 8, 8, 3, 3)
    gl.glGetTexImage(gl.GL_TEXTURE_2D, 3, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    gl.glCopyTexImage2D(gl.GL_TEXTURE_2D, 2, gl.GL_RGBA, 5, 5, 6, 6, 1)
    _levels(gl, gl.GL_TEXTURE_2D, 2, (gl.GL_TEXTURE_WIDTH, gl.GL_TEXTURE_HEIGHT, gl.GL_TEXTURE_BORDER))
    gl.glGetTexImage(gl.GL_TEXTURE_2D, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    gl.glCopyTexSubImage2D(gl.GL_TEXTURE_2D, 0, 1, 1, 7, 7, 2, 2)
    gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    gl.glCopyTexSubImage2D(gl.GL_TEXTURE_2D, 0, 0, 0, 14, 14, 4, 4)
    gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    gl.glBindTexture(gl.GL_TEXTURE_1D, 2)
    gl.glCopyTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, 4, 7, 8, 0)
    gl.glTexSubImage1D(gl.GL_TEXTURE_1D, 0, 2, 2, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, [255, 0, 0, 0, 255, 0])
    gl.glCopyTexSubImage1D(gl.GL_TEXTURE_1D, 0, 5, 1, 9, 2)
    gl.glGetTexImage(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    gl.glBindTexture(gl.GL_TEXTURE_3D, 3)
    gl.glTexImage3D(gl.GL_TEXTURE_3D, 0, gl.GL_RGBA, 2, 2, 3, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _rgba(2, 2, 3))
    gl.glTexSubImage3D(gl.GL_TEXTURE_3D, 0, 1, 0, 1, 1, 2, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _rgba(1, 2, 2, seed=7))
    gl.glCopyTexSubImage3D(gl.GL_TEXTURE_3D, 0, 0, 0, 2, 7, 7, 2, 2)
    gl.glGetTexImage(gl.GL_TEXTURE_3D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    gl.glGetError()
    _mark(gl)
