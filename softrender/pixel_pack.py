"""glReadPixels: the formats and types of OpenGL 1.x, converted as Mesa 22.3 converts them, in the
shape PyOpenGL 3.1.10 returns.

The framebuffer holds RGBA8 colour (alpha reads 255 in a context without alpha), 24-bit depth and
8-bit stencil. Measured on llvmpipe for all 256 values of a channel (and a depth ramp):

- colour to an integer type: unsigned types replicate the 8 bits (c * 257, c * 0x01010101),
  signed ones round c * max / 255; packed types round c * (2^n - 1) / 255, except 10-bit fields,
  which replicate (c << 2 | c >> 6); GL_FLOAT is c * (1/255) in float32.
- GL_LUMINANCE (R + G + B, clamped to 1) and GL_LUMINANCE_ALPHA go through float: float32 L * max,
  rounded half to even; in the 32-bit types that product makes 1.0 into 2^32 (GL_UNSIGNED_INT: 0)
  or 2^31 (GL_INT: -2147483648).
- depth: GL_FLOAT is float32(z / (2^24 - 1)); GL_UNSIGNED_INT widens z by replication; the
  others convert that float: GL_UNSIGNED_BYTE truncates z * 255, GL_UNSIGNED_SHORT rounds z * 65535
  in float32, GL_BYTE/GL_SHORT are ((int)(z * (2^n - 1)) - 1) / 2, GL_INT truncates z * (2^31 - 1).
- stencil: the index as it is in every integer type but GL_BYTE, which keeps the low 7 bits;
  GL_FLOAT and GL_HALF_FLOAT hold the index as a number. (GL_BITMAP, which Mesa accepts for stencil
  in principle, sends Mesa 22.3 into an endless loop of "Unsupported format/type" warnings.)
- with glPixelTransfer's colour scales and biases (or GL_MAP_COLOR) colour goes through Mesa's
  float path: c * (1/255) * scale + bias in float32, then unsigned types clamp and round
  float32 f * max half to even (1.0 in 32 bits wraps as for luminance), signed ones likewise in
  [-1, 1], GL_FLOAT keeps the value unclamped, luminance sums the clamped components, packed
  fields round half to even in 8 bits and half up in narrower ones. Depth scale and bias and the
  stencil index shift and offset apply too, and glPixelMap's R_TO_R.. and S_TO_S maps.
- reading depth or stencil from a context without that buffer is GL_INVALID_OPERATION, before the
  type is checked (GL_DOUBLE too, which is GL_INVALID_ENUM where the buffer exists).
"""
import numpy as np

from . import constants as C

F32 = np.float32
_INV_255 = F32(1.0 / 255.0)

# colour format -> the RGBA channels it reads, in its order
COLOR_FORMATS = {C.GL_RGBA: (0, 1, 2, 3), C.GL_RGB: (0, 1, 2), C.GL_BGRA: (2, 1, 0, 3),
                 C.GL_BGR: (2, 1, 0), C.GL_RED: (0,), C.GL_GREEN: (1,), C.GL_BLUE: (2,),
                 C.GL_ALPHA: (3,)}
LUMINANCE_FORMATS = {C.GL_LUMINANCE: 1, C.GL_LUMINANCE_ALPHA: 2}
# GL_RED/GREEN/BLUE/ALPHA_INTEGER, GL_RGB_INTEGER, GL_RGBA_INTEGER: component counts
INTEGER_FORMATS = {0x8D94: 1, 0x8D95: 1, 0x8D96: 1, 0x8D97: 1, 0x8D98: 3, 0x8D99: 4}
# The formats PyOpenGL knows, with their component counts (PyOpenGL raises ValueError for others);
# beyond OpenGL 1.x it knows the integer and sized formats, which Mesa rejects here.
PYOPENGL_FORMATS = {
    C.GL_BITMAP: 1, C.GL_RED: 1, C.GL_GREEN: 1, C.GL_BLUE: 1, C.GL_ALPHA: 1, C.GL_LUMINANCE: 1,
    C.GL_LUMINANCE_ALPHA: 2, C.GL_COLOR_INDEX: 1, C.GL_STENCIL_INDEX: 1, C.GL_DEPTH_COMPONENT: 1,
    C.GL_RGB: 3, C.GL_BGR: 3, C.GL_RGBA: 4, C.GL_BGRA: 4,
    **INTEGER_FORMATS,          # and the sized RGB(A) formats:
    **{f: 3 for f in (0x881B, 0x8D89, 0x8D77, 0x8815, 0x8D83, 0x8D71, 0x8D8F, 0x8D7D, 0x8C3D)},
    **{f: 4 for f in (0x881A, 0x8D88, 0x8D76, 0x8814, 0x8D82, 0x8D70, 0x8D8E, 0x8D7C)},
}
GL_HALF_FLOAT = 0x140B
# type -> numpy dtype of PyOpenGL's result array (PyOpenGL raises KeyError for other types)
BASIC_TYPES = {C.GL_UNSIGNED_BYTE: np.uint8, C.GL_BYTE: np.int8, C.GL_UNSIGNED_SHORT: np.uint16,
               C.GL_SHORT: np.int16, C.GL_UNSIGNED_INT: np.uint32, C.GL_INT: np.int32,
               C.GL_FLOAT: np.float32, GL_HALF_FLOAT: np.float16}
