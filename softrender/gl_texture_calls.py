"""GL calls for texture state: texture objects, images (glTexImage*, glTexSubImage*, glCopyTex*,
proxies), parameters, environments, coordinate generation, the active units, and their queries.
softrender.GL re-exports them under PyOpenGL's names.

They fill the data model of state/texture.py. Each checks its arguments in the order Mesa 22.3
does (main/texobj.c, teximage.c, texparam.c, texenv.c, texgen.c, texgetimage.c) and raises what
Mesa raises; the facts below were measured on llvmpipe through PyOpenGL:

- Mesa strips an image's border when it stores it (StripTextureBorder): a 6x6 image with border 1
  is a 4x4 image with border 0, and GL_TEXTURE_BORDER answers 0.
- Sizes need not be powers of two; a level's size is at most 16384 >> level (2048 >> level for
  3D) plus the border. What llvmpipe cannot allocate (its layout of the image with a full chain
  of mipmaps over 2 GiB) is GL_OUT_OF_MEMORY, or a proxy's zeroed size.
- The units past GL_MAX_TEXTURE_UNITS (8) up to GL_TEXTURE0 + 191 bind textures; glEnable of a
  texture target and glTexEnv do nothing there, texgen and the texture matrix queries are
  GL_INVALID_OPERATION.
Image data is read and stored by softrender/pixel_unpack.py (pyopengl_pixels, check_tex_image,
unpack_image, store, texel_sizes); storing an image calls obj.changed() and state.touch(), and
with GL_GENERATE_MIPMAP a base-level upload rebuilds the mipmaps (softrender/mipmap.py).
"""
from __future__ import annotations

import copy
import math

import numpy as np

from . import arguments as _arguments
from . import constants as C
from . import pixel_pack, pixel_unpack
from .errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE, GL_OUT_OF_MEMORY
from .gl_base import _as_float, _clamp01, _ctx, _error, _int_to_float, _outside, eye_plane
from .state import queries
from .state.gl_state import reads_no_colour
from .state.texture import (BIND_TARGETS, CUBE_FACES, MAX_COMBINED_TEXTURE_IMAGE_UNITS,
                            MAX_TEXTURE_UNITS, TEXGEN_COORDS, TARGETS, TextureImage, TextureObject)

INT_MAX = 2147483647
# Mesa's level counts (llvmpipe: 16384 for 1D, 2D and cube maps, 2048 for 3D)
MAX_LEVELS = {C.GL_TEXTURE_1D: 15, C.GL_TEXTURE_2D: 15, C.GL_TEXTURE_3D: 12, C.GL_TEXTURE_CUBE_MAP: 15}
PROXIES = {C.GL_PROXY_TEXTURE_1D: C.GL_TEXTURE_1D, C.GL_PROXY_TEXTURE_2D: C.GL_TEXTURE_2D,
           C.GL_PROXY_TEXTURE_3D: C.GL_TEXTURE_3D, C.GL_PROXY_TEXTURE_CUBE_MAP: C.GL_TEXTURE_CUBE_MAP}
# glTexImage{1,2,3}D's targets (image targets: a cube map's faces, not the cube map)
IMAGE_TARGETS = {1: (C.GL_TEXTURE_1D, C.GL_PROXY_TEXTURE_1D),
                 2: (C.GL_TEXTURE_2D, C.GL_PROXY_TEXTURE_2D, C.GL_PROXY_TEXTURE_CUBE_MAP, *CUBE_FACES),
                 3: (C.GL_TEXTURE_3D, C.GL_PROXY_TEXTURE_3D)}
LP_MAX_TEXTURE_SIZE = 2 << 30          # llvmpipe's largest resource, in bytes
LP_CACHELINE = 64


def _setter(func, args):
    ctx = _ctx()
    return None if _outside(ctx, func, args) else ctx


def _query_context(func, args):
    """The context for a query, or None after GL_INVALID_OPERATION inside glBegin/glEnd."""
    ctx = _ctx()
    if ctx.begin_mode is not None:
        _error(ctx, GL_INVALID_OPERATION, func, args)
        return None
    return ctx


def _base_target(target: int) -> int:
    """The texture object target of an image target: a cube face's is the cube map."""
    if target in CUBE_FACES:
        return C.GL_TEXTURE_CUBE_MAP
    return PROXIES.get(target, target)


def _image_object(state, target: int):
    """The object whose levels an image target names: a proxy's own, else the active unit's."""
    textures = state.textures
    if target in PROXIES:
        if target not in textures.proxies:
            textures.proxies[target] = TextureObject(0, PROXIES[target])
        return textures.proxies[target]
    return textures.unit.bound[_base_target(target)]


def _face(target: int):
    return target if target in CUBE_FACES else None


# ---------------------------------------------------------------------------------------------
# texture objects

def glGenTextures(n):
    """Names never used yet, as np.uint32 for one and a uint32 array for several (PyOpenGL's).
    Mesa creates the objects without a target: glIsTexture is false until the first bind."""
    n = int(n)
    if n < 0:
        raise ValueError("negative dimensions are not allowed")      # PyOpenGL's output array
    ctx = _ctx()
    names = np.zeros(n, dtype=np.uint32)
    if _outside(ctx, glGenTextures, (n,)):
        return names[0] if n == 1 else names
    objects = ctx.state.textures.objects
    name = max(objects, default=0) + 1
    for i in range(n):
        objects[name + i] = TextureObject(name + i, 0)
        names[i] = name + i
    return names[0] if n == 1 else names


def glBindTexture(target, texture):
    ctx = _setter(glBindTexture, (target, texture))
    if ctx is None:
        return
    if target not in BIND_TARGETS:
        return _error(ctx, GL_INVALID_ENUM, glBindTexture, (target, texture))
    textures = ctx.state.textures
    if textures.bind(textures.unit, int(target), int(texture)) is None:
        return _error(ctx, GL_INVALID_OPERATION, glBindTexture, (target, texture))
    ctx.state.touch()


def _names(n, textures):
    """glDeleteTextures / glPrioritizeTextures' count and the first n names of their array."""
    values = _arguments.as_array(textures, _arguments.GLuint).reshape(-1)
    return int(n), values[:max(int(n), 0)]


def glDeleteTextures(n, textures=None):
    """glDeleteTextures(n, names) or glDeleteTextures(names), as PyOpenGL takes it. Name 0 and
    unknown names are ignored; a deleted texture bound to any unit leaves it bound to the default."""
    if textures is None:
        textures, n = n, np.asarray(_arguments.as_array(n, _arguments.GLuint)).size
    args = (n, textures)
    ctx = _setter(glDeleteTextures, args)
    if ctx is None:
        return
    count, names = _names(n, textures)
    if count < 0:
        return _error(ctx, GL_INVALID_VALUE, glDeleteTextures, args)
    for name in names.tolist():
        ctx.state.textures.delete(int(name))
    ctx.state.touch()


def glIsTexture(texture):
    ctx = _query_context(glIsTexture, (texture,))
    if ctx is None:
        return 0
    obj = ctx.state.textures.objects.get(int(texture))
    return int(obj is not None and obj.target != 0)


def glAreTexturesResident(*args):
    """Mesa keeps every texture resident: it only checks the names (GL_INVALID_VALUE for 0 or an
    unknown one). PyOpenGL 3.1.10's wrapper returns a GLboolean array of n entries: zeros for
    one name, ones for several (its C wrapper hands back the array pointer, which it reads as
    true), whatever GL answered."""
    if len(args) == 1:
        textures = _arguments.as_array(args[0], _arguments.GLuint).reshape(-1)
        n = textures.size
    elif len(args) in (2, 3):
        n, textures = int(args[0]), _arguments.as_array(args[1], _arguments.GLuint).reshape(-1)
    else:
        raise TypeError("Expected 1 to 3 arguments to glAreTexturesResident")
    residences = np.zeros(n, dtype=np.uint8)
    ctx = _query_context(glAreTexturesResident, args)
    if ctx is not None:
        objects = ctx.state.textures.objects
        if n < 0 or any(int(t) == 0 or int(t) not in objects for t in textures[:n].tolist()):
            _error(ctx, GL_INVALID_VALUE, glAreTexturesResident, args)
    if n > 1:
        residences[:] = 1
    return residences


