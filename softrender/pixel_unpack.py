"""Client images in: the pixel data of glTexImage*, glTexSubImage*, glDrawPixels, glBitmap and
glPolygonStipple read under the unpack pixel-store state (glPixelStore), converted to values
and put through pixel transfer (glPixelTransfer, glPixelMap) as Mesa 22.3 does it.

    code = check_format_type(format, type, "glTexImage2D")      # a GL error code, or 0
    rgba = unpack_image(state, width, height, depth, format, type, data, what="glTexImage2D")

`unpack_image` returns, for depth images of `height` rows of `width` pixels (1D: height =
depth = 1; 2D: depth = 1), row 0 first (GL's bottom row):
- a colour format (RGBA, RGB, BGR, BGRA, LUMINANCE, LUMINANCE_ALPHA, ALPHA, RED, GREEN, BLUE):
  float32 (depth, height, width, 4) RGBA, missing channels 0 and alpha 1, luminance in R, G and
  B; unsigned normalised types are c / (2^b - 1), signed ones c / (2^(b-1) - 1) clamped to -1,
  GL_FLOAT as it is; then the colour scales and biases, then GL_MAP_COLOR's R_TO_R.. maps.
  Values are not clamped (the caller stores them, clamping as its destination does).
- GL_COLOR_INDEX: the same RGBA, from the indices shifted and offset (GL_INDEX_SHIFT/OFFSET)
  and looked up in the I_TO_R/G/B/A maps (an RGBA context always maps indices).
- GL_DEPTH_COMPONENT: float32 (depth, height, width): the depth scaled, biased, clamped to [0, 1].
- GL_STENCIL_INDEX: int64 (depth, height, width): indices shifted, offset, and mapped through
  S_TO_S under GL_MAP_STENCIL.
- type GL_BITMAP (glBitmap, glPolygonStipple, and COLOR_INDEX/STENCIL_INDEX images): the bits as
  indices 0/1 (then indexed as above), or with format GL_BITMAP the raw bits, uint8.

Data may be bytes, bytearray, str, a numpy array of any dtype (cast to the type's C type as
PyOpenGL casts it), nested lists or tuples, a ctypes array (its memory, as PyOpenGL passes it) or
None (an image of zeros: Mesa's texture store allocates it, undefined in GL). PyOpenGL passes the
pointer without checking its size, so C would read past the end of a short array; here a data
array shorter than the image (with the unpack state's alignment, row length, image height and
skips) raises ImageDataError, a ValueError naming the call and both sizes.

The pixel-store layout is OpenGL 1.5 section 3.6.4: row length l (GL_UNPACK_ROW_LENGTH or the
width), rows of ceil(n s l / a) a bytes (a the alignment, s the element size, n the components;
just n s l when s >= a), images of GL_UNPACK_IMAGE_HEIGHT (or the height) rows, and the skips.
"""
from __future__ import annotations

import ctypes
from typing import NamedTuple

import numpy as np

from . import arguments as _arguments
from . import constants as C
from .pixel_pack import (BASIC_TYPES, COLOR_FORMATS, GL_HALF_FLOAT, INTEGER_FORMATS, LUMINANCE_FORMATS,
                         PACKED_TYPES, map_colours, map_indices)

F32 = np.float32
_INV_255 = F32(1.0 / 255.0)


class ImageDataError(ValueError):
    """The data array is shorter than the image it describes."""


# the C type PyOpenGL casts image data to, per GL type (GL/images.py TYPE_TO_ARRAYTYPE)
_CTYPES = {C.GL_UNSIGNED_BYTE: _arguments.GLubyte, C.GL_BYTE: _arguments.GLbyte,
           C.GL_UNSIGNED_SHORT: _arguments.GLushort, C.GL_SHORT: _arguments.GLshort,
           C.GL_UNSIGNED_INT: _arguments.GLuint, C.GL_INT: _arguments.GLint,
           C.GL_FLOAT: _arguments.GLfloat, GL_HALF_FLOAT: _arguments.GLhalf,
           C.GL_BITMAP: _arguments.GLubyte, C.GL_DOUBLE: _arguments.GLdouble}
# the packed types' C types: by the size of their element
_PACKED_CTYPES = {1: _arguments.GLubyte, 2: _arguments.GLushort, 4: _arguments.GLuint}

GL_ABGR_EXT = 0x8000
# colour format -> the RGBA channels of its components: glReadPixels' and EXT_abgr's
UNPACK_COLOR_FORMATS = {**COLOR_FORMATS, GL_ABGR_EXT: (3, 2, 1, 0)}
# formats an image of each kind may have
INDEX_FORMATS = (C.GL_COLOR_INDEX, C.GL_STENCIL_INDEX)
IMAGE_FORMATS = (*UNPACK_COLOR_FORMATS, *LUMINANCE_FORMATS, C.GL_COLOR_INDEX, C.GL_STENCIL_INDEX,
                 C.GL_DEPTH_COMPONENT)


def components(format_) -> int:
    """Components per pixel of a client image format."""
    if format_ in UNPACK_COLOR_FORMATS:
        return len(UNPACK_COLOR_FORMATS[format_])
    if format_ in LUMINANCE_FORMATS:
        return LUMINANCE_FORMATS[format_]
    return 1


def element_size(type_) -> int:
    """Bytes per element (per pixel for the packed types); GL_BITMAP counts bits (1/8 byte)."""
    if type_ in PACKED_TYPES:
        return np.dtype(PACKED_TYPES[type_][0]).itemsize
    return np.dtype(BASIC_TYPES.get(type_, np.uint8)).itemsize