# packed type -> (dtype, bits per field from the most significant, reversed field order)
PACKED_TYPES = {
    C.GL_UNSIGNED_BYTE_3_3_2: (np.uint8, (3, 3, 2), False),
    C.GL_UNSIGNED_BYTE_2_3_3_REV: (np.uint8, (3, 3, 2), True),
    C.GL_UNSIGNED_SHORT_5_6_5: (np.uint16, (5, 6, 5), False),
    C.GL_UNSIGNED_SHORT_5_6_5_REV: (np.uint16, (5, 6, 5), True),
    C.GL_UNSIGNED_SHORT_4_4_4_4: (np.uint16, (4, 4, 4, 4), False),
    C.GL_UNSIGNED_SHORT_4_4_4_4_REV: (np.uint16, (4, 4, 4, 4), True),
    C.GL_UNSIGNED_SHORT_5_5_5_1: (np.uint16, (5, 5, 5, 1), False),
    C.GL_UNSIGNED_SHORT_1_5_5_5_REV: (np.uint16, (5, 5, 5, 1), True),
    C.GL_UNSIGNED_INT_8_8_8_8: (np.uint32, (8, 8, 8, 8), False),
    C.GL_UNSIGNED_INT_8_8_8_8_REV: (np.uint32, (8, 8, 8, 8), True),
    C.GL_UNSIGNED_INT_10_10_10_2: (np.uint32, (10, 10, 10, 2), False),
    C.GL_UNSIGNED_INT_2_10_10_10_REV: (np.uint32, (10, 10, 10, 2), True),
}
# Types PyOpenGL has an array type for but Mesa does not read into: GL_INVALID_ENUM. GL_FIXED's
# array type fails (KeyError) only when PyOpenGL makes the array, after checking the format.
GL_FIXED = 0x140C
OTHER_PYOPENGL_TYPES = {C.GL_DOUBLE: np.float64, C.GL_BITMAP: np.uint8, GL_FIXED: None}


def result_dtype(type_):
    """The dtype of PyOpenGL's array for `type_`; KeyError, as PyOpenGL, when it has none (None
    for GL_FIXED, whose array PyOpenGL fails to make)."""
    for table in (BASIC_TYPES, OTHER_PYOPENGL_TYPES):
        if type_ in table:
            return table[type_]
    if type_ in PACKED_TYPES:
        return PACKED_TYPES[type_][0]
    raise KeyError(type_)


def result_shape(format_, type_, width, height):
    """PyOpenGL's (width, height[, components]): one value per pixel for a packed type. Raises
    ValueError as PyOpenGL does for an unknown format, a packed type with fewer fields than the
    format has components, or a negative size."""
    if format_ not in PYOPENGL_FORMATS:
        raise ValueError(f"Unrecognised image format: {format_!r}")
    count = PYOPENGL_FORMATS[format_]
    dims = (width, height)
    if count > 1:
        fields = 8 if type_ == C.GL_BITMAP else len(PACKED_TYPES[type_][1]) if type_ in PACKED_TYPES else None
        if fields is None:
            dims += (count,)
        elif fields < count:
            raise ValueError(f"Image type: {type_} supports {fields} components, but format "
                             f"{format_} requires {count} components")
    if width < 0 or height < 0:
        raise ValueError("negative dimensions are not allowed")
    return dims


def read_error(format_, type_, framebuffer):
    """The GL error Mesa gives for this format and type in an RGBA context with `framebuffer`'s
    buffers, or None."""
    if (format_ == C.GL_DEPTH_COMPONENT and not framebuffer.has_depth
            or format_ == C.GL_STENCIL_INDEX and not framebuffer.has_stencil):
        return C.GL_INVALID_OPERATION
    return _format_type_error(format_, type_)