def glPrioritizeTextures(n, textures, priorities):
    """Priorities clamped to [0, 1]; unknown names and 0 are skipped, as in Mesa."""
    args = (n, textures, priorities)
    ctx = _setter(glPrioritizeTextures, args)
    if ctx is None:
        return
    count, names = _names(n, textures)
    if count < 0:
        return _error(ctx, GL_INVALID_VALUE, glPrioritizeTextures, args)
    values = _arguments.as_array(priorities, _arguments.GLfloat).reshape(-1)
    for name, priority in zip(names.tolist(), values.tolist()):
        obj = ctx.state.textures.objects.get(int(name)) if name else None
        if obj is not None:
            obj.priority = _clamp01(priority)
    ctx.state.touch()


# ---------------------------------------------------------------------------------------------
# units

def _unit_enum(value, limit):
    index = int(value) - C.GL_TEXTURE0
    return index if 0 <= index < limit else None


def glActiveTexture(texture):
    ctx = _setter(glActiveTexture, (texture,))
    if ctx is None:
        return
    index = _unit_enum(texture, MAX_COMBINED_TEXTURE_IMAGE_UNITS)
    if index is None:
        return _error(ctx, GL_INVALID_ENUM, glActiveTexture, (texture,))
    ctx.state.textures.active = index


def glClientActiveTexture(texture):
    ctx = _setter(glClientActiveTexture, (texture,))
    if ctx is None:
        return
    index = _unit_enum(texture, MAX_TEXTURE_UNITS)
    if index is None:
        return _error(ctx, GL_INVALID_ENUM, glClientActiveTexture, (texture,))
    ctx.state.textures.client_active = index



def capability_error(state, cap) -> int:
    """The error glEnable/glDisable/glIsEnabled give for `cap` in this state beyond an unknown
    capability: texgen enables past the fixed-function units are GL_INVALID_OPERATION."""
    if cap in (C.GL_TEXTURE_GEN_S, C.GL_TEXTURE_GEN_T, C.GL_TEXTURE_GEN_R, C.GL_TEXTURE_GEN_Q):
        if not state.textures.fixed_function:
            return GL_INVALID_OPERATION
    return 0


def query_error(state, pname) -> int:
    """The error glGet gives for `pname` in this state (texture-unit state past the fixed units:
    Mesa's get.c answers the texgen enables with GL_INVALID_VALUE, the rest of it with
    GL_INVALID_OPERATION)."""
    if pname in queries.FIXED_UNIT_PNAMES and not state.textures.fixed_function:
        return queries.FIXED_UNIT_PNAMES[pname]
    return 0


# ---------------------------------------------------------------------------------------------
# images: the checks

def _max_levels(target) -> int:
    return MAX_LEVELS.get(_base_target(target), 0)


def _legal_dimensions(target, level, width, height, depth, border) -> bool:
    """Mesa's _mesa_legal_texture_dimensions: each size within [2 border, 2 border + max >> level]
    (cube faces square)."""
    base = _base_target(target)
    biggest = (1 << (_max_levels(target) - 1)) >> level
    sizes = {C.GL_TEXTURE_1D: (width,), C.GL_TEXTURE_2D: (width, height),
             C.GL_TEXTURE_3D: (width, height, depth), C.GL_TEXTURE_CUBE_MAP: (width, height)}[base]
    if base == C.GL_TEXTURE_CUBE_MAP and width != height:
        return False
    return all(2 * border <= size <= 2 * border + biggest for size in sizes)


def _texel_bytes(internal_format) -> int:
    """Bytes a texel takes in the format llvmpipe stores `internal_format` in (a power of two)."""
    bits = sum(pixel_unpack.texel_sizes(internal_format).values()) or 32
    size = 1
    while size * 8 < bits:
        size *= 2
    return size


