"""Texturing in the fragment stage: sampling as llvmpipe samples (gallivm's lp_bld_sample*.c),
the level of detail from each 2x2 pixel quad, the texture environments (Mesa's fixed-function
fragment program, in float32), and the colour sum.

Packing (`texture_state`, once per state change; the texels once per object version):
- `ints` int64 (units, N_INTS): per texturing unit (in enabled_units order) the dimensions, the
  sampling path, filters, wraps, first and last level, the level-of-detail adjustments llvmpipe
  applies, the environment (combine modes, sources, operands), and per level its width, height,
  depth and the offset of its first texel in `texels`;
- `floats` float32 (units, N_FLOATS): border colour, min/max LOD, LOD bias, environment colour,
  RGB and alpha scales;
- `texels` uint32: every level of every unit's object, RGBA8 packed with R in the low byte,
  row after row (x fastest, then y, then z), borders stripped (Mesa strips texture borders for
  gallium drivers).

Which path llvmpipe takes (lp_build_sample_soa_code): the 8-bit AoS path for these 8-bit
formats when every wrap of the target is REPEAT or CLAMP_TO_EDGE: NEAREST floors u*size; LINEAR
rounds u*size*256 to an integer, subtracts 128 and splits it into a texel (>> 8) and an 8-bit
weight (& 255), filtering as a + ((w * (b - a) + 128) >> 8); the mipmap weight is trunc(frac*256).
Otherwise (CLAMP, CLAMP_TO_BORDER, MIRRORED_REPEAT) the float SoA path: texels as c/255,
LINEAR at u*size - 0.5 with float weights and fused lerps, the border colour as floats.
The "linear" rasterizer (lp_linear*.c), which takes simple textured draws without a depth
buffer, never runs here: the reference context always has a 24-bit depth buffer.

The course mode (softrender.Context(w, h, texture_model="course")): NEAREST picks the texel
round(u * size) (halves up) instead of floor(u * size), as the course text states it; everything
else stays OpenGL's.

Level of detail (lp_build_lod_selector, per 2x2 quad: the derivatives are the differences of
s/q, t/q, r/q between the quad's top-left pixel and its right and lower neighbours in llvmpipe's
y-down window space): rho^2 = max((w ds/dx)^2 + (h dt/dx)^2 [+ (d dr/dx)^2], the same in y) (the
1D rho is max(|ds/dx|, |ds/dy|) * w); without bias or clamps and with no or nearest mipmapping
the level is round(log2 rho) from the exponent bits; otherwise lambda = 0.5 * fast_log2(rho^2)
(exponent plus mantissa - 1), plus the bias, clamped to [min, max] LOD; minified when lambda > 0, each quad on its own (measured: taking the min/mag choice of the
first quad of each 8-pixel vector for both, as lp_bld_sample_aos.c's FIXME suggests, puts 4
pixels of the mipmap scenes off).
"""
import math

import numpy as np

from .. import constants as C
from ..state.texture import enabled_units
from .jit import kernel
from .rounding import fma32_fast

MAX_LEVELS = 16
AOS_MAX_UNITS = 8

# ints, per unit
(T_DIMS, T_AOS, T_MIN, T_MAG, T_MIP, T_WRAP_S, T_WRAP_T, T_WRAP_R, T_FIRST, T_LAST, T_LOD_FAST,
 T_MIN_MAX_EQUAL, T_APPLY_MIN, T_APPLY_MAX, T_BIAS, T_NEEDS_LOD, T_MODE_RGB, T_MODE_A,
 T_SRC_RGB, T_OP_RGB, T_SRC_A, T_OP_A, T_COURSE, T_FAST_RGB, T_FAST_A, T_LEVELS) = (
     0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 21, 24, 27, 30, 31, 32, 33)
# The common combine functions, computed without the general machinery: 0 none of these,
# 1 the texture, 2 the previous colour, 3 their product (REPLACE and MODULATE as the legacy
# modes give them, scales 1)
FAST_TEXTURE, FAST_PREVIOUS, FAST_MODULATE = 1, 2, 3
N_INTS = T_LEVELS + 4 * MAX_LEVELS          # per level: width, height, depth, texel offset
# floats, per unit
F_BORDER, F_MIN_LOD, F_MAX_LOD, F_BIAS, F_ENV, F_RGB_SCALE, F_ALPHA_SCALE, N_FLOATS = 0, 4, 5, 6, 7, 11, 12, 13

WRAPS = {C.GL_REPEAT: 0, C.GL_CLAMP: 1, C.GL_CLAMP_TO_EDGE: 2, C.GL_CLAMP_TO_BORDER: 3,
         C.GL_MIRRORED_REPEAT: 4}
W_REPEAT, W_CLAMP, W_EDGE, W_BORDER, W_MIRROR = range(5)
# min filter -> (image filter: 0 nearest, 1 linear; mip filter: 0 none, 1 nearest, 2 linear)
MIN_FILTERS = {C.GL_NEAREST: (0, 0), C.GL_LINEAR: (1, 0), C.GL_NEAREST_MIPMAP_NEAREST: (0, 1),
               C.GL_LINEAR_MIPMAP_NEAREST: (1, 1), C.GL_NEAREST_MIPMAP_LINEAR: (0, 2),
               C.GL_LINEAR_MIPMAP_LINEAR: (1, 2)}