def _format_type_error(format_, type_):
    if type_ not in BASIC_TYPES and type_ not in PACKED_TYPES:
        return C.GL_INVALID_ENUM
    fields = len(PACKED_TYPES[type_][1]) if type_ in PACKED_TYPES else None
    if format_ in INTEGER_FORMATS:
        # no integer colour buffer: an integer type is GL_INVALID_OPERATION, a float one not legal
        floating = type_ in (C.GL_FLOAT, GL_HALF_FLOAT) or fields not in (None, INTEGER_FORMATS[format_])
        return C.GL_INVALID_ENUM if floating else C.GL_INVALID_OPERATION
    if format_ not in COLOR_FORMATS and format_ not in LUMINANCE_FORMATS and format_ not in (
            C.GL_DEPTH_COMPONENT, C.GL_STENCIL_INDEX, C.GL_COLOR_INDEX):
        return C.GL_INVALID_ENUM
    if format_ == C.GL_COLOR_INDEX:           # no colour-index buffer in an RGBA context
        return C.GL_INVALID_OPERATION
    # three-field packed types hold RGB only, four-field ones RGBA or BGRA
    if fields is not None and format_ not in ((C.GL_RGB,) if fields == 3 else (C.GL_RGBA, C.GL_BGRA)):
        return C.GL_INVALID_OPERATION
    return None


def _round_div(numerator, denominator):
    """round(numerator / denominator) for non-negative integers, halves up."""
    return (2 * numerator + denominator) // (2 * denominator)


def _color_values(c: np.ndarray, type_) -> np.ndarray:
    """8-bit channels c (int64) as `type_` (not packed)."""
    if type_ == C.GL_FLOAT or type_ == GL_HALF_FLOAT:
        return c.astype(F32) * _INV_255
    if type_ == C.GL_UNSIGNED_SHORT:
        return c * 257
    if type_ == C.GL_UNSIGNED_INT:
        return c * 0x01010101
    maxima = {C.GL_UNSIGNED_BYTE: None, C.GL_BYTE: 127, C.GL_SHORT: 32767, C.GL_INT: 2147483647}
    m = maxima[type_]
    return c if m is None else _round_div(c * m, 255)


_UNORM_MAX = {C.GL_UNSIGNED_BYTE: 255, C.GL_UNSIGNED_SHORT: 65535, C.GL_UNSIGNED_INT: 4294967295}
_SNORM_MAX = {C.GL_BYTE: 127, C.GL_SHORT: 32767, C.GL_INT: 2147483647}


def _float_to_type(f: np.ndarray, type_) -> np.ndarray:
    """float32 colours as `type_` the way Mesa packs a float colour (_mesa_float_to_unorm and
    _snorm): outside [0, 1] (signed: [-1, 1]) the limit, else float32 f * max rounded half to
    even; the float of 2^32 - 1 is 2^32, so exactly 1.0 wraps to 0 (GL_INT: to -2^31). Floats
    are kept as they are, unclamped."""
    if type_ == C.GL_FLOAT or type_ == GL_HALF_FLOAT:
        return f
    signed = type_ in _SNORM_MAX
    top = _SNORM_MAX[type_] if signed else _UNORM_MAX[type_]
    low = -1.0 if signed else 0.0
    scaled = np.rint((f * F32(top)).astype(np.float64))
    wrapped = (scaled.astype(np.int64) + 2 ** 31) % 2 ** 32 - 2 ** 31 if signed else scaled.astype(np.int64) % 2 ** 32
    return np.where(f > 1.0, top, np.where(f < low, -top if signed else 0, wrapped))


def _transferred(f: np.ndarray, transfer) -> np.ndarray:
    """The colour scales and biases of glPixelTransfer applied to float32 colours."""
    scale = np.array([transfer.red_scale, transfer.green_scale, transfer.blue_scale,
                      transfer.alpha_scale], dtype=F32)
    bias = np.array([transfer.red_bias, transfer.green_bias, transfer.blue_bias,
                     transfer.alpha_bias], dtype=F32)
    return f * scale + bias


def pixel_map(transfer, pname) -> np.ndarray:
    """The float32 entries of glPixelMap's map `pname` (GL_PIXEL_MAP_I_TO_I..A_TO_A) in the pixel
    transfer state `transfer` (OpenGL's initial maps, one entry of 0, where it keeps none)."""
    maps = getattr(transfer, "maps", None)
    return maps[pname] if maps is not None and pname in maps else np.zeros(1, dtype=F32)


