"""The per-fragment operations, in OpenGL's order, shared by every rasterizer.

A fragment (a pixel position, a window depth, a colour and a fog coordinate) goes through:
scissor (done by the rasterizers: it narrows the rectangle they may write, so it costs nothing
per fragment), polygon stipple (triangles), texturing and the colour sum (pipeline/texture.py,
only in kernels whose key has texturing units), fog, alpha test, stencil test, depth test, stencil
operations, blend or logic op, colour mask, write. Dithering does nothing on 8-bit colour
buffers (llvmpipe ignores it).

State reaches the kernels in two parts, as llvmpipe's fragment shader variants get it:
- `FragmentKey`, the variant key: which operations run, normalised so that equivalent states
  share one key (blend ONE/ZERO with ADD is "no blending", depth test ALWAYS without writes is
  "no depth test", ...). The triangle rasterizer compiles one kernel per key, in which a
  disabled operation is not there at all (raster.py); lines and points take the key as values.
- the values: `ivals` (int64) and `fvals` (float32) arrays with the functions, references,
  masks, factors and fog parameters, indexed by the I_* and F_* constants below.
Both are built once per state change (State.derived / touch).

Colour arithmetic is llvmpipe's for RGBA8 buffers: the fragment colour is converted to 8 bits
first, then blended in 8-bit normalised integers (a * b / 255 as (t + (t >> 8) + 128) >> 8 with
t = a * b, saturating sums), as its generated blend code computes it; measured exact over every
source, alpha and destination value. tools/probe_fragment.py measures every step against llvmpipe
(the conversion around every rounding tie, every blend factor pair and equation, the alpha
functions, the fog modes, the interpolated colour): all bit-identical.
"""
import math
from typing import NamedTuple

import numpy as np

from .. import constants as C
from ..state.gl_state import color_writemask
from ..state.texture import color_sum
from .jit import kernel
from .rounding import fma32_fast
from .texture import texture_state

DEPTH_MAX = 16777215.0  # 2^24 - 1: the depth buffer holds 24-bit unsigned normalised values


class FragmentKey(NamedTuple):
    depth_test: int    # 1: the depth test runs (its function is a value)
    depth_write: int   # 1: passing fragments write depth
    stencil: int       # 1: stencil test and operations
    alpha_test: int    # 1: the alpha test (function and reference are values)
    fog: int           # 0 off, 1 GL_LINEAR, 2 GL_EXP, 3 GL_EXP2
    blend: int         # 1: blending (factors and equations are values)
    logic_op: int      # 1: a logic op other than COPY (it replaces blending)
    color_write: int   # 0: no channel written, 1: some (the mask is a value), 2: all
    stipple: int       # 1: polygon stipple (triangles only)
    texture: int       # texturing units (0: no texturing; the units' state is in values)
    tex_lod: int       # 1: some unit needs the level of detail (derivatives over each quad)
    color_sum: int     # 1: the secondary colour is a varying of its own, added after texturing
    phong: int = 0     # 1: triangles lit per pixel (pipeline/phong.py; their colour sum is its own)
    planes64: int = 0  # 1: the primary colour's planes in float64 (the context's color_planes)

    @property
    def one_pass(self) -> bool:
        """Whether a fragment's colour must be known before its depth test or must read the
        colour under it: then each fragment is shaded as it comes (raster.py)."""
        return bool(self.alpha_test or self.blend or self.logic_op)


# ivals: integer values of the fragment state
(I_DEPTH_FUNC, I_ALPHA_FUNC, I_ALPHA_REF, I_STENCIL_FUNC, I_STENCIL_REF, I_STENCIL_VALUE_MASK,
 I_STENCIL_WRITE_MASK, I_STENCIL_FAIL, I_STENCIL_DEPTH_FAIL, I_STENCIL_DEPTH_PASS, I_BLEND_SRC_RGB,
 I_BLEND_DST_RGB, I_BLEND_SRC_ALPHA, I_BLEND_DST_ALPHA, I_BLEND_EQ_RGB, I_BLEND_EQ_ALPHA,
 I_BLEND_COLOR, I_LOGIC_OP, I_COLOR_MASK, I_DST_ALPHA_ONE, N_IVALS) = range(21)
# fvals: the fog parameters as Mesa's state tracker hands them to the shader, and the fog colour
F_FOG_SCALE, F_FOG_END, F_FOG_EXP, F_FOG_EXP2, F_FOG_R, F_FOG_G, F_FOG_B, N_FVALS = range(8)

