"""Colour, depth, stencil and accumulation storage, clears, glAccum and read-back.

Colour is RGBA8, depth 24-bit unsigned normalised in a uint32 per pixel (as Mesa's Z24 formats
hold it), stencil 8 bits, the accumulation buffer four signed 16-bit channels (Mesa's
MESA_FORMAT_RGBA_SNORM16, the only accumulation format it has). Row 0 is the bottom row, as
glReadPixels returns it.

A context may lack alpha, depth, stencil or accumulation (`Framebuffer(..., depth_bits=0)`, as an
OSMesa context can be made). The depth and stencil arrays exist anyway, so the per-fragment
kernels need no branch on them; `has_depth` and `has_stencil` say whether the buffers are real
(without one, OpenGL's depth or stencil test passes and writes nothing). Without alpha
(`has_alpha` false) destination alpha is 1: the colour buffer starts with alpha 255 and clears and
glAccum keep it so; the per-fragment stage must too (write 255, or mask alpha off). Read-back
gives 255 whatever the byte holds.
"""
import numpy as np

from .fragment import DEPTH_MAX, pack_rgba

F32 = np.float32
# The bits Mesa gives an OSMesa context for each request (measured, OSMesaCreateContextExt on
# Mesa 22.3): alpha from the format, depth 24, stencil 8, accumulation 16 bits per channel.
ALPHA_BITS, DEPTH_BITS, STENCIL_BITS, ACCUM_BITS = (0, 8), (0, 24), (0, 8), (0, 16)