def _fits(target, internal_format, width, height, depth) -> bool:
    """llvmpipe's can_create_resource for the image with a full mipmap chain (what Mesa asks for
    a proxy object's default filter): each level 4x4-aligned, rows padded to a cache line, at most
    2 GiB in all."""
    if width == 0 or height == 0 or depth == 0:
        return True
    base = _base_target(target)
    texel = _texel_bytes(internal_format)
    slices_per_level = 6 if base == C.GL_TEXTURE_CUBE_MAP else None
    total = 0
    levels = max(width, height, depth).bit_length()
    for _ in range(levels):
        align_y = 1 if base == C.GL_TEXTURE_1D else 4
        row = -(-(-(-width // 4) * 4 * texel) // LP_CACHELINE) * LP_CACHELINE
        image = row * (-(-height // align_y) * align_y)
        slices = slices_per_level or (depth if base == C.GL_TEXTURE_3D else 1)
        if image > LP_MAX_TEXTURE_SIZE or image * slices > LP_MAX_TEXTURE_SIZE:
            return False
        total += -(-(image * slices) // LP_CACHELINE) * LP_CACHELINE
        if total > LP_MAX_TEXTURE_SIZE:
            return False
        width, height, depth = max(width // 2, 1), max(height // 2, 1), max(depth // 2, 1)
    return True


def _teximage_error(dims, target, level, internal_format, width, height, depth, border,
                    format_, type_) -> int:
    """texture_error_check's order: target, level, border, sizes < 0, then the format, type and
    internal format (pixel_unpack.check_tex_image)."""
    if target not in IMAGE_TARGETS[dims]:
        return GL_INVALID_ENUM
    if level < 0 or level >= _max_levels(target):
        return GL_INVALID_VALUE
    if border not in (0, 1):
        return GL_INVALID_VALUE
    if width < 0 or height < 0 or depth < 0:
        return GL_INVALID_VALUE
    return pixel_unpack.check_tex_image(internal_format, format_, type_, f"glTexImage{dims}D")


def _known_internal_format(internal_format) -> bool:
    return pixel_unpack.base_format(internal_format) is not None


# ---------------------------------------------------------------------------------------------
# images: storing

class _StrippedUnpack:
    """The unpack state with a border skipped (Mesa's strip_texture_border), for unpack_image."""

    def __init__(self, state, unpack):
        self._state, self.unpack = state, unpack

    def __getattr__(self, name):
        return getattr(self._state, name)


def _strip_border(state, width, height, depth):
    """Mesa's strip_texture_border: the sizes without the border (the width always; the height
    and depth where they are at least 3) and the unpack state that skips it."""
    unpack = copy.copy(state.unpack)
    unpack.row_length = unpack.row_length or width
    unpack.image_height = unpack.image_height or height
    unpack.skip_pixels += 1
    width -= 2
    if height >= 3:
        unpack.skip_rows += 1
        height -= 2
    if depth >= 3:
        unpack.skip_images += 1
        depth -= 2
    return _StrippedUnpack(state, unpack), width, height, depth


def _new_image(state, internal_format, width, height, depth, format_, type_, pixels, func,
               unpack_state) -> TextureImage:
    """The TextureImage of a client image (`pixels` as PyOpenGL converted it), stored as Mesa
    stores it; data None gives an image of zeros as stored (GL leaves it undefined), one texel
    broadcast, which takes no memory until a sub-image writes it (_write_region copies it)."""
    swapped = bool(state.unpack.swap_bytes)
    sizes = pixel_unpack.texel_sizes(internal_format, format_, type_, swapped)
    if pixels is None:
        zero = pixel_unpack.store(internal_format, np.zeros((1, 1, 1, 4), np.float32))
        texels = np.broadcast_to(zero.texels.reshape(4), (depth, height, width, 4))
        stored = pixel_unpack.stored_format(internal_format, format_, type_, swapped)
        return TextureImage(width, height, depth, 0, internal_format, zero.base_format, texels,
                            stored, sizes)
    rgba = pixel_unpack.unpack_image(unpack_state, width, height, depth, format_, type_, pixels,
                                     what=func.__name__)
    stored = pixel_unpack.store(internal_format, rgba)
    return TextureImage(width, height, depth, 0, internal_format, stored.base_format, stored.texels,
                        stored.stored_format, sizes, stored.stored)


def _generate_mipmaps(obj, level):
    """GL_GENERATE_MIPMAP after a change to the base level (Mesa's check_gen_mipmap)."""
    if obj.generate_mipmap and level == obj.base_level and level < obj.max_level:
        from . import mipmap
        mipmap.generate_mipmaps(obj, level)


def _converted_pixels(func, args, type_, pixels, rank):
    """(context or None inside glBegin/glEnd, the pixels as PyOpenGL's image converter hands
    them to GL: its pack settings made, KeyError for a type it has no array type for)."""
    ctx = _ctx()
    if ctx.begin_mode is not None:      # PyOpenGL's glPixelStorei calls fail there: no pack change
        pixel_unpack.data_bytes(pixels, type_)
        _outside(ctx, func, args)
        return None, None
    pixels = pixel_unpack.pyopengl_pixels(ctx.state, rank, pixels, type_)
    return (None if _outside(ctx, func, args) else ctx), pixels


def _tex_image(func, dims, args, target, level, internal_format, width, height, depth, border,
               format_, type_, pixels):
    ctx, pixels = _converted_pixels(func, args, type_, pixels, dims + 1)
    if ctx is None:
        return
    state = ctx.state
    target, level, internal_format = int(target), int(level), int(internal_format)
    width, height, depth, border = int(width), int(height), int(depth), int(border)
    code = _teximage_error(dims, target, level, internal_format, width, height, depth, border,
                           format_, type_)
    if code:
        return _error(ctx, code, func, args)
    fine = (_legal_dimensions(target, level, width, height, depth, border)
            and _fits(target, internal_format, width, height, depth))
    obj = _image_object(state, target)
    if target in PROXIES:
        image = None
        if fine:
            swapped = bool(state.unpack.swap_bytes)
            image = TextureImage(width, height, depth, border, internal_format,
                                 pixel_unpack.base_format(internal_format), None,
                                 pixel_unpack.stored_format(internal_format, format_, type_, swapped),
                                 pixel_unpack.texel_sizes(internal_format, format_, type_, swapped))
        obj.set_image(level, image)
        return
    if not _legal_dimensions(target, level, width, height, depth, border):
        return _error(ctx, GL_INVALID_VALUE, func, args)
    if not fine:
        return _error(ctx, GL_OUT_OF_MEMORY, func, args)
    unpack_state = state
    if border:
        unpack_state, width, height, depth = _strip_border(state, width, height, depth)
    image = _new_image(state, internal_format, width, height, depth, format_, type_, pixels, func,
                       unpack_state)
    obj.set_image(level, image, _face(target))
    _generate_mipmaps(obj, level)
    state.touch()


def glTexImage1D(target, level, internalformat, width, border, format, type, pixels):
    args = (target, level, internalformat, width, border, format, type, pixels)
    _tex_image(glTexImage1D, 1, args, target, level, internalformat, width, 1, 1, border,
               format, type, pixels)


def glTexImage2D(target, level, internalformat, width, height, border, format, type, pixels):
    args = (target, level, internalformat, width, height, border, format, type, pixels)
    _tex_image(glTexImage2D, 2, args, target, level, internalformat, width, height, 1, border,
               format, type, pixels)


def glTexImage3D(target, level, internalformat, width, height, depth, border, format, type, pixels):
    args = (target, level, internalformat, width, height, depth, border, format, type, pixels)
    _tex_image(glTexImage3D, 3, args, target, level, internalformat, width, height, depth, border,
               format, type, pixels)


# ---------------------------------------------------------------------------------------------
# sub-images and copies

SUB_TARGETS = {1: (C.GL_TEXTURE_1D,), 2: (C.GL_TEXTURE_2D, *CUBE_FACES), 3: (C.GL_TEXTURE_3D,)}


def _subimage_region_error(dims, image, offsets, sizes) -> int:
    """error_check_subtexture_dimensions: each offset >= -border and offset + size <= the size."""
    extents = (image.width, image.height, image.depth)[:dims]
    for offset, size, extent in zip(offsets, sizes, extents):
        if offset < -image.border or offset + size > extent:
            return GL_INVALID_VALUE
    return 0


def _write_region(state, obj, target, level, image, offsets, stored):
    """Put a StoredImage (pixel_unpack.store) into the image at (x, y, z) offsets (1D/2D pad
    with 0): its texels, and its stored channels where the image keeps them (an image made
    without data gets them now, from its texels, so that glGetTexImage reads what was written)."""
    x, y, z = (list(offsets) + [0, 0])[:3]
    d, h, w = stored.texels.shape[:3]
    if image.texels.flags.writeable is False:
        image.texels = image.texels.copy()
    image.texels[z:z + d, y:y + h, x:x + w] = stored.texels
    if image.stored is None:
        image.stored = pixel_unpack.stored_channels(image)
    image.stored[z:z + d, y:y + h, x:x + w] = stored.stored
    obj.changed()
    _generate_mipmaps(obj, level)
    state.touch()


def _tex_sub_image(func, dims, args, target, level, offsets, sizes, format_, type_, pixels):
    ctx, pixels = _converted_pixels(func, args, type_, pixels, dims + 1)
    if ctx is None:
        return
    state = ctx.state
    target, level = int(target), int(level)
    offsets, sizes = [int(v) for v in offsets], [int(v) for v in sizes]
    if target not in SUB_TARGETS[dims]:
        return _error(ctx, GL_INVALID_ENUM, func, args)
    if level < 0 or level >= _max_levels(target):
        return _error(ctx, GL_INVALID_VALUE, func, args)
    if any(size < 0 for size in sizes):
        return _error(ctx, GL_INVALID_VALUE, func, args)
    obj = _image_object(state, target)
    image = obj.image(level, _face(target))
    if image is None:
        return _error(ctx, GL_INVALID_OPERATION, func, args)
    code = pixel_unpack.check_tex_image(image.internal_format, format_, type_, func.__name__)
    code = code or _subimage_region_error(dims, image, offsets, sizes)
    if code:
        return _error(ctx, code, func, args)
    w, h, d = (sizes + [1, 1])[:3]
    if w == 0 or h == 0 or d == 0:
        return
    rgba = pixel_unpack.unpack_image(state, w, h, d, format_, type_, pixels, what=func.__name__)
    stored = pixel_unpack.store(image.internal_format, rgba, image.stored_format)
    _write_region(state, obj, target, level, image, offsets, stored)


def glTexSubImage1D(target, level, xoffset, width, format, type, pixels):
    args = (target, level, xoffset, width, format, type, pixels)
    _tex_sub_image(glTexSubImage1D, 1, args, target, level, (xoffset,), (width,), format, type, pixels)


def glTexSubImage2D(target, level, xoffset, yoffset, width, height, format, type, pixels):
    args = (target, level, xoffset, yoffset, width, height, format, type, pixels)
    _tex_sub_image(glTexSubImage2D, 2, args, target, level, (xoffset, yoffset), (width, height),
                   format, type, pixels)


def glTexSubImage3D(target, level, xoffset, yoffset, zoffset, width, height, depth, format, type, pixels):
    args = (target, level, xoffset, yoffset, zoffset, width, height, depth, format, type, pixels)
    _tex_sub_image(glTexSubImage3D, 3, args, target, level, (xoffset, yoffset, zoffset),
                   (width, height, depth), format, type, pixels)


# Stored formats whose channels llvmpipe's copy (a blit from the RGBA8 colour buffer) fills
# with the top bits of each 8-bit value, where glTexImage rounds: measured for every 1.x
# internal format over all 256 values. The others agree with glTexImage's conversion, but for
# GL_R3_G3_B2, whose copy follows neither rule (24 of 256 values a channel differ from rounding).
TRUNCATING_COPIES = {C.GL_RGB5_A1: (5, 5, 5, 1), C.GL_RGB5: (5, 5, 5, 8)}


def _copied(ctx, internal_format, x, y, width, height, stored_as=None):
    """The read buffer's colour in (x, y, width, height) stored as an image of
    `internal_format` (or of a sub-image's `stored_as` format) as glCopyTex* stores it: pixels
    outside the framebuffer read as 0; with pixel transfer on, Mesa's float path."""
    colour = ctx.framebuffer.read(int(x), int(y), int(width), int(height), "color")
    colour = colour.reshape(1, int(height), int(width), 4).astype(np.int64)
    transfer = ctx.state.pixel_transfer
    sized = stored_as or pixel_unpack.stored_format(internal_format)
    if sized in TRUNCATING_COPIES and not pixel_pack.colour_transfer(transfer):
        bits = np.array(TRUNCATING_COPIES[sized])
        rgba = (colour >> (8 - bits)).astype(np.float32) / ((1 << bits) - 1).astype(np.float32)
    else:
        rgba = pixel_unpack.transfer_colour(colour.astype(np.float32) * np.float32(1.0 / 255.0), transfer)
    return pixel_unpack.store(internal_format, rgba, stored_as)


def _clip_to_framebuffer(ctx, x, y, width, height, offsets):
    """Mesa's _mesa_clip_copytexsubimage: the source rectangle cut to the framebuffer, the
    destination offsets moved with it; None when nothing is left."""
    fb_width, fb_height = ctx.framebuffer.width, ctx.framebuffer.height
    x0, y0 = max(x, 0), max(y, 0)
    x1, y1 = min(x + width, fb_width), min(y + height, fb_height)
    if x1 <= x0 or y1 <= y0:
        return None
    offsets = list(offsets)
    offsets[0] += x0 - x
    if len(offsets) > 1:
        offsets[1] += y0 - y
    return x0, y0, x1 - x0, y1 - y0, offsets


LEGACY_COMPONENT_COUNTS = (1, 2, 3, 4)


def _copy_tex_image(func, dims, args, target, level, internal_format, x, y, width, height, border):
    ctx = _setter(func, args)
    if ctx is None:
        return
    state = ctx.state
    target, level, internal_format = int(target), int(level), int(internal_format)
    width, height, border = int(width), int(height), int(border)
    if target not in SUB_TARGETS[dims]:
        return _error(ctx, GL_INVALID_ENUM, func, args)
    if level < 0 or level >= _max_levels(target):
        return _error(ctx, GL_INVALID_VALUE, func, args)
    if border not in (0, 1):
        return _error(ctx, GL_INVALID_VALUE, func, args)
    # the component counts 1-4 that glTexImage takes are no internal format of a copy (OpenGL
    # 2.1 3.8.2; Mesa's copytexture_error_check)
    if internal_format in LEGACY_COMPONENT_COUNTS or pixel_unpack.base_format(internal_format) is None:
        return _error(ctx, GL_INVALID_ENUM, func, args)
    if reads_no_colour(state):          # glReadBuffer(GL_NONE): no colour to copy
        return _error(ctx, GL_INVALID_OPERATION, func, args)
    if not _legal_dimensions(target, level, width, height, 1, border):
        return _error(ctx, GL_INVALID_VALUE, func, args)
    if not _fits(target, internal_format, width, height, 1):
        return _error(ctx, GL_OUT_OF_MEMORY, func, args)
    x, y = int(x) + border, int(y) + (border if dims > 1 else 0)
    width -= 2 * border
    if dims > 1:
        height -= 2 * border
    stored = _copied(ctx, internal_format, x, y, width, height)
    obj = _image_object(state, target)
    image = TextureImage(width, height, 1, 0, internal_format, stored.base_format, stored.texels,
                         stored.stored_format, pixel_unpack.texel_sizes(internal_format), stored.stored)
    obj.set_image(level, image, _face(target))
    _generate_mipmaps(obj, level)
    state.touch()


def glCopyTexImage1D(target, level, internalformat, x, y, width, border):
    args = (target, level, internalformat, x, y, width, border)
    _copy_tex_image(glCopyTexImage1D, 1, args, target, level, internalformat, x, y, width, 1, border)


def glCopyTexImage2D(target, level, internalformat, x, y, width, height, border):
    args = (target, level, internalformat, x, y, width, height, border)
    _copy_tex_image(glCopyTexImage2D, 2, args, target, level, internalformat, x, y, width, height, border)


def _copy_tex_sub_image(func, dims, args, target, level, offsets, x, y, width, height):
    ctx = _setter(func, args)
    if ctx is None:
        return
    state = ctx.state
    target, level = int(target), int(level)
    offsets, width, height = [int(v) for v in offsets], int(width), int(height)
    if target not in SUB_TARGETS[dims]:
        return _error(ctx, GL_INVALID_ENUM, func, args)
    if level < 0 or level >= _max_levels(target):
        return _error(ctx, GL_INVALID_VALUE, func, args)
    obj = _image_object(state, target)
    image = obj.image(level, _face(target))
    if image is None or reads_no_colour(state):     # glReadBuffer(GL_NONE): no colour
        return _error(ctx, GL_INVALID_OPERATION, func, args)
    sizes = [width, height, 1][:dims]
    if width < 0 or height < 0:
        return _error(ctx, GL_INVALID_VALUE, func, args)
    if _subimage_region_error(dims, image, offsets, sizes):
        return _error(ctx, GL_INVALID_VALUE, func, args)
    if width == 0 or height == 0:
        return
    clipped = _clip_to_framebuffer(ctx, int(x), int(y), width, height if dims > 1 else 1, offsets)
    if clipped is None:
        return
    x, y, width, height, offsets = clipped
    stored = _copied(ctx, image.internal_format, x, y, width, height, image.stored_format)
    _write_region(state, obj, target, level, image, offsets, stored)


def glCopyTexSubImage1D(target, level, xoffset, x, y, width):
    args = (target, level, xoffset, x, y, width)
    _copy_tex_sub_image(glCopyTexSubImage1D, 1, args, target, level, (xoffset,), x, y, width, 1)


def glCopyTexSubImage2D(target, level, xoffset, yoffset, x, y, width, height):
    args = (target, level, xoffset, yoffset, x, y, width, height)
    _copy_tex_sub_image(glCopyTexSubImage2D, 2, args, target, level, (xoffset, yoffset), x, y,
                        width, height)


def glCopyTexSubImage3D(target, level, xoffset, yoffset, zoffset, x, y, width, height):
    args = (target, level, xoffset, yoffset, zoffset, x, y, width, height)
    _copy_tex_sub_image(glCopyTexSubImage3D, 3, args, target, level, (xoffset, yoffset, zoffset),
                        x, y, width, height)


# ---------------------------------------------------------------------------------------------
# parameters

FILTERS = (C.GL_NEAREST, C.GL_LINEAR)
MIN_FILTERS = (*FILTERS, C.GL_NEAREST_MIPMAP_NEAREST, C.GL_LINEAR_MIPMAP_NEAREST,
               C.GL_NEAREST_MIPMAP_LINEAR, C.GL_LINEAR_MIPMAP_LINEAR)
# GL_CLAMP, REPEAT, CLAMP_TO_EDGE, CLAMP_TO_BORDER, MIRRORED_REPEAT and the mirror-clamp modes of
# ATI_texture_mirror_once / EXT_texture_mirror_clamp, which llvmpipe lists
WRAPS = (C.GL_CLAMP, C.GL_REPEAT, C.GL_CLAMP_TO_EDGE, C.GL_CLAMP_TO_BORDER, C.GL_MIRRORED_REPEAT,
         0x8742, 0x8743, 0x8912)
COMPARE_MODES = (C.GL_NONE, C.GL_COMPARE_R_TO_TEXTURE)
COMPARE_FUNCS = tuple(range(C.GL_NEVER, C.GL_ALWAYS + 1))
DEPTH_MODES = (C.GL_LUMINANCE, C.GL_INTENSITY, C.GL_ALPHA, C.GL_RED)
# enum parameters: pname -> (field, the values Mesa takes)
ENUM_PARAMETERS = {C.GL_TEXTURE_MIN_FILTER: ("min_filter", MIN_FILTERS),
                   C.GL_TEXTURE_MAG_FILTER: ("mag_filter", FILTERS),
                   C.GL_TEXTURE_WRAP_S: ("wrap_s", WRAPS), C.GL_TEXTURE_WRAP_T: ("wrap_t", WRAPS),
                   C.GL_TEXTURE_WRAP_R: ("wrap_r", WRAPS),
                   C.GL_TEXTURE_COMPARE_MODE: ("compare_mode", COMPARE_MODES),
                   C.GL_TEXTURE_COMPARE_FUNC: ("compare_func", COMPARE_FUNCS),
                   C.GL_DEPTH_TEXTURE_MODE: ("depth_mode", DEPTH_MODES)}
LEVEL_PARAMETERS = {C.GL_TEXTURE_BASE_LEVEL: "base_level", C.GL_TEXTURE_MAX_LEVEL: "max_level"}
FLOAT_PARAMETERS = {C.GL_TEXTURE_MIN_LOD: "min_lod", C.GL_TEXTURE_MAX_LOD: "max_lod",
                    C.GL_TEXTURE_LOD_BIAS: "lod_bias", C.GL_TEXTURE_PRIORITY: "priority"}
PARAMETER_TARGETS = TARGETS


def _rounded_int(value: float) -> int:
    """glTexParameterf's integer of a float for an integer pname (Mesa's _mesa_texture_parameterf):
    rounded half away from zero, clamped to the GLint range (NaN: INT_MIN, the C cast)."""
    if value > 0:
        return INT_MAX if value > INT_MAX else math.trunc(value + 0.5)
    if value < -INT_MAX - 1:
        return -INT_MAX - 1
    return queries.c_int(value - 0.5).item()


def _set_parameter(ctx, func, args, target, pname, values, to_int):
    """Mesa's set_tex_parameter{i,f}: `values` four numbers (the scalar forms pad with 0),
    `to_int` how the first becomes the integer of an integer pname."""
    if target not in PARAMETER_TARGETS:
        return _error(ctx, GL_INVALID_ENUM, func, args)
    obj = ctx.state.textures.unit.bound[target]
    first = values[0]
    ivalue = to_int(first)
    if pname in ENUM_PARAMETERS:
        name, choices = ENUM_PARAMETERS[pname]
        if ivalue not in choices:
            return _error(ctx, GL_INVALID_ENUM, func, args)
        setattr(obj, name, ivalue)
    elif pname in LEVEL_PARAMETERS:
        if ivalue < 0:
            return _error(ctx, GL_INVALID_VALUE, func, args)
        setattr(obj, LEVEL_PARAMETERS[pname], ivalue)
    elif pname == C.GL_GENERATE_MIPMAP:
        obj.generate_mipmap = bool(ivalue)
    elif pname in FLOAT_PARAMETERS:
        value = float(np.float32(first))
        setattr(obj, FLOAT_PARAMETERS[pname], _clamp01(value) if pname == C.GL_TEXTURE_PRIORITY else value)
    elif pname == C.GL_TEXTURE_BORDER_COLOR:
        obj.border_color = tuple(float(np.float32(v)) for v in values[:4])
    else:
        return _error(ctx, GL_INVALID_ENUM, func, args)
    obj.changed()
    ctx.state.touch()


def _truncated_int(value: float) -> int:
    """The C cast (GLint) of a float (glTexParameterfv): NaN and what does not fit: INT_MIN."""
    return queries.c_int(value).item()


def _scalar_parameter(func, target, pname, param, integer):
    args = (target, pname, param)
    ctx = _setter(func, args)
    if ctx is None:
        return
    if pname == C.GL_TEXTURE_BORDER_COLOR and target in PARAMETER_TARGETS:
        return _error(ctx, GL_INVALID_ENUM, func, args)        # not a scalar pname
    value = int(param) if integer else _as_float(param)
    _set_parameter(ctx, func, args, target, pname, [value, 0, 0, 0], int if integer else _rounded_int)


def glTexParameteri(target, pname, param):
    _scalar_parameter(glTexParameteri, target, pname, param, True)


def glTexParameterf(target, pname, param):
    _scalar_parameter(glTexParameterf, target, pname, param, False)


def _padded(values, n=4):
    values = list(values[:n])
    return values + [0] * (n - len(values))


def glTexParameterfv(target, pname, params):
    values = _arguments.as_array(params, _arguments.GLfloat).reshape(-1).tolist()
    args = (target, pname, params)
    ctx = _setter(glTexParameterfv, args)
    if ctx is not None:
        _set_parameter(ctx, glTexParameterfv, args, target, pname, _padded(values), _truncated_int)


def glTexParameteriv(target, pname, params):
    """Integers as Mesa's glTexParameteriv passes them on: the border colour through
    INT_TO_FLOAT, float pnames as (GLfloat), the rest as they are."""
    values = _arguments.as_array(params, _arguments.GLint).reshape(-1).tolist()
    args = (target, pname, params)
    ctx = _setter(glTexParameteriv, args)
    if ctx is None:
        return
    if pname == C.GL_TEXTURE_BORDER_COLOR:
        values = [_int_to_float(v) for v in values]
        return _set_parameter(ctx, glTexParameteriv, args, target, pname, _padded(values), _truncated_int)
    if pname in FLOAT_PARAMETERS:
        return _set_parameter(ctx, glTexParameteriv, args, target, pname,
                              _padded([_as_float(v) for v in values]), _truncated_int)
    _set_parameter(ctx, glTexParameteriv, args, target, pname, _padded(values), int)


def glTexParameter(target, pname, parameter):
    """PyOpenGL's convenience form: an int or float scalar, or an array."""
    if isinstance(parameter, float):
        return glTexParameterf(target, pname, parameter)
    if isinstance(parameter, int):
        return glTexParameteri(target, pname, parameter)
    return glTexParameterfv(target, pname, parameter)


def _parameter_values(obj, pname):
    """(stored values, type of state/queries.py) of glGetTexParameter's `pname`, or None."""
    if pname in ENUM_PARAMETERS:
        return (getattr(obj, ENUM_PARAMETERS[pname][0]),), queries.INT
    if pname in LEVEL_PARAMETERS:
        return (getattr(obj, LEVEL_PARAMETERS[pname]),), queries.INT
    if pname == C.GL_GENERATE_MIPMAP:
        return (int(obj.generate_mipmap),), queries.INT
    if pname == C.GL_TEXTURE_RESIDENT:
        return (1,), queries.INT
    if pname == C.GL_TEXTURE_PRIORITY:
        return (obj.priority,), queries.NORM
    if pname in FLOAT_PARAMETERS:
        return (getattr(obj, FLOAT_PARAMETERS[pname]),), queries.FLOAT
    if pname == C.GL_TEXTURE_BORDER_COLOR:
        # answered clamped: GL_CLAMP_FRAGMENT_COLOR is FIXED_ONLY and the framebuffer fixed-point
        return tuple(_clamp01(v) for v in obj.border_color), queries.NORM
    return None


def _get_parameter(func, target, pname, form):
    size = queries.shape(pname)          # KeyError for a pname PyOpenGL does not know
    result = np.zeros(int(np.prod(size)), dtype=queries.DTYPES[form])
    ctx = _query_context(func, (target, pname))
    if ctx is not None:
        found = None
        if target not in PARAMETER_TARGETS:
            _error(ctx, GL_INVALID_ENUM, func, (target, pname))
        else:
            found = _parameter_values(ctx.state.textures.unit.bound[target], pname)
            if found is None:
                _error(ctx, GL_INVALID_ENUM, func, (target, pname))
        if found is not None:
            values, kind = found
            if kind == queries.FLOAT and form == "i":
                kind = queries.FLOAT          # IROUND, as lroundf
            stored = np.asarray(values, dtype=queries._STORAGE[kind])
            result = queries.convert(stored, kind, form)
    return queries.result(result, pname)


def glGetTexParameterfv(target, pname):
    return _get_parameter(glGetTexParameterfv, target, pname, "f")


def glGetTexParameteriv(target, pname):
    return _get_parameter(glGetTexParameteriv, target, pname, "i")


# ---------------------------------------------------------------------------------------------
# level parameters

LEVEL_QUERY_TARGETS = (C.GL_TEXTURE_1D, C.GL_TEXTURE_2D, C.GL_TEXTURE_3D, *CUBE_FACES, *PROXIES)
_SIZE_PNAMES = (C.GL_TEXTURE_RED_SIZE, C.GL_TEXTURE_GREEN_SIZE, C.GL_TEXTURE_BLUE_SIZE,
                C.GL_TEXTURE_ALPHA_SIZE, C.GL_TEXTURE_LUMINANCE_SIZE, C.GL_TEXTURE_INTENSITY_SIZE,
                C.GL_TEXTURE_DEPTH_SIZE)


LEVEL_PNAMES = (C.GL_TEXTURE_WIDTH, C.GL_TEXTURE_HEIGHT, C.GL_TEXTURE_DEPTH, C.GL_TEXTURE_INTERNAL_FORMAT,
                C.GL_TEXTURE_BORDER, *_SIZE_PNAMES, C.GL_TEXTURE_COMPRESSED)


def _level_value(image, pname):
    if pname == C.GL_TEXTURE_WIDTH:
        return image.width
    if pname == C.GL_TEXTURE_HEIGHT:
        return image.height
    if pname == C.GL_TEXTURE_DEPTH:
        return image.depth
    if pname == C.GL_TEXTURE_INTERNAL_FORMAT:        # = GL_TEXTURE_COMPONENTS
        return image.internal_format
    if pname == C.GL_TEXTURE_BORDER:
        return image.border
    if pname in _SIZE_PNAMES:
        return image.sizes[pname]
    if pname == C.GL_TEXTURE_COMPRESSED:
        return 0
    return None


def _get_level_parameter(func, target, level, pname, form):
    """glGetTexLevelParameter: one value (PyOpenGL's scalar). A level without an image answers
    0, and GL_RGBA for its internal format."""
    queries.shape(pname)                 # KeyError for a pname PyOpenGL does not know
    args = (target, level, pname)
    value = 0
    ctx = _query_context(func, args)
    if ctx is not None:
        level = int(level)
        if target not in LEVEL_QUERY_TARGETS:
            _error(ctx, GL_INVALID_ENUM, func, args)
        elif level < 0 or level >= _max_levels(target):
            _error(ctx, GL_INVALID_VALUE, func, args)
        else:
            image = _image_object(ctx.state, int(target)).image(level, _face(target))
            if pname not in LEVEL_PNAMES:
                _error(ctx, GL_INVALID_ENUM, func, args)
            elif image is None:
                value = C.GL_RGBA if pname == C.GL_TEXTURE_INTERNAL_FORMAT else 0
            else:
                value = _level_value(image, pname)
    return np.float32(value) if form == "f" else np.int32(value)


def glGetTexLevelParameteriv(target, level, pname):
    return _get_level_parameter(glGetTexLevelParameteriv, target, level, pname, "i")


def glGetTexLevelParameterfv(target, level, pname):
    return _get_level_parameter(glGetTexLevelParameterfv, target, level, pname, "f")


# ---------------------------------------------------------------------------------------------
# reading images back

GET_IMAGE_TARGETS = (C.GL_TEXTURE_1D, C.GL_TEXTURE_2D, C.GL_TEXTURE_3D, *CUBE_FACES)
READ_FORMATS = (*pixel_pack.COLOR_FORMATS, C.GL_LUMINANCE, C.GL_LUMINANCE_ALPHA)


def _place(buffer: np.ndarray, values: np.ndarray, layout):
    """Write `values` (d, h, w, bytes per pixel, uint8) into `buffer` (uint8) at the pack
    layout's offsets; what falls past the end of PyOpenGL's array is dropped, as nothing
    holds it."""
    first, image, row, pixel = layout
    d, h, w, n = values.shape
    offsets = (first + np.arange(d)[:, None, None, None] * image + np.arange(h)[None, :, None, None] * row
               + np.arange(w)[None, None, :, None] * pixel + np.arange(n)[None, None, None, :])
    inside = offsets < buffer.size
    buffer[offsets[inside]] = values[inside]


def _texture_dims(target, level) -> list:
    """The sizes PyOpenGL's glGetTexImage asks for (width; height unless 1D; depth unless 2D),
    through glGetTexLevelParameteriv, whose errors count as GL's."""
    dims = [int(glGetTexLevelParameteriv(target, level, C.GL_TEXTURE_WIDTH))]
    if target != C.GL_TEXTURE_1D:
        dims.append(int(glGetTexLevelParameteriv(target, level, C.GL_TEXTURE_HEIGHT)))
        if target != C.GL_TEXTURE_2D:
            dims.append(int(glGetTexLevelParameteriv(target, level, C.GL_TEXTURE_DEPTH)))
    return dims


def _get_image_error(target, level, format_, type_, image) -> int:
    if target not in GET_IMAGE_TARGETS:
        return GL_INVALID_ENUM
    if level < 0 or level >= _max_levels(target):
        return GL_INVALID_VALUE
    code = pixel_unpack.check_format_type(format_, type_, "glGetTexImage")
    if code:
        return code
    if image is not None and format_ not in READ_FORMATS and format_ != C.GL_COLOR_INDEX:
        return GL_INVALID_OPERATION          # depth or stencil out of a colour texture
    return 0


def glGetTexImage(target, level, format, type, array=None, outputType=bytes):
    """The level's image in `format` and `type`, as PyOpenGL 3.1.10 returns it: bytes for
    GL_UNSIGNED_BYTE, else an array of shape (width[, height[, depth]][, components]) holding
    GL's order; sized from glGetTexLevelParameter, so a missing level gives an empty result.
    PyOpenGL sets the pack alignment to 1 (and the rank's row or image parameters to 0) first.
    The values are pixel_unpack.unstore's (Mesa's conversions from the stored format and its
    rebase of luminance and intensity), without pixel transfer, as Mesa."""
    dtype = pixel_pack.result_dtype(type)                  # KeyError, as PyOpenGL
    ctx = _ctx()
    dims = _texture_dims(target, level)
    pixel_pack.result_shape(format, type, dims[0], 1)        # ValueError, as PyOpenGL
    count = pixel_pack.PYOPENGL_FORMATS[format]
    shape = tuple(dims) + ((count,) if count > 1 and type not in pixel_pack.PACKED_TYPES else ())
    values = np.zeros(shape, dtype=dtype)
    args = (target, level, format, type)
    if not _outside(ctx, glGetTexImage, args):
        state = ctx.state
        pixel_unpack.pyopengl_pixels(state, len(dims) + 1, None, C.GL_UNSIGNED_BYTE)
        image = None
        if target in GET_IMAGE_TARGETS and 0 <= level < _max_levels(target):
            image = _image_object(state, int(target)).image(int(level), _face(target))
        code = _get_image_error(int(target), int(level), format, type, image)
        if code:
            _error(ctx, code, glGetTexImage, args)
        elif image is not None and values.size and format in READ_FORMATS:
            packed = np.ascontiguousarray(pixel_unpack.unstore(image, format, type).astype(dtype))
            pixel_bytes = packed.view(np.uint8).reshape(image.depth, image.height, image.width, -1)
            layout = pixel_unpack.layout(state.pack, image.width, image.height, image.depth,
                                            format, type, three_d=len(dims) == 3)
            _place(values.view(np.uint8).reshape(-1), pixel_bytes, layout)
    return values.tobytes() if type == C.GL_UNSIGNED_BYTE and outputType is bytes else values


# ---------------------------------------------------------------------------------------------
# texture environment

ENV_MODES = (C.GL_MODULATE, C.GL_BLEND, C.GL_DECAL, C.GL_REPLACE, C.GL_ADD, C.GL_COMBINE)
GL_MODULATE_ADD_ATI, GL_MODULATE_SIGNED_ADD_ATI, GL_MODULATE_SUBTRACT_ATI = 0x8744, 0x8745, 0x8746
GL_DOT3_RGB_EXT, GL_DOT3_RGBA_EXT = 0x8740, 0x8741
COMBINE_MODES = (C.GL_REPLACE, C.GL_MODULATE, C.GL_ADD, C.GL_ADD_SIGNED, C.GL_INTERPOLATE,
                 C.GL_SUBTRACT, GL_MODULATE_ADD_ATI, GL_MODULATE_SIGNED_ADD_ATI,
                 GL_MODULATE_SUBTRACT_ATI)
DOT3_MODES = (C.GL_DOT3_RGB, C.GL_DOT3_RGBA, GL_DOT3_RGB_EXT, GL_DOT3_RGBA_EXT)   # RGB only
COMBINE_SOURCES = (C.GL_TEXTURE, C.GL_CONSTANT, C.GL_PRIMARY_COLOR, C.GL_PREVIOUS, C.GL_ZERO,
                   C.GL_ONE, *range(C.GL_TEXTURE0, C.GL_TEXTURE0 + MAX_TEXTURE_UNITS))
SOURCE_PNAMES = {C.GL_SOURCE0_RGB: ("source_rgb", 0), C.GL_SOURCE1_RGB: ("source_rgb", 1),
                 C.GL_SOURCE2_RGB: ("source_rgb", 2), C.GL_SOURCE0_ALPHA: ("source_alpha", 0),
                 C.GL_SOURCE1_ALPHA: ("source_alpha", 1), C.GL_SOURCE2_ALPHA: ("source_alpha", 2)}
OPERAND_PNAMES = {C.GL_OPERAND0_RGB: ("operand_rgb", 0), C.GL_OPERAND1_RGB: ("operand_rgb", 1),
                  C.GL_OPERAND2_RGB: ("operand_rgb", 2), C.GL_OPERAND0_ALPHA: ("operand_alpha", 0),
                  C.GL_OPERAND1_ALPHA: ("operand_alpha", 1), C.GL_OPERAND2_ALPHA: ("operand_alpha", 2)}
RGB_OPERANDS = (C.GL_SRC_COLOR, C.GL_ONE_MINUS_SRC_COLOR, C.GL_SRC_ALPHA, C.GL_ONE_MINUS_SRC_ALPHA)
ALPHA_OPERANDS = (C.GL_SRC_ALPHA, C.GL_ONE_MINUS_SRC_ALPHA)
SCALE_PNAMES = {C.GL_RGB_SCALE: "rgb_scale", C.GL_ALPHA_SCALE: "alpha_scale"}
GL_POINT_SPRITE, GL_COORD_REPLACE = 0x8861, 0x8862


def _replace_item(values: tuple, index: int, value) -> tuple:
    return values[:index] + (value,) + values[index + 1:]


def _env_value_error(env, pname, values) -> int | None:
    """Set GL_TEXTURE_ENV's `pname` from four floats; the error code, 0, or None for a bad pname."""
    mode = queries.c_int(values[0]).item()          # (GLenum) (GLint) param[0]
    if pname == C.GL_TEXTURE_ENV_MODE:
        if mode not in ENV_MODES:
            return GL_INVALID_ENUM
        env.mode = mode
    elif pname == C.GL_TEXTURE_ENV_COLOR:
        env.color = tuple(float(np.float32(v)) for v in values[:4])
    elif pname in (C.GL_COMBINE_RGB, C.GL_COMBINE_ALPHA):
        if mode not in COMBINE_MODES and not (mode in DOT3_MODES and pname == C.GL_COMBINE_RGB):
            return GL_INVALID_ENUM
        setattr(env, "combine_rgb" if pname == C.GL_COMBINE_RGB else "combine_alpha", mode)
    elif pname in SOURCE_PNAMES:
        if mode not in COMBINE_SOURCES:
            return GL_INVALID_ENUM
        name, index = SOURCE_PNAMES[pname]
        setattr(env, name, _replace_item(getattr(env, name), index, mode))
    elif pname in OPERAND_PNAMES:
        name, index = OPERAND_PNAMES[pname]
        if mode not in (RGB_OPERANDS if name == "operand_rgb" else ALPHA_OPERANDS):
            return GL_INVALID_ENUM
        setattr(env, name, _replace_item(getattr(env, name), index, mode))
    elif pname in SCALE_PNAMES:
        if float(np.float32(values[0])) not in (1.0, 2.0, 4.0):
            return GL_INVALID_VALUE
        setattr(env, SCALE_PNAMES[pname], float(np.float32(values[0])))
    else:
        return None
    return 0


def _tex_env(func, target, pname, values, args):
    """Mesa's glTexEnvfv on four floats."""
    ctx = _setter(func, args)
    if ctx is None:
        return
    textures = ctx.state.textures
    if target == C.GL_TEXTURE_ENV:
        if not textures.fixed_function:
            return                            # Mesa ignores it past the fixed-function units
        env = copy.copy(textures.unit.env)
        code = _env_value_error(env, pname, values)
        if code:
            return _error(ctx, code, func, args)
        if code is None:
            return _error(ctx, GL_INVALID_ENUM, func, args)
        textures.unit.env = env
    elif target == C.GL_TEXTURE_FILTER_CONTROL:
        if pname != C.GL_TEXTURE_LOD_BIAS:
            return _error(ctx, GL_INVALID_ENUM, func, args)
        textures.unit.env.lod_bias = float(np.float32(values[0]))
    elif target == GL_POINT_SPRITE:
        if pname != GL_COORD_REPLACE:
            return _error(ctx, GL_INVALID_ENUM, func, args)
        if not textures.fixed_function:
            return _error(ctx, GL_INVALID_OPERATION, func, args)
        flag = queries.c_int(values[0]).item()
        if flag not in (0, 1):
            return _error(ctx, GL_INVALID_VALUE, func, args)
        textures.unit.env.coord_replace = bool(flag)
    else:
        return _error(ctx, GL_INVALID_ENUM, func, args)
    ctx.state.touch()


def glTexEnvf(target, pname, param):
    _tex_env(glTexEnvf, target, pname, [_as_float(param), 0.0, 0.0, 0.0], (target, pname, param))


def glTexEnvi(target, pname, param):
    _tex_env(glTexEnvi, target, pname, [_as_float(int(param)), 0.0, 0.0, 0.0], (target, pname, param))


def glTexEnvfv(target, pname, params):
    values = _arguments.as_array(params, _arguments.GLfloat).reshape(-1).tolist()
    _tex_env(glTexEnvfv, target, pname, _padded(values, 4), (target, pname, params))


def glTexEnviv(target, pname, params):
    """The colour through INT_TO_FLOAT, the rest as (GLfloat), as Mesa's glTexEnviv converts."""
    values = _arguments.as_array(params, _arguments.GLint).reshape(-1).tolist()
    if pname == C.GL_TEXTURE_ENV_COLOR:
        values = [_int_to_float(v) for v in values]
    else:
        values = [_as_float(v) for v in values[:1]]
    _tex_env(glTexEnviv, target, pname, _padded(values, 4), (target, pname, params))


def _env_query_value(env, pname):
    if pname == C.GL_TEXTURE_ENV_MODE:
        return env.mode
    if pname == C.GL_COMBINE_RGB:
        return env.combine_rgb
    if pname == C.GL_COMBINE_ALPHA:
        return env.combine_alpha
    if pname in SOURCE_PNAMES:
        name, index = SOURCE_PNAMES[pname]
        return getattr(env, name)[index]
    if pname in OPERAND_PNAMES:
        name, index = OPERAND_PNAMES[pname]
        return getattr(env, name)[index]
    if pname in SCALE_PNAMES:
        return getattr(env, SCALE_PNAMES[pname])
    return None


def _get_tex_env(func, target, pname, form):
    size = queries.shape(pname)          # KeyError for a pname PyOpenGL does not know
    result = np.zeros(int(np.prod(size)), dtype=queries.DTYPES[form])
    args = (target, pname)
    ctx = _query_context(func, args)
    if ctx is not None:
        textures = ctx.state.textures
        values, kind = None, queries.INT
        if target == C.GL_TEXTURE_ENV:
            if not textures.fixed_function:
                pass                                   # Mesa answers nothing, no error
            elif pname == C.GL_TEXTURE_ENV_COLOR:
                values, kind = tuple(_clamp01(v) for v in textures.unit.env.color), queries.NORM
            else:
                value = _env_query_value(textures.unit.env, pname)
                if value is None:
                    _error(ctx, GL_INVALID_ENUM, func, args)
                else:
                    values = (value,)
        elif target == C.GL_TEXTURE_FILTER_CONTROL and pname == C.GL_TEXTURE_LOD_BIAS:
            values, kind = (textures.unit.env.lod_bias,), "trunc"
        else:
            _error(ctx, GL_INVALID_ENUM, func, args)
        if values is not None:
            if kind == "trunc":           # (GLint) of the float
                result = (queries.c_int(values) if form == "i"
                          else np.asarray(values, dtype=np.float32))
            else:
                result = queries.convert(np.asarray(values, dtype=queries._STORAGE[kind]), kind, form)
    return queries.result(np.asarray(result).reshape(-1), pname)


def glGetTexEnvfv(target, pname):
    return _get_tex_env(glGetTexEnvfv, target, pname, "f")


def glGetTexEnviv(target, pname):
    return _get_tex_env(glGetTexEnviv, target, pname, "i")


# ---------------------------------------------------------------------------------------------
# texture coordinate generation

TEXGEN_MODES = (C.GL_OBJECT_LINEAR, C.GL_EYE_LINEAR, C.GL_SPHERE_MAP, C.GL_REFLECTION_MAP,
                C.GL_NORMAL_MAP)


def _texgen_mode_legal(coord, mode) -> bool:
    if mode == C.GL_SPHERE_MAP:
        return coord in (C.GL_S, C.GL_T)
    if mode in (C.GL_REFLECTION_MAP, C.GL_NORMAL_MAP):
        return coord != C.GL_Q
    return mode in (C.GL_OBJECT_LINEAR, C.GL_EYE_LINEAR)


def _tex_gen(func, coord, pname, values, args):
    """Mesa's texgenfv on four floats: the unit, then the coordinate, then the pname."""
    ctx = _setter(func, args)
    if ctx is None:
        return
    textures = ctx.state.textures
    if not textures.fixed_function:
        return _error(ctx, GL_INVALID_OPERATION, func, args)
    if coord not in TEXGEN_COORDS:
        return _error(ctx, GL_INVALID_ENUM, func, args)
    texgen = textures.unit.texgen[int(coord)]
    if pname == C.GL_TEXTURE_GEN_MODE:
        mode = queries.c_int(values[0]).item()
        if not _texgen_mode_legal(coord, mode):
            return _error(ctx, GL_INVALID_ENUM, func, args)
        texgen.mode = mode
    elif pname == C.GL_OBJECT_PLANE:
        texgen.object_plane = tuple(float(np.float32(v)) for v in values[:4])
    elif pname == C.GL_EYE_PLANE:
        texgen.eye_plane = eye_plane(ctx.state, values[:4])
    else:
        return _error(ctx, GL_INVALID_ENUM, func, args)
    ctx.state.touch()


def glTexGenf(coord, pname, param):
    _tex_gen(glTexGenf, coord, pname, [_as_float(param), 0.0, 0.0, 0.0], (coord, pname, param))


def glTexGend(coord, pname, param):
    _tex_gen(glTexGend, coord, pname, [_as_float(param), 0.0, 0.0, 0.0], (coord, pname, param))


def glTexGeni(coord, pname, param):
    _tex_gen(glTexGeni, coord, pname, [_as_float(int(param)), 0.0, 0.0, 0.0], (coord, pname, param))


def _vector_tex_gen(name, ctype):
    def tex_gen(coord, pname, params):
        values = _arguments.as_array(params, ctype).reshape(-1).tolist()
        _tex_gen(tex_gen, coord, pname, _padded([_as_float(v) for v in values], 4),
                 (coord, pname, params))
    tex_gen.__name__ = name
    return tex_gen


glTexGenfv = _vector_tex_gen("glTexGenfv", _arguments.GLfloat)
glTexGendv = _vector_tex_gen("glTexGendv", _arguments.GLdouble)
glTexGeniv = _vector_tex_gen("glTexGeniv", _arguments.GLint)


def _get_tex_gen(func, coord, pname, form):
    size = queries.shape(pname)          # KeyError for a pname PyOpenGL does not know
    dtype = {"f": np.float32, "d": np.float64, "i": np.int32}[form]
    result = np.zeros(int(np.prod(size)), dtype=dtype)
    args = (coord, pname)
    ctx = _query_context(func, args)
    if ctx is not None:
        textures = ctx.state.textures
        if not textures.fixed_function:
            _error(ctx, GL_INVALID_OPERATION, func, args)
        elif coord not in TEXGEN_COORDS:
            _error(ctx, GL_INVALID_ENUM, func, args)
        else:
            texgen = textures.unit.texgen[int(coord)]
            values = {C.GL_TEXTURE_GEN_MODE: (texgen.mode,), C.GL_OBJECT_PLANE: texgen.object_plane,
                      C.GL_EYE_PLANE: texgen.eye_plane}.get(pname)
            if values is None:
                _error(ctx, GL_INVALID_ENUM, func, args)
            elif form == "i":
                result = queries.c_int(np.asarray(values, dtype=np.float32))
            else:
                result = np.asarray(values, dtype=np.float32).astype(dtype)
    return queries.result(np.asarray(result).reshape(-1), pname)


def glGetTexGenfv(coord, pname):
    return _get_tex_gen(glGetTexGenfv, coord, pname, "f")


def glGetTexGendv(coord, pname):
    return _get_tex_gen(glGetTexGendv, coord, pname, "d")


def glGetTexGeniv(coord, pname):
    return _get_tex_gen(glGetTexGeniv, coord, pname, "i")


# ---------------------------------------------------------------------------------------------
# C signatures (softrender/arguments.py); None: an array PyOpenGL converts itself

_A = _arguments
_SIGNATURES = {
    "glBindTexture": (_A.GLenum, _A.GLuint), "glIsTexture": (_A.GLuint,),
    "glActiveTexture": (_A.GLenum,), "glClientActiveTexture": (_A.GLenum,),
    "glTexImage1D": (_A.GLenum, _A.GLint, _A.GLint, _A.GLsizei, _A.GLint, _A.GLenum, _A.GLenum, None),
    "glTexImage2D": (_A.GLenum, _A.GLint, _A.GLint, _A.GLsizei, _A.GLsizei, _A.GLint, _A.GLenum,
                     _A.GLenum, None),
    "glTexImage3D": (_A.GLenum, _A.GLint, _A.GLint, _A.GLsizei, _A.GLsizei, _A.GLsizei, _A.GLint,
                     _A.GLenum, _A.GLenum, None),
    "glTexSubImage1D": (_A.GLenum, _A.GLint, _A.GLint, _A.GLsizei, _A.GLenum, _A.GLenum, None),
    "glTexSubImage2D": (_A.GLenum, _A.GLint, _A.GLint, _A.GLint, _A.GLsizei, _A.GLsizei, _A.GLenum,
                        _A.GLenum, None),
    "glTexSubImage3D": (_A.GLenum, _A.GLint, _A.GLint, _A.GLint, _A.GLint, _A.GLsizei, _A.GLsizei,
                        _A.GLsizei, _A.GLenum, _A.GLenum, None),
    "glCopyTexImage1D": (_A.GLenum, _A.GLint, _A.GLenum, _A.GLint, _A.GLint, _A.GLsizei, _A.GLint),
    "glCopyTexImage2D": (_A.GLenum, _A.GLint, _A.GLenum, _A.GLint, _A.GLint, _A.GLsizei, _A.GLsizei,
                         _A.GLint),
    "glCopyTexSubImage1D": (_A.GLenum, _A.GLint, _A.GLint, _A.GLint, _A.GLint, _A.GLsizei),
    "glCopyTexSubImage2D": (_A.GLenum, _A.GLint, _A.GLint, _A.GLint, _A.GLint, _A.GLint, _A.GLsizei,
                            _A.GLsizei),
    "glCopyTexSubImage3D": (_A.GLenum, _A.GLint, _A.GLint, _A.GLint, _A.GLint, _A.GLint, _A.GLint,
                            _A.GLsizei, _A.GLsizei),
    "glTexParameteri": (_A.GLenum, _A.GLenum, _A.GLint), "glTexParameterf": (_A.GLenum, _A.GLenum, _A.GLfloat),
    "glTexParameteriv": (_A.GLenum, _A.GLenum, None), "glTexParameterfv": (_A.GLenum, _A.GLenum, None),
    "glGetTexParameteriv": (_A.GLenum, _A.GLenum), "glGetTexParameterfv": (_A.GLenum, _A.GLenum),
    "glGetTexLevelParameteriv": (_A.GLenum, _A.GLint, _A.GLenum),
    "glGetTexLevelParameterfv": (_A.GLenum, _A.GLint, _A.GLenum),
    "glTexEnvf": (_A.GLenum, _A.GLenum, _A.GLfloat), "glTexEnvi": (_A.GLenum, _A.GLenum, _A.GLint),
    "glTexEnvfv": (_A.GLenum, _A.GLenum, None), "glTexEnviv": (_A.GLenum, _A.GLenum, None),
    "glGetTexEnvfv": (_A.GLenum, _A.GLenum), "glGetTexEnviv": (_A.GLenum, _A.GLenum),
    "glTexGenf": (_A.GLenum, _A.GLenum, _A.GLfloat), "glTexGend": (_A.GLenum, _A.GLenum, _A.GLdouble),
    "glTexGeni": (_A.GLenum, _A.GLenum, _A.GLint),
    "glTexGenfv": (_A.GLenum, _A.GLenum, None), "glTexGendv": (_A.GLenum, _A.GLenum, None),
    "glTexGeniv": (_A.GLenum, _A.GLenum, None),
    "glGetTexGenfv": (_A.GLenum, _A.GLenum), "glGetTexGendv": (_A.GLenum, _A.GLenum),
    "glGetTexGeniv": (_A.GLenum, _A.GLenum),
}
_arguments.apply_signatures(globals(), _SIGNATURES)
glActiveTextureARB, glClientActiveTextureARB = glActiveTexture, glClientActiveTexture

__all__ = [name for name in globals() if name.startswith(("gl", "GL_"))]
