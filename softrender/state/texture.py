"""Texture state: texture objects with their images and parameters, and the texture units
(enables, bindings, environment, texture coordinate generation, matrix stack), with OpenGL's
initial values (OpenGL 1.5 tables 6.19-6.21).

This module is the data model every texturing stage shares: the API (softrender/gl_texture_calls.py)
fills it, the vertex stage (pipeline/texcoord.py) reads the units' texgen and matrices, the
fragment stage (pipeline/texture.py) reads the objects' texels and parameters and the units'
environments. `enabled_units(state)` says which units texture a draw.
"""
from __future__ import annotations

import copy
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from .. import constants as C
from .transform import MatrixStack

MAX_TEXTURE_UNITS = 8           # GL_MAX_TEXTURE_UNITS (= GL_MAX_TEXTURE_COORDS) as llvmpipe reports it
# glActiveTexture takes GL_TEXTURE0 + GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS - 1 at most; the units
# past the fixed-function ones only bind textures (and, below Mesa's MAX_TEXTURE_UNITS, 32,
# keep a texture matrix stack nothing reads)
MAX_COMBINED_TEXTURE_IMAGE_UNITS = 192
TEXTURE_STACK_DEPTH = 10        # Mesa's MAX_TEXTURE_STACK_DEPTH
TARGETS = (C.GL_TEXTURE_1D, C.GL_TEXTURE_2D, C.GL_TEXTURE_3D, C.GL_TEXTURE_CUBE_MAP)
# Targets glBindTexture also takes in Mesa's compatibility profile (objects are kept and bound,
# no images or sampling): rectangle, 1D/2D arrays, buffer, cube map array, 2D multisample (array)
OTHER_BIND_TARGETS = (0x84F5, 0x8C18, 0x8C1A, 0x8C2A, 0x9009, 0x9100, 0x9102)
BIND_TARGETS = TARGETS + OTHER_BIND_TARGETS
CUBE_FACES = tuple(range(C.GL_TEXTURE_CUBE_MAP_POSITIVE_X, C.GL_TEXTURE_CUBE_MAP_POSITIVE_X + 6))
# OpenGL's priority when several targets of a unit are enabled: cube map, then 3D, 2D, 1D
TARGET_PRIORITY = (C.GL_TEXTURE_CUBE_MAP, C.GL_TEXTURE_3D, C.GL_TEXTURE_2D, C.GL_TEXTURE_1D)
TEXGEN_COORDS = (C.GL_S, C.GL_T, C.GL_R, C.GL_Q)
TEXGEN_ENABLES = (C.GL_TEXTURE_GEN_S, C.GL_TEXTURE_GEN_T, C.GL_TEXTURE_GEN_R, C.GL_TEXTURE_GEN_Q)


# TextureObject's glTexParameter fields
OBJECT_PARAMETERS = ("min_filter", "mag_filter", "wrap_s", "wrap_t", "wrap_r", "border_color",
                     "min_lod", "max_lod", "base_level", "max_level", "lod_bias", "priority",
                     "generate_mipmap", "compare_mode", "compare_func", "depth_mode")


@dataclass
class TextureImage:
    """One mipmap level as the sampler reads it.

    `texels`: uint8 (depth, height, width, 4), RGBA, holding what llvmpipe's sampler returns
    for each texel of the stored format (already quantised to the internal format's precision,
    and expanded by the base format as Mesa swizzles it: LUMINANCE (L, L, L, 1), ALPHA
    (0, 0, 0, A), INTENSITY (I, I, I, I), LUMINANCE_ALPHA (L, L, L, A), RGB (R, G, B, 1)). A 1D
    image has depth = height = 1, a 2D image depth = 1. The sizes include the border (0 or 1
    texel on each side: width = 2 * border + w).
    """
    width: int
    height: int
    depth: int
    border: int
    internal_format: int        # as the application gave it (1-4, GL_RGBA8, ...)
    base_format: int            # GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGB, GL_RGBA
    texels: np.ndarray | None   # None for a proxy target's image (sizes only)
    stored_format: int = 0      # the sized format Mesa stores it in (pixel_unpack.stored_format)
    sizes: dict = field(default_factory=dict)   # GL_TEXTURE_*_SIZE -> bits, as Mesa reports them
    # the exact stored channels (pixel_unpack.store; glGetTexImage reads them through
    # pixel_unpack.unstore); None where only the 8-bit texels hold the image
    stored: np.ndarray | None = None


