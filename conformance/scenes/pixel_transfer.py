"""glPixelMap and pixel transfer on the way in and out: the maps set and read back in every form
with Mesa's errors, glReadPixels through GL_MAP_COLOR and GL_MAP_STENCIL, and texture uploads
through scales, biases, colour maps and colour-index maps (read back with glGetTexImage).

Every bad call is followed by glGetError, so each error is compared on its own. The pictures are
the read-back sources; the uploads are compared through glGetTexImage (sampling is the texture
scenes' part).
"""
from __future__ import annotations

import numpy as np

from . import scene
from .common import ramp_rectangle, rectangle, setup_window

FEATURE = "pixel_transfer"
SIZE = 16
MAPS = ("GL_PIXEL_MAP_I_TO_I", "GL_PIXEL_MAP_S_TO_S", "GL_PIXEL_MAP_I_TO_R", "GL_PIXEL_MAP_I_TO_G",
        "GL_PIXEL_MAP_I_TO_B", "GL_PIXEL_MAP_I_TO_A", "GL_PIXEL_MAP_R_TO_R", "GL_PIXEL_MAP_G_TO_G",
        "GL_PIXEL_MAP_B_TO_B", "GL_PIXEL_MAP_A_TO_A")


def _read_maps(gl):
    """Every map in the three forms, and its size."""
    for name in MAPS:
        pname = getattr(gl, name)
        gl.glGetPixelMapfv(pname)
        gl.glGetPixelMapuiv(pname)
        gl.glGetPixelMapusv(pname)
        gl.glGetIntegerv(getattr(gl, name + "_SIZE"))
    gl.glGetError()


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def pixel_map_state(gl, glu, glut):
    """The ten maps set with glPixelMapfv (values outside [0, 1], halves), glPixelMapuiv and
    glPixelMapusv (the extremes and the middle) and read back as float, uint and ushort; the
    sizes; Mesa's errors: size 0 or 257, a size not a power of two for I_TO_* and S_TO_S (I_TO_I
    may have any), an unknown map (after the size check), inside glBegin/glEnd; glPopAttrib
    leaves the maps (no attribute group holds them)."""
    setup_window(gl, SIZE, SIZE, (0.0, 0.0, 0.2, 1.0))
    _read_maps(gl)
    values = np.array([-0.5, 0.25, 1.5, 7.6, 0.5, 2.5, -2.5, 0.999], dtype=np.float32)
    for k, name in enumerate(MAPS):
        gl.glPixelMapfv(getattr(gl, name), 8 if k < 6 else 3 + k, values if k < 6 else np.linspace(-0.2, 1.2, 3 + k).astype(np.float32))
        gl.glGetError()
    _read_maps(gl)
    for name in ("GL_PIXEL_MAP_I_TO_I", "GL_PIXEL_MAP_S_TO_S", "GL_PIXEL_MAP_R_TO_R", "GL_PIXEL_MAP_I_TO_B"):
        gl.glPixelMapuiv(getattr(gl, name), 4, np.array([0xFFFFFFFF, 0x80000000, 1, 12345678], np.uint32))
        gl.glGetError()
    _read_maps(gl)
    for name in ("GL_PIXEL_MAP_I_TO_I", "GL_PIXEL_MAP_S_TO_S", "GL_PIXEL_MAP_G_TO_G", "GL_PIXEL_MAP_I_TO_A"):
        gl.glPixelMapusv(getattr(gl, name), 2, np.array([0xFFFF, 0x8000], np.uint16))
        gl.glGetError()
    _read_maps(gl)
    bad = [("GL_PIXEL_MAP_R_TO_R", 0), ("GL_PIXEL_MAP_R_TO_R", 257), ("GL_PIXEL_MAP_I_TO_R", 3),
           ("GL_PIXEL_MAP_S_TO_S", 6), ("GL_PIXEL_MAP_I_TO_I", 3), ("GL_PIXEL_MAP_B_TO_B", 256)]
    for name, size in bad:
        gl.glPixelMapfv(getattr(gl, name), size, np.zeros(300, np.float32))
        gl.glGetError()
    gl.glPixelMapfv(0x1234, 2, [0.5, 0.5])
    gl.glGetError()
    gl.glPixelMapfv(0x1234, 0, [0.5, 0.5])
    gl.glGetError()
    gl.glBegin(gl.GL_POINTS)
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_R_TO_R, 2, [0.5, 0.5])
    gl.glEnd()
    gl.glGetError()
    gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS)
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_A_TO_A, 2, [0.25, 0.75])
    gl.glPopAttrib()
    _read_maps(gl)
    rectangle(gl, gl.GL_QUADS, 2, 2, 10, 10, (1.0, 1.0, 1.0))