COMBINE_MODES = {C.GL_REPLACE: 0, C.GL_MODULATE: 1, C.GL_ADD: 2, C.GL_ADD_SIGNED: 3,
                 C.GL_INTERPOLATE: 4, C.GL_SUBTRACT: 5, C.GL_DOT3_RGB: 6, C.GL_DOT3_RGBA: 7}
M_REPLACE, M_MODULATE, M_ADD, M_ADD_SIGNED, M_INTERPOLATE, M_SUBTRACT, M_DOT3_RGB, M_DOT3_RGBA = range(8)
# sources: 0 this unit's texture, 1 constant, 2 primary colour, 3 previous, 4 + n texture unit n
S_TEXTURE, S_CONSTANT, S_PRIMARY, S_PREVIOUS, S_TEXTURE0 = 0, 1, 2, 3, 4
OPERANDS = {C.GL_SRC_COLOR: 0, C.GL_ONE_MINUS_SRC_COLOR: 1, C.GL_SRC_ALPHA: 2, C.GL_ONE_MINUS_SRC_ALPHA: 3}
DIMS = {C.GL_TEXTURE_1D: 1, C.GL_TEXTURE_2D: 2, C.GL_TEXTURE_3D: 3}

F32 = np.float32
INV_255 = np.float32(1.0 / 255.0)
SQRT2 = np.float32(1.4142135623730951)
PIPE_MAX_TEXTURE_LEVELS = 15


class TextureState:
    """What the kernels read: ints, floats, texels (see the module's docstring); `n_units`:
    how many units texture; `needs_lod`: whether any of them needs derivatives."""

    def __init__(self, ints, floats, texels, needs_lod):
        self.ints, self.floats, self.texels = ints, floats, texels
        self.n_units = len(ints)
        self.needs_lod = needs_lod

    @property
    def arrays(self):
        return self.ints, self.floats, self.texels


NO_TEXTURE = TextureState(np.zeros((1, N_INTS), np.int64), np.zeros((1, N_FLOATS), np.float32),
                          np.zeros(1, np.uint32), False)
NO_TEXTURE.n_units = 0


def texture_state(state) -> TextureState:
    """The packed texture state of the enabled units (NO_TEXTURE without any)."""
    return state.derived("texture_pack", _pack)


def _pack(state) -> TextureState:
    units = enabled_units(state)
    if not units:
        return NO_TEXTURE
    ints = np.zeros((len(units), N_INTS), np.int64)
    floats = np.zeros((len(units), N_FLOATS), np.float32)
    chunks, offset = [], 0
    slots = {index: slot for slot, (index, _, _) in enumerate(units)}
    for slot, (index, target, obj) in enumerate(units):
        levels = _packed_levels(obj)
        for level, texels in enumerate(levels):
            if texels is None or level >= MAX_LEVELS:
                continue
            d, h, w = texels.shape
            ints[slot, T_LEVELS + 4 * level:T_LEVELS + 4 * level + 4] = (w, h, d, offset)
            chunks.append(texels.reshape(-1))
            offset += texels.size
        _sampler(ints[slot], floats[slot], target, obj, state.textures.units[index])
        ints[slot, T_COURSE] = int(state.textures.model == "course")
        _environment(ints[slot], floats[slot], state.textures.units[index].env,
                     obj.image(obj.base_level).base_format, slots)
    texels = np.concatenate(chunks) if chunks else np.zeros(1, np.uint32)
    return TextureState(ints, floats, texels, bool(ints[:, T_NEEDS_LOD].any()))


def _packed_levels(obj):
    """The object's levels as uint32 RGBA8 (d, h, w) without borders, cached by version."""
    cached = getattr(obj, "packed", None)
    if cached is not None and cached[0] == obj.version:
        return cached[1]
    levels = []
    for img in obj.levels:
        if img is None:
            levels.append(None)
            continue
        b = img.border
        texels = np.ascontiguousarray(img.texels, dtype=np.uint8)
        if b:
            texels = texels[b:texels.shape[0] - b if texels.shape[0] > 2 * b else None,
                            b:texels.shape[1] - b if texels.shape[1] > 2 * b else None,
                            b:texels.shape[2] - b]
        levels.append(np.ascontiguousarray(texels).view(np.uint32)[..., 0])
    obj.packed = (obj.version, levels)
    return levels


def _sampler(ti, tf, target, obj, unit):
    """Sampler state as Mesa's state tracker and llvmpipe derive it (st_convert_sampler,
    lp_sampler_static_sampler_state)."""
    dims = DIMS[target]
    ti[T_DIMS] = dims
    wraps = [WRAPS.get(w, W_REPEAT) for w in (obj.wrap_s, obj.wrap_t, obj.wrap_r)][:dims]
    ti[T_WRAP_S:T_WRAP_S + len(wraps)] = wraps
    ti[T_AOS] = int(all(w in (W_REPEAT, W_EDGE) for w in wraps))
    ti[T_MIN], ti[T_MIP] = MIN_FILTERS.get(obj.min_filter, (0, 0))
    ti[T_MAG] = 1 if obj.mag_filter == C.GL_LINEAR else 0
    first = obj.base_level
    ti[T_FIRST] = first
    ti[T_LAST] = obj.last_level() if ti[T_MIP] else first
    # st_convert_sampler: bias = object + unit, clamped and rounded to 1/256; min_lod >= 0;
    # min and max swapped when max < min
    bias = np.float32(obj.lod_bias) + np.float32(unit.env.lod_bias)
    bias = np.float32(np.round(np.float32(min(max(float(bias), -16.0), 16.0)) * 256.0) / 256.0)
    min_lod = np.float32(max(obj.min_lod, 0.0))
    max_lod = np.float32(obj.max_lod)
    if max_lod < min_lod:
        min_lod, max_lod = max_lod, min_lod
    tf[F_MIN_LOD], tf[F_MAX_LOD], tf[F_BIAS] = min_lod, max_lod, bias
    needs = ti[T_MIP] != 0 or ti[T_MIN] != ti[T_MAG]
    ti[T_NEEDS_LOD] = int(needs)
    if needs:
        ti[T_MIN_MAX_EQUAL] = int(min_lod == max_lod)
        ti[T_APPLY_MIN] = int(min_lod > 0.0 and min_lod != max_lod)
        ti[T_APPLY_MAX] = int(max_lod < PIPE_MAX_TEXTURE_LEVELS - 1 and min_lod != max_lod)
    ti[T_BIAS] = int(bias != 0.0)
    ti[T_LOD_FAST] = int(not (ti[T_BIAS] or ti[T_APPLY_MIN] or ti[T_APPLY_MAX]) and ti[T_MIP] != 2)
    tf[F_BORDER:F_BORDER + 4] = _border(obj.border_color, obj.image(first).base_format)


