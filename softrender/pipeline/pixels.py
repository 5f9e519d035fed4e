"""Fragments of pixel rectangles (glBitmap, glDrawPixels, glCopyPixels) through the fragment stage.

Mesa's state tracker draws each of them as one screen-aligned quad whose fragment shader looks
the image up with NEAREST filtering (st_cb_bitmap.c, st_cb_drawpixels.c); the quad's pixels and
the image texel each of them reads are worked out in softrender/pixel_path.py. This kernel sends
the resulting grid of fragments through fragment.write_fragment, as points and lines send theirs.
"""
import numpy as np

from .fragment import write_fragment
from .jit import kernel


@kernel()
def rectangle_fragments(color_fb, depth_fb, fops, cols, src_cols, rows, src_rows, rgba, z, mask):
    """The fragment at window pixel (cols[i], rows[j]) takes image texel (src_rows[j, i],
    src_cols[j, i]): colour rgba (h, w, 4) float32, window depth z (h, w) float32; only where mask
    (h, w) uint8 is set (a bitmap's 1 bits). Fog reads a fog coordinate of 0, as on llvmpipe,
    whose pixel quads carry none."""
    for j in range(rows.shape[0]):
        y = rows[j]
        for i in range(cols.shape[0]):
            sj = src_rows[j, i]
            si = src_cols[j, i]
            if mask[sj, si]:
                write_fragment(color_fb, depth_fb, fops, cols[i], y, z[sj, si], rgba[sj, si, 0],
                               rgba[sj, si, 1], rgba[sj, si, 2], rgba[sj, si, 3], np.float32(0.0))
