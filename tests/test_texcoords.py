"""The vertex side of texturing: texture coordinates and the secondary colour.

Against llvmpipe (tools/probe_texcoords.py, in a child process: PyOpenGL on Mesa runs apart from
softrender's tests): every form of glTexCoord*, glMultiTexCoord* and glSecondaryColor* sets the
same current value with the same error; the first of them inside glBegin/glEnd cuts the
draw as Mesa's vbo does; unlit GL_COLOR_SUM draws the same pixels; texgen (every mode) and the texture matrix give the
texture coordinates Mesa's feedback mode returns, bit for bit, and lighting moves to eye space
with an eye-space texgen as Mesa's does. Here, without Mesa: how a batch records the
coordinates, the per-unit arrays, flat shading and the attribute stacks.
"""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import softrender
from softrender import GL
from softrender.pipeline import draw
from softrender.state.texture import TextureImage

ROOT = Path(__file__).resolve().parent.parent


def test_texture_coordinates_bit_identical_to_llvmpipe():
    done = subprocess.run([sys.executable, "tools/probe_texcoords.py", "--quick"], cwd=ROOT,
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-2000:]
    assert done.stdout.count(" identical of ") == 22


@pytest.fixture
def ctx():
    context = softrender.Context(16, 16).make_current()
    softrender.ERROR_CHECKING = True
    return context


def _texture_unit(ctx, index=0):
    """Unit `index` texturing with a complete 1x1 2D texture (set on the state directly)."""
    unit = ctx.state.textures.units[index]
    obj = unit.bound[GL.GL_TEXTURE_2D]
    obj.levels = [TextureImage(1, 1, 1, 0, GL.GL_RGBA, GL.GL_RGBA, np.full((1, 1, 1, 4), 255, np.uint8))]
    obj.min_filter = GL.GL_NEAREST
    unit.enabled.add(GL.GL_TEXTURE_2D)
    ctx.state.touch()
    return unit


@pytest.fixture
def drawn(monkeypatch):
    """The texture coordinates of each draw, as pipeline/texcoord.py gives them to draw.py."""
    seen = []
    original = draw.texture_coordinates

    def spy(*args):
        seen.append(original(*args))
        return seen[-1]
    monkeypatch.setattr(draw, "texture_coordinates", spy)
    return seen


def test_current_texture_coordinates_are_the_active_units(ctx):
    GL.glMultiTexCoord4f(GL.GL_TEXTURE2, 1.0, 2.0, 3.0, 4.0)
    GL.glTexCoord2f(5.0, 6.0)
    assert list(GL.glGetFloatv(GL.GL_CURRENT_TEXTURE_COORDS)) == [5.0, 6.0, 0.0, 1.0]
    GL.glActiveTexture(GL.GL_TEXTURE0 + 2)
    assert list(GL.glGetFloatv(GL.GL_CURRENT_TEXTURE_COORDS)) == [1.0, 2.0, 3.0, 4.0]


def test_batch_records_coordinates_only_where_they_change(ctx, drawn):
    _texture_unit(ctx)
    GL.glTexCoord2f(0.25, 0.5)        # before glBegin: a constant of the draw
    GL.glBegin(GL.GL_TRIANGLES)
    for x in (0.0, 0.5, 0.0):
        GL.glVertex2f(x, 0.0)
    GL.glEnd()
    assert not ctx.texcoords.get(0) or not ctx.texcoords[0].changes
    GL.glFinish()
    assert drawn[-1].tolist() == [[0.25, 0.5, 0.0, 1.0]] * 3
    GL.glBegin(GL.GL_TRIANGLES)
    for s in (0.0, 1.0, 2.0):
        GL.glTexCoord2f(s, -s)
        GL.glVertex2f(s / 4, 0.0)
    GL.glEnd()
    GL.glFinish()
    assert drawn[-1][:, :2].tolist() == [[0.0, 0.0], [1.0, -1.0], [2.0, -2.0]]


def test_untextured_batch_computes_no_coordinates(ctx, drawn):
    GL.glBegin(GL.GL_TRIANGLES)
    for s in (0.0, 1.0, 2.0):
        GL.glTexCoord2f(s, s)
        GL.glVertex2f(s / 4, 0.0)
    GL.glEnd()
    GL.glFinish()
    assert drawn == []


def test_first_texcoord_inside_begin_end_cuts_the_batch(ctx):
    GL.glBegin(GL.GL_QUADS)
    GL.glVertex2f(0.0, 0.0)
    GL.glTexCoord2f(1.0, 1.0)
    assert ctx.attribute_cuts == {0: 1}
    GL.glMultiTexCoord2f(GL.GL_TEXTURE1, 1.0, 1.0)
    GL.glTexCoord2f(2.0, 1.0)
    assert ctx.attribute_cuts == {0: 1, 1: 1}
    GL.glEnd()


