"""Mipmaps as Mesa and libGLU make them.

- `generate_mipmaps(obj, level)`: GL_GENERATE_MIPMAP. llvmpipe (st_generate_mipmap ->
  util_gen_mipmap) blits each level from the one before with a LINEAR filter: destination pixel
  x samples s = (x + 0.5) / size_out at u = s * size_in * 256 - 128 in 1/256 (llvmpipe's 8-bit
  AoS path), lerping along x, then y, then z as (a (256 - w) + b w + 128) >> 8, and the result
  is written in the level's format (rounded to its bits; 5-bit channels truncated). Formats of
  more than 8 bits a channel filter in float (u * size - 0.5, float weights, rounded half to
  even into the format). Measured on llvmpipe (level 1 of a random 16x16 image, every internal
  format; every level of odd-sized RGBA8 images): identical for every 8-, 4-, 5- and 16-bit
  format; R3_G3_B2 (93% of texels) and the 10-bit RGB10, RGB10_A2 (90%) are not modelled
  exactly (llvmpipe's own path for them is unknown here).
- libGLU (mipmap.c, SGI's): gluScaleImage through its 16-bit intermediate image (fill_image,
  scale_internal's box filter in float, empty_image); gluBuild1DMipmaps in 16 bits throughout;
  gluBuild2DMipmaps (and Levels) with the type's own scale_internal_<type> to the nearest power
  of two (closestFit: nearestPower, checked with proxy textures) and halveImage_<type> ((a + b +
  c + d + 2) / 4, a single row or column (a + b) / 2); gluBuild3DMipmaps with the 3D box filters
  in double. GLU.py calls these with softrender.GL's glTexImage*.
"""
from __future__ import annotations

import numpy as np

from . import constants as C
from .pipeline.jit import kernel
from .pixel_pack import BASIC_TYPES, PACKED_TYPES

F32 = np.float32


# ---------------------------------------------------------------------------------------------
# GL_GENERATE_MIPMAP

def _blit_taps(size_in: int, size_out: int):
    """(texel 0, texel 1, weight in 1/256) per destination pixel of a LINEAR blit along one
    axis, clamped to the edge, as llvmpipe's 8-bit sampler computes them."""
    x = np.arange(size_out)
    s = ((x + 0.5) / size_out).astype(F32)
    c = np.floor((s * F32(size_in * 256)).astype(F32) + F32(0.5)).astype(np.int64) - 128
    x0, weight = c >> 8, c & 255
    return np.clip(x0, 0, size_in - 1), np.clip(x0 + 1, 0, size_in - 1), weight


def _blit_taps_float(size_in: int, size_out: int):
    """The same taps with float weights (llvmpipe's float path, for wide formats)."""
    s = ((np.arange(size_out) + 0.5) / size_out).astype(F32)
    u = (s * F32(size_in)).astype(F32) - F32(0.5)
    x0 = np.floor(u).astype(np.int64)
    weight = (u - x0.astype(F32)).astype(F32)
    return np.clip(x0, 0, size_in - 1), np.clip(x0 + 1, 0, size_in - 1), weight


def _shape(weights, axis, ndim):
    shape = [1] * ndim
    shape[axis] = -1
    return weights.reshape(shape)


def blit_halve(texels: np.ndarray, size_out, wide=False) -> np.ndarray:
    """(d, h, w, c) values filtered into `size_out` (d, h, w) by the LINEAR blit: 8-bit lerps
    of uint8 values, or float lerps of float32 values where `wide`."""
    out = texels.astype(F32 if wide else np.int64)
    for axis in (2, 1, 0):                      # x, then y, then z, as llvmpipe lerps
        size_in = out.shape[axis]
        if size_in == size_out[axis] == 1:
            continue
        x0, x1, w = (_blit_taps_float if wide else _blit_taps)(size_in, size_out[axis])
        a, b = np.take(out, x0, axis=axis), np.take(out, x1, axis=axis)
        w = _shape(w, axis, out.ndim)
        out = (a + w * (b - a)).astype(F32) if wide else (a * (256 - w) + b * w + 128) >> 8
    return out


# llvmpipe writes the blit's 8-bit colour into 5-bit channels by dropping bits (measured with
# RGB5 and RGB5_A1: every texel of a level), into the others rounded
_TRUNCATING_STORES = (C.GL_RGB5, C.GL_RGB5_A1, 0x8D62)     # and GL_RGB565 (assumed alike)