# Blend factors and equations in the kernels' numbering
BLEND_FACTORS = {C.GL_ZERO: 0, C.GL_ONE: 1, C.GL_SRC_COLOR: 2, C.GL_ONE_MINUS_SRC_COLOR: 3,
                 C.GL_DST_COLOR: 4, C.GL_ONE_MINUS_DST_COLOR: 5, C.GL_SRC_ALPHA: 6,
                 C.GL_ONE_MINUS_SRC_ALPHA: 7, C.GL_DST_ALPHA: 8, C.GL_ONE_MINUS_DST_ALPHA: 9,
                 C.GL_CONSTANT_COLOR: 10, C.GL_ONE_MINUS_CONSTANT_COLOR: 11,
                 C.GL_CONSTANT_ALPHA: 12, C.GL_ONE_MINUS_CONSTANT_ALPHA: 13,
                 C.GL_SRC_ALPHA_SATURATE: 14}
BLEND_EQUATIONS = {C.GL_FUNC_ADD: 0, C.GL_FUNC_SUBTRACT: 1, C.GL_FUNC_REVERSE_SUBTRACT: 2,
                   C.GL_MIN: 3, C.GL_MAX: 4}
STENCIL_OPS = {C.GL_KEEP: 0, C.GL_ZERO: 1, C.GL_REPLACE: 2, C.GL_INCR: 3, C.GL_DECR: 4,
               C.GL_INVERT: 5, C.GL_INCR_WRAP: 6, C.GL_DECR_WRAP: 7}
FOG_MODES = {C.GL_LINEAR: 1, C.GL_EXP: 2, C.GL_EXP2: 3}
LOG2_E = 1.4426950408889634             # M_LOG2E
# lp_build_exp2's polynomial for 2^f on [0, 1)
EXP2_C0, EXP2_C1, EXP2_C2, EXP2_C3, EXP2_C4, EXP2_C5 = (np.float32(c) for c in (
    1.0, 0.693153073200168932794, 0.240153617044375388211, 0.0558263180532956664775,
    0.00898934009049466391101, 0.00187757667519147912699))
ONE_OVER_SQRT_LN2 = 1.201122408786449815


# -- the state, normalised -----------------------------------------------------------------------

def fragment_state(state, fb):
    """(key, ivals, fvals, texture) for the current state, rebuilt only after a state change
    (texture: the packed units of texture.texture_state)."""
    return state.derived("fragment", lambda s: _build(s, fb))