def _border(color, base_format):
    """The border colour as the sampler returns it for an 8-bit format of this base format."""
    r, g, b, a = (min(max(float(c), 0.0), 1.0) for c in color)
    return {C.GL_ALPHA: (0.0, 0.0, 0.0, a), C.GL_LUMINANCE: (r, r, r, 1.0),
            C.GL_LUMINANCE_ALPHA: (r, r, r, a), C.GL_INTENSITY: (r, r, r, r),
            C.GL_RGB: (r, g, b, 1.0)}.get(base_format, (r, g, b, a))


def _environment(ti, tf, env, base_format, slots):
    """The unit's environment as combine state: the legacy modes as Mesa derives them
    (texstate.c calculate_derived_texenv), GL_COMBINE as given."""
    if env.mode == C.GL_COMBINE:
        mode_rgb, mode_a = env.combine_rgb, env.combine_alpha
        src_rgb, src_a = list(env.source_rgb), list(env.source_alpha)
        op_rgb, op_a = list(env.operand_rgb), list(env.operand_alpha)
        rgb_scale, alpha_scale = env.rgb_scale, env.alpha_scale
    else:
        mode_rgb, mode_a, src_rgb, src_a, op_rgb, op_a = derived_env(env.mode, base_format)
        rgb_scale = alpha_scale = 1.0
    ti[T_MODE_RGB] = COMBINE_MODES.get(mode_rgb, M_MODULATE)
    ti[T_MODE_A] = COMBINE_MODES.get(mode_a, M_MODULATE)
    for i in range(3):
        ti[T_SRC_RGB + i] = _source(src_rgb[i], slots)
        ti[T_SRC_A + i] = _source(src_a[i], slots)
        ti[T_OP_RGB + i] = OPERANDS.get(op_rgb[i], 0)
        ti[T_OP_A + i] = OPERANDS.get(op_a[i], 2)
    tf[F_ENV:F_ENV + 4] = [min(max(float(c), 0.0), 1.0) for c in env.color]
    tf[F_RGB_SCALE], tf[F_ALPHA_SCALE] = rgb_scale, alpha_scale
    ti[T_FAST_RGB] = _fast(ti[T_MODE_RGB], ti[T_SRC_RGB:T_SRC_RGB + 2], ti[T_OP_RGB:T_OP_RGB + 2], 0, rgb_scale)
    ti[T_FAST_A] = _fast(ti[T_MODE_A], ti[T_SRC_A:T_SRC_A + 2], ti[T_OP_A:T_OP_A + 2], 2, alpha_scale)


def _fast(mode, sources, operands, plain, scale) -> int:
    """The FAST_* code of one combine function (0 when it needs the general evaluation)."""
    if scale != 1.0 or operands[0] != plain:
        return 0
    if mode == M_REPLACE:
        return {S_TEXTURE: FAST_TEXTURE, S_PREVIOUS: FAST_PREVIOUS}.get(int(sources[0]), 0)
    if mode == M_MODULATE and operands[1] == plain and {int(sources[0]), int(sources[1])} == {S_TEXTURE, S_PREVIOUS}:
        return FAST_MODULATE
    return 0


def _source(src, slots):
    if src == C.GL_TEXTURE:
        return S_TEXTURE
    if src == C.GL_CONSTANT:
        return S_CONSTANT
    if src == C.GL_PRIMARY_COLOR:
        return S_PRIMARY
    if src == C.GL_PREVIOUS:
        return S_PREVIOUS
    n = src - C.GL_TEXTURE0
    return S_TEXTURE0 + slots[n] if n in slots else S_TEXTURE0 - 1 - n   # negative: a disabled unit


