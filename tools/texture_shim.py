"""Stand-ins for the texture object and environment calls (unsigned bytes only) for a softrender
GL namespace that does not have them yet: they fill state/texture.py's model directly, the way
the API is specified to. Used by tools/probe_texture.py only while softrender.GL lacks them."""
from __future__ import annotations

import numpy as np

from softrender import constants as C
from softrender.context import current_context
from softrender.state.texture import TextureImage, TextureObject

EXPAND = {C.GL_ALPHA: lambda v: (0 * v[..., 0], 0 * v[..., 0], 0 * v[..., 0], v[..., 0]),
          C.GL_LUMINANCE: lambda v: (v[..., 0], v[..., 0], v[..., 0], 255 + 0 * v[..., 0]),
          C.GL_LUMINANCE_ALPHA: lambda v: (v[..., 0], v[..., 0], v[..., 0], v[..., 1]),
          C.GL_INTENSITY: lambda v: (v[..., 0], v[..., 0], v[..., 0], v[..., 0]),
          C.GL_RGB: lambda v: (v[..., 0], v[..., 1], v[..., 2], 255 + 0 * v[..., 0]),
          C.GL_RGBA: lambda v: (v[..., 0], v[..., 1], v[..., 2], v[..., 3])}
TARGETS = (C.GL_TEXTURE_1D, C.GL_TEXTURE_2D, C.GL_TEXTURE_3D)
OBJECT_PARAMS = {C.GL_TEXTURE_MIN_FILTER: "min_filter", C.GL_TEXTURE_MAG_FILTER: "mag_filter",
                 C.GL_TEXTURE_WRAP_S: "wrap_s", C.GL_TEXTURE_WRAP_T: "wrap_t", C.GL_TEXTURE_WRAP_R: "wrap_r",
                 C.GL_TEXTURE_MIN_LOD: "min_lod", C.GL_TEXTURE_MAX_LOD: "max_lod",
                 C.GL_TEXTURE_BASE_LEVEL: "base_level", C.GL_TEXTURE_MAX_LEVEL: "max_level",
                 C.GL_TEXTURE_LOD_BIAS: "lod_bias", C.GL_TEXTURE_BORDER_COLOR: "border_color"}
ENV_PARAMS = {C.GL_COMBINE_RGB: "combine_rgb", C.GL_COMBINE_ALPHA: "combine_alpha",
              C.GL_RGB_SCALE: "rgb_scale", C.GL_ALPHA_SCALE: "alpha_scale"}
ENV_TRIPLES = {C.GL_SOURCE0_RGB: ("source_rgb", 0), C.GL_SOURCE1_RGB: ("source_rgb", 1),
               C.GL_SOURCE2_RGB: ("source_rgb", 2), C.GL_SOURCE0_ALPHA: ("source_alpha", 0),
               C.GL_SOURCE1_ALPHA: ("source_alpha", 1), C.GL_SOURCE2_ALPHA: ("source_alpha", 2),
               C.GL_OPERAND0_RGB: ("operand_rgb", 0), C.GL_OPERAND1_RGB: ("operand_rgb", 1),
               C.GL_OPERAND2_RGB: ("operand_rgb", 2), C.GL_OPERAND0_ALPHA: ("operand_alpha", 0),
               C.GL_OPERAND1_ALPHA: ("operand_alpha", 1), C.GL_OPERAND2_ALPHA: ("operand_alpha", 2)}


class TextureShim:
    def __init__(self, gl):
        self._gl = gl
        self._next = 1

    def __getattr__(self, name):
        return getattr(self._gl, name)

    @property
    def _state(self):
        return current_context().state

    def _changed(self, obj=None):
        if obj is not None:
            obj.changed()
        self._state.touch()

    def glGenTextures(self, n):
        self._next += 1
        return self._next

    def glBindTexture(self, target, name):
        tex = self._state.textures
        obj = tex.objects.get(name)
        if obj is None:
            obj = tex.objects[name] = TextureObject(name, target)
        tex.unit.bound[target] = obj
        self._changed()

    def _image(self, target, level, internal, w, h, d, fmt, data):
        obj = self._state.textures.unit.bound[target]
        channels = {C.GL_ALPHA: 1, C.GL_LUMINANCE: 1, C.GL_LUMINANCE_ALPHA: 2, C.GL_RGB: 3, C.GL_RGBA: 4}[fmt]
        v = np.asarray(data, np.uint8).reshape(d, h, w, channels)
        base = internal
        texels = np.stack(EXPAND[base](v.astype(np.int64)), -1).astype(np.uint8)
        while len(obj.levels) <= level:
            obj.levels.append(None)
        obj.levels[level] = TextureImage(w, h, d, 0, internal, base, texels)
        self._changed(obj)

    def glTexImage1D(self, target, level, internal, w, border, fmt, type_, data):
        self._image(target, level, internal, w, 1, 1, fmt, data)

    def glTexImage2D(self, target, level, internal, w, h, border, fmt, type_, data):
        self._image(target, level, internal, w, h, 1, fmt, data)

    def glTexImage3D(self, target, level, internal, w, h, d, border, fmt, type_, data):
        self._image(target, level, internal, w, h, d, fmt, data)

    def glTexParameteri(self, target, pname, value):
        obj = self._state.textures.unit.bound[target]
        setattr(obj, OBJECT_PARAMS[pname], value)
        self._changed(obj)

    glTexParameterf = glTexParameteri

    def glTexParameterfv(self, target, pname, value):
        obj = self._state.textures.unit.bound[target]
        setattr(obj, OBJECT_PARAMS[pname], tuple(float(v) for v in value))
        self._changed(obj)

    def glTexEnvi(self, target, pname, value):
        env = self._state.textures.unit.env
        if pname == C.GL_TEXTURE_ENV_MODE:
            env.mode = value
        elif pname == C.GL_TEXTURE_LOD_BIAS:
            env.lod_bias = float(value)
        elif pname in ENV_PARAMS:
            setattr(env, ENV_PARAMS[pname], value)
        else:
            field, i = ENV_TRIPLES[pname]
            values = list(getattr(env, field))
            values[i] = value
            setattr(env, field, tuple(values))
        self._changed()

    glTexEnvf = glTexEnvi

    def glTexEnvfv(self, target, pname, value):
        self._state.textures.unit.env.color = tuple(float(v) for v in value)
        self._changed()

    def glEnable(self, cap):
        if cap in TARGETS:
            self._state.textures.unit.enabled.add(cap)
            self._changed()
        else:
            self._gl.glEnable(cap)

    def glDisable(self, cap):
        if cap in TARGETS:
            self._state.textures.unit.enabled.discard(cap)
            self._changed()
        else:
            self._gl.glDisable(cap)

    def glActiveTexture(self, unit):
        self._state.textures.active = unit - C.GL_TEXTURE0
        self._changed()