_COLOUR_MAPS = (C.GL_PIXEL_MAP_R_TO_R, C.GL_PIXEL_MAP_G_TO_G, C.GL_PIXEL_MAP_B_TO_B, C.GL_PIXEL_MAP_A_TO_A)


def map_colours(f: np.ndarray, transfer) -> np.ndarray:
    """GL_MAP_COLOR on float32 RGBA (..., 4), as Mesa's _mesa_map_rgba: each component clamped to
    [0, 1] and looked up at round(c * (size - 1)) (half to even) in R_TO_R, G_TO_G, B_TO_B, A_TO_A."""
    out = np.empty(f.shape, dtype=F32)
    for k, pname in enumerate(_COLOUR_MAPS):
        table = pixel_map(transfer, pname)
        c = np.clip(np.nan_to_num(f[..., k]), F32(0.0), F32(1.0))
        out[..., k] = table[np.rint(c * F32(table.size - 1)).astype(np.int64)]
    return out


def map_indices(indices: np.ndarray, transfer, pname) -> np.ndarray:
    """Integer indices looked up in map `pname` (I_TO_*, S_TO_S), the index masked by its size
    minus one (the sizes of these maps are powers of two)."""
    table = pixel_map(transfer, pname)
    return table[indices & (table.size - 1)]


def colour_transfer(transfer) -> bool:
    """Whether glPixelTransfer changes colour read-back (Mesa then takes its float path)."""
    if transfer is None:
        return False
    return bool(transfer.map_color) or any(
        getattr(transfer, f"{c}_scale") != 1.0 or getattr(transfer, f"{c}_bias") != 0.0
        for c in ("red", "green", "blue", "alpha"))


def _pack_fields(fields: np.ndarray, type_) -> np.ndarray:
    """(..., n) field values, already scaled to their widths, packed in `type_`'s order."""
    _, bits, reverse = PACKED_TYPES[type_]
    out = np.zeros(fields.shape[:-1], dtype=np.int64)
    shift = 0 if reverse else sum(bits)
    for k, b in enumerate(bits):
        if reverse:
            out |= fields[..., k] << shift
            shift += b
        else:
            shift -= b
            out |= fields[..., k] << shift
    return out


def _float_fields(f: np.ndarray, type_) -> np.ndarray:
    """Float colours as the fields of a packed type: each clamped, float32 f * (2^n - 1) rounded
    half to even in 8-bit fields (as the unpacked types), half up in the others (measured on
    llvmpipe: 170.5 -> 171 in a 10-bit field, 2.5 -> 3 in a 4-bit one, 26.5 -> 26 in 8 bits)."""
    bits = np.array(PACKED_TYPES[type_][1], dtype=F32)
    product = np.clip(f, F32(0.0), F32(1.0)) * (F32(2.0) ** bits - F32(1.0))
    return np.where(bits == 8, np.rint(product), np.floor(product + F32(0.5))).astype(np.int64)


def _pack(c: np.ndarray, type_) -> np.ndarray:
    """(..., fields) 8-bit channels in field order packed into one integer per pixel."""
    _, bits, reverse = PACKED_TYPES[type_]
    out = np.zeros(c.shape[:-1], dtype=np.int64)
    shift = 0 if reverse else sum(bits)
    for k, b in enumerate(bits):
        if b == 10:
            field = (c[..., k] << 2) | (c[..., k] >> 6)
        elif b == 8:
            field = c[..., k]
        else:
            field = _round_div(c[..., k] * ((1 << b) - 1), 255)
        if reverse:
            out |= field << shift
            shift += b
        else:
            shift -= b
            out |= field << shift
    return out


