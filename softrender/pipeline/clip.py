"""Homogeneous clipping against the six frustum planes, with attribute interpolation.

A vertex is inside plane p when its distance d_p >= 0. The planes go in Mesa's order (its clip
mask bits, which is also the order it clips in): w-x (right), w+x (left), w-y (top), w+y (bottom),
w+z (near), w-z (far). Primitives wholly inside pass untouched; wholly outside one plane are
dropped; the rest are clipped in place (the output keeps the primitives' order, the order GL
draws them in) in clip space (before the divide by w, so a triangle crossing the eye plane is cut,
not lost), and every varying is interpolated linearly in clip space, which is what
perspective-correct shading needs.
New points are interpolated from the outside vertex towards the inside one, in float32, as
draw_pipe_clip.c does (new = out + t * (in - out), t = d_out / (d_out - d_in)); the rounding of
the new vertices then matches Mesa's, and two triangles sharing an edge get identical points on it.
"""
import numpy as np

from .jit import kernel

N_PLANES = 6
MAX_POLY = 3 + N_PLANES   # each plane adds at most one vertex to a convex polygon


@kernel(inline="always")
def _distance(pos, plane):
    w = pos[3]
    if plane == 0:
        return w - pos[0]
    if plane == 1:
        return w + pos[0]
    if plane == 2:
        return w - pos[1]
    if plane == 3:
        return w + pos[1]
    if plane == 4:
        return w + pos[2]
    return w - pos[2]


@kernel(inline="always")
def outcode(pos):
    """One bit per frustum plane the vertex lies outside of (NaN coordinates count as outside)."""
    code = 0
    for plane in range(N_PLANES):
        if not (_distance(pos, plane) >= 0):
            code |= 1 << plane
    return code


@kernel(inline="always")
def _interpolate(dst_pos, dst_att, t, out_pos, out_att, in_pos, in_att):
    """dst = out + t * (in - out), component by component, in float32 (Mesa's LINTERP)."""
    t = np.float32(t)
    for c in range(4):
        dst_pos[c] = out_pos[c] + t * (in_pos[c] - out_pos[c])
    for c in range(out_att.shape[0]):
        dst_att[c] = out_att[c] + t * (in_att[c] - out_att[c])


@kernel(inline="always")
def _crossing_count(prims, codes):
    """How many of the primitives have a vertex outside some plane."""
    count = 0
    for p in range(prims.shape[0]):
        code = 0
        for j in range(prims.shape[1]):
            code |= codes[prims[p, j]]
        if code:
            count += 1
    return count


