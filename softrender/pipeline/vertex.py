"""Vertex stage: object coordinates -> clip coordinates, and the viewport transform.

float32 throughout, as Mesa: the modelview-projection product is formed in float32 and every
position is multiplied by it in float32 (ffvertex_prog.c, draw's viewport/emit).
"""
import numpy as np


def to_clip(positions: np.ndarray, modelview: np.ndarray, projection: np.ndarray) -> np.ndarray:
    """(N, 4) float32 object positions -> (N, 4) float32 clip coordinates."""
    mvp = projection @ modelview
    return positions @ mvp.T


def to_window(clip: np.ndarray, viewport, depth_range) -> np.ndarray:
    """Clip coordinates -> (N, 4) float32 rows (x, y, z, 1/w) in window coordinates.

    As in Mesa: divide by w as a multiply by 1/w, then scale and offset, all in float32.
    """
    vx, vy, vw, vh = viewport
    near, far = depth_range
    scale = np.array([vw / 2.0, vh / 2.0, (far - near) / 2.0, 0.0], dtype=np.float32)
    offset = np.array([vx + vw / 2.0, vy + vh / 2.0, (far + near) / 2.0, 0.0], dtype=np.float32)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        inv_w = np.float32(1.0) / clip[:, 3]
        win = clip * inv_w[:, None]
        win *= scale
        win += offset
    win[:, 3] = inv_w
    return win
