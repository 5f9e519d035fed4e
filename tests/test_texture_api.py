"""The texture state API (softrender/gl_texture_calls.py) against PyOpenGL on Mesa llvmpipe, call by
call, where the conformance scenes (conformance/scenes/texture_state.py, which compare the GL
errors and the queried values) cannot look: the Python types, dtypes and shapes PyOpenGL returns,
the exceptions it raises before GL is called, and GLError with error checking on. Mesa runs in
child processes (this file as a script) through test_argument_handling.py's harness.

And what has no Mesa counterpart: a data array shorter than its image is a clear error (C would
read past it), a texture as large as Mesa allows takes no memory until written, and each setter
renews the derived state the pipeline reads (enabled_units).
"""
from __future__ import annotations

import json
import resource
import sys
from pathlib import Path

import numpy as np
import pytest

from test_argument_handling import (_Recorder, assert_same_outcomes, mesa_children, mesa_outcomes,
                                    softrender_outcomes)
from test_result_types import _describe as describe_type

ROOT = Path(__file__).resolve().parent.parent
W = H = 8


def returns(gl):
    """What the texture calls return, in PyOpenGL's types."""
    gl.glGenTextures(1)
    gl.glGenTextures(3)
    gl.glGenTextures(0)
    gl.glGenTextures(-1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    gl.glIsTexture(1)
    gl.glIsTexture(2)
    gl.glAreTexturesResident([1])
    gl.glAreTexturesResident([1, 2])
    gl.glAreTexturesResident(np.array([1, 7], np.uint32))
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(range(16)))
    gl.glGetTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_PRIORITY)
    gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER)
    gl.glGetTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR)
    gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR)
    gl.glGetTexParameterfv(gl.GL_TEXTURE_2D, 0x1234)
    gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0, gl.GL_TEXTURE_WIDTH)
    gl.glGetTexLevelParameterfv(gl.GL_TEXTURE_2D, 0, gl.GL_TEXTURE_HEIGHT)
    gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0, 0x1234)
    gl.glGetTexEnviv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE)
    gl.glGetTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR)
    gl.glGetTexEnvfv(gl.GL_TEXTURE_ENV, 0x1234)
    gl.glGetTexGeniv(gl.GL_S, gl.GL_TEXTURE_GEN_MODE)
    gl.glGetTexGendv(gl.GL_T, gl.GL_EYE_PLANE)
    gl.glGetTexGenfv(gl.GL_Q, gl.GL_OBJECT_PLANE)
    gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, gl.GL_FLOAT)
    gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_ALPHA, gl.GL_UNSIGNED_SHORT)
    gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_INT_8_8_8_8)
    gl.glGetTexImage(gl.GL_TEXTURE_2D, 3, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, 0x1234, gl.GL_UNSIGNED_BYTE)
    gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 0x1234)
    gl.glBindTexture(gl.GL_TEXTURE_1D, 2)
    gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGB, 3, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, bytes(range(9)))
    gl.glGetTexImage(gl.GL_TEXTURE_1D, 0, gl.GL_RGB, gl.GL_FLOAT)
    gl.glGetTexImage(gl.GL_TEXTURE_1D, 0, gl.GL_LUMINANCE, gl.GL_FLOAT)
    gl.glBindTexture(gl.GL_TEXTURE_3D, 3)
    gl.glTexImage3D(gl.GL_TEXTURE_3D, 0, gl.GL_RGBA, 2, 1, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(range(16)))
    gl.glGetTexImage(gl.GL_TEXTURE_3D, 0, gl.GL_RGBA, gl.GL_FLOAT)
    gl.glGetTexImage(gl.GL_TEXTURE_3D, 0, gl.GL_RED, gl.GL_UNSIGNED_BYTE)


def raising(gl):
    """Exceptions before GL (PyOpenGL's) and GL errors (GLError while error checking is on)."""
    data = bytes(64)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, 0x1234, data)
    gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, 2, 0, gl.GL_RGBA, 0x1234, data)
    gl.glTexImage3D(gl.GL_TEXTURE_3D, 0, gl.GL_RGBA, 2, 2, 2, 0, gl.GL_RGBA, 0x1234, data)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_DOUBLE, data)
    gl.glTexImage2D(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data)
    gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 0, 0, 1, 1, gl.GL_RGBA, 0x1234, data)
    gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 1, 1, 2, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_REPEAT)
    gl.glTexParameterf(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, 1.5)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, 1.5)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_RGB_SCALE, 3)
    gl.glTexGeni(gl.GL_Q, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP)
    gl.glActiveTexture(gl.GL_TEXTURE0 + 192)
    gl.glClientActiveTexture(gl.GL_TEXTURE8)
    gl.glBindTexture(gl.GL_TEXTURE_1D, 1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    gl.glBindTexture(gl.GL_TEXTURE_1D, 1)
    gl.glDeleteTextures(-1, [1])
    gl.glDeleteTextures([1, 2])
    gl.glPrioritizeTextures(1, [3], [0.5])
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 2)
    gl.glEnd()
    gl.glActiveTexture(gl.GL_TEXTURE9)
    gl.glEnable(gl.GL_TEXTURE_GEN_S)
    gl.glGetBooleanv(gl.GL_TEXTURE_GEN_S)
    gl.glGetFloatv(gl.GL_TEXTURE_MATRIX)