def check_format_type(format_, type_, what="glTexImage2D") -> int:
    """The GL error Mesa 22.3 gives for a client image of `format_` and `type_` in call `what`
    (glTexImage*, glTexSubImage*, glDrawPixels, ...), 0 if none (_mesa_error_check_format_and_type,
    measured for every pair): for glDrawPixels an integer format is GL_INVALID_OPERATION whatever
    the type (no integer colour buffer); GL_BITMAP takes only COLOR_INDEX and STENCIL_INDEX
    (else GL_INVALID_ENUM); a packed type whose fields do not fit the format (three fields: RGB;
    four: RGBA, BGRA, and ABGR for the 4_4_4_4 and 8_8_8_8 types; or an integer format of as
    many components) is GL_INVALID_OPERATION whatever the format but GL_DEPTH_STENCIL
    (GL_INVALID_ENUM); other unknown types and formats, and a floating-point type with an
    integer format, are GL_INVALID_ENUM. (For a texture, check_tex_image then rejects the
    integer formats.)"""
    if not what.startswith("glTex") and format_ in _INTEGER_FORMATS:
        return C.GL_INVALID_OPERATION
    if type_ == C.GL_BITMAP:
        return 0 if format_ in INDEX_FORMATS else C.GL_INVALID_ENUM
    if type_ in PACKED_TYPES:
        if format_ == _GL_DEPTH_STENCIL:
            return C.GL_INVALID_ENUM
        return 0 if format_ in _packed_formats(type_) else C.GL_INVALID_OPERATION
    if type_ not in BASIC_TYPES:
        return C.GL_INVALID_ENUM
    if format_ in _INTEGER_FORMATS:
        return C.GL_INVALID_ENUM if type_ in (C.GL_FLOAT, GL_HALF_FLOAT) else 0
    return 0 if format_ in IMAGE_FORMATS else C.GL_INVALID_ENUM


_GL_DEPTH_STENCIL = 0x84F9
_GL_RGB_INTEGER, _GL_RGBA_INTEGER, _GL_BGRA_INTEGER = 0x8D98, 0x8D99, 0x8D9B
_INTEGER_FORMATS = (*INTEGER_FORMATS, 0x8D9A, _GL_BGRA_INTEGER)      # and GL_BGR/BGRA_INTEGER


def _packed_formats(type_):
    """The formats a packed type may hold."""
    bits = PACKED_TYPES[type_][1]
    if len(bits) == 3:
        return (C.GL_RGB, _GL_RGB_INTEGER)
    abgr = (GL_ABGR_EXT,) if bits in ((4, 4, 4, 4), (8, 8, 8, 8)) else ()
    return (C.GL_RGBA, C.GL_BGRA, *abgr, _GL_RGBA_INTEGER, _GL_BGRA_INTEGER)


def check_tex_image(internal_format, format_, type_, what="glTexImage2D") -> int:
    """The GL error of glTexImage* for these formats and type, in Mesa's order: the format and
    type (check_format_type), GL_INVALID_VALUE for an internal format Mesa does not take, then
    GL_INVALID_OPERATION where internal format and format disagree (a colour texture from
    depth, stencil or integer data; GL_COLOR_INDEX data is mapped to colour)."""
    code = check_format_type(format_, type_, what)
    if code:
        return code
    if internal_format not in INTERNAL_FORMATS:
        return C.GL_INVALID_VALUE
    if format_ in (C.GL_DEPTH_COMPONENT, C.GL_STENCIL_INDEX, *_INTEGER_FORMATS):
        return C.GL_INVALID_OPERATION
    return 0


# ---------------------------------------------------------------------------------------------
# the bytes of the data argument

def data_bytes(data, type_) -> bytes | None:
    """The memory PyOpenGL hands to GL for image `data` of `type_` (None for None): numpy arrays
    cast to the type's C type, lists and tuples converted element by element (TypeError for a
    float in an integer list), ctypes arrays and bytes as they are, text encoded. KeyError, as
    PyOpenGL's, for a type it has no array type for."""
    if type_ in PACKED_TYPES:
        ctype = _PACKED_CTYPES[element_size(type_)]
    elif type_ in _CTYPES:
        ctype = _CTYPES[type_]
    else:
        raise KeyError(type_)
    if data is None:
        return None
    if isinstance(data, (bytes, bytearray, memoryview)):
        return bytes(data)
    if isinstance(data, str):
        return data.encode("utf-8")
    if isinstance(data, (np.ndarray, np.generic)):
        with np.errstate(invalid="ignore", over="ignore"):
            return np.ascontiguousarray(np.asarray(data).astype(ctype.dtype)).tobytes()
    if isinstance(data, ctypes.Array):
        return bytes(memoryview(data).cast("B"))
    return _arguments.as_array(data, ctype).tobytes()


def pyopengl_image_input(state, rank):
    """The pack pixel-store parameters PyOpenGL's image wrappers (glTexImage1D/2D/3D,
    glTexSubImage*, glDrawPixels, glGetTexImage) set with glPixelStorei before each call
    (OpenGL/GL/images.py): no pack byte swapping or LSB first, and for `rank` (the image's
    dimensions + 1) 2: row length and skipped rows 0, 3: skipped images and image height 0;
    each: pack alignment 1."""
    pack = state.pack
    pack.swap_bytes = pack.lsb_first = 0
    if rank == 2:
        pack.row_length = pack.skip_rows = 0
    elif rank == 3:
        pack.skip_images = pack.image_height = 0
    pack.alignment = 1


def pyopengl_pixels(state, rank, data, type_) -> bytes | None:
    """The pixels argument of glTexImage*, glTexSubImage* and glDrawPixels as PyOpenGL converts
    it before GL sees the call (ImageInputConverter): first the pack parameters it sets
    (pyopengl_image_input), then the data (data_bytes: KeyError for an unknown type)."""
    pyopengl_image_input(state, rank)
    return data_bytes(data, type_)


