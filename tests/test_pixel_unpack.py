"""Client images in (softrender/pixel_unpack.py): texture uploads against llvmpipe in the same
run (tools/probe_texstore.py, in a child process, as PyOpenGL on Mesa runs apart from
softrender's tests): every format and type under several pixel-store states, every internal
format of OpenGL 1.x stored and sampled, and the format/type errors of glTexImage2D and
glDrawPixels; and the unpacking rules themselves on small images."""
from __future__ import annotations

import ctypes
import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from softrender import constants as C
from softrender import pixel_unpack as pu

ROOT = Path(__file__).resolve().parent.parent


def test_uploads_identical_to_llvmpipe():
    done = subprocess.run([sys.executable, "tools/probe_texstore.py", "--quick"], cwd=ROOT,
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-2000:]
    assert done.stdout.count(" identical of ") == 8


def _state(**unpack):
    store = dict(swap_bytes=0, lsb_first=0, row_length=0, skip_rows=0, skip_pixels=0, alignment=4,
                 skip_images=0, image_height=0)
    store.update(unpack)
    transfer = SimpleNamespace(map_color=0, map_stencil=0, index_shift=0, index_offset=0,
                               red_scale=1.0, red_bias=0.0, green_scale=1.0, green_bias=0.0,
                               blue_scale=1.0, blue_bias=0.0, alpha_scale=1.0, alpha_bias=0.0,
                               depth_scale=1.0, depth_bias=0.0)
    return SimpleNamespace(unpack=SimpleNamespace(**store), pack=SimpleNamespace(**store),
                           pixel_transfer=transfer)


def test_rows_are_aligned_and_skipped():
    # 3 RGB pixels = 9 bytes a row, padded to 12 by the default alignment of 4
    data = bytes(range(40))
    rgba = pu.unpack_image(_state(), 3, 2, 1, C.GL_RGB, C.GL_UNSIGNED_BYTE, data)
    assert np.rint(rgba[0, 1, 0, :3] * 255).tolist() == [12, 13, 14]
    rgba = pu.unpack_image(_state(alignment=1, skip_pixels=1, skip_rows=1, row_length=4),
                           2, 1, 1, C.GL_RGB, C.GL_UNSIGNED_BYTE, data)
    assert np.rint(rgba[0, 0, :, :3] * 255).tolist() == [[15, 16, 17], [18, 19, 20]]


def test_short_data_is_a_clear_error_not_a_read_past_the_end():
    with pytest.raises(pu.ImageDataError, match="needs 16 bytes .* holds 15"):
        pu.unpack_image(_state(), 2, 2, 1, C.GL_RGBA, C.GL_UNSIGNED_BYTE, bytes(15))
    # the unpack state makes the image run past the data
    with pytest.raises(pu.ImageDataError):
        pu.unpack_image(_state(skip_rows=1), 2, 2, 1, C.GL_RGBA, C.GL_UNSIGNED_BYTE, bytes(16))
    with pytest.raises(pu.ImageDataError):
        pu.unpack_image(_state(), 4, 4, 1, C.GL_RGBA, C.GL_FLOAT, np.zeros(63, np.float32))


def test_data_forms_as_pyopengl_passes_them():
    expected = bytes([1, 2, 3, 4])
    for data in (expected, bytearray(expected), np.array([1, 2, 3, 4]), [[1, 2], [3, 4]], (1, 2, 3, 4),
                 (ctypes.c_ubyte * 4)(1, 2, 3, 4), np.array([1.7, 2.2, 3.9, 4.0])):
        assert pu.data_bytes(data, C.GL_UNSIGNED_BYTE) == expected
    assert pu.data_bytes(None, C.GL_FLOAT) is None
    with pytest.raises(TypeError):
        pu.data_bytes([0.5, 1.0], C.GL_UNSIGNED_BYTE)
    with pytest.raises(KeyError):
        pu.data_bytes(expected, 0x1234)
    state = _state(alignment=4)
    pu.pyopengl_pixels(state, 3, expected, C.GL_UNSIGNED_BYTE)
    assert state.pack.alignment == 1


def test_bitmap_bits_msb_first_and_lsb_first():
    data = bytes([0b10100000, 0, 0, 0])
    bits = pu.unpack_image(_state(), 3, 1, 1, C.GL_BITMAP, C.GL_BITMAP, data)
    assert bits[0, 0].tolist() == [1, 0, 1]
    bits = pu.unpack_image(_state(lsb_first=1), 3, 1, 1, C.GL_BITMAP, C.GL_BITMAP, bytes([0b101, 0, 0, 0]))
    assert bits[0, 0].tolist() == [1, 0, 1]


def test_swap_bytes_and_packed_fields():
    value = np.array([0xF800], dtype=np.uint16)          # 5_6_5: red full
    rgba = pu.unpack_image(_state(), 1, 1, 1, C.GL_RGB, C.GL_UNSIGNED_SHORT_5_6_5, value.tobytes())
    assert rgba[0, 0, 0].tolist() == [1.0, 0.0, 0.0, 1.0]
    swapped = value.byteswap().tobytes()
    rgba = pu.unpack_image(_state(swap_bytes=1), 1, 1, 1, C.GL_RGB, C.GL_UNSIGNED_SHORT_5_6_5, swapped)
    assert rgba[0, 0, 0].tolist() == [1.0, 0.0, 0.0, 1.0]


def test_unsized_formats_store_as_their_source_type():
    # llvmpipe keeps 16 bits of a GL_RGBA image given as GL_UNSIGNED_SHORT, 8 of a GL_RGBA8 one
    assert pu.texel_sizes(C.GL_RGBA, C.GL_RGBA, C.GL_UNSIGNED_SHORT)[C.GL_TEXTURE_RED_SIZE] == 16
    assert pu.texel_sizes(C.GL_RGBA8, C.GL_RGBA, C.GL_UNSIGNED_SHORT)[C.GL_TEXTURE_RED_SIZE] == 8
    assert pu.texel_sizes(C.GL_RGB, C.GL_RGB, C.GL_UNSIGNED_SHORT_5_6_5)[C.GL_TEXTURE_GREEN_SIZE] == 6
    assert pu.texel_sizes(C.GL_RGB, C.GL_RGB, C.GL_UNSIGNED_SHORT_5_6_5, True)[C.GL_TEXTURE_GREEN_SIZE] == 8


def test_texels_expand_by_base_format():
    rgba = pu.unpack_image(_state(), 1, 1, 1, C.GL_RGBA, C.GL_UNSIGNED_BYTE, bytes([10, 20, 30, 40]))
    expected = {C.GL_ALPHA: [0, 0, 0, 40], C.GL_LUMINANCE: [10, 10, 10, 255],
                C.GL_INTENSITY: [10, 10, 10, 10], C.GL_LUMINANCE_ALPHA: [10, 10, 10, 40],
                C.GL_RGB: [10, 20, 30, 255], C.GL_RGBA: [10, 20, 30, 40]}
    for internal, texel in expected.items():
        base, texels = pu.store_texels(internal, rgba)
        assert base == internal and texels[0, 0, 0].tolist() == texel