def _written(colour: np.ndarray, bits: int, stored_format) -> np.ndarray:
    """The blit's 8-bit colour as the level's `bits`-bit channel."""
    if bits < 8 and stored_format in _TRUNCATING_STORES:
        return colour >> (8 - bits)
    from .pixel_unpack import unorm_to_unorm
    return unorm_to_unorm(colour, 8, bits)


def _level_sizes(image, target):
    """Sizes of the next level (each halved, at least 1; a 1D image's height and a 2D image's
    depth stay 1)."""
    w = max(image.width // 2, 1)
    h = max(image.height // 2, 1) if target != C.GL_TEXTURE_1D else 1
    d = max(image.depth // 2, 1) if target == C.GL_TEXTURE_3D else 1
    return d, h, w


def generate_mipmaps(obj, level):
    """GL_GENERATE_MIPMAP after level `level` of `obj` changed: levels level + 1 up to the
    chain's last (and at most GL_TEXTURE_MAX_LEVEL) made from it as llvmpipe makes them; levels
    past the chain are left as they are (Mesa keeps them)."""
    from . import pixel_unpack
    from .state.texture import TextureImage
    image = obj.image(level)
    if image is None or image.texels is None or image.border:
        return
    sized = image.stored_format or image.internal_format
    bits = pixel_unpack.stored_bits(sized)
    wide = max(bits) > 8
    stored = image.stored if image.stored is not None else pixel_unpack.stored_channels(image)
    last = min(obj.max_level, level + max(image.width, image.height, image.depth).bit_length() - 1)
    for next_level in range(level + 1, last + 1):
        size = _level_sizes(image, obj.target)
        if wide:
            tops = np.array([(1 << b) - 1 for b in bits], dtype=F32)
            filtered = blit_halve(stored.astype(F32) * (F32(1.0) / tops), size, wide=True)
            stored = pixel_unpack.quantize_channels(filtered, bits)
        else:
            eight = np.stack([pixel_unpack.unorm_to_unorm(stored[..., k], b, 8) for k, b in enumerate(bits)], -1)
            filtered = blit_halve(eight, size)
            stored = np.stack([_written(filtered[..., k], b, sized) for k, b in enumerate(bits)], axis=-1)
        texels = pixel_unpack.expand(image.base_format, stored, bits)
        image = TextureImage(size[2], size[1], size[0], 0, image.internal_format, image.base_format,
                             texels, stored_format=sized, sizes=dict(image.sizes), stored=stored)
        obj.set_image(next_level, image)


# ---------------------------------------------------------------------------------------------
# libGLU

GLU_INVALID_ENUM, GLU_INVALID_VALUE, GLU_INVALID_OPERATION = C.GLU_INVALID_ENUM, C.GLU_INVALID_VALUE, C.GLU_INVALID_OPERATION
_GLU_FORMATS = (C.GL_COLOR_INDEX, C.GL_DEPTH_COMPONENT, C.GL_RED, C.GL_GREEN, C.GL_BLUE,
                C.GL_ALPHA, C.GL_RGB, C.GL_RGBA, C.GL_LUMINANCE, C.GL_LUMINANCE_ALPHA,
                C.GL_STENCIL_INDEX, C.GL_BGR, C.GL_BGRA)
_GLU_TYPES = (C.GL_BITMAP, C.GL_BYTE, C.GL_UNSIGNED_BYTE, C.GL_SHORT, C.GL_UNSIGNED_SHORT,
              C.GL_INT, C.GL_UNSIGNED_INT, C.GL_FLOAT, *PACKED_TYPES)


def check_args(format_, type_) -> int:
    """libGLU's checkMipmapArgs / gluScaleImage checks: GLU_INVALID_ENUM for an unknown format
    or type, GLU_INVALID_OPERATION for a packed type whose fields do not fit the format."""
    if format_ not in _GLU_FORMATS or type_ not in _GLU_TYPES:
        return GLU_INVALID_ENUM
    if type_ in PACKED_TYPES:
        fields = len(PACKED_TYPES[type_][1])
        if format_ not in ((C.GL_RGB,) if fields == 3 else (C.GL_RGBA, C.GL_BGRA)):
            return GLU_INVALID_OPERATION
    return 0


def components(format_, type_) -> int:
    """elements_per_group: 1 for packed types, else the format's components."""
    if type_ in PACKED_TYPES:
        return 1
    return {C.GL_RGB: 3, C.GL_BGR: 3, C.GL_LUMINANCE_ALPHA: 2, C.GL_RGBA: 4, C.GL_BGRA: 4}.get(format_, 1)


def nearest_power(value: int) -> int:
    """libGLU's nearestPower: the power of two nearest `value` (3 * 2^k rounds up)."""
    power = 1
    while True:
        if value == 1:
            return power
        if value == 3:
            return power * 4
        value >>= 1
        power *= 2


def compute_log(value: int) -> int:
    return value.bit_length() - 1


def element_type(type_):
    """The numpy dtype of one element (packed types: the whole pixel)."""
    return PACKED_TYPES[type_][0] if type_ in PACKED_TYPES else BASIC_TYPES[type_]


def user_image(raw: bytes, store, width, height, format_, type_):
    """The user's image (height, width * components) as its elements, read as libGLU reads it
    under the unpack state: row length, alignment, skipped rows and pixels, swapped bytes."""
    dtype = np.dtype(element_type(type_))
    cmpts = components(format_, type_)
    group = dtype.itemsize * cmpts
    per_line = store.row_length if store.row_length > 0 else width
    row = per_line * group
    if row % store.alignment:
        row += store.alignment - row % store.alignment
    start = store.skip_rows * row + store.skip_pixels * group
    need = start + (height - 1) * row + width * group
    if len(raw) < need:
        from .pixel_unpack import ImageDataError
        raise ImageDataError(f"the {width}x{height} image (format 0x{int(format_):04X}, type "
                             f"0x{int(type_):04X}, with the unpack pixel-store state) needs {need} "
                             f"bytes of data, the array holds {len(raw)}")
    buffer = np.frombuffer(raw, dtype=np.uint8)
    offsets = start + np.arange(height)[:, None] * row + np.arange(width * group)[None, :]
    picked = buffer[offsets].reshape(height, width * cmpts, dtype.itemsize)
    if store.swap_bytes and dtype.itemsize > 1:
        picked = picked[..., ::-1]
    return np.ascontiguousarray(picked).view(dtype).reshape(height, width * cmpts)


@kernel()
def _scale_box(data, cmpts, widthin, heightin, widthout, heightout, out):
    """libGLU's scale_internal_<type>: the box filter of (convx, convy) input texels per output
    texel, weights and sums in float32 as the C code adds them; out[...] = totals / area."""
    convy = np.float32(heightin) / np.float32(heightout)
    convx = np.float32(widthin) / np.float32(widthout)
    convy_int = int(np.floor(convy))
    convy_float = np.float32(convy - np.float32(convy_int))
    convx_int = int(np.floor(convx))
    convx_float = np.float32(convx - np.float32(convx_int))
    area = np.float32(convx * convy)
    one = np.float32(1.0)
    totals = np.zeros(4, dtype=np.float32)
    size = data.shape[0]
    rowlen = widthin * cmpts
    lowy_int = 0
    lowy_float = np.float32(0.0)
    highy_int = convy_int
    highy_float = convy_float
    for i in range(heightout):
        if highy_int >= heightin:
            highy_int = heightin - 1
        lowx_int = 0
        lowx_float = np.float32(0.0)
        highx_int = convx_int
        highx_float = convx_float
        for j in range(widthout):
            for k in range(cmpts):
                totals[k] = 0.0
            if highy_int > lowy_int and highx_int > lowx_int:
                y_percent = one - lowy_float
                percent = np.float32(y_percent * (one - lowx_float))
                _add(totals, data, size, lowy_int * rowlen + lowx_int * cmpts, cmpts, percent)
                for ll in range(lowx_int + 1, highx_int):
                    _add(totals, data, size, lowy_int * rowlen + ll * cmpts, cmpts, y_percent)
                percent = np.float32(y_percent * highx_float)
                _add(totals, data, size, lowy_int * rowlen + highx_int * cmpts, cmpts, percent)
                y_percent = highy_float
                percent = np.float32(y_percent * (one - lowx_float))
                _add(totals, data, size, highy_int * rowlen + lowx_int * cmpts, cmpts, percent)
                for ll in range(lowx_int + 1, highx_int):
                    _add(totals, data, size, highy_int * rowlen + ll * cmpts, cmpts, y_percent)
                percent = np.float32(y_percent * highx_float)
                _add(totals, data, size, highy_int * rowlen + highx_int * cmpts, cmpts, percent)
                for m in range(lowy_int + 1, highy_int):
                    for k in range(cmpts):
                        left = _at(data, size, m * rowlen + lowx_int * cmpts + k)
                        right = _at(data, size, m * rowlen + highx_int * cmpts + k)
                        totals[k] += np.float32(np.float32(left * (one - lowx_float))
                                                + np.float32(right * highx_float))
            elif highy_int > lowy_int:
                x_percent = np.float32(highx_float - lowx_float)
                percent = np.float32((one - lowy_float) * x_percent)
                _add(totals, data, size, lowy_int * rowlen + lowx_int * cmpts, cmpts, percent)
                for m in range(lowy_int + 1, highy_int):
                    _add(totals, data, size, m * rowlen + lowx_int * cmpts, cmpts, x_percent)
                percent = np.float32(x_percent * highy_float)
                _add(totals, data, size, highy_int * rowlen + lowx_int * cmpts, cmpts, percent)
            elif highx_int > lowx_int:
                y_percent = np.float32(highy_float - lowy_float)
                percent = np.float32((one - lowx_float) * y_percent)
                _add(totals, data, size, lowy_int * rowlen + lowx_int * cmpts, cmpts, percent)
                for ll in range(lowx_int + 1, highx_int):
                    _add(totals, data, size, lowy_int * rowlen + ll * cmpts, cmpts, y_percent)
                percent = np.float32(y_percent * highx_float)
                _add(totals, data, size, lowy_int * rowlen + highx_int * cmpts, cmpts, percent)
            else:
                percent = np.float32(np.float32(highy_float - lowy_float) * np.float32(highx_float - lowx_float))
                _add(totals, data, size, lowy_int * rowlen + lowx_int * cmpts, cmpts, percent)
            for m in range(lowy_int + 1, highy_int):
                for ll in range(lowx_int + 1, highx_int):
                    _add(totals, data, size, m * rowlen + ll * cmpts, cmpts, one)
            for k in range(cmpts):
                out[i, j * cmpts + k] = totals[k] / area
            lowx_int = highx_int
            lowx_float = highx_float
            highx_int += convx_int
            highx_float = np.float32(highx_float + convx_float)
            if highx_float > 1:
                highx_float = np.float32(highx_float - one)
                highx_int += 1
        lowy_int = highy_int
        lowy_float = highy_float
        highy_int += convy_int
        highy_float = np.float32(highy_float + convy_float)
        if highy_float > 1:
            highy_float = np.float32(highy_float - one)
            highy_int += 1


@kernel(inline="always")
def _at(data, size, index):
    """An element of the flat image; past its end 0 (where the C code reads beyond its rows)."""
    return data[index] if index < size else np.float32(0.0)


@kernel(inline="always")
def _add(totals, data, size, index, cmpts, percent):
    for k in range(cmpts):
        totals[k] += np.float32(_at(data, size, index + k) * percent)


def _to_type(values: np.ndarray, dtype) -> np.ndarray:
    """float results stored in the C type: truncated toward zero (floats kept)."""
    if np.dtype(dtype).kind == "f":
        return values.astype(dtype)
    info = np.iinfo(dtype)
    return np.clip(np.trunc(np.nan_to_num(values.astype(np.float64))), info.min, info.max).astype(dtype)


def scale_typed(image: np.ndarray, cmpts, width_out, height_out) -> np.ndarray:
    """scale_internal_<type> of an image (height, width * cmpts) of one basic type; exactly
    halving images go to halve_typed."""
    height_in, width_in = image.shape[0], image.shape[1] // cmpts
    if width_in == width_out * 2 and height_in == height_out * 2:
        return halve_typed(image, cmpts)
    out = np.zeros((height_out, width_out * cmpts), dtype=np.float32)
    _scale_box(np.ascontiguousarray(image.astype(np.float32).reshape(-1)), cmpts, width_in, height_in,
               width_out, height_out, out)
    return _to_type(out, image.dtype)


def _c_divide(numerator: np.ndarray, divisor: int) -> np.ndarray:
    """C's integer division: toward zero."""
    return np.sign(numerator) * (np.abs(numerator) // divisor)


def halve_typed(image: np.ndarray, cmpts) -> np.ndarray:
    """halveImage_<type>: each 2x2 block's (a + b + c + d + 2) / 4 in integers (floats: the sum
    / 4); a single row or column halve1Dimage_<type>: (a + b) / 2 (floats: / 2.0)."""
    height, width = image.shape[0], image.shape[1] // cmpts
    pixels = image.reshape(height, width, cmpts)
    floating = image.dtype.kind == "f"
    wide = pixels.astype(np.float32 if floating else np.int64)
    if width == 1 or height == 1:
        line = wide.reshape(-1, cmpts)
        pairs = line[0:(line.shape[0] // 2) * 2:2] + line[1::2][:line.shape[0] // 2]
        halved = pairs / F32(2.0) if floating else _c_divide(pairs, 2)
        shape = (max(height // 2, 1), max(width // 2, 1))
    else:
        h, w = height // 2, width // 2
        total = (wide[0:2 * h:2, 0:2 * w:2] + wide[0:2 * h:2, 1:2 * w:2]
                 + wide[1:2 * h:2, 0:2 * w:2] + wide[1:2 * h:2, 1:2 * w:2])
        halved = total / F32(4.0) if floating else _c_divide(total + 2, 4)
        shape = (h, w)
    return halved.astype(image.dtype).reshape(shape[0], shape[1] * cmpts)


# -- gluScaleImage and gluBuild1DMipmaps: the 16-bit intermediate image ----------------------

def fill_image(image: np.ndarray, type_, index_format) -> np.ndarray:
    """libGLU's fill_image: elements as its unsigned short intermediate (ubyte * 257, byte *
    516, short * 2, uint >> 16, int >> 15, float * 65535; packed fields as their fraction *
    65535, truncated; indices as they are)."""
    if type_ in PACKED_TYPES:
        from .pixel_unpack import packed_fields
        _, bits, _ = PACKED_TYPES[type_]
        fields = packed_fields(image[..., None], type_).astype(np.float32)
        fractions = fields / (F32(2.0) ** np.array(bits, dtype=F32) - F32(1.0))
        return np.trunc(fractions * F32(65535)).astype(np.uint16).reshape(image.shape[0], -1)
    v = image.astype(np.float64 if type_ == C.GL_FLOAT else np.int64)
    if index_format:
        return _to_type(v, np.uint16) if type_ == C.GL_FLOAT else (v & 0xFFFF).astype(np.uint16)
    scale = {C.GL_UNSIGNED_BYTE: lambda x: x * 257, C.GL_BYTE: lambda x: x * 516,
             C.GL_UNSIGNED_SHORT: lambda x: x, C.GL_SHORT: lambda x: x * 2,
             C.GL_UNSIGNED_INT: lambda x: x >> 16, C.GL_INT: lambda x: x >> 15,
             C.GL_FLOAT: lambda x: np.trunc((F32(65535) * image.astype(F32)).astype(np.float64))}
    return (scale[type_](v).astype(np.int64) & 0xFFFF).astype(np.uint16)


def empty_image(values: np.ndarray, type_, index_format) -> np.ndarray:
    """libGLU's empty_image: the 16-bit intermediate as `type_` elements (ubyte >> 8, byte >> 9,
    short >> 1, uint * 65537, int * 65537 / 2, float / 65535; packed: fields rounded)."""
    v = values.astype(np.int64)
    if type_ in PACKED_TYPES:
        from .pixel_pack import _pack_fields
        _, bits, _ = PACKED_TYPES[type_]
        n = len(bits)
        f = (values.astype(np.float64) / 65535.0).reshape(values.shape[0], -1, n)
        fields = np.floor(f * (2.0 ** np.array(bits) - 1) + 0.5).astype(np.int64)
        return _pack_fields(fields, type_).astype(element_type(type_))
    if index_format:
        return v.astype(element_type(type_))
    convert = {C.GL_UNSIGNED_BYTE: lambda x: x >> 8, C.GL_BYTE: lambda x: x >> 9,
               C.GL_UNSIGNED_SHORT: lambda x: x, C.GL_SHORT: lambda x: x >> 1,
               C.GL_UNSIGNED_INT: lambda x: x * 65537, C.GL_INT: lambda x: (x * 65537) // 2}
    if type_ == C.GL_FLOAT:
        return (values.astype(F32) / F32(65535.0)).astype(np.float32)
    return convert[type_](v).astype(element_type(type_))


@kernel()
def _scale_internal(data, cmpts, widthin, heightin, widthout, heightout, out):
    """libGLU's scale_internal (of the 16-bit intermediate): for each output texel the box
    (lowx, lowy)-(highx, highy) of the input, wrapping around its edges, weighted by cover;
    (totals + 0.5) / area stored as an unsigned short."""
    convy = np.float32(np.float32(heightin) / np.float32(heightout))
    convx = np.float32(np.float32(widthin) / np.float32(widthout))
    halfconvx = np.float32(convx / np.float32(2.0))
    halfconvy = np.float32(convy / np.float32(2.0))
    totals = np.zeros(4, dtype=np.float32)
    for i in range(heightout):
        y = np.float32(np.float64(convy) * (i + 0.5))          # C: float * double
        if heightin > heightout:
            highy = np.float32(y + halfconvy)
            lowy = np.float32(y - halfconvy)
        else:
            highy = np.float32(np.float64(y) + 0.5)
            lowy = np.float32(np.float64(y) - 0.5)
        for j in range(widthout):
            x = np.float32(np.float64(convx) * (j + 0.5))
            if widthin > widthout:
                highx = np.float32(x + halfconvx)
                lowx = np.float32(x - halfconvx)
            else:
                highx = np.float32(np.float64(x) + 0.5)
                lowx = np.float32(np.float64(x) - 0.5)
            for k in range(cmpts):
                totals[k] = 0.0
            area = np.float32(0.0)
            y = lowy
            yint = int(np.floor(y))
            while y < highy:
                yindex = (yint + heightin) % heightin
                if highy < yint + 1:
                    ypercent = np.float32(highy - y)
                else:
                    ypercent = np.float32(np.float32(yint + 1) - y)
                x = lowx
                xint = int(np.floor(x))
                while x < highx:
                    xindex = (xint + widthin) % widthin
                    if highx < xint + 1:
                        xpercent = np.float32(highx - x)
                    else:
                        xpercent = np.float32(np.float32(xint + 1) - x)
                    percent = np.float32(xpercent * ypercent)
                    area = np.float32(area + percent)
                    temp = (xindex + yindex * widthin) * cmpts
                    for k in range(cmpts):
                        totals[k] = np.float32(totals[k] + np.float32(np.float32(data[temp + k]) * percent))
                    xint += 1
                    x = np.float32(xint)
                yint += 1
                y = np.float32(yint)
            for k in range(cmpts):
                value = (np.float64(totals[k]) + 0.5) / np.float64(area)      # in double, as C
                out[(j + i * widthout) * cmpts + k] = int(value) & 0xFFFF


def scale_internal(values: np.ndarray, cmpts, width_in, height_in, width_out, height_out) -> np.ndarray:
    """The 16-bit intermediate (height, width * cmpts) scaled; exact halvings by halveImage."""
    if width_in == width_out * 2 and height_in == height_out * 2:
        pixels = values.reshape(height_in, width_in, cmpts).astype(np.int64)
        total = pixels[0::2, 0::2] + pixels[0::2, 1::2] + pixels[1::2, 0::2] + pixels[1::2, 1::2]
        return ((total + 2) // 4).astype(np.uint16).reshape(height_out, width_out * cmpts)
    out = np.zeros(height_out * width_out * cmpts, dtype=np.int64)
    _scale_internal(np.ascontiguousarray(values.reshape(-1).astype(np.int64)), cmpts, width_in,
                    height_in, width_out, height_out, out)
    return out.astype(np.uint16).reshape(height_out, width_out * cmpts)


def pack_user_image(elements: np.ndarray, store, width, height, cmpts) -> bytes:
    """`elements` (height, width * cmpts) laid out as glReadPixels-style pack state `store`
    asks (row length, alignment, skips, swapped bytes), for gluScaleImage's output."""
    dtype = elements.dtype
    group = dtype.itemsize * cmpts
    per_line = store.row_length if store.row_length > 0 else width
    row = per_line * group
    if row % store.alignment:
        row += store.alignment - row % store.alignment
    start = store.skip_rows * row + store.skip_pixels * group
    data = np.ascontiguousarray(elements).view(np.uint8).reshape(height, width * cmpts, dtype.itemsize)
    if store.swap_bytes and dtype.itemsize > 1:
        data = data[..., ::-1]
    out = np.zeros(start + (height - 1) * row + width * group, dtype=np.uint8)
    offsets = start + np.arange(height)[:, None] * row + np.arange(width * group)[None, :]
    out[offsets] = data.reshape(height, -1)
    return out.tobytes()


# -- gluBuild3DMipmaps: libGLU's 3D filters -------------------------------------------------

def halve_3d(image: np.ndarray) -> np.ndarray:
    """halveImage3D (and halveImageSlice): each 2x2x2 block of a (d, h, w, c) image (2x2 or 2
    where a size is 1) averaged in double and stored truncated (shoveUbyte and alike); floats
    are kept."""
    values = image.astype(np.float64)
    count = 1
    for axis in range(3):
        if values.shape[axis] > 1:
            n = values.shape[axis] // 2
            values = np.take(values, np.arange(0, 2 * n, 2), axis=axis) + np.take(values, np.arange(1, 2 * n, 2), axis=axis)
            count *= 2
    values = values / count
    return values.astype(image.dtype) if image.dtype.kind == "f" else _to_type(values, image.dtype)


@kernel()
def _scale_internal_3d(data, cmpts, win, hin, din, wout, hout, dout, out):
    """libGLU's scaleInternal3D: scale_internal's box filter with a third axis."""
    convz = np.float32(np.float32(din) / np.float32(dout))
    convy = np.float32(np.float32(hin) / np.float32(hout))
    convx = np.float32(np.float32(win) / np.float32(wout))
    halfconvx = np.float32(convx / np.float32(2.0))
    halfconvy = np.float32(convy / np.float32(2.0))
    halfconvz = np.float32(convz / np.float32(2.0))
    totals = np.zeros(4, dtype=np.float32)
    for d in range(dout):
        z = np.float32(np.float64(convz) * (d + 0.5))
        if din > dout:
            highz, lowz = np.float32(z + halfconvz), np.float32(z - halfconvz)
        else:
            highz, lowz = np.float32(np.float64(z) + 0.5), np.float32(np.float64(z) - 0.5)
        for i in range(hout):
            y = np.float32(np.float64(convy) * (i + 0.5))
            if hin > hout:
                highy, lowy = np.float32(y + halfconvy), np.float32(y - halfconvy)
            else:
                highy, lowy = np.float32(np.float64(y) + 0.5), np.float32(np.float64(y) - 0.5)
            for j in range(wout):
                x = np.float32(np.float64(convx) * (j + 0.5))
                if win > wout:
                    highx, lowx = np.float32(x + halfconvx), np.float32(x - halfconvx)
                else:
                    highx, lowx = np.float32(np.float64(x) + 0.5), np.float32(np.float64(x) - 0.5)
                for k in range(cmpts):
                    totals[k] = 0.0
                volume = np.float32(0.0)
                z = lowz
                zint = int(np.floor(z))
                while z < highz:
                    zindex = (zint + din) % din
                    zpercent = np.float32(highz - z) if highz < zint + 1 else np.float32(np.float32(zint + 1) - z)
                    y = lowy
                    yint = int(np.floor(y))
                    while y < highy:
                        yindex = (yint + hin) % hin
                        ypercent = np.float32(highy - y) if highy < yint + 1 else np.float32(np.float32(yint + 1) - y)
                        x = lowx
                        xint = int(np.floor(x))
                        while x < highx:
                            xindex = (xint + win) % win
                            xpercent = np.float32(highx - x) if highx < xint + 1 else np.float32(np.float32(xint + 1) - x)
                            percent = np.float32(np.float32(xpercent * ypercent) * zpercent)
                            volume = np.float32(volume + percent)
                            temp = (xindex + yindex * win + zindex * win * hin) * cmpts
                            for k in range(cmpts):
                                totals[k] = np.float32(totals[k] + np.float32(np.float32(data[temp + k]) * percent))
                            xint += 1
                            x = np.float32(xint)
                        yint += 1
                        y = np.float32(yint)
                    zint += 1
                    z = np.float32(zint)
                for k in range(cmpts):
                    value = (np.float64(totals[k]) + 0.5) / np.float64(volume)
                    out[((d * hout + i) * wout + j) * cmpts + k] = int(value) & 0xFFFF


def scale_internal_3d(values: np.ndarray, cmpts, size_in, size_out) -> np.ndarray:
    """The 16-bit intermediate (d, h, w * cmpts) scaled to `size_out` (w, h, d)."""
    (win, hin, din), (wout, hout, dout) = size_in, size_out
    out = np.zeros(wout * hout * dout * cmpts, dtype=np.int64)
    _scale_internal_3d(np.ascontiguousarray(values.reshape(-1).astype(np.int64)), cmpts, win, hin, din,
                       wout, hout, dout, out)
    return out.astype(np.uint16).reshape(dout, hout, wout * cmpts)