class Framebuffer:
    def __init__(self, width: int, height: int, alpha_bits: int = 8, depth_bits: int = 24,
                 stencil_bits: int = 8, accum_bits: int = 0):
        for name, bits, allowed in (("alpha_bits", alpha_bits, ALPHA_BITS),
                                    ("depth_bits", depth_bits, DEPTH_BITS),
                                    ("stencil_bits", stencil_bits, STENCIL_BITS),
                                    ("accum_bits", accum_bits, ACCUM_BITS)):
            if not isinstance(bits, int) or isinstance(bits, bool) or bits not in allowed:
                raise ValueError(f"{name} must be one of {allowed}, not {bits!r}")
        self.width, self.height = width, height
        self.alpha_bits, self.depth_bits = alpha_bits, depth_bits
        self.stencil_bits, self.accum_bits = stencil_bits, accum_bits
        self.has_alpha, self.has_depth = alpha_bits > 0, depth_bits > 0
        self.has_stencil = stencil_bits > 0
        self.color = np.zeros((height, width, 4), dtype=np.uint8)
        if not self.has_alpha:
            self.color[..., 3] = 255
        # The same memory as one little-endian uint32 per pixel, R in the low byte: what the
        # per-fragment stage writes.
        self.color32 = self.color.view(np.uint32).reshape(height, width)
        self.depth = np.full((height, width), int(DEPTH_MAX), dtype=np.uint32)
        self.stencil = np.zeros((height, width), dtype=np.uint8)
        self.accum = np.zeros((height, width, 4), dtype=np.int16) if accum_bits else None

    def whole(self):
        """The region (x0, y0, x1, y1) of the whole framebuffer."""
        return 0, 0, self.width, self.height

    def clip(self, x: int, y: int, w: int, h: int):
        """The rectangle x, y, w, h as a region inside the framebuffer (possibly empty)."""
        return (min(max(x, 0), self.width), min(max(y, 0), self.height),
                min(max(x + w, 0), self.width), min(max(y + h, 0), self.height))

    # -- clears: each within a region (the scissor box) and through the write masks --------------
    def clear_color(self, rgba, region=None, writemask=(1, 1, 1, 1)):
        value = pack_rgba(*rgba)        # converted as a fragment's colour is
        channels = [k for k in range(4) if writemask[k] and (k < 3 or self.has_alpha)]
        x0, y0, x1, y1 = region or self.whole()
        if len(channels) == 4 or (len(channels) == 3 and not self.has_alpha):
            if not self.has_alpha:
                value |= 0xFF000000
            self.color32[y0:y1, x0:x1].fill(value)
            return
        for k in channels:
            self.color[y0:y1, x0:x1, k] = (value >> (8 * k)) & 0xFF

    def clear_depth(self, value: float, region=None):
        if self.has_depth:
            x0, y0, x1, y1 = region or self.whole()
            self.depth[y0:y1, x0:x1].fill(depth24(value))

    def clear_stencil(self, value: int, writemask: int, region=None):
        """Only the bits of the stencil write mask change (GL: the mask applies to clears too)."""
        if not self.has_stencil:
            return
        x0, y0, x1, y1 = region or self.whole()
        keep = np.uint8(~writemask & 0xFF)
        area = self.stencil[y0:y1, x0:x1]
        area[...] = (area & keep) | np.uint8(value & writemask & 0xFF)

    def clear_accum(self, rgba, region=None):
        """Mesa's FLOAT_TO_SHORT of the clear value: ((int)(v * 65535) - 1) / 2, towards zero."""
        if self.accum is None:
            return
        x0, y0, x1, y1 = region or self.whole()
        scaled = np.trunc(np.asarray(rgba, dtype=F32) * F32(65535.0)).astype(np.int64) - 1
        self.accum[y0:y1, x0:x1] = np.trunc(scaled / 2.0).astype(np.int16)

    # -- glAccum ---------------------------------------------------------------------------------
    def accumulate(self, op: str, value: float, region, writemask=(1, 1, 1, 1)):
        """glAccum over `region`, in Mesa's arithmetic (main/accum.c): the accumulation buffer
        holds value * 32767 in int16; products are float32, truncated to int and wrap to 16 bits
        as the C stores do; RETURN scales by value / 32767 and converts as a float colour."""
        x0, y0, x1, y1 = region
        if x0 >= x1 or y0 >= y1:
            return
        acc = self.accum[y0:y1, x0:x1]
        v = F32(value)
        with np.errstate(invalid="ignore", over="ignore"):
            if op == "add":
                acc[...] = _wrap16(acc.astype(np.int32) + _wrap16(_c_int(v * F32(32767.0))))
            elif op == "mult":
                acc[...] = _wrap16(_c_int(acc.astype(F32) * v))
            elif op in ("load", "accum"):
                rgba = self.color[y0:y1, x0:x1].astype(F32) * F32(1.0 / 255.0)
                if not self.has_alpha:
                    rgba[..., 3] = F32(1.0)
                term = _wrap16(_c_int(rgba * (v * F32(32767.0))))
                acc[...] = term if op == "load" else _wrap16(acc.astype(np.int32) + term)
            else:
                self._accum_return(acc, v, (x0, y0, x1, y1), writemask)

    def _accum_return(self, acc, value, region, writemask):
        x0, y0, x1, y1 = region
        rgba = acc.astype(F32) * (value / F32(32767.0))
        # float to unorm8 as Mesa packs a float row: clamp, then x * 255 rounded half to even
        clamped = np.where(rgba > F32(1.0), F32(1.0), np.where(rgba > F32(0.0), rgba, F32(0.0)))
        bytes_ = np.rint(clamped * F32(255.0)).astype(np.uint8)
        for k in range(4 if self.has_alpha else 3):
            if writemask[k]:
                self.color[y0:y1, x0:x1, k] = bytes_[..., k]

    # -- read-back -------------------------------------------------------------------------------
    def read(self, x: int, y: int, w: int, h: int, what: str) -> np.ndarray:
        """The region's colour (h, w, 4) uint8, depth (h, w) uint32 or stencil (h, w) uint8;
        pixels outside read as 0."""
        source = {"color": self.color, "depth": self.depth, "stencil": self.stencil}[what]
        out = np.zeros((h, w) + source.shape[2:], dtype=source.dtype)
        x0, y0, x1, y1 = self.clip(x, y, w, h)
        if x0 < x1 and y0 < y1:
            out[y0 - y:y1 - y, x0 - x:x1 - x] = source[y0:y1, x0:x1]
            if what == "color" and not self.has_alpha:    # whatever a fragment wrote there
                out[y0 - y:y1 - y, x0 - x:x1 - x, 3] = 255
        return out


def _c_int(v: np.ndarray) -> np.ndarray:
    """C's (int) of a float32 on x86 (cvttss2si): truncation; NaN and out of range give INT_MIN."""
    d = np.trunc(np.asarray(v, dtype=np.float64))
    fits = (d >= -2147483648.0) & (d <= 2147483647.0)
    return np.where(fits, d, -2147483648.0).astype(np.int64)


def _wrap16(v: np.ndarray) -> np.ndarray:
    """The low 16 bits as a signed short: C's store of an int into a GLshort."""
    return np.asarray(v, dtype=np.int64).astype(np.int16)


def depth24(value: float) -> int:
    value = min(max(float(value), 0.0), 1.0) if value == value else 0.0
    return int(np.rint(value * DEPTH_MAX))