def _build(state, fb):
    on = state.enabled.__contains__
    frag, bufs = state.fragment, state.buffers
    ivals = np.zeros(N_IVALS, dtype=np.int64)
    fvals = np.zeros(N_FVALS, dtype=np.float32)
    depth_test = state.depth_test and fb.has_depth
    depth_func = state.depth_func - C.GL_NEVER
    ivals[I_DEPTH_FUNC] = depth_func
    depth_write = int(bool(depth_test and state.depth_mask))
    # GL_ALWAYS without writes changes nothing (GL_NEVER still discards)
    depth_test = int(bool(depth_test) and not (depth_func == 7 and not depth_write))

    stencil = int(on(C.GL_STENCIL_TEST) and fb.has_stencil)
    if stencil:
        ivals[I_STENCIL_FUNC] = frag.stencil_func[0] - C.GL_NEVER
        ivals[I_STENCIL_REF] = min(max(int(frag.stencil_ref[0]), 0), 255)
        ivals[I_STENCIL_VALUE_MASK] = int(frag.stencil_value_mask[0]) & 0xFF
        ivals[I_STENCIL_WRITE_MASK] = int(bufs.stencil_writemask[0]) & 0xFF
        ivals[I_STENCIL_FAIL] = STENCIL_OPS[frag.stencil_fail[0]]
        ivals[I_STENCIL_DEPTH_FAIL] = STENCIL_OPS[frag.stencil_depth_fail[0]]
        ivals[I_STENCIL_DEPTH_PASS] = STENCIL_OPS[frag.stencil_depth_pass[0]]
        if ivals[I_STENCIL_FUNC] == 7 and (ivals[I_STENCIL_WRITE_MASK] == 0 or (
                ivals[I_STENCIL_DEPTH_PASS] == 0 and (not depth_test or ivals[I_STENCIL_DEPTH_FAIL] == 0))):
            stencil = 0          # always passes and never changes the buffer

    alpha_test = int(on(C.GL_ALPHA_TEST) and frag.alpha_func[0] != C.GL_ALWAYS)
    if alpha_test:
        ivals[I_ALPHA_FUNC] = frag.alpha_func[0] - C.GL_NEVER
        ivals[I_ALPHA_REF] = unorm8(frag.alpha_ref[0])

    fog = FOG_MODES[state.fog.mode[0]] if on(C.GL_FOG) else 0
    if fog:
        _fog_values(state.fog, fvals)

    mask = tuple(bool(m) for m in color_writemask(state))     # none for glDrawBuffer(GL_NONE)
    if not fb.has_alpha:
        mask = mask[:3] + (False,)
    color_write = 2 if all(mask) else 1 if any(mask) else 0
    ivals[I_COLOR_MASK] = sum(0xFF << (8 * i) for i in range(4) if mask[i])
    ivals[I_DST_ALPHA_ONE] = int(not fb.has_alpha)

    logic_op = int(on(C.GL_COLOR_LOGIC_OP) and frag.logic_op[0] != C.GL_COPY)
    ivals[I_LOGIC_OP] = frag.logic_op[0] - C.GL_CLEAR
    blend = int(on(C.GL_BLEND) and not logic_op and _blend_values(state, ivals))
    if color_write == 0:      # nothing is written: the colour needs no computing
        blend = logic_op = fog = 0
    stipple = int(on(C.GL_POLYGON_STIPPLE) and not state.polygon.stipple.all())
    tex = texture_state(state)
    key = FragmentKey(depth_test, depth_write, stencil, alpha_test, fog, blend, logic_op,
                      color_write, stipple, tex.n_units, int(tex.needs_lod), int(color_sum(state)),
                      planes64=int(state.accuracy.color_planes == "float64"))
    return key, ivals, fvals, tex


def _blend_values(state, ivals) -> bool:
    """Store the blend factors, equations and constant colour; False when blending changes
    nothing (ONE, ZERO with ADD for both colour and alpha)."""
    frag = state.fragment
    eq_rgb = frag.blend_equation[0]
    eq_alpha = getattr(frag, "blend_equation_alpha", frag.blend_equation)[0]
    factors = (frag.blend_src_rgb[0], frag.blend_dst_rgb[0], frag.blend_src_alpha[0], frag.blend_dst_alpha[0])
    ivals[I_BLEND_SRC_RGB:I_BLEND_DST_ALPHA + 1] = [BLEND_FACTORS.get(f, 0) for f in factors]
    # glBlendEquation stores the KHR advanced modes too, which draw nothing special without
    # their shader support: taken as ADD
    ivals[I_BLEND_EQ_RGB] = BLEND_EQUATIONS.get(eq_rgb, 0)
    ivals[I_BLEND_EQ_ALPHA] = BLEND_EQUATIONS.get(eq_alpha, 0)
    r, g, b, a = (unorm8(c) for c in frag.blend_color)
    ivals[I_BLEND_COLOR] = r | (g << 8) | (b << 16) | (a << 24)
    copies = lambda eq, src, dst: eq in (C.GL_FUNC_ADD, C.GL_FUNC_SUBTRACT) and src == C.GL_ONE and dst == C.GL_ZERO
    return not (copies(eq_rgb, factors[0], factors[1]) and copies(eq_alpha, factors[2], factors[3]))


def _fog_values(fog, fvals):
    """Mesa's optimised fog parameters (STATE_FOG_PARAMS_OPTIMIZED), float32: linear fog is
    fogcoord * -1/(end - start) + end/(end - start), exp is 2^-(density/ln 2 * fogcoord), exp2
    is 2^-((density/sqrt(ln 2) * fogcoord)^2)."""
    f32 = np.float32
    start, end, density = f32(fog.start[0]), f32(fog.end[0]), fog.density[0]
    with np.errstate(all="ignore"):
        scale = f32(1.0) if end == start else f32(f32(-1.0) / f32(end - start))
        fvals[F_FOG_SCALE] = scale
        fvals[F_FOG_END] = f32(end * -scale)
        fvals[F_FOG_EXP] = f32(float(f32(density)) * LOG2_E)
        fvals[F_FOG_EXP2] = f32(float(f32(density)) * ONE_OVER_SQRT_LN2)
    fvals[F_FOG_R:F_FOG_B + 1] = [min(max(float(c), 0.0), 1.0) for c in fog.color[:3]]