@dataclass
class TextureObject:
    """A texture object (glGenTextures/glBindTexture); name 0 is a unit's default object."""
    name: int
    target: int                 # 0 for a name glGenTextures made that was never bound
    levels: list = field(default_factory=list)      # TextureImage or None per level
    # cube maps: face target -> its levels (`levels` is the +X face's list)
    faces: dict = field(default_factory=dict)
    min_filter: int = C.GL_NEAREST_MIPMAP_LINEAR
    mag_filter: int = C.GL_LINEAR
    wrap_s: int = C.GL_REPEAT
    wrap_t: int = C.GL_REPEAT
    wrap_r: int = C.GL_REPEAT
    border_color: tuple = (0.0, 0.0, 0.0, 0.0)
    min_lod: float = -1000.0
    max_lod: float = 1000.0
    base_level: int = 0
    max_level: int = 1000
    lod_bias: float = 0.0                 # GL_TEXTURE_LOD_BIAS of the object
    priority: float = 1.0
    generate_mipmap: bool = False
    compare_mode: int = C.GL_NONE         # ARB_shadow (OpenGL 1.4): kept and answered
    compare_func: int = C.GL_LEQUAL
    depth_mode: int = C.GL_LUMINANCE      # GL_DEPTH_TEXTURE_MODE
    version: int = 0                      # bumped on every change, for caches of packed texels
    packed: object = field(default=None, repr=False, compare=False)   # pipeline/texture.py's cache

    def changed(self):
        self.version += 1

    def parameters(self) -> dict:
        """The glTexParameter state (what glPushAttrib(GL_TEXTURE_BIT) saves of the object)."""
        return {name: getattr(self, name) for name in OBJECT_PARAMETERS}

    def restore_parameters(self, parameters: dict):
        for name, value in parameters.items():
            setattr(self, name, value)
        self.changed()

    def image(self, level: int, face: int | None = None):
        levels = self.levels if face is None else self.face_levels(face)
        return levels[level] if 0 <= level < len(levels) else None

    def face_levels(self, face: int) -> list:
        """The levels list of cube face `face` (any other target: the object's own)."""
        if face not in CUBE_FACES:
            return self.levels
        if not self.faces:
            self.faces = {f: [] for f in CUBE_FACES}
            self.faces[CUBE_FACES[0]] = self.levels
        return self.faces[face]

    def set_image(self, level: int, image, face: int | None = None):
        levels = self.levels if face is None else self.face_levels(face)
        levels.extend([None] * (level + 1 - len(levels)))
        levels[level] = image
        self.changed()

    def uses_mipmaps(self) -> bool:
        return self.min_filter not in (C.GL_NEAREST, C.GL_LINEAR)

    def last_level(self) -> int:
        """The last level a mipmapped sampling may reach (OpenGL 1.5 section 3.8.8: q)."""
        base = self.image(self.base_level)
        if base is None:
            return self.base_level
        size = max(base.width - 2 * base.border, base.height - 2 * base.border,
                   base.depth - 2 * base.border if self.target == C.GL_TEXTURE_3D else 1)
        return min(self.base_level + max(int(size).bit_length() - 1, 0), self.max_level)

    def complete(self) -> bool:
        """Texture completeness as OpenGL 1.5 defines it (section 3.8.10): a base level image
        of positive size; with a mipmap filter every level from base to q, each half the size
        of the one before (at least 1), with the base's internal format and border."""
        base = self.image(self.base_level)
        if base is None or base.width <= 2 * base.border or self.base_level > self.max_level:
            return False
        if self.target == C.GL_TEXTURE_CUBE_MAP:
            return False        # cube maps are not drawn yet
        if not self.uses_mipmaps():
            return True
        w, h, d = (base.width - 2 * base.border, base.height - 2 * base.border,
                   base.depth - 2 * base.border)
        for level in range(self.base_level + 1, self.last_level() + 1):
            w, h, d = max(w // 2, 1), max(h // 2, 1), max(d // 2, 1)
            img = self.image(level)
            if img is None or img.internal_format != base.internal_format or img.border != base.border:
                return False
            size = (img.width - 2 * img.border, img.height - 2 * img.border, img.depth - 2 * img.border)
            want = (w, h if self.target != C.GL_TEXTURE_1D else 1, d if self.target == C.GL_TEXTURE_3D else 1)
            if size != want:
                return False
        return True


@dataclass
class TexGen:
    """glTexGen state of one coordinate (S, T, R or Q)."""
    mode: int = C.GL_EYE_LINEAR
    object_plane: tuple = (0.0, 0.0, 0.0, 0.0)
    eye_plane: tuple = (0.0, 0.0, 0.0, 0.0)      # in eye space: transformed by the modelview inverse at the call


def _default_texgen():
    # OpenGL's initial planes: S (1, 0, 0, 0), T (0, 1, 0, 0), R and Q zero
    planes = {C.GL_S: (1.0, 0.0, 0.0, 0.0), C.GL_T: (0.0, 1.0, 0.0, 0.0),
              C.GL_R: (0.0, 0.0, 0.0, 0.0), C.GL_Q: (0.0, 0.0, 0.0, 0.0)}
    return {coord: TexGen(object_plane=plane, eye_plane=plane) for coord, plane in planes.items()}


@dataclass
class TextureEnv:
    """glTexEnv state of one unit (GL_TEXTURE_ENV) and its GL_TEXTURE_LOD_BIAS
    (GL_TEXTURE_FILTER_CONTROL)."""
    mode: int = C.GL_MODULATE
    color: tuple = (0.0, 0.0, 0.0, 0.0)
    combine_rgb: int = C.GL_MODULATE
    combine_alpha: int = C.GL_MODULATE
    source_rgb: tuple = (C.GL_TEXTURE, C.GL_PREVIOUS, C.GL_CONSTANT)
    source_alpha: tuple = (C.GL_TEXTURE, C.GL_PREVIOUS, C.GL_CONSTANT)
    operand_rgb: tuple = (C.GL_SRC_COLOR, C.GL_SRC_COLOR, C.GL_SRC_ALPHA)
    operand_alpha: tuple = (C.GL_SRC_ALPHA, C.GL_SRC_ALPHA, C.GL_SRC_ALPHA)
    rgb_scale: float = 1.0
    alpha_scale: float = 1.0
    lod_bias: float = 0.0
    coord_replace: bool = False      # glTexEnv(GL_POINT_SPRITE, GL_COORD_REPLACE): kept, not drawn


@dataclass
class TextureUnit:
    """One texture unit: which targets are enabled (glEnable(GL_TEXTURE_2D) while it is the
    active unit), the object bound to each target, its environment, texgen and matrix stack,
    and the current texture coordinates (glTexCoord / glMultiTexCoord)."""
    index: int
    enabled: set = field(default_factory=set)               # GL_TEXTURE_1D/2D/3D/CUBE_MAP
    bound: dict = field(default_factory=dict)               # target -> TextureObject
    env: TextureEnv = field(default_factory=TextureEnv)
    texgen_enabled: set = field(default_factory=set)        # GL_TEXTURE_GEN_S/T/R/Q
    texgen: dict = field(default_factory=_default_texgen)   # GL_S/T/R/Q -> TexGen
    matrix_stack: MatrixStack = field(default_factory=lambda: MatrixStack(TEXTURE_STACK_DEPTH))
    current_texcoord: tuple = (0.0, 0.0, 0.0, 1.0)

    def generated(self) -> list:
        """(component 0-3, mode) of each coordinate the unit generates (GL_TEXTURE_GEN_S...)."""
        return [(j, self.texgen[coord].mode) for j, (coord, enable) in enumerate(zip(TEXGEN_COORDS, TEXGEN_ENABLES))
                if enable in self.texgen_enabled]

    def target(self):
        """The target this unit textures with (OpenGL's priority), or None."""
        for target in TARGET_PRIORITY:
            if target in self.enabled:
                return target
        return None


class TextureState:
    """The texture objects (by name) and the units. Each unit's default objects (name 0) are
    shared by all units, one per target, as in OpenGL. `units` are the fixed-function units
    (the ones that texture); units past them exist once glActiveTexture selects one, to bind
    textures only. Proxy targets have one object each, whose levels hold images without texels."""

    def __init__(self):
        self.defaults = {target: TextureObject(0, target) for target in BIND_TARGETS}
        self.objects: dict[int, TextureObject] = {}
        self.units = [TextureUnit(i, bound=dict(self.defaults)) for i in range(MAX_TEXTURE_UNITS)]
        self.image_units: dict[int, TextureUnit] = {}    # units past MAX_TEXTURE_UNITS
        self.proxies: dict[int, TextureObject] = {}      # proxy target -> its object
        self.active = 0              # glActiveTexture, as an index
        self.client_active = 0       # glClientActiveTexture, as an index
        self.model = "opengl"        # the nearest-texel rule: "opengl" or "course"

    def set_model(self, model: str):
        if model not in ("opengl", "course"):
            raise ValueError(f'texture_model must be "opengl" or "course", got {model!r}')
        self.model = model

    @property
    def unit(self) -> TextureUnit:
        return self.unit_at(self.active)

    def unit_at(self, index: int) -> TextureUnit:
        if index < MAX_TEXTURE_UNITS:
            return self.units[index]
        if index not in self.image_units:
            self.image_units[index] = TextureUnit(index, bound=dict(self.defaults))
        return self.image_units[index]

    def all_units(self):
        return [*self.units, *self.image_units.values()]

    @property
    def current_texcoords(self) -> tuple:
        """Every unit's current texture coordinates (GL_CURRENT_BIT saves them all)."""
        return tuple(unit.current_texcoord for unit in self.units)

    @current_texcoords.setter
    def current_texcoords(self, values):
        for unit, value in zip(self.units, values):
            unit.current_texcoord = value

    @property
    def fixed_function(self) -> bool:
        """Whether the active unit has fixed-function state (environment, texgen, enables)."""
        return self.active < MAX_TEXTURE_UNITS

    # glPushAttrib(GL_ENABLE_BIT) saves every unit's enables (state/attrib.py): a tuple, so the
    # attribute stack restores it through the setter
    @property
    def enables(self) -> tuple:
        return tuple((frozenset(u.enabled), frozenset(u.texgen_enabled)) for u in self.units)

    @enables.setter
    def enables(self, saved: tuple):
        for unit, (targets, texgen) in zip(self.units, saved):
            unit.enabled, unit.texgen_enabled = set(targets), set(texgen)

    def bind(self, unit: TextureUnit, target: int, name: int):
        """glBindTexture on `unit`: the object named `name` (created on its first bind, with
        this target), or None when the name belongs to another target."""
        if name == 0:
            obj = self.defaults[target]
        else:
            obj = self.objects.get(name)
            if obj is None:
                obj = self.objects[name] = TextureObject(name, target)
            elif obj.target == 0:
                obj.target = target
            elif obj.target != target:
                return None
        unit.bound[target] = obj
        return obj

    def delete(self, name: int):
        """glDeleteTextures of one name: every unit bound to it goes back to the default object."""
        obj = self.objects.pop(name, None)
        if obj is None:
            return
        for unit in self.all_units():
            for target, bound in unit.bound.items():
                if bound is obj:
                    unit.bound[target] = self.defaults[target]

    # glPushAttrib(GL_TEXTURE_BIT): the active unit, every fixed-function unit's enables,
    # environment and texgen, and every unit's bindings with the bound objects' parameters
    @property
    def attrib(self) -> "TextureAttrib":
        fixed = tuple((frozenset(u.enabled), frozenset(u.texgen_enabled), copy.deepcopy(u.env),
                       copy.deepcopy(u.texgen)) for u in self.units)
        bindings = {u.index: {target: (obj.name, obj.parameters()) for target, obj in u.bound.items()}
                    for u in self.all_units()}
        return TextureAttrib(self.active, fixed, bindings)

    @attrib.setter
    def attrib(self, saved: "TextureAttrib"):
        """glPopAttrib as Mesa 22.3 does it (attrib.c): the fixed-function state, then each unit
        rebound to the saved names (a deleted name binds anew) and, where the bound object is
        still the saved one, its parameters restored; units first used after the push go back
        to the default objects."""
        for unit, (targets, texgen_enabled, env, texgen) in zip(self.units, saved.units):
            unit.enabled, unit.texgen_enabled = set(targets), set(texgen_enabled)
            unit.env, unit.texgen = copy.deepcopy(env), copy.deepcopy(texgen)
        for unit in self.all_units():
            bindings = saved.bindings.get(unit.index, {})
            for target in unit.bound:
                name, parameters = bindings.get(target, (0, None))
                if target in (0x9100, 0x9102):        # multisample bindings are not in the group
                    continue
                obj = unit.bound[target]
                if obj.name != name:
                    obj = self.bind(unit, target, name) or obj
                if obj.name == name and parameters is not None:
                    obj.restore_parameters(parameters)
        self.active = saved.active


class TextureAttrib(NamedTuple):
    active: int
    units: tuple          # per fixed-function unit: enables, texgen enables, TextureEnv, texgen
    bindings: dict        # unit index -> {target: (bound name, its parameters)}


def enabled_units(state) -> list:
    """The units that texture a draw, in unit order: (unit index, target, TextureObject) for
    each unit with an enabled target whose bound object is complete (an incomplete texture
    disables its unit, as Mesa's fixed-function path does). Built once per state change."""
    def build(state):
        found = []
        for unit in state.textures.units:
            target = unit.target()
            if target is None:
                continue
            obj = unit.bound[target]
            if obj.complete():
                found.append((unit.index, target, obj))
        return tuple(found)
    return state.derived("texture_units", build)


def color_sum(state) -> bool:
    """Whether the fragment stage adds a secondary colour after texturing (OpenGL 1.4 section
    3.9): while lighting with GL_SEPARATE_SPECULAR_COLOR, or unlit with GL_COLOR_SUM on. Only
    then does the secondary colour travel as a varying of its own; without textures the sum is
    taken per vertex (interpolation is linear, so it gives the same colour)."""
    if not enabled_units(state):
        return False
    if state.lighting:
        return state.light.color_control == C.GL_SEPARATE_SPECULAR_COLOR
    return C.GL_COLOR_SUM in state.enabled


# texgen modes that read the eye-space position or normal (Mesa's TEXGEN_NEED_EYE_COORD)
_EYE_TEXGEN = (C.GL_EYE_LINEAR, C.GL_SPHERE_MAP, C.GL_REFLECTION_MAP, C.GL_NORMAL_MAP)


def texgen_needs_eye(state) -> bool:
    """Whether a texturing unit generates coordinates from eye space: Mesa's vertex program then
    works in eye space throughout (ctx->_NeedEyeCoords), lighting included."""
    def build(state):
        units = state.textures.units
        return any(mode in _EYE_TEXGEN for index, _, _ in enabled_units(state)
                   for _, mode in units[index].generated())
    return state.derived("texgen_needs_eye", build)


_NORMAL_TEXGEN = (C.GL_SPHERE_MAP, C.GL_REFLECTION_MAP, C.GL_NORMAL_MAP)


def texgen_needs_normals(state) -> bool:
    """Whether a texturing unit generates coordinates from the normal: then vertices carry
    their normals while lighting is off too."""
    def build(state):
        units = state.textures.units
        return any(mode in _NORMAL_TEXGEN for index, _, _ in enabled_units(state)
                   for _, mode in units[index].generated())
    return state.derived("texgen_needs_normals", build)