def test_texture_coordinate_arrays_are_per_client_active_unit(ctx, drawn):
    _texture_unit(ctx, 0)
    _texture_unit(ctx, 1)
    textures = ctx.state.textures
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glVertexPointer(2, GL.GL_FLOAT, 0, np.zeros((3, 2), np.float32))
    GL.glClientActiveTexture(GL.GL_TEXTURE0 + 1)
    GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
    GL.glTexCoordPointer(3, GL.GL_SHORT, 0, np.arange(9, dtype=np.int16))
    assert GL.glIsEnabled(GL.GL_TEXTURE_COORD_ARRAY)
    assert GL.glGetIntegerv(GL.GL_TEXTURE_COORD_ARRAY_SIZE) == 3
    GL.glClientActiveTexture(GL.GL_TEXTURE0 + 0)
    assert not GL.glIsEnabled(GL.GL_TEXTURE_COORD_ARRAY)
    assert GL.glGetIntegerv(GL.GL_TEXTURE_COORD_ARRAY_SIZE) == 4
    GL.glMultiTexCoord2f(GL.GL_TEXTURE0, 7.0, 8.0)
    GL.glDrawArrays(GL.GL_TRIANGLES, 0, 3)
    assert drawn[-1][:, :4].tolist() == [[7.0, 8.0, 0.0, 1.0]] * 3
    assert drawn[-1][:, 4:].tolist() == [[0, 1, 2, 1], [3, 4, 5, 1], [6, 7, 8, 1]]
    GL.glDrawElements(GL.GL_TRIANGLES, 3, GL.GL_UNSIGNED_BYTE, bytes([2, 0, 1]))
    assert drawn[-1][:, 4:].tolist() == [[6, 7, 8, 1], [0, 1, 2, 1], [3, 4, 5, 1]]


def test_get_pointer_answers_the_client_active_units_array(ctx):
    data = np.zeros((4, 2), np.float32)
    GL.glClientActiveTexture(GL.GL_TEXTURE0 + 1)
    GL.glTexCoordPointer(2, GL.GL_FLOAT, 0, data)
    assert GL.glGetPointerv(GL.GL_TEXTURE_COORD_ARRAY_POINTER) is not None
    assert np.shares_memory(GL.glGetPointerv(GL.GL_TEXTURE_COORD_ARRAY_POINTER), data)
    GL.glClientActiveTexture(GL.GL_TEXTURE0 + 0)
    assert GL.glGetPointerv(GL.GL_TEXTURE_COORD_ARRAY_POINTER).value is None
    with pytest.raises(softrender.GLError):
        GL.glGetPointerv(GL.GL_TEXTURE_COORD_ARRAY)


def test_array_element_sets_each_units_coordinates(ctx):
    GL.glClientActiveTexture(GL.GL_TEXTURE0 + 3)
    GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
    GL.glTexCoordPointer(2, GL.GL_FLOAT, 0, np.array([[1, 2], [3, 4]], np.float32))
    GL.glArrayElement(1)
    assert ctx.state.textures.units[3].current_texcoord == (3.0, 4.0, 0.0, 1.0)
    assert ctx.state.textures.units[0].current_texcoord == (0.0, 0.0, 0.0, 1.0)


def test_pointer_errors(ctx):
    with pytest.raises(softrender.GLError) as error:
        GL.glTexCoordPointer(2, GL.GL_UNSIGNED_BYTE, 0, None)
    assert error.value.err == GL.GL_INVALID_ENUM
    with pytest.raises(softrender.GLError) as error:
        GL.glSecondaryColorPointer(2, GL.GL_FLOAT, 0, None)
    assert error.value.err == GL.GL_INVALID_VALUE


def test_attribute_stacks_save_every_units_coordinates_and_arrays(ctx):
    GL.glMultiTexCoord2f(GL.GL_TEXTURE5, 1.0, 2.0)
    GL.glPushAttrib(GL.GL_CURRENT_BIT)
    GL.glMultiTexCoord2f(GL.GL_TEXTURE5, 3.0, 4.0)
    GL.glPopAttrib()
    assert ctx.state.textures.units[5].current_texcoord == (1.0, 2.0, 0.0, 1.0)
    GL.glClientActiveTexture(GL.GL_TEXTURE0 + 2)
    GL.glPushClientAttrib(GL.GL_CLIENT_VERTEX_ARRAY_BIT)
    GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
    GL.glTexCoordPointer(1, GL.GL_FLOAT, 0, [1.0])
    GL.glClientActiveTexture(GL.GL_TEXTURE0 + 0)
    GL.glPopClientAttrib()
    assert ctx.state.textures.client_active == 2
    assert not GL.glIsEnabled(GL.GL_TEXTURE_COORD_ARRAY)
    assert GL.glGetIntegerv(GL.GL_TEXTURE_COORD_ARRAY_SIZE) == 4


def test_flat_shading_keeps_texture_coordinates_per_vertex():
    clip = win = np.zeros((3, 4), np.float32)
    codes = np.zeros(3, np.int32)
    vary = np.arange(3 * 9, dtype=np.float32).reshape(3, 9)       # colour 0-3, fog 4, texcoords 5-8
    (_, _, _, flat), _ = draw._flat((clip, win, codes, vary), np.array([[0, 1, 2]]), np.array([2]), 4)
    assert (flat[:, :4] == vary[2, :4]).all()
    assert (flat[:, 4:] == vary[:, 4:]).all()


def test_separate_specular_apart_while_textured(ctx):
    from softrender.pipeline.lighting import light_vertices
    state = ctx.state
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL, GL.GL_SEPARATE_SPECULAR_COLOR)
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    state.light.flush_for_draw(state.color)
    positions = np.array([[0.0, 0.0, 0.0, 1.0]], np.float32)
    normals = np.array([[0.0, 0.0, 1.0]], np.float32)
    summed, _ = light_vertices(state, positions, positions, normals)
    _texture_unit(ctx)
    apart, _ = light_vertices(state, positions, positions, normals)
    assert summed.shape == (1, 4) and apart.shape == (1, 7)
    assert np.allclose(apart[:, :3] + apart[:, 4:], summed[:, :3])
    assert (apart[:, 4:] > 0).all()