def _gradient(gl):
    setup_window(gl, SIZE, SIZE, (0.0, 0.0, 0.0, 1.0))
    ramp_rectangle(gl, 0.0, 0.0, SIZE, SIZE, (0.0, 0.1, 1.0), (1.0, 0.9, 0.0), along="x")


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def read_pixels_through_maps(gl, glu, glut):
    """glReadPixels of a gradient under GL_MAP_COLOR with maps of 2, 3, 5 and 256 entries (a
    ramp, an inverted ramp, steps, a curve; 3 entries put halves on the lookup), as
    UNSIGNED_BYTE, FLOAT and LUMINANCE, with a scale and bias before the maps; stencil through
    GL_MAP_STENCIL with an S_TO_S map (and an index offset)."""
    _gradient(gl)
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_R_TO_R, 2, [1.0, 0.0])
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_G_TO_G, 3, [0.2, 0.6, 0.9])
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_B_TO_B, 5, [0.0, 0.0, 0.5, 1.0, 1.0])
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_A_TO_A, 256, (np.linspace(0, 1, 256) ** 2).astype(np.float32))
    gl.glPixelTransferi(gl.GL_MAP_COLOR, 1)
    for fmt, type_ in (("GL_RGBA", "GL_UNSIGNED_BYTE"), ("GL_RGBA", "GL_FLOAT"),
                       ("GL_LUMINANCE", "GL_UNSIGNED_BYTE"), ("GL_BGRA", "GL_UNSIGNED_SHORT_4_4_4_4_REV")):
        gl.glReadPixels(0, 0, SIZE, 4, getattr(gl, fmt), getattr(gl, type_))
    gl.glPixelTransferf(gl.GL_RED_SCALE, 0.5)
    gl.glPixelTransferf(gl.GL_GREEN_BIAS, 0.25)
    gl.glReadPixels(0, 0, SIZE, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    gl.glPixelTransferi(gl.GL_MAP_COLOR, 0)
    gl.glClearStencil(5)
    gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_S_TO_S, 8, [7.0, 6.0, 5.0, 4.0, 3.0, 2.0, 1.0, 300.0])
    gl.glPixelTransferi(gl.GL_MAP_STENCIL, 1)
    gl.glReadPixels(0, 0, 4, 4, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE)
    gl.glPixelTransferi(gl.GL_INDEX_OFFSET, 2)
    gl.glReadPixels(0, 0, 4, 4, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE)
    gl.glGetError()


def _texture(gl):
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)


def _upload_and_read(gl, internal, fmt, type_, data, width=8, height=2):
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, internal, width, height, 0, fmt, type_, data)
    gl.glGetError()
    gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_FLOAT)
    gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0, gl.GL_TEXTURE_RED_SIZE)