def derived_env(mode, base_format):
    """(mode_rgb, mode_a, sources rgb, sources a, operands rgb, operands a) of a legacy
    environment mode for a base format, as OpenGL 1.5's tables 3.22-3.23 define them in Mesa's
    combine terms."""
    src_rgb = [C.GL_TEXTURE, C.GL_PREVIOUS, C.GL_CONSTANT]
    src_a = [C.GL_TEXTURE, C.GL_PREVIOUS, C.GL_CONSTANT]
    op_rgb = [C.GL_SRC_COLOR, C.GL_SRC_COLOR, C.GL_SRC_ALPHA]
    op_a = [C.GL_SRC_ALPHA, C.GL_SRC_ALPHA, C.GL_SRC_ALPHA]
    if base_format == C.GL_ALPHA:
        src_rgb[0] = C.GL_PREVIOUS
    elif base_format in (C.GL_LUMINANCE, C.GL_RGB):
        src_a[0] = C.GL_PREVIOUS
    if mode in (C.GL_REPLACE, C.GL_MODULATE):
        mode_rgb = C.GL_REPLACE if base_format == C.GL_ALPHA else mode
        mode_a = mode
    elif mode == C.GL_DECAL:
        mode_rgb, mode_a = C.GL_INTERPOLATE, C.GL_REPLACE
        src_a[0] = C.GL_PREVIOUS
        if base_format in (C.GL_ALPHA, C.GL_LUMINANCE, C.GL_LUMINANCE_ALPHA, C.GL_INTENSITY):
            src_rgb[0] = C.GL_PREVIOUS
        elif base_format == C.GL_RGB:
            mode_rgb = C.GL_REPLACE
        else:
            src_rgb[2] = C.GL_TEXTURE
    elif mode == C.GL_BLEND:
        mode_rgb, mode_a = C.GL_INTERPOLATE, C.GL_MODULATE
        if base_format == C.GL_ALPHA:
            mode_rgb = C.GL_REPLACE
        else:
            if base_format == C.GL_INTENSITY:
                mode_a = C.GL_INTERPOLATE
                src_a[0] = C.GL_CONSTANT
                op_a[2] = C.GL_SRC_ALPHA
            src_rgb[2] = src_a[2] = C.GL_TEXTURE
            src_rgb[0] = C.GL_CONSTANT
            op_rgb[2] = C.GL_SRC_COLOR
    else:   # GL_ADD
        mode_rgb = C.GL_REPLACE if base_format == C.GL_ALPHA else C.GL_ADD
        mode_a = C.GL_ADD if base_format == C.GL_INTENSITY else C.GL_MODULATE
    mode_rgb = mode_rgb if src_rgb[0] != C.GL_PREVIOUS else C.GL_REPLACE
    mode_a = mode_a if src_a[0] != C.GL_PREVIOUS else C.GL_REPLACE
    return mode_rgb, mode_a, src_rgb, src_a, op_rgb, op_a


# -- number helpers as gallivm computes them ----------------------------------------------------

@kernel(inline="always")
def _ifloor(x):
    return np.int64(np.floor(x)) if abs(x) < 2.0e9 else np.int64(-2147483648)


@kernel(inline="always")
def _itrunc(x):
    return np.int64(x) if abs(x) < 2.0e9 else np.int64(-2147483648)


@kernel(inline="always")
def _iround(x):
    """cvtps2dq: to the nearest integer, halves to even."""
    return np.int64(np.rint(x)) if abs(x) < 2.0e9 else np.int64(-2147483648)


@kernel(inline="always")
def _fract(x):
    return np.float32(x - np.float32(np.floor(x)))


@kernel(inline="always")
def _exponent(x):
    """The unbiased exponent of a normal float32 x (lp_build_extract_exponent); -127 for 0."""
    if x == 0.0:
        return np.int64(-127)
    return np.int64(math.frexp(np.float64(x))[1] - 1)


@kernel(inline="always")
def _mantissa(x):
    """x's mantissa as a float in [1, 2) (lp_build_extract_mantissa)."""
    return np.float32(2.0 * math.frexp(np.float64(x))[0])


@kernel(inline="always")
def _lerpf(w, a, b):
    return fma32_fast(w, np.float32(b - a), a)


# -- level of detail ----------------------------------------------------------------------------

@kernel(inline="always")
def level_of_detail(ti, tf, ds_dx, dt_dx, dr_dx, ds_dy, dt_dy, dr_dy):
    """(level0, level1, mipmap weight as a float in [0, 1), minified) for one quad from the
    derivatives of its coordinates, as lp_build_lod_selector and the mip level selection
    compute them."""
    dims = ti[T_DIMS]
    first = ti[T_FIRST]
    last = ti[T_LAST]
    base = T_LEVELS + 4 * first
    w = np.float32(ti[base])
    h = np.float32(ti[base + 1])
    d = np.float32(ti[base + 2])
    mip = ti[T_MIP]
    if ti[T_MIN_MAX_EQUAL]:
        lod = np.float32(tf[F_MIN_LOD])
    else:
        squared = dims > 1
        if squared:
            ax = np.float32(ds_dx * w)
            ay = np.float32(ds_dy * w)
            bx = np.float32(dt_dx * h)
            by = np.float32(dt_dy * h)
            rx = np.float32(np.float32(ax * ax) + np.float32(bx * bx))
            ry = np.float32(np.float32(ay * ay) + np.float32(by * by))
            if dims > 2:
                cx = np.float32(dr_dx * d)
                cy = np.float32(dr_dy * d)
                rx = np.float32(rx + np.float32(cx * cx))
                ry = np.float32(ry + np.float32(cy * cy))
            rho = rx if rx > ry else ry
        else:
            rho = np.float32(max(abs(np.float32(ds_dx)), abs(np.float32(ds_dy))) * w)
        if not (rho == rho) or abs(rho) == np.inf:
            rho = np.float32(0.0)
        if ti[T_LOD_FAST]:
            # round(log2 rho) from the exponent bits; minified when rho > 1
            if squared:
                ipart = (_exponent(rho) + 1) >> 1
            else:
                ipart = _exponent(np.float32(rho * SQRT2))
            return _nearest_levels(ipart, first, last, mip, rho > 1.0)
        if not squared:
            rho = np.float32(rho * rho)
        lod = np.float32(np.float32(np.float32(_exponent(rho) - 1) + _mantissa(rho)) * np.float32(0.5))
        if rho == 0.0:
            lod = np.float32(-64.0)
        if ti[T_BIAS]:
            lod = np.float32(lod + tf[F_BIAS])
        if ti[T_APPLY_MAX]:
            lod = min(lod, np.float32(tf[F_MAX_LOD]))
        if ti[T_APPLY_MIN]:
            lod = max(lod, np.float32(tf[F_MIN_LOD]))
    minified = lod > 0.0
    if mip == 2:
        ipart = np.int64(np.floor(lod))
        frac = np.float32(lod - np.float32(ipart))
        level0 = ipart + first
        if level0 < first:
            return first, first, np.float32(0.0), minified
        if level0 >= last:
            return last, last, np.float32(0.0), minified
        return level0, level0 + 1, frac, minified
    return _nearest_levels(_iround(lod), first, last, mip, minified)