def unorm8(value) -> int:
    """A float in [0, 1] to 8 bits as llvmpipe converts (round half to even; NaN -> 0)."""
    value = float(value)
    value = min(value, 1.0) if value > 0.0 else 0.0
    return int(np.rint(np.float32(np.float32(value) * np.float32(255.0))))


# -- the varyings' layout (pipeline/varyings.py) as the key fixes it -----------------------------

@kernel(inline="always")
def fog_column(key):
    """The fog coordinate's column of the varyings."""
    return 10 if key.phong else (7 if key.color_sum else 4)


@kernel(inline="always")
def texcoord_column(key):
    """The first texturing unit's (s, t, r, q) column of the varyings."""
    return fog_column(key) + (1 if key.fog else 0)


# -- conversions -------------------------------------------------------------------------------

@kernel(inline="always")
def depth_to_fixed(z):
    """Window z to the stored 24-bit value as llvmpipe converts: clamp to [0, 1] (NaN -> 0), scale
    in float32 (the product rounds to float32 first), round half to even. Selects, no branches,
    so loops over it vectorise."""
    z = np.float32(z)
    z = z if z > 0.0 else np.float32(0.0)
    z = z if z < 1.0 else np.float32(1.0)
    return np.uint32(np.rint(np.float32(z * np.float32(DEPTH_MAX))))


@kernel(inline="always")
def color_to_unorm8(c):
    """Colour float to 8 bits (as uint32) as llvmpipe converts: clamp to [0, 1] (NaN -> 0), scale
    by 255 in float32, round half to even; without branches."""
    c = np.float32(c)
    c = c if c > 0.0 else np.float32(0.0)
    c = c if c < 1.0 else np.float32(1.0)
    return np.uint32(np.rint(np.float32(c * np.float32(255.0))))


@kernel(inline="always")
def pack_rgba(r, g, b, a):
    """RGBA8 in one little-endian uint32, R in the low byte (the colour buffer's uint32 view)."""
    return (color_to_unorm8(r) | (color_to_unorm8(g) << 8) | (color_to_unorm8(b) << 16)
            | (color_to_unorm8(a) << 24))


# -- tests -----------------------------------------------------------------------------------

@kernel(inline="always")
def compare(func, incoming, stored):
    """A GL comparison function (minus GL_NEVER: 0 NEVER .. 7 ALWAYS). Its low three bits say
    which outcomes pass: 1 less, 2 equal, 4 greater."""
    return (((func & 1) != 0) & (incoming < stored)) | (((func & 2) != 0) & (incoming == stored)) | (
        ((func & 4) != 0) & (incoming > stored))


@kernel(inline="always")
def stencil_op(op, value, ref):
    """The new stencil value (8 bits) after operation `op` (STENCIL_OPS numbering)."""
    if op == 0:
        return value
    if op == 1:
        return 0
    if op == 2:
        return ref
    if op == 3:
        return value + 1 if value < 255 else 255
    if op == 4:
        return value - 1 if value > 0 else 0
    if op == 5:
        return ~value & 0xFF
    if op == 6:
        return (value + 1) & 0xFF
    return (value - 1) & 0xFF


@kernel(inline="always")
def stencil_update(stencil, x, y, op, ivals):
    if op != 0:
        old = np.int64(stencil[y, x])
        new = stencil_op(op, old, ivals[I_STENCIL_REF])
        wmask = ivals[I_STENCIL_WRITE_MASK]
        stencil[y, x] = np.uint8((old & ~wmask) | (new & wmask))


@kernel(inline="always")
def depth_stencil(key, depth, stencil, ivals, x, y, z24):
    """The stencil test, the depth test and the stencil operations for a fragment at (x, y) with
    24-bit depth z24; writes depth and stencil as GL says; False when the fragment is discarded."""
    if key.stencil:
        vmask = ivals[I_STENCIL_VALUE_MASK]
        if not compare(ivals[I_STENCIL_FUNC], ivals[I_STENCIL_REF] & vmask, np.int64(stencil[y, x]) & vmask):
            stencil_update(stencil, x, y, ivals[I_STENCIL_FAIL], ivals)
            return False
    if key.depth_test:
        if not compare(ivals[I_DEPTH_FUNC], z24, depth[y, x]):
            if key.stencil:
                stencil_update(stencil, x, y, ivals[I_STENCIL_DEPTH_FAIL], ivals)
            return False
        if key.depth_write:
            depth[y, x] = z24
    if key.stencil:
        stencil_update(stencil, x, y, ivals[I_STENCIL_DEPTH_PASS], ivals)
    return True


