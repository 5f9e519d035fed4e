"""Colour, depth and stencil storage, clears and read-back.

Colour is RGBA8, depth 24-bit unsigned normalised in a uint32 per pixel (as Mesa's Z24 formats
hold it), stencil 8 bits. Row 0 is the bottom row, as glReadPixels returns it.
"""
import numpy as np

from .fragment import DEPTH_MAX, pack_rgba


class Framebuffer:
    def __init__(self, width: int, height: int):
        self.width, self.height = width, height
        self.color = np.zeros((height, width, 4), dtype=np.uint8)
        # The same memory as one little-endian uint32 per pixel, R in the low byte: what the
        # per-fragment stage writes.
        self.color32 = self.color.view(np.uint32).reshape(height, width)
        self.depth = np.full((height, width), int(DEPTH_MAX), dtype=np.uint32)
        self.stencil = np.zeros((height, width), dtype=np.uint8)

    def clear_color(self, rgba):
        self.color32.fill(pack_rgba(*rgba))      # converted as a fragment's colour is

    def clear_depth(self, value: float):
        self.depth[:, :] = depth24(value)

    def clear_stencil(self, value: int, writemask: int):
        """Only the bits of the stencil write mask change (GL: the mask applies to clears too)."""
        keep = np.uint8(~writemask & 0xFF)
        self.stencil[:, :] = (self.stencil & keep) | np.uint8(value & writemask & 0xFF)

    def read(self, x: int, y: int, w: int, h: int, what: str) -> np.ndarray:
        """The region's colour (h, w, 4) uint8 or depth (h, w) uint32; pixels outside read as 0."""
        source = self.color if what == "color" else self.depth
        out = np.zeros((h, w) + source.shape[2:], dtype=source.dtype)
        x0, y0 = max(x, 0), max(y, 0)
        x1, y1 = min(x + w, self.width), min(y + h, self.height)
        if x0 < x1 and y0 < y1:
            out[y0 - y:y1 - y, x0 - x:x1 - x] = source[y0:y1, x0:x1]
        return out


def depth24(value: float) -> int:
    value = min(max(float(value), 0.0), 1.0) if value == value else 0.0
    return int(np.rint(value * DEPTH_MAX))