@kernel(inline="always")
def _nearest_levels(ipart, first, last, mip, minified):
    level = first
    if mip != 0:
        level = min(max(ipart + first, first), last)
    return level, level, np.float32(0.0), minified


# -- sampling -----------------------------------------------------------------------------------

@kernel(inline="always")
def _texel(texels, offset, w, h, x, y, z):
    return texels[offset + (z * h + y) * w + x]


@kernel(inline="always")
def _channel(c, k):
    return np.int64((c >> (8 * k)) & 0xFF)


@kernel(inline="always")
def _course_nearest(s, size, wrap):
    """The course text's nearest texel: u * size rounded (halves up) where OpenGL floors it,
    then wrapped (REPEAT, MIRRORED_REPEAT) or clamped to the image."""
    i = _ifloor(np.float32(np.float32(s * np.float32(size)) + np.float32(0.5)))
    if wrap == W_REPEAT:
        return i % size
    if wrap == W_MIRROR:
        i = i % (2 * size)
        return i if i < size else 2 * size - 1 - i
    return min(max(i, 0), size - 1)


@kernel(inline="always")
def _aos_nearest_coord(s, size, wrap):
    """The texel index of a nearest sample on the AoS path (lp_build_sample_wrap_nearest_int)."""
    if wrap == W_REPEAT:
        if size & (size - 1) == 0:
            return _ifloor(np.float32(s * np.float32(size))) & (size - 1)
        return min(_itrunc(np.float32(min(_fract(s), np.float32(0.99999994)) * np.float32(size))), size - 1)
    return min(max(_ifloor(np.float32(s * np.float32(size))), 0), size - 1)


@kernel(inline="always")
def _aos_linear_coord(s, size, wrap):
    """(texel 0, texel 1, weight in 1/256) of a linear sample on the AoS path."""
    if wrap == W_REPEAT and size & (size - 1) != 0:
        c = _iround(np.float32(np.float32(_fract(s) * np.float32(size)) * np.float32(256.0))) - 128
        weight = c & 255
        x0 = c >> 8
        if x0 < 0:
            x0 = size - 1
        x0 = min(x0, size - 1)
        return x0, (x0 + 1 if x0 != size - 1 else 0), weight
    c = _iround(np.float32(s * np.float32(size * 256))) - 128
    weight = c & 255
    x0 = c >> 8
    if wrap == W_REPEAT:
        return x0 & (size - 1), (x0 + 1) & (size - 1), weight
    return min(max(x0, 0), size - 1), min(max(x0 + 1, 0), size - 1), weight


LANE_MASK = np.uint64(0x00FF00FF00FF00FF)
LANE_HALF = np.uint64(0x0080008000800080)


@kernel(inline="always")
def _spread(c):
    """RGBA8 packed in a uint32 to four 16-bit lanes of a uint64 (R lowest)."""
    c = np.uint64(c)
    return ((c & np.uint64(0xFF)) | ((c & np.uint64(0xFF00)) << np.uint64(8))
            | ((c & np.uint64(0xFF0000)) << np.uint64(16)) | ((c & np.uint64(0xFF000000)) << np.uint64(24)))


@kernel(inline="always")
def _lerp_lanes(w, a, b):
    """llvmpipe's 8-bit lerp with a weight w in 1/256 on the four lanes at once: its pmulhrsw
    computes a + ((w ((b - a) << 7) + 2^14) >> 15) = a + floor((w (b - a) + 128) / 256), which
    is (a (256 - w) + b w + 128) >> 8, where no lane overflows 16 bits."""
    wu = np.uint64(w)
    return ((a * (np.uint64(256) - wu) + b * wu + LANE_HALF) >> np.uint64(8)) & LANE_MASK