INTERNALS = ("GL_RGBA8", "GL_RGBA", "GL_RGBA4", "GL_RGB5_A1", "GL_RGB10_A2", "GL_RGBA16", "GL_LUMINANCE",
             "GL_INTENSITY", "GL_LUMINANCE4_ALPHA4", "GL_R3_G3_B2", "GL_ALPHA")


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def texture_upload_transfer(gl, glu, glut):
    """Texture uploads of a byte ramp and of floats (past [0, 1], on rounding halves) into eleven
    internal formats, plain, then under colour scales and biases, then GL_MAP_COLOR: Mesa's float
    path and each format's packing (gallium's rounding), read back with glGetTexImage."""
    setup_window(gl, SIZE, SIZE, (0.0, 0.0, 0.2, 1.0))
    _texture(gl)
    ramp = (np.arange(64, dtype=np.int64) * 37 % 256).astype(np.uint8)
    floats = np.array([(k + 0.5) / 255.0 for k in range(0, 256, 4)], dtype=np.float32)
    floats[::7] = 1.25
    floats[3::9] = -0.25
    for stage in range(3):
        if stage == 1:
            gl.glPixelTransferf(gl.GL_RED_SCALE, 0.75)
            gl.glPixelTransferf(gl.GL_GREEN_BIAS, 0.125)
            gl.glPixelTransferf(gl.GL_BLUE_SCALE, 1.5)
            gl.glPixelTransferf(gl.GL_ALPHA_BIAS, -0.1)
        if stage == 2:
            gl.glPixelMapfv(gl.GL_PIXEL_MAP_R_TO_R, 4, [0.0, 0.9, 0.1, 1.0])
            gl.glPixelMapfv(gl.GL_PIXEL_MAP_G_TO_G, 3, [1.0, 0.5, 0.0])
            gl.glPixelMapfv(gl.GL_PIXEL_MAP_A_TO_A, 2, [0.3, 0.7])
            gl.glPixelTransferi(gl.GL_MAP_COLOR, 1)
        for name in INTERNALS:
            internal = getattr(gl, name)
            _upload_and_read(gl, internal, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, ramp)
            _upload_and_read(gl, internal, gl.GL_RGBA, gl.GL_FLOAT, floats)
            _upload_and_read(gl, internal, gl.GL_RGB, gl.GL_UNSIGNED_SHORT_5_6_5,
                             (np.arange(16, dtype=np.uint32) * 4099 % 65536).astype(np.uint16))
    rectangle(gl, gl.GL_QUADS, 2, 2, 10, 10, (1.0, 1.0, 1.0))


@scene(feature=FEATURE, width=SIZE, height=SIZE)
def texture_upload_color_index(gl, glu, glut):
    """GL_COLOR_INDEX images (bytes, shorts, floats and GL_BITMAP bits) uploaded into RGBA8,
    LUMINANCE and RGBA4 textures: each index shifted (left, then right) and offset, masked by the
    I_TO_* maps' sizes (4, 8, 16, 2) and looked up in them."""
    setup_window(gl, SIZE, SIZE, (0.0, 0.0, 0.2, 1.0))
    _texture(gl)
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_I_TO_R, 4, [0.0, 0.3, 0.6, 1.0])
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_I_TO_G, 8, np.linspace(1, 0, 8).astype(np.float32))
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_I_TO_B, 16, np.linspace(0, 1, 16).astype(np.float32) ** 3)
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_I_TO_A, 2, [0.2, 0.9])
    indices = np.arange(16, dtype=np.uint8) * 5
    for shift, offset in ((0, 0), (1, 3), (-2, 1)):
        gl.glPixelTransferi(gl.GL_INDEX_SHIFT, shift)
        gl.glPixelTransferi(gl.GL_INDEX_OFFSET, offset)
        for name in ("GL_RGBA8", "GL_LUMINANCE", "GL_RGBA4"):
            internal = getattr(gl, name)
            _upload_and_read(gl, internal, gl.GL_COLOR_INDEX, gl.GL_UNSIGNED_BYTE, indices)
            _upload_and_read(gl, internal, gl.GL_COLOR_INDEX, gl.GL_SHORT, indices.astype(np.int16) - 7)
            _upload_and_read(gl, internal, gl.GL_COLOR_INDEX, gl.GL_FLOAT, indices.astype(np.float32) * 0.7)
            _upload_and_read(gl, internal, gl.GL_COLOR_INDEX, gl.GL_BITMAP, bytes([0xA5, 0x3C]), 8, 2)
    rectangle(gl, gl.GL_QUADS, 2, 2, 10, 10, (1.0, 1.0, 1.0))
