"""What the conformance scenes cannot show of the state calls: that every State field is either in
an attribute group or knowingly outside all of them (so new state has to choose), that the polygon
stipple is unpacked with the pixel-store state as GL's bitmap layout says, and that each setter
invalidates the derived state the pipeline builds from it."""
from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

import softrender
from softrender import GL
from softrender.state import attrib

# State outside every attribute group, by OpenGL: the matrix stacks (glPushMatrix's), the
# attribute stacks themselves, select and feedback state, the display-list mode and index, the
# pixel maps and their sizes (Mesa keeps them outside ctx->Pixel), the enables (each group lists
# its capabilities) with their mirrors, the derived-state cache, LightingState's bookkeeping of
# Mesa's current values (state/lighting.py), and the texture objects and units, whose grouped
# parts the groups name as the TextureState's `enables`, `attrib` and `client_active`; the evaluator
# maps (their control points, orders and domains: GL_EVAL_BIT saves only enables and grids); the
# context's speed/accuracy settings (state/accuracy.py: options of the Context, not GL state).
OUTSIDE_ALL_GROUPS = {"accuracy",
    "stacks", "textures", "attrib_stack", "client_attrib_stack", "_derived", "lighting", "depth_test", "visual",
    "enabled", "select", "lists.mode", "lists.index", "pixel_transfer.map_sizes", "pixel_transfer.maps",
    "light.model", "light.color_material_on", "light.pending", "light.slots", "light.current_color",
    "light._current_given", "light.stored", "eval_maps",
}


def _paths(state):
    """Every field of the State, with the fields of its namespaces and of its LightingState."""
    for name, value in vars(state).items():
        if isinstance(value, SimpleNamespace) or name == "light":
            for inner in vars(value):
                yield f"{name}.{inner}"
        else:
            yield name


def test_every_state_field_has_a_group_or_is_declared_outside():
    state = softrender.Context(4, 4).state
    saved = {path for group in attrib.GROUPS + attrib.CLIENT_GROUPS for path in group.fields}
    placed = saved | OUTSIDE_ALL_GROUPS
    unplaced = [path for path in _paths(state) if path not in placed and path.split(".")[0] not in placed]
    assert not unplaced, f"State fields in no attribute group: add them to state/attrib.py: {unplaced}"


def _pack_bitmap(bits, row_length, skip_rows, skip_pixels, alignment, lsb_first):
    """GL's GL_BITMAP layout written out bit by bit (OpenGL 1.5, section 3.6.4)."""
    row_bytes = -(-row_length // 8)
    row_bytes += -row_bytes % alignment
    data = bytearray(row_bytes * (skip_rows + bits.shape[0]) + 8)
    for y in range(bits.shape[0]):
        for x in range(bits.shape[1]):
            if bits[y, x]:
                bit = skip_pixels + x
                byte = (skip_rows + y) * row_bytes + bit // 8
                data[byte] |= 1 << (bit % 8 if lsb_first else 7 - bit % 8)
    return bytes(data)


@pytest.mark.parametrize("row_length, skip_rows, skip_pixels, alignment, lsb_first", [
    (0, 0, 0, 4, 0), (0, 0, 0, 4, 1), (40, 2, 3, 8, 0), (33, 1, 13, 2, 1), (0, 3, 0, 1, 0)])
def test_polygon_stipple_unpacks_with_the_pixel_store_state(row_length, skip_rows, skip_pixels,
                                                            alignment, lsb_first):
    ctx = softrender.Context(4, 4)
    ctx.make_current()
    pattern = np.random.default_rng(row_length + skip_pixels).integers(0, 2, (32, 32), dtype=np.uint8)
    for pname, value in ((GL.GL_UNPACK_ROW_LENGTH, row_length), (GL.GL_UNPACK_SKIP_ROWS, skip_rows),
                         (GL.GL_UNPACK_SKIP_PIXELS, skip_pixels), (GL.GL_UNPACK_ALIGNMENT, alignment),
                         (GL.GL_UNPACK_LSB_FIRST, lsb_first)):
        GL.glPixelStorei(pname, value)
    GL.glPolygonStipple(_pack_bitmap(pattern, row_length or 32, skip_rows, skip_pixels, alignment, lsb_first))
    assert np.array_equal(ctx.state.polygon.stipple, pattern)


SETTERS = [
    (GL.glCullFace, (GL.GL_FRONT,)), (GL.glFrontFace, (GL.GL_CW,)),
    (GL.glPolygonMode, (GL.GL_FRONT, GL.GL_LINE)), (GL.glPolygonOffset, (1.0, 1.0)),
    (GL.glPolygonStipple, (bytes(128),)), (GL.glLineStipple, (2, 0xF0F0)),
    (GL.glFogf, (GL.GL_FOG_START, 2.0)), (GL.glFogfv, (GL.GL_FOG_COLOR, [1.0, 0.0, 0.0, 1.0])),
    (GL.glFogi, (GL.GL_FOG_MODE, GL.GL_LINEAR)), (GL.glScissor, (0, 0, 2, 2)),
    (GL.glAlphaFunc, (GL.GL_LESS, 0.5)), (GL.glStencilFunc, (GL.GL_LESS, 1, 1)),
    (GL.glStencilOp, (GL.GL_ZERO, GL.GL_ZERO, GL.GL_ZERO)), (GL.glStencilMask, (1,)),
    (GL.glClearStencil, (1,)), (GL.glBlendFunc, (GL.GL_ONE, GL.GL_ONE)),
    (GL.glBlendFuncSeparate, (GL.GL_ONE, GL.GL_ONE, GL.GL_ONE, GL.GL_ONE)),
    (GL.glBlendColor, (1.0, 1.0, 1.0, 1.0)), (GL.glBlendEquation, (GL.GL_MAX,)),
    (GL.glBlendEquationSeparate, (GL.GL_MIN, GL.GL_MAX)), (GL.glLogicOp, (GL.GL_XOR,)),
    (GL.glColorMask, (0, 1, 0, 1)), (GL.glHint, (GL.GL_FOG_HINT, GL.GL_NICEST)),
    (GL.glPixelStorei, (GL.GL_UNPACK_ALIGNMENT, 1)), (GL.glPopAttrib, ()),
    (GL.glPopClientAttrib, ()),
]


@pytest.mark.parametrize("setter, args", SETTERS, ids=[s.__name__ for s, _ in SETTERS])
def test_setters_invalidate_derived_state(setter, args):
    ctx = softrender.Context(4, 4)
    ctx.make_current()
    GL.glPushAttrib(GL.GL_ALL_ATTRIB_BITS)
    GL.glPushClientAttrib(GL.GL_CLIENT_ALL_ATTRIB_BITS)
    ctx.state.derived("probe", lambda state: object())
    setter(*args)
    assert "probe" not in ctx.state._derived