@kernel(inline="always")
def _aos_sample(ti, texels, level, linear, s, t, r):
    """One level on the 8-bit path: the filtered texel as four 16-bit lanes (_spread)."""
    dims = ti[T_DIMS]
    lv = T_LEVELS + 4 * level
    w = ti[lv]
    h = ti[lv + 1]
    d = ti[lv + 2]
    off = ti[lv + 3]
    if not linear:
        if ti[T_COURSE]:
            x = _course_nearest(s, w, ti[T_WRAP_S])
            y = _course_nearest(t, h, ti[T_WRAP_T]) if dims > 1 else 0
            z = _course_nearest(r, d, ti[T_WRAP_R]) if dims > 2 else 0
        else:
            x = _aos_nearest_coord(s, w, ti[T_WRAP_S])
            y = _aos_nearest_coord(t, h, ti[T_WRAP_T]) if dims > 1 else 0
            z = _aos_nearest_coord(r, d, ti[T_WRAP_R]) if dims > 2 else 0
        return _spread(_texel(texels, off, w, h, x, y, z))
    x0, x1, ws = _aos_linear_coord(s, w, ti[T_WRAP_S])
    if dims == 1:
        return _lerp_lanes(ws, _spread(texels[off + x0]), _spread(texels[off + x1]))
    y0, y1, wt = _aos_linear_coord(t, h, ti[T_WRAP_T])
    z0, z1, wr = _aos_linear_coord(r, d, ti[T_WRAP_R]) if dims > 2 else (0, 0, 0)
    v = np.uint64(0)
    for layer in range(2 if dims == 3 else 1):    # one inlined bilinear step for both layers
        z = z1 if layer else z0
        vl = _lerp_lanes(wt, _lerp_lanes(ws, _spread(_texel(texels, off, w, h, x0, y0, z)),
                                         _spread(_texel(texels, off, w, h, x1, y0, z))),
                         _lerp_lanes(ws, _spread(_texel(texels, off, w, h, x0, y1, z)),
                                     _spread(_texel(texels, off, w, h, x1, y1, z))))
        v = _lerp_lanes(wr, v, vl) if layer else vl
    return v


@kernel(inline="always")
def _lane(v, k):
    return np.float32(np.float32((v >> np.uint64(16 * k)) & np.uint64(0xFF)) * INV_255)


@kernel(inline="always")
def _mirror(s):
    """lp_build_coord_mirror (positive only): |2 (s/2 - round(s/2))|."""
    c = np.float32(s * np.float32(0.5))
    f = np.float32(c - np.float32(np.rint(c)))
    m = abs(np.float32(f + f))
    return m if m > 0.0 else np.float32(0.0)


@kernel(inline="always")
def _soa_nearest_coord(s, size, wrap):
    """The texel index of a nearest sample on the float path; -1 or size for the border."""
    fs = np.float32(size)
    if wrap == W_REPEAT:
        if size & (size - 1) == 0:
            return _ifloor(np.float32(s * fs)) & (size - 1)
        return min(_itrunc(np.float32(min(_fract(s), np.float32(0.99999994)) * fs)), size - 1)
    if wrap == W_CLAMP or wrap == W_EDGE:
        return min(max(_itrunc(np.float32(s * fs)), 0), size - 1)
    if wrap == W_BORDER:
        return _ifloor(np.float32(s * fs))
    return min(_itrunc(np.float32(_mirror(s) * fs)), size - 1)


@kernel(inline="always")
def _soa_linear_coord(s, size, wrap):
    """(texel 0, texel 1, float weight) of a linear sample on the float path
    (lp_build_sample_wrap_linear); texels outside [0, size) take the border colour."""
    fs = np.float32(size)
    half = np.float32(0.5)
    if wrap == W_REPEAT:
        if size & (size - 1) == 0:
            c = np.float32(np.float32(s * fs) - half)
            x0 = _ifloor(c)
            return x0 & (size - 1), (x0 + 1) & (size - 1), np.float32(c - np.float32(x0))
        c = np.float32(np.float32(_fract(s) * fs) - half)
        x0 = _ifloor(c)
        weight = np.float32(c - np.float32(x0))
        if c < 0.0:
            x0 = size - 1
        return x0, (x0 + 1 if x0 != size - 1 else 0), weight
    if wrap == W_CLAMP:
        c = np.float32(s * fs)
        c = min(max(c, np.float32(0.0)), fs)
        c = np.float32(c - half)
        x0 = _ifloor(c)
        return x0, x0 + 1, np.float32(c - np.float32(x0))
    if wrap == W_EDGE:
        c = min(np.float32(s * fs), fs)
        c = max(np.float32(c - half), np.float32(0.0))
        x0 = _ifloor(c)
        return x0, min(x0 + 1, size - 1), np.float32(c - np.float32(x0))
    if wrap == W_BORDER:
        c = np.float32(np.float32(s * fs) - half)
        x0 = _ifloor(c)
        return x0, x0 + 1, np.float32(c - np.float32(x0))
    c = np.float32(np.float32(_mirror(s) * fs) - half)
    x0 = _ifloor(c)
    weight = np.float32(c - np.float32(x0))
    return max(x0, 0), min(x0 + 1, size - 1), weight


@kernel(inline="always")
def _soa_texel(ti, tf, texels, off, w, h, d, x, y, z, k):
    """Channel k of texel (x, y, z) as a float, or the border colour outside the image."""
    if x < 0 or x >= w or y < 0 or y >= h or z < 0 or z >= d:
        return np.float32(tf[F_BORDER + k])
    return np.float32(np.float32(_channel(_texel(texels, off, w, h, x, y, z), k)) * INV_255)