# -- colour --------------------------------------------------------------------------------------

@kernel()
def exp2_llvmpipe(x):
    """2^x as llvmpipe's lp_build_exp2 computes it: x clamped to [-126.99999, 129], 2^floor(x)
    (exact: built from exponent bits) times a degree-5 polynomial in the fraction, evaluated as
    even and odd halves in x^2 with fused multiply-adds."""
    x = np.float32(min(max(x, np.float32(-126.99999)), np.float32(129.0)))
    ipart = np.floor(x)
    fpart = np.float32(x - ipart)
    x2 = np.float32(fpart * fpart)
    even = fma32_fast(x2, fma32_fast(x2, EXP2_C4, EXP2_C2), EXP2_C0)
    odd = fma32_fast(x2, fma32_fast(x2, EXP2_C5, EXP2_C3), EXP2_C1)
    return np.float32(math.ldexp(fma32_fast(odd, fpart, even), np.int64(ipart)))


@kernel()
def fogged(key, fvals, fogc, r, g, b):
    """The colour after fog: f from the fog coordinate (Mesa's optimised parameters), clamped to
    [0, 1], then colour * f + fog colour * (1 - f), float32 as llvmpipe's shader computes it."""
    c = np.float32(fogc)
    if key.fog == 1:
        f = fma32_fast(c, fvals[F_FOG_SCALE], fvals[F_FOG_END])
    elif key.fog == 2:
        f = exp2_llvmpipe(-np.float32(fvals[F_FOG_EXP] * c))
    else:
        t = np.float32(fvals[F_FOG_EXP2] * c)
        f = exp2_llvmpipe(-np.float32(t * t))
    f = np.float32(min(max(f, np.float32(0.0)), np.float32(1.0)))
    g1 = np.float32(np.float32(1.0) - f)
    return (fma32_fast(np.float32(r), f, np.float32(fvals[F_FOG_R] * g1)),
            fma32_fast(np.float32(g), f, np.float32(fvals[F_FOG_G] * g1)),
            fma32_fast(np.float32(b), f, np.float32(fvals[F_FOG_B] * g1)))


@kernel(inline="always")
def mul8(a, b):
    """a * b / 255 for 8-bit values as llvmpipe's lp_build_mul_norm computes it."""
    t = a * b
    t = t + (t >> 8)
    return (t + 128) >> 8


@kernel(inline="always")
def _factor(f, channel, src, dst, const, src_alpha, dst_alpha, is_alpha):
    """Blend factor f (BLEND_FACTORS numbering) for one channel, as an 8-bit value."""
    if f == 0:
        return 0
    if f == 1:
        return 255
    if f == 2:
        return src
    if f == 3:
        return 255 - src
    if f == 4:
        return dst
    if f == 5:
        return 255 - dst
    if f == 6:
        return src_alpha
    if f == 7:
        return 255 - src_alpha
    if f == 8:
        return dst_alpha
    if f == 9:
        return 255 - dst_alpha
    if f == 10:
        return (const >> (8 * channel)) & 0xFF
    if f == 11:
        return 255 - ((const >> (8 * channel)) & 0xFF)
    if f == 12:
        return (const >> 24) & 0xFF
    if f == 13:
        return 255 - ((const >> 24) & 0xFF)
    # SRC_ALPHA_SATURATE: min(As, 1 - Ad) for colour, 1 for alpha
    return 255 if is_alpha else min(src_alpha, 255 - dst_alpha)


@kernel(inline="always")
def _blend_channel(eq, s, d, sf, df):
    if eq == 3:
        return min(s, d)
    if eq == 4:
        return max(s, d)
    a = mul8(s, sf)
    b = mul8(d, df)
    if eq == 0:
        return min(a + b, 255)
    if eq == 1:
        return max(a - b, 0)
    return max(b - a, 0)


