"""Homogeneous clipping against the six frustum planes, with attribute interpolation.

A vertex is inside plane p when its distance d_p >= 0: w+x, w-x, w+y, w-y, w+z, w-z. Primitives
wholly inside pass untouched; wholly outside one plane are dropped; the rest are clipped here in
clip space (before the divide by w, so a triangle crossing the eye plane is cut, not lost), and every
varying is interpolated linearly in clip space, which is what perspective-correct shading needs.
New points are always interpolated from the inside vertex towards the outside one, so the two
triangles sharing an edge produce identical vertices on it (draw_pipe_clip.c does the same).
"""
import numpy as np
from numba import njit

N_PLANES = 6
MAX_POLY = 3 + N_PLANES   # each plane adds at most one vertex to a convex polygon


def outcodes(clip: np.ndarray) -> np.ndarray:
    """One bit per frustum plane the vertex lies outside of (NaN coordinates count as outside)."""
    x, y, z, w = clip[:, 0], clip[:, 1], clip[:, 2], clip[:, 3]
    codes = np.zeros(clip.shape[0], dtype=np.int32)
    for bit, d in enumerate((w + x, w - x, w + y, w - y, w + z, w - z)):
        codes |= np.where(d >= 0, 0, 1 << bit).astype(np.int32)
    return codes


@njit(cache=True, inline="always")
def _distance(pos, plane):
    w = pos[3]
    if plane == 0:
        return w + pos[0]
    if plane == 1:
        return w - pos[0]
    if plane == 2:
        return w + pos[1]
    if plane == 3:
        return w - pos[1]
    if plane == 4:
        return w + pos[2]
    return w - pos[2]


@njit(cache=True)
def clip_triangles(clip, vary, tris, codes, base):
    """Clip the triangles `tris` (each has some vertex outside some plane).

    Returns new vertices (positions, varyings) to append after the batch's own `base` vertices,
    and the triangles (fanned from each clipped polygon's first vertex) that index into the union.
    """
    k = vary.shape[1]
    n = tris.shape[0]
    out_pos = np.empty((n * MAX_POLY, 4), dtype=np.float32)
    out_vary = np.empty((n * MAX_POLY, k), dtype=np.float32)
    out_tris = np.empty((n * (MAX_POLY - 2), 3), dtype=np.int32)
    pos = np.empty((2, MAX_POLY + 1, 4), dtype=np.float32)
    att = np.empty((2, MAX_POLY + 1, k), dtype=np.float32)
    nv = 0
    nt = 0
    for t in range(n):
        a, b, c = tris[t, 0], tris[t, 1], tris[t, 2]
        if codes[a] & codes[b] & codes[c]:
            continue
        for j in range(3):
            v = tris[t, j]
            pos[0, j, :] = clip[v, :]
            att[0, j, :] = vary[v, :]
        count = 3
        src = 0
        for plane in range(N_PLANES):
            if not ((codes[a] | codes[b] | codes[c]) & (1 << plane)):
                continue
            dst = 1 - src
            out = 0
            for j in range(count):
                jn = (j + 1) % count
                d0 = _distance(pos[src, j], plane)
                d1 = _distance(pos[src, jn], plane)
                if d0 >= 0:
                    pos[dst, out, :] = pos[src, j, :]
                    att[dst, out, :] = att[src, j, :]
                    out += 1
                if (d0 >= 0) != (d1 >= 0):
                    if d0 >= 0:   # interpolate from the inside vertex j towards jn
                        s = d0 / (d0 - d1)
                        pos[dst, out, :] = pos[src, j, :] + s * (pos[src, jn, :] - pos[src, j, :])
                        att[dst, out, :] = att[src, j, :] + s * (att[src, jn, :] - att[src, j, :])
                    else:         # from the inside vertex jn towards j
                        s = d1 / (d1 - d0)
                        pos[dst, out, :] = pos[src, jn, :] + s * (pos[src, j, :] - pos[src, jn, :])
                        att[dst, out, :] = att[src, jn, :] + s * (att[src, j, :] - att[src, jn, :])
                    out += 1
            count = out
            src = dst
            if count < 3:
                break
        if count < 3:
            continue
        first = nv
        for j in range(count):
            out_pos[nv, :] = pos[src, j, :]
            out_vary[nv, :] = att[src, j, :]
            nv += 1
        for j in range(1, count - 1):
            out_tris[nt, 0] = base + first
            out_tris[nt, 1] = base + first + j
            out_tris[nt, 2] = base + first + j + 1
            nt += 1
    return out_pos[:nv], out_vary[:nv], out_tris[:nt]


@njit(cache=True)
def clip_lines(clip, vary, segs, codes, base):
    """Clip line segments against the frustum (parametric, from both ends). Same contract as above."""
    k = vary.shape[1]
    n = segs.shape[0]
    out_pos = np.empty((2 * n, 4), dtype=np.float32)
    out_vary = np.empty((2 * n, k), dtype=np.float32)
    out_segs = np.empty((n, 2), dtype=np.int32)
    nv = 0
    ns = 0
    for s in range(n):
        a, b = segs[s, 0], segs[s, 1]
        if codes[a] & codes[b]:
            continue
        t0 = 0.0
        t1 = 1.0
        for plane in range(N_PLANES):
            da = _distance(clip[a], plane)
            db = _distance(clip[b], plane)
            if da < 0 and db < 0:
                t0 = 2.0
                break
            if da < 0:
                t0 = max(t0, da / (da - db))
            elif db < 0:
                t1 = min(t1, da / (da - db))
        if not (t0 <= t1):
            continue
        out_pos[nv, :] = clip[a, :] + np.float32(t0) * (clip[b, :] - clip[a, :])
        out_vary[nv, :] = vary[a, :] + np.float32(t0) * (vary[b, :] - vary[a, :])
        if t1 < 1.0:
            out_pos[nv + 1, :] = clip[a, :] + np.float32(t1) * (clip[b, :] - clip[a, :])
            out_vary[nv + 1, :] = vary[a, :] + np.float32(t1) * (vary[b, :] - vary[a, :])
        else:
            out_pos[nv + 1, :] = clip[b, :]
            out_vary[nv + 1, :] = vary[b, :]
        out_segs[ns, 0] = base + nv
        out_segs[ns, 1] = base + nv + 1
        nv += 2
        ns += 1
    return out_pos[:nv], out_vary[:nv], out_segs[:ns]