@kernel()
def clip_triangles(clip, vary, tris, codes, base):
    """Clip the triangles `tris` against the frustum, keeping their order.

    Returns new vertices (positions, varyings) to append after the batch's own `base` vertices,
    and the triangles, in the order of `tris`, that index into the union: a triangle inside every
    plane as it was, a clipped one as its polygon fanned around its first vertex, each triangle
    listed as (p[i-1], p[i], p[0]) as Mesa emits them (emit_poly), since the first vertex of a
    triangle decides how the rasterizer rounds its planes; triangles wholly outside are dropped.
    """
    k = vary.shape[1]
    n = tris.shape[0]
    crossing = _crossing_count(tris, codes)
    out_pos = np.empty((crossing * MAX_POLY, 4), dtype=np.float32)
    out_vary = np.empty((crossing * MAX_POLY, k), dtype=np.float32)
    out_tris = np.empty((n - crossing + crossing * (MAX_POLY - 2), 3), dtype=np.int32)
    pos = np.empty((2, MAX_POLY + 1, 4), dtype=np.float32)
    att = np.empty((2, MAX_POLY + 1, k), dtype=np.float32)
    src_id = np.empty((2, MAX_POLY + 1), dtype=np.int64)   # original vertex, or -1 for a new one
    ids = np.empty(MAX_POLY + 1, dtype=np.int64)
    nv = 0
    nt = 0
    for t in range(n):
        a, b, c = tris[t, 0], tris[t, 1], tris[t, 2]
        if not (codes[a] | codes[b] | codes[c]):
            out_tris[nt, 0] = a
            out_tris[nt, 1] = b
            out_tris[nt, 2] = c
            nt += 1
            continue
        if codes[a] & codes[b] & codes[c]:
            continue
        if not (np.all(np.isfinite(clip[a])) and np.all(np.isfinite(clip[b]))
                and np.all(np.isfinite(clip[c]))):
            continue   # Mesa discards a primitive whose plane distances are NaN or infinite
        for j in range(3):
            v = tris[t, j]
            pos[0, j, :] = clip[v, :]
            att[0, j, :] = vary[v, :]
            src_id[0, j] = v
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
                    src_id[dst, out] = src_id[src, j]
                    out += 1
                if (d0 >= 0) != (d1 >= 0):
                    # Start from whichever end is nearer the plane, so t stays small (Mesa's
                    # do_clip_tri): new = start + t * (other - start).
                    denom = d1 - d0
                    if -d1 < d0 if d1 < 0 else not (-d0 < d1):
                        _interpolate(pos[dst, out], att[dst, out], d1 / denom,
                                     pos[src, jn], att[src, jn], pos[src, j], att[src, j])
                    else:
                        _interpolate(pos[dst, out], att[dst, out], -d0 / denom,
                                     pos[src, j], att[src, j], pos[src, jn], att[src, jn])
                    src_id[dst, out] = -1
                    out += 1
            count = out
            src = dst
            if count < 3:
                break
        if count < 3:
            continue
        # Vertices the clipper kept stay the batch's own (with their own window coordinates);
        # only the new ones are appended.
        for j in range(count):
            if src_id[src, j] >= 0:
                ids[j] = src_id[src, j]
            else:
                out_pos[nv, :] = pos[src, j, :]
                out_vary[nv, :] = att[src, j, :]
                ids[j] = base + nv
                nv += 1
        for j in range(2, count):
            out_tris[nt, 0] = ids[j - 1]
            out_tris[nt, 1] = ids[j]
            out_tris[nt, 2] = ids[0]
            nt += 1
    return out_pos[:nv], out_vary[:nv], out_tris[:nt]


@kernel()
def clip_lines(clip, vary, segs, codes, base):
    """Clip line segments against the frustum, keeping their order. Same contract as
    clip_triangles.

    As draw_pipe_clip.c: each end that is outside is moved in from its own side,
    v0' = v0 + t0 (v1 - v0) and v1' = v1 + t1 (v0 - v1), with the largest t over the planes.
    """
    k = vary.shape[1]
    n = segs.shape[0]
    crossing = _crossing_count(segs, codes)
    out_pos = np.empty((2 * crossing, 4), dtype=np.float32)
    out_vary = np.empty((2 * crossing, k), dtype=np.float32)
    out_segs = np.empty((n, 2), dtype=np.int32)
    nv = 0
    ns = 0
    for s in range(n):
        a, b = segs[s, 0], segs[s, 1]
        if not (codes[a] | codes[b]):
            out_segs[ns, 0] = a
            out_segs[ns, 1] = b
            ns += 1
            continue
        if codes[a] & codes[b]:
            continue
        if not (np.all(np.isfinite(clip[a])) and np.all(np.isfinite(clip[b]))):
            continue
        t0 = np.float32(0.0)
        t1 = np.float32(0.0)
        for plane in range(N_PLANES):
            da = _distance(clip[a], plane)
            db = _distance(clip[b], plane)
            if db < 0:
                t1 = max(t1, db / (db - da))
            if da < 0:
                t0 = max(t0, da / (da - db))
        if t0 + t1 >= 1.0:
            continue   # clipped away entirely
        # An end inside the frustum stays the batch's own vertex; a clipped end is a new one.
        if codes[a]:
            _interpolate(out_pos[nv], out_vary[nv], t0, clip[a], vary[a], clip[b], vary[b])
            out_segs[ns, 0] = base + nv
            nv += 1
        else:
            out_segs[ns, 0] = a
        if codes[b]:
            _interpolate(out_pos[nv], out_vary[nv], t1, clip[b], vary[b], clip[a], vary[a])
            out_segs[ns, 1] = base + nv
            nv += 1
        else:
            out_segs[ns, 1] = b
        ns += 1
    return out_pos[:nv], out_vary[:nv], out_segs[:ns]