CASES = {f.__name__: f for f in (returns, raising)}


def _describe(value):
    """A call's result as test_result_types describes it (type, dtype, shape) and its values, so
    that bytes, numpy scalars and arrays of each dtype are told apart."""
    from conformance.trace import to_jsonable
    return [*describe_type(value), to_jsonable(value)]


class _TypedRecorder(_Recorder):
    """Records every call's result with its type (None: "ok")."""

    @staticmethod
    def describe(name, result):
        return "ok" if result is None else _describe(result)


@pytest.fixture(scope="module")
def mesa():
    return mesa_children(__file__)


@pytest.mark.parametrize("checking", (True, False), ids=("checking-on", "checking-off"))
@pytest.mark.parametrize("name", list(CASES))
def test_same_outcome_call_by_call(mesa, name, checking):
    expected = mesa[checking][name]
    got = softrender_outcomes(CASES[name], checking, _TypedRecorder)
    assert_same_outcomes(expected, got)


# ---------------------------------------------------------------------------------------------
# softrender alone

@pytest.fixture
def gl():
    import softrender
    from softrender import GL
    softrender.ERROR_CHECKING = True
    softrender.Context(W, H).make_current()
    return GL


def test_the_recorder_tells_types_apart():
    assert _describe(b"\x01") != _describe(np.array([1], np.uint8))
    assert _describe(np.uint32(1)) != _describe(1)
    assert _describe(np.zeros(2, np.float32)) != _describe(np.zeros(2, np.float64))


def test_short_data_is_a_clear_error_and_changes_nothing(gl):
    from softrender.pixel_unpack import ImageDataError
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    with pytest.raises(ImageDataError, match="glTexImage2D"):
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 4, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(63))
    assert gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0, gl.GL_TEXTURE_WIDTH) == 0
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_ROWS, 1)          # the unpack state moves the image past the data
    with pytest.raises(ImageDataError):
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 4, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(64))
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_ROWS, 0)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 4, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(64))
    with pytest.raises(ImageDataError, match="glTexSubImage2D"):
        gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 0, 0, 2, 2, gl.GL_RGBA, gl.GL_FLOAT, [0.5] * 15)


def test_the_largest_texture_takes_no_memory_until_written(gl):
    """16384 x 16384 RGBA and RGB (1 GiB each, which llvmpipe accepts) without data; RGBA16 of
    that size is GL_OUT_OF_MEMORY as in Mesa, never an allocation."""
    from softrender.errors import GL_OUT_OF_MEMORY, GLError
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 16384, 16384, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None)
    assert gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0, gl.GL_TEXTURE_WIDTH) == 16384
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 16384, 16384, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, None)
    assert gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0, gl.GL_TEXTURE_HEIGHT) == 16384
    with pytest.raises(GLError) as raised:
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA16, 16384, 16384, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None)
    assert raised.value.err == GL_OUT_OF_MEMORY
    grown_kib = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - before
    assert grown_kib < 64 * 1024


def test_an_image_without_data_takes_sub_images(gl):
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 3, 2, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, None)
    gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 1, 1, 1, 1, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, b"\x10\x20\x30")
    texels = np.frombuffer(gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE), np.uint8)
    expected = np.tile([0, 0, 0, 255], 6)
    expected[16:20] = [0x10, 0x20, 0x30, 255]
    assert texels.tolist() == expected.tolist()


def test_setters_renew_the_units_that_texture(gl):
    import softrender
    from softrender.state.texture import enabled_units
    state = softrender.current_context().state
    gl.glBindTexture(gl.GL_TEXTURE_2D, 5)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glEnable(gl.GL_TEXTURE_2D)
    assert enabled_units(state) == ()                        # no image yet: incomplete
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 2, 1, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, bytes(6))
    assert [u[0] for u in enabled_units(state)] == [0]
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR_MIPMAP_LINEAR)
    assert enabled_units(state) == ()                        # level 1 missing
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 1, gl.GL_RGB, 1, 1, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, bytes(3))
    assert [u[0] for u in enabled_units(state)] == [0]
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
    gl.glActiveTexture(gl.GL_TEXTURE3)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 5)
    gl.glEnable(gl.GL_TEXTURE_2D)
    assert [u[0] for u in enabled_units(state)] == [0, 3]
    gl.glDeleteTextures([5])                                 # both units fall back to texture 0
    assert enabled_units(state) == ()


def test_texture_matrix_is_the_active_units(gl):
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glActiveTexture(gl.GL_TEXTURE2)
    gl.glTranslatef(1.0, 2.0, 3.0)
    gl.glActiveTexture(gl.GL_TEXTURE0)
    assert gl.glGetFloatv(gl.GL_TEXTURE_MATRIX)[3].tolist() == [0, 0, 0, 1]
    gl.glActiveTexture(gl.GL_TEXTURE2)
    assert gl.glGetFloatv(gl.GL_TEXTURE_MATRIX)[3].tolist() == [1, 2, 3, 1]


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT))
    sys.stdout.write(json.dumps(mesa_outcomes(sys.argv[1] == "1", CASES, _TypedRecorder)) + "\n")
