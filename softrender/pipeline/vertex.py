"""Vertex stage: object coordinates -> clip coordinates, and the viewport transform.

float32 throughout, as Mesa: the modelview-projection product is formed in float32 and every
position is multiplied by it in float32 (ffvertex_prog.c, draw's viewport/emit).
"""
import numpy as np

from ..state.transform import multiply


def to_clip(positions: np.ndarray, modelview: np.ndarray, projection: np.ndarray) -> np.ndarray:
    """(N, 4) float32 object positions -> (N, 4) float32 clip coordinates."""
    mvp = multiply(projection, modelview)
    return positions @ mvp.T


def to_window(clip: np.ndarray, viewport, depth_range, height: int, clipped_from=None) -> np.ndarray:
    """Clip coordinates -> (N, 4) float64 rows (x, y, z, 1/w) in GL window coordinates.

    As Mesa computes it: 1/w, then x/w etc. as products, then one fused multiply-add with the
    viewport scale and offset, in float32. Mesa works with y pointing down on a window-system
    surface (y_down = height - y), so y is computed in that space and turned round exactly; the
    rasterizers turn it back where they need Mesa's rounding. Vertices made by clipping (rows from
    `clipped_from` on) go through Mesa's clipper's C arithmetic instead, which rounds the product
    and the sum separately.
    """
    vx, vy, vw, vh = viewport
    near, far = depth_range
    scale = np.array([vw * 0.5, -vh * 0.5, (far - near) * 0.5], dtype=np.float32)
    offset = np.array([vx + vw * 0.5, height - (vy + vh * 0.5), (far + near) * 0.5], dtype=np.float32)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        inv_w = np.float32(1.0) / clip[:, 3]
        ndc = clip[:, :3] * inv_w[:, None]
        # float32 a * b + c with a single rounding: the float64 product of two float32 is exact.
        down = (ndc.astype(np.float64) * scale.astype(np.float64) + offset).astype(np.float32)
        if clipped_from is not None and clipped_from < len(clip):
            down[clipped_from:] = ndc[clipped_from:] * scale + offset
    win = np.empty((clip.shape[0], 4), dtype=np.float64)
    win[:, 0] = down[:, 0]
    win[:, 1] = height - down[:, 1].astype(np.float64)
    win[:, 2] = down[:, 2]
    win[:, 3] = inv_w
    return win
