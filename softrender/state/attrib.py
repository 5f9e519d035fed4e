"""The attribute stacks (glPushAttrib / glPopAttrib, glPushClientAttrib / glPopClientAttrib).

Each attribute group is declared once, in GROUPS or CLIENT_GROUPS: the State fields it saves
(dotted paths into the State, e.g. "fragment.alpha_ref") and the capabilities whose enables it
saves. Saving deep-copies the fields (tuples, arrays, namespaces, lights); restoring puts the
copies back and turns each saved capability on or off through State.set_enabled only where it
differs, as Mesa's pop does, so its side effects (the GL_DEPTH_TEST and GL_LIGHTING mirrors, colour
material) run as for glEnable. A feature whose state belongs to a group adds its field names here:
nothing else changes.

The groups are restored in the order Mesa 22.3's glPopAttrib restores them (attrib.c), which
matters where groups overlap: the lighting group restores the materials after the enables have
run colour material's copy of the current colour.
"""
from __future__ import annotations

import copy
from typing import NamedTuple

from .. import constants as C
from .gl_state import CAPABILITIES
from .texture import TEXGEN_ENABLES, TARGETS as TEXTURE_TARGETS

MAX_ATTRIB_STACK_DEPTH = 16            # Mesa's, for both stacks
N_LIGHTS = 8
LIGHTS = tuple(range(C.GL_LIGHT0, C.GL_LIGHT0 + N_LIGHTS))
CLIP_PLANES = tuple(range(C.GL_CLIP_PLANE0, C.GL_CLIP_PLANE0 + 8))
MAPS = (C.GL_MAP1_VERTEX_3, C.GL_MAP1_VERTEX_4, C.GL_MAP2_VERTEX_3, C.GL_MAP2_VERTEX_4,
        C.GL_MAP1_COLOR_4, C.GL_MAP2_COLOR_4, C.GL_MAP1_NORMAL, C.GL_MAP2_NORMAL, C.GL_MAP1_INDEX,
        C.GL_MAP2_INDEX, C.GL_MAP1_TEXTURE_COORD_1, C.GL_MAP1_TEXTURE_COORD_2,
        C.GL_MAP1_TEXTURE_COORD_3, C.GL_MAP1_TEXTURE_COORD_4, C.GL_MAP2_TEXTURE_COORD_1,
        C.GL_MAP2_TEXTURE_COORD_2, C.GL_MAP2_TEXTURE_COORD_3, C.GL_MAP2_TEXTURE_COORD_4)
# Texture enables are per unit: the groups save every unit's (state.textures.enables / .attrib)
TEXTURE_ENABLES = (*TEXTURE_TARGETS, *TEXGEN_ENABLES)
_PIXEL_TRANSFER = ("map_color", "map_stencil", "index_shift", "index_offset", "red_scale", "red_bias",
                   "green_scale", "green_bias", "blue_scale", "blue_bias", "alpha_scale", "alpha_bias",
                   "depth_scale", "depth_bias", "zoom_x", "zoom_y")


class Group(NamedTuple):
    bit: int
    fields: tuple[str, ...]
    capabilities: tuple[int, ...] = ()


def _each(namespace: str, *names: str) -> tuple[str, ...]:
    return tuple(f"{namespace}.{name}" for name in names)


