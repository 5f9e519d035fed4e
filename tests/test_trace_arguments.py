"""Texture images in a trace: bytes, numpy arrays (any byte order) and nested lists are written to
a trace file and read back as the same data, so every engine is handed the image the scene gave."""
from __future__ import annotations

import numpy as np

from conformance.trace import load, record


def _upload_forms(gl, glu, glut):
    image = np.arange(2 * 3 * 4, dtype=np.uint8).reshape(2, 3, 4)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 3, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 3, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    image.tobytes())
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 3, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    image.tolist())
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 3, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_SHORT,
                    (image.astype(np.uint16) * 257 + 1).astype(">u2"))
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 3, 2, 0, gl.GL_RGBA, gl.GL_FLOAT,
                    (image / 255.0).astype(np.float32)[:, ::2])


def test_texture_image_forms_round_trip(tmp_path):
    recorded = record(_upload_forms, "forms", "textures", 8, 8)
    recorded.save(tmp_path / "forms.jsonl")
    calls = load(tmp_path / "forms.jsonl").calls
    image = np.arange(24, dtype=np.uint8).reshape(2, 3, 4)
    array, raw, nested, big_endian, strided = (args[-1] for _, args in calls)
    assert array.dtype == np.uint8 and array.shape == (2, 3, 4) and np.array_equal(array, image)
    assert raw == image.tobytes()
    assert nested == image.tolist()
    # the byte order survives: the same bytes as the big-endian array the scene gave
    assert big_endian.dtype.str == ">u2"
    assert big_endian.tobytes() == (image.astype(np.uint16) * 257 + 1).astype(">u2").tobytes()
    assert strided.dtype == np.float32 and strided.shape == (2, 2, 4)
    assert np.array_equal(strided, (image / 255.0).astype(np.float32)[:, ::2])