@kernel()
def _soa_sample(ti, tf, texels, level, linear, s, t, r, k):
    """Channel k of one level on the float path."""
    dims = ti[T_DIMS]
    lv = T_LEVELS + 4 * level
    w = ti[lv]
    h = ti[lv + 1]
    d = ti[lv + 2]
    off = ti[lv + 3]
    if not linear and ti[T_COURSE]:
        x = _course_nearest(s, w, ti[T_WRAP_S])
        y = _course_nearest(t, h, ti[T_WRAP_T]) if dims > 1 else 0
        z = _course_nearest(r, d, ti[T_WRAP_R]) if dims > 2 else 0
        return _soa_texel(ti, tf, texels, off, w, h, d, x, y, z, k)
    if not linear:
        x = _soa_nearest_coord(s, w, ti[T_WRAP_S])
        y = _soa_nearest_coord(t, h, ti[T_WRAP_T]) if dims > 1 else 0
        z = _soa_nearest_coord(r, d, ti[T_WRAP_R]) if dims > 2 else 0
        return _soa_texel(ti, tf, texels, off, w, h, d, x, y, z, k)
    x0, x1, ws = _soa_linear_coord(s, w, ti[T_WRAP_S])
    y0, y1, wt = _soa_linear_coord(t, h, ti[T_WRAP_T]) if dims > 1 else (0, 0, np.float32(0.0))
    z0, z1, wr = _soa_linear_coord(r, d, ti[T_WRAP_R]) if dims > 2 else (0, 0, np.float32(0.0))
    v = _lerpf(ws, _soa_texel(ti, tf, texels, off, w, h, d, x0, y0, z0, k),
               _soa_texel(ti, tf, texels, off, w, h, d, x1, y0, z0, k))
    if dims > 1:
        v = _lerpf(wt, v, _lerpf(ws, _soa_texel(ti, tf, texels, off, w, h, d, x0, y1, z0, k),
                                 _soa_texel(ti, tf, texels, off, w, h, d, x1, y1, z0, k)))
    if dims > 2:
        v1 = _lerpf(ws, _soa_texel(ti, tf, texels, off, w, h, d, x0, y0, z1, k),
                    _soa_texel(ti, tf, texels, off, w, h, d, x1, y0, z1, k))
        v1 = _lerpf(wt, v1, _lerpf(ws, _soa_texel(ti, tf, texels, off, w, h, d, x0, y1, z1, k),
                                   _soa_texel(ti, tf, texels, off, w, h, d, x1, y1, z1, k)))
        v = _lerpf(wr, v, v1)
    return v


@kernel(inline="always")
def sample(ti, tf, texels, s, t, r, level0, level1, frac, minified):
    """The filtered texel (float32 r, g, b, a) at (s, t, r) (already divided by q) with the
    quad's levels and mipmap weight from level_of_detail."""
    linear = ti[T_MIN] if minified else ti[T_MAG]
    use_mip = minified or ti[T_MIN] == ti[T_MAG]
    if not use_mip:
        level1 = level0 = ti[T_FIRST]
    if ti[T_AOS]:
        f8 = np.int64(0)
        if use_mip and ti[T_MIP] == 2 and level1 != level0:
            f8 = np.int64(np.float32(frac * np.float32(256.0)))
        v = np.uint64(0)
        for i in range(2 if f8 > 0 else 1):   # one inlined sampler for both levels: half the compile time
            vi = _aos_sample(ti, texels, level1 if i else level0, linear, s, t, r)
            v = _lerp_lanes(f8, v, vi) if i else vi
        return _lane(v, 0), _lane(v, 1), _lane(v, 2), _lane(v, 3)
    out = np.zeros(4, np.float32)
    for k in range(4):
        v = _soa_sample(ti, tf, texels, level0, linear, s, t, r, k)
        if use_mip and ti[T_MIP] == 2 and level1 != level0 and frac > 0.0:
            v = _lerpf(frac, v, _soa_sample(ti, tf, texels, level1, linear, s, t, r, k))
        out[k] = v
    return out[0], out[1], out[2], out[3]


# -- environment --------------------------------------------------------------------------------

@kernel(inline="always")
def _clamp01(v):
    v = v if v > 0.0 else np.float32(0.0)
    return v if v < 1.0 else np.float32(1.0)


@kernel(inline="always")
def _argument(ti, tf, work, slot, n_units, src, op, k):
    """Combine argument channel k (0-2 colour, 3 alpha) with its operand. `work` rows: the
    units' texels, then the primary colour, then the previous unit's result."""
    kk = 3 if op >= 2 else k
    if src == S_TEXTURE:
        v = work[slot, kk]
    elif src == S_CONSTANT:
        v = np.float32(tf[F_ENV + kk])
    elif src == S_PRIMARY:
        v = work[n_units, kk]
    elif src == S_PREVIOUS:
        v = work[n_units + 1, kk]
    elif src >= S_TEXTURE0:
        v = work[src - S_TEXTURE0, kk]
    else:
        v = np.float32(1.0) if kk == 3 else np.float32(0.0)
    if op == 1 or op == 3:
        v = np.float32(np.float32(1.0) - v)
    return np.float32(v)