# In Mesa 22.3's pop order. Within a group the capabilities are restored before the fields.
GROUPS = (
    Group(C.GL_ACCUM_BUFFER_BIT, ("buffers.accum_clear",)),
    Group(C.GL_COLOR_BUFFER_BIT,
          ("buffers.index_clear", "clear_color", "buffers.index_writemask", "buffers.color_writemask",
           "buffers.draw", *_each("fragment", "alpha_func", "alpha_ref", "blend_src_rgb", "blend_dst_rgb",
                                  "blend_src_alpha", "blend_dst_alpha", "blend_equation",
                                  "blend_equation_alpha", "blend_color", "logic_op")),
          (C.GL_ALPHA_TEST, C.GL_BLEND, C.GL_COLOR_LOGIC_OP, C.GL_INDEX_LOGIC_OP, C.GL_DITHER)),
    Group(C.GL_CURRENT_BIT, ("color", "normal", "current", "raster", "textures.current_texcoords")),
    Group(C.GL_DEPTH_BUFFER_BIT, ("depth_func", "clear_depth", "depth_mask"), (C.GL_DEPTH_TEST,)),
    Group(C.GL_ENABLE_BIT, ("textures.enables",), tuple(sorted(CAPABILITIES - set(TEXTURE_ENABLES)))),
    Group(C.GL_EVAL_BIT, ("evaluators",), (*MAPS, C.GL_AUTO_NORMAL)),
    Group(C.GL_FOG_BIT, ("fog",), (C.GL_FOG,)),
    Group(C.GL_HINT_BIT, ("hints",)),
    Group(C.GL_LIGHTING_BIT,
          ("shade_model", *_each("light", "lights", "model_ambient", "local_viewer", "two_side",
                                 "color_control", "color_material_face", "color_material_mode",
                                 "indexes", "material")),
          (C.GL_LIGHTING, *LIGHTS, C.GL_COLOR_MATERIAL)),
    Group(C.GL_LINE_BIT, ("line_width", "line"), (C.GL_LINE_SMOOTH, C.GL_LINE_STIPPLE)),
    Group(C.GL_LIST_BIT, ("lists.base",)),
    Group(C.GL_PIXEL_MODE_BIT, ("buffers.read", *_each("pixel_transfer", *_PIXEL_TRANSFER))),
    Group(C.GL_POINT_BIT, ("point_size", "point"), (C.GL_POINT_SMOOTH,)),
    Group(C.GL_POLYGON_BIT,
          _each("polygon", "mode", "cull_face_mode", "front_face", "offset_factor", "offset_units"),
          (C.GL_POLYGON_SMOOTH, C.GL_POLYGON_STIPPLE, C.GL_CULL_FACE, C.GL_POLYGON_OFFSET_POINT,
           C.GL_POLYGON_OFFSET_LINE, C.GL_POLYGON_OFFSET_FILL)),
    Group(C.GL_POLYGON_STIPPLE_BIT, ("polygon.stipple",)),
    Group(C.GL_SCISSOR_BIT, ("fragment.scissor_box",), (C.GL_SCISSOR_TEST,)),
    Group(C.GL_STENCIL_BUFFER_BIT,
          ("buffers.stencil_clear", "buffers.stencil_writemask",
           *_each("fragment", "stencil_func", "stencil_ref", "stencil_value_mask", "stencil_fail",
                  "stencil_depth_fail", "stencil_depth_pass")),
          (C.GL_STENCIL_TEST,)),
    Group(C.GL_TRANSFORM_BIT, ("matrix_mode", "clip_planes"),
          (*CLIP_PLANES, C.GL_NORMALIZE, C.GL_RESCALE_NORMAL)),
    Group(C.GL_TEXTURE_BIT, ("textures.attrib",)),
    Group(C.GL_VIEWPORT_BIT, ("viewport", "depth_range")),
    Group(C.GL_MULTISAMPLE_BIT, ("multisample",),
          (C.GL_MULTISAMPLE, C.GL_SAMPLE_COVERAGE, C.GL_SAMPLE_ALPHA_TO_COVERAGE, C.GL_SAMPLE_ALPHA_TO_ONE)),
)

CLIENT_GROUPS = (
    Group(C.GL_CLIENT_PIXEL_STORE_BIT, ("pack", "unpack")),
    # the client array enables are the State's own set (glEnableClientState), saved as a field
    Group(C.GL_CLIENT_VERTEX_ARRAY_BIT, ("pointers", "client_enabled", "textures.client_active")),
)


def _parent(state, path: str):
    *names, last = path.split(".")
    target = state
    for name in names:
        target = getattr(target, name)
    return target, last


def _get(state, path: str):
    target, name = _parent(state, path)
    return getattr(target, name)


def _set(state, path: str, value):
    target, name = _parent(state, path)
    current = getattr(target, name)
    if hasattr(current, "__dict__") and type(current) is type(value) and not isinstance(current, type):
        vars(current).update(vars(value))    # a namespace keeps its identity: others may hold it
    elif isinstance(current, (set, dict, list)) and type(current) is type(value):
        current.clear()
        (current.update if isinstance(current, (set, dict)) else current.extend)(value)
    else:
        setattr(target, name, value)


class Saved(NamedTuple):
    mask: int
    fields: dict          # path -> deep copy
    enables: dict         # capability -> on


def save(state, groups, mask: int) -> Saved:
    fields, enables = {}, {}
    for group in groups:
        if mask & group.bit:
            for path in group.fields:
                fields[path] = copy.deepcopy(_get(state, path))
            for cap in group.capabilities:
                enables[cap] = state.is_enabled(cap)
    return Saved(mask, fields, enables)


def restore(state, groups, saved: Saved):
    for group in groups:
        if not saved.mask & group.bit:
            continue
        for cap in group.capabilities:
            if state.is_enabled(cap) != saved.enables[cap]:
                state.set_enabled(cap, saved.enables[cap])
        for path in group.fields:
            # a fresh copy: the saved one may be restored by a later group too
            _set(state, path, copy.deepcopy(saved.fields[path]))
    state.touch()