@kernel(inline="always")
def blended(ivals, src, dst):
    """The packed RGBA8 result of blending packed colour src over dst."""
    const = ivals[I_BLEND_COLOR]
    src_alpha = np.int64((src >> 24) & 0xFF)
    dst_alpha = np.int64((dst >> 24) & 0xFF)
    if ivals[I_DST_ALPHA_ONE]:
        dst_alpha = np.int64(255)
    out = np.uint32(0)
    for channel in range(4):
        s = np.int64((src >> (8 * channel)) & 0xFF)
        d = dst_alpha if channel == 3 else np.int64((dst >> (8 * channel)) & 0xFF)
        is_alpha = channel == 3
        sf = _factor(ivals[I_BLEND_SRC_ALPHA if is_alpha else I_BLEND_SRC_RGB], channel, s, d, const,
                     src_alpha, dst_alpha, is_alpha)
        df = _factor(ivals[I_BLEND_DST_ALPHA if is_alpha else I_BLEND_DST_RGB], channel, s, d, const,
                     src_alpha, dst_alpha, is_alpha)
        v = _blend_channel(ivals[I_BLEND_EQ_ALPHA if is_alpha else I_BLEND_EQ_RGB], s, d, sf, df)
        out |= np.uint32(v) << (8 * channel)
    return out


@kernel()
def logic_op(op, s, d):
    """glLogicOp on packed colours (op minus GL_CLEAR: 0 CLEAR .. 15 SET)."""
    if op == 0:
        r = 0
    elif op == 1:
        r = s & d
    elif op == 2:
        r = s & ~d
    elif op == 3:
        r = s
    elif op == 4:
        r = ~s & d
    elif op == 5:
        r = d
    elif op == 6:
        r = s ^ d
    elif op == 7:
        r = s | d
    elif op == 8:
        r = ~(s | d)
    elif op == 9:
        r = ~(s ^ d)
    elif op == 10:
        r = ~d
    elif op == 11:
        r = s | ~d
    elif op == 12:
        r = ~s
    elif op == 13:
        r = ~s | d
    elif op == 14:
        r = ~(s & d)
    else:
        r = 0xFFFFFFFF
    return np.uint32(r & 0xFFFFFFFF)


@kernel(inline="always")
def write_color(key, color, ivals, x, y, packed):
    """Blend or logic op, colour mask and write of packed colour `packed` at (x, y)."""
    if key.color_write == 0:
        return
    if key.blend or key.logic_op or key.color_write == 1:
        dst = color[y, x]
        if key.logic_op:
            packed = logic_op(ivals[I_LOGIC_OP], np.int64(packed), np.int64(dst))
        elif key.blend:
            packed = blended(ivals, packed, dst)
        if key.color_write == 1:
            m = np.uint32(ivals[I_COLOR_MASK])
            packed = (packed & m) | (dst & ~m)
    color[y, x] = packed


@kernel(inline="always")
def shade(key, fvals, r, g, b, a, fogc):
    """The fragment's colour, packed, from its interpolated colour and fog coordinate."""
    if key.fog:
        r, g, b = fogged(key, fvals, fogc, r, g, b)
    return pack_rgba(r, g, b, a)


@kernel(inline="always")
def write_fragment(color, depth, fops, x, y, z, r, g, b, a, fogc=0.0):
    """One fragment at pixel (x, y) with window depth z, colour (r, g, b, a) and fog coordinate
    fogc through every operation after rasterization (lines and points call this per pixel).
    fops: (key, stencil buffer, ivals, fvals, texture ints, floats, texels), from `line_point_ops`."""
    key, stencil, ivals, fvals = fops[0], fops[1], fops[2], fops[3]
    packed = shade(key, fvals, r, g, b, a, fogc)
    if key.alpha_test and not compare(ivals[I_ALPHA_FUNC], np.int64(packed >> 24), ivals[I_ALPHA_REF]):
        return
    if key.depth_test or key.stencil:
        if not depth_stencil(key, depth, stencil, ivals, x, y, depth_to_fixed(z)):
            return
    write_color(key, color, ivals, x, y, packed)


def phong_fragment(fragment):
    """The fragment state of triangles lit per pixel: the Phong key (their colour sum comes from
    the lighting, not from a varying), the same values."""
    key, ivals, fvals, tex = fragment
    return key._replace(phong=1, color_sum=0), ivals, fvals, tex


def line_point_ops(fragment, fb):
    """What the line and point rasterizers pass to write_fragment. They take the key as values,
    not as compiled constants: one kernel each for every state (lines and points are a small
    share of the fragments, and a family of variants per rasterizer would triple compile time)."""
    key, ivals, fvals, tex = fragment
    return (key, fb.stencil, ivals, fvals) + tex.arrays