@kernel()
def _combine(ti, tf, work, slot, n_units, mode, src_at, op_at, k):
    a0 = _argument(ti, tf, work, slot, n_units, ti[src_at], ti[op_at], k)
    if mode == M_REPLACE:
        return a0
    a1 = _argument(ti, tf, work, slot, n_units, ti[src_at + 1], ti[op_at + 1], k)
    if mode == M_MODULATE:
        return np.float32(a0 * a1)
    if mode == M_ADD:
        return np.float32(a0 + a1)
    if mode == M_ADD_SIGNED:
        return np.float32(np.float32(a0 + a1) - np.float32(0.5))
    if mode == M_SUBTRACT:
        return np.float32(a0 - a1)
    if mode == M_INTERPOLATE:
        # a0 a2 + a1 (1 - a2), each product and the sum rounded apart: how llvmpipe computes
        # the fixed-function program's LRP (measured exact over 393216 values; fused forms differ)
        a2 = _argument(ti, tf, work, slot, n_units, ti[src_at + 2], ti[op_at + 2], k)
        return np.float32(np.float32(a1 * np.float32(np.float32(1.0) - a2)) + np.float32(a0 * a2))
    # DOT3: 4 ((a0 - 0.5) . (a1 - 0.5)) over the colour channels, as (2 a0 - 1) . (2 a1 - 1)
    dot = np.float32(0.0)
    for c in range(3):
        x0 = fma32_fast(_argument(ti, tf, work, slot, n_units, ti[src_at], ti[op_at], c),
                        np.float32(2.0), np.float32(-1.0))
        x1 = fma32_fast(_argument(ti, tf, work, slot, n_units, ti[src_at + 1], ti[op_at + 1], c),
                        np.float32(2.0), np.float32(-1.0))
        dot = fma32_fast(x0, x1, dot) if c else np.float32(x0 * x1)
    return dot


@kernel(inline="always")
def environment(ti_all, tf_all, work, n_units, r, g, b, a):
    """The fragment colour after every unit's environment, unit after unit (float32). `work`
    (n_units + 3, 4): the units' filtered texels in its first rows (from `sample`)."""
    prev = n_units + 1
    out = n_units + 2
    work[n_units, 0], work[n_units, 1], work[n_units, 2], work[n_units, 3] = r, g, b, a
    work[prev, 0], work[prev, 1], work[prev, 2], work[prev, 3] = r, g, b, a
    for slot in range(n_units):
        fast_rgb = ti_all[slot, T_FAST_RGB]
        fast_a = ti_all[slot, T_FAST_A]
        if fast_rgb and fast_a:
            for k in range(4):
                code = fast_a if k == 3 else fast_rgb
                if code == FAST_TEXTURE:
                    work[prev, k] = work[slot, k]
                elif code == FAST_MODULATE:
                    work[prev, k] = np.float32(work[slot, k] * work[prev, k])
            continue
        ti = ti_all[slot]
        tf = tf_all[slot]
        mode_rgb = ti[T_MODE_RGB]
        rs = np.float32(tf[F_RGB_SCALE])
        for k in range(3):
            v = _clamp01(_combine(ti, tf, work, slot, n_units, mode_rgb, T_SRC_RGB, T_OP_RGB, k))
            work[out, k] = _clamp01(np.float32(v * rs)) if rs != 1.0 else v
        # DOT3_RGBA puts the dot product into alpha too, scaled by the alpha scale (measured)
        if mode_rgb == M_DOT3_RGBA:
            v = _clamp01(_combine(ti, tf, work, slot, n_units, mode_rgb, T_SRC_RGB, T_OP_RGB, np.int64(0)))
        else:
            v = _clamp01(_combine(ti, tf, work, slot, n_units, ti[T_MODE_A], T_SRC_A, T_OP_A, np.int64(3)))
        sa = np.float32(tf[F_ALPHA_SCALE])
        work[out, 3] = _clamp01(np.float32(v * sa)) if sa != 1.0 else v
        for k in range(4):
            work[prev, k] = work[out, k]
    return work[prev, 0], work[prev, 1], work[prev, 2], work[prev, 3]


@kernel()
def texture_constant(ti_all, tf_all, texels, work, n_units, coords, r, g, b, a):
    """The colour after texturing a fragment whose coordinates do not vary over its primitive
    (points, the raster position): coords (n_units, 3) holds each unit's s/q, t/q, r/q; the
    derivatives are zero, so the level of detail is that of rho = 0."""
    for slot in range(n_units):
        ti = ti_all[slot]
        tf = tf_all[slot]
        level0 = level1 = ti[T_FIRST]
        frac = np.float32(0.0)
        minified = False
        if ti[T_NEEDS_LOD]:
            zero = np.float32(0.0)
            level0, level1, frac, minified = level_of_detail(ti, tf, zero, zero, zero, zero, zero, zero)
        work[slot, 0], work[slot, 1], work[slot, 2], work[slot, 3] = sample(
            ti, tf, texels, coords[slot, 0], coords[slot, 1], coords[slot, 2], level0, level1, frac, minified)
    return environment(ti_all, tf_all, work, n_units, r, g, b, a)


def texture_fragment(tex, texcoords, color):
    """The colour (r, g, b, a) of a fragment with texture coordinates `texcoords` (one (s, t, r,
    q) per texturing unit, constant over its primitive: a bitmap's or pixel rectangle's
    fragments take the raster position's) and colour `color` after texturing, for the packed
    state `tex` of texture_state."""
    if not tex.n_units:
        return tuple(np.float32(c) for c in color)
    coords = np.zeros((tex.n_units, 3), np.float32)
    for slot, (s, t, r, q) in enumerate(np.asarray(texcoords, np.float32).reshape(-1, 4)[:tex.n_units]):
        rq = np.float32(np.float32(1.0) / q)
        coords[slot] = (np.float32(s * rq), np.float32(t * rq), np.float32(r * rq))
    work = np.empty((tex.n_units + 3, 4), np.float32)
    return texture_constant(tex.ints, tex.floats, tex.texels, work, tex.n_units, coords,
                            *(np.float32(c) for c in color))