def layout(store, width, height, depth, format_, type_, three_d=False):
    """(first byte, bytes per image, bytes per row, bytes per pixel) of an image under the
    pixel-store state `store`; GL_BITMAP rows count bits, its first 'byte' is a bit offset.
    Skipped images and the image height apply to 3D images only."""
    row_pixels = store.row_length if store.row_length > 0 else width
    image_rows = store.image_height if three_d and store.image_height > 0 else height
    skip_images = store.skip_images if three_d else 0
    if type_ == C.GL_BITMAP:
        row = -(-(-(-row_pixels // 8)) // store.alignment) * store.alignment * 8
        return (skip_images * image_rows * row + store.skip_rows * row + store.skip_pixels,
                image_rows * row, row, 1)
    size = element_size(type_)
    pixel = size * (1 if type_ in PACKED_TYPES else components(format_))
    row = pixel * row_pixels
    if size < store.alignment:
        row = -(-row // store.alignment) * store.alignment
    first = skip_images * image_rows * row + store.skip_rows * row + store.skip_pixels * pixel
    return first, image_rows * row, row, pixel


def image_size(store, width, height, depth, format_, type_, three_d=False) -> int:
    """Bytes the image reaches in its data: one past its last pixel (0 for an empty image)."""
    if width <= 0 or height <= 0 or depth <= 0:
        return 0
    first, image, row, pixel = layout(store, width, height, depth, format_, type_, three_d)
    end = first + (depth - 1) * image + (height - 1) * row + width * pixel
    return -(-end // 8) if type_ == C.GL_BITMAP else end


def _elements(raw: bytes, store, width, height, depth, format_, type_, three_d):
    """The image's elements (depth, height, width, n) as the type's numpy dtype, swapped."""
    first, image, row, pixel = layout(store, width, height, depth, format_, type_, three_d)
    size = element_size(type_)
    count = 1 if type_ in PACKED_TYPES else components(format_)
    offsets = (first + np.arange(depth)[:, None, None, None] * image
               + np.arange(height)[None, :, None, None] * row
               + np.arange(width)[None, None, :, None] * pixel
               + np.arange(count)[None, None, None, :] * size)
    buffer = np.frombuffer(raw, dtype=np.uint8)
    byte_index = offsets[..., None] + np.arange(size)
    if store.swap_bytes and size > 1:
        byte_index = byte_index[..., ::-1]
    picked = np.ascontiguousarray(buffer[byte_index])
    dtype = PACKED_TYPES[type_][0] if type_ in PACKED_TYPES else BASIC_TYPES[type_]
    return picked.view(np.dtype(dtype).newbyteorder("=")).reshape(depth, height, width, count)


def _bits(raw: bytes, store, width, height, depth, three_d):
    """GL_BITMAP pixels (depth, height, width) as 0/1, most significant bit first unless
    GL_UNPACK_LSB_FIRST."""
    first, image, row, _ = layout(store, width, height, depth, C.GL_COLOR_INDEX, C.GL_BITMAP, three_d)
    offsets = (first + np.arange(depth)[:, None, None] * image
               + np.arange(height)[None, :, None] * row + np.arange(width)[None, None, :])
    bits = np.unpackbits(np.frombuffer(raw, dtype=np.uint8),
                         bitorder="little" if store.lsb_first else "big")
    return bits[offsets]


# ---------------------------------------------------------------------------------------------
# elements to values

def normalized(values: np.ndarray, type_) -> np.ndarray:
    """Elements of a basic type as float32 as Mesa's unpacking converts them (_mesa_unorm_to_float,
    _mesa_snorm_to_float): c * (1 / (2^b - 1)); signed c * (1 / (2^(b-1) - 1)), at least -1."""
    if type_ in (C.GL_FLOAT, GL_HALF_FLOAT):
        return values.astype(F32)
    dtype = np.dtype(BASIC_TYPES[type_])
    bits = dtype.itemsize * 8
    if dtype.kind == "u":
        return values.astype(F32) * F32(1.0 / (2.0 ** bits - 1.0))
    return np.maximum(values.astype(F32) * F32(1.0 / (2.0 ** (bits - 1) - 1.0)), F32(-1.0))


def packed_fields(values: np.ndarray, type_) -> np.ndarray:
    """(..., 1) packed pixels as (..., fields) integers, in the type's component order."""
    _, bits, reverse = PACKED_TYPES[type_]
    v = values[..., 0].astype(np.int64)
    fields, shift = [], 0 if reverse else sum(bits)
    for b in bits:
        if reverse:
            fields.append((v >> shift) & ((1 << b) - 1))
            shift += b
        else:
            shift -= b
            fields.append((v >> shift) & ((1 << b) - 1))
    return np.stack(fields, axis=-1)


class Source(NamedTuple):
    """A colour image's values as Mesa's texture store sees them before converting (no pixel
    transfer): `values` (..., 4) RGBA, integers ('unorm', 'snorm') of `bits` per channel or float32
    ('float'), a missing colour channel 0 and a missing alpha the maximum; `layout` 'RGBA8'
    (GL_RGBA, GL_UNSIGNED_BYTE), 'RGBA32F' (GL_RGBA, GL_FLOAT), 'array' (another basic type or
    an 8_8_8_8 type) or 'packed' (the other packed types): the cases of _mesa_format_convert."""
    kind: str
    values: np.ndarray
    bits: tuple
    layout: str


class UnpackedImage(np.ndarray):
    """unpack_image's float RGBA, carrying its `source` (a Source, or None after pixel transfer)
    so that store() converts integers as Mesa does, not through float, and `client`, the
    image's (format, type, swap bytes), from which Mesa chooses the stored format of an unsized
    internal format."""
    source = None
    client = None


def _source(elements: np.ndarray, format_, type_) -> Source:
    """The integer (or float) values of a colour image before any conversion."""
    if type_ in PACKED_TYPES:
        _, bits, _ = PACKED_TYPES[type_]
        values, kind = packed_fields(elements, type_), "unorm"
        rgba8 = format_ == C.GL_RGBA and type_ == C.GL_UNSIGNED_INT_8_8_8_8_REV
        layout_ = "RGBA8" if rgba8 else "array" if bits == (8, 8, 8, 8) else "packed"
    else:
        dtype = np.dtype(BASIC_TYPES[type_])
        kind = "float" if dtype.kind == "f" else "unorm" if dtype.kind == "u" else "snorm"
        bits = (dtype.itemsize * 8,) * elements.shape[-1]
        values = elements.astype(F32 if kind == "float" else np.int64)
        layout_ = ("RGBA8" if (format_, type_) == (C.GL_RGBA, C.GL_UNSIGNED_BYTE) else
                   "RGBA32F" if (format_, type_) == (C.GL_RGBA, C.GL_FLOAT) else "array")
    channels = _format_channels(format_)
    rgba = np.zeros(values.shape[:-1] + (4,), dtype=values.dtype)
    rgba_bits = [bits[0]] * 4
    for k, channel in enumerate(channels):
        for c in channel:
            rgba[..., c] = values[..., k]
            rgba_bits[c] = bits[k]
    if not any(3 in channel for channel in channels):
        rgba[..., 3] = 1.0 if kind == "float" else _one(kind, rgba_bits[3])
    return Source(kind, rgba, tuple(rgba_bits), layout_)


def _one(kind, bits) -> int:
    return (1 << (bits - 1)) - 1 if kind == "snorm" else (1 << bits) - 1


def _format_channels(format_):
    """The RGBA channels each component of `format_` fills (luminance: R, G and B)."""
    if format_ in LUMINANCE_FORMATS:
        return ((0, 1, 2), (3,))[:LUMINANCE_FORMATS[format_]]
    return tuple((c,) for c in UNPACK_COLOR_FORMATS[format_])


def source_to_float(source: Source) -> np.ndarray:
    """A Source's values as float32 RGBA, as Mesa's unpacking converts them
    (_mesa_unorm_to_float, _mesa_snorm_to_float)."""
    if source.kind == "float":
        return source.values.astype(F32)
    bits = np.array(source.bits)
    if source.kind == "unorm":
        return source.values.astype(F32) * (F32(1.0) / (F32(2.0) ** bits - F32(1.0))).astype(F32)
    top = (F32(2.0) ** (bits - 1) - F32(1.0)).astype(F32)
    return np.maximum(source.values.astype(F32) * (F32(1.0) / top).astype(F32), F32(-1.0))


def _colour(elements: np.ndarray, format_, type_, transfer, swapped) -> UnpackedImage:
    """Elements as float RGBA (..., 4), missing colour channels 0, alpha 1, through pixel
    transfer; with its Source (None when transfer changed it) and client format and type."""
    source = _source(elements, format_, type_)
    rgba = source_to_float(source)
    transferred = transfer_colour(rgba, transfer)
    image = np.asarray(transferred).view(UnpackedImage)
    image.source = source if transferred is rgba else None
    image.client = (format_, type_, swapped)
    return image


def _indices(elements: np.ndarray, type_) -> np.ndarray:
    """Colour or stencil indices as Mesa's GLuint indices: integer types as they are (signed
    ones wrapping), floats truncated."""
    if type_ in (C.GL_FLOAT, GL_HALF_FLOAT):
        elements = np.trunc(np.nan_to_num(elements.astype(np.float64))).clip(-2**31, 2**31 - 1)
    return elements.astype(np.int64) & 0xFFFFFFFF


# ---------------------------------------------------------------------------------------------
# pixel transfer

def transfer_colour(rgba: np.ndarray, transfer) -> np.ndarray:
    """glPixelTransfer on float RGBA, as Mesa's _mesa_apply_rgba_transfer_ops: scale and bias,
    then GL_MAP_COLOR (pixel_pack.map_colours). Returns `rgba` itself when nothing applies."""
    if transfer is None:
        return rgba
    scale = np.array([transfer.red_scale, transfer.green_scale, transfer.blue_scale,
                      transfer.alpha_scale], dtype=F32)
    bias = np.array([transfer.red_bias, transfer.green_bias, transfer.blue_bias,
                     transfer.alpha_bias], dtype=F32)
    if np.any(scale != 1.0) or np.any(bias != 0.0):
        rgba = rgba * scale + bias
    if transfer.map_color:
        rgba = map_colours(rgba, transfer)
    return rgba


def shift_offset(indices: np.ndarray, transfer) -> np.ndarray:
    """GL_INDEX_SHIFT (left, or right when negative) and GL_INDEX_OFFSET applied to indices."""
    if transfer is None or not (transfer.index_shift or transfer.index_offset):
        return indices
    shift = transfer.index_shift
    shifted = (indices << shift) if shift >= 0 else (indices >> -shift)
    return (shifted + transfer.index_offset) & 0xFFFFFFFF           # GLuint arithmetic


def index_to_rgba(indices: np.ndarray, transfer) -> np.ndarray:
    """Colour indices as RGBA through the I_TO_R/G/B/A maps (index masked by size - 1)."""
    return np.stack([map_indices(indices, transfer, pname).astype(F32) for pname in (
        C.GL_PIXEL_MAP_I_TO_R, C.GL_PIXEL_MAP_I_TO_G, C.GL_PIXEL_MAP_I_TO_B, C.GL_PIXEL_MAP_I_TO_A)],
        axis=-1)


def map_stencil(indices: np.ndarray, transfer) -> np.ndarray:
    """Stencil indices through S_TO_S under GL_MAP_STENCIL (index masked by size - 1)."""
    if transfer is None or not transfer.map_stencil:
        return indices
    return np.trunc(map_indices(indices, transfer, C.GL_PIXEL_MAP_S_TO_S)).astype(np.int64)


def transfer_depth(z: np.ndarray, transfer) -> np.ndarray:
    """Depth scaled and biased (GL_DEPTH_SCALE, GL_DEPTH_BIAS), clamped to [0, 1]."""
    if transfer is not None and (transfer.depth_scale != 1.0 or transfer.depth_bias != 0.0):
        z = z * F32(transfer.depth_scale) + F32(transfer.depth_bias)
    return np.clip(z, F32(0.0), F32(1.0))


# ---------------------------------------------------------------------------------------------

def unpack_image(state, width, height, depth, format_, type_, data, *, what="glTexImage2D",
                 transfer=True):
    """The client image `data` as values (see the module's docstring for the shapes), read under
    state.unpack and put through state.pixel_transfer (unless `transfer` is False). The caller
    has checked the format and type (check_format_type) and the sizes. 3D images (`what`
    containing '3D') use the image height and skipped images."""
    width, height, depth = int(width), int(height), int(depth)
    store = state.unpack
    three_d = "3D" in what
    pixel_transfer = state.pixel_transfer if transfer else None
    raw = data if isinstance(data, bytes) else data_bytes(data, type_)
    need = image_size(store, width, height, depth, format_, type_, three_d)
    if raw is None:
        raw = bytes(need)
    elif len(raw) < need:
        raise ImageDataError(
            f"{what}: the {width}x{height}x{depth} image (format 0x{int(format_):04X}, type "
            f"0x{int(type_):04X}, with the unpack pixel-store state) needs {need} bytes of data, "
            f"the array holds {len(raw)}")
    if width <= 0 or height <= 0 or depth <= 0:
        shape = (max(depth, 0), max(height, 0), max(width, 0))
        return np.zeros(shape + ((4,) if format_ in UNPACK_COLOR_FORMATS or format_ in LUMINANCE_FORMATS
                                 or format_ == C.GL_COLOR_INDEX else ()), dtype=F32)
    if type_ == C.GL_BITMAP:
        values = _bits(raw, store, width, height, depth, three_d)
        if format_ == C.GL_BITMAP:
            return values
        indices = values.astype(np.int64)
    else:
        elements = _elements(raw, store, width, height, depth, format_, type_, three_d)
        if format_ == C.GL_DEPTH_COMPONENT:
            return transfer_depth(normalized(elements[..., 0], type_), pixel_transfer)
        if format_ not in INDEX_FORMATS:
            return _colour(elements, format_, type_, pixel_transfer, bool(store.swap_bytes))
        indices = _indices(elements[..., 0], type_)
    indices = shift_offset(indices, pixel_transfer)
    if format_ == C.GL_STENCIL_INDEX:
        return map_stencil(indices, pixel_transfer)
    return _index_colours(index_to_rgba(indices, pixel_transfer), type_, bool(store.swap_bytes))


def _index_colours(rgba: np.ndarray, type_, swapped) -> UnpackedImage:
    """Colours looked up from indices, as Mesa's texture store takes them: clamped and rounded
    to bytes (_mesa_unpack_color_index_to_rgba_ubyte), an RGBA/GL_UNSIGNED_BYTE image; no
    colour scale, bias or map applies to them."""
    values = quantize(rgba, 8)
    image = (values.astype(F32) * _INV_255).view(UnpackedImage)
    image.source = Source("unorm", values, (8,) * 4, "RGBA8")
    image.client = (C.GL_COLOR_INDEX, type_, swapped)
    return image


# ---------------------------------------------------------------------------------------------
# texels as Mesa (llvmpipe) stores them

_RGBA_BASES = (C.GL_RGB, C.GL_RGBA)
_A, _L, _LA, _I, _RGB, _RGBA = (C.GL_ALPHA, C.GL_LUMINANCE, C.GL_LUMINANCE_ALPHA, C.GL_INTENSITY,
                                 C.GL_RGB, C.GL_RGBA)
# internal format -> (base format, bits of each stored channel of the format Mesa 22.3's
# st_choose_format picks on llvmpipe, as GL_TEXTURE_*_SIZE reports them): for RGB and RGBA the
# (R, G, B[, A]) bits, else the bits of L, A, L and A, or I. Measured with glGetTexLevelParameter.
INTERNAL_FORMATS = {
    1: (_L, (8,)), 2: (_LA, (8, 8)), 3: (_RGB, (8, 8, 8)), 4: (_RGBA, (8, 8, 8, 8)),
    _A: (_A, (8,)), _L: (_L, (8,)), _LA: (_LA, (8, 8)), _I: (_I, (8,)),
    _RGB: (_RGB, (8, 8, 8)), _RGBA: (_RGBA, (8, 8, 8, 8)),
    C.GL_ALPHA4: (_A, (8,)), C.GL_ALPHA8: (_A, (8,)), C.GL_ALPHA12: (_A, (16,)),
    C.GL_ALPHA16: (_A, (16,)),
    C.GL_LUMINANCE4: (_L, (8,)), C.GL_LUMINANCE8: (_L, (8,)), C.GL_LUMINANCE12: (_L, (16,)),
    C.GL_LUMINANCE16: (_L, (16,)),
    C.GL_LUMINANCE4_ALPHA4: (_LA, (4, 4)), C.GL_LUMINANCE6_ALPHA2: (_LA, (8, 8)),
    C.GL_LUMINANCE8_ALPHA8: (_LA, (8, 8)), C.GL_LUMINANCE12_ALPHA4: (_LA, (16, 16)),
    C.GL_LUMINANCE12_ALPHA12: (_LA, (16, 16)), C.GL_LUMINANCE16_ALPHA16: (_LA, (16, 16)),
    C.GL_INTENSITY4: (_I, (8,)), C.GL_INTENSITY8: (_I, (8,)), C.GL_INTENSITY12: (_I, (16,)),
    C.GL_INTENSITY16: (_I, (16,)),
    C.GL_R3_G3_B2: (_RGB, (3, 3, 2)), C.GL_RGB4: (_RGB, (4, 4, 4)), C.GL_RGB5: (_RGB, (5, 5, 5)),
    C.GL_RGB8: (_RGB, (8, 8, 8)), C.GL_RGB10: (_RGB, (10, 10, 10)),
    C.GL_RGB12: (_RGB, (16, 16, 16)), C.GL_RGB16: (_RGB, (16, 16, 16)),
    C.GL_RGBA2: (_RGBA, (4, 4, 4, 4)), C.GL_RGBA4: (_RGBA, (4, 4, 4, 4)),
    C.GL_RGB5_A1: (_RGBA, (5, 5, 5, 1)), C.GL_RGBA8: (_RGBA, (8, 8, 8, 8)),
    C.GL_RGB10_A2: (_RGBA, (10, 10, 10, 2)), C.GL_RGBA12: (_RGBA, (16, 16, 16, 16)),
    C.GL_RGBA16: (_RGBA, (16, 16, 16, 16)),
}
GL_RGB565 = 0x8D62           # the stored format of GL_RGB images given as GL_UNSIGNED_SHORT_5_6_5
_STORED_FORMATS = {**INTERNAL_FORMATS, GL_RGB565: (_RGB, (5, 6, 5))}
_UNSIZED = (_A, _L, _LA, _I, _RGB, _RGBA)
# For an unsized internal format llvmpipe stores an image of an unsigned type in the format
# that matches its format and type, when one has the internal format's base (st_format.c
# st_ChooseTextureFormat); measured with glGetTexLevelParameter: (internal format, format,
# type) -> the sized format it then is. Not with GL_UNPACK_SWAP_BYTES (no format matches).
_MATCHING = {
    (_RGBA, C.GL_RGBA, C.GL_UNSIGNED_SHORT): C.GL_RGBA16,
    **{(_RGBA, f, t): sized for f in (C.GL_RGBA, C.GL_BGRA) for t, sized in (
        (C.GL_UNSIGNED_SHORT_4_4_4_4, C.GL_RGBA4), (C.GL_UNSIGNED_SHORT_4_4_4_4_REV, C.GL_RGBA4),
        (C.GL_UNSIGNED_SHORT_1_5_5_5_REV, C.GL_RGB5_A1), (C.GL_UNSIGNED_INT_10_10_10_2, C.GL_RGB10_A2))},
    (_RGB, C.GL_RGB, C.GL_UNSIGNED_BYTE_3_3_2): C.GL_R3_G3_B2,
    (_RGB, C.GL_RGB, C.GL_UNSIGNED_BYTE_2_3_3_REV): C.GL_R3_G3_B2,
    (_RGB, C.GL_RGB, C.GL_UNSIGNED_SHORT_5_6_5): GL_RGB565,
    (_RGB, C.GL_RGB, C.GL_UNSIGNED_SHORT_5_6_5_REV): GL_RGB565,
    (_L, _L, C.GL_UNSIGNED_SHORT): C.GL_LUMINANCE16,
    (_LA, _LA, C.GL_UNSIGNED_SHORT): C.GL_LUMINANCE16_ALPHA16,
    (_A, _A, C.GL_UNSIGNED_SHORT): C.GL_ALPHA16,
}
# ... and whatever the swap: GL_UNSIGNED_SHORT_5_5_5_1 and GL_UNSIGNED_INT_2_10_10_10_REV
# images make GL_RGB and GL_RGBA into RGB5/RGB5_A1 and RGB10/RGB10_A2
_RETYPED = {(_RGB, C.GL_UNSIGNED_SHORT_5_5_5_1): C.GL_RGB5, (_RGBA, C.GL_UNSIGNED_SHORT_5_5_5_1): C.GL_RGB5_A1,
            (_RGB, C.GL_UNSIGNED_INT_2_10_10_10_REV): C.GL_RGB10,
            (_RGBA, C.GL_UNSIGNED_INT_2_10_10_10_REV): C.GL_RGB10_A2}


def stored_format(internal_format, format_=None, type_=None, swap_bytes=False):
    """The sized format llvmpipe stores an image of `internal_format` in when it is given as
    `format_` and `type_` (GL_RGB565 for a GL_RGB image of 5_6_5 pixels): the internal format
    itself but for the unsized ones (_MATCHING, _RETYPED). glTexSubImage keeps the image's."""
    retyped = _RETYPED.get((internal_format, type_))
    if retyped is not None:
        return retyped
    single_byte = type_ in (C.GL_UNSIGNED_BYTE_3_3_2, C.GL_UNSIGNED_BYTE_2_3_3_REV)
    if internal_format in _UNSIZED and (not swap_bytes or single_byte):
        return _MATCHING.get((internal_format, format_, type_), internal_format)
    return internal_format


# base format -> the RGBA channels its stored channels come from (luminance and intensity: R)
_STORED_FROM = {_A: (3,), _L: (0,), _LA: (0, 3), _I: (0,), _RGB: (0, 1, 2), _RGBA: (0, 1, 2, 3)}


def base_format(internal_format):
    """The base internal format of `internal_format`, or None when Mesa does not take it."""
    entry = INTERNAL_FORMATS.get(internal_format)
    return entry[0] if entry else None


def texel_sizes(internal_format, format_=None, type_=None, swap_bytes=False) -> dict:
    """GL_TEXTURE_{RED,GREEN,BLUE,ALPHA,LUMINANCE,INTENSITY,DEPTH}_SIZE as Mesa reports them
    for an image of `internal_format` given as `format_` and `type_` (see stored_format), all 0
    for a format Mesa does not take."""
    names = (C.GL_TEXTURE_RED_SIZE, C.GL_TEXTURE_GREEN_SIZE, C.GL_TEXTURE_BLUE_SIZE,
             C.GL_TEXTURE_ALPHA_SIZE, C.GL_TEXTURE_LUMINANCE_SIZE, C.GL_TEXTURE_INTENSITY_SIZE,
             C.GL_TEXTURE_DEPTH_SIZE)
    sizes = dict.fromkeys(names, 0)
    if internal_format not in INTERNAL_FORMATS:
        return sizes
    base, bits = _STORED_FORMATS[stored_format(internal_format, format_, type_, swap_bytes)]
    slots = {_A: (3,), _L: (4,), _LA: (4, 3), _I: (5,), _RGB: (0, 1, 2), _RGBA: (0, 1, 2, 3)}[base]
    for slot, b in zip(slots, bits):
        sizes[names[slot]] = b
    return sizes


# internal format -> the layout of the format llvmpipe stores it in, as _mesa_format_convert
# tells them apart: 'RGBA8' (R8G8B8A8_UNORM), 'array' (8- or 16-bit channels), 'packed'
_PACKED_STORES = (C.GL_LUMINANCE4_ALPHA4, C.GL_R3_G3_B2, C.GL_RGB4, C.GL_RGB5, C.GL_RGB10,
                  C.GL_RGBA2, C.GL_RGBA4, C.GL_RGB5_A1, C.GL_RGB10_A2, GL_RGB565)
_RGBA8_STORES = (4, C.GL_RGBA, C.GL_RGBA8)


def _store_layout(internal_format) -> str:
    if internal_format in _PACKED_STORES:
        return "packed"
    return "RGBA8" if internal_format in _RGBA8_STORES else "array"


def unorm_to_unorm(x: np.ndarray, src_bits: int, dst_bits: int) -> np.ndarray:
    """Mesa's _mesa_unorm_to_unorm: widening extends by EXTEND_NORMALIZED_INT (x times the
    whole ratio of the maxima plus the top bits), narrowing rounds (x * max + half) / max."""
    x = x.astype(np.int64)
    if src_bits < dst_bits:
        ratio = ((1 << dst_bits) - 1) // ((1 << src_bits) - 1)
        rest = dst_bits % src_bits
        return x * ratio + ((x >> (src_bits - rest)) if rest else 0)
    if src_bits > dst_bits:
        half = (1 << (src_bits - 1)) - 1
        return (x * ((1 << dst_bits) - 1) + half) // ((1 << src_bits) - 1)
    return x


def snorm_to_unorm(x: np.ndarray, src_bits: int, dst_bits: int) -> np.ndarray:
    """Mesa's _mesa_snorm_to_unorm: negative values 0, the others as unsigned of one bit less."""
    return np.where(x < 0, 0, unorm_to_unorm(np.maximum(x, 0), src_bits - 1, dst_bits))


def quantize(f: np.ndarray, bits: int) -> np.ndarray:
    """Mesa's _mesa_float_to_unorm (the conversions between array formats): clamped to [0, 1],
    float32 f * (2^bits - 1) rounded half to even; NaN is 0."""
    f = np.clip(np.nan_to_num(f.astype(F32), nan=0.0), F32(0.0), F32(1.0))
    return np.rint(f * F32(2.0 ** bits - 1.0)).astype(np.int64)


def float_to_ubyte(f: np.ndarray) -> np.ndarray:
    """Gallium's float_to_ubyte: 0 below (and NaN), 255 from 1, else the low byte of float32
    f * (255/256) + 32768 (the mantissa's rounding, half to even, in two float32 steps)."""
    f = np.nan_to_num(f.astype(F32), nan=0.0)
    t = (np.clip(f, F32(0.0), F32(1.0)) * F32(255.0 / 256.0)).astype(F32) + F32(32768.0)
    byte = ((t.astype(np.float64) - 32768.0) * 256.0).astype(np.int64) & 0xFF
    return np.where(f > 0.0, np.where(f >= 1.0, 255, byte), 0)


def util_pack_float(f: np.ndarray, bits: int) -> np.ndarray:
    """Gallium's packing of float colour into a `bits`-bit unorm channel (u_format_pack.py):
    float_to_ubyte for 8 bits, else util_iround of the clamped float32 f * (2^bits - 1), which
    is (int)(x + 0.5f): halves round up."""
    if bits == 8:
        return float_to_ubyte(f)
    f = np.clip(np.nan_to_num(f.astype(F32), nan=0.0), F32(0.0), F32(1.0))
    return np.floor((f * F32(2.0 ** bits - 1.0)).astype(F32) + F32(0.5)).astype(np.int64)


def _convert(source: Source, channel: int, bits: int) -> np.ndarray:
    """One RGBA channel of a Source as `bits`-bit unsigned normalised integers as Mesa's
    _mesa_swizzle_and_convert (and gallium's unpacking into bytes) converts it."""
    values = source.values[..., channel]
    if source.kind == "float":
        return quantize(values, bits)
    convert = unorm_to_unorm if source.kind == "unorm" else snorm_to_unorm
    return convert(values, source.bits[channel], bits)


def _stored_channel(source: Source, channel: int, bits: int, layout_: str, widest: int) -> np.ndarray:
    """A stored channel of `bits` bits in a store of `layout_` (its widest channel `widest`
    bits) from `source`, by the path Mesa's _mesa_format_convert takes: GL_RGBA/GL_FLOAT (and
    any image after pixel transfer) and GL_RGBA/GL_UNSIGNED_BYTE packed directly by gallium's
    pack functions; conversions between array formats directly; otherwise through float when
    the store has more than 8 bits a channel, else through bytes (rounding twice), packed by
    gallium's functions."""
    if source.layout == "RGBA32F":
        return util_pack_float(source.values[..., channel], bits)
    if source.layout == "RGBA8":
        return unorm_to_unorm(source.values[..., channel], 8, bits)
    if layout_ != "packed" and source.layout != "packed":
        return _convert(source, channel, bits)
    if widest > 8:
        return util_pack_float(source_to_float(source)[..., channel], bits)
    return unorm_to_unorm(_convert(source, channel, 8), 8, bits)


def sampled_8bit(values: np.ndarray, bits: int) -> np.ndarray:
    """`bits`-bit stored values as the 8-bit colour llvmpipe's sampler makes of them (drawn
    with GL_REPLACE into the RGBA8 framebuffer): narrower channels widened by replicating
    their bits (EXTEND_NORMALIZED_INT: 5 bits 24 -> 198, where 24 * 255 / 31 rounds to 197),
    wider ones v * 255 / (2^bits - 1) rounded (no value lies halfway)."""
    if bits <= 8:
        return unorm_to_unorm(values, bits, 8).astype(np.uint8)
    top = (1 << bits) - 1
    return ((values * 510 + top) // (2 * top)).astype(np.uint8)


class StoredImage(NamedTuple):
    """What store() gives: the image's base format and its texels as the sampler returns them
    (TextureImage.base_format and .texels), the sized format it is stored in, the stored values
    int64 (d, h, w, k) of its k channels and their bits."""
    base_format: int
    texels: np.ndarray
    stored_format: int
    stored: np.ndarray
    bits: tuple


def store(internal_format, rgba: np.ndarray, stored_as=None) -> StoredImage:
    """What Mesa stores for RGBA (d, h, w, 4), unpack_image's result (its Source when it has
    one, else the float values, as after pixel transfer), in an image of `internal_format`;
    `stored_as` is the stored format of the image a glTexSubImage updates (default: chosen
    from the client format and type, as glTexImage does). Formats of more than 8 bits a
    channel keep their exact values in `stored` (glGetTexImage reads them); their texels hold
    the 8-bit colour each value samples to, so filtering and texture environments work with
    8-bit precision where llvmpipe has 16 (or 10) bits."""
    source = getattr(rgba, "source", None)
    client = getattr(rgba, "client", None) or (None, None, False)
    sized = stored_as if stored_as is not None else stored_format(internal_format, *client)
    base, bits = _STORED_FORMATS[sized]
    base = INTERNAL_FORMATS[internal_format][0]
    if source is None:
        source = Source("float", np.asarray(rgba, dtype=F32), (32,) * 4, "RGBA32F")     # as Mesa
    layout_ = _store_layout(sized)
    stored = np.stack([_stored_channel(source, channel, b, layout_, max(bits))
                       for channel, b in zip(_STORED_FROM[base], bits)], axis=-1)
    return StoredImage(base, expand(base, stored, bits), sized, stored, bits)


def expand(base, stored: np.ndarray, bits) -> np.ndarray:
    """Stored channels as the sampler's RGBA texels (uint8): L (L, L, L, 1), A (0, 0, 0, A),
    I (I, I, I, I), LA (L, L, L, A), RGB (R, G, B, 1)."""
    eight = np.stack([sampled_8bit(stored[..., k], b) for k, b in enumerate(bits)], axis=-1)
    texels = np.zeros(stored.shape[:-1] + (4,), dtype=np.uint8)
    texels[..., 3] = 255
    if base == _A:
        texels[..., 3] = eight[..., 0]
    elif base == _I:
        texels[...] = eight[..., :1]
    elif base in (_L, _LA):
        texels[..., :3] = eight[..., :1]
        if base == _LA:
            texels[..., 3] = eight[..., 1]
    else:
        texels[..., :len(bits)] = eight
    return texels


def store_texels(internal_format, rgba: np.ndarray):
    """(base format, texels uint8 (d, h, w, 4)) of float RGBA stored in `internal_format`: the
    TextureImage's base_format and texels (see `store`)."""
    stored = store(internal_format, rgba)
    return stored.base_format, stored.texels


def stored_bits(stored_format) -> tuple:
    """The bits of each stored channel of a sized format store() chose."""
    return _STORED_FORMATS[stored_format][1]


def stored_channels(image) -> np.ndarray:
    """The stored channels of a TextureImage that keeps only its 8-bit texels (stored None)."""
    sized = image.stored_format or image.internal_format
    bits = stored_bits(sized)
    picked = image.texels[..., list(_STORED_FROM[image.base_format])].astype(np.int64)
    return np.stack([unorm_to_unorm(picked[..., k], 8, b) for k, b in enumerate(bits)], axis=-1)


def quantize_channels(f: np.ndarray, bits) -> np.ndarray:
    """Float channels (..., k) as unsigned normalised integers of `bits` each (quantize)."""
    return np.stack([quantize(f[..., k], b) for k, b in enumerate(bits)], axis=-1)


# ---------------------------------------------------------------------------------------------
# glGetTexImage: stored texels back out

def _stored_layout_out(stored_format) -> str:
    """The source cases of _mesa_format_convert for a texture's format."""
    if stored_format in _RGBA8_STORES:
        return "RGBA8"
    return "packed" if stored_format in _PACKED_STORES else "array"


def _dst_layout(format_, type_) -> str:
    if (format_, type_) == (C.GL_RGBA, C.GL_FLOAT):
        return "RGBA32F"
    if (format_, type_) in ((C.GL_RGBA, C.GL_UNSIGNED_BYTE), (C.GL_RGBA, C.GL_UNSIGNED_INT_8_8_8_8_REV)):
        return "RGBA8"
    if type_ in PACKED_TYPES:
        return "array" if PACKED_TYPES[type_][1] == (8, 8, 8, 8) else "packed"
    return "array"


def _rebased_source(image):
    """The image's stored values as RGBA (d, h, w, 4) with each channel's bits, as glGetTexImage
    reads them (Mesa's rebase: luminance and intensity (L, 0, 0, 1), luminance-alpha (L, 0, 0, A),
    alpha (0, 0, 0, A), RGB alpha 1); and whether Mesa rebases (no fast paths then)."""
    sized = image.stored_format or image.internal_format
    bits = stored_bits(sized)
    stored = image.stored if image.stored is not None else stored_channels(image)
    base = image.base_format
    rgba = np.zeros(stored.shape[:-1] + (4,), dtype=np.int64)
    rgba_bits = [bits[0]] * 4
    for channel, k in zip(_STORED_FROM[base], range(len(bits))):
        rgba[..., channel] = stored[..., k]
        rgba_bits[channel] = bits[k]
    if base in (_I, _L, _LA):
        rgba[..., 1:3] = 0
        if base == _I:
            rgba[..., 3] = 0
    if 3 not in _STORED_FROM[base] or base == _I:
        rgba_bits[3] = max(bits)
        rgba[..., 3] = (1 << rgba_bits[3]) - 1
    return rgba, tuple(rgba_bits), base in (_I, _L, _LA)


def _to_dst_type(source: Source, channel: int, type_) -> np.ndarray:
    """One channel converted to an array type as _mesa_swizzle_and_convert does."""
    values = source.values[..., channel]
    if type_ in (C.GL_FLOAT, GL_HALF_FLOAT):
        return source_to_float(source)[..., channel]
    dtype = np.dtype(BASIC_TYPES[type_])
    bits = dtype.itemsize * 8 - (1 if dtype.kind == "i" else 0)
    if source.kind == "float":
        if dtype.kind == "u":
            return quantize(values, bits)
        f = np.clip(np.nan_to_num(values.astype(F32)), F32(-1.0), F32(1.0))
        return np.rint(f * F32(2.0 ** bits - 1.0)).astype(np.int64)
    return unorm_to_unorm(values, source.bits[channel], bits)


def unstore(image, format_, type_) -> np.ndarray:
    """glGetTexImage's values for a colour `format_` (RGBA, BGRA, RGB, BGR, RED.., LUMINANCE,
    LUMINANCE_ALPHA) and `type_`, from the stored channels as Mesa converts them
    (_mesa_format_convert from the texture's format, with glGetTexImage's rebase; luminance
    through float): (d, h, w, n)
    values, or (d, h, w) pixels of a packed type, in the type's numeric range (pixel_pack's
    colour_values' shapes), no pixel transfer."""
    rgba, bits, rebase = _rebased_source(image)
    texture = _stored_layout_out(image.stored_format or image.internal_format)
    source = Source("unorm", rgba, bits, texture)
    channels = list(_READ_CHANNELS[format_])
    dst = _dst_layout(format_, type_)
    fields = PACKED_TYPES[type_][1] if type_ in PACKED_TYPES else None
    if format_ in LUMINANCE_FORMATS:
        # Mesa reads luminance through float (its clamp is a transfer operation): 5 bits 7 -> 58
        f = Source("float", source_to_float(source), (32,) * 4, "RGBA32F")
        out = [_to_dst_type(f, c, type_) for c in channels]
    elif not rebase and dst == "RGBA32F":
        out = [source_to_float(source)[..., c] for c in channels]
    elif not rebase and dst == "RGBA8":
        out = [unorm_to_unorm(rgba[..., c], bits[c], 8) for c in channels]
    elif not rebase and fields is not None and dst == "packed" and texture == "RGBA8":
        out = [unorm_to_unorm(rgba[..., c], 8, b) for c, b in zip(channels, fields)]
    elif texture != "packed" and dst != "packed":
        out = [_to_dst_type(source, c, type_) if fields is None else unorm_to_unorm(rgba[..., c], bits[c], 8)
               for c in channels]
    else:
        widest = max(fields) if fields else np.dtype(BASIC_TYPES[type_]).itemsize * 8
        signed = fields is None and np.dtype(BASIC_TYPES[type_]).kind in "if"
        if signed or widest > 8:
            f = source_to_float(source)
            if fields is None:
                out = [_to_dst_type(Source("float", f, (32,) * 4, "RGBA32F"), c, type_) for c in channels]
            else:
                out = [util_pack_float(f[..., c], b) for c, b in zip(channels, fields)]
        else:
            eight = [unorm_to_unorm(rgba[..., c], bits[c], 8) for c in channels]
            out = eight if fields is None else [unorm_to_unorm(e, 8, b) for e, b in zip(eight, fields)]
    values = np.stack(out, axis=-1)
    if fields is not None:
        from .pixel_pack import _pack_fields
        return _pack_fields(values.astype(np.int64), type_)
    return values


_READ_CHANNELS = {**COLOR_FORMATS, C.GL_LUMINANCE: (0,), C.GL_LUMINANCE_ALPHA: (0, 3)}