def _depth_values(z24: np.ndarray, type_, transfer=None) -> np.ndarray:
    """Depth as `type_`; with a depth scale or bias (glPixelTransfer) Mesa takes the float path:
    float32 z * scale + bias clamped to [0, 1], and GL_UNSIGNED_INT is (GLuint)(z * (2^32 - 1))."""
    z24 = z24.astype(np.int64)
    scaled = transfer is not None and (transfer.depth_scale != 1.0 or transfer.depth_bias != 0.0)
    if type_ == C.GL_UNSIGNED_INT and not scaled:
        return (z24 << 8) | (z24 >> 16)
    z = (z24 / 16777215.0).astype(F32)
    if scaled:
        z = np.clip(z * F32(transfer.depth_scale) + F32(transfer.depth_bias), F32(0.0), F32(1.0))
    if type_ == C.GL_UNSIGNED_INT:
        return np.trunc(z.astype(np.float64) * 4294967295.0).astype(np.int64)
    if type_ == C.GL_FLOAT or type_ == GL_HALF_FLOAT:
        return z
    if type_ == C.GL_UNSIGNED_SHORT:
        return np.rint(z * F32(65535.0)).astype(np.int64)
    if type_ == C.GL_INT:
        return np.trunc(z.astype(np.float64) * 2147483647.0).astype(np.int64)
    scaled = np.trunc(z.astype(np.float64) * (255.0 if type_ in (C.GL_UNSIGNED_BYTE, C.GL_BYTE) else 65535.0))
    if type_ == C.GL_UNSIGNED_BYTE:
        return scaled.astype(np.int64)
    return np.trunc((scaled - 1.0) / 2.0).astype(np.int64)       # C's division toward zero


def _stencil_values(s: np.ndarray, type_, transfer=None) -> np.ndarray:
    """Stencil as `type_`: shifted and offset by the pixel transfer state and cut to the buffer's
    8 bits, as Mesa does (a negative shift shifts right); GL_BYTE keeps 7 bits."""
    s = s.astype(np.int64)
    if transfer is not None and (transfer.index_shift or transfer.index_offset):
        shift = transfer.index_shift
        s = ((s << shift) if shift >= 0 else (s >> -shift)) + transfer.index_offset
        s &= 0xFF
    if transfer is not None and transfer.map_stencil:
        s = np.trunc(map_indices(s, transfer, C.GL_PIXEL_MAP_S_TO_S)).astype(np.int64) & 0xFF
    return s & 0x7F if type_ == C.GL_BYTE else s


def pack(framebuffer, x, y, width, height, format_, type_, transfer=None) -> np.ndarray:
    """The rectangle in `format_` and `type_`, flat in GL's order (rows bottom-up), as the dtype
    of PyOpenGL's array; `transfer` is the pixel transfer state (state.pixel_transfer). Pixels
    outside the framebuffer are 0 (GL leaves them unwritten and PyOpenGL's array starts zeroed)."""
    dtype = result_dtype(type_)
    if format_ == C.GL_STENCIL_INDEX:
        values = _stencil_values(framebuffer.read(x, y, width, height, "stencil"), type_, transfer)
    elif format_ == C.GL_DEPTH_COMPONENT:
        values = _depth_values(framebuffer.read(x, y, width, height, "depth"), type_, transfer)
    else:
        rgba = framebuffer.read(x, y, width, height, "color").astype(np.int64)
        transferred = colour_transfer(transfer)
        if transferred or format_ in LUMINANCE_FORMATS:
            values = _float_path_values(rgba, format_, type_, transfer if transferred else None)
        else:
            values = colour_values(rgba, COLOR_FORMATS[format_], type_)
    return values.astype(dtype).reshape(-1)


def colour_values(rgba: np.ndarray, channels, type_) -> np.ndarray:
    """The 8-bit colour `channels` (indices into the last axis of int64 `rgba`) converted to
    `type_` as Mesa packs them without pixel transfer (glReadPixels; glGetTexImage too)."""
    picked = rgba[..., list(channels)]
    return _pack(picked, type_) if type_ in PACKED_TYPES else _color_values(picked, type_)


def _float_path_values(rgba: np.ndarray, format_, type_, transfer=None) -> np.ndarray:
    """Colour read through Mesa's float path, which luminance always takes and every format
    takes under glPixelTransfer (`transfer`, else None): 8-bit components as float32 c / 255,
    scaled and biased, luminance from the clamped components."""
    f = rgba.astype(F32) * _INV_255
    if transfer is not None:
        f = _transferred(f, transfer)
        if transfer.map_color:
            f = map_colours(f, transfer)
    if format_ in LUMINANCE_FORMATS:
        f = np.clip(f, F32(0.0), F32(1.0))
        luminance = np.minimum(f[..., 0] + f[..., 1] + f[..., 2], F32(1.0))
        parts = [luminance] if format_ == C.GL_LUMINANCE else [luminance, f[..., 3]]
        return _float_to_type(np.stack(parts, axis=-1), type_)
    channels = f[..., list(COLOR_FORMATS[format_])]
    if type_ in PACKED_TYPES:
        return _pack_fields(_float_fields(channels, type_), type_)
    return _float_to_type(channels, type_)
